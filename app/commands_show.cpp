// Command `show`: the aircraft a case runs, fully resolved (includes and overrides applied), as YAML.
#include <filesystem>
#include <iostream>
#include <optional>

#include "assembly/rotor_summary.hpp"
#include "command.hpp"
#include "core/output.hpp"
#include "io/case_show.hpp"

namespace ff::app {

Command show_command() {
  Command c;
  c.name = "show";
  c.help = "Prints the aircraft a case runs, fully resolved: the sections taken from its `aircraft:` file with the "
           "case's additions and `overrides:` applied, in the case's units (YAML). With -o/--out, also writes "
           "aircraft_resolved.yaml into that folder.";
  c.default_out = [](const std::string&) { return std::filesystem::path(); };
  c.default_out_help = "none: stdout only";
  c.execute = stages(
      [](const Invocation& inv) { return io::resolved_aircraft(inv.input); },
      [](const io::ResolvedAircraft& r, const Invocation&) {
        // the rotor summary at sea level at the rotor speeds the case lists
        return r.rotor ? std::optional(assembly::rotor_summary(*r.rotor, 0.0, r.rotor_speeds)) : std::nullopt;
      },
      [](const io::ResolvedAircraft& r, const std::optional<rotor::RotorSummary>& summary, const Invocation& inv) {
    const auto text = io::shown_text(r, summary);
    std::cout << text;
    if (!inv.out.empty()) {
      const auto file = inv.out / "aircraft_resolved.yaml";
      write_file(file, text);
      std::cerr << "written to " << file.string() << "\n";
    }
    return 0;
      });
  return c;
}

}  // namespace ff::app
