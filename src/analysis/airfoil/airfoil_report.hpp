// Tabulating an airfoil table on a fine angle-of-attack grid, with its lift-curve slope and maximum lift.
#pragma once

#include "aero/airfoil_table.hpp"
#include "data/airfoil_report.hpp"  // AirfoilReportOptions, AirfoilReport

namespace ff::analysis {

/// Tabulates `table` from -180 to 180 deg in `options.step_deg` at each Mach number.
[[nodiscard]] AirfoilReport run(const aero::AirfoilTable& table, const AirfoilReportOptions& options);

}  // namespace ff::analysis
