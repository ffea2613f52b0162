# The replay page's JavaScript bundle (three.js + the page code, by esbuild),
# built from web/ into ${CMAKE_BINARY_DIR}/share/slung/viewer.js, where
# `slung view` finds it (../share/slung/viewer.js next to bin/slung).
# `npm ci` installs the locked npm packages into the build tree once per
# change of the lockfile; the bundle is a build output, never committed.
# The sanitized build runs no viewer test (they are `integration`), so it
# skips the npm install and the bundle.
if(SLUNG_SANITIZE)
  return()
endif()
find_program(SLUNG_NPM npm)
set(SLUNG_VIEWER_NODE_DIR ${CMAKE_BINARY_DIR}/viewer-web CACHE INTERNAL "")
set(SLUNG_VIEWER_BUNDLE ${CMAKE_BINARY_DIR}/share/slung/viewer.js CACHE INTERNAL "")
if(NOT SLUNG_NPM)
  message(WARNING "npm not found: the `slung view` bundle is not built (scripts/install-deps installs npm)")
  return()
endif()
set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(node_dir ${SLUNG_VIEWER_NODE_DIR})
file(MAKE_DIRECTORY ${node_dir})
file(GLOB web_sources CONFIGURE_DEPENDS ${web}/src/*.js)
add_custom_command(
  OUTPUT ${node_dir}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E copy ${web}/package.json ${web}/package-lock.json ${node_dir}/
  COMMAND ${SLUNG_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${node_dir}/npm-ci.stamp
  WORKING_DIRECTORY ${node_dir}
  DEPENDS ${web}/package.json ${web}/package-lock.json
  COMMENT "npm ci (three, esbuild, playwright-core) into ${node_dir}"
  VERBATIM)
add_custom_command(
  OUTPUT ${SLUNG_VIEWER_BUNDLE}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${web}/src ${node_dir}/src
  COMMAND ${node_dir}/node_modules/.bin/esbuild ${node_dir}/src/main.js --bundle --minify
          --format=iife --target=es2020 --log-level=warning --outfile=${SLUNG_VIEWER_BUNDLE}
  DEPENDS ${node_dir}/npm-ci.stamp ${web_sources}
  COMMENT "Bundling the slung view page (esbuild)"
  VERBATIM)
add_custom_target(slung_viewer_bundle ALL DEPENDS ${SLUNG_VIEWER_BUNDLE})
# Installed next to bin/slung's ../share/slung, where `slung view` looks.
install(FILES ${SLUNG_VIEWER_BUNDLE} DESTINATION share/slung OPTIONAL)
