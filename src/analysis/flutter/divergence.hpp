// Static divergence of a flutter model: K x = q A_s x with the steady strip aerodynamics of eq. 169.
#pragma once

#include "analysis/flutter/flutter_model.hpp"
#include "data/flutter.hpp"  // DivergenceResult

namespace ff::analysis {

/// Solves K x = q A_s x for the smallest positive real q. K must be positive definite (a free structure has
/// no divergence of its own without trim): otherwise status singular. No positive real q: found = false,
/// status ok. density <= 0 leaves velocity at 0.
[[nodiscard]] DivergenceResult solve_divergence(const FlutterModel& model, double density = 0.0);

}  // namespace ff::analysis
