# fourws::plan_and_track: the library facade (plan with OMPL, time, track, simulate) that a
# robotics application links; it brings every other fourws library with it.
add_library(fourws_plan_and_track plan_and_track.cpp path_refinement.cpp)
add_library(fourws::plan_and_track ALIAS fourws_plan_and_track)
set_target_properties(fourws_plan_and_track PROPERTIES EXPORT_NAME plan_and_track)
target_link_libraries(fourws_plan_and_track
  PUBLIC fourws::eval fourws::config fourws::planning fourws::tracking fourws::maps fourws::sim
         fourws::core
  PRIVATE $<BUILD_INTERFACE:fourws_warnings>)
install(TARGETS fourws_plan_and_track EXPORT fourwsTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
