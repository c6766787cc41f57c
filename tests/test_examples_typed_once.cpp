// Each example configuration types its wing and blade tables once: no two tables under examples/ (or in one
// file, except YAML aliases of one table) hold the same stiffness column; and its scalar properties once: no
// override restates the value its base already has, and no property override is repeated in two files; and no
// analysis case types aircraft hardware (the feather-stop keys kept for older case files).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "test_support.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace fs = std::filesystem;

namespace {

struct Table {
  std::string where;  ///< file and key path
  YAML::Node node;
  std::vector<double> gj;
};

void collect(const YAML::Node& n, const std::string& where, std::vector<Table>& out) {
  if (n.IsMap()) {
    const YAML::Node cols = n["columns"], rows = n["rows"];  // absent keys: invalid nodes, tested before use
    if (cols && rows && cols.IsSequence() && rows.IsSequence()) {
      for (std::size_t c = 0; c < cols.size(); ++c) {
        if (!cols[c].IsScalar() || cols[c].Scalar() != "gj") continue;
        Table t{where, n, {}};
        for (const auto& row : n["rows"])
          if (row.IsSequence() && row.size() > c) t.gj.push_back(row[c].as<double>());
        out.push_back(t);
      }
      return;
    }
    for (const auto& kv : n) collect(kv.second, where + "." + kv.first.as<std::string>(), out);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) collect(n[i], where + "[" + std::to_string(i) + "]", out);
  }
}

/// Pairs of tables typed twice (same gj column, at least two rows, not one node reached through an alias).
std::vector<std::string> typed_twice(const fs::path& dir) {
  std::vector<Table> tables;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".yaml") collect(YAML::LoadFile(e.path().string()), e.path().string() + ":", tables);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < tables.size(); ++i)
    for (std::size_t j = i + 1; j < tables.size(); ++j)
      if (tables[i].gj.size() >= 2 && tables[i].gj == tables[j].gj && !tables[i].node.is(tables[j].node))
        out.push_back(tables[i].where + " and " + tables[j].where);
  return out;
}

// ---- scalar properties ----
// A case (or derived aircraft file, or study case) overrides keys of its base by path. An override that gives
// a key the value its base already has types that value twice; an override with another value is a variant.
// A property override (a key of the aircraft sections, or a case key that holds an aircraft property) typed in
// two files with the same value on the same base types that variant twice: it belongs in one file (an aircraft
// file derived from the base, for example).

using Files = std::map<fs::path, YAML::Node>;

Files load_all(const fs::path& dir) {
  Files f;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".yaml") f[e.path().lexically_normal()] = YAML::LoadFile(e.path().string());
  return f;
}

std::optional<YAML::Node> walk(YAML::Node n, const std::string& key_path) {
  std::stringstream ss(key_path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!n.IsMap() || !n[part]) return std::nullopt;
    n.reset(n[part]);
  }
  return n;
}

// The value of `key_path` a file gives its users: its own override, else its typed value, else its aircraft's
// (`aircraft`: the file's own include unless a study case replaces it). None: not typed anywhere on the chain.
std::optional<YAML::Node> value_in(const Files& files, const fs::path& file, const std::string& key_path,
                                   const std::optional<fs::path>& aircraft = std::nullopt, int depth = 0) {
  const auto it = files.find(file);
  if (it == files.end() || depth > 4) return std::nullopt;
  const YAML::Node& root = it->second;
  if (root["overrides"] && root["overrides"].IsMap() && root["overrides"][key_path]) return root["overrides"][key_path];
  if (auto v = walk(root, key_path)) return v;
  std::optional<fs::path> base = aircraft;
  if (!base && root["aircraft"] && root["aircraft"].IsScalar())
    base = (file.parent_path() / root["aircraft"].Scalar()).lexically_normal();
  return base ? value_in(files, *base, key_path, std::nullopt, depth + 1) : std::nullopt;
}

bool same_value(const YAML::Node& a, const YAML::Node& b) {
  if (a.IsScalar() && b.IsScalar()) {
    double x = 0, y = 0;
    if (YAML::convert<double>::decode(a, x) && YAML::convert<double>::decode(b, y)) return x == y;
    return a.Scalar() == b.Scalar();
  }
  if (a.IsSequence() && b.IsSequence() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!same_value(a[i], b[i])) return false;
    return true;
  }
  return false;
}

// Case keys that hold an aircraft property, and the aircraft key each stands for (empty: none; the
// feather-stop reader takes its default from that aircraft key).
const std::map<std::string, std::string>& case_property_keys() {
  static const std::map<std::string, std::string> k{{"featherstop.rotor.hub_restraint.k_a", "rotor.hub_restraint"},
                                                    {"featherstop.rotor.hub_restraint.k_b", "rotor.hub_restraint"},
                                                    {"featherstop.rotor.ac_offset", ""},
                                                    {"featherstop.wing_pylon.wing_strips", ""}};
  return k;
}

bool is_aircraft_key(const std::string& key) {
  for (const char* s : {"rotor.", "airframe.", "folding.", "airfoils."})
    if (key.rfind(s, 0) == 0) return true;
  return false;
}

bool is_property(const std::string& key) {
  if (is_aircraft_key(key)) return true;
  for (const auto& [k, aircraft_key] : case_property_keys())
    if (key == k || key.rfind(k + ".", 0) == 0) return true;
  return false;
}

struct Override {
  std::string where;      ///< file (and study case) and key
  fs::path file;          ///< the file it is typed in
  fs::path base;          ///< the file whose values it changes
  std::optional<fs::path> aircraft;  ///< a study case's replacement aircraft
  std::string key;
  YAML::Node value;
};

void overrides_of(const YAML::Node& map, const std::string& where, const fs::path& file, const fs::path& base,
                  std::vector<Override>& out) {
  if (!map || !map.IsMap()) return;
  std::optional<fs::path> aircraft;
  if (map["aircraft"] && map["aircraft"].IsScalar())
    aircraft = (base.parent_path() / map["aircraft"].Scalar()).lexically_normal();  // from the baseline's folder
  for (const auto& kv : map) {
    const auto key = kv.first.as<std::string>();
    if (key != "aircraft") out.push_back({where + key, file, base, aircraft, key, kv.second});
  }
}

/// Scalar properties typed twice: overrides equal to their base's value (or a scale of 1), case keys equal to
/// the aircraft value they stand for, and property overrides repeated in two files on the same base.
std::vector<std::string> scalars_typed_twice(const fs::path& dir) {
  const Files files = load_all(dir);
  std::vector<Override> all;
  std::vector<std::string> out;
  for (const auto& [file, root] : files) {
    if (!root.IsMap()) continue;
    const std::string name = file.string();
    if (root["baseline"] && root["baseline"].IsScalar()) {  // a study
      const fs::path base = (file.parent_path() / root["baseline"].Scalar()).lexically_normal();
      overrides_of(root["overrides"], name + ": overrides.", file, base, all);
      if (root["cases"] && root["cases"].IsSequence())
        for (const auto& c : root["cases"])
          overrides_of(c["overrides"], name + ": case " + c["name"].as<std::string>("?") + ": overrides.", file, base, all);
      continue;
    }
    if (!root["aircraft"] || !root["aircraft"].IsScalar()) continue;
    const fs::path aircraft = (file.parent_path() / root["aircraft"].Scalar()).lexically_normal();
    overrides_of(root["overrides"], name + ": overrides.", file, aircraft, all);
    // case keys that stand for an aircraft key, typed in the case's own sections
    for (const auto& [key, aircraft_key] : case_property_keys()) {
      if (aircraft_key.empty()) continue;
      const auto v = walk(root, key);
      const auto a = value_in(files, aircraft, aircraft_key);
      if (v && a && same_value(*v, *a))
        out.push_back(name + ": " + key + " = " + v->as<std::string>("?") + ", the value of " + aircraft_key +
                      " in " + aircraft.string());
    }
  }
  for (const auto& o : all) {
    if (o.value.IsMap() && o.value["scale"] && o.value["scale"].IsScalar() && o.value["scale"].as<double>(0) == 1.0) {
      out.push_back(o.where + ": a scale of 1");
      continue;
    }
    std::optional<YAML::Node> was;
    if (o.aircraft && is_aircraft_key(o.key)) was = value_in(files, *o.aircraft, o.key);
    else was = value_in(files, o.base, o.key, o.aircraft);
    const auto it = case_property_keys().find(o.key);
    if (!was && it != case_property_keys().end() && !it->second.empty())
      was = value_in(files, o.base, it->second, o.aircraft);
    if (was && same_value(o.value, *was)) out.push_back(o.where + ": the value its base " + o.base.string() + " has");
  }
  // the same property override, on the same base, in two files (aliases within one file type it once); a
  // study's short version (NAME_short.yaml beside NAME.yaml: the subset of its cases the tests run) restates
  // the full study's variations by design and is not counted
  const auto is_short_version = [](const fs::path& f) {
    const std::string stem = f.stem().string();
    return stem.size() > 6 && stem.ends_with("_short") &&
           fs::exists(f.parent_path() / (stem.substr(0, stem.size() - 6) + ".yaml"));
  };
  std::map<std::string, std::set<fs::path>> typed;
  for (const auto& o : all)
    if (is_property(o.key) && !is_short_version(o.file))
      typed[(o.aircraft ? *o.aircraft : o.base).string() + " " + o.key + " = " + YAML::Dump(o.value)].insert(o.file);
  for (const auto& [what, in] : typed)
    if (in.size() > 1) {
      std::string list;
      for (const auto& f : in) list += " " + f.string();
      out.push_back(what + " typed in " + std::to_string(in.size()) + " files:" + list);
    }
  return out;
}

// ---- aircraft hardware typed in an analysis case ----
// Keys a feather-stop (or stability) case can still type under featherstop: (read for older case files) that are
// aircraft hardware, and where the aircraft file holds each. An example case, study override or study sweep that
// types one types that hardware per case. Not listed (docs/CASE_FILES.md, What a case types): the run and
// modelling choices, and featherstop.rotor.hub_restraint (the Figure 34 sweep of the simulation's gimbal spring
// with the blade modes at the aircraft's; a variant, checked against the aircraft's value above) and
// featherstop.rotor.mast_length (a case without an airframe: section, e.g. examples/whirl_flutter).
const std::map<std::string, std::string>& case_hardware_keys() {
  static const std::map<std::string, std::string> k{
      {"featherstop.rotor.ac_offset", "rotor.ac_offset"},
      {"featherstop.rotor.airfoil", "rotor.airfoil (or a top-level airfoils: list)"},
      {"featherstop.rotor.stops", "rotor.flapping_stops"},
      {"featherstop.speed.drive.shaft_inertia", "drive.shaft_inertia"},
      {"featherstop.speed.drive.max_engine_torque", "drive.max_engine_torque"},
      {"featherstop.speed.drive.brake_torque", "drive.brake_torque"},
      {"featherstop.wing_pylon.wing_strips", "airframe.wing: its chord column, strip_lift_slope, strip_drag, strip_ac_offset"},
      {"featherstop.interference.wing_chord", "airframe.wing.sections (the tip chord)"},
      {"featherstop.interference.thickness_ratio", "airframe.wing.sections (the tip thickness_ratio)"},
      {"featherstop.interference.le_to_conversion_axis", "airframe.wing.sections elastic_axis, airframe.pylon.ca_offset_x"},
      {"featherstop.interference.sweep_deg", "airframe.wing.sweep_deg"},
      {"featherstop.interference.span_offset", "airframe.pylon.ca_offset_y"}};
  return k;
}

/// Hardware keys typed in case files (their own sections or overrides) and in studies (overrides, sweep keys).
std::vector<std::string> hardware_in_cases(const fs::path& dir) {
  std::vector<std::string> out;
  const auto check = [&](const std::string& where, const std::string& key) {
    for (const auto& [k, aircraft_key] : case_hardware_keys())
      if (key == k || key.rfind(k + ".", 0) == 0)
        out.push_back(where + key + ": aircraft hardware, typed in the aircraft file as " + aircraft_key);
  };
  const auto overrides = [&](const YAML::Node& m, const std::string& where) {
    if (m && m.IsMap())
      for (const auto& kv : m) check(where, kv.first.as<std::string>());
  };
  for (const auto& [file, root] : load_all(dir)) {
    if (!root.IsMap()) continue;
    const std::string name = file.string() + ": ";
    for (const auto& kv : case_hardware_keys())
      if (walk(root, kv.first)) check(name, kv.first);
    overrides(root["overrides"], name + "overrides.");
    if (root["cases"] && root["cases"].IsSequence())
      for (const auto& c : root["cases"]) overrides(c["overrides"], name + "case " + c["name"].as<std::string>("?") + ": overrides.");
    if (root["sweeps"] && root["sweeps"].IsSequence())
      for (const auto& v : root["sweeps"])
        if (v.IsMap() && v["key"] && v["key"].IsScalar()) check(name + "sweeps: ", v["key"].Scalar());
  }
  return out;
}

}  // namespace

TEST(ExamplesTypedOnce, NoWingOrBladeTableAppearsTwice) {
  for (const auto& pair : typed_twice(FEATHERFOLD_EXAMPLES_DIR))
    ADD_FAILURE() << "one table typed twice: " << pair << " (keep it in aircraft.yaml; alias it there)";
}

TEST(ExamplesTypedOnce, TheCheckFindsACopyAndAcceptsAnAlias) {
  const ff::testing_support::ScratchFolder scratch("typed-once-tables");
  const fs::path& dir = scratch.dir;
  const char* table = "{columns: [span, gj], rows: [[0, 2.0e5], [1, 1.0e5]]}";
  std::ofstream(dir / "a.yaml") << "wing:\n  sections: &w " << table << "\nfolding:\n  sections: *w\n";
  EXPECT_TRUE(typed_twice(dir).empty());
  std::ofstream(dir / "b.yaml") << "wing:\n  sections: " << table << "\n";
  EXPECT_EQ(typed_twice(dir).size(), 2u);  // b's table against a's table node (reached twice through the alias)
}

TEST(ExamplesTypedOnce, NoScalarPropertyIsTypedTwice) {
  for (const auto& s : scalars_typed_twice(FEATHERFOLD_EXAMPLES_DIR))
    ADD_FAILURE() << "typed twice: " << s << " (type it once: in the aircraft file, or a derived aircraft file)";
}

TEST(ExamplesTypedOnce, TheScalarCheckFindsRestatedAndRepeatedValuesAndAcceptsVariants) {
  const ff::testing_support::ScratchFolder scratch("typed-once-scalars");
  const fs::path& dir = scratch.dir;
  const auto write = [&](const char* name, const std::string& text) { scratch.write(name, text); };
  write("aircraft.yaml", "units: SI\nrotor:\n  hub_restraint: 338\n  precone_deg: 2.5\n");
  write("variant.yaml", "units: SI\naircraft: aircraft.yaml\noverrides:\n  rotor.hub_restraint: 450\n"
                        "featherstop:\n  rotor:\n    hub_restraint: {k_a: 700}\n");
  EXPECT_TRUE(scalars_typed_twice(dir).empty());  // variants: other values than the aircraft's
  write("restated.yaml", "units: SI\naircraft: aircraft.yaml\noverrides:\n  rotor.precone_deg: 2.5\n"
                         "  rotor.hub_restraint: {scale: 1}\nfeatherstop:\n  rotor:\n    hub_restraint: {k_a: 338}\n");
  EXPECT_EQ(scalars_typed_twice(dir).size(), 3u);  // the override, the scale of 1, the feather-stop key
  fs::remove(dir / "restated.yaml");
  write("again.yaml", "units: SI\naircraft: aircraft.yaml\noverrides:\n  rotor.hub_restraint: 450\n");
  EXPECT_EQ(scalars_typed_twice(dir).size(), 1u);  // variant.yaml's override typed again
  write("again.yaml", "baseline: variant.yaml\ncommand: fan\ncases:\n  - {name: a, overrides: {aircraft: aircraft.yaml, "
                      "featherstop.wing_pylon.wing_strips.ac_offset: {scale: 2}}}\n"
                      "  - {name: b, overrides: {featherstop.wing_pylon.wing_strips.ac_offset: {scale: 2}}}\n");
  EXPECT_TRUE(scalars_typed_twice(dir).empty());  // on two bases (aircraft.yaml, variant.yaml): two variants
  write("again2.yaml", "baseline: variant.yaml\ncommand: fan\ncases:\n  - {name: c, overrides: {aircraft: aircraft.yaml, "
                       "featherstop.wing_pylon.wing_strips.ac_offset: {scale: 2}}}\n");
  EXPECT_EQ(scalars_typed_twice(dir).size(), 1u);  // the same study-case override in a second study file
  fs::rename(dir / "again2.yaml", dir / "again_short.yaml");
  EXPECT_TRUE(scalars_typed_twice(dir).empty());  // a short version beside its full study restates it by design
  fs::rename(dir / "again_short.yaml", dir / "other_short.yaml");
  EXPECT_EQ(scalars_typed_twice(dir).size(), 1u);  // without its full study (other.yaml) it counts
}

TEST(ExamplesTypedOnce, NoAircraftHardwareIsTypedInAnAnalysisCase) {
  for (const auto& s : hardware_in_cases(FEATHERFOLD_EXAMPLES_DIR)) ADD_FAILURE() << s;
}

TEST(ExamplesTypedOnce, TheHardwareCheckFindsCaseKeysOverridesAndSweepsAndAcceptsRunChoices) {
  const ff::testing_support::ScratchFolder scratch("typed-once-hardware");
  const fs::path& dir = scratch.dir;
  const auto write = [&](const char* name, const std::string& text) { scratch.write(name, text); };
  write("aircraft.yaml", "units: SI\nrotor:\n  ac_offset: 0.0\ndrive:\n  shaft_inertia: 1.0\n");
  write("case.yaml", "units: SI\naircraft: aircraft.yaml\nfeatherstop:\n  rotor:\n    strip_count: 10\n"
                     "    flapping: gimbal\n  speed:\n    mode: free\n    drive: {engine_torque: 0}\n"
                     "  run: {end_time: 1.0}\n");
  EXPECT_TRUE(hardware_in_cases(dir).empty());  // run and modelling choices only
  write("case.yaml", "units: SI\naircraft: aircraft.yaml\nfeatherstop:\n  rotor:\n    ac_offset: 0.0\n"
                     "    stops: {lower_deg: -12, upper_deg: 12, stiffness: 1.0e5}\n  speed:\n    drive: {shaft_inertia: 1.0}\n"
                     "  wing_pylon:\n    wing_strips: {lift_slope: 6.2832}\n");
  EXPECT_EQ(hardware_in_cases(dir).size(), 4u);  // ac_offset, stops, shaft_inertia, wing_strips
  fs::remove(dir / "case.yaml");
  write("study.yaml", "baseline: aircraft.yaml\ncommand: featherstop\n"
                      "overrides: {featherstop.rotor.airfoil: naca0012}\n"
                      "cases:\n  - {name: a, overrides: {featherstop.speed.drive.shaft_inertia: 2.0, featherstop.run.end_time: 2}}\n"
                      "sweeps:\n  - {key: featherstop.wing_pylon.wing_strips.ac_offset, set: [0, 1]}\n"
                      "  - {key: featherstop.controls.collective.t2, set: [1, 2]}\n");
  EXPECT_EQ(hardware_in_cases(dir).size(), 3u);  // the airfoil override, the case's shaft inertia, the sweep key
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
