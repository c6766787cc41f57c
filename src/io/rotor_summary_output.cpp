// The rotor summary of every rotor analysis (docs/THEORY.md, Rotor summary quantities).
#include "io/rotor_summary_output.hpp"

#include <fmt/format.h>

namespace ff::io {

namespace {
constexpr double kPoundForce = 4.4482216152605;  // N
constexpr double kFoot = 0.3048;                 // m
constexpr Dim kPressure{-2, 1, 0};
}  // namespace

nlohmann::json rotor_summary_json(const rotor::RotorSummary& s, const UnitSystem& u) {
  nlohmann::json j;
  j["blade_count"] = s.blade_count;
  j["radius"] = u.from_si(s.radius, dim::length);
  j["flap_axis_radius"] = u.from_si(s.flap_axis_radius, dim::length);
  j["blade_mass"] = u.from_si(s.blade_mass, dim::mass);
  j["flap_inertia"] = u.from_si(s.flap_inertia, dim::mass_moment_of_inertia);
  j["lock_chord"] = u.from_si(s.lock_chord, dim::length);
  j["lift_curve_slope_per_rad"] = s.lift_curve_slope;
  j["density"] = u.from_si(s.density, dim::density);
  j["lock_number"] = s.lock_number;
  j["lock_number_sea_level"] = s.lock_number_sea_level;
  j["solidity"] = s.solidity;
  j["disc_area"] = u.from_si(s.disc_area, dim::area);
  j["rotor_count"] = s.rotor_count;
  if (s.disc_loading > 0.0) {
    j["design_gross_weight"] = u.from_si(s.design_gross_weight, dim::force);
    j["disc_loading"] = u.from_si(s.disc_loading, kPressure);
    j["disc_loading_psf"] = s.disc_loading * kFoot * kFoot / kPoundForce;
  } else {
    j["disc_loading_note"] = "no rotor.design_gross_weight: disc loading not computed";
  }
  nlohmann::json rpm = nlohmann::json::array(), tip = nlohmann::json::array(), tip_fps = nlohmann::json::array();
  for (std::size_t k = 0; k < s.rotor_speeds.size(); ++k) {
    rpm.push_back(s.rotor_speeds[k] / kRpmToRadPerSec);
    tip.push_back(u.from_si(s.tip_speeds[k], dim::velocity));
    tip_fps.push_back(s.tip_speeds[k] / kFoot);
  }
  j["rotor_speeds_rpm"] = rpm;
  j["tip_speeds"] = tip;
  j["tip_speeds_ft_per_s"] = tip_fps;
  j["units"] = {{"length", u.label(dim::length)},
                {"mass", u.label(dim::mass)},
                {"flap_inertia", u.label(dim::mass_moment_of_inertia)},
                {"density", u.label(dim::density)},
                {"area", u.label(dim::area)},
                {"force", u.label(dim::force)},
                {"disc_loading", u.label(kPressure)},
                {"tip_speed", u.label(dim::velocity)}};
  j["definitions"] = {
      {"flap_inertia", "I_b = int m (r - e)^2 dr over the blade; e = 0 (gimballed, hingeless, folding hub) or the hinge "
                       "radius (articulated, offset hinge)"},
      {"lock_chord", "c_L = (4 / R^4) int c r^3 dr"},
      {"lock_number", "gamma = rho a c_L R^4 / I_b at `density` (the analysis's flight density, else ISA sea level); "
                      "lock_number_sea_level at 1.225 kg/m^3"},
      {"solidity", "thrust-weighted: (3 N / (pi R^4)) int c r^2 dr"},
      {"disc_loading", "design gross weight / (rotor_count pi R^2): weight, not thrust, per disc area"},
      {"tip_speed", "Omega R at each rotor speed of the analysis"}};
  return j;
}

std::string rotor_summary_comment(const rotor::RotorSummary& s, const UnitSystem& u) {
  std::string t = "# rotor summary (derived, not an input; docs/THEORY.md, Rotor summary quantities):\n";
  t += fmt::format("#   Lock number gamma = rho a c_L R^4 / I_b = {:.4g} (sea level, rho {:.6g} {}, a {:.4g}/rad, "
                   "c_L {:.6g} {}, R {:.6g} {}, I_b {:.6g} {} about r = {:.6g} {})\n",
                   s.lock_number_sea_level, u.from_si(rotor::kSeaLevelDensity, dim::density), u.label(dim::density),
                   s.lift_curve_slope, u.from_si(s.lock_chord, dim::length), u.label(dim::length),
                   u.from_si(s.radius, dim::length), u.label(dim::length),
                   u.from_si(s.flap_inertia, dim::mass_moment_of_inertia), u.label(dim::mass_moment_of_inertia),
                   u.from_si(s.flap_axis_radius, dim::length), u.label(dim::length));
  t += fmt::format("#   solidity (thrust-weighted) {:.4f}; blade mass {:.6g} {}\n", s.solidity,
                   u.from_si(s.blade_mass, dim::mass), u.label(dim::mass));
  if (s.disc_loading > 0.0)
    t += fmt::format("#   disc loading (design gross weight / {} discs) {:.4g} psf\n", s.rotor_count,
                     s.disc_loading * kFoot * kFoot / kPoundForce);
  else
    t += "#   disc loading: no rotor.design_gross_weight\n";
  if (s.rotor_speeds.empty()) return t + "#   tip speed: the case lists no rotor speed\n";
  t += "#   tip speed Omega R [ft/s] at [rpm]:";
  for (std::size_t k = 0; k < s.rotor_speeds.size(); ++k)
    t += fmt::format("{} {:.6g} at {:.6g}", k == 0 ? "" : ",", s.tip_speeds[k] / kFoot, s.rotor_speeds[k] / kRpmToRadPerSec);
  return t + "\n";
}

}  // namespace ff::io
