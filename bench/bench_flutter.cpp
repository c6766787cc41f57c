// Benchmark of the k-method: a seeded random 74-DOF SPD model with 40 strips, 100 reduced frequencies.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "analysis/flutter/k_method.hpp"
#include "core/eigen_solvers.hpp"

namespace {

// The size of the report's condensed wing-pylon-blade model (74 coordinates, Figure 23).
ff::analysis::FlutterModel random_model() {
  using namespace ff::analysis;
  constexpr int n = 74;
  std::mt19937 gen(1971);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd a(n, n), c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      a(i, j) = u(gen);
      c(i, j) = u(gen);
    }
  FlutterModelData d;
  d.mass = a * a.transpose() / n + Eigen::MatrixXd::Identity(n, n);
  d.stiffness = 1e4 * (c * c.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n));
  d.structural_damping = 0.02;
  d.reference_semichord = 0.5;
  for (int s = 0; s < 40; ++s) {
    AeroStrip st;
    st.section.semichord = 0.3 + 0.01 * s;
    st.section.width = 0.4;
    st.section.elastic_axis = -0.2;
    st.section.lift_curve_slope = 5.7;
    st.motion = Eigen::MatrixXd::Zero(2, n);
    for (int j = 0; j < n; ++j) st.motion(0, j) = 0.1 * u(gen), st.motion(1, j) = 0.1 * u(gen);
    d.strips.push_back(st);
  }
  return FlutterModel(std::move(d));
}

void run(benchmark::State& state, int modal_basis) {
  const auto model = random_model();
  ff::analysis::KMethodOptions o;
  o.tracking = state.range(0) ? ff::analysis::KMethodOptions::Tracking::mac
                              : ff::analysis::KMethodOptions::Tracking::eigenvalue_first;
  o.density = 1.225;
  o.modal_basis = modal_basis;
  for (int i = 0; i < 100; ++i) o.reduced_frequencies.push_back(2.0 * std::pow(0.02 / 2.0, i / 99.0));
  ff::analysis::KMethodWork work;
  for (auto _ : state) {
    auto r = ff::analysis::solve_k_method(model, o, work);
    benchmark::DoNotOptimize(r.crossings.data());
  }
  state.counters["eigen_solutions"] = work.eigen_solutions;
  state.counters["with_vectors"] = work.with_vectors;
}

void BM_KMethod74Dof(benchmark::State& state) { run(state, 0); }
void BM_KMethod74DofModal20(benchmark::State& state) { run(state, 20); }
// Arg 0: eigenvalue-first tracking (default), 1: eigenvectors and MAC at every k.
BENCHMARK(BM_KMethod74Dof)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KMethod74DofModal20)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

// Where the time of one reduced frequency goes (74 DOF): the aerodynamic matrix, the complex LU solve, and
// the complex eigen-solution with and without eigenvectors.
namespace {
void BM_Part_AeroMatrix(benchmark::State& state) {
  const auto model = random_model();
  for (auto _ : state) {
    auto a = model.aero_matrix(0.3, 1.225);
    benchmark::DoNotOptimize(a.data());
  }
}
void BM_Part_LuSolve(benchmark::State& state) {
  const auto model = random_model();
  const Eigen::MatrixXcd b = model.mass().cast<std::complex<double>>() + model.aero_matrix(0.3, 1.225);
  for (auto _ : state) {
    Eigen::MatrixXcd d = Eigen::PartialPivLU<Eigen::MatrixXcd>(b).solve(model.complex_stiffness());
    benchmark::DoNotOptimize(d.data());
  }
}
void BM_Part_EigenVectors(benchmark::State& state) {
  const auto model = random_model();
  const Eigen::MatrixXcd b = model.mass().cast<std::complex<double>>() + model.aero_matrix(0.3, 1.225);
  const Eigen::MatrixXcd d = Eigen::PartialPivLU<Eigen::MatrixXcd>(b).solve(model.complex_stiffness());
  const bool vectors = state.range(0) != 0;
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> ces;
  for (auto _ : state) {
    ces.compute(d, vectors);
    benchmark::DoNotOptimize(ces.eigenvalues().data());
  }
}
BENCHMARK(BM_Part_AeroMatrix)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Part_LuSolve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Part_EigenVectors)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
}  // namespace

namespace {
// Warm start: the eigenproblem at the next k written in the previous k's eigenvectors is nearly diagonal.
void BM_Part_EigenWarm(benchmark::State& state) {
  const auto model = random_model();
  auto dmat = [&](double k) {
    const Eigen::MatrixXcd b = model.mass().cast<std::complex<double>>() + model.aero_matrix(k, 1.225);
    return Eigen::MatrixXcd(Eigen::PartialPivLU<Eigen::MatrixXcd>(b).solve(model.complex_stiffness()));
  };
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> ces(dmat(0.3), true);
  const Eigen::MatrixXcd x = ces.eigenvectors();
  const Eigen::MatrixXcd d2 = dmat(0.3 * 0.955);
  for (auto _ : state) {
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu(x);
    const Eigen::MatrixXcd c = lu.solve(d2 * x);
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> e2(c, true);
    const Eigen::MatrixXcd v = x * e2.eigenvectors();
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(BM_Part_EigenWarm)->Unit(benchmark::kMillisecond);
}  // namespace

namespace {
void BM_Part_HessenbergQ(benchmark::State& state) {
  const auto model = random_model();
  const Eigen::MatrixXcd b = model.mass().cast<std::complex<double>>() + model.aero_matrix(0.3, 1.225);
  const Eigen::MatrixXcd d = Eigen::PartialPivLU<Eigen::MatrixXcd>(b).solve(model.complex_stiffness());
  Eigen::HessenbergDecomposition<Eigen::MatrixXcd> hd(d.rows());
  for (auto _ : state) {
    hd.compute(d);
    Eigen::MatrixXcd q = hd.matrixQ();
    Eigen::MatrixXcd h = hd.matrixH();
    Eigen::ComplexSchur<Eigen::MatrixXcd> cs(d.rows());
    if (state.range(0)) cs.computeFromHessenberg(h, q, false);
    benchmark::DoNotOptimize(cs.matrixT().data());
  }
}
BENCHMARK(BM_Part_HessenbergQ)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The floor of a sweep of full eigen-solutions: one complex n x n solve as the k-method dispatches it
// (ComplexEigenSolve, automatic: Eigen below lapack_from_size_complex(), zgeev from it), eigenvalues only
// (vectors 0) and with the right eigenvectors (1). 100 reduced frequencies cost at least 100 of these.
void BM_Floor_ComplexEigenSolve(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const bool vectors = state.range(1) != 0;
  std::mt19937 gen(3);
  std::normal_distribution<double> g;
  Eigen::MatrixXcd a(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = {g(gen), 0.1 * g(gen)};
  ff::ComplexEigenSolve es;
  for (auto _ : state) {
    if (!es.compute(a, vectors)) state.SkipWithError("eigen-solution did not converge");
    benchmark::DoNotOptimize(es.eigenvalues().data());
  }
}
BENCHMARK(BM_Floor_ComplexEigenSolve)
    ->ArgsProduct({{20, 74, 200}, {0, 1}})
    ->ArgNames({"n", "vectors"})
    ->Unit(benchmark::kMicrosecond);
}  // namespace

#include <filesystem>

#include "assembly/folding_structure.hpp"
#include "io/flutter_input.hpp"

namespace {
// The semispan folding model at 45 deg fold in all its retained coordinates (85), 100 reduced frequencies:
// the report-size problem with a real structure's well separated roots.
void BM_KMethodSemispanFull(benchmark::State& state) {
  // the example next to this source file (the benchmark has no examples-folder define of its own)
  const auto file = std::filesystem::path(__FILE__).parent_path().parent_path() / "examples" / "semispan" / "folding.yaml";
  auto c = ff::io::load_folding_flutter_case(file.string());
  const auto s = ff::assembly::build_folding_structure(c.model, 45.0 * ff::kDegToRad);
  const auto model = ff::analysis::folding_flutter_model(s, 0.0, 0.0);
  ff::analysis::KMethodOptions o;
  o.density = c.request.density;
  o.reduced_frequencies = c.request.reduced_frequencies;
  o.tracking = state.range(0) ? ff::analysis::KMethodOptions::Tracking::mac
                              : ff::analysis::KMethodOptions::Tracking::eigenvalue_first;
  ff::analysis::KMethodWork work;
  for (auto _ : state) {
    auto r = ff::analysis::solve_k_method(model, o, work);
    benchmark::DoNotOptimize(r.crossings.data());
  }
  state.counters["dof"] = static_cast<double>(model.size());
  state.counters["eigen_solutions"] = work.eigen_solutions;
  state.counters["with_vectors"] = work.with_vectors;
}
BENCHMARK(BM_KMethodSemispanFull)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}  // namespace
