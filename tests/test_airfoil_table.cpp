// AirfoilTable: bilinear interpolation, alpha wrap-around, Mach clamping, validation; thin-airfoil fallback.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/airfoil_table.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;

namespace {
// Bilinear interpolation reproduces a function of the form a + b x + c y + d x y exactly; only
// floating-point rounding of a few operations on O(1) numbers remains.
constexpr double kRoundoff = 1e-12;

// f(alpha, M) = 0.1 + 0.05 alpha + 0.3 M + 0.01 alpha M: bilinear, so interpolation must be exact.
double bilinear_f(double a, double m) { return 0.1 + 0.05 * a + 0.3 * m + 0.01 * a * m; }

CoefficientGrid grid_of(std::vector<double> alpha, std::vector<double> mach, double scale) {
  CoefficientGrid g{std::move(mach), std::move(alpha), {}};
  for (double a : g.alpha_deg)
    for (double m : g.mach) g.values.push_back(scale * bilinear_f(a, m));
  return g;
}

AirfoilTable test_table() {
  const std::vector<double> alpha = {-180, -20, -5, 0, 3, 10, 90, 180};
  return AirfoilTable("test", grid_of(alpha, {0.0, 0.4, 0.8}, 1.0), grid_of(alpha, {0.0, 0.5}, 2.0),
                      grid_of({-180, 0, 180}, {0.3}, -1.0), "test table", "built-in");
}
}  // namespace

TEST(AirfoilTable, ExactAtGridPoints) {
  const auto t = test_table();
  for (double a : {-180.0, -20.0, -5.0, 0.0, 3.0, 10.0, 90.0})
    for (double m : {0.0, 0.4, 0.8}) {
      const auto c = t.coefficients(a * kDegToRad, m);
      EXPECT_NEAR(c.cl, bilinear_f(a, m), kRoundoff) << a << " " << m;
    }
}

TEST(AirfoilTable, LinearBetweenGridPoints) {
  const auto t = test_table();
  for (double a : {-17.5, -1.25, 2.0, 7.7, 45.0})
    for (double m : {0.1, 0.25, 0.61}) {
      const auto c = t.coefficients(a * kDegToRad, m);
      EXPECT_NEAR(c.cl, bilinear_f(a, m), kRoundoff);
      EXPECT_NEAR(c.cd, 2.0 * bilinear_f(a, std::min(m, 0.5)), kRoundoff);  // CD grid ends at M 0.5
      EXPECT_NEAR(c.cm, -bilinear_f(a, 0.3), kRoundoff);                    // one Mach number
    }
}

TEST(AirfoilTable, MachClampedToTableRange) {
  const auto t = test_table();
  EXPECT_NEAR(t.coefficients(0.1, 1.3).cl, t.coefficients(0.1, 0.8).cl, kRoundoff);
  EXPECT_NEAR(t.coefficients(0.1, -0.2).cl, t.coefficients(0.1, 0.0).cl, kRoundoff);
}

TEST(AirfoilTable, AlphaWrapsAroundPlusMinus180) {
  EXPECT_DOUBLE_EQ(wrap_alpha_deg(180.0), -180.0);
  EXPECT_DOUBLE_EQ(wrap_alpha_deg(-180.0), -180.0);
  EXPECT_NEAR(wrap_alpha_deg(190.0), -170.0, kRoundoff);
  EXPECT_NEAR(wrap_alpha_deg(-190.0), 170.0, kRoundoff);
  EXPECT_NEAR(wrap_alpha_deg(725.0), 5.0, kRoundoff);
  const auto t = test_table();
  // 370 deg is 10 deg; -355 deg is 5 deg.
  EXPECT_NEAR(t.coefficients(370.0 * kDegToRad, 0.4).cl, bilinear_f(10.0, 0.4), kRoundoff);
  EXPECT_NEAR(t.coefficients(-355.0 * kDegToRad, 0.4).cl, bilinear_f(5.0, 0.4), 1e-10);
}

TEST(AirfoilTable, ValidationNamesTheProblem) {
  const std::vector<double> alpha = {-180, 0, 180};
  try {
    (void)AirfoilTable("bad", grid_of({-180, 10, 5, 180}, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0),
                       grid_of(alpha, {0.0}, 1.0), "test", "bad.c81");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.cl.alpha_deg: expected strictly increasing angles of attack, found 5 after 10"),
              std::string::npos)
        << e.what();
  }
  try {
    (void)AirfoilTable("short", grid_of({-180, 0, 100}, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0),
                       grid_of(alpha, {0.0}, 1.0), "test", "short.c81");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found [-180, 100] deg, leaving (100, 180] deg without data"), std::string::npos)
        << e.what();
  }
  CoefficientGrid nan_grid = grid_of(alpha, {0.0, 0.5}, 1.0);
  nan_grid.values[3] = std::nan("");
  EXPECT_THROW((void)AirfoilTable("nan", grid_of(alpha, {0.0}, 1.0), nan_grid, grid_of(alpha, {0.0}, 1.0), "t", "n"),
               InputError);
  CoefficientGrid mach_down = grid_of(alpha, {0.5, 0.3}, 1.0);
  EXPECT_THROW((void)AirfoilTable("m", mach_down, grid_of(alpha, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0), "t", "m"),
               InputError);
  // A partial table is accepted when asked for, and clamps alpha to its last row.
  const AirfoilTable partial("p", grid_of({-180, 0, 100}, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0),
                             grid_of(alpha, {0.0}, 1.0), "test", "p", AlphaCoverage::partial);
  EXPECT_NEAR(partial.coefficients(150.0 * kDegToRad, 0.0).cl, bilinear_f(100.0, 0.0), kRoundoff);
}

namespace {
// Thin-airfoil theory: dCL/dalpha = 2 pi per radian (Glauert 1926); Prandtl-Glauert: divided by
// sqrt(1 - M^2). The fallback is linear in alpha below stall, so the table reproduces it to roundoff.
constexpr double kThinTol = 1e-9;
}  // namespace

TEST(ThinAirfoilTable, LiftSlopeAndPrandtlGlauert) {
  const auto t = thin_airfoil_table();
  EXPECT_NE(t.provenance().find("thin-airfoil fallback"), std::string::npos);
  const double a = 5.0 * kDegToRad;
  EXPECT_NEAR(t.coefficients(a, 0.0).cl, 2.0 * kPi * a, kThinTol);
  EXPECT_NEAR(t.coefficients(a, 0.6).cl, 2.0 * kPi * a / 0.8, kThinTol);  // sqrt(1 - 0.36) = 0.8
  // Limited: above the limit Mach number (0.9) the factor stays at 1/sqrt(1 - 0.81).
  EXPECT_NEAR(t.coefficients(a, 0.97).cl, 2.0 * kPi * a / std::sqrt(1.0 - 0.81), kThinTol);
  EXPECT_NEAR(t.coefficients(-a, 0.0).cl, -2.0 * kPi * a, kThinTol);
  EXPECT_NEAR(t.coefficients(a, 0.3).cd, ThinAirfoilOptions{}.cd0, kThinTol);
  EXPECT_EQ(t.coefficients(a, 0.3).cm, 0.0);
}

TEST(ThinAirfoilTable, FlatPlateBeyondStall) {
  const auto t = thin_airfoil_table();
  // Flat plate: CL = CD90/2 sin 2a = 1 at 45 deg, CD = CD90 = 2 at 90 deg (Hoerner 1965); at grid points.
  EXPECT_NEAR(t.coefficients(45.0 * kDegToRad, 0.5).cl, 1.0, kThinTol);
  EXPECT_NEAR(t.coefficients(90.0 * kDegToRad, 0.5).cd, 2.0, kThinTol);
  // Reverse flow: at 170 deg the plate sees -10 deg from its trailing edge, so CL < 0 (sin 340 deg).
  EXPECT_NEAR(t.coefficients(170.0 * kDegToRad, 0.0).cl, std::sin(340.0 * kDegToRad), kThinTol);
  // Continuous through the stall blend: no step larger than the attached slope over 1 deg.
  double prev = t.coefficients(10.0 * kDegToRad, 0.0).cl;
  for (double a = 10.25; a <= 30.0; a += 0.25) {
    const double c = t.coefficients(a * kDegToRad, 0.0).cl;
    EXPECT_LT(std::abs(c - prev), 2.0 * kPi * 0.25 * kDegToRad * 1.001) << a;
    prev = c;
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
