# Example programs; each is built with the project and run by CTest so that it stays true.
add_executable(fourws-example-plan-and-track plan_and_track.cpp)
target_link_libraries(fourws-example-plan-and-track PRIVATE fourws::plan_and_track fourws_warnings)
target_compile_definitions(fourws-example-plan-and-track PRIVATE
  "FOURWS_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
if(FOURWS_BUILD_TESTS)
  add_test(NAME examples.plan_and_track COMMAND fourws-example-plan-and-track)
  set_tests_properties(examples.plan_and_track PROPERTIES TIMEOUT 300)
endif()

# The Python example (docs/python.md), with the bindings when they are built.
if(FOURWS_BUILD_TESTS AND TARGET fourws_python)
  add_test(NAME examples.python.plan_and_track
           COMMAND ${FOURWS_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/plan_and_track.py
                   --out ${CMAKE_CURRENT_BINARY_DIR}/plan_and_track_python.png)
  set_tests_properties(examples.python.plan_and_track PROPERTIES
    TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
