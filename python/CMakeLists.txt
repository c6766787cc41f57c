# The Python package `featherfold`: one pybind11 module (module.cpp) over the command table, the case reader
# and the result tables, and the pure-Python layer (featherfold/*.py, *.pyi), for the system Python.
# On by default where pybind11 (pybind11-dev) and the Python 3 headers (python3-dev) are found; off by
# default in sanitizer builds (an instrumented module would need an instrumented interpreter).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # the system (Debian) Python, not one on PATH before it
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(featherfold_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND AND NOT FEATHERFOLD_SANITIZE)
  set(featherfold_python_default ON)
endif()
option(FEATHERFOLD_PYTHON "Build the Python package featherfold (pybind11, NumPy)" ${featherfold_python_default})
if(NOT FEATHERFOLD_PYTHON)
  message(STATUS "featherfold: Python package not built (FEATHERFOLD_PYTHON=OFF: the default in sanitizer builds and without pybind11-dev or python3-dev)")
  return()
endif()
if(NOT (Python3_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "FEATHERFOLD_PYTHON=ON needs Python 3 with its headers (python3-dev) and pybind11 (pybind11-dev)")
endif()

# The module links the static library and the command table into a shared object: both position independent.
set_target_properties(featherfold featherfold_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(FEATHERFOLD_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)  # PYTHONPATH of the build tree
pybind11_add_module(featherfold_python MODULE NO_EXTRAS module.cpp)
set_target_properties(featherfold_python PROPERTIES OUTPUT_NAME _featherfold
                      LIBRARY_OUTPUT_DIRECTORY ${FEATHERFOLD_PYTHON_DIR}/featherfold)
target_link_libraries(featherfold_python PRIVATE featherfold_commands featherfold featherfold_warnings)
target_compile_definitions(featherfold_python PRIVATE FEATHERFOLD_VERSION="${PROJECT_VERSION}")
target_include_directories(featherfold_python PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/include)

# The pure-Python files beside the module in the build tree (copied again when they change).
file(GLOB FEATHERFOLD_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/featherfold/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/featherfold/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/featherfold/py.typed)
foreach(f ${FEATHERFOLD_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${FEATHERFOLD_PYTHON_DIR}/featherfold/${name} COPYONLY)
endforeach()

# Installed with the library, where the system Python finds it for the prefix (Debian: lib/python3.X/dist-packages).
set(FEATHERFOLD_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Install folder of the Python package, relative to the install prefix")
install(TARGETS featherfold_python LIBRARY DESTINATION ${FEATHERFOLD_PYTHON_INSTALL_DIR}/featherfold)
install(FILES ${FEATHERFOLD_PYTHON_FILES} DESTINATION ${FEATHERFOLD_PYTHON_INSTALL_DIR}/featherfold)

# pytest (python3-pytest) on the package, label `python` (normal pass only; tests/ of this folder).
if(BUILD_TESTING)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest_tmp
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=${FEATHERFOLD_PYTHON_DIR};FEATHERFOLD_CLI=$<TARGET_FILE:featherfold_cli>;FEATHERFOLD_EXAMPLES=${PROJECT_SOURCE_DIR}/examples;PYTHONDONTWRITEBYTECODE=1")
endif()
if(BUILD_TESTING)
  # The worked example (report Figure 77 of the D270A) on two fold angles and a coarse sweep.
  add_test(NAME python.example_figure77
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/figure77_boundaries.py --quick
                   --out ${CMAKE_CURRENT_BINARY_DIR}/example_figure77)
  # Its divergence speed at zero fold is the D270A's 488 kt (docs/VALIDATION.md, Folding flutter).
  set_tests_properties(python.example_figure77 PROPERTIES LABELS python TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "baseline +divergence \\(steady\\) +fold +0\\.0 deg: +48[78]\\.[0-9] kt"
                       ENVIRONMENT "PYTHONPATH=${FEATHERFOLD_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
