# `cmake --build build --target doxygen` writes the API reference of the
# public, stable headers (docs/public-headers.md) into build/docs/html.
# Doxygen is optional (Debian package `doxygen`); warnings fail the target.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${PROJECT_BINARY_DIR}/docs/Doxyfile @ONLY)
  add_custom_target(doxygen
    COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/docs/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "API reference of the public headers -> ${PROJECT_BINARY_DIR}/docs/html"
    VERBATIM)
endif()

# Doxygen is in data/debian-packages.txt, so CI builds the reference too.
if(DOXYGEN_FOUND AND NOT SLUNG_SANITIZE)
  add_test(NAME doxygen_builds_without_warnings
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target doxygen)
  set_tests_properties(doxygen_builds_without_warnings PROPERTIES LABELS integration)
endif()
