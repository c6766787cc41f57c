// Reading a feather-stop case file (`featherstop:` with the `rotor:`, `airfoils:` and `airframe:` sections) into
// the model parts, the assembly requests and the run options of the feather-stop simulation.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/input.hpp"
#include "data/featherstop_case.hpp"

namespace ff::io {

/// A feather-stop case as read: the model parts read directly and the parts to assemble
/// (featherstop::assemble, which the commands call; io computes nothing).
using FeatherStopCase = featherstop::FeatherStopCase;

/// Reads `featherstop:` (schema in docs/CASE_FILES.md (Feather-stop)) together with the sections it refers to.
/// Problems are recorded in the context's diagnostics; `root` is the case file's top-level node.
[[nodiscard]] FeatherStopCase read_featherstop(CaseNode& root, const std::filesystem::path& case_dir);
/// Opens a case file and reads it (not assembled); throws ff::InputError listing every problem.
[[nodiscard]] FeatherStopCase load_featherstop_case(const std::string& path);
/// Same from text (tests); `name` stands in for the file name; relative paths from the current folder.
[[nodiscard]] FeatherStopCase parse_featherstop_case(const std::string& text, const std::string& name);

}  // namespace ff::io
