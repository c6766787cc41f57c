// The feather-stop case's model: assembled by src/assembly, checked by the analysis.
#include "analysis/featherstop/featherstop_case.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/featherstop/featherstop_harmonics.hpp"
#include "analysis/featherstop/featherstop_maneuver.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "analysis/featherstop/featherstop_validate.hpp"
#include "assembly/featherstop_assembly.hpp"
#include "assembly/rotor_summary.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"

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

FeatherStopCaseRun run_case(const FeatherStopCase& c, const RunOptions& options) {
  if (!c.assembled) throw std::logic_error("featherstop: run_case on a case not assembled");
  FeatherStopCaseRun out;
  out.notes = c.notes;
  if (std::abs(c.load_factor - 1.0) > 1e-9) {
    // the wing and shaft angles for the load factor, as the limits' maneuver (IV.A.5.b, IV.A.6.b)
    auto trim = load_factor_trim(c.model, c.options, c.load_factor, c.inputs.rotor->design_gross_weight);
    if (!trim.summary.ok()) throw SolverError("load-factor trim: " + trim.summary.message);
    out.notes.push_back(fmt::format("load factor {:g}: wing and shaft angles raised by {:.4f} deg (achieved n = {:.4f})",
                                    trim.load_factor, trim.angle / kDegToRad, trim.achieved_load_factor));
    out.trim = std::move(trim);
  }
  const FeatherStopModel& model = out.model(c);
  out.result = run(model, options);
  // 1, N and 2N per rev over the steady window (run.harmonics, else the default: docs/THEORY.md)
  out.harmonics = harmonic_analysis(out.result, model.rotor.blade_count, c.harmonics);
  if (c.inputs.rotor)
    out.rotor_summary = assembly::rotor_summary(*c.inputs.rotor, model.flight.density, {model.rotor.speed.schedule.value(0.0)});
  return out;
}

}  // namespace ff::featherstop
