// The feather-stop model (featherstop::FeatherStopModel) built from one Aircraft, a flight condition and
// the case's discretisation and operating choices, without any case file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "assembly/airframe_basis.hpp"
#include "assembly/blade_basis.hpp"
#include "assembly/cache.hpp"
#include "assembly/featherstop_model.hpp"
#include "model/aircraft.hpp"
#include "model/flight.hpp"

namespace ff::assembly {

/// The wing-pylon modes of the feather-stop model, computed from the aircraft.
struct WingPylonAssembly {
  double conversion_angle = 0;  ///< [rad]
  BladeMassPolicy blades_in = BladeMassPolicy::rotor;
  airframe::AirframeOptions options;  ///< mode_count, element_count (conversion angles: the one above)
  double damping_ratio = 0;     ///< every mode
};

/// What a feather-stop case adds to the aircraft: strips, airfoils, modal bases, operating schedule.
struct FeatherStopAssembly {
  int strip_count = 10;         ///< equal blade strips from the root radius to the tip
  double ac_offset = 0;         ///< aerodynamic centre ahead of the feathering axis [m]
  std::string airfoil = "report_fig11";  ///< bundled table over the report's four thickness ranges; "": no airloads
  featherstop::FlappingModel flapping = featherstop::FlappingModel::rigid_hub;
  std::optional<BladeBasisOptions> blade_modes;     ///< none: rigid blades
  std::optional<WingPylonAssembly> wing_pylon;      ///< none: fixed hub
  featherstop::RotorSpeed speed;                    ///< schedule and mode; the drive's shaft inertia and
                                                    ///< torque limits come from aircraft.drive
  rotor::CollectiveSchedule collective = rotor::CollectiveSchedule::constant(0.0);
  bool interference = false;    ///< wing-rotor interference from the wing tip section (chord, t/c, sweep)
};

/// The model: blade strips and modes from aircraft.rotor, mast length, delta-3 and hub restraint from
/// aircraft.rotor.hub, wing-pylon modes with eq. 94 gravity from the airframe, interference geometry from
/// aircraft.wing (its sweep converted once from positive-aft to eq. 132's positive-forward) and pylon.
/// Throws std::invalid_argument (with the issue) for an aircraft model::validate() rejects, or what the modal
/// analyses throw; the analysis checks the model it is given (featherstop::validate). With a cache, modal
/// bases computed before from the same inputs are reused (a sweep over the flight condition computes the
/// modes once).
/// The steps of featherstop_model that the case-file assembly (featherstop::assemble) runs as well, so both
/// fill these parts of the model with the same code: the blade modes from a blade modal basis (its notes
/// appended to `notes`), the wing-pylon modes with their eq. 94 gravity forces from an airframe modal basis,
/// and the conversion axis as a response point of the modes.
void set_blade_modes(featherstop::BladeModes& modes, const BladeBasis& basis, std::vector<std::string>* notes);
void set_wing_pylon_modes(featherstop::WingPylon& wing_pylon, const AirframeBasis& basis);
[[nodiscard]] featherstop::ResponsePoint conversion_axis_point(const std::vector<airframe::AirframeMode>& modes);

[[nodiscard]] featherstop::FeatherStopModel featherstop_model(const model::Aircraft& aircraft,
                                                              const model::FlightCondition& flight,
                                                              const FeatherStopAssembly& options,
                                                              std::vector<std::string>* notes = nullptr,
                                                              DerivedModelCache* cache = nullptr);

}  // namespace ff::assembly
