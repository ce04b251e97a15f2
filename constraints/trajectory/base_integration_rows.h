#pragma once
/// @file
/// The floating-base rows of backward Euler on the configuration manifold, written once as a
/// template on the scalar type (double, Jet1, Jet2 of constraints/second_order_jet.h) so that
/// their value, gradient and Hessian come from one formula.

#include <cmath>

#include "constraints/second_order_jet.h"

namespace wbp {
namespace base_integration {

/// Jet inputs: raw quaternion of q[k-1] (w, x, y, z), raw quaternion of q[k], w_B[k] (rad/s),
/// v_B[k] (m/s), h[k] (s).
inline constexpr int kNumInputs = 15;
inline constexpr int kQuatPrev = 0, kQuatNext = 4, kAngular = 8, kLinear = 11, kStep = 14;

/// c(s) = cos(sqrt(s) / 2) and k(s) = sin(sqrt(s) / 2) / sqrt(s) with their first and second
/// derivatives in s >= 0 (power series below s = 1, closed forms above): exp(theta / 2) as a
/// quaternion is (c(|theta|^2), k(|theta|^2) theta), smooth at theta = 0.
struct HalfAngleFunctions {
  double c, dc, ddc, k, dk, ddk;
};

inline HalfAngleFunctions HalfAngle(double s) {
  HalfAngleFunctions out{};
  if (s < 1.0) {
    // k(s) = sum_n (-1)^n s^n / (2^(2n+1) (2n+1)!), c(s) = sum_n (-1)^n s^n / (4^n (2n)!).
    double a = 0.5, b = 1.0;                           // coefficients of s^n in k and c
    double power = 1.0, power_1 = 0.0, power_2 = 0.0;  // s^n, s^(n-1), s^(n-2)
    for (int n = 0; n < 12; ++n) {
      out.k += a * power;
      out.c += b * power;
      out.dk += n * a * power_1;
      out.ddk += n * (n - 1) * a * power_2;
      power_2 = power_1;
      power_1 = power;
      power *= s;
      a *= -1.0 / (4.0 * (2 * n + 2) * (2 * n + 3));
      b *= -1.0 / (4.0 * (2 * n + 1) * (2 * n + 2));
    }
  } else {
    const double u = std::sqrt(s);
    out.c = std::cos(0.5 * u);
    out.k = std::sin(0.5 * u) / u;
    out.dk = (0.25 * out.c - 0.5 * out.k) / s;
    out.ddk = (-out.k / 16.0 - 1.5 * out.dk) / s;
  }
  out.dc = -0.25 * out.k;
  out.ddc = -0.25 * out.dk;
  return out;
}

/// f(x) from f, f' and f'' at x (a double is just f).
inline double ChainAt(double, double f, double, double) { return f; }
template <typename Jet>
Jet ChainAt(const Jet& x, double f, double df, double ddf) {
  return x.Chain(f, df, ddf);
}

/// Quaternion product a b, (w, x, y, z).
template <typename T>
void QuaternionProduct(const T* a, const T* b, T* out) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/// q / |q|.
template <typename T>
void Normalized(const T* q, T* out) {
  const T norm = Sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) out[i] = q[i] / norm;
}

/// The base rows of q[k] (-) (q[k-1] (+) v[k] h[k]) = 0 in a form that is simple to
/// differentiate twice, zero exactly when the Difference form is and of unit slope there:
///   out[0..2] (rad): 2 vec(conj(quat[k]) quat[k-1] exp(w_B h / 2)), base axes of q[k]
///                    (sign reversed when the two raw quaternions lie in opposite hemispheres);
///   out[3..5] (m):   -R_WB(quat[k-1]) v_B h, the part of p[k] - p[k-1] - R_WB v_B h that
///                    is not linear in the base positions (world axes).
/// Quaternions are normalised (results depend on them only through q / |q|, as FK).
template <typename T>
void BaseRows(const T* in, T* out) {
  T a[4], b[4];
  Normalized(in + kQuatPrev, a);
  Normalized(in + kQuatNext, b);
  const T& h = in[kStep];
  T theta[3];
  for (int i = 0; i < 3; ++i) theta[i] = in[kAngular + i] * h;
  const T s = theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2];
  const HalfAngleFunctions f = HalfAngle(ValueOf(s));
  const T c = ChainAt(s, f.c, f.dc, f.ddc);
  const T k = ChainAt(s, f.k, f.dk, f.ddk);
  const T e[4] = {c, k * theta[0], k * theta[1], k * theta[2]};
  const T b_conj[4] = {b[0], -b[1], -b[2], -b[3]};
  T ba[4], bae[4];
  QuaternionProduct(b_conj, a, ba);
  QuaternionProduct(ba, e, bae);
  for (int i = 0; i < 3; ++i) out[i] = 2.0 * bae[1 + i];
  // R(a) u = u + 2 w (v x u) + 2 v x (v x u), u = v_B h.
  T u[3];
  for (int i = 0; i < 3; ++i) u[i] = in[kLinear + i] * h;
  const T vxu[3] = {a[2] * u[2] - a[3] * u[1], a[3] * u[0] - a[1] * u[2],
                    a[1] * u[1] - a[2] * u[0]};
  const T vxvxu[3] = {a[2] * vxu[2] - a[3] * vxu[1], a[3] * vxu[0] - a[1] * vxu[2],
                      a[1] * vxu[1] - a[2] * vxu[0]};
  for (int i = 0; i < 3; ++i) out[3 + i] = -(u[i] + 2.0 * a[0] * vxu[i] + 2.0 * vxvxu[i]);
}

}  // namespace base_integration
}  // namespace wbp
