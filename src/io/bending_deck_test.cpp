// MoorDyn-deck inputs of the bending model: EI, the LINE ENDS section (moorsim), the Bending and
// ICgenDynamic options and the bending-moment channel L<n>N<k>M; and a clamped vessel end turned
// by the vessel motion of `moorsim simulate`.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/simulation.hpp"
#include "support/paths.hpp"

namespace moorsim {
namespace {

std::string deck_with(const std::string& extra_sections, const std::string& options = "",
                      const std::string& outputs = "") {
  return "--- MoorDyn Input File ---\n"
         "--- LINE TYPES ---\n"
         "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
         "(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)\n"
         "main 0.396 165 500e6 -0.5 120.8e3 1 1 0 0\n"
         "--- POINTS ---\n"
         "ID Attachment X Y Z Mass Volume CdA Ca\n"
         "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
         "1 Fixed -100 0 -55 0 0 0 0\n"
         "2 Vessel 0 0 -5 0 0 0 0\n"
         "--- LINES ---\n"
         "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
         "(#) (name) (#) (#) (m) (-) (-)\n"
         "1 main 1 2 170 68 -\n" +
         extra_sections + "--- OPTIONS ---\n100 WtrDpth\n" + options + "--- OUTPUTS ---\n" +
         outputs;
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_moordyn_deck(text, "b.dat");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BendingDeck, ReadsStiffnessEndConditionsOptionsAndMomentChannels) {
  const Deck d = parse_moordyn_deck(deck_with("--- LINE ENDS ---\n"
                                              "Line End Condition DirX DirY DirZ\n"
                                              "(#) (-) (-) (-) (-) (-)\n"
                                              "1 A clamped 0 0 -2\n"
                                              "1 B pinned\n",
                                              "0 Bending\n0 ICgenDynamic\n", "L1N0M\nL1N5M\n"),
                                    "b.dat");
  EXPECT_EQ(d.system.line_types[0].bending_stiffness, 120.8e3);
  const Line& l = d.system.lines[0];
  EXPECT_EQ(l.end_a.condition, EndCondition::Clamped);
  EXPECT_EQ(l.end_a.direction, Eigen::Vector3d(0, 0, -1));  // normalised
  EXPECT_EQ(l.end_a.source.line, 18);
  EXPECT_EQ(l.end_b.condition, EndCondition::Pinned);
  EXPECT_FALSE(d.dynamics.bending);
  EXPECT_EQ(d.dynamics.initial_condition, InitialCondition::Static);
  ASSERT_EQ(d.outputs.size(), 2u);
  EXPECT_EQ(d.outputs[0].quantity, ChannelQuantity::BendingMoment);
  EXPECT_EQ(d.outputs[0].unit, "(Nm)");
  EXPECT_EQ(d.outputs[1].node, 5);
}

TEST(BendingDeck, DefaultsArePinnedEndsWithBendingOn) {
  const Deck d = parse_moordyn_deck(deck_with(""), "b.dat");
  EXPECT_EQ(d.system.lines[0].end_a.condition, EndCondition::Pinned);
  EXPECT_EQ(d.system.lines[0].end_b.condition, EndCondition::Pinned);
  EXPECT_TRUE(d.dynamics.bending);
  EXPECT_EQ(d.dynamics.initial_condition, InitialCondition::DynamicRelaxation);
  // TmaxIC 0 (no initial-condition phase) wins over ICgenDynamic 0.
  const Deck c = parse_moordyn_deck(deck_with("", "0 ICgenDynamic\n0 TmaxIC\n"), "b.dat");
  EXPECT_EQ(c.dynamics.initial_condition, InitialCondition::Catenary);
}

TEST(BendingDeck, MalformedLineEndsNameFileAndLine) {
  const std::string head =
      "--- LINE ENDS ---\nLine End Condition DirX DirY DirZ\n(#) (-) (-) (-) "
      "(-) (-)\n";
  EXPECT_EQ(error_of(deck_with(head + "3 A clamped 1 0 0\n")),
            "b.dat:18: column Line: there is no line 3");
  EXPECT_EQ(error_of(deck_with(head + "1 C clamped 1 0 0\n")),
            "b.dat:18: column End: expected A or B, got 'C'");
  EXPECT_EQ(error_of(deck_with(head + "1 A welded 1 0 0\n")),
            "b.dat:18: column Condition: expected pinned or clamped, got 'welded'");
  EXPECT_EQ(error_of(deck_with(head + "1 A clamped\n")),
            "b.dat:18: a clamped end needs its direction (DirX DirY DirZ)");
  EXPECT_EQ(error_of(deck_with(head + "1 A clamped 0 0 0\n")),
            "b.dat:18: a clamped end's direction must not be zero");
  EXPECT_NE(error_of(deck_with(head + "1 A clamped 1 x 0\n")).find("b.dat:18: "),
            std::string::npos);
  EXPECT_EQ(error_of(deck_with(head + "1 A pinned\n1 a clamped 1 0 0\n")),
            "b.dat:19: line 1 end a given twice (first at b.dat:18)");
  EXPECT_EQ(error_of(deck_with(head + "1 A clamped 1 0\n")),
            "b.dat:18: expected 6 columns (Line End Condition DirX DirY DirZ; 3 for a pinned "
            "end), found 5");
  EXPECT_EQ(error_of(deck_with("", "2 Bending\n")),
            "b.dat:17: option 'Bending' must be 0 or 1, got 2");
  EXPECT_NE(error_of(deck_with("", "", "P2M\n")).find("b.dat:18: unknown output channel 'P2M'"),
            std::string::npos);
}

// The clamped riser of tests/data/moordyn (both ends clamped upright, end B at vessel point 2, 1 m
// below the vessel's reference point) under a 6-column motion that rolls the vessel by 10 degrees
// and holds it: the clamped end turns with the vessel. The same run equals a deck whose vessel
// point and clamp direction are already turned, held still; the motion given as the turned point's
// positions only (3 columns, no orientation) keeps the deck direction and differs.
TEST(BendingDeck, SimulateTurnsAClampedVesselEndWithTheVesselMotion) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "moorsim_bending_simulate";
  fs::create_directories(dir);
  const fs::path riser =
      fs::path(moorsim::testing::source_dir()) / "tests/data/moordyn/clamped_riser.dat";
  std::string text;
  {
    std::ifstream in(riser);
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const double roll = 10.0 * std::numbers::pi / 180.0, c = std::cos(roll), s = std::sin(roll);
  // R = Rx(roll): the point (0, 0, -1) goes to (0, s, -c), the direction (0, 0, 1) to (0, -s, c).
  const auto replaced = [](std::string t, const std::string& from, const std::string& to) {
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    return t;
  };
  std::ostringstream point, end;
  point.precision(17);
  end.precision(17);
  point << "2     Vessel      0.0     " << s << "     " << -c;
  end << "1     B    clamped    0     " << -s << "     " << c;
  const std::string turned =
      replaced(replaced(text, "2     Vessel      0.0     0.0     -1.0", point.str()),
               "1     B    clamped    0     0     1", end.str());
  const fs::path turned_deck = dir / "turned.dat";
  std::ofstream(turned_deck) << turned;
  const double deg = 10.0;
  std::ofstream(dir / "roll6.txt") << "0 0 0 0 " << deg << " 0 0\n1 0 0 0 " << deg << " 0 0\n";
  std::ostringstream three;
  three.precision(17);
  three << "0 0 " << s << " " << -c << "\n1 0 " << s << " " << -c << "\n";
  std::ofstream(dir / "roll3.txt") << three.str();

  const auto run = [&](const fs::path& deck, const std::string& motion, const std::string& out) {
    SimulateSettings settings;
    settings.tmax = 0.1;
    settings.dt_coupling = 0.01;
    settings.motion_path = motion.empty() ? "" : (dir / motion).string();
    settings.output_path = (dir / out).string();
    return simulate_deck(deck.string(), settings);
  };
  const SimulationResult rolled = run(riser, "roll6.txt", "rolled.MD.out");
  const SimulationResult reference = run(turned_deck, "", "turned.MD.out");
  const SimulationResult unturned = run(riser, "roll3.txt", "unturned.MD.out");
  ASSERT_EQ(rolled.values.rows(), reference.values.rows());
  ASSERT_EQ(rolled.values.cols(), 3);  // L1N0M, L1N30M, FAIRTEN1
  const double scale = reference.values.cwiseAbs().maxCoeff();
  EXPECT_LT((rolled.values - reference.values).cwiseAbs().maxCoeff(), 1e-9 * scale);
  // The top moment of the unturned end is far from the turned one's.
  EXPECT_GT((unturned.values.col(1) - reference.values.col(1)).cwiseAbs().maxCoeff(),
            0.1 * reference.values.col(1).cwiseAbs().maxCoeff());
}

// GenAlpha at rho_infinity 0 keeps its last Newton evaluation as the outputs of a step, but that
// evaluation held the orientations of the step's start: a step that turns the vessel must give the
// moments and forces of a fresh evaluation at its end (they lagged one step before).
TEST(BendingDeck, GenAlphaAtRhoZeroGivesTheOutputsOfTheTurnedEnd) {
  Deck deck = read_deck((std::filesystem::path(moorsim::testing::source_dir()) /
                         "tests/data/moordyn/clamped_riser.dat")
                            .string());
  deck.dynamics.scheme = TimeScheme::GenAlpha;
  deck.dynamics.rho_infinity = 0.0;
  deck.dynamics.time_step = 0.01;
  const DynamicModel model(deck.system, deck.dynamics);
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  const Eigen::Vector3d top =
      model.system().points[static_cast<std::size_t>(model.coupled_points()[0])].position;
  double worst_moment = 0.0, worst_force = 0.0, moment_scale = 0.0, force_scale = 0.0;
  for (int k = 1; k <= 10; ++k) {
    const double roll = 0.01 * k;  // rad, a new orientation every step
    const Eigen::Matrix3d r = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    CoupledKinematics next;
    next.positions = {r * top};
    next.velocities = {Eigen::Vector3d::Zero()};
    next.orientations = {r};
    model.step(st, next, 0.01);
    DynamicState fresh = st;
    model.evaluate(fresh);
    for (std::size_t i = 0; i < st.results().node_moments[0].size(); ++i) {
      worst_moment =
          std::max(worst_moment,
                   (st.results().node_moments[0][i] - fresh.results().node_moments[0][i]).norm());
      moment_scale = std::max(moment_scale, fresh.results().node_moments[0][i].norm());
    }
    for (std::size_t i = 0; i < st.results().node_forces[0].size(); ++i) {
      worst_force = std::max(
          worst_force, (st.results().node_forces[0][i] - fresh.results().node_forces[0][i]).norm());
      force_scale = std::max(force_scale, fresh.results().node_forces[0][i].norm());
    }
  }
  ASSERT_GT(moment_scale, 0.0);
  EXPECT_LE(worst_moment, 1e-9 * moment_scale);
  EXPECT_LE(worst_force, 1e-9 * force_scale);
}

}  // namespace
}  // namespace moorsim
