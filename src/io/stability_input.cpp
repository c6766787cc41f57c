#include "io/stability_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "core/units.hpp"

namespace ff::io {

namespace {

// Per unit dynamic pressure. Modal coordinates are lengths (generalized mass a mass, phi_theta per length),
// so the generalized force is a force: K_hat = K / q [L], C_hat = C U / q [L^2].
constexpr Dim kStiffnessPerQ{1, 0, 0};
constexpr Dim kDampingPerQ{2, 0, 0};

void read_stability(CaseNode& s, StabilityCase& out) {
  auto& d = out.derivatives;
  auto& O = out.options;
  const double scale = s.number_or("velocity_scale", dim::none, 1.0, Check::positive());
  const double rpm_scale = s.number_or("rotor_speed_scale", dim::none, 1.0, Check::positive());
  for (double rpm : s.numbers("rotor_speed_rpm", dim::none, Check::non_negative()))
    O.rotor_speeds.push_back(rpm_scale * rpm * kRpmToRadPerSec);
  out.velocity_scale = scale;
  out.rotor_speed_scale = rpm_scale;
  if (s.has("airspeed") == s.has("airspeed_kt")) {
    s.mark_used("airspeed");
    s.mark_used("airspeed_kt");
    s.problem("airspeed", "exactly one of airspeed (velocities) or airspeed_kt (knots)", s.has("airspeed") ? "both" : "neither");
  } else if (s.has("airspeed")) {
    for (double u : s.numbers("airspeed", dim::velocity, Check::non_negative())) O.airspeeds.push_back(scale * u);
  } else {
    for (double u : s.numbers("airspeed_kt", dim::none, Check::non_negative()))
      O.airspeeds.push_back(scale * u * kMetresPerKnot);
  }
  for (std::size_t j = 1; j < O.airspeeds.size(); ++j)
    if (!(O.airspeeds[j] > O.airspeeds[j - 1])) {
      s.problem(s.has("airspeed") ? "airspeed" : "airspeed_kt", "increasing airspeeds",
                fmt::format("{} after {}", O.airspeeds[j], O.airspeeds[j - 1]));
      break;
    }
  O.trim.windmilling = s.choice_or("collective", {"windmilling", "given"}, "windmilling") == "windmilling";
  const auto method = s.choice_or("method", {"automatic", "multiblade", "floquet"}, "automatic");
  O.method = method == "multiblade" ? stability::Method::multiblade
             : method == "floquet"  ? stability::Method::floquet
                                    : stability::Method::automatic;
  O.periodic_tolerance = s.number_or("periodic_tolerance", dim::none, 1e-6, Check::positive());
  O.floquet_steps = s.integer_or("floquet_steps", 64, 8, 4096);
  O.residual_samples = s.integer_or("residual_samples", 8, 2, 256);
  O.damping_threshold = s.number_or("damping_threshold", dim::none, 0.0, Check::in_range(-1.0, 1.0));
  O.locate_boundary = s.flag_or("locate_boundary", true);
  if (s.has("boundary_tolerance_kt"))
    O.boundary_tolerance = scale * s.number("boundary_tolerance_kt", dim::none, Check::positive()) * kMetresPerKnot;
  else
    O.boundary_tolerance = scale * s.number_or("boundary_tolerance", dim::velocity, 0.1 * kMetresPerKnot, Check::positive());
  if (s.has("limit_speed_kt"))
    O.limit_speed = scale * s.number("limit_speed_kt", dim::none, Check::positive()) * kMetresPerKnot;
  else
    O.limit_speed = scale * s.number_or("limit_speed", dim::velocity, 0.0, Check::non_negative());
  O.limit_factor = s.number_or("limit_factor", dim::none, 1.15, Check::positive());
  O.min_frequency = s.number_or("min_frequency_hz", dim::none, 0.0, Check::non_negative()) * 2.0 * kPi;
  if (auto t = s.optional_child("trim")) {
    O.trim.tolerance = t->number_or("tolerance", dim::none, 1e-10, Check::positive());
    O.trim.max_iterations = t->integer_or("max_iterations", 40, 1, 1000);
  }
  out.rotor_aerodynamics = s.choice_or("rotor_aerodynamics", {"strips", "derivatives"}, "strips");
  if (out.rotor_aerodynamics == "derivatives") {
    // indices bounded before they become ints (the model's own size is checked when it is assembled)
    const auto t = s.table("derivatives", {{"row", dim::none, true, Check::in_range(1, 1e6)},
                                           {"column", dim::none, true, Check::in_range(1, 1e6)},
                                           {"stiffness_per_q", kStiffnessPerQ, false},
                                           {"damping_per_q", kDampingPerQ, false}});
    for (std::size_t i = 0; i < t.rows(); ++i) {
      d.row.push_back(static_cast<int>(t.at("row")[i]) - 1);
      d.col.push_back(static_cast<int>(t.at("column")[i]) - 1);
      d.line.push_back(t.row_lines[i]);
      d.k.push_back(t.has("stiffness_per_q") ? t.at("stiffness_per_q")[i] : 0.0);
      d.c.push_back(t.has("damping_per_q") ? t.at("damping_per_q")[i] : 0.0);
    }
  } else if (s.has("derivatives")) {
    s.mark_used("derivatives");
    s.problem("derivatives", "no derivatives unless rotor_aerodynamics: derivatives", "a derivatives table");
  }
  O.rotor_derivatives = s.flag_or("rotor_derivatives", false);
  if (O.rotor_derivatives && out.rotor_aerodynamics == "derivatives")
    s.problem("rotor_derivatives", "rotor derivatives computed from blade strips (rotor_aerodynamics: strips)",
              "rotor_aerodynamics: derivatives");
}

StabilityCase read_stability_file(CaseFile file, const std::filesystem::path& dir) {
  StabilityCase out;
  // A stability case needs no time-domain run: give the feather-stop reader a nominal one.
  if (file.root["featherstop"] && file.root["featherstop"].IsMap() && !file.root["featherstop"]["run"]) {
    YAML::Node run;
    run["end_time"] = 1.0;
    file.root["featherstop"]["run"] = run;
  }
  {
    CaseNode root(file.root, "", file.context);
    root.mark_used("units");
    {
      CaseNode s = root.child("stability");
      out.stability_line = s.line();
      read_stability(s, out);
    }
    out.featherstop = read_featherstop(root, dir);
    if (std::abs(out.featherstop.load_factor - 1.0) > 1e-9) {  // the stability analysis trims the rotor only
      InputIssue i = out.featherstop.load_factor_at;
      i.expected = "1 (the load-factor trim is the featherstop command's)";
      i.found = fmt::format("{:g}", out.featherstop.load_factor);
      file.context->diagnostics.add(i);
    }
    if (const auto& w = out.featherstop.inputs.computed_wing_modes; w && (w->options.rigid_plunge || w->options.rigid_pitch)) {
      InputIssue i = w->rigid_body_at;  // the trim holds every coordinate but the free rigid-body ones have no statics
      i.expected = "no rigid-body modes (the featherstop command's)";
      i.found = "rigid-body modes";
      file.context->diagnostics.add(i);
    }
  }
  file.context->diagnostics.throw_if_any();
  return out;
}

}  // namespace

StabilityCase load_stability_case(const std::string& path) {
  return read_stability_file(open_case_file(path), std::filesystem::path(path).parent_path());
}

StabilityCase parse_stability_case(const std::string& text, const std::string& name) {
  return read_stability_file(parse_case_text(text, name), std::filesystem::path("."));
}

}  // namespace ff::io
