// Finite-element normal modes of a rotating pretwisted blade, from the energies of the blade structural model (docs/THEORY.md).
#include "structure/rotating_beam_fe.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/band_matrix.hpp"
#include "core/decompositions.hpp"
#include "core/diagnostics.hpp"  // SolverError
#include "core/eigen_solvers.hpp"  // symmetric_eigen_largest, banded_generalized_eigenvalues

namespace ff::structure {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// 6-point Gauss-Legendre (the spanwise tables' rule, model::gauss_rule): exact to degree 11, so the
// uniform-blade integrands (degree <= 7: Hermite products times the cubic tension of a linear mass table)
// are integrated exactly.
const model::GaussRule kGauss6 = model::gauss_rule(6);

// Degrees of freedom per element node: w, w', v, v', phi. Element midpoints carry one extra phi each,
// numbered after the element's inboard node, so that an element's dofs are consecutive and K and M are banded
// with half-bandwidth kBand.
constexpr Index kNodeDofs = 5;
constexpr Index kDofW = 0, kDofWs = 1, kDofV = 2, kDofVs = 3, kDofPhi = 4;
constexpr Index kNodeStride = kNodeDofs + 1;  // a node's dofs and the following midpoint phi
constexpr int kElementDofs = 11;  // 4 (w) + 4 (v) + 3 (phi)
constexpr Index kBand = kElementDofs - 1;
using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;
using ElementVector = Eigen::Matrix<double, kElementDofs, 1>;

// [a, b] split at the table stations, so that every piece has smooth (polynomial) properties.
std::vector<double> pieces(const BladeSectionTable& t, double a, double b) {
  std::vector<double> p{a};
  for (double r : t.radius)
    if (r > a && r < b) p.push_back(r);
  p.push_back(b);
  return p;
}

// Integral over [a, b] of f(r): the spanwise tables' one rule (split at the stations) with 6 Gauss points.
template <class F>
double integrate(const BladeSectionTable& t, double a, double b, F&& f) {
  return model::integrate_pieces(t.radius, a, b, f, 6);
}

// First moment of mass int_a^b m(s) s ds (exact: m s is at most quadratic on each piece).
double mass_moment(const BladeSectionTable& t, double a, double b) {
  return integrate(t, a, b, [&t](double s) { return t.at(s).mass_per_length * s; });
}

// Global index of local element dof k (0-3 w, 4-7 v, 8-10 phi at start, midpoint, end).
std::array<Index, kElementDofs> element_map(Index e) {
  const Index a = kNodeStride * e;
  const Index b = kNodeStride * (e + 1);
  const Index mid_phi = a + kNodeDofs;
  return {a + kDofW, a + kDofWs, b + kDofW, b + kDofWs, a + kDofV, a + kDofVs, b + kDofV, b + kDofVs, a + kDofPhi, mid_phi, b + kDofPhi};
}

}  // namespace

BladeModes solve_rotating_beam_fe(const BladeStructure& blade, const BladeOperatingPoint& op,
                                  const BladeModalOptions& options) {
  validate(blade);
  if (options.segments < 1)
    throw std::invalid_argument(
        fmt::format("finite-element blade modes: segments must be >= 1, found {}", options.segments));
  if (options.mode_count < 1)
    throw std::invalid_argument(
        fmt::format("finite-element blade modes: mode_count must be >= 1, found {}", options.mode_count));

  const auto& table = blade.table;
  const auto& root = blade.root;
  const Index n = options.segments;
  const double r0 = root.radius;
  const double tip = table.tip_radius;
  const double h = (tip - r0) / static_cast<double>(n);
  std::vector<double> node_r(static_cast<std::size_t>(n) + 1);
  for (Index i = 0; i <= n; ++i) node_r[static_cast<std::size_t>(i)] = r0 + h * static_cast<double>(i);
  node_r.back() = tip;

  const double omega2 = op.rotor_speed * op.rotor_speed;
  const double cos2_precone = std::cos(op.precone) * std::cos(op.precone);
  const double sin2_precone = std::sin(op.precone) * std::sin(op.precone);

  // int_{r_i}^R m s ds at the nodes, accumulated from the tip; T(r) = Omega^2 cos^2(a_0) * that.
  std::vector<double> moment_outboard(node_r.size(), 0.0);
  for (std::size_t i = node_r.size() - 1; i-- > 0;)
    moment_outboard[i] = moment_outboard[i + 1] + mass_moment(table, node_r[i], node_r[i + 1]);

  const Index ndof = kNodeStride * n + kNodeDofs;
  MatrixXd K = MatrixXd::Zero(kBand + 1, ndof);  // lower band storage
  MatrixXd M = MatrixXd::Zero(kBand + 1, ndof);

  for (Index e = 0; e < n; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const double ra = node_r[ue];
    const double rb = node_r[ue + 1];
    const double he = rb - ra;
    ElementMatrix Ke = ElementMatrix::Zero();
    ElementMatrix Me = ElementMatrix::Zero();
    const auto p = pieces(table, ra, rb);
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      const double mid = 0.5 * (p[k] + p[k + 1]);
      const double half = 0.5 * (p[k + 1] - p[k]);
      for (int g = 0; g < kGauss6.n; ++g) {
        const double r = mid + half * kGauss6.x[g];
        const double wt = kGauss6.w[g] * half;
        const double x = (r - ra) / he;  // element coordinate in [0, 1]
        const BladeSection sec = table.at(r);
        const double m = sec.mass_per_length;
        const double ybar = sec.cg_offset;
        const double inertia = sec.torsional_inertia;
        if (!(inertia > m * ybar * ybar))
          throw std::invalid_argument(fmt::format(
              "finite-element blade modes: at r = {} m the polar moment I_f = {} kg*m must exceed "
              "m*y_bar^2 = {} kg*m (section mass matrix not positive definite)",
              r, inertia, m * ybar * ybar));
        const double theta = op.collective + sec.twist;
        const double c = std::cos(theta);
        const double s = std::sin(theta);
        const double ei_ww = sec.ei_flap * c * c + sec.ei_lag * s * s;
        const double ei_vv = sec.ei_flap * s * s + sec.ei_lag * c * c;
        const double ei_vw = (sec.ei_lag - sec.ei_flap) * s * c;
        const double tension = omega2 * cos2_precone * (moment_outboard[ue + 1] + mass_moment(table, r, rb));

        // Hermite cubics (value, slope) at both ends; derivatives with respect to r.
        const double x2 = x * x;
        const double x3 = x2 * x;
        const std::array<double, 4> H{1 - 3 * x2 + 2 * x3, he * (x - 2 * x2 + x3), 3 * x2 - 2 * x3, he * (x3 - x2)};
        const std::array<double, 4> dH{(6 * x2 - 6 * x) / he, 1 - 4 * x + 3 * x2, (6 * x - 6 * x2) / he,
                                       3 * x2 - 2 * x};
        const std::array<double, 4> ddH{(12 * x - 6) / (he * he), (6 * x - 4) / he, (6 - 12 * x) / (he * he),
                                        (6 * x - 2) / he};
        // Quadratic Lagrange for phi: nodes at x = 0, 1/2, 1.
        const std::array<double, 3> L{(1 - x) * (1 - 2 * x), 4 * x * (1 - x), x * (2 * x - 1)};
        const std::array<double, 3> dL{(4 * x - 3) / he, (4 - 8 * x) / he, (4 * x - 1) / he};

        ElementVector Nw = ElementVector::Zero(), dNw = ElementVector::Zero(), ddNw = ElementVector::Zero();
        ElementVector Nv = ElementVector::Zero(), dNv = ElementVector::Zero(), ddNv = ElementVector::Zero();
        ElementVector Np = ElementVector::Zero(), dNp = ElementVector::Zero();
        for (int j = 0; j < 4; ++j) {
          const auto uj = static_cast<std::size_t>(j);
          Nw(j) = H[uj];
          dNw(j) = dH[uj];
          ddNw(j) = ddH[uj];
          Nv(4 + j) = H[uj];
          dNv(4 + j) = dH[uj];
          ddNv(4 + j) = ddH[uj];
        }
        for (int j = 0; j < 3; ++j) {
          Np(8 + j) = L[static_cast<std::size_t>(j)];
          dNp(8 + j) = dL[static_cast<std::size_t>(j)];
        }
        const ElementMatrix wp = Nw * Np.transpose() + Np * Nw.transpose();
        const ElementMatrix vp = Nv * Np.transpose() + Np * Nv.transpose();
        const ElementMatrix ww = Nw * Nw.transpose();
        const ElementMatrix vv = Nv * Nv.transpose();
        const ElementMatrix pp = Np * Np.transpose();

        // Kinetic energy: m w^2 + m v^2 + I_f phi^2 + 2 m y_bar (cos w - sin v) phi.
        Me += wt * (m * (ww + vv) + inertia * pp + m * ybar * c * wp - m * ybar * s * vp);
        // Bending (rotated principal axes), torsion, tension.
        Ke += wt * (ei_ww * ddNw * ddNw.transpose() + ei_vw * (ddNw * ddNv.transpose() + ddNv * ddNw.transpose()) +
                    ei_vv * ddNv * ddNv.transpose() + sec.gj * dNp * dNp.transpose() +
                    tension * (dNw * dNw.transpose() + dNv * dNv.transpose()));
        // Centrifugal field: in-plane and precone softening, cg coupling, propeller moment.
        Ke += wt * omega2 *
              (-m * cos2_precone * vv - m * sin2_precone * ww + m * ybar * s * vp + inertia * std::cos(2 * theta) * pp);
        // Torque of the radial centrifugal force at the offset cg of a section turned by the slopes,
        // Omega^2 m r y_bar phi (cos w' - sin v'): makes a rigid rotation about the shaft energy-free.
        const ElementMatrix wsp = dNw * Np.transpose() + Np * dNw.transpose();
        const ElementMatrix vsp = dNv * Np.transpose() + Np * dNv.transpose();
        Ke += wt * omega2 * m * r * ybar * (c * wsp - s * vsp);
      }
    }
    const auto map = element_map(e);
    for (int i = 0; i < kElementDofs; ++i)
      for (int j = 0; j < kElementDofs; ++j) {
        const Index gi = map[static_cast<std::size_t>(i)], gj = map[static_cast<std::size_t>(j)];
        if (gi < gj) continue;  // the lower triangle
        K(gi - gj, gj) += Ke(i, j);
        M(gi - gj, gj) += Me(i, j);
      }
  }

  // Root conditions: remove constrained dofs; springs enter the energy as 1/2 k (slope)^2, which gives the
  // natural condition "moment = k * slope" (and GJ phi' = K_theta phi for pitch).
  std::vector<bool> constrained(static_cast<std::size_t>(ndof), false);
  auto hold = [&constrained](Index dof) { constrained[static_cast<std::size_t>(dof)] = true; };
  hold(kDofW);
  if (root.flap == RootBending::cantilevered) hold(kDofWs);
  else K(0, kDofWs) += root.flap_spring;
  hold(kDofV);
  if (root.lag == RootBending::cantilevered) hold(kDofVs);
  else K(0, kDofVs) += root.lag_spring;
  if (std::isinf(root.pitch_spring)) hold(kDofPhi);
  else K(0, kDofPhi) += root.pitch_spring;

  std::vector<Index> free;
  for (Index d = 0; d < ndof; ++d)
    if (!constrained[static_cast<std::size_t>(d)]) free.push_back(d);
  const auto nfree = static_cast<Index>(free.size());
  if (options.mode_count > nfree)
    throw std::invalid_argument(fmt::format(
        "finite-element blade modes: mode_count {} exceeds the {} degrees of freedom of {} elements",
        options.mode_count, nfree, n));
  // The free dofs keep their order, so the reduced matrices keep the bandwidth.
  const Index kd = std::min<Index>(kBand, nfree - 1);
  MatrixXd Kr = MatrixXd::Zero(kd + 1, nfree);
  MatrixXd Mr = MatrixXd::Zero(kd + 1, nfree);
  for (Index j = 0; j < nfree; ++j)
    for (Index i = j; i <= std::min(nfree - 1, j + kd); ++i) {
      const Index gi = free[static_cast<std::size_t>(i)], gj = free[static_cast<std::size_t>(j)];
      if (gi - gj > kBand) continue;
      Kr(i - j, j) = K(gi - gj, gj);
      Mr(i - j, j) = M(gi - gj, gj);
    }

  {
    MatrixXd mass_factor = Mr;
    if (!band_cholesky(mass_factor))
      throw SolverError("finite-element blade modes: mass matrix is not positive definite (check m, I_f, y_bar)");
  }
  // A direct dense solution of K x = lambda M x has an absolute error of order eps * max|lambda|, which
  // for stiff torsion or a very stiff blade swamps the low modes. So the wanted (lowest) modes are taken
  // from the shift-inverted problem M x = mu (K + sigma M) x, mu = 1 / (lambda + sigma), whose error
  // is relative to the low end of the spectrum. A first eigenvalues-only solve (of the band pencil, the
  // same kind of direct solution, with the same round-off) places sigma.
  const SymmetricEigen first = banded_generalized_eigenvalues(Kr, Mr);
  if (!first.ok || !first.values.allFinite())
    throw SolverError("finite-element blade modes: generalized eigenvalue solution did not converge");
  const VectorXd& rough = first.values;
  // sigma ~ the lowest eigenvalue clearly above the first solve's round-off (eps * max|lambda|), so
  // that the relative error of every mode is ~ eps * lambda / sigma; plus enough to lift negatives.
  const double scale = rough.cwiseAbs().maxCoeff();
  double sigma = 0.0;
  for (Index j = 0; j < nfree && sigma == 0.0; ++j)
    if (std::abs(rough(j)) > 1e-8 * scale) sigma = 0.5 * std::abs(rough(j));
  sigma += 2.0 * std::max(0.0, -rough(0));
  if (!(sigma > 0.0)) sigma = 1.0;
  MatrixXd L;  // K + sigma M = L L^T, in band storage
  for (int attempt = 0;; ++attempt) {
    L = Kr + sigma * Mr;
    if (band_cholesky(L)) break;
    if (attempt == 60)
      throw SolverError("finite-element blade modes: no shift makes K + sigma M positive definite");
    sigma *= 4.0;
  }
  // A = L^-1 M L^-T (dense) by band substitutions: V = M L^-T, then A = A^T = V^T L^-T.
  MatrixXd V = symmetric_from_band(Mr);
  band_solve_right_transpose(L, V);
  MatrixXd A = V.transpose();
  band_solve_right_transpose(L, A);
  A = 0.5 * (A + A.transpose()).eval();
  // the wanted modes only: the largest mu (lowest lambda), ascending
  const SymmetricEigen solver = symmetric_eigen_largest(A, options.mode_count);
  if (!solver.ok || !solver.values.allFinite())
    throw SolverError("finite-element blade modes: shift-inverted eigenvalue solution did not converge");
  // A zero eigenvalue (free hinge at rest) is the cancellation of assembled stiffness entries, so it is
  // only known to ~ eps * max|lambda|; negatives that small are round-off and reported as 0.
  const double roundoff = 10.0 * std::numeric_limits<double>::epsilon() * scale +
                          1e3 * std::numeric_limits<double>::epsilon() * sigma;

  BladeModes result;
  result.solver = "finite_element";
  result.station_radius = node_r;
  for (std::size_t i = 0; i < node_r.size(); ++i) {
    const double a = i == 0 ? r0 : 0.5 * (node_r[i - 1] + node_r[i]);
    const double b = i + 1 == node_r.size() ? tip : 0.5 * (node_r[i] + node_r[i + 1]);
    result.station_mass.push_back(table.mass_between(a, b));
    result.station_inertia.push_back(integrate(table, a, b, [&table](double r) { return table.at(r).torsional_inertia; }));
  }

  for (Index k = 0; k < options.mode_count; ++k) {
    VectorXd x = VectorXd::Zero(ndof);
    const Index col = options.mode_count - 1 - k;  // largest mu first = lowest lambda first
    VectorXd xr = solver.vectors.col(col);
    band_solve_transpose(L, xr);
    for (Index i = 0; i < nfree; ++i) x(free[static_cast<std::size_t>(i)]) = xr(i);

    BladeMode mode;
    const double lam = 1.0 / solver.values(col) - sigma;
    mode.frequency = lam >= 0 ? std::sqrt(lam) : (-lam <= roundoff ? 0.0 : -std::sqrt(-lam));

    // Kinetic-energy share of each motion (diagonal blocks of M; the cg coupling is not attributed).
    VectorXd xw = VectorXd::Zero(ndof), xv = VectorXd::Zero(ndof), xp = VectorXd::Zero(ndof);
    for (Index i = 0; i <= n; ++i) {
      const Index a = kNodeStride * i;
      xw(a + kDofW) = x(a + kDofW);
      xw(a + kDofWs) = x(a + kDofWs);
      xv(a + kDofV) = x(a + kDofV);
      xv(a + kDofVs) = x(a + kDofVs);
      xp(a + kDofPhi) = x(a + kDofPhi);
    }
    for (Index e = 0; e < n; ++e) xp(kNodeStride * e + kNodeDofs) = x(kNodeStride * e + kNodeDofs);
    const double ew = band_quadratic_form(M, xw);
    const double ev = band_quadratic_form(M, xv);
    const double ep = band_quadratic_form(M, xp);
    mode.dominant = ew >= ev && ew >= ep ? "flap" : (ev >= ep ? "lag" : "pitch");

    double peak = 0.0;
    double peak_signed = 1.0;
    for (Index i = 0; i <= n; ++i) {
      const Index a = kNodeStride * i;
      const std::array<double, 3> comp{x(a + kDofW), x(a + kDofV), x(a + kDofPhi) * tip};
      for (double v : comp)
        if (std::abs(v) > peak) {
          peak = std::abs(v);
          peak_signed = v;
        }
    }
    // (peak stays 0 only for a shape that vanishes at every node, possible for the highest modes of a
    // coarse mesh; it is then left unscaled.)
    for (Index i = 0; i <= n; ++i) {
      const Index a = kNodeStride * i;
      mode.flap.push_back(x(a + kDofW) / peak_signed);
      mode.lag.push_back(x(a + kDofV) / peak_signed);
      mode.pitch.push_back(x(a + kDofPhi) / peak_signed);
    }
    result.modes.push_back(std::move(mode));
  }
  return result;
}

}  // namespace ff::structure
