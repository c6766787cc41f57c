// Result files of `featherfold gust` (folding gust and maneuver response, DFAL18).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "data/gust.hpp"

namespace ff::io {

/// The tags a history file name carries: the fold angle to 0.1 deg ("045.0") and the airspeed in the
/// case's units to 6 significant digits ("1293", "21.3"). Two points of a sweep with equal tags would write
/// one file: the reader rejects such sweeps (gust.airspeeds, fold_angles_deg) and the writer checks again.
[[nodiscard]] std::string gust_fold_tag(double fold_rad);
[[nodiscard]] std::string gust_speed_tag(double airspeed_case_units);
/// history_<fold tag>_<speed tag>_<gust>_<method>.csv
[[nodiscard]] std::string gust_history_file(double fold_rad, double airspeed_case_units, const std::string& gust,
                                            const std::string& method);

/// Writes histories (history_<fold>_<speed>_<gust>_<method>.csv), peaks.csv, limits.csv, maneuver.csv and summary.json.
nlohmann::json write_folding_gust(const analysis::FoldingGustResult& result, const analysis::FoldingGustRequest& request,
                                  const std::filesystem::path& out_dir, const UnitSystem& units);

}  // namespace ff::io
