// Discrete gusts: the 1-cosine gust's peak, duration and symmetry, the sharp-edged step, tabulated
// histories and the penetration delay by streamwise position.
#include "analysis/response/gust.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;

// Closed forms evaluated in double precision.
constexpr double kRoundOffTol = 1e-12;

TEST(Gust, OneMinusCosinePeakAndDuration) {
  // The report's gust: 25 wing chords long.
  const double chord = 1.6, speed = 100.0, amplitude = 10.0;
  const auto g = one_minus_cosine_gust(amplitude, 25.0, chord);
  EXPECT_NEAR(g.length, 40.0, kRoundOffTol);
  const double duration = gust_duration(g, speed);
  EXPECT_NEAR(duration, 0.4, kRoundOffTol);  // L_g / V
  EXPECT_NEAR(gust_velocity(g, 0.5 * duration, 0.0, speed), amplitude, kRoundOffTol);  // peak at mid-length
  EXPECT_NEAR(gust_velocity(g, 0.25 * duration, 0.0, speed), 0.5 * amplitude, kRoundOffTol);
  EXPECT_EQ(gust_velocity(g, -1e-6, 0.0, speed), 0.0);
  EXPECT_EQ(gust_velocity(g, duration + 1e-6, 0.0, speed), 0.0);
  EXPECT_NEAR(gust_velocity(g, 0.3 * duration, 0.0, speed), gust_velocity(g, 0.7 * duration, 0.0, speed),
              kRoundOffTol);
  // Mean over its length is A/2: sum of samples (periodic trapezoid is exact for a cosine).
  double sum = 0.0;
  const int n = 64;
  for (int i = 0; i < n; ++i) sum += gust_velocity(g, duration * i / n, 0.0, speed);
  EXPECT_NEAR(sum / n, 0.5 * amplitude, kRoundOffTol);
}

TEST(Gust, PenetrationDelay) {
  const double speed = 80.0;
  const auto g = one_minus_cosine_gust(5.0, 25.0, 2.0);
  const double x = 4.0;  // a station 4 m aft meets every phase 0.05 s later
  for (double t : {0.1, 0.2, 0.3, 0.5})
    EXPECT_NEAR(gust_velocity(g, t + x / speed, x, speed), gust_velocity(g, t, 0.0, speed), kRoundOffTol) << t;
  const auto step = sharp_edged_gust(3.0);
  EXPECT_EQ(gust_velocity(step, 0.049, x, speed), 0.0);
  EXPECT_EQ(gust_velocity(step, 0.051, x, speed), 3.0);
  EXPECT_TRUE(std::isinf(gust_duration(step, speed)));
}

TEST(Gust, TimeHistoryIsPiecewiseLinear) {
  const auto g = gust_time_history({0.0, 0.1, 0.3}, {0.0, 2.0, 1.0});
  EXPECT_EQ(gust_velocity(g, -0.01, 0.0, 50.0), 0.0);
  EXPECT_NEAR(gust_velocity(g, 0.05, 0.0, 50.0), 1.0, kRoundOffTol);
  EXPECT_NEAR(gust_velocity(g, 0.2, 0.0, 50.0), 1.5, kRoundOffTol);
  EXPECT_NEAR(gust_velocity(g, 1.0, 0.0, 50.0), 1.0, kRoundOffTol);  // held after the last sample
  EXPECT_NEAR(gust_velocity(g, 0.25, 2.5, 50.0), 1.5, kRoundOffTol);  // 2.5 m aft: 0.05 s later
}

TEST(Gust, BadInputMessages) {
  try {
    (void)gust_time_history({0.0, 0.2, 0.1}, {0.0, 1.0, 2.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
  try {
    (void)gust_time_history({0.0, 0.1}, {0.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 times, 1 velocities"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)one_minus_cosine_gust(1.0, 0.0, 1.0), std::invalid_argument);
  try {
    (void)gust_velocity(sharp_edged_gust(1.0), 0.0, 0.0, 0.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("flight speed must be > 0"), std::string::npos) << e.what();
  }
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
