# The Python module's tests (pytest, Hypothesis), run on the build tree's package: one ctest
# test, label fast. NATGRAD_CLI names the natgrad program the references are compared with,
# NATGRAD_CUSTOM_ESTIMATOR the C++ custom-estimator example, whose reports the NumPy example
# must print too (the same episodes, the same verdicts).
add_executable(custom_estimator_example "${PROJECT_SOURCE_DIR}/docs/examples/custom_estimator/main.cc")
target_link_libraries(custom_estimator_example PRIVATE natgrad::verify)
add_test(NAME python COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                             "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python PROPERTIES LABELS fast ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NATGRAD_CLI=$<TARGET_FILE:natgrad>;PYTHONDONTWRITEBYTECODE=1;NATGRAD_CUSTOM_ESTIMATOR=$<TARGET_FILE:custom_estimator_example>")

# The component `python` installed under a fresh prefix and imported from there.
add_test(NAME python_install
         COMMAND "${PROJECT_SOURCE_DIR}/verify/tests/python_install_test.sh" "${PROJECT_BINARY_DIR}"
                 "${Python3_EXECUTABLE}")
set_tests_properties(python_install PROPERTIES LABELS fast)

# The bindings' memory under valgrind's memcheck (45 s): what the sanitizer run cannot cover
# (an instrumented extension does not load into the uninstrumented interpreter). The batch
# arrays' copies, a whole verdict's calls and conversions (the Fisher check), the refusals; not
# the tests that import PyTorch, whose kernels use instructions valgrind does not emulate, nor
# the long verdicts (8 minutes under memcheck).
find_program(NATGRAD_VALGRIND valgrind REQUIRED)
add_test(NAME python_memcheck
         COMMAND "${NATGRAD_VALGRIND}" -q --error-exitcode=1 --leak-check=no
                 "--suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp"
                 "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                 "${CMAKE_CURRENT_SOURCE_DIR}/test_samplers.py"
                 "${CMAKE_CURRENT_SOURCE_DIR}/test_harness.py"
                 -k "not example and not torch and not consistent and not replay")
set_tests_properties(python_memcheck PROPERTIES LABELS fast ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONMALLOC=malloc;PYTHONDONTWRITEBYTECODE=1")
