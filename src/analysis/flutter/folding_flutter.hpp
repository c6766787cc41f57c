// Folding flutter and divergence analysis (DFAL17): the folding structure at each fold angle, k-method and p-k.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/flutter/divergence.hpp"
#include "analysis/flutter/flutter_model.hpp"
#include "analysis/flutter/flutter_result.hpp"
#include "analysis/flutter/folding_structure.hpp"
#include "core/summary.hpp"
#include "core/units.hpp"

namespace ff::analysis {

/// What `featherfold flutter` computes at each fold angle.
struct FoldingFlutterRequest {
  std::vector<double> fold_angles;          ///< [rad]
  double density = 1.225;                   ///< rho [kg/m^3]
  bool k_method = true;                     ///< the report's method (eqs. 187-192)
  bool pk_method = true;                    ///< true damping at the given airspeeds
  std::vector<double> reduced_frequencies;  ///< k = omega b_r / V, descending
  std::vector<double> airspeeds;            ///< [m/s] ascending, for p-k
  double structural_damping = 0.0;          ///< g of eq. 155 on the whole stiffness
  double reference_semichord = 0.0;         ///< b_r [m]; 0: the wing root strip's semichord
  int modal_basis = 0;                      ///< 0: the retained coordinates (as the report); m: m in-vacuo modes
  int in_vacuo_modes = 12;                  ///< modes reported, and the p-k roots tracked
  /// Streamwise angle of attack with the bending-slope term of swept strips (see FoldingAeroOptions).
  bool bending_slope_term = true;
};

/// How the strips of the folding structure enter the flutter model.
struct FoldingAeroOptions {
  /// true: the streamwise angle of attack alpha_s = cos(Lambda) theta - sin(Lambda) w' (the report's theta_x
  /// of strips parallel to the stream, eqs. 163-169); false: the twist term cos(Lambda) theta only (drops
  /// the bending slope, to show what it does).
  bool bending_slope_term = true;
};

/// Results at one fold angle.
struct FoldingFlutterPoint {
  double fold_angle = 0;
  FoldingModes in_vacuo;
  std::vector<FoldingStrip> strips;     ///< the strips of the structure at this fold (for mode shapes)
  std::vector<std::string> mode_names;  ///< in-vacuo mode names used to name flutter roots
  FlutterResult k;                      ///< empty when not requested
  FlutterResult pk;
  DivergenceResult divergence;
  double reference_semichord = 0;
  int coordinates = 0;                  ///< size of the flutter problem solved
};

struct FoldingFlutterResult {
  /// The first k-method, p-k or divergence solve that was not ok sets status and message; counters:
  /// eigen-solutions (iterations) and fold angles (points).
  Summary summary;
  std::vector<FoldingFlutterPoint> points;
  std::vector<std::string> notes;  ///< aircraft data the analysis does not use, and why (delta-3)
};

/// The generic flutter model of the folding structure: mass, condensed stiffness and strips (eqs. 155-168).
/// Each wing, blade and pylon strip is a strip parallel to the free stream (streamwise semichord and width,
/// forces times cos(Lambda), eq. 166) moved by its FoldingStrip::streamwise_motion; reference_semichord 0 takes
/// the wing root strip's streamwise semichord.
[[nodiscard]] FlutterModel folding_flutter_model(const FoldingStructure& structure, double structural_damping,
                                                 double reference_semichord);
[[nodiscard]] FlutterModel folding_flutter_model(const FoldingStructure& structure, double structural_damping,
                                                 double reference_semichord, const FoldingAeroOptions& options);

/// Runs the request on `jobs` threads (the result is the same for any value). Progress (one line per fold angle,
/// in fold order) goes to `progress` when given.
[[nodiscard]] FoldingFlutterResult run_folding_flutter(const FoldingModel& model, const FoldingFlutterRequest& request,
                                                       std::ostream* progress = nullptr, int jobs = 1);
/// The folding flutter analysis entry point (the same as run_folding_flutter).
[[nodiscard]] FoldingFlutterResult run(const FoldingModel& model, const FoldingFlutterRequest& request,
                                       std::ostream* progress = nullptr, int jobs = 1);

}  // namespace ff::analysis
