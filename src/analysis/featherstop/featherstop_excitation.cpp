#include "analysis/featherstop/featherstop_excitation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/featherstop/featherstop_jet.hpp"
#include "analysis/response/gust.hpp"
#include "core/units.hpp"

namespace ff::featherstop {

namespace {

[[noreturn]] void bad_excitation(const std::string& what, const std::string& expected, double found) {
  throw std::invalid_argument("featherstop model: " + what + ": expected " + expected + ", found " +
                              std::to_string(found));
}

void check_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) bad_excitation(what, "a finite number", v);
}

double component_velocity(const GustComponent& g, double t, double airspeed) {
  switch (g.shape) {
    case GustProfile::none:
      return 0.0;
    case GustProfile::sinusoidal:
      return t < g.start_time ? 0.0 : g.amplitude * std::sin(g.frequency * (t - g.start_time));
    case GustProfile::one_minus_cosine:
      // The response analysis' shape, with the front at the wing and the rotor together (x_station = 0).
      return analysis::gust_velocity(analysis::DiscreteGust{analysis::GustShape::one_minus_cosine, g.amplitude,
                                                            g.length, {}, {}},
                                     t - g.start_time, 0.0, airspeed);
    case GustProfile::sharp_edged:
      // No penetration delay: the speed only scales x_station = 0, so any positive speed will do at U = 0.
      return analysis::gust_velocity(analysis::sharp_edged_gust(g.amplitude), t - g.start_time, 0.0,
                                     airspeed > 0.0 ? airspeed : 1.0);
  }
  return 0.0;
}

bool component_active(const GustComponent& g) { return g.shape != GustProfile::none && g.amplitude != 0.0; }

void validate_harmonic(const SweptHarmonic& h, const std::string& what) {
  check_finite(h.amplitude, what + ".amplitude");
  check_finite(h.frequency, what + ".frequency");
  check_finite(h.sweep_rate, what + ".sweep_rate");
}

void validate_gust(const GustComponent& g, const std::string& what, double airspeed) {
  check_finite(g.amplitude, what + ".amplitude");
  check_finite(g.start_time, what + ".start_time");
  if (g.shape == GustProfile::sinusoidal) check_finite(g.frequency, what + ".frequency");
  if (g.shape == GustProfile::one_minus_cosine) {
    if (!(g.length > 0.0) || !std::isfinite(g.length)) bad_excitation(what + ".length", "> 0", g.length);
    if (!(airspeed > 0.0)) bad_excitation("flight.airspeed", "> 0 for a 1-cosine gust (it lasts length / U)", airspeed);
  }
}

}  // namespace

SweptValue swept_harmonic(const SweptHarmonic& h, SweepPhase phase, double t0, double t, bool cosine) {
  SweptValue r;
  const double tau = t - t0;
  if (tau < 0.0 || h.amplitude == 0.0) return r;
  // integrated: phase = w0 tau + w' tau^2 / 2; literal (eqs. 145-150 as printed): (w0 + w' tau) tau.
  const double k = phase == SweepPhase::integrated ? 0.5 : 1.0;
  r.phase = h.frequency * tau + k * h.sweep_rate * tau * tau;
  r.instantaneous_frequency = h.frequency + 2.0 * k * h.sweep_rate * tau;
  const double pd = r.instantaneous_frequency, pdd = 2.0 * k * h.sweep_rate;
  const double c = std::cos(r.phase), s = std::sin(r.phase), a = h.amplitude;
  if (cosine) {
    r.value = a * c;
    r.rate = -a * s * pd;
    r.acceleration = -a * (c * pd * pd + s * pdd);
  } else {
    r.value = a * s;
    r.rate = a * c * pd;
    r.acceleration = a * (-s * pd * pd + c * pdd);
  }
  return r;
}

Eigen::Vector3d gust_velocity(const FeatherStopModel& model, double t) {
  return gust_velocity(model, t, model.flight.airspeed);
}

Eigen::Vector3d gust_velocity(const FeatherStopModel& model, double t, double U) {
  return gust_velocity(model.excitation.gust, t, U);
}

Eigen::Vector3d gust_velocity(const Gust& g, double t, double U) {
  // eq. 142
  return {-component_velocity(g.head_on, t, U), 0.0, -component_velocity(g.vertical, t, U)};
}

bool gust_active(const FeatherStopModel& model) { return gust_active(model.excitation.gust); }

bool gust_active(const Gust& g) { return component_active(g.head_on) || component_active(g.vertical); }

void validate_gust(const Gust& g, double airspeed) {
  validate_gust(g.head_on, "excitation.gust.head_on", airspeed);
  validate_gust(g.vertical, "excitation.gust.vertical", airspeed);
}

CyclicPitch cyclic_pitch(const FeatherStopModel& model, double t) {
  const auto& ctl = model.rotor.controls;
  const CyclicExcitation& x = model.excitation.cyclic;
  CyclicPitch r;
  r.a1 = ctl.lateral_cyclic;  // eqs. 143-144
  r.b1 = ctl.longitudinal_cyclic;
  if (t < x.start_time) return r;
  const double t0 = x.start_time;
  const SweptValue ac = swept_harmonic(x.lateral_cos, x.phase, t0, t, true);  // eqs. 145, 147-148
  const SweptValue as = swept_harmonic(x.lateral_sin, x.phase, t0, t, false);
  const SweptValue bc = swept_harmonic(x.longitudinal_cos, x.phase, t0, t, true);  // eqs. 146, 149-150
  const SweptValue bs = swept_harmonic(x.longitudinal_sin, x.phase, t0, t, false);
  r.a1 += ac.value + as.value;
  r.a1_rate = ac.rate + as.rate;
  r.a1_acceleration = ac.acceleration + as.acceleration;
  r.b1 += bc.value + bs.value;
  r.b1_rate = bc.rate + bs.rate;
  r.b1_acceleration = bc.acceleration + bs.acceleration;
  return r;
}

bool cyclic_excitation_active(const FeatherStopModel& model) {
  const CyclicExcitation& x = model.excitation.cyclic;
  return x.lateral_cos.amplitude != 0.0 || x.lateral_sin.amplitude != 0.0 || x.longitudinal_cos.amplitude != 0.0 ||
         x.longitudinal_sin.amplitude != 0.0;
}

bool vane_active(const FeatherStopModel& model) {
  const PylonVane& v = model.excitation.vane;
  return v.area > 0.0 && v.lift_slope > 0.0;
}

template <class S>
VaneLoadOf<S> vane_load_of(const FeatherStopModel& model, double airspeed, double t, const S* q, const S* q_dot) {
  return vane_load_of(model, model.excitation.gust, model.wing_pylon.conversion_angle, airspeed, t, q, q_dot);
}
template VaneLoadOf<double> vane_load_of(const FeatherStopModel&, double, double, const double*, const double*);

template <class S>
VaneLoadOf<S> vane_load_of(const FeatherStopModel& model, const Gust& gust, double conversion_angle, double airspeed,
                           double t, const S* q, const S* q_dot, bool oscillation) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using ff::atan2;
  using ff::cos;
  using ff::sin;
  const PylonVane& vane = model.excitation.vane;
  const auto& wp = model.wing_pylon;
  const std::size_t n = wp.modes.size();
  VaneLoadOf<S> r;
  S v[3] = {S(0.0), S(0.0), S(0.0)};
  S theta_p(conversion_angle);
  for (std::size_t j = 0; j < n; ++j) {
    v[0] += vane.phi_x[j] * q_dot[j];
    v[1] += vane.phi_y[j] * q_dot[j];
    v[2] += vane.phi_z[j] * q_dot[j];
    theta_p += wp.modes[j].ca.phi_theta * q[j];  // the vane pitches with the pylon
  }
  // Air relative to the vane: free stream, gust (the vane is in the same air as wing and rotor), motion.
  const Eigen::Vector3d g = gust_velocity(gust, t, airspeed);
  const S air_x = (-airspeed + g.x()) - v[0];
  const S air_z = (0.0 + g.z()) - v[2];
  const S v_T = -air_x;  // along the flight path, as the wing strips' eq. 97
  const S v_P = -air_z;  // upward into the lower surface (Z_F down), as eq. 96
  const S phi = atan2(v_P, v_T);
  const double osc = oscillation ? swept_harmonic(vane.oscillation, vane.phase, vane.start_time, t, false).value : 0.0;
  r.incidence = theta_p + vane.steady_incidence + osc + phi;  // eqs. 151-152
  r.lift = 0.5 * model.flight.density * (v_T * v_T + v_P * v_P) * vane.area * vane.lift_slope * r.incidence;
  // Lift normal to the relative wind (cos(phi), 0, sin(phi)) toward -E3 (up) at phi = 0.
  r.force[0] = r.lift * sin(phi);
  r.force[1] = r.lift * 0.0;
  r.force[2] = r.lift * (-cos(phi));
  return r;
}
template VaneLoadOf<double> vane_load_of(const FeatherStopModel&, const Gust&, double, double, double, const double*,
                                         const double*, bool);
template VaneLoadOf<JacobianDual> vane_load_of(const FeatherStopModel&, const Gust&, double, double, double,
                                               const JacobianDual*, const JacobianDual*, bool);

template <class S>
TailLoadOf<S> tail_load_of(const FeatherStopModel& model, const Gust& gust, double airspeed, double t, const S* q,
                           const S* q_dot) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using ff::atan2;
  using ff::cos;
  using ff::sin;
  const HorizontalTail& tail = model.wing_pylon.tail;
  TailLoadOf<S> r;
  S vx(0.0), vz(0.0), theta(0.0);
  for (std::size_t j = 0; j < model.wing_pylon.modes.size(); ++j) {
    vx += tail.phi_x[j] * q_dot[j];
    vz += tail.phi_z[j] * q_dot[j];
    theta += tail.phi_theta[j] * q[j];
  }
  const Eigen::Vector3d g = gust_velocity(gust, t, airspeed);
  const S v_T = -((-airspeed + g.x()) - vx);  // along the flight path, as the vane's
  const S v_P = -((0.0 + g.z()) - vz);                     // upward into the lower surface (Z_F down)
  const S phi = atan2(v_P, v_T);
  r.incidence = (1.0 - tail.downwash_gradient) * (theta + phi);
  r.lift = 0.5 * model.flight.density * (v_T * v_T + v_P * v_P) * tail.area * tail.lift_slope * r.incidence;
  r.force_x = r.lift * sin(phi);
  r.force_z = r.lift * (-cos(phi));
  return r;
}
template TailLoadOf<double> tail_load_of(const FeatherStopModel&, const Gust&, double, double, const double*,
                                         const double*);
template TailLoadOf<JacobianDual> tail_load_of(const FeatherStopModel&, const Gust&, double, double, const JacobianDual*,
                                               const JacobianDual*);

VaneLoad vane_load(const FeatherStopModel& model, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot) {
  const PylonVane& vane = model.excitation.vane;
  const auto& wp = model.wing_pylon;
  const auto n = static_cast<Eigen::Index>(wp.modes.size());
  VaneLoad r;
  r.generalized_force = Eigen::VectorXd::Zero(n);
  if (!vane_active(model) || !(model.flight.density > 0.0)) return r;
  if (q.size() != n || q_dot.size() != n)
    throw std::invalid_argument("vane load: expected " + std::to_string(n) + " modal coordinates and rates, found " +
                                std::to_string(q.size()) + " and " + std::to_string(q_dot.size()));
  const VaneLoadOf<double> l = vane_load_of(model, model.flight.airspeed, t, q.data(), q_dot.data());
  r.incidence = l.incidence;
  r.lift = l.lift;
  r.force = Eigen::Vector3d(l.force[0], l.force[1], l.force[2]);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    r.generalized_force(j) = vane.phi_x[jj] * r.force.x() + vane.phi_y[jj] * r.force.y() + vane.phi_z[jj] * r.force.z();
  }
  return r;
}

double excitation_time_scale(const FeatherStopModel& model, double end_time) {
  return excitation_time_scale(model, model.excitation.gust, model.flight.airspeed, end_time);
}

double excitation_time_scale(const FeatherStopModel& model, const Gust& gust, double airspeed, double end_time) {
  double scale = 0.0;
  auto take = [&](double v) {
    if (v > 0.0 && std::isfinite(v) && (scale == 0.0 || v < scale)) scale = v;
  };
  // Period at the highest frequency a linear sweep reaches by end_time.
  auto sweep_period = [&](const SweptHarmonic& h, double t0) {
    if (h.amplitude == 0.0) return;
    const double w = std::max(std::abs(h.frequency), std::abs(h.frequency + h.sweep_rate * std::max(0.0, end_time - t0)));
    if (w > 0.0) take(2.0 * kPi / w);
  };
  const Excitation& x = model.excitation;
  for (const GustComponent* g : {&gust.head_on, &gust.vertical}) {
    if (!component_active(*g)) continue;
    if (g->shape == GustProfile::one_minus_cosine && airspeed > 0.0) take(g->length / airspeed);
    if (g->shape == GustProfile::sinusoidal && g->frequency > 0.0) take(2.0 * kPi / g->frequency);
  }
  if (cyclic_excitation_active(model))
    for (const SweptHarmonic* h : {&x.cyclic.lateral_cos, &x.cyclic.lateral_sin, &x.cyclic.longitudinal_cos,
                                   &x.cyclic.longitudinal_sin})
      sweep_period(*h, x.cyclic.start_time);
  if (vane_active(model)) sweep_period(x.vane.oscillation, x.vane.start_time);
  return scale;
}

std::vector<double> excitation_event_times(const FeatherStopModel& model, double end_time) {
  return excitation_event_times(model, model.excitation.gust, model.flight.airspeed, end_time);
}

std::vector<double> excitation_event_times(const FeatherStopModel& model, const Gust& gust, double airspeed,
                                           double end_time) {
  std::vector<double> t;
  auto add = [&](double v) {
    if (v > 0.0 && v <= end_time) t.push_back(v);
  };
  const Excitation& x = model.excitation;
  for (const GustComponent* g : {&gust.head_on, &gust.vertical}) {
    if (!component_active(*g)) continue;
    add(g->start_time);
    if (g->shape == GustProfile::one_minus_cosine) add(g->start_time + g->length / airspeed);
  }
  if (cyclic_excitation_active(model)) add(x.cyclic.start_time);
  if (vane_active(model) && x.vane.oscillation.amplitude != 0.0) add(x.vane.start_time);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

void validate_excitation(const FeatherStopModel& model) {
  const Excitation& x = model.excitation;
  validate_gust(x.gust.head_on, "excitation.gust.head_on", model.flight.airspeed);
  validate_gust(x.gust.vertical, "excitation.gust.vertical", model.flight.airspeed);
  check_finite(x.cyclic.start_time, "excitation.cyclic.start_time");
  validate_harmonic(x.cyclic.lateral_cos, "excitation.cyclic.lateral_cos");
  validate_harmonic(x.cyclic.lateral_sin, "excitation.cyclic.lateral_sin");
  validate_harmonic(x.cyclic.longitudinal_cos, "excitation.cyclic.longitudinal_cos");
  validate_harmonic(x.cyclic.longitudinal_sin, "excitation.cyclic.longitudinal_sin");
  const PylonVane& v = x.vane;
  if (!(v.area >= 0.0) || !std::isfinite(v.area)) bad_excitation("excitation.vane.area", ">= 0", v.area);
  if (!(v.lift_slope >= 0.0) || !std::isfinite(v.lift_slope)) bad_excitation("excitation.vane.lift_slope", ">= 0", v.lift_slope);
  check_finite(v.steady_incidence, "excitation.vane.steady_incidence");
  check_finite(v.start_time, "excitation.vane.start_time");
  validate_harmonic(v.oscillation, "excitation.vane.oscillation");
  if (vane_active(model)) {
    const std::size_t n = model.wing_pylon.modes.size();
    if (n == 0) bad_excitation("excitation.vane", "wing-pylon modes (the vane loads them through its mode data)", 0.0);
    for (const auto* p : {&v.phi_x, &v.phi_y, &v.phi_z})
      if (p->size() != n)
        throw std::invalid_argument("featherstop model: excitation.vane mode data: expected " + std::to_string(n) +
                                    " values (one per wing-pylon mode), found " + std::to_string(p->size()));
  }
}

}  // namespace ff::featherstop
