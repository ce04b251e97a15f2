// Configuration operations: Integrate/Difference consistency, their tangent Jacobians and the
// tangent map G against central finite differences, and RandomConfiguration's ranges.
#include "core/kinematics/configuration.h"

#include <gtest/gtest.h>

#include "core/kinematics/kinematics.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

using testing::RandomVelocity;
using testing::RelativeError;
using testing::TangentFiniteDifference;

class ConfigurationTest : public ::testing::TestWithParam<int> {
 protected:
  Model model_ = GetParam() == 0 ? testing::MakeFloatingTree() : testing::MakeFixedChain();
};

TEST_P(ConfigurationTest, DifferenceInvertsIntegrate) {
  for (unsigned seed : {71u, 72u, 73u}) {
    const Eigen::VectorXd q = RandomConfiguration(model_, seed);
    const Eigen::VectorXd v = RandomVelocity(model_, seed + 1);
    Eigen::VectorXd q1(model_.nq), d(model_.nv), q2(model_.nq);
    Integrate(model_, q, v, 0.7, q1);
    Difference(model_, q, q1, d);
    EXPECT_LT((d - 0.7 * v).norm(), 1e-13);
    Integrate(model_, q, d, 1.0, q2);
    EXPECT_LT((q2 - q1).norm(), 1e-13);
    // In place: q_out may alias q.
    Eigen::VectorXd q_alias = q;
    Integrate(model_, q_alias, v, 0.7, q_alias);
    EXPECT_LT((q_alias - q1).norm(), 1e-15);
    if (model_.floating_base) {
      EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-15);
    }
  }
}

TEST_P(ConfigurationTest, IntegrateMovesTheBaseInItsOwnFrame) {
  if (!model_.floating_base) GTEST_SKIP() << "fixed-base model has no base coordinates";
  const Eigen::VectorXd q = RandomConfiguration(model_, 74);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model_.nv);
  v.segment<3>(3) << 0.1, -0.2, 0.3;
  Eigen::VectorXd q1(model_.nq);
  Integrate(model_, q, v, 2.0, q1);
  const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
  EXPECT_LT((q1.head<3>() - q.head<3>() - quat.toRotationMatrix() * v.segment<3>(3) * 2.0).norm(),
            1e-15);
  EXPECT_LT((q1.segment<4>(3) - q.segment<4>(3)).norm(), 1e-15);
}

TEST_P(ConfigurationTest, IntegrateJacobiansMatchFiniteDifferences) {
  for (unsigned seed : {75u, 76u}) {
    const Eigen::VectorXd q = RandomConfiguration(model_, seed);
    const Eigen::VectorXd v = RandomVelocity(model_, seed + 1) * 2.0;
    const double dt = 0.3;
    Eigen::MatrixXd J_q(model_.nv, model_.nv), J_v(model_.nv, model_.nv);
    IntegrateJacobians(model_, q, v, dt, J_q, J_v);
    Eigen::VectorXd q_next(model_.nq);
    Integrate(model_, q, v, dt, q_next);
    // Tangent of the result measured at q_next with Difference.
    const auto tangent_of = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& vel) {
      Eigen::VectorXd out(model_.nq), d(model_.nv);
      Integrate(model_, x, vel, dt, out);
      Difference(model_, q_next, out, d);
      return d;
    };
    const Eigen::MatrixXd J_q_fd = TangentFiniteDifference(
        model_, q, [&](const Eigen::VectorXd& x) { return tangent_of(x, v); });
    EXPECT_LT(RelativeError(J_q, J_q_fd), 1e-6);
    Eigen::MatrixXd J_v_fd(model_.nv, model_.nv);
    const double h = 1e-6;
    for (int i = 0; i < model_.nv; ++i) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model_.nv, i) * h;
      J_v_fd.col(i) = (tangent_of(q, v + e) - tangent_of(q, v - e)) / (2 * h);
    }
    EXPECT_LT(RelativeError(J_v, J_v_fd), 1e-6);
  }
}

TEST_P(ConfigurationTest, DifferenceJacobiansMatchFiniteDifferences) {
  for (unsigned seed : {77u, 78u}) {
    const Eigen::VectorXd q0 = RandomConfiguration(model_, seed);
    Eigen::VectorXd q1(model_.nq);
    Integrate(model_, q0, RandomVelocity(model_, seed + 1), 1.5, q1);
    Eigen::MatrixXd J_q0(model_.nv, model_.nv), J_q1(model_.nv, model_.nv);
    DifferenceJacobians(model_, q0, q1, J_q0, J_q1);
    const auto diff = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      Eigen::VectorXd d(model_.nv);
      Difference(model_, a, b, d);
      return d;
    };
    const Eigen::MatrixXd J_q0_fd =
        TangentFiniteDifference(model_, q0, [&](const Eigen::VectorXd& x) { return diff(x, q1); });
    const Eigen::MatrixXd J_q1_fd =
        TangentFiniteDifference(model_, q1, [&](const Eigen::VectorXd& x) { return diff(q0, x); });
    EXPECT_LT(RelativeError(J_q0, J_q0_fd), 1e-6);
    EXPECT_LT(RelativeError(J_q1, J_q1_fd), 1e-6);
  }
}

TEST_P(ConfigurationTest, TangentMapMatchesRawFiniteDifferences) {
  Eigen::VectorXd q = RandomConfiguration(model_, 79);
  if (model_.floating_base) q.segment<4>(3) *= 1.7;  // G must handle |q| != 1
  Eigen::MatrixXd G(model_.nv, model_.nq);
  ConfigurationTangentMap(model_, q, G);
  // delta = G dq: the tangent that Difference measures for a raw change dq.
  const double h = 1e-6;
  Eigen::MatrixXd G_fd(model_.nv, model_.nq);
  Eigen::VectorXd d_plus(model_.nv), d_minus(model_.nv);
  for (int j = 0; j < model_.nq; ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model_.nq, j) * h;
    Difference(model_, q, q + e, d_plus);
    Difference(model_, q, q - e, d_minus);
    G_fd.col(j) = (d_plus - d_minus) / (2 * h);
  }
  EXPECT_LT(RelativeError(G, G_fd), 1e-6);
  // Chain rule: the raw derivative of a point position is PointJacobian * G.
  KinematicsData data(model_);
  ForwardKinematics(model_, data, q);
  const int f = model_.num_frames() - 1;
  const Eigen::Vector3d p_FP(0.1, 0.2, -0.1);
  Eigen::Matrix3Xd J(3, model_.nv);
  PointJacobian(model_, data, f, p_FP, J);
  Eigen::MatrixXd raw_fd(3, model_.nq);
  KinematicsData plus(model_), minus(model_);
  for (int j = 0; j < model_.nq; ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model_.nq, j) * h;
    ForwardKinematics(model_, plus, q + e);
    ForwardKinematics(model_, minus, q - e);
    raw_fd.col(j) =
        (FramePose(model_, plus, f) * p_FP - FramePose(model_, minus, f) * p_FP) / (2 * h);
  }
  EXPECT_LT(RelativeError(J * G, raw_fd), 1e-6);
}

TEST_P(ConfigurationTest, RandomConfigurationRespectsLimits) {
  const Eigen::VectorXd a = RandomConfiguration(model_, 80);
  EXPECT_EQ((a - RandomConfiguration(model_, 80)).norm(), 0.0);
  EXPECT_GT((a - RandomConfiguration(model_, 81)).norm(), 0.0);
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Eigen::VectorXd q = RandomConfiguration(model_, seed);
    for (const Body& body : model_.bodies) {
      if (body.joint_type == JointType::kRevolute || body.joint_type == JointType::kPrismatic) {
        EXPECT_GE(q[body.idx_q], body.limits.lower);
        EXPECT_LE(q[body.idx_q], body.limits.upper);
      } else if (body.joint_type == JointType::kFloating) {
        EXPECT_NEAR(q.segment<4>(body.idx_q + 3).norm(), 1.0, 1e-14);
        EXPECT_LE(q.segment<3>(body.idx_q).cwiseAbs().maxCoeff(), 1.0);
      }
    }
  }
}

TEST_P(ConfigurationTest, RejectsWrongSizes) {
  const Eigen::VectorXd q = model_.NeutralConfiguration();
  Eigen::VectorXd out(model_.nq);
  EXPECT_THROW(Integrate(model_, q, Eigen::VectorXd::Zero(model_.nv + 1), 1.0, out),
               std::invalid_argument);
  Eigen::MatrixXd G(model_.nv, model_.nv + 3);
  EXPECT_THROW(ConfigurationTangentMap(model_, q, G), std::invalid_argument);
}

std::string ModelName(const ::testing::TestParamInfo<int>& param) {
  return param.param == 0 ? "FloatingTree" : "FixedChain";
}

INSTANTIATE_TEST_SUITE_P(Models, ConfigurationTest, ::testing::Values(0, 1), ModelName);

}  // namespace
}  // namespace wbp
