// Airframe (wing-pylon-hub) normal modes: finite-element beam vibration analysis (report IV.A.3.a),
// the mode data of eq. 92 at the conversion axis and the wing strips, and the generalized mass of eq. 95.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "airframe/airframe_model.hpp"
#include "structure/beam_element.hpp"

namespace ff::airframe {

struct AirframeOptions {
  int mode_count = 6;         ///< elastic modes wanted, lowest first
  int element_count = 20;     ///< wing beam elements (nodes are added at lumped-mass stations)
  int fuselage_element_count = 20;  ///< elastic fuselage beam elements (nodes added at its special stations)
  structure::MassModel mass_model = structure::MassModel::lumped;  ///< lumped: the report's strip model
  std::vector<double> conversion_angles{0.0};  ///< theta_pc values [rad] (0 = airplane mode)
  /// Free-free symmetric models: the zero-frequency rigid-body plunge (uniform translation along Z_F, unit
  /// amplitude: generalized mass = the model's mass) and pitch (rotation about Y_F through the model's cg,
  /// normalised as the elastic modes to a largest translation of 1: generalized mass = its pitch inertia about the
  /// cg times the rotation squared) kept, ahead of the elastic modes, instead of removed; both M-orthogonal to the elastic modes and to each other (and to the surge, which is not kept).
  bool rigid_plunge = false, rigid_pitch = false;
};

/// Eq. 92 mode data at the conversion axis-shaft intersection CA (fixed axes X_F Y_F Z_F).
struct ConversionAxisModeData {
  double phi_x = 0;      ///< phi_XA [m per unit q]
  double phi_y = 0;      ///< phi_YA
  double phi_z = 0;      ///< phi_ZA (down)
  double phi_psi = 0;    ///< phi_psiA, pylon yaw about e_2 [rad]
  double phi_theta = 0;  ///< phi_thetaA, pylon pitch theta_pp about Y_F [rad] (nose up)
};

/// Eq. 92 mode data at the wing strips: strip axes are chordwise forward (x), wing normal down (z) and
/// the elastic axis outboard (theta, nose up); they are X_F, Z_F, Y_F for an unswept wing without dihedral.
struct StripModeData {
  std::vector<double> phi_x;
  std::vector<double> phi_z;
  std::vector<double> phi_theta;
};

/// Masses entering eq. 95 (strip lumps and the pylon, hub and rotor of the model).
struct Eq95Masses {
  std::vector<double> strip_mass;       ///< m_wi [kg]
  std::vector<double> strip_cg_offset;  ///< y_wi, ahead of the elastic axis [m]
  std::vector<double> strip_inertia;    ///< I_wi about the elastic axis [kg m^2]
  double pylon_mass = 0, x_p = 0, y_p = 0, z_p = 0;
  double pitch_inertia = 0;  ///< I_p (pitch), plus the rotor diametral inertia when the gimbal is locked
  double yaw_inertia = 0;    ///< the report's I_p again (it uses one value), plus the rotor's when locked
  double hub_mass = 0;       ///< m_H, with the rotor mass
  double mast_length = 0;    ///< z_H
  double conversion_angle = 0;
};

/// Eq. 95: generalized mass from the mode data. The three pylon terms in Y_p * phi_psi are taken with the
/// signs that follow from the position vector of eq. 90 (the printed eq. 95 has them reversed; see docs).
[[nodiscard]] double generalized_mass_eq95(const ConversionAxisModeData& ca, const StripModeData& strips,
                                           const Eq95Masses& masses);

struct AirframeMode {
  double frequency = 0;               ///< omega [rad/s]
  double generalized_mass = 0;        ///< FE modal mass q' M q of the normalised shape [kg]
  double generalized_mass_eq95 = 0;   ///< eq. 95 from the mode data
  ConversionAxisModeData ca;
  StripModeData strips;
  std::string name;                   ///< e.g. "wing 1st beam", "pylon pitch"
  /// Strain-energy shares: wing beam, wing chord, wing torsion, wing axial, pylon pitch, pylon yaw springs.
  std::array<double, 6> strain_energy_share{};
  /// Elastic fuselage only (else 0): strain-energy shares of its vertical and lateral bending and torsion
  /// (the seven or nine shares sum to 1), and the mode's translations (X_F Y_F Z_F) at the crew station and cg.
  std::array<double, 3> fuselage_strain_energy_share{};
  std::array<double, 3> crew_station{}, cg_station{};
  /// Elastic fuselage only: translation (X_F Y_F Z_F) and rotation about Y_F (nose up) at the empennage station.
  std::array<double, 3> empennage{};
  double empennage_pitch = 0;
  bool rigid_body = false;            ///< a kept rigid-body mode (frequency 0, no strain energy)
};

/// Modes at one conversion angle.
struct AirframeModes {
  double conversion_angle = 0;        ///< theta_pc [rad]
  std::vector<double> strip_span;     ///< strip stations [m along the elastic axis]
  Eq95Masses eq95;
  int rigid_body_modes_removed = 0;   ///< 3 for free-free (less the kept ones), 0 for cantilever
  int rigid_body_modes_kept = 0;      ///< plunge and pitch when asked for (AirframeOptions), first in `modes`
  double model_mass = 0;              ///< the model's mass (semispan share) [kg], from its mass matrix
  double cg_x = 0, cg_z = 0;          ///< free-free symmetric models: its cg from the centreline node, X_F, Z_F [m]
  int dof_count = 0;                  ///< independent DOFs of the FE model
  bool elastic_fuselage = false;      ///< the model had an elastic fuselage (fuselage shares and points filled)
  std::vector<AirframeMode> modes;
};

/// Normal modes at each conversion angle of the options (Figures 68 and 69 are this sweep).
/// Throws std::invalid_argument for a non-physical model and ff::SolverError for a mechanism, naming it (the lowest
/// failing angle's). The conversion angles run on `jobs` threads; the result is the same for any value.
[[nodiscard]] std::vector<AirframeModes> airframe_modes(const AirframeModel& model, const AirframeOptions& options,
                                                        int jobs = 1);

/// Normal modes at one conversion angle. With a derived-model store installed on this thread
/// (core/derived_store.hpp: a study's cases), modes computed before from equal inputs (modes_key) are reused.
[[nodiscard]] AirframeModes airframe_modes_at(const AirframeModel& model, const AirframeOptions& options,
                                              double conversion_angle);

/// The exact key of every input airframe_modes_at depends on (model, options but their conversion angles, angle).
[[nodiscard]] std::string modes_key(const AirframeModel& model, const AirframeOptions& options, double conversion_angle);

/// Static flexibility check of the wing (pylon excluded): deflection at the wing-tip elastic axis under a
/// unit tip force (beamwise, chordwise) and rotation under a unit tip torque, root cantilevered.
struct WingTipSpringRates {
  double beamwise = 0;   ///< [N/m]
  double chordwise = 0;  ///< [N/m]
  double torsional = 0;  ///< [N m/rad]
};
[[nodiscard]] WingTipSpringRates wing_tip_spring_rates(const AirframeModel& model, int element_count);

/// The report's pylon-only shortcut (section II.A.6.b(2)(b)): pylon pitch and yaw modes without a wing
/// analysis. The reference point is the pylon cg and the mast length the cg-to-hub distance; the wing
/// mode shape is zero, and the pylon angular deflection is (cg-to-hub distance) / (actual mast length).
struct PylonOnlyInput {
  double pitch_frequency = 0;   ///< [rad/s]; 0: no pitch mode
  double yaw_frequency = 0;     ///< [rad/s]; 0: no yaw mode
  double pylon_mass = 0;        ///< [kg]
  double pylon_inertia = 0;     ///< I_p about the pylon cg [kg m^2]
  double hub_mass = 0;          ///< hub plus rotor [kg]
  double cg_to_hub = 0;         ///< distance from the pylon cg to the hub [m] (input as the mast length)
  double mast_length = 0;       ///< actual CA-to-hub distance [m]
  double conversion_angle = 0;  ///< theta_pc [rad]
};
[[nodiscard]] AirframeModes pylon_only_modes(const PylonOnlyInput& input);

}  // namespace ff::airframe
