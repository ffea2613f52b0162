# config_fuzzer: libFuzzer harness of the configuration pipeline (TOML text →
# ConfigBuilder → Errors → Experiment::Validate). Built only with
# -DSLUNG_FUZZ=ON and clang++; scripts/fuzz configures build-fuzz, adds
# -fsanitize=fuzzer-no-link to every translation unit (coverage feedback from
# the config code) and runs it.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SLUNG_FUZZ=ON needs clang++ (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ or use scripts/fuzz")
endif()
add_executable(config_fuzzer config_fuzzer.cc)
target_link_libraries(config_fuzzer PRIVATE slung_experiments)
target_compile_options(config_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
