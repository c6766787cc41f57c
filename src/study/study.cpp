// Sweep expansion, folder names, summary key paths and the collected table (see study.hpp).
#include "study/study.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include <yaml-cpp/yaml.h>

#include "core/diagnostics.hpp"
#include "core/output.hpp"

namespace ff::study {

Value Value::of(double v) { return {format_number(v), v, false}; }

std::vector<double> linear_range(double from, double to, int count) {
  std::vector<double> v;
  if (count == 1) return {from};
  for (int i = 0; i < count; ++i)
    v.push_back(i == count - 1 ? to : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1));
  return v;
}

std::vector<double> log_range(double from, double to, int count) {
  std::vector<double> v;
  if (count == 1) return {from};
  const double a = std::log(from);
  const double b = std::log(to);
  for (int i = 0; i < count; ++i)
    v.push_back(i == 0 ? from
                : i == count - 1 ? to
                                 : std::exp(a + (b - a) * static_cast<double>(i) / static_cast<double>(count - 1)));
  return v;
}

std::string format_number(double v) {
  if (v == 0.0) return "0";  // also -0
  return fmt::format("{}", v);
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    out += (std::isalnum(u) != 0 || c == '.' || c == '-' || c == '+' || c == '_') ? c : '_';
  }
  if (out.empty() || out == "." || out == "..") out = "_" + out;
  return out;
}

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Override sweep_override(const Spec& spec, std::size_t s, const Value& v) {
  const auto& sw = spec.sweeps[s];
  return {sw.key_path, sw.mode, v, sw.line, fmt::format("sweeps[{}]", s)};
}

std::string sweep_label(const Sweep& sw, const Value& v) {
  return sanitize(sw.name) + "=" + sanitize(v.text) + (sw.mode == Mode::scale ? "x" : "");
}

}  // namespace

std::vector<Value> sweep_values(const Sweep& sweep) {
  if (!sweep.range) return sweep.values;
  const auto& r = *sweep.range;
  std::vector<Value> v;
  for (double x : r.log ? log_range(r.from, r.to, r.count) : linear_range(r.from, r.to, r.count)) v.push_back(Value::of(x));
  return v;
}

std::vector<Case> expand(const Spec& spec_in) {
  // ranges to values, checked first
  Spec spec = spec_in;
  std::vector<InputIssue> issues;
  for (std::size_t s = 0; s < spec.sweeps.size(); ++s) {
    auto& sw = spec.sweeps[s];
    if (!sw.range) continue;
    const auto& r = *sw.range;
    const auto where = fmt::format("sweeps[{}].{}", s, sw.mode == Mode::scale ? "scale" : "set");
    if (r.count < 1)
      issues.push_back({spec.file, r.line, where + ".count", "at least 1 value", fmt::format("{}", r.count)});
    else if (r.count == 1 && r.from != r.to)
      issues.push_back({spec.file, r.line, where + ".count", "at least 2 values when from and to differ", "1"});
    else if (r.log && (r.from <= 0 || r.to <= 0))
      issues.push_back({spec.file, r.line, where, "from > 0 and to > 0 for spacing: log",
                        fmt::format("from {}, to {}", format_number(r.from), format_number(r.to))});
    else
      sw.values = sweep_values(sw);
    sw.range.reset();
  }
  for (std::size_t q = 0; q < spec.collect.size(); ++q)
    if (const auto bad = check_path(spec.collect[q].path); !bad.empty())
      issues.push_back({spec.file, spec.collect[q].line, fmt::format("collect[{}].path", q),
                        "a key path into summary.json (a.b[2].c, list[field=value].x)", bad});
  if (!issues.empty()) throw InputError(issues);
  std::vector<Case> cases;
  const std::size_t n = spec.sweeps.size();
  if (n > 0) {
    if (spec.combine == Combine::zip) {
      const std::size_t len = spec.sweeps[0].values.size();
      for (std::size_t s = 1; s < n; ++s)
        if (spec.sweeps[s].values.size() != len)
          throw InputError({{spec.file, spec.sweeps[s].line, fmt::format("sweeps[{}]", s),
                             fmt::format("{} values (zipped sweeps have one value per case, as sweeps[0])", len),
                             fmt::format("{} values", spec.sweeps[s].values.size())}});
      for (std::size_t i = 0; i < len; ++i) {
        Case c;
        for (std::size_t s = 0; s < n; ++s) {
          c.parameters.emplace_back(spec.sweeps[s].values[i]);
          c.overrides.push_back(sweep_override(spec, s, spec.sweeps[s].values[i]));
        }
        cases.push_back(std::move(c));
      }
    } else {
      // the product's size first: sweeps of 1e5 values each would otherwise expand without end
      std::size_t total = 1;
      for (const auto& sw : spec.sweeps)
        total = sw.values.empty() || total > kMaxStudyCases ? total : total * sw.values.size();
      if (total > kMaxStudyCases) {
        std::string sizes;
        for (const auto& sw : spec.sweeps) sizes += fmt::format("{}{}", sizes.empty() ? "" : " x ", sw.values.size());
        throw InputError({{spec.file, spec.sweeps[0].line, "sweeps",
                           fmt::format("at most {} cases (the product of the sweeps' lengths)", kMaxStudyCases),
                           sizes + " values"}});
      }
      std::vector<std::size_t> idx(n, 0);
      bool empty = false;
      for (const auto& sw : spec.sweeps) empty = empty || sw.values.empty();
      while (!empty) {
        Case c;
        for (std::size_t s = 0; s < n; ++s) {
          c.parameters.emplace_back(spec.sweeps[s].values[idx[s]]);
          c.overrides.push_back(sweep_override(spec, s, spec.sweeps[s].values[idx[s]]));
        }
        cases.push_back(std::move(c));
        std::size_t s = n;  // odometer: the last sweep varies fastest
        while (s > 0) {
          --s;
          if (++idx[s] < spec.sweeps[s].values.size()) break;
          idx[s] = 0;
          if (s == 0) empty = true;
        }
      }
    }
    for (auto& c : cases) {
      std::string name;
      for (std::size_t s = 0; s < n; ++s) name += (s ? "_" : "") + sweep_label(spec.sweeps[s], *c.parameters[s]);
      c.name = name;
    }
  }
  for (const auto& nc : spec.cases) {
    Case c;
    c.name = sanitize(nc.name);
    c.named = true;
    c.overrides = nc.overrides;
    for (const auto& sw : spec.sweeps) {
      std::optional<Value> p;
      for (const auto& o : nc.overrides)
        if (o.key_path == sw.key_path && o.mode == sw.mode) p = o.value;
      c.parameters.push_back(p);
    }
    cases.push_back(std::move(c));
  }
  for (auto& c : cases) c.overrides.insert(c.overrides.begin(), spec.overrides.begin(), spec.overrides.end());
  // No two cases ever write the same folder (compared ignoring case, for case-insensitive file systems).
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto [it, fresh] = seen.emplace(lower(cases[i].name), i);
    if (fresh) continue;
    const auto& other = cases[it->second];
    const int line = cases[i].named ? spec.cases[i - (cases.size() - spec.cases.size())].line
                                    : (spec.sweeps.empty() ? 0 : spec.sweeps[0].line);
    throw InputError({{spec.file, line, cases[i].named ? "cases" : "sweeps",
                       "cases with distinct folder names (a study writes each case into a folder named from its "
                       "parameter values or its name)",
                       fmt::format("case {} and case {} are both '{}'{}", it->second + 1, i + 1, cases[i].name,
                                   other.name == cases[i].name ? "" : fmt::format(" (as '{}', ignoring case)", other.name))}});
  }
  return cases;
}

std::vector<PathOverride> path_overrides(const Spec& spec, const Case& c) {
  std::vector<PathOverride> out;
  for (const auto& o : c.overrides) {
    YAML::Node v;
    if (o.mode == Mode::scale) {
      v = YAML::Node(YAML::NodeType::Map);
      v["scale"] = o.value.text;
    } else if (o.value.yaml) {
      v = ff::unmarked_copy(YAML::Load(o.value.text));
    } else {
      v = YAML::Node(o.value.text);
    }
    out.push_back({o.key_path, v, spec.file, o.line, o.where});
  }
  return out;
}

std::vector<ScopedFile> scoped_files(const Spec& spec, const Case& c) {
  auto all = path_overrides(spec, c);
  const auto ref = referenced_case(spec, c.overrides);
  if (ref.empty()) return {{spec.baseline, std::move(all)}};
  ScopedFile own{spec.baseline, {}}, other{ref, {}};
  for (auto& o : all) (baseline_key(spec, o.key_path) ? own : other).overrides.push_back(std::move(o));
  if (other.overrides.empty()) return {std::move(own)};
  return {std::move(own), std::move(other)};
}

std::string hash_text(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a offset basis
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;  // FNV prime
  }
  return fmt::format("{:016x}", h);
}

namespace {

struct Step {
  std::string key;                 // "" for a bare selector
  std::vector<std::string> selectors;
};

std::vector<Step> parse_path(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  if (path.empty()) throw std::invalid_argument("an empty key path");
  while (i <= path.size()) {
    Step st;
    while (i < path.size() && path[i] != '.' && path[i] != '[') st.key += path[i++];
    while (i < path.size() && path[i] == '[') {
      const auto close = path.find(']', i);
      if (close == std::string::npos) throw std::invalid_argument(fmt::format("no ']' after '[' at {}", i + 1));
      const auto sel = path.substr(i + 1, close - i - 1);
      if (sel.empty()) throw std::invalid_argument("an empty selector []");
      std::size_t k = 0;
      if (sel.find('=') == std::string::npos &&
          std::from_chars(sel.data(), sel.data() + sel.size(), k).ptr != sel.data() + sel.size())
        throw std::invalid_argument(fmt::format("selector [{}]: an index or field=value", sel));
      st.selectors.push_back(sel);
      i = close + 1;
    }
    if (st.key.empty() && st.selectors.empty()) throw std::invalid_argument("an empty key between dots");
    steps.push_back(std::move(st));
    if (i == path.size()) break;
    if (path[i] != '.') throw std::invalid_argument(fmt::format("'{}' after ']' (expected '.' or '[')", path[i]));
    ++i;
    if (i == path.size()) throw std::invalid_argument("a key path ending in '.'");
  }
  return steps;
}

bool equals(const nlohmann::json& v, const std::string& text) {
  if (v.is_string()) return v.get<std::string>() == text;
  if (v.is_boolean()) return (v.get<bool>() ? "true" : "false") == text;
  if (v.is_number()) {
    const auto t = Value::of_text(text);
    if (!t.number) return false;
    const double a = v.get<double>();
    return std::abs(a - *t.number) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(*t.number)});
  }
  return false;
}

}  // namespace

std::string check_path(const std::string& path) {
  try {
    static_cast<void>(parse_path(path));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const nlohmann::json* find_in_summary(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* at = &doc;
  for (const auto& st : parse_path(path)) {
    if (!st.key.empty()) {
      if (!at->is_object()) return nullptr;
      const auto it = at->find(st.key);
      if (it == at->end()) return nullptr;
      at = &*it;
    }
    for (const auto& sel : st.selectors) {
      if (!at->is_array()) return nullptr;
      const auto eq = sel.find('=');
      if (eq == std::string::npos) {
        std::size_t k = 0;
        const auto r = std::from_chars(sel.data(), sel.data() + sel.size(), k);
        if (r.ec != std::errc() || r.ptr != sel.data() + sel.size())
          throw std::invalid_argument(fmt::format("selector [{}]: an index or field=value", sel));
        if (k >= at->size()) return nullptr;
        at = &(*at)[k];
        continue;
      }
      const auto field = sel.substr(0, eq);
      const auto value = sel.substr(eq + 1);
      const nlohmann::json* found = nullptr;
      for (const auto& e : *at) {
        if (!e.is_object()) continue;
        const auto f = e.find(field);
        if (f != e.end() && equals(*f, value)) {
          found = &e;
          break;
        }
      }
      if (found == nullptr) return nullptr;
      at = found;
    }
  }
  return at;
}

std::vector<nlohmann::json> collect(const Spec& spec, const nlohmann::json& summary) {
  std::vector<nlohmann::json> v;
  for (const auto& q : spec.collect) {
    const auto* x = find_in_summary(summary, q.path);
    v.push_back(x != nullptr ? *x : nlohmann::json());
  }
  return v;
}

nlohmann::json to_json(const Record& r) {
  return {{"hash", r.hash}, {"case", r.name}, {"status", r.status}, {"message", r.message}};
}

std::optional<Record> record_from_json(const nlohmann::json& j) {
  if (!j.is_object()) return std::nullopt;
  for (const char* k : {"hash", "case", "status", "message"})
    if (!j.contains(k) || !j[k].is_string()) return std::nullopt;
  return Record{j["hash"].get<std::string>(), j["case"].get<std::string>(), j["status"].get<std::string>(),
                j["message"].get<std::string>()};
}

}  // namespace ff::study
