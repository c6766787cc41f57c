// Feather-stop excitation case keys (featherstop.excitation: gust, cyclic, vane) and their error messages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/featherstop/featherstop_case.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "io/featherstop_input.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

namespace {
// Unit conversions of exact decimal inputs: round-off only.
constexpr double kRoundoff = 1e-12;

std::string case_text(const std::string& excitation) {
  return std::string(R"(units: SI
title: excitation test
rotor:
  type: gimballed
  blade_count: 3
  radius: 4.0
  root_radius: 0.4
  hub_restraint: 1000
  blade:
    interpolation: linear
    stations: fraction
    sections:
      columns: [r, mass_per_length, ei_flap, ei_lag, gj, torsional_inertia, cg_offset, twist_deg, chord]
      rows:
        - [0.0, 10, 2.0e5, 2.0e6, 1.0e5, 0.05, 0.01, 0, 0.3]
        - [1.0, 10, 2.0e5, 2.0e6, 1.0e5, 0.05, 0.01, -20, 0.3]
featherstop:
  rotor:
    strip_count: 4
  speed:
    rpm: 400
  controls:
    collective: {type: constant, value_deg: 30}
    lateral_cyclic_deg: 1
  flight:
    airspeed: 80
    density: 1.2
  wing_pylon:
    source: table
    conversion_angle_deg: 0
    modes:
      - name: wing beam
        frequency_hz: 5
        generalized_mass: 100
        ca: {phi_z: 1.0, phi_theta: 0.1}
  run:
    end_time: 0.1
)") + excitation;
}

std::string error_of(const std::string& text) {
  try {
    auto c = io::parse_featherstop_case(text, "fs.yaml");
    featherstop::assemble(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kAll = R"(  excitation:
    gust:
      head_on: {shape: sinusoidal, amplitude: 2, frequency_hz: 3, start_time: 0.01}
      vertical: {shape: one_minus_cosine, amplitude: 5, length: 40, start_time: 0.02}
    cyclic:
      start_time: 0.05
      phase: literal
      lateral_sin: {amplitude_deg: 0.5, frequency_hz: 2, sweep_rate_hz_per_s: 1.5}
      longitudinal_cos: {amplitude_deg: 0.25, frequency_hz: 4}
    vane:
      offset: [1.2, 0, 0]
      area: 0.1
      lift_slope: 4.5
      steady_incidence_deg: 2
      start_time: 0.03
      oscillation: {amplitude_deg: 3, frequency_hz: 1, sweep_rate_hz_per_s: 0.5}
)";
}  // namespace

TEST(FeatherStopExcitationInput, EveryKeyReachesTheModel) {
  auto c = io::parse_featherstop_case(case_text(kAll), "fs.yaml");
  featherstop::assemble(c);
  const auto& x = c.model.excitation;
  EXPECT_EQ(x.gust.head_on.shape, GustProfile::sinusoidal);
  EXPECT_NEAR(x.gust.head_on.frequency, 6.0 * kPi, kRoundoff);
  EXPECT_NEAR(x.gust.head_on.start_time, 0.01, 0.0);
  EXPECT_EQ(x.gust.vertical.shape, GustProfile::one_minus_cosine);
  EXPECT_NEAR(x.gust.vertical.length, 40.0, 0.0);
  EXPECT_NEAR(x.gust.vertical.amplitude, 5.0, 0.0);
  EXPECT_EQ(x.cyclic.phase, SweepPhase::literal);
  EXPECT_NEAR(x.cyclic.lateral_sin.amplitude, 0.5 * kDegToRad, kRoundoff);
  EXPECT_NEAR(x.cyclic.lateral_sin.sweep_rate, 3.0 * kPi, kRoundoff);
  EXPECT_NEAR(x.cyclic.longitudinal_cos.frequency, 8.0 * kPi, kRoundoff);
  EXPECT_EQ(x.cyclic.lateral_cos.amplitude, 0.0);
  EXPECT_NEAR(x.vane.area, 0.1, 0.0);
  EXPECT_NEAR(x.vane.steady_incidence, 2.0 * kDegToRad, kRoundoff);
  EXPECT_NEAR(x.vane.oscillation.sweep_rate, kPi, kRoundoff);
  // Vane 1.2 m ahead of CA on the pylon: z = phi_z - 1.2 phi_theta (nose-up pitch lifts it).
  ASSERT_EQ(x.vane.phi_z.size(), 1u);
  EXPECT_NEAR(x.vane.phi_z[0], 1.0 - 1.2 * 0.1, kRoundoff);
  EXPECT_NO_THROW(validate(c.model));
}

TEST(FeatherStopExcitationInput, ErrorsNameTheKey) {
  const auto e1 = error_of(case_text(R"(  excitation:
    gust:
      vertical: {shape: square, amplitude: 5}
)"));
  EXPECT_NE(e1.find("fs.yaml:"), std::string::npos) << e1;
  EXPECT_NE(e1.find("featherstop.excitation.gust.vertical.shape"), std::string::npos) << e1;
  EXPECT_NE(e1.find("square"), std::string::npos) << e1;
  const auto e2 = error_of(case_text(R"(  excitation:
    gust:
      vertical: {shape: one_minus_cosine, amplitude: 5}
)"));
  EXPECT_NE(e2.find("featherstop.excitation.gust.vertical.length"), std::string::npos) << e2;
  const auto e3 = error_of(case_text(R"(  excitation:
    vane: {offset: [0, 0, 0], area: -1}
)"));
  EXPECT_NE(e3.find("featherstop.excitation.vane.area"), std::string::npos) << e3;
  const auto e4 = error_of(case_text(R"(  excitation:
    cyclic: {phase: literl}
)"));
  EXPECT_NE(e4.find("featherstop.excitation.cyclic.phase"), std::string::npos) << e4;
  const auto e5 = error_of(case_text(R"(  excitation:
    cyclic: {lateral_sin: {amplitud_deg: 1}}
)"));
  EXPECT_NE(e5.find("featherstop.excitation.cyclic.lateral_sin.amplitud_deg"), std::string::npos) << e5;
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
