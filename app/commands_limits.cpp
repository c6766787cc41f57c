// Command `limits`: gust and maneuver limits during blade feathering (feather-stop runs at constant rpm).
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "analysis/featherstop/featherstop_case.hpp"
#include "analysis/limits/feathering_limits.hpp"
#include "command.hpp"
#include "io/limits_input.hpp"
#include "io/limits_output.hpp"
#include "io/rotor_summary_output.hpp"

namespace ff::app {

Command limits_command() {
  Command c;
  c.name = "limits";
  c.takes_jobs = true;
  c.help = "Gust and maneuver limits during blade feathering (the report's IV.A.6, ARAP06 at constant rpm): at each "
           "rotor speed of the case's `limits:` section, the windmilling collective, feather-stop runs without and "
           "with a 1-cosine vertical gust (two sizes: the linearity check) and a maneuver trim (wing and shaft angle "
           "for the load factor); the bending at the load station (the fold hinge) of every blade against the "
           "allowable schedules gives the limit gust and load factor versus rpm. Progress on stderr. Writes "
           "limits.csv (one row per rotor speed, its status), runs.csv and summary.json. Exit code 5 when a point "
           "failed (its row is written).";
  c.footer = "Case file: `limits:` (docs/CASE_FILES.md, Feathering limits) with `featherstop:` here or in "
             "limits.featherstop_case";
  c.default_out = case_out("limits");
  c.default_out_help = "out/<case>/limits";
  c.execute = stages(
      [](const Invocation& inv) {
        auto in = io::load_limits_case(inv.input);
        featherstop::assemble(in.featherstop);  // strips, modal bases (io only reads)
        return in;
      },
      [](const limits::FeatheringLimitsCase& in, const Invocation& inv) {
        return limits::run_case(in, &std::cerr, inv.common->jobs);
      },
      [](const limits::FeatheringLimitsCase& in, const limits::FeatheringLimitsResult& result, const Invocation& inv) {
        nlohmann::json extra;
        extra["case_file"] = inv.input;
        extra["featherstop_notes"] = in.featherstop.notes;
        const auto& u = *in.featherstop.units;
        if (result.rotor_summary)  // at the flight density and the limits' rotor speeds
          extra["rotor_summary"] = io::rotor_summary_json(*result.rotor_summary, u);
        io::write_limits(result, in.request, inv.out, u, extra);
        std::cout << fmt::format("feathering limits at {:.1f} {} (load station at {:.4g} {}):\n",
                                 u.from_si(in.request.airspeed, dim::velocity), u.label(dim::velocity),
                                 u.from_si(in.request.load_station_radius, dim::length), u.label(dim::length));
        for (const auto& p : result.points) {
          std::cout << fmt::format("  {:5.1f} % hover rpm: collective {:6.2f} deg", p.rpm_percent, p.collective / kDegToRad);
          if (p.increment_per_unit_gust > 0.0)
            std::cout << fmt::format(", limit gust {:.4g} {}", u.from_si(p.limit_gust, dim::velocity), u.label(dim::velocity));
          if (p.sharp_gust.done)
            std::cout << fmt::format(" (sharp-edged {:.4g})", u.from_si(p.sharp_gust.limit_gust, dim::velocity));
          if (p.maneuver_done) std::cout << fmt::format(", limit load factor {:.3g}", p.limit_load_factor);
          if (p.push_over_done) std::cout << fmt::format(" (push-over {:.3g})", p.limit_load_factor_down);
          std::cout << fmt::format("; status {}{}\n", to_string(p.summary.status),
                                   p.summary.message.empty() ? "" : " (" + p.summary.message + ")");
        }
        std::cout << "results written to " << inv.out.string() << "\n";
        return result.summary.ok() ? 0 : kIncompleteRun;
      });
  return c;
}

}  // namespace ff::app
