// Flutter and divergence of the classical 2-DOF typical section: k-method, p-k, flutter determinant, closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>

#include <fmt/format.h>

#include "aero/theodorsen.hpp"
#include "analysis/flutter/divergence.hpp"
#include "analysis/flutter/k_method.hpp"
#include "analysis/flutter/pk_method.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "flutter_test_models.hpp"
#include "io/flutter_output.hpp"
#include "core/decompositions.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;
using ff::io::divergence_json;
using ff::io::flutter_crossings_json;
using ff::io::flutter_summary_table;
using fftest::TypicalSection;

// Hodges & Pierce, "Introduction to Structural Dynamics and Aeroelasticity" (2nd ed., 2011), sec. 5.5
// (p-k example, Figs. 5.19-5.20; mu = 20, a = -1/5, e = -1/10, r^2 = 6/25, sigma = 2/5): flutter at
// V / (b omega_theta) about 2.17. The value is the one quoted in the task brief; the search tool did not
// return the book's page, so it is checked at the 1 % the brief asks for, and the tight checks below use the
// flutter determinant solved independently.
constexpr double kHodgesPierceFlutterSpeed = 2.17;
constexpr double kPublishedTol = 0.01;
// k-method and p-k against the determinant: each interpolates g linearly between sweep points (k ratio
// 1.01, V step 0.005); g is smooth there, so the interpolation error is far below 1e-3.
constexpr double kMethodTol = 1e-3;
// Divergence: one 2x2 real eigenproblem against the closed form; round-off only.
constexpr double kClosedFormTol = 1e-10;

std::vector<double> log_sweep(double from, double to, int n) {
  std::vector<double> k;
  for (int i = 0; i < n; ++i) k.push_back(from * std::pow(to / from, i / double(n - 1)));
  return k;
}

// The flutter determinant of the typical section in Theodorsen's form (lift up, h down), quadratic in
// X = (omega_alpha / omega)^2 (1 + i g); roots sorted by Re X. Independent of the library's Smilg-Wasserman path.
std::array<std::complex<double>, 2> determinant_roots(const TypicalSection& s, double k) {
  const std::complex<double> i(0.0, 1.0);
  const auto c = ff::aero::theodorsen(k);
  const double a = s.a, mu = s.mu, xa = s.e - s.a;
  const std::complex<double> lh = -1.0 + 2.0 * i * c / k;
  const std::complex<double> la = a + i / k + 2.0 * c / (k * k) + 2.0 * i * c * (0.5 - a) / k;
  const std::complex<double> mh = -a + 2.0 * i * (a + 0.5) * c / k;
  const std::complex<double> ma =
      (0.125 + a * a) - i * (0.5 - a) / k + 2.0 * (a + 0.5) * c / (k * k) + 2.0 * i * (a + 0.5) * (0.5 - a) * c / k;
  const std::complex<double> p = -mu + lh, q = -mu * s.r2 - ma, r = -mu * xa + la, t = -mu * xa - mh;
  const std::complex<double> qa = mu * mu * s.sigma * s.sigma * s.r2;
  const std::complex<double> qb = mu * (s.sigma * s.sigma * q + s.r2 * p);
  const std::complex<double> qc = p * q - r * t;
  const std::complex<double> d = std::sqrt(qb * qb - 4.0 * qa * qc);
  std::array<std::complex<double>, 2> x{(-qb + d) / (2.0 * qa), (-qb - d) / (2.0 * qa)};
  if (x[0].real() > x[1].real()) std::swap(x[0], x[1]);
  return x;
}

struct DeterminantFlutter {
  double speed, frequency;  // V / (b w_alpha), w / w_alpha
};

DeterminantFlutter determinant_flutter(const TypicalSection& s) {
  auto g = [&](double k, int j) {
    const auto x = determinant_roots(s, k)[j];
    return x.imag() / x.real();
  };
  const auto ks = log_sweep(2.0, 0.02, 300);
  for (int j = 0; j < 2; ++j)
    for (std::size_t n = 0; n + 1 < ks.size(); ++n) {
      double hi = ks[n], lo = ks[n + 1];
      if (!(g(hi, j) < 0.0 && g(lo, j) >= 0.0)) continue;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (hi + lo);
        (g(mid, j) < 0.0 ? hi : lo) = mid;
      }
      const auto x = determinant_roots(s, 0.5 * (hi + lo))[j];
      const double w = 1.0 / std::sqrt(x.real());
      return {w / (0.5 * (hi + lo)), w};
    }
  return {0.0, 0.0};
}

TEST(FlutterTypicalSection, KMethodMatchesDeterminantAndPublishedSpeed) {
  const TypicalSection s;
  const auto model = fftest::typical_section_model(s);
  KMethodOptions o;
  o.density = s.rho;
  o.reduced_frequencies = log_sweep(2.0, 0.02, 464);  // ratio 1.01
  const auto r = solve_k_method(model, o);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  ASSERT_GE(r.flutter, 0);
  const auto& f = r.crossings[r.flutter];
  const auto ref = determinant_flutter(s);
  ASSERT_GT(ref.speed, 0.0);
  EXPECT_NEAR(f.velocity / (s.b * s.omega_alpha), ref.speed, kMethodTol * ref.speed);
  EXPECT_NEAR(f.frequency / s.omega_alpha, ref.frequency, kMethodTol * ref.frequency);
  EXPECT_NEAR(f.velocity / (s.b * s.omega_alpha), kHodgesPierceFlutterSpeed, kPublishedTol * kHodgesPierceFlutterSpeed);
  // Classical result: the pitch-dominated branch flutters.
  EXPECT_EQ(f.name, "pitch");
  EXPECT_TRUE(f.onset);
  EXPECT_EQ(r.summary.counters.iterations, 464);
}

// A coordinate 1e5 times stiffer than the pitch mode (no mass or stiffness coupling, no aerodynamics), as stiff
// joints and short stiff elements give a full finite-element model, leaves the k-method's roots of the other
// two unchanged: E(k) is block-diagonal, so the typical section's roots, crossings and names must come out as
// without it (round-off only). The plunge root's |mu| = omega^2 is 6e-11 of the stiff one's; a rigid-body
// test on |mu| relative to the largest took it for a rigid root and dropped it (the uniform-wing example with
// every retained coordinate reported its flutter at 1032 m/s instead of 138 m/s).
TEST(FlutterTypicalSection, KMethodKeepsTheLowRootsBesideAVeryStiffCoordinate) {
  const TypicalSection s;
  const auto two = fftest::typical_section_model(s);
  ff::analysis::FlutterModelData d;
  d.mass = Eigen::Matrix3d::Zero();
  d.mass.topLeftCorner(2, 2) = two.mass();
  d.mass(2, 2) = 1.0;
  d.stiffness = Eigen::Matrix3d::Zero();
  d.stiffness.topLeftCorner(2, 2) = two.stiffness();
  d.stiffness(2, 2) = std::pow(1e5 * s.omega_alpha, 2);
  d.strips = two.strips();
  d.strips[0].motion = Eigen::MatrixXd::Zero(2, 3);
  d.strips[0].motion.leftCols(2) = Eigen::Matrix2d::Identity();
  d.reference_semichord = s.b;
  d.dof_labels = {"plunge", "pitch", "stiff"};
  const ff::analysis::FlutterModel three(std::move(d));
  EXPECT_EQ(three.rigid_mode_count(), 0);
  KMethodOptions o;
  o.density = s.rho;
  o.reduced_frequencies = log_sweep(2.0, 0.02, 464);
  const auto r2 = solve_k_method(two, o);
  const auto r3 = solve_k_method(three, o);
  ASSERT_EQ(r3.summary.status, ff::Status::ok) << r3.summary.message;
  ASSERT_GE(r2.flutter, 0);
  ASSERT_GE(r3.flutter, 0);
  const auto &f2 = r2.crossings[r2.flutter], &f3 = r3.crossings[r3.flutter];
  EXPECT_EQ(f3.name, "pitch");
  EXPECT_NEAR(f3.velocity, f2.velocity, 1e-9 * f2.velocity);
  EXPECT_NEAR(f3.frequency, f2.frequency, 1e-9 * f2.frequency);
  for (const auto& m2 : r2.modes) {  // the plunge and pitch roots at every k
    const auto it = std::find_if(r3.modes.begin(), r3.modes.end(), [&](const auto& m) { return m.name == m2.name; });
    ASSERT_NE(it, r3.modes.end()) << m2.name;
    ASSERT_EQ(it->points.size(), m2.points.size());
    for (std::size_t i = 0; i < m2.points.size(); ++i) {
      ASSERT_TRUE(it->points[i].valid) << m2.name << " at k = " << m2.points[i].k;
      EXPECT_NEAR(it->points[i].frequency, m2.points[i].frequency, 1e-9 * m2.points[i].frequency) << m2.name;
      EXPECT_NEAR(it->points[i].damping, m2.points[i].damping, 1e-9) << m2.name;
    }
  }
}

TEST(FlutterTypicalSection, PkAgreesWithKMethod) {
  const TypicalSection s;
  const auto model = fftest::typical_section_model(s);
  PkOptions o;
  o.density = s.rho;
  for (int i = 1; i <= 600; ++i) o.velocities.push_back(0.005 * i);
  const auto r = solve_pk_method(model, o);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  ASSERT_GE(r.flutter, 0);
  const auto& f = r.crossings[r.flutter];
  const auto ref = determinant_flutter(s);
  // At g = 0 the p-k root is exactly the k-method root (p = i omega), so both meet the determinant.
  EXPECT_NEAR(f.velocity / (s.b * s.omega_alpha), ref.speed, kMethodTol * ref.speed);
  EXPECT_NEAR(f.frequency / s.omega_alpha, ref.frequency, kMethodTol * ref.frequency);
  EXPECT_NEAR(f.velocity / (s.b * s.omega_alpha), kHodgesPierceFlutterSpeed, kPublishedTol * kHodgesPierceFlutterSpeed);
  EXPECT_EQ(f.name, "pitch");
  // Below flutter both roots are damped (true damping negative at V = 1).
  for (const auto& m : r.modes) EXPECT_LT(m.points[199].damping, 0.0) << m.name;
  // At V -> 0 (k -> infinity) only the apparent mass remains: K x = w^2 (M + pi rho b^2 [[1, -ab], [-ab,
  // b^2 (1/8 + a^2)]]) x (Theodorsen's non-circulatory terms). At V = 0.005 (k near 80) the circulatory
  // terms shift the real parts by O(1/k^2), below kLowSpeedTol.
  constexpr double kLowSpeedTol = 1e-3;
  Eigen::Matrix2d added;
  added << 1.0, -s.a * s.b, -s.a * s.b, s.b * s.b * (0.125 + s.a * s.a);
  added *= ff::kPi * s.rho * s.b * s.b;
  const ff::SymmetricEigen still = ff::generalized_symmetric_eigen(model.stiffness(), model.mass() + added, false);
  for (int m = 0; m < 2; ++m) {
    const double w0 = std::sqrt(still.values(m));
    EXPECT_NEAR(r.modes[m].points[0].frequency, w0, kLowSpeedTol * w0) << m;
  }
}

TEST(FlutterTypicalSection, DivergenceClosedForm) {
  TypicalSection s;
  s.b = 0.6;
  s.rho = 1.225;
  const auto model = fftest::typical_section_model(s);
  const auto r = solve_divergence(model, s.rho);
  ASSERT_TRUE(r.found) << r.summary.message;
  // K_alpha = q c (2 pi) b (1/2 + a): q_D = K_alpha / (4 pi b^2 (1/2 + a)) per unit span. (The brief's
  // K_alpha / (2 pi b^2 (1/2 + a)) drops the chord c = 2b: the lift per unit span is q 2b 2pi alpha.)
  const double k_alpha = model.stiffness()(1, 1);
  const double q_d = k_alpha / (4.0 * ff::kPi * s.b * s.b * (0.5 + s.a));
  EXPECT_NEAR(r.dynamic_pressure, q_d, kClosedFormTol * q_d);
  EXPECT_NEAR(r.velocity, std::sqrt(2.0 * q_d / s.rho), kClosedFormTol * r.velocity);
  // The divergence shape: the lift q c 2pi alpha (up) deflects the plunge spring, h = -q_D 2b 2pi alpha / K_h.
  const double h_per_alpha = -q_d * 2.0 * s.b * 2.0 * ff::kPi / model.stiffness()(0, 0);
  EXPECT_NEAR(r.shape(0) / r.shape(1), h_per_alpha, kClosedFormTol * std::abs(h_per_alpha));
  // Axis at the quarter chord: no divergence.
  s.a = -0.5;
  const auto none = solve_divergence(fftest::typical_section_model(s), s.rho);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.summary.status, ff::Status::ok);
}

TEST(FlutterTypicalSection, SummaryCsvAndJsonInCaseUnits) {
  const TypicalSection s;
  const auto model = fftest::typical_section_model(s);
  KMethodOptions o;
  o.density = s.rho;
  o.reduced_frequencies = log_sweep(1.0, 0.1, 50);
  const auto r = solve_k_method(model, o);
  const auto* ft = ff::find_unit_system("ft-lbf-s");
  ASSERT_NE(ft, nullptr);
  const std::string csv = flutter_summary_table(r).to_string(*ft);
  EXPECT_NE(csv.find("mode [-],name,k [-],1/k [-],velocity [ft/s],damping g [-],frequency [Hz],lambda real [s^2],lambda imag [s^2]"),
            std::string::npos)
      << csv.substr(0, 200);
  const auto& p = r.modes[0].points[0];
  // The first data row is mode 1 at the first k; its velocity is written in ft/s.
  const std::string row = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n') - 1);
  EXPECT_NE(row.find(fmt::format("{:.10g}", p.velocity / ff::kMetresPerInch / 12.0)), std::string::npos) << row;
  const auto j = flutter_crossings_json(r, *ft);
  EXPECT_EQ(j["method"], "k");
  EXPECT_EQ(j["units"]["velocity"], "ft/s");
  ASSERT_FALSE(j["flutter"].is_null());
  EXPECT_NEAR(j["flutter"]["velocity"].get<double>(), r.crossings[r.flutter].velocity / 0.3048, 1e-9);
  const auto d = divergence_json(solve_divergence(model, s.rho), *ft);
  EXPECT_EQ(d["found"], true);
}

TEST(FlutterTypicalSection, BadOptionsAndModelsAreReported) {
  const TypicalSection s;
  const auto model = fftest::typical_section_model(s);
  KMethodOptions o;
  o.density = 1.0;
  o.reduced_frequencies = {0.5, 0.0};
  try {
    (void)solve_k_method(model, o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reduced frequencies must be finite and > 0, found 0"), std::string::npos) << e.what();
  }
  PkOptions p;
  p.density = 1.0;
  p.velocities = {2.0, 1.0};
  EXPECT_THROW((void)solve_pk_method(model, p), std::invalid_argument);

  FlutterModelData d;
  d.mass = model.mass();
  d.stiffness = model.stiffness();
  d.reference_semichord = 1.0;
  AeroStrip st = model.strips()[0];
  st.section.semichord = 0.0;
  d.strips = {st};
  try {
    (void)FlutterModel(d);
    FAIL() << "no throw";
  } catch (const ff::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flutter_model.strips[0].semichord: expected a length > 0, found 0"), std::string::npos)
        << e.what();
  }
  d.strips.clear();
  d.mass(0, 0) = -1.0;
  try {
    (void)FlutterModel(d);
    FAIL() << "no throw";
  } catch (const ff::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flutter_model.mass: expected a positive definite matrix"), std::string::npos) << e.what();
  }
  d.mass = model.mass();
  d.stiffness(1, 1) = -1.0;
  try {
    (void)FlutterModel(d);
    FAIL() << "no throw";
  } catch (const ff::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flutter_model.stiffness: expected a positive semidefinite matrix"), std::string::npos)
        << e.what();
  }
}

}  // namespace

namespace {

using namespace ff::analysis;

TEST(FlutterTypicalSection, StructuralDampingShiftsTheCrossing) {
  // With K~ = (1 + i g_s) K the eigenvalue at each k is lambda_0 / (1 + i g_s), lambda_0 the undamped one, so
  // the damped model's g = 0 crossing is exactly the undamped model's g = g_s crossing (same k, same omega).
  // Only the linear interpolation between sweep points differs (k ratio 1.01): 1e-3.
  constexpr double kInterpolationTol = 1e-3;
  const fftest::TypicalSection s;
  const auto undamped = fftest::typical_section_model(s);
  FlutterModelData d;
  d.mass = undamped.mass();
  d.stiffness = undamped.stiffness();
  d.strips = undamped.strips();
  d.reference_semichord = s.b;
  d.dof_labels = undamped.dof_labels();
  d.structural_damping = 0.03;
  const FlutterModel damped(d);
  KMethodOptions o;
  o.density = s.rho;
  for (int i = 0; i < 464; ++i) o.reduced_frequencies.push_back(2.0 * std::pow(0.01, i / 463.0));
  const auto rd = solve_k_method(damped, o);
  o.damping_threshold = 0.03;
  const auto ru = solve_k_method(undamped, o);
  ASSERT_GE(rd.flutter, 0);
  ASSERT_GE(ru.flutter, 0);
  EXPECT_NEAR(rd.crossings[rd.flutter].velocity, ru.crossings[ru.flutter].velocity, kInterpolationTol * ru.crossings[ru.flutter].velocity);
  EXPECT_NEAR(rd.crossings[rd.flutter].frequency, ru.crossings[ru.flutter].frequency, kInterpolationTol * ru.crossings[ru.flutter].frequency);
  // Structural damping delays this flutter.
  o.damping_threshold = 0.0;
  const auto r0 = solve_k_method(undamped, o);
  ASSERT_GE(r0.flutter, 0);
  EXPECT_GT(rd.crossings[rd.flutter].velocity, r0.crossings[r0.flutter].velocity);
  // The same g on every in-vacuo mode is the global g: M Phi diag(g w^2) Phi^T M = g K (Phi^T M Phi = I).
  d.structural_damping = 0.0;
  d.modal_damping = {0.03, 0.03};
  const FlutterModel modal(d);
  constexpr double kRoundOffTol = 1e-12;
  EXPECT_NEAR((modal.complex_stiffness() - damped.complex_stiffness()).norm(), 0.0, kRoundOffTol * damped.stiffness().norm());
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
