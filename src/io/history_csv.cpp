#include "io/history_csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/diagnostics.hpp"

namespace ff::io {

namespace {

std::vector<std::string> split_history_row(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
    out.push_back(cell);
  }
  return out;
}

}  // namespace

HistoryTable read_history_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({{path, 0, "", "a readable CSV file", "cannot open it"}});
  HistoryTable t;
  std::string line;
  int lineno = 0;
  if (!std::getline(in, line)) throw InputError({{path, 1, "", "a header row", "an empty file"}});
  ++lineno;
  for (const auto& cell : split_history_row(line)) {
    const auto open = cell.rfind(" [");
    if (open != std::string::npos && cell.back() == ']') {
      t.names.push_back(cell.substr(0, open));
      t.units.push_back(cell.substr(open + 2, cell.size() - open - 3));
    } else {
      t.names.push_back(cell);
      t.units.emplace_back();
    }
  }
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    if (t.names[i].empty()) throw InputError({{path, 1, fmt::format("column {}", i + 1), "a column name", "an empty cell"}});
    for (std::size_t j = 0; j < i; ++j)
      if (t.names[j] == t.names[i])
        throw InputError({{path, 1, t.names[i], "distinct column names", fmt::format("'{}' in columns {} and {}", t.names[i], j + 1, i + 1)}});
  }
  t.columns.assign(t.names.size(), {});
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const auto cells = split_history_row(line);
    if (cells.size() != t.names.size())
      throw InputError({{path, lineno, "", fmt::format("{} cells as the header", t.names.size()), fmt::format("{}", cells.size())}});
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (cells[i].empty() || end == nullptr || *end != '\0' || !std::isfinite(v))
        throw InputError({{path, lineno, t.names[i], "a finite number", "'" + cells[i] + "'"}});
      t.columns[i].push_back(v);
    }
  }
  return t;
}

}  // namespace ff::io
