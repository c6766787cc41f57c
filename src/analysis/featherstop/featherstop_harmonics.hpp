// Harmonic analysis of feather-stop histories: amplitudes and phases at 1, N and 2N per rev over a steady window.
#pragma once

#include <string>
#include <vector>

#include "analysis/featherstop/featherstop_simulation.hpp"
#include "data/featherstop_run.hpp"  // HarmonicWindow, HarmonicAnalysis

namespace ff::featherstop {

/// Least-squares fit x = mean + sum_{n=1}^{max_order} (c_n cos n psi + s_n sin n psi) of samples x(psi).
struct HarmonicFit {
  double mean = 0;
  std::vector<double> cosine, sine;  ///< index n - 1
  [[nodiscard]] double amplitude(int n) const;  ///< hypot(c_n, s_n)
  [[nodiscard]] double phase(int n) const;      ///< phi_n [rad]: x = ... + A_n cos(n psi - phi_n)
};

/// Fits every channel of the result over the window: harmonics of the rotor azimuth psi (the `azimuth`
/// channel, blade 1) from 1 to 2N per rev, reporting 1, N and 2N.
[[nodiscard]] HarmonicAnalysis harmonic_analysis(const FeatherStopResult& result, int blade_count,
                                                 const HarmonicWindow& window);

}  // namespace ff::featherstop
