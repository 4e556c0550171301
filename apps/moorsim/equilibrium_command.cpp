#include "equilibrium_command.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli_common.hpp"
#include "exit_status.hpp"
#include "json.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"

namespace moorsim::cli {
namespace {

using Vec3 = Eigen::Vector3d;

// One node of a line in the report.
struct NodeResult {
  Vec3 position = Vec3::Zero();  // world, m
  double tension = 0.0;          // N (see LineResult)
};

// One line in the report.
struct LineResult {
  int id = 0;
  int segments = 0;
  Vec3 fairlead_force = Vec3::Zero();  // net force on end node N (end B), N
  Vec3 anchor_force = Vec3::Zero();    // net force on end node 0 (end A), N
  LineStretch stretch;                 // stretched length, largest strain, length on the seabed (m)
  // Node 0 (end A) ... N (end B). Tension: at an end node |net force|, at an interior node
  // |mean of the two segments' (tension + damping) vectors| (channel L<n>N<k>T).
  std::vector<NodeResult> nodes;
};

// One point in the report.
struct PointResult {
  int id = 0;
  PointKind kind = PointKind::Fixed;
  Vec3 position = Vec3::Zero();    // world, m
  Vec3 net_force = Vec3::Zero();   // DynamicResults::point_forces: lines + the point's own loads
  Vec3 line_force = Vec3::Zero();  // the attached end nodes' net forces alone
};

// Everything the equilibrium report shows.
struct EquilibriumResult {
  std::string deck_path;
  const Deck* deck = nullptr;
  LumpedMassStaticsSummary summary;
  std::vector<LineResult> lines;
  std::vector<PointResult> points;
  Vector6d offset = Vector6d::Zero();       // --offset: m and deg
  Vector6d vessel_load = Vector6d::Zero();  // force, moment about the vessel reference point
  std::vector<std::string> warnings;        // implausible figures (also on stderr)
};

EquilibriumResult collect(const std::string& deck_path, const Deck& deck, const DynamicModel& model,
                          const DynamicState& state, const LumpedMassStaticsSummary& summary,
                          const Pose& pose) {
  const System& system = model.system();
  const Environment& env = system.environment;
  EquilibriumResult result;
  result.deck_path = deck_path;
  result.deck = &deck;
  result.summary = summary;
  const std::vector<LineStretch> stretch = model.line_stretch(state);
  for (std::size_t l = 0; l < system.lines.size(); ++l) {
    const DynamicModel::LineData& data = model.lines()[l];
    const auto& r = state.results().node_positions[l];
    LineResult line;
    line.id = system.lines[l].id;
    line.segments = data.segments;
    line.anchor_force = state.results().node_forces[l].front();
    line.fairlead_force = state.results().node_forces[l].back();
    line.stretch = stretch[l];
    OutputChannel channel;
    channel.object = ChannelObject::LineNode;
    channel.id = line.id;
    channel.quantity = ChannelQuantity::Tension;
    for (int k = 0; k <= data.segments; ++k) {
      channel.node = k;
      line.nodes.push_back({r[static_cast<std::size_t>(k)], model.channel_value(state, channel)});
    }
    result.lines.push_back(std::move(line));
  }
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    const Point& p = system.points[i];
    PointResult point{.id = p.id,
                      .kind = p.kind,
                      .position = state.results().point_positions[i],
                      .net_force = state.results().point_forces[i],
                      .line_force = state.results().point_forces[i] - p.applied_force(env)};
    if (p.kind == PointKind::Vessel) {
      // Moments about the vessel reference point, where the pose's translation puts it.
      result.vessel_load.head<3>() += point.net_force;
      result.vessel_load.tail<3>() += (point.position - pose.translation).cross(point.net_force);
    }
    result.points.push_back(point);
  }
  return result;
}

std::string status_line(const LumpedMassStaticsSummary& summary) {
  std::string line =
      fmt::format("solver: {}, {} iteration{}, {} continuation step{}, residual {} N",
                  to_string(summary.status), summary.iterations, summary.iterations == 1 ? "" : "s",
                  summary.continuation_steps, summary.continuation_steps == 1 ? "" : "s",
                  number_text(summary.residual, kTextDigits));
  const std::string_view message = trimmed(summary.message);
  if (!message.empty()) line += fmt::format(" ({})", message);
  return line;
}

std::string text_report(const EquilibriumResult& result) {
  const System& system = result.deck->system;
  const Environment& env = system.environment;
  std::string out;
  int segments = 0;
  for (const LineResult& line : result.lines)
    segments += line.segments;
  out += fmt::format(
      "moorsim equilibrium: {} ({} deck: {} line{}, {} segments, {} fixed, {} vessel, {} free "
      "point{})\n",
      result.deck_path, result.deck->format, system.lines.size(),
      system.lines.size() == 1 ? "" : "s", segments, system.count(PointKind::Fixed),
      system.count(PointKind::Vessel), system.count(PointKind::Free),
      system.count(PointKind::Free) == 1 ? "" : "s");
  out += fmt::format("environment: depth {} m, gravity {} m/s^2, water density {} kg/m^3\n",
                     number_text(env.depth, kTextDigits), number_text(env.gravity, kTextDigits),
                     number_text(env.water_density, kTextDigits));
  const Vector6d& q = result.offset;
  out += fmt::format("model: lumped mass, coupled points at the vessel offset: {}\n",
                     offset_text(q, kTextDigits));
  out += status_line(result.summary);
  out += "\n\n";

  out +=
      "Lines: net forces on the end nodes, N (the line's pull plus the node's share of weight and "
      "seabed contact; V < 0: down)\n";
  std::vector<std::string> headers = {"line",       "fairlead H",    "fairlead V",
                                      "fairlead T", "anchor H",      "anchor V",
                                      "anchor T",   "on seabed (m)", "segments"};
  headers.insert(headers.end(), kStretchHeaders.begin(), kStretchHeaders.end());
  Table lines(std::move(headers));
  for (const LineResult& line : result.lines) {
    std::vector<std::string> row =
        line_cells(line.id, line.fairlead_force, line.anchor_force, line.stretch.seabed_length);
    row.push_back(fmt::format("{}", line.segments));
    for (std::string& cell : stretch_cells(line.stretch))
      row.push_back(std::move(cell));
    lines.add_row(std::move(row));
  }
  out += lines.str();

  out +=
      "\nPoints: positions, m (world), and net forces, N (the attached end nodes' net forces plus "
      "the point's own weight, buoyancy and external force)\n";
  Table points({"point", "kind", "x", "y", "z", "Fx", "Fy", "Fz"}, {false, true});
  for (const PointResult& p : result.points) {
    points.add_row(
        {fmt::format("{}", p.id), kind_name(p.kind), number_text(p.position.x(), kTextDigits),
         number_text(p.position.y(), kTextDigits), number_text(p.position.z(), kTextDigits),
         number_text(p.net_force.x(), kTextDigits), number_text(p.net_force.y(), kTextDigits),
         number_text(p.net_force.z(), kTextDigits)});
  }
  out += points.str();

  if (system.count(PointKind::Vessel) > 0) {
    out += fmt::format(
        "\nVessel load: net force (N) on the vessel points and its moment (N m) "
        "about the vessel reference point at ({}, {}, {}) m\n",
        number_text(q[0], kTextDigits), number_text(q[1], kTextDigits),
        number_text(q[2], kTextDigits));
    Table load({"Fx", "Fy", "Fz", "Mx", "My", "Mz"});
    std::vector<std::string> row;
    for (int k = 0; k < 6; ++k)
      row.push_back(number_text(result.vessel_load[k], kTextDigits));
    load.add_row(std::move(row));
    out += load.str();
  }

  for (const LineResult& line : result.lines) {
    out += fmt::format(
        "\nLine {} nodes (0 = anchor end A ... {} = fairlead end B): positions, m, and tensions, "
        "N\n",
        line.id, line.segments);
    Table nodes({"node", "x", "y", "z", "tension"});
    for (std::size_t k = 0; k < line.nodes.size(); ++k) {
      const NodeResult& node = line.nodes[k];
      nodes.add_row({fmt::format("{}", k), number_text(node.position.x(), kTextDigits),
                     number_text(node.position.y(), kTextDigits),
                     number_text(node.position.z(), kTextDigits),
                     number_text(node.tension, kTextDigits)});
    }
    out += nodes.str();
  }
  return out;
}

std::string json_report(const EquilibriumResult& result) {
  const LumpedMassStaticsSummary& summary = result.summary;
  const auto vec3 = [](JsonWriter& json, const Vec3& v) {
    const std::array<double, 3> values = {v.x(), v.y(), v.z()};
    json.array(values);
  };
  const auto end = [&](JsonWriter& json, const Vec3& force) {
    const EndForce f = end_force(force);
    json.begin_object();
    json.key("H").value(f.horizontal);
    json.key("V").value(f.vertical);
    json.key("T").value(f.total);
    json.key("force");
    vec3(json, force);
    json.end_object();
  };

  JsonWriter json;
  json.begin_object();

  json.key("status").begin_object();
  json.key("converged").value(summary.converged());
  json.key("termination").value(to_string(summary.status));
  json.key("iterations").value(summary.iterations);
  json.key("continuation_steps").value(summary.continuation_steps);
  json.key("residual").value(summary.residual);
  json.key("message").value(summary.message);
  json.end_object();

  json.key("lines").begin_array();
  for (const LineResult& line : result.lines) {
    json.begin_object();
    json.key("id").value(line.id);
    json.key("fairlead");
    end(json, line.fairlead_force);
    json.key("anchor");
    end(json, line.anchor_force);
    json.key("seabed_length").value(line.stretch.seabed_length);
    json.key("profile").value("lumped_mass");
    json.key("segments").value(line.segments);
    write_stretch(json, line.stretch);
    json.end_object();
  }
  json.end_array();

  json.key("points").begin_array();
  for (const PointResult& p : result.points) {
    json.begin_object();
    json.key("id").value(p.id);
    json.key("kind").value(kind_name(p.kind));
    json.key("position");
    vec3(json, p.position);
    json.key("force");
    vec3(json, p.net_force);
    json.key("line_force");
    vec3(json, p.line_force);
    json.end_object();
  }
  json.end_array();

  const std::array<double, 6> load = {result.vessel_load[0], result.vessel_load[1],
                                      result.vessel_load[2], result.vessel_load[3],
                                      result.vessel_load[4], result.vessel_load[5]};
  json.key("vessel_load").array(load);

  json.key("nodes").begin_array();
  for (const LineResult& line : result.lines) {
    json.begin_array();
    for (const NodeResult& node : line.nodes) {
      json.begin_object();
      json.key("position");
      vec3(json, node.position);
      json.key("tension").value(node.tension);
      json.end_object();
    }
    json.end_array();
  }
  json.end_array();

  write_warnings(json, result.warnings);
  json.end_object();
  return json.str() + "\n";
}

}  // namespace

int run_equilibrium_command(const EquilibriumArguments& args) {
  const Deck deck =
      read_deck_for_cli(args.deck, read_options(args.depth, args.gravity, args.water_density));
  const Pose pose = pose_from_offset(args.offset);
  report_input_warnings(deck.system.warnings, args.strict);

  // The lumped-mass model, every line on its catenary between the points (the vessel's at the
  // offset), then Newton on the nodal force residual (DynamicModel::solve_static).
  const DynamicModel model(deck.system, deck.dynamics);
  const LumpedMassEquilibrium equilibrium = solve_equilibrium(args.deck, model, pose);
  const LumpedMassStaticsSummary& summary = equilibrium.summary;

  EquilibriumResult result = collect(args.deck, deck, model, equilibrium.state, summary, pose);
  result.offset = offset_values(args.offset);
  if (summary.converged()) {
    // Figures of a solve that did not converge say nothing about the deck.
    std::vector<LineStretch> stretch;
    for (const LineResult& line : result.lines)
      stretch.push_back(line.stretch);
    result.warnings = plausibility_warnings(deck.system, stretch, "equilibrium");
    print_warnings(result.warnings);
  }
  write_stdout(args.json ? json_report(result) : text_report(result));

  if (!summary.converged()) {
    const std::string work =
        plural(summary.iterations, "iteration", "iterations") + " and " +
        plural(summary.continuation_steps, "continuation step", "continuation steps");
    fmt::print(stderr, "{}\n",
               no_convergence_text(args.deck, "equilibrium", summary.status, work, summary.residual,
                                   summary.message));
    return kExitNoConvergence;
  }
  return kExitSuccess;
}

}  // namespace moorsim::cli
