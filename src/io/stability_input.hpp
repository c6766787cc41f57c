// Reading a stability case: a feather-stop case (rotor, wing-pylon modes, aerodynamics, hub) plus a
// `stability:` section (rotor speeds, airspeeds, method, damping threshold, limit speed ...).
#pragma once

#include <string>
#include <vector>

#include "data/stability_case.hpp"
#include "io/featherstop_input.hpp"

namespace ff::io {

/// A stability case as read (not assembled: stability::assemble, which the command calls).
using StabilityCase = stability::StabilityCase;

/// Reads the case (schema in docs/CASE_FILES.md (Stability)); `featherstop.run` may be left out. Not assembled.
/// Throws ff::InputError listing every problem (file, line, key path, expected, found).
[[nodiscard]] StabilityCase load_stability_case(const std::string& path);
/// Same from text (tests); `name` stands in for the file name.
[[nodiscard]] StabilityCase parse_stability_case(const std::string& text, const std::string& name);

}  // namespace ff::io
