// Benchmarks of the lumped-mass model on the OC3 surge case (docs/performance.md has the figures).
#include <benchmark/benchmark.h>

#include "dynamics_support.hpp"

namespace {

using namespace moorsim;

// One simulated second (100 coupling steps of 0.01 s, 5 mooring steps each); items = simulated
// seconds.
void BM_Oc3SurgeSimulatedSecond(benchmark::State& bench) {
  const int segments = static_cast<int>(bench.range(0));
  const DynamicModel model(bench::oc3_lumped_mass(segments), bench::oc3_options());
  DynamicState st = model.make_state(bench::oc3_surge_kinematics(model, 0.0));
  double t = 0.0;
  std::vector<CoupledKinematics> motion;
  for (int k = 1; k <= 100; ++k)
    motion.push_back(bench::oc3_surge_kinematics(model, 0.01 * k));
  for (auto _ : bench) {
    for (const auto& next : motion)
      model.step(st, next, 0.01);
    t += 1.0;
    benchmark::DoNotOptimize(st.x.data());
  }
  bench.SetItemsProcessed(bench.iterations());
  bench.counters["nodes"] = 3.0 * (segments + 1);
}
BENCHMARK(BM_Oc3SurgeSimulatedSecond)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// One force evaluation of the whole system; items = nodes.
void BM_Oc3ForceEvaluation(benchmark::State& bench) {
  const int segments = static_cast<int>(bench.range(0));
  const DynamicModel model(bench::oc3_lumped_mass(segments), bench::oc3_options());
  DynamicState st = model.make_state(bench::oc3_surge_kinematics(model, 0.0));
  for (auto _ : bench) {
    model.evaluate(st);
    benchmark::DoNotOptimize(st.results().node_forces.data());
  }
  bench.SetItemsProcessed(bench.iterations() * 3 * (segments + 1));
}
BENCHMARK(BM_Oc3ForceEvaluation)->Arg(20)->Arg(40);

}  // namespace

BENCHMARK_MAIN();
