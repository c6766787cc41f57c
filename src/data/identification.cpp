// The history table's column look-up (data/identification.hpp).
#include "data/identification.hpp"

namespace ff::identification {

int HistoryTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string full = units[i].empty() ? names[i] : names[i] + " [" + units[i] + "]";
    if (names[i] == name || full == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace ff::identification
