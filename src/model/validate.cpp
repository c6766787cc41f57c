// Aircraft validation: collect every issue, never throw.
#include "model/validate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace ff::model {

std::string Issue::format() const { return fmt::format("{} = {}, expected {}", key, value, expected); }

std::string ValidationReport::format() const {
  std::string s;
  for (const auto& i : issues) s += i.format() + "\n";
  return s;
}

namespace {
struct Checker {
  ValidationReport& r;
  void add(std::string key, double v, std::string expected) {
    r.issues.push_back({std::move(key), fmt::format("{}", v), std::move(expected)});
  }
  void positive(const std::string& key, double v) {
    if (!(v > 0) || !std::isfinite(v)) add(key, v, "a finite value > 0");
  }
  void non_negative(const std::string& key, double v) {
    if (!(v >= 0) || std::isnan(v)) add(key, v, ">= 0");  // kRigid (infinity) allowed for springs
  }
  void finite(const std::string& key, double v) {
    if (!std::isfinite(v)) add(key, v, "a finite value");
  }
  void range(const std::string& key, double v, double lo, double hi, const char* unit_note) {
    if (!(v >= lo && v <= hi)) add(key, v, fmt::format("in [{}, {}] {}", lo, hi, unit_note));
  }
};
}  // namespace

void validate_table(const SpanwiseTable& t, const std::string& key, const std::vector<std::string>& positive,
                    ValidationReport& report) {
  Checker c{report};
  if (t.station.empty()) {
    report.issues.push_back({key + ".station", "none", "at least one station"});
    return;
  }
  for (std::size_t i = 1; i < t.station.size(); ++i)
    if (!(t.station[i] > t.station[i - 1]))
      c.add(fmt::format("{}.station[{}]", key, i), t.station[i],
            fmt::format("stations strictly increasing (after {})", t.station[i - 1]));
  for (const auto& [name, v] : t.column) {
    if (v.size() != t.station.size()) {
      report.issues.push_back({fmt::format("{}.{}", key, name), fmt::format("{} values", v.size()),
                               fmt::format("{} values (one per station)", t.station.size())});
      continue;
    }
    for (std::size_t i = 0; i < v.size(); ++i) c.finite(fmt::format("{}.{}[{}]", key, name, i), v[i]);
  }
  for (const auto& name : positive) {
    if (!t.has(name)) {
      report.issues.push_back({fmt::format("{}.{}", key, name), "missing", "a column of values > 0"});
      continue;
    }
    const auto& v = t.values(name);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!(v[i] > 0)) c.add(fmt::format("{}.{}[{}]", key, name, i), v[i], "> 0");
    const bool stiffness = name == column::ei_flap || name == column::ei_lag || name == column::ei_beam ||
                           name == column::ei_chord || name == column::gj;
    if (!stiffness) continue;
    double largest = 0.0;
    for (double x : v)
      if (std::isfinite(x)) largest = std::max(largest, x);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i] > 0 && v[i] < kStiffnessMinFraction * largest)
        c.add(fmt::format("{}.{}[{}]", key, name, i), v[i],
              fmt::format("at least {:g} times the column's largest value {:g}", kStiffnessMinFraction, largest));
  }
}

ValidationReport validate(const Aircraft& a) {
  ValidationReport r;
  Checker c{r};
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  // rotor and hub
  const auto& R = a.rotor;
  if (R.blade_count < 2 || R.blade_count > 12)
    r.issues.push_back({"rotor.blade_count", fmt::format("{}", R.blade_count), "2 to 12 blades"});
  c.positive("rotor.radius", R.radius);
  c.non_negative("rotor.root_radius", R.root_radius);
  if (R.radius > 0 && !(R.root_radius < R.radius)) c.add("rotor.root_radius", R.root_radius, "< rotor.radius");
  c.range("rotor.precone", R.precone, -15 * kDeg, 15 * kDeg, "rad (+-15 deg)");
  const auto& H = R.hub;
  c.non_negative("rotor.hub.mast_length", H.mast_length);
  c.non_negative("rotor.hub.fold_hinge_radius", H.fold_hinge_radius);
  if (R.radius > 0 && H.fold_hinge_radius >= R.radius)
    c.add("rotor.hub.fold_hinge_radius", H.fold_hinge_radius, "< rotor.radius");
  c.range("rotor.hub.delta3", H.delta3, -75 * kDeg, 75 * kDeg, "rad (+-75 deg)");
  c.non_negative("rotor.hub.hub_restraint", H.hub_restraint);
  c.non_negative("rotor.hub.flap_hinge_spring", H.flap_hinge_spring);
  c.non_negative("rotor.hub.lag_hinge_spring", H.lag_hinge_spring);
  c.positive("rotor.hub.pitch_control_stiffness", std::isinf(H.pitch_control_stiffness) ? 1.0 : H.pitch_control_stiffness);
  c.non_negative("rotor.hub.fold_spring", H.fold_spring);
  c.non_negative("rotor.hub.outboard_feathering_spring", H.outboard_feathering_spring);
  c.non_negative("rotor.hub.mass", H.mass);
  if (const auto& st = H.flapping_stops) {
    c.range("rotor.hub.flapping_stops.lower", st->lower, -90 * kDeg, 90 * kDeg, "rad (+-90 deg)");
    c.range("rotor.hub.flapping_stops.upper", st->upper, -90 * kDeg, 90 * kDeg, "rad (+-90 deg)");
    if (!(st->upper > st->lower)) c.add("rotor.hub.flapping_stops.upper", st->upper, "> flapping_stops.lower");
    c.positive("rotor.hub.flapping_stops.stiffness", st->stiffness);
  }
  c.finite("rotor.ac_offset", R.ac_offset);
  if (H.hub_restraint > 0 && R.type != RotorType::gimballed)
    c.add("rotor.hub.hub_restraint", H.hub_restraint, "0 unless the rotor is gimballed");
  if (!R.blade.station.empty() || R.radius > 0) {
    validate_table(R.blade, "rotor.blade", {column::mass_per_length, column::ei_flap, column::ei_lag, column::gj}, r);
    if (!R.blade.station.empty()) {
      if (R.blade.station.front() > R.root_radius + 1e-9 * R.radius)
        c.add("rotor.blade.station[0]", R.blade.station.front(), "a first station at or inboard of rotor.root_radius");
      if (R.blade.station.back() > R.radius * (1 + 1e-12))
        c.add(fmt::format("rotor.blade.station[{}]", R.blade.size() - 1), R.blade.station.back(),
              "stations inside the blade (<= rotor.radius)");
    }
  }
  for (std::size_t i = 0; i < R.airfoils.size(); ++i) {
    const auto& f = R.airfoils[i];
    if (!(f.to_radius > f.from_radius))
      c.add(fmt::format("rotor.airfoils[{}].to_radius", i), f.to_radius, "> from_radius");
  }
  c.non_negative("rotor.group_mass", R.group_mass);
  c.non_negative("rotor.group_diametral_inertia", R.group_diametral_inertia);

  // wing
  const auto& W = a.wing;
  if (W.length > 0 || !W.sections.station.empty()) {
    c.positive("wing.length", W.length);
    c.range("wing.sweep", W.sweep, -60 * kDeg, 60 * kDeg, "rad (+-60 deg, positive aft)");
    c.range("wing.dihedral", W.dihedral, -30 * kDeg, 30 * kDeg, "rad (+-30 deg, positive tip up)");
    validate_table(W.sections, "wing.sections", {column::ei_beam, column::ei_chord, column::gj, column::mass_per_length},
                   r);
    if (!W.sections.station.empty()) {
      if (W.sections.station.front() > 0) c.add("wing.sections.station[0]", W.sections.station.front(), "0 (the root)");
      if (W.sections.station.back() < W.length * (1 - 1e-9))
        c.add(fmt::format("wing.sections.station[{}]", W.sections.size() - 1), W.sections.station.back(),
              fmt::format("a last station reaching wing.length = {}", W.length));
    }
    if (W.sections.has(column::elastic_axis))
      for (std::size_t i = 0; i < W.sections.size(); ++i) {
        const double e = W.sections.values(column::elastic_axis)[i];
        if (!(e >= 0 && e <= 1)) c.add(fmt::format("wing.sections.elastic_axis[{}]", i), e, "a chord fraction in [0, 1]");
      }
    if (W.strip_ac_offset) c.finite("wing.strip_ac_offset", *W.strip_ac_offset);
    if (W.strip_lift_slope) c.positive("wing.strip_lift_slope", *W.strip_lift_slope);
    if (W.strip_drag)
      for (std::size_t i = 0; i < 3; ++i) c.finite(fmt::format("wing.strip_drag[{}]", i), (*W.strip_drag)[i]);
    if (W.sections.has(column::thickness_ratio))
      for (std::size_t i = 0; i < W.sections.size(); ++i) {
        const double t = W.sections.values(column::thickness_ratio)[i];
        if (!(t >= 0 && t < 1)) c.add(fmt::format("wing.sections.thickness_ratio[{}]", i), t, "a t/c in [0, 1)");
      }
    for (std::size_t i = 0; i < W.lumped_masses.size(); ++i) {
      const auto& m = W.lumped_masses[i];
      c.positive(fmt::format("wing.lumped_masses[{}].mass", i), m.mass);
      if (!(m.span >= 0 && m.span <= W.length * (1 + 1e-9)))
        c.add(fmt::format("wing.lumped_masses[{}].span", i), m.span, fmt::format("in [0, wing.length = {}]", W.length));
    }
    if (W.root != RootCondition::cantilever && !a.fuselage.elastic.present()) c.positive("fuselage.mass", a.fuselage.mass);
    if (W.root == RootCondition::cantilever && a.fuselage.elastic.present())
      c.add("fuselage.elastic", 1, "no elastic fuselage for a cantilevered wing");
  }
  // elastic fuselage (free-free models)
  if (const auto& E = a.fuselage.elastic; E.present()) {
    const auto& t = E.sections;
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t.station[i] > t.station[i - 1]))
        c.add(fmt::format("fuselage.elastic.sections.station[{}]", i), t.station[i], "stations strictly increasing");
    for (const char* col : {column::ei_vertical, column::ei_lateral, column::mass_per_length}) {
      if (!t.has(col)) {
        c.add(fmt::format("fuselage.elastic.sections.{}", col), 0, "a column of the table");
        continue;
      }
      for (std::size_t i = 0; i < t.size(); ++i) c.positive(fmt::format("fuselage.elastic.sections.{}[{}]", col, i), t.values(col)[i]);
    }
    for (const char* col : {column::gj, column::roll_inertia})
      if (t.has(col))
        for (std::size_t i = 0; i < t.size(); ++i)
          c.non_negative(fmt::format("fuselage.elastic.sections.{}[{}]", col, i), t.values(col)[i]);
    const double lo = t.size() ? t.station.front() : 0.0, hi = t.size() ? t.station.back() : 0.0;
    const auto within = fmt::format("within the fuselage stations [{}, {}]", lo, hi);
    for (const auto& [k, v] : {std::pair<const char*, double>{"wing_station", E.wing_station},
                               {"empennage.station", E.empennage_station}, {"crew_station", E.crew_station},
                               {"cg_station", E.cg_station}})
      if (!(v >= lo && v <= hi)) c.add(std::string("fuselage.elastic.") + k, v, within);
    if (t.size() < 2 || !(hi > lo)) c.add("fuselage.elastic.sections", static_cast<double>(t.size()), "at least two stations");
    c.non_negative("fuselage.elastic.empennage.mass", E.empennage_mass);
    c.non_negative("fuselage.elastic.empennage.roll_inertia", E.empennage_roll_inertia);
    c.non_negative("fuselage.elastic.empennage.pitch_inertia", E.empennage_pitch_inertia);
    c.non_negative("fuselage.elastic.empennage.yaw_inertia", E.empennage_yaw_inertia);
    c.non_negative("fuselage.elastic.empennage.horizontal_tail.area", E.tail_area);
    c.non_negative("fuselage.elastic.empennage.horizontal_tail.lift_slope", E.tail_lift_slope);
    const auto& F = a.fuselage;
    for (const auto& [k, v] : {std::pair<const char*, double>{"mass", F.mass}, {"roll_inertia", F.roll_inertia},
                               {"pitch_inertia", F.pitch_inertia}, {"yaw_inertia", F.yaw_inertia},
                               {"cg_x", F.cg_x}, {"cg_z", F.cg_z}})
      if (v != 0.0) c.add(std::string("fuselage.") + k, v, "0 with an elastic fuselage (its beam and empennage carry the mass)");
  }
  // pylon
  const auto& P = a.pylon;
  c.non_negative("pylon.mass", P.mass);
  c.non_negative("pylon.pitch_inertia", P.pitch_inertia);
  c.non_negative("pylon.yaw_inertia", P.yaw_inertia);
  c.non_negative("pylon.roll_inertia", P.roll_inertia);
  c.non_negative("pylon.pitch_spring", P.pitch_spring);
  c.non_negative("pylon.yaw_spring", P.yaw_spring);
  for (const auto& [k, v] : {std::pair<const char*, double>{"x_p", P.x_p}, {"y_p", P.y_p}, {"z_p", P.z_p},
                              {"ca_x", P.ca_x}, {"ca_y", P.ca_y}, {"ca_z", P.ca_z}})
    c.finite(std::string("pylon.") + k, v);
  c.range("pylon.incidence", P.incidence, -30 * kDeg, 30 * kDeg, "rad (+-30 deg, nose up positive)");
  c.non_negative("pylon.vane.area", P.vane.area);
  // fuselage, drive
  c.non_negative("fuselage.mass", a.fuselage.mass);
  c.non_negative("fuselage.roll_inertia", a.fuselage.roll_inertia);
  c.non_negative("fuselage.pitch_inertia", a.fuselage.pitch_inertia);
  c.non_negative("fuselage.yaw_inertia", a.fuselage.yaw_inertia);
  c.non_negative("drive.shaft_inertia", a.drive.shaft_inertia);
  c.non_negative("drive.brake_torque", a.drive.brake_torque);
  return r;
}

}  // namespace ff::model
