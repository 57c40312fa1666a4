# The Python module: the package natgrad (natgrad/__init__.py, its type stubs) around the
# extension natgrad._natgrad (bindings/). In the build tree it is assembled in python/natgrad/
# of the build directory (the tests put python/ on PYTHONPATH); `cmake --install` puts it in
# the interpreter's site-packages under the install prefix (component `python`).
set(NATGRAD_PYTHON_SOURCES bindings/module.cc bindings/model.cc bindings/references.cc
    bindings/batch_arrays.cc bindings/problems.cc bindings/cases.cc bindings/harness.cc
    bindings/python_mdp_policy.cc)
if(TARGET natgrad_verify_reaching)
  list(APPEND NATGRAD_PYTHON_SOURCES bindings/reaching.cc)
endif()
# Without pybind11's link-time optimisation: it would optimise only the bindings' own objects
# (natgrad's libraries are compiled without it), in a serial link step that no compiler cache
# keeps and every build pays again.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(natgrad_python MODULE ${NATGRAD_PYTHON_SOURCES})
target_compile_definitions(natgrad_python PRIVATE NATGRAD_VERSION="${PROJECT_VERSION}")
set(NATGRAD_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/natgrad")
set_target_properties(natgrad_python PROPERTIES OUTPUT_NAME _natgrad
                      LIBRARY_OUTPUT_DIRECTORY "${NATGRAD_PYTHON_PACKAGE_DIR}")
target_link_libraries(natgrad_python PRIVATE natgrad::verify natgrad::io natgrad_warnings)
if(TARGET natgrad_verify_reaching)
  target_link_libraries(natgrad_python PRIVATE natgrad::verify_reaching)
  target_compile_definitions(natgrad_python PRIVATE NATGRAD_PYTHON_REACHING)
endif()

set(NATGRAD_PYTHON_FILES natgrad/__init__.py natgrad/autograd.py natgrad/strategies.py natgrad/_natgrad.pyi
    natgrad/py.typed)
foreach(file IN LISTS NATGRAD_PYTHON_FILES)
  configure_file(${file} "${PROJECT_BINARY_DIR}/python/${file}" COPYONLY)
endforeach()

# site-packages relative to the prefix: the entry of the interpreter's sys.path under
# CMAKE_INSTALL_PREFIX (Debian: lib/python3.X/dist-packages under /usr/local), else the
# standard lib/python3.X/site-packages (then PYTHONPATH must name it).
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c
    "import os, sys, sysconfig; p = os.path.realpath(sys.argv[1]); d = [s for s in sys.path if s.startswith(p + os.sep) and s.endswith(('site-packages', 'dist-packages'))]; print(os.path.relpath(d[0] if d else sysconfig.get_path('platlib', 'posix_prefix', vars={'base': p, 'platbase': p}), p))"
    "${CMAKE_INSTALL_PREFIX}"
  OUTPUT_VARIABLE NATGRAD_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(NATGRAD_PYTHON_INSTALL_DIR "${NATGRAD_PYTHON_SITE}" CACHE STRING
    "Where the package natgrad is installed, relative to the prefix")
install(TARGETS natgrad_python LIBRARY DESTINATION "${NATGRAD_PYTHON_INSTALL_DIR}/natgrad"
        COMPONENT python)
install(FILES ${NATGRAD_PYTHON_FILES} DESTINATION "${NATGRAD_PYTHON_INSTALL_DIR}/natgrad"
        COMPONENT python)
