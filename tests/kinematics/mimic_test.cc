// Mimic joints (q_j = multiplier q_i + offset, no coordinate of their own) in every kinematics
// algorithm, on the small URDFs tests/model/data/mimic_gripper.urdf (two fingers, one mimicking
// the other with multiplier -1 and an offset) and mimic_chain.urdf (mimics in the middle of a
// chain, a prismatic mimicking a revolute, a mimic of a mimic):
// - equivalence: the kinematics of the mimic model equal those of the same URDF loaded with
//   independent mimic joints, evaluated at the expanded configuration q_full = E q + o; every
//   first derivative equals the expanded one times E, every Hessian is E^T H_full E;
// - finite differences on the manifold (q (+) delta) of every derivative of the mimic model at
//   random configurations.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"
#include "core/model/urdf_loader.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

const std::string kData = std::string(WBP_SOURCE_DIR) + "/tests/model/data/";

// The mimic model, the same URDF with independent joints, and the expansion between them.
struct MimicPair {
  Model mimic;
  Model full;
  Eigen::MatrixXd E;  // nv_full x nv: v_full = E v (and delta_full = E delta)

  Eigen::VectorXd Expand(const Eigen::VectorXd& q) const {
    Eigen::VectorXd q_full(full.nq);
    if (full.floating_base) q_full.head<7>() = q.head<7>();
    for (int b = 0; b < mimic.num_bodies(); ++b) {
      if (full.bodies[b].idx_q >= 0 && full.bodies[b].joint_type != JointType::kFloating) {
        q_full[full.bodies[b].idx_q] = mimic.JointPosition(b, q);
      }
    }
    return q_full;
  }
};

MimicPair Load(const std::string& file, bool floating_base) {
  MimicPair pair;
  UrdfLoadOptions options;
  options.floating_base = floating_base;
  std::vector<std::string> warnings;
  pair.mimic = LoadUrdfModel(kData + file, options, &warnings);
  options.independent_mimic_joints = true;
  pair.full = LoadUrdfModel(kData + file, options, &warnings);
  pair.E = Eigen::MatrixXd::Zero(pair.full.nv, pair.mimic.nv);
  if (floating_base) pair.E.topLeftCorner<6, 6>().setIdentity();
  for (int b = 0; b < pair.mimic.num_bodies(); ++b) {
    const Body& body = pair.mimic.bodies[b];
    const int row = pair.full.bodies[b].idx_v;
    if (row < 0 || body.joint_type == JointType::kFloating) continue;
    if (body.is_mimic()) {
      pair.E(row, pair.mimic.bodies[body.mimic_source].idx_v) = body.mimic_multiplier;
    } else {
      pair.E(row, body.idx_v) = 1.0;
    }
  }
  return pair;
}

std::vector<MimicPair> AllPairs() {
  std::vector<MimicPair> pairs;
  pairs.push_back(Load("mimic_gripper.urdf", true));
  pairs.push_back(Load("mimic_gripper.urdf", false));
  pairs.push_back(Load("mimic_chain.urdf", false));
  pairs.push_back(Load("mimic_chain.urdf", true));
  return pairs;
}

TEST(MimicModel, CoordinatesShrinkAndChainsCompose) {
  const MimicPair gripper = Load("mimic_gripper.urdf", true);
  EXPECT_EQ(gripper.mimic.nq, 7 + 2);
  EXPECT_EQ(gripper.mimic.nv, 6 + 2);
  EXPECT_EQ(gripper.full.nv, 6 + 3);
  ASSERT_TRUE(gripper.mimic.FindMimicJoint("right_finger_joint").has_value());
  EXPECT_FALSE(gripper.mimic.FindJoint("right_finger_joint").has_value());
  const Body& right = gripper.mimic.bodies[*gripper.mimic.FindMimicJoint("right_finger_joint")];
  EXPECT_EQ(right.idx_q, -1);
  EXPECT_EQ(right.idx_v, -1);
  EXPECT_EQ(gripper.mimic.bodies[right.mimic_source].joint_name, "left_finger_joint");
  EXPECT_EQ(right.mimic_multiplier, -1.0);
  EXPECT_EQ(right.mimic_offset, 0.1);

  const MimicPair chain = Load("mimic_chain.urdf", false);
  EXPECT_EQ(chain.mimic.nq, 2);  // j1, j4
  EXPECT_EQ(chain.mimic.mimic_bodies.size(), 3u);
  const Body& j5 = chain.mimic.bodies[*chain.mimic.FindMimicJoint("j5")];
  EXPECT_EQ(chain.mimic.bodies[j5.mimic_source].joint_name, "j1");  // j5 -> j2 -> j1
  EXPECT_DOUBLE_EQ(j5.mimic_multiplier, 1.0);                       // 2 * 0.5
  EXPECT_DOUBLE_EQ(j5.mimic_offset, 0.3);                           // 2 * 0.2 - 0.1
  const Body& j3 = chain.mimic.bodies[*chain.mimic.FindMimicJoint("j3")];
  EXPECT_EQ(j3.joint_type, JointType::kPrismatic);
  // Neutral and random configurations have the reduced size.
  EXPECT_EQ(chain.mimic.NeutralConfiguration().size(), 2);
  EXPECT_EQ(RandomConfiguration(chain.mimic, 3).size(), 2);
}

TEST(MimicEquivalence, FirstOrderEqualsTheExpandedModelTimesE) {
  for (const MimicPair& pair : AllPairs()) {
    const Model& model = pair.mimic;
    const Model& full = pair.full;
    for (unsigned seed : {1u, 7u, 42u}) {
      const Eigen::VectorXd q = RandomConfiguration(model, seed);
      const Eigen::VectorXd v = testing::RandomVelocity(model, seed + 100);
      const Eigen::VectorXd q_full = pair.Expand(q);
      const Eigen::VectorXd v_full = pair.E * v;
      KinematicsData data(model), data_full(full);
      ForwardKinematics(model, data, q);
      ForwardKinematics(full, data_full, q_full);
      const std::string where = model.name + (model.floating_base ? " floating" : " fixed") +
                                " seed " + std::to_string(seed);
      ASSERT_EQ(model.num_frames(), full.num_frames());
      for (int f = 0; f < model.num_frames(); ++f) {
        EXPECT_LT(
            (FramePose(model, data, f).matrix() - FramePose(full, data_full, f).matrix()).norm(),
            1e-14)
            << where << " frame " << model.frames[f].name;
        for (JacobianFrame axes : {JacobianFrame::kWorld, JacobianFrame::kLocal}) {
          Matrix6Xd J(6, model.nv), J_full(6, full.nv);
          FrameJacobian(model, data, f, axes, J);
          FrameJacobian(full, data_full, f, axes, J_full);
          EXPECT_LT(testing::RelativeError(J, J_full * pair.E), 1e-14) << where;
        }
        const Eigen::Vector3d p_FP(0.03, -0.02, 0.05);
        Eigen::Matrix3Xd Jp(3, model.nv), Jp_full(3, full.nv);
        PointJacobian(model, data, f, p_FP, Jp);
        PointJacobian(full, data_full, f, p_FP, Jp_full);
        EXPECT_LT(testing::RelativeError(Jp, Jp_full * pair.E), 1e-14) << where;
      }
      CenterOfMass(model, data);
      CenterOfMass(full, data_full);
      EXPECT_LT((data.p_WCm - data_full.p_WCm).norm(), 1e-14) << where;
      EXPECT_LT(testing::RelativeError(data.J_com, data_full.J_com * pair.E), 1e-14) << where;
      CentroidalMomentumDerivatives(model, data, v);
      CentroidalMomentumDerivatives(full, data_full, v_full);
      EXPECT_LT(testing::RelativeError(data.A, data_full.A * pair.E), 1e-13) << where;
      EXPECT_LT(testing::RelativeError(data.J_com, data_full.J_com * pair.E), 1e-14) << where;
      EXPECT_LT(testing::RelativeError(data.h, data_full.h), 1e-13) << where;
      EXPECT_LT(testing::RelativeError(data.dh_dq, data_full.dh_dq * pair.E), 1e-13) << where;
    }
  }
}

TEST(MimicEquivalence, HessiansAreTheExpandedOnesProjected) {
  for (const MimicPair& pair : AllPairs()) {
    const Model& model = pair.mimic;
    const Model& full = pair.full;
    const Eigen::MatrixXd& E = pair.E;
    for (unsigned seed : {3u, 11u}) {
      const Eigen::VectorXd q = RandomConfiguration(model, seed);
      const Eigen::VectorXd v = testing::RandomVelocity(model, seed + 50);
      KinematicsData data(model), data_full(full);
      ForwardKinematics(model, data, q);
      ForwardKinematics(full, data_full, pair.Expand(q));
      CentroidalMomentumDerivatives(model, data, v);
      CentroidalMomentumDerivatives(full, data_full, E * v);
      const std::string where = model.name + (model.floating_base ? " floating" : " fixed") +
                                " seed " + std::to_string(seed);
      const Eigen::Vector3d weights(0.7, -1.3, 0.4);
      Eigen::MatrixXd H(model.nv, model.nv), H_full(full.nv, full.nv);
      for (int f = 0; f < model.num_frames(); ++f) {
        PointPositionHessian(model, data, f, Eigen::Vector3d(0.02, 0.01, -0.03), weights, H);
        PointPositionHessian(full, data_full, f, Eigen::Vector3d(0.02, 0.01, -0.03), weights,
                             H_full);
        EXPECT_LT(testing::RelativeError(H, E.transpose() * H_full * E), 1e-13) << where;
        const Eigen::Vector3d u_F = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
        FrameVectorHessian(model, data, f, u_F, weights, H);
        FrameVectorHessian(full, data_full, f, u_F, weights, H_full);
        EXPECT_LT(testing::RelativeError(H, E.transpose() * H_full * E), 1e-13) << where;
      }
      CenterOfMassHessian(model, data, weights, H);
      CenterOfMassHessian(full, data_full, weights, H_full);
      EXPECT_LT(testing::RelativeError(H, E.transpose() * H_full * E), 1e-13) << where;
      Vector6d lambda;
      lambda << 0.3, -0.8, 1.1, 0.5, -0.2, 0.9;
      Eigen::MatrixXd H_qq(model.nv, model.nv), H_qv(model.nv, model.nv);
      Eigen::MatrixXd H_qq_full(full.nv, full.nv), H_qv_full(full.nv, full.nv);
      CentroidalMomentumHessians(model, data, lambda, H_qq, H_qv);
      CentroidalMomentumHessians(full, data_full, lambda, H_qq_full, H_qv_full);
      EXPECT_LT(testing::RelativeError(H_qq, E.transpose() * H_qq_full * E), 1e-12) << where;
      EXPECT_LT(testing::RelativeError(H_qv, E.transpose() * H_qv_full * E), 1e-12) << where;
    }
  }
}

// Second central difference of a scalar function in the tangent chart q (+) delta.
Eigen::MatrixXd SecondDifference(const Model& model, const Eigen::VectorXd& q,
                                 const std::function<double(const Eigen::VectorXd&)>& f,
                                 double h = 1e-4) {
  Eigen::MatrixXd H(model.nv, model.nv);
  Eigen::VectorXd x(model.nq);
  const auto at = [&](const Eigen::VectorXd& delta) {
    Integrate(model, q, delta, 1.0, x);
    return f(x);
  };
  for (int i = 0; i < model.nv; ++i) {
    for (int j = 0; j < model.nv; ++j) {
      const Eigen::VectorXd ei = Eigen::VectorXd::Unit(model.nv, i) * h;
      const Eigen::VectorXd ej = Eigen::VectorXd::Unit(model.nv, j) * h;
      H(i, j) = (at(ei + ej) - at(ei - ej) - at(-ei + ej) + at(-ei - ej)) / (4 * h * h);
    }
  }
  return H;
}

TEST(MimicFiniteDifferences, JacobiansAndMomentumDerivatives) {
  for (const MimicPair& pair : AllPairs()) {
    const Model& model = pair.mimic;
    for (unsigned seed : {5u, 9u}) {
      const Eigen::VectorXd q = RandomConfiguration(model, seed);
      const Eigen::VectorXd v = testing::RandomVelocity(model, seed + 10);
      KinematicsData data(model);
      ForwardKinematics(model, data, q);
      CentroidalMomentumDerivatives(model, data, v);
      const std::string where = model.name + (model.floating_base ? " floating" : " fixed");
      for (int f = 0; f < model.num_frames(); ++f) {
        // Linear part: the frame origin's velocity; angular part: dR_WF = [w] R_WF.
        const auto pose = [&](const Eigen::VectorXd& x) {
          KinematicsData d(model);
          ForwardKinematics(model, d, x);
          Eigen::VectorXd out(12);
          const Eigen::Isometry3d X_WF = FramePose(model, d, f);
          out << X_WF.translation(), X_WF.linear().reshaped();
          return out;
        };
        const Eigen::MatrixXd D = testing::TangentFiniteDifference(model, q, pose);
        Matrix6Xd J(6, model.nv);
        FrameJacobian(model, data, f, JacobianFrame::kWorld, J);
        Eigen::MatrixXd expected(12, model.nv);
        for (int i = 0; i < model.nv; ++i) {
          const Eigen::Vector3d w = J.col(i).head<3>();
          Eigen::Matrix3d w_cross;
          w_cross << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
          const Eigen::Matrix3d dR = w_cross * FramePose(model, data, f).linear();
          expected.col(i) << J.col(i).tail<3>(), dR.reshaped();
        }
        EXPECT_LT(testing::RelativeError(expected, D), 1e-8)
            << where << " " << model.frames[f].name;
      }
      const auto com = [&](const Eigen::VectorXd& x) {
        KinematicsData d(model);
        ForwardKinematics(model, d, x);
        CenterOfMass(model, d);
        return Eigen::VectorXd(d.p_WCm);
      };
      EXPECT_LT(testing::RelativeError(data.J_com, testing::TangentFiniteDifference(model, q, com)),
                1e-8)
          << where;
      const auto momentum = [&](const Eigen::VectorXd& x) {
        KinematicsData d(model);
        ForwardKinematics(model, d, x);
        CentroidalMomentumDerivatives(model, d, v);
        return Eigen::VectorXd(d.h);
      };
      EXPECT_LT(
          testing::RelativeError(data.dh_dq, testing::TangentFiniteDifference(model, q, momentum)),
          1e-7)
          << where;
      // h = A v, and A's columns are the momentum of unit rates (finite differences of CoM and
      // momentum along a motion q (+) v t).
      EXPECT_LT(testing::RelativeError(data.h, data.A * v), 1e-14) << where;
      const auto com_along_v = [&](const Eigen::VectorXd& t) {
        Eigen::VectorXd x(model.nq);
        Integrate(model, q, v, t[0], x);
        return com(x);
      };
      const double h = 1e-6;
      const Eigen::VectorXd rate = (com_along_v(Eigen::VectorXd::Constant(1, h)) -
                                    com_along_v(Eigen::VectorXd::Constant(1, -h))) /
                                   (2 * h);
      EXPECT_LT((data.h.head<3>() / model.total_mass - rate).norm(), 1e-8) << where;
    }
  }
}

TEST(MimicFiniteDifferences, SecondOrder) {
  for (const MimicPair& pair : AllPairs()) {
    const Model& model = pair.mimic;
    const Eigen::VectorXd q = RandomConfiguration(model, 21);
    const Eigen::VectorXd v = testing::RandomVelocity(model, 22);
    KinematicsData data(model);
    ForwardKinematics(model, data, q);
    CentroidalMomentumDerivatives(model, data, v);
    const std::string where = model.name + (model.floating_base ? " floating" : " fixed");
    const Eigen::Vector3d weights(0.6, -1.1, 0.8);
    Eigen::MatrixXd H(model.nv, model.nv);
    for (int f : {model.num_frames() - 1, model.num_frames() - 2}) {
      const Eigen::Vector3d p_FP(0.01, -0.02, 0.03);
      PointPositionHessian(model, data, f, p_FP, weights, H);
      const auto point = [&](const Eigen::VectorXd& x) {
        KinematicsData d(model);
        ForwardKinematics(model, d, x);
        return weights.dot(FramePose(model, d, f) * p_FP);
      };
      EXPECT_LT(testing::RelativeError(H, SecondDifference(model, q, point)), 1e-6)
          << where << " point on " << model.frames[f].name;
      const Eigen::Vector3d u_F = Eigen::Vector3d(-0.2, 0.6, 0.7).normalized();
      FrameVectorHessian(model, data, f, u_F, weights, H);
      const auto vector = [&](const Eigen::VectorXd& x) {
        KinematicsData d(model);
        ForwardKinematics(model, d, x);
        return weights.dot(FramePose(model, d, f).linear() * u_F);
      };
      EXPECT_LT(testing::RelativeError(H, SecondDifference(model, q, vector)), 1e-6)
          << where << " vector on " << model.frames[f].name;
    }
    CenterOfMassHessian(model, data, weights, H);
    const auto com = [&](const Eigen::VectorXd& x) {
      KinematicsData d(model);
      ForwardKinematics(model, d, x);
      CenterOfMass(model, d);
      return weights.dot(d.p_WCm);
    };
    EXPECT_LT(testing::RelativeError(H, SecondDifference(model, q, com)), 1e-6) << where;
    Vector6d lambda;
    lambda << -0.4, 0.9, 0.3, 1.2, -0.7, 0.5;
    Eigen::MatrixXd H_qq(model.nv, model.nv), H_qv(model.nv, model.nv);
    CentroidalMomentumHessians(model, data, lambda, H_qq, H_qv);
    const auto weighted_momentum = [&](const Eigen::VectorXd& x) {
      KinematicsData d(model);
      ForwardKinematics(model, d, x);
      CentroidalMomentumDerivatives(model, d, v);
      return lambda.dot(d.h);
    };
    EXPECT_LT(testing::RelativeError(H_qq, SecondDifference(model, q, weighted_momentum)), 1e-6)
        << where;
    // H_qv(k, i) = d/d delta_k of lambda . A_i: first differences of lambda^T A.
    const auto weighted_A = [&](const Eigen::VectorXd& x) {
      KinematicsData d(model);
      ForwardKinematics(model, d, x);
      CentroidalMomentumMatrix(model, d);
      return Eigen::VectorXd(d.A.transpose() * lambda);
    };
    EXPECT_LT(testing::RelativeError(
                  H_qv, testing::TangentFiniteDifference(model, q, weighted_A).transpose()),
              1e-7)
        << where;
  }
}

}  // namespace
}  // namespace wbp
