// Feather-stop case files: strips integrated from the blade table, flight condition, schedules, eq. 134,
// blade and wing-pylon modes, response points, and the error messages (file:line, key path, expected, found).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/featherstop/featherstop_case.hpp"
#include "analysis/modes/blade_modes.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "io/featherstop_input.hpp"
#include "rotor/special_provisions.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

namespace {
// Simpson's rule on linear (and products of two linear) properties is exact: roundoff only.
constexpr double kRoundoff = 1e-12;
// ICAO standard atmosphere table (ICAO Doc 7488, 1993) quoted to 4-5 digits.
constexpr double kIsaTableDigits = 2e-4;

// SI case: a uniform blade 0.4 .. 4 m (10 kg/m, I_f 0.05 kg m, chord 0.3 m, twist 0 .. -20 deg linear).
std::string case_text(const std::string& featherstop, const std::string& extra_rotor = "") {
  return std::string(R"(units: SI
title: test rotor
rotor:
  type: gimballed
  blade_count: 3
  radius: 4.0
  root_radius: 0.4
  hub_restraint: 1000
)") + extra_rotor + R"(  blade:
    interpolation: linear
    stations: fraction
    sections:
      columns: [r, mass_per_length, ei_flap, ei_lag, gj, torsional_inertia, cg_offset, twist_deg, chord]
      rows:
        - [0.0, 10, 2.0e5, 2.0e6, 1.0e5, 0.05, 0.01, 0, 0.3]
        - [1.0, 10, 2.0e5, 2.0e6, 1.0e5, 0.05, 0.01, -20, 0.3]
featherstop:
)" + featherstop;
}

const char* kBasic = R"(  rotor:
    strip_count: 10
    ac_offset: 0.02
  speed:
    rpm: 400
  controls:
    collective:
      type: ramp
      t1: 0.1
      t2: 0.5
      from_deg: windmilling
      to_deg: 85
  flight:
    airspeed_kt: 175
    velocity_scale: 0.5
    altitude: 3000
    wing_alpha_deg: 2
    gravity: true
  run:
    end_time: 0.2
    sample_rate: 500
)";

std::string error_of(const std::string& text) {
  try {
    auto c = io::parse_featherstop_case(text, "fs.yaml");
    featherstop::assemble(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(FeatherStopInput, StripsIntegratedFromTheBladeTable) {
  auto c = io::parse_featherstop_case(case_text(kBasic), "fs.yaml");
  featherstop::assemble(c);
  const auto& st = c.model.rotor.stations;
  ASSERT_EQ(st.size(), 10u);
  const double w = 3.6 / 10.0;
  for (std::size_t k = 0; k < st.size(); ++k) {
    const double centre = 0.4 + (static_cast<double>(k) + 0.5) * w;
    EXPECT_NEAR(st[k].width, w, kRoundoff);
    EXPECT_NEAR(st[k].mass, 10.0 * w, kRoundoff);                       // uniform 10 kg/m
    EXPECT_NEAR(st[k].radius, centre, kRoundoff);                       // mass centre of a uniform strip
    EXPECT_NEAR(st[k].twist, -20.0 * kDegToRad * centre / 4.0, kRoundoff);  // linear twist at the centre
    EXPECT_NEAR(st[k].chord, 0.3, kRoundoff);
    EXPECT_NEAR(st[k].cg_offset, 0.01, kRoundoff);
    EXPECT_NEAR(st[k].pitch_inertia, 0.05 * w - 10.0 * w * 0.01 * 0.01, kRoundoff);  // about the cg
    EXPECT_NEAR(st[k].ac_offset, 0.02, 0.0);
  }
  EXPECT_EQ(c.model.rotor.flapping, FlappingModel::gimbal);  // type gimballed
  EXPECT_NEAR(c.model.rotor.gimbal.restraint.k_a(0.0), 1000.0, 0.0);
}

TEST(FeatherStopInput, FlightConditionAndWindmillingCollective) {
  auto c = io::parse_featherstop_case(case_text(kBasic), "fs.yaml");
  featherstop::assemble(c);
  const auto& f = c.model.flight;
  EXPECT_NEAR(f.airspeed, 0.5 * 175.0 * 1852.0 / 3600.0, 1e-12);
  // ISA at 3000 m: 0.90925 kg/m^3, 328.58 m/s (ICAO standard atmosphere table)
  EXPECT_NEAR(f.density, 0.90925, kIsaTableDigits * 0.90925);
  EXPECT_NEAR(f.speed_of_sound, 328.58, kIsaTableDigits * 328.58);
  {  // a speed of sound typed beside the altitude is kept; the density stays the ISA's
    std::string typed = kBasic;
    typed.replace(typed.find("altitude: 3000"), 14, "altitude: 3000\n    speed_of_sound: 300.0");
    auto t = io::parse_featherstop_case(case_text(typed), "fs.yaml");
    featherstop::assemble(t);
    EXPECT_NEAR(t.model.flight.speed_of_sound, 300.0, 0.0);
    EXPECT_NEAR(t.model.flight.density, 0.90925, kIsaTableDigits * 0.90925);
  }
  EXPECT_NEAR(f.gravity, kStandardGravity, 0.0);
  EXPECT_NEAR(f.wing_angle_of_attack, 2.0 * kDegToRad, 1e-15);
  // eq. 134 at 400 rpm, airplane mode: atan(U / (0.73 R Omega)) - theta_t(0.73 R), theta_t = -20 deg * 0.73
  const double omega = 400.0 * kRpmToRadPerSec;
  const double eq134 = std::atan(f.airspeed / (0.73 * 4.0 * omega)) + 20.0 * 0.73 * kDegToRad;
  const auto& col = c.model.rotor.controls.collective;
  EXPECT_NEAR(col.value(0.0), eq134, 1e-12);
  EXPECT_NEAR(col.value(0.5), 85.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(col.rate(0.3), (85.0 * kDegToRad - eq134) / 0.4, 1e-9);
  EXPECT_NEAR(c.model.rotor.speed.schedule.value(1.0), omega, 1e-12);
  EXPECT_NEAR(c.options.end_time, 0.2, 0.0);
  EXPECT_NEAR(c.options.sample_rate, 500.0, 0.0);
  EXPECT_FALSE(c.notes.empty());
}

TEST(FeatherStopInput, ComputedBladeModesAreSampledAtTheStrips) {
  const std::string fs = std::string(kBasic) + R"(    blade_modes:
      source: computed
      rotor_speed_rpm: 400
      collective_modes: 2
      cyclic_modes: 1
)";
  // put the blade_modes under featherstop.rotor
  std::string text = case_text(fs);
  const auto pos = text.find("    blade_modes:");
  const std::string block = text.substr(pos);
  text.erase(pos);
  text.insert(text.find("    ac_offset: 0.02\n") + std::string("    ac_offset: 0.02\n").size(), block);
  auto c = io::parse_featherstop_case(text, "fs.yaml");
  featherstop::assemble(c);
  const auto& bm = c.model.rotor.blade_modes;
  ASSERT_EQ(bm.modes.size(), 3u);
  EXPECT_EQ(bm.modes[0].kind, BladeModeKind::collective);
  EXPECT_EQ(bm.modes[2].kind, BladeModeKind::cyclic);
  EXPECT_NEAR(bm.reference_rotor_speed, 400.0 * kRpmToRadPerSec, 1e-12);
  // The gimbal's rigid tilt (cyclic mode 1 on the pinned root, at ~1/rev) is left out: what remains is
  // elastic. Lower bound: a uniform rotating string pinned on the axis has nu^2 = n (2n - 1) per rev^2
  // (Legendre-polynomial modes), so its first elastic flap mode is sqrt(6) = 2.45/rev; bending stiffness
  // and the lag and torsion modes only lie higher at this stiffness, so 2/rev separates them.
  EXPECT_GT(bm.modes[2].frequency, 2.0 * bm.reference_rotor_speed);
  for (const auto& m : bm.modes) {
    EXPECT_EQ(m.flap.size(), c.model.rotor.stations.size());
    EXPECT_EQ(m.lag.size(), c.model.rotor.stations.size());
    EXPECT_EQ(m.torsion.size(), c.model.rotor.stations.size());
  }
}

TEST(FeatherStopInput, TableWingModesAndResponsePoints) {
  const std::string fs = std::string(kBasic) + R"(  wing_pylon:
    source: table
    conversion_angle_deg: 0
    strip_span: [1.0, 2.0]
    strip_length: [1.0, 1.0]
    damping_ratio: 0.02
    modes:
      - name: wing beam
        frequency_hz: 5
        generalized_mass: 100
        ca: {phi_z: 1.0, phi_theta: 0.1}
        strips: {phi_z: [0.2, 0.6]}
    wing_strips: {chord: 1.5, lift_slope: 5.7, drag: [0.01, 0, 0.02]}
    response_points:
      - {name: hub, on: pylon, offset: [1.2, 0, 0]}
      - {name: mid wing, on: wing, span: 1.5}
)";
  auto c = io::parse_featherstop_case(case_text(fs), "fs.yaml");
  featherstop::assemble(c);
  const auto& wp = c.model.wing_pylon;
  ASSERT_EQ(wp.modes.size(), 1u);
  EXPECT_NEAR(wp.modes[0].frequency, 10.0 * kPi, 1e-12);
  EXPECT_NEAR(wp.damping_ratio[0], 0.02, 0.0);
  ASSERT_EQ(wp.strips.size(), 2u);
  EXPECT_NEAR(wp.strips[1].section.drag_b3, 0.02, 0.0);
  ASSERT_EQ(wp.response_points.size(), 3u);
  EXPECT_EQ(wp.response_points[0].name, "conversion_axis");
  // hub 1.2 m ahead of CA: z = phi_z - 1.2 phi_theta (nose-up pitch lifts it)
  EXPECT_NEAR(wp.response_points[1].phi_z[0], 1.0 - 1.2 * 0.1, 1e-12);
  EXPECT_NEAR(wp.response_points[2].phi_z[0], 0.4, 1e-12);  // linear between the strips
}

TEST(FeatherStopInput, ErrorsNameFileLineKeyExpectedFound) {
  // unknown key
  std::string t = case_text(std::string(kBasic) + "  flihgt: {}\n");
  EXPECT_NE(error_of(t).find("featherstop.flihgt"), std::string::npos) << error_of(t);
  // both airspeeds
  std::string both = kBasic;
  both.insert(both.find("    velocity_scale"), "    airspeed: 50\n");
  const auto e1 = error_of(case_text(both));
  EXPECT_NE(e1.find("fs.yaml:"), std::string::npos) << e1;
  EXPECT_NE(e1.find("featherstop.flight.airspeed"), std::string::npos) << e1;
  EXPECT_NE(e1.find("exactly one of airspeed"), std::string::npos) << e1;
  EXPECT_NE(e1.find("found both"), std::string::npos) << e1;
  // a ramp going back in time
  std::string ramp = kBasic;
  ramp.replace(ramp.find("t2: 0.5"), 7, "t2: 0.05");
  const auto e2 = error_of(case_text(ramp));
  EXPECT_NE(e2.find("featherstop.controls.collective.t2: expected t2 > t1"), std::string::npos) << e2;
  // a free rotor without a drive train
  std::string fr = kBasic;
  fr.insert(fr.find("    rpm: 400"), "    mode: free\n");
  const auto e3 = error_of(case_text(fr));
  EXPECT_NE(e3.find("featherstop.speed.drive: expected a shaft inertia > 0 for mode: free"), std::string::npos) << e3;
  // missing run section
  std::string nr = kBasic;
  nr.erase(nr.find("  run:"));
  const auto e4 = error_of(case_text(nr));
  EXPECT_NE(e4.find("featherstop.run"), std::string::npos) << e4;
  // computed wing modes without an airframe section
  const auto e5 = error_of(case_text(std::string(kBasic) + "  wing_pylon: {source: computed}\n"));
  EXPECT_NE(e5.find("a top-level `airframe:` section"), std::string::npos) << e5;
  // out-of-range altitude
  std::string alt = kBasic;
  alt.replace(alt.find("altitude: 3000"), 14, "altitude: 30000");
  const auto e6 = error_of(case_text(alt));
  EXPECT_NE(e6.find("featherstop.flight.altitude: expected an altitude"), std::string::npos) << e6;
  EXPECT_NE(e6.find("found 30000 m"), std::string::npos) << e6;
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
