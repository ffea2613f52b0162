# The README and docs/*.md run as a newcomer reads them: every runnable fenced
# block, in order, one test per page (label integration: they drive the CLI,
# the scripts and Python). The convention is in doc_blocks.py; a new page is
# picked up at the next configure, a new block at the next run.
add_test(NAME doc_blocks_convention
         COMMAND /usr/bin/python3 -m unittest -v test_doc_blocks
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(doc_blocks_convention PROPERTIES LABELS integration)
if(SLUNG_SANITIZE)
  return()  # the blocks run the Release binaries under build/
endif()
file(GLOB _pages CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(_page README.md ${_pages})
  get_filename_component(_stem ${_page} NAME_WE)
  string(TOLOWER "${_stem}" _stem)
  set(_require "")
  if(_page STREQUAL "README.md")
    set(_require --require scripts/demo)
  endif()
  add_test(NAME readme_blocks_${_stem}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_blocks.py
                   --repo ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR} ${_require} ${_page})
  set_tests_properties(readme_blocks_${_stem} PROPERTIES LABELS integration TIMEOUT 900)
endforeach()
