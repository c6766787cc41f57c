// The feather-stop case's model: assembled by src/assembly, checked by the analysis.
#include "analysis/featherstop/featherstop_case.hpp"

#include <stdexcept>

#include "analysis/featherstop/featherstop_validate.hpp"
#include "assembly/featherstop_assembly.hpp"
#include "core/diagnostics.hpp"

namespace ff::featherstop {

void assemble(FeatherStopCase& c) {
  if (c.assembled) return;
  c.model = assembly::featherstop_model(c.inputs, &c.notes);
  try {
    validate(c.model);
  } catch (const std::invalid_argument& e) {
    throw InputError({{c.inputs.file, 0, "featherstop", "a consistent feather-stop model", e.what()}});
  }
  c.assembled = true;
}

}  // namespace ff::featherstop
