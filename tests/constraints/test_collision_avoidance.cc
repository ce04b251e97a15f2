// CollisionAvoidanceConstraint and its `collision_avoidance` spec entry: pair selection, values
// recomputed from FCL called directly (not through the constraint's code path), derivatives
// against central differences on the configuration manifold, and spec errors.

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "constraints/collision/collision_avoidance_constraint.h"
#include "constraints/collision/collision_shapes.h"
#include "constraints/collision/pair_distance_model.h"
#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/nlp/derivative_checker.h"
#include "tests/common/direct_fcl_shape.h"

namespace wbp {
namespace {

CollisionGeometry Shape(CollisionGeometry::Type type, const std::string& name, double radius,
                        double length, const Eigen::Vector3d& p_BG) {
  CollisionGeometry g;
  g.type = type;
  g.name = name;
  g.radius = radius;
  g.length = length;
  g.box_size = Eigen::Vector3d(0.3, 0.2, 0.4);
  g.X_BG.translation() = p_BG;
  return g;
}

Body MakeBody(const std::string& name, int parent, JointType type, const Eigen::Vector3d& p_PB,
              const Eigen::Vector3d& axis, CollisionGeometry geometry) {
  Body body;
  body.name = name;
  body.parent = parent;
  body.joint_name = parent < 0 ? "" : name + "_joint";
  body.joint_type = type;
  body.X_PB0.translation() = p_PB;
  body.axis_B = axis;
  body.limits.lower = -2.0;
  body.limits.upper = 2.0;
  body.inertia.mass = 1.0;
  body.inertia.I_Bcm = 0.01 * Eigen::Matrix3d::Identity();
  body.collisions.push_back(geometry);
  return body;
}

// A floating torso (box) with a two-link arm (capsule, sphere) and a leg (cylinder).
std::shared_ptr<const Model> TestRobot() {
  using T = CollisionGeometry::Type;
  auto model = std::make_shared<Model>();
  model->name = "collision_robot";
  model->bodies.push_back(MakeBody("torso", -1, JointType::kFloating, Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::UnitZ(),
                                   Shape(T::kBox, "torso_box", 0, 0, Eigen::Vector3d::Zero())));
  model->bodies.push_back(MakeBody("upper", 0, JointType::kRevolute, {0, 0.22, 0.1},
                                   Eigen::Vector3d::UnitY(),
                                   Shape(T::kCapsule, "upper_capsule", 0.04, 0.3, {0, 0, -0.2})));
  model->bodies.push_back(MakeBody("lower", 1, JointType::kRevolute, {0, 0, -0.4},
                                   Eigen::Vector3d::UnitX(),
                                   Shape(T::kSphere, "lower_sphere", 0.05, 0, {0, 0, -0.15})));
  model->bodies.push_back(MakeBody("leg", 0, JointType::kRevolute, {0, -0.05, -0.25},
                                   Eigen::Vector3d::UnitX(),
                                   Shape(T::kCylinder, "leg_cylinder", 0.05, 0.3, {0, 0, -0.2})));
  model->Finalize();
  return model;
}

std::vector<CollisionGeometry> Floor() {
  CollisionGeometry floor;
  floor.type = CollisionGeometry::Type::kBox;
  floor.name = "floor";
  floor.box_size = Eigen::Vector3d(4, 4, 0.1);
  floor.X_BG.translation() = Eigen::Vector3d(0, 0, -0.9);
  return {floor};
}

// Signed distance of the shapes on bodies a and b (b = -1: the floor), from FCL directly.
double DirectDistance(const Model& model, const KinematicsData& data, int body_a, int body_b) {
  const CollisionGeometry& ga = model.bodies[body_a].collisions[0];
  const CollisionGeometry gb = body_b >= 0 ? model.bodies[body_b].collisions[0] : Floor()[0];
  const Eigen::Isometry3d X_a = data.X_WB[body_a] * ga.X_BG;
  const Eigen::Isometry3d X_b = body_b >= 0 ? data.X_WB[body_b] * gb.X_BG : gb.X_BG;
  fcl::Transform3d T_a, T_b;
  T_a.matrix() = X_a.matrix();
  T_b.matrix() = X_b.matrix();
  // Separated: FCL's distance at GJK tolerance 1e-10; overlapping: FCL's collision depth.
  fcl::DistanceRequestd request(true, false, 0.0, 0.0, 1e-10);
  fcl::DistanceResultd result;
  fcl::distance(testing::DirectFclShape(ga).get(), T_a, testing::DirectFclShape(gb).get(), T_b,
                request, result);
  if (result.min_distance > 0.0) return result.min_distance;
  fcl::CollisionRequestd collision_request(1, true);
  collision_request.gjk_tolerance = 1e-12;
  fcl::CollisionResultd collision;
  fcl::collide(testing::DirectFclShape(ga).get(), T_a, testing::DirectFclShape(gb).get(), T_b,
               collision_request, collision);
  return collision.numContacts() ? -collision.getContact(0).penetration_depth : 0.0;
}

// A configuration with the base near the origin, slightly rotated, and random joints.
Eigen::VectorXd RandomPosture(const Model& model, unsigned seed) {
  Eigen::VectorXd q = RandomConfiguration(model, seed);
  q.head<3>() *= 0.05;
  Eigen::Vector4d quaternion = q.segment<4>(3);
  quaternion = Eigen::Vector4d(1, 0, 0, 0) + 0.3 * quaternion;
  q.segment<4>(3) = quaternion.normalized();
  return q;
}

TEST(CollisionPairs, AdjacentExcludedAndEnvironmentAdded) {
  auto model = TestRobot();
  const CollisionShapes shapes(*model, Floor());
  CollisionAvoidanceOptions options;
  std::vector<CollisionPair> pairs = SelectCollisionPairs(*model, shapes, options);
  // Robot pairs: torso-lower, upper-leg, lower-leg; then each of the 4 shapes with the floor.
  std::vector<std::pair<int, int>> got;
  for (const CollisionPair& p : pairs) got.emplace_back(p.a, p.b);
  const std::vector<std::pair<int, int>> expected = {{0, 2}, {0, 4}, {1, 3}, {1, 4},
                                                     {2, 3}, {2, 4}, {3, 4}};
  EXPECT_EQ(got, expected);
  options.exclude_adjacent = false;
  EXPECT_EQ(SelectCollisionPairs(*model, shapes, options).size(), 6u + 4u);
  options.exclude_adjacent = true;
  options.excluded_body_pairs = {{3, 2}};
  EXPECT_EQ(SelectCollisionPairs(*model, shapes, options).size(), 6u);
  options.self_collision = false;
  EXPECT_EQ(SelectCollisionPairs(*model, shapes, options).size(), 4u);
}

TEST(CollisionAvoidance, ValuesMatchDistancesFromFclDirectly) {
  auto model = TestRobot();
  auto shapes = std::make_shared<const CollisionShapes>(*model, Floor());
  auto kinematics = std::make_shared<PostureKinematics>(model);
  CollisionAvoidanceOptions options;
  options.min_distance = 0.02;
  options.influence_distance = 0.3;
  options.one_row_per_pair = true;
  options.exponent = 2.0;
  const auto pairs = SelectCollisionPairs(*model, *shapes, options);
  CollisionAvoidanceConstraint per_pair("avoid", model, shapes, pairs, options);
  options.one_row_per_pair = false;
  options.exponent = 8.0;
  CollisionAvoidanceConstraint sum("avoid_sum", model, shapes, pairs, options);
  ASSERT_EQ(per_pair.num_rows(), 7);
  ASSERT_EQ(sum.num_rows(), 1);
  // Rows scaled by (d_influence - d_min) / k: metres at the boundary.
  const double scale = (0.3 - 0.02) / 2.0, scale_sum = (0.3 - 0.02) / 8.0;
  EXPECT_EQ(per_pair.upper_bounds(), Eigen::VectorXd::Constant(7, scale));
  EXPECT_EQ(per_pair.row_name(0), "avoid[torso_box|lower_sphere]");
  int active = 0, overlapping = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Eigen::VectorXd q = RandomPosture(*model, seed);
    kinematics->UpdateFromConfiguration(q);
    Eigen::VectorXd g(7), g_sum(1);
    per_pair.EvaluateAt(*kinematics, g);
    sum.EvaluateAt(*kinematics, g_sum);
    const std::vector<double> reported = per_pair.PairDistances(kinematics->data());
    double total = 0.0;
    for (int i = 0; i < 7; ++i) {
      const int body_a = shapes->info(pairs[i].a).body;
      const int body_b = shapes->info(pairs[i].b).body;
      const double d = DirectDistance(*model, kinematics->data(), body_a, body_b);
      EXPECT_NEAR(reported[i], d, 1e-6) << per_pair.PairName(i);
      const double s = (0.3 - d) / (0.3 - 0.02);
      const double phi = s <= 0.0 ? 0.0 : (s < 1.0 ? s * s : 1.0 + 2.0 * (s - 1.0));
      EXPECT_NEAR(g[i], scale * phi, 1e-5) << per_pair.PairName(i) << " at d = " << d;
      // phi <= 1 exactly when d >= min_distance; below it the row is d_min - d over its bound.
      EXPECT_EQ(g[i] <= scale + 1e-9, d >= 0.02 - 1e-8) << per_pair.PairName(i) << " d = " << d;
      if (d < 0.02) {
        EXPECT_NEAR(g[i] - scale, 0.02 - d, 1e-5) << per_pair.PairName(i);
      }
      total += s <= 0.0 ? 0.0 : (s < 1.0 ? std::pow(s, 8) : 1.0 + 8.0 * (s - 1.0));
      active += phi > 0.0 ? 1 : 0;
      overlapping += d < 0.0 ? 1 : 0;
    }
    EXPECT_NEAR(g_sum[0], scale_sum * total, 1e-5);
  }
  EXPECT_GT(active, 30);      // the test exercises the influence zone ...
  EXPECT_GT(overlapping, 0);  // ... and overlapping shapes
}

TEST(CollisionAvoidance, JacobianMatchesCentralDifferencesOnTheManifold) {
  auto model = TestRobot();
  auto shapes = std::make_shared<const CollisionShapes>(*model, Floor());
  auto kinematics = std::make_shared<PostureKinematics>(model);
  CollisionAvoidanceOptions options;
  options.min_distance = 0.01;
  options.influence_distance = 0.5;
  const auto pairs = SelectCollisionPairs(*model, *shapes, options);
  // The constraint reads the shared kinematics: the problem binds it and updates it at every
  // perturbed point.
  for (bool per_pair : {true, false}) {
    options.one_row_per_pair = per_pair;
    options.exponent = per_pair ? 2.0 : 8.0;
    int checked = 0;
    for (unsigned seed = 100; seed < 112; ++seed) {
      const Eigen::VectorXd q = RandomPosture(*model, seed);
      kinematics->UpdateFromConfiguration(q);
      // Check only separated configurations: FCL's penetration depth (EPA) is accurate to
      // ~1e-6 only, too coarse for central differences.
      const CollisionAvoidanceConstraint probe("probe", model, shapes, pairs, options);
      const std::vector<double> d = probe.PairDistances(kinematics->data());
      if (*std::min_element(d.begin(), d.end()) < 0.005) continue;
      Problem problem;
      VariableBlock block = VariableBlock::Free("q", model->nq, q);
      block.unit_quaternions = {3};
      const BlockId id = problem.AddVariableBlock(block);
      problem.AddSharedComputation(kinematics, {id});
      problem.AddConstraint(std::make_shared<CollisionAvoidanceConstraint>(
                                per_pair ? "avoid" : "avoid_sum", model, shapes, pairs, options),
                            {id});
      DerivativeCheckOptions check;
      check.step = 1e-6;
      check.absolute_tolerance = 1e-6;
      check.relative_tolerance = 1e-5;
      // The pairs here include cylinder-rim pairs, whose distance is not twice differentiable:
      // the Hessian is checked where it is exact, in the test below.
      check.check_hessian = false;
      const DerivativeCheckResult result = CheckProblemDerivatives(problem, q, check);
      EXPECT_TRUE(result.passed) << "seed " << seed << "\n" << result.Report();
      ++checked;
    }
    EXPECT_GE(checked, 4) << "too few separated random postures";
  }
}

// The world value of a distance-model input at the kinematics of `data`.
Vec3<double> InputValue(const KinematicsData& data, const DistanceInput& input) {
  Eigen::Vector3d y = input.value;
  if (input.body >= 0) {
    y = input.point ? Eigen::Vector3d(data.X_WB[input.body] * input.value)
                    : Eigen::Vector3d(data.X_WB[input.body].linear() * input.value);
  }
  return {y.x(), y.y(), y.z()};
}

// Where ClassifyPair finds smooth closest features, their formula gives FCL's distance (called
// directly), and every kind of formula is met on the test robot.
TEST(CollisionAvoidance, SmoothDistanceModelsMatchFcl) {
  auto model = TestRobot();
  auto shapes = std::make_shared<const CollisionShapes>(*model, Floor());
  CollisionAvoidanceOptions options;
  const auto pairs = SelectCollisionPairs(*model, *shapes, options);
  KinematicsData data(*model);
  std::set<PairDistanceModel::Kind> kinds;
  int smooth = 0, total = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    ForwardKinematics(*model, data, RandomPosture(*model, seed));
    for (const CollisionPair& pair : pairs) {
      const CollisionShapeInfo& a = shapes->info(pair.a);
      const CollisionShapeInfo& b = shapes->info(pair.b);
      const Eigen::Isometry3d X_a = a.body >= 0 ? data.X_WB[a.body] * a.X_BG : a.X_BG;
      const Eigen::Isometry3d X_b = b.body >= 0 ? data.X_WB[b.body] * b.X_BG : b.X_BG;
      const ShapeDistance result = shapes->Distance(pair.a, X_a, pair.b, X_b);
      const PairDistanceModel m = ClassifyPair(a, X_a, b, X_b, result);
      ++total;
      if (m.kind == PairDistanceModel::Kind::kNone) continue;
      Vec3<double> y[6];
      for (int k = 0; k < m.num_inputs; ++k) y[k] = InputValue(data, m.inputs[k]);
      const double d = DirectDistance(*model, data, a.body, b.body);
      EXPECT_NEAR(ModelDistance(m, y), d, 2e-6)
          << a.name << "|" << b.name << " seed " << seed << " kind " << static_cast<int>(m.kind);
      kinds.insert(m.kind);
      ++smooth;
    }
  }
  EXPECT_GT(smooth, total / 2) << "most pairs have a smooth form";
  for (auto kind : {PairDistanceModel::Kind::kPointPoint, PairDistanceModel::Kind::kPointLine,
                    PairDistanceModel::Kind::kFaceSupport}) {
    EXPECT_TRUE(kinds.count(kind)) << "kind " << static_cast<int>(kind) << " never met";
  }
}

// The exact Hessian (and the Jacobian) against central differences on the manifold, at
// postures where every pair in the influence zone has smooth closest features (not at a
// feature switch). The pairs with the leg's cylinder and a sphere or capsule have no smooth form
// (a cylinder's rim) and are left out; the cylinder against the floor's face is kept.
TEST(CollisionAvoidance, HessianMatchesCentralDifferencesWhereTheDistanceIsSmooth) {
  auto model = TestRobot();
  auto shapes = std::make_shared<const CollisionShapes>(*model, Floor());
  auto kinematics = std::make_shared<PostureKinematics>(model);
  CollisionAvoidanceOptions options;
  options.min_distance = 0.01;
  options.influence_distance = 0.5;
  std::vector<CollisionPair> pairs;
  for (const CollisionPair& pair : SelectCollisionPairs(*model, *shapes, options)) {
    const bool cylinder = shapes->info(pair.a).type == CollisionGeometry::Type::kCylinder ||
                          shapes->info(pair.b).type == CollisionGeometry::Type::kCylinder;
    const bool floor = pair.b >= shapes->num_model_shapes();
    if (!cylinder || floor) pairs.push_back(pair);
  }
  ASSERT_EQ(pairs.size(), 5u);
  KinematicsData data(*model);
  for (bool per_pair : {true, false}) {
    options.one_row_per_pair = per_pair;
    options.exponent = per_pair ? 2.0 : 8.0;
    int checked = 0;
    for (unsigned seed = 200; seed < 260 && checked < 6; ++seed) {
      const Eigen::VectorXd q = RandomPosture(*model, seed);
      ForwardKinematics(*model, data, q);
      bool all_smooth = true;
      for (const CollisionPair& pair : pairs) {
        const CollisionShapeInfo& a = shapes->info(pair.a);
        const CollisionShapeInfo& b = shapes->info(pair.b);
        const Eigen::Isometry3d X_a = data.X_WB[a.body] * a.X_BG;
        const Eigen::Isometry3d X_b = b.body >= 0 ? data.X_WB[b.body] * b.X_BG : b.X_BG;
        const ShapeDistance result = shapes->Distance(pair.a, X_a, pair.b, X_b);
        if (result.distance < options.influence_distance &&
            ClassifyPair(a, X_a, b, X_b, result).kind == PairDistanceModel::Kind::kNone) {
          all_smooth = false;
        }
      }
      if (!all_smooth) continue;
      Problem problem;
      VariableBlock block = VariableBlock::Free("q", model->nq, q);
      block.unit_quaternions = {3};
      const BlockId id = problem.AddVariableBlock(block);
      problem.AddSharedComputation(kinematics, {id});
      auto constraint =
          std::make_shared<CollisionAvoidanceConstraint>("avoid", model, shapes, pairs, options);
      ASSERT_TRUE(constraint->has_hessian());
      problem.AddConstraint(constraint, {id});
      Eigen::VectorXd g(constraint->num_rows());
      kinematics->UpdateFromConfiguration(q);
      constraint->EvaluateAt(*kinematics, g);
      if (g.isZero(0.0)) continue;  // nothing in the influence zone: nothing to check
      DerivativeCheckOptions check;
      check.check_hessian = true;
      const DerivativeCheckResult result = CheckProblemDerivatives(problem, q, check);
      EXPECT_TRUE(result.passed) << "seed " << seed << "\n" << result.Report();
      EXPECT_TRUE(result.hessian_checked);
      ++checked;
    }
    EXPECT_GE(checked, 4) << "too few postures with smooth pairs in the influence zone";
  }
}

// Builds a collision_avoidance entry on the test robot through the registry.
void BuildEntry(const std::string& yaml, Problem& problem) {
  auto model = TestRobot();
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  SpecContext context;
  context.model = model;
  context.file = "spec.yaml";
  VariableBlock block = VariableBlock::Free("q", model->nq, model->NeutralConfiguration());
  block.unit_quaternions = {3};
  const BlockId q = problem.AddVariableBlock(block);
  problem.AddSharedComputation(std::make_shared<PostureKinematics>(model), {q});
  registry.Build(YAML::Load(yaml), context, KnotSet::Postures({q}), problem);
}

TEST(CollisionAvoidanceSpec, GoodEntryBuildsOneBlock) {
  Problem problem;
  BuildEntry(R"(type: collision_avoidance
name: avoid
min_distance: 0.02
influence_distance: 0.1
exclude: [[lower, leg]]
formulation: per_pair
environment:
  - {name: floor, box: [4, 4, 0.1], xyz: [0, 0, -0.9]}
  - {name: post, cylinder: {radius: 0.05, length: 1}, xyz: [1, 0, 0], rpy_deg: [90, 0, 0]}
)",
             problem);
  ASSERT_EQ(problem.constraints().size(), 1u);
  const auto& c = *problem.constraints()[0].constraint;
  EXPECT_EQ(c.name(), "avoid");
  // torso-lower, upper-leg robot pairs + 4 shapes x 2 environment shapes.
  EXPECT_EQ(c.num_rows(), 2 + 8);
}

void ExpectSpecError(const std::string& yaml, const std::string& field,
                     const std::string& fragment) {
  Problem problem;
  try {
    BuildEntry(yaml, problem);
    FAIL() << "expected a SpecError for:\n" << yaml;
  } catch (const SpecError& e) {
    EXPECT_EQ(e.file(), "spec.yaml");
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CollisionAvoidanceSpec, BadEntriesNameFileLineAndField) {
  ExpectSpecError("type: collision_avoidance\nmin_distanse: 0.1\n", "min_distanse", "");
  ExpectSpecError("type: collision_avoidance\nmin_distance: 0.1\ninfluence_distance: 0.05\n",
                  "influence_distance", "greater than min_distance");
  ExpectSpecError("type: collision_avoidance\nmin_distance: abc\n", "min_distance", "");
  ExpectSpecError("type: collision_avoidance\nformulation: pairwise\n", "formulation", "per_pair");
  ExpectSpecError("type: collision_avoidance\nexclude: [[torso, elbow]]\n", "exclude[0][1]",
                  "elbow");
  ExpectSpecError("type: collision_avoidance\nexclude: [torso, leg]\n", "exclude[0]",
                  "[body, body]");
  ExpectSpecError("type: collision_avoidance\nenvironment:\n  - {box: [1, 1, 1], sphere: 0.1}\n",
                  "environment[0]", "exactly one of");
  ExpectSpecError("type: collision_avoidance\nenvironment:\n  - {sphere: -0.1}\n",
                  "environment[0].sphere", "positive");
  ExpectSpecError("type: collision_avoidance\nenvironment:\n  - {mesh: no_such_rock.stl}\n", "mesh",
                  "does not exist");
  ExpectSpecError("type: collision_avoidance\nenvironment:\n  - {box: [1, 1, 1], colour: red}\n",
                  "colour", "");
  ExpectSpecError("type: collision_avoidance\nself_collision: false\n", "",
                  "no pair of collision shapes");
}

}  // namespace
}  // namespace wbp
