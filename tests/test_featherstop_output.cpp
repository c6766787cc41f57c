// Feather-stop result files: units in the CSV headers, angles in degrees, rpm column, peaks in the summary.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/featherstop_output.hpp"
#include "core/units.hpp"
#include "test_support.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;
using namespace ff::io;

namespace {
// Values pass through one multiplication and a %.10g-or-better text round trip.
constexpr double kTextRoundTrip = 1e-8;

FeatherStopResult synthetic() {
  FeatherStopResult r;
  for (int i = 0; i <= 100; ++i) r.time.push_back(0.01 * i);
  Channel speed{"rotor_speed", dim::frequency, false, false, {}};
  Channel flap{"blade1_flap", dim::none, true, false, {}};
  Channel force{"hub_force_X", dim::force, false, true, {}};
  Channel modal_rate{"zeta1_rate", dim::frequency, false, false, {}};  // rate of a dimensionless (blade) modal coordinate
  Channel wing{"q1", dim::length, false, false, {}};                  // a wing-pylon modal coordinate: a length
  for (double t : r.time) {
    speed.values.push_back(40.0 * (1.0 - t));
    flap.values.push_back(0.1 * std::sin(2.0 * kPi * t));  // peak 0.1 rad at t = 0.25
    force.values.push_back(-500.0 * t);                    // peak |.| 500 N at t = 1
    modal_rate.values.push_back(0.0);
    wing.values.push_back(0.0254 * (1.0 + t));  // 1 in at t = 0
  }
  r.channels = {speed, flap, force, modal_rate, wing};
  r.coordinate_names = {"psi", "a_prime"};
  r.final_coordinates = {12.0, 0.01};
  r.final_rates = {0.0, 0.0};
  r.summary.status = ff::Status::runaway;
  r.summary.message = "a_prime beyond the runaway angle";
  return r;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST(FeatherStopOutput, HeadersCarryUnitsAndAnglesAreDegrees) {
  const auto& u = *find_unit_system("in-lbf-s");
  const auto r = synthetic();
  const auto csv = time_history_table(r).to_string(u);
  const auto header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find("time [s]"), std::string::npos) << header;
  EXPECT_NE(header.find("rotor_speed [rad/s]"), std::string::npos) << header;
  EXPECT_NE(header.find("rotor_speed_rpm [rpm]"), std::string::npos) << header;
  EXPECT_NE(header.find("zeta1_rate [1/s]"), std::string::npos) << header;  // not rad/s: zeta1 is not an angle
  EXPECT_NE(header.find("q1 [in]"), std::string::npos) << header;  // in the case's length unit
  EXPECT_NE(header.find("blade1_flap [deg]"), std::string::npos) << header;
  EXPECT_NE(header.find("hub_force_X [lbf]"), std::string::npos) << header;
  // first data row: 40 rad/s = 381.97 rpm, flap 0, force 0
  std::istringstream rows(csv.substr(csv.find('\n') + 1));
  std::string first;
  std::getline(rows, first);
  std::stringstream cells(first);
  std::string cell;
  std::vector<double> v;
  while (std::getline(cells, cell, ',')) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 7u);  // time, rotor_speed, rotor_speed_rpm, flap, force, zeta1_rate, q1
  EXPECT_NEAR(v[1], 40.0, kTextRoundTrip * 40.0);
  EXPECT_NEAR(v[6], 1.0, kTextRoundTrip);  // 0.0254 m
  EXPECT_NEAR(v[2], 40.0 * 60.0 / (2.0 * kPi), kTextRoundTrip * 400.0);
}

TEST(FeatherStopOutput, SummaryHasPeaksStatusAndFinalState) {
  const auto& u = *find_unit_system("in-lbf-s");
  const ff::testing_support::ScratchFolder scratch("featherstop-output");
  const auto& dir = scratch.dir;
  FeatherStopModel m;
  m.title = "synthetic";
  RunOptions o;
  write_featherstop(m, o, synthetic(), dir, u, {{"notes", {"a note"}}});
  ASSERT_TRUE(std::filesystem::exists(dir / "time_history.csv"));
  const auto j = nlohmann::json::parse(read(dir / "summary.json"));
  EXPECT_EQ(j["status"], "runaway");
  EXPECT_EQ(j["message"], "a_prime beyond the runaway angle");
  EXPECT_EQ(j["notes"][0], "a note");
  EXPECT_EQ(j["coordinate_names"][1], "a_prime");
  EXPECT_NEAR(j["final_state"]["coordinates_si"]["psi"].get<double>(), 12.0, 0.0);
  const auto& ch = j["channels"];
  ASSERT_EQ(ch.size(), 5u);
  EXPECT_EQ(ch[1]["unit"], "deg");
  EXPECT_NEAR(ch[1]["peak_abs"].get<double>(), 0.1 / kDegToRad, 1e-12);  // sin peak sampled at t = 0.25
  EXPECT_NEAR(ch[1]["time_of_peak"].get<double>(), 0.25, 1e-12);
  EXPECT_EQ(ch[2]["unit"], "lbf");
  EXPECT_NEAR(ch[2]["peak_abs"].get<double>(), 500.0 / kNewtonsPerPoundForce, 1e-9);
  EXPECT_NEAR(ch[2]["time_of_peak"].get<double>(), 1.0, 1e-12);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
