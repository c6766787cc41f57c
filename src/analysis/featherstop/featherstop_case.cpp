// Assembly of a feather-stop case read from a case file into the model.
#include "analysis/featherstop/featherstop_case.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "assembly/aircraft_models.hpp"
#include "assembly/airframe_basis.hpp"
#include "assembly/blade_basis.hpp"
#include "assembly/blade_strips.hpp"
#include "assembly/featherstop_assembly.hpp"
#include "core/interpolation.hpp"

namespace ff::featherstop {

namespace {

InputIssue with(InputIssue at, std::string expected, std::string found) {
  at.expected = std::move(expected);
  at.found = std::move(found);
  return at;
}

// A list of n numbers, or a problem there (sized to n either way).
std::vector<double> sized(std::vector<double> v, std::size_t n, const InputIssue& at, std::vector<InputIssue>& issues) {
  if (v.size() != n) {
    issues.push_back(with(at, fmt::format("{} values (one per {})", n, n == 1 ? "item" : "station/mode"),
                          fmt::format("{} values", v.size())));
    v.resize(n, 0.0);
  }
  return v;
}

}  // namespace

void assemble(FeatherStopCase& c) {
  if (c.assembled) return;
  auto& P = c.parts;
  auto& R = c.model.rotor;
  auto& WP = c.model.wing_pylon;
  std::vector<InputIssue> issues;
  auto fail_if_any = [&] {
    if (!issues.empty()) throw InputError(issues);
  };

  // blade strips, then the blade modes sampled at them
  if (P.rotor && (P.strip_count > 0 || !P.strip_radii.empty())) {
    try {
      const double root = P.rotor->blade.root.radius;
      const auto edges = P.strip_radii.empty() ? assembly::equal_strip_edges(root, R.radius, P.strip_count)
                                               : assembly::strip_edges_around(P.strip_radii, root, R.radius);
      R.stations = assembly::blade_strips(P.rotor->blade.table, edges, P.ac_offset);
    } catch (const std::invalid_argument& e) {
      issues.push_back(with(P.strips_at, "strips that each hold blade mass", e.what()));
    }
  }
  if (P.blade_modes && P.rotor && !R.stations.empty()) {
    const auto& b = *P.blade_modes;
    assembly::BladeBasisOptions opt;
    opt.segments = b.segments;
    opt.root_conditions_of = b.root_conditions_of;
    opt.rotor_speed = b.rotor_speed;
    opt.collective = b.collective;
    opt.collective_modes = b.collective_modes;
    opt.cyclic_modes = b.cyclic_modes;
    opt.solver = b.finite_element ? assembly::BladeSolver::finite_element : assembly::BladeSolver::myklestad;
    opt.damping_ratio = b.damping_ratio;
    opt.gimbal = R.flapping == FlappingModel::gimbal;
    try {
      assembly::set_blade_modes(R.blade_modes, assembly::blade_modal_basis(*P.rotor, R.stations, opt), &c.notes);
    } catch (const std::exception& e) {
      issues.push_back(with(b.at, "blade modes the modal analysis can compute", e.what()));
    }
  }
  fail_if_any();

  // wing-pylon modes: computed (blades out per the policy, eq. 94 gravity) or the pylon-only shortcut
  std::vector<double> span = P.strip_span, length = P.strip_length, mass = P.strip_mass, cg;
  std::optional<assembly::AirframeBasis> basis;
  if (P.computed_wing_modes) {
    const auto& w = *P.computed_wing_modes;
    const auto policy = w.blades_in == FeatherStopParts::BladesIn::rotor   ? assembly::BladeMassPolicy::rotor
                        : w.blades_in == FeatherStopParts::BladesIn::pylon ? assembly::BladeMassPolicy::pylon
                                                                           : assembly::BladeMassPolicy::none;
    auto model = w.airframe;
    const auto removal =
        assembly::remove_rotor_mass(model, assembly::blade_strip_mass(R.stations, R.blade_count), policy);
    if (!removal.expected.empty()) {
      issues.push_back(with(w.blades_in_at, removal.expected, removal.problem));
    } else {
      if (!removal.note.empty()) c.notes.push_back(removal.note);
      try {
        basis = assembly::airframe_basis(airframe::airframe_modes_at(model, w.options, WP.conversion_angle),
                                         w.airframe.wing_length);
      } catch (const std::exception& e) {
        issues.push_back(with(w.source_at, "airframe modes the FE analysis can compute", e.what()));
      }
    }
  } else if (P.pylon_only) {
    try {
      basis = assembly::airframe_basis(airframe::pylon_only_modes(*P.pylon_only), 0.0);
    } catch (const std::exception& e) {
      issues.push_back(with(P.pylon_only_at, "a pylon the shortcut can model", e.what()));
    }
  }
  fail_if_any();
  if (basis) {
    assembly::set_wing_pylon_modes(WP, *basis);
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
      issues.push_back(with(P.damping_ratio_at, fmt::format("one value or {} (one per mode)", n),
                            fmt::format("{} values", d.size())));
    d.resize(n, 0.0);
    WP.damping_ratio = d;
  }
  if (P.wing_strips && !span.empty()) {
    const auto& sec = P.wing_strips->section;
    const double wing_end = span.back() + 0.5 * length.back();
    for (std::size_t i = 0; i < span.size(); ++i) {
      WingStrip ws;
      ws.span = span[i];
      ws.section = sec;
      ws.section.length = length[i];
      if (wing_end > 0.0) ws.section.chord = sec.chord + (P.wing_strips->tip_chord - sec.chord) * span[i] / wing_end;
      ws.mass = i < mass.size() ? mass[i] : 0.0;
      ws.cg_offset = i < cg.size() ? cg[i] : 0.0;
      WP.strips.push_back(ws);
    }
  }

  // response points: the conversion axis always, then the case's
  if (c.wing_mode_source != "none") WP.response_points.push_back(assembly::conversion_axis_point(WP.modes));
  using On = FeatherStopParts::ResponsePointRequest::On;
  for (const auto& p : P.response_points) {
    ResponsePoint rp;
    rp.name = p.name;
    if (p.on == On::pylon) {
      for (const auto& m : WP.modes) {
        const auto v = assembly::pylon_point_shape(m.ca, WP.conversion_angle,
                                                   Eigen::Vector3d(p.offset[0], p.offset[1], p.offset[2]));
        rp.phi_x.push_back(v.x());
        rp.phi_y.push_back(v.y());
        rp.phi_z.push_back(v.z());
      }
    } else if (p.on == On::wing) {
      if (span.size() < 2) {
        issues.push_back(with(p.span_at, "wing modes with strip data (at least two strips)",
                              fmt::format("{} strips", span.size())));
        continue;
      }
      // on the wing: up to the outer edge of the last strip (strips of equal width)
      const double tip = span.back() + 0.5 * (span.back() - span[span.size() - 2]);
      if (!(p.span <= tip * (1.0 + 1e-9))) {
        const double k = c.units ? c.units->from_si(1.0, dim::length) : 1.0;
        issues.push_back(with(p.span_at,
                              fmt::format("a span on the wing (at most {:.6g}, the outer edge of its last strip)", tip * k),
                              fmt::format("{:.6g}", p.span * k)));
        continue;
      }
      for (const auto& m : WP.modes) {
        rp.phi_x.push_back(interp_linear(span, m.strips.phi_x, p.span));
        rp.phi_y.push_back(0.0);
        rp.phi_z.push_back(interp_linear(span, m.strips.phi_z, p.span));
      }
    } else {
      rp.phi_x = sized(p.phi_x, n, p.phi_x_at, issues);
      rp.phi_y = sized(p.phi_y, n, p.phi_y_at, issues);
      rp.phi_z = sized(p.phi_z, n, p.phi_z_at, issues);
    }
    WP.response_points.push_back(std::move(rp));
  }

  // eq. 134 windmilling collective at the initial rotor speed, twist at 0.73 R
  if (!P.windmilling_values.empty()) {
    double windmilling = 0.0;
    const double omega0 = P.windmilling_rotor_speed;
    if (P.rotor && !P.rotor->blade.table.radius.empty() && omega0 > 0.0 && R.radius > 0.0)
      windmilling = assembly::windmilling_collective(*P.rotor, R.radius, c.model.flight.airspeed, omega0,
                                                     WP.conversion_angle);
    auto times = R.controls.collective.times();
    auto values = R.controls.collective.values();
    for (const auto i : P.windmilling_values)
      if (i < values.size()) values[i] = windmilling;
    R.controls.collective = rotor::CollectiveSchedule(times, values);
    c.notes.push_back(fmt::format("windmilling collective (eq. 134) at {:.1f} rpm: {:.3f} deg", omega0 / kRpmToRadPerSec,
                                  windmilling / kDegToRad));
  }

  // the vane's mode data (eqs. 150-152)
  if (P.vane_offset) {
    auto& V = c.model.excitation.vane;
    const auto& o = *P.vane_offset;
    if (WP.modes.empty())
      issues.push_back(with(P.vane_at, "wing-pylon modes (the vane loads them through its mode data)", "none"));
    for (const auto& m : WP.modes) {
      const auto d = assembly::pylon_point_shape(m.ca, WP.conversion_angle, Eigen::Vector3d(o[0], o[1], o[2]));
      V.phi_x.push_back(d.x());
      V.phi_y.push_back(d.y());
      V.phi_z.push_back(d.z());
    }
  }
  fail_if_any();
  try {
    validate(c.model);
  } catch (const std::invalid_argument& e) {
    throw InputError({{P.file, 0, "featherstop", "a consistent feather-stop model", e.what()}});
  }
  c.assembled = true;
}

FeatherStopCase assembled(FeatherStopCase c) {
  assemble(c);
  return c;
}

}  // namespace ff::featherstop
