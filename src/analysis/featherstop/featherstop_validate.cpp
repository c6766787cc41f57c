// Consistency checks of a feather-stop model (featherstop_validate.hpp).
#include "analysis/featherstop/featherstop_validate.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/featherstop/featherstop_excitation.hpp"
#include "analysis/featherstop/featherstop_jet.hpp"

namespace ff::featherstop {

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
[[noreturn]] void bad(const std::string& what, const std::string& expected, const std::string& found) {
  throw std::invalid_argument("featherstop model: " + what + ": expected " + expected + ", found " + found);
}
void finite(double v, const std::string& what) {
  if (!std::isfinite(v)) bad(what, "a finite value", num(v));
}
void non_negative(double v, const std::string& what) {
  if (!std::isfinite(v) || v < 0.0) bad(what, "a finite value >= 0", num(v));
}
void positive(double v, const std::string& what) {
  if (!std::isfinite(v) || v <= 0.0) bad(what, "a finite value > 0", num(v));
}
void length(std::size_t n, std::size_t expected, const std::string& what, const std::string& of) {
  if (n != expected) bad(what, std::to_string(expected) + " values (" + of + ")", std::to_string(n));
}
std::string idx(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

}  // namespace

void validate(const FeatherStopModel& model) {
  const Rotor& r = model.rotor;
  const int nb = r.blade_count;
  if (nb < 2) bad("rotor.blade_count", ">= 2", std::to_string(nb));
  if (r.flapping == FlappingModel::gimbal && nb < 3)
    bad("rotor.blade_count", ">= 3 with a gimbal (eqs. 41-43)", std::to_string(nb));
  positive(r.radius, "rotor.radius");
  finite(r.precone, "rotor.precone");
  finite(r.mast_length, "rotor.mast_length");
  if (r.stations.empty()) bad("rotor.stations", "at least one station", "none");
  double inertia = 0.0;
  for (std::size_t i = 0; i < r.stations.size(); ++i) {
    const BladeStation& s = r.stations[i];
    const std::string b = idx("rotor.stations", i);
    non_negative(s.radius, b + ".radius");
    if (i > 0 && !(s.radius > r.stations[i - 1].radius))
      bad(b + ".radius", "> " + num(r.stations[i - 1].radius) + " (radii strictly increasing)", num(s.radius));
    non_negative(s.width, b + ".width");
    non_negative(s.mass, b + ".mass");
    non_negative(s.pitch_inertia, b + ".pitch_inertia");
    if (s.pitch_inertia > 0.0 && !(s.mass > 0.0))
      bad(b + ".mass", "> 0 where pitch_inertia > 0 (the inertia is a chordwise mass pair)", num(s.mass));
    finite(s.cg_offset, b + ".cg_offset");
    non_negative(s.chord, b + ".chord");
    finite(s.twist, b + ".twist");
    finite(s.ac_offset, b + ".ac_offset");
    inertia += s.mass * s.radius * s.radius;
  }
  if (r.flapping == FlappingModel::gimbal && !(inertia > 0.0))
    bad("rotor.stations", "blade mass outboard of the hub centre (gimbal flapping inertia > 0)", "zero inertia");

  const BladeModes& bm = r.blade_modes;
  non_negative(bm.reference_rotor_speed, "rotor.blade_modes.reference_rotor_speed");
  const std::size_t max_modes = static_cast<std::size_t>(kMaxLocalCoordinates - 8);
  if (bm.modes.size() > max_modes)
    bad("rotor.blade_modes.modes", "at most " + std::to_string(max_modes) + " modes", std::to_string(bm.modes.size()));
  for (std::size_t j = 0; j < bm.modes.size(); ++j) {
    const BladeMode& m = bm.modes[j];
    const std::string b = idx("rotor.blade_modes.modes", j);
    non_negative(m.frequency, b + ".frequency");
    non_negative(m.damping_ratio, b + ".damping_ratio");
    const std::string of = "one per blade station";
    length(m.flap.size(), r.stations.size(), b + ".flap", of);
    length(m.lag.size(), r.stations.size(), b + ".lag", of);
    length(m.torsion.size(), r.stations.size(), b + ".torsion", of);
    for (std::size_t i = 0; i < r.stations.size(); ++i) {
      finite(m.flap[i], idx(b + ".flap", i));
      finite(m.lag[i], idx(b + ".lag", i));
      finite(m.torsion[i], idx(b + ".torsion", i));
    }
    if (bm.coupling == BladeModeCoupling::multiblade && m.kind == BladeModeKind::cyclic && nb < 3)
      bad("rotor.blade_count", ">= 3 for the cyclic mode " + b + " (eqs. 58-62)", std::to_string(nb));
  }
  for (const auto* tip : {&bm.tip_flap, &bm.tip_lag}) {
    const std::string name = tip == &bm.tip_flap ? "rotor.blade_modes.tip_flap" : "rotor.blade_modes.tip_lag";
    for (std::size_t j = 0; j < tip->size(); ++j) finite((*tip)[j], idx(name, j));
  }

  if (r.flapping == FlappingModel::gimbal) {
    non_negative(r.gimbal.damping, "rotor.gimbal.damping");
    if (r.gimbal.has_stops) {
      if (!(r.gimbal.stops.upper > r.gimbal.stops.lower))
        bad("rotor.gimbal.stops.upper", "> lower (" + num(r.gimbal.stops.lower) + ")", num(r.gimbal.stops.upper));
      non_negative(r.gimbal.stops.stiffness, "rotor.gimbal.stops.stiffness");
    }
  }
  if (r.load_station_radius >= 0.0 && !r.stations.empty() && !(r.load_station_radius < r.stations.back().radius))
    bad("rotor.load_station_radius", "< the tip station radius " + num(r.stations.back().radius), num(r.load_station_radius));
  if (r.blade_flap_stops.enabled) {
    if (bm.modes.empty()) bad("rotor.blade_flap_stops", "blade modes (the stops act on the modal flap)", "no modes");
    if (!(r.stations.back().radius > r.blade_flap_stops.hinge_radius))
      bad("rotor.blade_flap_stops.hinge_radius", "< the tip station radius " + num(r.stations.back().radius),
          num(r.blade_flap_stops.hinge_radius));
    if (!(r.blade_flap_stops.stops.upper > r.blade_flap_stops.stops.lower))
      bad("rotor.blade_flap_stops.stops.upper", "> lower", num(r.blade_flap_stops.stops.upper));
    non_negative(r.blade_flap_stops.stops.stiffness, "rotor.blade_flap_stops.stops.stiffness");
  }
  if (r.speed.mode == RotorSpeedMode::free) {
    const DriveTrain& d = r.speed.drive;
    positive(d.shaft_inertia, "rotor.speed.drive.shaft_inertia");
    non_negative(d.brake_torque, "rotor.speed.drive.brake_torque");
    positive(d.brake_smoothing_speed, "rotor.speed.drive.brake_smoothing_speed");
    finite(d.engine_torque, "rotor.speed.drive.engine_torque");
    finite(d.governor_gain, "rotor.speed.drive.governor_gain");
  }
  finite(r.controls.delta3, "rotor.controls.delta3");
  if (std::abs(r.controls.delta3) >= 1.5)
    bad("rotor.controls.delta3", "|delta3| < 1.5 rad", num(r.controls.delta3));

  const WingPylon& w = model.wing_pylon;
  const std::size_t nw = w.modes.size();
  if (!w.damping_ratio.empty()) length(w.damping_ratio.size(), nw, "wing_pylon.damping_ratio", "one per mode");
  if (!w.gravity_generalized_force.empty())
    length(w.gravity_generalized_force.size(), nw, "wing_pylon.gravity_generalized_force", "one per mode");
  for (std::size_t i = 0; i < nw; ++i) {
    const auto& m = w.modes[i];
    const std::string b = idx("wing_pylon.modes", i);
    positive(m.generalized_mass, b + ".generalized_mass");
    non_negative(m.frequency, b + ".frequency");
    if (!w.damping_ratio.empty()) non_negative(w.damping_ratio[i], idx("wing_pylon.damping_ratio", i));
    if (!w.strips.empty()) {
      length(m.strips.phi_x.size(), w.strips.size(), b + ".strips.phi_x", "one per wing strip");
      length(m.strips.phi_z.size(), w.strips.size(), b + ".strips.phi_z", "one per wing strip");
      length(m.strips.phi_theta.size(), w.strips.size(), b + ".strips.phi_theta", "one per wing strip");
    }
  }
  if (!w.steady_force.empty()) length(w.steady_force.size(), nw, "wing_pylon.steady_force", "one per mode");
  if (w.tail.active()) {
    length(w.tail.phi_x.size(), nw, "wing_pylon.tail.phi_x", "one per wing-pylon mode");
    length(w.tail.phi_z.size(), nw, "wing_pylon.tail.phi_z", "one per wing-pylon mode");
    length(w.tail.phi_theta.size(), nw, "wing_pylon.tail.phi_theta", "one per wing-pylon mode");
    if (!(w.tail.downwash_gradient >= 0.0 && w.tail.downwash_gradient < 1.0))
      bad("wing_pylon.tail.downwash_gradient", "in [0, 1)", num(w.tail.downwash_gradient));
  }
  for (std::size_t p = 0; p < w.response_points.size(); ++p) {
    const auto& rp = w.response_points[p];
    const std::string b = "wing_pylon.response_points[" + rp.name + "]";
    length(rp.phi_x.size(), nw, b + ".phi_x", "one per wing-pylon mode");
    length(rp.phi_y.size(), nw, b + ".phi_y", "one per wing-pylon mode");
    length(rp.phi_z.size(), nw, b + ".phi_z", "one per wing-pylon mode");
  }
  for (const auto& ml : w.modal_loads)
    length(ml.coefficient.size(), nw, "wing_pylon.modal_loads[" + ml.name + "].coefficient", "one per wing-pylon mode");
  finite(w.conversion_angle, "wing_pylon.conversion_angle");

  const FlightCondition& f = model.flight;
  finite(f.airspeed, "flight.airspeed");
  non_negative(f.density, "flight.density");
  positive(f.speed_of_sound, "flight.speed_of_sound");
  finite(f.gravity, "flight.gravity");
  finite(f.wing_angle_of_attack, "flight.wing_angle_of_attack");
  validate_excitation(model);
}

}  // namespace ff::featherstop
