// The maneuver trim of feather-stop runs: the wing and shaft angles for a load factor (docs/THEORY.md,
// Feathering limits, maneuver trim).
#include "analysis/featherstop/featherstop_maneuver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/featherstop/featherstop_airloads.hpp"
#include "analysis/featherstop/featherstop_excitation.hpp"  // tail_load_of
#include "analysis/featherstop/featherstop_operating.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "core/units.hpp"
#include "rotor/blade_kinematics.hpp"

namespace ff::featherstop {

namespace {

// Window mean of a channel over samples [begin, end) of its own time base.
double window_mean(const FeatherStopResult& r, const std::string& name, std::size_t begin, std::size_t end) {
  for (const auto& c : r.channels) {
    if (c.name != name) continue;
    if (end <= begin || end > c.values.size()) break;
    double s = 0.0;
    for (std::size_t i = begin; i < end; ++i) s += c.values[i];
    return s / static_cast<double>(end - begin);
  }
  throw std::logic_error("maneuver trim: no channel " + name);
}

}  // namespace

std::size_t first_sample_at(const std::vector<double>& time, double t) {
  return static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t - 1e-9) - time.begin());
}

SideLift side_lift(const FeatherStopModel& m, const FeatherStopResult& r, std::size_t begin, std::size_t end,
                   std::size_t load_begin, std::size_t load_end, double dalpha) {
  SideLift s;
  const auto nw = m.wing_pylon.modes.size();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nw)), qd = q;
  for (std::size_t i = 0; i < nw; ++i) q(static_cast<Eigen::Index>(i)) = window_mean(r, r.coordinate_names[i], begin, end);
  // the angles as tilted(m, dalpha) has them
  double alpha = m.flight.wing_angle_of_attack, theta = m.wing_pylon.conversion_angle, psi = 0.0;
  if (!std::isnan(dalpha)) {
    alpha += dalpha;
    theta += dalpha;
  }
  for (std::size_t j = 0; j < m.wing_pylon.strips.size(); ++j)  // force along Z_F (down)
    s.wing -= wing_strip_airload_of(m, m.flight.airspeed, alpha, j, q.data(), qd.data(), Eigen::Vector3d::Zero()).force_z;
  const double hx = window_mean(r, "hub_force_X", load_begin, load_end), hy = window_mean(r, "hub_force_Y", load_begin, load_end),
               hz = window_mean(r, "hub_force_Z", load_begin, load_end);
  for (std::size_t i = 0; i < nw; ++i) {
    theta += m.wing_pylon.modes[i].ca.phi_theta * q(static_cast<Eigen::Index>(i));
    psi += m.wing_pylon.modes[i].ca.phi_psi * q(static_cast<Eigen::Index>(i));
  }
  const auto P = rotor::kin::pylon_frame(theta, psi);  // row-major; fixed = P * pylon axes (as the hub loads)
  s.rotor = -(P[6] * hx + P[7] * hy + P[8] * hz);
  // the tail (not tilted: "the wing and shaft angles of attack were adjusted"), no gust (the window is before one)
  if (m.wing_pylon.tail.active()) s.tail = -tail_load_of(m, Gust{}, m.flight.airspeed, -1.0, q.data(), qd.data()).force_z;
  return s;
}

int plunge_mode(const FeatherStopModel& m) {
  const auto& modes = m.wing_pylon.modes;
  for (std::size_t i = 0; i < modes.size(); ++i)
    if (modes[i].rigid_body && modes[i].ca.phi_theta == 0.0 && modes[i].ca.phi_z != 0.0) return static_cast<int>(i);
  return -1;
}

double blade_mass(const FeatherStopModel& m) {
  double blade = 0.0;
  for (const auto& s : m.rotor.stations) blade += s.mass;
  return m.rotor.blade_count * blade;
}

double plunge_mass(const FeatherStopModel& m) {
  const int p = plunge_mode(m);
  if (p < 0) return 0.0;
  const auto& mode = m.wing_pylon.modes[static_cast<std::size_t>(p)];
  return mode.generalized_mass / (mode.ca.phi_z * mode.ca.phi_z) + blade_mass(m);
}

double plunge_load_factor(const FeatherStopModel& m, double lift_increment, double frame_increment) {
  const double M = plunge_mass(m);
  if (!(M > 0.0)) throw std::logic_error("plunge_load_factor: the model has no rigid-body plunge");
  return 1.0 + (lift_increment + blade_mass(m) * kStandardGravity * frame_increment) / (M * kStandardGravity);
}

FeatherStopModel tilted(const FeatherStopModel& base, double dalpha) {
  FeatherStopModel m = base;
  m.flight.wing_angle_of_attack += dalpha;
  m.interference.placement.angle_of_attack += dalpha;
  m.wing_pylon.conversion_angle += dalpha;
  return m;
}

double maneuver_first_angle(const FeatherStopModel& m, double load_factor, double weight) {
  double lift_slope = 0.0;
  const double qdyn = 0.5 * m.flight.density * m.flight.airspeed * m.flight.airspeed;
  for (const auto& s : m.wing_pylon.strips) lift_slope += qdyn * s.section.lift_slope * s.section.chord * s.section.length;
  const double need = 0.5 * (load_factor - 1.0) * weight;  // per side (the model is one of two)
  return need / lift_slope;
}

ManeuverTrim maneuver_trim(double first_angle, double load_factor,
                           const std::function<bool(double angle, double& achieved)>& run_at) {
  ManeuverTrim t;
  double dalpha = first_angle;
  for (int pass = 0; pass < 2; ++pass) {
    double n_at = 0.0;
    t.last_ok = run_at(dalpha, n_at);
    ++t.runs;
    if (!t.last_ok) break;
    t.load_factor = n_at;
    t.angle = dalpha;
    const double err = (n_at - load_factor) / (load_factor - 1.0);
    if (pass == 1 || std::abs(err) < 0.01 || !((n_at - 1.0) * (load_factor - 1.0) > 0.0)) break;
    dalpha *= (load_factor - 1.0) / (n_at - 1.0);
  }
  return t;
}

LoadFactorTrim load_factor_trim(const FeatherStopModel& model, const RunOptions& options,
                                double load_factor, double weight, double settle_time) {
  if (!(weight > 0.0) || !(load_factor > 0.0) || std::abs(load_factor - 1.0) <= 1e-9)
    throw std::invalid_argument("load-factor trim: the weight must be > 0 and the load factor > 0 and not 1");
  if (model.wing_pylon.strips.empty()) throw std::invalid_argument("load-factor trim: needs wing strips (the wing's lift)");
  LoadFactorTrim t;
  t.load_factor = load_factor;
  t.weight = weight;
  const double omega = model.rotor.speed.schedule.value(0.0);
  // One system at the operating point; the wing and shaft angle of each run a parameter of its workspace (tilted()'s
  // angles: DynamicsWorkspace::set_tilt), not a tilted model.
  const FeatherStopDynamics system(operating_model(model, omega, model.flight.airspeed));
  const FeatherStopModel& op = system.model();
  DynamicsWorkspace ws(system);
  const bool locked = gimbal_locked_at(model.rotor.flapping, model.rotor.gimbal.lockout, omega);
  const bool turning = omega > 0.0;
  const double period = turning ? 2.0 * kPi / omega : 0.0;
  const double end = settle_time + (turning ? period : 0.5);
  RunOptions ro = options;
  ro.progress = nullptr;
  ro.stop_requested = nullptr;
  ro.initial = InitialCondition::trimmed;
  ro.trim.windmilling = false;
  ro.end_time = end;
  auto run_once = [&](double dalpha) {  // NaN: untilted
    ++t.runs;
    ws.set_tilt(dalpha);
    FeatherStopResult r = simulate(system, ws, ro, locked);
    if (!r.summary.ok()) absorb(t.summary, Summary{r.summary.status, "load-factor trim run: " + r.summary.message, {}});
    return r;
  };
  const FeatherStopResult steady = run_once(std::nan(""));
  if (!steady.summary.ok()) return t;
  // the window: whole revolutions ending at the run's end (rotating; the closing sample left out), or the settled part
  const std::vector<double>& lt = steady.load_time.empty() ? steady.time : steady.load_time;
  std::size_t w0 = first_sample_at(lt, settle_time);
  const std::size_t m1 = first_sample_at(lt, end + 1e-12);
  if (turning) w0 = first_sample_at(lt, end - std::floor((end - settle_time) / period + 1e-9) * period);
  const std::size_t w1 = turning ? std::max(w0 + 1, m1 > 0 ? m1 - 1 : 0) : m1;
  const std::size_t s0 = first_sample_at(steady.time, lt[w0]), s1 = first_sample_at(steady.time, lt[std::min(w1, lt.size() - 1)]);
  const SideLift l1 = side_lift(op, steady, s0, s1, w0, w1);
  t.wing_lift_1g = l1.wing;
  t.rotor_lift_1g = l1.rotor;
  // a rigid-body plunge: n is the free aircraft's acceleration, each run in the frame accelerating with it (as the
  // feathering limits' maneuver, docs/THEORY.md), the frame's n from the last run's load factor per angle
  const bool free_plunge = plunge_mode(op) >= 0;
  const double first_angle =
      maneuver_first_angle(op, load_factor, free_plunge ? 2.0 * plunge_mass(op) * kStandardGravity : weight);
  double n_per_angle = (load_factor - 1.0) / first_angle;
  const ManeuverTrim trim = maneuver_trim(first_angle, load_factor, [&](double da, double& achieved) {
    const double frame = free_plunge ? n_per_angle * da : 0.0;
    ws.set_frame_acceleration(frame * kStandardGravity);
    const FeatherStopResult r = run_once(da);
    if (!r.summary.ok()) return false;
    const SideLift ln = side_lift(op, r, s0, s1, w0, w1, da);
    t.wing_lift_increment = ln.wing - l1.wing;
    t.rotor_lift_increment = ln.rotor - l1.rotor;
    if (free_plunge) {
      achieved = plunge_load_factor(op, t.wing_lift_increment + t.rotor_lift_increment + ln.tail - l1.tail, frame);
      if (achieved != 1.0) n_per_angle = (achieved - 1.0) / da;
    } else {
      achieved = 1.0 + 2.0 * (t.wing_lift_increment + t.rotor_lift_increment) / weight;
    }
    return true;
  });
  t.angle = trim.angle;
  t.achieved_load_factor = trim.load_factor;
  t.model = tilted(model, trim.angle);
  if (free_plunge) {  // the frame of n
    t.model.flight.frame_acceleration = (trim.load_factor - 1.0) * kStandardGravity;
    t.model.flight.gravity += t.model.flight.frame_acceleration;
  }
  if (!trim.last_ok && t.summary.ok()) absorb(t.summary, Summary{Status::not_converged, "load-factor trim: a run failed", {}});
  return t;
}

}  // namespace ff::featherstop
