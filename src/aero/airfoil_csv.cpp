// CSV airfoil grid reader with line-numbered errors.
#include "aero/airfoil_csv.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.hpp"
#include "core/text.hpp"

namespace ff::aero {
namespace {

const std::array<std::string, 5> kColumns = {"alpha_deg", "mach", "cl", "cd", "cm"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim_blanks(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

AirfoilTable read_airfoil_csv(std::istream& in, const std::string& source, const std::string& name,
                              const AirfoilReadOptions& options) {
  auto fail = [&](int line, const std::string& where, const std::string& expected, const std::string& found) {
    throw InputError({{source, line, where, expected, found}});
  };
  const std::string all_columns = "alpha_deg, mach, cl, cd, cm";
  std::string line;
  int line_no = 0;
  std::vector<int> index;  // position of each of kColumns in the file's columns
  std::size_t n_fields = 0;
  struct Row {
    double cl, cd, cm;
    int line;
  };
  std::map<std::pair<double, double>, Row> rows;  // (alpha, mach) -> row
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim_blanks(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = split(t);
    if (index.empty()) {
      index.assign(kColumns.size(), -1);
      for (std::size_t c = 0; c < fields.size(); ++c) {
        bool known = false;
        for (std::size_t k = 0; k < kColumns.size(); ++k) {
          if (fields[c] != kColumns[k]) continue;
          known = true;
          if (index[k] >= 0) fail(line_no, "header", "each column once: " + all_columns, "'" + fields[c] + "' twice");
          index[k] = static_cast<int>(c);
        }
        if (!known) fail(line_no, "header", "a header line with the columns " + all_columns, "unknown column '" + fields[c] + "'");
      }
      for (std::size_t k = 0; k < kColumns.size(); ++k)
        if (index[k] < 0) fail(line_no, "header", "a header line with the columns " + all_columns, "no column '" + kColumns[k] + "'");
      n_fields = fields.size();
      continue;
    }
    if (fields.size() != n_fields)
      fail(line_no, "row", fmt::format("{} comma-separated numbers ({})", n_fields, all_columns),
           fmt::format("{}", fields.size()));
    std::array<double, 5> v{};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      const auto& f = fields[static_cast<std::size_t>(index[k])];
      const auto x = parse_finite_number(f);
      if (!x) fail(line_no, kColumns[k], "a number in column '" + kColumns[k] + "'", f.empty() ? std::string("nothing") : "'" + f + "'");
      v[k] = *x;
    }
    const auto key = std::make_pair(v[0], v[1]);
    const auto it = rows.find(key);
    if (it != rows.end())
      fail(line_no, "row", fmt::format("one row per (alpha_deg, mach) pair"),
           fmt::format("alpha_deg {} and mach {} again (first on line {})", v[0], v[1], it->second.line));
    rows[key] = {v[2], v[3], v[4], line_no};
  }
  if (index.empty()) fail(line_no, "header", "a header line with the columns " + all_columns, "an empty file");
  if (rows.empty()) fail(line_no, "row", "at least one data row", "none");
  std::set<double> alphas;
  std::set<double> machs;
  for (const auto& [k, r] : rows) {
    alphas.insert(k.first);
    machs.insert(k.second);
  }
  CoefficientGrid cl{{machs.begin(), machs.end()}, {alphas.begin(), alphas.end()}, {}};
  CoefficientGrid cd = cl;
  CoefficientGrid cm = cl;
  for (double a : alphas)
    for (double m : machs) {
      const auto it = rows.find({a, m});
      if (it == rows.end())
        fail(line_no, "grid",
             fmt::format("a full grid: a row for each of the {} angles x {} Mach numbers", alphas.size(), machs.size()),
             fmt::format("no row for alpha_deg {}, mach {}", a, m));
      cl.values.push_back(it->second.cl);
      cd.values.push_back(it->second.cd);
      cm.values.push_back(it->second.cm);
    }
  return AirfoilTable(name, std::move(cl), std::move(cd), std::move(cm), options.provenance + " (" + source + ")",
                      source, options.coverage);
}

AirfoilTable read_airfoil_csv_file(const std::filesystem::path& path, const AirfoilReadOptions& options) {
  std::ifstream in(path);
  if (!in) throw InputError({{path.string(), 0, "", "a readable CSV airfoil table file", "no such file or it cannot be read"}});
  return read_airfoil_csv(in, path.string(), path.stem().string(), options);
}

}  // namespace ff::aero
