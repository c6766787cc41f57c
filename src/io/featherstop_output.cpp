// Result files of the feather-stop simulation: time_history.csv and summary.json.
#include "io/featherstop_output.hpp"

#include <cmath>

namespace ff::io {

using namespace ff::featherstop;

CsvColumn channel_column(const Channel& c) {
  if (c.angle) {
    if (c.dimension == dim::none) return CsvColumn::degrees(c.name);
    if (c.dimension == dim::frequency) return CsvColumn::fixed(c.name, "deg/s", 1.0 / kDegToRad);
    if (c.dimension == Dim{0, 0, -2}) return CsvColumn::fixed(c.name, "deg/s^2", 1.0 / kDegToRad);
  }
  if (c.dimension == dim::frequency)  // rotor speed in rad/s; rates of dimensionless modal coordinates in 1/s
    return CsvColumn::fixed(c.name, c.name == "rotor_speed" ? "rad/s" : "1/s", 1.0);
  return CsvColumn::quantity(c.name, c.dimension);
}

namespace {
bool is_rotor_speed(const Channel& c) { return c.name == "rotor_speed" && c.dimension == dim::frequency; }

// Value of an SI number in the column's unit.
double in_column_units(const CsvColumn& col, double si, const UnitSystem& u) {
  if (!col.fixed_unit.empty()) return si * col.fixed_factor;
  return u.from_si(si, col.dim);
}
std::string column_unit(const CsvColumn& col, const UnitSystem& u) {
  if (!col.fixed_unit.empty()) return col.fixed_unit;
  return col.dim == dim::none ? "-" : u.label(col.dim);
}
}  // namespace

namespace {
// time, then the channels of one time base (load channels or the others; all when `all`).
CsvTable channel_table(const FeatherStopResult& r, const std::vector<double>& time, bool all, bool loads) {
  std::vector<CsvColumn> cols{CsvColumn::quantity("time", dim::time)};
  auto wanted = [&](const Channel& c) { return all || c.load == loads; };
  for (const auto& c : r.channels) {
    if (!wanted(c)) continue;
    cols.push_back(channel_column(c));
    if (is_rotor_speed(c)) cols.push_back(CsvColumn::rpm("rotor_speed_rpm"));
  }
  CsvTable t(cols);
  for (std::size_t i = 0; i < time.size(); ++i) {
    std::vector<double> row{time[i]};
    for (const auto& c : r.channels) {
      if (!wanted(c)) continue;
      const double v = i < c.values.size() ? c.values[i] : std::nan("");
      row.push_back(v);
      if (is_rotor_speed(c)) row.push_back(v);
    }
    t.add_values(row);
  }
  return t;
}
}  // namespace

CsvTable time_history_table(const FeatherStopResult& r) { return channel_table(r, r.time, r.load_time.empty(), false); }

CsvTable loads_history_table(const FeatherStopResult& r) { return channel_table(r, r.load_time, false, true); }

nlohmann::json load_factor_trim_json(const featherstop::LoadFactorTrim& t, const UnitSystem& u) {
  return {{"load_factor", t.load_factor},
          {"achieved_load_factor", t.achieved_load_factor},
          {"weight", u.from_si(t.weight, dim::force)},
          {"angle_deg", t.angle / kDegToRad},
          {"wing_lift_1g", u.from_si(t.wing_lift_1g, dim::force)},
          {"rotor_lift_1g", u.from_si(t.rotor_lift_1g, dim::force)},
          {"wing_lift_increment", u.from_si(t.wing_lift_increment, dim::force)},
          {"rotor_lift_increment", u.from_si(t.rotor_lift_increment, dim::force)},
          {"runs", t.runs}};
}

nlohmann::json featherstop_summary(const FeatherStopModel& m, const RunOptions& o, const FeatherStopResult& r,
                                   const UnitSystem& u, const nlohmann::json& extra) {
  using nlohmann::json;
  json j;
  j["analysis"] = "feather-stop time-domain simulation (AFFDL-TR-71-7 II.A, ARAP06)";
  j["title"] = m.title;
  j["units"] = u.name;
  j["status"] = to_string(r.summary.status);
  j["message"] = r.summary.message;
  j["trim_collective_deg"] = r.trim_collective / kDegToRad;

  json rotor;
  rotor["blade_count"] = m.rotor.blade_count;
  rotor["radius"] = u.from_si(m.rotor.radius, dim::length);
  rotor["strips"] = m.rotor.stations.size();
  double blade_mass = 0.0;
  for (const auto& s : m.rotor.stations) blade_mass += s.mass;
  rotor["blade_mass"] = u.from_si(blade_mass, dim::mass);
  rotor["flapping"] = m.rotor.flapping == FlappingModel::gimbal ? "gimbal" : "rigid_hub";
  rotor["rotor_speed"] = m.rotor.speed.mode == RotorSpeedMode::free ? "free" : "prescribed";
  rotor["initial_rotor_speed_rpm"] = m.rotor.speed.schedule.value(0.0) / kRpmToRadPerSec;
  rotor["inflow"] = m.rotor.inflow == InflowModel::momentum ? "momentum" : "none";
  rotor["blade_mode_coupling"] =
      m.rotor.blade_modes.coupling == BladeModeCoupling::individual ? "individual" : "multiblade";
  json bm = json::array();
  for (const auto& b : m.rotor.blade_modes.modes)
    bm.push_back({{"name", b.name},
                  {"kind", b.kind == BladeModeKind::cyclic ? "cyclic" : "collective"},
                  {"frequency_hz", b.frequency / (2.0 * kPi)}});
  rotor["blade_modes"] = bm;
  rotor["airfoils"] = json::array();
  if (m.rotor.airfoils)
    for (const auto& s : m.rotor.airfoils->sections())
      rotor["airfoils"].push_back({{"name", s.name}, {"table", s.table->name()}, {"r_over_R", {s.r_lo, s.r_hi}}});
  j["model"]["rotor"] = rotor;

  json wm = json::array();
  for (std::size_t k = 0; k < m.wing_pylon.modes.size(); ++k) {
    const auto& w = m.wing_pylon.modes[k];
    wm.push_back({{"name", w.name},
                  {"frequency_hz", w.frequency / (2.0 * kPi)},
                  {"generalized_mass", u.from_si(w.generalized_mass, dim::mass)},
                  {"damping_ratio", k < m.wing_pylon.damping_ratio.size() ? m.wing_pylon.damping_ratio[k] : 0.0}});
  }
  j["model"]["wing_pylon"] = {{"modes", wm},
                              {"strips", m.wing_pylon.strips.size()},
                              {"conversion_angle_deg", m.wing_pylon.conversion_angle / kDegToRad}};
  json rp = json::array();
  for (const auto& p : m.wing_pylon.response_points) rp.push_back(p.name);
  j["model"]["wing_pylon"]["response_points"] = rp;
  j["model"]["flight"] = {{"airspeed", u.from_si(m.flight.airspeed, dim::velocity)},
                          {"airspeed_kt", m.flight.airspeed / kMetresPerKnot},
                          {"density", u.from_si(m.flight.density, dim::density)},
                          {"speed_of_sound", u.from_si(m.flight.speed_of_sound, dim::velocity)},
                          {"wing_alpha_deg", m.flight.wing_angle_of_attack / kDegToRad},
                          {"gravity", m.flight.gravity - m.flight.frame_acceleration > 0.0}};
  if (m.flight.frame_acceleration != 0.0)
    j["model"]["flight"]["frame_acceleration"] = u.from_si(m.flight.frame_acceleration, dim::acceleration);
  j["model"]["interference"] = m.interference.enabled;
  j["options"] = {{"end_time", o.end_time},
                  {"sample_rate", o.sample_rate},
                  {"relative_tolerance", o.relative_tolerance},
                  {"absolute_tolerance", o.absolute_tolerance},
                  {"start", o.initial == InitialCondition::trimmed ? "trimmed" : "undeflected"}};
  if (o.loads_sample_rate > 0.0 && o.loads_sample_rate != o.sample_rate)
    j["options"]["loads_sample_rate"] = o.loads_sample_rate;
  if (o.loads_evaluation_rate > 0.0) j["options"]["loads_evaluation_rate"] = o.loads_evaluation_rate;

  j["coordinate_names"] = r.coordinate_names;
  json fin;
  for (std::size_t k = 0; k < r.coordinate_names.size(); ++k) {
    const auto& n = r.coordinate_names[k];
    if (k < r.final_coordinates.size()) fin["coordinates_si"][n] = r.final_coordinates[k];
    if (k < r.final_rates.size()) fin["rates_si"][n] = r.final_rates[k];
  }
  fin["time"] = r.time.empty() ? 0.0 : r.time.back();
  j["final_state"] = fin;

  json peaks = json::array();
  for (const auto& c : r.channels) {
    const auto col = channel_column(c);
    // The largest |value| and the largest excursion from the first sample (the transient about the start,
    // e.g. the trimmed state: Figures 52-56 plot the response, not the steady deflection under it).
    double peak = 0.0, at = 0.0, change = 0.0, change_at = 0.0;
    const std::vector<double>& time = c.load && !r.load_time.empty() ? r.load_time : r.time;
    const double start = c.values.empty() ? 0.0 : c.values.front();
    for (std::size_t i = 0; i < c.values.size() && i < time.size(); ++i) {
      if (!std::isfinite(c.values[i])) continue;
      if (std::abs(c.values[i]) > peak) {
        peak = std::abs(c.values[i]);
        at = time[i];
      }
      if (std::abs(c.values[i] - start) > change) {
        change = std::abs(c.values[i] - start);
        change_at = time[i];
      }
    }
    peaks.push_back({{"name", c.name},
                     {"unit", column_unit(col, u)},
                     {"peak_abs", in_column_units(col, peak, u)},
                     {"time_of_peak", at},
                     {"peak_change", in_column_units(col, change, u)},
                     {"time_of_peak_change", change_at},
                     {"final", c.values.empty() ? 0.0 : in_column_units(col, c.values.back(), u)}});
  }
  j["channels"] = peaks;
  j["samples"] = r.time.size();
  if (!r.load_time.empty()) j["load_samples"] = r.load_time.size();
  const auto& s = r.statistics;
  j["integrator"] = {{"steps", s.steps},
                     {"rhs_evaluations", s.rhs_evaluations},
                     {"jacobian_evaluations", s.jacobian_evaluations},
                     {"error_test_failures", s.error_test_failures},
                     {"nonlinear_failures", s.nonlinear_failures},
                     {"last_step", s.last_step}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

namespace {
double channel_value(const featherstop::ChannelHarmonics& c, double si, const UnitSystem& u) {
  Channel ch;
  ch.name = c.name;
  ch.dimension = c.dimension;
  ch.angle = c.angle;
  return in_column_units(channel_column(ch), si, u);
}
std::string channel_unit(const featherstop::ChannelHarmonics& c, const UnitSystem& u) {
  Channel ch;
  ch.name = c.name;
  ch.dimension = c.dimension;
  ch.angle = c.angle;
  return column_unit(channel_column(ch), u);
}
}  // namespace

CsvTable harmonics_table(const featherstop::HarmonicAnalysis& h, const UnitSystem& u) {
  std::vector<CsvColumn> cols{CsvColumn::text("channel"), CsvColumn::text("unit"), CsvColumn::plain("mean")};
  for (int n : h.orders) {
    cols.push_back(CsvColumn::plain("amplitude_" + std::to_string(n) + "P"));
    cols.push_back(CsvColumn::fixed("phase_" + std::to_string(n) + "P", "deg", 1.0));
  }
  CsvTable t(cols);
  for (const auto& c : h.channels) {
    std::vector<CsvTable::Cell> row{c.name, channel_unit(c, u), channel_value(c, c.mean, u)};
    for (std::size_t k = 0; k < h.orders.size(); ++k) {
      row.emplace_back(channel_value(c, c.amplitude[k], u));
      row.emplace_back(c.phase[k] / kDegToRad);
    }
    t.add_row(row);
  }
  return t;
}

nlohmann::json harmonics_summary(const featherstop::HarmonicAnalysis& h, const UnitSystem& u) {
  nlohmann::json j{{"done", h.done}, {"note", h.note}};
  if (!h.done) return j;
  j["file"] = "harmonics.csv";
  j["start"] = h.start;
  j["end"] = h.end;
  j["revolutions"] = h.revolutions;
  j["mean_rotor_speed_rpm"] = h.mean_rotor_speed / kRpmToRadPerSec;
  j["orders_per_rev"] = h.orders;
  nlohmann::json ch = nlohmann::json::array();
  for (const auto& c : h.channels) {
    if (c.name.rfind("hub_", 0) != 0 && c.name.rfind("blade1_", 0) != 0) continue;
    nlohmann::json a = nlohmann::json::object();
    for (std::size_t k = 0; k < h.orders.size(); ++k) a[std::to_string(h.orders[k]) + "P"] = channel_value(c, c.amplitude[k], u);
    ch.push_back({{"name", c.name}, {"unit", channel_unit(c, u)}, {"amplitude", a}});
  }
  j["channels"] = ch;
  return j;
}

void write_featherstop(const FeatherStopModel& model, const RunOptions& options, const FeatherStopResult& result,
                       const std::filesystem::path& out_dir, const UnitSystem& units, const nlohmann::json& extra,
                       const featherstop::HarmonicAnalysis* harmonics) {
  begin_output(out_dir);
  time_history_table(result).write(out_dir / "time_history.csv", units);
  if (!result.load_time.empty()) loads_history_table(result).write(out_dir / "loads_history.csv", units);
  auto summary = featherstop_summary(model, options, result, units, extra);
  if (harmonics != nullptr) {
    if (harmonics->done) harmonics_table(*harmonics, units).write(out_dir / "harmonics.csv", units);
    summary["harmonics"] = harmonics_summary(*harmonics, units);
  }
  write_json(out_dir / "summary.json", summary);
}

}  // namespace ff::io
