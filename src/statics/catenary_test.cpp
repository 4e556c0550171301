#include "moorsim/catenary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace moorsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

CatenaryProblem chain(double xf, double zf, double length) {
  CatenaryProblem p;
  p.horizontal_span = xf;
  p.vertical_span = zf;
  p.unstretched_length = length;
  p.axial_stiffness = 7.5e8;
  p.weight_per_length = 800.0;
  p.seabed_clearance = 0.0;
  return p;
}

// Central-difference derivative of the end forces with respect to (XF, height of A, height of B).
struct FdStiffness {
  Eigen::Matrix<double, 2, 3> a, b;
};
FdStiffness finite_difference(const CatenaryProblem& p, double step, int skip_column) {
  FdStiffness k;
  k.a.setZero();
  k.b.setZero();
  for (int j = 0; j < 3; ++j) {
    if (j == skip_column) continue;
    CatenaryProblem plus = p, minus = p;
    if (j == 0) {
      plus.horizontal_span += step;
      minus.horizontal_span -= step;
    } else if (j == 1) {  // raise A: the vertical span shrinks and A's clearance grows
      plus.vertical_span -= step;
      minus.vertical_span += step;
      if (std::isfinite(p.seabed_clearance)) {
        plus.seabed_clearance += step;
        minus.seabed_clearance -= step;
      }
    } else {
      plus.vertical_span += step;
      minus.vertical_span -= step;
    }
    const CatenarySolution sp = solve_catenary(plus), sm = solve_catenary(minus);
    EXPECT_TRUE(sp.converged() && sm.converged()) << sp.message << sm.message;
    k.a.col(j) = (sp.force_on_a - sm.force_on_a) / (2 * step);
    k.b.col(j) = (sp.force_on_b - sm.force_on_b) / (2 * step);
  }
  return k;
}

// Columns compared: all three, except d/d(height of A) when A rests on the seabed (lifting it
// changes the form).
void expect_stiffness_matches_fd(const CatenaryProblem& p, double step, double rtol) {
  const bool a_on_seabed = p.seabed_clearance == 0.0;
  const CatenarySolution s = solve_catenary(p);
  ASSERT_TRUE(s.converged()) << s.message;
  const FdStiffness fd = finite_difference(p, step, a_on_seabed ? 1 : -1);
  const double scale = std::max(fd.b.cwiseAbs().maxCoeff(), fd.a.cwiseAbs().maxCoeff());
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (a_on_seabed && j == 1) continue;
      EXPECT_NEAR(s.stiffness_b(i, j), fd.b(i, j), rtol * scale)
          << "b(" << i << "," << j << ") " << to_string(s.kind);
      EXPECT_NEAR(s.stiffness_a(i, j), fd.a(i, j), rtol * scale)
          << "a(" << i << "," << j << ") " << to_string(s.kind);
    }
  }
}

TEST(Catenary, SuspendedHasZeroSeabedLengthAndBalancesWeight) {
  CatenaryProblem p = chain(400, 200, 450);
  p.seabed_clearance = kInf;
  const CatenarySolution s = solve_catenary(p);
  ASSERT_TRUE(s.converged());
  EXPECT_EQ(s.kind, CatenaryProfileKind::Suspended);
  // Vertical equilibrium of the whole line: fAV + fBV + w L = 0 and horizontal balance.
  EXPECT_NEAR(s.force_on_a.y() + s.force_on_b.y(), -p.weight_per_length * p.unstretched_length,
              1e-6);
  EXPECT_NEAR(s.force_on_a.x() + s.force_on_b.x(), 0.0, 1e-6);
  EXPECT_LT(s.iterations, 20);
}

TEST(Catenary, JacobiansMatchFiniteDifferences) {
  CatenaryProblem suspended = chain(400, 200, 450);
  suspended.seabed_clearance = kInf;
  expect_stiffness_matches_fd(suspended, 1e-4, 1e-5);

  expect_stiffness_matches_fd(chain(400, 200, 500), 1e-4, 1e-5);  // resting on the seabed

  CatenaryProblem friction = chain(400, 200, 500);
  friction.seabed_friction = 0.1;
  expect_stiffness_matches_fd(friction, 1e-4, 1e-5);

  CatenaryProblem held = chain(400, 200, 500);  // friction takes all of H before the anchor
  held.seabed_friction = 5.0;
  expect_stiffness_matches_fd(held, 1e-4, 1e-5);

  CatenaryProblem buoyant = chain(40, 20, 100);
  buoyant.weight_per_length = -881.0;
  buoyant.seabed_clearance = kInf;
  expect_stiffness_matches_fd(buoyant, 1e-4, 1e-5);

  CatenaryProblem below = chain(400, -200, 450);  // anchor above its fairlead
  below.seabed_clearance = kInf;
  expect_stiffness_matches_fd(below, 1e-4, 1e-5);

  CatenaryProblem u = chain(100, 0, 130);  // U shape
  u.weight_per_length = 100;
  u.axial_stiffness = 1e12;
  u.seabed_clearance = 20;
  expect_stiffness_matches_fd(u, 1e-5, 1e-5);

  CatenaryProblem u_asym = chain(100, 15, 125);  // a U with H > 0, ends at different heights
  u_asym.weight_per_length = 100;
  u_asym.axial_stiffness = 1e9;
  u_asym.seabed_clearance = 10;
  const CatenarySolution su = solve_catenary(u_asym);
  ASSERT_EQ(su.kind, CatenaryProfileKind::UShape);
  ASSERT_GT(su.horizontal_tension, 0.0);
  expect_stiffness_matches_fd(u_asym, 1e-5, 1e-5);

  expect_stiffness_matches_fd(chain(100, 50, 2000), 1e-4, 1e-5);  // slack on the seabed (H = 0)
  CatenaryProblem vertical = chain(0.0, 100, 99);  // taut vertical: vertical stiffness only
  vertical.seabed_clearance = kInf;
  const CatenarySolution sv = solve_catenary(vertical);
  ASSERT_TRUE(sv.converged());
  CatenaryProblem vp = vertical, vm = vertical;
  vp.vertical_span += 1e-4;
  vm.vertical_span -= 1e-4;
  EXPECT_NEAR(sv.stiffness_b(1, 2),
              (solve_catenary(vp).force_on_b.y() - solve_catenary(vm).force_on_b.y()) / 2e-4,
              1e-5 * std::abs(sv.stiffness_b(1, 2)));

  for (const double slope : {0.1, -0.08}) {  // grounded on a slope, with and without friction
    CatenaryProblem sloped = chain(400, 200, 500);
    sloped.seabed_slope = slope;
    expect_stiffness_matches_fd(sloped, 1e-4, 1e-5);
    sloped.seabed_friction = 0.3;
    expect_stiffness_matches_fd(sloped, 1e-4, 1e-5);
  }

  CatenaryProblem taut = chain(300, 300, 420);
  taut.seabed_clearance = kInf;
  expect_stiffness_matches_fd(taut, 1e-5, 1e-5);
}

TEST(Catenary, AnchorAboveFairleadIsTheMirrorImage) {
  // B lower than A on the seabed: the same physical line as A lower, with the roles of the ends
  // exchanged.
  CatenaryProblem up = chain(400, 200, 500);
  const CatenarySolution su = solve_catenary(up);
  CatenaryProblem down = up;
  down.vertical_span = -200;
  down.seabed_clearance = 200;  // A is 200 m above the seabed, B is on it
  const CatenarySolution sd = solve_catenary(down);
  ASSERT_TRUE(su.converged() && sd.converged());
  EXPECT_EQ(sd.kind, CatenaryProfileKind::SeabedContact);
  EXPECT_NEAR(sd.force_on_b.x(), -su.force_on_a.x(), 1e-6);
  EXPECT_NEAR(sd.force_on_b.y(), su.force_on_a.y(), 1e-6);
  EXPECT_NEAR(sd.force_on_a.x(), -su.force_on_b.x(), 1e-6);
  EXPECT_NEAR(sd.force_on_a.y(), su.force_on_b.y(), 1e-6);
  // The upper end A is pulled down and toward B (negative horizontal force in A's plane axis? no:
  // toward B is +).
  EXPECT_GT(sd.force_on_a.x(), 0.0);
  EXPECT_LT(sd.force_on_a.y(), 0.0);
  EXPECT_NEAR(sd.seabed_length, su.seabed_length, 1e-9);
}

TEST(Catenary, VeryLongLineLiesSlackOnTheSeabed) {
  CatenaryProblem p = chain(100, 50, 2000);
  const CatenarySolution s = solve_catenary(p);
  ASSERT_TRUE(s.converged()) << s.message;
  EXPECT_EQ(s.kind, CatenaryProfileKind::SeabedContact);
  EXPECT_NEAR(s.horizontal_tension, 0.0, 1e-9);
  // The hanging part is vertical: V = w Lh with Lh + w Lh^2 / (2 EA) = 50 m.
  const double v = s.vertical_tension, w = 800.0, ea = 7.5e8;
  EXPECT_NEAR(v / w + v * v / (2 * ea * w), 50.0, 1e-9);
  EXPECT_NEAR(s.seabed_length, 2000 - v / w, 1e-9);
  // Just below the slack limit the Newton solution joins it continuously.
  CatenaryProblem q = chain(1949.9, 50, 2000);
  const CatenarySolution t = solve_catenary(q);
  ASSERT_TRUE(t.converged());
  EXPECT_LT(t.horizontal_tension, 2e4);
}

TEST(Catenary, VerticalLines) {
  CatenaryProblem hang = chain(0.0, 100, 100);
  hang.seabed_clearance = kInf;
  const CatenarySolution s = solve_catenary(hang);
  ASSERT_TRUE(s.converged());
  // Taut vertical line: stretched by its own weight plus the end force.
  EXPECT_NEAR(s.horizontal_tension, 0.0, 0.0);
  EXPECT_NEAR(s.force_on_a.y() + s.force_on_b.y(), -800.0 * 100, 1e-6);

  CatenaryProblem slack = chain(0.0, 100, 300);  // on the seabed below the fairlead
  const CatenarySolution t = solve_catenary(slack);
  ASSERT_TRUE(t.converged());
  const double v = t.vertical_tension, w = 800.0, ea = 7.5e8;
  EXPECT_NEAR(v / w + v * v / (2 * ea * w), 100.0, 1e-9);
  EXPECT_NEAR(t.seabed_length, 300 - v / w, 1e-9);

  // A folded vertical line hanging from both ends (no seabed), and a buoyant one floating up to a
  // vertex.
  CatenaryProblem fold = chain(0.0, 100, 300);
  fold.seabed_clearance = kInf;
  const CatenarySolution f = solve_catenary(fold);
  ASSERT_TRUE(f.converged()) << f.message;
  // Legs of (L + ZF)/2 = 200 m and 100 m (less their stretch): V ~ 200 w, Va ~ -100 w.
  EXPECT_NEAR(f.vertical_tension, 800.0 * 200, 800.0 * 0.1);
  EXPECT_NEAR(f.force_on_a.y(), -800.0 * 100, 800.0 * 0.1);
  EXPECT_NEAR(f.force_on_a.y() + f.force_on_b.y(), -800.0 * 300, 1e-6);
  CatenaryProblem floating = fold;
  floating.weight_per_length = -800.0;
  const CatenarySolution fl = solve_catenary(floating);
  ASSERT_TRUE(fl.converged());
  EXPECT_NEAR(fl.force_on_a.y() + fl.force_on_b.y(), 800.0 * 300, 1e-6);
  // The fold reaching the seabed lies on it (a slack U).
  CatenaryProblem grounded_fold = fold;
  grounded_fold.seabed_clearance = 50;
  const CatenarySolution gf = solve_catenary(grounded_fold);
  ASSERT_TRUE(gf.converged());
  EXPECT_EQ(gf.kind, CatenaryProfileKind::UShape);
  const auto hanging = [](double z) { return 2 * z / (1 + std::sqrt(1 + 2 * 800.0 * z / 7.5e8)); };
  EXPECT_NEAR(gf.seabed_length, 300 - hanging(50) - hanging(150), 1e-9);

  // Near-vertical converges and approaches the vertical answer.
  CatenaryProblem near = chain(1e-3, 100, 300);
  const CatenarySolution u = solve_catenary(near);
  ASSERT_TRUE(u.converged()) << u.message;
  EXPECT_NEAR(u.vertical_tension, t.vertical_tension, 1.0);
}

TEST(Catenary, NearlyWeightlessLineJoinsTheStraightSpring) {
  CatenaryProblem p = chain(300, 400, 499.0);
  p.seabed_clearance = kInf;
  p.weight_per_length = 1e-9;
  const CatenarySolution s = solve_catenary(p);
  p.weight_per_length = 0.0;
  const CatenarySolution straight = solve_catenary(p);
  ASSERT_TRUE(s.converged() && straight.converged());
  EXPECT_EQ(straight.kind, CatenaryProfileKind::Straight);
  const double t = 7.5e8 * (500.0 - 499.0) / 499.0;
  EXPECT_NEAR(straight.tension_b(), t, 1e-6 * t);
  EXPECT_NEAR(s.tension_b(), t, 1e-6 * t);
}

TEST(Catenary, LinearSpringIsTensionOnly) {
  CatenaryProblem p = chain(30, 40, 49);
  p.linear_spring = true;
  const CatenarySolution s = solve_catenary(p);
  EXPECT_EQ(s.kind, CatenaryProfileKind::Straight);
  EXPECT_NEAR(s.tension_b(), 7.5e8 / 49.0, 1e-6);
  p.unstretched_length = 51;
  const CatenarySolution slack = solve_catenary(p);
  EXPECT_EQ(slack.kind, CatenaryProfileKind::Slack);
  EXPECT_EQ(slack.tension_b(), 0.0);
}

TEST(Catenary, InvalidInputIsReportedNotThrown) {
  CatenaryProblem p = chain(100, 50, -1);
  const CatenarySolution s = solve_catenary(p);
  EXPECT_EQ(s.status, SolverStatus::InvalidInput);
  EXPECT_NE(s.message.find("length"), std::string::npos);
  p = chain(std::numeric_limits<double>::quiet_NaN(), 50, 100);
  EXPECT_EQ(solve_catenary(p).status, SolverStatus::InvalidInput);
}

TEST(Catenary, WarmStartConvergesInFewIterations) {
  const CatenaryProblem p = chain(400, 200, 500);
  const CatenarySolution cold = solve_catenary(p);
  CatenaryProblem q = p;
  q.horizontal_span += 0.5;
  const CatenarySolution warm = solve_catenary(q, {}, &cold.unknowns);
  ASSERT_TRUE(warm.converged());
  EXPECT_LE(warm.iterations, 4);
  const CatenarySolution again = solve_catenary(p, {}, &cold.unknowns);
  EXPECT_LE(again.iterations, 1);
}

TEST(Catenary, ProfileEndsAtTheSpans) {
  for (const CatenaryProblem& p : {chain(400, 200, 500), chain(400, 200, 450)}) {
    const CatenarySolution s = solve_catenary(p);
    const auto prof = catenary_profile(p, s, 50);
    ASSERT_EQ(prof.size(), 50u);
    EXPECT_NEAR(prof.front().horizontal, 0.0, 1e-9);
    EXPECT_NEAR(prof.front().vertical, 0.0, 1e-9);
    EXPECT_NEAR(prof.back().horizontal, p.horizontal_span, 1e-6);
    EXPECT_NEAR(prof.back().vertical, p.vertical_span, 1e-6);
    EXPECT_NEAR(prof.back().tension, s.tension_b(), 1e-6 * s.tension_b());
    EXPECT_NEAR(prof.front().tension, s.tension_a(), 1e-6 * s.tension_b());
    for (const auto& q : prof)
      EXPECT_GE(q.vertical, -1e-9);
  }
}

}  // namespace
}  // namespace moorsim
