#include "solvers/unit_quaternion_rows.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wbp {

UnitQuaternionRows::UnitQuaternionRows(std::vector<int> offsets) : offsets_(std::move(offsets)) {}

UnitQuaternionRows::UnitQuaternionRows(const Problem& problem)
    : UnitQuaternionRows(problem.unit_quaternion_offsets()) {}

void UnitQuaternionRows::Residuals(const double* x, double* residuals) const {
  for (int k = 0; k < num_rows(); ++k) {
    const double* q = x + offsets_[k];
    residuals[k] = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0;
  }
}

void UnitQuaternionRows::JacobianValues(const double* x, double* values) const {
  for (int k = 0; k < num_rows(); ++k)
    for (int i = 0; i < 4; ++i) values[4 * k + i] = 2.0 * x[offsets_[k] + i];
}

void UnitQuaternionRows::AddTransposedJacobianTimes(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                    const Eigen::Ref<const Eigen::VectorXd>& mu,
                                                    Eigen::Ref<Eigen::VectorXd> gradient) const {
  for (int k = 0; k < num_rows(); ++k)
    gradient.segment<4>(offsets_[k]) += 2.0 * mu[k] * x.segment<4>(offsets_[k]);
}

double UnitQuaternionRows::MaxViolation(const Eigen::Ref<const Eigen::VectorXd>& x,
                                        int* worst_row) const {
  double worst = 0.0;
  if (worst_row) *worst_row = -1;
  for (int k = 0; k < num_rows(); ++k) {
    const double error = std::abs(x.segment<4>(offsets_[k]).squaredNorm() - 1.0);
    if (!(error <= worst)) {  // NaN counts as worst
      worst = std::isnan(error) ? HUGE_VAL : error;
      if (worst_row) *worst_row = k;
    }
  }
  return worst;
}

std::string UnitQuaternionRows::RowName(const Problem& problem, int k) const {
  return problem.variable_name(offsets_[k]) + " |q|^2 = 1";
}

double MaxViolationWithQuaternions(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x) {
  double violation = problem.MaxViolation(x);
  for (int offset : problem.unit_quaternion_offsets()) {
    const double error = std::abs(x.segment<4>(offset).squaredNorm() - 1.0);
    violation = std::isnan(error) ? HUGE_VAL : std::max(violation, error);
  }
  return violation;
}

}  // namespace wbp
