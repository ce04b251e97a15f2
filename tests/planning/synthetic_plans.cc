#include "tests/planning/synthetic_plans.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"
#include "planning/plan_model.h"

namespace wbp::testing {
namespace {

std::string ModelPath(const std::string& robot, const std::string& file) {
  return std::string(WBP_SOURCE_DIR) + "/models/" + robot + "/" + file;
}

Eigen::VectorXd NominalQ(const Model& model, const std::string& robot) {
  std::ifstream file(ModelPath(robot, "nominal_state.json"));
  std::stringstream text;
  text << file.rdbuf();
  return ParseRobotStateJson(model, text.str(), "nominal_state.json").q;
}

void SetNames(const Model& model, const std::string& robot, Plan& plan) {
  plan.model = DescribeModelFiles(ModelPath(robot, robot + ".urdf"),
                                  ModelPath(robot, robot + ".frames.yaml"));
  plan.spec_yaml = "# synthetic plan built by the tests\nrobot: " + robot + "\n";
  plan.q_names = model.q_names;
  plan.v_names = model.v_names;
  plan.solver.backend = "synthetic";
  plan.solver.status = "exact by construction";
  plan.solver.solved = true;
}

ContactSurface Ground() {
  ContactSurface s;
  s.type = ContactSurface::Type::kPlane;
  s.point = Eigen::Vector3d::Zero();
  s.normal = Eigen::Vector3d::UnitZ();
  return s;
}

}  // namespace

std::string QuadrupedUrdf() { return ModelPath("quadruped", "quadruped.urdf"); }
std::string HumanoidUrdf() { return ModelPath("humanoid", "humanoid.urdf"); }

SyntheticPlan StandingQuadruped() {
  auto model = std::make_shared<Model>(LoadUrdfModel(QuadrupedUrdf()));
  SyntheticPlan out;
  out.model = model;
  Plan& plan = out.plan;
  SetNames(*model, "quadruped", plan);
  const char* legs[] = {"front_left", "front_right", "hind_left", "hind_right"};

  // Put the feet exactly on z = 0 (their mean height, subtracted from the base height).
  Eigen::VectorXd q = NominalQ(*model, "quadruped");
  KinematicsData data(*model);
  ForwardKinematics(*model, data, q);
  double z = 0.0;
  for (const char* leg : legs) {
    z += FramePose(*model, data, model->GetFrame(std::string(leg) + "_foot_contact"))
             .translation()
             .z() /
         4.0;
  }
  q[2] -= z;
  ForwardKinematics(*model, data, q);
  CentroidalMomentumMatrix(*model, data);
  const Eigen::Vector3d r = data.p_WCm;

  std::vector<Eigen::Vector3d> feet;
  for (int j = 0; j < 4; ++j) {
    ContactModel c;
    c.name = legs[j];
    c.frame = std::string(legs[j]) + "_foot_contact";
    c.points_on_frame = {Eigen::Vector3d::Zero()};
    c.kind = ContactModel::Kind::kPoint;
    c.surface = Ground();
    c.cone.type = j < 2 ? FrictionCone::Type::kExact : FrictionCone::Type::kLinear;
    c.cone.mu = j < 2 ? 0.8 : 0.6;
    c.cone.edges = 4;
    c.schedule.assign(5, true);
    plan.contacts.push_back(c);
    feet.push_back(FramePose(*model, data, model->GetFrame(c.frame)).translation());
  }
  // Vertical forces f: sum f = m g, sum f (c - r)_x = sum f (c - r)_y = 0 (least norm).
  const double weight = model->total_mass * -model->gravity_W.z();
  Eigen::Matrix<double, 3, 4> A;
  for (int j = 0; j < 4; ++j) A.col(j) << 1.0, feet[j].x() - r.x(), feet[j].y() - r.y();
  const Eigen::Vector3d b(weight, 0.0, 0.0);
  const Eigen::Vector4d f = A.transpose() * (A * A.transpose()).ldlt().solve(b);
  for (int j = 0; j < 4; ++j) {
    if (!(f[j] > 0.0)) throw std::logic_error("standing quadruped: a foot force is not positive");
  }

  const double h[] = {0.0, 0.1, 0.12, 0.08, 0.1};
  double t = 0.0;
  for (int k = 0; k < 5; ++k) {
    PlanKnot knot;
    t += h[k];
    knot.t = t;
    knot.h = h[k];
    knot.q = q;
    knot.v = Eigen::VectorXd::Zero(model->nv);
    knot.com = r;
    for (int j = 0; j < 4; ++j) {
      PlanContactState s;
      s.points_W = {feet[j]};
      s.force_W = Eigen::Vector3d(0.0, 0.0, f[j]);
      s.active = true;
      knot.contacts.push_back(s);
    }
    plan.knots.push_back(knot);
  }
  plan.time_bounds.h_min = 0.05;
  plan.time_bounds.h_max = 0.15;
  plan.time_bounds.duration_min = 0.3;
  plan.time_bounds.duration_max = 0.5;
  return out;
}

SyntheticPlan FlyingHumanoid() {
  auto model = std::make_shared<Model>(LoadUrdfModel(HumanoidUrdf()));
  SyntheticPlan out;
  out.model = model;
  Plan& plan = out.plan;
  SetNames(*model, "humanoid", plan);

  Eigen::VectorXd q0 = NominalQ(*model, "humanoid");
  const Eigen::Quaterniond R_WB(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  q0.segment<4>(3) << R_WB.w(), R_WB.x(), R_WB.y(), R_WB.z();
  q0[2] += 0.5;  // high enough for the soles to clear 0.05 m
  KinematicsData data(*model);
  ForwardKinematics(*model, data, q0);
  CenterOfMass(*model, data);
  const Eigen::Vector3d p_BC_W = data.p_WCm - q0.head<3>();  // constant: orientation is fixed
  const Eigen::Vector3d r0 = data.p_WCm;
  const Eigen::Vector3d rdot0(0.6, -0.2, 0.4);
  const Eigen::Vector3d g = model->gravity_W;
  const Eigen::Matrix3d R = R_WB.toRotationMatrix();

  for (const char* side : {"l", "r"}) {
    ContactModel c;
    c.name = std::string(side) + "_sole";
    c.frame = std::string(side) + "_foot";
    c.points_on_frame = {
        {0.16, 0.06, -0.08}, {0.16, -0.06, -0.08}, {-0.08, -0.06, -0.08}, {-0.08, 0.06, -0.08}};
    c.kind = ContactModel::Kind::kSurface;
    c.surface = Ground();
    c.surface.region = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
    c.cone.type = FrictionCone::Type::kLinear;
    c.cone.edges = 6;
    c.cone.mu = 0.7;
    c.schedule.assign(6, false);
    c.clearance = 0.05;
    plan.contacts.push_back(c);
  }
  {
    ContactModel c;
    c.name = "r_hand_bar";
    c.frame = "r_hand_grasp";
    c.points_on_frame = {Eigen::Vector3d::Zero()};
    c.kind = ContactModel::Kind::kGrasp;
    c.surface.type = ContactSurface::Type::kBar;
    c.surface.end_a = Eigen::Vector3d(1.0, -1.0, 2.4);
    c.surface.end_b = Eigen::Vector3d(1.0, 1.0, 2.4);
    c.surface.radius = 0.02;
    c.grasp.force_max = 2000.0;
    c.grasp.torque_max = Eigen::Vector3d(20.0, 5.0, 20.0);
    c.schedule.assign(6, false);
    plan.contacts.push_back(c);
  }

  const double h[] = {0.0, 0.05, 0.07, 0.04, 0.06, 0.05};
  double t = 0.0;
  for (int k = 0; k < 6; ++k) {
    t += h[k];
    PlanKnot knot;
    knot.t = t;
    knot.h = h[k];
    knot.com = r0 + rdot0 * t + 0.5 * g * t * t;
    knot.com_velocity = rdot0 + g * t;
    knot.com_acceleration = g;
    knot.q = q0;
    knot.q.head<3>() = knot.com - p_BC_W;
    knot.v = Eigen::VectorXd::Zero(model->nv);
    if (k == 0) {
      knot.v.segment<3>(3) = R.transpose() * rdot0;
    } else {
      knot.v.segment<3>(3) =
          R.transpose() * (knot.q.head<3>() - plan.knots[k - 1].q.head<3>()) / h[k];
    }
    ForwardKinematics(*model, data, knot.q);
    for (const ContactModel& c : plan.contacts) {
      const Eigen::Isometry3d X_WF = FramePose(*model, data, model->GetFrame(c.frame));
      PlanContactState s;
      for (const Eigen::Vector3d& p_FP : c.points_on_frame) s.points_W.push_back(X_WF * p_FP);
      knot.contacts.push_back(s);
    }
    plan.knots.push_back(knot);
  }
  plan.time_bounds.h_min = 0.03;
  plan.time_bounds.h_max = 0.08;
  plan.time_bounds.duration_min = 0.25;
  plan.time_bounds.duration_max = 0.3;
  return out;
}

}  // namespace wbp::testing
