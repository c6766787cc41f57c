// Lock number, solidity, disc loading and tip speeds of a rotor (docs/THEORY.md, Rotor summary quantities).
#include "assembly/rotor_summary.hpp"

#include <cmath>
#include <stdexcept>

#include "core/units.hpp"
#include "model/spanwise_table.hpp"

namespace ff::assembly {

using rotor::kSeaLevelDensity;
using rotor::RotorSummary;
using rotor::RotorType;

RotorSummary rotor_summary(const rotor::RotorModel& rotor, double density, const std::vector<double>& rotor_speeds) {
  const auto& t = rotor.blade.table;
  RotorSummary s;
  s.blade_count = rotor.blade_count;
  s.radius = t.tip_radius;
  const double R = s.radius;
  if (!(R > 0.0) || t.radius.empty()) throw std::invalid_argument("rotor summary: a blade with a radius and a table");
  const bool hinged = rotor.type == RotorType::articulated || rotor.type == RotorType::offset_hinge;
  s.flap_axis_radius = hinged ? rotor.blade.root.radius : 0.0;
  const double e = s.flap_axis_radius, r0 = rotor.blade.root.radius;
  s.blade_mass = t.mass_between(r0, R);
  // int m (r - e)^2 dr and the chord moments by the tables' quadrature (exact for step and linear tables)
  s.flap_inertia = model::integrate_pieces(t.radius, r0, R, [&](double r) { return t.at(r).mass_per_length * (r - e) * (r - e); });
  const double c3 = model::integrate_pieces(t.radius, r0, R, [&](double r) { return t.at(r).chord * r * r * r; });
  const double c2 = model::integrate_pieces(t.radius, r0, R, [&](double r) { return t.at(r).chord * r * r; });
  if (!(s.flap_inertia > 0.0)) throw std::invalid_argument("rotor summary: a blade with mass outboard of its flap axis");
  s.lock_chord = 4.0 * c3 / std::pow(R, 4);
  s.lift_curve_slope = rotor.lift_curve_slope;
  s.density = density > 0.0 ? density : kSeaLevelDensity;
  const double per_density = s.lift_curve_slope * s.lock_chord * std::pow(R, 4) / s.flap_inertia;  // eq. 223's gamma / rho
  s.lock_number = s.density * per_density;
  s.lock_number_sea_level = kSeaLevelDensity * per_density;
  s.solidity = 3.0 * rotor.blade_count * c2 / (kPi * std::pow(R, 4));
  s.disc_area = kPi * R * R;
  s.design_gross_weight = rotor.design_gross_weight;
  s.rotor_count = rotor.rotor_count;
  if (rotor.design_gross_weight > 0.0 && rotor.rotor_count > 0)
    s.disc_loading = rotor.design_gross_weight / (rotor.rotor_count * s.disc_area);
  s.rotor_speeds = rotor_speeds;
  for (double w : rotor_speeds) s.tip_speeds.push_back(w * R);
  return s;
}

}  // namespace ff::assembly
