#include "constraints/trajectory/knot_rows.h"

#include <set>
#include <utility>

#include "constraints/posture_constraint.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"

namespace wbp {

KnotRowsBase::KnotRowsBase(std::string name, KnotRowsLayout layout)
    : ConstraintBlock(std::move(name)), layout_(std::move(layout)) {
  const std::string& owner = this->name();
  const int m = static_cast<int>(layout_.lower.size());
  if (layout_.upper.size() != m || (layout_.lower.array() > layout_.upper.array()).any()) {
    throw std::invalid_argument(owner + ": bounds of different sizes or lower > upper");
  }
  if (!layout_.row_names.empty() && static_cast<int>(layout_.row_names.size()) != m) {
    throw std::invalid_argument(owner + ": " + std::to_string(m) + " rows need as many names");
  }
  num_inputs3_ = 3 * static_cast<int>(layout_.inputs.size());
  if (has_posture()) {
    if (layout_.linear) throw std::invalid_argument(owner + ": posture rows are not linear");
    const Model& model = PostureConstraint::ModelOf(layout_.model, owner);
    nv_ = model.nv;
    nq_ = model.nq;
    std::vector<int> deps;
    bool all = false;
    for (const KinematicInput& input : layout_.inputs) {
      if (input.kind == KinematicInput::Kind::kCenterOfMass) {
        all = true;
        continue;
      }
      PostureConstraint::CheckFrameIndex(model, input.frame, false, owner);
      deps =
          TangentJacobianMap::Union(deps, PostureConstraint::FrameDependencies(model, input.frame));
    }
    if (all) deps.clear();
    jacobian_map_ = std::make_unique<TangentJacobianMap>(model, m, deps, owner);
    hessian_map_ = std::make_unique<TangentHessianMap>(model, jacobian_map_->raw_columns());
  }
  entries_of_block_.assign(layout_.block_sizes.size(), {});
  std::set<std::pair<int, int>> seen;
  for (size_t e = 0; e < layout_.entries.size(); ++e) {
    const LocalEntry& entry = layout_.entries[e];
    if (entry.block < 0 || entry.block >= static_cast<int>(layout_.block_sizes.size()) ||
        entry.offset < 0 || entry.offset >= layout_.block_sizes[entry.block]) {
      throw std::invalid_argument(owner + ": a local entry lies outside its block");
    }
    if (!seen.insert({entry.block, entry.offset}).second) {
      throw std::invalid_argument(owner + ": a block entry is read twice");
    }
    entries_of_block_[entry.block].push_back(static_cast<int>(e));
  }
  for (size_t b = 0; b < entries_of_block_.size(); ++b) {
    if (entries_of_block_[b].empty()) {
      throw std::invalid_argument(owner + ": bound block " + std::to_string(b) + " is not read");
    }
  }
  // Entry-entry Hessian pairs, in the order hessian_structure() declares them.
  if (!layout_.linear) {
    const int num_blocks = static_cast<int>(entries_of_block_.size());
    for (int b = 0; b < num_blocks; ++b) {
      for (int c = 0; c <= b; ++c) {
        EntryPairs pairs;
        for (int i : entries_of_block_[b]) {
          for (int j : entries_of_block_[c]) {
            if (b == c && layout_.entries[i].offset < layout_.entries[j].offset) continue;
            pairs.a.push_back(i);
            pairs.b.push_back(j);
          }
        }
        entry_pairs_.push_back(std::move(pairs));
      }
    }
  }
}

std::vector<int> KnotRowsBase::block_sizes() const {
  std::vector<int> sizes;
  if (has_posture()) sizes.push_back(nq_);
  sizes.insert(sizes.end(), layout_.block_sizes.begin(), layout_.block_sizes.end());
  return sizes;
}

std::string KnotRowsBase::row_name(int row) const {
  if (row >= 0 && row < static_cast<int>(layout_.row_names.size())) return layout_.row_names[row];
  return ConstraintBlock::row_name(row);
}

std::vector<SparsityPattern> KnotRowsBase::jacobian_structure() const {
  std::vector<SparsityPattern> out;
  const int m = num_rows();
  if (has_posture()) out.push_back(jacobian_map_->Pattern());
  for (const std::vector<int>& locals : entries_of_block_) {
    SparsityPattern pattern;
    for (int r = 0; r < m; ++r) {
      for (int e : locals) pattern.Add(r, layout_.entries[e].offset);
    }
    out.push_back(std::move(pattern));
  }
  return out;
}

std::vector<SharedInput> KnotRowsBase::shared_inputs() const {
  if (!has_posture()) return {};
  return {SharedInput::Of<PostureKinematics>({0})};
}

std::unique_ptr<TermData> KnotRowsBase::CreateData() const {
  auto data = std::make_unique<Data>();
  const int m = num_rows(), n3 = num_inputs3_, ne = static_cast<int>(layout_.entries.size());
  data->y = Eigen::VectorXd::Zero(num_local());
  data->J_y = Eigen::MatrixXd::Zero(n3, nv_);
  data->dg_dy = Eigen::MatrixXd::Zero(m, n3);
  data->J_tangent = Eigen::MatrixXd::Zero(m, nv_);
  data->H_tangent = Eigen::MatrixXd::Zero(nv_, nv_);
  data->H_input = Eigen::MatrixXd::Zero(nv_, nv_);
  data->gradient_tangent = Eigen::VectorXd::Zero(nv_);
  data->Gamma_J = Eigen::MatrixXd::Zero(n3, nv_);
  data->mixed_tangent = Eigen::MatrixXd::Zero(ne, nv_);
  data->mixed_raw = Eigen::MatrixXd::Zero(ne, nq_);
  data->J_frame = Matrix6Xd::Zero(6, nv_);
  data->J_point = Eigen::Matrix3Xd::Zero(3, nv_);
  return data;
}

std::vector<HessianBlockPattern> KnotRowsBase::hessian_structure() const {
  if (layout_.linear) return {};
  std::vector<HessianBlockPattern> out;
  const int first = has_posture() ? 1 : 0;
  if (has_posture()) {
    HessianBlockPattern qq;
    qq.pattern = hessian_map_->Pattern();
    out.push_back(std::move(qq));
    for (size_t b = 0; b < entries_of_block_.size(); ++b) {
      HessianBlockPattern mixed;
      mixed.block_a = first + static_cast<int>(b);
      mixed.block_b = 0;
      for (int e : entries_of_block_[b]) {
        for (int c : jacobian_map_->raw_columns()) mixed.pattern.Add(layout_.entries[e].offset, c);
      }
      out.push_back(std::move(mixed));
    }
  }
  const int num_blocks = static_cast<int>(entries_of_block_.size());
  int k = 0;
  for (int b = 0; b < num_blocks; ++b) {
    for (int c = 0; c <= b; ++c, ++k) {
      HessianBlockPattern pair;
      pair.block_a = first + b;
      pair.block_b = first + c;
      const EntryPairs& pairs = entry_pairs_[k];
      for (size_t i = 0; i < pairs.a.size(); ++i) {
        pair.pattern.Add(layout_.entries[pairs.a[i]].offset, layout_.entries[pairs.b[i]].offset);
      }
      out.push_back(std::move(pair));
    }
  }
  return out;
}

void KnotRowsBase::ReadLocals(const TermContext& x, Data& data, bool jacobian) const {
  const int first = has_posture() ? 1 : 0;
  if (has_posture()) {
    const PostureKinematics& kinematics = x.shared<PostureKinematics>(0);
    const Model& m = kinematics.model();
    const KinematicsData& kd = kinematics.data();
    for (size_t k = 0; k < layout_.inputs.size(); ++k) {
      const KinematicInput& input = layout_.inputs[k];
      const int row = 3 * static_cast<int>(k);
      switch (input.kind) {
        case KinematicInput::Kind::kPoint:
          data.y.segment<3>(row) = FramePose(m, kd, input.frame) * input.vector_F;
          if (jacobian) {
            PointJacobian(m, kd, input.frame, input.vector_F, data.J_point);
            data.J_y.middleRows<3>(row) = data.J_point;
          }
          break;
        case KinematicInput::Kind::kFrameVector: {
          const Eigen::Vector3d u_W = FramePose(m, kd, input.frame).linear() * input.vector_F;
          data.y.segment<3>(row) = u_W;
          if (jacobian) {
            // du_W = w x u_W.
            FrameJacobian(m, kd, input.frame, JacobianFrame::kWorld, data.J_frame);
            for (int c = 0; c < m.nv; ++c) {
              data.J_y.block<3, 1>(row, c) = data.J_frame.block<3, 1>(0, c).cross(u_W);
            }
          }
          break;
        }
        case KinematicInput::Kind::kCenterOfMass:
          data.y.segment<3>(row) = kd.p_WCm;
          if (jacobian) data.J_y.middleRows<3>(row) = kd.J_com;
          break;
      }
    }
  }
  for (size_t e = 0; e < layout_.entries.size(); ++e) {
    const LocalEntry& entry = layout_.entries[e];
    data.y[num_inputs3_ + static_cast<int>(e)] = x[first + entry.block][entry.offset];
  }
}

void KnotRowsBase::FinishPostureJacobian(const TermContext& x, Data& data,
                                         Eigen::Ref<Eigen::VectorXd> out) const {
  const PostureKinematics& kinematics = x.shared<PostureKinematics>(0);
  data.J_tangent.noalias() = data.dg_dy * data.J_y;
  jacobian_map_->Convert(data.J_tangent, kinematics.tangent_map(), out);
}

void KnotRowsBase::WriteHessian(const TermContext& x, Data& data, const double* gamma,
                                const double* Gamma, int ld, const BlockOutputs& hessian) const {
  const Eigen::Map<const Eigen::MatrixXd> H_local(Gamma, ld, ld);
  int out = 0;
  if (has_posture()) {
    const PostureKinematics& kinematics = x.shared<PostureKinematics>(0);
    const Model& m = kinematics.model();
    const KinematicsData& kd = kinematics.data();
    data.H_tangent.setZero();
    for (size_t k = 0; k < layout_.inputs.size(); ++k) {
      const KinematicInput& input = layout_.inputs[k];
      const Eigen::Vector3d weights(gamma[3 * k], gamma[3 * k + 1], gamma[3 * k + 2]);
      if (weights.isZero(0.0)) continue;
      switch (input.kind) {
        case KinematicInput::Kind::kPoint:
          PointPositionHessian(m, kd, input.frame, input.vector_F, weights, data.H_input);
          break;
        case KinematicInput::Kind::kFrameVector:
          FrameVectorHessian(m, kd, input.frame, input.vector_F, weights, data.H_input);
          break;
        case KinematicInput::Kind::kCenterOfMass:
          CenterOfMassHessian(m, kd, weights, data.H_input);
          break;
      }
      data.H_tangent += data.H_input;
    }
    const int n3 = num_inputs3_;
    data.Gamma_J.noalias() = H_local.topLeftCorner(n3, n3) * data.J_y;
    data.H_tangent.noalias() += data.J_y.transpose() * data.Gamma_J;
    data.gradient_tangent.noalias() =
        data.J_y.transpose() * Eigen::Map<const Eigen::VectorXd>(gamma, n3);
    hessian_map_->Convert(data.H_tangent, data.gradient_tangent, kinematics.q(),
                          kinematics.tangent_map(), hessian[out++]);
    const int ne = static_cast<int>(layout_.entries.size());
    data.mixed_tangent.noalias() = H_local.block(n3, 0, ne, n3) * data.J_y;
    data.mixed_raw.noalias() = data.mixed_tangent * kinematics.tangent_map();
    for (const std::vector<int>& locals : entries_of_block_) {
      auto values = hessian[out++];
      int k = 0;
      for (int e : locals) {
        for (int c : jacobian_map_->raw_columns()) values[k++] = data.mixed_raw(e, c);
      }
    }
  }
  const int n3 = num_inputs3_;
  for (const EntryPairs& pairs : entry_pairs_) {
    auto values = hessian[out++];
    for (size_t i = 0; i < pairs.a.size(); ++i) {
      values[static_cast<int>(i)] = H_local(n3 + pairs.a[i], n3 + pairs.b[i]);
    }
  }
}

}  // namespace wbp
