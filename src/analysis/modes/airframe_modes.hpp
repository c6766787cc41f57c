// The airframe normal-mode analysis (`modes airframe`): wing-pylon-hub modes at each conversion angle.
#pragma once

#include "airframe/airframe_model.hpp"
#include "airframe/airframe_modes.hpp"
#include "data/airframe_modes.hpp"  // AirframeModesResult

namespace ff::analysis {

/// The airframe modes analysis entry point: airframe::airframe_modes at every conversion angle.
/// The conversion angles on `jobs` threads (the result is the same for any value).
[[nodiscard]] AirframeModesResult run(const airframe::AirframeModel& model, const airframe::AirframeOptions& options, int jobs = 1);

}  // namespace ff::analysis
