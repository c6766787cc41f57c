// Fuzz target: the CSV airfoil table reader (aero/airfoil_csv), both alpha coverages; an accepted table is
// queried (its coefficients must be finite).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "aero/airfoil_csv.hpp"
#include "core/diagnostics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto coverage : {ff::aero::AlphaCoverage::full_circle, ff::aero::AlphaCoverage::partial}) {
    try {
      std::istringstream in(text);
      const auto table = ff::aero::read_airfoil_csv(in, "fuzz.csv", "fuzz", {coverage, "fuzz"});
      for (const double alpha_deg : {-200.0, -90.0, 0.0, 7.5, 179.9})
        for (const double mach : {-1.0, 0.0, 0.5, 3.0}) {
          const auto c = table.coefficients(alpha_deg * M_PI / 180.0, mach);
          if (!std::isfinite(c.cl) || !std::isfinite(c.cd) || !std::isfinite(c.cm)) std::abort();  // accepted, not finite
        }
    } catch (const ff::InputError&) {
    }
  }
  return 0;
}
