// Proprotor stability: gimballed rotor on a rigid support against the closed forms (hub spring, delta-3,
// strip damping, eq. 223 family), multiblade against Floquet, time invariance of the multiblade system,
// the gyroscopic whirl frequencies of a rigid propeller on pitch and yaw springs (Houbolt & Reed) in
// vacuum, the strip derivatives of a windmilling propeller and its whirl-flutter boundary (derivative
// aerodynamics and blade strips) against the strip-theory and Houbolt & Reed closed forms, derivative rotor
// aerodynamics against the strips, the two-bladed propeller by Floquet against its rotating-frame closed
// form, mode tracking through a crossing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "analysis/stability/linear_system.hpp"
#include "analysis/stability/modes.hpp"
#include "analysis/stability/rotor_derivatives.hpp"
#include "analysis/stability/stability_analysis.hpp"
#include "analysis/stability/stability_case.hpp"
#include "stability_test_models.hpp"
#include "core/eigen_solvers.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::stability;
using ff::stability_test::RotorSpec;

namespace {

using cd = std::complex<double>;

// The fixed-frame eigenvalue closest to s among the modes.
const Mode& nearest(const std::vector<Mode>& modes, cd s) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < modes.size(); ++i)
    if (std::abs(modes[i].eigenvalue - s) < std::abs(modes[best].eigenvalue - s)) best = i;
  return modes[best];
}

StabilityOptions options_for(double omega, double U) {
  StabilityOptions o;
  o.rotor_speeds = {omega};
  o.airspeeds = {U};
  o.trim.windmilling = false;
  return o;
}

}  // namespace

TEST(Stability, GimbalOnRigidSupportMatchesTheClosedFormWithHubSpringAndDelta3) {
  // Windmilling blades with the ideal twist (alpha = 0 at every strip, no drag): per blade, a flap rate
  // changes the normal force by -1/2 rho c a (Omega r) cos(phi) r beta_dot dr and a pitch change by
  // 1/2 rho c a V^2 cos(phi) dr; delta-3 makes the pitch -beta tan(delta3). The tilt a' carries N/2 times
  // each blade's inertia, damping and aerodynamic spring, so in the rotating frame
  //   N/2 [I_b (s^2 + Omega^2) + c s + k_d3] + K = 0,  c = sum 1/2 rho c a Omega r^3 cos(phi) dr,
  //   k_d3 = tan(delta3) sum 1/2 rho c a V^2 cos(phi) r dr,
  // and the fixed-frame tip-path-plane roots are s +- i Omega (the eq. 223 family: zeta = c / (2 I_b nu)).
  const RotorSpec spec;
  const double omega = 30.0, U = 0.7 * omega * spec.radius;
  for (double delta3_deg : {0.0, -20.0, 30.0}) {
    auto m = stability_test::strip_rotor(spec, U, omega);
    m.rotor.flapping = featherstop::FlappingModel::gimbal;
    const double K = 3000.0;
    m.rotor.gimbal.restraint = rotor::HubRestraint(K, K);
    m.rotor.controls.delta3 = delta3_deg * kDegToRad;
    double ib = 0, c = 0, kd = 0;
    for (const auto& s : m.rotor.stations) {
      const double phi = std::atan2(U, omega * s.radius), V2 = U * U + omega * omega * s.radius * s.radius;
      ib += s.mass * s.radius * s.radius;
      c += 0.5 * spec.density * s.chord * 2 * kPi * omega * std::pow(s.radius, 3) * std::cos(phi) * s.width;
      kd += 0.5 * spec.density * s.chord * 2 * kPi * V2 * std::cos(phi) * s.radius * s.width;
    }
    kd *= std::tan(m.rotor.controls.delta3);
    const double nb2 = 0.5 * spec.blades;
    // nb2 ib s^2 + nb2 c s + nb2 (ib Omega^2 + kd) + K = 0
    const double a2 = nb2 * ib, a1 = nb2 * c, a0 = nb2 * (ib * omega * omega + kd) + K;
    const cd s_rot = (-a1 + std::sqrt(cd(a1 * a1 - 4 * a2 * a0))) / (2 * a2);
    const cd I(0, 1);
    auto o = options_for(omega, U);
    o.method = Method::multiblade;
    const PointResult mbc = analyse_point(m, omega, U, o);
    o.method = Method::floquet;
    const PointResult flq = analyse_point(m, omega, U, o);
    ASSERT_EQ(mbc.modes.size(), 2u);
    ASSERT_EQ(flq.modes.size(), 2u);
    // Time invariance: the multiblade matrix of the isotropic rotor in axial flow does not depend on psi
    // (exact Jacobians: round-off, ~1e-14; bound 1e-8).
    EXPECT_LT(mbc.periodic_residual, 1e-8);
    for (cd sf : {s_rot + I * omega, s_rot - I * omega}) {
      const cd target = sf.imag() < 0 ? std::conj(sf) : sf;
      const Mode& a = nearest(mbc.modes, target);
      const Mode& b = nearest(flq.modes, target);
      // Closed form against the linearisation: measured 1.6e-7 .. 3.0e-7 of |s| (the decay rate differs by
      // 2.4e-7 relative, the frequency by 2e-8 of |s|); bound 1e-6.
      EXPECT_LT(std::abs(a.eigenvalue - target) / std::abs(target), 1e-6) << delta3_deg << " deg: " << a.eigenvalue << " vs " << target;
      // Multiblade against Floquet (Magnus steps are exact for the constant rotating-frame matrix).
      EXPECT_LT(std::abs(a.eigenvalue - b.eigenvalue) / std::abs(a.eigenvalue), 1e-8) << a.eigenvalue << " vs " << b.eigenvalue;
      EXPECT_EQ(a.dominant.substr(0, 4), "beta");
    }
    // Progressive / regressive: the higher fixed-frame root whirls with the rotor.
    EXPECT_EQ(mbc.modes.back().whirl, "progressive");
    EXPECT_EQ(mbc.modes.front().whirl, "regressive");
    std::printf("gimbal delta3 %+.0f deg: nu %.4f rad/s (closed form %.4f), zeta_rot %.5f, eq. 223 form c/(2 I nu) %.5f\n",
                delta3_deg, nearest(mbc.modes, s_rot + I * omega).frequency - omega, s_rot.imag(),
                -s_rot.real() / std::abs(s_rot), c / (2 * ib * std::abs(s_rot)));
  }
}

TEST(Stability, WindmillingTrimOfTheIdealTwistFindsZeroCollective) {
  // With alpha = 0 at every strip and no drag the rotor torque is zero at zero collective; the secant on
  // the holding torque must find it (the first guess is the 3/4-radius zero-alpha pitch, not zero).
  const RotorSpec spec;
  const double omega = 30.0, U = 0.7 * omega * spec.radius;
  auto m = stability_test::strip_rotor(spec, U, omega);
  m.rotor.flapping = featherstop::FlappingModel::gimbal;
  TrimSettings t;
  t.windmilling = true;
  const auto eq = trim_equilibrium(operating_model(m, omega, U), t);
  EXPECT_LT(std::abs(eq.collective), 1e-9);
  EXPECT_LT(std::abs(eq.torque), 1e-6);
}

TEST(Stability, RigidPropellerOnPitchAndYawSpringsHasTheGyroscopicWhirlFrequencies) {
  // Houbolt & Reed (NASA TR R-106) / Reed & Bland (NASA TN D-659), in vacuum: a rigid propeller of polar
  // inertia I_x on a pylon pivoted a behind the hub, pitch and yaw stiffness K, pylon inertia I_p:
  //   I_y theta_ddot + I_x Omega psi_dot + K theta = 0,  I_y psi_ddot - I_x Omega theta_dot + K psi = 0,
  // I_y = I_p + m_rotor a^2 + I_x / 2 (N >= 3: the diametral inertia of the disk). Whirl frequencies
  //   omega = sqrt(K / I_y + (I_x Omega / 2 I_y)^2) -+ I_x Omega / (2 I_y)  (backward, forward).
  RotorSpec spec;
  spec.density = 0.0;
  for (int blades : {3, 4}) {
    spec.blades = blades;
    for (double omega : {0.0, 20.0, 60.0}) {
      auto m = stability_test::strip_rotor(spec, 0.0, omega);
      m.flight.density = 0.0;
      const double ip = 40.0, wp = 12.0, a = 0.8;
      stability_test::pivoted_pylon(m, ip, wp, wp, a);
      const auto in = stability_test::pylon_inertia(m, ip, a);
      const double ix = in.polar, iy = in.pitch, k = ip * wp * wp;
      const double g = ix * omega / (2 * iy), w0 = std::sqrt(k / iy + g * g);
      const auto p = analyse_point(m, omega, 0.0, options_for(omega, 0.0));
      ASSERT_EQ(p.modes.size(), 2u);
      // exact Jacobian: round-off; bound 1e-7
      EXPECT_NEAR(p.modes[0].frequency / (w0 - g), 1.0, 1e-7) << blades << " blades, " << omega << " rad/s";
      EXPECT_NEAR(p.modes[1].frequency / (w0 + g), 1.0, 1e-7) << blades << " blades, " << omega << " rad/s";
      EXPECT_LT(std::abs(p.modes[0].damping_ratio), 1e-7);
    }
  }
}

TEST(Stability, DerivativeRotorAerodynamicsReproduceTheStripEigenvalues) {
  // The rotor derivatives taken from the strips (generalized pylon forces per unit pitch, yaw and their
  // rates) put back as "derivative" aerodynamics on the rotor without strips give the same eigenvalues at
  // the point they were taken (an identity of the linearisation: round-off; bound 1e-6).
  RotorSpec spec;
  spec.chord = 0.12;
  const double omega = 40.0, U = 60.0;
  auto m = stability_test::strip_rotor(spec, U, omega);
  stability_test::pivoted_pylon(m, 40.0, 12.0, 12.0, 0.8, 0.01);
  TrimSettings t;
  t.windmilling = true;
  const RotorDerivatives d = rotor_derivatives(m, omega, U, t);
  ASSERT_EQ(d.stiffness.rows(), 2);
  auto o = options_for(omega, U);
  o.trim.windmilling = true;
  const auto strips = analyse_point(m, omega, U, o);
  auto bare = m;
  bare.rotor.airfoils = nullptr;
  o.derivative_aero.enabled = true;
  o.derivative_aero.stiffness = d.stiffness;
  o.derivative_aero.damping = d.damping;
  const auto deriv = analyse_point(bare, omega, U, o);
  ASSERT_EQ(strips.modes.size(), deriv.modes.size());
  for (std::size_t i = 0; i < strips.modes.size(); ++i)
    EXPECT_LT(std::abs(strips.modes[i].eigenvalue - deriv.modes[i].eigenvalue) / std::abs(strips.modes[i].eigenvalue), 1e-6);
  // The derivatives are those of a windmilling propeller: aerodynamic pitch damping (C_11 > 0) and the
  // cross-stiffness of the in-plane force (K_12 = -K_21 in an isotropic rotor).
  EXPECT_GT(d.damping(0, 0), 0.0);
  EXPECT_NEAR(d.damping(0, 0), d.damping(1, 1), 1e-6 * std::abs(d.damping(0, 0)));
  EXPECT_NEAR(d.stiffness(0, 1), -d.stiffness(1, 0), 1e-6 * std::abs(d.stiffness(0, 1)) + 1e-9);
}

TEST(Stability, ASweepBuildsOneSystemAndEachPointIsTheSystemBuiltForIt) {
  // One const system per sweep plus a reusable workspace: a sweep of 2 rotor speeds x 3 airspeeds with the
  // windmilling trim, the rotor derivatives (with and without the blade strips) and the boundary search builds
  // one FeatherStopDynamics (its construction counter). An operating point is a parameter of the workspace,
  // so its linearisation must be the Jacobian of a system built from that point's own model (operating_model
  // at the rotor speed and airspeed, the trimmed collective) to the last bit: the same arithmetic, no tolerance.
  RotorSpec spec;
  spec.chord = 0.12;
  auto m = stability_test::strip_rotor(spec, 60.0, 40.0);
  stability_test::pivoted_pylon(m, 40.0, 12.0, 12.0, 0.8, 0.01);
  StabilityOptions o;
  o.rotor_speeds = {36.0, 40.0};
  o.airspeeds = {50.0, 60.0, 70.0};
  o.trim.windmilling = true;
  o.rotor_derivatives = true;
  const long before = featherstop::FeatherStopDynamics::built_count();
  const StabilityResult r = stability::run(m, o);
  EXPECT_EQ(featherstop::FeatherStopDynamics::built_count() - before, 1);
  ASSERT_EQ(r.sweeps.size(), 2u);
  for (const auto& sw : r.sweeps)
    for (const auto& p : sw.points) EXPECT_TRUE(p.ok()) << p.summary.message;

  OperatingSystem system(m, 36.0, 50.0);  // built at another point than the one analysed
  const double omega = 40.0, U = 70.0, t = 0.3;  // t > 0: the azimuth Omega t enters
  const Equilibrium eq = trim_equilibrium(system, omega, U, o.trim);
  const LinearModel lm(system, eq);
  featherstop::FeatherStopModel own = operating_model(m, omega, U);
  own.rotor.controls.collective = rotor::CollectiveSchedule::constant(eq.collective);
  const featherstop::FeatherStopDynamics rebuilt(own);
  const Eigen::MatrixXd a = lm.A(t), a_rebuilt = state_jacobian(rebuilt, lm.selection(), t, eq.x, eq.gimbal_locked);
  ASSERT_EQ(a.rows(), a_rebuilt.rows());
  EXPECT_TRUE(a == a_rebuilt) << "largest difference " << (a - a_rebuilt).cwiseAbs().maxCoeff();
  const Eigen::MatrixXd mass = lm.dynamics().mass_matrix(t, eq.x, lm.workspace()), mass_rebuilt = rebuilt.mass_matrix(t, eq.x);
  EXPECT_TRUE(mass == mass_rebuilt) << "largest difference " << (mass - mass_rebuilt).cwiseAbs().maxCoeff();
  EXPECT_EQ(lm.dynamics().rotor_motion(t, eq.x, lm.workspace()).psi, rebuilt.rotor_motion(t, eq.x).psi);
}

namespace {

// Strip-theory derivatives of a rigid windmilling propeller in axial flow whose twist gives alpha = 0 at
// every strip (no steady airload, c_l = 2 pi alpha, no drag), on pylon pitch theta and yaw zeta about a
// pivot the mast length a behind the hub (docs/THEORY.md, Rotor aerodynamic derivatives). A pylon rotation
// tilts the free stream into the disc (dU_T = U (theta cos psi + zeta sin psi)), moves the hub
// (dU_T = -a (theta' cos psi + zeta' sin psi)) and swings the blade element through the air
// (dU_P = r (theta' sin psi - zeta' cos psi)); dL = -1/2 rho c a_0 (U_T dU_P - U_P dU_T) acts along
// (cos phi, -sin phi) in (axial, tangential). Summed over N >= 3 blades, with Q = -(K q + C q_dot):
//   K_11 = K_22 = -N/2 sum 1/2 rho c a_0 a U^3 / V dr   (the in-plane force ahead of the pivot),
//   K_12 = -K_21 = -N/2 sum 1/2 rho c a_0 U^2 Omega r^2 / V dr   (the disc's cross moment),
//   C_11 = C_22 = N/2 sum 1/2 rho c a_0 (U^2 a^2 + Omega^2 r^4) / V dr,  C_12 = C_21 = 0.
struct ClosedFormDerivatives {
  double direct = 0, cross = 0, damping = 0;  // K_11, K_12, C_11
};
ClosedFormDerivatives propeller_derivatives(const featherstop::FeatherStopModel& m, double omega, double U) {
  ClosedFormDerivatives d;
  const double a = m.rotor.mast_length, rho = m.flight.density, n2 = 0.5 * m.rotor.blade_count;
  for (const auto& s : m.rotor.stations) {
    const double r = s.radius, V = std::hypot(U, omega * r), f = 0.5 * rho * s.chord * 2 * kPi * s.width / V;
    d.direct -= n2 * f * a * U * U * U;
    d.cross -= n2 * f * U * U * omega * r * r;
    d.damping += n2 * f * (U * U * a * a + omega * omega * std::pow(r, 4));
  }
  return d;
}

}  // namespace

TEST(Stability, StripDerivativesOfTheIdealTwistPropellerMatchTheClosedForm) {
  // The program's rotor derivatives (trimmed linearisation with minus without the rotor's airloads) against
  // the strip-theory closed form above, at the ideal-twist point (windmilling collective 0), for a pivot
  // ahead of and behind the hub. Exact Jacobians of the same strips: round-off (measured 3e-13); bound 1e-10
  // of the largest.
  RotorSpec spec;
  spec.chord = 0.12;
  const double omega = 40.0, U = 60.0;
  for (double mast : {0.8, -0.5}) {
    auto m = stability_test::strip_rotor(spec, U, omega);
    // Mach 1e-11: the thin-airfoil table's slope (interpolated between Mach 0 and 0.05) is 2 pi to 1e-13.
    m.flight.speed_of_sound = 1e13;
    stability_test::pivoted_pylon(m, 40.0, 12.0, 12.0, mast);
    TrimSettings t;
    t.windmilling = true;
    const RotorDerivatives d = rotor_derivatives(m, omega, U, t);
    const ClosedFormDerivatives cf = propeller_derivatives(m, omega, U);
    const double scale = std::max({std::abs(cf.direct), std::abs(cf.cross), std::abs(cf.damping)});
    EXPECT_NEAR(d.stiffness(0, 0), cf.direct, 1e-10 * scale) << mast;
    EXPECT_NEAR(d.stiffness(1, 1), cf.direct, 1e-10 * scale) << mast;
    EXPECT_NEAR(d.stiffness(0, 1), cf.cross, 1e-10 * scale) << mast;
    EXPECT_NEAR(d.stiffness(1, 0), -cf.cross, 1e-10 * scale) << mast;
    EXPECT_NEAR(d.damping(0, 0), cf.damping, 1e-10 * scale) << mast;
    EXPECT_NEAR(d.damping(1, 1), cf.damping, 1e-10 * scale) << mast;
    EXPECT_NEAR(d.damping(0, 1), 0.0, 1e-10 * scale) << mast;
    EXPECT_NEAR(d.damping(1, 0), 0.0, 1e-10 * scale) << mast;
    std::printf("mast %+.1f m: K11 %.6g N m (closed form %+.1e relative), K12 %.6g (%+.1e), C11 %.6g N m s (%+.1e), C12 %.1e\n",
                mast, d.stiffness(0, 0), d.stiffness(0, 0) / cf.direct - 1, d.stiffness(0, 1), d.stiffness(0, 1) / cf.cross - 1,
                d.damping(0, 0), d.damping(0, 0) / cf.damping - 1, d.damping(0, 1));
  }
}

TEST(Stability, WhirlFlutterBoundaryWithDerivativeAerodynamicsIsTheHouboltReedRoot) {
  // Rigid propeller on pitch and yaw springs with the quasi-steady derivative law of a stability case
  // (K = q K_hat, C = (q / U) C_hat): the located boundary against the root in U of the Houbolt & Reed
  // neutral condition (whirl_margin), solved here by bisection to 1e-12. The flutter mode is the backward
  // whirl (Reed & Bland: the precession instability is a backward whirl). With 2 % structural damping and
  // without; the mode's frequency at the boundary is |omega_b|.
  RotorSpec spec;
  spec.chord = 0.12;
  const double omega = 40.0, U0 = 60.0, ip = 40.0, wp = 12.0, mast = 0.8;
  auto m = stability_test::strip_rotor(spec, U0, omega);
  const ClosedFormDerivatives cf = propeller_derivatives(m, omega, U0);
  const double q0 = 0.5 * spec.density * U0 * U0;
  Eigen::Matrix2d k_hat, c_hat;
  k_hat << cf.direct / q0, cf.cross / q0, -cf.cross / q0, cf.direct / q0;
  c_hat = Eigen::Matrix2d::Identity() * (cf.damping * U0 / q0);
  m.rotor.airfoils = nullptr;  // the derivatives are the rotor's aerodynamics
  for (double zeta : {0.0, 0.02}) {
    stability_test::pivoted_pylon(m, ip, wp, wp, mast, zeta);
    const auto in = stability_test::pylon_inertia(m, ip, mast);
    const double G = in.polar * omega, cs = 2 * zeta * wp * ip;
    const auto margin = [&](double U) {
      const double q = 0.5 * spec.density * U * U;
      return stability_test::whirl_margin(in.pitch, G, ip * wp * wp + q * k_hat(0, 0), cs + q / U * c_hat(0, 0),
                                          q * k_hat(0, 1));
    };
    double lo = 1.0, hi = 400.0;
    ASSERT_GT(margin(lo).margin, 0.0);
    ASSERT_LT(margin(hi).margin, 0.0);
    while (hi - lo > 1e-12 * hi) (margin(0.5 * (lo + hi)).margin > 0 ? lo : hi) = 0.5 * (lo + hi);
    const double u_cf = 0.5 * (lo + hi), w_cf = margin(u_cf).backward_whirl;
    StabilityOptions o;
    o.rotor_speeds = {omega};
    for (int j = 0; j < 12; ++j) o.airspeeds.push_back(0.35 * u_cf + 0.11 * j * u_cf);
    o.trim.windmilling = false;
    o.boundary_tolerance = 1e-7 * u_cf;
    o.derivative_law = quasi_steady_derivative_law(k_hat, c_hat, spec.density);
    const StabilityResult r = stability::run(m, o);
    ASSERT_EQ(r.sweeps.size(), 1u);
    const Boundary& b = r.sweeps[0].boundary;
    ASSERT_EQ(b.kind, "flutter") << zeta;
    // The final bracket is 1e-7 of the speed (its interpolation in damping lands within 1e-12; measured
    // 1e-13): bound 1e-7.
    EXPECT_NEAR(b.airspeed / u_cf, 1.0, 1e-7) << zeta;
    EXPECT_NEAR(b.frequency / w_cf, 1.0, 1e-7) << zeta;
    // The other whirl (forward, higher) stays stable: the critical frequency is the lower one.
    std::printf("zeta %.2f: boundary %.6f m/s (Houbolt-Reed root %+.1e relative), %.6f rad/s (backward whirl %+.1e)\n",
                zeta, b.airspeed, b.airspeed / u_cf - 1, b.frequency, b.frequency / w_cf - 1);
  }
}

TEST(Stability, WhirlFlutterBoundaryWithBladeStripsIsWhereTheClosedFormPutsIt) {
  // The pylon stiffness is chosen so that the closed-form strip derivatives (at the ideal-twist airspeed
  // U0, where the windmilling collective is zero and the derivatives are exact) make the Houbolt & Reed
  // system neutral at U0: K_s = I omega_b^2 + G omega_b - K_11 with omega_b = |K_12| / C_11 (no structural
  // damping). The stability analysis with blade strips, windmilling trim at every airspeed, must then put
  // the boundary at U0 in the backward whirl: an independent prediction of a strip-theory whirl-flutter
  // speed. Bound 1e-7 of U0, the final bracket (measured 1e-14; trim and derivatives exact to round-off).
  RotorSpec spec;
  spec.chord = 0.12;
  const double omega = 40.0, U0 = 60.0, ip = 40.0, mast = 0.8;
  auto m = stability_test::strip_rotor(spec, U0, omega);
  m.flight.speed_of_sound = 1e13;  // the table's lift slope 2 pi to 1e-13 (as above)
  stability_test::pivoted_pylon(m, ip, 1.0, 1.0, mast);
  const ClosedFormDerivatives cf = propeller_derivatives(m, omega, U0);
  const auto in = stability_test::pylon_inertia(m, ip, mast);
  const double G = in.polar * omega, wb = std::abs(cf.cross) / cf.damping;
  const double ks = in.pitch * wb * wb + G * wb - cf.direct, wp = std::sqrt(ks / ip);
  ASSERT_GT(ks, 0.0);
  stability_test::pivoted_pylon(m, ip, wp, wp, mast);
  EXPECT_NEAR(stability_test::whirl_margin(in.pitch, G, ks + cf.direct, cf.damping, cf.cross).margin, 0.0,
              1e-9 * std::abs(cf.cross));
  StabilityOptions o;
  o.rotor_speeds = {omega};
  for (int j = 0; j < 9; ++j) o.airspeeds.push_back(U0 * (0.53 + 0.13 * j));
  o.trim.windmilling = true;
  o.boundary_tolerance = 1e-7 * U0;
  const StabilityResult r = stability::run(m, o);
  ASSERT_EQ(r.sweeps.size(), 1u);
  const Boundary& b = r.sweeps[0].boundary;
  ASSERT_EQ(b.kind, "flutter");
  EXPECT_NEAR(b.airspeed / U0, 1.0, 1e-7);
  EXPECT_NEAR(b.frequency / wb, 1.0, 1e-7);
  std::printf("strips: pylon %.4f rad/s uncoupled; boundary %.6f m/s (closed form %.0f: %+.1e), %.6f rad/s (backward whirl %+.1e)\n",
              wp, b.airspeed, U0, b.airspeed / U0 - 1, b.frequency, b.frequency / wb - 1);
}

TEST(Stability, TwoBladedPropellerInVacuumHasTheRotatingFrameRootsByFloquet) {
  // Two blades (point masses on one line, polar inertia J) on the pivoted pylon of isotropic stiffness K,
  // in vacuum: the rotor's diametral inertia (J about e_t, none about the blade line e_r) turns with it, so
  // the fixed-frame coefficients are periodic (2/rev) and the automatic method is Floquet. In the rotating
  // components p = Theta . e_r, s = Theta . e_t the Lagrangian (I_p = pylon + rotor mass a^2)
  //   L = I_p/2 [(p' - Omega s)^2 + (s' + Omega p)^2] + J/2 (s' + Omega p)^2
  //       + J Omega/2 (p' s - s' p - Omega (p^2 + s^2)) - K/2 (p^2 + s^2)
  // has constant coefficients:  I_p p'' - 2 I_p Omega s' + (K - I_p Omega^2) p = 0,
  //   (I_p + J) s'' + 2 I_p Omega p' + (K + (J - I_p) Omega^2) s = 0,
  // so (I_p l^2 + K - I_p Omega^2)((I_p + J) l^2 + K + (J - I_p) Omega^2) + 4 I_p^2 Omega^2 l^2 = 0, and the
  // Floquet exponents are these roots l modulo i Omega. Between Omega^2 = K / I_p and K / (I_p - J) a real
  // root l > 0: the two-bladed rotor's divergence band (an instability the multiblade mean would not show).
  RotorSpec spec;
  spec.density = 0.0;
  spec.blades = 2;
  const double ip = 40.0, wp = 12.0, a = 0.8;
  for (double omega : {8.0, 12.5}) {
    auto m = stability_test::strip_rotor(spec, 0.0, omega);
    m.flight.density = 0.0;
    stability_test::pivoted_pylon(m, ip, wp, wp, a);
    const auto in = stability_test::pylon_inertia(m, ip, a);
    // two blades on one line: J about e_t only, so I_p leaves out the disc's I_x / 2
    const double J = in.polar, I = in.pitch - 0.5 * in.polar, K = ip * wp * wp, W2 = omega * omega;
    // quadratic in x = l^2: A x^2 + B x + C = 0
    const double A = I * (I + J), B = I * (K + (J - I) * W2) + (I + J) * (K - I * W2) + 4 * I * I * W2,
                 C = (K - I * W2) * (K + (J - I) * W2);
    const cd disc = std::sqrt(cd(B * B - 4 * A * C));
    std::vector<cd> roots;
    for (cd x : {(-B + disc) / (2 * A), (-B - disc) / (2 * A)}) {
      roots.push_back(std::sqrt(x));
      roots.push_back(-std::sqrt(x));
    }
    auto o = options_for(omega, 0.0);
    o.floquet_steps = 256;
    const auto p = analyse_point(m, omega, 0.0, o);
    EXPECT_EQ(p.method, "floquet") << omega;
    EXPECT_GT(p.periodic_residual, 1e-3) << omega;  // the coefficients are periodic: 2/rev inertia
    // a rotating-frame real pair (C < 0: the band) is a pair of 1/rev modes in the fixed frame, one growing
    ASSERT_EQ(p.modes.size(), C < 0 ? 3u : 2u) << omega;
    double largest = -1e300, worst = 0;
    for (const auto& md : p.modes) {
      largest = std::max(largest, md.eigenvalue.real());
      // a rotating-frame root with the same decay and the frequency a whole number of Omega away
      double best = 1e300;
      for (cd l : roots) {
        const double k = std::round((md.eigenvalue.imag() - l.imag()) / omega);
        best = std::min(best, std::abs(md.eigenvalue - (l + cd(0, k * omega))) / std::abs(cd(K / I, omega)));
      }
      // 256 fourth-order Magnus steps per revolution: measured below 1e-9; bound 1e-7
      EXPECT_LT(best, 1e-7) << omega << " rad/s: " << md.eigenvalue;
      worst = std::max(worst, best);
    }
    const bool band = W2 > K / I && (J >= I || W2 < K / (I - J));
    EXPECT_EQ(largest > 1e-9, band) << omega << " rad/s, largest real part " << largest;
    std::printf("two blades, %.1f rad/s: K/I_p %.1f 1/s^2, J %.3f kg m^2, largest real part %.6f 1/s (band: %s), "
                "exponents within %.1e of the rotating-frame roots\n", omega, K / I, J, largest, band ? "yes" : "no", worst);
  }
}

TEST(Stability, PeriodicEigenSolutionResolvesMultipliersTheMonodromyProductLoses) {
  // Half-period factors Phi_A = Phi_B = exp(A T/2) of a constant, non-normal A = V D V^-1 (cond(V) = 7.4) with
  // the exponents +3 (unstable), -11 (twice: an eigenspace, as an isotropic rotor's cyclic pair), -20, -6, -2.5
  // and -1 +- 5i 1/s over T = 2.4 s: the multipliers are exactly exp(lambda T). The unstable root makes
  // max|Phi| = 1.5e3 while exp(-11 T) = 3.4e-12 and exp(-20 T) = 1.4e-21 are below 1e3 eps max|Phi| = 3.2e-10.
  const double T = 2.4;
  const std::vector<cd> exact = {3.0, -11.0, -11.0, -20.0, -6.0, -2.5, cd(-1.0, 5.0), cd(-1.0, -5.0)};
  const int m = 8;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(m, m);  // exp(D T/2), D real block-diagonal
  for (int i = 0; i < 6; ++i) E(i, i) = std::exp(exact[static_cast<std::size_t>(i)].real() * T / 2);
  const double g = std::exp(-1.0 * T / 2), w = 5.0 * T / 2;
  E(6, 6) = E(7, 7) = g * std::cos(w);
  E(6, 7) = g * std::sin(w);
  E(7, 6) = -g * std::sin(w);
  Eigen::MatrixXd V = Eigen::MatrixXd::Identity(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      if (i != j) V(i, j) = 0.6 * std::sin(1.0 + 3.0 * i + 7.0 * j);  // fixed, no symmetry
  const Eigen::MatrixXd Phi_half = V * E * V.inverse();
  const PeriodicEigen pe = periodic_eigen(Phi_half, Phi_half);
  ASSERT_EQ(pe.multipliers.size(), m);
  ASSERT_EQ(pe.x.cols(), m);
  // The one-matrix solution it replaces: the eigenvalues of Phi = Phi_B Phi_A.
  ff::RealEigenSolve es(ff::EigenBackend::eigen);
  ASSERT_TRUE(es.compute(Phi_half * Phi_half, false));
  // Each exact exponent against the nearest unclaimed computed one, by log(mu) / T (real part: the decay rate).
  auto errors = [&](const Eigen::VectorXcd& mu) {
    std::vector<double> err;
    std::vector<bool> used(static_cast<std::size_t>(mu.size()), false);
    for (cd l : exact) {
      Eigen::Index best = -1;
      for (Eigen::Index k = 0; k < mu.size(); ++k)
        if (!used[static_cast<std::size_t>(k)] &&
            (best < 0 || std::abs(mu(k) - std::exp(l * T)) < std::abs(mu(best) - std::exp(l * T))))
          best = k;
      used[static_cast<std::size_t>(best)] = true;
      err.push_back(std::abs(std::log(std::abs(mu(best))) / T - l.real()));
    }
    return err;
  };
  const std::vector<double> now = errors(pe.multipliers), old = errors(es.eigenvalues());
  const double eps = std::numeric_limits<double>::epsilon();
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const cd l = exact[i];
    // Resolution: lambda = mu^(1/2) to eps H absolutely (H = max|Phi_half| = 40), so Re(log mu) / T to
    // 2 eps H / (|mu|^(1/2) T): 4.0e-9 1/s at -11, 2.0e-4 at -20. Bound 30 times that (the eigenvalue's condition,
    // <= cond(V), and the round-off of forming V E V^-1), and not below 1e-12 1/s. Measured 5.2e-10 at -11 and
    // 2.5e-5 at -20 (the product's: 7.9e-3 and 2.3e-2 at -11, 6.6 at -20).
    const double resolution = 2 * eps * pe.half_norm / (std::exp(l.real() * T / 2) * T);
    EXPECT_LT(now[i], std::max(30 * resolution, 1e-12)) << l << ": resolution " << resolution;
    std::printf("exponent %+5.1f%+4.1fi: error of the periodic solution %.2e 1/s (resolution %.1e), of the product's "
                "%.2e\n", l.real(), l.imag(), now[i], resolution, old[i]);
  }
  // The case needs it: the product's -11 roots are off by far more than the bound.
  EXPECT_GT(std::max(old[1], old[2]), 100 * 2 * eps * pe.half_norm / (std::exp(-11.0 * T / 2) * T));
  // The eigenvector relations (x of unit norm; Phi_A x = lambda y, Phi_B y = lambda x to the solver's round-off).
  for (int k = 0; k < m; ++k) {
    EXPECT_NEAR(pe.x.col(k).norm(), 1.0, 1e-12);
    const Eigen::VectorXcd xa = Phi_half.cast<cd>() * pe.x.col(k), yb = Phi_half.cast<cd>() * pe.y.col(k);
    EXPECT_LT((xa - pe.roots(k) * pe.y.col(k)).norm(), 1e-12 * pe.half_norm) << k;
    EXPECT_LT((yb - pe.roots(k) * pe.x.col(k)).norm(), 1e-12 * pe.half_norm) << k;
    EXPECT_LT(std::abs(pe.multipliers(k) - pe.roots(k) * pe.roots(k)), 1e-12 * pe.half_norm * std::abs(pe.roots(k))) << k;
  }
}

TEST(Stability, FloquetResolvesAStronglyDampedRootBesideAnUnstableOne) {
  // The gimbal on a rigid support of the first test, no hub spring, at 25 rpm (T = 2.4 s) in dense air (flap
  // damping c = 8 I_b) and with a delta-3 of -45 deg (a negative aerodynamic spring): the rotating-frame roots are
  // real, +3 and -11 1/s, as the D270A's at 25 rpm and 800 kt (docs/THEORY.md, Floquet). exp(-11 T) = 3.4e-12 is
  // below 1e3 eps max|Phi| = 7e-10 (max|Phi| ~ 3.2e3 from exp(3 T)). The rotating-frame matrix is constant, so Magnus
  // steps are exact, the Floquet exponents are the roots +- i Omega, and the multiblade eigenvalues (of the
  // constant fixed-frame matrix, to round-off) are the reference.
  RotorSpec spec;
  const double omega = 2.0 * kPi / 2.4, U = 0.7 * omega * spec.radius;
  auto sums = [&](const featherstop::FeatherStopModel& m, double density) {
    double ib = 0, c = 0, kd = 0;  // kd per unit tan(delta3)
    for (const auto& s : m.rotor.stations) {
      const double phi = std::atan2(U, omega * s.radius), V2 = U * U + omega * omega * s.radius * s.radius;
      ib += s.mass * s.radius * s.radius;
      c += 0.5 * density * s.chord * 2 * kPi * omega * std::pow(s.radius, 3) * std::cos(phi) * s.width;
      kd += 0.5 * density * s.chord * 2 * kPi * V2 * std::cos(phi) * s.radius * s.width;
    }
    return std::array<double, 3>{ib, c, kd};
  };
  const auto unit = sums(stability_test::strip_rotor(spec, U, omega), 1.0);
  spec.density = 8.0 * unit[0] / unit[1];  // c / I_b = 8: the roots' sum -8
  auto m = stability_test::strip_rotor(spec, U, omega);
  m.rotor.flapping = featherstop::FlappingModel::gimbal;
  const auto [ib, c, kd1] = sums(m, spec.density);
  // I_b s^2 + c s + I_b Omega^2 + tan(delta3) kd1 = 0 with the roots' product -33
  m.rotor.controls.delta3 = std::atan(-ib * (omega * omega + 33.0) / kd1);
  const double kd = std::tan(m.rotor.controls.delta3) * kd1;
  const double disc = std::sqrt(c * c - 4 * ib * (ib * omega * omega + kd));
  const double s_up = (-c + disc) / (2 * ib), s_down = (-c - disc) / (2 * ib);
  auto o = options_for(omega, U);
  o.method = Method::multiblade;
  const PointResult mbc = analyse_point(m, omega, U, o);
  o.method = Method::floquet;
  const PointResult flq = analyse_point(m, omega, U, o);
  ASSERT_TRUE(mbc.ok() && flq.ok());
  // Each real multiplier is double (the cyclic pair) and its two Floquet solutions are one fixed-frame mode's
  // conjugate pair (s +- i Omega): listed once, as the multiblade analysis lists it (twice before the partner
  // test in floquet(): 4 modes).
  EXPECT_EQ(flq.modes.size(), mbc.modes.size());
  const cd I(0, 1);
  for (double s : {s_up, s_down}) {
    const cd target = s + I * omega;
    const Mode& a = nearest(mbc.modes, target);
    const Mode& b = nearest(flq.modes, target);
    // closed form against the linearisation as in the first test (bound 1e-6 of |s|)
    EXPECT_LT(std::abs(a.eigenvalue - target) / std::abs(target), 1e-6) << a.eigenvalue << " vs " << target;
    // Floquet against multiblade. The damped root's resolution: lambda = mu^(1/2) = exp(-11 T/2) to eps H
    // (H = max|Phi_half| ~ 86 for a' with the roots +3, -11), its real part to 2 eps H / (|mu|^(1/2) T) = 8.6e-9 1/s
    // (the monodromy product's eps max|Phi| / (|mu| T) = 8.5e-2). Measured 3.8e-9 (the product's eigen-solution:
    // 1.1e-2); bound 1e-7.
    EXPECT_LT(std::abs(a.eigenvalue.real() - b.eigenvalue.real()), 1e-7) << s << ": " << a.eigenvalue << " vs " << b.eigenvalue;
    EXPECT_LT(std::abs(a.eigenvalue.imag() - b.eigenvalue.imag()), 1e-7) << s << ": " << a.eigenvalue << " vs " << b.eigenvalue;
    std::printf("gimbal, rotating-frame root %+.4f 1/s: multiblade %.10f%+.10fi, Floquet %.10f%+.10fi (%zu Floquet modes)\n",
                s, a.eigenvalue.real(), a.eigenvalue.imag(), b.eigenvalue.real(), b.eigenvalue.imag(), flq.modes.size());
  }
}

// Two uncoupled oscillators, 10 + p and 20 - p rad/s (2 % and 4 % damped), whose frequencies cross at p = 5.
CoordinateInfo crossing_coordinates() {
  CoordinateInfo info;
  info.names = {"x1", "x2"};
  info.kinds = {"fixed", "fixed"};
  info.partner = {-1, -1};
  info.weight = Eigen::Vector2d(1.0, 1.0);
  return info;
}
std::vector<Mode> crossing_point(int p, const CoordinateInfo& info) {
  const double w1 = 10.0 + p, w2 = 20.0 - p;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A(0, 2) = A(1, 3) = 1.0;
  A(2, 0) = -w1 * w1;
  A(3, 1) = -w2 * w2;
  A(2, 2) = -0.02 * w1;
  A(3, 3) = -0.04 * w2;
  ff::RealEigenSolve es(ff::EigenBackend::eigen);
  EXPECT_TRUE(es.compute(A, true));
  return modes_from(es.eigenvalues(), es.eigenvectors(), info, 0.0);
}

TEST(Stability, TrackingFollowsEachModeThroughAFrequencyCrossing) {
  // Two uncoupled oscillators whose frequencies cross at p = 5: sorted by frequency they swap order;
  // tracked by eigenvector continuity each keeps its own shape and name.
  const CoordinateInfo info = crossing_coordinates();
  std::vector<std::vector<Mode>> points;
  for (int p = 0; p <= 10; ++p) {
    points.push_back(crossing_point(p, info));
  }
  const auto tracks = track_modes(points);
  ASSERT_EQ(tracks.size(), 2u);
  for (const auto& t : tracks) {
    ASSERT_EQ(std::count(t.index.begin(), t.index.end(), -1), 0);
    const double f0 = points[0][static_cast<std::size_t>(t.index[0])].frequency;
    const double f10 = points[10][static_cast<std::size_t>(t.index[10])].frequency;
    if (t.name == "x1") {
      EXPECT_NEAR(f0, 10.0, 0.01);
      EXPECT_NEAR(f10, 20.0, 0.01);
    } else {
      EXPECT_EQ(t.name, "x2");
      EXPECT_NEAR(f0, 20.0, 0.01);
      EXPECT_NEAR(f10, 10.0, 0.01);
    }
  }
}

TEST(Stability, TrackingContinuesAcrossFailedPoints) {
  // The crossing above with the points p = 4, 5, 6 failed (no modes, as a failed trim leaves them): each
  // track continues from p = 3 to p = 7 across the crossing and keeps its name and curve. Without the
  // failed flags the three empty points are three points the tracks missed: they end and the modes seen
  // again at p = 7 start new tracks (x1 #2, x2 #2), the restart this guards against.
  const CoordinateInfo info = crossing_coordinates();
  std::vector<std::vector<Mode>> points;
  std::vector<bool> failed;
  for (int p = 0; p <= 10; ++p) {
    const bool knocked_out = p >= 4 && p <= 6;
    failed.push_back(knocked_out);
    if (knocked_out) {
      points.emplace_back();
      continue;
    }
    points.push_back(crossing_point(p, info));
  }
  const auto tracks = track_modes(points, {}, failed);
  ASSERT_EQ(tracks.size(), 2u);
  for (const auto& t : tracks) {
    for (int p = 0; p <= 10; ++p) EXPECT_EQ(t.index[static_cast<std::size_t>(p)] < 0, p >= 4 && p <= 6) << t.name << " at " << p;
    const double f3 = points[3][static_cast<std::size_t>(t.index[3])].frequency;
    const double f7 = points[7][static_cast<std::size_t>(t.index[7])].frequency;
    const double f10 = points[10][static_cast<std::size_t>(t.index[10])].frequency;
    if (t.name == "x1") {  // 10 + p rad/s: 13 before the gap, 17 after it (above x2 there)
      EXPECT_NEAR(f3, 13.0, 0.01);
      EXPECT_NEAR(f7, 17.0, 0.01);
      EXPECT_NEAR(f10, 20.0, 0.01);
    } else {
      EXPECT_EQ(t.name, "x2");
      EXPECT_NEAR(f3, 17.0, 0.01);
      EXPECT_NEAR(f7, 13.0, 0.01);
      EXPECT_NEAR(f10, 10.0, 0.01);
    }
  }
  const auto restarted = track_modes(points);  // the empty points taken as solved points without modes
  std::vector<std::string> names;
  for (const auto& t : restarted) names.push_back(t.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"x1", "x1 #2", "x2", "x2 #2"}));
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
