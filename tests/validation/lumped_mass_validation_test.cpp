// Closed-form checks of the lumped-mass model: the natural frequencies of a taut line (paper eq. 1
// and 2) measured from free vibration.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "moorsim/catenary.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/statics.hpp"
#include "support/hanging_chain.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

constexpr double kFrequencyRtol = 0.02;  // the criterion (2% of eq. 1 and 2 at N = 40)

// Frequency of a signal from the mean spacing of its upward zero crossings (linear interpolation
// between samples).
double zero_crossing_frequency(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < y.size(); ++k) {
    if (y[k - 1] < 0.0 && y[k] >= 0.0)
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * -y[k - 1] / (y[k] - y[k - 1]));
  }
  if (crossings.size() < 2) return 0.0;
  return (crossings.size() - 1) / (crossings.back() - crossings.front());
}

// Free vibration from the first mode shape, transverse (along y) or longitudinal (along x),
// amplitude `amp`.
double measured_frequency(const testing::TautLine& t, bool transverse, double amp,
                          double duration) {
  DynamicsOptions o;
  o.time_step = 2e-4;
  o.scheme = TimeScheme::RK4;
  o.ic_max_time = 0.0;
  const DynamicModel model(testing::taut_line_system(t), o);
  DynamicState st = model.make_state({});
  const int n = t.segments;
  for (int i = 1; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    Eigen::Vector3d r(t.span * s, 0.0, -100.0);
    if (transverse) {
      r.y() += amp * std::sin(std::numbers::pi * s);
    } else {
      r.x() += amp * std::sin(std::numbers::pi * s);
    }
    st.x.segment<3>(3 * (i - 1)) = r;
  }
  model.evaluate(st);
  std::vector<double> times, signal;
  const double dt = 1e-3;
  const int mid = n / 2;
  for (int k = 0; k * dt < duration; ++k) {
    model.step(st, {}, dt);
    times.push_back(st.time);
    const Eigen::Vector3d r = st.results().node_positions[0][static_cast<std::size_t>(mid)];
    signal.push_back(transverse ? r.y() : r.x() - 0.5 * t.span);
  }
  return zero_crossing_frequency(times, signal);
}

TEST(LumpedMassValidation, TautLineTransverseFrequency) {
  const testing::TautLine t;
  const double tension = t.ea * (t.span / t.length - 1.0);
  // eq. 1 with the stretched length between the ends and the mass per stretched length.
  const double mu = t.mass * t.length / t.span;
  const double expected = 1.0 / (2.0 * t.span) * std::sqrt(tension / mu);
  const double f = measured_frequency(t, true, 0.05, 6.0 / expected);
  std::printf("taut line N=%d: transverse f1 %.6f Hz, eq. 1 %.6f Hz, error %.3f%%\n", t.segments, f,
              expected, 100.0 * (f / expected - 1.0));
  EXPECT_NEAR(f, expected, kFrequencyRtol * expected)
      << "transverse f1 " << f << " Hz, eq. 1 " << expected;
}

TEST(LumpedMassValidation, TautLineLongitudinalFrequency) {
  const testing::TautLine t;
  // eq. 2 on the unstretched line (the material coordinate of the longitudinal wave).
  const double expected = 1.0 / (2.0 * t.length) * std::sqrt(t.ea / t.mass);
  const double f = measured_frequency(t, false, 0.05, 8.0 / expected);
  std::printf("taut line N=%d: longitudinal f1 %.6f Hz, eq. 2 %.6f Hz, error %.3f%%\n", t.segments,
              f, expected, 100.0 * (f / expected - 1.0));
  EXPECT_NEAR(f, expected, kFrequencyRtol * expected)
      << "longitudinal f1 " << f << " Hz, eq. 2 " << expected;
}

// A line hanging between two points 100 m apart at one height, in vacuum (no water), L = 120 m: the
// lumped-mass static shape converges to the elastic catenary as N grows.
const testing::TautLine kSagCase{.length = 120.0, .span = 100.0, .ea = 1e9, .gravity = 9.80665};

std::string fmt_ratio(double r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, ", %.2fx smaller than at N/2", r);
  return buf;
}

double lumped_mass_sag(testing::TautLine c, int segments) {
  c.segments = segments;
  const System s = testing::taut_line_system(c);
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const DynamicModel model(s, o);
  DynamicState st = model.make_state({});
  const LumpedMassStaticsSummary sum = model.solve_static(st);
  EXPECT_TRUE(sum.converged()) << sum.message;
  // 1e-9 of the line's weight: the round-off floor of EA = 1e9 N segments a few metres long.
  EXPECT_LE(sum.residual, 1e-9 * c.mass * c.gravity * c.length);
  // Sag at mid-span: the middle node (even N) sits at x = span / 2 by symmetry.
  return s.points[0].position.z() -
         st.results().node_positions[0][static_cast<std::size_t>(segments / 2)].z();
}

TEST(LumpedMassValidation, VacuumCatenarySagConvergesAsNGrows) {
  const testing::TautLine& c = kSagCase;
  CatenaryProblem p;
  p.horizontal_span = c.span;
  p.vertical_span = 0.0;
  p.unstretched_length = c.length;
  p.axial_stiffness = c.ea;
  p.weight_per_length = c.mass * c.gravity;
  const CatenarySolution exact = solve_catenary(p);
  ASSERT_TRUE(exact.converged());
  const auto profile =
      catenary_profile(p, exact, 3);  // the middle sample is at mid-length: the lowest point
  const double sag = -profile[1].vertical;
  double previous = 0.0;
  for (const int n : {10, 20, 40, 80}) {
    const double err = std::abs(lumped_mass_sag(c, n) - sag);
    std::printf("vacuum catenary N=%d: sag error %.4e m (exact sag %.6f m)%s\n", n, err, sag,
                previous > 0 ? fmt_ratio(previous / err).c_str() : "");
    if (previous > 0) {
      EXPECT_NEAR(previous / err, 4.0, 1.0) << "N = " << n;
    }
    previous = err;
  }
}

// OC3 (../shared/validation/oc3-hywind/lines.txt; no seabed friction in the lumped-mass model): the
// static lumped-mass fairlead tension converges to the quasi-static catenary value as N = 10, 20,
// 40, 80.
TEST(LumpedMassValidation, Oc3StaticsConvergesToTheCatenary) {
  System s = testing::oc3();
  s.line_types[0].seabed_friction = 0.0;
  StaticsState qs = make_statics_state(s);
  ASSERT_TRUE(solve_statics(s, Pose{}, qs).converged());
  const double t_qs = qs.results().lines[0].force_on_fairlead.norm();
  double previous = 0.0;
  for (const int n : {10, 20, 40, 80}) {
    for (Line& l : s.lines)
      l.segments = n;
    DynamicsOptions o;
    o.ic_max_time = 0.0;
    const DynamicModel model(s, o);
    DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
    const LumpedMassStaticsSummary sum = model.solve_static(st);
    ASSERT_TRUE(sum.converged()) << sum.message;
    // FAIRTEN includes the end node's half segment of weight; the catenary tension at the fairlead
    // does not.
    const double t = st.results().node_forces[0].back().norm();
    const double err = std::abs(t - t_qs) / t_qs;
    std::printf(
        "OC3 lumped-mass statics N=%d: fairlead tension %.3f N (catenary %.3f N, %+.4f%%), "
        "residual %.2e N, "
        "%d Newton iterations\n",
        n, t, t_qs, 100.0 * (t / t_qs - 1.0), sum.residual, sum.iterations);
    EXPECT_LE(sum.residual, 1e-10 * t_qs);  // the round-off floor of the nodal forces
    // The criterion: a nodal force residual below 1e-6 N (the solver's own, with segment
    // vectors formed from reference chords plus offsets). The state stores world coordinates,
    // whose round-off (about 1e-13 m at 900 m) times EA / l0 bounds what a re-evaluation shows.
    EXPECT_LT(sum.residual, 1e-6) << "N = " << n;
    double stored = 0.0;
    for (const auto& line : st.results().node_forces) {
      for (std::size_t k = 1; k + 1 < line.size(); ++k)
        stored = std::max(stored, line[k].norm());
    }
    std::printf(
        "  re-evaluated from the stored world coordinates: largest interior net force %.2e N\n",
        stored);
    if (previous > 0) {
      EXPECT_LT(err, previous) << "N = " << n;
    }
    previous = err;
  }
}

// Issue 16 at every segment count from 10 to 1000, in air and in water (lumped_mass_test runs every
// tenth count in the regular suite): see support/hanging_chain.hpp for the closed form.
TEST(LumpedMassValidation, HangingChainSolvesAtEverySegmentCount) {
  for (const double density : {0.0, 1025.0}) {
    for (int n = 10; n <= 1000; ++n)
      testing::expect_hanging_chain_solves(n, density);
  }
}

// A long chain hanging freely: 1000 m in 2000 m of water, N = 1000, its free end placed 300 m to
// the side in the deck (the equilibrium hangs straight down whatever the deck says).
TEST(LumpedMassValidation, LongChainHangsFreely) {
  testing::HangingChain c;
  c.length = 1000.0;
  c.depth = 2000.0;
  c.segments = 1000;
  c.bottom = {300.0, 0.0, -900.0};
  const testing::HangingChainResult r = testing::solve_hanging_chain(c);
  const double weight = c.weight(System{}.environment.gravity) * c.length;
  std::printf("1000 m chain, N = 1000: %d iterations, top %.3f N (weight %.3f N), shape %.2e m\n",
              r.summary.iterations, r.top_tension, weight, r.shape_error);
  ASSERT_TRUE(r.summary.converged()) << r.summary.message;
  EXPECT_LE(r.summary.iterations, testing::kHangingChainIterations);
  EXPECT_NEAR(r.top_tension, weight, testing::kHangingTensionRtol * weight);
  EXPECT_LE(r.shape_error, testing::kHangingShapeTol);
}

// Chains longer than the height of their fixed top above the seabed, the bottom end free: 300 m
// from 100 m above the seabed hangs 100 m and lies 200 m; from a point on the seabed it lies whole.
// Without friction the lying part carries no tension, the top holds the hanging weight (closed form
// w h; the touchdown node's share of contact makes up to one segment's weight of difference), and
// every lying node between slack segments rests at the static penetration w / (kb d).
TEST(LumpedMassValidation, LongChainHangsAndLiesOnTheSeabed) {
  for (const double height : {100.0, 0.0}) {
    testing::HangingChain c;
    c.depth = 500.0;
    c.length = 300.0;
    c.segments = 300;
    c.top = {0.0, 0.0, -500.0 + height};
    c.bottom = {c.length, 0.0, -500.0};
    DynamicsOptions o;
    o.ic_max_time = 0.0;
    const System s = testing::hanging_chain_system(c);
    const DynamicModel model(s, o);
    DynamicState st = model.make_state({});
    const LumpedMassStaticsSummary sum = model.solve_static(st);
    ASSERT_TRUE(sum.converged()) << sum.message;
    const double w = c.weight(s.environment.gravity), l0 = c.length / c.segments;
    const double rest = w / (s.environment.seabed_stiffness * c.diameter);
    const double top = st.results().node_forces[0].front().norm();
    double lying_tension = 0.0, lying_z = 0.0;
    int lying = 0;
    for (int i = 1; i < c.segments; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (st.results().node_positions[0][k].z() > -500.0 + 0.5 * l0) continue;
      ++lying;
      lying_tension = std::max(lying_tension, st.results().segment_tensions[0][k]);
      if (st.results().segment_tensions[0][k - 1] == 0.0 &&
          st.results().segment_tensions[0][k] == 0.0)
        lying_z =
            std::max(lying_z, std::abs(st.results().node_positions[0][k].z() - (-500.0 - rest)));
    }
    std::printf(
        "chain from %.0f m above the seabed: %d iterations, top %.3f N (w h %.3f N), %d "
        "nodes lying, their largest tension %.2e N, off the rest depth by %.2e m\n",
        height, sum.iterations, top, w * height, lying, lying_tension, lying_z);
    EXPECT_LE(sum.iterations, testing::kHangingChainIterations);
    EXPECT_NEAR(top, w * height, w * l0);
    // Segments of 1 m: the interior nodes of the 300 - h m on the seabed lie (within one).
    EXPECT_GE(lying, static_cast<int>((c.length - height) / l0) - 2);
    constexpr double kLyingTension = 1e-6;  // N: the force tolerance
    EXPECT_LE(lying_tension, kLyingTension);
    constexpr double kRestTol = 1e-9;  // m: the residual over the contact stiffness kb d l0
    EXPECT_LE(lying_z, kRestTol);
  }
}

// The sloped-seabed catenary of ../shared/validation/README.md with the lumped-mass model (N = 100,
// seabed contact normal to the plane): end forces within 0.5% of the exact figures.
TEST(LumpedMassValidation, SlopedSeabedLine) {
  const System s = testing::sloped_seabed_system();
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const DynamicModel model(s, o);
  DynamicState st = model.make_state({});
  const LumpedMassStaticsSummary sum = model.solve_static(st);
  ASSERT_TRUE(sum.converged()) << sum.message;
  const Eigen::Vector3d fa = st.results().node_forces[0].front(),
                        fb = st.results().node_forces[0].back();
  std::printf(
      "sloped seabed, N=100: force on A (%.3f, %.3f) N (exact 670.840, 118.287), on B (%.3f, %.3f) "
      "N (exact "
      "-1309.866, -4494.194)\n",
      fa.x(), fa.z(), fb.x(), fb.z());
  constexpr double kRtol = 0.005;  // the criterion
  EXPECT_NEAR(fb.x(), -1309.865537, kRtol * 1309.865537);
  EXPECT_NEAR(fb.z(), -4494.194286, kRtol * 4494.194286);
  EXPECT_NEAR(fa.norm(), std::hypot(670.840172, 118.287222),
              kRtol * std::hypot(670.840172, 118.287222));
}

// A chain lying straight on a flat seabed along x, 100 m, N = 50, no drag (to isolate the
// friction).
System friction_system(double mu, double static_ratio, PointKind pulled_kind) {
  System s;
  s.environment.depth = 50.0;
  s.environment.friction_axial = s.environment.friction_transverse = mu;
  s.environment.friction_static_ratio = static_ratio;
  LineType t;
  t.name = "chain";
  t.diameter = 0.1;
  t.mass_per_length = 100.0;
  t.axial_stiffness = 1e8;
  t.internal_damping = -0.5;
  s.line_types.push_back(t);
  Point tail, head;
  tail.id = 1;
  tail.kind = PointKind::Free;  // the far end drags freely
  tail.position = {0.0, 0.0, -50.0};
  head.id = 2;
  head.kind = pulled_kind;
  head.position = {100.0, 0.0, -50.0};
  s.points = {tail, head};
  Line l;
  l.id = 1;
  l.anchor = 0;
  l.fairlead = 1;
  l.unstretched_length = 100.0;
  l.segments = 50;
  s.lines.push_back(l);
  return s;
}

TEST(LumpedMassValidation, DraggedLineCarriesKineticFriction) {
  const double mu = 0.6;
  const System s = friction_system(mu, 1.3, PointKind::Vessel);
  DynamicsOptions o;
  o.time_step = 2e-4;
  o.ic_max_time = 0.0;
  const DynamicModel model(s, o);
  Pose p;
  DynamicState st = model.make_state(model.vessel_kinematics(p));
  // Settle onto the seabed, then drag the head along +x at 0.2 m/s for 20 s.
  for (int k = 0; k < 200; ++k)
    model.step(st, model.vessel_kinematics(p), 0.01);
  const double speed = 0.2;
  double sum = 0.0;
  int count = 0;
  for (int k = 1; k <= 2000; ++k) {
    p.translation.x() = speed * 0.01 * k;
    CoupledKinematics next = model.vessel_kinematics(p);
    next.velocities[0] = {speed, 0.0, 0.0};
    model.step(st, next, 0.01);
    if (k > 1000) {  // steady sliding over the last 10 s
      sum += st.results().node_forces[0].back().x();
      ++count;
    }
  }
  const double area = std::numbers::pi * 0.1 * 0.1 / 4;
  const double wet_weight =
      (100.0 - s.environment.water_density * area) * s.environment.gravity * 100.0;
  const double friction = -sum / count;  // the line pulls the head back
  // The head node's half segment hangs on the pulled point (held at the seabed's height, not
  // pressed into it): the length resting on the seabed is L - l0/2.
  const double grounded = wet_weight * (1.0 - 0.5 / 50.0);
  std::printf(
      "dragged line: mean pull %.2f N, mu x submerged weight on the seabed %.2f N (%+.3f%%)\n",
      friction, mu * grounded, 100.0 * (friction / (mu * grounded) - 1.0));
  EXPECT_NEAR(friction, mu * grounded, 0.01 * mu * grounded);  // the 1%
}

// Sticking, not creeping: a pull below the friction limit stretches the line a little and then
// holds it still (a viscous regularisation would creep at a steady speed); a pull beyond the static
// limit makes it slide.
TEST(LumpedMassValidation, StaticFrictionHoldsASmallerPull) {
  const double mu = 0.6, ratio = 1.3;
  const double area = std::numbers::pi * 0.1 * 0.1 / 4;
  // Shares of the static limit: 0.6 (below the kinetic limit 1/1.3 = 0.77: a line that has started
  // to slip locally re-sticks) and 1.2.
  for (const double share_of_static : {0.6, 1.2}) {
    System s = friction_system(mu, ratio, PointKind::Free);
    const double wet_weight =
        (100.0 - s.environment.water_density * area) * s.environment.gravity * 100.0;
    DynamicsOptions o;
    o.time_step = 2e-4;
    o.ic_max_time = 0.0;
    // Let the line settle on the seabed before the pull (a model without the pull, then the same
    // state).
    const DynamicModel settle(s, o);
    DynamicState st = settle.make_state({});
    for (int k = 0; k < 200; ++k)
      settle.step(st, {}, 0.01);
    s.points[1].external_force = {share_of_static * ratio * mu * wet_weight, 0.0, 0.0};
    const DynamicModel model(s, o);
    const double x0 = st.results().point_positions[1].x();
    double x5 = 0.0;
    for (int k = 0; k < 1000; ++k) {  // 10 s of pull
      model.step(st, {}, 0.01);
      if (k == 499) x5 = st.results().point_positions[1].x();
    }
    const double moved = st.results().point_positions[1].x() - x0,
                 creep = st.results().point_positions[1].x() - x5;
    std::printf(
        "pull %.0f%% of the static friction limit: the end moved %.4f m in 10 s, %.2e m in the "
        "last 5 s\n",
        100 * share_of_static, moved, creep);
    if (share_of_static < 1.0) {
      // Only the elastic give: bounded by the stretch the whole pull would cause along the whole
      // line, F L / EA.
      EXPECT_LT(std::abs(moved), s.points[1].external_force.x() * 100.0 / 1e8)
          << "static friction must hold";
      EXPECT_LT(std::abs(creep), 1e-4) << "and without creeping";
    } else {
      EXPECT_GT(moved, 1.0) << "beyond the static limit the line must slide";
    }
  }
}

// A gridded seabed that describes the same 10-degree plane gives the same static line as the plane
// itself.
TEST(LumpedMassValidation, GriddedSeabedEqualsItsPlane) {
  const double slope = std::tan(10.0 * std::numbers::pi / 180.0);
  auto grid = std::make_shared<SeabedGrid>();
  grid->x = {-20.0, 30.0, 80.0};
  grid->y = {-10.0, 10.0};
  for (const double x : grid->x) {
    for (int j = 0; j < 2; ++j)
      grid->z.push_back(-100.0 + slope * x);
  }
  const auto solve = [&](bool gridded) {
    // The sloped-seabed line with a lighter, softer chain and N = 40.
    System s = testing::sloped_seabed_system();
    if (gridded) {
      s.environment.seabed_gradient = {0.0, 0.0};
      s.environment.seabed_grid = grid;
    }
    s.line_types[0].axial_stiffness = 1e9;
    s.line_types[0].mass_per_length = 12.0;
    s.lines[0].segments = 40;
    DynamicsOptions o;
    o.ic_max_time = 0.0;
    const DynamicModel model(s, o);
    DynamicState st = model.make_state({});
    EXPECT_TRUE(model.solve_static(st).converged());
    return st.results().node_forces[0].back();
  };
  const Eigen::Vector3d plane = solve(false), gridded = solve(true);
  EXPECT_LE((plane - gridded).norm(), 1e-6 * plane.norm());
}

// --- The viscoelastic (static-dynamic) model against its exact solutions (docs/theory.md, Section
// 17): one segment between a fixed point and a coupled point whose motion prescribes the strain:
// with no free node, weight and fluid act on the points alone (r-test md_viscoelastic sets gravity
// and density to 0 for the same purpose), and the segment's force is the constitutive law alone.

// EA_s = 1e8 N and EA_D = 1.5e8 N give the static spring EA_1 = EA_D EA_s / (EA_D - EA_s) = 3e8 N.
constexpr double kStaticEa = 1.0e8, kDynamicEa = 1.5e8, kSpringEa1 = 3.0e8;
constexpr double kSegment = 10.0;  // m, the segment's unstretched length

System viscoelastic_segment(double ba, double ba_dynamic, double slope = 0.0) {
  System s;
  s.environment.depth = 100.0;
  LineType t;
  t.name = "rope";
  t.diameter = 0.1;
  t.mass_per_length = 1.0;
  t.axial_stiffness = kStaticEa;
  t.dynamic_axial_stiffness = kDynamicEa;
  t.dynamic_stiffness_slope = slope;
  t.internal_damping = ba;
  t.dynamic_damping = ba_dynamic;
  s.line_types = {t};
  Point a;
  a.id = 1;
  a.position = {0.0, 0.0, -50.0};
  Point b = a;
  b.id = 2;
  b.kind = PointKind::Vessel;
  b.position = {kSegment, 0.0, -50.0};
  s.points = {a, b};
  Line l;
  l.id = 1;
  l.unstretched_length = kSegment;
  l.anchor = 0;
  l.fairlead = 1;
  l.segments = 1;
  s.lines = {l};
  return s;
}

// Drives the segment's strain through `strain(t)` and its rate `rate(t)` from t = 0 (the static
// spring's strain starting at `e1_start`, or at rest when NaN) and calls `check(t, tension, e1)`
// after every coupling step of `dt`.
template <class Strain, class Rate, class Check>
void drive_segment(const System& system, double e1_start, double duration, double dt,
                   const Strain& strain, const Rate& rate, const Check& check) {
  DynamicsOptions o;
  o.time_step = dt;
  o.scheme = TimeScheme::RK4;
  o.ic_max_time = 0.0;
  const DynamicModel model(system, o);
  const auto at = [&](double t) {
    CoupledKinematics k;
    k.positions = {Eigen::Vector3d(kSegment * (1.0 + strain(t)), 0.0, -50.0)};
    k.velocities = {Eigen::Vector3d(kSegment * rate(t), 0.0, 0.0)};
    return k;
  };
  DynamicState st = model.make_state(at(0.0));
  ASSERT_EQ(st.x.size(), 1);  // one segment: no interior node, the static spring's strain alone
  if (!std::isnan(e1_start)) st.x[0] = e1_start;
  model.evaluate(st);
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 1; k <= steps; ++k) {
    model.step(st, at(k * dt), dt);
    check(st.time, st.results().segment_tensions[0][0], st.x[0]);
  }
}

// RK4 on the relaxation's exponential (tau >= 1 s, h = 1e-3 s) is exact to ~1e-13; the strain
// rate at the ends is interpolated linearly within each coupling step: 1e-9 of the force scale.
constexpr double kViscoelasticRtol = 1e-9;
constexpr double kCreepRtol = 1e-8;  // a rate that changes within the step: see the creep test

TEST(ViscoelasticValidation, RelaxationAfterAStepInStrain) {
  // The strain jumps to eps0 at t = 0 and holds: the dashpots give the static spring the share
  // BA_D / (BA + BA_D) of the jump at once, then e1 relaxes to EA_D eps0 / (EA_1 + EA_D) with tau =
  // (BA + BA_D) / (EA_1 + EA_D), and the tension from its peak to the static EA_s eps0.
  const double ba = 3.0e8, ba_d = 1.5e8, eps0 = 0.01;
  const double tau = (ba + ba_d) / (kSpringEa1 + kDynamicEa);
  const double e1_end = kDynamicEa * eps0 / (kSpringEa1 + kDynamicEa);
  const double e1_start = ba_d / (ba + ba_d) * eps0;
  double worst = 0.0, last = 0.0;
  drive_segment(
      viscoelastic_segment(ba, ba_d), e1_start, 5.0 * tau, 1e-3, [&](double) { return eps0; },
      [](double) { return 0.0; },
      [&](double t, double tension, double e1) {
        const double e1_exact = e1_end + (e1_start - e1_end) * std::exp(-t / tau);
        const double rate = -(e1_exact - e1_end) / tau;
        const double exact = kSpringEa1 * e1_exact + ba * rate;
        worst = std::max(worst, std::abs(tension - exact) / (kStaticEa * eps0));
        EXPECT_NEAR(e1, e1_exact, kViscoelasticRtol * eps0) << t;
        last = tension;
      });
  EXPECT_LT(worst, kViscoelasticRtol);
  // After five time constants the tension is the static stiffness's, to exp(-5) of the peak's
  // excess.
  EXPECT_NEAR(last, kStaticEa * eps0, 0.01 * kStaticEa * eps0);
}

TEST(ViscoelasticValidation, CreepUnderAStepInTension) {
  // A tension T0 from t = 0: each Kelvin-Voigt element creeps on its own, e1 = T0 / EA_1 (1 -
  // exp(-EA_1 t / BA)), e2 = T0 / EA_D (1 - exp(-EA_D t / BA_D)). Prescribing the strain e1 + e2
  // (and its rate) must hold the segment's force at T0 and its static spring on e1.
  const double ba = 3.0e8, ba_d = 0.75e8, t0 = 1.0e6;
  const double r1 = kSpringEa1 / ba, r2 = kDynamicEa / ba_d;  // 1/s
  const auto e1 = [&](double t) { return t0 / kSpringEa1 * (1.0 - std::exp(-r1 * t)); };
  const auto e2 = [&](double t) { return t0 / kDynamicEa * (1.0 - std::exp(-r2 * t)); };
  double worst = 0.0, last_strain = 0.0;
  drive_segment(
      viscoelastic_segment(ba, ba_d), 0.0, 5.0, 1e-3, [&](double t) { return e1(t) + e2(t); },
      [&](double t) { return t0 / ba * std::exp(-r1 * t) + t0 / ba_d * std::exp(-r2 * t); },
      [&](double t, double tension, double e1_state) {
        worst = std::max(worst, std::abs(tension - t0) / t0);
        EXPECT_NEAR(e1_state, e1(t), kCreepRtol * t0 / kStaticEa) << t;
        last_strain = e1(t) + e2(t);
      });
  // The prescribed rate is interpolated linearly within each 1 ms coupling step: (r dt)^2 / 8 =
  // 5e-7 of the rate term at r = 2/s, averaged over the step by RK4's stages to about 1e-9.
  EXPECT_LT(worst, kCreepRtol);
  // The creep tends to the static stiffness's strain T0 / EA_s: after 5 s the static spring lacks
  // exp(-5) of its creep T0 / EA_1 (0.22% of T0 / EA_s).
  EXPECT_NEAR(last_strain, t0 / kStaticEa, 0.003 * t0 / kStaticEa);
}

// The tension amplitude over the strain amplitude of a sinusoidal strain eps_m + A sin(w t), fitted
// over the last of `periods` periods (least squares on 1, sin, cos).
double cycle_stiffness(double ba, double ba_d, double omega, int periods) {
  const double eps_m = 0.01, amp = 0.002;
  const double period = 2.0 * std::numbers::pi / omega;
  const double dt = period / 2000.0;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  drive_segment(
      viscoelastic_segment(ba, ba_d), std::nan(""), periods * period, dt,
      [&](double t) { return eps_m + amp * std::sin(omega * t); },
      [&](double t) { return amp * omega * std::cos(omega * t); },
      [&](double t, double tension, double) {
        if (t < (periods - 1) * period - 1e-12) return;
        const Eigen::Vector3d row(1.0, std::sin(omega * t), std::cos(omega * t));
        ata += row * row.transpose();
        atb += row * tension;
      });
  const Eigen::Vector3d c = ata.ldlt().solve(atb);
  return std::hypot(c[1], c[2]) / amp;
}

TEST(ViscoelasticValidation, SlowCyclesTendToTheStaticStiffnessFastOnesToTheDynamic) {
  // The two Kelvin-Voigt elements in series: E*(w) = 1 / (1 / (EA_1 + i w BA) + 1 / (EA_D + i w
  // BA_D)), whose modulus runs from EA_s (w -> 0) to EA_D (w -> infinity with BA_D = 0).
  const double ba = 4.5e8, ba_d = 0.0;  // tau = BA / (EA_1 + EA_D) = 1 s
  const auto exact = [&](double w) {
    const std::complex<double> k1(kSpringEa1, w * ba), k2(kDynamicEa, w * ba_d);
    return std::abs(1.0 / (1.0 / k1 + 1.0 / k2));
  };
  for (const double omega : {0.01, 1.0, 100.0}) {
    const double measured = cycle_stiffness(ba, ba_d, omega, omega > 10.0 ? 100 : 8);
    // The start-up transient decays as exp(-t / tau): after 8 periods of the slower cycles and 100
    // (6.3 s) of the fast one its drift over the fitted period is below 0.1 N of the tension
    // amplitude of 2e5-3e5 N; RK4 at 2000 steps a period and the coupled velocity interpolated
    // linearly within each step are exact to about 1e-8: 1e-6 of EA.
    EXPECT_NEAR(measured, exact(omega), 1e-6 * kStaticEa) << omega;
  }
  // The limits: at w tau = 0.01 and 100 the modulus is within 0.1% of EA_s and of EA_D.
  EXPECT_NEAR(exact(0.01), kStaticEa, 0.001 * kStaticEa);
  EXPECT_NEAR(exact(100.0), kDynamicEa, 0.001 * kDynamicEa);
}

TEST(ViscoelasticValidation, StartsAtRestAndHoldsWithALoadDependentDynamicStiffness) {
  // MoorDyn's static|dynamic|slope form, EA_D = a + b T_m: make_state puts each static spring at
  // rest, so a held strain keeps the static tension EA_s eps at every step.
  const double eps = 0.02;
  drive_segment(
      viscoelastic_segment(4.5e8, 1.0e7, 0.4), std::nan(""), 1.0, 1e-3, [&](double) { return eps; },
      [](double) { return 0.0; },
      [&](double t, double tension, double) {
        EXPECT_NEAR(tension, kStaticEa * eps, 1e-9 * kStaticEa * eps) << t;
      });
}

TEST(ViscoelasticValidation, GenAlphaRefusesViscoelasticLines) {
  DynamicsOptions o;
  o.scheme = TimeScheme::GenAlpha;
  try {
    const DynamicModel model(viscoelastic_segment(4.5e8, 0.0), o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 1: a viscoelastic line type needs an explicit time "
                                         "scheme"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace moorsim
