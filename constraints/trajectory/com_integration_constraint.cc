#include "constraints/trajectory/com_integration_constraint.h"

namespace wbp {
namespace {
constexpr int kR0 = 0, kR1 = 1, kRd0 = 2, kRd1 = 3, kRdd1 = 4, kH = 5;
}  // namespace

std::string ComIntegrationConstraint::row_name(int row) const {
  static const char* names[] = {"com_x",          "com_y",          "com_z",
                                "com_velocity_x", "com_velocity_y", "com_velocity_z"};
  if (row < 0 || row >= 6) return ConstraintBlock::row_name(row);
  return name() + "[" + names[row] + "]";
}

std::vector<SparsityPattern> ComIntegrationConstraint::jacobian_structure() const {
  std::vector<SparsityPattern> patterns(6);
  for (int i = 0; i < 3; ++i) {
    patterns[kR0].Add(i, i);
    patterns[kR1].Add(i, i);
    patterns[kRd0].Add(i, i);
    patterns[kRd0].Add(3 + i, i);
    patterns[kRd1].Add(i, i);
    patterns[kRd1].Add(3 + i, i);
    patterns[kRdd1].Add(3 + i, i);
  }
  for (int r = 0; r < 6; ++r) patterns[kH].Add(r, 0);
  return patterns;
}

void ComIntegrationConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                        const BlockOutputs* jacobian) const {
  const double h = x[kH][0];
  g.head<3>() = x[kR1] - x[kR0] - 0.5 * h * (x[kRd1] + x[kRd0]);
  g.tail<3>() = x[kRd1] - x[kRd0] - h * x[kRdd1];
  if (!jacobian) return;
  for (int i = 0; i < 3; ++i) {
    (*jacobian)[kR0][i] = -1.0;
    (*jacobian)[kR1][i] = 1.0;
    (*jacobian)[kRd0][2 * i] = -0.5 * h;
    (*jacobian)[kRd0][2 * i + 1] = -1.0;
    (*jacobian)[kRd1][2 * i] = -0.5 * h;
    (*jacobian)[kRd1][2 * i + 1] = 1.0;
    (*jacobian)[kRdd1][i] = -h;
    (*jacobian)[kH][i] = -0.5 * (x[kRd1][i] + x[kRd0][i]);
    (*jacobian)[kH][3 + i] = -x[kRdd1][i];
  }
}

std::vector<HessianBlockPattern> ComIntegrationConstraint::hessian_structure() const {
  std::vector<HessianBlockPattern> pairs(3);
  const int blocks[3] = {kRd0, kRd1, kRdd1};
  for (int p = 0; p < 3; ++p) {
    pairs[p].block_a = kH;
    pairs[p].block_b = blocks[p];
    for (int i = 0; i < 3; ++i) pairs[p].pattern.Add(0, i);
  }
  return pairs;
}

void ComIntegrationConstraint::EvaluateHessian(const TermContext&,
                                               const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                               const BlockOutputs& hessian) const {
  for (int i = 0; i < 3; ++i) {
    hessian[0][i] = -0.5 * lambda[i];
    hessian[1][i] = -0.5 * lambda[i];
    hessian[2][i] = -lambda[3 + i];
  }
}

}  // namespace wbp
