// Result files of the folding gust and maneuver response: histories, peaks, limits, summary.json.
#include "io/gust_output.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/output.hpp"
#include "data/folding_model.hpp"

namespace ff::io {

using namespace ff::analysis;

std::string gust_fold_tag(double fold_rad) { return fmt::format("{:05.1f}", fold_rad / kDegToRad); }
std::string gust_speed_tag(double airspeed) { return fmt::format("{:.6g}", airspeed); }
std::string gust_history_file(double fold_rad, double airspeed, const std::string& gust, const std::string& method) {
  return fmt::format("history_{}_{}_{}_{}.csv", gust_fold_tag(fold_rad), gust_speed_tag(airspeed), gust, method);
}

nlohmann::json write_folding_gust(const FoldingGustResult& result, const FoldingGustRequest& q,
                                  const std::filesystem::path& out_dir, const UnitSystem& units) {
  begin_output(out_dir);
  auto load_dim = [](const LoadStation& st) { return is_moment(st.quantity) ? dim::moment : dim::force; };
  CsvTable peaks({CsvColumn::degrees("fold_angle"), CsvColumn::quantity("airspeed", dim::velocity), CsvColumn::text("gust"),
                  CsvColumn::text("method"), CsvColumn::text("station"), CsvColumn::text("quantity"),
                  CsvColumn::fixed("peak", "see unit", 1.0), CsvColumn::text("unit"), CsvColumn::fixed("time_of_peak", "s", 1.0),
                  CsvColumn::fixed("per_unit_gust", "see unit per " + units.label(dim::velocity), 1.0)});
  const double per_velocity = units.from_si(1.0, dim::velocity);  // an SI per-unit-gust value times this: per unit
  CsvTable limits({CsvColumn::degrees("fold_angle"), CsvColumn::quantity("airspeed", dim::velocity), CsvColumn::text("gust"),
                   CsvColumn::text("method"), CsvColumn::text("station"), CsvColumn::quantity("limit_gust", dim::velocity),
                   CsvColumn::plain("limit_load_factor")});
  nlohmann::json points = nlohmann::json::array();
  std::set<std::string> written;
  for (const auto& p : result.points) {
    nlohmann::json pj{{"fold_angle_deg", p.fold_angle / kDegToRad},
                      {"airspeed", units.from_si(p.airspeed, dim::velocity)},
                      {"time_step_s", p.grid.dt},
                      {"steps", p.grid.steps},
                      {"notes", p.notes}};
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : p.runs) {
      const std::string file = gust_history_file(p.fold_angle, units.from_si(p.airspeed, dim::velocity), r.gust, r.method);
      if (!written.insert(file).second)
        throw OutputError("gust: two runs of the sweep would both write " + (out_dir / file).string());
      std::vector<CsvColumn> cols{CsvColumn::fixed("time", "s", 1.0)};
      for (const auto& c : p.coordinate_names) cols.push_back(CsvColumn::quantity("q " + c + " largest strip plunge", dim::length));
      for (std::size_t c = 0; c < p.channel_names.size(); ++c) cols.push_back(CsvColumn::quantity(p.channel_names[c], p.channel_dims[c]));
      for (const auto& st : q.loads) cols.push_back(CsvColumn::quantity(st.name + " " + to_string(st.quantity), load_dim(st)));
      CsvTable h(std::move(cols));
      for (std::size_t k = 0; k < r.history.time.size(); ++k) {
        std::vector<double> row{r.history.time[k]};
        const auto kk = static_cast<Eigen::Index>(k);
        for (Eigen::Index j = 0; j < r.history.coordinates.rows(); ++j) row.push_back(r.history.coordinates(j, kk) * p.coordinate_scale(j));
        for (Eigen::Index c = 0; c < r.history.outputs.rows(); ++c) row.push_back(r.history.outputs(c, kk));
        for (std::size_t s = 0; s < q.loads.size(); ++s)
          row.push_back(station_load(q.loads[s].quantity, r.history.outputs.col(kk).segment(6 * static_cast<Eigen::Index>(s), 6)));
        h.add_values(row);
      }
      h.write(out_dir / file, units);
      nlohmann::json pk = nlohmann::json::array();
      for (std::size_t s = 0; s < r.peaks.size(); ++s) {
        const auto& st = q.loads[s];
        const auto& x = r.peaks[s];
        const Dim ld = load_dim(st);
        peaks.add_row({p.fold_angle, p.airspeed, r.gust, r.method, st.name, std::string(to_string(st.quantity)),
                       units.from_si(x.peak, ld), units.label(ld), x.time, units.from_si(x.per_unit_gust, ld) / per_velocity});
        const double mlf = p.maneuver.computed && s < p.maneuver.limit_load_factor.size() ? p.maneuver.limit_load_factor[s] : std::nan("");
        if (st.allowable > 0.0)
          limits.add_row({p.fold_angle, p.airspeed, r.gust, r.method, st.name, x.limit_gust, mlf});
        pk.push_back({{"station", st.name},
                      {"quantity", to_string(st.quantity)},
                      {"peak", units.from_si(x.peak, ld)},
                      {"unit", units.label(ld)},
                      {"time_s", x.time},
                      {"per_unit_gust", units.from_si(x.per_unit_gust, ld) / per_velocity},
                      {"limit_gust", st.allowable > 0.0 ? nlohmann::json(units.from_si(x.limit_gust, dim::velocity)) : nlohmann::json()}});
      }
      // blade tip deflections: channel "blade k tip in_plane" -> station "blade k tip", quantity "in_plane" (station
      // and quantity name the history column, as the load stations' do)
      nlohmann::json tips = nlohmann::json::array();
      for (const auto& x : r.tip_peaks) {
        const auto cut = x.station.rfind(' ');
        const std::string station = x.station.substr(0, cut), quantity = x.station.substr(cut + 1);
        peaks.add_row({p.fold_angle, p.airspeed, r.gust, r.method, station, quantity, units.from_si(x.peak, dim::length),
                       units.label(dim::length), x.time, units.from_si(x.per_unit_gust, dim::length) / per_velocity});
        tips.push_back({{"station", station},
                        {"quantity", quantity},
                        {"peak", units.from_si(x.peak, dim::length)},
                        {"unit", units.label(dim::length)},
                        {"time_s", x.time},
                        {"per_unit_gust", units.from_si(x.per_unit_gust, dim::length) / per_velocity}});
      }
      runs.push_back({{"gust", r.gust}, {"method", r.method}, {"file", file}, {"peaks", pk}, {"tip_deflections", tips},
                      {"notes", r.notes}});
    }
    pj["runs"] = runs;
    nlohmann::json mj{{"computed", p.maneuver.computed}, {"note", p.maneuver.note}};
    if (p.maneuver.computed) {
      mj["alpha_per_g_deg"] = p.maneuver.alpha_per_g / kDegToRad;
      nlohmann::json st = nlohmann::json::array();
      for (std::size_t s = 0; s < q.loads.size(); ++s)
        st.push_back({{"station", q.loads[s].name},
                      {"load_per_g", units.from_si(p.maneuver.load_per_g[s], load_dim(q.loads[s]))},
                      {"limit_load_factor", q.loads[s].allowable > 0.0 ? nlohmann::json(p.maneuver.limit_load_factor[s]) : nlohmann::json()}});
      mj["stations"] = st;
      nlohmann::json tips = nlohmann::json::array();
      for (std::size_t k = 0; 2 * k + 1 < p.maneuver.tip_per_g.size(); ++k)
        tips.push_back({{"station", folding_blade_name(static_cast<int>(k)) + " tip"},
                        {"in_plane_per_g", units.from_si(p.maneuver.tip_per_g[2 * k], dim::length)},
                        {"out_of_plane_per_g", units.from_si(p.maneuver.tip_per_g[2 * k + 1], dim::length)}});
      mj["tip_deflections"] = tips;
      nlohmann::json at = nlohmann::json::array();
      for (const auto& a : p.maneuver.at_load_factors) {
        nlohmann::json at_tips = nlohmann::json::array(), at_st = nlohmann::json::array();
        for (std::size_t k = 0; 2 * k + 1 < a.tips.size(); ++k)
          at_tips.push_back({{"station", folding_blade_name(static_cast<int>(k)) + " tip"},
                             {"in_plane", units.from_si(a.tips[2 * k], dim::length)},
                             {"out_of_plane", units.from_si(a.tips[2 * k + 1], dim::length)}});
        for (std::size_t s = 0; s < q.loads.size() && s < a.loads.size(); ++s)
          at_st.push_back({{"station", q.loads[s].name}, {"load", units.from_si(a.loads[s], load_dim(q.loads[s]))}});
        at.push_back({{"load_factor", a.load_factor}, {"tip_deflections", at_tips}, {"stations", at_st}});
      }
      mj["at_load_factors"] = at;
    }
    pj["maneuver"] = mj;
    points.push_back(pj);
  }
  peaks.write(out_dir / "peaks.csv", units);
  limits.write(out_dir / "limits.csv", units);
  nlohmann::json summary{{"analysis", "folding gust and maneuver response (DFAL18)"},
                         {"units", units.name},
                         {"density", units.from_si(q.density, dim::density)},
                         {"root_source", to_string(q.tf.source)},
                         {"files", {"peaks.csv", "limits.csv"}},
                         {"points", points},
                         {"notes", result.notes}};
  write_json(out_dir / "summary.json", summary);
  return summary;
}

}  // namespace ff::io
