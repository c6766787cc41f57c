// Fuzz target: the C81 airfoil table reader (aero/c81), both alpha coverages; an accepted table is queried
// and written back in C81 layout, which must read again.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "aero/c81.hpp"
#include "core/diagnostics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto coverage : {ff::aero::AlphaCoverage::full_circle, ff::aero::AlphaCoverage::partial}) {
    try {
      std::istringstream in(text);
      const auto table = ff::aero::read_c81(in, "fuzz.c81", {coverage, "fuzz"});
      for (const double alpha_deg : {-200.0, -90.0, 0.0, 7.5, 179.9})
        for (const double mach : {-1.0, 0.0, 0.5, 3.0}) {
          const auto c = table.coefficients(alpha_deg * M_PI / 180.0, mach);
          if (!std::isfinite(c.cl) || !std::isfinite(c.cd) || !std::isfinite(c.cm)) std::abort();  // accepted, not finite
        }
      std::ostringstream out;
      ff::aero::write_c81(out, table);
      std::istringstream again(out.str());
      (void)ff::aero::read_c81(again, "fuzz-rewritten.c81", {coverage, "fuzz"});
    } catch (const ff::InputError&) {
    }
  }
  return 0;
}
