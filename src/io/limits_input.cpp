// Reading feathering-limits cases (schema: docs/CASE_FILES.md, Feathering limits).
#include "io/limits_input.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "io/case_root.hpp"
#include "io/featherstop_input.hpp"

namespace ff::io {

using limits::AllowableSchedule;
using limits::FeatheringLimitsCase;
using limits::FeatheringLimitsRequest;

namespace {

// {rpm_percent: [..], values: [..]} (linear in rpm), or {values: one number} (the same at every rpm).
AllowableSchedule read_allowable_schedule(CaseNode& n) {
  AllowableSchedule s;
  s.values = n.numbers("values", dim::moment, Check::positive());
  if (n.has("rpm_percent")) {
    s.rpm_percent = n.numbers("rpm_percent", dim::none, Check::non_negative());
    if (s.rpm_percent.size() != s.values.size())
      n.problem("values", fmt::format("{} values (one per rpm_percent)", s.rpm_percent.size()), fmt::format("{}", s.values.size()));
    else if (std::adjacent_find(s.rpm_percent.begin(), s.rpm_percent.end(), std::greater_equal<>()) != s.rpm_percent.end())
      n.problem("rpm_percent", "strictly increasing percentages", "a list out of order");
  } else if (s.values.size() > 1) {
    n.problem("rpm_percent", fmt::format("{} percentages of the hover rpm (one per value)", s.values.size()), "nothing");
  }
  return s;
}

// The feather-stop wing's root chord from the airframe its modes are computed from (0: none).
double limits_wing_root_chord(const featherstop::FeatherStopCase& f) {
  if (f.inputs.computed_wing_modes && !f.inputs.computed_wing_modes->airframe.wing.sections.empty())
    return f.inputs.computed_wing_modes->airframe.wing.sections.front().chord;
  if (f.inputs.interference_from_wing && !f.inputs.interference_from_wing->airframe.wing.sections.empty())
    return f.inputs.interference_from_wing->airframe.wing.sections.front().chord;
  return 0.0;
}

void read_limits_section(CaseNode& l, FeatheringLimitsCase& c) {
  FeatheringLimitsRequest& q = c.request;
  const auto& fs = c.featherstop;
  q.hover_rotor_speed = l.number("hover_rpm", dim::none, Check::positive()) * kRpmToRadPerSec;
  if (l.has("rpm_percent") == l.has("rotor_speed_rpm")) {
    l.mark_used("rpm_percent");
    l.mark_used("rotor_speed_rpm");
    l.problem("rpm_percent", "exactly one of rpm_percent (of hover_rpm) or rotor_speed_rpm",
              l.has("rpm_percent") ? "both" : "neither");
  } else if (l.has("rpm_percent")) {
    for (double p : l.numbers("rpm_percent", dim::none, Check::in_range(0, 200))) q.rotor_speeds.push_back(p / 100.0 * q.hover_rotor_speed);
  } else {
    for (double r : l.numbers("rotor_speed_rpm", dim::none, Check::in_range(0, 1e5))) q.rotor_speeds.push_back(r * kRpmToRadPerSec);
  }
  if (std::adjacent_find(q.rotor_speeds.begin(), q.rotor_speeds.end(), std::greater_equal<>()) != q.rotor_speeds.end())
    l.problem(l.has("rpm_percent") ? "rpm_percent" : "rotor_speed_rpm", "strictly increasing rotor speeds", "a list out of order");
  const double u_case = fs.inputs.given.flight.airspeed;
  if (l.has("airspeed") && l.has("airspeed_kt")) l.problem("airspeed", "one of airspeed or airspeed_kt", "both");
  if (l.has("airspeed_kt")) q.airspeed = l.number("airspeed_kt", dim::none, Check::positive()) * kMetresPerKnot;
  else q.airspeed = l.number_or("airspeed", dim::velocity, u_case, Check::positive());
  if (!(q.airspeed > 0.0)) l.problem("airspeed", "an airspeed > 0 (here or in the feather-stop case's flight)", "none");
  const double r_tip = fs.inputs.given.rotor.radius > 0.0 ? fs.inputs.given.rotor.radius : 0.0;
  q.load_station_radius = l.number("load_station_radius", dim::length, Check::non_negative());
  if (r_tip > 0.0 && !(q.load_station_radius < r_tip))
    l.problem("load_station_radius", fmt::format("< the rotor radius {:g}", l.units().from_si(r_tip, dim::length)),
              fmt::format("{:g}", l.units().from_si(q.load_station_radius, dim::length)));
  // the gust: the keys of `gust:` (folding), a 1-cosine vertical gust of gust_chords wing chords
  q.gust_amplitude = l.number("amplitude", dim::velocity, Check::positive());
  const double chords = l.number_or("gust_chords", dim::none, 25.0, Check::positive());
  const double chord = l.number_or("wing_chord", dim::length, limits_wing_root_chord(fs), Check::positive());
  if (!(chord > 0.0)) l.problem("wing_chord", "a wing chord > 0 (the feather-stop case computes no airframe wing)", "nothing");
  q.gust_length = chords * chord;
  q.linearity_ratio = l.number_or("linearity_ratio", dim::none, 0.5, Check::in_range(0, 0.99));
  q.settle_time = l.number_or("settle_time", dim::time, 0.5, Check::non_negative());
  q.ring_time = l.number_or("ring_time", dim::time, 1.0, Check::non_negative());
  q.maneuver = l.flag_or("maneuver", true);
  q.push_over = l.flag_or("push_over", false);
  q.sharp_edged = l.flag_or("sharp_edged", false);
  if (q.push_over && !q.maneuver) l.problem("push_over", "maneuver: true (the push-over uses the maneuver trim)", "maneuver: false");
  q.load_factor = l.number_or("load_factor", dim::none, 2.0, Check::in_range(1.01, 10));
  if (auto ac = l.optional_child("aircraft")) q.weight = ac->number("weight", dim::force, Check::positive());
  if (q.maneuver && !(q.weight > 0.0)) l.problem("aircraft", "aircraft: {weight: ..} (the maneuver trim needs it)", "nothing");
  q.limit_iterations = l.integer_or("limit_iterations", 6, 0, 50);
  q.check_limits = l.flag_or("check_limits", false);
  {
    CaseNode a = l.child("allowable");
    q.gust_allowable = read_allowable_schedule(a);
  }
  if (auto m = l.optional_child("maneuver_allowable")) q.maneuver_allowable = read_allowable_schedule(*m);
  else q.maneuver_allowable = q.gust_allowable;
  // the increments are differences of runs: tolerances tighter than a feathering run's may be wanted
  auto& ro = c.featherstop.options;
  ro.relative_tolerance = l.number_or("relative_tolerance", dim::none, ro.relative_tolerance, Check::in_range(1e-14, 0.1));
  ro.absolute_tolerance = l.number_or("absolute_tolerance", dim::none, ro.absolute_tolerance, Check::positive());
  if (auto t = l.optional_child("trim")) {
    q.trim.tolerance = t->number_or("tolerance", dim::none, 1e-10, Check::positive());
    q.trim.max_iterations = t->integer_or("max_iterations", 40, 1, 1000);
  }
}

FeatheringLimitsCase read_limits_document(const OpenCase& oc, const std::filesystem::path& dir) {
  FeatheringLimitsCase c;
  {
    CaseNode root = oc.root();
    CaseNode l = root.child("limits");
    std::optional<OpenCase> ref;
    std::error_code no_file;  // the non-throwing overload: a name the system cannot look up is no file
    if (auto fc = l.optional_text("featherstop_case"); fc && !std::filesystem::is_regular_file(dir / *fc, no_file)) {
      l.problem("featherstop_case", "a readable case file (relative to this file's folder)", "'" + *fc + "': no such file");
    } else if (fc) {
      ref.emplace(open_case(dir / *fc));
      CaseNode rr = ref->root();
      c.featherstop = read_featherstop(rr, ref->directory);
    }
    if (std::abs(c.featherstop.load_factor - 1.0) > 1e-9) {  // the limits hold their own flight (the maneuver trim is theirs)
      InputIssue i = c.featherstop.load_factor_at;
      i.expected = "1 (the limits trim their own load factor, limits.load_factor)";
      i.found = fmt::format("{:g}", c.featherstop.load_factor);
      (ref ? ref->diagnostics() : oc.diagnostics()).add(i);
    }
    // rigid-body modes: the free aircraft (plunge, with or without pitch: plunge relief, the load factor its
    // acceleration); pitch alone would hold the aircraft vertically but let it pitch, which no flight does
    auto no_rigid_body = [&] {
      if (const auto& w = c.featherstop.inputs.computed_wing_modes; w && w->options.rigid_pitch && !w->options.rigid_plunge) {
        InputIssue i = w->rigid_body_at;
        i.expected = "[plunge] or [plunge, pitch] (the free aircraft), or no rigid-body modes (the aircraft held)";
        i.found = "[pitch] (free to pitch but held vertically)";
        (ref ? ref->diagnostics() : oc.diagnostics()).add(i);
      }
    };
    if (ref) no_rigid_body();
    if (ref) ref->diagnostics().throw_if_any();  // the referenced file's own problems, with its name
    else if (!l.has("featherstop_case")) c.featherstop = read_featherstop(root, dir);
    if (!ref) no_rigid_body();
    read_limits_section(l, c);
    accept_other_sections(root);
  }
  oc.diagnostics().throw_if_any();
  return c;
}

}  // namespace

FeatheringLimitsCase load_limits_case(const std::string& path) {
  const auto oc = open_case(path);
  return read_limits_document(oc, oc.directory);
}

FeatheringLimitsCase parse_limits_case(const std::string& text, const std::string& name, const std::string& directory) {
  return read_limits_document(open_case_text(text, name), directory);
}

}  // namespace ff::io
