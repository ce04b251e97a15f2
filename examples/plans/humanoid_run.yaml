# Run: the bundled humanoid (150 kg) runs at 2 m/s with a 2 m stride (the original set-up):
# this is half a stride, 1 m in 0.5 s with N = 20 knots, a flight phase before and after the
# left foot's stance (knots 5 to 12), ending in the mirror image of its start (left and right
# swapped, `periodic` with the sagittal mirror). The head camera looks within 15 degrees of
# forward at every knot; every pair of collision shapes of non-adjacent bodies (but the four
# excluded below) stays 3 cm apart at every knot and half-way through every time step
# (q[k-1] (+) h[k] v[k] / 2).
#   wbp plan examples/plans/humanoid_run.yaml -o run.json
model: ../../models/humanoid/humanoid.urdf
nominal: ../../models/humanoid/nominal_state.json
knots: 20
duration: 0.5
duration_tolerance: 0.1
velocity: [2.0, 0, 0]
# The soles are surface contacts: force and torque at the sole's centre, the centre of pressure
# in the corners' hull, and the torque about the normal within 0.07 m times the normal force
# (torsion: mu times the mean distance of the 0.24 x 0.12 m sole from its centre, 0.071 m, the
# moment of a uniform pressure sliding about the centre).
contacts:
  - name: left_foot
    frame: l_foot_sole
    points: [[0.12, 0.06, 0], [0.12, -0.06, 0], [-0.12, 0.06, 0], [-0.12, -0.06, 0]]
    kind: surface
    surface: {type: plane}
    friction: {mu: 1.0, cone: linear, torsion: 0.07}
    schedule: [[5, 12]]
    clearance: 0
  - name: right_foot
    frame: r_foot_sole
    points: [[0.12, 0.06, 0], [0.12, -0.06, 0], [-0.12, 0.06, 0], [-0.12, -0.06, 0]]
    kind: surface
    surface: {type: plane}
    friction: {mu: 1.0, cone: linear, torsion: 0.07}
    schedule: []
    clearance: 0
periodic:
  stride: [1.0, 0, 0]
  mirror:
    joints: [[l_leg_hpz, r_leg_hpz, -1], [l_leg_hpx, r_leg_hpx, -1], [l_leg_hpy, r_leg_hpy, 1],
             [l_leg_kny, r_leg_kny, 1], [l_leg_aky, r_leg_aky, 1], [l_leg_akx, r_leg_akx, -1],
             [l_arm_shz, r_arm_shz, -1], [l_arm_shx, r_arm_shx, -1], [l_arm_ely, r_arm_ely, 1],
             [l_arm_elx, r_arm_elx, -1], [l_arm_wry, r_arm_wry, 1], [l_arm_wrx, r_arm_wrx, -1],
             [l_arm_wry2, r_arm_wry2, 1], [back_bkz, back_bkz, -1], [back_bkx, back_bkx, -1]]
# Both collision entries exclude the four pairs of the model that are within 3 cm at every
# posture (5,000 random joint postures within the limits never move them apart): each hip's
# lower glute cylinder sits 1.5 cm under the pelvis box and each forearm 3 cm from its wrist.
# Kept in, they make the clearance infeasible at every knot; `wbp plan` names such pairs.
constraints:
  - {type: gaze_direction, name: look_forward, frame: head_camera, axis: [0, 0, 1],
     target_direction: [1, 0, 0], half_angle_deg: 15}
  - {type: collision_avoidance, name: self_collision, min_distance: 0.03,
     influence_distance: 0.08,
     exclude: [[pelvis, l_lglut], [pelvis, r_lglut], [l_ufarm, l_wrist], [r_ufarm, r_wrist]]}
  - {type: collision_avoidance_between_knots, name: self_collision_between_knots,
     fractions: [0.5], min_distance: 0.03, influence_distance: 0.08,
     exclude: [[pelvis, l_lglut], [pelvis, r_lglut], [l_ufarm, l_wrist], [r_ufarm, r_wrist]]}
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
solver: {name: ceres+ipopt, max_seconds: 600, tolerance: 1e-6}
