// Reading the rotor / blade section and the blade-mode options of a case file.
#pragma once

#include <string>
#include <vector>

#include "core/input.hpp"
#include "core/units.hpp"
#include "data/blade_modes.hpp"
#include "rotor/rotor_model.hpp"
#include "structure/blade_structure.hpp"

namespace ff::io {

using analysis::BladeModesRequest;
using analysis::BladeSolverChoice;
using analysis::FanRequest;

/// Reads `rotor:` (with `rotor.blade`) into a model. Problems go to the node's diagnostics.
[[nodiscard]] rotor::RotorModel read_rotor(CaseNode& rotor_node);
/// Reads `modes:`.
[[nodiscard]] BladeModesRequest read_blade_modes_request(CaseNode& modes_node);
/// Reads `fan:`.
[[nodiscard]] FanRequest read_fan_request(CaseNode& fan_node);

/// A `modes blade` case: `rotor:` and `blade_modes:`.
struct BladeModesCase {
  rotor::RotorModel rotor;
  BladeModesRequest request;
  const UnitSystem* units = nullptr;
};
/// Opens a case file with `rotor:` and `blade_modes:`; throws ff::InputError listing every problem.
[[nodiscard]] BladeModesCase load_blade_modes_case(const std::string& path);

/// A `fan` case: `rotor:`, `fan:` and the modal options of the optional `blade_modes:` (its solver, `both`
/// read as Myklestad).
struct FanCase {
  rotor::RotorModel rotor;
  FanRequest request;
  const UnitSystem* units = nullptr;
};
/// Opens a case file with `rotor:`, `fan:` and optional `blade_modes:`; throws ff::InputError listing every problem.
[[nodiscard]] FanCase load_fan_case(const std::string& path);

}  // namespace ff::io
