// Folding response analysis (DFAL18) on the folding structure: gust response at each fold angle and airspeed by
// the transfer-function and state-space methods, internal loads at named elements, maneuver increments, limits.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "assembly/folding_structure.hpp"
#include "analysis/response/response_system.hpp"
#include "analysis/response/state_space.hpp"
#include "analysis/response/transfer_function.hpp"
#include "data/gust.hpp"  // FoldingGustRequest, FoldingGustResult

namespace ff::analysis {

/// The response system of the folding structure at one airspeed: the augmented (fuselage) model reduced to its
/// in-vacuo modes, gust data per strip, 6 load components per station (then 3 eqs. 216-221 channels when asked),
/// then the blade tip deflections (folding_tip_rows: 2 per blade).
/// Throws std::invalid_argument naming an unknown element or a bad station.
[[nodiscard]] ResponseSystem folding_response_system(const assembly::FoldingStructure& structure, const FoldingGustRequest& request,
                                                     double airspeed);

/// Section resultants of a load station on the structure's retained coordinates: 6 rows (axial, shear chord,
/// shear normal, torque, bending normal, bending chord) at the element end, in the element's axes, or for the
/// control quantities in the feathering-axis axes (data/gust.hpp). Throws std::invalid_argument for a bad station.
[[nodiscard]] Eigen::MatrixXd folding_station_rows(const assembly::FoldingStructure& structure, const LoadStation& station);
/// Blade tip deflections on the retained coordinates: per blade, in-plane then out-of-plane (docs/THEORY.md).
[[nodiscard]] Eigen::MatrixXd folding_tip_rows(const assembly::FoldingStructure& structure);

/// Quasi-static maneuver increment on the full condensed model (K - q A_s) x = F_alpha d_alpha + F_n d_n with the
/// lift balance L = d_n W / 2 (one side).
[[nodiscard]] ManeuverResult folding_maneuver(const assembly::FoldingStructure& structure, const FoldingGustRequest& request,
                                              double airspeed);

/// Runs every (fold angle, airspeed) point, on `jobs` threads (the result is the same for any value); progress lines
/// go to `progress` in point order.
[[nodiscard]] FoldingGustResult run_folding_gust(const FoldingModel& model, const FoldingGustRequest& request,
                                                 std::ostream* progress = nullptr, int jobs = 1);
/// The folding gust analysis entry point (the same as run_folding_gust).
[[nodiscard]] FoldingGustResult run(const FoldingModel& model, const FoldingGustRequest& request,
                                    std::ostream* progress = nullptr, int jobs = 1);

}  // namespace ff::analysis
