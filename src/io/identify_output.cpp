// Result files of `identify`: the identified modes as modes.csv and summary.json.
#include "io/identify_output.hpp"

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "core/output.hpp"
#include "core/units.hpp"

namespace ff::io {

void write_identify(const identification::HistoryIdentification& id, const identification::HistoryRequest& request,
                    const std::filesystem::path& out) {
  const auto& r = id.result;
  const auto& units = id.amplitude_units;
  // one unit for every amplitude: in the header; channels of different units: a column per row
  const bool one_unit = std::all_of(units.begin(), units.end(), [&](const std::string& u) { return u == units.front(); });
  const std::string header_unit = units.empty() ? "-" : one_unit ? units.front() : "amplitude_unit";
  begin_output(out);
  std::vector<CsvColumn> cols{CsvColumn::hertz("frequency"), CsvColumn::plain("damping_ratio"),
                              CsvColumn::fixed("real_part", "1/s", 1.0), CsvColumn::fixed("amplitude", header_unit, 1.0)};
  if (!one_unit) cols.push_back(CsvColumn::text("amplitude_unit"));
  for (auto& c : {CsvColumn::plain("energy_share"), CsvColumn::text("stable"), CsvColumn::plain("stable_orders")})
    cols.push_back(c);
  CsvTable tab(cols);
  nlohmann::json modes = nlohmann::json::array();
  for (std::size_t k = 0; k < r.modes.size(); ++k) {
    const auto& m = r.modes[k];
    if (one_unit)
      tab.add_row({m.frequency, m.damping_ratio, m.pole.real(), m.amplitude, m.energy_share,
                   std::string(m.stable ? "yes" : "no"), static_cast<double>(m.stable_orders)});
    else
      tab.add_row({m.frequency, m.damping_ratio, m.pole.real(), m.amplitude, units[k], m.energy_share,
                   std::string(m.stable ? "yes" : "no"), static_cast<double>(m.stable_orders)});
    modes.push_back({{"frequency_hz", m.frequency / (2.0 * kPi)}, {"damping_ratio", m.damping_ratio},
                     {"energy_share", m.energy_share}, {"amplitude", m.amplitude}, {"amplitude_unit", units[k]},
                     {"stable", m.stable}, {"stable_orders", m.stable_orders}});
  }
  tab.write(out / "modes.csv", unit_system_si());
  write_json(out / "summary.json", {{"history", request.history}, {"channels", request.channels},
                                    {"channel_units", id.channel_units}, {"method", r.method}, {"order", r.order},
                                    {"window_s", {id.window_start, id.window_end}}, {"sample_interval_s", r.sample_interval},
                                    {"singular_values", r.singular_values}, {"fit_residual", r.fit_residual}, {"modes", modes},
                                    {"status", to_string(r.summary.status)}, {"message", r.summary.message},
                                    {"iterations", r.summary.counters.iterations}});
}

}  // namespace ff::io
