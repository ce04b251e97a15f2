// Values of every built-in constraint at hand-checkable configurations of a two-body model:
// a floating base with a link on a z revolute joint 1 m along x, and a frame "tip" 1 m further
// along the link's x. With the base at the origin and the joint at 90 deg: tip at (1, 1, 0)
// with orientation Rz(90 deg), CoM at (0.5, 0.25, 0) (unit masses at the base origin and at
// the link's midpoint).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "constraints/com_constraint.h"
#include "constraints/constraint_registry.h"
#include "constraints/fixed_orientation_constraint.h"
#include "constraints/fixed_position_constraint.h"
#include "constraints/posture_kinematics.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

using testing::AddPostures;
using testing::TestContext;

std::shared_ptr<const Model> ArmModel() {
  auto model = std::make_shared<Model>();
  model->name = "arm";
  Body base;
  base.name = "base";
  base.joint_type = JointType::kFloating;
  base.inertia.mass = 1.0;
  base.inertia.I_Bcm = Eigen::Matrix3d::Identity() * 0.01;
  Body link;
  link.name = "link";
  link.parent = 0;
  link.joint_name = "elbow";
  link.joint_type = JointType::kRevolute;
  link.X_PB0.translation() = Eigen::Vector3d(1, 0, 0);
  link.axis_B = Eigen::Vector3d::UnitZ();
  link.limits.lower = -2.0;
  link.limits.upper = 2.0;
  link.inertia.mass = 1.0;
  link.inertia.p_BBcm = Eigen::Vector3d(0.5, 0, 0);
  link.inertia.I_Bcm = Eigen::Matrix3d::Identity() * 0.01;
  model->bodies = {base, link};
  model->Finalize();
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  X_LT.translation() = Eigen::Vector3d(1, 0, 0);
  model->AddFrame("tip", 1, X_LT);
  return model;
}

// q: base at the origin, identity orientation, elbow at `angle`.
Eigen::VectorXd ArmConfiguration(const Model& model, double angle) {
  Eigen::VectorXd q = model.NeutralConfiguration();
  q[7] = angle;
  return q;
}

// Builds one entry on postures at the given elbow angles and returns g at the initial point.
Eigen::VectorXd Values(const std::string& yaml, const std::vector<double>& angles,
                       std::vector<std::string>* row_names = nullptr) {
  auto model = ArmModel();
  Problem problem;
  std::vector<Eigen::VectorXd> qs;
  for (double a : angles) qs.push_back(ArmConfiguration(*model, a));
  testing::TestPostures postures = AddPostures(problem, model, qs);
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  registry.Build(YAML::Load(yaml), TestContext(model), postures, problem);
  problem.Finalize();
  Eigen::VectorXd g(problem.num_constraints());
  problem.EvaluateConstraints(problem.x_initial(), g);
  if (row_names) {
    row_names->clear();
    for (int r = 0; r < problem.num_constraints(); ++r) {
      row_names->push_back(problem.constraint_row_name(r));
    }
  }
  return g;
}

constexpr double kTol = 1e-12;
const double kQuarter = M_PI / 2;

TEST(BuiltinConstraintValues, PositionInWorldAndRelative) {
  std::vector<std::string> names;
  Eigen::VectorXd g = Values("{type: position, name: tip_box, frame: tip}", {kQuarter}, &names);
  ASSERT_EQ(g.size(), 3);
  EXPECT_NEAR(g[0], 1.0, kTol);
  EXPECT_NEAR(g[1], 1.0, kTol);
  EXPECT_NEAR(g[2], 0.0, kTol);
  EXPECT_EQ(names[0], "tip_box.p_W[x]");
  EXPECT_EQ(names[2], "tip_box.p_W[z]");
  g = Values("{type: position, frame: tip, relative_to: link, points: [[0, 0, 0], [0, 1, 0]]}",
             {kQuarter}, &names);
  ASSERT_EQ(g.size(), 6);
  EXPECT_NEAR(g[0], 1.0, kTol);
  EXPECT_NEAR(g[1], 0.0, kTol);
  EXPECT_NEAR(g[3], 1.0, kTol);
  EXPECT_NEAR(g[4], 1.0, kTol);
}

// The cone row of an angle (rad) for a tolerance (rad), b = 3 tol:
// (sqrt(tol^2 + b^2) sqrt(angle^2 + b^2) - b^2) / tol.
double Cone(double angle, double tolerance) {
  const double b2 = 9 * tolerance * tolerance;
  return (std::sqrt(tolerance * tolerance + b2) * std::sqrt(angle * angle + b2) - b2) / tolerance;
}
const double kOneDeg = M_PI / 180;

TEST(BuiltinConstraintValues, OrientationConeAndLog) {
  std::vector<std::string> names;
  EXPECT_NEAR(Values("{type: orientation, frame: tip, rpy_deg: [0, 0, 90], tolerance_deg: 1}",
                     {kQuarter}, &names)[0],
              Cone(0.0, kOneDeg), kTol);
  EXPECT_EQ(names[0], "orientation.cone");
  // 90 deg away from identity.
  EXPECT_NEAR(Values("{type: orientation, frame: tip, tolerance_deg: 1}", {kQuarter})[0],
              Cone(kQuarter, kOneDeg), 1e-9);
  // Quaternion of Rz(45 deg): 45 deg away.
  EXPECT_NEAR(Values("{type: orientation, frame: tip, tolerance_deg: 1, quaternion_wxyz: "
                     "[0.9238795325112867, 0, 0, 0.3826834323650898]}",
                     {kQuarter})[0],
              Cone(M_PI / 4, kOneDeg), 1e-7);
  // Relative to the base (identity here): same as world.
  EXPECT_NEAR(Values("{type: orientation, frame: tip, relative_to: base, rpy_deg: [0, 0, 90], "
                     "tolerance_deg: 1}",
                     {kQuarter})[0],
              Cone(0.0, kOneDeg), kTol);
  // Tolerance 0: the rotation vector of R_TF = Rz(90 deg), i.e. (0, 0, pi / 2).
  Eigen::VectorXd g =
      Values("{type: orientation, frame: tip, tolerance_deg: 0}", {kQuarter}, &names);
  ASSERT_EQ(g.size(), 3);
  EXPECT_NEAR(g[0], 0.0, kTol);
  EXPECT_NEAR(g[1], 0.0, kTol);
  EXPECT_NEAR(g[2], kQuarter, kTol);
  EXPECT_EQ(names[2], "orientation.log_R_TF[z]");
  // A half turn is pi away (the old sin-vee form read 0 there).
  g = Values("{type: orientation, frame: tip, rpy_deg: [0, 0, -90], tolerance_deg: 0}", {kQuarter});
  EXPECT_NEAR(g.norm(), M_PI, 1e-9);
}

TEST(BuiltinConstraintValues, GazeDirectionAndTarget) {
  std::vector<std::string> names;
  const double ten = 10 * kOneDeg;
  // The tip's x axis points along world y: angle 0 to y, 90 deg to x.
  EXPECT_NEAR(Values("{type: gaze_direction, frame: tip, axis: [1, 0, 0], target_direction: "
                     "[0, 2, 0], half_angle_deg: 10}",
                     {kQuarter}, &names)[0],
              Cone(0.0, ten), kTol);
  EXPECT_EQ(names[0], "gaze_direction.cone");
  EXPECT_NEAR(Values("{type: gaze_direction, frame: tip, axis: [1, 0, 0], target_direction: "
                     "[1, 0, 0], half_angle_deg: 10}",
                     {kQuarter})[0],
              Cone(kQuarter, ten), 1e-9);
  // From the tip (1, 1, 0) to (2, 2, 0): 45 deg off its x axis (world y).
  EXPECT_NEAR(Values("{type: gaze_target, frame: tip, axis: [1, 0, 0], target: [2, 2, 0], "
                     "half_angle_deg: 10}",
                     {kQuarter})[0],
              Cone(M_PI / 4, ten), 1e-9);
  // Zero cone: two off-axis angles, 45 deg in total, and a target behind reads pi.
  Eigen::VectorXd g = Values(
      "{type: gaze_target, frame: tip, axis: [1, 0, 0], target: [2, 2, 0], "
      "half_angle_deg: 0}",
      {kQuarter}, &names);
  ASSERT_EQ(g.size(), 2);
  EXPECT_NEAR(std::max(std::abs(g[0]), std::abs(g[1])), M_PI / 4, kTol);
  EXPECT_NEAR(std::min(std::abs(g[0]), std::abs(g[1])), 0.0, kTol);
  EXPECT_EQ(names[1], "gaze_target.off_axis[2]");
  g = Values(
      "{type: gaze_direction, frame: tip, axis: [1, 0, 0], target_direction: [0, -1, 0], "
      "half_angle_deg: 0}",
      {kQuarter});
  EXPECT_NEAR(std::max(std::abs(g[0]), std::abs(g[1])), M_PI, kTol);
}

TEST(BuiltinConstraintValues, ComAndQuasiStatic) {
  std::vector<std::string> names;
  Eigen::VectorXd g = Values("{type: com}", {kQuarter}, &names);
  EXPECT_NEAR(g[0], 0.5, kTol);
  EXPECT_NEAR(g[1], 0.25, kTol);
  EXPECT_NEAR(g[2], 0.0, kTol);
  EXPECT_EQ(names[1], "com.p_WCm[y]");
  // Contacts at the base origin and the tip (1, 1, 0), weights 1/2 each: c = (0.5, 0.5) and the
  // shrunk combination is c, so g_xy = com_xy - c = (0, -0.25); sum of weights - 1 = 0.
  g = Values("{type: quasi_static, contacts: [base, tip], shrink_factor: 0.5}", {kQuarter}, &names);
  ASSERT_EQ(g.size(), 3);
  EXPECT_NEAR(g[0], 0.0, kTol);
  EXPECT_NEAR(g[1], -0.25, kTol);
  EXPECT_NEAR(g[2], 0.0, kTol);
  EXPECT_EQ(names[2], "quasi_static.sum_weights");
  // A {frame, points} contact adds one weight per point.
  g = Values("{type: quasi_static, contacts: [{frame: tip, points: [[0, 0, 0], [0, 1, 0]]}]}",
             {kQuarter});
  ASSERT_EQ(g.size(), 3);
}

TEST(BuiltinConstraintValues, PostureAndJointLimits) {
  std::vector<std::string> names;
  Eigen::VectorXd g = Values("{type: posture, joints: {elbow: [0, 1]}}", {kQuarter}, &names);
  ASSERT_EQ(g.size(), 1);
  EXPECT_NEAR(g[0], kQuarter, kTol);
  EXPECT_EQ(names[0], "posture.elbow");
  EXPECT_EQ(Values("{type: joint_limits}", {0.3}).size(), 1);
}

TEST(BuiltinConstraintValues, PostureBoundsIntersectUrdfLimits) {
  auto model = ArmModel();
  Problem problem;
  testing::TestPostures postures = AddPostures(problem, model, {ArmConfiguration(*model, 0.0)});
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  registry.Build(YAML::Load("{type: posture, joints_deg: {elbow: [null, 500]}}"),
                 TestContext(model), postures, problem);
  problem.Finalize();
  ASSERT_EQ(problem.num_constraints(), 1);
  EXPECT_EQ(problem.g_lower()[0], -2.0);
  EXPECT_EQ(problem.g_upper()[0], 2.0);
}

TEST(BuiltinConstraintValues, PointDistanceInMetres) {
  // lower 0: the smooth cone row of the distance; lower > 0: the distance.
  EXPECT_NEAR(
      Values("{type: point_distance, frame_a: base, frame_b: tip, upper: 3}", {kQuarter})[0],
      Cone(std::sqrt(2.0), 3.0), kTol);
  EXPECT_NEAR(Values("{type: point_distance, frame_a: base, frame_b: tip, lower: 1, upper: 3}",
                     {kQuarter})[0],
              std::sqrt(2.0), kTol);
  // upper = 0: the three coordinates of p_WQ - p_WP.
  const Eigen::VectorXd g =
      Values("{type: point_distance, frame_a: base, frame_b: tip, upper: 0}", {kQuarter});
  ASSERT_EQ(g.size(), 3);
  EXPECT_NEAR(g[0], 1.0, kTol);
  EXPECT_NEAR(g[1], 1.0, kTol);
}

TEST(BuiltinConstraintValues, FixedPositionAndOrientationAcrossPostures) {
  // Tip at (1, 1, 0) (90 deg), (2, 0, 0) (0 deg): g = p(second) - p(first) = (1, -1, 0).
  std::vector<std::string> names;
  Eigen::VectorXd g = Values("{type: fixed_position, frame: tip}", {kQuarter, 0.0}, &names);
  ASSERT_EQ(g.size(), 3);
  EXPECT_NEAR(g[0], 1.0, kTol);
  EXPECT_NEAR(g[1], -1.0, kTol);
  EXPECT_EQ(names[0], "fixed_position@1.dp_W[x]");
  // Three postures: first-to-second and first-to-third.
  EXPECT_EQ(Values("{type: fixed_position, frame: tip}", {0.1, 0.2, 0.3}).size(), 6);
  // M = Rz(90)^T Rz(0) = Rz(-90 deg): g = log(M) = -pi/2 z.
  g = Values("{type: fixed_orientation, frame: tip}", {kQuarter, 0.0});
  EXPECT_NEAR(g[0], 0.0, kTol);
  EXPECT_NEAR(g[1], 0.0, kTol);
  EXPECT_NEAR(g[2], -kQuarter, kTol);
  // The elbow's limits (+-2 rad) allow no half turn; 2 rad - (-2 rad) = 4 rad = 2 pi - 2.28:
  // the log map reads the short way round, 2 pi - 4 rad.
  g = Values("{type: fixed_orientation, frame: tip}", {2.0, -2.0});
  EXPECT_NEAR(g.norm(), 2 * M_PI - 4.0, 1e-9);
}

TEST(BuiltinConstraintValues, CppConstructionWithoutRegistry) {
  auto model = ArmModel();
  auto kinematics = std::make_shared<PostureKinematics>(model);
  kinematics->UpdateFromConfiguration(ArmConfiguration(*model, kQuarter));
  ComConstraint com("com", model, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Ones());
  EXPECT_EQ(com.num_rows(), 3);
  EXPECT_THROW(ComConstraint("bad", nullptr, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(FixedPositionConstraint("bad", model, 99, Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace wbp
