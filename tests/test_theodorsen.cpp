// Theodorsen's function against its published table and limits; strip coefficients against Theodorsen's forces.
#include "aero/theodorsen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>

#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using ff::kPi;
using ff::aero::strip_force_matrix;
using ff::aero::strip_steady_matrix;
using ff::aero::StripSection;
using ff::aero::theodorsen;

// The table gives 4 decimals: rounding contributes up to 5e-5, so 1e-4 (the brief's tolerance) is the
// strictest test the printed digits allow.
constexpr double kTableTol = 1e-4;
// Identities of the closed forms; only round-off of the Bessel functions and of 2x2 algebra remains.
constexpr double kRoundOffTol = 1e-12;

struct TableRow {
  double k, f, g;
};

// F(k) and G(k) as tabulated by Theodorsen (NACA Report 496, 1935) and reprinted in Bisplinghoff, Ashley &
// Halfman, "Aeroelasticity" (1955), Table 5-1 (4 decimals).
constexpr TableRow kTable[] = {
    {10.0, 0.5006, -0.0124}, {6.0, 0.5017, -0.0206}, {4.0, 0.5037, -0.0305}, {3.0, 0.5063, -0.0400},
    {2.0, 0.5129, -0.0577},  {1.2, 0.5300, -0.0877}, {1.0, 0.5394, -0.1003}, {0.8, 0.5541, -0.1165},
    {0.66, 0.5699, -0.1308}, {0.6, 0.5788, -0.1378}, {0.5, 0.5979, -0.1507}, {0.4, 0.6250, -0.1650},
    {0.34, 0.6469, -0.1738}, {0.3, 0.6650, -0.1793}, {0.2, 0.7276, -0.1886}, {0.16, 0.7628, -0.1876},
    {0.12, 0.8063, -0.1801}, {0.1, 0.8319, -0.1723}, {0.08, 0.8604, -0.1604}, {0.06, 0.8920, -0.1426},
    {0.04, 0.9267, -0.1160},
};

TEST(Theodorsen, MatchesPublishedTable) {
  for (const auto& row : kTable) {
    const auto c = theodorsen(row.k);
    EXPECT_NEAR(c.real(), row.f, kTableTol) << "F at k = " << row.k;
    EXPECT_NEAR(c.imag(), row.g, kTableTol) << "G at k = " << row.k;
  }
}

TEST(Theodorsen, Limits) {
  EXPECT_EQ(theodorsen(0.0), std::complex<double>(1.0, 0.0));
  // C -> 1 - O(k ln k): at k = 1e-6 the deficiency is of order 1e-5.
  EXPECT_NEAR(std::abs(theodorsen(1e-6) - 1.0), 0.0, 1e-4);
  // Large k: C = 1/2 - i/(8k) + O(1/k^2) (expansion of the Hankel functions); at k = 1e3 the O(1/k^2) is 1e-6.
  for (double k : {1e3, 1e5, 1e8}) {
    const auto c = theodorsen(k);
    EXPECT_NEAR(c.real(), 0.5, 1e-6) << k;
    EXPECT_NEAR(c.imag() * 8.0 * k, -1.0, 1e-3) << k;
  }
  EXPECT_THROW((void)theodorsen(-0.1), std::invalid_argument);
  EXPECT_THROW((void)theodorsen(std::nan("")), std::invalid_argument);
}

// Theodorsen's lift (up) and moment (nose up about the axis at a) for harmonic h (down) and alpha, divided by
// pi rho b^3 omega^2 and pi rho b^4 omega^2, written from his time-domain form (Theodorsen 1935, eqs. for P
// and M_alpha without flap):
//   L = pi rho b^2 (h'' + V alpha' - b a alpha'') + 2 pi rho V b C (h' + V alpha + b (1/2 - a) alpha'),
//   M = pi rho b^2 (b a h'' - V b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'') + 2 pi rho V b^2 (a + 1/2) C (...).
// This is an independent path to the Smilg-Wasserman coefficients transferred to the elastic axis.
TEST(Theodorsen, StripMatrixEqualsTheodorsenForces) {
  const std::complex<double> i(0.0, 1.0);
  for (double a : {-0.5, -0.2, 0.0, 0.3}) {
    for (double k : {0.05, 0.3, 1.0, 4.0}) {
      const auto c = theodorsen(k);
      const std::complex<double> lh = -1.0 + 2.0 * i * c / k;  // L_up / (pi rho b^3 w^2) per h/b
      const std::complex<double> la = a + i / k + 2.0 * c / (k * k) + 2.0 * i * c * (0.5 - a) / k;
      const std::complex<double> mh = -a + 2.0 * i * (a + 0.5) * c / k;
      const std::complex<double> ma = (0.125 + a * a) - i * (0.5 - a) / k + 2.0 * (a + 0.5) * c / (k * k) +
                                      2.0 * i * (a + 0.5) * (0.5 - a) * c / k;
      StripSection s;
      s.semichord = 0.7;
      s.width = 1.3;
      s.elastic_axis = a;
      const double b = s.semichord;
      // {L_down; M} = rho V^2 R {h; alpha}; rho V^2 k^2 = rho w^2 b^2, so divide by pi dY k^2.
      const Eigen::Matrix2cd r = strip_force_matrix(s, k) / (kPi * s.width * k * k);
      EXPECT_NEAR(std::abs(r(0, 0) - (-lh)), 0.0, kRoundOffTol * std::abs(lh)) << a << " " << k;
      EXPECT_NEAR(std::abs(r(0, 1) - (-la) * b), 0.0, kRoundOffTol * std::abs(la) * b) << a << " " << k;
      EXPECT_NEAR(std::abs(r(1, 0) - mh * b), 0.0, kRoundOffTol * std::abs(mh) * b + 1e-15) << a << " " << k;
      EXPECT_NEAR(std::abs(r(1, 1) - ma * b * b), 0.0, kRoundOffTol * std::abs(ma) * b * b) << a << " " << k;
    }
  }
}

TEST(Theodorsen, SteadyLimitOfPitchedStrip) {
  StripSection s;
  s.semichord = 0.45;
  s.width = 0.8;
  s.elastic_axis = -0.1;
  s.sweep = 25.0 * ff::kDegToRad;
  s.lift_curve_slope = 5.7;
  const double rho = 1.1, v = 60.0, alpha = 0.02, q = 0.5 * rho * v * v;
  // Strip theory: lift (up) = q c a_slope alpha dY cos(Lambda) at the quarter chord.
  const double lift_up = q * 2.0 * s.semichord * s.lift_curve_slope * alpha * s.width * std::cos(s.sweep);
  const double moment = lift_up * s.semichord * (0.5 + s.elastic_axis);
  const Eigen::Vector2d f = q * strip_steady_matrix(s) * Eigen::Vector2d(0.0, alpha);
  EXPECT_NEAR(f(0), -lift_up, kRoundOffTol * lift_up);
  EXPECT_NEAR(f(1), moment, kRoundOffTol * moment);
  // Plunge displacement alone makes no steady force.
  EXPECT_EQ((strip_steady_matrix(s) * Eigen::Vector2d(1.0, 0.0)).norm(), 0.0);
  // The oscillatory matrix at k = 0 is the steady one: rho V^2 R(0) = q S.
  const Eigen::Matrix2cd r0 = strip_force_matrix(s, 0.0);
  EXPECT_NEAR((2.0 * r0.real() - strip_steady_matrix(s)).norm(), 0.0, kRoundOffTol * strip_steady_matrix(s).norm());
  EXPECT_EQ(r0.imag().norm(), 0.0);
  // Sweep enters as cos(Lambda) only (eq. 166).
  StripSection u = s;
  u.sweep = 0.0;
  EXPECT_NEAR((strip_force_matrix(s, 0.4) - std::cos(s.sweep) * strip_force_matrix(u, 0.4)).norm(), 0.0,
              kRoundOffTol * strip_force_matrix(u, 0.4).norm());
}

TEST(Theodorsen, SlopeRatioScalesOnlyCirculatoryTerms) {
  StripSection s;
  s.semichord = 1.0;
  s.width = 1.0;
  s.elastic_axis = -0.5;  // quarter chord: the Smilg-Wasserman coefficients directly
  StripSection h = s;
  h.lift_curve_slope = kPi;  // ratio 1/2
  const double k = 0.5;
  const auto c = theodorsen(k);
  const std::complex<double> i(0.0, 1.0);
  // L_h k^2 = k^2 - 2 i rC k: the apparent-mass k^2 stays, the circulatory part halves.
  const Eigen::Matrix2cd r = strip_force_matrix(h, k) / kPi;
  EXPECT_NEAR(std::abs(r(0, 0) - (k * k - i * c * k)), 0.0, kRoundOffTol);
  // M_alpha k^2 = 3k^2/8 - i k: no circulation at all about the quarter chord.
  EXPECT_NEAR(std::abs(r(1, 1) - (0.375 * k * k - i * k)), 0.0, kRoundOffTol);
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
