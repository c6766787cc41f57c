// Derived-model cache and the fingerprints of its keys.
#include "assembly/cache.hpp"

#include <utility>

namespace ff::assembly {

std::string fingerprint(const rotor::RotorModel& r, const std::vector<featherstop::BladeStation>& strips,
                        const BladeBasisOptions& o) {
  KeyWriter k;
  k.add(static_cast<int>(r.type));
  k.add(r.blade_count);
  for (double v : {r.precone, r.hub_restraint, r.flap_hinge_spring, r.lag_hinge_spring, r.blade.root.radius,
                   r.blade.root.pitch_spring, r.blade.table.tip_radius})
    k.add(v);
  k.add(static_cast<int>(r.blade.table.interpolation));
  k.add(r.blade.table.radius);
  for (const auto& s : r.blade.table.sections)
    for (double v : {s.mass_per_length, s.ei_flap, s.ei_lag, s.gj, s.torsional_inertia, s.cg_offset, s.twist, s.chord})
      k.add(v);
  k.add(static_cast<int>(strips.size()));
  for (const auto& s : strips) k.add(s.radius);
  for (double v : {o.rotor_speed, o.collective, o.damping_ratio}) k.add(v);
  for (int v : {o.collective_modes, o.cyclic_modes, static_cast<int>(o.solver), o.segments,
                o.root_conditions_of ? static_cast<int>(*o.root_conditions_of) : -1, o.gimbal ? 1 : 0})
    k.add(v);
  return k.text();
}

std::string fingerprint(const airframe::AirframeModel& m, double blade_mass, BladeMassPolicy policy,
                        const airframe::AirframeOptions& o, double conversion_angle) {
  KeyWriter k;
  k.add(blade_mass);
  k.add(static_cast<int>(policy));
  return k.text() + airframe::modes_key(m, o, conversion_angle);
}

std::shared_ptr<const BladeBasis> DerivedModelCache::blade_basis(const rotor::RotorModel& rotor,
                                                                 const std::vector<featherstop::BladeStation>& strips,
                                                                 const BladeBasisOptions& options) {
  return get<BladeBasis>("blade modal basis\n" + fingerprint(rotor, strips, options), [&] {
    const ScopedDerivedStore none(nullptr);  // this entry is the one shared
    return blade_modal_basis(rotor, strips, options);
  });
}

std::shared_ptr<const AirframeBasis> DerivedModelCache::airframe_basis(const airframe::AirframeModel& model,
                                                                       double blade_mass, BladeMassPolicy policy,
                                                                       const airframe::AirframeOptions& options,
                                                                       double conversion_angle,
                                                                       std::vector<std::string>* notes) {
  using WithNotes = std::pair<AirframeBasis, std::vector<std::string>>;  // the basis and its notes
  const auto e = get<WithNotes>("airframe modal basis\n" + fingerprint(model, blade_mass, policy, options, conversion_angle),
                            [&] {
                              const ScopedDerivedStore none(nullptr);
                              std::vector<std::string> own;
                              auto b = airframe_modal_basis(model, blade_mass, policy, options, conversion_angle, &own);
                              return WithNotes{std::move(b), std::move(own)};
                            });
  if (notes) notes->insert(notes->end(), e->second.begin(), e->second.end());
  return {e, &e->first};  // aliasing: shares the entry's ownership
}

std::shared_ptr<const FoldingStructure> DerivedModelCache::folding_structure(const analysis::FoldingModel& model,
                                                                             double fold_angle) {
  return get<FoldingStructure>(folding_structure_store_key(model, fold_angle), [&] {
    const ScopedDerivedStore none(nullptr);
    return build_folding_structure(model, fold_angle);
  });
}

}  // namespace ff::assembly
