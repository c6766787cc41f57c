// Transfer-function (eqs. 193-211) and state-space response methods against exact solutions of a single-degree-
// of-freedom oscillator and a coupled two-mode system, for a step and a 1-cosine force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <string>

#include <fmt/format.h>

#include "analysis/response/state_space.hpp"
#include "analysis/response/transfer_function.hpp"
#include "core/decompositions.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;
using ff::kPi;

FlutterModel structure_only(const Eigen::MatrixXd& m, const Eigen::MatrixXd& k) {
  FlutterModelData d;
  d.mass = m;
  d.stiffness = k;
  d.reference_semichord = 1.0;
  return FlutterModel(std::move(d));
}

// Undamped x'' + w^2 x = f(t) / m_modal from rest: exact step and 1-cosine responses.
struct Sdof {
  double w, mm;  // frequency [rad/s], modal mass
  [[nodiscard]] double step(double f0, double t) const { return f0 / (mm * w * w) * (1.0 - std::cos(w * t)); }
  // f = f0/2 (1 - cos(W t)) on [0, T], W = 2 pi / T; free vibration after T.
  [[nodiscard]] double one_minus_cosine(double f0, double period, double t) const {
    const double big = 2.0 * kPi / period;
    auto x = [&](double s) {
      return f0 / (2.0 * mm * w * w) * (1.0 - std::cos(w * s)) -
             f0 / (2.0 * mm * (w * w - big * big)) * (std::cos(big * s) - std::cos(w * s));
    };
    auto v = [&](double s) {
      return f0 / (2.0 * mm * w) * std::sin(w * s) -
             f0 / (2.0 * mm * (w * w - big * big)) * (-big * std::sin(big * s) + w * std::sin(w * s));
    };
    if (t <= period) return x(t);
    const double tau = t - period;
    return x(period) * std::cos(w * tau) + v(period) / w * std::sin(w * tau);
  }
};

ResponseSystem make_system(const FlutterModel& fm) {
  // No strips: speed and density only matter for the root matching (k = omega b_r / V in the k-method sweep).
  return ResponseSystem{fm, 50.0, 1.0, {}, Eigen::MatrixXd(0, fm.size()), {}};
}

// Eq. 210 is Newmark's average-acceleration rule: no amplitude error, relative period error (w dt)^2 / 12, so the
// phase error after time t is w t (w dt)^2 / 12; the displacement error is at most that times the largest
// modal amplitude (times 2 for the 1-cosine's free-vibration part, whose amplitude can reach twice the static one).
double newmark_bound(double w, double dt, double t_end, double amplitude) {
  return 2.0 * w * t_end * (w * dt) * (w * dt) / 12.0 * amplitude;
}
// State-space stepping is exact for inputs linear between samples; a step is such an input (error: round-off of
// the matrix exponential, ~1e-13 relative, compounded over the steps). 1-cosine: the linear interpolation of the
// input errs by at most dt^2/8 |f''| = dt^2 W^2 f0 / 16, which the oscillator amplifies by at most 1/(1-(W/w)^2) + 1.
constexpr double kExactStepRel = 1e-9;

TEST(ResponseMethods, SdofStepAndOneMinusCosineMatchExactSolution) {
  const double m = 2.0, k = 800.0;  // w = 20 rad/s
  const FlutterModel fm = structure_only(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, k));
  const ResponseSystem s = make_system(fm);
  const Sdof exact{std::sqrt(k / m), m};
  const double f0 = 3.0, period = 0.5;  // 1-cosine force of 0.5 s (W = 12.6 rad/s, below w)
  const double t_end = 5.0 * 2.0 * kPi / exact.w;
  const TimeGrid grid{2.0 * kPi / exact.w / 200.0, 1000};
  for (int shape = 0; shape < 2; ++shape) {
    Excitation e;
    TimeFunction tfun;
    tfun.kind = shape == 0 ? TimeFunction::Kind::step : TimeFunction::Kind::one_minus_cosine;
    tfun.amplitude = f0;
    tfun.duration = period;
    e.forces.push_back({Eigen::VectorXd::Constant(1, 1.0), tfun});
    const double amp = f0 / k;
    const auto ss = state_space_response(s, e, grid);
    for (auto src : {RootSource::pk, RootSource::k_method, RootSource::quasi_steady}) {
      TransferFunctionOptions o;
      o.source = src;
      const auto tf = transfer_function_response(s, e, grid, o);
      double err_tf = 0.0, err_ss = 0.0;
      for (int i = 0; i <= grid.steps; ++i) {
        const double t = grid.time(i);
        const double x = shape == 0 ? exact.step(f0, t) : exact.one_minus_cosine(f0, period, t);
        err_tf = std::max(err_tf, std::abs(tf.coordinates(0, i) - x));
        err_ss = std::max(err_ss, std::abs(ss.coordinates(0, i) - x));
      }
      ::testing::Test::RecordProperty(std::string("sdof_err_tf_") + to_string(src) + "_" + std::to_string(shape),
                                      fmt::format("{:.4g}", err_tf / amp));
      ::testing::Test::RecordProperty("sdof_err_ss_" + std::to_string(shape), fmt::format("{:.4g}", err_ss / amp));
      EXPECT_LT(err_tf, newmark_bound(exact.w, grid.dt, t_end, amp)) << to_string(src) << " shape " << shape;
      const double big = 2.0 * kPi / period;
      const double foh = shape == 0 ? kExactStepRel * amp
                                    : grid.dt * grid.dt * big * big * f0 / 16.0 / k *
                                          (1.0 / (1.0 - big * big / (exact.w * exact.w)) + 1.0);
      EXPECT_LT(err_ss, foh + kExactStepRel * amp) << "shape " << shape;
    }
  }
}

TEST(ResponseMethods, TwoModeSystemMatchesModalSuperposition) {
  Eigen::MatrixXd m(2, 2), k(2, 2);
  m << 2.0, 0.5, 0.5, 1.0;
  k << 3000.0, -1000.0, -1000.0, 2000.0;
  const FlutterModel fm = structure_only(m, k);
  const ResponseSystem s = make_system(fm);
  // Independent exact solution: modal decomposition, then closed-form SDOF responses.
  const ff::SymmetricEigen ev = ff::generalized_symmetric_eigen(k, m);
  const Eigen::Vector2d w = ev.values.cwiseSqrt();
  const Eigen::Matrix2d phi = ev.vectors;  // unit modal mass
  const Eigen::Vector2d shape(1.0, -0.4);
  const double f0 = 5.0, period = 0.3;
  const TimeGrid grid{2.0 * kPi / w(1) / 200.0, 1600};
  const double t_end = grid.time(grid.steps);
  for (int form = 0; form < 2; ++form) {
    Excitation e;
    TimeFunction tfun;
    tfun.kind = form == 0 ? TimeFunction::Kind::step : TimeFunction::Kind::one_minus_cosine;
    tfun.amplitude = f0;
    tfun.duration = period;
    e.forces.push_back({shape, tfun});
    auto exact = [&](double t) {
      Eigen::Vector2d x = Eigen::Vector2d::Zero();
      for (int j = 0; j < 2; ++j) {
        const Sdof sd{w(j), 1.0};
        const double fj = phi.col(j).dot(shape) * f0;
        x += phi.col(j) * (form == 0 ? sd.step(fj, t) : sd.one_minus_cosine(fj, period, t));
      }
      return x;
    };
    double amp = 0.0;
    for (int j = 0; j < 2; ++j) amp += phi.col(j).cwiseAbs().maxCoeff() * std::abs(phi.col(j).dot(shape)) * f0 / (w(j) * w(j));
    const auto ss = state_space_response(s, e, grid);
    for (auto src : {RootSource::pk, RootSource::k_method, RootSource::quasi_steady}) {
      TransferFunctionOptions o;
      o.source = src;
      const auto tf = transfer_function_response(s, e, grid, o);
      double err_tf = 0.0, err_ss = 0.0;
      for (int i = 0; i <= grid.steps; ++i) {
        const Eigen::Vector2d x = exact(grid.time(i));
        err_tf = std::max(err_tf, (tf.coordinates.col(i) - x).cwiseAbs().maxCoeff());
        err_ss = std::max(err_ss, (ss.coordinates.col(i) - x).cwiseAbs().maxCoeff());
      }
      ::testing::Test::RecordProperty(std::string("two_err_tf_") + to_string(src) + "_" + std::to_string(form),
                                      fmt::format("{:.4g}", err_tf / amp));
      ::testing::Test::RecordProperty("two_err_ss_" + std::to_string(form), fmt::format("{:.4g}", err_ss / amp));
      EXPECT_LT(err_tf, newmark_bound(w(1), grid.dt, t_end, amp)) << to_string(src) << " form " << form;
      const double big = 2.0 * kPi / period;
      const double foh = form == 0 ? 0.0
                                   : grid.dt * grid.dt * big * big * f0 / 16.0 / (w(0) * w(0)) *
                                         (1.0 / std::abs(1.0 - big * big / (w(0) * w(0))) + 1.0) * 2.0;
      EXPECT_LT(err_ss, foh + kExactStepRel * amp) << "form " << form;
    }
  }
}

TEST(ResponseMethods, CutoffAndPoleZeroCancellationDropRoots) {
  // Uncoupled modes at 10 and 40 rad/s: coordinate 1 sees only mode 1, so mode 2's pole is cancelled by a zero
  // of that channel (zero residue), and kept in channel 2. A 20 rad/s cutoff drops mode 2 altogether.
  const FlutterModel fm = structure_only(Eigen::Matrix2d::Identity(), Eigen::Vector2d(100.0, 1600.0).asDiagonal());
  const ResponseSystem s = make_system(fm);
  const Eigen::MatrixXd forces = Eigen::Vector2d(1.0, 1.0);
  TransferFunctionOptions o;
  o.source = RootSource::quasi_steady;
  const auto tf = build_transfer_function(s, forces, o);
  ASSERT_EQ(tf.terms.size(), 2u);
  const int m2 = tf.terms[0].frequency > tf.terms[1].frequency ? 0 : 1;
  EXPECT_FALSE(tf.active(0, m2));
  EXPECT_TRUE(tf.active(0, 1 - m2));
  EXPECT_TRUE(tf.active(1, m2));
  EXPECT_FALSE(tf.active(1, 1 - m2));
  o.cutoff_frequency = 20.0;
  const auto cut = build_transfer_function(s, forces, o);
  EXPECT_EQ(cut.terms.size(), 1u);
  EXPECT_EQ(cut.dropped_above_cutoff, 1);
  EXPECT_NEAR(cut.terms[0].frequency, 10.0, 1e-9);
  // eq. 211 with the retained roots: channel 1's static gain 1/100 stays, channel 2's 1/1600 is gone with its root.
  const auto g = steady_state_gain(cut);
  EXPECT_NEAR(g(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(g(1, 0), 0.0, 1e-15);
}

TEST(ResponseMethods, NearlyRepeatedRootsAndSeparateInputsSurviveThePoleZeroTest) {
  // Three uncoupled modes 0.5 % apart (the three blades of a folded rotor) and a channel that sums them (a load
  // that all three carry). The channel's transfer function has zeros between the poles, each within 0.5 % of |p|:
  // measured against |p| they would "cancel" every root and the channel would read zero. Measured against the
  // root spacing they cancel nothing. Two inputs, a step on (1, 1, 1) and a 1-cosine on (1, -1, 1): their sum
  // (2, 0, 2) does not see mode 2, the actual inputs do. Exact: modal superposition of closed forms.
  const Eigen::Vector3d w(10.0, 10.05, 10.1);
  const FlutterModel fm = structure_only(Eigen::Matrix3d::Identity(), w.cwiseAbs2().asDiagonal());
  ResponseSystem s = make_system(fm);
  s.outputs = Eigen::RowVector3d(1.0, 1.0, 1.0);
  s.channels = {{"sum of the three", ff::dim::length}};
  const Eigen::Vector3d step_shape(1.0, 1.0, 1.0), cos_shape(1.0, -1.0, 1.0);
  const double period = 0.3;
  Excitation e;
  TimeFunction step, bump;
  bump.kind = TimeFunction::Kind::one_minus_cosine;
  bump.duration = period;
  e.forces.push_back({step_shape, step});
  e.forces.push_back({cos_shape, bump});
  const TimeGrid grid{2.0 * kPi / w(2) / 200.0, 1600};
  const double t_end = grid.time(grid.steps);
  auto exact = [&](double t) {
    Eigen::Vector3d x;
    for (int j = 0; j < 3; ++j) {
      const Sdof sd{w(j), 1.0};
      x(j) = sd.step(step_shape(j), t) + sd.one_minus_cosine(cos_shape(j), period, t);
    }
    return x;
  };
  double amp = 0.0;
  for (int j = 0; j < 3; ++j) amp += (std::abs(step_shape(j)) + std::abs(cos_shape(j))) / (w(j) * w(j));
  TransferFunctionOptions o;
  o.source = RootSource::quasi_steady;  // exact partial fractions: only eq. 210's marching error remains
  ASSERT_EQ(o.pole_zero_tolerance, 0.01);  // the report's 1 %
  const auto forces = quasi_steady_input_forces(s, e);
  const auto tf = build_transfer_function(s, forces, o);
  ASSERT_EQ(tf.terms.size(), 3u);
  for (Eigen::Index t = 0; t < 3; ++t) EXPECT_TRUE(tf.active(3, t)) << "sum channel, root " << t;
  // each coordinate channel sees only its own mode: the other two are exact pole-zero pairs and go
  for (int c = 0; c < 3; ++c)
    for (Eigen::Index t = 0; t < 3; ++t)
      EXPECT_EQ(tf.active(c, t), std::abs(tf.terms[static_cast<std::size_t>(t)].frequency - w(c)) < 1e-6)
          << "channel q" << c + 1 << ", root " << t;
  const auto h = transfer_function_response(s, e, grid, o);
  double err_q = 0.0, err_sum = 0.0, peak_sum = 0.0;
  for (int i = 0; i <= grid.steps; ++i) {
    const Eigen::Vector3d x = exact(grid.time(i));
    err_q = std::max(err_q, (h.coordinates.col(i) - x).cwiseAbs().maxCoeff());
    err_sum = std::max(err_sum, std::abs(h.outputs(0, i) - x.sum()));
    peak_sum = std::max(peak_sum, std::abs(x.sum()));
  }
  ::testing::Test::RecordProperty("repeated_err_q", fmt::format("{:.4g}", err_q / amp));
  ::testing::Test::RecordProperty("repeated_err_sum", fmt::format("{:.4g}", err_sum / peak_sum));
  EXPECT_LT(err_q, newmark_bound(w(2), grid.dt, t_end, amp));
  EXPECT_LT(err_sum, newmark_bound(w(2), grid.dt, t_end, amp));
}

// The pole-zero test decided from the partial fractions (zeros_within_reach) against the zeros of the Rosenbrock
// pencil (transfer_zeros, LAPACK's QZ) on 400 random channels of 12 terms (10 second-order, 2 first-order), half
// of them with one term's residue chosen so that a zero lies at a set distance from its pole: 0.3, 0.9, 1.1 and
// 3 reaches (reach = 1 % of the pole's distance to its nearest neighbour, as build_transfer_function uses).
// Every decided entry must agree with the QZ zeros; the planted zeros at 0.3 and 3 reaches must be decided.
TEST(ResponseMethods, PoleZeroTestFromPartialFractionsAgreesWithThePencilZeros) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  using cd = std::complex<double>;
  int decided = 0, entries = 0, planted_decided = 0, planted_strict = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<ModalTerm> terms;
    for (int t = 0; t < 12; ++t) {
      ModalTerm m;
      m.n0 = Eigen::MatrixXd::Constant(1, 1, u(rng));
      m.n1 = Eigen::MatrixXd::Zero(1, 1);
      if (t < 10) {
        const double w = 5.0 + 3.0 * t + u(rng), zeta = 0.02 + 0.05 * std::abs(u(rng));
        m.pole = cd(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
        m.d0 = std::norm(m.pole);
        m.d1 = -2.0 * m.pole.real();
        m.n1(0, 0) = u(rng);
        m.n0 *= m.d0;
      } else {
        m.first_order = true;
        m.pole = cd(-(1.0 + 4.0 * (t - 10)) * (1.5 + u(rng)), 0.0);
      }
      terms.push_back(m);
    }
    std::vector<double> reach(terms.size());
    for (std::size_t t = 0; t < terms.size(); ++t) {
      double d = std::abs(terms[t].pole);
      if (!terms[t].first_order) d = std::min(d, 2.0 * terms[t].pole.imag());
      for (std::size_t q = 0; q < terms.size(); ++q)
        if (q != t) d = std::min({d, std::abs(terms[t].pole - terms[q].pole), std::abs(terms[t].pole - std::conj(terms[q].pole))});
      reach[t] = 0.01 * d;
    }
    // plant a zero at z = p + dist e^{i theta} next to a second-order term's pole: solve the term's real n0, n1 so
    // that its fraction cancels the other terms' value at z
    const std::size_t target = static_cast<std::size_t>(trial % 10);
    const double planted[4] = {0.3, 0.9, 1.1, 3.0};
    const double dist = planted[(trial / 10) % 4];
    const bool plant = trial % 2 == 0;
    if (plant) {
      const cd p = terms[target].pole;
      const cd z = p + dist * reach[target] * std::exp(cd(0.0, 2.0 * kPi * (0.5 + 0.5 * u(rng))));
      cd rest = 0.0;
      for (std::size_t q = 0; q < terms.size(); ++q) {
        if (q == target) continue;
        const auto& m = terms[q];
        rest += m.first_order ? m.n0(0, 0) / (z - m.pole) : (m.n0(0, 0) + m.n1(0, 0) * z) / (z * z + m.d1 * z + m.d0);
      }
      // (n0 + n1 z) / den(z) = -rest: two real equations in n0, n1
      const cd rhs = -rest * (z * z + terms[target].d1 * z + terms[target].d0);
      // n0 + n1 z = rhs: imaginary part n1 Im z = Im rhs
      terms[target].n1(0, 0) = rhs.imag() / z.imag();
      terms[target].n0(0, 0) = rhs.real() - terms[target].n1(0, 0) * z.real();
    }
    const auto near = zeros_within_reach(terms, 0, 0, reach);
    const auto zeros = transfer_zeros(terms, 0, 0);
    for (std::size_t t = 0; t < terms.size(); ++t) {
      const bool qz = std::any_of(zeros.begin(), zeros.end(), [&](const cd& z) { return std::abs(z - terms[t].pole) <= reach[t]; });
      ++entries;
      if (near[t] >= 0) {
        ++decided;
        EXPECT_EQ(near[t] == 1, qz) << "trial " << trial << ", term " << t;
      }
    }
    if (plant && (dist < 0.5 || dist > 2.0)) {
      ++planted_strict;
      if (near[target] >= 0) {
        ++planted_decided;
        EXPECT_EQ(near[target], dist < 1.0 ? 1 : 0) << "trial " << trial;
      }
    }
  }
  ::testing::Test::RecordProperty("pole_zero_decided_fraction", fmt::format("{:.4f}", double(decided) / entries));
  EXPECT_EQ(planted_decided, planted_strict);
  EXPECT_GT(decided, 0.95 * entries);
}

TEST(ResponseMethods, FruehMillerDampingEq213) {
  // eq. 213 by hand: g = 0.04 (required damping: unstable side), omega 10 rad/s falling 0.02 rad/s per m/s at
  // 100 m/s: (1 - (100 / 10)(-0.02)) = 1.2, zeta = -0.5 * 1.2 * 0.04 = -0.024.
  EXPECT_NEAR(frueh_miller_damping(0.04, 10.0, -0.02, 100.0), -0.024, 1e-15);
  EXPECT_NEAR(frueh_miller_damping(-0.04, 10.0, 0.0, 100.0), 0.02, 1e-15);  // no frequency change: zeta = -g/2
  EXPECT_THROW((void)frueh_miller_damping(0.01, 0.0, 0.0, 100.0), std::invalid_argument);
}

TEST(ResponseMethods, Eq210IsTheTrapezoidalRuleOfTheOscillator) {
  // eq. 210 march vs the exact discrete solution of the average-acceleration rule for a free decay: for
  // z'' + w^2 z = 0 the rule conserves (z'^2 + w^2 z^2) exactly, an independent property of the scheme.
  const double w = 7.0, dt = 0.01;
  Eigen::RowVectorXd u = Eigen::RowVectorXd::Zero(2000);
  u(0) = 1.0;  // an impulse-like first sample puts energy in, then free vibration
  u(1) = 1.0;
  Eigen::RowVectorXd z, zd;
  march_eq210(1.0, w * w, 0.0, u, dt, z, zd);
  const double e2 = zd(2) * zd(2) + w * w * z(2) * z(2);
  for (Eigen::Index k = 3; k < u.size(); ++k) EXPECT_NEAR((zd(k) * zd(k) + w * w * z(k) * z(k)) / e2, 1.0, 1e-10);
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
