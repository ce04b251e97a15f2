# A quick IK request for the LCM tests and the benchmark: the 6-dof arm puts its tool point at
# a target (examples/ik/arm_reach.yaml without the table and the gaze constraint).
model: ../../../examples/ik/arm/arm6.urdf
fixed_base: true
nominal:
  joints: {shoulder_pitch: 0.3, elbow: 1.2, wrist_pitch: 0.8}
cost: {joints: 1}
constraints:
  - type: position
    name: tool_at_target
    frame: tool
    lower: [0.5, 0.2, 0.35]
    upper: [0.5, 0.2, 0.35]
solver: {name: slsqp, max_iterations: 200, feasibility_tolerance: 1.0e-7}
