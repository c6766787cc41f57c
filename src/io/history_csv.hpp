// Reading a time-history CSV (a featherstop time_history.csv or any table with a header row of
// "name [unit]" cells and numeric rows) for the identification command.
#pragma once

#include <string>

#include "data/identification.hpp"

namespace ff::io {

using identification::HistoryTable;

/// Throws ff::InputError naming the file and line for a ragged row or a cell that is not a number.
[[nodiscard]] HistoryTable read_history_csv(const std::string& path);

}  // namespace ff::io
