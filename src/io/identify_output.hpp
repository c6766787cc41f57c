// Result files of `identify`: modes.csv and summary.json of the modes identified in a time history.
#pragma once

#include <filesystem>

#include "data/identification.hpp"

namespace ff::io {

/// Writes modes.csv (one row per mode; the amplitude in its channel's unit: in the header when every channel
/// has the same unit, else in an amplitude_unit column) and summary.json into `out_dir`.
void write_identify(const identification::HistoryIdentification& id, const identification::HistoryRequest& request,
                    const std::filesystem::path& out_dir);

}  // namespace ff::io
