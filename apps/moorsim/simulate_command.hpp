// moorsim CLI: the `moorsim simulate` subcommand (a deck with a prescribed vessel motion).
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace moorsim::cli {

/// The command line of `moorsim simulate`, as parsed.
struct SimulateArguments {
  std::string deck;                      ///< path of the input deck (MoorDyn layout)
  double tmax = 0.0;                     ///< --tmax T: simulated time, s
  double dt_coupling = 0.0;              ///< --dt-coupling DT: coupling (output) step, s
  std::string motion;                    ///< --motion FILE: prescribed motion ("" : points held)
  std::string interpolation = "linear";  ///< --interpolation: "linear" or "spline" (the motion's)
  double ramp = 0.0;                     ///< --ramp T: build-up ramp of the motion, s (0: none)
  std::string out_directory;             ///< --out DIR: where the outputs go ("" : the current one)
  std::string format = "out";            ///< --format: "out" (MoorDyn .MD.out) or "csv"
  bool vtk = false;                      ///< --vtk: VTK snapshots into <DIR>/vtk
  double vtk_every = 0.0;                ///< --vtk-every DT: s between snapshots (0: every row)
  std::optional<double> depth;           ///< --depth M: water depth, m
  std::optional<double> gravity;         ///< --gravity G: m/s^2
  std::optional<double> water_density;   ///< --density R: kg/m^3
  std::optional<double> dt_mooring;      ///< --dt-mooring DT: the deck's dtM (0: automatic steps)
  std::optional<double> tmax_ic;         ///< --tmax-ic T: the deck's TmaxIC (0: no relaxation)
  bool quiet = false;                    ///< --quiet: no progress bar, no summary on stdout
  bool strict = false;  ///< --strict: the warnings about the input are errors (exit 2)
};

/// Adds the `simulate` subcommand to `app`; parsing fills `args`. Returns the subcommand. Defined
/// in command_line.cpp: only that file and main.cpp include CLI11.
CLI::App* add_simulate_command(CLI::App& app, SimulateArguments& args);

/// Runs `moorsim simulate`: simulates the deck for --tmax seconds (moorsim::simulate_deck), writes
/// `<DIR>/<deck stem>.MD.out` (`.MD.csv` with --format csv), prints the warnings on stderr and a
/// summary on stdout, and returns kExitSuccess. Throws moorsim::InputError for a bad deck, motion
/// file or option value, moorsim::SolverError (naming the output written so far) when the
/// simulation diverges, moorsim::Error or std::exception otherwise.
int run_simulate_command(const SimulateArguments& args);

}  // namespace moorsim::cli
