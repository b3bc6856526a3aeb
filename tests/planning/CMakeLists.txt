# fourws::planning tests: every planner by name, outcomes, validity of the output paths
# re-checked independently, determinism, the inscribed-disk bound below every planned path.
add_executable(fourws_planning_tests
  test_planner_type.cpp
  test_path_planner.cpp
  test_planner_outcomes.cpp
  test_planner_cancel.cpp
  test_heading_profile.cpp
)
target_compile_definitions(fourws_planning_tests PRIVATE
  FOURWS_SHARED_MAPS_DIR="${PROJECT_SOURCE_DIR}/../shared/maps"
  FOURWS_PROJECT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_include_directories(fourws_planning_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fourws_planning_tests PRIVATE fourws::planning GTest::gtest_main fourws_warnings)
# Under the asan-ubsan preset: full malloc stacks through OMPL (built without frame pointers)
# so that tests/sanitizers/lsan.supp can name the known leak in OMPL's LazyPRM. Ignored
# without AddressSanitizer.
# The timed reference (fourws::tracking) through rounded corners.
add_executable(fourws_smoothed_reference_tests test_smoothed_reference.cpp)
target_include_directories(fourws_smoothed_reference_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fourws_smoothed_reference_tests PRIVATE FOURWS_PROJECT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_link_libraries(fourws_smoothed_reference_tests PRIVATE fourws::planning fourws::tracking GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_smoothed_reference_tests DISCOVERY_TIMEOUT 60)

gtest_discover_tests(fourws_planning_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")

# The CLI: bad input exits 2 with a message, a good plan exits 0 and writes the CSV.
if(TARGET fourws)
  add_test(NAME plan_cli.bad_map COMMAND sh -c "\"$0\" plan --map /nonexistent.yaml --start 1,1,0 --goal 2,2,0 --out /dev/null; test $? -eq 2" $<TARGET_FILE:fourws>)
  add_test(NAME plan_cli.bad_planner COMMAND sh -c "\"$0\" plan --map \"$1\" --start 1.5,1.5,0 --goal 5,5,0 --planner Nope --out /dev/null; test $? -eq 2" $<TARGET_FILE:fourws> ${PROJECT_SOURCE_DIR}/maps/open_field.yaml)
  add_test(NAME plan_cli.goal_in_wall COMMAND sh -c "\"$0\" plan --map \"$1\" --start 1.5,1.5,0 --goal 0.05,5,0 --out /dev/null; test $? -eq 2" $<TARGET_FILE:fourws> ${PROJECT_SOURCE_DIR}/maps/open_field.yaml)
  # --repeatable: the same CSV twice, and the JSON says so; a malformed --work exits 2.
  add_test(NAME plan_cli.repeatable COMMAND sh -c "for k in 1 2; do \"$0\" plan --map \"$1\" --start 1.5,1.5,0 --goal 18,13,90deg --repeatable --out \"$2.$k\" --json | grep -q '\"repeatable\": true' || exit 1; done; cmp \"$2.1\" \"$2.2\"" $<TARGET_FILE:fourws> ${PROJECT_SOURCE_DIR}/maps/open_field.yaml ${CMAKE_CURRENT_BINARY_DIR}/plan_cli_repeatable.csv)
  add_test(NAME plan_cli.bad_work COMMAND sh -c "\"$0\" plan --map \"$1\" --start 1.5,1.5,0 --goal 5,5,0 --work 10 --out /dev/null; test $? -eq 2" $<TARGET_FILE:fourws> ${PROJECT_SOURCE_DIR}/maps/open_field.yaml)
  # bench plan's default-plan rows by work counts: every row says it is repeatable.
  add_test(NAME bench_plan_cli.repeatable COMMAND sh -c "\"$0\" bench plan --motion-only --repeatable --runs 2 --scenarios doorway_crab > \"$1\" && test $(grep -c '  repeatable$' \"$1\") -eq 2" $<TARGET_FILE:fourws> ${CMAKE_CURRENT_BINARY_DIR}/bench_plan_repeatable.txt)
  add_test(NAME plan_cli.ok COMMAND sh -c "\"$0\" plan --map \"$1\" --start 1.5,1.5,0 --goal 18,13,90deg --out \"$2\" --json > /dev/null && head -1 \"$2\" | grep -qx 'x,y,yaw'" $<TARGET_FILE:fourws> ${PROJECT_SOURCE_DIR}/maps/open_field.yaml ${CMAKE_CURRENT_BINARY_DIR}/plan_cli_ok.csv)
endif()

# refinePath and planForRobot (fourws::plan_and_track): free, within the limits, sooner.
add_executable(fourws_path_refinement_tests test_path_refinement.cpp)
target_compile_definitions(fourws_path_refinement_tests PRIVATE FOURWS_PROJECT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_include_directories(fourws_path_refinement_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fourws_path_refinement_tests PRIVATE fourws::plan_and_track GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_path_refinement_tests DISCOVERY_TIMEOUT 60)
