// Plain data of an airfoil table's report: the Mach numbers and step asked, the tabulation and the
// characteristics per Mach number.
#pragma once

#include <vector>

#include "core/summary.hpp"

namespace ff::analysis {

struct AirfoilReportOptions {
  std::vector<double> mach_numbers{0.0, 0.3, 0.6};
  double step_deg = 1.0;  ///< angle-of-attack step of the tabulation
};

/// One row of the tabulation.
struct AirfoilSample {
  double mach = 0.0;
  double alpha_deg = 0.0;
  double cl = 0.0, cd = 0.0, cm = 0.0;
};

/// Characteristics at one Mach number.
struct AirfoilMachSummary {
  double mach = 0.0;
  double lift_curve_slope = 0.0;  ///< dCL/dalpha [1/rad], central difference over +-2 deg
  double cl_max = 0.0;            ///< largest CL in -30..30 deg (0.25 deg steps)
  double alpha_cl_max_deg = 0.0;
  double cd_at_zero_alpha = 0.0;
};

struct AirfoilReport {
  Summary summary;
  std::vector<AirfoilSample> samples;  ///< alpha from -180 to 180 deg at each Mach number
  std::vector<AirfoilMachSummary> by_mach;
};

}  // namespace ff::analysis
