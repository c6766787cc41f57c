// Feather-stop equations of motion: Kane's equations on the blade mass points (kinematics of eqs. 1-24),
// the wing-pylon-hub modal equations (eq. 93) and the blade modal equations (eq. 52), as M q_ddot = Q - bias.
#pragma once

// Generalized coordinates q (CoordinateLayout): wing-pylon-hub modes q_n (eq. 92), the azimuth psi when
// the rotor speed is free, the gimbal a', b' (eqs. 41-43 for N blades), the blade modal coordinates
// (multiblade: one per collective mode, two per cyclic mode; individual: N copies of every mode, named
// <mode>_blade<k>).
// First-order state x = [q, q_dot, extra]: extra = [induced velocity (InflowModel::momentum)], then the
// cumulative work of the non-conservative and prescribed-motion forces (for the energy balance).
//
// Every blade point's position is evaluated once per right-hand side with a Jet: its gradient gives the
// partial velocities J = dR/du on the point's local coordinates u (mapped linearly to q), its second
// trajectory derivative the velocity-dependent acceleration a_bias (q_ddot = 0, prescribed psi(t),
// Omega(t) and collective(t) included). M = sum m J'J + modal masses, Q - bias = sum J'(F - m a_bias) + ...

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "analysis/featherstop/featherstop_validate.hpp"  // validate, FeatherStopModel
#include "core/summary.hpp"

namespace ff::featherstop {

struct CoordinateLayout {
  int wing_modes = 0;    ///< q_1 .. q_n first
  int psi = -1;          ///< index of the azimuth, -1 when prescribed
  int a_prime = -1;      ///< gimbal, -1 without
  int b_prime = -1;
  int blade_first = 0;   ///< first blade modal coordinate
  int blade_coordinates = 0;
  int n = 0;             ///< total generalized coordinates
  int inflow = -1;       ///< index in the first-order state of the induced velocity, -1 without
  int work = 0;          ///< index in the first-order state of the cumulative work
  int state_size = 0;    ///< 2 n + extra states
  std::vector<std::string> names;  ///< coordinate names in order
};

/// Everything a right-hand side evaluation can report besides x_dot (filled on request).
struct DynamicsOutputs {
  double rotor_speed = 0, rotor_acceleration = 0, azimuth = 0, collective = 0;
  std::vector<double> blade_flap;       ///< flap angle of each blade [rad] (gimbal beta_k + modal slope)
  std::vector<double> blade_lag;        ///< tip lag / (r_tip - r_root) of each blade [rad]
  std::vector<double> blade_pitch_deflection;  ///< largest |theta_f| over the stations, signed [rad]
  double tpp_longitudinal = 0, tpp_lateral = 0;  ///< fixed-frame tip-path plane (gimbal) [rad]
  Eigen::Vector3d hub_force = Eigen::Vector3d::Zero();   ///< rotor on pylon, pylon XYZ axes [N]
  Eigen::Vector3d hub_moment = Eigen::Vector3d::Zero();  ///< about the hub centre, pylon axes [N m]
  Eigen::Vector4d blade1_root = Eigen::Vector4d::Zero();  ///< flap moment, lag moment, torsion [N m], radial force [N]
  /// Rotor::load_station_radius >= 0: every blade's flap and lag bending moment there [N m] (as blade1_root's axes).
  std::vector<double> station_flap, station_lag;
  double thrust = 0, torque = 0, power = 0;  ///< aerodynamic, along the shaft / about it [N, N m, W]
  double kinetic_energy = 0, potential_energy = 0;  ///< [J]
  double nonconservative_power = 0;  ///< damping, aero, drive, brake [W]
  double prescribed_power = 0;       ///< power of the prescribed rotor speed and collective [W]
  double drive_torque = 0;           ///< free: engine + brake; prescribed: torque holding the schedule [N m]
  Eigen::VectorXd q_ddot;
};

class FeatherStopDynamics;
/// The blade modes' effective masses (eq. 53), centrifugal stiffness at the reference speed and elastic
/// stiffness and damping (eqs. 47-48, per blade) at one collective; k_blades, c_blades on the coordinates.
struct BladeModeStiffness {
  std::vector<double> effective_mass;
  Eigen::MatrixXd k_cf_ref, k_el, c_el;  // per blade, modes x modes
  Eigen::MatrixXd k_blades, c_blades;    // n x n
};
/// One evaluation's buffers in scalar type S (double, or a dual number for the Jacobian); internal.
template <class S>
struct Evaluation;

/// The mutable buffers of one user of a FeatherStopDynamics (right-hand side, Jacobian, outputs):
/// allocated once here, reused by every call, so an integrator's calls allocate nothing. One workspace
/// per thread; the system itself is const and shared.
class DynamicsWorkspace {
 public:
  explicit DynamicsWorkspace(const FeatherStopDynamics& dynamics);
  ~DynamicsWorkspace();
  DynamicsWorkspace(DynamicsWorkspace&&) noexcept;
  DynamicsWorkspace& operator=(DynamicsWorkspace&&) noexcept;
  DynamicsWorkspace(const DynamicsWorkspace&) = delete;
  DynamicsWorkspace& operator=(const DynamicsWorkspace&) = delete;

  /// A parameter of the evaluation, not of the model: added to the collective schedule [rad] (the trim's
  /// unknown when windmilling), so a trim iterates on one system instead of rebuilding it. The blade
  /// modes' elastic stiffness and damping follow it (eq. 53 and the centrifugal part taken out at the
  /// collective at t = 0), as in a system built at the offset collective.
  void set_collective_offset(double offset);
  [[nodiscard]] double collective_offset() const;

  // The operating point of a system built once for many (the stability sweep: every rotor speed, airspeed
  // and trim collective on one system): parameters of the evaluation, each as in a system built from the
  // model with that value. NaN: the model's.
  /// A constant rotor speed [rad/s] in place of the prescribed schedule: psi = Omega t, Omega_dot = 0.
  /// Throws std::logic_error on a system whose rotor speed is free (a coordinate).
  void set_rotor_speed(double omega);
  /// The airspeed U [m/s] in place of the model's flight.airspeed (blade and wing strips, interference,
  /// vane, inflow, gust timing).
  void set_airspeed(double airspeed);
  /// A constant collective [rad] in place of the schedule and the offset (its rate zero), the blade modes'
  /// stiffness and damping at it (as set_collective_offset).
  void set_collective(double collective);
  /// false: the wing-blade interference off although the model has it on (the stability trim's
  /// axisymmetric equilibrium).
  void set_interference(bool on);
  /// false: no blade airloads, as a model without airfoils (the stability's rotor derivatives: with and
  /// without the blade strips).
  void set_blade_aerodynamics(bool on);
  /// false: the swept cyclic (eqs. 143-150) and the vane oscillation (eq. 151) off, the vane's steady incidence
  /// kept: the steady condition a trim iterates on.
  void set_oscillation(bool on);

  // The excitation and attitude of a time-domain run on a system built once (the feathering limits: every gust
  // size and shape and every maneuver angle on one system; featherstop::simulate on a system).
  /// The gust (eq. 142) in place of the model's excitation.gust (Gust{}: none), met at the workspace's airspeed.
  /// Throws std::invalid_argument naming the field as validate_excitation does.
  void set_gust(const Gust& gust);
  /// The model's gust again.
  void reset_gust();
  [[nodiscard]] const Gust& gust() const;
  /// The wing and shaft angles of attack raised together by dalpha [rad], as featherstop::tilted does to a model:
  /// flight.wing_angle_of_attack (wing strips), interference.placement.angle_of_attack (the wing's upwash at the
  /// blades) and wing_pylon.conversion_angle (hub kinematics, inflow, vane, hub loads) each + dalpha. NaN: the
  /// model's (no increment).
  void set_tilt(double dalpha);
  [[nodiscard]] double tilt() const;
  /// The rigid-body modes' steady force (WingPylon::steady_force: one per wing-pylon mode, or empty: none) in place
  /// of the model's: the balance of a run's own start (simulate on a system sets it after its trim).
  void set_steady_force(const std::vector<double>& force);
  /// The model's steady force again.
  void reset_steady_force();
  /// The evaluation seen from axes accelerating upward (along -Z_F) at `up` [m/s^2]: a steady maneuver's
  /// (n - 1) g0, the rigid-body coordinates at rest in that frame. Every mass carries its apparent weight
  /// (d'Alembert): the gravity of the blade mass points and of the modes' gravity_generalized_force along Z_F is
  /// flight.gravity + up, as in a system built from a model with flight.gravity raised by `up` (the model's
  /// 0 or g0 as typed). 0: the model's. Throws std::invalid_argument when not finite.
  void set_frame_acceleration(double up);
  [[nodiscard]] double frame_acceleration() const;
  /// The gravity along Z_F the evaluation uses [m/s^2] (the model's plus the frame acceleration).
  [[nodiscard]] double gravity() const;
  /// true: the rigid-body coordinates (AirframeMode::rigid_body) held at their values, their rates and
  /// accelerations zero (as a clamped gimbal's): the other coordinates' equations are those of the model without
  /// the rigid-body modes at that state (a trim's static equilibrium: a rigid-body coordinate has none of its own).
  void set_rigid_body_held(bool held);
  [[nodiscard]] bool rigid_body_held() const;
  [[nodiscard]] double airspeed() const;
  /// The collective the evaluation uses at t [rad] (the constant one, else the schedule plus the offset).
  [[nodiscard]] double collective(double t) const;

  struct Impl;
  std::unique_ptr<Impl> impl;

 private:
  void update_stiffness();  // the blade stiffness at the collective the parameters give
};

/// The assembled system (built once from the model; const afterwards). Its equations are a fixed list
/// of subsystems (excitation, blade inertia, wing interference, blade aero, wing modes, wing aero, vane,
/// blade elastic, gimbal, drive) each adding to the generalized mass matrix and forces through one
/// interface; the blade kinematics they share are evaluated once per blade and station.
class FeatherStopDynamics {
 public:
  /// Validates the model (validate()) and precomputes the point data, foreshortening forms and the
  /// elastic blade stiffness K_el = diag(m_e omega_ref^2) - K_cf(Omega_ref).
  explicit FeatherStopDynamics(const FeatherStopModel& model);
  /// Systems built so far in this process (constructor calls, any thread): what shows that a sweep builds
  /// its system once, not once per point.
  [[nodiscard]] static long built_count();

  [[nodiscard]] const CoordinateLayout& layout() const { return layout_; }
  [[nodiscard]] const FeatherStopModel& model() const { return model_; }

  /// x_dot = f(t, x). gimbal_locked holds a', b' (their rates and accelerations zero). Returns false if
  /// a value is not finite (x_dot is then unusable). outputs may be null. Builds a workspace per call
  /// (convenient; an integrator uses the overload with a workspace).
  bool rhs(double t, const Eigen::VectorXd& x, bool gimbal_locked, Eigen::VectorXd& x_dot,
           DynamicsOutputs* outputs = nullptr) const;
  /// The same on raw arrays of layout().state_size with a reusable workspace: no heap allocation
  /// unless outputs are wanted.
  bool rhs(double t, const double* x, bool gimbal_locked, double* x_dot, DynamicsWorkspace& ws,
           DynamicsOutputs* outputs = nullptr) const;

  /// The outputs that follow from the state alone (rotor speed and azimuth, collective, blade flap, lag
  /// and elastic pitch, tip-path plane): what a state sample reports without evaluating the equations.
  void state_outputs(double t, const double* x, DynamicsOutputs& outputs) const;
  /// The same at the workspace's rotor speed and collective.
  void state_outputs(double t, const double* x, DynamicsOutputs& outputs, const DynamicsWorkspace& ws) const;

  /// Exact Jacobian d x_dot / d x (state_size x state_size) of the first-order system at (t, x), by
  /// forward-mode differentiation of the same equations (dual numbers through the kinematics, airloads,
  /// springs and the mass-matrix solve; no differences). With gimbal_locked the rows of a', b' and their
  /// rates are zero, as in rhs(). One documented approximation: a hub restraint tabulated against rotor
  /// speed is held at its value (its slope along a free rotor speed is not carried); branches (table
  /// breaks, stops, clamps) give the derivative of the side the state is on.
  [[nodiscard]] Eigen::MatrixXd jacobian(double t, const Eigen::VectorXd& x, bool gimbal_locked) const;
  /// The same into a column-major array J (leading dimension state_size) with a reusable workspace.
  /// Returns false if a value is not finite.
  bool jacobian(double t, const double* x, bool gimbal_locked, double* J, DynamicsWorkspace& ws) const;

  /// Mass matrix M(q, t) of the generalized coordinates (blade points, modal masses, shaft inertia).
  [[nodiscard]] Eigen::MatrixXd mass_matrix(double t, const Eigen::VectorXd& x) const;
  /// The same with a workspace (and its collective offset).
  [[nodiscard]] Eigen::MatrixXd mass_matrix(double t, const Eigen::VectorXd& x, DynamicsWorkspace& ws) const;

  /// A corner of the piecewise-linear collective schedule is a jump of the prescribed pitch rate: the
  /// generalized momenta of the free coordinates are continuous, so their rates jump by
  /// -M_ff^-1 (dp/d theta_c_dot) (rate_after - rate_before). Returns the state after the jump.
  /// Evaluated at the workspace's parameters (its collective offset).
  [[nodiscard]] Eigen::VectorXd collective_corner(double t, const Eigen::VectorXd& x, double rate_before,
                                                  double rate_after, bool gimbal_locked, DynamicsWorkspace& ws) const;
  /// Kinetic energy at (t, x) with the collective rate given (for the energy jump at a corner), at the workspace's
  /// parameters [J].
  [[nodiscard]] double kinetic_energy(double t, const Eigen::VectorXd& x, double collective_rate, bool gimbal_locked,
                                      DynamicsWorkspace& ws) const;

  /// Rotor azimuth, speed and acceleration at t (prescribed schedule, or the state when free).
  struct RotorMotion {
    double psi = 0, omega = 0, omega_dot = 0;
  };
  [[nodiscard]] RotorMotion rotor_motion(double t, const Eigen::VectorXd& x) const;
  /// The same at the workspace's rotor speed (set_rotor_speed).
  [[nodiscard]] RotorMotion rotor_motion(double t, const Eigen::VectorXd& x, const DynamicsWorkspace& ws) const;

  /// Effective mass m_e of each blade mode (eq. 53, blade at rest, initial collective) [kg].
  [[nodiscard]] const std::vector<double>& blade_effective_masses() const { return stiffness_.effective_mass; }
  /// Centrifugal stiffness of the blade modes at Omega_ref that the kinematics produce (per blade).
  [[nodiscard]] const Eigen::MatrixXd& blade_centrifugal_stiffness_reference() const { return stiffness_.k_cf_ref; }
  /// K_el per blade.
  [[nodiscard]] const Eigen::MatrixXd& blade_elastic_stiffness() const { return stiffness_.k_el; }
  /// Foreshortening delta at station i per unit modal coordinates: delta_i = 1/2 zeta' S_i zeta.
  [[nodiscard]] const Eigen::MatrixXd& flap_foreshortening_form(std::size_t station) const { return s_eta_[station]; }

  /// Initial state of the undeflected start (coordinates and rates zero, rotor at its initial speed).
  [[nodiscard]] Eigen::VectorXd undeflected_state() const;

  /// The runaway guard: status not_finite (a state is NaN or infinite) or runaway (an angle it watches
  /// exceeds `limit`), the message naming the coordinate; ok when neither.
  [[nodiscard]] Summary runaway(const Eigen::VectorXd& x, double t, double limit) const;
  /// The same with the outputs of rhs() at (t, x) already at hand.
  [[nodiscard]] Summary runaway(const Eigen::VectorXd& x, const DynamicsOutputs& outputs, double t,
                                double limit) const;

  struct Point {
    std::size_t station = 0;
    double mass = 0;
    double chordwise = 0;
  };
  [[nodiscard]] const std::vector<Point>& points() const { return points_; }
  /// Blade k's modal coordinates from the generalized coordinates, zeta_k = W_k q (modes x n).
  [[nodiscard]] const Eigen::MatrixXd& blade_map(std::size_t k) const { return blade_map_[k]; }
  /// Local coordinates per blade point (8 + blade modes).
  [[nodiscard]] int local_coordinates() const { return local_; }

 private:
  friend class DynamicsWorkspace;
  template <class S>
  friend struct Evaluation;
  template <class S>
  void evaluate(double t, const S* x, bool gimbal_locked, Evaluation<S>& e, bool want_outputs,
                double collective_rate_override) const;
  template <class S>
  bool finish(double t, const S* x, bool gimbal_locked, Evaluation<S>& e, DynamicsWorkspace& ws, S* x_dot) const;
  // The subsystems (featherstop_dynamics.cpp): types with `template <class S> void add(const Context<S>&,
  // Evaluation<S>&) const`, run by evaluate() in one fixed order; the blade-station ones per blade and
  // station on the kinematics they share (BladeKinematics), with an end_blade() after the blade's stations.
  enum class Scope { inputs, blade_station, system };
  template <class S>
  struct Context;
  template <class S>
  struct BladeKinematics;
  struct Excitation;        // gust, swept cyclic (eqs. 142-150)
  struct BladeInertia;      // blade mass points (eqs. 25-40, 94)
  struct WingInterference;  // the wing's upwash at the blade strips (eqs. 108-133)
  struct BladeAero;         // blade strips (eqs. 63-79)
  struct WingModes;         // wing-pylon-hub modes (eq. 93)
  struct WingAero;          // wing strips (eqs. 96-107)
  struct Vane;              // pylon vane (eqs. 151-152)
  struct BladeElastic;      // blade modal stiffness, damping (eqs. 47-48), flap stops
  struct Gimbal;            // hub restraint, stops, damper (eqs. 135-141)
  struct Drive;             // shaft, engine, brake
  template <Scope scope, class F>
  static void for_each_subsystem(F&& f);
  template <class S>
  void blade_terms(Evaluation<S>& e) const;  // the blade loop of the blade-station subsystems
  // The blade flap, lag and elastic pitch and the tip-path plane at o.azimuth.
  void blade_outputs(const double* x, DynamicsOutputs& o) const;
  void fill_outputs(const double* x, const Evaluation<double>& e, double prescribed_power, double holding_torque,
                    DynamicsOutputs& o) const;
  void station_loads(const Eigen::Ref<const Eigen::VectorXd>& q, const Evaluation<double>& e,
                     const Eigen::Vector3d& hub_centre, DynamicsOutputs& o) const;
  [[nodiscard]] Eigen::MatrixXd local_map(int blade, bool gimbal_locked) const;
  [[nodiscard]] Eigen::MatrixXd centrifugal_stiffness(double omega, double collective) const;
  [[nodiscard]] BladeModeStiffness blade_stiffness(double collective) const;

  FeatherStopModel model_;
  CoordinateLayout layout_;
  int modes_ = 0;            // blade modes per blade
  int local_ = 0;            // local coordinates per blade point: 8 + modes_
  std::vector<Point> points_;
  struct StationMass {
    double mass = 0, cg = 0, inertia = 0;  // of a station's points: sum m, cg, sum m (y - cg)^2
  };
  std::vector<StationMass> station_mass_;
  // The stations' chordwise inertia I summed with their modal torsion t (stations with mass): sum I,
  // T1 = sum I t, T2 = sum I t t' (row-major, modes_ x modes_), for the rows' identity I J1'J1 (chord_inertia_rows).
  struct ChordInertiaSums {
    double I = 0;
    std::vector<double> T1, T2;
  };
  ChordInertiaSums chord_inertia_;
  std::vector<Eigen::MatrixXd> s_eta_, s_xi_;  // per station, modes_ x modes_
  std::vector<Eigen::MatrixXd> blade_map_;     // per blade: modes_ x n (zeta_k = W_k q)
  BladeModeStiffness stiffness_;               // at the collective at t = 0
  std::vector<double> cos_k_, sin_k_;          // multiblade weights of each blade
  // Row-major local maps u_k = L_k q per blade, [unlocked, locked gimbal].
  std::vector<std::vector<double>> local_map_rows_[2];
  double tan_delta3_ = 0;
  double precone_ = 0;
};

}  // namespace ff::featherstop
