// The feather-stop model held at one operating point (constant rotor speed, airspeed and collective, no
// excitation): what the stability analysis, the feathering limits and the load-factor trim run.
#pragma once

#include "data/featherstop_model.hpp"

namespace ff::featherstop {

/// The model at a constant rotor speed and airspeed: prescribed speed (the rotor speed is not a degree
/// of freedom), constant collective (the schedule's value at t = 0), no gusts or swept excitation (the
/// steady vane incidence stays); the gimbal locked from the start where its lockout would lock it at
/// this rotor speed (lockout at t = 0 or below a rotor speed above this one).
[[nodiscard]] FeatherStopModel operating_model(const FeatherStopModel& base, double rotor_speed, double airspeed);

/// Whether operating_model(base, rotor_speed, ...) starts with the gimbal locked (flapping, lockout: the base's).
[[nodiscard]] bool gimbal_locked_at(FlappingModel flapping, const FlappingLockout& lockout, double rotor_speed);

}  // namespace ff::featherstop
