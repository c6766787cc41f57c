#include "analysis/stability/stability_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "analysis/stability/rotor_derivatives.hpp"
#include "core/diagnostics.hpp"
#include "core/eigen_solvers.hpp"
#include "core/thread_pool.hpp"
#include "core/units.hpp"

namespace ff::stability {

using Eigen::MatrixXd;

CoordinateInfo coordinate_info(const LinearModel& model) {
  CoordinateInfo info;
  const auto& mbc = model.multiblade();
  info.names = mbc.names();
  info.kinds = mbc.kinds();
  info.partner = mbc.partner();
  info.weight = model.fixed_mass().diagonal();
  info.has_inflow = model.selection().inflow >= 0;
  return info;
}

PointResult analyse_point(const featherstop::FeatherStopModel& base, double omega, double airspeed,
                          const StabilityOptions& o) {
  OperatingSystem system(base, omega, airspeed);
  return analyse_point(system, omega, airspeed, o);
}

PointResult analyse_point(OperatingSystem& system, double omega, double airspeed, const StabilityOptions& o) {
  PointResult r;
  r.rotor_speed = omega;
  r.airspeed = airspeed;
  Equilibrium eq = trim_equilibrium(system, omega, airspeed, o.trim);  // on the sweep's system: no model copy
  r.collective = eq.collective;
  r.torque = eq.torque;
  r.trim_residual = eq.residual;
  r.trim_initial_residual = eq.initial_residual;
  r.trim_iterations = eq.iterations;
  r.torque_evaluations = eq.torque_evaluations;
  r.summary.counters.iterations = eq.iterations;
  r.summary.counters.evaluations = eq.torque_evaluations;
  r.summary.counters.points = 1;
  r.trim_state = eq.x;
  if (o.rotor_derivatives && !system.model().wing_pylon.modes.empty() && system.model().rotor.airfoils) {
    const RotorDerivatives d = rotor_derivatives(system, eq);
    r.rotor_stiffness = d.stiffness;
    r.rotor_damping = d.damping;
    r.dynamic_pressure = d.dynamic_pressure;
  }
  DerivativeAerodynamics aero = o.derivative_law ? o.derivative_law(omega, airspeed) : o.derivative_aero;
  const LinearModel lm(system, std::move(eq), std::move(aero));
  const CoordinateInfo info = coordinate_info(lm);
  r.coordinates = info.names;
  r.base_drift = lm.base_state_drift(o.residual_samples);
  Eigen::VectorXcd ev;
  Eigen::MatrixXcd vec;
  auto eigen_of = [&](const MatrixXd& A) {
    RealEigenSolve es(EigenBackend::eigen);  // instantiated once, in core/eigen_solvers.cpp
    if (!es.compute(A, true)) throw PointError(Status::failed, "stability: eigen-solution failed");
    ev = es.eigenvalues();
    vec = es.eigenvectors();
  };
  if (omega == 0.0) {
    r.method = "time_invariant";
    r.reason = "rotor stopped: constant coefficients in any coordinates";
    eigen_of(lm.A(0.0));
  } else {
    const PeriodicResidual pr = periodic_residual(lm, o.residual_samples);
    r.periodic_residual = pr.residual;
    const bool mbc = o.method == Method::multiblade ||
                     (o.method == Method::automatic && pr.residual <= o.periodic_tolerance);
    if (mbc) {
      r.method = "multiblade";
      r.reason = o.method == Method::multiblade
                     ? fmt::format("asked for by the case (periodic residual {:.2e})", pr.residual)
                     : fmt::format("constant coefficients: periodic residual {:.2e} <= {:.1e}", pr.residual,
                                   o.periodic_tolerance);
      eigen_of(pr.mean);
    } else {
      r.method = "floquet";
      r.reason = o.method == Method::floquet
                     ? fmt::format("asked for by the case (periodic residual {:.2e})", pr.residual)
                     : fmt::format("periodic coefficients: residual {:.2e} > {:.1e} (interference, shaft angle, "
                                   "two blades or anisotropy)",
                                   pr.residual, o.periodic_tolerance);
      const FloquetResult fl = floquet(lm, o.floquet_steps);
      const auto m = static_cast<Eigen::Index>(fl.modes.size());
      ev.resize(m);
      vec.resize(lm.selection().size(), m);
      for (Eigen::Index k = 0; k < m; ++k) {
        ev(k) = fl.modes[static_cast<std::size_t>(k)].exponent;
        vec.col(k) = fl.modes[static_cast<std::size_t>(k)].shape;
        r.min_harmonic_share = std::min(r.min_harmonic_share, fl.modes[static_cast<std::size_t>(k)].harmonic_share);
      }
    }
  }
  r.modes = modes_from(ev, vec, info, omega);
  if (o.min_frequency > 0.0)
    r.modes.erase(std::remove_if(r.modes.begin(), r.modes.end(),
                                 [&](const Mode& m) { return !m.real_root && m.frequency < o.min_frequency; }),
                  r.modes.end());
  return r;
}

namespace {

// > 0 stable, < 0 unstable relative to the threshold; a real root by its sign.
double margin_of(const Mode& m, double threshold) {
  if (m.real_root) return -m.eigenvalue.real() - (threshold > 0.0 ? threshold * std::abs(m.eigenvalue) : 0.0);
  return m.damping_ratio - threshold;
}

PointResult safe_point(OperatingSystem& system, double omega, double U, const StabilityOptions& o) {
  PointResult r;
  try {
    r = analyse_point(system, omega, U, o);
  } catch (const PointError& e) {
    r = PointResult{};
    r.summary.status = e.status;
    r.summary.message = e.what();
  } catch (const std::exception& e) {
    r = PointResult{};
    r.summary.status = Status::failed;
    r.summary.message = e.what();
  }
  r.rotor_speed = omega;
  r.airspeed = U;
  r.summary.counters.points = 1;
  return r;
}

// Trim first guess from a neighbouring trimmed point: its equilibrium state (a continuation start) and, windmilling,
// its collective plus the change of the 3/4-radius inflow angle between the two airspeeds (eq. 134's zero
// angle of attack).
StabilityOptions warm_started(const StabilityOptions& o, const featherstop::FeatherStopModel& base,
                              const PointResult* near, double omega, double U) {
  StabilityOptions w = o;
  if (near == nullptr || !near->ok()) return w;
  w.trim.start_state = near->trim_state;
  if (!o.trim.windmilling) return w;
  const double r75 = 0.75 * base.rotor.radius;
  w.trim.initial_collective = near->collective + std::atan2(U, omega * r75) - std::atan2(near->airspeed, omega * r75);
  return w;
}

struct Crossing {
  double airspeed = 0;
  std::string kind;
  double frequency = 0;
  int evaluations = 0;
  int failed = 0;
  double bracket = 0;
};

// Bisection on the tracked mode between a stable lower and an unstable upper airspeed; each trial point is
// continued by MAC from the stable side's mode.
Crossing refine(OperatingSystem& system, double omega, double a, double b, Mode lo, Mode hi,
                const PointResult& lo_point, const StabilityOptions& o) {
  const featherstop::FeatherStopModel& base = system.model();
  Crossing c;
  double ga = margin_of(lo, o.damping_threshold), gb = margin_of(hi, o.damping_threshold);
  while (b - a > o.boundary_tolerance && c.evaluations < 60) {
    const double m = 0.5 * (a + b);
    StabilityOptions trial = warm_started(o, base, &lo_point, omega, m);
    trial.rotor_derivatives = false;  // written for the grid points only
    const PointResult p = safe_point(system, omega, m, trial);
    ++c.evaluations;
    if (!p.ok()) ++c.failed;
    const int k = p.ok() ? continue_mode(lo, p.modes, o.tracking) : -1;
    if (k < 0) {  // lost the mode: treat the point as the unstable side (conservative)
      b = m;
      continue;
    }
    const Mode& mm = p.modes[static_cast<std::size_t>(k)];
    const double g = margin_of(mm, o.damping_threshold);
    if (g >= 0.0) {
      a = m;
      ga = g;
      lo = mm;
    } else {
      b = m;
      gb = g;
      hi = mm;
    }
  }
  c.bracket = b - a;
  c.airspeed = (ga - gb) != 0.0 ? a + (b - a) * ga / (ga - gb) : 0.5 * (a + b);
  c.airspeed = std::clamp(c.airspeed, a, b);
  c.kind = (hi.real_root && hi.eigenvalue.real() > 0.0) ? "divergence" : "flutter";
  c.frequency = c.kind == "divergence" ? 0.0 : 0.5 * (lo.frequency + hi.frequency);
  return c;
}

Boundary locate_boundary(OperatingSystem& system, RpmSweep& s, const StabilityOptions& o) {
  Boundary bd;
  const auto& pts = s.points;
  for (std::size_t j = 0; j < pts.size(); ++j) {
    if (!pts[j].ok()) continue;
    std::vector<std::size_t> unstable;
    for (std::size_t t = 0; t < s.tracks.size(); ++t) {
      const int k = s.tracks[t].index[j];
      if (k >= 0 && margin_of(pts[j].modes[static_cast<std::size_t>(k)], o.damping_threshold) < 0.0) unstable.push_back(t);
    }
    if (unstable.empty()) continue;
    if (j == 0) {
      bd.kind = "below_range";
      bd.airspeed = pts[0].airspeed;
      bd.mode = s.tracks[unstable[0]].name;
      const Mode& m = pts[0].modes[static_cast<std::size_t>(s.tracks[unstable[0]].index[0])];
      bd.frequency = m.frequency;
      if (m.real_root) bd.kind = "below_range (divergence)";
      return bd;
    }
    bool found = false;
    for (std::size_t t : unstable) {
      // The stable side: the last trimmed point below j on which the track exists (failed points stepped over).
      std::size_t jp = j - 1;
      while (jp > 0 && (!pts[jp].ok() || s.tracks[t].index[jp] < 0)) --jp;
      const int k0 = s.tracks[t].index[jp], k1 = s.tracks[t].index[j];
      Crossing c;
      if (k0 >= 0 && pts[jp].ok() && o.locate_boundary) {
        c = refine(system, s.rotor_speed, pts[jp].airspeed, pts[j].airspeed, pts[jp].modes[static_cast<std::size_t>(k0)],
                   pts[j].modes[static_cast<std::size_t>(k1)], pts[jp], o);
        bd.skipped = static_cast<int>(j - jp - 1);
      } else {  // the track appears unstable, or no refinement: the grid point
        const Mode& m = pts[j].modes[static_cast<std::size_t>(k1)];
        c.airspeed = pts[j].airspeed;
        c.kind = m.real_root ? "divergence" : "flutter";
        c.frequency = m.frequency;
        c.bracket = pts[j].airspeed - pts[j - 1].airspeed;
      }
      if (!found || c.airspeed < bd.airspeed) {
        bd.kind = c.kind;
        bd.airspeed = c.airspeed;
        bd.mode = s.tracks[t].name;
        bd.frequency = c.frequency;
        bd.bracket = c.bracket;
        found = true;
      }
      bd.evaluations += c.evaluations;
      bd.failed_evaluations += c.failed;
    }
    return bd;
  }
  return bd;
}

}  // namespace

StabilityResult run(const featherstop::FeatherStopModel& base, const StabilityOptions& o, int jobs) {
  const auto start = std::chrono::steady_clock::now();
  if (o.rotor_speeds.empty() || o.airspeeds.empty())
    throw std::invalid_argument("stability: at least one rotor speed and one airspeed are needed");
  for (std::size_t j = 1; j < o.airspeeds.size(); ++j)
    if (!(o.airspeeds[j] > o.airspeeds[j - 1])) throw std::invalid_argument("stability: airspeeds must increase");
  featherstop::validate(base);
  for (double omega : o.rotor_speeds)
    if (!(omega >= 0.0)) throw std::invalid_argument("stability: rotor speeds must be >= 0");
  StabilityResult res;
  // The one system of the sweep (built at its first point; every point is a parameter of its workspace). Rotor
  // speeds are independent (each one's trim continuation, mode tracking and bisection start afresh), so they run
  // on threads, each thread on a workspace of its own over the shared const system (worker 0: this one).
  OperatingSystem system(base, o.rotor_speeds.front(), o.airspeeds.front());
  const std::size_t nr = o.rotor_speeds.size();
  std::vector<std::unique_ptr<OperatingSystem>> workers(worker_count(nr, jobs));
  std::size_t done = 0;       // points finished, counted in the progress lines
  std::mutex progress_lock;  // one progress call at a time (and the count)
  const std::size_t total = nr * o.airspeeds.size();
  res.sweeps.resize(nr);
  parallel_for_workers(nr, jobs, [&](std::size_t i, std::size_t w) {
    if (w > 0 && !workers[w]) workers[w] = system.worker();
    OperatingSystem& sys = w == 0 ? system : *workers[w];
    const double omega = o.rotor_speeds[i];
    RpmSweep& s = res.sweeps[i];
    s.rotor_speed = omega;
    std::ptrdiff_t warm = -1;  // index of the last trimmed point of this rotor speed
    for (double U : o.airspeeds) {
      const PointResult* near = warm >= 0 ? &s.points[static_cast<std::size_t>(warm)] : nullptr;
      PointResult p = safe_point(sys, omega, U, warm_started(o, base, near, omega, U));
      s.points.push_back(std::move(p));
      if (s.points.back().ok()) warm = static_cast<std::ptrdiff_t>(s.points.size()) - 1;
      if (o.progress) {
        const std::lock_guard<std::mutex> guard(progress_lock);
        o.progress(fmt::format("stability: {:.1f} rpm, {:.2f} m/s ({} of {}){}", omega / kRpmToRadPerSec, U, ++done, total,
                               s.points.back().ok() ? "" : ": " + s.points.back().summary.message));
      }
    }
    std::vector<std::vector<Mode>> modes;
    std::vector<bool> failed;
    for (const auto& p : s.points) {
      modes.push_back(p.modes);
      failed.push_back(!p.ok());
    }
    s.tracks = track_modes(modes, o.tracking, failed);
    s.boundary = locate_boundary(sys, s, o);
    if (o.limit_speed > 0.0) {
      const double need = o.limit_factor * o.limit_speed;
      if (s.boundary.kind == "none") {
        s.boundary.margin = o.airspeeds.back() - need;
        s.boundary.margin_met = o.airspeeds.back() >= need;
      } else {
        s.boundary.margin = s.boundary.airspeed - need;
        s.boundary.margin_met = s.boundary.airspeed >= need;
      }
    }
  });
  // in the order of one thread: the first failed point's summary
  for (const auto& sw : res.sweeps)
    for (const auto& p : sw.points) absorb(res.summary, p.summary);
  for (const auto& sw : res.sweeps)
    for (const auto& p : sw.points)
      if (p.ok() && res.coordinate_names.empty()) res.coordinate_names = p.coordinates;
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace ff::stability
