// Aircraft model: the spanwise table and its one quadrature rule, validate() collecting every issue.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "model/aircraft.hpp"
#include "model/flight.hpp"
#include "model/spanwise_table.hpp"
#include "model/validate.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::model;

namespace {
constexpr double kRoundoff = 1e-13;  // relative, sums of a few dozen terms

SpanwiseTable linear_table() {
  SpanwiseTable t;
  t.station = {0.0, 1.0, 3.0};
  t.column["a"] = {1.0, 3.0, 7.0};  // a(s) = 1 + 2 s
  t.column["b"] = {2.0, 2.0, 0.0};  // 2 on [0, 1], 3 - s on [1, 3]
  return t;
}
}  // namespace

TEST(SpanwiseTable, InterpolatesLinearAndStepAndClamps) {
  auto t = linear_table();
  EXPECT_NEAR(t.at("a", 0.5), 2.0, kRoundoff);
  EXPECT_NEAR(t.at("a", 2.0), 5.0, kRoundoff);
  EXPECT_NEAR(t.at("a", -1.0), 1.0, 0.0);
  EXPECT_NEAR(t.at("a", 9.0), 7.0, 0.0);
  EXPECT_NEAR(t.at("missing", 1.0, -4.0), -4.0, 0.0);
  t.interpolation = Interpolation::step;
  EXPECT_NEAR(t.at("a", 0.999), 1.0, 0.0);
  EXPECT_NEAR(t.at("a", 1.5), 3.0, 0.0);
  EXPECT_THROW((void)t.values("missing"), std::out_of_range);
}

TEST(SpanwiseTable, OneRuleIsExactForProductsOfLinearColumns) {
  const auto t = linear_table();
  // int_0^3 a b ds = int_0^1 2 (1 + 2s) ds + int_1^3 (1 + 2s)(3 - s) ds = 4 + [3s + 5s^2/2 - 2s^3/3]_1^3 = 4 + 26/3
  const double exact = 4.0 + 26.0 / 3.0;
  EXPECT_NEAR(t.integrate(0.0, 3.0, [&](double s) { return t.at("a", s) * t.at("b", s); }), exact, kRoundoff * exact);
  EXPECT_NEAR(t.integrate_column("a", 0.5, 2.0), 1.5 + (4.0 - 0.25), kRoundoff);  // s + s^2 on [0.5, 2]
  EXPECT_NEAR(t.integrate(2.0, 1.0, [](double) { return 1.0; }), 0.0, 0.0);
  // a step table: the piece value times its width, the jump at s = 1 never sampled
  auto st = t;
  st.interpolation = Interpolation::step;
  EXPECT_NEAR(st.integrate_column("a", 0.5, 2.0), 0.5 * 1.0 + 1.0 * 3.0, kRoundoff);
}

TEST(SpanwiseTable, GaussRulesReachTheirPolynomialDegree) {
  // 3 points: exact to degree 5; 4: degree 7 (the beam elements' mass); 6: degree 11 (int_0^2 s^n = 2^(n+1) / (n + 1))
  for (int points : {3, 4, 6}) {
    const int n = 2 * points - 1;
    const double exact = std::pow(2.0, n + 1) / (n + 1);
    EXPECT_NEAR(integrate_pieces({}, 0.0, 2.0, [n](double s) { return std::pow(s, n); }, points), exact, 1e-13 * exact);
    // one degree higher is not exact: the rule really has that order
    const double next = std::pow(2.0, n + 2) / (n + 2);
    EXPECT_GT(std::abs(integrate_pieces({}, 0.0, 2.0, [n](double s) { return std::pow(s, n + 1); }, points) - next),
              1e-6 * next);
  }
  EXPECT_THROW((void)gauss_rule(5), std::invalid_argument);
}

TEST(SpanwiseTable, ScaleMultipliesOneColumn) {
  auto t = linear_table();
  t.scale("a", 12.0);
  EXPECT_NEAR(t.values("a")[2], 84.0, 0.0);
  EXPECT_NEAR(t.values("b")[0], 2.0, 0.0);
  EXPECT_THROW(t.scale("gj", 2.0), std::out_of_range);
}

TEST(StandardAtmosphere, SeaLevelAndThreeKilometres) {
  // ICAO standard atmosphere table: 1.225 kg/m^3, 340.29 m/s at 0; 0.90925 kg/m^3, 328.58 m/s at 3000 m
  EXPECT_NEAR(standard_atmosphere(0.0).density, 1.225, 1e-12);
  EXPECT_NEAR(standard_atmosphere(0.0).speed_of_sound, 340.29, 1e-4 * 340.29);
  EXPECT_NEAR(standard_atmosphere(3000.0).density, 0.90925, 1e-4 * 0.90925);
  EXPECT_NEAR(standard_atmosphere(3000.0).speed_of_sound, 328.58, 1e-4 * 328.58);
}

namespace {
Aircraft consistent_aircraft() {
  Aircraft a;
  a.name = "small";
  a.rotor.radius = 1.0;
  a.rotor.blade.station = {0.0, 1.0};
  for (const char* c : {column::mass_per_length, column::ei_flap, column::ei_lag, column::gj})
    a.rotor.blade.column[c] = {1.0, 1.0};
  a.wing.length = 2.0;
  a.wing.sections.station = {0.0, 2.0};
  for (const char* c : {column::mass_per_length, column::ei_beam, column::ei_chord, column::gj})
    a.wing.sections.column[c] = {1.0, 1.0};
  return a;
}
}  // namespace

TEST(ValidateAircraft, ConsistentAircraftHasNoIssue) {
  const auto r = validate(consistent_aircraft());
  EXPECT_TRUE(r.ok()) << r.format();
}

TEST(ValidateAircraft, ReportsEveryIssueAtOnce) {
  auto a = consistent_aircraft();
  a.rotor.blade_count = 1;                       // 1
  a.rotor.hub.delta3 = 2.0;                      // 2: beyond 75 deg
  a.rotor.blade.column[column::gj] = {1.0, -1};  // 3
  a.wing.sections.station = {0.0, 1.5};          // 4: does not reach the tip
  a.pylon.mass = -3.0;                           // 5
  const auto r = validate(a);
  ASSERT_EQ(r.issues.size(), 5u) << r.format();
  auto has = [&](const std::string& key) {
    for (const auto& i : r.issues)
      if (i.key == key) return true;
    return false;
  };
  EXPECT_TRUE(has("rotor.blade_count"));
  EXPECT_TRUE(has("rotor.hub.delta3"));
  EXPECT_TRUE(has("rotor.blade.gj[1]"));
  EXPECT_TRUE(has("wing.sections.station[1]"));
  EXPECT_TRUE(has("pylon.mass"));
  EXPECT_NE(r.format().find("pylon.mass = -3, expected >= 0"), std::string::npos) << r.format();
}

// The feather-stop hardware of the aircraft: gimbal stops the wrong way round and without stiffness, a wing-strip
// lift slope of 0 and a drag coefficient that is not finite are each reported at their key; sensible ones pass.
TEST(ValidateAircraft, FeatherStopHardwareIssuesAreReportedAtTheirKeys) {
  auto a = consistent_aircraft();
  a.rotor.hub.flapping_stops = FlappingStops{-0.2, 0.2, 1.0e4};
  a.wing.strip_lift_slope = 6.2832;
  a.wing.strip_drag = std::array<double, 3>{0.008, 0.0, 0.0};
  EXPECT_TRUE(validate(a).ok()) << validate(a).format();
  a.rotor.hub.flapping_stops = FlappingStops{0.2, -0.2, 0.0};  // upper below lower, no stiffness
  a.wing.strip_lift_slope = 0.0;
  a.wing.strip_drag = std::array<double, 3>{std::nan(""), 0.0, 0.0};
  const auto r = validate(a);
  ASSERT_EQ(r.issues.size(), 4u) << r.format();
  for (const char* key : {"rotor.hub.flapping_stops.upper", "rotor.hub.flapping_stops.stiffness", "wing.strip_lift_slope",
                          "wing.strip_drag[0]"}) {
    bool found = false;
    for (const auto& i : r.issues) found = found || i.key == key;
    EXPECT_TRUE(found) << key << "\n" << r.format();
  }
}

// A stiffness nine or more orders of magnitude below the rest of its table (1e-300: products of it underflow in
// the Myklestad and finite-element solvers) is reported with its key; 1e-9 of the largest still passes.
TEST(ValidateAircraft, StiffnessFarBelowTheRestOfItsTableIsAnIssue) {
  auto a = consistent_aircraft();
  a.rotor.blade.column[column::ei_flap] = {1.0, 1e-300};
  a.wing.sections.column[column::gj] = {1.0, 0.99e-9};
  a.wing.sections.column[column::ei_beam] = {1.0, 1e-9};  // at the limit: admitted
  const auto r = validate(a);
  ASSERT_EQ(r.issues.size(), 2u) << r.format();
  EXPECT_EQ(r.issues[0].key, "rotor.blade.ei_flap[1]");
  EXPECT_EQ(r.issues[1].key, "wing.sections.gj[1]");
  EXPECT_NE(r.format().find("at least 1e-09 times the column's largest value 1"), std::string::npos) << r.format();
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
