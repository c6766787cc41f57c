// The one step from a stability case as read (data/stability_case.hpp) to its model: the feather-stop model,
// then the derivative rotor aerodynamics on its wing-pylon modes.
#pragma once

#include "data/stability_case.hpp"

namespace ff::stability {

/// Assembles the feather-stop model (featherstop::assemble) and, for derivative rotor aerodynamics, checks
/// the table against the wing-pylon modes and sets the quasi-steady law (blade strips off). Throws
/// ff::InputError listing every problem.
void assemble(StabilityCase& c);

}  // namespace ff::stability
