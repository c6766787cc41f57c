#include "analysis/identification/modal_identification.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "core/diagnostics.hpp"
#include "core/eigen_solvers.hpp"

namespace ff::identification {

using cd = std::complex<double>;
using Eigen::MatrixXd;

namespace {

// ERA / SVD matrix pencil: H0 = U S V', A = S^-1/2 U' H1 V S^-1/2 truncated to `order`.
Eigen::VectorXcd pencil_poles(const MatrixXd& U, const Eigen::VectorXd& s, const MatrixXd& V, const MatrixXd& H1,
                              int order) {
  const MatrixXd Un = U.leftCols(order), Vn = V.leftCols(order);
  Eigen::VectorXd si = s.head(order).cwiseSqrt().cwiseInverse();
  const MatrixXd A = si.asDiagonal() * (Un.transpose() * H1 * Vn) * si.asDiagonal();
  RealEigenSolve es(EigenBackend::eigen);  // instantiated once, in core/eigen_solvers.cpp
  if (!es.compute(A, false)) return {};  // empty: the eigen-solution did not converge
  return es.eigenvalues();
}

}  // namespace

IdentificationResult run(const IdentificationInputs& inputs, const IdentificationOptions& o) {
  const auto& channels = inputs.channels;
  const double dt = inputs.sample_interval;
  if (channels.empty()) throw std::invalid_argument("identify: no channel");
  const std::size_t n_all = channels[0].size();
  for (const auto& c : channels)
    if (c.size() != n_all) throw std::invalid_argument("identify: channels of different lengths");
  if (!(dt > 0.0)) throw std::invalid_argument("identify: the sample interval must be > 0");
  const int p = static_cast<int>(channels.size());
  // Decimate so the Hankel matrix stays small: L block rows ~ fraction x samples.
  int dec = 1;
  while (static_cast<double>(n_all) / dec * o.pencil_fraction * p > o.max_rows) ++dec;
  const int N = static_cast<int>((n_all + static_cast<std::size_t>(dec) - 1) / static_cast<std::size_t>(dec));
  if (N < 8) throw std::invalid_argument("identify: fewer than 8 samples");
  const double h = dt * dec;
  MatrixXd y(p, N);
  for (int c = 0; c < p; ++c)
    for (int k = 0; k < N; ++k) y(c, k) = channels[static_cast<std::size_t>(c)][static_cast<std::size_t>(k * dec)];
  const int L = std::max(2, static_cast<int>(o.pencil_fraction * N));
  const int cols = N - L - 1;
  if (cols < 2) throw std::invalid_argument("identify: too few samples for the pencil");
  MatrixXd H0(p * L, cols), H1(p * L, cols);
  for (int i = 0; i < L; ++i)
    for (int j = 0; j < cols; ++j) {
      H0.block(i * p, j, p, 1) = y.col(i + j);
      H1.block(i * p, j, p, 1) = y.col(i + j + 1);
    }
  IdentificationResult res;
  res.method = p == 1 ? "matrix_pencil" : "era";
  res.sample_interval = h;
  res.summary.counters.points = N;
  if (!y.allFinite()) {
    res.summary.status = Status::not_finite;
    res.summary.message = "identify: a sample in the window is not finite";
    return res;
  }
  const ThinSvd svd = thin_svd(H0);
  if (!svd.ok) {
    res.summary.status = Status::failed;
    res.summary.message = "identify: the SVD of the Hankel matrix did not converge";
    return res;
  }
  const Eigen::VectorXd& s = svd.singular_values;
  if (!(s(0) > 0.0)) {
    res.summary.status = Status::singular;
    res.summary.message = "identify: the signals are zero in the window (no mode to identify)";
    return res;
  }
  const double s0 = s(0);
  const int shown = std::min<int>(static_cast<int>(s.size()), 2 * o.max_order + 10);
  for (int i = 0; i < shown; ++i) res.singular_values.push_back(s(i) / s0);
  int order = o.order;
  if (order <= 0) {
    order = 0;
    for (Eigen::Index i = 0; i < s.size(); ++i)
      if (s(i) / s0 > o.singular_tolerance) ++order;
    order = std::clamp(order, 1, o.max_order);
  }
  order = std::min<int>(order, static_cast<int>(s.size()) - 1);
  res.order = order;
  const Eigen::VectorXcd z = pencil_poles(svd.u, s, svd.v, H1, order);
  ++res.summary.counters.iterations;
  if (z.size() == 0) {
    res.summary.status = Status::failed;
    res.summary.message = fmt::format("identify: the pencil's eigen-solution at order {} did not converge", order);
    return res;
  }
  // Residues by least squares on all samples: y_c(k) = sum_i R_ci z_i^k.
  Eigen::MatrixXcd Z(N, order);
  for (int i = 0; i < order; ++i) {
    cd zk(1.0, 0.0);
    for (int k = 0; k < N; ++k) {
      Z(k, i) = zk;
      zk *= z(i);
    }
  }
  const auto qr = Z.colPivHouseholderQr();
  Eigen::MatrixXcd R(order, p);
  double err = 0, tot = 0;
  std::vector<double> energy(static_cast<std::size_t>(order), 0.0);
  for (int c = 0; c < p; ++c) {
    const Eigen::VectorXcd yc = y.row(c).transpose().cast<cd>();
    R.col(c) = qr.solve(yc);
    const Eigen::VectorXcd fit = Z * R.col(c);
    err += (fit - yc).squaredNorm();
    tot += yc.squaredNorm();
    for (int i = 0; i < order; ++i) energy[static_cast<std::size_t>(i)] += (Z.col(i) * R(i, c)).squaredNorm();
  }
  res.fit_residual = tot > 0 ? std::sqrt(err / tot) : 0.0;
  if (!std::isfinite(res.fit_residual)) {
    res.summary.status = Status::not_finite;
    res.summary.message = fmt::format("identify: the fit at order {} is not finite (poles of |z| >> 1)", order);
    return res;
  }
  double etot = 0;
  for (double e : energy) etot += e;
  // Stabilisation: the same pole at higher orders.
  std::vector<Eigen::VectorXcd> higher;
  for (int k = 1; k <= o.stabilisation_orders; ++k) {
    const int ord = order + 2 * k;
    if (ord >= s.size()) break;
    higher.push_back(pencil_poles(svd.u, s, svd.v, H1, ord));  // empty when not converged: that order finds no pole
    ++res.summary.counters.iterations;
  }
  auto continuous = [&](cd zz) { return std::log(zz) / h; };
  for (int i = 0; i < order; ++i) {
    const cd sp = continuous(z(i));
    const bool real = std::abs(sp.imag()) <= 1e-9 * std::max(1.0, std::abs(sp));
    if (!real && sp.imag() < 0.0) continue;
    IdentifiedMode m;
    m.pole = real ? cd(sp.real(), 0.0) : sp;
    m.frequency = real ? 0.0 : sp.imag();
    m.damping_ratio = std::abs(sp) > 0 ? -sp.real() / std::abs(sp) : 0.0;
    double amp = 0;
    for (int c = 0; c < p; ++c)
      if (const double a = (real ? 1.0 : 2.0) * std::abs(R(i, c)); a > amp) {
        amp = a;
        m.amplitude_channel = c;
      }
    m.amplitude = amp;
    m.energy_share = etot > 0 ? (real ? 1.0 : 2.0) * energy[static_cast<std::size_t>(i)] / etot : 0.0;
    for (const auto& hz : higher) {
      bool found = false;
      for (Eigen::Index j = 0; j < hz.size() && !found; ++j) {
        const cd sj = continuous(hz(j));
        const double fj = std::abs(sj.imag()), zj = std::abs(sj) > 0 ? -sj.real() / std::abs(sj) : 0.0;
        const double df = std::abs(fj - m.frequency) / std::max(m.frequency, 1e-12 + std::abs(sp.real()));
        found = df <= o.stable_frequency &&
                std::abs(zj - m.damping_ratio) <= o.stable_damping * std::abs(m.damping_ratio) + 0.002;
      }
      if (found) ++m.stable_orders;
    }
    m.stable = !higher.empty() && m.stable_orders == static_cast<int>(higher.size());
    res.modes.push_back(m);
  }
  std::sort(res.modes.begin(), res.modes.end(),
            [](const IdentifiedMode& a, const IdentifiedMode& b) { return a.frequency < b.frequency; });
  return res;
}

HistoryIdentification identify_history(const HistoryTable& t, const HistoryRequest& a) {
  const int it = t.find("time");
  if (it < 0) throw InputError({{a.history, 1, "time", "a time column", "none"}});
  const auto& time = t.columns[static_cast<std::size_t>(it)];
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= a.start && (a.end < 0.0 || time[i] <= a.end)) rows.push_back(i);
  if (rows.size() < 8) throw InputError({{a.history, 0, "--start/--end", "at least 8 samples in the window", fmt::format("{}", rows.size())}});
  const double dt = (time[rows.back()] - time[rows.front()]) / static_cast<double>(rows.size() - 1);
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (std::abs(time[rows[k]] - time[rows[k - 1]] - dt) > 1e-6 * dt)
      throw InputError({{a.history, static_cast<int>(rows[k]) + 2, "time", "uniform sampling", fmt::format("a step of {} s", time[rows[k]] - time[rows[k - 1]])}});
  HistoryIdentification out;
  std::vector<std::vector<double>> ch;
  for (const auto& name : a.channels) {
    const int i = t.find(name);
    if (i < 0) {
      std::string known;
      for (const auto& n : t.names) known += (known.empty() ? "" : ", ") + n;
      throw InputError({{a.history, 1, "--channels", "a column name (" + known + ")", "'" + name + "'"}});
    }
    const auto& column = t.columns[static_cast<std::size_t>(i)];
    std::vector<double> v;
    double mean = 0;
    for (std::size_t r : rows) mean += column[r] / static_cast<double>(rows.size());
    for (std::size_t r : rows) v.push_back(column[r] - mean);  // the static part out
    ch.push_back(std::move(v));
    out.channel_units.push_back(t.units[static_cast<std::size_t>(i)]);
  }
  out.result = run({std::move(ch), dt}, a.options);
  out.window_start = time[rows.front()];
  out.window_end = time[rows.back()];
  out.samples = rows.size();
  out.sample_interval = dt;
  for (const auto& m : out.result.modes) {
    const auto& u = out.channel_units.at(static_cast<std::size_t>(m.amplitude_channel));
    out.amplitude_units.push_back(u.empty() ? "-" : u);
  }
  return out;
}

}  // namespace ff::identification
