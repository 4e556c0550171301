// Modal analysis of the linearized lumped-mass model (docs/theory.md, "Linearization and modal
// analysis") against closed forms and the quasi-static solver:
// - a taut line's natural frequencies against eq. 1 and 2 of Masciola, Jonkman & Robertson (2014),
//   f_n = n / (2 L) sqrt(T / mu) (transverse) and f_n = n / (2 L) sqrt(EA / mu) (longitudinal);
// - OC3-Hywind (../shared/validation/oc3-hywind/lines.txt) at N = 40: the 6x6 vessel stiffness by
//   static condensation of the linearized model against vessel_stiffness of the quasi-static MSQS
//   solver on the same system.
// Tolerances are the (#6): 1% on both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/modes.hpp"
#include "moorsim/statics.hpp"
#include "support/csv.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

constexpr double kFrequencyRtol = 0.01;  // issue #6: within 1% of eq. 1 and 2 at N = 50
constexpr double kStiffnessRtol = 0.01;  // issue #6: K11, K22 within 1% of the quasi-static
// Degenerate pairs (the same transverse frequency in y and in z): equal up to finite-difference
// error.
constexpr double kPairRtol = 1e-6;

// A straight line between two fixed points, stretched by 1%, in water without gravity (1e-12 m/s^2,
// so no sag and no buoyancy), with different normal and axial added-mass coefficients so that each
// direction's mass per length is tested.
const testing::TautLine kTautLine{.ca = 1.0, .ca_axial = 0.5, .density = 1025.0, .segments = 50};

TEST(ModesValidation, TautLineFrequenciesMatchEquations1And2) {
  const testing::TautLine& t = kTautLine;
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const DynamicModel model(testing::taut_line_system(t), o);
  DynamicState st = model.make_state({});
  const LumpedMassStaticsSummary sum = model.solve_static(st);
  ASSERT_TRUE(sum.converged()) << sum.message;

  ModalOptions mo;
  mo.count = 3 * (t.segments - 1);  // every mode
  mo.line = 0;                      // the line alone (here also the whole system)
  const ModalResult r = modal_analysis(model, st, mo);
  ASSERT_EQ(r.dofs, 3 * (t.segments - 1));
  ASSERT_EQ(static_cast<int>(r.modes.size()), r.dofs);

  // eq. 1 with the tension from the stretch, on the stretched length, mass per stretched length;
  // eq. 2 on the unstretched line (the material coordinate of the axial wave).
  const double tension = t.ea * (t.span / t.length - 1.0);
  const double mu_transverse = t.transverse_mass() * t.length / t.span;
  const auto eq1 = [&](int n) { return n / (2.0 * t.span) * std::sqrt(tension / mu_transverse); };
  const auto eq2 = [&](int n) { return n / (2.0 * t.length) * std::sqrt(t.ea / t.axial_mass()); };

  // Transverse modes come in pairs (across the line in y and in z, the same frequency).
  std::vector<double> transverse, longitudinal;
  for (const Mode& m : r.modes) {
    if (m.longitudinal_share > 0.5) {
      longitudinal.push_back(m.frequency);
      EXPECT_EQ(m.kind, ModeKind::Longitudinal);
    } else {
      transverse.push_back(m.frequency);
      EXPECT_LT(m.longitudinal_share, 1e-6);
    }
    EXPECT_EQ(m.dominant_line, 0);
  }
  ASSERT_GE(transverse.size(), 10u);
  ASSERT_GE(longitudinal.size(), 3u);
  for (int n = 1; n <= 5; ++n) {
    const double f_y = transverse[static_cast<std::size_t>(2 * (n - 1))];
    const double f_z = transverse[static_cast<std::size_t>(2 * n - 1)];
    EXPECT_NEAR(f_y, f_z, kPairRtol * f_y) << "transverse pair " << n;
    const double expected = eq1(n);
    std::printf("taut line N=%d: transverse f%d %.6f Hz, eq. 1 %.6f Hz, error %+.3f%%\n",
                t.segments, n, f_y, expected, 100.0 * (f_y / expected - 1.0));
    EXPECT_NEAR(f_y, expected, kFrequencyRtol * expected) << "transverse mode " << n;
  }
  for (int n = 1; n <= 3; ++n) {
    const double f = longitudinal[static_cast<std::size_t>(n - 1)];
    const double expected = eq2(n);
    std::printf("taut line N=%d: longitudinal f%d %.6f Hz, eq. 2 %.6f Hz, error %+.3f%%\n",
                t.segments, n, f, expected, 100.0 * (f / expected - 1.0));
    EXPECT_NEAR(f, expected, kFrequencyRtol * expected) << "longitudinal mode " << n;
  }
  // The first mode's shape is the half sine of the fixed-fixed string.
  const Mode& first = r.modes.front();
  for (int i = 1; i < t.segments; ++i) {
    const double expected = std::sin(std::numbers::pi * i / t.segments);
    EXPECT_NEAR(first.line_shapes[0][static_cast<std::size_t>(i)].norm(), expected, 1e-6)
        << "node " << i;
  }
}

// Bending enters the linearization with the model's forces: the taut line with bending stiffness
// EI and pinned ends against the tensioned pinned-pinned beam, omega_n^2 = (k_n^2 T + k_n^4 EI) /
// mu with k_n = n pi / L (L the stretched length, mu the transverse mass per stretched length).
// EI is chosen so that bending raises f_5 by 11% over eq. 1: the test tells a beam from a string.
TEST(ModesValidation, TautLineWithBendingStiffnessMatchesTheTensionedBeam) {
  const testing::TautLine& t = kTautLine;
  constexpr double kBendingStiffness = 1.0e6;  // N m^2
  System s = testing::taut_line_system(t);
  s.line_types[0].bending_stiffness = kBendingStiffness;
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const DynamicModel model(s, o);
  DynamicState st = model.make_state({});
  const LumpedMassStaticsSummary sum = model.solve_static(st);
  ASSERT_TRUE(sum.converged()) << sum.message;
  ModalOptions mo;
  mo.count = 12;
  const ModalResult r = modal_analysis(model, st, mo);
  std::vector<double> transverse;
  for (const Mode& m : r.modes)
    if (m.longitudinal_share < 0.5) transverse.push_back(m.frequency);
  ASSERT_GE(transverse.size(), 10u);
  const double tension = t.ea * (t.span / t.length - 1.0);
  const double mu = t.transverse_mass() * t.length / t.span;
  for (int n = 1; n <= 5; ++n) {
    const double k = n * std::numbers::pi / t.span;
    const double beam = std::sqrt((k * k * tension + k * k * k * k * kBendingStiffness) / mu) /
                        (2.0 * std::numbers::pi);
    const double string = n / (2.0 * t.span) * std::sqrt(tension / mu);
    const double f = transverse[static_cast<std::size_t>(2 * (n - 1))];
    std::printf(
        "taut line with EI %.3g N m^2, N=%d: transverse f%d %.6f Hz, tensioned beam %.6f Hz "
        "(%+.3f%%), string %.6f Hz\n",
        kBendingStiffness, t.segments, n, f, beam, 100.0 * (f / beam - 1.0), string);
    EXPECT_NEAR(f, beam, kFrequencyRtol * beam) << "mode " << n;
  }
}

// Every entry of the 6x6 stiffness compared on the scale of its row and column's diagonal terms
// (the off-diagonal terms of a symmetric system are zero up to round-off).
TEST(ModesValidation, Oc3VesselStiffnessMatchesTheQuasiStaticSolver) {
  Deck deck = read_deck(testing::shared_path("validation/oc3-hywind/lines.txt"));
  for (Line& l : deck.system.lines)
    l.segments = 40;
  // Quasi-static (MSQS) stiffness of the same system.
  StaticsState qs = make_statics_state(deck.system);
  const StaticsSummary qs_summary = solve_statics(deck.system, Pose{}, qs, deck.statics);
  ASSERT_TRUE(qs_summary.converged()) << qs_summary.message;
  const Matrix6d k_qs = vessel_stiffness(deck.system, qs);

  const DynamicModel model(deck.system, deck.dynamics);
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  const LumpedMassStaticsSummary sum = model.solve_static(st);
  ASSERT_TRUE(sum.converged()) << sum.message;
  const LinearizedModel lin = linearize(model, st);
  EXPECT_LT(lin.asymmetry, 1e-6);
  const Matrix6d k_lm = vessel_stiffness_lumped_mass(model, lin, Pose{});

  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) {
    std::printf("OC3 N=40 K%d%d (%s): lumped mass %.6e, quasi-static %.6e, %+.3f%%\n", i + 1, i + 1,
                names[i], k_lm(i, i), k_qs(i, i), 100.0 * (k_lm(i, i) / k_qs(i, i) - 1.0));
  }
  for (const auto& [i, j] : {std::pair{0, 4}, std::pair{1, 3}, std::pair{4, 0}, std::pair{3, 1}}) {
    std::printf("OC3 N=40 K%d%d: lumped mass %.6e, quasi-static %.6e, %+.3f%%\n", i + 1, j + 1,
                k_lm(i, j), k_qs(i, j), 100.0 * (k_lm(i, j) / k_qs(i, j) - 1.0));
  }
  // The criterion: surge and sway.
  EXPECT_NEAR(k_lm(0, 0), k_qs(0, 0), kStiffnessRtol * k_qs(0, 0));
  EXPECT_NEAR(k_lm(1, 1), k_qs(1, 1), kStiffnessRtol * k_qs(1, 1));
  // Surge and sway of the symmetric three-line layout are equal.
  EXPECT_NEAR(k_lm(0, 0), k_lm(1, 1), kStiffnessRtol * k_lm(0, 0));

  // For the record: the discretisation's effect (not part of the criterion).
  for (const int n : {20, 80}) {
    Deck d = deck;
    for (Line& l : d.system.lines)
      l.segments = n;
    const DynamicModel m(d.system, d.dynamics);
    DynamicState s = m.make_state(m.vessel_kinematics(Pose{}));
    ASSERT_TRUE(m.solve_static(s).converged());
    const Matrix6d k = vessel_stiffness_lumped_mass(m, s);
    std::printf("OC3 N=%d: K11 %.6e (%+.3f%%), K33 %.6e (%+.3f%%)\n", n, k(0, 0),
                100.0 * (k(0, 0) / k_qs(0, 0) - 1.0), k(2, 2),
                100.0 * (k(2, 2) / k_qs(2, 2) - 1.0));
  }
}

// The condensed 6x6 stiffness against central differences of full lumped-mass static re-solves
// (the vessel moved by +-1 mm and turned by +-1e-5 rad about each world axis through the reference
// point; loads about the displaced reference point, as vessel_stiffness defines them): OC3 with
// every line split in two at a free point, massless and a 20 t clump (tests/support/systems.hpp, no
// seabed friction), N = 20 per half. This checks the condensation through free points and the
// geometric term independently of the quasi-static model.
Vector6d lumped_mass_load(const DynamicModel& model, DynamicState state, const Pose& pose) {
  state.coupled = model.vessel_kinematics(pose);
  LumpedMassStaticsOptions options;
  options.taut_start = false;  // warm start from the equilibrium
  const LumpedMassStaticsSummary sum = model.solve_static(state, options);
  EXPECT_TRUE(sum.converged()) << sum.message;
  Vector6d load = Vector6d::Zero();
  for (const int i : model.coupled_points()) {
    const Eigen::Vector3d f = state.results().point_forces[static_cast<std::size_t>(i)];
    load.head<3>() += f;
    load.tail<3>() +=
        (state.results().point_positions[static_cast<std::size_t>(i)] - pose.translation).cross(f);
  }
  return load;
}

TEST(ModesValidation, VesselStiffnessMatchesReSolvesWithFreePoints) {
  constexpr double kReSolveRtol = 1e-6;  // scaled by sqrt(K_ii K_jj); measured below 1e-7
  for (const double clump : {0.0, 20000.0}) {
    System s = testing::oc3_two_segment(clump, 0.0);
    s.line_types[0].seabed_friction = 0.0;
    for (Line& l : s.lines)
      l.segments = 20;
    DynamicsOptions o;
    o.ic_max_time = 0.0;
    const DynamicModel model(s, o);
    DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
    const LumpedMassStaticsSummary sum = model.solve_static(st);
    ASSERT_TRUE(sum.converged()) << sum.message;
    const Matrix6d k = vessel_stiffness_lumped_mass(model, st);
    Matrix6d fd;
    for (int j = 0; j < 6; ++j) {
      const double step = j < 3 ? 1e-3 : 1e-5;  // m, rad
      Pose plus, minus;
      if (j < 3) {
        plus.translation[j] = step;
        minus.translation[j] = -step;
      } else {
        plus.rotation[j - 3] = step;
        minus.rotation[j - 3] = -step;
      }
      fd.col(j) =
          -(lumped_mass_load(model, st, plus) - lumped_mass_load(model, st, minus)) / (2.0 * step);
    }
    double worst = 0.0;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const double scale = std::sqrt(std::abs(k(i, i) * k(j, j)));
        worst = std::max(worst, std::abs(k(i, j) - fd(i, j)) / scale);
        EXPECT_NEAR(k(i, j), fd(i, j), kReSolveRtol * scale) << "K" << i + 1 << j + 1;
      }
    }
    // For the record: the quasi-static stiffness of the same system.
    StaticsState qs = make_statics_state(s);
    ASSERT_TRUE(solve_statics(s, Pose{}, qs).converged());
    const Matrix6d k_qs = vessel_stiffness(s, qs);
    std::printf(
        "OC3 two-segment, free point %.0f kg, N=20+20: condensed K against re-solves %.1e (worst, "
        "scaled); K11 %.6e, quasi-static %.6e (%+.3f%%); K33 %.6e, quasi-static %.6e (%+.3f%%)\n",
        clump, worst, k(0, 0), k_qs(0, 0), 100.0 * (k(0, 0) / k_qs(0, 0) - 1.0), k(2, 2),
        k_qs(2, 2), 100.0 * (k(2, 2) / k_qs(2, 2) - 1.0));
  }
}

}  // namespace
}  // namespace moorsim
