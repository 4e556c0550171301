// moorsim: the command-line tool. One function per subcommand (statics_command.cpp, ...); this file
// parses the command line, dispatches, and turns exceptions into messages on stderr and exit
// statuses (exit_status.hpp). The tool is the only part of moorsim that prints.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <vector>

#include "campaign_command.hpp"
#include "cli_common.hpp"
#include "equilibrium_command.hpp"
#include "exit_status.hpp"
#include "modes_command.hpp"
#include "moorsim/error.hpp"
#include "moorsim/io.hpp"
#include "moorsim/version.hpp"
#include "run_command.hpp"
#include "simulate_command.hpp"
#include "statics_command.hpp"

namespace {

void print_error(const char* what) {
  fmt::print(stderr, "moorsim: error: {}\n", what);
}

// The words on the command line that CLI11 left unparsed and that look like options (or like a
// subcommand, when `subcommands` is not empty): "--tmx" ("unknown option --tmx (did you mean
// --tmax?)"), "statcs" ("unknown subcommand statcs (did you mean statics?)"). `parsed`: the
// subcommand being parsed, or null. "" when nothing looks misspelt.
std::string unknown_words_text(const CLI::App& app, const CLI::App* parsed,
                               const std::vector<const CLI::App*>& subcommands) {
  std::vector<std::string> words = app.remaining(true);
  std::string text;
  if (parsed != nullptr) {
    std::vector<std::string> names;  // long option names without the dashes
    for (const CLI::Option* option : parsed->get_options()) {
      for (const std::string& name : option->get_lnames())
        names.push_back(name);
    }
    for (const std::string& word : words) {
      if (word.size() < 3 || word.rfind("--", 0) != 0) continue;
      const std::string bare = word.substr(2, word.find('=') - 2);
      const std::string match = moorsim::closest_name(bare, names);
      text += fmt::format("{}unknown option {}{}", text.empty() ? "" : "; ",
                          word.substr(0, bare.size() + 2),
                          match.empty() ? "" : fmt::format(" (did you mean --{}?)", match));
    }
  } else if (!words.empty() && !words.front().starts_with('-')) {
    std::vector<std::string> names;
    for (const CLI::App* sub : subcommands)
      names.push_back(sub->get_name());
    const std::string match = moorsim::closest_name(words.front(), names);
    text = fmt::format("unknown subcommand {}{}", words.front(),
                       match.empty() ? "" : fmt::format(" (did you mean {}?)", match));
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace moorsim::cli;

  CLI::App app{
      "moorsim: mooring-line analysis (quasi-static catenary solver, lumped-mass dynamics)",
      "moorsim"};
  app.set_version_flag("--version", fmt::format("moorsim {}", moorsim::kVersion));
  app.require_subcommand(1);

  StaticsArguments statics_args;
  CLI::App* statics = add_statics_command(app, statics_args);
  EquilibriumArguments equilibrium_args;
  CLI::App* equilibrium = add_equilibrium_command(app, equilibrium_args);
  RunArguments run_args;
  CLI::App* run = add_run_command(app, run_args);
  SimulateArguments simulate_args;
  CLI::App* simulate = add_simulate_command(app, simulate_args);
  ModesArguments modes_args;
  CLI::App* modes = add_modes_command(app, modes_args);
  CampaignArguments campaign_args;
  CLI::App* campaign = add_campaign_command(app, campaign_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version are "errors" with exit code 0: print them as CLI11 does.
    if (error.get_exit_code() == 0) return app.exit(error);
    const std::vector<const CLI::App*> subcommands = {statics,  equilibrium, run,
                                                      simulate, modes,       campaign};
    const CLI::App* parsed = nullptr;
    for (const CLI::App* sub : subcommands) {
      if (sub->parsed()) parsed = sub;
    }
    // A misspelt option is the likely cause of whatever CLI11 reports (a missing --tmax when
    // --tmx was typed): name it first, with the nearest option.
    const std::string unknown = unknown_words_text(app, parsed, subcommands);
    print_error(unknown.empty() ? error.what() : unknown.c_str());
    // Point at the help of the subcommand being parsed, if any.
    std::string help = "Run 'moorsim --help'";
    if (parsed != nullptr) help += fmt::format(" or 'moorsim {} --help'", parsed->get_name());
    fmt::print(stderr, "{} for usage.\n", help);
    return kExitBadInput;
  }

  try {
    if (statics->parsed()) return run_statics_command(statics_args);
    if (equilibrium->parsed()) return run_equilibrium_command(equilibrium_args);
    if (run->parsed()) return run_run_command(run_args);
    if (simulate->parsed()) return run_simulate_command(simulate_args);
    if (modes->parsed()) return run_modes_command(modes_args);
    if (campaign->parsed()) return run_campaign_command(campaign_args);
    print_error("no subcommand given");
    return kExitBadInput;
  } catch (const moorsim::SolverError& error) {
    print_error(with_cli_flags(error.what()).c_str());
    return kExitNoConvergence;
  } catch (const moorsim::Error& error) {
    // InputError (what() is "file:line: message") and every other error of reading and validating.
    print_error(with_cli_flags(error.what()).c_str());
    return kExitBadInput;
  } catch (const std::exception& error) {
    fmt::print(stderr, "moorsim: internal error: {}\n", error.what());
    return kExitInternalError;
  } catch (...) {
    fmt::print(stderr, "moorsim: internal error: unknown exception\n");
    return kExitInternalError;
  }
}
