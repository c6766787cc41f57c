// The maneuver trim of feather-stop runs (report IV.A.5.b, IV.A.6.b): wing and shaft angles raised together
// until the wing strips and the rotor carry the load factor; the feathering limits' maneuver and a case's
// `flight.load_factor` both use it.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "data/featherstop_case.hpp"  // LoadFactorTrim
#include "data/featherstop_model.hpp"
#include "data/featherstop_run.hpp"

namespace ff::featherstop {

/// First sample index at or after t (1e-9 s early counts) of an increasing time base.
[[nodiscard]] std::size_t first_sample_at(const std::vector<double>& time, double t);

/// The force normal to the flight path (up) on one side's wing strips (eqs. 96-105), its rotor (the hub force of
/// eqs. 82-88 turned to fixed axes) and the horizontal tail (WingPylon::tail; 0 without) at the window-mean state of
/// a run [N]: coordinates over samples [begin, end) of r.time (rates zero), hub forces over [load_begin, load_end)
/// of the load channels' time base. dalpha: the run's wing and shaft angle increment (the workspace's tilt: the
/// angles of tilted(m, dalpha), which leaves the tail as it is); NaN: none.
struct SideLift {
  double wing = 0, rotor = 0, tail = 0;
};
[[nodiscard]] SideLift side_lift(const FeatherStopModel& m, const FeatherStopResult& r, std::size_t begin,
                                 std::size_t end, std::size_t load_begin, std::size_t load_end,
                                 double dalpha = std::nan(""));

/// Index of the rigid-body plunge mode (a rigid-body mode without rotation: ca.phi_theta = 0, ca.phi_z != 0); -1:
/// none (no vertical rigid-body freedom: the aircraft is held).
[[nodiscard]] int plunge_mode(const FeatherStopModel& m);
/// Mass of the blade mass points, every blade [kg].
[[nodiscard]] double blade_mass(const FeatherStopModel& m);
/// Mass that moves with the plunge: the plunge mode's generalized mass over ca.phi_z^2 (the airframe without the
/// blades, per unit translation) plus every blade mass point [kg]; 0 without a plunge mode.
[[nodiscard]] double plunge_mass(const FeatherStopModel& m);
/// The free aircraft's load factor (docs/THEORY.md, Feathering limits, held or free): a run in the frame
/// accelerating upward at frame_increment g0 (DynamicsWorkspace::set_frame_acceleration) whose window-mean lift
/// (wing strips, rotor normal force, tail; SideLift) exceeds the 1-g run's by `lift_increment` [N] gives the
/// plunging mass the acceleration n = 1 + (lift_increment + m_blades g0 frame_increment) / (plunge_mass g0): the
/// hub force carries the blades' apparent weight in that frame, put back. Throws std::logic_error without a plunge.
[[nodiscard]] double plunge_load_factor(const FeatherStopModel& m, double lift_increment, double frame_increment);

/// The model with the wing and shaft angles of attack raised together by dalpha [rad] (the wing, the
/// interference's wing and the pylon's conversion angle: "the wing and shaft angles of attack were adjusted to
/// provide the required lift", IV.A.6.b; the load-factor calculation of IV.A.5.b).
[[nodiscard]] FeatherStopModel tilted(const FeatherStopModel& m, double dalpha);

/// The maneuver trim's first angle: (n - 1) W / 2 over the wing strips' lift slope q sum a c dL (one side, rigid wing).
[[nodiscard]] double maneuver_first_angle(const FeatherStopModel& m, double load_factor, double weight);

/// The maneuver trim's iteration: run_at(angle, achieved n) at the first angle, then once more at the secant
/// angle when the achieved load factor is more than 1 % of n - 1 off. `angle`, `load_factor`: the last run
/// that worked (0, 0: none); last_ok: the last run worked.
struct ManeuverTrim {
  double angle = 0, load_factor = 0;
  bool last_ok = false;
  int runs = 0;
};
[[nodiscard]] ManeuverTrim maneuver_trim(double first_angle, double load_factor,
                                         const std::function<bool(double angle, double& achieved)>& run_at);

/// A feather-stop model's flight trimmed to load factor n (wing and shaft angles together, as the limits'
/// maneuver): runs at the model's initial rotor speed and collective, held constant (operating_model), without
/// and with the angle increment, all on one system (the angle a parameter of its workspace); n = 1 + 2 (dL_wing +
/// dN_rotor) / W over whole revolutions after `settle_time` (the settled part at rest). With a rigid-body plunge
/// (plunge_mode) n is the free aircraft's acceleration (plunge_load_factor; W unused), each run in the frame
/// accelerating with it (its frame acceleration a workspace parameter), and the returned model is in that frame
/// (flight.gravity raised by (n - 1) g0, n the achieved load factor).
[[nodiscard]] LoadFactorTrim load_factor_trim(const FeatherStopModel& model, const RunOptions& options,
                                              double load_factor, double weight, double settle_time = 0.5);

}  // namespace ff::featherstop
