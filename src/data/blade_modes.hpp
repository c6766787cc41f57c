// Plain data of the blade normal-mode and fan analyses: what is asked (solver, operating points, mode sets) and
// the modes found with their eq. 53 effective masses.
#pragma once

#include <string>
#include <vector>

#include "core/summary.hpp"
#include "data/rotor_summary.hpp"
#include "rotor/rotor_model.hpp"
#include "structure/blade_structure.hpp"

namespace ff::analysis {

/// Which blade modal solver(s) to run.
enum class BladeSolverChoice { myklestad, finite_element, both };

/// Conditions at which blade modes are wanted (`featherfold modes blade`).
struct BladeModesRequest {
  BladeSolverChoice solver = BladeSolverChoice::myklestad;
  structure::BladeModalOptions options;
  std::vector<double> rotor_speeds{0.0};   ///< [rad/s]
  std::vector<double> collectives{0.0};    ///< [rad]
  std::vector<rotor::ModeSet> mode_sets{rotor::ModeSet::collective, rotor::ModeSet::cyclic};
};

/// A fan (Campbell) diagram sweep (`featherfold fan`).
struct FanRequest {
  std::vector<double> rotor_speeds;   ///< [rad/s]
  std::vector<double> collectives{0.0};
  int per_rev_lines = 8;
  bool uncoupled_reference = true;    ///< also the untwisted blade at zero collective
  structure::BladeModalOptions options;
  BladeSolverChoice solver = BladeSolverChoice::myklestad;  ///< one solver (`both` runs Myklestad)
};

/// Modes of one mode set at one operating point, from one solver.
struct BladeModeCase {
  structure::BladeOperatingPoint point;
  rotor::ModeSet mode_set = rotor::ModeSet::collective;
  structure::BladeModes modes;
  std::vector<double> effective_mass;  ///< m_e of each mode, eq. 53 [kg]
  bool uncoupled_reference = false;    ///< untwisted blade at zero collective
};

struct BladeModesResult {
  Summary summary;  ///< counters.points: mode cases solved (a solver failure throws SolverError)
  std::vector<BladeModeCase> cases;
  std::vector<std::string> notes;  ///< rotor data the modes do not use, and why (delta-3)
  /// At sea level (in vacuo modes: no flight condition) and the distinct rotor speeds of the cases.
  rotor::RotorSummary rotor_summary;
};

}  // namespace ff::analysis
