// Command `featherstop`: the feather-stop time-domain simulation (ARAP06), progress on stderr.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "analysis/featherstop/featherstop_case.hpp"
#include "command.hpp"
#include "io/featherstop_input.hpp"
#include "io/featherstop_output.hpp"
#include "io/rotor_summary_output.hpp"

namespace ff::app {

Command featherstop_command() {
  Command c;
  c.name = "featherstop";
  c.takes_report = true;
  c.interruptible = true;
  c.help = "Feather-stop time-domain simulation (the report's ARAP06, section II.A): proprotor blades on "
           "strips, gimbal or rigid hub, blade modes, wing-pylon-hub modes, strip aerodynamics with the "
           "wing-blade interference, collective and rotor-speed schedules. Progress on stderr. Writes "
           "time_history.csv (one column per channel, units in the headers, angles in deg) and summary.json "
           "(model, peaks, final state, integrator statistics, status). Exit code 5 when the run stopped "
           "early (runaway or solver failure), 130 when stopped by SIGINT (Ctrl-C; status \"interrupted\"); its results "
           "are written all the same.";
  c.footer = "Case file: `featherstop:` with `rotor:` (and `airframe:`, `airfoils:`): docs/CASE_FILES.md (Feather-stop).";
  c.default_out = case_out("featherstop");
  c.default_out_help = "out/<case>/featherstop";
  auto end_time = std::make_shared<double>(0.0);
  c.options = [end_time](CLI::App& cmd) {
    cmd.add_option("--end-time", *end_time, "simulated time [s], overriding run.end_time (short checks)")
        ->check(finite_number())
        ->check(CLI::PositiveNumber);
  };
  c.execute = stages(
      [end_time](const Invocation& inv) {
        auto in = io::load_featherstop_case(inv.input);
        featherstop::assemble(in);  // strips, modal bases, eq. 134 collective (io only reads)
        if (*end_time > 0.0) {
          in.options.end_time = *end_time;
          in.notes.push_back(fmt::format("end time {} s from the command line", *end_time));
        }
        return in;
      },
      [](const io::FeatherStopCase& in, const Invocation&) {
        auto options = in.options;
        double last_shown = -1.0;
        options.progress = [&last_shown](double t, double end) {
          // about every 5 % of the run, on stderr
          if (end > 0.0 && (t - last_shown >= 0.05 * end || t >= end)) {
            std::cerr << fmt::format("\rfeatherstop: t = {:.4f} of {:.4f} s ({:3.0f} %)", t, end, 100.0 * t / end)
                      << (t >= end ? "\n" : "") << std::flush;
            last_shown = t;
          }
        };
        options.stop_requested = [] { return interrupted(); };
        // the load-factor trim where the case asks for one, the run, its harmonic analysis
        auto run = featherstop::run_case(in, options);
        const auto& result = run.result;
        if (last_shown >= 0.0 && (result.time.empty() || result.time.back() < options.end_time)) std::cerr << "\n";
        return run;
      },
      [](const io::FeatherStopCase& in, const featherstop::FeatherStopCaseRun& run, const Invocation& inv) {
        const auto& result = run.result;
        const auto& model = run.model(in);
        nlohmann::json extra;
        if (run.trim) extra["load_factor_trim"] = io::load_factor_trim_json(*run.trim, *in.units);
        extra["case_file"] = inv.input;
        extra["blade_mode_source"] = in.blade_mode_source;
        extra["wing_mode_source"] = in.wing_mode_source;
        extra["notes"] = run.notes;
        if (run.rotor_summary) extra["rotor_summary"] = io::rotor_summary_json(*run.rotor_summary, *in.units);
        io::write_featherstop(model, in.options, result, inv.out, *in.units, extra, &run.harmonics);
        const double t_end = result.time.empty() ? 0.0 : result.time.back();
        std::cout << fmt::format("feather-stop: {} samples to t = {:.4f} s, {} integrator steps; status {}\n",
                                 result.time.size(), t_end, result.statistics.steps, to_string(result.summary.status));
        for (const auto& n : run.notes) std::cout << "  note: " << n << "\n";
        std::cout << "results written to " << inv.out.string() << "\n";
        if (!result.summary.ok()) {
          std::cerr << "featherfold: the feather-stop run stopped early at t = " << t_end << " s: " << result.summary.message
                    << " (everything computed up to there is in " << inv.out.string() << ")\n";
          return result.summary.status == Status::interrupted ? kInterrupted : kIncompleteRun;
        }
        return 0;
      });
  return c;
}

}  // namespace ff::app
