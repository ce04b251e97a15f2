#pragma once
/// @file
/// Forward-mode derivative numbers over N inputs, for the small outer functions of constraint
/// rows (angles, log maps, ratios of kinematic 3-vectors): `Jet1<N>` carries a value and its
/// gradient, `Jet2<N>` also its Hessian. Written once as a template on the scalar type, a row
/// function gives its value (double), its exact gradient (Jet1) and its exact Hessian (Jet2).
/// Fixed sizes only: no heap allocation.

#include <Eigen/Core>
#include <cmath>

namespace wbp {

/// A value with its gradient along N inputs.
template <int N>
struct Jet1 {
  using Vector = Eigen::Matrix<double, N, 1>;
  double v = 0.0;
  Vector d = Vector::Zero();

  Jet1() = default;
  Jet1(double value) : v(value) {}  // NOLINT: constants convert implicitly
  /// Input `index` with value `value` (gradient e_index).
  static Jet1 Variable(double value, int index) {
    Jet1 x(value);
    x.d[index] = 1.0;
    return x;
  }
  /// f(x) from f, f' and f'' at x.v (f'' is unused at first order).
  Jet1 Chain(double f, double df, double /*ddf*/) const {
    Jet1 out(f);
    out.d = df * d;
    return out;
  }
};

/// A value with its gradient and Hessian along N inputs.
template <int N>
struct Jet2 {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  double v = 0.0;
  Vector d = Vector::Zero();
  Matrix h = Matrix::Zero();

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: constants convert implicitly
  static Jet2 Variable(double value, int index) {
    Jet2 x(value);
    x.d[index] = 1.0;
    return x;
  }
  Jet2 Chain(double f, double df, double ddf) const {
    Jet2 out(f);
    out.d = df * d;
    out.h = df * h;
    out.h.noalias() += ddf * d * d.transpose();
    return out;
  }
};

/// Value of a double or a jet.
inline double ValueOf(double x) { return x; }
template <int N>
double ValueOf(const Jet1<N>& x) {
  return x.v;
}
template <int N>
double ValueOf(const Jet2<N>& x) {
  return x.v;
}

// ---- Jet1 arithmetic ----
template <int N>
Jet1<N> operator+(const Jet1<N>& a, const Jet1<N>& b) {
  Jet1<N> out(a.v + b.v);
  out.d = a.d + b.d;
  return out;
}
template <int N>
Jet1<N> operator-(const Jet1<N>& a, const Jet1<N>& b) {
  Jet1<N> out(a.v - b.v);
  out.d = a.d - b.d;
  return out;
}
template <int N>
Jet1<N> operator-(const Jet1<N>& a) {
  Jet1<N> out(-a.v);
  out.d = -a.d;
  return out;
}
template <int N>
Jet1<N> operator*(const Jet1<N>& a, const Jet1<N>& b) {
  Jet1<N> out(a.v * b.v);
  out.d = b.v * a.d + a.v * b.d;
  return out;
}
template <int N>
Jet1<N> operator/(const Jet1<N>& a, const Jet1<N>& b) {
  return a * b.Chain(1.0 / b.v, -1.0 / (b.v * b.v), 0.0);
}
template <int N>
Jet1<N> operator+(const Jet1<N>& a, double b) {
  Jet1<N> out = a;
  out.v += b;
  return out;
}
template <int N>
Jet1<N> operator+(double b, const Jet1<N>& a) {
  return a + b;
}
template <int N>
Jet1<N> operator-(const Jet1<N>& a, double b) {
  return a + (-b);
}
template <int N>
Jet1<N> operator-(double b, const Jet1<N>& a) {
  return (-a) + b;
}
template <int N>
Jet1<N> operator*(const Jet1<N>& a, double b) {
  Jet1<N> out(a.v * b);
  out.d = b * a.d;
  return out;
}
template <int N>
Jet1<N> operator*(double b, const Jet1<N>& a) {
  return a * b;
}
template <int N>
Jet1<N> operator/(const Jet1<N>& a, double b) {
  return a * (1.0 / b);
}

// ---- Jet2 arithmetic ----
template <int N>
Jet2<N> operator+(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> out(a.v + b.v);
  out.d = a.d + b.d;
  out.h = a.h + b.h;
  return out;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> out(a.v - b.v);
  out.d = a.d - b.d;
  out.h = a.h - b.h;
  return out;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a) {
  Jet2<N> out(-a.v);
  out.d = -a.d;
  out.h = -a.h;
  return out;
}
template <int N>
Jet2<N> operator*(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> out(a.v * b.v);
  out.d = b.v * a.d + a.v * b.d;
  out.h = b.v * a.h + a.v * b.h;
  out.h.noalias() += a.d * b.d.transpose();
  out.h.noalias() += b.d * a.d.transpose();
  return out;
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, const Jet2<N>& b) {
  return a * b.Chain(1.0 / b.v, -1.0 / (b.v * b.v), 2.0 / (b.v * b.v * b.v));
}
template <int N>
Jet2<N> operator+(const Jet2<N>& a, double b) {
  Jet2<N> out = a;
  out.v += b;
  return out;
}
template <int N>
Jet2<N> operator+(double b, const Jet2<N>& a) {
  return a + b;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, double b) {
  return a + (-b);
}
template <int N>
Jet2<N> operator-(double b, const Jet2<N>& a) {
  return (-a) + b;
}
template <int N>
Jet2<N> operator*(const Jet2<N>& a, double b) {
  Jet2<N> out(a.v * b);
  out.d = b * a.d;
  out.h = b * a.h;
  return out;
}
template <int N>
Jet2<N> operator*(double b, const Jet2<N>& a) {
  return a * b;
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, double b) {
  return a * (1.0 / b);
}

// ---- functions (double overloads so one template serves all three scalar types) ----
inline double Sqrt(double x) { return std::sqrt(x); }
template <typename Jet>
Jet Sqrt(const Jet& x) {
  const double s = std::sqrt(x.v);
  return x.Chain(s, 0.5 / s, -0.25 / (s * x.v));
}

inline double Atan2(double y, double x) { return std::atan2(y, x); }

/// atan2(y, x) with its exact first and second derivatives (undefined only at y = x = 0).
template <int N>
Jet1<N> Atan2(const Jet1<N>& y, const Jet1<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Jet1<N> out(std::atan2(y.v, x.v));
  if (r2 > 0.0) out.d = (x.v / r2) * y.d - (y.v / r2) * x.d;
  return out;
}
template <int N>
Jet2<N> Atan2(const Jet2<N>& y, const Jet2<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Jet2<N> out(std::atan2(y.v, x.v));
  if (!(r2 > 0.0)) return out;
  const double r4 = r2 * r2;
  const double t_y = x.v / r2, t_x = -y.v / r2;
  const double t_xx = 2.0 * x.v * y.v / r4, t_yy = -t_xx, t_xy = (y.v * y.v - x.v * x.v) / r4;
  out.d = t_y * y.d + t_x * x.d;
  out.h = t_y * y.h + t_x * x.h;
  out.h.noalias() += t_xx * x.d * x.d.transpose();
  out.h.noalias() += t_yy * y.d * y.d.transpose();
  out.h.noalias() += t_xy * (x.d * y.d.transpose() + y.d * x.d.transpose());
  return out;
}

/// A 3-vector of scalars (double or jets) with the few operations row functions need.
template <typename T>
struct Vec3 {
  T x, y, z;
  T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
template <typename T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
/// s a for a constant s.
template <typename T>
Vec3<T> Scaled(double s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <typename T>
Vec3<T> operator*(const T& s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <typename T>
T Dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// A constant vector as a vector of scalars T.
template <typename T>
Vec3<T> Constant3(const Eigen::Vector3d& a) {
  return {T(a.x()), T(a.y()), T(a.z())};
}

}  // namespace wbp
