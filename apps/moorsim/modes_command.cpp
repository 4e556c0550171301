#include "modes_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "exit_status.hpp"
#include "json.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "moorsim/io.hpp"
#include "moorsim/modes.hpp"
#include "moorsim/output.hpp"
#include "moorsim/platform.hpp"
#include "moorsim/statics.hpp"

namespace moorsim::cli {
namespace {

using Vec3 = Eigen::Vector3d;

// Significant digits of the report's frequencies, periods, residual and step.
constexpr int kModesDigits = 6;
constexpr int kStiffnessDigits = 12;
constexpr int kAsymmetryDigits = 3;

// Everything the report shows.
struct ModesReport {
  std::string deck_path;
  const Deck* deck = nullptr;
  const DynamicModel* model = nullptr;
  LumpedMassStaticsSummary equilibrium;
  Vector6d offset = Vector6d::Zero();  // --offset: m and deg
  LinearizationOptions linearization;
  const LinearizedModel* linear = nullptr;
  ModalResult system_modes;
  std::vector<ModalResult> line_modes;  // one per line
  std::optional<Matrix6d> stiffness;
  std::string stiffness_note;                             // why there is none
  const std::vector<std::vector<Vec3>>* nodes = nullptr;  // equilibrium node positions per line
};

std::string dominant_text(const System& system, const Mode& m) {
  if (m.dominant_line >= 0)
    return fmt::format("line {}", system.lines[static_cast<std::size_t>(m.dominant_line)].id);
  if (m.dominant_point >= 0)
    return fmt::format("point {}", system.points[static_cast<std::size_t>(m.dominant_point)].id);
  return "-";
}

std::string modes_table(const System& system, const ModalResult& r) {
  Table t({"mode", "frequency (Hz)", "period (s)", "dominant", "share", "kind"},
          {false, false, false, true, false, true});
  for (std::size_t j = 0; j < r.modes.size(); ++j) {
    const Mode& m = r.modes[j];
    std::string kind = to_string(m.kind);
    if (m.eigenvalue < 0.0) kind += " (unstable)";
    t.add_row({fmt::format("{}", j + 1), number_text(m.frequency, kModesDigits),
               number_text(m.period, kModesDigits), dominant_text(system, m),
               fmt::format("{:.2f}", m.dominant_share), kind});
  }
  return t.str();
}

std::string text_report(const ModesReport& r) {
  const System& system = r.deck->system;
  std::string out;
  int segments = 0;
  for (const Line& l : system.lines)
    segments += l.segments;
  out += fmt::format(
      "moorsim modes: {} ({} deck: {} line{}, {} segments, {} fixed, {} vessel, {} free point{})\n",
      r.deck_path, r.deck->format, system.lines.size(), system.lines.size() == 1 ? "" : "s",
      segments, system.count(PointKind::Fixed), system.count(PointKind::Vessel),
      system.count(PointKind::Free), system.count(PointKind::Free) == 1 ? "" : "s");
  out += fmt::format(
      "equilibrium: lumped mass, coupled points at the vessel offset ({}), {}, {} iteration{}, "
      "residual {} N\n",
      offset_text(r.offset, kStiffnessDigits), to_string(r.equilibrium.status),
      r.equilibrium.iterations, r.equilibrium.iterations == 1 ? "" : "s",
      number_text(r.equilibrium.residual, kModesDigits));
  out += fmt::format(
      "linearization: {} unknown and {} coupled degrees of freedom; central differences with a "
      "step of {} x the segment length; K symmetrised (relative asymmetry {})\n",
      r.linear->unknown_dofs, r.linear->coupled_dofs,
      number_text(r.linearization.relative_step, kModesDigits),
      number_text(r.linear->asymmetry, kAsymmetryDigits));
  out +=
      "\nSystem modes (vessel and fixed points held; kind: the direction holding 3/4 of the "
      "kinetic energy; share: the dominant line's or point's part of it)\n";
  out += modes_table(system, r.system_modes);
  for (std::size_t l = 0; l < r.line_modes.size(); ++l) {
    out +=
        fmt::format("\nLine {} alone (its ends and every other line held)\n", system.lines[l].id);
    out += modes_table(system, r.line_modes[l]);
  }
  if (r.stiffness) {
    out +=
        "\nVessel stiffness of the linearized lumped-mass model (condensed onto the fairleads), "
        "K_ij = -dF_i/dq_j (N/m, N/rad, N m/m, N m/rad) about the vessel reference point at (0, 0, "
        "0) m\n";
    std::vector<std::string> headers = {""};
    headers.insert(headers.end(), kDofNames.begin(), kDofNames.end());
    Table k(std::move(headers), {true});
    for (int i = 0; i < 6; ++i) {
      std::vector<std::string> row = {kDofNames[static_cast<std::size_t>(i)]};
      for (int j = 0; j < 6; ++j)
        row.push_back(number_text((*r.stiffness)(i, j), kStiffnessDigits));
      k.add_row(std::move(row));
    }
    out += k.str();
  } else if (!r.stiffness_note.empty()) {
    out += fmt::format("\nVessel stiffness: {}\n", r.stiffness_note);
  }
  return out;
}

void json_modes(JsonWriter& json, const System& system, const ModalResult& r) {
  const auto vec3 = [&](const Vec3& v) {
    const std::array<double, 3> values = {v.x(), v.y(), v.z()};
    json.array(values);
  };
  json.begin_object();
  if (r.line >= 0) json.key("id").value(system.lines[static_cast<std::size_t>(r.line)].id);
  json.key("dofs").value(r.dofs);
  json.key("residual").value(r.summary.residual);
  json.key("modes").begin_array();
  for (std::size_t j = 0; j < r.modes.size(); ++j) {
    const Mode& m = r.modes[j];
    json.begin_object();
    json.key("mode").value(static_cast<int>(j + 1));
    json.key("frequency").value(m.frequency);
    json.key("period").value(m.period);
    json.key("eigenvalue").value(m.eigenvalue);
    json.key("modal_mass").value(m.modal_mass);
    json.key("kind").value(to_string(m.kind));
    json.key("shares").begin_object();
    json.key("longitudinal").value(m.longitudinal_share);
    json.key("transverse").value(m.transverse_share);
    json.key("vertical").value(m.vertical_share);
    json.end_object();
    json.key("dominant").begin_object();
    json.key("line");
    if (m.dominant_line >= 0) {
      json.value(system.lines[static_cast<std::size_t>(m.dominant_line)].id);
    } else {
      json.null();
    }
    json.key("point");
    if (m.dominant_point >= 0) {
      json.value(system.points[static_cast<std::size_t>(m.dominant_point)].id);
    } else {
      json.null();
    }
    json.key("share").value(m.dominant_share);
    json.end_object();
    // Shapes: per line its N+1 nodes, per point; the largest nodal displacement is 1.
    json.key("lines").begin_array();
    for (const auto& nodes : m.line_shapes) {
      json.begin_array();
      for (const Vec3& d : nodes)
        vec3(d);
      json.end_array();
    }
    json.end_array();
    json.key("points").begin_array();
    for (const Vec3& d : m.point_shapes)
      vec3(d);
    json.end_array();
    json.end_object();
  }
  json.end_array();
  json.end_object();
}

std::string json_report(const ModesReport& r) {
  const System& system = r.deck->system;
  JsonWriter json;
  json.begin_object();
  json.key("equilibrium").begin_object();
  json.key("converged").value(r.equilibrium.converged());
  json.key("termination").value(to_string(r.equilibrium.status));
  json.key("iterations").value(r.equilibrium.iterations);
  json.key("residual").value(r.equilibrium.residual);
  json.end_object();
  json.key("linearization").begin_object();
  json.key("unknown_dofs").value(r.linear->unknown_dofs);
  json.key("coupled_dofs").value(r.linear->coupled_dofs);
  json.key("relative_step").value(r.linearization.relative_step);
  json.key("asymmetry").value(r.linear->asymmetry);
  json.end_object();
  json.key("line_ids").begin_array(true);
  for (const Line& l : system.lines)
    json.value(l.id);
  json.end_array();
  json.key("point_ids").begin_array(true);
  for (const Point& p : system.points)
    json.value(p.id);
  json.end_array();
  // Equilibrium node positions per line (the shapes displace these).
  json.key("nodes").begin_array();
  for (const auto& line : *r.nodes) {
    json.begin_array();
    for (const Vec3& p : line) {
      const std::array<double, 3> values = {p.x(), p.y(), p.z()};
      json.array(values);
    }
    json.end_array();
  }
  json.end_array();
  json.key("system");
  json_modes(json, system, r.system_modes);
  json.key("lines").begin_array();
  for (const ModalResult& m : r.line_modes)
    json_modes(json, system, m);
  json.end_array();
  json.key("vessel_stiffness");
  if (r.stiffness) {
    json.begin_array();
    for (int i = 0; i < 6; ++i) {
      const std::array<double, 6> row = {(*r.stiffness)(i, 0), (*r.stiffness)(i, 1),
                                         (*r.stiffness)(i, 2), (*r.stiffness)(i, 3),
                                         (*r.stiffness)(i, 4), (*r.stiffness)(i, 5)};
      json.array(row);
    }
    json.end_array();
  } else {
    json.null();
  }
  json.end_object();
  return json.str() + "\n";
}

// The .vtp files of every mode and a ParaView collection (.pvd) per table, its "time" the mode
// number.
void write_vtk(const std::string& directory, const ModesReport& r,
               const std::vector<std::vector<Vec3>>& nodes) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the directory: {}", directory, ec.message()));
  const System& system = r.deck->system;
  std::vector<int> line_ids;
  for (const Line& l : system.lines)
    line_ids.push_back(l.id);
  const auto write_set = [&](const ModalResult& modes, const std::string& stem) {
    PvdWriter pvd((std::filesystem::path(directory) / (stem + ".pvd")).string());
    for (std::size_t j = 0; j < modes.modes.size(); ++j) {
      // A polyline per line through its equilibrium nodes, PointData "displacement" (the shape,
      // largest nodal displacement 1): ParaView's "Warp By Vector" filter draws the displaced
      // shape.
      const std::string name = fmt::format("{}_{:03d}.vtp", stem, j + 1);
      write_vtp_arrays((std::filesystem::path(directory) / name).string(), nodes,
                       {.vectors = {{"displacement", modes.modes[j].line_shapes}}}, line_ids);
      pvd.add(static_cast<double>(j + 1), name);
    }
    pvd.write();
  };
  write_set(r.system_modes, "modes");
  for (std::size_t l = 0; l < r.line_modes.size(); ++l)
    write_set(r.line_modes[l], fmt::format("line{}_modes", system.lines[l].id));
}

// `moorsim modes --body FILE [--load ...]`: the natural modes of the platform on its quasi-static
// lines (docs/theory.md, Section 4.1).
int run_platform_modes(const ModesArguments& args, const Deck& deck) {
  const RigidBody body = read_rigid_body(args.body);
  const PlatformEquilibrium eq =
      solve_platform(args.deck, deck, body, args.load, pose_from_offset(args.offset));
  const Vector6d offset = pose_vector_degrees(eq.pose);
  if (!eq.summary.converged()) {
    fmt::print(stderr, "{}; no modes without an equilibrium\n",
               platform_no_convergence_text(args.deck, eq.summary));
    return kExitNoConvergence;
  }
  std::vector<PlatformMode> modes;
  try {
    modes = platform_modes(body, eq);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: platform modes: {}", args.body, e.message()));
  }
  if (args.json) {
    JsonWriter json;
    json.begin_object();
    json.key("platform").begin_object();
    json.key("status").begin_object();
    json.key("converged").value(true);
    json.key("iterations").value(eq.summary.iterations);
    json.key("force_residual").value(eq.summary.force_residual);
    json.key("moment_residual").value(eq.summary.moment_residual);
    json.end_object();
    const std::array<double, 6> q = {offset[0], offset[1], offset[2],
                                     offset[3], offset[4], offset[5]};
    json.key("offset").array(q);
    json.key("stiffness").begin_array();
    for (int i = 0; i < 6; ++i) {
      const std::array<double, 6> row = {eq.stiffness(i, 0), eq.stiffness(i, 1),
                                         eq.stiffness(i, 2), eq.stiffness(i, 3),
                                         eq.stiffness(i, 4), eq.stiffness(i, 5)};
      json.array(row);
    }
    json.end_array();
    json.key("modes").begin_array();
    for (std::size_t j = 0; j < modes.size(); ++j) {
      json.begin_object();
      json.key("mode").value(static_cast<int>(j + 1));
      json.key("period").value(modes[j].period);
      json.key("frequency").value(modes[j].frequency);
      const Vector6d& x = modes[j].shape;
      const std::array<double, 6> shape = {x[0], x[1], x[2], x[3], x[4], x[5]};
      json.key("shape").array(shape);
      json.end_object();
    }
    json.end_array();
    json.end_object();
    json.end_object();
    write_stdout(json.str() + "\n");
    return kExitSuccess;
  }
  std::string out = fmt::format("moorsim modes: {} (platform of {} on the quasi-static lines)\n",
                                args.deck, args.body);
  out += fmt::format("platform offset at equilibrium: {}\n", offset_text(offset, kTextDigits));
  out += platform_status_line(eq.summary) + "\n\n";
  out +=
      "Platform modes: mass and added mass against the system stiffness (lines, gravity, "
      "hydrostatics); shapes in m and rad, unit length\n";
  std::vector<std::string> headers = {"mode", "period (s)", "frequency (Hz)"};
  headers.insert(headers.end(), kDofNames.begin(), kDofNames.end());
  Table table(std::move(headers));
  for (std::size_t j = 0; j < modes.size(); ++j) {
    std::vector<std::string> row = {fmt::format("{}", j + 1),
                                    number_text(modes[j].period, kModesDigits),
                                    number_text(modes[j].frequency, kModesDigits)};
    for (int k = 0; k < 6; ++k) {
      // Shape entries below 1e-9 of the largest are round-off: shown as 0.
      const double x = std::abs(modes[j].shape[k]) < 1e-9 ? 0.0 : modes[j].shape[k];
      row.push_back(number_text(x, kModesDigits));
    }
    table.add_row(std::move(row));
  }
  out += table.str();
  write_stdout(out);
  return kExitSuccess;
}

}  // namespace

int run_modes_command(const ModesArguments& args) {
  Deck deck =
      read_deck_for_cli(args.deck, read_options(args.depth, args.gravity, args.water_density));
  if (!args.body.empty()) {
    report_input_warnings(deck.system.warnings, args.strict);
    return run_platform_modes(args, deck);
  }
  if (args.segments) {
    for (Line& l : deck.system.lines)
      l.segments = *args.segments;
  }
  // The dense limit, checked before the equilibrium is solved (linearize checks it again).
  const LinearizationOptions linearization;
  long dofs = 0;
  for (const Line& l : deck.system.lines)
    dofs += 3L * std::max(l.segments - 1, 0);
  dofs += 3L * (deck.system.count(PointKind::Free) + deck.system.count(PointKind::Vessel));
  if (dofs > linearization.max_dofs) {
    throw InputError(
        fmt::format("{}: the linearized model would have {} degrees of freedom, more than the "
                    "dense limit of {}; "
                    "use fewer segments (--segments)",
                    args.deck, dofs, linearization.max_dofs));
  }
  const Pose pose = pose_from_offset(args.offset);
  report_input_warnings(deck.system.warnings, args.strict);

  const DynamicModel model(deck.system, deck.dynamics);
  const LumpedMassEquilibrium equilibrium = solve_equilibrium(args.deck, model, pose);
  const DynamicState& state = equilibrium.state;
  const LumpedMassStaticsSummary& summary = equilibrium.summary;
  if (!summary.converged()) {
    fmt::print(stderr, "{}; no modes without an equilibrium\n",
               no_convergence_text(args.deck, "the static equilibrium", summary.status,
                                   plural(summary.iterations, "iteration", "iterations"),
                                   summary.residual, summary.message));
    return kExitNoConvergence;
  }

  ModesReport report;
  report.deck_path = args.deck;
  report.deck = &deck;
  report.model = &model;
  report.equilibrium = summary;
  report.offset = offset_values(args.offset);
  report.nodes = &state.results().node_positions;
  report.linearization = linearization;
  const LinearizedModel linear = linearize(model, state, report.linearization);
  report.linear = &linear;
  ModalOptions options;
  options.count = args.count;
  report.system_modes = modal_analysis(model, linear, options);
  for (std::size_t l = 0; l < deck.system.lines.size(); ++l) {
    options.line = static_cast<int>(l);
    report.line_modes.push_back(modal_analysis(model, linear, options));
  }
  if (linear.coupled_dofs > 0) {
    try {
      report.stiffness = vessel_stiffness_lumped_mass(model, linear, pose);
    } catch (const SolverError& error) {
      report.stiffness_note = fmt::format("not available ({})", error.what());
    }
  }
  write_stdout(args.json ? json_report(report) : text_report(report));
  if (!args.vtk_directory.empty()) write_vtk(args.vtk_directory, report, *report.nodes);
  return kExitSuccess;
}

}  // namespace moorsim::cli
