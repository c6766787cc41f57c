// Wing flow field ahead of the wing (eqs. 108-126) against closed-form potential flow; blade element location (eq. 133).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "aero/wing_interference.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::aero;
using cd = std::complex<double>;

namespace {
constexpr cd kI{0.0, 1.0};
// Closed forms and the code evaluate the same analytic function by different algebra; a dozen
// operations on O(1) numbers round to ~1e-15 relative.
constexpr double kRoundoff = 1e-12;

void record(const char* name, double value) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(3) << value;
  ::testing::Test::RecordProperty(name, os.str());
}

// sqrt(zeta - f) sqrt(zeta + f): cut on [-f, f] only, ~ zeta far away (principal roots).
cd slit_root(cd zeta, double f) { return std::sqrt(zeta - f) * std::sqrt(zeta + f); }

// Ellipse with semi-axes a (along the stream), b: u - i v written directly in zeta (circle theorem
// W = U (Z + R1^2/Z) and Z = (zeta + slit_root) / 2, 1/Z = (zeta - slit_root) / (2 R2^2), R1^2/R2^2 = (a+b)/(a-b)).
cd ellipse_closed_form(double a, double b, double U, cd zeta) {
  const cd s = slit_root(zeta, std::sqrt(a * a - b * b));
  return 0.5 * U * ((1.0 + zeta / s) + (a + b) / (a - b) * (1.0 - zeta / s));
}

// Surface speed on the ellipse x = a cos t, y = b sin t (Milne-Thomson, Theoretical Hydrodynamics, 5th ed. 1968, sec. 6.22).
double ellipse_surface_speed(double a, double b, double U, double t) {
  return U * (a + b) * std::abs(std::sin(t)) / std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t));
}

// Complex potential of the flat plate of chord c, stream (u, v), Kutta circulation, as a function of zeta
// (eq. 116 with its own inverse map); derivative by central difference.
cd plate_potential(double c, double u, double v, cd zeta, cd Z_ref) {
  const double R = c / 4;
  const cd Z = 0.5 * (zeta + slit_root(zeta, 2 * R));
  const double gamma = kPi * v * c;  // eq. 122, checked separately by a contour integral
  // log(Z / Z_ref): branch cut away from the stencil; the constant log(Z_ref) does not affect dW/dzeta.
  return u * (Z + R * R / Z) - kI * v * (Z - R * R / Z) + kI * gamma / (2 * kPi) * std::log(Z / Z_ref);
}
cd plate_velocity_by_differences(double c, double u, double v, cd zeta, double h) {
  const cd Z_ref = 0.5 * (zeta + slit_root(zeta, c / 2));
  return (plate_potential(c, u, v, zeta + h, Z_ref) - plate_potential(c, u, v, zeta - h, Z_ref)) / (2 * h);
}

// Exact flow about the ellipse at incidence alpha with the rear stagnation point at the trailing edge
// (circle theorem in the Z-plane, Gamma = 4 pi U R1 sin alpha clockwise): perturbation u - i v minus free stream.
cd ellipse_at_incidence_perturbation(double c, double tc, double U, double alpha, cd zeta) {
  const double R1 = c * (1 + tc) / 4, R2 = c * std::sqrt(1 - tc * tc) / 4;
  const cd Z = 0.5 * (zeta + slit_root(zeta, 2 * R2));
  const double gamma = 4 * kPi * U * R1 * std::sin(alpha);
  const cd dW_dZ = U * (std::exp(-kI * alpha) - R1 * R1 * std::exp(kI * alpha) / (Z * Z)) + kI * gamma / (2 * kPi * Z);
  return dW_dZ * Z * Z / (Z * Z - R2 * R2) - U * std::exp(-kI * alpha);
}

std::string error_of(const WingSection& s) {
  try {
    (void)wing_perturbation_velocity(s, 100.0, 0.0, -1.0, 0.0);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

// ---- Ellipse at zero incidence (eqs. 108-115) ----

TEST(WingInterference, EllipseMapsToItsSemiAxes) {
  // Eqs. 112-113 scaled to chord c: Z = R1 e^{it} maps to a cos t + i b sin t with a = c/2, b = (t/c) c/2.
  const WingSection s{2.0, 0.15};
  const double R1 = ellipse_circle_radius(s), R2 = ellipse_mapping_parameter(s);
  EXPECT_NEAR(R1 + R2 * R2 / R1, 1.0, kRoundoff) << "semi-chord";
  EXPECT_NEAR(R1 - R2 * R2 / R1, 0.15, kRoundoff) << "semi-thickness";
  // The inverse map returns the exterior root and round-trips.
  for (const cd zeta : {cd(-1.3, 0.0), cd(0.2, 0.4), cd(-3.0, -2.0), cd(1.05, 0.01)}) {
    const cd Z = joukowski_inverse(zeta, R2);
    EXPECT_GE(std::abs(Z), R2);
    EXPECT_NEAR(std::abs(Z + R2 * R2 / Z - zeta), 0.0, kRoundoff);
  }
}

TEST(WingInterference, EllipseStagnationSurfaceSpeedAndFarField) {
  const double U = 80.0, c = 1.5, tc = 0.18;
  const WingSection s{c, tc};
  const double a = c / 2, b = tc * c / 2;
  // Leading-edge stagnation point: zero velocity (perturbation -U).
  EXPECT_NEAR(std::abs(ellipse_complex_velocity(s, U, cd(-a, 0.0))), 0.0, kRoundoff * U);
  // Just ahead of it the stagnation-point flow u ~ U (a + b) d / b^2 is still ~1e-7 U at d = 1e-9 c.
  const WingPerturbation le = wing_perturbation_velocity(s, U, 0.0, -1e-9 * c, 0.0);
  EXPECT_FALSE(le.inside_section);
  EXPECT_NEAR(le.chordwise, -U, 1e-6 * U);
  EXPECT_TRUE(wing_perturbation_velocity(s, U, 0.0, 1e-9 * c, 0.0).inside_section) << "just aft: inside";
  // Maximum-thickness point: U (1 + t/c).
  const cd top = ellipse_complex_velocity(s, U, cd(0.0, b));
  EXPECT_NEAR(std::real(top), U * (1 + tc), kRoundoff * U);
  EXPECT_NEAR(std::imag(top), 0.0, kRoundoff * U);
  // Whole surface: speed from Milne-Thomson and flow tangent to the surface.
  double worst = 0;
  for (int k = 1; k < 36; ++k) {
    const double t = kPi * k / 36.0 + 1e-3;  // avoid t = pi/2 duplicates; upper and lower halves
    for (const double sign : {1.0, -1.0}) {
      const cd w = ellipse_complex_velocity(s, U, cd(a * std::cos(t), sign * b * std::sin(t)));
      const double u = std::real(w), v = -std::imag(w);
      const double nx = std::cos(t) / a, ny = sign * std::sin(t) / b;
      EXPECT_NEAR(u * nx + v * ny, 0.0, kRoundoff * U / b) << "tangency at t = " << t;
      EXPECT_NEAR(std::abs(w), ellipse_surface_speed(a, b, U, t), kRoundoff * U);
      worst = std::max(worst, std::abs(std::abs(w) - ellipse_surface_speed(a, b, U, t)));
    }
  }
  record("surface_speed_worst", worst / U);
  // Far field: free stream plus a doublet, w - U -> -U (a + b) b / (2 zeta^2); the next term is
  // smaller by (c/r)^2 = 1e-6.
  const double r = 1000 * c;
  const cd zf(-r * 0.6, r * 0.8);
  const cd doublet = -U * (a + b) * b / (2.0 * zf * zf);
  const cd far = ellipse_complex_velocity(s, U, zf) - U;
  EXPECT_NEAR(std::abs(far - doublet), 0.0, 1e-5 * std::abs(doublet));
  EXPECT_LT(std::abs(far), 1e-6 * U);
}

TEST(WingInterference, EllipseMatchesClosedFormInZeta) {
  const double U = 50.0, c = 1.0, tc = 0.12;
  const WingSection s{c, tc};
  double worst = 0;
  for (const cd zeta : {cd(-0.6, 0.0), cd(-0.9, 0.1), cd(-1.5, -0.4), cd(0.0, 0.3), cd(0.8, -0.05), cd(-0.51, 0.02)}) {
    const cd w = ellipse_complex_velocity(s, U, zeta);
    const cd ref = ellipse_closed_form(c / 2, tc * c / 2, U, zeta);
    EXPECT_NEAR(std::abs(w - ref), 0.0, kRoundoff * U) << zeta;
    worst = std::max(worst, std::abs(w - ref));
  }
  record("closed_form_worst", worst / U);
}

// ---- Flat plate at incidence (eqs. 116-124) ----

TEST(WingInterference, FlatPlateUpwashAheadOfLeadingEdge) {
  // On the chord line a distance d ahead of the leading edge: v = v_inf sqrt(1 + c/d), u = u_inf.
  const double U = 60.0, alpha = 6.0 * kDegToRad, c = 1.2;
  const WingSection plate{c, 0.0};
  for (const double d : {0.02, 0.1, 0.3, 1.0, 5.0}) {
    const WingPerturbation p = wing_perturbation_velocity(plate, U, alpha, -d * c, 0.0);
    const double v_inf = U * std::sin(alpha);
    EXPECT_NEAR(p.normal, v_inf * (std::sqrt(1 + 1 / d) - 1), kRoundoff * U) << "d/c = " << d;
    EXPECT_NEAR(p.chordwise, 0.0, kRoundoff * U) << "d/c = " << d;
  }
  const WingPerturbation p = wing_perturbation_velocity(plate, U, alpha, -0.3 * c, 0.0);
  record("upwash_0.3c_over_U", p.normal / U);
}

TEST(WingInterference, FlatPlateMatchesDifferentiatedPotential) {
  // Step h = 1e-5 c: truncation h^2/6 |W'''|, |W'''| <~ v_inf c^0.5 d^-2.5 ~ 10 * 50 U/c^2 at d >= 0.1 c,
  // i.e. <~ 1e-8 U; rounding eps |W| / h ~ 2e-16 * 60 c U / 1e-5 c ~ 1e-9 U.
  constexpr double kDifferenceTolerance = 1e-7;
  const double U = 60.0, alpha = 8.0 * kDegToRad, c = 1.0;
  const double u = U * std::cos(alpha), v = U * std::sin(alpha);
  double worst = 0;
  for (const cd zeta : {cd(-0.6, 0.0), cd(-0.7, 0.2), cd(-1.2, -0.3), cd(0.0, 0.25), cd(0.3, -0.2), cd(2.0, 0.5)}) {
    const cd w = flat_plate_complex_velocity(c, u, v, zeta);
    const cd ref = plate_velocity_by_differences(c, u, v, zeta, 1e-5 * c);
    EXPECT_NEAR(std::abs(w - ref), 0.0, kDifferenceTolerance * U) << zeta;
    // Eq. 121 with the Kutta circulation is eq. 123.
    EXPECT_NEAR(std::abs(flat_plate_complex_velocity(c, u, v, kutta_circulation(c, v), zeta) - w), 0.0,
                kRoundoff * U);
    worst = std::max(worst, std::abs(w - ref));
  }
  record("potential_difference_worst", worst / U);
}

TEST(WingInterference, FlatPlateKuttaConditionAndLift) {
  const double U = 60.0, alpha = 5.0 * kDegToRad, c = 1.0;
  const double u = U * std::cos(alpha), v = U * std::sin(alpha);
  // Near the trailing edge zeta = c/2 + rho e^{i phi}: with Kutta, u - i v -> u_inf with |w - u_inf| =
  // v_inf sqrt(rho / c) to leading order; without circulation the speed grows as rho^-1/2.
  const double rho = 1e-8 * c;
  for (const double phi : {-2.5, -1.0, 0.0, 1.0, 2.5}) {
    const cd zeta = 0.5 * c + rho * std::exp(kI * phi);
    const cd kutta = flat_plate_complex_velocity(c, u, v, zeta);
    EXPECT_NEAR(std::abs(kutta - u), v * std::sqrt(rho / c), 1e-3 * v * std::sqrt(rho / c)) << phi;
    const cd no_circulation = flat_plate_complex_velocity(c, u, v, 0.0, zeta);
    EXPECT_GT(std::abs(no_circulation), 100 * U) << "without Kutta the trailing edge is singular";
  }
  // Flow tangent to the plate on both faces: total v = 0, i.e. perturbation -v_inf.
  const WingSection plate{c, 0.0};
  for (const double x : {0.1, 0.5, 0.9}) {
    for (const double side : {1e-12, -1e-12}) {
      const WingPerturbation p = wing_perturbation_velocity(plate, U, alpha, x * c, side * c);
      EXPECT_NEAR(p.normal, -v, 1e-5 * U) << "x/c = " << x << " side " << side;
    }
  }
  // Circulation by the contour integral of u - i v around |zeta| = c (trapezoid rule, spectrally accurate
  // for a periodic analytic integrand): Re oint w dzeta = counterclockwise circulation = -pi c v_inf.
  const int n = 256;
  cd integral = 0;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    const cd z = c * std::exp(kI * t);
    integral += flat_plate_complex_velocity(c, u, v, z) * (kI * z) * (2 * kPi / n);
  }
  EXPECT_NEAR(std::real(integral), -kPi * c * v, kRoundoff * U * c);
  EXPECT_NEAR(std::imag(integral), 0.0, kRoundoff * U * c) << "no source";
  // Kutta-Joukowski lift per unit span rho U Gamma: c_l = 2 Gamma / (U c) = 2 pi sin(alpha) (classical flat plate).
  const double cl = 2 * -std::real(integral) / (U * c);
  EXPECT_NEAR(cl, 2 * kPi * std::sin(alpha), 1e-10);
  record("cl_flat_plate_5deg", cl);
}

// ---- Superposition (Figure 15) ----

TEST(WingInterference, SuperpositionOfEllipseAndPlate) {
  const double U = 70.0, alpha = 4.0 * kDegToRad, c = 1.4, tc = 0.15;
  const double u = U * std::cos(alpha), v = U * std::sin(alpha);
  const WingSection s{c, tc};
  double worst = 0;
  for (const auto& [xi, eta] : {std::pair{-0.3, 0.0}, std::pair{-0.5, 0.4}, std::pair{-1.0, -0.6}, std::pair{0.7, 0.5}}) {
    const cd zeta(xi - c / 2, eta);
    const cd expected = (ellipse_closed_form(c / 2, tc * c / 2, u, zeta) - u) +
                        (plate_velocity_by_differences(c, u, v, zeta, 1e-5 * c) - cd(u, -v));
    const WingPerturbation p = wing_perturbation_velocity(s, U, alpha, xi, eta);
    EXPECT_FALSE(p.inside_section);
    EXPECT_NEAR(p.chordwise, std::real(expected), 1e-7 * U);
    EXPECT_NEAR(p.normal, -std::imag(expected), 1e-7 * U);
    worst = std::max(worst, std::abs(cd(p.chordwise, -p.normal) - expected));
  }
  record("superposition_worst", worst / U);
  // Far from the wing the perturbation vanishes (free stream recovered, eq. 124 with u_inf - i v_inf).
  const WingPerturbation far = wing_perturbation_velocity(s, U, alpha, -2000 * c, 0.0);
  EXPECT_LT(std::hypot(far.chordwise, far.normal), 1e-3 * U);
  // Inside the ellipse the point is flagged.
  EXPECT_TRUE(wing_perturbation_velocity(s, U, alpha, 0.5 * c, 0.0).inside_section);
}

TEST(WingInterference, SuperpositionErrorIsFirstOrderInThicknessTimesIncidence) {
  // The report's ellipse + plate (Figure 15) omits the thickness-incidence interaction (the thick section's
  // circulation is (1 + t/c) pi c U sin(alpha)): against the exact ellipse at incidence the error is
  // ~ (t/c) sin(alpha) U and doubles with t/c, to within the next order (a factor 1 +- t/c).
  const double U = 1.0, c = 1.0, alpha = 4.0 * kDegToRad;
  const double xi = -0.3 * c, eta = 0.0;
  auto error = [&](double tc) {
    const WingPerturbation p = wing_perturbation_velocity({c, tc}, U, alpha, xi, eta);
    return std::abs(cd(p.chordwise, -p.normal) - ellipse_at_incidence_perturbation(c, tc, U, alpha, cd(xi - c / 2, eta)));
  };
  const double e06 = error(0.06), e12 = error(0.12);
  EXPECT_NEAR(e12 / e06, 2.0, 2.0 * 0.12);
  EXPECT_LT(e12, 1.5 * 0.12 * std::sin(alpha) * U);
  EXPECT_NEAR(error(0.0), 0.0, kRoundoff) << "t/c = 0: the superposition is the exact plate";
  record("superposition_error_tc012_4deg_0.3c", e12 / U);
  const WingPerturbation p = wing_perturbation_velocity({c, 0.12}, U, alpha, xi, eta);
  record("upwash_superposed_tc012", p.normal / U);
  record("upwash_exact_tc012", -std::imag(ellipse_at_incidence_perturbation(c, 0.12, U, alpha, cd(xi - c / 2, eta))) / U);
}

TEST(WingInterference, BadSectionIsReported) {
  EXPECT_NE(error_of({0.0, 0.1}).find("chord must be > 0, found 0"), std::string::npos);
  EXPECT_NE(error_of({1.0, 1.0}).find("thickness ratio t/c must be in [0, 1), found 1"), std::string::npos);
  EXPECT_NE(error_of({1.0, -0.1}).find("found -0.1"), std::string::npos);
}

// ---- Blade element location (eqs. 132-133, Figure 17) ----

TEST(WingInterference, BladeElementLocationForSweptWingByHand) {
  // alpha_w = 0, 6 deg forward sweep (the D270A's), L = 0.5 m, Y_CA = 4 m. Element 2 m ahead of CA,
  // 3 m outboard, 0.5 m below. The leading edge at that span is L + (3 + 4) tan(6 deg) ahead of CA,
  // so the element is 2 - 0.5 - 7 tan(6 deg) = 0.76427 m ahead of it and 0.5 m below the chord line.
  constexpr double kExact = 1e-14;
  const WingPlacement w{0.5, 4.0, 6.0 * kDegToRad, 0.0};
  const WingChordPoint p = wing_chord_position(w, Eigen::Vector3d(2.0, 3.0, 0.5));
  EXPECT_NEAR(p.xi, -(2.0 - 0.5 - 7.0 * std::tan(6.0 * kDegToRad)), kExact);
  EXPECT_NEAR(p.xi, -0.764270, 1e-6);  // tan 6 deg = 0.105104
  EXPECT_NEAR(p.eta, -0.5, kExact);
}

TEST(WingInterference, BladeElementLocationByLeadingEdgeLine) {
  // General case by construction: chord axes by rotating aft (-E1) and up (-E3) nose-up by alpha_w about
  // E2; the leading-edge line passes L ahead of CA (along -e_xi) at span -Y_CA and moves forward tan(Lambda)
  // per unit span; project element minus leading-edge point (same Y_F) on the chord axes.
  constexpr double kGeometry = 1e-13;
  const WingPlacement w{0.8, 2.5, -9.0 * kDegToRad, 7.0 * kDegToRad};
  const Eigen::Matrix3d nose_up = Eigen::AngleAxisd(w.angle_of_attack, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d e_xi = nose_up * -Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e_eta = nose_up * -Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((e_xi - wing_chord_axis(w.angle_of_attack)).norm(), 0.0, kGeometry);
  EXPECT_NEAR((e_eta - wing_normal_axis(w.angle_of_attack)).norm(), 0.0, kGeometry);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(2.0, 3.0, 0.5), Eigen::Vector3d(1.5, -1.0, -2.0),
                                  Eigen::Vector3d(3.0, 0.2, 0.0)}) {
    const double span = q.y();
    const Eigen::Vector3d le = -(w.le_to_conversion_axis + (span + w.span_offset) * std::tan(w.sweep)) * e_xi +
                               span * Eigen::Vector3d::UnitY();
    const WingChordPoint p = wing_chord_position(w, q);
    EXPECT_NEAR(p.xi, (q - le).dot(e_xi), kGeometry);
    EXPECT_NEAR(p.eta, (q - le).dot(e_eta), kGeometry);
    EXPECT_NEAR((q - le).dot(Eigen::Vector3d::UnitY()), 0.0, kGeometry) << "same span station";
  }
  // The perturbation in fixed axes is the chord-axes perturbation rotated back.
  const WingSection s{1.0, 0.12};
  const Eigen::Vector3d q(1.5, 1.0, 0.2);
  const WingChordPoint p = wing_chord_position(w, q);
  const WingPerturbation d = wing_perturbation_velocity(s, 90.0, w.angle_of_attack, p.xi, p.eta);
  const Eigen::Vector3d fixed = wing_perturbation_fixed(s, w, 90.0, q);
  EXPECT_NEAR(fixed.dot(e_xi), d.chordwise, kGeometry * 100);
  EXPECT_NEAR(fixed.dot(e_eta), d.normal, kGeometry * 100);
  EXPECT_NEAR(fixed.y(), 0.0, kGeometry);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
