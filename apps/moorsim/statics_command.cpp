#include "statics_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "cli_common.hpp"
#include "exit_status.hpp"
#include "moorsim/error.hpp"
#include "moorsim/io.hpp"
#include "moorsim/platform.hpp"
#include "moorsim/statics.hpp"
#include "report.hpp"

namespace moorsim::cli {
namespace {

// `moorsim statics --body FILE [--load ...]`: the platform equilibrium.
int run_platform(const StaticsArguments& args, const Deck& deck, const Pose& start) {
  const PlatformEquilibrium eq =
      solve_platform(args.deck, deck, read_rigid_body(args.body), args.load, start);
  std::vector<LineStretch> stretch = line_stretch(deck.system, eq.statics);
  std::vector<std::string> warnings;
  if (eq.summary.converged()) warnings = plausibility_warnings(deck.system, stretch, "statics");
  print_warnings(warnings);

  const Vector6d offset = pose_vector_degrees(eq.pose);
  const StaticsReport report{.deck_path = args.deck,
                             .deck = deck,
                             .state = eq.statics,
                             .summary = eq.statics.results().summary,
                             .offset_cli = offset,
                             .stiffness = eq.mooring_stiffness,
                             .stiffness_requested = true,
                             .stretch = std::move(stretch),
                             .warnings = std::move(warnings),
                             .platform = &eq};
  write_stdout(args.json ? statics_json_report(report) : statics_text_report(report));
  if (!eq.summary.converged()) {
    fmt::print(stderr, "{}\n", platform_no_convergence_text(args.deck, eq.summary));
    return kExitNoConvergence;
  }
  return kExitSuccess;
}

}  // namespace

int run_statics_command(const StaticsArguments& args) {
  const Deck deck =
      read_deck_for_cli(args.deck, read_options(args.depth, args.gravity, args.water_density));
  const Vector6d offset = offset_values(args.offset);
  const Pose pose = pose_from_offset(args.offset);
  report_input_warnings(deck.system.warnings, args.strict);
  if (deck.system.has_rigid_objects()) {
    const SourceLocation& at = !deck.system.bodies.empty() ? deck.system.bodies.front().source
                                                           : deck.system.rods.front().source;
    throw InputError(
        at, fmt::format("moorsim statics (the catenary model) does not solve bodies and rods (the "
                        "deck has {} bodies and {} rods); for a platform on its lines give the "
                        "fairleads as Vessel points and the platform as `--body FILE` (with "
                        "`--load`); to move the bodies and rods run the lumped-mass model "
                        "(`moorsim simulate` or `moorsim run`) from the deck's poses (the "
                        "lumped-mass statics of `moorsim equilibrium` does not take them yet)",
                        deck.system.bodies.size(), deck.system.rods.size()));
  }

  if (!args.body.empty()) return run_platform(args, deck, pose);

  StaticsState state = make_statics_state(deck.system);
  const StaticsSummary summary = solve_statics(deck.system, pose, state, deck.statics);
  if (summary.status == SolverStatus::InvalidInput) {
    // A precondition of the solve failed (e.g. a fairlead moved below the seabed): bad input.
    throw invalid_input_error(args.deck, "statics", summary.message);
  }

  std::vector<LineStretch> stretch = line_stretch(deck.system, state);
  // Figures of a solve that did not converge say nothing about the deck.
  std::vector<std::string> warnings;
  if (summary.converged()) warnings = plausibility_warnings(deck.system, stretch, "statics");
  print_warnings(warnings);

  std::optional<Matrix6d> stiffness;
  if (args.stiffness && summary.converged()) stiffness = vessel_stiffness(deck.system, state);
  const StaticsReport report{.deck_path = args.deck,
                             .deck = deck,
                             .state = state,
                             .summary = summary,
                             .offset_cli = offset,
                             .stiffness = stiffness,
                             .stiffness_requested = args.stiffness,
                             .stretch = std::move(stretch),
                             .warnings = std::move(warnings)};

  write_stdout(args.json ? statics_json_report(report) : statics_text_report(report));

  if (!summary.converged()) {
    fmt::print(stderr, "{}\n",
               no_convergence_text(args.deck, "statics", summary.status,
                                   plural(summary.iterations, "iteration", "iterations"),
                                   summary.residual, summary.message));
    return kExitNoConvergence;
  }
  return kExitSuccess;
}

}  // namespace moorsim::cli
