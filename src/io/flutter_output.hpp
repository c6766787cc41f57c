// Result files of the flutter solvers (V-g / V-f summaries, crossings, divergence) and of `featherfold flutter`.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/output.hpp"
#include "core/units.hpp"
#include "data/flutter.hpp"

namespace ff::io {

/// NASTRAN-style flutter summary: mode, name, k, 1/k, velocity, damping g, frequency, eigenvalue re/im.
[[nodiscard]] CsvTable flutter_summary_table(const analysis::FlutterResult& result);
void write_flutter_summary_csv(const std::filesystem::path& file, const analysis::FlutterResult& result,
                               const UnitSystem& units);

/// {"method", "status", "message", "density", "crossings": [...], "flutter": {...} or null}, speeds in the
/// case's units (labels given in "units").
[[nodiscard]] nlohmann::json flutter_crossings_json(const analysis::FlutterResult& result, const UnitSystem& units);

/// {"found", "dynamic_pressure", "velocity", "units", "status", "message"} in the case's units.
[[nodiscard]] nlohmann::json divergence_json(const analysis::DivergenceResult& result, const UnitSystem& units);

/// Writes, in out_dir: in_vacuo.csv (frequency and name of each mode vs fold angle), in_vacuo_shapes.csv
/// (each mode's plunge h and pitch alpha at every strip, normalised to the largest plunge), vg_k_<fold>.csv and
/// vg_pk_<fold>.csv (NASTRAN-style flutter summaries), boundaries.csv (flutter and divergence speed and
/// frequency vs fold angle, each method) and summary.json. Returns the summary.
nlohmann::json write_folding_flutter(const analysis::FoldingFlutterResult& result,
                                     const analysis::FoldingFlutterRequest& request,
                                     const std::filesystem::path& out_dir, const UnitSystem& units);

}  // namespace ff::io
