# wbp::viewer — `wbp view`: one self-contained HTML page per plan or posture (docs/view.md).
# three.js and its OrbitControls come from Debian's libjs-three and are inlined into each page
# when it is written (WBP_THREE_JS_DIR); the page's own HTML and script are compiled in.
set(WBP_THREE_JS_DIR "/usr/share/javascript/three" CACHE PATH
    "libjs-three's folder (three.min.js, examples/js/controls/OrbitControls.js)")
if(NOT EXISTS "${WBP_THREE_JS_DIR}/three.min.js")
  message(WARNING "three.js not found in WBP_THREE_JS_DIR=${WBP_THREE_JS_DIR} (Debian package "
                  "libjs-three): `wbp view` will need --three-dir")
endif()

set(page_sources ${CMAKE_CURRENT_SOURCE_DIR}/page/view.html ${CMAKE_CURRENT_SOURCE_DIR}/page/view.js)
set(page_cc ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc)
add_custom_command(OUTPUT ${page_cc}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${page_cc} -DNAMESPACE=wbp::viewer
          "-DNAMES=kViewHtmlTemplate\;kViewScript" "-DFILES=${CMAKE_CURRENT_SOURCE_DIR}/page/view.html\;${CMAKE_CURRENT_SOURCE_DIR}/page/view.js"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${page_sources} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the viewer page")

add_library(wbp_viewer STATIC
  base64.cc
  mesh_triangles.cc
  mesh_decimation.cc
  robot_geometry.cc
  view_data.cc
  view_page.cc
  ${page_cc})
add_library(wbp::viewer ALIAS wbp_viewer)
set_target_properties(wbp_viewer PROPERTIES EXPORT_NAME viewer OUTPUT_NAME wbp_viewer)
target_include_directories(wbp_viewer PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${WBP_INCLUDE_INSTALL_DIR}>)
target_link_libraries(wbp_viewer
  PUBLIC wbp_core wbp_planning nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:wbp_options> assimp::assimp)
target_compile_definitions(wbp_viewer PRIVATE WBP_THREE_JS_DIR="${WBP_THREE_JS_DIR}")

# Not installed: a static library linked only into the `wbp` command.
