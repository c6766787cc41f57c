#include "analysis/featherstop/featherstop_airloads.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "aero/airloads_generic.hpp"
#include "aero/wing_interference_gradient.hpp"
#include "core/units.hpp"

namespace ff::featherstop {

namespace {

// Pitt & Peters (1981) uniform inflow mode: apparent mass 8/(3 pi) in units of rho pi R^3, i.e. the
// (8/3) rho R^3 of a disk accelerating normal to itself (one side, as a baffled piston).
constexpr double kApparentMassFactor = 8.0 / 3.0;

const aero::AirfoilTable& airfoil_at(const aero::AirfoilSet& set, double r_over_R) {
  // Stations inboard or outboard of the set's coverage take its first or last section (the report's
  // layout starts at r/R = 0.075; a structural strip further in keeps the root airfoil).
  const auto& s = set.sections();
  const double lo = s.front().r_lo, hi = s.back().r_hi;
  return set.table_at(std::clamp(r_over_R, lo, hi));
}

}  // namespace

template <class S>
Vec3S<S> wing_interference_velocity_of(const FeatherStopModel& model, double airspeed, const Vec3S<S>& offset_from_ca) {
  return wing_interference_velocity_of(model, model.interference.placement, airspeed,
                                       aero::wing_field_trig(model.interference.placement), offset_from_ca);
}
template Vec3S<double> wing_interference_velocity_of(const FeatherStopModel&, double, const Vec3S<double>&);
template Vec3S<JacobianDual> wing_interference_velocity_of(const FeatherStopModel&, double, const Vec3S<JacobianDual>&);

template <class S>
Vec3S<S> wing_interference_velocity_of(const FeatherStopModel& model, const aero::WingPlacement& placement, double airspeed,
                                       const aero::WingFieldTrig& trig, const Vec3S<S>& offset_from_ca) {
  using ff::value_of;
  const Eigen::Vector3d off(value_of(offset_from_ca[0]), value_of(offset_from_ca[1]), value_of(offset_from_ca[2]));
  constexpr bool is_double = std::is_same_v<S, double>;
  Eigen::Matrix3d G;
  const Eigen::Vector3d w = aero::wing_perturbation_and_gradient_fixed(
      model.interference.section, placement, trig, airspeed, off, is_double ? nullptr : &G);
  Vec3S<S> out{S(w(0)), S(w(1)), S(w(2))};
  if constexpr (!is_double)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) out[a] += G(a, b) * (offset_from_ca[b] - off(b));
  return out;
}
template Vec3S<double> wing_interference_velocity_of(const FeatherStopModel&, const aero::WingPlacement&, double,
                                                     const aero::WingFieldTrig&, const Vec3S<double>&);
template Vec3S<JacobianDual> wing_interference_velocity_of(const FeatherStopModel&, const aero::WingPlacement&, double,
                                                           const aero::WingFieldTrig&, const Vec3S<JacobianDual>&);

template <class S>
BladeStripAirloadOf<S> blade_strip_airload_of(const FeatherStopModel& model, double airspeed, const BladeStation& station,
                                              const BladeStripKinematicsOf<S>& k, const S& inflow,
                                              bool want_pitching_moment, const Vec3S<S>* interference,
                                              const aero::AirfoilTable* airfoil, aero::generic::AxisHints* hints) {
  using ff::value_of;
  BladeStripAirloadOf<S> out;
  const auto& flight = model.flight;
  if (!model.rotor.airfoils || !(flight.density > 0.0) || !(station.width > 0.0) || !(station.chord > 0.0))
    return out;
  out.loaded = true;

  // eq. 63: air velocity relative to the element
  Vec3S<S> air{S(-airspeed), S(0.0), S(0.0)};
  if (!k.gust.isZero(0.0))  // eq. 142 (skipped when zero: the no-gust sum stays bitwise)
    for (int a = 0; a < 3; ++a) air[a] = air[a] + k.gust(a);
  if (interference != nullptr) {  // the wing's perturbation at the element's position (eqs. 108-133)
    for (int a = 0; a < 3; ++a) air[a] = air[a] + (*interference)[a];
    out.interference_velocity = Eigen::Vector3d(value_of((*interference)[0]), value_of((*interference)[1]),
                                                value_of((*interference)[2]));
  }
  for (int a = 0; a < 3; ++a) air[a] = air[a] - k.velocity[a];
  for (int a = 0; a < 3; ++a) air[a] = air[a] - inflow * k.shaft[a];

  auto dot = [](const Vec3S<S>& x, const Vec3S<S>& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const S v_T = -dot(air, k.e_lead);  // radial component (along e_span) neglected, as the report does
  const S v_P = dot(air, k.e_normal);
  out.v_T = v_T;
  out.v_P = v_P;

  aero::BladeStripSection section;
  section.chord = station.chord;
  section.width = station.width;
  section.ac_ahead_of_elastic_axis = station.ac_offset;
  section.torsion_frequency = model.rotor.torsion_frequency;

  aero::generic::BladeFlow<S> flow;
  flow.v_T = v_T;
  flow.v_P = v_P;
  // d alpha/dt of eq. 74: the pitch rate only. The inflow-angle rate needs the element's acceleration,
  // which a first-order right-hand side does not have (see docs/THEORY.md).
  flow.alpha_rate = k.pitch_rate;
  flow.flap = k.flap;
  flow.density = flight.density;
  flow.speed_of_sound = flight.speed_of_sound;

  const aero::AirfoilTable& table = airfoil != nullptr ? *airfoil : station_airfoil_of(model, station);
  const auto d = aero::generic::blade_strip_loads(section, table, flow, k.pitch, model.rotor.pitch_damping,
                                                  want_pitching_moment, hints);

  // Lift normal to the in-plane wind with a positive e_normal component at phi = 0, drag along the wind
  // (the wind direction is cos(phi) (-e_lead) + sin(phi) e_normal).
  const S c = d.cos_inflow, sn = d.sin_inflow;
  const S fn = d.lift * c + d.drag * sn, fl = d.lift * sn - d.drag * c;
  for (int a = 0; a < 3; ++a) out.force[a] = fn * k.e_normal[a] + fl * k.e_lead[a];
  out.pitching_moment = d.pitching;
  out.couple = d.moment + d.pitch_damping_moment;
  return out;
}
template BladeStripAirloadOf<double> blade_strip_airload_of(const FeatherStopModel&, double, const BladeStation&,
                                                            const BladeStripKinematicsOf<double>&, const double&, bool,
                                                            const Vec3S<double>*, const aero::AirfoilTable*,
                                                            aero::generic::AxisHints*);
template BladeStripAirloadOf<JacobianDual> blade_strip_airload_of(const FeatherStopModel&, double, const BladeStation&,
                                                                  const BladeStripKinematicsOf<JacobianDual>&,
                                                                  const JacobianDual&, bool, const Vec3S<JacobianDual>*,
                                                                  const aero::AirfoilTable*, aero::generic::AxisHints*);

const aero::AirfoilTable& station_airfoil_of(const FeatherStopModel& model, const BladeStation& station) {
  const double r_over_R = model.rotor.radius > 0.0 ? station.radius / model.rotor.radius : 0.0;
  return airfoil_at(*model.rotor.airfoils, r_over_R);
}

BladeStripAirload blade_strip_airload(const FeatherStopModel& model, const BladeStation& station,
                                      const BladeStripKinematics& k, double inflow) {
  BladeStripKinematicsOf<double> ks;
  for (int a = 0; a < 3; ++a) {
    ks.offset_from_ca[a] = k.offset_from_ca(a);
    ks.velocity[a] = k.velocity(a);
    ks.e_span[a] = k.e_span(a);
    ks.e_lead[a] = k.e_lead(a);
    ks.e_normal[a] = k.e_normal(a);
    ks.shaft[a] = k.shaft(a);
  }
  ks.pitch = k.pitch;
  ks.pitch_rate = k.pitch_rate;
  ks.flap = k.flap;
  ks.gust = k.gust;
  Vec3S<double> w{0.0, 0.0, 0.0};
  if (model.interference.enabled) w = wing_interference_velocity_of(model, model.flight.airspeed, ks.offset_from_ca);
  const BladeStripAirloadOf<double> a =
      blade_strip_airload_of(model, model.flight.airspeed, station, ks, inflow, true, model.interference.enabled ? &w : nullptr);
  BladeStripAirload out;
  if (!a.loaded) return out;
  out.force = Eigen::Vector3d(a.force[0], a.force[1], a.force[2]);
  out.pitching_moment = a.pitching_moment;
  out.couple = a.couple;
  out.interference_velocity = a.interference_velocity;
  // The eqs. 66-79 scalars for the caller (the same flow through the double API, which checks it).
  aero::BladeStripSection section;
  section.chord = station.chord;
  section.width = station.width;
  section.ac_ahead_of_elastic_axis = station.ac_offset;
  section.torsion_frequency = model.rotor.torsion_frequency;
  aero::BladeStripFlow flow;
  flow.v_T = a.v_T;
  flow.v_P = a.v_P;
  flow.alpha_rate = k.pitch_rate;
  flow.flap = k.flap;
  flow.density = model.flight.density;
  flow.speed_of_sound = model.flight.speed_of_sound;
  const double r_over_R = model.rotor.radius > 0.0 ? station.radius / model.rotor.radius : 0.0;
  out.detail = aero::blade_strip_loads(section, airfoil_at(*model.rotor.airfoils, r_over_R), flow, k.pitch,
                                       model.rotor.pitch_damping);
  return out;
}

template <class S>
WingStripAirloadOf<S> wing_strip_airload_of(const FeatherStopModel& model, double airspeed, double wing_angle_of_attack,
                                            std::size_t strip, const S* q, const S* q_dot, const Eigen::Vector3d& gust) {
  const auto& wp = model.wing_pylon;
  const std::size_t n = wp.modes.size();
  WingStripAirloadOf<S> out;
  const auto& flight = model.flight;
  if (!(flight.density > 0.0)) return out;

  // eq. 92 mode data at the strip: x chordwise forward, z wing normal down, theta nose up
  S down_rate(0.0), chord_rate(0.0), torsion(0.0), torsion_rate(0.0);
  for (std::size_t j = 0; j < n; ++j) {
    const auto& sd = wp.modes[j].strips;
    down_rate += sd.phi_z[strip] * q_dot[j];
    chord_rate += sd.phi_x[strip] * q_dot[j];
    torsion += sd.phi_theta[strip] * q[j];
    torsion_rate += sd.phi_theta[strip] * q_dot[j];
  }
  aero::generic::WingMotion<S> m;
  m.airspeed = S(airspeed);
  m.wing_alpha = wing_angle_of_attack;
  // Eq. 96 reads V_P = -eta_dot - ...: that is the physics (a wing moving down meets the air from below)
  // only with eta positive up, so eta_dot is the upward rate, -phi_z q_dot (docs/THEORY.md's open question).
  m.beam_rate = -down_rate;
  if (!gust.isZero(0.0)) {
    // eq. 142 in the strip axes (X_F, Z_F): a head-on gust -v_gh E1 adds v_gh to V_T (eq. 97); an upward
    // gust -v_gv E3 adds v_gv to V_P (eq. 96), as the strip moving down at v_gv would.
    m.airspeed -= gust.x();
    m.beam_rate += gust.z();
  }
  m.chord_rate = chord_rate;
  m.torsion = torsion;
  m.torsion_rate = torsion_rate;
  m.density = flight.density;
  out.detail = aero::generic::wing_strip_loads(wp.strips[strip].section, m);
  // eq. 80: -H E1 - T E3, strip axes taken as X_F, Z_F (streamwise strips, no dihedral)
  out.force_x = -out.detail.inplane;
  out.force_z = -out.detail.thrust;
  out.pitching_moment = out.detail.pitching;
  return out;
}
template WingStripAirloadOf<double> wing_strip_airload_of(const FeatherStopModel&, double, double, std::size_t,
                                                          const double*, const double*, const Eigen::Vector3d&);
template WingStripAirloadOf<JacobianDual> wing_strip_airload_of(const FeatherStopModel&, double, double, std::size_t,
                                                                const JacobianDual*, const JacobianDual*,
                                                                const Eigen::Vector3d&);

WingStripAirload wing_strip_airload(const FeatherStopModel& model, std::size_t strip, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& q_dot, const Eigen::Vector3d& gust) {
  const auto& wp = model.wing_pylon;
  if (strip >= wp.strips.size())
    throw std::invalid_argument("wing strip airload: strip index " + std::to_string(strip) + " out of range (" +
                                std::to_string(wp.strips.size()) + " strips)");
  const auto n = static_cast<Eigen::Index>(wp.modes.size());
  if (q.size() != n || q_dot.size() != n)
    throw std::invalid_argument("wing strip airload: expected " + std::to_string(n) +
                                " modal coordinates and rates, found " + std::to_string(q.size()) + " and " +
                                std::to_string(q_dot.size()));
  WingStripAirload out;
  if (!(model.flight.density > 0.0)) return out;
  const auto& sec = wp.strips[strip].section;
  if (!(sec.chord > 0.0) || !(sec.length > 0.0)) {
    aero::WingStripMotion check;
    check.density = model.flight.density;
    (void)aero::wing_strip_loads(sec, check);  // throws naming the property
  }
  const WingStripAirloadOf<double> a = wing_strip_airload_of(model, model.flight.airspeed, model.flight.wing_angle_of_attack,
                                                              strip, q.data(), q_dot.data(), gust);
  const auto& g = a.detail;
  out.detail = {g.v_P, g.v_T, g.inflow_angle, g.alpha, g.speed, g.cl, g.cd, g.lift, g.drag, g.thrust, g.inplane, g.pitching};
  out.force = Eigen::Vector3d(a.force_x, 0.0, a.force_z);
  out.pitching_moment = a.pitching_moment;
  return out;
}

template <class S>
S induced_velocity_rate_of(const FeatherStopModel& model, const S& nu, const S& thrust, double axial_velocity) {
  using ff::value_of;
  if (model.rotor.inflow != InflowModel::momentum) return S(0.0);
  const double rho = model.flight.density, R = model.rotor.radius;
  if (!(rho > 0.0) || !(R > 0.0)) return S(0.0);
  if (!std::isfinite(value_of(nu)) || !std::isfinite(value_of(thrust)) || !std::isfinite(axial_velocity))
    throw std::invalid_argument("induced velocity rate: induced velocity, thrust and axial velocity must be finite");
  const double area = kPi * R * R;
  // Mass-flow velocity max(|V + nu|, |nu|): axial momentum theory |V + nu| on its valid branches, and
  // |nu| beyond the windmill-brake limit nu = -V/2 (T = -rho A V^2 / 2), so that the momentum thrust
  // 2 rho A V_m nu increases monotonically with nu and every thrust has one stable equilibrium.
  const S vn = axial_velocity + nu;
  const S a1 = value_of(vn) < 0.0 ? -vn : vn, a2 = value_of(nu) < 0.0 ? -nu : nu;
  const S v_mass = value_of(a1) < value_of(a2) ? a2 : a1;
  const S momentum_thrust = 2.0 * rho * area * v_mass * nu;
  return (thrust - momentum_thrust) / (kApparentMassFactor * rho * R * R * R);
}
template double induced_velocity_rate_of(const FeatherStopModel&, const double&, const double&, double);
template JacobianDual induced_velocity_rate_of(const FeatherStopModel&, const JacobianDual&, const JacobianDual&, double);

double induced_velocity_rate(const FeatherStopModel& model, double nu, double thrust, double axial_velocity) {
  return induced_velocity_rate_of(model, nu, thrust, axial_velocity);
}

}  // namespace ff::featherstop
