# The dmp component (needs Ceres): movement primitives, their fit, the reaching task.
natgrad_library(dmp ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/dmp/gaussian_basis.cc natgrad/dmp/movement_primitive.cc
          natgrad/dmp/reaching_task.cc natgrad/dmp/reaching_learner.cc natgrad/dmp/dmp_fit.cc
  PUBLIC natgrad::estimators natgrad::reference
  PRIVATE Ceres::ceres OpenMP::OpenMP_CXX)
