// Rotor aerodynamic derivatives (report section I.B.1, the H_alpha, H_alpha-dot family): generalized
// forces of the blade-strip airloads on the wing-pylon coordinates per unit coordinate and rate.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "analysis/stability/linear_system.hpp"
#include "data/featherstop_model.hpp"

namespace ff::stability {

/// Q_aero = -(K q + C q_dot) on the wing-pylon modes, the rotor coordinates (gimbal, blade modes) held at
/// their equilibrium. For a pylon whose modes are pure pitch and yaw about the conversion axis (the
/// classical whirl-flutter model) these are the pitch/yaw moment derivatives about the pivot, i.e.
/// M_theta, M_theta-dot, ... including the hub-force arm (H_alpha times the mast length).
struct RotorDerivatives {
  std::vector<std::string> coordinates;  ///< wing-pylon mode names
  Eigen::MatrixXd stiffness;             ///< K [N/m: generalized force per modal coordinate, a length]
  Eigen::MatrixXd damping;               ///< C [N s/m]
  double dynamic_pressure = 0;           ///< q = rho U^2 / 2 [Pa]
  double collective = 0;                 ///< trim collective [rad]
  /// K / q [m] and C U / q [m^2]: the forms the derivative input of a stability case takes.
  [[nodiscard]] Eigen::MatrixXd stiffness_per_q() const;
  [[nodiscard]] Eigen::MatrixXd damping_per_q(double airspeed) const;
};

/// Derivatives at a rotor speed and airspeed: the trimmed linearisation with the rotor's airloads minus
/// the one without them (same state, the wing strips' airloads cancel), times the mass matrix.
[[nodiscard]] RotorDerivatives rotor_derivatives(const featherstop::FeatherStopModel& base, double rotor_speed,
                                                 double airspeed, const TrimSettings& trim);

/// The same about an equilibrium already found on the sweep's system (with and without the blade strips:
/// a parameter of its workspace).
[[nodiscard]] RotorDerivatives rotor_derivatives(OperatingSystem& system, const Equilibrium& eq);

}  // namespace ff::stability
