// Harmonic analysis of feather-stop histories: a synthetic history with known harmonics (exact to round-off
// over whole revolutions) and the default window.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/featherstop/featherstop_harmonics.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

namespace {
// 3 blades, 20 rad/s, 64 samples per rev for 4 revolutions (+ the closing sample): x = 2 + 1.5 cos(psi - 0.3)
// + 0.7 cos(3 psi + 1.1) + 0.2 cos(6 psi - 2.0) + 0.4 cos(2 psi) + 0.25 cos(9 psi + 0.5) (9P: above 2N).
FeatherStopResult synthetic(int revs, double collective_change_at = -1.0) {
  FeatherStopResult r;
  const double w = 20.0;
  const int per_rev = 64;
  Channel az{"azimuth", dim::none, true, false, {}}, sp{"rotor_speed", dim::frequency, false, false, {}},
      co{"collective", dim::none, true, false, {}}, x{"hub_force_X", dim::force, false, true, {}};
  for (int i = 0; i <= revs * per_rev; ++i) {
    const double t = 2.0 * kPi * i / (per_rev * w), psi = w * t;
    r.time.push_back(t);
    az.values.push_back(psi);
    sp.values.push_back(w);
    co.values.push_back(collective_change_at >= 0.0 && t > collective_change_at ? 0.5 : 0.2);
    x.values.push_back(2.0 + 1.5 * std::cos(psi - 0.3) + 0.7 * std::cos(3 * psi + 1.1) + 0.2 * std::cos(6 * psi - 2.0) +
                       0.4 * std::cos(2 * psi) + 0.25 * std::cos(9 * psi + 0.5));
  }
  r.channels = {sp, az, co, x};
  return r;
}
constexpr double kRoundoff = 1e-12;  // least squares on ~256 samples of O(1) values
}  // namespace

// Window of whole revolutions on uniform samples: the 1..2N fit is the discrete Fourier transform, exact for
// every harmonic below half the sample rate (9P included: orthogonal to the fitted ones over whole revolutions).
TEST(FeatherStopHarmonics, SyntheticHistoryOverWholeRevolutionsIsExact) {
  const auto r = synthetic(4);
  const double rev = 2.0 * kPi / 20.0;
  const auto h = harmonic_analysis(r, 3, {rev, 4.0 * rev - 2.0 * kPi / (64 * 20.0)});  // revolutions 2-4, last sample excluded
  ASSERT_TRUE(h.done) << h.note;
  ASSERT_EQ(h.orders, (std::vector<int>{1, 3, 6}));
  const ChannelHarmonics* x = nullptr;
  for (const auto& c : h.channels)
    if (c.name == "hub_force_X") x = &c;
  ASSERT_NE(x, nullptr);
  EXPECT_NEAR(x->mean, 2.0, kRoundoff);
  EXPECT_NEAR(x->amplitude[0], 1.5, kRoundoff);
  EXPECT_NEAR(x->phase[0], 0.3, kRoundoff);
  EXPECT_NEAR(x->amplitude[1], 0.7, kRoundoff);
  EXPECT_NEAR(x->phase[1], -1.1, kRoundoff);
  EXPECT_NEAR(x->amplitude[2], 0.2, kRoundoff);
  EXPECT_NEAR(x->phase[2], 2.0, kRoundoff);
  for (const auto& c : h.channels)
    if (c.name == "rotor_speed") {
      EXPECT_NEAR(c.mean, 20.0, kRoundoff * 20.0);
    }
}

// Default window: it ends where the collective first moves and spans the whole revolutions of the second half
// before it (here the collective moves after 4 of 6 revolutions: revolutions 3-4, the closing sample left out,
// so the fit is again the exact DFT).
TEST(FeatherStopHarmonics, DefaultWindowEndsBeforeTheCollectiveMoves) {
  const double rev = 2.0 * kPi / 20.0;
  const auto r = synthetic(6, 4.0 * rev + 1e-9);
  const auto h = harmonic_analysis(r, 3, {});
  ASSERT_TRUE(h.done) << h.note;
  EXPECT_NEAR(h.end, 4.0 * rev - rev / 64.0, 1e-12);
  EXPECT_NEAR(h.start, 2.0 * rev, 1e-12);
  EXPECT_NEAR(h.revolutions, 2.0, 1e-12);
  for (const auto& c : h.channels)
    if (c.name == "hub_force_X") {
      EXPECT_NEAR(c.amplitude[1], 0.7, 1e-12);
    }
  // less than a revolution: no analysis, and the note says why
  const auto short_run = harmonic_analysis(synthetic(1), 3, {0.0, 0.5 * rev});
  EXPECT_FALSE(short_run.done);
  EXPECT_NE(short_run.note.find("revolutions"), std::string::npos);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
