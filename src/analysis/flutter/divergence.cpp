// Divergence eigenproblem, symmetrised by the Cholesky factor of the stiffness.
#include "analysis/flutter/divergence.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/eigen_solvers.hpp"

namespace ff::analysis {
namespace {
// An eigenvalue nu = 1/q is real when |Im nu| <= this * |nu|: A_s has real coefficients, so a real
// eigenvalue carries only round-off in its imaginary part.
constexpr double kRealTol = 1e-8;
// Positive eigenvalues below this fraction of the norm of L^-1 A_s L^-T are round-off, not divergence: a
// strip with lift but no moment about its axis makes the matrix nilpotent in its (h, alpha) pair, and a
// Jordan pair perturbed by round-off eps splits by sqrt(eps) ~ 1e-8 (seen as q_D = 1e15 Pa "divergence" of
// a swept wing without the bending-slope term, test FlutterSwept.ForwardSweptBendingDivergence).
constexpr double kRoundOffTol = 1e-7;
}  // namespace

DivergenceResult solve_divergence(const FlutterModel& model, double density) {
  DivergenceResult r;
  const Eigen::LLT<Eigen::MatrixXd> llt(model.stiffness());
  if (llt.info() != Eigen::Success) {
    r.summary = {Status::singular,
                 "divergence: the stiffness matrix is not positive definite (rigid-body modes): constrain the model", {}};
    return r;
  }
  // K = L L^T, y = L^T x:  L^-1 A_s L^-T y = (1/q) y
  const Eigen::MatrixXd l_inv_a = llt.matrixL().solve(model.steady_aero_matrix());
  const Eigen::MatrixXd b = llt.matrixL().solve(l_inv_a.transpose()).transpose();
  RealEigenSolve es(EigenBackend::eigen);  // instantiated once, in core/eigen_solvers.cpp
  r.summary.counters.iterations = 1;
  if (!es.compute(b, true)) {
    r.summary = {Status::not_converged, "divergence: real QR did not converge", {1}};
    return r;
  }
  const double scale = std::max({es.eigenvalues().cwiseAbs().maxCoeff(), kRoundOffTol / kRealTol * b.norm(), 1e-300});
  Eigen::Index best = -1;
  for (Eigen::Index j = 0; j < b.rows(); ++j) {
    const auto nu = es.eigenvalues()(j);
    if (std::abs(nu.imag()) > kRealTol * std::abs(nu) || nu.real() <= kRealTol * scale) continue;
    r.dynamic_pressures.push_back(1.0 / nu.real());
    if (best < 0 || nu.real() > es.eigenvalues()(best).real()) best = j;
  }
  std::sort(r.dynamic_pressures.begin(), r.dynamic_pressures.end());
  if (best < 0) {
    r.summary.message = "divergence: no positive real eigenvalue (no divergence)";
    return r;
  }
  r.found = true;
  r.dynamic_pressure = 1.0 / es.eigenvalues()(best).real();
  if (density > 0.0) r.velocity = std::sqrt(2.0 * r.dynamic_pressure / density);
  const Eigen::VectorXd y = es.eigenvectors().col(best).real();
  r.shape = llt.matrixU().solve(y);
  Eigen::Index at = 0;
  r.shape.cwiseAbs().maxCoeff(&at);
  r.shape /= r.shape(at);
  r.summary.message = fmt::format("divergence at q = {:.6g} Pa", r.dynamic_pressure);
  return r;
}

}  // namespace ff::analysis
