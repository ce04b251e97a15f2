# A spec with a misspelt field (tests/planning/CMakeLists.txt: wbp_ik_bad_spec).
model: ../../../examples/ik/arm/arm6.urdf
fixed_base: true
cost: {jionts: 1}
