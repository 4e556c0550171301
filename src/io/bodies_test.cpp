// Bodies and rods (issue 18): the MoorDyn v2 decks' BODIES, ROD TYPES, RODS and EXTERNAL LOADS as
// read, and the dynamics against closed forms (docs/theory.md, "Rigid bodies" and "Rods").
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/waves.hpp"
#include "support/csv.hpp"
#include "support/pattern.hpp"

namespace moorsim {
namespace {

const std::string kRtest = moorsim::testing::shared_path("validation/rtest-moordyn");

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A deck with the given ROD TYPES rows, BODIES rows, RODS rows and OPTIONS rows, and a dummy line
// between two fixed points (as the r-test rod decks have): it has no interior nodes.
std::string deck(const std::string& rod_types, const std::string& bodies, const std::string& rods,
                 const std::string& options = "") {
  std::string text =
      "bodies and rods test deck\n"
      "--- LINE TYPES ---\n"
      "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
      "(-) (m) (kg/m) (N) (-) (N-m^2) (-) (-) (-) (-)\n"
      "nylon 0.124 35.0 5515288.0 -0.8 0.0 1.0 0.0 1.6 0.05\n"
      "--- ROD TYPES ---\n"
      "TypeName Diam Mass/m Cd Ca CdEnd CaEnd\n"
      "(name) (m) (kg/m) (-) (-) (-) (-)\n" +
      rod_types;
  if (!bodies.empty()) {
    text +=
        "--- BODIES ---\n"
        "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca\n"
        "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n" +
        bodies;
  }
  text +=
      "--- RODS ---\n"
      "ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs\n"
      "(#) (name) (#/key) (m) (m) (m) (m) (m) (m) (-) (-)\n" +
      rods +
      "--- POINTS ---\n"
      "ID Attachment X Y Z Mass Volume CdA Ca\n"
      "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
      "1 Fixed 300 0 -4 0 0 0 0\n"
      "2 Fixed 300 0 -5 0 0 0 0\n"
      "--- LINES ---\n"
      "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
      "(#) (name) (#) (#) (m) (-) (-)\n"
      "1 nylon 2 1 1.0 1 -\n"
      "--- OPTIONS ---\n"
      "0.001 dtM\n"
      "1000 WtrDpth\n"
      "0 TmaxIC\n"
      "RK4 tScheme\n" +
      options + "--- OUTPUTS ---\nEND\n";
  return text;
}

// Upward zero crossings of `value` over `span` seconds of coupling steps `dt`, linearly
// interpolated between steps.
template <typename Value>
std::vector<double> upward_crossings(const DynamicModel& model, DynamicState& s, double span,
                                     double dt, Value value) {
  std::vector<double> out;
  double prev = value(s);
  const CoupledKinematics none;
  const int steps = static_cast<int>(std::lround(span / dt));
  for (int k = 0; k < steps; ++k) {
    model.step(s, none, dt);
    model.evaluate(s);
    const double now = value(s);
    if (prev < 0.0 && now >= 0.0) out.push_back(s.time - dt * now / (now - prev));
    prev = now;
  }
  return out;
}

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return std::numbers::pi / (2.0 * a);
}

// Newton's tolerance of the closed-form tests: the default 1e-3 of max(|M^-1 F|, g) lets the
// angular accelerations of a small swing (0.05 rad/s^2 at 2 deg) stop at a few per cent of their
// value in a step, which shifts a period by 1.7e-4 (measured); at 1e-6 what remains is the
// scheme's own error, which the tests bound.
constexpr double kClosedFormNewtonTolerance = 1e-6;

// The deck's model with GenAlpha at step h.
DynamicModel genalpha_model(Deck d, double h) {
  d.dynamics.scheme = TimeScheme::GenAlpha;
  d.dynamics.time_step = h;
  d.dynamics.newton_tolerance = kClosedFormNewtonTolerance;
  return DynamicModel(d.system, d.dynamics);
}

// --- reading
// ----------------------------------------------------------------------------------------------

TEST(BodiesDeck, ReadsTheBodiesAndRodsCase) {
  const Deck d = read_moordyn_deck(kRtest + "/md_BodiesAndRods/moordyn.dat");
  const System& s = d.system;
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].kind, BodyKind::Free);
  EXPECT_EQ(s.bodies[0].mass, 1e6);
  EXPECT_EQ(s.bodies[0].inertia, (Eigen::Vector3d::Constant(1e10)).asDiagonal().toDenseMatrix());
  EXPECT_EQ(s.bodies[0].volume, 0.0);
  ASSERT_EQ(s.rod_types.size(), 1u);
  EXPECT_EQ(s.rod_types[0].name, "Can");
  EXPECT_EQ(s.rod_types[0].diameter, 10.0);
  EXPECT_EQ(s.rod_types[0].drag_end, 1.2);
  EXPECT_EQ(s.rod_types[0].added_mass_end, 1.0);
  ASSERT_EQ(s.rods.size(), 2u);
  EXPECT_EQ(s.rods[0].kind, RodKind::Body);
  EXPECT_EQ(s.rods[1].kind, RodKind::BodyPinned);
  EXPECT_EQ(s.rods[1].body, 0);
  EXPECT_EQ(s.rods[1].end_b, Eigen::Vector3d(5, 0, 15));
  EXPECT_EQ(s.rods[1].segments, 3);
  // Points 1, 3, 5 ride on the body (body frame), 2, 4, 6 are anchors.
  ASSERT_EQ(s.points.size(), 6u);
  for (int i : {0, 2, 4}) {
    EXPECT_EQ(s.points[static_cast<std::size_t>(i)].body, 0);
    EXPECT_EQ(s.points[static_cast<std::size_t>(i)].position, Eigen::Vector3d(0, 0, -10));
  }
  EXPECT_EQ(s.points[1].body, -1);
  ASSERT_EQ(d.outputs.size(), 5u);
  EXPECT_EQ(d.outputs[3].object, ChannelObject::Body);
  EXPECT_EQ(d.outputs[3].quantity, ChannelQuantity::RotationY);
  EXPECT_EQ(d.outputs[3].unit, "(deg)");
}

TEST(BodiesDeck, ReadsRodAttachmentsAttitudesAndRodEnds) {
  // md_no_line's "Pinned1" is MoorDyn's Pinned (it reads the letters of the word).
  const Deck pendulum = read_moordyn_deck(kRtest + "/md_no_line/moordyn.dat");
  ASSERT_EQ(pendulum.system.rods.size(), 1u);
  EXPECT_EQ(pendulum.system.rods[0].kind, RodKind::Pinned);
  EXPECT_EQ(pendulum.outputs[0].object, ChannelObject::RodNode);
  EXPECT_EQ(pendulum.outputs[0].node, -1);
  // md_float: p0 = 45 deg turns the body's z axis toward +x.
  const Deck flt = read_moordyn_deck(kRtest + "/md_float/moordyn.dat");
  ASSERT_EQ(flt.system.bodies.size(), 1u);
  const Eigen::Vector3d up = flt.system.bodies[0].orientation * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(up.x(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(up.z(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(flt.outputs[2].quantity, ChannelQuantity::Submerged);
  // Lines on rod ends: one point stands for each rod end that carries lines.
  std::string text = deck("Can 1 100 0.6 1 1.2 1\n", "", "1 Can Free 0 0 -10 0 0 -20 4 -\n");
  text.insert(text.find("--- OPTIONS ---"), "2 nylon R1A 1 295.0 5 -\n3 nylon R1B 2 300.0 5 -\n");
  const Deck ends = parse_moordyn_deck(text, "ends.dat");
  ASSERT_EQ(ends.system.points.size(), 4u);
  EXPECT_EQ(ends.system.points[2].rod, 0);
  EXPECT_FALSE(ends.system.points[2].rod_end_b);
  EXPECT_TRUE(ends.system.points[3].rod_end_b);
  EXPECT_EQ(ends.system.points[3].id, -3);  // 0 - (2 rod id + 1)
  EXPECT_EQ(ends.system.lines[1].anchor, 2);
  EXPECT_EQ(ends.system.lines[2].anchor, 3);
}

TEST(BodiesDeck, ExternalLoadsAndListColumns) {
  std::string text =
      deck("Can 1 100 0.6 1 1.2 1\n", "1 Free 0 0 -5 0 0 0 1000 0|0|-1 1|2|3 2 1|2 0.5\n",
           "1 Can Body1 0 0 0 0 0 1 2 -\n");
  text.insert(text.find("--- OPTIONS ---"),
              "--- EXTERNAL LOADS ---\nID Object Fext Blin Bquad CSys\n(#) (-) (N) (-) (-) (-)\n"
              "1 Body1 1|2|3|4|5|6 10|20|30 0|0|0 L\n");
  const Deck d = parse_moordyn_deck(text, "loads.dat");
  const Body& b = d.system.bodies[0];
  EXPECT_EQ(b.center_of_gravity, Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(b.inertia.diagonal(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(b.drag_area, (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 2, 2, 2).finished());
  EXPECT_EQ(b.added_mass, Eigen::Vector3d::Constant(0.5));
  ASSERT_EQ(d.system.body_loads.size(), 1u);
  const BodyLoad& l = d.system.body_loads[0];
  EXPECT_TRUE(l.body_frame);
  EXPECT_EQ(l.force, (Eigen::Matrix<double, 6, 1>() << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(l.linear_damping.head<3>(), Eigen::Vector3d(10, 20, 30));
  text.replace(text.find("10|20|30"), 8, "10|20");
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      error_of([&] { parse_moordyn_deck(text, "loads.dat"); }),
      R"(^loads\.dat:\d+: column Blin: expected 3 or 6 values separated by '\|', found 2 in '10\|20'$)"));
}

TEST(BodiesDynamics, WhatTheModelDoesNotSupportIsRefused) {
  const Deck pinned = parse_moordyn_deck(
      deck("Can 1 100 0.6 1 1.2 1\n", "1 CoupledPinned 0 0 -5 0 0 0 1000 0 0 0 0 0\n", ""),
      "c.dat");
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      error_of([&] { DynamicModel(pinned.system, pinned.dynamics); }),
      R"(^c\.dat:\d+: body 1: a pinned body turns freely: it needs inertia)"));
  // Dynamic relaxation moves the free rod with the lines and runs around a fixed one.
  for (const char* kind : {"Free", "Fixed"}) {
    const Deck d =
        parse_moordyn_deck(deck("Can 1 100 0.6 1 1.2 1\n", "",
                                fmt::format("1 Can {} 0 0 -5 0 0 -6 2 -\n", kind), "2 TmaxIC\n"),
                           "r.dat");
    const DynamicModel model(d.system, d.dynamics);
    DynamicState s = model.make_state({});
    EXPECT_TRUE(model.relax(s, 0.01).relaxed);
    if (std::string(kind) == "Fixed") {
      EXPECT_EQ(s.results().rods[0].node_positions.front(), Eigen::Vector3d(0, 0, -5));
    } else {
      EXPECT_NE(s.results().rods[0].node_positions.front(), Eigen::Vector3d(0, 0, -5));
    }
  }
}

// --- closed forms
// -----------------------------------------------------------------------------------------

// A rod pinned at end A swinging in air (theory (R9), (R11)): a solid cylinder about its end,
// I_A = m (L^2 / 3 + d^2 / 16), under its weight at L / 2: T0 = 2 pi sqrt(2 I_A / (m g L)), and at
// amplitude theta0 T = T0 (2 / pi) K(sin(theta0 / 2)). The lumped nodes with the inertia correction
// I_r carry I_A exactly, so the periods agree to the time integration's error.
TEST(BodiesDynamics, PinnedRodPendulumPeriodSmallAndLargeAmplitude) {
  const double length = 10.0, dia = 0.2, g = 9.80665;
  for (const double amplitude_deg : {2.0, 60.0}) {
    SCOPED_TRACE(amplitude_deg);
    const double th = amplitude_deg * std::numbers::pi / 180.0;
    const std::string rod = fmt::format("1 Can Pinned 0 0 0 {:.17g} 0 {:.17g} 5 -\n",
                                        length * std::sin(th), -length * std::cos(th));
    Deck d = parse_moordyn_deck(deck(fmt::format("Can {} 50 0 0 0 0\n", dia), "", rod), "p.dat");
    d.system.environment.water_density = 0.0;  // in air
    // RK4 at the deck's 1 ms, and GenAlpha at 5 ms (the rod axis turned by (G8)).
    for (const bool implicit : {false, true}) {
      SCOPED_TRACE(implicit ? "GenAlpha" : "RK4");
      const double h = implicit ? 0.005 : 0.01;
      const DynamicModel model =
          implicit ? genalpha_model(d, h) : DynamicModel(d.system, d.dynamics);
      DynamicState s = model.make_state({});
      const auto crossings = upward_crossings(model, s, 25.0, h, [](const DynamicState& st) {
        return st.results().rods[0].node_positions.back().x();
      });
      ASSERT_GE(crossings.size(), 3u);
      const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1.0);
      const double i_a = length * length / 3.0 + dia * dia / 16.0;  // per unit mass
      const double t0 = 2.0 * std::numbers::pi * std::sqrt(2.0 * i_a / (g * length));
      const double exact = t0 * 2.0 / std::numbers::pi * elliptic_k(std::sin(th / 2.0));
      std::printf("%spinned rod at %g deg: period %.7f s, exact %.7f s (%+.2e)\n",
                  implicit ? "GenAlpha (5 ms) " : "", amplitude_deg, period, exact,
                  period / exact - 1.0);
      if (!implicit) {
        // RK4 at 1 ms on a 5.2-6 s period: its phase error is far below 1e-6; the crossings are
        // interpolated linearly between 10 ms outputs (at the largest speed, an error below 1e-7
        // s).
        EXPECT_NEAR(period, exact, 1e-6 * exact);
        continue;
      }
      // As the heave test: the scheme's O((omega h)^2) period error.
      const double omega_h = 2.0 * std::numbers::pi / exact * h;
      EXPECT_NEAR(period, exact, omega_h * omega_h * exact);
      EXPECT_NEAR(s.x.segment<3>(0).norm(), 1.0, 1e-14);  // the rod axis stays a unit vector
    }
  }
}

// A rod coupled-pinned at end A hangs as a pendulum about it: with end A moving at a constant
// velocity the swing is the fixed pendulum's, T = T0 (2 / pi) K(sin(theta0 / 2)) with
// T0 = 2 pi sqrt(2 I_A / (m g L)), I_A = m (L^2 / 3 + d^2 / 16) (the pinned rod's closed form).
TEST(CoupledRod, PinnedRodSwingsAboutItsMovingEnd) {
  const double length = 10.0, dia = 0.2, g = 9.80665, th = 20.0 * std::numbers::pi / 180.0;
  const std::string rod = fmt::format("1 Can CoupledPinned 0 0 0 {:.17g} 0 {:.17g} 5 -\n",
                                      length * std::sin(th), -length * std::cos(th));
  Deck d = parse_moordyn_deck(deck(fmt::format("Can {} 50 0 0 0 0\n", dia), "", rod), "pin.dat");
  d.system.environment.water_density = 0.0;  // in air
  const DynamicModel model(d.system, d.dynamics);
  ASSERT_EQ(model.coupled_rods().size(), 1u);
  const Eigen::Vector3d speed(0.7, -0.3, 0.2);
  const auto end_a = [&](double t) {
    CoupledKinematics k;
    k.rigid.resize(1);
    k.rigid[0].position = speed * t;
    k.rigid[0].velocity = speed;
    return k;
  };
  // The rod starts at rest relative to its pin, which moves from the start.
  DynamicState s = model.make_state(end_a(0.0));
  const double dt = 0.01;
  std::vector<double> crossings;  // of end B through the vertical below end A
  const auto swing = [](const DynamicState& st) {
    return st.results().rods[0].node_positions.back().x() -
           st.results().rods[0].node_positions.front().x();
  };
  double prev = swing(s);
  for (int n = 1; n <= 2500; ++n) {
    model.step(s, end_a(n * dt), dt);
    const double now = swing(s);
    if (prev < 0.0 && now >= 0.0) crossings.push_back(s.time - dt * now / (now - prev));
    prev = now;
  }
  ASSERT_GE(crossings.size(), 3u);
  EXPECT_NEAR((s.results().rods[0].node_positions.front() - speed * s.time).norm(), 0.0, 1e-9);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1.0);
  const double i_a = length * length / 3.0 + dia * dia / 16.0;
  const double t0 = 2.0 * std::numbers::pi * std::sqrt(2.0 * i_a / (g * length));
  const double exact = t0 * 2.0 / std::numbers::pi * elliptic_k(std::sin(th / 2.0));
  std::printf(
      "coupled-pinned rod swinging about its moving end: period %.7f s, exact %.7f s "
      "(%+.2e)\n",
      period, exact, period / exact - 1.0);
  // As the pinned rod's test: RK4 at 1 ms, crossings interpolated between 10 ms steps.
  EXPECT_NEAR(period, exact, 1e-6 * exact);
  // The pin carries the rod's weight and the swing's centripetal load, no moment.
  EXPECT_EQ(s.results().rods[0].reaction_moment, Eigen::Vector3d::Zero());
  EXPECT_LT(s.results().rods[0].reaction_force.z(), 0.0);
}

// A body floating on a vertical surface-piercing rod (theory (R6), (R7)): heave stiffness
// rho g A_wp, mass the body's and the rod's with the end cap's added mass rho CaEnd pi d^3 / 12.
TEST(BodiesDynamics, FloatingBodyHeavePeriod) {
  const double rho = 1025.0, g = 9.80665, dia = 1.0, draft = 5.0, rod_mass = 100.0 * 10.0;
  const double area = std::numbers::pi * dia * dia / 4.0;
  const double body_mass = rho * area * draft - rod_mass;  // floats with end A at z = -5
  const std::string bodies =
      fmt::format("1 Free 0 0 0.2 0 0 0 {:.17g} 0 1e6 0 0 0\n", body_mass);  // 0.2 m out
  const Deck d = parse_moordyn_deck(
      deck("Can 1.0 100 0 1.0 0 1.0\n", bodies, "1 Can Body1 0 0 -5 0 0 5 10 -\n"), "h.dat");
  // RK4 at the deck's 1 ms, and GenAlpha at the 10 ms coupling step (theory 15.6).
  for (const bool implicit : {false, true}) {
    SCOPED_TRACE(implicit ? "GenAlpha" : "RK4");
    const double h = 0.01;
    const DynamicModel model = implicit ? genalpha_model(d, h) : DynamicModel(d.system, d.dynamics);
    DynamicState s = model.make_state({});
    const auto crossings = upward_crossings(model, s, 40.0, h, [](const DynamicState& st) {
      return st.results().bodies[0].position.z();
    });
    ASSERT_GE(crossings.size(), 3u);
    const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1.0);
    const double added = rho * 1.0 * std::numbers::pi * dia * dia * dia / 12.0;
    const double exact =
        2.0 * std::numbers::pi * std::sqrt((body_mass + rod_mass + added) / (rho * g * area));
    std::printf("%sfloating body heave: period %.7f s, exact %.7f s (%+.2e)\n",
                implicit ? "GenAlpha (10 ms) " : "", period, exact, period / exact - 1.0);
    if (!implicit) {
      EXPECT_NEAR(period, exact, 1e-6 * exact);
      continue;
    }
    // Generalized alpha lengthens the period by O((omega h)^2) (Chung and Hulbert 1993: below
    // (omega h)^2 / 12 (1 + ...) for rho_infinity in [0.5, 1]; here (omega h)^2 = 1.8e-4): the
    // tolerance is (omega h)^2, about ten times the trapezoidal rule's elongation.
    const double omega_h = 2.0 * std::numbers::pi / exact * h;
    EXPECT_NEAR(period, exact, omega_h * omega_h * exact);
    EXPECT_NEAR(s.x.segment<4>(model.state_size() - 13 + 3).norm(), 1.0, 1e-14);  // unit q
  }
}

// A free rod sinking end-on reaches the velocity at which the end drag of both caps,
// 2 x 0.5 rho CdEnd A v^2, balances its weight in water (theory (R7)).
TEST(BodiesDynamics, FreeRodTerminalVelocity) {
  const double rho = 1025.0, g = 9.80665, dia = 1.0, length = 5.0, cd_end = 1.0;
  const double area = std::numbers::pi * dia * dia / 4.0;
  const double per_length = 1.5 * rho * area;
  const Deck d =
      parse_moordyn_deck(deck(fmt::format("Can 1.0 {:.17g} 0.6 1.0 {} 1.0\n", per_length, cd_end),
                              "", "1 Can Free 0 0 -10 0 0 -5 2 -\n"),
                         "t.dat");
  const DynamicModel model(d.system, d.dynamics);
  DynamicState s = model.make_state({});
  for (int k = 0; k < 3000; ++k)
    model.step(s, {}, 0.01);  // 30 s: about 18 time constants of the approach
  model.evaluate(s);
  const double exact = std::sqrt((per_length - rho * area) * length * g / (rho * cd_end * area));
  const double v = -s.results().rods[0].node_velocities[0].z();
  std::printf("free rod sinking: %.9f m/s, drag balance %.9f m/s\n", v, exact);
  EXPECT_NEAR(v, exact, 1e-9 * exact);
  EXPECT_NEAR(s.results().rods[0].node_velocities[0].x(), 0.0, 1e-12);
}

// Issue 19, theory (W13): a fixed vertical rod under water in a regular wave carries the horizontal
// force of Morison's equation (drag on the wave velocity, Froude-Krylov plus added mass on its
// acceleration) integrated over its length, and one through the surface is wet up to the
// instantaneous elevation.
TEST(BodiesDynamics, FixedRodInARegularWave) {
  const double rho = 1025.0, dia = 1.0, cd = 1.2, ca = 1.0;
  const Deck d = parse_moordyn_deck(deck("Can 1.0 500 1.2 1.0 0.6 1.0\n", "",
                                         "1 Can Fixed 0 0 -20 0 0 -5 300 -\n"
                                         "2 Can Fixed 20 0 -10 20 0 10 40 -\n",
                                         "waves regular 4 8\n"),
                                    "t.dat");
  const DynamicModel model(d.system, d.dynamics);
  DynamicState s = model.make_state({});
  const SeaState& sea = *d.system.environment.waves;
  const double area = std::numbers::pi * dia * dia / 4.0;
  std::vector<double> lumped, integral;
  for (int m = 0; m < 12; ++m) {
    s.time = m * 0.7;
    model.evaluate(s);
    lumped.push_back(s.results().rods[0].force.x());
    // Simpson over [-20, -5] of the Morison load per unit length.
    const int q = 2000;
    const double h = 15.0 / q;
    double sum = 0.0;
    for (int k = 0; k <= q; ++k) {
      const FluidKinematics kin = sea.kinematics(Eigen::Vector3d(0, 0, -20.0 + k * h), s.time);
      const double load = 0.5 * rho * cd * dia * std::abs(kin.velocity.x()) * kin.velocity.x() +
                          rho * (1.0 + ca) * area * kin.acceleration.x();
      sum += (k == 0 || k == q ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0)) * load;
    }
    integral.push_back(sum * h / 3.0);
    // Rod 2 pierces the surface: its wetted share is (eta + 10) / 20 at its (x, y).
    const double eta = sea.elevation(20.0, 0.0, s.time);
    EXPECT_NEAR(s.results().rods[1].submerged, (eta + 10.0) / 20.0, 1e-12) << "t = " << s.time;
  }
  double peak = 0.0;
  for (const double f : integral)
    peak = std::max(peak, std::abs(f));
  ASSERT_GT(peak, 1e3);
  // 0.5% of the peak force (the issue's tolerance for the Morison force on a fixed cylinder).
  for (std::size_t m = 0; m < lumped.size(); ++m)
    EXPECT_NEAR(lumped[m], integral[m], 0.005 * peak) << "time " << m * 0.7;
  // In still water the same rods feel no horizontal force and rod 2 is half wet.
  const Deck still = parse_moordyn_deck(
      deck("Can 1.0 500 1.2 1.0 0.6 1.0\n", "",
           "1 Can Fixed 0 0 -20 0 0 -5 300 -\n2 Can Fixed 20 0 -10 20 0 10 40 -\n"),
      "t.dat");
  const DynamicModel still_model(still.system, still.dynamics);
  DynamicState c = still_model.make_state({});
  still_model.evaluate(c);
  EXPECT_EQ(c.results().rods[0].force.x(), 0.0);
  EXPECT_EQ(c.results().rods[1].submerged, 0.5);
}

// ---- GenAlpha with bodies and rods (docs/theory.md, "Implicit time integration", 15.6: the rigid
// degrees of freedom, (G8), (G9)) ----

// A free body tumbling in air about its three unequal principal axes while it falls (no moment:
// the gyroscopic terms at work): GenAlpha at 10 ms against RK4 at 1 ms over 20 s, its angular
// momentum R I R^T omega conserved, its quaternion a unit one.
TEST(BodiesGenAlpha, TumblingBodyFollowsRk4WithAUnitQuaternion) {
  Deck d = parse_moordyn_deck(
      deck("Can 1 100 0.6 1 1.2 1\n", "1 Free 0 0 -50 0 0 0 1000 0 1000|2000|3000 0 0 0\n", ""),
      "t.dat");
  d.system.environment.water_density = 0.0;
  const auto run = [&](const DynamicModel& model, double h) {
    DynamicState s = model.make_state({});
    const Eigen::Index at = model.state_size() - 13;            // the body's states: r, q, v, omega
    s.x.segment<3>(at + 10) = Eigen::Vector3d(0.05, 0.8, 0.1);  // near the intermediate axis
    s.x.segment<3>(at + 7) = Eigen::Vector3d(0.1, 0.0, 0.0);
    for (int k = 0; k < static_cast<int>(std::lround(20.0 / h)); ++k)
      model.step(s, {}, h);
    model.evaluate(s);
    return s;
  };
  Deck rk4 = d;
  const DynamicState a = run(genalpha_model(d, 0.01), 0.01);
  const DynamicState b = run(DynamicModel(rk4.system, rk4.dynamics), 0.001);
  const BodyResult &ga = a.results().bodies[0], &ref = b.results().bodies[0];
  const Eigen::Matrix3d inertia = Eigen::Vector3d(1000, 2000, 3000).asDiagonal();
  const auto momentum = [&](const BodyResult& o) {
    return Eigen::Vector3d(o.orientation * inertia * o.orientation.transpose() *
                           o.angular_velocity);
  };
  const Eigen::Vector3d l0 = inertia * Eigen::Vector3d(0.05, 0.8, 0.1);
  const double turn = Eigen::AngleAxisd(ga.orientation.transpose() * ref.orientation).angle();
  std::printf(
      "GenAlpha tumbling body (10 ms, 20 s): attitude %.3g rad from RK4 (1 ms), angular momentum "
      "changed by %.3g (RK4 %.3g) relative, |q| - 1 = %.2g\n",
      turn, (momentum(ga) - l0).norm() / l0.norm(), (momentum(ref) - l0).norm() / l0.norm(),
      a.x.segment<4>(a.x.size() - 10).norm() - 1.0);
  // Second order at omega h = 8e-3 rad per step over 20 s (16 rad turned): a phase error of order
  // (omega h)^2 = 6.4e-5 per radian turned, 1e-3 rad.
  EXPECT_LT(turn, 1e-3);
  // Falling freely (g, no water) from rest with 0.1 m/s across: the Newmark formulas are exact for
  // a constant acceleration (to round-off of the 2000 steps, and the RK4 run's).
  EXPECT_NEAR((ga.position - ref.position).norm(), 0.0, 1e-9 * ref.position.norm());
  // Generalized alpha conserves no momentum exactly: its dissipation at rho_infinity 0.5 is
  // O((omega h)^3) per step (2e-5 measured over 2000 steps); bound at 1e-4.
  EXPECT_LT((momentum(ga) - l0).norm(), 1e-4 * l0.norm());
  EXPECT_NEAR(a.x.segment<4>(a.x.size() - 10).norm(), 1.0, 1e-14);
}

// ---- Lumped-mass statics with bodies and rods (docs/theory.md, Section 10.8) ----

// A buoy (a free body, volume V, mass m) on `lines` lines of a chain from anchors at radius
// `radius` on the seabed (100 m deep) to a point 1 m below its reference point.
Deck buoy_deck(int lines, double radius, double length, const std::string& body_pose,
               const std::string& options = "") {
  std::string points = "1 Body1 0 0 -1 0 0 0 0\n";
  std::string rows;
  for (int k = 0; k < lines; ++k) {
    const double a = 2.0 * std::numbers::pi * k / lines;
    points += fmt::format("{} Fixed {:.17g} {:.17g} -100 0 0 0 0\n", k + 2, radius * std::cos(a),
                          radius * std::sin(a));
    rows += fmt::format("{} chain {} 1 {} 15 -\n", k + 1, k + 2, length);
  }
  const std::string text =
      "buoy test deck\n"
      "--- LINE TYPES ---\n"
      "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
      "(-) (m) (kg/m) (N) (-) (N-m^2) (-) (-) (-) (-)\n"
      "chain 0.1 20.0 1e8 -0.8 0.0 1.2 1.0 0.2 0.0\n"
      "--- BODIES ---\n"
      "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca\n"
      "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n"
      "1 Free " +
      body_pose +
      " 2000 0 1e4 10 5 1\n"
      "--- POINTS ---\n"
      "ID Attachment X Y Z Mass Volume CdA Ca\n"
      "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n" +
      points +
      "--- LINES ---\n"
      "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
      "(#) (name) (#) (#) (m) (-) (-)\n" +
      rows +
      "--- OPTIONS ---\n"
      "0.001 dtM\n"
      "100 WtrDpth\n"
      "0 TmaxIC\n"
      "RK4 tScheme\n" +
      options + "--- OUTPUTS ---\nEND\n";
  return parse_moordyn_deck(text, "buoy.dat");
}

// A buoy on one vertical line, started 3 m off and tilted: the static solve brings it over the
// anchor, upright, with the net buoyancy carried by the top segment and the end node's half
// segment, and each segment stretched by the tension it carries (the discrete line's exact
// equilibrium).
TEST(BodiesStatics, BuoyOnOneVerticalLine) {
  const Deck d = buoy_deck(1, 0.0, 75.0, "3 -2 -22 5 -4 10");
  const DynamicModel model(d.system, d.dynamics);
  DynamicState s = model.make_state({});
  const LumpedMassStaticsSummary sum = model.solve_static(s);
  ASSERT_TRUE(sum.converged()) << sum.message;
  const Environment& env = d.system.environment;
  const double g = env.gravity, rho = env.water_density;
  const double net = (rho * 10.0 - 2000.0) * g;
  const double area = std::numbers::pi * 0.1 * 0.1 / 4.0, l0 = 75.0 / 15;
  const double w = (20.0 - rho * area) * g;  // wet weight per length
  const std::vector<double>& t = s.results().segment_tensions[0];
  double z = -100.0;
  for (int k = 0; k < 15; ++k) {
    const double tk = net - 0.5 * w * l0 - w * l0 * (14 - k);  // segment k from the anchor
    EXPECT_NEAR(t[static_cast<std::size_t>(k)], tk, 1e-6 * net) << "segment " << k;
    z += l0 * (1.0 + tk / 1e8);
  }
  const BodyResult& b = s.results().bodies[0];
  std::printf(
      "buoy on a vertical line: %d iterations, %d continuation steps; top tension %.6f N, net "
      "buoyancy less half a segment %.6f N; reference point (%.3g, %.3g, %.9f), closed form z "
      "%.9f; tilt %.2g rad\n",
      sum.iterations, sum.continuation_steps, t.back(), net - 0.5 * w * l0, b.position.x(),
      b.position.y(), b.position.z(), z + 1.0,
      Eigen::AngleAxisd(b.orientation).axis().head<2>().norm() *
          Eigen::AngleAxisd(b.orientation).angle());
  // The force tolerance (1e-6 N) over the line's axial stiffness EA / L (1.3e6 N/m) and the
  // moment's over the pendulum stiffness T * 1 m: far below these bounds.
  EXPECT_NEAR(b.position.x(), 0.0, 1e-9);
  EXPECT_NEAR(b.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(b.position.z(), z + 1.0, 1e-9);
  EXPECT_NEAR((b.orientation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0,
              1e-9);
  // Converged to the round-off floor of the loads on bodies, 1e-9 of the largest load (the
  // buoyancy, 1.0e5 N), above the 1e-6 N force tolerance here.
  EXPECT_LE(b.force.cwiseAbs().maxCoeff(), 1e-9 * rho * 10.0 * g);
  EXPECT_LE(b.moment.cwiseAbs().maxCoeff(), 1e-9 * rho * 10.0 * g);
}

// A buoy on three catenary lines, started 5 m off: the static solve against a long dynamic
// relaxation from the same start (200 s of GenAlpha at 20 ms with the drag scaled by 10, until the
// end tensions change by less than 1e-7 per 1 s). The lines meet at one point of the buoy, so its
// yaw is indifferent: the tilt is compared.
TEST(BodiesStatics, BuoyOnThreeLinesAgreesWithADynamicRelaxation) {
  Deck d = buoy_deck(3, 80.0, 110.0, "5 3 -15 0 0 0",
                     "200 TmaxIC\n10 CdScaleIC\n1e-7 threshIC\n1 dtIC\n");
  d.dynamics.scheme = TimeScheme::GenAlpha;
  d.dynamics.time_step = 0.02;
  const DynamicModel model(d.system, d.dynamics);
  DynamicState a = model.make_state({});
  DynamicState b = a;
  const LumpedMassStaticsSummary sum = model.solve_static(a);
  ASSERT_TRUE(sum.converged()) << sum.message;
  const InitialConditionSummary relaxed = model.relax(b, 0.02);
  model.evaluate(b);
  const BodyResult &sa = a.results().bodies[0], &sb = b.results().bodies[0];
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double turn = std::acos(std::min(1.0, (sa.orientation * up).dot(sb.orientation * up)));
  std::printf(
      "buoy on three lines: static in %d iterations at (%.6f, %.6f, %.6f); relaxation (%s, %.1f s) "
      "at (%.6f, %.6f, %.6f): %.3g m, tilts %.3g rad apart; fairlead tensions %.3f / %.3f N\n",
      sum.iterations, sa.position.x(), sa.position.y(), sa.position.z(),
      relaxed.converged() ? "converged" : "not converged", relaxed.simulated_time, sb.position.x(),
      sb.position.y(), sb.position.z(), (sa.position - sb.position).norm(), turn,
      a.results().segment_tensions[0].back(), b.results().segment_tensions[0].back());
  // The relaxation stops at TmaxIC before its 1e-7 per second: its pose is that close to the
  // equilibrium as the slowest mode has decayed (measured 3.4e-4 m and 4.7e-4 rad of tilt apart,
  // the fairlead tensions 3.1e-5 of theirs); 1 mm and 1 mrad bound it.
  EXPECT_LT((sa.position - sb.position).norm(), 1e-3);
  EXPECT_LT(turn, 1e-3);
  EXPECT_NEAR(a.results().segment_tensions[0].back(), b.results().segment_tensions[0].back(),
              1e-4 * b.results().segment_tensions[0].back());
}

// md_BodiesAndRods (a free body with a rigid and a body-pinned rod, whose spin about its axis the
// loads do not see, on three slack nylon lines meeting at one point): the static solve converges
// and a run from it stays there (RK2 at the deck's 0.1 ms for 1 s).
TEST(BodiesStatics, BodiesAndRodsCaseStartsFromEquilibrium) {
  const Deck d = read_moordyn_deck(kRtest + "/md_BodiesAndRods/moordyn.dat");
  const DynamicModel model(d.system, d.dynamics);
  DynamicState s = model.make_state({});
  const LumpedMassStaticsSummary sum = model.solve_static(s);
  ASSERT_TRUE(sum.converged()) << sum.message;
  const Eigen::Vector3d body = s.results().bodies[0].position;
  const Eigen::Vector3d rod_b = s.results().rods[1].node_positions.back();
  for (int k = 0; k < 100; ++k)
    model.step(s, {}, 0.01);
  model.evaluate(s);
  const double moved = (s.results().bodies[0].position - body).norm();
  const double rod_moved = (s.results().rods[1].node_positions.back() - rod_b).norm();
  std::printf(
      "md_BodiesAndRods static: %d iterations, residual %.3g N; body at (%.6f, %.6f, %.6f), "
      "pitch %.4f deg, moved %.3g m in 1 s, the pinned rod's end B %.3g m\n",
      sum.iterations, sum.residual, body.x(), body.y(), body.z(),
      std::asin(-s.results().bodies[0].orientation(2, 0)) * 180.0 / std::numbers::pi, moved,
      rod_moved);
  // The loads are balanced to 1e-9 of the body's weight (9.8e6 N): accelerations of 1e-9 g, which
  // move it by 1e-8 m in 1 s; RK2's step leaves the lines' axial noise of a few 1e-7 m.
  EXPECT_LT(moved, 1e-6);
  EXPECT_LT(rod_moved, 1e-6);
}

// Issue 19, theory (W16): a fixed body under water in a regular wave carries, at its reference
// point, the drag on the wave velocity relative to its own (zero) and Froude-Krylov plus added mass
// on the wave acceleration, rho V (1 + Ca) du/dt, per body axis, against the closed-form Airy
// kinematics there; above the surface it feels no wave.
TEST(BodiesDynamics, FixedBodyInARegularWave) {
  const double rho = 1025.0, g = 9.80665, depth = 1000.0, z0 = -6.0, mass = 400.0;
  const double volume = 0.5, cda = 0.8, ca = 0.7, height = 3.0, period = 7.0;
  const std::string body =
      fmt::format("1 Fixed 0 0 {} 0 0 0 {} 0 100 {} {} {}\n", z0, mass, volume, cda, ca);
  const Deck d = parse_moordyn_deck(
      deck("Can 1.0 100 0 1.0 0 1.0\n", body + "2 Fixed 0 0 3 0 0 0 10 0 100 0.1 0.8 0.7\n", "",
           fmt::format("waves regular {} {}\n", height, period)),
      "b.dat");
  ASSERT_EQ(d.system.bodies.size(), 2u);
  ASSERT_EQ(d.system.bodies[0].drag_area[0], cda);
  ASSERT_EQ(d.system.bodies[0].added_mass[0], ca);
  ASSERT_EQ(d.system.bodies[0].drag_area[2], cda);
  ASSERT_EQ(d.system.bodies[0].added_mass[2], ca);
  const DynamicModel model(d.system, d.dynamics);
  DynamicState s = model.make_state({});
  const double w = 2.0 * std::numbers::pi / period, k = wave_number(w, depth, g);
  const double a = 0.5 * height;
  const double ch = std::cosh(k * (z0 + depth)) / std::sinh(k * depth);
  const double sh = std::sinh(k * (z0 + depth)) / std::sinh(k * depth);
  double peak = 0.0;
  for (int m = 0; m < 10; ++m) {
    s.time = 0.77 * m;
    model.evaluate(s);
    const double psi = -w * s.time;  // x = 0, phase 0
    const double ux = a * w * ch * std::cos(psi), uz = a * w * sh * std::sin(psi);
    const double ax = a * w * w * ch * std::sin(psi), az = -a * w * w * sh * std::cos(psi);
    const double fx = 0.5 * rho * cda * std::abs(ux) * ux + rho * volume * (1.0 + ca) * ax;
    const double fz = (rho * volume - mass) * g + 0.5 * rho * cda * std::abs(uz) * uz +
                      rho * volume * (1.0 + ca) * az;
    const Eigen::Vector3d f = s.results().bodies[0].force;
    const double scale = rho * volume * (1.0 + ca) * a * w * w;
    EXPECT_NEAR(f.x(), fx, 1e-9 * scale) << "t = " << s.time;
    EXPECT_NEAR(f.y(), 0.0, 1e-9 * scale);
    EXPECT_NEAR(f.z(), fz, 1e-9 * scale) << "t = " << s.time;
    EXPECT_EQ(s.results().bodies[0].moment, Eigen::Vector3d::Zero());  // at the reference point
    // Body 2, 3 m above the still surface, stays out of waves of 1.5 m amplitude.
    EXPECT_EQ(s.results().bodies[1].force.x(), 0.0);
    peak = std::max(peak, std::abs(fx));
  }
  EXPECT_GT(peak, 100.0);
}

}  // namespace
}  // namespace moorsim
