#include "tests/nlp/test_problems.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

namespace wbp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxDense = 8;
/// Fixed-capacity vectors/matrices: the dense helper terms evaluate without heap allocation.
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDense, 1>;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDense, kMaxDense>;

/// Concatenates the bound blocks into z.
SmallVector Gather(const TermContext& x) {
  int size = 0;
  for (int b = 0; b < x.size(); ++b) size += static_cast<int>(x[b].size());
  SmallVector z(size);
  int offset = 0;
  for (int b = 0; b < x.size(); ++b) {
    z.segment(offset, x[b].size()) = x[b];
    offset += static_cast<int>(x[b].size());
  }
  return z;
}

/// Dense Jacobian patterns, one per block, and lower-triangular Hessian patterns over every
/// block pair (a >= b).
std::vector<SparsityPattern> DenseJacobianStructure(int rows, const std::vector<int>& sizes) {
  std::vector<SparsityPattern> patterns;
  for (int size : sizes) patterns.push_back(SparsityPattern::Dense(rows, size));
  return patterns;
}
std::vector<HessianBlockPattern> DenseHessianStructure(const std::vector<int>& sizes) {
  std::vector<HessianBlockPattern> patterns;
  const int count = static_cast<int>(sizes.size());
  for (int a = 0; a < count; ++a)
    for (int b = 0; b <= a; ++b)
      patterns.push_back({a, b,
                          a == b ? SparsityPattern::LowerTriangle(sizes[a])
                                 : SparsityPattern::Dense(sizes[a], sizes[b])});
  return patterns;
}
/// Writes the full symmetric H (over z) into the patterns of DenseHessianStructure.
void ScatterHessian(const SmallMatrix& hessian, const std::vector<int>& sizes,
                    const BlockOutputs& outputs) {
  const int count = static_cast<int>(sizes.size());
  int pattern = 0;
  int offset_a = 0;
  for (int a = 0; a < count; ++a) {
    int offset_b = 0;
    for (int b = 0; b <= a; ++b) {
      auto values = outputs[pattern++];
      int k = 0;
      for (int r = 0; r < sizes[a]; ++r)
        for (int c = 0; c < (a == b ? r + 1 : sizes[b]); ++c)
          values[k++] = hessian(offset_a + r, offset_b + c);
      offset_b += sizes[b];
    }
    offset_a += sizes[a];
  }
}
void ScatterJacobian(const SmallMatrix& jacobian, const std::vector<int>& sizes,
                     const BlockOutputs& outputs) {
  int offset = 0;
  for (int b = 0; b < static_cast<int>(sizes.size()); ++b) {
    auto values = outputs[b];
    int k = 0;
    for (int r = 0; r < jacobian.rows(); ++r)
      for (int c = 0; c < sizes[b]; ++c) values[k++] = jacobian(r, offset + c);
    offset += sizes[b];
  }
}

/// A constraint given by dense functions of the concatenated blocks z (at most 8 entries).
class DenseConstraint : public ConstraintBlock {
 public:
  /// g(z) and, if non-null, dg/dz (rows x nz).
  using Function = std::function<void(const SmallVector& z, SmallVector* g, SmallMatrix* J)>;
  /// sum_i lambda_i d2g_i/dz2 (nz x nz, symmetric).
  using Hessian =
      std::function<void(const SmallVector& z, const SmallVector& lambda, SmallMatrix* H)>;

  DenseConstraint(std::string name, std::vector<int> sizes, Eigen::VectorXd lower,
                  Eigen::VectorXd upper, Function function, Hessian hessian)
      : ConstraintBlock(std::move(name)),
        sizes_(std::move(sizes)),
        lower_(std::move(lower)),
        upper_(std::move(upper)),
        function_(std::move(function)),
        hessian_(std::move(hessian)) {}

  int num_rows() const override { return static_cast<int>(lower_.size()); }
  std::vector<int> block_sizes() const override { return sizes_; }
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  std::vector<SparsityPattern> jacobian_structure() const override {
    return DenseJacobianStructure(num_rows(), sizes_);
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    const SmallVector z = Gather(x);
    SmallVector values(num_rows());
    SmallMatrix dense = SmallMatrix::Zero(num_rows(), z.size());
    function_(z, &values, jacobian ? &dense : nullptr);
    g = values;
    if (jacobian) ScatterJacobian(dense, sizes_, *jacobian);
  }
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override {
    return DenseHessianStructure(sizes_);
  }
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override {
    const SmallVector z = Gather(x);
    SmallMatrix dense = SmallMatrix::Zero(z.size(), z.size());
    hessian_(z, SmallVector(lambda), &dense);
    ScatterHessian(dense, sizes_, hessian);
  }

 private:
  std::vector<int> sizes_;
  Eigen::VectorXd lower_, upper_;
  Function function_;
  Hessian hessian_;
};

/// A cost given by dense functions of the concatenated blocks z.
class DenseCost : public CostTerm {
 public:
  /// f(z) and, if non-null, df/dz.
  using Function = std::function<double(const SmallVector& z, SmallVector* gradient)>;
  /// d2f/dz2 (unscaled; the term multiplies by sigma).
  using Hessian = std::function<void(const SmallVector& z, SmallMatrix* H)>;

  DenseCost(std::string name, std::vector<int> sizes, Function function, Hessian hessian)
      : CostTerm(std::move(name)),
        sizes_(std::move(sizes)),
        function_(std::move(function)),
        hessian_(std::move(hessian)) {}

  std::vector<int> block_sizes() const override { return sizes_; }
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override {
    const SmallVector z = Gather(x);
    SmallVector dense = SmallVector::Zero(z.size());
    const double value = function_(z, gradient ? &dense : nullptr);
    if (gradient) {
      int offset = 0;
      for (int b = 0; b < static_cast<int>(sizes_.size()); ++b) {
        (*gradient)[b] = dense.segment(offset, sizes_[b]);
        offset += sizes_[b];
      }
    }
    return value;
  }
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override {
    return DenseHessianStructure(sizes_);
  }
  void EvaluateHessian(const TermContext& x, double sigma,
                       const BlockOutputs& hessian) const override {
    const SmallVector z = Gather(x);
    SmallMatrix dense = SmallMatrix::Zero(z.size(), z.size());
    hessian_(z, &dense);
    dense *= sigma;
    ScatterHessian(dense, sizes_, hessian);
  }

 private:
  std::vector<int> sizes_;
  Function function_;
  Hessian hessian_;
};

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (double value : values) v[i++] = value;
  return v;
}

/// A one-block problem "x" with the given bounds and start.
BlockId AddSingleBlock(Problem* problem, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const Eigen::VectorXd& initial) {
  return problem->AddVariableBlock(VariableBlock::Bounded("x", lower, upper, initial));
}

// ---- Rotation helpers for the quaternion problem --------------------------------------------

/// R(q) by the homogeneous quadratic formula: a rotation for unit q, defined for any q.
Eigen::Matrix3d RotationFromRaw(const Eigen::Vector4d& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix3d r;
  r << w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
      w * w - x * x + y * y - z * z, 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x),
      w * w - x * x - y * y + z * z;
  return r;
}

// ---- Pendulum swing-up terms ----------------------------------------------------------------

constexpr double kGravityOverLength = 9.81;  // g / l with l = 1 m [1/s^2]
constexpr double kMaxTorque = 15.0;          // [N m] for unit mass and length

/// Trapezoidal dynamics between knots k and k+1 of the pendulum theta'' = u - (g/l) sin(theta):
///   theta1 - theta0 - dt/2 (omega0 + omega1) = 0
///   omega1 - omega0 - dt/2 (u0 - g/l sin theta0 + u1 - g/l sin theta1) = 0
class PendulumDynamics : public ConstraintBlock {
 public:
  PendulumDynamics(int interval, double dt)
      : ConstraintBlock("dynamics_" + std::to_string(interval)), dt_(dt) {}
  int num_rows() const override { return 2; }
  std::vector<int> block_sizes() const override { return {3, 3}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector2d::Zero(); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector2d::Zero(); }
  std::string row_name(int row) const override {
    return name() + (row == 0 ? "[theta]" : "[omega]");
  }
  std::vector<SparsityPattern> jacobian_structure() const override {
    // Per knot: (0, theta), (0, omega), (1, theta), (1, omega), (1, u).
    SparsityPattern pattern;
    pattern.Add(0, 0);
    pattern.Add(0, 1);
    pattern.Add(1, 0);
    pattern.Add(1, 1);
    pattern.Add(1, 2);
    return {pattern, pattern};
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    const auto k0 = x[0];
    const auto k1 = x[1];
    const double h = 0.5 * dt_;
    g[0] = k1[0] - k0[0] - h * (k0[1] + k1[1]);
    g[1] = k1[1] - k0[1] -
           h * (k0[2] - kGravityOverLength * std::sin(k0[0]) + k1[2] -
                kGravityOverLength * std::sin(k1[0]));
    if (!jacobian) return;
    auto j0 = (*jacobian)[0];
    auto j1 = (*jacobian)[1];
    j0[0] = -1.0;
    j0[1] = -h;
    j0[2] = h * kGravityOverLength * std::cos(k0[0]);
    j0[3] = -1.0;
    j0[4] = -h;
    j1[0] = 1.0;
    j1[1] = -h;
    j1[2] = h * kGravityOverLength * std::cos(k1[0]);
    j1[3] = 1.0;
    j1[4] = -h;
  }
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override {
    HessianBlockPattern p0{0, 0, {}}, p1{1, 1, {}};
    p0.pattern.Add(0, 0);
    p1.pattern.Add(0, 0);
    return {p0, p1};
  }
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override {
    const double h = 0.5 * dt_;
    hessian[0][0] = -lambda[1] * h * kGravityOverLength * std::sin(x[0][0]);
    hessian[1][0] = -lambda[1] * h * kGravityOverLength * std::sin(x[1][0]);
  }

 private:
  double dt_;
};

/// weight * u^2 for one knot.
class TorqueEffort : public CostTerm {
 public:
  TorqueEffort(int knot, double weight)
      : CostTerm("effort_" + std::to_string(knot)), weight_(weight) {}
  std::vector<int> block_sizes() const override { return {3}; }
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override {
    const double u = x[0][2];
    if (gradient) {
      auto g = (*gradient)[0];
      g[0] = 0.0;
      g[1] = 0.0;
      g[2] = 2.0 * weight_ * u;
    }
    return weight_ * u * u;
  }
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override {
    HessianBlockPattern p{0, 0, {}};
    p.pattern.Add(2, 2);
    return {p};
  }
  void EvaluateHessian(const TermContext& x, double sigma,
                       const BlockOutputs& hessian) const override {
    hessian[0][0] = 2.0 * sigma * weight_;
  }

 private:
  double weight_;
};

}  // namespace

TestProblem MakeHs071() {
  TestProblem test;
  test.name = "hs071";
  test.source = "Hock & Schittkowski (1981), problem 71";
  const Eigen::Vector2d lower(1, 1), upper(5, 5);
  const BlockId x01 = test.problem.AddVariableBlock(
      VariableBlock::Bounded("x01", lower, upper, Eigen::Vector2d(1, 5)));
  const BlockId x23 = test.problem.AddVariableBlock(
      VariableBlock::Bounded("x23", lower, upper, Eigen::Vector2d(5, 1)));
  const std::vector<int> sizes{2, 2};
  test.problem.AddConstraint(
      std::make_shared<DenseConstraint>(
          "product", sizes, Vec({25.0}), Vec({kInf}),
          [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
            (*g)[0] = z.prod();
            if (jacobian)
              for (int i = 0; i < 4; ++i) {
                double others = 1.0;
                for (int j = 0; j < 4; ++j)
                  if (j != i) others *= z[j];
                (*jacobian)(0, i) = others;
              }
          },
          [](const SmallVector& z, const SmallVector& lambda, SmallMatrix* hessian) {
            for (int i = 0; i < 4; ++i)
              for (int j = 0; j < 4; ++j) {
                if (i == j) continue;
                double others = 1.0;
                for (int k = 0; k < 4; ++k)
                  if (k != i && k != j) others *= z[k];
                (*hessian)(i, j) = lambda[0] * others;
              }
          }),
      {x01, x23});
  test.problem.AddConstraint(
      std::make_shared<DenseConstraint>(
          "sphere", sizes, Vec({40.0}), Vec({40.0}),
          [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
            (*g)[0] = z.squaredNorm();
            if (jacobian) jacobian->row(0) = 2.0 * z.transpose();
          },
          [](const SmallVector& z, const SmallVector& lambda, SmallMatrix* hessian) {
            hessian->diagonal().setConstant(2.0 * lambda[0]);
          }),
      {x01, x23});
  test.problem.AddCost(std::make_shared<DenseCost>(
                           "objective", sizes,
                           [](const SmallVector& z, SmallVector* gradient) {
                             const double s = z[0] + z[1] + z[2];
                             if (gradient) {
                               (*gradient)[0] = z[3] * s + z[0] * z[3];
                               (*gradient)[1] = z[0] * z[3];
                               (*gradient)[2] = z[0] * z[3] + 1.0;
                               (*gradient)[3] = z[0] * s;
                             }
                             return z[0] * z[3] * s + z[2];
                           },
                           [](const SmallVector& z, SmallMatrix* h) {
                             const double s = z[0] + z[1] + z[2];
                             (*h)(0, 0) = 2.0 * z[3];
                             (*h)(0, 1) = (*h)(1, 0) = z[3];
                             (*h)(0, 2) = (*h)(2, 0) = z[3];
                             (*h)(0, 3) = (*h)(3, 0) = s + z[0];
                             (*h)(1, 3) = (*h)(3, 1) = z[0];
                             (*h)(2, 3) = (*h)(3, 2) = z[0];
                           }),
                       {x01, x23});
  test.x_star = Vec({1.0, 4.74299963, 3.82114998, 1.37940829});
  test.f_star = 17.0140173;
  test.x_tolerance = 1e-5;  // The published x* has 8 digits; f* has 9 significant digits.
  test.f_tolerance = 1e-7;
  return test;
}

TestProblem MakeHs006() {
  TestProblem test;
  test.name = "hs006";
  test.source = "Hock & Schittkowski (1981), problem 6";
  const BlockId x = test.problem.AddVariableBlock(VariableBlock::Free("x", 2, Vec({-1.2, 1.0})));
  test.problem.AddConstraint(
      std::make_shared<DenseConstraint>(
          "parabola", std::vector<int>{2}, Vec({0.0}), Vec({0.0}),
          [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
            (*g)[0] = 10.0 * (z[1] - z[0] * z[0]);
            if (jacobian) {
              (*jacobian)(0, 0) = -20.0 * z[0];
              (*jacobian)(0, 1) = 10.0;
            }
          },
          [](const SmallVector& z, const SmallVector& lambda, SmallMatrix* hessian) {
            (*hessian)(0, 0) = -20.0 * lambda[0];
          }),
      {x});
  test.problem.AddCost(std::make_shared<DenseCost>(
                           "objective", std::vector<int>{2},
                           [](const SmallVector& z, SmallVector* gradient) {
                             if (gradient) {
                               (*gradient)[0] = -2.0 * (1.0 - z[0]);
                               (*gradient)[1] = 0.0;
                             }
                             return (1.0 - z[0]) * (1.0 - z[0]);
                           },
                           [](const SmallVector& z, SmallMatrix* h) { (*h)(0, 0) = 2.0; }),
                       {x});
  test.x_star = Vec({1.0, 1.0});
  test.f_star = 0.0;
  test.x_tolerance = 1e-4;  // f is flat (quadratic) near x*: |x - x*| ~ sqrt(f tolerance).
  test.f_tolerance = 1e-8;
  return test;
}

TestProblem MakeHs007() {
  TestProblem test;
  test.name = "hs007";
  test.source = "Hock & Schittkowski (1981), problem 7";
  const BlockId x = test.problem.AddVariableBlock(VariableBlock::Free("x", 2, Vec({2.0, 2.0})));
  test.problem.AddConstraint(
      std::make_shared<DenseConstraint>(
          "curve", std::vector<int>{2}, Vec({4.0}), Vec({4.0}),
          [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
            const double a = 1.0 + z[0] * z[0];
            (*g)[0] = a * a + z[1] * z[1];
            if (jacobian) {
              (*jacobian)(0, 0) = 4.0 * z[0] * a;
              (*jacobian)(0, 1) = 2.0 * z[1];
            }
          },
          [](const SmallVector& z, const SmallVector& lambda, SmallMatrix* hessian) {
            (*hessian)(0, 0) = lambda[0] * (4.0 + 12.0 * z[0] * z[0]);
            (*hessian)(1, 1) = 2.0 * lambda[0];
          }),
      {x});
  test.problem.AddCost(std::make_shared<DenseCost>(
                           "objective", std::vector<int>{2},
                           [](const SmallVector& z, SmallVector* gradient) {
                             const double a = 1.0 + z[0] * z[0];
                             if (gradient) {
                               (*gradient)[0] = 2.0 * z[0] / a;
                               (*gradient)[1] = -1.0;
                             }
                             return std::log(a) - z[1];
                           },
                           [](const SmallVector& z, SmallMatrix* h) {
                             const double a = 1.0 + z[0] * z[0];
                             (*h)(0, 0) = 2.0 * (1.0 - z[0] * z[0]) / (a * a);
                           }),
                       {x});
  test.x_star = Vec({0.0, std::sqrt(3.0)});
  test.f_star = -std::sqrt(3.0);
  test.x_tolerance = 1e-5;
  test.f_tolerance = 1e-8;
  return test;
}

TestProblem MakeHs021() {
  TestProblem test;
  test.name = "hs021";
  test.source = "Hock & Schittkowski (1981), problem 21";
  const BlockId x =
      AddSingleBlock(&test.problem, Vec({2.0, -50.0}), Vec({50.0, 50.0}), Vec({-1.0, -1.0}));
  test.problem.AddConstraint(std::make_shared<DenseConstraint>(
                                 "linear", std::vector<int>{2}, Vec({10.0}), Vec({kInf}),
                                 [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
                                   (*g)[0] = 10.0 * z[0] - z[1];
                                   if (jacobian) {
                                     (*jacobian)(0, 0) = 10.0;
                                     (*jacobian)(0, 1) = -1.0;
                                   }
                                 },
                                 [](const SmallVector&, const SmallVector&, SmallMatrix*) {}),
                             {x});
  test.problem.AddCost(std::make_shared<DenseCost>(
                           "objective", std::vector<int>{2},
                           [](const SmallVector& z, SmallVector* gradient) {
                             if (gradient) {
                               (*gradient)[0] = 0.02 * z[0];
                               (*gradient)[1] = 2.0 * z[1];
                             }
                             return 0.01 * z[0] * z[0] + z[1] * z[1] - 100.0;
                           },
                           [](const SmallVector&, SmallMatrix* h) {
                             (*h)(0, 0) = 0.02;
                             (*h)(1, 1) = 2.0;
                           }),
                       {x});
  test.x_star = Vec({2.0, 0.0});
  test.f_star = -99.96;
  test.x_tolerance = 1e-5;
  test.f_tolerance = 1e-8;
  return test;
}

TestProblem MakeHs035() {
  TestProblem test;
  test.name = "hs035";
  test.source = "Hock & Schittkowski (1981), problem 35";
  const BlockId x = AddSingleBlock(&test.problem, Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Constant(kInf), Vec({0.5, 0.5, 0.5}));
  test.problem.AddConstraint(std::make_shared<DenseConstraint>(
                                 "linear", std::vector<int>{3}, Vec({-kInf}), Vec({3.0}),
                                 [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
                                   (*g)[0] = z[0] + z[1] + 2.0 * z[2];
                                   if (jacobian) *jacobian << 1.0, 1.0, 2.0;
                                 },
                                 [](const SmallVector&, const SmallVector&, SmallMatrix*) {}),
                             {x});
  test.problem.AddCost(
      std::make_shared<DenseCost>(
          "objective", std::vector<int>{3},
          [](const SmallVector& z, SmallVector* gradient) {
            if (gradient) {
              (*gradient)[0] = -8.0 + 4.0 * z[0] + 2.0 * z[1] + 2.0 * z[2];
              (*gradient)[1] = -6.0 + 4.0 * z[1] + 2.0 * z[0];
              (*gradient)[2] = -4.0 + 2.0 * z[2] + 2.0 * z[0];
            }
            return 9.0 - 8.0 * z[0] - 6.0 * z[1] - 4.0 * z[2] + 2.0 * z[0] * z[0] +
                   2.0 * z[1] * z[1] + z[2] * z[2] + 2.0 * z[0] * z[1] + 2.0 * z[0] * z[2];
          },
          [](const SmallVector&, SmallMatrix* h) { *h << 4, 2, 2, 2, 4, 0, 2, 0, 2; }),
      {x});
  test.x_star = Vec({4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0});
  test.f_star = 1.0 / 9.0;
  test.x_tolerance = 1e-5;
  test.f_tolerance = 1e-8;
  return test;
}

TestProblem MakeDiskRosenbrock() {
  TestProblem test;
  test.name = "disk_rosenbrock";
  test.source = "MathWorks, 'Solve a Constrained Nonlinear Problem' (fmincon tutorial)";
  const BlockId x = test.problem.AddVariableBlock(VariableBlock::Free("x", 2, Vec({0.0, 0.0})));
  test.problem.AddConstraint(
      std::make_shared<DenseConstraint>(
          "disk", std::vector<int>{2}, Vec({-kInf}), Vec({1.0}),
          [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
            (*g)[0] = z.squaredNorm();
            if (jacobian) jacobian->row(0) = 2.0 * z.transpose();
          },
          [](const SmallVector&, const SmallVector& lambda, SmallMatrix* hessian) {
            hessian->diagonal().setConstant(2.0 * lambda[0]);
          }),
      {x});
  test.problem.AddCost(std::make_shared<DenseCost>(
                           "rosenbrock", std::vector<int>{2},
                           [](const SmallVector& z, SmallVector* gradient) {
                             const double a = z[1] - z[0] * z[0];
                             if (gradient) {
                               (*gradient)[0] = -400.0 * a * z[0] - 2.0 * (1.0 - z[0]);
                               (*gradient)[1] = 200.0 * a;
                             }
                             return 100.0 * a * a + (1.0 - z[0]) * (1.0 - z[0]);
                           },
                           [](const SmallVector& z, SmallMatrix* h) {
                             (*h)(0, 0) = 1200.0 * z[0] * z[0] - 400.0 * z[1] + 2.0;
                             (*h)(0, 1) = (*h)(1, 0) = -400.0 * z[0];
                             (*h)(1, 1) = 200.0;
                           }),
                       {x});
  test.x_star = Vec({0.7864151541, 0.6176983126});
  test.f_star = 0.04567480872;
  test.x_tolerance = 1e-5;
  test.f_tolerance = 1e-8;
  return test;
}

TestProblem MakeQuaternionAlignment() {
  TestProblem test;
  test.name = "quaternion_alignment";
  test.source = "Wahba's problem; closed-form optimum by SVD (Markley 1988)";
  // Reference vectors a_i, observations b_i = R_true a_i + fixed perturbations, weights w_i.
  const Eigen::Matrix3d r_true =
      Eigen::AngleAxisd(2.0, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const std::vector<Eigen::Vector3d> a{
      {1.0, 0.0, 0.0}, {0.0, 1.0, 0.5}, {0.3, -0.2, 1.0}, {-0.5, 0.8, 0.1}};
  const std::vector<Eigen::Vector3d> noise{
      {0.01, -0.02, 0.0}, {0.0, 0.015, -0.01}, {-0.02, 0.0, 0.01}, {0.005, 0.01, -0.015}};
  const std::vector<double> weights{1.0, 0.5, 2.0, 1.0};
  std::vector<Eigen::Vector3d> b;
  double constant = 0.0;
  Eigen::Matrix3d attitude_profile = Eigen::Matrix3d::Zero();  // B = sum w b a'
  for (size_t i = 0; i < a.size(); ++i) {
    b.push_back(r_true * a[i] + noise[i]);
    constant += weights[i] * (a[i].squaredNorm() + b[i].squaredNorm());
    attitude_profile += weights[i] * b[i] * a[i].transpose();
  }
  // s(q) = sum w b' R(q) a = q' K q (R(q) is a homogeneous quadratic): K by polarization.
  auto s = [&](const Eigen::Vector4d& q) {
    return (attitude_profile.transpose() * RotationFromRaw(q)).trace();
  };
  Eigen::Matrix4d k;
  for (int i = 0; i < 4; ++i) k(i, i) = s(Eigen::Vector4d::Unit(i));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j)
      k(i, j) = k(j, i) =
          0.5 * (s(Eigen::Vector4d::Unit(i) + Eigen::Vector4d::Unit(j)) - k(i, i) - k(j, j));

  VariableBlock q = VariableBlock::Free("q", 4, Vec({1.0, 0.0, 0.0, 0.0}));
  q.unit_quaternions = {0};
  const BlockId id = test.problem.AddVariableBlock(q);
  const Eigen::Matrix<double, 4, 4> k_fixed = k;
  test.problem.AddCost(std::make_shared<DenseCost>(
                           "alignment", std::vector<int>{4},
                           [k_fixed, constant](const SmallVector& z, SmallVector* gradient) {
                             const Eigen::Vector4d qz = z;
                             if (gradient) *gradient = -4.0 * k_fixed * qz;
                             return constant - 2.0 * qz.dot(k_fixed * qz);
                           },
                           [k_fixed](const SmallVector&, SmallMatrix* h) { *h = -4.0 * k_fixed; }),
                       {id});

  // Closed form: B = U S V', R* = U diag(1, 1, det(U) det(V)) V'.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(attitude_profile,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d(1.0, 1.0, svd.matrixU().determinant() * svd.matrixV().determinant());
  const Eigen::Matrix3d r_star = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  Eigen::Quaterniond q_star(r_star);
  if (q_star.w() < 0) q_star.coeffs() *= -1.0;
  test.x_star = Vec({q_star.w(), q_star.x(), q_star.y(), q_star.z()});
  test.f_star = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    test.f_star += weights[i] * (r_star * a[i] - b[i]).squaredNorm();
  test.x_tolerance = 1e-5;
  test.f_tolerance = 1e-8;
  return test;
}

TestProblem MakeInfeasible() {
  TestProblem test;
  test.name = "infeasible";
  test.source = "constructed: the unit disk and the half plane x0 + x1 >= 3 do not meet";
  test.expected = ExpectedOutcome::kInfeasible;
  const BlockId x = test.problem.AddVariableBlock(VariableBlock::Free("x", 2));
  test.problem.AddConstraint(
      std::make_shared<DenseConstraint>(
          "disk", std::vector<int>{2}, Vec({-kInf}), Vec({1.0}),
          [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
            (*g)[0] = z.squaredNorm();
            if (jacobian) jacobian->row(0) = 2.0 * z.transpose();
          },
          [](const SmallVector&, const SmallVector& lambda, SmallMatrix* hessian) {
            hessian->diagonal().setConstant(2.0 * lambda[0]);
          }),
      {x});
  test.problem.AddConstraint(std::make_shared<DenseConstraint>(
                                 "half_plane", std::vector<int>{2}, Vec({3.0}), Vec({kInf}),
                                 [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
                                   (*g)[0] = z[0] + z[1];
                                   if (jacobian) *jacobian << 1.0, 1.0;
                                 },
                                 [](const SmallVector&, const SmallVector&, SmallMatrix*) {}),
                             {x});
  test.problem.AddCost(
      std::make_shared<DenseCost>(
          "norm", std::vector<int>{2},
          [](const SmallVector& z, SmallVector* gradient) {
            if (gradient) *gradient = 2.0 * z;
            return z.squaredNorm();
          },
          [](const SmallVector&, SmallMatrix* h) { h->diagonal().setConstant(2.0); }),
      {x});
  return test;
}

TestProblem MakeNanEvaluation() {
  TestProblem test;
  test.name = "nan_evaluation";
  test.source = "constructed: sqrt outside its domain";
  test.expected = ExpectedOutcome::kNumericalError;
  const BlockId x = test.problem.AddVariableBlock(VariableBlock::Free("x", 1, Vec({4.0})));
  test.problem.AddConstraint(
      std::make_shared<DenseConstraint>(
          "sqrt_domain", std::vector<int>{1}, Vec({-1.0}), Vec({kInf}),
          [](const SmallVector& z, SmallVector* g, SmallMatrix* jacobian) {
            (*g)[0] = std::sqrt(z[0]);  // NaN for z < 0.
            if (jacobian) (*jacobian)(0, 0) = 0.5 / std::sqrt(z[0]);
          },
          [](const SmallVector& z, const SmallVector& lambda, SmallMatrix* hessian) {
            (*hessian)(0, 0) = -0.25 * lambda[0] * std::pow(z[0], -1.5);
          }),
      {x});
  test.problem.AddCost(std::make_shared<DenseCost>(
                           "objective", std::vector<int>{1},
                           [](const SmallVector& z, SmallVector* gradient) {
                             if (gradient) (*gradient)[0] = 2.0 * (z[0] + 1.0);
                             return (z[0] + 1.0) * (z[0] + 1.0);
                           },
                           [](const SmallVector&, SmallMatrix* h) { (*h)(0, 0) = 2.0; }),
                       {x});
  return test;
}

TestProblem MakePendulumSwingUp(int num_knots, double duration) {
  if (num_knots < 2 || !(duration > 0.0))
    throw std::invalid_argument("MakePendulumSwingUp: need num_knots >= 2 and duration > 0, got " +
                                std::to_string(num_knots) + " and " + std::to_string(duration));
  TestProblem test;
  test.name = "pendulum_swing_up";
  test.source = "constructed: minimum-effort pendulum swing-up, trapezoidal collocation";
  test.expected = ExpectedOutcome::kFeasibleOnly;
  const double dt = duration / (num_knots - 1);
  const double pi = std::acos(-1.0);
  std::vector<BlockId> knots;
  for (int k = 0; k < num_knots; ++k) {
    const double s = static_cast<double>(k) / (num_knots - 1);
    Eigen::Vector3d lower(-kInf, -kInf, -kMaxTorque), upper(kInf, kInf, kMaxTorque);
    if (k == 0) lower.head<2>() = upper.head<2>() = Eigen::Vector2d(0.0, 0.0);
    if (k == num_knots - 1) lower.head<2>() = upper.head<2>() = Eigen::Vector2d(pi, 0.0);
    const Eigen::Vector3d initial(pi * s, pi / duration, 0.0);
    knots.push_back(test.problem.AddVariableBlock(
        VariableBlock::Bounded("knot_" + std::to_string(k), lower, upper, initial)));
  }
  for (int k = 0; k + 1 < num_knots; ++k)
    test.problem.AddConstraint(std::make_shared<PendulumDynamics>(k, dt), {knots[k], knots[k + 1]});
  for (int k = 0; k < num_knots; ++k) {
    const double weight = (k == 0 || k == num_knots - 1) ? 0.5 * dt : dt;
    test.problem.AddCost(std::make_shared<TorqueEffort>(k, weight), {knots[k]});
  }
  return test;
}

std::vector<std::string> TestProblemNames() {
  return {"hs071",
          "hs006",
          "hs007",
          "hs021",
          "hs035",
          "disk_rosenbrock",
          "quaternion_alignment",
          "infeasible",
          "nan_evaluation",
          "pendulum_swing_up"};
}

TestProblem MakeTestProblem(const std::string& name) {
  if (name == "hs071") return MakeHs071();
  if (name == "hs006") return MakeHs006();
  if (name == "hs007") return MakeHs007();
  if (name == "hs021") return MakeHs021();
  if (name == "hs035") return MakeHs035();
  if (name == "disk_rosenbrock") return MakeDiskRosenbrock();
  if (name == "quaternion_alignment") return MakeQuaternionAlignment();
  if (name == "infeasible") return MakeInfeasible();
  if (name == "nan_evaluation") return MakeNanEvaluation();
  if (name == "pendulum_swing_up") return MakePendulumSwingUp();
  std::string known;
  for (const std::string& candidate : TestProblemNames())
    known += (known.empty() ? "" : ", ") + candidate;
  throw std::invalid_argument("MakeTestProblem: unknown problem '" + name + "' (known: " + known +
                              ")");
}

Eigen::VectorXd NormalizeQuaternions(const TestProblem& test, const Eigen::VectorXd& x) {
  Eigen::VectorXd normalized = x;
  for (BlockId id = 0; id < test.problem.num_blocks(); ++id)
    for (int offset : test.problem.block(id).unit_quaternions) {
      const int o = test.problem.block_offset(id) + offset;
      if (o + 4 <= normalized.size()) normalized.segment<4>(o).normalize();
    }
  return normalized;
}

double DistanceToOptimum(const TestProblem& test, const Eigen::VectorXd& x) {
  if (x.size() != test.x_star.size())
    throw std::invalid_argument("DistanceToOptimum: x has size " + std::to_string(x.size()) +
                                ", x_star " + std::to_string(test.x_star.size()));
  Eigen::VectorXd difference = x - test.x_star;
  for (BlockId id = 0; id < test.problem.num_blocks(); ++id)
    for (int offset : test.problem.block(id).unit_quaternions) {
      const int o = test.problem.block_offset(id) + offset;
      const Eigen::Vector4d same = x.segment<4>(o) - test.x_star.segment<4>(o);
      const Eigen::Vector4d flipped = x.segment<4>(o) + test.x_star.segment<4>(o);
      difference.segment<4>(o) =
          same.lpNorm<Eigen::Infinity>() <= flipped.lpNorm<Eigen::Infinity>() ? same : flipped;
    }
  return difference.lpNorm<Eigen::Infinity>();
}

}  // namespace wbp::testing
