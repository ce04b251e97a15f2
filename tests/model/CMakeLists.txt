# Tests of core/model: URDF loading (with its errors and the Drake dialect), package paths,
# frames files, inertia operations, robot-state JSON and the shared real robot models.
foreach(test urdf_loader urdf_errors urdf_inertia_checks urdf_mimic urdf_scale urdf_drake_dialect urdf_visual
        package_path frames_file inertia robot_state)
  wbp_add_test(test_${test} SOURCES test_${test}.cc LIBS wbp_core)
endforeach()
wbp_add_test(test_shared_models SOURCES test_shared_models.cc
  LIBS wbp_core nlohmann_json::nlohmann_json)
