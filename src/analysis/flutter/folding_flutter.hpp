// Folding flutter and divergence analysis (DFAL17): the folding structure at each fold angle, k-method and p-k.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/flutter/divergence.hpp"
#include "analysis/flutter/flutter_model.hpp"
#include "analysis/flutter/flutter_result.hpp"
#include "assembly/folding_structure.hpp"
#include "data/flutter.hpp"  // FoldingFlutterRequest, FoldingFlutterResult

namespace ff::analysis {

/// The generic flutter model of the folding structure: mass, condensed stiffness and strips (eqs. 155-168).
/// Each wing, blade and pylon strip is a strip parallel to the free stream (streamwise semichord and width,
/// forces times cos(Lambda), eq. 166) moved by its FoldingStrip::streamwise_motion; reference_semichord 0 takes
/// the wing root strip's streamwise semichord.
[[nodiscard]] FlutterModel folding_flutter_model(const assembly::FoldingStructure& structure, double structural_damping,
                                                 double reference_semichord);
[[nodiscard]] FlutterModel folding_flutter_model(const assembly::FoldingStructure& structure, double structural_damping,
                                                 double reference_semichord, const FoldingAeroOptions& options);

/// Runs the request on `jobs` threads (the result is the same for any value). Progress (one line per fold angle,
/// in fold order) goes to `progress` when given.
[[nodiscard]] FoldingFlutterResult run_folding_flutter(const FoldingModel& model, const FoldingFlutterRequest& request,
                                                       std::ostream* progress = nullptr, int jobs = 1);
/// The folding flutter analysis entry point (the same as run_folding_flutter).
[[nodiscard]] FoldingFlutterResult run(const FoldingModel& model, const FoldingFlutterRequest& request,
                                       std::ostream* progress = nullptr, int jobs = 1);

}  // namespace ff::analysis
