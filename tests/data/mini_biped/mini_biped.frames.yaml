# Sole centres and corners of mini_biped.urdf (foot axes; written by generate.py).
frames:
  - {name: right_sole, parent: right_foot, xyz: [0.03, 0, -0.06], rpy: [0, 0, 0]}
  - {name: right_sole_front_in, parent: right_foot, xyz: [0.12, 0.04, -0.06], rpy: [0, 0, 0]}
  - {name: right_sole_front_out, parent: right_foot, xyz: [0.12, -0.04, -0.06], rpy: [0, 0, 0]}
  - {name: right_sole_back_in, parent: right_foot, xyz: [-0.06, 0.04, -0.06], rpy: [0, 0, 0]}
  - {name: right_sole_back_out, parent: right_foot, xyz: [-0.06, -0.04, -0.06], rpy: [0, 0, 0]}
  - {name: left_sole, parent: left_foot, xyz: [0.03, 0, -0.06], rpy: [0, 0, 0]}
  - {name: left_sole_front_in, parent: left_foot, xyz: [0.12, -0.04, -0.06], rpy: [0, 0, 0]}
  - {name: left_sole_front_out, parent: left_foot, xyz: [0.12, 0.04, -0.06], rpy: [0, 0, 0]}
  - {name: left_sole_back_in, parent: left_foot, xyz: [-0.06, -0.04, -0.06], rpy: [0, 0, 0]}
  - {name: left_sole_back_out, parent: left_foot, xyz: [-0.06, 0.04, -0.06], rpy: [0, 0, 0]}
