// Small feather-stop models shared by the Jacobian, allocation and benchmark checks: a 3-blade
// gimballed rotor with 10 strips, 3 blade modes (2 collective, 1 cyclic pair) and 4 wing-pylon modes.
#pragma once

#include <cmath>
#include <memory>

#include <Eigen/Dense>

#include "aero/airfoil_set.hpp"
#include "aero/airfoil_table.hpp"
#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "data/featherstop_model.hpp"
#include "core/units.hpp"

namespace ff::featherstop::testing {

/// The semispan-like model of bench/bench_featherstop.cpp. With free_speed the rotor speed is a state
/// (governed engine); with wing_aero the wing has strips and the pylon a vane.
inline FeatherStopModel semispan_like(bool free_speed = false, bool wing_aero = false) {
  FeatherStopModel m;
  Rotor& r = m.rotor;
  r.blade_count = 3;
  r.radius = 3.8;
  r.precone = 2.5 * kDegToRad;
  r.mast_length = 0.9;
  const int n = 10;
  for (int i = 0; i < n; ++i) {
    BladeStation s;
    s.radius = 0.3 + (i + 0.5) * 3.5 / n;
    s.width = 3.5 / n;
    s.mass = 4.0 - 0.2 * i;
    s.chord = 0.35;
    s.cg_offset = 0.01;
    s.pitch_inertia = 0.02;
    s.twist = (-30.0 * kDegToRad) * (s.radius - 0.3) / 3.5;
    s.ac_offset = 0.02;
    r.stations.push_back(s);
  }
  auto shape = [&](double p) {
    std::vector<double> v;
    for (const auto& s : r.stations) v.push_back(std::pow((s.radius - 0.3) / 3.5, p));
    return v;
  };
  BladeMode f1{"flap1", BladeModeKind::collective, 25.0, 0.01, shape(1.5), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  BladeMode l1{"lag1", BladeModeKind::collective, 40.0, 0.01, std::vector<double>(n, 0.0), shape(1.2), std::vector<double>(n, 0.0)};
  BladeMode c1{"flapc", BladeModeKind::cyclic, 30.0, 0.01, shape(1.6), shape(0.3), shape(1.0)};
  for (double& t : c1.torsion) t *= 0.02;
  for (double& x : c1.lag) x *= 0.05;
  r.blade_modes.reference_rotor_speed = 40.0;
  r.blade_modes.modes = {f1, l1, c1};
  r.flapping = FlappingModel::gimbal;
  r.gimbal.restraint = rotor::HubRestraint(5.0e4, 3.0e4);
  r.gimbal.damping = 50.0;
  r.speed.schedule = rotor::CollectiveSchedule::constant(40.0);
  if (free_speed) {
    r.speed.mode = RotorSpeedMode::free;
    r.speed.drive.shaft_inertia = 20.0;
    r.speed.drive.engine_torque = 2000.0;
    r.speed.drive.governor_gain = 500.0;
    r.speed.drive.governed_speed = 40.0;
  }
  r.controls.collective = rotor::CollectiveSchedule::linear_ramp(0.2, 0.6, 1.0, 1.4);
  r.controls.delta3 = -15.0 * kDegToRad;
  r.controls.lateral_cyclic = 0.01;
  r.airfoils = std::make_shared<const aero::AirfoilSet>(std::vector<aero::AirfoilSection>{
      {"thin", 0.0, 1.0, std::make_shared<const aero::AirfoilTable>(aero::thin_airfoil_table())}});
  r.inflow = InflowModel::momentum;
  const int strips = wing_aero ? 4 : 0;
  for (int k = 0; k < 4; ++k) {
    airframe::AirframeMode md;
    md.frequency = 15.0 + 10.0 * k;
    md.generalized_mass = 300.0;
    md.ca.phi_x = 0.3 * (k % 2);
    md.ca.phi_z = 1.0 - 0.2 * k;
    md.ca.phi_theta = 0.2 * k;
    md.ca.phi_psi = 0.1 * (k % 3);
    for (int s = 0; s < strips; ++s) {
      const double eta = (s + 0.5) / strips;
      md.strips.phi_x.push_back(0.2 * eta * (k % 2));
      md.strips.phi_z.push_back(eta * eta * (1.0 - 0.3 * k));
      md.strips.phi_theta.push_back(0.1 * eta * k);
    }
    m.wing_pylon.modes.push_back(md);
  }
  for (int s = 0; s < strips; ++s) {
    WingStrip w;
    w.span = 1.0 + s;
    w.section.chord = 1.5;
    w.section.length = 1.0;
    w.section.lift_slope = 5.7;
    w.section.drag_b1 = 0.01;
    w.section.drag_b2 = 0.02;
    w.section.drag_b3 = 0.3;
    w.section.ac_ahead_of_elastic_axis = 0.1;
    w.section.elastic_axis_to_strip = 0.05;
    m.wing_pylon.strips.push_back(w);
  }
  m.wing_pylon.damping_ratio.assign(4, 0.02);
  m.wing_pylon.gravity_generalized_force = {10.0, -5.0, 2.0, 1.0};
  m.flight.airspeed = 90.0;
  m.flight.density = 1.225;
  m.flight.gravity = 9.81;
  m.flight.wing_angle_of_attack = 2.0 * kDegToRad;
  return m;
}

/// A state away from equilibrium: every coordinate and rate nonzero (so no term is at a special value).
inline Eigen::VectorXd busy_state(const FeatherStopDynamics& d) {
  const auto& L = d.layout();
  Eigen::VectorXd x = d.undeflected_state();
  for (int i = 0; i < L.n; ++i) {
    if (i == L.psi) continue;
    x(i) = 0.01 * std::sin(1.0 + i);
    x(L.n + i) += 0.2 * std::cos(2.0 + i);
  }
  if (L.psi >= 0) x(L.psi) = 0.7;
  if (L.inflow >= 0) x(L.inflow) = 3.0;
  return x;
}

}  // namespace ff::featherstop::testing
