// The derived structural models of the analyses, built from the one Aircraft: the rotor of the blade-mode
// and fan analyses, the wing-pylon-hub of the airframe modes, the DFAL17 folding structure.
#pragma once

#include "airframe/airframe_model.hpp"
#include "data/folding_model.hpp"
#include "model/aircraft.hpp"
#include "rotor/rotor_model.hpp"

namespace ff::assembly {

[[nodiscard]] rotor::RotorType rotor_type(model::RotorType type);
[[nodiscard]] model::RotorType model_rotor_type(rotor::RotorType type);

/// The blade table of the modal solvers from the aircraft's blade spanwise table (same stations and
/// interpolation, tip at rotor.radius).
[[nodiscard]] structure::BladeSectionTable blade_section_table(const model::Rotor& rotor);
/// The rotor as the blade modal analyses see it (hub springs, root radius, control stiffness).
[[nodiscard]] rotor::RotorModel rotor_model(const model::Aircraft& aircraft);
/// The wing-pylon-hub model of the airframe modes (rotor group lumped at the hub).
[[nodiscard]] airframe::AirframeModel airframe_model(const model::Aircraft& aircraft);

/// Discretisation and aerodynamic choices of the folding structure that are not hardware.
struct FoldingMesh {
  int wing_elements = 5;
  int blade_elastic_elements = 5;
  /// The pylon mass, cg and inertia include the blades (blade weights tests): each modelled blade's mass is
  /// removed from the pylon at the hub centre.
  bool pylon_includes_blade_weights = false;
  bool with_blades = true;  ///< false: the blades are left out (count 0)
};
/// The DFAL17 folding structure (analysis::FoldingModel): wing from the root clamp, pylon, mast, hub and
/// blades from the fold hinge. Its own frame (x span, y aft) is derived inside the folding model from these
/// sweep-positive-aft values.
[[nodiscard]] analysis::FoldingModel folding_model(const model::Aircraft& aircraft, const FoldingMesh& mesh);

/// Round trips from the analyses' own models, so readers of the older per-analysis sections can fill one
/// Aircraft (fields a model does not carry keep the aircraft's values).
void fill_from(model::Aircraft& aircraft, const rotor::RotorModel& rotor);
void fill_from(model::Aircraft& aircraft, const airframe::AirframeModel& airframe);

/// Eq. 134 windmilling collective of the rotor at an airspeed, rotor speed and conversion angle (twist at
/// 0.73 R from the blade table) [rad].
[[nodiscard]] double windmilling_collective(const rotor::RotorModel& rotor, double radius, double airspeed,
                                            double rotor_speed, double conversion_angle);

}  // namespace ff::assembly
