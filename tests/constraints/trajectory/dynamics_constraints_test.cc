// The trajectory dynamics types (centroidal_dynamics, momentum, integration, duration) on the
// bundled quadruped and humanoid: exact Jacobians and Hessians at random points (the problem's
// derivative checker, quaternions perturbed on the manifold), the physics of a ballistic flight
// and of standing still satisfied to round-off, a wrong value violating the right row by the
// right amount in its documented unit, and the spec errors of the entries.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "constraints/trajectory/base_integration_rows.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/model/urdf_loader.h"
#include "core/nlp/derivative_checker.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

using testing::Humanoid;
using testing::TestContext;
namespace roles = trajectory_roles;

std::shared_ptr<const Model> Quadruped() {
  static const std::shared_ptr<const Model> model = []() -> std::shared_ptr<const Model> {
    const std::string path = std::string(WBP_SOURCE_DIR) + "/models/quadruped/quadruped.urdf";
    if (!std::ifstream(path).good()) return nullptr;
    std::vector<std::string> warnings;
    return std::make_shared<const Model>(LoadUrdfModel(path, {}, &warnings));
  }();
  return model;
}

const char* const kFeet[] = {"front_left_foot_contact", "front_right_foot_contact",
                             "hind_left_foot_contact", "hind_right_foot_contact"};

void Build(const std::string& entry, const std::shared_ptr<const Model>& model,
           const TrajectoryBlocks& blocks, Problem& problem) {
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  registry.Build(YAML::Load(entry), TestContext(model), blocks.knots, problem);
}

// Every row's value by name.
std::map<std::string, double> Rows(Problem& problem, const Eigen::VectorXd& x) {
  Eigen::VectorXd g(problem.num_constraints());
  problem.EvaluateConstraints(x, g);
  std::map<std::string, double> rows;
  for (int i = 0; i < g.size(); ++i) rows[problem.constraint_row_name(i)] = g[i];
  return rows;
}

void SetBlock(const Problem& problem, BlockId id, const Eigen::VectorXd& value,
              Eigen::VectorXd& x) {
  x.segment(problem.block_offset(id), value.size()) = value;
}

Eigen::VectorXd GetBlock(const Problem& problem, BlockId id, const Eigen::VectorXd& x) {
  return x.segment(problem.block_offset(id), problem.block(id).size());
}

void ExpectDerivativesExact(Problem& problem, const Model& model, const TrajectoryBlocks& blocks) {
  problem.Finalize();
  ASSERT_GT(problem.num_constraints(), 0);
  for (const auto& binding : problem.constraints()) {
    EXPECT_TRUE(binding.constraint->has_hessian()) << binding.constraint->name();
  }
  for (unsigned seed : {1u, 2u, 3u}) {
    DerivativeCheckOptions options;
    options.check_hessian = true;
    const DerivativeCheckResult result = CheckProblemDerivatives(
        problem, testing::RandomTrajectoryPoint(problem, model, blocks, seed), options);
    EXPECT_TRUE(result.passed) << "seed " << seed << ":\n" << result.Report();
    EXPECT_TRUE(result.hessian_checked);
    EXPECT_GT(result.num_checked, 0);
  }
}

const char* const kAllTypes[] = {"{type: centroidal_dynamics}", "{type: momentum}",
                                 "{type: integration}", "{type: duration, min: 0.1, max: 1}"};

// The quadruped: four point contacts at the *_foot_contact frames, force at some knots only;
// spans and part subsets.
TEST(TrajectoryDynamics, QuadrupedDerivativesAreExact) {
  auto model = Quadruped();
  if (!model) GTEST_SKIP() << "models/quadruped/quadruped.urdf is missing";
  TrajectoryLayout layout;
  layout.times = {0.0, 0.1, 0.25, 0.32};
  for (int f = 0; f < 4; ++f) {
    TrajectoryContactLayout foot;
    foot.name = kFeet[f];
    foot.has_force = f < 2 ? std::vector<bool>{true, true, false, false}
                           : std::vector<bool>{false, true, true, true};
    layout.contacts.push_back(foot);
  }
  for (const std::string& entry :
       {std::string(kAllTypes[0]), std::string(kAllTypes[1]), std::string(kAllTypes[2]),
        std::string(kAllTypes[3]), std::string("{type: centroidal_dynamics, knots: [1, 3]}"),
        std::string("{type: integration, time: [0.1, 0.32], parts: [configuration, com]}"),
        std::string("{type: integration, parts: [angular_momentum]}"),
        std::string("{type: duration, value: 0.3, knots: [2, 3]}")}) {
    SCOPED_TRACE(entry);
    Problem problem;
    const TrajectoryBlocks blocks = AddTrajectoryBlocks(problem, model, layout);
    Build(entry, model, blocks, problem);
    ExpectDerivativesExact(problem, *model, blocks);
  }
}

// The humanoid: two 4-point soles with torque (forces at different knots) and a one-point hand.
TEST(TrajectoryDynamics, HumanoidDerivativesAreExact) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  TrajectoryLayout layout;
  layout.times = {0.0, 0.08, 0.2};
  for (const char* name : {"l_foot_sole", "r_foot_sole"}) {
    TrajectoryContactLayout sole;
    sole.name = name;
    sole.num_points = 4;
    sole.has_torque = true;
    sole.has_force = name[0] == 'l' ? std::vector<bool>{true, true, false}
                                    : std::vector<bool>{false, true, true};
    layout.contacts.push_back(sole);
  }
  TrajectoryContactLayout hand;
  hand.name = "right_hand";
  hand.has_force = {true, true, true};
  layout.contacts.push_back(hand);
  Problem problem;
  const TrajectoryBlocks blocks = AddTrajectoryBlocks(problem, model, layout);
  for (const char* entry : kAllTypes) Build(entry, model, blocks, problem);
  ExpectDerivativesExact(problem, *model, blocks);
}

// A ballistic flight: base orientation and joints fixed (not neutral), the base translating so
// that com(q) follows r(t) = r0 + r'0 t + g t^2 / 2 exactly at the knots, v from backward Euler,
// r' = r'0 + g t, r'' = g, L = L' = 0, no forces (contacts without force blocks on the
// humanoid). Every row of every type holds to round-off; then a wrong value violates the
// right rows by the documented amounts.
void CheckBallisticFlight(const std::shared_ptr<const Model>& model,
                          std::vector<TrajectoryContactLayout> contacts) {
  TrajectoryLayout layout;
  layout.times = {0.0, 0.1, 0.22, 0.3, 0.45};
  const int n = layout.num_knots();
  for (TrajectoryContactLayout& contact : contacts) contact.has_force.assign(n, false);
  layout.contacts = contacts;
  Problem problem;
  const TrajectoryBlocks blocks = AddTrajectoryBlocks(problem, model, layout);
  for (const char* entry : {"{type: centroidal_dynamics}", "{type: momentum}",
                            "{type: integration}", "{type: duration, value: 0.45}"}) {
    Build(entry, model, blocks, problem);
  }
  problem.Finalize();
  const Model& m = *model;
  Eigen::VectorXd q0 = RandomConfiguration(m, 5);
  const Eigen::Quaterniond orientation(
      Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, 2, 0).normalized()));
  q0.segment<4>(3) << orientation.w(), orientation.x(), orientation.y(), orientation.z();
  const Eigen::Matrix3d R_WB = orientation.toRotationMatrix();
  KinematicsData data(m);
  ForwardKinematics(m, data, q0);
  CenterOfMass(m, data);
  const Eigen::Vector3d offset_W = data.p_WCm - q0.head<3>();  // com - base, constant
  const Eigen::Vector3d r0 = data.p_WCm, rd0(0.3, -0.2, 1.5);
  const Eigen::Vector3d g = m.gravity_W;
  Eigen::VectorXd x = problem.x_initial();
  Eigen::Vector3d p_prev = q0.head<3>();
  for (int k = 0; k < n; ++k) {
    const Knot& knot = blocks.knots[k];
    const double t = layout.times[k];
    const Eigen::Vector3d r = r0 + rd0 * t + 0.5 * g * t * t;
    Eigen::VectorXd q = q0;
    q.head<3>() = r - offset_W;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
    v.segment<3>(3) = k == 0 ? Eigen::Vector3d(R_WB.transpose() * rd0)
                             : Eigen::Vector3d(R_WB.transpose() * (q.head<3>() - p_prev) /
                                               (t - layout.times[k - 1]));
    p_prev = q.head<3>();
    SetBlock(problem, knot.q(), q, x);
    SetBlock(problem, knot.Get(roles::kV), v, x);
    SetBlock(problem, knot.Get(roles::kCom), r, x);
    SetBlock(problem, knot.Get(roles::kComVelocity), rd0 + g * t, x);
    SetBlock(problem, knot.Get(roles::kComAcceleration), g, x);
  }
  std::map<std::string, double> rows = Rows(problem, x);
  for (const auto& [name, value] : rows) {
    if (name == "duration[duration]") {
      EXPECT_NEAR(value, 0.45, 1e-12);
    } else {
      EXPECT_NEAR(value, 0.0, 1e-10) << name;
    }
  }
  EXPECT_LT(problem.MaxViolation(x), 1e-10);
  EXPECT_EQ(rows.count("centroidal_dynamics@2[newton_z]"), 1u);
  EXPECT_EQ(rows.count("integration@4.configuration[configuration:" + m.v_names[3] + "]"), 1u);

  // r''_z at knot 2 off by 1e-3 m/s^2: Newton z by 1e-3 / |g| (unit: the weight), the
  // r' integration of knot 2 by -1e-3 h[2] m/s; nothing else moves.
  {
    Eigen::VectorXd wrong = x;
    wrong[problem.block_offset(blocks.knots[2].Get(roles::kComAcceleration)) + 2] += 1e-3;
    const std::map<std::string, double> changed = Rows(problem, wrong);
    EXPECT_NEAR(changed.at("centroidal_dynamics@2[newton_z]"), 1e-3 / g.norm(), 1e-13);
    EXPECT_NEAR(changed.at("integration@2.com[com_velocity_z]"), -1e-3 * 0.12, 1e-13);
    for (const auto& [name, value] : changed) {
      if (name != "centroidal_dynamics@2[newton_z]" &&
          name != "integration@2.com[com_velocity_z]") {
        EXPECT_NEAR(value, rows.at(name), 1e-12) << name;
      }
    }
  }
  // The CoM variable at knot 1 off by 2 mm in y: the momentum row by 2 mm (m), the
  // trapezoidal rows of knots 1 and 2 by +-2 mm.
  {
    Eigen::VectorXd wrong = x;
    wrong[problem.block_offset(blocks.knots[1].Get(roles::kCom)) + 1] += 2e-3;
    const std::map<std::string, double> changed = Rows(problem, wrong);
    EXPECT_NEAR(changed.at("momentum@1[com_y]"), 2e-3, 1e-12);
    EXPECT_NEAR(changed.at("integration@1.com[com_y]"), 2e-3, 1e-12);
    EXPECT_NEAR(changed.at("integration@2.com[com_y]"), -2e-3, 1e-12);
  }
  // L at knot 3 off by 0.5 kg m^2/s about x: the momentum row by 0.5 / W_g (m s), the L
  // integration rows of knots 3 and 4 by +-0.5 / W_g.
  {
    Eigen::VectorXd wrong = x;
    wrong[problem.block_offset(blocks.knots[3].Get(roles::kAngularMomentum))] += 0.5;
    const std::map<std::string, double> changed = Rows(problem, wrong);
    const double weight = m.total_mass * g.norm();
    EXPECT_NEAR(changed.at("momentum@3[angular_momentum_x]"), 0.5 / weight, 1e-12);
    EXPECT_NEAR(changed.at("integration@3.angular_momentum[angular_momentum_x]"), 0.5 / weight,
                1e-12);
    EXPECT_NEAR(changed.at("integration@4.angular_momentum[angular_momentum_x]"), -0.5 / weight,
                1e-12);
  }
  // The base of q[2] 1 mm off in world x: the configuration row of base x (world axes, m) of
  // knot 2 by 1 mm; the base of q[2] turned by 1e-3 rad about its own z: the rotation row z of
  // knot 2 by -1e-3 rad (to O(1e-9)), the other rotation rows unchanged to first order.
  {
    Eigen::VectorXd wrong = x;
    wrong[problem.block_offset(blocks.knots[2].q())] += 1e-3;
    const std::map<std::string, double> changed = Rows(problem, wrong);
    EXPECT_NEAR(changed.at("integration@2.configuration[configuration:" + m.v_names[3] + "]"), 1e-3,
                1e-12);
    EXPECT_NEAR(changed.at("integration@3.configuration[configuration:" + m.v_names[3] + "]"),
                -1e-3, 1e-12);
  }
  {
    Eigen::VectorXd wrong = x;
    const int offset = problem.block_offset(blocks.knots[2].q()) + 3;
    const Eigen::Quaterniond turned =
        Eigen::Quaterniond(wrong[offset], wrong[offset + 1], wrong[offset + 2], wrong[offset + 3]) *
        Eigen::Quaterniond(Eigen::AngleAxisd(1e-3, Eigen::Vector3d::UnitZ()));
    wrong.segment<4>(offset) << turned.w(), turned.x(), turned.y(), turned.z();
    const std::map<std::string, double> changed = Rows(problem, wrong);
    const std::string prefix = "integration@2.configuration[configuration:";
    EXPECT_NEAR(changed.at(prefix + m.v_names[2] + "]"), -1e-3, 1e-9);
    EXPECT_NEAR(changed.at(prefix + m.v_names[0] + "]"), 0.0, 1e-9);
    EXPECT_NEAR(changed.at(prefix + m.v_names[1] + "]"), 0.0, 1e-9);
  }
  // h[3] 10 ms longer: the duration row reads 0.46 s, violating its bound by 0.01 s.
  {
    Eigen::VectorXd wrong = x;
    wrong[problem.block_offset(blocks.knots[3].Get(roles::kH))] += 0.01;
    EXPECT_NEAR(Rows(problem, wrong).at("duration[duration]"), 0.46, 1e-12);
  }
}

TEST(TrajectoryDynamics, BallisticFlightSatisfiesEveryRow) {
  if (auto model = Quadruped()) {
    SCOPED_TRACE("quadruped");
    CheckBallisticFlight(model, {});
  }
  if (auto model = Humanoid()) {
    SCOPED_TRACE("humanoid");
    TrajectoryContactLayout sole;
    sole.name = "left_foot";
    sole.num_points = 4;
    sole.has_torque = true;
    CheckBallisticFlight(model, {sole});
  }
  if (!Quadruped() && !Humanoid()) GTEST_SKIP() << "bundled models missing";
}

// The quadruped standing at its nominal posture (q fixed, v = 0, r = com(q), r' = r'' = 0,
// L = L' = 0) on four point feet placed symmetrically about the CoM (the FK foot positions
// shifted horizontally so that their centroid is under the CoM), each carrying -m g / 4:
// Newton and Euler hold to round-off (and the momentum rows); 10 N more on one foot violates
// Newton z by -10 / W_g and Euler by -(c - r) x (0, 0, 10) / W_g (m).
TEST(TrajectoryDynamics, StandingOnFourFeetBalances) {
  auto model = Quadruped();
  if (!model) GTEST_SKIP() << "models/quadruped/quadruped.urdf is missing";
  const Model& m = *model;
  TrajectoryLayout layout;
  layout.times = {0.0, 0.1};
  for (const char* foot : kFeet) {
    TrajectoryContactLayout contact;
    contact.name = foot;
    contact.has_force = {true, true};
    layout.contacts.push_back(contact);
  }
  Problem problem;
  const TrajectoryBlocks blocks = AddTrajectoryBlocks(problem, model, layout);
  Build("{type: centroidal_dynamics}", model, blocks, problem);
  Build("{type: momentum}", model, blocks, problem);
  problem.Finalize();
  Eigen::VectorXd q = m.NeutralConfiguration();  // with the nominal stance of the legs
  for (int i = 0; i < m.nq; ++i) {
    if (m.q_names[i].find("hip_pitch") != std::string::npos) q[i] = 0.5;
    if (m.q_names[i].find("knee") != std::string::npos) q[i] = -0.5;
  }
  KinematicsData data(m);
  ForwardKinematics(m, data, q);
  CenterOfMass(m, data);
  const Eigen::Vector3d r = data.p_WCm;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const char* foot : kFeet) centroid += FramePose(m, data, m.GetFrame(foot)).translation();
  centroid /= 4.0;
  const Eigen::Vector3d shift(r.x() - centroid.x(), r.y() - centroid.y(), 0.0);
  const double weight = m.total_mass * m.gravity_W.norm();
  Eigen::VectorXd x = problem.x_initial();
  for (const Knot& knot : blocks.knots.knots) {
    SetBlock(problem, knot.q(), q, x);
    SetBlock(problem, knot.Get(roles::kCom), r, x);
    for (const char* foot : kFeet) {
      SetBlock(problem, knot.Get(roles::ContactPoints(foot)),
               FramePose(m, data, m.GetFrame(foot)).translation() + shift, x);
      SetBlock(problem, knot.Get(roles::ContactForce(foot)), -m.total_mass * m.gravity_W / 4.0, x);
    }
  }
  const std::map<std::string, double> rows = Rows(problem, x);
  EXPECT_EQ(rows.size(), 24u);
  for (const auto& [name, value] : rows) EXPECT_NEAR(value, 0.0, 1e-12) << name;

  Eigen::VectorXd wrong = x;
  const Knot& knot = blocks.knots[1];
  wrong[problem.block_offset(knot.Get(roles::ContactForce(kFeet[2]))) + 2] += 10.0;
  const Eigen::Vector3d c = GetBlock(problem, knot.Get(roles::ContactPoints(kFeet[2])), x);
  const Eigen::Vector3d euler = -(c - r).cross(Eigen::Vector3d(0, 0, 10.0)) / weight;
  const std::map<std::string, double> changed = Rows(problem, wrong);
  EXPECT_NEAR(changed.at("centroidal_dynamics@1[newton_z]"), -10.0 / weight, 1e-14);
  EXPECT_NEAR(changed.at("centroidal_dynamics@1[newton_x]"), 0.0, 1e-14);
  EXPECT_NEAR(changed.at("centroidal_dynamics@1[euler_x]"), euler.x(), 1e-14);
  EXPECT_NEAR(changed.at("centroidal_dynamics@1[euler_y]"), euler.y(), 1e-14);
  EXPECT_NEAR(changed.at("centroidal_dynamics@1[euler_z]"), 0.0, 1e-14);
  EXPECT_GT(std::abs(euler.x()) + std::abs(euler.y()), 1e-4);  // the moment arm is not zero
  EXPECT_NEAR(changed.at("centroidal_dynamics@0[newton_z]"), 0.0, 1e-12);
}

// c(s) = cos(sqrt(s) / 2), k(s) = sin(sqrt(s) / 2) / sqrt(s) and their first and second
// derivatives (series below s = 1, closed forms above) against the closed forms and central
// differences, on both sides of the switch.
TEST(TrajectoryDynamics, HalfAngleFunctionsAndDerivatives) {
  using base_integration::HalfAngle;
  for (double s : {0.0, 1e-10, 1e-4, 0.3, 0.999, 1.0, 1.001, 2.5, 9.0, 30.0}) {
    SCOPED_TRACE("s = " + std::to_string(s));
    const auto f = HalfAngle(s);
    const double u = std::sqrt(s);
    EXPECT_NEAR(f.c, std::cos(0.5 * u), 1e-15);
    EXPECT_NEAR(f.k, s == 0.0 ? 0.5 : std::sin(0.5 * u) / u, 1e-15);
    const double h = 1e-5;
    const double s0 = std::max(s, h);  // one-sided range stays in s >= 0
    const auto plus = HalfAngle(s0 + h), minus = HalfAngle(s0 - h), at = HalfAngle(s0);
    EXPECT_NEAR(at.dc, (plus.c - minus.c) / (2 * h), 1e-9);
    EXPECT_NEAR(at.dk, (plus.k - minus.k) / (2 * h), 1e-9);
    EXPECT_NEAR(at.ddc, (plus.dc - minus.dc) / (2 * h), 1e-9);
    EXPECT_NEAR(at.ddk, (plus.dk - minus.dk) / (2 * h), 1e-9);
  }
  EXPECT_NEAR(HalfAngle(0.0).dk, -1.0 / 48.0, 1e-15);
  EXPECT_NEAR(HalfAngle(0.0).ddk, 2.0 / 3840.0, 1e-15);
}

// The configuration rows with base rotations |w h| of up to a few rad per step (the closed
// forms of exp(w h / 2)) and at w = 0 exactly (the series at s = 0).
TEST(TrajectoryDynamics, ConfigurationIntegrationLargeAndZeroRotations) {
  auto model = Quadruped();
  if (!model) GTEST_SKIP() << "models/quadruped/quadruped.urdf is missing";
  TrajectoryLayout layout;
  layout.times = {0.0, 0.1, 0.25};
  Problem problem;
  const TrajectoryBlocks blocks = AddTrajectoryBlocks(problem, model, layout);
  Build("{type: integration, parts: [configuration]}", model, blocks, problem);
  problem.Finalize();
  for (double scale : {0.0, 15.0}) {
    SCOPED_TRACE("angular velocity scale " + std::to_string(scale));
    Eigen::VectorXd x = testing::RandomTrajectoryPoint(problem, *model, blocks, 17);
    for (const Knot& knot : blocks.knots.knots) {
      x.segment<3>(problem.block_offset(knot.Get(roles::kV))) *= scale;
    }
    DerivativeCheckOptions options;
    options.check_hessian = true;
    const DerivativeCheckResult result = CheckProblemDerivatives(problem, x, options);
    EXPECT_TRUE(result.passed) << result.Report();
  }
}

// Entries that are wrong, or trajectory types on posture-only knots, are SpecErrors naming the
// field.
TEST(TrajectoryDynamics, SpecErrors) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  const auto error_of = [&](const std::string& entry, bool trajectory) {
    Problem problem;
    ConstraintRegistry registry;
    RegisterBuiltinConstraints(registry);
    try {
      if (trajectory) {
        const TrajectoryBlocks blocks = testing::AddTrajectoryTestKnots(problem, model);
        registry.Build(YAML::Load(entry), TestContext(model), blocks.knots, problem);
      } else {
        const testing::TestPostures postures = testing::AddPostures(
            problem, model, std::vector<Eigen::VectorXd>(3, model->NeutralConfiguration()));
        registry.Build(YAML::Load(entry), TestContext(model), postures, problem);
      }
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  for (const char* entry : {"{type: centroidal_dynamics}", "{type: momentum}",
                            "{type: integration}", "{type: duration, value: 1}"}) {
    EXPECT_NE(error_of(entry, false).find("needs the trajectory blocks"), std::string::npos)
        << entry << ": " << error_of(entry, false);
  }
  EXPECT_NE(error_of("{type: integration, parts: [configuration, velocity]}", true)
                .find("parts: unknown part 'velocity'"),
            std::string::npos);
  EXPECT_NE(error_of("{type: integration, parts: [com, com]}", true).find("listed twice"),
            std::string::npos);
  EXPECT_NE(error_of("{type: integration, parts: []}", true).find("parts"), std::string::npos);
  EXPECT_NE(error_of("{type: integration, knots: [1, 1]}", true).find("2 consecutive knots"),
            std::string::npos);
  EXPECT_NE(error_of("{type: duration, value: 1, max: 2}", true).find("either value or min"),
            std::string::npos);
  EXPECT_NE(error_of("{type: duration}", true).find("value"), std::string::npos);
  EXPECT_NE(error_of("{type: duration, min: 2, max: 1}", true).find("min exceeds max"),
            std::string::npos);
  EXPECT_NE(error_of("{type: duration, value: 1, knots: [0, 0]}", true).find("'h' block"),
            std::string::npos);
  EXPECT_NE(error_of("{type: momentum, frame: x}", true).find("frame"), std::string::npos);
  EXPECT_EQ(error_of("{type: duration, max: 1}", true), "(no error)");
}

}  // namespace
}  // namespace wbp
