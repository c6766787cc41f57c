// The study as read from its file (baseline, command, sweeps, named cases, collected quantities), its expanded cases
// and collected rows: data only.
#pragma once

#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

namespace ff::study {

/// How a sweep changes its key: replace the value, or multiply it (a number, or every row of a table column).
enum class Mode { set, scale };

/// The shortest decimal that reads back as exactly v ("0.1", "1e-05", "338"; study.cpp).
[[nodiscard]] std::string format_number(double v);

/// A swept value as it is applied: its text (what the override sets) and, when a number, its value.
struct Value {
  std::string text;
  std::optional<double> number;
  bool yaml = false;  ///< text is a YAML list or map (an override of a named case or of every case)
  [[nodiscard]] static Value of(double v);  ///< a number, written as the shortest exact decimal (study.cpp)
  /// A scalar typed in the study file (a number when all of it reads as a finite one).
  [[nodiscard]] static Value of_text(std::string t) {
    Value v{std::move(t), std::nullopt, false};
    double x = 0.0;
    const char* b = v.text.data();
    const char* e = b + v.text.size();
    const auto r = std::from_chars(b, e, x);
    if (r.ec == std::errc() && r.ptr == e && std::isfinite(x)) v.number = x;
    return v;
  }
};

/// A range of sweep values: `count` values from..to, evenly or geometrically spaced.
struct Range {
  double from = 0.0;
  double to = 0.0;
  int count = 0;
  bool log = false;
  int line = 0;
};

/// One sweep: a key path of the baseline and its values.
struct Sweep {
  std::string key_path;  ///< dotted key path in the resolved baseline (core/case_include.hpp)
  std::string name;      ///< column and folder-name label (default: the last key of the path)
  std::string unit;      ///< header unit ("" = "-" for set, "x" for scale)
  Mode mode = Mode::set;
  std::vector<Value> values;  ///< the values typed as a list (empty when `range` is given)
  std::optional<Range> range;
  int line = 0;          ///< line of the sweep in the study file
};

/// One override of a case: a key path, set or scale, and its value.
struct Override {
  std::string key_path;
  Mode mode = Mode::set;
  Value value;
  int line = 0;
  std::string where;  ///< key path in the study file ("sweeps[0]", "cases[1].overrides.rotor.x")
};

/// A case named in the study file, with its own overrides (a row of its own after the sweep's cases).
struct NamedCase {
  std::string name;
  std::vector<Override> overrides;
  int line = 0;
};

enum class Combine { product, zip };

/// A result quantity collected from each case's summary.json.
struct Quantity {
  int line = 0;
  std::string name;
  std::string path;  ///< key path into summary.json: `a.b[2].c`, `list[key=value].x` (see find_in_summary)
  std::string unit;  ///< header unit ("-" when empty)
};

/// A study as read from its file (io/study_input.hpp).
struct Spec {
  std::string file;      ///< the study file (for messages)
  std::string baseline;  ///< the baseline case file (as a path the program opens)
  std::string command;   ///< "flutter", "modes blade", ...
  Combine combine = Combine::product;
  std::vector<Override> overrides;  ///< applied to every case, before the case's own
  std::vector<Sweep> sweeps;
  int combine_line = 0;
  std::vector<NamedCase> cases;
  std::vector<Quantity> collect;
  /// A baseline that runs the model of another case file (a limits case's `limits.featherstop_case`, a gust
  /// case's `gust.folding_case`): its own section ("limits", "gust"), the key naming the file, and that file as
  /// the baseline names it (a path the program opens; "" when the baseline has the model itself). Overrides
  /// outside the own section (and `title`) apply to that file (study.hpp, scoped_files).
  std::string own_section, reference_key, referenced_case;
};

/// Whether an override's key path belongs to the baseline file itself (always, unless the baseline runs another
/// case file's model: then only its own section and `title`).
[[nodiscard]] inline bool baseline_key(const Spec& spec, const std::string& key_path) {
  if (spec.own_section.empty() || spec.referenced_case.empty()) return true;
  const auto first = key_path.substr(0, key_path.find('.'));
  return first == spec.own_section || first == "title";
}

/// The case file a case's model comes from when the baseline names one: spec.referenced_case, or the case's own
/// override of `<own_section>.<reference_key>` (relative to the baseline's folder); "" when none.
[[nodiscard]] inline std::string referenced_case(const Spec& spec, const std::vector<Override>& case_overrides) {
  if (spec.own_section.empty()) return "";
  std::string ref = spec.referenced_case;
  const auto key = spec.own_section + "." + spec.reference_key;
  for (const auto& o : case_overrides)
    if (o.key_path == key && o.mode == Mode::set && !o.value.yaml)
      ref = (std::filesystem::path(spec.baseline).parent_path() / o.value.text).lexically_normal().string();
  return ref;
}

/// One case of an expanded study.
struct Case {
  std::string name;     ///< the folder name: from its parameter values, or its own name
  std::vector<std::optional<Value>> parameters;  ///< per sweep: its value (a named case: when it sets that sweep's key)
  std::vector<Override> overrides;
  bool named = false;
};

/// One row of the collected table.
struct Row {
  std::string status;   ///< the summary's status ("ok", ...), or the error kind of a case that failed to run
  std::string message;
  std::vector<nlohmann::json> values;  ///< per collected quantity (null when absent)
  bool reused = false;  ///< finished in an earlier run (manifest), not run again
};

}  // namespace ff::study
