// What the feather-stop model is assembled from (assembly::featherstop_model): the parts given as they are
// and the requests for what is derived (strips, modal bases, eq. 134 collective, mode data at points).
#pragma once

// Plain data in SI. A case file is read into it (src/io/featherstop_input.cpp), and
// assembly::featherstop_inputs() makes it from an Aircraft and a FeatherStopAssembly; both then call the
// same assembly::featherstop_model. Each `at` is where a request was given (file, line, key path) so that an
// assembly problem is reported there; left empty (C++), the assembly names the member path instead.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "aero/wing_strip.hpp"
#include "airframe/airframe_model.hpp"
#include "airframe/airframe_modes.hpp"
#include "core/diagnostics.hpp"
#include "data/featherstop_model.hpp"
#include "model/aircraft.hpp"
#include "rotor/rotor_model.hpp"

namespace ff::assembly {

/// Where the airframe model holds the blades that the simulation carries as its own mass points.
enum class BladeMassPolicy {
  rotor,  ///< in the lumped rotor group: the blades leave, the rest of the group stays at the hub
  pylon,  ///< inside the pylon as a point mass at the hub: taken out keeping the rest's cg and inertia
  none,   ///< the airframe model holds no blade mass
};

enum class BladeSolver { myklestad, finite_element };

/// The blade modal basis of the feather-stop model (blade_modal_basis).
struct BladeBasisOptions {
  double rotor_speed = 0;  ///< reference rotor speed of the modes [rad/s]
  double collective = 0;   ///< root collective of the modes [rad]
  int collective_modes = 2;
  int cyclic_modes = 2;
  BladeSolver solver = BladeSolver::myklestad;
  int segments = 40;
  /// Table I row for the root conditions: the rotor's own type when empty (a locked gimbal clamps the
  /// cyclic flap: `hingeless`).
  std::optional<rotor::RotorType> root_conditions_of;
  double damping_ratio = 0;  ///< tau of eq. 48, every mode
  /// The simulation flaps on a gimbal: the pinned cyclic set's first (rigid flap) mode is the gimbal's
  /// tip-path-plane tilt and is left out (set by the assembly from the flapping model).
  bool gimbal = false;
};

/// Wing strips (eqs. 96-107) on the strips of the wing-pylon modes: one section, its chord linear from
/// `section.chord` at the root to `tip_chord` at the outer edge of the last strip. A chord not given is the
/// airframe wing's (its chord column at the root and at the tip: the planform typed once); a lift slope, drag or
/// aerodynamic-centre offset not given is the airframe wing's `strip_lift_slope`, `strip_drag`, `strip_ac_offset`
/// when it has one. Without a request, the strips are made when the airframe wing has a `strip_lift_slope`.
struct WingStripSections {
  aero::WingStripSection section;  ///< its length: each strip's own
  double tip_chord = 0;
  bool chord_given = true, tip_chord_given = true, ac_offset_given = true, lift_slope_given = true, drag_given = true;
  InputIssue at;
};

/// A response point whose mode data the assembly computes (pylon, wing, the crew station or cg of an elastic
/// fuselage in the computed airframe modes) or that are given (table).
struct ResponsePointRequest {
  std::string name;
  enum class On { pylon, wing, table, crew_station, fuselage_cg } on = On::pylon;
  std::array<double, 3> offset{};  ///< pylon: from CA, fixed axes X_F Y_F Z_F [m]
  double span = 0;                 ///< wing: along the elastic axis, interpolated between strips [m]
  std::vector<double> phi_x, phi_y, phi_z;  ///< table: one value per wing-pylon mode [m]
  InputIssue span_at, phi_x_at, phi_y_at, phi_z_at, on_at;
};

struct FeatherStopInputs {
  std::string file;        ///< the case file, for problems of the assembled model; empty from C++
  double length_unit = 1;  ///< metres per length unit of the messages (the case's units)

  /// The model's parts given as they are: title, flight, rotor size (blade count, radius, precone, mast),
  /// flapping, gimbal, stops, speed and drive, controls (a windmilling value left 0), airfoils, pitch damping,
  /// inflow, blade-mode coupling and tabulated blade modes, tabulated wing-pylon modes and their gravity
  /// forces, conversion angle, interference, excitation (the vane without its mode data). The assembly adds
  /// what the requests below derive.
  featherstop::FeatherStopModel given;
  /// Flight at this altitude [m]: density and, unless speed_of_sound_given, the speed of sound from the
  /// standard atmosphere (model::standard_atmosphere) instead of given.flight's.
  std::optional<double> altitude;
  bool speed_of_sound_given = false;

  /// The blade's airfoils by radius, resolved into given.rotor.airfoils by assembly::rotor_airfoils (a case
  /// file's `airfoils:` list, the aircraft's rotor.airfoils); empty: given.rotor.airfoils as it is.
  /// `airfoils_at`: where each was typed (empty from C++).
  std::vector<model::AirfoilAssignment> airfoils;
  std::vector<InputIssue> airfoils_at;

  /// The blade hardware (strips and computed modes); none: the stations and modes are as given.
  std::optional<rotor::RotorModel> rotor;
  int strip_count = 0;              ///< equal blade strips from the root radius to the tip, or
  std::vector<double> strip_radii;  ///< strips centred on these radii [m] (non-empty: used)
  double ac_offset = 0;             ///< aerodynamic centre ahead of the feathering axis [m]
  InputIssue strips_at;

  struct ComputedBladeModes {
    BladeBasisOptions options;
    InputIssue at;
  };
  std::optional<ComputedBladeModes> blade_modes;  ///< Table I root conditions per set, at the strips

  /// The eq. 134 windmilling collective at this rotor speed, put into the collective schedule's values at
  /// these indices.
  std::vector<std::size_t> windmilling_values;
  double windmilling_rotor_speed = 0;  ///< [rad/s]

  /// Wing-pylon modes computed from an airframe with the blades taken out (eq. 94 gravity from its masses).
  struct ComputedWingModes {
    airframe::AirframeModel airframe;
    BladeMassPolicy blades_in = BladeMassPolicy::rotor;
    airframe::AirframeOptions options;  ///< mode and element counts (conversion angle: the given one)
    InputIssue blades_in_at, source_at, rigid_body_at;
  };
  std::optional<ComputedWingModes> computed_wing_modes;
  /// The pylon-only shortcut (airframe::pylon_only_modes); its mast length and conversion angle as given.
  std::optional<airframe::PylonOnlyInput> pylon_only;
  InputIssue pylon_only_at;
  /// Strips of tabulated modes (their strip data are at these stations), when no modes are computed.
  std::vector<double> strip_span, strip_length, strip_mass;

  std::optional<WingStripSections> wing_strips;
  std::vector<double> damping_ratio{0.0};  ///< of the wing-pylon modes: one value or one per mode
  InputIssue damping_ratio_at;
  bool conversion_axis_point = false;      ///< the conversion axis as the first response point
  std::vector<ResponsePointRequest> response_points;
  std::optional<std::array<double, 3>> vane_offset;  ///< the pylon vane's point from CA [m] (eqs. 150-152)
  InputIssue vane_at;

  /// The interference geometry (eq. 132) from this airframe's wing (wing_interference): chord, t/c, L, Y_CA
  /// and sweep, each unless its `*_given` keeps given.interference's value (enabled and alpha_w as given).
  struct WingInterference {
    airframe::AirframeModel airframe;
    bool chord_given = false, thickness_ratio_given = false, le_to_conversion_axis_given = false, sweep_given = false;
    InputIssue at;
    bool span_offset_given = false;
  };
  std::optional<WingInterference> interference_from_wing;
};

}  // namespace ff::assembly
