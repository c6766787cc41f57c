// `featherfold show CASE`: the aircraft a case runs, after its `aircraft:` include and `overrides:`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "data/rotor_summary.hpp"
#include "io/case_root.hpp"
#include "rotor/rotor_model.hpp"

namespace ff::io {

/// A case's resolved aircraft as read: the YAML text and, when the case has a `rotor:`, that rotor and the
/// rotor speeds its sections list (for the rotor summary the show command appends).
struct ResolvedAircraft {
  /// `units:`, then every section taken from its aircraft file (with the case's additions and overrides
  /// applied), or, for a case without an aircraft file, its hardware sections (rotor, airfoils, airframe,
  /// folding), in the case's units, after a `# resolved aircraft of ...` comment line.
  std::string text;
  std::optional<rotor::RotorModel> rotor;
  std::vector<double> rotor_speeds;  ///< [rad/s], distinct, of blade_modes, fan and stability
  UnitSystem units;
};

/// The resolved aircraft of the case file `case_path` (a study file: its baseline's). Throws InputError.
[[nodiscard]] ResolvedAircraft resolved_aircraft(const std::string& case_path);
/// Same, of the case file `case_path` already opened as `oc` (open_case), so that it is parsed once.
[[nodiscard]] ResolvedAircraft resolved_aircraft(const OpenCase& oc, const std::string& case_path);
/// What `show` prints: the text, then the rotor summary (when given) as `# ` comment lines.
[[nodiscard]] std::string shown_text(const ResolvedAircraft& r, const std::optional<rotor::RotorSummary>& summary);

}  // namespace ff::io
