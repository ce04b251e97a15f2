#include "constraints/posture_constraint.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace wbp {

PostureConstraint::PostureConstraint(std::string name,
                                     std::shared_ptr<const PostureKinematics> kinematics,
                                     int num_rows, std::vector<int> tangent_dependencies)
    : ConstraintBlock(std::move(name)), kinematics_(std::move(kinematics)), num_rows_(num_rows) {
  if (!kinematics_) throw std::invalid_argument(this->name() + ": null PostureKinematics");
  const Model& m = kinematics_->model();
  if (tangent_dependencies.empty()) {
    for (int i = 0; i < m.nv; ++i) tangent_dependencies.push_back(i);
  }
  std::set<int> columns;
  const bool floating = m.floating_base;
  for (int dof : tangent_dependencies) {
    if (dof < 0 || dof >= m.nv) {
      throw std::invalid_argument(this->name() + ": velocity coordinate " + std::to_string(dof) +
                                  " out of range");
    }
    if (floating && dof < 6) {
      depends_on_base_ = true;
    } else {
      columns.insert(floating ? dof + 1 : dof);
    }
  }
  if (depends_on_base_) {
    for (int c = 0; c < 7; ++c) columns.insert(c);
  }
  raw_columns_.assign(columns.begin(), columns.end());
  J_tangent_ = Eigen::MatrixXd::Zero(num_rows_, m.nv);
  J_raw_base_ = Eigen::MatrixXd::Zero(num_rows_, 7);
}

std::vector<int> PostureConstraint::FrameDependencies(const Model& model, int frame_index) {
  std::vector<int> dofs;
  for (int b = model.frames.at(frame_index).body; b >= 0; b = model.bodies[b].parent) {
    const Body& body = model.bodies[b];
    const int count = body.joint_type == JointType::kFloating ? 6 : (body.idx_v >= 0 ? 1 : 0);
    for (int i = 0; i < count; ++i) dofs.push_back(body.idx_v + i);
  }
  std::sort(dofs.begin(), dofs.end());
  return dofs;
}

std::vector<SparsityPattern> PostureConstraint::jacobian_structure() const {
  SparsityPattern pattern;
  for (int r = 0; r < num_rows_; ++r) {
    for (int c : raw_columns_) pattern.Add(r, c);
  }
  return {pattern};
}

void PostureConstraint::Evaluate(const BlockValues& x, Eigen::Ref<Eigen::VectorXd> g,
                                 const BlockOutputs* jacobian) const {
  if (!jacobian) {
    EvaluateTangent(*kinematics_, g, nullptr);
    return;
  }
  J_tangent_.setZero();
  EvaluateTangent(*kinematics_, g, &J_tangent_);
  const Eigen::MatrixXd& G = kinematics_->tangent_map();
  const bool floating = kinematics_->model().floating_base;
  if (depends_on_base_) J_raw_base_.noalias() = J_tangent_.leftCols<6>() * G.topLeftCorner<6, 7>();
  Eigen::Map<Eigen::VectorXd> values = (*jacobian)[0];
  int k = 0;
  for (int r = 0; r < num_rows_; ++r) {
    for (int c : raw_columns_) {
      if (floating && c < 7) {
        values[k++] = J_raw_base_(r, c);
      } else {
        values[k++] = J_tangent_(r, floating ? c - 1 : c);
      }
    }
  }
}

}  // namespace wbp
