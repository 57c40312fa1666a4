# The estimators see episodes and policies, never the closed forms they are judged against:
# they do not link natgrad::reference.
natgrad_library(estimators ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/estimators/score_sums.cc natgrad/estimators/likelihood_ratio.cc
          natgrad/estimators/episodic_nac.cc natgrad/estimators/quadratic_features.cc
          natgrad/estimators/lstdq_critic.cc natgrad/estimators/all_action.cc
          natgrad/estimators/finite_difference.cc natgrad/estimators/episodic_direction.cc
          natgrad/estimators/gpomdp_stream.cc
  PUBLIC natgrad::rollout
  PRIVATE OpenMP::OpenMP_CXX)
# An archive member of its own (not in a unity batch): the self-test's planted copy displaces
# it at link time (verify/tests/install/CMakeLists.txt).
set_source_files_properties(natgrad/estimators/score_sums.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
