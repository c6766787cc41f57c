// Feather-stop excitation (report eqs. 142-152): gusts on wing and rotor, swept cyclic pitch, the pylon
// vane's frequency sweep, and zero amplitudes leaving a run unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "aero/airfoil_set.hpp"
#include "aero/airfoil_table.hpp"
#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/featherstop/featherstop_excitation.hpp"
#include "analysis/featherstop/featherstop_maneuver.hpp"  // tilted
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

namespace {

// Double-precision round-off of a few dozen operations, relative.
constexpr double kRoundoff = 1e-12;
constexpr double kRho = 1.225;

const Channel& channel(const FeatherStopResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.name == name) return c;
  throw std::runtime_error("no channel " + name);
}

std::shared_ptr<const aero::AirfoilSet> thin_set() {
  aero::ThinAirfoilOptions o;
  o.cd0 = 0.0;
  return std::make_shared<const aero::AirfoilSet>(std::vector<aero::AirfoilSection>{
      {"thin", 0.0, 1.0, std::make_shared<const aero::AirfoilTable>(aero::thin_airfoil_table(o))}});
}

// A rotor that is only a massless structural point without airload: the wing alone.
void no_rotor(FeatherStopModel& m) {
  BladeStation s;
  s.radius = 1.0;
  m.rotor.stations = {s};
  m.rotor.radius = 1.0;
}

// One plunge mode (down positive) with two strips of different mode amplitude.
constexpr double kChordW = 1.6, kLengthW = 0.8, kSlopeW = 5.7;
const std::vector<double> kPhiStrip{0.5, 1.0};
FeatherStopModel wing_only(double U) {
  FeatherStopModel m;
  no_rotor(m);
  m.flight.airspeed = U;
  m.flight.density = kRho;
  airframe::AirframeMode plunge;
  plunge.frequency = 2.0 * kPi * 4.0;
  plunge.generalized_mass = 3.0;
  plunge.strips.phi_x = {0.0, 0.0};
  plunge.strips.phi_z = kPhiStrip;
  plunge.strips.phi_theta = {0.0, 0.0};
  m.wing_pylon.modes = {plunge};
  m.wing_pylon.damping_ratio = {0.0};
  WingStrip s;
  s.section.chord = kChordW;
  s.section.length = kLengthW;
  s.section.lift_slope = kSlopeW;
  m.wing_pylon.strips = {s, s};
  return m;
}

// Airplane-mode rotor, 3 blades of point masses with one thin-airfoil strip each, turning at 30 rad/s.
constexpr double kR = 3.0, kChord = 0.1, kOmega = 30.0;
void add_rotor(FeatherStopModel& m, double collective) {
  Rotor& r = m.rotor;
  r.blade_count = 3;
  r.radius = kR;
  r.stations.clear();
  constexpr int kStrips = 6;
  const double root = 0.3, dr = (kR - root) / kStrips;
  for (int i = 0; i < kStrips; ++i) {
    BladeStation s;
    s.radius = root + (i + 0.5) * dr;
    s.width = dr;
    s.mass = 0.5;
    s.chord = kChord;
    s.twist = std::atan(m.flight.airspeed / (kOmega * s.radius));
    r.stations.push_back(s);
  }
  r.airfoils = thin_set();
  r.pitch_damping.enabled = false;
  r.speed.schedule = rotor::CollectiveSchedule::constant(kOmega);
  r.controls.collective = rotor::CollectiveSchedule::constant(collective);
  m.flight.speed_of_sound = 1e7;
}

struct Eval {
  Eigen::VectorXd q_ddot;
  DynamicsOutputs out;
};
Eval evaluate(const FeatherStopModel& m, double t) {
  const FeatherStopDynamics dyn(m);
  Eigen::VectorXd xd;
  Eval e;
  EXPECT_TRUE(dyn.rhs(t, dyn.undeflected_state(), false, xd, &e.out));
  e.q_ddot = e.out.q_ddot;
  return e;
}

}  // namespace

TEST(FeatherStopExcitation, VerticalSharpEdgedGustGivesTheStripTheoryLiftIncrementOnTheWingModes) {
  const double U = 100.0, w = 1.0, t_g = 0.05;
  FeatherStopModel m = wing_only(U);
  m.excitation.gust.vertical = {GustProfile::sharp_edged, w, 0.0, t_g, 0.0};
  const double mass = m.wing_pylon.modes[0].generalized_mass;
  // Before the gust arrives nothing acts (alpha_w = 0, no motion); from t_g on each strip lifts.
  EXPECT_EQ(evaluate(m, t_g - 1e-6).q_ddot(0), 0.0);
  const double Q = mass * evaluate(m, t_g).q_ddot(0);
  // Linear strip theory: dL = rho U w a c dL / 2 per strip, upward (-Z_F), on phi_z: Q = -sum phi_z dL.
  double linear = 0.0, exact = 0.0;
  const double phi = std::atan2(w, U);
  for (double p : kPhiStrip) {
    linear -= p * kRho * U * w * kSlopeW * kChordW * kLengthW / 2.0;
    // Quasi-steady without linearisation: L = rho/2 (U^2 + w^2) c dL a phi, normal force L cos(phi).
    exact -= p * 0.5 * kRho * (U * U + w * w) * kChordW * kLengthW * kSlopeW * phi * std::cos(phi);
  }
  EXPECT_NEAR(Q, exact, kRoundoff * std::abs(exact));
  // The linear form leaves out O((w/U)^2) = 1e-4 relative terms.
  constexpr double kLinearisation = 1e-4;
  EXPECT_NEAR(Q, linear, kLinearisation * std::abs(linear));
}

TEST(FeatherStopExcitation, HeadOnGustOnAnIsolatedRotorChangesTheThrustLikeAChangeOfAirspeed) {
  const double U = 60.0, v = 6.0, t = 0.013;
  FeatherStopModel gusty;
  gusty.flight.airspeed = U;
  gusty.flight.density = kRho;
  add_rotor(gusty, 3.0 * kDegToRad);
  FeatherStopModel faster = gusty;
  faster.flight.airspeed = U + v;
  gusty.excitation.gust.head_on = {GustProfile::sharp_edged, v, 0.0, 0.0, 0.0};
  const double T_gust = evaluate(gusty, t).out.thrust, T_fast = evaluate(faster, t).out.thrust;
  EXPECT_NEAR(T_gust, T_fast, kRoundoff * std::abs(T_fast));
  // ... and it is a real change: the blades see a different inflow angle.
  FeatherStopModel calm = gusty;
  calm.excitation.gust.head_on.amplitude = 0.0;
  const double T_calm = evaluate(calm, t).out.thrust;
  EXPECT_GT(std::abs(T_gust - T_calm), 1e-3 * std::abs(T_calm));
  // A sinusoidal gust is the same at each instant with U + v sin(omega (t - t_g)).
  const double omega = 7.0, t_g = 0.004;
  gusty.excitation.gust.head_on = {GustProfile::sinusoidal, v, omega, t_g, 0.0};
  faster.flight.airspeed = U + v * std::sin(omega * (t - t_g));
  EXPECT_NEAR(evaluate(gusty, t).out.thrust, evaluate(faster, t).out.thrust, kRoundoff * std::abs(T_fast));
}

TEST(FeatherStopExcitation, GustIsMetByTheWingAndTheRotorAtTheSameInstant) {
  const double U = 60.0, t_g = 0.02;
  FeatherStopModel m = wing_only(U);
  add_rotor(m, 3.0 * kDegToRad);
  m.wing_pylon.conversion_angle = 0.0;  // the wing mode's conversion-axis data are zero: the strips load it
  FeatherStopModel calm = m;
  m.excitation.gust.vertical = {GustProfile::sharp_edged, 2.0, 0.0, t_g, 0.0};
  m.excitation.gust.head_on = {GustProfile::one_minus_cosine, 3.0, 0.0, t_g, 30.0};
  const double before = t_g * (1.0 - 1e-9);
  const Eval b = evaluate(m, before), bc = evaluate(calm, before);
  EXPECT_EQ(b.q_ddot(0), bc.q_ddot(0));
  EXPECT_EQ(b.out.hub_force, bc.out.hub_force);
  // Just after the front: the wing's generalized force and the rotor's hub force both changed.
  const double after = t_g + 1e-3;
  const Eval a = evaluate(m, after), ac = evaluate(calm, after);
  EXPECT_GT(std::abs(a.q_ddot(0) - ac.q_ddot(0)), 1e-3 * std::abs(ac.q_ddot(0)) + 1e-6);
  EXPECT_GT((a.out.hub_force - ac.out.hub_force).norm(), 1e-3 * ac.out.hub_force.norm());
  // The wing's share at `after`: the vertical step plus the 1-cosine's head-on rise, strip theory.
  const double vh = 0.5 * 3.0 * (1.0 - std::cos(2.0 * kPi * U * (after - t_g) / 30.0));
  const double VT = U + vh, VP = 2.0, phi = std::atan2(VP, VT);
  double Q = 0.0;
  for (double p : kPhiStrip) Q -= p * 0.5 * kRho * (VT * VT + VP * VP) * kChordW * kLengthW * kSlopeW * phi * std::cos(phi);
  FeatherStopModel wing = wing_only(U);
  wing.excitation = m.excitation;
  EXPECT_NEAR(wing.wing_pylon.modes[0].generalized_mass * evaluate(wing, after).q_ddot(0), Q, kRoundoff * std::abs(Q));
}

TEST(FeatherStopExcitation, SweptCyclicInstantaneousFrequencyFollowsTheSweep) {
  FeatherStopModel m;
  m.rotor.controls.lateral_cyclic = 0.01;
  auto& c = m.excitation.cyclic;
  c.start_time = 0.5;
  const double w0 = 10.0, dw = 4.0;
  c.lateral_sin = {0.02, w0, dw};
  for (SweepPhase ph : {SweepPhase::integrated, SweepPhase::literal}) {
    c.phase = ph;
    const double k = ph == SweepPhase::integrated ? 1.0 : 2.0;  // literal: w0 + 2 w' tau (see docs)
    EXPECT_EQ(cyclic_pitch(m, 0.4999).a1, 0.01);  // eq. 143 before t_tau
    // Zero crossings of A_1 - A_1 are phase = n pi: the mean frequency over a half period is pi / dt,
    // which for a linear frequency is the frequency at the midpoint exactly.
    auto f = [&](double t) { return cyclic_pitch(m, t).a1 - 0.01; };
    std::vector<double> zeros;
    double tp = 0.5 + 1e-6;
    for (double t = tp + 1e-3; t < 3.0; t += 1e-3) {
      if (f(tp) * f(t) < 0.0) {
        double lo = tp, hi = t;
        for (int i = 0; i < 60; ++i) {
          const double mid = 0.5 * (lo + hi);
          (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
        }
        zeros.push_back(0.5 * (lo + hi));
      }
      tp = t;
    }
    ASSERT_GT(zeros.size(), 5u);
    constexpr double kBisection = 1e-6;  // rad/s: crossings to 1e-12 s over half periods of ~0.1 s
    for (std::size_t i = 0; i + 1 < zeros.size(); ++i) {
      const double mid = 0.5 * (zeros[i] + zeros[i + 1]) - 0.5;
      EXPECT_NEAR(kPi / (zeros[i + 1] - zeros[i]), w0 + k * dw * mid, kBisection) << "literal: " << (k == 2.0);
    }
    // Rates by central differences (the Kane terms use rate and acceleration).
    const double t = 1.3, h = 1e-5;
    const auto p = cyclic_pitch(m, t), pp = cyclic_pitch(m, t + h), pm = cyclic_pitch(m, t - h);
    constexpr double kDifference = 1e-6;  // O(h^2) truncation times the third derivative, relative
    EXPECT_NEAR(p.a1_rate, (pp.a1 - pm.a1) / (2 * h), kDifference * std::abs(p.a1_rate) + 1e-9);
    EXPECT_NEAR(p.a1_acceleration, (pp.a1_rate - pm.a1_rate) / (2 * h), kDifference * std::abs(p.a1_acceleration) + 1e-7);
  }
}

TEST(FeatherStopExcitation, SweptCyclicInVacuumKeepsTheEnergyBalanceWithItsPrescribedWork) {
  // Gimbal on a hub spring, blades with chordwise mass (pitch inertia and cg offset) so the prescribed
  // pitch does work: kinetic + potential - work of the prescribed motions stays constant.
  FeatherStopModel m;
  add_rotor(m, 0.0);
  m.rotor.airfoils.reset();
  for (auto& s : m.rotor.stations) {
    s.pitch_inertia = 2e-3;
    s.cg_offset = 0.01;
  }
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint{2000.0, 2000.0};
  auto& c = m.excitation.cyclic;
  c.start_time = 0.0;
  c.lateral_sin = {0.05, 0.0, 400.0};       // from rest: no rate jump at t_tau
  c.longitudinal_sin = {0.03, 0.0, 250.0};
  RunOptions o;
  o.end_time = 0.5;
  o.sample_rate = 200.0;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance = 1e-11;
  const auto r = simulate(m, o);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const auto& E = channel(r, "total_energy").values;
  const auto& W = channel(r, "nonconservative_work").values;
  double peak_work = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < E.size(); ++i) {
    peak_work = std::max(peak_work, std::abs(W[i]));
    worst = std::max(worst, std::abs((E[i] - W[i]) - (E[0] - W[0])));
  }
  EXPECT_GT(peak_work, 1e-3);  // the excitation does work (the test can fail)
  constexpr double kIntegration = 1e-5;  // relative: integrator tolerance 1e-9 over ~400 steps, with margin
  EXPECT_LT(worst, kIntegration * peak_work) << "peak work " << peak_work;
  // The gimbal responds to cyclic pitch (inertially): nonzero flapping.
  double a_max = 0.0;
  for (double a : channel(r, "a_prime").values) a_max = std::max(a_max, std::abs(a));
  EXPECT_GT(a_max, 0.0);
}

namespace {
constexpr double kVaneArea = 0.05, kVaneSlope = 4.0;
FeatherStopModel with_vane(double U) {
  FeatherStopModel m = wing_only(U);
  m.wing_pylon.strips.clear();
  for (auto& md : m.wing_pylon.modes) md.strips = {};
  auto& v = m.excitation.vane;
  v.area = kVaneArea;
  v.lift_slope = kVaneSlope;
  v.phi_x = {0.0};
  v.phi_y = {0.0};
  v.phi_z = {1.0};
  return m;
}
}  // namespace

TEST(FeatherStopExcitation, VaneLiftIsStripTheoryAtItsIncidence) {
  const double U = 50.0, alpha = 0.03, osc = 0.02, w = 20.0;
  FeatherStopModel m = with_vane(U);
  m.excitation.vane.steady_incidence = alpha;
  m.excitation.vane.oscillation = {osc, w, 0.0};
  m.excitation.vane.start_time = 0.1;
  const double t = 0.17;
  const double a = alpha + osc * std::sin(w * (t - 0.1));  // eqs. 151-152 at rest, theta_p = 0
  const double L = 0.5 * kRho * U * U * kVaneArea * kVaneSlope * a;
  // Upward lift on a point whose mode displacement is down: Q = -L.
  EXPECT_NEAR(m.wing_pylon.modes[0].generalized_mass * evaluate(m, t).q_ddot(0), -L, kRoundoff * L);
  // The pylon's conversion angle is part of the incidence (eq. 151).
  m.wing_pylon.conversion_angle = 0.01;
  const double L2 = 0.5 * kRho * U * U * kVaneArea * kVaneSlope * (a + 0.01);
  EXPECT_NEAR(m.wing_pylon.modes[0].generalized_mass * evaluate(m, t).q_ddot(0), -L2, kRoundoff * L2);
}

TEST(FeatherStopExcitation, VaneFrequencySweepPeaksAtTheWingModeFrequency) {
  // The report's use of the vane: a frequency sweep through a wing mode. The response envelope peaks
  // where the instantaneous excitation frequency meets the mode (the stationary peak omega_n sqrt(1 - 2
  // zeta^2) of the single mode with its structural and the vane's aerodynamic damping).
  const double U = 50.0, zeta_s = 0.06;
  FeatherStopModel m = with_vane(U);
  m.wing_pylon.damping_ratio = {zeta_s};
  const auto& md = m.wing_pylon.modes[0];
  const double wn = md.frequency;
  // Vane damping: dL = rho U S a z_dot / 2 up on a point moving down: c = rho U S a / 2.
  const double zeta = zeta_s + 0.5 * kRho * U * kVaneArea * kVaneSlope / (2.0 * md.generalized_mass * wn);
  const double w0 = 0.6 * wn, w1 = 1.4 * wn, sweep = 0.6;  // rad/s^2: slow against zeta^2 wn^2 = 2.5
  auto& v = m.excitation.vane;
  v.oscillation = {0.01, w0, sweep};
  v.start_time = 0.0;
  RunOptions o;
  o.end_time = (w1 - w0) / sweep;
  o.sample_rate = 200.0;
  o.relative_tolerance = 1e-7;
  o.absolute_tolerance = 1e-10;
  const auto r = simulate(m, o);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const auto& q = channel(r, "q1").values;
  std::size_t peak = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (std::abs(q[i]) > std::abs(q[peak])) peak = i;
  const double w_peak = w0 + sweep * r.time[peak];
  const double w_stationary = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
  // The envelope trails the forcing by about a time constant 1/(zeta wn), over which the frequency moves
  // sweep/(zeta wn); allow twice that plus one half cycle of sampling of the peak.
  const double tol = 2.0 * sweep / (zeta * wn) + sweep * kPi / wn;
  EXPECT_NEAR(w_peak, w_stationary, tol) << "zeta " << zeta;
  EXPECT_LT(tol, 0.5 * zeta * wn);  // the check resolves the mode: well inside its half-power band
}

// Rigid-body plunge and pitch (AirframeMode::rigid_body: zero frequency, no stiffness) on two wing strips and a
// horizontal tail, the wing alone (no rotor): the linearised equations at zero angle of attack are the closed form
// of a rigid aircraft in plunge z (down) and pitch theta (nose up) with quasi-steady lift on each surface,
//   M z'' = -(L_w + L_t),  I theta'' = x_w L_w - l_t L_t,
//   L_w = q S_w a_w (theta + (z' - x_w theta') / U),  L_t = q S_t a_t (1 - eps_a) (theta + (z' + l_t theta') / U),
// the wing's aerodynamic centre x_w ahead of the cg, the tail l_t behind it (Etkin, Dynamics of Flight, the
// short-period equations with Z_w, Z_theta, M_w, M_q of the surfaces; no downwash lag).
constexpr double kMass = 40.0, kPitchInertia = 30.0, kXw = 0.15, kLt = 3.0, kTailArea = 0.4, kTailSlope = 4.0,
                 kDownwash = 0.4;
FeatherStopModel rigid_aircraft(double U) {
  FeatherStopModel m;
  no_rotor(m);
  m.flight.airspeed = U;
  m.flight.density = kRho;
  airframe::AirframeMode plunge, pitch;
  plunge.rigid_body = pitch.rigid_body = true;
  plunge.generalized_mass = kMass;
  pitch.generalized_mass = kPitchInertia;
  plunge.strips.phi_x = pitch.strips.phi_x = {0.0, 0.0};
  plunge.strips.phi_z = {1.0, 1.0};
  plunge.strips.phi_theta = {0.0, 0.0};
  pitch.strips.phi_z = {-kXw, -kXw};  // nose up lifts the strips ahead of the cg
  pitch.strips.phi_theta = {1.0, 1.0};
  plunge.ca.phi_z = 1.0;
  pitch.ca.phi_theta = 1.0;
  m.wing_pylon.modes = {plunge, pitch};
  m.wing_pylon.damping_ratio = {0.02, 0.02};  // no effect: structural damping 2 zeta omega m is 0 at omega 0
  WingStrip s;
  s.section.chord = kChordW;
  s.section.length = kLengthW;
  s.section.lift_slope = kSlopeW;
  m.wing_pylon.strips = {s, s};
  m.wing_pylon.tail = {kTailArea, kTailSlope, kDownwash, {0.0, 0.0}, {1.0, kLt}, {0.0, 1.0}};
  return m;
}

TEST(FeatherStopRigidBody, PlungeAndPitchAreTheShortPeriodClosedForm) {
  const double U = 60.0, q = 0.5 * kRho * U * U;
  const FeatherStopModel m = rigid_aircraft(U);
  const FeatherStopDynamics dyn(m);
  const auto& L = dyn.layout();
  ASSERT_EQ(L.wing_modes, 2);
  const Eigen::VectorXd x = dyn.undeflected_state();
  const Eigen::MatrixXd J = dyn.jacobian(0.0, x, false);
  const double cw = q * 2.0 * kChordW * kLengthW * kSlopeW, ct = q * kTailArea * kTailSlope * (1.0 - kDownwash);
  // rows: z'', theta''; columns: z, theta, z', theta' (forces per unit state, divided by the mass or inertia)
  Eigen::Matrix<double, 2, 4> A;
  A << 0.0, -(cw + ct) / kMass, -(cw + ct) / (U * kMass), -(-kXw * cw + kLt * ct) / (U * kMass),
      0.0, (kXw * cw - kLt * ct) / kPitchInertia, (kXw * cw - kLt * ct) / (U * kPitchInertia),
      -(kXw * kXw * cw + kLt * kLt * ct) / (U * kPitchInertia);
  const int n = L.n;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      // the exact Jacobian of the strip theory at zero incidence is its linear term: round-off only
      EXPECT_NEAR(J(n + r, c), A(r, c), 1e-10 * A.row(r).cwiseAbs().maxCoeff()) << r << "," << c;
      EXPECT_NEAR(J(n + r, n + c), A(r, 2 + c), 1e-10 * A.row(r).cwiseAbs().maxCoeff()) << r << "," << c;
    }
  // Well-posed: the characteristic polynomial is s^2 (s^2 + b s + k), the double zero the plunge position and the
  // flight-path angle (no gravity: no phugoid), and the short period s^2 + b s + k has b, k > 0 (stiffness from the
  // tail behind the wing's aerodynamic centre, damping from both surfaces).
  const double b = -(A(0, 2) + A(1, 3)), k = A(0, 2) * A(1, 3) - A(0, 3) * A(1, 2) - A(1, 1);
  EXPECT_GT(b, 0.0);
  EXPECT_GT(k, 0.0);
}

TEST(FeatherStopRigidBody, APlungeRateDecaysAtTheWingLiftRateFromABalancedStart) {
  // Plunge alone at a wing angle of attack of 3 deg: the start's steady lift is balanced (the trim's steady force),
  // so an initial sink rate w0 decays as w0 exp(-t / tau), 1 / tau = rho U (S_w a_w + S_t a_t (1 - eps)) / (2 M)
  // to first order in w0 / U (0.5 % here: the decay measured over 1.5 time constants within 1 %).
  const double U = 60.0, w0 = 0.3;
  FeatherStopModel m = rigid_aircraft(U);
  m.wing_pylon.modes.pop_back();
  m.wing_pylon.damping_ratio.pop_back();
  m.wing_pylon.tail.phi_x.pop_back();
  m.wing_pylon.tail.phi_z.pop_back();
  m.wing_pylon.tail.phi_theta.pop_back();
  m.flight.wing_angle_of_attack = 3.0 * kDegToRad;
  const double rate = kRho * U * (2.0 * kChordW * kLengthW * kSlopeW + kTailArea * kTailSlope * (1.0 - kDownwash)) /
                      (2.0 * kMass);
  RunOptions o;
  o.end_time = 1.5 / rate;
  o.sample_rate = 400.0;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance = 1e-11;
  o.initial_state = {{"q1_rate", w0}};
  const auto r = simulate(m, o);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const auto& z = channel(r, "q1").values;
  // z(t) = w0 tau (1 - exp(-t / tau)): the balanced start adds no drift of its own
  const double t = r.time.back(), expected = w0 / rate * (1.0 - std::exp(-rate * t));
  EXPECT_NEAR(z.back(), expected, 0.01 * expected);
  // without the balance the steady lift would accelerate it: the check can fail
  EXPECT_GT(std::abs(0.5 * kRho * U * U * 2.0 * kChordW * kLengthW * kSlopeW * 3.0 * kDegToRad / kMass * t * t / 2.0),
            0.1 * expected);
}

// The rigid-body balance on a system built once (issue 9): a trimmed run at 3 deg with the wing 1 deg up and a
// 1-cosine gust as workspace parameters (set_tilt, set_gust; the steady force formed at that run's own start,
// set_steady_force) is the run of the model tilted() with the gust in it, every sample of every channel to the last
// bit: the same arithmetic (no tolerance). Without the balance the steady lift would accelerate the plunge: the
// comparison fails.
TEST(FeatherStopRigidBody, ARunOnASystemBalancesItsOwnStartAsTheModelRunDoes) {
  FeatherStopModel m = rigid_aircraft(60.0);
  m.flight.wing_angle_of_attack = 3.0 * kDegToRad;
  RunOptions o;
  o.end_time = 0.25;
  o.sample_rate = 200.0;
  o.initial = InitialCondition::trimmed;
  Gust g;
  g.vertical = {GustProfile::one_minus_cosine, 0.5, 0.0, 0.05, 6.0};
  const double dalpha = 1.0 * kDegToRad;
  const FeatherStopDynamics system(m);
  DynamicsWorkspace ws(system);
  ws.set_gust(g);
  ws.set_tilt(dalpha);
  const FeatherStopResult reused = simulate(system, ws, o, false);
  FeatherStopModel own = tilted(m, dalpha);
  own.excitation.gust = g;
  const FeatherStopResult rebuilt = simulate(own, o);
  ASSERT_EQ(reused.summary.status, ff::Status::ok) << reused.summary.message;
  ASSERT_EQ(rebuilt.summary.status, ff::Status::ok) << rebuilt.summary.message;
  ASSERT_EQ(reused.channels.size(), rebuilt.channels.size());
  for (std::size_t c = 0; c < reused.channels.size(); ++c)
    EXPECT_TRUE(reused.channels[c].values == rebuilt.channels[c].values) << reused.channels[c].name;
  EXPECT_GT(std::abs(channel(reused, "q1").values.back()), 0.0);  // the gust moved the plunge
}

// The trimmed start is the steady condition (eqs. 142-152): the swept cyclic (its cosine at full amplitude from t0 = 0,
// eqs. 145-146) and the vane oscillation are off while the trim iterates on the run's one system
// (DynamicsWorkspace::set_oscillation), the vane's steady incidence on: the start equals, to the last bit, that of
// the model without them (the same arithmetic, no tolerance). With the cyclic left on in the trim the gimbal's
// trimmed flap moves and the comparison fails.
TEST(FeatherStopExcitation, TheTrimmedStartIsTheSteadyConditionWithoutTheOscillation) {
  FeatherStopModel m = with_vane(60.0);
  add_rotor(m, 2.0 * kDegToRad);
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint{2000.0, 2000.0};
  m.excitation.vane.steady_incidence = 0.02;
  FeatherStopModel z = m;
  z.excitation.cyclic.start_time = 0.0;
  z.excitation.cyclic.lateral_cos = {0.02, 30.0, 10.0};
  z.excitation.vane.oscillation = {0.01, 30.0, 0.0};
  RunOptions o;
  o.end_time = 0.01;
  o.sample_rate = 100.0;
  o.initial = InitialCondition::trimmed;
  const auto a = simulate(m, o), b = simulate(z, o);
  ASSERT_EQ(a.summary.status, ff::Status::ok) << a.summary.message;
  ASSERT_EQ(b.summary.status, ff::Status::ok) << b.summary.message;
  const std::size_t nx = 2 * a.coordinate_names.size();  // the coordinates and their rates come first
  for (std::size_t c = 0; c < nx; ++c) EXPECT_EQ(a.channels[c].values.front(), b.channels[c].values.front()) << a.channels[c].name;
  EXPECT_NE(channel(a, "q1").values.front(), 0.0);  // the vane's steady lift holds the trimmed wing
  EXPECT_NE(channel(a, "a_prime").values.back(), channel(b, "a_prime").values.back());  // the cyclic acted in the run
}

TEST(FeatherStopExcitation, ZeroAmplitudesChangeNothingBitwise) {
  FeatherStopModel m = wing_only(60.0);
  add_rotor(m, 2.0 * kDegToRad);
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint{2000.0, 2000.0};
  m.wing_pylon.modes[0].ca.phi_z = 0.3;
  FeatherStopModel z = m;
  auto& x = z.excitation;
  x.gust.vertical = {GustProfile::sharp_edged, 0.0, 0.0, 0.01, 0.0};
  x.gust.head_on = {GustProfile::one_minus_cosine, 0.0, 0.0, 0.01, 20.0};
  x.cyclic.start_time = 0.02;
  x.cyclic.lateral_cos = {0.0, 30.0, 10.0};
  x.cyclic.longitudinal_sin = {0.0, 30.0, 10.0};
  x.vane.area = 0.0;  // no vane surface (a vane with area damps even at zero incidence)
  x.vane.lift_slope = 4.0;
  x.vane.oscillation = {0.01, 30.0, 0.0};
  RunOptions o;
  o.end_time = 0.06;
  o.sample_rate = 500.0;
  const auto a = simulate(m, o), b = simulate(z, o);
  ASSERT_EQ(a.summary.status, ff::Status::ok) << a.summary.message;
  ASSERT_EQ(a.channels.size(), b.channels.size());
  EXPECT_EQ(a.time, b.time);
  for (std::size_t c = 0; c < a.channels.size(); ++c) EXPECT_EQ(a.channels[c].values, b.channels[c].values) << a.channels[c].name;
  EXPECT_EQ(a.statistics.steps, b.statistics.steps);
}

TEST(FeatherStopExcitation, BadExcitationIsRejectedWithItsName) {
  FeatherStopModel m = wing_only(60.0);
  m.excitation.gust.vertical = {GustProfile::one_minus_cosine, 1.0, 0.0, 0.0, 0.0};
  try {
    validate(m);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("excitation.gust.vertical.length"), std::string::npos) << e.what();
  }
  m = with_vane(60.0);
  m.excitation.vane.phi_z = {1.0, 2.0};
  try {
    validate(m);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("excitation.vane mode data"), std::string::npos) << e.what();
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
