#include "tests/kinematics/test_models.h"

#include <random>

#include "core/kinematics/configuration.h"

namespace wbp::testing {
namespace {

Eigen::Isometry3d Pose(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() << x, y, z;
  return X;
}

BodyInertia Inertia(double mass, const Eigen::Vector3d& com, double a, double b, double c,
                    double tilt) {
  BodyInertia inertia;
  inertia.mass = mass;
  inertia.p_BBcm = com;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(tilt, Eigen::Vector3d(1.0, 2.0, -1.0).normalized()).toRotationMatrix();
  inertia.I_Bcm = R * Eigen::Vector3d(a, b, c).asDiagonal() * R.transpose();
  return inertia;
}

Body MakeBody(const std::string& name, int parent, JointType type, const Eigen::Isometry3d& X_PB0,
              const Eigen::Vector3d& axis, const BodyInertia& inertia, double lower = -2.0,
              double upper = 2.0) {
  Body body;
  body.name = name;
  body.parent = parent;
  body.joint_name = parent >= 0 ? name + "_joint" : "";
  body.joint_type = type;
  body.X_PB0 = X_PB0;
  body.axis_B = axis.normalized();
  body.inertia = inertia;
  body.limits.lower = lower;
  body.limits.upper = upper;
  return body;
}

}  // namespace

Model MakeFloatingTree() {
  Model model;
  model.name = "floating_tree";
  auto& b = model.bodies;
  b.push_back(MakeBody("base", -1, JointType::kFloating, Eigen::Isometry3d::Identity(),
                       Eigen::Vector3d::UnitZ(),
                       Inertia(6.0, {0.05, -0.02, 0.03}, 0.20, 0.35, 0.40, 0.3)));
  // Branch 1: revolute - revolute - prismatic.
  b.push_back(MakeBody("thigh_a", 0, JointType::kRevolute, Pose(0.3, 0.15, -0.05, 0.1, 0.2, 0.3),
                       {1.0, 0.2, 0.0}, Inertia(1.2, {0.0, 0.02, -0.15}, 0.02, 0.03, 0.01, 0.7)));
  b.push_back(MakeBody("shank_a", 1, JointType::kRevolute, Pose(0.02, 0.0, -0.3, -0.2, 0.1, 0.0),
                       {0.0, 1.0, 0.3},
                       Inertia(0.8, {0.01, 0.0, -0.12}, 0.015, 0.01, 0.004, -0.4)));
  b.push_back(MakeBody("foot_a", 2, JointType::kPrismatic, Pose(0.0, 0.01, -0.25, 0.3, 0.0, 0.5),
                       {0.1, -0.2, 1.0},
                       Inertia(0.3, {0.02, 0.01, -0.03}, 0.002, 0.003, 0.001, 1.1), -0.1, 0.1));
  // Branch 2: revolute, then a fork of two chains.
  b.push_back(MakeBody("hip_b", 0, JointType::kRevolute, Pose(-0.3, -0.1, 0.05, 0.0, -0.3, 0.2),
                       {0.0, 0.0, 1.0}, Inertia(1.0, {-0.03, 0.0, 0.02}, 0.01, 0.02, 0.02, 0.2)));
  b.push_back(MakeBody("arm_b", 4, JointType::kRevolute, Pose(-0.1, 0.2, 0.1, 0.4, 0.0, -0.1),
                       {1.0, -1.0, 0.5}, Inertia(0.7, {0.0, 0.1, 0.0}, 0.01, 0.004, 0.01, 0.9)));
  b.push_back(MakeBody("hand_b", 5, JointType::kRevolute, Pose(0.0, 0.25, 0.0, 0.0, 0.5, 0.0),
                       {0.3, 0.0, 1.0}, Inertia(0.4, {0.0, 0.05, 0.01}, 0.002, 0.002, 0.003, 0.0)));
  b.push_back(MakeBody("slider_b", 4, JointType::kPrismatic, Pose(0.1, -0.1, -0.2, -0.3, 0.2, 0.1),
                       {0.0, 1.0, 0.0}, Inertia(0.5, {0.04, 0.0, -0.02}, 0.003, 0.005, 0.004, 0.6),
                       -0.2, 0.3));
  b.push_back(MakeBody("toe_b", 7, JointType::kRevolute, Pose(0.0, 0.0, -0.15, 0.2, 0.2, 0.2),
                       {0.5, 0.5, 0.0},
                       Inertia(0.2, {0.0, 0.0, -0.04}, 0.001, 0.001, 0.0005, 0.3)));
  model.Finalize();
  model.AddFrame("tool", 6, Pose(0.05, 0.1, -0.02, 0.3, -0.2, 0.6));
  return model;
}

Model MakeFixedChain() {
  Model model;
  model.name = "fixed_chain";
  auto& b = model.bodies;
  b.push_back(MakeBody("root", -1, JointType::kFixed, Pose(0.1, -0.2, 0.3, 0.0, 0.0, 0.4),
                       Eigen::Vector3d::UnitZ(),
                       Inertia(2.0, {0.0, 0.0, 0.05}, 0.01, 0.01, 0.01, 0.0)));
  b.push_back(MakeBody("link1", 0, JointType::kRevolute, Pose(0.0, 0.0, 0.2, 0.0, 0.0, 0.0),
                       {0.0, 0.0, 1.0}, Inertia(2.0, {0.0, 0.0, 0.1}, 0.03, 0.03, 0.01, 0.2)));
  b.push_back(MakeBody("link2", 1, JointType::kRevolute, Pose(0.0, 0.05, 0.2, 1.57, 0.0, 0.0),
                       {0.0, -1.0, 0.0}, Inertia(1.5, {0.1, 0.0, 0.0}, 0.01, 0.02, 0.02, 0.5)));
  b.push_back(MakeBody("link3", 2, JointType::kPrismatic, Pose(0.3, 0.0, 0.0, 0.0, 0.3, 0.0),
                       {1.0, 0.0, 0.0}, Inertia(1.0, {0.05, 0.0, 0.01}, 0.004, 0.01, 0.01, 0.1),
                       0.0, 0.2));
  b.push_back(MakeBody("link4", 3, JointType::kRevolute, Pose(0.1, 0.0, 0.0, -1.0, 0.0, 0.2),
                       {0.0, 1.0, 1.0}, Inertia(0.8, {0.0, 0.03, 0.0}, 0.003, 0.002, 0.004, 0.4)));
  b.push_back(MakeBody("link5", 4, JointType::kRevolute, Pose(0.0, 0.1, 0.05, 0.0, 0.0, 0.0),
                       {1.0, 0.0, 0.2}, Inertia(0.3, {0.0, 0.0, 0.02}, 0.001, 0.001, 0.001, 0.0)));
  model.Finalize();
  model.AddFrame("flange", 5, Pose(0.0, 0.0, 0.08, 0.0, 0.0, 0.7));
  return model;
}

Eigen::MatrixXd TangentFiniteDifference(
    const Model& model, const Eigen::VectorXd& q,
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, double h) {
  const Eigen::VectorXd f0 = f(q);
  Eigen::MatrixXd D(f0.size(), model.nv);
  Eigen::VectorXd q_plus(model.nq), q_minus(model.nq);
  for (int i = 0; i < model.nv; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, i);
    Integrate(model, q, e, h, q_plus);
    Integrate(model, q, e, -h, q_minus);
    D.col(i) = (f(q_plus) - f(q_minus)) / (2.0 * h);
  }
  return D;
}

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

Eigen::VectorXd RandomVelocity(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd v(model.nv);
  for (int i = 0; i < model.nv; ++i) v[i] = uniform(rng);
  return v;
}

}  // namespace wbp::testing
