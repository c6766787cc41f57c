// Feather-stop model assembly from the Aircraft (no case file).
#include "assembly/featherstop_assembly.hpp"

#include <memory>
#include <stdexcept>

#include "aero/airfoil_set.hpp"
#include "assembly/aircraft_models.hpp"
#include "assembly/blade_strips.hpp"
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

featherstop::ResponsePoint conversion_axis_point(const std::vector<airframe::AirframeMode>& modes) {
  featherstop::ResponsePoint ca{"conversion_axis", {}, {}, {}};
  for (const auto& m : modes) {
    ca.phi_x.push_back(m.ca.phi_x);
    ca.phi_y.push_back(m.ca.phi_y);
    ca.phi_z.push_back(m.ca.phi_z);
  }
  return ca;
}

featherstop::FeatherStopModel featherstop_model(const model::Aircraft& a, const model::FlightCondition& flight,
                                                const FeatherStopAssembly& o, std::vector<std::string>* notes,
                                                DerivedModelCache* cache) {
  const auto report = model::validate(a);
  if (!report.ok()) throw std::invalid_argument("aircraft: " + report.format());
  featherstop::FeatherStopModel m;
  m.title = a.name;
  const auto rotor = rotor_model(a);
  auto& R = m.rotor;
  R.blade_count = a.rotor.blade_count;
  R.radius = a.rotor.radius;
  R.precone = a.rotor.precone;
  R.mast_length = a.rotor.hub.mast_length;
  R.stations = blade_strips(rotor.blade.table, equal_strip_edges(a.rotor.root_radius, a.rotor.radius, o.strip_count),
                            o.ac_offset);
  if (!o.airfoil.empty())
    R.airfoils = std::make_shared<const aero::AirfoilSet>(aero::report_thickness_layout(aero::bundled_airfoil(o.airfoil)));
  R.flapping = o.flapping;
  R.gimbal.restraint = rotor::HubRestraint(a.rotor.hub.hub_restraint, a.rotor.hub.hub_restraint);
  if (o.blade_modes) {
    auto bm = *o.blade_modes;
    bm.gimbal = o.flapping == featherstop::FlappingModel::gimbal;
    const auto basis = cache ? cache->blade_basis(rotor, R.stations, bm)
                             : std::make_shared<const BladeBasis>(blade_modal_basis(rotor, R.stations, bm));
    R.blade_modes.reference_rotor_speed = bm.rotor_speed;
    set_blade_modes(R.blade_modes, *basis, notes);
  }
  R.speed = o.speed;
  R.speed.drive.shaft_inertia = a.drive.shaft_inertia;
  R.speed.drive.max_engine_torque = a.drive.max_engine_torque;
  R.speed.drive.brake_torque = a.drive.brake_torque;
  R.controls.collective = o.collective;
  R.controls.delta3 = a.rotor.hub.delta3;

  m.flight.airspeed = flight.airspeed;
  m.flight.density = flight.atmosphere.density;
  m.flight.speed_of_sound = flight.atmosphere.speed_of_sound;
  m.flight.wing_angle_of_attack = flight.wing_angle_of_attack;
  m.flight.gravity = flight.gravity;

  if (o.wing_pylon) {
    auto& WP = m.wing_pylon;
    const auto& w = *o.wing_pylon;
    WP.conversion_angle = w.conversion_angle;
    auto opt = w.options;
    opt.conversion_angles = {w.conversion_angle};
    const double blade_mass = blade_strip_mass(R.stations, R.blade_count);
    const auto basis = cache ? cache->airframe_basis(airframe_model(a), blade_mass, w.blades_in, opt,
                                                     w.conversion_angle, notes)
                             : std::make_shared<const AirframeBasis>(airframe_modal_basis(
                                   airframe_model(a), blade_mass, w.blades_in, opt, w.conversion_angle, notes));
    set_wing_pylon_modes(WP, *basis);
    WP.damping_ratio.assign(WP.modes.size(), w.damping_ratio);
    WP.response_points.push_back(conversion_axis_point(WP.modes));
  }
  if (o.interference) {
    auto& I = m.interference;
    I.enabled = true;
    const auto& t = a.wing.sections;
    I.section.chord = t.at(model::column::chord, a.wing.length);
    I.section.thickness_ratio = a.wing.thickness_ratio;
    // L: leading edge aft to CA = elastic axis from the LE, less CA's forward offset from the elastic axis
    I.placement.le_to_conversion_axis = t.at(model::column::elastic_axis, a.wing.length) * I.section.chord - a.pylon.ca_x;
    I.placement.sweep = -a.wing.sweep;  // eq. 132: positive forward
    I.placement.angle_of_attack = flight.wing_angle_of_attack;
  }
  return m;
}

}  // namespace ff::assembly
