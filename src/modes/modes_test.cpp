// Unit tests of the linearization (include/moorsim/modes.hpp): the finite-difference stiffness
// against the analytic tangent stiffness (theory D24), the mass read from the model against (D9),
// the damping of a segment, the condensation, and the errors.
#include "moorsim/modes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "moorsim/error.hpp"
#include "support/errors.hpp"
#include "support/pattern.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kStiffnessRtol = 1e-6;  // central differences with the default step
constexpr double kMassRtol = 1e-9;       // the probe loads read the mass up to round-off

// OC3 with added mass and internal damping, at its lumped-mass equilibrium (N = 10 per line).
struct Oc3 {
  DynamicModel model;
  DynamicState state;
};

Oc3 oc3_equilibrium(int segments = 10) {
  System s = testing::oc3();
  s.line_types[0].seabed_friction = 0.0;
  s.line_types[0].added_mass_normal = 1.0;
  s.line_types[0].added_mass_axial = 0.3;
  s.line_types[0].internal_damping = 1e5;
  for (Line& l : s.lines)
    l.segments = segments;
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  DynamicModel model(s, o);
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  EXPECT_TRUE(model.solve_static(st).converged());
  return {std::move(model), std::move(st)};
}

// (D24): the block of segment j between nodes j and j+1.
Mat3 segment_block(const DynamicModel::LineData& d, const Vec3& a, const Vec3& b) {
  const Vec3 dr = b - a;
  const double len = dr.norm();
  const Vec3 q = dr / len;
  const double strain = len / d.segment_length - 1.0;
  if (strain <= 0.0) return Mat3::Zero();
  const double tension = d.ea * strain;
  return d.ea / d.segment_length * q * q.transpose() +
         tension / len * (Mat3::Identity() - q * q.transpose());
}

TEST(Linearize, StiffnessMatchesTheAnalyticTangentStiffness) {
  const Oc3 c = oc3_equilibrium();
  const LinearizedModel lin = linearize(c.model, c.state);
  const auto& d = c.model.lines()[0];
  const auto& r = c.state.results().node_positions[0];
  const Environment& env = c.model.system().environment;
  ASSERT_EQ(lin.unknown_dofs, 3 * 3 * (d.segments - 1));
  ASSERT_EQ(lin.coupled_dofs, 9);
  const double scale = lin.stiffness.cwiseAbs().maxCoeff();
  for (int i = 1; i < d.segments; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // Diagonal: both segments plus the seabed spring of a node below the seabed.
    Mat3 diag = segment_block(d, r[k - 1], r[k]) + segment_block(d, r[k], r[k + 1]);
    const double pen = -env.depth - r[k].z();
    if (pen > 0.0) diag(2, 2) += env.seabed_stiffness * d.diameter * d.segment_length;
    const auto o = static_cast<Eigen::Index>(3 * (i - 1));
    EXPECT_LT((lin.stiffness.block<3, 3>(o, o) - diag).norm(), kStiffnessRtol * scale)
        << "node " << i;
    if (i + 1 < d.segments) {
      const Mat3 off = -segment_block(d, r[k], r[k + 1]);
      EXPECT_LT((lin.stiffness.block<3, 3>(o, o + 3) - off).norm(), kStiffnessRtol * scale)
          << "node " << i;
    }
  }
  // Coupling of the last interior node of line 1 to its fairlead (the first coupled point).
  const auto last = static_cast<Eigen::Index>(3 * (d.segments - 2));
  const Mat3 off = -segment_block(d, r[static_cast<std::size_t>(d.segments - 1)], r.back());
  EXPECT_LT((lin.stiffness.block<3, 3>(last, lin.unknown_dofs) - off).norm(),
            kStiffnessRtol * scale);
  EXPECT_LT(lin.asymmetry, 1e-8);
}

TEST(Linearize, MassIsTheModelsNodalMassWithAddedMass) {
  const Oc3 c = oc3_equilibrium();
  const LinearizedModel lin = linearize(c.model, c.state);
  const auto& d = c.model.lines()[1];
  const auto& r = c.state.results().node_positions[1];
  const double rho = c.model.system().environment.water_density;
  const double v0 = std::numbers::pi * d.diameter * d.diameter / 4.0 * d.segment_length;
  const Eigen::Index first = 3 * (d.segments - 1);  // line 2's first interior node
  for (int i = 1; i < d.segments; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 q = (r[k + 1] - r[k - 1]).normalized();
    // (D9): m l0 I + rho V0 (Ca (I - q q^T) + CaAx q q^T).
    const Mat3 expected = d.mass_per_length * d.segment_length * Mat3::Identity() +
                          rho * v0 *
                              (d.added_mass_normal * (Mat3::Identity() - q * q.transpose()) +
                               d.added_mass_axial * q * q.transpose());
    const auto o = first + 3 * (i - 1);
    EXPECT_LT((lin.mass.block<3, 3>(o, o) - expected).norm(), kMassRtol * expected.norm())
        << "node " << i;
  }
  // Block diagonal.
  EXPECT_DOUBLE_EQ(lin.mass.block(0, 3, 3, lin.unknown_dofs - 3).norm(), 0.0);
}

// The finite-difference step is in its flat range: a step 10x larger or smaller changes K by less
// than 1e-6 of its largest entry.
TEST(Linearize, StiffnessDoesNotDependOnTheStep) {
  const Oc3 c = oc3_equilibrium();
  const LinearizedModel ref = linearize(c.model, c.state);
  const double scale = ref.stiffness.cwiseAbs().maxCoeff();
  for (const double step : {1e-5, 1e-7}) {
    LinearizationOptions options;
    options.relative_step = step;
    const LinearizedModel lin = linearize(c.model, c.state, options);
    EXPECT_LT((lin.stiffness - ref.stiffness).cwiseAbs().maxCoeff(), 1e-6 * scale) << step;
    const Matrix6d k = vessel_stiffness_lumped_mass(c.model, lin);
    const Matrix6d k_ref = vessel_stiffness_lumped_mass(c.model, ref);
    EXPECT_NEAR(k(0, 0), k_ref(0, 0), 1e-6 * k_ref(0, 0)) << step;
  }
}

// A free point's mass: its own mass and added mass plus half of each attached segment's nodal mass
// (D9 with the end segment's tangent).
TEST(Linearize, FreePointMassIncludesHalfOfEachAttachedSegment) {
  System s = testing::oc3_two_segment(20000.0, 5.0);
  s.line_types[0].seabed_friction = 0.0;
  s.line_types[0].added_mass_normal = 1.0;
  s.line_types[0].added_mass_axial = 0.3;
  for (Point& p : s.points)
    if (p.kind == PointKind::Free) p.added_mass = 0.8;
  for (Line& l : s.lines)
    l.segments = 6;
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const DynamicModel model(s, o);
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  ASSERT_TRUE(model.solve_static(st).converged());
  const LinearizedModel lin = linearize(model, st);
  const double rho = s.environment.water_density;
  int checked = 0;
  for (std::size_t b = 0; b < lin.blocks.size(); ++b) {
    const DofBlock& blk = lin.blocks[b];
    if (blk.line >= 0 || s.points[static_cast<std::size_t>(blk.point)].kind != PointKind::Free)
      continue;
    const Point& p = s.points[static_cast<std::size_t>(blk.point)];
    Mat3 expected = (p.mass + rho * p.volume * p.added_mass) * Mat3::Identity();
    for (std::size_t l = 0; l < s.lines.size(); ++l) {
      const auto& d = model.lines()[l];
      const auto& r = st.results().node_positions[l];
      Vec3 q;
      if (d.anchor == blk.point) {
        q = (r[1] - r[0]).normalized();
      } else if (d.fairlead == blk.point) {
        q = (r.back() - r[r.size() - 2]).normalized();
      } else {
        continue;
      }
      const double v0 = std::numbers::pi * d.diameter * d.diameter / 4.0 * d.segment_length;
      expected += 0.5 * (d.mass_per_length * d.segment_length * Mat3::Identity() +
                         rho * v0 *
                             (d.added_mass_normal * (Mat3::Identity() - q * q.transpose()) +
                              d.added_mass_axial * q * q.transpose()));
    }
    const auto o3 = static_cast<Eigen::Index>(3 * b);
    EXPECT_LT((lin.mass.block<3, 3>(o3, o3) - expected).norm(), kMassRtol * expected.norm())
        << "point " << p.id;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST(Linearize, RefusesViscoelasticLines) {
  // Their static-spring strains are states without a block: the modal analysis refuses them.
  System s = testing::oc3();
  s.line_types[0].dynamic_axial_stiffness = 1.5 * s.line_types[0].axial_stiffness;
  s.line_types[0].internal_damping = -0.8;
  for (Line& l : s.lines)
    l.segments = 6;
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const DynamicModel model(s, o);
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  try {
    linearize(model, st);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "line 1: the modal analysis does not cover viscoelastic line types yet"),
              std::string::npos)
        << e.what();
  }
}

TEST(Linearize, DampingOfTheSegments) {
  const Oc3 c = oc3_equilibrium();
  LinearizationOptions options;
  options.damping = true;
  const LinearizedModel lin = linearize(c.model, c.state, options);
  ASSERT_EQ(lin.damping.rows(), lin.stiffness.rows());
  const auto& d = c.model.lines()[0];
  const auto& r = c.state.results().node_positions[0];
  // Internal damping between two suspended nodes: -B / l0 q q^T off the diagonal (no drag at
  // rest).
  const int i = d.segments - 2;
  const Vec3 q = (r[static_cast<std::size_t>(i + 1)] - r[static_cast<std::size_t>(i)]).normalized();
  const Mat3 expected = -d.damping / d.segment_length * q * q.transpose();
  const auto o = static_cast<Eigen::Index>(3 * (i - 1));
  EXPECT_LT((lin.damping.block<3, 3>(o, o + 3) - expected).norm(), 1e-6 * expected.norm());
}

TEST(Linearize, CondensedStiffnessIsSymmetricAndPositive) {
  const Oc3 c = oc3_equilibrium();
  const LinearizedModel lin = linearize(c.model, c.state);
  const Eigen::MatrixXd kc = condensed_coupled_stiffness(lin);
  ASSERT_EQ(kc.rows(), 9);
  EXPECT_LT((kc - kc.transpose()).norm(), 1e-12 * kc.norm());
  const Matrix6d k6 = vessel_stiffness_lumped_mass(c.model, lin);
  EXPECT_GT(k6(0, 0), 0.0);
  EXPECT_GT(k6(2, 2), 0.0);
  EXPECT_GT(k6(5, 5), 0.0);
}

TEST(Linearize, Errors) {
  const Oc3 c = oc3_equilibrium();
  LinearizationOptions o;
  o.max_dofs = 10;
  try {
    (void)linearize(c.model, c.state, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(
        moorsim::testing::contains_pattern(e.what(), "90 degrees of freedom.*dense limit of 10"))
        << e.what();
  }
  o = {};
  o.relative_step = 0.0;
  EXPECT_EQ(testing::input_error_message([&] { (void)linearize(c.model, c.state, o); }),
            "LinearizationOptions::relative_step must be in (0, 0.01], got 0");
  DynamicState foreign = oc3_equilibrium(5).state;
  EXPECT_THROW((void)linearize(c.model, foreign, {}), InputError);
  ModalOptions mo;
  mo.line = 3;
  EXPECT_THROW((void)modal_analysis(c.model, c.state, mo), InputError);
  mo.line = -1;
  mo.count = 0;
  EXPECT_EQ(testing::input_error_message([&] { (void)modal_analysis(c.model, c.state, mo); }),
            "ModalOptions::count must be at least 1, got 0");
}

TEST(ModalAnalysis, LineModesAreHeldAtTheEndsAndOrdered) {
  const Oc3 c = oc3_equilibrium();
  const LinearizedModel lin = linearize(c.model, c.state);
  ModalOptions mo;
  mo.count = 5;
  mo.line = 2;
  const ModalResult r = modal_analysis(c.model, lin, mo);
  ASSERT_EQ(r.modes.size(), 5u);
  EXPECT_EQ(r.dofs, 27);
  for (std::size_t j = 0; j < r.modes.size(); ++j) {
    const Mode& m = r.modes[j];
    EXPECT_EQ(m.dominant_line, 2);
    EXPECT_DOUBLE_EQ(m.dominant_share, 1.0);
    EXPECT_EQ(m.line_shapes[0][3].norm(), 0.0);  // other lines held
    EXPECT_EQ(m.line_shapes[2].front().norm(), 0.0);
    EXPECT_EQ(m.line_shapes[2].back().norm(), 0.0);
    EXPECT_GT(m.frequency, 0.0);
    EXPECT_NEAR(m.period * m.frequency, 1.0, 1e-12);
    EXPECT_NEAR(m.longitudinal_share + m.transverse_share + m.vertical_share, 1.0, 1e-12);
    if (j > 0) {
      EXPECT_GE(m.frequency, r.modes[j - 1].frequency);
    }
  }
  // The system's modes: three identical lines, so the lowest frequency appears three times.
  mo.line = -1;
  mo.count = 3;
  const ModalResult all = modal_analysis(c.model, lin, mo);
  ASSERT_EQ(all.modes.size(), 3u);
  EXPECT_NEAR(all.modes[0].frequency, r.modes[0].frequency, 1e-3 * r.modes[0].frequency);
}

TEST(ModalAnalysis, SummaryGivesTheLargestRelativeResidualOfThePairs) {
  const Oc3 c = oc3_equilibrium();
  const LinearizedModel lin = linearize(c.model, c.state);
  ModalOptions mo;
  mo.count = 6;
  const ModalResult r = modal_analysis(c.model, lin, mo);
  ASSERT_EQ(r.modes.size(), 6u);
  EXPECT_TRUE(r.summary.converged());
  EXPECT_EQ(r.summary.iterations, 0);
  EXPECT_TRUE(r.summary.message.empty());
  // The same residual from the returned shapes (scaled otherwise; the relative residual does not
  // depend on the scale) over the whole system's unknown DOFs.
  double worst = 0.0;
  for (const Mode& m : r.modes) {
    const Eigen::VectorXd kp =
        lin.stiffness.topLeftCorner(lin.unknown_dofs, lin.unknown_dofs) * m.shape;
    const Eigen::VectorXd mp = lin.mass.topLeftCorner(lin.unknown_dofs, lin.unknown_dofs) * m.shape;
    worst = std::max(
        worst, (kp - m.eigenvalue * mp).norm() / (kp.norm() + std::abs(m.eigenvalue) * mp.norm()));
  }
  // A direct solve of 81 DOFs: round-off only, in both (they differ in the rounding of the scaled
  // shapes, not in size).
  EXPECT_GT(r.summary.residual, 0.0);
  EXPECT_LT(r.summary.residual, 1e-10);
  EXPECT_LT(worst, 1e-10);
}

}  // namespace
}  // namespace moorsim
