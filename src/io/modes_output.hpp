// Result files of the blade normal modes (`modes blade`) and the fan diagram (`fan`).
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "data/blade_modes.hpp"
#include "rotor/rotor_model.hpp"

namespace ff::io {

/// Writes frequencies.csv, shapes.csv and summary.json for `modes blade`.
nlohmann::json write_blade_modes(const analysis::BladeModesResult& result, const rotor::RotorModel& rotor,
                                 const std::filesystem::path& out_dir, const UnitSystem& units);
/// Writes fan.csv (every frequency point), per_rev_lines.csv and summary.json for `fan`.
nlohmann::json write_fan(const analysis::BladeModesResult& result, const analysis::FanRequest& request,
                         const rotor::RotorModel& rotor, const std::filesystem::path& out_dir, const UnitSystem& units);

}  // namespace ff::io
