// A feather-stop case as read: the model's inputs, the model once assembled, the run options and what was read.
#pragma once

#include <string>
#include <vector>

#include "core/units.hpp"
#include "data/featherstop_inputs.hpp"
#include "data/featherstop_model.hpp"
#include "data/featherstop_run.hpp"

namespace ff::featherstop {

/// A feather-stop case: what the model is built from, the model (once assembled), the run options and what
/// was read, for the summary.
struct FeatherStopCase {
  assembly::FeatherStopInputs inputs;  ///< the model's inputs, as read
  FeatherStopModel model;              ///< assembled from `inputs` by featherstop::assemble
  RunOptions options;                  ///< progress left empty
  const UnitSystem* units = nullptr;
  std::string blade_mode_source;       ///< "computed", "table" or "none"
  std::string wing_mode_source;        ///< "computed", "pylon_only", "table" or "none"
  std::vector<std::string> notes;      ///< what the assembly derived (removed rotor mass, eq. 134 collective ...)
  HarmonicWindow harmonics;            ///< `run.harmonics`: the window of the harmonic analysis (default: negative)
  /// `flight.load_factor`: the featherstop command trims the wing and shaft angles to it (limits::load_factor_trim)
  /// with the rotor's design gross weight; 1: the flight as typed.
  double load_factor = 1;
  InputIssue load_factor_at;
  bool assembled = false;
};

}  // namespace ff::featherstop
