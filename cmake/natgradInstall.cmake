# Installs natgrad's libraries with their public headers (each target's file set HEADERS) and
# an exported CMake package (natgradConfig.cmake), one install component per export set, so
# that `cmake --install BUILD --component C` installs that part alone:
#   core        the library's layers and the harness (natgradTargets) and the package files;
#   dmp         dmp and verify_reaching (natgradDmpTargets: need Ceres);
#   arm         arm (natgradArmTargets: needs MuJoCo);
#   rapidcheck  verify_rapidcheck (natgradRapidcheckTargets: needs RapidCheck);
#   mpi         mpi (natgradMpiTargets: needs MPI);
#   petsc       petsc (natgradPetscTargets: needs PETSc and MPI);
#   programs    the natgrad program and natgrad-selftest;
#   python      the Python package (src/python/).
# The experiments and the report are applications of the library and are not installed; the
# natgrad program is.
include(CMakePackageConfigHelpers)
set(NATGRAD_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/natgrad")

function(natgrad_install_targets export component)
  install(TARGETS ${ARGN} EXPORT ${export}
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT ${component}
          LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT ${component}
          FILE_SET HEADERS COMPONENT ${component}
          INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(EXPORT ${export} NAMESPACE natgrad:: DESTINATION "${NATGRAD_CMAKE_DIR}"
          COMPONENT ${component})
endfunction()

natgrad_install_targets(natgradTargets core natgrad_math natgrad_model natgrad_rollout
  natgrad_reference natgrad_estimators natgrad_learners natgrad_io natgrad_core natgrad_verify
  natgrad_warnings)
if(TARGET natgrad_dmp)
  natgrad_install_targets(natgradDmpTargets dmp natgrad_dmp natgrad_verify_reaching)
endif()
if(TARGET natgrad_verify_rapidcheck)
  natgrad_install_targets(natgradRapidcheckTargets rapidcheck natgrad_verify_rapidcheck)
  install(TARGETS natgrad_selftest RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT programs)
endif()
if(TARGET natgrad_mpi)
  natgrad_install_targets(natgradMpiTargets mpi natgrad_mpi)
endif()
if(TARGET natgrad_petsc)
  natgrad_install_targets(natgradPetscTargets petsc natgrad_petsc)
endif()
if(TARGET natgrad_arm)
  natgrad_install_targets(natgradArmTargets arm natgrad_arm)
endif()
if(TARGET natgrad)
  install(TARGETS natgrad RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT programs)
endif()

configure_package_config_file(cmake/natgradConfig.cmake.in
  "${PROJECT_BINARY_DIR}/natgradConfig.cmake" INSTALL_DESTINATION "${NATGRAD_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/natgradConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/natgradConfig.cmake"
              "${PROJECT_BINARY_DIR}/natgradConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/FindUMFPACK.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/natgradSuiteSparseComponent.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/natgradCeresBlas.cmake"
        DESTINATION "${NATGRAD_CMAKE_DIR}" COMPONENT core)
