# Tests of the robot models bundled in models/ (loaded with wbp's own loader and kinematics).
wbp_add_test(test_bundled_models SOURCES test_bundled_models.cc LIBS wbp::core fcl nlohmann_json::nlohmann_json)

# The committed URDF, frames and state files must be what models/tools/generate_models.py
# writes (skipped where Python 3 is absent; the script needs nothing beyond the standard library).
find_program(WBP_PYTHON3 python3)
if(WBP_PYTHON3)
  add_test(NAME test_models_generated_files_up_to_date
    COMMAND ${WBP_PYTHON3} ${PROJECT_SOURCE_DIR}/models/tools/generate_models.py --check)
endif()
