// Time-domain feather-stop simulation (report II.A, ARAP06): the simulation and the linearisation (run options
// and results: data/featherstop_run.hpp).
#pragma once

// The equations of motion are Kane's equations on the blade mass points (kinematics of eqs. 1-24 with
// the rotation matrices of Figure 6), the wing-pylon-hub modal equations (eq. 93) and the blade modal
// equations (eq. 52); the report's moment-of-momentum form (eqs. 25-40) and its expanded Q_I (eq. 54)
// are the small-angle expansions of the same equations. See docs/THEORY.md (Feather-stop).

#include <Eigen/Dense>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "analysis/featherstop/featherstop_dynamics.hpp"  // FeatherStopDynamics, DynamicsWorkspace
#include "analysis/featherstop/featherstop_validate.hpp"  // validate, FeatherStopModel
#include "data/featherstop_run.hpp"  // RunOptions, FeatherStopResult

namespace ff::featherstop {

/// Runs the simulation. Throws std::invalid_argument for an invalid model or options (validate());
/// a blow-up is not an exception: the result says what happened and keeps every sample up to it.
[[nodiscard]] FeatherStopResult simulate(const FeatherStopModel& model, const RunOptions& options);
/// The same on a system built once and a workspace whose parameters are the run's (rotor speed, airspeed, constant
/// collective, gust, tilt: DynamicsWorkspace::set_*), so that runs differing in those build no model or system:
/// the feathering limits' gusts and maneuver angles at every rotor speed, the load-factor trim. The trimmed start
/// (options.initial) iterates on the same workspace with the interference, gust and oscillation off (as the
/// model path's steady start on its one system), then sets its collective offset and balances the rigid-body modes;
/// gimbal_locked: the gimbal held from the start (no lockout events). For a system of an operating model
/// (operating_model: constant collective, lockout decided at the start, no swept cyclic or vane oscillation);
/// std::invalid_argument otherwise. The result is the one
/// simulate() gives for the model with those values (test FeatheringLimits.OneSystemPerAnalysisAndEachRunIsTheRebuiltOnes).
/// The workspace is left with the interference on and the trim's collective offset.
[[nodiscard]] FeatherStopResult simulate(const FeatherStopDynamics& system, DynamicsWorkspace& ws, const RunOptions& options,
                                         bool gimbal_locked);
/// The feather-stop analysis entry point (the same as simulate).
[[nodiscard]] FeatherStopResult run(const FeatherStopModel& model, const RunOptions& options);

/// The equations linearised about a state (the exact Jacobian FeatherStopDynamics::jacobian of the
/// first-order form, used for the in-vacuo frequency checks and for stability studies): x_dot = A x about
/// the state of the trimmed or undeflected start at time t. States: coordinates then rates (then
/// aerodynamic states); a locked gimbal's coordinates and the work state are left out.
struct Linearization {
  std::vector<std::string> state_names;
  Eigen::MatrixXd A;
};
[[nodiscard]] Linearization linearize(const FeatherStopModel& model, const RunOptions& options, double t = 0.0);

}  // namespace ff::featherstop
