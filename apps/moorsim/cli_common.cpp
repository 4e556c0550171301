#include "cli_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "json.hpp"
#include "moorsim/error.hpp"

namespace moorsim::cli {
namespace {

bool contains_word_depth(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("depth") != std::string::npos;
}

}  // namespace

// --- text ----------------------------------------------------------------------------------------

std::string number_text(double x, int digits) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0.0) return "0";  // no "-0" in tables
  return fmt::format("{:.{}g}", x, digits);
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  return text;
}

std::string plural(long long n, std::string_view singular, std::string_view plural_form) {
  return fmt::format("{} {}", n, n == 1 ? singular : plural_form);
}

std::string duration_text(double seconds) {
  if (!(seconds >= 0.0)) seconds = 0.0;
  if (seconds < 59.95) return fmt::format("{:.1f} s", seconds);
  const auto whole = static_cast<long long>(std::llround(seconds));
  if (whole < 3600) return fmt::format("{} min {:02d} s", whole / 60, whole % 60);
  return fmt::format("{} h {:02d} min", whole / 3600, (whole % 3600) / 60);
}

std::string progress_text(std::string_view label, int width, double fraction, double elapsed,
                          std::optional<double> remaining) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(std::floor(fraction * width));
  std::string text = fmt::format("{} [{}{}] {:3.0f}%  {:.1f} s", label, std::string(filled, '#'),
                                 std::string(width - filled, '-'), 100.0 * fraction, elapsed);
  if (remaining) text += fmt::format(", {} left", duration_text(*remaining));
  return text;
}

const char* kind_name(PointKind kind) {
  switch (kind) {
    case PointKind::Fixed:
      return "fixed";
    case PointKind::Vessel:
      return "vessel";
    case PointKind::Free:
      return "free";
  }
  return "unknown";
}

EndForce end_force(const Eigen::Vector3d& force) {
  return {std::hypot(force.x(), force.y()), force.z(), force.norm()};
}

std::vector<std::string> line_cells(int id, const Eigen::Vector3d& fairlead_force,
                                    const Eigen::Vector3d& anchor_force, double seabed_length) {
  const EndForce fair = end_force(fairlead_force);
  const EndForce anch = end_force(anchor_force);
  return {fmt::format("{}", id),
          number_text(fair.horizontal, kTextDigits),
          number_text(fair.vertical, kTextDigits),
          number_text(fair.total, kTextDigits),
          number_text(anch.horizontal, kTextDigits),
          number_text(anch.vertical, kTextDigits),
          number_text(anch.total, kTextDigits),
          number_text(seabed_length, kTextDigits)};
}

std::string offset_text(const Vector6d& q, int digits) {
  return fmt::format("surge {} m, sway {} m, heave {} m, roll {} deg, pitch {} deg, yaw {} deg",
                     number_text(q[0], digits), number_text(q[1], digits),
                     number_text(q[2], digits), number_text(q[3], digits),
                     number_text(q[4], digits), number_text(q[5], digits));
}

std::vector<std::string> stretch_cells(const LineStretch& stretch) {
  // T/MBL: "-" for a line type without a breaking load.
  const double utilization = stretch.tension_over_mbl();
  return {number_text(stretch.stretched_length, kTextDigits),
          number_text(100.0 * stretch.max_strain, kTextDigits),
          std::isnan(utilization) ? std::string("-") : number_text(utilization, kTextDigits)};
}

void write_stretch(JsonWriter& json, const LineStretch& stretch) {
  json.key("stretched_length").value(stretch.stretched_length);
  json.key("max_strain").value(stretch.max_strain);
  json.key("max_tension").value(stretch.max_tension);
  // The line type's MBL (0: unknown), tension over MBL and safety factor (null when unknown).
  json.key("breaking_load").value(stretch.breaking_load);
  json.key("tension_over_mbl").value(stretch.tension_over_mbl());
  json.key("safety_factor").value(stretch.safety_factor());
}

void write_warnings(JsonWriter& json, const std::vector<std::string>& warnings) {
  json.key("warnings").begin_array();
  for (const std::string& warning : warnings)
    json.value(with_cli_flags(warning));
  json.end_array();
}

Table::Table(std::vector<std::string> headers, std::vector<bool> left_aligned)
    : headers_(std::move(headers)), left_(std::move(left_aligned)) {
  left_.resize(headers_.size(), false);
}

void Table::add_row(std::vector<std::string> cells) {
  cells.resize(headers_.size());
  rows_.push_back(std::move(cells));
}

std::string Table::str() const {
  std::vector<std::size_t> widths(headers_.size());
  for (std::size_t j = 0; j < headers_.size(); ++j) {
    widths[j] = headers_[j].size();
    for (const auto& row : rows_)
      widths[j] = std::max(widths[j], row[j].size());
  }
  std::string out;
  const auto append_row = [&](const std::vector<std::string>& cells) {
    std::string line = " ";
    for (std::size_t j = 0; j < cells.size(); ++j) {
      line += "  ";
      line += left_[j] ? fmt::format("{:<{}}", cells[j], widths[j])
                       : fmt::format("{:>{}}", cells[j], widths[j]);
    }
    while (!line.empty() && line.back() == ' ')
      line.pop_back();
    out += line;
    out += '\n';
  };
  append_row(headers_);
  std::vector<std::string> rule;
  for (const std::size_t w : widths)
    rule.emplace_back(w, '-');
  append_row(rule);
  for (const auto& row : rows_)
    append_row(row);
  return out;
}

std::string no_convergence_text(const std::string& deck_path, std::string_view what,
                                SolverStatus status, std::string_view work, double residual,
                                std::string_view message) {
  message = trimmed(message);
  return fmt::format("moorsim: error: {}: {} did not converge ({} after {}, residual {:.6g} N){}{}",
                     deck_path, what, to_string(status), work, residual,
                     message.empty() ? "" : ": ", message);
}

InputError invalid_input_error(const std::string& deck_path, std::string_view what,
                               std::string_view message) {
  message = trimmed(message);
  return InputError(
      fmt::format("{}: {}: {}", deck_path, what, message.empty() ? "invalid input" : message));
}

// --- input and output ----------------------------------------------------------------------------

void write_stdout(const std::string& text) {
  if (std::fputs(text.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
    throw std::runtime_error("cannot write to standard output");
  }
}

ReadOptions read_options(std::optional<double> depth, std::optional<double> gravity,
                         std::optional<double> water_density) {
  ReadOptions options;
  options.depth = depth;
  options.gravity = gravity;
  options.water_density = water_density;
  return options;
}

Deck read_deck_for_cli(const std::string& path, const ReadOptions& options) {
  try {
    return read_deck(path, options);
  } catch (const InputError& error) {
    // The reader's message may already say what to do.
    if (options.depth || error.message().find("--depth") != std::string::npos) throw;
    bool depth_is_the_reason = contains_word_depth(error.message());
    if (!depth_is_the_reason) {
      ReadOptions with_depth = options;
      with_depth.depth =
          1.0e4;  // deeper than any deck's points, so that only a missing depth can matter
      try {
        // Only a MAP deck lacks the depth: a MoorDyn deck that reads with this one has a depth of
        // its own, too shallow for its points, and the hint would be false.
        depth_is_the_reason = read_deck(path, with_depth).format == "map";
      } catch (const Error&) {
        // some other problem as well: report the first error as it is
      }
    }
    if (!depth_is_the_reason) throw;
    throw InputError(
        error.where(),
        error.message() + " (this deck does not give the water depth: pass it with --depth M)");
  }
}

std::string with_cli_flags(std::string text) {
  // The library's setting names that its warnings and messages mention, and the flags that set
  // them.
  static constexpr std::pair<std::string_view, std::string_view> kFlags[] = {
      {"(ramp_duration)", "(--ramp T)"},
      {"SimulateSettings::tmax", "--tmax"},
      {"SimulateSettings::dt_coupling", "--dt-coupling"},
      {"SimulateSettings::ramp_duration", "--ramp"},
      {"SimulateSettings::motion_path", "--motion"},
      {"RunSettings::vtk_interval", "--vtk-every"},
  };
  for (const auto& [setting, flag] : kFlags) {
    for (std::size_t at = text.find(setting); at != std::string::npos;
         at = text.find(setting, at + flag.size())) {
      text.replace(at, setting.size(), flag);
    }
  }
  // The dynamics settings have no flags: the deck's OPTIONS set them (dtM, ...).
  return with_moordyn_names(std::move(text));
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings)
    fmt::print(stderr, "warning: {}\n", with_cli_flags(warning));
}

void report_input_warnings(const std::vector<std::string>& warnings, bool strict) {
  if (!strict) {
    print_warnings(warnings);
    return;
  }
  if (warnings.empty()) return;
  for (std::size_t k = 0; k + 1 < warnings.size(); ++k)
    fmt::print(stderr, "moorsim: error: {}\n", with_cli_flags(warnings[k]));
  throw InputError(with_cli_flags(warnings.back()));
}

Pose pose_from_offset(const std::vector<double>& offset) {
  constexpr double kRadPerDegree = std::numbers::pi / 180.0;
  const Vector6d q = offset_values(offset);
  Pose pose;
  pose.translation = q.head<3>();
  pose.rotation = q.tail<3>() * kRadPerDegree;
  return pose;
}

Vector6d pose_vector_degrees(const Pose& pose) {
  constexpr double kDegreePerRad = 180.0 / std::numbers::pi;
  Vector6d q;
  q << pose.translation, pose.rotation * kDegreePerRad;
  return q;
}

Vector6d offset_values(const std::vector<double>& offset) {
  Vector6d q = Vector6d::Zero();
  if (offset.empty()) return q;
  if (offset.size() != 6) {
    throw InputError(
        fmt::format("--offset takes 6 numbers (X Y Z RX RY RZ), got {}", offset.size()));
  }
  for (int k = 0; k < 6; ++k)
    q[k] = offset[static_cast<std::size_t>(k)];
  return q;
}

PlatformEquilibrium solve_platform(const std::string& deck_path, const Deck& deck,
                                   const RigidBody& body, const std::vector<double>& load,
                                   const Pose& start) {
  Vector6d l = Vector6d::Zero();
  for (std::size_t k = 0; k < load.size() && k < 6; ++k)
    l[static_cast<Eigen::Index>(k)] = load[k];
  PlatformOptions options;
  options.network = deck.statics;
  PlatformEquilibrium eq;
  try {
    eq = solve_platform_equilibrium(deck.system, body, l, options, start);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: platform equilibrium: {}", deck_path, e.message()));
  }
  if (eq.summary.status == SolverStatus::InvalidInput) {
    throw invalid_input_error(deck_path, "platform equilibrium", eq.summary.message);
  }
  return eq;
}

std::string platform_no_convergence_text(const std::string& deck_path,
                                         const PlatformSummary& summary) {
  return no_convergence_text(deck_path, "platform equilibrium", summary.status,
                             plural(summary.iterations, "iteration", "iterations"),
                             std::max(summary.force_residual, summary.moment_residual),
                             summary.message);
}

std::string platform_status_line(const PlatformSummary& summary) {
  std::string line =
      fmt::format("platform: {}, {}, residual {} N, {} N m", to_string(summary.status),
                  plural(summary.iterations, "iteration", "iterations"),
                  number_text(summary.force_residual, kTextDigits),
                  number_text(summary.moment_residual, kTextDigits));
  const std::string_view message = trimmed(summary.message);
  if (!message.empty()) line += fmt::format(" ({})", message);
  return line;
}

// --- the lumped-mass static equilibrium ----------------------------------------------------------

LumpedMassEquilibrium solve_equilibrium(const std::string& deck_path, const DynamicModel& model,
                                        const Pose& pose) {
  LumpedMassEquilibrium equilibrium{.state = model.make_state(model.vessel_kinematics(pose)),
                                    .summary = {}};
  equilibrium.summary = model.solve_static(equilibrium.state);
  if (equilibrium.summary.status == SolverStatus::InvalidInput)
    throw invalid_input_error(deck_path, "equilibrium", equilibrium.summary.message);
  return equilibrium;
}

}  // namespace moorsim::cli
