#pragma once
/// @file
/// Test-only constraint and cost terms over one variable block, defined by lambdas with dense
/// derivatives. They allocate (std::function, Eigen temporaries) and are meant for small
/// solver test problems only.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/nlp/constraint_block.h"

namespace wbp::solvers_testing {

/// Constraint rows g(x) over one block of size n with a dense Jacobian and, if given, the
/// Hessian of lambda' g.
class LambdaConstraint : public ConstraintBlock {
 public:
  /// Writes g (size num_rows) and, if J is non-null, the dense Jacobian (num_rows x n).
  using Function =
      std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* J)>;
  /// Writes sum_i lambda_i d2g_i/dx2 (n x n, symmetric).
  using Hessian = std::function<void(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                                     Eigen::MatrixXd* H)>;

  LambdaConstraint(std::string name, int n, Eigen::VectorXd lower, Eigen::VectorXd upper,
                   Function function, Hessian hessian = nullptr)
      : ConstraintBlock(std::move(name)),
        n_(n),
        lower_(std::move(lower)),
        upper_(std::move(upper)),
        function_(std::move(function)),
        hessian_(std::move(hessian)) {}

  int num_rows() const override { return static_cast<int>(lower_.size()); }
  std::vector<int> block_sizes() const override { return {n_}; }
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  std::vector<SparsityPattern> jacobian_structure() const override {
    return {SparsityPattern::Dense(num_rows(), n_)};
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    Eigen::VectorXd value(num_rows());
    Eigen::MatrixXd J(num_rows(), n_);
    function_(x[0], &value, jacobian ? &J : nullptr);
    g = value;
    if (jacobian) jacobian->Dense(0, num_rows(), n_) = J;
  }
  bool has_hessian() const override { return static_cast<bool>(hessian_); }
  std::vector<HessianBlockPattern> hessian_structure() const override {
    if (!hessian_) return {};
    return {HessianBlockPattern{0, 0, SparsityPattern::LowerTriangle(n_)}};
  }
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n_, n_);
    hessian_(x[0], lambda, &H);
    int k = 0;
    for (int r = 0; r < n_; ++r)
      for (int c = 0; c <= r; ++c) hessian[0][k++] = H(r, c);
  }

 private:
  int n_;
  Eigen::VectorXd lower_, upper_;
  Function function_;
  Hessian hessian_;
};

/// A cost f(x) over one block of size n with a dense gradient and, if given, Hessian.
class LambdaCost : public CostTerm {
 public:
  /// Returns f and, if grad is non-null, writes the gradient (size n).
  using Function = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* grad)>;
  /// Writes d2f/dx2 (n x n, symmetric).
  using Hessian = std::function<void(const Eigen::VectorXd& x, Eigen::MatrixXd* H)>;

  LambdaCost(std::string name, int n, Function function, Hessian hessian = nullptr)
      : CostTerm(std::move(name)),
        n_(n),
        function_(std::move(function)),
        hessian_(std::move(hessian)) {}

  std::vector<int> block_sizes() const override { return {n_}; }
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override {
    Eigen::VectorXd grad(n_);
    const double f = function_(x[0], gradient ? &grad : nullptr);
    if (gradient) (*gradient)[0] = grad;
    return f;
  }
  bool has_hessian() const override { return static_cast<bool>(hessian_); }
  std::vector<HessianBlockPattern> hessian_structure() const override {
    if (!hessian_) return {};
    return {HessianBlockPattern{0, 0, SparsityPattern::LowerTriangle(n_)}};
  }
  void EvaluateHessian(const TermContext& x, double sigma,
                       const BlockOutputs& hessian) const override {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n_, n_);
    hessian_(x[0], &H);
    int k = 0;
    for (int r = 0; r < n_; ++r)
      for (int c = 0; c <= r; ++c) hessian[0][k++] = sigma * H(r, c);
  }

 private:
  int n_;
  Function function_;
  Hessian hessian_;
};

}  // namespace wbp::solvers_testing
