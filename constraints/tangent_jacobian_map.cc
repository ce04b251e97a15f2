#include "constraints/tangent_jacobian_map.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace wbp {

TangentJacobianMap::TangentJacobianMap(const Model& model, int num_rows,
                                       std::vector<int> tangent_dependencies,
                                       const std::string& owner)
    : num_rows_(num_rows), floating_(model.floating_base) {
  if (tangent_dependencies.empty()) {
    for (int i = 0; i < model.nv; ++i) tangent_dependencies.push_back(i);
  }
  std::set<int> columns;
  for (int dof : tangent_dependencies) {
    if (dof < 0 || dof >= model.nv) {
      throw std::invalid_argument(owner + ": velocity coordinate " + std::to_string(dof) +
                                  " out of range [0, " + std::to_string(model.nv) + ")");
    }
    if (floating_ && dof < 6) {
      depends_on_base_ = true;
    } else {
      columns.insert(floating_ ? dof + 1 : dof);
    }
  }
  if (depends_on_base_) {
    for (int c = 0; c < 7; ++c) columns.insert(c);
  }
  raw_columns_.assign(columns.begin(), columns.end());
}

SparsityPattern TangentJacobianMap::Pattern() const {
  SparsityPattern pattern;
  for (int r = 0; r < num_rows_; ++r) {
    for (int c : raw_columns_) pattern.Add(r, c);
  }
  return pattern;
}

void TangentJacobianMap::Convert(const Eigen::MatrixXd& J_tangent, const Eigen::MatrixXd& G,
                                 Eigen::Ref<Eigen::VectorXd> values) const {
  int k = 0;
  for (int r = 0; r < num_rows_; ++r) {
    for (int c : raw_columns_) {
      if (floating_ && c < 7) {
        // (J_tangent G)(r, c) on a base column: only the 6 base dofs map to it.
        double sum = 0.0;
        for (int i = 0; i < 6; ++i) sum += J_tangent(r, i) * G(i, c);
        values[k++] = sum;
      } else {
        values[k++] = J_tangent(r, floating_ ? c - 1 : c);
      }
    }
  }
}

std::vector<int> TangentJacobianMap::FrameDependencies(const Model& model, int frame_index) {
  std::vector<int> dofs;
  for (int b = model.frames.at(frame_index).body; b >= 0; b = model.bodies[b].parent) {
    const Body& body = model.bodies[b];
    const int count = body.joint_type == JointType::kFloating ? 6 : (body.idx_v >= 0 ? 1 : 0);
    for (int i = 0; i < count; ++i) dofs.push_back(body.idx_v + i);
    if (body.is_mimic()) dofs.push_back(model.bodies[body.mimic_source].idx_v);
  }
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  return dofs;
}

std::vector<int> TangentJacobianMap::Union(const std::vector<int>& a, const std::vector<int>& b) {
  std::set<int> all(a.begin(), a.end());
  all.insert(b.begin(), b.end());
  return {all.begin(), all.end()};
}

}  // namespace wbp
