// Frequency and damping identified from free-decay time histories (the report's own correlation method,
// Figures 30, 31, 37, 38): matrix pencil for one channel, the eigensystem realization algorithm (ERA) for
// several, model order from the singular values, a stabilisation check over orders, confidence indicators.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "data/identification.hpp"

namespace ff::identification {

/// Identifies the modes of the signals. One channel: matrix pencil (total least squares, Hua & Sarkar
/// 1990); several: ERA (Juang & Pappa 1985) on the block Hankel matrix of the channels. Throws
/// std::invalid_argument for too few samples or inconsistent channels; what the signals do not allow is
/// the result's summary.
[[nodiscard]] IdentificationResult run(const IdentificationInputs& inputs, const IdentificationOptions& options = {});

/// The modes of a history's channels (run on each channel minus its window mean: the static part out).
/// Throws ff::InputError (the history file, line and what was expected) for a table without a time column,
/// fewer than 8 samples in the window, non-uniform sampling in it, or a channel the table does not have.
[[nodiscard]] HistoryIdentification identify_history(const HistoryTable& table, const HistoryRequest& request);

}  // namespace ff::identification
