// Mode tracking by eigenvector correlation through a frequency crossing, and mode naming.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aero/theodorsen.hpp"
#include "analysis/flutter/k_method.hpp"
#include "analysis/flutter/pk_method.hpp"
#include "core/units.hpp"
#include "flutter_test_models.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;

// A plunging strip (mass 5 pi rho b^2, in-vacuo 1 rad/s) whose k-method frequency rises from 0.93 to 1.6 rad/s
// as k falls (its apparent mass pi rho b^2 (1 + 2G/k) shrinks), and a structural coordinate without air
// load at 1.15 rad/s, joined by a mass coupling eps sqrt(m1 m2). The curves cross near k = 0.16.
constexpr double kStructureFrequency = 1.15;

FlutterModel crossing_model(double eps) {
  const double rho = 1.0, b = 1.0;
  const double m1 = 5.0 * ff::kPi * rho * b * b, m2 = 10.0;
  FlutterModelData d;
  d.mass.resize(2, 2);
  d.mass << m1, eps * std::sqrt(m1 * m2), eps * std::sqrt(m1 * m2), m2;
  d.stiffness = Eigen::Vector2d(m1, m2 * kStructureFrequency * kStructureFrequency).asDiagonal();
  AeroStrip s;
  s.section.semichord = b;
  s.section.width = 1.0;
  s.section.elastic_axis = 0.0;
  s.motion = Eigen::MatrixXd::Zero(2, 2);
  s.motion(0, 0) = 1.0;  // coordinate 1 plunges the strip; coordinate 2 does not move it
  d.strips = {s};
  d.reference_semichord = b;
  d.dof_labels = {"plunge", "structure"};
  return FlutterModel(std::move(d));
}

std::vector<double> sweep() {
  std::vector<double> k;
  for (int i = 0; i < 120; ++i) k.push_back(2.0 * std::pow(0.08 / 2.0, i / 119.0));
  return k;
}

const TrackedMode& by_name(const FlutterResult& r, const std::string& name) {
  for (const auto& m : r.modes)
    if (m.name == name) return m;
  throw std::runtime_error("no mode " + name);
}

TEST(FlutterTracking, UncoupledCurvesFollowTheirClosedForms) {
  KMethodOptions o;
  o.density = 1.0;
  o.reduced_frequencies = sweep();
  const auto r = solve_k_method(crossing_model(0.0), o);
  ASSERT_EQ(r.modes.size(), 2u);
  const auto& plunge = by_name(r, "plunge");
  const auto& structure = by_name(r, "structure");
  // Uncoupled: lambda = (m1 + pi rho b^2 (1 - 2iC/k)) / K1, so omega^2 = 5 / (6 + 2G/k) and
  // g = -(2F/k) / (6 + 2G/k); the structural root stays at 1.15 rad/s with g = 0. Round-off only.
  constexpr double kExactTol = 1e-9;
  for (std::size_t i = 0; i < o.reduced_frequencies.size(); ++i) {
    const double k = o.reduced_frequencies[i];
    const auto c = ff::aero::theodorsen(k);
    const double den = 6.0 + 2.0 * c.imag() / k;
    EXPECT_NEAR(plunge.points[i].frequency, std::sqrt(5.0 / den), kExactTol) << k;
    EXPECT_NEAR(plunge.points[i].damping, -(2.0 * c.real() / k) / den, kExactTol) << k;
    EXPECT_NEAR(structure.points[i].frequency, kStructureFrequency, kExactTol) << k;
  }
  // The frequency order swaps: sorting by frequency would exchange the curves at the crossing.
  EXPECT_LT(plunge.points.front().frequency, structure.points.front().frequency);
  EXPECT_GT(plunge.points.back().frequency, structure.points.back().frequency);
}

TEST(FlutterTracking, CoupledCurvesStayOnTheirBranchesThroughTheCrossing) {
  KMethodOptions o;
  o.density = 1.0;
  o.reduced_frequencies = sweep();
  const auto r = solve_k_method(crossing_model(0.05), o);
  const auto& structure = by_name(r, "structure");
  const auto& plunge = by_name(r, "plunge");
  // Far from the crossing a 5 % mass coupling moves the structural root by O(eps^2) only; 3 % is generous
  // and far below the 38 % jump a branch swap would show at the ends of the sweep.
  constexpr double kBranchTol = 0.03;
  EXPECT_NEAR(structure.points.front().frequency, kStructureFrequency, kBranchTol * kStructureFrequency);
  EXPECT_NEAR(structure.points.back().frequency, kStructureFrequency, kBranchTol * kStructureFrequency);
  // Continuity: no step larger than the sweep itself produces (k ratio 1.03 moves omega by < 2 %).
  constexpr double kStepTol = 0.02;
  for (std::size_t i = 0; i + 1 < structure.points.size(); ++i) {
    EXPECT_NEAR(structure.points[i + 1].frequency, structure.points[i].frequency, kStepTol * structure.points[i].frequency) << i;
    EXPECT_NEAR(plunge.points[i + 1].frequency, plunge.points[i].frequency, kStepTol * plunge.points[i].frequency) << i;
  }
  EXPECT_LT(plunge.points.front().frequency, structure.points.front().frequency);
  EXPECT_GT(plunge.points.back().frequency, structure.points.back().frequency);
}

// p-k through the same crossing (5 % coupling: the shapes veer): the later iterates at each airspeed followed by
// Newton's method give the roots of MAC matching at every iterate, to round-off, in as many iterations.
TEST(FlutterTracking, PkNewtonFollowPicksTheRootsOfMacAtEveryIterate) {
  PkOptions o;
  o.density = 1.0;
  for (int i = 1; i <= 60; ++i) o.velocities.push_back(0.4 * i);
  const auto model = crossing_model(0.05);
  const auto follow = solve_pk_method(model, o);
  o.follow_by_newton = false;
  const auto every = solve_pk_method(model, o);
  ASSERT_EQ(follow.modes.size(), every.modes.size());
  EXPECT_EQ(follow.summary.counters.iterations, every.summary.counters.iterations);
  for (std::size_t m = 0; m < every.modes.size(); ++m) EXPECT_EQ(follow.modes[m].name, every.modes[m].name);
  EXPECT_LE(fftest::largest_root_difference(follow, every), 1e-10);  // round-off
}

TEST(FlutterTracking, MacAndAssignment) {
  Eigen::VectorXcd a(2), b(2);
  a << 1.0, 0.0;
  b << std::complex<double>(0.0, 3.0), 0.0;  // same shape, complex scale
  EXPECT_DOUBLE_EQ(mac(a, b), 1.0);
  b << 0.0, 1.0;
  EXPECT_DOUBLE_EQ(mac(a, b), 0.0);
  std::vector<Eigen::VectorXcd> prev{a, b}, cur{b, a};
  EXPECT_EQ(track_by_mac(prev, cur), (std::vector<int>{1, 0}));
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
