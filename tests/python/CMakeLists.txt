# The Python bindings' pytest suites (docs/python.md), one CTest test per file, run with the
# interpreter the module was built for; registered only when the bindings are built.
if(NOT TARGET fourws_python)
  return()
endif()
foreach(suite kinematics robot_planning tracking simulation)
  add_test(NAME python.${suite}
           COMMAND ${FOURWS_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES
    TIMEOUT 300
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/python;FOURWS_SOURCE_DIR=${PROJECT_SOURCE_DIR};FOURWS_CLI=$<TARGET_FILE:fourws>")
endforeach()
