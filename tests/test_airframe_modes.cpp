// Airframe (wing-pylon-hub) normal modes: closed-form pylon models, eq. 95 against the FE modal mass and
// rigid-body kinematics, free-free limits, the semispan model against Tables I-V / I-VI, input errors.
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "airframe/airframe_modes.hpp"
#include "assembly/aircraft_models.hpp"
#include "core/decompositions.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "io/airframe_input.hpp"
#include "io/airframe_output.hpp"
#include "model/validate.hpp"
#include "structure/beam_element.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::airframe;

namespace {

// Wing of negligible mass (1e-6 kg/m against a 50 kg pylon) whose only compliances that matter are known
// in closed form: tip force stiffness 3 EI / L^3 (exact for cubic elements) and torsion L / GJ (exact for
// linear elements, uniform GJ).
constexpr double kL = 2.0;
constexpr double kPlungeSpring = 4.0e5;    // 3 EI_beam / L^3 [N/m]
constexpr double kForeAftSpring = 9.0e5;   // 3 EI_chord / L^3 [N/m]
constexpr double kGJ = 6.0e5;              // [N m^2]
constexpr double kPitchSpring = 2.0e5;     // [N m/rad]
constexpr double kYawSpring = 1.5e5;       // [N m/rad]
// The wing's own mass (2e-6 kg) and axial compliance perturb the pylon frequencies by < 1e-7 relative.
constexpr double kClosedFormTolerance = 1e-6;

AirframeModel pylon_on_wing(double ei_chord_factor = 1.0) {
  AirframeModel m;
  m.name = "pylon on a light wing";
  m.wing_length = kL;
  WingSection s;
  s.ei_beam = kPlungeSpring * kL * kL * kL / 3.0;
  s.ei_chord = ei_chord_factor * kForeAftSpring * kL * kL * kL / 3.0;
  s.gj = kGJ;
  s.mass_per_length = 1e-6;
  m.wing.span = {0.0, kL};
  m.wing.sections = {s, s};
  m.pylon.mass = 50.0;
  m.pylon.z_p = 0.3;
  m.pylon.pitch_inertia = 4.0;
  m.pylon.yaw_inertia = 5.0;
  m.hub.mass = 20.0;
  m.hub.mast_length = 0.8;
  m.rotor.mass = 10.0;
  m.rotor.diametral_inertia = 3.0;
  m.rotor.gimbal = Gimbal::locked;
  m.attachment.pitch_spring = kPitchSpring;
  m.attachment.yaw_spring = kYawSpring;
  return m;
}

// Two-DOF translation (spring k) + pitch (spring kt) of a rigid body whose mass centre moves by
// x - e theta: M = [[m, -S], [-S, I]], K = diag(k, kt). Returns the two omega^2.
std::pair<double, double> two_dof(double k, double kt, double mass, double s, double i) {
  const double a = mass * i - s * s;
  const double b = -(k * i + kt * mass);
  const double c = k * kt;
  const double d = std::sqrt(b * b - 4 * a * c);
  return {(-b - d) / (2 * a), (-b + d) / (2 * a)};
}

bool has_frequency(const AirframeModes& r, double omega, double rel) {
  for (const auto& md : r.modes)
    if (std::abs(md.frequency / omega - 1.0) < rel) return true;
  return false;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST(AirframeModes, PylonPitchPlungeMatchesTwoDofClosedFormAirplaneMode) {
  // theta_pc = 0: shaft forward, cg and hub ahead of CA on the shaft; nose-up pitch lifts them, so the
  // plunge (wing beam spring) and pitch (pylon spring in series with wing torsion) couple through
  // S = m_p Z_p + (m_H + m_R) z_H.
  const AirframeModel m = pylon_on_wing(1e4);
  AirframeOptions opt;
  opt.mode_count = 4;
  opt.element_count = 8;
  const auto r = airframe_modes_at(m, opt, 0.0);
  const double mass = 50 + 20 + 10;
  const double s = 50 * 0.3 + 30 * 0.8;
  const double i = 4.0 + 3.0 + 50 * 0.09 + 30 * 0.64;
  const double kt = 1.0 / (1.0 / kPitchSpring + kL / kGJ);
  const auto [w1, w2] = two_dof(kPlungeSpring, kt, mass, s, i);
  EXPECT_TRUE(has_frequency(r, std::sqrt(w1), kClosedFormTolerance)) << std::sqrt(w1);
  EXPECT_TRUE(has_frequency(r, std::sqrt(w2), kClosedFormTolerance)) << std::sqrt(w2);
  // Yaw about e_2 (= Z_F here) moves cg and hub spanwise (axially rigid wing): one DOF. The wing's chord
  // bending (1e4 times stiffer than the yaw spring in rotation) is in series: relative error ~ 1e-4.
  constexpr double kStiffWingTolerance = 1e-3;
  const double iy = 5.0 + 3.0 + 50 * 0.09 + 30 * 0.64;
  EXPECT_TRUE(has_frequency(r, std::sqrt(kYawSpring / iy), kStiffWingTolerance)) << std::sqrt(kYawSpring / iy);
}

TEST(AirframeModes, PylonPitchCouplesWithChordInHelicopterMode) {
  // theta_pc = 90 deg: shaft up; nose-up pitch moves cg and hub aft, so pitch couples with the fore-aft
  // (chordwise) tip spring 3 EI_chord / L^3 instead of the plunge: the same 2-DOF form.
  const AirframeModel m = pylon_on_wing();
  AirframeOptions opt;
  opt.mode_count = 5;
  opt.element_count = 8;
  const auto r = airframe_modes_at(m, opt, 90.0 * kDegToRad);
  const double mass = 80.0, s = 50 * 0.3 + 30 * 0.8, i = 4.0 + 3.0 + 50 * 0.09 + 30 * 0.64;
  const double kt = 1.0 / (1.0 / kPitchSpring + kL / kGJ);
  const auto [w1, w2] = two_dof(kForeAftSpring, kt, mass, s, i);
  EXPECT_TRUE(has_frequency(r, std::sqrt(w1), kClosedFormTolerance)) << std::sqrt(w1);
  EXPECT_TRUE(has_frequency(r, std::sqrt(w2), kClosedFormTolerance)) << std::sqrt(w2);
  // (The plunge now couples with pylon yaw, whose axis e_2 is X_F, through the wing-tip slope.)
}

TEST(AirframeModes, GimbalFreeDropsRotorDiametralInertia) {
  AirframeModel m = pylon_on_wing(1e4);
  m.rotor.gimbal = Gimbal::free;
  AirframeOptions opt;
  opt.mode_count = 4;
  opt.element_count = 4;
  const auto r = airframe_modes_at(m, opt, 0.0);
  const double kt = 1.0 / (1.0 / kPitchSpring + kL / kGJ);
  const auto [w1, w2] = two_dof(kPlungeSpring, kt, 80.0, 50 * 0.3 + 30 * 0.8, 4.0 + 50 * 0.09 + 30 * 0.64);
  EXPECT_TRUE(has_frequency(r, std::sqrt(w1), kClosedFormTolerance));
  EXPECT_TRUE(has_frequency(r, std::sqrt(w2), kClosedFormTolerance));
}

TEST(AirframeModes, PylonIncidenceTiltsTheShaftOfThePitchPlungeClosedForm) {
  // Incidence i_p tilts the shaft (pylon cg and hub on it, rotor inertia about pylon X, Y) about the conversion
  // axis. Closed form with the fore-aft bending held (chord EI x 1e4) and the yaw spring rigid: the tip's plunge
  // z and roll phi (about X_F: the beam slope) on the cantilever's exact tip stiffness
  // [[12, -6 L], [-6 L, 4 L^2]] EI / L^3, and the pitch theta on the pitch spring in series with L / GJ. A mass
  // at r = d (cos i, 0, -sin i) moves by (theta r_z, -phi r_z, z - theta r_x), so
  //   M_zz = sum m, M_ztheta = -sum m r_x, M_thetatheta = sum m d^2 + I_p + J, M_phiphi = sum m r_z^2 + (I_yaw + J) sin^2 i
  // (pylon X has the roll component -sin i); at i = 0 roll carries no inertia and the pair is the airplane-mode
  // closed form above. The residual fore-aft coupling through theta r_z moves omega^2 by about
  // omega^2 m / k_x = 2e4 x 80 / 9e9 = 1.7e-4 relative (9e-5 on the frequency; measured 6e-6); tolerance 2e-4.
  constexpr double kTiltedTolerance = 2e-4;
  const double ip = 10.0 * kDegToRad, c = std::cos(ip), sn = std::sin(ip);
  AirframeModel m = pylon_on_wing(1e4);
  m.attachment.yaw_spring = kRigid;
  m.pylon.incidence = ip;
  AirframeOptions opt;
  opt.mode_count = 4;
  opt.element_count = 8;
  const auto r = airframe_modes_at(m, opt, 0.0);
  const double ei = kPlungeSpring * kL * kL * kL / 3.0;
  const double mass = 80.0, first = 50 * 0.3 + 30 * 0.8, second = 50 * 0.09 + 30 * 0.64;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3, 3), K = Eigen::MatrixXd::Zero(3, 3);  // z, phi, theta
  M(0, 0) = mass;
  M(0, 2) = M(2, 0) = -first * c;
  M(1, 1) = second * sn * sn + (5.0 + 3.0) * sn * sn;
  M(2, 2) = second + 4.0 + 3.0;
  K(0, 0) = 12.0 * ei / (kL * kL * kL);
  K(0, 1) = K(1, 0) = -6.0 * ei / (kL * kL);
  K(1, 1) = 4.0 * ei / kL;
  K(2, 2) = 1.0 / (1.0 / kPitchSpring + kL / kGJ);
  const auto eig = generalized_symmetric_eigen(K, M, false);
  ASSERT_TRUE(eig.ok);
  // the pitch-plunge pair (the roll's inertia, only the tilt's sin^2 i share, puts the third root at 1500 rad/s,
  // where the spanwise motion -phi r_z meets the wing's finite default EA: not part of the check)
  for (int k = 0; k < 2; ++k) {
    const double w = std::sqrt(eig.values(k));
    EXPECT_TRUE(has_frequency(r, w, kTiltedTolerance)) << k << ": " << w << " rad/s";
  }
  // the closed form without the tilt (i = 0) is not a solution: the check can fail
  const auto [u1, u2] = two_dof(kPlungeSpring, K(2, 2), mass, first, M(2, 2));
  EXPECT_FALSE(has_frequency(r, std::sqrt(u1), 1e-3) && has_frequency(r, std::sqrt(u2), 1e-3));
  // the same pylon at conversion angle i_p without incidence: the same structure, the same modes; the
  // reported conversion angle is the one asked for, eq. 95's the shaft's
  m.pylon.incidence = 0.0;
  const auto q = airframe_modes_at(m, opt, ip);
  ASSERT_EQ(q.modes.size(), r.modes.size());
  for (std::size_t k = 0; k < q.modes.size(); ++k) EXPECT_EQ(q.modes[k].frequency, r.modes[k].frequency) << k;
  EXPECT_EQ(r.conversion_angle, 0.0);
  EXPECT_EQ(r.eq95.conversion_angle, q.eq95.conversion_angle);
  // a different incidence is a different shared model
  AirframeModel tilted = m;
  tilted.pylon.incidence = 1e-3;
  EXPECT_NE(modes_key(m, opt, 0.0), modes_key(tilted, opt, 0.0));
}

TEST(AirframeModes, Eq95MatchesRigidBodyKinematicsOfPylonAndHub) {
  // Independent method: kinetic energy of the pylon (cg at X_p, Y_p, Z_p in pylon axes) and hub as rigid
  // bodies moving with CA translation and rotation theta_pp Y_F + psi_p e_2. Eq. 95 must equal it for any
  // mode data; this fixes the signs of the Y_p terms (eq. 90 kinematics).
  constexpr double kRoundOff = 1e-12;
  const double th = 37.0 * kDegToRad, c = std::cos(th), s = std::sin(th);
  Eigen::Matrix3d a;  // pylon X, Y, Z axes in fixed axes
  a.col(0) = Eigen::Vector3d(-s, 0, -c);
  a.col(1) = Eigen::Vector3d(0, 1, 0);
  a.col(2) = Eigen::Vector3d(c, 0, -s);
  Eq95Masses e;
  e.pylon_mass = 7.0;
  e.x_p = 0.11;
  e.y_p = -0.07;
  e.z_p = 0.23;
  e.pitch_inertia = 0.9;
  e.yaw_inertia = 0.9;
  e.hub_mass = 3.0;
  e.mast_length = 0.6;
  e.conversion_angle = th;
  ConversionAxisModeData d{0.3, -0.2, 0.7, 0.45, -0.35};
  const Eigen::Vector3d rot = d.phi_theta * Eigen::Vector3d(0, 1, 0) + d.phi_psi * (-a.col(0));
  Eigen::Matrix<double, 6, 1> v;
  v << d.phi_x, d.phi_y, d.phi_z, rot;
  const Eigen::Matrix3d jp = 0.9 * (a.col(0) * a.col(0).transpose() + a.col(1) * a.col(1).transpose());
  const auto mp = structure::rigid_body_mass(7.0, a * Eigen::Vector3d(0.11, -0.07, 0.23), jp);
  const auto mh = structure::rigid_body_mass(3.0, a.col(2) * 0.6, Eigen::Matrix3d::Zero());
  const double expected = v.dot((mp + mh) * v);
  EXPECT_NEAR(generalized_mass_eq95(d, StripModeData{}, e), expected, kRoundOff * expected);
}

TEST(AirframeModes, Eq95EqualsFeModalMassForTheLumpedStripModel) {
  // When the FE mass is the report's strip model (lumped at the strips = nodes, unbalance m*y, torsional
  // inertia) and the pylon has no shaft-axis inertia or off-shaft cg, eq. 95 is the FE kinetic energy
  // except for the wing's spanwise motion, which comes only from axial strain (EA = 1e3 EI / h^2 by default)
  // and is below 1e-8 of the total here.
  constexpr double kSpanwiseKineticShare = 1e-6;
  AirframeModel m = pylon_on_wing();
  for (auto& s : m.wing.sections) {
    s.mass_per_length = 8.0;
    s.cg_offset = 0.05;
    s.torsional_inertia = 0.2;
  }
  m.lumped_masses.push_back({"ballast", 1.3, 6.0, -0.04, 0.1});
  AirframeOptions opt;
  opt.mode_count = 6;
  opt.element_count = 10;
  for (double th : {0.0, 50.0 * kDegToRad}) {
    const auto r = airframe_modes_at(m, opt, th);
    ASSERT_EQ(r.modes.size(), 6u);
    for (const auto& md : r.modes)
      EXPECT_NEAR(md.generalized_mass_eq95, md.generalized_mass, kSpanwiseKineticShare * md.generalized_mass)
          << md.name << " at " << th;
  }
}

TEST(AirframeModes, HeavyFuselageFreeFreeTendsToCantilever) {
  // A fuselage 1e7 times the wing-pylon mass pins the centreline: the symmetric and antisymmetric
  // free-free elastic frequencies approach the cantilevered ones (relative shift ~ mass ratio).
  constexpr double kPinnedLimitTolerance = 1e-5;
  AirframeModel m = pylon_on_wing();
  for (auto& s : m.wing.sections) s.mass_per_length = 8.0, s.torsional_inertia = 0.2;
  AirframeOptions opt;
  opt.mode_count = 4;
  opt.element_count = 6;
  const auto cant = airframe_modes_at(m, opt, 0.0);
  for (auto root : {RootCondition::free_free_symmetric, RootCondition::free_free_antisymmetric}) {
    AirframeModel f = m;
    f.root = root;
    f.fuselage.mass = 1e9;
    f.fuselage.roll_inertia = f.fuselage.pitch_inertia = f.fuselage.yaw_inertia = 1e10;
    const auto r = airframe_modes_at(f, opt, 0.0);
    EXPECT_EQ(r.rigid_body_modes_removed, 3);
    ASSERT_EQ(r.modes.size(), cant.modes.size());
    for (std::size_t k = 0; k < r.modes.size(); ++k)
      EXPECT_NEAR(r.modes[k].frequency, cant.modes[k].frequency, kPinnedLimitTolerance * cant.modes[k].frequency);
  }
}

TEST(AirframeModes, PylonOnlyShortcutFollowsTheReport) {
  // Section II.A.6.b(2)(b): reference point at the pylon cg, mast length = cg-to-hub distance d, angular
  // deflection d / z_H, no wing motion; eq. 95 then gives (m_H d^2 + I_p) (d / z_H)^2.
  PylonOnlyInput in;
  in.pitch_frequency = 2 * kPi * 4.0;
  in.yaw_frequency = 2 * kPi * 3.0;
  in.pylon_mass = 100.0;
  in.pylon_inertia = 12.0;
  in.hub_mass = 60.0;
  in.cg_to_hub = 0.9;
  in.mast_length = 1.2;
  const auto r = pylon_only_modes(in);
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_EQ(r.modes[0].name, "pylon yaw");
  EXPECT_EQ(r.modes[1].name, "pylon pitch");
  const double phi = 0.9 / 1.2;
  EXPECT_DOUBLE_EQ(r.modes[1].ca.phi_theta, phi);
  EXPECT_DOUBLE_EQ(r.modes[1].ca.phi_z, 0.0);
  EXPECT_NEAR(r.modes[1].generalized_mass_eq95, (60.0 * 0.81 + 12.0) * phi * phi, 1e-12);
}

// ---------------------------------------------------------------------------------------------------------
// Semispan model (examples/semispan/airframe.yaml)

TEST(AirframeModes, SemispanWingTipSpringRatesMatchTableIV) {
  // Checks the reconstruction: the wing's EI/GJ levels were derived from the Table I-V rates with the
  // closed-form flexibility of a linear taper; the FE (element-midpoint properties, 20 elements) must
  // reproduce them to the discretisation error of a tapered beam, O((h/L)^2) = 0.25 %.
  constexpr double kTaperDiscretisation = 2.5e-3;
  const auto c = io::load_airframe_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/semispan/airframe.yaml");
  const auto k = wing_tip_spring_rates(c.model, c.options.element_count);
  const auto& u = *c.units;
  EXPECT_NEAR(u.from_si(k.beamwise, dim::linear_spring), 33.3, kTaperDiscretisation * 33.3);   // Table I-V
  EXPECT_NEAR(u.from_si(k.chordwise, dim::linear_spring), 94.5, kTaperDiscretisation * 94.5);  // Table I-V
  EXPECT_NEAR(u.from_si(k.torsional, dim::moment), 9610.0, kTaperDiscretisation * 9610.0);     // Table I-V
}

TEST(AirframeModes, SemispanFrequenciesAgainstTableIV) {
  // Table I-V (Yen, Weber, Gaffey 1971), measured before the tunnel test, blades as concentrated weights:
  // beam 5.48, chord 9.17, torsion 18.6 Hz. These three are set by the measured pylon mass, cg, inertia and
  // tip spring rates; the assumed wing mass moves them by < 0.5 %, the assumed taper shapes by a few %.
  // 5 % is the honest reconstruction envelope. The 40 Hz pylon-yaw (2nd chord) mode is a calibration of the
  // chord taper, and the in-tunnel Table I-VI values have a different root: neither is asserted (docs).
  constexpr double kReconstructionTolerance = 0.05;
  const auto c = io::load_airframe_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/semispan/airframe.yaml");
  const auto r = airframe_modes(c.model, c.options);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_GE(r[0].modes.size(), 4u);
  const auto hz = [&](std::size_t k) { return r[0].modes[k].frequency / (2 * kPi); };
  EXPECT_EQ(r[0].modes[0].name, "wing 1st beam");
  EXPECT_EQ(r[0].modes[1].name, "wing 1st chord");
  EXPECT_EQ(r[0].modes[2].name, "wing 1st torsion");
  EXPECT_EQ(r[0].modes[3].name, "wing 2nd chord");
  EXPECT_NEAR(hz(0), 5.48, kReconstructionTolerance * 5.48);
  EXPECT_NEAR(hz(1), 9.17, kReconstructionTolerance * 9.17);
  EXPECT_NEAR(hz(2), 18.6, kReconstructionTolerance * 18.6);
  // Mode-shape signs of Table I-V: pylon pitch per inch of upward CA motion positive in the beam mode and
  // negative in the torsion mode (phi_ZA is downward here).
  EXPECT_GT(-r[0].modes[0].ca.phi_theta / r[0].modes[0].ca.phi_z, 0.0);
  EXPECT_LT(-r[0].modes[2].ca.phi_theta / r[0].modes[2].ca.phi_z, 0.0);
}

TEST(AirframeModes, WritesCsvWithUnitsAndJson) {
  const auto c = io::load_airframe_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/semispan/airframe.yaml");
  const auto r = airframe_modes(c.model, c.options);
  const ff::testing_support::ScratchFolder scratch("airframe");
  const auto& dir = scratch.dir;
  io::write_airframe_modes(r, dir, *c.units);
  const auto f = read_text(dir / "airframe_frequencies.csv");
  EXPECT_NE(f.find("frequency [Hz]"), std::string::npos);
  const auto ca = read_text(dir / "airframe_ca_mode_data.csv");
  EXPECT_NE(ca.find("phi_thetaA [1/in]"), std::string::npos);
  const auto gm = read_text(dir / "airframe_generalized_mass.csv");
  EXPECT_NE(gm.find("generalized_mass_fe [lbf*s^2/in]"), std::string::npos);
  EXPECT_NE(read_text(dir / "summary.json").find("wing 1st beam"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------------------
// Elastic fuselage (report IV.A.3.a: beam fuselage, empennage and proprotor lumped rigid masses)

namespace {

// Uniform fuselage beam: length 12 m, stations 2..14 m (any origin), wing at 6.8 m.
constexpr double kFusLength = 12.0, kFusFront = 2.0;
constexpr double kEiVertical = 2.0e8, kEiLateral = 3.5e8, kFusMassPerLength = 250.0;

ElasticFuselage uniform_fuselage() {
  ElasticFuselage f;
  f.stations = {kFusFront, kFusFront + kFusLength};
  FuselageSection c;
  c.ei_vertical = kEiVertical;
  c.ei_lateral = kEiLateral;
  c.mass_per_length = kFusMassPerLength;
  c.roll_inertia = 10.0;
  f.sections = {c, c};
  f.wing_station = kFusFront + 0.4 * kFusLength;
  f.empennage_station = f.crew_station = f.cg_station = f.wing_station;
  return f;
}

// A wing that adds neither mass nor compliance where it matters: 0.1 m long, 1e-6 kg/m, EI = GJ = 1e11 N m^2
// (tip stiffness 3e14 N/m), a pylon of `pylon_mass` on rigid springs at its tip, no hub or rotor mass. Model
// it with one wing element (stiffer elements only worsen the conditioning of the eigenproblem).
AirframeModel wing_on_fuselage(double pylon_mass, RootCondition root) {
  AirframeModel m;
  m.name = "beam fuselage";
  m.wing_length = 0.1;
  WingSection s;
  s.ei_beam = s.ei_chord = s.gj = 1e11;
  s.mass_per_length = 1e-6;
  m.wing.span = {0.0, 0.1};
  m.wing.sections = {s, s};
  m.root = root;
  m.elastic_fuselage = uniform_fuselage();
  m.pylon.mass = pylon_mass;
  m.attachment = {kRigid, kRigid};
  return m;
}

// Free-free Euler-Bernoulli beam: beta_n L (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1).
constexpr double kFreeFreeBetaL[2] = {4.7300407, 7.8532046};
double free_free_omega(int n, double ei) {
  const double bl = kFreeFreeBetaL[n];
  return bl * bl * std::sqrt(ei / (kFusMassPerLength * std::pow(kFusLength, 4)));
}

// Free-free uniform beam (EI, m, L) with a point mass M at x = a, by the exact frequency equation: two segments
// of w = A cos + B sin + C cosh + D sinh (beta x); free ends (w'' = w''' = 0); w, w', w'' continuous at a and
// the shear jump EI (w'''(a+) - w'''(a-)) = M omega^2 w(a); the determinant's roots in beta by a scan and
// bisection. Independent of the finite elements.
std::vector<double> point_mass_beam_omegas(double ei, double mpl, double len, double a, double point_mass,
                                           int count) {
  auto f = [](double z, int d) {  // d-th derivative / beta^d of the four functions at z = beta x
    const double c = std::cos(z), sn = std::sin(z), ch = std::cosh(z), sh = std::sinh(z);
    switch (d) {
      case 0: return Eigen::RowVector4d(c, sn, ch, sh);
      case 1: return Eigen::RowVector4d(-sn, c, sh, ch);
      case 2: return Eigen::RowVector4d(-c, -sn, ch, sh);
      default: return Eigen::RowVector4d(sn, -c, sh, ch);
    }
  };
  auto det = [&](double beta) {
    Eigen::Matrix<double, 8, 8> k = Eigen::Matrix<double, 8, 8>::Zero();
    const double za = beta * a, zb = beta * (len - a);
    k.block<1, 4>(0, 0) = f(0, 2);
    k.block<1, 4>(1, 0) = f(0, 3);
    k.block<1, 4>(2, 4) = f(zb, 2);
    k.block<1, 4>(3, 4) = f(zb, 3);
    for (int d = 0; d < 3; ++d) {
      k.block<1, 4>(4 + d, 0) = f(za, d);
      k.block<1, 4>(4 + d, 4) = -f(0, d);
    }
    k.block<1, 4>(7, 0) = -f(za, 3) - point_mass / mpl * beta * f(za, 0);
    k.block<1, 4>(7, 4) = f(0, 3);
    return k.determinant();
  };
  std::vector<double> out;
  const double step = 0.002 / len;
  double lo = 1.0 / len, dlo = det(lo);
  while (static_cast<int>(out.size()) < count && lo < 100.0 / len) {
    const double hi = lo + step, dhi = det(hi);
    if ((dlo < 0) != (dhi < 0)) {
      double x0 = lo, x1 = hi, d0 = dlo;
      for (int it = 0; it < 200 && x1 - x0 > 1e-14 * x1; ++it) {
        const double xm = 0.5 * (x0 + x1), dm = det(xm);
        if ((dm < 0) == (d0 < 0)) {
          x0 = xm;
          d0 = dm;
        } else {
          x1 = xm;
        }
      }
      const double beta = 0.5 * (x0 + x1);
      out.push_back(beta * beta * std::sqrt(ei / mpl));
    }
    lo = hi;
    dlo = dhi;
  }
  return out;
}

}  // namespace

TEST(AirframeFuselage, FreeFreeUniformBeamMatchesClosedFormVerticalAndLateral) {
  // The fuselage alone (wing and pylon 1e-6 kg): the symmetric modes are its vertical bending (EI_vertical),
  // the antisymmetric its lateral bending (EI_lateral), omega = (beta L)^2 sqrt(EI / (m L^4)).
  // Consistent mass, 40 elements: the cubic element's error is O(h^4), measured 1.5e-7 .. 1.05e-6, so 2e-6.
  // Lumped mass (the report's strip model), 40 elements: O(h^2), measured 1.9e-3 (1st) and 3.3e-3 (2nd), so
  // 5e-3; 80 elements cut the error by 4 +- 0.4 (the O(h^2) rate).
  constexpr double kConsistentTolerance = 2e-6, kLumpedTolerance = 5e-3;
  for (auto root : {RootCondition::free_free_symmetric, RootCondition::free_free_antisymmetric}) {
    const double ei = root == RootCondition::free_free_symmetric ? kEiVertical : kEiLateral;
    const std::string kind = root == RootCondition::free_free_symmetric ? "vertical" : "lateral";
    const AirframeModel m = wing_on_fuselage(1e-6, root);
    AirframeOptions opt;
    opt.mode_count = 2;
    opt.element_count = 1;
    opt.fuselage_element_count = 40;
    opt.mass_model = structure::MassModel::consistent;
    auto r = airframe_modes_at(m, opt, 0.0);
    EXPECT_EQ(r.rigid_body_modes_removed, 3);
    ASSERT_EQ(r.modes.size(), 2u);
    EXPECT_TRUE(r.elastic_fuselage);
    for (int n = 0; n < 2; ++n) {
      EXPECT_NEAR(r.modes[n].frequency, free_free_omega(n, ei), kConsistentTolerance * free_free_omega(n, ei)) << kind;
      EXPECT_EQ(r.modes[n].name, n == 0 ? "fuselage " + kind : "fuselage 2nd " + kind);
    }
    opt.mass_model = structure::MassModel::lumped;
    std::array<double, 2> err40{};
    r = airframe_modes_at(m, opt, 0.0);
    for (int n = 0; n < 2; ++n) {
      err40[n] = std::abs(r.modes[n].frequency / free_free_omega(n, ei) - 1.0);
      EXPECT_LT(err40[n], kLumpedTolerance) << kind << " mode " << n + 1;
    }
    opt.fuselage_element_count = 80;
    r = airframe_modes_at(m, opt, 0.0);
    for (int n = 0; n < 2; ++n) {
      const double err80 = std::abs(r.modes[n].frequency / free_free_omega(n, ei) - 1.0);
      EXPECT_NEAR(err40[n] / err80, 4.0, 0.4) << kind << " mode " << n + 1;  // O(h^2) convergence
    }
  }
}

TEST(AirframeFuselage, RigidWingMassAtItsStationMatchesTheExactPointMassBeam) {
  // A stiff wing with a 600 kg pylon at its tip is, for vertical bending, a point mass at the wing station
  // (its offset is along Y_F, the pitch axis). Against the exact two-segment solution above: consistent mass,
  // 60 elements (O(h^4)) and the wing's compliance ((omega / omega_wing)^2 <= 1e-6): measured 1.7e-8, 1.4e-7,
  // 6.7e-7 for the first three, so 2e-6.
  constexpr double kPointMass = 600.0, kTolerance = 2e-6;
  const AirframeModel m = wing_on_fuselage(kPointMass, RootCondition::free_free_symmetric);
  AirframeOptions opt;
  opt.mode_count = 3;
  opt.element_count = 1;
  opt.fuselage_element_count = 60;
  opt.mass_model = structure::MassModel::consistent;
  const auto r = airframe_modes_at(m, opt, 0.0);
  // the half model carries half the beam and the pylon: the same M / (m L) as the whole beam with twice M
  const auto exact = point_mass_beam_omegas(0.5 * kEiVertical, 0.5 * kFusMassPerLength, kFusLength,
                                            0.4 * kFusLength, kPointMass, 3);
  ASSERT_EQ(r.modes.size(), 3u);
  ASSERT_EQ(exact.size(), 3u);
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(r.modes[n].frequency, exact[n], kTolerance * exact[n]) << "mode " << n + 1;
    EXPECT_NE(r.modes[n].name.find("fuselage"), std::string::npos) << r.modes[n].name;
  }
  // the mass lowers the first two frequencies below the bare beam's: the sign of the shear jump
  for (int n = 0; n < 2; ++n) EXPECT_LT(exact[n], free_free_omega(n, kEiVertical));
}

TEST(AirframeFuselage, RigidBodyPlungeAndPitchAreTheModelsMassAndPitchInertiaAboutItsCg) {
  // The free-free model's rigid-body modes kept (AirframeOptions::rigid_plunge, rigid_pitch). Plunge: a uniform unit
  // translation along Z_F, its generalized mass the half model's mass, half the beam (250 kg/m x 12 m / 2) plus the
  // 600-kg pylon. Pitch: a nose-up rotation about the cg (a largest translation of 1), its generalized mass the pitch
  // inertia about the cg times the rotation squared, half the beam's m L^2 / 12 plus the parallel-axis terms of the beam (cg at mid-length, 0.1 L behind the wing
  // station) and the pylon (at the wing station, 0.4 L from the nose). Consistent mass gives a rigid motion's kinetic
  // energy exactly: round-off (1e-9 relative). The elastic modes are those of the run without them.
  constexpr double kPylon = 600.0, kTol = 1e-9;
  AirframeModel m = wing_on_fuselage(kPylon, RootCondition::free_free_symmetric);
  m.elastic_fuselage.crew_station = kFusFront;
  m.elastic_fuselage.empennage_station = kFusFront + kFusLength;
  AirframeOptions opt;
  opt.mode_count = 2;
  opt.element_count = 1;
  opt.fuselage_element_count = 40;
  opt.mass_model = structure::MassModel::consistent;
  const auto elastic = airframe_modes_at(m, opt, 0.0);
  opt.rigid_plunge = opt.rigid_pitch = true;
  const auto r = airframe_modes_at(m, opt, 0.0);
  ASSERT_EQ(r.modes.size(), 4u);
  EXPECT_EQ(r.rigid_body_modes_kept, 2);
  EXPECT_EQ(r.rigid_body_modes_removed, 1);  // the surge
  const double mb = 0.5 * kFusMassPerLength * kFusLength, mass = mb + kPylon;
  const double xb = -0.1 * kFusLength, xcg = mb * xb / mass;  // X_F forward from the wing station
  const double icg = mb * kFusLength * kFusLength / 12.0 + mb * (xb - xcg) * (xb - xcg) + kPylon * xcg * xcg;
  EXPECT_NEAR(r.model_mass, mass, kTol * mass);
  EXPECT_NEAR(r.cg_x, xcg, kTol * kFusLength);
  const auto& pl = r.modes[0];
  const auto& pi = r.modes[1];
  EXPECT_EQ(pl.name, "rigid-body plunge");
  EXPECT_EQ(pi.name, "rigid-body pitch");
  EXPECT_TRUE(pl.rigid_body && pi.rigid_body && !r.modes[2].rigid_body);
  EXPECT_EQ(pl.frequency, 0.0);
  EXPECT_NEAR(pl.generalized_mass, mass, kTol * mass);
  // pitch normalised to a largest translation of 1: the tail end, 0.6 L - x_cg behind the cg, moves down 1
  const double theta = 1.0 / (0.6 * kFusLength + xcg);
  EXPECT_NEAR(pi.ca.phi_theta, theta, kTol * theta);
  EXPECT_NEAR(pi.generalized_mass, icg * theta * theta, kTol * icg * theta * theta);
  // plunge: the same unit translation everywhere
  for (double v : {pl.ca.phi_z, pl.crew_station[2], pl.cg_station[2], pl.empennage[2]}) EXPECT_NEAR(v, 1.0, kTol);
  for (double v : pl.strips.phi_z) EXPECT_NEAR(v, 1.0, kTol);
  EXPECT_NEAR(pl.ca.phi_theta, 0.0, kTol);
  // pitch about the cg: a point x ahead of the cg moves up (-Z_F) by x theta
  EXPECT_NEAR(pi.empennage_pitch, theta, kTol * theta);
  EXPECT_NEAR(pi.crew_station[2], -(0.4 * kFusLength - xcg) * theta, kTol);
  EXPECT_NEAR(pi.empennage[2], 1.0, kTol);
  EXPECT_NEAR(pi.ca.phi_z, xcg * theta, kTol);
  for (int n = 0; n < 2; ++n) {
    EXPECT_EQ(r.modes[2 + n].frequency, elastic.modes[n].frequency);
    EXPECT_EQ(r.modes[2 + n].crew_station[2], elastic.modes[n].crew_station[2]);
  }
  // only where the model is free-free symmetric
  m.root = RootCondition::cantilever;
  EXPECT_THROW((void)airframe_modes_at(m, opt, 0.0), std::invalid_argument);
}

TEST(AirframeFuselage, ResponsePointsFollowTheBeamAndOutputsNameTheModes) {
  // Crew station at the nose, cg at mid-length: the first free-free bending mode is largest at the ends (the
  // normalisation makes the largest translation 1) and its mid-length deflection is shape(L/2) / shape(0) of the closed-form shape
  // (Blevins Table 8-1); lumped mass, 20 elements: within 1 %.
  AirframeModel m = wing_on_fuselage(1e-6, RootCondition::free_free_symmetric);
  m.elastic_fuselage.crew_station = kFusFront;
  m.elastic_fuselage.cg_station = kFusFront + 0.5 * kFusLength;
  AirframeOptions opt;
  opt.mode_count = 1;
  opt.element_count = 1;
  const auto r = airframe_modes_at(m, opt, 0.0);
  ASSERT_EQ(r.modes.size(), 1u);
  const auto& md = r.modes[0];
  EXPECT_LE(std::abs(md.crew_station[2]), 1.0 + 1e-12);
  const double bl = kFreeFreeBetaL[0], sigma = (std::cosh(bl) - std::cos(bl)) / (std::sinh(bl) - std::sin(bl));
  auto shape = [&](double x) {
    const double z = bl * x;
    return std::cosh(z) + std::cos(z) - sigma * (std::sinh(z) + std::sin(z));
  };
  const double ratio = shape(0.5) / shape(0.0);
  EXPECT_NEAR(md.cg_station[2] / md.crew_station[2], ratio, 0.01 * std::abs(ratio));
  EXPECT_NEAR(md.fuselage_strain_energy_share[0], 1.0, 1e-6);
  const ff::testing_support::ScratchFolder scratch("airframe-fuselage");
  const auto dir = scratch.dir / "out";
  io::write_airframe_modes({r}, dir, unit_system_si());
  EXPECT_NE(read_text(dir / "summary.json").find("fuselage vertical"), std::string::npos);
  EXPECT_NE(read_text(dir / "airframe_frequencies.csv").find("share_fuselage_vertical"), std::string::npos);
  EXPECT_NE(read_text(dir / "airframe_fuselage_points.csv").find("crew_phi_Z"), std::string::npos);
}

TEST(AirframeFuselage, WingPylonOnASoftFuselageNamesTableVModes) {
  // Mode identification with the wing and pylon of the closed-form tests on the uniform fuselage with an
  // empennage: the symmetric set names a 'fuselage vertical' mode, the antisymmetric a 'fuselage lateral'.
  AirframeModel m = pylon_on_wing();
  for (auto& s : m.wing.sections) s.mass_per_length = 8.0, s.torsional_inertia = 0.2;
  m.elastic_fuselage = uniform_fuselage();
  m.elastic_fuselage.empennage_station = kFusFront + kFusLength;
  m.elastic_fuselage.empennage_mass = 150.0;
  m.elastic_fuselage.empennage_pitch_inertia = m.elastic_fuselage.empennage_yaw_inertia = 40.0;
  AirframeOptions opt;
  opt.mode_count = 6;
  for (auto root : {RootCondition::free_free_symmetric, RootCondition::free_free_antisymmetric}) {
    m.root = root;
    const auto r = airframe_modes_at(m, opt, 0.0);
    std::string names;
    for (const auto& md : r.modes) names += md.name + fmt::format(" {:.3f} Hz; ", md.frequency / (2 * kPi));
    const std::string want = root == RootCondition::free_free_symmetric ? "fuselage vertical" : "fuselage lateral";
    EXPECT_NE(names.find(want), std::string::npos) << names;
  }
}

// ---------------------------------------------------------------------------------------------------------
// Bad input

namespace {
const char* kGoodCase = R"(units: in-lbf-s
airframe:
  wing:
    length: 30
    sections:
      columns: [span, ei_beam, ei_chord, gj, weight_per_length]
      rows:
        - [0, 400000, 1000000, 300000, 0.1]
        - [30, 400000, 1000000, 300000, 0.1]
  pylon:
    weight: 8.8
    z_p: 7.1
    pitch_inertia: 0.77
    pitch_spring: PITCH
    yaw_spring: rigid
  hub:
    mast_length: 10
)";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return text.replace(p, from.size(), to);
}

std::string input_error(const std::string& text) {
  try {
    (void)io::parse_airframe_case(text, "case.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(AirframeInput, GoodCaseReads) {
  const auto c = io::parse_airframe_case(with(kGoodCase, "PITCH", "rigid"), "case.yaml");
  EXPECT_NEAR(c.model.pylon.mass, 8.8 * kNewtonsPerPoundForce / kStandardGravity, 1e-12);
  EXPECT_NEAR(c.model.pylon.z_p, 7.1 * 0.0254, 1e-12);
  EXPECT_TRUE(std::isinf(c.model.attachment.pitch_spring));
}

TEST(AirframeInput, ZeroWingLengthIsNamed) {
  const auto msg = input_error(with(with(kGoodCase, "PITCH", "rigid"), "length: 30", "length: 0"));
  EXPECT_NE(msg.find("airframe.wing.length"), std::string::npos) << msg;
  EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
}

TEST(AirframeInput, RepeatedStationGivesZeroLengthError) {
  const auto msg = input_error(with(with(kGoodCase, "PITCH", "rigid"), "- [30, 400000", "- [0, 400000"));
  EXPECT_NE(msg.find("airframe.wing.sections"), std::string::npos) << msg;
  EXPECT_NE(msg.find("strictly increasing"), std::string::npos) << msg;
}

TEST(AirframeInput, NegativeStiffnessIsNamed) {
  const auto msg = input_error(with(with(kGoodCase, "PITCH", "rigid"), "[30, 400000", "[30, -400000"));
  EXPECT_NE(msg.find("airframe.wing.sections.rows[1][1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ei_beam"), std::string::npos) << msg;
  EXPECT_NE(msg.find("case.yaml:"), std::string::npos) << msg;
}

TEST(AirframeInput, MissingPylonSpringIsNamed) {
  const auto msg = input_error(with(kGoodCase, "    pitch_spring: PITCH\n", ""));
  EXPECT_NE(msg.find("airframe.pylon.pitch_spring"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'rigid'"), std::string::npos) << msg;
}

TEST(AirframeInput, WeightAndMassTogetherIsAnError) {
  const auto msg = input_error(with(with(kGoodCase, "PITCH", "rigid"), "weight: 8.8", "weight: 8.8\n    mass: 0.02"));
  EXPECT_NE(msg.find("airframe.pylon.mass"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not both"), std::string::npos) << msg;
}

TEST(AirframeInput, UnknownKeyIsReported) {
  const auto msg = input_error(with(with(kGoodCase, "PITCH", "rigid"), "z_p: 7.1", "zp: 7.1"));
  EXPECT_NE(msg.find("airframe.pylon.zp"), std::string::npos) << msg;
}

TEST(AirframeInput, PylonIncidenceReadsInDegreesAndIsRangeChecked) {
  // incidence_deg is an angle: the same in every unit system; beyond +-30 deg it is named with file:line:key
  const auto c = io::parse_airframe_case(with(with(kGoodCase, "PITCH", "rigid"), "z_p: 7.1", "z_p: 7.1\n    incidence_deg: -5"),
                                         "case.yaml");
  EXPECT_NEAR(c.model.pylon.incidence, -5.0 * kDegToRad, 1e-15);
  EXPECT_EQ(io::parse_airframe_case(with(kGoodCase, "PITCH", "rigid"), "case.yaml").model.pylon.incidence, 0.0);
  const auto msg = input_error(with(with(kGoodCase, "PITCH", "rigid"), "z_p: 7.1", "z_p: 7.1\n    incidence_deg: 40"));
  EXPECT_NE(msg.find("case.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("airframe.pylon.incidence_deg"), std::string::npos) << msg;
  // the aircraft model carries it both ways, and model::validate names it
  model::Aircraft a;
  assembly::fill_from(a, c.model);
  EXPECT_EQ(a.pylon.incidence, c.model.pylon.incidence);
  EXPECT_EQ(assembly::airframe_model(a).pylon.incidence, c.model.pylon.incidence);
  auto bad = a;
  bad.pylon.incidence = 0.6;
  EXPECT_NE(model::validate(bad).format().find("pylon.incidence"), std::string::npos);
}

TEST(AirframeFuselage, AircraftModelCarriesTheElasticFuselageAndValidatesIt) {
  // airframe model -> model::Aircraft -> airframe model: the same modes bit for bit; model::validate lists
  // every problem of an elastic fuselage at once.
  AirframeModel m = wing_on_fuselage(50.0, RootCondition::free_free_symmetric);
  m.elastic_fuselage.empennage_mass = 80.0;
  m.elastic_fuselage.empennage_station = kFusFront + kFusLength;
  model::Aircraft a;
  assembly::fill_from(a, m);
  EXPECT_TRUE(a.fuselage.elastic.present());
  EXPECT_EQ(model::validate(a).format().find("fuselage"), std::string::npos) << model::validate(a).format();  // (no rotor)
  const AirframeModel back = assembly::airframe_model(a);
  AirframeOptions opt;
  opt.mode_count = 3;
  opt.element_count = 1;
  const auto r0 = airframe_modes_at(m, opt, 0.0), r1 = airframe_modes_at(back, opt, 0.0);
  ASSERT_EQ(r0.modes.size(), r1.modes.size());
  for (std::size_t k = 0; k < r0.modes.size(); ++k) EXPECT_EQ(r0.modes[k].frequency, r1.modes[k].frequency);
  EXPECT_EQ(modes_key(m, opt, 0.0), modes_key(back, opt, 0.0));
  a.fuselage.elastic.wing_station = 100.0;
  a.fuselage.elastic.sections.column[model::column::ei_lateral][1] = -1.0;
  a.fuselage.mass = 5.0;
  const auto report = model::validate(a).format();
  EXPECT_NE(report.find("fuselage.elastic.wing_station"), std::string::npos) << report;
  EXPECT_NE(report.find("fuselage.elastic.sections.ei_lateral[1]"), std::string::npos) << report;
  EXPECT_NE(report.find("fuselage.mass"), std::string::npos) << report;
}

namespace {
// A free-free case with an elastic fuselage; U is the unit system, the numbers are in its units.
std::string elastic_case(const std::string& units) {
  return "units: " + units + R"(
airframe:
  wing:
    length: 30
    root: free_free_antisymmetric
    sections:
      columns: [span, ei_beam, ei_chord, gj, weight_per_length]
      rows:
        - [0, 400000, 1000000, 300000, 0.1]
        - [30, 400000, 1000000, 300000, 0.1]
  fuselage:
    elastic:
      sections:
        columns: [station, ei_vertical, ei_lateral, weight_per_length, roll_inertia]
        rows:
          - [10, 2000000, 3000000, 0.5, 0.01]
          - [110, 2000000, 3000000, 0.5, 0.01]
      wing_station: 60
      crew_station: 15
      cg_station: 62
      empennage: {station: 105, weight: 3, pitch_inertia: 0.2, yaw_inertia: 0.3}
  pylon:
    weight: 8.8
    z_p: 7.1
    pitch_inertia: 0.77
    pitch_spring: rigid
    yaw_spring: rigid
  hub:
    mast_length: 10
)";
}
}  // namespace

TEST(AirframeInput, ElasticFuselageReadsInEveryUnitSystem) {
  // Length, stiffness, weight per length, roll inertia per length, weight and inertia converted by the unit
  // system's factors (in-lbf-s: 0.0254 m, 4.4482216152605 N; ft-lbf-s: 0.3048 m; SI: as given).
  for (const auto& [units, len] : {std::pair<std::string, double>{"in-lbf-s", 0.0254}, {"ft-lbf-s", 0.3048},
                                   {"SI", 1.0}}) {
    const double force = units == "SI" ? 1.0 : kNewtonsPerPoundForce;
    const auto c = io::parse_airframe_case(elastic_case(units), "case.yaml");
    const auto& f = c.model.elastic_fuselage;
    ASSERT_TRUE(f.present()) << units;
    ASSERT_EQ(f.stations.size(), 2u);
    EXPECT_NEAR(f.stations[1], 110 * len, 1e-12) << units;
    EXPECT_NEAR(f.wing_station, 60 * len, 1e-12) << units;
    EXPECT_NEAR(f.crew_station, 15 * len, 1e-12) << units;
    EXPECT_NEAR(f.cg_station, 62 * len, 1e-12) << units;
    EXPECT_NEAR(f.empennage_station, 105 * len, 1e-12) << units;
    EXPECT_NEAR(f.sections[0].ei_vertical / (2e6 * force * len * len), 1.0, 1e-12) << units;
    EXPECT_NEAR(f.sections[0].ei_lateral / (3e6 * force * len * len), 1.0, 1e-12) << units;
    EXPECT_NEAR(f.sections[0].mass_per_length / (0.5 * force / len / kStandardGravity), 1.0, 1e-12) << units;
    EXPECT_NEAR(f.sections[0].roll_inertia / (0.01 * force), 1.0, 1e-12) << units;  // F s^2
    EXPECT_NEAR(f.empennage_mass / (3 * force / kStandardGravity), 1.0, 1e-12) << units;
    EXPECT_NEAR(f.empennage_yaw_inertia / (0.3 * force * len), 1.0, 1e-12) << units;  // F s^2 L
    EXPECT_EQ(c.model.fuselage.mass, 0.0);
  }
}

TEST(AirframeInput, ElasticFuselageProblemsAreAllNamed) {
  // all at once: a station outside, an unknown key, a rigid key beside elastic, a negative stiffness
  const auto msg = input_error(with(with(with(with(elastic_case("in-lbf-s"), "wing_station: 60", "wing_station: 250"),
                                              "cg_station: 62", "cg_station: 62\n      crew_stn: 1"),
                                         "  fuselage:\n", "  fuselage:\n    weight: 100\n"),
                                    "[110, 2000000", "[110, -2000000"));
  EXPECT_NE(msg.find("airframe.fuselage.elastic.wing_station"), std::string::npos) << msg;
  EXPECT_NE(msg.find("within the fuselage stations [10, 110]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("airframe.fuselage.elastic.crew_stn"), std::string::npos) << msg;
  EXPECT_NE(msg.find("airframe.fuselage.weight"), std::string::npos) << msg;
  EXPECT_NE(msg.find("airframe.fuselage.elastic.sections.rows[1][1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("case.yaml:"), std::string::npos) << msg;
  // a cantilevered wing has no fuselage at all
  const auto cant = input_error(with(elastic_case("SI"), "root: free_free_antisymmetric", "root: cantilever"));
  EXPECT_NE(cant.find("airframe.fuselage"), std::string::npos) << cant;
}

TEST(AirframeInput, FreePylonPitchIsAMechanismNamedInTheError) {
  // pitch_spring 0: the pylon pitches freely on the wing tip, K is singular.
  const auto c = io::parse_airframe_case(with(kGoodCase, "PITCH", "0"), "case.yaml");
  try {
    (void)airframe_modes(c.model, c.options);
    FAIL() << "singular stiffness not detected";
  } catch (const SolverError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mechanism in joint 'pylon attachment' pylon pitch"), std::string::npos) << msg;
    EXPECT_NE(msg.find("pylon.pitch_spring"), std::string::npos) << msg;
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
