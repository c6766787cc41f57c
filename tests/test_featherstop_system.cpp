// The feather-stop system: the exact Jacobian (forward-mode duals) against central differences of the
// right-hand side, its use by linearize(), the loads sampled at their
// own rate, and the step limit from the excitation's time scale (a rotor at rest meeting a gust).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/featherstop/featherstop_excitation.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "featherstop_test_models.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;
namespace test_models = ff::featherstop::testing;
using test_models::busy_state;

namespace {

// Central differences with step h_c = 1e-6 max(1, |x_c|): truncation h^2/6 |f'''| plus rounding
// eps |f| / h, about 1e-10 of the entries' scale here. The check allows 1e-6 of the column's largest
// entry plus 1e-8 of the matrix's (entries of columns that are nearly zero), which leaves room for a
// difference straddling a break of the piecewise-linear airfoil table (where the exact one-sided slope
// and the difference quotient differ by O(h / table spacing)).
void expect_jacobian_matches_differences(const FeatherStopModel& m, double t, bool locked) {
  const FeatherStopDynamics d(m);
  const Eigen::VectorXd x = busy_state(d);
  const Eigen::MatrixXd J = d.jacobian(t, x, locked);
  const int N = d.layout().state_size;
  ASSERT_EQ(J.rows(), N);
  ASSERT_TRUE(J.allFinite());
  Eigen::MatrixXd D(N, N);
  for (int c = 0; c < N; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x, fp, fm;
    xp(c) += h;
    xm(c) -= h;
    ASSERT_TRUE(d.rhs(t, xp, locked, fp));
    ASSERT_TRUE(d.rhs(t, xm, locked, fm));
    D.col(c) = (fp - fm) / (2.0 * h);
  }
  const double scale = D.cwiseAbs().maxCoeff();
  for (int c = 0; c < N; ++c) {
    const double col = D.col(c).cwiseAbs().maxCoeff();
    for (int r = 0; r < N; ++r)
      EXPECT_NEAR(J(r, c), D(r, c), 1e-6 * col + 1e-8 * scale)
          << "d " << r << " / d " << c << " (state size " << N << ")";
  }
}

TEST(FeatherStopJacobian, PrescribedSpeedGimbalAirloadsInflowEqualsCentralDifferences) {
  expect_jacobian_matches_differences(test_models::semispan_like(false, false), 0.45, false);
}

TEST(FeatherStopJacobian, FreeSpeedWingStripsEqualsCentralDifferences) {
  expect_jacobian_matches_differences(test_models::semispan_like(true, true), 0.45, false);
}

TEST(FeatherStopJacobian, WingInterferenceEqualsCentralDifferences) {
  FeatherStopModel m = test_models::semispan_like(false, false);
  m.interference.enabled = true;
  m.interference.section = {1.5, 0.15};
  m.interference.placement.le_to_conversion_axis = -1.0;  // the disk 1.9 m ahead of the leading edge
  m.interference.placement.angle_of_attack = 2.0 * kDegToRad;
  expect_jacobian_matches_differences(m, 0.45, false);
}

TEST(FeatherStopJacobian, LockedGimbalEqualsCentralDifferences) {
  expect_jacobian_matches_differences(test_models::semispan_like(true, false), 0.3, true);
}

TEST(FeatherStopJacobian, LinearizeIsTheJacobianOnTheRetainedStates) {
  const FeatherStopModel m = test_models::semispan_like(false, false);
  const Linearization lin = linearize(m, RunOptions{}, 0.1);
  const FeatherStopDynamics d(m);
  const Eigen::MatrixXd J = d.jacobian(0.1, d.undeflected_state(), false);
  const auto& L = d.layout();
  // Retained: coordinates, rates, induced velocity (the work state is left out).
  ASSERT_EQ(lin.A.rows(), 2 * L.n + 1);
  EXPECT_EQ((lin.A.topLeftCorner(2 * L.n, 2 * L.n) - J.topLeftCorner(2 * L.n, 2 * L.n)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(lin.A(2 * L.n, 2 * L.n), J(L.inflow, L.inflow));
  EXPECT_EQ(lin.state_names.back(), "induced_velocity");
}

TEST(FeatherStopSampling, LoadsAtTheirOwnRateEqualTheLoadsOfTheFullRun) {
  FeatherStopModel m = test_models::semispan_like(false, false);
  // The benchmark's configuration (the test model's delta-3, cyclic, gravity and anisotropic restraint
  // let the gimbal diverge within 0.2 s).
  m.rotor.controls.delta3 = 0.0;
  m.rotor.controls.lateral_cyclic = 0.0;
  m.rotor.gimbal.restraint = rotor::HubRestraint(5.0e4, 5.0e4);
  m.flight.gravity = 0.0;
  m.flight.wing_angle_of_attack = 0.0;
  RunOptions all;
  all.end_time = 0.1;  // (the gimbal of this model diverges after about 0.17 s)
  all.sample_rate = 400.0;
  RunOptions every4 = all;
  every4.loads_sample_rate = 100.0;
  const FeatherStopResult a = simulate(m, all), b = simulate(m, every4);
  ASSERT_EQ(a.summary.status, ff::Status::ok) << a.summary.message;
  ASSERT_EQ(b.summary.status, ff::Status::ok) << b.summary.message;
  EXPECT_TRUE(a.load_time.empty());
  ASSERT_EQ(b.time.size(), a.time.size());
  ASSERT_EQ(b.load_time.size(), (a.time.size() - 1) / 4 + 1);
  // The same integration (states from the dense output, no evaluation in between), so the states agree
  // exactly and the load channels of b are a's at every fourth sample.
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    const Channel& ca = a.channels[c];
    const Channel& cb = b.channels[c];
    ASSERT_EQ(ca.name, cb.name);
    EXPECT_EQ(ca.load, cb.load);
    if (!cb.load) {
      ASSERT_EQ(cb.values.size(), ca.values.size()) << ca.name;
      for (std::size_t i = 0; i < ca.values.size(); ++i) EXPECT_EQ(cb.values[i], ca.values[i]) << ca.name << " " << i;
    } else {
      ASSERT_EQ(cb.values.size(), b.load_time.size()) << ca.name;
      for (std::size_t i = 0; i < cb.values.size(); ++i) EXPECT_EQ(cb.values[i], ca.values[4 * i]) << ca.name << " " << i;
    }
  }
  RunOptions bad = all;
  bad.loads_sample_rate = 300.0;  // 400 / 300 is not whole
  EXPECT_THROW((void)simulate(m, bad), std::invalid_argument);
}

TEST(FeatherStopSampling, LoadsBetweenEvaluationsAreTheCubicThroughTheFourNearest) {
  FeatherStopModel m = test_models::semispan_like(false, false);
  m.rotor.controls.delta3 = 0.0;  // the configuration of the test above (no divergence within 0.1 s)
  m.rotor.controls.lateral_cyclic = 0.0;
  m.rotor.gimbal.restraint = rotor::HubRestraint(5.0e4, 5.0e4);
  m.flight.gravity = 0.0;
  m.flight.wing_angle_of_attack = 0.0;
  RunOptions all;
  all.end_time = 0.05;
  all.sample_rate = 400.0;
  RunOptions half = all;
  half.loads_evaluation_rate = 200.0;  // every other load sample evaluated
  const FeatherStopResult a = simulate(m, all), b = simulate(m, half);
  ASSERT_EQ(a.summary.status, ff::Status::ok) << a.summary.message;
  ASSERT_EQ(b.summary.status, ff::Status::ok) << b.summary.message;
  ASSERT_EQ(b.time.size(), a.time.size());
  const std::size_t n = a.time.size();
  ASSERT_EQ(n % 2, 1u);  // 21 samples: the last (evaluated) is even
  // The integration does not see the evaluations, so states and evaluated loads are a's bit for bit; a
  // sample between is the Lagrange cubic through the evaluated samples two on each side (three and one at
  // the run's ends), to the round-off of its weights (1e-12 of the channel's peak).
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    const auto& va = a.channels[c].values;
    const auto& vb = b.channels[c].values;
    ASSERT_EQ(vb.size(), n) << a.channels[c].name;
    double peak = 0.0;
    for (double v : va) peak = std::max(peak, std::abs(v));
    for (std::size_t i = 0; i < n; ++i) {
      if (!a.channels[c].load || i % 2 == 0) {
        EXPECT_EQ(vb[i], va[i]) << a.channels[c].name << " " << i;
        continue;
      }
      std::size_t lo = i >= 3 ? i - 3 : 0;
      if (lo + 6 > n - 1) lo = n - 1 - 6;
      double v = 0.0;
      for (std::size_t p = lo; p <= lo + 6; p += 2) {
        double w = 1.0;
        for (std::size_t q = lo; q <= lo + 6; q += 2)
          if (q != p) w *= (b.time[i] - b.time[q]) / (b.time[p] - b.time[q]);
        v += w * va[p];
      }
      EXPECT_NEAR(vb[i], v, 1e-12 * peak) << a.channels[c].name << " " << i;
    }
  }
  RunOptions most = all;
  most.loads_evaluation_rate = 300.0;  // at least 300 per second of 400: every sample evaluated
  const FeatherStopResult c = simulate(m, most);
  for (std::size_t ch = 0; ch < a.channels.size(); ++ch) EXPECT_EQ(c.channels[ch].values, a.channels[ch].values);
}

TEST(FeatherStopExcitation, RotorAtRestMeetsAGustWithoutACaseStepLimit) {
  // The rotor held at 0 rpm (no blade airloads: the gust acts on the wing strips); the 1-cosine gust
  // lasts L_g / U = 0.1 s. The step limit from the gust's own duration resolves it without run.max_step.
  FeatherStopModel m = test_models::semispan_like(false, true);
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  m.rotor.airfoils = nullptr;
  m.rotor.inflow = InflowModel::none;
  m.rotor.blade_modes.reference_rotor_speed = 0.0;  // the mode frequencies are the blades' at rest
  FeatherStopModel calm = m;
  m.excitation.gust.vertical = {GustProfile::one_minus_cosine, 10.0, 0.0, 0.3, 9.0};
  EXPECT_NEAR(excitation_time_scale(m, 1.0), 0.1, 1e-15);
  EXPECT_EQ(excitation_time_scale(calm, 1.0), 0.0);
  RunOptions opt;
  opt.end_time = 1.0;
  opt.sample_rate = 100.0;
  const FeatherStopResult r = simulate(m, opt);
  RunOptions calm_opt = opt;
  calm_opt.max_step = 0.01;  // the same steps as the gust run until the gust
  const FeatherStopResult r0 = simulate(calm, calm_opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  ASSERT_EQ(r0.summary.status, ff::Status::ok) << r0.summary.message;
  EXPECT_LE(r.statistics.last_step, 0.01 + 1e-12);
  // The gust is in the response: the calm run's to the integrator's tolerance before 0.3 s (rtol 1e-6),
  // 1 % of the wing response or more after.
  const auto& q = r.channels.front().values;
  const auto& q0 = r0.channels.front().values;
  double before = 0.0, after = 0.0, scale = 1e-12;
  for (double v : q0) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const double d = std::abs(q[i] - q0[i]);
    if (r.time[i] < 0.3 - 1e-9) before = std::max(before, d);
    else after = std::max(after, d);
  }
  EXPECT_LT(before, 1e-4 * scale);
  EXPECT_GT(after, 1e-2 * scale);
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
