// Gust and maneuver limits during blade feathering (report IV.A.6, "Program ARAP06 was used to evaluate the
// limits during blade feathering"): feather-stop runs at constant rpm, the fold-hinge bending against allowables.
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <vector>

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

/// The force normal to the flight path (up) on one side's wing strips (eqs. 96-105) and its rotor (the hub force of
/// eqs. 82-88 turned to fixed axes) at the window-mean state of a run [N]: coordinates over samples [begin, end) of
/// r.time, hub forces over [load_begin, load_end) of the load channels' time base.
struct SideLift {
  double wing = 0, rotor = 0;
};
[[nodiscard]] SideLift side_lift(const featherstop::FeatherStopModel& m, const featherstop::FeatherStopResult& r,
                                 std::size_t begin, std::size_t end, std::size_t load_begin, std::size_t load_end);

/// The model with the wing and shaft angles of attack raised together by dalpha [rad] (the wing, the
/// interference's wing and the pylon's conversion angle: "the wing and shaft angles of attack were adjusted to
/// provide the required lift", IV.A.6.b; the load-factor calculation of IV.A.5.b).
[[nodiscard]] featherstop::FeatherStopModel tilted(const featherstop::FeatherStopModel& m, double dalpha);

/// The maneuver trim's first angle: (n - 1) W / 2 over the wing strips' lift slope q sum a c dL (one side, rigid wing).
[[nodiscard]] double maneuver_first_angle(const featherstop::FeatherStopModel& m, double load_factor, double weight);

/// The maneuver trim's iteration: run_at(angle, achieved n) at the first angle, then once more at the secant
/// angle when the achieved load factor is more than 1 % of n - 1 off. `angle`, `load_factor`: the last run
/// that worked (0, 0: none); last_ok: the last run worked.
struct ManeuverTrim {
  double angle = 0, load_factor = 0;
  bool last_ok = false;
  int runs = 0;
};
[[nodiscard]] ManeuverTrim maneuver_trim(double first_angle, double load_factor,
                                         const std::function<bool(double angle, double& achieved)>& run_at);

/// A feather-stop model's flight trimmed to load factor n (wing and shaft angles together, as the limits'
/// maneuver): runs at the model's initial rotor speed and collective, held constant, without and with the angle
/// increment; n = 1 + 2 (dL_wing + dN_rotor) / W over whole revolutions after `settle_time` (the settled part at
/// rest). `model` is the trimmed one; the lifts are one side's.
struct LoadFactorTrim {
  featherstop::FeatherStopModel model;
  double load_factor = 1, achieved_load_factor = 1, weight = 0;
  double angle = 0;                           ///< [rad] wing and shaft angle increment
  double wing_lift_1g = 0, rotor_lift_1g = 0; ///< [N] the untilted run's
  double wing_lift_increment = 0, rotor_lift_increment = 0;  ///< [N] at the returned angle
  int runs = 0;
  Summary summary;
};
[[nodiscard]] LoadFactorTrim load_factor_trim(const featherstop::FeatherStopModel& model,
                                              const featherstop::RunOptions& options, double load_factor, double weight,
                                              double settle_time = 0.5);

/// Every rotor speed of the request: the windmilling collective, the no-gust, gust and maneuver runs, the
/// limits. A point that fails keeps its row (its Summary says why). `progress`: one line per run (may be null).
[[nodiscard]] FeatheringLimitsResult run(const featherstop::FeatherStopModel& base,
                                         const featherstop::RunOptions& options, const FeatheringLimitsRequest& request,
                                         std::ostream* progress = nullptr);

}  // namespace ff::limits
