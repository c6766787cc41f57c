// p-k iteration per root and airspeed, roots tracked across airspeed by eigenvector correlation.
#include "analysis/flutter/pk_method.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/eigen_solvers.hpp"
#include "core/thread_pool.hpp"

namespace ff::analysis {
namespace {

// Below this reduced frequency Q_I / k is replaced by its value at kMinK: C(k) has a k ln k term, so
// Q_I / k grows like ln k for aperiodic roots; 1e-4 is far below any oscillatory root of interest.
constexpr double kMinK = 1e-4;


void check_options(const PkOptions& o, Eigen::Index n) {
  if (o.velocities.empty()) throw std::invalid_argument("p-k method: no airspeeds given");
  double last = 0.0;
  for (double v : o.velocities) {
    if (!(v > last) || !std::isfinite(v))
      throw std::invalid_argument(fmt::format("p-k method: airspeeds must be finite, > 0 and ascending, found {}", v));
    last = v;
  }
  if (!(o.density > 0.0) || !std::isfinite(o.density))
    throw std::invalid_argument(fmt::format("p-k method: density must be > 0, found {}", o.density));
  if (o.modal_basis < 0 || o.modal_basis > n)
    throw std::invalid_argument(fmt::format("p-k method: modal_basis must be 0..{}, found {}", n, o.modal_basis));
  if (o.mode_count < 0) throw std::invalid_argument(fmt::format("p-k method: mode_count must be >= 0, found {}", o.mode_count));
  if (o.max_iterations < 1)
    throw std::invalid_argument(fmt::format("p-k method: max_iterations must be >= 1, found {}", o.max_iterations));
  if (!(o.frequency_tolerance > 0.0))
    throw std::invalid_argument(fmt::format("p-k method: frequency_tolerance must be > 0, found {}", o.frequency_tolerance));
}



// One root followed over all airspeeds (roots do not interact: each is its own task).
struct RootTrack {
  std::vector<FlutterPoint> points;
  std::string name;
  int iterations = 0;
  int unconverged = 0;
  int first_failure_velocity = -1;  // index of the first airspeed where it did not converge
  int first_failure_iterations = 0;
};

using cd = std::complex<double>;

// Later iterates at one airspeed follow the root picked there by Newton's method on T(p) x = 0 (below) only while
// the pick was unambiguous: its MAC above every other root's by this margin, and the root staying within this
// fraction of its distance to the nearest other eigenvalue of the pick's solution. Otherwise every iterate is
// matched by MAC over all roots, as the first.
constexpr double kMacMargin = 0.2;
constexpr double kFollowReach = 0.25;
// Newton steps on T(p) x = 0 end when the step in p is below this fraction of |p| (quadratic convergence: the
// eigenvalue is then at round-off); at most kNewtonSteps, or the iterate is solved in full.
constexpr double kNewtonTolerance = 1e-13;
constexpr int kNewtonSteps = 8;

// The state matrix's eigenproblem in its n x n form: T(p) x = (p^2 M + p C + K) x = 0 (Hassig's equation at the
// iterate's k; the state vector is [x; p x]). Newton's method on T(p) x = 0, u^H x = 1 with u = x0 / |x0|^2:
// solve T(p) z = T'(p) x, then p <- p - 1 / (u^H z), x <- z / (u^H z). One complex n x n LU per step instead of
// the 2n x 2n eigen-solution with all eigenvectors.
struct NewtonWork {
  Eigen::MatrixXcd mass, t;
  Eigen::VectorXcd rhs, z, u;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu;
};
bool newton_root(const Eigen::MatrixXd& ke, const Eigen::MatrixXd& ce, cd& p, Eigen::VectorXcd& x, NewtonWork& w) {
  w.u = x / x.squaredNorm();
  for (int step = 0; step < kNewtonSteps; ++step) {
    w.t = (p * p) * w.mass + p * ce.cast<cd>() + ke.cast<cd>();
    w.lu.compute(w.t);
    w.rhs.noalias() = (2.0 * p) * (w.mass * x);
    w.rhs.noalias() += ce.cast<cd>() * x;
    w.z = w.lu.solve(w.rhs);
    const cd d = w.u.dot(w.z);
    if (!std::isfinite(d.real()) || !std::isfinite(d.imag()) || d == cd(0.0)) return false;
    const cd dp = 1.0 / d;
    p -= dp;
    x = w.z / d;
    if (std::abs(dp) <= kNewtonTolerance * std::abs(p)) return x.allFinite();
  }
  return false;
}

RootTrack track_root(const FlutterModel& full, const FlutterModel& model, bool reduced, const PkOptions& options,
                     Eigen::Index start, int index, const Eigen::LLT<Eigen::MatrixXd>& mass_llt, const Eigen::MatrixXd& g_struct) {
  const Eigen::Index n = model.size();
  const double br = model.reference_semichord();
  const Eigen::MatrixXd& k_struct = model.stiffness();
  RootTrack out;
  double omega = model.in_vacuo_frequencies()(start);
  Eigen::VectorXcd shape = model.in_vacuo_modes().col(start).cast<std::complex<double>>();
  Eigen::MatrixXd state = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  state.topRightCorner(n, n).setIdentity();
  RealEigenSolve es;
  NewtonWork nw;
  nw.mass = model.mass().cast<cd>();
  Eigen::MatrixXd ke(n, n), ce(n, n);
  for (std::size_t iv = 0; iv < options.velocities.size(); ++iv) {
    const double v = options.velocities[iv];
    double w = omega;
    std::complex<double> p;
    Eigen::VectorXcd q = shape;
    bool converged = false;
    bool follow = false;  // the iterate's root continued by Newton from the last one
    cd picked;            // the root of the last full solution and its reach
    double reach = 0.0;
    int it = 0;
    for (; it < options.max_iterations && !converged; ++it) {
      const double k = std::max(w * br / v, kMinK);
      const Eigen::MatrixXcd qa = model.aero_matrix_v2(k, options.density);
      ke = k_struct - v * v * qa.real();
      ce = g_struct / std::max(w, kMinK * v / br) - (v * br / k) * qa.imag();
      ++out.iterations;
      if (follow) {
        cd pn = p;
        Eigen::VectorXcd xn = q;
        follow = newton_root(ke, ce, pn, xn, nw) && pn.imag() > 0.0 && std::abs(pn - picked) <= reach;
        if (follow) {
          q = xn.normalized();
          p = pn;
        }
      }
      if (!follow) {
        // the root whose shape correlates best (MAC) with the root's shape at the previous airspeed
        state.bottomLeftCorner(n, n) = -mass_llt.solve(ke);
        state.bottomRightCorner(n, n) = -mass_llt.solve(ce);
        if (!es.compute(state, true)) break;
        Eigen::Index at = -1;
        double best = -1.0, second = -1.0;
        for (Eigen::Index r = 0; r < 2 * n; ++r) {
          if (es.eigenvalues()(r).imag() < 0.0) continue;
          const double c = mac(shape, es.eigenvectors().col(r).head(n));
          if (c > best) {
            second = best;
            best = c;
            at = r;
          } else if (c > second) {
            second = c;
          }
        }
        if (at < 0) break;
        q = es.eigenvectors().col(at).head(n).normalized();
        p = es.eigenvalues()(at);
        picked = p;
        double gap = std::numeric_limits<double>::infinity();
        for (Eigen::Index r = 0; r < 2 * n; ++r)
          if (r != at) gap = std::min(gap, std::abs(es.eigenvalues()(r) - p));
        reach = kFollowReach * gap;
        follow = options.follow_by_newton && p.imag() > 0.0 && best - second >= kMacMargin;
      }
      const double wn = p.imag();
      converged = std::abs(wn - w) <= options.frequency_tolerance * std::max(wn, omega);
      w = wn;
    }
    if (!converged) {
      ++out.unconverged;
      if (out.first_failure_velocity < 0) {
        out.first_failure_velocity = static_cast<int>(iv);
        out.first_failure_iterations = it;
      }
    }
    FlutterPoint pt;
    pt.velocity = v;
    pt.frequency = w;
    pt.k = w * br / v;
    pt.eigenvalue = p;
    pt.valid = w > kMinK * v / br;
    pt.damping = pt.valid ? 2.0 * p.real() / p.imag() : 0.0;
    if (out.name.empty() && pt.valid) {
      const Eigen::VectorXcd qf = reduced ? Eigen::VectorXcd(full.in_vacuo_modes().leftCols(n).cast<std::complex<double>>() * q) : q;
      out.name = dominant_content(full, qf, options.mode_names, index);
    }
    out.points.push_back(pt);
    omega = w;
    shape = q;
  }
  return out;
}

}  // namespace

FlutterResult solve_pk_method(const FlutterModel& full, const PkOptions& options) {
  check_options(options, full.size());
  std::optional<FlutterModel> reduced;
  if (options.modal_basis > 0) reduced.emplace(full.modal_reduction(options.modal_basis, options.mode_names));
  const FlutterModel& model = reduced ? *reduced : full;
  const Eigen::Index n = model.size();
  const Eigen::MatrixXd g_struct = model.complex_stiffness().imag();
  const Eigen::LLT<Eigen::MatrixXd> mass_llt(model.mass());

  FlutterResult result;
  result.method = "pk";
  result.density = options.density;
  result.damping_threshold = options.damping_threshold;

  // the rigid-body modes (the lowest in-vacuo frequencies) are not tracked
  std::vector<Eigen::Index> start;
  for (Eigen::Index j = model.rigid_mode_count(); j < n; ++j) start.push_back(j);
  if (options.mode_count > 0 && start.size() > static_cast<std::size_t>(options.mode_count))
    start.resize(static_cast<std::size_t>(options.mode_count));
  const std::size_t nm = start.size();
  std::vector<RootTrack> tracks(nm);
  parallel_for(nm, options.jobs, [&](std::size_t m) {
    tracks[m] = track_root(full, model, reduced.has_value(), options, start[m], static_cast<int>(m), mass_llt, g_struct);
  });

  result.modes.resize(nm);
  int unconverged = 0;
  int fail_v = -1;
  std::size_t fail_m = 0;
  for (std::size_t m = 0; m < nm; ++m) {
    auto& t = tracks[m];
    result.summary.counters.iterations += t.iterations;
    unconverged += t.unconverged;
    // the first failure in (airspeed, root) order, as a sweep over airspeeds would meet it
    if (t.first_failure_velocity >= 0 && (fail_v < 0 || t.first_failure_velocity < fail_v)) {
      fail_v = t.first_failure_velocity;
      fail_m = m;
    }
    result.modes[m].name = t.name.empty() ? fmt::format("mode {}", m + 1) : t.name;
    result.modes[m].points = std::move(t.points);
  }
  make_names_unique(result.modes);
  find_crossings(result);
  if (unconverged > 0)
    result.summary = {Status::not_converged,
                      fmt::format("p-k method: {} root(s) did not converge, first: root {} at V = {:.6g} m/s after {} iterations",
                                  unconverged, fail_m + 1, options.velocities[static_cast<std::size_t>(fail_v)],
                                  tracks[fail_m].first_failure_iterations),
                      {result.summary.counters.iterations}};
  else
    result.summary.message = fmt::format("p-k method: {} airspeeds, {} roots, {} crossing(s)", options.velocities.size(), nm,
                                         result.crossings.size());
  return result;
}

}  // namespace ff::analysis
