// Harmonic analysis of feather-stop histories (docs/THEORY.md, Harmonic analysis of feather-stop histories).
#include "analysis/featherstop/featherstop_harmonics.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "core/eigen_solvers.hpp"
#include "core/interpolation.hpp"

namespace ff::featherstop {

double HarmonicFit::amplitude(int n) const { return std::hypot(cosine[static_cast<std::size_t>(n - 1)], sine[static_cast<std::size_t>(n - 1)]); }
double HarmonicFit::phase(int n) const { return std::atan2(sine[static_cast<std::size_t>(n - 1)], cosine[static_cast<std::size_t>(n - 1)]); }

HarmonicFit fit_harmonics(const std::vector<double>& psi, const std::vector<double>& x, int max_order) {
  const auto m = static_cast<Eigen::Index>(psi.size());
  const Eigen::Index k = 2 * max_order + 1;
  if (max_order < 1 || m < k || x.size() != psi.size())
    throw std::invalid_argument(fmt::format("harmonic fit: at least {} samples for {} harmonics, found {}", k, max_order, m));
  Eigen::MatrixXd A(m, k);
  Eigen::VectorXd b(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double p = psi[static_cast<std::size_t>(i)];
    A(i, 0) = 1.0;
    for (int n = 1; n <= max_order; ++n) {
      A(i, 2 * n - 1) = std::cos(n * p);
      A(i, 2 * n) = std::sin(n * p);
    }
    b(i) = x[static_cast<std::size_t>(i)];
  }
  // Least squares by the thin SVD (compiled once, core/eigen_solvers); rank by Eigen's QR rule, a singular value
  // below k eps of the largest.
  const ThinSvd svd = thin_svd(A);
  const double floor = static_cast<double>(k) * std::numeric_limits<double>::epsilon() * svd.singular_values(0);
  if (!svd.ok || !(svd.singular_values(k - 1) > floor))
    throw std::invalid_argument("harmonic fit: the window's azimuths do not resolve the harmonics");
  const Eigen::VectorXd c = svd.v * (svd.u.transpose() * b).cwiseQuotient(svd.singular_values);
  HarmonicFit f;
  f.mean = c(0);
  for (int n = 1; n <= max_order; ++n) {
    f.cosine.push_back(c(2 * n - 1));
    f.sine.push_back(c(2 * n));
  }
  return f;
}

namespace {
const Channel* find(const FeatherStopResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.name == name) return &c;
  return nullptr;
}
}  // namespace

HarmonicAnalysis harmonic_analysis(const FeatherStopResult& r, int blade_count, const HarmonicWindow& w) {
  HarmonicAnalysis h;
  h.orders = {1, blade_count, 2 * blade_count};
  const Channel* az = find(r, "azimuth");
  const Channel* coll = find(r, "collective");
  const Channel* speed = find(r, "rotor_speed");
  const auto& t = r.time;
  if (az == nullptr || t.size() < 2 || az->values.size() != t.size()) {
    h.note = "no harmonic analysis: no azimuth history";
    return h;
  }
  const auto& psi = az->values;
  // the default window: steady collective, whole revolutions in the second half
  std::size_t i1 = t.size() - 1;
  if (w.end >= 0.0) {
    while (i1 > 0 && t[i1] > w.end + 1e-12) --i1;
  } else if (coll != nullptr && coll->values.size() == t.size()) {
    for (std::size_t i = 1; i < t.size(); ++i)
      if (std::abs(coll->values[i] - coll->values[0]) > 1e-9) {
        i1 = i - 1;
        break;
      }
  }
  std::size_t i0 = 0;
  if (w.start >= 0.0) {
    while (i0 < i1 && t[i0] < w.start - 1e-12) ++i0;
  } else {
    std::size_t half = 0;
    while (half < i1 && t[half] < 0.5 * t[i1]) ++half;
    const double revs = std::floor((psi[i1] - psi[half]) / (2.0 * kPi) + 1e-9);
    const double target = psi[i1] - revs * 2.0 * kPi;
    i0 = half;
    while (i0 < i1 && psi[i0] < target - 1e-12) ++i0;
    // the sample nearest a whole number of revolutions
    if (i0 > half && std::abs(psi[i0 - 1] - target) < std::abs(psi[i0] - target)) --i0;
  }
  // whole revolutions from i0 to i1: the samples before i1 (on uniform samples the fit is then the DFT)
  if (w.start < 0.0 && i1 > i0) --i1;
  h.start = t[i0];
  h.end = t[i1];
  // revolutions the samples cover: their azimuth span plus one sample's step
  h.revolutions = (psi[i1] - psi[i0] + (i1 > 0 ? psi[i1] - psi[i1 - 1] : 0.0)) / (2.0 * kPi);
  if (speed != nullptr && speed->values.size() == t.size()) {
    double s = 0.0;
    for (std::size_t i = i0; i <= i1; ++i) s += speed->values[i];
    h.mean_rotor_speed = s / static_cast<double>(i1 - i0 + 1);
  }
  const int max_order = 2 * blade_count;
  if (i1 - i0 + 1 < static_cast<std::size_t>(2 * max_order + 1) || !(h.revolutions >= 1.0 - 1e-6)) {
    h.note = fmt::format("no harmonic analysis: the window {:.6g} to {:.6g} s holds {:.3g} revolutions (at least one and "
                         "{} samples are needed)", h.start, h.end, h.revolutions, 2 * max_order + 1);
    return h;
  }
  h.note = fmt::format("harmonics of the azimuth over {:.6g} to {:.6g} s ({:.4g} revolutions{})", h.start, h.end,
                       h.revolutions, w.start >= 0.0 || w.end >= 0.0 ? ", window from the case" : ", default window");
  // load channels of their own time base: the azimuth interpolated to their times
  std::vector<double> lt_psi;
  if (!r.load_time.empty())
    for (double tl : r.load_time) lt_psi.push_back(interp_linear(t, psi, tl));
  for (const auto& c : r.channels) {
    if (&c == az) continue;
    const bool own = c.load && !r.load_time.empty();
    const auto& tt = own ? r.load_time : t;
    const auto& pp = own ? lt_psi : psi;
    std::vector<double> ps, xs;
    for (std::size_t i = 0; i < tt.size() && i < c.values.size(); ++i)
      if (tt[i] >= h.start - 1e-12 && tt[i] <= h.end + 1e-12) {
        ps.push_back(pp[i]);
        xs.push_back(c.values[i]);
      }
    ChannelHarmonics ch;
    ch.name = c.name;
    ch.dimension = c.dimension;
    ch.angle = c.angle;
    if (ps.size() < static_cast<std::size_t>(2 * max_order + 1)) continue;
    const HarmonicFit f = fit_harmonics(ps, xs, max_order);
    ch.mean = f.mean;
    for (int n : h.orders) {
      ch.amplitude.push_back(f.amplitude(n));
      ch.phase.push_back(f.phase(n));
    }
    h.channels.push_back(std::move(ch));
  }
  h.done = true;
  return h;
}

}  // namespace ff::featherstop
