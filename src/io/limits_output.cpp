// Result files of the feathering limits: limits.csv, runs.csv, summary.json.
#include "io/limits_output.hpp"

#include <cmath>
#include <limits>

#include "core/output.hpp"

namespace ff::io {

using namespace ff::limits;

namespace {

constexpr Dim kLimitsMomentPerVelocity = dim::moment / dim::velocity;  // F T

// NaN for a value the point has not computed (a failed point keeps its row).
double limits_or_nan(bool has, double v) { return has ? v : std::numeric_limits<double>::quiet_NaN(); }

nlohmann::json limits_json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

nlohmann::json write_limits(const FeatheringLimitsResult& result, const FeatheringLimitsRequest& q,
                            const std::filesystem::path& out_dir, const UnitSystem& u, const nlohmann::json& extra) {
  begin_output(out_dir);
  CsvTable table({CsvColumn::plain("rpm_percent"), CsvColumn::rpm("rotor_speed"), CsvColumn::text("status"),
                  CsvColumn::degrees("collective"), CsvColumn::quantity("steady_peak", dim::moment),
                  CsvColumn::quantity("gust_peak", dim::moment), CsvColumn::quantity("increment_per_unit_gust", kLimitsMomentPerVelocity),
                  CsvColumn::plain("linearity_deviation"), CsvColumn::quantity("gust_allowable", dim::moment),
                  CsvColumn::quantity("limit_gust_up", dim::velocity), CsvColumn::quantity("limit_gust_down", dim::velocity),
                  CsvColumn::quantity("limit_gust", dim::velocity), CsvColumn::quantity("limit_gust_up_linear", dim::velocity),
                  CsvColumn::quantity("limit_gust_down_linear", dim::velocity), CsvColumn::quantity("check_gust_peak", dim::moment),
                  CsvColumn::quantity("check_gust_down_peak", dim::moment),
                  CsvColumn::text("maneuver_load_kind"), CsvColumn::degrees("maneuver_alpha"),
                  CsvColumn::plain("achieved_load_factor"), CsvColumn::quantity("wing_lift_increment", dim::force),
                  CsvColumn::quantity("rotor_lift_increment", dim::force), CsvColumn::degrees("alpha_per_g"),
                  CsvColumn::quantity("maneuver_load_1g", dim::moment), CsvColumn::quantity("maneuver_load_per_g", dim::moment),
                  CsvColumn::quantity("maneuver_allowable", dim::moment), CsvColumn::plain("limit_load_factor"),
                  CsvColumn::plain("limit_load_factor_linear"),
                  CsvColumn::plain("check_load_factor"), CsvColumn::quantity("check_maneuver_load", dim::moment),
                  CsvColumn::quantity("sharp_gust_peak", dim::moment),
                  CsvColumn::quantity("sharp_increment_per_unit_gust", kLimitsMomentPerVelocity),
                  CsvColumn::quantity("sharp_limit_gust_up", dim::velocity), CsvColumn::quantity("sharp_limit_gust_down", dim::velocity),
                  CsvColumn::quantity("sharp_limit_gust", dim::velocity), CsvColumn::plain("limit_load_factor_down"),
                  CsvColumn::plain("limit_load_factor_down_linear"), CsvColumn::plain("check_load_factor_down")});
  CsvTable runs({CsvColumn::plain("rpm_percent"), CsvColumn::text("run"), CsvColumn::text("status"),
                 CsvColumn::quantity("peak", dim::moment), CsvColumn::fixed("peak_time", "s", 1.0), CsvColumn::plain("peak_blade")});
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : result.points) {
    const bool gust = p.increment_per_unit_gust > 0.0, man = p.maneuver_done, po = p.push_over_done;
    const GustLimits& sg = p.sharp_gust;
    auto velocity_or_null = [&](bool has, double v) { return has ? limits_json_number(u.from_si(v, dim::velocity)) : nlohmann::json(); };
    auto moment_or_null = [&](double v) { return v >= 0.0 ? limits_json_number(u.from_si(v, dim::moment)) : nlohmann::json(); };
    table.add_row({p.rpm_percent, p.rotor_speed, std::string(to_string(p.summary.status)), p.collective,
                   limits_or_nan(!p.runs.empty(), p.steady_peak), limits_or_nan(gust, p.gust_peak), limits_or_nan(gust, p.increment_per_unit_gust),
                   limits_or_nan(p.linearity_deviation >= 0.0, p.linearity_deviation), p.gust_allowable,
                   limits_or_nan(gust, p.limit_gust_up), limits_or_nan(gust, p.limit_gust_down), limits_or_nan(gust, p.limit_gust),
                   limits_or_nan(gust, p.limit_gust_up_linear), limits_or_nan(gust, p.limit_gust_down_linear),
                   limits_or_nan(p.check_gust_peak >= 0.0, p.check_gust_peak),
                   limits_or_nan(p.check_gust_down_peak >= 0.0, p.check_gust_down_peak), p.maneuver_load_kind, limits_or_nan(man, p.maneuver_alpha),
                   limits_or_nan(man, p.achieved_load_factor), limits_or_nan(man, p.wing_lift_increment), limits_or_nan(man, p.rotor_lift_increment),
                   limits_or_nan(man, p.alpha_per_g), limits_or_nan(man, p.maneuver_load_1g), limits_or_nan(man, p.maneuver_load_per_g),
                   p.maneuver_allowable, limits_or_nan(man, p.limit_load_factor), limits_or_nan(man, p.limit_load_factor_linear), limits_or_nan(p.check_load_factor >= 0.0, p.check_load_factor),
                   limits_or_nan(p.check_maneuver_load >= 0.0, p.check_maneuver_load), limits_or_nan(sg.done, sg.peak),
                   limits_or_nan(sg.done, sg.increment_per_unit_gust), limits_or_nan(sg.done, sg.limit_gust_up),
                   limits_or_nan(sg.done, sg.limit_gust_down), limits_or_nan(sg.done, sg.limit_gust),
                   limits_or_nan(po, p.limit_load_factor_down), limits_or_nan(po, p.limit_load_factor_down_linear),
                   limits_or_nan(p.check_load_factor_down >= 0.0, p.check_load_factor_down)});
    nlohmann::json rj = nlohmann::json::array();
    for (const auto& r : p.runs) {
      runs.add_row({p.rpm_percent, r.name, std::string(to_string(r.summary.status)), r.peak, r.peak_time,
                    static_cast<double>(r.peak_blade)});
      rj.push_back({{"run", r.name}, {"status", to_string(r.summary.status)}, {"message", r.summary.message},
                    {"peak", u.from_si(r.peak, dim::moment)}, {"peak_time_s", r.peak_time}, {"peak_blade", r.peak_blade}});
    }
    const double per_unit = u.from_si(p.increment_per_unit_gust, dim::moment) / u.from_si(1.0, dim::velocity);
    points.push_back({{"rpm_percent", p.rpm_percent},
                      {"rotor_speed_rpm", p.rotor_speed / kRpmToRadPerSec},
                      {"status", to_string(p.summary.status)},
                      {"message", p.summary.message},
                      {"collective_deg", p.collective / kDegToRad},
                      {"trim_torque", u.from_si(p.trim_torque, dim::moment)},
                      {"gust", {{"steady_peak", u.from_si(p.steady_peak, dim::moment)},
                                {"gust_peak", u.from_si(p.gust_peak, dim::moment)},
                                {"increment_per_unit_gust", limits_json_number(per_unit)},
                                {"linearity_deviation", p.linearity_deviation >= 0.0 ? limits_json_number(p.linearity_deviation) : nlohmann::json()},
                                {"allowable", u.from_si(p.gust_allowable, dim::moment)},
                                {"limit_gust_up", gust ? limits_json_number(u.from_si(p.limit_gust_up, dim::velocity)) : nlohmann::json()},
                                {"limit_gust_down", gust ? limits_json_number(u.from_si(p.limit_gust_down, dim::velocity)) : nlohmann::json()},
                                {"limit_gust", gust ? limits_json_number(u.from_si(p.limit_gust, dim::velocity)) : nlohmann::json()},
                                {"limit_gust_up_linear", gust ? limits_json_number(u.from_si(p.limit_gust_up_linear, dim::velocity)) : nlohmann::json()},
                                {"limit_gust_down_linear", gust ? limits_json_number(u.from_si(p.limit_gust_down_linear, dim::velocity)) : nlohmann::json()},
                                {"check_gust_peak", p.check_gust_peak >= 0.0 ? limits_json_number(u.from_si(p.check_gust_peak, dim::moment)) : nlohmann::json()},
                                {"check_gust_down_peak", p.check_gust_down_peak >= 0.0 ? limits_json_number(u.from_si(p.check_gust_down_peak, dim::moment)) : nlohmann::json()}}},
                      {"sharp_gust",
                       {{"computed", sg.done},
                        {"gust_peak", sg.done ? limits_json_number(u.from_si(sg.peak, dim::moment)) : nlohmann::json()},
                        {"increment_per_unit_gust",
                         sg.done ? limits_json_number(u.from_si(sg.increment_per_unit_gust, dim::moment) / u.from_si(1.0, dim::velocity))
                                 : nlohmann::json()},
                        {"limit_gust_up", velocity_or_null(sg.done, sg.limit_gust_up)},
                        {"limit_gust_down", velocity_or_null(sg.done, sg.limit_gust_down)},
                        {"limit_gust", velocity_or_null(sg.done, sg.limit_gust)},
                        {"limit_gust_up_linear", velocity_or_null(sg.done, sg.limit_gust_up_linear)},
                        {"limit_gust_down_linear", velocity_or_null(sg.done, sg.limit_gust_down_linear)},
                        {"check_gust_peak", moment_or_null(sg.check_up_peak)},
                        {"check_gust_down_peak", moment_or_null(sg.check_down_peak)}}},
                      {"push_over", {{"computed", po},
                                     {"limit_load_factor", po ? limits_json_number(p.limit_load_factor_down) : nlohmann::json()},
                                     {"limit_load_factor_linear", po ? limits_json_number(p.limit_load_factor_down_linear) : nlohmann::json()},
                                     {"check_load_factor", p.check_load_factor_down >= 0.0 ? limits_json_number(p.check_load_factor_down) : nlohmann::json()},
                                     {"check_load", moment_or_null(p.check_maneuver_load_down)}}},
                      {"maneuver", {{"computed", man},
                                    {"load_kind", p.maneuver_load_kind},
                                    {"alpha_deg", p.maneuver_alpha / kDegToRad},
                                    {"achieved_load_factor", p.achieved_load_factor},
                                    {"wing_lift_1g", u.from_si(p.wing_lift_1g, dim::force)},
                                    {"rotor_lift_1g", u.from_si(p.rotor_lift_1g, dim::force)},
                                    {"wing_lift_increment", u.from_si(p.wing_lift_increment, dim::force)},
                                    {"rotor_lift_increment", u.from_si(p.rotor_lift_increment, dim::force)},
                                    {"alpha_per_g_deg", p.alpha_per_g / kDegToRad},
                                    {"load_1g", u.from_si(p.maneuver_load_1g, dim::moment)},
                                    {"load_n", u.from_si(p.maneuver_load_n, dim::moment)},
                                    {"load_per_g", u.from_si(p.maneuver_load_per_g, dim::moment)},
                                    {"allowable", u.from_si(p.maneuver_allowable, dim::moment)},
                                    {"limit_load_factor", man ? limits_json_number(p.limit_load_factor) : nlohmann::json()},
                                    {"limit_load_factor_linear", man ? limits_json_number(p.limit_load_factor_linear) : nlohmann::json()},
                                    {"check_load_factor", p.check_load_factor >= 0.0 ? limits_json_number(p.check_load_factor) : nlohmann::json()},
                                    {"check_load", p.check_maneuver_load >= 0.0 ? limits_json_number(u.from_si(p.check_maneuver_load, dim::moment)) : nlohmann::json()}}},
                      {"limit_runs", p.limit_runs},
                      {"runs", rj},
                      {"notes", p.notes}});
  }
  table.write(out_dir / "limits.csv", u);
  runs.write(out_dir / "runs.csv", u);
  nlohmann::json summary{{"analysis", "gust and maneuver limits during feathering (ARAP06 at constant rpm)"},
                         {"units", u.name},
                         {"status", to_string(result.summary.status)},
                         {"message", result.summary.message},
                         {"counters", {{"points", result.summary.counters.points}}},
                         {"airspeed", u.from_si(q.airspeed, dim::velocity)},
                         {"wing_alpha_deg", result.wing_angle_of_attack / kDegToRad},
                         {"hover_rpm", q.hover_rotor_speed / kRpmToRadPerSec},
                         {"load_station_radius", u.from_si(q.load_station_radius, dim::length)},
                         {"gust_amplitude", u.from_si(q.gust_amplitude, dim::velocity)},
                         {"gust_length", u.from_si(q.gust_length, dim::length)},
                         {"load_factor", q.load_factor},
                         {"push_over", q.push_over},
                         {"sharp_edged", q.sharp_edged},
                         {"weight", u.from_si(q.weight, dim::force)},
                         {"files", {"limits.csv", "runs.csv"}},
                         {"points", points},
                         {"notes", result.notes}};
  if (result.plunge_weight > 0.0)  // the free aircraft (a rigid-body plunge): its plunging weight per side
    summary["plunge_weight"] = u.from_si(result.plunge_weight, dim::force);
  for (auto it = extra.begin(); it != extra.end(); ++it) summary[it.key()] = it.value();
  write_json(out_dir / "summary.json", summary);
  return summary;
}

}  // namespace ff::io
