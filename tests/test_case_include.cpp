// Case files that include an aircraft file and override its keys by path (core/case_include.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "analysis/featherstop/featherstop_case.hpp"
#include "assembly/rotor_summary.hpp"
#include "core/case_include.hpp"
#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "core/units.hpp"
#include "io/airframe_input.hpp"
#include "io/case_root.hpp"
#include "io/case_show.hpp"
#include "io/featherstop_input.hpp"
#include "io/study_input.hpp"
#include "test_support.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

// What `featherfold show` prints: the resolved aircraft and its rotor summary (app/commands_show.cpp's stages).
std::string shown_text_of(const ff::io::ResolvedAircraft& r) {
  return ff::io::shown_text(r, r.rotor ? std::optional(ff::assembly::rotor_summary(*r.rotor, 0.0, r.rotor_speeds))
                                       : std::nullopt);
}
std::string shown_yaml(const std::string& path) { return shown_text_of(ff::io::resolved_aircraft(path)); }
std::string shown_yaml(const ff::io::OpenCase& oc, const std::string& path) {
  return shown_text_of(ff::io::resolved_aircraft(oc, path));
}

using namespace ff;
namespace fs = std::filesystem;

namespace {

using Folder = ff::testing_support::ScratchFolder;

const char* kAircraft = R"(units: SI
title: test aircraft
airframe:
  name: test wing
  wing:
    length: 2.0
    sections:
      columns: [span, ei_beam, ei_chord, gj, mass_per_length]
      rows:
        - [0.0, 5.0e4, 2.0e5, 3.0e4, 5.0]
        - [2.0, 5.0e4, 2.0e5, 3.0e4, 5.0]
  pylon: {mass: 5.0, pitch_inertia: 0.1, pitch_spring: rigid, yaw_spring: rigid}
  hub: {mast_length: 0.3}
)";

std::string issues_of(const std::string& path) {
  try {
    (void)io::load_airframe_case(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CaseInclude, TakesTheAircraftSectionsAndMergesTheCaseKeys) {
  Folder f("featherfold_include_merge");
  f.write("aircraft.yaml", kAircraft);
  const auto path = f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\nairframe:\n  wing: {sweep_deg: 5}\n"
                                         "airframe_modes: {mode_count: 2, element_count: 4}\n");
  const auto c = io::load_airframe_case(path);
  EXPECT_NEAR(c.model.wing_length, 2.0, 0.0);
  EXPECT_NEAR(c.model.sweep, 5.0 * kDegToRad, 1e-15);  // the case's key merged into the aircraft's wing
  EXPECT_NEAR(c.model.hub.mast_length, 0.3, 0.0);
  EXPECT_EQ(c.options.mode_count, 2);
}

TEST(CaseInclude, OverridesSetAndScaleByKeyPath) {
  Folder f("featherfold_include_override");
  f.write("aircraft.yaml", kAircraft);
  const auto path = f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\noverrides:\n"
                                         "  airframe.wing.sections.gj: {scale: 12}\n"
                                         "  airframe.hub.mast_length: 0.5\n"
                                         "  airframe.pylon.mass: {scale: 2}\n");
  const auto c = io::load_airframe_case(path);
  EXPECT_NEAR(c.model.wing.sections[0].gj, 12.0 * 3.0e4, 0.0);
  EXPECT_NEAR(c.model.wing.sections[1].gj, 12.0 * 3.0e4, 0.0);
  EXPECT_NEAR(c.model.wing.sections[0].ei_beam, 5.0e4, 0.0);
  EXPECT_NEAR(c.model.hub.mast_length, 0.5, 0.0);
  EXPECT_NEAR(c.model.pylon.mass, 10.0, 0.0);
  // show prints the resolved aircraft: the override is in it
  const auto shown = shown_yaml(path);
  EXPECT_NE(shown.find("mast_length: 0.5"), std::string::npos) << shown;
  EXPECT_NE(shown.find("360000"), std::string::npos) << shown;
}

// `{remove: true}` deletes a key (a derived deck dropping its base's property): the reader's default applies.
TEST(CaseInclude, RemoveOverrideDeletesAKeyOfTheBase) {
  Folder f("featherfold_include_remove");
  std::string base = kAircraft;
  base.insert(base.find("    length: 2.0\n"), "    sweep_deg: 5\n");  // a key of the base's wing
  f.write("base.yaml", base);
  f.write("derived.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.wing.sweep_deg: {remove: true}\n");
  auto path = f.write("case.yaml", "units: SI\naircraft: derived.yaml\nairframe_modes: {mode_count: 2, element_count: 4}\n");
  const auto c = io::load_airframe_case(path);
  EXPECT_NEAR(c.model.sweep, 0.0, 0.0);  // the default, not the base's 5 deg
  // only an existing key of a map, and only `true`
  f.write("derived.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.wing.sweep_dge: {remove: true}\n"
                          "  airframe.hub.mast_length: {remove: no}\n  airframe.wing.sections.gj: {remove: true}\n");
  const auto msg = issues_of(path);
  EXPECT_NE(msg.find(":4: overrides.airframe.wing.sweep_dge: expected {remove: true} on an existing key of a map, "
                     "found no key 'sweep_dge' under 'airframe.wing'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(":5: overrides.airframe.hub.mast_length.remove: expected true, found 'no'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(":6: overrides.airframe.wing.sections.gj: expected {remove: true} on an existing key of a map"),
            std::string::npos) << msg;
}

TEST(CaseInclude, ShowOfAnOpenedCaseIsShowOfItsPath) {
  // the example feather-stop case: an aircraft include with a rotor, so the rotor summary is read from the
  // one open too (the fuzz target's use of the overload)
  const auto path = (fs::path(FEATHERFOLD_EXAMPLES_DIR) / "semispan" / "featherstop_feather.yaml").string();
  const auto shown = shown_yaml(path);
  EXPECT_NE(shown.find("# rotor summary"), std::string::npos) << shown;
  EXPECT_EQ(shown_yaml(io::open_case(path), path), shown);
}

// `featherfold show` on the case file of every command that reads one (the semispan examples; a study file
// shows its baseline's aircraft, a gust case with a folding_case that case's): the aircraft file's sections, with the case's overrides applied (the
// stability case's delta-3 -22.5 deg over the aircraft's 0). A command without an entry here fails the test.
TEST(CaseInclude, ShowPrintsTheResolvedAircraftOfEveryCommandsCase) {
  const fs::path dir = fs::path(FEATHERFOLD_EXAMPLES_DIR) / "semispan";
  const std::map<std::string, std::string> case_of{
      {"modes blade", "blade.yaml"},   {"fan", "blade.yaml"},
      {"modes airframe", "airframe.yaml"}, {"flutter", "folding.yaml"},
      {"gust", "gust.yaml"},           {"featherstop", "featherstop_feather.yaml"},
      {"stability", "stability_gimbal_free.yaml"}, {"study", "study_wing_torsion.yaml"}};
  auto commands = io::study_commands();
  commands.emplace_back("study");
  for (const auto& command : commands) {
    if (command == "limits") continue;  // no semispan limits case: the D270A's, below
    ASSERT_TRUE(case_of.count(command)) << "no show test of a `" << command << "` case";
    const auto path = (dir / case_of.at(command)).string();
    std::string shown;
    ASSERT_NO_THROW(shown = shown_yaml(path)) << command << ": " << path;
    EXPECT_NE(shown.find("\nunits: in-lbf-s\n"), std::string::npos) << command << "\n" << shown;
    for (const char* section : {"\nrotor:", "\nairframe:", "\nfolding:", "mast_length: 12.5", "# rotor summary"})
      EXPECT_NE(shown.find(section), std::string::npos) << command << ": " << section << "\n" << shown;
  }
  EXPECT_NE(shown_yaml((dir / "stability_gimbal_free.yaml").string()).find("delta3_deg: -22.5"),
            std::string::npos);
  // cases without an aircraft file (their own sections; fuzz replay: a lookup of an absent gust section threw)
  for (const char* own : {"uniform_wing/folding.yaml", "whirl_flutter/aircraft.yaml"})
    EXPECT_NO_THROW((void)shown_yaml((fs::path(FEATHERFOLD_EXAMPLES_DIR) / own).string())) << own;
  // a limits case's text is its feather-stop case's, after one line naming it (the D270A: the only limits example)
  {
    const fs::path d270a = fs::path(FEATHERFOLD_EXAMPLES_DIR) / "d270a";
    const auto shown = shown_yaml((d270a / "limits_feathering.yaml").string());
    EXPECT_EQ(shown.substr(shown.find('\n') + 1), shown_yaml((d270a / "featherstop_feather_1s.yaml").string()));
    EXPECT_NE(shown.find("# limits case "), std::string::npos) << shown;
  }
  // the study's text is its baseline's, and the gust case's its folding case's, after one line naming them
  const auto folding = shown_yaml((dir / "folding.yaml").string());
  for (const char* via : {"study_wing_torsion.yaml", "gust.yaml"}) {
    const auto shown = shown_yaml((dir / via).string());
    EXPECT_EQ(shown.substr(shown.find('\n') + 1), folding) << via;
  }
}

TEST(CaseInclude, AircraftPathThatIsAFolderOrEmptyIsAnInputError) {
  // fuzz finding: `aircraft: !ircraft.yaml` (a tag, an empty path) named the case's own folder, and yaml-cpp's
  // reader threw std::ios_base::failure out of the loader (fuzz/regressions/case_yaml/aircraft_*.yaml)
  Folder f("featherfold_include_folder");
  fs::create_directories(f.dir / "sub");
  auto msg = issues_of(f.write("case.yaml", "units: SI\naircraft: sub\n"));
  EXPECT_NE(msg.find((f.dir / "case.yaml").string() + ":2: aircraft: expected a readable aircraft file, found " +
                     (f.dir / "sub").string() + " is a folder"), std::string::npos) << msg;
  msg = issues_of(f.write("case.yaml", "units: SI\naircraft: !ircraft.yaml\n"));
  EXPECT_NE(msg.find((f.dir / "case.yaml").string() + ":2: aircraft: expected the path of an aircraft file, found an empty text"),
            std::string::npos) << msg;
}

TEST(CaseInclude, ErrorsNameTheFileLineAndKeyPath) {
  Folder f("featherfold_include_errors");
  // a bad value in the aircraft file: reported at the aircraft file's line
  f.write("aircraft.yaml", std::string(kAircraft) + "  bogus_key: 1\n");
  auto msg = issues_of(f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\n"));
  EXPECT_NE(msg.find((f.dir / "aircraft.yaml").string() + ":14: airframe.bogus_key"), std::string::npos) << msg;
  // an unknown override path: the case file's line
  f.write("aircraft.yaml", kAircraft);
  msg = issues_of(f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\noverrides:\n  airframe.wnig.length: 3\n"));
  EXPECT_NE(msg.find((f.dir / "case.yaml").string() + ":4: overrides.airframe.wnig.length"), std::string::npos) << msg;
  // a new last key that the reader does not know: reported at the override's line in the case
  msg = issues_of(f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\noverrides:\n  airframe.hub.mast_lenght: 3\n"));
  EXPECT_NE(msg.find((f.dir / "case.yaml").string() + ":4: airframe.hub.mast_lenght"), std::string::npos) << msg;
  // a value typed in both files
  msg = issues_of(f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\nairframe:\n  hub: {mast_length: 1}\n"));
  EXPECT_NE(msg.find("airframe.hub.mast_length: expected each property typed once"), std::string::npos) << msg;
  // another unit system
  msg = issues_of(f.write("case.yaml", "units: in-lbf-s\naircraft: aircraft.yaml\n"));
  EXPECT_NE(msg.find("aircraft.yaml:1: units"), std::string::npos) << msg;
  // a column that is not in the table
  msg = issues_of(f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\noverrides:\n"
                                       "  airframe.wing.sections.gk: {scale: 2}\n"));
  EXPECT_NE(msg.find("no column 'gk'"), std::string::npos) << msg;
  // a missing aircraft file
  msg = issues_of(f.write("case.yaml", "units: SI\naircraft: nowhere.yaml\n"));
  EXPECT_NE(msg.find("case.yaml:2: aircraft: expected a readable aircraft file"), std::string::npos) << msg;
}

// delta-3 is typed once, on the rotor (hub) of the aircraft: an override there reaches the feather-stop model.
TEST(CaseInclude, Delta3OfTheAircraftReachesTheFeatherStopModel) {
  const std::string d270a = std::string(FEATHERFOLD_EXAMPLES_DIR) + "/d270a/featherstop_feather_1s.yaml";
  std::ifstream in(d270a);
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  // rigid blades and no wing modes keep the reading fast; delta-3 does not depend on them
  auto base = io::parse_featherstop_case(t, d270a);
  featherstop::assemble(base);
  EXPECT_NEAR(base.model.rotor.controls.delta3, -25.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(base.model.rotor.mast_length, 122.0 * 0.0254, 1e-12);  // the airframe's hub.mast_length
  t.replace(t.find("aircraft: aircraft.yaml"), 23, "aircraft: aircraft.yaml\noverrides: {rotor.delta3_deg: -15}");
  auto changed = io::parse_featherstop_case(t, d270a);
  featherstop::assemble(changed);
  EXPECT_NEAR(changed.model.rotor.controls.delta3, -15.0 * kDegToRad, 1e-15);
}

// The feather-stop wing strips' aerodynamic centre is typed once, with the aircraft's wing
// (airframe.wing.strip_ac_offset): the D270A case takes its 5.35 in, an override of the aircraft reaches every
// strip, and the same property typed in the case's wing_strips as well is an error at its file, line and key.
TEST(CaseInclude, WingStripsTakeTheAerodynamicCentreOfTheAircraftsWing) {
  const std::string d270a = std::string(FEATHERFOLD_EXAMPLES_DIR) + "/d270a/featherstop_feather_1s.yaml";
  std::ifstream in(d270a);
  std::stringstream text;
  text << in.rdbuf();
  const std::string t = text.str();
  const auto strips_ac = [&](const std::string& case_text, double expected_in) {
    auto c = io::parse_featherstop_case(case_text, d270a);
    featherstop::assemble(c);
    ASSERT_FALSE(c.model.wing_pylon.strips.empty());
    for (const auto& s : c.model.wing_pylon.strips)
      EXPECT_NEAR(s.section.ac_ahead_of_elastic_axis, expected_in * 0.0254, 1e-15);  // inches to metres, exact
  };
  strips_ac(t, 5.35);
  std::string o = t;
  o.replace(o.find("aircraft: aircraft.yaml"), 23, "aircraft: aircraft.yaml\noverrides: {airframe.wing.strip_ac_offset: 7.0}");
  strips_ac(o, 7.0);
  std::string typed = t;
  const std::string key = "    damping_ratio: 0.02";
  const auto at = typed.find(key);
  ASSERT_NE(at, std::string::npos);
  typed.insert(at, "    wing_strips: {ac_offset: 1.0}\n");
  const int line = 1 + static_cast<int>(std::count(typed.begin(), typed.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  try {
    (void)io::parse_featherstop_case(typed, d270a);
    ADD_FAILURE() << "the strips' aerodynamic centre typed in the case and the aircraft was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(":" + std::to_string(line) + ": featherstop.wing_pylon.wing_strips.ac_offset"), std::string::npos) << m;
    EXPECT_NE(m.find("typed once: airframe.wing.strip_ac_offset"), std::string::npos) << m;
  }
}

// The feather-stop hardware of the semispan aircraft file reaches the case as read (gimbal stops +-12 deg at
// 1e5 in-lbf/rad, drive shaft inertia 0.2 lbf s^2 in, the Figure 11 airfoil: the values the cases typed before),
// and typing one of them in the case as well is an error at the case's line and key (one value, typed once).
TEST(CaseInclude, FeatherStopHardwareComesFromTheAircraftAndIsTypedOnce) {
  const std::string semispan = std::string(FEATHERFOLD_EXAMPLES_DIR) + "/semispan/featherstop_feather.yaml";
  std::ifstream in(semispan);
  std::stringstream text;
  text << in.rdbuf();
  const std::string t = text.str();
  const auto c = io::parse_featherstop_case(t, semispan);
  const auto& R = c.inputs.given.rotor;
  ASSERT_TRUE(R.gimbal.has_stops);
  EXPECT_NEAR(R.gimbal.stops.lower, -12.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(R.gimbal.stops.upper, 12.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(R.gimbal.stops.stiffness, 1.0e5 * 4.4482216152605 * 0.0254, 1e-6);  // lbf in to N m
  EXPECT_NEAR(R.speed.drive.shaft_inertia, 0.2 * 4.4482216152605 * 0.0254, 1e-12);  // lbf s^2 in = N m s^2
  ASSERT_NE(R.airfoils, nullptr);
  std::string typed = t;
  const auto insert_after = [&](const std::string& line, const std::string& what) {
    const auto at = typed.find(line);
    ASSERT_NE(at, std::string::npos) << line;
    typed.insert(at + line.size(), what);
  };
  insert_after("  rotor:\n", "    stops: {lower_deg: -10, upper_deg: 10, stiffness: 1.0e4}\n    airfoil: thin_airfoil\n");
  insert_after("    drive:\n", "      shaft_inertia: 0.3\n");
  try {
    (void)io::parse_featherstop_case(typed, semispan);
    ADD_FAILURE() << "hardware typed in the case and the aircraft was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* key : {"featherstop.rotor.stops: expected typed once: rotor.flapping_stops",
                            "featherstop.rotor.airfoil: expected typed once: rotor.airfoil",
                            "featherstop.speed.drive.shaft_inertia: expected typed once: drive.shaft_inertia"})
      EXPECT_NE(m.find(key), std::string::npos) << key << "\n" << m;
  }
}

// A derived aircraft file: its base's sections, its own keys merged, its overrides applied (core/case_include.hpp).
TEST(CaseInclude, DerivedAircraftTakesItsBaseThenItsOwnKeysAndOverrides) {
  Folder f("featherfold_include_derived");
  f.write("base.yaml", kAircraft);
  fs::create_directories(f.dir / "dl");
  f.write("dl/aircraft.yaml", "units: SI\ntitle: derived\naircraft: ../base.yaml\noverrides:\n"
                              "  airframe.hub.mast_length: 0.5\n  airframe.wing.sections.gj: {scale: 2}\n"
                              "airframe:\n  wing: {sweep_deg: 5}\n");
  const auto path = f.write("case.yaml", "units: SI\naircraft: dl/aircraft.yaml\noverrides:\n"
                                         "  airframe.pylon.mass: {scale: 3}\n"
                                         "airframe_modes: {mode_count: 2, element_count: 4}\n");
  const auto c = io::load_airframe_case(path);
  EXPECT_NEAR(c.model.wing_length, 2.0, 0.0);                   // the base's
  EXPECT_NEAR(c.model.sweep, 5.0 * kDegToRad, 1e-15);           // the derived file's own key
  EXPECT_NEAR(c.model.hub.mast_length, 0.5, 0.0);               // the derived file's override
  EXPECT_NEAR(c.model.wing.sections[1].gj, 2.0 * 3.0e4, 0.0);
  EXPECT_NEAR(c.model.pylon.mass, 15.0, 0.0);                   // the case's override, after the derived file's
  // a bad value typed in the base is reported at the base's line, one in the derived file at its line
  f.write("base.yaml", std::string(kAircraft) + "  bogus_key: 1\n");
  auto msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "base.yaml").string() + ":14: airframe.bogus_key"), std::string::npos) << msg;
  f.write("base.yaml", kAircraft);
  f.write("dl/aircraft.yaml", "units: SI\naircraft: ../base.yaml\nairframe:\n  wing: {sweep_dge: 5}\n");
  msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "dl/aircraft.yaml").string() + ":4: airframe.wing.sweep_dge"), std::string::npos) << msg;
}

TEST(CaseInclude, DerivedAircraftErrorsNameTheirFileAndLine) {
  Folder f("featherfold_include_derived_errors");
  f.write("base.yaml", kAircraft);
  const auto path = f.write("case.yaml", "units: SI\naircraft: dl.yaml\n");
  // a value of the base typed again in the derived file
  f.write("dl.yaml", "units: SI\naircraft: base.yaml\nairframe:\n  hub: {mast_length: 1}\n");
  auto msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "dl.yaml").string() + ":4: airframe.hub.mast_length: expected each property typed once"),
            std::string::npos) << msg;
  // an override path that is not in the base
  f.write("dl.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.wnig.length: 3\n");
  msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "dl.yaml").string() + ":4: overrides.airframe.wnig.length"), std::string::npos) << msg;
  // an include loop through two derived files: named at the `aircraft:` that closes it, with the chain
  f.write("dl.yaml", "units: SI\naircraft: dl2.yaml\n");
  f.write("dl2.yaml", "units: SI\ntitle: x\naircraft: dl.yaml\n");
  msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "dl2.yaml").string() + ":3: aircraft: expected an include chain without a loop, found " +
                     path + " -> " + (f.dir / "dl.yaml").string() + " -> " + (f.dir / "dl2.yaml").string() + " -> " +
                     (f.dir / "dl.yaml").string()),
            std::string::npos) << msg;
  // a chain longer than 8 derived files
  for (int k = 0; k < 10; ++k)
    f.write("c" + std::to_string(k) + ".yaml", "units: SI\naircraft: c" + std::to_string(k + 1) + ".yaml\n");
  f.write("c10.yaml", kAircraft);
  f.write("dl.yaml", "units: SI\naircraft: c0.yaml\n");
  msg = issues_of(path);
  EXPECT_NE(msg.find(":2: aircraft: expected at most 8 derived aircraft files on one include chain"), std::string::npos)
      << msg;
  // a `{from: FILE}` override naming a missing key, and one leading back into the chain
  f.write("dl.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.hub: {from: other.yaml}\n");
  f.write("other.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.hubb.mast_length: 2\n");
  msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "other.yaml").string() + ":4: overrides.airframe.hubb.mast_length"), std::string::npos) << msg;
  f.write("other.yaml", "units: SI\naircraft: dl.yaml\n");  // back to the file that takes the value
  msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "other.yaml").string() + ":2: aircraft: expected an include chain without a loop, found " +
                     path + " -> " + (f.dir / "dl.yaml").string() + " -> " + (f.dir / "other.yaml").string() + " -> " +
                     (f.dir / "dl.yaml").string()),
            std::string::npos) << msg;
  // overrides in an aircraft file that names no base; a missing base
  f.write("dl.yaml", std::string(kAircraft) + "overrides: {airframe.hub.mast_length: 1}\n");
  msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "dl.yaml").string() + ":14: overrides: expected `overrides:` only in an aircraft file"),
            std::string::npos) << msg;
  f.write("dl.yaml", "units: SI\naircraft: nowhere.yaml\n");
  msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "dl.yaml").string() + ":2: aircraft: expected a readable aircraft file"), std::string::npos)
      << msg;
}

// A derived aircraft file may derive from a derived one; `{from: FILE}` takes one value from another deck
// (the combination of two variants of one base, each typed once: Figure 96's hingeless rotor on the elastic fuselage).
TEST(CaseInclude, DerivedFromDerivedAndValuesFromAnotherDeck) {
  Folder f("featherfold_include_chain");
  f.write("base.yaml", kAircraft);
  f.write("a.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.hub.mast_length: 0.5\n"
                    "  airframe.pylon.mass: 7\n");
  f.write("b.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.pylon: {mass: 9, pitch_inertia: 0.2, "
                    "pitch_spring: rigid, yaw_spring: rigid}\n");
  f.write("ab.yaml", "units: SI\naircraft: a.yaml\noverrides:\n  airframe.pylon: {from: b.yaml}\n"
                     "  airframe.wing.sections.gj: {scale: 2}\n");
  const auto path = f.write("case.yaml", "units: SI\naircraft: ab.yaml\n"
                                         "airframe_modes: {mode_count: 2, element_count: 4}\n");
  const auto c = io::load_airframe_case(path);
  EXPECT_NEAR(c.model.hub.mast_length, 0.5, 0.0);              // a's override, two levels down
  EXPECT_NEAR(c.model.pylon.mass, 9.0, 0.0);                   // b's pylon, replacing a's
  EXPECT_NEAR(c.model.pylon.pitch_inertia, 0.2, 0.0);
  EXPECT_NEAR(c.model.wing.sections[0].gj, 2.0 * 3.0e4, 0.0);  // ab's own
  // a bad value in the deck the value is taken from is reported at that file's line
  f.write("b.yaml", "units: SI\naircraft: base.yaml\noverrides:\n  airframe.pylon: {mass: -9, pitch_inertia: 0.2, "
                    "pitch_spring: rigid, yaw_spring: rigid}\n");
  const auto msg = issues_of(path);
  EXPECT_NE(msg.find((f.dir / "b.yaml").string() + ":4: airframe.pylon.mass"), std::string::npos) << msg;
}

// A study case (or the Python package) names another aircraft file by overriding `aircraft`.
TEST(CaseInclude, AnOverrideOfAircraftIncludesAnotherFile) {
  Folder f("featherfold_include_other");
  f.write("aircraft.yaml", kAircraft);
  f.write("other.yaml", "units: SI\naircraft: aircraft.yaml\noverrides: {airframe.hub.mast_length: 0.7}\n");
  const auto path = f.write("case.yaml", "units: SI\naircraft: aircraft.yaml\n"
                                         "airframe_modes: {mode_count: 2, element_count: 4}\n");
  EXPECT_NEAR(io::load_airframe_case(path).model.hub.mast_length, 0.3, 0.0);
  {
    const ScopedCaseOverrides scope(path, {{"aircraft", YAML::Node("other.yaml"), "study.yaml", 7, "cases[1].overrides"}});
    EXPECT_NEAR(io::load_airframe_case(path).model.hub.mast_length, 0.7, 0.0);
  }
  const ScopedCaseOverrides scope(path, {{"aircraft", YAML::Node("nowhere.yaml"), "study.yaml", 7, "cases[1].overrides"}});
  const auto msg = issues_of(path);
  EXPECT_NE(msg.find("study.yaml:7: cases[1].overrides: expected a readable aircraft file"), std::string::npos) << msg;
}

// The disc-loading decks of examples/d270a (derived from the D270A deck): an override of an aliased value of the
// base reaches every section that uses it (the wing table and length, the rotor radius, the pylon weight).
TEST(CaseInclude, DiscLoadingDeckOverridesReachTheAliasesOfItsBase) {
  Folder f("featherfold_include_dl12");
  const auto deck = (fs::path(FEATHERFOLD_EXAMPLES_DIR) / "d270a" / "disc_loading_12" / "aircraft.yaml").string();
  const auto path = f.write("case.yaml", "units: in-lbf-s\naircraft: " + deck + "\n");
  const auto shown = shown_yaml(path);
  const auto folding = shown.find("\nfolding:");
  ASSERT_NE(folding, std::string::npos) << shown;
  const std::string fold = shown.substr(folding);
  EXPECT_NE(fold.find("length: 483.823"), std::string::npos) << fold;  // folding.wing.length: *wing_length
  EXPECT_NE(fold.find("radius: 396"), std::string::npos) << fold;      // folding.blades.radius: *rotor_radius
  EXPECT_NE(fold.find("weight: 2300.5"), std::string::npos) << fold;   // folding.pylon.weight: *pylon_weight
  EXPECT_NE(fold.find("[0, 1.33e+11, 5.32e+11, 7.876e+10"), std::string::npos) << fold;  // *wing_sections
  EXPECT_NE(fold.find("fold_hinge_radius: 35.31"), std::string::npos) << fold;
  EXPECT_NE(shown.find("disc loading (design gross weight / 2 discs) 12.06 psf"), std::string::npos) << shown;
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
