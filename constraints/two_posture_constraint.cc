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
  const int nv = model_->nv, nq = model_->nq;
  J_a_ = Eigen::MatrixXd::Zero(num_rows_, nv);
  J_b_ = Eigen::MatrixXd::Zero(num_rows_, nv);
  lower_ = upper_ = Eigen::VectorXd::Zero(num_rows_);
  H_aa_ = H_bb_ = H_ba_ = H_scratch_ = Eigen::MatrixXd::Zero(nv, nv);
  H_ba_G_a_ = Eigen::MatrixXd::Zero(nv, nq);
  H_ba_raw_ = Eigen::MatrixXd::Zero(nq, nq);
  g_scratch_ = Eigen::VectorXd::Zero(num_rows_);
  gradient_a_ = gradient_b_ = Eigen::VectorXd::Zero(nv);
  Y_a_ = Y_b_ = Y_tmp_ = Eigen::MatrixXd::Zero(9, nv);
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
  H_aa_.setZero();
  H_bb_.setZero();
  H_ba_.setZero();
  EvaluateTangentHessian(a, b, lambda, H_aa_, H_bb_, H_ba_);
  J_a_.setZero();
  J_b_.setZero();
  EvaluateTangent(a, b, g_scratch_, &J_a_, &J_b_);
  gradient_a_.noalias() = J_a_.transpose() * lambda;
  gradient_b_.noalias() = J_b_.transpose() * lambda;
  hessian_map_a_.Convert(H_aa_, gradient_a_, a.q(), a.tangent_map(), hessian[0]);
  hessian_map_b_.Convert(H_bb_, gradient_b_, b.q(), b.tangent_map(), hessian[1]);
  H_ba_G_a_.noalias() = H_ba_ * a.tangent_map();
  H_ba_raw_.noalias() = b.tangent_map().transpose() * H_ba_G_a_;
  auto values = hessian[2];
  int k = 0;
  for (int r : map_b_.raw_columns()) {
    for (int c : map_a_.raw_columns()) values[k++] = H_ba_raw_(r, c);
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
  if (!jacobian) {
    EvaluateTangent(a, b, g, nullptr, nullptr);
    return;
  }
  J_a_.setZero();
  J_b_.setZero();
  EvaluateTangent(a, b, g, &J_a_, &J_b_);
  map_a_.Convert(J_a_, a.tangent_map(), (*jacobian)[0]);
  map_b_.Convert(J_b_, b.tangent_map(), (*jacobian)[1]);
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
