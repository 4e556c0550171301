// The module interface with bending stiffness: constraint states z (the spline coefficients of eq.
// 34), the root bending moment (eq. 33) and the moment a clamped end passes to its vessel point.
#include <gtest/gtest.h>

#include <memory>

#include "moorsim/module.hpp"

namespace moorsim::module {
namespace {

using Vec3 = Eigen::Vector3d;

// A 60 m vertical riser (EI 2e5 N m^2) from an anchor clamped upward on the seabed (end A) to a
// vessel point (end B, pinned or clamped vertically), the vessel offset 3 m in surge.
std::shared_ptr<const DynamicModel> riser(bool clamp_top) {
  System s;
  s.environment.depth = 60.0;
  LineType t;
  t.name = "riser";
  t.diameter = 0.3;
  t.mass_per_length = 120.0;
  t.axial_stiffness = 2e9;
  t.internal_damping = -0.5;
  t.drag_normal = 1.2;
  t.added_mass_normal = 1.0;
  t.bending_stiffness = 2e5;
  s.line_types.push_back(t);
  Point a;
  a.id = 1;
  a.position = {0, 0, -60};
  Point b;
  b.id = 2;
  b.kind = PointKind::Vessel;
  b.position = {0, 0, -1};
  s.points = {a, b};
  Line l;
  l.id = 1;
  l.unstretched_length = 58.9;
  l.anchor = 0;
  l.fairlead = 1;
  l.segments = 30;
  l.end_a.condition = EndCondition::Clamped;
  l.end_a.direction = Vec3::UnitZ();
  if (clamp_top) {
    l.end_b.condition = EndCondition::Clamped;
    l.end_b.direction = Vec3::UnitZ();
  }
  s.lines.push_back(l);
  DynamicsOptions o;
  o.time_step = 2e-4;
  o.initial_condition = InitialCondition::Static;
  return std::make_shared<const DynamicModel>(s, o);
}

struct Riser {
  Parameters p;
  Inputs u;
  ContinuousStates x;
  ConstraintStates z;
  OtherStates other;
  Outputs y;
  InitOutput info;
  explicit Riser(bool clamp_top) {
    InitInput in;
    in.model = riser(clamp_top);
    Pose pose;
    pose.translation.x() = 3.0;
    in.coupled = in.model->vessel_kinematics(pose);
    in.options.coupling_step = 0.01;
    init(in, p, u, x, z, other, y, info);
  }
};

void expect_spline_through_nodes(const ConstraintStates& z, const Outputs& y) {
  ASSERT_EQ(z.splines.size(), 1u);
  const auto& r = y.node_positions[0];
  ASSERT_EQ(z.splines[0].size(), r.size() - 1);
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const SplineElement& e = z.splines[0][i];
    const double h = (r[i + 1] - r[i]).norm();
    EXPECT_LT((e.a - r[i]).norm(), 1e-12);
    EXPECT_LT((e.a + e.b * h + e.c * h * h + e.d * h * h * h - r[i + 1]).norm(), 1e-9) << i;
  }
}

TEST(ModuleBending, ConstraintStatesAreTheSplineThroughTheNodes) {
  Riser m(true);
  EXPECT_TRUE(m.info.initial.converged) << m.info.initial.message;
  expect_spline_through_nodes(m.z, m.y);
  // A step returns z at the new time, consistent with the new x.
  const Inputs u1 = m.u;
  const Inputs inputs[] = {m.u, u1};
  const double times[] = {0.0, 0.01};
  update_states(0.0, 0, inputs, times, m.p, m.x, m.z, m.other);
  calc_output(0.01, u1, m.p, m.x, m.z, m.other, m.y);
  expect_spline_through_nodes(m.z, m.y);
}

TEST(ModuleBending, ClampedEndsPassTheirMomentToThePoint) {
  const Riser clamped(true), pinned(false);
  // The offset riser bends at both clamped ends; the root moment is eq. 33's output.
  const double root = clamped.y.root_moments[0].norm();
  EXPECT_GT(root, 100.0);
  EXPECT_LT(std::abs(clamped.y.root_moments[0].dot(Vec3::UnitZ())), 1e-9 * root);
  ASSERT_EQ(clamped.y.coupled_moments.size(), 1u);
  const Vec3 top = clamped.y.coupled_moments[0];
  EXPECT_GT(top.norm(), 100.0);
  EXPECT_EQ(top, -clamped.other.work.node_moments[0].back());
  // Offset in +x: the riser leans toward +x, and the moment turns the vessel about y.
  EXPECT_GT(std::abs(top.y()), 0.99 * top.norm());
  // A pinned top carries none.
  EXPECT_EQ(pinned.y.coupled_moments[0].norm(), 0.0);
  EXPECT_GT(pinned.y.root_moments[0].norm(), 100.0);
}

}  // namespace
}  // namespace moorsim::module
