// Airframe (wing-pylon) modal basis of the feather-stop model: blade-mass policy, modes at a conversion
// angle, eq. 94 gravity forces, mode shapes at points on the pylon.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "airframe/airframe_model.hpp"
#include "airframe/airframe_modes.hpp"
#include "data/featherstop_inputs.hpp"  // BladeMassPolicy

namespace ff::assembly {

/// What remove_rotor_mass did, or why it could not (problem non-empty; the model is then unchanged).
struct RotorMassRemoval {
  std::string note;
  std::string expected;  ///< non-empty when the removal failed: what a valid model needs
  std::string problem;   ///< what was found
};
/// Removes `blade_mass` [kg] (all blades) from the airframe model per the policy.
[[nodiscard]] RotorMassRemoval remove_rotor_mass(airframe::AirframeModel& model, double blade_mass, BladeMassPolicy policy);

/// Displacement per unit q of a point rigidly attached to the pylon at `offset` from CA (X_F Y_F Z_F):
/// u_CA + theta x offset with theta = phi_theta E2 + phi_psi e_yaw (the pylon's roll about the shaft is
/// not in the eq. 92 data and is left out).
[[nodiscard]] Eigen::Vector3d pylon_point_shape(const airframe::ConversionAxisModeData& ca, double conversion_angle,
                                                const Eigen::Vector3d& offset);

/// Generalized gravity force phi' M e_Z of an airframe mode (eq. 94) from the lumped masses of eq. 95 (wing
/// strips at their cg, pylon at its cg, hub), per unit g along Z_F [N per (m/s^2) = kg per unit q].
[[nodiscard]] double gravity_generalized_force(const airframe::AirframeMode& mode, const airframe::Eq95Masses& masses);

/// The airframe modes as the feather-stop model uses them: modes, strip stations with their widths
/// (midpoints between stations, the root and `wing_length` at the ends; 0: the last station), eq. 95 strip masses and cg offsets,
/// eq. 94 gravity forces.
struct AirframeBasis {
  std::vector<airframe::AirframeMode> modes;
  std::vector<double> strip_span, strip_length, strip_mass, strip_cg_offset;
  std::vector<double> gravity_generalized_force;
};
[[nodiscard]] AirframeBasis airframe_basis(const airframe::AirframeModes& modes, double wing_length);

/// Modes of the airframe with the blades removed per the policy, at one conversion angle.
/// Throws std::invalid_argument with the removal problem, or what the modal analysis throws.
[[nodiscard]] AirframeBasis airframe_modal_basis(airframe::AirframeModel model, double blade_mass, BladeMassPolicy policy,
                                                 const airframe::AirframeOptions& options, double conversion_angle,
                                                 std::vector<std::string>* notes = nullptr);

}  // namespace ff::assembly
