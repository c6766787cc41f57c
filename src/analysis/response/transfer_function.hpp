// Transfer-function response method of DFAL18 (eqs. 193-213): residues at the roots of the flutter solution,
// root truncation (cutoff frequency, pole-zero pairs), finite-difference marching (eq. 210), steady-state gain (eq. 211).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/response/response_system.hpp"
#include "data/gust.hpp"  // RootSource, TransferFunctionOptions

namespace ff::analysis {

/// One root's contribution, per output channel c and input j (eq. 209 generalised):
///   second order  Y(s) = (n1 s + n0) / (s^2 + d1 s + d0) U(s),   first order  Y(s) = n0 / (s - pole) U(s).
struct ModalTerm {
  std::complex<double> pole;  ///< p = -zeta omega + i omega_d (upper half plane), or real
  bool first_order = false;
  double d0 = 0.0, d1 = 0.0;  ///< omega^2 and 2 zeta omega
  double frequency = 0.0;     ///< [rad/s] |p| (second order)
  double damping = 0.0;       ///< damping ratio zeta (or, k-method: -g/2 or eq. 213)
  double g = 0.0;             ///< k-method required damping g at the matched point (k_method only)
  double k = 0.0;             ///< reduced frequency of the root
  std::string name;
  Eigen::MatrixXd n0, n1;     ///< channels x inputs
  /// The march's form of the term (build_transfer_function, after the pole-zero test): the input combinations
  /// spanning the rows of the active numerators [n0; n1] (inputs x rank, rank <= 2) and those numerators times
  /// them (channels x rank); rank 0 when no channel keeps the term.
  Eigen::MatrixXd march_inputs, march_n0, march_n1;
};

/// The retained roots and, per channel, which of them survive the pole-zero test.
struct TransferFunction {
  RootSource source = RootSource::pk;
  std::vector<ModalTerm> terms;
  /// active(c, t): term t contributes to channel c (false when, for every input, a zero of channel c cancels it).
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> active;
  int dropped_above_cutoff = 0;
  int cancelled_pairs = 0;          ///< (channel, term) pairs removed by the pole-zero test
  int channels = 0;                 ///< n coordinates then the system's output channels
  int inputs = 0;
  std::vector<std::string> notes;   ///< what was assumed or skipped (e.g. roots that did not match the speed)
};

/// Builds the transfer function of every channel (q, then the system's outputs) for the given quasi-steady
/// input forces (n x n_in, quasi_steady_input_forces()). The pole-zero test drops a root from a channel when, for
/// every input, a zero lies within pole_zero_tolerance times the root's distance to its nearest other pole (|p| at
/// most): then the dropped residue is small and the others change by at most that fraction. Throws std::invalid_argument for bad options, ff::SolverError when an eigen-solution fails.
[[nodiscard]] TransferFunction build_transfer_function(const ResponseSystem& s, const Eigen::MatrixXd& input_forces,
                                                       const TransferFunctionOptions& o = {});

/// Eq. 211: the steady-state gain p(0)/q(0) of every channel per unit input (channels x inputs).
/// A first-order root at p = 0 (a free rigid-body coordinate) has no steady state: throws ff::SolverError.
[[nodiscard]] Eigen::MatrixXd steady_state_gain(const TransferFunction& tf);

/// Finite zeros of sum_t (n1 s + n0)/(s^2 + d1 s + d0) (one channel, one input), from the Rosenbrock pencil.
[[nodiscard]] std::vector<std::complex<double>> transfer_zeros(const std::vector<ModalTerm>& terms, int channel, int input);

/// The pole-zero test of one channel and input without computing the zeros, where it is decided exactly: per
/// term 1 when a zero of the transfer function lies within reach[t] of the term's pole, 0 when none does, -1
/// when the bound cannot tell (the zeros are then computed by transfer_zeros). Needs every term in the form the
/// builders give (first-order poles real, second-order poles p in the upper half plane with d0 = |p|^2 and
/// d1 = -2 Re p); otherwise every entry is -1.
[[nodiscard]] std::vector<int> zeros_within_reach(const std::vector<ModalTerm>& terms, int channel, int input,
                                                  const std::vector<double>& reach);

/// Eq. 210 (Newmark's average-acceleration rule, see docs) for z'' + d1 z' + d0 z = u from rest, per term and
/// input, then y = n0 z + n1 z'. First-order terms by the trapezoidal rule. inputs: n_in x steps samples. The
/// terms as build_transfer_function gives them (each with its march form; std::invalid_argument otherwise).
[[nodiscard]] Eigen::MatrixXd march_transfer_function(const TransferFunction& tf, const Eigen::MatrixXd& inputs, double dt);

/// One scalar second-order march of eq. 210: returns z and z' at every sample for z'' + d1 z' + d0 z = n0 u.
void march_eq210(double n0, double d0, double d1, const Eigen::RowVectorXd& u, double dt, Eigen::RowVectorXd& z,
                 Eigen::RowVectorXd& zdot);

/// Eq. 213 (Frueh and Miller): response damping ratio from the k-method g, the frequency omega and its slope
/// d omega / d V at the speed V: zeta = -(1/2) (1 - (V / omega) d omega / dV) g (see docs for the sign).
[[nodiscard]] double frueh_miller_damping(double g, double omega, double domega_dv, double speed);

/// The whole method: build, sample, march.
[[nodiscard]] ResponseHistory transfer_function_response(const ResponseSystem& s, const Excitation& e, const TimeGrid& g,
                                                         const TransferFunctionOptions& o = {});

/// Oscillatory roots of the p-k equations at the system's speed: every elastic root tracked from its in-vacuo
/// mode by solve_pk_method over a ladder of speeds up to V (aperiodic points are left out).
struct PkRoot {
  std::complex<double> p;
  double k = 0.0;
  std::string name;
};
[[nodiscard]] std::vector<PkRoot> pk_roots_at_speed(const ResponseSystem& s);

}  // namespace ff::analysis
