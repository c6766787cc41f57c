// A feather-stop case as read: the model's inputs (assembly::FeatherStopInputs), the run options, and the
// step that assembles the model (assembly::featherstop_model) and checks it.
#pragma once

#include <string>
#include <vector>

#include "analysis/featherstop/featherstop_harmonics.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "assembly/featherstop_inputs.hpp"
#include "assembly/featherstop_model.hpp"
#include "core/units.hpp"

namespace ff::featherstop {

/// A feather-stop case: what the model is built from, the model (once assembled), the run options and what
/// was read, for the summary.
struct FeatherStopCase {
  assembly::FeatherStopInputs inputs;  ///< the model's inputs, as read
  FeatherStopModel model;              ///< assembled from `inputs` by assemble()
  RunOptions options;                  ///< progress left empty
  const UnitSystem* units = nullptr;
  std::string blade_mode_source;       ///< "computed", "table" or "none"
  std::string wing_mode_source;        ///< "computed", "pylon_only", "table" or "none"
  std::vector<std::string> notes;      ///< what the assembly derived (removed rotor mass, eq. 134 collective ...)
  HarmonicWindow harmonics;            ///< `run.harmonics`: the window of the harmonic analysis (default: negative)
  bool assembled = false;
};

/// model = assembly::featherstop_model(inputs) (its notes appended to `notes`), then the model check
/// (featherstop::validate). Throws ff::InputError listing every problem where it was typed.
void assemble(FeatherStopCase& c);
/// The case assembled (for chaining after a reader).
[[nodiscard]] FeatherStopCase assembled(FeatherStopCase c);

}  // namespace ff::featherstop
