// The rotor summary as plain data (Lock number, solidity, disc loading, tip speeds) that results carry.
#pragma once

#include <vector>

namespace ff::rotor {

/// ISA sea-level density [kg/m^3] (0.0023769 slug/ft^3): the density of the design Lock number.
inline constexpr double kSeaLevelDensity = 1.225;

/// What a summary says about the rotor (SI). Definitions (docs/THEORY.md, Rotor summary quantities):
///   flap inertia    I_b = int m (r - e)^2 dr over the blade, e the flap axis (0 for gimballed, hingeless and
///                   folding hubs; the hinge radius rotor.root_radius for articulated and offset-hinge hubs);
///   Lock chord      c_L = (4 / R^4) int c r^3 dr (the chord giving the same aerodynamic flap moment; = c for a
///                   constant chord from the shaft);
///   Lock number     gamma = rho a c_L R^4 / I_b;
///   solidity        sigma = (3 N / (pi R^4)) int c r^2 dr (thrust-weighted; = N c / (pi R) for a constant chord);
///   disc loading    W / (n pi R^2), the design gross weight per disc area of n rotors (weight, not thrust);
///   tip speed       Omega R at each rotor speed of the analysis.
struct RotorSummary {
  int blade_count = 0;
  double radius = 0;             ///< R [m]
  double flap_axis_radius = 0;   ///< e [m]
  double blade_mass = 0;         ///< one blade [kg]
  double flap_inertia = 0;       ///< I_b [kg m^2]
  double lock_chord = 0;         ///< c_L [m]
  double lift_curve_slope = 0;   ///< a [1/rad]
  double density = 0;            ///< rho of `lock_number` [kg/m^3]
  double lock_number = 0;        ///< gamma at `density`
  double lock_number_sea_level = 0;  ///< gamma at kSeaLevelDensity
  double solidity = 0;           ///< thrust-weighted
  double disc_area = 0;          ///< pi R^2 of one rotor [m^2]
  double design_gross_weight = 0;  ///< [N]; 0: not given (no disc loading)
  int rotor_count = 0;
  double disc_loading = 0;       ///< [N/m^2]; 0 when no design gross weight is given
  std::vector<double> rotor_speeds;  ///< [rad/s]
  std::vector<double> tip_speeds;    ///< Omega R [m/s]
};

}  // namespace ff::rotor
