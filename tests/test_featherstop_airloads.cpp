// Feather-stop airloads as vectors: blade strips (eqs. 63-79) against the scalar strip loads, wing strips
// (eqs. 96-107) against closed forms, and the uniform momentum inflow state against axial momentum theory.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include <Eigen/Dense>

#include "aero/airfoil_set.hpp"
#include "aero/airfoil_table.hpp"
#include "aero/blade_strip.hpp"
#include "aero/wing_interference.hpp"
#include "analysis/featherstop/featherstop_airloads.hpp"
#include "core/units.hpp"
#include "rotor/blade_kinematics.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

namespace {
// The vector and scalar routes evaluate the same O(1)-conditioned expressions in another order; forces
// of O(1e3) N round at ~1e-13 relative.
constexpr double kRoundoff = 1e-11;
// Closed-form roots of the momentum equation put back into the rate: the rate is a difference of two
// O(T) numbers divided by the apparent mass; relative to T / m_a it rounds at ~1e-15.
constexpr double kMomentumRoundoff = 1e-12;

constexpr double kRho = 1.225;
constexpr double kRadius = 3.8;

std::shared_ptr<const aero::AirfoilSet> thin_set() {
  static const auto set = std::make_shared<const aero::AirfoilSet>(std::vector<aero::AirfoilSection>{
      {"thin", 0.0, 1.0, std::make_shared<const aero::AirfoilTable>(aero::thin_airfoil_table())}});
  return set;
}

FeatherStopModel rotor_model(double airspeed) {
  FeatherStopModel m;
  m.rotor.radius = kRadius;
  m.rotor.airfoils = thin_set();
  m.rotor.inflow = InflowModel::momentum;
  m.flight.airspeed = airspeed;
  m.flight.density = kRho;
  m.flight.speed_of_sound = 340.3;
  return m;
}

BladeStation station() {
  BladeStation s;
  s.radius = 2.5;
  s.width = 0.35;
  s.chord = 0.35;
  s.mass = 1.0;
  s.ac_offset = 0.02;
  return s;
}

// A flapped, pitched blade at a general azimuth, airplane mode (shaft forward along E1), turning at
// omega; the point sits on the feathering axis at r (the eq. 79 arm is tested separately).
struct Blade {
  rotor::UnitVectors e;
  BladeStripKinematics k;
};
Blade flapped_blade(double psi, double beta, double pitch, double omega, double r) {
  rotor::BladeCoordinates q;
  q.psi = psi;
  q.beta = beta;
  q.theta = pitch;
  Blade b;
  b.e = rotor::unit_vectors(q, 0.0);
  b.k.e_span = b.e.e7;
  b.k.e_lead = b.e.e6;
  b.k.e_normal = b.e.e8;
  b.k.shaft = b.e.e3;
  b.k.velocity = omega * r * std::cos(beta) * b.e.e6;
  b.k.offset_from_ca = r * b.e.e7;
  b.k.pitch = pitch;
  b.k.pitch_rate = 0.0;
  b.k.flap = beta;
  return b;
}
}  // namespace

TEST(FeatherStopAirloads, FlappedBladeVectorReproducesEqs76To78) {
  const double U = 90.0, omega = 40.0, nu = 3.0, beta = 0.12, pitch = 0.55;
  const auto model = rotor_model(U);
  const auto st = station();
  const auto b = flapped_blade(0.7, beta, pitch, omega, st.radius);
  const auto a = blade_strip_airload(model, st, b.k, nu);

  // Closed-form velocities in airplane mode (e3 = E1): v_T = Omega r cos(beta), v_P = -(U + nu) cos(beta)
  ASSERT_NEAR(b.e.e3.dot(Eigen::Vector3d::UnitX()), 1.0, 1e-15);
  const double v_T = omega * st.radius * std::cos(beta), v_P = -(U + nu) * std::cos(beta);
  aero::BladeStripFlow f{v_T, v_P, 0.0, beta, kRho, 340.3};
  aero::BladeStripSection s{st.chord, st.width, st.ac_offset, 0.0};
  const auto ref = aero::blade_strip_loads(s, thin_set()->table_at(0.5), f, pitch);
  EXPECT_NEAR(a.detail.inflow_angle, ref.inflow_angle, 1e-14);
  EXPECT_NEAR(a.detail.lift, ref.lift, kRoundoff * std::abs(ref.lift));

  // eqs. 76-78: F along +e3, H along -e6, f along -e5; nothing along the span
  const double scale = std::abs(ref.lift) + std::abs(ref.drag);
  EXPECT_NEAR(a.force.dot(b.e.e3), ref.thrust, kRoundoff * scale);
  EXPECT_NEAR(-a.force.dot(b.e.e6), ref.inplane, kRoundoff * scale);
  EXPECT_NEAR(-a.force.dot(b.e.e5), ref.radial, kRoundoff * scale);
  EXPECT_NEAR(a.force.dot(b.e.e7), 0.0, kRoundoff * scale);
  EXPECT_GT(std::abs(ref.radial), 0.05 * std::abs(ref.thrust));  // the flap tilt is really exercised
  // The lift and drag are normal to and along the in-plane wind.
  const Eigen::Vector3d wind = (v_T * -b.e.e6 + v_P * b.e.e8).normalized();
  EXPECT_NEAR(a.force.dot(wind), ref.drag, kRoundoff * scale);
}

TEST(FeatherStopAirloads, CoupleAndArmMakeEq79) {
  const auto model = rotor_model(60.0);
  auto st = station();
  st.ac_offset = 0.03;
  auto b = flapped_blade(2.1, -0.05, 0.3, 35.0, st.radius);
  b.k.pitch_rate = 0.8;  // pitch damping of eq. 74 in the couple
  const auto a = blade_strip_airload(model, st, b.k, 0.0);
  // The force at the aerodynamic centre, epsilon_e along the pitched chord e9 (toward the LE), about e7:
  const Eigen::Vector3d arm = st.ac_offset * b.e.e9;
  const double about_axis = arm.cross(a.force).dot(b.e.e7) + a.couple;
  EXPECT_NEAR(about_axis, a.pitching_moment, kRoundoff * std::abs(a.pitching_moment));
  EXPECT_NE(a.detail.pitch_damping_moment, 0.0);
  EXPECT_NEAR(a.couple, a.detail.moment + a.detail.pitch_damping_moment, 1e-15);
}

TEST(FeatherStopAirloads, InterferenceVelocityIsAddedToTheAir) {
  auto model = rotor_model(80.0);
  model.interference.enabled = true;
  model.interference.section = {1.6, 0.23};
  model.interference.placement.le_to_conversion_axis = 0.6;
  model.interference.placement.angle_of_attack = 3.0 * kDegToRad;
  model.rotor.mast_length = 1.3;
  const auto st = station();
  // Blade pointing down (psi such that e7 is along +Z_F) passes in front of the wing.
  auto b = flapped_blade(0.0, 0.0, 0.4, 38.0, st.radius);
  b.k.offset_from_ca = model.rotor.mast_length * b.e.e3 + st.radius * b.e.e7;
  const auto a = blade_strip_airload(model, st, b.k, 0.0);
  const Eigen::Vector3d w = aero::wing_perturbation_fixed(model.interference.section, model.interference.placement,
                                                          80.0, b.k.offset_from_ca);
  EXPECT_NEAR((a.interference_velocity - w).norm(), 0.0, 1e-14);
  EXPECT_GT(w.norm(), 0.01);
  const Eigen::Vector3d air = Eigen::Vector3d(-80.0, 0.0, 0.0) + w - b.k.velocity;
  EXPECT_NEAR(a.detail.inflow_angle, std::atan2(air.dot(b.e.e8), -air.dot(b.e.e6)), 1e-14);
}

TEST(FeatherStopAirloads, NoAirNoLoad) {
  auto model = rotor_model(80.0);
  const auto b = flapped_blade(0.0, 0.0, 0.4, 38.0, 2.5);
  model.flight.density = 0.0;
  EXPECT_EQ(blade_strip_airload(model, station(), b.k, 0.0).force.norm(), 0.0);
  model.flight.density = kRho;
  auto st = station();
  st.width = 0.0;
  EXPECT_EQ(blade_strip_airload(model, st, b.k, 0.0).force.norm(), 0.0);
  model.rotor.airfoils.reset();
  EXPECT_EQ(blade_strip_airload(model, station(), b.k, 0.0).force.norm(), 0.0);
}

namespace {
FeatherStopModel wing_model(double U) {
  FeatherStopModel m;
  m.flight.airspeed = U;
  m.flight.density = kRho;
  airframe::AirframeMode plunge, torsion;
  plunge.strips.phi_x = {0.0};
  plunge.strips.phi_z = {1.0};  // down
  plunge.strips.phi_theta = {0.0};
  torsion.strips.phi_x = {0.0};
  torsion.strips.phi_z = {0.0};
  torsion.strips.phi_theta = {1.0};
  m.wing_pylon.modes = {plunge, torsion};
  m.wing_pylon.damping_ratio = {0.0, 0.0};
  WingStrip s;
  s.section.chord = 1.6;
  s.section.length = 0.8;
  s.section.lift_slope = 5.7;
  m.wing_pylon.strips = {s};
  return m;
}
}  // namespace

TEST(FeatherStopAirloads, WingPlungingDownMeetsTheAirFromBelow) {
  const double U = 100.0, w = 4.0;
  const auto m = wing_model(U);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2), qd = Eigen::VectorXd::Zero(2);
  qd(0) = w;  // moving down at w
  const auto a = wing_strip_airload(m, 0, q, qd);
  // Closed form (no drag, alpha_w = 0): phi = atan(w / U), T = rho/2 (U^2 + w^2) c dL a phi cos(phi), up.
  const double phi = std::atan2(w, U);
  const double T = 0.5 * kRho * (U * U + w * w) * 1.6 * 0.8 * 5.7 * phi * std::cos(phi);
  EXPECT_NEAR(-a.force.z(), T, kRoundoff * T);
  // The generalized force phi_z F_z opposes the plunge rate: aerodynamic damping, not excitation.
  EXPECT_LT(a.force.z() * qd(0), 0.0);
  // Drag-free lift tilted by phi: H = -L sin(phi), so -H E1 points forward
  EXPECT_NEAR(a.force.x(), T * std::tan(phi), kRoundoff * T);
}

TEST(FeatherStopAirloads, WingTorsionIsAngleOfAttack) {
  const double U = 100.0, theta = 0.02;
  auto m = wing_model(U);
  m.wing_pylon.strips[0].section.ac_ahead_of_elastic_axis = 0.1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2), qd = Eigen::VectorXd::Zero(2);
  q(1) = theta;
  const auto a = wing_strip_airload(m, 0, q, qd);
  const double L = 0.5 * kRho * U * U * 1.6 * 0.8 * 5.7 * theta;  // thin-wing strip lift
  EXPECT_NEAR(-a.force.z(), L, kRoundoff * L);
  EXPECT_NEAR(a.pitching_moment, 0.1 * L * std::cos(theta), kRoundoff * L);
  EXPECT_THROW((void)wing_strip_airload(m, 1, q, qd), std::invalid_argument);
  EXPECT_THROW((void)wing_strip_airload(m, 0, Eigen::VectorXd::Zero(3), qd), std::invalid_argument);
}

namespace {
double momentum_root(double V, double T) {  // axial momentum theory, climb branch
  const double area = kPi * kRadius * kRadius;
  return -V / 2.0 + std::sqrt(V * V / 4.0 + T / (2.0 * kRho * area));
}
double apparent_mass() { return 8.0 / 3.0 * kRho * kRadius * kRadius * kRadius; }
}  // namespace

TEST(FeatherStopAirloads, InflowEquilibriumIsAxialMomentumTheory) {
  const auto m = rotor_model(0.0);
  const double area = kPi * kRadius * kRadius;
  struct Case {
    double V, T;
  };
  // hover, propeller in climb/cruise, windmill brake state inside momentum theory's limit -rho A V^2/2
  for (const Case c : {Case{0.0, 8000.0}, Case{90.0, 3000.0}, Case{90.0, -0.3 * kRho * area * 90.0 * 90.0},
                       Case{20.0, -0.45 * kRho * area * 20.0 * 20.0}}) {
    const double nu = momentum_root(c.V, c.T);
    const double scale = std::abs(c.T) / apparent_mass();
    EXPECT_NEAR(induced_velocity_rate(m, nu, c.T, c.V), 0.0, kMomentumRoundoff * scale) << c.V << " " << c.T;
    // stable: a larger induced velocity decelerates, a smaller one accelerates
    EXPECT_LT(induced_velocity_rate(m, nu + 0.1, c.T, c.V), 0.0);
    EXPECT_GT(induced_velocity_rate(m, nu - 0.1, c.T, c.V), 0.0);
  }
  // hover closed form sqrt(T / (2 rho A))
  EXPECT_NEAR(momentum_root(0.0, 8000.0), std::sqrt(8000.0 / (2.0 * kRho * area)), 1e-12);
}

TEST(FeatherStopAirloads, InflowBeyondTheWindmillBrakeLimit) {
  // Our choice (docs/parts/featherstop_io.md): past T = -rho A V^2 / 2 the mass flow is |nu|, the
  // equilibrium nu = -sqrt(-T / (2 rho A)); it meets momentum theory's -V/2 at the limit.
  const auto m = rotor_model(0.0);
  const double area = kPi * kRadius * kRadius, V = 50.0;
  const double T_limit = -0.5 * kRho * area * V * V;
  EXPECT_NEAR(induced_velocity_rate(m, -V / 2.0, T_limit, V), 0.0, kMomentumRoundoff * std::abs(T_limit) / apparent_mass());
  const double T = 2.0 * T_limit;
  const double nu = -std::sqrt(-T / (2.0 * kRho * area));
  EXPECT_NEAR(induced_velocity_rate(m, nu, T, V), 0.0, kMomentumRoundoff * std::abs(T) / apparent_mass());
  // One equilibrium for every thrust: the rate falls monotonically with nu (also for V < 0).
  for (double Vs : {-30.0, 0.0, 30.0}) {
    double prev = induced_velocity_rate(m, -100.0, 1000.0, Vs);
    for (double x = -99.5; x <= 100.0; x += 0.5) {
      const double r = induced_velocity_rate(m, x, 1000.0, Vs);
      EXPECT_LT(r, prev) << "V = " << Vs << ", nu = " << x;
      prev = r;
    }
  }
}

TEST(FeatherStopAirloads, InflowApparentMassIsPittPeters) {
  // At nu = 0 the momentum term vanishes: d nu / dt = T / m_a, m_a = 8/(3 pi) rho pi R^3 (Pitt & Peters
  // 1981, uniform mode; the same (8/3) rho R^3 as a baffled piston's radiation mass, Beranek 1954).
  auto m = rotor_model(0.0);
  EXPECT_NEAR(induced_velocity_rate(m, 0.0, 5000.0, 0.0), 5000.0 / apparent_mass(), 1e-12 * 5000.0 / apparent_mass());
  m.rotor.inflow = InflowModel::none;
  EXPECT_EQ(induced_velocity_rate(m, 1.0, 5000.0, 0.0), 0.0);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
