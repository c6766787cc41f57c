// The two routes to a feather-stop model build the same model: the case file (io reads it into
// assembly::FeatherStopInputs, assembly::featherstop_model builds it) and C++ alone (the example's
// aircraft.yaml as a model::Aircraft plus a FeatherStopAssembly typed here, assembly::featherstop_model).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "analysis/featherstop/featherstop_case.hpp"
#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "assembly/aircraft_models.hpp"
#include "assembly/featherstop_assembly.hpp"
#include "core/input.hpp"
#include "core/units.hpp"
#include "io/airframe_input.hpp"
#include "io/blade_input.hpp"
#include "io/featherstop_input.hpp"
#include "test_support.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;

namespace {

// Both routes run the same floating-point operations on the same SI numbers (the case's values converted
// once by the same unit factors), so they agree to round-off; 1e-12 relative leaves room for a sum formed
// in another order (a few thousand ulps) and catches any difference of input or method.
constexpr double kRel = 1e-12;

std::string example(const std::string& rel) { return std::string(FEATHERFOLD_EXAMPLES_DIR) + "/" + rel; }

const UnitSystem& inch() { return *find_unit_system("in-lbf-s"); }
double in(double v) { return inch().to_si(v, dim::length); }

// The example's aircraft.yaml (its rotor: and airframe: sections, read by io) as one model::Aircraft.
model::Aircraft aircraft_of(const std::string& folder) {
  auto file = open_case_file(example(folder + "/aircraft.yaml"));
  model::Aircraft a;
  {
    CaseNode root(file.root, "", file.context);
    root.mark_used("units");
    CaseNode r = root.child("rotor");
    assembly::fill_from(a, io::read_rotor(r));
    CaseNode f = root.child("airframe");
    assembly::fill_from(a, io::read_airframe(f));
    CaseNode d = root.child("drive");
    a.drive = io::read_drive(d);
    root.mark_used("title");
    root.mark_used("folding");
  }
  return a;
}

void near(double a, double b, const std::string& what, double scale = 0.0) {
  const double tol = kRel * std::max({std::abs(a), std::abs(b), scale});
  EXPECT_LE(std::abs(a - b), tol) << what << ": " << a << " vs " << b;
}
void near(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  double scale = 0.0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < a.size(); ++i) near(a[i], b[i], what + "[" + std::to_string(i) + "]", scale);
}
void near(const rotor::CollectiveSchedule& a, const rotor::CollectiveSchedule& b, const std::string& what) {
  near(a.times(), b.times(), what + ".times");
  near(a.values(), b.values(), what + ".values");
}
void near(const rotor::FlappingStops& a, const rotor::FlappingStops& b, const std::string& what) {
  near(a.lower, b.lower, what + ".lower");
  near(a.upper, b.upper, what + ".upper");
  near(a.stiffness, b.stiffness, what + ".stiffness");
}
void near(const airframe::ConversionAxisModeData& a, const airframe::ConversionAxisModeData& b, const std::string& w) {
  near(a.phi_x, b.phi_x, w + ".phi_x");
  near(a.phi_y, b.phi_y, w + ".phi_y");
  near(a.phi_z, b.phi_z, w + ".phi_z");
  near(a.phi_psi, b.phi_psi, w + ".phi_psi");
  near(a.phi_theta, b.phi_theta, w + ".phi_theta");
}
void near(const aero::WingStripSection& a, const aero::WingStripSection& b, const std::string& w) {
  near(a.chord, b.chord, w + ".chord");
  near(a.length, b.length, w + ".length");
  near(a.lift_slope, b.lift_slope, w + ".lift_slope");
  near(a.drag_b1, b.drag_b1, w + ".drag_b1");
  near(a.drag_b2, b.drag_b2, w + ".drag_b2");
  near(a.drag_b3, b.drag_b3, w + ".drag_b3");
  near(a.ac_ahead_of_elastic_axis, b.ac_ahead_of_elastic_axis, w + ".ac");
  near(a.elastic_axis_to_strip, b.elastic_axis_to_strip, w + ".elastic_axis_to_strip");
}
void near(const featherstop::SweptHarmonic& a, const featherstop::SweptHarmonic& b, const std::string& w) {
  near(a.amplitude, b.amplitude, w + ".amplitude");
  near(a.frequency, b.frequency, w + ".frequency");
  near(a.sweep_rate, b.sweep_rate, w + ".sweep_rate");
}
void near(const featherstop::GustComponent& a, const featherstop::GustComponent& b, const std::string& w) {
  EXPECT_EQ(a.shape, b.shape) << w;
  near(a.amplitude, b.amplitude, w + ".amplitude");
  near(a.frequency, b.frequency, w + ".frequency");
  near(a.start_time, b.start_time, w + ".start_time");
  near(a.length, b.length, w + ".length");
}

// Every field of the model.
void expect_same_model(const featherstop::FeatherStopModel& a, const featherstop::FeatherStopModel& b) {
  EXPECT_EQ(a.title, b.title);
  const auto &ra = a.rotor, &rb = b.rotor;
  EXPECT_EQ(ra.blade_count, rb.blade_count);
  near(ra.radius, rb.radius, "radius");
  near(ra.precone, rb.precone, "precone");
  near(ra.mast_length, rb.mast_length, "mast_length");
  ASSERT_EQ(ra.stations.size(), rb.stations.size());
  for (std::size_t i = 0; i < ra.stations.size(); ++i) {
    const auto &x = ra.stations[i], &y = rb.stations[i];
    const std::string s = "stations[" + std::to_string(i) + "]";
    near(x.radius, y.radius, s + ".radius");
    near(x.width, y.width, s + ".width");
    near(x.mass, y.mass, s + ".mass");
    near(x.cg_offset, y.cg_offset, s + ".cg_offset");
    near(x.pitch_inertia, y.pitch_inertia, s + ".pitch_inertia");
    near(x.chord, y.chord, s + ".chord");
    near(x.twist, y.twist, s + ".twist");
    near(x.ac_offset, y.ac_offset, s + ".ac_offset");
  }
  EXPECT_EQ(ra.blade_modes.coupling, rb.blade_modes.coupling);
  near(ra.blade_modes.reference_rotor_speed, rb.blade_modes.reference_rotor_speed, "reference_rotor_speed");
  ASSERT_EQ(ra.blade_modes.modes.size(), rb.blade_modes.modes.size());
  for (std::size_t j = 0; j < ra.blade_modes.modes.size(); ++j) {
    const auto &x = ra.blade_modes.modes[j], &y = rb.blade_modes.modes[j];
    const std::string s = "blade_modes[" + std::to_string(j) + "]";
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.kind, y.kind);
    near(x.frequency, y.frequency, s + ".frequency");
    near(x.damping_ratio, y.damping_ratio, s + ".damping_ratio");
    near(x.flap, y.flap, s + ".flap");
    near(x.lag, y.lag, s + ".lag");
    near(x.torsion, y.torsion, s + ".torsion");
  }
  near(ra.blade_modes.tip_flap, rb.blade_modes.tip_flap, "tip_flap");
  near(ra.blade_modes.tip_lag, rb.blade_modes.tip_lag, "tip_lag");
  EXPECT_EQ(ra.flapping, rb.flapping);
  for (double w : {0.0, 10.0, 100.0}) {
    near(ra.gimbal.restraint.k_a(w), rb.gimbal.restraint.k_a(w), "k_a");
    near(ra.gimbal.restraint.k_b(w), rb.gimbal.restraint.k_b(w), "k_b");
  }
  EXPECT_EQ(ra.gimbal.has_stops, rb.gimbal.has_stops);
  near(ra.gimbal.stops, rb.gimbal.stops, "gimbal.stops");
  near(ra.gimbal.damping, rb.gimbal.damping, "gimbal.damping");
  EXPECT_EQ(ra.gimbal.lockout.locked_from_start, rb.gimbal.lockout.locked_from_start);
  near(ra.gimbal.lockout.at_time, rb.gimbal.lockout.at_time, "lockout.at_time");
  near(ra.gimbal.lockout.below_rotor_speed, rb.gimbal.lockout.below_rotor_speed, "lockout.below_rotor_speed");
  EXPECT_EQ(ra.speed.mode, rb.speed.mode);
  near(ra.speed.schedule, rb.speed.schedule, "speed.schedule");
  const auto &da = ra.speed.drive, &db = rb.speed.drive;
  near(da.shaft_inertia, db.shaft_inertia, "shaft_inertia");
  near(da.engine_torque, db.engine_torque, "engine_torque");
  near(da.governor_gain, db.governor_gain, "governor_gain");
  near(da.governed_speed, db.governed_speed, "governed_speed");
  near(da.max_engine_torque, db.max_engine_torque, "max_engine_torque");
  near(da.clutch_release_time, db.clutch_release_time, "clutch_release_time");
  near(da.brake_time, db.brake_time, "brake_time");
  near(da.brake_torque, db.brake_torque, "brake_torque");
  near(da.brake_smoothing_speed, db.brake_smoothing_speed, "brake_smoothing_speed");
  near(ra.controls.collective, rb.controls.collective, "collective");
  near(ra.controls.lateral_cyclic, rb.controls.lateral_cyclic, "lateral_cyclic");
  near(ra.controls.longitudinal_cyclic, rb.controls.longitudinal_cyclic, "longitudinal_cyclic");
  near(ra.controls.delta3, rb.controls.delta3, "delta3");
  ASSERT_EQ(ra.airfoils == nullptr, rb.airfoils == nullptr);
  EXPECT_EQ(ra.pitch_damping.enabled, rb.pitch_damping.enabled);
  near(ra.pitch_damping.stall_deg, rb.pitch_damping.stall_deg, "stall_deg");
  near(ra.pitch_damping.zero_deg, rb.pitch_damping.zero_deg, "zero_deg");
  near(ra.torsion_frequency, rb.torsion_frequency, "torsion_frequency");
  EXPECT_EQ(ra.inflow, rb.inflow);
  EXPECT_EQ(ra.blade_flap_stops.enabled, rb.blade_flap_stops.enabled);
  near(ra.blade_flap_stops.hinge_radius, rb.blade_flap_stops.hinge_radius, "hinge_radius");
  near(ra.blade_flap_stops.stops, rb.blade_flap_stops.stops, "blade_flap_stops");

  const auto &wa = a.wing_pylon, &wb = b.wing_pylon;
  ASSERT_EQ(wa.modes.size(), wb.modes.size());
  for (std::size_t j = 0; j < wa.modes.size(); ++j) {
    const auto &x = wa.modes[j], &y = wb.modes[j];
    const std::string s = "wing_modes[" + std::to_string(j) + "]";
    EXPECT_EQ(x.name, y.name);
    near(x.frequency, y.frequency, s + ".frequency");
    near(x.generalized_mass, y.generalized_mass, s + ".generalized_mass");
    near(x.generalized_mass_eq95, y.generalized_mass_eq95, s + ".generalized_mass_eq95");
    near(x.ca, y.ca, s + ".ca");
    near(x.strips.phi_x, y.strips.phi_x, s + ".strips.phi_x");
    near(x.strips.phi_z, y.strips.phi_z, s + ".strips.phi_z");
    near(x.strips.phi_theta, y.strips.phi_theta, s + ".strips.phi_theta");
  }
  near(wa.damping_ratio, wb.damping_ratio, "wing damping_ratio");
  ASSERT_EQ(wa.strips.size(), wb.strips.size());
  for (std::size_t i = 0; i < wa.strips.size(); ++i) {
    const std::string s = "wing_strips[" + std::to_string(i) + "]";
    near(wa.strips[i].span, wb.strips[i].span, s + ".span");
    near(wa.strips[i].section, wb.strips[i].section, s + ".section");
    near(wa.strips[i].mass, wb.strips[i].mass, s + ".mass");
    near(wa.strips[i].cg_offset, wb.strips[i].cg_offset, s + ".cg_offset");
  }
  ASSERT_EQ(wa.response_points.size(), wb.response_points.size());
  for (std::size_t i = 0; i < wa.response_points.size(); ++i) {
    const auto &x = wa.response_points[i], &y = wb.response_points[i];
    EXPECT_EQ(x.name, y.name);
    near(x.phi_x, y.phi_x, x.name + ".phi_x");
    near(x.phi_y, y.phi_y, x.name + ".phi_y");
    near(x.phi_z, y.phi_z, x.name + ".phi_z");
  }
  ASSERT_EQ(wa.modal_loads.size(), wb.modal_loads.size());
  for (std::size_t i = 0; i < wa.modal_loads.size(); ++i) near(wa.modal_loads[i].coefficient, wb.modal_loads[i].coefficient, "modal_load");
  near(wa.gravity_generalized_force, wb.gravity_generalized_force, "gravity_generalized_force");
  near(wa.conversion_angle, wb.conversion_angle, "conversion_angle");

  near(a.flight.airspeed, b.flight.airspeed, "airspeed");
  near(a.flight.density, b.flight.density, "density");
  near(a.flight.speed_of_sound, b.flight.speed_of_sound, "speed_of_sound");
  near(a.flight.wing_angle_of_attack, b.flight.wing_angle_of_attack, "wing_angle_of_attack");
  near(a.flight.gravity, b.flight.gravity, "gravity");
  EXPECT_EQ(a.interference.enabled, b.interference.enabled);
  near(a.interference.section.chord, b.interference.section.chord, "interference chord");
  near(a.interference.section.thickness_ratio, b.interference.section.thickness_ratio, "interference t/c");
  near(a.interference.placement.le_to_conversion_axis, b.interference.placement.le_to_conversion_axis, "L");
  near(a.interference.placement.span_offset, b.interference.placement.span_offset, "Y_CA");
  near(a.interference.placement.sweep, b.interference.placement.sweep, "interference sweep");
  near(a.interference.placement.angle_of_attack, b.interference.placement.angle_of_attack, "interference alpha");

  const auto &xa = a.excitation, &xb = b.excitation;
  near(xa.gust.head_on, xb.gust.head_on, "gust.head_on");
  near(xa.gust.vertical, xb.gust.vertical, "gust.vertical");
  near(xa.cyclic.start_time, xb.cyclic.start_time, "cyclic.start_time");
  EXPECT_EQ(xa.cyclic.phase, xb.cyclic.phase);
  near(xa.cyclic.lateral_cos, xb.cyclic.lateral_cos, "lateral_cos");
  near(xa.cyclic.lateral_sin, xb.cyclic.lateral_sin, "lateral_sin");
  near(xa.cyclic.longitudinal_cos, xb.cyclic.longitudinal_cos, "longitudinal_cos");
  near(xa.cyclic.longitudinal_sin, xb.cyclic.longitudinal_sin, "longitudinal_sin");
  near(xa.vane.area, xb.vane.area, "vane.area");
  near(xa.vane.lift_slope, xb.vane.lift_slope, "vane.lift_slope");
  near(xa.vane.steady_incidence, xb.vane.steady_incidence, "vane.steady_incidence");
  near(xa.vane.start_time, xb.vane.start_time, "vane.start_time");
  near(xa.vane.oscillation, xb.vane.oscillation, "vane.oscillation");
  EXPECT_EQ(xa.vane.phase, xb.vane.phase);
  near(xa.vane.phi_x, xb.vane.phi_x, "vane.phi_x");
  near(xa.vane.phi_y, xb.vane.phi_y, "vane.phi_y");
  near(xa.vane.phi_z, xb.vane.phi_z, "vane.phi_z");
}

// The right-hand side of both models at a few states (the airfoil tables, which the field comparison only
// sees as present, enter here): the undeflected state at three times of the schedules, then states with
// every coordinate and rate set.
void expect_same_rhs(const featherstop::FeatherStopModel& a, const featherstop::FeatherStopModel& b) {
  const featherstop::FeatherStopDynamics da(a), db(b);
  const auto n = static_cast<Eigen::Index>(da.layout().state_size);
  ASSERT_EQ(n, static_cast<Eigen::Index>(db.layout().state_size));
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd x = da.undeflected_state();
    if (k > 0)
      for (Eigen::Index i = 0; i < n; ++i) x(i) += 1e-3 * k * std::sin(1.0 + 0.7 * static_cast<double>(i));
    const double t = 0.3 * k;
    Eigen::VectorXd fa, fb;
    featherstop::DynamicsOutputs oa, ob;
    ASSERT_TRUE(da.rhs(t, x, false, fa, &oa));
    ASSERT_TRUE(db.rhs(t, x, false, fb, &ob));
    const std::string at = " at t = " + std::to_string(t);
    near(std::vector<double>(fa.data(), fa.data() + n), std::vector<double>(fb.data(), fb.data() + n), "x_dot" + at);
    const auto outputs = [](const featherstop::DynamicsOutputs& o) {
      return std::vector<double>{o.hub_force.x(), o.hub_force.y(), o.hub_force.z(), o.hub_moment.x(), o.hub_moment.y(),
                                 o.hub_moment.z(), o.blade1_root(0), o.blade1_root(1), o.blade1_root(2), o.blade1_root(3),
                                 o.thrust, o.torque, o.power, o.kinetic_energy, o.potential_energy, o.collective};
    };
    near(outputs(oa), outputs(ob), "outputs" + at);
  }
}

struct Example {
  std::string folder, file;
  /// eq. 132's geometry as the case files typed it before aircraft.yaml carried it: chord, t/c, L, sweep
  /// (positive forward); semispan: 12-in chord, shaft over the 30 % chord elastic axis, t/c 0.15 assumed;
  /// D270A: Table II-I tip chord 107 in, 64X15, CA at 35.75 % of the tip chord, 6 deg forward sweep.
  std::array<double, 4> typed_interference{};
  assembly::FeatherStopAssembly options;
  model::FlightCondition flight;
  /// Checks of the aircraft's hardware that the case files typed before aircraft.yaml carried it.
  std::function<void(const model::Aircraft&)> hardware;
};

// The semispan feather-stop cases of examples/semispan (featherstop_feather*.yaml, featherstop_unfeather.yaml)
// typed in C++.
Example semispan(const std::string& file) {
  Example e{"semispan", file, {in(12.0), 0.15, in(3.6), 0.0}, {}, {}, {}};
  auto& o = e.options;
  const auto& u = inch();
  o.strip_count = 10;
  o.flapping = featherstop::FlappingModel::gimbal;
  o.hub_restraint = rotor::HubRestraint(u.to_si(338.0, dim::moment), u.to_si(338.0, dim::moment));
  // the hardware the case files typed before aircraft.yaml carried it (checked against the aircraft read)
  e.hardware = [](const model::Aircraft& a) {
    near(a.rotor.ac_offset, 0.0, "rotor.ac_offset", 1.0);
    EXPECT_EQ(a.rotor.airfoil, "report_fig11");
    ASSERT_TRUE(a.rotor.hub.flapping_stops.has_value());
    near(a.rotor.hub.flapping_stops->lower, -12.0 * kDegToRad, "stops lower");
    near(a.rotor.hub.flapping_stops->upper, 12.0 * kDegToRad, "stops upper");
    near(a.rotor.hub.flapping_stops->stiffness, inch().to_si(1.0e5, dim::moment), "stops stiffness");
    near(a.drive.shaft_inertia, inch().to_si(0.2, dim::mass_moment_of_inertia), "drive.shaft_inertia");
    near(a.wing.strip_lift_slope.value_or(0.0), 6.2832, "wing.strip_lift_slope");
    near(a.wing.strip_drag.value_or(std::array<double, 3>{})[0], 0.008, "wing.strip_drag b1");
    near(a.wing.strip_ac_offset.value_or(0.0), in(0.6), "wing.strip_ac_offset");
  };
  o.blade_modes = assembly::BladeBasisOptions{};
  o.blade_modes->rotor_speed = 775.0 * kRpmToRadPerSec;
  o.blade_modes->collective = 55.0 * kDegToRad;
  o.blade_modes->collective_modes = 1;
  o.blade_modes->cyclic_modes = 1;
  o.blade_modes->damping_ratio = 0.01;
  o.speed.mode = featherstop::RotorSpeedMode::free;
  o.speed.schedule = rotor::CollectiveSchedule::constant(775.0 * kRpmToRadPerSec);
  o.collective = rotor::CollectiveSchedule::linear_ramp(0.05, 0.0, 0.47, 108.0 * kDegToRad);
  o.windmilling_values = {0};  // from_deg: windmilling
  e.flight.airspeed = 0.365 * 175.0 * kMetresPerKnot;
  e.flight.atmosphere = {u.to_si(1.1463e-7, dim::density), u.to_si(13397.0, dim::velocity)};
  e.flight.wing_angle_of_attack = 3.6 * kDegToRad;
  o.interference = assembly::InterferenceSource::aircraft_wing;
  assembly::WingPylonAssembly w;
  w.conversion_angle = 0.6 * kDegToRad;
  w.blades_in = assembly::BladeMassPolicy::pylon;
  w.options.mode_count = 4;
  w.options.element_count = 20;
  w.damping_ratio = {0.01};
  // no wing_strips: the aircraft wing's (chord column, strip_lift_slope, strip_drag, strip_ac_offset)
  assembly::ResponsePointRequest hub;
  hub.name = "hub";
  hub.offset = {in(12.5), 0.0, 0.0};
  assembly::ResponsePointRequest mid;
  mid.name = "wing_mid";
  mid.on = assembly::ResponsePointRequest::On::wing;
  mid.span = in(16.5);
  w.response_points = {hub, mid};
  o.wing_pylon = w;
  return e;
}

// The D270A feather-stop cases of examples/d270a (featherstop_feather_1s.yaml, _5s.yaml) typed in C++.
Example d270a(const std::string& file, double t2) {
  Example e{"d270a", file, {in(107.0), 0.15, in(38.3), 6.0 * kDegToRad}, {}, {}, {}};
  auto& o = e.options;
  const auto& u = inch();
  o.strip_count = 10;
  o.flapping = featherstop::FlappingModel::gimbal;
  o.lockout.locked_from_start = true;
  e.hardware = [](const model::Aircraft& a) {
    near(a.rotor.ac_offset, 0.0, "rotor.ac_offset", 1.0);
    EXPECT_EQ(a.rotor.airfoil, "report_fig11");
    EXPECT_FALSE(a.rotor.hub.flapping_stops.has_value());
    near(a.drive.shaft_inertia, inch().to_si(5.0e4, dim::mass_moment_of_inertia), "drive.shaft_inertia");
    near(a.wing.strip_lift_slope.value_or(0.0), 5.73, "wing.strip_lift_slope");
    near(a.wing.strip_drag.value_or(std::array<double, 3>{})[0], 0.008, "wing.strip_drag b1");
    near(a.wing.strip_ac_offset.value_or(0.0), in(5.35), "wing.strip_ac_offset");
  };
  o.blade_modes = assembly::BladeBasisOptions{};
  o.blade_modes->rotor_speed = 225.0 * kRpmToRadPerSec;
  o.blade_modes->collective = 52.6 * kDegToRad;
  o.blade_modes->root_conditions_of = rotor::RotorType::hingeless;
  o.blade_modes->collective_modes = 1;
  o.blade_modes->cyclic_modes = 2;
  o.blade_modes->damping_ratio = 0.01;
  o.speed.mode = featherstop::RotorSpeedMode::free;
  o.speed.schedule = rotor::CollectiveSchedule::constant(225.0 * kRpmToRadPerSec);
  o.collective = rotor::CollectiveSchedule::linear_ramp(0.2, 0.0, t2, 106.1 * kDegToRad);
  o.windmilling_values = {0};
  e.flight.airspeed = 175.0 * kMetresPerKnot;
  e.flight.atmosphere = {u.to_si(1.1463e-7, dim::density), u.to_si(13397.0, dim::velocity)};
  e.flight.wing_angle_of_attack = 3.7 * kDegToRad;
  o.interference = assembly::InterferenceSource::aircraft_wing;
  assembly::WingPylonAssembly w;
  w.blades_in = assembly::BladeMassPolicy::rotor;
  w.options.mode_count = 4;
  w.options.element_count = 20;
  w.damping_ratio = {0.02};
  // no wing_strips: the aircraft wing's (chords 157 to 107 in, strip_lift_slope 5.73, CD 0.008, ac 5.35 in)
  assembly::ResponsePointRequest tip;
  tip.name = "wing_tip";
  tip.on = assembly::ResponsePointRequest::On::wing;
  tip.span = in(387.36);
  w.response_points = {tip};
  o.wing_pylon = w;
  return e;
}

void expect_routes_agree(Example e, const std::string& title) {
  SCOPED_TRACE(e.folder + "/" + e.file);
  auto from_file = io::load_featherstop_case(example(e.folder + "/" + e.file));
  featherstop::assemble(from_file);
  const auto a = aircraft_of(e.folder);
  if (e.hardware) e.hardware(a);
  e.options.title = title;
  std::vector<std::string> notes;
  const auto from_cpp = assembly::featherstop_model(a, e.flight, e.options, &notes);
  expect_same_model(from_file.model, from_cpp);  // the interference geometry among the fields
  const auto& I = from_cpp.interference;
  EXPECT_TRUE(I.enabled);
  const auto& t = e.typed_interference;
  near(I.section.chord, t[0], "chord from aircraft.yaml vs typed");
  near(I.section.thickness_ratio, t[1], "t/c from aircraft.yaml vs typed");
  near(I.placement.le_to_conversion_axis, t[2], "L from aircraft.yaml vs typed");
  near(I.placement.sweep, t[3], "sweep from aircraft.yaml vs typed", 1.0);
  expect_same_rhs(from_file.model, from_cpp);
  EXPECT_EQ(notes, from_file.notes);  // the removed blade mass, the eq. 134 collective
}

}  // namespace

TEST(FeatherStopRoutes, SemispanExamplesFromTheAircraftInCppEqualTheCaseFiles) {
  expect_routes_agree(semispan("featherstop_feather.yaml"),
                      "semispan model, rapid feathering (0.42 s model time) at 175 kt simulated, gimbal free (as Figure 49)");
  auto locked = semispan("featherstop_feather_locked.yaml");
  locked.options.lockout.locked_from_start = true;
  expect_routes_agree(locked, "semispan model, rapid feathering (0.42 s model time) at 175 kt simulated, flapping locked");
  auto unfeather = semispan("featherstop_unfeather.yaml");
  unfeather.options.lockout.locked_from_start = true;
  unfeather.options.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  unfeather.options.collective = rotor::CollectiveSchedule::linear_ramp(0.1, 108.0 * kDegToRad, 7.4, 0.0);
  unfeather.options.windmilling_values = {1};  // to_deg: windmilling, at controls.windmilling_rpm
  unfeather.options.windmilling_rotor_speed = 775.0 * kRpmToRadPerSec;
  expect_routes_agree(unfeather, "semispan model, slow unfeathering (7.3 s model time) at 175 kt simulated, flapping locked (as Figure 48)");
}

TEST(FeatherStopRoutes, D270aExamplesFromTheAircraftInCppEqualTheCaseFiles) {
  expect_routes_agree(d270a("featherstop_feather_1s.yaml", 1.2), "D270A, blade feathering in 1 s at 175 kt, flapping locked (as Figures 81-83)");
  expect_routes_agree(d270a("featherstop_feather_5s.yaml", 5.2), "D270A, blade feathering in 5 s at 175 kt, flapping locked (as Figures 81-83)");
}

// Eq. 132's Y_CA comes from the pylon's ca_offset_y (the tip section where L is measured lies at -Y_CA from
// CA), and every key typed under featherstop.interference overrides the aircraft's value while the untyped ones
// still come from the aircraft: the semispan case with a 2-in lateral CA offset, then with the wing chord and
// Y_CA typed. The same for the wing strips' chords (wing_pylon.wing_strips): the wing's chord column unless typed.
TEST(FeatherStopRoutes, InterferenceKeysTypedInTheCaseOverrideTheAircraftsWing) {
  namespace fs = std::filesystem;
  const ff::testing_support::ScratchFolder scratch("interference-override");
  const fs::path& dir = scratch.dir;
  const auto read = [](const fs::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  const auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::string aircraft = read(example("semispan/aircraft.yaml"));
  write(dir / "aircraft.yaml", replaced(aircraft, "    yaw_spring: rigid\n", "    yaw_spring: rigid\n    ca_offset_y: 2.0\n"));
  const std::string feather = read(example("semispan/featherstop_feather.yaml"));
  const std::string block = "  interference:\n    enabled: true";
  write(dir / "from_aircraft.yaml", feather);
  write(dir / "typed.yaml", replaced(replaced(feather, block, block + "\n    wing_chord: 10.0\n    span_offset: 0.5"),
                                     "\n    damping_ratio: 0.01", "\n    wing_strips: {tip_chord: 8.0}\n    damping_ratio: 0.01"));
  auto from_aircraft = io::load_featherstop_case((dir / "from_aircraft.yaml").string());
  featherstop::assemble(from_aircraft);
  auto typed = io::load_featherstop_case((dir / "typed.yaml").string());
  featherstop::assemble(typed);
  const auto& A = from_aircraft.model.interference;
  const auto& T = typed.model.interference;
  // from the aircraft: Y_CA = ca_offset_y; chord 12 in, t/c 0.15, L 3.6 in (30 % of 12 in) as the example
  near(A.placement.span_offset, in(2.0), "Y_CA from ca_offset_y");
  near(A.section.chord, in(12.0), "chord from the wing's tip section");
  near(A.placement.le_to_conversion_axis, in(3.6), "L from the tip section");
  // typed: chord and Y_CA as typed, the rest still the aircraft's
  near(T.section.chord, in(10.0), "typed chord");
  near(T.placement.span_offset, in(0.5), "typed Y_CA");
  near(T.section.thickness_ratio, A.section.thickness_ratio, "t/c from the aircraft");
  near(T.placement.le_to_conversion_axis, A.placement.le_to_conversion_axis, "L from the aircraft");
  near(T.placement.sweep, A.placement.sweep, "sweep from the aircraft", 1.0);
  // wing strips: the aircraft's 12 in everywhere; typed tip chord 8 in, the root still the aircraft's 12 in
  const auto& SA = from_aircraft.model.wing_pylon.strips;
  const auto& ST = typed.model.wing_pylon.strips;
  ASSERT_FALSE(SA.empty());
  ASSERT_EQ(SA.size(), ST.size());
  const double wing_end = SA.back().span + 0.5 * SA.back().section.length;
  for (std::size_t i = 0; i < SA.size(); ++i) {
    near(SA[i].section.chord, in(12.0), "strip chord from the wing's chord column");
    near(ST[i].section.chord, in(12.0) + (in(8.0) - in(12.0)) * ST[i].span / wing_end, "typed tip chord, root from the wing");
  }
  fs::remove_all(dir);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
