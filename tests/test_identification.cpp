// Modal identification from free decays: matrix pencil (one channel) and ERA (several) recover known
// modes of synthetic signals with noise; the linear stability eigenvalues agree with the frequency and
// damping identified from the nonlinear feather-stop time history at a stable and a slightly unstable point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <random>
#include <vector>

#include "analysis/featherstop/featherstop_simulation.hpp"
#include "analysis/identification/modal_identification.hpp"
#include "analysis/stability/stability_analysis.hpp"
#include "io/identify_output.hpp"
#include "stability_test_models.hpp"
#include "test_support.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::identification;

namespace {

struct Known {
  double f_hz, zeta;
};

// Two damped modes on two channels (different mode shapes), Gaussian noise of `noise` x the peak.
std::vector<std::vector<double>> synthetic(const std::vector<Known>& modes, double dt, int n, double noise, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<std::vector<double>> ch(2, std::vector<double>(static_cast<std::size_t>(n)));
  const double shape[2][2] = {{1.0, 0.6}, {-0.4, 1.0}};
  for (int c = 0; c < 2; ++c)
    for (int k = 0; k < n; ++k) {
      double v = 0;
      for (std::size_t m = 0; m < modes.size(); ++m) {
        const double w = 2 * kPi * modes[m].f_hz, s = modes[m].zeta * w, wd = w * std::sqrt(1 - modes[m].zeta * modes[m].zeta);
        v += shape[c][m] * std::exp(-s * k * dt) * std::cos(wd * k * dt + 0.3 * static_cast<double>(m + c));
      }
      ch[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)] = v;
    }
  for (auto& c : ch)
    for (auto& v : c) v += noise * 1.6 * g(gen);
  return ch;
}

const IdentifiedMode* near_frequency(const IdentificationResult& r, double f_hz) {
  const IdentifiedMode* best = nullptr;
  for (const auto& m : r.modes)
    if (m.energy_share > 0.02 && (!best || std::abs(m.frequency - 2 * kPi * f_hz) < std::abs(best->frequency - 2 * kPi * f_hz)))
      best = &m;
  return best;
}

const featherstop::Channel& channel(const featherstop::FeatherStopResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.name == name) return c;
  throw std::runtime_error("no channel " + name);
}

}  // namespace

TEST(Identification, MatrixPencilAndEraRecoverTwoModesFromNoisySignals) {
  // 3 Hz / 2 % and 7.5 Hz / 5 %, 4 s at 200 Hz, noise 2 % of the peak (seeded). Over 20 seeds the
  // pencil's scatter was below 0.2 % in frequency and 0.002 in damping ratio; bounds 0.5 % and 0.004.
  const std::vector<Known> modes{{3.0, 0.02}, {7.5, 0.05}};
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto ch = synthetic(modes, 0.005, 800, 0.02, seed);
    IdentificationOptions o;
    o.singular_tolerance = 0.05;  // above the noise floor of the singular values
    for (int channels : {1, 2}) {
      std::vector<std::vector<double>> use(ch.begin(), ch.begin() + channels);
      const auto r = identification::run({use, 0.005}, o);
      EXPECT_EQ(r.method, channels == 1 ? "matrix_pencil" : "era");
      for (const auto& k : modes) {
        const auto* m = near_frequency(r, k.f_hz);
        ASSERT_NE(m, nullptr);
        EXPECT_NEAR(m->frequency / (2 * kPi * k.f_hz), 1.0, 5e-3) << "seed " << seed << ", " << channels << " channels";
        EXPECT_NEAR(m->damping_ratio, k.zeta, 4e-3) << "seed " << seed << ", " << channels << " channels";
      }
      // what the fit leaves is the noise: its rms is ~0.09 of the decaying signal's rms over the window
      EXPECT_LT(r.fit_residual, 0.15);
    }
  }
}

TEST(Identification, NoiseFreeSignalGivesTheModesToRoundOff) {
  const std::vector<Known> modes{{3.0, 0.02}, {7.5, -0.01}};
  const auto ch = synthetic(modes, 0.005, 600, 0.0, 1u);
  IdentificationOptions o;
  o.order = 4;
  const auto r = identification::run({{ch[0]}, 0.005}, o);
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_NEAR(r.modes[0].frequency / (2 * kPi * 3.0 * std::sqrt(1 - 0.02 * 0.02)), 1.0, 1e-8);
  EXPECT_NEAR(r.modes[0].damping_ratio, 0.02, 1e-8);
  EXPECT_NEAR(r.modes[1].damping_ratio, -0.01, 1e-8);
  EXPECT_TRUE(r.modes[0].stable);
  EXPECT_EQ(r.summary.status, Status::ok) << r.summary.message;
  EXPECT_EQ(r.summary.counters.iterations, 5);  // order 4 and the 4 stabilisation orders
  EXPECT_EQ(r.summary.counters.points, 600);
}

TEST(Identification, ZeroOrNonFiniteSignalsAreTheSummarysStatusNotModes) {
  // A signal that is zero in the window has no decay to fit (every singular value of its Hankel matrix is
  // 0): singular, no modes. A NaN sample (a diverged simulation's history): not_finite, no modes.
  const std::vector<double> zero(200, 0.0);
  const auto z = identification::run({{zero}, 0.005});
  EXPECT_EQ(z.summary.status, Status::singular) << z.summary.message;
  EXPECT_TRUE(z.modes.empty());
  auto ch = synthetic({{3.0, 0.02}}, 0.005, 200, 0.0, 1u);
  ch[0][50] = std::nan("");
  const auto n = identification::run({{ch[0]}, 0.005});
  EXPECT_EQ(n.summary.status, Status::not_finite) << n.summary.message;
  EXPECT_TRUE(n.modes.empty());
  EXPECT_STREQ(to_string(n.summary.status), "not_finite");
}

// A mode's amplitude is its largest residue over the channels, in that channel's unit: channel a [in] carries
// the 2-Hz mode with amplitude 1 (and the 7-Hz one with 0.6), channel b [deg] the 7-Hz mode with 1 (the 2-Hz one
// with 0.4), so the 2-Hz amplitude is 1 in and the 7-Hz one 1 deg (A cos(w t + phi) e^(-s t) has |2 R| = A).
// Noise-free exponentials: the pencil's fit is exact up to the window mean taken out (a constant, the real pole
// at 0 Hz) and round-off, 1e-6 of the amplitudes checked here. modes.csv names the unit per row (the channels'
// units differ); with channel a alone, in its header.
TEST(Identification, AmplitudesAreInTheirChannelsUnit) {
  const double dt = 0.005;
  const auto ch = synthetic({{2.0, 0.02}, {7.0, 0.03}}, dt, 600, 0.0, 1u);
  HistoryTable t;
  t.names = {"time", "a", "b"};
  t.units = {"s", "in", "deg"};
  t.columns.resize(3);
  for (std::size_t k = 0; k < ch[0].size(); ++k) t.columns[0].push_back(static_cast<double>(k) * dt);
  t.columns[1] = ch[0];
  t.columns[2] = ch[1];
  HistoryRequest request;
  request.history = "synthetic.csv";
  request.channels = {"a", "b"};
  const auto id = identify_history(t, request);
  ASSERT_EQ(id.result.summary.status, Status::ok) << id.result.summary.message;
  EXPECT_EQ(id.channel_units, (std::vector<std::string>{"in", "deg"}));
  ASSERT_EQ(id.amplitude_units.size(), id.result.modes.size());
  const auto unit_of = [&](const IdentifiedMode* m) { return id.amplitude_units[static_cast<std::size_t>(m - id.result.modes.data())]; };
  const auto* m2 = near_frequency(id.result, 2.0);
  const auto* m7 = near_frequency(id.result, 7.0);
  ASSERT_TRUE(m2 && m7);
  EXPECT_EQ(m2->amplitude_channel, 0);
  EXPECT_EQ(unit_of(m2), "in");
  EXPECT_NEAR(m2->amplitude, 1.0, 1e-6);
  EXPECT_EQ(m7->amplitude_channel, 1);
  EXPECT_EQ(unit_of(m7), "deg");
  EXPECT_NEAR(m7->amplitude, 1.0, 1e-6);
  const testing_support::ScratchFolder f("identify_units");
  const auto header = [&](const std::filesystem::path& dir) {
    std::ifstream in(dir / "modes.csv");
    std::string line;
    std::getline(in, line);
    return line;
  };
  io::write_identify(id, request, f.dir / "mixed");
  EXPECT_EQ(header(f.dir / "mixed"), "frequency [Hz],damping_ratio [-],real_part [1/s],amplitude [amplitude_unit],"
                                     "amplitude_unit,energy_share [-],stable,stable_orders [-]");
  request.channels = {"a"};
  io::write_identify(identify_history(t, request), request, f.dir / "one");
  EXPECT_EQ(header(f.dir / "one"),
            "frequency [Hz],damping_ratio [-],real_part [1/s],amplitude [in],energy_share [-],stable,stable_orders [-]");
}

TEST(Identification, LinearEigenvaluesAgreeWithTheNonlinearTimeHistory) {
  // A windmilling rigid propeller on pylon pitch and yaw springs (the classical whirl-flutter model) at
  // a stable and a slightly unstable airspeed: the linear stability analysis (trim, linearisation) and
  // the feather-stop simulation from the same trim with a small pylon pitch-rate kick, identified by ERA
  // on the pitch and yaw coordinates. Frequency within 1 %, damping ratio within 0.005 (the bounds;
  // the kick of 1e-3 rad/s keeps the nonlinear terms ~1e-6).
  stability_test::RotorSpec spec;
  spec.chord = 0.12;
  spec.strip_mass = 0.1;
  const double omega = 40.0;
  stability::StabilityOptions o;
  o.trim.windmilling = true;
  o.rotor_speeds = {omega};
  for (double U = 20.0; U <= 300.0; U += 10.0) o.airspeeds.push_back(U);
  // The first pylon stiffness (uncoupled frequency) of the list whose boundary falls inside the range.
  featherstop::FeatherStopModel m;
  stability::Boundary b;
  for (double wp : {10.0, 20.0, 40.0, 80.0}) {
    m = stability_test::strip_rotor(spec, 0.0, omega);
    stability_test::pivoted_pylon(m, 30.0, wp, wp, 1.0, 0.005);
    const auto sweep = stability::run(m, o);
    ASSERT_TRUE(sweep.ok()) << sweep.summary.message;
    b = sweep.sweeps[0].boundary;
    std::printf("pylon %.0f rad/s: boundary %s at %.2f m/s (%s, %.3f Hz)\n", wp, b.kind.c_str(), b.airspeed, b.mode.c_str(),
                b.frequency / (2 * kPi));
    if (b.kind == "flutter") break;
  }
  ASSERT_EQ(b.kind, "flutter") << "the test model should whirl-flutter in the range";
  for (double U : {0.85 * b.airspeed, 1.03 * b.airspeed}) {
    const auto p = stability::analyse_point(m, omega, U, o);
    ASSERT_TRUE(p.ok()) << p.summary.message;
    auto run = stability::operating_model(m, omega, U);
    run.rotor.controls.collective = rotor::CollectiveSchedule::constant(p.collective);
    featherstop::RunOptions ro;
    ro.initial = featherstop::InitialCondition::trimmed;
    ro.end_time = 6.0;
    ro.sample_rate = 200.0;
    ro.relative_tolerance = 1e-9;
    ro.absolute_tolerance = 1e-12;
    ro.initial_state = {{"q1_rate", 1e-3}};
    const auto r = featherstop::simulate(run, ro);
    ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
    std::vector<std::vector<double>> ch;
    for (const char* name : {"q1", "q2"}) {
      auto v = channel(r, name).values;
      const double trim = v.front();  // the decay is about the trimmed state
      for (auto& x : v) x -= trim;
      ch.push_back(v);
    }
    IdentificationOptions io;
    io.order = 4;
    const auto id = identification::run({ch, 1.0 / ro.sample_rate}, io);
    for (const auto& mode : p.modes) {
      const IdentifiedMode* best = nullptr;
      for (const auto& im : id.modes)
        if (!best || std::abs(im.pole - mode.eigenvalue) < std::abs(best->pole - mode.eigenvalue)) best = &im;
      ASSERT_NE(best, nullptr);
      std::printf("U %.2f m/s: linear %.4f Hz zeta %+.5f; identified %.4f Hz zeta %+.5f (energy %.2f)\n", U,
                  mode.frequency / (2 * kPi), mode.damping_ratio, best->frequency / (2 * kPi), best->damping_ratio,
                  best->energy_share);
      EXPECT_NEAR(best->frequency / mode.frequency, 1.0, 0.01);
      EXPECT_NEAR(best->damping_ratio, mode.damping_ratio, 0.005);
    }
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
