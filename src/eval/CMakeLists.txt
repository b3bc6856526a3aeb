# fourws::eval: the evaluation of trackers: the closed loop on a plant, its metrics, the
# analytic benchmark suite and the soak. Depends on fourws::tracking, fourws::sim and, for the
# soak's robot, fourws::config. A robot's control loop does not need it.
add_library(fourws_eval
  closed_loop.cpp
  measured_robot.cpp
  limit_audit.cpp
  suite_paths.cpp
  soak.cpp
  run_csv.cpp
  fault_injector.cpp
)
add_library(fourws::eval ALIAS fourws_eval)
set_target_properties(fourws_eval PROPERTIES EXPORT_NAME eval OUTPUT_NAME fourws_eval)
target_link_libraries(fourws_eval
  PUBLIC fourws::tracking fourws::sim fourws::config fourws::core
  PRIVATE $<BUILD_INTERFACE:fourws_warnings>)
target_compile_features(fourws_eval PUBLIC cxx_std_20)
install(TARGETS fourws_eval EXPORT fourwsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
