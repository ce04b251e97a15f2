#include "constraints/two_posture_constraint.h"

#include <stdexcept>

namespace wbp {
namespace {

const Model& CheckedModel(const std::shared_ptr<const Model>& model, const std::string& name) {
  if (!model) throw std::invalid_argument(name + ": null model");
  return *model;
}

}  // namespace

TwoPostureConstraint::TwoPostureConstraint(std::string name, std::shared_ptr<const Model> model,
                                           int num_rows, std::vector<int> dependencies_a,
                                           std::vector<int> dependencies_b)
    : ConstraintBlock(std::move(name)),
      model_(std::move(model)),
      num_rows_(num_rows),
      map_a_(CheckedModel(model_, this->name()), num_rows, std::move(dependencies_a), this->name()),
      map_b_(*model_, num_rows, std::move(dependencies_b), this->name()),
      hessian_map_a_(*model_, map_a_.raw_columns()),
      hessian_map_b_(*model_, map_b_.raw_columns()) {
  lower_ = upper_ = Eigen::VectorXd::Zero(num_rows_);
}

TwoPostureConstraint::Scratch TwoPostureConstraint::MakeScratch() const {
  const int nv = model_->nv;
  Scratch scratch;
  scratch.hessian = Eigen::MatrixXd::Zero(nv, nv);
  scratch.vector_jacobian_a = scratch.vector_jacobian_b = scratch.vector_jacobian_tmp =
      Eigen::MatrixXd::Zero(9, nv);
  scratch.frame_jacobian = Matrix6Xd::Zero(6, nv);
  scratch.point_jacobian = Eigen::Matrix3Xd::Zero(3, nv);
  return scratch;
}

std::unique_ptr<TermData> TwoPostureConstraint::CreateData() const {
  const int nv = model_->nv, nq = model_->nq;
  auto data = std::make_unique<Data>();
  data->J_a = data->J_b = Eigen::MatrixXd::Zero(num_rows_, nv);
  data->H_aa = data->H_bb = data->H_ba = Eigen::MatrixXd::Zero(nv, nv);
  data->H_ba_G_a = Eigen::MatrixXd::Zero(nv, nq);
  data->H_ba_raw = Eigen::MatrixXd::Zero(nq, nq);
  data->g = Eigen::VectorXd::Zero(num_rows_);
  data->gradient_a = data->gradient_b = Eigen::VectorXd::Zero(nv);
  data->scratch = MakeScratch();
  return data;
}

std::vector<HessianBlockPattern> TwoPostureConstraint::hessian_structure() const {
  if (!has_tangent_hessian()) return {};
  HessianBlockPattern aa, bb, ba;
  aa.pattern = hessian_map_a_.Pattern();
  bb.block_a = bb.block_b = 1;
  bb.pattern = hessian_map_b_.Pattern();
  ba.block_a = 1;
  ba.block_b = 0;
  for (int r : map_b_.raw_columns()) {
    for (int c : map_a_.raw_columns()) ba.pattern.Add(r, c);
  }
  return {aa, bb, ba};
}

std::vector<SharedInput> TwoPostureConstraint::shared_inputs() const {
  return {SharedInput::Of<PostureKinematics>({0}), SharedInput::Of<PostureKinematics>({1})};
}

void TwoPostureConstraint::EvaluateHessian(const TermContext& x,
                                           const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                           const BlockOutputs& hessian) const {
  const PostureKinematics& a = x.shared<PostureKinematics>(0);
  const PostureKinematics& b = x.shared<PostureKinematics>(1);
  if (!has_tangent_hessian()) return;
  Data& d = x.data<Data>();
  d.H_aa.setZero();
  d.H_bb.setZero();
  d.H_ba.setZero();
  EvaluateTangentHessian(a, b, d.scratch, lambda, d.H_aa, d.H_bb, d.H_ba);
  d.J_a.setZero();
  d.J_b.setZero();
  EvaluateTangent(a, b, d.scratch, d.g, &d.J_a, &d.J_b);
  d.gradient_a.noalias() = d.J_a.transpose() * lambda;
  d.gradient_b.noalias() = d.J_b.transpose() * lambda;
  hessian_map_a_.Convert(d.H_aa, d.gradient_a, a.q(), a.tangent_map(), hessian[0]);
  hessian_map_b_.Convert(d.H_bb, d.gradient_b, b.q(), b.tangent_map(), hessian[1]);
  d.H_ba_G_a.noalias() = d.H_ba * a.tangent_map();
  d.H_ba_raw.noalias() = b.tangent_map().transpose() * d.H_ba_G_a;
  auto values = hessian[2];
  int k = 0;
  for (int r : map_b_.raw_columns()) {
    for (int c : map_a_.raw_columns()) values[k++] = d.H_ba_raw(r, c);
  }
}

std::vector<int> TwoPostureConstraint::block_sizes() const { return {model().nq, model().nq}; }

std::vector<SparsityPattern> TwoPostureConstraint::jacobian_structure() const {
  return {map_a_.Pattern(), map_b_.Pattern()};
}

void TwoPostureConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                    const BlockOutputs* jacobian) const {
  const PostureKinematics& a = x.shared<PostureKinematics>(0);
  const PostureKinematics& b = x.shared<PostureKinematics>(1);
  Data& d = x.data<Data>();
  if (!jacobian) {
    EvaluateTangent(a, b, d.scratch, g, nullptr, nullptr);
    return;
  }
  d.J_a.setZero();
  d.J_b.setZero();
  EvaluateTangent(a, b, d.scratch, g, &d.J_a, &d.J_b);
  map_a_.Convert(d.J_a, a.tangent_map(), (*jacobian)[0]);
  map_b_.Convert(d.J_b, b.tangent_map(), (*jacobian)[1]);
}

void TwoPostureConstraint::SetRowBounds(const Eigen::VectorXd& lower,
                                        const Eigen::VectorXd& upper) {
  if (lower.size() != num_rows_ || upper.size() != num_rows_ ||
      (lower.array() > upper.array()).any()) {
    throw std::invalid_argument(name() + ": bounds need " + std::to_string(num_rows_) +
                                " rows with lower <= upper");
  }
  lower_ = lower;
  upper_ = upper;
}

void TwoPostureConstraint::SetRowNames(std::vector<std::string> names) {
  if (static_cast<int>(names.size()) != num_rows_) {
    throw std::invalid_argument(name() + ": expected " + std::to_string(num_rows_) + " row names");
  }
  row_names_ = std::move(names);
}

std::string TwoPostureConstraint::row_name(int row) const {
  if (row >= 0 && row < static_cast<int>(row_names_.size())) return row_names_[row];
  return ConstraintBlock::row_name(row);
}

}  // namespace wbp
