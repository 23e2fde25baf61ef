# Finds Python 3 and pybind11 and adds python/ if both are there; nothing otherwise.
# Debian's numpy and pytest (python3-numpy, python3-pytest) belong to Debian's interpreter: it is
# preferred to another python3 earlier on PATH (pyenv, a venv). -DPython3_EXECUTABLE overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  message(STATUS "Python module: pybind11 ${pybind11_VERSION}, Python ${Python3_VERSION}")
  add_subdirectory(python)
else()
  message(STATUS "Python module: not built (needs pybind11-dev and python3-dev)")
endif()
