// The one step from a stability case as read (data/stability_case.hpp) to its model: the feather-stop model,
// then the derivative rotor aerodynamics on its wing-pylon modes.
#pragma once

#include <functional>

#include <Eigen/Dense>

#include "data/stability_case.hpp"

namespace ff::stability {

/// Assembles the feather-stop model (featherstop::assemble) and, for derivative rotor aerodynamics, checks
/// the table against the wing-pylon modes and sets the quasi-steady law (blade strips off). Throws
/// ff::InputError listing every problem.
void assemble(StabilityCase& c);

/// The stability analysis of an assembled case (stability::run on its model with `options`, the case's or
/// with a progress callback; its rotor speeds on `jobs` threads) and the rotor summary at the flight density and
/// the sweep's rotor speeds.
[[nodiscard]] StabilityResult run_case(const StabilityCase& c, const StabilityOptions& options, int jobs = 1);

/// The quasi-steady law of derivative rotor aerodynamics at a fixed advance ratio: K = q K_hat,
/// C = (q / U) C_hat, q = rho U^2 / 2 (K_hat [m], C_hat [m^2]: the table's stiffness_per_q, damping_per_q).
[[nodiscard]] std::function<DerivativeAerodynamics(double rotor_speed, double airspeed)> quasi_steady_derivative_law(
    const Eigen::MatrixXd& stiffness_per_q, const Eigen::MatrixXd& damping_per_q, double density);

}  // namespace ff::stability
