add_executable(fourws_cli_tests
  test_maneuver_jsonl.cpp
  test_cli_parse.cpp
  test_plan_cli.cpp
  test_progress_line.cpp
)
target_link_libraries(fourws_cli_tests PRIVATE fourws_cli GTest::gtest_main fourws_warnings)
target_compile_definitions(fourws_cli_tests PRIVATE FOURWS_TEST_MAPS="${PROJECT_SOURCE_DIR}/maps")
gtest_discover_tests(fourws_cli_tests DISCOVERY_TIMEOUT 60)

# The main job end to end (about 12 s: plan, MuJoCo run, plots and the animation).
add_executable(fourws_demo_tests test_demo_cli.cpp)
target_link_libraries(fourws_demo_tests PRIVATE fourws_cli GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_demo_tests DISCOVERY_TIMEOUT 60)

# The binary's exit statuses and stream behaviour (maneuver-jsonl.md, "Errors").
add_test(NAME cli.maneuver_exit_codes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/maneuver_exit_codes.sh $<TARGET_FILE:fourws>)
