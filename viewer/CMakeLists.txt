# The viewer page (viewer/src with three.js), bundled by esbuild into one HTML
# template in the build tree that `randcuts view` fills with a result's data.
# Needs Node.js and viewer/node_modules (`npm ci`, the set-up step); the
# bundling itself runs offline. Without them the build goes on with the
# viewer disabled (`view` then says how to enable it, its test is skipped).
set(RANDCUTS_VIEWER_ENABLED OFF PARENT_SCOPE)
# `npm ci` creates (and removing it deletes) node_modules/ in this folder,
# which changes the folder's time stamp: the next build then configures
# again and enables or disables the viewer.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT RANDCUTS_BUILD_VIEWER)
  message(STATUS "randcuts viewer: off (RANDCUTS_BUILD_VIEWER=OFF)")
  file(REMOVE ${RANDCUTS_VIEWER_TEMPLATE})
  return()
endif()
find_program(RANDCUTS_NODE NAMES node nodejs)
set(_modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
if(NOT RANDCUTS_NODE OR NOT EXISTS ${_modules}/esbuild/package.json OR NOT EXISTS ${_modules}/three/package.json)
  message(STATUS "randcuts viewer: disabled (needs Node.js and `npm ci` in ${CMAKE_CURRENT_SOURCE_DIR}; "
                 "scripts/demo.sh and scripts/test.sh run it)")
  file(REMOVE ${RANDCUTS_VIEWER_TEMPLATE})  # a page from an earlier build would be stale
  return()
endif()

file(GLOB _viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
set(_lock ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json)
if(EXISTS ${_modules}/.package-lock.json)
  list(APPEND _lock ${_modules}/.package-lock.json)  # re-bundle after every `npm ci`
endif()
add_custom_command(OUTPUT ${RANDCUTS_VIEWER_TEMPLATE}
  COMMAND ${RANDCUTS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${RANDCUTS_VIEWER_TEMPLATE}
  DEPENDS ${_viewer_sources} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${_lock}
  COMMENT "Bundling the viewer page (three.js, esbuild)"
  VERBATIM)
add_custom_target(randcuts_viewer ALL DEPENDS ${RANDCUTS_VIEWER_TEMPLATE})
set(RANDCUTS_VIEWER_ENABLED ON PARENT_SCOPE)
message(STATUS "randcuts viewer: ${RANDCUTS_VIEWER_TEMPLATE} (node ${RANDCUTS_NODE})")
if(RANDCUTS_INSTALL)
  install(FILES ${RANDCUTS_VIEWER_TEMPLATE} DESTINATION ${RANDCUTS_INSTALL_DATADIR}/viewer)
endif()
