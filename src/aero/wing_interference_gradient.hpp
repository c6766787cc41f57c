// The gradient of the wing's perturbation velocity (eqs. 114-133) along the blade element's position,
// for exact Jacobians of equations that place blade elements in the wing's flow field.
#pragma once

#include <Eigen/Dense>

#include "aero/wing_interference.hpp"

namespace ff::aero {

/// d wing_perturbation_fixed / d zeta_F (3 x 3, X_F Y_F Z_F): the complex derivative of the analytic
/// perturbation (ellipse eq. 114 and plate eq. 123 through their Joukowski maps) composed with eq. 133.
/// Zero where wing_perturbation_fixed is zero (inside the section).
[[nodiscard]] Eigen::Matrix3d wing_perturbation_gradient_fixed(const WingSection& s, const WingPlacement& w,
                                                               double speed, const Eigen::Vector3d& zeta_F);
/// wing_perturbation_fixed and (when gradient is not null) its gradient from one evaluation of the field.
[[nodiscard]] Eigen::Vector3d wing_perturbation_and_gradient_fixed(const WingSection& s, const WingPlacement& w,
                                                                   double speed, const Eigen::Vector3d& zeta_F,
                                                                   Eigen::Matrix3d* gradient,
                                                                   bool* inside_section = nullptr);

/// The placement's trigonometry (cos and sin of alpha_w, tan of the sweep), formed once for many field points.
struct WingFieldTrig {
  double cos_alpha = 1, sin_alpha = 0, tan_sweep = 0;
};
[[nodiscard]] WingFieldTrig wing_field_trig(const WingPlacement& w);
/// The same as above with the placement's trigonometry given (bit for bit the same numbers).
[[nodiscard]] Eigen::Vector3d wing_perturbation_and_gradient_fixed(const WingSection& s, const WingPlacement& w,
                                                                   const WingFieldTrig& trig, double speed,
                                                                   const Eigen::Vector3d& zeta_F,
                                                                   Eigen::Matrix3d* gradient,
                                                                   bool* inside_section = nullptr);

}  // namespace ff::aero
