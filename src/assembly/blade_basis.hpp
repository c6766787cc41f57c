// Blade modal basis of the feather-stop model: Table I root conditions per mode set, sampled at the strips.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "data/featherstop_inputs.hpp"  // BladeBasisOptions
#include "data/featherstop_model.hpp"
#include "rotor/rotor_model.hpp"

namespace ff::assembly {

struct BladeBasis {
  std::vector<featherstop::BladeMode> modes;
  std::vector<double> tip_flap, tip_lag;  ///< each mode's phi_eta, phi_xi at r = R (featherstop::BladeModes)
  std::vector<std::string> notes;  ///< modes left out and why
};

/// Collective and cyclic modes of the blade (structure::solve_myklestad or the rotating-beam FE), rigid
/// rotations about the shaft left out, sampled at the strip radii. The one lag-sign change of the project
/// happens here: the blade structure's in-plane deflection is positive LEAD, the feather-stop model's lag
/// coordinate positive LAG. Throws what the solver throws. With a derived-model store installed on this
/// thread (core/derived_store.hpp: a study's cases), a basis computed before from equal inputs is reused.
[[nodiscard]] BladeBasis blade_modal_basis(const rotor::RotorModel& rotor,
                                           const std::vector<featherstop::BladeStation>& strips,
                                           const BladeBasisOptions& options);
/// The same, shared: the current store's entry (computed once), or a new one when no store is installed.
[[nodiscard]] std::shared_ptr<const BladeBasis> shared_blade_modal_basis(
    const rotor::RotorModel& rotor, const std::vector<featherstop::BladeStation>& strips,
    const BladeBasisOptions& options);

}  // namespace ff::assembly
