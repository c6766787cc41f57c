// State-space response method: the model with Theodorsen strip aerodynamics in the time domain, R. T. Jones'
// Wagner lag states (eq. 215) and Sears-Sparks Kussner lag states for the gust, stepped exactly in time.
#pragma once

#include <Eigen/Dense>

#include "analysis/response/response_system.hpp"
#include "data/gust.hpp"  // StateSpaceOptions

namespace ff::analysis {

/// x' = A x + B u, y = C x (+ D u). States: q, q', then 2 Wagner lag states per strip (wagner_lag), then 2
/// Kussner lag states per gust strip (kussner_lag and a gust). Inputs as SampledInputs (gust strips, forces).
/// Outputs: q (the first n rows), then the system's output channels.
struct LinearStateSpace {
  Eigen::MatrixXd a, b, c, d;
  int coordinates = 0;  ///< n
  int gust_inputs = 0;
};

/// Per strip (semichord b, axis a, width dY, sweep L, slope ratio r = a_s / 2 pi; h down, alpha nose up):
///   lift up  L = pi rho b^2 (h'' + V alpha' - b a alpha'') + 2 pi rho V^2 b r y,
///   moment   M = pi rho b^2 (b a h'' - V b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'') + b (1/2 + a) 2 pi rho V^2 b r y,
/// both times cos(L) dY; y is the Wagner-lagged three-quarter-chord angle w_3/4 / V = alpha + (h' + b (1/2 - a)
/// alpha') / V (lag_state_space(jones_wagner())), plus the Kussner-lagged gust angle (gust factor) w_g / V.
/// Structural damping: each in-vacuo mode j gets the viscous equivalent of its hysteretic damping at omega_j.
/// Throws std::invalid_argument for an invalid system or a force input of the wrong size.
[[nodiscard]] LinearStateSpace build_state_space(const ResponseSystem& s, const Excitation& e, const StateSpaceOptions& o);

/// exp(M) by scaling and squaring with a degree-13 Pade approximant (Higham 2005).
[[nodiscard]] Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& m);

/// Exact response for inputs linear between samples (first-order hold by the matrix exponential of the
/// augmented system), from rest. Returns y (rows of C) at every sample.
[[nodiscard]] Eigen::MatrixXd simulate(const LinearStateSpace& ss, const Eigen::MatrixXd& inputs, double dt);

/// The same step once discretised: x_{k+1} = phi x_k + g1 u_k + g2 (u_{k+1} - u_k), y_k = C x_k + D u_k, for
/// several input histories on the same grid.
struct DiscreteStateSpace {
  Eigen::MatrixXd phi, g1, g2, c, d;
  double dt = 0.0;
};
[[nodiscard]] DiscreteStateSpace discretize(const LinearStateSpace& ss, double dt);
[[nodiscard]] Eigen::MatrixXd simulate(const DiscreteStateSpace& ds, const Eigen::MatrixXd& inputs);

/// Steady-state gain -C A^-1 B (+ D): outputs per unit constant input. Throws ff::SolverError when A is singular
/// (a rigid-body freedom without aerodynamic stiffness).
[[nodiscard]] Eigen::MatrixXd steady_state_gain(const LinearStateSpace& ss);

/// The whole method: build, sample, simulate.
[[nodiscard]] ResponseHistory state_space_response(const ResponseSystem& s, const Excitation& e, const TimeGrid& g,
                                                   const StateSpaceOptions& o = {});

}  // namespace ff::analysis
