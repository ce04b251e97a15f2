#pragma once
/// @file
/// `com`: the centre of mass lies in a world box.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// lower <= p_WCm <= upper (m, world axes, +-inf for free). Rows "<name>.p_WCm[x|y|z]";
/// Jacobian J_com and Hessian (CenterOfMassHessian) from the shared kinematics.
class ComConstraint : public PostureConstraint {
 public:
  ComConstraint(std::string name, std::shared_ptr<const Model> model, const Eigen::Vector3d& lower,
                const Eigen::Vector3d& upper);

 protected:
  void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                Eigen::MatrixXd& H_tangent) const override;
};

/// The registry entry of `com`. Fields: lower / upper ([x, y, z] in world, m, each entry a
/// number or null = free; absent = free).
ConstraintType ComConstraintType();

}  // namespace wbp
