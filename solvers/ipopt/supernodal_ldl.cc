#include "solvers/ipopt/supernodal_ldl.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

// The BLAS routine dgemm (Fortran calling convention, 32-bit integers), from whichever BLAS
// libblas.so.3 resolves to (OpenBLAS picks its kernels for the CPU at run time).
extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const double* alpha, const double* a, const int* lda,
                       const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace wbp {
namespace {

// The int storage: a header, then arrays (every index in the permuted numbering unless said).
//   p (n), pinv (n): the ordering and its inverse (original numbering <-> pivot order)
//   slot (nonzeros): where triplet t is added in the panels' values
//   lo (nonzeros), hi (nonzeros): triplet t's permuted column and row (lo <= hi)
//   first (supernodes + 1): a supernode's first column; row_ptr, val_ptr (supernodes + 1)
//   rows (row_indices): a panel's rows: its own columns, then the rows below, increasing
//   super (n): a column's supernode; map (n): a row's place in the panel being updated
//   updated (n): whether a nonzero update reached a column's diagonal (during a factorisation)
//   rel (max_rows): where an update's rows go in the panel it updates
//   head, next, pos (supernodes): the left-looking update lists (which finished panels still
//     update a later one, and from which of their rows)
// The double storage: values (nonzeros) | panels (factor_values) | D (n) | row max (n) |
//   scale (n) |
//   update workspace: max_columns^2 + max_rows * max_columns
enum Header {
  kN,
  kNonzeros,
  kSupernodes,
  kMaxColumns,
  kMaxRows,
  kRowIndices,
  kFactorValues,
  kHeaderSize
};

struct Structure {
  int n, nonzeros, supernodes, max_columns, max_rows, row_indices, factor_values;
  const int *p, *pinv, *slot, *lo, *hi, *first, *row_ptr, *val_ptr, *rows, *super;
  int *map, *head, *next, *pos, *updated, *rel;
};

Structure View(const int* s) {
  Structure v;
  v.n = s[kN];
  v.nonzeros = s[kNonzeros];
  v.supernodes = s[kSupernodes];
  v.max_columns = s[kMaxColumns];
  v.max_rows = s[kMaxRows];
  v.row_indices = s[kRowIndices];
  v.factor_values = s[kFactorValues];
  const int* c = s + kHeaderSize;
  v.p = c;
  c += v.n;
  v.pinv = c;
  c += v.n;
  v.slot = c;
  c += v.nonzeros;
  v.lo = c;
  c += v.nonzeros;
  v.hi = c;
  c += v.nonzeros;
  v.first = c;
  c += v.supernodes + 1;
  v.row_ptr = c;
  c += v.supernodes + 1;
  v.val_ptr = c;
  c += v.supernodes + 1;
  v.rows = c;
  c += v.row_indices;
  v.super = c;
  c += v.n;
  int* m = const_cast<int*>(c);  // The workspace part of the caller's (non-const) storage.
  v.map = m;
  m += v.n;
  v.head = m;
  m += v.supernodes;
  v.next = m;
  m += v.supernodes;
  v.pos = m;
  m += v.supernodes;
  v.updated = m;
  m += v.n;
  v.rel = m;
  return v;
}

std::int64_t IntsNeeded(std::int64_t n, std::int64_t nonzeros, std::int64_t supernodes,
                        std::int64_t row_indices, std::int64_t max_rows) {
  return kHeaderSize + 2 * n + 3 * nonzeros + 3 * (supernodes + 1) + row_indices + 3 * n +
         3 * supernodes + max_rows;
}

// The symbolic factorisation, in vectors.
struct Symbolic {
  std::vector<int> pinv, lo, hi, first, row_ptr, val_ptr, rows, super, slot;
  std::int64_t nnz_l = 0, factor_values = 0;
  double flops = 0.0;
  int max_columns = 0, max_rows = 0;
};

bool ComputeSymbolic(int n, int nonzeros, const int* irn, const int* icn, bool one_based,
                     const int* p, Symbolic* out) {
  if (n < 1 || nonzeros < 0) return false;
  const int base = one_based ? 1 : 0;
  Symbolic& s = *out;
  s.pinv.assign(n, -1);
  for (int k = 0; k < n; ++k) {
    if (p[k] < 0 || p[k] >= n || s.pinv[p[k]] != -1) return false;
    s.pinv[p[k]] = k;
  }
  s.lo.resize(nonzeros);
  s.hi.resize(nonzeros);
  for (int t = 0; t < nonzeros; ++t) {
    const int i = irn[t] - base, j = icn[t] - base;
    if (i < 0 || i >= n || j < 0 || j >= n) return false;
    s.lo[t] = std::min(s.pinv[i], s.pinv[j]);
    s.hi[t] = std::max(s.pinv[i], s.pinv[j]);
  }
  // Row k's entries left of the diagonal (permuted), as lists.
  std::vector<int> adj_ptr(n + 1, 0), adj;
  for (int t = 0; t < nonzeros; ++t)
    if (s.lo[t] != s.hi[t]) ++adj_ptr[s.hi[t] + 1];
  for (int k = 0; k < n; ++k) adj_ptr[k + 1] += adj_ptr[k];
  adj.resize(adj_ptr[n]);
  {
    std::vector<int> fill(adj_ptr.begin(), adj_ptr.end() - 1);
    for (int t = 0; t < nonzeros; ++t)
      if (s.lo[t] != s.hi[t]) adj[fill[s.hi[t]]++] = s.lo[t];
  }
  // Elimination tree and column counts below the diagonal: row k of L is the union of the
  // tree paths from its entries up to k.
  std::vector<int> parent(n, -1), below(n, 0), flag(n, -1);
  for (int k = 0; k < n; ++k) {
    flag[k] = k;
    for (int a = adj_ptr[k]; a < adj_ptr[k + 1]; ++a) {
      for (int i = adj[a]; flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        ++below[i];
        flag[i] = k;
      }
    }
  }
  // Fundamental supernodes: column j joins j-1's when j is j-1's parent and their structures
  // agree.
  std::vector<int> fundamental_first(1, 0), fundamental_of(n);
  for (int j = 0; j < n; ++j) {
    if (j > 0 && !(parent[j - 1] == j && below[j - 1] == below[j] + 1))
      fundamental_first.push_back(j);
    fundamental_of[j] = static_cast<int>(fundamental_first.size()) - 1;
  }
  const int fundamentals = static_cast<int>(fundamental_first.size());
  fundamental_first.push_back(n);
  // Their rows below their columns, increasing (row k is met in increasing k by the same tree
  // walk).
  std::vector<int> below_ptr(fundamentals + 1, 0);
  for (int f = 0; f < fundamentals; ++f) {
    const int columns = fundamental_first[f + 1] - fundamental_first[f];
    below_ptr[f + 1] = below_ptr[f] + below[fundamental_first[f]] - (columns - 1);
  }
  std::vector<int> below_rows(below_ptr[fundamentals]);
  {
    std::vector<int> fill(below_ptr.begin(), below_ptr.end() - 1), last(fundamentals, -1);
    std::fill(flag.begin(), flag.end(), -1);
    for (int k = 0; k < n; ++k) {
      flag[k] = k;
      for (int a = adj_ptr[k]; a < adj_ptr[k + 1]; ++a) {
        for (int i = adj[a]; flag[i] != k; i = parent[i]) {
          flag[i] = k;
          const int f = fundamental_of[i];
          if (k >= fundamental_first[f + 1] && last[f] != k) {
            below_rows[fill[f]++] = k;
            last[f] = k;
          }
        }
      }
    }
    for (int f = 0; f < fundamentals; ++f)
      if (fill[f] != below_ptr[f + 1]) return false;  // Cannot happen; guards the layout.
  }
  // Relaxed supernodes (fewer, wider panels, at the price of explicit zeros): a run of
  // columns joins the next fundamental supernode when that is its parent and directly follows
  // it (AMD's ordering is postordered, so a node's last child does), and the zeros it adds
  // stay a small share of the merged panel (the thresholds of CHOLMOD's defaults: any share up
  // to 4 columns, 80 % up to 16, 10 % up to 48, 5 % beyond).
  auto accept = [](std::int64_t columns, double zero_share) {
    return columns <= 4 || (columns <= 16 && zero_share < 0.8) ||
           (columns <= 48 && zero_share < 0.1) || zero_share < 0.05;
  };
  std::vector<int> top;  // The last fundamental supernode of each relaxed one.
  s.first.clear();
  std::int64_t run_entries = 0;  // Entries of L (with the diagonal) in the open run.
  for (int f = 0; f < fundamentals; ++f) {
    const int f_first = fundamental_first[f], f_columns = fundamental_first[f + 1] - f_first;
    std::int64_t f_entries = 0;
    for (int j = f_first; j < f_first + f_columns; ++j) f_entries += below[j] + 1;
    bool merge = false;
    if (!s.first.empty() && parent[f_first - 1] == f_first) {
      const std::int64_t columns = f_first - s.first.back() + f_columns;
      const std::int64_t rows_below = below_ptr[f + 1] - below_ptr[f];
      const std::int64_t entries = columns * (columns + 1) / 2 + columns * rows_below;
      const double zero_share =
          static_cast<double>(entries - run_entries - f_entries) / static_cast<double>(entries);
      merge = accept(columns, zero_share);
    }
    if (merge) {
      top.back() = f;
      run_entries += f_entries;
    } else {
      s.first.push_back(f_first);
      top.push_back(f);
      run_entries = f_entries;
    }
  }
  const int supernodes = static_cast<int>(s.first.size());
  s.first.push_back(n);
  s.super.resize(n);
  for (int sn = 0; sn < supernodes; ++sn)
    for (int j = s.first[sn]; j < s.first[sn + 1]; ++j) s.super[j] = sn;
  s.row_ptr.assign(supernodes + 1, 0);
  s.val_ptr.assign(supernodes + 1, 0);
  std::int64_t rows_total = 0, values_total = 0;
  for (int sn = 0; sn < supernodes; ++sn) {
    const int columns = s.first[sn + 1] - s.first[sn];
    const int rows = columns + below_ptr[top[sn] + 1] - below_ptr[top[sn]];
    rows_total += rows;
    values_total += static_cast<std::int64_t>(rows) * columns;
    if (rows_total > std::numeric_limits<int>::max() ||
        values_total > std::numeric_limits<int>::max())
      return false;
    s.row_ptr[sn + 1] = static_cast<int>(rows_total);
    s.val_ptr[sn + 1] = static_cast<int>(values_total);
    s.max_columns = std::max(s.max_columns, columns);
    s.max_rows = std::max(s.max_rows, rows);
  }
  s.factor_values = values_total;
  s.nnz_l = 0;
  s.flops = 0.0;
  for (int j = 0; j < n; ++j) {
    s.nnz_l += below[j];
    s.flops += static_cast<double>(below[j]) * (below[j] + 3) / 2.0;
  }
  // The panels' rows: own columns, then the rows below the top fundamental supernode's
  // columns (a superset of every member's).
  s.rows.resize(rows_total);
  for (int sn = 0; sn < supernodes; ++sn) {
    int r = s.row_ptr[sn];
    for (int c = s.first[sn]; c < s.first[sn + 1]; ++c) s.rows[r++] = c;
    for (int b = below_ptr[top[sn]]; b < below_ptr[top[sn] + 1]; ++b) s.rows[r++] = below_rows[b];
  }
  // Where each triplet goes.
  s.slot.resize(nonzeros);
  for (int t = 0; t < nonzeros; ++t) {
    const int c = s.lo[t], r = s.hi[t], sn = s.super[c];
    const int columns = s.first[sn + 1] - s.first[sn];
    const int panel_rows = s.row_ptr[sn + 1] - s.row_ptr[sn];
    int local;
    if (r < s.first[sn + 1]) {
      local = r - s.first[sn];
    } else {
      const int* begin = s.rows.data() + s.row_ptr[sn] + columns;
      const int* end = s.rows.data() + s.row_ptr[sn + 1];
      const int* at = std::lower_bound(begin, end, r);
      if (at == end || *at != r) return false;  // Cannot happen; guards the layout.
      local = static_cast<int>(at - (s.rows.data() + s.row_ptr[sn]));
    }
    s.slot[t] = s.val_ptr[sn] + (c - s.first[sn]) * panel_rows + local;
  }
  return true;
}

void FillSizes(int n, int nonzeros, const Symbolic& s, SupernodalLdlSizes* sizes) {
  sizes->n = n;
  sizes->nonzeros = nonzeros;
  sizes->supernodes = static_cast<int>(s.first.size()) - 1;
  sizes->row_indices = static_cast<std::int64_t>(s.rows.size());
  sizes->factor_values = s.factor_values;
  sizes->nnz_l = s.nnz_l;
  sizes->flops = s.flops;
  sizes->max_columns = s.max_columns;
  sizes->max_rows = s.max_rows;
  sizes->ints = IntsNeeded(n, nonzeros, sizes->supernodes, sizes->row_indices, s.max_rows);
  sizes->reals = nonzeros + s.factor_values + 3 * static_cast<std::int64_t>(n) +
                 static_cast<std::int64_t>(s.max_columns) * s.max_columns +
                 static_cast<std::int64_t>(s.max_rows) * s.max_columns;
}

// Passes of the equilibration (each halves the distance of the rows' largest magnitudes from
// 1 in the log; 3 measured as good as more on the trajectory problems).
constexpr int kEquilibrationPasses = 3;

// Products C -= A B^T of more multiply-adds than this go to the BLAS' dgemm (whose kernels use
// the CPU's widest vectors, while Eigen is compiled for baseline x86-64); smaller ones stay in
// Eigen, which has less call overhead. Measured on the trajectory problems' KKT systems.
constexpr std::int64_t kBlasProductMultiplyAdds = 5000;

// Columns factorised together before the rest of a panel is updated with one product.
constexpr int kPanelBlockColumns = 32;

// What MultiplyTransposed does with C.
enum class Into { kSubtract, kOverwrite };

// C (rows x cols, leading dimension ldc) -= (or =) A (rows x depth, lda) * B^T (B: cols x
// depth, ldb), all column-major.
void MultiplyTransposed(Into into, int rows, int cols, int depth, const double* a, int lda,
                        const double* b, int ldb, double* c, int ldc) {
  if (rows <= 0 || cols <= 0) return;
  using Strided = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  using ConstStrided = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  Strided target(c, rows, cols, Eigen::OuterStride<>(ldc));
  if (depth <= 0) {
    if (into == Into::kOverwrite) target.setZero();
    return;
  }
  if (static_cast<std::int64_t>(rows) * cols * depth > kBlasProductMultiplyAdds) {
    const char no = 'N', transposed = 'T';
    const double alpha = into == Into::kSubtract ? -1.0 : 1.0;
    const double beta = into == Into::kSubtract ? 1.0 : 0.0;
    dgemm_(&no, &transposed, &rows, &cols, &depth, &alpha, a, &lda, b, &ldb, &beta, c, &ldc);
    return;
  }
  const ConstStrided a_map(a, rows, depth, Eigen::OuterStride<>(lda));
  const ConstStrided b_map(b, cols, depth, Eigen::OuterStride<>(ldb));
  if (into == Into::kSubtract) {
    target.noalias() -= a_map * b_map.transpose();
  } else {
    target.noalias() = a_map * b_map.transpose();
  }
}

using PanelMap = Eigen::Map<Eigen::MatrixXd>;
using ConstPanelMap = Eigen::Map<const Eigen::MatrixXd>;

}  // namespace

bool AnalyzeSupernodalLdl(int n, int nonzeros, const int* irn, const int* icn, bool one_based,
                          const int* p, SupernodalLdlSizes* sizes) {
  Symbolic s;
  if (!ComputeSymbolic(n, nonzeros, irn, icn, one_based, p, &s)) return false;
  FillSizes(n, nonzeros, s, sizes);
  return true;
}

void BuildSupernodalLdl(int n, int nonzeros, const int* irn, const int* icn, bool one_based,
                        const int* p, const SupernodalLdlSizes& sizes, int* structure) {
  Symbolic s;
  ComputeSymbolic(n, nonzeros, irn, icn, one_based, p, &s);
  int* h = structure;
  h[kN] = n;
  h[kNonzeros] = nonzeros;
  h[kSupernodes] = sizes.supernodes;
  h[kMaxColumns] = sizes.max_columns;
  h[kMaxRows] = sizes.max_rows;
  h[kRowIndices] = static_cast<int>(sizes.row_indices);
  h[kFactorValues] = static_cast<int>(sizes.factor_values);
  int* c = h + kHeaderSize;
  c = std::copy(p, p + n, c);
  c = std::copy(s.pinv.begin(), s.pinv.end(), c);
  c = std::copy(s.slot.begin(), s.slot.end(), c);
  c = std::copy(s.lo.begin(), s.lo.end(), c);
  c = std::copy(s.hi.begin(), s.hi.end(), c);
  c = std::copy(s.first.begin(), s.first.end(), c);
  c = std::copy(s.row_ptr.begin(), s.row_ptr.end(), c);
  c = std::copy(s.val_ptr.begin(), s.val_ptr.end(), c);
  c = std::copy(s.rows.begin(), s.rows.end(), c);
  std::copy(s.super.begin(), s.super.end(), c);
}

LdlFactorization FactorizeSupernodalLdl(const int* structure, double* reals) {
  const Structure v = View(structure);
  const int n = v.n;
  const double* values = reals;
  double* panels = reals + v.nonzeros;
  double* d = panels + v.factor_values;
  double* row_max = d + n;
  double* scale = row_max + n;
  double* work_scaled = scale + n;  // max_columns^2
  double* work_product = work_scaled + static_cast<std::int64_t>(v.max_columns) * v.max_columns;
  LdlFactorization result;

  // Symmetric equilibration (Ruiz's iteration in the max norm): the factorisation is of
  // S K S, whose rows have largest magnitudes near 1, with S diagonal and positive, so its
  // inertia is K's. Without pivoting this keeps pivots of rows in different units comparable.
  for (int t = 0; t < v.nonzeros; ++t) {
    if (!(std::abs(values[t]) <= std::numeric_limits<double>::max())) {
      result.singular = result.not_finite = true;
      return result;
    }
  }
  std::fill(scale, scale + n, 1.0);
  for (int pass = 0; pass < kEquilibrationPasses; ++pass) {
    std::fill(row_max, row_max + n, 0.0);
    for (int t = 0; t < v.nonzeros; ++t) {
      const double magnitude = std::abs(values[t]) * scale[v.lo[t]] * scale[v.hi[t]];
      row_max[v.lo[t]] = std::max(row_max[v.lo[t]], magnitude);
      row_max[v.hi[t]] = std::max(row_max[v.hi[t]], magnitude);
    }
    for (int k = 0; k < n; ++k)
      if (row_max[k] > 0.0) scale[k] /= std::sqrt(row_max[k]);
  }
  std::fill(panels, panels + v.factor_values, 0.0);
  std::fill(row_max, row_max + n, 0.0);
  for (int t = 0; t < v.nonzeros; ++t) {
    const double value = values[t] * scale[v.lo[t]] * scale[v.hi[t]];
    const double magnitude = std::abs(value);
    panels[v.slot[t]] += value;
    row_max[v.lo[t]] = std::max(row_max[v.lo[t]], magnitude);
    row_max[v.hi[t]] = std::max(row_max[v.hi[t]], magnitude);
  }
  std::fill(v.head, v.head + v.supernodes, -1);
  std::fill(v.updated, v.updated + n, 0);

  for (int s = 0; s < v.supernodes; ++s) {
    const int f = v.first[s], columns = v.first[s + 1] - f;
    const int panel_rows = v.row_ptr[s + 1] - v.row_ptr[s];
    const int* rows = v.rows + v.row_ptr[s];
    PanelMap panel(panels + v.val_ptr[s], panel_rows, columns);
    for (int i = 0; i < panel_rows; ++i) v.map[rows[i]] = i;

    // Updates from the finished panels whose rows reach into these columns.
    int u = v.head[s];
    v.head[s] = -1;
    while (u != -1) {
      const int u_next = v.next[u];
      const int u_first = v.first[u], u_columns = v.first[u + 1] - u_first;
      const int u_rows_total = v.row_ptr[u + 1] - v.row_ptr[u];
      const int* u_rows = v.rows + v.row_ptr[u];
      const int p0 = v.pos[u];
      int p1 = p0;
      while (p1 < u_rows_total && u_rows[p1] < f + columns) ++p1;
      const int r1 = p1 - p0, r2 = u_rows_total - p0;
      // Row ii of the update goes to row rel[ii] of this panel; rows ii < r1 are its columns,
      // so column jj of the update goes to column rel[jj]. A column's diagonal is updated
      // (nonzero) when its row of the source panel has a nonzero entry (D has none).
      const double* u_values = panels + v.val_ptr[u];
      bool contiguous = true;
      for (int ii = 0; ii < r2; ++ii) {
        v.rel[ii] = v.map[u_rows[p0 + ii]];
        contiguous = contiguous && v.rel[ii] == v.rel[0] + ii;
      }
      for (int jj = 0; jj < r1; ++jj) {
        for (int k = 0; k < u_columns; ++k) {
          if (u_values[static_cast<std::int64_t>(k) * u_rows_total + p0 + jj] != 0.0) {
            v.updated[f + v.rel[jj]] = 1;
            break;
          }
        }
      }
      ConstPanelMap u_panel(u_values, u_rows_total, u_columns);
      PanelMap scaled(work_scaled, r1, u_columns);
      scaled.noalias() = u_panel.middleRows(p0, r1) *
                         Eigen::Map<const Eigen::VectorXd>(d + u_first, u_columns).asDiagonal();
      if (contiguous) {
        // The update's rows are consecutive rows of this panel: subtracted in place.
        MultiplyTransposed(
            Into::kSubtract, r2, r1, u_columns, u_values + p0, u_rows_total, work_scaled, r1,
            panel.data() + static_cast<std::int64_t>(v.rel[0]) * panel_rows + v.rel[0], panel_rows);
      } else {
        MultiplyTransposed(Into::kOverwrite, r2, r1, u_columns, u_values + p0, u_rows_total,
                           work_scaled, r1, work_product, r2);
        for (int jj = 0; jj < r1; ++jj) {
          double* target = panel.data() + static_cast<std::int64_t>(v.rel[jj]) * panel_rows;
          const double* source = work_product + static_cast<std::int64_t>(jj) * r2;
          for (int ii = jj; ii < r2; ++ii) target[v.rel[ii]] -= source[ii];
        }
      }
      v.pos[u] = p1;
      if (p1 < u_rows_total) {
        const int t = v.super[u_rows[p1]];
        v.next[u] = v.head[t];
        v.head[t] = u;
      }
      u = u_next;
    }

    // The panel's own LDL^T in blocks of columns: each block column by column (left-looking
    // within the block), then the panel's later columns updated by the block at once.
    double* w = work_scaled;
    for (int j0 = 0; j0 < columns; j0 += kPanelBlockColumns) {
      const int j_end = std::min(columns, j0 + kPanelBlockColumns);
      for (int j = j0; j < j_end; ++j) {
        if (j > j0) {
          for (int k = j0; k < j; ++k) {
            w[k - j0] = d[f + k] * panel(j, k);
            if (w[k - j0] != 0.0) v.updated[f + j] = 1;
          }
          panel.col(j).segment(j, panel_rows - j).noalias() -=
              panel.block(j, j0, panel_rows - j, j - j0) *
              Eigen::Map<const Eigen::VectorXd>(w, j - j0);
        }
        double pivot = panel(j, j);
        if (pivot == 0.0 && !v.updated[f + j] && row_max[f + j] > 0.0) {
          // A zero diagonal that no earlier pivot updated (its entries left of the diagonal
          // are zero), while its row couples it to later pivots: the [0, a; a, x] case a 2 x 2
          // pivot would take. Perturbed instead of reported singular; IPOPT's iterative
          // refinement against the unperturbed matrix corrects the solve.
          pivot = kLdlZeroPivotPerturbation * row_max[f + j];
          ++result.perturbed_pivots;
        }
        if (!std::isfinite(pivot) || std::abs(pivot) <= kLdlRelativePivotFloor * row_max[f + j]) {
          result.singular = true;
          result.pivots_done = f + j;
          return result;
        }
        d[f + j] = pivot;
        if (pivot < 0.0) ++result.negative_pivots;
        panel.col(j).segment(j + 1, panel_rows - j - 1) /= pivot;
        panel(j, j) = 1.0;
      }
      const int block = j_end - j0, later = columns - j_end;
      if (later == 0) continue;
      // W = L(later columns, block) D(block); the later columns -= L(rows below, block) W^T.
      PanelMap scaled_block(work_product, later, block);
      scaled_block.noalias() = panel.block(j_end, j0, later, block) *
                               Eigen::Map<const Eigen::VectorXd>(d + f + j0, block).asDiagonal();
      for (int j = j_end; j < columns; ++j) {
        for (int k = j0; k < j_end; ++k) {
          if (panel(j, k) != 0.0) {
            v.updated[f + j] = 1;
            break;
          }
        }
      }
      MultiplyTransposed(Into::kSubtract, panel_rows - j_end, later, block,
                         panel.data() + static_cast<std::int64_t>(j0) * panel_rows + j_end,
                         panel_rows, work_product, later,
                         panel.data() + static_cast<std::int64_t>(j_end) * panel_rows + j_end,
                         panel_rows);
    }
    if (panel_rows > columns) {
      v.pos[s] = columns;
      const int t = v.super[rows[columns]];
      v.next[s] = v.head[t];
      v.head[t] = s;
    }
  }
  result.pivots_done = n;
  return result;
}

void SolveSupernodalLdl(const int* structure, const double* reals, double* rhs, double* work) {
  const Structure v = View(structure);
  const int n = v.n;
  const double* panels = reals + v.nonzeros;
  const double* d = panels + v.factor_values;
  const double* scale = d + 2 * n;
  double* x = work;
  double* gathered = work + n;
  for (int k = 0; k < n; ++k) x[k] = rhs[v.p[k]] * scale[k];
  // L y = b
  for (int s = 0; s < v.supernodes; ++s) {
    const int f = v.first[s], columns = v.first[s + 1] - f;
    const int panel_rows = v.row_ptr[s + 1] - v.row_ptr[s], below = panel_rows - columns;
    const int* rows = v.rows + v.row_ptr[s];
    ConstPanelMap panel(panels + v.val_ptr[s], panel_rows, columns);
    for (int j = 0; j < columns; ++j) {
      const double xj = x[f + j];
      for (int i = j + 1; i < columns; ++i) x[f + i] -= panel(i, j) * xj;
    }
    if (below > 0) {
      Eigen::Map<Eigen::VectorXd> g(gathered, below);
      g.noalias() = panel.bottomRows(below) * Eigen::Map<const Eigen::VectorXd>(x + f, columns);
      for (int i = 0; i < below; ++i) x[rows[columns + i]] -= g[i];
    }
  }
  // D z = y
  for (int k = 0; k < n; ++k) x[k] /= d[k];
  // L^T x = z
  for (int s = v.supernodes - 1; s >= 0; --s) {
    const int f = v.first[s], columns = v.first[s + 1] - f;
    const int panel_rows = v.row_ptr[s + 1] - v.row_ptr[s], below = panel_rows - columns;
    const int* rows = v.rows + v.row_ptr[s];
    ConstPanelMap panel(panels + v.val_ptr[s], panel_rows, columns);
    Eigen::Map<Eigen::VectorXd> xs(x + f, columns);
    if (below > 0) {
      Eigen::Map<Eigen::VectorXd> g(gathered, below);
      for (int i = 0; i < below; ++i) g[i] = x[rows[columns + i]];
      xs.noalias() -= panel.bottomRows(below).transpose() * g;
    }
    for (int j = columns - 1; j >= 0; --j) {
      double sum = 0.0;
      for (int i = j + 1; i < columns; ++i) sum += panel(i, j) * x[f + i];
      x[f + j] -= sum;
    }
  }
  for (int k = 0; k < n; ++k) rhs[v.p[k]] = x[k] * scale[k];
}

}  // namespace wbp
