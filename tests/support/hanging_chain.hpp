// Test helper: the static solve of the freely hanging chain of support/systems.hpp (issue 16)
// checked against its closed form, shared by lumped_mass_test (a sample of segment counts) and
// lumped_mass_validation_test (every count from 10 to 1000).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "moorsim/dynamics.hpp"
#include "support/systems.hpp"

namespace moorsim::testing {

// The bound: a solve converges in at most this many Newton iterations, or through the
// continuation.
constexpr int kHangingChainIterations = 30;
// Nodes against the closed form, m: the lumped chain's nodes lie exactly on the elastic hanging
// chain (below), so this is round-off (positions of 100 m, residuals of 1e-5 N over EA / l0 of
// 1e10 N/m and more), far below the 0.49 mm by which the elastic chain differs from the
// inextensible one.
constexpr double kHangingShapeTol = 1e-9;
// The top carries the chain's weight: the residual (1e-5 N) against the weight (about 1e5 N).
constexpr double kHangingTensionRtol = 1e-9;

struct HangingChainResult {
  LumpedMassStaticsSummary summary;
  double top_tension = 0.0;   // |net force on the top node|, N
  double shape_error = 0.0;   // largest node distance from the closed form, m
  double inextensible = 0.0;  // largest node distance from the inextensible chain, m
};

// Solves the chain and compares it with the closed form. Segment j from the top carries the weight
// below it, w l0 (N - j - 1/2), so node i (arc s = i l0 from the top) hangs at
// z = z_top - s - w (L s - s^2 / 2) / EA, the continuous elastic chain at its nodes, and the top
// node's net force (its own half segment included) is the chain's weight w L.
inline HangingChainResult solve_hanging_chain(const HangingChain& c,
                                              const LumpedMassStaticsOptions& options = {}) {
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const System s = hanging_chain_system(c);
  const DynamicModel model(s, o);
  DynamicState st = model.make_state({});
  HangingChainResult r;
  r.summary = model.solve_static(st, options);
  r.top_tension = st.results().node_forces[0].front().norm();
  const double w = c.weight(s.environment.gravity), l0 = c.length / c.segments;
  for (int i = 0; i <= c.segments; ++i) {
    const double arc = i * l0;
    const Eigen::Vector3d at = st.results().node_positions[0][static_cast<std::size_t>(i)];
    const Eigen::Vector3d rigid = c.top - arc * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d elastic =
        rigid - w * (c.length * arc - 0.5 * arc * arc) / c.ea * Eigen::Vector3d::UnitZ();
    r.shape_error = std::max(r.shape_error, (at - elastic).norm());
    r.inextensible = std::max(r.inextensible, (at - rigid).norm());
  }
  return r;
}

// The criteria for one segment count in air (density 0) or in water.
inline void expect_hanging_chain_solves(int segments, double density) {
  HangingChain c;
  c.segments = segments;
  c.density = density;
  const HangingChainResult r = solve_hanging_chain(c);
  const double weight = c.weight(System{}.environment.gravity) * c.length;
  EXPECT_TRUE(r.summary.converged()) << "N = " << segments << ": " << r.summary.message;
  EXPECT_TRUE(r.summary.iterations <= kHangingChainIterations || r.summary.continuation_steps > 0)
      << "N = " << segments << ": " << r.summary.iterations << " iterations";
  EXPECT_NEAR(r.top_tension, weight, kHangingTensionRtol * weight) << "N = " << segments;
  EXPECT_LE(r.shape_error, kHangingShapeTol) << "N = " << segments;
}

}  // namespace moorsim::testing
