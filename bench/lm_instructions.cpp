// Runs the OC3 surge case for a given number of coupling steps, for instruction counting with
// callgrind:
//   valgrind --tool=callgrind --callgrind-out-file=a.out ./lm_instructions 100
//   valgrind --tool=callgrind --callgrind-out-file=b.out ./lm_instructions 300
// (Ir(b) - Ir(a)) / (200 coupling steps * 5 substeps * 2 evaluations * nodes) is the cost of the
// whole step per node per force evaluation, without the set-up. bench/instructions.sh does this.
// Further arguments, in any order: "genalpha" steps with GenAlpha (dtM = dtC = 0.02 s) rather
// than RK2; "waves" adds an irregular sea (JONSWAP Hs 6 m, Tp 10 s, gamma 3.3, 200 components,
// seed 1); "viscoelastic" makes the chain a viscoelastic line (docs/theory.md, Section 17):
// dynamic stiffness 1.5 EA, the deck's damping ratio on the static spring, no BA_D; "current" adds
// a uniform current of 0.5 m/s along x; "viv" adds that current and gives the chain a VIV lift
// coefficient Cl 0.8 (docs/theory.md, "Vortex-induced vibration"; MoorDyn's dF 0.08, cF 0.18), to
// be compared with "current".
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "dynamics_support.hpp"
#include "moorsim/waves.hpp"

int main(int argc, char** argv) {
  using namespace moorsim;
  const int steps = argc > 1 ? std::atoi(argv[1]) : 100;
  const int segments = argc > 2 ? std::atoi(argv[2]) : 20;
  bool genalpha = false, waves = false, viscoelastic = false, current = false, viv = false;
  for (int a = 3; a < argc; ++a) {
    genalpha = genalpha || std::strcmp(argv[a], "genalpha") == 0;
    waves = waves || std::strcmp(argv[a], "waves") == 0;
    viscoelastic = viscoelastic || std::strcmp(argv[a], "viscoelastic") == 0;
    current = current || std::strcmp(argv[a], "current") == 0;
    viv = viv || std::strcmp(argv[a], "viv") == 0;
  }
  System system = bench::oc3_lumped_mass(segments);
  if (current || viv) system.environment.current = {{0.0, Eigen::Vector3d(0.5, 0.0, 0.0)}};
  if (viv) system.line_types[0].lift_coefficient = 0.8;
  if (viscoelastic) {
    LineType& t = system.line_types[0];
    t.dynamic_axial_stiffness = 1.5 * t.axial_stiffness;
  }
  if (waves) {
    WaveOptions w;
    w.kind = WaveKind::Jonswap;
    w.height = 6.0;
    w.period = 10.0;
    w.gamma = 3.3;
    w.components = 200;
    const Environment& e = system.environment;
    system.environment.waves = std::make_shared<SeaState>(w, e.depth, e.gravity, e.water_density);
  }
  DynamicsOptions options = bench::oc3_options();
  const double dtc = genalpha ? 0.02 : 0.01;
  if (genalpha) {
    options.scheme = TimeScheme::GenAlpha;
    options.time_step = 0.02;
  }
  const DynamicModel model(system, options);
  DynamicState st = model.make_state(bench::oc3_surge_kinematics(model, 0.0));
  for (int k = 1; k <= steps; ++k)
    model.step(st, bench::oc3_surge_kinematics(model, dtc * k), dtc);
  std::printf("%d steps, %d nodes, fairlead tension %.6f N\n", steps, 3 * (segments + 1),
              st.results().node_forces[0].back().norm());
  return 0;
}
