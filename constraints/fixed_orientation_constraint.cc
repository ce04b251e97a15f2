#include "constraints/fixed_orientation_constraint.h"

#include "constraints/factory_support.h"
#include "constraints/rotation_error.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"

namespace wbp {

FixedOrientationConstraint::FixedOrientationConstraint(std::string name,
                                                       std::shared_ptr<const Model> model_ptr,
                                                       int frame)
    : TwoPostureConstraint(name, model_ptr, 3, CheckedFrameDependencies(model_ptr, name, {frame}),
                           CheckedFrameDependencies(model_ptr, name, {frame})),
      frame_(frame) {
  SetRowNames({this->name() + ".log_R_ab[x]", this->name() + ".log_R_ab[y]",
               this->name() + ".log_R_ab[z]"});
}

void FixedOrientationConstraint::EvaluateTangent(const PostureKinematics& a,
                                                 const PostureKinematics& b, Scratch& scratch,
                                                 Eigen::Ref<Eigen::VectorXd> g,
                                                 Eigen::MatrixXd* J_a, Eigen::MatrixXd* J_b) const {
  const Eigen::Matrix3d R_a = FramePose(a.model(), a.data(), frame_).linear();
  const Eigen::Matrix3d R_b = FramePose(b.model(), b.data(), frame_).linear();
  if (!J_a) {
    Vec3<double> t[3], f[3];
    for (int k = 0; k < 3; ++k) {
      t[k] = {R_a(0, k), R_a(1, k), R_a(2, k)};
      f[k] = {R_b(0, k), R_b(1, k), R_b(2, k)};
    }
    const Vec3<double> log = RotationLog(RelativeRotation(t, f));
    g << log.x, log.y, log.z;
    return;
  }
  // Inputs: the columns of R_a (0..8) and of R_b (9..17); a column u moves as w x u.
  using T = Jet1<18>;
  Vec3<T> t[3], f[3];
  for (int k = 0; k < 3; ++k) {
    t[k] = {T::Variable(R_a(0, k), 3 * k), T::Variable(R_a(1, k), 3 * k + 1),
            T::Variable(R_a(2, k), 3 * k + 2)};
    f[k] = {T::Variable(R_b(0, k), 9 + 3 * k), T::Variable(R_b(1, k), 10 + 3 * k),
            T::Variable(R_b(2, k), 11 + 3 * k)};
  }
  const Vec3<T> log = RotationLog(RelativeRotation(t, f));
  Eigen::Matrix3d C_a = Eigen::Matrix3d::Zero(), C_b = Eigen::Matrix3d::Zero();
  for (int r = 0; r < 3; ++r) {
    const T& row = log[r];
    g[r] = row.v;
    for (int k = 0; k < 3; ++k) {
      // d row / d w = sum_k (d row / d u_k) . (w x u_k) = (u_k x d row / d u_k) . w.
      const Eigen::Vector3d da = row.d.segment<3>(3 * k), db = row.d.segment<3>(9 + 3 * k);
      C_a.row(r) += R_a.col(k).cross(da).transpose();
      C_b.row(r) += R_b.col(k).cross(db).transpose();
    }
  }
  FrameJacobian(a.model(), a.data(), frame_, JacobianFrame::kWorld, scratch.frame_jacobian);
  J_a->noalias() = C_a * scratch.frame_jacobian.topRows<3>();
  FrameJacobian(b.model(), b.data(), frame_, JacobianFrame::kWorld, scratch.frame_jacobian);
  J_b->noalias() = C_b * scratch.frame_jacobian.topRows<3>();
}

void FixedOrientationConstraint::EvaluateTangentHessian(
    const PostureKinematics& a, const PostureKinematics& b, Scratch& scratch,
    const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::MatrixXd& H_aa, Eigen::MatrixXd& H_bb,
    Eigen::MatrixXd& H_ba) const {
  // lambda . log(R_a' R_b) as a function of y = [columns of R_a (0..8), of R_b (9..17)]:
  // H = sum_k (d/dy_k) d2 y_k + J_y' (d2 / dy2) J_y, J_y block diagonal by posture.
  const Eigen::Matrix3d R_a = FramePose(a.model(), a.data(), frame_).linear();
  const Eigen::Matrix3d R_b = FramePose(b.model(), b.data(), frame_).linear();
  using T = Jet2<18>;
  Vec3<T> t[3], f[3];
  for (int k = 0; k < 3; ++k) {
    t[k] = {T::Variable(R_a(0, k), 3 * k), T::Variable(R_a(1, k), 3 * k + 1),
            T::Variable(R_a(2, k), 3 * k + 2)};
    f[k] = {T::Variable(R_b(0, k), 9 + 3 * k), T::Variable(R_b(1, k), 10 + 3 * k),
            T::Variable(R_b(2, k), 11 + 3 * k)};
  }
  const Vec3<T> log = RotationLog(RelativeRotation(t, f));
  const T weighted = lambda[0] * log.x + lambda[1] * log.y + lambda[2] * log.z;
  Eigen::MatrixXd& Y_a = scratch.vector_jacobian_a;
  Eigen::MatrixXd& Y_b = scratch.vector_jacobian_b;
  Eigen::MatrixXd& Y_tmp = scratch.vector_jacobian_tmp;
  const int nv = a.model().nv;
  FrameJacobian(a.model(), a.data(), frame_, JacobianFrame::kWorld, scratch.frame_jacobian);
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < nv; ++c) {
      Y_a.block<3, 1>(3 * k, c) = scratch.frame_jacobian.block<3, 1>(0, c).cross(R_a.col(k));
    }
    FrameVectorHessian(a.model(), a.data(), frame_, Eigen::Vector3d::Unit(k),
                       weighted.d.segment<3>(3 * k), scratch.hessian);
    H_aa += scratch.hessian;
  }
  FrameJacobian(b.model(), b.data(), frame_, JacobianFrame::kWorld, scratch.frame_jacobian);
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < nv; ++c) {
      Y_b.block<3, 1>(3 * k, c) = scratch.frame_jacobian.block<3, 1>(0, c).cross(R_b.col(k));
    }
    FrameVectorHessian(b.model(), b.data(), frame_, Eigen::Vector3d::Unit(k),
                       weighted.d.segment<3>(9 + 3 * k), scratch.hessian);
    H_bb += scratch.hessian;
  }
  Y_tmp.noalias() = weighted.h.topLeftCorner<9, 9>() * Y_a;
  H_aa.noalias() += Y_a.transpose() * Y_tmp;
  Y_tmp.noalias() = weighted.h.bottomRightCorner<9, 9>() * Y_b;
  H_bb.noalias() += Y_b.transpose() * Y_tmp;
  Y_tmp.noalias() = weighted.h.bottomLeftCorner<9, 9>() * Y_a;
  H_ba.noalias() += Y_b.transpose() * Y_tmp;
}

ConstraintType FixedOrientationConstraintType() {
  ConstraintType type;
  type.name = "fixed_orientation";
  type.summary = "a frame keeps its world orientation across the time span";
  type.example_yaml = R"(type: fixed_orientation
name: left_foot_stance_orientation
frame: l_foot_sole
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    reader.CheckNoUnknownFields();
    AddForEachLaterPosture(reader, knots, problem, [&](const std::string& name) {
      return std::make_shared<FixedOrientationConstraint>(name, context.model, frame);
    });
  };
  return type;
}

}  // namespace wbp
