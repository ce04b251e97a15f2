# A sequence of IK postures (one per time sample) for the arm of arm/arm6.urdf: the tool point
# visits three points above the table, pointing down throughout. Each posture is seeded with
# the previous solution; entries with a `time` span apply to the samples inside it, and
# fixed_orientation relates each posture to the first one (kept as a fixed block).
#   wbp ik examples/ik/arm_sequence.yaml -o arm_sequence.json
model: arm/arm6.urdf
fixed_base: true
nominal:
  joints: {shoulder_pitch: 0.3, elbow: 1.2, wrist_pitch: 0.8}
cost: {joints: 1}
samples: [0.0, 0.5, 1.0]
constraints:
  - {type: position, name: start, frame: tool, time: [0, 0],
     lower: [0.5, 0.2, 0.35], upper: [0.5, 0.2, 0.35]}
  - {type: position, name: middle, frame: tool, time: [0.5, 0.5],
     lower: [0.55, 0.0, 0.35], upper: [0.55, 0.0, 0.35]}
  - {type: position, name: end, frame: tool, time: [1, 1],
     lower: [0.5, -0.2, 0.35], upper: [0.5, -0.2, 0.35]}
  - {type: gaze_direction, name: tool_points_down, frame: tool, axis: [0, 0, 1],
     target_direction: [0, 0, -1], half_angle_deg: 2}
  # Relates postures: the tool keeps the orientation it has at the first sample.
  - {type: fixed_orientation, name: same_tool_orientation, frame: tool}
  - type: collision_avoidance
    name: no_collision
    min_distance: 0.02
    influence_distance: 0.08
    environment:
      - {name: table, box: [0.5, 0.8, 0.1], xyz: [0.6, 0.0, 0.2]}
solver: {name: ceres, feasibility_tolerance: 1.0e-7}
