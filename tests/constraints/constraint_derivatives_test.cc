// Derivative check of every registered constraint type: builds each type from its
// example_yaml on the bundled humanoid, with 1 and with 3 postures (types relating postures
// across a span need >= 2; trajectory types refuse posture-only knots), and on the trajectory
// test set (AddTrajectoryTestKnots: 3 knots, a 4-point foot with torque, a hand with force at
// knots 1 and 2 only, random values in every block), and checks every Jacobian entry (and the
// structure) and, for the types that provide one, the Lagrangian Hessian (raw q, quaternion
// included) against central finite differences on the configuration manifold at seeded random
// configurations. The kinematic types listed in kTypesWithHessians must provide one.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <set>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"
#include "constraints/spec_error.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/nlp/derivative_checker.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

using testing::AddPostures;
using testing::Humanoid;
using testing::TestContext;

// A random point: a random configuration (base turned by at most 0.8 rad) for the first q block,
// random perturbations of it (up to 0.5 rad or m per velocity coordinate) for the others, as
// neighbouring knots of a trajectory are (independent random postures put the relative rotations of
// types relating postures arbitrarily close to a half turn, where the log map is not
// differentiable), and random interior values elsewhere.
Eigen::VectorXd RandomPoint(const Problem& problem, const Model& model,
                            const testing::TestPostures& postures, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.05, 0.95);
  Eigen::VectorXd x = problem.x_initial();
  for (int i = 0; i < x.size(); ++i) {
    const double lo = problem.x_lower()[i], up = problem.x_upper()[i];
    if (std::isfinite(lo) && std::isfinite(up)) x[i] = lo + uniform(rng) * (up - lo);
  }
  Eigen::VectorXd q0 = RandomConfiguration(model, seed * 101);
  std::uniform_real_distribution<double> step(-0.5, 0.5);
  if (model.floating_base) {
    // Base turned by at most 0.8 rad: frames stay away from a half turn of the examples'
    // world targets, where their log-map rows are not differentiable.
    const Eigen::Vector3d w(step(rng), step(rng), step(rng));
    const Eigen::Quaterniond r(
        Eigen::AngleAxisd(0.8 * 2.0 * w.norm() / std::sqrt(3.0), w.normalized()));
    q0.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  }
  for (int k = 0; k < postures.size(); ++k) {
    Eigen::VectorXd v(model.nv);
    for (int i = 0; i < model.nv; ++i) v[i] = k == 0 ? 0.0 : step(rng);
    Eigen::VectorXd q(model.nq);
    Integrate(model, q0, v, 1.0, q);
    x.segment(problem.block_offset(postures.q_blocks[k]), model.nq) = q;
  }
  return x;
}

// Types whose every constraint block must provide an exact Hessian.
const std::set<std::string> kTypesWithHessians = {"position",
                                                  "orientation",
                                                  "gaze_direction",
                                                  "gaze_target",
                                                  "com",
                                                  "point_distance",
                                                  "frame_pose",
                                                  "posture",
                                                  "joint_limits",
                                                  "quasi_static",
                                                  "fixed_position",
                                                  "fixed_orientation",
                                                  "collision_avoidance"};

// The trajectory types (constraints/trajectory/): they build only on trajectory knots and
// must provide exact Hessians.
const std::set<std::string> kTrajectoryTypes = {"centroidal_dynamics",
                                                "momentum",
                                                "integration",
                                                "duration",
                                                "contact",
                                                "friction_cone",
                                                "grasp_limits",
                                                "complementarity",
                                                "periodic",
                                                "collision_avoidance_between_knots"};

// Builds `type` from its example with n postures; returns false (and the message) if the
// entry rejects that many postures.
bool BuildExample(const ConstraintRegistry& registry, const std::string& type, int n,
                  Problem& problem, testing::TestPostures& postures, std::string* message) {
  auto model = Humanoid();
  postures =
      AddPostures(problem, model, std::vector<Eigen::VectorXd>(n, model->NeutralConfiguration()));
  try {
    registry.Build(YAML::Load(registry.Get(type).example_yaml), TestContext(model), postures,
                   problem);
  } catch (const SpecError& e) {
    *message = e.what();
    return false;
  }
  return true;
}

// The derivative check of one registered type: the problems of its example with 1 and 3
// postures at 3 seeded random points. Returns the failures (empty = passed).
std::vector<std::string> CheckTypeDerivatives(const ConstraintRegistry& registry,
                                              const std::string& type) {
  auto model = Humanoid();
  std::vector<std::string> failures;
  if (registry.Get(type).example_yaml.empty()) return {type + " has no example_yaml"};
  int built = 0;
  // Trajectory types need the blocks of a trajectory knot (checked below), not postures.
  for (int n : kTrajectoryTypes.count(type) ? std::vector<int>{} : std::vector<int>{1, 3}) {
    Problem problem;
    testing::TestPostures postures;
    std::string message;
    if (!BuildExample(registry, type, n, problem, postures, &message)) {
      // Only a 1-posture build may be refused (types relating postures across a span).
      if (n != 1 || message.find("at least 2 postures") == std::string::npos) {
        failures.push_back("example does not build with " + std::to_string(n) +
                           " postures: " + message);
      }
      continue;
    }
    ++built;
    problem.Finalize();
    if (problem.num_constraints() == 0) {
      failures.push_back("example adds no rows with " + std::to_string(n) + " postures");
    }
    bool any_hessian = false;
    for (const auto& binding : problem.constraints()) {
      any_hessian = any_hessian || binding.constraint->has_hessian();
      if (kTypesWithHessians.count(type) && !binding.constraint->has_hessian()) {
        failures.push_back("'" + binding.constraint->name() + "' provides no Hessian");
      }
    }
    for (unsigned seed : {1u, 2u, 3u}) {
      const Eigen::VectorXd x = RandomPoint(problem, *model, postures, seed);
      DerivativeCheckOptions options;
      options.check_hessian = true;
      const DerivativeCheckResult result = CheckProblemDerivatives(problem, x, options);
      if (any_hessian && !result.hessian_checked) {
        failures.push_back("Hessian not checked with " + std::to_string(n) + " postures");
      }
      if (!result.passed || result.num_checked == 0) {
        failures.push_back(std::to_string(n) + " postures, seed " + std::to_string(seed) + ":\n" +
                           result.Report());
      }
    }
  }
  // Every type (posture and trajectory types alike) on the trajectory test set.
  {
    Problem problem;
    const TrajectoryBlocks blocks = testing::AddTrajectoryTestKnots(problem, model);
    try {
      registry.Build(YAML::Load(registry.Get(type).example_yaml), TestContext(model), blocks.knots,
                     problem);
    } catch (const SpecError& e) {
      failures.push_back(std::string("example does not build on the trajectory knots: ") +
                         e.what());
      return failures;
    }
    ++built;
    problem.Finalize();
    if (problem.num_constraints() == 0) failures.push_back("example adds no trajectory rows");
    bool any_hessian = false;
    for (const auto& binding : problem.constraints()) {
      any_hessian = any_hessian || binding.constraint->has_hessian();
      if ((kTypesWithHessians.count(type) || kTrajectoryTypes.count(type)) &&
          !binding.constraint->has_hessian()) {
        failures.push_back("'" + binding.constraint->name() + "' provides no Hessian");
      }
    }
    for (unsigned seed : {7u, 8u, 9u}) {
      const Eigen::VectorXd x = testing::RandomTrajectoryPoint(problem, *model, blocks, seed);
      DerivativeCheckOptions options;
      options.check_hessian = true;
      const DerivativeCheckResult result = CheckProblemDerivatives(problem, x, options);
      if (any_hessian && !result.hessian_checked) {
        failures.push_back("Hessian not checked on the trajectory knots");
      }
      if (!result.passed || result.num_checked == 0) {
        failures.push_back("trajectory knots, seed " + std::to_string(seed) + ":\n" +
                           result.Report());
      }
    }
  }
  if (built == 0) failures.push_back("could not be built from its example");
  return failures;
}

TEST(ConstraintDerivatives, EveryRegisteredTypeHasExactJacobians) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  ASSERT_GE(registry.type_names().size(), 11u);
  for (const std::string& type : registry.type_names()) {
    for (const std::string& failure : CheckTypeDerivatives(registry, type)) {
      ADD_FAILURE() << "constraint type '" << type << "': " << failure;
    }
  }
}

// A type whose Jacobian is wrong (sign of one column) must be caught by the same check.
class WrongHeightConstraint : public PostureConstraint {
 public:
  WrongHeightConstraint(std::shared_ptr<const Model> model, int frame)
      : PostureConstraint("wrong_height", model, 1), frame_(frame), J_(3, model->nv) {}

 protected:
  void EvaluateTangent(const PostureKinematics& k, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override {
    g[0] = FramePose(k.model(), k.data(), frame_).translation().z();
    if (!J_tangent) return;
    PointJacobian(k.model(), k.data(), frame_, Eigen::Vector3d::Zero(), J_);
    J_tangent->row(0) = J_.row(2);
    (*J_tangent)(0, k.model().nv - 1) *= -1.0;  // the bug
  }

 private:
  int frame_;
  mutable Eigen::Matrix3Xd J_;
};

TEST(ConstraintDerivatives, TheCheckCatchesAWrongJacobianAndAMissingExample) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  ConstraintType type;
  type.name = "wrong_height";
  // On the last joint's frame, so the flipped column is a real dependency.
  type.example_yaml = "type: wrong_height\n";
  type.factory = [](const YAML::Node&, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    const Model& m = *context.model;
    int frame = 0;
    for (int f = 0; f < m.num_frames(); ++f) {
      if (m.bodies[m.frames[f].body].idx_v == m.nv - 1) frame = f;
    }
    for (int i = 0; i < knots.size(); ++i) {
      problem.AddConstraint(std::make_shared<WrongHeightConstraint>(context.model, frame),
                            {knots[i].q()});
    }
  };
  registry.Register(type);
  EXPECT_FALSE(CheckTypeDerivatives(registry, "wrong_height").empty());
  type.name = "no_example";
  type.example_yaml = "";
  registry.Register(type);
  EXPECT_FALSE(CheckTypeDerivatives(registry, "no_example").empty());
}

// Variants the examples do not cover: relative frames, several points, offsets, point lists.
TEST(ConstraintDerivatives, FieldVariantsHaveExactJacobians) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  const std::vector<std::string> entries = {
      "{type: position, frame: l_hand_grasp, relative_to: r_foot_sole, points: [[0.1, 0, 0], "
      "[0, 0.05, 0.02]], lower: [0, 0, 0]}",
      "{type: orientation, frame: l_hand_grasp, relative_to: head_camera, rpy_deg: [10, 20, 30], "
      "tolerance_deg: 5}",
      "{type: orientation, frame: r_foot_sole, quaternion_wxyz: [0.5, 0.5, 0.5, 0.5], "
      "tolerance_deg: 1}",
      "{type: gaze_direction, frame: l_hand_grasp, axis: [0.3, -1, 0.2], target_direction: [0, "
      "0, 1], half_angle_deg: 40}",
      "{type: gaze_target, frame: head_camera, origin: [0.05, 0.02, 0.1], axis: [0.1, 0.2, 1], "
      "target: [0.5, 0.5, 1], half_angle_deg: 30}",
      "{type: quasi_static, contacts: [{frame: l_foot_sole, points: [[0.1, 0.05, 0], [-0.1, "
      "-0.05, 0]]}, r_hand_grasp], shrink_factor: 0.5}",
      "{type: point_distance, frame_a: l_hand_grasp, point_a: [0.1, 0, 0], frame_b: head_camera, "
      "point_b: [0, 0.1, 0.2], lower: 0.1}",
      "{type: fixed_position, frame: r_hand_grasp, point: [0.1, 0.2, 0.3]}",
      "{type: fixed_orientation, frame: head_camera}",
      "{type: orientation, frame: l_hand_grasp, relative_to: head_camera, rpy_deg: [10, 20, 30], "
      "tolerance_deg: 0}",
      "{type: orientation, frame: r_foot_sole, rpy_deg: [5, -3, 20], tolerance_deg: 0}",
      "{type: gaze_direction, frame: l_hand_grasp, axis: [0.3, -1, 0.2], target_direction: [0, "
      "0, 1], half_angle_deg: 0}",
      "{type: gaze_target, frame: head_camera, origin: [0.05, 0.02, 0.1], axis: [0.1, 0.2, 1], "
      "target: [0.5, 0.5, 1], half_angle_deg: 0}",
      "{type: point_distance, frame_a: l_hand_grasp, frame_b: r_hand_grasp, upper: 0}",
      "{type: frame_pose, frame: r_hand_grasp, relative_to: head_camera, point: [0.02, 0, 0], "
      "position: [0.3, -0.2, 0.1], rpy_deg: [40, -20, 100], position_tolerance: [0.01, 0, 0.02], "
      "orientation_tolerance_deg: 4}",
      "{type: frame_pose, frame: l_foot_sole, relative_to: r_foot_sole, position: [0, 0.2, 0]}",
  };
  for (const std::string& entry : entries) {
    SCOPED_TRACE(entry);
    Problem problem;
    testing::TestPostures postures =
        AddPostures(problem, model, std::vector<Eigen::VectorXd>(3, model->NeutralConfiguration()));
    registry.Build(YAML::Load(entry), TestContext(model), postures, problem);
    problem.Finalize();
    for (unsigned seed : {4u, 5u}) {
      DerivativeCheckOptions options;
      options.check_hessian = true;
      const DerivativeCheckResult result =
          CheckProblemDerivatives(problem, RandomPoint(problem, *model, postures, seed), options);
      EXPECT_TRUE(result.passed) << "seed " << seed << ":\n" << result.Report();
    }
  }
}

}  // namespace
}  // namespace wbp
