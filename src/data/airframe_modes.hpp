// Plain data of the airframe normal-mode analysis's result: the wing-pylon-hub modes at each conversion angle.
#pragma once

#include <vector>

#include "airframe/airframe_modes.hpp"
#include "core/summary.hpp"

namespace ff::analysis {

struct AirframeModesResult {
  Summary summary;  ///< counters.points: conversion angles solved (a solver failure throws SolverError)
  std::vector<airframe::AirframeModes> conversion_angles;  ///< in the order of options.conversion_angles
};

}  // namespace ff::analysis
