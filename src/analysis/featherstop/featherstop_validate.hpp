// Consistency checks of a feather-stop model against what the simulation can run (sizes, orderings, limits).
#pragma once

#include "data/featherstop_model.hpp"

namespace ff::featherstop {

/// Throws std::invalid_argument naming the quantity when the model is inconsistent
/// (sizes of mode data, ordering of stations, N < 3 with a gimbal, non-positive inertias ...).
void validate(const FeatherStopModel& model);

}  // namespace ff::featherstop
