// Internal loads of a uniform cantilever by the report's eqs. 216-221 and by element end loads K_e u,
// against the closed-form shear, moment and torque under a tip load and under uniform loads.
#include "analysis/response/internal_loads.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;
using Vector12 = Eigen::Matrix<double, 12, 1>;

// Closed forms and exact polynomial fits: only round-off of O(EI / l^3 * deflection) sums remains,
// relative to loads of order 1e3 N.
constexpr double kLoadTol = 1e-7;

constexpr double kLength = 3.0;  // cantilever, clamped at s = 0
constexpr double kEi = 2.0e5, kGj = 1.5e5;
const ff::structure::BeamStiffness kStiffness{1e8, kGj, kEi, kEi};

// Tip force P (local +y) and tip torque T0: v = P s^2 (3L - s) / (6 EI), twist = T0 s / GJ.
constexpr double kP = 1200.0, kT0 = 800.0;
double tip_v(double s) { return kP * s * s * (3.0 * kLength - s) / (6.0 * kEi); }
double tip_slope(double s) { return kP * s * (2.0 * kLength - s) / (2.0 * kEi); }
double tip_twist(double s) { return kT0 * s / kGj; }

// Uniform load q (local +y) and uniform torque t per length.
constexpr double kQ = 500.0, kTq = 300.0;
double uni_v(double s) { return kQ * s * s * (6.0 * kLength * kLength - 4.0 * kLength * s + s * s) / (24.0 * kEi); }
double uni_slope(double s) { return kQ * s * (3.0 * kLength * kLength - 3.0 * kLength * s + s * s) / (6.0 * kEi); }
double uni_twist(double s) { return kTq * (kLength * s - 0.5 * s * s) / kGj; }

Vector12 local_motion(double (*v)(double), double (*slope)(double), double (*twist)(double), double si, double sj) {
  Vector12 u = Vector12::Zero();
  u(1) = v(si);
  u(3) = twist(si);
  u(5) = slope(si);  // theta_z = dv/dx
  u(7) = v(sj);
  u(9) = twist(sj);
  u(11) = slope(sj);
  return u;
}

TEST(InternalLoads, ReportMethodExactForTipLoad) {
  // The deflection inboard of the load is the cubic e1 s^3 + e2 s^2 itself, so the fit, eq. 220-221 and
  // eq. 216 are exact at every node (the report: "exact for a uniform beam").
  for (double sr : {0.6, 1.2, 1.8, 2.4}) {
    const double sl = sr + 0.6;
    const auto loads = report_internal_loads(kEi, kGj, {sr, tip_v(sr), tip_twist(sr)}, {sl, tip_v(sl), tip_twist(sl)});
    EXPECT_NEAR(loads.shear, kP, kLoadTol) << sr;
    EXPECT_NEAR(loads.bending_moment, kP * (kLength - sr), kLoadTol) << sr;
    EXPECT_NEAR(loads.torque, kT0, kLoadTol) << sr;
  }
}

TEST(InternalLoads, ReportMethodExactForLoadsBeyondTheNodes) {
  // Force F at s = 2.5 and tip moment M0: on [0, 2.5] v = F s^2 (7.5 - s) / (6 EI) + M0 s^2 / (2 EI), a cubic.
  const double f = 900.0, m0 = 400.0, a = 2.5;
  const auto v = [&](double s) { return f * s * s * (3.0 * a - s) / (6.0 * kEi) + m0 * s * s / (2.0 * kEi); };
  const auto loads = report_internal_loads(kEi, kGj, {1.0, v(1.0), 0.0}, {2.0, v(2.0), 0.0});
  EXPECT_NEAR(loads.shear, f, kLoadTol);
  EXPECT_NEAR(loads.bending_moment, f * (a - 1.0) + m0, kLoadTol);
  EXPECT_NEAR(loads.torque, 0.0, kLoadTol);
}

TEST(InternalLoads, CubicFitRecoversSlopes) {
  const auto fit = fit_cantilever_cubic(1.0, tip_v(1.0), 2.5, tip_v(2.5));
  for (double s : {0.0, 0.7, 1.0, 2.5, 3.0}) EXPECT_NEAR(fit.slope(s), tip_slope(s), 1e-12) << s;
  try {
    (void)fit_cantilever_cubic(0.0, 0.0, 1.0, 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0 < s1 < s2"), std::string::npos) << e.what();
  }
}

TEST(InternalLoads, ReportEndBendingIsTheElementStiffnessRow) {
  // Eqs. 220-221 with given slopes against rows v_i, theta_z,i of the 12x12 element (independent coding).
  const double l = 0.8;
  const Vector12 u = local_motion(uni_v, uni_slope, uni_twist, 1.0, 1.8);
  const Vector12 f = element_end_loads(kStiffness, l, u);
  const auto e = report_end_bending(kEi, l, u(1), u(5), u(7), u(11));
  EXPECT_NEAR(e.shear, f(1), kLoadTol);
  EXPECT_NEAR(e.moment, f(5), kLoadTol);
  EXPECT_NEAR(torque_from_twist(kGj, l, u(3), u(9)), -f(3), kLoadTol);
}

TEST(InternalLoads, ElementEndLoadsExactForTipLoad) {
  const double h = 0.75;
  for (double si = 0.0; si < kLength - 1e-9; si += h) {
    const Vector12 f = element_end_loads(kStiffness, h, local_motion(tip_v, tip_slope, tip_twist, si, si + h));
    for (int end = 0; end < 2; ++end) {
      const double s = si + end * h;
      const auto r = element_section_resultants(f, end);
      EXPECT_NEAR(r(1), kP, kLoadTol) << s;
      EXPECT_NEAR(r(5), kP * (kLength - s), kLoadTol) << s;
      EXPECT_NEAR(r(3), kT0, kLoadTol) << s;
    }
  }
}

TEST(InternalLoads, ElementEndLoadsUnderUniformLoad) {
  // With exact nodal motion, K_e u = end loads + consistent load vector (q h/2, q h^2/12; torque t h/2):
  // shear and torque at an end equal the exact values at the element's mid-length, the moment at end i is
  // exact minus q h^2/12 (Przemieniecki's fixed-end moment). Eq. 216 gives the mid-length torque as well.
  const double h = 0.6;
  for (double si = 0.0; si < kLength - 1e-9; si += h) {
    const double mid = si + 0.5 * h;
    const Vector12 f = element_end_loads(kStiffness, h, local_motion(uni_v, uni_slope, uni_twist, si, si + h));
    const auto r = element_section_resultants(f, 0);
    EXPECT_NEAR(r(1), kQ * (kLength - mid), kLoadTol) << si;
    EXPECT_NEAR(r(5), 0.5 * kQ * (kLength - si) * (kLength - si) - kQ * h * h / 12.0, kLoadTol) << si;
    EXPECT_NEAR(r(3), kTq * (kLength - mid), kLoadTol) << si;
    EXPECT_NEAR(torque_from_twist(kGj, h, uni_twist(si), uni_twist(si + h)), kTq * (kLength - mid), kLoadTol) << si;
  }
}

TEST(InternalLoads, BadInput) {
  try {
    (void)torque_from_twist(-1.0, 1.0, 0.0, 0.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GJ must be > 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)element_section_resultants(Vector12::Zero(), 2), std::invalid_argument);
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
