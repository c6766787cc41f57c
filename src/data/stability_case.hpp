// A stability case as read: a feather-stop case, the stability options and a derivatives table.
#pragma once

#include <string>
#include <vector>

#include "data/featherstop_case.hpp"
#include "data/stability.hpp"

namespace ff::stability {

/// Entries of `stability.derivatives` (0-based row and column, the line each was typed on).
struct DerivativeEntries {
  std::vector<int> row, col, line;
  std::vector<double> k, c;  ///< stiffness and damping per unit dynamic pressure
};

struct StabilityCase {
  featherstop::FeatherStopCase featherstop;  ///< the model; its flight airspeed and rotor speed are overridden
  StabilityOptions options;                  ///< progress left empty
  std::string rotor_aerodynamics;            ///< "strips" or "derivatives"
  DerivativeEntries derivatives;
  int stability_line = 0;                    ///< line of `stability:`
  std::vector<std::string> notes;
  double velocity_scale = 1;     ///< stability.velocity_scale: the airspeeds as written times this
  double rotor_speed_scale = 1;  ///< stability.rotor_speed_scale: the rotor speeds as written times this
};

}  // namespace ff::stability
