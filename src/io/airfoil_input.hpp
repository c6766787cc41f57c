// Reading airfoil tables: the `airfoils:` list of a case file (the blade's airfoils by radius), or one table by
// name or file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "aero/airfoil_table.hpp"
#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "model/aircraft.hpp"

namespace ff::io {

/// The blade's airfoils by radius as read, in order of radius, and where each table or file was typed.
struct AirfoilList {
  std::vector<model::AirfoilAssignment> airfoils;  ///< radii [m]; a file's path relative to the working folder
  std::vector<InputIssue> at;                      ///< file, line and key path of each entry's table or file
};

/// Reads `airfoils:` under `parent`, a list of maps
///     - {name: root, table: report_fig11, r_over_R: [0.0, 0.45]}
///     - {name: tip, file: tables/naca0012.c81, r_over_R: [0.45, 1.0]}
/// `table` names a bundled table (report_fig11, report_fig11_published, thin_airfoil); `file` an existing C81
/// (.c81) or CSV (.csv) file relative to `case_dir`. Exactly one of the two per entry. Ranges must join
/// without gaps or overlaps and reach the tip; r/R times `radius` gives the radii. The tables are not read
/// here: assembly::rotor_airfoils reads them, as for an aircraft built in C++. Problems are recorded in the
/// case file's diagnostics; throws InputError (listing every problem of the file so far) when any were found.
[[nodiscard]] AirfoilList read_airfoils(CaseNode& parent, const std::filesystem::path& case_dir, double radius);

/// Loads one table: a bundled name (report_fig11, report_fig11_published, thin_airfoil) or a .c81 / .csv file.
[[nodiscard]] aero::AirfoilTable load_airfoil(const std::string& name_or_file);

}  // namespace ff::io
