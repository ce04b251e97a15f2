#!/usr/bin/env python3
"""Writes mini_biped.urdf, mini_biped.frames.yaml and nominal_state.json in this folder.

A second, small humanoid written for the tests (issue 10: the walk on another robot by changing
only the spec). Deliberately unlike the bundled humanoid: the floating base is the waist, the
legs come first in the tree (right before left), the hip joints are roll-yaw-pitch (not
yaw-roll-pitch), the knees turn about -y (a bent knee is negative), 3-joint arms, no head
camera, a smaller foot (0.18 x 0.08 m) and about 40 kg. Primitives only, inertias of uniform
solids. Python 3 standard library only; rerun after editing the tables below.
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def box(m, x, y, z):
    return (m / 12 * (y * y + z * z), m / 12 * (x * x + z * z), m / 12 * (x * x + y * y))


def cylinder_z(m, r, l):
    side = m / 12 * (3 * r * r + l * l)
    return (side, side, m * r * r / 2)


def sphere(m, r):
    i = 2 / 5 * m * r * r
    return (i, i, i)


# link: (mass, inertia diag, centre xyz, geometry xml)
LINKS = {}
JOINTS = []  # (name, type, parent, child, xyz, axis, lower, upper)


def link(name, mass, inertia, centre, geometry):
    LINKS[name] = (mass, inertia, centre, geometry)


link("waist", 6.0, box(6.0, 0.16, 0.24, 0.10), (0, 0, 0), '<box size="0.16 0.24 0.1"/>')
THIGH, SHIN, ANKLE_TO_SOLE, HIP_DROP = 0.32, 0.32, 0.06, 0.06
for side, s in (("right", -1), ("left", 1)):
    link(f"{side}_hip_roll_link", 0.5, sphere(0.5, 0.04), (0, 0, 0), '<sphere radius="0.04"/>')
    link(f"{side}_hip_yaw_link", 0.5, cylinder_z(0.5, 0.04, 0.04), (0, 0, 0),
         '<cylinder radius="0.04" length="0.04"/>')
    link(f"{side}_thigh", 3.0, cylinder_z(3.0, 0.05, 0.24), (0, 0, -0.16),
         '<cylinder radius="0.05" length="0.24"/>')
    link(f"{side}_shin", 2.0, cylinder_z(2.0, 0.04, 0.24), (0, 0, -0.16),
         '<cylinder radius="0.04" length="0.24"/>')
    link(f"{side}_ankle_link", 0.2, sphere(0.2, 0.025), (0, 0, 0), '<sphere radius="0.025"/>')
    link(f"{side}_foot", 0.8, box(0.8, 0.18, 0.08, 0.03), (0.03, 0, -0.045),
         '<box size="0.18 0.08 0.03"/>')
    JOINTS += [
        (f"{side}_hip_roll", "revolute", "waist", f"{side}_hip_roll_link", (0, s * 0.08, -HIP_DROP),
         (1, 0, 0), -0.5, 0.5),
        (f"{side}_hip_yaw", "revolute", f"{side}_hip_roll_link", f"{side}_hip_yaw_link", (0, 0, 0),
         (0, 0, 1), -0.6, 0.6),
        (f"{side}_hip_pitch", "revolute", f"{side}_hip_yaw_link", f"{side}_thigh", (0, 0, 0),
         (0, 1, 0), -1.6, 0.6),
        (f"{side}_knee", "revolute", f"{side}_thigh", f"{side}_shin", (0, 0, -THIGH), (0, -1, 0),
         -2.3, 0.0),
        (f"{side}_ankle_pitch", "revolute", f"{side}_shin", f"{side}_ankle_link", (0, 0, -SHIN),
         (0, 1, 0), -1.0, 1.0),
        (f"{side}_ankle_roll", "revolute", f"{side}_ankle_link", f"{side}_foot", (0, 0, 0),
         (1, 0, 0), -0.5, 0.5),
    ]
link("chest", 12.0, box(12.0, 0.18, 0.26, 0.30), (0, 0, 0.15), '<box size="0.18 0.26 0.3"/>')
link("head", 2.0, sphere(2.0, 0.08), (0, 0, 0), '<sphere radius="0.08"/>')
JOINTS += [
    ("torso_yaw", "revolute", "waist", "chest", (0, 0, 0.05), (0, 0, 1), -0.8, 0.8),
    ("head_fixed", "fixed", "chest", "head", (0, 0, 0.40), None, 0, 0),
]
for side, s in (("right", -1), ("left", 1)):
    link(f"{side}_shoulder_link", 0.3, sphere(0.3, 0.04), (0, 0, 0), '<sphere radius="0.04"/>')
    link(f"{side}_upper_arm", 1.5, cylinder_z(1.5, 0.035, 0.22), (0, 0, -0.13),
         '<cylinder radius="0.035" length="0.22"/>')
    link(f"{side}_forearm", 1.0, cylinder_z(1.0, 0.03, 0.22), (0, 0, -0.13),
         '<cylinder radius="0.03" length="0.22"/>')
    JOINTS += [
        (f"{side}_shoulder_pitch", "revolute", "chest", f"{side}_shoulder_link",
         (0, s * 0.18, 0.26), (0, 1, 0), -2.5, 2.5),
        (f"{side}_shoulder_roll", "revolute", f"{side}_shoulder_link", f"{side}_upper_arm",
         (0, 0, 0), (1, 0, 0), -0.2 if s > 0 else -1.5, 1.5 if s > 0 else 0.2),
        (f"{side}_elbow", "revolute", f"{side}_upper_arm", f"{side}_forearm", (0, 0, -0.26),
         (0, 1, 0), -2.2, 0.0),
    ]

# Nominal posture: knees bent, soles flat, arms slightly away from the body, elbows bent.
NOMINAL = {}
for side, s in (("right", -1), ("left", 1)):
    NOMINAL.update({f"{side}_hip_roll": 0.0, f"{side}_hip_yaw": 0.0, f"{side}_hip_pitch": -0.35,
                    f"{side}_knee": -0.7, f"{side}_ankle_pitch": -0.35, f"{side}_ankle_roll": 0.0,
                    f"{side}_shoulder_pitch": 0.0, f"{side}_shoulder_roll": s * 0.15,
                    f"{side}_elbow": -0.3})
NOMINAL["torso_yaw"] = 0.0
# Hip pitch -0.35 about +y and the knee's -0.7 about -y (= +0.7 about +y) and ankle -0.35:
# the sole stays level; the sole lies THIGH cos + SHIN cos + ankle-to-sole below the hip.
BASE_HEIGHT = HIP_DROP + (THIGH + SHIN) * math.cos(0.35) + ANKLE_TO_SOLE

FRAMES = []
for side in ("right", "left"):
    FRAMES.append((f"{side}_sole", f"{side}_foot", (0.03, 0, -ANKLE_TO_SOLE)))
    for name, x in (("front", 0.12), ("back", -0.06)):
        for edge, y in (("in", 0.04), ("out", -0.04)):
            yy = y if side == "right" else -y  # "in" is towards the other foot
            FRAMES.append((f"{side}_sole_{name}_{edge}", f"{side}_foot", (x, yy, -ANKLE_TO_SOLE)))


def fmt(v):
    return " ".join(f"{x:.10g}" for x in v)


def write_urdf(path):
    out = ['<?xml version="1.0"?>',
           "<!-- A small humanoid for wbp's tests; written by tests/data/mini_biped/generate.py. -->",
           '<robot name="mini_biped">']
    order = ["waist"] + [j[3] for j in JOINTS]
    for name in order:
        mass, inertia, centre, geometry = LINKS[name]
        out += [f'  <link name="{name}">',
                "    <inertial>",
                f'      <origin xyz="{fmt(centre)}" rpy="0 0 0"/>',
                f'      <mass value="{mass:.10g}"/>',
                f'      <inertia ixx="{inertia[0]:.10g}" ixy="0" ixz="0" iyy="{inertia[1]:.10g}" '
                f'iyz="0" izz="{inertia[2]:.10g}"/>',
                "    </inertial>"]
        for tag in ("visual", "collision"):
            out += [f"    <{tag}>", f'      <origin xyz="{fmt(centre)}" rpy="0 0 0"/>',
                    f"      <geometry>{geometry}</geometry>", f"    </{tag}>"]
        out.append("  </link>")
    for name, kind, parent, child, xyz, axis, lower, upper in JOINTS:
        out += [f'  <joint name="{name}" type="{kind}">', f'    <parent link="{parent}"/>',
                f'    <child link="{child}"/>', f'    <origin xyz="{fmt(xyz)}" rpy="0 0 0"/>']
        if kind == "revolute":
            out += [f'    <axis xyz="{fmt(axis)}"/>',
                    f'    <limit lower="{lower}" upper="{upper}" effort="100" velocity="10"/>']
        out.append("  </joint>")
    out.append("</robot>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    write_urdf(os.path.join(HERE, "mini_biped.urdf"))
    with open(os.path.join(HERE, "mini_biped.frames.yaml"), "w") as f:
        f.write("# Sole centres and corners of mini_biped.urdf (foot axes; written by generate.py).\n")
        f.write("frames:\n")
        for name, parent, xyz in FRAMES:
            f.write(f"  - {{name: {name}, parent: {parent}, xyz: [{', '.join(f'{x:.10g}' for x in xyz)}], "
                    "rpy: [0, 0, 0]}\n")
    state = {"base": {"position": [0.0, 0.0, BASE_HEIGHT], "quaternion_wxyz": [1.0, 0.0, 0.0, 0.0]},
             "joints": {name: {"position": NOMINAL[name]} for name, kind, *_ in JOINTS
                        if kind == "revolute"}}
    with open(os.path.join(HERE, "nominal_state.json"), "w") as f:
        json.dump(state, f, indent=2)
        f.write("\n")
    print("mass", sum(l[0] for l in LINKS.values()), "base height", BASE_HEIGHT)


if __name__ == "__main__":
    main()
