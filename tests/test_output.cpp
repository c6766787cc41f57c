// Result tables: text cells with commas, quotes or line breaks written as RFC 4180 quoted fields, so a reader
// splits every row into as many cells as its header.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/output.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;

TEST(CsvOutput, TextCellsWithCommasAndQuotesAreQuotedFields) {
  EXPECT_EQ(csv_field("plain text"), "plain text");
  EXPECT_EQ(csv_field("bracket [1.8, 1.9]"), "\"bracket [1.8, 1.9]\"");
  EXPECT_EQ(csv_field("say \"no\""), "\"say \"\"no\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  CsvTable t({CsvColumn::plain("residual"), CsvColumn::text("reason")});
  t.add_row({1.5, std::string("not evaluable inside the bracket [1.86661, 1.88407]")});
  t.add_row({2.0, std::string("")});
  EXPECT_EQ(t.to_string(*find_unit_system("SI")),
            "residual [-],reason\n1.5,\"not evaluable inside the bracket [1.86661, 1.88407]\"\n2,\n");
}

// The CSV cell of a number (written out for 1e-10 <= |x| < 1e10, else std::to_chars) against the two formatters it replaces or is specified by: fmt's
// "{:.10g}" (the writer's previous formatting) and C's printf "%.10g" (C++ [charconv.to.chars]: to_chars with
// a precision prints as printf with that precision). Byte equality, so the example answers stay the same files.
TEST(CsvOutput, NumberCellsAreTheBytesOfPercentTenG) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, -1e-300, 1e300, 1e308,
                                std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(), 2.5e-310, -4.9e-320,
                                inf, -inf, nan, -nan, std::numeric_limits<double>::epsilon(),
                                // rounding at the 10th significant digit: half-way cases and carries
                                1.23456789049999, 1.2345678905, 1.23456789050001, 9.9999999995, 9.99999999949999,
                                99999999995.0, 9999999999.0, 9999999999.5, 12345678905.0, 0.00012345678905,
                                1e-5, 1e-4, 0.0001234567891, 1e9, 1e10, 123456789012.0, 1e15, 1e16, 1e21, 1e22,
                                0.5, 2.5e-5, 4.999999999999999e-5, 8.5, 1.0e-7, 299792458.0, 6.02214076e23,
                                // exact ties at the 11th digit (dyadic values): printf's rounding mode decides
                                12345678.125, -12345678.125, 1234567.0625, 0.0001220703125 * 3.0,
                                // the written-out range's ends, 1e-10 and 1e10, and the %f / %e switch at 1e-4
                                1e-10, 9.99999999e-11, 1e10, 9999999999.4, 9.99999999949e-5, 9.9999999995e-5};
  for (double x : {1e-10, 1e-5, 1e-4, 1e-3, 1.0, 1e5, 1e9, 1e10})
    for (double toward : {0.0, 1e300}) {
      double y = x;
      for (int i = 0; i < 3; ++i) values.push_back(y = std::nextafter(y, toward));
    }
  std::mt19937_64 gen(14);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t b = bits(gen);
    double x;
    std::memcpy(&x, &b, sizeof x);  // any bit pattern: every exponent, denormals, nan payloads
    values.push_back(x);
    values.push_back(std::ldexp(mantissa(gen), 3 * exponent(gen)));  // the values the files hold
    values.push_back(std::ldexp(mantissa(gen), exponent(gen)));      // inside the written-out range
  }
  for (double x : values) {
    std::string cell;
    append_csv_number(cell, x);
    char c_text[64];
    std::snprintf(c_text, sizeof c_text, "%.10g", x);
    const std::string fmt_text = fmt::format("{:.10g}", x);
    if (std::isnan(x)) {  // printf's nan text is the C library's; fmt and to_chars agree on nan / -nan
      ASSERT_EQ(cell, fmt_text) << std::signbit(x);
      ASSERT_EQ(cell, std::signbit(x) ? "-nan" : "nan");
      continue;
    }
    ASSERT_EQ(cell, fmt_text) << fmt::format("{:a}", x);
    ASSERT_EQ(cell, std::string(c_text)) << fmt::format("{:a}", x);
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
