# The dmp component (needs Ceres): movement primitives, their fit, the reaching task.
natgrad_library(dmp ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES gaussian_basis.cc movement_primitive.cc reaching_task.cc reaching_learner.cc
          dmp_fit.cc
  PUBLIC natgrad::estimators natgrad::reference
  PRIVATE Ceres::ceres OpenMP::OpenMP_CXX)
