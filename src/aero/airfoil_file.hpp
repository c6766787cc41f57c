// Reading one airfoil table file, the reader chosen by the file's extension (.c81 or .csv, in any case).
#pragma once

#include <filesystem>

#include "aero/airfoil_table.hpp"

namespace ff::aero {

/// True when the path ends in .c81 or .csv, in any case.
[[nodiscard]] bool is_airfoil_file(const std::filesystem::path& path);

/// The table of a C81 (.c81: read_c81_file) or CSV (.csv: read_airfoil_csv_file) file, the extension in any
/// case. Throws InputError naming the file for another extension, a file that cannot be read, or what its
/// reader finds (line, key, expected, found).
[[nodiscard]] AirfoilTable read_airfoil_file(const std::filesystem::path& path, const AirfoilReadOptions& options = {});

}  // namespace ff::aero
