// CenterOfMass: the CoM against a direct mass-weighted sum, J_com against finite differences on
// the manifold, the welded root left out, and merged-body consistency (a body whose joint sits
// at 0 merged into its parent gives the same mass and CoM).
#include <gtest/gtest.h>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

using testing::RelativeError;
using testing::TangentFiniteDifference;

Eigen::Vector3d DirectCom(const Model& model, const KinematicsData& data, bool skip_root) {
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int b = skip_root ? 1 : 0; b < model.num_bodies(); ++b) {
    mass += model.bodies[b].inertia.mass;
    moment += model.bodies[b].inertia.mass * (data.X_WB[b] * model.bodies[b].inertia.p_BBcm);
  }
  return moment / mass;
}

void CheckModel(const Model& model, unsigned seed, bool skip_root) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  CenterOfMass(model, data);
  EXPECT_LT((data.p_WCm - DirectCom(model, data, skip_root)).norm(), 1e-14);
  const Eigen::MatrixXd J_fd = TangentFiniteDifference(model, q, [&](const Eigen::VectorXd& x) {
    KinematicsData d(model);
    ForwardKinematics(model, d, x);
    CenterOfMass(model, d);
    return Eigen::VectorXd(d.p_WCm);
  });
  EXPECT_LT(RelativeError(data.J_com, J_fd), 1e-6) << model.name << " seed " << seed;
}

TEST(CenterOfMass, FloatingTreeMatchesDirectSumAndFiniteDifferences) {
  const Model model = testing::MakeFloatingTree();
  for (unsigned seed : {31u, 32u, 33u}) CheckModel(model, seed, false);
}

TEST(CenterOfMass, FixedChainLeavesTheWeldedRootOut) {
  const Model model = testing::MakeFixedChain();
  EXPECT_DOUBLE_EQ(model.total_mass, 2.0 + 1.5 + 1.0 + 0.8 + 0.3);
  for (unsigned seed : {34u, 35u}) CheckModel(model, seed, true);
  KinematicsData data(model);
  ForwardKinematics(model, data, RandomConfiguration(model, 36));
  CenterOfMass(model, data);
  EXPECT_NEAR(data.subtree_mass[0], model.total_mass, 1e-14);
}

TEST(CenterOfMass, MergedBodyGivesTheSameMassAndCom) {
  // Merge "hand_b" (a leaf) into "arm_b" at hand joint angle 0, by hand, and compare.
  const Model model = testing::MakeFloatingTree();
  const int hand = model.FindJoint("hand_b_joint").value();
  const int arm = model.bodies[hand].parent;
  Model merged;
  merged.name = "merged";
  for (int b = 0; b < model.num_bodies(); ++b) {
    if (b != hand) merged.bodies.push_back(model.bodies[b]);
  }
  for (Body& body : merged.bodies) {
    if (body.parent > hand) --body.parent;
  }
  const BodyInertia& a = model.bodies[arm].inertia;
  const BodyInertia& c = model.bodies[hand].inertia;
  const Eigen::Isometry3d& X_AC = model.bodies[hand].X_PB0;
  const Eigen::Vector3d c_in_a = X_AC * c.p_BBcm;
  BodyInertia& m = merged.bodies[arm].inertia;
  m.mass = a.mass + c.mass;
  m.p_BBcm = (a.mass * a.p_BBcm + c.mass * c_in_a) / m.mass;
  const auto parallel_axis = [](double mass, const Eigen::Vector3d& d) {
    return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  m.I_Bcm = a.I_Bcm + parallel_axis(a.mass, a.p_BBcm - m.p_BBcm) +
            X_AC.linear() * c.I_Bcm * X_AC.linear().transpose() +
            parallel_axis(c.mass, c_in_a - m.p_BBcm);
  merged.Finalize();
  ASSERT_EQ(merged.nv, model.nv - 1);
  EXPECT_NEAR(merged.total_mass, model.total_mass, 1e-14);

  Eigen::VectorXd q = RandomConfiguration(model, 37);
  q[model.bodies[hand].idx_q] = 0.0;
  Eigen::VectorXd q_merged(merged.nq);
  q_merged << q.head(model.bodies[hand].idx_q), q.tail(model.nq - model.bodies[hand].idx_q - 1);
  KinematicsData data(model), data_merged(merged);
  ForwardKinematics(model, data, q);
  ForwardKinematics(merged, data_merged, q_merged);
  CenterOfMass(model, data);
  CenterOfMass(merged, data_merged);
  EXPECT_LT((data.p_WCm - data_merged.p_WCm).norm(), 1e-14);
  // J_com without the hand column equals the merged model's J_com.
  const int iv = model.bodies[hand].idx_v;
  Eigen::Matrix3Xd J(3, merged.nv);
  J << data.J_com.leftCols(iv), data.J_com.rightCols(model.nv - iv - 1);
  EXPECT_LT((J - data_merged.J_com).norm(), 1e-13);
  // The composite inertia agrees too: compare the centroidal momentum matrices.
  CentroidalMomentumMatrix(model, data);
  CentroidalMomentumMatrix(merged, data_merged);
  Matrix6Xd A(6, merged.nv);
  A << data.A.leftCols(iv), data.A.rightCols(model.nv - iv - 1);
  EXPECT_LT((A - data_merged.A).norm(), 1e-12);
}

}  // namespace
}  // namespace wbp
