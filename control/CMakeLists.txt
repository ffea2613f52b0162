# slung_control: configuration, path, virtual control (outer loop), attitude reference and tracker (inner loop).
add_library(slung_control
  control_configuration.cc
  path_segment.cc
  path.cc
  path_following_gains.cc
  equilibrium_lift.cc
  virtual_control_law.cc
  outer_loop.cc
  path_following_controller.cc
  switch_guard.cc
  attitude_reference.cc
  attitude_loop_inputs.cc
  attitude_tracker.cc
  continuous_attitude_tracker.cc
  stability/theorem1.cc
  stability/theorem1_report.cc
  px4_attitude_controller.cc
)
target_include_directories(slung_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slung_control PUBLIC slung_math slung_systems slung_plant slung_estimation Eigen3::Eigen)
