// Result files of the feather-stop simulation: time_history.csv (units in the headers) and summary.json.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/output.hpp"
#include "core/units.hpp"
#include "data/featherstop_case.hpp"  // LoadFactorTrim
#include "data/featherstop_model.hpp"
#include "data/featherstop_run.hpp"

namespace ff::io {

using featherstop::Channel;
using featherstop::FeatherStopModel;
using featherstop::FeatherStopResult;
using featherstop::RunOptions;

/// The CSV column of a channel: angles (and their rates) in deg (deg/s, deg/s^2), everything else in
/// the case's units of its dimension.
[[nodiscard]] CsvColumn channel_column(const Channel& c);

/// time, then one column per channel; `rotor_speed` also as `rotor_speed_rpm`. With loads sampled
/// below the state rate (result.load_time not empty) the load channels are left out: loads_history_table.
[[nodiscard]] CsvTable time_history_table(const FeatherStopResult& result);
/// time (the load sample times), then the load channels; empty rows when loads share the state samples.
[[nodiscard]] CsvTable loads_history_table(const FeatherStopResult& result);

/// Model summary (rotor, modes, flight, options), coordinate names, the peak |value| and its time of each
/// channel (in the file's units), final state (SI, rad), integrator statistics, status and message,
/// trim collective; `extra` is merged in at the top level (the case reader's notes, sources ...).
[[nodiscard]] nlohmann::json featherstop_summary(const FeatherStopModel& model, const RunOptions& options,
                                                 const FeatherStopResult& result, const UnitSystem& units,
                                                 const nlohmann::json& extra = nlohmann::json::object());

/// harmonics.csv: one row per channel, its unit, mean, then amplitude and phase at each order (1, N, 2N per rev)
/// in the channel's column units (angles in deg), phases in deg (x = mean + sum A_n cos(n psi - phi_n)).
[[nodiscard]] CsvTable harmonics_table(const featherstop::HarmonicAnalysis& h, const UnitSystem& units);
/// The summary's `harmonics`: window, revolutions, mean rotor speed, orders, note, and the amplitudes of the
/// hub loads and blade 1's channels.
[[nodiscard]] nlohmann::json harmonics_summary(const featherstop::HarmonicAnalysis& h, const UnitSystem& units);

/// The summary's `load_factor_trim`: the load factor asked for and reached, the weight, the angle increment
/// [deg], the one-side wing and rotor lifts at 1 g and their increments (force in the case's units), runs.
[[nodiscard]] nlohmann::json load_factor_trim_json(const featherstop::LoadFactorTrim& trim, const UnitSystem& units);

/// Writes out_dir/time_history.csv, out_dir/loads_history.csv (loads below the state rate only),
/// out_dir/harmonics.csv (with a harmonic analysis that was done) and out_dir/summary.json (whatever the run
/// computed, also after a blow-up).
void write_featherstop(const FeatherStopModel& model, const RunOptions& options, const FeatherStopResult& result,
                       const std::filesystem::path& out_dir, const UnitSystem& units,
                       const nlohmann::json& extra = nlohmann::json::object(),
                       const featherstop::HarmonicAnalysis* harmonics = nullptr);

}  // namespace ff::io
