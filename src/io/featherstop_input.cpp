// Feather-stop case-file reading (schema in docs/CASE_FILES.md (Feather-stop)).
#include "io/featherstop_input.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "aero/airfoil_set.hpp"
#include "airframe/airframe_modes.hpp"
#include "data/featherstop_inputs.hpp"
#include "io/airfoil_input.hpp"
#include "io/airframe_input.hpp"
#include "io/blade_input.hpp"
#include "io/case_root.hpp"
#include "rotor/special_provisions.hpp"

namespace ff::io {

using namespace ff::featherstop;

// ---------------------------------------------------------------------------------------- the reader

namespace {

rotor::RotorType parse_rotor_type(const std::string& n) {
  for (const auto t : {rotor::RotorType::articulated, rotor::RotorType::offset_hinge, rotor::RotorType::gimballed,
                       rotor::RotorType::hingeless, rotor::RotorType::folding})
    if (rotor::to_string(t) == n) return t;
  return rotor::RotorType::gimballed;
}

struct Reader {
  CaseNode& root;
  std::filesystem::path dir;
  FeatherStopCase c;
  std::optional<rotor::RotorModel> rotor_model;
  bool mast_length_given = false;
  int mast_length_line = 0;
  std::optional<airframe::AirframeModel> airframe_section{};  // the top-level `airframe:`, read once

  // The top-level `airframe:` section as read (none when the case has none).
  const airframe::AirframeModel* airframe() {
    if (!airframe_section && root.has("airframe")) {
      CaseNode an = root.child("airframe");
      airframe_section = read_airframe(an);
    }
    return airframe_section ? &*airframe_section : nullptr;
  }

  const UnitSystem& units() const { return root.units(); }
  // Where a key was typed, for a problem found when the case is assembled.
  InputIssue at(const CaseNode& n, const std::string& key) const {
    const std::string path = key.empty() || n.path().empty() ? n.path() + key : n.path() + "." + key;
    return {root.context().file, n.line_of(key), path, "", ""};
  }
  std::string len_label() const { return units().label(dim::length); }
  // An aircraft property typed in the case as well as in the aircraft file: one value, typed once.
  template <class V>
  static void typed_twice(CaseNode& n, const std::string& key, const std::string& aircraft_key, const V& value) {
    n.problem(key, fmt::format("typed once: {} (the aircraft file) or this key, not both", aircraft_key),
              fmt::format("{} = {} as well", aircraft_key, value));
  }

  // A list of numbers of a given count, or record a problem.
  std::vector<double> numbers_of(CaseNode& n, const std::string& key, Dim d, std::size_t count, bool degrees = false) {
    auto v = n.numbers(key, d, Check::any(), degrees);
    if (v.size() != count) {
      n.problem(key, fmt::format("{} values (one per {})", count, count == 1 ? "item" : "station/mode"),
                fmt::format("{} values", v.size()));
      v.resize(count, 0.0);
    }
    return v;
  }

  // `windmilling` values (collective only) are left 0 and their indices listed for the assembly (eq. 134).
  rotor::CollectiveSchedule schedule(CaseNode& n, const std::string& value_key, const std::string& column,
                                     double scale, bool degrees, std::vector<std::size_t>* windmilling) {
    // constant: `value_key: x`; ramp: {t1, t2, from, to}; table: {columns: [time, column], rows}
    const auto type = n.choice_or("type", {"constant", "ramp", "table"}, "constant");
    std::size_t index = 0;
    auto value_of = [&](const std::string& key) -> double {
      const auto t = n.optional_text(key);
      const std::size_t i = index++;
      if (t && *t == "windmilling" && windmilling) {
        windmilling->push_back(i);
        return 0.0;
      }
      const double v = n.number(key, dim::none);
      return (degrees ? v * kDegToRad : v) * scale;
    };
    if (type == "constant") return rotor::CollectiveSchedule::constant(value_of(value_key));
    if (type == "ramp") {
      const double t1 = n.number("t1", dim::time, Check::non_negative());
      const double t2 = n.number("t2", dim::time, Check::non_negative());
      const double from = value_of("from" + std::string(degrees ? "_deg" : "_rpm"));  // index 0
      const double to = value_of("to" + std::string(degrees ? "_deg" : "_rpm"));      // index 1
      if (!(t2 > t1)) {
        n.problem("t2", "t2 > t1", fmt::format("t1 = {}, t2 = {}", t1, t2));
        return rotor::CollectiveSchedule::constant(from);
      }
      return rotor::CollectiveSchedule::linear_ramp(t1, from, t2, to);
    }
    const auto t = n.table("table", {{"time", dim::time, true, Check::non_negative()},
                                     {column, dim::none, true, Check::any(), degrees}});
    if (!t.has("time") || !t.has(column) || t.rows() == 0) return rotor::CollectiveSchedule::constant(0.0);
    std::vector<double> v = t.at(column);
    for (double& x : v) x *= scale;
    for (std::size_t i = 1; i < t.rows(); ++i)
      if (!(t.at("time")[i] > t.at("time")[i - 1])) {
        root.context().diagnostics.add({root.context().file, t.row_lines[i],
                                        fmt::format("{}.table.rows[{}][time]", n.path(), i), "times strictly increasing",
                                        fmt::format("{} after {}", t.at("time")[i], t.at("time")[i - 1])});
        return rotor::CollectiveSchedule::constant(v.front());
      }
    return rotor::CollectiveSchedule(t.at("time"), v);
  }

  // ---------------------------------------------------------------------------------- rotor
  void read_rotor_part(CaseNode& f) {
    auto& R = c.inputs.given.rotor;
    if (!root.has("rotor")) {
      f.mark_used("rotor");
      f.problem("", "a top-level `rotor:` section (the blade of the feather-stop model)", "none");
      return;
    }
    {
      CaseNode rn = root.child("rotor");
      rotor_model = read_rotor(rn);
    }
    const auto& rm = *rotor_model;
    R.blade_count = rm.blade_count;
    R.radius = rm.blade.table.tip_radius;
    R.precone = rm.precone;
    if (rm.blade.table.radius.empty() || !(R.radius > 0.0)) {
      f.mark_used("rotor");
      return;
    }

    CaseNode r = f.child("rotor");
    R.mast_length = r.number_or("mast_length", dim::length, 0.0, Check::non_negative());
    mast_length_given = r.has("mast_length");
    mast_length_line = r.line_of("mast_length");
    if (r.has("load_station_radius")) {  // a load station of every blade (a fold hinge): bladeK_station_* channels
      R.load_station_radius = r.number("load_station_radius", dim::length, Check::non_negative());
      if (!(R.load_station_radius < R.radius))
        r.problem("load_station_radius", fmt::format("< the rotor radius {:g}", root.units().from_si(R.radius, dim::length)),
                  fmt::format("{:g}", root.units().from_si(R.load_station_radius, dim::length)));
    }
    // the blade's aerodynamic centre: the aircraft's rotor.ac_offset; this key is read for older case files
    double ac = rm.ac_offset.value_or(0.0);
    if (r.has("ac_offset")) {
      ac = r.number("ac_offset", dim::length);
      if (rm.ac_offset) typed_twice(r, "ac_offset", "rotor.ac_offset", units().from_si(*rm.ac_offset, dim::length));
    }
    const double root_r = rm.blade.root.radius;
    if (r.has("strip_radii")) {
      if (r.has("strip_count")) r.problem("strip_count", "either strip_count or strip_radii, not both", "both");
      auto radii = r.numbers("strip_radii", dim::length, Check::positive());
      bool ok = !radii.empty();
      for (std::size_t k = 0; k < radii.size(); ++k)
        if ((k > 0 && !(radii[k] > radii[k - 1])) || radii[k] <= root_r || radii[k] >= R.radius) ok = false;
      if (!ok) {
        r.problem("strip_radii", fmt::format("radii strictly increasing between the root ({} {}) and the tip ({} {})",
                                             units().from_si(root_r, dim::length), len_label(),
                                             units().from_si(R.radius, dim::length), len_label()),
                  fmt::format("{} values", radii.size()));
      } else {
        c.inputs.strip_radii = radii;
      }
    } else {
      c.inputs.strip_count = r.integer_or("strip_count", 10, 1, 100);
    }
    c.inputs.ac_offset = ac;
    c.inputs.strips_at = at(r, "strip_count");
    c.inputs.rotor = rm;

    // airfoils: the top-level `airfoils:` list, else one bundled table over the report's four ranges
    if (root.has("airfoils")) {
      if (r.has("airfoil")) r.problem("airfoil", "either a top-level airfoils: list or featherstop.rotor.airfoil", "both");
      if (rm.airfoil) {
        CaseNode rn = root.child("rotor");
        rn.problem("airfoil", "either a top-level airfoils: list or rotor.airfoil", "both");
      }
      try {
        auto list = read_airfoils(root, dir, R.radius);
        c.inputs.airfoils = std::move(list.airfoils);
        c.inputs.airfoils_at = std::move(list.at);
      } catch (const InputError&) {
        // recorded in the diagnostics already
      }
    } else {
      // the aircraft's rotor.airfoil; this key is read for older case files
      std::string name = rm.airfoil.value_or("report_fig11");
      if (r.has("airfoil")) {
        name = r.choice("airfoil", aero::bundled_airfoil_names());
        if (rm.airfoil) typed_twice(r, "airfoil", "rotor.airfoil", *rm.airfoil);
      }
      try {
        R.airfoils = std::make_shared<const aero::AirfoilSet>(aero::report_thickness_layout(aero::bundled_airfoil(name)));
      } catch (const std::exception& e) {
        r.problem("airfoil", "a readable bundled airfoil table", e.what());
      }
    }
    if (auto pd = r.optional_child("pitch_damping")) {
      R.pitch_damping.enabled = pd->flag_or("enabled", true);
      R.pitch_damping.stall_deg = pd->number_or("stall_deg", dim::none, 12.0, Check::in_range(0, 90));
      R.pitch_damping.zero_deg = pd->number_or("zero_deg", dim::none, 20.0, Check::in_range(0, 180));
      if (!(R.pitch_damping.zero_deg > R.pitch_damping.stall_deg))
        pd->problem("zero_deg", "zero_deg > stall_deg", fmt::format("{} <= {}", R.pitch_damping.zero_deg,
                                                                   R.pitch_damping.stall_deg));
    }
    R.torsion_frequency = r.number_or("torsion_frequency_hz", dim::none, 0.0, Check::non_negative()) * 2.0 * kPi;
    R.inflow = r.choice_or("inflow", {"none", "momentum"}, "none") == "momentum" ? InflowModel::momentum
                                                                                 : InflowModel::none;

    // flapping (Table II)
    const bool gimballed = rm.type == rotor::RotorType::gimballed;
    const auto flapping = r.choice_or("flapping", {"gimbal", "rigid_hub"}, gimballed ? "gimbal" : "rigid_hub");
    R.flapping = flapping == "gimbal" ? FlappingModel::gimbal : FlappingModel::rigid_hub;
    if (R.flapping == FlappingModel::gimbal && R.blade_count < 3)
      r.problem("flapping", "a gimbal with at least 3 blades (tip-path-plane coordinates)",
                fmt::format("{} blades", R.blade_count));
    read_gimbal(r);
    read_blade_modes(r);
    if (auto bs = r.optional_child("blade_flap_stops")) {
      R.blade_flap_stops.enabled = true;
      R.blade_flap_stops.hinge_radius = bs->number_or("hinge_radius", dim::length, rm.blade.root.radius,
                                                      Check::non_negative());
      R.blade_flap_stops.stops = read_stops(*bs);
    }
  }

  rotor::FlappingStops read_stops(CaseNode& s) {
    rotor::FlappingStops st;
    st.lower = s.angle_deg("lower_deg", Check::in_range(-90, 90));
    st.upper = s.angle_deg("upper_deg", Check::in_range(-90, 90));
    st.stiffness = s.number("stiffness", dim::moment, Check::positive());
    if (!(st.upper > st.lower)) s.problem("upper_deg", "upper_deg > lower_deg", "upper_deg <= lower_deg");
    return st;
  }

  void read_gimbal(CaseNode& r) {
    auto& G = c.inputs.given.rotor.gimbal;
    const double k_default = rotor_model ? rotor_model->hub_restraint : 0.0;
    G.restraint = rotor::HubRestraint(k_default, k_default);
    if (r.has("hub_restraint")) {
      CaseNode h = r.child("hub_restraint");
      if (h.has("table")) {
        const auto t = h.table("table", {{"rotor_speed_rpm", dim::none, true, Check::non_negative()},
                                         {"k_a", dim::moment, true, Check::non_negative()},
                                         {"k_b", dim::moment, true, Check::non_negative()}});
        if (t.rows() > 0 && t.has("rotor_speed_rpm") && t.has("k_a") && t.has("k_b")) {
          std::vector<double> w = t.at("rotor_speed_rpm");
          for (double& x : w) x *= kRpmToRadPerSec;
          try {
            G.restraint = rotor::HubRestraint(w, t.at("k_a"), t.at("k_b"));
          } catch (const std::invalid_argument& e) {
            h.problem("table", "rotor speeds strictly increasing", e.what());
          }
        }
      } else {
        const double ka = h.number("k_a", dim::moment, Check::non_negative());
        const double kb = h.number_or("k_b", dim::moment, ka, Check::non_negative());
        G.restraint = rotor::HubRestraint(ka, kb);
      }
    }
    G.damping = r.number_or("gimbal_damping", dim::moment * dim::time, 0.0, Check::non_negative());
    // the gimbal's stops: the aircraft's rotor.flapping_stops; this key is read for older case files
    if (rotor_model && rotor_model->flapping_stops) {
      G.has_stops = true;
      G.stops = *rotor_model->flapping_stops;
    }
    if (auto s = r.optional_child("stops")) {
      if (G.has_stops) typed_twice(r, "stops", "rotor.flapping_stops", "a map");
      G.has_stops = true;
      G.stops = read_stops(*s);
    }
    if (auto l = r.optional_child("lockout")) {
      G.lockout.locked_from_start = l->flag_or("locked", false);
      G.lockout.at_time = l->number_or("at_time", dim::time, -1.0, Check::non_negative());
      G.lockout.below_rotor_speed =
          l->has("below_rpm") ? l->number("below_rpm", dim::none, Check::non_negative()) * kRpmToRadPerSec : -1.0;
    }
  }

  void read_blade_modes(CaseNode& r) {
    auto& BM = c.inputs.given.rotor.blade_modes;
    c.blade_mode_source = "none";
    auto bn = r.optional_child("blade_modes");
    if (!bn) return;
    const auto source = bn->choice("source", {"computed", "table", "none"});
    c.blade_mode_source = source;
    BM.coupling = bn->choice_or("coupling", {"multiblade", "individual"}, "multiblade") == "individual"
                      ? BladeModeCoupling::individual
                      : BladeModeCoupling::multiblade;
    const double tau = bn->number_or("damping_ratio", dim::none, 0.0, Check::in_range(0, 1));
    if (source == "none") return;
    BM.reference_rotor_speed = bn->number("rotor_speed_rpm", dim::none, Check::non_negative()) * kRpmToRadPerSec;
    // the strips the assembly makes (table modes give one value per strip)
    const std::size_t strips = c.inputs.rotor ? (c.inputs.strip_radii.empty() ? static_cast<std::size_t>(c.inputs.strip_count)
                                                                            : c.inputs.strip_radii.size())
                                             : 0;
    if (source == "table") {
      for (auto& m : bn->list("modes")) {
        BladeMode mode;
        mode.name = m.text("name");
        mode.kind = m.choice("kind", {"collective", "cyclic"}) == "cyclic" ? BladeModeKind::cyclic
                                                                           : BladeModeKind::collective;
        mode.frequency = m.number("frequency_hz", dim::none, Check::positive()) * 2.0 * kPi;
        mode.damping_ratio = m.number_or("damping_ratio", dim::none, tau, Check::in_range(0, 1));
        mode.flap = m.has("flap") ? numbers_of(m, "flap", dim::length, strips) : std::vector<double>(strips, 0.0);
        mode.lag = m.has("lag") ? numbers_of(m, "lag", dim::length, strips) : std::vector<double>(strips, 0.0);
        mode.torsion = m.has("torsion_deg") ? numbers_of(m, "torsion_deg", dim::none, strips, true)
                                            : std::vector<double>(strips, 0.0);
        m.mark_used("flap");
        m.mark_used("lag");
        m.mark_used("torsion_deg");
        BM.modes.push_back(std::move(mode));
      }
      return;
    }
    // computed by the blade modes analysis (Table I root conditions per set)
    const double collective = bn->angle_deg_or("collective_deg", 0.0, Check::in_range(-90, 90));
    const int n_coll = bn->integer_or("collective_modes", 2, 0, 20);
    const int n_cyc = bn->integer_or("cyclic_modes", 2, 0, 20);
    const auto solver = bn->choice_or("solver", {"myklestad", "finite_element"}, "myklestad");
    // Table I row for the modes: the rotor's own type, or another (a locked gimbal clamps cyclic flap:
    // `hingeless`)
    const auto type_name = bn->choice_or("root_conditions_of", rotor::rotor_type_names(),
                                         rotor_model ? rotor::to_string(rotor_model->type) : "gimballed");
    assembly::FeatherStopInputs::ComputedBladeModes request;
    auto& opt = request.options;
    opt.segments = bn->integer_or("segments", 40, 4, 400);
    opt.root_conditions_of = rotor::RotorType::gimballed;
    for (const auto& n : rotor::rotor_type_names())
      if (n == type_name) opt.root_conditions_of = parse_rotor_type(n);
    opt.rotor_speed = BM.reference_rotor_speed;
    opt.collective = collective;
    opt.collective_modes = n_coll;
    opt.cyclic_modes = n_cyc;
    opt.solver = solver == "finite_element" ? assembly::BladeSolver::finite_element : assembly::BladeSolver::myklestad;
    opt.damping_ratio = tau;
    request.at = at(*bn, "source");
    if (c.inputs.rotor) c.inputs.blade_modes = request;
  }

  // -------------------------------------------------------------------------- speed and controls
  void read_speed(CaseNode& f) {
    auto& S = c.inputs.given.rotor.speed;
    CaseNode s = f.child("speed");
    S.mode = s.choice_or("mode", {"prescribed", "free"}, "prescribed") == "free" ? RotorSpeedMode::free
                                                                                 : RotorSpeedMode::prescribed;
    S.schedule = schedule(s, "rpm", "rpm", kRpmToRadPerSec, false, nullptr);
    // drive-train hardware: the aircraft's top-level drive: (shaft inertia, maximum engine torque, brake torque);
    // its keys under speed.drive are read for older case files. The operating schedule is typed here.
    auto& D = S.drive;
    auto hw = root.optional_child("drive");
    if (hw) {
      const auto train = read_drive(*hw);
      D.shaft_inertia = train.shaft_inertia;
      D.max_engine_torque = train.max_engine_torque;
      D.brake_torque = train.brake_torque;
    }
    const auto hardware = [&](CaseNode& d, const char* key, Dim dm, double& v, Check chk) {
      if (!d.has(key)) return;
      v = d.number(key, dm, chk);
      if (hw && hw->has(key)) typed_twice(d, key, std::string("drive.") + key, units().from_si(hw->number(key, dm), dm));
    };
    if (auto d = s.optional_child("drive")) {
      hardware(*d, "shaft_inertia", dim::mass_moment_of_inertia, D.shaft_inertia, Check::positive());
      D.engine_torque = d->number_or("engine_torque", dim::moment, 0.0, Check::non_negative());
      D.governor_gain = d->number_or("governor_gain", dim::moment * dim::time, 0.0, Check::non_negative());
      D.governed_speed = d->number_or("governed_rpm", dim::none, 0.0, Check::non_negative()) * kRpmToRadPerSec;
      hardware(*d, "max_engine_torque", dim::moment, D.max_engine_torque, Check::positive());
      D.clutch_release_time = d->number_or("clutch_release_time", dim::time, 1e300, Check::non_negative());
      D.brake_time = d->number_or("brake_time", dim::time, 1e300, Check::non_negative());
      hardware(*d, "brake_torque", dim::moment, D.brake_torque, Check::non_negative());
      D.brake_smoothing_speed =
          d->number_or("brake_smoothing_rpm", dim::none, 0.05 / kRpmToRadPerSec, Check::positive()) * kRpmToRadPerSec;
    }
    if (S.mode == RotorSpeedMode::free && !(D.shaft_inertia > 0.0))
      s.problem("drive", "a shaft inertia > 0 for mode: free (the aircraft's drive.shaft_inertia)", "none");
  }

  void read_controls(CaseNode& f) {
    auto& C = c.inputs.given.rotor.controls;
    CaseNode k = f.child("controls");
    // eq. 134 at the initial rotor speed (the assembly computes it)
    const double omega0 = k.has("windmilling_rpm")
                              ? k.number("windmilling_rpm", dim::none, Check::positive()) * kRpmToRadPerSec
                              : c.inputs.given.rotor.speed.schedule.value(0.0);
    CaseNode col = k.child("collective");
    C.collective = schedule(col, "value_deg", "collective_deg", 1.0, true, &c.inputs.windmilling_values);
    c.inputs.windmilling_rotor_speed = omega0;
    if (!c.inputs.windmilling_values.empty() && !(omega0 > 0.0))
      col.problem("type", "an initial rotor speed > 0 (or controls.windmilling_rpm) for the eq. 134 windmilling collective",
                  "0");
    C.lateral_cyclic = k.angle_deg_or("lateral_cyclic_deg", 0.0, Check::in_range(-30, 30));
    C.longitudinal_cyclic = k.angle_deg_or("longitudinal_cyclic_deg", 0.0, Check::in_range(-30, 30));
    // delta-3 is a hub property: rotor.delta3_deg (the aircraft); featherstop.controls.delta3_deg is kept
    // for older case files, and giving both is an error (one value)
    const double hub_delta3 = rotor_model ? rotor_model->delta3 : 0.0;
    if (k.has("delta3_deg")) {
      C.delta3 = k.angle_deg_or("delta3_deg", 0.0, Check::in_range(-75, 75));
      if (hub_delta3 != 0.0)
        k.problem("delta3_deg", "delta-3 typed once: rotor.delta3_deg (the hub) or this key, not both",
                  fmt::format("rotor.delta3_deg = {:.6g} deg as well", hub_delta3 / kDegToRad));
    } else {
      C.delta3 = hub_delta3;
    }
  }

  // ------------------------------------------------------------------------------------ flight
  void read_flight(CaseNode& f) {
    auto& F = c.inputs.given.flight;
    CaseNode n = f.child("flight");
    const double scale = n.number_or("velocity_scale", dim::none, 1.0, Check::positive());
    if (n.has("airspeed") == n.has("airspeed_kt")) {
      n.mark_used("airspeed");
      n.mark_used("airspeed_kt");
      n.problem("airspeed", "exactly one of airspeed (a velocity) or airspeed_kt (knots)",
                n.has("airspeed") ? "both" : "neither");
    } else if (n.has("airspeed")) {
      F.airspeed = scale * n.number("airspeed", dim::velocity, Check::non_negative());
    } else {
      F.airspeed = scale * n.number("airspeed_kt", dim::none, Check::non_negative()) * kMetresPerKnot;
    }
    if (n.has("altitude")) {  // density and speed of sound from the standard atmosphere (the assembly)
      if (n.has("density")) n.problem("density", "either density or altitude, not both", "both");
      const double h = n.number("altitude", dim::length);
      if (h < -500.0 || h > 11000.0)
        n.problem("altitude", "an altitude in the troposphere model's range, -500 m to 11 km",
                  fmt::format("{} m", h));
      c.inputs.altitude = std::clamp(h, -500.0, 11000.0);
    } else {
      F.density = n.number("density", dim::density, Check::non_negative());
    }
    c.inputs.speed_of_sound_given = n.has("speed_of_sound");
    F.speed_of_sound = n.number_or("speed_of_sound", dim::velocity, 340.294, Check::positive());
    F.wing_angle_of_attack = n.angle_deg_or("wing_alpha_deg", 0.0, Check::in_range(-30, 30));
    F.gravity = n.flag_or("gravity", false) ? kStandardGravity : 0.0;
    c.load_factor = n.number_or("load_factor", dim::none, 1.0, Check::in_range(0.05, 10));
    c.load_factor_at = at(n, "load_factor");
  }

  void read_interference(CaseNode& f) {
    auto& I = c.inputs.given.interference;
    auto n = f.optional_child("interference");
    if (!n) return;
    I.enabled = n->flag_or("enabled", true);
    I.placement.span_offset = n->number_or("span_offset", dim::length, 0.0);
    I.placement.angle_of_attack = c.inputs.given.flight.wing_angle_of_attack;
    const auto* af = airframe();
    if (!af) {  // no aircraft wing: the geometry typed here
      I.section.chord = n->number("wing_chord", dim::length, Check::positive());
      I.section.thickness_ratio = n->number_or("thickness_ratio", dim::none, 0.0, Check::in_range(0, 0.99));
      I.placement.le_to_conversion_axis = n->number("le_to_conversion_axis", dim::length, Check::non_negative());
      I.placement.sweep = n->angle_deg_or("sweep_deg", 0.0, Check::in_range(-60, 60));
      return;
    }
    // the airframe wing's tip section (assembly::wing_interference); each key typed here overrides its value
    assembly::FeatherStopInputs::WingInterference W{*af, n->has("wing_chord"), n->has("thickness_ratio"),
                                                    n->has("le_to_conversion_axis"), n->has("sweep_deg"), at(*n, "")};
    if (W.chord_given) I.section.chord = n->number("wing_chord", dim::length, Check::positive());
    if (W.thickness_ratio_given)
      I.section.thickness_ratio = n->number("thickness_ratio", dim::none, Check::in_range(0, 0.99));
    if (W.le_to_conversion_axis_given)
      I.placement.le_to_conversion_axis = n->number("le_to_conversion_axis", dim::length, Check::non_negative());
    if (W.sweep_given) I.placement.sweep = n->angle_deg_or("sweep_deg", 0.0, Check::in_range(-60, 60));
    W.span_offset_given = n->has("span_offset");
    c.inputs.interference_from_wing = std::move(W);
  }

  // ------------------------------------------------------------------------------- wing-pylon
  void read_wing_strip_sections(CaseNode& w) {
    CaseNode s = w.child("wing_strips");
    assembly::WingStripSections ws;
    auto& sec = ws.section;
    // the chords default to the airframe wing's (assembly); without one they are typed here
    ws.chord_given = s.has("chord") || !airframe();
    if (ws.chord_given) sec.chord = s.number("chord", dim::length, Check::positive());
    ws.tip_chord_given = s.has("tip_chord") || ws.chord_given;
    if (ws.tip_chord_given) ws.tip_chord = s.number_or("tip_chord", dim::length, sec.chord, Check::positive());
    ws.at = at(s, "chord");
    // lift slope, drag and aerodynamic centre: the airframe wing's strip_* (aircraft.yaml); these keys are read
    // for older case files (the assembly takes each one not typed here from the wing)
    const auto* af = airframe();
    ws.lift_slope_given = s.has("lift_slope");
    ws.drag_given = s.has("drag");
    ws.ac_offset_given = s.has("ac_offset");
    if (af && ws.lift_slope_given && af->strip_lift_slope)
      typed_twice(s, "lift_slope", "airframe.wing.strip_lift_slope", *af->strip_lift_slope);
    if (af && ws.drag_given && af->strip_drag) typed_twice(s, "drag", "airframe.wing.strip_drag", "a list");
    if (af && ws.ac_offset_given && af->strip_ac_offset)
      typed_twice(s, "ac_offset", "airframe.wing.strip_ac_offset", units().from_si(*af->strip_ac_offset, dim::length));
    sec.lift_slope = s.number_or("lift_slope", dim::none, 2.0 * kPi, Check::positive());
    if (s.has("drag")) {
      const auto d = numbers_of(s, "drag", dim::none, 3);
      sec.drag_b1 = d[0];
      sec.drag_b2 = d[1];
      sec.drag_b3 = d[2];
    }
    sec.ac_ahead_of_elastic_axis = s.number_or("ac_offset", dim::length, 0.0);
    sec.elastic_axis_to_strip = s.number_or("elastic_axis_to_strip", dim::length, 0.0);
    c.inputs.wing_strips = ws;
  }

  void read_wing_pylon(CaseNode& f) {
    auto& WP = c.inputs.given.wing_pylon;
    auto& P = c.inputs;
    c.wing_mode_source = "none";
    auto w = f.optional_child("wing_pylon");
    if (!w) return;
    const auto source = w->choice("source", {"computed", "pylon_only", "table", "none"});
    c.wing_mode_source = source;
    WP.conversion_angle = w->angle_deg_or("conversion_angle_deg", 0.0, Check::in_range(0, 90));
    if (source == "none") return;
    P.conversion_axis_point = true;
    bool strips_known = false;  // strip stations to put wing_strips on (table with strip_span, or computed)
    if (source == "computed") {
      if (!root.has("airframe")) {
        w->problem("source", "a top-level `airframe:` section for source: computed", "none");
        return;
      }
      assembly::FeatherStopInputs::ComputedWingModes cm;
      cm.airframe = *airframe();
      // one mast: the airframe's hub.mast_length, unless featherstop.rotor.mast_length says the same
      const double zh = cm.airframe.hub.mast_length;
      if (!mast_length_given) {
        c.inputs.given.rotor.mast_length = zh;
      } else if (std::abs(c.inputs.given.rotor.mast_length - zh) > 1e-9 * std::max(zh, 1e-3)) {
        root.context().diagnostics.add(
            {root.context().file, mast_length_line, "featherstop.rotor.mast_length",
             fmt::format("the airframe's hub.mast_length ({} {}), or no mast_length here",
                         units().from_si(zh, dim::length), len_label()),
             fmt::format("{} {}", units().from_si(c.inputs.given.rotor.mast_length, dim::length), len_label())});
      }
      const auto blades = w->choice_or("blades_in", {"rotor", "pylon", "none"}, "rotor");
      cm.blades_in = blades == "rotor"   ? assembly::BladeMassPolicy::rotor
                     : blades == "pylon" ? assembly::BladeMassPolicy::pylon
                                         : assembly::BladeMassPolicy::none;
      cm.options.mode_count = w->integer_or("mode_count", 4, 1, 30);
      cm.options.element_count = w->integer_or("element_count", 20, 2, 400);
      cm.options.conversion_angles = {WP.conversion_angle};
      if (w->has("rigid_body_modes")) {  // kept ahead of the mode_count elastic modes (free-free symmetric airframes)
        for (const auto& r : w->choice_list("rigid_body_modes", {"plunge", "pitch"}))
          (r == "plunge" ? cm.options.rigid_plunge : cm.options.rigid_pitch) = true;
        cm.rigid_body_at = at(*w, "rigid_body_modes");
        if ((cm.options.rigid_plunge || cm.options.rigid_pitch) &&
            cm.airframe.root != airframe::RootCondition::free_free_symmetric)
          w->problem("rigid_body_modes", "a free_free_symmetric airframe (airframe.wing.root) for rigid-body modes",
                     "another wing root");
      }
      cm.blades_in_at = at(*w, "blades_in");
      cm.source_at = at(*w, "source");
      P.computed_wing_modes = std::move(cm);
      strips_known = true;
    } else if (source == "pylon_only") {
      CaseNode p = w->child("pylon_only");
      airframe::PylonOnlyInput in;
      in.pitch_frequency = p.number_or("pitch_frequency_hz", dim::none, 0.0, Check::non_negative()) * 2.0 * kPi;
      in.yaw_frequency = p.number_or("yaw_frequency_hz", dim::none, 0.0, Check::non_negative()) * 2.0 * kPi;
      in.pylon_mass = p.number("pylon_mass", dim::mass, Check::positive());
      in.pylon_inertia = p.number("pylon_inertia", dim::mass_moment_of_inertia, Check::positive());
      in.hub_mass = p.number_or("hub_mass", dim::mass, 0.0, Check::non_negative());
      in.cg_to_hub = p.number("cg_to_hub", dim::length, Check::positive());
      in.mast_length = c.inputs.given.rotor.mast_length;
      in.conversion_angle = WP.conversion_angle;
      if (!(in.mast_length > 0.0)) p.problem("cg_to_hub", "featherstop.rotor.mast_length > 0 for pylon_only modes", "0");
      if (!(in.pitch_frequency > 0.0) && !(in.yaw_frequency > 0.0))
        p.problem("pitch_frequency_hz", "a pitch or yaw frequency > 0", "neither");
      P.pylon_only = in;
      P.pylon_only_at = at(p, "pitch_frequency_hz");
    } else {  // table
      auto& span = P.strip_span;
      if (w->has("strip_span")) {
        span = w->numbers("strip_span", dim::length, Check::non_negative());
        P.strip_length = numbers_of(*w, "strip_length", dim::length, span.size());
        if (w->has("strip_mass"))
          P.strip_mass = numbers_of(*w, "strip_mass", dim::mass, span.size());
        else
          w->mark_used("strip_mass");
        strips_known = !span.empty();
      } else {
        w->mark_used("strip_length");
        w->mark_used("strip_mass");
      }
      for (auto& m : w->list("modes")) {
        airframe::AirframeMode mode;
        mode.name = m.text("name");
        mode.frequency = m.number("frequency_hz", dim::none, Check::positive()) * 2.0 * kPi;
        mode.generalized_mass = m.number("generalized_mass", dim::mass, Check::positive());
        mode.generalized_mass_eq95 = mode.generalized_mass;
        CaseNode ca = m.child("ca");
        mode.ca.phi_x = ca.number_or("phi_x", dim::none, 0.0);
        mode.ca.phi_y = ca.number_or("phi_y", dim::none, 0.0);
        mode.ca.phi_z = ca.number_or("phi_z", dim::none, 0.0);
        mode.ca.phi_psi = ca.number_or("phi_psi", dim::none / dim::length, 0.0);
        mode.ca.phi_theta = ca.number_or("phi_theta", dim::none / dim::length, 0.0);
        if (!span.empty()) {
          CaseNode sd = m.child("strips");
          mode.strips.phi_x = sd.has("phi_x") ? numbers_of(sd, "phi_x", dim::none, span.size()) : std::vector<double>(span.size());
          mode.strips.phi_z = sd.has("phi_z") ? numbers_of(sd, "phi_z", dim::none, span.size()) : std::vector<double>(span.size());
          mode.strips.phi_theta = sd.has("phi_theta") ? numbers_of(sd, "phi_theta", dim::none / dim::length, span.size())
                                                      : std::vector<double>(span.size());
          sd.mark_used("phi_x");
          sd.mark_used("phi_z");
          sd.mark_used("phi_theta");
        } else {
          m.mark_used("strips");
        }
        WP.gravity_generalized_force.push_back(m.number_or("gravity_force", dim::mass, 0.0));
        WP.modes.push_back(std::move(mode));
      }
    }
    // damping ratio: one value for all or one per mode (checked against the modes when assembled)
    if (w->has("damping_ratio")) P.damping_ratio = w->numbers("damping_ratio", dim::none, Check::in_range(0, 1));
    P.damping_ratio_at = at(*w, "damping_ratio");
    if (w->has("wing_strips") && strips_known)
      read_wing_strip_sections(*w);
    else
      w->mark_used("wing_strips");
    read_response_points(*w);
  }

  void read_response_points(CaseNode& w) {
    if (!w.has("response_points")) return;
    using Request = assembly::ResponsePointRequest;
    for (auto& p : w.list("response_points")) {
      Request rp;
      rp.name = p.text("name");
      const auto on = p.choice("on", {"pylon", "wing", "table", "crew_station", "fuselage_cg"});
      rp.on_at = at(p, "on");
      if (on == "crew_station" || on == "fuselage_cg") {
        rp.on = on == "crew_station" ? Request::On::crew_station : Request::On::fuselage_cg;
      } else if (on == "pylon") {
        rp.on = Request::On::pylon;
        const auto o = numbers_of(p, "offset", dim::length, 3);
        rp.offset = {o[0], o[1], o[2]};
      } else if (on == "wing") {
        rp.on = Request::On::wing;
        rp.span = p.number("span", dim::length, Check::non_negative());
        rp.span_at = at(p, "span");
      } else {
        rp.on = Request::On::table;
        rp.phi_x = p.numbers("phi_x", dim::none);
        rp.phi_y = p.numbers("phi_y", dim::none);
        rp.phi_z = p.numbers("phi_z", dim::none);
        rp.phi_x_at = at(p, "phi_x");
        rp.phi_y_at = at(p, "phi_y");
        rp.phi_z_at = at(p, "phi_z");
      }
      c.inputs.response_points.push_back(std::move(rp));
    }
  }

  // --------------------------------------------------------------- excitation (eqs. 142-152)
  featherstop::SweptHarmonic read_harmonic(CaseNode& h) {
    featherstop::SweptHarmonic r;
    r.amplitude = h.angle_deg_or("amplitude_deg", 0.0, Check::in_range(-30, 30));
    r.frequency = h.number_or("frequency_hz", dim::none, 0.0, Check::non_negative()) * 2.0 * kPi;
    r.sweep_rate = h.number_or("sweep_rate_hz_per_s", dim::none, 0.0) * 2.0 * kPi;
    return r;
  }
  featherstop::SweepPhase read_phase(CaseNode& n) {
    return n.choice_or("phase", {"integrated", "literal"}, "integrated") == "literal" ? featherstop::SweepPhase::literal
                                                                                     : featherstop::SweepPhase::integrated;
  }
  featherstop::GustComponent read_gust_component(CaseNode& g) {
    featherstop::GustComponent r;
    const auto shape = g.choice("shape", {"sinusoidal", "one_minus_cosine", "sharp_edged"});
    r.amplitude = g.number("amplitude", dim::velocity);
    r.start_time = g.number_or("start_time", dim::time, 0.0, Check::non_negative());
    if (shape == "sinusoidal") {
      r.shape = featherstop::GustProfile::sinusoidal;
      r.frequency = g.number("frequency_hz", dim::none, Check::positive()) * 2.0 * kPi;
    } else if (shape == "one_minus_cosine") {
      r.shape = featherstop::GustProfile::one_minus_cosine;
      r.length = g.number("length", dim::length, Check::positive());
      if (!(c.inputs.given.flight.airspeed > 0.0))
        g.problem("shape", "a flight airspeed > 0 for a 1-cosine gust (it lasts length / airspeed)", "airspeed 0");
    } else {
      r.shape = featherstop::GustProfile::sharp_edged;
    }
    return r;
  }
  void read_excitation(CaseNode& f) {
    auto n = f.optional_child("excitation");
    if (!n) return;
    auto& X = c.inputs.given.excitation;
    if (auto g = n->optional_child("gust")) {
      if (auto h = g->optional_child("head_on")) X.gust.head_on = read_gust_component(*h);
      if (auto v = g->optional_child("vertical")) X.gust.vertical = read_gust_component(*v);
    }
    if (auto k = n->optional_child("cyclic")) {
      X.cyclic.start_time = k->number_or("start_time", dim::time, 0.0, Check::non_negative());
      X.cyclic.phase = read_phase(*k);
      if (auto h = k->optional_child("lateral_cos")) X.cyclic.lateral_cos = read_harmonic(*h);
      if (auto h = k->optional_child("lateral_sin")) X.cyclic.lateral_sin = read_harmonic(*h);
      if (auto h = k->optional_child("longitudinal_cos")) X.cyclic.longitudinal_cos = read_harmonic(*h);
      if (auto h = k->optional_child("longitudinal_sin")) X.cyclic.longitudinal_sin = read_harmonic(*h);
    }
    if (auto v = n->optional_child("vane")) {
      auto& V = X.vane;
      V.area = v->number("area", dim::area, Check::positive());
      V.lift_slope = v->number_or("lift_slope", dim::none, 2.0 * kPi, Check::positive());
      V.steady_incidence = v->angle_deg_or("steady_incidence_deg", 0.0, Check::in_range(-30, 30));
      V.start_time = v->number_or("start_time", dim::time, 0.0, Check::non_negative());
      V.phase = read_phase(*v);
      if (auto h = v->optional_child("oscillation")) V.oscillation = read_harmonic(*h);
      const auto o = numbers_of(*v, "offset", dim::length, 3);
      c.inputs.vane_offset = std::array<double, 3>{o[0], o[1], o[2]};
      c.inputs.vane_at = at(*v, "offset");
    }
  }

  // ----------------------------------------------------------------------------------------- run
  void read_run(CaseNode& f) {
    auto& O = c.options;
    CaseNode r = f.child("run");
    O.end_time = r.number("end_time", dim::time, Check::positive());
    O.sample_rate = r.number_or("sample_rate", dim::frequency, 1000.0, Check::positive());
    O.loads_sample_rate = r.number_or("loads_sample_rate", dim::frequency, 0.0, Check::non_negative());
    O.loads_evaluation_rate = r.number_or("loads_evaluation_rate", dim::frequency, 0.0, Check::non_negative());
    // every sample is kept in memory: end_time x sample_rate bounded (1e308 s would overflow the count)
    if (const double n = O.end_time * O.sample_rate; !(n <= kMaxSamples))
      r.problem("end_time", fmt::format("end_time x sample_rate at most {:.0e} samples", kMaxSamples), fmt::format("{:.3g} samples", n));
    const auto integ = r.choice_or("integrator", {"cvode_bdf", "cvode_adams", "cvode_adams_newton", "arkode_erk"}, "cvode_bdf");
    O.integrator = integ == "cvode_adams" ? Integrator::cvode_adams
                   : integ == "cvode_adams_newton" ? Integrator::cvode_adams_newton
                   : integ == "arkode_erk" ? Integrator::arkode_erk
                                           : Integrator::cvode_bdf;
    O.relative_tolerance = r.number_or("relative_tolerance", dim::none, 1e-6, Check::in_range(1e-14, 0.1));
    O.absolute_tolerance = r.number_or("absolute_tolerance", dim::none, 1e-8, Check::positive());
    O.max_step = r.number_or("max_step", dim::time, 0.0, Check::non_negative());
    O.initial = r.choice_or("start", {"undeflected", "trimmed"}, "undeflected") == "trimmed" ? InitialCondition::trimmed
                                                                                            : InitialCondition::undeflected;
    if (auto t = r.optional_child("trim")) {
      O.trim.windmilling = t->flag_or("windmilling", false);
      O.trim.tolerance = t->number_or("tolerance", dim::none, 1e-8, Check::positive());
      O.trim.max_iterations = t->integer_or("max_iterations", 50, 1, 10000);
    }
    O.runaway_angle = r.angle_deg_or("runaway_angle_deg", 1.5, Check::in_range(1, 180));
    if (auto h = r.optional_child("harmonics")) {  // the steady window of the harmonic analysis [s]
      c.harmonics.start = h->number_or("start", dim::time, -1.0, Check::non_negative());
      c.harmonics.end = h->number_or("end", dim::time, -1.0, Check::positive());
      if (c.harmonics.start >= 0.0 && c.harmonics.end >= 0.0 && !(c.harmonics.end > c.harmonics.start))
        h->problem("end", "end > start", fmt::format("{} <= {}", c.harmonics.end, c.harmonics.start));
    }
  }

  void read() {
    CaseNode f = root.child("featherstop");
    c.units = &root.units();
    c.inputs.file = root.context().file;
    c.inputs.length_unit = root.units().to_si_factor(dim::length);
    c.inputs.given.title = f.optional_text("title").value_or(root.has("title") ? "" : "feather-stop case");
    if (c.inputs.given.title.empty()) c.inputs.given.title = root.optional_text("title").value_or("");
    read_flight(f);
    read_rotor_part(f);
    if (std::abs(c.load_factor - 1.0) > 1e-9 && !(c.inputs.rotor && c.inputs.rotor->design_gross_weight > 0.0)) {
      CaseNode n = f.child("flight");
      n.problem("load_factor", "a rotor.design_gross_weight (the weight the load-factor trim carries)", "none");
    }
    read_speed(f);
    read_wing_pylon(f);
    read_controls(f);
    read_interference(f);
    read_excitation(f);
    read_run(f);
    accept_other_sections(root);
  }
};

FeatherStopCase read_featherstop_file(CaseFile file, const std::filesystem::path& dir) {
  FeatherStopCase out;
  {
    CaseNode root(file.root, "", file.context);
    root.mark_used("units");
    out = read_featherstop(root, dir);
  }
  file.context->diagnostics.throw_if_any();
  return out;
}

}  // namespace

FeatherStopCase read_featherstop(CaseNode& root, const std::filesystem::path& case_dir) {
  Reader r{root, case_dir, {}, {}};
  r.read();
  return std::move(r.c);
}

FeatherStopCase load_featherstop_case(const std::string& path) {
  return read_featherstop_file(open_case_file(path), std::filesystem::path(path).parent_path());
}

FeatherStopCase parse_featherstop_case(const std::string& text, const std::string& name) {
  return read_featherstop_file(parse_case_text(text, name), std::filesystem::path("."));
}

}  // namespace ff::io
