#pragma once
/// @file
/// A supernodal sparse LDL^T factorisation without pivoting, for symmetric matrices that are
/// quasi-definite or nearly so (IPOPT's regularised KKT systems): P K P^T = L D L^T with P a
/// fill-reducing ordering given by the caller, L unit lower triangular, D diagonal. Its inertia
/// is that of D (Sylvester's law); a zero pivot that no earlier pivot updated is perturbed
/// (kLdlZeroPivotPerturbation). Columns with the same sparsity below the diagonal are
/// grouped in supernodes, stored as dense column-major panels, and updated with dense
/// matrix products, left-looking; a panel is factorised in blocks of 32 columns. Products of
/// more than 5000 multiply-adds go to the BLAS' dgemm (OpenBLAS chooses kernels for the CPU at
/// run time), smaller ones to Eigen.
///
/// Every array lives in caller-owned storage of the sizes the analysis returns (an int array
/// for the structure, a double array for the factor), so the functions keep no state,
/// allocate nothing after the analysis, and may run in several threads on separate storage.
/// The matrix comes as triplets (row, column) of one triangle, 0-based or 1-based;
/// duplicates are summed.

#include <cstdint>

namespace wbp {

/// The storage sizes of one analysed matrix.
struct SupernodalLdlSizes {
  int n = 0;                       ///< Dimension.
  int nonzeros = 0;                ///< Triplets given.
  int supernodes = 0;              ///< Supernodes.
  std::int64_t row_indices = 0;    ///< Row indices of all panels.
  std::int64_t factor_values = 0;  ///< Entries of all panels (nnz(L) plus the diagonal blocks).
  std::int64_t nnz_l = 0;          ///< Nonzeros of L below the diagonal.
  double flops = 0.0;              ///< Multiply-adds of one factorisation (approximately).
  int max_columns = 0;             ///< Widest panel.
  int max_rows = 0;                ///< Tallest panel.
  std::int64_t ints = 0;           ///< Size of the int storage.
  std::int64_t reals = 0;  ///< Size of the double storage (the first `nonzeros` hold the values).
};

/// Computes the sizes for the triplets (irn[t], icn[t]) (with 1-based indices if
/// `one_based`) under the ordering `p` (p[k] = the original index of the k-th pivot). Returns
/// false for an index out of range or an invalid p.
bool AnalyzeSupernodalLdl(int n, int nonzeros, const int* irn, const int* icn, bool one_based,
                          const int* p, SupernodalLdlSizes* sizes);

/// Builds the structure into `structure` (sizes.ints ints), for the same arguments as the
/// analysis that gave `sizes`.
void BuildSupernodalLdl(int n, int nonzeros, const int* irn, const int* icn, bool one_based,
                        const int* p, const SupernodalLdlSizes& sizes, int* structure);

/// What a factorisation found.
struct LdlFactorization {
  bool singular = false;     ///< A pivot was zero, not finite or below the relative floor.
  bool not_finite = false;   ///< A value of K was NaN or infinite (singular is set too).
  int negative_pivots = 0;   ///< Negative entries of D (valid when not singular).
  int pivots_done = 0;       ///< Pivots factorised (n when not singular).
  int perturbed_pivots = 0;  ///< Zero pivots replaced (kLdlZeroPivotPerturbation).
};

/// Pivots with |d| <= this times the largest magnitude in their row of K count as zero.
inline constexpr double kLdlRelativePivotFloor = 1e-14;

/// A pivot that is exactly zero because no earlier pivot updated it (its diagonal in K is zero
/// and so are its entries left of the diagonal in the ordered matrix, or their updates) while
/// its row couples it to later pivots (the [0, a; a, x] case that needs a 2 x 2 pivot) becomes
/// this times the largest magnitude in its row, instead of making the factorisation singular.
/// K + E then has K's inertia when K is regular and its smallest eigenvalue magnitude exceeds
/// this; the solve is that of K + E (an error of order 1e-16 / 1e-10 relative, which iterative
/// refinement removes). A zero pivot after cancellation (rank deficiency) and a zero row are
/// still singular.
inline constexpr double kLdlZeroPivotPerturbation = 1e-10;

/// Factorises: `reals` holds the triplets' values in its first `nonzeros` entries (left
/// unchanged); the factor goes into the rest.
LdlFactorization FactorizeSupernodalLdl(const int* structure, double* reals);

/// Solves K x = rhs in place with the factor; `work` holds n + max_rows doubles.
void SolveSupernodalLdl(const int* structure, const double* reals, double* rhs, double* work);

}  // namespace wbp
