// Bending stiffness of the lumped-mass model against Euler-Bernoulli beam theory (cantilever under
// its own weight, simply supported beam: static deflection and first natural frequency at N = 50)
// and the static state of the Lowe and Langley (2006) flexible jumper
// (../shared/validation/lowe-langley-2006, README: end forces within 0.2 kN).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "../support/csv.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"

namespace moorsim {
namespace {

using Vec3 = Eigen::Vector3d;

// A horizontal beam of length 10 m at z = -10 m in air (no water: no buoyancy or added mass),
// end A on a fixed point at x = 0, end B at x = L on a fixed point (simply supported) or a free
// massless point (cantilever, end A clamped along +x).
constexpr double kLength = 10.0, kMass = 100.0, kEI = 1e7, kGravity = 9.80665;

System beam(bool cantilever, int segments, double ea) {
  System s;
  s.environment.depth = 1000.0;
  s.environment.water_density = 0.0;
  s.environment.gravity = kGravity;
  LineType t;
  t.name = "beam";
  t.diameter = 0.05;
  t.mass_per_length = kMass;
  t.axial_stiffness = ea;
  t.internal_damping = -0.5;  // damps the axial modes only
  t.bending_stiffness = kEI;
  s.line_types.push_back(t);
  Point a;
  a.id = 1;
  a.position = {0, 0, -10};
  Point b;
  b.id = 2;
  b.kind = cantilever ? PointKind::Free : PointKind::Fixed;
  // The cantilever's tip starts slightly beyond L: the static solve then starts (and stays) on the
  // taut side of the tension-only axial law (the beam is in slight tension everywhere at rest).
  b.position = {cantilever ? kLength * (1.0 + 1e-5) : kLength, 0, -10};
  s.points = {a, b};
  Line l;
  l.id = 1;
  l.unstretched_length = kLength;
  l.anchor = 0;
  l.fairlead = 1;
  l.segments = segments;
  if (cantilever) {
    l.end_a.condition = EndCondition::Clamped;
    l.end_a.direction = Vec3::UnitX();
  }
  s.lines.push_back(l);
  return s;
}

// Deflection (downward, m) of the node nearest x.
double deflection_at(const DynamicState& s, double x) {
  const auto& r = s.results().node_positions[0];
  std::size_t best = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (std::abs(r[i].x() - x) < std::abs(r[best].x() - x)) best = i;
  }
  return -10.0 - r[best].z();
}

// Period of the free vibration of the node nearest x about its static position, from a start at
// rest on the straight line (gravity then excites mostly the first mode): mean spacing of the
// upward crossings of the static deflection over `periods` expected periods, RK4.
double vibration_period(const DynamicModel& model, double x, double static_deflection,
                        double expected_period, int periods) {
  DynamicState s = model.make_state(CoupledKinematics{});
  // Start straight and at rest between the ends (the catenary start of make_state sags).
  const auto& line = model.lines()[0];
  const Vec3 ra = model.system().points[0].position, rb = model.system().points[1].position;
  for (int i = 1; i < line.segments; ++i)
    s.x.segment<3>(line.offset + 3 * (i - 1)) = ra + (rb - ra) * (double(i) / line.segments);
  model.evaluate(s);
  const double dtc = expected_period / 400.0;
  // Upward crossings with hysteresis: a crossing counts once the motion went below half the
  // amplitude (the static deflection) since the last one, so the ripple of the higher modes near
  // a crossing is not counted.
  std::vector<double> crossings;
  double previous = deflection_at(s, x) - static_deflection;
  bool armed = true;
  while (s.time < periods * expected_period) {
    model.step(s, CoupledKinematics{}, dtc);
    const double now = deflection_at(s, x) - static_deflection;
    if (now < -0.5 * static_deflection) armed = true;
    if (armed && previous < 0.0 && now >= 0.0) {
      crossings.push_back(s.time - dtc * now / (now - previous));
      armed = false;
    }
    previous = now;
  }
  EXPECT_GE(crossings.size(), 3u);
  if (crossings.size() < 2) return 0.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(BeamValidation, CantileverUnderItsOwnWeight) {
  const int n = 50;
  DynamicsOptions opt;
  opt.scheme = TimeScheme::RK4;
  const DynamicModel model(beam(true, n, 1e9), opt);
  opt.time_step = 0.8 * model.stable_step_estimate();
  const DynamicModel stepped(beam(true, n, 1e9), opt);
  DynamicState s = stepped.make_state(CoupledKinematics{});
  const LumpedMassStaticsSummary st = stepped.solve_static(s);
  ASSERT_TRUE(st.converged()) << st.message;
  const double w = kMass * kGravity;
  const double tip_theory = w * std::pow(kLength, 4) / (8.0 * kEI);
  const double tip = deflection_at(s, kLength);
  EXPECT_NEAR(tip, tip_theory, 0.02 * tip_theory);
  // The root moment (eq. 33) carries the whole beam's weight times half its length.
  const double root_theory = w * kLength * kLength / 2.0;
  EXPECT_NEAR(s.results().node_moments[0][0].norm(), root_theory, 0.02 * root_theory);
  std::printf(
      "cantilever N=%d: tip %.6f m (theory %.6f, %+.3f%%), root moment %.1f N m (theory "
      "%.1f, %+.3f%%)\n",
      n, tip, tip_theory, 100.0 * (tip / tip_theory - 1.0), s.results().node_moments[0][0].norm(),
      root_theory, 100.0 * (s.results().node_moments[0][0].norm() / root_theory - 1.0));
  // First natural frequency: (1.8751^2 / 2 pi) sqrt(EI / (m L^4)).
  const double beta = 1.87510407;
  const double f_theory =
      beta * beta / (2.0 * std::numbers::pi) * std::sqrt(kEI / (kMass * std::pow(kLength, 4)));
  const double period = vibration_period(stepped, kLength, tip, 1.0 / f_theory, 4);
  const double f = 1.0 / period;
  EXPECT_NEAR(f, f_theory, 0.02 * f_theory);
  std::printf("cantilever N=%d: first frequency %.5f Hz (theory %.5f, %+.3f%%)\n", n, f, f_theory,
              100.0 * (f / f_theory - 1.0));
}

TEST(BeamValidation, SimplySupportedBeamUnderItsOwnWeight) {
  const int n = 50;
  // EA small enough that the membrane tension of the sagging beam (fixed supports) stays below
  // 0.05% of the bending response, large enough that the axial stretch is negligible.
  const double ea = 1e8;
  DynamicsOptions opt;
  opt.scheme = TimeScheme::RK4;
  const DynamicModel probe(beam(false, n, ea), opt);
  opt.time_step = 0.8 * probe.stable_step_estimate();
  const DynamicModel model(beam(false, n, ea), opt);
  DynamicState s = model.make_state(CoupledKinematics{});
  const LumpedMassStaticsSummary st = model.solve_static(s);
  ASSERT_TRUE(st.converged()) << st.message;
  const double w = kMass * kGravity;
  const double mid_theory = 5.0 * w * std::pow(kLength, 4) / (384.0 * kEI);
  const double mid = deflection_at(s, kLength / 2);
  EXPECT_NEAR(mid, mid_theory, 0.02 * mid_theory);
  EXPECT_EQ(s.results().node_moments[0].front().norm(), 0.0);  // pinned
  EXPECT_EQ(s.results().node_moments[0].back().norm(), 0.0);
  const double mmax_theory = w * kLength * kLength / 8.0;
  EXPECT_NEAR(s.results().node_moments[0][static_cast<std::size_t>(n / 2)].norm(), mmax_theory,
              0.02 * mmax_theory);
  std::printf("simply supported N=%d: midspan %.6f m (theory %.6f, %+.3f%%)\n", n, mid, mid_theory,
              100.0 * (mid / mid_theory - 1.0));
  const double f_theory = std::numbers::pi / (2.0 * kLength * kLength) * std::sqrt(kEI / kMass);
  const double f = 1.0 / vibration_period(model, kLength / 2, mid, 1.0 / f_theory, 4);
  EXPECT_NEAR(f, f_theory, 0.02 * f_theory);
  std::printf("simply supported N=%d: first frequency %.5f Hz (theory %.5f, %+.3f%%)\n", n, f,
              f_theory, 100.0 * (f / f_theory - 1.0));
}

TEST(LoweLangleyValidation, StaticEndForces) {
  const Deck deck = read_deck(testing::shared_path("validation/lowe-langley-2006/line.txt"));
  ASSERT_EQ(deck.system.line_types[0].bending_stiffness, 120.8e3);
  EXPECT_EQ(deck.dynamics.initial_condition, InitialCondition::Static);  // ICgenDynamic 0
  const DynamicModel model(deck.system, deck.dynamics);
  DynamicState s = model.make_state(model.vessel_kinematics(Pose{}));
  const InitialConditionSummary ic = model.initialize(s, model.mooring_step());  // no run follows
  ASSERT_TRUE(ic.converged()) << ic.message;
  const int top = deck.system.point_index(2);
  ASSERT_GE(top, 0);
  // README: the force each end exerts on the line (end node included), kN.
  const Vec3 top_ref(11.40, 0.0, 45.71), bottom_ref(-11.40, 0.0, 24.04);
  const Vec3 top_force = -1e-3 * s.results().point_forces[static_cast<std::size_t>(top)];
  const Vec3 bottom_force = -1e-3 * s.results().node_forces[0].front();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(top_force[k], top_ref[k], 0.2) << k;
    EXPECT_NEAR(bottom_force[k], bottom_ref[k], 0.2) << k;
  }
  std::printf("Lowe-Langley static: top (%.3f, %.3f, %.3f) kN, bottom (%.3f, %.3f, %.3f) kN\n",
              top_force.x(), top_force.y(), top_force.z(), bottom_force.x(), bottom_force.y(),
              bottom_force.z());
}

}  // namespace
}  // namespace moorsim
