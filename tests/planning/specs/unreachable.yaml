# A target 3 m away from a 1.2 m arm (tests/planning/CMakeLists.txt: wbp_ik_unreachable).
model: ../../../examples/ik/arm/arm6.urdf
fixed_base: true
solver: {name: ceres, restarts: 1}
constraints:
  - {type: position, name: tool_far_away, frame: tool, lower: [3, 0, 0.5], upper: [3, 0, 0.5]}
