# Inverse kinematics (planning/): problem builder, spec files, sequences, the bundled examples.
wbp_add_test(test_ik_problem SOURCES test_ik_problem.cc LIBS wbp_planning)
wbp_add_test(test_ik_spec SOURCES test_ik_spec.cc LIBS wbp_planning)
wbp_add_test(test_ik_examples SOURCES test_ik_examples.cc LIBS wbp_planning fcl)
