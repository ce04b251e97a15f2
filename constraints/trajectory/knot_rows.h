#pragma once
/// @file
/// KnotRows: a constraint block of a trajectory problem whose rows are written once, as a
/// templated function of a few local variables (kinematic 3-vectors of one posture and single
/// entries of vector blocks such as contact points, forces and torques), and whose exact
/// Jacobian and Hessian follow from that one function by forward-mode jets
/// (constraints/second_order_jet.h). The contact and gait types of constraints/trajectory/
/// are row groups (small classes with that function) evaluated through it.

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "constraints/kinematic_input.h"
#include "constraints/posture_kinematics.h"
#include "constraints/second_order_jet.h"
#include "constraints/tangent_hessian_map.h"
#include "constraints/tangent_jacobian_map.h"
#include "core/kinematics/spatial_algebra.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// One local variable taken from a bound vector block: `block` is the position among the
/// vector blocks (0 = the first block bound after the q block, if any), `offset` the entry.
struct LocalEntry {
  int block = 0;
  int offset = 0;
};

/// The shape of a KnotRows block. Local variables, in order: 3 per kinematic input (world
/// values of the input at the bound posture), then one per entry.
struct KnotRowsLayout {
  /// The model of the posture; needed if `inputs` is non-empty.
  std::shared_ptr<const Model> model;
  /// Kinematic 3-vectors of the posture bound first (binding position 0, size nq; its
  /// PostureKinematics is the constraint's one shared input). Empty: no posture is bound.
  std::vector<KinematicInput> inputs;
  /// Sizes of the vector blocks bound after the posture, in binding order.
  std::vector<int> block_sizes;
  /// The entries of those blocks the rows read (each at most once).
  std::vector<LocalEntry> entries;
  /// Row bounds (+-inf allowed) and names; sizes give the number of rows.
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  std::vector<std::string> row_names;
  /// True if the rows are affine in the entries (and there is no posture): no Hessian entries.
  bool linear = false;
};

/// The part of KnotRows that does not depend on the row function: structures, the posture
/// inputs and their derivatives, and the conversion of local derivatives to block outputs.
class KnotRowsBase : public ConstraintBlock {
 public:
  /// At most this many rows per block (stack buffers of the jets).
  static constexpr int kMaxRows = 16;

  /// @throws std::invalid_argument for an inconsistent layout (naming `name`).
  KnotRowsBase(std::string name, KnotRowsLayout layout);

  int num_rows() const final { return static_cast<int>(layout_.lower.size()); }
  std::vector<int> block_sizes() const final;
  Eigen::VectorXd lower_bounds() const final { return layout_.lower; }
  Eigen::VectorXd upper_bounds() const final { return layout_.upper; }
  std::string row_name(int row) const final;
  std::vector<SparsityPattern> jacobian_structure() const final;
  std::vector<SharedInput> shared_inputs() const final;
  std::unique_ptr<TermData> CreateData() const final;
  bool has_hessian() const final { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const final;

  int num_local() const { return num_inputs3_ + static_cast<int>(layout_.entries.size()); }
  const KnotRowsLayout& layout() const { return layout_; }

 protected:
  /// The per-binding workspace (sized at creation).
  struct Data : TermData {
    Eigen::VectorXd y;                 // local values
    Eigen::MatrixXd J_y;               // 3 inputs x nv
    Eigen::MatrixXd dg_dy;             // rows x 3 inputs
    Eigen::MatrixXd J_tangent;         // rows x nv
    Eigen::MatrixXd H_tangent;         // nv x nv
    Eigen::MatrixXd H_input;           // nv x nv
    Eigen::VectorXd gradient_tangent;  // nv
    Eigen::MatrixXd Gamma_J;           // 3 inputs x nv
    Eigen::MatrixXd mixed_tangent;     // entries x nv
    Eigen::MatrixXd mixed_raw;         // entries x nq
    Matrix6Xd J_frame;                 // 6 x nv
    Eigen::Matrix3Xd J_point;          // 3 x nv
  };

  /// Fills data.y (and, if `jacobian`, data.J_y) from the bound blocks and posture.
  void ReadLocals(const TermContext& x, Data& data, bool jacobian) const;
  /// Writes the Jacobian outputs from dg/dlocal: `dg(r, j)` for row r, local j.
  template <typename Derivative>
  void WriteJacobian(const TermContext& x, Data& data, const Derivative& dg,
                     const BlockOutputs& jacobian) const;
  /// Writes the Hessian outputs of a scalar phi(locals) with gradient gamma and Hessian
  /// Gamma (column-major, ld x ld) in the locals.
  void WriteHessian(const TermContext& x, Data& data, const double* gamma, const double* Gamma,
                    int ld, const BlockOutputs& hessian) const;

  bool has_posture() const { return !layout_.inputs.empty(); }
  int num_inputs3() const { return num_inputs3_; }

 private:
  void FinishPostureJacobian(const TermContext& x, Data& data,
                             Eigen::Ref<Eigen::VectorXd> out) const;

  KnotRowsLayout layout_;
  int num_inputs3_ = 0;
  int nv_ = 0;
  int nq_ = 0;
  std::unique_ptr<TangentJacobianMap> jacobian_map_;
  std::unique_ptr<TangentHessianMap> hessian_map_;
  /// Local indices (into entries) that read each vector block, in local order.
  std::vector<std::vector<int>> entries_of_block_;
  /// Hessian pairs of entries: for each declared entry-entry pattern, the (local row, local
  /// col) indices of its values in order.
  struct EntryPairs {
    std::vector<int> a, b;
  };
  std::vector<EntryPairs> entry_pairs_;
};

/// The most rows `Rows` writes: `Rows::kMaxRowCount` if it declares one, else
/// KnotRowsBase::kMaxRows (sizes the jets' stack buffers).
template <typename Rows, typename = void>
struct MaxRowsOf {
  static constexpr int value = KnotRowsBase::kMaxRows;
};
template <typename Rows>
struct MaxRowsOf<Rows, std::void_t<decltype(Rows::kMaxRowCount)>> {
  static constexpr int value = Rows::kMaxRowCount;
};

/// A KnotRows block with row function `Rows`: a class with
/// `template <typename T> void operator()(const T* y, T* out) const` writing num_rows values
/// from the num_local() local variables y (T = double, Jet1<N>, Jet2<N>), and
/// `static constexpr int kMaxLocals`, the most local variables it reads (and optionally
/// `kMaxRowCount`, the most rows). N >= num_local(). The jets live on the stack: a Hessian
/// evaluation holds N + max rows Jet2<N> (8.5 kB each for N = 32).
template <int N, typename Rows>
class KnotRows final : public KnotRowsBase {
 public:
  KnotRows(std::string name, KnotRowsLayout layout, Rows rows)
      : KnotRowsBase(std::move(name), std::move(layout)), rows_(std::move(rows)) {
    if (num_local() > N || num_rows() > kRows) {
      throw std::invalid_argument(this->name() + ": too many local variables or rows");
    }
  }

  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    Data& data = x.data<Data>();
    ReadLocals(x, data, jacobian != nullptr);
    const int n = num_local(), m = num_rows();
    if (!jacobian) {
      double y[N];
      double out[kRows];
      for (int j = 0; j < n; ++j) y[j] = data.y[j];
      rows_(y, out);
      for (int r = 0; r < m; ++r) g[r] = out[r];
      return;
    }
    using T = Jet1<N>;
    T y[N];
    T out[kRows];
    for (int j = 0; j < n; ++j) y[j] = T::Variable(data.y[j], j);
    rows_(y, out);
    for (int r = 0; r < m; ++r) g[r] = out[r].v;
    WriteJacobian(
        x, data, [&out](int r, int j) { return out[r].d[j]; }, *jacobian);
  }

  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override {
    if (layout().linear) return;
    Data& data = x.data<Data>();
    ReadLocals(x, data, has_posture());
    using T = Jet2<N>;
    T y[N];
    T out[kRows];
    const int n = num_local();
    for (int j = 0; j < n; ++j) y[j] = T::Variable(data.y[j], j);
    rows_(y, out);
    T weighted(0.0);
    for (int r = 0; r < num_rows(); ++r) weighted = weighted + lambda[r] * out[r];
    WriteHessian(x, data, weighted.d.data(), weighted.h.data(), N, hessian);
  }

  const Rows& rows() const { return rows_; }

 private:
  static constexpr int kRows = MaxRowsOf<Rows>::value;
  Rows rows_;
};

/// A KnotRows block with the smallest jet size (8, 16 or 32) that holds its local variables
/// (`Rows::kMaxLocals` bounds them at compile time; only sizes >= it are instantiated).
/// @throws std::invalid_argument for more local variables than that, more than 32, or more
/// than kMaxRows rows.
template <typename Rows>
std::shared_ptr<const ConstraintBlock> MakeKnotRows(std::string name, KnotRowsLayout layout,
                                                    Rows rows) {
  static_assert(Rows::kMaxLocals >= 1 && Rows::kMaxLocals <= 32, "at most 32 local variables");
  const int n =
      3 * static_cast<int>(layout.inputs.size()) + static_cast<int>(layout.entries.size());
  if (n > Rows::kMaxLocals) {
    throw std::invalid_argument(name + ": " + std::to_string(n) + " local variables, at most " +
                                std::to_string(Rows::kMaxLocals) + " are supported");
  }
  if constexpr (Rows::kMaxLocals <= 8) {
    return std::make_shared<KnotRows<8, Rows>>(std::move(name), std::move(layout), rows);
  } else if constexpr (Rows::kMaxLocals <= 16) {
    return std::make_shared<KnotRows<16, Rows>>(std::move(name), std::move(layout), rows);
  } else {
    return std::make_shared<KnotRows<32, Rows>>(std::move(name), std::move(layout), rows);
  }
}

template <typename Derivative>
void KnotRowsBase::WriteJacobian(const TermContext& x, Data& data, const Derivative& dg,
                                 const BlockOutputs& jacobian) const {
  const int m = num_rows();
  const int first = has_posture() ? 1 : 0;
  if (has_posture()) {
    for (int r = 0; r < m; ++r) {
      for (int j = 0; j < num_inputs3_; ++j) data.dg_dy(r, j) = dg(r, j);
    }
    FinishPostureJacobian(x, data, jacobian[0]);
  }
  for (size_t b = 0; b < entries_of_block_.size(); ++b) {
    auto values = jacobian[first + static_cast<int>(b)];
    const std::vector<int>& locals = entries_of_block_[b];
    int k = 0;
    for (int r = 0; r < m; ++r) {
      for (int e : locals) values[k++] = dg(r, num_inputs3_ + e);
    }
  }
}

}  // namespace wbp
