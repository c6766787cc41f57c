// Proprotor / pylon stability (whirl flutter, report III.B.1 and IV.A.4.a): eigen-analysis of the
// linearised feather-stop equations at rotor speeds x airspeeds, mode tracking, stability boundaries.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/stability/linear_system.hpp"
#include "analysis/stability/modes.hpp"
#include "data/featherstop_model.hpp"
#include "data/stability.hpp"  // StabilityOptions, StabilityResult

namespace ff::stability {

/// Coordinate names and weights of the fixed-frame modes of a linear model.
[[nodiscard]] CoordinateInfo coordinate_info(const LinearModel& model);

/// Eigen-analysis at one rotor speed and airspeed on the sweep's system (trim, linearise, method, modes).
/// Throws PointError (its status: not_converged, not_finite, failed) where the point has no result.
[[nodiscard]] PointResult analyse_point(OperatingSystem& system, double rotor_speed, double airspeed,
                                        const StabilityOptions& options);
/// The same on a system built for this point alone.
[[nodiscard]] PointResult analyse_point(const featherstop::FeatherStopModel& base, double rotor_speed, double airspeed,
                                        const StabilityOptions& options);

/// The whole sweep, on one system built once (OperatingSystem: every point, boundary bisection and trim
/// on its workspace). A failed point is recorded (its Summary: the PointError's status and message; any other
/// exception: failed) and the sweep goes on; the result's Summary is the first failed point's. The rotor speeds
/// on up to `jobs` threads, each on a workspace of its own over the one system (OperatingSystem::worker()):
/// the result does not depend on `jobs`; options.progress is called one call at a time.
[[nodiscard]] StabilityResult run(const featherstop::FeatherStopModel& base, const StabilityOptions& options, int jobs = 1);

}  // namespace ff::stability
