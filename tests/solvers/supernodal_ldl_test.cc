#include "solvers/ipopt/supernodal_ldl.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace wbp {
namespace {

// One triangle of a symmetric matrix as triplets, possibly with duplicates (summed).
struct Triplets {
  int n = 0;
  std::vector<int> rows, columns;
  std::vector<double> values;
  void Add(int i, int j, double value) {
    rows.push_back(i);
    columns.push_back(j);
    values.push_back(value);
  }
  Eigen::MatrixXd Dense() const {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
    for (size_t t = 0; t < values.size(); ++t) {
      k(rows[t], columns[t]) += values[t];
      if (rows[t] != columns[t]) k(columns[t], rows[t]) += values[t];
    }
    return k;
  }
};

// A KKT-like quasi-definite matrix [H, J^T; J, -delta I] with a block-banded (time-stepping)
// structure: `stages` stages of `block` primal variables and `block` / 2 rows each, each row
// touching its stage and the previous one; H is positive definite, so the inertia is
// (primal, rows, 0). Entries are split in two duplicates at random and the triangle given is
// chosen at random per entry.
Triplets MakeKkt(int stages, int block, double delta, std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const int rows_per_stage = block / 2;
  const int primal = stages * block, n = primal + stages * rows_per_stage;
  Triplets t;
  t.n = n;
  auto add = [&](int i, int j, double value) {
    if (i != j && (*rng)() % 2 == 0) std::swap(i, j);
    if ((*rng)() % 3 == 0) {
      t.Add(i, j, 0.5 * value);
      t.Add(i, j, 0.5 * value);
    } else {
      t.Add(i, j, value);
    }
  };
  for (int s = 0; s < stages; ++s) {
    // H: a diagonally dominant block per stage, coupled to the next stage.
    for (int a = 0; a < block; ++a) {
      const int i = s * block + a;
      add(i, i, 2.0 * block + 1.0 + uniform(*rng));
      for (int b = 0; b < a; ++b) add(i, s * block + b, uniform(*rng));
      if (s > 0) add(i, (s - 1) * block + a, 0.5 * uniform(*rng));
    }
    for (int r = 0; r < rows_per_stage; ++r) {
      const int row = primal + s * rows_per_stage + r;
      add(row, row, -delta);
      for (int a = 0; a < block; ++a) {
        add(row, s * block + a, uniform(*rng));
        if (s > 0 && a % 2 == 0) add(row, (s - 1) * block + a, uniform(*rng));
      }
    }
  }
  return t;
}

std::vector<int> RandomOrdering(int n, std::mt19937* rng) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  std::shuffle(p.begin(), p.end(), *rng);
  return p;
}

std::vector<int> IdentityOrdering(int n) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  return p;
}

// Analysis, structure, factorisation; reals[0..nonzeros) hold the values.
struct Factored {
  SupernodalLdlSizes sizes;
  std::vector<int> structure;
  std::vector<double> reals;
  LdlFactorization result;
};

Factored Factor(const Triplets& t, const std::vector<int>& p, bool one_based = false) {
  Factored f;
  std::vector<int> rows = t.rows, columns = t.columns;
  if (one_based) {
    for (int& i : rows) ++i;
    for (int& j : columns) ++j;
  }
  const int nonzeros = static_cast<int>(t.values.size());
  EXPECT_TRUE(AnalyzeSupernodalLdl(t.n, nonzeros, rows.data(), columns.data(), one_based, p.data(),
                                   &f.sizes));
  f.structure.assign(f.sizes.ints, -7);
  BuildSupernodalLdl(t.n, nonzeros, rows.data(), columns.data(), one_based, p.data(), f.sizes,
                     f.structure.data());
  f.reals.assign(f.sizes.reals, std::numeric_limits<double>::quiet_NaN());
  std::copy(t.values.begin(), t.values.end(), f.reals.begin());
  f.result = FactorizeSupernodalLdl(f.structure.data(), f.reals.data());
  return f;
}

Eigen::VectorXd Solve(const Factored& f, const Eigen::VectorXd& b) {
  Eigen::VectorXd x = b;
  std::vector<double> work(f.sizes.n + f.sizes.max_rows);
  SolveSupernodalLdl(f.structure.data(), f.reals.data(), x.data(), work.data());
  return x;
}

int NegativeEigenvalues(const Eigen::MatrixXd& k) {
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues();
  return static_cast<int>((eigenvalues.array() < 0.0).count());
}

TEST(SupernodalLdlTest, SolvesQuasiDefiniteKktUnderEveryOrderingWithItsInertia) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 6; ++trial) {
    const Triplets t = MakeKkt(/*stages=*/5 + trial, /*block=*/6, /*delta=*/1e-6, &rng);
    const Eigen::MatrixXd k = t.Dense();
    const int negative = NegativeEigenvalues(k);
    for (const std::vector<int>& p :
         {IdentityOrdering(t.n), RandomOrdering(t.n, &rng), RandomOrdering(t.n, &rng)}) {
      const Factored f = Factor(t, p, /*one_based=*/trial % 2 == 1);
      ASSERT_FALSE(f.result.singular) << "trial " << trial;
      EXPECT_EQ(f.result.pivots_done, t.n);
      EXPECT_EQ(f.result.negative_pivots, negative) << "trial " << trial;
      const Eigen::VectorXd b = Eigen::VectorXd::Random(t.n);
      const Eigen::VectorXd x = Solve(f, b);
      EXPECT_LT((k * x - b).norm(), 1e-9 * b.norm() * k.norm()) << "trial " << trial;
    }
  }
}

TEST(SupernodalLdlTest, FactorsWidePanelsAndLargeUpdatesWithTheirInertia) {
  // Stages of 70 coupled variables: panels wider than a column block (32) and updates larger
  // than the products kept in Eigen (5000 multiply-adds), which go to the BLAS; under a
  // random ordering the fill makes them larger still.
  std::mt19937 rng(13);
  const Triplets t = MakeKkt(/*stages=*/3, /*block=*/70, /*delta=*/1e-6, &rng);
  const Eigen::MatrixXd k = t.Dense();
  const int negative = NegativeEigenvalues(k);
  for (const std::vector<int>& p : {IdentityOrdering(t.n), RandomOrdering(t.n, &rng)}) {
    const Factored f = Factor(t, p);
    EXPECT_GT(f.sizes.max_columns, 2 * 32);
    ASSERT_FALSE(f.result.singular);
    EXPECT_EQ(f.result.negative_pivots, negative);
    EXPECT_EQ(f.result.perturbed_pivots, 0);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(t.n);
    EXPECT_LT((k * Solve(f, b) - b).norm(), 1e-9 * b.norm() * k.norm());
  }
}

TEST(SupernodalLdlTest, ReportsAPivotCancelledByAnEarlierColumnBlockAsSingular) {
  // One dense panel of 41 columns (every entry given, most of them explicit zeros): variables
  // A (0-30) and B (32-39) with H = I, a constraint row X (31) touching every variable of A,
  // and Y (40), the same row again (rank-deficient). Y's pivot is 0 - 31 - 1 * (-31) * 1 = 0
  // exactly; every update it got came from the first column block (0-31), none from its own
  // (B's columns and Y's entries there are zero). Singular, not perturbed as a pivot no
  // earlier pivot updated.
  const int n = 41, x_row = 31, y_row = 40;
  auto in_a = [](int i) { return i < 31; };
  Triplets t;
  t.n = n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      double value = 0.0;
      if (i == j && i != x_row && i != y_row) value = 1.0;
      if ((i == x_row || i == y_row) && in_a(j)) value = 1.0;
      t.Add(i, j, value);
    }
  }
  const Factored f = Factor(t, IdentityOrdering(n));
  ASSERT_EQ(f.sizes.supernodes, 1);
  EXPECT_TRUE(f.result.singular);
  EXPECT_EQ(f.result.pivots_done, y_row);
  EXPECT_EQ(f.result.perturbed_pivots, 0);
}

TEST(SupernodalLdlTest, GroupsColumnsOfTheSameStructureInSupernodes) {
  std::mt19937 rng(3);
  const Triplets t = MakeKkt(8, 6, 1e-6, &rng);
  const Factored f = Factor(t, IdentityOrdering(t.n));
  // The dense diagonal blocks of H make columns of equal structure: fewer panels than
  // columns, and one at least as wide as a block.
  EXPECT_LT(f.sizes.supernodes, t.n);
  EXPECT_GE(f.sizes.max_columns, 6);
  EXPECT_GE(f.sizes.factor_values, f.sizes.nnz_l + t.n);
}

TEST(SupernodalLdlTest, CountsTheNegativePivotsOfAnIndefiniteMatrix) {
  // Indefinite, not quasi-definite, but factorisable without pivoting: its leading minors are
  // nonzero. Inertia (2, 2).
  Triplets t;
  t.n = 4;
  t.Add(0, 0, 2.0);
  t.Add(1, 0, 1.0);
  t.Add(1, 1, -3.0);
  t.Add(2, 1, 0.5);
  t.Add(2, 2, 1.0);
  t.Add(3, 0, 0.25);
  t.Add(3, 3, -1.0);
  const Factored f = Factor(t, IdentityOrdering(4));
  ASSERT_FALSE(f.result.singular);
  EXPECT_EQ(f.result.negative_pivots, NegativeEigenvalues(t.Dense()));
  EXPECT_EQ(f.result.negative_pivots, 2);
  const Eigen::VectorXd b = Eigen::Vector4d(1.0, -2.0, 3.0, 0.5);
  EXPECT_LT((t.Dense() * Solve(f, b) - b).norm(), 1e-12);
}

TEST(SupernodalLdlTest, PerturbsZeroPivotsThatNoEarlierPivotUpdated) {
  // [H, J^T; J, 0] with the constraint rows ordered first: each row's zero diagonal is a pivot
  // before any of its variables (what a 2 x 2 pivot would pair). The matrix is regular, with
  // inertia (primal, rows); the factorisation perturbs the rows' pivots and keeps it.
  std::mt19937 rng(11);
  const Triplets t = MakeKkt(/*stages=*/4, /*block=*/6, /*delta=*/0.0, &rng);
  const int primal = 4 * 6, rows = t.n - primal;
  std::vector<int> p(t.n);
  for (int i = 0; i < rows; ++i) p[i] = primal + i;
  for (int i = 0; i < primal; ++i) p[rows + i] = i;
  const Factored f = Factor(t, p);
  ASSERT_FALSE(f.result.singular);
  EXPECT_EQ(f.result.perturbed_pivots, rows);
  const Eigen::MatrixXd k = t.Dense();
  EXPECT_EQ(f.result.negative_pivots, NegativeEigenvalues(k));
  EXPECT_EQ(f.result.negative_pivots, rows);
  // The solve is that of the perturbed matrix; iterative refinement against K (as IPOPT does)
  // converges to K's solution.
  const Eigen::VectorXd b = Eigen::VectorXd::Random(t.n);
  Eigen::VectorXd x = Solve(f, b);
  for (int step = 0; step < 3; ++step) x += Solve(f, b - k * x);
  EXPECT_LT((k * x - b).norm(), 1e-10 * b.norm() * k.norm());
  // Without the perturbation's cause (the rows ordered after their variables) none is needed.
  const Factored natural = Factor(t, IdentityOrdering(t.n));
  ASSERT_FALSE(natural.result.singular);
  EXPECT_EQ(natural.result.perturbed_pivots, 0);
}

TEST(SupernodalLdlTest, ReportsSingularMatrices) {
  // A constraint row repeated, without regularisation: rank-deficient.
  Triplets t;
  t.n = 4;
  t.Add(0, 0, 1.0);
  t.Add(1, 1, 1.0);
  t.Add(2, 0, 1.0);
  t.Add(2, 1, 1.0);
  t.Add(3, 0, 1.0);
  t.Add(3, 1, 1.0);
  const Factored f = Factor(t, IdentityOrdering(4));
  // The repeated row's pivot cancels to zero after nonzero updates: singular, not perturbed.
  EXPECT_TRUE(f.result.singular);
  EXPECT_LT(f.result.pivots_done, 4);
  EXPECT_EQ(f.result.perturbed_pivots, 0);
  // An empty row and column.
  Triplets empty;
  empty.n = 2;
  empty.Add(0, 0, 1.0);
  EXPECT_TRUE(Factor(empty, IdentityOrdering(2)).result.singular);
}

TEST(SupernodalLdlTest, ReportsNonFiniteValuesAsSingular) {
  std::mt19937 rng(5);
  Triplets t = MakeKkt(3, 4, 1e-6, &rng);
  t.values[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(Factor(t, IdentityOrdering(t.n)).result.singular);
  EXPECT_TRUE(Factor(t, IdentityOrdering(t.n)).result.not_finite);
  t.values[3] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(Factor(t, IdentityOrdering(t.n)).result.singular);
}

TEST(SupernodalLdlTest, RejectsIndicesOutOfRangeAndInvalidOrderings) {
  SupernodalLdlSizes sizes;
  const int rows[] = {0, 2}, columns[] = {0, 1};
  const std::vector<int> identity = IdentityOrdering(2);
  EXPECT_FALSE(AnalyzeSupernodalLdl(2, 2, rows, columns, false, identity.data(), &sizes));
  const int rows_ok[] = {0, 1}, columns_ok[] = {0, 1};
  EXPECT_FALSE(AnalyzeSupernodalLdl(2, 2, rows_ok, columns_ok, true, identity.data(), &sizes))
      << "index 0 in one-based input";
  const int repeated[] = {1, 1};
  EXPECT_FALSE(AnalyzeSupernodalLdl(2, 2, rows_ok, columns_ok, false, repeated, &sizes));
  EXPECT_TRUE(AnalyzeSupernodalLdl(2, 2, rows_ok, columns_ok, false, identity.data(), &sizes));
}

TEST(SupernodalLdlTest, RefactorisesNewValuesOnTheSameStructure) {
  std::mt19937 rng(11);
  const Triplets t = MakeKkt(6, 5, 1e-4, &rng);
  Factored f = Factor(t, RandomOrdering(t.n, &rng));
  ASSERT_FALSE(f.result.singular);
  // New values (a larger regularisation of the rows, a scaled H) in the same storage.
  Triplets changed = t;
  for (size_t i = 0; i < changed.values.size(); ++i) {
    if (changed.rows[i] == changed.columns[i]) {
      changed.values[i] = changed.values[i] < 0.0 ? -0.1 : 3.0 * changed.values[i];
    }
  }
  std::copy(changed.values.begin(), changed.values.end(), f.reals.begin());
  f.result = FactorizeSupernodalLdl(f.structure.data(), f.reals.data());
  ASSERT_FALSE(f.result.singular);
  const Eigen::MatrixXd k = changed.Dense();
  EXPECT_EQ(f.result.negative_pivots, NegativeEigenvalues(k));
  const Eigen::VectorXd b = Eigen::VectorXd::Random(t.n);
  EXPECT_LT((k * Solve(f, b) - b).norm(), 1e-10 * b.norm() * k.norm());
}

}  // namespace
}  // namespace wbp
