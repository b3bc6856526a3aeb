# fourws::eval tests: the tracker soak (limits, NaN answers, heap growth) on every shipped robot.
add_executable(fourws_eval_tests test_soak.cpp test_limit_audit.cpp test_closed_loop_plants.cpp
  test_faults.cpp)
target_compile_definitions(fourws_eval_tests PRIVATE
  FOURWS_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
target_include_directories(fourws_eval_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fourws_eval_tests PRIVATE fourws::eval GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_eval_tests DISCOVERY_TIMEOUT 60)
