# fourws::tracking: timed references from paths, the optimizing per-step tracker (Ipopt and
# NLopt solve the same program) and the baselines: what a robot links for its control loop.
# Depends on fourws::core only; Ipopt and NLopt stay private (headers in .cpp only).
add_library(fourws_tracking
  tracker_config.cpp
  reference_trajectory.cpp
  path_progress.cpp
  pose_estimator.cpp
  command_limits.cpp
  step_problem.cpp
  horizon_problem.cpp
  ipopt_step_solver.cpp
  nlopt_step_solver.cpp
  optimizing_tracker.cpp
  horizon_tracking.cpp
  direct_tracker.cpp
  swerve_tracker.cpp
  tracker.cpp
  fault_monitor.cpp
)
add_library(fourws::tracking ALIAS fourws_tracking)
set_target_properties(fourws_tracking PROPERTIES EXPORT_NAME tracking OUTPUT_NAME fourws_tracking)
target_include_directories(fourws_tracking PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fourws_tracking
  PUBLIC fourws::core
  PRIVATE $<BUILD_INTERFACE:PkgConfig::IPOPT> $<BUILD_INTERFACE:NLopt::nlopt>
          $<BUILD_INTERFACE:fourws_warnings>)
target_compile_features(fourws_tracking PUBLIC cxx_std_20)
install(TARGETS fourws_tracking EXPORT fourwsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
