# The experiments layer, in rooms:
#   config/     slung_experiment_config: the configuration pipeline and structs
#   scenarios/  the experiments (demo/, hover/, sec5/, sec6/), the shared
#               slung-load and closed-loop diagrams, run diagnostics, and
#               builtin_experiments.cc, the one table of built-in experiments
#   cli/        the `slung` command line, exit codes, run context, registry
#   campaign/, viewer/  the `campaign` and `view` subcommands
# slung_experiments (scenarios, CLI, campaign, viewer) links the config
# library; the config library sees none of them. The built-in experiments are
# an explicit table, so this is an ordinary static library that programs built
# on Slung link.
add_subdirectory(config)

add_library(slung_experiments
  cli/config_options.cc
  cli/experiment_registry.cc
  cli/run_context.cc
  cli/run_command.cc
  cli/stop_signals.cc
  cli/test_hold.cc
  cli/plant_comparison.cc
  cli/check_gains_command.cc
  cli/inspect_command.cc
  cli/slung_main.cc
  scenarios/builtin_experiments.cc
  scenarios/plant_factory.cc
  scenarios/slung_load_diagram.cc
  scenarios/sanity_monitor.cc
  scenarios/run_diagnostics.cc
  scenarios/closed_loop_diagram.cc
  scenarios/closed_loop_experiment.cc
  scenarios/closed_loop_metrics.cc
  scenarios/action_outer_loop.cc
  scenarios/closed_loop_session.cc
  scenarios/demo/simbody_pendulum.cc
  scenarios/demo/pd_controller.cc
  scenarios/demo/demo_experiment.cc
  scenarios/hover/hover_perturbed_experiment.cc
  scenarios/sec5/sec5_experiment.cc
  scenarios/sec6/sec6_experiment.cc
  viewer/json_writer.cc
  viewer/view_data.cc
  viewer/campaign_data.cc
  viewer/view_command.cc
  campaign/campaign_spec.cc
  campaign/campaign_spec_fleet.cc
  campaign/campaign_sampler.cc
  campaign/campaign_layout.cc
  campaign/campaign_engines.cc
  campaign/campaign_summary.cc
  campaign/campaign_plan.cc
  campaign/campaign_command.cc
  campaign/campaign_worker.cc
)
set(SLUNG_EXPERIMENT_ROOMS cli scenarios scenarios/demo scenarios/hover scenarios/sec5
    scenarios/sec6 CACHE INTERNAL "experiments/ sub-folders whose headers are installed flat")
foreach(room IN LISTS SLUNG_EXPERIMENT_ROOMS)
  target_include_directories(slung_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${room})
endforeach()
target_include_directories(slung_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
target_link_libraries(slung_experiments
  PUBLIC slung_experiment_config slung_hdf5 slung_systems slung_primitives slung_plant
         slung_control slung_estimation CLI11::CLI11
  PRIVATE ${Simbody_LIBRARIES})
target_include_directories(slung_experiments PRIVATE ${Simbody_INCLUDE_DIR})

add_subdirectory(viewer)

add_executable(slung cli/main.cc)
target_link_libraries(slung PRIVATE slung_experiments)

if(benchmark_FOUND AND NOT SLUNG_SANITIZE)
  add_executable(slung_benchmark scenarios/plant_benchmark.cc)
  target_link_libraries(slung_benchmark PRIVATE slung_experiments benchmark::benchmark)
endif()
