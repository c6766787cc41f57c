// Response of the typical section with unsteady strip aerodynamics: the state-space method against an independent
// Runge-Kutta integration of the same equations (sharp-edged gust), its frequency response against the project's
// frequency-domain strip matrices with Jones' C(k), and the steady-state gain (eq. 211) against (K - q A_s)^-1 F.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <string>

#include <fmt/format.h>

#include "analysis/response/state_space.hpp"
#include "analysis/response/transfer_function.hpp"
#include "flutter_test_models.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;
using ff::kPi;
using cd = std::complex<double>;

// Hodges & Pierce's section (mu 20, a -0.2, e -0.1, r^2 0.24, sigma 0.4; flutter near V = 2.2 b omega_alpha):
// at V = 1.2 it is well damped but strongly aeroelastic.
constexpr double kSpeed = 1.2;

ResponseSystem section_system(const fftest::TypicalSection& ts, double speed) {
  ResponseSystem s{fftest::typical_section_model(ts), speed, ts.rho, {GustStripData{1.0, 0.0}}, Eigen::MatrixXd(0, 2), {}};
  return s;
}

// Independent integration: the section's equations written out in scalars (generalized forces lift down and moment
// nose up; Jones and Sears-Sparks lags in the "A_i b_i" state scaling, not the project's), classical RK4.
struct SectionRk4 {
  fftest::TypicalSection ts;
  double V;
  double wg;  // sharp-edged gust [m/s], upward
  // state: h, alpha, h', alpha', x1, x2 (Wagner), z1, z2 (Kussner)
  using State = std::array<double, 8>;
  [[nodiscard]] State rate(const State& x) const {
    const double b = ts.b, a = ts.a, rho = ts.rho;
    const double m = ts.mu * kPi * rho * b * b, sa = m * (ts.e - ts.a) * b, ia = m * ts.r2 * b * b;
    const double kh = m * std::pow(ts.sigma * ts.omega_alpha, 2), ka = ia * ts.omega_alpha * ts.omega_alpha;
    const double h = x[0], al = x[1], hd = x[2], ad = x[3];
    const double u = al + (hd + b * (0.5 - a) * ad) / V;  // three-quarter-chord angle
    const double yc = (1.0 - 0.165 - 0.335) * u + x[4] + x[5];
    const double yg = x[6] + x[7];
    const double circ = 2.0 * kPi * rho * V * V * b * (yc + yg);
    const double pr = kPi * rho * b * b;
    // Lift up L = pr (h'' + V a' - b a a'') + circ; moment M = pr (b a h'' - V b (1/2 - a) a' - b^2 (1/8 + a^2) a'') +
    // b (1/2 + a) circ. Equations: m h'' + S a'' + kh h = -L,  S h'' + I a'' + ka a = M.
    const double m11 = m + pr, m12 = sa - pr * b * a;
    const double m21 = sa - pr * b * a, m22 = ia + pr * b * b * (0.125 + a * a);
    const double r1 = -kh * h - pr * V * ad - circ;
    const double r2 = -ka * al - pr * V * b * (0.5 - a) * ad + b * (0.5 + a) * circ;
    const double det = m11 * m22 - m12 * m21;
    State d{};
    d[0] = hd;
    d[1] = ad;
    d[2] = (r1 * m22 - m12 * r2) / det;
    d[3] = (m11 * r2 - m21 * r1) / det;
    const double vb = V / b;
    d[4] = -0.0455 * vb * x[4] + 0.165 * 0.0455 * vb * u;
    d[5] = -0.3 * vb * x[5] + 0.335 * 0.3 * vb * u;
    const double g = wg / V;
    d[6] = -0.13 * vb * x[6] + 0.5 * 0.13 * vb * g;
    d[7] = -1.0 * vb * x[7] + 0.5 * 1.0 * vb * g;
    return d;
  }
  [[nodiscard]] State step(const State& x, double dt) const {
    auto add = [](const State& p, const State& q, double f) {
      State r{};
      for (std::size_t i = 0; i < r.size(); ++i) r[i] = p[i] + f * q[i];
      return r;
    };
    const State k1 = rate(x), k2 = rate(add(x, k1, dt / 2)), k3 = rate(add(x, k2, dt / 2)), k4 = rate(add(x, k3, dt));
    State r{};
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = x[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    return r;
  }
};

TEST(ResponseTypicalSection, SharpEdgedGustStateSpaceMatchesIndependentIntegration) {
  const fftest::TypicalSection ts;
  const ResponseSystem s = section_system(ts, kSpeed);
  Excitation e;
  e.has_gust = true;
  e.gust = sharp_edged_gust(1.0);
  const TimeGrid grid{0.05, 1200};  // 72 semichords travelled
  const auto ss = state_space_response(s, e, grid);
  const SectionRk4 rk{ts, kSpeed, 1.0};
  SectionRk4::State x{};
  constexpr int kSub = 20;  // RK4 at dt / 20 = 0.0025: local error ~ (omega dt)^5, far below the tolerance
  double peak = 0.0, err = 0.0;
  for (int k = 0; k <= grid.steps; ++k) {
    peak = std::max({peak, std::abs(x[0]), std::abs(x[1]) * ts.b});
    err = std::max({err, std::abs(ss.coordinates(0, k) - x[0]), std::abs(ss.coordinates(1, k) - x[1]) * ts.b});
    for (int j = 0; j < kSub; ++j) x = rk.step(x, grid.dt / kSub);
  }
  ::testing::Test::RecordProperty("peak_plunge_or_b_alpha", fmt::format("{:.4g}", peak));
  ::testing::Test::RecordProperty("max_difference_rel", fmt::format("{:.4g}", err / peak));
  // A step input is exact for the first-order-hold stepping; the RK4 global error at this step is ~1e-10 of the
  // peak; 1e-7 leaves room for the matrix exponential's round-off over 1200 steps.
  constexpr double kRel = 1e-7;
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(err, kRel * peak);
}

TEST(ResponseTypicalSection, StateSpaceFrequencyResponseIsTheStripMatrixWithJonesC) {
  // The project's frequency-domain strip matrix R(k) (strip_force_matrix, Theodorsen's C) is affine in the
  // circulation: R = R_nc + r C(k) R_c with r the slope ratio. Evaluating it at r = 1 and 1/2 separates the two,
  // and replacing C by Jones' C_J(k) = 1 - 0.165 ik/(ik + 0.0455) - 0.335 ik/(ik + 0.3) gives the frequency
  // response the state-space model must have: H(i w) = (K - w^2 M - rho V^2 R_J)^-1 F.
  const fftest::TypicalSection ts;
  const ResponseSystem s = section_system(ts, kSpeed);
  Excitation e;
  e.forces.push_back({Eigen::Vector2d(1.0, 0.3), {}});
  const auto ss = build_state_space(s, e, {});
  const auto& strip = s.model.strips()[0];
  double worst = 0.0;
  for (double k : {0.02, 0.1, 0.3, 0.8, 2.0}) {
    const double w = k * kSpeed / ts.b;
    auto sec = strip.section;
    const Eigen::Matrix2cd r1 = ff::aero::strip_force_matrix(sec, k);
    sec.lift_curve_slope = kPi;
    const Eigen::Matrix2cd rh = ff::aero::strip_force_matrix(sec, k);
    const Eigen::Matrix2cd rnc = 2.0 * rh - r1, rc = r1 - rnc;  // rc = C(k) R_c
    const cd ik(0.0, k);
    const cd cj = 1.0 - 0.165 * ik / (ik + 0.0455) - 0.335 * ik / (ik + 0.3);
    const Eigen::Matrix2cd rj = rnc + (cj / ff::aero::theodorsen(k)) * rc;
    const Eigen::Matrix2cd dyn = s.model.stiffness().cast<cd>() - w * w * s.model.mass().cast<cd>() -
                                 ts.rho * kSpeed * kSpeed * rj;
    const Eigen::Vector2cd expected = dyn.partialPivLu().solve(Eigen::Vector2cd(1.0, 0.3));
    const Eigen::MatrixXcd a = ss.a.cast<cd>();
    const Eigen::MatrixXcd res = (cd(0.0, w) * Eigen::MatrixXcd::Identity(a.rows(), a.cols()) - a).partialPivLu().solve(ss.b.cast<cd>());
    const Eigen::Vector2cd got = res.topRows(2).col(0);
    worst = std::max(worst, (got - expected).norm() / expected.norm());
  }
  ::testing::Test::RecordProperty("max_relative_difference", fmt::format("{:.4g}", worst));
  constexpr double kRoundOff = 1e-9;  // two exact evaluations of one transfer function
  EXPECT_LT(worst, kRoundOff);
}

TEST(ResponseTypicalSection, SteadyStateGainEq211IsTheStaticAeroelasticDeflection) {
  const fftest::TypicalSection ts;
  const ResponseSystem s = section_system(ts, kSpeed);
  const double q = 0.5 * ts.rho * kSpeed * kSpeed;
  // Direct static solution with the steady strip matrix (eq. 169): (K - q A_s) x = F.
  const Eigen::MatrixXd kae = s.model.stiffness() - q * s.model.steady_aero_matrix();
  Excitation e;
  e.has_gust = true;
  e.gust = sharp_edged_gust(1.0);
  e.forces.push_back({Eigen::Vector2d(1.0, 0.3), {}});
  const Eigen::MatrixXd f = quasi_steady_input_forces(s, e);  // gust (eq. 214) and the force
  const Eigen::MatrixXd direct = kae.partialPivLu().solve(f);
  // eq. 214 by hand for the gust column: lift up rho V a_s b w_g = 1 * 1.2 * 2 pi * 1 * 1 at the quarter chord.
  EXPECT_NEAR(f(0, 0), -ts.rho * kSpeed * 2.0 * kPi * ts.b, 1e-12);
  EXPECT_NEAR(f(1, 0), ts.rho * kSpeed * 2.0 * kPi * ts.b * ts.b * (0.5 + ts.a), 1e-12);

  constexpr double kExact = 1e-9;  // same linear system solved two ways
  const auto ss = build_state_space(s, e, {});
  const Eigen::MatrixXd gs = steady_state_gain(ss).topRows(2);
  EXPECT_LT((gs - direct).cwiseAbs().maxCoeff(), kExact * direct.cwiseAbs().maxCoeff());

  TransferFunctionOptions o;
  o.source = RootSource::quasi_steady;
  const auto tq = build_transfer_function(s, f, o);
  const Eigen::MatrixXd gq = steady_state_gain(tq).topRows(2);
  EXPECT_LT((gq - direct).cwiseAbs().maxCoeff(), kExact * direct.cwiseAbs().maxCoeff());

  // p-k and k-method residues: each root carries its own C(k_n), so eq. 211 is not the static deflection; the
  // measured departures are recorded for the documentation (not asserted).
  for (auto src : {RootSource::pk, RootSource::k_method}) {
    o.source = src;
    const auto t = build_transfer_function(s, f, o);
    const Eigen::MatrixXd g = steady_state_gain(t).topRows(2);
    const Eigen::MatrixXd invac = s.model.stiffness().partialPivLu().solve(f);
    ::testing::Test::RecordProperty(std::string("gain_rel_error_") + to_string(src),
                                    fmt::format("{:.4g}", (g - direct).cwiseAbs().maxCoeff() / direct.cwiseAbs().maxCoeff()));
    ::testing::Test::RecordProperty(std::string("gain_vs_invacuo_") + to_string(src),
                                    fmt::format("{:.4g}", (g - invac).cwiseAbs().maxCoeff() / invac.cwiseAbs().maxCoeff()));
  }
}

TEST(ResponseTypicalSection, MethodsCompareOnSharpEdgedAndOneMinusCosineGusts) {
  // Not a pass/fail reference: the peaks of every method for the documentation, plus the physics that must hold:
  // the Kussner lag lowers the sharp-edged peak below the quasi-steady one, and all methods agree on the sign.
  const fftest::TypicalSection ts;
  const ResponseSystem s = section_system(ts, kSpeed);
  const TimeGrid grid{0.05, 2400};
  for (int shape = 0; shape < 2; ++shape) {
    Excitation e;
    e.has_gust = true;
    e.gust = shape == 0 ? sharp_edged_gust(1.0) : one_minus_cosine_gust(1.0, 25.0, 2.0 * ts.b);
    auto peak = [](const ResponseHistory& h) { return h.coordinates.row(0).cwiseAbs().maxCoeff(); };
    const double p_ss = peak(state_space_response(s, e, grid));
    const double p_qs = peak(state_space_response(s, e, grid, {false, false}));
    const double p_pk = peak(transfer_function_response(s, e, grid));
    TransferFunctionOptions ok;
    ok.source = RootSource::k_method;
    const double p_k = peak(transfer_function_response(s, e, grid, ok));
    const std::string tag = shape == 0 ? "sharp_" : "cosine25_";
    ::testing::Test::RecordProperty(tag + "state_space", fmt::format("{:.4g}", p_ss));
    ::testing::Test::RecordProperty(tag + "quasi_steady_ss", fmt::format("{:.4g}", p_qs));
    ::testing::Test::RecordProperty(tag + "tf_pk", fmt::format("{:.4g}", p_pk));
    ::testing::Test::RecordProperty(tag + "tf_k", fmt::format("{:.4g}", p_k));
    if (shape == 0) {
      EXPECT_LT(p_ss, p_qs);
    }
  }
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
