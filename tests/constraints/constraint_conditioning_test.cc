// Conditioning of every built-in constraint type at its boundary, in physical units: at a
// posture of the bundled humanoid that violates an entry by a known amount t (m or rad) of the
// quantity the user wrote, for t = 1e-6 and 1e-3 and tolerances 0, 1e-3 rad and 30 deg, the
// worst row violation the solver sees is t (cone rows: in [t, sqrt(10) t], ~t for t << tol),
// so a feasibility tolerance of 1e-6 means 1e-6 m or rad, and the independent check
// (planning/ik_check.h) measures t.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "constraints/collision/collision_avoidance_constraint.h"
#include "constraints/constraint_registry.h"
#include "constraints/gaze_rows.h"
#include "constraints/posture_kinematics.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "planning/ik_check.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

using testing::AddPostures;
using testing::Humanoid;
using testing::TestContext;

constexpr double kDeg = M_PI / 180.0;

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(17) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

std::string Num(double x) {
  std::ostringstream out;
  out << std::setprecision(17) << x;
  return out.str();
}

std::string Quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  std::ostringstream out;
  out << std::setprecision(17) << "[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
      << "]";
  return out.str();
}

// The worst row violation (rows' units) of `entry` built on postures `qs`, evaluated there.
double RowViolation(const std::string& entry, const std::vector<Eigen::VectorXd>& qs) {
  auto model = Humanoid();
  Problem problem;
  testing::TestPostures postures = AddPostures(problem, model, qs);
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  registry.Build(YAML::Load(entry), TestContext(model), postures, problem);
  problem.Finalize();
  Eigen::VectorXd g(problem.num_constraints());
  problem.EvaluateConstraints(problem.x_initial(), g);
  double worst = 0.0;
  for (int r = 0; r < g.size(); ++r) {
    worst = std::max({worst, problem.g_lower()[r] - g[r], g[r] - problem.g_upper()[r]});
  }
  return worst;
}

// The independent check's violation of `entry` at q (m or rad).
double CheckedViolation(const std::string& entry, const Eigen::VectorXd& q) {
  IkSpec spec;
  spec.model = Humanoid();
  spec.constraints = YAML::Load("[" + entry + "]");
  spec.joint_limits = false;
  spec.samples = {0.0};
  const PostureCheck check = CheckIkPosture(spec, q);
  EXPECT_EQ(check.entries.size(), 1u);
  if (check.entries.empty() || !check.entries[0].checked) return -1.0;
  return check.entries[0].violation;
}

class Conditioning : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = Humanoid();
    if (!model_) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
    q_ = RandomConfiguration(*model_, 7);
    kinematics_ = std::make_shared<PostureKinematics>(model_);
    kinematics_->UpdateFromConfiguration(q_);
  }
  Eigen::Isometry3d Pose(const std::string& frame) const {
    return FramePose(*model_, kinematics_->data(), model_->GetFrame(frame));
  }
  // Expects the row violation `rows` and the independently checked violation `t` (relative
  // 1e-6, absolute 1e-13); checked < 0: not checked independently.
  void ExpectViolation(const std::string& entry, double rows, double checked) {
    SCOPED_TRACE(entry);
    EXPECT_NEAR(RowViolation(entry, {q_}), rows, 1e-6 * rows + 1e-13);
    if (checked >= 0.0) {
      EXPECT_NEAR(CheckedViolation(entry, q_), checked, 1e-6 * checked + 1e-13);
    }
  }
  void ExpectViolation(const std::string& entry, double t) { ExpectViolation(entry, t, t); }

  std::shared_ptr<const Model> model_;
  Eigen::VectorXd q_;
  std::shared_ptr<PostureKinematics> kinematics_;
};

const double kAmounts[] = {1e-6, 1e-3};

// The row violation of the cone row (sqrt(tol^2 + b^2) sqrt(angle^2 + b^2) - b^2) / tol <= tol,
// b = 3 tol, at an angle t beyond the tolerance (t itself for the zero-tolerance rows); it lies
// in [t, sqrt(10) t] and is ~t for t << tol.
double ConeExcess(double t, double tolerance) {
  if (!(tolerance > 0.0)) return t;
  const double b2 = 9 * tolerance * tolerance, angle = tolerance + t;
  const double excess =
      (std::sqrt(tolerance * tolerance + b2) * std::sqrt(angle * angle + b2) - b2) / tolerance -
      tolerance;
  EXPECT_GE(excess, t * (1 - 1e-9));
  EXPECT_LE(excess, std::sqrt(10.0) * t);
  return excess;
}
const double kTolerances[] = {0.0, 1e-3, 30 * kDeg};

TEST_F(Conditioning, Orientation) {
  const Eigen::Matrix3d R_WF = Pose("l_foot_sole").linear();
  const Eigen::Matrix3d R_WR = Pose("head_camera").linear();
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double t : kAmounts) {
    for (double tol : kTolerances) {
      // R_TF = exp((tol + t) n): the frame is tol + t away from its target.
      const Eigen::Matrix3d R_WT = R_WF * Eigen::AngleAxisd(-(tol + t), n).toRotationMatrix();
      const std::string tail = ", tolerance_deg: " + Num(tol / kDeg) + "}";
      ExpectViolation(
          "{type: orientation, frame: l_foot_sole, quaternion_wxyz: " + Quaternion(R_WT) + tail,
          tol == 0.0 ? t * n.cwiseAbs().maxCoeff() : ConeExcess(t, tol), t);
      ExpectViolation(
          "{type: orientation, frame: l_foot_sole, relative_to: head_camera, "
          "quaternion_wxyz: " +
              Quaternion(R_WR.transpose() * R_WT) + tail,
          tol == 0.0 ? t * n.cwiseAbs().maxCoeff() : ConeExcess(t, tol), t);
    }
  }
}

TEST_F(Conditioning, OrientationAtZeroToleranceAlongAnAxis) {
  // Along a target axis the zero-tolerance log row reads the full angle.
  const Eigen::Matrix3d R_WF = Pose("r_foot_sole").linear();
  for (double t : kAmounts) {
    const Eigen::Matrix3d R_WT =
        R_WF * Eigen::AngleAxisd(-t, Eigen::Vector3d::UnitY()).toRotationMatrix();
    ExpectViolation("{type: orientation, frame: r_foot_sole, quaternion_wxyz: " + Quaternion(R_WT) +
                        ", tolerance_deg: 0}",
                    t);
  }
}

TEST_F(Conditioning, FramePose) {
  const Eigen::Isometry3d X_WF = Pose("l_foot_sole");
  for (double t : kAmounts) {
    for (double tol : kTolerances) {
      // Orientation off by tol + t about x, position exact.
      const Eigen::Matrix3d R_WT =
          X_WF.linear() *
          Eigen::AngleAxisd(-(tol + t), Eigen::Vector3d::UnitX()).toRotationMatrix();
      ExpectViolation("{type: frame_pose, frame: l_foot_sole, position: " +
                          Vec(X_WF.translation()) + ", quaternion_wxyz: " + Quaternion(R_WT) +
                          ", orientation_tolerance_deg: " + Num(tol / kDeg) + "}",
                      ConeExcess(t, tol), t);
      // Position off by tol + t along y, orientation exact.
      ExpectViolation("{type: frame_pose, frame: l_foot_sole, position: " +
                          Vec(X_WF.translation() - (tol + t) * Eigen::Vector3d::UnitY()) +
                          ", quaternion_wxyz: " + Quaternion(X_WF.linear()) +
                          ", position_tolerance: " + Num(tol) + "}",
                      t);
    }
  }
}

TEST_F(Conditioning, GazeDirectionAndTarget) {
  const Eigen::Isometry3d X_WF = Pose("head_camera");
  const Eigen::Vector3d a_F = Eigen::Vector3d(0.3, -1.0, 0.2).normalized();
  Eigen::Vector3d b1_F, b2_F;
  OrthonormalComplement(a_F, &b1_F, &b2_F);
  const Eigen::Vector3d a_W = X_WF.linear() * a_F;
  const Eigen::Vector3d p_FO(0.05, 0.02, 0.1);
  for (double t : kAmounts) {
    for (double tol : kTolerances) {
      // The direction is tol + t away from the axis, turned about b2 (so the zero-cone row
      // along b1 reads the whole angle).
      const Eigen::Vector3d d =
          Eigen::AngleAxisd(tol + t, X_WF.linear() * b2_F).toRotationMatrix() * a_W;
      const std::string cone = ", half_angle_deg: " + Num(tol / kDeg) + "}";
      ExpectViolation("{type: gaze_direction, frame: head_camera, axis: " + Vec(a_F) +
                          ", target_direction: " + Vec(d) + cone,
                      ConeExcess(t, tol), t);
      ExpectViolation("{type: gaze_target, frame: head_camera, axis: " + Vec(a_F) + ", origin: " +
                          Vec(p_FO) + ", target: " + Vec(X_WF * p_FO + 0.7 * d) + cone,
                      ConeExcess(t, tol), t);
    }
  }
}

TEST_F(Conditioning, PositionComAndPointDistance) {
  const Eigen::Vector3d p_WP = Pose("r_hand_grasp") * Eigen::Vector3d(0.01, 0, 0);
  const Eigen::Vector3d p_WCm = kinematics_->data().p_WCm;
  const Eigen::Vector3d p_WQ = Pose("head_camera").translation();
  const double distance = (p_WQ - p_WP).norm();
  for (double t : kAmounts) {
    for (double tol : kTolerances) {
      // A box of width tol whose upper y face is t below the point.
      const Eigen::Vector3d upper = p_WP - t * Eigen::Vector3d::UnitY();
      const Eigen::Vector3d lower = upper - Eigen::Vector3d::Constant(tol);
      ExpectViolation("{type: position, frame: r_hand_grasp, points: [[0.01, 0, 0]], lower: " +
                          Vec(lower) + ", upper: " + Vec(upper) + "}",
                      t);
      ExpectViolation("{type: com, lower: " + Vec(p_WCm + t * Eigen::Vector3d::UnitX()) + "}", t);
    }
    ExpectViolation(
        "{type: point_distance, frame_a: r_hand_grasp, point_a: [0.01, 0, 0], "
        "frame_b: head_camera, upper: " +
            Num(distance - t) + "}",
        ConeExcess(t, distance - t), t);
    ExpectViolation(
        "{type: point_distance, frame_a: r_hand_grasp, point_a: [0.01, 0, 0], "
        "frame_b: head_camera, lower: " +
            Num(distance + t) + "}",
        t);
    // Coincident points (upper 0): Q is t from P along x.
    const Eigen::Vector3d p_BQ =
        Pose("head_camera").inverse() * (p_WP + t * Eigen::Vector3d::UnitX());
    ExpectViolation(
        "{type: point_distance, frame_a: r_hand_grasp, point_a: [0.01, 0, 0], "
        "frame_b: head_camera, point_b: " +
            Vec(p_BQ) + ", upper: 0}",
        t);
  }
}

TEST_F(Conditioning, QuasiStatic) {
  // One contact point, t beside the CoM: the support "polygon" is that point.
  const Eigen::Vector3d p_WCm = kinematics_->data().p_WCm;
  for (double t : kAmounts) {
    const Eigen::Vector3d p_FC =
        Pose("l_foot_sole").inverse() * (p_WCm + t * Eigen::Vector3d::UnitX());
    ExpectViolation(
        "{type: quasi_static, contacts: [{frame: l_foot_sole, points: [" + Vec(p_FC) + "]}]}", t);
  }
}

TEST_F(Conditioning, PostureAndJointLimits) {
  const Body& body = model_->bodies[*model_->FindJoint("r_arm_elx")];
  for (double t : kAmounts) {
    ExpectViolation("{type: posture, joints: {r_arm_elx: [null, " + Num(q_[body.idx_q] - t) + "]}}",
                    t);
    Eigen::VectorXd q = q_;
    q[body.idx_q] = body.limits.upper + t;
    SCOPED_TRACE("joint_limits");
    EXPECT_NEAR(RowViolation("{type: joint_limits}", {q}), t, 1e-6 * t + 1e-13);
  }
}

TEST_F(Conditioning, FixedPositionAndOrientation) {
  for (double t : kAmounts) {
    Eigen::VectorXd moved = q_;
    moved[0] += t;  // base x
    SCOPED_TRACE("fixed_position");
    EXPECT_NEAR(RowViolation("{type: fixed_position, frame: r_hand_grasp}", {q_, moved}), t,
                1e-6 * t + 1e-13);
    // The base turned by t about its own x axis: the pelvis frame's log row x reads t, and a
    // half turn reads pi (the sin-vee form read 0).
    Eigen::VectorXd turned = q_;
    const Eigen::Quaterniond q_WB(q_[3], q_[4], q_[5], q_[6]);
    for (double angle : {t, M_PI}) {
      const Eigen::Quaterniond r =
          q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
      turned.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
      SCOPED_TRACE("fixed_orientation");
      EXPECT_NEAR(RowViolation("{type: fixed_orientation, frame: pelvis}", {q_, turned}), angle,
                  1e-6 * angle + 1e-12);
    }
  }
}

TEST_F(Conditioning, CollisionAvoidance) {
  // The robot against a floor box: min_distance t above the closest pair's distance.
  const std::string floor =
      "self_collision: false, formulation: per_pair, environment: [{name: floor, box: [10, 10, "
      "0.1], xyz: [0, 0, -2.2]}]";
  Problem problem;
  testing::TestPostures postures = AddPostures(problem, model_, {q_});
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  registry.Build(
      YAML::Load("{type: collision_avoidance, min_distance: 0, influence_distance: 10, " + floor +
                 "}"),
      TestContext(model_), postures, problem);
  const auto* collision = dynamic_cast<const CollisionAvoidanceConstraint*>(
      problem.constraints().at(0).constraint.get());
  ASSERT_NE(collision, nullptr);
  postures.kinematics[0]->UpdateFromConfiguration(q_);
  const std::vector<double> distances = collision->PairDistances(postures.kinematics[0]->data());
  const double closest = *std::min_element(distances.begin(), distances.end());
  ASSERT_GT(closest, 0.1);
  for (double t : kAmounts) {
    ExpectViolation("{type: collision_avoidance, min_distance: " + Num(closest + t) +
                        ", influence_distance: " + Num(closest + t + 0.05) + ", " + floor + "}",
                    t);
  }
}

}  // namespace
}  // namespace wbp
