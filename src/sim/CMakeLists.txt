# fourws::sim: the drivable 4WS4WD robot (actuators, slip, exact SE(2) integration) and the
# paper's ICR superposition rate z_p (Table 2), the Plant seam and the MuJoCo plant.
# Depends on fourws::core; MuJoCo is private (no MuJoCo header in a public header).
add_library(fourws_sim
  actuator_model.cpp
  actuators.cpp
  simulator.cpp
  circle_fit.cpp
  zp.cpp
  plant.cpp
  dynamics.cpp
  mjcf_model.cpp
  mujoco_plant.cpp
  sensors.cpp
  faults.cpp
)
add_library(fourws::sim ALIAS fourws_sim)
set_target_properties(fourws_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME fourws_sim)
target_link_libraries(fourws_sim PUBLIC fourws::core
                      PRIVATE mujoco::mujoco $<BUILD_INTERFACE:fourws_warnings>)
target_compile_features(fourws_sim PUBLIC cxx_std_20)
install(TARGETS fourws_sim EXPORT fourwsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
