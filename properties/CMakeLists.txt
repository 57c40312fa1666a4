# The RapidCheck properties: one program per property file, each linked with the layers it
# includes, all sharing one main (support/main.cc: NATGRAD_SEED into RC_PARAMS) compiled once.
# RapidCheck's seed and case count (NATGRAD_PROPERTY_CASES, 200; scripts/sanitize.sh runs
# fewer) are fixed here so that CI replays the same cases; override with RC_PARAMS in the
# environment of a direct run.

add_library(natgrad_property_main OBJECT support/main.cc)
target_link_libraries(natgrad_property_main PUBLIC GTest::gtest PRIVATE natgrad_warnings)

# natgrad_property(<name> [CASES_FACTOR <k>] [STATISTICAL] [MEMORY] LINK <library>…):
# <name>_property.cc as the CTest test <name>_property running k · NATGRAD_PROPERTY_CASES cases
# (labels `fast;property`, and `statistical` for a property that tests means with a stated
# false-failure rate, docs/verification.md). MEMORY marks a property whose random inputs drive
# code where memory errors hide (readers and writers, the sparse solvers' C interfaces, the
# estimators' loops over episodes): a sanitized build (scripts/sanitize.sh) builds only those,
# the numerical identities too when NATGRAD_SANITIZE_EVERY_PROPERTY (sanitize.sh --nightly);
# their code runs under the sanitizers in the layers' unit tests either way.
option(NATGRAD_SANITIZE_EVERY_PROPERTY
       "A sanitized build builds every property, not only those marked MEMORY" OFF)
function(natgrad_property name)
  cmake_parse_arguments(ARG "STATISTICAL;MEMORY" "CASES_FACTOR" "LINK" ${ARGN})
  if(NATGRAD_SANITIZED AND NOT ARG_MEMORY AND NOT NATGRAD_SANITIZE_EVERY_PROPERTY)
    return()
  endif()
  add_executable(${name}_property ${name}_property.cc)
  set_property(GLOBAL APPEND PROPERTY NATGRAD_VERIFICATION_PROGRAMS ${name}_property)
  target_link_libraries(${name}_property PRIVATE natgrad_property_main ${ARG_LINK} rapidcheck_gtest
                        rapidcheck natgrad_warnings)
  target_include_directories(${name}_property PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME ${name}_property COMMAND ${name}_property)
  set(cases ${NATGRAD_PROPERTY_CASES})
  if(ARG_CASES_FACTOR)
    math(EXPR cases "${cases} * ${ARG_CASES_FACTOR}")
  endif()
  set(labels fast property)
  if(ARG_STATISTICAL)
    list(APPEND labels statistical)
  endif()
  set_tests_properties(${name}_property PROPERTIES LABELS "${labels}"
                       ENVIRONMENT "RC_PARAMS=seed=20261214 max_success=${cases}")
endfunction()

natgrad_property(closed_form_gradient LINK natgrad::verify_rapidcheck)
natgrad_property(stein_equation LINK natgrad::verify)
natgrad_property(compatibility LINK natgrad::verify_rapidcheck)
natgrad_property(consistency LINK natgrad::verify_rapidcheck)
natgrad_property(cost_scaling LINK natgrad::verify_rapidcheck)
natgrad_property(mdp MEMORY LINK natgrad::verify_rapidcheck)
natgrad_property(dmp LINK natgrad::dmp)
natgrad_property(fisher STATISTICAL LINK natgrad::verify_rapidcheck)
natgrad_property(enac_statistics STATISTICAL LINK natgrad::verify_rapidcheck)
natgrad_property(mdp_statistics STATISTICAL LINK natgrad::verify_rapidcheck)
natgrad_property(estimator STATISTICAL MEMORY LINK natgrad::verify_rapidcheck natgrad::verify_reaching)
# The generators' test reads back the files its cases print.
natgrad_property(generators MEMORY LINK natgrad::verify_rapidcheck natgrad::verify_reaching natgrad::io)
# The readers' fuzz test: 15 × 200 = 3 000 mutated documents for each of the three readers.
natgrad_property(reader_fuzz CASES_FACTOR 15 MEMORY LINK natgrad::io natgrad_app_report)
