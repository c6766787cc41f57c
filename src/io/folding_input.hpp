// Reading the `folding:` section of a case file (the DFAL17 wing-pylon-blade structure) into a FoldingModel.
#pragma once

#include <string>
#include <vector>

#include "core/input.hpp"
#include "core/units.hpp"
#include "data/folding_model.hpp"

namespace ff::io {

/// Reads `folding:` (schema in docs/CASE_FILES.md (Folding model)) into a model (SI). Problems are recorded in the
/// node's diagnostics; the caller throws them with context().diagnostics.throw_if_any().
[[nodiscard]] analysis::FoldingModel read_folding(CaseNode& folding);

struct FoldingCase {
  analysis::FoldingModel model;
  std::vector<double> fold_angles;  ///< [rad] `fold_angles_deg`
  int mode_count = 12;
  const UnitSystem* units = nullptr;
};
/// Opens a case file with `folding:`; throws ff::InputError listing every problem.
[[nodiscard]] FoldingCase load_folding_case(const std::string& path);
/// Same from text (tests); `name` stands in for the file name.
[[nodiscard]] FoldingCase parse_folding_case(const std::string& text, const std::string& name);

}  // namespace ff::io
