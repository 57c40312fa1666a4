add_library(natgrad_core
  rollout/random_stream.cc
  rollout/gaussian_vector.cc
  rollout/episode.cc
  rollout/transition_stream.cc
  rollout/mdp_sampler.cc
  estimators/regularised_solve.cc
  estimators/score_sums.cc
  estimators/likelihood_ratio.cc
  estimators/episodic_nac.cc
  estimators/quadratic_features.cc
  estimators/lstdq_critic.cc
  estimators/all_action.cc
  estimators/finite_difference.cc
  estimators/sparse_solve.cc
  learners/trace.cc
  learners/step_rule.cc
  learners/angle_window.cc
  learners/nac_learner.cc
  learners/nac_diagnostics.cc
  learners/true_gradient_learner.cc
  learners/episodic_learner.cc
  learners/cart_pole_experiment.cc
  io/json_writer.cc
  io/json_reader.cc
  io/system_file.cc
  io/mdp_file.cc
  io/interrupt_cleanup.cc)
add_library(natgrad::core ALIAS natgrad_core)
set_target_properties(natgrad_core PROPERTIES EXPORT_NAME core)
target_compile_features(natgrad_core PUBLIC cxx_std_20)
target_include_directories(natgrad_core PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(natgrad_core
  PUBLIC natgrad::model natgrad::reference Boost::headers
  PRIVATE OpenMP::OpenMP_CXX SuiteSparse::CHOLMOD simdjson::simdjson nlohmann_json::nlohmann_json
          natgrad_warnings)
