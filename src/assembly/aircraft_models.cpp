// Aircraft -> the analyses' structural models (rotor, airframe, folding structure) and back.
#include "assembly/aircraft_models.hpp"

#include <algorithm>

#include "rotor/special_provisions.hpp"

namespace ff::assembly {

namespace mc = model::column;

rotor::RotorType rotor_type(model::RotorType t) {
  switch (t) {
    case model::RotorType::articulated: return rotor::RotorType::articulated;
    case model::RotorType::offset_hinge: return rotor::RotorType::offset_hinge;
    case model::RotorType::hingeless: return rotor::RotorType::hingeless;
    case model::RotorType::folding: return rotor::RotorType::folding;
    case model::RotorType::gimballed: break;
  }
  return rotor::RotorType::gimballed;
}

model::RotorType model_rotor_type(rotor::RotorType t) {
  switch (t) {
    case rotor::RotorType::articulated: return model::RotorType::articulated;
    case rotor::RotorType::offset_hinge: return model::RotorType::offset_hinge;
    case rotor::RotorType::hingeless: return model::RotorType::hingeless;
    case rotor::RotorType::folding: return model::RotorType::folding;
    case rotor::RotorType::gimballed: break;
  }
  return model::RotorType::gimballed;
}

structure::BladeSectionTable blade_section_table(const model::Rotor& r) {
  structure::BladeSectionTable t;
  const auto& b = r.blade;
  t.interpolation = b.interpolation == model::Interpolation::step ? structure::SpanwiseInterpolation::step
                                                                   : structure::SpanwiseInterpolation::linear;
  t.tip_radius = r.radius;
  t.radius = b.station;
  auto col = [&](const char* name, std::size_t i) { return b.has(name) ? b.values(name)[i] : 0.0; };
  for (std::size_t i = 0; i < b.size(); ++i) {
    structure::BladeSection s;
    s.mass_per_length = col(mc::mass_per_length, i);
    s.ei_flap = col(mc::ei_flap, i);
    s.ei_lag = col(mc::ei_lag, i);
    s.gj = col(mc::gj, i);
    s.torsional_inertia = col(mc::torsional_inertia, i);
    s.cg_offset = col(mc::cg_offset, i);
    s.twist = col(mc::twist, i);
    s.chord = col(mc::chord, i);
    t.sections.push_back(s);
  }
  return t;
}

rotor::RotorModel rotor_model(const model::Aircraft& a) {
  const auto& r = a.rotor;
  rotor::RotorModel m;
  m.title = a.name;
  m.type = rotor_type(r.type);
  m.blade_count = r.blade_count;
  m.precone = r.precone;
  m.hub_restraint = r.hub.hub_restraint;
  m.flap_hinge_spring = r.hub.flap_hinge_spring;
  m.lag_hinge_spring = r.hub.lag_hinge_spring;
  m.delta3 = r.hub.delta3;
  m.lift_curve_slope = r.lift_curve_slope;
  m.design_gross_weight = r.design_gross_weight;
  m.rotor_count = r.rotor_count;
  m.blade.root.radius = r.root_radius;
  m.blade.root.pitch_spring = r.hub.pitch_control_stiffness;
  m.blade.table = blade_section_table(r);
  m.ac_offset = r.ac_offset;
  m.airfoil = r.airfoil;
  if (r.hub.flapping_stops)
    m.flapping_stops = rotor::FlappingStops{r.hub.flapping_stops->lower, r.hub.flapping_stops->upper,
                                            r.hub.flapping_stops->stiffness};
  return m;
}

airframe::AirframeModel airframe_model(const model::Aircraft& a) {
  airframe::AirframeModel m;
  m.name = a.name;
  const auto& w = a.wing;
  m.wing_length = w.length;
  m.sweep = w.sweep;
  m.dihedral = w.dihedral;
  m.root = w.root == model::RootCondition::cantilever            ? airframe::RootCondition::cantilever
           : w.root == model::RootCondition::free_free_symmetric ? airframe::RootCondition::free_free_symmetric
                                                                  : airframe::RootCondition::free_free_antisymmetric;
  const auto& t = w.sections;
  auto col = [&](const char* name, std::size_t i) { return t.has(name) ? t.values(name)[i] : 0.0; };
  for (std::size_t i = 0; i < t.size(); ++i) {
    airframe::WingSection s;
    s.ei_beam = col(mc::ei_beam, i);
    s.ei_chord = col(mc::ei_chord, i);
    s.gj = col(mc::gj, i);
    s.ea = col(mc::ea, i);
    s.mass_per_length = col(mc::mass_per_length, i);
    s.cg_offset = col(mc::cg_offset, i);
    s.torsional_inertia = col(mc::torsional_inertia, i);
    s.chord = col(mc::chord, i);
    s.elastic_axis = col(mc::elastic_axis, i);
    s.thickness_ratio = col(mc::thickness_ratio, i);
    m.wing.span.push_back(t.station[i]);
    m.wing.sections.push_back(s);
  }
  for (const auto& l : w.lumped_masses) m.lumped_masses.push_back({l.name, l.span, l.mass, l.cg_offset, l.torsional_inertia});
  m.strip_span = w.strip_stations;
  m.strip_ac_offset = w.strip_ac_offset;
  m.strip_lift_slope = w.strip_lift_slope;
  m.strip_drag = w.strip_drag;
  const auto& f = a.fuselage;
  m.fuselage = {f.mass, f.roll_inertia, f.pitch_inertia, f.yaw_inertia, f.cg_x, f.cg_z};
  if (f.elastic.present()) {
    const auto& e = f.elastic;
    auto& ef = m.elastic_fuselage;
    const auto& ft = e.sections;
    auto fcol = [&](const char* name, std::size_t i) { return ft.has(name) ? ft.values(name)[i] : 0.0; };
    for (std::size_t i = 0; i < ft.size(); ++i) {
      ef.stations.push_back(ft.station[i]);
      ef.sections.push_back({fcol(mc::ei_vertical, i), fcol(mc::ei_lateral, i), fcol(mc::gj, i),
                             fcol(mc::mass_per_length, i), fcol(mc::roll_inertia, i)});
    }
    ef.wing_station = e.wing_station;
    ef.empennage_station = e.empennage_station;
    ef.empennage_mass = e.empennage_mass;
    ef.empennage_roll_inertia = e.empennage_roll_inertia;
    ef.empennage_pitch_inertia = e.empennage_pitch_inertia;
    ef.empennage_yaw_inertia = e.empennage_yaw_inertia;
    ef.tail_area = e.tail_area;
    ef.tail_lift_slope = e.tail_lift_slope;
    ef.tail_downwash_gradient = e.tail_downwash_gradient;
    ef.crew_station = e.crew_station;
    ef.cg_station = e.cg_station;
  }
  const auto& p = a.pylon;
  m.pylon = {p.mass, p.x_p, p.y_p, p.z_p, p.pitch_inertia, p.yaw_inertia, p.roll_inertia, p.ca_x, p.ca_y, p.ca_z, p.incidence};
  m.attachment = {p.pitch_spring, p.yaw_spring};
  m.hub.mass = a.rotor.hub.mass;
  m.hub.mast_length = a.rotor.hub.mast_length;
  m.rotor.mass = a.rotor.group_mass;
  m.rotor.diametral_inertia = a.rotor.group_diametral_inertia;
  m.rotor.gimbal = a.rotor.gimbal_locked ? airframe::Gimbal::locked : airframe::Gimbal::free;
  return m;
}

namespace {
analysis::FoldingBeamSections beam_sections(const model::SpanwiseTable& t, const char* ei_out, const char* ei_in) {
  analysis::FoldingBeamSections s;
  s.interpolation = t.interpolation == model::Interpolation::step ? analysis::FoldingBeamSections::Interpolation::step
                                                                  : analysis::FoldingBeamSections::Interpolation::linear;
  s.station = t.station;
  auto copy = [&](const char* name, std::vector<double>& out) {
    if (t.has(name)) out = t.values(name);
  };
  copy(ei_out, s.ei_beam);
  copy(ei_in, s.ei_chord);
  copy(mc::gj, s.gj);
  copy(mc::ea, s.ea);
  copy(mc::mass_per_length, s.mass_per_length);
  copy(mc::cg_offset, s.cg_ahead);
  copy(mc::torsional_inertia, s.torsional_inertia);
  copy(mc::chord, s.chord);
  copy(mc::elastic_axis, s.elastic_axis);
  return s;
}
}  // namespace

analysis::FoldingModel folding_model(const model::Aircraft& a, const FoldingMesh& mesh) {
  analysis::FoldingModel m;
  m.name = a.name;
  const auto& w = a.wing;
  m.wing.length = w.length;
  m.wing.sweep = w.sweep;
  m.wing.element_count = mesh.wing_elements;
  m.wing.lift_curve_slope = w.lift_curve_slope;
  m.wing.sections = beam_sections(w.sections, mc::ei_beam, mc::ei_chord);
  for (const auto& l : w.lumped_masses) m.wing.lumped_masses.push_back({l.name, l.span, l.mass, l.cg_offset, l.torsional_inertia});
  const auto& p = a.pylon;
  m.pylon.mass = p.mass;
  m.pylon.cg_ahead_of_ca = p.z_p;  // along the shaft, forward in airplane mode
  m.pylon.pitch_inertia = p.pitch_inertia;
  m.pylon.yaw_inertia = p.yaw_inertia;
  m.pylon.roll_inertia = p.roll_inertia;
  m.pylon.includes_blade_weights = mesh.pylon_includes_blade_weights;
  m.pylon.ca_aft_of_ea = -p.ca_x;
  m.pylon.mast_offset = p.mast_offset;
  m.pylon.pitch_spring = p.pitch_spring;
  m.pylon.yaw_spring = p.yaw_spring;
  for (const auto& s : p.strips) {
    analysis::FoldingPylonStrip ps;
    ps.name = s.name;
    ps.orientation = s.vertical ? analysis::FoldingPylonStrip::Orientation::vertical
                                : analysis::FoldingPylonStrip::Orientation::lateral;
    ps.ahead_of_ca = s.ahead_of_ca;
    ps.semichord = s.semichord;
    ps.width = s.width;
    ps.a = s.a;
    ps.lift_curve_slope = s.lift_curve_slope;
    m.pylon.strips.push_back(ps);
  }
  const auto& h = a.rotor.hub;
  m.mast.length = h.mast_length;
  m.mast.stiffness.ei_y = m.mast.stiffness.ei_z = h.mast_ei;
  m.mast.stiffness.gj = h.mast_gj;
  // inextensible default: EA L^2 / EI = 1e4 (see docs)
  m.mast.stiffness.ea = h.mast_ea > 0 ? h.mast_ea
                        : m.mast.length > 0 ? 1e4 * h.mast_ei / (m.mast.length * m.mast.length) : 0.0;
  m.hub.mass = h.mass;
  m.hub.polar_inertia = h.polar_inertia;
  m.hub.diametral_inertia = h.diametral_inertia;
  m.hub.fold_hinge_radius = h.fold_hinge_radius;
  m.hub.rigid_hub_elements = h.rigid_hub_elements;
  if (!h.rigid_hub_elements) {
    m.hub.hub_element.ei_y = m.hub.hub_element.ei_z = h.hub_element_ei;
    m.hub.hub_element.gj = h.hub_element_gj;
    m.hub.hub_element.ea = h.hub_element_ea > 0 ? h.hub_element_ea
                           : h.fold_hinge_radius > 0 ? 1e4 * h.hub_element_ei / (h.fold_hinge_radius * h.fold_hinge_radius)
                                                     : 0.0;
  }
  m.hub.inboard_feathering_spring = h.pitch_control_stiffness;
  m.hub.fold_spring = h.fold_spring;
  m.hub.outboard_feathering_spring = h.outboard_feathering_spring;
  const auto& r = a.rotor;
  m.blades.count = mesh.with_blades ? r.blade_count : 0;
  m.blades.radius = r.radius;
  m.blades.elastic_element_count = mesh.blade_elastic_elements;
  m.blades.lift_curve_slope = r.lift_curve_slope;
  if (mesh.with_blades) m.blades.sections = beam_sections(r.blade, mc::ei_flap, mc::ei_lag);
  return m;
}

void fill_from(model::Aircraft& a, const rotor::RotorModel& m) {
  auto& r = a.rotor;
  if (a.name.empty()) a.name = m.title;
  r.type = model_rotor_type(m.type);
  r.blade_count = m.blade_count;
  r.precone = m.precone;
  r.hub.hub_restraint = m.hub_restraint;
  r.hub.flap_hinge_spring = m.flap_hinge_spring;
  r.hub.lag_hinge_spring = m.lag_hinge_spring;
  r.hub.delta3 = m.delta3;
  r.lift_curve_slope = m.lift_curve_slope;
  r.design_gross_weight = m.design_gross_weight;
  r.rotor_count = m.rotor_count;
  r.hub.pitch_control_stiffness = m.blade.root.pitch_spring;
  r.root_radius = m.blade.root.radius;
  r.radius = m.blade.table.tip_radius;
  if (m.ac_offset) r.ac_offset = *m.ac_offset;
  if (m.airfoil) r.airfoil = *m.airfoil;
  if (m.flapping_stops)
    r.hub.flapping_stops = model::FlappingStops{m.flapping_stops->lower, m.flapping_stops->upper, m.flapping_stops->stiffness};
  auto& b = r.blade;
  b.interpolation = m.blade.table.interpolation == structure::SpanwiseInterpolation::step ? model::Interpolation::step
                                                                                          : model::Interpolation::linear;
  b.station = m.blade.table.radius;
  b.column.clear();
  for (const auto& s : m.blade.table.sections) {
    b.column[mc::mass_per_length].push_back(s.mass_per_length);
    b.column[mc::ei_flap].push_back(s.ei_flap);
    b.column[mc::ei_lag].push_back(s.ei_lag);
    b.column[mc::gj].push_back(s.gj);
    b.column[mc::torsional_inertia].push_back(s.torsional_inertia);
    b.column[mc::cg_offset].push_back(s.cg_offset);
    b.column[mc::twist].push_back(s.twist);
    b.column[mc::chord].push_back(s.chord);
  }
}

void fill_from(model::Aircraft& a, const airframe::AirframeModel& m) {
  if (a.name.empty()) a.name = m.name;
  auto& w = a.wing;
  w.length = m.wing_length;
  w.sweep = m.sweep;
  w.dihedral = m.dihedral;
  w.root = m.root == airframe::RootCondition::cantilever            ? model::RootCondition::cantilever
           : m.root == airframe::RootCondition::free_free_symmetric ? model::RootCondition::free_free_symmetric
                                                                     : model::RootCondition::free_free_antisymmetric;
  w.sections.interpolation = model::Interpolation::linear;
  w.sections.station = m.wing.span;
  w.sections.column.clear();
  for (const auto& s : m.wing.sections) {
    w.sections.column[mc::ei_beam].push_back(s.ei_beam);
    w.sections.column[mc::ei_chord].push_back(s.ei_chord);
    w.sections.column[mc::gj].push_back(s.gj);
    w.sections.column[mc::ea].push_back(s.ea);
    w.sections.column[mc::mass_per_length].push_back(s.mass_per_length);
    w.sections.column[mc::cg_offset].push_back(s.cg_offset);
    w.sections.column[mc::torsional_inertia].push_back(s.torsional_inertia);
  }
  // the aerodynamic columns when the airframe has them (its reader leaves absent columns 0)
  const auto aero_column = [&](const char* name, double airframe::WingSection::*field) {
    std::vector<double> v;
    for (const auto& s : m.wing.sections) v.push_back(s.*field);
    if (std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; })) w.sections.column[name] = std::move(v);
  };
  aero_column(mc::chord, &airframe::WingSection::chord);
  aero_column(mc::elastic_axis, &airframe::WingSection::elastic_axis);
  aero_column(mc::thickness_ratio, &airframe::WingSection::thickness_ratio);
  w.lumped_masses.clear();
  for (const auto& l : m.lumped_masses) w.lumped_masses.push_back({l.name, l.span, l.mass, l.cg_offset, l.torsional_inertia});
  w.strip_stations = m.strip_span;
  w.strip_ac_offset = m.strip_ac_offset;
  w.strip_lift_slope = m.strip_lift_slope;
  w.strip_drag = m.strip_drag;
  const auto& f = m.fuselage;
  a.fuselage.mass = f.mass;
  a.fuselage.roll_inertia = f.roll_inertia;
  a.fuselage.pitch_inertia = f.pitch_inertia;
  a.fuselage.yaw_inertia = f.yaw_inertia;
  a.fuselage.cg_x = f.cg_x;
  a.fuselage.cg_z = f.cg_z;
  a.fuselage.elastic = {};
  if (m.elastic_fuselage.present()) {
    const auto& ef = m.elastic_fuselage;
    auto& e = a.fuselage.elastic;
    e.sections.interpolation = model::Interpolation::linear;
    e.sections.station = ef.stations;
    for (const auto& s : ef.sections) {
      e.sections.column[mc::ei_vertical].push_back(s.ei_vertical);
      e.sections.column[mc::ei_lateral].push_back(s.ei_lateral);
      e.sections.column[mc::gj].push_back(s.gj);
      e.sections.column[mc::mass_per_length].push_back(s.mass_per_length);
      e.sections.column[mc::roll_inertia].push_back(s.roll_inertia);
    }
    e.wing_station = ef.wing_station;
    e.empennage_station = ef.empennage_station;
    e.empennage_mass = ef.empennage_mass;
    e.empennage_roll_inertia = ef.empennage_roll_inertia;
    e.empennage_pitch_inertia = ef.empennage_pitch_inertia;
    e.empennage_yaw_inertia = ef.empennage_yaw_inertia;
    e.tail_area = ef.tail_area;
    e.tail_lift_slope = ef.tail_lift_slope;
    e.tail_downwash_gradient = ef.tail_downwash_gradient;
    e.crew_station = ef.crew_station;
    e.cg_station = ef.cg_station;
  }
  auto& p = a.pylon;
  p.mass = m.pylon.mass;
  p.x_p = m.pylon.x_p;
  p.y_p = m.pylon.y_p;
  p.z_p = m.pylon.z_p;
  p.pitch_inertia = m.pylon.pitch_inertia;
  p.yaw_inertia = m.pylon.yaw_inertia;
  p.roll_inertia = m.pylon.roll_inertia;
  p.ca_x = m.pylon.ca_x;
  p.ca_y = m.pylon.ca_y;
  p.ca_z = m.pylon.ca_z;
  p.incidence = m.pylon.incidence;
  p.pitch_spring = m.attachment.pitch_spring;
  p.yaw_spring = m.attachment.yaw_spring;
  a.rotor.hub.mass = m.hub.mass;
  a.rotor.hub.mast_length = m.hub.mast_length;
  a.rotor.group_mass = m.rotor.mass;
  a.rotor.group_diametral_inertia = m.rotor.diametral_inertia;
  a.rotor.gimbal_locked = m.rotor.gimbal == airframe::Gimbal::locked;
}

double windmilling_collective(const rotor::RotorModel& rotor, double radius, double airspeed, double rotor_speed,
                              double conversion_angle) {
  const double twist73 = rotor.blade.table.at(0.73 * radius).twist;  // eq. 134 takes the pitch at 0.73 R
  return rotor::windmilling_collective(airspeed, radius, rotor_speed, conversion_angle, twist73);
}

}  // namespace ff::assembly
