// Studies: sweeps of a baseline case expanded to cases, their folder names, result collection and the table.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/case_include.hpp"
#include "study/spec.hpp"

namespace ff::study {

/// Most cases a study may expand to (a sweep's range holds at most as many values).
constexpr std::size_t kMaxStudyCases = 100000;

/// Evenly spaced values from..to (count >= 2, or 1: from).
[[nodiscard]] std::vector<double> linear_range(double from, double to, int count);
/// Geometrically spaced values from..to (both > 0).
[[nodiscard]] std::vector<double> log_range(double from, double to, int count);
/// A folder-name label: letters, digits, '.', '-', '+' and '_' kept, anything else replaced by '_'.
[[nodiscard]] std::string sanitize(const std::string& s);

/// The values of a sweep: its list, or its range (linear or log).
[[nodiscard]] std::vector<Value> sweep_values(const Sweep& sweep);

/// The cases of a study in table order: the sweep cases (full factorial product, the last sweep varying
/// fastest, or zipped), then the named cases. Throws InputError (study file, line, key) when zipped sweeps
/// have different lengths, a range is bad (log spacing through zero or below, one value for two ends), a collect
/// path is malformed, the product of the sweeps exceeds kMaxStudyCases, or two cases would get the same folder
/// name (compared ignoring case).
[[nodiscard]] std::vector<Case> expand(const Spec& spec);

/// A case's overrides as the include machinery takes them (fresh nodes: each case may be opened on its own
/// thread), in the order they apply: the study's own, then the case's.
[[nodiscard]] std::vector<PathOverride> path_overrides(const Spec& spec, const Case& c);

/// A file a case opens under overrides, with those overrides in the order they apply.
struct ScopedFile {
  std::string file;
  std::vector<PathOverride> overrides;
};
/// The baseline with its overrides, then (when the baseline runs another case file's model and the case
/// overrides keys outside the baseline's own section) that file with the others: a limits study may vary the
/// feather-stop case's or the aircraft's keys (`featherstop.flight.airspeed_kt`, `airframe.wing.sections.gj`,
/// `aircraft`), a gust study the folding case's.
[[nodiscard]] std::vector<ScopedFile> scoped_files(const Spec& spec, const Case& c);

/// 64-bit FNV-1a of a text, as 16 hex digits (the manifest key of a case's resolved inputs).
[[nodiscard]] std::string hash_text(const std::string& text);

/// The value at a key path in a summary document, or nullptr. A path is keys separated by '.', each key
/// optionally followed by selectors in brackets: `[n]` takes element n of a list, `[field=value]` the first
/// element of a list whose `field` equals `value` (numbers compared as numbers, within 1e-9 relative).
/// Throws std::invalid_argument on a malformed path.
[[nodiscard]] const nlohmann::json* find_in_summary(const nlohmann::json& doc, const std::string& path);
/// Checks the syntax of a collect path; returns "" or what is wrong.
[[nodiscard]] std::string check_path(const std::string& path);

/// Collects the quantities of `spec` from a case's summary.json document (null where a path is absent).
[[nodiscard]] std::vector<nlohmann::json> collect(const Spec& spec, const nlohmann::json& summary);

// The collected table as study.csv / study.json: io/study_output.hpp.

/// The manifest record of a finished case (one file per case, manifest/<hash>.json, written atomically).
struct Record {
  std::string hash;
  std::string name;
  std::string status;
  std::string message;
};
[[nodiscard]] nlohmann::json to_json(const Record& r);
/// The record in a manifest file's document; nullopt when it is not a record.
[[nodiscard]] std::optional<Record> record_from_json(const nlohmann::json& j);

}  // namespace ff::study
