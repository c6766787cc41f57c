// The blade-strip (eqs. 66-79), wing-strip (eqs. 96-107) and airfoil-table formulas written once for any
// scalar type (double, or core/dual.hpp's Dual for exact Jacobians); the double APIs call these.
#pragma once

// Branches (table brackets, clamps, the stall factor's breaks) are taken on the value.

#include <algorithm>
#include <cmath>
#include <type_traits>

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

/// Bilinear interpolation of one grid (alpha in degrees); alpha and Mach clamped to the grid's range.
template <class T>
T interpolate(const CoefficientGrid& g, const T& alpha_deg, const T& mach) {
  const std::size_t nm = g.mach.size();
  const double av = value_of(alpha_deg);
  const bool a_in = av > g.alpha_deg.front() && av < g.alpha_deg.back();
  const T a = a_in ? alpha_deg : T(std::clamp(av, g.alpha_deg.front(), g.alpha_deg.back()));
  const std::size_t i = bracket(g.alpha_deg, value_of(a));
  const T ta = (a - g.alpha_deg[i]) / (g.alpha_deg[i + 1] - g.alpha_deg[i]);
  if (nm == 1) return g.at(i, 0) + ta * (g.at(i + 1, 0) - g.at(i, 0));
  const double mv = value_of(mach);
  const bool m_in = mv > g.mach.front() && mv < g.mach.back();
  const T m = m_in ? mach : T(std::clamp(mv, g.mach.front(), g.mach.back()));
  const std::size_t j = bracket(g.mach, value_of(m));
  const T tm = (m - g.mach[j]) / (g.mach[j + 1] - g.mach[j]);
  const T lo = g.at(i, j) + tm * (g.at(i, j + 1) - g.at(i, j));
  const T hi = g.at(i + 1, j) + tm * (g.at(i + 1, j + 1) - g.at(i + 1, j));
  return lo + ta * (hi - lo);
}

template <class T>
struct Coefficients {
  T cl{0.0}, cd{0.0}, cm{0.0};
};
/// AirfoilTable::coefficients for any scalar: alpha (rad) wrapped into [-180, 180) deg by a shift.
template <class T>
Coefficients<T> coefficients(const AirfoilTable& table, const T& alpha_rad, const T& mach) {
  const T a = wrapped_deg(T(alpha_rad / kDegToRad));
  return {interpolate(table.cl(), a, mach), interpolate(table.cd(), a, mach), interpolate(table.cm(), a, mach)};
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
/// radial and pitching (eqs. 76-79) are left zero (a caller that resolves lift and drag itself).
template <class T>
BladeLoads<T> blade_strip_loads(const BladeStripSection& s, const AirfoilTable& table, const BladeFlow<T>& flow,
                                const T& theta_bar, const PitchDampingOptions& damping, bool hub_terms = true) {
  BladeLoads<T> r;
  r.speed = hypot(flow.v_T, flow.v_P);           // eq. 66
  r.inflow_angle = atan2(flow.v_P, flow.v_T);    // eq. 67 over the full circle
  r.mach = r.speed / flow.speed_of_sound;        // eq. 68
  r.alpha = theta_bar + r.inflow_angle;          // eq. 69
  r.coefficients = coefficients(table, r.alpha, r.mach);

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

  const T cphi = cos(r.inflow_angle), sphi = sin(r.inflow_angle);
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
  r.speed = hypot(r.v_P, r.v_T);                                                      // eq. 100
  r.cl = s.lift_slope * r.alpha;                                                      // eq. 103
  r.cd = s.drag_b1 + s.drag_b2 * r.alpha + s.drag_b3 * r.alpha * r.alpha;             // eq. 104
  const T q_area = 0.5 * m.density * r.speed * r.speed * s.chord * s.length;
  r.lift = r.cl * q_area;  // eq. 101
  r.drag = r.cd * q_area;  // eq. 102
  const T cphi = cos(r.inflow_angle), sphi = sin(r.inflow_angle);
  r.thrust = r.lift * cphi + r.drag * sphi;       // eq. 105
  r.inplane = -r.lift * sphi + r.drag * cphi;      // eq. 106
  r.pitching = s.ac_ahead_of_elastic_axis * (r.lift * cos(r.alpha) + r.drag * sin(r.alpha));  // eq. 107
  return r;
}

}  // namespace ff::aero::generic
