# Closed-loop and plant-agreement tests of whole experiments (in memory).
foreach(name sec5_test sec6_test hover_test plant_agreement_test integrator_modes_test)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE slung_experiments GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endforeach()

add_executable(compare_cli_test compare_cli_test.cc)
target_link_libraries(compare_cli_test PRIVATE slung_hdf5 GTest::gtest_main)
target_compile_definitions(compare_cli_test PRIVATE SLUNG_EXECUTABLE="$<TARGET_FILE:slung>")
add_dependencies(compare_cli_test slung)
gtest_discover_tests(compare_cli_test)

# The run file's plant_formulation attribute (`slung run`, `slung compare`).
add_executable(plant_formulation_cli_test plant_formulation_cli_test.cc)
target_link_libraries(plant_formulation_cli_test PRIVATE slung_hdf5 GTest::gtest_main)
target_compile_definitions(plant_formulation_cli_test PRIVATE SLUNG_EXECUTABLE="$<TARGET_FILE:slung>")
add_dependencies(plant_formulation_cli_test slung)
gtest_discover_tests(plant_formulation_cli_test)

# Sec. VI with the lab models (Simbody flights: slow, labelled integration).
add_executable(sec6_lab_test sec6_lab_test.cc)
target_link_libraries(sec6_lab_test PRIVATE slung_experiments GTest::gtest_main)
target_compile_definitions(sec6_lab_test PRIVATE SLUNG_EXECUTABLE="$<TARGET_FILE:slung>")
add_dependencies(sec6_lab_test slung)
gtest_discover_tests(sec6_lab_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 LABELS integration)
