// The aircraft as plain data (SI): rotor and hub, wing, pylon, fuselage, drive train. No algorithms
// beyond validate(); the assembly layer derives what each analysis needs from it.
//
// ONE frame and ONE sign convention, for every field below and every analysis fed from it:
//   Airframe axes X_F Y_F Z_F (report II.A.1): X_F forward, Y_F outboard along the right wing, Z_F down.
//   The wing elastic axis starts at the origin (wing root, or the aircraft centreline for free-free
//   models). Sweep is positive AFT (a forward-swept wing has a negative sweep), dihedral positive tip UP.
//   Pylon axes X Y Z at the conversion axis - shaft intersection CA: Z along the shaft toward the hub,
//   X up and Y outboard in airplane mode; the conversion angle rotates them about Y_F.
//   Blade axes (rotating, report x y z with precone): r along the feathering axis from the shaft;
//   flap positive in the thrust direction; in-plane deflection positive in the direction of rotation
//   (LEAD); pitch positive nose up; chordwise offsets positive toward the leading edge (ahead).
//   Delta-3 follows eq. 70: theta = theta_c + ... - tan(delta3) (beta - a_0); the report's D270A value -25 deg
//   is positive pitch-flap coupling.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/spanwise_table.hpp"

namespace ff::model {

inline constexpr double kRigid = std::numeric_limits<double>::infinity();

/// Hub type (report Table I): picks the blade root conditions of each mode set.
enum class RotorType { articulated, offset_hinge, gimballed, hingeless, folding };

/// Flapping stops of a gimbal (eqs. 139-141): a spring of `stiffness` beyond [lower, upper].
struct FlappingStops {
  double lower = 0;      ///< [rad]
  double upper = 0;      ///< [rad], > lower
  double stiffness = 0;  ///< [N m/rad]
};

/// Hub and mast (report Figures 13 and 28).
struct Hub {
  double mast_length = 0;          ///< z_H: conversion axis to the hub (rotor flap axis) along the shaft [m]
  double fold_hinge_radius = 0;    ///< blade fold hinge radius from the shaft [m]
  double delta3 = 0;               ///< pitch-flap coupling angle [rad] (eq. 70)
  double hub_restraint = 0;        ///< gimbal hub spring K_hub [N m/rad] (K_a = K_b, eqs. 135-136)
  double flap_hinge_spring = 0;    ///< articulated / offset hinge [N m/rad]
  double lag_hinge_spring = 0;     ///< [N m/rad]
  double pitch_control_stiffness = kRigid;  ///< K_theta per blade = inboard feathering spring [N m/rad]
  double fold_spring = kRigid;                  ///< fold hinge spring [N m/rad]
  double outboard_feathering_spring = kRigid;   ///< feathering spring outboard of the fold hinge [N m/rad]
  double mass = 0;                 ///< hub without the blades [kg]
  double polar_inertia = 0;        ///< hub alone [kg m^2]
  double diametral_inertia = 0;    ///< hub alone [kg m^2]
  bool rigid_hub_elements = true;  ///< folding structure: shaft-to-fold-hinge elements rigid
  double hub_element_ei = 0, hub_element_gj = 0, hub_element_ea = 0;  ///< when not rigid [N m^2, N]
  double mast_ei = 0, mast_gj = 0, mast_ea = 0;  ///< folding structure's mast beam (0 ea: inextensible default)
  std::optional<FlappingStops> flapping_stops;  ///< gimbal stops (feather-stop model); none: no stops
};

/// One airfoil table over a radius range of the blade.
struct AirfoilAssignment {
  std::string table;      ///< a bundled table name (e.g. report_fig11) or a file path
  double from_radius = 0; ///< [m]
  double to_radius = 0;   ///< [m]
  std::string name;       ///< the section's name (e.g. root); empty: the table's
};

/// The rotor: hub, blades (one spanwise table), airfoils, the rotor group lumped for airframe modes.
struct Rotor {
  RotorType type = RotorType::gimballed;
  int blade_count = 3;
  double radius = 0;          ///< R [m]
  double root_radius = 0;     ///< elastic blade root: hinge offset or hub radius [m]
  double precone = 0;         ///< a_0 [rad]
  Hub hub;
  /// Blade properties by radius [m]: columns mass_per_length, ei_flap, ei_lag, gj, torsional_inertia
  /// (about the feathering axis), cg_offset, twist, chord, elastic_axis (see model::column).
  SpanwiseTable blade;
  std::vector<AirfoilAssignment> airfoils;
  /// A bundled airfoil table over the report's four thickness ranges (aero::report_thickness_layout), used
  /// when `airfoils` is empty; "": no blade airloads.
  std::string airfoil = "report_fig11";
  /// Blade strips' aerodynamic centre ahead of the feathering axis, every strip (eqs. 63-79) [m].
  double ac_offset = 0;
  /// Rotor group (blades + hub) lumped at the hub for the non-rotating airframe modes [kg, kg m^2].
  double group_mass = 0;
  double group_diametral_inertia = 0;
  bool gimbal_locked = true;  ///< airframe modes: rotor rigid with the shaft (true) or free to tilt
  double lift_curve_slope = 5.7;  ///< blade section lift slope: folding aerodynamics, Lock number [1/rad]
  double design_gross_weight = 0; ///< aircraft design gross weight for the disc loading [N]; 0: not given
  int rotor_count = 2;            ///< rotors sharing design_gross_weight
};

/// A concentrated wing mass on the elastic axis.
struct LumpedMass {
  std::string name;
  double span = 0;               ///< [m] along the elastic axis
  double mass = 0;               ///< [kg]
  double cg_offset = 0;          ///< chordwise, ahead of the elastic axis [m]
  double torsional_inertia = 0;  ///< about its own cg, axis parallel to the elastic axis [kg m^2]
};

enum class RootCondition { cantilever, free_free_symmetric, free_free_antisymmetric };

/// The wing: planform and elastic axis, one spanwise table, lumped masses, root condition.
struct Wing {
  double length = 0;    ///< elastic axis, origin to tip [m]
  double sweep = 0;     ///< positive aft [rad]
  double dihedral = 0;  ///< positive tip up [rad]
  RootCondition root = RootCondition::cantilever;
  /// Columns by span [m]: ei_beam, ei_chord, gj, ea (optional), mass_per_length, cg_offset,
  /// torsional_inertia (about the elastic axis), chord, elastic_axis, thickness_ratio. The tip section's
  /// chord, elastic axis and t/c are the wing-rotor interference geometry (eq. 132).
  SpanwiseTable sections;
  std::vector<LumpedMass> lumped_masses;
  std::vector<double> strip_stations;  ///< eq. 92 strip stations [m]; empty: the FE nodes
  /// Feather-stop wing strips' aerodynamic centre ahead of the elastic axis (eqs. 96-107) [m]; none: 0 or the
  /// case's. The folding structure's strips take theirs from the elastic_axis column instead.
  std::optional<double> strip_ac_offset;
  /// Feather-stop wing strips' lift slope [1/rad] and profile drag c_d = b1 + b2 alpha + b3 alpha^2 (eqs.
  /// 96-107); the strips are on when the lift slope is given (or a case types them). Not the folding
  /// structure's `lift_curve_slope` below.
  std::optional<double> strip_lift_slope;
  std::optional<std::array<double, 3>> strip_drag;
  double lift_curve_slope = 2.0 * 3.14159265358979323846;  ///< [1/rad]
};

/// A pylon aerodynamic strip (folding structure, report II.B.1.b).
struct PylonStrip {
  std::string name;
  bool vertical = true;     ///< normal along z (lift up/down); false: lateral
  double ahead_of_ca = 0;   ///< [m] along the shaft
  double semichord = 0, width = 0, a = 0;
  double lift_curve_slope = 2.0 * 3.14159265358979323846;
};

/// Pylon vane (eqs. 151-152).
struct Vane {
  double area = 0;  ///< 0: no vane [m^2]
  double lift_slope = 2.0 * 3.14159265358979323846;
  double offset[3] = {0, 0, 0};  ///< from CA in X_F Y_F Z_F [m]
};

/// Rigid pylon on the wing tip.
struct Pylon {
  double mass = 0;           ///< m_p [kg]
  double x_p = 0, y_p = 0, z_p = 0;  ///< cg from CA in pylon axes (z_p toward the hub) [m]
  double pitch_inertia = 0, yaw_inertia = 0, roll_inertia = 0;  ///< about the cg [kg m^2]
  double ca_x = 0, ca_y = 0, ca_z = 0;  ///< CA from the wing-tip elastic axis, X_F Y_F Z_F [m]
  double incidence = 0;    ///< i_p: shaft angle to X_F at zero conversion angle, nose up [rad] (airframe modes, feather-stop)
  double mast_offset = 0;  ///< spanwise, conversion axis to the shaft centreline [m] (folding element 8)
  double pitch_spring = kRigid;  ///< attachment about the conversion axis [N m/rad]
  double yaw_spring = kRigid;    ///< attachment about pylon X [N m/rad]
  std::vector<PylonStrip> strips;
  Vane vane;
};

/// Optional elastic fuselage (free-free models): a beam on the X_F axis through the centreline node,
/// report IV.A.3.a. Stations are fuselage stations [m], aft positive from any origin.
struct ElasticFuselage {
  /// Columns by fuselage station: ei_vertical, ei_lateral, mass_per_length, gj (optional, absent:
  /// torsionally rigid), roll_inertia (optional, per length about the fuselage axis [kg m]). Whole aircraft.
  SpanwiseTable sections;
  double wing_station = 0;       ///< the wing elastic-axis origin (centreline node) [m]
  double empennage_station = 0;  ///< empennage lumped rigid mass [m]
  double empennage_mass = 0;
  double empennage_roll_inertia = 0, empennage_pitch_inertia = 0, empennage_yaw_inertia = 0;  ///< about its cg
  double crew_station = 0, cg_station = 0;  ///< response points [m]
  /// Horizontal tail at the empennage station: area [m^2], lift slope [1/rad], downwash gradient d eps / d alpha
  /// (the feather-stop's tail airload; area 0: none).
  double tail_area = 0, tail_lift_slope = 0, tail_downwash_gradient = 0;
  [[nodiscard]] bool present() const { return sections.size() > 0; }
};

/// Fuselage of free-free models; whole-aircraft values. Rigid (lumped at the centreline node) unless
/// `elastic` is present, in which case the rigid values are all zero.
struct Fuselage {
  double mass = 0;
  double roll_inertia = 0, pitch_inertia = 0, yaw_inertia = 0;  ///< about its cg [kg m^2]
  double cg_x = 0, cg_z = 0;  ///< from the centreline node [m]
  ElasticFuselage elastic;
};

/// Drive train hardware (the operating schedule is part of each analysis case).
struct DriveTrain {
  double shaft_inertia = 0;      ///< hub, shaft, gearbox share about the shaft [kg m^2]
  double max_engine_torque = 1e300;
  double brake_torque = 0;
};

/// One configuration.
struct Aircraft {
  std::string name;
  Rotor rotor;
  Wing wing;
  Pylon pylon;
  Fuselage fuselage;
  DriveTrain drive;
};

}  // namespace ff::model
