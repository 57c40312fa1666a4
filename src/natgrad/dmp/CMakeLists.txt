add_library(natgrad_dmp
  gaussian_basis.cc
  movement_primitive.cc
  reaching_task.cc
  reaching_learner.cc
  dmp_fit.cc)
add_library(natgrad::dmp ALIAS natgrad_dmp)
set_target_properties(natgrad_dmp PROPERTIES EXPORT_NAME dmp)
target_compile_features(natgrad_dmp PUBLIC cxx_std_20)
target_include_directories(natgrad_dmp PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(natgrad_dmp PUBLIC natgrad::estimators natgrad::reference
                      PRIVATE Ceres::ceres OpenMP::OpenMP_CXX natgrad_warnings)
