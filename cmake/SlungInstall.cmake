# `cmake --install build --prefix P` installs Slung as a CMake package:
#   P/include/slung/<layer>/*.h       headers (#include "slung/<layer>/<header>.h")
#   P/include/slung/version.h         SLUNG_VERSION_* macros
#   P/lib/libslung_*.a, libslung_sundials.so, P/bin/slung
#   P/lib/cmake/Slung/                SlungConfig.cmake, SlungConfigVersion.cmake, SlungTargets.cmake
#   P/lib/python3.X/dist-packages/slung   the Python package with slung._core (bindings/CMakeLists.txt)
# find_package(Slung 0.3) then gives Slung::math, Slung::systems, Slung::primitives,
# Slung::hdf5, Slung::sundials, Slung::plant, Slung::control,
# Slung::estimation, Slung::experiment_config, the experiment rooms Slung::runtime,
# Slung::scenarios, Slung::campaign, Slung::viewer, Slung::cli, and Slung::experiments,
# which links them all (README: "Using Slung as a library").
#
# Headers include each other by file name ("leaf_system.h"), so every imported
# target carries include/ (for "slung/<layer>/...") and its layer's folder.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SLUNG_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Slung)

configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
               ${PROJECT_BINARY_DIR}/generated/slung/version.h @ONLY)
# In the tree only the CLI reads it; installed, it is include/slung/version.h.
target_include_directories(slung_runtime PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_include_directories(slung_cli PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_compile_features(slung_systems PUBLIC cxx_std_17)
install(FILES ${PROJECT_BINARY_DIR}/generated/slung/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slung)

# Makes `target` exportable as Slung::<export_name>: its in-tree include
# folders become build-tree only, and its headers (`headers`, default every
# *.h of `source_dir`) go to include/slung/<layer>/.
function(slung_export_library target export_name layer source_dir)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(interface_dirs
      "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
      "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slung/${layer}>")
  foreach(dir IN LISTS dirs)
    list(APPEND interface_dirs "$<BUILD_INTERFACE:${dir}>")
  endforeach()
  set_target_properties(${target} PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${interface_dirs}"
    EXPORT_NAME ${export_name})
  set(headers ${ARGN})
  if(NOT headers)
    file(GLOB headers CONFIGURE_DEPENDS ${source_dir}/*.h)
    # *_impl.h headers are private to a library's .cc files.
    list(FILTER headers EXCLUDE REGEX "_impl\\.h$")
  endif()
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slung/${layer})
endfunction()

# Installs the headers of `subdir` of a layer's `source_dir` under
# include/slung/<layer>/<subdir>/. Headers include each other flat ("imu.h") or
# relative to the layer ("stability/theorem1.h"), so the folder joins the
# target's installed include path as well.
function(slung_export_subdir target layer source_dir subdir)
  set_property(TARGET ${target} APPEND PROPERTY INTERFACE_INCLUDE_DIRECTORIES
               "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slung/${layer}/${subdir}>")
  file(GLOB headers CONFIGURE_DEPENDS ${source_dir}/${subdir}/*.h)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slung/${layer}/${subdir})
endfunction()

# SUNDIALS stays inside libslung_sundials.so: only ode_integrator.h (no
# SUNDIALS types) is installed, and the SUNDIALS archives it links are private.
slung_export_library(slung_sundials sundials sundials ${PROJECT_SOURCE_DIR}/src/sundials
                     ${PROJECT_SOURCE_DIR}/src/sundials/ode_integrator.h)
slung_export_library(slung_math math math ${PROJECT_SOURCE_DIR}/src/math)
slung_export_library(slung_systems systems systems ${PROJECT_SOURCE_DIR}/src)
slung_export_library(slung_primitives primitives primitives ${PROJECT_SOURCE_DIR}/src/primitives)
slung_export_library(slung_hdf5 hdf5 hdf5 ${PROJECT_SOURCE_DIR}/src/hdf5)
slung_export_library(slung_plant plant plant ${PROJECT_SOURCE_DIR}/plant)
slung_export_library(slung_control control control ${PROJECT_SOURCE_DIR}/control)
slung_export_library(slung_estimation estimation estimation ${PROJECT_SOURCE_DIR}/estimation)
# The experiments' rooms are a source layout: the headers of runtime/, scenarios/
# (with its experiment folders) and cli/ install flat into include/slung/experiments/,
# those of campaign/ and viewer/ into include/slung/experiments/{campaign,viewer}/.
slung_export_library(slung_experiment_config experiment_config experiments
                     ${PROJECT_SOURCE_DIR}/experiments/config)
slung_export_library(slung_runtime runtime experiments ${PROJECT_SOURCE_DIR}/experiments/runtime)
set(scenario_headers)
foreach(room IN ITEMS scenarios scenarios/demo scenarios/hover scenarios/sec5 scenarios/sec6)
  file(GLOB room_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/experiments/${room}/*.h)
  list(APPEND scenario_headers ${room_headers})
endforeach()
slung_export_library(slung_scenarios scenarios experiments ${PROJECT_SOURCE_DIR}/experiments/scenarios
                     ${scenario_headers})
slung_export_library(slung_campaign campaign experiments/campaign ${PROJECT_SOURCE_DIR}/experiments/campaign)
slung_export_library(slung_viewer viewer experiments/viewer ${PROJECT_SOURCE_DIR}/experiments/viewer)
slung_export_library(slung_cli cli experiments ${PROJECT_SOURCE_DIR}/experiments/cli)
# Slung::experiments: an INTERFACE target linking every room, with no header of its own.
set_target_properties(slung_experiments PROPERTIES EXPORT_NAME experiments)
slung_export_subdir(slung_plant plant ${PROJECT_SOURCE_DIR}/plant sensors)
slung_export_subdir(slung_plant plant ${PROJECT_SOURCE_DIR}/plant actuators)
slung_export_subdir(slung_plant plant ${PROJECT_SOURCE_DIR}/plant disturbances)
slung_export_subdir(slung_control control ${PROJECT_SOURCE_DIR}/control stability)

install(TARGETS slung_math slung_sundials slung_systems slung_primitives slung_hdf5 slung_plant
                slung_control slung_estimation slung_experiment_config slung_runtime slung_scenarios
                slung_campaign slung_viewer slung_cli slung_experiments
        EXPORT SlungTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The installed `slung` finds libslung_sundials.so next to it and keeps the
# link-time folders of its dependencies (Debian's HDF5 is not on the default path).
set_target_properties(slung PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}"
  INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS slung RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT SlungTargets NAMESPACE Slung:: DESTINATION ${SLUNG_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SlungConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/SlungConfig.cmake
                              INSTALL_DESTINATION ${SLUNG_INSTALL_CMAKEDIR})
# Compatibility: before 1.0 a minor release may change the API, so a request
# for 0.3 accepts 0.3.x (x >= the requested patch) and refuses 0.2 and 0.4.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/SlungConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/SlungConfig.cmake
              ${PROJECT_BINARY_DIR}/SlungConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/SlungBuildRules.cmake
        DESTINATION ${SLUNG_INSTALL_CMAKEDIR})
