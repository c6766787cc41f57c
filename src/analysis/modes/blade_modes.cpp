// Blade normal-mode analysis of a rotor: Table I root conditions, eq. 53 effective masses, fan diagrams, output.
#include "core/thread_pool.hpp"
#include "analysis/modes/blade_modes.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "assembly/rotor_summary.hpp"
#include "core/units.hpp"
#include "rotor/blade_kinematics.hpp"  // effective_mass_term (eq. 53)
#include "structure/myklestad.hpp"
#include "structure/rotating_beam_fe.hpp"

namespace ff::analysis {

using structure::BladeModes;
using structure::BladeOperatingPoint;

BladeModes solve_blade_modes(const structure::BladeStructure& blade, const BladeOperatingPoint& point,
                             const structure::BladeModalOptions& options, BladeSolverChoice solver) {
  if (solver == BladeSolverChoice::finite_element) return structure::solve_rotating_beam_fe(blade, point, options);
  return structure::solve_myklestad(blade, point, options);
}

double effective_mass(const BladeModes& modes, const structure::BladeMode& mode,
                      const structure::BladeStructure& blade, double collective) {
  double me = 0.0;
  for (std::size_t i = 0; i < modes.station_radius.size(); ++i) {
    const auto sec = blade.table.at(modes.station_radius[i]);
    const double theta = collective + sec.twist;
    const double m = modes.station_mass[i];
    const double inertia = modes.station_inertia[i];  // I_ci + m_i y_i^2: about the feathering axis
    // eq. 53; the structure's xi is positive lead, the report's (and rotor::effective_mass_term's) lag
    me += rotor::effective_mass_term(m, sec.cg_offset, inertia, theta, mode.flap[i], -mode.lag[i], mode.pitch[i]);
  }
  return me;
}

namespace {

BladeModeCase solve_case(const rotor::RotorModel& rotor, rotor::ModeSet set, double omega, double collective,
                         const structure::BladeModalOptions& options, BladeSolverChoice solver, bool uncoupled) {
  structure::BladeStructure blade = rotor.blade_for(set);
  if (uncoupled)
    for (auto& s : blade.table.sections) s.twist = 0.0;
  BladeModeCase c;
  c.point = {omega, uncoupled ? 0.0 : collective, rotor.precone};
  c.mode_set = set;
  c.uncoupled_reference = uncoupled;
  c.modes = solve_blade_modes(blade, c.point, options, solver);
  for (const auto& m : c.modes.modes) c.effective_mass.push_back(effective_mass(c.modes, m, blade, c.point.collective));
  return c;
}

std::vector<BladeSolverChoice> solvers_of(BladeSolverChoice s) {
  if (s == BladeSolverChoice::both) return {BladeSolverChoice::myklestad, BladeSolverChoice::finite_element};
  return {s};
}

// The rotor summary at sea level at the distinct rotor speeds among `speeds`, in their order.
rotor::RotorSummary sea_level_summary(const rotor::RotorModel& rotor, const std::vector<double>& speeds) {
  std::vector<double> distinct;
  for (double w : speeds)
    if (std::find(distinct.begin(), distinct.end(), w) == distinct.end()) distinct.push_back(w);
  return assembly::rotor_summary(rotor, 0.0, distinct);
}

}  // namespace

std::string delta3_not_used_note(double delta3) {
  return fmt::format(
      "delta-3 ({:.6g} deg, rotor.delta3_deg) is not used by the blade modes: as in the report (Table I, eqs. 44-49) "
      "the root pitch spring is the control stiffness K_theta alone; delta-3 is the eq. 70 kinematic coupling of the "
      "rigid flap (gimbal tilt or hinge flap, not a freedom of these modes) to blade pitch, which the feather-stop "
      "and stability analyses apply",
      delta3 / kDegToRad);
}

BladeModesResult run_blade_modes(const rotor::RotorModel& rotor, const BladeModesRequest& request, int jobs) {
  structure::validate(rotor.blade);
  struct Task {
    BladeSolverChoice solver;
    double omega, collective;
    rotor::ModeSet set;
  };
  std::vector<Task> tasks;
  for (auto solver : solvers_of(request.solver))
    for (double omega : request.rotor_speeds)
      for (double col : request.collectives)
        for (auto set : request.mode_sets) tasks.push_back({solver, omega, col, set});
  BladeModesResult r;
  r.cases.resize(tasks.size());
  parallel_for(tasks.size(), jobs, [&](std::size_t i) {
    const Task& t = tasks[i];
    r.cases[i] = solve_case(rotor, t.set, t.omega, t.collective, request.options, t.solver, false);
  });
  r.summary.counters.points = static_cast<long>(r.cases.size());
  r.notes.push_back(delta3_not_used_note(rotor.delta3));
  std::vector<double> speeds;
  for (const auto& c : r.cases) speeds.push_back(c.point.rotor_speed);
  r.rotor_summary = sea_level_summary(rotor, speeds);
  return r;
}

BladeModesResult run_fan(const rotor::RotorModel& rotor, const FanRequest& request, int jobs) {
  structure::validate(rotor.blade);
  const auto& options = request.options;
  const auto solver = request.solver == BladeSolverChoice::both ? BladeSolverChoice::myklestad : request.solver;
  struct Task {
    rotor::ModeSet set;
    double omega, collective;
    bool uncoupled;
  };
  std::vector<Task> tasks;
  for (auto set : {rotor::ModeSet::collective, rotor::ModeSet::cyclic}) {
    for (double col : request.collectives)
      for (double omega : request.rotor_speeds) tasks.push_back({set, omega, col, false});
    if (request.uncoupled_reference)
      for (double omega : request.rotor_speeds) tasks.push_back({set, omega, 0.0, true});
  }
  const std::size_t total = tasks.size();
  BladeModesResult r;
  r.cases.resize(total);
  const auto progress = [&](std::size_t i) {
    const std::size_t done = i + 1;
    if (total >= 20 && (done % (total / 10) == 0 || done == total))
      std::cerr << fmt::format("fan: {}/{} operating points\n", done, total);
  };
  parallel_for(total, jobs, [&](std::size_t i) {
    const Task& t = tasks[i];
    r.cases[i] = solve_case(rotor, t.set, t.omega, t.collective, options, solver, t.uncoupled);
  }, progress);
  r.summary.counters.points = static_cast<long>(r.cases.size());
  r.notes.push_back(delta3_not_used_note(rotor.delta3));
  r.rotor_summary = sea_level_summary(rotor, request.rotor_speeds);
  return r;
}

BladeModesResult run(const rotor::RotorModel& rotor, const BladeModesRequest& request, int jobs) {
  return run_blade_modes(rotor, request, jobs);
}

BladeModesResult run(const rotor::RotorModel& rotor, const FanRequest& request, int jobs) { return run_fan(rotor, request, jobs); }

}  // namespace ff::analysis
