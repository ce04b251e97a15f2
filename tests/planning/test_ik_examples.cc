// The bundled IK examples (examples/ik/) solved through the library, every constraint verified
// independently of the solver: by the spec checker (planning/ik_check.h: its own forward
// kinematics reading of each entry) and, for collisions, by FCL called directly here.

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include "constraints/collision/collision_avoidance_constraint.h"
#include "constraints/collision/collision_shapes.h"
#include "core/kinematics/kinematics.h"
#include "planning/ik_check.h"
#include "planning/ik_sequence.h"
#include "planning/ik_spec.h"
#include "tests/common/direct_fcl_shape.h"

namespace wbp {
namespace {

constexpr double kTolerance = 1e-5;

// Smallest FCL distance over robot-robot shape pairs on bodies that are not parent and child
// (the examples exclude nothing else), and from each robot shape to `environment`.
double SmallestDistance(const Model& model, const Eigen::VectorXd& q,
                        const std::vector<CollisionGeometry>& environment, std::string* where) {
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  struct Placed {
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    fcl::Transform3d X;
    int body;
    std::string name;
  };
  std::vector<Placed> robot, world;
  for (int b = 0; b < model.num_bodies(); ++b) {
    for (const CollisionGeometry& g : model.bodies[b].collisions) {
      fcl::Transform3d X;
      X.matrix() = (data.X_WB[b] * g.X_BG).matrix();
      robot.push_back({testing::DirectFclShape(g), X, b, g.name});
    }
  }
  for (const CollisionGeometry& g : environment) {
    fcl::Transform3d X;
    X.matrix() = g.X_BG.matrix();
    world.push_back({testing::DirectFclShape(g), X, -1, g.name});
  }
  auto nearest_geometry_ancestor = [&](int b) {
    for (int a = model.bodies[b].parent; a >= 0; a = model.bodies[a].parent) {
      if (!model.bodies[a].collisions.empty()) return a;
    }
    return -1;
  };
  double smallest = std::numeric_limits<double>::infinity();
  auto measure = [&](const Placed& a, const Placed& b) {
    fcl::DistanceRequestd request(true, false, 0.0, 0.0, 1e-10);  // unsigned: < 0 = overlap
    fcl::DistanceResultd result;
    fcl::distance(a.shape.get(), a.X, b.shape.get(), b.X, request, result);
    if (result.min_distance < smallest) {
      smallest = result.min_distance;
      *where = a.name + "|" + b.name;
    }
  };
  for (std::size_t i = 0; i < robot.size(); ++i) {
    for (std::size_t j = i + 1; j < robot.size(); ++j) {
      const int a = robot[i].body, b = robot[j].body;
      if (a == b || nearest_geometry_ancestor(a) == b || nearest_geometry_ancestor(b) == a)
        continue;
      measure(robot[i], robot[j]);
    }
    for (const Placed& w : world) measure(robot[i], w);
  }
  return smallest;
}

struct Solved {
  IkSpec spec;
  std::vector<IkSolution> solutions;
};

Solved SolveExample(const std::string& name) {
  Solved solved{LoadIkSpec(std::string(WBP_SOURCE_DIR) + "/examples/ik/" + name), {}};
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  auto solver = MakeSolver(solved.spec.solver_name, solved.spec.solver_options);
  solved.solutions = SolveIkSequence(solved.spec, registry, *solver);
  return solved;
}

// Types the single-posture checker leaves to the caller (they relate several postures).
bool RelatesPostures(const std::string& type) {
  return type == "fixed_position" || type == "fixed_orientation";
}

void ExpectVerified(const Solved& solved) {
  ASSERT_EQ(solved.solutions.size(), solved.spec.samples.size());
  for (std::size_t k = 0; k < solved.solutions.size(); ++k) {
    const IkSolution& s = solved.solutions[k];
    EXPECT_TRUE(s.ok) << "sample " << k << ": " << ToString(s.result.status) << " "
                      << s.result.message;
    const PostureCheck check = CheckIkPosture(solved.spec, s.q, static_cast<int>(k));
    EXPECT_LE(check.worst(), kTolerance);
    EXPECT_LT(check.quaternion_norm_error, 1e-12);
    for (const EntryCheck& e : check.entries) {
      EXPECT_TRUE(e.checked || RelatesPostures(e.type)) << e.name << ": " << e.detail;
      EXPECT_LE(e.violation, kTolerance) << e.name << ": " << e.detail;
    }
  }
}

TEST(IkExamples, HumanoidReach) {
  const Solved solved = SolveExample("humanoid_reach.yaml");
  ExpectVerified(solved);
  ASSERT_FALSE(solved.solutions.empty());
  const Eigen::VectorXd& q = solved.solutions.back().q;
  const Model& model = *solved.spec.model;
  // Feet flat on the ground: every sole corner at z = 0 and level.
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  for (const char* side : {"l", "r"}) {
    for (const char* corner : {"toe_left", "toe_right", "heel_left", "heel_right"}) {
      const std::string frame = std::string(side) + "_foot_" + corner;
      EXPECT_NEAR(FramePose(model, data, model.GetFrame(frame)).translation().z(), 0.0, kTolerance)
          << frame;
    }
  }
  std::string where;
  const double d = SmallestDistance(model, q, {}, &where);
  EXPECT_GE(d, 0.01 - kTolerance) << where;
}

TEST(IkExamples, FixedBaseArmReach) {
  const Solved solved = SolveExample("arm_reach.yaml");
  ExpectVerified(solved);
  ASSERT_FALSE(solved.solutions.empty());
  const Model& model = *solved.spec.model;
  EXPECT_FALSE(model.floating_base);
  const Eigen::VectorXd& q = solved.solutions.back().q;
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  const Eigen::Isometry3d X_WT = FramePose(model, data, model.GetFrame("tool"));
  EXPECT_NEAR((X_WT.translation() - Eigen::Vector3d(0.5, 0.2, 0.35)).norm(), 0.0, kTolerance);
  EXPECT_LE(std::acos(-X_WT.linear().col(2).z()), 2.0 * M_PI / 180.0 + kTolerance);
  CollisionGeometry table;
  table.type = CollisionGeometry::Type::kBox;
  table.name = "table";
  table.box_size = Eigen::Vector3d(0.5, 0.8, 0.1);
  table.X_BG.translation() = Eigen::Vector3d(0.6, 0.0, 0.2);
  std::string where;
  EXPECT_GE(SmallestDistance(model, q, {table}, &where), 0.02 - kTolerance) << where;
}

TEST(IkExamples, ArmSequenceWithOrientationKeptAcrossSamples) {
  const Solved solved = SolveExample("arm_sequence.yaml");
  ExpectVerified(solved);
  ASSERT_EQ(solved.solutions.size(), 3u);
  const Model& model = *solved.spec.model;
  const std::vector<Eigen::Vector3d> targets = {
      {0.5, 0.2, 0.35}, {0.55, 0.0, 0.35}, {0.5, -0.2, 0.35}};
  KinematicsData first(model), data(model);
  ForwardKinematics(model, first, solved.solutions[0].q);
  const int tool = model.GetFrame("tool");
  for (int k = 0; k < 3; ++k) {
    ForwardKinematics(model, data, solved.solutions[k].q);
    EXPECT_NEAR((FramePose(model, data, tool).translation() - targets[k]).norm(), 0.0, kTolerance)
        << k;
    // fixed_orientation: the same tool orientation as at the first sample.
    const Eigen::AngleAxisd change(FramePose(model, first, tool).linear().transpose() *
                                   FramePose(model, data, tool).linear());
    EXPECT_LE(change.angle(), kTolerance) << k;
    EXPECT_NEAR(solved.solutions[k].time, 0.5 * k, 1e-12);
  }
}

}  // namespace
}  // namespace wbp
