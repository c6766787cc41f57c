// Airloads of the feather-stop analysis as vectors: blade strips (eqs. 63-79) in the wing's upwash
// (eqs. 108-133) with the induced velocity, and the wing strips (eqs. 96-107).
#pragma once

// The equations of motion (featherstop_dynamics) evaluate the kinematics of each strip's reference point
// and hand it here; these functions return the loads in fixed X_F Y_F Z_F components, which the
// dynamics project on the partial velocities (eq. 45). Pure functions of the model and the state.

#include <Eigen/Dense>
#include <array>

#include "aero/airloads_generic.hpp"
#include "aero/wing_interference_gradient.hpp"
#include "analysis/featherstop/featherstop_jet.hpp"
#include "core/dual.hpp"
#include "data/featherstop_model.hpp"

namespace ff::featherstop {

/// Kinematics of a blade strip's aerodynamic reference point: the quarter chord, at chordwise offset
/// ac_offset from the feathering axis (the report's velocity of eqs. 64-65 is the mass point's plus the
/// epsilon_c theta_dot correction, i.e. the quarter-chord point's velocity).
struct BladeStripKinematics {
  Eigen::Vector3d offset_from_ca;  ///< zeta_F: CA to the point, X_F Y_F Z_F [m] (eqs. 128-131)
  Eigen::Vector3d velocity;        ///< inertial velocity of the point, X_F Y_F Z_F [m/s]
  Eigen::Vector3d e_span;          ///< e7 of the flapped blade (radial) in X_F Y_F Z_F
  Eigen::Vector3d e_lead;          ///< e6, the direction of rotation in the disk plane
  Eigen::Vector3d e_normal;        ///< e8, normal to the flapped blade (up through the disk)
  Eigen::Vector3d shaft;           ///< e3, for the induced velocity direction
  double pitch = 0;                ///< theta_bar of eq. 70 (controls, twist, elastic, delta-3) [rad]
  double pitch_rate = 0;           ///< d theta_bar / dt [rad/s]
  double flap = 0;                 ///< beta of the blade (rigid flap, for the precone term of eq. 63) [rad]
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();  ///< V_g of eq. 142 at the element, X_F Y_F Z_F [m/s]
};

/// The loads of one strip.
struct BladeStripAirload {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< lift + drag, X_F Y_F Z_F [N], at the point
  double pitching_moment = 0;   ///< dQ of eq. 79 about e_span, nose up [N m] (about the feathering axis)
  /// dM + dM' of eqs. 73-74 alone, nose up about e_span [N m]: the couple that goes WITH `force` applied
  /// at the point (its arm epsilon_e about the feathering axis then supplies the rest of eq. 79's dQ).
  /// Use either force at the point + couple, or dQ on the pitch freedom; not force + dQ (double count).
  double couple = 0;
  aero::BladeStripLoads detail; ///< eqs. 66-79 scalars (alpha, Mach, F, H, f ...)
  Eigen::Vector3d interference_velocity = Eigen::Vector3d::Zero();  ///< wing perturbation added [m/s]
};

/// Eq. 63 air velocity (free stream -U E1, the gust V_g of eq. 142, the wing perturbation when enabled, minus the point's
/// velocity, minus the induced velocity `inflow` along the shaft) resolved into v_T (along -e_lead) and
/// v_P (along e_normal), radial flow neglected as the report does; then eqs. 66-79 with the station's
/// airfoil (model.rotor.airfoils at r/R) and the force rebuilt as a vector from lift along the normal
/// to the relative wind and drag along it (this reproduces eqs. 76-78 for the report's axes).
/// No airfoils or zero density or width: zero load.
[[nodiscard]] BladeStripAirload blade_strip_airload(const FeatherStopModel& model, const BladeStation& station,
                                                    const BladeStripKinematics& k, double inflow);

/// Wing strip motion from the modal state (eq. 92 data at the strip) and its loads (eqs. 96-107).
struct WingStripAirload {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< X_F Y_F Z_F [N] (-H E1 - T E3 of eq. 80)
  double pitching_moment = 0;                       ///< Q_wi about the elastic axis, nose up [N m]
  aero::WingStripLoads detail;
};
/// strip: index into model.wing_pylon.strips; q, q_dot: wing-pylon modal coordinates and rates; gust: V_g of
/// eq. 142 in X_F Y_F Z_F (its -E1 part adds to V_T of eq. 97, its -E3 part to V_P of eq. 96).
[[nodiscard]] WingStripAirload wing_strip_airload(const FeatherStopModel& model, std::size_t strip,
                                                  const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                                                  const Eigen::Vector3d& gust = Eigen::Vector3d::Zero());

/// Uniform momentum inflow (InflowModel::momentum): d nu / dt for the induced velocity state nu [m/s]
/// given the rotor thrust T along the shaft [N] (see docs/THEORY.md: Pitt-Peters uniform mode).
[[nodiscard]] double induced_velocity_rate(const FeatherStopModel& model, double nu, double thrust,
                                           double axial_velocity);

/// The same physics for any scalar type S (double, or Dual for the exact Jacobian): the strip's
/// kinematics and the results in S; the double API above calls these.
template <class S>
using Vec3S = std::array<S, 3>;
template <class S>
struct BladeStripKinematicsOf {
  Vec3S<S> offset_from_ca, velocity, e_span, e_lead, e_normal, shaft;
  S pitch{0.0}, pitch_rate{0.0}, flap{0.0};
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();
};
template <class S>
struct BladeStripAirloadOf {
  Vec3S<S> force{S(0.0), S(0.0), S(0.0)};
  S pitching_moment{0.0}, couple{0.0};
  S v_T{0.0}, v_P{0.0};  ///< the in-plane and normal air velocity of eq. 63 as resolved
  Eigen::Vector3d interference_velocity = Eigen::Vector3d::Zero();
  bool loaded = false;  ///< false: no airfoils, density, width or chord (all zero)
};
/// Without want_pitching_moment, pitching_moment (eq. 79, not needed by the equations of motion) stays zero.
/// interference: the wing's perturbation velocity at the point (wing_interference_velocity_of), added to
/// eq. 63's air velocity; null: none (the caller decides whether model.interference is enabled).
/// airspeed: U in place of model.flight.airspeed (the equations' operating point; the double API passes the model's).
/// airfoil: the station's table (station_airfoil_of, looked up once by a caller with many calls); null: looked up.
/// hints: null, or the caller's last intervals on that table's axes (aero::generic::coefficients).
template <class S>
BladeStripAirloadOf<S> blade_strip_airload_of(const FeatherStopModel& model, double airspeed, const BladeStation& station,
                                              const BladeStripKinematicsOf<S>& k, const S& inflow,
                                              bool want_pitching_moment = true,
                                              const Vec3S<S>* interference = nullptr,
                                              const aero::AirfoilTable* airfoil = nullptr,
                                              aero::generic::AxisHints* hints = nullptr);
/// The airfoil table of a blade station: model.rotor.airfoils (not null) at r/R, stations inboard or
/// outboard of the set's coverage taking its first or last section.
[[nodiscard]] const aero::AirfoilTable& station_airfoil_of(const FeatherStopModel& model, const BladeStation& station);
/// The wing's perturbation velocity (eqs. 108-133) at offset_from_ca (X_F Y_F Z_F from the CA) [m/s]; for
/// duals its derivative along the offset by the field's analytic gradient.
template <class S>
Vec3S<S> wing_interference_velocity_of(const FeatherStopModel& model, double airspeed, const Vec3S<S>& offset_from_ca);
/// The same with the wing's placement given (model.interference.placement, or a workspace's tilted one) and its
/// trigonometry formed once (aero::wing_field_trig(placement); the same numbers).
template <class S>
Vec3S<S> wing_interference_velocity_of(const FeatherStopModel& model, const aero::WingPlacement& placement, double airspeed,
                                       const aero::WingFieldTrig& trig, const Vec3S<S>& offset_from_ca);
/// wing_strip_airload's force X, Z and pitching moment from the strip motion (q, q_dot of the modes).
template <class S>
struct WingStripAirloadOf {
  S force_x{0.0}, force_z{0.0}, pitching_moment{0.0};
  aero::generic::WingLoads<S> detail;
};
/// wing_angle_of_attack: alpha_w in place of model.flight.wing_angle_of_attack (a workspace's tilt; the double API passes
/// the model's).
template <class S>
WingStripAirloadOf<S> wing_strip_airload_of(const FeatherStopModel& model, double airspeed, double wing_angle_of_attack,
                                            std::size_t strip, const S* q, const S* q_dot, const Eigen::Vector3d& gust);
template <class S>
S induced_velocity_rate_of(const FeatherStopModel& model, const S& nu, const S& thrust, double axial_velocity);

}  // namespace ff::featherstop
