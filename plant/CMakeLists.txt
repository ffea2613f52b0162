# slung_plant: the plant description, cable kinematics and the measurement
# struct, the Simbody plants and the Kane reduced model.
add_library(slung_plant
  cable_kinematics.cc
  slung_load_measurement.cc
  slung_load_description.cc
  slung_load_signals.cc
  slung_load_measurement_inputs.cc
  slung_load_plant_base.cc
  arrowhead_solve.cc
  kane_slung_load_model.cc
  kane_slung_load_equations.cc
  simbody_plant_base.cc
  simbody_plant_base_system.cc
  simbody_slung_load_plant.cc
  simbody_slung_load_plant_events.cc
  simbody_slung_load_forces.cc
  simbody_tree_plant.cc
  simbody_tree_events.cc
  simbody_tree_state.cc
  plant_registry.cc
  sensors/sensor_noise.cc
  sensors/motion_capture.cc
  sensors/imu.cc
  actuators/rotor_actuators.cc
  disturbances/disturbance_source.cc
)
target_include_directories(slung_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/sensors ${CMAKE_CURRENT_SOURCE_DIR}/actuators
  ${CMAKE_CURRENT_SOURCE_DIR}/disturbances)
target_link_libraries(slung_plant PUBLIC slung_math slung_systems Eigen3::Eigen)
# The Simbody plant hides Simbody behind a pimpl, so Simbody stays private.
target_include_directories(slung_plant PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(slung_plant PRIVATE ${Simbody_LIBRARIES})
