// Fuzz target: the time-history CSV reader of the `identify` command (io/history_csv), from a file as the
// command reads it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "core/diagnostics.hpp"
#include "fuzz_support.hpp"
#include "io/history_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ff::fuzz::scratch(false) / "history.csv";
  ff::fuzz::write_input(file, data, size);
  try {
    const auto t = ff::io::read_history_csv(file.string());
    if (t.names.size() != t.units.size() || t.names.size() != t.columns.size()) std::abort();
    for (const auto& c : t.columns)
      if (c.size() != t.columns.front().size()) std::abort();  // a ragged table accepted
    (void)t.find("time");
  } catch (const ff::InputError&) {
  }
  return 0;
}
