// Airfoil tables: validation, bilinear interpolation with alpha wrap-around, thin-airfoil fallback.
#include "aero/airfoil_table.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "aero/airloads_generic.hpp"
#include "core/diagnostics.hpp"
#include "core/interpolation.hpp"
#include "core/units.hpp"

namespace ff::aero {

double wrap_alpha_deg(double alpha_deg) {
  const double shifted = alpha_deg + 180.0;
  // fmod returns a value already in [0, 360) unchanged (exactly): skip the call, the usual case per strip.
  double a = shifted >= 0.0 && shifted < 360.0 ? shifted : std::fmod(shifted, 360.0);
  if (a < 0.0) a += 360.0;
  a -= 180.0;
  return a >= 180.0 ? a - 360.0 : a;  // guards the rounding of fmod near 360
}

double CoefficientGrid::interpolate(double alpha_deg_q, double mach_q) const {
  return generic::interpolate(*this, alpha_deg_q, mach_q);
}

namespace {

void validate_grid(const CoefficientGrid& g, const std::string& coeff, AlphaCoverage coverage,
                   const std::string& source, const std::string& table_name, Diagnostics& diag) {
  const std::string key = table_name + "." + coeff;
  auto issue = [&](const std::string& what, const std::string& expected, const std::string& found) {
    diag.add({source, 0, key + what, expected, found});
  };
  if (g.mach.empty()) issue(".mach", "at least one Mach number", "none");
  if (g.alpha_deg.size() < 2) issue(".alpha_deg", "at least two angles of attack", fmt::format("{}", g.alpha_deg.size()));
  if (!strictly_increasing(g.mach)) issue(".mach", "strictly increasing Mach numbers", fmt::format("[{}]", fmt::join(g.mach, ", ")));
  for (double m : g.mach)
    if (!std::isfinite(m) || m < 0.0) issue(".mach", "finite Mach numbers >= 0", fmt::format("{}", m));
  if (!strictly_increasing(g.alpha_deg)) {
    for (std::size_t i = 1; i < g.alpha_deg.size(); ++i)
      if (!(g.alpha_deg[i] > g.alpha_deg[i - 1]))
        issue(".alpha_deg", "strictly increasing angles of attack",
              fmt::format("{} after {} (entry {})", g.alpha_deg[i], g.alpha_deg[i - 1], i + 1));
  }
  if (g.values.size() != g.mach.size() * g.alpha_deg.size()) {
    issue(".values", fmt::format("{} x {} values", g.alpha_deg.size(), g.mach.size()), fmt::format("{}", g.values.size()));
    return;
  }
  for (std::size_t i = 0; i < g.alpha_deg.size(); ++i)
    for (std::size_t j = 0; j < g.mach.size(); ++j)
      if (!std::isfinite(g.at(i, j)))
        issue(".values", "finite values",
              fmt::format("{} at alpha {} deg, Mach {}", g.at(i, j), g.alpha_deg[i], g.mach[j]));
  if (coverage == AlphaCoverage::full_circle && g.alpha_deg.size() >= 2) {
    const double lo = g.alpha_deg.front();
    const double hi = g.alpha_deg.back();
    std::string gap;
    if (lo > -180.0) gap += fmt::format("[-180, {}) deg", lo);
    if (hi < 180.0) gap += fmt::format("{}({}, 180] deg", gap.empty() ? "" : " and ", hi);
    if (!gap.empty())
      issue(".alpha_deg", "angles of attack covering [-180, 180] deg",
            fmt::format("[{}, {}] deg, leaving {} without data", lo, hi, gap));
  }
}

}  // namespace

AirfoilTable::AirfoilTable(std::string name, CoefficientGrid cl, CoefficientGrid cd, CoefficientGrid cm,
                           std::string provenance, std::string source, AlphaCoverage coverage)
    : name_(std::move(name)), cl_(std::move(cl)), cd_(std::move(cd)), cm_(std::move(cm)),
      provenance_(std::move(provenance)), source_(std::move(source)), coverage_(coverage) {
  Diagnostics diag;
  validate_grid(cl_, "cl", coverage_, source_, name_, diag);
  validate_grid(cd_, "cd", coverage_, source_, name_, diag);
  validate_grid(cm_, "cm", coverage_, source_, name_, diag);
  diag.throw_if_any();
  shared_ = {cd_.alpha_deg == cl_.alpha_deg, cd_.mach == cl_.mach, cm_.alpha_deg == cl_.alpha_deg,
             cm_.mach == cl_.mach,           cm_.alpha_deg == cd_.alpha_deg, cm_.mach == cd_.mach};
}

AirfoilCoefficients AirfoilTable::coefficients(double alpha_rad, double mach) const {
  const auto c = generic::coefficients(*this, alpha_rad, mach);
  return {c.cl, c.cd, c.cm};
}

AirfoilTable thin_airfoil_table(const ThinAirfoilOptions& o) {
  // Angles: every degree plus the corners of the piecewise-linear stall blend, so the table is exact there.
  std::set<double> alphas;
  for (int a = -180; a <= 180; ++a) alphas.insert(a);
  for (double s : {1.0, -1.0}) {
    alphas.insert(s * o.stall_deg);
    alphas.insert(s * (o.stall_deg + o.blend_deg));
  }
  std::vector<double> mach;
  for (int k = 0; 0.05 * k < o.mach_limit - 1e-9; ++k) mach.push_back(0.05 * k);
  mach.push_back(o.mach_limit);

  const double cd0 = o.cd0;
  auto flat_cl = [&](double a) { return 0.5 * o.cd90 * std::sin(2.0 * a); };
  auto flat_cd = [&](double a) { return cd0 + (o.cd90 - cd0) * std::sin(a) * std::sin(a); };

  CoefficientGrid cl{mach, {alphas.begin(), alphas.end()}, {}};
  CoefficientGrid cd{mach, cl.alpha_deg, {}};
  const double a_stall = o.stall_deg * kDegToRad;
  const double a_end = (o.stall_deg + o.blend_deg) * kDegToRad;
  for (double a_deg : cl.alpha_deg) {
    const double a = a_deg * kDegToRad;
    const double abs_a = std::abs(a);
    const double sgn = a < 0.0 ? -1.0 : 1.0;
    for (double m : mach) {
      const double pg = 1.0 / std::sqrt(1.0 - std::min(m, o.mach_limit) * std::min(m, o.mach_limit));
      const double slope = 2.0 * kPi * pg;
      double cl_v = 0.0;
      double cd_v = 0.0;
      if (abs_a <= a_stall) {
        cl_v = slope * a;
        cd_v = cd0;
      } else if (abs_a < a_end) {
        const double s = (abs_a - a_stall) / (a_end - a_stall);
        cl_v = (1.0 - s) * slope * sgn * a_stall + s * flat_cl(sgn * a_end);
        cd_v = (1.0 - s) * cd0 + s * flat_cd(a_end);
      } else {
        cl_v = flat_cl(a);
        cd_v = flat_cd(a);
      }
      cl.values.push_back(cl_v);
      cd.values.push_back(cd_v);
    }
  }
  CoefficientGrid cm{{0.0}, {-180.0, 180.0}, {0.0, 0.0}};
  return AirfoilTable("thin airfoil", std::move(cl), std::move(cd), std::move(cm),
                      fmt::format("thin-airfoil fallback (2 pi alpha, Prandtl-Glauert limited at M {}, CD0 {}, "
                                  "stall {} deg, flat plate beyond)",
                                  o.mach_limit, o.cd0, o.stall_deg),
                      "built-in");
}

}  // namespace ff::aero
