# Installs natgrad's libraries, headers and an exported CMake package (natgradConfig.cmake)
# with optional components: the library's layers and the harness (natgradTargets), dmp and
# verify_reaching (natgradDmpTargets: need Ceres), arm (natgradArmTargets: needs MuJoCo),
# verify_rapidcheck (natgradRapidcheckTargets: needs RapidCheck), mpi and verify_mpi
# (natgradMpiTargets: need MPI), petsc (natgradPetscTargets: needs PETSc and MPI). The
# experiments and the report are applications of the library and are not installed; the
# natgrad program is.
include(CMakePackageConfigHelpers)
set(NATGRAD_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/natgrad")

function(natgrad_install_targets export)
  install(TARGETS ${ARGN} EXPORT ${export}
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(EXPORT ${export} NAMESPACE natgrad:: DESTINATION "${NATGRAD_CMAKE_DIR}")
endfunction()

natgrad_install_targets(natgradTargets natgrad_math natgrad_model natgrad_rollout
  natgrad_reference natgrad_estimators natgrad_learners natgrad_io natgrad_core natgrad_verify
  natgrad_warnings)
set(NATGRAD_HEADER_EXCLUDES REGEX "io/json_reader\\.h$" EXCLUDE  # the readers' simdjson helpers
                            REGEX "/(report|experiments)($|/)" EXCLUDE)
if(TARGET natgrad_dmp)
  natgrad_install_targets(natgradDmpTargets natgrad_dmp natgrad_verify_reaching)
else()
  list(APPEND NATGRAD_HEADER_EXCLUDES REGEX "/dmp($|/)" EXCLUDE REGEX "reaching_problem\\.h$" EXCLUDE
                                     REGEX "reaching_generators\\.h$" EXCLUDE)
endif()
if(TARGET natgrad_verify_rapidcheck)
  natgrad_install_targets(natgradRapidcheckTargets natgrad_verify_rapidcheck)
  install(TARGETS natgrad_selftest RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
else()
  list(APPEND NATGRAD_HEADER_EXCLUDES REGEX "/verify/rapidcheck($|/)" EXCLUDE)
endif()
if(TARGET natgrad_verify_mpi)
  natgrad_install_targets(natgradMpiTargets natgrad_mpi natgrad_verify_mpi)
else()
  list(APPEND NATGRAD_HEADER_EXCLUDES REGEX "/mpi($|/)" EXCLUDE)
endif()
if(TARGET natgrad_petsc)
  natgrad_install_targets(natgradPetscTargets natgrad_petsc)
else()
  list(APPEND NATGRAD_HEADER_EXCLUDES REGEX "/petsc($|/)" EXCLUDE)
endif()
if(TARGET natgrad_arm)
  natgrad_install_targets(natgradArmTargets natgrad_arm)
else()
  list(APPEND NATGRAD_HEADER_EXCLUDES REGEX "/arm($|/)" EXCLUDE)
endif()
if(TARGET natgrad)
  install(TARGETS natgrad RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
install(DIRECTORY src/natgrad/ reference/natgrad/ verify/natgrad/
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/natgrad"
        FILES_MATCHING PATTERN "*.h" ${NATGRAD_HEADER_EXCLUDES})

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
        DESTINATION "${NATGRAD_CMAKE_DIR}")
