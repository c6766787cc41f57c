// Plain data of the folding gust and maneuver response analysis: the gusts, load stations and method options
// asked, and the response histories, load peaks, maneuver increments and limits found.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/summary.hpp"
#include "core/units.hpp"

namespace ff::analysis {

enum class GustShape { one_minus_cosine, sharp_edged, time_history };

/// A discrete vertical gust met by the aircraft flying at `speed`. The gust front reaches the reference
/// station (streamwise position x = 0) at t = 0; a station at x (positive aft) meets it x / V later.
struct DiscreteGust {
  GustShape shape = GustShape::one_minus_cosine;
  double amplitude = 0.0;  ///< w_g max [m/s] (1-cosine peak, sharp-edged step); unused for time_history
  double length = 0.0;     ///< 1-cosine gradient-to-gradient length L_g [m] (the report: 25 wing chords)
  std::vector<double> times;       ///< time_history: sample times [s] at the reference station, increasing
  std::vector<double> velocities;  ///< time_history: w_g [m/s], linear between samples, held after the last
};

/// 1-cosine gust of length `chords` wing chords: w = A/2 (1 - cos(2 pi x_p / L)), 0 <= x_p <= L.
[[nodiscard]] DiscreteGust one_minus_cosine_gust(double amplitude, double chords, double wing_chord);
[[nodiscard]] DiscreteGust sharp_edged_gust(double amplitude);
/// Piecewise-linear time history; zero before the first sample.
[[nodiscard]] DiscreteGust gust_time_history(std::vector<double> times, std::vector<double> velocities);
/// Throws std::invalid_argument for a non-finite amplitude, a non-positive 1-cosine length or a time history
/// whose times and velocities differ in number or whose times do not increase.
void check_gust(const DiscreteGust& g);

/// Uniform time grid t_k = k dt, k = 0..steps.
struct TimeGrid {
  double dt = 0.0;
  int steps = 0;
  [[nodiscard]] double time(int k) const { return k * dt; }
};

/// Time histories of a response: the coordinates q and the output channels.
struct ResponseHistory {
  std::string method;
  std::vector<double> time;
  Eigen::MatrixXd coordinates;  ///< n x (steps + 1)
  Eigen::MatrixXd outputs;      ///< n_out x (steps + 1)
};

/// Where the roots and their residues come from.
enum class RootSource {
  pk,            ///< p-k roots at the flight speed (true damping), residues of the p-k system at each root's k
  k_method,      ///< the report's: k-method roots matched to the flight speed (eq. 192), damping from g (eqs. 202-208)
  quasi_steady,  ///< exact partial fractions of the quasi-steady (C = 1) model
  // pk and k_method take their aperiodic roots (rigid-body freedoms) from the quasi-steady model.
};
[[nodiscard]] const char* to_string(RootSource s);

struct TransferFunctionOptions {
  RootSource source = RootSource::pk;
  double cutoff_frequency = 2.0 * kPi * 200.0;  ///< [rad/s] roots above are dropped (the report's 200 Hz)
  double pole_zero_tolerance = 0.01;            ///< a pole within this fraction of a zero cancels; <= 0: off
  bool frueh_miller = false;                    ///< eq. 213 damping for k-method roots
  /// k-method sweep (descending); empty: 120 values from 3 down to 0.002.
  std::vector<double> reduced_frequencies;
};

struct StateSpaceOptions {
  bool wagner_lag = true;   ///< false: quasi-steady circulation (C(k) = 1)
  bool kussner_lag = true;  ///< false: quasi-steady gust lift (eq. 214 at once)
};

/// A place where internal loads are computed: one end of a beam element of the folding frame.
/// The control quantities (control-system, pitch-link load) take the fold-hinge end of a blade's first element
/// (end i of "blade k element 1"): its 6 resultants are then resolved in the axes of a feathering (pitch) axis
/// (x the pitch axis, z the fold axis, y = z x x) and the load is the moment about x, the moment the feathering
/// spring on that axis carries: control_inboard about the hub segment's axis e_r (a fold hinge outboard of the
/// pitch-change spindle), control_outboard about the folded blade's span (the D270A's: the hinge inboard of the
/// spindle), control about the axis of whichever feathering spring is flexible (exactly one must be).
struct LoadStation {
  enum class Quantity {
    axial, shear_chord, shear_normal, torque, bending_normal, bending_chord, bending, shear,
    control, control_inboard, control_outboard
  };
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
[[nodiscard]] bool is_control(LoadStation::Quantity q);
/// Load value of a station from its channels (components are rows station*6 .. station*6+5 of the outputs).
[[nodiscard]] double station_load(LoadStation::Quantity q, const Eigen::Ref<const Eigen::VectorXd>& components);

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
  /// Load factors at which the maneuver's tip deflections and station loads are also given (n x the per-g state).
  std::vector<double> maneuver_load_factors;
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
  /// Blade tip deflections [m]: per blade, in-plane then out-of-plane (station "blade k tip"; no limit gust).
  std::vector<LoadPeak> tip_peaks;
  double largest_tip_in_plane = 0;      ///< [m] largest in-plane tip_peaks peak over the blades
  double largest_tip_out_of_plane = 0;  ///< [m] largest out-of-plane tip_peaks peak over the blades
  std::vector<std::string> notes;
};

struct ManeuverResult {
  bool computed = false;
  std::string note;
  double alpha_per_g = 0.0;              ///< [rad] aircraft angle-of-attack increment per unit load factor
  std::vector<double> load_per_g;        ///< per station
  std::vector<double> limit_load_factor; ///< 1 + (allowable - |steady|) / |load per g|
  std::vector<double> tip_per_g;         ///< [m] per blade: in-plane, out-of-plane tip deflection per unit load factor
  /// At each request.maneuver_load_factors n: the quasi-static state n x (the 1-g state), measured from the unloaded
  /// structure (no lift, no weight; the model is linear about it): tips [m] as tip_per_g, loads as load_per_g.
  struct AtLoadFactor {
    double load_factor = 1.0;
    std::vector<double> tips, loads;
  };
  std::vector<AtLoadFactor> at_load_factors;
};

struct FoldingGustPoint {
  double fold_angle = 0.0;
  double airspeed = 0.0;
  std::vector<std::string> channel_names;  ///< the system's output channels (load components, then tip deflections)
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

}  // namespace ff::analysis
