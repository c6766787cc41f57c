// The gust velocity at a station of the folding response analysis (the shapes: data/gust.hpp): the gust
// penetration delay of a station by its streamwise position.
#pragma once

#include <vector>

#include "data/gust.hpp"  // GustShape, DiscreteGust and its three shapes

namespace ff::analysis {

/// Gust velocity [m/s] at time t at a station `x_station` [m] aft of the reference station, flying at
/// `speed` [m/s]: the reference profile delayed by x_station / speed.
/// Throws std::invalid_argument for a bad gust (non-positive length, unsorted or mismatched table) or speed.
[[nodiscard]] double gust_velocity(const DiscreteGust& gust, double t, double x_station, double speed);

/// Time for which the gust acts at a station: L_g / V (1-cosine), last sample (time history), infinite
/// (sharp-edged).
[[nodiscard]] double gust_duration(const DiscreteGust& gust, double speed);

}  // namespace ff::analysis
