# fourws-bench-planning: cost of the footprint collision check and the lower bound.
add_executable(fourws-bench-planning bench_collision.cpp)
target_compile_definitions(fourws-bench-planning PRIVATE
  FOURWS_SHARED_MAPS_DIR="${PROJECT_SOURCE_DIR}/../shared/maps"
  FOURWS_PROJECT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_link_libraries(fourws-bench-planning PRIVATE fourws::maps benchmark::benchmark fourws_warnings)

# fourws-plan-quality: planners x scenarios x seeds through PathPlanner::plan (length ratio to
# the lower bound, first-solution and total time): the measurement behind the default planner.
add_executable(fourws-plan-quality plan_quality.cpp)
target_compile_definitions(fourws-plan-quality PRIVATE
  FOURWS_SHARED_MAPS_DIR="${PROJECT_SOURCE_DIR}/../shared/maps"
  FOURWS_PROJECT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_link_libraries(fourws-plan-quality PRIVATE fourws::planning fourws_warnings)

# fourws-bench-map-scale: load + checker preparation per cell at 1, 4 and 16 M cells.
add_executable(fourws-bench-map-scale bench_map_scale.cpp)
target_link_libraries(fourws-bench-map-scale PRIVATE fourws::planning benchmark::benchmark fourws_warnings)

# fourws-motion-breakdown: where one scenario's reference time goes (legs, dwells, speed caps).
add_executable(fourws-motion-breakdown motion_breakdown.cpp)
target_compile_definitions(fourws-motion-breakdown PRIVATE FOURWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fourws-motion-breakdown PRIVATE fourws::plan_and_track fourws_warnings)

# fourws-heading-starts: the heading search's junction charge and planForRobot's two
# refinement starts, on the same positions with a fixed number of timed references.
add_executable(fourws-heading-starts heading_starts.cpp)
target_compile_definitions(fourws-heading-starts PRIVATE
  FOURWS_SHARED_MAPS_DIR="${PROJECT_SOURCE_DIR}/../shared/maps"
  FOURWS_PROJECT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_link_libraries(fourws-heading-starts PRIVATE fourws::plan_and_track fourws_warnings)
