// Folding response analysis (DFAL18) on the folding structure: gust response at each fold angle and airspeed by
// the transfer-function and state-space methods, internal loads at named elements, maneuver increments, limits.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/flutter/folding_structure.hpp"
#include "analysis/response/response_system.hpp"
#include "analysis/response/state_space.hpp"
#include "analysis/response/transfer_function.hpp"
#include "core/summary.hpp"
#include "core/units.hpp"

namespace ff::analysis {

/// A place where internal loads are computed: one end of a beam element of the folding frame.
struct LoadStation {
  enum class Quantity { axial, shear_chord, shear_normal, torque, bending_normal, bending_chord, bending, shear };
  std::string name;
  std::string element;  ///< frame beam name ("wing element 1", "blade 1 element 1", "mast", ...)
  int end = 0;          ///< 0: node i (inboard end), 1: node j
  Quantity quantity = Quantity::bending;
  double allowable = 0.0;  ///< limit load [N or N m] (> 0: limits are computed)
  double steady = 0.0;     ///< steady 1-g load [N or N m] added to the increments for the limits
  bool report_method = false;  ///< also eqs. 216-221 (wing elements whose inboard node is not the root)
};
[[nodiscard]] const char* to_string(LoadStation::Quantity q);
[[nodiscard]] bool is_moment(LoadStation::Quantity q);

/// Rigid-body vertical freedom of the fuselage (report IV.A.6.b) and the maneuver reference.
struct AircraftData {
  double weight = 0.0;  ///< [N] gross weight of the whole aircraft (both sides); 0: not given
  bool rigid_body_vertical = false;  ///< add the fuselage plunge freedom (needs weight)
};

struct FoldingGustRequest {
  std::vector<double> fold_angles;  ///< [rad]
  std::vector<double> airspeeds;    ///< [m/s]
  double density = 1.225;
  int modal_basis = 20;             ///< in-vacuo modes of the (augmented) folding model
  double structural_damping = 0.0;
  double reference_semichord = 0.0; ///< 0: the wing root strip's
  /// Gusts run at each point (1-cosine of `gust_chords` wing chords, sharp-edged, user table).
  std::vector<DiscreteGust> gusts;
  std::vector<std::string> gust_names;
  bool transfer_function = true;
  bool state_space = true;
  TransferFunctionOptions tf;
  StateSpaceOptions ss;
  AircraftData aircraft;
  bool maneuver = true;             ///< quasi-static load factor increment (needs aircraft weight)
  double time_step = 0.0;           ///< [s] 0: 1/40 of the period of the highest retained mode
  double duration = 0.0;            ///< [s] 0: the gust's length plus 5 periods of the lowest elastic mode
  std::vector<LoadStation> loads;
  /// Blade lift-curve slope factor versus fold angle (report IV.A.6.b: "adjusted with fold angle"); empty: 1.
  std::vector<double> slope_fold_angles, slope_factors;
};

/// One load history's peak.
struct LoadPeak {
  std::string station;
  double peak = 0.0;       ///< max |increment| [N or N m] for the gust amplitude run
  double time = 0.0;       ///< [s]
  double per_unit_gust = 0.0;  ///< peak per unit gust velocity
  double limit_gust = 0.0;     ///< (allowable - |steady|) / per_unit_gust [m/s]; 0 when no allowable
};

struct GustRun {
  std::string gust;
  std::string method;
  ResponseHistory history;
  std::vector<LoadPeak> peaks;
  std::vector<std::string> notes;
};

struct ManeuverResult {
  bool computed = false;
  std::string note;
  double alpha_per_g = 0.0;              ///< [rad] aircraft angle-of-attack increment per unit load factor
  std::vector<double> load_per_g;        ///< per station
  std::vector<double> limit_load_factor; ///< 1 + (allowable - |steady|) / |load per g|
};

struct FoldingGustPoint {
  double fold_angle = 0.0;
  double airspeed = 0.0;
  std::vector<std::string> channel_names;  ///< the system's output channels (load components)
  std::vector<Dim> channel_dims;
  std::vector<std::string> coordinate_names;
  Eigen::VectorXd coordinate_scale;        ///< multiplies q_j to give mode j's largest strip plunge [m]
  std::vector<GustRun> runs;
  ManeuverResult maneuver;
  TimeGrid grid;
  std::vector<std::string> notes;
};

struct FoldingGustResult {
  Summary summary;  ///< counters.points: (fold angle, airspeed) points computed
  std::vector<FoldingGustPoint> points;
  std::vector<std::string> notes;  ///< aircraft data the analysis does not use, and why (delta-3)
};

/// The response system of the folding structure at one airspeed: the augmented (fuselage) model reduced to its
/// in-vacuo modes, gust data per strip, 6 load components per station (then 3 eqs. 216-221 channels when asked).
/// Throws std::invalid_argument naming an unknown element or a bad station.
[[nodiscard]] ResponseSystem folding_response_system(const FoldingStructure& structure, const FoldingGustRequest& request,
                                                     double airspeed);

/// Load value of a station from its channels (components are rows station*6 .. station*6+5 of the outputs).
[[nodiscard]] double station_load(LoadStation::Quantity q, const Eigen::Ref<const Eigen::VectorXd>& components);

/// Quasi-static maneuver increment on the full condensed model (K - q A_s) x = F_alpha d_alpha + F_n d_n with the
/// lift balance L = d_n W / 2 (one side).
[[nodiscard]] ManeuverResult folding_maneuver(const FoldingStructure& structure, const FoldingGustRequest& request,
                                              double airspeed);

/// Runs every (fold angle, airspeed) point, on `jobs` threads (the result is the same for any value); progress lines
/// go to `progress` in point order.
[[nodiscard]] FoldingGustResult run_folding_gust(const FoldingModel& model, const FoldingGustRequest& request,
                                                 std::ostream* progress = nullptr, int jobs = 1);
/// The folding gust analysis entry point (the same as run_folding_gust).
[[nodiscard]] FoldingGustResult run(const FoldingModel& model, const FoldingGustRequest& request,
                                    std::ostream* progress = nullptr, int jobs = 1);

}  // namespace ff::analysis
