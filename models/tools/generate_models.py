#!/usr/bin/env python3
"""Generates wbp's bundled robot models from the tables in this file.

Writes, for the quadruped (LittleDog-class) and the humanoid (Atlas-class):
  models/<robot>/<robot>.urdf          the model (the source of truth users read)
  models/<robot>/<robot>.frames.yaml   extra named frames (feet contact points, soles, ...)
  models/<robot>/nominal_state.json    the nominal standing posture
  tests/models/<robot>_kinematics_reference.json   this script's own forward kinematics of the
                                       model (nominal and random states), for wbp's tests

Every link's inertia is computed from one solid primitive (box, cylinder or sphere) of
uniform density with the link's mass; that primitive is also the link's visual and collision
shape, so mass properties and geometry agree. Principal inertias of solid primitives are
positive and satisfy the triangle inequality by construction. The nominal base height is found
by forward kinematics here so that the feet touch z = 0.

Run from anywhere:  python3 models/tools/generate_models.py
Pure Python 3 (no numpy). Check the output with: python3 models/tools/generate_models.py --check
"""

import json
import math
import os
import random
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


# ---- Small 3D helpers (rotation matrices as nested lists) ------------------------------------

def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def axis_angle(axis, angle):
    """Rotation matrix for a rotation of `angle` rad about the unit vector `axis`."""
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def rpy_matrix(rpy):
    """URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    return mat_mul(axis_angle([0, 0, 1], y), mat_mul(axis_angle([0, 1, 0], p),
                                                     axis_angle([1, 0, 0], r)))


IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def fmt(v):
    """Short decimal text of a number, exact for the table values used here."""
    if abs(v) < 1e-15:
        return "0"
    s = "%.9g" % v
    return s


def fmt3(v):
    return " ".join(fmt(x) for x in v)


def fmt_angles(v):
    """Angles in full precision (pi / 2 must stay exact enough for 1e-9 checks)."""
    return " ".join(repr(float(x)) if abs(x) > 1e-15 else "0" for x in v)


# ---- Shapes, links, joints --------------------------------------------------------------------

# Orientation (URDF rpy) that turns a cylinder's z axis onto the named link axis.
CYLINDER_RPY = {"x": [0.0, math.pi / 2, 0.0], "y": [math.pi / 2, 0.0, 0.0], "z": [0.0, 0.0, 0.0]}


class Shape:
    """A solid primitive placed at `xyz` in its link frame. kind: box (size = full side lengths),
    cylinder (radius, length, along link axis `axis`), sphere (radius)."""

    def __init__(self, kind, xyz, size=None, radius=None, length=None, axis="z"):
        self.kind, self.xyz, self.size = kind, list(xyz), size
        self.radius, self.length, self.axis = radius, length, axis

    def rpy(self):
        return CYLINDER_RPY[self.axis] if self.kind == "cylinder" else [0.0, 0.0, 0.0]

    def principal_inertia(self, mass):
        """Diagonal of the rotational inertia about the centre, in link axes (kg m^2)."""
        if self.kind == "box":
            x, y, z = self.size
            return [mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12,
                    mass * (x * x + y * y) / 12]
        if self.kind == "sphere":
            i = 0.4 * mass * self.radius ** 2
            return [i, i, i]
        r, h = self.radius, self.length
        axial = 0.5 * mass * r * r
        transverse = mass * (3 * r * r + h * h) / 12
        diag = [transverse, transverse, transverse]
        diag["xyz".index(self.axis)] = axial
        return diag

    def describe(self):
        if self.kind == "box":
            return "box %s m" % " x ".join(fmt(s) for s in self.size)
        if self.kind == "sphere":
            return "sphere r %s m" % fmt(self.radius)
        return "cylinder r %s m, length %s m along %s" % (fmt(self.radius), fmt(self.length),
                                                          self.axis)

    def geometry_xml(self):
        if self.kind == "box":
            return '<box size="%s"/>' % fmt3(self.size)
        if self.kind == "sphere":
            return '<sphere radius="%s"/>' % fmt(self.radius)
        return '<cylinder radius="%s" length="%s"/>' % (fmt(self.radius), fmt(self.length))


class Link:
    def __init__(self, name, mass, shape, note, color="grey"):
        self.name, self.mass, self.shape, self.note, self.color = name, mass, shape, note, color


class Joint:
    """A joint with origin `xyz` (rpy 0) in the parent link frame. kind: revolute or fixed.
    limits = (lower rad, upper rad, effort N m, velocity rad/s)."""

    def __init__(self, name, kind, parent, child, xyz, axis=None, limits=None, note="",
                 rpy=(0.0, 0.0, 0.0)):
        self.name, self.kind, self.parent, self.child = name, kind, parent, child
        self.xyz, self.axis, self.limits, self.note, self.rpy = list(xyz), axis, limits, note, rpy


class Robot:
    def __init__(self, name, header):
        self.name, self.header = name, header
        self.links, self.joints, self.sections = [], [], []

    def section(self, title):
        self.sections.append((len(self.links), title))

    def link(self, *args, **kwargs):
        self.links.append(Link(*args, **kwargs))

    def joint(self, *args, **kwargs):
        self.joints.append(Joint(*args, **kwargs))

    def total_mass(self):
        return sum(l.mass for l in self.links)

    def moving_joints(self):
        return [j for j in self.joints if j.kind != "fixed"]

    # -- URDF text ----------------------------------------------------------------------------
    def urdf(self):
        out = ['<?xml version="1.0"?>']
        out += ["<!--"] + ["  " + line if line else "" for line in self.header] + ["-->"]
        out.append('<robot name="%s">' % self.name)
        colors = {"grey": "0.6 0.6 0.65 1", "dark": "0.2 0.2 0.22 1", "orange": "0.9 0.5 0.1 1"}
        for name, rgba in colors.items():
            out.append('  <material name="%s"><color rgba="%s"/></material>' % (name, rgba))
        joint_of_child = {j.child: j for j in self.joints}
        section_at = dict(self.sections)
        for index, link in enumerate(self.links):
            if index in section_at:
                out.append("")
                out.append("  <!-- ==== %s %s -->" % (section_at[index],
                                                      "=" * max(3, 80 - len(section_at[index]))))
            joint = joint_of_child.get(link.name)
            if joint is not None:
                out += self._joint_xml(joint)
            out += self._link_xml(link)
        out.append("</robot>")
        return "\n".join(out) + "\n"

    def _joint_xml(self, j):
        out = []
        if j.note:
            out.append("  <!-- %s -->" % j.note)
        out.append('  <joint name="%s" type="%s">' % (j.name, j.kind))
        out.append('    <parent link="%s"/>' % j.parent)
        out.append('    <child link="%s"/>' % j.child)
        out.append('    <origin xyz="%s" rpy="%s"/>' % (fmt3(j.xyz), fmt_angles(j.rpy)))
        if j.kind != "fixed":
            out.append('    <axis xyz="%s"/>' % fmt3(j.axis))
            lo, hi, effort, vel = j.limits
            out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                       % (fmt(lo), fmt(hi), fmt(effort), fmt(vel)))
        out.append("  </joint>")
        return out

    def _link_xml(self, link):
        s = link.shape
        ixx, iyy, izz = s.principal_inertia(link.mass)
        origin = '<origin xyz="%s" rpy="%s"/>' % (fmt3(s.xyz), fmt_angles(s.rpy()))
        return [
            '  <link name="%s">' % link.name,
            "    <!-- %s. -->" % link.note,
            "    <!-- Solid %s, %s kg. -->" % (s.describe(), fmt(link.mass)),
            "    <inertial>",
            '      <origin xyz="%s" rpy="0 0 0"/>' % fmt3(s.xyz),
            '      <mass value="%s"/>' % fmt(link.mass),
            '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
            % (fmt(ixx), fmt(iyy), fmt(izz)),
            "    </inertial>",
            "    <visual>",
            "      " + origin,
            "      <geometry>%s</geometry>" % s.geometry_xml(),
            '      <material name="%s"/>' % link.color,
            "    </visual>",
            '    <collision name="%s_collision">' % link.name,
            "      " + origin,
            "      <geometry>%s</geometry>" % s.geometry_xml(),
            "    </collision>",
            "  </link>",
        ]

    # -- Kinematics of the tables (for the nominal base height and checks) ---------------------
    def link_poses(self, base_xyz, joint_positions, R_WB=IDENTITY):
        """World pose (R, p) of every link frame for a base at base_xyz with orientation R_WB."""
        poses = {self.links[0].name: (R_WB, list(base_xyz))}
        for j in self.joints:  # joints are listed parent-first
            R_WP, p_WP = poses[j.parent]
            R_PJ = rpy_matrix(j.rpy)
            q = joint_positions.get(j.name, 0.0) if j.kind != "fixed" else 0.0
            R_JC = axis_angle(j.axis, q) if j.kind != "fixed" else IDENTITY
            poses[j.child] = (mat_mul(R_WP, mat_mul(R_PJ, R_JC)), add(p_WP, mat_vec(R_WP, j.xyz)))
        return poses

    def center_of_mass(self, poses):
        m = self.total_mass()
        c = [0.0, 0.0, 0.0]
        for link in self.links:
            R, p = poses[link.name]
            w = add(p, mat_vec(R, link.shape.xyz))
            c = [c[i] + link.mass * w[i] / m for i in range(3)]
        return c


def frame_pose(poses, frames_by_name, name):
    """World pose (R, p) of a link or of a frames-YAML frame (parent: a link or another frame)."""
    if name in poses:
        return poses[name]
    f = frames_by_name[name]
    R_P, p_P = frame_pose(poses, frames_by_name, f["parent"])
    return (mat_mul(R_P, rpy_matrix(f.get("rpy", [0, 0, 0]))),
            add(p_P, mat_vec(R_P, f.get("xyz", [0, 0, 0]))))


def frame_position(poses, frames_by_name, name):
    return frame_pose(poses, frames_by_name, name)[1]


def quaternion_matrix(q):
    """Rotation matrix of the unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


# ---- Quadruped (LittleDog-class) ---------------------------------------------------------------

Q_BODY = [0.20, 0.12, 0.05]       # body box, m
Q_HIP_X, Q_HIP_Y = 0.09, 0.055    # hip roll axes at the body's corners
Q_HIP_PITCH_Y = 0.02              # hip pitch axis outboard of the hip roll axis
Q_UPPER, Q_LOWER = 0.08, 0.08     # upper leg (hip pitch to knee), lower leg (knee to foot centre)
Q_FOOT_RADIUS = 0.01
Q_LEGS = [("front_left", 1, 1), ("front_right", 1, -1), ("hind_left", -1, 1),
          ("hind_right", -1, -1)]
Q_NOMINAL = {"hip_roll": 0.0, "hip_pitch": 0.5, "knee": -0.5}


def quadruped():
    r = Robot("wbp_quadruped", [
        "wbp bundled model: a LittleDog-class quadruped (about 2.5 kg, body 0.20 m long).",
        "Generated by models/tools/generate_models.py from its tables; edit the script, not this",
        "file, then run it again. Written for wbp (same license as wbp); not a copy of any",
        "manufacturer's model.",
        "",
        "Frames: every link frame sits on the axis of the joint that moves it. At q = 0 the",
        "legs point straight down. Hip roll about +x, hip pitch and knee about +y (positive",
        "pitch swings the foot backward). Feet are spheres on fixed joints (merged into the",
        "lower leg by wbp); contact frames are in quadruped.frames.yaml.",
        "Inertias: solid primitives (the collision shapes) of uniform density.",
    ])
    r.section("body")
    r.link("body", 1.58, Shape("box", [0, 0, 0], size=Q_BODY),
           "Floating base: trunk with battery and electronics", color="orange")
    for leg, sx, sy in Q_LEGS:
        r.section("leg " + leg)
        r.joint(leg + "_hip_roll", "revolute", "body", leg + "_hip", [sx * Q_HIP_X, sy * Q_HIP_Y, 0],
                axis=[1, 0, 0], limits=(-0.6, 0.6, 3.0, 10.0),
                note="Hip roll (abduction/adduction), about +x")
        r.link(leg + "_hip", 0.05, Shape("cylinder", [0, 0, 0], radius=0.015, length=0.04,
                                         axis="x"), "Hip roll motor housing", color="dark")
        r.joint(leg + "_hip_pitch", "revolute", leg + "_hip", leg + "_upper_leg",
                [0, sy * Q_HIP_PITCH_Y, 0], axis=[0, 1, 0], limits=(-2.0, 2.4, 3.0, 10.0),
                note="Hip pitch (flexion/extension), about +y")
        r.link(leg + "_upper_leg", 0.12, Shape("cylinder", [0, 0, -Q_UPPER / 2], radius=0.01,
                                               length=Q_UPPER), "Upper leg with knee motor")
        r.joint(leg + "_knee", "revolute", leg + "_upper_leg", leg + "_lower_leg",
                [0, 0, -Q_UPPER], axis=[0, 1, 0], limits=(-2.6, 0.1, 3.0, 10.0),
                note="Knee, about +y (negative flexes: the knee points backward)")
        r.link(leg + "_lower_leg", 0.05, Shape("cylinder", [0, 0, -Q_LOWER / 2], radius=0.008,
                                               length=Q_LOWER), "Lower leg (shank)")
        r.joint(leg + "_foot_fixed", "fixed", leg + "_lower_leg", leg + "_foot", [0, 0, -Q_LOWER],
                note="Foot: the frame is at the centre of the foot sphere")
        r.link(leg + "_foot", 0.01, Shape("sphere", [0, 0, 0], radius=Q_FOOT_RADIUS),
               "Rubber foot sphere", color="dark")
    return r


def quadruped_frames():
    return [{"name": leg + "_foot_contact", "parent": leg + "_foot",
             "xyz": [0.0, 0.0, -Q_FOOT_RADIUS], "rpy": [0.0, 0.0, 0.0],
             "doc": "bottom point of the %s foot sphere; axes of the lower leg" % leg}
            for leg, _, _ in Q_LEGS]


def quadruped_nominal_joints():
    return {leg + "_" + j: v for leg, _, _ in Q_LEGS for j, v in Q_NOMINAL.items()}


# ---- Humanoid (Atlas-class) ---------------------------------------------------------------------

H_FOOT_BOX = [0.24, 0.12, 0.05]   # foot box, m
H_FOOT_CENTER = [0.04, 0.0, -0.055]
H_SOLE_Z = H_FOOT_CENTER[2] - H_FOOT_BOX[2] / 2  # sole plane in the foot (ankle) frame: -0.08
H_THIGH, H_SHANK = 0.38, 0.42
H_NOMINAL = {
    "back_bkz": 0.0, "back_bky": 0.0, "back_bkx": 0.0, "neck_ry": 0.0,
    "l_leg_hpz": 0.0, "l_leg_hpx": 0.0, "l_leg_hpy": -0.4, "l_leg_kny": 0.8, "l_leg_aky": -0.4,
    "l_leg_akx": 0.0,
    "r_leg_hpz": 0.0, "r_leg_hpx": 0.0, "r_leg_hpy": -0.4, "r_leg_kny": 0.8, "r_leg_aky": -0.4,
    "r_leg_akx": 0.0,
    "l_arm_shz": 0.0, "l_arm_shx": -1.3, "l_arm_ely": 2.0, "l_arm_elx": 0.9, "l_arm_wry": 0.0,
    "l_arm_wrx": 0.0, "l_arm_wry2": 0.0,
    "r_arm_shz": 0.0, "r_arm_shx": 1.3, "r_arm_ely": 2.0, "r_arm_elx": -0.9, "r_arm_wry": 0.0,
    "r_arm_wrx": 0.0, "r_arm_wry2": 0.0,
}


def humanoid():
    r = Robot("wbp_humanoid", [
        "wbp bundled model: an Atlas-class humanoid (about 150 kg, 30 joints, pelvis as floating",
        "base). Joint names and limits follow Boston Dynamics' Atlas (v5) convention; the",
        "geometry and mass distribution are our own simplification with primitive shapes.",
        "Generated by models/tools/generate_models.py from its tables; edit the script, not this",
        "file, then run it again. Written for wbp (same license as wbp).",
        "",
        "Frames: every link frame sits on the axis of the joint that moves it; x forward, y left,",
        "z up at q = 0. At q = 0 the legs are straight and the arms point sideways (left arm",
        "along +y, right arm along -y). Right-side joints use the same axes as the left ones, so",
        "roll and yaw limits are mirrored. Sole corner, sole, grasp and camera frames are in",
        "humanoid.frames.yaml.",
        "Inertias: solid primitives (the collision shapes) of uniform density.",
    ])
    r.section("pelvis and back")
    r.link("pelvis", 14.0, Shape("box", [0, 0, 0.02], size=[0.22, 0.32, 0.14]),
           "Floating base: pelvis with hip actuators", color="dark")
    r.joint("back_bkz", "revolute", "pelvis", "ltorso", [-0.01, 0, 0.09], axis=[0, 0, 1],
            limits=(-0.663225, 0.663225, 106, 12), note="Back yaw, about +z")
    r.link("ltorso", 2.5, Shape("cylinder", [0, 0, 0.08], radius=0.07, length=0.1),
           "Lower torso (back yaw housing)")
    r.joint("back_bky", "revolute", "ltorso", "mtorso", [0, 0, 0.16], axis=[0, 1, 0],
            limits=(-0.219388, 0.538783, 445, 9), note="Back pitch, about +y (positive leans forward)")
    r.link("mtorso", 1.0, Shape("sphere", [0, 0, 0], radius=0.06), "Middle torso (back pitch)")
    r.joint("back_bkx", "revolute", "mtorso", "utorso", [0, 0, 0.05], axis=[1, 0, 0],
            limits=(-0.523599, 0.523599, 300, 12), note="Back roll, about +x")
    r.link("utorso", 52.5, Shape("box", [-0.02, 0, 0.23], size=[0.30, 0.40, 0.45]),
           "Upper torso: chest, hydraulic pump and battery", color="orange")
    r.section("neck and head")
    r.joint("neck_ry", "revolute", "utorso", "head", [0.16, 0, 0.46], axis=[0, 1, 0],
            limits=(-0.602139, 1.14319, 25, 6.28), note="Neck pitch, about +y (positive looks down)")
    r.link("head", 4.0, Shape("box", [0.04, 0, 0.09], size=[0.16, 0.16, 0.16]),
           "Head with stereo camera and lidar", color="dark")

    for side, sy in (("l", 1), ("r", -1)):
        def mirror(lo, hi):  # limits of a roll or yaw joint on this side
            return (lo, hi) if sy > 0 else (-hi, -lo)
        r.section(("left" if sy > 0 else "right") + " arm")
        p = side + "_arm_"
        r.joint(p + "shz", "revolute", "utorso", side + "_clav", [0.06, sy * 0.2, 0.42],
                axis=[0, 0, 1], limits=mirror(-1.5708, 0.785398) + (87, 12),
                note="Shoulder yaw, about +z")
        r.link(side + "_clav", 4.5, Shape("box", [0, sy * 0.07, -0.1], size=[0.1, 0.1, 0.2]),
               "Clavicle (shoulder yaw to shoulder roll)")
        r.joint(p + "shx", "revolute", side + "_clav", side + "_scap", [0, sy * 0.11, -0.2],
                axis=[1, 0, 0], limits=(-1.5708, 1.5708, 99, 12),
                note="Shoulder roll, about +x (lowers the arm: negative on the left, positive "
                     "on the right)")
        r.link(side + "_scap", 3.9, Shape("cylinder", [0, sy * 0.095, 0], radius=0.06,
                                          length=0.19, axis="y"), "Scapula / upper arm")
        r.joint(p + "ely", "revolute", side + "_scap", side + "_uarm", [0, sy * 0.19, 0],
                axis=[0, 1, 0], limits=(0, 3.14159, 63, 12),
                note="Upper-arm twist, about +y (along the arm)")
        r.link(side + "_uarm", 3.5, Shape("cylinder", [0, sy * 0.06, 0], radius=0.055,
                                          length=0.12, axis="y"), "Upper arm (elbow actuator)")
        r.joint(p + "elx", "revolute", side + "_uarm", side + "_larm", [0, sy * 0.12, 0],
                axis=[1, 0, 0], limits=mirror(0, 2.35619) + (112, 12),
                note="Elbow, about +x")
        r.link(side + "_larm", 2.5, Shape("cylinder", [0, sy * 0.095, 0], radius=0.05,
                                          length=0.19, axis="y"), "Forearm")
        r.joint(p + "wry", "revolute", side + "_larm", side + "_ufarm", [0, sy * 0.19, 0],
                axis=[0, 1, 0], limits=(-3.011, 3.011, 25, 10),
                note="Wrist twist, about +y (along the forearm)")
        r.link(side + "_ufarm", 2.0, Shape("cylinder", [0, sy * 0.06, 0], radius=0.045,
                                           length=0.12, axis="y"), "Upper wrist")
        r.joint(p + "wrx", "revolute", side + "_ufarm", side + "_lfarm", [0, sy * 0.12, 0],
                axis=[1, 0, 0], limits=(-1.7628, 1.7628, 25, 10), note="Wrist roll, about +x")
        r.link(side + "_lfarm", 1.0, Shape("cylinder", [0, sy * 0.015, 0], radius=0.04,
                                           length=0.03, axis="y"), "Lower wrist")
        r.joint(p + "wry2", "revolute", side + "_lfarm", side + "_wrist", [0, sy * 0.03, 0],
                axis=[0, 1, 0], limits=(-2.9671, 2.9671, 25, 10),
                note="Second wrist twist, about +y")
        r.link(side + "_wrist", 0.3, Shape("cylinder", [0, sy * 0.01, 0], radius=0.04,
                                           length=0.02, axis="y"), "Hand mounting flange")
        r.joint(side + "_hand_fixed", "fixed", side + "_wrist", side + "_hand", [0, sy * 0.02, 0],
                note="Hand, rigidly mounted on the flange (merged into %s_wrist by wbp)" % side)
        r.link(side + "_hand", 1.3, Shape("box", [0, sy * 0.06, 0], size=[0.10, 0.12, 0.05]),
               "Hand (palm and fingers as one box)", color="dark")

    for side, sy in (("l", 1), ("r", -1)):
        def mirror(lo, hi):
            return (lo, hi) if sy > 0 else (-hi, -lo)
        r.section(("left" if sy > 0 else "right") + " leg")
        p = side + "_leg_"
        r.joint(p + "hpz", "revolute", "pelvis", side + "_uglut", [0, sy * 0.09, -0.05],
                axis=[0, 0, 1], limits=mirror(-0.174358, 0.786794) + (275, 12),
                note="Hip yaw, about +z")
        r.link(side + "_uglut", 2.0, Shape("cylinder", [0, 0, -0.02], radius=0.06, length=0.04),
               "Upper gluteus (hip yaw to hip roll)")
        r.joint(p + "hpx", "revolute", side + "_uglut", side + "_lglut", [0, 0, -0.04],
                axis=[1, 0, 0], limits=mirror(-0.523599, 0.523599) + (530, 12),
                note="Hip roll, about +x")
        r.link(side + "_lglut", 1.0, Shape("cylinder", [0, 0, -0.025], radius=0.05, length=0.05,
                                           axis="x"), "Lower gluteus (hip roll to hip pitch)")
        r.joint(p + "hpy", "revolute", side + "_lglut", side + "_uleg", [0, sy * 0.02, -0.05],
                axis=[0, 1, 0], limits=(-1.61234, 0.65764, 840, 12),
                note="Hip pitch, about +y (negative lifts the thigh forward)")
        r.link(side + "_uleg", 8.5, Shape("cylinder", [0, 0, -0.2], radius=0.07, length=0.28),
               "Thigh")
        r.joint(p + "kny", "revolute", side + "_uleg", side + "_lleg", [0, 0, -H_THIGH],
                axis=[0, 1, 0], limits=(0, 2.35637, 890, 12),
                note="Knee, about +y (positive flexes)")
        r.link(side + "_lleg", 5.0, Shape("cylinder", [0, 0, -0.21], radius=0.055, length=0.32),
               "Shank")
        r.joint(p + "aky", "revolute", side + "_lleg", side + "_talus", [0, 0, -H_SHANK],
                axis=[0, 1, 0], limits=(-1.0, 0.7, 740, 12), note="Ankle pitch, about +y")
        r.link(side + "_talus", 0.2, Shape("sphere", [0, 0, 0], radius=0.03),
               "Talus (ankle pitch to ankle roll)")
        r.joint(p + "akx", "revolute", side + "_talus", side + "_foot", [0, 0, 0],
                axis=[1, 0, 0], limits=(-0.8, 0.8, 360, 12), note="Ankle roll, about +x")
        r.link(side + "_foot", 2.3, Shape("box", H_FOOT_CENTER, size=H_FOOT_BOX),
               "Foot; its frame is at the ankle, the flat sole is %s m below it" % fmt(-H_SOLE_Z),
               color="dark")
    return r


def humanoid_frames():
    frames = []
    toe = H_FOOT_CENTER[0] + H_FOOT_BOX[0] / 2
    heel = H_FOOT_CENTER[0] - H_FOOT_BOX[0] / 2
    half_width = H_FOOT_BOX[1] / 2
    for side in ("l", "r"):
        foot = side + "_foot"
        frames.append({"name": foot + "_sole", "parent": foot,
                       "xyz": [H_FOOT_CENTER[0], 0.0, H_SOLE_Z], "rpy": [0.0, 0.0, 0.0],
                       "doc": "centre of the sole rectangle, on the sole plane; foot axes"})
        for corner, x in (("toe", toe), ("heel", heel)):
            for lr, y in (("left", half_width), ("right", -half_width)):
                frames.append({"name": "%s_%s_%s" % (foot, corner, lr), "parent": foot,
                               "xyz": [x, y, H_SOLE_Z], "rpy": [0.0, 0.0, 0.0],
                               "doc": "%s %s corner of the sole; foot axes" % (corner, lr)})
    for side, sy in (("l", 1), ("r", -1)):
        frames.append({"name": side + "_hand_grasp", "parent": side + "_hand",
                       "xyz": [0.0, sy * 0.08, 0.0], "rpy": [0.0, 0.0, 0.0],
                       "doc": "grasp point inside the hand; hand axes (the arm's pointing "
                              "direction is %sy)" % ("+" if sy > 0 else "-")})
    frames.append({"name": "head_camera", "parent": "head", "xyz": [0.12, 0.0, 0.09],
                   "rpy": [-math.pi / 2, 0.0, -math.pi / 2],
                   "doc": "optical frame on the front of the head: z forward, x right, y down"})
    return frames


# ---- Output ---------------------------------------------------------------------------------------

def frames_yaml(robot, frames):
    out = ["# Extra named frames of %s.urdf, loaded automatically by wbp's URDF loader (the" %
           robot_stem(robot),
           "# <stem>.frames.yaml beside the URDF). xyz in m and rpy in rad (URDF convention) are in",
           "# the parent frame. Generated by models/tools/generate_models.py.",
           "frames:"]
    for f in frames:
        out.append("  # %s" % f["doc"])
        out.append("  - name: %s" % f["name"])
        out.append("    parent: %s" % f["parent"])
        out.append("    xyz: [%s]" % ", ".join(fmt(v) for v in f["xyz"]))
        out.append("    rpy: [%s]" % ", ".join(repr(v) if v else "0" for v in f["rpy"]))
    return "\n".join(out) + "\n"


def state_json(state):
    """The state in wbp's robot-state JSON format, one joint per line."""
    base = state["base"]
    lines = ['{', '  "base": {"position": %s, "quaternion_wxyz": %s},' %
             (json.dumps(base["position"]), json.dumps(base["quaternion_wxyz"])), '  "joints": {']
    items = list(state["joints"].items())
    for i, (name, value) in enumerate(items):
        lines.append('    "%s": %s%s' % (name, json.dumps(value), "," if i + 1 < len(items) else ""))
    lines += ['  }', '}']
    return "\n".join(lines) + "\n"


def robot_stem(robot):
    return robot.name.replace("wbp_", "")


def nominal_state(robot, joints, ground_frames, frames):
    frames_by_name = {f["name"]: f for f in frames}
    poses = robot.link_poses([0.0, 0.0, 0.0], joints)
    lowest = min(frame_position(poses, frames_by_name, n)[2] for n in ground_frames)
    base = [0.0, 0.0, -lowest]
    state = {"base": {"position": base, "quaternion_wxyz": [1.0, 0.0, 0.0, 0.0]},
             "joints": {j.name: {"position": joints[j.name]} for j in robot.moving_joints()}}
    return state


def check(robot, joints, state, ground_frames, frames, support_frames):
    """Prints a summary and verifies the nominal posture; returns a list of problems."""
    problems = []
    frames_by_name = {f["name"]: f for f in frames}
    poses = robot.link_poses(state["base"]["position"], joints)
    for n in ground_frames:
        z = frame_position(poses, frames_by_name, n)[2]
        if abs(z) > 1e-12:
            problems.append("%s at z = %g" % (n, z))
    com = robot.center_of_mass(poses)
    xs = [frame_position(poses, frames_by_name, n)[0] for n in support_frames]
    ys = [frame_position(poses, frames_by_name, n)[1] for n in support_frames]
    if not (min(xs) < com[0] < max(xs) and min(ys) < com[1] < max(ys)):
        problems.append("CoM %s outside support box x [%g, %g] y [%g, %g]" %
                        (com, min(xs), max(xs), min(ys), max(ys)))
    for link in robot.links:
        d = link.shape.principal_inertia(link.mass)
        if min(d) <= 0 or d[0] + d[1] < d[2] or d[1] + d[2] < d[0] or d[0] + d[2] < d[1]:
            problems.append("inertia of %s invalid: %s" % (link.name, d))
    for j in robot.moving_joints():
        lo, hi, _, _ = j.limits
        if not lo <= joints[j.name] <= hi:
            problems.append("nominal %s = %g outside [%g, %g]" % (j.name, joints[j.name], lo, hi))
    print("%s: %d links, %d moving joints, mass %.3f kg, base height %.6f m, CoM %s" %
          (robot.name, len(robot.links), len(robot.moving_joints()), robot.total_mass(),
           state["base"]["position"][2], ", ".join("%.4f" % c for c in com)))
    return problems


def kinematics_reference(robot, frames, state, seed):
    """Forward kinematics of this script (independent of wbp's C++ code) for the nominal state
    and three random states: world pose of every link and frame, and the centre of mass. The
    test tests/models/test_bundled_models.cc compares wbp's loader + kinematics against it."""
    rng = random.Random(seed)
    frames_by_name = {f["name"]: f for f in frames}
    cases = [("nominal", state)]
    for i in range(3):
        g = [rng.gauss(0.0, 1.0) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in g))
        quaternion = [c / n for c in g]
        joints = {j.name: {"position": rng.uniform(j.limits[0], j.limits[1])}
                  for j in robot.moving_joints()}
        cases.append(("random_%d" % i, {
            "base": {"position": [rng.uniform(-1, 1) for _ in range(3)],
                     "quaternion_wxyz": quaternion}, "joints": joints}))
    lines = ['{', '  "model": "%s",' % robot.name, '  "cases": [']
    for c, (name, st) in enumerate(cases):
        joints = {k: v["position"] for k, v in st["joints"].items()}
        poses = robot.link_poses(st["base"]["position"], joints,
                                 quaternion_matrix(st["base"]["quaternion_wxyz"]))
        com = robot.center_of_mass(poses)
        lines.append('    {"name": "%s",' % name)
        lines.append('     "state": %s,' % json.dumps(st))
        lines.append('     "com": %s,' % json.dumps(com))
        lines.append('     "frames": {')
        names = [l.name for l in robot.links] + [f["name"] for f in frames]
        for i, frame in enumerate(names):
            R, p = frame_pose(poses, frames_by_name, frame)
            lines.append('       "%s": {"position": %s, "rotation": %s}%s' % (
                frame, json.dumps(p), json.dumps(R), "," if i + 1 < len(names) else ""))
        lines.append('     }}%s' % ("," if c + 1 < len(cases) else ""))
    lines += ['  ]', '}']
    return "\n".join(lines) + "\n"


def same_numbers(a, b):
    """Same JSON structure, numbers equal to 1e-12 (libm may differ in the last bit)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(
            same_numbers(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(
            same_numbers(x, y) for x, y in zip(a, b))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= 1e-12 * max(1.0, abs(a))
    return a == b


def same_content(committed, generated, is_json):
    if committed == generated:
        return True
    return is_json and same_numbers(json.loads(committed), json.loads(generated))


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def main():
    only_check = "--check" in sys.argv
    problems = []
    robots = [
        (quadruped(), quadruped_frames(), quadruped_nominal_joints(),
         [leg + "_foot_contact" for leg, _, _ in Q_LEGS]),
        (humanoid(), humanoid_frames(), dict(H_NOMINAL),
         ["%s_foot_%s_%s" % (s, c, lr) for s in "lr" for c in ("toe", "heel")
          for lr in ("left", "right")]),
    ]
    for robot, frames, joints, ground in robots:
        stem = robot_stem(robot)
        folder = os.path.join(ROOT, "models", stem)
        state = nominal_state(robot, joints, ground, frames)
        problems += check(robot, joints, state, ground, frames, ground)
        outputs = {
            stem + ".urdf": robot.urdf(),
            stem + ".frames.yaml": frames_yaml(robot, frames),
            "nominal_state.json": state_json(state),
        }
        reference = os.path.join(ROOT, "tests", "models", stem + "_kinematics_reference.json")
        outputs[reference] = kinematics_reference(robot, frames, state, seed=len(stem))
        for name, text in outputs.items():
            path = os.path.join(folder, name)  # an absolute name stays as it is
            if only_check:
                with open(path) as f:
                    if not same_content(f.read(), text, path.endswith(".json")):
                        problems.append("%s is out of date: run generate_models.py" % path)
            else:
                os.makedirs(folder, exist_ok=True)
                write(path, text)
    for p in problems:
        print("problem: " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
