# The library's layers, one folder and one target each, src/<layer>/ the include root of
# "natgrad/<layer>/…" (docs/architecture.md; cmake/layers.txt states which layers each may
# include): math → model → rollout → estimators → learners, io beside them; the references
# (reference/) sit on model and math.
add_subdirectory(math)
add_subdirectory(model)
add_subdirectory(rollout)
add_subdirectory(estimators)
add_subdirectory(learners)
add_subdirectory(io)
if(MPI_CXX_FOUND)
  add_subdirectory(mpi)  # the optional sharing of work over MPI ranks, beside math
endif()
if(NATGRAD_HAVE_PETSC)
  add_subdirectory(petsc)  # the optional PETSc solvers, beside math
endif()

# natgrad::core: the layers above together, for a consumer who wants them all.
add_library(natgrad_core INTERFACE)
add_library(natgrad::core ALIAS natgrad_core)
set_target_properties(natgrad_core PROPERTIES EXPORT_NAME core)
target_link_libraries(natgrad_core INTERFACE natgrad::rollout natgrad::estimators
                      natgrad::learners natgrad::io)

if(Ceres_FOUND)
  add_subdirectory(dmp)  # the dmp component
endif()
if(Ceres_FOUND AND mujoco_FOUND)
  add_subdirectory(arm)  # the arm component
endif()
# The applications of the library (namespace natgrad::app, include path "app/…", not
# installed but for the natgrad program): the paper's experiments, the convergence report, the
# natgrad program.
if(NATGRAD_BUILD_APPLICATIONS)
  add_subdirectory(app/experiments)
  add_subdirectory(app/report)
  add_subdirectory(app/cli)
endif()
