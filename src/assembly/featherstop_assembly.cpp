// Feather-stop model assembly: from its inputs (a case file's or an Aircraft's) to the model.
#include "assembly/featherstop_assembly.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "aero/airfoil_file.hpp"
#include "aero/airfoil_set.hpp"
#include "assembly/aircraft_models.hpp"
#include "assembly/blade_strips.hpp"
#include "core/interpolation.hpp"
#include "core/units.hpp"
#include "model/validate.hpp"

namespace ff::assembly {

void set_blade_modes(featherstop::BladeModes& modes, const BladeBasis& basis, std::vector<std::string>* notes) {
  modes.modes = basis.modes;
  modes.tip_flap = basis.tip_flap;
  modes.tip_lag = basis.tip_lag;
  if (notes) notes->insert(notes->end(), basis.notes.begin(), basis.notes.end());
}

void set_wing_pylon_modes(featherstop::WingPylon& wing_pylon, const AirframeBasis& basis) {
  wing_pylon.modes = basis.modes;
  wing_pylon.gravity_generalized_force = basis.gravity_generalized_force;
}

namespace {
// A wing section column at the tip, linear between stations (the airframe table's rule; its last station
// reaches the tip).
double at_tip(const airframe::AirframeModel& a, double airframe::WingSection::*f) {
  const auto& span = a.wing.span;
  const auto& sec = a.wing.sections;
  if (span.empty() || sec.empty()) return 0.0;
  std::size_t k = 1;
  while (k + 1 < span.size() && span[k] < a.wing_length) ++k;
  if (span.size() == 1 || a.wing_length >= span.back()) return sec.back().*f;
  const double u = (a.wing_length - span[k - 1]) / (span[k] - span[k - 1]);
  return u >= 1.0 ? sec[k].*f : sec[k - 1].*f + u * (sec[k].*f - sec[k - 1].*f);
}
}  // namespace

featherstop::Interference wing_interference(const airframe::AirframeModel& a, double wing_angle_of_attack) {
  const auto at_tip = [&a](double airframe::WingSection::*f) { return assembly::at_tip(a, f); };
  featherstop::Interference I;
  I.enabled = true;
  I.section.chord = at_tip(&airframe::WingSection::chord);
  I.section.thickness_ratio = at_tip(&airframe::WingSection::thickness_ratio);
  // L: leading edge aft to CA = the elastic axis aft of the LE, less CA's forward offset from it
  I.placement.le_to_conversion_axis = at_tip(&airframe::WingSection::elastic_axis) * I.section.chord - a.pylon.ca_x;
  I.placement.sweep = -a.sweep;  // eq. 132: positive forward
  // Y_CA: L is measured at the tip section, at Y_F = -ca_y from CA, where eq. 132 has zeta_YF = -Y_CA
  I.placement.span_offset = a.pylon.ca_y;
  I.placement.angle_of_attack = wing_angle_of_attack;
  return I;
}

featherstop::ResponsePoint conversion_axis_point(const std::vector<airframe::AirframeMode>& modes) {
  featherstop::ResponsePoint ca{"conversion_axis", {}, {}, {}};
  for (const auto& m : modes) {
    ca.phi_x.push_back(m.ca.phi_x);
    ca.phi_y.push_back(m.ca.phi_y);
    ca.phi_z.push_back(m.ca.phi_z);
  }
  return ca;
}

namespace {

// The issue at `at` (or at the C++ member `member` when no key was given) with what was expected and found.
InputIssue with(InputIssue at, const std::string& member, std::string expected, std::string found) {
  if (at.key_path.empty()) at.key_path = member;
  at.expected = std::move(expected);
  at.found = std::move(found);
  return at;
}

// A list of n numbers, or a problem there (sized to n either way).
std::vector<double> sized(std::vector<double> v, std::size_t n, const InputIssue& at, const std::string& member,
                          std::vector<InputIssue>& issues) {
  if (v.size() != n) {
    issues.push_back(with(at, member, fmt::format("{} values (one per {})", n, n == 1 ? "item" : "station/mode"),
                          fmt::format("{} values", v.size())));
    v.resize(n, 0.0);
  }
  return v;
}

}  // namespace

std::shared_ptr<const aero::AirfoilSet> rotor_airfoils(const std::vector<model::AirfoilAssignment>& airfoils,
                                                       double radius, const std::vector<InputIssue>& at) {
  std::vector<InputIssue> issues;
  std::vector<aero::AirfoilSection> sections;
  std::map<std::filesystem::path, std::shared_ptr<const aero::AirfoilTable>> files;  // a file named twice: read once
  const auto& names = aero::bundled_airfoil_names();
  for (std::size_t i = 0; i < airfoils.size(); ++i) {
    const auto& f = airfoils[i];
    const InputIssue where = i < at.size() ? at[i] : InputIssue{};
    const auto member = fmt::format("rotor.airfoils[{}].table", i);
    aero::AirfoilSection s{f.name.empty() ? f.table : f.name, f.from_radius / radius, f.to_radius / radius, nullptr};
    const std::filesystem::path path(f.table);
    try {
      if (std::find(names.begin(), names.end(), f.table) != names.end()) {
        s.table = aero::bundled_airfoil(f.table);
      } else if (aero::is_airfoil_file(path)) {
        auto& table = files[std::filesystem::weakly_canonical(path)];
        if (!table)
          table = std::make_shared<const aero::AirfoilTable>(
              aero::read_airfoil_file(path, {aero::AlphaCoverage::full_circle, "table read from file"}));
        s.table = table;
      } else {
        issues.push_back(with(where, member, "a bundled airfoil table name or a .c81 / .csv file", "'" + f.table + "'"));
        continue;
      }
    } catch (const InputError& e) {
      for (auto issue : e.issues()) {
        if (issue.key_path.empty()) issue.key_path = where.key_path.empty() ? member : where.key_path;
        issues.push_back(std::move(issue));
      }
      continue;
    }
    sections.push_back(std::move(s));
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return std::make_shared<const aero::AirfoilSet>(std::move(sections));
}

std::shared_ptr<const aero::AirfoilSet> rotor_airfoils(const model::Rotor& rotor) {
  return rotor_airfoils(rotor.airfoils, rotor.radius);
}

featherstop::FeatherStopModel featherstop_model(const FeatherStopInputs& P, std::vector<std::string>* notes,
                                                DerivedModelCache* cache) {
  featherstop::FeatherStopModel m = P.given;
  auto& R = m.rotor;
  auto& WP = m.wing_pylon;
  std::vector<InputIssue> issues;
  auto fail_if_any = [&] {
    if (!issues.empty()) throw InputError(issues);
  };
  auto note = [&](std::string n) {
    if (notes) notes->push_back(std::move(n));
  };
  if (P.altitude) {
    const auto atm = model::standard_atmosphere(*P.altitude);
    m.flight.density = atm.density;
    if (!P.speed_of_sound_given) m.flight.speed_of_sound = atm.speed_of_sound;
  }
  if (!P.airfoils.empty()) {
    try {
      R.airfoils = rotor_airfoils(P.airfoils, R.radius, P.airfoils_at);
    } catch (const InputError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    }
  }

  // blade strips, then the blade modes sampled at them
  if (P.rotor && (P.strip_count > 0 || !P.strip_radii.empty())) {
    try {
      const double root = P.rotor->blade.root.radius;
      const auto edges = P.strip_radii.empty() ? equal_strip_edges(root, R.radius, P.strip_count)
                                               : strip_edges_around(P.strip_radii, root, R.radius);
      R.stations = blade_strips(P.rotor->blade.table, edges, P.ac_offset);
    } catch (const std::invalid_argument& e) {
      issues.push_back(with(P.strips_at, "strip_count", "strips that each hold blade mass", e.what()));
    }
  }
  if (P.blade_modes && P.rotor && !R.stations.empty()) {
    auto opt = P.blade_modes->options;
    opt.gimbal = R.flapping == featherstop::FlappingModel::gimbal;
    try {
      const auto basis = cache ? cache->blade_basis(*P.rotor, R.stations, opt)
                               : std::make_shared<const BladeBasis>(blade_modal_basis(*P.rotor, R.stations, opt));
      set_blade_modes(R.blade_modes, *basis, notes);
    } catch (const std::exception& e) {
      issues.push_back(with(P.blade_modes->at, "blade_modes", "blade modes the modal analysis can compute", e.what()));
    }
  }
  fail_if_any();

  // wing-pylon modes: computed (blades out per the policy, eq. 94 gravity) or the pylon-only shortcut
  std::vector<double> span = P.strip_span, length = P.strip_length, mass = P.strip_mass, cg;
  std::shared_ptr<const AirframeBasis> basis;
  if (P.computed_wing_modes) {
    const auto& w = *P.computed_wing_modes;
    auto model = w.airframe;
    const double blade_mass = blade_strip_mass(R.stations, R.blade_count);
    const auto removal = remove_rotor_mass(model, blade_mass, w.blades_in);
    if (!removal.expected.empty()) {
      issues.push_back(with(w.blades_in_at, "wing_pylon.blades_in", removal.expected, removal.problem));
    } else {
      try {
        if (cache) {
          basis = cache->airframe_basis(w.airframe, blade_mass, w.blades_in, w.options, WP.conversion_angle, notes);
        } else {
          if (!removal.note.empty()) note(removal.note);
          basis = std::make_shared<const AirframeBasis>(
              airframe_basis(airframe::airframe_modes_at(model, w.options, WP.conversion_angle), w.airframe.wing_length));
        }
      } catch (const std::exception& e) {
        issues.push_back(with(w.source_at, "wing_pylon.source", "airframe modes the FE analysis can compute", e.what()));
      }
    }
  } else if (P.pylon_only) {
    try {
      basis = std::make_shared<const AirframeBasis>(airframe_basis(airframe::pylon_only_modes(*P.pylon_only), 0.0));
      WP.coordinate_dimension = dim::none;  // a unit coordinate is a pylon rotation
    } catch (const std::exception& e) {
      issues.push_back(with(P.pylon_only_at, "wing_pylon.pylon_only", "a pylon the shortcut can model", e.what()));
    }
  }
  fail_if_any();
  // the shaft stands at the conversion angle plus the airframe's pylon incidence (the modes include it)
  if (P.computed_wing_modes) WP.conversion_angle = P.computed_wing_modes->airframe.pylon.axes_angle(WP.conversion_angle);
  if (basis) {
    set_wing_pylon_modes(WP, *basis);
    // the horizontal tail of an elastic fuselage on the modes' empennage data (the semispan model: half its area),
    // with the rigid-body modes only: without them the model is the report's (elastic modes and wing strips, l. 3027)
    const auto* cw = P.computed_wing_modes ? &*P.computed_wing_modes : nullptr;
    if (cw && cw->airframe.elastic_fuselage.present() && (cw->options.rigid_plunge || cw->options.rigid_pitch)) {
      const auto& ef = P.computed_wing_modes->airframe.elastic_fuselage;
      if (ef.tail_area > 0.0 && ef.tail_lift_slope > 0.0) {
        WP.tail = {0.5 * ef.tail_area, ef.tail_lift_slope, ef.tail_downwash_gradient, {}, {}, {}};
        for (const auto& mode : WP.modes) {
          WP.tail.phi_x.push_back(mode.empennage[0]);
          WP.tail.phi_z.push_back(mode.empennage[2]);
          WP.tail.phi_theta.push_back(mode.empennage_pitch);
        }
      }
    }
    span = basis->strip_span;
    mass = basis->strip_mass;
    cg = basis->strip_cg_offset;
    length = basis->strip_length;
  }
  const std::size_t n = WP.modes.size();
  {
    auto d = P.damping_ratio;
    if (d.size() == 1) d.assign(n, d.front());
    if (d.size() != n)
      issues.push_back(with(P.damping_ratio_at, "wing_pylon.damping_ratio", fmt::format("one value or {} (one per mode)", n),
                            fmt::format("{} values", d.size())));
    d.resize(n, 0.0);
    WP.damping_ratio = d;
  }
  const airframe::AirframeModel* af = P.computed_wing_modes          ? &P.computed_wing_modes->airframe
                                      : P.interference_from_wing ? &P.interference_from_wing->airframe
                                                                 : nullptr;
  // the wing strips: as requested, else the airframe wing's when it has their lift slope (its aerodynamics)
  std::optional<WingStripSections> wing_strips = P.wing_strips;
  if (!wing_strips && af != nullptr && af->strip_lift_slope) {
    WingStripSections d;
    d.chord_given = d.tip_chord_given = d.ac_offset_given = d.lift_slope_given = d.drag_given = false;
    if (P.computed_wing_modes) d.at = P.computed_wing_modes->source_at;
    wing_strips = d;
  }
  if (wing_strips && !span.empty()) {
    WingStripSections strips = *wing_strips;
    // the strips' aerodynamics typed once, with the wing (airframe.wing.strip_lift_slope, strip_drag, strip_ac_offset)
    if (!strips.lift_slope_given) strips.section.lift_slope = af != nullptr && af->strip_lift_slope ? *af->strip_lift_slope : 2.0 * kPi;
    if (!strips.drag_given && af != nullptr && af->strip_drag) {
      strips.section.drag_b1 = (*af->strip_drag)[0];
      strips.section.drag_b2 = (*af->strip_drag)[1];
      strips.section.drag_b3 = (*af->strip_drag)[2];
    }
    if (!strips.ac_offset_given && af != nullptr && af->strip_ac_offset)
      strips.section.ac_ahead_of_elastic_axis = *af->strip_ac_offset;
    if (!strips.chord_given || !strips.tip_chord_given) {
      // the planform's chords: the airframe wing's chord column at the root and at the tip
      const bool known = af != nullptr && !af->wing.sections.empty() && af->wing.sections.front().chord > 0.0 &&
                         at_tip(*af, &airframe::WingSection::chord) > 0.0;
      if (!known)
        issues.push_back(with(strips.at, "wing_pylon.wing_strips.chord",
                              "a chord > 0: the airframe wing's chord column (airframe.wing.sections) at the root and "
                              "the tip, or wing_strips.chord in the case",
                              af == nullptr || af->wing.sections.empty()
                                  ? std::string("no airframe wing")
                                  : fmt::format("{} at the root, {} at the tip", af->wing.sections.front().chord / P.length_unit,
                                                at_tip(*af, &airframe::WingSection::chord) / P.length_unit)));
      else {
        if (!strips.chord_given) strips.section.chord = af->wing.sections.front().chord;
        if (!strips.tip_chord_given) strips.tip_chord = at_tip(*af, &airframe::WingSection::chord);
      }
    }
    const auto& sec = strips.section;
    const double wing_end = span.back() + 0.5 * length.back();
    for (std::size_t i = 0; i < span.size(); ++i) {
      featherstop::WingStrip ws;
      ws.span = span[i];
      ws.section = sec;
      ws.section.length = length[i];
      if (wing_end > 0.0) ws.section.chord = sec.chord + (strips.tip_chord - sec.chord) * span[i] / wing_end;
      ws.mass = i < mass.size() ? mass[i] : 0.0;
      ws.cg_offset = i < cg.size() ? cg[i] : 0.0;
      WP.strips.push_back(ws);
    }
  }

  // response points: the conversion axis first, then the requested ones
  if (P.conversion_axis_point) WP.response_points.push_back(conversion_axis_point(WP.modes));
  using On = ResponsePointRequest::On;
  for (std::size_t k = 0; k < P.response_points.size(); ++k) {
    const auto& p = P.response_points[k];
    const std::string member = fmt::format("wing_pylon.response_points[{}]", k);
    featherstop::ResponsePoint rp;
    rp.name = p.name;
    if (p.on == On::crew_station || p.on == On::fuselage_cg) {
      // the elastic fuselage's node translations of the computed airframe modes
      if (!P.computed_wing_modes || !P.computed_wing_modes->airframe.elastic_fuselage.present()) {
        issues.push_back(with(p.on_at, member + ".on",
                              "computed wing-pylon modes (wing_pylon.source: computed) of an airframe with "
                              "fuselage.elastic",
                              P.computed_wing_modes ? "a rigid fuselage" : "modes not computed"));
        continue;
      }
      for (const auto& mode : WP.modes) {
        const auto& v = p.on == On::crew_station ? mode.crew_station : mode.cg_station;
        rp.phi_x.push_back(v[0]);
        rp.phi_y.push_back(v[1]);
        rp.phi_z.push_back(v[2]);
      }
    } else if (p.on == On::pylon) {
      for (const auto& mode : WP.modes) {
        const auto v = pylon_point_shape(mode.ca, WP.conversion_angle, Eigen::Vector3d(p.offset[0], p.offset[1], p.offset[2]));
        rp.phi_x.push_back(v.x());
        rp.phi_y.push_back(v.y());
        rp.phi_z.push_back(v.z());
      }
    } else if (p.on == On::wing) {
      if (span.size() < 2) {
        issues.push_back(with(p.span_at, member + ".span", "wing modes with strip data (at least two strips)",
                              fmt::format("{} strips", span.size())));
        continue;
      }
      // on the wing: up to the outer edge of the last strip (strips of equal width)
      const double tip = span.back() + 0.5 * (span.back() - span[span.size() - 2]);
      if (!(p.span <= tip * (1.0 + 1e-9))) {
        const double k_len = 1.0 / P.length_unit;
        issues.push_back(with(p.span_at, member + ".span",
                              fmt::format("a span on the wing (at most {:.6g}, the outer edge of its last strip)", tip * k_len),
                              fmt::format("{:.6g}", p.span * k_len)));
        continue;
      }
      for (const auto& mode : WP.modes) {
        rp.phi_x.push_back(interp_linear(span, mode.strips.phi_x, p.span));
        rp.phi_y.push_back(0.0);
        rp.phi_z.push_back(interp_linear(span, mode.strips.phi_z, p.span));
      }
    } else {
      rp.phi_x = sized(p.phi_x, n, p.phi_x_at, member + ".phi_x", issues);
      rp.phi_y = sized(p.phi_y, n, p.phi_y_at, member + ".phi_y", issues);
      rp.phi_z = sized(p.phi_z, n, p.phi_z_at, member + ".phi_z", issues);
    }
    WP.response_points.push_back(std::move(rp));
  }

  // eq. 134 windmilling collective at the initial rotor speed, twist at 0.73 R
  if (!P.windmilling_values.empty()) {
    double windmilling = 0.0;
    const double omega0 = P.windmilling_rotor_speed;
    if (P.rotor && !P.rotor->blade.table.radius.empty() && omega0 > 0.0 && R.radius > 0.0)
      windmilling = windmilling_collective(*P.rotor, R.radius, m.flight.airspeed, omega0, WP.conversion_angle);
    auto times = R.controls.collective.times();
    auto values = R.controls.collective.values();
    for (const auto i : P.windmilling_values)
      if (i < values.size()) values[i] = windmilling;
    R.controls.collective = rotor::CollectiveSchedule(times, values);
    note(fmt::format("windmilling collective (eq. 134) at {:.1f} rpm: {:.3f} deg", omega0 / kRpmToRadPerSec,
                     windmilling / kDegToRad));
  }

  // the vane's mode data (eqs. 150-152)
  if (P.vane_offset) {
    auto& V = m.excitation.vane;
    const auto& o = *P.vane_offset;
    if (WP.modes.empty())
      issues.push_back(with(P.vane_at, "vane_offset", "wing-pylon modes (the vane loads them through its mode data)", "none"));
    V.phi_x.clear();
    V.phi_y.clear();
    V.phi_z.clear();
    for (const auto& mode : WP.modes) {
      const auto d = pylon_point_shape(mode.ca, WP.conversion_angle, Eigen::Vector3d(o[0], o[1], o[2]));
      V.phi_x.push_back(d.x());
      V.phi_y.push_back(d.y());
      V.phi_z.push_back(d.z());
    }
  }
  if (P.interference_from_wing) {
    const auto& W = *P.interference_from_wing;
    const auto d = wing_interference(W.airframe, m.interference.placement.angle_of_attack);
    auto& I = m.interference;
    if (!W.chord_given) I.section.chord = d.section.chord;
    if (!W.thickness_ratio_given) I.section.thickness_ratio = d.section.thickness_ratio;
    if (!W.le_to_conversion_axis_given) I.placement.le_to_conversion_axis = d.placement.le_to_conversion_axis;
    if (!W.sweep_given) I.placement.sweep = d.placement.sweep;
    if (!W.span_offset_given) I.placement.span_offset = d.placement.span_offset;
    if (I.enabled && !(I.section.chord > 0))
      issues.push_back(with(W.at, "interference.wing_chord",
                            "a wing chord > 0: the airframe wing's chord column at the tip, or wing_chord here",
                            fmt::format("{}", I.section.chord / P.length_unit)));
  }
  fail_if_any();
  return m;
}

FeatherStopInputs featherstop_inputs(const model::Aircraft& a, const model::FlightCondition& flight,
                                     const FeatherStopAssembly& o) {
  const auto report = model::validate(a);
  if (!report.ok()) {
    std::vector<InputIssue> issues;
    for (const auto& i : report.issues) issues.push_back({"", 0, "aircraft." + i.key, i.expected, i.value});
    throw InputError(issues);
  }
  FeatherStopInputs in;
  auto& m = in.given;
  m.title = o.title.empty() ? a.name : o.title;
  const auto rotor = rotor_model(a);
  auto& R = m.rotor;
  R.blade_count = a.rotor.blade_count;
  R.radius = a.rotor.radius;
  R.precone = a.rotor.precone;
  R.mast_length = a.rotor.hub.mast_length;
  if (o.airfoils)
    R.airfoils = o.airfoils;
  else if (!a.rotor.airfoils.empty())
    in.airfoils = a.rotor.airfoils;  // resolved by featherstop_model, as a case file's list
  else if (!a.rotor.airfoil.empty())
    R.airfoils = std::make_shared<const aero::AirfoilSet>(aero::report_thickness_layout(aero::bundled_airfoil(a.rotor.airfoil)));
  R.pitch_damping = o.pitch_damping;
  R.torsion_frequency = o.torsion_frequency;
  R.inflow = o.inflow;
  R.flapping = o.flapping;
  R.gimbal.restraint = o.hub_restraint ? *o.hub_restraint : rotor::HubRestraint(a.rotor.hub.hub_restraint, a.rotor.hub.hub_restraint);
  R.gimbal.damping = o.gimbal_damping;
  R.gimbal.has_stops = a.rotor.hub.flapping_stops.has_value();
  if (const auto& st = a.rotor.hub.flapping_stops) R.gimbal.stops = rotor::FlappingStops{st->lower, st->upper, st->stiffness};
  R.gimbal.lockout = o.lockout;
  R.blade_flap_stops = o.blade_flap_stops;
  R.blade_modes.coupling = o.blade_mode_coupling;
  in.rotor = rotor;
  in.strip_count = o.strip_count;
  in.strip_radii = o.strip_radii;
  in.ac_offset = a.rotor.ac_offset;
  if (o.blade_modes) {
    in.blade_modes = FeatherStopInputs::ComputedBladeModes{*o.blade_modes, {}};
    R.blade_modes.reference_rotor_speed = o.blade_modes->rotor_speed;
  } else if (!o.blade_mode_table.empty()) {
    R.blade_modes.modes = o.blade_mode_table;
    R.blade_modes.reference_rotor_speed = o.blade_mode_table_rotor_speed;
  }
  R.speed = o.speed;
  R.speed.drive.shaft_inertia = a.drive.shaft_inertia;
  R.speed.drive.max_engine_torque = a.drive.max_engine_torque;
  R.speed.drive.brake_torque = a.drive.brake_torque;
  R.controls.collective = o.collective;
  R.controls.lateral_cyclic = o.lateral_cyclic;
  R.controls.longitudinal_cyclic = o.longitudinal_cyclic;
  R.controls.delta3 = a.rotor.hub.delta3;
  in.windmilling_values = o.windmilling_values;
  in.windmilling_rotor_speed = o.windmilling_rotor_speed > 0.0 ? o.windmilling_rotor_speed : o.speed.schedule.value(0.0);

  m.flight.airspeed = flight.airspeed;
  m.flight.density = flight.atmosphere.density;
  m.flight.speed_of_sound = flight.atmosphere.speed_of_sound;
  m.flight.wing_angle_of_attack = flight.wing_angle_of_attack;
  m.flight.gravity = flight.gravity;

  if (o.wing_pylon) {
    auto& WP = m.wing_pylon;
    const auto& w = *o.wing_pylon;
    WP.conversion_angle = w.conversion_angle;
    using Source = WingPylonAssembly::Source;
    if (w.source == Source::computed) {
      FeatherStopInputs::ComputedWingModes cm;
      cm.airframe = airframe_model(a);
      cm.blades_in = w.blades_in;
      cm.options = w.options;
      cm.options.conversion_angles = {w.conversion_angle};
      in.computed_wing_modes = std::move(cm);
    } else if (w.source == Source::pylon_only) {
      auto p = w.pylon_only;
      p.mast_length = a.rotor.hub.mast_length;
      p.conversion_angle = w.conversion_angle;
      in.pylon_only = p;
    } else {
      WP.modes = w.modes;
      WP.gravity_generalized_force = w.gravity_generalized_force;
      in.strip_span = w.strip_span;
      in.strip_length = w.strip_length;
      in.strip_mass = w.strip_mass;
    }
    in.damping_ratio = w.damping_ratio;
    in.wing_strips = w.wing_strips;
    in.conversion_axis_point = true;
    in.response_points = w.response_points;
  }
  if (o.interference == InterferenceSource::aircraft_wing) {
    m.interference.enabled = true;
    m.interference.placement.angle_of_attack = flight.wing_angle_of_attack;
    in.interference_from_wing = FeatherStopInputs::WingInterference{airframe_model(a), false, false, false, false, {}};
  } else if (o.interference == InterferenceSource::given) {
    m.interference = o.interference_given;
  }
  m.excitation = o.excitation;
  in.vane_offset = o.vane_offset;
  return in;
}

featherstop::FeatherStopModel featherstop_model(const model::Aircraft& aircraft, const model::FlightCondition& flight,
                                                const FeatherStopAssembly& options, std::vector<std::string>* notes,
                                                DerivedModelCache* cache) {
  return featherstop_model(featherstop_inputs(aircraft, flight, options), notes, cache);
}

}  // namespace ff::assembly
