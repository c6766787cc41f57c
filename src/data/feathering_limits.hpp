// Plain data of the gust and maneuver limits during blade feathering (report IV.A.6, ARAP06 at constant rpm):
// the request (rotor speeds, gust, load factor, allowable schedules) and the result per rotor speed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/summary.hpp"
#include "data/featherstop_case.hpp"
#include "data/rotor_summary.hpp"
#include "data/stability.hpp"  // TrimSettings (the windmilling collective at each rotor speed)

namespace ff::limits {

/// An allowable load versus rotor speed in percent of the hover rotor speed: linear between the points, held
/// beyond the ends; one value: the same at every rotor speed.
struct AllowableSchedule {
  std::vector<double> rpm_percent;  ///< increasing
  std::vector<double> values;       ///< [N m], > 0
  [[nodiscard]] double at(double percent) const;
};

struct FeatheringLimitsRequest {
  std::vector<double> rotor_speeds;  ///< [rad/s], each held constant in its own runs
  double hover_rotor_speed = 0;      ///< [rad/s]: the allowable schedules' 100 %
  double airspeed = 0;               ///< [m/s]
  double load_station_radius = 0;    ///< [m]: the fold hinge (blade bending of what lies outboard)
  double gust_amplitude = 0;         ///< [m/s] the gust run's peak upward velocity (1-cosine)
  double gust_length = 0;            ///< [m] 1-cosine length along the flight path
  double linearity_ratio = 0.5;      ///< the second gust run at this fraction of the amplitude (linearity check)
  double settle_time = 0;            ///< [s] at constant rpm before the gust (and before the maneuver window)
  double ring_time = 0;              ///< [s] after the gust has passed
  double weight = 0;                 ///< [N] the aircraft's (both wing halves and rotors: the model is one side)
  double load_factor = 2.0;          ///< maneuver trim's n
  bool maneuver = true;
  /// Also the push-over limit (n < 1: the wing and shaft angles lowered) from the same trim's load per g.
  bool push_over = false;
  /// Also a sharp-edged vertical gust of the same amplitude (a step at settle_time, held over the same window).
  bool sharp_edged = false;
  /// Runs of the bracketed search after the linear estimate of each limit (the response is not exactly linear in
  /// the gust and the shaft angle), until the load is within 0.1 % of the allowable; 0: the linear estimate only.
  int limit_iterations = 6;
  bool check_limits = false;         ///< with limit_iterations 0: rerun at the linear limits (their loads in the result)
  AllowableSchedule gust_allowable;      ///< limit load (static strength)
  AllowableSchedule maneuver_allowable;  ///< oscillatory (fatigue) limit; at 0 rpm the static load is held to it
  stability::TrimSettings trim;          ///< windmilling collective at each rotor speed
};

/// One gust or maneuver run's peak of the station bending |M| = hypot(flap, lag) over the blades.
struct LimitsRun {
  std::string name;      ///< "steady", "gust", "gust_small", "maneuver", "check_gust", "check_maneuver"
  Summary summary;       ///< the simulation's
  double peak = 0;       ///< [N m] max over blades and the window of |M|
  double peak_time = 0;  ///< [s]
  int peak_blade = 0;    ///< 1-based
  double oscillatory = 0;  ///< [N m] max |M - mean M| over the window's whole revolutions (rotating rotor)
};

/// One gust shape's limits at a rotor speed (the 1-cosine gust's are LimitsPoint's own fields).
struct GustLimits {
  bool done = false;
  double peak = 0;                     ///< [N m] largest |M| with the gust run
  double increment_per_unit_gust = 0;  ///< [N m per m/s] max |M_gust - M_steady| / amplitude
  double limit_gust_up = 0, limit_gust_down = 0, limit_gust = 0;  ///< [m/s] (limit_gust = the smaller)
  double limit_gust_up_linear = 0, limit_gust_down_linear = 0;     ///< [m/s] the linear scaling's estimates
  double check_up_peak = -1, check_down_peak = -1;  ///< [N m] peak of the last run at each limit; < 0: none
};

struct LimitsPoint {
  double rotor_speed = 0;     ///< [rad/s]
  double rpm_percent = 0;     ///< of the hover rotor speed
  Summary summary;            ///< ok, or why the point has no (or only part of a) result; the row stays
  double collective = 0;      ///< [rad] windmilling (zero rotor torque) at this rotor speed and airspeed
  double trim_torque = 0;     ///< [N m] holding torque left at the trim
  std::vector<LimitsRun> runs;
  // gust
  double steady_peak = 0;           ///< [N m] largest |M| of the no-gust run over the gust window
  double gust_peak = 0;             ///< [N m] largest |M| with the gust
  double increment_per_unit_gust = 0;  ///< [N m per m/s] max |M_gust - M_steady| / amplitude
  double linearity_deviation = -1;  ///< max |D - D_small| / max |D| of the per-unit-gust increments; < 0: not run
  double gust_allowable = 0;        ///< [N m]
  double limit_gust_up = 0, limit_gust_down = 0, limit_gust = 0;  ///< [m/s] (limit_gust = the smaller)
  double limit_gust_up_linear = 0, limit_gust_down_linear = 0;     ///< [m/s] the linear scaling's estimates
  double check_gust_peak = -1, check_gust_down_peak = -1;  ///< [N m] peak of the last run at each limit; < 0: none
  GustLimits sharp_gust;            ///< the sharp-edged gust's (request.sharp_edged)
  // maneuver
  bool maneuver_done = false;
  std::string maneuver_load_kind;   ///< "oscillatory" (rotating) or "static" (0 rpm)
  double maneuver_alpha = 0;        ///< [rad] wing and shaft angle increment of the maneuver trim
  double achieved_load_factor = 0;  ///< 1 + lift increment (wing strips + rotor normal force, both sides) / W
  double wing_lift_1g = 0, rotor_lift_1g = 0;  ///< [N] one side, the no-gust run's (wing strips; rotor normal force)
  double wing_lift_increment = 0;   ///< [N] one side, wing strips
  double rotor_lift_increment = 0;  ///< [N] one side, the rotor's force normal to the flight path
  double alpha_per_g = 0;           ///< [rad] per unit load factor
  double maneuver_load_1g = 0;      ///< [N m] the steady run's maneuver load (oscillatory or static)
  double maneuver_load_n = 0;       ///< [N m] the maneuver run's
  double maneuver_load_per_g = 0;   ///< [N m] (n-load - 1 g load) / (n - 1), for the table
  double maneuver_allowable = 0;    ///< [N m]
  double limit_load_factor = 0;
  double limit_load_factor_linear = 0;  ///< the linear scaling's estimate
  double check_load_factor = -1;    ///< achieved n of the last run at the limit; < 0: none
  double check_maneuver_load = -1;  ///< [N m] its maneuver load
  // push-over (request.push_over): the limit load factor below 1 from the same load per g
  bool push_over_done = false;
  double limit_load_factor_down = 0, limit_load_factor_down_linear = 0;
  double check_load_factor_down = -1, check_maneuver_load_down = -1;  ///< as check_load_factor, check_maneuver_load
  int limit_runs = 0;               ///< runs of the limit iterations (gust up, down, maneuver)
  std::vector<std::string> notes;
};

struct FeatheringLimitsResult {
  Summary summary;  ///< counters.points: rotor speeds computed; the first failed point's status
  std::vector<LimitsPoint> points;
  std::vector<std::string> notes;
  double wing_angle_of_attack = 0;  ///< [rad] the runs' steady wing angle (the feather-stop case's)
  /// The free aircraft's plunging weight per side (a rigid-body plunge mode: plunge relief, the load factor its
  /// acceleration; featherstop::plunge_mass g0) [N]; 0: the aircraft held (no rigid-body plunge).
  double plunge_weight = 0;
  /// The rotor's summary (Lock number, solidity, ...) at the flight density and the limits' rotor speeds, where
  /// the feather-stop case has a rotor input (run_case).
  std::optional<rotor::RotorSummary> rotor_summary;
};

/// A limits case as read: the feather-stop case it runs (not assembled) and the request.
struct FeatheringLimitsCase {
  featherstop::FeatherStopCase featherstop;
  FeatheringLimitsRequest request;
  std::vector<std::string> notes;
};

}  // namespace ff::limits
