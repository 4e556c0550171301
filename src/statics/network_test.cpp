#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "moorsim/builder.hpp"
#include "moorsim/statics.hpp"
#include "statics/catenary_math.hpp"
#include "statics/network_detail.hpp"
#include "support/errors.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

using testing::oc3;
using testing::oc3_two_segment;

// Load (Fx..Mz) after solving at `pose`, from a fresh copy of `warm`.
Vector6d load_at(const System& s, const Pose& pose, StaticsState warm) {
  const StaticsSummary sum = solve_statics(s, pose, warm);
  EXPECT_TRUE(sum.converged()) << sum.message;
  return warm.results().vessel_load;
}

// K_ij = -dLoad_i/dq_j by central differences of full re-solves; rotations as small world-axis
// rotations applied on top of the pose (the convention of vessel_stiffness).
Matrix6d fd_stiffness(const System& s, const Pose& pose, const StaticsState& base, double step) {
  Matrix6d k;
  for (int j = 0; j < 6; ++j) {
    Pose plus = pose, minus = pose;
    if (j < 3) {
      plus.translation[j] += step;
      minus.translation[j] -= step;
    } else {
      const auto rotated = [&](double angle) {
        const Eigen::Matrix3d r =
            Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(j - 3)).toRotationMatrix() *
            pose.rotation_matrix();
        // Back to roll-pitch-yaw (R = Rz Ry Rx).
        Pose p = pose;
        p.rotation = {std::atan2(r(2, 1), r(2, 2)), -std::asin(r(2, 0)),
                      std::atan2(r(1, 0), r(0, 0))};
        return p;
      };
      plus = rotated(step);
      minus = rotated(-step);
    }
    k.col(j) = -(load_at(s, plus, base) - load_at(s, minus, base)) / (2 * step);
  }
  return k;
}

void expect_matrix_near(const Matrix6d& a, const Matrix6d& b, double rtol, const char* what) {
  const double scale_f = b.topLeftCorner<3, 3>().cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      // Entries mix N/m, N and N m: scale each by its row and column sizes.
      const double scale = std::sqrt(std::abs(b(i, i) * b(j, j))) + 1e-3 * scale_f;
      EXPECT_NEAR(a(i, j), b(i, j), rtol * scale) << what << " K(" << i + 1 << "," << j + 1 << ")";
    }
  }
}

TEST(Network, LineBlocksMatchFiniteDifferences) {
  const System s = testing::oc3_two_segment();
  StaticsState st = make_statics_state(s);
  ASSERT_TRUE(solve_statics(s, Pose{}, st).converged());
  for (int l = 0; l < 2; ++l) {
    const Line& line = s.lines[l];
    const Eigen::Vector3d ra = st.point_positions[line.anchor],
                          rb = st.point_positions[line.fairlead];
    LineStatics ls = st.results().lines[l];
    Eigen::Matrix3d blocks[4];
    detail::evaluate_line(s, l, ra, rb, {}, ls, blocks);
    const double h = 1e-4;
    const bool a_on_seabed = ra.z() <= -s.environment.depth;
    for (int end = 0; end < 2; ++end) {
      for (int c = 0; c < 3; ++c) {
        if (end == 0 && c == 2 && a_on_seabed) continue;  // lifting a grounded end changes the form
        Eigen::Vector3d pa = ra, pb = rb, ma = ra, mb = rb;
        (end == 0 ? pa : pb)[c] += h;
        (end == 0 ? ma : mb)[c] -= h;
        LineStatics lp = st.results().lines[l], lm = st.results().lines[l];
        detail::evaluate_line(s, l, pa, pb, {}, lp, nullptr);
        detail::evaluate_line(s, l, ma, mb, {}, lm, nullptr);
        const Eigen::Vector3d dfa = (lp.force_on_anchor - lm.force_on_anchor) / (2 * h);
        const Eigen::Vector3d dfb = (lp.force_on_fairlead - lm.force_on_fairlead) / (2 * h);
        const double scale = blocks[3].cwiseAbs().maxCoeff();
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(blocks[end](r, c), dfa[r], 1e-5 * scale)
              << "line " << l << " dFA/dr" << end << c;
          EXPECT_NEAR(blocks[2 + end](r, c), dfb[r], 1e-5 * scale)
              << "line " << l << " dFB/dr" << end << c;
        }
      }
    }
  }
}

TEST(Network, TwoSegmentsWithoutMassEqualOneLine) {
  const System one = oc3();
  StaticsState s1 = make_statics_state(one);
  ASSERT_TRUE(solve_statics(one, Pose{}, s1).converged());
  const System two = oc3_two_segment();
  StaticsState s2 = make_statics_state(two);
  const StaticsSummary sum = solve_statics(two, Pose{}, s2);
  ASSERT_TRUE(sum.converged()) << sum.message;
  EXPECT_LE(sum.residual, 1e-6);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d f1 = s1.results().lines[k].force_on_fairlead,
                          f2 = s2.results().lines[2 * k + 1].force_on_fairlead;
    EXPECT_NEAR((f1 - f2).norm(), 0.0, 1e-6 * f1.norm()) << "line " << k + 1;
    const Eigen::Vector3d a1 = s1.results().lines[k].force_on_anchor,
                          a2 = s2.results().lines[2 * k].force_on_anchor;
    EXPECT_NEAR((a1 - a2).norm(), 0.0, 1e-6 * f1.norm());
  }
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(s1.results().vessel_load[i], s2.results().vessel_load[i], 1e-6 * 2e6);
}

TEST(Network, ClumpWeightAndBuoyConverge) {
  for (const auto& [mass, volume] : {std::pair{20000.0, 0.0}, std::pair{0.0, 20.0}}) {
    const System s = oc3_two_segment(mass, volume);
    StaticsState st = make_statics_state(s);
    const StaticsSummary sum = solve_statics(s, Pose{}, st);
    ASSERT_TRUE(sum.converged()) << sum.message;
    // Equilibrium of each free point: line forces balance weight and buoyancy (a point resting on
    // the seabed has the seabed's reaction besides).
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d net =
          st.results().point_forces[6 + k] + s.points[6 + k].applied_force(s.environment);
      EXPECT_LE(net.head<2>().cwiseAbs().maxCoeff(), 1e-6);
      if (st.point_grounded[6 + k]) {
        EXPECT_LT(net.z(), 0.0);
      } else {
        EXPECT_LE(std::abs(net.z()), 1e-6);
      }
    }
    // Heavier mid-points pull the vessel down more, buoys less, than the plain lines.
    StaticsState plain = make_statics_state(oc3_two_segment());
    solve_statics(oc3_two_segment(), Pose{}, plain);
    if (mass > 0) {
      EXPECT_LT(st.results().vessel_load[2], plain.results().vessel_load[2]);
    } else {
      EXPECT_GT(st.results().vessel_load[2], plain.results().vessel_load[2]);
    }
  }
}

TEST(Network, HeavyClumpRestsOnTheSeabed) {
  const System s = oc3_two_segment(4.0e6, 0.0);  // 4000 t: far more than the lines can hold up
  StaticsState st = make_statics_state(s);
  const StaticsSummary sum = solve_statics(s, Pose{}, st);
  ASSERT_TRUE(sum.converged()) << sum.message;
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(st.point_grounded[6 + k]);
    EXPECT_DOUBLE_EQ(st.point_positions[6 + k].z(), -320.0);
  }
}

TEST(Network, StiffnessMatchesFiniteDifferenceResolve) {
  for (const System& s : {oc3(), oc3_two_segment(), oc3_two_segment(20000.0, 0.0)}) {
    for (const Pose& pose : {Pose{}, Pose{{10.0, -5.0, 2.0}, {0.02, -0.03, 0.1}}}) {
      StaticsState st = make_statics_state(s);
      ASSERT_TRUE(solve_statics(s, pose, st).converged());
      const Matrix6d k = vessel_stiffness(s, st);
      const Matrix6d fd = fd_stiffness(s, pose, st, 1e-4);
      expect_matrix_near(k, fd, 2e-5, "stiffness");
    }
  }
}

TEST(Network, PoseRotatesVesselPoints) {
  Pose p;
  p.rotation = {0.0, 0.0, std::numbers::pi / 2};
  const Eigen::Vector3d w = p.to_world({1.0, 0.0, -5.0});
  EXPECT_NEAR(w.x(), 0.0, 1e-15);
  EXPECT_NEAR(w.y(), 1.0, 1e-15);
  EXPECT_NEAR(w.z(), -5.0, 1e-15);
  // A positive yaw of OC3 meets a restoring (negative) yaw moment and no net force; a full turn
  // changes nothing.
  const System s = oc3();
  StaticsState a = make_statics_state(s), b = make_statics_state(s);
  Pose yawed;
  yawed.rotation.z() = 0.1;
  ASSERT_TRUE(solve_statics(s, yawed, a).converged());
  EXPECT_LT(a.results().vessel_load[5], 0.0);
  EXPECT_NEAR(a.results().vessel_load[0], 0.0, 1e-6);
  yawed.rotation.z() = 0.1 + 2 * std::numbers::pi;
  ASSERT_TRUE(solve_statics(s, yawed, b).converged());
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(a.results().vessel_load[i], b.results().vessel_load[i], 1e-6 * 2e6);
}

TEST(Network, RejectsForeignStateAndBadPose) {
  const System s = oc3();
  StaticsState st = make_statics_state(oc3_two_segment());
  EXPECT_THROW(solve_statics(s, Pose{}, st), InputError);
  StaticsState ok = make_statics_state(s);
  Pose bad;
  bad.translation.x() = std::nan("");
  EXPECT_THROW(solve_statics(s, bad, ok), InputError);
}

TEST(Network, LineStretchOfAWeightlessLineIsItsSpan) {
  // A neutrally buoyant line is straight: tension EA (span / L - 1) all along, stretched to the
  // span.
  System s = oc3();
  LineType& t = s.line_types[0];
  t.mass_per_length = s.environment.water_density * std::numbers::pi * t.diameter * t.diameter / 4;
  StaticsState state = make_statics_state(s);
  ASSERT_TRUE(solve_statics(s, Pose{}, state).converged());
  const std::vector<LineStretch> stretch = line_stretch(s, state);
  ASSERT_EQ(stretch.size(), s.lines.size());
  for (std::size_t l = 0; l < s.lines.size(); ++l) {
    const double span =
        (state.results().lines[l].fairlead_position - state.results().lines[l].anchor_position)
            .norm();
    const double length = s.lines[l].unstretched_length;
    if (span <= length) continue;  // slack: not this test's case
    EXPECT_NEAR(stretch[l].stretched_length, span, 1e-6 * span);
    EXPECT_NEAR(stretch[l].max_strain, span / length - 1.0, 1e-9);
    EXPECT_EQ(stretch[l].seabed_length, 0.0);
  }
}

TEST(Network, LineStretchOfTheOc3Catenary) {
  // OC3: the largest tension is the fairlead's, and the stretch lies between that of the anchor
  // tension and that of the fairlead tension over the whole length.
  const System s = oc3();
  StaticsState state = make_statics_state(s);
  ASSERT_TRUE(solve_statics(s, Pose{}, state).converged());
  const std::vector<LineStretch> stretch = line_stretch(s, state);
  const double ea = s.line_types[0].axial_stiffness;
  for (std::size_t l = 0; l < s.lines.size(); ++l) {
    const LineStatics& line = state.results().lines[l];
    const double length = s.lines[l].unstretched_length;
    EXPECT_EQ(stretch[l].id, s.lines[l].id);
    EXPECT_NEAR(stretch[l].max_tension, line.force_on_fairlead.norm(),
                1e-9 * line.force_on_fairlead.norm());
    EXPECT_NEAR(stretch[l].max_strain, stretch[l].max_tension / ea, 1e-15);
    EXPECT_GT(stretch[l].stretched_length - length, length * line.force_on_anchor.norm() / ea);
    EXPECT_LT(stretch[l].stretched_length - length, length * stretch[l].max_strain);
    EXPECT_EQ(stretch[l].seabed_length, line.catenary.seabed_length);
  }
}

// The fairlead tension of line `l` of `system` solved with the vessel at rest, after checking that
// the solved (H, V) satisfy the elastic catenary equations of docs/theory.md for the line's
// unstretched length and the span between its ends as the system now has them: the re-solve used
// the edited values.
double checked_fairlead_tension(const System& system, std::size_t l) {
  StaticsState state = make_statics_state(system);
  const StaticsSummary sum = solve_statics(system, Pose{}, state);
  EXPECT_TRUE(sum.converged()) << sum.message;
  const Line& line = system.lines[l];
  const LineType& type = system.line_types[static_cast<std::size_t>(line.type)];
  const Eigen::Vector3d a = system.points[static_cast<std::size_t>(line.anchor)].position;
  const Eigen::Vector3d b = system.points[static_cast<std::size_t>(line.fairlead)].position;
  const double span = std::hypot(b.x() - a.x(), b.y() - a.y()), height = b.z() - a.z();
  const CatenarySolution& c = state.results().lines[l].catenary;
  const double w = type.submerged_weight_per_length(system.environment);
  double x = 0.0, z = 0.0;
  if (c.kind == CatenaryProfileKind::SeabedContact) {
    const auto spans =
        detail::contact_spans(c.horizontal_tension, c.vertical_tension, w, line.unstretched_length,
                              type.axial_stiffness, type.seabed_friction);
    x = spans.x;
    z = spans.z;
  } else {
    EXPECT_EQ(c.kind, CatenaryProfileKind::Suspended);
    const auto spans = detail::suspended_spans(c.horizontal_tension, c.vertical_tension, w,
                                               line.unstretched_length, type.axial_stiffness);
    x = spans.x;
    z = spans.z;
  }
  // The solver's span tolerance (1e-15 of the length, 1000 times that where round-off stops it).
  constexpr double kSpanTolerance = 1e-9;
  EXPECT_NEAR(x, span, kSpanTolerance * line.unstretched_length);
  EXPECT_NEAR(z, height, kSpanTolerance * line.unstretched_length);
  return c.tension_b();
}

TEST(Network, EditedLengthAndAnchorAreResolvedAsTheCatenaryPredicts) {
  SystemBuilder edit(oc3());
  const LineHandle line = edit.line_with_id(1);
  const PointHandle anchor = edit.point_with_id(1);
  const double base = checked_fairlead_tension(edit.build(), 0);
  // A shorter line lifts more chain off the seabed: the fairlead tension rises, and keeps rising.
  double previous = base;
  for (const double length : {895.0, 885.0, 875.0}) {
    edit.set_line_length(line, length);
    const double t = checked_fairlead_tension(edit.build(), 0);
    EXPECT_GT(t, previous) << "length " << length;
    previous = t;
  }
  // Back to the deck's length, the deck's tension; the other lines never changed.
  edit.set_line_length(line, 902.2);
  EXPECT_DOUBLE_EQ(checked_fairlead_tension(edit.build(), 0), base);
  // The anchor moved out by 5 m: the same effect as a shorter line.
  edit.set_point_position(anchor, {858.87, 0.0, -320.0});
  const System moved = edit.build();
  EXPECT_GT(checked_fairlead_tension(moved, 0), base);
  EXPECT_DOUBLE_EQ(checked_fairlead_tension(moved, 1), checked_fairlead_tension(oc3(), 1));
}

// Every options struct of the statics names its bad setting, and each solve checks its options
// first: solve_statics throws, solve_catenary (which never throws) reports InvalidInput.
TEST(Network, BadOptionsNameTheSetting) {
  const System s = testing::oc3();
  StaticsState st = make_statics_state(s);
  StaticsOptions o;
  o.force_tolerance = -1.0;
  EXPECT_EQ(testing::input_error_message([&] { solve_statics(s, Pose{}, st, o); }),
            "StaticsOptions::force_tolerance must be positive and finite, got -1");
  o = {};
  o.line.tolerance = 0.5;
  EXPECT_EQ(testing::input_error_message([&] { solve_statics(s, Pose{}, st, o); }),
            "CatenaryOptions::tolerance must be in (0, 0.01), got 0.5");
  CatenaryOptions c;
  c.max_iterations = 0;
  CatenaryProblem p;
  p.horizontal_span = 800.0;
  p.vertical_span = 250.0;
  p.unstretched_length = 900.0;
  p.axial_stiffness = 3.8e8;
  p.weight_per_length = 700.0;
  const CatenarySolution solution = solve_catenary(p, c);
  EXPECT_EQ(solution.status, SolverStatus::InvalidInput);
  EXPECT_EQ(solution.message, "CatenaryOptions::max_iterations must be in [1, 100000], got 0");
  EXPECT_TRUE(solve_catenary(p).converged()) << solution.message;  // the problem itself is fine
}

}  // namespace
}  // namespace moorsim
