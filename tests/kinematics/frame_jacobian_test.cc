// FrameJacobian (world and local axes) and PointJacobian against central finite differences on
// the configuration manifold, at random configurations of both test models.
#include <gtest/gtest.h>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

using testing::RelativeError;
using testing::TangentFiniteDifference;

Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Finite-difference frame Jacobian: angular velocity from R(+) R(-)^T (world axes) or
// R(-)^T R(+) (local axes), and the derivative of the origin position.
Matrix6Xd FiniteDifferenceFrameJacobian(const Model& model, const Eigen::VectorXd& q, int f,
                                        JacobianFrame axes) {
  const double h = 1e-6;
  KinematicsData data(model), plus(model), minus(model);
  ForwardKinematics(model, data, q);
  const Eigen::Matrix3d R_FW = FramePose(model, data, f).linear().transpose();
  Matrix6Xd J(6, model.nv);
  Eigen::VectorXd q_plus(model.nq), q_minus(model.nq);
  for (int k = 0; k < model.nv; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
    Integrate(model, q, e, h, q_plus);
    Integrate(model, q, e, -h, q_minus);
    ForwardKinematics(model, plus, q_plus);
    ForwardKinematics(model, minus, q_minus);
    const Eigen::Matrix3d& Rp = FramePose(model, plus, f).linear();
    const Eigen::Matrix3d& Rm = FramePose(model, minus, f).linear();
    const Eigen::Vector3d v =
        (FramePose(model, plus, f).translation() - FramePose(model, minus, f).translation()) /
        (2 * h);
    if (axes == JacobianFrame::kWorld) {
      J.col(k) << Log(Rp * Rm.transpose()) / (2 * h), v;
    } else {
      J.col(k) << Log(Rm.transpose() * Rp) / (2 * h), R_FW * v;
    }
  }
  return J;
}

void CheckModel(const Model& model, unsigned seed) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  Matrix6Xd J(6, model.nv);
  for (int f = 0; f < model.num_frames(); ++f) {
    for (JacobianFrame axes : {JacobianFrame::kWorld, JacobianFrame::kLocal}) {
      FrameJacobian(model, data, f, axes, J);
      const Matrix6Xd J_fd = FiniteDifferenceFrameJacobian(model, q, f, axes);
      EXPECT_LT(RelativeError(J, J_fd), 1e-6) << model.name << " frame " << model.frames[f].name
                                              << " local " << (axes == JacobianFrame::kLocal);
    }
    const Eigen::Vector3d p_FP(0.07, -0.03, 0.11);
    Eigen::Matrix3Xd Jp(3, model.nv);
    PointJacobian(model, data, f, p_FP, Jp);
    const Eigen::MatrixXd Jp_fd = TangentFiniteDifference(model, q, [&](const Eigen::VectorXd& x) {
      KinematicsData d(model);
      ForwardKinematics(model, d, x);
      return Eigen::VectorXd(FramePose(model, d, f) * p_FP);
    });
    EXPECT_LT(RelativeError(Jp, Jp_fd), 1e-6) << model.name << " point on " << model.frames[f].name;
  }
}

TEST(FrameJacobian, MatchesFiniteDifferencesFloatingTree) {
  const Model model = testing::MakeFloatingTree();
  for (unsigned seed : {21u, 22u, 23u}) CheckModel(model, seed);
}

TEST(FrameJacobian, MatchesFiniteDifferencesFixedChain) {
  const Model model = testing::MakeFixedChain();
  for (unsigned seed : {24u, 25u}) CheckModel(model, seed);
}

TEST(FrameJacobian, LocalIsWorldRotatedIntoTheFrame) {
  const Model model = testing::MakeFloatingTree();
  KinematicsData data(model);
  ForwardKinematics(model, data, RandomConfiguration(model, 5));
  const int f = model.GetFrame("tool");
  Matrix6Xd J_world(6, model.nv), J_local(6, model.nv);
  FrameJacobian(model, data, f, JacobianFrame::kWorld, J_world);
  FrameJacobian(model, data, f, JacobianFrame::kLocal, J_local);
  const Eigen::Matrix3d R = FramePose(model, data, f).linear();
  EXPECT_LT((R * J_local.topRows<3>() - J_world.topRows<3>()).norm(), 1e-13);
  EXPECT_LT((R * J_local.bottomRows<3>() - J_world.bottomRows<3>()).norm(), 1e-13);
  // The point Jacobian of the frame origin is the linear part of the world frame Jacobian.
  Eigen::Matrix3Xd Jp(3, model.nv);
  PointJacobian(model, data, f, Eigen::Vector3d::Zero(), Jp);
  EXPECT_LT((Jp - J_world.bottomRows<3>()).norm(), 1e-14);
  // Columns of dofs that do not move the frame are zero (branch "a" does not move "tool").
  EXPECT_EQ(J_world.col(model.bodies[model.FindJoint("thigh_a_joint").value()].idx_v).norm(), 0.0);
}

TEST(FrameJacobian, RejectsBadArguments) {
  const Model model = testing::MakeFixedChain();
  KinematicsData data(model);
  ForwardKinematics(model, data, model.NeutralConfiguration());
  Matrix6Xd J(6, model.nv), J_bad(6, model.nv + 1);
  EXPECT_THROW(FrameJacobian(model, data, model.num_frames(), JacobianFrame::kWorld, J),
               std::invalid_argument);
  EXPECT_THROW(FrameJacobian(model, data, 0, JacobianFrame::kWorld, J_bad), std::invalid_argument);
}

}  // namespace
}  // namespace wbp
