// The reader of an airfoil table file by its extension.
#include "aero/airfoil_file.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "aero/airfoil_csv.hpp"
#include "aero/c81.hpp"
#include "core/diagnostics.hpp"

namespace ff::aero {
namespace {
std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}
}  // namespace

bool is_airfoil_file(const std::filesystem::path& path) {
  const auto e = lower_extension(path);
  return e == ".c81" || e == ".csv";
}

AirfoilTable read_airfoil_file(const std::filesystem::path& path, const AirfoilReadOptions& options) {
  const auto e = lower_extension(path);
  if (e == ".c81") return read_c81_file(path, options);
  if (e == ".csv") return read_airfoil_csv_file(path, options);
  throw InputError({{path.string(), 0, "", "a C81 (.c81) or CSV (.csv) airfoil table file",
                     "extension '" + path.extension().string() + "'"}});
}

}  // namespace ff::aero
