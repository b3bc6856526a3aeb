add_executable(fourws_sim_tests
  test_actuator_model.cpp
  test_simulator.cpp
  test_circle_fit.cpp
  test_zp.cpp
  test_mujoco_plant.cpp
  test_sensors.cpp
)
target_link_libraries(fourws_sim_tests PRIVATE fourws::sim GTest::gtest_main fourws_warnings)
target_include_directories(fourws_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(fourws_sim_tests DISCOVERY_TIMEOUT 60)

# Own binary: it replaces the global operator new to count allocations.
add_executable(fourws_sim_alloc_tests test_allocation.cpp)
target_link_libraries(fourws_sim_alloc_tests PRIVATE fourws::sim GTest::gtest_main fourws_warnings)
gtest_discover_tests(fourws_sim_alloc_tests DISCOVERY_TIMEOUT 60)

if(TARGET fourws_cli)
  add_executable(fourws_sim_cli_tests test_sim_cli.cpp)
  target_link_libraries(fourws_sim_cli_tests PRIVATE fourws_cli GTest::gtest_main fourws_warnings)
  target_compile_definitions(fourws_sim_cli_tests PRIVATE FOURWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(fourws_sim_cli_tests DISCOVERY_TIMEOUT 60)
endif()
