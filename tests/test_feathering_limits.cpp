// Gust and maneuver limits during feathering (src/analysis/limits): the limit search against closed forms, the
// fold-hinge load station against statics, the stopped rotor's gust increment against quasi-static strip theory,
// the reruns at the limits, the maneuver trim's lift, and the case reader's errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "aero/airfoil_set.hpp"
#include "aero/airfoil_table.hpp"
#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/featherstop/featherstop_maneuver.hpp"
#include "analysis/featherstop/featherstop_operating.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "analysis/limits/feathering_limits.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "io/featherstop_output.hpp"
#include "io/limits_input.hpp"

namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

// Four rigid-pitch blades of 8 untwisted strips on a fixed hub (no wing modes unless `wing`), two stiff collective
// blade modes (the station loads need some coordinate; collective modes do not answer a vertical gust's
// antisymmetric load), the thin-airfoil table at M ~ 0 (lift slope 2 pi), no inflow, no gravity.
FeatherStopModel stopped_rotor(bool wing = false) {
  FeatherStopModel m;
  Rotor& r = m.rotor;
  r.blade_count = 4;
  r.radius = 4.0;
  r.mast_length = 0.5;
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    BladeStation s;
    s.radius = 0.5 + (i + 0.5) * 3.5 / n;
    s.width = 3.5 / n;
    s.mass = 3.0;
    s.chord = 0.3;
    s.pitch_inertia = 0.02;
    r.stations.push_back(s);
  }
  std::vector<double> shape, zero(n, 0.0);
  for (const auto& s : r.stations) shape.push_back((s.radius - 0.5) / 3.5);
  r.blade_modes.reference_rotor_speed = 0.0;
  r.blade_modes.modes = {{"flap", BladeModeKind::collective, 300.0, 0.02, shape, zero, zero},
                         {"lag", BladeModeKind::collective, 400.0, 0.02, zero, shape, zero}};
  r.flapping = FlappingModel::rigid_hub;
  r.airfoils = std::make_shared<const aero::AirfoilSet>(std::vector<aero::AirfoilSection>{
      {"thin", 0.0, 1.0, std::make_shared<const aero::AirfoilTable>(aero::thin_airfoil_table())}});
  r.controls.collective = rotor::CollectiveSchedule::constant(85.0 * kDegToRad);
  m.flight.airspeed = 50.0;
  m.flight.density = 1.225;
  m.flight.speed_of_sound = 1e5;  // M ~ 0: the table's slope is 2 pi
  if (wing) {
    // one beam mode of a torsionally rigid wing (strip pitch shapes 0): the wing lift changes with alpha only
    airframe::AirframeMode md;
    md.frequency = 20.0;
    md.generalized_mass = 400.0;
    md.ca.phi_z = 1.0;
    for (int s = 0; s < 4; ++s) {
      const double eta = (s + 0.5) / 4.0;
      md.strips.phi_x.push_back(0.0);
      md.strips.phi_z.push_back(eta * eta);
      md.strips.phi_theta.push_back(0.0);
      WingStrip w;
      w.span = 1.0 + s;
      w.section.chord = 1.5;
      w.section.length = 1.0;
      w.section.lift_slope = 5.7;
      m.wing_pylon.strips.push_back(w);
    }
    m.wing_pylon.modes.push_back(md);
    m.wing_pylon.damping_ratio = {0.02};
    m.flight.wing_angle_of_attack = 2.0 * kDegToRad;
  }
  return m;
}

RunOptions tight_run() {
  RunOptions o;
  o.sample_rate = 400.0;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-10;
  return o;
}

limits::FeatheringLimitsRequest stopped_request() {
  limits::FeatheringLimitsRequest q;
  q.rotor_speeds = {0.0};
  q.hover_rotor_speed = 30.0;
  q.airspeed = 50.0;
  q.load_station_radius = 1.0;
  q.gust_amplitude = 0.5;  // w / U = 0.01: linear strip lift
  q.gust_length = 25.0;    // 0.5 s, long against the blade modes (300 rad/s): quasi-static
  q.settle_time = 0.05;
  q.ring_time = 0.1;
  q.maneuver = false;
  q.limit_iterations = 0;  // the linear scaling (the iterated search: its own check)
  q.gust_allowable.values = {1e9};
  q.maneuver_allowable.values = {1e9};
  return q;
}

// The stopped rotor on a free aircraft: a rigid-body plunge (generalized mass M_a: the airframe without the blades, a
// unit Z_F translation of the conversion axis, the hub and the four wing strips) in place of the wing's mode, or
// ahead of it (keep_wing_mode: the plunge, then the beam mode of stopped_rotor(true)).
FeatherStopModel free_stopped_rotor(double airframe_mass, bool keep_wing_mode = false) {
  FeatherStopModel m = stopped_rotor(true);
  airframe::AirframeMode md;
  md.name = "rigid-body plunge";
  md.rigid_body = true;
  md.frequency = 0.0;
  md.generalized_mass = airframe_mass;
  md.ca.phi_z = 1.0;
  md.strips.phi_x.assign(4, 0.0);
  md.strips.phi_z.assign(4, 1.0);
  md.strips.phi_theta.assign(4, 0.0);
  if (keep_wing_mode) {
    m.wing_pylon.modes.insert(m.wing_pylon.modes.begin(), md);
    m.wing_pylon.damping_ratio.insert(m.wing_pylon.damping_ratio.begin(), 0.0);
  } else {
    m.wing_pylon.modes = {md};
    m.wing_pylon.damping_ratio = {0.0};
  }
  return m;
}

// Sum over strips outboard of the cut of c dr (r - rc).
double strip_moment_arm(const FeatherStopModel& m, double rc) {
  double s = 0.0;
  for (const auto& st : m.rotor.stations)
    if (st.radius > rc) s += st.chord * st.width * (st.radius - rc);
  return s;
}

TEST(FeatheringLimits, AllowableScheduleIsLinearInRpmAndHeldBeyond) {
  limits::AllowableSchedule s;
  s.rpm_percent = {0, 20, 40, 80};
  s.values = {2.2e6, 7.62e5, 4.06e5, 4.06e5};
  EXPECT_DOUBLE_EQ(s.at(0), 2.2e6);
  EXPECT_DOUBLE_EQ(s.at(10), 0.5 * (2.2e6 + 7.62e5));  // the report's schedule, linear between its points
  EXPECT_DOUBLE_EQ(s.at(30), 0.5 * (7.62e5 + 4.06e5));
  EXPECT_DOUBLE_EQ(s.at(100), 4.06e5);
  limits::AllowableSchedule one;
  one.values = {2.2e6};
  EXPECT_DOUBLE_EQ(one.at(55), 2.2e6);
}

// |B + u D| = allowable with B and D constant vectors: the closed-form root of a quadratic in u.
TEST(FeatheringLimits, LimitScaleSolvesTheVectorSumExactly) {
  limits::StationHistory B, D;
  B.time = {0, 1, 2};
  B.flap = {{3.0, 3.0, 3.0}};
  B.lag = {{1.0, 1.0, 1.0}};
  D.time = B.time;
  D.flap = {{0.0, 0.5, 0.0}};  // the increment peaks at the middle sample
  D.lag = {{0.0, 2.0, 0.0}};
  const double A = 10.0;
  // |(3 + 0.5 u, 1 + 2 u)| = A: 4.25 u^2 + 7 u + 10 - A^2 = 0
  const double a = 4.25, b = 7.0, c = 10.0 - A * A;
  const double up = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a), down = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  EXPECT_NEAR(limits::limit_scale(B, D, 0, 3, A, +1), up, 1e-8 * up);
  EXPECT_NEAR(limits::limit_scale(B, D, 0, 3, A, -1), down, 1e-8 * std::abs(down));
  EXPECT_EQ(limits::limit_scale(B, D, 0, 3, 2.0, +1), 0.0);  // |B| = 3.16 already above 2
  // about the window mean: B is constant (no oscillation); D's mean (1/6, 2/3) leaves (1/3, 4/3) u at the peak
  const double osc = limits::limit_scale(B, D, 0, 3, 1.0, +1, true);
  EXPECT_NEAR(osc, 1.0 / std::hypot(1.0 / 3.0, 4.0 / 3.0), 1e-8);
}

// Statics of the load station: a stopped, untwisted rotor in vacuum under gravity, in its trimmed (static) start.
// The horizontal blade (blade 2 at 90 deg) carries M = g sum m (r - rc) outboard of the cut, in the lag plane (the
// airplane-mode disc is vertical); blade 1 points up (gravity along its span: no bending).
TEST(FeatheringLimits, LoadStationMomentIsTheStaticMomentOfTheOutboardMasses) {
  FeatherStopModel m = stopped_rotor();
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  m.flight.density = 0.0;
  m.flight.gravity = 9.81;
  m.rotor.load_station_radius = 1.3;
  RunOptions o = tight_run();
  o.end_time = 0.01;
  o.initial = InitialCondition::trimmed;
  const auto r = simulate(m, o);
  ASSERT_TRUE(r.summary.ok()) << r.summary.message;
  const auto h = limits::station_history(r, 4);
  double expected = 0.0;
  for (const auto& s : m.rotor.stations)
    if (s.radius > 1.3) expected += s.mass * 9.81 * (s.radius - 1.3);
  // exact to rounding (1e-9): the horizontal blades' moments are opposite, so the collective modes see no net
  // load and do not sag; a point pair about the cg cancels its arm
  EXPECT_NEAR(std::abs(h.lag[1][0]), expected, 1e-9 * expected);
  EXPECT_NEAR(std::abs(h.lag[3][0]), expected, 1e-9 * expected);  // blade 4, the other horizontal one
  EXPECT_LT(std::abs(h.flap[1][0]), 1e-9 * expected);
  EXPECT_LT(std::hypot(h.flap[0][0], h.lag[0][0]), 1e-9 * expected);
}

// The stopped rotor (0 rpm, feathered at zero aerodynamic torque) in a long 1-cosine vertical gust: the
// horizontal blade's strips see d alpha = w / U normal to their span, so quasi-statically the station moment grows
// by (rho / 2) U a w sum c dr (r - rc) (a = 2 pi). The reruns at the limit gust reach the allowable.
TEST(FeatheringLimits, StoppedRotorGustIncrementIsQuasiStaticStripTheoryAndTheLimitRerunReachesTheAllowable) {
  const FeatherStopModel m = stopped_rotor();
  auto q = stopped_request();
  const auto first = limits::run(m, tight_run(), q);
  ASSERT_EQ(first.points.size(), 1u);
  const auto& p = first.points[0];
  ASSERT_TRUE(p.summary.ok()) << p.summary.message;
  EXPECT_NEAR(p.collective, 90.0 * kDegToRad, 1e-6);  // untwisted, symmetric section: chord along the stream
  const double expected = 0.5 * 1.225 * 50.0 * 2.0 * kPi * strip_moment_arm(m, q.load_station_radius);
  // 1 %: the drag's turn with the inflow (cd0 / a = 0.13 %), the gust's share of the dynamic pressure (1e-4) and
  // the blade modes' dynamic response to a 0.5-s gust (omega 300 rad/s: ~1e-3)
  EXPECT_NEAR(p.increment_per_unit_gust, expected, 0.01 * expected);
  std::cout << "stopped rotor gust increment per unit gust " << p.increment_per_unit_gust << " N m s/m, quasi-static strip theory "
            << expected << ", linearity deviation " << p.linearity_deviation << "\n";
  // linearity: half the gust gives the same increment per unit gust (to the strip lift's w/U nonlinearity)
  EXPECT_GE(p.linearity_deviation, 0.0);
  EXPECT_LT(p.linearity_deviation, 0.01);
  // the limit gust of an allowable 3 gusts' increments above the steady peak, and its rerun
  q.gust_allowable.values = {p.steady_peak + 3.0 * q.gust_amplitude * p.increment_per_unit_gust};
  q.check_limits = true;
  const auto second = limits::run(m, tight_run(), q);
  const auto& c = second.points[0];
  ASSERT_TRUE(c.summary.ok()) << c.summary.message;
  // linear response: close to 3 gust amplitudes (the steady and gust moments are not parallel: not exactly 3)
  EXPECT_GT(c.limit_gust_up, 2.0 * q.gust_amplitude);
  EXPECT_LT(c.limit_gust_up, 4.0 * q.gust_amplitude);
  // the rerun's peak equals the allowable to the linearity of the response at 3x the gust (w/U = 0.03) and the
  // integrator (relative 1e-8): 0.5 %
  EXPECT_NEAR(c.check_gust_peak, q.gust_allowable.values[0], 0.005 * q.gust_allowable.values[0]);
  std::cout << "linear limit gust " << c.limit_gust_up << " m/s: rerun peak " << c.check_gust_peak << " N m, allowable "
            << q.gust_allowable.values[0] << " N m\n";
  // the secant search from the linear estimate ends within its 0.1 % of the allowable, near the linear limit
  q.check_limits = false;
  q.limit_iterations = 4;
  const auto third = limits::run(m, tight_run(), q);
  const auto& it = third.points[0];
  ASSERT_TRUE(it.summary.ok()) << it.summary.message;
  EXPECT_NEAR(it.check_gust_peak, q.gust_allowable.values[0], 1e-3 * q.gust_allowable.values[0]);
  EXPECT_NEAR(it.limit_gust_up, c.limit_gust_up, 0.005 * c.limit_gust_up);
  EXPECT_DOUBLE_EQ(it.limit_gust_up_linear, c.limit_gust_up);
  std::cout << "iterated limit gust " << it.limit_gust_up << " m/s after " << it.limit_runs << " runs: peak " << it.check_gust_peak << " N m\n";
}

// The sharp-edged gust on the stopped rotor: the feather-stop blade strips are quasi-steady (eqs. 63-79: no Kussner
// growth of the gust lift, no Wagner lag), so the step gives the full strip lift at once; the collective blade modes do
// not answer the antisymmetric load, so there is no dynamic overshoot either. The increment per unit gust is then the
// 1-cosine one, the quasi-static (rho / 2) U a sum c dr (r - rc). The linear limits up and down are symmetric to the
// steady load: |u_up - |u_down|| <= 2 |M_steady| / increment (triangle inequality).
TEST(FeatheringLimits, StoppedRotorSharpEdgedGustIsTheQuasiStaticStripIncrement) {
  const FeatherStopModel m = stopped_rotor();
  auto q = stopped_request();
  q.sharp_edged = true;
  q.linearity_ratio = 0.0;
  const auto r = limits::run(m, tight_run(), q);
  const auto& p = r.points[0];
  ASSERT_TRUE(p.summary.ok()) << p.summary.message;
  ASSERT_TRUE(p.sharp_gust.done);
  const double expected = 0.5 * 1.225 * 50.0 * 2.0 * kPi * strip_moment_arm(m, q.load_station_radius);
  // 1 %: as the 1-cosine check (drag's turn with the inflow 0.13 %, the gust's dynamic pressure 1e-4)
  EXPECT_NEAR(p.sharp_gust.increment_per_unit_gust, expected, 0.01 * expected);
  // the two shapes' quasi-static increments agree closer (the same strips, the 1-cosine slower): 0.5 %
  EXPECT_NEAR(p.sharp_gust.increment_per_unit_gust, p.increment_per_unit_gust, 0.005 * p.increment_per_unit_gust);
  const double asym = std::abs(p.sharp_gust.limit_gust_up_linear - p.sharp_gust.limit_gust_down_linear);
  EXPECT_LE(asym, 2.0 * p.steady_peak / p.sharp_gust.increment_per_unit_gust * (1.0 + 1e-6) + 1e-9);
  EXPECT_GT(p.sharp_gust.limit_gust_up_linear, 0.0);
  std::cout << "sharp-edged increment " << p.sharp_gust.increment_per_unit_gust << " N m s/m (1-cosine "
            << p.increment_per_unit_gust << ", strip theory " << expected << ")\n";
}

// The maneuver trim on a torsionally rigid wing: the achieved load factor (wing strips plus the rotor's normal
// force, both sides) is the asked one after the secant step, the wing's share is the strips' closed-form lift
// slope times the angle, and the rerun at the limit load factor reaches the (static, 0 rpm) allowable.
TEST(FeatheringLimits, ManeuverTrimGivesTheLoadFactorAndTheLimitRerunReachesTheAllowable) {
  const FeatherStopModel m = stopped_rotor(true);
  auto q = stopped_request();
  q.maneuver = true;
  q.linearity_ratio = 0.0;
  q.weight = 2.0 * 4.0 * 0.5 * 1.225 * 50.0 * 50.0 * 1.5 * 5.7 * (2.0 * kDegToRad);  // ~2 deg per g
  q.load_factor = 2.0;
  const auto first = limits::run(m, tight_run(), q);
  const auto& p = first.points[0];
  ASSERT_TRUE(p.summary.ok()) << p.summary.message;
  ASSERT_TRUE(p.maneuver_done);
  EXPECT_EQ(p.maneuver_load_kind, "static");
  // within 1 % of n - 1: the secant step's tolerance
  EXPECT_NEAR(p.achieved_load_factor, 2.0, 0.01);
  std::cout << "maneuver trim: n " << p.achieved_load_factor << " at " << p.maneuver_alpha / kDegToRad << " deg; wing lift "
            << p.wing_lift_increment << " N, rotor " << p.rotor_lift_increment << " N\n";
  // the wing's lift increment: q a c dS d alpha; eqs. 96-105 in steady flow (v_P = 0, no drag, rigid torsion) are
  // linear in alpha, so exact to rounding
  const double slope = 0.5 * 1.225 * 50.0 * 50.0 * 5.7 * 1.5 * 4.0;
  EXPECT_NEAR(p.wing_lift_increment, slope * p.maneuver_alpha, 1e-9 * slope * p.maneuver_alpha);
  EXPECT_NEAR(2.0 * (p.wing_lift_increment + p.rotor_lift_increment), (p.achieved_load_factor - 1.0) * q.weight,
              1e-9 * q.weight);
  // the limit at an allowable between the 1 g and the 2 g load, and its rerun
  ASSERT_GT(p.maneuver_load_n, p.maneuver_load_1g);
  q.maneuver_allowable.values = {p.maneuver_load_1g + 1.5 * (p.maneuver_load_n - p.maneuver_load_1g)};
  q.check_limits = true;
  const auto second = limits::run(m, tight_run(), q);
  const auto& c = second.points[0];
  ASSERT_TRUE(c.summary.ok()) << c.summary.message;
  EXPECT_GT(c.limit_load_factor, 2.0);
  EXPECT_LT(c.limit_load_factor, 3.5);
  // 0.5 %: the increments scaled linearly from the n = 2 trim (strip lift linear to 1e-3 at 3 deg)
  EXPECT_NEAR(c.check_maneuver_load, q.maneuver_allowable.values[0], 0.005 * q.maneuver_allowable.values[0]);
  EXPECT_NEAR(c.check_load_factor, c.limit_load_factor, 0.01 * (c.limit_load_factor - 1.0));
  std::cout << "linear limit load factor " << c.limit_load_factor << ": rerun n " << c.check_load_factor << ", load "
            << c.check_maneuver_load << " N m, allowable " << q.maneuver_allowable.values[0] << " N m\n";
  // the push-over from the same trim: the linear part is symmetric, |B + u E| = A on both sides gives
  // |(n_up - 1) + (n_down - 1)| <= 2 |B| / |E| (B: the 1-g load, E: the load per g at the peak; triangle
  // inequality, 5 % for E's peak taken at one sample); the rerun at the push-over limit reaches the allowable
  // (0.5 %, as above) at a load factor below 1
  q.push_over = true;
  const auto third = limits::run(m, tight_run(), q);
  const auto& d = third.points[0];
  ASSERT_TRUE(d.summary.ok()) << d.summary.message;
  ASSERT_TRUE(d.push_over_done);
  const double per_g = d.maneuver_load_per_g;
  ASSERT_GT(per_g, 0.0);
  EXPECT_LT(d.limit_load_factor_down_linear, 0.0);  // the allowable 1.5 g's increment above the 1-g load: n ~ -0.5
  EXPECT_LE(std::abs((d.limit_load_factor_linear - 1.0) + (d.limit_load_factor_down_linear - 1.0)),
            2.0 * d.maneuver_load_1g / per_g * 1.05 + 1e-9);
  EXPECT_NEAR(d.check_maneuver_load_down, q.maneuver_allowable.values[0], 0.005 * q.maneuver_allowable.values[0]);
  EXPECT_NEAR(d.check_load_factor_down, d.limit_load_factor_down, 0.01 * std::abs(d.limit_load_factor_down - 1.0));
  std::cout << "push-over: linear limit load factor " << d.limit_load_factor_down << " (pull-up " << d.limit_load_factor
            << "), rerun n " << d.check_load_factor_down << ", load " << d.check_maneuver_load_down << " N m\n";
}


// The feather-stop load-factor trim (flight.load_factor) is the limits' maneuver trim: the same angle for the same
// load factor, the wing's lift increment q a c dS d alpha, n reached within the trim's 1 % of n - 1, above and below 1 g.
TEST(FeatheringLimits, LoadFactorTrimIsTheManeuverTrimOfTheLimits) {
  const FeatherStopModel m = stopped_rotor(true);
  const double weight = 2.0 * 4.0 * 0.5 * 1.225 * 50.0 * 50.0 * 1.5 * 5.7 * (2.0 * kDegToRad);  // ~2 deg per g
  const double slope = 0.5 * 1.225 * 50.0 * 50.0 * 5.7 * 1.5 * 4.0;  // q a sum c dS of the four strips
  auto q = stopped_request();
  q.maneuver = true;
  q.linearity_ratio = 0.0;
  q.weight = weight;
  q.load_factor = 2.0;
  const auto limits_run = limits::run(m, tight_run(), q);
  ASSERT_TRUE(limits_run.points[0].summary.ok()) << limits_run.points[0].summary.message;
  for (const double n : {2.0, 1.5, 0.5}) {
    const auto t = featherstop::load_factor_trim(m, tight_run(), n, weight);
    ASSERT_TRUE(t.summary.ok()) << t.summary.message;
    EXPECT_NEAR(t.achieved_load_factor, n, 0.01 * std::abs(n - 1.0)) << n;  // the secant step's tolerance
    // eqs. 96-105 in steady flow with rigid torsion are linear in alpha: exact to rounding
    EXPECT_NEAR(t.wing_lift_increment, slope * t.angle, 1e-9 * slope * std::abs(t.angle)) << n;
    EXPECT_NEAR(2.0 * (t.wing_lift_increment + t.rotor_lift_increment), (t.achieved_load_factor - 1.0) * weight,
                1e-9 * weight);
    // the trimmed model: wing, interference and shaft raised together
    EXPECT_DOUBLE_EQ(t.model.flight.wing_angle_of_attack, m.flight.wing_angle_of_attack + t.angle);
    EXPECT_DOUBLE_EQ(t.model.interference.placement.angle_of_attack, m.interference.placement.angle_of_attack + t.angle);
    EXPECT_DOUBLE_EQ(t.model.wing_pylon.conversion_angle, m.wing_pylon.conversion_angle + t.angle);
    EXPECT_GT(t.angle * (n - 1.0), 0.0) << "more lift, a larger angle";
    // n = 2: the limits' trim on its own (longer) settled window at rest: the same angle to the window's settling
    if (n == 2.0) {
      EXPECT_NEAR(t.angle, limits_run.points[0].maneuver_alpha, 1e-6 * std::abs(t.angle));
    }
    std::cout << "load-factor trim n = " << n << ": " << t.angle / kDegToRad << " deg, achieved " << t.achieved_load_factor
              << " in " << t.runs << " runs\n";
  }
}

// One feather-stop system per limits analysis (issue 9): N rotor speeds x (no-gust, 1-cosine gust at two sizes,
// sharp-edged gust, maneuver trim at two angles, push-over) build one FeatherStopDynamics (its construction counter;
// the per-run models of before built 1 + 2 per run and rpm, here 2 x (1 + 2 x 6) = 26), the load-factor trim one.
// A run on the reused system, built at another rotor speed, with the run's rotor speed, collective, gust and tilt as
// workspace parameters, is the run of a system built from its own model (operating_model at that rpm, the collective
// constant, the gust in the model, tilted()): the parameters stand for the model fields one by one in the same
// arithmetic (psi = Omega t as the constant schedule's integral, base + dalpha as tilted() adds it), so every sample
// of every channel is equal to the last bit (no tolerance).
TEST(FeatheringLimits, OneSystemPerAnalysisAndEachRunIsTheRebuiltOnes) {
  const FeatherStopModel m = stopped_rotor(true);
  auto q = stopped_request();
  q.rotor_speeds = {0.0, 10.0};  // 10 rad/s: a revolution of 0.63 s, the maneuver window
  q.settle_time = 0.02;
  q.ring_time = 0.02;
  q.gust_length = 5.0;  // 0.1 s
  q.maneuver = true;
  q.push_over = true;
  q.sharp_edged = true;
  q.weight = 2.0 * 4.0 * 0.5 * 1.225 * 50.0 * 50.0 * 1.5 * 5.7 * (2.0 * kDegToRad);  // ~2 deg per g
  q.load_factor = 2.0;
  RunOptions o = tight_run();
  o.sample_rate = 200.0;
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = 1e-8;
  const long before = FeatherStopDynamics::built_count();
  const auto r = limits::run(m, o, q);
  EXPECT_EQ(FeatherStopDynamics::built_count() - before, 1);
  ASSERT_EQ(r.points.size(), 2u);
  for (const auto& p : r.points) {
    EXPECT_TRUE(p.summary.ok()) << p.summary.message;
    EXPECT_GE(p.runs.size(), 6u);  // steady, gust, gust_small, gust_sharp, maneuver (and trimmed): one system
  }
  const long trim_before = FeatherStopDynamics::built_count();
  const auto t = featherstop::load_factor_trim(m, o, 2.0, q.weight, 0.05);
  EXPECT_TRUE(t.summary.ok()) << t.summary.message;
  EXPECT_EQ(FeatherStopDynamics::built_count() - trim_before, 1) << t.runs << " runs";

  // a 1-cosine gust run at 10 rad/s, the wing and shaft 1.5 deg up, on a system built at 0 rpm
  const double omega = 10.0, collective = 80.0 * kDegToRad, dalpha = 1.5 * kDegToRad;
  featherstop::Gust g;
  g.vertical = {GustProfile::one_minus_cosine, 0.8, 0.0, 0.03, 4.0};
  RunOptions ro = o;
  ro.end_time = 0.2;
  ro.initial = InitialCondition::trimmed;
  FeatherStopModel with_station = m;
  with_station.rotor.load_station_radius = 1.0;
  // the gust run's operating point on a workspace: rotor speed, collective, gust and tilt
  auto set_gust_run = [&](DynamicsWorkspace& w) {
    w.set_rotor_speed(omega);
    w.set_collective(collective);
    w.set_gust(g);
    w.set_tilt(dalpha);
  };
  const FeatherStopDynamics system(operating_model(with_station, 0.0, 50.0));
  DynamicsWorkspace ws(system);
  set_gust_run(ws);
  const FeatherStopResult reused = simulate(system, ws, ro, false);
  FeatherStopModel own = operating_model(with_station, omega, 50.0);
  own.rotor.controls.collective = rotor::CollectiveSchedule::constant(collective);
  own.excitation.gust = g;
  const FeatherStopResult rebuilt = simulate(tilted(own, dalpha), ro);
  ASSERT_TRUE(reused.summary.ok()) << reused.summary.message;
  ASSERT_TRUE(rebuilt.summary.ok()) << rebuilt.summary.message;
  ASSERT_EQ(reused.time, rebuilt.time);
  ASSERT_EQ(reused.channels.size(), rebuilt.channels.size());
  double peak_gust_moment = 0.0;
  for (std::size_t c = 0; c < reused.channels.size(); ++c) {
    EXPECT_EQ(reused.channels[c].name, rebuilt.channels[c].name);
    EXPECT_TRUE(reused.channels[c].values == rebuilt.channels[c].values) << reused.channels[c].name;
    if (reused.channels[c].name == "blade2_station_flap_moment")
      for (double v : reused.channels[c].values) peak_gust_moment = std::max(peak_gust_moment, std::abs(v));
  }
  EXPECT_EQ(reused.statistics.steps, rebuilt.statistics.steps);
  EXPECT_GT(peak_gust_moment, 0.0);  // the gust and the station loads are in the compared channels

  // The free aircraft (a rigid-body plunge ahead of the wing mode): still one system for the analysis. Its windmilling
  // trim holds the plunge (set_rigid_body_held: the plunge coordinate, its rate and acceleration 0), which leaves the
  // wing mode's equations those of the model without the plunge: the held aircraft's collective, bit for bit (the
  // plunge's columns enter every sum as exact zeros). Its maneuver runs are in the accelerating frame (a workspace
  // parameter, set_frame_acceleration).
  const FeatherStopModel f = free_stopped_rotor(600.0, true);
  auto qf = q;
  qf.rotor_speeds = {10.0};
  qf.sharp_edged = false;
  qf.push_over = false;
  qf.weight = 2.0 * plunge_mass(f) * kStandardGravity;
  const long free_before = FeatherStopDynamics::built_count();
  const auto rf = limits::run(f, o, qf);
  EXPECT_EQ(FeatherStopDynamics::built_count() - free_before, 1);
  ASSERT_EQ(rf.points.size(), 1u);
  EXPECT_TRUE(rf.points[0].summary.ok()) << rf.points[0].summary.message;
  EXPECT_TRUE(rf.points[0].maneuver_done);
  EXPECT_EQ(rf.points[0].collective, r.points[1].collective);
  EXPECT_GT(rf.plunge_weight, 0.0);
  const long free_trim_before = FeatherStopDynamics::built_count();
  const auto tf = featherstop::load_factor_trim(f, o, 2.0, qf.weight, 0.05);
  EXPECT_TRUE(tf.summary.ok()) << tf.summary.message;
  EXPECT_EQ(FeatherStopDynamics::built_count() - free_trim_before, 1) << tf.runs << " runs";
  // the trimmed model sees (n - 1) g of the accelerating frame as gravity; its summary reports the typed gravity
  // (off here) and the frame's acceleration apart
  EXPECT_EQ(f.flight.gravity, 0.0);
  EXPECT_EQ(tf.model.flight.frame_acceleration, (tf.achieved_load_factor - 1.0) * kStandardGravity);
  EXPECT_EQ(tf.model.flight.gravity, tf.model.flight.frame_acceleration);
  EXPECT_GT(tf.model.flight.frame_acceleration, 0.5 * kStandardGravity);
  const nlohmann::json ts = io::featherstop_summary(tf.model, o, FeatherStopResult{}, unit_system_si());
  EXPECT_EQ(ts["model"]["flight"]["gravity"], false);
  EXPECT_EQ(ts["model"]["flight"]["frame_acceleration"], tf.model.flight.frame_acceleration);
  // a run in the frame accelerating upward at 0.7 g0 on the reused system is the run of a model whose gravity is
  // raised by 0.7 g0 (the model's 0 + the frame's: the same sum), the rigid-body balance of the start included
  FeatherStopModel free_station = f;
  free_station.rotor.load_station_radius = 1.0;
  const FeatherStopDynamics free_system(operating_model(free_station, 0.0, 50.0));
  DynamicsWorkspace fws(free_system);
  set_gust_run(fws);
  fws.set_frame_acceleration(0.7 * kStandardGravity);
  EXPECT_EQ(fws.gravity(), 0.7 * kStandardGravity);
  const FeatherStopResult free_reused = simulate(free_system, fws, ro, false);
  FeatherStopModel free_own = operating_model(free_station, omega, 50.0);
  free_own.rotor.controls.collective = rotor::CollectiveSchedule::constant(collective);
  free_own.excitation.gust = g;
  free_own.flight.gravity += 0.7 * kStandardGravity;
  const FeatherStopResult free_rebuilt = simulate(tilted(free_own, dalpha), ro);
  ASSERT_TRUE(free_reused.summary.ok()) << free_reused.summary.message;
  ASSERT_TRUE(free_rebuilt.summary.ok()) << free_rebuilt.summary.message;
  ASSERT_EQ(free_reused.time, free_rebuilt.time);
  ASSERT_EQ(free_reused.channels.size(), free_rebuilt.channels.size());
  double peak_plunge = 0.0;
  for (std::size_t c = 0; c < free_reused.channels.size(); ++c) {
    EXPECT_TRUE(free_reused.channels[c].values == free_rebuilt.channels[c].values) << free_reused.channels[c].name;
    if (free_reused.channels[c].name == free_reused.coordinate_names[0])
      for (double v : free_reused.channels[c].values) peak_plunge = std::max(peak_plunge, std::abs(v));
  }
  EXPECT_GT(peak_plunge, 0.0);  // the plunge moves (the gust), in the compared channels
}

// The quasi-steady plunge of a free aircraft in a 1-cosine gust w(t) = (W / 2)(1 - cos(2 pi t / T)): the upward
// plunge rate u of tau u' + u = w, u(0) = 0 (mass M, lift K (w - u) with K the lift per unit vertical velocity,
// tau = M / K; no Kussner or Wagner lag: the strips are quasi-steady), in closed form
//   u / (W/2) = 1 - e^(-t/tau) - (cos(omega t) + omega tau sin(omega t) - e^(-t/tau)) / (1 + (omega tau)^2),
// and after the gust u(T) e^(-(t - T)/tau). Returns max over t of |w - u| / W (the share of the gust's relative
// velocity left; 1 without plunge): Pratt-type alleviation of a quasi-steady free aircraft, a function of T / tau.
double quasi_steady_plunge_relief(double tau, double T) {
  const double w = 2.0 * kPi / T, a = w * tau, c = 1.0 / (1.0 + a * a);
  auto u = [&](double t) {
    const double e = std::exp(-t / tau);
    return 0.5 * ((1.0 - e) - c * (std::cos(w * t) + a * std::sin(w * t) - e));
  };
  double best = 0.0;
  const int n = 20000;  // the grid's error in the maximum: O((T / n)^2 |w''|) ~ 1e-8
  for (int i = 0; i <= n; ++i) {
    const double t = T * i / n;
    best = std::max(best, std::abs(0.5 * (1.0 - std::cos(w * t)) - u(t)));
  }
  return std::max(best, u(T));  // after the gust |w - u| = u decays from u(T)
}

// Lift per unit vertical velocity K / (rho U / 2) of the free stopped rotor: sum a c dS of the wing strips plus
// 2 pi sum c dr of the two horizontal blades (the vertical ones see the gust along their span); its plunging mass M
// (the airframe plus every blade mass point) and B = sum m (r - rc) outboard of the station of one blade.
struct FreeRotorData {
  double lift_area = 0, mass = 0, B = 0;
};
FreeRotorData free_rotor_data(const FeatherStopModel& m, double airframe_mass, double rc) {
  FreeRotorData d;
  double wing = 0.0, blade = 0.0;
  d.mass = airframe_mass;
  for (const auto& w : m.wing_pylon.strips) wing += w.section.lift_slope * w.section.chord * w.section.length;
  for (const auto& s : m.rotor.stations) {
    blade += s.chord * s.width;
    d.mass += 4.0 * s.mass;
    if (s.radius > rc) d.B += s.mass * (s.radius - rc);
  }
  d.lift_area = wing + 2.0 * 2.0 * kPi * blade;
  return d;
}

// Plunge relief: the free aircraft in the long 1-cosine gust (0 rpm, feathered). The horizontal blade's station
// moment is A (w - u) - B u' (its strips' quasi-static lift, A = (rho / 2) U 2 pi sum c dr (r - rc), and the
// d'Alembert force of its outboard masses as the hub accelerates, B = sum m (r - rc)); with tau u' = w - u that is
// (A - B / tau)(w - u), so the increment per unit gust is (A - B / tau) times the closed-form relief above.
TEST(FeatheringLimits, FreeAircraftPlungeRelievesTheGustAsTheQuasiSteadyClosedForm) {
  const FeatherStopModel m = free_stopped_rotor(600.0);
  auto q = stopped_request();
  q.linearity_ratio = 0.0;
  const auto r = limits::run(m, tight_run(), q);
  const auto& p = r.points[0];
  ASSERT_TRUE(p.summary.ok()) << p.summary.message;
  const double hrU = 0.5 * 1.225 * 50.0;
  const FreeRotorData d = free_rotor_data(m, 600.0, q.load_station_radius);
  const double tau = d.mass / (hrU * d.lift_area), T = q.gust_length / q.airspeed;
  const double A = hrU * 2.0 * kPi * strip_moment_arm(m, q.load_station_radius);
  const double relief = quasi_steady_plunge_relief(tau, T);
  const double expected = (A - d.B / tau) * relief;
  // 1 %: as the held rotor's check (the drag's turn with the inflow 0.13 %, the collective modes' response ~1e-3,
  // the strip lift's w / U nonlinearity 1e-4); the relief itself (x 0.60 of the held A here: 0.79 aerodynamic,
  // 0.75 inertia) is far outside it
  EXPECT_NEAR(p.increment_per_unit_gust, expected, 0.01 * expected);
  EXPECT_LT(p.increment_per_unit_gust, 0.7 * A);
  EXPECT_DOUBLE_EQ(r.plunge_weight, d.mass * kStandardGravity);
  std::cout << "free plunge: increment per unit gust " << p.increment_per_unit_gust << " N m s/m, closed form " << expected
            << " (held " << A << "; T / tau " << T / tau << ", aerodynamic relief " << relief << ", inertia 1 - B / (A tau) "
            << 1.0 - d.B / (A * tau) << ")\n";
}

// The maneuver of the free aircraft: the load factor is its plunge acceleration, 1 + (dL_wing + dN_rotor) / (M g0)
// (M = M_a + the blades), so the angle per g is M g0 / (q (sum a c dS + 2 pi sum c dr of two blades)); each run is in
// the frame accelerating with it, where the blades carry their apparent weight (n - 1) g0 m: the static station
// load per g is q 2 pi sum c dr (r - rc) alpha_per_g - B g0 (the lift's bending less the outboard masses'). The
// feather-stop load-factor trim is the same: its angle the limits', its model in that frame (gravity (n - 1) g0).
TEST(FeatheringLimits, FreeAircraftManeuverLoadFactorIsThePlungeAccelerationWithTheBladesApparentWeight) {
  const FeatherStopModel m = free_stopped_rotor(600.0);
  auto q = stopped_request();
  q.maneuver = true;
  q.linearity_ratio = 0.0;
  q.load_factor = 2.0;
  const FreeRotorData d = free_rotor_data(m, 600.0, q.load_station_radius);
  const double g0 = kStandardGravity, qdyn = 0.5 * 1.225 * 50.0 * 50.0;
  q.weight = 2.0 * d.mass * g0;
  const auto r = limits::run(m, tight_run(), q);
  const auto& p = r.points[0];
  ASSERT_TRUE(p.summary.ok()) << p.summary.message;
  ASSERT_TRUE(p.maneuver_done);
  EXPECT_NEAR(p.achieved_load_factor, 2.0, 0.01);  // the secant step's tolerance
  // 1 %: the strips' drag turn (0.13 %) and the blade lift's linearity at 5 deg (1e-3)
  const double per_g = d.mass * g0 / (qdyn * d.lift_area);
  EXPECT_NEAR(p.alpha_per_g, per_g, 0.01 * per_g);
  // the station load: the lift's bending less the apparent weight's (the 1-g load, the blades' drag, across it);
  // without the maneuver frame it would be 33 % larger here
  const double bending = (qdyn * 2.0 * kPi * strip_moment_arm(m, q.load_station_radius) * p.alpha_per_g - d.B * g0) *
                         (p.achieved_load_factor - 1.0);
  const double expected = std::hypot(p.maneuver_load_1g, bending);
  EXPECT_NEAR(p.maneuver_load_n, expected, 0.01 * expected);
  std::cout << "free maneuver: n " << p.achieved_load_factor << ", " << p.alpha_per_g / kDegToRad << " deg per g (closed form "
            << per_g / kDegToRad << "), load " << p.maneuver_load_n << " N m (closed form " << expected << ", apparent weight "
            << d.B * g0 << " N m per g)\n";
  // the load-factor trim at the limits' operating point (their windmilling collective, 90 deg at rest)
  FeatherStopModel at_point = m;
  at_point.rotor.controls.collective = rotor::CollectiveSchedule::constant(p.collective);
  const auto t = featherstop::load_factor_trim(at_point, tight_run(), 2.0, q.weight);
  ASSERT_TRUE(t.summary.ok()) << t.summary.message;
  EXPECT_NEAR(t.angle, p.maneuver_alpha, 1e-6 * std::abs(t.angle));  // the two windows' settling
  EXPECT_DOUBLE_EQ(t.model.flight.gravity, (t.achieved_load_factor - 1.0) * g0);
}

// A failed point keeps its row: a load station beyond the tip fails the model check of that point's runs.
TEST(FeatheringLimits, FailedPointKeepsItsRow) {
  auto q = stopped_request();
  q.load_station_radius = 5.0;
  const auto r = limits::run(stopped_rotor(), tight_run(), q);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_FALSE(r.points[0].summary.ok());
  EXPECT_NE(r.points[0].summary.message.find("load_station_radius"), std::string::npos) << r.points[0].summary.message;
  EXPECT_FALSE(r.summary.ok());
}

// Reader: every problem with file, line and key path; unknown keys are errors.
std::string limits_error(const std::string& limits_section) {
  const std::string text = std::string("units: SI\nlimits:\n") + limits_section;
  try {
    (void)io::parse_limits_case(text, "case.yaml", FEATHERFOLD_EXAMPLES_DIR "/d270a");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kGood =
    "  featherstop_case: featherstop_feather_1s.yaml\n"
    "  hover_rpm: 314\n"
    "  rpm_percent: [0, 40, 80]\n"
    "  load_station_radius: 0.68\n"
    "  amplitude: 15\n"
    "  aircraft: {weight: 2.9e5}\n"
    "  allowable: {values: 2.5e5}\n";

TEST(FeatheringLimits, ReaderAcceptsTheGoodCaseAndNamesEveryBadKey) {
  EXPECT_EQ(limits_error(kGood), "");
  auto has = [](const std::string& msg, const std::string& what) {
    EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in: " << msg;
  };
  std::string e = limits_error(kGood + "  load_factr: 2\n");
  has(e, "case.yaml:10");
  has(e, "limits.load_factr");
  e = limits_error("  featherstop_case: featherstop_feather_1s.yaml\n  hover_rpm: 314\n  rpm_percent: [0, 80, 40]\n"
                   "  load_station_radius: 0.68\n  amplitude: 15\n  aircraft: {weight: 2.9e5}\n  allowable: {values: 2.5e5}\n");
  has(e, "case.yaml:5");
  has(e, "limits.rpm_percent");
  e = limits_error(kGood + "  maneuver_allowable: {rpm_percent: [0, 20], values: [1e5]}\n");
  has(e, "limits.maneuver_allowable.values");
  e = limits_error(kGood + "  rotor_speed_rpm: [10]\n");
  has(e, "limits.rpm_percent");
  e = limits_error("  featherstop_case: featherstop_feather_1s.yaml\n  hover_rpm: 314\n  rpm_percent: [0]\n"
                   "  load_station_radius: 9.0\n  amplitude: 15\n  maneuver: false\n  allowable: {values: 2.5e5}\n");
  has(e, "limits.load_station_radius");
  e = limits_error("  featherstop_case: nowhere.yaml\n  hover_rpm: 314\n  rpm_percent: [0]\n  load_station_radius: 0.68\n"
                   "  amplitude: 15\n  maneuver: false\n  allowable: {values: 2.5e5}\n");
  has(e, "limits.featherstop_case");
  e = limits_error("  featherstop_case: featherstop_feather_1s.yaml\n  hover_rpm: 314\n  rpm_percent: [0]\n"
                   "  load_station_radius: 0.68\n  amplitude: 15\n  allowable: {values: 2.5e5}\n");
  has(e, "limits.aircraft");  // the maneuver needs the weight
  e = limits_error("  featherstop_case: featherstop_feather_1s.yaml\n  hover_rpm: 314\n  rpm_percent: [0]\n"
                   "  load_station_radius: 0.68\n  amplitude: 15\n  maneuver: false\n  push_over: true\n"
                   "  allowable: {values: 2.5e5}\n");
  has(e, "case.yaml:9");
  has(e, "limits.push_over");  // the push-over needs the maneuver trim
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
