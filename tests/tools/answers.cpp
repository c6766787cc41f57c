// Regression answers of the bundled examples: compares an output folder with stored answers, channel by channel.
//
//   featherfold_answers compare OUT_DIR ANSWER_DIR   exit 0 when every stored value is within its tolerance
//   featherfold_answers update  OUT_DIR ANSWER_DIR   writes the answers from a run (keeps tolerances.txt, and every
//                                                     stored value the run matches within its tolerance)
//   featherfold_answers excursion CSV COLUMN          prints max |x(t) - x(0)| of a column (example checks)
//   featherfold_answers ratio A B                     prints A / B (CMake has no floating-point arithmetic)
//
// ANSWER_DIR/tolerances.txt holds lines `<file glob> <channel glob> <rtol> <atol> [floor]` or `<file glob>
// <channel glob> ignore`; the first line whose globs match a value decides (`*` matches any text). A CSV
// channel is its header cell ("rotor_thrust [lbf]"); a JSON channel is its key path ("cases[0].modes[2].frequency_hz").
// A value passes when |computed - answer| <= max(floor, atol + rtol |answer|); NaN or infinity never passes, except
// that an answer written `nan` (a "no value" placeholder, e.g. no flutter speed) needs `nan` in the output.
// CSV answers keep at most kMaxRows rows of each table (every k-th row and the last one), each prefixed by
// its row number in the full table; the full table must have the same header and number of rows.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxRows = 100;
constexpr int kMaxReported = 8;  // differences printed per file

struct Rule {
  std::string file, channel;
  bool ignore = false;
  double rtol = 0.0, atol = 0.0;
  int line = 0;
  bool atol_of_peak = false;  ///< atol written `<x>peak`: x times the channel's largest |answer|
  double floor = 0.0;         ///< optional fifth field: an absolute tolerance below which nothing fails
};

bool glob(const std::string& pattern, const std::string& text) {
  // iterative wildcard match ('*' only)
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<Rule> read_rules(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the tolerance file", file.string()));
  std::vector<Rule> rules;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ss(line);
    std::vector<std::string> words;
    // globs may contain spaces when quoted with "..."
    std::string w;
    while (ss >> std::ws && !ss.eof()) {
      if (ss.peek() == '"') {
        ss.get();
        std::getline(ss, w, '"');
      } else {
        ss >> w;
      }
      words.push_back(w);
    }
    if (words.empty()) continue;
    Rule r;
    r.line = n;
    if (words.size() == 3 && words[2] == "ignore") {
      r = {words[0], words[1], true, 0, 0, n};
    } else if (words.size() == 4 || words.size() == 5) {
      char* e1 = nullptr;
      char* e2 = nullptr;
      const bool of_peak = words[3].size() > 4 && words[3].ends_with("peak");
      if (of_peak) words[3].resize(words[3].size() - 4);
      char* e3 = nullptr;
      const std::string fl = words.size() == 5 ? words[4] : "0";
      r = {words[0], words[1], false, std::strtod(words[2].c_str(), &e1), std::strtod(words[3].c_str(), &e2), n, of_peak,
           std::strtod(fl.c_str(), &e3)};
      if (*e1 != '\0' || *e2 != '\0' || *e3 != '\0' || !(r.rtol >= 0) || !(r.atol >= 0) || !(r.floor >= 0))
        throw std::runtime_error(fmt::format("{}:{}: expected `<file> <channel> <rtol> <atol> [floor]` with tolerances >= 0",
                                             file.string(), n));
    } else {
      throw std::runtime_error(fmt::format("{}:{}: expected `<file> <channel> <rtol> <atol>` or `<file> <channel> ignore`",
                                           file.string(), n));
    }
    rules.push_back(r);
  }
  return rules;
}

const Rule* rule_for(const std::vector<Rule>& rules, const std::string& file, const std::string& channel) {
  for (const auto& r : rules)
    if (glob(r.file, file) && glob(r.channel, channel)) return &r;
  return nullptr;
}

using Row = std::vector<std::string>;

std::vector<Row> read_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", file.string()));
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    Row row;
    std::string cell;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          cell += '"';
          ++i;
        } else if (c == '"') {
          quoted = false;
        } else {
          cell += c;
        }
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        row.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    row.push_back(cell);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return std::nullopt;
  return v;
}

// A header cell or a message may carry a computed number (a mode frequency in a column name, "divergence
// at q = 38527.5 Pa"): the text around the numbers must be equal and the numbers within 1e-3 relative.
bool same_text(const std::string& a, const std::string& b) {
  if (a == b) return true;
  auto split = [](const std::string& s, std::string& text, std::vector<double>& nums) {
    for (std::size_t i = 0; i < s.size();) {
      if (std::isdigit(static_cast<unsigned char>(s[i]))) {
        char* end = nullptr;
        nums.push_back(std::strtod(s.c_str() + i, &end));
        i = static_cast<std::size_t>(end - s.c_str());
        text += '#';
      } else {
        text += s[i++];
      }
    }
  };
  std::string ta, tb;
  std::vector<double> na, nb;
  split(a, ta, na);
  split(b, tb, nb);
  if (ta != tb || na.size() != nb.size()) return false;
  for (std::size_t i = 0; i < na.size(); ++i)
    if (std::abs(na[i] - nb[i]) > 1e-3 * std::max(std::abs(na[i]), std::abs(nb[i])) + 1e-9) return false;
  return true;
}

struct Report {
  std::string file;
  int differences = 0;
  bool quiet = false;  ///< count only (update: is a new value within the tolerance of the stored one?)
  void add(const std::string& what) {
    if (!quiet && differences < kMaxReported) std::cout << "  " << file << ": " << what << "\n";
    ++differences;
  }
};

void compare_value(Report& rep, const std::vector<Rule>& rules, const std::string& channel, const std::string& where,
                   const std::string& got, const std::string& want, double peak = 0.0) {
  const Rule* r = rule_for(rules, rep.file, channel);
  if (r != nullptr && r->ignore) return;
  const auto a = number(want);
  if (a && std::isnan(*a)) {
    // the answer records "no value" (a placeholder such as no flutter in the sweep): the output must too
    if (got != want) rep.add(fmt::format("{} {}: '{}', answer '{}' (no value)", channel, where, got, want));
    return;
  }
  if (!a) {
    if (!same_text(got, want)) rep.add(fmt::format("{} {}: '{}', answer '{}'", channel, where, got, want));
    return;
  }
  const auto b = number(got);
  if (!b || !std::isfinite(*b)) {
    rep.add(fmt::format("{} {}: '{}' is not a finite number (answer {})", channel, where, got, want));
    return;
  }
  if (r == nullptr) {
    rep.add(fmt::format("{}: no tolerance in tolerances.txt matches this channel", channel));
    return;
  }
  const double allowed = std::max(r->floor, (r->atol_of_peak ? r->atol * peak : r->atol) + r->rtol * std::abs(*a));
  if (!(std::abs(*b - *a) <= allowed))
    rep.add(fmt::format("{} {}: {} vs answer {} (difference {:.3g}, allowed {:.3g}: tolerances.txt line {})", channel,
                        where, got, want, *b - *a, allowed, r->line));
}

int compare_csv(const fs::path& out, const fs::path& ans, Report& rep, const std::vector<Rule>& rules) {
  const auto got = read_csv(out);
  const auto want = read_csv(ans);
  if (want.empty() || want[0].empty() || want[0][0] != "row") {
    rep.add("answer file has no `row` column (regenerate it with update)");
    return rep.differences;
  }
  if (got.empty()) {
    rep.add("empty output");
    return rep.differences;
  }
  const auto& header = want[0];
  if (got[0].size() + 1 != header.size()) {
    rep.add(fmt::format("{} columns, answer has {}", got[0].size(), header.size() - 1));
    return rep.differences;
  }
  for (std::size_t c = 1; c < header.size(); ++c)
    if (!same_text(got[0][c - 1], header[c])) rep.add(fmt::format("column {}: '{}', answer '{}'", c, got[0][c - 1], header[c]));
  if (rep.differences > 0) return rep.differences;
  const std::size_t n_rows = want.size() == 1 ? 0 : static_cast<std::size_t>(std::stol(want.back()[0])) + 1;
  if (got.size() - 1 != n_rows) {
    rep.add(fmt::format("{} rows, answer has {}", got.size() - 1, n_rows));
    return rep.differences;
  }
  std::vector<double> peak(header.size(), 0.0);
  for (std::size_t r = 1; r < want.size(); ++r)
    for (std::size_t c = 1; c < std::min(header.size(), want[r].size()); ++c)
      if (const auto v = number(want[r][c]); v && std::isfinite(*v)) peak[c] = std::max(peak[c], std::abs(*v));
  for (std::size_t r = 1; r < want.size(); ++r) {
    const auto& w = want[r];
    const std::size_t row = static_cast<std::size_t>(std::stol(w[0]));
    const auto& g = got[row + 1];
    if (w.size() != header.size()) {
      rep.add(fmt::format("answer row {}: {} cells, its header has {}", row, w.size() - 1, header.size() - 1));
      continue;
    }
    if (g.size() + 1 != w.size()) {
      rep.add(fmt::format("row {}: {} cells, answer has {}", row, g.size(), w.size() - 1));
      continue;
    }
    for (std::size_t c = 1; c < w.size(); ++c)
      compare_value(rep, rules, header[c], fmt::format("row {}", row), g[c - 1], w[c], peak[c]);
  }
  return rep.differences;
}

void compare_json(Report& rep, const std::vector<Rule>& rules, const nlohmann::json& got, const nlohmann::json& want,
                  const std::string& path) {
  const Rule* r = rule_for(rules, rep.file, path);
  if (r != nullptr && r->ignore) return;
  if (want.is_object()) {
    if (!got.is_object()) return rep.add(path + ": not an object");
    for (const auto& [k, v] : want.items()) {
      const auto p = path.empty() ? k : path + "." + k;
      if (!got.contains(k)) {
        const Rule* rk = rule_for(rules, rep.file, p);
        if (rk == nullptr || !rk->ignore) rep.add(p + ": missing");
        continue;
      }
      compare_json(rep, rules, got[k], v, p);
    }
    for (const auto& [k, v] : got.items()) {
      const auto p = path.empty() ? k : path + "." + k;
      const Rule* rk = rule_for(rules, rep.file, p);
      if (!want.contains(k) && (rk == nullptr || !rk->ignore)) rep.add(p + ": not in the answer");
    }
  } else if (want.is_array()) {
    if (!got.is_array()) return rep.add(path + ": not a list");
    if (got.size() != want.size()) return rep.add(fmt::format("{}: {} items, answer has {}", path, got.size(), want.size()));
    for (std::size_t i = 0; i < want.size(); ++i) compare_json(rep, rules, got[i], want[i], fmt::format("{}[{}]", path, i));
  } else if (want.is_number()) {
    if (!got.is_number()) return rep.add(fmt::format("{}: {} is not a number (answer {})", path, got.dump(), want.dump()));
    compare_value(rep, rules, path, "", fmt::format("{}", got.get<double>()), fmt::format("{}", want.get<double>()),
                  std::abs(want.get<double>()));  // a JSON number is its own peak
  } else if (want.is_string() && got.is_string()) {
    if (!same_text(got.get<std::string>(), want.get<std::string>()))
      rep.add(fmt::format("{}: {}, answer {}", path, got.dump(), want.dump()));
  } else if (got != want) {
    rep.add(fmt::format("{}: {}, answer {}", path, got.dump(), want.dump()));
  }
}

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      const auto rel = fs::relative(e.path(), dir);
      if (rel != "tolerances.txt" && rel.filename() != "README.md") out.push_back(rel);
    }
  std::sort(out.begin(), out.end());
  return out;
}

bool json_finite(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& v : j) if (!json_finite(v)) return false;
  return true;
}

int compare(const fs::path& out, const fs::path& ans) {
  const auto rules = read_rules(ans / "tolerances.txt");
  int failed = 0;
  const auto answers = files_under(ans);
  for (const auto& rel : answers) {
    Report rep{rel.generic_string()};
    if (!fs::exists(out / rel)) {
      rep.add("missing output file");
    } else if (rel.extension() == ".csv") {
      compare_csv(out / rel, ans / rel, rep, rules);
    } else if (rel.extension() == ".json") {
      std::ifstream a(out / rel), b(ans / rel);
      nlohmann::json got, want;
      try {
        got = nlohmann::json::parse(a);
        want = nlohmann::json::parse(b);
        compare_json(rep, rules, got, want, "");
      } catch (const std::exception& e) {
        rep.add(std::string("unreadable JSON: ") + e.what());
      }
    }
    if (rep.differences > kMaxReported) std::cout << "  " << rep.file << ": ... " << rep.differences << " differences in all\n";
    failed += rep.differences > 0;
  }
  for (const auto& rel : files_under(out))
    if (!fs::exists(ans / rel)) {
      std::cout << "  " << rel.generic_string() << ": output without a stored answer (run scripts/update_answers.sh)\n";
      ++failed;
    }
  std::cout << fmt::format("answers: {} files compared with {}, {} differ\n", answers.size(), ans.string(), failed);
  return failed == 0 ? 0 : 1;
}

// True when `got` would pass against the stored `want` of that channel (the rule of compare).
bool within_tolerance(const std::vector<Rule>& rules, const std::string& file, const std::string& channel,
                      const std::string& got, const std::string& want, double peak) {
  Report rep{file, 0, true};
  compare_value(rep, rules, channel, "", got, want, peak);
  return rep.differences == 0;
}

// The new JSON document with every number or text that passes against the stored one (within tolerance, or an
// ignored channel) replaced by the stored one.
nlohmann::json keep_close_json(const std::vector<Rule>& rules, const std::string& file, const nlohmann::json& got,
                               const nlohmann::json& old, const std::string& path, int& kept) {
  if (got.is_object() && old.is_object()) {
    nlohmann::json out = got;
    for (auto& [k, v] : out.items())
      if (old.contains(k)) v = keep_close_json(rules, file, v, old[k], path.empty() ? k : path + "." + k, kept);
    return out;
  }
  if (got.is_array() && old.is_array() && got.size() == old.size()) {
    nlohmann::json out = got;
    for (std::size_t i = 0; i < got.size(); ++i)
      out[i] = keep_close_json(rules, file, got[i], old[i], fmt::format("{}[{}]", path, i), kept);
    return out;
  }
  if (got == old) return got;
  const bool numbers = got.is_number() && old.is_number();
  if ((numbers && within_tolerance(rules, file, path, fmt::format("{}", got.get<double>()),
                                   fmt::format("{}", old.get<double>()), std::abs(old.get<double>()))) ||
      (got.is_string() && old.is_string() &&
       within_tolerance(rules, file, path, got.get<std::string>(), old.get<std::string>(), 0.0))) {
    ++kept;
    return old;
  }
  return got;
}

// Writes the answers from a run. A stored value that the new one matches within its tolerance is kept as it was,
// so that the diff of a regeneration shows only the values that moved beyond their tolerances.
int update(const fs::path& out, const fs::path& ans) {
  const auto rules = read_rules(ans / "tolerances.txt");
  auto ignored = [&](const std::string& file, const std::string& channel) {
    const Rule* r = rule_for(rules, file, channel);
    return r != nullptr && r->ignore;
  };
  // the stored answers, read before they are replaced (tolerances.txt and README.md stay)
  std::map<fs::path, std::vector<Row>> old_csv;
  std::map<fs::path, nlohmann::json> old_json;
  if (fs::exists(ans))
    for (const auto& rel : files_under(ans)) {
      if (rel.extension() == ".csv") old_csv[rel] = read_csv(ans / rel);
      if (rel.extension() == ".json") {
        std::ifstream in(ans / rel);
        old_json[rel] = nlohmann::json::parse(in, nullptr, false);
      }
      fs::remove(ans / rel);
    }
  int bad = 0, kept = 0;
  for (const auto& rel : files_under(out)) {
    const std::string name = rel.generic_string();
    fs::create_directories((ans / rel).parent_path());
    if (rel.extension() == ".csv") {
      const auto rows = read_csv(out / rel);
      if (rows.empty()) continue;
      const std::size_t n = rows.size() - 1;
      const std::size_t stride = std::max<std::size_t>(1, (n + kMaxRows - 1) / kMaxRows);
      // the old answer's rows by row number, when it has the same header and the same number of rows
      std::vector<const Row*> old_row(n, nullptr);
      std::vector<double> peak(rows[0].size() + 1, 0.0);
      if (const auto it = old_csv.find(rel); it != old_csv.end()) {
        const auto& old_rows = it->second;
        const bool same_table = old_rows.size() > 1 && old_rows[0].size() == rows[0].size() + 1 &&
                                std::equal(rows[0].begin(), rows[0].end(), old_rows[0].begin() + 1) &&
                                number(old_rows.back()[0]) == static_cast<double>(n - 1);
        if (same_table)
          for (std::size_t r = 1; r < old_rows.size(); ++r) {
            const auto i = number(old_rows[r][0]);
            if (i && *i >= 0 && *i < static_cast<double>(n) && old_rows[r].size() == old_rows[0].size())
              old_row[static_cast<std::size_t>(*i)] = &old_rows[r];
            for (std::size_t c = 1; c < old_rows[r].size() && c < peak.size(); ++c)
              if (const auto v = number(old_rows[r][c]); v && std::isfinite(*v)) peak[c] = std::max(peak[c], std::abs(*v));
          }
      }
      // The table written: each cell the new value, or the stored one where the new passes against it. The
      // check compares against the peak of the stored table, which the kept cells change: a kept cell that would
      // fail against the written table's own peak is replaced by the new value, until none does (each pass only
      // removes keeps, so this ends).
      std::vector<std::size_t> written;
      for (std::size_t r = 0; r < n; ++r)
        if (r % stride == 0 || r + 1 == n) written.push_back(r);
      std::vector<std::vector<std::string>> table;
      std::vector<std::vector<bool>> from_old;
      for (const std::size_t r : written) {
        table.emplace_back();
        from_old.emplace_back();
        for (std::size_t c = 0; c < rows[r + 1].size(); ++c) {
          const std::string& cell = rows[r + 1][c];
          const std::string channel = c < rows[0].size() ? rows[0][c] : "";
          const auto v = number(cell);
          if (v && std::isinf(*v) && !ignored(name, channel)) {
            std::cerr << name << " row " << r << ": infinite value " << cell << "\n";
            ++bad;
          }
          const Row* old = old_row[r];
          const bool keep = old != nullptr && c + 1 < old->size() && (*old)[c + 1] != cell &&
                            within_tolerance(rules, name, channel, cell, (*old)[c + 1], peak[c + 1]);
          table.back().push_back(keep ? (*old)[c + 1] : cell);
          from_old.back().push_back(keep);
        }
      }
      for (bool changed = true; changed;) {
        changed = false;
        std::vector<double> written_peak(rows[0].size() + 1, 0.0);
        for (const auto& row : table)
          for (std::size_t c = 0; c < row.size() && c + 1 < written_peak.size(); ++c)
            if (const auto v = number(row[c]); v && std::isfinite(*v))
              written_peak[c + 1] = std::max(written_peak[c + 1], std::abs(*v));
        for (std::size_t i = 0; i < table.size(); ++i)
          for (std::size_t c = 0; c < table[i].size(); ++c) {
            if (!from_old[i][c]) continue;
            const std::string& cell = rows[written[i] + 1][c];
            const std::string channel = c < rows[0].size() ? rows[0][c] : "";
            if (within_tolerance(rules, name, channel, cell, table[i][c], written_peak[c + 1])) continue;
            table[i][c] = cell;
            from_old[i][c] = false;
            changed = true;
          }
      }
      std::ofstream o(ans / rel);
      o << "row";
      for (const auto& h : rows[0]) o << "," << csv_cell(h);
      o << "\n";
      for (std::size_t i = 0; i < table.size(); ++i) {
        o << written[i];
        for (std::size_t c = 0; c < table[i].size(); ++c) {
          o << "," << csv_cell(table[i][c]);
          if (from_old[i][c]) ++kept;
        }
        o << "\n";
      }
    } else if (rel.extension() == ".json") {
      std::ifstream in(out / rel);
      auto j = nlohmann::json::parse(in);
      if (!json_finite(j)) {
        std::cerr << name << ": non-finite value\n";
        ++bad;
      }
      if (const auto it = old_json.find(rel); it != old_json.end() && !it->second.is_discarded())
        j = keep_close_json(rules, name, j, it->second, "", kept);
      std::ofstream(ans / rel) << j.dump(1) << "\n";
    }
  }
  if (bad > 0) {
    std::cerr << "update: " << bad << " non-finite values: an answer must be finite\n";
    return 1;
  }
  std::cout << fmt::format("answers written to {} ({} values within their tolerances kept as stored)\n", ans.string(), kept);
  return 0;
}

int excursion(const fs::path& file, const std::string& column) {
  const auto rows = read_csv(file);
  if (rows.size() < 2) throw std::runtime_error(file.string() + ": no rows");
  const auto it = std::find(rows[0].begin(), rows[0].end(), column);
  if (it == rows[0].end()) throw std::runtime_error(file.string() + ": no column '" + column + "'");
  const auto j = static_cast<std::size_t>(it - rows[0].begin());
  const auto x0 = number(rows[1].at(j));
  double peak = 0.0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto x = number(rows[r].at(j));
    if (!x || !x0 || !std::isfinite(*x)) throw std::runtime_error(fmt::format("{}: row {} of '{}' is not a finite number", file.string(), r - 1, column));
    peak = std::max(peak, std::abs(*x - *x0));
  }
  std::cout << fmt::format("{}\n", peak);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (argc != 4 || (cmd != "compare" && cmd != "update" && cmd != "excursion" && cmd != "ratio")) {
    std::cerr << "usage: featherfold_answers compare|update OUT_DIR ANSWER_DIR, excursion CSV COLUMN, or ratio A B\n";
    return 2;
  }
  try {
    if (cmd == "excursion") return excursion(argv[2], argv[3]);
    if (cmd == "ratio") {
      const auto a = number(argv[2]), b = number(argv[3]);
      if (!a || !b) throw std::runtime_error("ratio of two numbers expected");
      std::cout << fmt::format("{}\n", *a / *b);
      return 0;
    }
    if (!fs::is_directory(argv[2])) throw std::runtime_error(std::string(argv[2]) + ": no such output folder");
    return std::string(argv[1]) == "compare" ? compare(argv[2], argv[3]) : update(argv[2], argv[3]);
  } catch (const std::exception& e) {
    std::cerr << "featherfold_answers: " << e.what() << "\n";
    return 2;
  }
}
