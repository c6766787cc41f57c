// The steps from a feather-stop case as read (data/featherstop_case.hpp) to its checked model and its run.
#pragma once

#include "data/featherstop_case.hpp"
#include "data/featherstop_run.hpp"

namespace ff::featherstop {

/// model = assembly::featherstop_model(inputs) (its notes appended to `notes`), then the model check
/// (featherstop::validate); does nothing when the case is assembled. Throws ff::InputError listing every
/// problem where it was typed.
void assemble(FeatherStopCase& c);

/// The case's run (the `featherstop` command's, and Python's): with `flight.load_factor` != 1 first the
/// load-factor trim (load_factor_trim with the rotor's design gross weight; its note added), then the
/// simulation of the model as trimmed (run(model, options)) and the harmonic analysis of its histories over
/// the case's window. The case must be assembled. Throws SolverError when the trim fails.
[[nodiscard]] FeatherStopCaseRun run_case(const FeatherStopCase& c, const RunOptions& options);

}  // namespace ff::featherstop
