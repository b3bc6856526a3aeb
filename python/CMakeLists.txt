# The Python bindings (docs/python.md): the extension module fourws._fourws (pybind11) and the
# pure-Python package around it, assembled in build/python/fourws/ so that
#   PYTHONPATH=build/python python3 -c 'import fourws'
# works without installing. Built only when Debian's pybind11-dev and python3-dev are present.

# Debian's interpreter (FOURWS_PYTHON), not whatever python3 comes first on PATH: its numpy,
# pytest and the headers of python3-dev belong together.
if(NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE ${FOURWS_PYTHON})
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  # Found after Python3, pybind11 uses it (FindPython mode) instead of its own search.
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR NOT TARGET fourws_cli)
  message(STATUS "fourws: Python bindings skipped (needs pybind11-dev, python3-dev and the CLI library; "
                 "scripts/setup.sh installs them)")
  return()
endif()
# The interpreter the tests run with (tests/python).
set(FOURWS_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
message(STATUS "fourws: Python bindings for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

set(FOURWS_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/fourws)
# Where `cmake --install` puts the package, relative to CMAKE_INSTALL_PREFIX: on Debian
# lib/python3.X/dist-packages is on sys.path for the prefixes /usr and /usr/local.
set(FOURWS_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Python package directory, relative to CMAKE_INSTALL_PREFIX")

# NO_EXTRAS: no LTO (the loops call into libfourws_core.so; LTO only slows the link).
pybind11_add_module(fourws_python MODULE NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/kinematics.cpp
  src/robot.cpp
  src/planning.cpp
  src/tracking.cpp
  src/closed_loop_run.cpp
  src/simulation.cpp
)
target_link_libraries(fourws_python PRIVATE
  fourws::plan_and_track fourws::eval fourws::config fourws::io fourws::planning fourws::maps
  fourws::sim fourws::tracking fourws::core fourws_cli fourws_warnings)
# The fourws shared libraries: from the build tree through the build RPATH CMake sets; after
# install from the library directory, found relative to the module.
file(RELATIVE_PATH _fourws_py_to_lib
     "/prefix/${FOURWS_PYTHON_INSTALL_DIR}/fourws" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(fourws_python PROPERTIES
  OUTPUT_NAME _fourws
  LIBRARY_OUTPUT_DIRECTORY ${FOURWS_PYTHON_PACKAGE_DIR}
  INSTALL_RPATH "$ORIGIN/${_fourws_py_to_lib}")

# The pure-Python part, copied next to the module whenever it changes.
set(_fourws_py_outputs)
foreach(f __init__.py __init__.pyi py.typed)
  add_custom_command(OUTPUT ${FOURWS_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/fourws/${f}
            ${FOURWS_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fourws/${f})
  list(APPEND _fourws_py_outputs ${FOURWS_PYTHON_PACKAGE_DIR}/${f})
  install(FILES fourws/${f} DESTINATION ${FOURWS_PYTHON_INSTALL_DIR}/fourws)
endforeach()
add_custom_target(fourws_python_files DEPENDS ${_fourws_py_outputs})
add_dependencies(fourws_python fourws_python_files)
install(TARGETS fourws_python LIBRARY DESTINATION ${FOURWS_PYTHON_INSTALL_DIR}/fourws)
