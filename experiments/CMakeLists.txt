# slung_experiments: the experiment interface and registry, the configuration
# pipeline, the `slung` command line and the experiments themselves.
# The built-in experiments are an explicit table (builtin_experiments.cc), so
# this is an ordinary static library that programs built on Slung link.
add_library(slung_experiments
  experiment_registry.cc
  builtin_experiments.cc
  config_builder.cc
  toml_bounds.cc
  run_context.cc
  slung_main.cc
  simbody_pendulum.cc
  pd_controller.cc
  demo_experiment.cc
  config_reader.cc
  scenario_config.cc
  disturbance_source.cc
  plant_factory.cc
  slung_load_diagram.cc
  hover_perturbed_experiment.cc
  plant_comparison.cc
  lab_config.cc
  closed_loop_config.cc
  closed_loop_diagram.cc
  closed_loop_experiment.cc
  closed_loop_metrics.cc
  sec5_experiment.cc
  sec6_experiment.cc
  run_diagnostics.cc
  stability_config.cc
  check_gains_command.cc
  viewer/json_writer.cc
  viewer/view_data.cc
  viewer/campaign_data.cc
  viewer/view_command.cc
  campaign/campaign_spec.cc
  campaign/campaign_sampler.cc
  campaign/campaign_layout.cc
  campaign/campaign_engines.cc
  campaign/campaign_summary.cc
  campaign/campaign_command.cc
  campaign/campaign_worker.cc
  stop_signals.cc
  monitor_limits.cc
  sanity_monitor.cc
)
target_include_directories(slung_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
# toml++ disables std::to_chars for floats on GCC (old GCC lacked it; GCC 12 has
# it): enable it so configs print floats in shortest round-trip form (0.1, not
# 0.10000000000000001). PUBLIC: every translation unit including toml++ must agree.
target_compile_definitions(slung_experiments PUBLIC TOML_FLOAT_CHARCONV=1)
target_link_libraries(slung_experiments
  PUBLIC slung_hdf5 slung_systems slung_primitives slung_plant slung_control slung_estimation
         CLI11::CLI11
  PRIVATE ${Simbody_LIBRARIES})
target_include_directories(slung_experiments PRIVATE ${Simbody_INCLUDE_DIR})

add_subdirectory(viewer)

add_executable(slung main.cc)
target_link_libraries(slung PRIVATE slung_experiments)

if(benchmark_FOUND)
  add_executable(slung_benchmark plant_benchmark.cc)
  target_link_libraries(slung_benchmark PRIVATE slung_experiments benchmark::benchmark)
endif()
