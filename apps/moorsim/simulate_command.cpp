#include "simulate_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>

#include "exit_status.hpp"
#include "moorsim/error.hpp"
#include "moorsim/simulation.hpp"
#include "run_command.hpp"

namespace moorsim::cli {
namespace {

namespace fs = std::filesystem;

// The output directory of --out, created when missing ("" stays "": the current directory).
fs::path output_directory(const std::string& option) {
  if (option.empty()) return {};
  const fs::path dir(option);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError(fmt::format("--out {}: cannot create the directory{}{}", option,
                                 ec ? ": " : " (a file of that name exists)", ec.message()));
  }
  return dir;
}

}  // namespace

CLI::App* add_simulate_command(CLI::App& app, SimulateArguments& args) {
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate a MoorDyn deck with a prescribed vessel motion and write its outputs");
  cmd->footer(
      "Writes <DIR>/<deck stem>.MD.out (the deck's OUTPUTS channels, or FAIRTEN/ANCHTEN of every "
      "line when it has none). SI units; motion angles in degrees. Exit status: 0 done, 2 bad "
      "input, 3 the simulation diverged (rows written so far are kept), 1 internal error.");
  cmd->add_option("DECK", args.deck, "Input deck (MoorDyn layout)")->required()->type_name("PATH");
  cmd->add_option("--tmax", args.tmax, "Simulated time, s (> 0)")
      ->required()
      ->type_name("T")
      ->check(finite_number_check("a positive number", [](double v) { return v > 0.0; }));
  cmd->add_option("--dt-coupling", args.dt_coupling,
                  "Coupling step, s (> 0): the motion is sampled and an output row written every "
                  "DT (or every dtOut of the deck)")
      ->required()
      ->type_name("DT")
      ->check(finite_number_check("a positive number", [](double v) { return v > 0.0; }));
  cmd->add_option("--motion", args.motion,
                  "Prescribed motion: time plus 6 columns (surge sway heave m, roll pitch yaw deg) "
                  "or 3 per coupled point (world positions); default: coupled points held")
      ->type_name("FILE");
  cmd->add_option("--out", args.out_directory,
                  "Output directory, created if missing (default: the current directory)")
      ->type_name("DIR");
  cmd->add_option("--format", args.format,
                  "Time-series layout: out (MoorDyn .MD.out, default) or csv (.MD.csv)")
      ->type_name("FORMAT")
      ->check(CLI::IsMember({"out", "csv"}));
  cmd->add_flag("--vtk", args.vtk,
                "Also write VTK snapshots of the lines (.vtp per output row, .pvd index) into "
                "<DIR>/vtk");
  cmd->add_option_function<double>(
         "--depth", [&args](const double& v) { args.depth = v; },
         "Water depth, m (overrides the deck's WtrDpth)")
      ->type_name("M")
      ->check(finite_number_check("a positive number", [](double v) { return v > 0.0; }));
  cmd->add_option_function<double>(
         "--gravity", [&args](const double& v) { args.gravity = v; },
         "Gravitational acceleration, m/s^2 (overrides the deck's g; default 9.80665)")
      ->type_name("G")
      ->check(finite_number_check("a positive number", [](double v) { return v > 0.0; }));
  cmd->add_option_function<double>(
         "--density", [&args](const double& v) { args.water_density = v; },
         "Water density, kg/m^3 (overrides the deck's rho; default 1025)")
      ->type_name("R")
      ->check(finite_number_check("a non-negative number", [](double v) { return v >= 0.0; }));
  cmd->add_flag("--quiet", args.quiet, "No progress bar and no summary (warnings, errors remain)");
  return cmd;
}

int run_simulate_command(const SimulateArguments& args) {
  RunSettings run;
  run.format = output_format_from_option(args.format);
  const fs::path dir = output_directory(args.out_directory);
  const std::string stem = fs::path(args.deck).stem().string();
  const char* extension = run.format == OutputFormat::Csv ? ".MD.csv" : ".MD.out";

  SimulateSettings settings;
  settings.tmax = args.tmax;
  settings.dt_coupling = args.dt_coupling;
  settings.motion_path = args.motion;
  settings.output_path = (dir / (stem + extension)).string();
  settings.read.depth = args.depth;
  settings.read.gravity = args.gravity;
  settings.read.water_density = args.water_density;
  if (args.vtk) run.vtk_directory = (dir / "vtk").string();

  ProgressBar bar(progress_wanted(args.quiet), "moorsim simulate");
  bool stepped = false;  // a coupling step completed, so the output file is this run's
  run.progress = [&bar, &stepped](double fraction) {
    stepped = true;
    bar.update(fraction);
  };

  bar.update(0.0);  // shown while the initial relaxation runs
  SimulationResult result;
  try {
    result = simulate_deck(args.deck, settings, run);
  } catch (const SolverError& error) {
    bar.finish();
    throw diverged_error(args.deck, error, settings.output_path, stepped);
  }
  bar.finish();

  print_warnings(result);
  if (!args.quiet) {
    write_stdout(run_summary("simulate", args.deck, result, args.dt_coupling, run.vtk_directory));
  }
  return kExitSuccess;
}

}  // namespace moorsim::cli
