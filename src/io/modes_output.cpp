// Result files of the blade normal modes and the fan diagram: frequencies, shapes, per-rev lines, summary.json.
#include "io/modes_output.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/output.hpp"
#include "io/rotor_summary_output.hpp"

namespace ff::io {

using analysis::BladeModeCase;
using analysis::BladeModesResult;
using analysis::FanRequest;

namespace {

double per_rev(double freq, double omega) { return omega > 0 ? freq / omega : std::nan(""); }

nlohmann::json case_json(const BladeModeCase& c) {
  nlohmann::json j;
  j["mode_set"] = rotor::to_string(c.mode_set);
  j["solver"] = c.modes.solver;
  j["rotor_speed_rpm"] = c.point.rotor_speed / kRpmToRadPerSec;
  j["collective_deg"] = c.point.collective / kDegToRad;
  j["uncoupled_reference"] = c.uncoupled_reference;
  auto& modes = j["modes"];
  modes = nlohmann::json::array();
  for (std::size_t k = 0; k < c.modes.modes.size(); ++k) {
    const auto& m = c.modes.modes[k];
    nlohmann::json mj{{"index", k + 1}, {"frequency_hz", m.frequency / (2 * kPi)}, {"dominant", m.dominant}};
    const double pr = per_rev(m.frequency, c.point.rotor_speed);
    if (std::isfinite(pr)) mj["per_rev"] = pr;
    modes.push_back(mj);
  }
  return j;
}

std::vector<CsvColumn> frequency_columns() {
  return {CsvColumn::text("solver"),      CsvColumn::text("mode_set"),      CsvColumn::rpm("rotor_speed"),
          CsvColumn::degrees("collective"), CsvColumn::plain("mode"),       CsvColumn::hertz("frequency"),
          CsvColumn::plain("per_rev"),    CsvColumn::text("dominant"),      CsvColumn::quantity("effective_mass", dim::mass)};
}

void add_frequency_rows(CsvTable& t, const BladeModeCase& c) {
  for (std::size_t k = 0; k < c.modes.modes.size(); ++k) {
    const auto& m = c.modes.modes[k];
    t.add_row({c.modes.solver + (c.uncoupled_reference ? "_uncoupled" : ""), rotor::to_string(c.mode_set),
               c.point.rotor_speed, c.point.collective, static_cast<double>(k + 1), m.frequency,
               per_rev(m.frequency, c.point.rotor_speed), m.dominant, c.effective_mass[k]});
  }
}

nlohmann::json rotor_json(const rotor::RotorModel& rotor, const rotor::RotorSummary& summary) {
  return {{"title", rotor.title},
          {"type", rotor::to_string(rotor.type)},
          {"blade_count", rotor.blade_count},
          {"radius_m", rotor.blade.table.tip_radius},
          {"root_radius_m", rotor.blade.root.radius},
          {"precone_deg", rotor.precone / kDegToRad},
          {"blade_mass_kg", summary.blade_mass}};
}

}  // namespace

nlohmann::json write_blade_modes(const BladeModesResult& result, const rotor::RotorModel& rotor,
                                 const std::filesystem::path& out_dir, const UnitSystem& units) {
  begin_output(out_dir);
  CsvTable freq(frequency_columns());
  CsvTable shapes({CsvColumn::text("solver"), CsvColumn::text("mode_set"), CsvColumn::rpm("rotor_speed"),
                   CsvColumn::degrees("collective"), CsvColumn::plain("mode"), CsvColumn::quantity("r", dim::length),
                   CsvColumn::plain("r_over_R"), CsvColumn::plain("phi_eta"), CsvColumn::plain("phi_xi"),
                   CsvColumn::fixed("phi_theta", "rad per unit", 1.0)});
  nlohmann::json cases = nlohmann::json::array();
  const double R = rotor.blade.table.tip_radius;
  for (const auto& c : result.cases) {
    add_frequency_rows(freq, c);
    for (std::size_t k = 0; k < c.modes.modes.size(); ++k)
      for (std::size_t i = 0; i < c.modes.station_radius.size(); ++i) {
        const auto& m = c.modes.modes[k];
        shapes.add_row({c.modes.solver, rotor::to_string(c.mode_set), c.point.rotor_speed, c.point.collective,
                        static_cast<double>(k + 1), c.modes.station_radius[i], c.modes.station_radius[i] / R,
                        m.flap[i], m.lag[i], m.pitch[i]});
      }
    cases.push_back(case_json(c));
  }
  freq.write(out_dir / "frequencies.csv", units);
  shapes.write(out_dir / "shapes.csv", units);
  nlohmann::json summary{{"analysis", "blade normal modes"},
                         {"units", units.name},
                         {"rotor", rotor_json(rotor, result.rotor_summary)},
                         {"rotor_summary", rotor_summary_json(result.rotor_summary, units)},
                         {"files", {"frequencies.csv", "shapes.csv"}},
                         {"cases", cases},
                         {"notes", result.notes}};
  write_json(out_dir / "summary.json", summary);
  return summary;
}

nlohmann::json write_fan(const BladeModesResult& result, const FanRequest& request, const rotor::RotorModel& rotor,
                         const std::filesystem::path& out_dir, const UnitSystem& units) {
  begin_output(out_dir);
  CsvTable fan(frequency_columns());
  for (const auto& c : result.cases) add_frequency_rows(fan, c);
  fan.write(out_dir / "fan.csv", units);
  std::vector<CsvColumn> cols{CsvColumn::rpm("rotor_speed")};
  for (int n = 1; n <= request.per_rev_lines; ++n) cols.push_back(CsvColumn::hertz(fmt::format("{}_per_rev", n)));
  CsvTable lines(cols);
  for (double omega : request.rotor_speeds) {
    std::vector<double> row{omega};
    for (int n = 1; n <= request.per_rev_lines; ++n) row.push_back(n * omega);
    lines.add_values(row);
  }
  lines.write(out_dir / "per_rev_lines.csv", units);
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : result.cases) cases.push_back(case_json(c));
  nlohmann::json summary{{"analysis", "fan diagram"},
                         {"units", units.name},
                         {"rotor", rotor_json(rotor, result.rotor_summary)},
                         {"rotor_summary", rotor_summary_json(result.rotor_summary, units)},
                         {"files", {"fan.csv", "per_rev_lines.csv"}},
                         {"cases", cases},
                         {"notes", result.notes}};
  write_json(out_dir / "summary.json", summary);
  return summary;
}

}  // namespace ff::io
