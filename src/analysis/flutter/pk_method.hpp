// The p-k method: true damping at given airspeeds, iterating each root on k = omega b_r / V.
#pragma once

#include <string>
#include <vector>

#include "analysis/flutter/flutter_model.hpp"
#include "analysis/flutter/flutter_result.hpp"

namespace ff::analysis {

struct PkOptions {
  std::vector<double> velocities;  ///< airspeeds [m/s], ascending, > 0
  double density = 0.0;            ///< rho [kg/m^3]
  int modal_basis = 0;             ///< as KMethodOptions::modal_basis
  /// Track the lowest this many elastic in-vacuo modes (0: all elastic modes). Rigid-body modes
  /// (omega = 0) are not tracked.
  int mode_count = 0;
  int max_iterations = 50;           ///< per root and airspeed
  double frequency_tolerance = 1e-7; ///< relative change of omega that ends the k iteration
  double damping_threshold = 0.0;
  /// After each airspeed's first iterate (matched by MAC over all roots), follow the picked root by Newton's
  /// method on the n x n equation while the pick is unambiguous (docs/THEORY.md, p-k method); false: every
  /// iterate a full eigen-solution matched by MAC. The same roots to round-off (tests, docs/VALIDATION.md).
  bool follow_by_newton = true;
  std::vector<std::string> mode_names;  ///< as KMethodOptions::mode_names
  /// Threads over the roots (each root is followed on its own; the result is the same for any value).
  int jobs = 1;
};

/// Hassig's p-k form: with F = V^2 Q(k) q (Q = Q_R + i Q_I) and i q = q' b_r / (k V) for the matched root,
///   [M p^2 + (G / omega - V b_r Q_I / k) p + (K - V^2 Q_R)] q = 0,
/// G the hysteretic part of the complex stiffness. Each root starts at its in-vacuo frequency at the first
/// speed and at its previous value after; the root followed is the one whose shape correlates best (MAC)
/// with the root's previous shape (the later iterates at one airspeed continue it by Newton's method while that
/// pick is unambiguous: PkOptions::follow_by_newton). Damping g = 2 Re(p)/Im(p) (NASTRAN's p = omega (g/2 + i)).
/// A root that does not converge in max_iterations sets status not_converged (its last iterate is kept).
/// Throws std::invalid_argument for bad options.
[[nodiscard]] FlutterResult solve_pk_method(const FlutterModel& model, const PkOptions& options);

}  // namespace ff::analysis
