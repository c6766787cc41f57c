// Result files of `study`: the collected table as study.csv and study.json (the reader: io/study_input.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/spec.hpp"  // Spec, Case, Row

namespace ff::io {

/// The collected table as CSV: case, the sweep parameters, the quantities ("name [unit]" headers), status,
/// message; one row per case in expansion order.
[[nodiscard]] std::string study_csv(const study::Spec& spec, const std::vector<study::Case>& cases,
                                    const std::vector<study::Row>& rows);
/// The same as JSON: {study, baseline, command, combine, parameters, quantities, cases: [{case, parameters, values,
/// status, message}]}.
[[nodiscard]] nlohmann::json study_json(const study::Spec& spec, const std::vector<study::Case>& cases,
                                        const std::vector<study::Row>& rows);
/// Writes study.csv and study.json into `out_dir` (which exists). Throws std::runtime_error when a file cannot be
/// written.
void write_study(const study::Spec& spec, const std::vector<study::Case>& cases, const std::vector<study::Row>& rows,
                 const std::filesystem::path& out_dir);

}  // namespace ff::io
