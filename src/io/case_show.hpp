// `featherfold show CASE`: the aircraft a case runs, after its `aircraft:` include and `overrides:`.
#pragma once

#include <string>

#include "io/case_root.hpp"

namespace ff::io {

/// YAML text of the case's resolved aircraft in the case's units: `units:`, then every section taken from
/// its aircraft file (with the case's additions and overrides applied), or, for a case without an
/// aircraft file, its hardware sections (rotor, airfoils, airframe, folding). Throws InputError.
[[nodiscard]] std::string resolved_aircraft_yaml(const std::string& case_path);
/// Same, of the case file `case_path` already opened as `oc` (open_case), so that it is parsed once.
[[nodiscard]] std::string resolved_aircraft_yaml(const OpenCase& oc, const std::string& case_path);

}  // namespace ff::io
