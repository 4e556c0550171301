#include "run_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "cli_common.hpp"
#include "exit_status.hpp"
#include "moorsim/driver.hpp"

namespace moorsim::cli {
namespace {

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);  // at most ~10 redraws per second
constexpr int kBarWidth = 30;                                     // characters between the brackets
constexpr std::size_t kChannelsListed = 8;  // channel names printed in the summary, at most

std::string channel_list(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size() && k < kChannelsListed; ++k) {
    text += (k == 0 ? "" : " ") + names[k];
  }
  if (names.size() > kChannelsListed) text += " ...";
  return text;
}

std::string initial_condition_text(const InitialConditionSummary& ic) {
  std::string text;
  if (!ic.relaxed) {
    text = "catenary start, no dynamic relaxation";
  } else if (ic.converged()) {
    text = fmt::format("dynamic relaxation converged after {:g} s", ic.simulated_time);
  } else {
    text = fmt::format("dynamic relaxation did not converge in {:g} s (TmaxIC)", ic.simulated_time);
  }
  return text + fmt::format("; lines started straight: {}", ic.lines_straight);
}

}  // namespace

// --- shared by `run` and `simulate`
// ----------------------------------------------------------------

OutputFormat output_format_from_option(const std::string& name) {
  if (name == "out") return OutputFormat::MoorDynOut;
  if (name == "csv") return OutputFormat::Csv;
  throw InputError(fmt::format("--format: expected 'out' or 'csv', got '{}'", name));
}

ProgressBar::ProgressBar(bool enabled, std::string label)
    : enabled_(enabled), label_(std::move(label)), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(double fraction) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!rate_started_ && fraction > 0.0) {
    // The rate of the run is measured from here: the initial relaxation before is not part of it.
    rate_started_ = true;
    rate_start_ = now;
    rate_fraction_ = fraction;
  }
  if (drawn_ && fraction < 1.0 && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  draw(fraction);
}

void ProgressBar::draw(double fraction) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // The time left at the rate since the first coupling step ended (none at the ends).
  std::optional<double> remaining;
  if (rate_started_ && fraction > rate_fraction_ && fraction < 1.0) {
    const double seconds = std::chrono::duration<double>(now - rate_start_).count();
    remaining = seconds / (fraction - rate_fraction_) * (1.0 - fraction);
  }
  std::string text = progress_text(label_, kBarWidth, fraction, elapsed, remaining);
  const std::size_t width = text.size();
  if (width < drawn_width_) text.append(drawn_width_ - width, ' ');  // clear the longer last one
  drawn_width_ = width;
  fmt::print(stderr, "\r{}", text);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (drawn_) {
    std::fputc('\n', stderr);
    std::fflush(stderr);
  }
}

bool progress_wanted(bool quiet) {
  return !quiet && isatty(STDERR_FILENO) == 1;
}

void report_warnings_at_start(RunSettings& settings, bool strict, std::size_t* printed) {
  settings.on_start = [strict, printed](const std::vector<std::string>& warnings) {
    report_input_warnings(warnings, strict);
    *printed = warnings.size();
  };
}

void print_run_warnings(const SimulationResult& result, std::size_t printed) {
  if (printed < result.warnings.size()) {
    print_warnings(std::vector<std::string>(
        result.warnings.begin() + static_cast<std::ptrdiff_t>(printed), result.warnings.end()));
  }
  if (result.initial.relaxed && !result.initial.converged()) {
    fmt::print(stderr,
               "warning: the dynamic relaxation did not settle to threshIC within TmaxIC = {:g} s; "
               "the run started from its last state\n",
               result.initial.simulated_time);
  }
}

std::string run_summary(const std::string& command, const std::string& input,
                        const SimulationResult& result, std::optional<double> dt_coupling,
                        const std::string& vtk_directory) {
  const std::size_t rows = result.time.size();
  std::string text = fmt::format("moorsim {}: {}\n", command, input);
  if (!result.output_path.empty()) {
    text +=
        fmt::format("output: {} ({}, {}: {})\n", result.output_path, plural(rows, "row", "rows"),
                    plural(result.names.size(), "channel", "channels"), channel_list(result.names));
  }
  if (rows > 0) {
    text += fmt::format("output times: {:g} to {:g} s\n", result.time.front(), result.time.back());
  }
  text += fmt::format("coupling steps: {}", result.coupling_steps);
  if (dt_coupling) text += fmt::format(" of {:g} s", *dt_coupling);
  text += fmt::format("; mooring step dtM: {:g} s\n", result.mooring_step);
  const IntegratorLog& log = result.integrator;
  if (log.steps > 0) {
    // The steps the integrator took (automatic steps, GenAlpha's Newton work and step halvings).
    text += fmt::format("mooring steps taken: {} of {:.4g} to {:.4g} s", log.steps, log.min_step,
                        log.max_step);
    if (log.newton_iterations > 0 || log.jacobians > 0) {
      text += fmt::format(" (GenAlpha: {} Newton iterations, {} Jacobians, {} step halvings)",
                          log.newton_iterations, log.jacobians, log.step_halvings);
    }
    text += "\n";
    if (!log.message.empty()) text += fmt::format("last step halving: {}\n", log.message);
  }
  text += fmt::format("initial condition: {}\n", initial_condition_text(result.initial));
  for (const RunFailure& f : result.failures) {
    text += fmt::format("failure {}: line {} end {} detached at t = {:g} s (tension {:.6g} N)\n",
                        f.failure, f.line, f.end, f.time, f.tension);
  }
  if (!vtk_directory.empty()) {
    text += fmt::format("vtk: {} (.vtp) and a .pvd index in {}\n",
                        plural(result.vtk_snapshots, "snapshot", "snapshots"), vtk_directory);
  }
  for (const LineStretch& line : result.lines) {
    text += fmt::format(
        "line {} (largest over the run): strain {:.4g} %, stretched length {:.7g} m (unstretched "
        "{:.7g} m), tension {:.6g} N, on the seabed {:.6g} m\n",
        line.id, 100.0 * line.max_strain, line.stretched_length, line.unstretched_length,
        line.max_tension, line.seabed_length);
    if (line.breaking_load > 0.0) {
      // The line type's MBL (the line-type library's): the run's largest tension over it.
      text += fmt::format(
          "line {}: largest tension over MBL {:.4g} (MBL {:.6g} N, safety factor "
          "{:.4g})\n",
          line.id, line.tension_over_mbl(), line.breaking_load, line.safety_factor());
    }
  }
  return text;
}

SolverError diverged_error(const std::string& input, const SolverError& error,
                           const std::string& output_path, bool rows_may_exist) {
  std::string note =
      "it failed before the first coupling step ended (in the initial relaxation, if the deck "
      "asks for one); no output rows were written";
  if (rows_may_exist) {
    note = "no output rows were written";
    try {
      const OutTable table = read_out_table(output_path);
      note = fmt::format("outputs up to t = {:g} s are in {}", table.time[table.time.size() - 1],
                         output_path);
    } catch (const Error&) {
      // No data row yet (the reader refuses a file of headers only), or the file is gone.
    }
  }
  return SolverError(fmt::format("{}: the simulation diverged: {}; {}", input, error.what(), note));
}

// --- moorsim run --------------------------------------------------------------------------------

int run_run_command(const RunArguments& args) {
  RunSettings settings;
  settings.format = output_format_from_option(args.format);
  settings.vtk_directory = args.vtk_directory;
  settings.vtk_interval = args.vtk_every;
  settings.mooring_step = args.dt_mooring;
  settings.relaxation_time = args.tmax_ic;
  std::size_t printed = 0;  // warnings printed before the run
  report_warnings_at_start(settings, args.strict, &printed);
  ProgressBar bar(progress_wanted(args.quiet), "moorsim run");
  bool stepped = false;  // a coupling step completed, so the output file is this run's
  settings.progress = [&bar, &stepped](double fraction) {
    stepped = true;
    bar.update(fraction);
  };

  bar.update(0.0);  // shown while the initial relaxation runs
  SimulationResult result;
  try {
    result = run_driver(args.driver, settings);
  } catch (const InputError& error) {
    // A setting's message names the library's setting: said with the flag that sets it.
    if (!error.where().str().empty()) throw;
    bar.finish();
    throw InputError(with_cli_flags(error.message()));
  } catch (const SolverError& error) {
    bar.finish();
    // The driver was read once already, so reading it again for the output path succeeds.
    throw diverged_error(args.driver, error, read_md_driver(args.driver).output_path(), stepped);
  }
  bar.finish();

  print_run_warnings(result, printed);
  if (!args.quiet) {
    write_stdout(run_summary("run", args.driver, result, std::nullopt, args.vtk_directory));
  }
  return kExitSuccess;
}

}  // namespace moorsim::cli
