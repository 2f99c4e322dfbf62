# The Python module `quasar` (pybind11): a package in <build dir>/python/quasar/ (so
# PYTHONPATH=<build dir>/python finds it), installed by `cmake --install`. Skipped, with a
# message, when pybind11 or the Python headers are missing, and under the sanitizers (an
# uninstrumented interpreter cannot load an ASan-instrumented module).
option(QUASAR_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ON)
if(NOT QUASAR_BUILD_PYTHON)
  return()
endif()
if(QUASAR_SANITIZE)
  message(STATUS "quasar: Python module not built under the sanitizers")
  return()
endif()
# The system interpreter, whose headers python3-dev installs (not a pyenv/venv shim).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_Development.Module_FOUND)
  message(STATUS "quasar: Python module skipped (no Python headers: install python3-dev)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "quasar: Python module skipped (pybind11 not found: install pybind11-dev)")
  return()
endif()

set(QUASAR_PYTHON_DIR "${CMAKE_BINARY_DIR}/python/quasar")
pybind11_add_module(quasar_python MODULE bindings.cpp)
target_link_libraries(quasar_python PRIVATE quasar_quasar)
set_target_properties(quasar_python PROPERTIES OUTPUT_NAME _quasar
  LIBRARY_OUTPUT_DIRECTORY "${QUASAR_PYTHON_DIR}")
# The pure-Python part of the package, copied next to the extension on every build.
file(GLOB _py_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/quasar/*.py")
foreach(_f IN LISTS _py_srcs)
  get_filename_component(_n "${_f}" NAME)
  add_custom_command(OUTPUT "${QUASAR_PYTHON_DIR}/${_n}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_f}" "${QUASAR_PYTHON_DIR}/${_n}"
    DEPENDS "${_f}" VERBATIM)
  list(APPEND _py_out "${QUASAR_PYTHON_DIR}/${_n}")
endforeach()
add_custom_target(quasar_python_files ALL DEPENDS ${_py_out})
add_dependencies(quasar_python quasar_python_files)

set(QUASAR_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the quasar Python package (relative to the prefix)")
install(TARGETS quasar_python LIBRARY DESTINATION "${QUASAR_PYTHON_INSTALL_DIR}/quasar")
install(FILES ${_py_srcs} DESTINATION "${QUASAR_PYTHON_INSTALL_DIR}/quasar")

if(QUASAR_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest"
                  RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_no_pytest)
    message(STATUS "quasar: Python tests skipped (pytest not found: install python3-pytest)")
  else()
    add_test(NAME python_tests
             COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                     "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(python_tests PROPERTIES LABELS "python;slow"
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;QUASAR_BINARY=$<TARGET_FILE:quasar>;QUASAR_SOURCE_DIR=${CMAKE_SOURCE_DIR};QUASAR_SHARED_DIR=${QUASAR_SHARED_DIR}")
  endif()
endif()
