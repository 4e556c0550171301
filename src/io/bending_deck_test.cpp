// MoorDyn-deck inputs of the bending model: EI, the LINE ENDS section (moorsim), the Bending and
// ICgenDynamic options and the bending-moment channel L<n>N<k>M.
#include <gtest/gtest.h>

#include <string>

#include "moorsim/io.hpp"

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

}  // namespace
}  // namespace moorsim
