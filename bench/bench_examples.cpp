// Whole analyses of the bundled examples (what each `featherfold` command computes, without writing files):
// blade modes, fan, airframe modes, flutter, gust and a feather-stop slice, for the semispan and D270A models.
// Arg = --jobs for the commands that run independent cases on threads (real time is then the measure).
#include <benchmark/benchmark.h>

#include <string>

#include "airframe/airframe_modes.hpp"
#include "analysis/featherstop/featherstop_case.hpp"
#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "analysis/featherstop/featherstop_simulation.hpp"
#include "analysis/flutter/folding_flutter.hpp"
#include "analysis/modes/blade_modes.hpp"
#include "analysis/response/folding_response.hpp"
#include "io/airframe_input.hpp"
#include "io/blade_input.hpp"
#include "io/case_root.hpp"
#include "io/featherstop_input.hpp"
#include "io/flutter_input.hpp"
#include "io/gust_input.hpp"

namespace {

std::string example(const std::string& model, const std::string& file) {
  return std::string(FEATHERFOLD_EXAMPLES_DIR) + "/" + model + "/" + file;
}
const char* model_of(const benchmark::State& state) { return state.range(0) == 0 ? "semispan" : "d270a"; }

void BM_ExampleFlutter(benchmark::State& state) {
  const auto c = ff::io::load_folding_flutter_case(example(model_of(state), "folding.yaml"));
  for (auto _ : state) benchmark::DoNotOptimize(ff::analysis::run_folding_flutter(c.model, c.request, nullptr, static_cast<int>(state.range(1))));
}
BENCHMARK(BM_ExampleFlutter)->ArgsProduct({{0, 1}, {1, 2}})->ArgNames({"d270a", "jobs"})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExampleGust(benchmark::State& state) {
  const auto c = ff::io::load_folding_gust_case(example(model_of(state), "gust.yaml"));
  for (auto _ : state) benchmark::DoNotOptimize(ff::analysis::run_folding_gust(c.model, c.request, nullptr, static_cast<int>(state.range(1))));
}
BENCHMARK(BM_ExampleGust)->ArgsProduct({{0, 1}, {1, 2}})->ArgNames({"d270a", "jobs"})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExampleAirframeModes(benchmark::State& state) {
  const auto c = ff::io::load_airframe_case(example(model_of(state), "airframe.yaml"));
  for (auto _ : state) benchmark::DoNotOptimize(ff::airframe::airframe_modes(c.model, c.options));
}
BENCHMARK(BM_ExampleAirframeModes)->Arg(0)->Arg(1)->ArgName("d270a")->Unit(benchmark::kMillisecond);

// blade.yaml: `modes blade` (blade_modes section) and `fan` (fan section)
void BM_ExampleBladeModes(benchmark::State& state) {
  const auto c = ff::io::load_blade_modes_case(example(model_of(state), "blade.yaml"));
  for (auto _ : state) benchmark::DoNotOptimize(ff::analysis::run_blade_modes(c.rotor, c.request));
}
BENCHMARK(BM_ExampleBladeModes)->Arg(0)->Arg(1)->ArgName("d270a")->Unit(benchmark::kMillisecond);

void BM_ExampleFan(benchmark::State& state) {
  const auto c = ff::io::load_fan_case(example(model_of(state), "blade.yaml"));
  for (auto _ : state) benchmark::DoNotOptimize(ff::analysis::run_fan(c.rotor, c.request));
}
BENCHMARK(BM_ExampleFan)->Arg(0)->Arg(1)->ArgName("d270a")->Unit(benchmark::kMillisecond);

// The first 0.1 s of the rapid-feathering runs (the whole runs: scripts/run_example.sh).
void BM_ExampleFeatherstopSlice(benchmark::State& state) {
  auto c = ff::io::load_featherstop_case(example(model_of(state), state.range(0) == 0 ? "featherstop_feather.yaml"
                                                                                      : "featherstop_feather_1s.yaml"));
  ff::featherstop::assemble(c);
  c.options.end_time = 0.1;
  for (auto _ : state) benchmark::DoNotOptimize(ff::featherstop::simulate(c.model, c.options));
}
BENCHMARK(BM_ExampleFeatherstopSlice)->Arg(0)->Arg(1)->ArgName("d270a")->Unit(benchmark::kMillisecond);

// One right-hand side (arg 0) and one exact Jacobian (arg 1) of the semispan feathering example's model
// (gimbal, free rotor speed, 2 blade coordinates per blade, 10 strips, interference: 21 states), at
// t = 0.2 s inside the collective ramp, from the undeflected state with the rotor at its initial speed.
void BM_ExampleFeatherstopRhs(benchmark::State& state) {
  auto c = ff::io::load_featherstop_case(example("semispan", "featherstop_feather.yaml"));
  ff::featherstop::assemble(c);
  const ff::featherstop::FeatherStopDynamics dyn(c.model);
  ff::featherstop::DynamicsWorkspace ws(dyn);
  const int n = dyn.layout().state_size;
  const Eigen::VectorXd x = dyn.undeflected_state();
  Eigen::VectorXd xd(n);
  Eigen::MatrixXd J(n, n);
  for (auto _ : state) {
    if (state.range(0) == 0) benchmark::DoNotOptimize(dyn.rhs(0.2, x.data(), false, xd.data(), ws));
    else benchmark::DoNotOptimize(dyn.jacobian(0.2, x.data(), false, J.data(), ws));
  }
  state.counters["states"] = n;
}
BENCHMARK(BM_ExampleFeatherstopRhs)->Arg(0)->Arg(1)->ArgName("jacobian")->Unit(benchmark::kMicrosecond);

}  // namespace
