// Plain data of the modal identification: options, inputs, identified modes and result, and the history table
// (the CSV as read) with the window request and the result of identifying a history's channels.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "core/summary.hpp"

namespace ff::identification {

struct IdentificationOptions {
  int order = 0;                ///< model order (number of poles); 0: from the singular values
  double singular_tolerance = 1e-3;  ///< order: singular values above this fraction of the largest
  int max_order = 40;           ///< cap on the automatic order
  double pencil_fraction = 1.0 / 3.0;  ///< pencil parameter L = fraction x samples (Hua & Sarkar: N/3 .. N/2)
  int stabilisation_orders = 4; ///< the pole is searched at order + 2, + 4, ... (this many more orders)
  double stable_frequency = 0.01;  ///< stabilisation: relative frequency change accepted
  double stable_damping = 0.05;    ///< stabilisation: absolute damping-ratio change accepted (x |zeta| + 0.002)
  int max_rows = 600;           ///< Hankel rows after decimation (the signal is decimated to keep the SVD small)
};

struct IdentifiedMode {
  std::complex<double> pole;    ///< s [1/s]
  double frequency = 0;         ///< [rad/s]
  double damping_ratio = 0;
  double amplitude = 0;         ///< largest |residue| over the channels (in that channel's unit)
  int amplitude_channel = 0;    ///< the channel of `amplitude` (index into the inputs' channels)
  double energy_share = 0;      ///< share of the fitted signal energy of this mode (all channels)
  bool stable = false;          ///< found again at every stabilisation order
  int stable_orders = 0;        ///< at how many of the extra orders it was found
};

struct IdentificationResult {
  std::vector<IdentifiedMode> modes;     ///< one per conjugate pair (omega >= 0) and real pole, by frequency
  int order = 0;                         ///< poles in the model
  std::vector<double> singular_values;   ///< normalised by the largest
  double fit_residual = 0;               ///< rms(signal - fit) / rms(signal), all channels
  double sample_interval = 0;            ///< after decimation [s]
  std::string method;                    ///< "matrix_pencil" or "era"
  /// singular: the signals are zero (no mode to identify); not_finite: a sample or the fit is NaN or
  /// infinite; failed: the pencil's eigen-solution (modes left empty). Counters: iterations = pencil
  /// eigen-solutions (the model order and the stabilisation orders), points = samples used.
  Summary summary;
};

/// Uniformly sampled free-decay signals: one row per channel, equal lengths.
struct IdentificationInputs {
  std::vector<std::vector<double>> channels;
  double sample_interval = 0;  ///< [s]
};

/// A time-history table as read (a featherstop time_history.csv or any table of "name [unit]" columns).
struct HistoryTable {
  std::vector<std::string> names;  ///< header names without the unit
  std::vector<std::string> units;  ///< the unit in brackets, or empty
  std::vector<std::vector<double>> columns;
  /// Index of a column by its name (without unit) or its full header cell; -1 if absent.
  [[nodiscard]] int find(const std::string& name) const;
};

/// What to identify in a history: its channels over the window [start, end] (end < 0: to the end).
struct HistoryRequest {
  std::string history;                ///< the file, for the messages
  std::vector<std::string> channels;  ///< column names
  double start = 0.0, end = -1.0;     ///< [s]
  IdentificationOptions options;
};

/// The modes of a history's channels about their window means, and the window they came from.
struct HistoryIdentification {
  IdentificationResult result;
  double window_start = 0, window_end = 0;  ///< first and last sample time [s]
  std::size_t samples = 0;                  ///< in the window
  double sample_interval = 0;               ///< of the history [s] (the result's: after decimation)
  std::vector<std::string> channel_units;   ///< the channels' units as the history's header gives them
  /// One per mode: the unit of its amplitude (its amplitude channel's; "-" for a channel without one).
  std::vector<std::string> amplitude_units;
};

}  // namespace ff::identification
