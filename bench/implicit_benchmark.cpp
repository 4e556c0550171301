// The implicit scheme against RK2 on the OC3 surge case of issue 6 (docs/performance.md): RK2 at
// dtM = 0.002 s with dtC = 0.01 s, GenAlpha at dtM = dtC = 0.02 s (one implicit step cannot span
// coupling steps), N = 20. Each iteration simulates one surge period (20 s) continuing the motion
// of the last, so every iteration sees the continuous surge x = x0 + 5 sin(2 pi t / 20).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "dynamics_support.hpp"

namespace {

using namespace moorsim;

struct SurgeRun {
  DynamicModel model;
  DynamicState state;
  double dt_coupling;
  double t = 0.0;

  SurgeRun(TimeScheme scheme, double dt_mooring, double coupling_step, int segments)
      : model(bench::oc3_lumped_mass(segments), options(scheme, dt_mooring)),
        state(model.make_state(bench::oc3_surge_kinematics(model, 0.0))),
        dt_coupling(coupling_step) {
    model.relax(state, coupling_step);
    state.coupled = bench::oc3_surge_kinematics(model, 0.0);
    model.evaluate(state);
  }
  static DynamicsOptions options(TimeScheme scheme, double dt_mooring) {
    DynamicsOptions o = bench::oc3_options();
    o.scheme = scheme;
    o.time_step = dt_mooring;
    return o;
  }
  // Extremes of the line-1 fairlead tension over the window 80-100 s (N).
  double max_tension = 0.0, min_tension = std::numeric_limits<double>::infinity();
  // One surge period.
  void period() {
    const int steps = static_cast<int>(std::lround(20.0 / dt_coupling));
    for (int k = 0; k < steps; ++k) {
      t += dt_coupling;
      model.step(state, bench::oc3_surge_kinematics(model, t), dt_coupling);
      if (t >= 80.0 - 1e-9 && t <= 100.0 + 1e-9) {
        const double tension = state.results().node_forces[0].back().norm();
        max_tension = std::max(max_tension, tension);
        min_tension = std::min(min_tension, tension);
      }
    }
  }
  // Runs on (untimed) until the window 80-100 s has been simulated.
  void finish_window() {
    while (t < 100.0 - 1e-9)
      period();
  }
};

// Wall time per simulated second; items = simulated seconds.
void BM_Oc3SurgeRk2(benchmark::State& bench) {
  SurgeRun run(TimeScheme::RK2, 0.002, 0.01, static_cast<int>(bench.range(0)));
  for (auto _ : bench) {
    run.period();
    benchmark::DoNotOptimize(run.state.x.data());
  }
  bench.SetItemsProcessed(bench.iterations() * 20);
}
BENCHMARK(BM_Oc3SurgeRk2)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Oc3SurgeGenAlpha(benchmark::State& bench) {
  SurgeRun run(TimeScheme::GenAlpha, 0.02, 0.02, static_cast<int>(bench.range(0)));
  for (auto _ : bench) {
    run.period();
    benchmark::DoNotOptimize(run.state.x.data());
  }
  bench.SetItemsProcessed(bench.iterations() * 20);
  const IntegratorLog& log = run.state.integrator;
  bench.counters["newton_per_step"] =
      static_cast<double>(log.newton_iterations) / static_cast<double>(log.steps);
  bench.counters["residuals_per_step"] =
      static_cast<double>(log.residual_evaluations) / static_cast<double>(log.steps);
  bench.counters["jacobians_per_step"] =
      static_cast<double>(log.jacobians) / static_cast<double>(log.steps);
  bench.counters["factorizations_per_step"] =
      static_cast<double>(log.factorizations) / static_cast<double>(log.steps);
}
BENCHMARK(BM_Oc3SurgeGenAlpha)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

// Both schemes timed alternately in the same iteration (so that the machine's load affects both
// alike); counter speedup = RK2 wall time / GenAlpha wall time over the same simulated period.
// The same two runs, continued untimed to t = 100 s when the timed periods end earlier, give
// max_diff_pct and min_diff_pct: the 80-100 s extremes, GenAlpha against RK2.
void BM_Oc3SurgeSpeedup(benchmark::State& bench) {
  const int segments = static_cast<int>(bench.range(0));
  SurgeRun rk2(TimeScheme::RK2, 0.002, 0.01, segments);
  SurgeRun ga(TimeScheme::GenAlpha, 0.02, 0.02, segments);
  using Clock = std::chrono::steady_clock;
  double t_rk2 = 0.0, t_ga = 0.0;
  for (auto _ : bench) {
    const auto a = Clock::now();
    rk2.period();
    const auto b = Clock::now();
    ga.period();
    const auto c = Clock::now();
    t_rk2 += std::chrono::duration<double>(b - a).count();
    t_ga += std::chrono::duration<double>(c - b).count();
    benchmark::DoNotOptimize(rk2.state.x.data());
    benchmark::DoNotOptimize(ga.state.x.data());
  }
  // The accuracy check from the same two runs: max and min line-1 fairlead tension over
  // 80-100 s, GenAlpha against RK2 (percent).
  rk2.finish_window();
  ga.finish_window();
  bench.counters["max_diff_pct"] = 100.0 * (ga.max_tension / rk2.max_tension - 1.0);
  bench.counters["min_diff_pct"] = 100.0 * (ga.min_tension / rk2.min_tension - 1.0);
  bench.counters["speedup"] = t_ga > 0.0 ? t_rk2 / t_ga : 0.0;
  bench.counters["rk2_ms_per_s"] = 1e3 * t_rk2 / (20.0 * static_cast<double>(bench.iterations()));
  bench.counters["genalpha_ms_per_s"] =
      1e3 * t_ga / (20.0 * static_cast<double>(bench.iterations()));
}
BENCHMARK(BM_Oc3SurgeSpeedup)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
