# slung_hdf5: crash-safe HDF5 trajectory files and the logger system.
add_library(slung_hdf5
  hdf5_error.cc
  hdf5_attributes.cc
  hdf5_time_series.cc
  hdf5_file.cc
  hdf5_file_recovery.cc
  hdf5_reader.cc
  hdf5_inspector.cc
  hdf5_logger.cc
  hdf5_logger_builder.cc
)
target_include_directories(slung_hdf5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slung_hdf5 PUBLIC slung_systems HDF5::HDF5)
target_compile_definitions(slung_hdf5 PRIVATE
  SLUNG_VERSION="${PROJECT_VERSION}"
  SLUNG_GIT_SHA="${SLUNG_GIT_SHA}"
  SLUNG_GIT_DIRTY=${SLUNG_GIT_DIRTY}
)
