// The Lowe and Langley (2006) flexible jumper with bending stiffness, Cases 1-3
// (../shared/validation/lowe-langley-2006, README): from the static state, the top end moves
// harmonically along x, y or z (amplitude 10 m, period 27 s), ramped in smoothly over one period;
// `Case N.csv` gives the top tension (kN) against the time after the ramp. Criterion: within 1 kN
// at every sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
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

class LoweLangleyCase : public ::testing::TestWithParam<int> {};

TEST_P(LoweLangleyCase, TopTensionWithinOneKilonewton) {
  const int id = GetParam();
  const auto reference = read_case(id);
  ASSERT_GT(reference.size(), 100u);
  const Deck deck = read_deck(testing::shared_path("validation/lowe-langley-2006/line.txt"));
  const DynamicModel model(deck.system, deck.dynamics);
  DynamicState s = model.make_state(model.vessel_kinematics(Pose{}));
  ASSERT_TRUE(model.initialize(s).converged);
  const int top = deck.system.point_index(2);
  const Vec3 r0 = deck.system.points[static_cast<std::size_t>(top)].position;
  const int axis = id - 1;
  const double amplitude = 10.0, period = 27.0, ramp = period, dt = 0.005;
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
  double worst = 0.0, worst_t = 0.0, previous = s.node_forces[0][n].norm();
  while (next < reference.size()) {
    const double t0 = s.time;
    model.step(s, kinematics(t0 + dt), dt);
    const double now = s.node_forces[0][n].norm();
    // Samples in (t0, t0 + dt] after the ramp, by linear interpolation between the steps.
    while (next < reference.size() && reference[next].first + ramp <= s.time) {
      const double f = (reference[next].first + ramp - t0) / dt;
      const double tension_kn = 1e-3 * ((1.0 - f) * previous + f * now);
      const double error = std::abs(tension_kn - reference[next].second);
      EXPECT_LT(error, 1.0) << "case " << id << " at t = " << reference[next].first << " s";
      if (error > worst) {
        worst = error;
        worst_t = reference[next].first;
      }
      ++next;
    }
    previous = now;
  }
  std::printf("Lowe-Langley case %d: %zu samples, largest error %.3f kN at t = %.2f s\n", id,
              reference.size(), worst, worst_t);
}

INSTANTIATE_TEST_SUITE_P(Cases, LoweLangleyCase, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace moorsim
