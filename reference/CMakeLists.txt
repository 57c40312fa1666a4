add_library(natgrad_reference
  natgrad/reference/stein_equation.cc
  natgrad/reference/riccati_equation.cc
  natgrad/reference/lq_quantities.cc
  natgrad/reference/discounted_lq_reference.cc
  natgrad/reference/finite_horizon_lq_reference.cc
  natgrad/reference/finite_mdp_reference.cc
  natgrad/reference/sparse_lu.cc
  natgrad/reference/open_loop_lq_reference.cc
  natgrad/reference/episodic_mdp_reference.cc
  natgrad/reference/fisher_solve.cc)
add_library(natgrad::reference ALIAS natgrad_reference)
set_target_properties(natgrad_reference PROPERTIES EXPORT_NAME reference)
target_compile_features(natgrad_reference PUBLIC cxx_std_20)
target_include_directories(natgrad_reference PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(natgrad_reference
  PUBLIC natgrad::model
  PRIVATE LAPACK::LAPACK SuiteSparse::UMFPACK natgrad_warnings)
