// Result files of `featherfold airfoil`: coefficients.csv and summary.json.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "aero/airfoil_table.hpp"
#include "data/airfoil_report.hpp"

namespace ff::io {

/// Writes coefficients.csv (mach, alpha, cl, cd, cm) and summary.json (provenance, grids, lift-curve slope
/// and CL max at each Mach number). Returns the summary.
nlohmann::json write_airfoil_report(const aero::AirfoilTable& table, const analysis::AirfoilReport& report,
                                    const std::filesystem::path& out_dir);

}  // namespace ff::io
