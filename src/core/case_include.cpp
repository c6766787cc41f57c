// `aircraft:` includes and `overrides:` of case files (see case_include.hpp).
#include "core/case_include.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

namespace ff {

namespace {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string cur;
  for (char ch : path) {
    if (ch == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  parts.push_back(cur);
  return parts;
}

// (a missing key's node is undefined; asking it for its type throws, so check IsDefined first)
bool is_seq(const YAML::Node& n) { return n.IsDefined() && n.IsSequence(); }
bool is_table(const YAML::Node& n) { return n.IsMap() && is_seq(n["columns"]) && is_seq(n["rows"]); }

struct Includer {
  CaseFile& file;
  std::string case_name;
  std::string aircraft_name;
  std::vector<InputIssue> issues;
  std::vector<std::string> sections;

  // Merges `from` (aircraft) into `into` (case) below `path`.
  void merge(YAML::Node into, const YAML::Node& from, const std::string& path) {
    for (const auto& kv : from) {
      const auto key = kv.first.as<std::string>();
      const std::string sub = path.empty() ? key : path + "." + key;
      const YAML::Node& cinto = into;
      const YAML::Node mine = cinto[key];
      if (!mine.IsDefined()) {
        into[key] = kv.second;
        file.context->diagnostics.set_origin(sub, aircraft_name);
      } else if (mine.IsMap() && kv.second.IsMap() && !is_table(kv.second)) {
        merge(mine, kv.second, sub);
      } else {
        issues.push_back({case_name, line_of(mine), sub,
                          fmt::format("each property typed once: it is already in {}:{} (change it there or "
                                      "with `overrides:`)", aircraft_name, line_of(kv.second)),
                          "a second value"});
      }
    }
  }

  void include(const YAML::Node& inc, const std::filesystem::path& dir) {
    if (!inc.IsScalar()) {
      issues.push_back({case_name, line_of(inc), "aircraft", "the path of an aircraft file", "not a text"});
      return;
    }
    if (inc.Scalar().empty()) {
      issues.push_back({case_name, line_of(inc), "aircraft", "the path of an aircraft file", "an empty text"});
      return;
    }
    const auto path = (dir / inc.Scalar()).lexically_normal();
    aircraft_name = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {  // (yaml-cpp throws std::ios_base::failure on a folder)
      issues.push_back({case_name, line_of(inc), "aircraft", "a readable aircraft file",
                        fmt::format("{} is a folder", aircraft_name)});
      return;
    }
    YAML::Node a;
    try {
      a = YAML::LoadFile(aircraft_name);
    } catch (const YAML::BadFile&) {
      issues.push_back({case_name, line_of(inc), "aircraft", "a readable aircraft file",
                        fmt::format("{} cannot be read", aircraft_name)});
      return;
    } catch (const YAML::Exception& e) {
      issues.push_back({aircraft_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "valid YAML", e.msg});
      return;
    }
    if (!a.IsMap()) {
      issues.push_back({aircraft_name, 1, "", "a YAML map of sections at the top level", "something else"});
      return;
    }
    try {
      check_document(a, aircraft_name);
    } catch (const InputError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
      return;
    }
    const auto u = a["units"];
    if (!u.IsDefined() || !u.IsScalar() || u.Scalar() != file.context->units->name) {
      issues.push_back({aircraft_name, u.IsDefined() ? line_of(u) : 1, "units",
                        fmt::format("the unit system of the case that includes it ({})", file.context->units->name),
                        u.IsDefined() && u.IsScalar() ? u.Scalar() : std::string("none")});
      return;
    }
    if (a["aircraft"].IsDefined())
      issues.push_back({aircraft_name, line_of(a["aircraft"]), "aircraft", "an aircraft file that includes no other",
                        "an `aircraft:` key"});
    YAML::Node taken(YAML::NodeType::Map);
    for (const auto& kv : a) {
      const auto key = kv.first.as<std::string>();
      if (key == "units" || key == "title" || key == "aircraft") continue;
      taken[key] = kv.second;
      sections.push_back(key);
    }
    merge(file.root, taken, "");
  }

  void override_one(const std::string& key_path, const YAML::Node& value, int line) {
    override_at(key_path, value, line, case_name, "overrides." + key_path);
  }

  // Applies one override typed in `from` (the case file, or a study file) at `where`.
  void override_at(const std::string& key_path, const YAML::Node& value, int line, const std::string& from,
                   const std::string& where) {
    const auto parts = split_path(key_path);
    YAML::Node node = file.root;
    std::string walked;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      const YAML::Node& cn = node;
      if (!cn.IsMap() || !cn[parts[i]].IsDefined()) {
        issues.push_back({from, line, where, "a key path that exists in the case or its aircraft file",
                          fmt::format("no key '{}'{}", parts[i], walked.empty() ? "" : " under '" + walked + "'")});
        return;
      }
      node.reset(cn[parts[i]]);
      walked += (walked.empty() ? "" : ".") + parts[i];
    }
    const std::string& last = parts.back();
    const bool scale = value.IsMap() && value.size() == 1 && value["scale"].IsDefined();
    double factor = 1.0;
    if (scale) {
      try {
        factor = value["scale"].as<double>();
      } catch (const YAML::Exception&) {
        issues.push_back({from, line_of(value["scale"]), where + ".scale", "a number", "something else"});
        return;
      }
      if (!std::isfinite(factor) || std::abs(factor) > 1e18) {
        issues.push_back({from, line_of(value["scale"]), where + ".scale", "a finite scale factor", "'" + value["scale"].Scalar() + "'"});
        return;
      }
    }
    if (is_table(node)) {  // a column of a table
      const auto cols = node["columns"];
      std::size_t c = cols.size();
      for (std::size_t k = 0; k < cols.size(); ++k)
        if (cols[k].IsScalar() && cols[k].Scalar() == last) c = k;
      if (c == cols.size()) {
        issues.push_back({from, line, where, fmt::format("a column of the table '{}'", walked),
                          fmt::format("no column '{}'", last)});
        return;
      }
      if (!scale) {
        issues.push_back({from, line, where, "{scale: k} for a table column", "a plain value"});
        return;
      }
      for (auto row : node["rows"]) {
        if (!row.IsSequence() || row.size() <= c) continue;  // the table reader reports short rows
        try {
          row[c] = row[c].as<double>() * factor;
        } catch (const YAML::Exception&) {
          // left as typed: the table reader reports the non-number at its own line
        }
      }
      return;
    }
    if (!node.IsMap()) {
      issues.push_back({from, line, where, "a key path through maps", fmt::format("'{}' is not a map", walked)});
      return;
    }
    const YAML::Node& cn = node;
    if (scale) {
      const YAML::Node old = cn[last];
      double v = 0.0;
      try {
        v = old.as<double>();
      } catch (const YAML::Exception&) {
        issues.push_back({from, line, where, "{scale: k} on an existing number",
                          old.IsDefined() ? "not a number" : "no such key"});
        return;
      }
      node[last] = v * factor;
      return;
    }
    node[last] = value;
    file.context->diagnostics.set_origin(key_path, from, line);
  }

  void overrides(const YAML::Node& o) {
    if (!o.IsMap()) {
      issues.push_back({case_name, line_of(o), "overrides", "a map of KEY.PATH: value", "something else"});
      return;
    }
    for (const auto& kv : o) override_one(kv.first.as<std::string>(), kv.second, line_of(kv.first));
  }
};

thread_local const ScopedCaseOverrides* active_overrides = nullptr;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  const auto ca = std::filesystem::weakly_canonical(a, ec);
  const auto cb = std::filesystem::weakly_canonical(b, ec);
  return ec ? std::filesystem::path(a).lexically_normal() == std::filesystem::path(b).lexically_normal() : ca == cb;
}

}  // namespace

ScopedCaseOverrides::ScopedCaseOverrides(std::string path, std::vector<PathOverride> list)
    : case_path(std::move(path)), overrides(std::move(list)), previous_(active_overrides) {
  active_overrides = this;
}

ScopedCaseOverrides::~ScopedCaseOverrides() { active_overrides = previous_; }

void resolve_case_includes(CaseFile& file, const std::string& case_path) {
  const YAML::Node& root = file.root;
  const YAML::Node inc = root["aircraft"];
  const YAML::Node ovr = root["overrides"];
  const ScopedCaseOverrides* extra =
      active_overrides != nullptr && same_file(active_overrides->case_path, case_path) ? active_overrides : nullptr;
  if (!inc.IsDefined() && !ovr.IsDefined() && extra == nullptr) return;
  Includer in{file, case_path, {}, {}, {}};
  if (inc.IsDefined()) in.include(inc, std::filesystem::path(case_path).parent_path());
  if (in.issues.empty() && ovr.IsDefined()) in.overrides(ovr);
  if (in.issues.empty() && extra != nullptr)
    for (const auto& o : extra->overrides) in.override_at(o.key_path, o.value, o.line, o.file, o.where);
  if (!in.issues.empty()) throw InputError(in.issues);
  file.aircraft_file = in.aircraft_name;
  file.aircraft_sections = in.sections;
}

YAML::Node unmarked_copy(const YAML::Node& n) {
  if (n.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& e : n) out.push_back(unmarked_copy(e));
    return out;
  }
  if (n.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& kv : n) out[kv.first.Scalar()] = unmarked_copy(kv.second);
    return out;
  }
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  return YAML::Node();
}

}  // namespace ff
