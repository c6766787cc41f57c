// Plain data of the feather-stop analysis (report section II.A, ARAP06), as src/assembly builds it: proprotor,
// wing-pylon-hub modes, aerodynamics, special provisions, excitation.
#pragma once

// Axes and kinematics are those of rotor/blade_kinematics.hpp (report Figures 4-6). Internal units SI,
// angles rad. The model is plain data: the assembly builds it (featherstop_assembly.hpp, or a case file's
// parts), the analysis (analysis/featherstop/featherstop_simulation.hpp) checks it (featherstop_validate.hpp)
// and takes it by const reference together with run options; nothing here changes during a run. The types
// keep the namespace of the analysis they feed (ff::featherstop).
//
// Table II of the report maps onto the enums below:
//   rigid rotor          flapping = rigid_hub, no blade modes (or blade modes for a hingeless rotor);
//   gimballed            flapping = gimbal (tip-path-plane a', b' of eqs. 41-43, N >= 3 blades);
//   offset hinge /       flapping = rigid_hub with blade modes whose first mode is the rigid flap (and lag)
//   fully articulated    about the hinge (Table I root conditions; the report's way, II.A.6.b(2)(a));
//   constant / variable  rotor_speed.mode = prescribed / free;
//   wing-pylon coupled   wing_pylon.modes not empty.

#include <memory>
#include <string>
#include <vector>

#include "aero/airfoil_set.hpp"
#include "aero/blade_strip.hpp"
#include "aero/wing_interference.hpp"
#include "aero/wing_strip.hpp"
#include "airframe/airframe_modes.hpp"
#include "core/units.hpp"
#include "rotor/special_provisions.hpp"

namespace ff::featherstop {

// ---------------------------------------------------------------------------------------------- rotor

/// One blade strip centred on one mass point (report Figure 10). Every blade is identical.
struct BladeStation {
  double radius = 0;          ///< r_i, hub centre to the mass point along the feathering axis [m]
  double width = 0;           ///< dr_i, strip width [m]; 0: structural point without airload
  double mass = 0;            ///< m_i [kg]
  double cg_offset = 0;       ///< y_i (y-bar_i): cg from the feathering axis along e9, + toward the LE [m]
  double pitch_inertia = 0;   ///< I_ci, about the cg, axis along the span [kg m^2] (eq. 53)
  double chord = 0;           ///< c_i [m]
  double twist = 0;           ///< theta_Ti, built-in twist [rad]
  double ac_offset = 0;       ///< epsilon_ei: aerodynamic centre ahead of the feathering axis [m] (eq. 79)
};

/// How a blade mode enters the multiblade transformation (eqs. 56-62, generalised to N blades).
enum class BladeModeKind {
  collective,  ///< zeta_k = zeta for every blade (eq. 57)
  cyclic,      ///< a pair: zeta_k = zeta_a cos psi_k + zeta_b sin psi_k (eqs. 60-62 for N = 3)
};

/// One blade normal mode (eq. 49): deflections of every station per unit modal coordinate.
struct BladeMode {
  std::string name;
  BladeModeKind kind = BladeModeKind::collective;  ///< used with BladeModeCoupling::multiblade only
  double frequency = 0;      ///< omega_j at BladeModes::reference_rotor_speed [rad/s]
  double damping_ratio = 0;  ///< tau of eq. 48
  std::vector<double> flap;     ///< phi_eta at each station, along e8' [m]
  std::vector<double> lag;      ///< phi_xi, along -e6 (positive lag) [m]
  std::vector<double> torsion;  ///< phi_theta, elastic pitch, nose up [rad]
};

enum class BladeModeCoupling {
  multiblade,  ///< collective and cyclic modes (eqs. 56-62): the report's choice for a rotating rotor
  individual,  ///< every blade carries its own copy of every mode (the report's blade-folding choice)
};

/// The blade modes and how their stiffness is built. The modal stiffness of eq. 47 holds m_ej omega_j^2
/// at the reference rotor speed; the simulation keeps the elastic part only and lets the blade
/// kinematics (foreshortening, eqs. 14-16 generalised) supply the centrifugal stiffening at every rotor
/// speed, so the modes stay right while the rotor stops. See docs/THEORY.md (Feather-stop).
struct BladeModes {
  BladeModeCoupling coupling = BladeModeCoupling::multiblade;
  double reference_rotor_speed = 0;  ///< rotor speed the mode frequencies were computed at [rad/s]
  std::vector<BladeMode> modes;
  /// phi_eta and phi_xi of each mode at the tip r = R (as BladeMode's), for the tip deflection outputs only;
  /// not one per mode (empty, or left from modes since replaced): extrapolated linearly from the two outermost
  /// stations.
  std::vector<double> tip_flap, tip_lag;
};

enum class FlappingModel {
  rigid_hub,  ///< no rigid-body flapping freedom (hingeless, or hinges represented by blade modes)
  gimbal,     ///< tip-path-plane a', b' (eqs. 41-43 generalised to N >= 3 blades)
};

/// Gimbal flapping lockout: the gimbal is clamped where it is (rates set to zero) at the first of
/// these events; both may be absent, and `locked_from_start` clamps it at zero for the whole run.
struct FlappingLockout {
  bool locked_from_start = false;
  double at_time = -1;         ///< [s]; < 0: no time trigger
  double below_rotor_speed = -1;  ///< [rad/s]; < 0: no speed trigger
};

struct Gimbal {
  rotor::HubRestraint restraint{0.0, 0.0};  ///< eqs. 135-138
  bool has_stops = false;
  rotor::FlappingStops stops;               ///< eqs. 139-141
  double damping = 0;                        ///< viscous gimbal damper [N m s/rad], 0 = none
  FlappingLockout lockout;
};

/// Flapping stops of hinged blades represented by modes (offset-hinge and articulated rotors): the flap
/// angle of a blade is beta_k = eta_k(r_tip) / (r_tip - hinge_radius) at its outermost station, and a
/// blade beyond a stop gets M = -K_stop (beta_k - beta_stop) (eqs. 139-141 applied blade by blade).
struct BladeFlapStops {
  bool enabled = false;
  double hinge_radius = 0;   ///< e [m]
  rotor::FlappingStops stops;
};

enum class RotorSpeedMode {
  prescribed,  ///< Omega(t) from the schedule (Table II "constant rpm")
  free,        ///< azimuth is a degree of freedom: rotor torque balance (Table II "variable rpm")
};

/// Drive train for the free rotor: everything that turns with the shaft except the blade mass points.
struct DriveTrain {
  double shaft_inertia = 0;       ///< hub + shaft + transmission referred to the rotor [kg m^2], > 0
  /// Engine torque Q = clamp(torque + governor_gain (governed_speed - Omega), 0, max_torque) while the
  /// clutch is engaged; governor_gain 0 gives constant torque, torque 0 and gain 0 a windmilling rotor.
  double engine_torque = 0;       ///< [N m]
  double governor_gain = 0;       ///< [N m s/rad]
  double governed_speed = 0;      ///< [rad/s]
  double max_engine_torque = 1e300;  ///< [N m]
  double clutch_release_time = 1e300;  ///< [s]: engine torque 0 from here on
  /// Rotor brake: torque brake_torque opposing rotation from brake_time on, smoothed as
  /// tanh(Omega / brake_smoothing_speed) so the stopped rotor is held without a discontinuity.
  double brake_time = 1e300;      ///< [s]
  double brake_torque = 0;        ///< [N m]
  double brake_smoothing_speed = 0.05;  ///< [rad/s]
};

struct RotorSpeed {
  RotorSpeedMode mode = RotorSpeedMode::prescribed;
  /// prescribed: Omega(t), piecewise linear (a CollectiveSchedule holds any piecewise-linear table);
  /// free: its first value is the initial rotor speed.
  rotor::CollectiveSchedule schedule = rotor::CollectiveSchedule::constant(0.0);
  DriveTrain drive;
};

enum class InflowModel {
  none,      ///< no induced velocity (the report's windmilling and stopped cases)
  momentum,  ///< uniform axial momentum inflow as a first-order dynamic-inflow state (see THEORY)
};

struct RotorControls {
  rotor::CollectiveSchedule collective = rotor::CollectiveSchedule::constant(0.0);  ///< theta_c(t), eq. 70
  double lateral_cyclic = 0;       ///< A_1, eq. 70
  double longitudinal_cyclic = 0;  ///< B_1, eq. 70
  double delta3 = 0;               ///< pitch-flap coupling, eq. 70
};

struct Rotor {
  int blade_count = 3;            ///< N >= 2 (gimbal: N >= 3)
  double radius = 0;              ///< R [m], for r/R airfoil selection and outputs
  double precone = 0;             ///< a_0 [rad]
  double mast_length = 0;         ///< z_H, conversion axis CA to hub centre along the shaft [m]
  // The rotor turns right-handed about the shaft Z (psi_dot > 0, the report's convention).
  std::vector<BladeStation> stations;  ///< root to tip, radius strictly increasing
  BladeModes blade_modes;              ///< may be empty (rigid blades)
  FlappingModel flapping = FlappingModel::rigid_hub;
  Gimbal gimbal;                       ///< used with FlappingModel::gimbal
  RotorSpeed speed;
  RotorControls controls;
  std::shared_ptr<const aero::AirfoilSet> airfoils;  ///< by r/R; null: no blade airloads
  aero::PitchDampingOptions pitch_damping;            ///< eqs. 74-75
  double torsion_frequency = 0;   ///< omega_theta of eq. 75 [rad/s] (0: K not computed)
  InflowModel inflow = InflowModel::none;
  BladeFlapStops blade_flap_stops;     ///< hinged blades represented by modes
  /// >= 0: a load station of every blade at this radius [m] (a fold hinge): the flap and lag bending moments of
  /// what lies outboard of it (channels bladeK_station_flap_moment, _lag_moment); < 0: none.
  double load_station_radius = -1;
};

// -------------------------------------------------------------------------------- wing-pylon-hub

/// A point whose motion is reported (conversion axis, crew station, wing tip ...): its displacement
/// per unit modal coordinate of every wing-pylon mode, fixed axes X_F Y_F Z_F.
struct ResponsePoint {
  std::string name;
  std::vector<double> phi_x, phi_y, phi_z;  ///< one value per wing-pylon mode [m]
};

/// A load recovered by the mode-displacement method: load = sum_n coefficient_n q_n (for example the
/// wing root bending moment from the FE modes' element end forces).
struct ModalLoad {
  std::string name;
  Dim dimension = dim::moment;
  std::vector<double> coefficient;  ///< per wing-pylon mode [load unit per unit q]
};

/// One wing strip for steady strip theory (eqs. 96-107). Mode data at the strip come from the modes.
struct WingStrip {
  double span = 0;    ///< position along the elastic axis [m] (for outputs)
  aero::WingStripSection section;
  double mass = 0;    ///< m_wi for gravity (eqs. 80, 94) [kg]
  double cg_offset = 0;  ///< y_wi for gravity [m]
};

/// A horizontal tail: one quasi-steady lifting surface on the modes' empennage data (not in the report's ARAP06,
/// whose airframe had wing strips only). Its angle of attack is (1 - d eps/d alpha) (theta_t + phi_t): theta_t the
/// tail's nose-up rotation, phi_t the inflow angle of the air relative to the moving tail (gust included); the
/// downwash factor on the whole angle (the neglected downwash lag about restores the pitch-rate part). No steady
/// lift: the start's steady loads are balanced (WingPylon::steady_force).
struct HorizontalTail {
  double area = 0;               ///< [m^2] (the semispan model's share); 0: no tail
  double lift_slope = 0;         ///< [1/rad]
  double downwash_gradient = 0;  ///< d eps / d alpha
  std::vector<double> phi_x, phi_z, phi_theta;  ///< translation X_F, Z_F and rotation about Y_F per mode
  [[nodiscard]] bool active() const { return area > 0.0 && lift_slope > 0.0; }
};

/// The wing-pylon-hub normal modes (eqs. 92-93), computed WITHOUT the blades: the blade mass points are
/// the simulation's own, so a modes analysis must leave the rotor mass out (hub mass m_H only).
struct WingPylon {
  std::vector<airframe::AirframeMode> modes;   ///< frequency, generalized mass, ca data, strip data
  std::vector<double> damping_ratio;           ///< tau per mode (eq. 93), same length as modes
  std::vector<WingStrip> strips;               ///< same length as every mode's strip data (may be 0)
  std::vector<ResponsePoint> response_points;
  std::vector<ModalLoad> modal_loads;
  /// Generalized gravity force of each mode per unit g along Z_F, phi_j' M e_Z from the modes analysis
  /// (wing, pylon and hub masses; eqs. 94's gravity terms) [N per (m/s^2)]; empty: none.
  std::vector<double> gravity_generalized_force;
  double conversion_angle = 0;                 ///< shaft angle theta_pc + i_p [rad] (the pylon axes of the modes)
  /// The modal coordinates' dimension: a length for computed modes (each normalised to a largest wing, CA or
  /// hub translation of 1) and table modes (a generalized mass in mass units); none for the pylon-only
  /// shortcut (a unit coordinate is a pylon rotation of cg_to_hub / mast_length rad).
  Dim coordinate_dimension = dim::length;
  HorizontalTail tail;
  /// A constant generalized force per mode [N per unit q]; empty: none. The simulation sets it on the rigid-body
  /// modes (AirframeMode::rigid_body) to the opposite of their generalized force at the start: the weight and
  /// trim (elevator) that hold the aircraft in its steady flight, so only the changes from it move the aircraft.
  std::vector<double> steady_force;
};

// ------------------------------------------------------------------------------ flight and options

struct FlightCondition {
  double airspeed = 0;         ///< U along -E1 relative to the air [m/s]
  double density = 0;          ///< rho [kg/m^3]; 0: in vacuum
  double speed_of_sound = 340.3;  ///< [m/s]
  double wing_angle_of_attack = 0;  ///< alpha_w [rad]
  double gravity = 0;          ///< g along Z_F [m/s^2]; 0: no gravity (eqs. 39, 55, 80-81, 94)
  /// The part of `gravity` that is the frame's acceleration, (n - 1) g of a free aircraft's load-factor trim
  /// seen from its accelerating frame [m/s^2]; 0 otherwise. Reported apart from the typed gravity.
  double frame_acceleration = 0;
};

/// Wing-blade aerodynamic interference (eqs. 108-133).
struct Interference {
  bool enabled = false;
  aero::WingSection section;      ///< chord and t/c at the rotor's span station
  aero::WingPlacement placement;  ///< L, Y_CA, sweep, alpha_w
};

// ------------------------------------------------------------------- excitation (report II.A.5.c-d)

/// Shape of one gust component (eq. 142); the 1-cosine and sharp-edged shapes are those of
/// analysis/response/gust.hpp, met by wing and rotor at the same instant (no penetration delay).
enum class GustProfile {
  none,
  sinusoidal,        ///< v = amplitude sin(frequency (t - start_time)) from start_time on
  one_minus_cosine,  ///< "sine-square": v = amplitude sin^2(pi U (t - t_g) / length) = A/2 (1 - cos)
  sharp_edged,       ///< v = amplitude from start_time on
};

struct GustComponent {
  GustProfile shape = GustProfile::none;
  double amplitude = 0;   ///< peak gust velocity [m/s]
  double frequency = 0;   ///< sinusoidal only [rad/s]
  double start_time = 0;  ///< t_g [s]
  double length = 0;      ///< 1-cosine only: gust length L_g along the flight path [m] (lasts L_g / U)
};

/// Eq. 142: V_g = -v_gh E1 - v_gv E3 (head-on: against the flight direction; vertical: upward, Z_F down).
struct Gust {
  GustComponent head_on;
  GustComponent vertical;
};

/// How the phase of a swept sine is formed from the frequency omega(t) = omega_0 + omega' (t - t0).
enum class SweepPhase {
  integrated,  ///< phase = int omega dt = omega_0 tau + omega' tau^2 / 2: the instantaneous frequency is omega(t)
  literal,     ///< phase = omega(t) tau as eqs. 145-146 print it: instantaneous frequency omega_0 + 2 omega' tau
};

/// One swept harmonic (eqs. 145-150, 151-152): amplitude, initial frequency, linear sweep rate.
struct SweptHarmonic {
  double amplitude = 0;        ///< [rad]
  double frequency = 0;        ///< omega_0 [rad/s]
  double sweep_rate = 0;       ///< d omega / dt [rad/s^2]
};

/// Cyclic pitch excitation (eqs. 143-150): for t >= start_time
/// A_1(t) = A_1 + A_1c cos(phase_ac) + A_1s sin(phase_as), B_1(t) likewise; A_1, B_1 are RotorControls'.
struct CyclicExcitation {
  double start_time = 0;       ///< t_tau [s]
  SweptHarmonic lateral_cos;   ///< A_1c, omega_ac (eq. 147)
  SweptHarmonic lateral_sin;   ///< A_1s, omega_as (eq. 148)
  SweptHarmonic longitudinal_cos;  ///< B_1c, omega_bc (eq. 149)
  SweptHarmonic longitudinal_sin;  ///< B_1s, omega_bs (eq. 150)
  SweepPhase phase = SweepPhase::integrated;
};

/// Aerodynamic vane on the pylon (eqs. 151-152): a lifting surface at a point of the pylon, its lift by
/// quasi-steady strip theory (as the wing strips, eqs. 96-103, lift only) applied at that point.
struct PylonVane {
  double area = 0;             ///< S [m^2]; 0: no vane
  double lift_slope = 0;       ///< a [1/rad]
  double steady_incidence = 0; ///< alpha_0e relative to the pylon [rad]
  double start_time = 0;       ///< t_e [s]
  SweptHarmonic oscillation;   ///< alpha_0s, omega_e0, d omega_e / dt (eq. 152)
  SweepPhase phase = SweepPhase::integrated;
  /// Displacement of the vane's point per unit modal coordinate of every wing-pylon mode, fixed axes
  /// (as a ResponsePoint); the vane's incidence follows the pylon pitch theta_p = theta_pc + phi_theta q.
  std::vector<double> phi_x, phi_y, phi_z;
};

struct Excitation {
  Gust gust;
  CyclicExcitation cyclic;
  PylonVane vane;
};

/// The whole immutable model.
struct FeatherStopModel {
  std::string title;
  Rotor rotor;
  WingPylon wing_pylon;   ///< no modes: isolated rotor on a fixed hub
  FlightCondition flight;
  Interference interference;
  Excitation excitation;  ///< gusts, cyclic pitch and vane excitation (eqs. 142-152); default: none
};

}  // namespace ff::featherstop
