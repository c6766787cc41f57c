// Harmonic analysis of feather-stop histories: amplitudes and phases at 1, N and 2N per rev over a steady window.
#pragma once

#include <string>
#include <vector>

#include "analysis/featherstop/featherstop_simulation.hpp"

namespace ff::featherstop {

/// The window [start, end] [s]; a negative value takes the default (docs/THEORY.md, Harmonic analysis):
/// the last sample before the collective first moves (the run's end if it never does) closes the window, which
/// spans the whole revolutions of azimuth before it inside the second half of the time up to it; the closing
/// sample itself is left out (uniform samples over whole revolutions: the fit is the DFT).
struct HarmonicWindow {
  double start = -1;
  double end = -1;
};

/// Least-squares fit x = mean + sum_{n=1}^{max_order} (c_n cos n psi + s_n sin n psi) of samples x(psi).
struct HarmonicFit {
  double mean = 0;
  std::vector<double> cosine, sine;  ///< index n - 1
  [[nodiscard]] double amplitude(int n) const;  ///< hypot(c_n, s_n)
  [[nodiscard]] double phase(int n) const;      ///< phi_n [rad]: x = ... + A_n cos(n psi - phi_n)
};
/// Throws std::invalid_argument with fewer than 2 max_order + 1 samples or a singular fit.
[[nodiscard]] HarmonicFit fit_harmonics(const std::vector<double>& psi, const std::vector<double>& x, int max_order);

struct ChannelHarmonics {
  std::string name;
  Dim dimension = dim::none;
  bool angle = false;
  double mean = 0;                      ///< SI
  std::vector<double> amplitude, phase; ///< per order of HarmonicAnalysis::orders (SI, rad)
};

struct HarmonicAnalysis {
  bool done = false;
  std::string note;              ///< the window chosen, or why there is no analysis
  double start = 0, end = 0;     ///< [s]
  double revolutions = 0;        ///< azimuth covered by the window's samples (span + one step) / 2 pi
  double mean_rotor_speed = 0;   ///< [rad/s]
  std::vector<int> orders;       ///< 1, N, 2N
  std::vector<ChannelHarmonics> channels;  ///< every channel but azimuth
};

/// Fits every channel of the result over the window: harmonics of the rotor azimuth psi (the `azimuth`
/// channel, blade 1) from 1 to 2N per rev, reporting 1, N and 2N.
[[nodiscard]] HarmonicAnalysis harmonic_analysis(const FeatherStopResult& result, int blade_count,
                                                 const HarmonicWindow& window);

}  // namespace ff::featherstop
