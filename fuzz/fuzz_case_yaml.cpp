// Fuzz target: a YAML case file read by the loaders of every case command, as the command line opens it
// (aircraft include, overrides, every section's reader). Input errors are the expected outcome; anything
// else that escapes (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/diagnostics.hpp"
#include "fuzz_support.hpp"
#include "io/airframe_input.hpp"
#include "io/blade_input.hpp"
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
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto mentions = [&](std::string_view section) { return text.find(section) != std::string_view::npos; };
  // `show` (the include and override layer alone) on every input; a command's loader when the input names
  // its section (without it the loader stops at the missing section after the same parse).
  load([&] { return ff::io::resolved_aircraft_yaml(path); });
  if (mentions("blade_modes")) load([&] { return ff::io::load_blade_modes_case(path); });
  if (mentions("fan")) load([&] { return ff::io::load_fan_case(path); });
  if (mentions("airframe")) load([&] { return ff::io::load_airframe_case(path); });
  if (mentions("flutter")) load([&] { return ff::io::load_folding_flutter_case(path); });
  if (mentions("gust")) load([&] { return ff::io::load_folding_gust_case(path); });
  if (mentions("featherstop")) load([&] { return ff::io::load_featherstop_case(path); });
  if (mentions("stability")) load([&] { return ff::io::load_stability_case(path); });
  return 0;
}
