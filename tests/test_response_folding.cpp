// Folding gust response on the example structures: rigid-body mass of the fuselage freedom, load recovery, sharp-
// edged versus 1-cosine loads, maneuver lift balance, and the gust case's input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "analysis/flutter/folding_flutter.hpp"
#include "assembly/folding_structure.hpp"
#include "analysis/response/folding_response.hpp"
#include "core/diagnostics.hpp"
#include "io/gust_input.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;
using namespace ff::assembly;  // the folding structure (assembly/folding_structure.hpp)
using ff::kDegToRad;

const std::string kExamples = FEATHERFOLD_EXAMPLES_DIR;

std::string d270a_case(const std::string& extra) {
  return "units: in-lbf-s\ngust:\n  folding_case: d270a/folding.yaml\n  fold_angles_deg: [30]\n  airspeeds: [3544.4]\n"
         "  density: 1.1463e-7\n  modal_basis: 12\n  amplitude: 600\n  wing_chord: 157\n  duration: 1.0\n"
         "  aircraft: {weight: 66000, rigid_body_vertical: true}\n" + extra;
}

TEST(ResponseFolding, FuselageFreedomAddsOneRigidMode) {
  auto c = ff::io::parse_folding_gust_case(
      d270a_case("  loads:\n    - {name: lug, element: blade 1 element 1, end: i, quantity: bending, allowable: 2.2e6}\n"),
      "test.yaml", kExamples);
  const auto st = build_folding_structure(c.model, 30.0 * kDegToRad);
  const auto with = folding_response_system(st, c.request, c.request.airspeeds[0]);
  c.request.aircraft.rigid_body_vertical = false;
  const auto without = folding_response_system(st, c.request, c.request.airspeeds[0]);
  // One zero in-vacuo frequency with the freedom (a free plunge), none without (the clamped semispan); the
  // elastic frequencies do not move with it only if the base were infinitely heavy: they rise (base relief).
  constexpr double kZero = 1e-6;  // relative to the first elastic frequency: round-off of the eigen-solution
  EXPECT_LT(with.model.in_vacuo_frequencies()(0), kZero * with.model.in_vacuo_frequencies()(1));
  EXPECT_GT(without.model.in_vacuo_frequencies()(0), 0.0);
  EXPECT_GE(with.model.in_vacuo_frequencies()(1), without.model.in_vacuo_frequencies()(0) * (1.0 - 1e-9));
  // Loads do not see the rigid translation: the load rows vanish on the rigid mode.
  EXPECT_LT(with.outputs.col(0).cwiseAbs().maxCoeff(), 1e-6 * with.outputs.cwiseAbs().maxCoeff());
}

TEST(ResponseFolding, SharpEdgedGustLoadsExceedTheOneMinusCosineLoads) {
  auto c = ff::io::parse_folding_gust_case(
      d270a_case("  methods: [state_space, transfer_function]\n  loads:\n"
                 "    - {name: lug, element: blade 1 element 1, end: i, quantity: bending, allowable: 2.2e6}\n"
                 "    - {name: wing root, element: wing element 1, end: i, quantity: bending_normal}\n"
                 "  maneuver_load_factors: [1.5, -1]\n"),
      "test.yaml", kExamples);
  const auto r = run_folding_gust(c.model, c.request);
  ASSERT_EQ(r.points.size(), 1u);
  const auto& p = r.points[0];
  double cos_ss = 0, sharp_ss = 0;
  for (const auto& run : p.runs) {
    ::testing::Test::RecordProperty(run.gust + "_" + run.method + "_lug", fmt::format("{:.5g}", run.peaks[0].peak));
    ::testing::Test::RecordProperty(run.gust + "_" + run.method + "_wing_root", fmt::format("{:.5g}", run.peaks[1].peak));
    if (run.method == "state_space") (run.gust == "sharp" ? sharp_ss : cos_ss) = run.peaks[0].peak;
  }
  // the report found the sharp-edged gust's loads about 15 % higher (IV.A.6.b); the physics requires only higher
  EXPECT_GT(sharp_ss, cos_ss);
  ::testing::Test::RecordProperty("sharp_over_cosine_lug_ss", fmt::format("{:.4g}", sharp_ss / cos_ss));
  ASSERT_TRUE(p.maneuver.computed) << p.maneuver.note;
  EXPECT_GT(p.maneuver.alpha_per_g, 0.0);
  EXPECT_GT(p.maneuver.limit_load_factor[0], 1.0);
  // the state at load factor n: the model is linear about the unloaded structure and x per g is the 1-g state, so
  // n x to rounding (1e-12), tips (3 blades, in and out of plane) and loads alike, n = -1 a mirror
  ASSERT_EQ(p.maneuver.at_load_factors.size(), 2u);
  for (const auto& a : p.maneuver.at_load_factors) {
    ASSERT_EQ(a.tips.size(), 6u);
    for (std::size_t k = 0; k < a.tips.size(); ++k)
      EXPECT_NEAR(a.tips[k], a.load_factor * p.maneuver.tip_per_g[k], 1e-12 * std::abs(p.maneuver.tip_per_g[k]) + 1e-15);
    ASSERT_EQ(a.loads.size(), p.maneuver.load_per_g.size());
    EXPECT_NEAR(a.loads[0], a.load_factor * p.maneuver.load_per_g[0], 1e-12 * std::abs(p.maneuver.load_per_g[0]));
  }
}

TEST(ResponseFolding, QuasiSteadyTransferFunctionEqualsQuasiSteadyStateSpaceOnTheFoldedBlades) {
  // Both methods made quasi-steady (C = 1, steady gust lift) are the same linear system: the TF method's residues
  // are then its exact partial fractions, so the lug and wing root peaks must agree with the report's 1 % pole-zero
  // test and 200-Hz cutoff on. The three blades' nearly repeated roots are what the pole-zero test must not drop
  // (issue 5: measured against |p| it dropped them and the lug limit gust came out 3x the state-space one).
  auto c = ff::io::parse_folding_gust_case(
      d270a_case("  shapes: [one_minus_cosine]\n  maneuver: false\n"
                 "  transfer_function: {roots: quasi_steady, cutoff_hz: 200, pole_zero_tolerance: 0.01}\n"
                 "  state_space: {wagner: false, kussner: false}\n  loads:\n"
                 "    - {name: lug, element: blade 1 element 1, end: i, quantity: bending, allowable: 2.2e6}\n"
                 "    - {name: wing root, element: wing element 1, end: i, quantity: bending_normal}\n"),
      "test.yaml", kExamples);
  const auto r = run_folding_gust(c.model, c.request);
  ASSERT_EQ(r.points.size(), 1u);
  ASSERT_EQ(r.points[0].runs.size(), 2u);
  const auto& a = r.points[0].runs[0];
  const auto& b = r.points[0].runs[1];
  // the pole-zero test's error bound (1 %, see docs) plus eq. 210's marching error (SDOF: 2.5e-3 of the amplitude)
  constexpr double kSameSystem = 0.02;
  for (std::size_t k = 0; k < 2; ++k) {
    ::testing::Test::RecordProperty("quasi_steady_tf_over_ss_" + std::to_string(k),
                                    fmt::format("{:.6g}", a.peaks[k].peak / b.peaks[k].peak));
    EXPECT_NEAR(a.peaks[k].peak / b.peaks[k].peak, 1.0, kSameSystem) << a.peaks[k].station << " " << a.method;
  }
}

TEST(ResponseFolding, PkTransferFunctionKeepsTheOverdampedBladePairOfTheHinglessDeck) {
  // The hingeless D270A at zero fold: the air overdamps the soft blades' lowest modes, their p-k tracks end
  // aperiodic, and the quasi-steady system has a slow heavily damped pair (-1.15 +- 0.36i 1/s with 20 modes) beside
  // two real roots. The p-k transfer function took only the real ones and lost the pair: its in-plane tip peak was
  // 0.49 of the state space's (128.5 against 264.3 in, 20 modes). Reference: the state-space method (independent:
  // Wagner and Kussner lag states, exact stepping). Tolerance 15 %: the methods' unsteady modelling differs (p-k
  // roots and a quasi-steady gust force against indicial lags), 8 % on the typical section's 1-cosine peak
  // (ResponseTypicalSection.MethodsCompareOnSharpEdgedAndOneMinusCosineGusts); measured 0.96 on the example.
  auto c = ff::io::parse_folding_gust_case(
      "units: in-lbf-s\ngust:\n  folding_case: d270a/hingeless/folding.yaml\n  fold_angles_deg: [0]\n"
      "  airspeeds: [3544.4]\n  density: 1.1463e-7\n  modal_basis: 20\n  amplitude: 600\n  wing_chord: 157\n"
      "  shapes: [one_minus_cosine]\n  maneuver: false\n  methods: [transfer_function, state_space]\n"
      "  aircraft: {weight: 66000, rigid_body_vertical: true}\n"
      "  loads:\n    - {name: lug, element: blade 1 element 1, end: i, quantity: bending}\n",
      "test.yaml", kExamples);
  const auto r = run_folding_gust(c.model, c.request);
  ASSERT_EQ(r.points.size(), 1u);
  ASSERT_EQ(r.points[0].runs.size(), 2u);
  const auto& tf = r.points[0].runs[0];
  const auto& ss = r.points[0].runs[1];
  ASSERT_EQ(tf.method, "transfer_function");
  ASSERT_FALSE(tf.tip_peaks.empty());
  const double ratio = tf.tip_peaks[0].peak / ss.tip_peaks[0].peak;  // blade 1 tip, in plane
  ::testing::Test::RecordProperty("hingeless_tip_in_plane_tf_over_ss", fmt::format("{:.6g}", ratio));
  EXPECT_NEAR(ratio, 1.0, 0.15) << tf.tip_peaks[0].station;
  bool noted = false;
  for (const auto& n : tf.notes) noted = noted || n.find("no p-k track ends on") != std::string::npos;
  EXPECT_TRUE(noted) << "the kept quasi-steady pair is named in the run's notes";
}

TEST(ResponseFolding, UnknownElementAndMissingKeysAreReported) {
  // the reader checks the name against the structure's elements (file, line, key path) ...
  try {
    (void)ff::io::parse_folding_gust_case(
        d270a_case("  loads:\n    - {name: lug, element: blade 9 element 1, end: i}\n"), "test.yaml", kExamples);
    FAIL() << "expected an input error";
  } catch (const ff::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("gust.loads[0].element"), std::string::npos) << m;
    EXPECT_NE(m.find("'blade 9 element 1'"), std::string::npos) << m;
  }
  // ... and the analysis a request built in C++
  auto c = ff::io::parse_folding_gust_case(
      d270a_case("  loads:\n    - {name: lug, element: blade 3 element 1, end: i}\n"), "test.yaml", kExamples);
  c.request.loads[0].element = "blade 9 element 1";
  const auto st = build_folding_structure(c.model, 0.0);
  try {
    (void)folding_response_system(st, c.request, 100.0);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no element 'blade 9 element 1'"), std::string::npos) << e.what();
  }
  try {
    (void)ff::io::parse_folding_gust_case("units: in-lbf-s\ngust:\n  folding_case: d270a/folding.yaml\n  density: 1.1e-7\n",
                                          "bad.yaml", kExamples);
    FAIL() << "expected an input error";
  } catch (const ff::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("gust.airspeeds"), std::string::npos) << m;
  }
}

// Two airspeeds (or fold angles) whose history file names would be equal are an input error, not one file
// silently overwriting the other: 21.3 and 21.30000001 in/s are both "21.3" at 6 significant digits.
TEST(ResponseFolding, AirspeedsWithEqualFileNameTagsAreAnInputError) {
  for (const auto& [key, text] : {std::pair<std::string, std::string>{"gust.airspeeds", "  airspeeds: [21.3, 21.30000001]\n  fold_angles_deg: [30]\n"},
                                  {"gust.fold_angles_deg", "  airspeeds: [3544.4]\n  fold_angles_deg: [30, 30.01]\n"}}) {
    try {
      (void)ff::io::parse_folding_gust_case("units: in-lbf-s\ngust:\n  folding_case: d270a/folding.yaml\n" + text +
                                                "  density: 1.1463e-7\n  amplitude: 600\n  wing_chord: 157\n",
                                            "sweep.yaml", kExamples);
      FAIL() << "expected an input error for " << key;
    } catch (const ff::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("sweep.yaml"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
      EXPECT_NE(m.find("file-name tag"), std::string::npos) << m;
    }
  }
  // 0.1 apart: distinct names, accepted
  const auto c = ff::io::parse_folding_gust_case(
      "units: in-lbf-s\ngust:\n  folding_case: d270a/folding.yaml\n  airspeeds: [21.1, 21.2]\n  fold_angles_deg: [30]\n"
      "  density: 1.1463e-7\n  amplitude: 600\n  wing_chord: 157\n"
      "  loads:\n    - {name: lug, element: blade 1 element 1, end: i, quantity: bending}\n",
      "sweep.yaml", kExamples);
  EXPECT_EQ(c.request.airspeeds.size(), 2u);
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
