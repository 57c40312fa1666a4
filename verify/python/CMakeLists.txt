# The Python module's tests (pytest, Hypothesis), run on the build tree's package, label fast:
# one CTest test a file (python_<file>), and the harness's worked examples apart
# (python_examples), so that CTest spreads them over the cores. NATGRAD_CLI names the natgrad
# program the references are compared with, NATGRAD_CUSTOM_ESTIMATOR the C++ custom-estimator
# example, whose reports the NumPy example must print too (the same episodes, the same verdicts).
add_executable(custom_estimator_example "${PROJECT_SOURCE_DIR}/docs/examples/custom_estimator/main.cc")
target_link_libraries(custom_estimator_example PRIVATE natgrad::verify)
set(NATGRAD_PYTHON_TEST_ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NATGRAD_CLI=$<TARGET_FILE:natgrad>;PYTHONDONTWRITEBYTECODE=1;NATGRAD_CUSTOM_ESTIMATOR=$<TARGET_FILE:custom_estimator_example>")
# The sanitized tree runs the same tests on its instrumented extension: the interpreter (not
# instrumented) is started with the sanitizers' runtimes preloaded, and Python's objects taken
# from malloc so that AddressSanitizer sees them. Leak checking is off there: CPython frees
# neither its interned objects nor the modules' at exit (natgrad's own leaks are the C++ tests'
# to find). The worked examples and the tests marked large_sample (whole verdicts at their
# default sizes: eNAC's consistency, the replayed report, a verdict on the user's own episodes)
# go to `nightly` there, as the test python_large_sample.
set(NATGRAD_PYTHON_EXAMPLES_LABEL fast)
set(NATGRAD_PYTHON_SIZES)
if(NATGRAD_SANITIZED)
  set(runtimes)
  foreach(runtime libasan.so libubsan.so)
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=${runtime}
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
    list(APPEND runtimes "${path}")
  endforeach()
  list(JOIN runtimes ":" runtimes)
  set(NATGRAD_SANITIZER_RUNTIME_ENVIRONMENT "LD_PRELOAD=${runtimes}" "PYTHONMALLOC=malloc"
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  list(APPEND NATGRAD_PYTHON_TEST_ENVIRONMENT ${NATGRAD_SANITIZER_RUNTIME_ENVIRONMENT})
  set(NATGRAD_PYTHON_EXAMPLES_LABEL nightly)
  set(NATGRAD_PYTHON_SIZES -m "not large_sample")
endif()
function(natgrad_python_test name label)
  add_test(NAME python_${name} COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                                       ${ARGN})
  set_tests_properties(python_${name} PROPERTIES LABELS "${label};python"
                       ENVIRONMENT "${NATGRAD_PYTHON_TEST_ENVIRONMENT}")
endfunction()
set(files)
foreach(file mdp_policies misuse parameterisations references sampler_check samplers strategies
             stubs terminal_states objects)
  natgrad_python_test(${file} fast "${CMAKE_CURRENT_SOURCE_DIR}/test_${file}.py"
                      ${NATGRAD_PYTHON_SIZES})
  list(APPEND files "${CMAKE_CURRENT_SOURCE_DIR}/test_${file}.py")
endforeach()
natgrad_python_test(harness fast "${CMAKE_CURRENT_SOURCE_DIR}/test_harness.py" -k "not example"
                    ${NATGRAD_PYTHON_SIZES})
natgrad_python_test(examples ${NATGRAD_PYTHON_EXAMPLES_LABEL}
                    "${CMAKE_CURRENT_SOURCE_DIR}/test_harness.py" -k example)
if(NATGRAD_SANITIZED)
  natgrad_python_test(large_sample nightly ${files} "${CMAKE_CURRENT_SOURCE_DIR}/test_harness.py"
                      -k "not example" -m large_sample)
endif()

# The component `python` installed under a fresh prefix and imported from there.
add_test(NAME python_install
         COMMAND "${PROJECT_SOURCE_DIR}/verify/tests/install/python_install_test.sh" "${PROJECT_BINARY_DIR}"
                 "${Python3_EXECUTABLE}")
set_tests_properties(python_install PROPERTIES LABELS "fast;python"
                     ENVIRONMENT "${NATGRAD_SANITIZER_RUNTIME_ENVIRONMENT}")

# The bindings under valgrind's memcheck (45 s, label `memcheck`, which CI runs beside the
# install tests): reads of uninitialised memory, which AddressSanitizer (the sanitized tree
# runs every binding test above) does not see. The batch arrays' copies, a whole verdict's calls
# and conversions (the Fisher check), the refusals; not the tests that import PyTorch, whose
# kernels use instructions valgrind does not emulate, nor the long verdicts (8 minutes under
# memcheck), nor the timing of Ctrl-C. Not in the sanitized tree: valgrind does not run code
# built with AddressSanitizer.
if(NOT NATGRAD_SANITIZED)
  find_program(NATGRAD_VALGRIND valgrind REQUIRED)
  add_test(NAME python_memcheck
           COMMAND "${NATGRAD_VALGRIND}" -q --error-exitcode=1 --leak-check=no
                   "--suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp"
                   "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/test_misuse.py"
                   "${CMAKE_CURRENT_SOURCE_DIR}/test_samplers.py"
                   "${CMAKE_CURRENT_SOURCE_DIR}/test_harness.py"
                   -k "not example and not torch and not ctrl_c" -m "not large_sample")
  set_tests_properties(python_memcheck PROPERTIES LABELS "memcheck;python" ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONMALLOC=malloc;PYTHONDONTWRITEBYTECODE=1")
endif()

# The MushroomRL case study (docs/case-studies/mushroomrl.md): MushroomRL's own estimators
# through natgrad's Python API, when MUSHROOM_RL_SOURCE names its checkout in the test's
# environment; skipped, saying so, otherwise.
add_test(NAME case_study_mushroomrl
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/docs/case-studies/verify_mushroomrl.py")
set_tests_properties(case_study_mushroomrl PROPERTIES LABELS "fast;python" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NATGRAD_PYTHON_TEST_ENVIRONMENT}")
