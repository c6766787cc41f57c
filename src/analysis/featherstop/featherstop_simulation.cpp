#include "analysis/featherstop/featherstop_simulation.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_dense.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/featherstop/featherstop_excitation.hpp"
#include "core/diagnostics.hpp"

namespace ff::featherstop {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

void check_options(const RunOptions& o) {
  auto bad = [](const std::string& what, const std::string& expected, double found) {
    throw std::invalid_argument("featherstop run options: " + what + ": expected " + expected + ", found " +
                                std::to_string(found));
  };
  if (!(o.end_time > 0.0) || !std::isfinite(o.end_time)) bad("end_time", "> 0", o.end_time);
  if (!(o.sample_rate > 0.0) || !std::isfinite(o.sample_rate)) bad("sample_rate", "> 0", o.sample_rate);
  if (!(o.end_time * o.sample_rate <= kMaxSamples)) bad("end_time x sample_rate", "at most 1e8 samples", o.end_time * o.sample_rate);
  if (!(o.relative_tolerance > 0.0)) bad("relative_tolerance", "> 0", o.relative_tolerance);
  if (!(o.absolute_tolerance > 0.0)) bad("absolute_tolerance", "> 0", o.absolute_tolerance);
  if (o.max_step < 0.0) bad("max_step", ">= 0", o.max_step);
  if (o.loads_sample_rate < 0.0 || !std::isfinite(o.loads_sample_rate))
    bad("loads_sample_rate", ">= 0 (0: sample_rate)", o.loads_sample_rate);
  if (o.loads_sample_rate > 0.0) {
    const double ratio = o.sample_rate / o.loads_sample_rate;
    if (!(ratio >= 1.0 - 1e-9) || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
      bad("loads_sample_rate", "sample_rate (" + std::to_string(o.sample_rate) + ") divided by a whole number",
          o.loads_sample_rate);
  }
  if (o.loads_evaluation_rate < 0.0 || !std::isfinite(o.loads_evaluation_rate))
    bad("loads_evaluation_rate", ">= 0 (0: at every load sample)", o.loads_evaluation_rate);
  if (!(o.runaway_angle > 0.0)) bad("runaway_angle", "> 0", o.runaway_angle);
  if (o.trim.max_iterations < 1) bad("trim.max_iterations", ">= 1", o.trim.max_iterations);
  if (!(o.trim.tolerance > 0.0)) bad("trim.tolerance", "> 0", o.trim.tolerance);
}

// Static equilibrium at t = 0 of every coordinate except the azimuth (rates zero, rotor at its initial
// speed), optionally with the collective for zero rotor torque. Newton with a central-difference Jacobian.
struct TrimResult {
  VectorXd x;
  double collective_offset = 0;
};
// On a system and workspace whose parameters give the steady condition (interference off, no excitation); the
// workspace's collective offset is the windmilling unknown (left at the last residual's).
TrimResult trim_on(const FeatherStopDynamics& dyn0, DynamicsWorkspace& ws, const RunOptions& opt, bool locked0) {
  const FeatherStopModel& model = dyn0.model();
  const CoordinateLayout& L = dyn0.layout();
  std::vector<int> unknown;
  for (int i = 0; i < L.n; ++i) {
    if (i == L.psi) continue;
    if (locked0 && (i == L.a_prime || i == L.b_prime)) continue;
    // a rigid-body mode has no static equilibrium of its own: it stays at 0, its force balanced (rigid_body_balance)
    if (i < L.wing_modes && model.wing_pylon.modes[static_cast<std::size_t>(i)].rigid_body) continue;
    unknown.push_back(i);
  }
  // The induced velocity settles with the thrust: its rate times the apparent mass (8/3) rho R^3 (a force).
  if (L.inflow >= 0) unknown.push_back(L.inflow);
  const double inflow_scale = 8.0 / 3.0 * model.flight.density * std::pow(model.rotor.radius, 3);
  const bool wind = opt.trim.windmilling;
  const int nu = static_cast<int>(unknown.size()) + (wind ? 1 : 0);
  VectorXd z = VectorXd::Zero(nu);
  const VectorXd x0 = dyn0.undeflected_state();
  // One system and workspace; the collective offset is a parameter of the workspace, not a new model.
  VectorXd xd(L.state_size);
  DynamicsOutputs o;
  auto residual = [&](const VectorXd& zz) {
    ws.set_collective_offset(wind ? zz(nu - 1) : 0.0);
    VectorXd x = x0;
    for (std::size_t k = 0; k < unknown.size(); ++k) x(unknown[k]) = zz(static_cast<Eigen::Index>(k));
    (void)dyn0.rhs(0.0, x.data(), locked0, xd.data(), ws, &o);
    const MatrixXd M = dyn0.mass_matrix(0.0, x, ws);
    const VectorXd f = M * o.q_ddot;  // generalized force imbalance
    VectorXd r(nu);
    for (std::size_t k = 0; k < unknown.size(); ++k)
      r(static_cast<Eigen::Index>(k)) = unknown[k] == L.inflow ? inflow_scale * xd(L.inflow) : f(unknown[k]);
    if (wind) r(nu - 1) = L.psi >= 0 ? f(L.psi) : -o.drive_torque;
    return r;
  };
  if (nu == 0) return {x0, 0.0};
  VectorXd r = residual(z);
  const double scale = std::max(1.0, r.norm());
  for (int it = 0; it < opt.trim.max_iterations; ++it) {
    if (r.norm() <= opt.trim.tolerance * scale) break;
    MatrixXd Jm(nu, nu);
    for (int c = 0; c < nu; ++c) {
      const double h = 1e-6 * std::max(1.0, std::abs(z(c)));
      VectorXd zp = z, zm = z;
      zp(c) += h;
      zm(c) -= h;
      Jm.col(c) = (residual(zp) - residual(zm)) / (2.0 * h);
    }
    const VectorXd dz = Jm.fullPivLu().solve(-r);
    double step = 1.0;
    VectorXd zn = z + dz, rn = residual(zn);
    while (rn.norm() > r.norm() && step > 1e-3) {  // simple backtracking
      step *= 0.5;
      zn = z + step * dz;
      rn = residual(zn);
    }
    z = zn;
    r = rn;
  }
  if (!(r.norm() <= opt.trim.tolerance * scale * 10.0) || !r.allFinite())
    throw SolverError("featherstop trim: no static equilibrium found (residual " + std::to_string(r.norm()) +
                      " after " + std::to_string(opt.trim.max_iterations) + " Newton iterations)");
  TrimResult t;
  t.x = x0;
  for (std::size_t k = 0; k < unknown.size(); ++k) t.x(unknown[k]) = z(static_cast<Eigen::Index>(k));
  t.collective_offset = wind ? z(nu - 1) : 0.0;
  return t;
}

// ------------------------------------------------------------------------------------- SUNDIALS glue

struct Context {
  const FeatherStopDynamics* dyn = nullptr;
  DynamicsWorkspace* ws = nullptr;
  bool locked = false;
  bool lock_armed = false;
  double lock_time = -1, lock_speed = -1;
  bool rhs_failed = false;
  std::string rhs_message;
  std::string solver_message;
};

int rhs_fn(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<Context*>(user);
  const auto n = static_cast<Eigen::Index>(N_VGetLength(y));
  double* xd = N_VGetArrayPointer(ydot);
  const bool ok = c->dyn->rhs(t, N_VGetArrayPointer(y), c->locked, xd, *c->ws);
  if (!ok) {
    c->rhs_failed = true;
    const auto& names = c->dyn->layout().names;
    std::string which = "a derivative";
    for (Eigen::Index i = 0; i < n; ++i)
      if (!std::isfinite(xd[i])) {
        const auto nn = static_cast<Eigen::Index>(names.size());
        which = i < nn ? names[static_cast<std::size_t>(i)] + " rate" : i < 2 * nn ? names[static_cast<std::size_t>(i - nn)] + " acceleration" : "an extra state rate";
        break;
      }
    c->rhs_message = which + " is not finite at t = " + std::to_string(t) + " s";
    return 1;  // recoverable: the integrator may retry with a smaller step
  }
  return 0;
}

// The exact Jacobian of the equations (forward-mode duals) for CVODE's Newton iteration.
int jac_fn(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  auto* c = static_cast<Context*>(user);
  return c->dyn->jacobian(t, N_VGetArrayPointer(y), c->locked, SM_DATA_D(J), *c->ws) ? 0 : 1;
}

int root_fn(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  auto* c = static_cast<Context*>(user);
  const auto n = static_cast<Eigen::Index>(N_VGetLength(y));
  const Eigen::Map<const VectorXd> x(N_VGetArrayPointer(y), n);
  const auto motion = c->dyn->rotor_motion(t, x);
  g[0] = c->lock_time >= 0 ? t - c->lock_time : 1.0;
  g[1] = c->lock_speed >= 0 ? motion.omega - c->lock_speed : 1.0;
  return 0;
}

void err_handler(int, const char* module, const char* function, char* msg, void* user) {
  auto* c = static_cast<Context*>(user);
  c->solver_message = std::string(module) + "/" + function + ": " + msg;
}

// Steps between CVODE's scheduled Jacobian evaluations (its default is 51). The Newton matrix
// I - gamma J is still refactored with the current gamma (every 20 steps or on a gamma change); J itself
// is refreshed at a restart (start, a collective corner) and when Newton fails to converge on a stale J
// (CVODE's own test), so a long reuse can cost iterations, not accuracy (a step is accepted only once
// Newton has converged and the error test passed). On the semispan feather-stop examples (feather, locked,
// unfeather) and the D270A 1-s case this takes 29, 27, 235, 22 Jacobians down to 3, 3, 15, 3 with no
// convergence failure and at most 2 % more right-hand sides; the histories move by less than their own
// error against an rtol-1e-9 run (docs/VALIDATION.md, Benchmarks).
constexpr long kJacobianReuseSteps = 1000;

// The Newton matrix's solve for CVODE's BDF (a custom SUNLinearSolver over the dense matrix CVODE forms). The
// state is (q, q_dot, extras) and the rows of q_dot = q_dot are exact in the Jacobian, so the rows of
// A = I - gamma J for q are e_i' - gamma e_{n+i}' (or e_i' alone where q_dot is held at zero: a locked gimbal).
// With x = (x1, x2), x1 the coordinates: x1 = b1 - D x2 (D the -gamma or 0 of each row), and the Schur
// complement S = A22 - A21 D on the rates and extras gives S x2 = b2 - A21 b1: an LU of n + e instead of
// 2n + e unknowns (the same partial-pivoting routines CVODE's dense solver uses). A matrix without that
// structure (difference-quotient Jacobians) is factored whole.
struct NewtonSolve {
  sunindextype size = 0, n = 0;  // state size, coordinates
  bool reduced = false;
  std::vector<double> d;        // D's diagonal (coordinate i's entry in column n + i)
  std::vector<double> s;        // S (reduced) or A (whole), column-major in its first m x m entries
  std::vector<double*> cols;    // column pointers of s for the SUNDlsMat routines
  // (every buffer sized once for the whole matrix: no allocation in setup or solve)
  std::vector<sunindextype> pivots;
  std::vector<double> b2;       // work: the reduced right-hand side
  sunindextype last_flag = 0;

  int setup(SUNMatrix A) {
    const double* a = SM_DATA_D(A);
    const sunindextype N = size;
    const auto at = [&](sunindextype i, sunindextype j) { return a[j * N + i]; };
    reduced = n > 0 && 2 * n <= N;
    for (sunindextype i = 0; reduced && i < n; ++i) {
      for (sunindextype j = 0; j < N && reduced; ++j) {
        const double v = at(i, j);
        if (j == i) reduced = v == 1.0;
        else if (j != n + i) reduced = v == 0.0;
      }
      d[static_cast<std::size_t>(i)] = at(i, n + i);
    }
    const sunindextype m = reduced ? N - n : N;
    for (sunindextype j = 0; j < m; ++j) cols[static_cast<std::size_t>(j)] = s.data() + j * m;
    if (reduced) {
      for (sunindextype j = 0; j < m; ++j)
        for (sunindextype r = 0; r < m; ++r) {
          double v = at(n + r, n + j);
          if (j < n) v -= at(n + r, j) * d[static_cast<std::size_t>(j)];
          s[static_cast<std::size_t>(j * m + r)] = v;
        }
    } else {
      std::copy(a, a + N * N, s.begin());
    }
    last_flag = SUNDlsMat_denseGETRF(cols.data(), m, m, pivots.data());
    return last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
  }

  int solve(SUNMatrix A, N_Vector x, N_Vector b) {
    const double* a = SM_DATA_D(A);
    const sunindextype N = size;
    double* xv = N_VGetArrayPointer(x);
    const double* bv = N_VGetArrayPointer(b);
    if (!reduced) {
      std::copy(bv, bv + N, xv);
      SUNDlsMat_denseGETRS(cols.data(), N, pivots.data(), xv);
      return SUNLS_SUCCESS;
    }
    const sunindextype m = N - n;
    // b2 - A21 b1 (A21: rows n.., columns 0..n-1 of A, unchanged since setup: CVODE re-forms A only there)
    for (sunindextype r = 0; r < m; ++r) b2[static_cast<std::size_t>(r)] = bv[n + r];
    for (sunindextype j = 0; j < n; ++j) {
      const double bj = bv[j];
      if (bj == 0.0) continue;
      const double* col = a + j * N + n;
      for (sunindextype r = 0; r < m; ++r) b2[static_cast<std::size_t>(r)] -= col[r] * bj;
    }
    SUNDlsMat_denseGETRS(cols.data(), m, pivots.data(), b2.data());
    for (sunindextype r = 0; r < m; ++r) xv[n + r] = b2[static_cast<std::size_t>(r)];
    for (sunindextype i = 0; i < n; ++i) xv[i] = bv[i] - d[static_cast<std::size_t>(i)] * b2[static_cast<std::size_t>(i)];
    return SUNLS_SUCCESS;
  }
};

// The SUNLinearSolver over a NewtonSolve (content): a direct solver, so CVODE treats it as its dense one
// (the matrix I - gamma J formed by CVODE, the solution scaled on a gamma change).
SUNLinearSolver_Type newton_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID newton_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int newton_setup(SUNLinearSolver S, SUNMatrix A) { return static_cast<NewtonSolve*>(S->content)->setup(A); }
int newton_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype) {
  return static_cast<NewtonSolve*>(S->content)->solve(A, x, b);
}
sunindextype newton_last_flag(SUNLinearSolver S) { return static_cast<NewtonSolve*>(S->content)->last_flag; }
int newton_free(SUNLinearSolver S) {
  if (S == nullptr) return SUNLS_SUCCESS;
  delete static_cast<NewtonSolve*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}
SUNLinearSolver newton_solver(sunindextype size, sunindextype coordinates, SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (S == nullptr) throw SolverError("featherstop: SUNLinSolNewEmpty failed");
  auto* c = new NewtonSolve;
  c->size = size;
  c->n = coordinates;
  c->d.assign(static_cast<std::size_t>(coordinates), 0.0);
  c->pivots.assign(static_cast<std::size_t>(size), 0);
  c->b2.assign(static_cast<std::size_t>(size), 0.0);
  c->s.assign(static_cast<std::size_t>(size * size), 0.0);
  c->cols.assign(static_cast<std::size_t>(size), nullptr);
  S->content = c;
  S->ops->gettype = newton_type;
  S->ops->getid = newton_id;
  S->ops->setup = newton_setup;
  S->ops->solve = newton_solve;
  S->ops->lastflag = newton_last_flag;
  S->ops->free = newton_free;
  return S;
}

class Integrator_ {
 public:
  Integrator_(const RunOptions& o, Context& c, const VectorXd& x0, double max_step) : opt_(o), ctx_data_(c) {
    if (SUNContext_Create(nullptr, &sun_) != 0) throw SolverError("featherstop: SUNContext_Create failed");
    const auto n = static_cast<sunindextype>(x0.size());
    y_ = N_VNew_Serial(n, sun_);
    Eigen::Map<VectorXd>(N_VGetArrayPointer(y_), x0.size()) = x0;
    if (o.integrator == Integrator::arkode_erk) {
      mem_ = ERKStepCreate(rhs_fn, 0.0, y_, sun_);
      check(ERKStepSStolerances(mem_, o.relative_tolerance, o.absolute_tolerance), "ERKStepSStolerances");
      check(ERKStepSetUserData(mem_, &c), "ERKStepSetUserData");
      check(ERKStepSetErrHandlerFn(mem_, err_handler, &c), "ERKStepSetErrHandlerFn");
      check(ERKStepSetMaxNumSteps(mem_, 2000000), "ERKStepSetMaxNumSteps");
      if (max_step > 0) check(ERKStepSetMaxStep(mem_, max_step), "ERKStepSetMaxStep");
    } else {
      const bool bdf = o.integrator == Integrator::cvode_bdf;
      mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, sun_);
      check(CVodeInit(mem_, rhs_fn, 0.0, y_), "CVodeInit");
      check(CVodeSStolerances(mem_, o.relative_tolerance, o.absolute_tolerance), "CVodeSStolerances");
      check(CVodeSetUserData(mem_, &c), "CVodeSetUserData");
      check(CVodeSetErrHandlerFn(mem_, err_handler, &c), "CVodeSetErrHandlerFn");
      check(CVodeSetMaxNumSteps(mem_, 2000000), "CVodeSetMaxNumSteps");
      if (max_step > 0) check(CVodeSetMaxStep(mem_, max_step), "CVodeSetMaxStep");
      // Newton on I - gamma J (the exact Jacobian, NewtonSolve) for BDF and for Adams when asked; Adams with the
      // fixed-point iteration otherwise.
      if (bdf || o.integrator == Integrator::cvode_adams_newton) {
        A_ = SUNDenseMatrix(n, n, sun_);
        ls_ = newton_solver(n, c.dyn->layout().n, sun_);
        check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
        if (o.exact_jacobian) check(CVodeSetJacFn(mem_, jac_fn), "CVodeSetJacFn");  // else difference quotients
        check(CVodeSetJacEvalFrequency(mem_, kJacobianReuseSteps), "CVodeSetJacEvalFrequency");
      } else {
        nls_ = SUNNonlinSol_FixedPoint(y_, 0, sun_);
        check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
      }
    }
  }
  ~Integrator_() {
    if (mem_) {
      if (opt_.integrator == Integrator::arkode_erk) ERKStepFree(&mem_);
      else CVodeFree(&mem_);
    }
    if (ls_) SUNLinSolFree(ls_);
    if (A_) SUNMatDestroy(A_);
    if (nls_) SUNNonlinSolFree(nls_);
    if (y_) N_VDestroy(y_);
    if (sun_) SUNContext_Free(&sun_);
  }
  Integrator_(const Integrator_&) = delete;
  Integrator_& operator=(const Integrator_&) = delete;

  void roots(bool on) {
    if (opt_.integrator == Integrator::arkode_erk) check(ERKStepRootInit(mem_, on ? 2 : 0, on ? root_fn : nullptr), "ERKStepRootInit");
    else check(CVodeRootInit(mem_, on ? 2 : 0, on ? root_fn : nullptr), "CVodeRootInit");
  }
  /// Advances to tout; returns the flag (0 reached, 2 root found, < 0 failure).
  int advance(double tout, double& t) {
    sunrealtype tr = 0;
    const int flag = opt_.integrator == Integrator::arkode_erk ? ERKStepEvolve(mem_, tout, y_, &tr, ARK_NORMAL)
                                                                : CVode(mem_, tout, y_, &tr, CV_NORMAL);
    t = tr;
    return flag;
  }
  [[nodiscard]] double current_time() const {
    sunrealtype t = 0;
    if (opt_.integrator == Integrator::arkode_erk) ERKStepGetCurrentTime(mem_, &t);
    else CVodeGetCurrentTime(mem_, &t);
    return t;
  }
  /// The interpolated state at t inside the last step.
  [[nodiscard]] VectorXd state_at(double t) {
    N_Vector v = N_VClone(y_);
    if (opt_.integrator == Integrator::arkode_erk) ERKStepGetDky(mem_, t, 0, v);
    else CVodeGetDky(mem_, t, 0, v);
    VectorXd r = Eigen::Map<const VectorXd>(N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v)));
    N_VDestroy(v);
    return r;
  }
  void stop_time(double t) {
    if (opt_.integrator == Integrator::arkode_erk) check(ERKStepSetStopTime(mem_, t), "ERKStepSetStopTime");
    else check(CVodeSetStopTime(mem_, t), "CVodeSetStopTime");
  }
  void reinit(double t, const VectorXd& x) {
    Eigen::Map<VectorXd>(N_VGetArrayPointer(y_), x.size()) = x;
    if (opt_.integrator == Integrator::arkode_erk) check(ERKStepReInit(mem_, rhs_fn, t, y_), "ERKStepReInit");
    else check(CVodeReInit(mem_, t, y_), "CVodeReInit");
  }
  [[nodiscard]] VectorXd state() const {
    return Eigen::Map<const VectorXd>(N_VGetArrayPointer(y_), static_cast<Eigen::Index>(N_VGetLength(y_)));
  }
  [[nodiscard]] std::string flag_name(int flag) const {
    char* s = opt_.integrator == Integrator::arkode_erk ? ERKStepGetReturnFlagName(flag) : CVodeGetReturnFlagName(flag);
    std::string r = s ? s : "unknown flag";
    std::free(s);
    return r;
  }
  void statistics(IntegratorStatistics& s) const {
    long v = 0;
    sunrealtype h = 0;
    if (opt_.integrator == Integrator::arkode_erk) {
      long fe = 0;
      ERKStepGetNumSteps(mem_, &v);
      s.steps += v;
      ERKStepGetNumRhsEvals(mem_, &fe);
      s.rhs_evaluations += fe;
      ERKStepGetNumErrTestFails(mem_, &v);
      s.error_test_failures += v;
      ERKStepGetLastStep(mem_, &h);
    } else {
      CVodeGetNumSteps(mem_, &v);
      s.steps += v;
      CVodeGetNumRhsEvals(mem_, &v);
      s.rhs_evaluations += v;
      CVodeGetNumErrTestFails(mem_, &v);
      s.error_test_failures += v;
      CVodeGetNumNonlinSolvConvFails(mem_, &v);
      s.nonlinear_failures += v;
      if (ls_) {
        CVodeGetNumJacEvals(mem_, &v);
        s.jacobian_evaluations += v;
      }
      CVodeGetLastStep(mem_, &h);
    }
    s.last_step = h;
  }

 private:
  void check(int flag, const char* what) const {
    if (flag < 0) throw SolverError(std::string("featherstop: ") + what + " failed (flag " + std::to_string(flag) + ")");
  }
  const RunOptions& opt_;
  Context& ctx_data_;
  SUNContext sun_ = nullptr;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
};

// ------------------------------------------------------------------------------------------ channels

constexpr Dim kEnergy = dim::moment;            // F L
constexpr Dim kPower{1, 1, -1};                 // F L / T

class Recorder {
 public:
  Recorder(const FeatherStopDynamics& dyn, FeatherStopResult& r) : dyn_(dyn), r_(r) {
    const auto& L = dyn.layout();
    const auto& m = dyn.model();
    auto is_angle = [&](int i) { return i == L.psi || i == L.a_prime || i == L.b_prime; };
    // The wing-pylon modal coordinates q1..qn in their dimension (WingPylon::coordinate_dimension: a length
    // but for the pylon-only shortcut); the blade modal coordinates are dimensionless (their shapes are
    // lengths); psi and the gimbal are angles.
    const Dim qd = m.wing_pylon.coordinate_dimension;
    auto dim_of = [&](int i) { return i < L.wing_modes ? qd : dim::none; };
    for (int i = 0; i < L.n; ++i) add(L.names[static_cast<std::size_t>(i)], dim_of(i), is_angle(i));
    for (int i = 0; i < L.n; ++i)
      add(L.names[static_cast<std::size_t>(i)] + "_rate", dim_of(i) / dim::time, is_angle(i));
    if (L.inflow >= 0) add("induced_velocity", dim::velocity, false);
    add("rotor_speed", dim::frequency, false);
    add("azimuth", dim::none, true);
    add("collective", dim::none, true);
    for (int k = 0; k < m.rotor.blade_count; ++k) add("blade" + std::to_string(k + 1) + "_flap", dim::none, true);
    if (L.a_prime >= 0) {
      add("tpp_longitudinal", dim::none, true);
      add("tpp_lateral", dim::none, true);
    }
    for (const char* c : {"X", "Y", "Z"}) add(std::string("hub_force_") + c, dim::force, false, true);
    for (const char* c : {"X", "Y", "Z"}) add(std::string("hub_moment_") + c, dim::moment, false, true);
    for (const char* c : {"X", "Y", "Z"}) add(std::string("ca_displacement_") + c, dim::length, false);
    add("ca_pitch", dim::none, true);
    add("ca_yaw", dim::none, true);
    for (const auto& p : m.wing_pylon.response_points) {
      for (const char* c : {"x", "y", "z"}) add(p.name + "_" + c, dim::length, false);
      for (const char* c : {"x", "y", "z"}) add(p.name + "_acc_" + c, dim::acceleration, false, true);
    }
    for (const auto& ml : m.wing_pylon.modal_loads) add(ml.name, ml.dimension, false);
    add("blade1_root_flap_moment", dim::moment, false, true);
    add("blade1_root_lag_moment", dim::moment, false, true);
    add("blade1_root_torsion", dim::moment, false, true);
    add("blade1_root_radial_force", dim::force, false, true);
    if (m.rotor.load_station_radius >= 0.0)
      for (int k = 1; k <= m.rotor.blade_count; ++k)
        for (const char* c : {"flap", "lag"}) add("blade" + std::to_string(k) + "_station_" + c + "_moment", dim::moment, false, true);
    add("rotor_thrust", dim::force, false, true);
    add("rotor_torque", dim::moment, false, true);
    add("rotor_power", kPower, false, true);
    add("drive_torque", dim::moment, false, true);
    add("kinetic_energy", kEnergy, false, true);
    add("potential_energy", kEnergy, false, true);
    add("total_energy", kEnergy, false, true);
    add("nonconservative_work", kEnergy, false);
    add_tip_channels();
  }

  /// Room for `samples` state samples and `load_samples` load samples (capped: a long run grows as before).
  void reserve(long samples, long load_samples) {
    constexpr long kMost = 200000;
    const auto n = static_cast<std::size_t>(std::min(samples, kMost)), nl = static_cast<std::size_t>(std::min(load_samples, kMost));
    r_.time.reserve(n);
    if (load_samples < samples) r_.load_time.reserve(nl);
    for (Channel& ch : r_.channels) ch.values.reserve(ch.load ? nl : n);
    load_evaluated_.reserve(nl);
    load_segment_.reserve(nl);
    load_t_.reserve(nl);
  }

  /// Appends one sample of the states (from the integrator's dense output; no evaluation of the
  /// equations) and, with `loads`, of the load channels: with `evaluated`, from one evaluation with
  /// outputs, else placeholders that interpolate_loads() fills (segment: the smooth piece of the run the
  /// sample is on, between collective corners, excitation events and a gimbal lock); returns false if an
  /// output is not finite.
  bool record(double t, const VectorXd& x, bool locked, DynamicsOutputs& o, DynamicsWorkspace& ws, bool loads,
              bool own_load_time, bool evaluated = true, int segment = 0) {
    const auto& L = dyn_.layout();
    const auto& m = dyn_.model();
    xd_.resize(L.state_size);
    bool ok = true;
    if (loads && evaluated) ok = dyn_.rhs(t, x.data(), locked, xd_.data(), ws, &o);
    else dyn_.state_outputs(t, x.data(), o, ws);
    if (loads) {
      load_evaluated_.push_back(evaluated ? 1 : 0);
      load_segment_.push_back(segment);
      load_t_.push_back(t);
      if (!evaluated) ++placeholders_;
    }
    r_.time.push_back(t);
    if (loads && own_load_time) r_.load_time.push_back(t);
    std::size_t c = 0;
    auto put = [&](double v) {
      Channel& ch = r_.channels[c++];
      if (loads || !ch.load) ch.values.push_back(v);
    };
    for (int i = 0; i < 2 * L.n; ++i) put(x(i));
    if (L.inflow >= 0) put(x(L.inflow));
    put(o.rotor_speed);
    put(o.azimuth);
    put(o.collective);
    for (double b : o.blade_flap) put(b);
    if (L.a_prime >= 0) {
      put(o.tpp_longitudinal);
      put(o.tpp_lateral);
    }
    for (int a = 0; a < 3; ++a) put(o.hub_force(a));
    for (int a = 0; a < 3; ++a) put(o.hub_moment(a));
    const auto& wp = m.wing_pylon;
    double ca[5] = {0, 0, 0, 0, 0};
    for (int i = 0; i < L.wing_modes; ++i) {
      const auto& d = wp.modes[static_cast<std::size_t>(i)].ca;
      ca[0] += d.phi_x * x(i);
      ca[1] += d.phi_y * x(i);
      ca[2] += d.phi_z * x(i);
      ca[3] += d.phi_theta * x(i);
      ca[4] += d.phi_psi * x(i);
    }
    for (double v : ca) put(v);
    for (const auto& p : wp.response_points) {
      double d[3] = {0, 0, 0}, a[3] = {0, 0, 0};
      for (int i = 0; i < L.wing_modes; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        d[0] += p.phi_x[ii] * x(i);
        d[1] += p.phi_y[ii] * x(i);
        d[2] += p.phi_z[ii] * x(i);
        if (!loads || !evaluated) continue;
        a[0] += p.phi_x[ii] * o.q_ddot(i);
        a[1] += p.phi_y[ii] * o.q_ddot(i);
        a[2] += p.phi_z[ii] * o.q_ddot(i);
      }
      for (double v : d) put(v);
      for (double v : a) put(v);
    }
    for (const auto& ml : wp.modal_loads) {
      double v = 0.0;
      for (int i = 0; i < L.wing_modes; ++i) v += ml.coefficient[static_cast<std::size_t>(i)] * x(i);
      put(v);
    }
    for (int a = 0; a < 4; ++a) put(o.blade1_root(a));  // loads (skipped by put without them)
    if (m.rotor.load_station_radius >= 0.0)
      for (std::size_t k = 0; k < static_cast<std::size_t>(m.rotor.blade_count); ++k) {
        put(k < o.station_flap.size() ? o.station_flap[k] : 0.0);  // loads: written only with them
        put(k < o.station_lag.size() ? o.station_lag[k] : 0.0);
      }
    put(o.thrust);
    put(o.torque);
    put(o.power);
    put(o.drive_torque);
    put(o.kinetic_energy);
    put(o.potential_energy);
    put(o.kinetic_energy + o.potential_energy);
    put(x(L.work));
    put_tips(x, put);
    return ok;
  }

  /// The last load sample's channels evaluated if they are placeholders (a run's end, the sample before a
  /// gimbal lock): t, x, locked are that sample's; one evaluation into a scratch table, its loads copied.
  bool evaluate_last(double t, const VectorXd& x, bool locked, DynamicsOutputs& o, DynamicsWorkspace& ws) {
    if (load_evaluated_.empty() || load_evaluated_.back() != 0) return true;
    if (load_t_.back() != t) throw std::logic_error("featherstop: evaluate_last off the last load sample");
    FeatherStopResult scratch;
    Recorder one(dyn_, scratch);
    const bool ok = one.record(t, x, locked, o, ws, true, false);
    for (std::size_t c = 0; c < r_.channels.size(); ++c)
      if (r_.channels[c].load) r_.channels[c].values.back() = scratch.channels[c].values.back();
    load_evaluated_.back() = 1;
    --placeholders_;
    return ok;
  }

  /// Fills each placeholder load sample with the cubic (Lagrange) through the four nearest evaluated load
  /// samples of its segment, two on each side where they are there (else three and one); the evaluation
  /// rate keeps this error below the integrator's own (docs/VALIDATION.md, Benchmarks).
  void interpolate_loads() {
    if (placeholders_ == 0) return;
    const std::size_t n = load_evaluated_.size();
    std::vector<std::size_t> ev;  // the evaluated load samples, ascending
    for (std::size_t i = 0; i < n; ++i)
      if (load_evaluated_[i] != 0) ev.push_back(i);
    std::vector<Channel*> loads;
    for (Channel& ch : r_.channels)
      if (ch.load) loads.push_back(&ch);
    for (std::size_t i = 0; i < n; ++i) {
      if (load_evaluated_[i] != 0) continue;
      const int seg = load_segment_[i];
      // ev[p] is the first evaluation after i; take up to two on each side within the segment, then fill to four.
      const auto p = static_cast<std::size_t>(std::upper_bound(ev.begin(), ev.end(), i) - ev.begin());
      std::size_t lo = p, hi = p;  // the stencil ev[lo .. hi)
      auto in_seg = [&](std::size_t q) { return load_segment_[ev[q]] == seg; };
      while (lo > 0 && p - lo < 2 && in_seg(lo - 1)) --lo;
      while (hi < ev.size() && hi - p < 2 && in_seg(hi)) ++hi;
      while (hi - lo < 4 && lo > 0 && in_seg(lo - 1)) --lo;
      while (hi - lo < 4 && hi < ev.size() && in_seg(hi)) ++hi;
      if (lo == p || hi == p)
        throw std::logic_error("featherstop: a load sample without an evaluation on each side in its segment");
      double w[4] = {0, 0, 0, 0};
      const std::size_t np = hi - lo;
      for (std::size_t a = 0; a < np; ++a) {
        double l = 1.0;
        const double ta = load_t_[ev[lo + a]];
        for (std::size_t b = 0; b < np; ++b)
          if (b != a) l *= (load_t_[i] - load_t_[ev[lo + b]]) / (ta - load_t_[ev[lo + b]]);
        w[a] = l;
      }
      for (Channel* ch : loads) {
        double v = 0.0;
        for (std::size_t a = 0; a < np; ++a) v += w[a] * ch->values[ev[lo + a]];
        ch->values[i] = v;
      }
    }
    placeholders_ = 0;
  }

 private:
  void add(const std::string& name, Dim d, bool angle, bool load = false) {
    Channel ch;
    ch.name = name;
    ch.dimension = d;
    ch.angle = angle;
    ch.load = load;
    r_.channels.push_back(std::move(ch));
  }
  // Blade tip deflections in the hub frame (docs/THEORY.md, Blade tip deflections): per blade, out of the
  // plane of rotation (+ thrust side, e3) R (sin beta_k - sin a_0) + eta_tip cos a_0, and in the plane
  // (+ lead, e6) -xi_tip; beta_k = a_0 + a' cos psi_k + b' sin psi_k on a gimbal, eta_tip = sum phi_eta(R) zeta_kj.
  void add_tip_channels() {
    const auto& m = dyn_.model();
    const auto& bm = m.rotor.blade_modes;
    const auto& st = m.rotor.stations;
    const std::size_t n = st.size();
    auto at_tip = [&](const std::vector<double>& given, std::size_t j, const std::vector<double>& shape) {
      if (given.size() == bm.modes.size()) return given[j];  // else stale or absent
      if (n < 2) return shape.back();
      return shape[n - 1] + (shape[n - 1] - shape[n - 2]) * (m.rotor.radius - st[n - 1].radius) /
                                (st[n - 1].radius - st[n - 2].radius);
    };
    for (std::size_t j = 0; j < bm.modes.size(); ++j) {
      tip_flap_.push_back(at_tip(bm.tip_flap, j, bm.modes[j].flap));
      tip_lag_.push_back(at_tip(bm.tip_lag, j, bm.modes[j].lag));
    }
    for (int k = 0; k < m.rotor.blade_count; ++k) {
      add("blade" + std::to_string(k + 1) + "_tip_out_of_plane", dim::length, false);
      add("blade" + std::to_string(k + 1) + "_tip_in_plane", dim::length, false);
    }
  }
  template <class Put>
  void put_tips(const VectorXd& x, Put& put) {
    const auto& L = dyn_.layout();
    const auto& m = dyn_.model();
    const int nb = m.rotor.blade_count;
    const double a0 = m.rotor.precone, R = m.rotor.radius;
    const Eigen::Map<const VectorXd> q(x.data(), L.n);
    for (int k = 0; k < nb; ++k) {
      double beta = a0;
      if (L.a_prime >= 0) {
        const double pk = 2.0 * kPi * k / nb;  // the multiblade azimuth offset of blade k (eqs. 41-43)
        beta += std::cos(pk) * x(L.a_prime) + std::sin(pk) * x(L.b_prime);
      }
      double eta = 0.0, xi = 0.0;
      if (!tip_flap_.empty()) {
        tip_zeta_.noalias() = dyn_.blade_map(static_cast<std::size_t>(k)) * q;  // the member: no allocation per sample
        for (std::size_t j = 0; j < tip_flap_.size(); ++j) {
          eta += tip_flap_[j] * tip_zeta_(static_cast<Eigen::Index>(j));
          xi += tip_lag_[j] * tip_zeta_(static_cast<Eigen::Index>(j));
        }
      }
      put(R * (std::sin(beta) - std::sin(a0)) + eta * std::cos(a0));
      put(-xi);
    }
  }
  const FeatherStopDynamics& dyn_;
  FeatherStopResult& r_;
  VectorXd xd_;
  std::vector<double> tip_flap_, tip_lag_;  // each blade mode's phi_eta, phi_xi at r = R
  VectorXd tip_zeta_;                         // a blade's mode coordinates, sized by the first sample
  // Per load sample: evaluated (1) or a placeholder (0), its segment and time.
  std::vector<char> load_evaluated_;
  std::vector<int> load_segment_;
  std::vector<double> load_t_;
  long placeholders_ = 0;
};

// RunOptions::initial_state on the start x (coordinates and their rates by name).
void apply_initial_state(const CoordinateLayout& layout, const RunOptions& options, VectorXd& x) {
  const auto& names = layout.names;
  for (const auto& [key, value] : options.initial_state) {
    bool found = false;
    for (std::size_t i = 0; i < names.size() && !found; ++i) {
      if (key == names[i]) {
        x(static_cast<Eigen::Index>(i)) = value;
        found = true;
      } else if (key == names[i] + "_rate") {
        x(static_cast<Eigen::Index>(i) + layout.n) = value;
        found = true;
      }
    }
    if (!found) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("featherstop run options: initial_state: expected a coordinate name (" + known +
                                  ") or one with _rate, found '" + key + "'");
    }
  }
}

// The start x of a run on its own system and workspace (both simulate()s and linearize): the trim's steady
// condition (interference, gust and oscillatory excitation off, eqs. 142-152; the vane's steady incidence kept) with
// the collective offset the windmilling unknown, added to the collective (schedule or constant) at every evaluation;
// then the rigid-body modes' steady force (WingPylon::steady_force): the opposite of their generalized force at that
// start (zero steady forces while it is formed), so that the start is an equilibrium of them too (the small-perturbation
// flight-dynamics assumption: weight and trim hold the aircraft); then the run's interference, gust and excitation
// back and RunOptions::initial_state. The workspace keeps the trim's collective offset and the balance.
VectorXd steady_start(const FeatherStopDynamics& dyn, DynamicsWorkspace& ws, const RunOptions& options, bool locked0) {
  const FeatherStopModel& m = dyn.model();
  const Gust gust = ws.gust();
  ws.set_interference(false);  // axisymmetric equilibrium (see docs)
  ws.set_gust(Gust{});
  ws.set_oscillation(false);
  ws.reset_steady_force();
  VectorXd x0;
  if (options.initial == InitialCondition::trimmed) {
    const TrimResult t = trim_on(dyn, ws, options, locked0);
    ws.set_collective_offset(t.collective_offset);
    x0 = t.x;
  } else {
    x0 = dyn.undeflected_state();
  }
  if (std::any_of(m.wing_pylon.modes.begin(), m.wing_pylon.modes.end(), [](const auto& md) { return md.rigid_body; })) {
    std::vector<double> sf(m.wing_pylon.modes.size(), 0.0);
    ws.set_steady_force(sf);
    VectorXd xd(dyn.layout().state_size);
    DynamicsOutputs o;
    (void)dyn.rhs(0.0, x0.data(), locked0, xd.data(), ws, &o);
    const VectorXd f = dyn.mass_matrix(0.0, x0, ws) * o.q_ddot;
    for (std::size_t i = 0; i < sf.size(); ++i)
      if (m.wing_pylon.modes[i].rigid_body) sf[i] = -f(static_cast<Eigen::Index>(i));
    ws.set_steady_force(sf);
  }
  ws.set_interference(true);
  ws.set_gust(gust);
  ws.set_oscillation(true);
  if (!options.initial_state.empty()) apply_initial_state(dyn.layout(), options, x0);
  return x0;
}

// The model's gimbal held from the start.
bool locked_from_start(const FeatherStopModel& m) {
  return m.rotor.flapping == FlappingModel::gimbal && m.rotor.gimbal.lockout.locked_from_start;
}

}  // namespace

namespace {

// The integration from x0 on a system and workspace (both simulate()s). locked_given: the gimbal held or free from
// the start as `locked` says, no lockout events (an operating system's); else the model's lockout.
FeatherStopResult integrate(const FeatherStopDynamics& dyn, DynamicsWorkspace& ws, const VectorXd& x0,
                            const RunOptions& options, bool locked_given, bool locked) {
  const CoordinateLayout& L = dyn.layout();
  FeatherStopResult result;
  result.coordinate_names = L.names;
  result.trim_collective = ws.collective(0.0);

  Context ctx;
  ctx.dyn = &dyn;
  ctx.ws = &ws;
  const auto& lock = dyn.model().rotor.gimbal.lockout;
  const bool gimbal = L.a_prime >= 0;
  ctx.locked = gimbal && (locked_given ? locked : lock.locked_from_start);
  if (gimbal && !ctx.locked && !locked_given) {
    ctx.lock_time = lock.at_time >= 0 ? lock.at_time : -1;
    ctx.lock_speed = lock.below_rotor_speed >= 0 ? lock.below_rotor_speed : -1;
  }
  VectorXd x = x0;
  // A lock already due at t = 0 (rotor speed below the trigger, or time 0) clamps at once.
  if (gimbal && !ctx.locked) {
    const auto mo = dyn.rotor_motion(0.0, x);
    if ((ctx.lock_time >= 0 && ctx.lock_time <= 0.0) || (ctx.lock_speed >= 0 && mo.omega < ctx.lock_speed)) {
      ctx.locked = true;
      result.gimbal_lock_time = 0.0;
      x(L.n + L.a_prime) = x(L.n + L.b_prime) = 0.0;
    }
  }
  Recorder rec(dyn, result);
  DynamicsOutputs outs;
  // Load channels every `load_stride`-th sample (all when loads_sample_rate is sample_rate).
  const long load_stride =
      options.loads_sample_rate > 0.0 ? std::lround(options.sample_rate / options.loads_sample_rate) : 1L;
  const bool own_load_time = load_stride > 1;
  {
    const auto samples = static_cast<long>(std::floor(options.end_time * options.sample_rate + 1e-9));
    rec.reserve(samples + 1, samples / load_stride + 1);
  }
  if (!rec.record(0.0, x, ctx.locked, outs, ws, true, own_load_time)) {
    result.summary.status = Status::not_finite;
    result.summary.message = "the initial state gives non-finite derivatives";
    return result;
  }
  // The step limit: the case's, else a tenth of the excitation's own time scale (a rotor at rest gives
  // the integrator nothing to resolve until the gust arrives; without a limit it coasts in steps longer
  // than the gust).
  const double excitation_scale = excitation_time_scale(dyn.model(), ws.gust(), ws.airspeed(), options.end_time);
  const double max_step = options.max_step > 0 ? options.max_step : excitation_scale / 10.0;
  Integrator_ integ(options, ctx, x, max_step);
  const bool roots_wanted = gimbal && !ctx.locked && (ctx.lock_time >= 0 || ctx.lock_speed >= 0);
  if (roots_wanted) integ.roots(true);

  const auto samples = static_cast<long>(std::floor(options.end_time * options.sample_rate + 1e-9));
  const long progress_every = std::max(1L, samples / 20);
  // Corners of the collective schedule inside the run (prescribed pitch-rate jumps).
  const auto& coll = dyn.model().rotor.controls.collective;
  std::vector<double> corners;
  for (double tc : coll.times())
    if (tc > 0.0 && tc <= options.end_time) corners.push_back(tc);
  // Starts, ends and jumps of the excitation (eqs. 142-152): stops where nothing jumps but the inputs'
  // smoothness (the collective rate is the same on both sides, so the corner step below is a plain restart).
  {
    const auto ev = excitation_event_times(dyn.model(), ws.gust(), ws.airspeed(), options.end_time);
    if (!ev.empty()) {
      corners.insert(corners.end(), ev.begin(), ev.end());
      std::sort(corners.begin(), corners.end());
      corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    }
  }
  std::size_t next_corner = 0;
  if (!corners.empty()) integ.stop_time(corners.front());  // never step across a corner
  // Load evaluations every `eval_stride`-th load sample (loads_evaluation_rate), the others interpolated
  // (Recorder::interpolate_loads) within a segment (the run between corners and a gimbal lock); the load
  // samples within two evaluation intervals of a corner or a lock are evaluated, so that the cubic has
  // its four points on the sample's side.
  const double loads_rate = options.sample_rate / static_cast<double>(load_stride);
  const long eval_stride = options.loads_evaluation_rate > 0.0
                               ? std::max(1L, static_cast<long>(std::floor(loads_rate / options.loads_evaluation_rate + 1e-9)))
                               : 1L;
  const double near_event = (2.0 * static_cast<double>(eval_stride) + 0.5) / loads_rate;
  int segment = 0;
  long evaluate_until = -1;  // samples up to this one evaluated (after a gimbal lock)
  auto evaluated = [&](long k) {
    if (eval_stride == 1 || (k / load_stride) % eval_stride == 0 || k >= samples || k <= evaluate_until) return true;
    const double tk = static_cast<double>(k) / options.sample_rate;
    for (double tc : corners)
      if (std::abs(tk - tc) <= near_event) return true;
    return false;
  };
  double last_t = 0.0;  // the last load sample (its loads evaluated at a lock or the end if placeholders)
  VectorXd last_x = x;
  bool last_locked = ctx.locked;
  double t = 0.0;
  bool stop = false;
  for (long k = 1; k <= samples && !stop; ++k) {
    const double tout = static_cast<double>(k) / options.sample_rate;
    for (;;) {
      // Reached (to round-off: CVODE refuses a tstop within round-off of its current time) by the integrator and
      // by the output time: a step that ends on the corner before the next sample leaves samples before the
      // corner to interpolate from that step (a long step: slow motion, or no air).
      const double corner_eps = next_corner < corners.size() ? 1e-10 * std::max(1.0, corners[next_corner]) : 0.0;
      if (next_corner < corners.size() && integ.current_time() >= corners[next_corner] - corner_eps &&
          tout >= corners[next_corner] - corner_eps) {
        // At a corner: momentum-conserving rate jump; its work (the kinetic energy change) is booked.
        const double tc = corners[next_corner++];
        ++segment;
        const double before = coll.rate(tc - 1e-9 * std::max(1.0, tc)), after = coll.rate(tc);
        VectorXd xe = integ.state_at(tc);
        const double t0 = dyn.kinetic_energy(tc, xe, before, ctx.locked, ws);
        xe = dyn.collective_corner(tc, xe, before, after, ctx.locked, ws);
        xe(L.work) += dyn.kinetic_energy(tc, xe, after, ctx.locked, ws) - t0;
        integ.statistics(result.statistics);  // the counts so far: ReInit restarts them
        integ.reinit(tc, xe);
        // ReInit keeps the old tstop (SUNDIALS 6.4 has no ClearStopTime): move it past the end.
        integ.stop_time(next_corner < corners.size() ? corners[next_corner] : 2.0 * options.end_time + 1.0);
        t = tc;
        if (tc >= tout) break;
        continue;
      }
      const int flag = integ.advance(tout, t);
      if (flag == 2) {  // gimbal lockout event: clamp where it is, rates to zero
        // The loads before the lock come from evaluations before it: the last sample's evaluated.
        (void)rec.evaluate_last(last_t, last_x, last_locked, outs, ws);
        ++segment;
        evaluate_until = k + 2 * eval_stride * load_stride;
        VectorXd xe = integ.state();
        VectorXd xd(L.state_size);
        DynamicsOutputs before, after;
        (void)dyn.rhs(t, xe.data(), false, xd.data(), ws, &before);
        xe(L.n + L.a_prime) = xe(L.n + L.b_prime) = 0.0;
        (void)dyn.rhs(t, xe.data(), true, xd.data(), ws, &after);
        xe(L.work) -= before.kinetic_energy - after.kinetic_energy;  // energy taken out by the lock
        ctx.locked = true;
        result.gimbal_lock_time = t;
        integ.statistics(result.statistics);  // the counts so far: ReInit restarts them
        integ.roots(false);
        integ.reinit(t, xe);
        // ReInit keeps the old tstop (SUNDIALS 6.4 has no ClearStopTime): move it past the end.
        integ.stop_time(next_corner < corners.size() ? corners[next_corner] : 2.0 * options.end_time + 1.0);
        continue;
      }
      if (flag < 0) {
        x = integ.state();
        if (ctx.rhs_failed) {
          result.summary.status = Status::not_finite;
          result.summary.message = ctx.rhs_message;
        } else {
          result.summary.status = Status::solver_failure;
          result.summary.message = integ.flag_name(flag) + " at t = " + std::to_string(t) + " s" +
                           (ctx.solver_message.empty() ? "" : " (" + ctx.solver_message + ")");
        }
        stop = true;
        break;
      }
      // Stopped at a corner, or reached tout on it: handle it (above) before the sample.
      if (next_corner < corners.size() && t >= corners[next_corner] - 1e-10 * std::max(1.0, corners[next_corner]))
        continue;
      break;
    }
    if (stop) break;
    ctx.rhs_failed = false;
    x = integ.state();
    const bool load_sample = k % load_stride == 0;
    const bool finite_outputs =
        rec.record(t, x, ctx.locked, outs, ws, load_sample, own_load_time, !load_sample || evaluated(k), segment);
    if (load_sample) {
      last_t = t;
      last_x = x;
      last_locked = ctx.locked;
    }
    if (auto guard = dyn.runaway(x, outs, t, options.runaway_angle); !guard.ok()) {
      result.summary.status = guard.status;
      result.summary.message = std::move(guard.message);
      break;
    }
    if (!finite_outputs) {
      result.summary.status = Status::not_finite;
      result.summary.message = "an output is not finite at t = " + std::to_string(t) + " s";
      break;
    }
    if (options.progress && k % progress_every == 0) options.progress(t, options.end_time);
    if (options.stop_requested && k < samples && options.stop_requested()) {
      result.summary.status = Status::interrupted;
      result.summary.message = fmt::format("interrupted at t = {:.6g} s (SIGINT)", t);
      break;
    }
  }
  // A run that stopped early ends on an evaluated sample too, then the placeholders are filled.
  if (!rec.evaluate_last(last_t, last_x, last_locked, outs, ws) && result.summary.status == Status::ok) {
    result.summary.status = Status::not_finite;
    result.summary.message = "an output is not finite at t = " + std::to_string(last_t) + " s";
  }
  rec.interpolate_loads();
  integ.statistics(result.statistics);
  result.summary.counters.steps = result.statistics.steps;
  result.summary.counters.evaluations = result.statistics.rhs_evaluations;
  result.summary.counters.points = static_cast<long>(result.time.size());
  result.final_coordinates.assign(x.data(), x.data() + L.n);
  result.final_rates.assign(x.data() + L.n, x.data() + 2 * L.n);
  return result;
}

}  // namespace

FeatherStopResult simulate(const FeatherStopModel& model, const RunOptions& options) {
  check_options(options);
  validate(model);
  // One system: the trim, the rigid-body balance and the run differ in the workspace's parameters only.
  const FeatherStopDynamics dyn(model);
  DynamicsWorkspace ws(dyn);
  const VectorXd x0 = steady_start(dyn, ws, options, locked_from_start(model));
  return integrate(dyn, ws, x0, options, false, false);
}

FeatherStopResult simulate(const FeatherStopDynamics& system, DynamicsWorkspace& ws, const RunOptions& options,
                           bool gimbal_locked) {
  check_options(options);
  const FeatherStopModel& m = system.model();
  auto refuse = [](const std::string& what) {
    throw std::invalid_argument("featherstop run on a system: " + what + " (an operating system: operating_model)");
  };
  if (m.rotor.controls.collective.times().size() > 1) refuse("the collective schedule must be constant");
  if (m.rotor.gimbal.lockout.at_time >= 0.0 || m.rotor.gimbal.lockout.below_rotor_speed >= 0.0)
    refuse("the gimbal lockout must be decided at the start (gimbal_locked)");
  if (cyclic_excitation_active(m) || m.excitation.vane.oscillation.amplitude != 0.0)
    refuse("no swept cyclic or vane oscillation (the gust is the workspace's)");
  const VectorXd x0 = steady_start(system, ws, options, gimbal_locked);
  return integrate(system, ws, x0, options, true, gimbal_locked);
}

Linearization linearize(const FeatherStopModel& model, const RunOptions& options, double t) {
  check_options(options);
  validate(model);
  const FeatherStopDynamics dyn(model);
  DynamicsWorkspace ws(dyn);
  const VectorXd x0 = steady_start(dyn, ws, options, locked_from_start(model));
  const CoordinateLayout& L = dyn.layout();
  const bool locked = L.a_prime >= 0 && model.rotor.gimbal.lockout.locked_from_start;
  std::vector<int> states;
  for (int i = 0; i < 2 * L.n; ++i) {
    const int c = i % L.n;
    if (locked && (c == L.a_prime || c == L.b_prime)) continue;
    states.push_back(i);
  }
  if (L.inflow >= 0) states.push_back(L.inflow);
  Linearization lin;
  for (int i : states)
    lin.state_names.push_back(i < L.n ? L.names[static_cast<std::size_t>(i)]
                              : i < 2 * L.n ? L.names[static_cast<std::size_t>(i - L.n)] + "_rate"
                                            : "induced_velocity");
  // The exact Jacobian of the first-order system (forward-mode duals), restricted to these states.
  MatrixXd J(L.state_size, L.state_size);
  (void)dyn.jacobian(t, x0.data(), locked, J.data(), ws);
  const auto m = static_cast<Eigen::Index>(states.size());
  lin.A = MatrixXd::Zero(m, m);
  for (Eigen::Index c = 0; c < m; ++c)
    for (Eigen::Index r = 0; r < m; ++r) lin.A(r, c) = J(states[static_cast<std::size_t>(r)], states[static_cast<std::size_t>(c)]);
  return lin;
}

FeatherStopResult run(const FeatherStopModel& model, const RunOptions& options) { return simulate(model, options); }

}  // namespace ff::featherstop
