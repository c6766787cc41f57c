#include "aero/wing_interference.hpp"

#include "aero/wing_interference_gradient.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/units.hpp"

namespace ff::aero {
namespace {
using cd = std::complex<double>;
constexpr cd kI{0.0, 1.0};

void check_section(const WingSection& s) {
  if (!(s.chord > 0))
    throw std::invalid_argument("wing section: chord must be > 0, found " + std::to_string(s.chord));
  if (!(s.thickness_ratio >= 0 && s.thickness_ratio < 1))
    throw std::invalid_argument("wing section: thickness ratio t/c must be in [0, 1), found " +
                                std::to_string(s.thickness_ratio));
}
}  // namespace

namespace {
double norm2(cd w) { return w.real() * w.real() + w.imag() * w.imag(); }  // |w|^2 (std::norm takes a hypot)
// a / b without the library's handling of infinite and huge operands (b is away from zero here).
cd divide(cd a, cd b) {
  const double d = norm2(b);
  return {(a.real() * b.real() + a.imag() * b.imag()) / d, (a.imag() * b.real() - a.real() * b.imag()) / d};
}
// A square root of w (the principal one but on the cut): without std::sqrt's scaling for magnitudes near
// overflow and underflow, which a wing field in metres does not reach, and several times faster.
cd square_root(cd w) {
  const double x = w.real(), y = w.imag();
  const double r = std::sqrt(x * x + y * y);
  if (r == 0.0) return {0.0, y};
  if (x >= 0.0) {
    const double s = std::sqrt(0.5 * (r + x));
    return {s, 0.5 * y / s};
  }
  const double s = std::sqrt(0.5 * (r - x));
  return {0.5 * std::abs(y) / s, std::copysign(s, y)};
}
}  // namespace

cd joukowski_inverse(cd zeta, double R2) {
  // Z = zeta/2 +- sqrt(zeta^2/4 - R2^2); the two roots multiply to R2^2, take the larger one.
  cd root = square_root(0.25 * zeta * zeta - R2 * R2);
  if (std::real(std::conj(zeta) * root) < 0) root = -root;
  return 0.5 * zeta + root;
}

double ellipse_circle_radius(const WingSection& s) { return 0.25 * s.chord * (1 + s.thickness_ratio); }
double ellipse_mapping_parameter(const WingSection& s) {
  return 0.25 * s.chord * std::sqrt(1 - s.thickness_ratio * s.thickness_ratio);
}

cd ellipse_complex_velocity(const WingSection& s, double u_inf, cd zeta) {
  check_section(s);
  const double R1 = ellipse_circle_radius(s), R2 = ellipse_mapping_parameter(s);
  const cd Z = joukowski_inverse(zeta, R2);
  return u_inf * (Z + R1) * (Z - R1) / ((Z + R2) * (Z - R2));  // eq. 114
}

double kutta_circulation(double chord, double v_inf) { return kPi * v_inf * chord; }  // eq. 122

cd flat_plate_complex_velocity(double chord, double u_inf, double v_inf, double circulation, cd zeta) {
  check_section({chord, 0.0});
  const double R = 0.25 * chord;  // eq. 117
  const cd Z = joukowski_inverse(zeta, R);
  const cd root = Z - R * R / Z;  // sqrt(zeta^2 - (c/2)^2) on the branch ~ zeta far away
  return u_inf - kI / root * (v_inf * zeta - circulation / (2 * kPi));  // eq. 121
}

cd flat_plate_complex_velocity(double chord, double u_inf, double v_inf, cd zeta) {
  // Eq. 123: sqrt((zeta - c/2) / (zeta + c/2)) = (Z - R) / (Z + R) with zeta = Z + R^2/Z.
  check_section({chord, 0.0});
  const double R = 0.25 * chord;
  const cd Z = joukowski_inverse(zeta, R);
  return u_inf - kI * v_inf * (Z - R) / (Z + R);
}

namespace {
// The perturbation (eqs. 114-115, 123-124) at zeta for the stream (u_inf, v_inf), both Joukowski roots
// (eq. 111) taken once; the same arithmetic as ellipse_ and flat_plate_complex_velocity. Returns false
// inside the ellipse or at the plate's leading edge (d untouched). Z2, Zp: the roots for R2 and R = c/4.
bool perturbation_at(const WingSection& s, double u_inf, double v_inf, cd zeta, cd& d, cd& Z2, cd& Zp) {
  const double R1 = ellipse_circle_radius(s), R2 = ellipse_mapping_parameter(s), R = 0.25 * s.chord;
  const double tiny = 1e-12 * s.chord;
  Z2 = joukowski_inverse(zeta, R2);
  Zp = joukowski_inverse(zeta, R);
  const double r_in = R1 * (1 - 1e-12);  // |Z2| < r_in, |Zp + R| < tiny, compared squared (no hypot)
  if (norm2(Z2) < r_in * r_in || norm2(Zp + R) < tiny * tiny) return false;
  const cd d_ellipse = divide(u_inf * (Z2 + R1) * (Z2 - R1), (Z2 + R2) * (Z2 - R2)) - u_inf;  // eqs. 114-115
  // Eq. 124 with the free stream's conjugate u_inf - i v_inf (the report prints u_inf + i v_inf).
  const cd d_plate = (u_inf - divide(kI * v_inf * (Zp - R), Zp + R)) - cd(u_inf, -v_inf);
  d = d_ellipse + d_plate;
  return true;
}

// Eq. 133 with the wing angle's cosine and sine given.
WingChordPoint chord_position(const WingPlacement& w, double ca, double sa, double tan_sweep,
                              const Eigen::Vector3d& zeta_F) {
  WingChordPoint p;
  p.xi = w.le_to_conversion_axis - zeta_F.x() * ca + zeta_F.z() * sa + (zeta_F.y() + w.span_offset) * tan_sweep;
  p.eta = -(zeta_F.x() * sa + zeta_F.z() * ca);
  return p;
}

// chordwise e_xi + normal e_eta in X_F Y_F Z_F (wing_chord_axis, wing_normal_axis).
Eigen::Vector3d to_fixed(double chordwise, double normal, double ca, double sa) {
  return {chordwise * -ca + normal * -sa, chordwise * 0.0 + normal * 0.0, chordwise * sa + normal * -ca};
}
}  // namespace

WingPerturbation wing_perturbation_velocity(const WingSection& s, double speed, double alpha_w, double xi,
                                            double eta) {
  check_section(s);
  const double u_inf = speed * std::cos(alpha_w), v_inf = speed * std::sin(alpha_w);  // eqs. 125-126
  WingPerturbation out;
  cd d, Z2, Zp;
  if (!perturbation_at(s, u_inf, v_inf, cd(xi - 0.5 * s.chord, eta), d, Z2, Zp)) {
    out.inside_section = true;
    return out;
  }
  out.chordwise = std::real(d);
  out.normal = -std::imag(d);
  return out;
}

Eigen::Vector3d wing_chord_axis(double alpha_w) { return {-std::cos(alpha_w), 0.0, std::sin(alpha_w)}; }
Eigen::Vector3d wing_normal_axis(double alpha_w) { return {-std::sin(alpha_w), 0.0, -std::cos(alpha_w)}; }

WingChordPoint wing_chord_position(const WingPlacement& w, const Eigen::Vector3d& zeta_F) {
  return chord_position(w, std::cos(w.angle_of_attack), std::sin(w.angle_of_attack), std::tan(w.sweep), zeta_F);  // eq. 133
}

Eigen::Vector3d wing_perturbation_fixed(const WingSection& s, const WingPlacement& w, double speed,
                                        const Eigen::Vector3d& zeta_F, bool* inside_section) {
  return wing_perturbation_and_gradient_fixed(s, w, speed, zeta_F, nullptr, inside_section);
}

WingFieldTrig wing_field_trig(const WingPlacement& w) {
  return {std::cos(w.angle_of_attack), std::sin(w.angle_of_attack), std::tan(w.sweep)};
}

Eigen::Vector3d wing_perturbation_and_gradient_fixed(const WingSection& s, const WingPlacement& w, double speed,
                                                     const Eigen::Vector3d& zeta_F, Eigen::Matrix3d* gradient,
                                                     bool* inside_section) {
  return wing_perturbation_and_gradient_fixed(s, w, wing_field_trig(w), speed, zeta_F, gradient, inside_section);
}

Eigen::Vector3d wing_perturbation_and_gradient_fixed(const WingSection& s, const WingPlacement& w,
                                                     const WingFieldTrig& trig, double speed,
                                                     const Eigen::Vector3d& zeta_F, Eigen::Matrix3d* gradient,
                                                     bool* inside_section) {
  check_section(s);
  const double ca = trig.cos_alpha, sa = trig.sin_alpha;
  const WingChordPoint p = chord_position(w, ca, sa, trig.tan_sweep, zeta_F);
  const double u_inf = speed * ca, v_inf = speed * sa;  // eqs. 125-126
  const cd zeta(p.xi - 0.5 * s.chord, p.eta);
  cd d, Z, Zp;
  const bool outside = perturbation_at(s, u_inf, v_inf, zeta, d, Z, Zp);
  if (inside_section != nullptr) *inside_section = !outside;
  if (!outside) {
    if (gradient != nullptr) gradient->setZero();
    return Eigen::Vector3d::Zero();
  }
  if (gradient != nullptr) {
    // Ellipse (eq. 114): W = u (Z^2 - R1^2) / (Z^2 - R2^2), dZ/dzeta = Z^2 / (Z^2 - R2^2) (eq. 111).
    const double R1 = ellipse_circle_radius(s), R2 = ellipse_mapping_parameter(s);
    const cd z2 = Z * Z - R2 * R2;
    const cd d_ellipse = u_inf * 2.0 * Z * (R1 * R1 - R2 * R2) / (z2 * z2) * (Z * Z / z2);
    // Plate (eq. 123): W = u - i v (Zp - R) / (Zp + R), dZp/dzeta = Zp^2 / (Zp^2 - R^2).
    const double R = 0.25 * s.chord;
    const cd d_plate = -kI * v_inf * (2.0 * R / ((Zp + R) * (Zp + R))) * (Zp * Zp / (Zp * Zp - R * R));
    const cd D = d_ellipse + d_plate;  // d (u - i v) / d zeta, analytic
    // chordwise = Re d, normal = -Im d; d/dxi = D, d/deta = i D (Cauchy-Riemann).
    const Eigen::RowVector3d dxi(-ca, trig.tan_sweep, sa), deta(-sa, 0.0, -ca);  // eq. 133
    const Eigen::RowVector3d d_chordwise = D.real() * dxi - D.imag() * deta;
    const Eigen::RowVector3d d_normal = -(D.imag() * dxi + D.real() * deta);
    *gradient = Eigen::Vector3d(-ca, 0.0, sa) * d_chordwise + Eigen::Vector3d(-sa, 0.0, -ca) * d_normal;
  }
  return to_fixed(std::real(d), -std::imag(d), ca, sa);
}

Eigen::Matrix3d wing_perturbation_gradient_fixed(const WingSection& s, const WingPlacement& w, double speed,
                                                 const Eigen::Vector3d& zeta_F) {
  Eigen::Matrix3d G;
  (void)wing_perturbation_and_gradient_fixed(s, w, speed, zeta_F, &G);
  return G;
}

}  // namespace ff::aero
