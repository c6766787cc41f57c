#include "rotor/special_provisions.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/interpolation.hpp"
#include "core/units.hpp"
#include "rotor/special_provisions_generic.hpp"

namespace ff::rotor {

namespace {
[[noreturn]] void bad(const std::string& what, const std::string& expected, double found) {
  throw std::invalid_argument(what + ": expected " + expected + ", found " + std::to_string(found));
}
void require_positive(double v, const std::string& what) {
  if (!std::isfinite(v) || v <= 0.0) bad(what, "a finite value > 0", v);
}
void require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) bad(what, "a finite value", v);
}
constexpr double kFootLength = 0.3048;  // m, exact
}  // namespace

double windmilling_collective(double airspeed, double radius, double rotor_speed, double shaft_angle,
                              double twist_at_73) {
  require_finite(airspeed, "windmilling collective: airspeed");
  require_positive(radius, "windmilling collective: radius");
  require_positive(rotor_speed, "windmilling collective: rotor speed");
  require_finite(shaft_angle, "windmilling collective: shaft angle");
  require_finite(twist_at_73, "windmilling collective: twist at 0.73 R");
  return std::cos(shaft_angle) * std::atan(airspeed / (0.73 * radius * rotor_speed)) - twist_at_73;  // eq. 134
}

CollectiveSchedule::CollectiveSchedule(std::vector<double> times, std::vector<double> values)
    : times_(std::move(times)), values_(std::move(values)) {
  if (times_.empty()) throw std::invalid_argument("collective schedule: expected at least one point, found none");
  if (times_.size() != values_.size())
    throw std::invalid_argument("collective schedule: expected as many values as times, found " +
                                std::to_string(values_.size()) + " values for " + std::to_string(times_.size()) +
                                " times");
  for (std::size_t i = 0; i < times_.size(); ++i) {
    require_finite(times_[i], "collective schedule: time " + std::to_string(i));
    require_finite(values_[i], "collective schedule: value " + std::to_string(i));
    if (i > 0 && !(times_[i] > times_[i - 1]))
      bad("collective schedule: time " + std::to_string(i), "> " + std::to_string(times_[i - 1]) + " (increasing)",
          times_[i]);
  }
}

CollectiveSchedule CollectiveSchedule::constant(double value) { return CollectiveSchedule({0.0}, {value}); }

CollectiveSchedule CollectiveSchedule::linear_ramp(double t1, double theta_0, double t2, double theta_1) {
  return CollectiveSchedule({t1, t2}, {theta_0, theta_1});
}

double CollectiveSchedule::value(double t) const {
  if (times_.size() == 1) return values_.front();
  return interp_linear(times_, values_, t);
}

double CollectiveSchedule::rate(double t) const {
  if (times_.size() == 1 || t < times_.front() || t >= times_.back()) return 0.0;
  const std::size_t i = bracket(times_, t);
  return (values_[i + 1] - values_[i]) / (times_[i + 1] - times_[i]);
}

HubRestraint::HubRestraint(double k_a, double k_b) : HubRestraint({0.0}, {k_a}, {k_b}) {}

HubRestraint::HubRestraint(std::vector<double> rotor_speed, std::vector<double> k_a, std::vector<double> k_b)
    : speed_(std::move(rotor_speed)), ka_(std::move(k_a)), kb_(std::move(k_b)) {
  if (speed_.empty() || ka_.size() != speed_.size() || kb_.size() != speed_.size())
    throw std::invalid_argument("hub restraint: expected equal, non-empty lists of rotor speed, K_a and K_b, found " +
                                std::to_string(speed_.size()) + ", " + std::to_string(ka_.size()) + ", " +
                                std::to_string(kb_.size()));
  for (std::size_t i = 0; i < speed_.size(); ++i) {
    require_finite(speed_[i], "hub restraint: rotor speed " + std::to_string(i));
    if (!std::isfinite(ka_[i]) || ka_[i] < 0.0) bad("hub restraint: K_a " + std::to_string(i), ">= 0", ka_[i]);
    if (!std::isfinite(kb_[i]) || kb_[i] < 0.0) bad("hub restraint: K_b " + std::to_string(i), ">= 0", kb_[i]);
    if (i > 0 && !(speed_[i] > speed_[i - 1]))
      bad("hub restraint: rotor speed " + std::to_string(i), "increasing rotor speeds", speed_[i]);
  }
}

double HubRestraint::k_a(double rotor_speed) const {
  return speed_.size() == 1 ? ka_.front() : interp_linear(speed_, ka_, rotor_speed);
}
double HubRestraint::k_b(double rotor_speed) const {
  return speed_.size() == 1 ? kb_.front() : interp_linear(speed_, kb_, rotor_speed);
}

TipPathPlaneFixed tip_path_plane_fixed(double a_prime, double b_prime, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {a_prime * c - b_prime * s, a_prime * s + b_prime * c};
}

XYMoments hub_restraint_moment_fixed(double k_a, double k_b, const TipPathPlaneFixed& tpp) {
  return {-k_b * tpp.lateral, k_a * tpp.longitudinal};  // eqs. 135-136
}

XYMoments fixed_to_rotating(const XYMoments& m, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {m.x * c + m.y * s, -m.x * s + m.y * c};  // eqs. 137-138
}

XYMoments hub_restraint_moment_rotating(const HubRestraint& restraint, double rotor_speed, double a_prime,
                                        double b_prime, double psi) {
  const auto m = generic::hub_restraint_moment_rotating(restraint.k_a(rotor_speed), restraint.k_b(rotor_speed),
                                                        a_prime, b_prime, psi);
  return {m.x, m.y};
}

MultibladeWeights multiblade_weights(std::size_t blade, std::size_t blade_count) {
  if (blade_count < 2) bad("multiblade weights: blade count", ">= 2", static_cast<double>(blade_count));
  if (blade < 1 || blade > blade_count)
    bad("multiblade weights: blade number", "1.." + std::to_string(blade_count), static_cast<double>(blade));
  const double psi_k = 2.0 * kPi * static_cast<double>(blade - 1) / static_cast<double>(blade_count);
  return {std::cos(psi_k), std::sin(psi_k)};
}

double blade_flap(std::size_t blade, std::size_t blade_count, double precone, double a_prime, double b_prime) {
  const auto w = multiblade_weights(blade, blade_count);
  return precone + w.cos_weight * a_prime + w.sin_weight * b_prime;
}

XYMoments flapping_stop_moment(const FlappingStops& stops, std::size_t blade_count, double precone, double a_prime,
                               double b_prime) {
  if (!(stops.upper > stops.lower)) bad("flapping stops: upper stop", "> lower stop " + std::to_string(stops.lower),
                                        stops.upper);
  if (!std::isfinite(stops.stiffness) || stops.stiffness < 0.0) bad("flapping stops: K_stop", ">= 0", stops.stiffness);
  std::vector<double> c(blade_count), s(blade_count);
  for (std::size_t k = 1; k <= blade_count; ++k) {
    const auto w = multiblade_weights(k, blade_count);
    c[k - 1] = w.cos_weight;
    s[k - 1] = w.sin_weight;
  }
  const auto m = generic::flapping_stop_moment(stops, blade_count, c.data(), s.data(), precone, a_prime, b_prime);
  return {m.x, m.y};
}

double feather_rate_deg_per_s(double feather_time) {
  require_positive(feather_time, "feather rate: time to feather");
  return 108.8 / feather_time;  // eq. 222
}

double inflow_angle_three_quarter(double airspeed, double rotor_speed, double radius) {
  require_finite(airspeed, "inflow angle: airspeed");
  require_positive(radius, "inflow angle: radius");
  require_finite(rotor_speed, "inflow angle: rotor speed");
  return std::atan2(airspeed, rotor_speed * radius);  // eq. 224 as printed
}

double flap_damping_coefficient(double lock_number, double airspeed, double rotor_speed, double radius) {
  if (!std::isfinite(lock_number) || lock_number < 0.0) bad("flap damping: Lock number", ">= 0", lock_number);
  return lock_number / 16.0 * std::cos(inflow_angle_three_quarter(airspeed, rotor_speed, radius));  // eq. 223
}

double optimum_feather_time(double diameter) {
  require_positive(diameter, "optimum feather time: rotor diameter");
  return 2.75 * std::sqrt(diameter / (38.5 * kFootLength));  // eq. 225
}

}  // namespace ff::rotor
