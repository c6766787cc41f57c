// The resolved aircraft of a case file as YAML text, with the rotor summary as comments.
#include "io/case_show.hpp"

#include <algorithm>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/input.hpp"
#include "io/blade_input.hpp"
#include "io/case_root.hpp"
#include "io/rotor_summary_output.hpp"
#include "io/study_input.hpp"

namespace ff::io {

namespace {
// The rotor speeds the case's sections list (blade_modes, fan, stability), for the tip speeds [rad/s].
std::vector<double> listed_rotor_speeds(const YAML::Node& root) {
  std::vector<double> v;
  for (const char* s : {"blade_modes", "fan", "stability"}) {
    if (!root[s].IsDefined() || !root[s].IsMap()) continue;
    const YAML::Node n = root[s];
    if (!n["rotor_speed_rpm"].IsDefined() || !n["rotor_speed_rpm"].IsSequence()) continue;
    for (const auto& x : n["rotor_speed_rpm"]) {
      double rpm = 0.0;
      if (!YAML::convert<double>::decode(x, rpm)) continue;
      const double w = rpm * kRpmToRadPerSec;
      if (std::find(v.begin(), v.end(), w) == v.end()) v.push_back(w);
    }
  }
  return v;
}

// The case's `rotor:` (read and checked like every command reads it), for the rotor summary.
rotor::RotorModel read_case_rotor(const OpenCase& oc) {
  rotor::RotorModel rotor;
  {
    CaseNode root = oc.root();
    CaseNode rn = root.child("rotor");
    rotor = read_rotor(rn);
    accept_other_sections(root);
  }
  oc.diagnostics().throw_if_any();
  return rotor;
}

ResolvedAircraft prefixed(std::string prefix, ResolvedAircraft r) {
  r.text = std::move(prefix) + r.text;
  return r;
}
}  // namespace

ResolvedAircraft resolved_aircraft(const std::string& case_path) {
  // A study file (top-level `baseline:`, no units): its baseline's aircraft, read and checked as the study
  // command reads it; each case's overrides apply on top of it when the study runs.
  YAML::Node top;
  try {
    top = YAML::LoadFile(case_path);
  } catch (const YAML::Exception&) {
    // not YAML: open_case reports it with the file and line
  }
  if (top.IsMap() && top["baseline"].IsDefined() && !top["units"].IsDefined()) {
    const auto spec = load_study(case_path);
    return prefixed("# study " + case_path + ": the aircraft of its baseline; the study's overrides and each of its cases' " +
                        "are applied per case when it runs\n",
                    resolved_aircraft(spec.baseline));
  }
  return resolved_aircraft(open_case(case_path), case_path);
}

ResolvedAircraft resolved_aircraft(const OpenCase& oc, const std::string& case_path) {
  const CaseFile& f = oc.file;  // parsed once: the emitted sections, then the rotor summary
  // A gust case that takes its structure from a folding case (`gust.folding_case`, no folding of its own): the
  // aircraft of that case, as the gust reader takes it.
  const YAML::Node& top = f.root;  // const: looking up a key adds none
  const auto fc = [&]() -> std::string {
    if (!f.aircraft_file.empty() || !top.IsMap() || top["folding"]) return "";
    const YAML::Node g = top["gust"];
    if (!g || !g.IsMap()) return "";
    const YAML::Node c = g["folding_case"];
    return c && c.IsScalar() ? c.Scalar() : "";
  }();
  if (!fc.empty()) {
    const auto folding_case = (oc.directory / fc).lexically_normal().string();
    std::error_code no_file;
    if (std::filesystem::is_regular_file(folding_case, no_file))
      return prefixed("# gust case " + case_path + ": the aircraft of its folding_case\n", resolved_aircraft(folding_case));
  }
  // A limits case that runs another file's feather-stop model (`limits.featherstop_case`, no featherstop of its
  // own): the aircraft of that case, as the limits reader takes it.
  const auto lc = [&]() -> std::string {
    if (!f.aircraft_file.empty() || !top.IsMap() || top["featherstop"]) return "";
    const YAML::Node l = top["limits"];
    if (!l || !l.IsMap()) return "";
    const YAML::Node c = l["featherstop_case"];
    return c && c.IsScalar() ? c.Scalar() : "";
  }();
  if (!lc.empty()) {
    const auto featherstop_case = (oc.directory / lc).lexically_normal().string();
    std::error_code no_file;
    if (std::filesystem::is_regular_file(featherstop_case, no_file))
      return prefixed("# limits case " + case_path + ": the aircraft of its featherstop_case\n",
                      resolved_aircraft(featherstop_case));
  }
  std::vector<std::string> sections = f.aircraft_sections;
  if (sections.empty())
    for (const char* s : {"rotor", "airfoils", "airframe", "folding", "drive"})
      if (f.root[s].IsDefined()) sections.emplace_back(s);
  YAML::Emitter out;
  out.SetIndent(2);
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  out << YAML::Key << "units" << YAML::Value << f.context->units->name;
  for (const auto& s : sections) out << YAML::Key << s << YAML::Value << f.root[s];
  out << YAML::EndMap;
  std::string text;
  text += "# resolved aircraft of " + case_path;
  if (!f.aircraft_file.empty()) text += " (aircraft file " + f.aircraft_file + ", overrides applied)";
  text += "\n";
  text += out.c_str();
  text += "\n";
  ResolvedAircraft r;
  r.text = std::move(text);
  r.units = oc.units();
  if (f.root["rotor"].IsDefined()) {
    r.rotor = read_case_rotor(oc);
    r.rotor_speeds = listed_rotor_speeds(f.root);
  }
  return r;
}

std::string shown_text(const ResolvedAircraft& r, const std::optional<rotor::RotorSummary>& summary) {
  return summary ? r.text + rotor_summary_comment(*summary, r.units) : r.text;
}

}  // namespace ff::io
