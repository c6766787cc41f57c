// The feather-stop model at one operating point.
#include "analysis/featherstop/featherstop_operating.hpp"

namespace ff::featherstop {

bool gimbal_locked_at(FlappingModel flapping, const FlappingLockout& lock, double rotor_speed) {
  const bool locked = lock.locked_from_start || lock.at_time == 0.0 ||
                      (lock.below_rotor_speed >= 0.0 && rotor_speed < lock.below_rotor_speed);
  return flapping == FlappingModel::gimbal && locked;
}

FeatherStopModel operating_model(const FeatherStopModel& base, double rotor_speed, double airspeed) {
  FeatherStopModel m = base;
  m.rotor.speed.mode = RotorSpeedMode::prescribed;
  m.rotor.speed.schedule = rotor::CollectiveSchedule::constant(rotor_speed);
  m.rotor.controls.collective = rotor::CollectiveSchedule::constant(base.rotor.controls.collective.value(0.0));
  m.flight.airspeed = airspeed;
  m.excitation.gust = Gust{};
  m.excitation.cyclic = CyclicExcitation{};
  m.excitation.vane.oscillation.amplitude = 0.0;
  auto& lock = m.rotor.gimbal.lockout;
  if (lock.at_time == 0.0 || (lock.below_rotor_speed >= 0.0 && rotor_speed < lock.below_rotor_speed))
    lock.locked_from_start = true;
  lock.at_time = -1.0;
  lock.below_rotor_speed = -1.0;
  return m;
}

}  // namespace ff::featherstop
