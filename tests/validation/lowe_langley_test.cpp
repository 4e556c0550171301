// The Lowe and Langley (2006) flexible jumper with bending stiffness, Cases 1-3
// (../shared/validation/lowe-langley-2006, README): from the static state, the top end moves
// harmonically along x, y or z (amplitude 10 m, period 27 s), ramped in smoothly over one period;
// `Case N.csv` gives the top tension (kN) against the time after the ramp. Criterion: within 1 kN
// at every sample; with the deck's dtM (1 ms, RK2), with automatic RK2 steps and, for Case 1, with
// GenAlpha's automatic steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/csv.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"

namespace moorsim {
namespace {

using Vec3 = Eigen::Vector3d;

std::vector<std::pair<double, double>> read_case(int id) {
  const std::string path =
      testing::shared_path("validation/lowe-langley-2006/Case " + std::to_string(id) + ".csv");
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::pair<double, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    double t = 0, ten = 0;
    char comma = 0;
    if (ss >> t >> comma >> ten) rows.emplace_back(t, ten);
  }
  return rows;
}

// How the mooring steps are chosen.
struct Stepping {
  TimeScheme scheme = TimeScheme::RK2;
  bool automatic = false;  // false: the deck's dtM (1 ms)
};

struct CaseRun {
  double worst = 0.0, worst_t = 0.0;  // largest error against the reference, kN, and its time
  std::size_t samples = 0;
  IntegratorLog steps;
};

// Case `id` stepped as `stepping` says; every top tension within 1 kN of the reference and finite.
CaseRun run_case(int id, const Stepping& stepping) {
  const auto reference = read_case(id);
  EXPECT_GT(reference.size(), 100u);
  Deck deck = read_deck(testing::shared_path("validation/lowe-langley-2006/line.txt"));
  deck.dynamics.scheme = stepping.scheme;
  deck.dynamics.auto_time_step = stepping.automatic;
  const DynamicModel model(deck.system, deck.dynamics);
  const double amplitude = 10.0, period = 27.0, ramp = period, dt = 0.005;
  DynamicState s = model.make_state(model.vessel_kinematics(Pose{}));
  EXPECT_TRUE(model.initialize(s, dt).converged());
  const int top = deck.system.point_index(2);
  const Vec3 r0 = deck.system.points[static_cast<std::size_t>(top)].position;
  const int axis = id - 1;
  const double omega = 2.0 * std::numbers::pi / period;
  // Position and velocity of the top end: r0 + f(t) A sin(omega t) along the axis, f the quintic
  // smooth step over the ramp.
  const auto kinematics = [&](double t) {
    const double u = std::min(t / ramp, 1.0);
    const double f = u * u * u * (6 * u * u - 15 * u + 10);
    const double df = t < ramp ? 30 * u * u * (u - 1) * (u - 1) / ramp : 0.0;
    CoupledKinematics k;
    Vec3 r = r0, v = Vec3::Zero();
    r[axis] += f * amplitude * std::sin(omega * t);
    v[axis] = amplitude * (df * std::sin(omega * t) + f * omega * std::cos(omega * t));
    k.positions = {r};
    k.velocities = {v};
    return k;
  };
  const std::size_t n = static_cast<std::size_t>(deck.system.lines[0].segments);
  std::size_t next = 0;
  CaseRun run;
  double previous = s.results().node_forces[0][n].norm();
  bool finite = true;
  while (next < reference.size() && finite) {
    const double t0 = s.time;
    model.step(s, kinematics(t0 + dt), dt);
    finite = s.x.allFinite();
    EXPECT_TRUE(finite) << "case " << id << " at t = " << s.time << " s";
    const double now = s.results().node_forces[0][n].norm();
    // Samples in (t0, t0 + dt] after the ramp, by linear interpolation between the steps.
    while (next < reference.size() && reference[next].first + ramp <= s.time) {
      const double f = (reference[next].first + ramp - t0) / dt;
      const double tension_kn = 1e-3 * ((1.0 - f) * previous + f * now);
      const double error = std::abs(tension_kn - reference[next].second);
      EXPECT_LT(error, 1.0) << "case " << id << " at t = " << reference[next].first << " s";
      if (error > run.worst) {
        run.worst = error;
        run.worst_t = reference[next].first;
      }
      ++next;
    }
    previous = now;
  }
  run.samples = next;
  EXPECT_EQ(run.samples, reference.size()) << "case " << id;
  run.steps = s.integrator;
  return run;
}

class LoweLangleyCase : public ::testing::TestWithParam<int> {};

TEST_P(LoweLangleyCase, TopTensionWithinOneKilonewton) {
  const int id = GetParam();
  const CaseRun run = run_case(id, {});
  std::printf("Lowe-Langley case %d: %zu samples, largest error %.3f kN at t = %.2f s\n", id,
              run.samples, run.worst, run.worst_t);
}

INSTANTIATE_TEST_SUITE_P(Cases, LoweLangleyCase, ::testing::Values(1, 2, 3));

// The same criterion with automatic mooring steps instead of the deck's dtM.
struct AutomaticCase {
  int id;
  TimeScheme scheme;
};

std::string automatic_case_name(const AutomaticCase& c) {
  return "Case" + std::to_string(c.id) + (c.scheme == TimeScheme::GenAlpha ? "GenAlpha" : "RK2");
}

void PrintTo(const AutomaticCase& c, std::ostream* os) {
  *os << automatic_case_name(c);
}

class LoweLangleyAutomaticSteps : public ::testing::TestWithParam<AutomaticCase> {};

TEST_P(LoweLangleyAutomaticSteps, TopTensionWithinOneKilonewton) {
  const auto [id, scheme] = GetParam();
  const CaseRun run = run_case(id, {scheme, true});
  const bool implicit = scheme == TimeScheme::GenAlpha;
  char newton[96] = "";
  if (implicit) {
    std::snprintf(newton, sizeof newton, ", %ld Newton iterations, %ld rejected, %ld halvings",
                  run.steps.newton_iterations, run.steps.rejected_steps, run.steps.step_halvings);
  }
  std::printf(
      "Lowe-Langley case %d, automatic %s steps: %ld steps of %.4g..%.4g s (initialization "
      "included)%s; %zu samples, largest error %.3f kN at t = %.2f s\n",
      id, implicit ? "GenAlpha" : "RK2", run.steps.steps, run.steps.min_step, run.steps.max_step,
      newton, run.samples, run.worst, run.worst_t);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LoweLangleyAutomaticSteps,
    ::testing::Values(AutomaticCase{1, TimeScheme::RK2}, AutomaticCase{2, TimeScheme::RK2},
                      AutomaticCase{3, TimeScheme::RK2}, AutomaticCase{1, TimeScheme::GenAlpha}),
    [](const ::testing::TestParamInfo<AutomaticCase>& p) { return automatic_case_name(p.param); });

}  // namespace
}  // namespace moorsim
