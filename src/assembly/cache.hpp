// Cache of derived models (modal bases, the folding structure) keyed by what they are computed from, so a sweep
// that changes only the flight condition (airspeed, density) reuses the modes and structures.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "assembly/airframe_basis.hpp"
#include "assembly/blade_basis.hpp"
#include "assembly/folding_structure.hpp"
#include "core/derived_store.hpp"

namespace ff::assembly {

/// Exact fingerprints (hex floats) of the inputs of a modal basis: equal inputs give equal keys.
[[nodiscard]] std::string fingerprint(const rotor::RotorModel& rotor, const std::vector<featherstop::BladeStation>& strips,
                                      const BladeBasisOptions& options);
[[nodiscard]] std::string fingerprint(const airframe::AirframeModel& model, double blade_mass, BladeMassPolicy policy,
                                      const airframe::AirframeOptions& options, double conversion_angle);

/// Thread-safe store of blade and airframe modal bases and folding structures, each computed once (core
/// DerivedStore; computed() counts the models computed, reused() the requests answered from the store). Entries
/// are immutable. Installed as the current store (ScopedDerivedStore), it also answers the analyses' requests.
class DerivedModelCache : public DerivedStore {
 public:
  [[nodiscard]] std::shared_ptr<const BladeBasis> blade_basis(const rotor::RotorModel& rotor,
                                                              const std::vector<featherstop::BladeStation>& strips,
                                                              const BladeBasisOptions& options);
  [[nodiscard]] std::shared_ptr<const AirframeBasis> airframe_basis(const airframe::AirframeModel& model,
                                                                    double blade_mass, BladeMassPolicy policy,
                                                                    const airframe::AirframeOptions& options,
                                                                    double conversion_angle,
                                                                    std::vector<std::string>* notes = nullptr);
  /// The folding structure at a fold angle [rad] (assembly::build_folding_structure), under the key of
  /// shared_folding_structure.
  [[nodiscard]] std::shared_ptr<const FoldingStructure> folding_structure(const analysis::FoldingModel& model,
                                                                          double fold_angle);
};

}  // namespace ff::assembly
