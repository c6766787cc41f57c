// Modes of a linear system: frequency, damping, participation in named coordinates, whirl sense, and mode
// tracking across a parameter by eigenvector continuity (MAC) with a crossing / veering rule.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "data/stability.hpp"  // CoordinateInfo, Mode, Track, TrackingOptions

namespace ff::stability {

/// Modes from eigenvalues and fixed-frame state eigenvectors (columns: displacements, rates, extra);
/// one per complex-conjugate pair (the omega >= 0 one) and every real root; sorted by frequency, then
/// by decay rate. omega_rotor for per-rev values.
[[nodiscard]] std::vector<Mode> modes_from(const Eigen::VectorXcd& eigenvalues, const Eigen::MatrixXcd& vectors,
                                           const CoordinateInfo& info, double omega_rotor);

/// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2).
[[nodiscard]] double mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

/// Tracks across points (in order). Names at the first appearance: dominant coordinate and whirl,
/// a "#k" suffix for repeats; deterministic (no dependence on the eigen-solver's order). `failed[p]`
/// true: point p has no solution (a failed trim); it is stepped over, each track continuing from its last
/// point with a mode, and it does not count as a point the track missed. Empty: every point solved.
[[nodiscard]] std::vector<Track> track_modes(const std::vector<std::vector<Mode>>& points,
                                             const TrackingOptions& options = {},
                                             const std::vector<bool>& failed = {});

/// Index of the mode of `candidates` that continues `previous` (highest MAC, ties by eigenvalue); -1 if none.
[[nodiscard]] int continue_mode(const Mode& previous, const std::vector<Mode>& candidates,
                                const TrackingOptions& options = {});

}  // namespace ff::stability
