// Feather-stop simulation with airloads: aerodynamic flap damping of the gimbal against quasi-steady strip
// theory and eq. 223, the free rotor settling to its windmilling speed against eq. 134, windmilling trim.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "aero/airfoil_set.hpp"
#include "aero/airfoil_table.hpp"
#include "analysis/featherstop/featherstop_harmonics.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "core/units.hpp"
#include "rotor/special_provisions.hpp"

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

// Thin airfoil without drag and (with a huge speed of sound) without compressibility: c_l = 2 pi alpha.
std::shared_ptr<const aero::AirfoilSet> lift_only_set(double cd0) {
  aero::ThinAirfoilOptions o;
  o.cd0 = cd0;
  return std::make_shared<const aero::AirfoilSet>(std::vector<aero::AirfoilSection>{
      {"thin", 0.0, 1.0, std::make_shared<const aero::AirfoilTable>(aero::thin_airfoil_table(o))}});
}

constexpr double kR = 3.0, kChord = 0.05, kRho = 1.225, kOmega = 30.0;
constexpr int kStrips = 10;
constexpr double kRoot = 0.3;

// Airplane mode (shaft along the free stream), 3 blades of point masses on the feathering axis with one
// strip each, quarter chord on the axis.
FeatherStopModel windmill(double airspeed, double cd0, double chord = kChord, double mass = 0.5) {
  FeatherStopModel m;
  Rotor& r = m.rotor;
  r.blade_count = 3;
  r.radius = kR;
  const double dr = (kR - kRoot) / kStrips;
  for (int i = 0; i < kStrips; ++i) {
    BladeStation s;
    s.radius = kRoot + (i + 0.5) * dr;
    s.width = dr;
    s.mass = mass;
    s.chord = chord;
    r.stations.push_back(s);
  }
  r.airfoils = lift_only_set(cd0);
  r.pitch_damping.enabled = false;
  m.flight.airspeed = airspeed;
  m.flight.density = kRho;
  m.flight.speed_of_sound = 1e7;
  return m;
}

// Decay rate sigma of a' from its peaks (parabola through each sampled maximum, least squares on ln).
double decay_rate(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> tp, lp;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (y[i] > y[i - 1] && y[i] >= y[i + 1] && y[i] > 0) {
      const double a = 0.5 * (y[i - 1] - 2 * y[i] + y[i + 1]), b = 0.5 * (y[i + 1] - y[i - 1]);
      const double x = -b / (2 * a);
      tp.push_back(t[i] + x * (t[i + 1] - t[i]));
      lp.push_back(std::log(y[i] + b * x + a * x * x));
    }
  }
  const double n = static_cast<double>(tp.size());
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t k = 0; k < tp.size(); ++k) {
    st += tp[k];
    sl += lp[k];
    stt += tp[k] * tp[k];
    stl += tp[k] * lp[k];
  }
  return -(n * stl - st * sl) / (n * stt - st * st);
}

}  // namespace

TEST(FeatherStopSimAero, GimbalAerodynamicFlapDampingAgainstStripTheoryAndEq223) {
  // Windmilling blade with the ideal twist theta(r) = atan(U / (Omega r)) so that alpha = 0 at every strip
  // (no drag, no inflow): a flap rate r beta_dot changes v_P and the normal force by
  // -1/2 rho c a (Omega r) cos(phi) r beta_dot dr, so I_b (beta_ddot + 2 zeta Omega beta_dot + Omega^2 beta) = 0
  // with zeta = sum 1/2 rho c a Omega r^3 cos(phi) dr / (2 I_b Omega), a = 2 pi. Eq. 223 approximates this by
  // gamma / 16 cos(phi_3/4), gamma = rho a c R^4 / I_b, phi_3/4 = atan(U / (Omega R)) as printed (eq. 224):
  // blade from the shaft to the tip and one inflow angle. a' carries N/2 times the blade's inertia and damping.
  for (double mu : {0.3, 0.7, 1.2}) {
    const double U = mu * kOmega * kR;
    FeatherStopModel m = windmill(U, 0.0);
    double ib = 0.0, c = 0.0;
    for (auto& s : m.rotor.stations) {
      const double phi = std::atan2(U, kOmega * s.radius);
      s.twist = phi;
      ib += s.mass * s.radius * s.radius;
      c += 0.5 * kRho * kChord * 2 * kPi * kOmega * std::pow(s.radius, 3) * std::cos(phi) * s.width;
    }
    m.rotor.flapping = FlappingModel::gimbal;
    m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(kOmega);
    const double zeta_strip = c / (2 * ib * kOmega);
    const double gamma = kRho * 2 * kPi * kChord * std::pow(kR, 4) / ib;
    const double zeta_223 = rotor::flap_damping_coefficient(gamma, U, kOmega, kR);
    RunOptions opt;
    opt.end_time = 0.8;
    opt.sample_rate = 500.0;
    opt.relative_tolerance = 1e-8;
    opt.absolute_tolerance = 1e-11;
    opt.initial_state = {{"a_prime_rate", 0.02}};
    const auto r = simulate(m, opt);
    ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
    const double sigma = decay_rate(r.time, channel(r, "a_prime").values);
    const double zeta = sigma / kOmega;  // sigma = zeta * omega_n, omega_n = Omega (no hub spring)
    // Against the strip-theory sum: the perturbation of the dynamic pressure (second order at alpha = 0),
    // the amplitude 7e-4 rad and the peak fit (parabola through samples at 500 Hz, 3-4 peaks) leave < 0.5 %.
    constexpr double kStripTheory = 5e-3;
    EXPECT_LT(std::abs(zeta / zeta_strip - 1.0), kStripTheory) << "mu " << mu << ": " << zeta << " vs " << zeta_strip;
    std::printf("flap damping mu %.1f: simulated %.5f, strip theory %.5f, eq. 223 %.5f (residual %+.1f %%)\n", mu, zeta,
                zeta_strip, zeta_223, 100 * (zeta / zeta_223 - 1));
    // Eq. 223 takes phi at the tip (eq. 224 as printed) and the blade from the shaft: it errs low by the
    // r^3-weighted mean of cos(phi) against cos(phi_tip) (larger at high mu) and high by the root cut-out
    // (1 - (0.3/3)^4 = 0.9999, negligible). Measured -3.7 / -10.2 / -15.0 % at mu 0.3 / 0.7 / 1.2; bound 20 %.
    constexpr double kEq223Approximation = 0.2;
    EXPECT_LT(std::abs(zeta / zeta_223 - 1.0), kEq223Approximation) << "mu " << mu;
  }
}

TEST(FeatherStopSimAero, FreeRotorWithCollectiveHeldSettlesNearTheEq134WindmillingSpeed) {
  // Untwisted blade, collective held: the free rotor (no engine, shaft inertia small) speeds up or slows
  // down until the aerodynamic torque vanishes. Eq. 134 puts alpha = 0 at 0.73 R: Omega_134 = U / (0.73 R
  // tan theta_c). With drag the zero-torque speed is a little lower; the 73 % station stands for the
  // torque-weighted radius of the untwisted blade.
  const double U = 40.0, theta_c = std::atan(U / (0.73 * kR * kOmega));
  FeatherStopModel m = windmill(U, 0.008, 0.3, 0.05);  // wide, light blades: settles in ~1 s
  m.rotor.speed.mode = RotorSpeedMode::free;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(0.8 * kOmega);  // start 20 % slow
  m.rotor.speed.drive.shaft_inertia = 0.1;
  m.rotor.controls.collective = rotor::CollectiveSchedule::constant(theta_c);
  RunOptions opt;
  opt.end_time = 3.0;
  opt.sample_rate = 50.0;
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const auto& om = channel(r, "rotor_speed").values;
  const double omega_134 = U / (0.73 * kR * std::tan(theta_c - 0.0));
  // Settled: the last second changes the speed by < 1e-4.
  EXPECT_LT(std::abs(om.back() - om[om.size() - 51]) / om.back(), 1e-4);
  std::printf("windmilling speed: simulated %.4f rad/s, eq. 134 %.4f rad/s (residual %+.2f %%)\n", om.back(),
              omega_134, 100 * (om.back() / omega_134 - 1));
  // The 0.73 R station is the report's approximation of the zero-torque radius; for this untwisted blade
  // with c_d0 = 0.008 the measured residual is -0.8 %. Bound 2 %.
  constexpr double kEq134Approximation = 0.02;
  EXPECT_LT(std::abs(om.back() / omega_134 - 1.0), kEq134Approximation);
  // The aerodynamic torque at the end is zero to the settling residual.
  EXPECT_LT(std::abs(channel(r, "rotor_torque").values.back()), 1e-3 * std::abs(channel(r, "rotor_thrust").values.back()) * kR);
}

TEST(FeatherStopSimAero, WindmillingTrimSolvesTheCollectiveForZeroTorque) {
  // Trim at the prescribed speed with the collective free: the aerodynamic torque vanishes, and the
  // collective lies within the eq. 134 residual of the previous test.
  const double U = 40.0;
  FeatherStopModel m = windmill(U, 0.008);
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(kOmega);
  m.rotor.controls.collective = rotor::CollectiveSchedule::constant(rotor::windmilling_collective(U, kR, kOmega, 0.0, 0.0));
  RunOptions opt;
  opt.initial = InitialCondition::trimmed;
  opt.trim.windmilling = true;
  opt.end_time = 0.02;
  opt.sample_rate = 100.0;
  const long before = FeatherStopDynamics::built_count();
  const auto r = simulate(m, opt);
  // One system per run: the trim (its collective offset a workspace parameter), the start and the run on it.
  EXPECT_EQ(FeatherStopDynamics::built_count() - before, 1);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const double theta_134 = rotor::windmilling_collective(U, kR, kOmega, 0.0, 0.0);
  std::printf("windmilling collective: trim %.5f rad, eq. 134 %.5f rad\n", r.trim_collective, theta_134);
  EXPECT_LT(std::abs(channel(r, "rotor_torque").values.front()), 1e-6 * std::abs(channel(r, "rotor_thrust").values.front()) * kR + 1e-9);
  EXPECT_LT(std::abs(r.trim_collective - theta_134), 0.05 * theta_134);
  // A collective schedule (flat to 5 ms, then 0.5 rad/s): the trim at t = 0 is the same arithmetic (equal to the last
  // bit), and the offset moves the whole schedule, schedule(t) + offset at every sample, across its corner too.
  {
    FeatherStopModel ms = m;
    const double th = m.rotor.controls.collective.value(0.0);
    ms.rotor.controls.collective = rotor::CollectiveSchedule({0.0, 0.005, 0.02}, {th, th, th + 0.0075});
    const auto rs = simulate(ms, opt);
    ASSERT_EQ(rs.summary.status, ff::Status::ok) << rs.summary.message;
    EXPECT_EQ(rs.trim_collective, r.trim_collective);
    const auto& c = channel(rs, "collective").values;
    for (std::size_t k = 0; k < rs.time.size(); ++k)  // 1e-12 rad: the sum's rounding
      EXPECT_NEAR(c[k], ms.rotor.controls.collective.value(rs.time[k]) + (r.trim_collective - th), 1e-12) << rs.time[k];
  }
  // The same with the rotor speed free (the psi equation is the zero-torque residual): the trimmed rotor
  // keeps its speed, and the collective is the same.
  m.rotor.speed.mode = RotorSpeedMode::free;
  m.rotor.speed.drive.shaft_inertia = 0.5;
  opt.end_time = 0.2;
  const auto rf = simulate(m, opt);
  ASSERT_EQ(rf.summary.status, ff::Status::ok) << rf.summary.message;
  EXPECT_NEAR(rf.trim_collective, r.trim_collective, 1e-7);
  const auto& om = channel(rf, "rotor_speed").values;
  for (double w : om) EXPECT_NEAR(w, kOmega, 1e-6 * kOmega);
}

TEST(FeatherStopSimAero, TrimmedInducedVelocitySatisfiesAxialMomentumTheory) {
  // A powered rotor (collective above windmilling) at a prescribed speed with momentum inflow: the trim
  // sets nu so that T = 2 rho A |V + nu| nu (axial momentum theory, V = U along the shaft).
  const double U = 20.0;
  FeatherStopModel m = windmill(U, 0.008, 0.2, 0.5);
  m.rotor.inflow = InflowModel::momentum;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(kOmega);
  m.rotor.controls.collective = rotor::CollectiveSchedule::constant(0.45);
  RunOptions opt;
  opt.initial = InitialCondition::trimmed;
  opt.end_time = 0.05;
  opt.sample_rate = 100.0;
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  const double nu = channel(r, "induced_velocity").values.front();
  const double T = channel(r, "rotor_thrust").values.front();
  const double A = kPi * kR * kR;
  EXPECT_GT(T, 0.0);
  constexpr double kTrimTolerance = 1e-6;  // Newton residual 1e-8 of the force scale
  EXPECT_NEAR(T, 2.0 * kRho * A * std::abs(U + nu) * nu, kTrimTolerance * T);
  EXPECT_NEAR(channel(r, "induced_velocity").values.back(), nu, 1e-6 * std::abs(nu));
  std::printf("trimmed inflow: T = %.2f N, nu = %.4f m/s\n", T, nu);
}

TEST(FeatherStopSimAero, HubLoadsOfARotorInFrontOfAWingHoldOnlyBladePassageHarmonics) {
  // Rigid rotor turning at constant speed ahead of a wing (interference eqs. 108-133 on): N identical,
  // equally spaced blades make every hub load periodic with 1/N of a revolution, so only harmonics
  // k N / rev appear (exactly, by symmetry); the wing's upwash makes them nonzero.
  FeatherStopModel m = windmill(60.0, 0.008, 0.2, 0.5);
  m.rotor.mast_length = 1.5;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(kOmega);
  m.rotor.controls.collective = rotor::CollectiveSchedule::constant(0.6);
  m.interference.enabled = true;
  m.interference.section = {1.0, 0.15};
  m.interference.placement.le_to_conversion_axis = 0.5;
  m.interference.placement.angle_of_attack = 0.05;
  m.flight.wing_angle_of_attack = 0.05;
  const int per_rev = 96;  // a multiple of N: aliases of the k N harmonics stay on multiples of N
  RunOptions opt;
  opt.sample_rate = per_rev * kOmega / (2 * kPi);
  opt.end_time = 1.0 * 2 * kPi / kOmega + 0.5 / opt.sample_rate;
  const auto r = simulate(m, opt);
  ASSERT_EQ(r.summary.status, ff::Status::ok) << r.summary.message;
  for (const char* name : {"hub_force_X", "hub_force_Z", "hub_moment_X"}) {
    const auto& v = channel(r, name).values;
    ASSERT_GE(v.size(), static_cast<std::size_t>(per_rev));
    std::vector<double> mag(13, 0.0);
    for (int k = 1; k <= 12; ++k) {
      double c = 0, s = 0;
      for (int i = 0; i < per_rev; ++i) {
        c += v[static_cast<std::size_t>(i)] * std::cos(2 * kPi * k * i / per_rev);
        s += v[static_cast<std::size_t>(i)] * std::sin(2 * kPi * k * i / per_rev);
      }
      mag[static_cast<std::size_t>(k)] = 2.0 * std::hypot(c, s) / per_rev;
    }
    const double h3 = mag[3];
    EXPECT_GT(h3, 0.0) << name;
    // Round-off of sums of O(1e3 N) loads.
    constexpr double kSymmetry = 1e-9;
    for (int k = 1; k <= 12; ++k)
      if (k % 3 != 0) {
        EXPECT_LT(mag[static_cast<std::size_t>(k)], kSymmetry * 1e3 + kSymmetry * h3) << name << " harmonic " << k;
      }
    std::printf("%s: 3P %.4g, 6P %.4g, 9P %.4g (1P %.2g)\n", name, mag[3], mag[6], mag[9], mag[1]);
    // The harmonic analysis (least squares over the same revolution, last sample excluded) is this DFT.
    const auto h = harmonic_analysis(r, 3, {0.0, (per_rev - 1) / opt.sample_rate});
    ASSERT_TRUE(h.done) << h.note;
    for (const auto& c : h.channels)
      if (c.name == name) {
        EXPECT_NEAR(c.amplitude[0], mag[1], 1e-9 * h3) << name << " 1P";
        EXPECT_NEAR(c.amplitude[1], mag[3], 1e-9 * h3) << name << " 3P";
        EXPECT_NEAR(c.amplitude[2], mag[6], 1e-9 * h3) << name << " 6P";
      }
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
