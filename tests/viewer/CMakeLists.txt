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

# `wbp view` on a posture (the humanoid's nominal state), and its error without --model.
add_test(NAME wbp_view_posture
  COMMAND wbp view ${PROJECT_SOURCE_DIR}/models/humanoid/nominal_state.json
          --model ${PROJECT_SOURCE_DIR}/models/humanoid/humanoid.urdf
          -o ${CMAKE_CURRENT_BINARY_DIR}/humanoid_posture.html)
set_tests_properties(wbp_view_posture PROPERTIES PASS_REGULAR_EXPRESSION
  "wrote .*humanoid_posture.html \\([0-9.]+ MB\\): 1 posture; robot from its visual geometry, 33 shapes")
add_test(NAME wbp_view_posture_needs_model
  COMMAND wbp view ${PROJECT_SOURCE_DIR}/models/humanoid/nominal_state.json
          -o ${CMAKE_CURRENT_BINARY_DIR}/no_model.html)
set_tests_properties(wbp_view_posture_needs_model PROPERTIES PASS_REGULAR_EXPRESSION
  "wbp: error: .*nominal_state.json: not a plan file .*a posture needs --model URDF")
