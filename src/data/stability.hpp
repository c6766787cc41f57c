// Plain data of the proprotor / pylon stability analysis: its options (trim, tracking, derivative rotor
// aerodynamics) and its results (modes, tracks, boundaries per rotor speed).
#pragma once

#include <complex>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/summary.hpp"
#include "data/rotor_summary.hpp"

namespace ff::stability {

/// Rotor aerodynamics given as derivatives instead of blade strips ("derivative" rotor aerodynamics,
/// report section I.B.1): generalized forces on the wing-pylon coordinates Q = -(K q + C q_dot), per
/// unit dynamic-pressure-independent form as given (the case reader scales them to the flight condition).
struct DerivativeAerodynamics {
  bool enabled = false;
  Eigen::MatrixXd stiffness;  ///< K, wing-pylon modes x modes [N/m: generalized force per modal coordinate, a length]
  Eigen::MatrixXd damping;    ///< C [N s/m]
};

struct TrimSettings {
  bool windmilling = true;   ///< collective for zero rotor torque; otherwise the model's collective
  double tolerance = 1e-10;  ///< relative Newton step
  int max_iterations = 40;   ///< Newton iterations of the coordinates
  /// The coordinates' equilibrium is accepted when the Newton step meets the tolerance and |q_ddot| has
  /// fallen to this fraction of its undeflected-start value (or to zero).
  double residual_reduction = 1e-8;
  /// Windmilling: first guess of the collective [rad]; NaN: zero angle of attack at 3/4 R.
  double initial_collective = std::numeric_limits<double>::quiet_NaN();
  double collective_search = 20.0 * 0.017453292519943295;  ///< bracket search half-width about the guess [rad]
  int max_torque_evaluations = 80;
  /// A neighbouring operating point's equilibrium (full first-order state): a start of the coordinates'
  /// Newton where the undeflected start fails (continuation along the sweep); empty: none.
  Eigen::VectorXd start_state;
  /// Windmilling: collectives of the continuation walk from the nearest converged collective toward one
  /// where Newton fails from every start (steps halved on failure, at most this many solves per walk).
  int max_continuation_steps = 24;
  /// false: none of the continuation (neighbouring point's start, walk, second search): Newton from the
  /// nearest collective's equilibrium and the undeflected state only.
  bool continuation = true;
};

/// How the coordinates of a mode shape are named and weighted.
struct CoordinateInfo {
  std::vector<std::string> names;   ///< displacement coordinates
  std::vector<std::string> kinds;   ///< "fixed", "collective", "cyclic_cos", "cyclic_sin", "reactionless"
  std::vector<int> partner;         ///< cyclic_cos -> its cyclic_sin, else -1
  Eigen::VectorXd weight;           ///< kinetic-energy weight of each coordinate (mass diagonal)
  bool has_inflow = false;          ///< the state ends with the induced velocity
};

struct Mode {
  std::complex<double> eigenvalue;  ///< s = sigma + i omega [1/s], omega >= 0
  double frequency = 0;             ///< omega [rad/s]
  double per_rev = 0;               ///< omega / Omega (0 when the rotor is stopped)
  double damping_ratio = 0;         ///< -sigma / |s| (real root: +1 stable, -1 divergent)
  bool real_root = false;
  std::vector<double> participation;  ///< energy share of every coordinate, sums to 1
  std::string dominant;             ///< coordinate with the largest share
  std::string whirl;                ///< of the largest cyclic pair: progressive / regressive; or collective,
                                    ///< reactionless, none
  Eigen::VectorXcd shape;           ///< sqrt(weight) * displacement part, unit norm (for MAC)
};

/// One named mode followed across the points of a sweep.
struct Track {
  std::string name;
  std::vector<int> index;  ///< mode index at each point, -1 where the track has no mode
};

struct TrackingOptions {
  double ambiguity = 0.1;  ///< MAC values closer than this are a tie, decided by eigenvalue proximity
  double min_mac = 0.3;    ///< below this a mode starts a new track
};

enum class Method {
  automatic,   ///< multiblade when its periodic residual is below the tolerance, else Floquet
  multiblade,  ///< eigenvalues of the revolution-mean multiblade matrix (constant coefficients)
  floquet,     ///< monodromy over one revolution
};

struct StabilityOptions {
  std::vector<double> rotor_speeds;  ///< [rad/s], >= 0
  std::vector<double> airspeeds;     ///< [m/s], increasing
  TrimSettings trim;
  Method method = Method::automatic;
  double periodic_tolerance = 1e-6;  ///< automatic: largest periodic residual accepted for multiblade
  int residual_samples = 8;          ///< instants per revolution for the periodic residual
  int floquet_steps = 64;            ///< Magnus steps per revolution
  double damping_threshold = 0;      ///< boundary where a tracked mode's damping ratio falls below this
  bool locate_boundary = true;
  double boundary_tolerance = 0.05;  ///< airspeed bracket width at which the root finder stops [m/s]
  double limit_speed = 0;            ///< V_L [m/s]; 0: no margin
  double limit_factor = 1.15;        ///< MIL-A-8870: stable up to 1.15 V_L
  double min_frequency = 0;          ///< modes below this [rad/s] that are not real roots are left out
  TrackingOptions tracking;
  DerivativeAerodynamics derivative_aero;  ///< wing-pylon derivative rotor aerodynamics (scaled by q, see reader)
  /// Also the rotor's aerodynamic derivatives on the wing-pylon modes at every trimmed point (blade strips).
  bool rotor_derivatives = false;
  /// Scales the derivative aerodynamics to an airspeed (the reader's law); empty: used as given.
  std::function<DerivativeAerodynamics(double rotor_speed, double airspeed)> derivative_law;
  std::function<void(const std::string&)> progress;
};

/// Everything computed at one operating point.
struct PointResult {
  double rotor_speed = 0, airspeed = 0;
  double collective = 0;           ///< trim collective [rad]
  double torque = 0;               ///< rotor torque at trim [N m]
  double trim_residual = 0;        ///< |q_ddot| of the coordinates' equilibrium [SI]
  double trim_initial_residual = 0;  ///< |q_ddot| of the undeflected start [SI]
  int trim_iterations = 0;         ///< Newton iterations of the coordinates
  int torque_evaluations = 0;      ///< collectives tried by the windmilling trim
  Eigen::VectorXd trim_state;      ///< first-order state of the equilibrium (the next point's first start)
  std::string method;              ///< "multiblade", "floquet", "time_invariant (rotor stopped)"
  std::string reason;              ///< why that method
  double periodic_residual = 0;    ///< of the multiblade matrix over one revolution (0 when stopped)
  double base_drift = 0;           ///< largest |q_ddot| of the base state over a revolution [SI]
  double min_harmonic_share = 1;   ///< Floquet: smallest energy share of the chosen harmonic
  std::vector<std::string> coordinates;  ///< fixed-frame coordinate names of the participations
  std::vector<Mode> modes;
  /// Rotor derivatives Q_aero = -(K q + C q_dot) on the wing-pylon modes (options.rotor_derivatives; else empty).
  Eigen::MatrixXd rotor_stiffness, rotor_damping;
  double dynamic_pressure = 0;  ///< rho U^2 / 2 at the point [Pa]
  /// not_converged: no trim (Newton or the windmilling collective search); not_finite: the equations of
  /// motion at the point; failed: an eigen-solution. Counters: trim iterations, torque evaluations, points 1.
  Summary summary;
  [[nodiscard]] bool ok() const { return summary.ok(); }
};

struct Boundary {
  std::string kind = "none";  ///< "flutter", "divergence", "none" (stable over the range), "below_range"
  double airspeed = 0;        ///< [m/s]
  std::string mode;           ///< critical track
  double frequency = 0;       ///< of the critical mode at the boundary [rad/s]
  int evaluations = 0;        ///< root-finder operating points
  int failed_evaluations = 0; ///< of those, points that did not trim (treated as the unstable side)
  int skipped = 0;            ///< failed grid points stepped over below the crossing
  double bracket = 0;         ///< final bracket width [m/s]
  double margin = 0;          ///< airspeed - limit_factor V_L [m/s] (0 without a limit speed)
  bool margin_met = true;
};

struct RpmSweep {
  double rotor_speed = 0;
  std::vector<PointResult> points;  ///< one per airspeed
  std::vector<Track> tracks;
  Boundary boundary;
};

struct StabilityResult {
  std::vector<RpmSweep> sweeps;
  std::vector<std::string> coordinate_names;  ///< of the first point (gimbal lockout by rpm may change them)
  /// The first failed point's status and message (the other points are results all the same); counters
  /// summed over the grid points (not the boundary root finder's).
  Summary summary;
  [[nodiscard]] bool ok() const { return summary.ok(); }
  double wall_time = 0;  ///< [s]
  /// Of the case's rotor at the flight density and the sweep's rotor speeds (run_case; run leaves it empty).
  std::optional<rotor::RotorSummary> rotor_summary;
};

}  // namespace ff::stability
