# Inverse kinematics (planning/): problem builder, spec files, sequences, the bundled examples.
wbp_add_test(test_ik_problem SOURCES test_ik_problem.cc LIBS wbp_planning)
wbp_add_test(test_ik_spec SOURCES test_ik_spec.cc LIBS wbp_planning)
wbp_add_test(test_ik_examples SOURCES test_ik_examples.cc LIBS wbp_planning fcl)
wbp_add_test(test_ik_natural_feet SOURCES test_ik_natural_feet.cc LIBS wbp_planning)
wbp_add_test(test_ik_sequence_scaling SOURCES test_ik_sequence_scaling.cc LIBS wbp_planning)

# `wbp ik` end to end: exit codes 0 (solved, posture written), 1 (bad input, one error line),
# 2 (failed solve, report printed).
set(WBP_IK_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_wbp_ik.cmake)
set(WBP_IK_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/ik)
add_test(NAME wbp_ik_humanoid_reach COMMAND ${CMAKE_COMMAND} -DWBP=$<TARGET_FILE:wbp>
  "-DARGS=${WBP_IK_EXAMPLES}/humanoid_reach.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/reach.json"
  -DCODE=0 "-DREGEX=solved by ceres.*independent check.*wrote" -P ${WBP_IK_SCRIPT})
add_test(NAME wbp_ik_arm_sequence COMMAND ${CMAKE_COMMAND} -DWBP=$<TARGET_FILE:wbp>
  "-DARGS=${WBP_IK_EXAMPLES}/arm_sequence.yaml;--solver;ceres+slsqp"
  -DCODE=0 "-DREGEX=posture 2 \\(t = 1 s\\): solved" -P ${WBP_IK_SCRIPT})
add_test(NAME wbp_ik_bad_solver COMMAND ${CMAKE_COMMAND} -DWBP=$<TARGET_FILE:wbp>
  "-DARGS=${WBP_IK_EXAMPLES}/arm_reach.yaml;--solver;snopt" -DCODE=1
  "-DREGEX=wbp: error: .*unknown solver" -DSTDERR_LINES=1 -P ${WBP_IK_SCRIPT})
add_test(NAME wbp_ik_bad_spec COMMAND ${CMAKE_COMMAND} -DWBP=$<TARGET_FILE:wbp>
  "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/specs/bad_field.yaml" -DCODE=1
  "-DREGEX=wbp: error: .*bad_field.yaml:4: cost.jionts: unknown field" -DSTDERR_LINES=1
  -P ${WBP_IK_SCRIPT})
add_test(NAME wbp_ik_unreachable COMMAND ${CMAKE_COMMAND} -DWBP=$<TARGET_FILE:wbp>
  "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/specs/unreachable.yaml" -DCODE=2
  "-DREGEX=FAILED.*tool_far_away .*VIOLATED.*independent check: .*FAILED.*tool_far_away \\(position\\) violated by [0-9.e+-]+ .*wbp: error: IK failed"
  -P ${WBP_IK_SCRIPT})
# A clearance the model's own pairs make infeasible: named in a warning before the solve.
add_test(NAME wbp_ik_close_pairs COMMAND ${CMAKE_COMMAND} -DWBP=$<TARGET_FILE:wbp>
  "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/specs/ik_close_pairs.yaml" -DCODE=2
  "-DREGEX=wbp: warning: [^\n]*ik_close_pairs.yaml: 4 robot collision pairs are within their clearance at the nominal posture: [^\n]*pelvis_collision / l_lglut_collision 0.015 m [^\n]*l_ufarm_collision / l_wrist_collision 0.03 m[^\n]*under the entry's `exclude`.*wbp: error: IK failed"
  -P ${WBP_IK_SCRIPT})
# Feet fixed the natural way (position + orientation at 1e-3 rad) and by frame_pose: solved,
# and reported solved only with the independent check passed at the spec's tolerance.
foreach(feet natural frame_pose)
  foreach(backend ceres ipopt)
    add_test(NAME wbp_ik_feet_${feet}_${backend} COMMAND ${CMAKE_COMMAND} -DWBP=$<TARGET_FILE:wbp>
      "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/specs/feet_${feet}.yaml;--solver;${backend}" -DCODE=0
      "-DREGEX=solved by ${backend}.*independent check: worst [0-9.e+-]+ \\(m or rad\\), tolerance 1.000e-06: passed"
      -P ${WBP_IK_SCRIPT})
  endforeach()
endforeach()

# Trajectory plans: the plan file, the independent checker, playback and CSV export, and
# `wbp check` / `wbp export` end to end. The synthetic plans satisfy the formulation exactly.
add_library(wbp_synthetic_plans STATIC synthetic_plans.cc)
target_link_libraries(wbp_synthetic_plans PUBLIC wbp_planning PRIVATE wbp_options)
target_compile_definitions(wbp_synthetic_plans PRIVATE WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wbp_add_test(test_plan_io SOURCES test_plan_io.cc
  LIBS wbp_synthetic_plans nlohmann_json::nlohmann_json)
wbp_add_test(test_plan_check SOURCES test_plan_check.cc LIBS wbp_synthetic_plans)
wbp_add_test(test_plan_playback SOURCES test_plan_playback.cc LIBS wbp_synthetic_plans)
wbp_add_test(test_plan_cli SOURCES test_plan_cli.cc
  LIBS wbp_synthetic_plans nlohmann_json::nlohmann_json)
target_compile_definitions(test_plan_cli PRIVATE WBP_EXE="$<TARGET_FILE:wbp>")
add_dependencies(test_plan_cli wbp)

# Trajectory planning: the spec reader, the running cost, the planner and `wbp plan`.
wbp_add_test(test_trajectory_spec SOURCES test_trajectory_spec.cc LIBS wbp_planning)
target_compile_definitions(test_trajectory_spec PRIVATE WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wbp_add_test(test_trajectory_cost SOURCES test_trajectory_cost.cc LIBS wbp_planning)
wbp_add_test(test_trajectory_planner SOURCES test_trajectory_planner.cc LIBS wbp_planning)
target_compile_definitions(test_trajectory_planner PRIVATE WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wbp_add_test(test_trajectory_guess_from_plan SOURCES test_trajectory_guess_from_plan.cc
  LIBS wbp_planning)
target_compile_definitions(test_trajectory_guess_from_plan PRIVATE
  WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `wbp plan` on the example specs, then `wbp check` on the plans it wrote; a bad and an
# infeasible spec. The small gaits (walking and running trot, the jump) run in the default
# suite; the bound, the gallop and the robots of ../shared/models are labelled `long`
# (`ctest -L long` runs only them, `ctest -LE long` leaves them out).
wbp_add_test(test_plan_examples SOURCES test_plan_examples.cc
  LIBS wbp_planning nlohmann_json::nlohmann_json)
target_compile_definitions(test_plan_examples PRIVATE WBP_EXE="$<TARGET_FILE:wbp>")
add_dependencies(test_plan_examples wbp)
set_tests_properties(test_plan_examples PROPERTIES TIMEOUT 300)
# wbp_add_test registers the whole binary: keep the long ones out of the default entry.
set_property(TEST test_plan_examples PROPERTY ENVIRONMENT GTEST_FILTER=-*.Long*)
add_test(NAME test_plan_examples_long COMMAND test_plan_examples --gtest_filter=*.Long*)
set_tests_properties(test_plan_examples_long PROPERTIES LABELS long TIMEOUT 900)

# Numerical faults through `wbp ik` / `wbp plan`: a plugin returning NaN/Inf at chosen points,
# singular configurations.
add_library(wbp_numerical_fault_plugin MODULE numerical_fault_plugin.cc)
target_link_libraries(wbp_numerical_fault_plugin PRIVATE wbp_constraints wbp_options)
wbp_add_test(test_numerical_faults SOURCES test_numerical_faults.cc
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_numerical_faults PRIVATE WBP_EXE="$<TARGET_FILE:wbp>"
  WBP_FAULT_PLUGIN="$<TARGET_FILE:wbp_numerical_fault_plugin>")
target_include_directories(test_numerical_faults PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_numerical_faults wbp wbp_numerical_fault_plugin)
