// The VIV lift and its synchronization model (docs/theory.md, "Vortex-induced vibration";
// src/dynamics/viv.hpp) against their closed forms, and how the lumped-mass model carries them: the
// phases in x, held in dynamic relaxation, refused where they are not modelled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "dynamics/viv.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "moorsim/force_jacobian.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
// Closed forms evaluated in a different order of operations: a few roundings of the force and
// frequency (1e-12 relative).
constexpr double kRoundoff = 1e-12;

// A straight line of `segments` along x between two fixed points 10 m apart at z = -20 m in 50 m of
// water (unstretched 9.99 m, so slightly taut), in a uniform current of `speed` m/s along +z
// (across the line): the VIV line type of r-test md_VIV, made neutrally buoyant so that the line
// starts straight.
System viv_line(double lift_coefficient, int segments = 4, double speed = 0.2) {
  LineType t;
  t.name = "cable";
  t.diameter = 0.024;
  t.mass_per_length = 1000.0 * kPi * t.diameter * t.diameter / 4.0;
  t.axial_stiffness = 6.66e5;
  t.internal_damping = -1.0;
  t.drag_normal = 1.2;
  t.added_mass_normal = 2.0;
  t.drag_axial = 0.08;
  t.added_mass_axial = 0.08;
  t.lift_coefficient = lift_coefficient;
  System s = testing::fixed_line_system(t, Vec3(0.0, 0.0, -20.0), Vec3(10.0, 0.0, -20.0), 9.99,
                                        segments, 50.0);
  s.environment.water_density = 1000.0;
  s.environment.current = {{0.0, Vec3(0.0, 0.0, speed)}};
  return s;
}

DynamicsOptions rk4(double dt = 1e-4) {
  DynamicsOptions o;
  o.time_step = dt;
  o.scheme = TimeScheme::RK4;
  o.ic_max_time = 1.0;
  o.ic_check_interval = 0.5;
  o.ic_drag_scale = 1.0;
  return o;
}

// The lift's cosine and sine (phase_cos_sin, its own series after a reduction by pi / 2) within
// 4e-16 of the library's over phases from -1e4 to 1e4 rad (a run of hours at a few Hz), every
// quadrant and the reduction's boundaries included.
TEST(Viv, PhaseCosineAndSineAgreeWithTheLibrary) {
  constexpr double kSeriesRoundoff = 4e-16;  // a few roundings of values of order 1
  double worst = 0.0;
  const auto check = [&](double phase) {
    double c = 0.0, s = 0.0;
    detail::phase_cos_sin(phase, c, s);
    worst = std::max({worst, std::abs(c - std::cos(phase)), std::abs(s - std::sin(phase))});
  };
  for (int k = -40000; k <= 40000; ++k)
    check(k * 0.25001);
  for (int q = -8; q <= 8; ++q) {
    for (const double off : {-1e-9, 0.0, 1e-9})
      check(q * kPi / 4.0 + off);
  }
  EXPECT_LT(worst, kSeriesRoundoff);
  std::printf("phase_cos_sin: largest difference from std::cos, std::sin %.3g\n", worst);
}

// (V3)-(V5) for a harmonic cross-flow motion at the centre frequency omega_c = 2 pi cF U / D: its
// velocity's phase is recovered exactly, and the phase rate is 2 pi (cF + dF sin(phi_y - phi)) U /
// D for every pair of phases.
TEST(Viv, PhaseRateOfAHarmonicCrossFlowMotion) {
  const double diameter = 0.024, centre = 0.18, range = 0.08;
  const detail::VivLine d{0.0, 2.0 * kPi * centre / diameter, 2.0 * kPi * range / diameter};
  const double speed = 0.2, amplitude = 0.012;
  const double omega = 2.0 * kPi * centre * speed / diameter;
  const Vec3 y = Vec3(1.0, -2.0, 0.5).normalized();
  for (const double psi : {0.0, 0.4, 1.9, -2.7, 3.1}) {
    for (const double phi : {0.0, 1.0, -1.3, 2.5, 40.0}) {
      detail::VivLift lift;
      lift.across = speed * y;
      lift.speed = speed;
      lift.cos_phase = std::cos(phi);
      lift.sin_phase = std::sin(phi);
      const Vec3 v = amplitude * omega * std::cos(psi) * y;
      const Vec3 a = -amplitude * omega * omega * std::sin(psi) * y + Vec3(0.0, 0.0, 3.0).cross(y);
      const double expected = 2.0 * kPi * (centre + range * std::sin(psi - phi)) * speed / diameter;
      EXPECT_NEAR(detail::viv_phase_rate(d, lift, v, a), expected, kRoundoff * expected)
          << "psi " << psi << ", phi " << phi;
    }
  }
  // A node at rest sheds at the range's centre.
  detail::VivLift still;
  still.across = speed * y;
  still.speed = speed;
  EXPECT_DOUBLE_EQ(detail::viv_phase_rate(d, still, Vec3::Zero(), Vec3::Zero()), omega);
}

// (V1)-(V2) and (V3)-(V5) through the force routine at rest: the lift on every interior node is
// 1/2 rho D Cl l U^2 cos(phi) across both the line and the flow (-y here), the acceleration differs
// from the plain line's by the lift over the node's transverse mass, and with the node at rest its
// cross-flow acceleration is the lift's, so phi_y = -pi/2 sign(cos phi) and the phase runs at
// 2 pi (cF - dF |cos phi|) U / D. The end nodes feel no lift.
TEST(Viv, LiftAndPhaseRateOfANodeAtRest) {
  const int segments = 4;
  const double speed = 0.2, cl = 0.7;
  const DynamicModel plain(viv_line(0.0, segments, speed), rk4());
  const DynamicModel viv(viv_line(cl, segments, speed), rk4());
  ASSERT_EQ(viv.state_size(), plain.state_size() + segments - 1);
  const DynamicModel::LineData& d = viv.lines()[0];
  EXPECT_EQ(d.viv_offset, plain.state_size());
  DynamicState ps = plain.make_state({});
  DynamicState vs = viv.make_state({});
  const double rho = 1000.0, diameter = 0.024, l0 = 9.99 / segments;
  const double area = kPi * diameter * diameter / 4.0;
  const double transverse_mass = rho * area * l0 + rho * area * l0 * 2.0;  // m + Ca rho A, Ca 2
  const double centre = 0.18, range = 0.08;
  for (const double phi : {0.0, 1.0, 2.2, -0.6}) {
    SCOPED_TRACE(phi);
    Eigen::VectorXd x = vs.x, dv, dp;
    x.segment(d.viv_offset, segments - 1).setConstant(phi);
    viv.state_derivative(0.0, x, vs.coupled, dv, vs);
    plain.state_derivative(0.0, ps.x, ps.coupled, dp, ps);
    // The straight line's nodes are at rest with tangent x: the relative flow U e_z is all across.
    const double lift = 0.5 * rho * diameter * cl * l0 * speed * speed * std::cos(phi);
    for (int i = 1; i < segments; ++i) {
      const Eigen::Index acc = d.offset + 3 * (segments - 1) + 3 * (i - 1);
      const Vec3 change = dv.segment<3>(acc) - dp.segment<3>(acc);
      EXPECT_NEAR(change.y(), -lift / transverse_mass, kRoundoff * std::abs(lift) / transverse_mass)
          << "node " << i;
      EXPECT_NEAR(change.x(), 0.0, kRoundoff);
      EXPECT_NEAR(change.z(), 0.0, kRoundoff);
      const double rate = 2.0 * kPi * (centre - range * std::abs(std::cos(phi))) * speed / diameter;
      EXPECT_NEAR(dv[d.viv_offset + i - 1], rate, kRoundoff * rate) << "node " << i;
    }
    // The end nodes (at the fixed points) carry no lift: the point forces are the plain line's.
    for (const std::size_t k : {std::size_t{0}, std::size_t{1}})
      EXPECT_LT((vs.results().point_forces[k] - ps.results().point_forces[k]).norm(), 1e-12);
  }
}

// Dynamic relaxation runs without the lift and holds the phases (MoorDyn's IC generation): the
// relaxed nodes are the plain line's bit for bit and every phase starts the run at 0. The run then
// moves the line across the flow, and a copy of a VIV state steps as the original bit for bit.
TEST(Viv, RelaxationHoldsTheLiftAndACopySteps) {
  const DynamicModel plain(viv_line(0.0, 6), rk4());
  const DynamicModel viv(viv_line(0.7, 6), rk4());
  DynamicState ps = plain.make_state({});
  DynamicState vs = viv.make_state({});
  plain.relax(ps, 1e-3);
  viv.relax(vs, 1e-3);
  const DynamicModel::LineData& d = viv.lines()[0];
  ASSERT_EQ(ps.x.size(), d.viv_offset);
  EXPECT_EQ(vs.x.head(ps.x.size()), ps.x);
  EXPECT_TRUE(vs.x.segment(d.viv_offset, 5).isZero(0.0));
  for (int k = 0; k < 200; ++k) {
    plain.step(ps, ps.coupled, 1e-3);
    viv.step(vs, vs.coupled, 1e-3);
  }
  // After 0.2 s the lift (0.34 N/m at phase 0) has pushed the middle node across (-y); the plain
  // line stays in its plane.
  EXPECT_LT(vs.results().node_positions[0][3].y(), -1e-4);
  EXPECT_EQ(ps.results().node_positions[0][3].y(), 0.0);
  EXPECT_TRUE((vs.x.segment(d.viv_offset, 5).array() > 0.0).all());
  DynamicState copy = vs;
  for (int k = 0; k < 5; ++k) {
    viv.step(vs, vs.coupled, 1e-3);
    viv.step(copy, copy.coupled, 1e-3);
  }
  EXPECT_EQ(copy.x, vs.x);
}

// What does not model the lift refuses it, naming the line: GenAlpha, the force Jacobian (modes and
// linearization); and a line type's VIV values are checked.
TEST(Viv, RefusedWhereNotModelledAndBadValues) {
  DynamicsOptions genalpha = rk4();
  genalpha.scheme = TimeScheme::GenAlpha;
  try {
    const DynamicModel m(viv_line(0.7), genalpha);
    ADD_FAILURE() << "GenAlpha accepted a VIV line";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 1: a line type with a VIV lift coefficient Cl needs "
                                         "an explicit time scheme"),
              std::string::npos)
        << e.what();
  }
  const DynamicModel viv(viv_line(0.7), rk4());
  DynamicState s = viv.make_state({});
  try {
    (void)viv.force_jacobian(s);
    ADD_FAILURE() << "the Jacobian accepted a VIV line";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 1: the linearization does not cover line types with "
                                         "a VIV lift coefficient Cl yet"),
              std::string::npos)
        << e.what();
  }
  const auto message = [](LineType t) {
    try {
      t.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  LineType t = viv_line(0.7).line_types[0];
  EXPECT_EQ(message(t), "");
  t.lift_coefficient = -0.1;
  EXPECT_EQ(message(t),
            "line type 'cable': lift coefficient Cl must be non-negative and finite, "
            "got -0.1");
  t.lift_coefficient = 0.7;
  t.viv_frequency_range = 0.18;
  EXPECT_EQ(message(t),
            "line type 'cable': the VIV frequency range dF must be below its centre cF 0.18 (the "
            "shedding frequency (cF +- dF) U / D must stay positive), got 0.18");
  t.viv_frequency_range = 0.08;
  t.viv_frequency_center = 0.0;
  EXPECT_EQ(message(t),
            "line type 'cable': VIV frequency centre cF must be positive and finite, got 0");
  t.viv_frequency_center = 0.18;
  t.diameter = 0.0;
  EXPECT_EQ(message(t),
            "line type 'cable': a VIV lift coefficient Cl needs a positive diameter (the "
            "lift and the shedding frequency scale with it)");
}

}  // namespace
}  // namespace moorsim
