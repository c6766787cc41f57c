// Immutable proprotor model for modal analysis: hub type, blade count, blade structure, hub springs.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "rotor/rotor_type.hpp"
#include "rotor/special_provisions.hpp"
#include "structure/blade_structure.hpp"

namespace ff::rotor {

/// A proprotor as the blade modal analyses see it. SI units.
struct RotorModel {
  std::string title;
  RotorType type = RotorType::gimballed;
  int blade_count = 3;
  double precone = 0;             ///< a_0 [rad]
  double hub_restraint = 0;       ///< gimbal hub spring K_hub [N m/rad] (eq. 135-136 with K_a = K_b)
  double flap_hinge_spring = 0;   ///< [N m/rad]
  double lag_hinge_spring = 0;    ///< [N m/rad]
  /// Pitch-flap coupling delta-3 [rad] (eq. 70), a hub property read with the rotor. The blade modal
  /// analyses do not use it: their pitch root spring is the control stiffness alone, and delta-3 couples
  /// the rigid flap (gimbal or hinge) to pitch, a freedom these blade modes do not carry. The feather-stop
  /// model takes it from here.
  double delta3 = 0;
  /// Blade section lift-curve slope a [1/rad] of the Lock number (rotor summaries only).
  double lift_curve_slope = 5.7;
  /// Design gross weight shared by `rotor_count` rotors [N] for the disc loading W / (n pi R^2); 0: not given.
  double design_gross_weight = 0;
  int rotor_count = 2;
  /// Feather-stop hardware read with the rotor (the modal analyses do not use it): the blade strips'
  /// aerodynamic centre ahead of the feathering axis [m], the bundled airfoil table over the report's four
  /// thickness ranges, the gimbal's flapping stops (eqs. 139-141). None: not typed.
  std::optional<double> ac_offset;
  std::optional<std::string> airfoil;
  std::optional<FlappingStops> flapping_stops;
  /// Blade geometry and properties; blade.root.radius is r_0. The root conditions stored here are
  /// replaced per mode set by blade_for(); the pitch spring is used as given.
  structure::BladeStructure blade;

  /// The blade with Table I root conditions and the springs that act on it for one mode set.
  /// For the cyclic flap of a gimballed rotor the hub restraint is shared as 2 K_hub / N per blade
  /// (the tip-path-plane tilt beta stores K_hub beta^2 / 2 = sum over blades of k (beta cos psi_k)^2 / 2).
  [[nodiscard]] structure::BladeStructure blade_for(ModeSet set) const;
};

}  // namespace ff::rotor
