// Rotor design quantities of every rotor summary from the rotor: Lock number, solidity, disc loading, tip speeds.
#pragma once

#include <vector>

#include "data/rotor_summary.hpp"
#include "rotor/rotor_model.hpp"

namespace ff::assembly {

/// The summary of a rotor at the density `density` (0: sea level) and the analysis's rotor speeds [rad/s].
/// Throws std::invalid_argument when the blade has no mass or no radius.
[[nodiscard]] rotor::RotorSummary rotor_summary(const rotor::RotorModel& rotor, double density,
                                                const std::vector<double>& rotor_speeds);

}  // namespace ff::assembly
