// Forward-mode jet for the feather-stop equations of motion: value, gradient over the local coordinates
// and the first two derivatives along the trajectory (for the partial velocities and the bias acceleration).
#pragma once

// A quantity f(u, tau) where u are a blade point's local coordinates and tau the time along the
// trajectory u(tau) = u + u_dot tau (+ 1/2 u_ddot_prescribed tau^2) with the free accelerations zero.
// g[c] = df/du_c at tau = 0; d1 = df/dtau, d2 = d^2 f/dtau^2. For a point position R this gives the partial
// velocities J = dR/du, the velocity d1 and the velocity-dependent ("bias") acceleration d2 exactly.
// The entries are of scalar type S: double, or core/dual.hpp's Dual when the Jacobian of the equations
// with respect to the state is wanted (a jet of duals). The gradient lives on the stack, of capacity N
// (default: the largest local coordinate count); only the first n entries are meaningful (nothing is zero-filled), so a
// constant (n = 0) costs three scalars. Only the operations the kinematics need are provided.

#include <array>
#include <cmath>

#include "core/dual.hpp"

namespace ff::featherstop {

/// Local coordinates of a blade point: X0 Y0 Z0 theta_p psi_p psi_k beta_k and up to 17 blade modes.
inline constexpr int kMaxLocalCoordinates = 24;

/// The dual number of the Jacobian passes: state directions carried per pass.
inline constexpr int kJacobianDirections = 7;
using JacobianDual = Dual<kJacobianDirections>;

template <class S, int N = kMaxLocalCoordinates>
struct JetT {
  S v{0.0};   ///< value
  S d1{0.0};  ///< d/dtau
  S d2{0.0};  ///< d^2/dtau^2
  int n = 0;  ///< gradient entries in use
  std::array<S, N> g;  ///< d/du_c, c < n <= N (entries beyond n are not set)

  JetT() = default;
  explicit JetT(const S& value) : v(value) {}
  JetT(const S& value, int size) : v(value), n(size) {
    for (int c = 0; c < n; ++c) g[static_cast<std::size_t>(c)] = S(0.0);
  }
  /// d/du_c (zero beyond n).
  [[nodiscard]] S grad(int c) const { return c < n ? g[static_cast<std::size_t>(c)] : S(0.0); }
};
using Jet = JetT<double>;

namespace jet_detail {
// r.g = a.g op b.g over the union of the used entries; op2 for both, op1a / op1b for one side only.
template <class S, int N, class Both, class OnlyA, class OnlyB>
void combine(JetT<S, N>& r, const JetT<S, N>& a, const JetT<S, N>& b, Both both, OnlyA only_a, OnlyB only_b) {
  const int lo = a.n < b.n ? a.n : b.n;
  r.n = a.n > b.n ? a.n : b.n;
  for (int c = 0; c < lo; ++c) {
    const auto k = static_cast<std::size_t>(c);
    r.g[k] = both(a.g[k], b.g[k]);
  }
  if (a.n > lo)
    for (int c = lo; c < a.n; ++c) r.g[static_cast<std::size_t>(c)] = only_a(a.g[static_cast<std::size_t>(c)]);
  else
    for (int c = lo; c < b.n; ++c) r.g[static_cast<std::size_t>(c)] = only_b(b.g[static_cast<std::size_t>(c)]);
}
}  // namespace jet_detail

template <class S, int N>
JetT<S, N> operator+(const JetT<S, N>& a, const JetT<S, N>& b) {
  JetT<S, N> r(a.v + b.v);
  r.d1 = a.d1 + b.d1;
  r.d2 = a.d2 + b.d2;
  jet_detail::combine(
      r, a, b, [](const S& x, const S& y) { return x + y; }, [](const S& x) { return x; },
      [](const S& y) { return y; });
  return r;
}
template <class S, int N>
JetT<S, N> operator-(const JetT<S, N>& a, const JetT<S, N>& b) {
  JetT<S, N> r(a.v - b.v);
  r.d1 = a.d1 - b.d1;
  r.d2 = a.d2 - b.d2;
  jet_detail::combine(
      r, a, b, [](const S& x, const S& y) { return x - y; }, [](const S& x) { return x; },
      [](const S& y) { return -y; });
  return r;
}
template <class S, int N>
JetT<S, N> operator-(const JetT<S, N>& a) {
  JetT<S, N> r(-a.v);
  r.d1 = -a.d1;
  r.d2 = -a.d2;
  r.n = a.n;
  for (int c = 0; c < r.n; ++c) r.g[static_cast<std::size_t>(c)] = -a.g[static_cast<std::size_t>(c)];
  return r;
}
template <class S, int N>
JetT<S, N> operator*(const JetT<S, N>& a, const JetT<S, N>& b) {
  JetT<S, N> r(a.v * b.v);
  r.d1 = a.d1 * b.v + a.v * b.d1;
  r.d2 = a.d2 * b.v + 2.0 * (a.d1 * b.d1) + a.v * b.d2;
  const S av = a.v, bv = b.v;
  jet_detail::combine(
      r, a, b, [&](const S& x, const S& y) { return x * bv + av * y; }, [&](const S& x) { return x * bv; },
      [&](const S& y) { return av * y; });
  return r;
}
template <class S, int N>
JetT<S, N> operator*(double s, const JetT<S, N>& a) {
  JetT<S, N> r(s * a.v);
  r.d1 = s * a.d1;
  r.d2 = s * a.d2;
  r.n = a.n;
  for (int c = 0; c < r.n; ++c) r.g[static_cast<std::size_t>(c)] = s * a.g[static_cast<std::size_t>(c)];
  return r;
}
template <class S, int N>
JetT<S, N> operator*(const JetT<S, N>& a, double s) {
  return s * a;
}
template <class S, int N>
JetT<S, N> operator+(const JetT<S, N>& a, double s) {
  JetT<S, N> r = a;
  r.v += s;
  return r;
}
template <class S, int N>
JetT<S, N> operator+(double s, const JetT<S, N>& a) {
  return a + s;
}
template <class S, int N>
JetT<S, N> operator-(const JetT<S, N>& a, double s) {
  return a + (-s);
}
template <class S, int N>
JetT<S, N> operator-(double s, const JetT<S, N>& a) {
  return (-a) + s;
}
template <class S, int N>
JetT<S, N>& operator+=(JetT<S, N>& a, const JetT<S, N>& b) {
  return a = a + b;
}

/// f(a) for a scalar function with value f0, first derivative f1 and second derivative f2 at a.v.
template <class S, int N>
JetT<S, N> chain(const JetT<S, N>& a, const S& f0, const S& f1, const S& f2) {
  JetT<S, N> r(f0);
  r.d1 = f1 * a.d1;
  r.d2 = f1 * a.d2 + f2 * a.d1 * a.d1;
  r.n = a.n;
  for (int c = 0; c < r.n; ++c) r.g[static_cast<std::size_t>(c)] = f1 * a.g[static_cast<std::size_t>(c)];
  return r;
}
template <class S, int N>
JetT<S, N> sin(const JetT<S, N>& a) {
  using std::cos;
  using std::sin;
  using ff::cos;
  using ff::sin;
  const S s = sin(a.v), c = cos(a.v);
  return chain(a, s, c, -s);
}
template <class S, int N>
JetT<S, N> cos(const JetT<S, N>& a) {
  using std::cos;
  using std::sin;
  using ff::cos;
  using ff::sin;
  const S s = sin(a.v), c = cos(a.v);
  return chain(a, c, -s, -c);
}

/// The value of a scalar of either type (for branches on the value only).
using ff::value_of;
template <class S, int N>
double value_of(const JetT<S, N>& a) {
  return value_of(a.v);
}

}  // namespace ff::featherstop
