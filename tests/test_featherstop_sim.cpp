// Feather-stop simulation in vacuum: gimbal flapping frequency on a hub spring, the hinged-blade flap
// frequency (eq. 153), energy conservation over 100 revolutions, the work of a prescribed rotor speed,
// wing-pylon frequencies against the airframe FE analysis with the rotor lumped, rotating-beam modes used
// at another rotor speed, runaway detection, flapping lockout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <string>
#include <vector>

#include "airframe/airframe_modes.hpp"
#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "core/units.hpp"
#include "rotor/blade_kinematics.hpp"
#include "structure/rotating_beam_fe.hpp"
#include "core/eigen_solvers.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

namespace {

const Channel& channel(const FeatherStopResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.name == name) return c;
  throw std::runtime_error("no channel " + name);
}

// Mean frequency [rad/s] from the upward zero crossings (linear interpolation between samples).
double zero_crossing_frequency(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> up;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < 0.0 && y[i] >= 0.0) up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
  if (up.size() < 2) return 0.0;
  return 2.0 * kPi * static_cast<double>(up.size() - 1) / (up.back() - up.front());
}

// Undamped frequencies from the linearisation x_dot = A x of a conservative system (eigenvalues +-i omega).
std::vector<double> frequencies(const Linearization& lin) {
  ff::RealEigenSolve es(ff::EigenBackend::eigen);
  EXPECT_TRUE(es.compute(lin.A, false));
  std::vector<double> w;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (es.eigenvalues()(i).imag() > 1e-9) w.push_back(es.eigenvalues()(i).imag());
  std::sort(w.begin(), w.end());
  return w;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// A rotor of point masses on the feathering axis (no cg offset, no pitch inertia), no precone.
Rotor point_mass_rotor(int blades, std::vector<double> radius, std::vector<double> mass) {
  Rotor r;
  r.blade_count = blades;
  r.radius = radius.back();
  for (std::size_t i = 0; i < radius.size(); ++i) {
    BladeStation s;
    s.radius = radius[i];
    s.mass = mass[i];
    s.chord = 0.3;
    r.stations.push_back(s);
  }
  return r;
}

}  // namespace

TEST(FeatherStopSim, GimbalFlapsOnAHubSpringAtSqrtOmegaSquaredPlusKOverIBeta) {
  // Each blade flaps about the hub centre: I_b (beta_ddot + Omega^2 beta) = M; the isotropic spring gives
  // Q_a' = -K a', and sum_k cos^2 psi_k = N/2, so N/2 I_b (a'_ddot + Omega^2 a') = -K a': the rotating-frame
  // frequency nu = sqrt(Omega^2 + K / I_beta), I_beta = N/2 sum m r^2 (fixed frame: Omega +- nu).
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {1.0, 2.0, 3.0, 4.0}, {5.0, 5.0, 5.0, 5.0});
  m.rotor.flapping = FlappingModel::gimbal;
  const double K = 2.0e4, omega = 30.0;
  m.rotor.gimbal.restraint = rotor::HubRestraint(K, K);
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(omega);
  const double i_beta = 1.5 * 5.0 * (1 + 4 + 9 + 16);
  const double nu = std::sqrt(omega * omega + K / i_beta);
  RunOptions opt;
  // Central differences of the exact equations: relative error ~ h^2 |f'''| / |f'| ~ 1e-10; 1e-7.
  constexpr double kLinearization = 1e-7;
  const auto w = frequencies(linearize(m, opt));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_LT(rel(w[0], nu), kLinearization);
  EXPECT_LT(rel(w[1], nu), kLinearization);
  // Free decay from an initial a' rate (amplitude 0.05 / 31.4 = 1.6e-3 rad: the sin beta cos beta
  // nonlinearity shifts the frequency by ~ beta^2 / 8 ~ 3e-7). Zero crossings of a' over 1 s at 1 kHz:
  // a sine has no curvature at its zero, so linear interpolation errs by ~ (nu dt)^3 / 12 ~ 3e-6 of a
  // sample interval, integrator rtol 1e-9. Tolerance 2e-5.
  constexpr double kZeroCrossing = 2e-5;
  opt.end_time = 1.0;
  opt.sample_rate = 1000.0;
  opt.relative_tolerance = 1e-9;
  opt.absolute_tolerance = 1e-12;
  opt.initial_state = {{"a_prime_rate", 0.05}};
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const double measured = zero_crossing_frequency(r.time, channel(r, "a_prime").values);
  EXPECT_LT(rel(measured, nu), kZeroCrossing) << measured << " vs " << nu;
  // b' stays zero: no coupling in the rotating frame with an isotropic spring.
  double bmax = 0.0;
  for (double v : channel(r, "b_prime").values) bmax = std::max(bmax, std::abs(v));
  EXPECT_LT(bmax, 1e-9);
}

TEST(FeatherStopSim, HingedBladeRigidFlapModeFrequencyAgainstEq153) {
  // Uniform blade hinged at e = 0.05 R, rigid flap mode phi = r - e. The discrete model's exact rigid
  // frequency is nu^2 = Omega^2 sum m r (r - e) / sum m (r - e)^2; the mode is given at Omega_ref = 30 rad/s
  // (omega_ref from that formula: no hinge spring) and evaluated at Omega = 20 rad/s.
  const double R = 5.0, e = 0.05 * R;
  const int n = 40;
  std::vector<double> radius{e}, mass{0.0};
  for (int i = 0; i < n; ++i) {
    radius.push_back(e + (i + 0.5) * (R - e) / n);
    mass.push_back(1.0);
  }
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, radius, mass);
  double num = 0.0, den = 0.0;
  BladeMode md;
  md.name = "rigid_flap";
  for (std::size_t i = 0; i < radius.size(); ++i) {
    md.flap.push_back(radius[i] - e);
    md.lag.push_back(0.0);
    md.torsion.push_back(0.0);
    num += mass[i] * radius[i] * (radius[i] - e);
    den += mass[i] * (radius[i] - e) * (radius[i] - e);
  }
  const double ratio = std::sqrt(num / den);
  md.frequency = 30.0 * ratio;
  m.rotor.blade_modes.reference_rotor_speed = 30.0;
  m.rotor.blade_modes.modes = {md};
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(20.0);
  const auto w = frequencies(linearize(m, RunOptions{}));
  ASSERT_EQ(w.size(), 1u);
  constexpr double kLinearization = 1e-7;
  EXPECT_LT(rel(w[0], 20.0 * ratio), kLinearization);
  // Against the continuous uniform blade, nu^2 / Omega^2 = 1 + 3 e / (2 (R - e)): the midpoint rule with
  // 40 intervals is exact for the linear and, to (1/40)^2 / 12 ~ 5e-5 of the quadratic moment, for the other.
  constexpr double kMidpointRule = 1e-4;
  const double continuous = std::sqrt(1.0 + 1.5 * e / (R - e));
  EXPECT_LT(rel(w[0] / 20.0, continuous), kMidpointRule);
  // Eq. 153's approximation sqrt(1 + 3 e / (2 R)) is low by 0.18 % at e / R = 0.05 (session-1 summary).
  const double eq153 = std::sqrt(1.0 + 1.5 * e / R);
  EXPECT_NEAR(w[0] / 20.0 / eq153 - 1.0, 0.0018, 1e-4);
}

namespace {

// Energy test model: gimbal on a hub spring, one collective and one cyclic elastic blade mode, two
// wing-pylon modes moving the hub in all five eq. 92 freedoms, gravity, no damping, no air.
FeatherStopModel energy_model() {
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {0.0, 1.0, 2.0, 3.0}, {0.0, 4.0, 3.0, 2.0});
  m.rotor.precone = 0.03;
  m.rotor.mast_length = 0.6;
  m.rotor.stations[2].cg_offset = 0.03;
  m.rotor.stations[2].pitch_inertia = 0.02;
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint(3000.0, 3000.0);
  m.rotor.controls.collective = rotor::CollectiveSchedule::constant(0.1);
  m.rotor.controls.delta3 = 0.2;
  BladeMode a;
  a.name = "coll";
  a.frequency = 35.0;
  a.flap = {0.0, 0.2, 0.6, 1.0};
  a.lag = {0.0, 0.05, 0.1, 0.2};
  a.torsion = {0.0, 0.01, 0.02, 0.03};
  BladeMode c = a;
  c.name = "cyc";
  c.kind = BladeModeKind::cyclic;
  c.frequency = 50.0;
  c.flap = {0.0, 0.1, 0.5, 1.0};
  c.lag = {0.0, 0.3, 0.6, 1.0};
  m.rotor.blade_modes.reference_rotor_speed = 20.0;
  m.rotor.blade_modes.modes = {a, c};
  airframe::AirframeMode w1, w2;
  w1.frequency = 12.0;
  w1.generalized_mass = 200.0;
  w1.ca.phi_z = 1.0;
  w1.ca.phi_theta = 0.3;
  w2.frequency = 21.0;
  w2.generalized_mass = 150.0;
  w2.ca.phi_x = 0.5;
  w2.ca.phi_y = 0.2;
  w2.ca.phi_psi = 0.4;
  m.wing_pylon.modes = {w1, w2};
  m.wing_pylon.gravity_generalized_force = {50.0, 20.0};
  m.flight.gravity = 9.81;
  return m;
}

double max_drift(const FeatherStopResult& r) {
  const auto& e = channel(r, "total_energy").values;
  const auto& w = channel(r, "nonconservative_work").values;
  double drift = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) drift = std::max(drift, std::abs(e[i] - w[i] - (e[0] - w[0])));
  return drift;
}

}  // namespace

TEST(FeatherStopSim, EnergyIsConservedOverOneHundredRevolutionsWithTheRotorFree) {
  FeatherStopModel m = energy_model();
  m.rotor.speed.mode = RotorSpeedMode::free;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(20.0);
  m.rotor.speed.drive.shaft_inertia = 5.0;
  RunOptions opt;
  opt.integrator = Integrator::cvode_adams;
  opt.end_time = 100 * 2 * kPi / 20.0;  // 100 revolutions at the initial speed
  opt.sample_rate = 5.0;
  opt.relative_tolerance = 1e-8;
  opt.absolute_tolerance = 1e-9;
  opt.initial_state = {{"a_prime_rate", 0.3}, {"q1_rate", 0.2}, {"q2_rate", 0.1}, {"coll_rate", 0.1}, {"cyc_b_rate", 0.2}};
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const double kinetic0 = channel(r, "kinetic_energy").values.front();
  const double drift = max_drift(r);
  // Local errors of rtol 1e-8 accumulate over ~1e4 steps (random-walk to linear): a drift below
  // 1e-6 of the kinetic energy shows that the equations conserve energy (a missing term is >= 1e-3).
  constexpr double kEnergyDrift = 1e-6;
  EXPECT_LT(drift, kEnergyDrift * kinetic0) << "drift " << drift << " J of " << kinetic0 << " J";
  std::printf("steps %ld rhs %ld\n", r.statistics.steps, r.statistics.rhs_evaluations);
  std::printf("energy drift over 100 revolutions: %.3e J of %.3e J kinetic (%.2e)\n", drift, kinetic0, drift / kinetic0);
  // The rotor speed is a degree of freedom and exchanges energy with the rest.
  const auto& om = channel(r, "rotor_speed").values;
  EXPECT_GT(*std::max_element(om.begin(), om.end()) - *std::min_element(om.begin(), om.end()), 1e-6);
}

TEST(FeatherStopSim, EnergyBalanceIncludesTheWorkOfThePrescribedSpeedAndCollective) {
  // Prescribed rotor slowing 20 -> 8 rad/s and a collective ramp: T + V - (work of the holding torque and
  // the pitch input) stays constant.
  FeatherStopModel m = energy_model();
  m.rotor.speed.schedule = rotor::CollectiveSchedule::linear_ramp(0.2, 20.0, 1.2, 8.0);
  m.rotor.speed.drive.shaft_inertia = 5.0;
  m.rotor.controls.collective = rotor::CollectiveSchedule::linear_ramp(0.1, 0.1, 1.0, 1.2);
  RunOptions opt;
  opt.end_time = 1.5;
  opt.sample_rate = 20.0;
  opt.relative_tolerance = 1e-9;
  opt.absolute_tolerance = 1e-10;
  opt.max_step = 0.01;  // steps land near the schedules' corners
  opt.initial_state = {{"a_prime_rate", 0.3}, {"q1_rate", 0.2}};
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const double kinetic0 = channel(r, "kinetic_energy").values.front();
  const auto& work = channel(r, "nonconservative_work").values;
  // The prescribed motions do work of the order of the rotor's kinetic energy.
  EXPECT_GT(std::abs(work.back()), 0.3 * kinetic0);
  const double drift = max_drift(r);
  constexpr double kEnergyBalance = 1e-6;
  EXPECT_LT(drift, kEnergyBalance * kinetic0) << "drift " << drift << " J of " << kinetic0 << " J";
  std::printf("energy balance with prescribed speed: %.3e J of %.3e J (work %.3e J)\n", drift, kinetic0, work.back());
}

namespace {

// The light wing with a pylon of tests/test_airframe_modes.cpp (closed-form pylon modes).
airframe::AirframeModel pylon_on_wing() {
  airframe::AirframeModel m;
  m.name = "pylon on a light wing";
  const double L = 2.0;
  m.wing_length = L;
  airframe::WingSection s;
  s.ei_beam = 4.0e5 * L * L * L / 3.0;
  s.ei_chord = 9.0e5 * L * L * L / 3.0;
  s.gj = 6.0e5;
  s.mass_per_length = 1e-6;
  m.wing.span = {0.0, L};
  m.wing.sections = {s, s};
  m.pylon.mass = 50.0;
  m.pylon.z_p = 0.3;
  m.pylon.pitch_inertia = 4.0;
  m.pylon.yaw_inertia = 5.0;
  m.hub.mass = 20.0;
  m.hub.mast_length = 0.8;
  m.attachment.pitch_spring = 2.0e5;
  m.attachment.yaw_spring = 1.5e5;
  return m;
}

}  // namespace

TEST(FeatherStopSim, StoppedRotorOnTheWingPylonModesEqualsTheFeAnalysisWithTheRotorLumped) {
  // Modes without the rotor feed the simulation; its blade points (3 blades at 120 deg, stopped) must give
  // the frequencies of the FE analysis with the rotor lumped at the hub (mass N sum m, diametral inertia
  // N/2 sum m r^2, gimbal locked). Rigid blades, rigid hub.
  const std::vector<double> r{0.4, 0.9, 1.4}, ms{3.0, 2.0, 1.0};
  double mass = 0.0, inertia = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    mass += 3 * ms[i];
    inertia += 1.5 * ms[i] * r[i] * r[i];
  }
  airframe::AirframeModel bare = pylon_on_wing(), lumped = pylon_on_wing();
  lumped.rotor.mass = mass;
  lumped.rotor.diametral_inertia = inertia;
  lumped.rotor.gimbal = airframe::Gimbal::locked;
  airframe::AirframeOptions ao;
  ao.mode_count = 5;
  ao.element_count = 4;
  const auto modes = airframe::airframe_modes_at(bare, ao, 0.0);
  const auto reference = airframe::airframe_modes_at(lumped, ao, 0.0);

  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, r, ms);
  m.rotor.mast_length = bare.hub.mast_length;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  m.wing_pylon.modes = modes.modes;
  const auto w = frequencies(linearize(m, RunOptions{}));
  ASSERT_EQ(w.size(), modes.modes.size());
  // Five modes: the pylon-dominated ones (wing beam, yaw, chord, 2nd beam, axial); the light wing's own
  // modes start at 4e6 rad/s with 1e-6 kg modal masses and carry ~1e-7 of the hub motion (keeping them
  // only adds round-off to the central-difference linearisation). Truncation error measured < 1e-5.
  constexpr double kModalTruncation = 1e-5;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(rel(w[i], reference.modes[i].frequency), kModalTruncation)
        << "mode " << i + 1 << ": " << w[i] << " vs FE " << reference.modes[i].frequency;
    std::printf("wing-pylon mode %zu: %.6f rad/s, FE with the rotor lumped %.6f\n", i + 1, w[i],
                reference.modes[i].frequency);
  }
  // Free decay in the first coupled mode (initial velocity along its eigenvector): zero crossings of the
  // dominant coordinate give the FE frequency within the sampling interpolation error (~ (w dt)^2 / 24).
  const Linearization lin = linearize(m, RunOptions{});
  const int n = static_cast<int>(modes.modes.size());
  const Eigen::MatrixXd K = -lin.A.bottomLeftCorner(n, n);  // M^-1 K
  ff::RealEigenSolve es(ff::EigenBackend::eigen);
  EXPECT_TRUE(es.compute(K, true));
  Eigen::Index lowest = 0;
  for (Eigen::Index i = 1; i < n; ++i)
    if (es.eigenvalues()(i).real() < es.eigenvalues()(lowest).real()) lowest = i;
  const Eigen::VectorXd v = es.eigenvectors().col(lowest).real();
  Eigen::Index dominant = 0;
  v.cwiseAbs().maxCoeff(&dominant);
  RunOptions opt;
  const double w1 = reference.modes[0].frequency;
  opt.end_time = 4 * 2 * kPi / w1;
  opt.sample_rate = 40 * w1 / (2 * kPi);
  opt.relative_tolerance = 1e-9;
  opt.absolute_tolerance = 1e-14;
  for (int i = 0; i < n; ++i) opt.initial_state["q" + std::to_string(i + 1) + "_rate"] = 1e-3 * v(i) / v(dominant);
  const auto res = simulate(m, opt);
  ASSERT_EQ(res.summary.status, ff::Status::ok) << res.summary.message;
  const double measured = zero_crossing_frequency(res.time, channel(res, "q" + std::to_string(dominant + 1)).values);
  constexpr double kZeroCrossing = 1e-4;
  EXPECT_LT(rel(measured, w1), kZeroCrossing) << measured << " vs FE " << w1;
  std::printf("free decay zero crossings: %.6f rad/s, FE %.6f\n", measured, w1);

  // Massless blades: the simulation returns the input modal frequencies (report II.A.6.b(2)(b)).
  for (auto& s : m.rotor.stations) s.mass = 0.0;
  const auto w0 = frequencies(linearize(m, RunOptions{}));
  ASSERT_EQ(w0.size(), modes.modes.size());
  for (std::size_t i = 0; i < w0.size(); ++i)
    EXPECT_LT(rel(w0[i], modes.modes[i].frequency), 1e-7) << "mode " << i + 1;
}

TEST(FeatherStopSim, RotatingCantileverModesAtOneSpeedGiveThePublishedFrequenciesAtAnother) {
  // Uniform cantilever from the shaft (Wright et al. 1982, Table 1: Omega_bar = 12 gives 13.1702, 37.6031).
  // Flap modes from the rotating-beam FE at Omega_bar = 0 (non-rotating) and 6 feed the model, which then
  // runs at Omega_bar = 12: K_el = m_e omega_ref^2 - K_cf(Omega_ref) plus the kinematics' K_cf(Omega) must
  // give the new values.
  const double mpl = 12.0, ei = 3.0e4, L = 5.0;
  const double omega_ref = std::sqrt(ei / (mpl * std::pow(L, 4)));
  structure::BladeSection s;
  s.mass_per_length = mpl;
  s.ei_flap = ei;
  s.ei_lag = 50 * ei;
  s.gj = 1e7;
  s.torsional_inertia = 0.05;
  structure::BladeStructure b;
  b.table.radius = {0.0, L};
  b.table.sections = {s, s};
  b.table.tip_radius = L;
  b.root.radius = 0.0;
  structure::BladeModalOptions bo;
  bo.mode_count = 6;
  bo.segments = 24;
  for (double reference : {0.0, 6.0}) {
    structure::BladeOperatingPoint op;
    op.rotor_speed = reference * omega_ref;
    const auto fe = structure::solve_rotating_beam_fe(b, op, bo);
    FeatherStopModel m;
    m.rotor = point_mass_rotor(3, fe.station_radius, fe.station_mass);
    m.rotor.blade_modes.reference_rotor_speed = op.rotor_speed;
    for (const auto& md : fe.modes) {
      if (md.dominant != "flap") continue;
      BladeMode x;
      x.name = "flap" + std::to_string(m.rotor.blade_modes.modes.size() + 1);
      x.frequency = md.frequency;
      x.flap = md.flap;
      x.lag.assign(md.flap.size(), 0.0);
      x.torsion.assign(md.flap.size(), 0.0);
      m.rotor.blade_modes.modes.push_back(x);
    }
    ASSERT_GE(m.rotor.blade_modes.modes.size(), 3u);
    m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(12.0 * omega_ref);
    const auto w = frequencies(linearize(m, RunOptions{}));
    // Two error sources: the Ritz basis (modes at another speed) and the foreshortening of the
    // piecewise-linear deflection through the stations against the FE's cubic shapes (geometric stiffness
    // discretisation, O(1/segments^2)). Measured from Omega_bar 0: +0.05 % / -0.17 %, from 6: +0.02 % /
    // -0.15 % for modes 1 / 2; tolerance 0.5 % (the published-table acceptance of
    // test_rotating_beam_fe.cpp), far below the 270 % change of the fundamental from Omega_bar 0 to 12.
    constexpr double kRitzAndDiscretisation = 5e-3;
    EXPECT_LT(rel(w[0] / omega_ref, 13.1702), kRitzAndDiscretisation) << w[0] / omega_ref;
    EXPECT_LT(rel(w[1] / omega_ref, 37.6031), kRitzAndDiscretisation) << w[1] / omega_ref;
    std::printf("cantilever at Omega_bar 12 from modes at %.0f: %.4f (13.1702), %.4f (37.6031)\n", reference,
                w[0] / omega_ref, w[1] / omega_ref);
  }
}

TEST(FeatherStopSim, NegativeStiffnessDivergenceStopsWithAMessageAndKeepsItsSamples) {
  // Rigid flap mode about the hub centre given at Omega_ref = 30 rad/s with omega_ref = 15 rad/s: K_el =
  // m_e (15^2 - 30^2) < 0. With the rotor stopped and gravity along the shaft (helicopter mode), the blade
  // diverges exponentially (rate sqrt(675) = 26 /s) and the runaway guard stops the run.
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {0.0, 1.0, 2.0}, {0.0, 2.0, 2.0});
  BladeMode md;
  md.name = "flap";
  md.frequency = 15.0;
  md.flap = {0.0, 1.0, 2.0};
  md.lag = {0.0, 0.0, 0.0};
  md.torsion = {0.0, 0.0, 0.0};
  m.rotor.blade_modes.reference_rotor_speed = 30.0;
  m.rotor.blade_modes.modes = {md};
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  m.wing_pylon.conversion_angle = 90.0 * kDegToRad;
  m.flight.gravity = 9.81;
  RunOptions opt;
  opt.end_time = 3.0;
  opt.sample_rate = 200.0;
  const auto r = simulate(m, opt);
  EXPECT_EQ(r.summary.status, ff::Status::runaway);
  EXPECT_NE(r.summary.message.find("blade1 flap angle"), std::string::npos) << r.summary.message;
  EXPECT_NE(r.summary.message.find("exceeds the runaway limit 1.5"), std::string::npos) << r.summary.message;
  ASSERT_GT(r.time.size(), 10u);
  EXPECT_LT(r.time.back(), 2.0);
  for (const auto& c : r.channels) EXPECT_EQ(c.values.size(), r.time.size()) << c.name;
}

TEST(FeatherStopSim, FlappingLockoutClampsTheGimbalWhereItIs) {
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {1.0, 2.0}, {3.0, 3.0});
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint(1000.0, 1000.0);
  m.rotor.gimbal.lockout.at_time = 0.0123;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(25.0);
  RunOptions opt;
  opt.end_time = 0.1;
  opt.sample_rate = 1000.0;
  opt.initial_state = {{"a_prime_rate", 0.5}};
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  // Root finding on t - t_lock locates the event to the integrator's root tolerance (~1e-12 s here).
  EXPECT_NEAR(r.gimbal_lock_time, 0.0123, 1e-9);
  const auto& a = channel(r, "a_prime").values;
  const auto& ad = channel(r, "a_prime_rate").values;
  EXPECT_GT(std::abs(a[13]), 1e-3);  // it had moved before the lock
  for (std::size_t i = 13; i < a.size(); ++i) {
    EXPECT_EQ(ad[i], 0.0);
    EXPECT_EQ(a[i], a[13]);
  }
}

TEST(FeatherStopSim, BadRunOptionsAndInitialStateNamesAreReported) {
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {1.0, 2.0}, {3.0, 3.0});
  RunOptions opt;
  opt.initial_state = {{"a_prime_rate", 0.5}};
  try {
    (void)simulate(m, opt);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("initial_state: expected a coordinate name"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("found 'a_prime_rate'"), std::string::npos) << e.what();
  }
  opt.initial_state.clear();
  opt.end_time = -1.0;
  EXPECT_THROW((void)simulate(m, opt), std::invalid_argument);
}

TEST(FeatherStopSim, HubAndBladeRootLoadsOfGravityAndCentrifugalForce) {
  // Statics and steady rotation in closed form: 3 blades of point masses on the feathering axis.
  constexpr double kStatics = 1e-9;  // sums of a few products, relative to the loads
  const std::vector<double> r{0.5, 1.5, 2.5}, ms{2.0, 1.5, 1.0};
  double mb = 0.0, first = 0.0, arm = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    mb += ms[i];
    first += ms[i] * r[i];
    arm += ms[i] * (r[i] - r.front());
  }
  const double g = 9.81;
  {
    // Stopped rotor, airplane mode, blade 1 turned to psi = 90 deg (outboard, horizontal). Pylon X is up,
    // so the blades' weight loads the pylon with -3 m_b g along X; blade 1 sees its weight along e6 (the
    // lead direction): lag moment about -e8 of -g sum m (r - r_root), no radial force.
    FeatherStopModel m;
    m.rotor = point_mass_rotor(3, r, ms);
    m.rotor.speed.mode = RotorSpeedMode::free;
    m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
    m.rotor.speed.drive.shaft_inertia = 1.0;
    m.flight.gravity = g;
    RunOptions opt;
    opt.end_time = 0.01;
    opt.sample_rate = 100.0;
    opt.initial_state = {{"psi", 0.5 * kPi}};
    const auto res = simulate(m, opt);
    ASSERT_EQ(res.summary.status, ff::Status::ok) << res.summary.message;
    const double w = 3 * mb * g;
    EXPECT_NEAR(channel(res, "hub_force_X").values.front(), -w, kStatics * w);
    EXPECT_NEAR(channel(res, "hub_force_Y").values.front(), 0.0, kStatics * w);
    EXPECT_NEAR(channel(res, "hub_force_Z").values.front(), 0.0, kStatics * w);
    for (const char* c : {"hub_moment_X", "hub_moment_Y", "hub_moment_Z"})
      EXPECT_NEAR(channel(res, c).values.front(), 0.0, kStatics * w * r.back()) << c;
    EXPECT_NEAR(channel(res, "blade1_root_lag_moment").values.front(), -g * arm, kStatics * g * arm);
    EXPECT_NEAR(channel(res, "blade1_root_flap_moment").values.front(), 0.0, kStatics * g * arm);
    EXPECT_NEAR(channel(res, "blade1_root_radial_force").values.front(), 0.0, kStatics * w);
  }
  {
    // Steady rotation, no gravity: the root carries the centrifugal force sum m Omega^2 r; the hub none.
    FeatherStopModel m;
    m.rotor = point_mass_rotor(3, r, ms);
    const double omega = 25.0;
    m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(omega);
    RunOptions opt;
    opt.end_time = 0.01;
    opt.sample_rate = 100.0;
    const auto res = simulate(m, opt);
    ASSERT_EQ(res.summary.status, ff::Status::ok) << res.summary.message;
    const double cf = omega * omega * first;
    EXPECT_NEAR(channel(res, "blade1_root_radial_force").values.back(), cf, kStatics * cf);
    EXPECT_NEAR(channel(res, "hub_force_X").values.back(), 0.0, kStatics * cf);
    EXPECT_NEAR(channel(res, "hub_force_Y").values.back(), 0.0, kStatics * cf);
    EXPECT_NEAR(channel(res, "drive_torque").values.back(), 0.0, kStatics * cf);
  }
}

TEST(FeatherStopSim, TrimmedStartIsTheStaticEquilibriumUnderGravity) {
  // One plunge mode (phi_z = 1 at CA) carrying a stopped 3-blade rotor: q = g (G + 3 m_b) / (M omega^2).
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {0.5, 1.5}, {2.0, 1.0});
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  airframe::AirframeMode md;
  md.frequency = 10.0;
  md.generalized_mass = 80.0;
  md.ca.phi_z = 1.0;
  m.wing_pylon.modes = {md};
  m.wing_pylon.gravity_generalized_force = {60.0};
  m.flight.gravity = 9.81;
  RunOptions opt;
  opt.initial = InitialCondition::trimmed;
  opt.end_time = 0.5;
  opt.sample_rate = 20.0;
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const double q = 9.81 * (60.0 + 9.0) / (80.0 * 100.0);
  constexpr double kTrim = 1e-8;  // Newton tolerance 1e-8 of the residual scale
  EXPECT_NEAR(channel(r, "q1").values.front(), q, kTrim * std::max(1.0, q));
  // It stays there (no start transient): the integrator's tolerance, ~1e-8 m.
  double dev = 0.0;
  for (double v : channel(r, "q1").values) dev = std::max(dev, std::abs(v - q));
  EXPECT_LT(dev, 1e-7);
}

TEST(FeatherStopSim, TheThreeIntegratorsAgreeAndReportProgress) {
  // Gimbal free decay on a hub spring: the same trajectory from CVODE BDF, CVODE Adams (fixed-point and Newton
  // iterations) and ARKODE ERK.
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {1.0, 2.0}, {3.0, 3.0});
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint(1000.0, 1000.0);
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(25.0);
  std::vector<double> finals;
  for (Integrator in : {Integrator::cvode_bdf, Integrator::cvode_adams, Integrator::arkode_erk, Integrator::cvode_adams_newton}) {
    RunOptions opt;
    opt.integrator = in;
    opt.end_time = 0.2;
    opt.sample_rate = 50.0;
    opt.relative_tolerance = 1e-9;
    opt.absolute_tolerance = 1e-12;
    opt.initial_state = {{"a_prime_rate", 0.5}};
    int calls = 0;
    opt.progress = [&](double t, double end) {
      ++calls;
      EXPECT_LE(t, end);
    };
    const auto r = simulate(m, opt);
    ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
    EXPECT_GT(calls, 0);
    EXPECT_GT(r.statistics.steps, 0);
    EXPECT_GT(r.statistics.rhs_evaluations, 0);
    finals.push_back(r.final_coordinates.at(0));
  }
  // Each meets rtol 1e-9 locally; over ~1 oscillation the global errors stay below 1e-6 of the
  // amplitude (0.5 / 25 = 0.02 rad).
  constexpr double kIntegratorAgreement = 1e-6 * 0.02;
  EXPECT_NEAR(finals[1], finals[0], kIntegratorAgreement);
  EXPECT_NEAR(finals[2], finals[0], kIntegratorAgreement);
  EXPECT_NEAR(finals[3], finals[0], kIntegratorAgreement);
}

TEST(FeatherStopSim, GimbalFlappingStopsLimitTheFlapAndConserveEnergy) {
  // Stops at +-0.02 rad with a stiff spring (eqs. 139-141): the free amplitude 0.05 rad is cut to a little
  // beyond the stop, and the stop springs are conservative (their potential is in the energy).
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {1.0, 2.0}, {3.0, 3.0});
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint(1000.0, 1000.0);
  m.rotor.gimbal.has_stops = true;
  m.rotor.gimbal.stops = {-0.02, 0.02, 2.0e5};
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(25.0);
  RunOptions opt;
  opt.integrator = Integrator::cvode_adams;
  opt.end_time = 0.5;
  opt.sample_rate = 2000.0;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  const double nu = std::sqrt(25.0 * 25.0 + 1000.0 / (1.5 * 15.0));
  opt.initial_state = {{"a_prime_rate", 0.05 * nu}};
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  double peak = 0.0;
  for (int k = 1; k <= 3; ++k)
    for (double v : channel(r, "blade" + std::to_string(k) + "_flap").values) peak = std::max(peak, std::abs(v));
  // Stop deflection: the blade's flap energy ~ 1/2 I nu^2 (0.05)^2 against 1/2 K_stop x^2 with a third of
  // the gimbal's inertia per blade: overshoot ~ 0.05 sqrt(I_b nu^2 / K_stop) ~ 0.02 rad at most.
  EXPECT_LT(peak, 0.045);
  EXPECT_GT(peak, 0.02);
  // Against the flapping energy 1/2 I_beta a'_dot^2 (the spin energy is 750 times larger and constant).
  const double flap_energy = 0.5 * 1.5 * 15.0 * std::pow(0.05 * nu, 2);
  constexpr double kEnergyDrift = 1e-5;  // kinks at the stops: the integrator's error control resolves them
  EXPECT_LT(max_drift(r), kEnergyDrift * flap_energy);
  std::printf("flapping stops: peak flap %.4f rad, energy drift %.2e J of %.3e J flapping\n", peak, max_drift(r),
              flap_energy);
}

TEST(FeatherStopSim, AnisotropicHubSpringExchangesEnergyWithTheFreeRotor) {
  // K_a != K_b: the restraint's potential depends on the azimuth, so it puts a torque on the free rotor
  // (-dV/dpsi = (K_a - K_b) beta_long beta_lat); energy is still conserved.
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {1.0, 2.0}, {3.0, 3.0});
  m.rotor.flapping = FlappingModel::gimbal;
  m.rotor.gimbal.restraint = rotor::HubRestraint(4000.0, 500.0);
  m.rotor.speed.mode = RotorSpeedMode::free;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(10.0);
  m.rotor.speed.drive.shaft_inertia = 0.2;
  RunOptions opt;
  opt.integrator = Integrator::cvode_adams;
  opt.end_time = 1.0;
  opt.sample_rate = 200.0;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  opt.initial_state = {{"a_prime_rate", 2.0}};
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const auto& om = channel(r, "rotor_speed").values;
  EXPECT_GT(*std::max_element(om.begin(), om.end()) - *std::min_element(om.begin(), om.end()), 1e-3);
  const double flap_energy = 0.5 * 1.5 * 15.0 * 4.0;
  constexpr double kEnergyDrift = 1e-6;
  EXPECT_LT(max_drift(r), kEnergyDrift * flap_energy);
}

TEST(FeatherStopSim, ResponsePointsModalLoadsAndIndividualBladeModes) {
  // Outputs through the mode shapes (sum phi q, sum phi q_ddot, sum c q) on the trimmed plunge mode, and
  // individual blade modes: a hinged rigid flap mode per blade gives three equal flap frequencies.
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {0.5, 1.5}, {2.0, 1.0});
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  airframe::AirframeMode md;
  md.frequency = 10.0;
  md.generalized_mass = 80.0;
  md.ca.phi_z = 1.0;
  m.wing_pylon.modes = {md};
  m.wing_pylon.response_points = {{"crew", {0.0}, {0.0}, {2.0}}};
  m.wing_pylon.modal_loads = {{"root_moment", dim::moment, {3.0e4}}};
  RunOptions opt;
  opt.end_time = 0.2;
  opt.sample_rate = 50.0;
  opt.initial_state = {{"q1", 0.01}};
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const auto& q = channel(r, "q1").values;
  const auto& qd = channel(r, "q1_rate").values;
  const double w2 = 100.0 * 80.0 / (80.0 + 9.0);  // omega^2 with the blade mass on the plunge
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_NEAR(channel(r, "crew_z").values[i], 2.0 * q[i], 1e-15);
    EXPECT_NEAR(channel(r, "root_moment").values[i], 3.0e4 * q[i], 1e-9);
    EXPECT_NEAR(channel(r, "crew_acc_z").values[i], -2.0 * w2 * q[i], 1e-9 * w2);
  }
  (void)qd;
  // a unit q1 moves the plunge 1 m (phi_z = 1): q1 is a length, its rate a velocity (the CSV in the case's units)
  EXPECT_EQ(channel(r, "q1").dimension, dim::length);
  EXPECT_EQ(channel(r, "q1_rate").dimension, dim::velocity);
  FeatherStopModel h;
  h.rotor = point_mass_rotor(3, {0.0, 1.0, 2.0}, {0.0, 1.0, 1.0});
  BladeMode f;
  f.name = "flap";
  f.flap = {0.0, 1.0, 2.0};
  f.lag = {0.0, 0.0, 0.0};
  f.torsion = {0.0, 0.0, 0.0};
  f.frequency = 30.0;
  h.rotor.blade_modes.reference_rotor_speed = 30.0;
  h.rotor.blade_modes.coupling = BladeModeCoupling::individual;
  h.rotor.blade_modes.modes = {f};
  h.rotor.speed.schedule = rotor::CollectiveSchedule::constant(20.0);
  const auto w = frequencies(linearize(h, RunOptions{}));
  ASSERT_EQ(w.size(), 3u);
  for (double x : w) EXPECT_NEAR(x, 20.0, 1e-6 * 20.0);  // hinged at the hub centre: nu = Omega
}

TEST(FeatherStopSim, BladeFlapStopsOfHingedModalBlades) {
  // A rigid flap mode about a hinge at e with stops at +-0.03 rad on beta = eta_tip / (r_tip - e).
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {0.2, 1.2, 2.2}, {0.0, 1.0, 1.0});
  BladeMode f;
  f.name = "flap";
  f.flap = {0.0, 1.0, 2.0};
  f.lag = {0.0, 0.0, 0.0};
  f.torsion = {0.0, 0.0, 0.0};
  const double num = 1.2 * 1.0 + 2.2 * 2.0, den = 1.0 + 4.0;
  f.frequency = 25.0 * std::sqrt(num / den);  // no hinge spring at Omega_ref
  m.rotor.blade_modes.reference_rotor_speed = 25.0;
  m.rotor.blade_modes.modes = {f};
  m.rotor.blade_flap_stops.enabled = true;
  m.rotor.blade_flap_stops.hinge_radius = 0.2;
  m.rotor.blade_flap_stops.stops = {-0.03, 0.03, 5.0e3};
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(25.0);
  RunOptions opt;
  opt.integrator = Integrator::cvode_adams;
  opt.end_time = 0.5;
  opt.sample_rate = 1000.0;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  opt.initial_state = {{"flap_rate", 2.0}};  // beta = zeta; free amplitude 2 / 26.5 = 0.076 rad
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  double peak = 0.0;
  for (double v : channel(r, "blade1_flap").values) peak = std::max(peak, std::abs(v));
  const double free_amplitude = 2.0 / (25.0 * std::sqrt(num / den));
  // The stop spring (5e3 N m/rad on top of the centrifugal 3.5e3) cuts the excursion beyond 0.03 by about
  // sqrt(3.5 / 8.5) = 0.64 (measured 0.064 rad peak against 0.076 free).
  EXPECT_LT(peak, 0.9 * free_amplitude);
  EXPECT_GT(peak, 0.03);
  const double flap_energy = 0.5 * 3.0 * den * 4.0;
  EXPECT_LT(max_drift(r), 1e-6 * flap_energy);
}

TEST(FeatherStopSim, HubLoadsAreTheRotorsGeneralizedForceOnTheWingModes) {
  // TFF, TFM (eqs. 82-88) are what the rotor does to the pylon: their virtual work through each mode's
  // hub-centre displacement and pylon rotation (eq. 92 data) must equal the rotor's share of the modal
  // equation, M_e (q_ddot + omega^2 q) - G g. Gimbal on a spring, elastic blade modes, turning rotor.
  FeatherStopModel m = energy_model();
  m.rotor.speed.schedule = rotor::CollectiveSchedule::linear_ramp(0.0, 20.0, 1.0, 15.0);
  const FeatherStopDynamics dyn(m);
  const auto& L = dyn.layout();
  Eigen::VectorXd x = dyn.undeflected_state();
  for (int i = 0; i < L.n; ++i) {
    x(i) = 0.02 * (i + 1) * (i % 2 ? -1.0 : 1.0);
    x(L.n + i) = 0.3 - 0.1 * i;
  }
  Eigen::VectorXd xd;
  DynamicsOutputs o;
  ASSERT_TRUE(dyn.rhs(0.4, x, false, xd, &o));
  double theta_p = m.wing_pylon.conversion_angle, psi_p = 0.0;
  for (int i = 0; i < L.wing_modes; ++i) {
    theta_p += m.wing_pylon.modes[static_cast<std::size_t>(i)].ca.phi_theta * x(i);
    psi_p += m.wing_pylon.modes[static_cast<std::size_t>(i)].ca.phi_psi * x(i);
  }
  const Eigen::Matrix3d P = rotor::pylon_frame(theta_p, psi_p);
  const Eigen::Vector3d F = P * o.hub_force, M = P * o.hub_moment;
  const Eigen::Vector3d E2 = Eigen::Vector3d::UnitY(), e2 = rotor::pylon_pitch_rotation(theta_p).col(2), e3 = P.col(2);
  for (int i = 0; i < L.wing_modes; ++i) {
    const auto& md = m.wing_pylon.modes[static_cast<std::size_t>(i)];
    const Eigen::Vector3d rot = md.ca.phi_theta * E2 + md.ca.phi_psi * e2;
    const Eigen::Vector3d disp = Eigen::Vector3d(md.ca.phi_x, md.ca.phi_y, md.ca.phi_z) +
                                 m.rotor.mast_length * rot.cross(e3);
    const double q_rotor = F.dot(disp) + M.dot(rot);
    const double q_modal = md.generalized_mass * (o.q_ddot(i) + md.frequency * md.frequency * x(i)) -
                           m.wing_pylon.gravity_generalized_force[static_cast<std::size_t>(i)] * m.flight.gravity;
    // Same sums formed two ways (points' Kane terms vs. resultant force and moment): round-off of the
    // O(1e4 N) centrifugal forces that cancel in the resultant, ~1e-9 of them.
    constexpr double kResultant = 1e-8;
    EXPECT_NEAR(q_rotor, q_modal, kResultant * 1e4) << "mode " << i + 1;
    std::printf("mode %d: rotor generalized force %.6f N from the hub loads, %.6f N from the modal equation\n", i + 1, q_rotor, q_modal);
  }
}

TEST(FeatherStopSim, StructuralAndGimbalDampingGiveTheirDecayRates) {
  // Linearised decay rates (real parts of the eigenvalues): a wing mode alone, -tau omega (eq. 93); a blade
  // mode, -tau omega_ref (eq. 48: damping 2 tau omega_ref m_e per blade, mass m_e per blade); the gimbal
  // damper c on a' (mass I_beta), -c / (2 I_beta).
  constexpr double kLinearization = 1e-6;
  auto decay_rates = [](const Linearization& lin) {
    ff::RealEigenSolve es(ff::EigenBackend::eigen);
    EXPECT_TRUE(es.compute(lin.A, false));
    std::vector<double> re;
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
      if (es.eigenvalues()(i).imag() > 1e-9) re.push_back(-es.eigenvalues()(i).real());
    std::sort(re.begin(), re.end());
    return re;
  };
  {
    FeatherStopModel m;
    m.rotor = point_mass_rotor(3, {1.0, 2.0}, {0.0, 0.0});
    m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
    airframe::AirframeMode md;
    md.frequency = 12.0;
    md.generalized_mass = 50.0;
    md.ca.phi_z = 1.0;
    m.wing_pylon.modes = {md};
    m.wing_pylon.damping_ratio = {0.03};
    const auto d = decay_rates(linearize(m, RunOptions{}));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0], 0.03 * 12.0, kLinearization * 12.0);
  }
  {
    FeatherStopModel m;
    m.rotor = point_mass_rotor(3, {0.0, 1.0, 2.0}, {0.0, 1.0, 1.0});
    BladeMode f;
    f.name = "flap";
    f.flap = {0.0, 1.0, 2.0};
    f.lag = {0.0, 0.0, 0.0};
    f.torsion = {0.0, 0.0, 0.0};
    f.frequency = 30.0;
    f.damping_ratio = 0.04;
    m.rotor.blade_modes.reference_rotor_speed = 30.0;
    m.rotor.blade_modes.modes = {f};
    m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(20.0);
    const auto d = decay_rates(linearize(m, RunOptions{}));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0], 0.04 * 30.0, kLinearization * 30.0);
  }
  {
    FeatherStopModel m;
    m.rotor = point_mass_rotor(3, {1.0, 2.0}, {3.0, 3.0});
    m.rotor.flapping = FlappingModel::gimbal;
    m.rotor.gimbal.restraint = rotor::HubRestraint(1000.0, 1000.0);
    m.rotor.gimbal.damping = 50.0;
    m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(25.0);
    const double i_beta = 1.5 * 3.0 * (1.0 + 4.0);
    const auto d = decay_rates(linearize(m, RunOptions{}));
    ASSERT_EQ(d.size(), 2u);
    for (double x : d) EXPECT_NEAR(x, 50.0 / (2 * i_beta), kLinearization * 25.0);
  }
}

TEST(FeatherStopSim, DriveTrainEngineGovernorClutchAndBrake) {
  // Free rigid rotor in vacuum, total polar inertia I = I_s + N sum m r^2: torque Q gives Omega_dot = Q / I.
  FeatherStopModel m;
  m.rotor = point_mass_rotor(3, {1.0, 2.0}, {1.0, 1.0});
  m.rotor.speed.mode = RotorSpeedMode::free;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(10.0);
  DriveTrain& d = m.rotor.speed.drive;
  d.shaft_inertia = 5.0;
  const double I = 5.0 + 3.0 * (1.0 + 4.0);
  d.engine_torque = 40.0;
  d.clutch_release_time = 0.5;  // engine torque 40 N m for 0.5 s: Omega 10 -> 11
  d.brake_time = 1.0;
  d.brake_torque = 20.0 * I;    // then 20 rad/s^2 of braking: stopped at t = 1.55 s
  d.brake_smoothing_speed = 0.01;
  RunOptions opt;
  opt.end_time = 2.0;
  opt.sample_rate = 100.0;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const auto& om = channel(r, "rotor_speed").values;
  // Samples at 0.25 s, 0.75 s, 1.25 s and the end; the integrator meets the torque steps within rtol.
  constexpr double kDrive = 1e-6;
  EXPECT_NEAR(om[25], 10.0 + 40.0 / I * 0.25, kDrive * 10.0);
  EXPECT_NEAR(om[75], 10.0 + 40.0 / I * 0.5, kDrive * 10.0);  // clutch released: coasting
  EXPECT_NEAR(om[125], 10.0 + 40.0 / I * 0.5 - 20.0 * 0.25, kDrive * 10.0);
  EXPECT_LT(std::abs(om.back()), 0.01);  // held by the smoothed brake (tanh within its smoothing speed)
  // Energy: the engine's and the brake's work is all the kinetic energy change.
  EXPECT_LT(max_drift(r), 1e-6 * 0.5 * I * 100.0);
  // The governor alone: Omega -> governed speed with time constant I / K_g.
  FeatherStopModel g = m;
  g.rotor.speed.drive = DriveTrain{};
  g.rotor.speed.drive.shaft_inertia = 5.0;
  g.rotor.speed.drive.governor_gain = 2.0 * I;  // time constant 0.5 s
  g.rotor.speed.drive.governed_speed = 12.0;
  opt.end_time = 1.0;
  const auto rg = simulate(g, opt);
  ASSERT_EQ(rg.summary.status, ff::Status::ok) << rg.summary.message;
  EXPECT_NEAR(channel(rg, "rotor_speed").values.back(), 12.0 - 2.0 * std::exp(-2.0), kDrive * 12.0);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
