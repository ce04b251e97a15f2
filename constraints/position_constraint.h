#pragma once
/// @file
/// `position`: points fixed on a frame lie in an axis-aligned box, in world or in another frame.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// Points P_i fixed on frame F at p_FP_i (m) satisfy lower <= p_RP_i <= upper (m, per axis;
/// +-inf for free), where p_RP = R_WR^T (p_WP - p_WR) is the point in frame R (`relative_to`,
/// -1 = world). Rows: 3 per point, named "<name>.p_<R>[x]" ("<name>.p<i>.p_<R>[x]" for
/// several points). Jacobian: J = R_WR^T (J_WP - J_vWR + [p_WP - p_WR]x J_wWR), with J_WP the
/// point Jacobian of P and [J_wWR; J_vWR] the world frame Jacobian of R. Hessian: the rows
/// r_a . (p_WP - p_WR) in the inputs P_i, R's origin and R's axes r_a (KinematicInput).
class PositionConstraint : public PostureConstraint {
 public:
  PositionConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                     std::vector<Eigen::Vector3d> p_FP, int relative_to,
                     const Eigen::Vector3d& lower, const Eigen::Vector3d& upper);

 protected:
  std::unique_ptr<TermData> CreateWorkspace() const override;
  void EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                Eigen::MatrixXd& H_tangent) const override;

 private:
  /// The input scratch plus the Jacobian of p_RP_W (3 x nv).
  struct Workspace : InputScratch {
    Eigen::Matrix3Xd J_work;
  };

  int frame_;
  std::vector<Eigen::Vector3d> p_FP_;
  int relative_to_;
};

/// The registry entry of `position`.
/// Fields: frame (frame name), points (list of [x, y, z] in F, m; default [[0, 0, 0]]),
/// relative_to (frame name or world; default world), lower / upper ([x, y, z] in m, each entry
/// a number or null = free; absent = free).
ConstraintType PositionConstraintType();

}  // namespace wbp
