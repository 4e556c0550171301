// moorsim CLI: the `moorsim run` subcommand (an OpenFAST MoorDyn driver file), and what it shares
// with `moorsim simulate` (simulate_command.hpp): the progress bar, the run summary and the report
// of a diverging simulation.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "moorsim/error.hpp"
#include "moorsim/output.hpp"
#include "moorsim/simulation.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace moorsim::cli {

/// The command line of `moorsim run`, as parsed.
struct RunArguments {
  std::string driver;                ///< path of the driver file (md_driver.inp)
  std::string format = "out";        ///< --format: "out" (MoorDyn .MD.out) or "csv"
  std::string vtk_directory;         ///< --vtk DIR: VTK snapshots into DIR ("" : none)
  double vtk_every = 0.0;            ///< --vtk-every DT: s between snapshots (0: every row)
  std::optional<double> dt_mooring;  ///< --dt-mooring DT: the deck's dtM overridden (0: automatic)
  std::optional<double> tmax_ic;  ///< --tmax-ic T: the deck's TmaxIC overridden (0: no relaxation)
  bool quiet = false;             ///< --quiet: no progress bar, no summary on stdout
  bool strict = false;            ///< --strict: the warnings about the input are errors (exit 2)
};

/// Adds the `run` subcommand to `app`; parsing fills `args`. Returns the subcommand. Defined in
/// command_line.cpp: only that file and main.cpp include CLI11.
CLI::App* add_run_command(CLI::App& app, RunArguments& args);

/// Runs `moorsim run`: runs the driver file (moorsim::run_driver), prints its warnings on stderr
/// and a summary on stdout, and returns kExitSuccess. Throws moorsim::InputError for a bad driver,
/// deck or motion file, moorsim::SolverError (naming the output written so far) when the simulation
/// diverges, moorsim::Error or std::exception otherwise.
int run_run_command(const RunArguments& args);

// --- shared by `run` and `simulate`
// ----------------------------------------------------------------

/// The time-series layout named by --format ("out" or "csv"; the option's check admits nothing
/// else).
OutputFormat output_format_from_option(const std::string& name);

/// A progress bar on stderr for RunSettings::progress: drawn only when `enabled` (stderr is a
/// terminal and --quiet was not given), redrawn with '\r' at most every 0.1 s with the elapsed
/// time and the estimated time left (at the rate since the first coupling step), ended with a
/// newline by finish() or the destructor (so that an error message starts on a line of its own).
class ProgressBar {
 public:
  ProgressBar(bool enabled, std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Draws `fraction` (0..1) of the run done, unless the last drawing is less than 0.1 s old (the
  /// end, fraction 1, is always drawn).
  void update(double fraction);
  /// Ends the bar's line (once; nothing when nothing was drawn).
  void finish();

 private:
  void draw(double fraction);

  bool enabled_;
  std::string label_;
  bool drawn_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool rate_started_ = false;  // the first fraction > 0 was drawn, at rate_start_
  std::chrono::steady_clock::time_point rate_start_;
  double rate_fraction_ = 0.0;
  std::size_t drawn_width_ = 0;  // characters of the last drawing
};

/// True when the progress bar should be drawn: stderr is a terminal and not `quiet`.
bool progress_wanted(bool quiet);

/// Prints the warnings of the inputs before the run starts (RunSettings::on_start): fills
/// `settings.on_start` with report_input_warnings(warnings, strict), counting them in `*printed`.
void report_warnings_at_start(RunSettings& settings, bool strict, std::size_t* printed);

/// Prints on stderr the warnings of `result` after its first `printed` (those printed before the
/// run), one "warning: ..." line each, and one when the dynamic relaxation did not converge.
void print_run_warnings(const SimulationResult& result, std::size_t printed);

/// The summary of a finished run, several "key: value" lines ending in '\n': the output file and
/// its rows, the time span, the coupling steps (of `dt_coupling`, when known) and the mooring step
/// used, the initial condition, the VTK snapshots (when `vtk_directory` is not empty), and per line
/// the largest strain, stretched length, tension and length on the seabed over the run.
std::string run_summary(const std::string& command, const std::string& input,
                        const SimulationResult& result, std::optional<double> dt_coupling,
                        const std::string& vtk_directory);

/// The SolverError to report when the run of `input` (driver or deck path) diverged: "INPUT: the
/// simulation diverged: " and `error`'s message, followed by what the output file `output_path`
/// holds: "outputs up to t = ... s are in PATH", or that no output rows were written.
/// `rows_may_exist` is false when the run failed before its first coupling step ended (the file
/// then holds nothing of this run, even if an older one is there).
SolverError diverged_error(const std::string& input, const SolverError& error,
                           const std::string& output_path, bool rows_may_exist);

}  // namespace moorsim::cli
