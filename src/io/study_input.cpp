// Study files: every key checked (unknown keys are errors), values and ranges read, key paths checked on the baseline.
#include "io/study_input.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/diagnostics.hpp"
#include "core/input.hpp"

namespace ff::io {

namespace {

int study_line(const YAML::Node& n) { return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }


struct StudyReader {
  std::string file;
  std::vector<InputIssue> issues;

  void problem(const YAML::Node& n, int fallback_line, const std::string& key, const std::string& expected) {
    issues.push_back({file, n.IsDefined() ? study_line(n) : fallback_line, key, expected, describe_found(n)});
  }
  // Unknown keys of a map are errors.
  void check_keys(const YAML::Node& m, const std::string& path, const std::set<std::string>& known) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    for (const auto& kv : m) {
      const auto key = kv.first.Scalar();
      if (!known.count(key))
        issues.push_back({file, study_line(kv.first), path.empty() ? key : path + "." + key, "a known key: " + list,
                          "unknown key '" + key + "'"});
    }
  }
  std::string text(const YAML::Node& m, const std::string& key, const std::string& path, bool required) {
    const auto n = m[key];
    const auto where = path.empty() ? key : path + "." + key;
    if (!n.IsDefined()) {
      if (required) issues.push_back({file, study_line(m), where, "a text", "nothing (required key missing)"});
      return "";
    }
    if (!n.IsScalar() || n.Scalar().empty()) {
      problem(n, study_line(m), where, "a text");
      return "";
    }
    return n.Scalar();
  }
  std::optional<double> number(const YAML::Node& n, const std::string& where, int fallback) {
    if (n.IsDefined() && n.IsScalar()) {
      const auto v = study::Value::of_text(n.Scalar());
      if (v.number) return v.number;
    }
    problem(n, fallback, where, "a number");
    return std::nullopt;
  }

  // A list of scalars, or a range {from, to, count, spacing: linear | log} (checked by study::expand).
  void values(const YAML::Node& n, const std::string& where, study::Sweep& sw) {
    if (n.IsDefined() && n.IsSequence()) {
      if (n.size() == 0) problem(n, 0, where, "a non-empty list of values");
      for (std::size_t i = 0; i < n.size(); ++i) {
        const auto e = n[i];
        const auto at = fmt::format("{}[{}]", where, i);
        if (!e.IsScalar()) {
          problem(e, study_line(n), at, "a single value (a number or a word)");
          continue;
        }
        auto v = study::Value::of_text(e.Scalar());
        if (sw.mode == study::Mode::scale && !v.number) {
          problem(e, study_line(n), at, "a number (a scale factor)");
          continue;
        }
        sw.values.push_back(std::move(v));
      }
      return;
    }
    if (n.IsDefined() && n.IsMap()) {
      check_keys(n, where, {"from", "to", "count", "spacing"});
      study::Range r;
      r.line = study_line(n);
      const auto from = number(n["from"], where + ".from", r.line);
      const auto to = number(n["to"], where + ".to", r.line);
      const auto c = n["count"];
      const auto cv = c.IsDefined() && c.IsScalar() ? study::Value::of_text(c.Scalar()).number : std::nullopt;
      if (!cv || *cv < 1 || *cv > 100000 || *cv != std::floor(*cv))
        problem(c, r.line, where + ".count", "a whole number of values in [1, 100000]");
      else
        r.count = static_cast<int>(*cv);
      const auto sp = n["spacing"];
      if (sp.IsDefined()) {
        if (sp.IsScalar() && (sp.Scalar() == "linear" || sp.Scalar() == "log"))
          r.log = sp.Scalar() == "log";
        else
          problem(sp, r.line, where + ".spacing", "linear or log");
      }
      if (!from || !to || r.count == 0) return;
      r.from = *from;
      r.to = *to;
      sw.range = r;
      return;
    }
    problem(n, 0, where, "a list of values or a range {from, to, count, spacing: linear | log}");
  }

  // An override value of a named case: a single value or {scale: k}.
  std::optional<study::Override> override_value(const std::string& key, const YAML::Node& v, const std::string& where) {
    if (v.IsScalar()) return study::Override{key, study::Mode::set, study::Value::of_text(v.Scalar()), study_line(v), where};
    if (v.IsMap() && v.size() == 1 && v["scale"].IsDefined()) {
      const auto k = number(v["scale"], where + ".scale", study_line(v));
      if (!k) return std::nullopt;
      return study::Override{key, study::Mode::scale, study::Value::of_text(v["scale"].Scalar()), study_line(v), where};
    }
    if (v.IsSequence() || v.IsMap()) {  // a list or map value, kept as YAML text
      study::Value y{YAML::Dump(v), std::nullopt, true};
      return study::Override{key, study::Mode::set, y, study_line(v), where};
    }
    problem(v, 0, where, "a value or {scale: k}");
    return std::nullopt;
  }
};

// Whether a key path (or a table column at its end) exists in the resolved baseline.
std::string missing_key(const YAML::Node& root, const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (parts.empty() || path.back() == '.') return "an empty key";
  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const YAML::Node& cn = node;
    const bool table = cn.IsMap() && cn["columns"].IsDefined() && cn["columns"].IsSequence() && cn["rows"].IsDefined();
    if (table && i + 1 == parts.size()) {
      for (const auto& c : cn["columns"])
        if (c.IsScalar() && c.Scalar() == parts[i]) return "";
      return fmt::format("no column '{}' in the table '{}'", parts[i], walked);
    }
    if (!cn.IsMap() || !cn[parts[i]].IsDefined())
      return fmt::format("no key '{}'{}", parts[i], walked.empty() ? "" : " under '" + walked + "'");
    node.reset(cn[parts[i]]);
    walked += (walked.empty() ? "" : ".") + parts[i];
  }
  return "";
}

study::Spec read(const YAML::Node& root, const std::string& name, const std::filesystem::path& dir) {
  StudyReader r{name, {}};
  study::Spec spec;
  spec.file = name;
  if (!root.IsMap()) throw InputError({{name, 1, "", "a YAML map of study keys at the top level", describe_found(root)}});
  r.check_keys(root, "", {"title", "baseline", "command", "combine", "overrides", "sweeps", "cases", "collect"});
  const auto baseline = r.text(root, "baseline", "", true);
  if (!baseline.empty()) spec.baseline = (dir / baseline).lexically_normal().string();
  spec.command = r.text(root, "command", "", true);
  if (!spec.command.empty()) {
    const auto& known = study_commands();
    if (std::find(known.begin(), known.end(), spec.command) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      r.problem(root["command"], 1, "command", "one of: " + list);
    }
  }
  if (root["combine"].IsDefined()) {
    const auto c = root["combine"];
    spec.combine_line = study_line(c);
    if (c.IsScalar() && c.Scalar() == "zip")
      spec.combine = study::Combine::zip;
    else if (!(c.IsScalar() && c.Scalar() == "product"))
      r.problem(c, 1, "combine", "product or zip");
  }
  const auto common = root["overrides"];
  if (common.IsDefined() && !common.IsMap()) r.problem(common, 1, "overrides", "a map of KEY.PATH: value | {scale: k}");
  if (common.IsDefined() && common.IsMap())
    for (const auto& kv : common) {
      const auto key = kv.first.Scalar();
      if (auto ov = r.override_value(key, kv.second, "overrides." + key)) {
        ov->line = study_line(kv.first);
        spec.overrides.push_back(std::move(*ov));
      }
    }
  const auto sweeps = root["sweeps"];
  if (sweeps.IsDefined() && !sweeps.IsSequence()) r.problem(sweeps, 1, "sweeps", "a list of sweeps {key, set | scale, name, unit}");
  if (sweeps.IsDefined() && sweeps.IsSequence())
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      const auto s = sweeps[i];
      const auto where = fmt::format("sweeps[{}]", i);
      if (!s.IsMap()) {
        r.problem(s, study_line(sweeps), where, "a sweep {key, set | scale, name, unit}");
        continue;
      }
      r.check_keys(s, where, {"key", "name", "unit", "set", "scale"});
      study::Sweep sw;
      sw.line = study_line(s);
      sw.key_path = r.text(s, "key", where, true);
      const auto last = sw.key_path.substr(sw.key_path.rfind('.') + 1);
      sw.name = s["name"].IsDefined() ? r.text(s, "name", where, true) : last;
      sw.unit = r.text(s, "unit", where, false);
      const bool set = s["set"].IsDefined();
      const bool scale = s["scale"].IsDefined();
      if (set == scale) {
        r.issues.push_back({name, sw.line, where, "one of `set:` (values) or `scale:` (factors)",
                            set ? "both" : "neither"});
        continue;
      }
      sw.mode = set ? study::Mode::set : study::Mode::scale;
      r.values(s[set ? "set" : "scale"], where + (set ? ".set" : ".scale"), sw);
      spec.sweeps.push_back(std::move(sw));
    }
  std::set<std::string> names;
  for (const auto& s : spec.sweeps)
    if (!names.insert(s.name).second)
      r.issues.push_back({name, s.line, "sweeps", "each sweep with its own name (give `name:`)", "'" + s.name + "' twice"});
  const auto cases = root["cases"];
  if (cases.IsDefined() && !cases.IsSequence()) r.problem(cases, 1, "cases", "a list of named cases {name, overrides}");
  if (cases.IsDefined() && cases.IsSequence())
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const auto c = cases[i];
      const auto where = fmt::format("cases[{}]", i);
      if (!c.IsMap()) {
        r.problem(c, study_line(cases), where, "a named case {name, overrides}");
        continue;
      }
      r.check_keys(c, where, {"name", "overrides"});
      study::NamedCase nc;
      nc.line = study_line(c);
      nc.name = r.text(c, "name", where, true);
      const auto o = c["overrides"];
      if (o.IsDefined() && !o.IsMap()) r.problem(o, nc.line, where + ".overrides", "a map of KEY.PATH: value | {scale: k}");
      if (o.IsDefined() && o.IsMap())
        for (const auto& kv : o) {
          const auto key = kv.first.Scalar();
          if (auto ov = r.override_value(key, kv.second, where + ".overrides." + key)) {
            ov->line = study_line(kv.first);
            nc.overrides.push_back(std::move(*ov));
          }
        }
      spec.cases.push_back(std::move(nc));
    }
  if (spec.sweeps.empty() && spec.cases.empty())
    r.issues.push_back({name, 1, "sweeps", "at least one sweep or named case", "none"});
  const auto collect = root["collect"];
  if (collect.IsDefined() && !collect.IsSequence()) r.problem(collect, 1, "collect", "a list of {name, path, unit}");
  if (collect.IsDefined() && collect.IsSequence())
    for (std::size_t i = 0; i < collect.size(); ++i) {
      const auto q = collect[i];
      const auto where = fmt::format("collect[{}]", i);
      if (!q.IsMap()) {
        r.problem(q, study_line(collect), where, "a quantity {name, path, unit}");
        continue;
      }
      r.check_keys(q, where, {"name", "path", "unit"});
      study::Quantity quantity{study_line(q["path"]), r.text(q, "name", where, true), r.text(q, "path", where, true),
                               r.text(q, "unit", where, false)};
      spec.collect.push_back(std::move(quantity));
    }
  if (!r.issues.empty()) throw InputError(r.issues);

  // A baseline that runs another case file's model: overrides outside its own section go to that file.
  const auto base = open_case_file(spec.baseline);
  for (const auto& [command, section, key] : {std::array<const char*, 3>{"limits", "limits", "featherstop_case"},
                                              std::array<const char*, 3>{"gust", "gust", "folding_case"}}) {
    if (spec.command != command) continue;
    const YAML::Node sec = base.root[section];
    const YAML::Node ref = sec.IsMap() ? sec[key] : YAML::Node();
    spec.own_section = section;
    spec.reference_key = key;
    if (ref.IsDefined() && ref.IsScalar() && !base.root[command == std::string("limits") ? "featherstop" : "folding"].IsDefined())
      spec.referenced_case = (std::filesystem::path(spec.baseline).parent_path() / ref.Scalar()).lexically_normal().string();
  }
  // Every swept and overridden key path exists in the file it applies to: the baseline (with its aircraft and
  // overrides), or the case file the baseline (or the case) names for its model.
  std::map<std::string, YAML::Node> referenced;
  auto check = [&](const std::string& key_path, const std::string& ref, int line, const std::string& where) {
    const bool own = study::baseline_key(spec, key_path) || ref.empty();
    if (!own && !referenced.count(ref)) {
      std::error_code no_file;
      if (!std::filesystem::is_regular_file(ref, no_file)) {
        r.issues.push_back({name, line, where, "a key path of the case file " + ref + " (named by the baseline's " +
                            spec.own_section + "." + spec.reference_key + ")", "no such file"});
        return;
      }
      referenced.emplace(ref, open_case_file(ref).root);
    }
    const std::string file = own ? spec.baseline : ref;
    if (const auto miss = missing_key(own ? base.root : referenced.at(ref), key_path); !miss.empty())
      r.issues.push_back({name, line, where, "a key path of the " + std::string(own ? "baseline " : "case file ") + file +
                          " (or its aircraft file)", miss});
  };
  for (std::size_t i = 0; i < spec.sweeps.size(); ++i)
    check(spec.sweeps[i].key_path, spec.referenced_case, study_line(sweeps[i]["key"]), fmt::format("sweeps[{}].key", i));
  for (const auto& o : spec.overrides) check(o.key_path, spec.referenced_case, o.line, o.where);
  for (const auto& nc : spec.cases) {
    auto overrides = spec.overrides;
    overrides.insert(overrides.end(), nc.overrides.begin(), nc.overrides.end());
    const auto ref = study::referenced_case(spec, overrides);
    for (const auto& o : nc.overrides) check(o.key_path, ref, o.line, o.where);
  }
  if (!r.issues.empty()) throw InputError(r.issues);
  return spec;
}

}  // namespace

const std::vector<std::string>& study_commands() {
  static const std::vector<std::string> k{"modes blade", "modes airframe", "fan", "flutter", "gust", "featherstop", "stability",
                                          "limits"};
  return k;
}

study::Spec parse_study(const std::string& text, const std::string& name, const std::string& dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({{name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "valid YAML", e.msg}});
  }
  check_document(root, name);
  return read(root, name, dir);
}

study::Spec load_study(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({{path, 0, "", "a readable study file", "no such file or it cannot be read"}});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_study(ss.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace ff::io
