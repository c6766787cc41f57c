// Fuzz target: a study file (io/study_input) as `featherfold study` loads it: read against the example
// baselines, expanded to its cases, each case's baseline opened under its overrides (the first 16), and the
// collected table of those cases formed from a sample summary.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/case_include.hpp"
#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "fuzz_support.hpp"
#include "io/study_input.hpp"
#include "io/study_output.hpp"
#include "study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto dir = ff::fuzz::scratch(true) / "semispan";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto spec = ff::io::parse_study(text, (dir / "study.yaml").string(), dir.string());
    auto cases = ff::study::expand(spec);
    cases.resize(std::min<std::size_t>(cases.size(), 16));  // what loading a study does per case, 16 times at most
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const ff::ScopedCaseOverrides scope(spec.baseline, ff::study::path_overrides(spec, cases[i]));
      (void)ff::open_case_file(spec.baseline);
    }
    static const auto summary = nlohmann::json::parse(R"({"status": "ok", "fold_angles": [
        {"fold_angle_deg": 0, "divergence": {"velocity": 1500.5}, "k": {"flutter": {"velocity": 900, "name": "wing"}}},
        {"fold_angle_deg": 45, "modes": [1, 2.5, "x"], "pk": null}]})");
    std::vector<ff::study::Row> rows(cases.size());
    for (auto& r : rows) r = {"ok", "", ff::study::collect(spec, summary), false};
    (void)ff::io::study_csv(spec, cases, rows);
    (void)ff::io::study_json(spec, cases, rows);
  } catch (const ff::InputError&) {
  }
  return 0;
}
