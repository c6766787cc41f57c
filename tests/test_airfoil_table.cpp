// AirfoilTable: bilinear interpolation, alpha wrap-around, Mach clamping, validation; thin-airfoil fallback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "aero/airfoil_set.hpp"
#include "aero/airfoil_table.hpp"
#include "aero/airloads_generic.hpp"
#include "core/dual.hpp"
#include "core/interpolation.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;

namespace {
// Bilinear interpolation reproduces a function of the form a + b x + c y + d x y exactly; only
// floating-point rounding of a few operations on O(1) numbers remains.
constexpr double kRoundoff = 1e-12;

// f(alpha, M) = 0.1 + 0.05 alpha + 0.3 M + 0.01 alpha M: bilinear, so interpolation must be exact.
double bilinear_f(double a, double m) { return 0.1 + 0.05 * a + 0.3 * m + 0.01 * a * m; }

CoefficientGrid grid_of(std::vector<double> alpha, std::vector<double> mach, double scale) {
  CoefficientGrid g{std::move(mach), std::move(alpha), {}};
  for (double a : g.alpha_deg)
    for (double m : g.mach) g.values.push_back(scale * bilinear_f(a, m));
  return g;
}

AirfoilTable test_table() {
  const std::vector<double> alpha = {-180, -20, -5, 0, 3, 10, 90, 180};
  return AirfoilTable("test", grid_of(alpha, {0.0, 0.4, 0.8}, 1.0), grid_of(alpha, {0.0, 0.5}, 2.0),
                      grid_of({-180, 0, 180}, {0.3}, -1.0), "test table", "built-in");
}
}  // namespace

TEST(AirfoilTable, ExactAtGridPoints) {
  const auto t = test_table();
  for (double a : {-180.0, -20.0, -5.0, 0.0, 3.0, 10.0, 90.0})
    for (double m : {0.0, 0.4, 0.8}) {
      const auto c = t.coefficients(a * kDegToRad, m);
      EXPECT_NEAR(c.cl, bilinear_f(a, m), kRoundoff) << a << " " << m;
    }
}

TEST(AirfoilTable, LinearBetweenGridPoints) {
  const auto t = test_table();
  for (double a : {-17.5, -1.25, 2.0, 7.7, 45.0})
    for (double m : {0.1, 0.25, 0.61}) {
      const auto c = t.coefficients(a * kDegToRad, m);
      EXPECT_NEAR(c.cl, bilinear_f(a, m), kRoundoff);
      EXPECT_NEAR(c.cd, 2.0 * bilinear_f(a, std::min(m, 0.5)), kRoundoff);  // CD grid ends at M 0.5
      EXPECT_NEAR(c.cm, -bilinear_f(a, 0.3), kRoundoff);                    // one Mach number
    }
}

TEST(AirfoilTable, MachClampedToTableRange) {
  const auto t = test_table();
  EXPECT_NEAR(t.coefficients(0.1, 1.3).cl, t.coefficients(0.1, 0.8).cl, kRoundoff);
  EXPECT_NEAR(t.coefficients(0.1, -0.2).cl, t.coefficients(0.1, 0.0).cl, kRoundoff);
}

TEST(AirfoilTable, AlphaWrapsAroundPlusMinus180) {
  EXPECT_DOUBLE_EQ(wrap_alpha_deg(180.0), -180.0);
  EXPECT_DOUBLE_EQ(wrap_alpha_deg(-180.0), -180.0);
  EXPECT_NEAR(wrap_alpha_deg(190.0), -170.0, kRoundoff);
  EXPECT_NEAR(wrap_alpha_deg(-190.0), 170.0, kRoundoff);
  EXPECT_NEAR(wrap_alpha_deg(725.0), 5.0, kRoundoff);
  const auto t = test_table();
  // 370 deg is 10 deg; -355 deg is 5 deg.
  EXPECT_NEAR(t.coefficients(370.0 * kDegToRad, 0.4).cl, bilinear_f(10.0, 0.4), kRoundoff);
  EXPECT_NEAR(t.coefficients(-355.0 * kDegToRad, 0.4).cl, bilinear_f(5.0, 0.4), 1e-10);
}

TEST(AirfoilTable, ValidationNamesTheProblem) {
  const std::vector<double> alpha = {-180, 0, 180};
  try {
    (void)AirfoilTable("bad", grid_of({-180, 10, 5, 180}, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0),
                       grid_of(alpha, {0.0}, 1.0), "test", "bad.c81");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.cl.alpha_deg: expected strictly increasing angles of attack, found 5 after 10"),
              std::string::npos)
        << e.what();
  }
  try {
    (void)AirfoilTable("short", grid_of({-180, 0, 100}, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0),
                       grid_of(alpha, {0.0}, 1.0), "test", "short.c81");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found [-180, 100] deg, leaving (100, 180] deg without data"), std::string::npos)
        << e.what();
  }
  CoefficientGrid nan_grid = grid_of(alpha, {0.0, 0.5}, 1.0);
  nan_grid.values[3] = std::nan("");
  EXPECT_THROW((void)AirfoilTable("nan", grid_of(alpha, {0.0}, 1.0), nan_grid, grid_of(alpha, {0.0}, 1.0), "t", "n"),
               InputError);
  CoefficientGrid mach_down = grid_of(alpha, {0.5, 0.3}, 1.0);
  EXPECT_THROW((void)AirfoilTable("m", mach_down, grid_of(alpha, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0), "t", "m"),
               InputError);
  // A partial table is accepted when asked for, and clamps alpha to its last row.
  const AirfoilTable partial("p", grid_of({-180, 0, 100}, {0.0}, 1.0), grid_of(alpha, {0.0}, 1.0),
                             grid_of(alpha, {0.0}, 1.0), "test", "p", AlphaCoverage::partial);
  EXPECT_NEAR(partial.coefficients(150.0 * kDegToRad, 0.0).cl, bilinear_f(100.0, 0.0), kRoundoff);
}

namespace {
// Thin-airfoil theory: dCL/dalpha = 2 pi per radian (Glauert 1926); Prandtl-Glauert: divided by
// sqrt(1 - M^2). The fallback is linear in alpha below stall, so the table reproduces it to roundoff.
constexpr double kThinTol = 1e-9;
}  // namespace

namespace {
// The lookup as it was before the shared brackets: one grid, its own bracket searches (the oracle).
template <class T>
T separate_lookup(const CoefficientGrid& g, const T& alpha_deg, const T& mach) {
  const double av = value_of(alpha_deg);
  const T a = av > g.alpha_deg.front() && av < g.alpha_deg.back()
                  ? alpha_deg
                  : T(std::clamp(av, g.alpha_deg.front(), g.alpha_deg.back()));
  const std::size_t i = bracket(g.alpha_deg, value_of(a));
  const T ta = (a - g.alpha_deg[i]) / (g.alpha_deg[i + 1] - g.alpha_deg[i]);
  if (g.mach.size() == 1) return g.at(i, 0) + ta * (g.at(i + 1, 0) - g.at(i, 0));
  const double mv = value_of(mach);
  const T m = mv > g.mach.front() && mv < g.mach.back() ? mach : T(std::clamp(mv, g.mach.front(), g.mach.back()));
  const std::size_t j = bracket(g.mach, value_of(m));
  const T tm = (m - g.mach[j]) / (g.mach[j + 1] - g.mach[j]);
  const T lo = g.at(i, j) + tm * (g.at(i, j + 1) - g.at(i, j));
  const T hi = g.at(i + 1, j) + tm * (g.at(i + 1, j + 1) - g.at(i + 1, j));
  return lo + ta * (hi - lo);
}

// Query values on an axis: every node, just either side of it, the midpoints and beyond both ends.
std::vector<double> queries_of(const std::vector<double>& x, double beyond) {
  std::vector<double> q = {x.front() - beyond, x.back() + beyond};
  for (std::size_t k = 0; k < x.size(); ++k) {
    q.insert(q.end(), {x[k], std::nextafter(x[k], -1e300), std::nextafter(x[k], 1e300), x[k] - 1e-7, x[k] + 1e-7});
    if (k + 1 < x.size()) q.push_back(0.5 * (x[k] + x[k + 1]));
  }
  return q;
}
}  // namespace

// coefficients() searches each axis once and reuses the bracket for the coefficients on the same axis:
// bit for bit the three separate lookups, values and derivatives, on every table layout (all axes
// shared, some, none; cm sharing cd's and not cl's), at the nodes, between them and clamped outside.
TEST(AirfoilTable, SharedBracketsEqualSeparateLookups) {
  const std::vector<double> a1 = {-180, -20, -5, 0, 3, 10, 90, 180}, a2 = {-180, -10, 0, 12, 180};
  const std::vector<double> narrow = {-20, -4, 0, 6, 20};  // partial coverage: alpha clamped too
  std::vector<AirfoilTable> tables = {
      test_table(), thin_airfoil_table(), *bundled_airfoil("report_fig11"),
      AirfoilTable("all shared", grid_of(a1, {0.0, 0.4, 0.8}, 1.0), grid_of(a1, {0.0, 0.4, 0.8}, 2.0),
                   grid_of(a1, {0.0, 0.4, 0.8}, -1.0), "test", "built-in"),
      AirfoilTable("cm on cd", grid_of(a1, {0.0, 0.4, 0.8}, 1.0), grid_of(a2, {0.0, 0.3}, 2.0),
                   grid_of(a2, {0.0, 0.3}, -1.0), "test", "built-in"),
      AirfoilTable("partial", grid_of(narrow, {0.2, 0.6}, 1.0), grid_of(narrow, {0.2, 0.6}, 2.0),
                   grid_of(narrow, {0.4}, -1.0), "test", "built-in", AlphaCoverage::partial)};
  const auto& fig11 = tables[2].shared_axes();  // Mach axes shared, alpha lists differ (66 and 67 rows)
  EXPECT_TRUE(fig11.cd_mach_as_cl);
  EXPECT_FALSE(fig11.cd_alpha_as_cl);
  EXPECT_TRUE(tables[4].shared_axes().cm_alpha_as_cd && tables[4].shared_axes().cm_mach_as_cd);
  EXPECT_FALSE(tables[4].shared_axes().cm_alpha_as_cl);
  using D = Dual<2>;
  int compared = 0;
  for (const auto& t : tables) {
    std::vector<double> alphas, machs;
    for (const CoefficientGrid* g : {&t.cl(), &t.cd(), &t.cm()}) {
      const auto qa = queries_of(g->alpha_deg, 7.0), qm = queries_of(g->mach, 0.2);
      alphas.insert(alphas.end(), qa.begin(), qa.end());
      machs.insert(machs.end(), qm.begin(), qm.end());
    }
    alphas.insert(alphas.end(), {-540.0, 190.0, 359.0});  // wrapped into [-180, 180)
    for (double a_deg : alphas)
      for (double m : machs) {
        const double a_rad = a_deg * kDegToRad;
        const double aw = wrap_alpha_deg(a_rad / kDegToRad);
        const AirfoilCoefficients c = t.coefficients(a_rad, m);
        ASSERT_EQ(c.cl, separate_lookup(t.cl(), aw, m)) << t.name() << " " << a_deg << " " << m;
        ASSERT_EQ(c.cd, separate_lookup(t.cd(), aw, m)) << t.name() << " " << a_deg << " " << m;
        ASSERT_EQ(c.cm, separate_lookup(t.cm(), aw, m)) << t.name() << " " << a_deg << " " << m;
        const D ad = D::seed(a_rad, 0), md = D::seed(m, 1);
        const auto cd = generic::coefficients(t, ad, md);
        const D awd = generic::wrapped_deg(D(ad / kDegToRad));
        const D ref[3] = {separate_lookup(t.cl(), awd, md), separate_lookup(t.cd(), awd, md),
                          separate_lookup(t.cm(), awd, md)};
        const D got[3] = {cd.cl, cd.cd, cd.cm};
        for (int k = 0; k < 3; ++k) {
          ASSERT_EQ(got[k].v, ref[k].v) << t.name() << " " << a_deg << " " << m;
          ASSERT_EQ(got[k].d[0], ref[k].d[0]) << t.name() << " " << a_deg << " " << m;
          ASSERT_EQ(got[k].d[1], ref[k].d[1]) << t.name() << " " << a_deg << " " << m;
        }
        ++compared;
      }
  }
  EXPECT_GT(compared, 10000);
}

// locate()'s interval search (a proportional guess and a walk) is the binary search ff::bracket, entry
// for entry, on the tables' own axes and irregular ones: at every node, one ulp either side, between
// nodes, at the ends and for NaN (the queries locate() passes: clamped to the axis).
TEST(AirfoilTable, IntervalSearchIsTheBinarySearch) {
  const auto fig11 = bundled_airfoil("report_fig11");
  std::vector<std::vector<double>> axes = {fig11->cl().alpha_deg, fig11->cd().alpha_deg, fig11->cl().mach,
                                           {0.0, 1.0}, {-180, -179.9, 0, 0.001, 180}, {-3, 50, 51, 52, 53, 54, 55, 400}};
  int compared = 0;
  for (const auto& x : axes) {
    std::vector<double> q = {x.front(), x.back(), std::nan("")};
    for (std::size_t i = 0; i < x.size(); ++i) {
      q.push_back(x[i]);
      if (i > 0) q.push_back(std::nextafter(x[i], -1e300));
      if (i + 1 < x.size()) {
        q.push_back(std::nextafter(x[i], 1e300));
        for (double f : {0.1, 0.5, 0.9}) q.push_back(x[i] + f * (x[i + 1] - x[i]));
      }
    }
    for (double v : q) {
      ASSERT_EQ(generic::bracket_in_range(x, v), bracket(x, v)) << v;
      ++compared;
    }
  }
  EXPECT_GT(compared, 700);
}

// The search from a caller's last interval (generic::bracket_from, AxisHints: the feather-stop strips') walks
// to the same interval as the binary search from every start, inside the axis, at its ends and beyond.
TEST(AirfoilTable, IntervalSearchFromAHintIsTheBinarySearch) {
  const auto fig11 = bundled_airfoil("report_fig11");
  std::vector<std::vector<double>> axes = {fig11->cl().alpha_deg, fig11->cl().mach, {0.0, 1.0},
                                           {-3, 50, 51, 52, 53, 54, 55, 400}};
  int compared = 0;
  for (const auto& x : axes) {
    std::vector<double> q = {x.front(), x.back(), std::nan("")};
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
      for (double f : {0.0, 0.5, 0.999}) q.push_back(x[i] + f * (x[i + 1] - x[i]));
    for (double v : q)
      for (std::size_t hint = 0; hint < x.size() + 3; ++hint) {
        ASSERT_EQ(generic::bracket_from(x, v, hint), bracket(x, v)) << v << " from " << hint;
        ++compared;
      }
  }
  EXPECT_GT(compared, 1000);
}

// wrap_alpha_deg skips fmod inside [-180, 180) deg: bit for bit the fmod formula, inside and outside.
TEST(AirfoilTable, AlphaWrapIsTheFmodFormula) {
  const auto by_fmod = [](double x) {
    double a = std::fmod(x + 180.0, 360.0);
    if (a < 0.0) a += 360.0;
    a -= 180.0;
    return a >= 180.0 ? a - 360.0 : a;
  };
  std::vector<double> q = {-180.0, 180.0, -0.0, 0.0, 1e-300, -1e-300, 179.99999999999997, 540.0, -540.0, 1e6, -7.3e5};
  for (int i = -4000; i <= 4000; ++i) q.push_back(0.137 * i);
  for (double e : {-180.0, 180.0, 540.0}) q.insert(q.end(), {std::nextafter(e, -1e300), std::nextafter(e, 1e300)});
  for (double v : q) ASSERT_EQ(std::signbit(wrap_alpha_deg(v)), std::signbit(by_fmod(v))) << v;
  for (double v : q) ASSERT_EQ(wrap_alpha_deg(v), by_fmod(v)) << v;
}

TEST(ThinAirfoilTable, LiftSlopeAndPrandtlGlauert) {
  const auto t = thin_airfoil_table();
  EXPECT_NE(t.provenance().find("thin-airfoil fallback"), std::string::npos);
  const double a = 5.0 * kDegToRad;
  EXPECT_NEAR(t.coefficients(a, 0.0).cl, 2.0 * kPi * a, kThinTol);
  EXPECT_NEAR(t.coefficients(a, 0.6).cl, 2.0 * kPi * a / 0.8, kThinTol);  // sqrt(1 - 0.36) = 0.8
  // Limited: above the limit Mach number (0.9) the factor stays at 1/sqrt(1 - 0.81).
  EXPECT_NEAR(t.coefficients(a, 0.97).cl, 2.0 * kPi * a / std::sqrt(1.0 - 0.81), kThinTol);
  EXPECT_NEAR(t.coefficients(-a, 0.0).cl, -2.0 * kPi * a, kThinTol);
  EXPECT_NEAR(t.coefficients(a, 0.3).cd, ThinAirfoilOptions{}.cd0, kThinTol);
  EXPECT_EQ(t.coefficients(a, 0.3).cm, 0.0);
}

TEST(ThinAirfoilTable, FlatPlateBeyondStall) {
  const auto t = thin_airfoil_table();
  // Flat plate: CL = CD90/2 sin 2a = 1 at 45 deg, CD = CD90 = 2 at 90 deg (Hoerner 1965); at grid points.
  EXPECT_NEAR(t.coefficients(45.0 * kDegToRad, 0.5).cl, 1.0, kThinTol);
  EXPECT_NEAR(t.coefficients(90.0 * kDegToRad, 0.5).cd, 2.0, kThinTol);
  // Reverse flow: at 170 deg the plate sees -10 deg from its trailing edge, so CL < 0 (sin 340 deg).
  EXPECT_NEAR(t.coefficients(170.0 * kDegToRad, 0.0).cl, std::sin(340.0 * kDegToRad), kThinTol);
  // Continuous through the stall blend: no step larger than the attached slope over 1 deg.
  double prev = t.coefficients(10.0 * kDegToRad, 0.0).cl;
  for (double a = 10.25; a <= 30.0; a += 0.25) {
    const double c = t.coefficients(a * kDegToRad, 0.0).cl;
    EXPECT_LT(std::abs(c - prev), 2.0 * kPi * 0.25 * kDegToRad * 1.001) << a;
    prev = c;
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
