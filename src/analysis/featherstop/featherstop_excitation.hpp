// Feather-stop excitation (report II.A.5.c-d): gust velocity (eq. 142), swept cyclic pitch (eqs. 143-150)
// and the aerodynamic vane on the pylon (eqs. 151-152). Pure functions of the model and time (and state).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "data/featherstop_model.hpp"

namespace ff::featherstop {

/// A swept harmonic started at t0 and its time derivatives (for the prescribed pitch rate and the Kane
/// bias acceleration). Zero before t0 except the cosine's value, which eqs. 145-146 start at full amplitude.
struct SweptValue {
  double value = 0, rate = 0, acceleration = 0;
  double phase = 0;                   ///< [rad]
  double instantaneous_frequency = 0; ///< d phase / dt [rad/s]
};
/// a cos(phase) (cosine = true) or a sin(phase), phase per SweepPhase; nothing before t0.
[[nodiscard]] SweptValue swept_harmonic(const SweptHarmonic& h, SweepPhase phase, double t0, double t, bool cosine);

/// Gust velocity V_g of eq. 142 in X_F Y_F Z_F [m/s] at time t (wing and rotor meet it together).
[[nodiscard]] Eigen::Vector3d gust_velocity(const FeatherStopModel& model, double t);
/// The same at airspeed U (a 1-cosine gust lasts length / U) in place of model.flight.airspeed.
[[nodiscard]] Eigen::Vector3d gust_velocity(const FeatherStopModel& model, double t, double airspeed);
/// The same for a gust in place of the model's (a workspace's, DynamicsWorkspace::set_gust).
[[nodiscard]] Eigen::Vector3d gust_velocity(const Gust& gust, double t, double airspeed);
/// True when a gust component has a shape and a nonzero amplitude.
[[nodiscard]] bool gust_active(const FeatherStopModel& model);
[[nodiscard]] bool gust_active(const Gust& gust);
/// Throws std::invalid_argument naming the field (excitation.gust.*) when the gust is inconsistent at airspeed U
/// (as validate_excitation).
void validate_gust(const Gust& gust, double airspeed);

/// Lateral A_1(t) and longitudinal B_1(t) cyclic with rates and accelerations (eqs. 143-150).
struct CyclicPitch {
  double a1 = 0, a1_rate = 0, a1_acceleration = 0;
  double b1 = 0, b1_rate = 0, b1_acceleration = 0;
};
[[nodiscard]] CyclicPitch cyclic_pitch(const FeatherStopModel& model, double t);
/// True when any of A_1c, A_1s, B_1c, B_1s is nonzero.
[[nodiscard]] bool cyclic_excitation_active(const FeatherStopModel& model);

/// The vane's loads at (t, q, q_dot) of the wing-pylon modes.
struct VaneLoad {
  double incidence = 0;      ///< alpha_e of eq. 151 [rad]
  double lift = 0;           ///< [N]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< X_F Y_F Z_F [N]
  Eigen::VectorXd generalized_force;                ///< phi . F per wing-pylon mode [N]
};
[[nodiscard]] VaneLoad vane_load(const FeatherStopModel& model, double t, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& q_dot);
/// The vane's incidence, lift and force for any scalar type S (double, or Dual for the Jacobian), from
/// the wing-pylon coordinates q and rates q_dot (arrays of the mode count), at airspeed U in place of
/// model.flight.airspeed; vane_load calls this with the model's.
template <class S>
struct VaneLoadOf {
  S incidence{0.0}, lift{0.0};
  S force[3] = {S(0.0), S(0.0), S(0.0)};
};
template <class S>
VaneLoadOf<S> vane_load_of(const FeatherStopModel& model, double airspeed, double t, const S* q, const S* q_dot);
/// The same with the gust and the pylon's conversion angle in place of the model's (a workspace's parameters);
/// oscillation false: the vane at its steady incidence (DynamicsWorkspace::set_oscillation).
template <class S>
VaneLoadOf<S> vane_load_of(const FeatherStopModel& model, const Gust& gust, double conversion_angle, double airspeed,
                           double t, const S* q, const S* q_dot, bool oscillation = true);
/// The horizontal tail's (WingPylon::tail) force in fixed axes X_F, Z_F from the modal coordinates: quasi-steady
/// lift normal to the air relative to the tail, as the vane's; the gust meets it with the wing.
template <class S>
struct TailLoadOf {
  S incidence{0.0}, lift{0.0};
  S force_x{0.0}, force_z{0.0};
};
template <class S>
TailLoadOf<S> tail_load_of(const FeatherStopModel& model, const Gust& gust, double airspeed, double t, const S* q,
                           const S* q_dot);
/// True when the vane has area and lift slope > 0 (its airload acts even at zero incidence: damping).
[[nodiscard]] bool vane_active(const FeatherStopModel& model);

/// Times in (0, end_time] where an active excitation starts, ends or jumps (the integrator stops there).
[[nodiscard]] std::vector<double> excitation_event_times(const FeatherStopModel& model, double end_time);
/// The same with a gust at airspeed U in place of the model's (a workspace's parameters).
[[nodiscard]] std::vector<double> excitation_event_times(const FeatherStopModel& model, const Gust& gust, double airspeed,
                                                         double end_time);

/// The shortest time scale of the active excitation over [0, end_time] [s]: a 1-cosine gust's duration
/// L_g / U, the period of a sinusoidal gust, of the swept cyclic and of the vane oscillation at their
/// highest frequency in the run; 0 when nothing active has one (no excitation, a sharp-edged gust).
/// The simulation limits its step to a fraction of it, so an integrator coasting with long steps
/// through a quiet start (a rotor at rest) cannot step over the excitation.
[[nodiscard]] double excitation_time_scale(const FeatherStopModel& model, double end_time);
/// The same with a gust at airspeed U in place of the model's.
[[nodiscard]] double excitation_time_scale(const FeatherStopModel& model, const Gust& gust, double airspeed,
                                           double end_time);

/// Throws std::invalid_argument naming the field when the excitation is inconsistent (negative
/// lengths, a 1-cosine gust without airspeed, vane mode data of the wrong length ...).
void validate_excitation(const FeatherStopModel& model);

}  // namespace ff::featherstop
