# Installs natgrad's libraries, headers and an exported CMake package (natgradConfig.cmake).
include(CMakePackageConfigHelpers)
set(NATGRAD_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/natgrad")

install(TARGETS natgrad_math natgrad_model natgrad_rollout natgrad_reference natgrad_estimators
                natgrad_learners natgrad_io natgrad_core natgrad_verify natgrad_verify_reaching
                natgrad_dmp natgrad_arm
                natgrad_report natgrad_warnings
        EXPORT natgradTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS natgrad RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(DIRECTORY src/natgrad/ reference/natgrad/ verify/natgrad/
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/natgrad"
        FILES_MATCHING PATTERN "*.h"
        REGEX "io/json_reader\\.h$" EXCLUDE)  # internal: the file readers' simdjson helpers
install(EXPORT natgradTargets NAMESPACE natgrad:: DESTINATION "${NATGRAD_CMAKE_DIR}")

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
