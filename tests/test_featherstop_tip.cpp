// Blade tip deflection channels of the feather-stop simulation: the modal part against beam theory (a
// uniform cantilever blade under its own weight, q L^4 / 8 EI out of and in the plane) and the gimbal part
// against the geometry of a tilted blade.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "analysis/featherstop/featherstop_simulation.hpp"
#include "assembly/blade_basis.hpp"
#include "assembly/blade_strips.hpp"
#include "core/units.hpp"
#include "rotor/rotor_model.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::featherstop;

namespace {

double first(const FeatherStopResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.name == name) return c.values.front();
  throw std::runtime_error("no channel " + name);
}

constexpr double kL = 5.0, kMass = 10.0, kEiFlap = 2.0e6, kEiLag = 8.0e6, kG = 9.81;

// Three uniform hingeless blades, cantilevered at the shaft (r = 0 to 5 m), 10 kg/m, EI 2e6 / 8e6 N m^2,
// rotor at rest, no air; four flap and four lag modes per set (Myklestad, 60 segments), 20 strips.
FeatherStopModel cantilever_rotor(double conversion_angle) {
  rotor::RotorModel rm;
  rm.type = rotor::RotorType::hingeless;
  rm.blade_count = 3;
  auto& t = rm.blade.table;
  t.tip_radius = kL;
  for (double r : {0.0, kL}) {
    structure::BladeSection s;
    s.mass_per_length = kMass;
    s.ei_flap = kEiFlap;
    s.ei_lag = kEiLag;
    s.gj = 1.0e6;
    s.torsional_inertia = 0.01;
    t.radius.push_back(r);
    t.sections.push_back(s);
  }
  FeatherStopModel m;
  auto& R = m.rotor;
  R.blade_count = 3;
  R.radius = kL;
  R.stations = assembly::blade_strips(t, assembly::equal_strip_edges(0.0, kL, 20), 0.0);
  assembly::BladeBasisOptions o;
  o.collective_modes = o.cyclic_modes = 8;
  o.segments = 60;
  const auto basis = assembly::blade_modal_basis(rm, R.stations, o);
  R.blade_modes.modes = basis.modes;
  R.blade_modes.tip_flap = basis.tip_flap;
  R.blade_modes.tip_lag = basis.tip_lag;
  R.flapping = FlappingModel::rigid_hub;
  R.speed.schedule = rotor::CollectiveSchedule::constant(0.0);
  m.wing_pylon.conversion_angle = conversion_angle;
  m.flight.gravity = kG;
  return m;
}

RunOptions static_start() {
  RunOptions o;
  o.end_time = 1e-3;
  o.sample_rate = 1e3;
  o.initial = InitialCondition::trimmed;
  return o;
}

}  // namespace

// Helicopter mode (shaft up): every blade sags by q L^4 / (8 EI_flap) = 3.832 mm (computed 3.8343 mm, +0.06 %), q = m g.
// Tolerance 0.5 %: four flap modes leave 4e-5 of the static deflection (modal truncation of a uniform load);
// the load is lumped on 20 strips and the shapes on 60 Myklestad masses (each O(1/n^2), a few 1e-4).
TEST(FeatherStopTip, StaticSagOutOfThePlaneIsTheCantileverDeflection) {
  const auto r = simulate(cantilever_rotor(90.0 * kDegToRad), static_start());
  ASSERT_TRUE(r.summary.ok()) << r.summary.message;
  const double w = kMass * kG * std::pow(kL, 4) / (8.0 * kEiFlap);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_NEAR(first(r, "blade" + std::to_string(k) + "_tip_out_of_plane"), -w, 5e-3 * w) << "blade " << k;
    EXPECT_NEAR(first(r, "blade" + std::to_string(k) + "_tip_in_plane"), 0.0, 1e-6 * w) << "blade " << k;
  }
}

// Airplane mode (shaft forward, blade 1 up): gravity lies in the plane of rotation; blade k at psi_k =
// 120 (k - 1) deg carries q sin psi_k toward its lead side (e6 = -sin psi X + cos psi Y with X up), so its tip
// moves in the plane by q sin psi_k L^4 / (8 EI_lag) (blade 1 along gravity: none). Tolerance as above.
TEST(FeatherStopTip, StaticSagInThePlaneIsTheCantileverDeflectionOfTheLagStiffness) {
  const auto r = simulate(cantilever_rotor(0.0), static_start());
  ASSERT_TRUE(r.summary.ok()) << r.summary.message;
  const double v = kMass * kG * std::pow(kL, 4) / (8.0 * kEiLag);
  for (int k = 1; k <= 3; ++k) {
    const double expect = v * std::sin(2.0 * kPi * (k - 1) / 3.0);
    EXPECT_NEAR(first(r, "blade" + std::to_string(k) + "_tip_in_plane"), expect, 5e-3 * v) << "blade " << k;
    EXPECT_NEAR(first(r, "blade" + std::to_string(k) + "_tip_out_of_plane"), 0.0, 1e-6 * v) << "blade " << k;
  }
}

// Gimbal only (rigid blades, precone 3 deg): tip-path-plane tilt a' = 0.1 rad, b' = 0.05 rad at t = 0; blade k
// flaps by beta_k = a_0 + a' cos psi_k + b' sin psi_k and its tip rises R (sin beta_k - sin a_0) above the
// undeflected (preconed) tip, exact geometry (round-off).
TEST(FeatherStopTip, GimbalTiltMovesTheTipsByTheGeometryOfTheTiltedBlade) {
  FeatherStopModel m;
  auto& R = m.rotor;
  R.blade_count = 4;
  R.radius = 4.0;
  R.precone = 3.0 * kDegToRad;
  for (int i = 0; i < 8; ++i) {
    BladeStation s;
    s.radius = 0.25 + 0.5 * i;
    s.mass = 5.0;
    R.stations.push_back(s);
  }
  R.flapping = FlappingModel::gimbal;
  R.gimbal.restraint = rotor::HubRestraint(1.0e4, 1.0e4);
  R.speed.schedule = rotor::CollectiveSchedule::constant(20.0);
  RunOptions o;
  o.end_time = 1e-3;
  o.sample_rate = 1e3;
  o.initial_state = {{"a_prime", 0.1}, {"b_prime", 0.05}};
  const auto r = simulate(m, o);
  ASSERT_TRUE(r.summary.ok()) << r.summary.message;
  for (int k = 0; k < 4; ++k) {
    const double psi = 2.0 * kPi * k / 4.0;
    const double beta = R.precone + 0.1 * std::cos(psi) + 0.05 * std::sin(psi);
    const std::string b = "blade" + std::to_string(k + 1);
    EXPECT_NEAR(first(r, b + "_tip_out_of_plane"), 4.0 * (std::sin(beta) - std::sin(R.precone)), 1e-14) << b;
    EXPECT_EQ(first(r, b + "_tip_in_plane"), 0.0) << b;
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
