#include "constraints/trajectory/configuration_integration_constraint.h"

#include <stdexcept>

#include "constraints/trajectory/base_integration_rows.h"

namespace wbp {
namespace {

namespace bi = base_integration;
constexpr int kQPrev = 0, kQNext = 1, kV = 2, kH = 3;

// Where jet input i lives: (binding position, column).
void InputLocation(int i, int* block, int* col) {
  if (i < bi::kQuatNext) {
    *block = kQPrev;
    *col = 3 + i;
  } else if (i < bi::kAngular) {
    *block = kQNext;
    *col = 3 + i - bi::kQuatNext;
  } else if (i < bi::kStep) {
    *block = kV;
    *col = i - bi::kAngular;
  } else {
    *block = kH;
    *col = 0;
  }
}

template <typename T>
void LoadInputs(const TermContext& x, T* in) {
  for (int i = 0; i < 4; ++i) {
    in[bi::kQuatPrev + i] = T(x[kQPrev][3 + i]);
    in[bi::kQuatNext + i] = T(x[kQNext][3 + i]);
  }
  for (int i = 0; i < 6; ++i) in[bi::kAngular + i] = T(x[kV][i]);
  in[bi::kStep] = T(x[kH][0]);
}

}  // namespace

ConfigurationIntegrationConstraint::ConfigurationIntegrationConstraint(
    std::string name, std::shared_ptr<const Model> model)
    : ConstraintBlock(std::move(name)), model_(std::move(model)) {
  if (!model_) throw std::invalid_argument(this->name() + ": null model");
  if (!model_->floating_base) {
    throw std::invalid_argument(this->name() + ": needs a floating base");
  }
  std::vector<bool> covered(model_->nv, false);
  for (const Body& body : model_->bodies) {
    if (body.idx_q < 0) continue;
    if (body.joint_type == JointType::kFloating) {
      if (body.idx_q != 0 || body.idx_v != 0) {
        throw std::invalid_argument(this->name() + ": the floating base must come first in q");
      }
      for (int i = 0; i < 6; ++i) covered[i] = true;
    } else if (body.joint_type == JointType::kRevolute ||
               body.joint_type == JointType::kPrismatic) {
      joints_.push_back({body.idx_q, body.idx_v});
      covered[body.idx_v] = true;
    }
  }
  for (bool c : covered) {
    if (!c) throw std::invalid_argument(this->name() + ": a velocity coordinate has no joint");
  }
  // Hessian pairs: every pair of jet inputs, grouped by binding positions (a >= b).
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b <= a; ++b) {
      HessianPair pair;
      pair.block.block_a = a;
      pair.block.block_b = b;
      for (int i = 0; i < bi::kNumInputs; ++i) {
        for (int j = 0; j < bi::kNumInputs; ++j) {
          int block_i, col_i, block_j, col_j;
          InputLocation(i, &block_i, &col_i);
          InputLocation(j, &block_j, &col_j);
          if (block_i != a || block_j != b || (a == b && col_i < col_j)) continue;
          pair.block.pattern.Add(col_i, col_j);
          pair.sources.push_back({i, j});
        }
      }
      if (a == kH && b == kV) {
        for (const Joint& joint : joints_) {
          pair.block.pattern.Add(0, joint.idx_v);
          pair.sources.push_back({-1, joint.idx_v});
        }
      }
      if (!pair.sources.empty()) hessian_pairs_.push_back(std::move(pair));
    }
  }
}

std::vector<int> ConfigurationIntegrationConstraint::block_sizes() const {
  return {model_->nq, model_->nq, model_->nv, 1};
}

std::string ConfigurationIntegrationConstraint::row_name(int row) const {
  if (row < 0 || row >= model_->nv) return ConstraintBlock::row_name(row);
  return name() + "[configuration:" + model_->v_names[row] + "]";
}

std::vector<SparsityPattern> ConfigurationIntegrationConstraint::jacobian_structure() const {
  std::vector<SparsityPattern> patterns(4);
  for (int block : {kQPrev, kQNext}) {
    patterns[block].AddDense(6, 7);
    for (const Joint& joint : joints_) patterns[block].Add(joint.idx_v, joint.idx_q);
  }
  patterns[kV].AddDense(6, 6);
  for (const Joint& joint : joints_) patterns[kV].Add(joint.idx_v, joint.idx_v);
  for (int r = 0; r < model_->nv; ++r) patterns[kH].Add(r, 0);
  return patterns;
}

void ConfigurationIntegrationConstraint::Evaluate(const TermContext& x,
                                                  Eigen::Ref<Eigen::VectorXd> g,
                                                  const BlockOutputs* jacobian) const {
  const auto q_prev = x[kQPrev];
  const auto q_next = x[kQNext];
  const auto v = x[kV];
  const double h = x[kH][0];
  for (const Joint& joint : joints_) {
    g[joint.idx_v] = q_next[joint.idx_q] - q_prev[joint.idx_q] - v[joint.idx_v] * h;
  }
  if (!jacobian) {
    double in[bi::kNumInputs], out[6];
    LoadInputs(x, in);
    bi::BaseRows(in, out);
    for (int r = 0; r < 3; ++r) g[r] = out[r];
    for (int r = 0; r < 3; ++r) g[3 + r] = q_next[r] - q_prev[r] + out[3 + r];
    return;
  }
  using T = Jet1<bi::kNumInputs>;
  T in[bi::kNumInputs], out[6];
  LoadInputs(x, in);
  for (int i = 0; i < bi::kNumInputs; ++i) in[i].d[i] = 1.0;
  bi::BaseRows(in, out);
  for (int r = 0; r < 3; ++r) g[r] = out[r].v;
  for (int r = 0; r < 3; ++r) g[3 + r] = q_next[r] - q_prev[r] + out[3 + r].v;
  for (int block : {kQPrev, kQNext}) {
    const double sign = block == kQPrev ? -1.0 : 1.0;
    const int quat = block == kQPrev ? bi::kQuatPrev : bi::kQuatNext;
    auto values = (*jacobian)[block];
    int k = 0;
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 3; ++c) values[k++] = (r - 3 == c) ? sign : 0.0;
      for (int c = 0; c < 4; ++c) values[k++] = out[r].d[quat + c];
    }
    for (size_t j = 0; j < joints_.size(); ++j) values[k++] = sign;
  }
  auto dv = (*jacobian)[kV];
  int k = 0;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) dv[k++] = out[r].d[bi::kAngular + c];
  for (size_t j = 0; j < joints_.size(); ++j) dv[k++] = -h;
  auto dh = (*jacobian)[kH];
  for (int r = 0; r < 6; ++r) dh[r] = out[r].d[bi::kStep];
  for (const Joint& joint : joints_) dh[joint.idx_v] = -v[joint.idx_v];
}

std::vector<HessianBlockPattern> ConfigurationIntegrationConstraint::hessian_structure() const {
  std::vector<HessianBlockPattern> patterns;
  for (const HessianPair& pair : hessian_pairs_) patterns.push_back(pair.block);
  return patterns;
}

void ConfigurationIntegrationConstraint::EvaluateHessian(
    const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
    const BlockOutputs& hessian) const {
  using T = Jet2<bi::kNumInputs>;
  T in[bi::kNumInputs], out[6];
  LoadInputs(x, in);
  for (int i = 0; i < bi::kNumInputs; ++i) in[i].d[i] = 1.0;
  bi::BaseRows(in, out);
  T weighted(0.0);
  for (int r = 0; r < 6; ++r) weighted = weighted + lambda[r] * out[r];
  for (size_t p = 0; p < hessian_pairs_.size(); ++p) {
    auto values = hessian[static_cast<int>(p)];
    const std::vector<HessianSource>& sources = hessian_pairs_[p].sources;
    for (size_t e = 0; e < sources.size(); ++e) {
      values[static_cast<int>(e)] =
          sources[e].i < 0 ? -lambda[sources[e].j] : weighted.h(sources[e].i, sources[e].j);
    }
  }
}

}  // namespace wbp
