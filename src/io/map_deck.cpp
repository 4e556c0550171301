// The MAP (MAP++) input-deck reader.
//
// A MAP deck has four sections, each introduced by a rule line such as
// "----- LINE DICTIONARY -----", followed by a column-name row, a unit row and data rows up to the
// next section or the end of the file:
//   LINE DICTIONARY   LineType Diam MassDenInAir EA CB CIntDamp Ca Cdn Cdt
//   NODE PROPERTIES   ID Attachment X Y Z M B FX FY FZ
//   LINE PROPERTIES   ID LineType UnstrLen NodeAnch NodeFair [Flags...]
//   SOLVER OPTIONS    keyword [arguments...]
// MAP++ documents the format in its "Input File" page; where this reader is stricter than MAP++
// (whole-token numbers, no NaN, exact column counts, unknown flags and options refused) it says so
// in the message. MAP++ decks carry no water depth, gravity or density: ReadOptions supplies them.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/text.hpp"
#include "moorsim/io.hpp"

namespace moorsim {
namespace {

using detail::iequals;
using detail::located;
using detail::require_integer;
using detail::require_number;
using detail::split_fields;
using detail::to_lower;
using detail::trim;

enum Section {
  kLineDictionary = 0,
  kNodeProperties,
  kLineProperties,
  kSolverOptions,
  kSectionCount
};
constexpr std::array<std::string_view, kSectionCount> kSectionNames = {
    "LINE DICTIONARY", "NODE PROPERTIES", "LINE PROPERTIES", "SOLVER OPTIONS"};

// MAP's placeholder for "unused" in the hydrodynamic columns of the line dictionary (its
// documentation's sample).
constexpr double kMapUnused = -999.9;

// One data row: where it is and its fields (views into the deck text).
struct Row {
  SourceLocation where;
  std::vector<std::string_view> fields;
};

struct SectionRows {
  bool present = false;
  SourceLocation where;  // the section line
  std::vector<Row> rows;
};

// A node as read, before the depth is known and `repeat` is applied.
struct Node {
  Point point;
  bool on_seabed = false;  // Z was 'depth'
  // false: a CONNECT coordinate given as '#' (no initial guess)
  std::array<bool, 3> known{true, true, true};
};

// The options of SOLVER OPTIONS that matter here.
template <typename T>
struct Setting {
  T value;
  SourceLocation where;  // the option row
};

struct SolverSettings {
  std::optional<Setting<double>> inner_tolerance;  // smallest of inner_ftol, inner_gtol, inner_xtol
  std::optional<Setting<int>> inner_max_iterations;
  std::optional<Setting<double>> outer_tolerance;
  std::optional<Setting<int>> outer_max_iterations;
  std::vector<std::pair<double, SourceLocation>> repeat_angles;  // degrees, in deck order
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
};

// Whitespace runs collapsed to one space, so "LINE   DICTIONARY" matches too.
std::string collapse_spaces(std::string_view s) {
  std::string out;
  for (const auto f : split_fields(s)) {
    if (!out.empty()) out += ' ';
    out += f;
  }
  return out;
}

constexpr int kNoSection = -1;       // a data, header or separator line
constexpr int kUnknownSection = -2;  // a rule line naming no MAP section

// The section a line introduces. A section line starts with "--" (a data row never does) or is just
// the section name; `name` receives the words of a rule line naming an unknown section.
int section_of(std::string_view line, std::string& name) {
  const std::string_view t = trim(line);
  const bool rule = t.size() >= 2 && t[0] == '-' && t[1] == '-';
  const std::string words = collapse_spaces(t);
  for (int s = 0; s < kSectionCount; ++s) {
    if (rule ? detail::icontains(words, kSectionNames[s]) : iequals(words, kSectionNames[s])) {
      return s;
    }
  }
  if (!rule) return kNoSection;
  // A rule line without letters is a separator; one with letters names a section.
  name.clear();
  for (const char c : words) {
    if (c != '-' && c != '=') name += c;
  }
  name = std::string(trim(name));
  const bool letters = std::any_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
  });
  return letters ? kUnknownSection : kNoSection;
}

// Splits the deck into its four sections, checking the header rows.
std::array<SectionRows, kSectionCount> split_sections(std::string_view text,
                                                      const std::string& name,
                                                      std::vector<std::string>& warnings) {
  const std::vector<detail::TextLine> lines = detail::split_lines(text, name);
  const bool empty = std::all_of(lines.begin(), lines.end(),
                                 [](const detail::TextLine& l) { return trim(l.text).empty(); });
  if (empty) throw InputError(SourceLocation{name, 1}, "the deck is empty");

  std::array<SectionRows, kSectionCount> sections;
  int current = -1;
  int header_rows_left = 0;
  bool preamble_warned = false;
  for (const auto& line : lines) {
    const std::string_view t = trim(line.text);
    if (t.empty()) continue;
    const SourceLocation where{name, line.number};
    std::string unknown;
    const int s = section_of(t, unknown);
    if (s == kUnknownSection && current >= 0) {
      throw InputError(where,
                       fmt::format("unknown section {} (a MAP deck has LINE DICTIONARY, NODE "
                                   "PROPERTIES, LINE PROPERTIES and SOLVER OPTIONS)",
                                   detail::quoted(unknown)));
    }
    if (s >= 0) {
      if (current >= 0 && header_rows_left > 0) {
        throw InputError(where,
                         fmt::format("section {} ends before its {} row", kSectionNames[current],
                                     header_rows_left == 2 ? "column-name" : "unit"));
      }
      if (sections[s].present) {
        throw InputError(where, fmt::format("section {} given twice (first at {})",
                                            kSectionNames[s], sections[s].where.str()));
      }
      sections[s].present = true;
      sections[s].where = where;
      current = s;
      header_rows_left = 2;
      continue;
    }
    if (current < 0) {
      if (!preamble_warned)
        warnings.push_back(located(where, "text before the first section is ignored"));
      preamble_warned = true;
      continue;
    }
    std::vector<std::string_view> fields = split_fields(t);
    if (header_rows_left > 0) {
      // Header rows hold names and units, never numbers: a number means the header rows are
      // missing.
      const bool numeric = std::any_of(fields.begin(), fields.end(), [](std::string_view f) {
        return detail::to_number(f).has_value();
      });
      if (numeric) {
        throw InputError(
            where,
            fmt::format("expected the {} row of section {}, found data (each section "
                        "starts with a column-name row and a unit row)",
                        header_rows_left == 2 ? "column-name" : "unit", kSectionNames[current]));
      }
      --header_rows_left;
      continue;
    }
    sections[current].rows.push_back(Row{where, std::move(fields)});
  }
  const SourceLocation end{name, lines.back().number};
  if (current >= 0 && header_rows_left > 0) {
    throw InputError(
        end, fmt::format("the file ends inside the header of section {} (expected its {} row)",
                         kSectionNames[current], header_rows_left == 2 ? "column-name" : "unit"));
  }
  for (int s = 0; s < kSectionCount; ++s) {
    if (!sections[s].present) {
      throw InputError(
          end, fmt::format("missing section {} (a MAP deck has LINE DICTIONARY, NODE PROPERTIES, "
                           "LINE PROPERTIES and SOLVER OPTIONS)",
                           kSectionNames[s]));
    }
  }
  for (int s : {kLineDictionary, kNodeProperties, kLineProperties}) {
    if (sections[s].rows.empty()) {
      throw InputError(sections[s].where,
                       fmt::format("section {} has no data rows", kSectionNames[s]));
    }
  }
  return sections;
}

// --- LINE DICTIONARY ---

std::vector<LineType> read_line_dictionary(const SectionRows& section,
                                           std::vector<std::string>& warnings) {
  static constexpr std::array<std::string_view, 9> columns = {
      "LineType", "Diam", "MassDenInAir", "EA", "CB", "CIntDamp", "Ca", "Cdn", "Cdt"};
  std::vector<LineType> types;
  for (const Row& row : section.rows) {
    const auto& f = row.fields;
    if (f.size() != columns.size()) {
      throw InputError(
          row.where, fmt::format("expected 9 columns (LineType Diam MassDenInAir EA CB CIntDamp Ca "
                                 "Cdn Cdt), found {}",
                                 f.size()));
    }
    LineType t;
    t.name = std::string(f[0]);
    t.source = row.where;
    for (const LineType& other : types) {
      if (other.name == t.name) {
        throw InputError(row.where, fmt::format("line type '{}' defined twice (first at {})",
                                                t.name, other.source.str()));
      }
    }
    std::array<double, 9> v{};
    for (std::size_t k = 1; k < columns.size(); ++k)
      v[k] = require_number(f[k], row.where, columns[k]);
    // CIntDamp, Ca, Cdn, Cdt are unused by MAP++; its documentation fills them with -999.9. Read
    // that as 0.
    bool placeholder = false;
    for (std::size_t k = 5; k < columns.size(); ++k) {
      if (v[k] == kMapUnused) {
        v[k] = 0.0;
        placeholder = true;
      }
    }
    if (placeholder) {
      warnings.push_back(
          located(row.where, fmt::format("line type '{}': -999.9 (MAP's 'unused') in CIntDamp, "
                                         "Ca, Cdn or Cdt is read as 0",
                                         t.name)));
    }
    t.diameter = v[1];
    t.mass_per_length = v[2];
    t.axial_stiffness = v[3];
    t.seabed_friction = v[4];
    t.internal_damping = v[5];
    t.added_mass_normal = v[6];
    t.drag_normal = v[7];
    t.drag_axial = v[8];
    // Diam 0 is MAP++'s line given by its weight in water: MassDenInAir * g with no buoyancy (and,
    // in the dynamic model, no drag or added mass).
    if (!(t.diameter >= 0.0)) {
      throw InputError(row.where, fmt::format("line type '{}': Diam must be non-negative, got {}",
                                              t.name, t.diameter));
    }
    types.push_back(std::move(t));
  }
  return types;
}

// --- NODE PROPERTIES ---

const char* kind_name(PointKind kind) {
  switch (kind) {
    case PointKind::Fixed:
      return "FIX";
    case PointKind::Vessel:
      return "VESSEL";
    case PointKind::Free:
      return "CONNECT";
  }
  return "?";
}

// A coordinate: a number, or for a CONNECT node "#number" (initial guess) or "#" (no guess: returns
// nullopt).
std::optional<double> read_coordinate(std::string_view token, PointKind kind, int id,
                                      const SourceLocation& where, std::string_view column) {
  if (!token.empty() && token.front() == '#') {
    if (kind != PointKind::Free) {
      throw InputError(
          where, fmt::format("node {}: column {}: a {} node's position is given, not solved for; "
                             "'#' only marks a CONNECT node's initial guess, got {}",
                             id, column, kind_name(kind), detail::quoted(token)));
    }
    token.remove_prefix(1);
    if (token.empty()) return std::nullopt;
  }
  return require_number(token, where, column);
}

// M and B: plain numbers (MAP's '#', an iterated mass or volume, is not supported).
double read_node_property(std::string_view token, int id, const SourceLocation& where,
                          std::string_view column) {
  if (!token.empty() && token.front() == '#') {
    throw InputError(
        where,
        fmt::format("node {}: column {}: solving for a point {} ('#') is not supported, got {}", id,
                    column, column == "M" ? "mass" : "volume", detail::quoted(token)));
  }
  return require_number(token, where, column);
}

std::vector<Node> read_nodes(const SectionRows& section, std::vector<std::string>& warnings) {
  static constexpr std::array<std::string_view, 10> columns = {
      "ID", "Attachment", "X", "Y", "Z", "M", "B", "FX", "FY", "FZ"};
  std::vector<Node> nodes;
  for (const Row& row : section.rows) {
    const auto& f = row.fields;
    if (f.size() != columns.size()) {
      throw InputError(
          row.where, fmt::format("expected 10 columns (ID Attachment X Y Z M B FX FY FZ), found {}",
                                 f.size()));
    }
    Node node;
    Point& p = node.point;
    p.source = row.where;
    p.id = require_integer(f[0], row.where, "ID");
    if (p.id <= 0) {
      throw InputError(row.where,
                       fmt::format("column ID: node numbers must be positive, got {}", p.id));
    }
    for (const Node& other : nodes) {
      if (other.point.id == p.id) {
        throw InputError(row.where, fmt::format("node {} defined twice (first at {})", p.id,
                                                other.point.source.str()));
      }
    }
    if (iequals(f[1], "FIX")) {
      p.kind = PointKind::Fixed;
    } else if (iequals(f[1], "VESSEL")) {
      p.kind = PointKind::Vessel;
    } else if (iequals(f[1], "CONNECT")) {
      p.kind = PointKind::Free;
    } else {
      throw InputError(
          row.where, fmt::format("node {}: unknown attachment {} (expected FIX, VESSEL or CONNECT)",
                                 p.id, detail::quoted(f[1])));
    }
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = f[2 + k];
      if (k == 2 && iequals(token, "depth")) {
        // MAP++ allows 'depth' on FIX (anchor) nodes only.
        if (p.kind != PointKind::Fixed) {
          throw InputError(row.where,
                           fmt::format("node {}: column Z: 'depth' is only allowed for FIX nodes, "
                                       "this one is {}",
                                       p.id, kind_name(p.kind)));
        }
        node.on_seabed = true;
        continue;
      }
      const auto value = read_coordinate(token, p.kind, p.id, row.where, columns[2 + k]);
      node.known[k] = value.has_value();
      p.position[k] = value.value_or(0.0);
    }
    p.mass = read_node_property(f[5], p.id, row.where, "M");
    p.volume = read_node_property(f[6], p.id, row.where, "B");
    bool ignored_force = false;
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = f[7 + k];
      if (p.kind == PointKind::Free) {
        // A CONNECT node's FX FY FZ is the external force applied to it.
        if (!token.empty() && token.front() == '#') {
          throw InputError(
              row.where, fmt::format("node {}: column {}: the applied force on a CONNECT node must "
                                     "be a number, got {}",
                                     p.id, columns[7 + k], detail::quoted(token)));
        }
        p.external_force[k] = require_number(token, row.where, columns[7 + k]);
      } else if (token.empty() || token.front() != '#') {
        // On FIX and VESSEL nodes the force is solved for ('#'); a number there has no effect.
        require_number(token, row.where, columns[7 + k]);
        ignored_force = true;
      }
    }
    if (ignored_force) {
      warnings.push_back(
          located(row.where, fmt::format("node {}: FX FY FZ of a {} node are solved for, the given "
                                         "values have no effect (write '#')",
                                         p.id, kind_name(p.kind))));
    }
    nodes.push_back(std::move(node));
  }
  return nodes;
}

// --- LINE PROPERTIES ---

// MAP++'s line flags. Output flags ask for a reported quantity; the others change the line model.
constexpr std::string_view kLineFlags[] = {
    "gx_pos",   "gy_pos",        "gz_pos",       "gx_a_pos",    "gy_a_pos",     "gz_a_pos",
    "gx_force", "gy_force",      "gz_force",     "h_fair",      "h_anch",       "v_fair",
    "v_anch",   "tension_fair",  "tension_anch", "x_excursion", "z_excursion",  "azimuth",
    "altitude", "altitude_anch", "line_tension", "lay_length",  "omit_contact", "linear_spring",
    "seg_size", "damage_time",   "diagnostic"};

std::string known_flags() {
  std::string out;
  for (const std::string_view flag : kLineFlags) {
    if (!out.empty()) out += ", ";
    out += flag;
  }
  return out;
}

std::vector<Line> read_lines(const SectionRows& section, const std::vector<LineType>& types,
                             const std::vector<Node>& nodes, std::vector<std::string>& warnings) {
  std::vector<Line> lines;
  auto node_index = [&](std::string_view token, int line_id, const SourceLocation& where,
                        const char* column) {
    const int id = require_integer(token, where, column);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].point.id == id) return static_cast<int>(i);
    }
    throw InputError(where, fmt::format("line {}: unknown node {} ({})", line_id, id, column));
  };
  for (const Row& row : section.rows) {
    const auto& f = row.fields;
    if (f.size() < 5) {
      throw InputError(
          row.where,
          fmt::format("expected at least 5 columns (ID LineType UnstrLen NodeAnch NodeFair "
                      "[Flags...]), found {}",
                      f.size()));
    }
    Line line;
    line.source = row.where;
    line.id = require_integer(f[0], row.where, "ID");
    if (line.id <= 0) {
      throw InputError(row.where,
                       fmt::format("column ID: line numbers must be positive, got {}", line.id));
    }
    for (const Line& other : lines) {
      if (other.id == line.id) {
        throw InputError(row.where, fmt::format("line {} defined twice (first at {})", line.id,
                                                other.source.str()));
      }
    }
    const auto type =
        std::find_if(types.begin(), types.end(), [&](const LineType& t) { return t.name == f[1]; });
    if (type == types.end()) {
      std::string names;
      for (const auto& t : types)
        names += (names.empty() ? "" : ", ") + detail::quoted(t.name);
      throw InputError(row.where,
                       fmt::format("line {}: unknown line type {} (the LINE DICTIONARY defines {})",
                                   line.id, detail::quoted(f[1]), names));
    }
    line.type = static_cast<int>(type - types.begin());
    if (!f[2].empty() && f[2].front() == '#') {
      throw InputError(
          row.where,
          fmt::format("line {}: column UnstrLen: solving for the unstretched length ('#') "
                      "is not supported, got {}",
                      line.id, detail::quoted(f[2])));
    }
    line.unstretched_length = require_number(f[2], row.where, "UnstrLen");
    line.anchor = node_index(f[3], line.id, row.where, "NodeAnch");
    line.fairlead = node_index(f[4], line.id, row.where, "NodeFair");
    if (line.anchor == line.fairlead) {
      throw InputError(row.where,
                       fmt::format("line {}: both ends are node {} (NodeAnch = NodeFair)", line.id,
                                   nodes[line.anchor].point.id));
    }
    for (std::size_t k = 5; k < f.size(); ++k) {
      const std::string flag = to_lower(f[k]);
      if (std::find(std::begin(kLineFlags), std::end(kLineFlags), flag) == std::end(kLineFlags)) {
        throw InputError(row.where, fmt::format("line {}: unknown flag {} (known flags: {})",
                                                line.id, detail::quoted(f[k]), known_flags()));
      }
      if (flag == "omit_contact") line.omit_contact = true;
      if (flag == "linear_spring") line.linear_spring = true;
      if (flag == "seg_size") {
        // MAP++'s number of segments of the line (its profile output); here the lumped-mass
        // discretisation.
        if (k + 1 >= f.size()) {
          throw InputError(
              row.where, fmt::format("line {}: flag seg_size needs a number of segments", line.id));
        }
        line.segments = require_integer(f[++k], row.where, "Flags (seg_size)");
        if (line.segments < 1) {
          throw InputError(row.where, fmt::format("line {}: seg_size must be at least 1, got {}",
                                                  line.id, line.segments));
        }
      } else if (flag == "damage_time") {
        if (k + 1 >= f.size()) {
          throw InputError(row.where,
                           fmt::format("line {}: flag damage_time needs a time in s", line.id));
        }
        require_number(f[++k], row.where, "Flags (damage_time)");
        warnings.push_back(
            located(row.where,
                    fmt::format("line {}: flag 'damage_time' has no effect in moorsim", line.id)));
      } else if (flag == "diagnostic") {
        // MAP++ reads an optional diagnostic level after the flag.
        if (k + 1 < f.size() && detail::to_integer(f[k + 1])) ++k;
        warnings.push_back(located(
            row.where, fmt::format("line {}: flag '{}' has no effect in moorsim", line.id, flag)));
      }
      if (std::find(line.output_flags.begin(), line.output_flags.end(), flag) ==
          line.output_flags.end()) {
        line.output_flags.push_back(flag);
      }
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

// --- SOLVER OPTIONS ---

// How many arguments an option takes: `min` to `max` (max < 0: any number >= min), all numbers.
struct OptionSpec {
  std::string_view name;
  int min_args;
  int max_args;
  bool effective;  // false: accepted for MAP++ compatibility, no effect here (warned)
};

constexpr OptionSpec kOptions[] = {
    {"inner_ftol", 1, 1, true},     {"inner_gtol", 1, 1, true},
    {"inner_xtol", 1, 1, true},     {"inner_max_its", 1, 1, true},
    {"outer_tol", 1, 1, true},      {"outer_ftol", 1, 1, true},
    {"outer_max_its", 1, 1, true},  {"repeat", 1, -1, true},
    {"ref_position", 3, 3, true},   {"help", 0, 0, false},
    {"outer_epsilon", 1, 1, false}, {"integration_dt", 1, 1, false},
    {"kb_default", 1, 1, false},    {"cb_default", 1, 1, false},
    {"outer_bd", 0, 0, false},      {"outer_cd", 0, 0, false},
    {"outer_fd", 0, 0, false},      {"wave_kinematics", 0, 0, false},
    {"lm_model", 0, 0, false},      {"powell", 0, 0, false},
    {"pg_cooked", 0, 2, false},     {"krylov_accelerator", 0, 1, false},
};

std::string known_options() {
  std::string out;
  for (const auto& o : kOptions) {
    if (!out.empty()) out += ", ";
    out += o.name;
  }
  return out;
}

std::string count_text(const OptionSpec& spec) {
  if (spec.max_args < 0)
    return fmt::format("at least {} number{}", spec.min_args, spec.min_args == 1 ? "" : "s");
  if (spec.min_args == spec.max_args) {
    if (spec.min_args == 0) return "no arguments";
    return fmt::format("{} number{}", spec.min_args, spec.min_args == 1 ? "" : "s");
  }
  return fmt::format("{} to {} numbers", spec.min_args, spec.max_args);
}

SolverSettings read_solver_options(const SectionRows& section, std::vector<std::string>& warnings) {
  SolverSettings settings;
  for (const Row& row : section.rows) {
    const auto& f = row.fields;
    const std::string keyword = to_lower(f[0]);
    const auto spec = std::find_if(std::begin(kOptions), std::end(kOptions),
                                   [&](const OptionSpec& o) { return o.name == keyword; });
    if (spec == std::end(kOptions)) {
      std::vector<std::string> names;
      for (const OptionSpec& o : kOptions)
        names.emplace_back(o.name);
      throw InputError(row.where,
                       fmt::format("unknown option {}{} (known options: {})", detail::quoted(f[0]),
                                   detail::did_you_mean(f[0], names), known_options()));
    }
    const int nargs = static_cast<int>(f.size()) - 1;
    if (nargs < spec->min_args || (spec->max_args >= 0 && nargs > spec->max_args)) {
      throw InputError(row.where, fmt::format("option '{}' takes {}, got {} argument{}", keyword,
                                              count_text(*spec), nargs, nargs == 1 ? "" : "s"));
    }
    std::vector<double> args;
    for (int k = 1; k <= nargs; ++k) {
      double v = 0.0;
      const auto status = detail::parse_number(f[k], v);
      if (status != detail::NumberStatus::Ok) {
        throw InputError(
            row.where, fmt::format("option '{}': argument {}: expected a {}number, got {}", keyword,
                                   k, status == detail::NumberStatus::NotFinite ? "finite " : "",
                                   detail::quoted(f[k])));
      }
      args.push_back(v);
    }
    if (!spec->effective) {
      warnings.push_back(
          located(row.where, fmt::format("option '{}' has no effect in moorsim", keyword)));
      continue;
    }
    auto positive = [&](double v) {
      if (!(v > 0.0)) {
        throw InputError(row.where,
                         fmt::format("option '{}' must be positive, got {}", keyword, v));
      }
      return v;
    };
    auto count = [&](double v) {
      if (!(v >= 1.0) || v != std::floor(v) || v > 1e9) {
        throw InputError(row.where,
                         fmt::format("option '{}' must be a positive integer, got {}", keyword, v));
      }
      return static_cast<int>(v);
    };
    if (keyword == "inner_ftol" || keyword == "inner_gtol" || keyword == "inner_xtol") {
      // MAP++'s three MINPACK tolerances of the line solve become moorsim's one relative span
      // tolerance: the strictest wins.
      const double tol = positive(args[0]);
      if (!settings.inner_tolerance || tol < settings.inner_tolerance->value) {
        settings.inner_tolerance = Setting<double>{tol, row.where};
      }
    } else if (keyword == "inner_max_its") {
      settings.inner_max_iterations = Setting<int>{count(args[0]), row.where};
    } else if (keyword == "outer_tol" || keyword == "outer_ftol") {
      settings.outer_tolerance = Setting<double>{positive(args[0]), row.where};
    } else if (keyword == "outer_max_its") {
      settings.outer_max_iterations = Setting<int>{count(args[0]), row.where};
    } else if (keyword == "repeat") {
      for (const double a : args) {
        if (std::remainder(a, 360.0) == 0.0) {
          throw InputError(
              row.where,
              fmt::format("option 'repeat': angle {} would copy the lines onto themselves", a));
        }
        settings.repeat_angles.emplace_back(a, row.where);
      }
    } else if (keyword == "ref_position") {
      settings.reference_position = Eigen::Vector3d(args[0], args[1], args[2]);
      if (!settings.reference_position.isZero(0.0)) {
        warnings.push_back(located(row.where,
                                   "option 'ref_position' only sets the point MAP++ takes vessel "
                                   "moments about; moorsim takes them about the vessel reference "
                                   "point and does not shift the vessel nodes"));
      }
    }
  }
  return settings;
}

// --- assembly ---

// The water depth: the caller's, else the deepest FIX node's (warned), else an error.
double resolve_depth(const std::vector<Node>& nodes, const SectionRows& node_section,
                     const ReadOptions& options, std::vector<std::string>& warnings) {
  if (options.depth) {
    if (!std::isfinite(*options.depth) || !(*options.depth > 0.0)) {
      throw InputError(
          SourceLocation{node_section.where.file, 0},
          fmt::format("the water depth must be positive and finite, got {}", *options.depth));
    }
    return *options.depth;
  }
  for (const Node& n : nodes) {
    if (n.on_seabed) {
      throw InputError(n.point.source,
                       fmt::format("node {} uses 'depth' but no water depth was given (pass "
                                   "--depth)",
                                   n.point.id));
    }
  }
  const Node* deepest = nullptr;
  for (const Node& n : nodes) {
    if (n.point.kind == PointKind::Fixed &&
        (!deepest || n.point.position.z() < deepest->point.position.z())) {
      deepest = &n;
    }
  }
  if (!deepest || !(deepest->point.position.z() < 0.0)) {
    throw InputError(node_section.where,
                     "no water depth was given and no FIX node below the surface to infer it "
                     "from (pass --depth)");
  }
  const double depth = -deepest->point.position.z();
  warnings.push_back(
      located(deepest->point.source,
              fmt::format("no water depth was given: taking {} m, the depth of FIX node {} (pass "
                          "--depth to set it)",
                          depth, deepest->point.id)));
  return depth;
}

// A CONNECT coordinate given as '#' starts at the mean of the attached line ends' coordinates (0
// when none knows).
void fill_missing_guesses(std::vector<Node>& nodes, const std::vector<Line>& lines,
                          std::vector<std::string>& warnings) {
  static constexpr std::array<const char*, 3> axis = {"X", "Y", "Z"};
  std::vector<std::array<bool, 3>> known_before(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    known_before[i] = nodes[i].known;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Node& node = nodes[i];
    std::string missing;
    for (int k = 0; k < 3; ++k) {
      if (node.known[k]) continue;
      double sum = 0.0;
      int count = 0;
      for (const Line& l : lines) {
        int other = -1;
        if (l.anchor == static_cast<int>(i)) other = l.fairlead;
        if (l.fairlead == static_cast<int>(i)) other = l.anchor;
        if (other < 0 || !known_before[other][k]) continue;
        sum += nodes[other].point.position[k];
        ++count;
      }
      node.point.position[k] = count > 0 ? sum / count : 0.0;
      missing += (missing.empty() ? "" : ", ") + std::string(axis[k]);
    }
    if (!missing.empty()) {
      warnings.push_back(
          located(node.point.source,
                  fmt::format("node {}: no initial guess for {} ('#'); starting from the mean of "
                              "the attached line ends",
                              node.point.id, missing)));
    }
  }
}

// MAP++'s `repeat a`: a copy of every node and line turned about the vertical axis by -a (x' = x
// cos a + y sin a, y' = -x sin a + y cos a), so `repeat 240 120` adds the pattern turned +120 and
// +240 degrees counter-clockwise. The rotation is exact in double precision (MAP++ rounds the
// copies to 1e-4 m). New numbers continue after the largest existing ones: for each angle, its
// nodes then its lines.
void apply_repeat(System& system, const std::vector<std::pair<double, SourceLocation>>& angles) {
  if (angles.empty()) return;
  const std::vector<Point> base_points = system.points;
  const std::vector<Line> base_lines = system.lines;
  int next_point_id = 0;
  for (const auto& p : base_points)
    next_point_id = std::max(next_point_id, p.id);
  int next_line_id = 0;
  for (const auto& l : base_lines)
    next_line_id = std::max(next_line_id, l.id);
  ++next_point_id;
  ++next_line_id;
  for (const auto& angle : angles) {
    const double degrees = angle.first;
    const double a = std::remainder(degrees, 360.0) * std::numbers::pi / 180.0;
    const double c = std::cos(a);
    const double s = std::sin(a);
    auto turn = [&](const Eigen::Vector3d& v) {
      return Eigen::Vector3d(v.x() * c + v.y() * s, -v.x() * s + v.y() * c, v.z());
    };
    std::vector<int> copy_of(base_points.size());
    for (std::size_t i = 0; i < base_points.size(); ++i) {
      Point q = base_points[i];
      q.id = next_point_id++;
      q.position = turn(q.position);  // vessel nodes turn in the vessel frame, about its origin
      q.external_force = turn(q.external_force);
      copy_of[i] = static_cast<int>(system.points.size());
      system.points.push_back(std::move(q));
    }
    for (const Line& l : base_lines) {
      Line m = l;
      m.id = next_line_id++;
      m.anchor = copy_of[l.anchor];
      m.fairlead = copy_of[l.fairlead];
      system.lines.push_back(std::move(m));
    }
  }
}

// The largest force in the deck, N: a line's submerged weight |w| L or a point's applied load. 1 N
// when none.
double force_scale(const System& system) {
  double scale = 0.0;
  for (const Line& l : system.lines) {
    const LineType& t = system.line_types[static_cast<std::size_t>(l.type)];
    scale = std::max(
        scale, std::abs(t.submerged_weight_per_length(system.environment)) * l.unstretched_length);
  }
  for (const Point& p : system.points)
    scale = std::max(scale, p.applied_force(system.environment).norm());
  return std::isfinite(scale) && scale > 0.0 ? scale : 1.0;
}

// Validates `statics` after one option changed it, reporting a violation at that option's row.
void validate_at(const StaticsOptions& statics, const SourceLocation& where) {
  try {
    statics.validate();
  } catch (const InputError& e) {
    throw InputError(where, e.message());
  }
}

// The SOLVER OPTIONS that matter, onto moorsim's settings. moorsim's defaults stay where the deck
// is silent (MAP++'s own defaults are looser: 1e-6 tolerances, 500 iterations).
void apply_solver_settings(const SolverSettings& settings, const System& system,
                           StaticsOptions& statics, std::vector<std::string>& warnings) {
  validate_at(statics, SourceLocation{});
  if (const auto& s = settings.inner_tolerance) {
    // MAP++'s inner tolerances are MINPACK's relative ones; moorsim's line tolerance is relative to
    // the line's size, so the value carries over.
    // Only a tighter tolerance is taken: moorsim solves every line to round-off by default.
    if (s->value < statics.line.tolerance) {
      statics.line.tolerance = s->value;
      validate_at(statics, s->where);
    } else {
      warnings.push_back(located(
          s->where,
          fmt::format("inner tolerance {} is looser than moorsim's line tolerance {} and is not "
                      "applied (lines are solved to round-off)",
                      s->value, statics.line.tolerance)));
    }
  }
  if (const auto& s = settings.inner_max_iterations) {
    statics.line.max_iterations = s->value;
    validate_at(statics, s->where);
  }
  if (const auto& s = settings.outer_tolerance) {
    // MAP++'s outer_tol is relative to the forces of the system; StaticsOptions::force_tolerance is
    // a force in N. Scale it by the largest force the deck holds (a line's submerged weight or a
    // point load).
    const double tol = s->value * force_scale(system);
    if (tol < statics.force_tolerance) {
      statics.force_tolerance = tol;
      validate_at(statics, s->where);
    } else {
      warnings.push_back(located(
          s->where,
          fmt::format("outer tolerance {} ({} N) is looser than moorsim's force tolerance {} N "
                      "and is not applied",
                      s->value, tol, statics.force_tolerance)));
    }
  }
  if (const auto& s = settings.outer_max_iterations) {
    statics.max_iterations = s->value;
    validate_at(statics, s->where);
  }
}

}  // namespace

Deck parse_map_deck(std::string_view text, const std::string& name, const ReadOptions& options) {
  Deck deck;
  deck.format = "map";
  std::vector<std::string>& warnings = deck.system.warnings;

  const auto sections = split_sections(text, name, warnings);
  System& system = deck.system;
  system.line_types = read_line_dictionary(sections[kLineDictionary], warnings);
  std::vector<Node> nodes = read_nodes(sections[kNodeProperties], warnings);
  std::vector<Line> lines =
      read_lines(sections[kLineProperties], system.line_types, nodes, warnings);
  const SolverSettings settings = read_solver_options(sections[kSolverOptions], warnings);

  // Environment: MAP decks leave it to the caller.
  Environment& env = system.environment;
  env.depth = resolve_depth(nodes, sections[kNodeProperties], options, warnings);
  if (options.gravity) env.gravity = *options.gravity;
  if (options.water_density) env.water_density = *options.water_density;
  if (!(env.gravity > 0.0) || !std::isfinite(env.gravity)) {
    throw InputError(SourceLocation{name, 0},
                     fmt::format("gravity must be positive and finite, got {}", env.gravity));
  }
  if (!(env.water_density >= 0.0) || !std::isfinite(env.water_density)) {
    throw InputError(
        SourceLocation{name, 0},
        fmt::format("water density must be non-negative and finite, got {}", env.water_density));
  }
  for (Node& n : nodes) {
    if (n.on_seabed) n.point.position.z() = -env.depth;
  }
  fill_missing_guesses(nodes, lines, warnings);

  for (Node& n : nodes) {
    system.points.push_back(std::move(n.point));
  }
  system.lines = std::move(lines);
  apply_repeat(system, settings.repeat_angles);

  apply_solver_settings(settings, system, deck.statics, warnings);
  deck.reference_position = settings.reference_position;
  system.validate();
  // A mass per length in t/m shows in no error: flag it with the reader's warnings.
  for (std::string& warning : line_type_warnings(system))
    system.warnings.push_back(std::move(warning));
  return deck;
}

Deck read_map_deck(const std::string& path, const ReadOptions& options) {
  const std::string text = detail::read_text_file(path);
  return parse_map_deck(text, path, options);
}

}  // namespace moorsim
