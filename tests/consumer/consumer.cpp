// Uses featherfold through its public headers only: a uniform hingeless blade and a bundled airfoil, built in
// C++ (no case file), analysed by run(inputs, options); checks both against closed forms.
#include <featherfold/aircraft.hpp>
#include <featherfold/analyses.hpp>
#include <featherfold/assembly.hpp>
#include <featherfold/results.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace ff;
  int failures = 0;
  auto check = [&](bool ok, const char* what, double got, double want) {
    std::printf("%s: %.9g (closed form %.9g) %s\n", what, got, want, ok ? "ok" : "FAILED");
    if (!ok) ++failures;
  };

  // Thin-airfoil table at M = 0: dCL/dalpha = 2 pi; the table is linear over +-2 deg, so the central
  // difference is exact to round-off.
  const auto table = aero::bundled_airfoil("thin_airfoil");
  analysis::AirfoilReportOptions ao;
  ao.mach_numbers = {0.0};
  const analysis::AirfoilReport report = analysis::run(*table, ao);
  check(report.summary.ok() && std::abs(report.by_mach.at(0).lift_curve_slope / (2.0 * kPi) - 1.0) < 1e-9,
        "thin airfoil lift-curve slope [1/rad]", report.by_mach.at(0).lift_curve_slope, 2.0 * kPi);

  // Uniform cantilevered (hingeless) blade, not rotating: first flap frequency lambda^2 sqrt(EI / (m L^4)),
  // lambda = 1.87510407 (Blevins 1979, Table 8-1). Myklestad's lumped masses on 80 segments are within
  // 0.1 % of it (error of order 1/n^2); 0.5 % allows for the solver's frequency search.
  rotor::RotorModel rotor;
  rotor.type = rotor::RotorType::hingeless;
  rotor.blade_count = 3;
  structure::BladeSection s;
  s.mass_per_length = 10.0;      // kg/m
  s.ei_flap = 2.0e4;             // N m^2
  s.ei_lag = 30.0 * s.ei_flap;   // lag far above flap
  s.gj = 1.0e4;                  // N m^2
  s.torsional_inertia = 0.01;    // kg m
  rotor.blade.table.radius = {0.0};
  rotor.blade.table.sections = {s};
  rotor.blade.table.tip_radius = 5.0;
  analysis::BladeModesRequest request;
  request.options = {3, 80, 0};
  // cyclic set: cantilevered in flap and lag (Table I); the collective set pins the lag root (free shaft),
  // which adds the rigid rotation of the rotor at 0 rad/s
  request.mode_sets = {rotor::ModeSet::cyclic};
  const analysis::BladeModesResult modes = analysis::run(rotor, request);
  const double lambda = 1.87510406871196;
  const double L = rotor.blade.table.tip_radius;
  const double want = lambda * lambda * std::sqrt(s.ei_flap / (s.mass_per_length * L * L * L * L));
  const double got = modes.cases.at(0).modes.modes.at(0).frequency;
  check(modes.summary.ok() && std::abs(got / want - 1.0) < 5e-3, "first flap frequency [rad/s]", got, want);

  // The feather-stop model from an Aircraft (no case file): the eq. 134 windmilling collective at 40 rad/s
  // and 10 m/s, airplane mode, is atan(V / (0.73 Omega R)) less the twist at 0.73 R (linear 0 to -0.2 rad).
  model::Aircraft a;
  a.name = "consumer";
  a.rotor.type = model::RotorType::hingeless;
  a.rotor.radius = 1.0;
  a.rotor.blade.station = {0.0, 1.0};
  a.rotor.blade.column[model::column::mass_per_length] = {1.0, 1.0};
  a.rotor.blade.column[model::column::ei_flap] = {100.0, 100.0};
  a.rotor.blade.column[model::column::ei_lag] = {1000.0, 1000.0};
  a.rotor.blade.column[model::column::gj] = {200.0, 200.0};
  a.rotor.blade.column[model::column::torsional_inertia] = {1e-3, 1e-3};
  a.rotor.blade.column[model::column::twist] = {0.0, -0.2};
  a.rotor.blade.column[model::column::chord] = {0.08, 0.08};
  a.rotor.hub.mast_length = 0.3;
  assembly::FeatherStopAssembly fo;
  fo.strip_count = 4;
  fo.speed.schedule = rotor::CollectiveSchedule::constant(40.0);
  fo.windmilling_values = {0};
  model::FlightCondition flight;
  flight.airspeed = 10.0;
  const auto fs = assembly::featherstop_model(a, flight, fo);
  const double eq134 = std::atan(10.0 / (0.73 * 40.0 * 1.0)) + 0.2 * 0.73;
  const double theta = fs.rotor.controls.collective.value(0.0);
  check(std::abs(theta - eq134) < 1e-12, "eq. 134 windmilling collective [rad]", theta, eq134);
  return failures == 0 ? 0 : 1;
}
