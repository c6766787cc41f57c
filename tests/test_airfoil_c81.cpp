// C81 reader/writer: layout with continuation lines, round trip, and line-numbered errors for bad files.
#include <gtest/gtest.h>

#include <sstream>

#include "aero/airfoil_set.hpp"
#include "aero/c81.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;

namespace {
// Values read from a 7-column field: exact when written in at most 7 characters.
constexpr double kExact = 0.0;

/// A C81 text with `nm` Mach numbers (0.0, 0.1, ...) and the given angles; CL = alpha/10 + M,
/// CD = 0.01 + M/10, CM = -M/100 (numbers chosen to fit 7 columns exactly).
std::string make_c81(int nm, const std::vector<double>& alphas) {
  std::vector<double> mach;
  for (int j = 0; j < nm; ++j) mach.push_back(0.1 * j);
  auto grid = [&](auto f) {
    CoefficientGrid g{mach, alphas, {}};
    for (double a : alphas)
      for (double m : mach) g.values.push_back(f(a, m));
    return g;
  };
  const AirfoilTable t("TEST AIRFOIL", grid([](double a, double m) { return a / 10.0 + m; }),
                       grid([](double, double m) { return 0.01 + m / 10.0; }),
                       grid([](double, double m) { return -m / 100.0; }), "test", "test");
  std::ostringstream out;
  write_c81(out, t);
  return out.str();
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)read_c81(in, "bad.c81");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}
}  // namespace

TEST(C81, ElevenMachNumbersUseContinuationLines) {
  const std::string text = make_c81(11, {-180, -10, 0, 10, 180});
  const auto lines = lines_of(text);
  // Header: name in 30 columns then six I2 counts.
  EXPECT_EQ(lines[0], "TEST AIRFOIL                  11 511 511 5");
  // Mach line: 7 blanks + 9 fields, continuation with 7 blanks + 2 fields.
  EXPECT_EQ(lines[1], "         0.000  0.100  0.200  0.300  0.400  0.500  0.600  0.700  0.800");
  EXPECT_EQ(lines[2], "         0.900  1.000");
  EXPECT_EQ(lines[3].substr(0, 7), " -180.0");
  EXPECT_EQ(lines[4].substr(0, 7), "       ");
  std::istringstream in(text);
  const auto t = read_c81(in, "eleven.c81");
  ASSERT_EQ(t.cl().mach.size(), 11u);
  EXPECT_EQ(t.cl().mach.back(), 1.0);
  EXPECT_EQ(t.cl().at(3, 10), 10.0 / 10.0 + 1.0);  // alpha 10, Mach 1.0: value on the continuation line
  EXPECT_EQ(t.name(), "TEST AIRFOIL");
}

TEST(C81, WriteReadRoundTrip) {
  // The bundled table (10 Mach numbers, 3-decimal data) survives write + read unchanged.
  const auto original = bundled_airfoil("report_fig11");
  std::ostringstream out;
  write_c81(out, *original);
  std::istringstream in(out.str());
  const auto back = read_c81(in, "roundtrip.c81");
  const CoefficientGrid* a[3] = {&original->cl(), &original->cd(), &original->cm()};
  const CoefficientGrid* b[3] = {&back.cl(), &back.cd(), &back.cm()};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a[k]->mach, b[k]->mach);
    EXPECT_EQ(a[k]->alpha_deg, b[k]->alpha_deg);
    ASSERT_EQ(a[k]->values.size(), b[k]->values.size());
    for (std::size_t i = 0; i < a[k]->values.size(); ++i) EXPECT_NEAR(a[k]->values[i], b[k]->values[i], kExact);
  }
}

TEST(C81, FieldFormatKeepsSevenColumns) {
  EXPECT_EQ(format_c81_field(-0.767), "-0.767");
  EXPECT_EQ(format_c81_field(-180.0, 1), "-180.0");
  EXPECT_EQ(format_c81_field(0.3), "0.300");  // 0.1 * 3 is 0.30000000000000004: rounding noise only
  EXPECT_EQ(format_c81_field(0.1234567), ".123457");  // leading zero dropped, as Fortran F7.0 reads it
  EXPECT_EQ(format_c81_field(-0.1234567), "-.12346");
  // Rounded to the field: the round-trip error is at most half a unit of the last digit written.
  EXPECT_NEAR(std::stod(format_c81_field(-0.1234567)), -0.1234567, 0.5e-5);
}

TEST(C81, ShortRowNamesLineAndCount) {
  auto lines = lines_of(make_c81(11, {-180, -9, 0, 180}));
  // Drag table starts after header (1) + lift Mach (2) + 4 lift rows x 2 lines: line 12 = drag Mach,
  // 14-15 = drag row at -180, 16-17 = drag row at -9. Remove the last field of the continuation line.
  ASSERT_EQ(lines[15].substr(0, 7), "   -9.0");
  lines[16] = lines[16].substr(0, 7 + 7);
  const auto msg = error_of(join(lines));
  EXPECT_NE(msg.find("bad.c81:17: drag table: expected 11 numbers for the drag row at alpha -9, found 10"),
            std::string::npos)
      << msg;
}

TEST(C81, BadNumberNamesColumnsAndMach) {
  auto lines = lines_of(make_c81(3, {-180, 0, 180}));
  lines[3].replace(14, 7, "  0.1x3");  // lift row at alpha 0, second value (Mach 0.1)
  const auto msg = error_of(join(lines));
  EXPECT_NE(msg.find("bad.c81:4: lift table: expected a number in columns 15-21 for the lift row at alpha 0 "
                     "(the Mach 0.1 value), found '0.1x3'"),
            std::string::npos)
      << msg;
}

TEST(C81, HeaderCountsThatDoNotMatchTheData) {
  const std::string good = make_c81(3, {-180, 0, 180});
  // Header says 4 lift angles: the drag Mach line is read as a lift row.
  auto more = lines_of(good);
  more[0].replace(32, 2, " 4");
  auto msg = error_of(join(more));
  EXPECT_NE(msg.find("bad.c81:6: lift table: expected an angle of attack in columns 1-7 for the lift row 4 of 4 "
                     "(the header says NL = 4), found blank columns"),
            std::string::npos)
      << msg;
  // Header says 2 lift angles: the last lift row is read as the drag Mach line.
  auto fewer = lines_of(good);
  fewer[0].replace(32, 2, " 2");
  msg = error_of(join(fewer));
  EXPECT_NE(msg.find("bad.c81:5: drag table: expected 7 blank columns starting the drag Mach-number line, "
                     "found '180.0' in columns 1-7 (a row of the previous table? the header says NL = 2)"),
            std::string::npos)
      << msg;
  // A count that is not a number.
  auto bad = lines_of(good);
  bad[0].replace(30, 2, " x");
  msg = error_of(join(bad));
  EXPECT_NE(msg.find("bad.c81:1: header: expected six 2-column counts ML NL MD ND MM NM in columns 31-42; ML in "
                     "columns 31-32 as a whole number >= 1, found ' x'"),
            std::string::npos)
      << msg;
  // Data left over after the moment table.
  msg = error_of(good + "   45.0  1.000\n");
  EXPECT_NE(msg.find("expected end of file after the moment table"), std::string::npos) << msg;
  // File ends early.
  auto cut = lines_of(good);
  cut.pop_back();
  msg = error_of(join(cut));
  EXPECT_NE(msg.find("expected the moment row 3 of 3, found end of file (the header says NM = 3)"),
            std::string::npos)
      << msg;
}

TEST(C81, AnglesMustIncrease) {
  auto lines = lines_of(make_c81(2, {-180, 10, 20, 180}));
  lines[4].replace(0, 7, "    5.0");  // lift row 3: 5 after 10
  const auto msg = error_of(join(lines));
  EXPECT_NE(msg.find("bad.c81:5: lift table: expected angles of attack increasing down the lift table, found 5 after 10"),
            std::string::npos)
      << msg;
}

TEST(C81, MissingFile) {
  try {
    (void)read_c81_file("/nonexistent/x.c81");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.c81: (top level): expected a readable C81 airfoil table file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
