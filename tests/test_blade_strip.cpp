// Blade-element loads (eqs. 66-79): thin-airfoil limits, force decomposition, reverse flow, delta-3, pitch damping.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "aero/blade_strip.hpp"
#include "aero/theodorsen.hpp"
#include "core/units.hpp"
#include "rotor/blade_kinematics.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;

namespace {
// Closed forms and code evaluate the same expressions in a different order: a few dozen operations on
// O(1) numbers round to ~1e-15 relative.
constexpr double kRoundoff = 1e-12;
// The thin_airfoil table is tabulated at every degree and interpolated linearly in alpha; CL is linear
// below stall, so the table reproduces 2 pi alpha to roundoff in alpha. In Mach it interpolates the
// Prandtl-Glauert factor linearly between M = 0 (1) and M = 0.05 (1.00125): at M = V / S ~ 1e-7
// (S = 1e9 m/s) the lift is high by (M / 0.05) 1.25e-3 ~ 2.5e-9 relative.
constexpr double kLargeSpeedOfSound = 1.0e9;
constexpr double kMachGrid = 1e-8;

const AirfoilTable& thin() {
  static const AirfoilTable table = thin_airfoil_table();
  return table;
}

BladeStripSection section() { return {0.5, 0.3, 0.0, 0.0}; }

BladeStripFlow flow(double v_T, double v_P, double beta = 0.0) {
  return {v_T, v_P, 0.0, beta, 1.225, kLargeSpeedOfSound};
}

double q_area(const BladeStripSection& s, const BladeStripFlow& f) {
  return 0.5 * f.density * (f.v_T * f.v_T + f.v_P * f.v_P) * s.chord * s.width;
}

std::string error_of(const BladeStripSection& s, const BladeStripFlow& f) {
  try {
    (void)blade_strip_loads(s, thin(), f, 0.0);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(BladeStrip, ThinAirfoilSmallAngleLift) {
  const auto s = section();
  const auto f = flow(100.0, 0.0);
  const double alpha = 2.0 * kDegToRad;
  const auto r = blade_strip_loads(s, thin(), f, alpha);
  const double expected = q_area(s, f) * 2.0 * kPi * alpha;  // rho/2 V^2 c dr 2 pi alpha
  EXPECT_NEAR(r.lift, expected, kMachGrid * expected);
  EXPECT_NEAR(r.drag, q_area(s, f) * ThinAirfoilOptions{}.cd0, kRoundoff * r.lift);
  EXPECT_NEAR(r.alpha, alpha, kRoundoff);
  // phi = 0: thrust is the lift, in-plane force the drag (eqs. 76-77)
  EXPECT_NEAR(r.thrust, r.lift, kRoundoff * r.lift);
  EXPECT_NEAR(r.inplane, r.drag, kRoundoff * r.lift);
}

TEST(BladeStrip, InflowAngleAddsToPitch) {
  // eq. 69: v_P / v_T = tan(1 deg) and pitch 1 deg give alpha = 2 deg and 2 pi alpha lift on V^2.
  const auto s = section();
  const auto f = flow(100.0, 100.0 * std::tan(1.0 * kDegToRad));
  const auto r = blade_strip_loads(s, thin(), f, 1.0 * kDegToRad);
  EXPECT_NEAR(r.inflow_angle, 1.0 * kDegToRad, kRoundoff);
  EXPECT_NEAR(r.alpha, 2.0 * kDegToRad, kRoundoff);
  EXPECT_NEAR(r.speed, 100.0 / std::cos(1.0 * kDegToRad), kRoundoff * 100.0);
  const double expected = q_area(s, f) * 2.0 * kPi * 2.0 * kDegToRad;
  EXPECT_NEAR(r.lift, expected, kMachGrid * expected);
  EXPECT_NEAR(r.mach, r.speed / kLargeSpeedOfSound, kRoundoff * r.mach);
}

TEST(BladeStrip, ForceDecompositionMatchesRotatedLiftAndDrag) {
  // Independent geometry: air velocity w = -v_T e6 + v_P e8, drag along w, lift along w x e7 (normal
  // to w, up at phi = 0); F, H, f are the components along e3, -e6, -e5 (eqs. 76-78).
  const auto s = section();
  for (double beta : {0.0, 0.1, -0.2}) {
    for (double phi_deg : {-30.0, 5.0, 40.0, 120.0, -150.0, 178.0}) {
      const double V = 80.0;
      const double phi = phi_deg * kDegToRad;
      const auto f = flow(V * std::cos(phi), V * std::sin(phi), beta);
      const auto r = blade_strip_loads(s, thin(), f, 3.0 * kDegToRad);
      const Eigen::Matrix3d flap = rotor::blade_flap_rotation(beta);
      const Eigen::Vector3d e5 = Eigen::Vector3d::UnitX(), e6 = Eigen::Vector3d::UnitY(), e3 = Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d e7 = flap.col(0), e8 = flap.col(2);
      const Eigen::Vector3d w = (-f.v_T * e6 + f.v_P * e8).normalized();
      const Eigen::Vector3d force = r.lift * w.cross(e7) + r.drag * w;
      const double scale = std::abs(r.lift) + std::abs(r.drag);
      EXPECT_NEAR(r.thrust, force.dot(e3), kRoundoff * scale) << beta << " " << phi_deg;
      EXPECT_NEAR(r.inplane, -force.dot(e6), kRoundoff * scale) << beta << " " << phi_deg;
      EXPECT_NEAR(r.radial, -force.dot(e5), kRoundoff * scale) << beta << " " << phi_deg;
    }
  }
}

TEST(BladeStrip, ReverseFlowSigns) {
  // v_T < 0: the air meets the trailing edge; pitch 5 deg gives alpha = 185 = -175 deg, where the
  // thin_airfoil table is the flat plate CL = CD90/2 sin 2a, CD = CD0 + (CD90 - CD0) sin^2 a
  // (Hoerner 1965), exact at whole degrees. A nose-up plate met from behind pushes the air up, so the
  // thrust is negative, and the drag pushes the blade along +e6 (H < 0).
  const ThinAirfoilOptions o;
  const auto s = section();
  const auto f = flow(-50.0, 0.0);
  const auto r = blade_strip_loads(s, thin(), f, 5.0 * kDegToRad);
  const double a = -175.0 * kDegToRad;
  const double cl = 0.5 * o.cd90 * std::sin(2.0 * a);
  const double cd = o.cd0 + (o.cd90 - o.cd0) * std::sin(a) * std::sin(a);
  EXPECT_GT(cl, 0.0);
  EXPECT_NEAR(r.thrust, -q_area(s, f) * cl, kRoundoff * q_area(s, f));
  EXPECT_NEAR(r.inplane, -q_area(s, f) * cd, kRoundoff * q_area(s, f));
  EXPECT_LT(r.thrust, 0.0);
  EXPECT_LT(r.inplane, 0.0);
  EXPECT_EQ(r.pitch_damping_coefficient, 0.0);  // reverse flow is beyond the damping's zero angle
}

TEST(BladeStrip, PitchEquation70AndDelta3Sign) {
  BladePitchInput p;
  p.collective = 0.2;
  p.twist = -0.05;
  p.elastic_pitch = 0.01;
  EXPECT_NEAR(blade_element_pitch(p), 0.16, kRoundoff);
  p.lateral_cyclic = 0.03;  // at psi = 0 the lateral cyclic enters as -A1
  EXPECT_NEAR(blade_element_pitch(p), 0.13, kRoundoff);
  p.azimuth = kPi / 2.0;    // at psi = 90 deg the longitudinal cyclic enters as -B1
  p.longitudinal_cyclic = 0.02;
  EXPECT_NEAR(blade_element_pitch(p), 0.14, kRoundoff);
  // Positive flap above the precone with negative delta3 raises the pitch by (beta - a0) tan|delta3|;
  // positive delta3 (the usual stabilising coupling) lowers it.
  p.precone = 0.03;
  p.flap = 0.13;
  p.delta3 = -30.0 * kDegToRad;
  EXPECT_NEAR(blade_element_pitch(p), 0.14 + 0.1 * std::tan(30.0 * kDegToRad), kRoundoff);
  p.delta3 = 30.0 * kDegToRad;
  EXPECT_NEAR(blade_element_pitch(p), 0.14 - 0.1 * std::tan(30.0 * kDegToRad), kRoundoff);
}

TEST(BladeStrip, PitchDampingIsTheodorsenQuasiSteadyValue) {
  // Independent: Smilg-Wasserman M_alpha = 3/8 - i/k about the quarter chord; its out-of-phase part
  // rho V^2 pi dY b^2 k^2 Im(M_alpha) alpha, divided by omega, is the damping C_alpha_dot.
  auto s = section();
  s.torsion_frequency = 40.0;
  auto f = flow(120.0, 0.0);
  f.alpha_rate = 0.7;
  const auto r = blade_strip_loads(s, thin(), f, 2.0 * kDegToRad);
  StripSection ts;
  ts.semichord = s.chord / 2.0;
  ts.width = s.width;
  ts.elastic_axis = -0.5;
  const double k = 0.05;
  const double omega = k * f.v_T / ts.semichord;
  const double theodorsen_damping = f.density * f.v_T * f.v_T * strip_force_matrix(ts, k)(1, 1).imag() / omega;
  EXPECT_NEAR(r.pitch_damping_coefficient, theodorsen_damping, kRoundoff * std::abs(theodorsen_damping));
  EXPECT_LT(r.pitch_damping_coefficient, 0.0);
  EXPECT_NEAR(r.pitch_damping_moment, r.pitch_damping_coefficient * 0.7, kRoundoff * std::abs(r.pitch_damping_moment));
  EXPECT_NEAR(r.reduced_velocity, 2.0 * 120.0 / (40.0 * s.chord), kRoundoff);  // eq. 75
  // dQ adds the quarter-chord moment, the damping and the normal force times epsilon_e (eq. 79)
  s.ac_ahead_of_elastic_axis = 0.02;
  const auto r2 = blade_strip_loads(s, thin(), f, 2.0 * kDegToRad);
  EXPECT_NEAR(r2.pitching,
              r2.moment + r2.pitch_damping_moment + 0.02 * (r2.lift * std::cos(r2.alpha) + r2.drag * std::sin(r2.alpha)),
              kRoundoff * std::abs(r2.pitching));
  EXPECT_GT(r2.pitching - r2.pitch_damping_moment, 0.0);  // lift ahead of the axis is nose up
}

TEST(BladeStrip, PitchDampingStallFade) {
  const PitchDampingOptions o;  // 12 deg full, zero at 20 deg
  EXPECT_EQ(pitch_damping_stall_factor(10.0 * kDegToRad, o), 1.0);
  EXPECT_NEAR(pitch_damping_stall_factor(16.0 * kDegToRad, o), 0.5, kRoundoff);
  EXPECT_NEAR(pitch_damping_stall_factor(-18.0 * kDegToRad, o), 0.25, kRoundoff);
  EXPECT_EQ(pitch_damping_stall_factor(25.0 * kDegToRad, o), 0.0);
  EXPECT_EQ(pitch_damping_stall_factor(179.0 * kDegToRad, o), 0.0);
  EXPECT_THROW((void)pitch_damping_stall_factor(0.0, {true, 20.0, 12.0}), std::invalid_argument);
}

TEST(BladeStrip, AlphaRateMatchesFiniteDifference) {
  // phi(t) = atan2(v_P(t), v_T(t)) differentiated numerically; central difference error ~h^2 phi''' ~ 1e-9.
  constexpr double kCentralDifference = 1e-7;
  const double h = 1e-4;
  auto phi = [](double t) { return std::atan2(10.0 + 3.0 * t, 60.0 - 5.0 * t); };
  const double numeric = 0.4 + (phi(h) - phi(-h)) / (2.0 * h);
  EXPECT_NEAR(strip_alpha_rate(0.4, 60.0, 10.0, -5.0, 3.0), numeric, kCentralDifference);
  EXPECT_EQ(strip_alpha_rate(0.4, 0.0, 0.0, 1.0, 1.0), 0.4);
}

TEST(BladeStrip, BadInputIsReported) {
  auto s = section();
  s.chord = 0.0;
  EXPECT_NE(error_of(s, flow(10.0, 0.0)).find("chord must be finite and > 0, found 0"), std::string::npos);
  auto f = flow(10.0, 0.0);
  f.density = -1.0;
  EXPECT_NE(error_of(section(), f).find("density must be finite and > 0, found -1"), std::string::npos);
  f = flow(10.0, 0.0);
  f.speed_of_sound = 0.0;
  EXPECT_NE(error_of(section(), f).find("speed of sound"), std::string::npos);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
