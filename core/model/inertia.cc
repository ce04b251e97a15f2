#include "core/model/inertia.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace wbp {

BodyInertia TransformInertia(const BodyInertia& inertia_L, const Eigen::Isometry3d& X_BL) {
  BodyInertia inertia_B;
  inertia_B.mass = inertia_L.mass;
  inertia_B.p_BBcm = X_BL * inertia_L.p_BBcm;
  const Eigen::Matrix3d& R_BL = X_BL.linear();
  inertia_B.I_Bcm = R_BL * inertia_L.I_Bcm * R_BL.transpose();
  return inertia_B;
}

BodyInertia CombineInertias(const BodyInertia& a, const BodyInertia& b) {
  BodyInertia sum;
  sum.mass = a.mass + b.mass;
  if (sum.mass > 0.0) {
    sum.p_BBcm = (a.mass * a.p_BBcm + b.mass * b.p_BBcm) / sum.mass;
  }
  // Parallel-axis theorem: I_about_c = I_about_own_com + m (|d|^2 1 - d d^T), d = own_com - c.
  auto shifted = [&sum](const BodyInertia& part) {
    const Eigen::Vector3d d = part.p_BBcm - sum.p_BBcm;
    return Eigen::Matrix3d(part.I_Bcm + part.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                     d * d.transpose()));
  };
  sum.I_Bcm = shifted(a) + shifted(b);
  return sum;
}

Eigen::Vector3d PrincipalMoments(const Eigen::Matrix3d& I) {
  const Eigen::Matrix3d symmetric = 0.5 * (I + I.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetric, Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

InertiaProblem ClassifyRotationalInertia(const Eigen::Matrix3d& I, double round_off) {
  const Eigen::Vector3d moments = PrincipalMoments(I);  // ascending
  const double scale = moments.cwiseAbs().maxCoeff();
  if (!(scale > round_off) || scale == 0.0) return InertiaProblem::kNone;  // zero: massless link
  // Round-off in the eigen solver and in printed URDF values is far below 1e-6 relative.
  const double negative_tolerance = std::max(1e-6 * scale, round_off);
  const double zero_tolerance = std::max(1e-9 * scale, round_off);
  if (moments[0] < -negative_tolerance) return InertiaProblem::kNegativeEigenvalue;
  if (moments[0] <= zero_tolerance) return InertiaProblem::kZeroEigenvalue;
  if (moments[0] + moments[1] < moments[2] - zero_tolerance) {
    return InertiaProblem::kTriangleInequality;
  }
  return InertiaProblem::kNone;
}

}  // namespace wbp
