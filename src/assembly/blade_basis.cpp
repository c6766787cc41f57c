// Blade modal basis for the feather-stop model (Table I root conditions per mode set).
#include "assembly/blade_basis.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "assembly/cache.hpp"
#include "core/derived_store.hpp"
#include "core/interpolation.hpp"
#include "core/units.hpp"
#include "structure/myklestad.hpp"
#include "structure/rotating_beam_fe.hpp"

namespace ff::assembly {

using featherstop::BladeMode;
using featherstop::BladeModeKind;

namespace {
// A shape at the tip R: linear through the two outermost solver stations when they end inboard of R (the
// Myklestad masses sit at segment centres; the finite-element nodes end at R).
double at_tip(const std::vector<double>& r, const std::vector<double>& y, double tip) {
  const std::size_t n = r.size();
  if (n < 2 || !(tip > r[n - 1])) return interp_linear(r, y, tip);
  return y[n - 1] + (y[n - 1] - y[n - 2]) * (tip - r[n - 1]) / (r[n - 1] - r[n - 2]);
}
}  // namespace

namespace {

BladeBasis compute_blade_basis(const rotor::RotorModel& rotor, const std::vector<featherstop::BladeStation>& st,
                               const BladeBasisOptions& o) {
  BladeBasis out;
  rotor::RotorModel for_modes = rotor;
  if (o.root_conditions_of) for_modes.type = *o.root_conditions_of;
  structure::BladeOperatingPoint pt{o.rotor_speed, o.collective, rotor.precone};
  structure::BladeModalOptions opt;
  opt.segments = o.segments;
  for (const auto set : {rotor::ModeSet::collective, rotor::ModeSet::cyclic}) {
    const int wanted = set == rotor::ModeSet::collective ? o.collective_modes : o.cyclic_modes;
    if (wanted == 0) continue;
    const bool skip_rigid = o.gimbal && set == rotor::ModeSet::cyclic &&
                            rotor::table_one(for_modes.type, set).flap == structure::RootBending::pinned;
    opt.mode_count = wanted + (skip_rigid ? 1 : 0) + 1;  // one spare for a rigid rotation left out
    const auto blade = for_modes.blade_for(set);
    const structure::BladeModes modes = o.solver == BladeSolver::finite_element
                                            ? structure::solve_rotating_beam_fe(blade, pt, opt)
                                            : structure::solve_myklestad(blade, pt, opt);
    const std::size_t first = skip_rigid ? 1 : 0;
    if (skip_rigid) out.notes.push_back("cyclic blade mode 1 (rigid flap on the gimbal) left out: the gimbal is its freedom");
    // A zero-frequency mode on a free pinned root at the shaft (Table I's collective lag P of a gimballed
    // rotor) is the rotation of the whole rotor: the azimuth freedom of the simulation, not a blade mode.
    const double rigid_limit = 1e-3 * std::max(o.rotor_speed, 1.0);
    int kept = 0;
    for (std::size_t j = first; j < modes.modes.size(); ++j) {
      const auto& sm = modes.modes[j];
      if (sm.frequency < rigid_limit) {
        out.notes.push_back(fmt::format("{} blade mode {} ({}, {:.3g} Hz) left out: a rigid rotation about the shaft is "
                                        "the azimuth freedom", rotor::to_string(set), j + 1, sm.dominant,
                                        sm.frequency / (2.0 * kPi)));
        continue;
      }
      if (kept == wanted) break;
      ++kept;
      BladeMode mode;
      mode.name = fmt::format("{} {} ({})", rotor::to_string(set), kept, sm.dominant);
      mode.kind = set == rotor::ModeSet::cyclic ? BladeModeKind::cyclic : BladeModeKind::collective;
      mode.frequency = sm.frequency;
      mode.damping_ratio = o.damping_ratio;
      for (const auto& s : st) {
        mode.flap.push_back(interp_linear(modes.station_radius, sm.flap, s.radius));
        mode.lag.push_back(-interp_linear(modes.station_radius, sm.lag, s.radius));  // structure: + lead; here + lag
        mode.torsion.push_back(interp_linear(modes.station_radius, sm.pitch, s.radius));
      }
      out.tip_flap.push_back(at_tip(modes.station_radius, sm.flap, rotor.blade.table.tip_radius));
      out.tip_lag.push_back(-at_tip(modes.station_radius, sm.lag, rotor.blade.table.tip_radius));
      out.modes.push_back(std::move(mode));
    }
  }
  return out;
}

}  // namespace

std::shared_ptr<const BladeBasis> shared_blade_modal_basis(const rotor::RotorModel& rotor,
                                                           const std::vector<featherstop::BladeStation>& st,
                                                           const BladeBasisOptions& o) {
  return shared_derived<BladeBasis>("blade modal basis\n" + fingerprint(rotor, st, o),
                                    [&] { return compute_blade_basis(rotor, st, o); });
}

BladeBasis blade_modal_basis(const rotor::RotorModel& rotor, const std::vector<featherstop::BladeStation>& st,
                             const BladeBasisOptions& o) {
  if (current_derived_store() == nullptr) return compute_blade_basis(rotor, st, o);
  return *shared_blade_modal_basis(rotor, st, o);
}

}  // namespace ff::assembly
