#include "report.hpp"

#include <fmt/format.h>

#include <array>
#include <string_view>
#include <utility>
#include <vector>

#include "cli_common.hpp"
#include "json.hpp"

namespace moorsim::cli {
namespace {

std::string status_line(const StaticsSummary& summary) {
  std::string line = fmt::format(
      "solver: {}, {} iteration{}, residual {} N", to_string(summary.status), summary.iterations,
      summary.iterations == 1 ? "" : "s", number_text(summary.residual, kTextDigits));
  const std::string_view message = trimmed(summary.message);
  if (!message.empty()) line += fmt::format(" ({})", message);
  return line;
}

std::string matrix_table(const Matrix6d& m) {
  std::vector<std::string> headers = {""};
  headers.insert(headers.end(), kDofNames.begin(), kDofNames.end());
  Table table(std::move(headers), {true});
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> row = {kDofNames[static_cast<std::size_t>(i)]};
    for (int j = 0; j < 6; ++j)
      row.push_back(number_text(m(i, j), kTextDigits));
    table.add_row(std::move(row));
  }
  return table.str();
}

std::array<double, 6> values6(const Vector6d& v) {
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

void write_matrix(JsonWriter& json, const Matrix6d& m) {
  json.begin_array();
  for (int i = 0; i < 6; ++i) {
    const Vector6d row = m.row(i).transpose();
    json.array(values6(row));
  }
  json.end_array();
}

}  // namespace

std::string statics_text_report(const StaticsReport& report) {
  const System& system = report.deck.system;
  const StaticsState& state = report.state;
  const Environment& env = system.environment;
  std::string out;

  out += fmt::format(
      "moorsim statics: {} ({} deck: {} line{}, {} fixed, {} vessel, {} free point{})\n",
      report.deck_path, report.deck.format, system.lines.size(),
      system.lines.size() == 1 ? "" : "s", system.count(PointKind::Fixed),
      system.count(PointKind::Vessel), system.count(PointKind::Free),
      system.count(PointKind::Free) == 1 ? "" : "s");
  out += fmt::format("environment: depth {} m, gravity {} m/s^2, water density {} kg/m^3\n",
                     number_text(env.depth, kTextDigits), number_text(env.gravity, kTextDigits),
                     number_text(env.water_density, kTextDigits));
  if (report.platform != nullptr) {
    out += fmt::format("platform offset at equilibrium: {}\n",
                       offset_text(report.offset_cli, kTextDigits));
    out += platform_status_line(report.platform->summary) + "\n";
    out += "lines at that offset: ";
  } else {
    out += fmt::format("vessel offset: {}\n", offset_text(report.offset_cli, kTextDigits));
  }
  out += status_line(report.summary);
  out += "\n\n";

  // Lines: H, V, T at each end, the length resting on the seabed and the profile kind.
  out += "Lines: forces the line applies to its ends, N (V < 0: the line pulls the point down)\n";
  std::vector<std::string> line_headers = {"line",       "fairlead H",    "fairlead V",
                                           "fairlead T", "anchor H",      "anchor V",
                                           "anchor T",   "on seabed (m)", "profile"};
  line_headers.insert(line_headers.end(), kStretchHeaders.begin(), kStretchHeaders.end());
  Table lines(std::move(line_headers),
              {false, false, false, false, false, false, false, false, true});
  for (std::size_t i = 0; i < system.lines.size() && i < state.results().lines.size(); ++i) {
    const LineStatics& line = state.results().lines[i];
    std::vector<std::string> row = line_cells(system.lines[i].id, line.force_on_fairlead,
                                              line.force_on_anchor, line.catenary.seabed_length);
    row.push_back(to_string(line.catenary.kind));
    if (i < report.stretch.size()) {
      for (std::string& cell : stretch_cells(report.stretch[i]))
        row.push_back(std::move(cell));
    }
    lines.add_row(std::move(row));
  }
  out += lines.str();

  // Free points: their solved positions.
  if (system.count(PointKind::Free) > 0) {
    out += "\nFree points: equilibrium positions, m (world frame)\n";
    Table points({"point", "x", "y", "z", "on seabed"}, {false, false, false, false, true});
    for (std::size_t i = 0; i < system.points.size() && i < state.point_positions.size(); ++i) {
      if (system.points[i].kind != PointKind::Free) continue;
      const Eigen::Vector3d& p = state.point_positions[i];
      const bool grounded = i < state.point_grounded.size() && state.point_grounded[i];
      points.add_row({fmt::format("{}", system.points[i].id), number_text(p.x(), kTextDigits),
                      number_text(p.y(), kTextDigits), number_text(p.z(), kTextDigits),
                      grounded ? "yes" : "no"});
    }
    out += points.str();
  }

  // Vessel: the load of the lines and, if asked for, the stiffness.
  if (system.count(PointKind::Vessel) > 0) {
    const Eigen::Vector3d& ref = state.pose.translation;
    out += fmt::format(
        "\nVessel load: force (N) and moment (N m) of the lines on the vessel, about its "
        "reference point at ({}, {}, {}) m\n",
        number_text(ref.x(), kTextDigits), number_text(ref.y(), kTextDigits),
        number_text(ref.z(), kTextDigits));
    Table load({"Fx", "Fy", "Fz", "Mx", "My", "Mz"});
    std::vector<std::string> row;
    for (int k = 0; k < 6; ++k)
      row.push_back(number_text(state.results().vessel_load[k], kTextDigits));
    load.add_row(std::move(row));
    out += load.str();
  }
  if (report.platform != nullptr) {
    const PlatformEquilibrium& eq = *report.platform;
    out +=
        "\nLoads on the body: force (N) and moment (N m) about its reference point (body: "
        "gravity and hydrostatics)\n";
    Table loads({"", "Fx", "Fy", "Fz", "Mx", "My", "Mz"}, {true});
    const std::pair<const char*, const Vector6d*> rows[] = {{"lines", &eq.mooring_load},
                                                            {"body", &eq.body_load},
                                                            {"external", &eq.external_load},
                                                            {"net", &eq.net_load}};
    for (const auto& [name, v] : rows) {
      std::vector<std::string> row = {name};
      for (int k = 0; k < 6; ++k)
        row.push_back(number_text((*v)[k], kTextDigits));
      loads.add_row(std::move(row));
    }
    out += loads.str();
    out +=
        "\nSystem stiffness K_ij = -dF_i/dq_j of the lines, gravity and hydrostatics (N/m, N/rad, "
        "N m/m, N m/rad; rotations in rad about world axes through the reference point)\n";
    out += matrix_table(eq.stiffness);
  }
  if (report.stiffness) {
    out +=
        "\nVessel stiffness K_ij = -dF_i/dq_j (N/m, N/rad, N m/m, N m/rad; rotations in rad "
        "about world axes through the reference point)\n";
    out += matrix_table(*report.stiffness);
  } else if (report.stiffness_requested) {
    out += "\nVessel stiffness: not computed (the statics did not converge)\n";
  }
  return out;
}

std::string statics_json_report(const StaticsReport& report) {
  const System& system = report.deck.system;
  const StaticsState& state = report.state;
  const StaticsSummary& summary = report.summary;
  const auto vec3 = [](JsonWriter& json, const Eigen::Vector3d& v) {
    const std::array<double, 3> values = {v.x(), v.y(), v.z()};
    json.array(values);
  };
  const auto end = [&](JsonWriter& json, const Eigen::Vector3d& force) {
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
  json.key("residual").value(summary.residual);
  json.key("message").value(summary.message);
  json.end_object();

  json.key("lines").begin_array();
  for (std::size_t i = 0; i < system.lines.size() && i < state.results().lines.size(); ++i) {
    const LineStatics& line = state.results().lines[i];
    json.begin_object();
    json.key("id").value(system.lines[i].id);
    json.key("fairlead");
    end(json, line.force_on_fairlead);
    json.key("anchor");
    end(json, line.force_on_anchor);
    json.key("seabed_length").value(line.catenary.seabed_length);
    json.key("profile").value(to_string(line.catenary.kind));
    if (i < report.stretch.size()) write_stretch(json, report.stretch[i]);
    json.end_object();
  }
  json.end_array();

  json.key("points").begin_array();
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    json.begin_object();
    json.key("id").value(system.points[i].id);
    json.key("kind").value(kind_name(system.points[i].kind));
    json.key("position");
    vec3(json,
         i < state.point_positions.size() ? state.point_positions[i] : Eigen::Vector3d::Zero());
    json.key("force");
    vec3(json, i < state.results().point_forces.size() ? state.results().point_forces[i]
                                                       : Eigen::Vector3d::Zero());
    json.end_object();
  }
  json.end_array();

  const std::array<double, 6> load = {
      state.results().vessel_load[0], state.results().vessel_load[1],
      state.results().vessel_load[2], state.results().vessel_load[3],
      state.results().vessel_load[4], state.results().vessel_load[5]};
  json.key("vessel_load").array(load);

  if (report.stiffness_requested) {
    json.key("stiffness");
    if (report.stiffness) {
      write_matrix(json, *report.stiffness);
    } else {
      json.null();
    }
  }

  if (report.platform != nullptr) {
    const PlatformEquilibrium& eq = *report.platform;
    json.key("platform").begin_object();
    json.key("status").begin_object();
    json.key("converged").value(eq.summary.converged());
    json.key("termination").value(to_string(eq.summary.status));
    json.key("iterations").value(eq.summary.iterations);
    json.key("force_residual").value(eq.summary.force_residual);
    json.key("moment_residual").value(eq.summary.moment_residual);
    json.key("message").value(eq.summary.message);
    json.end_object();
    json.key("offset").array(values6(report.offset_cli));
    json.key("loads").begin_object();
    json.key("lines").array(values6(eq.mooring_load));
    json.key("body").array(values6(eq.body_load));
    json.key("external").array(values6(eq.external_load));
    json.key("net").array(values6(eq.net_load));
    json.end_object();
    json.key("stiffness");
    write_matrix(json, eq.stiffness);
    json.end_object();
  }

  write_warnings(json, report.warnings);
  json.end_object();
  return json.str() + "\n";
}

}  // namespace moorsim::cli
