// Inertia transformation, combination (parallel-axis theorem) and classification.
#include <gtest/gtest.h>

#include "core/model/inertia.h"

namespace wbp {
namespace {

TEST(Inertia, TransformRotatesAndMovesTheCom) {
  BodyInertia inertia;
  inertia.mass = 2.0;
  inertia.p_BBcm = Eigen::Vector3d(1, 0, 0);
  inertia.I_Bcm = Eigen::Vector3d(1, 2, 3).asDiagonal();
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  X_BL.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_BL.translation() = Eigen::Vector3d(0, 0, 1);
  const BodyInertia moved = TransformInertia(inertia, X_BL);
  EXPECT_EQ(moved.mass, 2.0);
  EXPECT_TRUE(moved.p_BBcm.isApprox(Eigen::Vector3d(0, 1, 1), 1e-15));
  EXPECT_TRUE(moved.I_Bcm.isApprox(Eigen::Matrix3d(Eigen::Vector3d(2, 1, 3).asDiagonal()), 1e-15));
}

TEST(Inertia, CombineTwoPointMasses) {
  // Two 1 kg points at x = +-1: CoM 0, I = diag(0, 2, 2).
  BodyInertia a, b;
  a.mass = b.mass = 1.0;
  a.p_BBcm = Eigen::Vector3d(1, 0, 0);
  b.p_BBcm = Eigen::Vector3d(-1, 0, 0);
  const BodyInertia sum = CombineInertias(a, b);
  EXPECT_EQ(sum.mass, 2.0);
  EXPECT_TRUE(sum.p_BBcm.isZero(1e-15));
  EXPECT_TRUE(sum.I_Bcm.isApprox(Eigen::Matrix3d(Eigen::Vector3d(0, 2, 2).asDiagonal()), 1e-15));
}

TEST(Inertia, CombineIsTheSameAboutAnyPoint) {
  // The inertia about the world origin of the union equals the sum of the parts' inertias
  // about the origin.
  BodyInertia a, b;
  a.mass = 1.5;
  a.p_BBcm = Eigen::Vector3d(0.3, -0.2, 0.1);
  a.I_Bcm << 0.2, 0.01, 0.0, 0.01, 0.3, 0.02, 0.0, 0.02, 0.4;
  b.mass = 0.7;
  b.p_BBcm = Eigen::Vector3d(-0.1, 0.5, 0.2);
  b.I_Bcm << 0.05, 0.0, 0.01, 0.0, 0.06, 0.0, 0.01, 0.0, 0.07;
  auto about_origin = [](const BodyInertia& x) {
    const Eigen::Vector3d& c = x.p_BBcm;
    return Eigen::Matrix3d(
        x.I_Bcm + x.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose()));
  };
  const BodyInertia sum = CombineInertias(a, b);
  EXPECT_TRUE(about_origin(sum).isApprox(about_origin(a) + about_origin(b), 1e-14));
  EXPECT_TRUE(sum.p_BBcm.isApprox((1.5 * a.p_BBcm + 0.7 * b.p_BBcm) / 2.2, 1e-15));
}

TEST(Inertia, CombineMasslessParts) {
  BodyInertia a, b;
  a.I_Bcm = Eigen::Matrix3d::Identity();
  const BodyInertia sum = CombineInertias(a, b);
  EXPECT_EQ(sum.mass, 0.0);
  EXPECT_TRUE(sum.p_BBcm.isZero());
  EXPECT_TRUE(sum.I_Bcm.isApprox(Eigen::Matrix3d::Identity()));
}

TEST(Inertia, Classify) {
  EXPECT_EQ(ClassifyRotationalInertia(Eigen::Vector3d(1, 1, 1).asDiagonal()),
            InertiaProblem::kNone);
  EXPECT_EQ(ClassifyRotationalInertia(Eigen::Matrix3d::Zero()), InertiaProblem::kNone);
  EXPECT_EQ(ClassifyRotationalInertia(Eigen::Vector3d(1, 1, -0.1).asDiagonal()),
            InertiaProblem::kNegativeEigenvalue);
  EXPECT_EQ(ClassifyRotationalInertia(Eigen::Vector3d(0, 1, 1).asDiagonal()),
            InertiaProblem::kZeroEigenvalue);
  EXPECT_EQ(ClassifyRotationalInertia(Eigen::Vector3d(0.1, 0.1, 1).asDiagonal()),
            InertiaProblem::kTriangleInequality);
  // HyQ's placeholder: every entry 1e-6 -> eigenvalues 0, 0, 3e-6.
  EXPECT_EQ(ClassifyRotationalInertia(Eigen::Matrix3d::Constant(1e-6)),
            InertiaProblem::kZeroEigenvalue);
  // A rod: (0, 1, 1) is on the boundary (1 + 0 >= 1) but singular.
  const Eigen::Vector3d moments = PrincipalMoments(Eigen::Vector3d(3, 1, 2).asDiagonal());
  EXPECT_TRUE(moments.isApprox(Eigen::Vector3d(1, 2, 3)));
}

}  // namespace
}  // namespace wbp
