// The feather-stop model (featherstop::FeatherStopModel) assembled from its inputs, and those inputs made from
// one Aircraft, a flight condition and the case's discretisation and operating choices (no case file).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assembly/airframe_basis.hpp"
#include "assembly/blade_basis.hpp"
#include "assembly/cache.hpp"
#include "data/featherstop_inputs.hpp"
#include "data/featherstop_model.hpp"
#include "model/aircraft.hpp"
#include "model/flight.hpp"

namespace ff::assembly {

/// The wing-pylon modes of the feather-stop model.
struct WingPylonAssembly {
  enum class Source {
    computed,    ///< FE modes of the aircraft's airframe with the blades taken out per `blades_in`
    pylon_only,  ///< the pylon-only shortcut (airframe::pylon_only_modes) on `pylon_only`
    table,       ///< `modes` as given
  };
  Source source = Source::computed;
  double conversion_angle = 0;  ///< [rad]
  BladeMassPolicy blades_in = BladeMassPolicy::rotor;  ///< computed
  airframe::AirframeOptions options;  ///< computed: mode_count, element_count (conversion angle: the one above)
  /// pylon_only: frequencies, masses, cg-to-hub distance (mast length and conversion angle: the aircraft's
  /// hub.mast_length and the one above).
  airframe::PylonOnlyInput pylon_only;
  /// table: the modes (their strip data at strip_span), eq. 94 gravity forces per mode (empty: none), and
  /// the strips' stations, widths and masses (for wing strips and points on the wing).
  std::vector<airframe::AirframeMode> modes;
  std::vector<double> gravity_generalized_force;
  std::vector<double> strip_span, strip_length, strip_mass;
  std::vector<double> damping_ratio{0.0};  ///< tau of eq. 93: one value (every mode) or one per mode
  /// Wing airloads on the modes' strips; none: the aircraft wing's when it has wing.strip_lift_slope.
  std::optional<WingStripSections> wing_strips;
  /// Reported points after the conversion axis (always the first).
  std::vector<ResponsePointRequest> response_points;
};

/// Wing-rotor interference (eqs. 108-133).
enum class InterferenceSource {
  none,
  aircraft_wing,  ///< wing_interference of the aircraft's airframe (wing tip section, sweep, pylon.ca_x)
  given,          ///< FeatherStopAssembly::interference_given as it is
};

/// What a feather-stop case adds to the aircraft: strips, airfoils, provisions, modal bases, schedules,
/// excitation, reported points. Every input of a feather-stop case file has its member here.
struct FeatherStopAssembly {
  std::string title;            ///< empty: the aircraft's name
  int strip_count = 10;         ///< equal blade strips from the root radius to the tip, or
  std::vector<double> strip_radii;  ///< strips centred on these radii [m] (non-empty: used)
  /// set: these tables (before the aircraft's rotor.airfoils and rotor.airfoil). The blade's aerodynamic
  /// centre (rotor.ac_offset), gimbal stops (rotor.hub.flapping_stops), wing-strip aerodynamics
  /// (wing.strip_*) and drive (aircraft.drive) are the aircraft's.
  std::shared_ptr<const aero::AirfoilSet> airfoils;
  aero::PitchDampingOptions pitch_damping;  ///< eqs. 74-75
  double torsion_frequency = 0;             ///< omega_theta of eq. 75 [rad/s]
  featherstop::InflowModel inflow = featherstop::InflowModel::none;
  featherstop::FlappingModel flapping = featherstop::FlappingModel::rigid_hub;
  std::optional<rotor::HubRestraint> hub_restraint;  ///< none: aircraft.rotor.hub.hub_restraint (eqs. 135-138)
  double gimbal_damping = 0;                          ///< [N m s/rad]
  featherstop::FlappingLockout lockout;
  featherstop::BladeFlapStops blade_flap_stops;       ///< hinged blades represented by modes
  featherstop::BladeModeCoupling blade_mode_coupling = featherstop::BladeModeCoupling::multiblade;
  std::optional<BladeBasisOptions> blade_modes;       ///< computed blade modes; none: rigid or tabulated
  /// Tabulated blade modes (one value per strip), at this reference rotor speed [rad/s]; used when
  /// blade_modes is none.
  std::vector<featherstop::BladeMode> blade_mode_table;
  double blade_mode_table_rotor_speed = 0;
  std::optional<WingPylonAssembly> wing_pylon;        ///< none: fixed hub
  featherstop::RotorSpeed speed;                      ///< schedule and mode; the drive's shaft inertia, maximum
                                                      ///< engine torque and brake torque come from aircraft.drive
  rotor::CollectiveSchedule collective = rotor::CollectiveSchedule::constant(0.0);
  /// The eq. 134 windmilling collective (twist at 0.73 R) replaces these values of `collective`, computed at
  /// `windmilling_rotor_speed` (0: the rotor speed schedule's initial value).
  std::vector<std::size_t> windmilling_values;
  double windmilling_rotor_speed = 0;
  double lateral_cyclic = 0, longitudinal_cyclic = 0;  ///< A_1, B_1 of eq. 70 [rad]
  InterferenceSource interference = InterferenceSource::none;
  featherstop::Interference interference_given;  ///< InterferenceSource::given (enabled and angle of attack as set)
  featherstop::Excitation excitation;            ///< gusts, cyclic and vane (its mode data from vane_offset)
  std::optional<std::array<double, 3>> vane_offset;  ///< the vane's point from CA [m]; needs wing-pylon modes
};

/// The blade's airfoils by radius (model::Rotor::airfoils' entries: from an aircraft, or a case file's
/// `airfoils:` list) as a set in r/R = radius / `radius`: each a bundled table name or a C81 (.c81) or CSV
/// (.csv) file, read by aero::read_airfoil_file (a path as given, relative to the working directory; a file
/// named twice is read once). Throws InputError for an unknown table, an unreadable file, and ranges that
/// overlap, leave a gap or fall outside the blade (AirfoilSet): at `at[i]` (file, line, key) where given, else
/// at rotor.airfoils[i].table; a table file's own problems keep its file and line.
[[nodiscard]] std::shared_ptr<const aero::AirfoilSet> rotor_airfoils(const std::vector<model::AirfoilAssignment>& airfoils,
                                                                     double radius,
                                                                     const std::vector<InputIssue>& at = {});
/// rotor_airfoils(rotor.airfoils, rotor.radius).
[[nodiscard]] std::shared_ptr<const aero::AirfoilSet> rotor_airfoils(const model::Rotor& rotor);

/// Eq. 132's wing geometry from the airframe's wing at its tip (the section at the rotor): chord and t/c of
/// the tip section, L = its elastic axis aft of the leading edge less the conversion axis's forward offset
/// (pylon.ca_x), Y_CA = pylon.ca_y, sweep positive forward (-airframe.sweep); enabled, with alpha_w as given.
[[nodiscard]] featherstop::Interference wing_interference(const airframe::AirframeModel& airframe,
                                                          double wing_angle_of_attack);

/// The steps of featherstop_model that fill parts of the model from a modal basis: the blade modes (the
/// basis's notes appended to `notes`), the wing-pylon modes with their eq. 94 gravity forces, and the
/// conversion axis as a response point of the modes.
void set_blade_modes(featherstop::BladeModes& modes, const BladeBasis& basis, std::vector<std::string>* notes);
void set_wing_pylon_modes(featherstop::WingPylon& wing_pylon, const AirframeBasis& basis);
[[nodiscard]] featherstop::ResponsePoint conversion_axis_point(const std::vector<airframe::AirframeMode>& modes);

/// The model from its inputs: blade strips, blade modes sampled at them, wing-pylon modes (computed with the
/// blade-mass policy and eq. 94 gravity, or the pylon-only shortcut, or as given), wing strips, response
/// points, the eq. 134 collective and the vane's mode data (eqs. 150-152). Throws ff::InputError listing
/// every problem where its input was given. With a cache, modal bases computed before from the same inputs
/// are reused (a sweep over the flight condition computes the modes once). The analysis checks the model it
/// is given (featherstop::validate).
[[nodiscard]] featherstop::FeatherStopModel featherstop_model(const FeatherStopInputs& inputs,
                                                              std::vector<std::string>* notes = nullptr,
                                                              DerivedModelCache* cache = nullptr);

/// The inputs from the aircraft: blade table from aircraft.rotor, mast length, delta-3 and hub restraint
/// from aircraft.rotor.hub, the airframe for computed modes, the drive from aircraft.drive, interference
/// geometry from aircraft.wing (its sweep converted once from positive-aft to eq. 132's positive-forward)
/// and pylon. Throws ff::InputError with each problem model::validate() finds (key `aircraft.<path>`).
[[nodiscard]] FeatherStopInputs featherstop_inputs(const model::Aircraft& aircraft, const model::FlightCondition& flight,
                                                   const FeatherStopAssembly& options);
/// featherstop_model(featherstop_inputs(aircraft, flight, options), notes, cache).
[[nodiscard]] featherstop::FeatherStopModel featherstop_model(const model::Aircraft& aircraft,
                                                              const model::FlightCondition& flight,
                                                              const FeatherStopAssembly& options,
                                                              std::vector<std::string>* notes = nullptr,
                                                              DerivedModelCache* cache = nullptr);

}  // namespace ff::assembly
