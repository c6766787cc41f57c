// Immutable structural model of the wing-pylon-hub system of Figure 13 (report section II.A.3): an elastic
// wing on its elastic axis, a rigid pylon on pitch and yaw springs at the tip, the hub and rotor lumped.
//
// Axes: the report's fixed X_F Y_F Z_F (section II.A.1): X_F forward, Y_F outboard (the right wing),
// Z_F down. The elastic axis starts at the origin (wing root, or the aircraft centreline for free-free
// models) and runs outboard with sweep (positive aft) and dihedral (positive tip up).
// Pylon axes XYZ at the conversion axis-shaft intersection CA (report section II.A.1): in airplane mode
// (theta_pc = 0) Z is forward along the shaft, X up, Y outboard; theta_pc rotates them about Y_F, and
// theta_pc = 90 deg gives helicopter mode (Z up, X aft).
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ff::airframe {

/// Wing section properties at one station of the elastic axis (SI).
struct WingSection {
  double ei_beam = 0;            ///< EI for bending out of the wing plane (beamwise) [N m^2]
  double ei_chord = 0;           ///< EI for bending in the wing plane (chordwise) [N m^2]
  double gj = 0;                 ///< [N m^2]
  double ea = 0;                 ///< axial stiffness [N]; 0 in the table means "effectively rigid" (see model)
  double mass_per_length = 0;    ///< [kg/m]
  double cg_offset = 0;          ///< chordwise cg ahead of the elastic axis [m] (y_wi of eq. 95)
  double torsional_inertia = 0;  ///< mass moment per length about the elastic axis [kg m] (I_wi per length)
  // The same section's aerodynamic geometry; not used by the modes (wing-rotor interference, eq. 132).
  double chord = 0;            ///< [m]
  double elastic_axis = 0;     ///< elastic axis aft of the leading edge, fraction of chord
  double thickness_ratio = 0;  ///< t/c
};

/// Spanwise table: `span` is the distance along the elastic axis from its origin, strictly increasing,
/// from 0 to at least the wing length; properties vary linearly between stations.
struct WingTable {
  std::vector<double> span;
  std::vector<WingSection> sections;
};

/// A concentrated wing mass (engine, tank, ballast) on the elastic axis station `span`.
struct WingLumpedMass {
  std::string name;
  double span = 0;               ///< [m] along the elastic axis
  double mass = 0;               ///< [kg]
  double cg_offset = 0;          ///< chordwise, ahead of the elastic axis [m]
  double torsional_inertia = 0;  ///< about its own cg, axis parallel to the elastic axis [kg m^2]
};

enum class RootCondition {
  cantilever,               ///< all six DOFs fixed at the root
  free_free_symmetric,      ///< centreline node: Y, roll and yaw fixed; fuselage mass and inertia there
  free_free_antisymmetric,  ///< centreline node: X, Z and pitch fixed; fuselage mass and inertia there
};

/// Rigid fuselage lumped at the centreline node (free-free models). Whole-aircraft values; the semispan
/// model carries half of each.
struct Fuselage {
  double mass = 0;           ///< [kg]
  double roll_inertia = 0;   ///< about X_F through its cg [kg m^2]
  double pitch_inertia = 0;  ///< about Y_F
  double yaw_inertia = 0;    ///< about Z_F
  double cg_x = 0;           ///< cg position from the centreline node, X_F [m]
  double cg_z = 0;           ///< cg position from the centreline node, Z_F [m]
};

/// Fuselage section at one fuselage station (whole-aircraft values; the semispan model carries half).
struct FuselageSection {
  double ei_vertical = 0;       ///< EI for bending in the X_F-Z_F plane [N m^2]
  double ei_lateral = 0;        ///< EI for bending in the X_F-Y_F plane [N m^2]
  double gj = 0;                ///< [N m^2]; 0: torsionally rigid
  double mass_per_length = 0;   ///< [kg/m]
  double roll_inertia = 0;      ///< mass moment per length about the fuselage axis [kg m]
};

/// Elastic fuselage of a free-free model (report IV.A.3.a: beam elements, empennage lumped rigid): a beam on
/// the X_F axis through the centreline node. Stations are fuselage stations (aft positive, any origin); the
/// wing's elastic-axis origin is at `wing_station`. Replaces the rigid Fuselage when `stations` is not empty.
struct ElasticFuselage {
  std::vector<double> stations;  ///< strictly increasing, nose to tail [m]
  std::vector<FuselageSection> sections;  ///< linear between stations
  double wing_station = 0;       ///< [m], within the stations
  double empennage_station = 0;  ///< [m], within the stations
  double empennage_mass = 0;     ///< [kg]
  double empennage_roll_inertia = 0, empennage_pitch_inertia = 0, empennage_yaw_inertia = 0;  ///< about its cg
  double crew_station = 0;       ///< response point [m]
  double cg_station = 0;         ///< response point [m]
  /// Horizontal tail at the empennage station (whole aircraft; the semispan model carries half its area): planform
  /// area [m^2], lift slope [1/rad] and downwash gradient d eps / d alpha. Not used by the modes: the feather-stop's
  /// tail airload on the modes' empennage data. Area 0: no tail.
  double tail_area = 0, tail_lift_slope = 0, tail_downwash_gradient = 0;
  [[nodiscard]] bool present() const { return !stations.empty(); }
};

inline constexpr double kRigid = std::numeric_limits<double>::infinity();
inline constexpr double kMaxPylonIncidence = 3.14159265358979323846 / 6.0;  ///< |i_p| <= 30 deg

/// Pylon to wing-tip attachment: pitch about the conversion axis (Y_F) and yaw about the pylon X axis
/// (the axis e_2 of eq. 90, normal to shaft and conversion axis). kRigid locks the freedom.
struct PylonAttachment {
  double pitch_spring = kRigid;  ///< [N m/rad]
  double yaw_spring = kRigid;    ///< [N m/rad]
};

/// Rigid pylon (everything outboard of the wing tip except the hub and rotor of Hub/Rotor).
struct Pylon {
  double mass = 0;           ///< m_p [kg]
  double x_p = 0;            ///< X_p: cg from CA along pylon X [m]
  double y_p = 0;            ///< Y_p: along pylon Y (outboard) [m]
  double z_p = 0;            ///< Z_p: along the shaft, toward the hub [m]
  double pitch_inertia = 0;  ///< I_p about the cg, pitch axis (pylon Y) [kg m^2]
  double yaw_inertia = 0;    ///< about the cg, yaw axis (pylon X) [kg m^2]
  double roll_inertia = 0;   ///< about the cg, shaft axis (pylon Z) [kg m^2]; not in eq. 95
  double ca_x = 0;           ///< CA position from the wing-tip elastic axis, X_F [m] (forward)
  double ca_y = 0;           ///< Y_F [m]
  double ca_z = 0;           ///< Z_F [m] (down)
  /// i_p: pylon incidence, the shaft's angle to X_F at theta_pc = 0, nose up positive [rad]; the pylon
  /// axes stand at theta_pc + i_p about the conversion axis (Y_F).
  double incidence = 0;
  /// The pylon axes' (and shaft's) angle about Y_F at conversion angle theta_pc: theta_pc + i_p.
  [[nodiscard]] double axes_angle(double theta_pc) const { return theta_pc + incidence; }
};

struct Hub {
  double mass = 0;         ///< m_H without the rotor [kg]
  double mast_length = 0;  ///< z_H, CA to hub along the shaft [m]
};

enum class Gimbal {
  locked,  ///< rotor rigid with the shaft: its mass and diametral (flapping) inertia move with the pylon
  free,    ///< gimballed rotor free to tilt: only its mass moves with the hub
};

/// Rotor lumped at the hub (non-rotating airframe modes; the rotor's spin about the shaft is not an
/// airframe degree of freedom, so its polar inertia is not included).
struct Rotor {
  double mass = 0;                ///< [kg]
  double diametral_inertia = 0;   ///< about a diameter through the hub [kg m^2]
  Gimbal gimbal = Gimbal::locked;
};

/// The wing-pylon-hub model.
struct AirframeModel {
  std::string name;
  double wing_length = 0;  ///< elastic-axis length from the origin to the tip [m]
  double sweep = 0;        ///< elastic-axis sweep, positive aft [rad]
  double dihedral = 0;     ///< positive tip up [rad]
  WingTable wing;
  std::vector<WingLumpedMass> lumped_masses;
  RootCondition root = RootCondition::cantilever;
  Fuselage fuselage;
  ElasticFuselage elastic_fuselage;  ///< free-free models only; when present, `fuselage` must be all zero
  Pylon pylon;
  PylonAttachment attachment;
  Hub hub;
  Rotor rotor;
  /// Wing strip stations for the eq. 92 mode data [m along the elastic axis]; empty: the FE nodes.
  std::vector<double> strip_span;
  /// The feather-stop wing strips' aerodynamic centre ahead of the elastic axis, one value for every strip
  /// (eqs. 96-107) [m]; none: the case's wing_strips.ac_offset (default 0). Not used by the modes.
  std::optional<double> strip_ac_offset;
  /// Their lift slope [1/rad] (the strips are on when given) and profile drag b1, b2, b3 (eqs. 96-107); none:
  /// the case's wing_strips. Not used by the modes.
  std::optional<double> strip_lift_slope;
  std::optional<std::array<double, 3>> strip_drag;
};

/// Throws std::invalid_argument naming the offending quantity when the model is not physical.
void validate(const AirframeModel& model);

}  // namespace ff::airframe
