// Result CSV reader for the report.
#include "io/report/result_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace ff::io::report {
namespace {

std::vector<std::string> split_table_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char ch : line) {
    if (ch == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (ch != '\r') {
      cell += ch;
    }
  }
  cells.push_back(cell);
  return cells;
}

double to_number(const std::string& s) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (s == "nan" || s == "-nan") return nan;
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  double v = nan;
  const auto* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty()) return nan;
  return v;
}

ResultColumn parse_header(const std::string& cell) {
  const auto open = cell.rfind(" [");
  if (open != std::string::npos && !cell.empty() && cell.back() == ']')
    return {cell.substr(0, open), cell.substr(open + 2, cell.size() - open - 3)};
  return {cell, ""};
}

}  // namespace

ResultTable ResultTable::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), file.string());
}

ResultTable ResultTable::parse(const std::string& text, const std::string& name) {
  ResultTable t;
  t.name_ = name;
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    auto cells = split_table_row(line);
    if (t.columns_.empty()) {
      for (const auto& c : cells) t.columns_.push_back(parse_header(c));
      continue;
    }
    if (cells.size() != t.columns_.size())
      throw std::runtime_error(fmt::format("{}:{}: {} cells, expected {} as in the header", name, line_no, cells.size(),
                                           t.columns_.size()));
    std::vector<double> numbers;
    numbers.reserve(cells.size());
    for (const auto& c : cells) numbers.push_back(to_number(c));
    t.numbers_.push_back(std::move(numbers));
    t.text_.push_back(std::move(cells));
  }
  if (t.columns_.empty()) throw std::runtime_error(name + ": empty file, expected a header line");
  return t;
}

std::optional<std::size_t> ResultTable::find(const std::string& name, const std::string& unit) const {
  for (std::size_t c = 0; c < columns_.size(); ++c)
    if (columns_[c].name == name && (unit.empty() || columns_[c].unit == unit)) return c;
  return std::nullopt;
}

std::size_t ResultTable::at(const std::string& name, const std::string& unit) const {
  if (auto c = find(name, unit)) return *c;
  throw std::runtime_error(fmt::format("{}: no column '{}{}'", name_, name, unit.empty() ? "" : " [" + unit + "]"));
}

std::optional<std::size_t> ResultTable::find_prefix(const std::string& prefix) const {
  for (std::size_t c = 0; c < columns_.size(); ++c)
    if (columns_[c].name.rfind(prefix, 0) == 0) return c;
  return std::nullopt;
}

}  // namespace ff::io::report
