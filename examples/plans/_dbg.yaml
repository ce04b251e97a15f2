constraints:
- axis:
  - 0
  - 0
  - 1
  frame: head_camera
  half_angle_deg: 15
  name: look_forward
  target_direction:
  - 1
  - 0
  - 0
  type: gaze_direction
- exclude:
  - - pelvis
    - l_lglut
  - - pelvis
    - r_lglut
  - - l_ufarm
    - l_wrist
  - - r_ufarm
    - r_wrist
  influence_distance: 0.08
  min_distance: 0.03
  name: self_collision
  type: collision_avoidance
- exclude:
  - - pelvis
    - l_lglut
  - - pelvis
    - r_lglut
  - - l_ufarm
    - l_wrist
  - - r_ufarm
    - r_wrist
  fractions:
  - 0.5
  influence_distance: 0.08
  min_distance: 0.03
  name: self_collision_between_knots
  type: collision_avoidance_between_knots
contacts:
- clearance: 0
  frame: l_foot_sole
  friction:
    cone: linear
    mu: 1.0
    torsion: 0.07
  kind: surface
  name: left_foot
  points:
  - - 0.12
    - 0.06
    - 0
  - - 0.12
    - -0.06
    - 0
  - - -0.12
    - 0.06
    - 0
  - - -0.12
    - -0.06
    - 0
  schedule:
  - - 5
    - 12
  surface:
    type: plane
- clearance: 0
  frame: r_foot_sole
  friction:
    cone: linear
    mu: 1.0
    torsion: 0.07
  kind: surface
  name: right_foot
  points:
  - - 0.12
    - 0.06
    - 0
  - - 0.12
    - -0.06
    - 0
  - - -0.12
    - 0.06
    - 0
  - - -0.12
    - -0.06
    - 0
  schedule: []
  surface:
    type: plane
cost:
  com_acceleration: 0.001
  force: 0.01
  posture:
    base_orientation: 10
    base_position: 10
    joints: 1
  velocity: 0.01
duration: 0.5
duration_tolerance: 0.1
knots: 20
model: ../../models/humanoid/humanoid.urdf
nominal: ../../models/humanoid/nominal_state.json
periodic:
  mirror:
    joints:
    - - l_leg_hpz
      - r_leg_hpz
      - -1
    - - l_leg_hpx
      - r_leg_hpx
      - -1
    - - l_leg_hpy
      - r_leg_hpy
      - 1
    - - l_leg_kny
      - r_leg_kny
      - 1
    - - l_leg_aky
      - r_leg_aky
      - 1
    - - l_leg_akx
      - r_leg_akx
      - -1
    - - l_arm_shz
      - r_arm_shz
      - -1
    - - l_arm_shx
      - r_arm_shx
      - -1
    - - l_arm_ely
      - r_arm_ely
      - 1
    - - l_arm_elx
      - r_arm_elx
      - -1
    - - l_arm_wry
      - r_arm_wry
      - 1
    - - l_arm_wrx
      - r_arm_wrx
      - -1
    - - l_arm_wry2
      - r_arm_wry2
      - 1
    - - back_bkz
      - back_bkz
      - -1
    - - back_bkx
      - back_bkx
      - -1
  stride:
  - 1.1
  - 0.0
  - 0.0
solver:
  max_seconds: 600
  name: ceres+ipopt
  tolerance: 1e-6
velocity:
- 2.2
- 0.0
- 0.0
