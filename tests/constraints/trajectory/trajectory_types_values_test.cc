// Values of the contact and gait constraint types at hand-made points: points on and off the
// surface, forces on the cone's boundary, the centre of pressure of a known torque, grasp
// limits at their bounds, complementarity products, and mirrored / shifted periodic knots.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/geometry/plane_tangent_basis.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "tests/constraints/constraint_test_support.h"
#include "tests/constraints/trajectory/trajectory_test_support.h"

namespace wbp {
namespace {

using testing::BuildEntry;
using testing::Example;
using testing::Humanoid;
using testing::HumanoidLayout;
using testing::MakeFixture;
using testing::Quadruped;
using testing::QuadrupedLayout;
using testing::RandomTrajectoryPoint;
using testing::SetBlock;
using testing::TrajectoryFixture;

// The values of the constraint binding named `name` at x, with its bounds.
struct Rows {
  Eigen::VectorXd g, lower, upper;
};
Rows Evaluate(TrajectoryFixture& fixture, const std::string& name, const Eigen::VectorXd& x) {
  Problem& problem = fixture.problem;
  problem.Finalize();
  const auto& bindings = problem.constraints();
  for (size_t i = 0; i < bindings.size(); ++i) {
    if (bindings[i].constraint->name() != name) continue;
    Rows rows;
    rows.g.resize(bindings[i].constraint->num_rows());
    problem.EvaluateConstraintTerm(ConstraintId{static_cast<int>(i)}, x, rows.g, nullptr);
    rows.lower = bindings[i].constraint->lower_bounds();
    rows.upper = bindings[i].constraint->upper_bounds();
    return rows;
  }
  ADD_FAILURE() << "no constraint named " << name;
  return {};
}

bool Has(const TrajectoryFixture& fixture, const std::string& name) {
  for (const auto& binding : fixture.problem.constraints()) {
    if (binding.constraint->name() == name) return true;
  }
  return false;
}

double Weight(const Model& model) { return model.total_mass * model.gravity_W.norm(); }

#define REQUIRE_MODELS() \
  if (!Humanoid() || !Quadruped()) GTEST_SKIP() << "bundled models are missing"

TEST(TrajectoryTypeValues, ContactPointsOnThePlaneAndAboveIt) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Quadruped(), QuadrupedLayout());
  BuildEntry(*fixture, R"(type: contact
name: fl
contact: front_left
frame: front_left_foot_contact
points: [[0.01, 0, 0]]
surface: {type: plane, point: [0, 0, 0.1], normal: [0, 0, 2],
          region: [[-1, -1, 0.1], [1, -1, 0.1], [1, 1, 0.1], [-1, 1, 0.1]]}
clearance: 0.03
)");
  // Active at 0 and 1 (force blocks): on surface, region, no slip 0 -> 1; inactive at 2, 3:
  // clearance; a point row at every knot.
  EXPECT_TRUE(Has(*fixture, "fl.on_surface@0"));
  EXPECT_TRUE(Has(*fixture, "fl.no_slip@1"));
  EXPECT_FALSE(Has(*fixture, "fl.no_slip@0"));
  EXPECT_FALSE(Has(*fixture, "fl.no_slip@2"));
  EXPECT_TRUE(Has(*fixture, "fl.clearance@2"));
  EXPECT_FALSE(Has(*fixture, "fl.clearance@1"));
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(Has(*fixture, "fl.point@" + std::to_string(k)));

  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 7);
  SetBlock(fixture->problem, "contact/front_left/points@0", Eigen::Vector3d(0.3, -0.2, 0.1), x);
  Rows on = Evaluate(*fixture, "fl.on_surface@0", x);
  ASSERT_EQ(on.g.size(), 5);  // gap + 4 edges
  EXPECT_NEAR(on.g[0], 0.0, 1e-15);
  EXPECT_EQ(on.lower[0], 0.0);
  EXPECT_EQ(on.upper[0], 0.0);
  for (int j = 1; j < 5; ++j) EXPECT_LT(on.g[j], 0.0);  // inside the region
  SetBlock(fixture->problem, "contact/front_left/points@0", Eigen::Vector3d(1.2, -0.2, 0.101), x);
  on = Evaluate(*fixture, "fl.on_surface@0", x);
  EXPECT_NEAR(on.g[0], 1e-3, 1e-12);                 // 1 mm above: violates by 1e-3 m
  EXPECT_NEAR(on.g.tail(4).maxCoeff(), 0.2, 1e-12);  // 0.2 m beyond the edge x = 1
  EXPECT_EQ(on.upper[2], 0.0);

  // Clearance at an inactive knot: the gap, bounded below by 0.03 m.
  SetBlock(fixture->problem, "contact/front_left/points@2", Eigen::Vector3d(0, 0, 0.12), x);
  const Rows clearance = Evaluate(*fixture, "fl.clearance@2", x);
  EXPECT_NEAR(clearance.g[0], 0.02, 1e-12);
  EXPECT_EQ(clearance.lower[0], 0.03);

  // No slip: c[1] - c[0].
  SetBlock(fixture->problem, "contact/front_left/points@1", Eigen::Vector3d(1.3, -0.1, 0.2), x);
  const Rows slip = Evaluate(*fixture, "fl.no_slip@1", x);
  EXPECT_TRUE(slip.g.isApprox(Eigen::Vector3d(0.1, 0.1, 0.099), 1e-12));

  // The point row is zero where the points block holds the frame point.
  const Model& model = *fixture->model;
  const Eigen::VectorXd q =
      x.segment(fixture->problem.block_offset(fixture->problem.GetBlockId("q@3")), model.nq);
  PostureKinematics kinematics(fixture->model);
  kinematics.UpdateFromConfiguration(q);
  const int frame = model.GetFrame("front_left_foot_contact");
  const Eigen::Vector3d p =
      FramePose(model, kinematics.data(), frame) * Eigen::Vector3d(0.01, 0, 0);
  SetBlock(fixture->problem, "contact/front_left/points@3", p, x);
  EXPECT_LT(Evaluate(*fixture, "fl.point@3", x).g.norm(), 1e-12);
  SetBlock(fixture->problem, "contact/front_left/points@3", p + Eigen::Vector3d(0, 0, 1e-3), x);
  EXPECT_TRUE(Evaluate(*fixture, "fl.point@3", x).g.isApprox(Eigen::Vector3d(0, 0, 1e-3), 1e-9));
}

TEST(TrajectoryTypeValues, NoSlipNeedsBothKnotsInTheSpan) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Quadruped(), QuadrupedLayout());
  // hind_left is active at every knot; the span [1, 3] leaves out the step 0 -> 1.
  BuildEntry(*fixture, R"(type: contact
name: hl
contact: hind_left
frame: hind_left_foot_contact
points: [[0, 0, 0]]
surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
knots: [1, 3]
)");
  EXPECT_FALSE(Has(*fixture, "hl.no_slip@1"));
  EXPECT_TRUE(Has(*fixture, "hl.no_slip@2"));
  EXPECT_TRUE(Has(*fixture, "hl.no_slip@3"));
  EXPECT_FALSE(Has(*fixture, "hl.point@0"));
  EXPECT_TRUE(Has(*fixture, "hl.on_surface@1"));
  EXPECT_FALSE(Has(*fixture, "hl.clearance@1"));
  // A free schedule: only the point rows.
  BuildEntry(*fixture, R"(type: contact
name: free
contact: front_left
frame: front_left_foot_contact
points: [[0, 0, 0]]
surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
schedule: free
)");
  int free_blocks = 0;
  for (const auto& binding : fixture->problem.constraints()) {
    const std::string& name = binding.constraint->name();
    if (name.rfind("free.", 0) == 0) {
      ++free_blocks;
      EXPECT_EQ(name.rfind("free.point@", 0), 0u) << name;
    }
  }
  EXPECT_EQ(free_blocks, 4);
}

TEST(TrajectoryTypeValues, BarGapAndAxialPosition) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  BuildEntry(*fixture, R"(type: contact
name: bar
contact: right_hand
frame: r_hand_grasp
points: [[0, 0, 0]]
surface: {type: bar, end_a: [0, 0, 1], end_b: [0, 2, 1], radius: 0.02}
)");
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 3);
  SetBlock(fixture->problem, "contact/right_hand/points@1", Eigen::Vector3d(0, 0.5, 1.021), x);
  Rows rows = Evaluate(*fixture, "bar.on_surface@1", x);
  ASSERT_EQ(rows.g.size(), 2);
  EXPECT_NEAR(rows.g[0], 1e-3, 1e-12);
  EXPECT_NEAR(rows.g[1], 0.5, 1e-12);
  EXPECT_EQ(rows.lower[1], 0.0);
  EXPECT_NEAR(rows.upper[1], 2.0, 1e-15);
  // Beyond end_a: distance to the end, axial position negative.
  SetBlock(fixture->problem, "contact/right_hand/points@1", Eigen::Vector3d(0, -0.3, 1.4), x);
  rows = Evaluate(*fixture, "bar.on_surface@1", x);
  EXPECT_NEAR(rows.g[0], 0.5 - 0.02, 1e-12);
  EXPECT_NEAR(rows.g[1], -0.3, 1e-12);
}

// A bar of radius 0 is its axis: an active point is on it by its two offsets across the axis
// (linear rows, defined on the axis itself), plus the axial position.
TEST(TrajectoryTypeValues, BarAxisOffsetsAndAxialPosition) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  BuildEntry(*fixture, R"(type: contact
name: bar
contact: right_hand
frame: r_hand_grasp
points: [[0, 0, 0]]
surface: {type: bar, end_a: [0, 0, 1], end_b: [0, 2, 1], radius: 0}
)");
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 3);
  // Across the axis (world y): t1 = world x, t2 = y x x = -z (PlaneTangentBasis).
  SetBlock(fixture->problem, "contact/right_hand/points@1", Eigen::Vector3d(0.01, 0.5, 1.02), x);
  Rows rows = Evaluate(*fixture, "bar.on_surface@1", x);
  ASSERT_EQ(rows.g.size(), 3);
  EXPECT_NEAR(rows.g[0], 0.01, 1e-12);
  EXPECT_NEAR(rows.g[1], -0.02, 1e-12);
  EXPECT_NEAR(rows.g[2], 0.5, 1e-12);
  EXPECT_EQ(rows.lower[0], 0.0);
  EXPECT_EQ(rows.upper[0], 0.0);
  EXPECT_EQ(rows.upper[1], 0.0);
  EXPECT_NEAR(rows.upper[2], 2.0, 1e-15);
  // On the axis: both offsets exactly 0 (where the distance row would have no derivative).
  SetBlock(fixture->problem, "contact/right_hand/points@1", Eigen::Vector3d(0, 1.5, 1), x);
  rows = Evaluate(*fixture, "bar.on_surface@1", x);
  EXPECT_EQ(rows.g[0], 0.0);
  EXPECT_EQ(rows.g[1], 0.0);
  EXPECT_NEAR(rows.g[2], 1.5, 1e-12);
}

TEST(TrajectoryTypeValues, FrictionConeBoundary) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Quadruped(), QuadrupedLayout());
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, 0.0, 1.0).normalized();
  BuildEntry(*fixture,
             "{type: friction_cone, name: lin, contact: front_left, mu: 0.5, cone: linear, "
             "edges: 4, normal: [0.3, 0, 1]}");
  BuildEntry(*fixture,
             "{type: friction_cone, name: ex, contact: hind_left, mu: 0.5, normal: [0.3, 0, 1], "
             "smoothing: 1e-5}");
  BuildEntry(
      *fixture,
      "{type: friction_cone, name: ex_default, contact: hind_left, mu: 0.5, normal: [0.3, 0, "
      "1]}");
  const double W = Weight(*fixture->model);
  Eigen::Vector3d t1, t2;
  PlaneTangentBasis(n, t1, t2);
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 5);
  const double Fn = 0.3 * W;
  // On facet 0 of the pyramid (e_0 at 45 degrees from t1).
  const Eigen::Vector3d e0 = (t1 + t2).normalized();
  const Eigen::Vector3d on_facet = Fn * n + 0.5 * std::cos(M_PI / 4) * Fn * e0;
  SetBlock(fixture->problem, "contact/front_left/force@0", on_facet, x);
  Rows lin = Evaluate(*fixture, "lin.cone@0", x);
  ASSERT_EQ(lin.g.size(), 5);
  EXPECT_NEAR(lin.g[0], 0.0, 1e-14);
  for (int i = 1; i < 4; ++i) EXPECT_LT(lin.g[i], 0.0);
  EXPECT_NEAR(lin.g[4], 0.3, 1e-14);  // F_n / W_g
  SetBlock(fixture->problem, "contact/front_left/force@0", on_facet + 1e-3 * W * e0, x);
  EXPECT_NEAR(Evaluate(*fixture, "lin.cone@0", x).g[0], 1e-3, 1e-14);
  // On the exact cone's boundary: 0 up to the smoothing's s^2 / (2 mu f_n) ~ 3e-10.
  const Eigen::Vector3d on_cone = Fn * n + 0.5 * Fn * (0.6 * t1 + 0.8 * t2);
  SetBlock(fixture->problem, "contact/hind_left/force@2", on_cone, x);
  const Rows ex = Evaluate(*fixture, "ex.cone@2", x);
  EXPECT_NEAR(ex.g[0], 0.0, 1e-9);
  EXPECT_LT(ex.g[0], 0.0);
  EXPECT_EQ(ex.lower[0], 0.0);
  // Inside by 1e-3 W_g of tangential force: reads ~1e-3.
  SetBlock(fixture->problem, "contact/hind_left/force@2",
           on_cone - 1e-3 * W * (0.6 * t1 + 0.8 * t2), x);
  EXPECT_NEAR(Evaluate(*fixture, "ex.cone@2", x).g[0], 1e-3, 1e-8);
  // F = 0 is outside (the smooth form keeps F_n >= s W_g / mu).
  SetBlock(fixture->problem, "contact/hind_left/force@2", Eigen::Vector3d::Zero(), x);
  EXPECT_NEAR(Evaluate(*fixture, "ex.cone@2", x).g[0], -1e-5, 1e-15);
  // The default smoothing is 1e-2 of the weight.
  EXPECT_NEAR(Evaluate(*fixture, "ex_default.cone@2", x).g[0], -1e-2, 1e-15);
}

TEST(TrajectoryTypeValues, CenterOfPressureOfAKnownTorque) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  BuildEntry(*fixture, Example("friction_cone"));
  const double W = Weight(*fixture->model);
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 9);
  // The sole's corners on the ground, a force F at c + d, torque tau = d x F about the mean c.
  Eigen::VectorXd c(12);
  c << 0.52, 0.16, 0, 0.52, 0.04, 0, 0.28, 0.16, 0, 0.28, 0.04, 0;
  const Eigen::Vector3d mean(0.4, 0.1, 0.0);
  const Eigen::Vector4d w(0.1, 0.4, 0.2, 0.3);  // convex weights
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) d += w[i] * (c.segment<3>(3 * i) - mean);
  const Eigen::Vector3d F(0.05 * W, -0.02 * W, 0.4 * W);
  SetBlock(fixture->problem, "contact/left_foot/points@1", c, x);
  SetBlock(fixture->problem, "contact/left_foot/force@1", F, x);
  SetBlock(fixture->problem, "contact/left_foot/torque@1", d.cross(F) + Eigen::Vector3d(0, 0, 3.0),
           x);  // plus a yaw torque (unbounded)
  SetBlock(fixture->problem, "left_foot_friction/normal_force_shares@1", F.z() * w, x);
  const Rows rows = Evaluate(*fixture, "left_foot_friction.center_of_pressure@1", x);
  EXPECT_LT(rows.g.norm(), 1e-14);
  EXPECT_EQ(rows.lower, Eigen::Vector3d::Zero());
  // The same torque with a CoP 1 mm further along world x: the t1 row reads -1e-3 F_n / W_g.
  SetBlock(fixture->problem, "contact/left_foot/torque@1",
           (d + Eigen::Vector3d(1e-3, 0, 0)).cross(F) + Eigen::Vector3d(0, 0, 3.0), x);
  const Rows moved = Evaluate(*fixture, "left_foot_friction.center_of_pressure@1", x);
  EXPECT_NEAR(moved.g[1], 1e-3 * 0.4, 1e-14);
  EXPECT_NEAR(moved.g[2], 0.0, 1e-14);
}

TEST(TrajectoryTypeValues, TorsionalFrictionAtItsBounds) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  BuildEntry(*fixture, Example("friction_cone"));  // torsion: 0.05 (m)
  const double W = Weight(*fixture->model);
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 4);
  const Eigen::Vector3d F(0.05 * W, -0.02 * W, 0.4 * W);
  const double F_n = F.z();
  // Torque about the normal at its upper bound 0.05 F_n, with tangential torque that the rows
  // ignore: row 0 (gamma F_n - n . tau) reads 0, row 1 (gamma F_n + n . tau) 2 gamma F_n / W_g.
  SetBlock(fixture->problem, "contact/left_foot/force@1", F, x);
  SetBlock(fixture->problem, "contact/left_foot/torque@1", Eigen::Vector3d(3.0, -2.0, 0.05 * F_n),
           x);
  Rows rows = Evaluate(*fixture, "left_foot_friction.torsion@1", x);
  ASSERT_EQ(rows.g.size(), 2);
  EXPECT_NEAR(rows.g[0], 0.0, 1e-14);
  EXPECT_NEAR(rows.g[1], 2 * 0.05 * 0.4, 1e-14);
  EXPECT_EQ(rows.lower, Eigen::Vector2d::Zero());
  EXPECT_TRUE(std::isinf(rows.upper[0]) && std::isinf(rows.upper[1]));
  // 1e-3 W_g m beyond it, either way: the violated row reads -1e-3 (m).
  SetBlock(fixture->problem, "contact/left_foot/torque@1",
           Eigen::Vector3d(0, 0, 0.05 * F_n + 1e-3 * W), x);
  EXPECT_NEAR(Evaluate(*fixture, "left_foot_friction.torsion@1", x).g[0], -1e-3, 1e-14);
  SetBlock(fixture->problem, "contact/left_foot/torque@1",
           Eigen::Vector3d(0, 0, -0.05 * F_n - 1e-3 * W), x);
  EXPECT_NEAR(Evaluate(*fixture, "left_foot_friction.torsion@1", x).g[1], -1e-3, 1e-14);
  // A contact without a torque block (the hand is a point contact) gets no torsion rows.
  auto hand = MakeFixture(Humanoid(), HumanoidLayout());
  BuildEntry(*hand,
             "{type: friction_cone, name: hand, contact: right_hand, mu: 0.9, "
             "torsion: 0.02}");
  EXPECT_TRUE(Has(*hand, "hand.cone@1"));
  EXPECT_FALSE(Has(*hand, "hand.torsion@1"));
}

TEST(TrajectoryTypeValues, GraspLimitsAtTheirBounds) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  BuildEntry(*fixture,
             "{type: grasp_limits, name: g, contact: left_foot, frame: l_foot_sole, force_max: "
             "500, torque_max: [10, 20, 30]}");
  const Model& model = *fixture->model;
  const double W = Weight(model);
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 4);
  SetBlock(fixture->problem, "contact/left_foot/force@2", Eigen::Vector3d(300, 0, 400), x);
  EXPECT_NEAR(Evaluate(*fixture, "g.force@2", x).g[0], 0.0, 1e-15);
  SetBlock(fixture->problem, "contact/left_foot/force@2", Eigen::Vector3d(300, 0, 400.8), x);
  EXPECT_NEAR(Evaluate(*fixture, "g.force@2", x).g[0], 0.8 * 0.8 / W, 1e-3 / W);
  const Eigen::VectorXd q =
      x.segment(fixture->problem.block_offset(fixture->problem.GetBlockId("q@2")), model.nq);
  PostureKinematics kinematics(fixture->model);
  kinematics.UpdateFromConfiguration(q);
  const Eigen::Matrix3d R_WF =
      FramePose(model, kinematics.data(), model.GetFrame("l_foot_sole")).linear();
  SetBlock(fixture->problem, "contact/left_foot/torque@2", R_WF * Eigen::Vector3d(10, -20, 15), x);
  const Rows torque = Evaluate(*fixture, "g.torque@2", x);
  EXPECT_TRUE(torque.g.isApprox(Eigen::Vector3d(10, -20, 15) / W, 1e-12));
  EXPECT_TRUE(torque.upper.isApprox(Eigen::Vector3d(10, 20, 30) / W, 1e-15));
  EXPECT_TRUE(torque.lower.isApprox(-torque.upper, 1e-15));
}

TEST(TrajectoryTypeValues, ComplementarityProducts) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Quadruped(), QuadrupedLayout());
  BuildEntry(*fixture,
             "{type: complementarity, name: c, contact: hind_left, eps: 0.002, surface: {type: "
             "plane, point: [0, 0, 0], normal: [0, 0, 1]}}");
  const double W = Weight(*fixture->model);
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 8);
  SetBlock(fixture->problem, "contact/hind_left/points@1", Eigen::Vector3d(0.2, 0.1, 0.01), x);
  SetBlock(fixture->problem, "contact/hind_left/force@1", Eigen::Vector3d(1, 2, 5), x);
  const Rows product = Evaluate(*fixture, "c.complementarity@1", x);
  EXPECT_NEAR(product.g[0], 0.01 * 5 / W, 1e-15);
  EXPECT_NEAR(product.upper[0], 0.002 / W, 1e-18);
  EXPECT_NEAR(Evaluate(*fixture, "c.gap@1", x).g[0], 0.01, 1e-15);
  EXPECT_NEAR(Evaluate(*fixture, "c.normal_force@1", x).g[0], 5 / W, 1e-15);
  // The step's load between F_n[0] and F_n[1]: the load row is <= 0; slip rows lambda t . dc.
  SetBlock(fixture->problem, "contact/hind_left/force@0", Eigen::Vector3d(0, 0, 2), x);
  SetBlock(fixture->problem, "c/slip_load@1", Eigen::VectorXd::Constant(1, 3.0), x);
  EXPECT_NEAR(Evaluate(*fixture, "c.slip_load@1", x).g[0], (3 - 2) * (3 - 5) / (W * W), 1e-18);
  SetBlock(fixture->problem, "c/slip_load@1", Eigen::VectorXd::Constant(1, 2.0), x);
  EXPECT_NEAR(Evaluate(*fixture, "c.slip_load@1", x).g[0], 0.0, 1e-18);
  SetBlock(fixture->problem, "contact/hind_left/points@0", Eigen::Vector3d(0.19, 0.13, 0.5), x);
  const Rows slip = Evaluate(*fixture, "c.slip@1", x);
  EXPECT_NEAR(slip.g[0], 2.0 * 0.01 / W, 1e-15);   // t1 = x
  EXPECT_NEAR(slip.g[1], 2.0 * -0.03 / W, 1e-15);  // t2 = y
  EXPECT_NEAR(slip.upper[0], 0.002 / W, 1e-18);
}

// The sagittal mirror of a humanoid configuration and its velocities (the docs' M).
struct Mirrored {
  Eigen::VectorXd q, v;
};
Mirrored Mirror(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                const Eigen::Vector3d& stride) {
  Mirrored out{q, v};
  out.q[0] = q[0] + stride.x();
  out.q[1] = -q[1] + stride.y();
  out.q[2] = q[2] + stride.z();
  out.q[4] = -q[4];
  out.q[6] = -q[6];
  out.v[0] = -v[0];
  out.v[2] = -v[2];
  out.v[4] = -v[4];
  for (int b = 0; b < model.num_bodies(); ++b) {
    const std::string& name = model.bodies[b].joint_name;
    if (model.bodies[b].idx_q < 0 || model.bodies[b].joint_type == JointType::kFloating) continue;
    std::string other = name;
    if (name.rfind("l_", 0) == 0) other[0] = 'r';
    if (name.rfind("r_", 0) == 0) other[0] = 'l';
    const Body& source = model.bodies[*model.FindJoint(other)];
    // Roll and yaw joints (x, z axes) change sign; pitch joints (y) keep it.
    const char axis = name[name.size() - 1] == '2' ? name[name.size() - 2] : name.back();
    const double sign = (axis == 'x' || axis == 'z') ? -1.0 : 1.0;
    out.q[model.bodies[b].idx_q] = sign * q[source.idx_q];
    out.v[model.bodies[b].idx_v] = sign * v[source.idx_v];
  }
  return out;
}

TEST(TrajectoryTypeValues, AMirroredKnotSatisfiesPeriodicWithMirror) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  // The example maps every left joint to its right one, and the back's roll and yaw joints to
  // themselves, with the sign of the joint's axis (x and z flip, y does not).
  BuildEntry(*fixture, Example("periodic"));
  const Model& model = *fixture->model;
  const double W = Weight(model);
  const Problem& problem = fixture->problem;
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 21);
  auto block = [&](const std::string& name) {
    return Eigen::VectorXd(x.segment(problem.block_offset(problem.GetBlockId(name)),
                                     problem.block(problem.GetBlockId(name)).size()));
  };
  const Eigen::Vector3d stride(0.3, 0, 0);
  const Mirrored m = Mirror(model, block("q@0"), block("v@0"), stride);
  SetBlock(problem, "q@2", m.q, x);
  SetBlock(problem, "v@2", m.v, x);
  const Eigen::Vector3d r = block("com@0"), rd = block("com_velocity@0"),
                        L = block("angular_momentum@0");
  SetBlock(problem, "com@2", Eigen::Vector3d(r.x() + 0.3, -r.y(), r.z()), x);
  SetBlock(problem, "com_velocity@2", Eigen::Vector3d(rd.x(), -rd.y(), rd.z()), x);
  SetBlock(problem, "angular_momentum@2", Eigen::Vector3d(-L.x(), L.y(), -L.z()), x);
  fixture->problem.Finalize();
  Eigen::VectorXd g(fixture->problem.num_constraints());
  fixture->problem.EvaluateConstraints(x, g);
  ASSERT_EQ(g.size(), 2 * model.nv + 9);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
  // The base rows are Difference(M(q[0]), q[2]): 1 mm along y at the end reads 1e-3 m in
  // the rows of the mirrored base's axes.
  Eigen::VectorXd q_end = m.q;
  q_end[1] += 1e-3;
  SetBlock(problem, "q@2", q_end, x);
  const Rows base = Evaluate(*fixture, "half_stride.q_base", x);
  Eigen::VectorXd expected(model.nv);
  Difference(model, m.q, q_end, expected);
  EXPECT_TRUE(base.g.isApprox(expected.head(6), 1e-9));
  EXPECT_NEAR(base.g.tail(3).norm(), 1e-3, 1e-12);
  // L rows are scaled by W_g.
  SetBlock(problem, "angular_momentum@2", Eigen::Vector3d(-L.x() + 1, L.y(), -L.z()), x);
  const Rows momentum = Evaluate(*fixture, "half_stride.angular_momentum", x);
  EXPECT_NEAR(momentum.g[0], 1 / W, 1e-15);
}

// Under a map the model is not symmetric for (one pair of hip joints swapped, every other joint
// to itself), a mirrored posture's CoM is not the mirrored CoM: `periodic` then relates q, v
// and r' only (its r and L rows would tie the first posture to com(M q) = M com(q)).
TEST(TrajectoryTypeValues, PeriodicWithAMirrorTheModelLacksRelatesQVAndCoMVelocity) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  BuildEntry(*fixture, R"(type: periodic
name: half_stride
stride: [0.3, 0, 0]
mirror: {joints: [[l_leg_hpx, r_leg_hpx, -1]]})");
  const Model& model = *fixture->model;
  fixture->problem.Finalize();
  EXPECT_EQ(fixture->problem.num_constraints(), 2 * model.nv + 3);
  std::vector<std::string> blocks;
  for (const auto& binding : fixture->problem.constraints()) {
    blocks.push_back(binding.constraint->name());
  }
  EXPECT_EQ(blocks,
            (std::vector<std::string>{"half_stride.q_base", "half_stride.q#0", "half_stride.q#1",
                                      "half_stride.v#0", "half_stride.v#1", "half_stride.v#2",
                                      "half_stride.com_velocity"}));
}

TEST(TrajectoryTypeValues, AShiftedKnotSatisfiesPeriodic) {
  REQUIRE_MODELS();
  auto fixture = MakeFixture(Quadruped(), QuadrupedLayout());
  BuildEntry(*fixture, "{type: periodic, name: p, stride: [0.4, 0.1, 0], knots: [1, 3]}");
  const Model& model = *fixture->model;
  const Problem& problem = fixture->problem;
  Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, 2);
  auto block = [&](const std::string& name) {
    return Eigen::VectorXd(x.segment(problem.block_offset(problem.GetBlockId(name)),
                                     problem.block(problem.GetBlockId(name)).size()));
  };
  Eigen::VectorXd q = block("q@1");
  q[0] += 0.4;
  q[1] += 0.1;
  SetBlock(problem, "q@3", q, x);
  SetBlock(problem, "v@3", block("v@1"), x);
  SetBlock(problem, "com@3", block("com@1") + Eigen::Vector3d(0.4, 0.1, 0), x);
  SetBlock(problem, "com_velocity@3", block("com_velocity@1"), x);
  SetBlock(problem, "angular_momentum@3", block("angular_momentum@1"), x);
  fixture->problem.Finalize();
  Eigen::VectorXd g(fixture->problem.num_constraints());
  fixture->problem.EvaluateConstraints(x, g);
  ASSERT_EQ(g.size(), 2 * model.nv + 9);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace wbp
