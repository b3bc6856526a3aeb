# fourws::tracking tests. The step-problem test reaches the internal headers in src/tracking.
add_executable(fourws_tracking_tests
  test_tracker_config.cpp
  test_reference_trajectory.cpp
  test_step_problem.cpp
  test_horizon_problem.cpp
  test_horizon_tracking.cpp
  test_command_limits.cpp
  test_trackers.cpp
  test_tracker_api.cpp
  test_pose_estimator.cpp
  test_fault_monitor.cpp
  test_slip_compensation.cpp
)
target_include_directories(fourws_tracking_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/tracking
  ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fourws_tracking_tests PRIVATE
  fourws::eval $<BUILD_INTERFACE:PkgConfig::IPOPT> $<BUILD_INTERFACE:NLopt::nlopt>
  GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_tracking_tests DISCOVERY_TIMEOUT 60)

# Heap allocations of Tracker::step (this binary interposes malloc: keep it on its own).
add_executable(fourws_tracker_allocation_tests test_tracker_allocation.cpp)
target_link_libraries(fourws_tracker_allocation_tests PRIVATE
  fourws::eval GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_tracker_allocation_tests DISCOVERY_TIMEOUT 60)

# Planned paths on the project maps (fourws::planning) tracked to their end.
add_executable(fourws_tracking_planned_tests test_planned_paths.cpp)
target_compile_definitions(fourws_tracking_planned_tests PRIVATE
  FOURWS_SHARED_MAPS_DIR="${PROJECT_SOURCE_DIR}/../shared/maps"
  FOURWS_PROJECT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_include_directories(fourws_tracking_planned_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fourws_tracking_planned_tests PRIVATE
  fourws::eval fourws::planning GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_tracking_planned_tests DISCOVERY_TIMEOUT 60)

# Recovery from offsets on every shipped robot (robots/*.yaml through fourws::config).
add_executable(fourws_tracker_recovery_tests test_tracker_recovery.cpp)
target_compile_definitions(fourws_tracker_recovery_tests PRIVATE
  FOURWS_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
target_link_libraries(fourws_tracker_recovery_tests PRIVATE
  fourws::eval GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_tracker_recovery_tests DISCOVERY_TIMEOUT 60)

# `fourws track` through the CLI library (the path CSV reader and the run folder).
if(TARGET fourws_cli)
  add_executable(fourws_track_cli_tests test_track_cli.cpp)
  target_compile_definitions(fourws_track_cli_tests PRIVATE
    FOURWS_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
  target_link_libraries(fourws_track_cli_tests PRIVATE fourws_cli GTest::gtest_main
    fourws_warnings)
  gtest_discover_tests(fourws_track_cli_tests DISCOVERY_TIMEOUT 60)
endif()
