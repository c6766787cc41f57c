// Stability trim robustness: the safeguarded root finder (bracket, Illinois, bisection fallback) on
// residuals with known roots, a jump without a root, a hole where the residual cannot be evaluated and no
// sign change; the windmilling trim from a far first guess and its reported coordinate residual.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/stability/linear_system.hpp"
#include "analysis/stability/root_bracket.hpp"
#include "analysis/stability/stability_analysis.hpp"
#include "analysis/stability/stability_case.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "io/stability_input.hpp"
#include "stability_test_models.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::stability;

namespace {

BracketSettings wide() {
  BracketSettings s;
  s.step = 0.1;
  s.lower = -10.0;
  s.upper = 10.0;
  s.x_tolerance = 1e-13;
  return s;
}

}  // namespace

TEST(StabilityTrim, RootFinderSolvesWallisCubic) {
  // x^3 - 2x - 5 = 0 (Wallis, the classic test of Newton's method): x = 2.0945514815423265...
  const auto f = [](double x, std::string*) -> std::optional<double> { return x * x * x - 2.0 * x - 5.0; };
  const BracketResult r = find_root(f, 0.0, wide());
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.x, 2.0945514815423265, 1e-12);  // bracket 1e-13; bound 1e-12
  EXPECT_LT(r.evaluations, 40);                    // bracketing ~6, Illinois superlinear
}

TEST(StabilityTrim, RootFinderStepsOverAJumpToTheRoot) {
  // f jumps by +0.5 at x = 1 (a stall break) and has its one root at 1.5: the bracket from 0 contains both.
  const auto f = [](double x, std::string*) -> std::optional<double> { return x - 2.0 + (x > 1.0 ? 0.5 : 0.0); };
  const BracketResult r = find_root(f, 0.0, wide());
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.x, 1.5, 1e-12);
}

TEST(StabilityTrim, RootFinderReportsASignChangeWithoutARoot) {
  // f < 0 below 1.3 and > 0 above: the bracket shrinks onto the jump, which is reported, not returned.
  const auto f = [](double x, std::string*) -> std::optional<double> { return x < 1.3 ? x - 2.0 : x + 1.0; };
  const BracketResult r = find_root(f, 0.0, wide());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.bracketed);
  EXPECT_NE(r.reason.find("jump"), std::string::npos) << r.reason;
  EXPECT_LE(r.a, 1.3);
  EXPECT_GE(r.b, 1.3);
  EXPECT_LT(r.b - r.a, 1e-12);
}

TEST(StabilityTrim, RootFinderWalksPastPointsItCannotEvaluate) {
  // No value in (0.25, 0.75) (an inner solve that fails there); the root 2 lies beyond.
  const auto f = [](double x, std::string* why) -> std::optional<double> {
    if (x > 0.25 && x < 0.75) {
      *why = "no equilibrium";
      return std::nullopt;
    }
    return x - 2.0;
  };
  const BracketResult r = find_root(f, 0.0, wide());
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.x, 2.0, 1e-12);
}

TEST(StabilityTrim, RootFinderReportsNoSignChange) {
  const auto f = [](double x, std::string*) -> std::optional<double> { return x * x + 1.0; };
  const BracketResult r = find_root(f, 0.0, wide());
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.bracketed);
  EXPECT_NE(r.reason.find("no sign change"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.x, 0.0, 0.1);  // the smallest |f| found: the grid point nearest the minimum
}

TEST(StabilityTrim, WindmillingTrimFromAFarGuessFindsTheIdealTwistsZeroCollective) {
  // Twist atan(U / (Omega r)): alpha = 0 at every strip at zero collective, no drag, so zero torque there
  // (eq. 134 exactly). From a guess 15 deg off the bracket search must still find it, and the
  // coordinates' equilibrium residual is reported and small.
  const stability_test::RotorSpec spec;
  const double omega = 30.0, U = 0.7 * omega * spec.radius;
  auto m = stability_test::strip_rotor(spec, U, omega);
  m.rotor.flapping = featherstop::FlappingModel::gimbal;
  TrimSettings t;
  t.windmilling = true;
  t.initial_collective = 15.0 * kDegToRad;  // inside the +-20 deg search
  const auto eq = trim_equilibrium(operating_model(m, omega, U), t);
  EXPECT_LT(std::abs(eq.collective), 1e-9);
  EXPECT_LT(std::abs(eq.torque), 1e-6);
  EXPECT_GT(eq.torque_evaluations, 2);
  EXPECT_LE(eq.residual, 1e-8 * eq.initial_residual + 1e-10);
}

// A gimballed strip rotor at zero airspeed with profile drag (cd0 0.01): drag absorbs torque at every
// collective, so no windmilling equilibrium exists.
featherstop::FeatherStopModel still_air_gimbal_rotor_with_drag(double omega) {
  const stability_test::RotorSpec spec;
  auto m = stability_test::strip_rotor(spec, 0.0, omega);
  m.rotor.airfoils = stability_test::lift_only_set(0.01);
  m.rotor.flapping = featherstop::FlappingModel::gimbal;
  return m;
}

TEST(StabilityTrim, NoWindmillingCollectiveWithDragInStillAirIsReportedWithTheReason) {
  // At zero airspeed lift is normal to the disc and drag (cd0 0.01) always absorbs torque: no collective
  // gives zero torque (windmilling needs an axial flow), so the trim fails with the search's reason.
  const double omega = 30.0;
  const auto m = still_air_gimbal_rotor_with_drag(omega);
  TrimSettings t;
  t.windmilling = true;
  t.collective_search = 10.0 * kDegToRad;
  try {
    (void)trim_equilibrium(operating_model(m, omega, 0.0), t);
    FAIL() << "a windmilling collective was found in still air with drag";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no sign change"), std::string::npos) << e.what();
  }
}

TEST(StabilityTrim, AStillAirWindmillingPointFailsAsNotConvergedAndTheSweepSaysSo) {
  // The still-air rotor above (drag absorbs torque at every collective) as a sweep point: the trim's
  // search ends without a root, so the point's status is not_converged (not failed or not_finite), the
  // sweep's summary takes it (first failed point) and counts the point.
  const double omega = 30.0;
  const auto m = still_air_gimbal_rotor_with_drag(omega);
  StabilityOptions o;
  o.rotor_speeds = {omega};
  o.airspeeds = {0.0};
  o.trim.windmilling = true;
  o.trim.collective_search = 10.0 * kDegToRad;
  o.locate_boundary = false;
  try {
    (void)analyse_point(m, omega, 0.0, o);
    FAIL() << "a windmilling collective was found in still air with drag";
  } catch (const PointError& e) {
    EXPECT_EQ(e.status, Status::not_converged) << e.what();
  }
  const auto r = stability::run(m, o);
  ASSERT_EQ(r.sweeps.size(), 1U);
  ASSERT_EQ(r.sweeps[0].points.size(), 1U);
  const auto& p = r.sweeps[0].points[0];
  EXPECT_FALSE(p.ok());
  EXPECT_EQ(p.summary.status, Status::not_converged) << p.summary.message;
  EXPECT_EQ(r.summary.status, Status::not_converged);
  EXPECT_EQ(r.summary.message, p.summary.message);
  EXPECT_EQ(r.summary.counters.points, 1);
  EXPECT_STREQ(to_string(r.summary.status), "not_converged");
}

TEST(StabilityTrim, ContinuationTrimsTheSemispanPointWhereNewtonFromEveryStartFails) {
  // examples/semispan/stability_gimbal_free.yaml at 275 rpm full scale (752.95 rpm model), the sweep's
  // airspeeds 300, 320, 340, 360 kt full scale (56.332 .. 67.598 m/s model), each warm-started from the one
  // below as stability::run does. Past the wing-beam flutter boundary the static deflections grow (blade
  // flap ~9 deg, the Figure 11 table's breaks), and at 360 kt Newton on the coordinates, from the
  // undeflected state or from a neighbouring collective's equilibrium, cycles between the residual's
  // pieces: without the continuation (the 340-kt equilibrium as a start, the walk in collective, the second
  // search) the trim fails, with it the trim converges. The equilibrium is checked independently: the equations of motion
  // evaluated afresh at the returned state and collective give q_ddot = 0 and zero holding torque.
  auto c = io::load_stability_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/semispan/stability_gimbal_free.yaml");
  assemble(c);
  const double omega = 752.95 * kRpmToRadPerSec, r75 = 0.75 * c.featherstop.model.rotor.radius;
  TrimSettings t = c.options.trim;
  Equilibrium near;
  double u_near = 0;
  for (double U : {56.332, 60.087, 63.843}) {
    if (u_near > 0.0) {
      t.start_state = near.x;
      t.initial_collective = near.collective + std::atan2(U, omega * r75) - std::atan2(u_near, omega * r75);
    }
    near = trim_equilibrium(operating_model(c.featherstop.model, omega, U), t);
    u_near = U;
  }
  const double U = 67.598;
  const auto model = operating_model(c.featherstop.model, omega, U);
  t.start_state = near.x;
  t.initial_collective = near.collective + std::atan2(U, omega * r75) - std::atan2(u_near, omega * r75);
  TrimSettings bare = t;
  bare.continuation = false;
  EXPECT_THROW((void)trim_equilibrium(model, bare), SolverError);
  const auto eq = trim_equilibrium(model, t);
  featherstop::FeatherStopModel m = operating_model(c.featherstop.model, omega, U);  // a system of its own
  m.rotor.controls.collective = rotor::CollectiveSchedule::constant(eq.collective);
  m.interference.enabled = false;  // the trim's axisymmetric equilibrium
  const featherstop::FeatherStopDynamics dyn(m);
  Eigen::VectorXd xd;
  featherstop::DynamicsOutputs o;
  ASSERT_TRUE(dyn.rhs(0.0, eq.x, eq.gimbal_locked, xd, &o));
  // q_ddot: the trim's acceptance, 1e-8 of the undeflected start's |q_ddot| (~200 SI); torque: the root
  // finder stops at a ~1e-14 bracket of the collective, torque slope ~1.6e3 N m/rad: 1e-8 N m leaves 300x.
  EXPECT_LE(o.q_ddot.norm(), 1e-8 * eq.initial_residual);
  EXPECT_LE(std::abs(o.drive_torque), 1e-8);
  EXPECT_GT(eq.collective, near.collective);  // windmilling collective rises with airspeed (75.24 deg)
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
