// Plain data of a feather-stop run: the run options (integrator, start, trim, sampling) and the result (time
// histories, summary, integrator statistics), and the harmonic analysis's window and result.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/summary.hpp"
#include "core/units.hpp"

namespace ff::featherstop {

enum class Integrator {
  cvode_bdf,    ///< SUNDIALS CVODE, BDF with Newton and a dense Jacobian (default: blade torsion is stiff)
  cvode_adams,  ///< SUNDIALS CVODE, Adams-Moulton with fixed-point iteration
  cvode_adams_newton,  ///< CVODE Adams-Moulton with Newton on the exact Jacobian (as BDF's; fewer steps at equal error)
  arkode_erk,   ///< SUNDIALS ARKODE ERKStep, adaptive explicit Runge-Kutta (default table)
};

enum class InitialCondition {
  undeflected,  ///< all coordinates and rates zero, rotor at its initial speed (the report's start)
  trimmed,      ///< static equilibrium of the elastic and flapping coordinates at the initial rotor speed
};

/// Trim at the start: equilibrium of every coordinate except the azimuth with the rotor turning at
/// the initial speed. With `windmilling` the collective is solved for zero rotor torque (the schedule's
/// initial value is the first guess, eq. 134 when the case asks for it) and the schedule is offset
/// by the difference; otherwise the collective is the schedule's.
struct TrimOptions {
  bool windmilling = false;
  double tolerance = 1e-8;   ///< relative residual of the equilibrium
  int max_iterations = 50;
};

/// Most samples a run keeps (end_time x sample_rate): every sample is held in memory.
constexpr double kMaxSamples = 1e8;

struct RunOptions {
  double end_time = 1.0;          ///< [s]
  double sample_rate = 1000.0;    ///< output samples per second [1/s] (states from the integrator's dense output)
  /// Samples per second of the load channels (hub loads, accelerations, root loads, thrust, torque,
  /// power, energies: each costs one evaluation of the equations) [1/s]; 0: sample_rate. sample_rate
  /// must be a whole multiple of it; below sample_rate the loads go to their own table.
  double loads_sample_rate = 0;
  /// Least evaluations per second of the load channels [1/s]; 0: every load sample evaluated. Else every
  /// n-th load sample, n the largest whole number with the loads' rate / n >= this (1: all); the samples
  /// between are the cubic through the four nearest evaluations (two each side; none across a collective
  /// corner, excitation event or gimbal lock: the samples within two evaluation intervals of one, and a
  /// run's last, are evaluated).
  double loads_evaluation_rate = 0;
  Integrator integrator = Integrator::cvode_bdf;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;  ///< on every state (SI)
  double max_step = 0;            ///< [s]; 0: the integrator's choice within the excitation's time scale
  /// CVODE BDF: the exact Jacobian of the equations (FeatherStopDynamics::jacobian); false: CVODE's
  /// difference quotients (for comparison).
  bool exact_jacobian = true;
  InitialCondition initial = InitialCondition::undeflected;
  TrimOptions trim;
  /// Runaway guard: the run stops (keeping what it computed) when any flap angle, lag or pitch
  /// deflection angle exceeds this, or any state is not finite.
  double runaway_angle = 1.5;     ///< [rad]
  /// Values set after the start state is built (undeflected or trimmed): a coordinate by its name in
  /// FeatherStopResult::coordinate_names, its rate by the name + "_rate" (e.g. "a_prime_rate"). For free
  /// decays from an initial modal velocity. An unknown name is an error.
  std::map<std::string, double> initial_state;
  /// Called now and then with (t, end_time) so a long run can show progress; may be empty.
  std::function<void(double, double)> progress;
  /// Asked after every sample; true stops the run there with status interrupted (what was computed is
  /// kept). May be empty.
  std::function<bool()> stop_requested;
};

/// One output channel: a named time history with its dimension (the CSV header gets the unit).
struct Channel {
  std::string name;   ///< e.g. "rotor_speed", "q1", "hub_force_X", "blade1_flap", "crew_station_acc_z"
  Dim dimension = dim::none;
  bool angle = false;  ///< written in degrees
  bool load = false;   ///< needs the equations' outputs: one value per FeatherStopResult::load_time
  std::vector<double> values;  ///< one per sample (of its time base)
};

struct IntegratorStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  double last_step = 0;
};

struct FeatherStopResult {
  /// ok (completed), runaway (the guard tripped; the message names the coordinate), not_finite (a state,
  /// derivative or output became NaN or infinite), solver_failure (SUNDIALS flag name in the message) or
  /// interrupted (RunOptions::stop_requested);
  /// counters: integrator steps and right-hand-side evaluations, samples as points.
  Summary summary;
  std::vector<double> time;      ///< sample times [s]
  /// Sample times of the load channels [s]; empty: the same as `time` (loads_sample_rate = sample_rate).
  std::vector<double> load_time;
  std::vector<Channel> channels; ///< every channel has time.size() values (load channels: load_time's)
  /// Names of the generalized coordinates in state order (wing modes q1.., "psi", "a_prime", "b_prime",
  /// blade modal coordinates ...).
  std::vector<std::string> coordinate_names;
  std::vector<double> final_coordinates;
  std::vector<double> final_rates;
  double trim_collective = 0;    ///< collective at t = 0 after trim [rad]
  double gimbal_lock_time = -1;  ///< when the flapping lockout clamped the gimbal [s]; < 0: never
  IntegratorStatistics statistics;
};

/// The window [start, end] [s]; a negative value takes the default (docs/THEORY.md, Harmonic analysis):
/// the last sample before the collective first moves (the run's end if it never does) closes the window, which
/// spans the whole revolutions of azimuth before it inside the second half of the time up to it; the closing
/// sample itself is left out (uniform samples over whole revolutions: the fit is the DFT).
struct HarmonicWindow {
  double start = -1;
  double end = -1;
};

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

}  // namespace ff::featherstop
