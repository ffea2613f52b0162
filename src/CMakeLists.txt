# slung_systems: the Drake-style systems framework, the Simulator and the
# format-free field lists (name_value.h) every layer's config structs use.
add_library(slung_systems
  signal_info.cc
  context.cc
  system.cc
  leaf_system.cc
  diagram.cc
  diagram_builder.cc
  simulator.cc
  simulator_steps.cc
  memory_record.cc
  name_value.cc
)
target_include_directories(slung_systems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slung_systems PUBLIC slung_math slung_sundials Eigen3::Eigen)

add_subdirectory(primitives)
add_subdirectory(hdf5)
