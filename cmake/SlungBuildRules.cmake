# The two build rules of a program that links Slung, checked when
# find_package(Slung) runs and again at the end of the configure step:
#
# 1. No NDEBUG. Debian's Simbody is built without NDEBUG and its headers change
#    class layouts under NDEBUG (SimTKcommon's StateImpl.h), so a translation
#    unit that sees Simbody headers with NDEBUG corrupts memory; Slung's
#    libraries are built without NDEBUG too. CMake's default Release and
#    RelWithDebInfo flags add -DNDEBUG.
# 2. SUNDIALS only through Slung::sundials. libSimTKmath.so exports an old
#    copy of SUNDIALS' N_V* symbols; libslung_sundials.so hides its own static
#    SUNDIALS. Linking another SUNDIALS into the process binds one copy's calls
#    to the other's functions.

function(_slung_fail_ndebug where)
  message(FATAL_ERROR
    "Slung: NDEBUG is defined (${where}). Code that links Slung must not define "
    "NDEBUG: Debian's Simbody, which Slung's plants link, was built without it, and its "
    "headers change class layouts under NDEBUG (SimTKcommon's StateImpl.h), so such a "
    "build corrupts memory at run time instead of failing. CMake's default "
    "CMAKE_CXX_FLAGS_RELEASE (\"-O3 -DNDEBUG\") and _RELWITHDEBINFO add it. Fix: optimize "
    "without NDEBUG, e.g. set(CMAKE_CXX_FLAGS_RELEASE \"-O2\") before find_package(Slung), "
    "or configure with -DCMAKE_CXX_FLAGS_RELEASE=-O2, and drop any NDEBUG from "
    "add_compile_definitions/target_compile_definitions.")
endfunction()

function(_slung_fail_sundials where)
  message(FATAL_ERROR
    "Slung: SUNDIALS is linked next to Slung (${where}). libSimTKmath.so (Simbody) "
    "exports an old copy of SUNDIALS' N_V* symbols, so a second SUNDIALS in the same "
    "process binds one copy's calls to the other's functions. Slung's integrators "
    "(CVODE, ARKODE) are reachable only through Slung::sundials (slung/sundials/"
    "ode_integrator.h), a shared library that hides its static SUNDIALS. Fix: use "
    "slung::sundials::OdeIntegrator, or build your SUNDIALS code the same way (a shared "
    "library linked with SUNDIALS' static archives and -Wl,--exclude-libs,ALL).")
endfunction()

# Fails if a compile definition in `defs` or an option in `opts` defines NDEBUG;
# the message starts with `defs_where` or `opts_where`.
function(_slung_check_ndebug defs opts defs_where opts_where)
  foreach(def IN LISTS defs)
    if(def MATCHES "(^|[^A-Za-z0-9_])NDEBUG([^A-Za-z0-9_]|$)")
      _slung_fail_ndebug("${defs_where} \"${def}\"")
    endif()
  endforeach()
  foreach(opt IN LISTS opts)
    if(opt MATCHES "^[-/]D[ ]*NDEBUG")
      _slung_fail_ndebug("${opts_where} \"${opt}\"")
    endif()
  endforeach()
endfunction()

# The compiler flags and directory properties of the calling directory.
function(slung_check_build_rules_now)
  set(_slung_flag_vars CMAKE_CXX_FLAGS)
  if(CMAKE_CONFIGURATION_TYPES)
    set(_slung_configs ${CMAKE_CONFIGURATION_TYPES})
  else()
    set(_slung_configs ${CMAKE_BUILD_TYPE})
  endif()
  foreach(_slung_config IN LISTS _slung_configs)
    string(TOUPPER "${_slung_config}" _slung_config)
    list(APPEND _slung_flag_vars CMAKE_CXX_FLAGS_${_slung_config})
  endforeach()
  foreach(_slung_var IN LISTS _slung_flag_vars)
    if(" ${${_slung_var}} " MATCHES "[ ][-/]D[ ]*NDEBUG[ =]")
      _slung_fail_ndebug("${_slung_var} = \"${${_slung_var}}\"")
    endif()
  endforeach()
  get_directory_property(_slung_defs COMPILE_DEFINITIONS)
  get_directory_property(_slung_opts COMPILE_OPTIONS)
  _slung_check_ndebug("${_slung_defs}" "${_slung_opts}" "directory COMPILE_DEFINITIONS contains"
                      "directory COMPILE_OPTIONS contains")
  foreach(_slung_target SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial
                        SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
    if(TARGET ${_slung_target})
      _slung_fail_sundials("the target ${_slung_target} exists")
    endif()
  endforeach()
endfunction()

# Every target of `dir` and its subdirectories that links a Slung:: target.
function(_slung_check_directory dir)
  get_directory_property(targets DIRECTORY "${dir}" BUILDSYSTEM_TARGETS)
  get_directory_property(dir_defs DIRECTORY "${dir}" COMPILE_DEFINITIONS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      continue()
    endif()
    get_target_property(libs ${target} LINK_LIBRARIES)
    if(NOT "${libs}" MATCHES "Slung::")
      continue()
    endif()
    if("${libs}" MATCHES "SUNDIALS::|(^|[;/])(lib)?sundials_(arkode|cvode|ida|kinsol|nvec|sunlinsol|sunmatrix|sunnonlinsol|generic)")
      _slung_fail_sundials("target ${target} links ${libs}")
    endif()
    get_target_property(defs ${target} COMPILE_DEFINITIONS)
    get_target_property(opts ${target} COMPILE_OPTIONS)
    _slung_check_ndebug("${defs};${dir_defs}" "${opts}"
                        "target ${target} is compiled with the definition"
                        "target ${target} is compiled with the option")
  endforeach()
  get_directory_property(subdirs DIRECTORY "${dir}" SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    _slung_check_directory("${subdir}")
  endforeach()
endfunction()

function(_slung_check_build_rules_deferred)
  slung_check_build_rules_now()
  _slung_check_directory("${CMAKE_SOURCE_DIR}")
endfunction()

# Repeats the checks once the whole project is configured, so that flags and
# targets defined after find_package(Slung) are checked too.
function(slung_check_build_rules_at_end)
  get_property(_slung_deferred GLOBAL PROPERTY _SLUNG_BUILD_RULES_DEFERRED)
  if(NOT _slung_deferred)
    set_property(GLOBAL PROPERTY _SLUNG_BUILD_RULES_DEFERRED TRUE)
    cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL _slung_check_build_rules_deferred)
  endif()
endfunction()
