// The independent plan checker on plans that satisfy the formulation exactly (they pass at
// 1e-9) and on copies perturbed in one quantity (they fail in the right category, at the right
// knot and contact, by the right amount).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "core/model/urdf_loader.h"
#include "planning/contact_geometry.h"
#include "planning/plan_check.h"
#include "tests/planning/synthetic_plans.h"

namespace wbp {
namespace {

using testing::FlyingHumanoid;
using testing::StandingQuadruped;
using testing::SyntheticPlan;

constexpr double kTight = 1e-9;

PlanCheckReport Check(const SyntheticPlan& s, double tolerance = kTight) {
  PlanCheckOptions options;
  options.tolerance = tolerance;
  return CheckPlan(s.plan, *s.model, options);
}

std::string Describe(const PlanCheckReport& report) {
  std::string out;
  for (const ResidualCategory& c : report.categories) {
    out += c.name + " " + std::to_string(c.rows) + " rows worst " + std::to_string(c.worst) + " " +
           c.unit + " at knot " + std::to_string(c.knot) + " " + c.contact + " " + c.detail + "\n";
  }
  return out;
}

// Expects category `name` to fail at `knot` (and `contact`) with worst value `value`.
void ExpectFails(const PlanCheckReport& report, const std::string& name, double value, int knot,
                 const std::string& contact, double relative = 1e-9) {
  const ResidualCategory& c = report.at(name);
  EXPECT_FALSE(report.ok()) << Describe(report);
  EXPECT_GT(c.scaled(), report.tolerance) << name;
  EXPECT_NEAR(c.worst, value, relative * std::max(1.0, std::abs(value))) << name;
  EXPECT_EQ(c.knot, knot) << name;
  EXPECT_EQ(c.contact, contact) << name;
  EXPECT_GE(c.violated, 1) << name;
}

int report_rows_or_zero(const PlanCheckReport& report, const std::string& name) {
  return report.at(name).rows;
}

int Contact(const Plan& plan, const std::string& name) {
  for (std::size_t j = 0; j < plan.contacts.size(); ++j) {
    if (plan.contacts[j].name == name) return static_cast<int>(j);
  }
  ADD_FAILURE() << "no contact " << name;
  return 0;
}

TEST(PlanCheck, StandingQuadrupedPasses) {
  const SyntheticPlan s = StandingQuadruped();
  const PlanCheckReport report = Check(s);
  EXPECT_TRUE(report.ok()) << Describe(report);
  EXPECT_NEAR(report.weight, s.model->total_mass * 9.81, 1e-12);
  // The rows that apply to a standing plan were all evaluated.
  for (const char* name : {"newton", "euler", "com", "angular_momentum", "integration_q",
                           "integration_L", "integration_r", "integration_r_dot", "contact_point",
                           "on_surface", "no_slip", "friction_cone", "contact_torque", "time_step",
                           "duration", "joint_limits", "quaternion_norm"}) {
    EXPECT_GT(report.at(name).rows, 0) << name;
  }
  EXPECT_EQ(report.at("newton").rows, 5);
  EXPECT_EQ(report.at("no_slip").rows, 4 * 4);
  EXPECT_EQ(report.at("inactive_force").rows, 0);
  // The forces carry real load: each foot's normal force is a sizeable part of the weight.
  for (const PlanContactState& c : s.plan.knots[0].contacts) {
    EXPECT_GT(c.force_W.z(), 0.1 * report.weight);
  }
}

TEST(PlanCheck, FlyingHumanoidPasses) {
  const SyntheticPlan s = FlyingHumanoid();
  const PlanCheckReport report = Check(s);
  EXPECT_TRUE(report.ok()) << Describe(report);
  EXPECT_EQ(report.at("integration_q").rows, 5);
  EXPECT_EQ(report.at("inactive_force").rows, 6 * 3);
  EXPECT_EQ(report.at("clearance").rows, 6 * 2 * 4);
  EXPECT_EQ(report.at("friction_cone").rows, 0);
  // r'' = g makes m r'' - m g = 0 with no force: the Newton rows are exercised, not trivial.
  EXPECT_NEAR(s.plan.knots[3].com_acceleration.z(), -9.81, 0.0);
  EXPECT_GT(std::abs(s.plan.knots[3].v[5]), 0.1);  // the base moves along its body axes
}

// Periodicity (format version 3): the last knot against the first one, shifted by the stride,
// then against its mirror image built here by hand from docs/trajectory.md's formulas.
TEST(PlanCheck, PeriodicityIsCheckedAgainstTheFirstKnot) {
  SyntheticPlan s = StandingQuadruped();
  EXPECT_EQ(s.plan.version, kPlanFormatVersion);
  EXPECT_EQ(report_rows_or_zero(Check(s), "periodic_q"), 0);  // not periodic: no rows
  s.plan.periodicity.enabled = true;
  PlanCheckReport report = Check(s);
  const int nv = s.model->nv;
  EXPECT_TRUE(report.ok()) << Describe(report);
  EXPECT_EQ(report.at("periodic_q").rows, nv + 3);
  EXPECT_EQ(report.at("periodic_v").rows, nv + 3);
  EXPECT_EQ(report.at("periodic_L").rows, 3);
  // A stride the plan does not walk: base x and CoM x are 0.1 m short.
  s.plan.periodicity.stride = Eigen::Vector3d(0.1, 0.0, 0.0);
  report = Check(s);
  ExpectFails(report, "periodic_q", 0.1, 4, "");
  EXPECT_EQ(report.at("periodic_q").detail, "q[base_x]");
  EXPECT_EQ(report.at("periodic_q").violated, 2);
  EXPECT_EQ(report.at("periodic_v").violated, 0);
}

// The bundled humanoid's full left/right joint map (examples/plans/humanoid_run.yaml), under
// which the model is mirror symmetric.
const std::vector<PlanPeriodicity::JointPair> kHumanoidMirror = {
    {"l_leg_hpz", "r_leg_hpz", -1},  {"l_leg_hpx", "r_leg_hpx", -1}, {"l_leg_hpy", "r_leg_hpy", 1},
    {"l_leg_kny", "r_leg_kny", 1},   {"l_leg_aky", "r_leg_aky", 1},  {"l_leg_akx", "r_leg_akx", -1},
    {"l_arm_shz", "r_arm_shz", -1},  {"l_arm_shx", "r_arm_shx", -1}, {"l_arm_ely", "r_arm_ely", 1},
    {"l_arm_elx", "r_arm_elx", -1},  {"l_arm_wry", "r_arm_wry", 1},  {"l_arm_wrx", "r_arm_wrx", -1},
    {"l_arm_wry2", "r_arm_wry2", 1}, {"back_bkz", "back_bkz", -1},   {"back_bkx", "back_bkx", -1}};

std::pair<int, int> CoordinateIndices(const Model& model, const std::string& joint) {
  for (const Body& b : model.bodies)
    if (b.joint_name == joint) return std::make_pair(b.idx_q, b.idx_v);
  ADD_FAILURE() << "no joint " << joint;
  return std::make_pair(0, 0);
}

// The last knot made the mirror image of the first by hand, from docs/trajectory.md's formulas:
// base (x, y, z) -> (x + s, -y, z), quaternion (w, x, y, z) -> (w, -x, y, -z), body velocities
// (-w_x, w_y, -w_z, v_x, -v_y, v_z), each pair swapped with its sign, r -> (r_x + s, -r_y, r_z),
// r' -> (r'_x, -r'_y, r'_z), L -> (-L_x, L_y, -L_z).
void MirrorLastKnot(const Model& model, const Eigen::Vector3d& stride,
                    const std::vector<PlanPeriodicity::JointPair>& pairs, Plan* plan) {
  const PlanKnot& first = plan->knots.front();
  PlanKnot& last = plan->knots.back();
  last = first;
  last.q[0] = first.q[0] + stride.x();
  last.q[1] = -first.q[1];
  last.q[4] = -first.q[4];
  last.q[6] = -first.q[6];
  last.v[0] = -first.v[0];
  last.v[2] = -first.v[2];
  last.v[4] = -first.v[4];
  for (const PlanPeriodicity::JointPair& pair : pairs) {
    const auto [qa, va] = CoordinateIndices(model, pair.a);
    const auto [qb, vb] = CoordinateIndices(model, pair.b);
    last.q[qb] = pair.sign * first.q[qa];
    last.q[qa] = pair.sign * first.q[qb];
    last.v[vb] = pair.sign * first.v[va];
    last.v[va] = pair.sign * first.v[vb];
  }
  last.com = Eigen::Vector3d(first.com.x() + stride.x(), -first.com.y(), first.com.z());
  last.com_velocity = first.com_velocity.cwiseProduct(Eigen::Vector3d(1, -1, 1));
  last.angular_momentum = first.angular_momentum.cwiseProduct(Eigen::Vector3d(-1, 1, -1));
}

TEST(PlanCheck, MirrorSymmetryIsCheckedJointByJoint) {
  SyntheticPlan s = FlyingHumanoid();
  Plan& plan = s.plan;
  const Model& model = *s.model;
  PlanKnot& first = plan.knots.front();
  const auto [qa, va] = CoordinateIndices(model, "l_leg_hpx");
  const auto [qb, vb] = CoordinateIndices(model, "r_leg_hpx");
  first.q[qa] = 0.2;
  first.q[qb] = -0.05;
  first.v[va] = 1.5;
  first.v[vb] = -0.7;
  first.angular_momentum = Eigen::Vector3d(1.0, 2.0, 3.0);
  first.com_velocity = Eigen::Vector3d(0.5, 0.3, -0.2);
  const Eigen::Vector3d stride(0.6, 0.0, 0.0);
  MirrorLastKnot(model, stride, kHumanoidMirror, &plan);
  plan.periodicity.enabled = true;
  plan.periodicity.stride = stride;
  plan.periodicity.mirror = true;
  plan.periodicity.joint_pairs = kHumanoidMirror;
  PlanCheckReport report = Check(s);
  for (const char* name : {"periodic_q", "periodic_v", "periodic_L"}) {
    EXPECT_LT(report.at(name).worst, 1e-12) << name << "\n" << Describe(report);
  }
  EXPECT_EQ(report.at("periodic_q").rows, model.nv + 3);  // q, and r
  EXPECT_EQ(report.at("periodic_L").rows, 3);
  // A mirror-image CoM off by 1 mm and an angular momentum off by 0.5 kg m^2/s are caught.
  plan.knots.back().com.y() += 1e-3;
  plan.knots.back().angular_momentum.x() += 0.5;
  report = Check(s);
  ExpectFails(report, "periodic_q", 1e-3, 5, "");
  EXPECT_EQ(report.at("periodic_q").detail, "com[y]");
  ExpectFails(report, "periodic_L", 0.5, 5, "");
  EXPECT_EQ(report.at("periodic_L").detail, "angular_momentum[x]");
  MirrorLastKnot(model, stride, kHumanoidMirror, &plan);
  // The swapped joints with the wrong sign: r_leg_hpx ends at -0.2 where +0.2 is expected,
  // its velocity at -1.5 where +1.5 is.
  plan.periodicity.joint_pairs[1].sign = 1.0;
  report = Check(s);
  ExpectFails(report, "periodic_q", 0.4, 5, "");
  EXPECT_EQ(report.at("periodic_q").detail, "q[r_leg_hpx]");
  ExpectFails(report, "periodic_v", 3.0, 5, "");
  // Without the mirror, the reflected base and angular momentum are caught too.
  plan.periodicity.joint_pairs.clear();
  plan.periodicity.mirror = false;
  report = Check(s);
  ExpectFails(report, "periodic_L", 6.0, 5, "");  // L_z: -3 against 3
  EXPECT_EQ(report.at("periodic_L").detail, "angular_momentum[z]");
}

// A mirror under which the model is not symmetric (here a map that swaps one pair of hip joints
// and leaves the other legs' joints to themselves): the mirrored posture's CoM is not the
// mirrored CoM, so the checker, like the planner, relates q, v and r' only, and says so.
TEST(PlanCheck, MirrorOfAnAsymmetricModelRelatesQVAndCoMVelocityOnly) {
  SyntheticPlan s = FlyingHumanoid();
  Plan& plan = s.plan;
  const Model& model = *s.model;
  const std::vector<PlanPeriodicity::JointPair> one_pair = {{"l_leg_hpx", "r_leg_hpx", -1}};
  const Eigen::Vector3d stride(0.6, 0.0, 0.0);
  plan.knots.front().angular_momentum = Eigen::Vector3d(1.0, 2.0, 3.0);
  MirrorLastKnot(model, stride, one_pair, &plan);
  plan.knots.back().com.y() += 1e-3;              // not checked
  plan.knots.back().angular_momentum.x() += 0.5;  // not checked
  plan.periodicity.enabled = true;
  plan.periodicity.stride = stride;
  plan.periodicity.mirror = true;
  plan.periodicity.joint_pairs = one_pair;
  PlanCheckReport report = Check(s);
  // (The knot made a mirror image breaks the integration rows; only periodicity is looked at.)
  for (const char* name : {"periodic_q", "periodic_v"}) {
    EXPECT_LT(report.at(name).worst, 1e-12) << name << "\n" << Describe(report);
  }
  EXPECT_EQ(report.at("periodic_q").rows, model.nv);  // q only
  EXPECT_EQ(report.at("periodic_v").rows, model.nv + 3);
  EXPECT_EQ(report.at("periodic_L").rows, 0);
  std::string notes;
  for (const std::string& note : report.not_checked) notes += note + "\n";
  EXPECT_NE(
      notes.find(
          "periodic: model 'wbp_humanoid' is not mirror symmetric under mirror.joints (mirrored "
          "states: CoM off by up to "),
      std::string::npos)
      << notes;
  // r' is still related.
  plan.knots.back().com_velocity.y() += 0.25;
  report = Check(s);
  ExpectFails(report, "periodic_v", 0.25, 5, "");
  EXPECT_EQ(report.at("periodic_v").detail, "com_velocity[y]");
}

// A spec's own `periodic` entry (format version 4) ties the last knot of its span to the first
// one: checked between exactly those knots, its details naming the entry.
TEST(PlanCheck, PeriodicEntriesAreCheckedBetweenTheirOwnKnots) {
  SyntheticPlan s = StandingQuadruped();
  PlanPeriodicity entry;
  entry.enabled = true;
  entry.name = "gait";
  entry.first_knot = 1;
  entry.last_knot = 3;
  s.plan.periodic_constraints.push_back(entry);
  PlanCheckReport report = Check(s);
  EXPECT_TRUE(report.ok()) << Describe(report);
  EXPECT_EQ(report.at("periodic_q").rows, s.model->nv + 3);
  // Knot 3's base 0.05 m further than the entry's stride says; knot 4, outside its span, not.
  s.plan.periodic_constraints[0].stride = Eigen::Vector3d(0.0, 0.0, 0.0);
  s.plan.knots[3].q[0] += 0.05;
  s.plan.knots[4].q[0] += 1.0;
  report = Check(s);
  ExpectFails(report, "periodic_q", 0.05, 3, "");
  EXPECT_EQ(report.at("periodic_q").detail, "gait: q[base_x]");
}

TEST(PlanCheck, PlansBeforeVersion3SayTheirPeriodicityIsNotChecked) {
  SyntheticPlan s = StandingQuadruped();
  s.plan.version = 2;
  const PlanCheckReport report = Check(s);
  EXPECT_TRUE(report.ok());
  bool said = false;
  for (const std::string& line : report.not_checked) {
    said = said || line.find("before format version 3") != std::string::npos;
  }
  EXPECT_TRUE(said);
}

TEST(PlanCheck, ForcePerturbationFailsNewtonAndEuler) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "front_left");
  PlanContactState& state = s.plan.knots[2].contacts[j];
  const Eigen::Vector3d delta(0.0, 0.0, 0.5);
  state.force_W += delta;
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "newton", 0.5, 2, "");
  const Eigen::Vector3d arm = state.points_W[0] - s.plan.knots[2].com;
  ExpectFails(report, "euler", arm.cross(delta).cwiseAbs().maxCoeff(), 2, "");
  EXPECT_NEAR(report.at("newton").scaled(), 0.5 / report.weight, 1e-15);
  EXPECT_LE(report.at("friction_cone").scaled(), kTight);  // more normal force stays inside
}

TEST(PlanCheck, KnotWorstLocatesAPerturbation) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "front_left");
  const PlanCheckReport clean = Check(s);
  ASSERT_EQ(clean.knot_worst.size(), s.plan.knots.size());
  s.plan.knots[2].contacts[j].force_W += Eigen::Vector3d(0.0, 0.0, 0.5);
  const PlanCheckReport report = Check(s);
  ASSERT_EQ(report.knot_worst.size(), s.plan.knots.size());
  // Knot 2 holds the worst residual of the report; every other knot keeps its clean value.
  EXPECT_DOUBLE_EQ(report.knot_worst[2], report.worst()->scaled());
  EXPECT_GE(report.knot_worst[2], 0.5 / report.weight);
  for (std::size_t k = 0; k < report.knot_worst.size(); ++k) {
    EXPECT_LE(clean.knot_worst[k], kTight) << k;
    if (k != 2) {
      EXPECT_DOUBLE_EQ(report.knot_worst[k], clean.knot_worst[k]) << k;
    }
  }
}

TEST(PlanCheck, ConfigurationPerturbationFailsKinematicsAndIntegration) {
  SyntheticPlan s = StandingQuadruped();
  const int i = s.model->bodies[*s.model->FindJoint("front_left_knee")].idx_q;
  s.plan.knots[2].q[i] += 1e-3;
  const PlanCheckReport report = Check(s);
  const ResidualCategory& integration = report.at("integration_q");
  EXPECT_NEAR(integration.worst, 1e-3, 1e-12);
  EXPECT_TRUE(integration.knot == 2 || integration.knot == 3);
  EXPECT_EQ(integration.detail, "front_left_knee");
  EXPECT_EQ(integration.violated, 2);  // into knot 2 and out of it
  // The foot's recomputed position moved by the knee's rotation: compute it independently.
  KinematicsData data(*s.model);
  ForwardKinematics(*s.model, data, s.plan.knots[2].q);
  CentroidalMomentumMatrix(*s.model, data);
  const Eigen::Vector3d foot =
      FramePose(*s.model, data, s.model->GetFrame("front_left_foot_contact")).translation();
  const int j = Contact(s.plan, "front_left");
  ExpectFails(report, "contact_point",
              (foot - s.plan.knots[2].contacts[j].points_W[0]).cwiseAbs().maxCoeff(), 2,
              "front_left");
  ExpectFails(report, "com", (data.p_WCm - s.plan.knots[2].com).cwiseAbs().maxCoeff(), 2, "");
  EXPECT_LE(report.at("newton").scaled(), kTight);
}

TEST(PlanCheck, PointOffItsSurfaceFails) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "hind_right");
  s.plan.knots[2].contacts[j].points_W[0].z() += 0.002;
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "on_surface", 0.002, 2, "hind_right");
  ExpectFails(report, "contact_point", 0.002, 2, "hind_right");
}

TEST(PlanCheck, PointOutsideTheRegionFails) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "front_right");
  const Eigen::Vector3d foot = s.plan.knots[0].contacts[j].points_W[0];
  // A square whose +x edge lies 0.01 m short of the foot.
  const double x = foot.x() - 0.01;
  s.plan.contacts[j].surface.region = {{x - 1, -1, 0}, {x, -1, 0}, {x, 1, 0}, {x - 1, 1, 0}};
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "on_surface", 0.01, 0, "front_right");
  EXPECT_EQ(report.at("on_surface").violated, 5);
}

TEST(PlanCheck, SlippingFootFails) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "hind_left");
  for (int k = 3; k < 5; ++k) s.plan.knots[k].contacts[j].points_W[0].x() += 0.004;
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "no_slip", 0.004, 3, "hind_left");
  EXPECT_EQ(report.at("no_slip").violated, 1);  // knot 4 does not move from knot 3
}

TEST(PlanCheck, ForceOutsideTheConeFails) {
  SyntheticPlan s = StandingQuadruped();
  // An internal force between the two left feet, along the line joining them: Newton and Euler
  // still hold; both feet leave their cones (exact cone in front, 4-edge pyramid behind).
  const int front = Contact(s.plan, "front_left");
  const int hind = Contact(s.plan, "hind_left");
  PlanKnot& knot = s.plan.knots[1];
  const double f_front = knot.contacts[front].force_W.z();
  const double f_hind = knot.contacts[hind].force_W.z();
  const double push = 0.8 * f_front + 1.0;
  knot.contacts[front].force_W.x() += push;
  knot.contacts[hind].force_W.x() -= push;
  const PlanCheckReport report = Check(s);
  const double front_violation = push - 0.8 * f_front;                   // = 1 N
  const double hind_violation = std::sqrt(0.5) * (push - 0.6 * f_hind);  // pyramid facet at 45 deg
  const bool front_worse = front_violation > hind_violation;
  ExpectFails(report, "friction_cone", std::max(front_violation, hind_violation), 1,
              front_worse ? "front_left" : "hind_left");
  EXPECT_EQ(report.at("friction_cone").violated, 2);
  EXPECT_LE(report.at("newton").scaled(), kTight);
  EXPECT_LE(report.at("euler").scaled(), kTight);
}

TEST(PlanCheck, ForceOnAnInactiveContactFails) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "front_right");
  s.plan.contacts[j].schedule[2] = false;
  s.plan.knots[2].contacts[j].active = false;
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "inactive_force", s.plan.knots[2].contacts[j].force_W.cwiseAbs().maxCoeff(),
              2, "front_right");
  EXPECT_LE(report.at("newton").scaled(), kTight);
}

TEST(PlanCheck, BadTimeStepFails) {
  SyntheticPlan s = StandingQuadruped();
  // h[3] = 0.08 -> 0.16 > h_max = 0.15; later times shift, the duration stays within bounds.
  for (int k = 3; k < 5; ++k) s.plan.knots[k].t += 0.08;
  s.plan.knots[3].h += 0.08;
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "time_step", 0.01, 3, "");
  EXPECT_LE(report.at("duration").worst, 0.0);
  s.plan.time_bounds.h_max = 0.2;
  s.plan.time_bounds.duration_max = 0.45;
  const PlanCheckReport longer = Check(s);
  ExpectFails(longer, "duration", 0.03, 4, "");
  EXPECT_LE(longer.at("time_step").worst, 0.0);
}

TEST(PlanCheck, TorqueOnAPointContactFails) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "hind_right");
  s.plan.knots[4].contacts[j].torque_W = Eigen::Vector3d(0.0, 0.3, 0.4);
  s.plan.knots[4].angular_momentum_rate += Eigen::Vector3d(0.0, 0.3, 0.4);  // Euler still holds
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "contact_torque", 0.4, 4, "hind_right");  // largest component
  EXPECT_LE(report.at("euler").scaled(), kTight);
}

TEST(PlanCheck, JointBeyondItsLimitFails) {
  SyntheticPlan s = StandingQuadruped();
  const Body& knee = s.model->bodies[*s.model->FindJoint("hind_left_knee")];
  for (PlanKnot& knot : s.plan.knots) knot.q[knee.idx_q] = knee.limits.upper + 0.02;
  const PlanCheckReport report = Check(s);
  const ResidualCategory& limits = report.at("joint_limits");
  EXPECT_NEAR(limits.worst, 0.02, 1e-12);
  EXPECT_EQ(limits.detail, "hind_left_knee");
  EXPECT_EQ(limits.violated, 5);
}

TEST(PlanCheck, FlightPerturbationsFailWhereTheyAre) {
  {
    SyntheticPlan s = FlyingHumanoid();
    s.plan.knots[3].q[2] += 1e-4;  // base z: the body's z axis is tilted, so vz and vx change
    const PlanCheckReport report = Check(s);
    ExpectFails(report, "com", 1e-4, 3, "", 1e-6);
    const ResidualCategory& integration = report.at("integration_q");
    EXPECT_NEAR(integration.worst, 1e-4 * std::cos(0.1), 1e-10);
    EXPECT_EQ(integration.detail, "base_vz");
  }
  {
    SyntheticPlan s = FlyingHumanoid();
    s.plan.knots[4].com_acceleration.x() += 0.01;
    const PlanCheckReport report = Check(s);
    ExpectFails(report, "newton", s.model->total_mass * 0.01, 4, "");
    ExpectFails(report, "integration_r_dot", 0.01 * s.plan.knots[4].h, 4, "");
  }
  {
    SyntheticPlan s = FlyingHumanoid();
    s.plan.knots[2].v[0] = 0.3;  // a base roll rate: angular momentum appears
    const PlanCheckReport report = Check(s);
    EXPECT_FALSE(report.ok());
    EXPECT_EQ(report.at("angular_momentum").knot, 2);
    EXPECT_GT(report.at("angular_momentum").worst, 1.0);  // kg m^2/s: a 150 kg body rolling
    EXPECT_EQ(report.at("integration_q").detail, "base_wx");
  }
  {
    SyntheticPlan s = FlyingHumanoid();
    const int j = Contact(s.plan, "l_sole");
    s.plan.knots[5].contacts[j].force_W = Eigen::Vector3d(0.0, 0.0, 30.0);
    s.plan.knots[5].com_acceleration.z() += 30.0 / s.model->total_mass;
    const PlanCheckReport report = Check(s);
    ExpectFails(report, "inactive_force", 30.0, 5, "l_sole");
  }
}

TEST(PlanCheck, GraspAndSurfaceLimits) {
  // An active grasp and an active sole: forces and torques inside their limits pass, beyond
  // them fail by the amount they exceed (geometry residuals are not the point here).
  SyntheticPlan s = FlyingHumanoid();
  const int hand = Contact(s.plan, "r_hand_bar");
  const int sole = Contact(s.plan, "l_sole");
  for (int k = 0; k < 6; ++k) {
    s.plan.contacts[hand].schedule[k] = k == 2;
    s.plan.knots[k].contacts[hand].active = k == 2;
    s.plan.contacts[sole].schedule[k] = k == 2;
    s.plan.knots[k].contacts[sole].active = k == 2;
  }
  PlanKnot& knot = s.plan.knots[2];
  knot.contacts[hand].force_W = Eigen::Vector3d(0.0, 0.0, 2100.0);
  // Torque about the hand's frame y axis of 7 N m (limit 5).
  KinematicsData data(*s.model);
  ForwardKinematics(*s.model, data, knot.q);
  const Eigen::Matrix3d R_WF =
      FramePose(*s.model, data, s.model->GetFrame("r_hand_grasp")).linear();
  knot.contacts[hand].torque_W = R_WF * Eigen::Vector3d(0.0, 7.0, 0.0);
  // The sole: 100 N up with a torque putting the centre of pressure 0.3 m ahead of the sole's
  // centre in world x, i.e. outside its 0.24 m x 0.12 m corner hull.
  const Eigen::Vector3d F(0.0, 0.0, 100.0);
  knot.contacts[sole].force_W = F;
  const Eigen::Vector3d d(0.3, 0.0, 0.0);
  knot.contacts[sole].torque_W = d.cross(F);
  const PlanCheckReport report = Check(s);
  ExpectFails(report, "grasp_force", 100.0, 2, "r_hand_bar");
  ExpectFails(report, "contact_torque", 2.0, 2, "r_hand_bar");
  const ResidualCategory& cop = report.at("center_of_pressure");
  EXPECT_EQ(cop.contact, "l_sole");
  // Independent distance: project the corners and the CoP on the ground and measure.
  std::vector<Eigen::Vector2d> corners;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : knot.contacts[sole].points_W) c += p / 4.0;
  for (const Eigen::Vector3d& p : knot.contacts[sole].points_W) corners.push_back(p.head<2>());
  const Eigen::Vector2d cop_xy = (c + d).head<2>();
  EXPECT_NEAR(cop.worst, DistanceToConvexHull2d(corners, cop_xy), 1e-12);
  EXPECT_GT(cop.worst, 0.1);
  EXPECT_LE(report.at("friction_cone").worst, 0.0);
}

TEST(PlanCheck, TorsionalFrictionOfASole) {
  // An active sole with 100 N up and 7 N m about the normal: unbounded (and said so) without
  // friction.torsion; with torsion 0.05 m (5 N m here) it fails by 2 N m.
  SyntheticPlan s = FlyingHumanoid();
  const int sole = Contact(s.plan, "l_sole");
  for (int k = 0; k < 6; ++k) {
    s.plan.contacts[sole].schedule[k] = k == 3;
    s.plan.knots[k].contacts[sole].active = k == 3;
  }
  s.plan.knots[3].contacts[sole].force_W = Eigen::Vector3d(0.0, 0.0, 100.0);
  s.plan.knots[3].contacts[sole].torque_W = Eigen::Vector3d(0.0, 0.0, -7.0);
  PlanCheckReport report = Check(s);
  EXPECT_EQ(report.at("torsion").rows, 0);
  bool said = false;
  for (const std::string& line : report.not_checked) {
    said = said || line.find("surface contacts without friction.torsion (l_sole, r_sole)") !=
                       std::string::npos;
  }
  EXPECT_TRUE(said);
  s.plan.contacts[sole].cone.torsion = 0.05;
  report = Check(s);
  ExpectFails(report, "torsion", 2.0, 3, "l_sole");
  EXPECT_EQ(report.at("torsion").rows, 1);  // its one loaded knot
  for (const std::string& line : report.not_checked) {
    EXPECT_EQ(line.find("l_sole"), std::string::npos) << line;
  }
  // Within the bound: 4 N m passes.
  s.plan.knots[3].contacts[sole].torque_W = Eigen::Vector3d(0.0, 0.0, 4.0);
  EXPECT_LE(Check(s).at("torsion").worst, 0.0);
}

TEST(PlanCheck, FreeScheduleComplementarity) {
  SyntheticPlan s = StandingQuadruped();
  const int j = Contact(s.plan, "front_left");
  ContactModel& contact = s.plan.contacts[j];
  contact.free_schedule = true;
  contact.schedule.clear();
  contact.complementarity_eps = 1e-3;
  EXPECT_TRUE(Check(s).ok()) << Describe(Check(s));  // on the ground, loaded: gap 0
  // Lift the stored point by 1 cm while loaded: gap F_n = 0.01 f beyond eps.
  const double f = s.plan.knots[3].contacts[j].force_W.z();
  s.plan.knots[3].contacts[j].points_W[0].z() += 0.01;
  const PlanCheckReport lifted = Check(s);
  ExpectFails(lifted, "complementarity", 0.01 * f - 1e-3, 3, "front_left");
  EXPECT_EQ(lifted.at("complementarity").detail, "gap F_n");
  // Below the ground instead: penetration.
  s.plan.knots[3].contacts[j].points_W[0].z() -= 0.02;
  ExpectFails(Check(s), "penetration", 0.01, 3, "front_left");
}

// A pair with between_knots is also measured at q[k-1] (+) alpha h[k] v[k]: a fast swing of
// the front left leg towards the hind one, clear at both knots, too close half-way.
TEST(PlanCheck, CollisionPairsBetweenKnotsAreMeasuredAtTheInterpolatedPostures) {
  SyntheticPlan s = StandingQuadruped();
  const Model& model = *s.model;
  int v_hip = -1;
  for (const Body& body : model.bodies) {
    if (body.joint_name == "front_left_hip_pitch") v_hip = body.idx_v;
  }
  ASSERT_GE(v_hip, 0);
  auto distance = [&](const Eigen::VectorXd& q) {
    KinematicsData data(model);
    ForwardKinematics(model, data, q);
    return (FramePose(model, data, model.GetFrame("front_left_foot")).translation() -
            FramePose(model, data, model.GetFrame("hind_left_foot")).translation())
               .norm() -
           0.02;
  };
  const double at_knots = distance(s.plan.knots[0].q);
  // Knot 2 swings the hip pitch (foot backwards) during its step and back: q[2] = q[1] is
  // not what v[2] integrates to (integration_q fails; not what this test looks at).
  s.plan.knots[2].v.setZero();
  s.plan.knots[2].v[v_hip] = 4.0;
  Eigen::VectorXd q_half(model.nq);
  Integrate(model, s.plan.knots[1].q, s.plan.knots[2].v, 0.5 * s.plan.knots[2].h, q_half);
  const double half_way = distance(q_half);
  ASSERT_LT(half_way, at_knots - 0.01);
  s.plan.collision_pairs.push_back(
      {"front_left_foot_collision", "hind_left_foot_collision", half_way + 0.005, {}});
  const PlanCheckReport knots_only = Check(s);
  EXPECT_EQ(knots_only.at("collision").worst, 0.0);
  EXPECT_EQ(knots_only.at("collision_between_knots").rows, 0);
  s.plan.collision_pairs[0].between_knots = {0.5};
  const PlanCheckReport between = Check(s);
  EXPECT_EQ(between.at("collision").worst, 0.0);
  EXPECT_EQ(between.at("collision_between_knots").rows, s.plan.num_knots() - 1);
  ExpectFails(between, "collision_between_knots", 0.005, 2, "", 1e-9);
}

TEST(PlanCheck, CollisionPairsUseFclDistances) {
  SyntheticPlan s = StandingQuadruped();
  // The two left foot spheres (radius 0.01 m, centred on the foot frames): their distance is
  // the distance of the centres minus both radii.
  KinematicsData data(*s.model);
  ForwardKinematics(*s.model, data, s.plan.knots[0].q);
  const double expected =
      (FramePose(*s.model, data, s.model->GetFrame("front_left_foot")).translation() -
       FramePose(*s.model, data, s.model->GetFrame("hind_left_foot")).translation())
          .norm() -
      0.02;
  s.plan.collision_pairs.push_back(
      {"front_left_foot_collision", "hind_left_foot_collision", expected - 0.001, {}});
  const PlanCheckReport apart = Check(s);
  EXPECT_TRUE(apart.ok()) << Describe(apart);
  EXPECT_EQ(apart.at("collision").rows, 5);
  s.plan.collision_pairs[0].min_distance = expected + 0.01;
  const PlanCheckReport close = Check(s);
  ExpectFails(close, "collision", 0.01, 0, "", 1e-6);
  EXPECT_EQ(close.at("collision").detail, "front_left_foot_collision / hind_left_foot_collision");
  s.plan.collision_pairs[0].geometry_b = "hind_left_fot_collision";
  try {
    Check(s);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("collision_pairs[0].b: model 'wbp_quadruped' has no "
                                         "collision geometry named 'hind_left_fot_collision'"),
              std::string::npos)
        << e.what();
  }
}

TEST(PlanCheck, PlanForAnotherModelIsAnError) {
  const SyntheticPlan s = StandingQuadruped();
  const Model humanoid = LoadUrdfModel(testing::HumanoidUrdf());
  try {
    CheckPlan(s.plan, humanoid);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("q_names[7]"), std::string::npos) << e.what();
  }
  SyntheticPlan renamed = StandingQuadruped();
  renamed.plan.contacts[0].frame = "front_left_foot_contakt";
  try {
    CheckPlan(renamed.plan, *renamed.model);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("contacts[0].frame"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("front_left_foot_contact"), std::string::npos);
  }
}

}  // namespace
}  // namespace wbp
