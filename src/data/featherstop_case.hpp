// A feather-stop case as read: the model's inputs, the model once assembled, the run options and what was read.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "data/featherstop_inputs.hpp"
#include "data/featherstop_model.hpp"
#include "data/featherstop_run.hpp"
#include "data/rotor_summary.hpp"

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
  /// `flight.load_factor`: the case's run (featherstop::run_case) trims the wing and shaft angles to it
  /// (featherstop::load_factor_trim) with the rotor's design gross weight; 1: the flight as typed.
  double load_factor = 1;
  InputIssue load_factor_at;
  bool assembled = false;
};

/// A feather-stop model's flight trimmed to load factor n (wing and shaft angles together, as the limits'
/// maneuver; featherstop::load_factor_trim): `model` is the trimmed one; the lifts are one side's.
struct LoadFactorTrim {
  FeatherStopModel model;
  double load_factor = 1, achieved_load_factor = 1, weight = 0;  ///< weight [N]
  double angle = 0;                           ///< [rad] wing and shaft angle increment
  double wing_lift_1g = 0, rotor_lift_1g = 0; ///< [N] the untilted run's
  double wing_lift_increment = 0, rotor_lift_increment = 0;  ///< [N] at the returned angle
  int runs = 0;
  Summary summary;
};

/// A feather-stop case as run (featherstop::run_case): the load-factor trim where the case asks for one, the
/// simulation of the model as trimmed and its harmonic analysis (1, N, 2N per rev).
struct FeatherStopCaseRun {
  std::optional<LoadFactorTrim> trim;  ///< flight.load_factor != 1 only
  FeatherStopResult result;
  HarmonicAnalysis harmonics;
  std::vector<std::string> notes;      ///< the case's notes, then the trim's
  /// Of the case's rotor (when it has one) at the flight density and the initial rotor speed.
  std::optional<rotor::RotorSummary> rotor_summary;
  /// The model that was run: the trim's, else the case's.
  [[nodiscard]] const FeatherStopModel& model(const FeatherStopCase& c) const { return trim ? trim->model : c.model; }
};

}  // namespace ff::featherstop
