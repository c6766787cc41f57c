// Blade strips of the feather-stop model from the blade property table (mass points, strip widths).
#pragma once

#include <vector>

#include "data/featherstop_model.hpp"
#include "structure/blade_structure.hpp"

namespace ff::assembly {

/// Blade strips from a blade property table: strip k spans [edges[k], edges[k+1]], its mass point at the
/// strip's mass centre radius; mass, cg offset (mass-weighted), pitch inertia about the cg (the table's
/// I_f about the feathering axis less m y_cg^2), chord and twist (width averages) integrated over the
/// strip by the spanwise tables' one quadrature rule; ac_offset for every strip. A strip without chord
/// (root cutout) gets width 0 (no airload). Throws std::invalid_argument for fewer than two edges, edges
/// not increasing, or a strip without mass.
[[nodiscard]] std::vector<featherstop::BladeStation> blade_strips(const structure::BladeSectionTable& table,
                                                                  const std::vector<double>& edges, double ac_offset);
/// Edges of `count` strips of equal width from `root` to `tip`.
[[nodiscard]] std::vector<double> equal_strip_edges(double root, double tip, int count);
/// Edges for strips centred on the given radii: midpoints between them, `root` and `tip` at the ends.
[[nodiscard]] std::vector<double> strip_edges_around(const std::vector<double>& radii, double root, double tip);
/// Total mass of all blades' strips [kg].
[[nodiscard]] double blade_strip_mass(const std::vector<featherstop::BladeStation>& strips, int blade_count);

}  // namespace ff::assembly
