// Tests of what the moorsim subcommands share (cli_common.hpp).
#include "cli_common.hpp"
#include "support/csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "moorsim/error.hpp"

namespace moorsim::cli {
namespace {

const std::string kData = moorsim::testing::source_path("tests/data");

// The InputError `read` throws (fails the test when it throws none).
template <class F>
InputError input_error_of(F&& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("none");
}

TEST(CliText, NumberTextHasTheDigitsAsked) {
  EXPECT_EQ(number_text(1.0 / 3.0, 6), "0.333333");
  EXPECT_EQ(number_text(1.0 / 3.0, 12), "0.333333333333");
  EXPECT_EQ(number_text(244381.844046, 6), "244382");
  EXPECT_EQ(number_text(1.5e-7, 3), "1.5e-07");
  EXPECT_EQ(number_text(0.0, 12), "0");
  EXPECT_EQ(number_text(-0.0, 12), "0");  // no "-0" in a table
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN(), 6), "nan");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity(), 6), "inf");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity(), 6), "-inf");
}

TEST(CliText, TrimmedDropsTrailingWhiteSpaceOnly) {
  EXPECT_EQ(trimmed("  stopped \n\t "), "  stopped");
  EXPECT_EQ(trimmed(" \n"), "");
  EXPECT_EQ(trimmed(""), "");
}

TEST(CliText, PluralFollowsTheCount) {
  EXPECT_EQ(plural(1, "iteration", "iterations"), "1 iteration");
  EXPECT_EQ(plural(0, "iteration", "iterations"), "0 iterations");
  EXPECT_EQ(plural(12, "continuation step", "continuation steps"), "12 continuation steps");
}

TEST(CliText, DurationsForPeople) {
  EXPECT_EQ(duration_text(0.0), "0.0 s");
  EXPECT_EQ(duration_text(8.24), "8.2 s");
  EXPECT_EQ(duration_text(59.9), "59.9 s");
  EXPECT_EQ(duration_text(59.96), "1 min 00 s");
  EXPECT_EQ(duration_text(185.0), "3 min 05 s");
  EXPECT_EQ(duration_text(7620.0), "2 h 07 min");
  EXPECT_EQ(duration_text(-1.0), "0.0 s");
  EXPECT_EQ(duration_text(std::numeric_limits<double>::quiet_NaN()), "0.0 s");
}

TEST(CliText, ProgressShowsTheTimeLeftWhenKnown) {
  EXPECT_EQ(progress_text("run", 10, 0.45, 12.34, 15.0),
            "run [####------]  45%  12.3 s, 15.0 s left");
  EXPECT_EQ(progress_text("run", 10, 0.0, 0.0, std::nullopt), "run [----------]   0%  0.0 s");
  EXPECT_EQ(progress_text("run", 10, 1.5, 61.0, std::nullopt), "run [##########] 100%  61.0 s");
  EXPECT_EQ(progress_text("run", 4, 0.5, 1.0, 200.0), "run [##--]  50%  1.0 s, 3 min 20 s left");
}

TEST(CliText, KindNamesAndEndForces) {
  EXPECT_STREQ(kind_name(PointKind::Fixed), "fixed");
  EXPECT_STREQ(kind_name(PointKind::Vessel), "vessel");
  EXPECT_STREQ(kind_name(PointKind::Free), "free");
  const EndForce f = end_force({3.0, 4.0, -12.0});
  EXPECT_EQ(f.horizontal, 5.0);
  EXPECT_EQ(f.vertical, -12.0);
  EXPECT_EQ(f.total, 13.0);
}

TEST(CliText, TableAlignsItsColumns) {
  Table table({"line", "kind", "T (N)"}, {false, true});
  table.add_row({"1", "chain", "1250.5"});
  table.add_row({"12", "wire"});  // a missing cell is empty
  EXPECT_EQ(table.str(),
            "   line  kind    T (N)\n"
            "   ----  -----  ------\n"
            "      1  chain  1250.5\n"
            "     12  wire\n");
}

TEST(CliText, NoConvergenceLine) {
  EXPECT_EQ(no_convergence_text("d.dat", "statics", SolverStatus::MaxIterations, "1 iteration",
                                1234567.891, "stopped \n"),
            "moorsim: error: d.dat: statics did not converge (max_iterations after 1 iteration, "
            "residual 1.23457e+06 N): stopped");
  EXPECT_EQ(no_convergence_text("d.dat", "equilibrium", SolverStatus::NoDescent,
                                "3 iterations and 2 continuation steps", 0.5, " \n"),
            "moorsim: error: d.dat: equilibrium did not converge (no_descent after 3 iterations "
            "and 2 continuation steps, residual 0.5 N)");
}

TEST(CliText, InvalidInputError) {
  EXPECT_STREQ(invalid_input_error("d.dat", "statics", "end B below the seabed\n").what(),
               "d.dat: statics: end B below the seabed");
  EXPECT_STREQ(invalid_input_error("d.dat", "equilibrium", "").what(),
               "d.dat: equilibrium: invalid input");
}

TEST(CliInput, ReadOptionsCarryTheOverrides) {
  const ReadOptions options = read_options(320.0, std::nullopt, 1027.0);
  EXPECT_EQ(options.depth, 320.0);
  EXPECT_FALSE(options.gravity);
  EXPECT_EQ(options.water_density, 1027.0);
}

TEST(CliInput, DepthHintOnlyWhereTheDepthIsTheReason) {
  const std::string hint = " (this deck does not give the water depth: pass it with --depth M)";
  // The reader's message already says to pass --depth: left as it is.
  const std::string oc3 = moorsim::testing::source_path("examples/oc3/OC3Hywind_MAP.dat");
  EXPECT_EQ(input_error_of([&] { read_deck_for_cli(oc3, {}); }).message(),
            "node 1 uses 'depth' but no water depth was given (pass --depth)");
  // The message is about the depth: the hint is added, at the reader's location.
  const std::string on_vessel = kData + "/map/malformed/depth_on_vessel.dat";
  const InputError vessel = input_error_of([&] { read_deck_for_cli(on_vessel, {}); });
  EXPECT_EQ(vessel.where().line, 9);
  EXPECT_EQ(vessel.message(),
            "node 2: column Z: 'depth' is only allowed for FIX nodes, this one is VESSEL" + hint);
  // With --depth given, nothing is added.
  EXPECT_EQ(input_error_of([&] { read_deck_for_cli(on_vessel, read_options(320.0, {}, {})); })
                .message()
                .find("--depth M"),
            std::string::npos);
  // A MoorDyn deck gives its depth (WtrDpth 320 m): an anchor below that seabed is no reason to
  // pass --depth, although the same read with a deeper --depth succeeds.
  const std::string below = kData + "/moordyn/malformed/anchor_below_seabed.dat";
  EXPECT_EQ(input_error_of([&] { read_deck_for_cli(below, {}); }).message(),
            "point 1: z = -400 m lies below the seabed at z = -320 m");
  EXPECT_NO_THROW(read_deck_for_cli(below, read_options(1000.0, {}, {})));
}

TEST(CliEquilibrium, SolvesOrReturnsTheSummary) {
  const Deck deck = read_deck_for_cli(kData + "/moordyn/older_small.dat", {});
  const DynamicModel model(deck.system, deck.dynamics);
  const LumpedMassEquilibrium equilibrium = solve_equilibrium("older_small.dat", model);
  EXPECT_TRUE(equilibrium.summary.converged()) << equilibrium.summary.message;
  ASSERT_EQ(equilibrium.state.results().node_positions.size(), deck.system.lines.size());

  // A solve that stops is returned, not thrown (current_small.dat does not converge at its own
  // depth, 150 m).
  const Deck hard = read_deck_for_cli(kData + "/moordyn/current_small.dat", {});
  const DynamicModel hard_model(hard.system, hard.dynamics);
  const LumpedMassEquilibrium stopped = solve_equilibrium("current_small.dat", hard_model);
  EXPECT_FALSE(stopped.summary.converged());
  EXPECT_NE(stopped.summary.status, SolverStatus::InvalidInput);
}

}  // namespace
}  // namespace moorsim::cli
