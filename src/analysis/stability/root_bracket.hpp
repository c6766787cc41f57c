// Safeguarded scalar root finding for the trims: bracket by expanding steps from a guess, then Illinois
// (modified regula falsi) with bisection fallback; unevaluable points and sign changes without a root named.
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace ff::stability {

struct BracketSettings {
  double step = 0;         ///< first trial step from the guess (> 0)
  double lower = 0;        ///< search interval [lower, upper]; the guess is clamped into it
  double upper = 0;
  double x_tolerance = 0;  ///< bracket width at which the root is accepted
  double f_tolerance = 0;  ///< |f| accepted as a root at once
  int max_evaluations = 80;
};

struct BracketResult {
  bool ok = false;
  double x = 0, f = 0;           ///< the root (ok) or the best point found
  double a = 0, b = 0;           ///< last bracket (a == b: none found)
  double fa = 0, fb = 0;
  int evaluations = 0;
  bool bracketed = false;
  std::string reason;            ///< why not ok
};

/// A scalar function that may fail at a point: nullopt with the reason in *why.
using MaybeFunction = std::function<std::optional<double>(double x, std::string* why)>;

/// Root of f in [lower, upper] near guess. Steps from the guess double (toward smaller |f| first, then the
/// other way) until f changes sign; the bracket is then shrunk by Illinois steps, with a bisection whenever
/// the bracket has not halved in three steps; converged when two successive estimates agree to x_tolerance
/// (with |f| below 1e-6 of the bracket's starting |f|) or the bracket is that narrow. A sign change whose bracket shrinks to x_tolerance while |f|
/// stays above 1e-6 of the bracket's starting |f| is a jump, not a root: ok = false with that reason.
[[nodiscard]] BracketResult find_root(const MaybeFunction& f, double guess, const BracketSettings& s);

}  // namespace ff::stability
