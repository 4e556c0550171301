// moorsim CLI: the `moorsim equilibrium` subcommand, the static equilibrium of the lumped-mass
// model (DynamicModel::solve_static) of a deck with its coupled points at their deck positions.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace moorsim::cli {

/// The command line of `moorsim equilibrium`, as parsed.
struct EquilibriumArguments {
  std::string deck;                     ///< path of the input deck
  std::optional<double> depth;          ///< --depth M: water depth, m
  std::optional<double> gravity;        ///< --gravity G: m/s^2
  std::optional<double> water_density;  ///< --density R: kg/m^3
  std::vector<double> offset;           ///< --offset X Y Z RX RY RZ: m and deg (empty: no offset)
  bool json = false;                    ///< --json: one JSON object on stdout instead of the tables
  bool strict = false;                  ///< --strict: the deck's warnings are errors (exit 2)
};

/// Adds the `equilibrium` subcommand to `app` (in command_line.cpp, the one file that includes
/// CLI11); parsing fills `args`. Returns the subcommand.
CLI::App* add_equilibrium_command(CLI::App& app, EquilibriumArguments& args);

/// Runs `moorsim equilibrium`: reads the deck, builds its lumped-mass model, solves the static
/// equilibrium with the coupled points where the vessel at --offset puts them, prints
/// the report on stdout and returns the exit status (kExitSuccess, or kExitNoConvergence with the
/// report printed anyway). Throws moorsim::InputError for an unreadable or invalid deck,
/// moorsim::Error or std::exception otherwise.
int run_equilibrium_command(const EquilibriumArguments& args);

}  // namespace moorsim::cli
