#include "analysis/stability/rotor_derivatives.hpp"

#include <stdexcept>

namespace ff::stability {

Eigen::MatrixXd RotorDerivatives::stiffness_per_q() const {
  return dynamic_pressure > 0.0 ? Eigen::MatrixXd(stiffness / dynamic_pressure) : Eigen::MatrixXd(stiffness * 0.0);
}

Eigen::MatrixXd RotorDerivatives::damping_per_q(double airspeed) const {
  return dynamic_pressure > 0.0 ? Eigen::MatrixXd(damping * airspeed / dynamic_pressure) : Eigen::MatrixXd(damping * 0.0);
}

RotorDerivatives rotor_derivatives(const featherstop::FeatherStopModel& base, double omega, double U,
                                   const TrimSettings& trim) {
  if (base.wing_pylon.modes.empty()) throw std::invalid_argument("rotor derivatives: the model has no wing-pylon modes");
  OperatingSystem system(base, omega, U);
  return rotor_derivatives(system, trim_equilibrium(system, omega, U, trim));
}

RotorDerivatives rotor_derivatives(OperatingSystem& system, const Equilibrium& eq) {
  const auto& base = system.model();
  const int nw = static_cast<int>(base.wing_pylon.modes.size());
  if (nw == 0) throw std::invalid_argument("rotor derivatives: the model has no wing-pylon modes");
  const double U = eq.airspeed;
  const LinearModel with(system, eq), without(system, eq, {}, false);  // without: no blade strips
  const Eigen::MatrixXd a1 = with.A(0.0), a0 = without.A(0.0);
  const auto& sel = with.selection();
  const int n = sel.displacement_count();
  const Eigen::MatrixXd M = with.dynamics().mass_matrix(0.0, eq.x, with.workspace());
  Eigen::MatrixXd Ms(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      Ms(i, j) = M(sel.coordinates[static_cast<std::size_t>(i)], sel.coordinates[static_cast<std::size_t>(j)]);
  // M q_ddot = Q: dQ/dq = M d(q_ddot)/dq (M has no aerodynamic part).
  const Eigen::MatrixXd dq = Ms * (a1 - a0).block(n, 0, n, n), dqd = Ms * (a1 - a0).block(n, n, n, n);
  RotorDerivatives d;
  d.stiffness = -dq.topLeftCorner(nw, nw);
  d.damping = -dqd.topLeftCorner(nw, nw);
  d.dynamic_pressure = 0.5 * base.flight.density * U * U;
  d.collective = eq.collective;
  for (int i = 0; i < nw; ++i) {
    const auto& m = base.wing_pylon.modes[static_cast<std::size_t>(i)];
    d.coordinates.push_back("q" + std::to_string(i + 1) + (m.name.empty() ? "" : " (" + m.name + ")"));
  }
  return d;
}

}  // namespace ff::stability
