// The FAILURE section of MoorDyn v2 decks (docs/user-guide.md, "Line failure"): as read from the
// r-test case md_lineFail, the list and node forms, malformed rows (file:line errors), and the
// writer's round trip.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"
#include "support/csv.hpp"
#include "support/pattern.hpp"

namespace moorsim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_moordyn_deck(text, "fail.dat");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Two lines from anchors 1 and 3 to free point 2, a third from point 2 to fairlead 4, and the
// given FAILURE rows (deck line 22 is the first of them).
std::string deck(const std::string& failures) {
  return "failure test deck\n"
         "--- LINE TYPES ---\n"
         "Name Diam MassDen EA BA/-zeta EI Cd Ca CdAx CaAx\n"
         "(-) (m) (kg/m) (N) (N-s/-) (-) (-) (-) (-) (-)\n"
         "chain 0.1 100 1e8 -0.5 0 1 1 0.1 0\n"
         "--- POINTS ---\n"
         "ID Attachment X Y Z M V CdA CA\n"
         "(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
         "1 Fixed -300 0 -100 0 0 0 0\n"
         "2 Free 0 0 -50 10 0 0 0\n"
         "3 Fixed 300 0 -100 0 0 0 0\n"
         "4 Coupled 0 0 0 0 0 0 0\n"
         "--- LINES ---\n"
         "ID LineType AttachA AttachB UnstrLen NumSegs Outputs\n"
         "(-) (-) (-) (-) (m) (-) (-)\n"
         "1 chain 1 2 320 8 -\n"
         "2 chain 3 2 320 8 -\n"
         "3 chain 2 4 60 4 -\n"
         "--- FAILURE ---\n"
         "FailureID Node Line(s) FailTime FailTen\n"
         "() () (,) (s) (N)\n" +
         failures +
         "--- OPTIONS ---\n"
         "100 WtrDpth\n"
         "0 TmaxIC\n"
         "--- OUTPUTS ---\n"
         "END\n";
}

TEST(FailureDeck, ReadsTheLineFailCase) {
  const Deck d = read_moordyn_deck(
      moorsim::testing::shared_path("validation/rtest-moordyn/md_lineFail/moordyn.dat"));
  const System& s = d.system;
  ASSERT_EQ(s.failures.size(), 4u);
  // #1: R1a line 2 at 15 s; #2: point 2 line 1 at 11 s; #3: R1A line 3 at 10 s or 1e5 N; #4: R1B
  // line 4 at 5 s.
  const LineFailure &f1 = s.failures[0], &f2 = s.failures[1], &f3 = s.failures[2],
                    &f4 = s.failures[3];
  EXPECT_EQ(f1.id, 1);
  EXPECT_EQ(s.points[static_cast<std::size_t>(f1.point)].rod, 0);
  EXPECT_FALSE(s.points[static_cast<std::size_t>(f1.point)].rod_end_b);
  EXPECT_EQ(f1.lines, std::vector<int>{1});
  EXPECT_EQ(f1.time, 15.0);
  EXPECT_EQ(f1.tension, 0.0);
  EXPECT_EQ(s.points[static_cast<std::size_t>(f2.point)].id, 2);
  EXPECT_EQ(f2.lines, std::vector<int>{0});
  EXPECT_EQ(f2.time, 11.0);
  EXPECT_EQ(f3.point, f1.point);
  EXPECT_EQ(f3.lines, std::vector<int>{2});
  EXPECT_EQ(f3.time, 10.0);
  EXPECT_EQ(f3.tension, 1e5);
  EXPECT_TRUE(s.points[static_cast<std::size_t>(f4.point)].rod_end_b);
  EXPECT_EQ(f4.lines, std::vector<int>{3});
  EXPECT_EQ(f4.time, 5.0);
  EXPECT_EQ(f1.source.line, 32);
}

TEST(FailureDeck, ListsOfLinesAndPointNames) {
  for (const std::string lines : {"1,2", "1, 2", "1 ,2"}) {
    const Deck d = parse_moordyn_deck(deck("1 P2 " + lines + " 0 2e6\n"), "fail.dat");
    ASSERT_EQ(d.system.failures.size(), 1u) << lines;
    EXPECT_EQ(d.system.failures[0].lines, (std::vector<int>{0, 1})) << lines;
    EXPECT_EQ(d.system.failures[0].point, 1);
    EXPECT_EQ(d.system.failures[0].tension, 2e6);
  }
  const Deck d = parse_moordyn_deck(deck("1 Point4 3 12.5 0\n2 1 1 3 0\n"), "fail.dat");
  ASSERT_EQ(d.system.failures.size(), 2u);
  EXPECT_EQ(d.system.failures[0].point, 3);
  EXPECT_EQ(d.system.failures[0].time, 12.5);
  EXPECT_EQ(d.system.failures[1].point, 0);
  EXPECT_TRUE(d.system.warnings.empty());
}

TEST(FailureDeck, MalformedRowsNameFileAndLine) {
  using moorsim::testing::matches_pattern;
  EXPECT_TRUE(
      matches_pattern(error_of(deck("1 2 7 10 0\n")),
                      R"(^fail\.dat:22: failure 1: column Line\(s\): there is no line 7$)"));
  EXPECT_TRUE(matches_pattern(error_of(deck("1 9 1 10 0\n")),
                              R"(^fail\.dat:22: failure 1: column Node: '9' names no point .*)"));
  EXPECT_TRUE(
      matches_pattern(error_of(deck("1 R1A 1 10 0\n")),
                      R"(^fail\.dat:22: failure 1: column Node: 'R1A' names no rod end .*)"));
  EXPECT_TRUE(
      matches_pattern(error_of(deck("1 2 1 -3 0\n")),
                      R"(^fail\.dat:22: failure 1: the time limit must be >= 0 .*got -3$)"));
  EXPECT_TRUE(matches_pattern(error_of(deck("1 2 1 0 -1e5\n")),
                              R"(^fail\.dat:22: failure 1: the tension limit must be >= 0 .*)"));
  EXPECT_TRUE(matches_pattern(error_of(deck("1 4 1 10 0\n")),
                              R"(^fail\.dat:22: failure 1: line 1 has no end at point 4$)"));
  EXPECT_TRUE(
      matches_pattern(error_of(deck("1 2 1 10 0\n1 2 2 10 0\n")),
                      R"(^fail\.dat:23: failure 1 defined twice \(first at fail\.dat:22\)$)"));
  EXPECT_TRUE(
      matches_pattern(error_of(deck("1 2 1 ten 0\n")), R"(^fail\.dat:22: column FailTime: .*)"));
  EXPECT_TRUE(matches_pattern(error_of(deck("1 2 1 10\n")),
                              R"(^fail\.dat:22: expected 5 columns .*found 4$)"));
  // As MoorDyn: a row with neither limit, or one taking every line of a free point, is ignored
  // with a warning.
  const Deck none = parse_moordyn_deck(deck("1 2 1 0 0\n2 2 1,2,3 5 0\n"), "fail.dat");
  EXPECT_TRUE(none.system.failures.empty());
  ASSERT_EQ(none.system.warnings.size(), 2u);
  EXPECT_TRUE(
      matches_pattern(none.system.warnings[0], R"(^fail\.dat:22: failure 1 has neither .*)"));
  EXPECT_TRUE(matches_pattern(none.system.warnings[1],
                              R"(^fail\.dat:23: failure 2 detaches every line of free point 2.*)"));
}

// moorsim's failure channel Fail<n> in the time series: 0 until failure n detaches, then the number
// of line ends it detached; a channel naming no failure is a file:line error.
TEST(FailureDeck, FailChannelMarksTheFailureInTheOutputs) {
  std::string text = deck("1 4 3 0.05 0\n2 2 1,2 0 1e12\n");
  text.replace(text.find("--- OUTPUTS ---\n"), 16, "--- OUTPUTS ---\nFail1 Failure2 FairTen3\n");
  const Deck d = parse_moordyn_deck(text, "fail.dat");
  ASSERT_EQ(d.outputs.size(), 3u);
  EXPECT_EQ(d.outputs[0].object, ChannelObject::Failure);
  EXPECT_EQ(d.outputs[1].unit, "(-)");
  const DynamicModel model(d.system, d.dynamics);
  DynamicState state = model.make_state(model.vessel_kinematics(Pose{}));
  const CoupledKinematics hold = state.coupled;
  EXPECT_EQ(model.channel_value(state, d.outputs[0]), 0.0);
  for (int k = 0; k < 4; ++k)
    model.step(state, hold, 0.01);
  EXPECT_EQ(model.channel_value(state, d.outputs[0]), 0.0) << "t = " << state.time;
  for (int k = 0; k < 2; ++k)
    model.step(state, hold, 0.01);
  EXPECT_EQ(model.channel_value(state, d.outputs[0]), 1.0) << "t = " << state.time;
  EXPECT_EQ(model.channel_value(state, d.outputs[1]), 0.0);  // its tension limit is never reached
  text.replace(text.find("Fail1 "), 6, "Fail9 ");
  EXPECT_TRUE(moorsim::testing::matches_pattern(
      error_of(text), R"(^fail\.dat:\d+: output channel 'Fail9': there is no failure 9 .*)"));
}

TEST(FailureDeck, WriterRoundTrip) {
  const Deck d = parse_moordyn_deck(deck("1 2 1,2 0 2e6\n2 4 3 12.5 3e6\n"), "fail.dat");
  std::ostringstream out;
  write_moordyn_deck(d.system, d.dynamics, out);
  const Deck back = parse_moordyn_deck(out.str(), "written.dat");
  ASSERT_EQ(back.system.failures.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.system.failures[k].id, d.system.failures[k].id);
    EXPECT_EQ(back.system.failures[k].point, d.system.failures[k].point);
    EXPECT_EQ(back.system.failures[k].lines, d.system.failures[k].lines);
    EXPECT_EQ(back.system.failures[k].time, d.system.failures[k].time);
    EXPECT_EQ(back.system.failures[k].tension, d.system.failures[k].tension);
  }
}

}  // namespace
}  // namespace moorsim
