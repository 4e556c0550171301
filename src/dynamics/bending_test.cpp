// Unit tests of the spline curvature and bending forces (src/dynamics/bending.cpp) and of their
// use in the lumped-mass model.
#include "bending.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "moorsim/dynamics.hpp"

namespace moorsim {
namespace {

using Vec3 = Eigen::Vector3d;

struct Work {
  explicit Work(std::size_t n)
      : second(n), slope(n), chord(n), sweep(n), f(n, Vec3::Zero()), m(n, Vec3::Zero()) {}
  std::vector<Vec3> second, slope;
  std::vector<double> chord, sweep;
  std::vector<Vec3> f, m;
  detail::SplineWork spans() { return {second, slope, chord, sweep}; }
};

std::vector<Vec3> arc(double radius, double angle, int segments) {
  std::vector<Vec3> r;
  for (int i = 0; i <= segments; ++i) {
    const double a = angle * i / segments;
    r.emplace_back(radius * std::sin(a), radius * (1.0 - std::cos(a)), 0.0);
  }
  return r;
}

TEST(Bending, ClampedArcHasTheCircleCurvatureAtEveryNode) {
  const double radius = 10.0, angle = std::numbers::pi / 2;
  const int n = 40;
  const auto r = arc(radius, angle, n);
  detail::SplineEnds ends;
  ends.clamped_a = ends.clamped_b = true;
  ends.tangent_a = Vec3::UnitX();
  ends.tangent_b = Vec3::UnitY();
  Work w(n + 1);
  auto spans = w.spans();
  const double ei = 2.0;
  detail::add_bending_forces(ei, r, ends, spans, w.f, w.m);
  for (int i = 0; i <= n; ++i) {
    // Counter-clockwise in the x-y plane: the moment is about +z, EI / R.
    EXPECT_NEAR(w.m[static_cast<std::size_t>(i)].z(), ei / radius, 2e-3 * ei / radius) << i;
    EXPECT_NEAR(w.m[static_cast<std::size_t>(i)].head<2>().norm(), 0.0, 1e-12);
  }
}

TEST(Bending, PinnedEndsCarryNoMoment) {
  const auto r = arc(10.0, 1.0, 20);
  Work w(21);
  auto spans = w.spans();
  detail::add_bending_forces(3.0, r, {}, spans, w.f, w.m);
  EXPECT_EQ(w.m.front().norm(), 0.0);
  EXPECT_EQ(w.m.back().norm(), 0.0);
  // Away from the ends the natural spline's curvature approaches the circle's.
  EXPECT_NEAR(w.m[10].z(), 3.0 / 10.0, 0.01 * 3.0 / 10.0);
}

TEST(Bending, SplineInterpolatesTheNodesWithContinuousSlopes) {
  std::vector<Vec3> r;
  for (int i = 0; i <= 12; ++i)
    r.emplace_back(i * 1.0, std::sin(0.5 * i), 0.1 * i * i);
  detail::SplineEnds ends;
  ends.clamped_a = true;
  ends.tangent_a = Vec3(1, 1, 0).normalized();
  Work w(r.size());
  auto spans = w.spans();
  detail::spline_through(r, ends, spans);
  for (int i = 0; i < 12; ++i) {
    Vec3 a, b, c, d;
    detail::spline_coefficients(r, spans, i, a, b, c, d);
    const double h = w.chord[static_cast<std::size_t>(i)];
    EXPECT_LT((a + b * h + c * h * h + d * h * h * h - r[static_cast<std::size_t>(i) + 1]).norm(),
              1e-12);
    // eq. 23: the slope at the end of element i equals the slope at the start of element i+1.
    EXPECT_LT((b + 2.0 * c * h + 3.0 * d * h * h - w.slope[static_cast<std::size_t>(i) + 1]).norm(),
              1e-11);
    // Second derivatives continuous too (a cubic spline).
    EXPECT_LT((2.0 * c + 6.0 * d * h - w.second[static_cast<std::size_t>(i) + 1]).norm(), 1e-11);
  }
  EXPECT_LT((w.slope[0] - ends.tangent_a).norm(), 1e-14);
}

TEST(Bending, StraightLineHasNoBendingForce) {
  std::vector<Vec3> r;
  for (int i = 0; i <= 10; ++i)
    r.emplace_back(Vec3(1, 2, 3) + i * Vec3(0.3, -0.2, 0.9) * (1.0 + 0.01 * (i % 3)));
  Work w(r.size());
  auto spans = w.spans();
  detail::add_bending_forces(1e6, r, {}, spans, w.f, w.m);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_LT(w.f[i].norm(), 1e-6) << i;
    EXPECT_LT(w.m[i].norm(), 1e-6) << i;
  }
}

TEST(Bending, ForcesSumToZeroAndTurnWithTheLine) {
  std::vector<Vec3> r;
  for (int i = 0; i <= 15; ++i)
    r.emplace_back(i * 0.7, 0.3 * std::sin(0.8 * i), 0.2 * std::cos(0.5 * i));
  detail::SplineEnds ends;
  ends.clamped_a = true;
  ends.tangent_a = Vec3(1, 0.2, 0).normalized();
  Work w(r.size());
  auto spans = w.spans();
  detail::add_bending_forces(50.0, r, ends, spans, w.f, w.m);
  Vec3 sum = Vec3::Zero();
  double scale = 0.0;
  for (const Vec3& f : w.f) {
    sum += f;
    scale = std::max(scale, f.norm());
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(sum.norm(), 1e-12 * scale * 16);
  // Rotated line, rotated clamp: rotated forces.
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.7, Vec3(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  std::vector<Vec3> rr;
  for (const Vec3& p : r)
    rr.push_back(rot * p + Vec3(5, -3, 2));
  ends.tangent_a = rot * ends.tangent_a;
  Work w2(r.size());
  auto spans2 = w2.spans();
  detail::add_bending_forces(50.0, rr, ends, spans2, w2.f, w2.m);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_LT((w2.f[i] - rot * w.f[i]).norm(), 1e-9 * scale) << i;
    EXPECT_LT((w2.m[i] - rot * w.m[i]).norm(), 1e-9 * scale) << i;
  }
}

TEST(Bending, ZeroStiffnessAddsNothing) {
  const auto r = arc(5.0, 2.0, 10);
  Work w(r.size());
  auto spans = w.spans();
  detail::add_bending_forces(0.0, r, {}, spans, w.f, w.m);
  for (const Vec3& f : w.f)
    EXPECT_EQ(f.norm(), 0.0);
}

// A small two-line system with a free point: the bending switch and EI = 0 both give the cable
// model exactly.
System sample_system(double ei) {
  System s;
  s.environment.depth = 100.0;
  LineType t;
  t.name = "t";
  t.diameter = 0.1;
  t.mass_per_length = 20.0;
  t.axial_stiffness = 1e7;
  t.drag_normal = 1.2;
  t.added_mass_normal = 1.0;
  t.bending_stiffness = ei;
  s.line_types.push_back(t);
  Point a;
  a.id = 1;
  a.position = {-60, 0, -100};
  Point b;
  b.id = 2;
  b.kind = PointKind::Free;
  b.position = {0, 0, -50};
  b.mass = 100;
  Point c;
  c.id = 3;
  c.kind = PointKind::Vessel;
  c.position = {50, 10, -5};
  s.points = {a, b, c};
  Line l1;
  l1.id = 1;
  l1.unstretched_length = 85;
  l1.anchor = 0;
  l1.fairlead = 1;
  l1.segments = 12;
  Line l2 = l1;
  l2.id = 2;
  l2.unstretched_length = 75;
  l2.anchor = 1;
  l2.fairlead = 2;
  s.lines = {l1, l2};
  return s;
}

TEST(Bending, SwitchedOffOrZeroStiffnessEqualsTheCableModel) {
  DynamicsOptions off;
  off.bending = false;
  const DynamicModel cable(sample_system(0.0), DynamicsOptions{});
  const DynamicModel switched_off(sample_system(1e5), off);
  const DynamicModel bending(sample_system(1e5), DynamicsOptions{});
  const CoupledKinematics k = cable.vessel_kinematics(Pose{});
  DynamicState s0 = cable.make_state(k), s1 = switched_off.make_state(k),
               s2 = bending.make_state(k);
  s0.x += Eigen::VectorXd::LinSpaced(s0.x.size(), -0.5, 0.5);
  Eigen::VectorXd d0, d1, d2;
  cable.state_derivative(0.0, s0.x, k, d0, s0);
  switched_off.state_derivative(0.0, s0.x, k, d1, s1);
  bending.state_derivative(0.0, s0.x, k, d2, s2);
  EXPECT_EQ((d0 - d1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT((d0 - d2).cwiseAbs().maxCoeff(), 1e-6);  // bending does act when on
  for (const auto& line : s1.results().node_moments) {
    for (const Vec3& m : line)
      EXPECT_EQ(m.norm(), 0.0);
  }
}

// The derivative DynamicModel::evaluate() leaves for the first stage of the next explicit step is
// that of the vessel orientation it was made with: a step after the orientation changed (same
// state, time, positions and velocities) equals a step from a fresh evaluation with the new one.
TEST(Bending, AStepAfterTheOrientationChangedStartsFromTheNewOrientation) {
  System sys = sample_system(1e5);
  sys.lines[1].end_b.condition = EndCondition::Clamped;
  sys.lines[1].end_b.direction = Vec3::UnitZ();  // vessel frame
  DynamicsOptions options;
  options.scheme = TimeScheme::RK2;
  options.time_step = 1e-4;
  const DynamicModel model(sys, options);
  const CoupledKinematics level = model.vessel_kinematics(Pose{});
  Pose rolled;
  rolled.rotation = Vec3(0.2, 0.0, 0.0);
  CoupledKinematics turned = level;
  turned.orientations = model.vessel_kinematics(rolled).orientations;
  DynamicState cached = model.make_state(level);  // evaluated with the level vessel
  DynamicState fresh = cached;
  cached.coupled = turned;
  fresh.coupled = turned;
  model.evaluate(fresh);
  model.step(cached, turned, 1e-3);
  model.step(fresh, turned, 1e-3);
  EXPECT_EQ((cached.x - fresh.x).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace moorsim
