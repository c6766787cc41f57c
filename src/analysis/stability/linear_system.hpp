// Linearised feather-stop equations about a trimmed equilibrium: state Jacobian, multiblade (Coleman)
// transformation to fixed-frame coordinates, periodic residual, Floquet monodromy.
#pragma once

#include <limits>
#include <memory>

// The feather-stop coordinates of the rotor are rotating-frame ones: the gimbal a', b' and the cyclic
// blade modes (eqs. 41-43, 56-62) weight blade k by cos/sin of its position 2 pi (k-1)/N on the hub,
// and individual blade coordinates belong to one blade. The multiblade transformation writes them as
// fixed-frame tip-path-plane tilts (beta_1c, beta_1s), collective, cyclic and reactionless coordinates
// (x = T(psi) y); for an isotropic rotor in axial flow the transformed system matrix is constant.
// See docs/THEORY.md (Proprotor stability).

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/featherstop/featherstop_operating.hpp"  // operating_model
#include "core/diagnostics.hpp"
#include "core/summary.hpp"
#include "data/featherstop_model.hpp"
#include "data/stability.hpp"  // DerivativeAerodynamics, TrimSettings

namespace ff::stability {

/// Why an operating point has no result (trim not converged, equations not finite, eigen-solution failed):
/// its status goes into the point's Summary as thrown.
class PointError : public SolverError {
 public:
  PointError(Status s, const std::string& what) : SolverError(what), status(s) {}
  Status status;
};

using featherstop::operating_model;

/// The stability analysis' one system, built once for a sweep: the feather-stop system of the model at a
/// prescribed constant rotor speed and collective without excitation (operating_model), and one reusable
/// workspace. An operating point (rotor speed, airspeed), the trim's collective, the trim's interference off
/// and the rotor derivatives' blade strips off are parameters of that workspace
/// (featherstop::DynamicsWorkspace::set_*), each as in a system built from a model with that value: no model
/// copy or rebuilt system per point, per trim residual or per linearisation. Threads share the const system,
/// each on an OperatingSystem of its own (worker()).
class OperatingSystem {
 public:
  /// base: the case's model (any rotor speed mode and schedules); the system is built from
  /// operating_model(base, rotor_speed, airspeed) (which values matters only for the check of the model).
  OperatingSystem(const featherstop::FeatherStopModel& base, double rotor_speed, double airspeed);
  OperatingSystem(const OperatingSystem&) = delete;  // the workspace points at the system
  OperatingSystem& operator=(const OperatingSystem&) = delete;
  /// The same const system with a fresh workspace of its own (another thread's): not built again.
  [[nodiscard]] std::unique_ptr<OperatingSystem> worker() const;
  [[nodiscard]] const featherstop::FeatherStopDynamics& dynamics() const { return *dyn_; }
  [[nodiscard]] const featherstop::FeatherStopModel& model() const { return dyn_->model(); }
  /// The collective the system is built at (the case's at t = 0) [rad].
  [[nodiscard]] double base_collective() const { return base_collective_; }
  /// The gimbal held (locked from the start, or by its lockout at this rotor speed).
  [[nodiscard]] bool gimbal_locked(double rotor_speed) const;
  /// The workspace at the operating point with the trim's settings: interference off (axisymmetric
  /// equilibrium), blade strips on, the rigid-body coordinates held (set_rigid_body_held), the collective an
  /// offset from base_collective().
  featherstop::DynamicsWorkspace& trim_workspace(double rotor_speed, double airspeed, double collective);
  /// The workspace at the operating point for the linearisation: interference as the model has it, the
  /// collective constant at `collective`, blade strips on or off.
  featherstop::DynamicsWorkspace& linear_workspace(double rotor_speed, double airspeed, double collective,
                                                   bool blade_aerodynamics = true);

 private:
  struct Sharing {};
  OperatingSystem(const OperatingSystem& shared, Sharing);  // worker(): shared.dyn_, a workspace of its own
  featherstop::FlappingModel flapping_;  // the base's, for gimbal_locked()
  featherstop::FlappingLockout lockout_;
  std::shared_ptr<const featherstop::FeatherStopDynamics> dyn_;  // const: shared by the workers' workspaces
  featherstop::DynamicsWorkspace ws_;
  double base_collective_ = 0;
};

/// The equilibrium the linearisation is taken about.
struct Equilibrium {
  double rotor_speed = 0;               ///< [rad/s] (constant)
  double airspeed = 0;                  ///< [m/s]
  Eigen::VectorXd x;                    ///< full first-order state at t = 0 (rotating-frame coordinates)
  double collective = 0;                ///< collective at the equilibrium [rad]
  double torque = 0;                    ///< rotor holding torque at the equilibrium [N m]
  double residual = 0;                  ///< |q_ddot| at the equilibrium [SI]
  double initial_residual = 0;          ///< |q_ddot| of the undeflected start at that collective [SI]
  int iterations = 0;                   ///< Newton iterations of the coordinates at the trim collective
  int torque_evaluations = 0;           ///< collectives tried by the windmilling trim (0: not windmilling)
  bool gimbal_locked = false;
};

/// Static equilibrium of every coordinate at t = 0 with rates zero (Newton on q_ddot with the state
/// Jacobian), the collective for zero holding torque when windmilling (the rotor turning). Interference
/// is off during trim (axisymmetric equilibrium); rigid-body coordinates are held at 0 (they have no static
/// equilibrium of their own: the feathering limits' free aircraft, whose runs balance them at the start). The windmilling collective is bracketed by expanding
/// steps from the guess and found by Illinois steps (root_bracket.hpp); each collective's Newton starts
/// from the converged equilibrium of the nearest collective tried, then the undeflected state, then the
/// neighbouring point's, and last by a continuation walk in collective from the nearest converged one.
/// With no sign change seen, a second search runs inside the narrowest interval whose converged ends
/// straddle zero torque.
/// Throws SolverError, with the reason, when the coordinates' Newton does not converge or no zero-torque
/// collective exists in the search; that message gives the torque range of the converged equilibria and
/// the static stability of the one nearest zero torque (divergent, blade on a flapping stop).
/// On the sweep's system at (rotor_speed, airspeed): every collective and Newton step a parameter of its workspace.
[[nodiscard]] Equilibrium trim_equilibrium(OperatingSystem& system, double rotor_speed, double airspeed,
                                           const TrimSettings& settings);
/// The same for one model at its own rotor speed (the schedule's at t = 0) and airspeed: an operating model
/// (operating_model()) built into a system of its own.
[[nodiscard]] Equilibrium trim_equilibrium(const featherstop::FeatherStopModel& model, const TrimSettings& settings);

/// Which states of the feather-stop first-order state the linear analysis keeps: coordinates except psi
/// and a clamped gimbal, their rates, the induced velocity; not the work state.
struct StateSelection {
  std::vector<int> coordinates;   ///< indices into q
  std::vector<int> states;        ///< indices into x: coordinates, then n + coordinates, then inflow
  int inflow = -1;                ///< index into states of the induced velocity, -1 without
  [[nodiscard]] int size() const { return static_cast<int>(states.size()); }
  [[nodiscard]] int displacement_count() const { return static_cast<int>(coordinates.size()); }
};
[[nodiscard]] StateSelection select_states(const featherstop::FeatherStopDynamics& dyn, bool gimbal_locked);

/// d x_dot / d x on the selected states at (t, x). The one place the Jacobian is formed. ws: a reusable
/// workspace (and its collective offset); null: a fresh one, offset 0.
[[nodiscard]] Eigen::MatrixXd state_jacobian(const featherstop::FeatherStopDynamics& dyn, const StateSelection& sel,
                                             double t, const Eigen::VectorXd& x, bool gimbal_locked,
                                             featherstop::DynamicsWorkspace* ws = nullptr);

/// Multiblade transformation of the selected coordinates: q_rot = T(psi) q_fixed.
class MultibladeTransform {
 public:
  MultibladeTransform(const featherstop::FeatherStopDynamics& dyn, const StateSelection& sel);
  /// Names of the fixed-frame coordinates (wing modes keep their names; beta_1c, beta_1s, <mode>_0 ...).
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  /// What kind each fixed-frame coordinate is: "fixed", "collective", "cyclic_cos", "cyclic_sin",
  /// "reactionless".
  [[nodiscard]] const std::vector<std::string>& kinds() const { return kinds_; }
  /// For a cyclic_cos coordinate, the index of its sine partner (-1 otherwise).
  [[nodiscard]] const std::vector<int>& partner() const { return partner_; }
  /// T, dT/dpsi, d2T/dpsi2 (displacements).
  [[nodiscard]] Eigen::MatrixXd T(double psi, int derivative = 0) const;
  /// First-order state transform x_rot = S(psi, Omega) y and its time derivative (Omega constant).
  [[nodiscard]] Eigen::MatrixXd S(double psi, double omega) const;
  [[nodiscard]] Eigen::MatrixXd S_dot(double psi, double omega) const;
  /// A_mbc = S^-1 (A S - S_dot).
  [[nodiscard]] Eigen::MatrixXd transform(const Eigen::MatrixXd& A, double psi, double omega) const;
  /// True when some rotor coordinate is transformed (there is something rotating to transform).
  [[nodiscard]] bool rotating_coordinates() const { return rotating_; }
  /// True when the transformation leaves periodic terms by construction (N = 2 individual blades).
  [[nodiscard]] bool two_bladed() const { return two_bladed_; }

 private:
  struct Group {  // one blade mode with N individual coordinates, or one rotating cos/sin pair
    std::vector<int> rows;   // indices into the selected coordinates (rotating)
    std::vector<int> cols;   // indices into the fixed-frame coordinates
    bool pair = false;
    int blades = 0;
  };
  int n_ = 0, extra_ = 0;
  std::vector<Group> groups_;
  std::vector<int> identity_;  // coordinates that stay
  std::vector<std::string> names_, kinds_;
  std::vector<int> partner_;
  bool rotating_ = false, two_bladed_ = false;
};

/// The linearisation about an equilibrium on the sweep's system (its workspace set to the equilibrium's
/// operating point and collective before every evaluation). blade_aerodynamics false: without the blade
/// strips (the rotor derivatives' reference).
class LinearModel {
 public:
  LinearModel(OperatingSystem& system, Equilibrium eq, DerivativeAerodynamics aero = {},
              bool blade_aerodynamics = true);
  [[nodiscard]] const featherstop::FeatherStopDynamics& dynamics() const { return sys_->dynamics(); }
  /// The system's workspace at this model's point (valid until the system's workspace is set elsewhere).
  [[nodiscard]] featherstop::DynamicsWorkspace& workspace() const;
  [[nodiscard]] const StateSelection& selection() const { return sel_; }
  [[nodiscard]] const MultibladeTransform& multiblade() const { return mbc_; }
  [[nodiscard]] const Equilibrium& equilibrium() const { return eq_; }
  [[nodiscard]] double omega() const { return omega_; }
  /// Rotating-frame system matrix at time t (the base state held in rotating coordinates).
  [[nodiscard]] Eigen::MatrixXd A(double t) const;
  /// Fixed-frame (multiblade) system matrix at time t.
  [[nodiscard]] Eigen::MatrixXd A_fixed(double t) const;
  /// Mass matrix of the fixed-frame coordinates at t = 0 (T' M T).
  [[nodiscard]] Eigen::MatrixXd fixed_mass() const;
  /// Largest |x_dot| of the base state over one revolution relative to the rotor speed scale: 0 when the
  /// base state is an equilibrium of the periodic system as well.
  [[nodiscard]] double base_state_drift(int samples) const;

 private:
  OperatingSystem* sys_;
  Equilibrium eq_;
  DerivativeAerodynamics aero_;
  bool blade_aero_ = true;
  StateSelection sel_;
  MultibladeTransform mbc_;
  double omega_ = 0;
};

/// Periodic residual of the multiblade system: max_j ||A_fixed(t_j) - mean|| / ||mean|| (Frobenius) over
/// `samples` instants of one revolution; also returns the mean matrix.
struct PeriodicResidual {
  double residual = 0;
  Eigen::MatrixXd mean;
};
[[nodiscard]] PeriodicResidual periodic_residual(const LinearModel& model, int samples);

/// Floquet analysis of the rotating-frame system over one revolution: monodromy matrix by fourth-order
/// Magnus steps (exact for a constant matrix), characteristic exponents, the multiple of Omega of each
/// exponent chosen by the dominant harmonic of the fixed-frame Floquet mode, and that harmonic's vector.
struct FloquetMode {
  std::complex<double> exponent;        ///< fixed-frame characteristic exponent [1/s] (ambiguity resolved)
  std::complex<double> principal;       ///< log(multiplier) / T, imaginary part in (-Omega/2, Omega/2]
  int harmonic = 0;                     ///< multiple of Omega added
  double harmonic_share = 1;            ///< energy share of the chosen harmonic in the fixed-frame mode
  Eigen::VectorXcd shape;               ///< fixed-frame state vector of the chosen harmonic
};
struct FloquetResult {
  Eigen::MatrixXd monodromy;  ///< Phi = Phi_B Phi_A (the eigen-solution uses the two factors, not this product)
  std::vector<FloquetMode> modes;
  int steps = 0;
};
[[nodiscard]] FloquetResult floquet(const LinearModel& model, int steps_per_revolution);

/// Eigen-solution of the monodromy matrix Phi = Phi_B Phi_A from its two half-period factors, without forming
/// the product (the periodic or block-cyclic eigenvalue problem): C = [[0, Phi_B], [Phi_A, 0]] has the eigenvalues
/// +-lambda, lambda^2 = mu, and C [x; y] = lambda [x; y] means Phi_A x = lambda y, Phi_B y = lambda x, so x is an
/// eigenvector of Phi. A multiplier's absolute error is then about 2 |lambda| eps max(||Phi_A||, ||Phi_B||)
/// rather than eps ||Phi|| (docs/THEORY.md, Floquet).
struct PeriodicEigen {
  Eigen::VectorXcd multipliers;  ///< mu_i = -lambda_i lambda_i' of each pair (lambda_i' ~ -lambda_i): m of them
  Eigen::VectorXcd roots;        ///< the pair's member kept: the larger real part (a tie: the larger imaginary)
  Eigen::MatrixXcd x, y;         ///< Phi_A x_i ~ lambda_i y_i, Phi_B y_i ~ lambda_i x_i; x_i of unit 2-norm
  double half_norm = 0;          ///< max |coefficient| of Phi_A and Phi_B
};
[[nodiscard]] PeriodicEigen periodic_eigen(const Eigen::MatrixXd& phi_a, const Eigen::MatrixXd& phi_b);

}  // namespace ff::stability
