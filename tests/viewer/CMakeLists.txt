# Tests of viewer/ (`wbp view`): mesh reading and decimation, the view data, the page, and the
# page rendered in headless Chromium (tests/viewer/browser_test.py; never skipped).
wbp_add_test(test_mesh_decimation SOURCES test_mesh_decimation.cc LIBS wbp_viewer)
wbp_add_test(test_view_data SOURCES test_view_data.cc LIBS wbp_viewer wbp_synthetic_plans)
target_include_directories(test_view_data PRIVATE ${PROJECT_SOURCE_DIR})

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME wbp_view_browser
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py $<TARGET_FILE:wbp>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(wbp_view_browser PROPERTIES TIMEOUT 600)
