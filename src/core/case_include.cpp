// `aircraft:` includes (also of derived aircraft files) and `overrides:` of case files (see case_include.hpp).
#include "core/case_include.hpp"

#include <algorithm>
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

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  const auto ca = std::filesystem::weakly_canonical(a, ec);
  const auto cb = std::filesystem::weakly_canonical(b, ec);
  return ec ? std::filesystem::path(a).lexically_normal() == std::filesystem::path(b).lexically_normal() : ca == cb;
}

struct Includer {
  CaseFile& file;
  std::string case_name;
  std::string aircraft_name;
  std::vector<InputIssue> issues;
  std::vector<std::string> sections;
  std::vector<std::pair<std::string, std::string>> taken_from;  ///< derived aircraft: key prefix -> file typed in

  // The file that typed the taken key `sub`: the longest prefix of `taken_from`, else the aircraft file.
  std::string typed_in(const std::string& sub) const {
    std::size_t best = 0;
    std::string f = aircraft_name;
    for (const auto& [prefix, name] : taken_from) {
      const bool below = sub.size() == prefix.size() || (sub.size() > prefix.size() && sub[prefix.size()] == '.');
      if (prefix.size() >= best && sub.compare(0, prefix.size(), prefix) == 0 && below) {
        best = prefix.size();
        f = name;
      }
    }
    return f;
  }

  // Merges `from` into `into` below `path`: the case's sections (`into_name` the case; `derived` false: each
  // new key's origin is set), or a derived aircraft file's sections into its base's (`derived` true).
  void merge(YAML::Node into, const YAML::Node& from, const std::string& path, const std::string& into_name,
             const std::string& from_name, bool derived) {
    for (const auto& kv : from) {
      const auto key = kv.first.as<std::string>();
      const std::string sub = path.empty() ? key : path + "." + key;
      const YAML::Node& cinto = into;
      const YAML::Node mine = cinto[key];
      if (!mine.IsDefined()) {
        into.force_insert(kv.first, kv.second);  // (the key node itself: its line for an unknown-key message)
        if (derived) {
          taken_from.emplace_back(sub, from_name);
        } else {
          file.context->diagnostics.set_origin(sub, typed_in(sub));
          for (const auto& [prefix, name] : taken_from)  // a derived file's keys below it
            if (prefix.size() > sub.size() && prefix.compare(0, sub.size(), sub) == 0 && prefix[sub.size()] == '.')
              file.context->diagnostics.set_origin(prefix, name);
        }
      } else if (mine.IsMap() && kv.second.IsMap() && !is_table(kv.second)) {
        merge(mine, kv.second, sub, into_name, from_name, derived);
      } else {
        issues.push_back({derived ? from_name : into_name, derived ? line_of(kv.second) : line_of(mine), sub,
                          fmt::format("each property typed once: it is already in {}:{} (change it there or "
                                      "with `overrides:`)", derived ? typed_in(sub) : from_name,
                                      derived ? line_of(mine) : line_of(kv.second)),
                          "a second value"});
      }
    }
  }

  // Reads the aircraft file `inc` names (relative to `dir`) into `out`; problems of the name at `from`:`line`.
  bool load(const YAML::Node& inc, const std::filesystem::path& dir, const std::string& from, int line,
            const std::string& where, std::string& name, YAML::Node& out) {
    if (!inc.IsScalar()) {
      issues.push_back({from, line, where, "the path of an aircraft file", "not a text"});
      return false;
    }
    if (inc.Scalar().empty()) {
      issues.push_back({from, line, where, "the path of an aircraft file", "an empty text"});
      return false;
    }
    const auto path = (dir / inc.Scalar()).lexically_normal();
    name = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {  // (yaml-cpp throws std::ios_base::failure on a folder)
      issues.push_back({from, line, where, "a readable aircraft file", fmt::format("{} is a folder", name)});
      return false;
    }
    YAML::Node a;
    try {
      a = YAML::LoadFile(name);
    } catch (const YAML::BadFile&) {
      issues.push_back({from, line, where, "a readable aircraft file", fmt::format("{} cannot be read", name)});
      return false;
    } catch (const YAML::Exception& e) {
      issues.push_back({name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "valid YAML", e.msg});
      return false;
    }
    if (!a.IsMap()) {
      issues.push_back({name, 1, "", "a YAML map of sections at the top level", "something else"});
      return false;
    }
    try {
      check_document(a, name);
    } catch (const InputError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
      return false;
    }
    const auto u = a["units"];
    if (!u.IsDefined() || !u.IsScalar() || u.Scalar() != file.context->units->name) {
      issues.push_back({name, u.IsDefined() ? line_of(u) : 1, "units",
                        fmt::format("the unit system of the case that includes it ({})", file.context->units->name),
                        u.IsDefined() && u.IsScalar() ? u.Scalar() : std::string("none")});
      return false;
    }
    out = a;
    return true;
  }

  // The sections of an aircraft file (all but units, title, aircraft and overrides).
  static YAML::Node sections_of(const YAML::Node& a) {
    YAML::Node taken(YAML::NodeType::Map);
    for (const auto& kv : a) {
      const auto key = kv.first.as<std::string>();
      if (key == "units" || key == "title" || key == "aircraft" || key == "overrides") continue;
      taken[key] = kv.second;
    }
    return taken;
  }

  // The sections `name` (loaded as `a`) gives its users. A file naming no base: its own. A derived file (it
  // names its base by `aircraft:`, relative to its own folder; the base may be derived too): the base's
  // sections, resolved the same way, its own keys merged key by key (typed once), then its `overrides:`.
  // `chain`: the files being resolved, the case first; a base already on it closes an include loop.
  static constexpr std::size_t kMaxChain = 8;  // derived levels below the case: far more than any deck needs
  bool resolve(const YAML::Node& a, const std::string& name, std::vector<std::string>& chain, YAML::Node& out) {
    YAML::Node taken = sections_of(a);
    const YAML::Node base_inc = a["aircraft"];
    if (!base_inc.IsDefined()) {
      if (a["overrides"].IsDefined()) {
        issues.push_back({name, line_of(a["overrides"]), "overrides",
                          "`overrides:` only in an aircraft file that names its base (`aircraft:`)",
                          "an `overrides:` key"});
        return false;
      }
      for (const auto& kv : taken) taken_from.emplace_back(kv.first.as<std::string>(), name);
      out = taken;
      return true;
    }
    std::string base_name;
    YAML::Node b;
    if (!load(base_inc, std::filesystem::path(name).parent_path(), name, line_of(base_inc), "aircraft", base_name, b))
      return false;
    std::string path_text;
    for (const auto& c : chain) path_text += c + " -> ";
    for (const auto& c : chain)
      if (same_file(c, base_name)) {
        issues.push_back({name, line_of(base_inc), "aircraft", "an include chain without a loop",
                          path_text + base_name});
        return false;
      }
    if (chain.size() > kMaxChain + 1) {  // the case and kMaxChain derived files already on it
      issues.push_back({name, line_of(base_inc), "aircraft",
                        fmt::format("at most {} derived aircraft files on one include chain", kMaxChain),
                        path_text + base_name});
      return false;
    }
    chain.push_back(base_name);
    YAML::Node resolved;
    const bool ok = resolve(b, base_name, chain, resolved);
    chain.pop_back();
    if (!ok) return false;
    merge(resolved, taken, "", base_name, name, true);
    const YAML::Node o = a["overrides"];
    if (o.IsDefined()) {
      if (!o.IsMap()) {
        issues.push_back({name, line_of(o), "overrides", "a map of KEY.PATH: value", "something else"});
        return false;
      }
      for (const auto& kv : o) {  // (`name` is on the chain: a `{from: FILE}` override must not lead back to it)
        const auto key = kv.first.as<std::string>();
        override_at(resolved, key, kv.second, line_of(kv.first), name, "overrides." + key, &chain);
      }
    }
    out = resolved;
    return issues.empty();
  }

  // `inc` (typed in `from` at `line`, key `where`) names the aircraft file the case includes.
  void include(const YAML::Node& inc, const std::filesystem::path& dir, const std::string& from, int line,
               const std::string& where) {
    YAML::Node a;
    if (!load(inc, dir, from, line, where, aircraft_name, a)) return;
    if (same_file(aircraft_name, case_name)) {
      issues.push_back({from, line, where, "an aircraft file other than the case file itself", aircraft_name});
      return;
    }
    std::vector<std::string> chain{case_name, aircraft_name};
    YAML::Node taken;
    if (!resolve(a, aircraft_name, chain, taken) || !issues.empty()) return;
    for (const auto& kv : taken) sections.push_back(kv.first.as<std::string>());
    merge(file.root, taken, "", case_name, aircraft_name, false);
  }

  // Every key path at and below `path` of `n` is `name`'s at the lines of the node's own marks: an origin set
  // before for a longer path (an override the replaced node had) is outranked, being set earlier.
  void origins_below(const YAML::Node& n, const std::string& path, const std::string& name) {
    file.context->diagnostics.set_origin(path, name, line_of(n));
    if (n.IsMap() && !is_table(n))
      for (const auto& kv : n) origins_below(kv.second, path + "." + kv.first.as<std::string>(), name);
  }

  // `{from: FILE}` (typed in `from` at `where`): the value `key_path` has in that aircraft file (relative to
  // the folder of `from`, resolved as an include), so a value typed once serves two decks of different bases.
  bool value_from(const YAML::Node& spec, const std::string& key_path, int line, const std::string& from,
                  const std::string& where, std::vector<std::string> chain, YAML::Node& out) {
    std::string other;
    YAML::Node a;
    if (!load(spec, std::filesystem::path(from).parent_path(), from, line_of(spec), where + ".from", other, a))
      return false;
    std::string path_text;
    for (const auto& c : chain) path_text += c + " -> ";
    for (const auto& c : chain)
      if (same_file(c, other)) {
        issues.push_back({from, line_of(spec), where + ".from", "an include chain without a loop", path_text + other});
        return false;
      }
    chain.push_back(other);
    const auto saved = taken_from;  // (the other file's origins are not this chain's)
    YAML::Node sections_of_other;
    const bool ok = resolve(a, other, chain, sections_of_other);
    taken_from = saved;
    if (!ok) return false;
    YAML::Node node = sections_of_other;
    for (const auto& part : split_path(key_path)) {
      const YAML::Node& cn = node;
      if (!cn.IsMap() || !cn[part].IsDefined() || is_table(cn)) {
        issues.push_back({from, line, where, fmt::format("a key path that {} has", other),
                          fmt::format("no key '{}'", part)});
        return false;
      }
      node.reset(cn[part]);
    }
    out = node;  // (the other file's tree is not used again; its marks stay for the readers' messages)
    // the node replaces what was there: its origins below are the other file's
    std::erase_if(taken_from, [&](const auto& t) {
      return t.first.compare(0, key_path.size(), key_path) == 0 &&
             (t.first.size() == key_path.size() || t.first[key_path.size()] == '.');
    });
    taken_from.emplace_back(key_path, other);
    origins_below(out, key_path, other);
    return true;
  }

  void override_one(const std::string& key_path, const YAML::Node& value, int line) {
    override_at(file.root, key_path, value, line, case_name, "overrides." + key_path);
  }

  // Applies one override typed in `from` (the case file, a study file, a derived aircraft file) at `where`
  // to `root` (the case, or the sections of a derived aircraft file's base).
  void override_at(const YAML::Node& root, const std::string& key_path, const YAML::Node& value, int line,
                   const std::string& from, const std::string& where, std::vector<std::string>* chain = nullptr) {
    const auto parts = split_path(key_path);
    YAML::Node node = root;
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
    // `{remove: true}` deletes a key of a map (a derived deck dropping a property its base has, e.g. the
    // gimbal's hub_restraint of a hingeless variant); the readers then apply their defaults.
    if (value.IsMap() && value.size() == 1 && value["remove"].IsDefined()) {
      bool yes = false;
      try {
        yes = value["remove"].as<bool>();
      } catch (const YAML::Exception&) {
      }
      if (!yes) {
        issues.push_back({from, line_of(value["remove"]), where + ".remove", "true", "'" + value["remove"].Scalar() + "'"});
        return;
      }
      const YAML::Node& cn = node;
      if (is_table(node) || !node.IsMap() || !cn[last].IsDefined()) {
        issues.push_back({from, line, where, "{remove: true} on an existing key of a map",
                          fmt::format("no key '{}'{}", last, walked.empty() ? "" : " under '" + walked + "'")});
        return;
      }
      node.remove(last);
      return;
    }
    if (value.IsMap() && value.size() == 1 && value["from"].IsDefined()) {
      YAML::Node taken;
      std::vector<std::string> c = chain ? *chain : std::vector<std::string>{case_name};
      if (std::find_if(c.begin(), c.end(), [&](const std::string& x) { return same_file(x, from); }) == c.end())
        c.push_back(from);
      if (!value_from(value["from"], key_path, line, from, where, c, taken)) return;
      if (is_table(node) || !node.IsMap()) {
        issues.push_back({from, line, where, "a key path through maps", fmt::format("'{}' is not a map", walked)});
        return;
      }
      node[last] = taken;
      return;
    }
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
  const ScopedCaseOverrides* extra = nullptr;
  for (const auto* s = active_overrides; s != nullptr && extra == nullptr; s = s->previous())
    if (same_file(s->case_path, case_path)) extra = s;
  if (!inc.IsDefined() && !ovr.IsDefined() && extra == nullptr) return;
  Includer in{file, case_path, {}, {}, {}, {}};
  // a study case (or the Python package) may name another aircraft file: `aircraft` replaces the include
  const PathOverride* other = nullptr;
  if (extra != nullptr)
    for (const auto& o : extra->overrides)
      if (o.key_path == "aircraft") other = &o;
  const auto dir = std::filesystem::path(case_path).parent_path();
  if (other != nullptr) {
    in.include(other->value, dir, other->file, other->line, other->where);
    file.root["aircraft"] = other->value;
  } else if (inc.IsDefined()) {
    in.include(inc, dir, case_path, line_of(inc), "aircraft");
  }
  if (in.issues.empty() && ovr.IsDefined()) in.overrides(ovr);
  if (in.issues.empty() && extra != nullptr)
    for (const auto& o : extra->overrides)
      if (&o != other && o.key_path != "aircraft")
        in.override_at(file.root, o.key_path, o.value, o.line, o.file, o.where);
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
