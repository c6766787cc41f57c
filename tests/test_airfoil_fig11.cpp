// The report's Figure 11 table (AFFDL-TR-71-7, 1971), OCR-cleaned: published values, consistency rules,
// lift-curve slope against thin-airfoil theory, and the completed table's agreement with the data.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/airfoil_set.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;

namespace {
// The table is printed to 3 decimals and stored exactly in the C81 files: comparisons are exact.
constexpr double kPrinted = 1e-12;

double cl_at(const AirfoilTable& t, double a_deg, double m) { return t.coefficients(a_deg * kDegToRad, m).cl; }
double cd_at(const AirfoilTable& t, double a_deg, double m) { return t.coefficients(a_deg * kDegToRad, m).cd; }

std::size_t row_of(const CoefficientGrid& g, double a) {
  for (std::size_t i = 0; i < g.alpha_deg.size(); ++i)
    if (g.alpha_deg[i] == a) return i;
  ADD_FAILURE() << "no row " << a;
  return 0;
}
}  // namespace

TEST(Fig11, PublishedValuesAfterCleaning) {
  const auto t = bundled_airfoil("report_fig11_published");
  EXPECT_EQ(t->coverage(), AlphaCoverage::partial);
  // Report Figure 11, lift table, as printed (clean entries).
  EXPECT_NEAR(cl_at(*t, 0.0, 0.0), 0.078, kPrinted);
  EXPECT_NEAR(cl_at(*t, 12.0, 0.0), 1.254, kPrinted);
  EXPECT_NEAR(cl_at(*t, 10.0, 0.85), 0.963, kPrinted);
  EXPECT_NEAR(cd_at(*t, 0.0, 0.85), 0.149, kPrinted);
  // Cleaned entries (README rules R1/R2): OCR "-3.76733" -> -0.767, "1.14733" -> 1.147, "0.02330" -> 0.023.
  EXPECT_NEAR(cl_at(*t, -15.0, 0.3), -0.767, kPrinted);
  EXPECT_NEAR(cl_at(*t, 10.0, 0.6), 1.147, kPrinted);
  EXPECT_NEAR(cd_at(*t, 5.0, 0.71), 0.023, kPrinted);
  // The -15 deg lift row (rule R3: its last entries are 0.0, "no data").
  const std::vector<double> row15 = {-0.767, -0.767, -0.741, -0.706, -0.495, -0.593, -0.873, 0.0, 0.0, 0.0, 0.0};
  const auto& g = t->cl();
  ASSERT_EQ(g.mach.size(), row15.size());
  const std::size_t i = row_of(g, -15.0);
  for (std::size_t j = 0; j < row15.size(); ++j) EXPECT_NEAR(g.at(i, j), row15[j], kPrinted) << "Mach " << g.mach[j];
  EXPECT_EQ(g.alpha_deg.size(), 33u);  // "ANGLES OF ATTACK 33"
  EXPECT_EQ(t->cd().alpha_deg.size(), 33u);
}

TEST(Fig11, Mach0And03ColumnsIdentical) {
  // The README's consistency rule: in Figure 11 the Mach 0.0 and 0.3 columns are identical throughout.
  for (const char* name : {"report_fig11_published", "report_fig11"}) {
    const auto t = bundled_airfoil(name);
    for (const CoefficientGrid* g : {&t->cl(), &t->cd()}) {
      ASSERT_EQ(g->mach[0], 0.0);
      ASSERT_EQ(g->mach[1], 0.3);
      for (std::size_t i = 0; i < g->alpha_deg.size(); ++i)
        EXPECT_EQ(g->at(i, 0), g->at(i, 1)) << name << " alpha " << g->alpha_deg[i];
    }
  }
}

namespace {
// Thin-airfoil theory gives 2 pi per radian (0.1097/deg). Measured sections fall short of it through
// boundary-layer displacement; for the thick NACA 6-series blade sections this report uses, a slope
// between 85% and 100% of 2 pi is the expected range (Abbott & von Doenhoff 1959, lift-curve slopes
// of NACA sections about 0.095-0.11 per degree).
constexpr double kMinSlopeRatio = 0.85;
constexpr double kMaxSlopeRatio = 1.0;
}  // namespace

TEST(Fig11, LiftCurveSlopeBelowThinAirfoilTheory) {
  const auto t = bundled_airfoil("report_fig11");
  // Least-squares slope of the published CL over -4..4 deg at Mach 0.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int a = -4; a <= 4; ++a) {
    const double x = a * kDegToRad;
    const double y = cl_at(*t, a, 0.0);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double ratio = slope / (2.0 * kPi);
  EXPECT_GT(ratio, kMinSlopeRatio);
  EXPECT_LT(ratio, kMaxSlopeRatio);
  RecordProperty("lift_slope_per_rad", std::to_string(slope));
  std::printf("Figure 11 lift-curve slope at M 0, -4..4 deg: %.4f /rad = %.4f of 2 pi\n", slope, ratio);
}

TEST(Fig11, CompletedTableKeepsEveryPublishedDatum) {
  const auto pub = bundled_airfoil("report_fig11_published");
  const auto done = bundled_airfoil("report_fig11");
  EXPECT_EQ(done->coverage(), AlphaCoverage::full_circle);
  int compared = 0;
  for (int k = 0; k < 2; ++k) {
    const CoefficientGrid& p = k == 0 ? pub->cl() : pub->cd();
    const CoefficientGrid& d = k == 0 ? done->cl() : done->cd();
    for (std::size_t j = 0; j + 1 < p.mach.size(); ++j) {  // the Mach 1.0 column holds no data
      ASSERT_EQ(p.mach[j], d.mach[j]);
      // The contiguous run of data around 0 deg (0.0 marks "no data").
      const std::size_t i0 = row_of(p, 0.0);
      std::size_t lo = i0, hi = i0;
      while (lo > 0 && p.at(lo - 1, j) != 0.0) --lo;
      while (hi + 1 < p.alpha_deg.size() && p.at(hi + 1, j) != 0.0) ++hi;
      for (std::size_t i = lo; i <= hi; ++i) {
        EXPECT_EQ(d.at(row_of(d, p.alpha_deg[i]), j), p.at(i, j)) << "alpha " << p.alpha_deg[i] << " M " << p.mach[j];
        ++compared;
      }
    }
  }
  // Data points of Figure 11 per coefficient, by Mach column (README "data ranges"): 31 + 31 (M 0, 0.3:
  // -15/-10..20 deg) + 27 (M 0.4) + 4 x 25 (M 0.5-0.71) + 20 (M 0.76) + 2 x 19 (M 0.82, 0.85) = 247.
  EXPECT_EQ(compared, 2 * 247);
}

namespace {
// The flat-plate model's steepest slope is CD90 = 2 per radian (d/da of CD90/2 sin 2a); the straight
// bridges from the data to the model are shallower. Plus one unit of the 3rd decimal for rounding.
constexpr double kMaxFillSlopePerRad = 2.0;
constexpr double kRounding = 1e-3;
}  // namespace

TEST(Fig11, CompletedTableHasNoJumpsOutsideTheData) {
  const auto done = bundled_airfoil("report_fig11");
  for (const CoefficientGrid* g : {&done->cl(), &done->cd()}) {
    for (std::size_t j = 0; j < g->mach.size(); ++j)
      for (std::size_t i = 1; i < g->alpha_deg.size(); ++i) {
        const double a0 = g->alpha_deg[i - 1], a1 = g->alpha_deg[i];
        if (a0 >= -15.0 && a1 <= 20.0) continue;  // inside the published angle range: the data's own steps
        const double step = std::abs(g->at(i, j) - g->at(i - 1, j));
        EXPECT_LE(step, kMaxFillSlopePerRad * (a1 - a0) * kDegToRad + kRounding) << a0 << ".." << a1;
      }
    // Periodic: the -180 and +180 rows agree.
    for (std::size_t j = 0; j < g->mach.size(); ++j) EXPECT_EQ(g->at(0, j), g->at(g->alpha_deg.size() - 1, j));
  }
  // Flat plate normal to the flow: CD = CD90 = 2 (Hoerner 1965) at 90 deg, CL = 0.
  EXPECT_NEAR(cd_at(*done, 90.0, 0.5), 2.0, kPrinted);
  EXPECT_NEAR(cl_at(*done, 90.0, 0.5), 0.0, kPrinted);
  // No moment table in Figure 11: CM = 0 about the quarter chord everywhere.
  EXPECT_EQ(done->coefficients(0.3, 0.5).cm, 0.0);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
