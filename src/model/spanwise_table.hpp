// One spanwise property table for blades, wings and folding beams, and the one quadrature rule over it.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace ff::model {

/// How properties vary between tabulated stations.
enum class Interpolation {
  linear,  ///< piecewise linear between stations
  step,    ///< value at station k holds from s_k up to s_{k+1} (segment tables such as Table I-II)
};

/// Gauss-Legendre rule on [-1, 1]: `points` = 3, 4 or 6 (exact to degree 5, 7, 11).
struct GaussRule {
  const double* x;
  const double* w;
  int n;
};
[[nodiscard]] GaussRule gauss_rule(int points);

/// THE quadrature rule of the project's spanwise tables: [a, b] is split at every `breaks` value inside
/// it (so each piece has polynomial properties) and each piece is integrated by `points`-point
/// Gauss-Legendre. Exact for polynomial integrands of degree 2 points - 1 on each piece; never samples a
/// piece end, so a step table's jump is never straddled. Returns 0 unless b > a.
template <class F>
[[nodiscard]] double integrate_pieces(const std::vector<double>& breaks, double a, double b, F&& f, int points = 3) {
  if (!(b > a)) return 0.0;
  const GaussRule g = gauss_rule(points);
  std::vector<double> cuts{a};
  for (double s : breaks)
    if (s > a && s < b) cuts.push_back(s);
  cuts.push_back(b);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]), half = 0.5 * (cuts[i + 1] - cuts[i]);
    for (int q = 0; q < g.n; ++q) sum += g.w[q] * half * f(mid + half * g.x[q]);
  }
  return sum;
}

/// Spanwise table: stations strictly increasing (metres along the beam axis: blade radius from the shaft,
/// wing span along the elastic axis from its origin) and named SI columns of the same length. Values
/// are clamped to the end values outside the stations.
struct SpanwiseTable {
  Interpolation interpolation = Interpolation::linear;
  std::vector<double> station;
  std::map<std::string, std::vector<double>> column;

  [[nodiscard]] std::size_t size() const { return station.size(); }
  [[nodiscard]] bool has(std::string_view name) const;
  /// The column's values; throws std::out_of_range naming the column when absent.
  [[nodiscard]] const std::vector<double>& values(std::string_view name) const;
  /// Interpolated value of a column at s; `fallback` when the column is absent or the table empty.
  [[nodiscard]] double at(std::string_view name, double s, double fallback = 0.0) const;
  /// Integral over [a, b] of f(s) by integrate_pieces split at this table's stations.
  template <class F>
  [[nodiscard]] double integrate(double a, double b, F&& f, int points = 3) const {
    return integrate_pieces(station, a, b, static_cast<F&&>(f), points);
  }
  /// Integral over [a, b] of one column.
  [[nodiscard]] double integrate_column(std::string_view name, double a, double b) const;
  /// Multiplies one column by a factor (overrides such as `gj: {scale: 12}`).
  void scale(std::string_view name, double factor);
};

/// Column names of the blade, wing and folding-beam tables (SI). One list, shared by every reader and
/// assembly function, so a column means the same thing everywhere.
/// Smallest admissible ratio of a stiffness to the largest of its spanwise table (checked by the readers and by
/// validate()): real blades and wings vary by a few orders of magnitude root to tip, and a stiffness nine orders
/// below the rest is a typing error whose products underflow in the structural solvers.
constexpr double kStiffnessMinFraction = 1e-9;

namespace column {
inline constexpr const char* mass_per_length = "mass_per_length";      ///< [kg/m]
inline constexpr const char* ei_flap = "ei_flap";                      ///< blade: out of the chord plane [N m^2]
inline constexpr const char* ei_lag = "ei_lag";                        ///< blade: in the chord plane [N m^2]
inline constexpr const char* ei_beam = "ei_beam";                      ///< wing: out of the wing plane [N m^2]
inline constexpr const char* ei_chord = "ei_chord";                    ///< wing: in the wing plane [N m^2]
inline constexpr const char* gj = "gj";                                ///< [N m^2]
inline constexpr const char* ea = "ea";                                ///< [N]
inline constexpr const char* torsional_inertia = "torsional_inertia";  ///< per length about the beam axis [kg m]
inline constexpr const char* cg_offset = "cg_offset";                  ///< chordwise cg ahead of the axis [m]
inline constexpr const char* twist = "twist";                          ///< built-in twist [rad]
inline constexpr const char* chord = "chord";                          ///< [m]
inline constexpr const char* elastic_axis = "elastic_axis";            ///< fraction of chord aft of the LE
inline constexpr const char* thickness_ratio = "thickness_ratio";      ///< wing: t/c (wing-rotor interference)
inline constexpr const char* ei_vertical = "ei_vertical";              ///< fuselage: X_F-Z_F plane [N m^2]
inline constexpr const char* ei_lateral = "ei_lateral";                ///< fuselage: X_F-Y_F plane [N m^2]
inline constexpr const char* roll_inertia = "roll_inertia";            ///< fuselage: per length about its axis [kg m]
}  // namespace column

}  // namespace ff::model
