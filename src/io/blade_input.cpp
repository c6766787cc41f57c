// Reading rotor, blade-property and modal-request sections of case files.
#include "io/blade_input.hpp"
#include "io/case_root.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "aero/airfoil_set.hpp"
#include "model/spanwise_table.hpp"

namespace ff::io {
namespace {

using structure::BladeSection;

rotor::RotorType parse_type(const std::string& s) {
  if (s == "articulated") return rotor::RotorType::articulated;
  if (s == "offset_hinge") return rotor::RotorType::offset_hinge;
  if (s == "hingeless") return rotor::RotorType::hingeless;
  if (s == "folding") return rotor::RotorType::folding;
  return rotor::RotorType::gimballed;
}

void read_blade_table(CaseNode& blade, rotor::RotorModel& model, double radius) {
  const auto interp = blade.choice_or("interpolation", {"step", "linear"}, "linear");
  const auto stations = blade.choice_or("stations", {"fraction", "length"}, "fraction");
  const bool fraction = stations == "fraction";
  const Check pos = Check::positive();
  const Check nonneg = Check::non_negative();
  const std::vector<ColumnSpec> specs{
      {"r", fraction ? dim::none : dim::length, true, nonneg, false},
      {"mass_per_length", dim::mass_per_length, false, pos, false},
      {"weight_per_length", dim::force_per_length, false, pos, false},
      {"ei_flap", dim::bending_stiffness, true, pos, false, model::kStiffnessMinFraction},
      {"ei_lag", dim::bending_stiffness, true, pos, false, model::kStiffnessMinFraction},
      {"gj", dim::bending_stiffness, true, pos, false, model::kStiffnessMinFraction},
      {"torsional_inertia", dim::inertia_per_length, false, nonneg, false},
      {"torsional_gyration_radius", dim::length, false, nonneg, false},
      {"cg_offset", dim::length, false, Check::any(), false},
      {"twist_deg", dim::none, false, Check::in_range(-90, 90), true},
      {"chord", dim::length, false, nonneg, false},
      {"elastic_axis", dim::none, false, Check::in_range(0, 1), false},  // folding aerodynamics only
  };
  const CaseTable t = blade.table("sections", specs);
  const int line = blade.line_of("sections");
  auto& ctx = blade.context();
  const std::string path = blade.path() + ".sections";
  if (t.has("mass_per_length") == t.has("weight_per_length"))
    ctx.diagnostics.add({ctx.file, line, path + ".columns", "exactly one of the columns mass_per_length, weight_per_length",
                         t.has("mass_per_length") ? "both" : "neither"});
  if (t.has("torsional_inertia") == t.has("torsional_gyration_radius"))
    ctx.diagnostics.add({ctx.file, line, path + ".columns",
                         "exactly one of the columns torsional_inertia, torsional_gyration_radius",
                         t.has("torsional_inertia") ? "both" : "neither"});
  if (!t.has("r") || t.rows() == 0) return;
  // a column missing (or misspelled: reported by the table reader) leaves nothing to build the blade from
  bool complete = true;
  for (const char* name : {"ei_flap", "ei_lag", "gj"})
    if (!t.has(name)) {
      ctx.diagnostics.add({ctx.file, line, path + ".columns", fmt::format("a column {}", name), "none"});
      complete = false;
    }
  if (!complete || t.has("torsional_inertia") == t.has("torsional_gyration_radius")) return;
  const double g_si = kStandardGravity;
  auto& tab = model.blade.table;
  tab.interpolation = interp == "step" ? structure::SpanwiseInterpolation::step
                                       : structure::SpanwiseInterpolation::linear;
  tab.tip_radius = radius;
  const auto col = [&](const std::string& name, std::size_t i, double dflt) {
    return t.has(name) ? t.at(name)[i] : dflt;
  };
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double r = fraction ? t.at("r")[i] * radius : t.at("r")[i];
    if (i > 0 && !(r > tab.radius.back()))
      ctx.diagnostics.add({ctx.file, t.row_lines[i], fmt::format("{}.rows[{}][r]", path, i),
                           "radial stations strictly increasing", fmt::format("r = {} after {}",
                                                                               t.at("r")[i], t.at("r")[i - 1])});
    if (r > radius * (1 + 1e-12))
      ctx.diagnostics.add({ctx.file, t.row_lines[i], fmt::format("{}.rows[{}][r]", path, i),
                           "a station inside the blade (r <= rotor.radius)", fmt::format("r = {}", t.at("r")[i])});
    BladeSection s;
    s.mass_per_length = t.has("mass_per_length") ? t.at("mass_per_length")[i] : col("weight_per_length", i, 0) / g_si;
    s.ei_flap = t.at("ei_flap")[i];
    s.ei_lag = t.at("ei_lag")[i];
    s.gj = t.at("gj")[i];
    if (t.has("torsional_inertia")) {
      s.torsional_inertia = t.at("torsional_inertia")[i];
    } else {
      const double k = col("torsional_gyration_radius", i, 0);
      s.torsional_inertia = s.mass_per_length * k * k;
    }
    s.cg_offset = col("cg_offset", i, 0);
    s.twist = col("twist_deg", i, 0);
    s.chord = col("chord", i, 0);
    tab.radius.push_back(r);
    tab.sections.push_back(s);
  }
}

}  // namespace

rotor::RotorModel read_rotor(CaseNode& r) {
  rotor::RotorModel m;
  m.title = r.optional_text("title").value_or("");
  m.type = parse_type(r.choice("type", rotor::rotor_type_names()));
  m.blade_count = r.integer("blade_count", 2, 12);
  const double radius = r.number("radius", dim::length, Check::positive());
  m.blade.root.radius = r.number_or("root_radius", dim::length, 0.0, Check::non_negative());
  m.precone = r.angle_deg_or("precone_deg", 0.0, Check::in_range(-15, 15));
  const bool gimballed = m.type == rotor::RotorType::gimballed;
  const bool hinged = m.type == rotor::RotorType::articulated || m.type == rotor::RotorType::offset_hinge;
  if (r.has("hub_restraint") && !gimballed)
    r.problem("hub_restraint", "hub_restraint only with type: gimballed", "type " + rotor::to_string(m.type));
  m.hub_restraint = r.number_or("hub_restraint", dim::moment, 0.0, Check::non_negative());
  for (const char* k : {"flap_hinge_spring", "lag_hinge_spring"})
    if (r.has(k) && !hinged)
      r.problem(k, std::string(k) + " only with type: articulated or offset_hinge", "type " + rotor::to_string(m.type));
  m.flap_hinge_spring = r.number_or("flap_hinge_spring", dim::moment, 0.0, Check::non_negative());
  m.lag_hinge_spring = r.number_or("lag_hinge_spring", dim::moment, 0.0, Check::non_negative());
  m.delta3 = r.angle_deg_or("delta3_deg", 0.0, Check::in_range(-75, 75));
  // rotor summary only: Lock number's lift slope, disc loading's weight and rotor count
  m.lift_curve_slope = r.number_or("lift_curve_slope", dim::none, 5.7, Check::positive());
  m.design_gross_weight = r.number_or("design_gross_weight", dim::force, 0.0, Check::positive());
  m.rotor_count = r.integer_or("rotor_count", 2, 1, 16);
  m.blade.root.pitch_spring = r.number_or("pitch_control_stiffness", dim::moment,
                                          std::numeric_limits<double>::infinity(), Check::positive());
  // feather-stop hardware (docs/CASE_FILES.md, Aircraft files): blade aerodynamic centre, airfoil, gimbal stops
  if (r.has("ac_offset")) m.ac_offset = r.number("ac_offset", dim::length);
  if (r.has("airfoil")) m.airfoil = r.choice("airfoil", aero::bundled_airfoil_names());
  if (auto s = r.optional_child("flapping_stops")) {
    if (!gimballed) r.problem("flapping_stops", "flapping_stops only with type: gimballed", "type " + rotor::to_string(m.type));
    rotor::FlappingStops st;
    st.lower = s->angle_deg("lower_deg", Check::in_range(-90, 90));
    st.upper = s->angle_deg("upper_deg", Check::in_range(-90, 90));
    st.stiffness = s->number("stiffness", dim::moment, Check::positive());
    if (!(st.upper > st.lower)) s->problem("upper_deg", "upper_deg > lower_deg", "upper_deg <= lower_deg");
    m.flapping_stops = st;
  }
  if (hinged && !(m.blade.root.radius > 0) && m.type == rotor::RotorType::offset_hinge)
    r.problem("root_radius", "a flap hinge offset > 0 for type: offset_hinge", "0");
  if (m.blade.root.radius >= radius && radius > 0)
    r.problem("root_radius", "root_radius < radius", fmt::format("{} >= {}", r.units().from_si(m.blade.root.radius, dim::length),
                                                                r.units().from_si(radius, dim::length)));
  CaseNode blade = r.child("blade");
  read_blade_table(blade, m, radius);
  if (!m.blade.table.radius.empty() && m.blade.table.radius.front() > m.blade.root.radius + 1e-9 * radius)
    blade.problem("sections", "a first station at or inboard of rotor.root_radius (properties are needed from the root)",
                  fmt::format("first station at r = {} {}", r.units().from_si(m.blade.table.radius.front(), dim::length),
                              r.units().label(dim::length)));
  return m;
}

BladeModesRequest read_blade_modes_request(CaseNode& n) {
  BladeModesRequest q;
  const auto s = n.choice_or("solver", {"myklestad", "finite_element", "both"}, "myklestad");
  q.solver = s == "both" ? BladeSolverChoice::both
             : s == "finite_element" ? BladeSolverChoice::finite_element
                                     : BladeSolverChoice::myklestad;
  q.options.mode_count = n.integer_or("mode_count", 6, 1, 40);
  q.options.segments = n.integer_or("segments", 60, 4, 2000);
  q.rotor_speeds = n.has("rotor_speed_rpm") ? n.numbers("rotor_speed_rpm", dim::none, Check::non_negative())
                                            : std::vector<double>{0.0};
  for (auto& w : q.rotor_speeds) w *= kRpmToRadPerSec;
  q.collectives = n.has("collective_deg") ? n.numbers("collective_deg", dim::none, Check::in_range(-90, 90), true)
                                          : std::vector<double>{0.0};
  if (n.has("mode_sets")) {
    q.mode_sets.clear();
    for (const auto& nm : n.choice_list("mode_sets", {"collective", "cyclic"}))
      q.mode_sets.push_back(nm == "collective" ? rotor::ModeSet::collective : rotor::ModeSet::cyclic);
  } else {
    n.mark_used("mode_sets");
    q.mode_sets = {rotor::ModeSet::collective, rotor::ModeSet::cyclic};
  }
  return q;
}

FanRequest read_fan_request(CaseNode& n) {
  FanRequest f;
  f.rotor_speeds = n.numbers("rotor_speed_rpm", dim::none, Check::non_negative());
  for (auto& w : f.rotor_speeds) w *= kRpmToRadPerSec;
  f.collectives = n.has("collective_deg") ? n.numbers("collective_deg", dim::none, Check::in_range(-90, 90), true)
                                          : std::vector<double>{0.0};
  f.per_rev_lines = n.integer_or("per_rev_lines", 8, 0, 40);
  f.uncoupled_reference = n.flag_or("uncoupled_reference", true);
  if (f.rotor_speeds.size() < 2) n.problem("rotor_speed_rpm", "at least two rotor speeds for a fan diagram",
                                           fmt::format("{}", f.rotor_speeds.size()));
  return f;
}

BladeModesCase load_blade_modes_case(const std::string& path) {
  auto oc = open_case(path);
  BladeModesCase c;
  {
    CaseNode root = oc.root();
    CaseNode rn = root.child("rotor");
    c.rotor = read_rotor(rn);
    CaseNode mn = root.child("blade_modes");
    c.request = read_blade_modes_request(mn);
    accept_other_sections(root);
  }
  oc.diagnostics().throw_if_any();
  c.units = &oc.units();
  return c;
}

FanCase load_fan_case(const std::string& path) {
  auto oc = open_case(path);
  FanCase c;
  BladeModesRequest modes;
  {
    CaseNode root = oc.root();
    CaseNode rn = root.child("rotor");
    c.rotor = read_rotor(rn);
    if (auto mn = root.optional_child("blade_modes")) modes = read_blade_modes_request(*mn);
    CaseNode fn = root.child("fan");
    c.request = read_fan_request(fn);
    accept_other_sections(root);
  }
  oc.diagnostics().throw_if_any();
  c.request.options = modes.options;
  c.request.solver = modes.solver == BladeSolverChoice::both ? BladeSolverChoice::myklestad : modes.solver;
  c.units = &oc.units();
  return c;
}

}  // namespace ff::io
