# slung_sundials: the project's SUNDIALS 6 wrapper (CVODE BDF/Adams, ARKODE ERK).
#
# Shared library linked against SUNDIALS' *static* archives with every
# archive symbol hidden (-Wl,--exclude-libs,ALL, hidden visibility): only the
# SLUNG_SUNDIALS_API symbols of ode_integrator.h are exported. libSimTKmath.so
# exports an older SUNDIALS' N_V* symbols, and without the isolation one copy
# would bind to the other's functions in the same process.

set(_slung_sundials_archives cvode arkode nvecserial sunmatrixdense
    sunlinsoldense sunnonlinsolnewton sunnonlinsolfixedpoint generic)
set(_slung_sundials_archive_paths)
foreach(_name IN LISTS _slung_sundials_archives)
  find_library(SLUNG_SUNDIALS_${_name}_ARCHIVE NAMES libsundials_${_name}.a REQUIRED)
  list(APPEND _slung_sundials_archive_paths ${SLUNG_SUNDIALS_${_name}_ARCHIVE})
endforeach()
find_path(SLUNG_SUNDIALS_INCLUDE_DIR NAMES cvode/cvode.h arkode/arkode_erkstep.h REQUIRED)

add_library(slung_sundials SHARED
  ode_integrator.cc
  callback_guard.cc
  integrator_support.cc
  sundials_integrator_base.cc
  serial_vector_ops.cc
  cvode_integrator.cc
  arkode_erk_integrator.cc
)
set_target_properties(slung_sundials PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
)
target_include_directories(slung_sundials
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${SLUNG_SUNDIALS_INCLUDE_DIR}
)
# text_format.h and number_format.h (messages) are header-only and need Eigen's headers.
target_include_directories(slung_sundials PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/math)
target_link_libraries(slung_sundials PRIVATE ${_slung_sundials_archive_paths} Eigen3::Eigen m)
target_link_options(slung_sundials PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
