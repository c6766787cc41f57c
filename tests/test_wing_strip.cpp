// Wing strip loads (eqs. 96-107): steady lift with the input slope, drag polynomial, force rotation, moment.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "aero/wing_strip.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;

namespace {
// Closed forms and code evaluate the same expressions in a different order: ~1e-15 relative.
constexpr double kRoundoff = 1e-12;

WingStripSection section() {
  WingStripSection s;
  s.chord = 2.0;
  s.length = 1.5;
  s.lift_slope = 5.7;  // per rad, a typical finite-wing section value
  s.drag_b1 = 0.007;
  s.drag_b2 = 0.01;
  s.drag_b3 = 0.5;
  s.ac_ahead_of_elastic_axis = 0.1;
  s.elastic_axis_to_strip = 0.3;
  return s;
}
WingStripMotion steady(double alpha_w) {
  WingStripMotion m;
  m.airspeed = 90.0;
  m.wing_alpha = alpha_w;
  m.density = 1.225;
  return m;
}
}  // namespace

TEST(WingStrip, SteadyStripTheory) {
  const auto s = section();
  const double aw = 3.6 * kDegToRad;  // the model test's wing angle of attack (report III.C)
  const auto r = wing_strip_loads(s, steady(aw));
  const double q_area = 0.5 * 1.225 * 90.0 * 90.0 * s.chord * s.length;
  EXPECT_NEAR(r.lift, q_area * 5.7 * aw, kRoundoff * r.lift);
  EXPECT_NEAR(r.drag, q_area * (0.007 + 0.01 * aw + 0.5 * aw * aw), kRoundoff * r.lift);
  EXPECT_EQ(r.inflow_angle, 0.0);
  EXPECT_NEAR(r.thrust, r.lift, kRoundoff * r.lift);
  EXPECT_NEAR(r.inplane, r.drag, kRoundoff * r.lift);
  EXPECT_NEAR(r.pitching, 0.1 * (r.lift * std::cos(aw) + r.drag * std::sin(aw)), kRoundoff * r.lift);
}

TEST(WingStrip, TorsionAddsToAngleOfAttack) {
  auto m = steady(2.0 * kDegToRad);
  m.torsion = 1.0 * kDegToRad;
  const auto r = wing_strip_loads(section(), m);
  EXPECT_NEAR(r.alpha, 3.0 * kDegToRad, kRoundoff);  // eq. 99 with phi = 0
}

TEST(WingStrip, MotionRotatesLiftAndDragByInflowAngle) {
  // Independent geometry: wind w = (V_T, V_P) relative to the strip (x along the flight path aft,
  // z up); drag along w, lift = drag direction turned +90 deg; T and H are its z and x components.
  auto m = steady(2.0 * kDegToRad);
  m.beam_rate = -6.0;
  m.chord_rate = 2.0;
  m.torsion_rate = 3.0;
  const auto s = section();
  const auto r = wing_strip_loads(s, m);
  EXPECT_NEAR(r.v_P, 6.0 - 0.3 * 3.0 * std::cos(m.wing_alpha), kRoundoff);       // eq. 96
  EXPECT_NEAR(r.v_T, 90.0 + 2.0 - 0.3 * 3.0 * std::sin(m.wing_alpha), kRoundoff);  // eq. 97
  const double V = std::hypot(r.v_P, r.v_T);
  const double wx = r.v_T / V, wz = r.v_P / V;
  const double fx = r.drag * wx - r.lift * wz;  // lift direction (-wz, wx)
  const double fz = r.drag * wz + r.lift * wx;
  EXPECT_NEAR(r.thrust, fz, kRoundoff * r.lift);
  EXPECT_NEAR(r.inplane, fx, kRoundoff * r.lift);
  EXPECT_NEAR(r.alpha, m.wing_alpha + std::atan(r.v_P / r.v_T), kRoundoff);
}

TEST(WingStrip, BadInputIsReported) {
  auto s = section();
  s.chord = -2.0;
  try {
    (void)wing_strip_loads(s, steady(0.0));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wing strip: chord must be finite and > 0, found -2"), std::string::npos);
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
