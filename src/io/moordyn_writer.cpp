// The MoorDyn deck writer: a System (and the dynamic settings and channels of a run) as a MoorDyn
// v2 deck that parse_moordyn_deck() reads back to the same model. Numbers are written as the
// shortest text that reads back as the same double, so the round trip is exact.
//
// What MoorDyn v2 has no column for is written in moorsim's extensions of the format, which the
// reader documents: a CB column in LINE TYPES (MAP's seabed friction of the catenary statics, only
// when a type has one), the older POINTS layout with FX FY FZ (only when a point carries an
// external force) and the LINE ENDS section (only for clamped ends). What neither has (MAP's
// linear-spring and omit-contact flags, a current profile, a sloped seabed) is refused with an
// InputError naming the item; MAP's output flags are not written (OUTPUTS takes the channels).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>

#include "io/text.hpp"
#include "moorsim/io.hpp"
#include "moorsim/version.hpp"

namespace moorsim {
namespace {

constexpr std::string_view kWhere = "write_moordyn_deck";

// Returns the file name (relative to the deck's folder) to give as the EA of a line type with a
// tension curve, after writing the curve there; throws when the deck has no folder to write it to.
using CurveWriter = std::function<std::string(const LineType&)>;

// A deck token: one word without MoorDyn's comment characters.
void require_token(const std::string& token, const std::string& item) {
  const bool bad = token.empty() || token.find_first_of(" \t\r\n!#%") != std::string::npos;
  if (bad) {
    throw InputError(fmt::format("{}: {}: the name {} is not a single word without !, # or %",
                                 kWhere, item, detail::quoted(token)));
  }
}

const char* attachment(PointKind kind) {
  switch (kind) {
    case PointKind::Fixed:
      return "Fixed";
    case PointKind::Vessel:
      return "Vessel";
    case PointKind::Free:
      return "Free";
  }
  return "";
}

// A table row: the fields separated by two spaces (empty ones left out).
template <class... T>
void row(fmt::memory_buffer& out, const T&... fields) {
  bool first = true;
  const auto put = [&](const auto& field) {
    const std::string text = fmt::format("{}", field);
    if (text.empty()) return;
    fmt::format_to(std::back_inserter(out), "{}{}", first ? "" : "  ", text);
    first = false;
  };
  (put(fields), ...);
  out.push_back('\n');
}

void rule(fmt::memory_buffer& out, std::string_view title) {
  fmt::format_to(std::back_inserter(out), "---------------------- {} ----------------------\n",
                 title);
}

void option(fmt::memory_buffer& out, const auto& value, std::string_view name,
            std::string_view comment) {
  fmt::format_to(std::back_inserter(out), "{}  {}  {}\n", value, name, comment);
}

void refuse_unwritable(const System& system) {
  const Environment& e = system.environment;
  if (!e.current.empty()) {
    throw InputError(
        fmt::format("{}: environment: a current profile has no MoorDyn deck form", kWhere));
  }
  if (!e.seabed_gradient.isZero(0.0)) {
    throw InputError(
        fmt::format("{}: environment: a sloped seabed has no MoorDyn deck form", kWhere));
  }
  if (e.seabed_grid) {
    throw InputError(fmt::format(
        "{}: environment: the gridded seabed (SeafloorFile) is not written yet", kWhere));
  }
  if (e.waves) {
    throw InputError(fmt::format(
        "{}: environment: the waves (the deck's `waves` row) are not written yet", kWhere));
  }
  for (const Line& l : system.lines) {
    for (const auto& [set, flag] :
         {std::pair{l.linear_spring, "linear_spring"}, std::pair{l.omit_contact, "omit_contact"}}) {
      if (set) {
        throw InputError(
            fmt::format("{}: line {}: MAP's {} flag has no MoorDyn deck form", kWhere, l.id, flag));
      }
    }
  }
}

void write_line_types(fmt::memory_buffer& out, const System& system, const CurveWriter& curves) {
  bool friction = false, viv = false;
  const LineType plain;  // MoorDyn's default VIV range, which a deck without the columns gets
  for (const LineType& t : system.line_types) {
    friction = friction || t.seabed_friction != 0.0;
    viv = viv || t.viv() || t.viv_frequency_center != plain.viv_frequency_center ||
          t.viv_frequency_range != plain.viv_frequency_range;
  }
  rule(out, "LINE TYPES");
  const char* cb = friction ? "CB" : "";
  const char* cb_unit = friction ? "(-)" : "";
  // The VIV columns Cl dF cF when any type has a lift coefficient or a range other than the
  // default.
  const auto viv_column = [viv](const char* text) { return viv ? text : ""; };
  row(out, "TypeName", "Diam", "Mass/m", "EA", "BA/-zeta", "EI", "Cd", "Ca", "CdAx", "CaAx",
      viv_column("Cl"), viv_column("dF"), viv_column("cF"), cb);
  row(out, "(name)", "(m)", "(kg/m)", "(N)", "(N-s/-)", "(N-m^2)", "(-)", "(-)", "(-)", "(-)",
      viv_column("(-)"), viv_column("(-)"), viv_column("(-)"), cb_unit);
  for (const LineType& t : system.line_types) {
    const std::string item = fmt::format("line type '{}'", t.name);
    require_token(t.name, item);
    if (!(t.diameter > 0.0)) {
      throw InputError(fmt::format("{}: {}: a MoorDyn deck needs a positive diameter, got {}",
                                   kWhere, item, t.diameter));
    }
    if (t.is_syrope() || !t.damping_curve.empty()) {
      // Their deck forms name files of their own (SYROPE settings and OWC, damping tables), which
      // the writer does not write yet.
      throw InputError(fmt::format("{}: {}: the writer has no deck form for a {} yet", kWhere, item,
                                   t.is_syrope() ? "SYROPE line type" : "damping table"));
    }
    std::string ea = t.tension_curve.empty() ? fmt::format("{}", t.axial_stiffness) : curves(t);
    std::string ba = fmt::format("{}", t.internal_damping);
    if (t.viscoelastic()) {  // MoorDyn's "static|dynamic[|slope]" and "static|dynamic"
      ea = fmt::format("{}|{}", t.axial_stiffness, t.dynamic_axial_stiffness);
      if (t.dynamic_stiffness_slope != 0.0) ea += fmt::format("|{}", t.dynamic_stiffness_slope);
      ba = fmt::format("{}|{}", t.internal_damping, t.dynamic_damping);
    }
    const std::string cb_value = friction ? fmt::format("{}", t.seabed_friction) : "";
    const auto viv_value = [viv](double v) { return viv ? fmt::format("{}", v) : std::string(); };
    row(out, t.name, t.diameter, t.mass_per_length, ea, ba, t.bending_stiffness, t.drag_normal,
        t.added_mass_normal, t.drag_axial, t.added_mass_axial, viv_value(t.lift_coefficient),
        viv_value(t.viv_frequency_range), viv_value(t.viv_frequency_center), cb_value);
  }
}

void write_points(fmt::memory_buffer& out, const System& system) {
  bool forces = false;
  for (const Point& p : system.points)
    forces = forces || !p.external_force.isZero(0.0);
  rule(out, "POINTS");
  if (forces) {
    // The older layout, the one with columns for an external force.
    row(out, "Node", "Type", "X", "Y", "Z", "M", "V", "FX", "FY", "FZ", "CdA", "CA");
    row(out, "(-)", "(-)", "(m)", "(m)", "(m)", "(kg)", "(m^3)", "(N)", "(N)", "(N)", "(m^2)",
        "(-)");
  } else {
    row(out, "ID", "Attachment", "X", "Y", "Z", "Mass", "Volume", "CdA", "Ca");
    row(out, "(#)", "(-)", "(m)", "(m)", "(m)", "(kg)", "(m^3)", "(m^2)", "(-)");
  }
  for (const Point& p : system.points) {
    const Eigen::Vector3d& x = p.position;
    if (forces) {
      const Eigen::Vector3d& f = p.external_force;
      row(out, p.id, attachment(p.kind), x.x(), x.y(), x.z(), p.mass, p.volume, f.x(), f.y(), f.z(),
          p.drag_area, p.added_mass);
    } else {
      row(out, p.id, attachment(p.kind), x.x(), x.y(), x.z(), p.mass, p.volume, p.drag_area,
          p.added_mass);
    }
  }
}

void write_lines(fmt::memory_buffer& out, const System& system) {
  rule(out, "LINES");
  row(out, "ID", "LineType", "AttachA", "AttachB", "UnstrLen", "NumSegs", "LineOutputs");
  row(out, "(#)", "(name)", "(#)", "(#)", "(m)", "(-)", "(-)");
  bool clamped = false;
  for (const Line& l : system.lines) {
    const auto& type = system.line_types[static_cast<std::size_t>(l.type)];
    row(out, l.id, type.name, system.points[static_cast<std::size_t>(l.anchor)].id,
        system.points[static_cast<std::size_t>(l.fairlead)].id, l.unstretched_length, l.segments,
        l.node_outputs.empty() ? "-" : l.node_outputs);
    clamped = clamped || l.end_a.condition == EndCondition::Clamped ||
              l.end_b.condition == EndCondition::Clamped;
  }
  if (!clamped) return;
  rule(out, "LINE ENDS");
  row(out, "Line", "End", "Condition", "DirX", "DirY", "DirZ");
  row(out, "(#)", "(-)", "(-)", "(-)", "(-)", "(-)");
  for (const Line& l : system.lines) {
    for (const auto& [end, name] : {std::pair{&l.end_a, "A"}, std::pair{&l.end_b, "B"}}) {
      if (end->condition != EndCondition::Clamped) continue;
      row(out, l.id, name, "clamped", end->direction.x(), end->direction.y(), end->direction.z());
    }
  }
}

void write_failures(fmt::memory_buffer& out, const System& system) {
  if (system.failures.empty()) return;
  rule(out, "FAILURE");
  row(out, "FailureID", "Node", "Line(s)", "FailTime", "FailTen");
  row(out, "(#)", "(#)", "(#,#)", "(s)", "(N)");
  for (const LineFailure& f : system.failures) {
    std::string lines;
    for (const int l : f.lines)
      lines += fmt::format("{}{}", lines.empty() ? "" : ",",
                           system.lines[static_cast<std::size_t>(l)].id);
    row(out, f.id, system.points[static_cast<std::size_t>(f.point)].id, lines, f.time, f.tension);
  }
}

void write_options(fmt::memory_buffer& out, const System& system, const DynamicsOptions& d) {
  const Environment& e = system.environment;
  rule(out, "OPTIONS");
  option(out, e.depth, "WtrDpth", "water depth (m)");
  option(out, e.gravity, "g", "gravitational acceleration (m/s^2)");
  option(out, e.water_density, "WtrDnsty", "water density (kg/m^3)");
  option(out, e.seabed_stiffness, "kBot", "seabed contact stiffness (Pa/m)");
  option(out, e.seabed_damping, "cBot", "seabed contact damping (Pa-s/m)");
  if (e.friction_transverse == e.friction_axial) {
    if (e.friction_transverse != 0.0) {
      option(out, e.friction_transverse, "FrictionCoefficient", "seabed friction (-)");
    }
  } else {
    option(out, e.friction_transverse, "MU_KT", "transverse seabed friction (-)");
    option(out, e.friction_axial, "MU_KA", "axial seabed friction (-)");
  }
  if (e.friction_static_ratio != 1.0) {
    option(out, e.friction_static_ratio, "StatDynFricScale", "static/kinetic friction (-)");
  }
  if (d.auto_time_step) {
    option(out, 0, "dtM", "mooring time step: automatic");
  } else {
    option(out, d.time_step, "dtM", "mooring time step (s)");
  }
  switch (d.scheme) {
    case TimeScheme::RK2:
      option(out, "RK2", "tScheme", "time integration scheme");
      break;
    case TimeScheme::RK4:
      option(out, "RK4", "tScheme", "time integration scheme");
      break;
    case TimeScheme::GenAlpha:
      option(out, fmt::format("GenAlpha{}", d.rho_infinity), "tScheme",
             "time integration scheme (GenAlpha<rho_infinity>)");
      break;
  }
  // TmaxIC 0 is the deck's way of asking for no relaxation (the catenary start).
  const bool catenary = d.initial_condition == InitialCondition::Catenary;
  if (!catenary && d.ic_max_time == 0.0) {
    throw InputError(
        fmt::format("{}: dynamics: an initial condition other than the catenary "
                    "start needs TmaxIC > 0 in a deck (TmaxIC 0 means none)",
                    kWhere));
  }
  option(out, catenary ? 0.0 : d.ic_max_time, "TmaxIC", "longest dynamic relaxation (s)");
  if (d.initial_condition == InitialCondition::Static) {
    option(out, 0, "ICgenDynamic", "initial condition by the static solver");
  }
  option(out, d.ic_check_interval, "dtIC", "relaxation convergence check interval (s)");
  option(out, d.ic_drag_scale, "CdScaleIC", "drag factor during relaxation (-)");
  option(out, d.ic_threshold, "threshIC", "relaxation convergence threshold (-)");
  option(out, d.output_interval, "dtOut", "output interval (s)");
  option(out, d.bending ? 1 : 0, "Bending", "bending stiffness on (1) or off (0)");
}

std::string deck_text(const System& system, const DynamicsOptions& dynamics,
                      const std::vector<OutputChannel>& outputs, const CurveWriter& curves) {
  system.validate();
  dynamics.validate();
  if (system.has_rigid_objects()) {
    throw InputError(
        "the deck writer does not write bodies and rods yet (BODIES, ROD TYPES, RODS)");
  }
  refuse_unwritable(system);
  fmt::memory_buffer out;
  rule(out, "MoorDyn Input File");
  fmt::format_to(std::back_inserter(out), "Written by moorsim {}\n", kVersion);
  write_line_types(out, system, curves);
  write_points(out, system);
  write_lines(out, system);
  write_failures(out, system);
  write_options(out, system, dynamics);
  if (!outputs.empty()) {
    rule(out, "OUTPUTS");
    for (const OutputChannel& c : outputs) {
      require_token(c.name, fmt::format("output channel {}", detail::quoted(c.name)));
      fmt::format_to(std::back_inserter(out), "{}\n", c.name);
    }
    fmt::format_to(std::back_inserter(out), "END\n");
  }
  rule(out, "need this line");
  return fmt::to_string(out);
}

}  // namespace

void write_moordyn_deck(const System& system, const DynamicsOptions& dynamics, std::ostream& out,
                        const std::vector<OutputChannel>& outputs) {
  const CurveWriter no_folder = [](const LineType& t) -> std::string {
    throw InputError(
        fmt::format("{}: line type '{}': its tension-strain curve goes to a file "
                    "beside the deck; write the deck to a path",
                    kWhere, t.name));
  };
  out << deck_text(system, dynamics, outputs, no_folder);
  if (!out) throw Error(fmt::format("{}: the stream failed", kWhere));
}

void write_moordyn_deck(const System& system, const DynamicsOptions& dynamics,
                        const std::string& path, const std::vector<OutputChannel>& outputs) {
  namespace fs = std::filesystem;
  const fs::path deck(path);
  // A tension curve goes beside the deck as <deck stem>_<type name>_ea.txt, named relative to it.
  const CurveWriter beside = [&](const LineType& t) {
    const std::string name = fmt::format("{}_{}_ea.txt", deck.stem().string(), t.name);
    if (name.find('/') != std::string::npos) {
      throw InputError(fmt::format("{}: line type '{}': the name cannot be part of a file name",
                                   kWhere, t.name));
    }
    fmt::memory_buffer curve;
    fmt::format_to(std::back_inserter(curve),
                   "Tension-strain curve of line type '{}' (moorsim {})\nStrain  Tension\n(-)  "
                   "(N)\n",
                   t.name, kVersion);
    for (const TensionStrainPoint& p : t.tension_curve)
      fmt::format_to(std::back_inserter(curve), "{}  {}\n", p.strain, p.tension);
    detail::write_whole_file((deck.parent_path() / name).string(), fmt::to_string(curve));
    return name;
  };
  detail::write_whole_file(path, deck_text(system, dynamics, outputs, beside));
}

void write_moordyn_deck(const Deck& deck, const std::string& path) {
  write_moordyn_deck(deck.system, deck.dynamics, path, deck.outputs);
}

}  // namespace moorsim
