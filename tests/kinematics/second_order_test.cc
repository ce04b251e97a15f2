// PointPositionHessian, FrameVectorHessian, CenterOfMassHessian and CentroidalMomentumHessians
// against second-order central differences, in the tangent chart q (+) delta, of a point's world
// position, a frame-fixed vector, the CoM and lambda . A(q) v, at random configurations.
#include "core/kinematics/second_order.h"

#include <gtest/gtest.h>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

Eigen::Vector3d PointAt(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& delta,
                        int f, const Eigen::Vector3d& p_FP) {
  Eigen::VectorXd x(model.nq);
  Integrate(model, q, delta, 1.0, x);
  KinematicsData data(model);
  ForwardKinematics(model, data, x);
  return FramePose(model, data, f) * p_FP;
}

void CheckModel(const Model& model, unsigned seed) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  const Eigen::Vector3d p_FP(0.04, -0.09, 0.05);
  const double h = 1e-4;
  for (int f : {model.num_frames() - 1, model.num_bodies() / 2}) {
    // Full 3 x nv x nv Hessian by finite differences.
    std::vector<Eigen::MatrixXd> H_fd(3, Eigen::MatrixXd(model.nv, model.nv));
    for (int i = 0; i < model.nv; ++i) {
      for (int j = 0; j < model.nv; ++j) {
        const Eigen::VectorXd ei = Eigen::VectorXd::Unit(model.nv, i) * h;
        const Eigen::VectorXd ej = Eigen::VectorXd::Unit(model.nv, j) * h;
        const Eigen::Vector3d d2 =
            (PointAt(model, q, ei + ej, f, p_FP) - PointAt(model, q, ei - ej, f, p_FP) -
             PointAt(model, q, -ei + ej, f, p_FP) + PointAt(model, q, -ei - ej, f, p_FP)) /
            (4 * h * h);
        for (int c = 0; c < 3; ++c) H_fd[c](i, j) = d2[c];
      }
    }
    Eigen::MatrixXd H(model.nv, model.nv);
    for (int c = 0; c < 3; ++c) {
      PointPositionHessian(model, data, f, p_FP, Eigen::Vector3d::Unit(c), H);
      EXPECT_LT(testing::RelativeError(H, H_fd[c]), 1e-6)
          << model.name << " frame " << model.frames[f].name << " coordinate " << c << "\n"
          << H << "\n---\n"
          << H_fd[c];
    }
    // Weights combine linearly.
    const Eigen::Vector3d weights(0.5, -2.0, 1.5);
    PointPositionHessian(model, data, f, p_FP, weights, H);
    const Eigen::MatrixXd expected = 0.5 * H_fd[0] - 2.0 * H_fd[1] + 1.5 * H_fd[2];
    EXPECT_LT(testing::RelativeError(H, expected), 1e-6);
  }
}

Eigen::Vector3d VectorAt(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& delta,
                         int f, const Eigen::Vector3d& u_F) {
  Eigen::VectorXd x(model.nq);
  Integrate(model, q, delta, 1.0, x);
  KinematicsData data(model);
  ForwardKinematics(model, data, x);
  return FramePose(model, data, f).linear() * u_F;
}

void CheckFrameVectorHessian(const Model& model, unsigned seed) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  const Eigen::Vector3d u_F = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const int f = model.num_frames() - 1;
  const double h = 1e-4;
  std::vector<Eigen::MatrixXd> H_fd(3, Eigen::MatrixXd(model.nv, model.nv));
  for (int i = 0; i < model.nv; ++i) {
    for (int j = 0; j < model.nv; ++j) {
      const Eigen::VectorXd ei = Eigen::VectorXd::Unit(model.nv, i) * h;
      const Eigen::VectorXd ej = Eigen::VectorXd::Unit(model.nv, j) * h;
      const Eigen::Vector3d d2 =
          (VectorAt(model, q, ei + ej, f, u_F) - VectorAt(model, q, ei - ej, f, u_F) -
           VectorAt(model, q, -ei + ej, f, u_F) + VectorAt(model, q, -ei - ej, f, u_F)) /
          (4 * h * h);
      for (int c = 0; c < 3; ++c) H_fd[c](i, j) = d2[c];
    }
  }
  Eigen::MatrixXd H(model.nv, model.nv);
  for (int c = 0; c < 3; ++c) {
    FrameVectorHessian(model, data, f, u_F, Eigen::Vector3d::Unit(c), H);
    EXPECT_LT(testing::RelativeError(H, H_fd[c]), 1e-6)
        << model.name << " vector coordinate " << c << "\n"
        << H << "\n---\n"
        << H_fd[c];
  }
}

TEST(FrameVectorHessian, FloatingTree) {
  const Model model = testing::MakeFloatingTree();
  for (unsigned seed : {73u, 74u}) CheckFrameVectorHessian(model, seed);
}

TEST(FrameVectorHessian, FixedChain) {
  const Model model = testing::MakeFixedChain();
  for (unsigned seed : {75u, 76u}) CheckFrameVectorHessian(model, seed);
}

Eigen::Vector3d ComAt(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& delta) {
  Eigen::VectorXd x(model.nq);
  Integrate(model, q, delta, 1.0, x);
  KinematicsData data(model);
  ForwardKinematics(model, data, x);
  CenterOfMass(model, data);
  return data.p_WCm;
}

void CheckComHessian(const Model& model, unsigned seed) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  CenterOfMass(model, data);
  const double h = 1e-4;
  std::vector<Eigen::MatrixXd> H_fd(3, Eigen::MatrixXd(model.nv, model.nv));
  for (int i = 0; i < model.nv; ++i) {
    for (int j = 0; j < model.nv; ++j) {
      const Eigen::VectorXd ei = Eigen::VectorXd::Unit(model.nv, i) * h;
      const Eigen::VectorXd ej = Eigen::VectorXd::Unit(model.nv, j) * h;
      const Eigen::Vector3d d2 = (ComAt(model, q, ei + ej) - ComAt(model, q, ei - ej) -
                                  ComAt(model, q, -ei + ej) + ComAt(model, q, -ei - ej)) /
                                 (4 * h * h);
      for (int c = 0; c < 3; ++c) H_fd[c](i, j) = d2[c];
    }
  }
  Eigen::MatrixXd H(model.nv, model.nv);
  for (int c = 0; c < 3; ++c) {
    CenterOfMassHessian(model, data, Eigen::Vector3d::Unit(c), H);
    EXPECT_LT(testing::RelativeError(H, H_fd[c]), 1e-6)
        << model.name << " CoM coordinate " << c << "\n"
        << H << "\n---\n"
        << H_fd[c];
  }
}

TEST(CenterOfMassHessian, FloatingTree) {
  const Model model = testing::MakeFloatingTree();
  for (unsigned seed : {65u, 66u}) CheckComHessian(model, seed);
}

TEST(CenterOfMassHessian, FixedChain) {
  const Model model = testing::MakeFixedChain();
  for (unsigned seed : {67u, 68u}) CheckComHessian(model, seed);
}

double WeightedMomentumAt(const Model& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& delta, const Eigen::VectorXd& v,
                          const Vector6d& weights) {
  Eigen::VectorXd x(model.nq);
  Integrate(model, q, delta, 1.0, x);
  KinematicsData data(model);
  ForwardKinematics(model, data, x);
  CentroidalMomentumMatrix(model, data);
  return weights.dot(data.A * v);
}

void CheckMomentumHessians(const Model& model, unsigned seed) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  const Eigen::VectorXd v = testing::RandomVelocity(model, seed + 7);
  Vector6d weights;
  weights << 0.7, -1.2, 0.4, 1.5, 0.3, -0.8;
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  CentroidalMomentumDerivatives(model, data, v);
  Eigen::MatrixXd H_qq(model.nv, model.nv), H_qv(model.nv, model.nv);
  CentroidalMomentumHessians(model, data, weights, H_qq, H_qv);
  const double h = 1e-4;
  Eigen::MatrixXd H_fd(model.nv, model.nv);
  for (int i = 0; i < model.nv; ++i) {
    for (int j = 0; j < model.nv; ++j) {
      const Eigen::VectorXd ei = Eigen::VectorXd::Unit(model.nv, i) * h;
      const Eigen::VectorXd ej = Eigen::VectorXd::Unit(model.nv, j) * h;
      H_fd(i, j) = (WeightedMomentumAt(model, q, ei + ej, v, weights) -
                    WeightedMomentumAt(model, q, ei - ej, v, weights) -
                    WeightedMomentumAt(model, q, -ei + ej, v, weights) +
                    WeightedMomentumAt(model, q, -ei - ej, v, weights)) /
                   (4 * h * h);
    }
  }
  EXPECT_LT(testing::RelativeError(H_qq, H_fd), 1e-6) << model.name << "\n"
                                                      << H_qq << "\n---\n"
                                                      << H_fd;
  EXPECT_LT((H_qq - H_qq.transpose()).cwiseAbs().maxCoeff(), 1e-10);
  // Mixed block: column k of the finite difference of A(q (+) delta)^T lambda is row k of H_qv.
  const Eigen::MatrixXd D =
      testing::TangentFiniteDifference(model, q, [&](const Eigen::VectorXd& x) {
        KinematicsData d(model);
        ForwardKinematics(model, d, x);
        CentroidalMomentumMatrix(model, d);
        return Eigen::VectorXd(d.A.transpose() * weights);
      });
  EXPECT_LT(testing::RelativeError(H_qv, D.transpose()), 1e-6) << model.name << "\n"
                                                               << H_qv << "\n---\n"
                                                               << D.transpose();
  // Consistency with first order: H_qv v = d(lambda . h)/d delta = lambda^T dh/dq.
  EXPECT_LT((H_qv * v - data.dh_dq.transpose() * weights).norm(), 1e-12);
}

TEST(CentroidalMomentumHessians, FloatingTree) {
  const Model model = testing::MakeFloatingTree();
  for (unsigned seed : {69u, 70u}) CheckMomentumHessians(model, seed);
}

TEST(CentroidalMomentumHessians, FixedChain) {
  const Model model = testing::MakeFixedChain();
  for (unsigned seed : {71u, 72u}) CheckMomentumHessians(model, seed);
}

TEST(PointPositionHessian, FloatingTree) {
  const Model model = testing::MakeFloatingTree();
  for (unsigned seed : {61u, 62u}) CheckModel(model, seed);
}

TEST(PointPositionHessian, FixedChain) {
  const Model model = testing::MakeFixedChain();
  for (unsigned seed : {63u, 64u}) CheckModel(model, seed);
}

}  // namespace
}  // namespace wbp
