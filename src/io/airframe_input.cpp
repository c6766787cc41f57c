// Airframe case-file reading (schema in docs/THEORY.md (Airframe)) and airframe mode result files.
#include "io/airframe_input.hpp"
#include "io/case_root.hpp"

#include <cmath>

#include <fmt/format.h>

#include "model/spanwise_table.hpp"
#include <nlohmann/json.hpp>

#include "core/output.hpp"

namespace ff::io {

using namespace ff::airframe;

namespace {

// `weight` (a force, divided by standard gravity) or `mass`, exactly one of them.
double weight_or_mass(CaseNode& n, const std::string& stem, bool required, Check check = Check::positive()) {
  const std::string wk = stem.empty() ? "weight" : stem + "_weight";
  const std::string mk = stem.empty() ? "mass" : stem + "_mass";
  const bool hw = n.has(wk), hm = n.has(mk);
  if (hw && hm) {
    n.mark_used(wk);
    n.mark_used(mk);
    n.problem(mk, "either '" + wk + "' or '" + mk + "', not both", "both given");
    return 0.0;
  }
  if (hw) return n.number(wk, dim::force, check) / kStandardGravity;
  if (hm) return n.number(mk, dim::mass, check);
  n.mark_used(wk);
  n.mark_used(mk);
  if (required) n.problem(mk, "'" + wk + "' (a weight) or '" + mk + "' (a mass)", "nothing (required key missing)");
  return 0.0;
}

// A rotational spring: a number >= 0 [moment per rad] or the word `rigid`.
double spring_or_rigid(CaseNode& n, const std::string& key) {
  if (!n.has(key)) {
    n.mark_used(key);
    n.problem(key, "a spring rate (" + n.units().label(dim::moment) + " per rad, >= 0) or 'rigid'",
              "nothing (required key missing)");
    return kRigid;
  }
  const auto t = n.optional_text(key);
  if (t && *t == "rigid") return kRigid;
  return n.number(key, dim::moment, Check::non_negative());
}

// fuselage.elastic: the beam fuselage (docs/CASE_FILES.md, Airframe).
ElasticFuselage read_elastic_fuselage(CaseNode& e) {
  ElasticFuselage ef;
  const double len_f = e.units().to_si_factor(dim::length);
  const auto t = e.table("sections", {{"station", dim::length, true, Check::any()},
                                      {"ei_vertical", dim::bending_stiffness, true, Check::positive(), false, model::kStiffnessMinFraction},
                                      {"ei_lateral", dim::bending_stiffness, true, Check::positive(), false, model::kStiffnessMinFraction},
                                      {"gj", dim::bending_stiffness, false, Check::positive(), false, model::kStiffnessMinFraction},
                                      {"weight_per_length", dim::force_per_length, false, Check::positive()},
                                      {"mass_per_length", dim::mass_per_length, false, Check::positive()},
                                      {"roll_inertia", dim::inertia_per_length, false, Check::non_negative()}});
  const bool hw = t.has("weight_per_length"), hm = t.has("mass_per_length");
  if (hw == hm)
    e.problem("sections", "exactly one of the columns 'weight_per_length' or 'mass_per_length'", hw ? "both" : "neither");
  const std::size_t n = t.rows();
  bool ok = t.has("station") && t.at("station").size() == n;
  for (const auto& [k, v] : t.columns) ok = ok && v.size() == n;
  if (ok && hw != hm) {
    const auto& st = t.at("station");
    if (n < 2) e.problem("sections", "at least two stations (nose and tail)", fmt::format("{} row(s)", n));
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && !(st[i] > st[i - 1]))
        e.problem("sections", "stations strictly increasing (nose to tail)",
                  fmt::format("row {} (line {}) not beyond the row before", i, t.row_lines[i]));
      FuselageSection s;
      s.ei_vertical = t.at("ei_vertical")[i];
      s.ei_lateral = t.at("ei_lateral")[i];
      s.gj = t.has("gj") ? t.at("gj")[i] : 0.0;
      s.mass_per_length = hw ? t.at("weight_per_length")[i] / kStandardGravity : t.at("mass_per_length")[i];
      s.roll_inertia = t.has("roll_inertia") ? t.at("roll_inertia")[i] : 0.0;
      ef.stations.push_back(st[i]);
      ef.sections.push_back(s);
    }
  }
  const bool have = ef.stations.size() >= 2;
  auto station = [&](CaseNode& node, const std::string& key) {
    const double v = node.number(key, dim::length);
    if (have && !(v >= ef.stations.front() && v <= ef.stations.back()))
      node.problem(key, fmt::format("a station within the fuselage stations [{}, {}]", ef.stations.front() / len_f,
                                    ef.stations.back() / len_f),
                   fmt::format("{}", v / len_f));
    return v;
  };
  ef.wing_station = station(e, "wing_station");
  ef.crew_station = station(e, "crew_station");
  ef.cg_station = station(e, "cg_station");
  if (e.has("empennage")) {
    CaseNode p = e.child("empennage");
    ef.empennage_station = station(p, "station");
    ef.empennage_mass = weight_or_mass(p, "", true);
    ef.empennage_roll_inertia = p.number_or("roll_inertia", dim::mass_moment_of_inertia, 0.0, Check::non_negative());
    ef.empennage_pitch_inertia = p.number_or("pitch_inertia", dim::mass_moment_of_inertia, 0.0, Check::non_negative());
    ef.empennage_yaw_inertia = p.number_or("yaw_inertia", dim::mass_moment_of_inertia, 0.0, Check::non_negative());
    if (auto ht = p.optional_child("horizontal_tail")) {  // the feather-stop's tail airload (whole aircraft)
      ef.tail_area = ht->number("area", dim::area, Check::positive());
      ef.tail_lift_slope = ht->number("lift_slope", dim::none, Check::positive());
      ef.tail_downwash_gradient = ht->number_or("downwash_gradient", dim::none, 0.0, Check::in_range(0.0, 0.99));
    }
  } else {
    e.mark_used("empennage");
    if (have) ef.empennage_station = ef.stations.back();
  }
  return ef;
}

}  // namespace

AirframeModel read_airframe(CaseNode& a) {
  AirframeModel m;
  m.name = a.optional_text("name").value_or("airframe");
  {
    CaseNode w = a.child("wing");
    m.wing_length = w.number("length", dim::length, Check::positive());
    m.sweep = w.angle_deg_or("sweep_deg", 0.0, Check::in_range(-60, 60));
    m.dihedral = w.angle_deg_or("dihedral_deg", 0.0, Check::in_range(-30, 30));
    const auto root = w.choice_or("root", {"cantilever", "free_free_symmetric", "free_free_antisymmetric"},
                                  "cantilever");
    m.root = root == "cantilever"            ? RootCondition::cantilever
             : root == "free_free_symmetric" ? RootCondition::free_free_symmetric
                                             : RootCondition::free_free_antisymmetric;
    const auto t = w.table("sections", {{"span", dim::length, true, Check::non_negative()},
                                        {"ei_beam", dim::bending_stiffness, true, Check::positive(), false, model::kStiffnessMinFraction},
                                        {"ei_chord", dim::bending_stiffness, true, Check::positive(), false, model::kStiffnessMinFraction},
                                        {"gj", dim::bending_stiffness, true, Check::positive(), false, model::kStiffnessMinFraction},
                                        {"ea", dim::force, false, Check::positive(), false, model::kStiffnessMinFraction},
                                        {"weight_per_length", dim::force_per_length, false, Check::positive()},
                                        {"mass_per_length", dim::mass_per_length, false, Check::positive()},
                                        {"cg_offset", dim::length, false, Check::any()},
                                        {"torsional_inertia", dim::inertia_per_length, false, Check::non_negative()},
                                        // aerodynamic columns of the same wing (folding strips, interference); not
                                        // used by the modes
                                        {"chord", dim::length, false, Check::non_negative()},
                                        {"elastic_axis", dim::none, false, Check::in_range(0, 1)},
                                        {"thickness_ratio", dim::none, false, Check::in_range(0, 0.99)}});
    const bool hw = t.has("weight_per_length"), hm = t.has("mass_per_length");
    if (hw == hm)
      w.problem("sections", "exactly one of the columns 'weight_per_length' or 'mass_per_length'",
                hw ? "both" : "neither");
    const std::size_t n = t.rows();
    bool tables_ok = t.has("span") && t.at("span").size() == n;
    for (const auto& [k, v] : t.columns) tables_ok = tables_ok && v.size() == n;
    if (tables_ok && n > 0 && hw != hm) {
      const auto& span = t.at("span");
      for (std::size_t i = 0; i < n; ++i) {
        if (i > 0 && !(span[i] > span[i - 1]))
          w.problem("sections", "span stations strictly increasing",
                    fmt::format("row {} (line {}) not beyond the row before", i, t.row_lines[i]));
        WingSection s;
        s.ei_beam = t.at("ei_beam")[i];
        s.ei_chord = t.at("ei_chord")[i];
        s.gj = t.at("gj")[i];
        s.ea = t.has("ea") ? t.at("ea")[i] : 0.0;
        s.mass_per_length = hw ? t.at("weight_per_length")[i] / kStandardGravity : t.at("mass_per_length")[i];
        s.cg_offset = t.has("cg_offset") ? t.at("cg_offset")[i] : 0.0;
        s.torsional_inertia = t.has("torsional_inertia") ? t.at("torsional_inertia")[i] : 0.0;
        s.chord = t.has("chord") ? t.at("chord")[i] : 0.0;
        s.elastic_axis = t.has("elastic_axis") ? t.at("elastic_axis")[i] : 0.0;
        s.thickness_ratio = t.has("thickness_ratio") ? t.at("thickness_ratio")[i] : 0.0;
        m.wing.span.push_back(span[i]);
        m.wing.sections.push_back(s);
      }
      if (span.front() > 0.0)
        w.problem("sections", "a first station at span 0 (the root)", fmt::format("span {}", span.front() /
                                                                                       a.units().to_si_factor(dim::length)));
      if (span.back() < m.wing_length * (1 - 1e-9))
        w.problem("sections", "stations reaching the wing length (the tip)",
                  fmt::format("last span {}", span.back() / a.units().to_si_factor(dim::length)));
    }
    if (w.has("lumped_masses")) {
      for (auto& lm : w.list("lumped_masses")) {
        WingLumpedMass x;
        x.name = lm.optional_text("name").value_or(lm.path());
        x.span = lm.number("span", dim::length, Check::non_negative());
        x.mass = weight_or_mass(lm, "", true);
        x.cg_offset = lm.number_or("cg_offset", dim::length, 0.0);
        x.torsional_inertia = lm.number_or("torsional_inertia", dim::mass_moment_of_inertia, 0.0, Check::non_negative());
        if (x.span > m.wing_length * (1 + 1e-9))
          lm.problem("span", "a station within the wing length", fmt::format("{}", x.span / a.units().to_si_factor(dim::length)));
        m.lumped_masses.push_back(x);
      }
    } else {
      w.mark_used("lumped_masses");
    }
    if (w.has("strip_stations")) m.strip_span = w.numbers("strip_stations", dim::length, Check::non_negative());
    else w.mark_used("strip_stations");
    if (w.has("strip_ac_offset")) m.strip_ac_offset = w.number("strip_ac_offset", dim::length);
    // the feather-stop wing strips' aerodynamics (eqs. 96-107), typed with the wing
    if (w.has("strip_lift_slope")) m.strip_lift_slope = w.number("strip_lift_slope", dim::none, Check::positive());
    if (w.has("strip_drag")) {
      const auto d = w.numbers("strip_drag", dim::none);
      if (d.size() != 3) w.problem("strip_drag", "3 values [b1, b2, b3] (c_d = b1 + b2 alpha + b3 alpha^2)",
                                   fmt::format("{} values", d.size()));
      else m.strip_drag = std::array<double, 3>{d[0], d[1], d[2]};
    }
  }
  if (m.root != RootCondition::cantilever) {
    CaseNode f = a.child("fuselage");
    if (f.has("elastic")) {
      for (const char* k : {"weight", "mass", "roll_inertia", "pitch_inertia", "yaw_inertia", "cg_x", "cg_z"})
        if (f.has(k)) {
          f.mark_used(k);
          f.problem(k, "no rigid-fuselage key beside 'elastic' (the beam and the empennage carry the mass)",
                    "both given");
        }
      CaseNode e = f.child("elastic");
      m.elastic_fuselage = read_elastic_fuselage(e);
    } else {
      f.mark_used("elastic");
      m.fuselage.mass = weight_or_mass(f, "", true);
      m.fuselage.roll_inertia = f.number("roll_inertia", dim::mass_moment_of_inertia, Check::non_negative());
      m.fuselage.pitch_inertia = f.number("pitch_inertia", dim::mass_moment_of_inertia, Check::non_negative());
      m.fuselage.yaw_inertia = f.number("yaw_inertia", dim::mass_moment_of_inertia, Check::non_negative());
      m.fuselage.cg_x = f.number_or("cg_x", dim::length, 0.0);
      m.fuselage.cg_z = f.number_or("cg_z", dim::length, 0.0);
    }
  } else if (a.has("fuselage")) {
    a.mark_used("fuselage");
    a.problem("fuselage", "no fuselage for a cantilevered wing (wing.root: cantilever)", "a fuselage section");
  } else {
    a.mark_used("fuselage");
  }
  {
    CaseNode p = a.child("pylon");
    m.pylon.mass = weight_or_mass(p, "", true);
    m.pylon.x_p = p.number_or("x_p", dim::length, 0.0);
    m.pylon.y_p = p.number_or("y_p", dim::length, 0.0);
    m.pylon.z_p = p.number_or("z_p", dim::length, 0.0);
    m.pylon.pitch_inertia = p.number("pitch_inertia", dim::mass_moment_of_inertia, Check::non_negative());
    m.pylon.yaw_inertia = p.number_or("yaw_inertia", dim::mass_moment_of_inertia, m.pylon.pitch_inertia,
                                      Check::non_negative());
    m.pylon.roll_inertia = p.number_or("roll_inertia", dim::mass_moment_of_inertia, 0.0, Check::non_negative());
    m.pylon.ca_x = p.number_or("ca_offset_x", dim::length, 0.0);
    m.pylon.ca_y = p.number_or("ca_offset_y", dim::length, 0.0);
    m.pylon.ca_z = p.number_or("ca_offset_z", dim::length, 0.0);
    m.pylon.incidence = p.angle_deg_or("incidence_deg", 0.0, Check::in_range(-30, 30));
    m.attachment.pitch_spring = spring_or_rigid(p, "pitch_spring");
    m.attachment.yaw_spring = spring_or_rigid(p, "yaw_spring");
  }
  {
    CaseNode h = a.child("hub");
    m.hub.mass = weight_or_mass(h, "", false, Check::non_negative());
    m.hub.mast_length = h.number("mast_length", dim::length, Check::non_negative());
  }
  if (a.has("rotor")) {
    CaseNode r = a.child("rotor");
    m.rotor.mass = weight_or_mass(r, "", true, Check::non_negative());
    m.rotor.diametral_inertia = r.number_or("diametral_inertia", dim::mass_moment_of_inertia, 0.0, Check::non_negative());
    m.rotor.gimbal = r.choice("gimbal", {"locked", "free"}) == "locked" ? Gimbal::locked : Gimbal::free;
  } else {
    a.mark_used("rotor");
  }
  return m;
}

model::DriveTrain read_drive(CaseNode& d) {
  model::DriveTrain m;
  m.shaft_inertia = d.number_or("shaft_inertia", dim::mass_moment_of_inertia, 0.0, Check::positive());
  m.max_engine_torque = d.number_or("max_engine_torque", dim::moment, 1e300, Check::positive());
  m.brake_torque = d.number_or("brake_torque", dim::moment, 0.0, Check::non_negative());
  return m;
}

AirframeOptions read_airframe_options(CaseNode& n) {
  AirframeOptions o;
  o.mode_count = n.integer_or("mode_count", o.mode_count, 1, 60);
  o.element_count = n.integer_or("element_count", o.element_count, 1, 200);
  o.fuselage_element_count = n.integer_or("fuselage_element_count", o.fuselage_element_count, 1, 200);
  o.mass_model = n.choice_or("mass_model", {"lumped", "consistent"}, "lumped") == "lumped"
                     ? structure::MassModel::lumped
                     : structure::MassModel::consistent;
  if (n.has("conversion_angles_deg"))
    o.conversion_angles = n.numbers("conversion_angles_deg", dim::none, Check::in_range(-10, 100), true);
  else
    n.mark_used("conversion_angles_deg");
  return o;
}

namespace {
AirframeCase read_airframe_case(CaseFile f) {
  AirframeCase c;
  c.units = f.context->units;
  {
    CaseNode root(f.root, "", f.context);
    root.mark_used("units");
    {
      CaseNode a = root.child("airframe");
      c.model = read_airframe(a);
    }
    if (auto mo = root.optional_child("airframe_modes")) c.options = read_airframe_options(*mo);
    accept_other_sections(root);
  }
  f.context->diagnostics.throw_if_any();
  return c;
}
}  // namespace

AirframeCase load_airframe_case(const std::string& path) { return read_airframe_case(open_case_file(path)); }
AirframeCase parse_airframe_case(const std::string& text, const std::string& name) {
  return read_airframe_case(parse_case_text(text, name));
}

}  // namespace ff::io
