#include "constraints/trajectory/trajectory_support.h"

#include <stdexcept>

namespace wbp {

double TrajectoryWeight(const Model& model, const std::string& owner) {
  const double weight = model.total_mass * model.gravity_W.norm();
  if (!(weight > 0.0)) {
    throw std::invalid_argument(owner +
                                ": the model's weight m |g| must be positive (force and momentum "
                                "rows are divided by it)");
  }
  return weight;
}

BlockId TrajectoryBlock(const SpecReader& reader, const Knot& knot, const std::string& role) {
  const std::optional<BlockId> id = knot.Find(role);
  if (!id) {
    throw reader.Error(reader.node(), "type",
                       "type '" + reader.type() + "' needs the trajectory blocks, but knot " +
                           std::to_string(knot.index) + " has no '" + role +
                           "' block (a trajectory problem adds them: "
                           "constraints/trajectory/trajectory_knots.h)");
  }
  return *id;
}

std::string KnotEntryName(const std::string& entry_name, int knot_index) {
  return entry_name + "@" + std::to_string(knot_index);
}

void TangentToRawJacobian(const Eigen::MatrixXd& J_tangent, const Eigen::MatrixXd& G,
                          Eigen::Ref<Eigen::MatrixXd> J_raw) {
  J_raw.noalias() = J_tangent * G;
}

void TangentToRawHessian(const Model& model, const Eigen::MatrixXd& H_tangent,
                         const Eigen::VectorXd& gradient_tangent,
                         const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::MatrixXd& G,
                         Eigen::MatrixXd& HG, Eigen::Ref<Eigen::MatrixXd> H_raw) {
  HG.noalias() = H_tangent * G;
  H_raw.noalias() = G.transpose() * HG;
  if (!model.floating_base) return;
  const Eigen::Vector4d r = q.segment<4>(3);
  const double norm = r.norm();
  const Eigen::Vector4d r_hat = r / norm;
  const Eigen::Vector4d a = G.block<3, 4>(0, 3).transpose() * gradient_tangent.head<3>();
  H_raw.block<4, 4>(3, 3) -= (a * r_hat.transpose() + r_hat * a.transpose()) / norm;
}

}  // namespace wbp
