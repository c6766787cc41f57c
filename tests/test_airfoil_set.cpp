// CSV airfoil grids, airfoil selection by radial station, and the case-file `airfoils:` list.
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "aero/airfoil_csv.hpp"
#include "aero/airfoil_set.hpp"
#include "aero/airfoil_file.hpp"
#include "aero/c81.hpp"
#include "assembly/featherstop_assembly.hpp"
#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "core/units.hpp"
#include "io/airfoil_input.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;

namespace {
// Values are read as written: a CSV number parses to the nearest double.
constexpr double kExact = 0.0;

const char* kCsv =
    "# test grid\n"
    "alpha_deg, mach, cl, cd, cm\n"
    "-180, 0.0, 0.0, 0.02, 0.0\n"
    "-180, 0.5, 0.0, 0.03, 0.0\n"
    "0, 0.0, 0.1, 0.006, -0.01\n"
    "0, 0.5, 0.2, 0.008, -0.02\n"
    "\n"
    "180, 0.0, 0.0, 0.02, 0.0\n"
    "180, 0.5, 0.0, 0.03, 0.0\n";

std::string csv_error(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)read_airfoil_csv(in, "t.csv", "t");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::shared_ptr<const AirfoilTable> csv_table() {
  std::istringstream in(kCsv);
  return std::make_shared<const AirfoilTable>(read_airfoil_csv(in, "t.csv", "t"));
}
}  // namespace

TEST(AirfoilCsv, ReadsFullGrid) {
  const auto t = csv_table();
  EXPECT_EQ(t->cl().mach, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(t->cl().alpha_deg, (std::vector<double>{-180, 0, 180}));
  EXPECT_NEAR(t->coefficients(0.0, 0.5).cl, 0.2, kExact);
  EXPECT_NEAR(t->coefficients(0.0, 0.5).cd, 0.008, kExact);
  EXPECT_NEAR(t->coefficients(0.0, 0.0).cm, -0.01, kExact);
  EXPECT_NE(t->provenance().find("t.csv"), std::string::npos);
}

TEST(AirfoilCsv, ErrorsNameLineAndField) {
  std::string bad = kCsv;
  bad.replace(bad.find("0.008"), 5, "0.0x8");
  EXPECT_NE(csv_error(bad).find("t.csv:6: cd: expected a number in column 'cd', found '0.0x8'"), std::string::npos)
      << csv_error(bad);
  EXPECT_NE(csv_error("alpha_deg,mach,cl,cd\n").find("t.csv:1: header: expected a header line with the columns "
                                                     "alpha_deg, mach, cl, cd, cm, found no column 'cm'"),
            std::string::npos);
  EXPECT_NE(csv_error("alpha_deg,mach,cl,cd,cm,re\n").find("found unknown column 're'"), std::string::npos);
  EXPECT_NE(csv_error("alpha_deg,mach,cl,cd,cm\n0,0,1,2\n").find("t.csv:2: row: expected 5 comma-separated numbers"),
            std::string::npos);
  // A missing grid point.
  std::string missing = kCsv;
  missing.erase(missing.find("0, 0.5, 0.2"), std::string("0, 0.5, 0.2, 0.008, -0.02\n").size());
  EXPECT_NE(csv_error(missing).find("expected a full grid: a row for each of the 3 angles x 2 Mach numbers, found "
                                    "no row for alpha_deg 0, mach 0.5"),
            std::string::npos)
      << csv_error(missing);
  // A duplicate point.
  const std::string dup = std::string(kCsv) + "0, 0.5, 0.3, 0.01, 0\n";
  EXPECT_NE(csv_error(dup).find("t.csv:10: row: expected one row per (alpha_deg, mach) pair, found alpha_deg 0 and "
                                "mach 0.5 again (first on line 6)"),
            std::string::npos)
      << csv_error(dup);
}

TEST(AirfoilSet, SelectsByRadialStation) {
  const auto fig11 = bundled_airfoil("report_fig11");
  const auto thin = bundled_airfoil("thin_airfoil");
  const auto set = report_thickness_layout({fig11, fig11, thin, thin});
  // Report II.A.6.b(1): t/c 0.25 for 0.075 <= r/R < 0.45, 0.18 to 0.70, 0.12 to 0.90, 0.08 to 1.0.
  EXPECT_EQ(set.section_at(0.075).name, "t/c 0.25");
  EXPECT_EQ(set.section_at(0.4499).name, "t/c 0.25");
  EXPECT_EQ(set.section_at(0.45).name, "t/c 0.18");
  EXPECT_EQ(set.section_at(0.70).name, "t/c 0.12");
  EXPECT_EQ(set.section_at(0.90).name, "t/c 0.08");
  EXPECT_EQ(set.section_at(1.0).name, "t/c 0.08");  // the last range is closed
  EXPECT_EQ(&set.table_at(0.8), thin.get());
  try {
    (void)set.section_at(0.05);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a blade station r/R inside the airfoil sections [0.075, 1], found r/R = 0.05"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)set.section_at(1.01), InputError);
}

TEST(AirfoilSet, RejectsOverlapsAndGaps) {
  const auto t = csv_table();
  try {
    AirfoilSet s({{"a", 0.0, 0.5, t}, {"b", 0.4, 1.0, t}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a range starting at r/R 0.5 where 'a' ends, found [0.4, 1], overlapping 'a'"),
              std::string::npos)
        << e.what();
  }
  try {
    AirfoilSet s({{"b", 0.6, 1.0, t}, {"a", 0.0, 0.5, t}});  // given out of order: sorted first
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("leaving r/R 0.5 to 0.6 without an airfoil"), std::string::npos) << e.what();
  }
  EXPECT_THROW(AirfoilSet({{"a", 0.5, 0.5, t}}), InputError);
  EXPECT_THROW(AirfoilSet({}), InputError);
}

namespace {
struct CaseDir {
  ff::testing_support::ScratchFolder scratch{"airfoil_case"};
  std::filesystem::path dir = scratch.dir;
  CaseDir() {
    std::filesystem::create_directories(dir / "tables");
    std::ofstream(dir / "tables" / "grid.csv") << kCsv;
    std::ofstream c81(dir / "tables" / "tip.c81");
    write_c81(c81, *csv_table());
  }
};

// The list as read, then its tables read by the assembly (as for a feather-stop case), on a blade of radius 2 m.
aero::AirfoilSet read_text(const std::string& yaml, const std::filesystem::path& dir) {
  auto file = parse_case_text("units: SI\n" + yaml, "case.yaml");  // the YAML starts on line 2
  CaseNode root(file.root, "", file.context);
  root.mark_used("units");
  const auto list = io::read_airfoils(root, dir, 2.0);
  return *assembly::rotor_airfoils(list.airfoils, 2.0, list.at);
}

std::string read_error(const std::string& yaml, const std::filesystem::path& dir) {
  try {
    (void)read_text(yaml, dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(AirfoilInput, ReadsBundledAndFileTables) {
  CaseDir c;
  const auto set = read_text(
      "airfoils:\n"
      "  - {name: root, table: report_fig11, r_over_R: [0.0, 0.45]}\n"
      "  - {name: mid, file: tables/grid.csv, r_over_R: [0.45, 0.9]}\n"
      "  - {name: tip, file: tables/tip.c81, r_over_R: [0.9, 1.0]}\n",
      c.dir);
  ASSERT_EQ(set.sections().size(), 3u);
  EXPECT_EQ(set.section_at(0.2).name, "root");
  EXPECT_NE(set.table_at(0.2).provenance().find("report Figure 11"), std::string::npos);
  EXPECT_NEAR(set.table_at(0.5).coefficients(0.0, 0.5).cl, 0.2, kExact);
  EXPECT_NEAR(set.table_at(0.95).coefficients(0.0, 0.5).cl, 0.2, kExact);  // same grid through C81
}

// One reader choice for every route: the extension in any case, the same table as the lower-case file.
TEST(AirfoilInput, ReadsAFileByItsExtensionInAnyCase) {
  CaseDir c;
  std::filesystem::copy_file(c.dir / "tables" / "tip.c81", c.dir / "tables" / "TIP.C81");
  std::filesystem::copy_file(c.dir / "tables" / "grid.csv", c.dir / "tables" / "GRID.CSV");
  const AirfoilReadOptions opt{AlphaCoverage::full_circle, "table read from file"};
  for (const auto& [upper, lower] : {std::pair{"TIP.C81", "tip.c81"}, std::pair{"GRID.CSV", "grid.csv"}}) {
    const auto a = read_airfoil_file(c.dir / "tables" / upper, opt);
    const auto b = read_airfoil_file(c.dir / "tables" / lower, opt);
    for (double alpha : {-90.0, 0.0, 5.0, 170.0})
      EXPECT_EQ(a.coefficients(alpha * kDegToRad, 0.5).cl, b.coefficients(alpha * kDegToRad, 0.5).cl) << upper << " " << alpha;
  }
  try {
    (void)read_airfoil_file(c.dir / "tables" / "grid.txt");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_NE(e.issues()[0].file.find("grid.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a C81 (.c81) or CSV (.csv) airfoil table file, found extension '.txt'"),
              std::string::npos)
        << e.what();
  }
}

// A case file's `airfoils:` list becomes the aircraft's model::Rotor::airfoils entries (radii = r/R x R) and
// the same function reads them: the set equals the one of an aircraft typed in C++ with those entries.
TEST(AirfoilInput, TheCaseListIsTheAircraftsAirfoilsByRadius) {
  CaseDir c;
  auto file = parse_case_text("units: SI\n"
                              "airfoils:\n"
                              "  - {name: root, table: report_fig11, r_over_R: [0.0, 0.5]}\n"
                              "  - {name: tip, file: tables/grid.csv, r_over_R: [0.5, 1.0]}\n",
                              "case.yaml");
  CaseNode root(file.root, "", file.context);
  root.mark_used("units");
  const auto list = io::read_airfoils(root, c.dir, 2.0);
  ASSERT_EQ(list.airfoils.size(), 2u);
  EXPECT_EQ(list.airfoils[1].name, "tip");
  EXPECT_EQ(list.airfoils[1].from_radius, 1.0);  // 0.5 x 2 m, exact
  EXPECT_EQ(list.airfoils[1].to_radius, 2.0);
  EXPECT_EQ(list.at[1].line, 4);
  EXPECT_EQ(list.at[1].key_path, "airfoils[1].file");
  model::Rotor r;
  r.radius = 2.0;
  r.airfoils = {{"report_fig11", 0.0, 1.0, "root"}, {(c.dir / "tables" / "grid.csv").string(), 1.0, 2.0, "tip"}};
  const auto from_case = assembly::rotor_airfoils(list.airfoils, 2.0, list.at);
  const auto from_cpp = assembly::rotor_airfoils(r);
  ASSERT_EQ(from_case->sections().size(), from_cpp->sections().size());
  for (double x : {0.1, 0.49, 0.51, 0.99}) {
    EXPECT_EQ(from_case->section_at(x).name, from_cpp->section_at(x).name) << x;
    EXPECT_EQ(from_case->table_at(x).coefficients(0.1, 0.3).cl, from_cpp->table_at(x).coefficients(0.1, 0.3).cl) << x;
  }
}

TEST(AirfoilInput, ReportsProblemsWithLines) {
  CaseDir c;
  auto msg = read_error(
      "airfoils:\n"
      "  - {name: root, table: report_fig11, r_over_R: [0.0, 0.5], colour: red}\n"
      "  - {name: tip, table: report_fig12, r_over_R: [0.45, 1.0]}\n",
      c.dir);
  EXPECT_NE(msg.find("case.yaml:4: airfoils[1].table: expected one of the bundled airfoil tables: report_fig11, "
                     "report_fig11_published, thin_airfoil, found 'report_fig12'"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("case.yaml:3: airfoils[0].colour: expected a known key"), std::string::npos) << msg;

  msg = read_error(
      "airfoils:\n"
      "  - {name: root, table: report_fig11, r_over_R: [0.0, 0.5]}\n"
      "  - {name: tip, table: thin_airfoil, r_over_R: [0.45, 1.0]}\n",
      c.dir);
  EXPECT_NE(msg.find("case.yaml:4: airfoils[1].r_over_R: expected a range starting at r/R 0.5, where 'root' "
                     "(airfoils[0]) ends, found [0.45, 1], overlapping 'root' [0, 0.5]"),
            std::string::npos)
      << msg;

  msg = read_error(
      "airfoils:\n"
      "  - {name: root, table: report_fig11, r_over_R: [0.0, 0.4]}\n"
      "  - {name: tip, table: thin_airfoil, r_over_R: [0.45, 0.95]}\n",
      c.dir);
  EXPECT_NE(msg.find("leaving r/R 0.4 to 0.45 without an airfoil"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected the outermost range to end at the blade tip, r/R = 1, found [0.45, 0.95]"),
            std::string::npos)
      << msg;

  msg = read_error(
      "airfoils:\n"
      "  - {name: root, file: tables/none.c81, r_over_R: [0.0, 1.0]}\n",
      c.dir);
  EXPECT_NE(msg.find("case.yaml:3: airfoils[0].file: expected an existing C81 (.c81) or CSV (.csv) airfoil table "
                     "file, relative to the case file, found 'tables/none.c81' (no such file"),
            std::string::npos)
      << msg;

  msg = read_error(
      "airfoils:\n"
      "  - {name: root, file: tables/grid.csv, table: thin_airfoil, r_over_R: [0.0, 1.0]}\n",
      c.dir);
  EXPECT_NE(msg.find("expected exactly one of 'table'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("found both"), std::string::npos) << msg;

  // A broken table file: its own file name and line come through.
  std::ofstream(c.dir / "tables" / "broken.csv") << "alpha_deg,mach,cl,cd,cm\n0,0,1,x,0\n";
  msg = read_error(
      "airfoils:\n"
      "  - {name: root, file: tables/broken.csv, r_over_R: [0.0, 1.0]}\n",
      c.dir);
  EXPECT_NE(msg.find("broken.csv:2: cd: expected a number in column 'cd', found 'x'"), std::string::npos) << msg;
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
