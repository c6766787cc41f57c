// Result files of `study`: study.csv and study.json.
#include "io/study_output.hpp"

#include <fstream>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/output.hpp"

namespace ff::io {

namespace {

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_number_integer()) return fmt::format("{}", v.get<long long>());
  if (v.is_number()) return study::format_number(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string sweep_unit(const study::Sweep& s) { return !s.unit.empty() ? s.unit : s.mode == study::Mode::scale ? "x" : "-"; }

nlohmann::json parameter_json(const std::optional<study::Value>& p) {
  if (!p) return nullptr;
  if (p->number) return *p->number;
  return p->text;
}

}  // namespace

std::string study_csv(const study::Spec& spec, const std::vector<study::Case>& cases, const std::vector<study::Row>& rows) {
  std::string out = "case";
  for (const auto& s : spec.sweeps) out += "," + csv_field(fmt::format("{} [{}]", s.name, sweep_unit(s)));
  for (const auto& q : spec.collect) out += "," + csv_field(fmt::format("{} [{}]", q.name, q.unit.empty() ? "-" : q.unit));
  out += ",status,message\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    out += csv_field(cases[i].name);
    for (const auto& p : cases[i].parameters) out += "," + (p ? csv_field(p->text) : std::string());
    for (const auto& v : rows[i].values) out += "," + csv_field(cell(v));
    out += "," + csv_field(rows[i].status) + "," + csv_field(rows[i].message) + "\n";
  }
  return out;
}

nlohmann::json study_json(const study::Spec& spec, const std::vector<study::Case>& cases, const std::vector<study::Row>& rows) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& s : spec.sweeps)
    params.push_back({{"name", s.name}, {"key", s.key_path}, {"mode", s.mode == study::Mode::scale ? "scale" : "set"},
                      {"unit", sweep_unit(s)}});
  nlohmann::json quantities = nlohmann::json::array();
  for (const auto& q : spec.collect)
    quantities.push_back({{"name", q.name}, {"path", q.path}, {"unit", q.unit.empty() ? "-" : q.unit}});
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    nlohmann::json p = nlohmann::json::object();
    for (std::size_t s = 0; s < spec.sweeps.size(); ++s) p[spec.sweeps[s].name] = parameter_json(cases[i].parameters[s]);
    nlohmann::json v = nlohmann::json::object();
    for (std::size_t q = 0; q < spec.collect.size(); ++q) v[spec.collect[q].name] = rows[i].values[q];
    list.push_back({{"case", cases[i].name}, {"parameters", p}, {"values", v}, {"status", rows[i].status},
                    {"message", rows[i].message}});
  }
  return {{"study", spec.file}, {"baseline", spec.baseline}, {"command", spec.command},
          {"combine", spec.combine == study::Combine::zip ? "zip" : "product"},
          {"parameters", params}, {"quantities", quantities}, {"cases", list}};
}

void write_study(const study::Spec& spec, const std::vector<study::Case>& cases, const std::vector<study::Row>& rows,
                 const std::filesystem::path& out_dir) {
  const auto csv = study_csv(spec, cases, rows);
  {
    std::ofstream out(out_dir / "study.csv", std::ios::trunc);
    out << csv;
    if (!out) throw std::runtime_error("cannot write " + (out_dir / "study.csv").string());
  }
  write_json(out_dir / "study.json", study_json(spec, cases, rows));
}

}  // namespace ff::io
