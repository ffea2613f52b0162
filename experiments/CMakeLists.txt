# The experiments layer, in rooms, each its own library; a room links only the
# rooms below it, and its headers are on the include path of those above:
#   config/     slung_experiment_config: the configuration pipeline and structs
#   runtime/    slung_runtime: the Experiment interface and registry, RunContext,
#               RunToFile, ConfigOptions/BuildConfig, exit codes, stop signals,
#               SLUNG_TEST_HOLD, and the Subcommand interface
#   scenarios/  slung_scenarios: the experiments (demo/, hover/, sec5/, sec6/),
#               the shared slung-load and closed-loop diagrams, run diagnostics,
#               and builtin_experiments.cc, the one table of built-in experiments
#               (it defines ExperimentRegistry::Global())
#   campaign/   slung_campaign: `slung campaign` (handed the run entry point)
#   viewer/     slung_viewer: `slung view`
#   cli/        slung_cli: SlungMain, the subcommand table and the CLI's own
#               subcommands, on top of them all
# Headers are included by file name; a room sees only the folders of the rooms
# it links, so an upward include does not compile. slung_experiments links
# every room: what a program built on Slung links. The built-in experiments
# are an explicit table, so these are ordinary static libraries.
add_subdirectory(config)

add_library(slung_runtime
  runtime/config_options.cc
  runtime/experiment_registry.cc
  runtime/run_context.cc
  runtime/run_command.cc
  runtime/stop_signals.cc
  runtime/test_hold.cc
)
target_include_directories(slung_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/runtime)
target_link_libraries(slung_runtime PUBLIC slung_experiment_config slung_hdf5 slung_systems)

add_library(slung_scenarios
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
)
foreach(room IN ITEMS scenarios scenarios/demo scenarios/hover scenarios/sec5 scenarios/sec6)
  target_include_directories(slung_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${room})
endforeach()
target_link_libraries(slung_scenarios
  PUBLIC slung_runtime slung_primitives slung_plant slung_control slung_estimation
  PRIVATE ${Simbody_LIBRARIES})
target_include_directories(slung_scenarios PRIVATE ${Simbody_INCLUDE_DIR})

add_library(slung_campaign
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
target_include_directories(slung_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/campaign)
target_link_libraries(slung_campaign PUBLIC slung_scenarios CLI11::CLI11)

add_library(slung_viewer
  viewer/json_writer.cc
  viewer/view_data.cc
  viewer/campaign_data.cc
  viewer/view_command.cc
)
target_include_directories(slung_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
target_link_libraries(slung_viewer PUBLIC slung_runtime CLI11::CLI11)

add_library(slung_cli
  cli/slung_main.cc
  cli/subcommands.cc
  cli/run_subcommands.cc
  cli/config_flags.cc
  cli/plant_comparison.cc
  cli/check_gains_command.cc
  cli/inspect_command.cc
)
target_include_directories(slung_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(slung_cli PUBLIC slung_campaign slung_viewer slung_scenarios CLI11::CLI11)

add_library(slung_experiments INTERFACE)
target_link_libraries(slung_experiments INTERFACE slung_cli)

# The arrows, checked by the build: each room's whole archive, linked with
# only the rooms below it, leaves no symbol undefined, so a call into a room
# above fails to link (an include of one fails to compile: its folder is not
# on the include path).
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.24)
  foreach(room IN ITEMS runtime scenarios campaign viewer)
    add_executable(slung_${room}_link_check room_link_check.cc)
    target_link_libraries(slung_${room}_link_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,slung_${room}>")
  endforeach()
endif()

add_subdirectory(viewer)

add_executable(slung cli/main.cc)
target_link_libraries(slung PRIVATE slung_experiments)

if(benchmark_FOUND AND NOT SLUNG_SANITIZE)
  add_executable(slung_benchmark scenarios/plant_benchmark.cc)
  target_link_libraries(slung_benchmark PRIVATE slung_experiments benchmark::benchmark)
endif()
