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
      map_b_(*model_, num_rows, std::move(dependencies_b), this->name()) {
  lower_ = upper_ = Eigen::VectorXd::Zero(num_rows_);
}

std::vector<SharedInput> TwoPostureConstraint::shared_inputs() const {
  return {SharedInput::Of<PostureKinematics>({0}), SharedInput::Of<PostureKinematics>({1})};
}

std::unique_ptr<TermData> TwoPostureConstraint::CreateData() const {
  auto data = std::make_unique<Data>();
  data->J_a = Eigen::MatrixXd::Zero(num_rows_, model_->nv);
  data->J_b = Eigen::MatrixXd::Zero(num_rows_, model_->nv);
  return data;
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
  Data& data = x.data<Data>();
  data.J_a.setZero();
  data.J_b.setZero();
  EvaluateTangent(a, b, g, &data.J_a, &data.J_b);
  map_a_.Convert(data.J_a, a.tangent_map(), (*jacobian)[0]);
  map_b_.Convert(data.J_b, b.tangent_map(), (*jacobian)[1]);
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
