# slung_experiment_config: the configuration pipeline (TOML reading with
# bounds, ConfigBuilder's layering, the config structs of every experiment).
# It sees the plant, control and estimation layers, never the experiments or
# the CLI that use it.
add_library(slung_experiment_config
  config_builder.cc
  message_text.cc
  config_schema.cc
  config_text.cc
  toml_bounds.cc
  config_reader.cc
  scenario_config.cc
  lab_config.cc
  closed_loop_config.cc
  outer_loop_registry.cc
  stability_config.cc
)
target_include_directories(slung_experiment_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# toml++ disables std::to_chars for floats on GCC (old GCC lacked it; GCC 12 has
# it): enable it so configs print floats in shortest round-trip form (0.1, not
# 0.10000000000000001). PUBLIC: every translation unit including toml++ must agree.
target_compile_definitions(slung_experiment_config PUBLIC TOML_FLOAT_CHARCONV=1)
target_link_libraries(slung_experiment_config
  PUBLIC slung_hdf5 slung_systems slung_plant slung_control slung_estimation)
