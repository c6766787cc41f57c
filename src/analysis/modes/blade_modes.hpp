// Blade normal-mode analysis of a rotor: collective and cyclic modes (Table I), effective masses (eq. 53), fan diagrams.
#pragma once

#include <string>
#include <vector>

#include "data/blade_modes.hpp"  // BladeModesRequest, FanRequest, BladeModesResult
#include "rotor/rotor_model.hpp"
#include "structure/blade_structure.hpp"

namespace ff::analysis {

/// Why the blade modes leave the rotor's delta-3 out (the summary note of run_blade_modes and run_fan).
[[nodiscard]] std::string delta3_not_used_note(double delta3);

/// Runs one solver on a blade structure.
[[nodiscard]] structure::BladeModes solve_blade_modes(const structure::BladeStructure& blade,
                                                      const structure::BladeOperatingPoint& point,
                                                      const structure::BladeModalOptions& options,
                                                      BladeSolverChoice solver);

/// Effective mass of a mode, eq. 53, from the mode shape at the stations and the lumped station
/// masses and inertias. Uses the local pitch theta = collective + twist (as the report: "only blade root
/// collective pitch and blade built-in twist are considered"). The report's xi is positive lag; ours is
/// positive lead, so the sign of its xi-theta term is reversed here.
[[nodiscard]] double effective_mass(const structure::BladeModes& modes, const structure::BladeMode& mode,
                                    const structure::BladeStructure& blade, double collective);

/// All requested modes; the operating points on `jobs` threads (the result is the same for any value).
[[nodiscard]] BladeModesResult run_blade_modes(const rotor::RotorModel& rotor, const BladeModesRequest& request, int jobs = 1);

/// Fan diagram: frequencies of the collective and cyclic modes over rotor speed and collective; the operating points
/// on `jobs` threads (same result for any value; progress on stderr in point order).
[[nodiscard]] BladeModesResult run_fan(const rotor::RotorModel& rotor, const FanRequest& request, int jobs = 1);

/// The blade modes and fan analysis entry points (the same as run_blade_modes and run_fan).
[[nodiscard]] BladeModesResult run(const rotor::RotorModel& rotor, const BladeModesRequest& request, int jobs = 1);
[[nodiscard]] BladeModesResult run(const rotor::RotorModel& rotor, const FanRequest& request, int jobs = 1);

}  // namespace ff::analysis
