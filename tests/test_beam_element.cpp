// Space-frame beam element: closed-form beam solutions, symmetry, rigid-body modes, frame invariance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "structure/beam_element.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::structure;

namespace {

// Roots of cos(bL) cosh(bL) = -1 (cantilever; Blevins 1979, Formulas for Natural Frequency, Table 8-1).
constexpr double kBetaL1 = 1.87510406871196;
constexpr double kBetaL2 = 4.69409113297418;
// With consistent mass, 20 cubic elements put the first two bending modes within 1e-5 and the linear
// (torsion, axial) elements within (k h)^2 / 24 = 2.6e-4 of the exact value (k h = pi / 40). Lumped mass
// converges as h^2 from below (second bending -0.4 % at 20 elements), so it gets 60 elements (-0.044 %).
// Both inside the brief's 0.1 %.
constexpr double kModalFrequencyTolerance = 1e-3;
// Cubic Hermite elements reproduce the cubic static deflection of a tip-loaded uniform beam exactly; only
// round-off remains.
constexpr double kRoundOff = 1e-10;

const BeamStiffness kSection{2.0e8, 3.0e5, 4.0e5, 9.0e5};  // EA, GJ, EI_y, EI_z [SI]
constexpr double kMassPerLength = 12.0;                    // [kg/m]
constexpr double kPolarInertia = 0.3;                      // [kg m]
constexpr double kLength = 3.0;                            // [m]

SectionMass test_section_mass() {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  j(0, 0) = kPolarInertia;  // torsion only: no rotary inertia in bending (Euler-Bernoulli)
  return rigid_section_mass(kMassPerLength, Eigen::Vector3d::Zero(), j);
}

// Cantilever of n elements along `dir` from the origin; local y from `ref`.
FrameModel cantilever(int n, const Eigen::Vector3d& dir, const Eigen::Vector3d& ref, MassModel mm) {
  FrameModel f;
  const Eigen::Vector3d e = dir.normalized();
  int prev = f.add_node(Eigen::Vector3d::Zero(), "root");
  for (int d = 0; d < 6; ++d) f.fix(prev, d);
  for (int i = 1; i <= n; ++i) {
    const int node = f.add_node(e * (kLength * i / n), "n" + std::to_string(i));
    f.add_beam(prev, node, kSection, test_section_mass(), ref, mm, "e" + std::to_string(i));
    prev = node;
  }
  return f;
}

std::vector<double> sorted_frequencies(const FrameModel& f, int count) {
  const auto modes = frame_normal_modes(f.assemble(), count);
  std::vector<double> w;
  for (Eigen::Index i = 0; i < modes.omega_squared.size(); ++i) w.push_back(std::sqrt(modes.omega_squared(i)));
  return w;
}

bool has_close(const std::vector<double>& w, double target, double rel) {
  for (double x : w)
    if (std::abs(x / target - 1.0) < rel) return true;
  return false;
}

}  // namespace

TEST(BeamElement, StiffnessIsSymmetricAndSumOfParts) {
  const Matrix12 k = beam_local_stiffness(kSection, kLength);
  EXPECT_LT((k - k.transpose()).norm(), kRoundOff * k.norm());
  Matrix12 sum = Matrix12::Zero();
  for (auto p : {BeamStiffnessPart::axial, BeamStiffnessPart::torsion, BeamStiffnessPart::bending_y,
                 BeamStiffnessPart::bending_z})
    sum += beam_local_stiffness_part(kSection, kLength, p);
  EXPECT_LT((k - sum).norm(), kRoundOff * k.norm());
}

TEST(BeamElement, RigidBodyMotionsOfAFreeElementHaveNoStrainEnergy) {
  // An arbitrarily oriented element: u = t + theta x r at each node, rotation theta, must give K u = 0.
  const Eigen::Vector3d xi(0.3, -1.2, 0.5), xj(2.1, 0.4, -0.7);
  const Eigen::Matrix3d axes = beam_axes(xi, xj, Eigen::Vector3d(0.2, 0.1, 1.0));
  const Matrix12 t = beam_transformation(axes);
  const Matrix12 kg = t.transpose() * beam_local_stiffness(kSection, (xj - xi).norm()) * t;
  for (int m = 0; m < 6; ++m) {
    Eigen::Vector3d tr = Eigen::Vector3d::Zero(), th = Eigen::Vector3d::Zero();
    if (m < 3) tr(m) = 1.0; else th(m - 3) = 1.0;
    Eigen::Matrix<double, 12, 1> u;
    u << tr + th.cross(xi), th, tr + th.cross(xj), th;
    EXPECT_LT((kg * u).norm(), kRoundOff * kg.norm() * u.norm()) << "rigid mode " << m;
  }
}

TEST(BeamElement, AxesAreOrthonormalAndRightHanded) {
  const Eigen::Matrix3d r = beam_axes(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0, 0, 1));
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), kRoundOff);
  EXPECT_NEAR(r.determinant(), 1.0, kRoundOff);
}

TEST(BeamElement, TipLoadDeflectionIsExactForOneCubicElement) {
  // delta = P L^3 / (3 EI) and tip slope P L^2 / (2 EI) (Timoshenko & Gere, cantilever with end load).
  for (int plane = 0; plane < 2; ++plane) {
    FrameModel f = cantilever(1, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), MassModel::lumped);
    const auto sys = f.assemble();
    Eigen::VectorXd load = Eigen::VectorXd::Zero(6);
    const double p = 1000.0;
    load(plane == 0 ? 1 : 2) = p;  // local y (EI_z) or local z (EI_y)
    const Eigen::VectorXd u = sys.stiffness.ldlt().solve(load);
    const double ei = plane == 0 ? kSection.ei_z : kSection.ei_y;
    const double expected = p * std::pow(kLength, 3) / (3 * ei);
    EXPECT_NEAR(u(plane == 0 ? 1 : 2), expected, kRoundOff * expected);
    const double slope = p * kLength * kLength / (2 * ei);
    EXPECT_NEAR(plane == 0 ? u(5) : -u(4), slope, kRoundOff * slope);
  }
  // torsion and axial are exact for the linear elements too: T L / GJ, P L / EA
  FrameModel f = cantilever(1, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), MassModel::lumped);
  const auto sys = f.assemble();
  Eigen::VectorXd load = Eigen::VectorXd::Zero(6);
  load(0) = 5000.0;
  load(3) = 200.0;
  const Eigen::VectorXd u = sys.stiffness.ldlt().solve(load);
  EXPECT_NEAR(u(0), 5000.0 * kLength / kSection.ea, kRoundOff * u(0));
  EXPECT_NEAR(u(3), 200.0 * kLength / kSection.gj, kRoundOff * u(3));
}

TEST(BeamElement, UniformCantileverFrequenciesMatchClosedForms) {
  const double m = kMassPerLength, L = kLength;
  std::vector<double> exact;
  for (double bl : {kBetaL1, kBetaL2}) {
    exact.push_back(bl * bl * std::sqrt(kSection.ei_y / (m * std::pow(L, 4))));
    exact.push_back(bl * bl * std::sqrt(kSection.ei_z / (m * std::pow(L, 4))));
  }
  exact.push_back(kPi / (2 * L) * std::sqrt(kSection.gj / kPolarInertia));  // torsion
  exact.push_back(kPi / (2 * L) * std::sqrt(kSection.ea / m));              // axial
  for (auto mm : {MassModel::consistent, MassModel::lumped}) {
    FrameModel f = cantilever(mm == MassModel::consistent ? 20 : 60, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), mm);
    const auto w = sorted_frequencies(f, 30);
    for (double x : exact)
      EXPECT_TRUE(has_close(w, x, kModalFrequencyTolerance))
          << "closed-form " << x << " rad/s not found, mass model " << static_cast<int>(mm);
  }
}

TEST(BeamElement, SweptRotatedCantileverHasTheSameFrequencies) {
  // Frame invariance: the spectrum cannot depend on the orientation of the beam in space.
  const auto w0 = sorted_frequencies(cantilever(8, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                                MassModel::consistent), 12);
  const Eigen::Vector3d dir(std::cos(0.3) * std::cos(0.1), -std::sin(0.3), std::sin(0.1) * 0.7);
  const Eigen::Vector3d ref = Eigen::Vector3d(0.2, 0.9, -0.4).cross(dir);
  // The section's EI_y, EI_z are tied to the local axes, which the reference vector fixes; any reference
  // not parallel to the axis gives the same beam, only placed differently in space.
  const auto w1 = sorted_frequencies(cantilever(8, dir, ref, MassModel::consistent), 12);
  ASSERT_EQ(w0.size(), w1.size());
  for (std::size_t i = 0; i < w0.size(); ++i) EXPECT_NEAR(w1[i], w0[i], kRoundOff * 1e2 * w0[i]) << i;
}

TEST(BeamElement, TipMassOnMasslessCantilever) {
  // omega = sqrt(3 EI / (L^3 M)): the one-element tip stiffness is exact (cubic deflection).
  FrameModel f;
  const int a = f.add_node(Eigen::Vector3d::Zero(), "root");
  const int b = f.add_node(Eigen::Vector3d(kLength, 0, 0), "tip");
  for (int d = 0; d < 6; ++d) f.fix(a, d);
  f.add_beam(a, b, kSection, SectionMass::Zero(), Eigen::Vector3d(0, 1, 0), MassModel::lumped, "beam");
  const double tip_mass = 40.0;
  f.add_point_mass(b, tip_mass, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
  const auto modes = frame_normal_modes(f.assemble(), 3);
  std::vector<double> w;
  for (Eigen::Index i = 0; i < modes.omega_squared.size(); ++i) w.push_back(std::sqrt(modes.omega_squared(i)));
  const double wy = std::sqrt(3 * kSection.ei_y / (std::pow(kLength, 3) * tip_mass));
  const double wz = std::sqrt(3 * kSection.ei_z / (std::pow(kLength, 3) * tip_mass));
  EXPECT_TRUE(has_close(w, wy, kRoundOff * 1e3));
  EXPECT_TRUE(has_close(w, wz, kRoundOff * 1e3));
}

TEST(BeamElement, ZeroLengthAndBadStiffnessAreNamed) {
  FrameModel f;
  const int a = f.add_node(Eigen::Vector3d(1, 2, 3), "root");
  const int b = f.add_node(Eigen::Vector3d(1, 2, 3), "tip");
  try {
    f.add_beam(a, b, kSection, SectionMass::Zero(), Eigen::Vector3d(0, 1, 0), MassModel::lumped, "wing 3");
    FAIL() << "zero-length element accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("beam 'wing 3'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("zero length"), std::string::npos) << e.what();
  }
  const int c = f.add_node(Eigen::Vector3d(2, 2, 3), "c");
  BeamStiffness bad = kSection;
  bad.gj = -1.0;
  try {
    f.add_beam(a, c, bad, SectionMass::Zero(), Eigen::Vector3d(0, 1, 0), MassModel::lumped, "wing 4");
    FAIL() << "negative GJ accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("beam 'wing 4': GJ must be > 0"), std::string::npos) << e.what();
  }
}

TEST(BeamElement, MechanismIsNamed) {
  // A free hinge (release with no spring) at the tip of a cantilever carrying a mass: a mechanism.
  FrameModel f = cantilever(2, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), MassModel::lumped);
  const int tip = f.node_count() - 1;
  const int p = f.add_node(f.nodes()[tip].position, "pylon");
  f.add_joint(tip, p, {{Eigen::Vector3d(0, 1, 0), 0.0, "pitch"}}, "attachment");
  f.add_point_mass(p, 5.0, Eigen::Vector3d(0.3, 0, 0), Eigen::Matrix3d::Identity());
  try {
    (void)frame_normal_modes(f.assemble(), 3);
    FAIL() << "mechanism not detected";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("mechanism in joint 'attachment' pitch"), std::string::npos) << e.what();
  }
}

TEST(BeamElement, StaticCondensationReproducesTipStiffness) {
  // Condensing a 4-element cantilever onto its tip deflection gives 3 EI / L^3 exactly.
  FrameModel f = cantilever(4, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), MassModel::lumped);
  const auto sys = f.assemble();
  const int tip_w = static_cast<int>(sys.stiffness.rows()) - 6 + 2;
  const auto c = static_condensation(sys.stiffness, {tip_w});
  const double expected = 3 * kSection.ei_y / std::pow(kLength, 3);
  EXPECT_NEAR(c.reduced(0, 0), expected, 1e-8 * expected);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
