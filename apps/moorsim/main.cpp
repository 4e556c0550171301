// moorsim: the command-line tool. One function per subcommand (statics_command.cpp, ...); this file
// parses the command line, dispatches, and turns exceptions into messages on stderr and exit
// statuses (exit_status.hpp). The tool is the only part of moorsim that prints.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <string>

#include "equilibrium_command.hpp"
#include "exit_status.hpp"
#include "modes_command.hpp"
#include "moorsim/error.hpp"
#include "moorsim/version.hpp"
#include "run_command.hpp"
#include "simulate_command.hpp"
#include "statics_command.hpp"

namespace {

void print_error(const char* what) {
  fmt::print(stderr, "moorsim: error: {}\n", what);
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version are "errors" with exit code 0: print them as CLI11 does.
    if (error.get_exit_code() == 0) return app.exit(error);
    print_error(error.what());
    // Point at the help of the subcommand being parsed, if any.
    std::string help = "Run 'moorsim --help'";
    for (const CLI::App* sub : {statics, equilibrium, run, simulate, modes}) {
      if (sub->parsed()) help += fmt::format(" or 'moorsim {} --help'", sub->get_name());
    }
    fmt::print(stderr, "{} for usage.\n", help);
    return kExitBadInput;
  }

  try {
    if (statics->parsed()) return run_statics_command(statics_args);
    if (equilibrium->parsed()) return run_equilibrium_command(equilibrium_args);
    if (run->parsed()) return run_run_command(run_args);
    if (simulate->parsed()) return run_simulate_command(simulate_args);
    if (modes->parsed()) return run_modes_command(modes_args);
    print_error("no subcommand given");
    return kExitBadInput;
  } catch (const moorsim::SolverError& error) {
    print_error(error.what());
    return kExitNoConvergence;
  } catch (const moorsim::Error& error) {
    // InputError (what() is "file:line: message") and every other error of reading and validating.
    print_error(error.what());
    return kExitBadInput;
  } catch (const std::exception& error) {
    fmt::print(stderr, "moorsim: internal error: {}\n", error.what());
    return kExitInternalError;
  } catch (...) {
    fmt::print(stderr, "moorsim: internal error: unknown exception\n");
    return kExitInternalError;
  }
}
