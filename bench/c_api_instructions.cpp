// The OC3 surge case through the C API (libmoorsim_c), for instruction counting with callgrind, as
// lm_instructions does for DynamicModel::step:
//   c_api_instructions DECK STEPS [step|module] [rk2|genalpha]
// reads the MoorDyn deck DECK (../shared/validation/oc3-hywind/lines.txt), sets TmaxIC 0 (no
// relaxation: the set-up stays small), and runs STEPS coupling steps of the fairleads surging
// x = x0 + 5 sin(2 pi t / 20) m with the analytic velocity. rk2: the deck's RK2 at its dtM 0.002 s,
// dtC 0.01 s; genalpha: GenAlpha at dtM = dtC = 0.02 s. "step": moorsim_dynamics_step; "module":
// moorsim_module_update_states with the inputs at t and t + dtC, then moorsim_module_calc_output
// at t + dtC with the same inputs (as a FAST glue code calls UpdateStates then CalcOutput).
// bench/instructions.sh c-api ... differences two runs. Prints the last fairlead tension and the
// force evaluations per coupling step (moorsim_dynamics_force_evaluations).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "moorsim/moorsim.h"

namespace {

[[noreturn]] void die(const char* what) {
  std::fprintf(stderr, "%s: %s\n", what, moorsim_last_error());
  std::exit(1);
}

void check(int status, const char* what) {
  if (status != MOORSIM_OK) die(what);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DECK STEPS [step|module] [rk2|genalpha]\n", argv[0]);
    return 2;
  }
  const int steps = std::atoi(argv[2]);
  const bool module = argc > 3 && std::strcmp(argv[3], "module") == 0;
  const bool genalpha = argc > 4 && std::strcmp(argv[4], "genalpha") == 0;
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  std::string deck = text.str();
  const double dt = genalpha ? 0.02 : 0.01;
  if (genalpha) {
    // The scheme as an option row before the deck's closing line.
    const std::size_t end = deck.find("need this line");
    const std::size_t row = deck.rfind('\n', end);
    if (end == std::string::npos || row == std::string::npos) {
      std::fprintf(stderr, "%s: no OPTIONS end row\n", argv[1]);
      return 1;
    }
    deck.insert(row + 1, "GenAlpha      tScheme\n");
  }
  moorsim_system* h = nullptr;
  check(moorsim_system_create_from_string(deck.c_str(), argv[1], NAN, &h), "create");
  if (std::getenv("MOORSIM_BENCH_RELAX") == nullptr)
    check(moorsim_dynamics_set_option(h, "TmaxIC", 0.0), "TmaxIC");
  if (genalpha) check(moorsim_dynamics_set_option(h, "dtM", dt), "dtM");
  int nc = 0;
  check(moorsim_system_coupled_point_count(h, &nc), "coupled points");
  std::vector<double> x0(3 * static_cast<std::size_t>(nc));
  for (int k = 0; k < nc; ++k) {
    int point = 0;
    check(moorsim_system_coupled_point(h, k, &point), "coupled point");
    check(moorsim_system_point_position(h, point, &x0[3 * static_cast<std::size_t>(k)]), "point");
  }
  // Positions and velocities at t (written into 3 nc doubles each).
  const auto kinematics = [&](double t, double* r, double* v) {
    const double w = 2.0 * std::numbers::pi / 20.0;
    for (int k = 0; k < nc; ++k) {
      for (int i = 0; i < 3; ++i) {
        r[3 * k + i] = x0[static_cast<std::size_t>(3 * k + i)];
        v[3 * k + i] = 0.0;
      }
      r[3 * k] += 5.0 * std::sin(w * t);
      v[3 * k] = 5.0 * w * std::cos(w * t);
    }
  };
  const auto n3 = 3 * static_cast<std::size_t>(nc);
  std::vector<double> r(2 * n3), v(2 * n3), forces(n3);
  kinematics(0.0, r.data(), v.data());
  check(moorsim_dynamics_init(h, 0.0, dt, r.data(), v.data()), "init");
  long long evaluations_before = 0, evaluations = 0;
  check(moorsim_dynamics_force_evaluations(h, &evaluations_before), "force evaluations");
  for (int k = 0; k < steps; ++k) {
    // Times as multiples of dt (the handle's time to 1e-6 dt): the inputs at the start of a step
    // are bitwise those at the end of the last one.
    const double t = dt * k, t_next = dt * (k + 1);
    if (module) {
      const double times[2] = {t, t_next};
      kinematics(t, r.data(), v.data());
      kinematics(t_next, r.data() + n3, v.data() + n3);
      check(moorsim_module_update_states(h, t, 2, times, r.data(), v.data()), "update_states");
      check(moorsim_module_calc_output(h, t_next, r.data() + n3, v.data() + n3, forces.data(),
                                       nullptr),
            "calc_output");
    } else {
      kinematics(t_next, r.data(), v.data());
      check(moorsim_dynamics_step(h, t, dt, r.data(), v.data(), forces.data()), "step");
    }
  }
  check(moorsim_dynamics_force_evaluations(h, &evaluations), "force evaluations");
  double tension = 0.0;
  check(moorsim_dynamics_fairlead_tension(h, 0, &tension), "tension");
  std::printf(
      "%d coupling steps (%s, %s), fairlead tension %.17g N, %.3f force evaluations per "
      "coupling step\n",
      steps, module ? "module" : "step", genalpha ? "GenAlpha" : "RK2", tension,
      steps > 0 ? static_cast<double>(evaluations - evaluations_before) / steps : 0.0);
  moorsim_system_destroy(h);
  return 0;
}
