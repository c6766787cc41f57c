// The rotor summary (Lock number, solidity, disc loading, tip speeds) as summary.json text and as comments.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "data/rotor_summary.hpp"

namespace ff::io {

/// `rotor_summary` of a summary.json, in the case's units (with psf and ft/s beside them) and the definitions.
[[nodiscard]] nlohmann::json rotor_summary_json(const rotor::RotorSummary& s, const UnitSystem& units);
/// The same as `# ` comment lines (featherfold show).
[[nodiscard]] std::string rotor_summary_comment(const rotor::RotorSummary& s, const UnitSystem& units);

}  // namespace ff::io
