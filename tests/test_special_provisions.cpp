// Feather-stop special provisions (eqs. 134-141, 222-225): windmilling collective, schedules, hub restraint, stops.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "aero/blade_strip.hpp"
#include "core/units.hpp"
#include "rotor/blade_kinematics.hpp"
#include "rotor/special_provisions.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::rotor;

namespace {
// Closed forms and code evaluate the same expressions in a different order: ~1e-15 relative.
constexpr double kRoundoff = 1e-12;
}  // namespace

TEST(WindmillingCollective, ZeroAngleOfAttackAt73PercentRadius) {
  // Direct solve: the blade strip at 0.73 R (v_T = 0.73 R Omega, v_P = -U cos theta_pc, eq. 65 at psi = 0,
  // where eq. 64's in-plane free-stream term vanishes) with the thin-airfoil table; bisect on collective
  // for zero lift.
  const auto table = aero::thin_airfoil_table();
  const double R = 5.87, Omega = 40.0, U = 120.0, twist = -8.0 * kDegToRad;
  auto lift = [&](double collective, double shaft) {
    aero::BladePitchInput p;
    p.collective = collective;
    p.twist = twist;
    const aero::BladeStripFlow f{0.73 * R * Omega, -U * std::cos(shaft), 0.0, 0.0, 1.225, 340.0};
    return aero::blade_strip_loads({0.4, 0.2, 0.0, 0.0}, table, f, aero::blade_element_pitch(p)).lift;
  };
  auto solve = [&](double shaft) {
    double lo = 0.0, hi = 1.5;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (lift(mid, shaft) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  // Bisection to 1.5 / 2^60 and the table's exact linearity below stall: roundoff only.
  EXPECT_NEAR(windmilling_collective(U, R, Omega, 0.0, twist), solve(0.0), kRoundoff);
  // Eq. 134 writes cos(theta_pc) atan(x) for atan(x cos theta_pc): second order in theta_pc, under
  // 0.1 deg for shaft angles up to 5 deg at this advance ratio (x = 0.70).
  constexpr double kShaftAngleApproximation = 0.1 * kDegToRad;
  const double shaft = 5.0 * kDegToRad;
  EXPECT_NEAR(windmilling_collective(U, R, Omega, shaft, twist), solve(shaft), kShaftAngleApproximation);
  EXPECT_THROW((void)windmilling_collective(U, -1.0, Omega, 0.0, 0.0), std::invalid_argument);
}

TEST(CollectiveSchedule, ConstantRampAndPiecewise) {
  const auto c = CollectiveSchedule::constant(0.3);
  EXPECT_EQ(c.value(-5.0), 0.3);
  EXPECT_EQ(c.rate(2.0), 0.0);
  const auto ramp = CollectiveSchedule::linear_ramp(1.0, 0.5, 3.0, 1.5);
  EXPECT_EQ(ramp.value(0.0), 0.5);
  EXPECT_NEAR(ramp.value(2.0), 1.0, kRoundoff);
  EXPECT_EQ(ramp.value(10.0), 1.5);
  EXPECT_EQ(ramp.rate(0.5), 0.0);
  EXPECT_NEAR(ramp.rate(2.0), 0.5, kRoundoff);
  EXPECT_EQ(ramp.rate(3.5), 0.0);
  const CollectiveSchedule pw({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  EXPECT_NEAR(pw.value(1.5), 0.5, kRoundoff);
  EXPECT_NEAR(pw.rate(1.5), -1.0, kRoundoff);
  try {
    (void)CollectiveSchedule({0.0, 0.0}, {1.0, 2.0});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("collective schedule: time 1: expected > 0"), std::string::npos);
  }
}

TEST(HubRestraint, RotatingComponentsAreTheAzimuthRotation) {
  // Eqs. 137-138 against the kinematics' rotor azimuth rotation (Figure 6, step 3): rotating
  // components = R(psi)^T * fixed components.
  for (double psi : {0.0, 0.4, 2.0, -2.7}) {
    const XYMoments fixed{3.0, -1.5};
    const auto rot = fixed_to_rotating(fixed, psi);
    const Eigen::Vector3d expected = rotor_azimuth_rotation(psi).transpose() * Eigen::Vector3d(3.0, -1.5, 0.0);
    EXPECT_NEAR(rot.x, expected.x(), kRoundoff);
    EXPECT_NEAR(rot.y, expected.y(), kRoundoff);
  }
}

TEST(HubRestraint, IsotropicIsAzimuthIndependentAnisotropicIsNot) {
  // Isotropic K restrains a' and b' with the same K at every azimuth (Q_a' = -m_y = -K a',
  // Q_b' = m_x = -K b'); anisotropic K_a at psi = 0 and K_b at psi = 90 deg act on a'.
  const double a = 0.03, b = -0.02;
  const HubRestraint iso(500.0, 500.0);
  for (double psi : {0.0, 1.0, 2.5}) {
    const auto m = hub_restraint_moment_rotating(iso, 30.0, a, b, psi);
    EXPECT_NEAR(m.x, -500.0 * b, kRoundoff);
    EXPECT_NEAR(m.y, 500.0 * a, kRoundoff);
  }
  const HubRestraint aniso(800.0, 200.0);
  EXPECT_NEAR(hub_restraint_moment_rotating(aniso, 30.0, a, 0.0, 0.0).y, 800.0 * a, kRoundoff);
  EXPECT_NEAR(hub_restraint_moment_rotating(aniso, 30.0, a, 0.0, kPi / 2.0).y, 200.0 * a, kRoundoff);
  // the azimuth mean of m_y is (K_a + K_b)/2 a' (cos^2 and sin^2 average to 1/2)
  double mean = 0.0;
  const int n = 8;
  for (int i = 0; i < n; ++i) mean += hub_restraint_moment_rotating(aniso, 30.0, a, 0.0, 2.0 * kPi * i / n).y / n;
  EXPECT_NEAR(mean, 500.0 * a, kRoundoff);
}

TEST(HubRestraint, TabulatedVersusRotorSpeed) {
  const HubRestraint k({10.0, 30.0}, {100.0, 300.0}, {50.0, 50.0});
  EXPECT_NEAR(k.k_a(20.0), 200.0, kRoundoff);
  EXPECT_EQ(k.k_a(0.0), 100.0);
  EXPECT_EQ(k.k_b(40.0), 50.0);
  EXPECT_THROW(HubRestraint({1.0}, {1.0, 2.0}, {1.0}), std::invalid_argument);
}

TEST(FlappingStops, ThreeBladeWeightsAreTheReports) {
  // Eqs. 42-43 and 140-141: blade 2 of three has weights (-1/2, sqrt(3)/2).
  const auto w2 = multiblade_weights(2, 3), w3 = multiblade_weights(3, 3);
  EXPECT_NEAR(w2.cos_weight, -0.5, kRoundoff);
  EXPECT_NEAR(w2.sin_weight, std::sqrt(3.0) / 2.0, kRoundoff);
  EXPECT_NEAR(w3.sin_weight, -std::sqrt(3.0) / 2.0, kRoundoff);
  // Only blade 2 below the stop (blade flaps 0.07, -0.057, 0.047): eqs. 140-141 exactly.
  const FlappingStops stops{-0.04, 0.1, 1.0e5};
  const double a0 = 0.02, a = 0.05, b = -0.06;
  const double beta2 = blade_flap(2, 3, a0, a, b);
  EXPECT_NEAR(beta2, a0 - a / 2.0 + std::sqrt(3.0) / 2.0 * b, kRoundoff);
  const auto m = flapping_stop_moment(stops, 3, a0, a, b);
  EXPECT_NEAR(m.x, -std::sqrt(3.0) / 2.0 * stops.stiffness * (beta2 - stops.lower), kRoundoff * stops.stiffness);
  EXPECT_NEAR(m.y, -0.5 * stops.stiffness * (beta2 - stops.lower), kRoundoff * stops.stiffness);
}

TEST(FlappingStops, NBladeWeightsAreOrthogonalAndMomentsAreVirtualWork) {
  for (std::size_t n = 3; n <= 6; ++n) {
    double sc = 0, cc = 0, ss = 0, c = 0;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto w = multiblade_weights(k, n);
      sc += w.sin_weight * w.cos_weight;
      cc += w.cos_weight * w.cos_weight;
      ss += w.sin_weight * w.sin_weight;
      c += w.cos_weight;
    }
    EXPECT_NEAR(sc, 0.0, kRoundoff);
    EXPECT_NEAR(cc, static_cast<double>(n) / 2.0, kRoundoff);
    EXPECT_NEAR(ss, static_cast<double>(n) / 2.0, kRoundoff);
    EXPECT_NEAR(c, 0.0, kRoundoff);
    // Generalised forces are minus the gradient of the stop energy V = sum 1/2 K (beta_k - stop)^2
    // (central differences, exact for the quadratic away from a stop contact change).
    const FlappingStops stops{-0.03, 0.05, 2000.0};
    const double a0 = 0.01, a = 0.06, b = 0.035, h = 1e-6;
    auto energy = [&](double ap, double bp) {
      double e = 0;
      for (std::size_t k = 1; k <= n; ++k) {
        const double beta = blade_flap(k, n, a0, ap, bp);
        const double d = beta < stops.lower ? beta - stops.lower : (beta > stops.upper ? beta - stops.upper : 0.0);
        e += 0.5 * stops.stiffness * d * d;
      }
      return e;
    };
    // Central differences of a piecewise quadratic: error from roundoff of e / h ~ 1e-16 * 1 / 1e-6.
    constexpr double kDifferenceError = 1e-7;
    const auto m = flapping_stop_moment(stops, n, a0, a, b);
    EXPECT_NEAR(m.x, -(energy(a, b + h) - energy(a, b - h)) / (2 * h), kDifferenceError);   // Q_b' = m_x
    EXPECT_NEAR(-m.y, -(energy(a + h, b) - energy(a - h, b)) / (2 * h), kDifferenceError);  // Q_a' = -m_y
    EXPECT_GT(std::abs(m.x) + std::abs(m.y), 0.0);
  }
  // Four blades flap in opposite pairs (report II.A.2.a): beta_1 = a0 + a', beta_3 = a0 - a'.
  EXPECT_NEAR(blade_flap(3, 4, 0.01, 0.05, 0.02), 0.01 - 0.05, kRoundoff);
  EXPECT_NEAR(blade_flap(2, 4, 0.01, 0.05, 0.02), 0.01 + 0.02, kRoundoff);
  EXPECT_THROW((void)multiblade_weights(4, 3), std::invalid_argument);
}

TEST(FeatheringRelations, Equations222To225) {
  // Eq. 225 is normalised to the 38.5 ft rotor: 2.75 s there; the D270A 50 ft rotor 2.75 sqrt(50/38.5).
  constexpr double kFoot = 0.3048;
  EXPECT_NEAR(optimum_feather_time(38.5 * kFoot), 2.75, kRoundoff);
  EXPECT_NEAR(optimum_feather_time(50.0 * kFoot), 2.75 * std::sqrt(50.0 / 38.5), kRoundoff);
  // Eq. 222: the rate times the time to feather is the 108.8 deg collective travel.
  EXPECT_NEAR(feather_rate_deg_per_s(2.75) * 2.75, 108.8, kRoundoff);
  // Eq. 223 at U = 0 is the hover flap damping ratio gamma/16 (Johnson, Helicopter Theory, 1980);
  // at U = Omega R the inflow angle is 45 deg.
  EXPECT_NEAR(flap_damping_coefficient(8.0, 0.0, 30.0, 5.0), 0.5, kRoundoff);
  EXPECT_NEAR(flap_damping_coefficient(8.0, 150.0, 30.0, 5.0), 0.5 * std::cos(kPi / 4.0), kRoundoff);
  EXPECT_NEAR(inflow_angle_three_quarter(150.0, 30.0, 5.0), kPi / 4.0, kRoundoff);
  EXPECT_THROW((void)feather_rate_deg_per_s(0.0), std::invalid_argument);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
