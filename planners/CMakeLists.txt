# fourws::planning: OMPL planning of the footprint on occupancy grids. OMPL headers appear only
# in the .cpp files here; the public headers (include/fourws/planning) are OMPL-free.
add_library(fourws_planning
  planner_factory.cpp
  ompl_setup.cpp
  path_planner.cpp
  restarting_planner.cpp
  fixed_heading_path.cpp
  grid_search.cpp
  turning_radius.cpp
  benchmark_suite.cpp
  corner_smoothing.cpp
  heading_profile.cpp
  pose_path_check.cpp
)
add_library(fourws::planning ALIAS fourws_planning)
set_target_properties(fourws_planning PROPERTIES EXPORT_NAME planning OUTPUT_NAME fourws_planning)
target_include_directories(fourws_planning PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# fourws_ompl is an IMPORTED target of this project (not exportable): linked through
# BUILD_INTERFACE, so an installed static fourws::planning needs libompl on the consumer's link
# line (see the report / FourwsInstall.cmake).
target_link_libraries(fourws_planning
  PUBLIC fourws::maps fourws::core
  PRIVATE $<BUILD_INTERFACE:fourws_ompl> $<BUILD_INTERFACE:fourws_warnings>)
install(TARGETS fourws_planning EXPORT fourwsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
