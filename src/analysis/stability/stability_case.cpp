// Assembly of a stability case read from a case file.
#include "analysis/stability/stability_case.hpp"

#include <fmt/format.h>

#include "analysis/featherstop/featherstop_case.hpp"
#include "analysis/stability/stability_analysis.hpp"
#include "assembly/rotor_summary.hpp"
#include "core/diagnostics.hpp"

namespace ff::stability {

void assemble(StabilityCase& c) {
  featherstop::assemble(c.featherstop);
  if (c.rotor_aerodynamics != "derivatives") return;
  auto& model = c.featherstop.model;
  const auto& file = c.featherstop.inputs.file;
  const auto& d = c.derivatives;
  const int nw = static_cast<int>(model.wing_pylon.modes.size());
  std::vector<InputIssue> issues;
  for (std::size_t i = 0; i < d.row.size(); ++i)
    if (d.row[i] >= nw || d.col[i] >= nw)
      issues.push_back({file, d.line[i], "stability.derivatives",
                        fmt::format("row and column between 1 and the {} wing-pylon modes", nw),
                        fmt::format("row {}, column {}", d.row[i] + 1, d.col[i] + 1)});
  if (nw == 0)
    issues.push_back({file, c.stability_line, "stability.rotor_aerodynamics",
                      "wing-pylon modes for derivative rotor aerodynamics", "none"});
  if (!issues.empty()) throw InputError(issues);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(nw, nw), cm = Eigen::MatrixXd::Zero(nw, nw);
  for (std::size_t i = 0; i < d.row.size(); ++i) {
    k(d.row[i], d.col[i]) += d.k[i];
    cm(d.row[i], d.col[i]) += d.c[i];
  }
  c.options.derivative_law = quasi_steady_derivative_law(k, cm, model.flight.density);
  model.rotor.airfoils = nullptr;  // no blade strips: the derivatives are the rotor's aerodynamics
  c.notes.push_back("rotor aerodynamics from the derivatives table (blade strips off)");
}

std::function<DerivativeAerodynamics(double, double)> quasi_steady_derivative_law(const Eigen::MatrixXd& stiffness_per_q,
                                                                              const Eigen::MatrixXd& damping_per_q,
                                                                              double density) {
  // Quasi-steady scaling at a fixed advance ratio: K = q K_hat, C = (q / U) C_hat, q = rho U^2 / 2.
  return [k = stiffness_per_q, cm = damping_per_q, rho = density](double, double U) {
    DerivativeAerodynamics a;
    a.enabled = true;
    a.stiffness = 0.5 * rho * U * U * k;
    a.damping = 0.5 * rho * U * cm;
    return a;
  };
}

StabilityResult run_case(const StabilityCase& c, const StabilityOptions& options, int jobs) {
  auto result = run(c.featherstop.model, options, jobs);
  if (c.featherstop.inputs.rotor)
    result.rotor_summary =
        assembly::rotor_summary(*c.featherstop.inputs.rotor, c.featherstop.model.flight.density, options.rotor_speeds);
  return result;
}

}  // namespace ff::stability
