// Finite-element blade modes against closed forms, a published table and an independent power-series solution.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "structure/rotating_beam_fe.hpp"
#include "core/decompositions.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff::structure;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Closed forms of the uniform non-rotating cantilever: beta_n L (roots of cos x cosh x = -1) and the
// hinged-free beam (roots of tan x = tanh x), e.g. Blevins, Formulas for Natural Frequency (1979), Table 8-1.
constexpr std::array<double, 3> kCantileverBetaL{1.875104, 4.694091, 7.854757};
constexpr std::array<double, 2> kHingedFreeBetaL{3.926602, 7.068583};

// Wright, Smith, Thresher & Wang (1982), "Vibration modes of centrifugally stiffened beams",
// J. Appl. Mech. 49, Table 1 (uniform cantilever, flapwise, r_0 = 0), omega sqrt(m L^4 / EI) at
// Omega_bar = 0, 2, ..., 12; the same numbers appear in Hodges & Rutkowski (1981), AIAA J. 19, Table 1.
struct PublishedRow {
  double omega_bar;
  std::array<double, 3> freq;
};
constexpr std::array<PublishedRow, 7> kWrightCantilever{{{0, {3.5160, 22.0345, 61.6972}},
                                                        {2, {4.1373, 22.6149, 62.2732}},
                                                        {4, {5.5850, 24.2733, 63.9668}},
                                                        {6, {7.3604, 26.8091, 66.6840}},
                                                        {8, {9.2568, 29.9954, 70.2930}},
                                                        {10, {11.2023, 33.6404, 74.6493}},
                                                        {12, {13.1702, 37.6031, 79.6145}}}};

// Tolerances.
// Brief's acceptance for the non-rotating closed forms; the cubic-Hermite / quadratic-Lagrange error at
// 16 elements is <= 4e-5 on the third modes (measured), so this leaves room only for a formulation error.
constexpr double kClosedFormTol = 1e-3;
// Published table: 5 significant figures (half-unit rounding <= 1.2e-5 relative) -> 0.5 % is the brief's
// acceptance, far above the rounding, so any missing centrifugal term (>= 1 % at Omega_bar >= 2) fails.
constexpr double kPublishedTol = 5e-3;
// Against the power-series (Frobenius) solution computed to ~1e-12: 16 cubic elements converge as h^4,
// <= 4e-5 relative on the third mode (measured); 1e-4 still catches any error in the tension integral
// (a 1 % error in T moves the Omega_bar = 12 fundamental by ~0.4 %).
constexpr double kSeriesTol = 1e-4;
// Elements for the accuracy tests: small enough that the suite stays fast under AddressSanitizer.
constexpr int kElements = 16;
// Identities that hold exactly for the discrete model too (same matrices up to rounding).
constexpr double kIdentityTol = 1e-9;
// Rigid-body frequencies that are exactly zero: what is left is round-off of the eigen-solution,
// ~sqrt(eps * lambda_ref) ~ 1e-7 of the reference frequency; 1e-4 still flags any physical stiffness.
constexpr double kZeroFrequencyTol = 1e-4;
// Very stiff blade / torsion bar standing in for a rigid one: the elastic correction is of order
// (Omega / omega_elastic)^2 ~ 1e-6 or K_theta L / (3 GJ) ~ 3e-7; 1e-4 relative on frequency.
constexpr double kRigidBodyTol = 1e-4;

BladeSection uniform_section(double m, double ei_flap, double ei_lag, double gj, double inertia) {
  BladeSection s;
  s.mass_per_length = m;
  s.ei_flap = ei_flap;
  s.ei_lag = ei_lag;
  s.gj = gj;
  s.torsional_inertia = inertia;
  return s;
}

BladeStructure uniform_blade(const BladeSection& s, double r0, double tip) {
  BladeStructure b;
  b.table.radius = {r0, tip};
  b.table.sections = {s, s};
  b.table.tip_radius = tip;
  b.root.radius = r0;
  return b;
}

BladeModalOptions options(int modes, int segments) {
  BladeModalOptions o;
  o.mode_count = modes;
  o.segments = segments;
  return o;
}

std::vector<double> frequencies_of(const BladeModes& modes, const std::string& dominant) {
  std::vector<double> f;
  for (const auto& m : modes.modes)
    if (m.dominant == dominant) f.push_back(m.frequency);
  return f;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Independent reference: power series about the root of the uniform rotating beam (r_0 = 0), in
// x = r/L, w'''' - (Ob^2/2) ((1 - x^2) w')' - lam w = 0, lam = omega^2 m L^4 / EI. Coefficients:
// (j+4)(j+3)(j+2)(j+1) a_{j+4} = Ob^2/2 [(j+2)(j+1) a_{j+2} - j(j+1) a_j] + lam a_j.
// Free tip: w''(1) = 0, w'''(1) = 0 (T(L) = 0). Returns det of the 2x2 tip conditions.
double series_determinant(double omega_bar, double lam, bool hinged) {
  constexpr int kTerms = 260;
  auto tip_conditions = [&](int seed) {
    std::vector<double> a(kTerms + 4, 0.0);
    a[static_cast<std::size_t>(seed)] = 1.0;
    const double half = 0.5 * omega_bar * omega_bar;
    for (int j = 0; j + 4 < kTerms; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const double jj = j;
      a[u + 4] = (half * ((jj + 2) * (jj + 1) * a[u + 2] - jj * (jj + 1) * a[u]) + lam * a[u]) /
                 ((jj + 4) * (jj + 3) * (jj + 2) * (jj + 1));
    }
    double d2 = 0.0, d3 = 0.0;
    for (int k = 2; k < kTerms; ++k) {
      const double kk = k;
      d2 += kk * (kk - 1) * a[static_cast<std::size_t>(k)];
      if (k >= 3) d3 += kk * (kk - 1) * (kk - 2) * a[static_cast<std::size_t>(k)];
    }
    return std::array<double, 2>{d2, d3};
  };
  // Cantilever root: a0 = a1 = 0 (free a2, a3); free hinge: a0 = a2 = 0 (free a1, a3).
  const auto s1 = tip_conditions(hinged ? 1 : 2);
  const auto s2 = tip_conditions(3);
  return s1[0] * s2[1] - s1[1] * s2[0];
}

// Root of the series determinant for the frequency near `guess` (nondimensional omega).
double series_frequency(double omega_bar, double guess, bool hinged) {
  double lo = std::pow(0.97 * guess, 2), hi = std::pow(1.03 * guess, 2);
  double flo = series_determinant(omega_bar, lo, hinged);
  const double fhi = series_determinant(omega_bar, hi, hinged);
  if (flo * fhi > 0) return std::numeric_limits<double>::quiet_NaN();  // no bracket: reported as failure
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = series_determinant(omega_bar, mid, hinged);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return std::sqrt(0.5 * (lo + hi));
}

}  // namespace

TEST(RotatingBeamFe, NonRotatingCantileverBendingMatchesClosedForm) {
  // Dimensional, offset root (irrelevant at Omega = 0), distinct flap and lag stiffness.
  const double m = 12.0, ei_f = 3.0e4, ei_l = 2.1e5, L = 5.0, r0 = 0.4;
  const auto blade = uniform_blade(uniform_section(m, ei_f, ei_l, 1e6, 0.05), r0, r0 + L);
  const auto modes = solve_rotating_beam_fe(blade, {}, options(8, kElements));
  const auto flap = frequencies_of(modes, "flap");
  const auto lag = frequencies_of(modes, "lag");
  ASSERT_GE(flap.size(), 3u);
  ASSERT_GE(lag.size(), 3u);
  for (std::size_t n = 0; n < 3; ++n) {
    const double b2 = kCantileverBetaL[n] * kCantileverBetaL[n];
    EXPECT_LT(rel(flap[n], b2 * std::sqrt(ei_f / (m * std::pow(L, 4)))), kClosedFormTol) << "flap mode " << n;
    EXPECT_LT(rel(lag[n], b2 * std::sqrt(ei_l / (m * std::pow(L, 4)))), kClosedFormTol) << "lag mode " << n;
  }
  EXPECT_EQ(modes.solver, "finite_element");
}

TEST(RotatingBeamFe, NonRotatingTorsionMatchesClosedForm) {
  const double gj = 800.0, inertia = 0.3, L = 4.0;
  // Bending made stiff so that the torsion modes are the lowest.
  const auto blade = uniform_blade(uniform_section(10.0, 1e8, 1e9, gj, inertia), 0.0, L);
  const auto modes = solve_rotating_beam_fe(blade, {}, options(3, kElements));
  for (int n = 1; n <= 3; ++n) {
    const auto& mode = modes.modes[static_cast<std::size_t>(n - 1)];
    EXPECT_EQ(mode.dominant, "pitch");
    EXPECT_LT(rel(mode.frequency, (2 * n - 1) * kPi / 2 * std::sqrt(gj / (inertia * L * L))), kClosedFormTol);
  }
}

TEST(RotatingBeamFe, RotatingCantileverFlapMatchesPublishedTableAndSeries) {
  const double m = 12.0, ei = 3.0e4, L = 5.0;
  const double omega_ref = std::sqrt(ei / (m * std::pow(L, 4)));
  // Lag and torsion pushed away so the first three modes are flap.
  const auto blade = uniform_blade(uniform_section(m, ei, 50 * ei, 1e7, 0.05), 0.0, L);
  for (const auto& row : kWrightCantilever) {
    BladeOperatingPoint op;
    op.rotor_speed = row.omega_bar * omega_ref;
    const auto flap = frequencies_of(solve_rotating_beam_fe(blade, op, options(8, kElements)), "flap");
    ASSERT_GE(flap.size(), 3u) << "Omega_bar " << row.omega_bar;
    for (std::size_t n = 0; n < 3; ++n) {
      const double computed = flap[n] / omega_ref;
      EXPECT_LT(rel(computed, row.freq[n]), kPublishedTol) << "Omega_bar " << row.omega_bar << " mode " << n;
      EXPECT_LT(rel(computed, series_frequency(row.omega_bar, row.freq[n], false)), kSeriesTol)
          << "Omega_bar " << row.omega_bar << " mode " << n;
    }
  }
}

TEST(RotatingBeamFe, LeadLagIsFlapMinusOmegaSquared) {
  // Uniform blade from the shaft: the in-plane problem is the flap problem minus Omega^2 m v^2.
  // Swapping EI_flap and EI_lag between two blades compares the same stiffness in both planes.
  const double m = 2.0, L = 3.0, ei_a = 500.0, ei_b = 1700.0, omega = 9.0;
  const auto blade_a = uniform_blade(uniform_section(m, ei_a, ei_b, 1e7, 0.01), 0.0, L);
  const auto blade_b = uniform_blade(uniform_section(m, ei_b, ei_a, 1e7, 0.01), 0.0, L);
  BladeOperatingPoint op;
  op.rotor_speed = omega;
  const auto lag_a = frequencies_of(solve_rotating_beam_fe(blade_a, op, options(6, 24)), "lag");
  const auto flap_b = frequencies_of(solve_rotating_beam_fe(blade_b, op, options(6, 24)), "flap");
  ASSERT_GE(lag_a.size(), 2u);
  ASSERT_GE(flap_b.size(), 2u);
  for (std::size_t n = 0; n < 2; ++n)
    EXPECT_LT(rel(lag_a[n] * lag_a[n], flap_b[n] * flap_b[n] - omega * omega), kIdentityTol) << "mode " << n;
}

TEST(RotatingBeamFe, HingedBladeRigidFlapAtOnePerRevAndElasticModesMatchSeries) {
  const double m = 1.0, ei = 1.0, L = 1.0;
  auto blade = uniform_blade(uniform_section(m, ei, 40 * ei, 1e6, 1e-3), 0.0, L);
  blade.root.flap = RootBending::pinned;
  for (double omega_bar : {0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0}) {
    BladeOperatingPoint op;
    op.rotor_speed = omega_bar;
    const auto flap = frequencies_of(solve_rotating_beam_fe(blade, op, options(8, kElements)), "flap");
    ASSERT_GE(flap.size(), 3u);
    if (omega_bar == 0.0) {
      EXPECT_LT(std::abs(flap[0]), kZeroFrequencyTol);
      for (std::size_t n = 0; n < 2; ++n)
        EXPECT_LT(rel(flap[n + 1], kHingedFreeBetaL[n] * kHingedFreeBetaL[n]), kClosedFormTol);
    } else {
      // w = r is an exact eigenfunction (omega = Omega) and lies in the element space.
      EXPECT_LT(rel(flap[0], omega_bar), kIdentityTol) << "Omega_bar " << omega_bar;
    }
    for (std::size_t n = 1; n < 3; ++n)
      EXPECT_LT(rel(flap[n], series_frequency(omega_bar, flap[n], true)), kSeriesTol)
          << "Omega_bar " << omega_bar << " mode " << n;
  }
}

TEST(RotatingBeamFe, FreeHingesAtRestGiveZeroFrequencies) {
  auto blade = uniform_blade(uniform_section(3.0, 40.0, 90.0, 500.0, 0.02), 0.2, 2.2);
  blade.root.flap = RootBending::pinned;
  blade.root.lag = RootBending::pinned;
  const auto modes = solve_rotating_beam_fe(blade, {}, options(4, 20));
  const double omega_ref = std::sqrt(40.0 / (3.0 * 16.0));
  ASSERT_TRUE(std::isfinite(modes.modes[0].frequency) && std::isfinite(modes.modes[1].frequency));
  EXPECT_GE(modes.modes[0].frequency, 0.0);  // round-off negatives are reported as zero, not unstable
  EXPECT_GE(modes.modes[1].frequency, 0.0);
  EXPECT_LT(std::abs(modes.modes[0].frequency), kZeroFrequencyTol * omega_ref);
  EXPECT_LT(std::abs(modes.modes[1].frequency), kZeroFrequencyTol * omega_ref);
  EXPECT_GT(modes.modes[2].frequency, omega_ref);  // the first elastic mode is well above zero
}

TEST(RotatingBeamFe, OffsetHingeRigidFlapAndLag) {
  // Very stiff blade (Omega_bar = 1e-2) on free flap and lag hinges at e: eqs. 153-154 without the
  // small-offset approximation.
  const double m = 4.0, R = 6.0, e = 0.6, omega = 20.0;
  const double L = R - e;
  const double ei = m * std::pow(L, 4) * omega * omega * 1e4;
  auto blade = uniform_blade(uniform_section(m, ei, 1.5 * ei, 1e3 * ei, 0.05), e, R);
  blade.root.flap = RootBending::pinned;
  blade.root.lag = RootBending::pinned;
  BladeOperatingPoint op;
  op.rotor_speed = omega;
  const auto modes = solve_rotating_beam_fe(blade, op, options(2, 12));
  const auto flap = frequencies_of(modes, "flap");
  const auto lag = frequencies_of(modes, "lag");
  ASSERT_EQ(flap.size(), 1u);
  ASSERT_EQ(lag.size(), 1u);
  EXPECT_LT(rel(flap[0], omega * std::sqrt(1 + 3 * e / (2 * L))), kRigidBodyTol);
  EXPECT_LT(rel(lag[0], omega * std::sqrt(3 * e / (2 * L))), kRigidBodyTol);
}

TEST(RotatingBeamFe, RigidPitchOnControlStiffness) {
  const double inertia = 0.08, L = 5.0, k_theta = 300.0, omega = 25.0;
  const double gj = 1e6 * k_theta * L;  // torsionally rigid against the control system
  auto blade = uniform_blade(uniform_section(10.0, 1e9, 1e10, gj, inertia), 0.5, 0.5 + L);
  blade.root.pitch_spring = k_theta;
  const double i_total = inertia * L;
  for (double speed : {0.0, omega}) {
    BladeOperatingPoint op;
    op.rotor_speed = speed;
    const auto modes = solve_rotating_beam_fe(blade, op, options(1, 10));
    EXPECT_EQ(modes.modes[0].dominant, "pitch");
    EXPECT_LT(rel(modes.modes[0].frequency, std::sqrt(k_theta / i_total + speed * speed)), kRigidBodyTol);
  }
}

TEST(RotatingBeamFe, PropellerMomentDivergenceReportedAsNegativeFrequency) {
  // At theta = 90 deg the propeller moment -Omega^2 I_f phi^2 destabilises pitch:
  // omega^2 = K_theta / I - Omega^2 < 0 is reported as -sqrt(Omega^2 - K_theta / I).
  const double inertia = 0.08, L = 5.0, k_theta = 30.0, omega = 25.0;
  auto blade = uniform_blade(uniform_section(10.0, 1e9, 1e9, 1e6 * k_theta * L, inertia), 0.0, L);
  blade.root.pitch_spring = k_theta;
  BladeOperatingPoint op;
  op.rotor_speed = omega;
  op.collective = kPi / 2;
  const auto modes = solve_rotating_beam_fe(blade, op, options(1, 10));
  const double expected = -std::sqrt(omega * omega - k_theta / (inertia * L));
  EXPECT_LT(modes.modes[0].frequency, 0.0);
  EXPECT_LT(rel(modes.modes[0].frequency, expected), kRigidBodyTol);
}

TEST(RotatingBeamFe, ConvergesMonotonicallyFromAbove) {
  // Conforming elements with consistent mass: Rayleigh-Ritz upper bounds that decrease under refinement.
  const double m = 1.0, ei = 1.0, gj = 1.0, inertia = 1.0, L = 1.0;
  const auto blade = uniform_blade(uniform_section(m, ei, 7.0 * ei, gj, inertia), 0.0, L);
  std::vector<double> prev_flap(3, std::numeric_limits<double>::infinity());
  std::vector<double> prev_pitch(3, std::numeric_limits<double>::infinity());
  for (int n : {2, 4, 8, 16}) {
    const auto modes = solve_rotating_beam_fe(blade, {}, options(6 * n, n));  // all modes
    const auto flap = frequencies_of(modes, "flap");
    const auto pitch = frequencies_of(modes, "pitch");
    ASSERT_GE(flap.size(), 3u);
    ASSERT_GE(pitch.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      const double exact_flap = kCantileverBetaL[k] * kCantileverBetaL[k];
      const double exact_pitch = (2.0 * static_cast<double>(k) + 1) * kPi / 2;
      EXPECT_GE(flap[k], exact_flap * (1 - kIdentityTol)) << n << " elements, flap " << k;
      EXPECT_LE(flap[k], prev_flap[k]) << n << " elements, flap " << k;
      EXPECT_GE(pitch[k], exact_pitch * (1 - kIdentityTol)) << n << " elements, pitch " << k;
      EXPECT_LE(pitch[k], prev_pitch[k]) << n << " elements, pitch " << k;
      prev_flap[k] = flap[k];
      prev_pitch[k] = pitch[k];
    }
  }
}

TEST(RotatingBeamFe, UniformPitchGivesPrincipalAxisFrequenciesAndDirections) {
  // Rotating the principal axes by a uniform pitch changes the directions, not the frequencies.
  const double m = 1.0, ei_f = 1.0, ei_l = 6.0, L = 1.0, theta = 30.0 * kPi / 180.0;
  const auto blade = uniform_blade(uniform_section(m, ei_f, ei_l, 1e6, 1e-3), 0.0, L);
  BladeOperatingPoint op;
  op.collective = theta;
  const auto modes = solve_rotating_beam_fe(blade, op, options(4, 24));
  const auto& tip_of = [](const BladeMode& md) { return std::array<double, 2>{md.lag.back(), md.flap.back()}; };
  // Lowest two are flap (EI_flap) modes, then lag (EI_lag) first mode.
  const double b1 = kCantileverBetaL[0] * kCantileverBetaL[0];
  EXPECT_LT(rel(modes.modes[0].frequency, b1 * std::sqrt(ei_f)), kClosedFormTol);
  EXPECT_LT(rel(modes.modes[1].frequency, b1 * std::sqrt(ei_l)), kClosedFormTol);
  // Flap bending is normal to the chord: (v, w) ~ (-sin, cos); lag along it: (cos, sin).
  const auto f = tip_of(modes.modes[0]);
  EXPECT_NEAR(f[0] / f[1], -std::tan(theta), kIdentityTol * 1e3);
  const auto l = tip_of(modes.modes[1]);
  EXPECT_NEAR(f[0] * l[0] + f[1] * l[1], 0.0, kIdentityTol * 1e3);  // orthogonal directions
  EXPECT_NEAR(l[1] / l[0], std::tan(theta), kIdentityTol * 1e3);
}

TEST(RotatingBeamFe, TwistDoesNotCoupleAnIsotropicSection) {
  // EI_flap = EI_lag: the bending energy is invariant under any twist distribution.
  const double ei = 2.0, L = 1.0;
  auto blade = uniform_blade(uniform_section(1.0, ei, ei, 1e6, 1e-3), 0.0, L);
  blade.table.sections[1].twist = -40.0 * kPi / 180.0;
  const auto modes = solve_rotating_beam_fe(blade, {}, options(4, 24));
  for (std::size_t k = 0; k < 4; ++k) {
    const double b = kCantileverBetaL[k / 2];
    EXPECT_LT(rel(modes.modes[k].frequency, b * b * std::sqrt(ei)), kClosedFormTol) << "mode " << k;
  }
}

TEST(RotatingBeamFe, CgOffsetCouplesOnlyThePlaneNormalToTheChord) {
  // At theta = 0 the cg offset couples flap and pitch; lag stays uncoupled (and vice versa at 90 deg).
  const double m = 1.0, ei_f = 1.0, ei_l = 30.0, gj = 2.0, inertia = 0.05, ybar = 0.1;
  auto section = uniform_section(m, ei_f, ei_l, gj, inertia);
  section.cg_offset = ybar;
  const auto blade = uniform_blade(section, 0.0, 1.0);
  const double lag1 = kCantileverBetaL[0] * kCantileverBetaL[0] * std::sqrt(ei_l);
  const auto modes = solve_rotating_beam_fe(blade, {}, options(4, 24));
  const auto lag = frequencies_of(modes, "lag");
  ASSERT_FALSE(lag.empty());
  EXPECT_LT(rel(lag[0], lag1), kClosedFormTol);
  // The flap mode now carries pitch (coupling is present).
  EXPECT_GT(std::abs(modes.modes[0].pitch.back()), 1e-3);
}

TEST(RotatingBeamFe, StationsLumpTheBladeAndShapesAreNormalised) {
  BladeStructure blade;
  blade.table.radius = {0.5, 2.0, 4.0};
  blade.table.sections = {uniform_section(10.0, 900.0, 4000.0, 300.0, 0.2),
                          uniform_section(6.0, 500.0, 2500.0, 200.0, 0.12),
                          uniform_section(3.0, 200.0, 1000.0, 90.0, 0.05)};
  blade.table.sections[2].twist = -0.3;
  blade.table.tip_radius = 4.0;
  blade.root.radius = 0.5;
  BladeOperatingPoint op;
  op.rotor_speed = 30.0;
  op.collective = 0.2;
  const auto modes = solve_rotating_beam_fe(blade, op, options(6, 14));
  ASSERT_EQ(modes.station_radius.size(), 15u);
  EXPECT_DOUBLE_EQ(modes.station_radius.front(), 0.5);
  EXPECT_DOUBLE_EQ(modes.station_radius.back(), 4.0);
  // Linear tables: mass = sum of trapezoids, I_f likewise.
  const double mass = 1.5 * (10.0 + 6.0) / 2 + 2.0 * (6.0 + 3.0) / 2;
  const double inertia = 1.5 * (0.2 + 0.12) / 2 + 2.0 * (0.12 + 0.05) / 2;
  EXPECT_NEAR(std::accumulate(modes.station_mass.begin(), modes.station_mass.end(), 0.0), mass, 1e-12 * mass);
  EXPECT_NEAR(std::accumulate(modes.station_inertia.begin(), modes.station_inertia.end(), 0.0), inertia,
              1e-12 * inertia);
  for (const auto& md : modes.modes) {
    double peak = 0.0, signed_peak = 0.0;
    for (std::size_t i = 0; i < md.flap.size(); ++i)
      for (double v : {md.flap[i], md.lag[i], md.pitch[i] * 4.0})
        if (std::abs(v) > peak) {
          peak = std::abs(v);
          signed_peak = v;
        }
    EXPECT_NEAR(signed_peak, 1.0, 1e-12);
    EXPECT_TRUE(md.dominant == "flap" || md.dominant == "lag" || md.dominant == "pitch");
  }
  for (std::size_t k = 1; k < modes.modes.size(); ++k)
    EXPECT_LE(modes.modes[k - 1].frequency, modes.modes[k].frequency);
}

TEST(RotatingBeamFe, BadInputIsExplained) {
  const auto blade = uniform_blade(uniform_section(1.0, 1.0, 1.0, 1.0, 1.0), 0.0, 1.0);
  auto expect_message = [](const std::function<void()>& f, const std::string& text) {
    try {
      f();
      ADD_FAILURE() << "no exception, expected: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expect_message([&] { (void)solve_rotating_beam_fe(blade, {}, options(3, 0)); }, "segments must be >= 1, found 0");
  expect_message([&] { (void)solve_rotating_beam_fe(blade, {}, options(0, 5)); }, "mode_count must be >= 1");
  expect_message([&] { (void)solve_rotating_beam_fe(blade, {}, options(99, 2)); }, "exceeds the 12 degrees of freedom");
  auto section = uniform_section(1.0, 1.0, 1.0, 1.0, 0.01);
  section.cg_offset = 0.2;  // m ybar^2 = 0.04 > I_f
  const auto bad = uniform_blade(section, 0.0, 1.0);
  expect_message([&] { (void)solve_rotating_beam_fe(bad, {}, options(3, 4)); }, "must exceed m*y_bar^2");
}

namespace {

// Twisted (-30 deg) rotating blade, cg 0.04 ahead of the feathering axis (a tenth of a 0.4 chord;
// I_f = 0.01 > m y_bar^2 = 0.0016), soft torsion, on a pitch spring, cantilevered in flap and pinned
// in-plane with no spring on the shaft (the collective in-plane mode of a gimballed rotor, Table I).
BladeStructure gimballed_collective_blade() {
  auto s = uniform_section(1.0, 1.0, 10.0, 0.1, 0.01);
  s.cg_offset = 0.04;
  s.chord = 0.4;
  auto blade = uniform_blade(s, 0.0, 1.0);
  blade.table.sections[1].twist = -30.0 * kPi / 180.0;
  blade.root.lag = RootBending::pinned;
  blade.root.lag_spring = 0.0;
  blade.root.pitch_spring = 0.05;
  return blade;
}

}  // namespace

TEST(RotatingBeamFe, InPlanePinOnTheShaftGivesTheRigidRotationAboutTheShaft) {
  // A rotation of the whole blade about the shaft (v = alpha r, w = phi = 0, in the element space)
  // changes no energy at any collective, twist and cg offset. Without the cg torque term
  // Omega^2 m r y_bar phi (cos w' - sin v') it has a negative stiffness (a negative frequency).
  // The computed zero is round-off of the assembled stiffness, |omega^2| <~ eps max omega^2; the bound is
  // the solver's own round-off level 10 eps max omega^2 (max from the full spectrum of the same mesh).
  constexpr double kRoundoffFactor = 10.0;
  const auto blade = gimballed_collective_blade();
  constexpr int kAllModes = 5 * (kElements + 1) + kElements - 3;  // free dofs: root w, w', v held
  for (double collective_deg : {20.0, 50.0}) {
    BladeOperatingPoint op;
    op.rotor_speed = 3.0;
    op.collective = collective_deg * kPi / 180.0;
    const auto modes = solve_rotating_beam_fe(blade, op, options(kAllModes, kElements));
    ASSERT_EQ(modes.modes.size(), static_cast<std::size_t>(kAllModes));
    const double max_omega = modes.modes.back().frequency;
    const double bound = std::sqrt(kRoundoffFactor * std::numeric_limits<double>::epsilon()) * max_omega;
    const auto& m0 = modes.modes[0];
    EXPECT_LT(std::abs(m0.frequency), bound) << collective_deg << " deg";
    EXPECT_LT(bound, 1e-3 * modes.modes[1].frequency);  // the bound is far below the next mode
    EXPECT_EQ(m0.dominant, "lag");
    // Shape: v proportional to r (tip v = 1), no flap, no pitch: the eigenvector of an isolated
    // eigenvalue, accurate to ~ eps / (relative gap) (1e-9 leaves margin).
    constexpr double kShapeTol = 1e-9;
    for (std::size_t i = 0; i < m0.lag.size(); ++i) {
      EXPECT_NEAR(m0.lag[i], modes.station_radius[i] / modes.station_radius.back(), kShapeTol);
      EXPECT_NEAR(m0.flap[i], 0.0, kShapeTol);
      EXPECT_NEAR(m0.pitch[i], 0.0, kShapeTol);
    }
  }
}

TEST(RotatingBeamFe, OffsetCgRigidBladeCoupledFlapLagPitch) {
  // Very stiff uniform blade hinged in flap and lag at e, on a pitch spring, cg y_bar ahead of the
  // feathering axis, pitched to theta. Rigid coordinates beta (w = x beta), zeta (v = x zeta), phi with
  // x = r - e; from the energies of the blade structural model (docs/THEORY.md) (S = int m x, I = int m x^2, S_r = int m r):
  //   M = [[I, 0, y S c], [0, I, -y S s], [y S c, -y S s, I_f L]],
  //   K = diag(Omega^2 (I + e S), Omega^2 e S, K_theta + Omega^2 I_f L cos 2 theta)
  //       + Omega^2 y S s at (zeta, phi) (in-plane centrifugal force of the offset cg)
  //       + Omega^2 y S_r (c, -s) at (beta, phi), (zeta, phi) (torque of the radial force at the cg of
  //         the section turned by the slopes).
  // The 3x3 generalized eigenproblem is an independent method. Flipping the sign of the cos (flap) part
  // of the cg torque term moves modes 2 and 3 by 1.3 %, of the sin (lag) part mode 1 by 15 %, and
  // dropping the term moves mode 1 by 3 % (reference variants, measured).
  // EI = 1e5: elastic modes ~ 7600 rad/s, elastic correction ~ (Omega / 7600)^2 ~ 2e-6; stiffer blades on
  // finer meshes let the round-off of the assembled stiffness (~ eps EI n^4) reach 1e-5.
  const double e = 0.2, R = 1.0, len = R - e, ybar = 0.05, theta = 60.0 * kPi / 180.0;
  const double omega = 10.0, k_theta = 10.0, m = 1.0, inertia = 0.01;
  auto section = uniform_section(m, 1e5, 1e5, 1e6, inertia);
  section.cg_offset = ybar;
  auto blade = uniform_blade(section, e, R);
  blade.root.flap = RootBending::pinned;
  blade.root.lag = RootBending::pinned;
  blade.root.pitch_spring = k_theta;
  BladeOperatingPoint op;
  op.rotor_speed = omega;
  op.collective = theta;
  const auto modes = solve_rotating_beam_fe(blade, op, options(3, 6));
  ASSERT_EQ(modes.modes.size(), 3u);

  const double first = m * len * len / 2.0, second = m * len * len * len / 3.0;
  const double radial_first = m * (R * R - e * e) / 2.0, i_theta = inertia * len;
  const double c = std::cos(theta), s = std::sin(theta), o2 = omega * omega;
  Eigen::Matrix3d mass;
  mass << second, 0, ybar * first * c, 0, second, -ybar * first * s, ybar * first * c, -ybar * first * s, i_theta;
  const double k_flap_pitch = o2 * ybar * radial_first * c;
  const double k_lag_pitch = o2 * ybar * (first - radial_first) * s;
  Eigen::Matrix3d stiffness;
  stiffness << o2 * (second + e * first), 0, k_flap_pitch, 0, o2 * e * first, k_lag_pitch, k_flap_pitch, k_lag_pitch,
      k_theta + o2 * i_theta * std::cos(2 * theta);
  const ff::SymmetricEigen ges = ff::generalized_symmetric_eigen(stiffness, mass, false);
  for (int n = 0; n < 3; ++n)
    EXPECT_LT(rel(modes.modes[static_cast<std::size_t>(n)].frequency, std::sqrt(ges.values(n))), kRigidBodyTol)
        << "mode " << n + 1;
}

TEST(RotatingBeamFe, PreconedBladeOnAnInPlanePinAtTheShaftRotatesFreely) {
  // Rotation of the whole preconed blade about the shaft costs no energy: the in-plane softening carries the
  // tension's cos^2(a_0) (the steady flap load's prestress, docs/THEORY.md), so v = alpha r (in the
  // element space) is an exact zero-frequency eigenvector; with the softening at full Omega^2 it would diverge
  // at -Omega sin(a_0) = -0.157 rad/s.
  auto blade = uniform_blade(uniform_section(1.0, 1.0, 10.0, 1e3, 0.01), 0.0, 1.0);
  blade.root.lag = RootBending::pinned;
  BladeOperatingPoint op;
  op.rotor_speed = 3.0;
  op.precone = 3.0 * kPi / 180.0;
  const auto modes = solve_rotating_beam_fe(blade, op, options(2, kElements));
  EXPECT_EQ(modes.modes[0].dominant, "lag");
  // A zero eigenvalue computed from stiffness entries ~ eps * max omega^2: sqrt(10 eps) * omega_max bound on
  // its frequency, about 2e-3 rad/s for this model (the symmetry test's bound); far below 0.157.
  constexpr double kZeroModeBound = 2.3e-3;
  EXPECT_LT(std::abs(modes.modes[0].frequency), kZeroModeBound);
  EXPECT_GT(modes.modes[1].frequency, 1.0);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
