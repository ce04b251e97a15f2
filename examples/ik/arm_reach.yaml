# Fixed-base IK example: the 6-dof arm of arm/arm6.urdf puts its tool point above a table,
# pointing straight down, without touching the table or itself.
#   wbp ik examples/ik/arm_reach.yaml -o arm_posture.json
model: arm/arm6.urdf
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
  - type: gaze_direction
    name: tool_points_down
    frame: tool
    axis: [0, 0, 1]
    target_direction: [0, 0, -1]
    half_angle_deg: 2
  - type: collision_avoidance
    name: no_collision
    min_distance: 0.02
    influence_distance: 0.08
    environment:
      - {name: table, box: [0.5, 0.8, 0.1], xyz: [0.6, 0.0, 0.2]}
solver: {name: slsqp, max_iterations: 500, feasibility_tolerance: 1.0e-7}
