// Fuzz target: a YAML case file read by the loaders of every case command, as the command line opens it
// (aircraft include, overrides, every section's reader). Input errors are the expected outcome; anything
// else that escapes (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "assembly/rotor_summary.hpp"
#include "core/diagnostics.hpp"
#include "fuzz_support.hpp"
#include "io/airframe_input.hpp"
#include "io/blade_input.hpp"
#include "io/case_root.hpp"
#include "io/case_show.hpp"
#include "io/featherstop_input.hpp"
#include "io/flutter_input.hpp"
#include "io/gust_input.hpp"
#include "io/stability_input.hpp"

namespace {

template <class Load>
void load(Load load_case) {
  try {
    (void)load_case();
  } catch (const ff::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // in the examples' folder: `aircraft: aircraft.yaml` and `folding_case: folding.yaml` resolve as there
  const auto file = ff::fuzz::scratch(true) / "semispan" / "case.yaml";
  ff::fuzz::write_input(file, data, size);
  const std::string path = file.string();
  // The case opened as every command opens it (parse, document check, `aircraft:` include, `overrides:`).
  // When that fails, `show` and every loader stop at this same call with the same error: none is run.
  std::optional<ff::io::OpenCase> oc;
  try {
    oc.emplace(ff::io::open_case(file));
  } catch (const ff::InputError&) {
    return 0;
  }
  // `show` (the resolved aircraft and the rotor summary) on every case that opens, from that open; then the
  // loader of every command whose section the resolved case has (a loader without its section stops at the
  // missing section, after the readers of the sections it shares with the loaders that do run).
  load([&] {
    const auto r = ff::io::resolved_aircraft(*oc, path);
    return ff::io::shown_text(r, r.rotor ? std::optional(ff::assembly::rotor_summary(*r.rotor, 0.0, r.rotor_speeds))
                                         : std::nullopt);
  });
  const YAML::Node& root = oc->file.root;
  const auto has = [&](const char* section) { return root.IsMap() && root[section].IsDefined(); };
  if (has("blade_modes")) load([&] { return ff::io::load_blade_modes_case(path); });
  if (has("fan")) load([&] { return ff::io::load_fan_case(path); });
  if (has("airframe")) load([&] { return ff::io::load_airframe_case(path); });
  if (has("flutter")) load([&] { return ff::io::load_folding_flutter_case(path); });
  if (has("gust")) load([&] { return ff::io::load_folding_gust_case(path); });
  if (has("featherstop")) load([&] { return ff::io::load_featherstop_case(path); });
  if (has("stability")) load([&] { return ff::io::load_stability_case(path); });
  return 0;
}
