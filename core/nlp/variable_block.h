#pragma once
/// @file
/// A named block of decision variables with bounds and an initial value.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace wbp {

/// Handle of a variable block inside one `Problem` (its index, in order of addition).
using BlockId = int;

/// A named block of decision variables: bounds (+-infinity for free) and initial values, all
/// of size `size()`. Offsets in `unit_quaternions` mark 4-vectors (w, x, y, z) inside the block
/// that are unit quaternions: derivative checkers perturb them on the sphere and manifold-aware
/// solvers (Ceres) keep them unit; the problem builder adds the |q| = 1 constraint for others.
struct VariableBlock {
  std::string name;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  Eigen::VectorXd initial;
  std::vector<int> unit_quaternions;
  /// Typical magnitude of each variable, in its own unit (e.g. N for a force of a 150 kg
  /// robot: its weight); empty means 1 for every entry. Solvers that support it work on
  /// x / scale (IPOPT's user variable scaling), which makes a problem's steps and
  /// regularisation independent of the unit chosen for a variable. Values, bounds, rows and
  /// tolerances are unaffected.
  Eigen::VectorXd scale;

  int size() const { return static_cast<int>(initial.size()); }

  /// A block of `size` unbounded variables starting at `initial` (zeros if empty).
  /// @throws std::invalid_argument if `initial` is non-empty and not of size `size`.
  static VariableBlock Free(std::string name, int size,
                            const Eigen::VectorXd& initial = Eigen::VectorXd());
  /// A block with the given bounds; initial values are clamped into them.
  /// @throws std::invalid_argument if the three vectors differ in size.
  static VariableBlock Bounded(std::string name, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper, const Eigen::VectorXd& initial);
};

}  // namespace wbp
