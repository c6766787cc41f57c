// Case-file reading: unit conversion on load, and clear errors (file, line, key path, expected, found).
#include <gtest/gtest.h>

#include <string>

#include "io/airframe_input.hpp"
#include "io/blade_input.hpp"
#include "io/case_root.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;

namespace {

const char* kGoodBlade = R"(units: in-lbf-s
rotor:
  type: gimballed
  blade_count: 3
  radius: 30.0
  precone_deg: 3
  hub_restraint: 336
  pitch_control_stiffness: 1000
  blade:
    interpolation: step
    stations: fraction
    sections:
      columns: [r, weight_per_length, ei_flap, ei_lag, gj, torsional_gyration_radius, twist_deg]
      rows:
        - [0.0, 0.0386, 1.0e5, 2.0e5, 5.0e4, 0.5, 0.0]
        - [0.5, 0.0193, 1.0e4, 1.0e5, 2.0e4, 0.5, -10.0]
blade_modes:
  mode_count: 4
  rotor_speed_rpm: [0, 600]
)";

struct Loaded {
  rotor::RotorModel rotor;
  analysis::BladeModesRequest request;
};

Loaded load(const std::string& text) {
  auto oc = io::open_case_text(text, "case.yaml");
  Loaded out;
  {
    CaseNode root = oc.root();
    CaseNode rn = root.child("rotor");
    out.rotor = io::read_rotor(rn);
    CaseNode mn = root.child("blade_modes");
    out.request = io::read_blade_modes_request(mn);
  }
  oc.diagnostics().throw_if_any();
  return out;
}

std::string error_of(const std::string& text) {
  try {
    (void)load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(CaseInput, ConvertsInchPoundToSI) {
  const auto l = load(kGoodBlade);
  const auto& t = l.rotor.blade.table;
  ASSERT_EQ(t.radius.size(), 2u);
  EXPECT_NEAR(t.tip_radius, 30.0 * 0.0254, 1e-12);
  EXPECT_NEAR(t.radius[1], 15.0 * 0.0254, 1e-12);
  // weight 0.0386 lbf/in -> mass 0.0386 * 4.44822 / 0.0254 / 9.80665 kg/m
  EXPECT_NEAR(t.sections[0].mass_per_length, 0.0386 * 4.4482216152605 / 0.0254 / 9.80665, 1e-9);
  EXPECT_NEAR(t.sections[0].ei_flap, 1.0e5 * 4.4482216152605 * 0.0254 * 0.0254, 1e-6);
  // I_f = m k^2
  EXPECT_NEAR(t.sections[1].torsional_inertia, t.sections[1].mass_per_length * std::pow(0.5 * 0.0254, 2), 1e-15);
  EXPECT_NEAR(t.sections[1].twist, -10.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(l.rotor.hub_restraint, 336 * 4.4482216152605 * 0.0254, 1e-9);
  EXPECT_NEAR(l.request.rotor_speeds[1], 600 * 2 * kPi / 60, 1e-12);
  EXPECT_EQ(l.rotor.type, rotor::RotorType::gimballed);
}

TEST(CaseInput, GimbalCyclicFlapSpringIsTwoKOverN) {
  const auto l = load(kGoodBlade);
  const auto cyc = l.rotor.blade_for(rotor::ModeSet::cyclic);
  const auto col = l.rotor.blade_for(rotor::ModeSet::collective);
  EXPECT_EQ(cyc.root.flap, structure::RootBending::pinned);
  EXPECT_EQ(cyc.root.lag, structure::RootBending::cantilevered);
  EXPECT_EQ(col.root.flap, structure::RootBending::cantilevered);
  EXPECT_EQ(col.root.lag, structure::RootBending::pinned);
  EXPECT_NEAR(cyc.root.flap_spring, 2.0 * l.rotor.hub_restraint / 3.0, 1e-12);
}

TEST(CaseInput, MissingKeyNamesFileLineAndPath) {
  const auto msg = error_of(replace(kGoodBlade, "  blade_count: 3\n", ""));
  EXPECT_NE(msg.find("case.yaml:3: rotor.blade_count: expected a whole number in [2, 12], found nothing"),
            std::string::npos)
      << msg;
}

TEST(CaseInput, UnknownKeyIsAnError) {
  const auto msg = error_of(replace(kGoodBlade, "  precone_deg: 3\n", "  precone_deg: 3\n  hub_restrain: 5\n"));
  EXPECT_NE(msg.find("case.yaml:7: rotor.hub_restrain: expected a known key"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'hub_restrain'"), std::string::npos) << msg;
}

// A repeated key was silently ignored (yaml-cpp answers with the first): an error naming both lines.
TEST(CaseInput, DuplicateKeyIsAnError) {
  const auto msg = error_of(replace(kGoodBlade, "  precone_deg: 3\n", "  precone_deg: 3\n  blade_count: 99\n"));
  EXPECT_NE(msg.find("case.yaml:7: rotor.blade_count: expected each key once in a map, found 'blade_count' again"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("(first at line"), std::string::npos) << msg;
}

// A repeated column name interleaved two columns' values into one.
TEST(CaseInput, DuplicateColumnIsAnError) {
  const auto msg = error_of(replace(kGoodBlade, "columns: [r, ", "columns: [r, r, "));
  EXPECT_NE(msg.find("expected each column once, found 'r' again"), std::string::npos) << msg;
}

TEST(CaseInput, WrongUnitSystemName) {
  const auto msg = error_of(replace(kGoodBlade, "units: in-lbf-s", "units: inch-pound"));
  EXPECT_NE(msg.find("case.yaml:1: units: expected a unit system: one of SI, in-lbf-s, ft-lbf-s, found 'inch-pound'"),
            std::string::npos)
      << msg;
}

TEST(CaseInput, NegativeStiffnessNamesRowAndColumn) {
  const auto msg = error_of(replace(kGoodBlade, "[0.5, 0.0193, 1.0e4", "[0.5, 0.0193, -1.0e4"));
  EXPECT_NE(msg.find("case.yaml:16: rotor.blade.sections.rows[1][2]: expected a value in lbf*in^2 > 0 (and <= 1e18) for column "
                     "'ei_flap', found '-1.0e4'"),
            std::string::npos)
      << msg;
}

TEST(CaseInput, AllProblemsReportedAtOnce) {
  std::string bad = replace(kGoodBlade, "  blade_count: 3\n", "  blade_count: 1\n");
  bad = replace(bad, "precone_deg: 3", "precone_deg: 40");
  bad = replace(bad, "[0.5, 0.0193", "[0.0, 0.0193");
  const auto msg = error_of(bad);
  EXPECT_NE(msg.find("3 problems in input"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rotor.blade_count"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rotor.precone_deg: expected a number in [-15, 15], found 40"), std::string::npos) << msg;
  EXPECT_NE(msg.find("radial stations strictly increasing"), std::string::npos) << msg;
}

TEST(CaseInput, EitherMassOrWeightColumn) {
  const auto msg = error_of(replace(kGoodBlade, "weight_per_length,", "chord,"));
  EXPECT_NE(msg.find("exactly one of the columns mass_per_length, weight_per_length, found neither"), std::string::npos)
      << msg;
}

TEST(CaseInput, YamlSyntaxErrorHasLine) {
  const auto msg = error_of("units: SI\nrotor: [unclosed\n");
  EXPECT_NE(msg.find("case.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected valid YAML"), std::string::npos) << msg;
}

// A list or map used as a key was skipped by every reader (exit 0): an error at its line (found by fuzzing).
TEST(CaseInput, KeyThatIsNotANameIsAnError) {
  const auto msg = error_of(replace(kGoodBlade, "  precone_deg: 3\n", "  precone_deg: 3\n  ? [a, b]\n  : 1\n"));
  EXPECT_NE(msg.find("case.yaml:7: rotor.(key): expected a plain key (a name), found a list of 2 items"),
            std::string::npos)
      << msg;
}

// An alias inside its own anchor makes a document without end; its walk overflowed the stack (found by fuzzing).
TEST(CaseInput, AliasInsideItsOwnAnchorIsAnError) {
  const auto msg = error_of(std::string(kGoodBlade) + "loop: &a [1, *a]\n");
  EXPECT_NE(msg.find("loop"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected at most 64 levels of nested lists and maps"), std::string::npos) << msg;
}

// A table without a required column escaped as std::out_of_range (map::at) from a reader that indexed it
// (found by fuzzing the airframe reader); the column now reads as zeros after its error.
TEST(CaseInput, MissingRequiredColumnIsAnInputError) {
  const std::string text = R"(units: SI
airframe:
  wing:
    length: 1
    sections: {columns: [span, weight_per_length], rows: [[0, 1], [1, 1]]}
)";
  std::string msg = "no error";
  try {
    (void)io::parse_airframe_case(text, "case.yaml");
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("case.yaml:5: airframe.wing.sections.columns: expected a column named 'ei_beam', found no such column"),
            std::string::npos)
      << msg;
}
}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
