# natgrad as an outside project meets it, from what this build tree made: the package installed
# under a temporary prefix (never natgrad built again), label `install` (CI runs it after the
# test command, in parallel): `installed_examples` builds and runs every example under
# docs/examples against it; `minimal_install` installs only the components without Ceres and
# MuJoCo and uses them, `property_example` plants bugs in the property-test example, `selftest`
# runs the installed natgrad-selftest and the one linked with a planted defect.
add_test(NAME installed_examples
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_examples_test.sh"
                 "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}/docs/examples")
set_tests_properties(installed_examples PROPERTIES LABELS "install;examples")
add_test(NAME minimal_install
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/minimal_install_test.sh" "${PROJECT_BINARY_DIR}"
                 "${PROJECT_SOURCE_DIR}")
add_test(NAME property_example
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/property_example_test.sh"
                 "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}/docs/examples/property_test")
set_tests_properties(minimal_install property_example PROPERTIES LABELS install)

# natgrad-selftest linked with one planted defect: ScoreEpisode without its discount (the
# episodes every LQ estimator reads), an object of its own ahead of natgrad::estimators, whose
# archive member it displaces; every other object is the build's.
if(TARGET natgrad_selftest)
  set(original "${PROJECT_SOURCE_DIR}/src/estimators/natgrad/estimators/score_sums.cc")
  set(planted "${CMAKE_CURRENT_BINARY_DIR}/planted/score_sums.cc")
  add_custom_command(OUTPUT "${planted}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/planted"
    COMMAND sh -c "sed '0,/discount \\*= gamma/s//discount *= 1.0/' \"$0\" > \"$1\""
            "${original}" "${planted}"
    DEPENDS "${original}" VERBATIM)
  add_executable(natgrad_selftest_planted "${planted}")
  target_link_libraries(natgrad_selftest_planted PRIVATE natgrad_selftest_main)
  add_test(NAME selftest
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/selftest_test.sh" "${PROJECT_BINARY_DIR}"
                   "$<TARGET_FILE:natgrad_selftest_planted>" "${original}" "${planted}")
  set_tests_properties(selftest PROPERTIES LABELS install)
endif()
