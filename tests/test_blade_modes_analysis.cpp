// Blade-mode analysis: Myklestad against finite elements on the semispan blade, eq. 53 effective masses,
// and the semispan model's zero-rpm frequencies against Table I-VII of the report.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>

#include "analysis/modes/blade_modes.hpp"
#include "io/blade_input.hpp"
#include "io/case_root.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using structure::BladeModes;

namespace {

rotor::RotorModel load_rotor(const std::string& example) {
  auto oc = io::open_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/" + example);
  rotor::RotorModel r;
  {
    CaseNode root = oc.root();
    io::accept_other_sections(root);
    CaseNode rn = root.child("rotor");
    r = io::read_rotor(rn);
  }
  oc.diagnostics().throw_if_any();
  return r;
}

structure::BladeStructure uniform_blade(double length, double m, double ei, double gj, double inertia) {
  structure::BladeStructure b;
  structure::BladeSection s;
  s.mass_per_length = m;
  s.ei_flap = ei;
  s.ei_lag = 30.0 * ei;
  s.gj = gj;
  s.torsional_inertia = inertia;
  b.table.radius = {0.0};
  b.table.sections = {s};
  b.table.tip_radius = length;
  return b;
}

double hz(double w) { return w / (2.0 * kPi); }

}  // namespace

// Both solvers discretise the same continuous model (docs/THEORY.md (Blade structural model)); Myklestad at
// 80 segments and finite elements at 40 (both with ends on the 5 %R property steps) are each converged to ~0.05 % on smooth blades. The semispan blade's
// properties jump at segment edges (step table), which the two discretisations sample differently
// (lumped at segment centres vs exact Gauss integration), so 1 % is the agreement asked of them.
TEST(BladeModesAnalysis, SemispanMyklestadAgreesWithFiniteElements) {
  constexpr double kCrossTol = 0.01;
  // A zero-frequency rigid rotation: the FE's zero eigenvalue carries round-off of order sqrt(eps) times the
  // highest element frequency (about 3e-3 rad/s here); 1e-4 of the next mode's frequency bounds it.
  constexpr double kZeroModeShare = 1e-4;
  const auto rotor = load_rotor("semispan/blade.yaml");
  structure::BladeModalOptions mk{6, 80, 0};
  structure::BladeModalOptions fe{6, 40, 0};  // element ends on the 5 % R steps
  for (double rpm : {0.0, 817.0})
    for (double col_deg : {0.0, 30.0, 60.0})
      for (auto set : {rotor::ModeSet::collective, rotor::ModeSet::cyclic}) {
        const auto blade = rotor.blade_for(set);
        const structure::BladeOperatingPoint p{rpm * kRpmToRadPerSec, col_deg * kDegToRad, rotor.precone};
        const auto a = analysis::solve_blade_modes(blade, p, mk, analysis::BladeSolverChoice::myklestad);
        const auto b = analysis::solve_blade_modes(blade, p, fe, analysis::BladeSolverChoice::finite_element);
        ASSERT_EQ(a.modes.size(), b.modes.size());
        for (std::size_t k = 0; k < a.modes.size(); ++k) {
          const double fa = a.modes[k].frequency;
          const double fb = b.modes[k].frequency;
          SCOPED_TRACE(::testing::Message() << rotor::to_string(set) << " " << rpm << " rpm " << col_deg
                                            << " deg mode " << k + 1 << ": myklestad " << hz(fa) << " Hz, fe "
                                            << hz(fb) << " Hz");
          const double next = b.modes[std::min(k + 1, b.modes.size() - 1)].frequency;
          if (std::abs(fb) < kZeroModeShare * next) {
            EXPECT_LT(std::abs(fa), kZeroModeShare * next);
          } else {
            EXPECT_NEAR(fa / fb, 1.0, kCrossTol);
          }
        }
      }
}

// A cantilever bending mode normalised to unit tip deflection has generalised mass m L / 4 exactly
// (integral of phi^2 for every cantilever eigenfunction; e.g. Blevins, Formulas for Natural Frequency and
// Mode Shape, table 8-1). The finite-element stations include the tip, and the tributary lumping is second
// order in the element size: 0.5 % with 40 elements.
TEST(BladeModesAnalysis, EffectiveMassOfCantileverModesIsQuarterMass) {
  constexpr double kLumpTol = 5e-3;
  const double L = 5.0;
  const double m = 8.0;
  const auto blade = uniform_blade(L, m, 2.0e5, 1.0e7, 0.01);
  const structure::BladeOperatingPoint p{0.0, 0.0, 0.0};
  const auto modes = analysis::solve_blade_modes(blade, p, {6, 40, 0}, analysis::BladeSolverChoice::finite_element);
  int flap_modes = 0;
  for (const auto& mode : modes.modes) {
    if (mode.dominant != "flap") continue;
    const double me = analysis::effective_mass(modes, mode, blade, 0.0);
    EXPECT_NEAR(me / (m * L / 4.0), 1.0, kLumpTol) << "flap mode at " << hz(mode.frequency) << " Hz";
    ++flap_modes;
  }
  EXPECT_GE(flap_modes, 3);
}

// Rigid flap of a hinged blade: shape r/R, so m_e = integral m (r/R)^2 dr = m R / 3 (= I_beta / R^2).
// Myklestad samples the shape at segment centres normalised to the outermost centre (h/2 inboard of the
// tip), which raises m_e by about (1 + h/(2R))^2 - 1 = 1 % at 100 segments: tolerance 1.5 %.
TEST(BladeModesAnalysis, EffectiveMassOfRigidFlapIsFlapInertiaOverRadiusSquared) {
  constexpr double kCentreSamplingTol = 1.5e-2;
  const double R = 4.0;
  const double m = 6.0;
  auto blade = uniform_blade(R, m, 5.0e5, 1.0e7, 0.01);
  blade.root.flap = structure::RootBending::pinned;
  const structure::BladeOperatingPoint p{30.0, 0.0, 0.0};
  const auto modes = analysis::solve_blade_modes(blade, p, {3, 100, 0}, analysis::BladeSolverChoice::myklestad);
  ASSERT_NEAR(modes.modes[0].frequency, 30.0, 1e-6);  // rigid flap at 1/rev
  const double me = analysis::effective_mass(modes, modes.modes[0], blade, 0.0);
  EXPECT_NEAR(me / (m * R / 3.0), 1.0, kCentreSamplingTol);
}

// Table I-VII of the report (zero rpm, cps, measured / target). The semispan blade's bending data are Table
// I-II; its radius is derived (0.133 x 19.25 ft) and its chord, torsion and control stiffness are assumed
// (examples/semispan/blade.yaml). Flap frequencies scale as 1/R^2, so a 5 % radius error alone moves them
// 10 %; with the assumed torsion and the lost hub details the honest band is 25 % of the measured value.
// The comparison is printed and recorded in docs/VALIDATION.md; see there for the mode identification.
TEST(BladeModesAnalysis, SemispanZeroRpmFrequenciesAgainstTableI7) {
  constexpr double kReconstructionBand = 0.25;
  const auto rotor = load_rotor("semispan/blade.yaml");
  const structure::BladeOperatingPoint p{0.0, 0.0, rotor.precone};
  const structure::BladeModalOptions opt{8, 80, 0};
  const auto col = analysis::solve_blade_modes(rotor.blade_for(rotor::ModeSet::collective), p, opt,
                                               analysis::BladeSolverChoice::myklestad);
  const auto cyc = analysis::solve_blade_modes(rotor.blade_for(rotor::ModeSet::cyclic), p, opt,
                                               analysis::BladeSolverChoice::myklestad);
  auto flap_modes = [](const BladeModes& ms) {
    std::vector<double> f;
    for (const auto& m : ms.modes)
      if (m.dominant == "flap" && m.frequency > 0) f.push_back(hz(m.frequency));
    return f;
  };
  const auto cf = flap_modes(col);
  const auto yf = flap_modes(cyc);
  ASSERT_GE(cf.size(), 2u);
  ASSERT_GE(yf.size(), 3u);
  struct Row {
    const char* name;
    double computed, measured, target;
  };
  // Collective flap: cantilevered at the yoke (Table I). Cyclic flap: pinned at the gimbal on 2K/N; its first
  // mode is the gimbal flapping on the hub spring (3.3 Hz), which Table I-VII does not list; the table's
  // second and third cyclic modes are the first two elastic pinned modes.
  const Row rows[] = {{"first collective", cf[0], 14.2, 15.2},
                      {"second collective", cf[1], 43.0, 46.8},
                      {"second cyclic", yf[1], 39.2, 42.7},
                      {"third cyclic", yf[2], 88.6, 99.4}};
  for (const auto& r : rows) {
    std::printf("Table I-VII %-18s computed %6.1f Hz  measured %5.1f  target %5.1f  (%+.0f %% of measured)\n", r.name,
                r.computed, r.measured, r.target, 100.0 * (r.computed / r.measured - 1.0));
    EXPECT_NEAR(r.computed / r.measured, 1.0, kReconstructionBand) << r.name;
  }
  std::printf("gimbal flapping on the hub spring (not in Table I-VII): %.2f Hz\n", yf[0]);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
