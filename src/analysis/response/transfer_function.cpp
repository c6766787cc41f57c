// Residues at flutter roots, root truncation, eq. 210 marching and eq. 211 gain.
#include "analysis/response/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "analysis/flutter/k_method.hpp"
#include "analysis/flutter/pk_method.hpp"
#include "analysis/response/state_space.hpp"
#include "core/diagnostics.hpp"
#include "core/eigen_solvers.hpp"

namespace ff::analysis {
namespace {

using cd = std::complex<double>;

// The p-k solver's floor on k (Q_I / k grows like ln k for aperiodic roots); the same value here so that
// aperiodic roots are those of the same equations.
constexpr double kSmallestReducedFrequency = 1e-4;
// A root whose |Im p| is below this fraction of |p| is real (aperiodic); eigen-solutions of real matrices give
// real roots with imaginary parts of round-off size.
constexpr double kRealRootTol = 1e-8;
// Airspeed ladder for the p-k tracking: from V / 8 up to V, so each root is followed continuously from its
// in-vacuo shape (solve_pk_method starts at the in-vacuo frequencies).
constexpr int kPkLadder = 8;
// Fixed-point refinements of the k-method match k = omega(k) b_r / V after interpolating along the V-g curve.
constexpr int kKMatchIterations = 6;
// Singular values of a root's stacked numerators [n0; n1] below this fraction of the largest are round-off of
// their rank-2 product form (the march drops them: a change of 1e-12 of the term, far below the answers' 1e-4).
constexpr double kNumeratorRankTol = 1e-12;

// Channels: q (identity) then the system's outputs.
Eigen::MatrixXd channel_matrix(const ResponseSystem& s) {
  const Eigen::Index n = s.model.size();
  Eigen::MatrixXd c(n + s.outputs.rows(), n);
  c.topRows(n).setIdentity();
  if (s.outputs.rows() > 0) c.bottomRows(s.outputs.rows()) = s.outputs;
  return c;
}

// Hassig's p-k state matrix at reduced frequency k (as pk_method.cpp) and its input map for forces f.
struct PkMatrices {
  Eigen::MatrixXd a, b;
};
PkMatrices pk_matrices(const ResponseSystem& s, double k, double omega, const Eigen::MatrixXd& forces) {
  const FlutterModel& m = s.model;
  const Eigen::Index n = m.size();
  const double v = s.speed, br = m.reference_semichord();
  const Eigen::MatrixXcd qa = m.aero_matrix_v2(k, s.density);
  const Eigen::MatrixXd ke = m.stiffness() - v * v * qa.real();
  const Eigen::MatrixXd ce = m.complex_stiffness().imag() / std::max(omega, kSmallestReducedFrequency * v / br) - (v * br / k) * qa.imag();
  const Eigen::LLT<Eigen::MatrixXd> llt(m.mass());
  PkMatrices r;
  r.a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  r.a.topRightCorner(n, n).setIdentity();
  r.a.bottomLeftCorner(n, n) = -llt.solve(ke);
  r.a.bottomRightCorner(n, n) = -llt.solve(ce);
  r.b = Eigen::MatrixXd::Zero(2 * n, forces.cols());
  r.b.bottomRows(n) = llt.solve(forces);
  return r;
}

struct Eigen2 {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd right, left_t;  // left_t = right^-1 (rows are left eigenvectors, left_t * right = I)
};
Eigen2 eigen_with_left(const Eigen::MatrixXd& a, const char* what) {
  RealEigenSolve es;
  if (!es.compute(a, true)) throw SolverError(fmt::format("transfer function: eigen-solution failed ({})", what));
  Eigen2 r;
  r.values = es.eigenvalues();
  r.right = es.eigenvectors();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(r.right);
  r.left_t = lu.inverse();
  if (!r.left_t.allFinite())
    throw SolverError(fmt::format("transfer function: defective eigenvectors ({}): repeated roots", what));
  return r;
}

// The pole-zero test without the zeros, where it can be decided exactly. H(s) of one channel and input, in
// partial fractions r_q / (s - q) (a second-order term splits into its pole p and conjugate with residues
// a = (n0 + n1 p) / (p - conj p) and conj a), is near a pole p_t: G(s) = (s - p_t) H(s) = R + (s - p_t) H_rest(s),
// with R the residue at p_t. On the circle |s - p_t| = r (r the reach, below the distance d_q to every other
// pole) G differs from its linear part f(s) = R + (s - p_t) H_rest(p_t) by at most r^2 B, with
// B = sum |r_q| / ((d_q - r) d_q). Where | r |H_rest(p_t)| - |R| | exceeds that bound, G has as many zeros in the
// disc as f (Rouche): one when |R| < r |H_rest(p_t)|, none otherwise. Returns per term 1 (a zero within reach),
// 0 (none) or -1 (not decided: the zeros are computed). The terms must be in conjugate form (partial_fraction_form).
bool partial_fraction_form(const std::vector<ModalTerm>& terms) {
  for (const auto& t : terms) {
    if (t.first_order) {
      if (t.pole.imag() != 0.0) return false;
      continue;
    }
    const double m2 = std::norm(t.pole);
    // a second-order term whose denominator has the conjugate roots p, conj p (overdamped terms do not)
    if (!(t.pole.imag() > 0.0) || std::abs(m2 - t.d0) > 1e-12 * m2 ||
        std::abs(-2.0 * t.pole.real() - t.d1) > 1e-12 * std::sqrt(m2))
      return false;
  }
  return true;
}

// What the test needs of the poles, the same for every channel and input: the partial fractions' poles (a
// second-order term's p, then conj p), and per term t, against every other pole q, p_t - q and (d - r) d with
// d = |p_t - q|; `decided[t]` false where a pole lies within the reach (or the reach is 0).
class PoleGeometry {
 public:
  PoleGeometry(const std::vector<ModalTerm>& terms, const std::vector<double>& reach) {
    const auto nt = static_cast<Eigen::Index>(terms.size());
    for (const auto& t : terms) {
      own_.push_back(static_cast<Eigen::Index>(poles_.size()));
      poles_.push_back(t.pole);
      if (!t.first_order) poles_.push_back(std::conj(t.pole));
    }
    const auto np = static_cast<Eigen::Index>(poles_.size());
    diff_.resize(nt, np);
    den_.resize(nt, np);
    decided_.assign(terms.size(), 1);
    for (Eigen::Index t = 0; t < nt; ++t) {
      const auto ts = static_cast<std::size_t>(t);
      const double r = reach[ts];
      if (!(r > 0.0)) decided_[ts] = 0;
      const cd p = poles_[static_cast<std::size_t>(own_[ts])];
      for (Eigen::Index q = 0; q < np; ++q) {
        if (q == own_[ts]) continue;
        diff_(t, q) = p - poles_[static_cast<std::size_t>(q)];
        const double d = std::abs(diff_(t, q));
        if (!(d > r)) decided_[ts] = 0;
        den_(t, q) = (d - r) * d;
      }
    }
  }

  // Per term 1, 0 or -1 for one channel and input (zeros_within_reach); `residues` a buffer.
  void decide(const std::vector<ModalTerm>& terms, int c, int j, const std::vector<double>& reach,
              std::vector<cd>& residues, std::vector<int>& out) const {
    residues.clear();
    for (const auto& term : terms) {
      if (term.first_order) {
        residues.emplace_back(term.n0(c, j), 0.0);
      } else {
        const cd p = term.pole;
        const cd a = (term.n0(c, j) + term.n1(c, j) * p) / (p - std::conj(p));
        residues.push_back(a);
        residues.push_back(std::conj(a));
      }
    }
    out.assign(terms.size(), -1);
    for (std::size_t t = 0; t < terms.size(); ++t) {
      if (!decided_[t]) continue;
      const auto row = static_cast<Eigen::Index>(t);
      cd rest = 0.0;
      double bound = 0.0;
      for (std::size_t q = 0; q < residues.size(); ++q) {
        const auto col = static_cast<Eigen::Index>(q);
        if (col == own_[t]) continue;
        rest += residues[q] / diff_(row, col);
        bound += std::abs(residues[q]) / den_(row, col);
      }
      const double r = reach[t];
      const double big_r = std::abs(residues[static_cast<std::size_t>(own_[t])]), lin = r * std::abs(rest);
      const double margin = lin - big_r;
      // the bound with room for the round-off of the sums
      if (std::abs(margin) > 1.01 * r * r * bound + 1e-12 * (big_r + lin)) out[t] = margin > 0.0 ? 1 : 0;
    }
  }

 private:
  std::vector<cd> poles_;
  std::vector<Eigen::Index> own_;  // each term's pole among poles_
  Eigen::MatrixXcd diff_;
  Eigen::MatrixXd den_;
  std::vector<char> decided_;
};

// Term from a state-space root: residue r = (C phi_q)(psi^T B), pair (r/(s-p) + conj) or first order.
ModalTerm state_root_term(const Eigen2& e, Eigen::Index at, const Eigen::MatrixXd& ch, const Eigen::MatrixXd& b,
                          Eigen::Index n) {
  const cd p = e.values(at);
  const Eigen::VectorXcd cphi = ch.cast<cd>() * e.right.col(at).head(n);
  const Eigen::RowVectorXcd psib = e.left_t.row(at) * b.cast<cd>();
  const Eigen::MatrixXcd r = cphi * psib;
  ModalTerm t;
  if (std::abs(p.imag()) <= kRealRootTol * std::max(std::abs(p), 1e-300)) {
    t.first_order = true;
    t.pole = cd(p.real(), 0.0);
    t.n0 = r.real();
    t.n1 = Eigen::MatrixXd::Zero(r.rows(), r.cols());
    t.frequency = std::abs(p.real());
    t.damping = 1.0;
  } else {
    t.pole = p.imag() > 0 ? p : std::conj(p);
    const cd pp = p.imag() > 0 ? p : std::conj(p);
    const Eigen::MatrixXcd rr = p.imag() > 0 ? r : Eigen::MatrixXcd(r.conjugate());
    t.d0 = std::norm(pp);
    t.d1 = -2.0 * pp.real();
    t.n1 = 2.0 * rr.real();
    t.n0 = -2.0 * (rr * std::conj(pp)).real();
    t.frequency = std::abs(pp);
    t.damping = -pp.real() / std::abs(pp);
  }
  return t;
}

Eigen::Index nearest(const Eigen::VectorXcd& v, cd p, bool upper_only) {
  Eigen::Index at = -1;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (upper_only && v(i).imag() < -kRealRootTol * std::abs(v(i))) continue;
    const double d = std::abs(v(i) - p);
    if (d < best) best = d, at = i;
  }
  return at;
}

// Real (aperiodic) roots: those of the quasi-steady (C = 1) model. The p-k equations cannot supply them: at
// k -> 0 their Q_I / k term grows like ln k and turns every root into a spurious overdamped pair, and
// solve_pk_method does not track rigid-body modes. They are the roots of free rigid-body freedoms (p = 0 and the
// aerodynamic damping -c/m of the fuselage plunge) and of elastic modes the air overdamps, whose lift lag is
// immaterial at the low frequencies involved. With `supplied` (the p-k roots), the quasi-steady complex roots
// left over when each supplied root takes its nearest one are kept too: the overdamped modes of several blades
// can couple into a slow, heavily damped oscillatory pair of the quasi-steady system (the hingeless D270A at
// zero fold: -1.15 +- 0.36i 1/s beside two real roots) whose p-k tracks end aperiodic, so neither list had it.
std::vector<ModalTerm> quasi_steady_terms(const ResponseSystem& s, const Eigen::MatrixXd& forces,
                                          const Eigen::MatrixXd& ch, bool real_only,
                                          const std::vector<cd>* supplied = nullptr) {
  Excitation e;
  for (Eigen::Index j = 0; j < forces.cols(); ++j) e.forces.push_back({forces.col(j), {}});
  const auto ss = build_state_space(s, e, {false, false});
  const auto eg = eigen_with_left(ss.a, "quasi-steady system");
  // Upper-half complex roots taken by the supplied roots: closest pairs first, one each.
  std::vector<bool> taken(static_cast<std::size_t>(eg.values.size()), false);
  if (supplied != nullptr) {
    struct Pair {
      double d;
      std::size_t sup;
      Eigen::Index qs;
    };
    std::vector<Pair> pairs;
    for (std::size_t j = 0; j < supplied->size(); ++j)
      for (Eigen::Index i = 0; i < eg.values.size(); ++i) {
        const cd p = eg.values(i);
        if (p.imag() > kRealRootTol * std::abs(p)) pairs.push_back({std::abs(p - (*supplied)[j]), j, i});
      }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
    std::vector<bool> used(supplied->size(), false);
    for (const auto& pr : pairs)
      if (!used[pr.sup] && !taken[static_cast<std::size_t>(pr.qs)]) used[pr.sup] = taken[static_cast<std::size_t>(pr.qs)] = true;
  }
  std::vector<ModalTerm> out;
  for (Eigen::Index i = 0; i < eg.values.size(); ++i) {
    const cd p = eg.values(i);
    const bool real = std::abs(p.imag()) <= kRealRootTol * std::max(std::abs(p), 1e-300);
    if (p.imag() < 0.0 && !real) continue;
    if (real_only && !real && (supplied == nullptr || taken[static_cast<std::size_t>(i)])) continue;
    auto t = state_root_term(eg, i, ch, ss.b, s.model.size());
    t.name = real ? fmt::format("aperiodic root {:.4g} 1/s", p.real())
                  : real_only ? fmt::format("quasi-steady root {:.4g} {:+.4g}i 1/s", p.real(), p.imag())
                              : fmt::format("root {}", out.size() + 1);
    out.push_back(std::move(t));
  }
  return out;
}
}  // namespace

std::vector<PkRoot> pk_roots_at_speed(const ResponseSystem& s) {
  validate(s);
  PkOptions po;
  for (int i = 1; i <= kPkLadder; ++i) po.velocities.push_back(s.speed * i / kPkLadder);
  po.density = s.density;
  const FlutterResult r = solve_pk_method(s.model, po);
  std::vector<PkRoot> out;
  for (const auto& m : r.modes) {
    if (m.points.empty()) continue;
    const auto& pt = m.points.back();
    if (!pt.valid) continue;  // an aperiodic elastic root: found among the real roots below
    out.push_back({pt.eigenvalue, pt.k, m.name});
  }
  return out;
}

double frueh_miller_damping(double g, double omega, double domega_dv, double speed) {
  if (!(omega > 0.0) || !(speed > 0.0))
    throw std::invalid_argument(fmt::format("eq. 213: frequency and speed must be > 0, found {} and {}", omega, speed));
  return -0.5 * (1.0 - (speed / omega) * domega_dv) * g;  // eq. 213 (g > 0: unstable, hence the minus)
}

// A root's numerators are the real and imaginary parts of one outer product (C phi)(psi^T B): [n0; n1] has rank
// <= 2 (eqs. 208-209). The march is linear in its input, so it runs on the inputs' combinations V^T u spanning
// their rows ([n0; n1] = U S V^T, the singular values above round-off kept): N z(u) = (N V) z(V^T u). The channels
// the pole-zero test dropped the term from are zero in N.
namespace {
void set_march_form(TransferFunction& tf, std::size_t t) {
  ModalTerm& term = tf.terms[t];
  Eigen::MatrixXd n0 = term.n0, n1 = term.n1;
  for (int c = 0; c < tf.channels; ++c)
    if (!tf.active(c, static_cast<Eigen::Index>(t))) n0.row(c).setZero(), n1.row(c).setZero();
  Eigen::MatrixXd stacked(2 * tf.channels, tf.inputs);
  stacked.topRows(tf.channels) = n0;
  stacked.bottomRows(tf.channels) = n1;
  const ThinSvd svd = thin_svd(stacked);
  if (!svd.ok) throw SolverError("transfer function: SVD of a root's numerators failed");
  Eigen::Index rank = 0;
  const double s0 = svd.singular_values.size() > 0 ? svd.singular_values(0) : 0.0;
  while (rank < svd.singular_values.size() && svd.singular_values(rank) > kNumeratorRankTol * s0) ++rank;
  term.march_inputs = svd.v.leftCols(rank);
  term.march_n0 = n0 * term.march_inputs;
  term.march_n1 = n1 * term.march_inputs;
}
}  // namespace

TransferFunction build_transfer_function(const ResponseSystem& s, const Eigen::MatrixXd& forces,
                                         const TransferFunctionOptions& o) {
  validate(s);
  const FlutterModel& m = s.model;
  const Eigen::Index n = m.size();
  if (forces.rows() != n)
    throw std::invalid_argument(fmt::format("transfer function: input forces have {} rows, the model {} coordinates",
                                            forces.rows(), n));
  if (!(o.cutoff_frequency > 0.0))
    throw std::invalid_argument(fmt::format("transfer function: cutoff frequency must be > 0, found {}", o.cutoff_frequency));
  const Eigen::MatrixXd ch = channel_matrix(s);
  TransferFunction tf;
  tf.source = o.source;
  tf.channels = static_cast<int>(ch.rows());
  tf.inputs = static_cast<int>(forces.cols());
  std::vector<ModalTerm> terms;
  const double br = m.reference_semichord();

  if (o.source == RootSource::quasi_steady) {
    terms = quasi_steady_terms(s, forces, ch, false);
  } else {
    // aperiodic (rigid-body) roots: neither the k-method nor the p-k tracking has them
    std::vector<PkRoot> roots;
    if (o.source == RootSource::pk) {
      roots = pk_roots_at_speed(s);
      std::vector<cd> supplied;
      for (const auto& r : roots) supplied.push_back(r.p);
      terms = quasi_steady_terms(s, forces, ch, true, &supplied);
      for (const auto& t : terms)
        if (!t.first_order)
          tf.notes.push_back(fmt::format("{} ({:.4g} Hz, damping ratio {:.3g}): a root of the quasi-steady system that no "
                                         "p-k track ends on (their tracks went aperiodic): kept",
                                         t.name, t.frequency / (2 * kPi), t.damping));
    } else {
      terms = quasi_steady_terms(s, forces, ch, true);
      KMethodOptions ko;
      ko.reduced_frequencies = o.reduced_frequencies;
      if (ko.reduced_frequencies.empty())
        for (int i = 0; i < 120; ++i) ko.reduced_frequencies.push_back(3.0 * std::pow(0.002 / 3.0, i / 119.0));
      ko.density = s.density;
      const FlutterResult kr = solve_k_method(m, ko);
      for (const auto& mode : kr.modes) {
        // bracket the flight speed on the V-g curve (eq. 192: V = omega b_r / k)
        int at = -1;
        for (std::size_t i = 0; i + 1 < mode.points.size(); ++i) {
          const auto &p1 = mode.points[i], &p2 = mode.points[i + 1];
          if (!p1.valid || !p2.valid) continue;
          if ((p1.velocity - s.speed) * (p2.velocity - s.speed) <= 0.0 && p1.velocity != p2.velocity) {
            at = static_cast<int>(i);
            break;
          }
        }
        if (at < 0) {
          tf.notes.push_back(fmt::format("k-method root '{}' does not reach the flight speed in the k sweep: left out", mode.name));
          continue;
        }
        const auto &p1 = mode.points[static_cast<std::size_t>(at)], &p2 = mode.points[static_cast<std::size_t>(at) + 1];
        const double f = (s.speed - p1.velocity) / (p2.velocity - p1.velocity);
        double k = p1.k + f * (p2.k - p1.k);
        cd lambda = p1.eigenvalue + f * (p2.eigenvalue - p1.eigenvalue);
        const double dwdv = (p2.frequency - p1.frequency) / (p2.velocity - p1.velocity);
        // refine: k = omega(k) b_r / V on this root (nearest eigenvalue mu = 1/lambda)
        Eigen::MatrixXcd mpa;
        Eigen2 eg;
        Eigen::Index idx = -1;
        for (int it = 0; it < kKMatchIterations; ++it) {
          mpa = m.mass().cast<cd>() + m.aero_matrix(k, s.density);
          const Eigen::MatrixXcd d = mpa.partialPivLu().solve(m.complex_stiffness());
          ComplexEigenSolve ces;
          if (!ces.compute(d, true)) throw SolverError("transfer function: k-method eigen-solution failed");
          eg.values = ces.eigenvalues();
          eg.right = ces.eigenvectors();
          idx = nearest(eg.values, 1.0 / lambda, false);
          lambda = 1.0 / eg.values(idx);
          const double w2 = 1.0 / lambda.real();
          if (!(w2 > 0.0)) break;
          k = std::sqrt(w2) * br / s.speed;
        }
        eg.left_t = eg.right.partialPivLu().inverse();
        if (!(lambda.real() > 0.0)) {
          tf.notes.push_back(fmt::format("k-method root '{}' has Re(lambda) <= 0 at the flight speed: left out", mode.name));
          continue;
        }
        ModalTerm t;
        const double w = std::sqrt(1.0 / lambda.real());  // eq. 190
        t.g = lambda.imag() / lambda.real();              // eq. 191
        t.k = k;
        t.frequency = w;
        t.damping = o.frueh_miller ? frueh_miller_damping(t.g, w, dwdv, s.speed) : -0.5 * t.g;
        t.d0 = w * w;
        t.d1 = 2.0 * t.damping * w;
        // eqs. 197-198, 208: residue of (B - lambda I)^-1 F' at b_n with F' = -lambda K~^-1 F, real part:
        // gain (C v)(y^T (M + A)^-1 F) lambda_n, y the left eigenvector of (M + A)^-1 K~ (y^T v = 1).
        const Eigen::VectorXcd cv = ch.cast<cd>() * eg.right.col(idx);
        const Eigen::RowVectorXcd yf = eg.left_t.row(idx) * mpa.partialPivLu().solve(forces.cast<cd>());
        t.n0 = (lambda * cv * yf).real() * (w * w);
        t.n1 = Eigen::MatrixXd::Zero(t.n0.rows(), t.n0.cols());
        const double zeta = t.damping;
        t.pole = cd(-zeta * w, w * std::sqrt(std::max(0.0, 1.0 - zeta * zeta)));
        t.name = mode.name;
        terms.push_back(std::move(t));
      }
    }
    // residues of the p-k system at each p-k root's own k
    for (const auto& r : roots) {
      const double k = std::max(r.k, kSmallestReducedFrequency);
      const auto pm = pk_matrices(s, k, std::max(r.p.imag(), 0.0), forces);
      const auto eg = eigen_with_left(pm.a, "p-k system");
      const Eigen::Index at = nearest(eg.values, r.p, true);
      auto t = state_root_term(eg, at, ch, pm.b, n);
      t.k = k;
      t.name = r.name;
      terms.push_back(std::move(t));
    }
  }

  for (auto& t : terms) {
    if (t.frequency > o.cutoff_frequency) {
      ++tf.dropped_above_cutoff;
      continue;
    }
    tf.terms.push_back(std::move(t));
  }
  const auto nt = static_cast<Eigen::Index>(tf.terms.size());
  tf.active = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(tf.channels, nt, true);
  if (o.pole_zero_tolerance > 0.0 && nt > 0) {
    // A root is dropped from a channel when, for every input, a zero of that channel's transfer function lies
    // within the tolerance of the root's distance to its nearest neighbour pole (its own conjugate and |p|
    // included). Then its residue is at most ~tol of its neighbours' and dropping it changes the others by a
    // factor 1 + (p - z)/(p_j - p), i.e. by at most the tolerance. Measured against |p| alone (the report's
    // wording), two nearly repeated roots (the three blades) always have a zero between them within 1 % of
    // both, and both were dropped although their residues carry the load. Per input, because the gust reaches
    // the strips at different times: zeros of the sum of the inputs say nothing about the delayed sum.
    std::vector<double> spacing(static_cast<std::size_t>(nt));
    for (Eigen::Index t = 0; t < nt; ++t) {
      const auto& term = tf.terms[static_cast<std::size_t>(t)];
      double d = std::abs(term.pole);
      if (!term.first_order) d = std::min(d, 2.0 * std::abs(term.pole.imag()));
      for (Eigen::Index u = 0; u < nt; ++u) {
        if (u == t) continue;
        const cd q = tf.terms[static_cast<std::size_t>(u)].pole;
        d = std::min({d, std::abs(term.pole - q), std::abs(term.pole - std::conj(q))});
      }
      spacing[static_cast<std::size_t>(t)] = d;
    }
    std::vector<double> reach(static_cast<std::size_t>(nt));
    for (std::size_t t = 0; t < reach.size(); ++t) reach[t] = o.pole_zero_tolerance * spacing[t];
    // Decided term by term from the partial fractions where that is exact (zeros_within_reach), else from
    // the zeros of the Rosenbrock pencil, one QZ per channel and input.
    std::optional<PoleGeometry> local;
    if (partial_fraction_form(tf.terms)) local.emplace(tf.terms, reach);
    std::vector<cd> residues;
    std::vector<int> near;
    for (int c = 0; c < tf.channels; ++c) {
      Eigen::Array<bool, Eigen::Dynamic, 1> keep = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(nt, false);
      for (int j = 0; j < tf.inputs && !keep.all(); ++j) {
        double scale = 0.0;
        for (const auto& t : tf.terms)
          scale = std::max({scale, std::abs(t.n0(c, j)) / std::max(t.d0, 1e-300),
                            std::abs(t.n1(c, j)) / std::sqrt(std::max(t.d0, 1e-300))});
        if (!(scale > 0.0)) continue;  // the channel does not respond to this input at all
        if (local)
          local->decide(tf.terms, c, j, reach, residues, near);
        else
          near.assign(static_cast<std::size_t>(nt), -1);
        bool open = false;
        for (Eigen::Index t = 0; t < nt; ++t) open = open || (!keep(t) && near[static_cast<std::size_t>(t)] < 0);
        std::vector<cd> zeros;
        if (open) zeros = transfer_zeros(tf.terms, c, j);
        for (Eigen::Index t = 0; t < nt; ++t) {
          if (keep(t)) continue;
          const auto ts = static_cast<std::size_t>(t);
          if (near[ts] >= 0) {
            keep(t) = near[ts] == 0;
            continue;
          }
          const cd p = tf.terms[ts].pole;
          keep(t) = std::none_of(zeros.begin(), zeros.end(), [&](const cd& z) { return std::abs(z - p) <= reach[ts]; });
        }
      }
      for (Eigen::Index t = 0; t < nt; ++t)
        if (!keep(t)) {
          tf.active(c, t) = false;
          ++tf.cancelled_pairs;
        }
    }
  }
  for (std::size_t t = 0; t < tf.terms.size(); ++t) set_march_form(tf, t);
  return tf;
}

std::vector<int> zeros_within_reach(const std::vector<ModalTerm>& terms, int channel, int input,
                                    const std::vector<double>& reach) {
  if (reach.size() != terms.size())
    throw std::invalid_argument(fmt::format("pole-zero test: {} reaches for {} terms", reach.size(), terms.size()));
  if (!partial_fraction_form(terms)) return std::vector<int>(terms.size(), -1);
  std::vector<cd> residues;
  std::vector<int> out;
  PoleGeometry(terms, reach).decide(terms, channel, input, reach, residues, out);
  return out;
}

std::vector<std::complex<double>> transfer_zeros(const std::vector<ModalTerm>& terms, int channel, int input) {
  Eigen::Index nx = 0;
  for (const auto& t : terms) nx += t.first_order ? 1 : 2;
  if (nx == 0) return {};
  // Rosenbrock pencil [[A - sI, B], [C, 0]]: its finite generalized eigenvalues are the zeros.
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(nx + 1, nx + 1), e = Eigen::MatrixXd::Zero(nx + 1, nx + 1);
  Eigen::Index at = 0;
  for (const auto& t : terms) {
    if (t.first_order) {
      p(at, at) = t.pole.real();
      p(at, nx) = 1.0;
      p(nx, at) = t.n0(channel, input);
      e(at, at) = 1.0;
      at += 1;
    } else {
      p(at, at + 1) = 1.0;
      p(at + 1, at) = -t.d0;
      p(at + 1, at + 1) = -t.d1;
      p(at + 1, nx) = 1.0;
      p(nx, at) = t.n0(channel, input);
      p(nx, at + 1) = t.n1(channel, input);
      e(at, at) = e(at + 1, at + 1) = 1.0;
      at += 2;
    }
  }
  // balance the output row (zeros do not depend on its scale)
  const double cs = p.row(nx).cwiseAbs().maxCoeff();
  if (!(cs > 0.0)) return {};
  p.row(nx) /= cs;
  Eigen::VectorXcd alphas;
  Eigen::VectorXd betas;
  std::vector<std::complex<double>> z;
  if (!generalized_eigenvalues(p, e, alphas, betas)) return z;
  const double scale = p.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < alphas.size(); ++i) {
    const cd a = alphas(i);
    const double b = betas(i);
    if (std::abs(b) > 1e-12 * std::max(std::abs(a) / scale, 1e-300) && std::abs(b) > 1e-14) z.push_back(a / b);
  }
  return z;
}

Eigen::MatrixXd steady_state_gain(const TransferFunction& tf) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(tf.channels, tf.inputs);
  for (std::size_t t = 0; t < tf.terms.size(); ++t) {
    const auto& term = tf.terms[t];
    Eigen::MatrixXd c;
    if (term.first_order) {
      if (term.pole.real() == 0.0)
        throw SolverError("eq. 211: a free rigid-body root (p = 0) has no steady state");
      c = -term.n0 / term.pole.real();
    } else {
      c = term.n0 / term.d0;  // eq. 211: p(0)/q(0)
    }
    for (int ch = 0; ch < tf.channels; ++ch)
      if (tf.active(ch, static_cast<Eigen::Index>(t))) g.row(ch) += c.row(ch);
  }
  return g;
}

void march_eq210(double n0, double d0, double d1, const Eigen::RowVectorXd& u, double dt, Eigen::RowVectorXd& z,
                 Eigen::RowVectorXd& zdot) {
  const Eigen::Index steps = u.size();
  z = Eigen::RowVectorXd::Zero(steps);
  zdot = Eigen::RowVectorXd::Zero(steps);
  if (steps == 0) return;
  double e = 0.0, ed = 0.0, edd = n0 * u(0);  // from rest; the acceleration balances the first sample
  const double den = d0 * dt * dt + 2.0 * d1 * dt + 4.0;
  for (Eigen::Index k = 1; k < steps; ++k) {
    // eq. 210 with E the response: E = [dt^2 (N0 F + E''_-1) + 4 (E_-1 + E'_-1 dt) + D1 dt (2 E_-1 + E'_-1 dt)] / den
    const double en = (dt * dt * (n0 * u(k) + edd) + 4.0 * (e + ed * dt) + d1 * dt * (2.0 * e + ed * dt)) / den;
    const double edn = 2.0 / dt * (en - e) - ed;  // E' = (2 / dt)(E - E_-1) - E'_-1
    edd = n0 * u(k) - d1 * edn - d0 * en;
    e = en;
    ed = edn;
    z(k) = e;
    zdot(k) = ed;
  }
}

Eigen::MatrixXd march_transfer_function(const TransferFunction& tf, const Eigen::MatrixXd& u, double dt) {
  if (u.rows() != tf.inputs)
    throw std::invalid_argument(fmt::format("transfer function march: {} input rows for {} inputs", u.rows(), tf.inputs));
  if (!(dt > 0.0)) throw std::invalid_argument(fmt::format("transfer function march: dt must be > 0, found {}", dt));
  const Eigen::Index steps = u.cols();
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(tf.channels, steps);
  Eigen::MatrixXd uw, z, zd;
  Eigen::RowVectorXd zr, zdr;
  for (std::size_t t = 0; t < tf.terms.size(); ++t) {
    const auto& term = tf.terms[t];
    if (term.march_inputs.rows() != tf.inputs)
      throw std::invalid_argument("transfer function march: a term without its march form (build_transfer_function)");
    // the inputs' combinations spanning the term's numerators (set_march_form): the march is linear in its input
    const Eigen::Index rank = term.march_inputs.cols();
    if (rank == 0) continue;
    uw.noalias() = term.march_inputs.transpose() * u;
    z.resize(rank, steps);
    zd.resize(rank, steps);
    for (Eigen::Index j = 0; j < rank; ++j) {
      if (term.first_order) {
        // trapezoidal rule for z' = p z + u
        const double p = term.pole.real();
        zr = Eigen::RowVectorXd::Zero(steps);
        for (Eigen::Index k = 1; k < steps; ++k)
          zr(k) = ((1.0 + 0.5 * p * dt) * zr(k - 1) + 0.5 * dt * (uw(j, k - 1) + uw(j, k))) / (1.0 - 0.5 * p * dt);
        z.row(j) = zr;
      } else {
        march_eq210(1.0, term.d0, term.d1, uw.row(j), dt, zr, zdr);
        z.row(j) = zr;
        zd.row(j) = zdr;
      }
    }
    y.noalias() += term.march_n0 * z;
    if (!term.first_order) y.noalias() += term.march_n1 * zd;
  }
  return y;
}

ResponseHistory transfer_function_response(const ResponseSystem& s, const Excitation& e, const TimeGrid& g,
                                           const TransferFunctionOptions& o) {
  const auto forces = quasi_steady_input_forces(s, e);
  const auto tf = build_transfer_function(s, forces, o);
  const auto in = sample_inputs(s, e, g);
  const Eigen::MatrixXd y = march_transfer_function(tf, in.samples, g.dt);
  ResponseHistory h;
  h.method = std::string("transfer_function_") + to_string(o.source);
  for (int k = 0; k <= g.steps; ++k) h.time.push_back(g.time(k));
  const Eigen::Index n = s.model.size();
  h.coordinates = y.topRows(n);
  h.outputs = y.bottomRows(y.rows() - n);
  return h;
}

}  // namespace ff::analysis
