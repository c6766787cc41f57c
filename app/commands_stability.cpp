// Commands `stability` (proprotor / pylon stability, whirl flutter) and `identify` (modes from a time history).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>

#include <nlohmann/json.hpp>

#include "analysis/identification/modal_identification.hpp"
#include "analysis/stability/stability_analysis.hpp"
#include "analysis/stability/stability_case.hpp"
#include "command.hpp"
#include "core/diagnostics.hpp"
#include "core/output.hpp"
#include "core/units.hpp"
#include "io/history_csv.hpp"
#include "io/identify_output.hpp"
#include "io/rotor_summary_output.hpp"
#include "io/stability_input.hpp"
#include "io/stability_output.hpp"

namespace ff::app {

namespace {

int run_stability(const std::string& case_path, const std::filesystem::path& out, int jobs) {
  auto c = io::load_stability_case(case_path);
  stability::assemble(c);  // the feather-stop model and the derivative aerodynamics (io only reads)
  auto options = c.options;
  options.progress = [](const std::string& m) { std::cerr << "\r" << m << "\x1b[K" << std::flush; };
  const auto result = stability::run_case(c, options, jobs);
  std::cerr << "\n";
  nlohmann::json extra;
  extra["case_file"] = case_path;
  extra["title"] = c.featherstop.model.title;
  extra["rotor_aerodynamics"] = c.rotor_aerodynamics;
  extra["blade_mode_source"] = c.featherstop.blade_mode_source;
  extra["wing_mode_source"] = c.featherstop.wing_mode_source;
  auto notes = c.featherstop.notes;
  notes.insert(notes.end(), c.notes.begin(), c.notes.end());
  extra["notes"] = notes;
  extra["velocity_scale"] = c.velocity_scale;
  extra["rotor_speed_scale"] = c.rotor_speed_scale;
  if (result.rotor_summary)  // at the flight density and the rotor speeds of the sweep (scaled)
    extra["rotor_summary"] = io::rotor_summary_json(*result.rotor_summary, *c.featherstop.units);
  io::write_stability(result, c.options, out, *c.featherstop.units, extra);
  std::cout << fmt::format("stability: {} rotor speeds x {} airspeeds in {:.2f} s\n", c.options.rotor_speeds.size(),
                           c.options.airspeeds.size(), result.wall_time);
  const bool scaled = c.velocity_scale != 1.0 || c.rotor_speed_scale != 1.0;
  if (scaled)
    std::cout << fmt::format("  (rotor speeds and airspeeds as written in the case, i.e. divided by the scales {} and {})\n",
                             c.rotor_speed_scale, c.velocity_scale);
  for (const auto& s : result.sweeps) {
    const auto& b = s.boundary;
    const std::string method = s.points.empty() ? "" : s.points.front().method;
    const double rpm = s.rotor_speed / kRpmToRadPerSec / c.rotor_speed_scale;
    const double kt = 1.0 / kMetresPerKnot / c.velocity_scale;
    if (b.kind == "none") {
      std::cout << fmt::format("  {:7.1f} rpm: stable to {:.1f} kt ({})\n", rpm, c.options.airspeeds.back() * kt, method);
    } else {
      const std::string margin = c.options.limit_speed > 0.0
                                     ? fmt::format(", margin to {:.2f} V_L {:+.1f} kt", c.options.limit_factor, b.margin * kt)
                                     : std::string();
      std::cout << fmt::format("  {:7.1f} rpm: {} at {:.2f} kt, {} ({:.3f} Hz){} ({})\n", rpm, b.kind, b.airspeed * kt, b.mode,
                               b.frequency / (2.0 * kPi), margin, method);
    }
  }
  std::cout << "results written to " << out.string() << "\n";
  if (!result.ok()) {
    std::cerr << "featherfold: some stability points failed (first: " << to_string(result.summary.status) << ", "
              << result.summary.message << "); the rest is in " << out.string() << "\n";
    return kIncompleteRun;
  }
  return 0;
}

}  // namespace

Command stability_command() {
  Command c;
  c.name = "stability";
  c.takes_report = true;
  c.takes_jobs = true;
  c.help = "Proprotor / pylon stability (whirl flutter, report III.B.1, IV.A.4.a): at each rotor speed and airspeed "
           "of the case's `stability:` section, trims the rotor (windmilling: collective for zero torque), "
           "linearises the feather-stop equations about the equilibrium, and computes the modes in multiblade "
           "coordinates (constant coefficients) or by Floquet analysis (periodic ones); tracks each named mode "
           "across airspeed and locates the stability boundary. Writes eigenvalues.csv, root_loci.csv, "
           "boundary.csv and summary.json. Exit code 5 when some points failed (the rest is written; summary.json "
           "has the first failed point's status: not_converged, not_finite or failed).";
  c.footer = "Case file: a feather-stop case plus `stability:` (docs/CASE_FILES.md, Stability).";
  c.default_out = case_out("stability");
  c.default_out_help = "out/<case>/stability";
  c.execute = [](const Invocation& inv) { return run_stability(inv.input, inv.out, inv.common->jobs); };
  return c;
}

Command identify_command() {
  Command c;
  c.name = "identify";
  c.help = "Frequencies and damping ratios from a free-decay time history (the report's correlation method): "
           "matrix pencil for one channel, ERA for several, model order from the singular values, a "
           "stabilisation check over higher orders, energy share and fit residual. Writes modes.csv and summary.json. "
           "Exit code 5 when the signals allow no identification (zero or not finite; status in summary.json).";
  c.input_name = "history";
  c.input_help = "time-history CSV (a header row of \"name [unit]\", a time column)";
  c.default_out = case_out("identify");
  c.default_out_help = "out/<history>/identify";
  auto args = std::make_shared<identification::HistoryRequest>();
  c.options = [args](CLI::App& cmd) {
    cmd.add_option("--channels", args->channels, "column names, comma separated")->required()->delimiter(',');
    cmd.add_option("--start", args->start, "window start [s]")->check(finite_number());
    cmd.add_option("--end", args->end, "window end [s] (default: the end)")->check(finite_number());
    cmd.add_option("--order", args->options.order, "model order (poles); default from the singular values")
        ->check(CLI::Range(0, 1000));
    cmd.add_option("--tolerance", args->options.singular_tolerance, "singular-value fraction for the automatic order")
        ->check(finite_number())
        ->check(CLI::PositiveNumber);
  };
  c.execute = stages(
      [args](const Invocation& inv) {
        auto request = *args;
        request.history = inv.input;
        return std::pair(io::read_history_csv(request.history), request);
      },
      [](const std::pair<io::HistoryTable, identification::HistoryRequest>& in, const Invocation&) {
        return identification::identify_history(in.first, in.second);
      },
      [](const std::pair<io::HistoryTable, identification::HistoryRequest>& in,
         const identification::HistoryIdentification& id, const Invocation& inv) {
        const auto& r = id.result;
        io::write_identify(id, in.second, inv.out);
        std::cout << fmt::format("identify ({}): {} channel(s), {} samples at {:.3g} s, order {}, fit residual {:.2e}\n",
                                 r.method, in.second.channels.size(), id.samples, id.sample_interval, r.order, r.fit_residual);
        for (const auto& m : r.modes)
          if (m.energy_share >= 0.01)
            std::cout << fmt::format("  {:9.4f} Hz  damping ratio {:+.5f}  energy {:5.1f} %  {}\n", m.frequency / (2.0 * kPi),
                                     m.damping_ratio, 100.0 * m.energy_share,
                                     m.stable ? "stable over orders" : "not stable over orders");
        std::cout << "results written to " << inv.out.string() << "\n";
        if (!r.summary.ok()) {
          std::cerr << "featherfold: identify: " << to_string(r.summary.status) << ": " << r.summary.message << "\n";
          return kIncompleteRun;
        }
        return 0;
      });
  return c;
}

}  // namespace ff::app
