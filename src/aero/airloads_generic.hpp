// The blade-strip (eqs. 66-79), wing-strip (eqs. 96-107) and airfoil-table formulas written once for any
// scalar type (double, or core/dual.hpp's Dual for exact Jacobians); the double APIs call these.
#pragma once

// Branches (table brackets, clamps, the stall factor's breaks) are taken on the value.

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "aero/airfoil_table.hpp"
#include "aero/blade_strip.hpp"
#include "aero/wing_strip.hpp"
#include "core/dual.hpp"
#include "core/interpolation.hpp"
#include "core/units.hpp"

namespace ff::aero::generic {

using std::atan2;
using std::cos;
using std::hypot;
using std::sin;
using ff::atan2;
using ff::cos;
using ff::hypot;
using ff::sin;
using ff::value_of;

/// An angle in degrees wrapped into [-180, 180) (a shift by whole turns, so its derivative is kept).
template <class T>
T wrapped_deg(const T& a_deg) {
  if constexpr (std::is_same_v<T, double>) return wrap_alpha_deg(a_deg);
  else return a_deg + (wrap_alpha_deg(value_of(a_deg)) - value_of(a_deg));
}

/// |(x, y)| of a velocity (eqs. 66, 100): the square root of the sum of squares for doubles (no overflow at
/// airspeeds; libm's hypot costs several times more), hypot for duals (its derivative is defined at rest).
template <class T>
T magnitude(const T& x, const T& y) {
  if constexpr (std::is_same_v<T, double>) return std::sqrt(x * x + y * y);
  else return hypot(x, y);
}

/// Where a point sits on one axis of a grid: the interval i (x[i] <= x < x[i+1]) and the fraction t in it,
/// the query clamped to the axis's range (its derivative dropped outside). A one-entry axis has i = 0, t = 0.
template <class T>
struct AxisPoint {
  std::size_t i = 0;
  T t{0.0};
};
/// bracket(x, q)'s interval (x[i] <= q < x[i+1], i at most n - 2; n - 2 for NaN) for q in [x.front(),
/// x.back()]: a first guess in proportion along the axis, then a walk to the interval. Much shorter than
/// the binary search on the tables' axes (uniform pieces: the Figure 11 alpha list is 10-deg steps with
/// 1-deg steps from -9 to 20 deg, so the walk is a few entries); called per strip and right-hand side.
inline std::size_t bracket_in_range(const std::vector<double>& x, double q) {
  const std::size_t last = x.size() - 2;  // the last interval
  const double guess = (q - x.front()) / (x.back() - x.front()) * static_cast<double>(last + 1);
  std::size_t i = guess > 0.0 ? std::min(static_cast<std::size_t>(guess), last) : 0;  // NaN: 0, then walks to last
  while (i > 0 && q < x[i]) --i;
  while (i < last && !(q < x[i + 1])) ++i;
  return i;
}

/// bracket_in_range's interval walked from a previous interval `hint` instead of the proportional guess:
/// the walk ends on the one interval holding q (the last for NaN) wherever it starts, so the same result.
inline std::size_t bracket_from(const std::vector<double>& x, double q, std::size_t hint) {
  const std::size_t last = x.size() - 2;
  std::size_t i = std::min(hint, last);
  while (i > 0 && q < x[i]) --i;
  while (i < last && !(q < x[i + 1])) ++i;
  return i;
}

/// Where a caller's last lookups on one table's axes landed (AirfoilTable's cl, cd, cm grids): a caller
/// that looks up the same table again and again (a blade strip per right-hand side) keeps one, so each
/// search walks from the last interval (a step or none) instead of the guess.
struct AxisHints {
  std::size_t cl_alpha = 0, cl_mach = 0, cd_alpha = 0, cd_mach = 0, cm_alpha = 0, cm_mach = 0;
};

/// hint: null, or the caller's last interval on this axis (used and updated; the result is the same).
template <class T>
AxisPoint<T> locate(const std::vector<double>& x, const T& q, std::size_t* hint = nullptr) {
  AxisPoint<T> p;
  if (x.size() == 1) return p;
  const double qv = value_of(q);
  const bool inside = qv > x.front() && qv < x.back();
  const T c = inside ? q : T(std::clamp(qv, x.front(), x.back()));
  if (hint != nullptr) p.i = *hint = bracket_from(x, value_of(c), *hint);
  else p.i = bracket_in_range(x, value_of(c));
  p.t = (c - x[p.i]) / (x[p.i + 1] - x[p.i]);
  return p;
}

/// Bilinear interpolation of one grid at a located point (a = alpha axis, m = Mach axis).
template <class T>
T interpolate_at(const CoefficientGrid& g, const AxisPoint<T>& a, const AxisPoint<T>& m) {
  const std::size_t i = a.i;
  if (g.mach.size() == 1) return g.at(i, 0) + a.t * (g.at(i + 1, 0) - g.at(i, 0));
  const std::size_t j = m.i;
  const T lo = g.at(i, j) + m.t * (g.at(i, j + 1) - g.at(i, j));
  const T hi = g.at(i + 1, j) + m.t * (g.at(i + 1, j + 1) - g.at(i + 1, j));
  return lo + a.t * (hi - lo);
}

/// Bilinear interpolation of one grid (alpha in degrees); alpha and Mach clamped to the grid's range.
template <class T>
T interpolate(const CoefficientGrid& g, const T& alpha_deg, const T& mach) {
  return interpolate_at(g, locate(g.alpha_deg, alpha_deg), locate(g.mach, mach));
}

template <class T>
struct Coefficients {
  T cl{0.0}, cd{0.0}, cm{0.0};
};
/// AirfoilTable::coefficients for any scalar: alpha (rad) wrapped into [-180, 180) deg by a shift. Each
/// axis is searched once and its bracket reused by the coefficients tabulated on the same axis
/// (AirfoilTable::shared_axes); the numbers are those of three separate interpolations.
/// hints: null, or the caller's AxisHints for this table (the same numbers, fewer comparisons).
template <class T>
Coefficients<T> coefficients(const AirfoilTable& table, const T& alpha_rad, const T& mach, AxisHints* hints = nullptr) {
  const T a = wrapped_deg(T(alpha_rad / kDegToRad));
  const AirfoilTable::SharedAxes& sh = table.shared_axes();
  const auto h = [hints](std::size_t AxisHints::*m) { return hints != nullptr ? &(hints->*m) : nullptr; };
  const AxisPoint<T> a_cl = locate(table.cl().alpha_deg, a, h(&AxisHints::cl_alpha));
  const AxisPoint<T> m_cl = locate(table.cl().mach, mach, h(&AxisHints::cl_mach));
  const AxisPoint<T> a_cd = sh.cd_alpha_as_cl ? a_cl : locate(table.cd().alpha_deg, a, h(&AxisHints::cd_alpha));
  const AxisPoint<T> m_cd = sh.cd_mach_as_cl ? m_cl : locate(table.cd().mach, mach, h(&AxisHints::cd_mach));
  const AxisPoint<T> a_cm = sh.cm_alpha_as_cl   ? a_cl
                            : sh.cm_alpha_as_cd ? a_cd
                                                : locate(table.cm().alpha_deg, a, h(&AxisHints::cm_alpha));
  const AxisPoint<T> m_cm = sh.cm_mach_as_cl   ? m_cl
                            : sh.cm_mach_as_cd ? m_cd
                                               : locate(table.cm().mach, mach, h(&AxisHints::cm_mach));
  return {interpolate_at(table.cl(), a_cl, m_cl), interpolate_at(table.cd(), a_cd, m_cd),
          interpolate_at(table.cm(), a_cm, m_cm)};
}

/// BladeStripFlow with the motion in scalar type T.
template <class T>
struct BladeFlow {
  T v_T{0.0}, v_P{0.0}, alpha_rate{0.0}, flap{0.0};
  double density = 0, speed_of_sound = 0;
};
/// BladeStripLoads in scalar type T (coefficients included).
template <class T>
struct BladeLoads {
  T speed{0.0}, inflow_angle{0.0}, mach{0.0}, alpha{0.0};
  Coefficients<T> coefficients;
  T lift{0.0}, drag{0.0}, moment{0.0}, pitch_damping_coefficient{0.0}, pitch_damping_moment{0.0};
  T reduced_velocity{0.0}, thrust{0.0}, inplane{0.0}, radial{0.0}, pitching{0.0};
  T cos_inflow{0.0}, sin_inflow{0.0};  ///< of inflow_angle
};

/// Eqs. 66-79 (inputs checked by the double API blade_strip_loads). Without hub_terms, thrust, inplane,
/// radial and pitching (eqs. 76-79) are left zero (a caller that resolves lift and drag itself). hints:
/// as coefficients().
template <class T>
BladeLoads<T> blade_strip_loads(const BladeStripSection& s, const AirfoilTable& table, const BladeFlow<T>& flow,
                                const T& theta_bar, const PitchDampingOptions& damping, bool hub_terms = true,
                                AxisHints* hints = nullptr) {
  BladeLoads<T> r;
  r.speed = magnitude(flow.v_T, flow.v_P);       // eq. 66
  r.inflow_angle = atan2(flow.v_P, flow.v_T);    // eq. 67 over the full circle
  r.mach = r.speed / flow.speed_of_sound;        // eq. 68
  r.alpha = theta_bar + r.inflow_angle;          // eq. 69
  r.coefficients = coefficients(table, r.alpha, r.mach, hints);

  const T q_area = 0.5 * flow.density * r.speed * r.speed * s.chord * s.width;
  r.lift = r.coefficients.cl * q_area;              // eq. 71
  r.drag = r.coefficients.cd * q_area;              // eq. 72
  r.moment = r.coefficients.cm * q_area * s.chord;  // eq. 73
  if (damping.enabled) {
    // eq. 74 with the potential value -(pi/8) rho V c^3 dr (Theodorsen, C(k) = 1, axis at c/4); the stall
    // factor is piecewise linear in |alpha|.
    const T aw = wrapped_deg(T(r.alpha / kDegToRad));
    const T a_abs = value_of(aw) < 0.0 ? -aw : aw;
    const double av = value_of(a_abs);
    const T g = av <= damping.stall_deg ? T(1.0)
                : av >= damping.zero_deg ? T(0.0)
                                         : (damping.zero_deg - a_abs) / (damping.zero_deg - damping.stall_deg);
    r.pitch_damping_coefficient = -(kPi / 8.0) * flow.density * r.speed * s.chord * s.chord * s.chord * s.width * g;
    r.pitch_damping_moment = r.pitch_damping_coefficient * flow.alpha_rate;
  }
  if (s.torsion_frequency > 0.0) r.reduced_velocity = 2.0 * r.speed / (s.torsion_frequency * s.chord);  // eq. 75

  // cos and sin of eq. 67's angle are the velocity's direction (at rest: phi = atan2(0, 0) = 0).
  const bool at_rest = value_of(r.speed) == 0.0;
  const T cphi = at_rest ? T(1.0) : flow.v_T / r.speed, sphi = at_rest ? T(0.0) : flow.v_P / r.speed;
  r.cos_inflow = cphi;
  r.sin_inflow = sphi;
  if (!hub_terms) return r;
  const T normal = r.lift * cphi + r.drag * sphi;
  r.thrust = normal * cos(flow.flap);             // eq. 76
  r.inplane = -r.lift * sphi + r.drag * cphi;      // eq. 77
  r.radial = normal * sin(flow.flap);             // eq. 78
  r.pitching = r.moment + r.pitch_damping_moment +
               s.ac_ahead_of_elastic_axis * (r.lift * cos(r.alpha) + r.drag * sin(r.alpha));  // eq. 79
  return r;
}

/// WingStripMotion with the motion in scalar type T.
template <class T>
struct WingMotion {
  T airspeed{0.0}, beam_rate{0.0}, chord_rate{0.0}, torsion{0.0}, torsion_rate{0.0};
  double wing_alpha = 0, density = 0;
};
template <class T>
struct WingLoads {
  T v_P{0.0}, v_T{0.0}, inflow_angle{0.0}, alpha{0.0}, speed{0.0}, cl{0.0}, cd{0.0}, lift{0.0}, drag{0.0};
  T thrust{0.0}, inplane{0.0}, pitching{0.0};
};
/// Eqs. 96-107 (inputs checked by the double API wing_strip_loads).
template <class T>
WingLoads<T> wing_strip_loads(const WingStripSection& s, const WingMotion<T>& m) {
  WingLoads<T> r;
  const double y = s.elastic_axis_to_strip;
  r.v_P = -m.beam_rate - y * m.torsion_rate * std::cos(m.wing_alpha);               // eq. 96
  r.v_T = m.airspeed + m.chord_rate - y * m.torsion_rate * std::sin(m.wing_alpha);  // eq. 97
  r.inflow_angle = atan2(r.v_P, r.v_T);                                               // eq. 98
  r.alpha = m.torsion + r.inflow_angle + m.wing_alpha;                                // eq. 99
  r.speed = magnitude(r.v_P, r.v_T);                                                  // eq. 100
  r.cl = s.lift_slope * r.alpha;                                                      // eq. 103
  r.cd = s.drag_b1 + s.drag_b2 * r.alpha + s.drag_b3 * r.alpha * r.alpha;             // eq. 104
  const T q_area = 0.5 * m.density * r.speed * r.speed * s.chord * s.length;
  r.lift = r.cl * q_area;  // eq. 101
  r.drag = r.cd * q_area;  // eq. 102
  const bool at_rest = value_of(r.speed) == 0.0;  // cos, sin of eq. 98's angle: the velocity's direction
  const T cphi = at_rest ? T(1.0) : r.v_T / r.speed, sphi = at_rest ? T(0.0) : r.v_P / r.speed;
  r.thrust = r.lift * cphi + r.drag * sphi;       // eq. 105
  r.inplane = -r.lift * sphi + r.drag * cphi;      // eq. 106
  r.pitching = s.ac_ahead_of_elastic_axis * (r.lift * cos(r.alpha) + r.drag * sin(r.alpha));  // eq. 107
  return r;
}

}  // namespace ff::aero::generic
