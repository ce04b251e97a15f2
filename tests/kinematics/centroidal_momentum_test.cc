// CentroidalMomentumMatrix and CentroidalMomentumDerivatives: A against a body-by-body sum of
// momenta, the identities A_linear v = M J_com v and (pure base rotation) L = I_C w, and the
// analytic dh/dq against finite differences of A(q) v on the manifold.
#include <gtest/gtest.h>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

using testing::RandomVelocity;
using testing::RelativeError;
using testing::TangentFiniteDifference;

// h = [sum m_b v_cm_b; sum (I_b w_b + (c_b - c) x m_b v_cm_b)] from frame Jacobians of each body.
Vector6d DirectMomentum(const Model& model, KinematicsData& data, const Eigen::VectorXd& v) {
  CenterOfMass(model, data);
  Vector6d h = Vector6d::Zero();
  Matrix6Xd J(6, model.nv);
  Eigen::Matrix3Xd Jp(3, model.nv);
  const bool welded = model.bodies[0].joint_type == JointType::kFixed;
  for (int b = welded ? 1 : 0; b < model.num_bodies(); ++b) {
    const BodyInertia& inertia = model.bodies[b].inertia;
    FrameJacobian(model, data, b, JacobianFrame::kWorld, J);
    PointJacobian(model, data, b, inertia.p_BBcm, Jp);
    const Eigen::Vector3d w = J.topRows<3>() * v;
    const Eigen::Vector3d linear = inertia.mass * (Jp * v);
    const Eigen::Matrix3d& R = data.X_WB[b].linear();
    const Eigen::Vector3d c_b = data.X_WB[b] * inertia.p_BBcm;
    h.head<3>() += linear;
    h.tail<3>() += R * inertia.I_Bcm * R.transpose() * w + (c_b - data.p_WCm).cross(linear);
  }
  return h;
}

void CheckModel(const Model& model, unsigned seed) {
  const Eigen::VectorXd q = RandomConfiguration(model, seed);
  const Eigen::VectorXd v = RandomVelocity(model, seed + 100);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  CentroidalMomentumDerivatives(model, data, v);
  KinematicsData direct(model);
  ForwardKinematics(model, direct, q);
  const Vector6d h_direct = DirectMomentum(model, direct, v);
  EXPECT_LT((data.h - h_direct).norm(), 1e-12 * std::max(1.0, h_direct.norm())) << model.name;
  EXPECT_LT((data.A * v - data.h).norm(), 1e-13);
  // Linear momentum = total mass times CoM velocity, and the CoM Jacobian agrees with
  // CenterOfMass's.
  EXPECT_LT((data.A.topRows<3>() * v - model.total_mass * data.J_com * v).norm(), 1e-12);
  const Eigen::Matrix3Xd J_com = data.J_com;
  CenterOfMass(model, direct);
  EXPECT_LT((J_com - direct.J_com).norm(), 1e-13);
  // dh/dq on the manifold.
  const Eigen::MatrixXd dh_fd = TangentFiniteDifference(model, q, [&](const Eigen::VectorXd& x) {
    KinematicsData d(model);
    ForwardKinematics(model, d, x);
    CentroidalMomentumMatrix(model, d);
    return Eigen::VectorXd(d.A * v);
  });
  EXPECT_LT(RelativeError(data.dh_dq, dh_fd), 1e-6) << model.name << " seed " << seed;
  // A's linear rows are M d(com)/dq: check them against finite differences of the CoM too.
  const Eigen::MatrixXd com_fd = TangentFiniteDifference(model, q, [&](const Eigen::VectorXd& x) {
    KinematicsData d(model);
    ForwardKinematics(model, d, x);
    CenterOfMass(model, d);
    return Eigen::VectorXd(d.p_WCm);
  });
  EXPECT_LT(RelativeError(data.A.topRows<3>() / model.total_mass, com_fd), 1e-6);
}

TEST(CentroidalMomentum, FloatingTree) {
  const Model model = testing::MakeFloatingTree();
  for (unsigned seed : {41u, 42u, 43u, 44u}) CheckModel(model, seed);
}

TEST(CentroidalMomentum, FixedChain) {
  const Model model = testing::MakeFixedChain();
  for (unsigned seed : {45u, 46u}) CheckModel(model, seed);
}

TEST(CentroidalMomentum, PureBaseRotationGivesCompositeInertiaTimesOmega) {
  const Model model = testing::MakeFloatingTree();
  const Eigen::VectorXd q = RandomConfiguration(model, 47);
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  CentroidalMomentumMatrix(model, data);
  // Composite rotational inertia about the CoM, world axes, summed body by body.
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const BodyInertia& inertia = model.bodies[b].inertia;
    const Eigen::Matrix3d& R = data.X_WB[b].linear();
    const Eigen::Vector3d d = data.X_WB[b] * inertia.p_BBcm - data.p_WCm;
    I_C += R * inertia.I_Bcm * R.transpose() +
           inertia.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  const Eigen::Vector3d w_B(0.3, -0.7, 1.1);
  // Rotate about the CoM: w_B with the base origin moving as v_B = w_B x (R^T (p_B - c)).
  const Eigen::Matrix3d& R_WB = data.X_WB[0].linear();
  const Eigen::Vector3d r_B = R_WB.transpose() * (data.X_WB[0].translation() - data.p_WCm);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  v.head<3>() = w_B;
  v.segment<3>(3) = w_B.cross(r_B);
  const Vector6d h = data.A * v;
  EXPECT_LT(h.head<3>().norm(), 1e-12);
  EXPECT_LT((h.tail<3>() - I_C * R_WB * w_B).norm(), 1e-12);
  // With v_B = 0 the linear momentum is M w x (c - p_B) and the angular part is unchanged.
  v.segment<3>(3).setZero();
  const Vector6d h2 = data.A * v;
  EXPECT_LT((h2.tail<3>() - I_C * R_WB * w_B).norm(), 1e-12);
  EXPECT_LT((h2.head<3>() - model.total_mass * (R_WB * w_B).cross(-R_WB * r_B)).norm(), 1e-12);
}

TEST(CentroidalMomentum, CompositeInertiaIsTheSumOfBodyInertiasAboutTheOrigin) {
  const Model model = testing::MakeFloatingTree();
  KinematicsData data(model);
  ForwardKinematics(model, data, RandomConfiguration(model, 48));
  CentroidalMomentumMatrix(model, data);
  // 6 x 6 form of each body: [I_c + m [c]x^T [c]x, m [c]x; -m [c]x, m 1], summed over the tree.
  Eigen::Matrix<double, 6, 6> total = Eigen::Matrix<double, 6, 6>::Zero();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const BodyInertia& inertia = model.bodies[b].inertia;
    const Eigen::Matrix3d& R = data.X_WB[b].linear();
    const Eigen::Vector3d c = data.X_WB[b] * inertia.p_BBcm;
    Eigen::Matrix3d cx;
    cx << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
    Eigen::Matrix<double, 6, 6> I;
    I << R * inertia.I_Bcm * R.transpose() + inertia.mass * cx.transpose() * cx, inertia.mass * cx,
        -inertia.mass * cx, inertia.mass * Eigen::Matrix3d::Identity();
    EXPECT_LT((data.body_inertia_W[b].Matrix() - I).norm(), 1e-13) << model.bodies[b].name;
    total += I;
  }
  EXPECT_LT((data.subtree_inertia_W[0].Matrix() - total).norm(), 1e-12);
  const Vector6d twist = (Vector6d() << 0.3, -0.2, 0.5, 1.0, -0.4, 0.2).finished();
  EXPECT_LT((data.subtree_inertia_W[0].Momentum(twist) - total * twist).norm(), 1e-12);
}

TEST(CentroidalMomentum, RejectsWrongVelocitySize) {
  const Model model = testing::MakeFixedChain();
  KinematicsData data(model);
  ForwardKinematics(model, data, model.NeutralConfiguration());
  EXPECT_THROW(CentroidalMomentumDerivatives(model, data, Eigen::VectorXd::Zero(model.nv + 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace wbp
