// Small text helpers shared by the table readers: blank trimming and strict number parsing.
#pragma once

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

namespace ff {

/// `s` without leading and trailing blanks (spaces and tabs).
inline std::string trim_blanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

/// The finite number that `text` (blanks trimmed) is in full, or nothing (empty, trailing characters, inf, nan).
inline std::optional<double> parse_finite_number(const std::string& text) {
  const std::string t = trim_blanks(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace ff
