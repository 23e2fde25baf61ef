# The Python module `centric` (pybind11): the extension _centric plus the pure-Python package
# around it, laid out in build/python/centric so that PYTHONPATH=build/python imports it.
pybind11_add_module(centric_python MODULE
  src/module.cpp
  src/bind_errors.cpp
  src/bind_pose.cpp
  src/bind_world.cpp
  src/bind_robot.cpp
  src/bind_control.cpp
  src/bind_physics.cpp
  src/callbacks.cpp
  src/bind_cell.cpp
  src/bind_command.cpp
  src/bind_builders.cpp
  src/bind_history.cpp
  src/bind_scene.cpp
  src/bind_bench.cpp)
target_link_libraries(centric_python PRIVATE centric::centric centric_app centric_warnings)
# bind_bench.cpp times the examples' paper cell (examples/paper_cell.hpp) in C++.
target_include_directories(centric_python PRIVATE ${PROJECT_SOURCE_DIR}/examples)
set(CENTRIC_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/centric")
set_target_properties(centric_python PROPERTIES
  OUTPUT_NAME _centric
  LIBRARY_OUTPUT_DIRECTORY "${CENTRIC_PYTHON_PACKAGE_DIR}")
# The static libraries go into a shared object: their code must be position independent
# (centric itself is; the physics and app libraries are only linked into programs otherwise).
set_target_properties(centric_physics centric_app PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The package's Python sources, copied next to the extension whenever they change.
set(centric_python_sources __init__.py scene.py)
set(copied)
foreach(file IN LISTS centric_python_sources)
  add_custom_command(OUTPUT "${CENTRIC_PYTHON_PACKAGE_DIR}/${file}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/centric/${file}"
            "${CENTRIC_PYTHON_PACKAGE_DIR}/${file}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/centric/${file}")
  list(APPEND copied "${CENTRIC_PYTHON_PACKAGE_DIR}/${file}")
endforeach()
add_custom_target(centric_python_package ALL DEPENDS ${copied})
add_dependencies(centric_python centric_python_package)
# Under ASan the interpreter (not instrumented) needs the runtimes loaded before anything else;
# CPython frees little at exit, so leak detection would report the interpreter itself.
set(sanitizer_env)
if(CENTRIC_SANITIZE_ADDRESS)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(sanitizer_env "LD_PRELOAD=${asan}:${ubsan}" "ASAN_OPTIONS=detect_leaks=0")
endif()

# Type stubs from the signatures in the extension's docstrings, after every link; py.typed
# tells type checkers that the package has them (PEP 561).
add_custom_command(TARGET centric_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env ${sanitizer_env} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_stubs.py
          "${CENTRIC_PYTHON_PACKAGE_DIR}" "${CENTRIC_PYTHON_PACKAGE_DIR}/_centric.pyi"
  COMMAND ${CMAKE_COMMAND} -E touch "${CENTRIC_PYTHON_PACKAGE_DIR}/py.typed"
  VERBATIM)

# Installed where the interpreter looks: Debian's dist-packages layout under the prefix, else
# the interpreter's own site-packages path relative to its prefix.
if(Python3_SITEARCH MATCHES "/dist-packages$")
  set(default_dir "lib/python3/dist-packages")
else()
  set(default_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
endif()
set(CENTRIC_PYTHON_INSTALL_DIR "${default_dir}" CACHE STRING "Where the centric package is installed, under the prefix")
install(TARGETS centric_python LIBRARY DESTINATION "${CENTRIC_PYTHON_INSTALL_DIR}/centric")
foreach(file IN LISTS centric_python_sources)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/centric/${file}" DESTINATION "${CENTRIC_PYTHON_INSTALL_DIR}/centric")
endforeach()
install(FILES "${CENTRIC_PYTHON_PACKAGE_DIR}/_centric.pyi" "${CENTRIC_PYTHON_PACKAGE_DIR}/py.typed"
        DESTINATION "${CENTRIC_PYTHON_INSTALL_DIR}/centric")

# The pytest suites and the Python examples, run against the build tree's package.
if(CENTRIC_BUILD_TESTS)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "CENTRIC_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "CENTRIC_TEST_OUT=${PROJECT_BINARY_DIR}/tests/python_out")
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME python.example.listing4
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/listing4.py)
  add_test(NAME python.example.variations
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/variations.py)
  list(APPEND python_env ${sanitizer_env})
  set_tests_properties(python.pytest python.example.listing4 python.example.variations PROPERTIES
    LABELS python ENVIRONMENT "${python_env}")
endif()
