#pragma once
/// @file
/// Turns a Jacobian along the configuration tangent (rows x nv) into the raw-q Jacobian values
/// of a sparse structure restricted to the velocity coordinates the rows depend on.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/nlp/sparsity_pattern.h"

namespace wbp {

/// The raw q columns (size nq space) that a set of tangent dependencies (size nv space) maps
/// to, and the conversion J_raw = J_tangent * G on those columns. A floating base dof pulls in
/// all 7 base coordinates (G couples the quaternion's 4 coefficients with the 3 angular dofs).
class TangentJacobianMap {
 public:
  /// @param tangent_dependencies velocity coordinates the rows may depend on; empty = all.
  /// @param owner names the constraint in error messages.
  /// @throws std::invalid_argument for a coordinate outside [0, nv).
  TangentJacobianMap(const Model& model, int num_rows, std::vector<int> tangent_dependencies,
                     const std::string& owner);

  /// Raw q columns in the structure, ascending.
  const std::vector<int>& raw_columns() const { return raw_columns_; }
  /// The structure: every row times every raw column, row-major (the order Convert writes).
  SparsityPattern Pattern() const;
  /// Writes the declared entries of J_tangent * G into `values` (size num_rows * columns).
  /// Allocation-free and without workspace (base columns are 6-term dot products).
  /// @pre J_tangent is num_rows x nv, G is nv x nq.
  void Convert(const Eigen::MatrixXd& J_tangent, const Eigen::MatrixXd& G,
               Eigen::Ref<Eigen::VectorXd> values) const;

  /// The velocity coordinates a frame's pose depends on: its body's and all ancestors' dofs.
  static std::vector<int> FrameDependencies(const Model& model, int frame_index);
  /// The sorted union of two dependency lists.
  static std::vector<int> Union(const std::vector<int>& a, const std::vector<int>& b);

 private:
  int num_rows_;
  bool floating_;
  bool depends_on_base_ = false;
  std::vector<int> raw_columns_;
};

}  // namespace wbp
