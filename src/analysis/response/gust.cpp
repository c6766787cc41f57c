// Gust velocity at a station (penetration delay) and the time a gust acts.
#include "analysis/response/gust.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/interpolation.hpp"
#include "core/units.hpp"

namespace ff::analysis {

namespace {

void check_speed(double speed) {
  if (!(speed > 0.0 && std::isfinite(speed)))
    throw std::invalid_argument("gust: flight speed must be > 0, found " + std::to_string(speed));
}

}  // namespace

double gust_velocity(const DiscreteGust& gust, double t, double x_station, double speed) {
  check_gust(gust);
  check_speed(speed);
  const double tau = t - x_station / speed;  // time since the front reached this station
  switch (gust.shape) {
    case GustShape::one_minus_cosine: {
      const double x = speed * tau;  // distance penetrated
      if (x < 0.0 || x > gust.length) return 0.0;
      return 0.5 * gust.amplitude * (1.0 - std::cos(2.0 * kPi * x / gust.length));
    }
    case GustShape::sharp_edged:
      return tau < 0.0 ? 0.0 : gust.amplitude;
    case GustShape::time_history:
      if (tau < gust.times.front()) return 0.0;
      return interp_linear(gust.times, gust.velocities, tau);
  }
  return 0.0;
}

double gust_duration(const DiscreteGust& gust, double speed) {
  check_gust(gust);
  check_speed(speed);
  switch (gust.shape) {
    case GustShape::one_minus_cosine:
      return gust.length / speed;
    case GustShape::sharp_edged:
      return std::numeric_limits<double>::infinity();
    case GustShape::time_history:
      return gust.times.back();
  }
  return 0.0;
}

}  // namespace ff::analysis
