// Goland's uniform cantilever wing: strip-theory flutter (k-method and p-k) and cantilever divergence.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "analysis/flutter/divergence.hpp"
#include "analysis/flutter/k_method.hpp"
#include "analysis/flutter/pk_method.hpp"
#include "core/units.hpp"
#include "flutter_test_models.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;
using fftest::UniformWing;

// Goland (1945), "The flutter of a uniform cantilever wing", J. Appl. Mech. 12, and Goland & Luke (1948): the
// exact solution with Theodorsen strip aerodynamics gives V_F = 137.2 m/s, omega_F = 70.7 rad/s at sea level
// (rho = 1.225 kg/m^3) for span 6.096 m, chord 1.8288 m, elastic axis 33 % and mass centre 43 % chord,
// m = 35.71 kg/m, I_alpha = 8.64 kg m (about the elastic axis), EI = 9.77e6 N m^2, GJ = 0.987e6 N m^2. These
// are the values used as the benchmark in the Goland-wing literature (found with the search tool quoted
// with this source in public aeroelastic code).
constexpr double kGolandFlutterSpeed = 137.2;
constexpr double kGolandFlutterFrequency = 70.7;
// Finite-element strip-theory results in the literature scatter by about 1-2 % around the exact values
// (discretisation, interpretation of I_alpha); our 10-element model is converged to 0.2 % in torsion.
constexpr double kGolandTol = 0.02;
// k-method against p-k: same equation at g = 0, each interpolated linearly on its own grid (k ratio 1.05,
// V step 4 m/s); the grid error measured by halving both steps is below 0.05 %.
constexpr double kMethodAgreementTol = 5e-3;
constexpr double kRho = 1.225;

std::vector<double> log_sweep(double from, double to, int n) {
  std::vector<double> k;
  for (int i = 0; i < n; ++i) k.push_back(from * std::pow(to / from, i / double(n - 1)));
  return k;
}

// Names the in-vacuo modes "bending N" / "torsion N" by the larger share of their kinetic energy.
std::vector<std::string> in_vacuo_names(const FlutterModel& m) {
  std::vector<std::string> names;
  int nb = 0, nt = 0;
  for (Eigen::Index j = 0; j < m.size(); ++j) {
    const Eigen::VectorXd phi = m.in_vacuo_modes().col(j);
    double torsion = 0.0;
    for (Eigen::Index i = 2; i < m.size(); i += 3)
      for (Eigen::Index l = 2; l < m.size(); l += 3) torsion += phi(i) * m.mass()(i, l) * phi(l);
    names.push_back(torsion > 0.5 ? "torsion " + std::to_string(++nt) : "bending " + std::to_string(++nb));
  }
  return names;
}

TEST(FlutterGoland, UncoupledFrequenciesOfTheBeamModel) {
  // Mass centre on the elastic axis: the first bending and torsion frequencies have closed forms
  // (Euler-Bernoulli cantilever 1.8751^2 sqrt(EI / m L^4); torsion rod (pi / 2L) sqrt(GJ / I)).
  UniformWing w;
  w.mass_centre_chord = w.elastic_axis_chord;
  const auto m = fftest::uniform_wing_model(w);
  const double wb = std::pow(1.875104069, 2) * std::sqrt(w.ei / (w.mass_per_length * std::pow(w.span, 4)));
  const double wt = ff::kPi / (2.0 * w.span) * std::sqrt(w.gj / w.inertia_per_length);
  // Linear torsion elements: relative error (pi/2)^2 / (12 N^2) = 0.2 % for N = 10; cubic bending is far better.
  constexpr double kFeTol = 3e-3;
  EXPECT_NEAR(m.in_vacuo_frequencies()(0), wb, kFeTol * wb);
  EXPECT_NEAR(m.in_vacuo_frequencies()(1), wt, kFeTol * wt);
}

TEST(FlutterGoland, KMethodFlutterSpeedAndFrequency) {
  const auto model = fftest::uniform_wing_model(UniformWing{});
  KMethodOptions o;
  o.density = kRho;
  o.reduced_frequencies = log_sweep(1.5, 0.1, 60);
  o.mode_names = in_vacuo_names(model);
  ASSERT_EQ(o.mode_names[0], "bending 1");
  ASSERT_EQ(o.mode_names[1], "torsion 1");
  const auto r = solve_k_method(model, o);  // the full 30-coordinate model, as the report solves its 74
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  ASSERT_GE(r.flutter, 0);
  const auto& f = r.crossings[r.flutter];
  EXPECT_NEAR(f.velocity, kGolandFlutterSpeed, kGolandTol * kGolandFlutterSpeed);
  EXPECT_NEAR(f.frequency, kGolandFlutterFrequency, kGolandTol * kGolandFlutterFrequency);
  EXPECT_EQ(f.name, "torsion 1");  // the classical bending-torsion flutter on the torsion branch
}

TEST(FlutterGoland, PkAgreesWithKMethod) {
  const auto model = fftest::uniform_wing_model(UniformWing{});
  KMethodOptions ko;
  ko.density = kRho;
  ko.reduced_frequencies = log_sweep(1.5, 0.1, 56);  // ratio 1.05
  ko.modal_basis = 6;
  const auto rk = solve_k_method(model, ko);
  PkOptions po;
  po.density = kRho;
  for (int i = 1; i <= 50; ++i) po.velocities.push_back(4.0 * i);
  po.modal_basis = 6;
  po.mode_count = 2;
  po.mode_names = in_vacuo_names(model);
  const auto rp = solve_pk_method(model, po);
  ASSERT_EQ(rp.summary.status, ff::Status::ok) << rp.summary.message;
  ASSERT_GE(rk.flutter, 0);
  ASSERT_GE(rp.flutter, 0);
  const auto& fk = rk.crossings[rk.flutter];
  const auto& fp = rp.crossings[rp.flutter];
  EXPECT_NEAR(fp.velocity, fk.velocity, kMethodAgreementTol * fk.velocity);
  EXPECT_NEAR(fp.frequency, fk.frequency, kMethodAgreementTol * fk.frequency);
  EXPECT_NEAR(fp.velocity, kGolandFlutterSpeed, kGolandTol * kGolandFlutterSpeed);
  EXPECT_NEAR(fp.frequency, kGolandFlutterFrequency, kGolandTol * kGolandFlutterFrequency);
  EXPECT_EQ(fp.name, "torsion 1");
}

// Every root of the 6-mode Goland wing through and beyond flutter (to 1.5 x V_F): the later iterates followed by
// Newton's method give the roots of MAC matching at every iterate, to round-off, in as many iterations.
TEST(FlutterGoland, PkNewtonFollowPicksTheRootsOfMacAtEveryIterate) {
  const auto model = fftest::uniform_wing_model(UniformWing{});
  PkOptions po;
  po.density = kRho;
  for (int i = 1; i <= 50; ++i) po.velocities.push_back(4.0 * i);
  po.modal_basis = 6;
  po.mode_names = in_vacuo_names(model);
  const auto follow = solve_pk_method(model, po);
  po.follow_by_newton = false;
  const auto every = solve_pk_method(model, po);
  EXPECT_EQ(follow.summary.counters.iterations, every.summary.counters.iterations);
  EXPECT_LE(fftest::largest_root_difference(follow, every), 1e-10);  // round-off
}

TEST(FlutterGoland, CantileverDivergenceClosedForm) {
  UniformWing w;
  w.elements = 20;
  w.lift_curve_slope = 5.5;  // exercises the per-strip slope
  const auto model = fftest::uniform_wing_model(w);
  const auto r = solve_divergence(model, kRho);
  ASSERT_TRUE(r.found) << r.summary.message;
  // Uniform unswept cantilever: q_D = (pi/2)^2 GJ / (e c a l^2), e = b (1/2 + a) from the quarter chord.
  const double b = 0.5 * w.chord;
  const double e = b * (0.5 + (2.0 * w.elastic_axis_chord - 1.0));
  const double q_d = std::pow(ff::kPi / 2.0, 2) * w.gj / (e * w.chord * w.lift_curve_slope * w.span * w.span);
  // Linear torsion elements: eigenvalue error (pi/2)^2 / (12 N^2) = 0.05 % for N = 20 (measured 0.2 % at N = 10).
  constexpr double kFeTol = 1e-3;
  EXPECT_NEAR(r.dynamic_pressure, q_d, kFeTol * q_d);
  EXPECT_GT(r.dynamic_pressure, q_d);  // a displacement-based FE model is too stiff
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
