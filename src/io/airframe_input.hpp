// Reading the airframe (wing-pylon-hub) section and the airframe-mode options of a case file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "airframe/airframe_model.hpp"
#include "airframe/airframe_modes.hpp"
#include "core/input.hpp"
#include "core/units.hpp"
#include "model/aircraft.hpp"

namespace ff::io {

/// Reads `airframe:` into a model (SI). Problems are recorded in the node's diagnostics; the caller throws
/// them with context().diagnostics.throw_if_any() once the whole file is read.
[[nodiscard]] airframe::AirframeModel read_airframe(CaseNode& airframe);
/// Reads the aircraft's top-level `drive:` (drive-train hardware: shaft_inertia, max_engine_torque,
/// brake_torque; the operating schedule is the analysis case's).
[[nodiscard]] model::DriveTrain read_drive(CaseNode& drive);
/// Reads the options map (`modes:` of an airframe case file): mode_count, element_count, mass_model,
/// conversion_angles_deg.
[[nodiscard]] airframe::AirframeOptions read_airframe_options(CaseNode& modes);

struct AirframeCase {
  airframe::AirframeModel model;
  airframe::AirframeOptions options;
  const UnitSystem* units = nullptr;
};
/// Opens a case file with `airframe:` and optional `modes:`; throws ff::InputError listing every problem.
[[nodiscard]] AirframeCase load_airframe_case(const std::string& path);
/// Same from text (tests); `name` stands in for the file name.
[[nodiscard]] AirframeCase parse_airframe_case(const std::string& text, const std::string& name);

}  // namespace ff::io
