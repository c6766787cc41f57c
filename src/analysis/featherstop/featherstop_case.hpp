// A feather-stop case as read (model parts read directly plus what is to be assembled: strips, modal bases,
// eq. 134 collective, mode data at points) and the step that assembles it into the model.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "aero/wing_strip.hpp"
#include "airframe/airframe_model.hpp"
#include "airframe/airframe_modes.hpp"
#include "analysis/featherstop/featherstop_harmonics.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "assembly/featherstop_model.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"
#include "rotor/rotor_model.hpp"

namespace ff::featherstop {

/// What the case asks to be derived from the hardware it read. Plain data; each `at` is where the request
/// was typed (file, line, key path, what a valid value needs) so an assembly failure is reported there.
struct FeatherStopParts {
  std::string file;
  std::optional<rotor::RotorModel> rotor;  ///< from `rotor:` (none: the case has none)
  int strip_count = 0;                     ///< equal blade strips from the root to the tip, or
  std::vector<double> strip_radii;         ///< strips centred on these radii [m] (non-empty: used)
  double ac_offset = 0;                    ///< aerodynamic centre ahead of the feathering axis [m]
  InputIssue strips_at;

  /// `blade_modes: {source: computed}` (Table I root conditions per set).
  struct BladeModes {
    rotor::RotorType root_conditions_of = rotor::RotorType::gimballed;
    double rotor_speed = 0, collective = 0;  ///< [rad/s], [rad]
    int collective_modes = 2, cyclic_modes = 2, segments = 40;
    bool finite_element = false;  ///< the rotating-beam FE instead of Myklestad
    double damping_ratio = 0;
    InputIssue at;
  };
  std::optional<BladeModes> blade_modes;

  /// The eq. 134 windmilling collective at `rotor_speed`, put in the collective schedule's values at these
  /// indices (the reader left 0 there).
  std::vector<std::size_t> windmilling_values;
  double windmilling_rotor_speed = 0;

  /// Wing-pylon modes computed from `airframe:` with the blades taken out.
  enum class BladesIn { rotor, pylon, none };
  struct ComputedWingModes {
    airframe::AirframeModel airframe;
    BladesIn blades_in = BladesIn::rotor;
    airframe::AirframeOptions options;  ///< conversion angles: the case's one
    InputIssue blades_in_at, source_at;
  };
  std::optional<ComputedWingModes> computed_wing_modes;
  /// The pylon-only shortcut (airframe::pylon_only_modes).
  std::optional<airframe::PylonOnlyInput> pylon_only;
  InputIssue pylon_only_at;
  /// Wing strips as tabulated (source: table), else from the computed basis.
  std::vector<double> strip_span, strip_length, strip_mass;

  /// `wing_strips:` section data (chord linear to tip_chord along the span).
  struct WingStrips {
    aero::WingStripSection section;
    double tip_chord = 0;
  };
  std::optional<WingStrips> wing_strips;
  std::vector<double> damping_ratio{0.0};  ///< one value or one per mode
  InputIssue damping_ratio_at;

  /// A response point, its mode data from the modes once they are known.
  struct ResponsePointRequest {
    std::string name;
    enum class On { pylon, wing, table } on = On::pylon;
    std::array<double, 3> offset{};  ///< pylon: from CA [m]
    double span = 0;                 ///< wing [m]
    std::vector<double> phi_x, phi_y, phi_z;  ///< table
    InputIssue span_at, phi_x_at, phi_y_at, phi_z_at;
  };
  std::vector<ResponsePointRequest> response_points;
  /// Pylon vane at this offset from CA [m] (mode data from the modes).
  std::optional<std::array<double, 3>> vane_offset;
  InputIssue vane_at;
};

/// A feather-stop case: the model (complete once assembled), the run options and what was read, for the summary.
struct FeatherStopCase {
  FeatherStopModel model;
  RunOptions options;                ///< progress left empty
  const UnitSystem* units = nullptr;
  std::string blade_mode_source;     ///< "computed", "table" or "none"
  std::string wing_mode_source;      ///< "computed", "pylon_only", "table" or "none"
  std::vector<std::string> notes;    ///< what the assembly derived (removed rotor mass, eq. 134 collective ...)
  FeatherStopParts parts;
  HarmonicWindow harmonics;          ///< `run.harmonics`: the window of the harmonic analysis (default: negative)
  bool assembled = false;
};

/// Builds the model from the parts (ff::assembly: blade strips, blade and airframe modal bases with the
/// blade-mass policy and eq. 94 gravity, eq. 134 collective, mode data at the response points and the vane)
/// and checks it (featherstop::validate). Throws ff::InputError listing every problem where it was typed.
void assemble(FeatherStopCase& c);
/// The case assembled (for chaining after a reader).
[[nodiscard]] FeatherStopCase assembled(FeatherStopCase c);

}  // namespace ff::featherstop
