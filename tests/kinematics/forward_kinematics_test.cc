// ForwardKinematics: body and frame poses, the world-frame spatial axes S_W (checked against
// finite differences of the body poses), quaternion normalisation and the fixed-base root.
#include <gtest/gtest.h>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

using testing::MakeFixedChain;
using testing::MakeFloatingTree;

// Rotation vector of R (|angle| < pi).
Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Checks, for every body b and every dof k, that the body's world twist produced by moving dof k
// alone equals S_W column k if k is an ancestor dof of b, and zero otherwise.
void CheckAxesAgainstFiniteDifferences(const Model& model, unsigned seed) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  KinematicsData data(model), plus(model), minus(model);
  ForwardKinematics(model, data, q);
  const double h = 1e-6;
  Eigen::VectorXd q_plus(model.nq), q_minus(model.nq);
  for (int k = 0; k < model.nv; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
    Integrate(model, q, e, h, q_plus);
    Integrate(model, q, e, -h, q_minus);
    ForwardKinematics(model, plus, q_plus);
    ForwardKinematics(model, minus, q_minus);
    for (int b = 0; b < model.num_bodies(); ++b) {
      const Eigen::Vector3d w =
          Log(plus.X_WB[b].linear() * minus.X_WB[b].linear().transpose()) / (2 * h);
      const Eigen::Vector3d p_dot =
          (plus.X_WB[b].translation() - minus.X_WB[b].translation()) / (2 * h);
      // Twist about the world origin: v_O = p_dot - w x p.
      Vector6d twist;
      twist << w, p_dot - w.cross(data.X_WB[b].translation());
      const bool moves = data.is_ancestor_or_self[b][data.dof_body[k]];
      const Vector6d expected = moves ? Vector6d(data.S_W.col(k)) : Vector6d::Zero();
      EXPECT_LT((twist - expected).cwiseAbs().maxCoeff(), 1e-7)
          << model.name << " body " << model.bodies[b].name << " dof " << k;
    }
  }
}

TEST(ForwardKinematics, AxesMatchFiniteDifferencesFloatingTree) {
  const Model model = MakeFloatingTree();
  for (unsigned seed : {1u, 2u, 3u}) CheckAxesAgainstFiniteDifferences(model, seed);
}

TEST(ForwardKinematics, AxesMatchFiniteDifferencesFixedChain) {
  const Model model = MakeFixedChain();
  for (unsigned seed : {4u, 5u}) CheckAxesAgainstFiniteDifferences(model, seed);
}

TEST(ForwardKinematics, BodyPosesComposeJointMotions) {
  const Model model = MakeFloatingTree();
  const Eigen::VectorXd q = RandomConfiguration(model, 7);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
  EXPECT_LT((data.X_WB[0].linear() - quat.toRotationMatrix()).norm(), 1e-14);
  EXPECT_LT((data.X_WB[0].translation() - q.head<3>()).norm(), 1e-14);
  for (int b = 1; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[b];
    Eigen::Isometry3d X_PB = body.X_PB0;
    if (body.joint_type == JointType::kRevolute) {
      X_PB.rotate(Eigen::AngleAxisd(q[body.idx_q], body.axis_B));
    } else {
      X_PB.translate(body.axis_B * q[body.idx_q]);
    }
    const Eigen::Isometry3d expected = data.X_WB[body.parent] * X_PB;
    EXPECT_LT((data.X_WB[b].matrix() - expected.matrix()).norm(), 1e-14) << body.name;
  }
  for (int f = 0; f < model.num_frames(); ++f) {
    const Frame& frame = model.frames[f];
    EXPECT_LT(
        (FramePose(model, data, f).matrix() - (data.X_WB[frame.body] * frame.X_BF).matrix()).norm(),
        1e-14)
        << frame.name;
  }
  // Body frames come first: frame b is body b.
  EXPECT_LT((FramePose(model, data, 3).matrix() - data.X_WB[3].matrix()).norm(), 1e-15);
}

TEST(ForwardKinematics, NormalisesTheBaseQuaternion) {
  const Model model = MakeFloatingTree();
  const Eigen::VectorXd q = RandomConfiguration(model, 11);
  Eigen::VectorXd q_scaled = q;
  q_scaled.segment<4>(3) *= 2.5;
  KinematicsData a(model), b(model);
  ForwardKinematics(model, a, q);
  ForwardKinematics(model, b, q_scaled);
  for (int f = 0; f < model.num_frames(); ++f) {
    EXPECT_LT((FramePose(model, a, f).matrix() - FramePose(model, b, f).matrix()).norm(), 1e-14);
  }
  EXPECT_LT((a.S_W - b.S_W).norm(), 1e-13);
  EXPECT_LT(
      (a.X_WB[0].linear().transpose() * a.X_WB[0].linear() - Eigen::Matrix3d::Identity()).norm(),
      1e-14);
}

TEST(ForwardKinematics, FixedRootStaysAtItsPlacement) {
  const Model model = MakeFixedChain();
  KinematicsData data(model);
  ForwardKinematics(model, data, RandomConfiguration(model, 3));
  EXPECT_LT((data.X_WB[0].matrix() - model.bodies[0].X_PB0.matrix()).norm(), 1e-15);
}

TEST(ForwardKinematics, RejectsWrongSizes) {
  const Model model = MakeFloatingTree();
  KinematicsData data(model);
  EXPECT_THROW(ForwardKinematics(model, data, Eigen::VectorXd::Zero(model.nq - 1)),
               std::invalid_argument);
  const Model other = MakeFixedChain();
  EXPECT_THROW(ForwardKinematics(other, data, Eigen::VectorXd::Zero(other.nq)),
               std::invalid_argument);
}

}  // namespace
}  // namespace wbp
