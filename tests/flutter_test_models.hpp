// Structural models for the flutter tests: the 2-DOF typical section and a uniform bending-torsion cantilever.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/flutter/flutter_model.hpp"
#include "analysis/flutter/flutter_result.hpp"
#include "core/units.hpp"

namespace fftest {

/// Typical section per unit span (Hodges & Pierce notation): mu = m / (pi rho b^2), a, e (mass centre, both
/// in semichords aft of midchord), r^2 = I_alpha / (m b^2) about the elastic axis, sigma = omega_h / omega_alpha.
struct TypicalSection {
  double mu = 20.0, a = -0.2, e = -0.1, r2 = 6.0 / 25.0, sigma = 0.4;
  double b = 1.0, rho = 1.0, omega_alpha = 1.0;
};

inline ff::analysis::FlutterModel typical_section_model(const TypicalSection& s) {
  using namespace ff::analysis;
  const double m = s.mu * ff::kPi * s.rho * s.b * s.b;
  const double sa = m * (s.e - s.a) * s.b;  // static unbalance, mass centre aft of the axis
  const double ia = m * s.r2 * s.b * s.b;
  FlutterModelData d;
  d.mass.resize(2, 2);
  d.mass << m, sa, sa, ia;
  d.stiffness = Eigen::Vector2d(m * std::pow(s.sigma * s.omega_alpha, 2), ia * s.omega_alpha * s.omega_alpha).asDiagonal();
  AeroStrip strip;
  strip.section.semichord = s.b;
  strip.section.width = 1.0;
  strip.section.elastic_axis = s.a;
  strip.motion = Eigen::Matrix2d::Identity();
  d.strips = {strip};
  d.reference_semichord = s.b;
  d.dof_labels = {"plunge", "pitch"};
  return FlutterModel(std::move(d));
}

/// Uniform cantilever wing: Euler-Bernoulli bending (Hermite cubics, w down and w'), linear torsion (nose up),
/// consistent mass with the inertial coupling S = m x_cg, root clamped. Strips at the 3 Gauss points of each
/// element (width = Gauss weight), so the strip sum is the consistent integral of strip theory.
struct UniformWing {
  double span = 6.096, chord = 1.8288;
  double elastic_axis_chord = 0.33, mass_centre_chord = 0.43;  // fractions of chord from the leading edge
  double mass_per_length = 35.71;                               // kg/m
  double inertia_per_length = 8.64;                             // kg m^2/m about the elastic axis
  double ei = 9.77e6, gj = 0.987e6;                             // N m^2
  double lift_curve_slope = 2.0 * ff::kPi;
  double sweep = 0.0;
  int elements = 10;
};

inline ff::analysis::FlutterModel uniform_wing_model(const UniformWing& w) {
  using namespace ff::analysis;
  const int ne = w.elements;
  const Eigen::Index n = 3 * ne;  // per free node: w, w', phi
  const double le = w.span / ne;
  const double b = 0.5 * w.chord;
  const double a = 2.0 * w.elastic_axis_chord - 1.0;
  const double s_unb = w.mass_per_length * (w.mass_centre_chord - w.elastic_axis_chord) * w.chord;
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd stiff = Eigen::MatrixXd::Zero(n, n);
  std::vector<AeroStrip> strips;
  const std::array<double, 3> gx{-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const std::array<double, 3> gw{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  for (int e = 0; e < ne; ++e) {
    // element dofs: w1, t1, p1, w2, t2, p2 (node 0 is the clamped root)
    std::array<Eigen::Index, 6> g{};
    for (int j = 0; j < 3; ++j) {
      g[j] = e == 0 ? -1 : 3 * (e - 1) + j;
      g[3 + j] = 3 * e + j;
    }
    Eigen::Matrix<double, 6, 6> ke = Eigen::Matrix<double, 6, 6>::Zero();
    const double c = w.ei / (le * le * le);
    const std::array<int, 4> bd{0, 1, 3, 4};
    const double kb[4][4] = {{12, 6 * le, -12, 6 * le}, {6 * le, 4 * le * le, -6 * le, 2 * le * le},
                             {-12, -6 * le, 12, -6 * le}, {6 * le, 2 * le * le, -6 * le, 4 * le * le}};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) ke(bd[i], bd[j]) = c * kb[i][j];
    ke(2, 2) = ke(5, 5) = w.gj / le;
    ke(2, 5) = ke(5, 2) = -w.gj / le;
    Eigen::Matrix<double, 6, 6> me = Eigen::Matrix<double, 6, 6>::Zero();
    for (int q = 0; q < 3; ++q) {
      const double x = 0.5 * (gx[q] + 1.0);  // 0..1 along the element
      Eigen::Matrix<double, 2, 6> nrow = Eigen::Matrix<double, 2, 6>::Zero();
      nrow(0, 0) = 1 - 3 * x * x + 2 * x * x * x;
      nrow(0, 1) = le * (x - 2 * x * x + x * x * x);
      nrow(0, 3) = 3 * x * x - 2 * x * x * x;
      nrow(0, 4) = le * (-x * x + x * x * x);
      nrow(1, 2) = 1 - x;
      nrow(1, 5) = x;
      Eigen::Matrix2d sec;
      sec << w.mass_per_length, s_unb, s_unb, w.inertia_per_length;
      const double wt = gw[q] * 0.5 * le;
      me += wt * nrow.transpose() * sec * nrow;
      AeroStrip st;
      st.section.semichord = b;
      st.section.width = wt;
      st.section.elastic_axis = a;
      st.section.lift_curve_slope = w.lift_curve_slope;
      st.section.sweep = w.sweep;
      st.motion = Eigen::MatrixXd::Zero(2, n);
      for (int j = 0; j < 6; ++j)
        if (g[j] >= 0) st.motion.col(g[j]) += nrow.col(j);
      strips.push_back(st);
    }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (g[i] >= 0 && g[j] >= 0) {
          mass(g[i], g[j]) += me(i, j);
          stiff(g[i], g[j]) += ke(i, j);
        }
  }
  FlutterModelData d;
  d.mass = mass;
  d.stiffness = stiff;
  d.strips = strips;
  d.reference_semichord = b;
  for (int e = 1; e <= ne; ++e)
    for (const char* l : {"bending", "slope", "torsion"}) d.dof_labels.push_back(l);
  return FlutterModel(std::move(d));
}

/// The largest |p_a - p_b| / |p_b| over every root and airspeed of two flutter results (infinity when their modes
/// or points do not pair up): two p-k rules that pick the same roots agree to round-off.
inline double largest_root_difference(const ff::analysis::FlutterResult& a, const ff::analysis::FlutterResult& b) {
  if (a.modes.size() != b.modes.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t m = 0; m < b.modes.size(); ++m) {
    if (a.modes[m].points.size() != b.modes[m].points.size()) return std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < b.modes[m].points.size(); ++i) {
      const auto pa = a.modes[m].points[i].eigenvalue, pb = b.modes[m].points[i].eigenvalue;
      worst = std::max(worst, std::abs(pa - pb) / std::abs(pb));
    }
  }
  return worst;
}

}  // namespace fftest
