# tests for experiments
# A campaign test: it drives the `slung` executable (SLUNG_BINARY) as child
# processes and reads their HDF5 files, so it is labelled `integration`.
function(slung_campaign_test name)
  add_executable(${name} ${name}.cc)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
  target_link_libraries(${name} PRIVATE slung_hdf5 GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>")
  add_dependencies(${name} slung)
  gtest_discover_tests(${name} PROPERTIES LABELS integration)
endfunction()

add_executable(config_builder_test config_builder_test.cc)
target_include_directories(config_builder_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(config_builder_test PRIVATE slung_experiments GTest::gtest_main)
gtest_discover_tests(config_builder_test)

add_executable(config_optional_test config_optional_test.cc)
target_link_libraries(config_optional_test PRIVATE slung_experiments GTest::gtest_main)
gtest_discover_tests(config_optional_test)

add_executable(simbody_pendulum_test simbody_pendulum_test.cc)
target_include_directories(simbody_pendulum_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(simbody_pendulum_test PRIVATE slung_experiments GTest::gtest_main)
gtest_discover_tests(simbody_pendulum_test)

add_executable(slung_main_extension_test slung_main_extension_test.cc)
target_link_libraries(slung_main_extension_test PRIVATE slung_experiments GTest::gtest_main)
gtest_discover_tests(slung_main_extension_test)

# RunStatusOf, on the runtime room alone.
add_executable(run_status_test run_status_test.cc)
target_link_libraries(run_status_test PRIVATE slung_runtime GTest::gtest_main)
gtest_discover_tests(run_status_test)

# controller.type and OuterLoopRegistry, in process.
add_executable(outer_loop_registry_test outer_loop_registry_test.cc)
target_link_libraries(outer_loop_registry_test PRIVATE slung_experiments GTest::gtest_main)
gtest_discover_tests(outer_loop_registry_test)

# Runs the `slung` executable (exit codes, signals, files on disk).
add_executable(slung_cli_test slung_cli_test.cc)
target_include_directories(slung_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework
                           ${PROJECT_SOURCE_DIR}/experiments/runtime)
target_link_libraries(slung_cli_test PRIVATE slung_hdf5 GTest::gtest_main)
target_compile_definitions(slung_cli_test PRIVATE SLUNG_EXECUTABLE="$<TARGET_FILE:slung>")
add_dependencies(slung_cli_test slung)
gtest_discover_tests(slung_cli_test)

# Table-driven rejection of bad command lines and configurations by `slung`.
add_executable(cli_validation_test cli_validation_test.cc)
target_include_directories(cli_validation_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(cli_validation_test PRIVATE GTest::gtest_main)
target_compile_definitions(cli_validation_test PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>")
add_dependencies(cli_validation_test slung)
gtest_discover_tests(cli_validation_test)

# Same seed → bit-identical datasets; the seed changes only noise-driven ones.
find_program(SLUNG_H5DIFF h5diff REQUIRED)
add_executable(determinism_test determinism_test.cc)
target_include_directories(determinism_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(determinism_test PRIVATE slung_hdf5 GTest::gtest_main)
target_compile_definitions(determinism_test PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>"
                                                    SLUNG_H5DIFF="${SLUNG_H5DIFF}")
add_dependencies(determinism_test slung)
gtest_discover_tests(determinism_test)

# Integrator failures: exit code 3 and a complete file with a "failed: …" status.
add_executable(integrator_failure_test integrator_failure_test.cc)
target_include_directories(integrator_failure_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(integrator_failure_test PRIVATE slung_hdf5 GTest::gtest_main)
target_compile_definitions(integrator_failure_test PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>")
add_dependencies(integrator_failure_test slung)
gtest_discover_tests(integrator_failure_test)

# `slung check-gains` (Theorem 1): in-process runs of the command and its search.
add_executable(check_gains_test check_gains_test.cc)
target_include_directories(check_gains_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(check_gains_test PRIVATE slung_experiments GTest::gtest_main)
gtest_discover_tests(check_gains_test)

# `slung check-gains` through the executable; --json checked with Python.
add_executable(check_gains_cli_test check_gains_cli_test.cc)
target_include_directories(check_gains_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(check_gains_cli_test PRIVATE GTest::gtest_main)
target_compile_definitions(check_gains_cli_test PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>")
add_dependencies(check_gains_cli_test slung)
gtest_discover_tests(check_gains_cli_test PROPERTIES LABELS integration)
# `slung view`: decimation and JSON text (the pages are tested in tests/viewer).
add_executable(view_data_test view_data_test.cc)
target_link_libraries(view_data_test PRIVATE slung_experiments GTest::gtest_main)
gtest_discover_tests(view_data_test)
# Campaign specs: bad specs (exit 65 + key), the sampler's streams.
add_executable(campaign_spec_test campaign_spec_test.cc)
target_include_directories(campaign_spec_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(campaign_spec_test PRIVATE slung_experiments GTest::gtest_main)
target_compile_definitions(campaign_spec_test PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>")
add_dependencies(campaign_spec_test slung)
gtest_discover_tests(campaign_spec_test)
# The campaign's [fleet] distribution (in process, and one --plan-only of data/campaigns/fleets.toml).
add_executable(campaign_fleet_test campaign_fleet_test.cc)
target_include_directories(campaign_fleet_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(campaign_fleet_test PRIVATE slung_experiments GTest::gtest_main)
target_compile_definitions(campaign_fleet_test PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>"
                           SLUNG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(campaign_fleet_test slung)
gtest_discover_tests(campaign_fleet_test)

# Campaigns end to end (local and GNU parallel engines, resume after SIGINT and
# SIGKILL, reproducibility): child processes and GNU parallel, so `integration`.
slung_campaign_test(campaign_run_test)
# Incomplete campaigns (exit 75), bad -j, and the directory lock.
slung_campaign_test(campaign_fault_test)
# The plan's bounds (runs, free space), --dry-run / --plan-only, signals while planning (fault injection).
slung_campaign_test(campaign_plan_test)
# Hostile campaign directories and specs (quick: each row plans one run; bash and timeout).
slung_campaign_test(campaign_hostile_test)
# A full disk mid-campaign, then a resume; random stop signals, then a resume
# (both against a clean campaign's summary).
slung_campaign_test(campaign_disk_test)
slung_campaign_test(campaign_sweep_test)
# The local engine's worker mode against one process per run.
slung_campaign_test(campaign_worker_test)

# A real one-node Slurm cluster (scripts/slurm-up, slurm-down): the slurm
# engine's run files equal the local engine's.
add_executable(campaign_slurm_test campaign_slurm_test.cc)
target_include_directories(campaign_slurm_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(campaign_slurm_test PRIVATE slung_hdf5 GTest::gtest_main)
target_compile_definitions(campaign_slurm_test PRIVATE SLUNG_BINARY="$<TARGET_FILE:slung>"
                                                       SLUNG_SCRIPTS="${PROJECT_SOURCE_DIR}/scripts")
add_dependencies(campaign_slurm_test slung)
gtest_discover_tests(campaign_slurm_test PROPERTIES LABELS integration)
# Faults: special files, write failures, signals, runaway runs, size, hostile
# TOML, concurrent writers, late errors (each test runs many `slung` children).
# Signals and concurrent writers (fault_signal_test) hold each run at a known
# point (SLUNG_TEST_HOLD, experiments/runtime/test_hold.h).
foreach(t fault_test fault_signal_test)
  add_executable(${t} ${t}.cc)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
  target_link_libraries(${t} PRIVATE slung_experiments GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE SLUNG_EXECUTABLE="$<TARGET_FILE:slung>")
  add_dependencies(${t} slung)
  gtest_discover_tests(${t} PROPERTIES LABELS integration)
endforeach()

# The config schema: one field list per struct gives defaults, reader and keys.
add_executable(config_schema_test config_schema_test.cc)
target_link_libraries(config_schema_test PRIVATE slung_experiment_config GTest::gtest_main)
gtest_discover_tests(config_schema_test)

# controller.switch_guard in closed loop (Kane sec5 through the P3 switch, a few seconds).
add_executable(switch_guard_cli_test switch_guard_cli_test.cc)
target_include_directories(switch_guard_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
target_link_libraries(switch_guard_cli_test PRIVATE GTest::gtest_main)
target_compile_definitions(switch_guard_cli_test PRIVATE SLUNG_EXECUTABLE="$<TARGET_FILE:slung>"
                           SLUNG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(switch_guard_cli_test slung)
gtest_discover_tests(switch_guard_cli_test)
