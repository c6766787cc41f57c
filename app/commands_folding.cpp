// Commands `flutter` and `gust`: folding flutter and divergence (DFAL17), folding gust response (DFAL18).
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "analysis/flutter/folding_flutter.hpp"
#include "analysis/response/folding_response.hpp"
#include "command.hpp"
#include "core/units.hpp"
#include "io/flutter_input.hpp"
#include "io/flutter_output.hpp"
#include "io/gust_input.hpp"
#include "io/gust_output.hpp"

namespace ff::app {

Command flutter_command() {
  Command c;
  c.name = "flutter";
  c.takes_report = true;
  c.takes_jobs = true;
  c.help = "Folding flutter and divergence (the report's DFAL17): the wing-pylon-blade finite-element model at "
           "each fold angle of the case's `folding:` section, condensed to the strip coordinates, with Theodorsen "
           "strip aerodynamics; the k-method (V-g, V-f over reduced frequency, as the report) and the p-k method "
           "(true damping at the `flutter.airspeeds`), and divergence from the steady aerodynamics. Writes "
           "in_vacuo.csv, in_vacuo_shapes.csv, vg_k_<fold>.csv and vg_pk_<fold>.csv (NASTRAN-style flutter summaries), boundaries.csv "
           "(flutter and divergence speed versus fold angle) and summary.json.";
  c.footer = "Case file: `folding:` (docs/CASE_FILES.md, Folding model) and\n"
             "  flutter: {density, methods: [k, pk], reduced_frequencies: {from, to, count},\n"
             "            airspeeds: [..], structural_damping, reference_semichord, modal_basis}";
  c.default_out = case_out("flutter");
  c.default_out_help = "out/<case>/flutter";
  c.execute = stages(
      [](const Invocation& inv) { return io::load_folding_flutter_case(inv.input); },
      [](const io::FoldingFlutterCase& in, const Invocation& inv) { return analysis::run(in.model, in.request, &std::cerr, inv.common->jobs); },
      [](const io::FoldingFlutterCase& in, const analysis::FoldingFlutterResult& result, const Invocation& inv) {
        io::write_folding_flutter(result, in.request, inv.out, *in.units);
        const auto& u = *in.units;
        const auto vlabel = u.label(dim::velocity);
        std::cout << fmt::format("folding flutter and divergence, density {:.6g} {}:\n",
                                 u.from_si(in.request.density, dim::density), u.label(dim::density));
        for (const auto& p : result.points) {
          auto describe = [&](const analysis::FlutterResult& r) -> std::string {
            if (r.flutter < 0) return "no flutter in the sweep";
            const auto& x = r.crossings[static_cast<std::size_t>(r.flutter)];
            return fmt::format("{:.1f} {} at {:.2f} Hz ({})", u.from_si(x.velocity, dim::velocity), vlabel,
                               x.frequency / (2 * kPi), x.name);
          };
          std::cout << fmt::format("  fold {:5.1f} deg:", p.fold_angle / kDegToRad);
          if (in.request.k_method) std::cout << " k-method " << describe(p.k) << ";";
          if (in.request.pk_method) std::cout << " p-k " << describe(p.pk) << ";";
          std::cout << fmt::format(" divergence {}\n", p.divergence.found
                                                           ? fmt::format("{:.1f} {}", u.from_si(p.divergence.velocity, dim::velocity), vlabel)
                                                           : std::string("none"));
        }
        std::cout << "results written to " << inv.out.string() << "\n";
        return 0;
      });
  return c;
}

Command gust_command() {
  Command c;
  c.name = "gust";
  c.takes_report = true;
  c.takes_jobs = true;
  c.help = "Folding gust and maneuver response (the report's DFAL18): at each fold angle and airspeed of the case's "
           "`gust:` section, 1-cosine / sharp-edged / tabulated vertical gusts by the transfer-function method "
           "(residues at the p-k or k-method roots, eqs. 193-213) and the state-space method (Jones-Wagner and "
           "Kussner lag states), internal loads at the named elements, the quasi-static maneuver increment and the "
           "limit gust and load factor. Writes history_*.csv, peaks.csv, limits.csv and summary.json.";
  c.footer = "Case file: `gust:` (docs/CASE_FILES.md, Folding gust response) with `folding:` here or in gust.folding_case";
  c.default_out = case_out("gust");
  c.default_out_help = "out/<case>/gust";
  c.execute = stages(
      [](const Invocation& inv) { return io::load_folding_gust_case(inv.input); },
      [](const io::FoldingGustCase& in, const Invocation& inv) { return analysis::run(in.model, in.request, &std::cerr, inv.common->jobs); },
      [](const io::FoldingGustCase& in, const analysis::FoldingGustResult& result, const Invocation& inv) {
        io::write_folding_gust(result, in.request, inv.out, *in.units);
        const auto& u = *in.units;
        std::cout << "folding gust response (peaks of the load increments):\n";
        for (const auto& p : result.points)
          for (const auto& r : p.runs)
            for (std::size_t s = 0; s < r.peaks.size(); ++s) {
              const auto& pk = r.peaks[s];
              const Dim ld = analysis::is_moment(in.request.loads[s].quantity) ? dim::moment : dim::force;
              std::cout << fmt::format("  fold {:5.1f} deg, {:.1f} {}, {} {}: {} peak {:.4g} {} at {:.3f} s{}\n",
                                       p.fold_angle / kDegToRad, u.from_si(p.airspeed, dim::velocity), u.label(dim::velocity),
                                       r.gust, r.method, pk.station, u.from_si(pk.peak, ld), u.label(ld), pk.time,
                                       pk.limit_gust > 0 ? fmt::format(", limit gust {:.1f} {}", u.from_si(pk.limit_gust, dim::velocity),
                                                                       u.label(dim::velocity))
                                                         : std::string());
            }
        // the largest blade tip deflections of each run (every blade's are in peaks.csv)
        for (const auto& p : result.points)
          for (const auto& r : p.runs) {
            if (r.tip_peaks.empty()) continue;
            const double in_plane = r.largest_tip_in_plane, out_of_plane = r.largest_tip_out_of_plane;
            std::cout << fmt::format("  fold {:5.1f} deg, {:.1f} {}, {} {}: blade tip deflection in-plane {:.4g} {}, "
                                     "out-of-plane {:.4g} {}\n", p.fold_angle / kDegToRad, u.from_si(p.airspeed, dim::velocity),
                                     u.label(dim::velocity), r.gust, r.method, u.from_si(in_plane, dim::length), u.label(dim::length),
                                     u.from_si(out_of_plane, dim::length), u.label(dim::length));
          }
        std::cout << "results written to " << inv.out.string() << "\n";
        return 0;
      });
  return c;
}

}  // namespace ff::app
