// Verification of the Myklestad blade modal solver against closed forms, an exact series solution and symmetries.
#include "structure/myklestad.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "structure/rotating_beam_fe.hpp"
#include "core/decompositions.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using ff::structure::BladeModalOptions;
using ff::structure::BladeMode;
using ff::structure::BladeModes;
using ff::structure::BladeOperatingPoint;
using ff::structure::BladeSection;
using ff::structure::BladeStructure;
using ff::structure::RootBending;
using ff::structure::solve_myklestad;
using ff::structure::solve_rotating_beam_fe;

// Midpoint (segment-centre) lumping converges as N^-2; with 100 segments the measured error of the third
// bending and third torsion mode is below 0.03 % (docs/THEORY.md (Myklestad)), so 0.1 % leaves margin.
constexpr int kSegments = 100;
constexpr double kDiscretisationTol = 1e-3;
// Identities that hold exactly in the lumped model (rigid hinged flap at Omega, symmetric inputs):
// only the Brent tolerance (1e-12) and round-off remain.
constexpr double kExactInModelTol = 1e-9;

// Uniform blade from the shaft to R = L with unit properties unless overridden.
BladeStructure uniform_blade(double length, BladeSection s) {
  BladeStructure b;
  b.table.radius = {0.0, length};
  b.table.sections = {s, s};
  b.table.tip_radius = length;
  return b;
}

BladeSection unit_section() {
  BladeSection s;
  s.mass_per_length = 1.0;
  s.ei_flap = 1.0;
  s.ei_lag = 1.0;
  s.gj = 1.0;
  s.torsional_inertia = 0.01;
  return s;
}

std::vector<double> frequencies_of(const BladeModes& modes, const std::string& dominant) {
  std::vector<double> f;
  for (const auto& m : modes.modes)
    if (m.dominant == dominant) f.push_back(m.frequency);
  return f;
}

// Exact frequencies of a uniform rotating beam (root at the shaft, free tip) by the Frobenius power
// series, the "exact" method of Wright, Smith, Thresher & Wang (1982, J. Appl. Mech. 49):
//   w'''' - (lambda^2 / 2) ((1 - x^2) w')' - mu^2 w = 0,  x = r / L,  lambda = Omega sqrt(m L^4 / EI),
//   mu = omega sqrt(m L^4 / EI). Root cantilevered (w = w' = 0) or hinged (w = w'' = 0); tip w'' = w''' = 0.
// An independent method: an analytic series, not a lumped model.
long double series_tip_determinant(double lambda, double mu, bool hinged) {
  const long double l2 = static_cast<long double>(lambda) * lambda / 2.0L;
  const long double m2 = static_cast<long double>(mu) * mu;
  long double d2[2] = {0, 0};
  long double d3[2] = {0, 0};
  const int first[2] = {hinged ? 1 : 2, 3};
  for (int s = 0; s < 2; ++s) {
    std::vector<long double> a(400, 0.0L);
    a[static_cast<std::size_t>(first[s])] = 1.0L;
    for (std::size_t k = 0; k + 4 < a.size(); ++k) {
      const long double kk = static_cast<long double>(k);
      a[k + 4] = (l2 * ((kk + 2) * (kk + 1) * a[k + 2] - kk * (kk + 1) * a[k]) + m2 * a[k]) /
                 ((kk + 4) * (kk + 3) * (kk + 2) * (kk + 1));
    }
    for (std::size_t k = 2; k < a.size(); ++k) {
      const long double kk = static_cast<long double>(k);
      d2[s] += kk * (kk - 1) * a[k];
      d3[s] += kk * (kk - 1) * (kk - 2) * a[k];
    }
  }
  return d2[0] * d3[1] - d2[1] * d3[0];
}

std::vector<double> series_frequencies(double lambda, bool hinged, int count) {
  std::vector<double> roots;
  const double step = 0.25;  // roots of the cantilever and hinged beam are more than 10 apart
  double a = 0.05;
  long double fa = series_tip_determinant(lambda, a, hinged);
  while (static_cast<int>(roots.size()) < count && a < 500) {
    const double b = a + step;
    const long double fb = series_tip_determinant(lambda, b, hinged);
    if ((fa > 0) != (fb > 0)) {
      double lo = a;
      double hi = b;
      long double flo = fa;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        const long double fm = series_tip_determinant(lambda, mid, hinged);
        if ((fm > 0) == (flo > 0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    a = b;
    fa = fb;
  }
  return roots;
}

double rel(double computed, double reference) { return std::abs(computed - reference) / std::abs(reference); }

TEST(MyklestadSeriesReference, ReproducesPublishedRotatingBeamTable) {
  // The series reference itself against published exact values for the uniform rotating cantilever
  // (Wright et al. 1982, Table 1; Hodges & Rutkowski 1981, Table 1), quoted to 4 decimals, and against the
  // closed-form non-rotating values (beta L)^2 = 1.875104^2, 4.694091^2, 7.854757^2.
  constexpr double kPublishedRounding = 1e-5;  // 4-decimal tables: half a unit in the last place / value
  const auto s0 = series_frequencies(0.0, false, 3);
  ASSERT_EQ(s0.size(), 3u);
  EXPECT_LT(rel(s0[0], 1.875104 * 1.875104), kPublishedRounding);
  EXPECT_LT(rel(s0[1], 4.694091 * 4.694091), kPublishedRounding);
  EXPECT_LT(rel(s0[2], 7.854757 * 7.854757), kPublishedRounding);
  const auto s12 = series_frequencies(12.0, false, 3);
  ASSERT_EQ(s12.size(), 3u);
  EXPECT_LT(rel(s12[0], 13.1702), kPublishedRounding);
  EXPECT_LT(rel(s12[1], 37.6031), kPublishedRounding);
  EXPECT_LT(rel(s12[2], 79.6145), kPublishedRounding);
}

TEST(Myklestad, NonRotatingUniformCantileverFlapLagTorsion) {
  // Families well apart so each is found: lag 10x stiffer than flap; torsion sqrt(GJ/(I_f L^2)) = 30.
  BladeSection s = unit_section();
  s.ei_lag = 10.0;
  s.gj = 9.0;
  const double length = 1.0;
  const auto blade = uniform_blade(length, s);
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 11;
  const auto modes = solve_myklestad(blade, BladeOperatingPoint{}, opt);
  EXPECT_EQ(modes.solver, "myklestad");
  ASSERT_EQ(modes.modes.size(), 11u);
  const double beta_l[3] = {1.875104, 4.694091, 7.854757};  // cantilever roots of cos cosh = -1
  const auto flap = frequencies_of(modes, "flap");
  const auto lag = frequencies_of(modes, "lag");
  const auto pitch = frequencies_of(modes, "pitch");
  ASSERT_GE(flap.size(), 3u);
  ASSERT_GE(lag.size(), 3u);
  ASSERT_GE(pitch.size(), 3u);
  for (int n = 0; n < 3; ++n) {
    const double bl2 = beta_l[n] * beta_l[n];
    EXPECT_LT(rel(flap[n], bl2 * std::sqrt(s.ei_flap / (s.mass_per_length * std::pow(length, 4)))),
              kDiscretisationTol) << "flap mode " << n + 1;
    EXPECT_LT(rel(lag[n], bl2 * std::sqrt(s.ei_lag / (s.mass_per_length * std::pow(length, 4)))),
              kDiscretisationTol) << "lag mode " << n + 1;
    const double torsion = (2 * n + 1) * ff::kPi / 2 * std::sqrt(s.gj / (s.torsional_inertia * length * length));
    EXPECT_LT(rel(pitch[n], torsion), kDiscretisationTol) << "torsion mode " << n + 1;
  }
  // Lumped values reported: total mass and inertia of the uniform blade.
  double mass = 0;
  double inertia = 0;
  for (std::size_t i = 0; i < modes.station_mass.size(); ++i) {
    mass += modes.station_mass[i];
    inertia += modes.station_inertia[i];
  }
  constexpr double kSumTol = 1e-12;  // exact sums of the tributary integrals
  EXPECT_NEAR(mass, s.mass_per_length * length, kSumTol);
  EXPECT_NEAR(inertia, s.torsional_inertia * length, kSumTol);
  // Normalisation: the largest component is +1.
  for (const auto& m : modes.modes) {
    double largest = 0;
    for (std::size_t i = 0; i < m.flap.size(); ++i)
      for (double x : {m.flap[i], m.lag[i], m.pitch[i] * blade.table.tip_radius})
        if (std::abs(x) > std::abs(largest)) largest = x;
    EXPECT_NEAR(largest, 1.0, kSumTol);
  }
}

TEST(Myklestad, RotatingUniformCantileverFlapAndLag) {
  // Flap: lag and torsion made very stiff so the first three modes are flapwise. Lag: the converse.
  for (double lambda : {0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0}) {
    const auto reference = series_frequencies(lambda, false, 3);
    ASSERT_EQ(reference.size(), 3u);
    BladeOperatingPoint op;
    op.rotor_speed = lambda;  // m = EI = L = 1: Omega = Omega_bar, omega = omega_bar
    BladeModalOptions opt;
    opt.segments = kSegments;
    opt.mode_count = 3;

    BladeSection s = unit_section();
    s.ei_lag = 1e4;
    s.gj = 1e4;
    const auto flap = solve_myklestad(uniform_blade(1.0, s), op, opt);
    ASSERT_EQ(flap.modes.size(), 3u);
    for (int n = 0; n < 3; ++n) {
      EXPECT_EQ(flap.modes[n].dominant, "flap");
      EXPECT_LT(rel(flap.modes[n].frequency, reference[n]), kDiscretisationTol)
          << "Omega_bar " << lambda << " flap mode " << n + 1;
    }

    BladeSection t = unit_section();
    t.ei_flap = 1e4;
    t.gj = 1e4;
    const auto lag = solve_myklestad(uniform_blade(1.0, t), op, opt);
    ASSERT_EQ(lag.modes.size(), 3u);
    for (int n = 0; n < 3; ++n) {
      EXPECT_EQ(lag.modes[n].dominant, "lag");
      // In-plane softening: omega_lag^2 = omega_flap^2 - Omega^2 (uniform, r_0 = 0, a_0 = 0).
      const double expected = std::sqrt(reference[n] * reference[n] - lambda * lambda);
      EXPECT_LT(rel(lag.modes[n].frequency, expected), kDiscretisationTol)
          << "Omega_bar " << lambda << " lag mode " << n + 1;
    }
  }
}

TEST(Myklestad, HingedRotatingBladeRigidFlapAtOnePerRevAndElasticModes) {
  for (double lambda : {2.0, 6.0, 12.0}) {
    BladeSection s = unit_section();
    s.ei_lag = 1e4;
    s.gj = 1e4;
    auto blade = uniform_blade(1.0, s);
    blade.root.flap = RootBending::pinned;
    blade.root.flap_spring = 0.0;
    BladeOperatingPoint op;
    op.rotor_speed = lambda;
    BladeModalOptions opt;
    opt.segments = kSegments;
    opt.mode_count = 3;
    const auto modes = solve_myklestad(blade, op, opt);
    ASSERT_EQ(modes.modes.size(), 3u);
    // Rigid flap about a hinge on the shaft: omega = Omega exactly (the lumped tension is consistent).
    EXPECT_LT(rel(modes.modes[0].frequency, lambda), kExactInModelTol) << "Omega_bar " << lambda;
    const auto reference = series_frequencies(lambda, true, 3);  // includes the rigid root mu = lambda
    ASSERT_EQ(reference.size(), 3u);
    EXPECT_LT(rel(reference[0], lambda), 1e-12);
    for (int n = 1; n < 3; ++n)
      EXPECT_LT(rel(modes.modes[n].frequency, reference[n]), kDiscretisationTol)
          << "Omega_bar " << lambda << " hinged mode " << n + 1;
  }
}

TEST(Myklestad, FreeHingeWithoutRotationHasZeroFrequencyMode) {
  BladeSection s = unit_section();
  s.ei_lag = 1e4;
  s.gj = 1e4;
  auto blade = uniform_blade(1.0, s);
  blade.root.flap = RootBending::pinned;
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 3;
  const auto modes = solve_myklestad(blade, BladeOperatingPoint{}, opt);
  ASSERT_EQ(modes.modes.size(), 3u);
  EXPECT_EQ(modes.modes[0].frequency, 0.0);
  EXPECT_EQ(modes.modes[0].dominant, "flap");
  // Rigid rotation about the hinge: w proportional to r; the tip station has w = 1.
  constexpr double kShapeTol = 1e-9;  // null vector of the scaled 5x5 determinant, round-off only
  const auto& m0 = modes.modes[0];
  for (std::size_t i = 0; i < m0.flap.size(); ++i)
    EXPECT_NEAR(m0.flap[i], modes.station_radius[i] / modes.station_radius.back(), kShapeTol);
  // Free-pinned (hinged-free) beam: (beta L)^2 with tan(beta L) = tanh(beta L): 3.926602^2, 7.068583^2.
  EXPECT_LT(rel(modes.modes[1].frequency, 3.926602 * 3.926602), kDiscretisationTol);
  EXPECT_LT(rel(modes.modes[2].frequency, 7.068583 * 7.068583), kDiscretisationTol);
}

TEST(Myklestad, OffsetHingeRigidBladeAgainstExactAndReportEquations) {
  // Very stiff uniform blade hinged in flap and lag at e: rigid-blade results about the hinge,
  // omega_f^2 = Omega^2 (1 + 3e / (2(R - e))), omega_L^2 = Omega^2 3e / (2(R - e)).
  const double radius = 1.0;
  const double e = 0.05;
  const double omega_rotor = 10.0;
  BladeSection s = unit_section();
  s.ei_flap = s.ei_lag = 1e7;  // elastic modes ~ 1e3 Omega: elastic correction ~ 1e-6 relative
  s.gj = 1e4;
  BladeStructure blade;
  blade.table.radius = {e, radius};
  blade.table.sections = {s, s};
  blade.table.tip_radius = radius;
  blade.root.radius = e;
  blade.root.flap = RootBending::pinned;
  blade.root.lag = RootBending::pinned;
  BladeOperatingPoint op;
  op.rotor_speed = omega_rotor;
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 2;
  const auto modes = solve_myklestad(blade, op, opt);
  ASSERT_EQ(modes.modes.size(), 2u);
  EXPECT_EQ(modes.modes[0].dominant, "lag");
  EXPECT_EQ(modes.modes[1].dominant, "flap");
  const double lag = modes.modes[0].frequency;
  const double flap = modes.modes[1].frequency;
  const double ratio = 3.0 * e / (2.0 * (radius - e));
  // Midpoint lumping gives the hinge moment of inertia low by 1/(4 N^2) = 2.5e-5 of itself.
  constexpr double kRigidTol = 1e-4;
  EXPECT_LT(rel(flap, omega_rotor * std::sqrt(1.0 + ratio)), kRigidTol);
  EXPECT_LT(rel(lag, omega_rotor * std::sqrt(ratio)), kRigidTol);
  // Report eqs. 153 and 154 drop e against R in the denominator. Their error relative to the exact
  // rigid result has leading terms (3/4)(e/R)^2 for the flap frequency and (1/2)(e/R) for the lag
  // frequency; the measured difference must be that size (within 10 %: the next-order terms).
  constexpr double kLeadingOrderShare = 0.10;
  const double eq153 = omega_rotor * std::sqrt(1.0 + 1.5 * e / radius);
  const double eq154 = omega_rotor * std::sqrt(1.5 * e / radius);
  const double flap_error = flap / eq153 - 1.0;
  const double lag_error = lag / eq154 - 1.0;
  EXPECT_NEAR(flap_error, 0.75 * (e / radius) * (e / radius), kLeadingOrderShare * 0.75 * (e / radius) * (e / radius));
  EXPECT_NEAR(lag_error, 0.5 * e / radius, kLeadingOrderShare * 0.5 * e / radius);
}

TEST(Myklestad, RigidPitchOnControlSystemSpring) {
  // Torsionally stiff blade on a pitch spring: omega^2 = K_theta / I_total + Omega^2 (propeller moment
  // at theta = 0, y_bar = 0).
  BladeSection s = unit_section();
  s.gj = 1e6;  // elastic twist correction ~ K_theta L / GJ = 2e-6
  s.torsional_inertia = 0.1;
  auto blade = uniform_blade(1.0, s);
  blade.root.pitch_spring = 2.0;
  BladeOperatingPoint op;
  op.rotor_speed = 3.0;
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 3;
  const auto modes = solve_myklestad(blade, op, opt);
  const auto pitch = frequencies_of(modes, "pitch");
  ASSERT_GE(pitch.size(), 1u);
  constexpr double kStiffTorsionTol = 1e-5;  // the GJ correction above, with margin
  const double i_total = s.torsional_inertia * 1.0;
  EXPECT_LT(rel(pitch[0], std::sqrt(2.0 / i_total + 9.0)), kStiffTorsionTol);
}

TEST(Myklestad, OffsetCgRigidBladeCoupledFlapLagPitch) {
  // Very stiff uniform blade hinged in flap and lag at e, on a pitch spring, cg y_bar ahead of the
  // feathering axis, pitched to theta. Rigid coordinates beta (w = x beta), zeta (v = x zeta), phi with
  // x = r - e; from the energies of the blade structural model (docs/THEORY.md) (S = integral m x, I = integral m x^2):
  //   M = [[I, 0, y S c], [0, I, -y S s], [y S c, -y S s, I_f L]],
  //   K = diag(Omega^2 (I + e S), Omega^2 e S, K_theta + Omega^2 I_f L cos 2 theta)
  //       + Omega^2 y S s in the (zeta, phi) places (in-plane centrifugal force of the offset cg)
  //       + Omega^2 y S_r (c, -s) in the (beta, phi), (zeta, phi) places (torque of the radial force at
  //         the cg of the section turned by the slopes), S_r = integral m r.
  // Solved here as a 3x3 generalized symmetric eigenproblem (an independent method).
  const double e = 0.2;
  const double radius = 1.0;
  const double len = radius - e;
  const double y_bar = 0.05;
  const double theta = 60.0 * ff::kDegToRad;
  const double omega_rotor = 10.0;
  const double k_theta = 10.0;
  BladeSection s = unit_section();
  s.ei_flap = s.ei_lag = 1e7;
  s.gj = 1e6;
  s.cg_offset = y_bar;
  BladeStructure blade;
  blade.table.radius = {e, radius};
  blade.table.sections = {s, s};
  blade.table.tip_radius = radius;
  blade.root = {e, RootBending::pinned, RootBending::pinned, 0.0, 0.0, k_theta};
  BladeOperatingPoint op;
  op.rotor_speed = omega_rotor;
  op.collective = theta;
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 3;
  const auto modes = solve_myklestad(blade, op, opt);
  ASSERT_EQ(modes.modes.size(), 3u);

  const double m = s.mass_per_length;
  const double first = m * len * len / 2.0;
  const double second = m * len * len * len / 3.0;
  const double radial_first = m * (radius * radius - e * e) / 2.0;
  const double i_theta = s.torsional_inertia * len;
  const double c = std::cos(theta);
  const double sn = std::sin(theta);
  const double o2 = omega_rotor * omega_rotor;
  Eigen::Matrix3d mass;
  mass << second, 0, y_bar * first * c, 0, second, -y_bar * first * sn, y_bar * first * c, -y_bar * first * sn,
      i_theta;
  Eigen::Matrix3d stiffness;
  const double k_flap_pitch = o2 * y_bar * radial_first * c;
  const double k_lag_pitch = o2 * y_bar * (first - radial_first) * sn;
  stiffness << o2 * (second + e * first), 0, k_flap_pitch, 0, o2 * e * first, k_lag_pitch, k_flap_pitch,
      k_lag_pitch, k_theta + o2 * i_theta * std::cos(2 * theta);
  const ff::SymmetricEigen ges = ff::generalized_symmetric_eigen(stiffness, mass, false);
  // Midpoint lumping: I low by 1/(4 N^2) = 2.5e-5 of itself; elastic corrections ~ 1e-6.
  constexpr double kRigidTol = 1e-4;
  for (int n = 0; n < 3; ++n)
    EXPECT_LT(rel(modes.modes[n].frequency, std::sqrt(ges.values(n))), kRigidTol) << "mode " << n + 1;
}

BladeStructure twisted_blade(double ei_flap, double ei_lag) {
  BladeStructure b;
  BladeSection root = unit_section();
  root.ei_flap = ei_flap;
  root.ei_lag = ei_lag;
  root.gj = 1e3;  // torsion far above the bending modes compared
  BladeSection tip = root;
  tip.twist = -30.0 * ff::kDegToRad;
  tip.mass_per_length = 0.6;
  b.table.radius = {0.1, 1.0};
  b.table.sections = {root, tip};
  b.table.tip_radius = 1.0;
  b.root.radius = 0.1;
  return b;
}

TEST(Myklestad, TwistedBladeAtNinetyDegreesEqualsExchangedStiffnesses) {
  // theta -> 90 deg + theta_T rotates EI_flap into the plane of rotation: the bending stiffness matrix
  // equals that of the blade with EI_flap and EI_lag exchanged at theta_T; the centrifugal terms do not
  // depend on theta (y_bar = 0), so the bending frequencies must agree, rotating or not.
  for (double omega_rotor : {0.0, 3.0}) {
    BladeOperatingPoint at90;
    at90.rotor_speed = omega_rotor;
    at90.collective = 90.0 * ff::kDegToRad;
    BladeOperatingPoint at0;
    at0.rotor_speed = omega_rotor;
    BladeModalOptions opt;
    opt.segments = 60;
    opt.mode_count = 6;
    const auto a = solve_myklestad(twisted_blade(1.0, 6.0), at90, opt);
    const auto b = solve_myklestad(twisted_blade(6.0, 1.0), at0, opt);
    ASSERT_EQ(a.modes.size(), b.modes.size());
    for (std::size_t n = 0; n < a.modes.size(); ++n) {
      EXPECT_NE(a.modes[n].dominant, "pitch");
      EXPECT_LT(rel(a.modes[n].frequency, b.modes[n].frequency), kExactInModelTol) << "mode " << n + 1;
    }
  }
}

TEST(Myklestad, UniformPitchDecouplesIntoPrincipalAxisBending) {
  // Non-rotating, untwisted, at theta = 30 deg: the coupled flap-lag problem separates into bending
  // about the principal axes, so the frequencies are the cantilever closed forms for EI_flap and EI_lag,
  // and the soft mode moves normal to the chord: (v, w) along (-sin theta, cos theta).
  BladeSection s = unit_section();
  s.ei_lag = 10.0;
  s.gj = 1e4;
  const auto blade = uniform_blade(1.0, s);
  BladeOperatingPoint op;
  const double theta = 30.0 * ff::kDegToRad;
  op.collective = theta;
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 5;
  const auto modes = solve_myklestad(blade, op, opt);
  ASSERT_EQ(modes.modes.size(), 5u);
  const double b1 = 1.875104 * 1.875104;
  const double b2 = 4.694091 * 4.694091;
  EXPECT_LT(rel(modes.modes[0].frequency, b1), kDiscretisationTol);                  // flap 1
  EXPECT_LT(rel(modes.modes[1].frequency, b1 * std::sqrt(10.0)), kDiscretisationTol);  // lag 1
  EXPECT_LT(rel(modes.modes[2].frequency, b2), kDiscretisationTol);                  // flap 2
  EXPECT_LT(rel(modes.modes[3].frequency, 7.854757 * 7.854757), kDiscretisationTol);  // flap 3
  EXPECT_LT(rel(modes.modes[4].frequency, b2 * std::sqrt(10.0)), kDiscretisationTol);  // lag 2
  constexpr double kDirectionTol = 1e-8;  // principal directions are exact in the lumped model
  const auto& m0 = modes.modes[0];
  const std::size_t tip = m0.flap.size() - 1;
  EXPECT_NEAR(m0.lag[tip] / m0.flap[tip], -std::tan(theta), kDirectionTol);
  const auto& m1 = modes.modes[1];
  EXPECT_NEAR(m1.flap[tip] / m1.lag[tip], std::tan(theta), kDirectionTol);  // along the chord (cos, sin)
}

TEST(Myklestad, BadModelNamesTheStation) {
  BladeStructure blade;
  BladeSection s = unit_section();
  blade.table.radius = {0.0, 0.5, 1.0};
  BladeSection bad = s;
  bad.ei_lag = 0.0;
  blade.table.sections = {s, s, bad};
  blade.table.tip_radius = 1.0;
  try {
    (void)solve_myklestad(blade, BladeOperatingPoint{}, BladeModalOptions{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("station 2"), std::string::npos) << e.what();
  }
  BladeModalOptions opt;
  opt.segments = 1;
  try {
    (void)solve_myklestad(uniform_blade(1.0, s), BladeOperatingPoint{}, opt);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segments"), std::string::npos) << e.what();
  }
}

// Fuzzing found hangs: the scaling-and-squaring loop of a segment never ended on an infinite series parameter.
TEST(Myklestad, InfiniteOrHugeInputsStopWithAMessageInsteadOfHanging) {
  const BladeSection s = unit_section();
  BladeOperatingPoint fast;
  fast.rotor_speed = 1e300;  // tension overflows to infinity
  EXPECT_THROW((void)solve_myklestad(uniform_blade(1.0, s), fast, BladeModalOptions{}), std::invalid_argument);
  BladeSection soft = s;
  soft.ei_flap = 1e-300;  // EI_flap EI_lag underflows to 0: the compliance is infinite
  soft.ei_lag = 1e-300;
  BladeOperatingPoint spinning;
  spinning.rotor_speed = 10.0;
  EXPECT_THROW((void)solve_myklestad(uniform_blade(1.0, soft), spinning, BladeModalOptions{}), std::invalid_argument);
  try {
    (void)solve_myklestad(uniform_blade(1.0, soft), spinning, BladeModalOptions{});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

TEST(Myklestad, SearchLimitTooLowIsASolverError) {
  BladeModalOptions opt;
  opt.segments = 20;
  opt.mode_count = 2;
  opt.max_frequency = 10.0;  // the second mode is 22 rad/s (flap 2) and the first lag one 11 rad/s
  BladeSection s = unit_section();
  s.ei_lag = 10.0;
  s.gj = 1e4;
  EXPECT_THROW((void)solve_myklestad(uniform_blade(1.0, s), BladeOperatingPoint{}, opt), ff::SolverError);
}

TEST(Myklestad, EqualFlapAndLagStiffnessGivesADoubleRoot) {
  // EI_flap = EI_lag, non-rotating: flap and lag frequencies coincide; the determinant touches zero
  // without a sign change and both modes must still be returned.
  BladeSection s = unit_section();
  s.gj = 1e4;
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 2;
  const auto modes = solve_myklestad(uniform_blade(1.0, s), BladeOperatingPoint{}, opt);
  ASSERT_EQ(modes.modes.size(), 2u);
  const double b1 = 1.875104 * 1.875104;
  EXPECT_LT(rel(modes.modes[0].frequency, b1), kDiscretisationTol);
  EXPECT_LT(rel(modes.modes[1].frequency, b1), kDiscretisationTol);
}

// Twisted (-30 deg) rotating blade, cg 0.04 ahead of the feathering axis (a tenth of a 0.4 chord;
// I_f = 0.01 > m y_bar^2 = 0.0016), soft torsion so that pitch couples with bending, on a pitch spring,
// cantilevered in flap and pinned in-plane with no spring on the shaft (the collective in-plane mode of
// a gimballed rotor, Table I).
BladeStructure gimballed_collective_blade() {
  BladeSection s = unit_section();
  s.ei_lag = 10.0;
  s.gj = 0.1;
  s.cg_offset = 0.04;
  s.chord = 0.4;
  BladeSection tip = s;
  tip.twist = -30.0 * ff::kDegToRad;
  BladeStructure b;
  b.table.radius = {0.0, 1.0};
  b.table.sections = {s, tip};
  b.table.tip_radius = 1.0;
  b.root.lag = RootBending::pinned;
  b.root.lag_spring = 0.0;
  b.root.pitch_spring = 0.05;
  return b;
}

TEST(Myklestad, InPlanePinOnTheShaftGivesTheRigidRotationAboutTheShaft) {
  // A rotation of the whole blade about the shaft (v = alpha r, w = phi = 0) changes no energy, at any
  // collective, twist and cg offset: the lowest mode is exactly zero frequency. Without the cg torque
  // term Omega^2 m r y_bar phi (cos w' - sin v') this rotation has a negative stiffness (a divergent
  // root), and with its sign flipped twice that.
  const auto blade = gimballed_collective_blade();
  for (double collective_deg : {20.0, 50.0}) {
    BladeOperatingPoint op;
    op.rotor_speed = 3.0;
    op.collective = collective_deg * ff::kDegToRad;
    BladeModalOptions opt;
    opt.segments = kSegments;
    opt.mode_count = 2;
    const auto modes = solve_myklestad(blade, op, opt);
    ASSERT_EQ(modes.modes.size(), 2u);
    // A null singular value of B(0) (below 1e-9 of the largest) is reported as exactly 0 rad/s.
    EXPECT_EQ(modes.modes[0].frequency, 0.0) << collective_deg << " deg";
    EXPECT_GT(modes.modes[1].frequency, 0.1 * op.rotor_speed);
    // Shape: in-plane v proportional to r (tip station v = 1), no flap, no pitch.
    constexpr double kShapeTol = 1e-9;  // null vector of the scaled 5x5 matrix, round-off only
    const auto& m0 = modes.modes[0];
    for (std::size_t i = 0; i < m0.lag.size(); ++i) {
      EXPECT_NEAR(m0.lag[i], modes.station_radius[i] / modes.station_radius.back(), kShapeTol);
      EXPECT_NEAR(m0.flap[i], 0.0, kShapeTol);
      EXPECT_NEAR(m0.pitch[i], 0.0, kShapeTol);
    }
  }
}

TEST(Myklestad, TwistedOffsetCgRotatingBladeAgreesWithFiniteElements) {
  // The same continuous model by two independent discretisations: the six lowest elastic modes of the
  // gimballed-collective blade, whose pitch motion couples with both bending planes through the cg
  // torque term (its phi-proportional moment jumps are not exercised by the rigid rotation above).
  // Myklestad with 100 segments is within 1.4e-4 of the converged values on these modes and the 16
  // cubic elements within 2e-5 (measured), so 1e-3 is the discretisation tolerance of this file.
  const auto blade = gimballed_collective_blade();
  for (double collective_deg : {20.0, 50.0}) {
    BladeOperatingPoint op;
    op.rotor_speed = 3.0;
    op.collective = collective_deg * ff::kDegToRad;
    BladeModalOptions opt;
    opt.mode_count = 7;
    opt.segments = kSegments;
    const auto myk = solve_myklestad(blade, op, opt);
    opt.segments = 16;
    const auto fe = solve_rotating_beam_fe(blade, op, opt);
    ASSERT_EQ(myk.modes.size(), 7u);
    ASSERT_EQ(fe.modes.size(), 7u);
    for (std::size_t n = 1; n < 7; ++n) {
      EXPECT_LT(rel(myk.modes[n].frequency, fe.modes[n].frequency), kDiscretisationTol)
          << collective_deg << " deg, mode " << n + 1;
      EXPECT_EQ(myk.modes[n].dominant, fe.modes[n].dominant) << collective_deg << " deg, mode " << n + 1;
    }
  }
}

TEST(Myklestad, PreconedBladeOnAnInPlanePinAtTheShaftRotatesFreely) {
  // Rotation of the whole preconed blade about the shaft costs no energy. The structural model takes the
  // in-plane softening with the tension's cos^2(a_0) (the steady flap load's prestress work), so on an in-plane
  // pin at the shaft v = alpha r is an exact zero-frequency mode; with the softening at full Omega^2 it would
  // be a spurious divergence at -Omega sin(a_0) = -0.157 rad/s here.
  constexpr double kZeroModeTol = 1e-6;  // rad/s, against Omega = 3: round-off of the scaled determinant
  BladeSection s = unit_section();
  s.ei_lag = 10.0;
  s.gj = 1e3;
  auto blade = uniform_blade(1.0, s);
  blade.root.lag = RootBending::pinned;
  BladeOperatingPoint op;
  op.rotor_speed = 3.0;
  op.precone = 3.0 * ff::kDegToRad;
  BladeModalOptions opt;
  opt.segments = kSegments;
  opt.mode_count = 2;
  const auto modes = solve_myklestad(blade, op, opt);
  ASSERT_EQ(modes.modes.size(), 2u);
  EXPECT_EQ(modes.modes[0].dominant, "lag");
  EXPECT_NEAR(modes.modes[0].frequency, 0.0, kZeroModeTol);
  EXPECT_GT(modes.modes[1].frequency, 1.0);
}

TEST(Myklestad, FastRotatingCantileverHasNoSpuriousRigidModes) {
  // A soft cantilevered blade spinning fast (Omega_bar = Omega sqrt(m L^4 / EI) = 40): the tension fields grow
  // like exp(sqrt(T / EI) L), so the nonzero singular values of B(0) fell below 1e-9 of the largest and were
  // reported as zero-frequency modes of a root without any free freedom (the hingeless D270A blade's cyclic set at
  // 298 rpm: three 0 Hz modes before 2.86 Hz). Reference: the finite-element solver (an eigenproblem, no
  // transfer-matrix conditioning) on the same continuous model. Tolerance: this file's discretisation tolerance
  // (100 Myklestad segments, 40 cubic elements; measured below 1e-4 on these modes). Before the fix: 0, 0, 0 and
  // 12.535 against 12.535, 41.09, 100.1, 102.4. Limitation: near Omega_bar = 80 the growth reaches round-off and
  // the determinant is noise (spurious divergent roots); the hingeless blade at 298 rpm is far from it.
  BladeSection s = unit_section();
  s.ei_lag = 3.0;
  s.gj = 1e4;
  const auto blade = uniform_blade(1.0, s);  // cantilevered flap and lag, torsion clamped
  BladeOperatingPoint op;
  op.rotor_speed = 40.0;
  BladeModalOptions opt;
  opt.mode_count = 4;
  opt.segments = kSegments;
  const auto myk = solve_myklestad(blade, op, opt);
  opt.segments = 40;
  const auto fe = solve_rotating_beam_fe(blade, op, opt);
  ASSERT_EQ(myk.modes.size(), 4u);
  ASSERT_EQ(fe.modes.size(), 4u);
  for (std::size_t n = 0; n < 4; ++n) {
    ::testing::Test::RecordProperty("myklestad_over_fe_" + std::to_string(n),
                                    std::to_string(myk.modes[n].frequency / fe.modes[n].frequency));
    EXPECT_GT(fe.modes[n].frequency, 0.1 * op.rotor_speed) << "mode " << n + 1;
    EXPECT_LT(rel(myk.modes[n].frequency, fe.modes[n].frequency), kDiscretisationTol) << "mode " << n + 1;
  }
}

TEST(Myklestad, PropellerMomentDivergenceReportedAsNegativeFrequency) {
  // At theta = 90 deg the propeller moment -Omega^2 I_f phi^2 destabilises pitch on a weak control
  // spring: omega^2 = K_theta / I - Omega^2 < 0, reported as -sqrt(Omega^2 - K_theta / I), before the
  // stable modes (as the finite-element solver does).
  const double inertia = 0.08;
  const double len = 5.0;
  const double k_theta = 30.0;
  const double omega_rotor = 25.0;
  BladeSection s = unit_section();
  s.mass_per_length = 10.0;
  s.ei_flap = s.ei_lag = 1e9;
  s.gj = 1e6 * k_theta * len;  // elastic twist correction ~ K_theta L / (3 GJ) ~ 3e-7
  s.torsional_inertia = inertia;
  auto blade = uniform_blade(len, s);
  blade.root.pitch_spring = k_theta;
  BladeOperatingPoint op;
  op.rotor_speed = omega_rotor;
  op.collective = 90.0 * ff::kDegToRad;
  BladeModalOptions opt;
  opt.segments = 20;
  opt.mode_count = 2;
  const auto modes = solve_myklestad(blade, op, opt);
  ASSERT_EQ(modes.modes.size(), 2u);
  EXPECT_EQ(modes.modes[0].dominant, "pitch");
  const double expected = -std::sqrt(omega_rotor * omega_rotor - k_theta / (inertia * len));
  constexpr double kStiffTorsionTol = 1e-5;  // the GJ correction above, with margin (lumped I_f is exact)
  EXPECT_LT(rel(modes.modes[0].frequency, expected), kStiffTorsionTol);
  EXPECT_GT(modes.modes[1].frequency, 0.0);  // the bending modes, ~1400 rad/s
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
