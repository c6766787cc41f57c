#include "analysis/stability/linear_system.hpp"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "analysis/stability/root_bracket.hpp"
#include "core/diagnostics.hpp"
#include "core/eigen_solvers.hpp"
#include "core/units.hpp"

namespace ff::stability {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using featherstop::FeatherStopDynamics;
using featherstop::FeatherStopModel;

namespace {

double twist_at(const featherstop::Rotor& r, double radius) {
  const auto& s = r.stations;
  if (s.empty()) return 0.0;
  if (radius <= s.front().radius) return s.front().twist;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (radius <= s[i].radius) {
      const double f = (radius - s[i - 1].radius) / (s[i].radius - s[i - 1].radius);
      return s[i - 1].twist + f * (s[i].twist - s[i - 1].twist);
    }
  return s.back().twist;
}

// A selection's states from its coordinates: the displacements, their rates, then the inflow where it is modelled.
void add_states(StateSelection& s, const featherstop::CoordinateLayout& L) {
  for (int c : s.coordinates) s.states.push_back(c);
  for (int c : s.coordinates) s.states.push_back(L.n + c);
  if (L.inflow >= 0) {
    s.inflow = static_cast<int>(s.states.size());
    s.states.push_back(L.inflow);
  }
}

struct InnerTrim {
  VectorXd x;
  double torque = 0, residual = 0, initial_residual = 0;
  int iterations = 0;
  bool converged = false;
  [[nodiscard]] std::string failure() const {
    return fmt::format("static equilibrium not converged: |q_ddot| {:.3e} (undeflected {:.3e}) after {} Newton iterations",
                       residual, initial_residual, iterations);
  }
};

// The trim's unknowns: select_states' less the rigid-body coordinates, which the trim holds (the workspace's
// set_rigid_body_held: a rigid-body coordinate has no static equilibrium of its own; a feather-stop run balances its
// loads at the start).
StateSelection trim_states(const FeatherStopDynamics& dyn, bool locked) {
  StateSelection all = select_states(dyn, locked);
  const auto& modes = dyn.model().wing_pylon.modes;
  auto rigid = [&](int c) { return c < static_cast<int>(modes.size()) && modes[static_cast<std::size_t>(c)].rigid_body; };
  if (std::none_of(all.coordinates.begin(), all.coordinates.end(), rigid)) return all;
  StateSelection s;
  for (int c : all.coordinates)
    if (!rigid(c)) s.coordinates.push_back(c);
  const auto& L = dyn.layout();
  add_states(s, L);
  return s;
}

// The trim at one operating point on the sweep's system: interference off (axisymmetric equilibrium), the rigid-body
// coordinates held, every collective tried a parameter of the system's workspace (an offset from the system's), not
// a rebuilt model.
struct TrimSystem {
  TrimSystem(OperatingSystem& s, double rotor_speed, double airspeed)
      : sys(s), dyn(s.dynamics()), omega(rotor_speed), U(airspeed), locked(s.gimbal_locked(rotor_speed)),
        sel(trim_states(dyn, locked)) {}
  featherstop::DynamicsWorkspace& at(double c) { return sys.trim_workspace(omega, U, c); }
  OperatingSystem& sys;
  const FeatherStopDynamics& dyn;
  const double omega, U;
  const bool locked;
  const StateSelection sel;
};

// Newton on q_ddot = 0 (and the induced-velocity rate) over the selected coordinates at t = 0, at the
// collective c. start: a neighbouring equilibrium's state (continuation), else the undeflected state.
InnerTrim solve_coordinates(TrimSystem& sys, double c, const TrimSettings& s, const VectorXd* start = nullptr) {
  featherstop::DynamicsWorkspace& ws = sys.at(c);
  const FeatherStopDynamics& dyn = sys.dyn;
  const bool locked = sys.locked;
  const StateSelection& sel = sys.sel;
  const int nc = sel.displacement_count();
  const int nu = nc + (sel.inflow >= 0 ? 1 : 0);
  InnerTrim r;
  r.x = dyn.undeflected_state();
  VectorXd xd(dyn.layout().state_size);
  auto residual = [&](const VectorXd& x, featherstop::DynamicsOutputs* o) {
    if (!dyn.rhs(0.0, x.data(), locked, xd.data(), ws, o))
      throw PointError(Status::not_finite, "stability trim: the equations of motion are not finite");
    VectorXd res(nu);
    for (int k = 0; k < nc; ++k) res(k) = xd(sel.states[static_cast<std::size_t>(nc + k)]);
    if (sel.inflow >= 0) res(nc) = xd(sel.states[static_cast<std::size_t>(sel.inflow)]);
    return res;
  };
  std::vector<int> unknown_states;  // selected-state indices that are unknowns
  for (int k = 0; k < nc; ++k) unknown_states.push_back(k);
  if (sel.inflow >= 0) unknown_states.push_back(sel.inflow);
  std::vector<int> residual_states;
  for (int k = 0; k < nc; ++k) residual_states.push_back(nc + k);
  if (sel.inflow >= 0) residual_states.push_back(sel.inflow);
  VectorXd res = residual(r.x, nullptr);
  r.initial_residual = res.norm();
  if (start != nullptr && start->size() == r.x.size()) {
    r.x = *start;
    res = residual(r.x, nullptr);
  }
  bool step_met = nu == 0;
  for (int it = 0; it < s.max_iterations && nu > 0; ++it) {
    const MatrixXd J = state_jacobian(dyn, sel, 0.0, r.x, locked, &ws);
    MatrixXd Jr(nu, nu);
    for (int a = 0; a < nu; ++a)
      for (int b = 0; b < nu; ++b)
        Jr(a, b) = J(residual_states[static_cast<std::size_t>(a)], unknown_states[static_cast<std::size_t>(b)]);
    const VectorXd dz = Jr.fullPivLu().solve(-res);
    double step = 1.0;
    VectorXd xn = r.x;
    for (int k = 0; k < nu; ++k) xn(sel.states[static_cast<std::size_t>(unknown_states[static_cast<std::size_t>(k)])]) += dz(k);
    VectorXd rn = residual(xn, nullptr);
    while (!(rn.norm() <= res.norm()) && step > 1e-3) {  // backtracking
      step *= 0.5;
      xn = r.x;
      for (int k = 0; k < nu; ++k)
        xn(sel.states[static_cast<std::size_t>(unknown_states[static_cast<std::size_t>(k)])]) += step * dz(k);
      rn = residual(xn, nullptr);
    }
    r.x = xn;
    res = rn;
    r.iterations = it + 1;
    double zn = 0;
    for (int k = 0; k < nu; ++k) zn = std::max(zn, std::abs(r.x(sel.states[static_cast<std::size_t>(unknown_states[static_cast<std::size_t>(k)])])));
    if (step * dz.lpNorm<Eigen::Infinity>() <= s.tolerance * std::max(1.0, zn)) {
      step_met = true;
      break;
    }
  }
  featherstop::DynamicsOutputs o;
  res = residual(r.x, &o);
  r.residual = res.norm();
  r.torque = -o.drive_torque;  // torque the rotor absorbs at the held speed (negative: it drives)
  if (!std::isfinite(r.residual)) throw PointError(Status::not_finite, "stability trim: no static equilibrium (residual not finite)");
  r.converged = step_met && (r.residual <= s.residual_reduction * r.initial_residual || r.residual <= 1e-10);
  return r;
}

}  // namespace

OperatingSystem::OperatingSystem(const FeatherStopModel& base, double rotor_speed, double airspeed)
    : flapping_(base.rotor.flapping),
      lockout_(base.rotor.gimbal.lockout),
      dyn_(std::make_shared<const featherstop::FeatherStopDynamics>(operating_model(base, rotor_speed, airspeed))),
      ws_(*dyn_),
      base_collective_(dyn_->model().rotor.controls.collective.value(0.0)) {}

OperatingSystem::OperatingSystem(const OperatingSystem& shared, Sharing)
    : flapping_(shared.flapping_),
      lockout_(shared.lockout_),
      dyn_(shared.dyn_),
      ws_(*dyn_),
      base_collective_(shared.base_collective_) {}

std::unique_ptr<OperatingSystem> OperatingSystem::worker() const {
  return std::unique_ptr<OperatingSystem>(new OperatingSystem(*this, Sharing{}));
}

bool OperatingSystem::gimbal_locked(double rotor_speed) const {
  return featherstop::gimbal_locked_at(flapping_, lockout_, rotor_speed);
}

featherstop::DynamicsWorkspace& OperatingSystem::trim_workspace(double rotor_speed, double airspeed, double collective) {
  ws_.set_rotor_speed(rotor_speed);
  ws_.set_airspeed(airspeed);
  ws_.set_interference(false);
  ws_.set_blade_aerodynamics(true);
  ws_.set_rigid_body_held(true);
  ws_.set_collective(std::nan(""));
  ws_.set_collective_offset(collective - base_collective_);
  return ws_;
}

featherstop::DynamicsWorkspace& OperatingSystem::linear_workspace(double rotor_speed, double airspeed, double collective,
                                                                  bool blade_aerodynamics) {
  ws_.set_rotor_speed(rotor_speed);
  ws_.set_airspeed(airspeed);
  ws_.set_interference(true);
  ws_.set_blade_aerodynamics(blade_aerodynamics);
  ws_.set_rigid_body_held(false);
  ws_.set_collective(collective);  // in place of the schedule and the offset
  return ws_;
}

namespace {

// Static stability of an equilibrium: the sign of det(-d q_ddot / d q) over the coordinates (rates zero),
// and the largest blade flap |beta_k| = |a' cos psi_k + b' sin psi_k| at t = 0 against the gimbal's stops.
std::string static_state(TrimSystem& sys, double c, const VectorXd& x) {
  featherstop::DynamicsWorkspace& ws = sys.at(c);
  const FeatherStopDynamics& dyn = sys.dyn;
  const FeatherStopModel& base = dyn.model();
  const bool locked = sys.locked;
  const StateSelection& sel = sys.sel;
  const int nc = sel.displacement_count();
  std::string out;
  if (nc > 0) {
    const MatrixXd J = state_jacobian(dyn, sel, 0.0, x, locked, &ws);
    // det(s I - A) at s = 0 is det(-d q_ddot/d q) (rates zero); the polynomial grows without bound, so a
    // negative value means a real root s > 0 in the coordinates' frame (rotating coordinates included).
    const double d = (-J.block(nc, 0, nc, nc)).determinant();
    out = d < 0.0 ? "statically divergent (det(-d q_ddot/d q) < 0: a real root s > 0 in the coordinates' frame)"
                  : "no static divergence (det(-d q_ddot/d q) > 0)";
  }
  const auto& L = dyn.layout();
  const auto& g = base.rotor.gimbal;
  if (L.a_prime >= 0 && g.has_stops && !locked) {
    const int nb = base.rotor.blade_count;
    double beta = 0;
    for (int k = 0; k < nb; ++k) {
      const double psi = 2.0 * kPi * k / nb;
      const double b = x(L.a_prime) * std::cos(psi) + x(L.b_prime) * std::sin(psi);
      if (std::abs(b) > std::abs(beta)) beta = b;
    }
    const bool on = beta < g.stops.lower || beta > g.stops.upper;
    out += fmt::format(", largest blade flap {:.2f} deg ({} the stops at {:.1f} / {:.1f} deg)", beta / kDegToRad,
                       on ? "beyond" : "inside", g.stops.lower / kDegToRad, g.stops.upper / kDegToRad);
  }
  return out;
}

}  // namespace

Equilibrium trim_equilibrium(const FeatherStopModel& model, const TrimSettings& settings) {
  const double omega = model.rotor.speed.schedule.value(0.0), U = model.flight.airspeed;
  OperatingSystem system(model, omega, U);
  return trim_equilibrium(system, omega, U, settings);
}

Equilibrium trim_equilibrium(OperatingSystem& system, double omega, double airspeed, const TrimSettings& settings) {
  const FeatherStopModel& model = system.model();
  const bool aero = model.flight.density > 0.0 && model.rotor.airfoils != nullptr;
  const bool wind = settings.windmilling && aero && (omega > 0.0 || airspeed > 0.0);
  Equilibrium eq;
  eq.rotor_speed = omega;
  eq.airspeed = airspeed;
  eq.gimbal_locked = system.gimbal_locked(omega);
  double c = system.base_collective();
  InnerTrim in;
  const std::string where = fmt::format("{:.2f} rpm, {:.3f} m/s", omega / kRpmToRadPerSec, airspeed);
  const VectorXd* neighbour = settings.continuation && settings.start_state.size() > 0 ? &settings.start_state : nullptr;
  TrimSystem sys(system, omega, airspeed);  // every collective below is a parameter of the system's workspace
  if (!wind) {
    in = solve_coordinates(sys, c, settings);
    if (!in.converged && neighbour != nullptr) in = solve_coordinates(sys, c, settings, neighbour);
    if (!in.converged) throw PointError(Status::not_converged, "stability trim at " + where + ": " + in.failure());
  } else {
    // Holding torque against collective: bracketed and solved by Illinois steps; first guess zero angle
    // of attack at 3/4 R (the eq. 134 idea) or the caller's (a neighbouring point's) collective.
    const double r75 = 0.75 * model.rotor.radius;
    if (airspeed > 0.0) c = std::atan2(airspeed, omega * r75) - twist_at(model.rotor, r75);
    if (std::isfinite(settings.initial_collective)) c = settings.initial_collective;
    // Every converged equilibrium of this point by collective. A collective's Newton starts from the one of
    // the nearest collective, then the undeflected state, then the neighbouring point's; failing those, a
    // continuation walk from the nearest converged collective (the branch followed through the table
    // breaks and stops where Newton from afar cycles between the pieces of the residual).
    std::vector<std::pair<double, InnerTrim>> converged;
    auto nearest = [&](double coll) -> const std::pair<double, InnerTrim>* {
      const std::pair<double, InnerTrim>* best = nullptr;
      for (const auto& e : converged)
        if (best == nullptr || std::abs(e.first - coll) < std::abs(best->first - coll)) best = &e;
      return best;
    };
    auto solve_at = [&](double coll) {
      InnerTrim t;
      if (const auto* n = nearest(coll)) t = solve_coordinates(sys, coll, settings, &n->second.x);
      if (!t.converged) t = solve_coordinates(sys, coll, settings);
      if (!t.converged && neighbour != nullptr) t = solve_coordinates(sys, coll, settings, neighbour);
      if (!t.converged && settings.continuation && nearest(coll) != nullptr) {
        double from = nearest(coll)->first;
        VectorXd x = nearest(coll)->second.x;
        double h = 0.25 * (coll - from);
        const double h_min = 1e-6 * std::max(std::abs(coll - from), 1e-12);
        for (int k = 0; k < settings.max_continuation_steps && std::abs(h) >= h_min; ++k) {
          const double next = std::abs(coll - from) <= std::abs(h) ? coll : from + h;
          InnerTrim w = solve_coordinates(sys, next, settings, &x);
          if (!w.converged) {
            h *= 0.5;
            continue;
          }
          from = next;
          x = w.x;
          if (next == coll) {
            t = w;
            break;
          }
          converged.emplace_back(next, w);
          h *= 1.5;
        }
      }
      return t;
    };
    auto torque_at = [&](double coll, std::string* why) -> std::optional<double> {
      InnerTrim t;
      try {
        t = solve_at(coll);
      } catch (const SolverError& e) {
        *why = e.what();
        return std::nullopt;
      }
      if (!t.converged) {
        *why = t.failure();
        return std::nullopt;
      }
      converged.emplace_back(coll, t);
      return t.torque;
    };
    BracketSettings bs;
    bs.step = 0.5 * kDegToRad;
    bs.lower = c - settings.collective_search;
    bs.upper = c + settings.collective_search;
    bs.x_tolerance = 1e-14 * std::max(1.0, std::abs(c));  // ~20 ulp: the torque to round-off
    bs.max_evaluations = settings.max_torque_evaluations;
    BracketResult br = find_root(torque_at, c, bs);
    eq.torque_evaluations = br.evaluations;
    if (!br.ok && !br.bracketed && settings.continuation) {
      // The search saw no sign change between successive evaluable collectives, but the converged
      // equilibria (walks included) may straddle zero torque across collectives that were not evaluable:
      // search again inside the narrowest such interval, whose interior the walks now reach.
      std::vector<std::pair<double, double>> ct;
      for (const auto& e : converged) ct.emplace_back(e.first, e.second.torque);
      std::sort(ct.begin(), ct.end());
      double best_width = std::numeric_limits<double>::infinity(), lo = 0, hi = 0;
      for (std::size_t k = 1; k < ct.size(); ++k)
        if ((ct[k - 1].second > 0.0) != (ct[k].second > 0.0) && ct[k].first - ct[k - 1].first < best_width) {
          best_width = ct[k].first - ct[k - 1].first;
          lo = ct[k - 1].first;
          hi = ct[k].first;
        }
      if (std::isfinite(best_width)) {
        BracketSettings inner = bs;
        inner.lower = lo;
        inner.upper = hi;
        inner.step = 0.5 * (hi - lo);
        const BracketResult r2 = find_root(torque_at, lo, inner);
        eq.torque_evaluations += r2.evaluations;
        if (r2.ok) br = r2;
      }
    }
    if (!br.ok) {
      // Why, physically: the torque range of the converged equilibria (one sign: no zero-torque equilibrium on
      // the branches found) and the static state of the one nearest zero torque.
      std::string found = "no converged equilibrium";
      if (!converged.empty()) {
        const auto* best = &converged.front();
        double lo = best->second.torque, hi = lo;
        for (const auto& e : converged) {
          lo = std::min(lo, e.second.torque);
          hi = std::max(hi, e.second.torque);
          if (std::abs(e.second.torque) < std::abs(best->second.torque)) best = &e;
        }
        found = fmt::format("converged equilibria at {} collectives, torque {:.4g} to {:.4g} N m; nearest zero at "
                            "{:.4f} deg ({:.4g} N m): {}",
                            converged.size(), lo, hi, best->first / kDegToRad, best->second.torque,
                            static_state(sys, best->first, best->second.x));
      }
      throw PointError(Status::not_converged,
                       fmt::format("stability trim: no windmilling collective (zero rotor torque) at {}: {}; {}", where,
                                   "rotor torque [N m] against collective [rad]: " + br.reason, found));
    }
    c = br.x;
    for (const auto& e : converged)
      if (e.first == c) in = e.second;
    if (!in.converged) in = solve_at(c);
    if (!in.converged) throw PointError(Status::not_converged, "stability trim at " + where + ": " + in.failure());
  }
  eq.collective = c;
  eq.x = in.x;
  eq.torque = in.torque;
  eq.residual = in.residual;
  eq.initial_residual = in.initial_residual;
  eq.iterations = in.iterations;
  return eq;
}

StateSelection select_states(const FeatherStopDynamics& dyn, bool gimbal_locked) {
  const auto& L = dyn.layout();
  StateSelection s;
  for (int i = 0; i < L.n; ++i) {
    if (i == L.psi) continue;
    if (gimbal_locked && (i == L.a_prime || i == L.b_prime)) continue;
    s.coordinates.push_back(i);
  }
  add_states(s, L);
  return s;
}

MatrixXd state_jacobian(const FeatherStopDynamics& dyn, const StateSelection& sel, double t, const VectorXd& x,
                        bool gimbal_locked, featherstop::DynamicsWorkspace* ws) {
  // The exact (forward-mode) Jacobian of the feather-stop system, restricted to the kept states.
  MatrixXd J(dyn.layout().state_size, dyn.layout().state_size);
  if (ws != nullptr) (void)dyn.jacobian(t, x.data(), gimbal_locked, J.data(), *ws);
  else J = dyn.jacobian(t, x, gimbal_locked);
  if (!J.allFinite()) throw PointError(Status::not_finite, "stability: the equations of motion are not finite near the equilibrium");
  const int m = sel.size();
  MatrixXd A(m, m);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < m; ++c) A(r, c) = J(sel.states[static_cast<std::size_t>(r)], sel.states[static_cast<std::size_t>(c)]);
  return A;
}

// ----------------------------------------------------------------------------------- multiblade

MultibladeTransform::MultibladeTransform(const FeatherStopDynamics& dyn, const StateSelection& sel) {
  const auto& L = dyn.layout();
  const auto& model = dyn.model();
  n_ = sel.displacement_count();
  extra_ = sel.size() - 2 * n_;
  std::vector<int> local(static_cast<std::size_t>(L.n), -1);  // q index -> selected index
  for (int k = 0; k < n_; ++k) local[static_cast<std::size_t>(sel.coordinates[static_cast<std::size_t>(k)])] = k;
  names_.assign(static_cast<std::size_t>(n_), "");
  kinds_.assign(static_cast<std::size_t>(n_), "fixed");
  partner_.assign(static_cast<std::size_t>(n_), -1);
  std::vector<bool> grouped(static_cast<std::size_t>(n_), false);
  auto add_pair = [&](int qa, int qb, const std::string& base) {
    const int a = local[static_cast<std::size_t>(qa)], b = local[static_cast<std::size_t>(qb)];
    if (a < 0 || b < 0) return;
    Group g;
    g.rows = {a, b};
    g.cols = {a, b};
    g.pair = true;
    groups_.push_back(g);
    names_[static_cast<std::size_t>(a)] = base + "_1c";
    names_[static_cast<std::size_t>(b)] = base + "_1s";
    kinds_[static_cast<std::size_t>(a)] = "cyclic_cos";
    kinds_[static_cast<std::size_t>(b)] = "cyclic_sin";
    partner_[static_cast<std::size_t>(a)] = b;
    grouped[static_cast<std::size_t>(a)] = grouped[static_cast<std::size_t>(b)] = true;
    rotating_ = true;
  };
  if (L.a_prime >= 0) add_pair(L.a_prime, L.b_prime, "beta");
  const auto& bm = model.rotor.blade_modes;
  const int nb = model.rotor.blade_count;
  const int modes = static_cast<int>(bm.modes.size());
  if (bm.coupling == featherstop::BladeModeCoupling::multiblade) {
    int q = L.blade_first;
    for (int j = 0; j < modes; ++j) {
      const auto& mode = bm.modes[static_cast<std::size_t>(j)];
      const std::string base = mode.name.empty() ? "zeta" + std::to_string(j + 1) : mode.name;
      if (mode.kind == featherstop::BladeModeKind::collective) {
        const int a = local[static_cast<std::size_t>(q)];
        if (a >= 0) {  // collective: the same in both frames (T = 1), named here
          names_[static_cast<std::size_t>(a)] = base + "_0";
          kinds_[static_cast<std::size_t>(a)] = "collective";
          grouped[static_cast<std::size_t>(a)] = true;
          identity_.push_back(a);
        }
        q += 1;
      } else {
        add_pair(q, q + 1, base);
        q += 2;
      }
    }
  } else if (modes > 0) {
    // Coleman: zeta_k = zeta_0 + sum_n (zeta_nc cos n psi_k + zeta_ns sin n psi_k) [+ zeta_d (-1)^k].
    for (int j = 0; j < modes; ++j) {
      const auto& mode = bm.modes[static_cast<std::size_t>(j)];
      const std::string base = mode.name.empty() ? "zeta" + std::to_string(j + 1) : mode.name;
      Group g;
      g.blades = nb;
      for (int k = 0; k < nb; ++k) g.rows.push_back(local[static_cast<std::size_t>(L.blade_first + k * modes + j)]);
      g.cols = g.rows;  // the fixed-frame set takes the same slots
      std::vector<std::pair<std::string, std::string>> nk;
      nk.push_back({base + "_0", "collective"});
      for (int h = 1; 2 * h < nb; ++h) {
        nk.push_back({base + "_" + std::to_string(h) + "c", h == 1 ? "cyclic_cos" : "reactionless"});
        nk.push_back({base + "_" + std::to_string(h) + "s", h == 1 ? "cyclic_sin" : "reactionless"});
      }
      if (nb % 2 == 0) nk.push_back({base + "_d", "reactionless"});
      for (int c = 0; c < nb; ++c) {
        const auto idx = static_cast<std::size_t>(g.cols[static_cast<std::size_t>(c)]);
        names_[idx] = nk[static_cast<std::size_t>(c)].first;
        kinds_[idx] = nk[static_cast<std::size_t>(c)].second;
        grouped[idx] = true;
      }
      if (nb >= 3) {
        partner_[static_cast<std::size_t>(g.cols[1])] = g.cols[2];
        rotating_ = true;
      } else {
        two_bladed_ = true;
      }
      groups_.push_back(g);
    }
  }
  for (int k = 0; k < n_; ++k) {
    if (grouped[static_cast<std::size_t>(k)]) continue;
    identity_.push_back(k);
    const int q = sel.coordinates[static_cast<std::size_t>(k)];
    std::string name = L.names[static_cast<std::size_t>(q)];
    if (q < L.wing_modes) {
      const auto& wm = model.wing_pylon.modes[static_cast<std::size_t>(q)];
      if (!wm.name.empty()) name += " (" + wm.name + ")";
    }
    names_[static_cast<std::size_t>(k)] = name;
  }
}

MatrixXd MultibladeTransform::T(double psi, int derivative) const {
  MatrixXd t = MatrixXd::Zero(n_, n_);
  for (int k : identity_) t(k, k) = derivative == 0 ? 1.0 : 0.0;
  for (const auto& g : groups_) {
    if (g.pair) {
      const double c = std::cos(psi), s = std::sin(psi);
      Eigen::Matrix2d R;
      if (derivative == 0) R << c, s, -s, c;
      else if (derivative == 1) R << -s, c, -c, -s;
      else R << -c, -s, s, -c;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) t(g.rows[static_cast<std::size_t>(i)], g.cols[static_cast<std::size_t>(j)]) = R(i, j);
      continue;
    }
    const int nb = g.blades;
    for (int k = 0; k < nb; ++k) {
      const double pk = psi + 2.0 * kPi * k / nb;
      const int row = g.rows[static_cast<std::size_t>(k)];
      int col = 0;
      t(row, g.cols[static_cast<std::size_t>(col++)]) = derivative == 0 ? 1.0 : 0.0;
      for (int h = 1; 2 * h < nb; ++h) {
        const double c = std::cos(h * pk), s = std::sin(h * pk), hh = static_cast<double>(h);
        double vc = c, vs = s;
        if (derivative == 1) vc = -hh * s, vs = hh * c;
        if (derivative == 2) vc = -hh * hh * c, vs = -hh * hh * s;
        t(row, g.cols[static_cast<std::size_t>(col++)]) = vc;
        t(row, g.cols[static_cast<std::size_t>(col++)]) = vs;
      }
      if (nb % 2 == 0) t(row, g.cols[static_cast<std::size_t>(col++)]) = derivative == 0 ? (k % 2 == 0 ? 1.0 : -1.0) : 0.0;
    }
  }
  return t;
}

MatrixXd MultibladeTransform::S(double psi, double omega) const {
  const int m = 2 * n_ + extra_;
  MatrixXd s = MatrixXd::Zero(m, m);
  const MatrixXd t0 = T(psi, 0), t1 = T(psi, 1);
  s.block(0, 0, n_, n_) = t0;
  s.block(n_, n_, n_, n_) = t0;
  s.block(n_, 0, n_, n_) = omega * t1;
  for (int e = 0; e < extra_; ++e) s(2 * n_ + e, 2 * n_ + e) = 1.0;
  return s;
}

MatrixXd MultibladeTransform::S_dot(double psi, double omega) const {
  const int m = 2 * n_ + extra_;
  MatrixXd s = MatrixXd::Zero(m, m);
  const MatrixXd t1 = T(psi, 1), t2 = T(psi, 2);
  s.block(0, 0, n_, n_) = omega * t1;
  s.block(n_, n_, n_, n_) = omega * t1;
  s.block(n_, 0, n_, n_) = omega * omega * t2;
  return s;
}

MatrixXd MultibladeTransform::transform(const MatrixXd& A, double psi, double omega) const {
  const MatrixXd s = S(psi, omega);
  return s.partialPivLu().solve(A * s - S_dot(psi, omega));
}

// ------------------------------------------------------------------------------------ linear model

// On the sweep's system: the equilibrium's operating point and collective are its workspace's parameters.
LinearModel::LinearModel(OperatingSystem& system, Equilibrium eq, DerivativeAerodynamics aero, bool blade_aerodynamics)
    : sys_(&system),
      eq_(std::move(eq)),
      aero_(std::move(aero)),
      blade_aero_(blade_aerodynamics),
      sel_(select_states(system.dynamics(), eq_.gimbal_locked)),
      mbc_(system.dynamics(), sel_),
      omega_(eq_.rotor_speed) {}

featherstop::DynamicsWorkspace& LinearModel::workspace() const {
  return sys_->linear_workspace(eq_.rotor_speed, eq_.airspeed, eq_.collective, blade_aero_);
}

MatrixXd LinearModel::A(double t) const {
  const FeatherStopDynamics& dyn = dynamics();
  featherstop::DynamicsWorkspace& ws = workspace();
  MatrixXd a = state_jacobian(dyn, sel_, t, eq_.x, eq_.gimbal_locked, &ws);
  if (aero_.enabled) {
    // Derivative rotor aerodynamics on the wing-pylon coordinates: q_ddot += M^-1 E (-K q - C q_dot).
    const int n = sel_.displacement_count();
    const MatrixXd M = dyn.mass_matrix(t, eq_.x, ws);
    MatrixXd Ms(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        Ms(i, j) = M(sel_.coordinates[static_cast<std::size_t>(i)], sel_.coordinates[static_cast<std::size_t>(j)]);
    const int nw = static_cast<int>(aero_.stiffness.rows());
    MatrixXd Fk = MatrixXd::Zero(n, n), Fc = MatrixXd::Zero(n, n);
    for (int i = 0; i < nw; ++i)
      for (int j = 0; j < nw; ++j) {
        Fk(i, j) = -aero_.stiffness(i, j);  // wing modes are the first selected coordinates
        Fc(i, j) = -aero_.damping(i, j);
      }
    const auto lu = Ms.partialPivLu();
    a.block(n, 0, n, n) += lu.solve(Fk);
    a.block(n, n, n, n) += lu.solve(Fc);
  }
  return a;
}

MatrixXd LinearModel::A_fixed(double t) const {
  if (!mbc_.rotating_coordinates() || omega_ == 0.0) return A(t);
  const double psi = dynamics().rotor_motion(t, eq_.x, workspace()).psi;
  return mbc_.transform(A(t), psi, omega_);
}

MatrixXd LinearModel::fixed_mass() const {
  const int n = sel_.displacement_count();
  const MatrixXd M = dynamics().mass_matrix(0.0, eq_.x, workspace());
  MatrixXd Ms(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      Ms(i, j) = M(sel_.coordinates[static_cast<std::size_t>(i)], sel_.coordinates[static_cast<std::size_t>(j)]);
  const MatrixXd t = mbc_.T(0.0);
  return t.transpose() * Ms * t;
}

double LinearModel::base_state_drift(int samples) const {
  if (omega_ == 0.0) samples = 1;
  const double period = omega_ > 0.0 ? 2.0 * kPi / omega_ : 0.0;
  double worst = 0.0;
  VectorXd xd(dynamics().layout().state_size);
  featherstop::DynamicsWorkspace& ws = workspace();
  for (int j = 0; j < samples; ++j) {
    const double t = period * j / samples;
    if (!dynamics().rhs(t, eq_.x.data(), eq_.gimbal_locked, xd.data(), ws)) return std::nan("");
    for (int s = sel_.displacement_count(); s < sel_.size(); ++s)
      worst = std::max(worst, std::abs(xd(sel_.states[static_cast<std::size_t>(s)])));
  }
  return worst;
}

PeriodicResidual periodic_residual(const LinearModel& model, int samples) {
  PeriodicResidual r;
  if (model.omega() == 0.0) {
    r.mean = model.A(0.0);
    return r;
  }
  const double period = 2.0 * kPi / model.omega();
  std::vector<MatrixXd> a;
  for (int j = 0; j < samples; ++j) a.push_back(model.A_fixed(period * j / samples));
  r.mean = MatrixXd::Zero(a[0].rows(), a[0].cols());
  for (const auto& m : a) r.mean += m / static_cast<double>(samples);
  const double scale = std::max(r.mean.norm(), 1e-300);
  for (const auto& m : a) r.residual = std::max(r.residual, (m - r.mean).norm() / scale);
  return r;
}

// ----------------------------------------------------------------------------------------- Floquet

// The periodic (block-cyclic) eigenvalue problem, a standard numerical method rather than one of the report's
// equations, hence no citation: the eigen-solution of the product Phi = Phi_B Phi_A is backward stable for Phi only,
// so a multiplier is resolved to about eps ||Phi||, and a strongly damped one (exp(sigma T) near eps ||Phi||, at a
// slow rotor) is round-off. The 2m x 2m lifting C keeps the factors apart: its eigenvalues +-mu^(1/2) are resolved
// to about eps max ||Phi_half||, each multiplier to 2 |lambda| eps max ||Phi_half||.
PeriodicEigen periodic_eigen(const MatrixXd& phi_a, const MatrixXd& phi_b) {
  const Eigen::Index m = phi_a.rows();
  MatrixXd c = MatrixXd::Zero(2 * m, 2 * m);
  c.topRightCorner(m, m) = phi_b;
  c.bottomLeftCorner(m, m) = phi_a;
  // Eigen's solver as for every other stability eigenproblem: the answers do not depend on whether the build has
  // LAPACK (the eigen-solution is a small part of a Floquet point: 2 x 64 Jacobians).
  RealEigenSolve es(EigenBackend::eigen);
  if (!es.compute(c, true)) throw PointError(Status::failed, "Floquet: the periodic eigen-solution did not converge");
  const Eigen::VectorXcd& ev = es.eigenvalues();
  const Eigen::MatrixXcd& vec = es.eigenvectors();
  // Pair every eigenvalue with a partner near its negative: greedily by |lambda_i + lambda_j|, smallest first
  // (ties by index), which always pairs all 2m, also inside repeated or near-zero clusters where the nearest
  // partner is ambiguous (any pairing there is as good: the members agree to round-off).
  const Eigen::Index n2 = 2 * m;
  struct Edge {
    double d;
    Eigen::Index i, j;
  };
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(n2 * (n2 - 1) / 2));
  for (Eigen::Index i = 0; i < n2; ++i)
    for (Eigen::Index j = i + 1; j < n2; ++j) edges.push_back({std::abs(ev(i) + ev(j)), i, j});
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return a.d != b.d ? a.d < b.d : (a.i != b.i ? a.i < b.i : a.j < b.j);
  });
  std::vector<bool> used(static_cast<std::size_t>(n2), false);
  std::vector<std::pair<Eigen::Index, Eigen::Index>> pairs;  // (kept, partner)
  for (const Edge& e : edges) {
    if (used[static_cast<std::size_t>(e.i)] || used[static_cast<std::size_t>(e.j)]) continue;
    used[static_cast<std::size_t>(e.i)] = used[static_cast<std::size_t>(e.j)] = true;
    const std::complex<double> a = ev(e.i), b = ev(e.j);
    // keep the larger real part; an exact tie is a conjugate pair +-i s (mu < 0): the positive imaginary part
    const bool first = a.real() != b.real() ? a.real() > b.real() : a.imag() >= b.imag();
    pairs.emplace_back(first ? e.i : e.j, first ? e.j : e.i);
  }
  // in the eigen-solver's order of the kept members
  std::sort(pairs.begin(), pairs.end());
  PeriodicEigen r;
  r.half_norm = std::max(phi_a.lpNorm<Eigen::Infinity>(), phi_b.lpNorm<Eigen::Infinity>());
  r.multipliers.resize(m);
  r.roots.resize(m);
  r.x.resize(m, m);
  r.y.resize(m, m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const auto [i, j] = pairs[static_cast<std::size_t>(k)];
    r.roots(k) = ev(i);
    // -lambda_i lambda_j: both members' estimate, and exactly real for a real pair or a conjugate pair +-i s
    r.multipliers(k) = -ev(i) * ev(j);
    const double norm = vec.col(i).head(m).norm();
    const double scale = norm > 0.0 ? norm : 1.0;  // x = 0 only for a multiplier that is exactly zero
    r.x.col(k) = vec.col(i).head(m) / scale;
    r.y.col(k) = vec.col(i).tail(m) / scale;
  }
  return r;
}

FloquetResult floquet(const LinearModel& model, int steps) {
  if (!(model.omega() > 0.0)) throw std::invalid_argument("stability: Floquet analysis needs a turning rotor");
  const double omega = model.omega();
  const double period = 2.0 * kPi / omega, h = period / steps;
  const int m = model.selection().size();
  const int n = model.selection().displacement_count();
  const int mid = steps / 2;
  FloquetResult res;
  res.steps = steps;
  // Step products of the two half-periods, each from the identity: phi[k] = Phi_A(t_k) for k <= mid and
  // Phi_B(t_k) (from t_mid) for k > mid, phi[steps] = Phi_B.
  std::vector<MatrixXd> phi;
  phi.reserve(static_cast<std::size_t>(steps) + 1);
  phi.push_back(MatrixXd::Identity(m, m));
  const double c1 = 0.5 - std::sqrt(3.0) / 6.0, c2 = 0.5 + std::sqrt(3.0) / 6.0;
  for (int k = 0; k < steps; ++k) {
    // Fourth-order Magnus step with the two Gauss points.
    const double t = k * h;
    const MatrixXd a1 = model.A(t + c1 * h), a2 = model.A(t + c2 * h);
    const MatrixXd om = 0.5 * h * (a1 + a2) + std::sqrt(3.0) / 12.0 * h * h * (a2 * a1 - a1 * a2);
    const MatrixXd e = om.exp();
    phi.push_back(k == mid ? e : MatrixXd(e * phi.back()));
  }
  const MatrixXd& phi_a = phi[static_cast<std::size_t>(mid)];
  const MatrixXd& phi_b = phi.back();
  res.monodromy = phi_b * phi_a;
  const PeriodicEigen pe = periodic_eigen(phi_a, phi_b);
  const Eigen::VectorXcd& mu = pe.multipliers;
  // Fixed-frame periodic part of every Floquet mode at the step instants: y_k = S_k^-1 Phi_k x e^{-lambda0 t_k},
  // Phi_k x = lambda phi_b[k] y after the midpoint: a decaying mode propagated from there carries the growing
  // ones' round-off amplified over half a revolution, not a whole one.
  std::vector<Eigen::MatrixXcd> sinv(static_cast<std::size_t>(steps));
  const Eigen::MatrixXcd y_lambda = pe.y * pe.roots.asDiagonal();
  const auto& dyn = model.dynamics();
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const double psi = dyn.rotor_motion(t, model.equilibrium().x, model.workspace()).psi;
    const MatrixXd s = model.multiblade().rotating_coordinates() ? model.multiblade().S(psi, omega) : MatrixXd::Identity(m, m);
    const MatrixXd& pk = phi[static_cast<std::size_t>(k)];
    const Eigen::MatrixXcd phi_x = pk.cast<std::complex<double>>() * (k <= mid ? pe.x : y_lambda);
    sinv[static_cast<std::size_t>(k)] = s.inverse().cast<std::complex<double>>() * phi_x;
  }
  const MatrixXd mass = model.fixed_mass();
  Eigen::VectorXd w = Eigen::VectorXd::Ones(m);
  for (int i = 0; i < n; ++i) w(i) = std::sqrt(std::max(mass(i, i), 0.0));
  for (int i = n; i < m; ++i) w(i) = 0.0;  // rates and inflow: the displacement part decides
  if (w.head(n).maxCoeff() <= 0.0) w.setOnes();
  const int hmax = std::max(1, steps / 2 - 1);
  // Cluster the multipliers (a repeated multiplier has an eigenspace, not a vector: an isotropic rotor
  // in rotating coordinates has one for every cyclic pair); inside a cluster pick pure harmonics. Relative to the
  // multiplier, plus the eigen-solution's round-off with a margin: lambda = mu^(1/2) is resolved to about
  // eps H (H = max |coefficient| of Phi_A, Phi_B), so mu to 2 |lambda| eps H, and two equal multipliers differ by up
  // to 2 eps H (|mu_i|^(1/2) + |mu_j|^(1/2)). A well-damped mode's multiplier exp(sigma T) is small at a slow rotor
  // (1.9e-7 for sigma = -6.45 1/s at 25 rpm), and an absolute test would lump every such mode into one cluster and
  // give them all the first one's damping.
  const double roundoff = 1e3 * 2.0 * std::numeric_limits<double>::epsilon() * pe.half_norm;
  std::vector<bool> done(static_cast<std::size_t>(m), false);
  const std::complex<double> I(0.0, 1.0);
  for (int i = 0; i < m; ++i) {
    if (done[static_cast<std::size_t>(i)]) continue;
    std::vector<int> cl;
    for (int j = i; j < m; ++j) {
      const double tol = 1e-6 * std::abs(mu(i)) + roundoff * (std::sqrt(std::abs(mu(i))) + std::sqrt(std::abs(mu(j))));
      if (!done[static_cast<std::size_t>(j)] && std::abs(mu(j) - mu(i)) <= tol) {
        cl.push_back(j);
        done[static_cast<std::size_t>(j)] = true;
      }
    }
    const std::complex<double> lambda0 = std::log(mu(i)) / period;
    // Harmonic coefficients C_h (state x cluster) of the fixed-frame periodic parts.
    const int cs = static_cast<int>(cl.size());
    std::vector<Eigen::MatrixXcd> C(static_cast<std::size_t>(2 * hmax + 1), Eigen::MatrixXcd::Zero(m, cs));
    for (int k = 0; k < steps; ++k) {
      const double t = k * h;
      const Eigen::MatrixXcd y = sinv[static_cast<std::size_t>(k)](Eigen::all, cl) * std::exp(-lambda0 * t);
      for (int hh = -hmax; hh <= hmax; ++hh)
        C[static_cast<std::size_t>(hh + hmax)] += y * std::exp(-I * static_cast<double>(hh) * omega * t) / static_cast<double>(steps);
    }
    Eigen::MatrixXcd basis = Eigen::MatrixXcd::Identity(cs, cs);  // remaining cluster directions
    // A repeated real multiplier's picks come as conjugate pairs (harmonics h and -h about lambda0: the two real
    // Floquet solutions of one fixed-frame mode whirling both ways): the kept picks still without their partner.
    std::vector<std::complex<double>> unpartnered;
    for (int pick = 0; pick < cs; ++pick) {
      double best = -1, total = 0;
      int best_h = 0;
      Eigen::VectorXcd best_u;
      for (int hh = -hmax; hh <= hmax; ++hh) {
        const Eigen::MatrixXcd Ch = w.asDiagonal() * C[static_cast<std::size_t>(hh + hmax)] * basis;
        const ComplexSvd svd = complex_svd(Ch, false, true);
        if (!svd.ok) throw SolverError("floquet: the SVD of a harmonic's coefficients did not converge");
        const double s0 = svd.singular_values(0);
        total += s0 * s0;
        if (s0 > best * (1.0 + 1e-12)) {
          best = s0;
          best_h = hh;
          best_u = svd.v.col(0);
        }
      }
      const Eigen::VectorXcd coeff = basis * best_u;
      FloquetMode fm;
      fm.principal = lambda0;
      fm.harmonic = best_h;
      fm.exponent = lambda0 + I * static_cast<double>(best_h) * omega;
      fm.shape = C[static_cast<std::size_t>(best_h + hmax)] * coeff;
      double all = 0;
      for (const auto& Ch : C) all += (w.asDiagonal() * Ch * coeff).squaredNorm();
      fm.harmonic_share = all > 0 ? best * best / all : 1.0;
      (void)total;
      // A real multiplier's Floquet solution is real: its harmonics h and -h (about lambda0's) carry the same
      // content and either exponent describes it; report the one with a non-negative frequency (the list
      // keeps one of each conjugate pair, and this mode has no partner in it).
      const bool real_multiplier = std::abs(mu(i).imag()) <= 1e-12 * std::abs(mu(i));
      bool partner = false;  // the conjugate of a pick already listed: the same mode, listed once
      if (real_multiplier && std::abs(fm.exponent.imag()) > 1e-9 * std::abs(fm.exponent))
        for (auto it = unpartnered.begin(); it != unpartnered.end(); ++it)
          if (std::abs(fm.exponent - std::conj(*it)) <= 1e-9 * std::abs(fm.exponent)) {
            unpartnered.erase(it);
            partner = true;
            break;
          }
      if (real_multiplier && !partner) unpartnered.push_back(fm.exponent);
      if (real_multiplier && fm.exponent.imag() < 0.0) {
        fm.exponent = std::conj(fm.exponent);
        fm.harmonic = mu(i).real() < 0.0 ? -1 - best_h : -best_h;
        fm.shape = fm.shape.conjugate().eval();
      }
      if (!partner) res.modes.push_back(fm);
      // Deflate: keep the directions orthogonal to the one just taken.
      if (pick + 1 < cs) {
        Eigen::MatrixXcd P = Eigen::MatrixXcd::Identity(basis.cols(), basis.cols()) - best_u * best_u.adjoint();
        const ComplexSvd svd = complex_svd(P, true, false);
        if (!svd.ok) throw SolverError("floquet: the SVD of a deflation projector did not converge");
        basis = basis * svd.u.leftCols(basis.cols() - 1);
      }
    }
  }
  return res;
}

}  // namespace ff::stability
