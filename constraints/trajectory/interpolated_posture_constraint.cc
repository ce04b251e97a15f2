#include "constraints/trajectory/interpolated_posture_constraint.h"

#include <stdexcept>

#include "constraints/second_order_jet.h"
#include "constraints/trajectory/base_integration_rows.h"

namespace wbp {
namespace {

// Inputs of the floating-base interpolation: p (3), quaternion (w, x, y, z), w_B (3), v_B (3),
// h; outputs p_alpha (3), quaternion_alpha (4).
constexpr int kBaseInputs = 14;
constexpr int kP = 0, kQuat = 3, kAngular = 7, kLinear = 10, kStep = 13;

// p + R(a) v_B tau and a exp(w_B tau / 2), a = quat / |quat|, tau = alpha h.
template <typename T>
void BaseInterpolation(const T* in, double alpha, T* out) {
  using namespace base_integration;
  T a[4];
  Normalized(in + kQuat, a);
  const T tau = in[kStep] * alpha;
  T theta[3];
  for (int i = 0; i < 3; ++i) theta[i] = in[kAngular + i] * tau;
  const T s = theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2];
  const HalfAngleFunctions f = HalfAngle(ValueOf(s));
  const T c = ChainAt(s, f.c, f.dc, f.ddc);
  const T k = ChainAt(s, f.k, f.dk, f.ddk);
  const T e[4] = {c, k * theta[0], k * theta[1], k * theta[2]};
  QuaternionProduct(a, e, out + 3);
  // R(a) u = u + 2 w (v x u) + 2 v x (v x u), u = v_B tau.
  T u[3];
  for (int i = 0; i < 3; ++i) u[i] = in[kLinear + i] * tau;
  const T vxu[3] = {a[2] * u[2] - a[3] * u[1], a[3] * u[0] - a[1] * u[2],
                    a[1] * u[1] - a[2] * u[0]};
  const T vxvxu[3] = {a[2] * vxu[2] - a[3] * vxu[1], a[3] * vxu[0] - a[1] * vxu[2],
                      a[1] * vxu[1] - a[2] * vxu[0]};
  for (int i = 0; i < 3; ++i) out[i] = in[kP + i] + u[i] + 2.0 * a[0] * vxu[i] + 2.0 * vxvxu[i];
}

}  // namespace

struct InterpolatedPostureConstraint::Data : TermData {
  explicit Data(std::shared_ptr<const Model> model) : kinematics(std::move(model)) {}
  PostureKinematics kinematics;
  std::unique_ptr<TermData> inner_data;
  Eigen::VectorXd q_alpha;
  Eigen::MatrixXd D;  // nq x (nq + nv + 1)
  Eigen::Matrix<double, kBaseInputs, kBaseInputs> base_hessian[7];
  Eigen::VectorXd inner_jacobian_values, inner_hessian_values, g_scratch, gamma;
  Eigen::MatrixXd J_inner, H_inner, J_x, H_x, HD;
  int offset = 0, q_size = 0, jacobian_size = 0, hessian_size = 0;
};

InterpolatedPostureConstraint::InterpolatedPostureConstraint(
    std::string name, std::shared_ptr<const Model> model,
    std::shared_ptr<const ConstraintBlock> inner, double alpha)
    : ConstraintBlock(std::move(name)),
      model_(std::move(model)),
      inner_(std::move(inner)),
      alpha_(alpha) {
  const std::string owner = "InterpolatedPostureConstraint '" + this->name() + "'";
  if (!model_) throw std::invalid_argument(owner + ": null model");
  if (!inner_) throw std::invalid_argument(owner + ": null inner constraint");
  if (!(alpha_ > 0.0 && alpha_ <= 1.0)) {
    throw std::invalid_argument(owner + ": the fraction must be in (0, 1]");
  }
  const std::vector<int> sizes = inner_->block_sizes();
  const std::vector<SharedInput> shared = inner_->shared_inputs();
  if (sizes.size() != 1 || sizes[0] != model_->nq || shared.size() != 1 ||
      shared[0].kind != PostureKinematics::kKind || !inner_->has_hessian()) {
    throw std::invalid_argument(owner +
                                ": the inner constraint must be bound to one q block, read its "
                                "posture kinematics and have a Hessian");
  }
  int floating = 0;
  for (const Body& body : model_->bodies) {
    if (body.idx_q < 0) continue;
    if (body.joint_type == JointType::kFloating) {
      base_q_ = body.idx_q;
      base_v_ = body.idx_v;
      ++floating;
    } else if (body.joint_type == JointType::kRevolute ||
               body.joint_type == JointType::kPrismatic) {
      joint_q_.push_back(body.idx_q);
      joint_v_.push_back(body.idx_v);
    }
  }
  if (floating > 1 || static_cast<int>(joint_q_.size()) + 7 * floating != model_->nq ||
      static_cast<int>(joint_v_.size()) + 6 * floating != model_->nv) {
    throw std::invalid_argument(owner + ": supports 1-dof joints and one floating base only");
  }
  inner_jacobian_ = inner_->jacobian_structure().at(0);
  const std::vector<HessianBlockPattern> hessian = inner_->hessian_structure();
  for (const HessianBlockPattern& p : hessian) {
    if (p.block_a != 0 || p.block_b != 0) {
      throw std::invalid_argument(owner + ": unexpected Hessian pattern of the inner constraint");
    }
    for (int i = 0; i < p.pattern.nnz(); ++i)
      inner_hessian_.Add(p.pattern.rows[i], p.pattern.cols[i]);
  }
  if (hessian.size() > 1) {
    throw std::invalid_argument(owner + ": the inner Hessian must be one block pattern");
  }
}

std::string InterpolatedPostureConstraint::row_name(int row) const {
  return name() + "[" + inner_->row_name(row) + "]";
}

std::vector<SparsityPattern> InterpolatedPostureConstraint::jacobian_structure() const {
  const int m = num_rows();
  return {SparsityPattern::Dense(m, model_->nq), SparsityPattern::Dense(m, model_->nv),
          SparsityPattern::Dense(m, 1)};
}

std::vector<HessianBlockPattern> InterpolatedPostureConstraint::hessian_structure() const {
  const int nq = model_->nq, nv = model_->nv;
  return {{0, 0, SparsityPattern::LowerTriangle(nq)}, {1, 0, SparsityPattern::Dense(nv, nq)},
          {1, 1, SparsityPattern::LowerTriangle(nv)}, {2, 0, SparsityPattern::Dense(1, nq)},
          {2, 1, SparsityPattern::Dense(1, nv)},      {2, 2, SparsityPattern::LowerTriangle(1)}};
}

std::unique_ptr<TermData> InterpolatedPostureConstraint::CreateData() const {
  auto data = std::make_unique<Data>(model_);
  const int nq = model_->nq, nv = model_->nv, nx = nq + nv + 1, m = num_rows();
  data->inner_data = inner_->CreateData();
  data->q_alpha = Eigen::VectorXd::Zero(nq);
  data->D = Eigen::MatrixXd::Zero(nq, nx);
  for (auto& h : data->base_hessian) h.setZero();
  data->inner_jacobian_values = Eigen::VectorXd::Zero(inner_jacobian_.nnz());
  data->inner_hessian_values = Eigen::VectorXd::Zero(inner_hessian_.nnz());
  data->g_scratch = Eigen::VectorXd::Zero(m);
  data->gamma = Eigen::VectorXd::Zero(nq);
  data->J_inner = Eigen::MatrixXd::Zero(m, nq);
  data->H_inner = Eigen::MatrixXd::Zero(nq, nq);
  data->J_x = Eigen::MatrixXd::Zero(m, nx);
  data->H_x = Eigen::MatrixXd::Zero(nx, nx);
  data->HD = Eigen::MatrixXd::Zero(nq, nx);
  data->q_size = nq;
  data->jacobian_size = inner_jacobian_.nnz();
  data->hessian_size = inner_hessian_.nnz();
  return data;
}

void InterpolatedPostureConstraint::Interpolate(const Model& model,
                                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                                const Eigen::Ref<const Eigen::VectorXd>& v,
                                                double h, double alpha,
                                                Eigen::Ref<Eigen::VectorXd> q_alpha) {
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0) continue;
    if (body.joint_type == JointType::kFloating) {
      double in[kBaseInputs], out[7];
      for (int i = 0; i < 7; ++i) in[i] = q[body.idx_q + i];
      for (int i = 0; i < 6; ++i) in[kAngular + i] = v[body.idx_v + i];
      in[kStep] = h;
      BaseInterpolation(in, alpha, out);
      for (int i = 0; i < 7; ++i) q_alpha[body.idx_q + i] = out[i];
    } else if (body.joint_type == JointType::kRevolute ||
               body.joint_type == JointType::kPrismatic) {
      q_alpha[body.idx_q] = q[body.idx_q] + alpha * h * v[body.idx_v];
    }
  }
}

void InterpolatedPostureConstraint::Interpolate(const TermContext& x, Data& data, int level) const {
  const int nq = model_->nq, nv = model_->nv;
  const auto q = x[0];
  const auto v = x[1];
  const double h = x[2][0];
  for (std::size_t j = 0; j < joint_q_.size(); ++j) {
    data.q_alpha[joint_q_[j]] = q[joint_q_[j]] + alpha_ * h * v[joint_v_[j]];
  }
  if (level >= 1) {
    for (std::size_t j = 0; j < joint_q_.size(); ++j) {
      data.D(joint_q_[j], joint_q_[j]) = 1.0;
      data.D(joint_q_[j], nq + joint_v_[j]) = alpha_ * h;
      data.D(joint_q_[j], nq + nv) = alpha_ * v[joint_v_[j]];
    }
  }
  if (base_q_ >= 0) {
    // Column of input i of the base function in x = [q; v; h].
    auto column = [&](int i) {
      if (i < kAngular) return base_q_ + i;
      if (i < kStep) return nq + base_v_ + (i - kAngular);
      return nq + nv;
    };
    double in[kBaseInputs];
    for (int i = 0; i < 7; ++i) in[i] = q[base_q_ + i];
    for (int i = 0; i < 6; ++i) in[kAngular + i] = v[base_v_ + i];
    in[kStep] = h;
    if (level == 0) {
      double out[7];
      BaseInterpolation(in, alpha_, out);
      for (int o = 0; o < 7; ++o) data.q_alpha[base_q_ + o] = out[o];
    } else if (level == 1) {
      using T = Jet1<kBaseInputs>;
      T jin[kBaseInputs], out[7];
      for (int i = 0; i < kBaseInputs; ++i) jin[i] = T::Variable(in[i], i);
      BaseInterpolation(jin, alpha_, out);
      for (int o = 0; o < 7; ++o) {
        data.q_alpha[base_q_ + o] = out[o].v;
        for (int i = 0; i < kBaseInputs; ++i) data.D(base_q_ + o, column(i)) = out[o].d[i];
      }
    } else {
      using T = Jet2<kBaseInputs>;
      T jin[kBaseInputs], out[7];
      for (int i = 0; i < kBaseInputs; ++i) jin[i] = T::Variable(in[i], i);
      BaseInterpolation(jin, alpha_, out);
      for (int o = 0; o < 7; ++o) {
        data.q_alpha[base_q_ + o] = out[o].v;
        for (int i = 0; i < kBaseInputs; ++i) data.D(base_q_ + o, column(i)) = out[o].d[i];
        data.base_hessian[o] = out[o].h;
      }
    }
  }
}

void InterpolatedPostureConstraint::EvaluateInner(Data& data, DerivativeLevel level,
                                                  Eigen::Ref<Eigen::VectorXd> g,
                                                  bool jacobian) const {
  const BlockValues values(data.q_alpha.data(), &data.offset, &data.q_size, 1);
  data.kinematics.Update(values, level);
  const SharedComputation* shared[1] = {&data.kinematics};
  const TermContext context(values, shared, 1, data.inner_data.get(), level);
  if (!jacobian) {
    inner_->Evaluate(context, g, nullptr);
    return;
  }
  const BlockOutputs outputs(data.inner_jacobian_values.data(), &data.offset, &data.jacobian_size,
                             1);
  inner_->Evaluate(context, g, &outputs);
  data.J_inner.setZero();
  for (int i = 0; i < inner_jacobian_.nnz(); ++i) {
    data.J_inner(inner_jacobian_.rows[i], inner_jacobian_.cols[i]) += data.inner_jacobian_values[i];
  }
}

void InterpolatedPostureConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                             const BlockOutputs* jacobian) const {
  Data& data = x.data<Data>();
  Interpolate(x, data, jacobian ? 1 : 0);
  EvaluateInner(data, jacobian ? DerivativeLevel::kFirst : DerivativeLevel::kValues, g,
                jacobian != nullptr);
  if (!jacobian) return;
  const int nq = model_->nq, nv = model_->nv, m = num_rows();
  data.J_x.noalias() = data.J_inner * data.D;
  (*jacobian).Dense(0, m, nq) = data.J_x.leftCols(nq);
  (*jacobian).Dense(1, m, nv) = data.J_x.middleCols(nq, nv);
  (*jacobian).Dense(2, m, 1) = data.J_x.rightCols(1);
}

void InterpolatedPostureConstraint::EvaluateHessian(const TermContext& x,
                                                    const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                                    const BlockOutputs& hessian) const {
  Data& data = x.data<Data>();
  const int nq = model_->nq, nv = model_->nv;
  Interpolate(x, data, 2);
  EvaluateInner(data, DerivativeLevel::kSecond, data.g_scratch, true);
  {
    const BlockValues values(data.q_alpha.data(), &data.offset, &data.q_size, 1);
    const SharedComputation* shared[1] = {&data.kinematics};
    const TermContext context(values, shared, 1, data.inner_data.get(), DerivativeLevel::kSecond);
    const BlockOutputs outputs(data.inner_hessian_values.data(), &data.offset, &data.hessian_size,
                               1);
    inner_->EvaluateHessian(context, lambda, outputs);
  }
  data.H_inner.setZero();
  for (int i = 0; i < inner_hessian_.nnz(); ++i) {
    const int r = inner_hessian_.rows[i], c = inner_hessian_.cols[i];
    data.H_inner(r, c) += data.inner_hessian_values[i];
    if (r != c) data.H_inner(c, r) += data.inner_hessian_values[i];
  }
  data.gamma.noalias() = data.J_inner.transpose() * lambda;
  data.HD.noalias() = data.H_inner * data.D;
  data.H_x.noalias() = data.D.transpose() * data.HD;
  // Second derivatives of q_alpha: joints alpha at (v_j, h); the base from its jets.
  for (std::size_t j = 0; j < joint_q_.size(); ++j) {
    const double w = data.gamma[joint_q_[j]] * alpha_;
    data.H_x(nq + joint_v_[j], nq + nv) += w;
    data.H_x(nq + nv, nq + joint_v_[j]) += w;
  }
  if (base_q_ >= 0) {
    auto column = [&](int i) {
      if (i < kAngular) return base_q_ + i;
      if (i < kStep) return nq + base_v_ + (i - kAngular);
      return nq + nv;
    };
    for (int o = 0; o < 7; ++o) {
      const double w = data.gamma[base_q_ + o];
      if (w == 0.0) continue;
      for (int a = 0; a < kBaseInputs; ++a) {
        for (int b = 0; b < kBaseInputs; ++b) {
          data.H_x(column(a), column(b)) += w * data.base_hessian[o](a, b);
        }
      }
    }
  }
  // Lower triangles of the diagonal pairs, full blocks below them (hessian_structure order).
  const int offsets[3] = {0, nq, nq + nv};
  const int sizes[3] = {nq, nv, 1};
  const int pairs[6][2] = {{0, 0}, {1, 0}, {1, 1}, {2, 0}, {2, 1}, {2, 2}};
  for (int p = 0; p < 6; ++p) {
    const int a = pairs[p][0], b = pairs[p][1];
    Eigen::Map<Eigen::VectorXd> out = hessian[p];
    int n = 0;
    for (int r = 0; r < sizes[a]; ++r) {
      const int c_end = a == b ? r + 1 : sizes[b];
      for (int c = 0; c < c_end; ++c) out[n++] = data.H_x(offsets[a] + r, offsets[b] + c);
    }
  }
}

}  // namespace wbp
