// Line failures in the lumped-mass model (docs/theory.md, "Line failure"): a chain released from
// rest against the closed form of free fall (momentum and energy), the failure conditions (time,
// tension, either, several per run), the momentum of a detached end, and copies of a state across a
// failure.
#include <gtest/gtest.h>

#include <cmath>

#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kMass = 100.0;  // kg/m
constexpr double kLength = 100.0;
constexpr int kSegments = 10;

// A chain of 100 m hanging in vacuum (no buoyancy, added mass or drag) from fixed point 1 at z =
// -10 m to free point 2 of no mass below it; failure 1 releases its top when the tension there
// reaches 1 N (at the end of the first step) or, in `by_time`, at t = `time`.
System hanging_chain(double time = 0.0, double tension = 1.0) {
  testing::HangingChain c;
  c.ea = 1e8;
  c.mass = kMass;
  c.length = kLength;
  c.density = 0.0;
  c.depth = 1000.0;
  c.bottom = {0.0, 0.0, -10.0 - kLength};
  c.segments = kSegments;
  System s = testing::hanging_chain_system(c);
  s.lines[0].anchor = 1;    // end A at the bottom
  s.lines[0].fairlead = 0;  // end B at the top
  LineFailure f;
  f.id = 1;
  f.point = 0;
  f.lines = {0};
  f.time = time;
  f.tension = tension;
  s.failures.push_back(f);
  return s;
}

DynamicsOptions rk2(double dt) {
  DynamicsOptions o;
  o.time_step = dt;
  o.initial_condition = InitialCondition::Static;
  return o;
}

// Node masses of the chain (vacuum: no added mass), end nodes half a segment's.
double node_mass(std::size_t k) {
  const double m = kMass * kLength / kSegments;
  return k == 0 || k == kSegments ? 0.5 * m : m;
}

Vec3 momentum(const DynamicState& s) {
  Vec3 p = Vec3::Zero();
  for (std::size_t k = 0; k <= kSegments; ++k)
    p += node_mass(k) * s.results().node_velocities[0][k];
  return p;
}

// Kinetic, gravitational and elastic energy, J.
double energy(const DynamicState& s, double ea, double g) {
  double e = 0.0;
  const auto& r = s.results().node_positions[0];
  for (std::size_t k = 0; k <= kSegments; ++k)
    e += node_mass(k) * (0.5 * s.results().node_velocities[0][k].squaredNorm() + g * r[k].z());
  const double l0 = kLength / kSegments;
  for (std::size_t k = 0; k < kSegments; ++k) {
    const double strain = std::max((r[k + 1] - r[k]).norm() / l0 - 1.0, 0.0);
    e += 0.5 * ea * strain * strain * l0;
  }
  return e;
}

TEST(LineFailure, ChainReleasedFromRestFallsFreely) {
  const double dt = 1e-3, h = 2e-4;
  const System sys = hanging_chain();
  const DynamicModel model(sys, rk2(h));
  const double g = sys.environment.gravity, ea = sys.line_types[0].axial_stiffness;
  DynamicState s = model.make_state({});
  const InitialConditionSummary ic = model.initialize(s, dt);
  ASSERT_TRUE(ic.converged()) << ic.message;
  EXPECT_LT(momentum(s).norm(), 1e-9);
  const double z0 = s.results().node_positions[0].back().z();
  model.step(s, {}, dt);  // held, at rest: the top detaches at the step's end
  ASSERT_EQ(s.failures.size(), 1u);
  const FailureEvent& e = s.failures[0];
  EXPECT_EQ(e.failure, 0);
  EXPECT_EQ(e.line, 0);
  EXPECT_TRUE(e.end_b);
  EXPECT_EQ(e.time, dt);
  // The tension at the top: the net force on the end node, the chain's weight.
  const double weight = kMass * kLength * g;
  EXPECT_NEAR(e.tension, weight, 1e-6 * weight);
  // Nothing moved while it was held; the detached end starts at the anchor, at rest.
  EXPECT_LT(momentum(s).norm(), 1e-6 * weight * dt);
  EXPECT_EQ(s.results().node_positions[0].back(), Vec3(0.0, 0.0, -10.0));
  EXPECT_EQ(s.results().node_velocities[0].back(), Vec3::Zero());
  EXPECT_EQ(s.results().point_forces[0], Vec3::Zero());  // the anchor lets go
  const Vec3 p0 = momentum(s);
  const double e0 = energy(s, ea, g);
  const double m = kMass * kLength;
  Vec3 cm0 = Vec3::Zero();
  for (std::size_t k = 0; k <= kSegments; ++k)
    cm0 += node_mass(k) * s.results().node_positions[0][k] / m;
  // Free fall for 1 s: the centre of mass falls by g t^2 / 2, the momentum grows by m g t (the
  // internal forces cancel: RK2 integrates the constant total force exactly), the energy is kept.
  double worst_energy = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    model.step(s, {}, dt);
    const double t = k * dt;
    const Vec3 p = momentum(s);
    EXPECT_NEAR(p.z(), p0.z() - m * g * t, 1e-9 * m * g * t) << t;
    EXPECT_NEAR(p.head<2>().norm(), 0.0, 1e-9 * m * g * t) << t;
    worst_energy = std::max(worst_energy, std::abs(energy(s, ea, g) - e0));
    if (k % 250 != 0) continue;
    Vec3 cm = Vec3::Zero();
    for (std::size_t j = 0; j <= kSegments; ++j)
      cm += node_mass(j) * s.results().node_positions[0][j] / m;
    EXPECT_NEAR(cm.z(), cm0.z() - 0.5 * g * t * t, 1e-9 * 0.5 * g) << t;
  }
  // The energy drifts only by RK2's error on the chain's axial vibration (the elastic energy
  // released at the top, about (m g)^2 L / (6 EA) = 1.6 J), against 4.8e5 J of work by gravity.
  std::printf("chain released from rest: energy within %.3g J over 1 s (gravity's work %.3g J)\n",
              worst_energy, m * g * 0.5 * g);
  EXPECT_LT(worst_energy, 0.1);
  EXPECT_LT(s.results().node_positions[0].back().z(), z0 - 4.0);  // it fell
  EXPECT_EQ(s.failures.size(), 1u);                               // once
}

TEST(LineFailure, ByTimeByTensionOrEither) {
  const double dt = 0.01;
  // By time: the first step end at or after 0.05 s.
  {
    const DynamicModel model(hanging_chain(0.05, 0.0), rk2(1e-3));
    DynamicState s = model.make_state({});
    model.initialize(s, dt);
    for (int k = 1; k <= 10; ++k) {
      model.step(s, {}, dt);
      EXPECT_EQ(s.failures.size(), k >= 5 ? 1u : 0u) << k;
    }
    ASSERT_EQ(s.failures.size(), 1u);
    EXPECT_NEAR(s.failures[0].time, 0.05, 1e-12);
  }
  // By a tension above the static one: never; with the time as well: at the time.
  const double weight = kMass * kLength * 9.80665;
  for (const double time : {0.0, 0.03}) {
    const DynamicModel model(hanging_chain(time, 1.01 * weight), rk2(1e-3));
    DynamicState s = model.make_state({});
    model.initialize(s, dt);
    for (int k = 1; k <= 5; ++k)
      model.step(s, {}, dt);
    ASSERT_EQ(s.failures.size(), time > 0.0 ? 1u : 0u);
    if (time > 0.0) {
      EXPECT_NEAR(s.failures[0].time, 0.03, 1e-12);
    }
  }
}

// OC3 with its three fairleads on the vessel: line 1's fairlead fails at 0.3 s, line 2's anchor
// when its tension reaches 1.05 times the static one as the vessel surges away from it.
System oc3_with_failures() {
  System s = testing::oc3_dynamic(10);
  LineFailure a;
  a.id = 1;
  a.point = 1;  // line 1's fairlead
  a.lines = {0};
  a.time = 0.3;
  LineFailure b;
  b.id = 2;
  b.point = 2;  // line 2's anchor
  b.lines = {1};
  b.tension = 1.0;  // set by the test
  s.failures = {a, b};
  return s;
}

TEST(LineFailure, SeveralFailuresOneRunAndMomentumAtTheDetachedEnd) {
  System sys = oc3_with_failures();
  const double dt = 0.01;
  // The static tension at line 2's anchor.
  double static_tension = 0.0;
  {
    sys.failures[1].tension = 1e12;
    const DynamicModel m(sys, rk2(2e-3));
    DynamicState s = m.make_state(m.vessel_kinematics(Pose{}));
    m.initialize(s, dt);
    static_tension = s.results().node_forces[1].front().norm();
  }
  sys.failures[1].tension = 1.05 * static_tension;
  const DynamicModel model(sys, rk2(2e-3));
  DynamicState s = model.make_state(model.vessel_kinematics(Pose{}));
  model.initialize(s, dt);
  // The vessel surges at 1 m/s away from line 2's anchor (at 120 degrees): its fairleads move
  // with it, so line 1's detached fairlead starts with the vessel's velocity.
  const Vec3 v(-std::cos(2.0944), -std::sin(2.0944), 0.0);
  DynamicState before;
  double tension_before = 0.0;
  for (int k = 1; k <= 500 && s.failures.size() < 2; ++k) {
    CoupledKinematics next = model.vessel_kinematics(Pose{});
    for (std::size_t c = 0; c < next.positions.size(); ++c) {
      next.positions[c] += v * (k * dt);
      next.velocities[c] = v;
    }
    tension_before = s.results().node_forces[1].front().norm();
    before = s;
    model.step(s, next, dt);
    for (std::size_t j = before.failures.size(); j < s.failures.size(); ++j) {
      const FailureEvent& e = s.failures[j];
      if (e.failure == 0) {
        // Line 1's fairlead: the free end where the vessel point was, at its velocity.
        EXPECT_NEAR(e.time, 0.3, 1e-12);
        EXPECT_TRUE(e.end_b);
        EXPECT_EQ(s.results().node_velocities[0].back(), v);
        EXPECT_EQ(s.results().node_positions[0].back(), next.positions[0]);
        EXPECT_EQ(s.line_ends[0][1], 6);  // the first free end, after the six points
      } else {
        // Line 2's anchor, found at the first step whose tension reached the limit (the surge's
        // start pulls it up within 0.3 s).
        EXPECT_EQ(e.failure, 1);
        EXPECT_EQ(e.line, 1);
        EXPECT_FALSE(e.end_b);
        EXPECT_GE(e.tension, sys.failures[1].tension);
        EXPECT_LT(tension_before, sys.failures[1].tension);
        EXPECT_EQ(s.line_ends[1][0], 7);
        EXPECT_EQ(s.results().node_velocities[1].front(), Vec3::Zero());  // the anchor did not move
      }
    }
  }
  ASSERT_EQ(s.failures.size(), 2u);
  // A copy taken before the second failure continues bit for bit through it.
  ASSERT_EQ(before.failures.size(), 1u);
  CoupledKinematics next = model.vessel_kinematics(Pose{});
  next.positions = s.coupled.positions;
  next.velocities = s.coupled.velocities;
  model.step(before, next, dt);
  EXPECT_EQ(before.failures, s.failures);
  EXPECT_EQ(before.x, s.x);
  // Stepping on: the anchor that let go carries no line.
  EXPECT_EQ(s.results().point_forces[2], Vec3::Zero());
}

TEST(LineFailure, RefusedWhereTheModelCannotDetach) {
  DynamicsOptions genalpha = rk2(1e-3);
  genalpha.scheme = TimeScheme::GenAlpha;
  EXPECT_THROW(DynamicModel(hanging_chain(), genalpha), InputError);
  // Events that do not fit the model.
  const DynamicModel model(hanging_chain(), rk2(1e-3));
  DynamicState s = model.make_state({});
  s.failures.push_back(FailureEvent{0, 0, false, 0.1, 1.0});  // end A is not at point 1
  EXPECT_THROW(model.attach_line_ends(s), InputError);
  s.failures[0] = FailureEvent{1, 0, true, 0.1, 1.0};  // no failure 2
  EXPECT_THROW(model.attach_line_ends(s), InputError);
}

}  // namespace
}  // namespace moorsim
