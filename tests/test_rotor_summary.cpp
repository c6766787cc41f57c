// Rotor summary quantities (Lock number, solidity, disc loading, tip speed) against their definitions by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/units.hpp"
#include "io/blade_input.hpp"
#include "assembly/rotor_summary.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;

namespace {
constexpr double kRoundoff = 1e-12;  // relative: a few Gauss sums

// A uniform blade: m = 10 kg/m, c = 0.5 m, R = 5 m, three blades; stations at 0, 2 and 5 m (linear table).
rotor::RotorModel uniform_blade(rotor::RotorType type, double root) {
  rotor::RotorModel m;
  m.type = type;
  m.blade_count = 3;
  m.blade.root.radius = root;
  auto& t = m.blade.table;
  t.tip_radius = 5.0;
  for (double r : {0.0, 2.0, 5.0}) {
    structure::BladeSection s;
    s.mass_per_length = 10.0;
    s.chord = 0.5;
    s.ei_flap = s.ei_lag = s.gj = 1e5;
    t.radius.push_back(r);
    t.sections.push_back(s);
  }
  return m;
}
}  // namespace

// Uniform blade from the shaft: I_b = m R^3 / 3, gamma = rho a c R^4 / I_b = 3 rho a c R / m,
// sigma = N c / (pi R), DL = W / (2 pi R^2), V_tip = Omega R.
TEST(RotorSummary, UniformGimballedBladeMatchesTheDefinitionsByHand) {
  auto m = uniform_blade(rotor::RotorType::gimballed, 0.0);
  m.design_gross_weight = 1.0e5;
  const auto s = assembly::rotor_summary(m, 1.0, {30.0, 0.0});
  EXPECT_NEAR(s.flap_inertia, 10.0 * 125.0 / 3.0, kRoundoff * 417.0);
  EXPECT_NEAR(s.lock_chord, 0.5, kRoundoff);
  EXPECT_NEAR(s.lock_number_sea_level, 3.0 * 1.225 * 5.7 * 0.5 * 5.0 / 10.0, kRoundoff * 5.0);  // 5.236875
  EXPECT_NEAR(s.lock_number, 3.0 * 1.0 * 5.7 * 0.5 * 5.0 / 10.0, kRoundoff * 5.0);             // at rho = 1
  EXPECT_NEAR(s.solidity, 3.0 * 0.5 / (kPi * 5.0), kRoundoff);
  EXPECT_NEAR(s.blade_mass, 50.0, kRoundoff * 50.0);
  EXPECT_NEAR(s.disc_loading, 1.0e5 / (2.0 * kPi * 25.0), kRoundoff * 700.0);
  ASSERT_EQ(s.tip_speeds.size(), 2U);
  EXPECT_NEAR(s.tip_speeds[0], 150.0, kRoundoff * 150.0);
  EXPECT_EQ(s.tip_speeds[1], 0.0);
  // no weight given: no disc loading
  EXPECT_EQ(assembly::rotor_summary(uniform_blade(rotor::RotorType::gimballed, 0.0), 0.0, {}).disc_loading, 0.0);
}

// Articulated blade, hinge at e = 1 m, elastic and aerodynamic blade from the hinge: I_b = m (R - e)^3 / 3
// about the hinge, c_L = c (1 - (e/R)^4) (the chord moment from e), sigma = N c (1 - (e/R)^3) / (pi R).
TEST(RotorSummary, HingedBladeFlapsAboutItsHinge) {
  const auto m = uniform_blade(rotor::RotorType::articulated, 1.0);
  const auto s = assembly::rotor_summary(m, 0.0, {});
  const double e = 1.0, R = 5.0;
  EXPECT_EQ(s.flap_axis_radius, e);
  EXPECT_NEAR(s.flap_inertia, 10.0 * std::pow(R - e, 3) / 3.0, kRoundoff * 214.0);
  EXPECT_NEAR(s.lock_chord, 0.5 * (1.0 - std::pow(e / R, 4)), kRoundoff);
  EXPECT_NEAR(s.lock_number, 1.225 * 5.7 * s.lock_chord * std::pow(R, 4) / s.flap_inertia, kRoundoff * 10.0);
  EXPECT_NEAR(s.solidity, 3.0 * 0.5 * (1.0 - std::pow(e / R, 3)) / (kPi * R), kRoundoff);
}

// The D270A example: 4.86 from scripts/make_blade_examples.py, which integrates the same rows on its own
// with the full 40-in chord (here c_L = 39.993 in: the root cutout inboard of STA 34.25 is left out, 2e-4);
// disc loading 66,000 lb / (2 x 1963.5 sq ft) = 16.81 psf (the report's 16.8, Table VII).
TEST(RotorSummary, D270AExampleLockNumberAndDiscLoading) {
  const auto c = io::load_blade_modes_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/d270a/blade.yaml");
  const auto s = assembly::rotor_summary(c.rotor, 0.0, {225.0 * kRpmToRadPerSec});
  EXPECT_NEAR(s.lock_number, 4.86, 0.005);
  EXPECT_NEAR(s.disc_loading * 0.3048 * 0.3048 / 4.4482216152605, 16.81, 0.005);
  EXPECT_NEAR(s.solidity, 3.0 * 40.0 / (kPi * 300.0) * (1.0 - std::pow(34.25 / 300.0, 3)), 1e-6);
  EXPECT_NEAR(s.tip_speeds[0] / 0.3048, 589.05, 0.01);  // 225 rpm x 25 ft
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
