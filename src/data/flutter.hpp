// Plain data of the folding flutter and divergence analysis: the request, the strips and in-vacuo modes of the
// folding structure at a fold angle, and the k-method, p-k and divergence results.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/summary.hpp"

namespace ff::analysis {

/// What `featherfold flutter` computes at each fold angle.
struct FoldingFlutterRequest {
  std::vector<double> fold_angles;          ///< [rad]
  double density = 1.225;                   ///< rho [kg/m^3]
  bool k_method = true;                     ///< the report's method (eqs. 187-192)
  bool pk_method = true;                    ///< true damping at the given airspeeds
  std::vector<double> reduced_frequencies;  ///< k = omega b_r / V, descending
  std::vector<double> airspeeds;            ///< [m/s] ascending, for p-k
  double structural_damping = 0.0;          ///< g of eq. 155 on the whole stiffness
  double reference_semichord = 0.0;         ///< b_r [m]; 0: the wing root strip's semichord
  int modal_basis = 0;                      ///< 0: the retained coordinates (as the report); m: m in-vacuo modes
  int in_vacuo_modes = 12;                  ///< modes reported, and the p-k roots tracked
  /// Streamwise angle of attack with the bending-slope term of swept strips (see FoldingAeroOptions).
  bool bending_slope_term = true;
};

/// How the strips of the folding structure enter the flutter model.
struct FoldingAeroOptions {
  /// true: the streamwise angle of attack alpha_s = cos(Lambda) theta - sin(Lambda) w' (the report's theta_x
  /// of strips parallel to the stream, eqs. 163-169); false: the twist term cos(Lambda) theta only (drops
  /// the bending slope, to show what it does).
  bool bending_slope_term = true;
};

enum class StripKind { wing, blade, pylon };

/// Aerodynamic strip in its normal-section axes: span axis s (the beam's elastic axis), chord axis
/// c = n x s (aft: y for the unswept wing and the spread blades), normal n (z for the wing and blade 1;
/// eq. 177's z^IV for blades 2 and 3). Swept strips are normal sections (see docs: the report's streamwise
/// dumbbells coincide with these at zero sweep and fold).
struct FoldingStrip {
  std::string name;
  StripKind kind = StripKind::wing;
  int blade = -1;        ///< 0-based blade index for blade strips
  int station = -1;      ///< 0-based station along the wing / blade
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] strip reference point (elastic axis)
  Eigen::Vector3d span_axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double semichord = 0;  ///< [m] section semichord normal to the beam axis (as tabulated)
  double width = 0;      ///< [m] strip length along the beam axis
  double sweep = 0;      ///< [rad] beam axis from the cross-stream direction (wing sweep; blade: fold angle)
  double streamwise_semichord = 0;  ///< [m] semichord / cos(sweep) (0 when the strip lies along the stream)
  double streamwise_width = 0;      ///< [m] width * cos(sweep), cross-stream extent
  double a = 0;          ///< elastic axis aft of mid-chord in semichords (Theodorsen a)
  double lift_curve_slope = 0;
  /// Vertical-gust share of the strip (the z component of its normal): 1 for the wing and blade 1, 1/2 for
  /// blades 2 and 3 -- the report's "1/2 Delta Y_i" input for blades 2 and 3 (note to eq. 214).
  double gust_width_factor = 1;
  /// (h, alpha) = to_retained * q: h the normal deflection (positive along n, "down") at the reference point,
  /// alpha the nose-up pitch about the span axis s (normal-section angle of attack change).
  Eigen::MatrixXd to_retained;
  /// Streamwise pitch axis of the strip: (free stream y) x n, the cross-stream direction in the strip plane
  /// (x for the wing and blade 1). The report's retained theta_x is the rotation about it.
  Eigen::Vector3d cross_stream_axis = Eigen::Vector3d::UnitX();
  /// dh/ds, the bending slope of the normal deflection along s per unit retained coordinate (1 x n): minus
  /// the rotation about c, recovered statically from the condensed coordinates (eq. 180).
  Eigen::RowVectorXd bending_slope;
  /// (h, alpha_s) = streamwise_motion * q: h as in to_retained; alpha_s the streamwise angle of attack (nose
  /// up), the rotation about cross_stream_axis: alpha_s = cos(Lambda) theta + sin(Lambda) dh/ds (h down;
  /// with an upward deflection w this is the swept-wing cos(Lambda) theta - sin(Lambda) w'). Used with the
  /// streamwise semichord and width, as the report's strips "parallel to the freestream" (eq. 166).
  Eigen::MatrixXd streamwise_motion;
  int plunge_index = -1;  ///< retained index of h (wing and blade strips)
  int pitch_index = -1;   ///< retained index of alpha (wing and blade strips)
  double dumbbell_d = 0;     ///< [m] dumbbell length (eq. 157): quarter to three-quarter chord, = b
  double dumbbell_xbar = 0;  ///< [m] h1 (quarter chord) to the elastic axis, aft positive (eq. 156)
};

/// Strain-energy groups used to name the modes.
enum class FoldingEnergyGroup {
  wing_beam, wing_chord, wing_torsion, wing_axial, pylon_pitch, pylon_yaw, mast_torsion, mast_bending, hub,
  blade_beam, blade_chord, blade_torsion, blade_axial, inboard_feathering, fold_hinge, outboard_feathering,
  count
};

struct FoldingMode {
  double frequency = 0;  ///< [rad/s]
  std::string name;      ///< dominant strain-energy group ("wing beam", "blade chord", "fold hinge", ...)
  std::array<double, static_cast<int>(FoldingEnergyGroup::count)> energy_share{};
  std::vector<double> blade_energy_share;  ///< share of the strain energy in each blade (incl. its joint)
  Eigen::VectorXd shape;  ///< on the retained coordinates, unit modal mass
};
struct FoldingModes {
  double fold_angle = 0;
  int retained_count = 0;
  int full_count = 0;
  std::vector<FoldingMode> modes;
};

/// One root at one reduced frequency (k-method) or airspeed (p-k).
struct FlutterPoint {
  double k = 0.0;          ///< reduced frequency omega b_r / V
  double velocity = 0.0;   ///< V [m/s] (eq. 192 for the k-method)
  double damping = 0.0;    ///< g: required structural damping (k-method, eq. 191) or 2 Re(p)/Im(p) (p-k)
  double frequency = 0.0;  ///< omega [rad/s] (eq. 190 for the k-method)
  /// k-method: lambda = (1 + i g) / omega^2 [s^2] (eq. 188); p-k: p [1/s].
  std::complex<double> eigenvalue;
  bool valid = true;  ///< false: rigid-body (infinite lambda) or non-oscillatory root, no V-g point
};

/// One root followed continuously through the sweep (eigenvector correlation).
struct TrackedMode {
  std::string name;  ///< dominant content at the first valid point of the sweep
  std::vector<FlutterPoint> points;
};

/// Where a tracked mode's damping crosses the threshold (g = 0 unless told otherwise).
struct FlutterCrossing {
  int mode = 0;
  std::string name;
  double velocity = 0.0;
  double frequency = 0.0;  ///< rad/s
  double k = 0.0;
  bool onset = true;  ///< true: unstable above this speed (damping rises through the threshold with V)
};

struct FlutterResult {
  std::string method;  ///< "k" or "pk"
  double density = 0.0;
  double damping_threshold = 0.0;
  std::vector<TrackedMode> modes;
  std::vector<FlutterCrossing> crossings;  ///< all crossings, ascending speed
  /// Index into crossings of the lowest-speed onset (the flutter point), or -1 when none.
  int flutter = -1;
  Summary summary;  ///< counters.iterations: eigen-solutions performed
};

struct DivergenceResult {
  bool found = false;
  double dynamic_pressure = 0.0;  ///< q_D = rho V_D^2 / 2 [Pa], smallest positive real eigenvalue
  double velocity = 0.0;          ///< V_D = sqrt(2 q_D / rho) when a density was given, else 0
  Eigen::VectorXd shape;          ///< divergence shape in the model's coordinates (largest entry +1)
  std::vector<double> dynamic_pressures;  ///< every positive real eigenvalue q, ascending
  Summary summary;
};

/// Results at one fold angle.
struct FoldingFlutterPoint {
  double fold_angle = 0;
  FoldingModes in_vacuo;
  std::vector<FoldingStrip> strips;     ///< the strips of the structure at this fold (for mode shapes)
  std::vector<std::string> mode_names;  ///< in-vacuo mode names used to name flutter roots
  FlutterResult k;                      ///< empty when not requested
  FlutterResult pk;
  DivergenceResult divergence;
  double reference_semichord = 0;
  int coordinates = 0;                  ///< size of the flutter problem solved
};

struct FoldingFlutterResult {
  /// The first k-method, p-k or divergence solve that was not ok sets status and message; counters:
  /// eigen-solutions (iterations) and fold angles (points).
  Summary summary;
  std::vector<FoldingFlutterPoint> points;
  std::vector<std::string> notes;  ///< aircraft data the analysis does not use, and why (delta-3)
};

}  // namespace ff::analysis
