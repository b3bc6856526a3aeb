# The fourws command-line tool. Subcommand logic that tests exercise lives in the internal
# library fourws_cli; main.cpp only wires the subcommands together.
add_library(fourws_cli STATIC
  cli_parse.cpp
  run_folder.cpp
  plant_options.cpp
  progress_line.cpp
  maneuver_jsonl.cpp
  maneuver_command.cpp
  demo_command.cpp
  simulate_command.cpp
  zp_command.cpp
  figures_command.cpp
  robot_command.cpp
  plan_command.cpp
  bench_plan_command.cpp
  track_command.cpp
  bench_track_command.cpp
  replay_command.cpp
  bench_soak_command.cpp
  bench_faults_command.cpp
)
# Commands find scripts/*.py (plots, figures) and robots/, maps/ in the source tree, and run
# them with Debian's python3 (matplotlib).
target_compile_definitions(fourws_cli PRIVATE
  "FOURWS_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"" "FOURWS_PYTHON=\"${FOURWS_PYTHON}\"")
target_include_directories(fourws_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fourws_cli
  PUBLIC fourws::core fourws::io fourws::sim fourws::tracking fourws::planning fourws::config
         fourws::eval fourws::plan_and_track nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE fourws_warnings)

add_executable(fourws main.cpp)
target_link_libraries(fourws PRIVATE fourws_cli fourws_warnings)
