// Gust and maneuver limits during feathering: feather-stop runs at constant rpm (docs/THEORY.md, Feathering limits).
#include "analysis/limits/feathering_limits.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/featherstop/featherstop_maneuver.hpp"
#include "analysis/featherstop/featherstop_operating.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "analysis/stability/linear_system.hpp"  // trim_equilibrium: the windmilling collective
#include "assembly/rotor_summary.hpp"
#include "core/diagnostics.hpp"
#include "core/thread_pool.hpp"
#include "core/units.hpp"

namespace ff::limits {

using featherstop::FeatherStopModel;
using featherstop::FeatherStopResult;

namespace {

const featherstop::Channel* find_channel(const FeatherStopResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.name == name) return &c;
  return nullptr;
}

// First sample index at or after t (samples of `time`).
std::size_t index_at(const std::vector<double>& time, double t) { return featherstop::first_sample_at(time, t); }

// max over blades and samples of |B + u D| (about the window means when about_mean).
double peak_of(const StationHistory& B, const StationHistory& D, std::size_t begin, std::size_t end, double u,
               bool about_mean, int* blade = nullptr, std::size_t* sample = nullptr) {
  double best = 0.0;
  for (std::size_t k = 0; k < B.flap.size(); ++k) {
    double mf = 0.0, ml = 0.0;
    if (about_mean && end > begin) {
      for (std::size_t i = begin; i < end; ++i) {
        mf += B.flap[k][i] + u * D.flap[k][i];
        ml += B.lag[k][i] + u * D.lag[k][i];
      }
      mf /= static_cast<double>(end - begin);
      ml /= static_cast<double>(end - begin);
    }
    for (std::size_t i = begin; i < end; ++i) {
      const double v = std::hypot(B.flap[k][i] + u * D.flap[k][i] - mf, B.lag[k][i] + u * D.lag[k][i] - ml);
      if (v > best) {
        best = v;
        if (blade) *blade = static_cast<int>(k) + 1;
        if (sample) *sample = i;
      }
    }
  }
  return best;
}

StationHistory zero_like(const StationHistory& h) {
  StationHistory z = h;
  for (auto& b : z.flap) std::fill(b.begin(), b.end(), 0.0);
  for (auto& b : z.lag) std::fill(b.begin(), b.end(), 0.0);
  return z;
}

// (A - B) / scale on the first `n` samples (A and B share their sample times there).
StationHistory difference(const StationHistory& A, const StationHistory& B, double scale, std::size_t n) {
  StationHistory d;
  d.time.assign(A.time.begin(), A.time.begin() + static_cast<std::ptrdiff_t>(n));
  for (std::size_t k = 0; k < A.flap.size(); ++k) {
    d.flap.emplace_back(n);
    d.lag.emplace_back(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(A.time[i] - B.time[i]) > 1e-9) throw std::logic_error("limits: runs sampled at different times");
      d.flap[k][i] = (A.flap[k][i] - B.flap[k][i]) / scale;
      d.lag[k][i] = (A.lag[k][i] - B.lag[k][i]) / scale;
    }
  }
  return d;
}

}  // namespace

namespace {

std::string describe(const Summary& s) { return std::string(to_string(s.status)) + (s.message.empty() ? "" : ": " + s.message); }

}  // namespace

StationHistory station_history(const FeatherStopResult& r, int blade_count) {
  StationHistory h;
  h.time = r.load_time.empty() ? r.time : r.load_time;
  for (int k = 1; k <= blade_count; ++k) {
    const auto* f = find_channel(r, fmt::format("blade{}_station_flap_moment", k));
    const auto* l = find_channel(r, fmt::format("blade{}_station_lag_moment", k));
    if (f == nullptr || l == nullptr) throw std::logic_error("limits: the run has no load-station channels");
    h.flap.push_back(f->values);
    h.lag.push_back(l->values);
    h.flap.back().resize(h.time.size());
    h.lag.back().resize(h.time.size());
  }
  return h;
}

double limit_scale(const StationHistory& B, const StationHistory& D, std::size_t begin, std::size_t end, double allowable,
                   int sign, bool about_mean, double tolerance) {
  const double s = sign >= 0 ? 1.0 : -1.0;
  const double f0 = peak_of(B, D, begin, end, 0.0, about_mean);
  if (!(f0 < allowable)) return 0.0;
  const double d = peak_of(zero_like(B), D, begin, end, 1.0, about_mean);
  if (!(d > 0.0)) return s * std::numeric_limits<double>::infinity();
  // f is convex in u with f(0) < allowable: one crossing on each side; bracket it, then bisect.
  double lo = 0.0, hi = (allowable - f0) / d;  // f(hi) >= allowable (triangle inequality: f <= f0 + |u| d)
  hi = std::max(hi, 1e-30);
  for (int i = 0; i < 200 && peak_of(B, D, begin, end, s * hi, about_mean) < allowable; ++i) hi *= 2.0;
  while (hi - lo > tolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    (peak_of(B, D, begin, end, s * mid, about_mean) < allowable ? lo : hi) = mid;
  }
  return s * 0.5 * (lo + hi);
}

FeatheringLimitsResult run(const FeatherStopModel& base, const featherstop::RunOptions& options,
                           const FeatheringLimitsRequest& q, std::ostream* progress, int jobs) {
  if (!(q.gust_amplitude > 0.0) || !(q.gust_length > 0.0) || !(q.airspeed > 0.0))
    throw std::invalid_argument("limits: gust amplitude, gust length and airspeed must be > 0");
  if (!(q.hover_rotor_speed > 0.0)) throw std::invalid_argument("limits: the hover rotor speed must be > 0");
  if (q.maneuver && (!(q.weight > 0.0) || !(q.load_factor > 1.0)))
    throw std::invalid_argument("limits: the maneuver needs the aircraft weight > 0 and a load factor > 1");
  if (base.wing_pylon.strips.empty() && q.maneuver)
    throw std::invalid_argument("limits: the maneuver trim needs wing strips (the wing's lift)");
  FeatheringLimitsResult result;
  const int nb = base.rotor.blade_count;
  const double gust_time = q.gust_length / q.airspeed;  // the 1-cosine gust lasts L_g / U
  const double gust_end = q.settle_time + gust_time + q.ring_time;
  std::mutex progress_lock;  // whole lines from the threads
  auto say = [&](const std::string& s) {
    if (!progress) return;
    const std::lock_guard<std::mutex> guard(progress_lock);
    *progress << "limits: " + s + "\n" << std::flush;
  };
  result.wing_angle_of_attack = base.flight.wing_angle_of_attack;
  result.plunge_weight = featherstop::plunge_mass(base) * kStandardGravity;
  // One feather-stop system for the whole analysis (built at the first rotor speed that gets that far; a model that
  // fails its check fails every point the same way): every rotor speed, windmilling collective, gust and maneuver
  // angle below is a parameter of its workspaces (the trim's, and `ws` for the runs), as in a system built from
  // operating_model at that rpm with the gust or tilted() angles: no model copy or rebuilt system per run. The
  // rotor speeds share nothing else, so once it is built they run on threads, each with workspaces of its own.
  FeatherStopModel model = base;
  model.rotor.load_station_radius = q.load_station_radius;
  struct Worker {
    std::unique_ptr<stability::OperatingSystem> system;  // the trim's workspace
    std::optional<featherstop::DynamicsWorkspace> ws;    // the runs'
  };
  const std::size_t nr = q.rotor_speeds.size();
  std::vector<Worker> workers(worker_count(nr, jobs));
  std::vector<LimitsPoint> points(nr);
  auto point_at = [&](std::size_t index, Worker& w) {
    const double omega = q.rotor_speeds[index];
    LimitsPoint& p = points[index];
    p.rotor_speed = omega;
    p.rpm_percent = 100.0 * omega / q.hover_rotor_speed;
    p.gust_allowable = q.gust_allowable.at(p.rpm_percent);
    p.maneuver_allowable = q.maneuver_allowable.at(p.rpm_percent);
    const std::string where = fmt::format("{:.1f} rpm ({:.0f} % hover)", omega / kRpmToRadPerSec, p.rpm_percent);
    // The maneuver load: the oscillatory load over whole revolutions when the rotor turns, the static one at rest.
    const bool turning = omega > 0.0;
    const double period = turning ? 2.0 * kPi / omega : 0.0;
    const double maneuver_end = q.settle_time + std::max(gust_time + q.ring_time, turning ? period : 0.0);
    const double steady_end = q.maneuver ? std::max(gust_end, maneuver_end) : gust_end;
    try {
      // Constant rpm at the windmilling collective (zero rotor torque: the collective a slow feathering passes
      // through at this rpm; at 0 rpm zero aerodynamic torque at rest, the feathered collective).
      if (!w.system) {
        w.system = std::make_unique<stability::OperatingSystem>(model, omega, q.airspeed);
        w.ws.emplace(w.system->dynamics());
      }
      stability::OperatingSystem* const system = w.system.get();
      featherstop::DynamicsWorkspace* const ws = &*w.ws;
      const FeatherStopModel& op = system->model();  // the rotor speed, collective, gust and tilt: ws's parameters
      stability::TrimSettings ts = q.trim;
      ts.windmilling = true;
      const auto eq = stability::trim_equilibrium(*system, omega, q.airspeed, ts);
      p.collective = eq.collective;
      p.trim_torque = eq.torque;
      ws->set_rotor_speed(omega);
      ws->set_airspeed(q.airspeed);
      ws->set_collective(eq.collective);
      ws->set_collective_offset(0.0);
      const bool locked = system->gimbal_locked(omega);
      say(fmt::format("{}: windmilling collective {:.2f} deg", where, eq.collective / kDegToRad));

      featherstop::RunOptions ro = options;
      ro.progress = nullptr;
      ro.initial = featherstop::InitialCondition::trimmed;
      ro.trim.windmilling = false;
      // one run: the gust (none: Gust{}), the wing and shaft angle increment (NaN: none) and the frame's upward
      // acceleration (a free aircraft's maneuver; 0: none) set on the workspace
      auto simulate = [&](const std::string& name, const featherstop::Gust& gust, double tilt, double end,
                          double frame_acceleration = 0.0) {
        ro.end_time = end;
        say(fmt::format("{}: run {} to {:.3f} s", where, name, end));
        ws->set_gust(gust);
        ws->set_tilt(tilt);
        ws->set_frame_acceleration(frame_acceleration);
        FeatherStopResult r = featherstop::simulate(system->dynamics(), *ws, ro, locked);
        LimitsRun lr;
        lr.name = name;
        lr.summary = r.summary;
        absorb(p.summary, Summary{r.summary.status, r.summary.ok() ? "" : name + " run: " + r.summary.message, {}});
        p.summary.counters.steps += r.statistics.steps;
        p.summary.counters.evaluations += r.statistics.rhs_evaluations;
        p.runs.push_back(lr);
        return r;
      };
      // The limit search on u (gust velocity or angle increment), from the linear estimate: each step a run. The
      // load need not be monotonic in u (stall, the azimuth of the peak), so the search keeps a bracket: below, the
      // largest u known to stay under the allowable (u0 with load f0 to start); above, the smallest known to reach
      // it. Without one above it steps out (the secant from below, 1.1 to 3 times u); with both, Illinois steps.
      // Ends within 0.1 % of the allowable or after q.limit_iterations steps; not converged, the limit is the
      // bracket's lower end (a verified safe value). Without iterations only the run at the estimate, with
      // check_limits. `last`: the load at the returned limit (< 0: not run); `above`: a known load above.
      auto iterate_limit = [&](const std::string& name, double u0, double f0, double guess, double allowable,
                               const std::function<double(const std::string&, double)>& load_at, double& last,
                               double u_above = 0.0, double f_above = -1.0) {
        if (q.limit_iterations <= 0) {
          if (q.check_limits) {
            last = load_at("check_" + name, guess);
            ++p.limit_runs;
          }
          return guess;
        }
        double lo = u0, flo = f0, hi = u_above, fhi = f_above;
        bool have_hi = f_above >= allowable;
        int side = 0;  // Illinois: which end was kept last (-1 lo, +1 hi)
        double u = guess;
        for (int k = 0; k <= q.limit_iterations; ++k) {
          const double f = load_at(name, u);
          ++p.limit_runs;
          if (f < 0.0) break;
          if (std::abs(f / allowable - 1.0) < 1e-3) {
            last = f;
            return u;
          }
          if (f < allowable) {
            if (std::abs(u) > std::abs(lo)) {
              lo = u;
              flo = f;
            }
            if (side == -1 && have_hi) fhi = allowable + 0.5 * (fhi - allowable);
            side = -1;
          } else {
            if (!have_hi || std::abs(u) < std::abs(hi)) {
              hi = u;
              fhi = f;
              have_hi = true;
            }
            if (side == +1) flo = allowable - 0.5 * (allowable - flo);
            side = +1;
          }
          if (have_hi) {
            u = lo + (allowable - flo) * (hi - lo) / (fhi - flo);
          } else {
            // the secant from (u0, f0) through this run (below the allowable), 1.1 to 3 times this u
            const double next = u0 + (u - u0) * (allowable - f0) / (f - f0);
            const double ratio = next / u;
            u *= std::clamp(std::isfinite(ratio) ? ratio : 3.0, 1.1, 3.0);
          }
        }
        last = flo;
        p.notes.push_back(fmt::format("{}: not within 0.1 % of the allowable after {} runs; the limit is the largest value "
                                      "run below it ({:.1f} % of the allowable)", name, q.limit_iterations + 1,
                                      100.0 * flo / allowable));
        return lo;
      };
      auto gust_of = [&](double amplitude, featherstop::GustProfile shape) {
        featherstop::Gust g;
        auto& v = g.vertical;  // upward (eq. 142)
        v.shape = shape;
        v.amplitude = amplitude;
        v.start_time = q.settle_time;
        v.length = q.gust_length;
        return g;
      };
      const double no_tilt = std::nan("");
      const FeatherStopResult steady = simulate("steady", featherstop::Gust{}, no_tilt, steady_end);
      if (!steady.summary.ok()) throw SolverError("the no-gust run stopped: " + steady.summary.message);
      const StationHistory H0 = station_history(steady, nb);
      const std::size_t g0 = index_at(H0.time, q.settle_time), g1 = index_at(H0.time, gust_end + 1e-12);
      auto mark = [&](std::size_t run, const StationHistory& B, const StationHistory& D, double u, std::size_t b,
                      std::size_t e) {
        int blade = 1;
        std::size_t at = b;
        p.runs[run].peak = peak_of(B, D, b, e, u, false, &blade, &at);
        p.runs[run].peak_blade = blade;
        p.runs[run].peak_time = at < B.time.size() ? B.time[at] : 0.0;
      };
      const StationHistory Z = zero_like(H0);
      mark(0, H0, Z, 0.0, g0, g1);
      p.steady_peak = p.runs[0].peak;

      // ---- gust: the increment per unit gust, its linearity (1-cosine), the limit gust up and down; the sharp-edged
      // gust (a step at settle_time, held) over the same window
      auto gust_limits = [&](featherstop::GustProfile shape, const std::string& tag, GustLimits& out) {
        const FeatherStopResult g = simulate("gust" + tag, gust_of(q.gust_amplitude, shape), no_tilt, gust_end);
        const std::size_t run = p.runs.size() - 1;
        if (!g.summary.ok()) return;
        const StationHistory H = station_history(g, nb);
        const std::size_t n = std::min(H.time.size(), g1);
        mark(run, H, zero_like(H), 0.0, g0, n);
        out.peak = p.runs[run].peak;
        const StationHistory D = difference(H, H0, q.gust_amplitude, n);
        out.increment_per_unit_gust = peak_of(zero_like(D), D, g0, n, 1.0, false);
        if (q.linearity_ratio > 0.0 && shape == featherstop::GustProfile::one_minus_cosine) {
          const double a2 = q.linearity_ratio * q.gust_amplitude;
          const FeatherStopResult g2 = simulate("gust_small", gust_of(a2, shape), no_tilt, gust_end);
          if (g2.summary.ok()) {
            const StationHistory H2 = station_history(g2, nb);
            mark(p.runs.size() - 1, H2, zero_like(H2), 0.0, g0, std::min(n, H2.time.size()));
            const StationHistory D2 = difference(H2, H0, a2, std::min(n, H2.time.size()));
            const StationHistory dd = difference(D, D2, 1.0, D2.time.size());
            p.linearity_deviation = peak_of(zero_like(dd), dd, g0, dd.time.size(), 1.0, false) /
                                    std::max(out.increment_per_unit_gust, 1e-300);
          }
        }
        const StationHistory B = difference(H0, Z, 1.0, n);
        out.limit_gust_up = out.limit_gust_up_linear = limit_scale(B, D, g0, n, p.gust_allowable, +1);
        out.limit_gust_down = out.limit_gust_down_linear = -limit_scale(B, D, g0, n, p.gust_allowable, -1);
        auto gust_peak = [&](const std::string& name, double u) {
          const FeatherStopResult c = simulate(name, gust_of(u, shape), no_tilt, gust_end);
          if (!c.summary.ok()) return -1.0;
          const StationHistory Hc = station_history(c, nb);
          mark(p.runs.size() - 1, Hc, zero_like(Hc), 0.0, g0, std::min(n, Hc.time.size()));
          return p.runs.back().peak;
        };
        if (std::isfinite(out.limit_gust_up) && out.limit_gust_up > 0.0)
          out.limit_gust_up = out.peak < p.gust_allowable
                                  ? iterate_limit("limit_gust_up" + tag, q.gust_amplitude, out.peak, out.limit_gust_up,
                                                  p.gust_allowable, gust_peak, out.check_up_peak)
                                  : iterate_limit("limit_gust_up" + tag, 0.0, p.steady_peak, out.limit_gust_up, p.gust_allowable,
                                                  gust_peak, out.check_up_peak, q.gust_amplitude, out.peak);
        if (std::isfinite(out.limit_gust_down) && out.limit_gust_down > 0.0)
          out.limit_gust_down = -iterate_limit("limit_gust_down" + tag, 0.0, p.steady_peak, -out.limit_gust_down,
                                               p.gust_allowable, gust_peak, out.check_down_peak);
        out.limit_gust = std::min(out.limit_gust_up, out.limit_gust_down);
        out.done = true;
        if (out.limit_gust == 0.0) p.notes.push_back("the no-gust load already reaches the gust allowable");
      };
      {
        GustLimits c;
        gust_limits(featherstop::GustProfile::one_minus_cosine, "", c);
        if (c.done) {
          p.gust_peak = c.peak;
          p.increment_per_unit_gust = c.increment_per_unit_gust;
          p.limit_gust_up = c.limit_gust_up;
          p.limit_gust_down = c.limit_gust_down;
          p.limit_gust = c.limit_gust;
          p.limit_gust_up_linear = c.limit_gust_up_linear;
          p.limit_gust_down_linear = c.limit_gust_down_linear;
          p.check_gust_peak = c.check_up_peak;
          p.check_gust_down_peak = c.check_down_peak;
        }
      }
      if (q.sharp_edged) gust_limits(featherstop::GustProfile::sharp_edged, "_sharp", p.sharp_gust);

      // ---- maneuver: the wing and shaft angle for the load factor, the load per g, the limit load factor
      if (q.maneuver) {
        const std::size_t m1 = index_at(H0.time, maneuver_end + 1e-12);
        // the window: whole revolutions ending at the run's end (rotating), or the settled part (at rest)
        std::size_t w0 = index_at(H0.time, q.settle_time);
        if (turning) {
          const double revs = std::floor((maneuver_end - q.settle_time) / period + 1e-9);
          w0 = index_at(H0.time, maneuver_end - revs * period);
        }
        // the closing sample left out when turning: uniform samples over whole revolutions
        const std::size_t w1 = turning ? std::max(w0 + 1, m1 > 0 ? m1 - 1 : 0) : m1;
        const std::vector<double>& st = steady.time;
        const std::size_t s0 = index_at(st, H0.time[w0]), s1 = index_at(st, H0.time[std::min(w1, H0.time.size() - 1)]);
        p.maneuver_load_kind = turning ? "oscillatory" : "static";
        p.maneuver_load_1g = peak_of(H0, Z, w0, w1, 0.0, turning);
        const SideLift l1 = side_lift(op, steady, s0, s1, w0, w1);
        p.wing_lift_1g = l1.wing;
        p.rotor_lift_1g = l1.rotor;
        // With a rigid-body plunge the aircraft is free: the load factor is its vertical acceleration
        // (plunge_load_factor: the lift increment of wing, rotor and tail over the plunging weight), each run seen
        // from the frame that accelerates with it (the workspace's frame acceleration (n - 1) g0: every mass's
        // apparent weight, the rigid-body coordinates at rest there, their start balanced in it), n of the frame
        // from the last run's load factor per angle. Held, n counts the lift against limits.aircraft.weight
        // (docs/THEORY.md, Feathering limits, held or free).
        const bool free_plunge = featherstop::plunge_mode(op) >= 0;
        const double side_weight = free_plunge ? result.plunge_weight : 0.5 * q.weight;
        if (free_plunge && std::abs(result.plunge_weight / (0.5 * q.weight) - 1.0) > 0.05)
          p.notes.push_back(fmt::format("the load factor is the model's plunge acceleration: its plunging weight {:.6g} N "
                                        "per side is {:.3f} times limits.aircraft.weight / 2",
                                        result.plunge_weight, result.plunge_weight / (0.5 * q.weight)));
        const double first_angle = maneuver_first_angle(op, q.load_factor, 2.0 * side_weight);
        double n_per_angle = (q.load_factor - 1.0) / first_angle;
        // one run at a wing and shaft angle increment: the maneuver load (and its history) and the load factor
        StationHistory Hn;
        double n_at = 0.0;
        auto maneuver_at = [&](const std::string& name, double da) {
          const double frame = free_plunge ? n_per_angle * da : 0.0;
          const FeatherStopResult r = simulate(name, featherstop::Gust{}, da, maneuver_end, frame * kStandardGravity);
          if (!r.summary.ok()) return -1.0;
          const SideLift ln = side_lift(op, r, s0, s1, w0, w1, da);
          p.wing_lift_increment = ln.wing - l1.wing;
          p.rotor_lift_increment = ln.rotor - l1.rotor;
          if (free_plunge) {
            n_at = featherstop::plunge_load_factor(op, p.wing_lift_increment + p.rotor_lift_increment + ln.tail - l1.tail,
                                                   frame);
            if (da != 0.0 && n_at != 1.0) n_per_angle = (n_at - 1.0) / da;
          } else {
            n_at = 1.0 + 2.0 * (p.wing_lift_increment + p.rotor_lift_increment) / q.weight;
          }
          Hn = station_history(r, nb);
          int blade = 1;
          std::size_t at = w0;
          p.runs.back().peak = peak_of(Hn, zero_like(Hn), w0, std::min(w1, Hn.time.size()), 0.0, turning, &blade, &at);
          p.runs.back().oscillatory = p.runs.back().peak;
          p.runs.back().peak_blade = blade;
          p.runs.back().peak_time = at < Hn.time.size() ? Hn.time[at] : 0.0;
          return p.runs.back().peak;
        };
        // the first angle from the wing strips' lift slope (rigid wing); one secant step on the measured lift
        double load = -1.0;
        int pass = 0;
        const ManeuverTrim trim = maneuver_trim(first_angle, q.load_factor,
                                                [&](double da, double& achieved) {
                                                  load = maneuver_at(pass++ == 0 ? "maneuver" : "maneuver_trimmed", da);
                                                  achieved = n_at;
                                                  return load >= 0.0;
                                                });
        p.achieved_load_factor = trim.load_factor;
        p.maneuver_alpha = trim.angle;
        const double wing_lift = p.wing_lift_increment, rotor_lift = p.rotor_lift_increment;
        if (load >= 0.0 && p.achieved_load_factor > 1.0) {
          const std::size_t n = std::min(Hn.time.size(), m1);
          p.maneuver_load_n = load;
          const double dn = p.achieved_load_factor - 1.0;
          p.alpha_per_g = p.maneuver_alpha / dn;
          p.maneuver_load_per_g = (p.maneuver_load_n - p.maneuver_load_1g) / dn;
          const StationHistory E = difference(Hn, H0, dn, n), B = difference(H0, Z, 1.0, n);
          const double u = limit_scale(B, E, w0, std::min(w1, n), p.maneuver_allowable, +1, turning);
          p.limit_load_factor = p.limit_load_factor_linear = 1.0 + u;
          if (u == 0.0) p.notes.push_back("the 1 g maneuver load already reaches the maneuver allowable");
          p.maneuver_done = true;
          if (std::isfinite(u) && u > 0.0) {
            // the search runs on the angle; the limit load factor is the one its last run achieves
            const bool below = p.maneuver_load_n < p.maneuver_allowable;
            const double da = below ? iterate_limit("limit_maneuver", p.maneuver_alpha, p.maneuver_load_n, p.alpha_per_g * u,
                                                    p.maneuver_allowable, maneuver_at, p.check_maneuver_load)
                                    : iterate_limit("limit_maneuver", 0.0, p.maneuver_load_1g, p.alpha_per_g * u,
                                                    p.maneuver_allowable, maneuver_at, p.check_maneuver_load, p.maneuver_alpha,
                                                    p.maneuver_load_n);
            if (p.check_maneuver_load >= 0.0) {
              // the load factor of the run at the returned angle (rerun when the search ended elsewhere)
              if (q.limit_iterations > 0 && p.runs.back().peak != p.check_maneuver_load) (void)maneuver_at("limit_maneuver_final", da);
              p.check_load_factor = n_at;
              if (q.limit_iterations > 0) p.limit_load_factor = n_at;
            }
          }
          if (q.push_over) {
            // the push-over: the same load per g downward (angle below the 1-g one), the limit n < 1
            const double ud = limit_scale(B, E, w0, std::min(w1, n), p.maneuver_allowable, -1, turning);
            p.limit_load_factor_down = p.limit_load_factor_down_linear = 1.0 + ud;
            p.push_over_done = true;
            if (std::isfinite(ud) && ud < 0.0) {
              const double da = iterate_limit("limit_pushover", 0.0, p.maneuver_load_1g, p.alpha_per_g * ud,
                                              p.maneuver_allowable, maneuver_at, p.check_maneuver_load_down);
              if (p.check_maneuver_load_down >= 0.0) {
                if (q.limit_iterations > 0 && p.runs.back().peak != p.check_maneuver_load_down)
                  (void)maneuver_at("limit_pushover_final", da);
                p.check_load_factor_down = n_at;
                if (q.limit_iterations > 0) p.limit_load_factor_down = n_at;
              }
            }
          }
        }
        p.wing_lift_increment = wing_lift;  // the trim's (n = load_factor), not the limit search's
        p.rotor_lift_increment = rotor_lift;
        if (load >= 0.0 && !(p.achieved_load_factor > 1.0)) {
          p.notes.push_back("the maneuver trim gave no lift increment");
          absorb(p.summary, Summary{Status::not_converged, "maneuver trim: no lift increment", {}});
        }
      }
      p.summary.counters.points = 1;
      say(fmt::format("{}: {}", where, p.summary.ok() ? "done" : describe(p.summary)));
    } catch (const stability::PointError& e) {
      absorb(p.summary, Summary{e.status, "trim: " + std::string(e.what()), {}});
      say(fmt::format("{}: {}", where, describe(p.summary)));
    } catch (const SolverError& e) {
      absorb(p.summary, Summary{Status::not_converged, e.what(), {}});
      say(fmt::format("{}: {}", where, describe(p.summary)));
    } catch (const std::exception& e) {
      absorb(p.summary, Summary{Status::failed, e.what(), {}});
      say(fmt::format("{}: {}", where, describe(p.summary)));
    }
  };
  // Built ahead at the first rotor speed, as its point would build it; if that fails, the points in order on this
  // thread until one builds it (each records why it could not). Then the rest on up to `jobs` threads, worker 0
  // on this system, the others on workspaces of their own over it.
  if (nr > 0) {
    try {
      workers[0].system = std::make_unique<stability::OperatingSystem>(model, q.rotor_speeds.front(), q.airspeed);
      workers[0].ws.emplace(workers[0].system->dynamics());
    } catch (const std::exception&) {
      workers[0] = Worker{};
    }
  }
  std::size_t first = 0;
  while (first < nr && !workers[0].system) point_at(first++, workers[0]);
  parallel_for_workers(nr - first, jobs, [&](std::size_t k, std::size_t w) {
    Worker& mine = workers[w];
    if (!mine.system) {
      mine.system = workers[0].system->worker();  // only reads the built system's const parts
      mine.ws.emplace(mine.system->dynamics());
    }
    point_at(first + k, mine);
  });
  for (auto& p : points) {
    absorb(result.summary, p.summary);
    result.points.push_back(std::move(p));
  }
  result.summary.counters.points = static_cast<long>(result.points.size());
  return result;
}

FeatheringLimitsResult run_case(const FeatheringLimitsCase& c, std::ostream* progress, int jobs) {
  auto result = run(c.featherstop.model, c.featherstop.options, c.request, progress, jobs);
  if (c.featherstop.inputs.rotor)
    result.rotor_summary =
        assembly::rotor_summary(*c.featherstop.inputs.rotor, c.featherstop.model.flight.density, c.request.rotor_speeds);
  return result;
}

}  // namespace ff::limits
