// Studies: sweep expansion, folder names, summary key paths, the table, the manifest and the study-file reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/case_include.hpp"
#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "io/study_input.hpp"
#include "io/study_output.hpp"
#include "study/manifest.hpp"
#include "study/study.hpp"
#include "test_support.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
namespace fs = std::filesystem;

namespace {
using Folder = ff::testing_support::ScratchFolder;

study::Sweep sweep(std::string key, std::vector<std::string> values, study::Mode mode = study::Mode::set, int line = 3) {
  study::Sweep s;
  s.key_path = key;
  s.name = key.substr(key.rfind('.') + 1);
  s.mode = mode;
  for (auto& v : values) s.values.push_back(study::Value::of_text(v));
  s.line = line;
  return s;
}

// The first problem of an InputError thrown by f.
template <class F>
InputIssue first_issue(F f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_FALSE(e.issues().empty());
    return e.issues().front();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

const char* kBaseline = R"(units: SI
rotor:
  precone_deg: 1.5
  hub_restraint: 338
  mode: gimbal
  sections:
    columns: [r, gj]
    rows:
      - [0.0, 10.0]
      - [1.0, 20.0]
)";

}  // namespace

TEST(StudyExpand, ProductHasEveryCombinationLastSweepFastest) {
  study::Spec spec;
  spec.file = "s.yaml";
  spec.sweeps = {sweep("a.x", {"1", "2"}), sweep("b.y", {"10", "20", "30"})};
  const auto cases = study::expand(spec);
  ASSERT_EQ(cases.size(), 6u);  // 2 x 3
  const std::vector<std::string> names{"x=1_y=10", "x=1_y=20", "x=1_y=30", "x=2_y=10", "x=2_y=20", "x=2_y=30"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].name, names[i]);
    ASSERT_EQ(cases[i].overrides.size(), 2u);
    EXPECT_EQ(cases[i].overrides[0].key_path, "a.x");
    EXPECT_EQ(cases[i].overrides[1].value.text, names[i].substr(names[i].size() - 2));
  }
}

// Two sweeps of 400 values: 160000 cases, more than study::kMaxStudyCases (sweeps of 1e5 values each expanded
// without end, found while fuzzing the study reader).
TEST(StudyExpand, ProductAboveTheCaseLimitIsAnError) {
  std::vector<std::string> v;
  for (int i = 0; i < 400; ++i) v.push_back(std::to_string(i));
  study::Spec spec;
  spec.file = "s.yaml";
  spec.sweeps = {sweep("a.x", v), sweep("b.y", v)};
  const auto issue = first_issue([&] { (void)study::expand(spec); });
  EXPECT_EQ(issue.file, "s.yaml");
  EXPECT_EQ(issue.line, 3);
  EXPECT_EQ(issue.key_path, "sweeps");
  EXPECT_EQ(issue.expected, "at most 100000 cases (the product of the sweeps' lengths)");
  EXPECT_EQ(issue.found, "400 x 400 values");
}

// A selector that is neither an index nor field=value passed the check and threw std::invalid_argument when the
// table was collected, after every case had run (found by fuzzing the study reader): an error before any case.
TEST(StudyExpand, CollectSelectorNeitherIndexNorFieldIsAnError) {
  study::Spec spec;
  spec.file = "s.yaml";
  spec.sweeps = {sweep("a.x", {"1", "2"})};
  spec.collect = {{9, "d", "fold_angles[fold_angle_deg00].velocity", "in/s"}};
  const auto issue = first_issue([&] { (void)study::expand(spec); });
  EXPECT_EQ(issue.line, 9);
  EXPECT_EQ(issue.key_path, "collect[0].path");
  EXPECT_EQ(issue.found, "selector [fold_angle_deg00]: an index or field=value");
  EXPECT_EQ(study::check_path("fold_angles[2].modes[fold_angle_deg=0]"), "");
}

TEST(StudyExpand, ZipPairsValuesAndRejectsUnequalLengths) {
  study::Spec spec;
  spec.file = "s.yaml";
  spec.combine = study::Combine::zip;
  spec.sweeps = {sweep("a.x", {"1", "2", "3"}), sweep("b.y", {"0.5", "1", "2"}, study::Mode::scale)};
  const auto cases = study::expand(spec);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[2].name, "x=3_y=2x");  // scale values carry an x
  EXPECT_EQ(cases[2].overrides[1].mode, study::Mode::scale);
  spec.sweeps[1] = sweep("b.y", {"1", "2"}, study::Mode::set, 9);
  const auto issue = first_issue([&] { static_cast<void>(study::expand(spec)); });
  EXPECT_EQ(issue.file, "s.yaml");
  EXPECT_EQ(issue.line, 9);
  EXPECT_EQ(issue.key_path, "sweeps[1]");
}

TEST(StudyExpand, RangesLinearAndLog) {
  // linear: from + (to - from) i / (count - 1); log: the same on log values (1, 10, 100, 1000 for 1..1000)
  const auto lin = study::linear_range(0.0, 1.0, 5);
  ASSERT_EQ(lin.size(), 5u);
  EXPECT_DOUBLE_EQ(lin[1], 0.25);
  EXPECT_EQ(lin[4], 1.0);
  const auto lg = study::log_range(1.0, 1000.0, 4);
  ASSERT_EQ(lg.size(), 4u);
  EXPECT_NEAR(lg[1], 10.0, 1e-12);
  EXPECT_NEAR(lg[2], 100.0, 1e-10);
  EXPECT_EQ(lg[3], 1000.0);  // the ends exactly as typed
  study::Spec spec;
  spec.file = "s.yaml";
  auto s = sweep("a.x", {});
  s.range = study::Range{0.0, 10.0, 3, true, 4};
  spec.sweeps = {s};
  const auto issue = first_issue([&] { static_cast<void>(study::expand(spec)); });
  EXPECT_EQ(issue.line, 4);
  EXPECT_EQ(issue.key_path, "sweeps[0].set");
  spec.sweeps[0].range = study::Range{0.5, 2.0, 3, false, 4};
  const auto cases = study::expand(spec);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[1].name, "x=1.25");
}

TEST(StudyNames, ValuesDifferingInTheThirdDecimalGetTheirOwnFolders) {
  study::Spec spec;
  spec.file = "s.yaml";
  auto s = sweep("wing.gj", {});
  s.range = study::Range{1.0, 1.004, 5, false, 2};  // 1, 1.001, 1.002, 1.003, 1.004
  spec.sweeps = {s};
  const auto cases = study::expand(spec);
  ASSERT_EQ(cases.size(), 5u);
  std::set<std::string> folders;
  for (const auto& c : cases) folders.insert(c.name);
  EXPECT_EQ(folders.size(), 5u);
  EXPECT_EQ(cases[0].name, "gj=1");
  EXPECT_EQ(study::format_number(1.0 + 0.001), "1.001");  // shortest exact decimal, no rounding to 2 places
  EXPECT_EQ(study::format_number(0.1 + 0.2), "0.30000000000000004");  // never two values as one text
}

TEST(StudyNames, CollidingNamesAreAnError) {
  study::Spec spec;
  spec.file = "s.yaml";
  spec.sweeps = {sweep("rotor.mode", {"a b", "a_b"}, study::Mode::set, 6)};  // both a_b once sanitized
  auto issue = first_issue([&] { static_cast<void>(study::expand(spec)); });
  EXPECT_EQ(issue.line, 6);
  EXPECT_EQ(issue.key_path, "sweeps");
  EXPECT_NE(issue.found.find("'mode=a_b'"), std::string::npos) << issue.found;
  spec.sweeps = {sweep("rotor.mode", {"A", "b"})};
  spec.cases = {{"Base", {}, 10}, {"base", {}, 11}};  // two named cases equal ignoring case
  issue = first_issue([&] { static_cast<void>(study::expand(spec)); });
  EXPECT_EQ(issue.line, 11);
  EXPECT_EQ(issue.key_path, "cases");
}

TEST(StudyNames, NamedCasesFollowWithTheirParameters) {
  study::Spec spec;
  spec.file = "s.yaml";
  spec.sweeps = {sweep("rotor.k", {"0", "338"})};
  spec.cases = {{"stiff", {{"rotor.k", study::Mode::set, study::Value::of_text("1200"), 8, "cases[0]"}}, 7},
                {"base", {}, 9}};
  const auto cases = study::expand(spec);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[2].name, "stiff");
  ASSERT_TRUE(cases[2].parameters[0]);
  EXPECT_EQ(cases[2].parameters[0]->text, "1200");
  EXPECT_FALSE(cases[3].parameters[0]);  // the baseline's value: not a swept one
}

TEST(StudyCollect, KeyPathsWithIndexAndFieldSelectors) {
  const auto doc = nlohmann::json::parse(R"({"fold_angles": [
      {"fold_angle_deg": 0.0, "divergence": {"velocity": 3636.6}},
      {"fold_angle_deg": 45.0, "divergence": {"velocity": 4000.5}, "k": {"flutter": {"name": "mode 3"}}}],
    "status": "ok"})");
  const auto* v = study::find_in_summary(doc, "fold_angles[fold_angle_deg=45].divergence.velocity");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->get<double>(), 4000.5);
  v = study::find_in_summary(doc, "fold_angles[0].divergence.velocity");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->get<double>(), 3636.6);
  EXPECT_EQ(study::find_in_summary(doc, "fold_angles[fold_angle_deg=0].k.flutter.name"), nullptr);  // absent
  EXPECT_EQ(study::find_in_summary(doc, "fold_angles[2]"), nullptr);
  EXPECT_EQ(study::find_in_summary(doc, "status.x"), nullptr);
  EXPECT_FALSE(study::check_path("a[0.b").empty());
  EXPECT_FALSE(study::check_path("a..b").empty());
  EXPECT_FALSE(study::check_path("a.").empty());
  EXPECT_TRUE(study::check_path("a[k=1.5].b[0]").empty());
}

TEST(StudyTable, CsvHasUnitsInHeadersAndKeepsFailedRows) {
  study::Spec spec;
  spec.file = "s.yaml";
  spec.sweeps = {sweep("rotor.k", {"0", "338"})};
  spec.sweeps[0].unit = "in-lb/rad";
  spec.collect = {{0, "boundary", "points[0].v", "kt"}};
  const auto cases = study::expand(spec);
  std::vector<study::Row> rows{{"ok", "", {nlohmann::json(101.25)}, false},
                               {"input_error", "s.yaml:3: bad, \"x\"", {nlohmann::json()}, false}};
  EXPECT_EQ(io::study_csv(spec, cases, rows),
            "case,k [in-lb/rad],boundary [kt],status,message\n"
            "k=0,0,101.25,ok,\n"
            "k=338,338,,input_error,\"s.yaml:3: bad, \"\"x\"\"\"\n");
  const auto j = io::study_json(spec, cases, rows);
  EXPECT_EQ(j["cases"][1]["status"], "input_error");
  EXPECT_TRUE(j["cases"][1]["values"]["boundary"].is_null());
  EXPECT_EQ(j["cases"][0]["parameters"]["k"], 0.0);
}

TEST(StudyManifest, RecordsRoundTripAndReplaceAtomically) {
  Folder f("featherfold_test_manifest");
  const auto dir = f.dir / "manifest";
  EXPECT_FALSE(study::read_record(dir, "0123456789abcdef"));
  study::write_record(dir, {"0123456789abcdef", "k=0", "ok", ""});
  study::write_record(dir, {"0123456789abcdef", "k=0", "not_converged", "again"});
  const auto r = study::read_record(dir, "0123456789abcdef");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, "not_converged");
  EXPECT_EQ(r->message, "again");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".json";
  EXPECT_EQ(files, 1u);  // no temporary left behind
  std::ofstream(dir / "fedcba9876543210.json") << "{\"hash\": \"fedc";  // a torn file reads as no record
  EXPECT_FALSE(study::read_record(dir, "fedcba9876543210"));
  EXPECT_NE(study::hash_text("a: 1\n"), study::hash_text("a: 2\n"));
  EXPECT_EQ(study::hash_text(""), "cbf29ce484222325");  // FNV-1a 64 offset basis: the empty text's hash
}

TEST(StudyOverrides, ScopedOverridesApplyToTheirCaseFileOnly) {
  Folder f("featherfold_test_scoped_overrides");
  const auto base = f.write("base.yaml", kBaseline);
  const auto other = f.write("other.yaml", kBaseline);
  YAML::Node scale(YAML::NodeType::Map);
  scale["scale"] = "2";
  const ScopedCaseOverrides scope(base, {{"rotor.precone_deg", YAML::Node("2.5"), "s.yaml", 7, "sweeps[0]"},
                                         {"rotor.sections.gj", scale, "s.yaml", 8, "sweeps[1]"}});
  const auto a = open_case_file(base);
  EXPECT_EQ(a.root["rotor"]["precone_deg"].as<double>(), 2.5);
  EXPECT_EQ(a.root["rotor"]["sections"]["rows"][1][1].as<double>(), 40.0);
  const auto b = open_case_file(other);
  EXPECT_EQ(b.root["rotor"]["precone_deg"].as<double>(), 1.5);
  const ScopedCaseOverrides bad(base, {{"rotor.nothing.here", YAML::Node("1"), "s.yaml", 12, "sweeps[2]"}});
  const auto issue = first_issue([&] { static_cast<void>(open_case_file(base)); });
  EXPECT_EQ(issue.file, "s.yaml");
  EXPECT_EQ(issue.line, 12);
  EXPECT_EQ(issue.key_path, "sweeps[2]");
}

// A limits baseline that runs another file's feather-stop model: its own `limits.` keys stay with it, every other
// key path goes to the file it names (checked against that file, a case's own featherstop_case followed), and the
// two scopes nest: each file opened sees its own overrides only.
TEST(StudyOverrides, ALimitsBaselinesOtherKeysGoToItsFeatherStopCase) {
  Folder f("featherfold_test_referenced_overrides");
  f.write("fs.yaml", kBaseline);
  f.write("fs2.yaml", kBaseline);
  const auto base = f.write("limits.yaml", "units: SI\nlimits:\n  featherstop_case: fs.yaml\n  hover_rpm: 300\n");
  const auto spec = io::parse_study(R"(baseline: limits.yaml
command: limits
cases:
  - name: a
    overrides: {limits.hover_rpm: 250, rotor.precone_deg: 2.5}
  - name: b
    overrides: {limits.featherstop_case: fs2.yaml, rotor.sections.gj: {scale: 2}}
)",
                                    "s.yaml", f.dir.string());
  EXPECT_EQ(spec.own_section, "limits");
  const auto fs1 = (f.dir / "fs.yaml").lexically_normal().string(), fs2 = (f.dir / "fs2.yaml").lexically_normal().string();
  EXPECT_EQ(spec.referenced_case, fs1);
  const auto cases = study::expand(spec);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_TRUE(study::baseline_key(spec, "limits.hover_rpm"));
  EXPECT_FALSE(study::baseline_key(spec, "rotor.precone_deg"));
  EXPECT_FALSE(study::baseline_key(spec, "aircraft"));
  const auto a = study::scoped_files(spec, cases[0]);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].file, spec.baseline);
  ASSERT_EQ(a[0].overrides.size(), 1u);
  EXPECT_EQ(a[0].overrides[0].key_path, "limits.hover_rpm");
  EXPECT_EQ(a[1].file, fs1);
  ASSERT_EQ(a[1].overrides.size(), 1u);
  EXPECT_EQ(study::referenced_case(spec, cases[1].overrides), fs2);  // the case names its own
  {
    const ScopedCaseOverrides outer(a[0].file, a[0].overrides);
    const ScopedCaseOverrides inner(a[1].file, a[1].overrides);
    EXPECT_EQ(open_case_file(base).root["limits"]["hover_rpm"].as<double>(), 250.0);  // the outer scope's file
    EXPECT_EQ(open_case_file(fs1).root["rotor"]["precone_deg"].as<double>(), 2.5);
    EXPECT_EQ(open_case_file(fs2).root["rotor"]["precone_deg"].as<double>(), 1.5);  // neither scope's
  }
  EXPECT_EQ(open_case_file(fs1).root["rotor"]["precone_deg"].as<double>(), 1.5);  // both scopes gone
  // a key path the feather-stop case lacks: reported against it, at the study file's line
  try {
    (void)io::parse_study("baseline: limits.yaml\ncommand: limits\ncases:\n  - name: c\n    overrides: {rotor.nothing: 1}\n",
                          "s.yaml", f.dir.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("s.yaml:5"), std::string::npos) << m;
    EXPECT_NE(m.find("fs.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("no key 'nothing'"), std::string::npos) << m;
  }
}

TEST(StudyInput, ReadsSweepsCasesAndCollect) {
  Folder f("featherfold_test_study_input");
  f.write("base.yaml", kBaseline);
  const auto spec = io::parse_study(R"(baseline: base.yaml
command: modes blade
combine: product
sweeps:
  - {key: rotor.hub_restraint, set: [0, 338, 1200], unit: in-lb/rad, name: k_a}
  - {key: rotor.sections.gj, scale: {from: 0.5, to: 2, count: 3, spacing: log}}
cases:
  - name: geared
    overrides: {rotor.mode: gimbal, rotor.precone_deg: {scale: 2}}
collect:
  - {name: f1, path: "cases[0].modes[1].frequency_hz", unit: Hz}
)",
                                    "s.yaml", f.dir.string());
  EXPECT_EQ(spec.command, "modes blade");
  ASSERT_EQ(spec.sweeps.size(), 2u);
  EXPECT_EQ(spec.sweeps[0].name, "k_a");
  EXPECT_EQ(spec.sweeps[0].values.size(), 3u);
  ASSERT_TRUE(spec.sweeps[1].range);
  EXPECT_TRUE(spec.sweeps[1].range->log);
  ASSERT_EQ(spec.cases.size(), 1u);
  EXPECT_EQ(spec.cases[0].overrides[1].mode, study::Mode::scale);
  EXPECT_EQ(study::expand(spec).size(), 10u);  // 3 x 3 + 1 named
}

TEST(StudyInput, ErrorsNameFileLineAndKey) {
  Folder f("featherfold_test_study_errors");
  f.write("base.yaml", kBaseline);
  auto parse = [&](const std::string& text) { return io::parse_study(text, "s.yaml", f.dir.string()); };
  auto issue = first_issue([&] { parse("baseline: base.yaml\ncommand: flutter\nsweeps:\n  - {key: rotor.hub_restraint, sett: [1]}\n"); });
  EXPECT_EQ(issue.line, 4);
  EXPECT_EQ(issue.key_path, "sweeps[0].sett");  // unknown key
  issue = first_issue([&] { parse("baseline: base.yaml\ncommand: flutter\nsweeps:\n  - key: rotor.hub_restraint\n    scale: [1, two]\n"); });
  EXPECT_EQ(issue.line, 5);
  EXPECT_EQ(issue.key_path, "sweeps[0].scale[1]");  // wrong type
  issue = first_issue([&] { parse("baseline: base.yaml\ncommand: flutter\nsweeps:\n  - key: rotor.hub_restraint\n    set: {from: 1, to: 2, count: 2.5}\n"); });
  EXPECT_EQ(issue.line, 5);
  EXPECT_EQ(issue.key_path, "sweeps[0].set.count");  // bad range
  issue = first_issue([&] { parse("baseline: base.yaml\ncommand: flutter\nsweeps:\n  - key: rotor.hub_restrain\n    set: [1]\n"); });
  EXPECT_EQ(issue.line, 4);
  EXPECT_EQ(issue.key_path, "sweeps[0].key");  // unknown key path of the baseline
  EXPECT_NE(issue.found.find("hub_restrain"), std::string::npos);
  issue = first_issue([&] { parse("baseline: base.yaml\ncommand: flutter\ncases:\n  - name: a\n    overrides: {rotor.sections.ej: {scale: 2}}\n"); });
  EXPECT_EQ(issue.line, 5);
  EXPECT_EQ(issue.key_path, "cases[0].overrides.rotor.sections.ej");  // no such column
  issue = first_issue([&] { parse("baseline: base.yaml\ncommand: flap\ncases: [{name: a}]\n"); });
  EXPECT_EQ(issue.line, 2);
  EXPECT_EQ(issue.key_path, "command");
  // the path syntax is checked when the study is expanded
  const auto spec = parse("baseline: base.yaml\ncommand: fan\ncases: [{name: a}]\ncollect: [{name: q, path: \"a[0\"}]\n");
  issue = first_issue([&] { static_cast<void>(study::expand(spec)); });
  EXPECT_EQ(issue.line, 4);
  EXPECT_EQ(issue.key_path, "collect[0].path");
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
