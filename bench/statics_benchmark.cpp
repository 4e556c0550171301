// Benchmarks of the quasi-static solver on the OC3-Hywind system (docs/performance.md has the
// figures).
#include <benchmark/benchmark.h>

#include "moorsim/statics.hpp"
#include "support/systems.hpp"

namespace {

using moorsim::Pose;

// Re-solve at the same pose from the converged state: the cost per coupling step of a quasi-static
// module.
void BM_Oc3WarmResolve(benchmark::State& bench) {
  const moorsim::System s = moorsim::testing::oc3();
  moorsim::StaticsState st = moorsim::make_statics_state(s);
  moorsim::solve_statics(s, Pose{}, st);
  for (auto _ : bench) {
    benchmark::DoNotOptimize(moorsim::solve_statics(s, Pose{}, st).residual);
  }
}
BENCHMARK(BM_Oc3WarmResolve);

// Solve from the deck's initial state (no warm start), state set-up included.
void BM_Oc3ColdSolve(benchmark::State& bench) {
  const moorsim::System s = moorsim::testing::oc3();
  const moorsim::StaticsState fresh = moorsim::make_statics_state(s);
  for (auto _ : bench) {
    moorsim::StaticsState st = fresh;
    benchmark::DoNotOptimize(moorsim::solve_statics(s, Pose{}, st).residual);
  }
}
BENCHMARK(BM_Oc3ColdSolve);

// Two-segment OC3 (3 free points): from the solved reference position to +10 m surge.
void BM_Oc3TwoSegmentStep(benchmark::State& bench) {
  const moorsim::System s = moorsim::testing::oc3_two_segment();
  moorsim::StaticsState at_reference = moorsim::make_statics_state(s);
  moorsim::solve_statics(s, Pose{}, at_reference);
  Pose surge;
  surge.translation.x() = 10.0;
  int iterations = 0;
  for (auto _ : bench) {
    bench.PauseTiming();
    moorsim::StaticsState st = at_reference;
    bench.ResumeTiming();
    const moorsim::StaticsSummary sum = moorsim::solve_statics(s, surge, st);
    iterations = sum.iterations;
    benchmark::DoNotOptimize(sum.residual);
  }
  bench.counters["newton_iterations"] = iterations;
}
BENCHMARK(BM_Oc3TwoSegmentStep);

// The 6x6 stiffness at the solved reference position.
void BM_Oc3Stiffness(benchmark::State& bench) {
  const moorsim::System s = moorsim::testing::oc3();
  moorsim::StaticsState st = moorsim::make_statics_state(s);
  moorsim::solve_statics(s, Pose{}, st);
  for (auto _ : bench) {
    benchmark::DoNotOptimize(moorsim::vessel_stiffness(s, st).data());
  }
}
BENCHMARK(BM_Oc3Stiffness);

}  // namespace

BENCHMARK_MAIN();
