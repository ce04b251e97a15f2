#include "tests/nlp/hand_problem.h"

#include <limits>

namespace wbp::testing {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Eigen::VectorXd HandConstraint1::lower_bounds() const { return Eigen::Vector2d(0.0, -kInf); }
Eigen::VectorXd HandConstraint1::upper_bounds() const { return Eigen::Vector2d(1.0, 2.0); }

std::vector<SparsityPattern> HandConstraint1::jacobian_structure() const {
  SparsityPattern da, db;
  da.Add(0, 0);
  da.Add(1, 1);
  db.Add(0, 1);
  db.Add(1, 2);
  return {da, db};
}

void HandConstraint1::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                               const BlockOutputs* jacobian) const {
  const auto a = x[0];
  const auto b = x[1];
  g[0] = a[0] * b[1];
  g[1] = a[1] * a[1] + b[2];
  if (!jacobian) return;
  (*jacobian)[0][0] = b[1];
  (*jacobian)[0][1] = 2.0 * a[1];
  (*jacobian)[1][0] = a[0];
  (*jacobian)[1][1] = 1.0;
}

std::vector<HessianBlockPattern> HandConstraint1::hessian_structure() const {
  HessianBlockPattern aa{0, 0, {}}, ab{0, 1, {}};
  aa.pattern.Add(1, 1);  // d2(a1^2)
  ab.pattern.Add(0, 1);  // d2(a0 b1)/da0 db1
  return {aa, ab};
}

void HandConstraint1::EvaluateHessian(const TermContext& x,
                                      const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                      const BlockOutputs& hessian) const {
  hessian[0][0] = 2.0 * lambda[1];
  hessian[1][0] = lambda[0];
}

Eigen::VectorXd HandConstraint2::lower_bounds() const { return Eigen::VectorXd::Constant(1, 0.5); }
Eigen::VectorXd HandConstraint2::upper_bounds() const { return Eigen::VectorXd::Constant(1, 0.5); }

std::vector<SparsityPattern> HandConstraint2::jacobian_structure() const {
  SparsityPattern db, da;
  db.Add(0, 0);
  da.Add(0, 1);
  return {db, da};
}

void HandConstraint2::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                               const BlockOutputs* jacobian) const {
  const auto b = x[0];
  const auto a = x[1];
  g[0] = b[0] * a[1];
  if (!jacobian) return;
  (*jacobian)[0][0] = a[1];
  (*jacobian)[1][0] = b[0];
}

std::vector<HessianBlockPattern> HandConstraint2::hessian_structure() const {
  HessianBlockPattern ab{1, 0, {}};  // Row in a (position 1), column in b (position 0).
  ab.pattern.Add(1, 0);
  return {ab};
}

void HandConstraint2::EvaluateHessian(const TermContext& x,
                                      const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                      const BlockOutputs& hessian) const {
  hessian[0][0] = lambda[0];
}

double HandCost::Evaluate(const TermContext& x, const BlockOutputs* gradient) const {
  const auto a = x[0];
  const auto b = x[1];
  if (gradient) {
    (*gradient)[0][0] = 2.0 * a[0] + a[1];
    (*gradient)[0][1] = a[0] + 2.0 * a[1];
    (*gradient)[1].setZero();
    (*gradient)[1][0] = 2.0 * b[0];
  }
  return a[0] * a[0] + a[0] * a[1] + a[1] * a[1] + b[0] * b[0];
}

std::vector<HessianBlockPattern> HandCost::hessian_structure() const {
  HessianBlockPattern aa{0, 0, SparsityPattern::LowerTriangle(2)}, bb{1, 1, {}};
  bb.pattern.Add(0, 0);
  return {aa, bb};
}

void HandCost::EvaluateHessian(const TermContext& x, double sigma,
                               const BlockOutputs& hessian) const {
  hessian[0][0] = 2.0 * sigma;  // (0, 0)
  hessian[0][1] = sigma;        // (1, 0)
  hessian[0][2] = 2.0 * sigma;  // (1, 1)
  hessian[1][0] = 2.0 * sigma;
}

Problem MakeHandProblem() {
  Problem problem;
  const BlockId a = problem.AddVariableBlock(VariableBlock::Free("a", 2));
  const BlockId b = problem.AddVariableBlock(VariableBlock::Bounded(
      "b", Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3)));
  problem.AddConstraint(std::make_shared<HandConstraint1>(), {a, b});
  problem.AddConstraint(std::make_shared<HandConstraint2>(), {b, a});
  problem.AddCost(std::make_shared<HandCost>(), {a, b});
  return problem;
}

}  // namespace wbp::testing
