// Benchmark of the static equilibrium of the lumped-mass model (DynamicModel::solve_static) on
// OC3-Hywind, read from ../shared/validation/oc3-hywind/lines.txt with N segments per line
// (docs/performance.md has the figures). The target at N = 20: a nodal force residual below
// 1e-6 N in at most 5 ms.
#include <benchmark/benchmark.h>

#include <string>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"

namespace {

using namespace moorsim;

const std::string kOc3Deck = std::string(MOORSIM_SHARED_DIR) + "/validation/oc3-hywind/lines.txt";

// The OC3 deck with every line cut into `segments` segments.
System oc3_system(int segments) {
  Deck deck = read_deck(kOc3Deck);
  for (Line& line : deck.system.lines)
    line.segments = segments;
  return deck.system;
}

// One iteration: make_state (the catenary start with the fairleads at their deck positions) and
// solve_static. Counters: the solver's residual (N), iterations, continuation steps, whether it
// converged, and line 1's fairlead tension (|net force on end node N|, N).
void BM_Oc3LumpedMassStatics(benchmark::State& bench) {
  const int segments = static_cast<int>(bench.range(0));
  const System system = oc3_system(segments);
  const DynamicModel model(system, read_deck(kOc3Deck).dynamics);
  const CoupledKinematics fairleads = model.vessel_kinematics(Pose{});
  LumpedMassStaticsSummary summary;
  double fairlead_tension = 0.0;
  for (auto _ : bench) {
    DynamicState state = model.make_state(fairleads);
    summary = model.solve_static(state);
    benchmark::DoNotOptimize(state.x.data());
    fairlead_tension = state.results().node_forces[0].back().norm();
  }
  bench.counters["residual_N"] = summary.residual;
  bench.counters["iterations"] = summary.iterations;
  bench.counters["continuation_steps"] = summary.continuation_steps;
  bench.counters["converged"] = summary.converged() ? 1.0 : 0.0;
  bench.counters["fairlead_T_N"] = fairlead_tension;
  bench.counters["nodes"] = static_cast<double>(system.lines.size()) * (segments + 1);
}
BENCHMARK(BM_Oc3LumpedMassStatics)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
