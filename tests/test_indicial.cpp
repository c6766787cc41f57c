// Wagner and Kussner indicial functions: Jones' approximation against the exact Wagner function from C(k),
// the limits of both, and the lag states reproducing the indicial responses.
#include "aero/indicial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using ff::aero::evaluate;
using ff::aero::jones_wagner;
using ff::aero::lag_response;
using ff::aero::lag_state_space;
using ff::aero::sears_sparks_kussner;
using ff::aero::wagner_exact;

// Jones fitted two exponentials; the exact function's algebraic tail 1 - phi ~ 1/s cannot be matched, so
// the fit is good to about 1% of the steady lift over the first 20 semichords (measured: 0.0065).
constexpr double kJonesFitTol = 0.01;
// Exact discretisation of the lag states for piecewise-linear input: only round-off remains.
constexpr double kRoundOffTol = 1e-12;

TEST(Wagner, ExactFunctionLimits) {
  EXPECT_DOUBLE_EQ(wagner_exact(0.0), 0.5);  // half the steady lift at once (apparent-mass-free circulation)
  // Initial slope 1/8: C(k) = 1/2 - i/(8k) + ... at high k is the transform of 1/2 + s/8 (theodorsen.hpp).
  const double s = 1e-3;
  EXPECT_NEAR((wagner_exact(s) - 0.5) / s, 0.125, 1e-2);
  // Monotone rise towards the steady value 1.
  double previous = 0.5;
  for (double si : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    const double v = wagner_exact(si);
    EXPECT_GT(v, previous) << si;
    EXPECT_LT(v, 1.0) << si;
    previous = v;
  }
  EXPECT_GT(wagner_exact(100.0), 0.985);
  EXPECT_THROW((void)wagner_exact(101.0), std::invalid_argument);
}

TEST(Wagner, GarrickApproximationAtSmallDistance) {
  // Garrick's (NACA Report 629, 1938) phi ~ (s + 2)/(s + 4) shares the exact 1/2 and slope 1/8 at s = 0;
  // their difference is O(s^2) there: at s = 0.1 under 1e-3.
  EXPECT_NEAR(wagner_exact(0.1), (0.1 + 2.0) / (0.1 + 4.0), 1e-3);
}

TEST(Wagner, JonesApproximationAgainstExact) {
  const auto jones = jones_wagner();
  EXPECT_NEAR(evaluate(jones, 0.0), 0.5, kRoundOffTol);
  EXPECT_NEAR(evaluate(jones, 1e4), 1.0, kRoundOffTol);
  EXPECT_EQ(evaluate(jones, -1.0), 0.0);
  double worst = 0.0;
  for (double s = 0.0; s <= 20.0; s += 0.5) {
    const double e = std::abs(evaluate(jones, s) - wagner_exact(s));
    worst = std::max(worst, e);
    EXPECT_LT(e, kJonesFitTol) << "s = " << s;
  }
  RecordProperty("jones_max_error_0_20", std::to_string(worst));
}

TEST(Kussner, SearsSparksLimits) {
  const auto psi = sears_sparks_kussner();
  EXPECT_NEAR(evaluate(psi, 0.0), 0.0, kRoundOffTol);  // no lift before the gust reaches the airfoil
  EXPECT_NEAR(evaluate(psi, 1e4), 1.0, kRoundOffTol);  // steady lift a V w_g / V
  double previous = 0.0;
  for (double s = 0.5; s <= 30.0; s += 0.5) {
    EXPECT_GT(evaluate(psi, s), previous);
    previous = evaluate(psi, s);
  }
  // Kussner's function lags Wagner's (the gust front has to cross the chord): psi < phi for s > 0.
  for (double s : {0.5, 1.0, 2.0, 5.0, 10.0}) EXPECT_LT(evaluate(psi, s), wagner_exact(s)) << s;
}

TEST(LagStates, StepResponseIsTheIndicialFunction) {
  const double speed = 60.0, semichord = 0.25;  // s = V t / b = 240 t
  for (const auto& f : {jones_wagner(), sears_sparks_kussner()}) {
    const auto ss = lag_state_space(f, speed, semichord);
    std::vector<double> t, u;
    for (int i = 0; i <= 200; ++i) {
      t.push_back(i * 5e-4);
      u.push_back(1.0);
    }
    const auto y = lag_response(ss, t, u);
    for (std::size_t i = 0; i < t.size(); ++i)
      EXPECT_NEAR(y[i], evaluate(f, speed * t[i] / semichord), kRoundOffTol) << f.name << " t = " << t[i];
  }
}

TEST(LagStates, RampResponseIsDuhamelIntegral) {
  // u = s (a ramp in distance): y = int_0^s f = s - sum a_i (1 - e^{-b_i s}) / b_i (closed-form Duhamel).
  const double speed = 40.0, semichord = 0.5;
  const auto f = jones_wagner();
  const auto ss = lag_state_space(f, speed, semichord);
  std::vector<double> t, u;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(i * 0.01);
    u.push_back(speed * t.back() / semichord);
  }
  const auto y = lag_response(ss, t, u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = u[i];
    double exact = s;
    for (const auto& term : f.terms) exact -= term.amplitude * (1.0 - std::exp(-term.exponent * s)) / term.exponent;
    EXPECT_NEAR(y[i], exact, 1e-10 * (1.0 + s)) << "s = " << s;
  }
}

TEST(LagStates, BadInput) {
  try {
    (void)lag_state_space(jones_wagner(), -1.0, 0.5);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed must be > 0"), std::string::npos) << e.what();
  }
  const auto ss = lag_state_space(jones_wagner(), 10.0, 0.5);
  const std::vector<double> t{0.0, 0.0}, u{1.0, 1.0};
  EXPECT_THROW((void)lag_response(ss, t, u), std::invalid_argument);
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
