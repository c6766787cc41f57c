// The one step from a feather-stop case as read (data/featherstop_case.hpp) to its checked model.
#pragma once

#include "data/featherstop_case.hpp"

namespace ff::featherstop {

/// model = assembly::featherstop_model(inputs) (its notes appended to `notes`), then the model check
/// (featherstop::validate); does nothing when the case is assembled. Throws ff::InputError listing every
/// problem where it was typed.
void assemble(FeatherStopCase& c);

}  // namespace ff::featherstop
