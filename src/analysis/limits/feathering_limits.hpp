// Gust and maneuver limits during blade feathering (report IV.A.6, "Program ARAP06 was used to evaluate the
// limits during blade feathering"): feather-stop runs at constant rpm, the fold-hinge bending against allowables.
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <vector>

#include "analysis/featherstop/featherstop_maneuver.hpp"
#include "data/feathering_limits.hpp"
#include "data/featherstop_model.hpp"
#include "data/featherstop_run.hpp"

namespace ff::limits {

/// Station bending |M| = hypot(flap, lag) per blade and sample, from a run's bladeK_station_* channels.
struct StationHistory {
  std::vector<double> time;                       ///< [s]
  std::vector<std::vector<double>> flap, lag;     ///< [blade][sample] [N m]
};
[[nodiscard]] StationHistory station_history(const featherstop::FeatherStopResult& r, int blade_count);

/// Largest u >= 0 (sign = +1) or u <= 0 (sign = -1) with max over blades and samples i in [begin, end) of
/// |B_i + u D_i| <= allowable (B, D: flap and lag histories). The function is convex in u, so bisection on it
/// is exact to `tolerance` (relative). Returns 0 when |B| already exceeds it, +-inf when D is zero.
[[nodiscard]] double limit_scale(const StationHistory& base, const StationHistory& per_unit, std::size_t begin,
                                 std::size_t end, double allowable, int sign, bool about_mean = false,
                                 double tolerance = 1e-10);

// The maneuver trim (the wing and shaft angles for a load factor) is the feather-stop one, which a case's
// `flight.load_factor` also runs (featherstop::load_factor_trim, analysis/featherstop/featherstop_maneuver.hpp).
using featherstop::maneuver_first_angle;
using featherstop::maneuver_trim;
using featherstop::ManeuverTrim;
using featherstop::side_lift;
using featherstop::SideLift;
using featherstop::tilted;

/// Every rotor speed of the request: the windmilling collective, the no-gust, gust and maneuver runs, the
/// limits. A point that fails keeps its row (its Summary says why). `progress`: one line per run (may be null).
/// One feather-stop system for the whole request (stability::OperatingSystem): the rotor speed, windmilling
/// collective, gust and maneuver angle of every run are parameters of its workspaces (featherstop::simulate on a
/// system), so N rotor speeds with their gust and maneuver runs build one FeatherStopDynamics. The rotor speeds on up
/// to `jobs` threads, each with workspaces of its own over that system: the result does not depend on `jobs`;
/// progress lines from the threads stay whole.
[[nodiscard]] FeatheringLimitsResult run(const featherstop::FeatherStopModel& base,
                                         const featherstop::RunOptions& options, const FeatheringLimitsRequest& request,
                                         std::ostream* progress = nullptr, int jobs = 1);
/// run() on a limits case as read and assembled (featherstop::assemble), with the rotor's summary at the flight
/// density and the limits' rotor speeds.
[[nodiscard]] FeatheringLimitsResult run_case(const FeatheringLimitsCase& c, std::ostream* progress = nullptr,
                                              int jobs = 1);

}  // namespace ff::limits
