#include "analysis/stability/root_bracket.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <utility>
#include <vector>

namespace ff::stability {

BracketResult find_root(const MaybeFunction& f, double guess, const BracketSettings& s) {
  BracketResult r;
  std::vector<std::pair<double, double>> seen;  // evaluated (x, f), failures as NaN
  std::string failure;
  int failures = 0;
  double best_f = std::numeric_limits<double>::infinity();
  auto eval = [&](double x) -> std::optional<double> {
    for (const auto& [xs, fs] : seen)
      if (xs == x) return std::isnan(fs) ? std::nullopt : std::optional<double>(fs);
    ++r.evaluations;
    std::string why;
    std::optional<double> v = f(x, &why);
    if (v && !std::isfinite(*v)) {
      v.reset();
      why = "not finite";
    }
    seen.emplace_back(x, v ? *v : std::numeric_limits<double>::quiet_NaN());
    if (!v) {
      ++failures;
      failure = fmt::format("at {:.6g}: {}", x, why);
      return v;
    }
    if (std::abs(*v) < best_f) {
      best_f = std::abs(*v);
      r.x = x;
      r.f = *v;
    }
    return v;
  };
  auto budget = [&] { return r.evaluations < s.max_evaluations; };

  const double x0 = std::clamp(guess, s.lower, s.upper);
  r.x = x0;
  const auto f0 = eval(x0);
  if (f0 && std::abs(*f0) <= s.f_tolerance) {
    r.ok = true;
    r.a = r.b = x0;
    r.fa = r.fb = *f0;
    return r;
  }
  // Direction of the first ray: down the secant slope of the first two points.
  double dir = 1.0;
  if (x0 + s.step <= s.upper) {
    const auto f1 = eval(x0 + s.step);
    if (f0 && f1 && (*f1 - *f0) != 0.0) dir = (-*f0 / (*f1 - *f0)) >= 0.0 ? 1.0 : -1.0;
  } else {
    dir = -1.0;
  }
  double a = 0, b = 0, fa = 0, fb = 0;
  for (int ray = 0; ray < 2 && !r.bracketed; ++ray, dir = -dir) {
    std::optional<double> fp = f0;
    double xp = x0;
    for (double h = s.step; budget(); h *= 2.0) {
      const double x = std::clamp(x0 + dir * h, s.lower, s.upper);
      const auto fx = eval(x);
      if (fx && fp && (*fx > 0.0) != (*fp > 0.0)) {
        a = std::min(x, xp);
        b = std::max(x, xp);
        fa = x < xp ? *fx : *fp;
        fb = x < xp ? *fp : *fx;
        r.bracketed = true;
        break;
      }
      if (fx) {
        xp = x;
        fp = fx;
      }
      if (x == s.lower || x == s.upper) break;
    }
  }
  if (!r.bracketed) {
    r.reason = fmt::format("no sign change in [{:.6g}, {:.6g}] ({} evaluations, smallest |f| {:.4g} at {:.6g}{})",
                           s.lower, s.upper, r.evaluations, best_f, r.x,
                           failures > 0 ? fmt::format("; {} not evaluable, last {}", failures, failure) : "");
    return r;
  }
  const double fa0 = std::abs(fa), fb0 = std::abs(fb);
  double ga = fa, gb = fb;  // Illinois-weighted end values
  int side = 0;
  double width_before = b - a;
  int since_check = 0;
  bool bisect = false;
  double x_last = std::numeric_limits<double>::infinity();
  while (b - a > s.x_tolerance && budget()) {
    double x = bisect ? 0.5 * (a + b) : (a * gb - b * ga) / (gb - ga);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    if (!(x > a && x < b)) break;  // a and b adjacent doubles
    bisect = false;
    const double step = std::abs(x - x_last);
    x_last = x;
    const auto fx = eval(x);
    if (!fx) {
      r.reason = fmt::format("not evaluable inside the bracket [{:.6g}, {:.6g}] {}", a, b, failure);
      r.a = a, r.b = b, r.fa = fa, r.fb = fb;
      return r;
    }
    if (std::abs(*fx) <= s.f_tolerance || (step <= s.x_tolerance && std::abs(*fx) <= 1e-6 * std::max(fa0, fb0))) {
      r.ok = true;
      r.x = x;
      r.f = *fx;
      r.a = a, r.b = b, r.fa = fa, r.fb = fb;
      return r;
    }
    if ((*fx > 0.0) == (fb > 0.0)) {
      b = x;
      fb = gb = *fx;
      if (side == 1) ga *= 0.5;  // Illinois: halve the retained end's value
      side = 1;
    } else {
      a = x;
      fa = ga = *fx;
      if (side == -1) gb *= 0.5;
      side = -1;
    }
    if (++since_check == 3) {  // safeguard: the bracket must halve every three steps
      bisect = (b - a) > 0.5 * width_before;
      width_before = b - a;
      since_check = 0;
    }
  }
  r.a = a, r.b = b, r.fa = fa, r.fb = fb;
  r.x = std::abs(fa) <= std::abs(fb) ? a : b;
  r.f = std::abs(fa) <= std::abs(fb) ? fa : fb;
  const bool adjacent = !(0.5 * (a + b) > a && 0.5 * (a + b) < b);
  if (b - a > s.x_tolerance && !adjacent) {
    r.reason = fmt::format("bracket [{:.6g}, {:.6g}] not shrunk to {:.3g} in {} evaluations", a, b, s.x_tolerance,
                           r.evaluations);
    return r;
  }
  if (std::abs(r.f) > 1e-6 * std::max(fa0, fb0) && std::abs(r.f) > s.f_tolerance) {
    r.reason = fmt::format("sign change without a root: a jump of f from {:.4g} to {:.4g} at {:.8g}", fa, fb,
                           0.5 * (a + b));
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace ff::stability
