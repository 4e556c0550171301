// The MoorDyn input-deck reader.
//
// A MoorDyn deck is a free-form preamble followed by sections, each introduced by a rule line such
// as "------- LINE TYPES -------". Table sections start with a column-name row and a unit row
// (OpenFAST's MoorDyn-F v1 adds a count row, "3 NLines - number of lines", before them); OPTIONS
// rows are "value name [comment]"; OUTPUTS lists channel names up to END, a rule line or the end of
// the file. Three layouts are read, told apart by their column-name rows (MoorDyn itself reads
// columns by position, so the header is what says which order the author meant):
//   current (v2)       LINE TYPES  TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx [Cl dF cF]
//                      POINTS      ID Attachment X Y Z Mass Volume CdA Ca
//                      LINES       ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
//   older (MoorDyn-F,  LINE TYPES / LINE DICTIONARY  Name Diam MassDen EA BA/-zeta Can Cat Cdn Cdt
//   first generation)  CONNECTION / NODE PROPERTIES  Node Type X Y Z M V FX FY FZ CdA CA
//                      LINE PROPERTIES / LINES       Line LineType UnstrLen NumSegs NodeAnch
//                      NodeFair
//                                                    Flags/Outputs
// Each table may use either layout (md_cable-style decks mix a LINE DICTIONARY section name with
// current columns). `!`, `#` and `%` start a comment in data, option and output rows (MoorDyn v2).
// Where this reader is stricter than MoorDyn (whole-token numbers, exact column counts, unknown
// attachments, line types, channels and output letters refused) the message says what it expected.
#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/text.hpp"
#include "moorsim/io.hpp"
#include "moorsim/line_library.hpp"
#include "moorsim/water_kinematics.hpp"
#include "moorsim/waves.hpp"

namespace moorsim {
namespace {

using detail::iequals;
using detail::located;
using detail::require_integer;
using detail::require_number;
using detail::split_fields;
using detail::to_lower;
using detail::trim;

// --- sections
// -------------------------------------------------------------------------------------------------

using Kind = detail::SectionKind;
using detail::classify_section;
using detail::has_letter;
using detail::is_rule;
using detail::rule_title;

constexpr std::string_view kSectionList =
    "LINE TYPES, ROD TYPES, BODIES, RODS, POINTS, LINES, EXTERNAL LOADS, FAILURE, SYROPE IC, "
    "OPTIONS, "
    "OUTPUTS, moorsim's LINE ENDS (and CONTROL, which moorsim does not support yet)";

// One non-blank row of the deck, trimmed, as written (comments not yet removed).
struct Row {
  SourceLocation where;
  std::string_view text;
};

struct Section {
  Kind kind = Kind::Other;
  std::string title;  // the matched name ("LINE DICTIONARY") or, for Other, the deck's words
  SourceLocation where;
  SourceLocation end;  // the rule line that ends it, or the last line of the file
  bool ends_at_eof = true;
  std::vector<Row> rows;
};

struct SplitDeck {
  std::vector<Row> preamble;  // rows before the first section
  std::vector<Section> sections;
  SourceLocation last_line;
};

SplitDeck split_sections(std::string_view text, const std::string& name) {
  const std::vector<detail::TextLine> lines = detail::split_lines(text, name);
  const bool empty = std::all_of(lines.begin(), lines.end(),
                                 [](const detail::TextLine& l) { return trim(l.text).empty(); });
  if (empty) throw InputError(SourceLocation{name, 1}, "the deck is empty");

  SplitDeck deck;
  deck.last_line = SourceLocation{name, lines.back().number};
  int current = -1;  // index into deck.sections, -1: none open
  // The letterless rule line that closed the last section, if one did.
  std::optional<SourceLocation> closing_rule;
  for (const auto& line : lines) {
    const std::string_view t = trim(line.text);
    if (t.empty()) continue;
    const SourceLocation where{name, line.number};
    if (is_rule(t)) {
      const std::string title = rule_title(t);
      if (current >= 0) {
        deck.sections[current].end = where;
        deck.sections[current].ends_at_eof = false;
      }
      if (!has_letter(title)) {
        // A separator: it ends the open section (MoorDyn stops reading a table at a rule line).
        if (current >= 0) closing_rule = where;
        current = -1;
        continue;
      }
      const detail::SectionName* known = classify_section(title);
      if (known == nullptr && deck.sections.empty()) {
        continue;  // a title rule in the preamble ("--- MoorDyn Input File ---")
      }
      Section s;
      s.kind = known != nullptr ? known->kind : Kind::Other;
      s.title = known != nullptr ? std::string(known->name) : title;
      s.where = where;
      s.end = deck.last_line;
      if (s.kind != Kind::Other) {
        for (const Section& other : deck.sections) {
          if (other.kind == s.kind && other.kind != Kind::Unsupported) {
            throw InputError(where, fmt::format("section {} given twice (first at {}, as {})",
                                                s.title, other.where.str(), other.title));
          }
        }
      }
      deck.sections.push_back(std::move(s));
      current = static_cast<int>(deck.sections.size()) - 1;
      closing_rule.reset();
      continue;
    }
    if (current >= 0) {
      deck.sections[current].rows.push_back(Row{where, t});
    } else if (deck.sections.empty()) {
      deck.preamble.push_back(Row{where, t});
    } else {
      throw InputError(
          where, fmt::format("text outside any section (the rule line at {} ended the section "
                             "above; a section starts with a line such as '--- LINES ---')",
                             closing_rule ? closing_rule->str() : std::string("?")));
    }
  }
  return deck;
}

const Section* find_section(const SplitDeck& deck, Kind kind) {
  for (const Section& s : deck.sections) {
    if (s.kind == kind) return &s;
  }
  return nullptr;
}

// `text` up to its first comment character (MoorDyn v2: '!', '#', '%').
std::string_view strip_comment(std::string_view text) {
  const auto at = text.find_first_of("!#%");
  return trim(at == std::string_view::npos ? text : text.substr(0, at));
}

// --- tables
// ---------------------------------------------------------------------------------------------------

struct DataRow {
  SourceLocation where;
  std::vector<std::string_view> fields;
};

struct Table {
  std::vector<std::string_view> columns;  // the column-name row's words
  std::vector<DataRow> rows;
};

// MoorDyn-F v1's count rows ("2  NTypes - number of LineTypes").
bool is_count_row(const std::vector<std::string_view>& f) {
  static constexpr std::string_view names[] = {"NTypes", "NConnects", "NLines", "NPoints",
                                               "NNodes", "NRodTypes", "NRods",  "NBodies"};
  if (f.size() < 2 || !detail::to_integer(f[0])) return false;
  return std::any_of(std::begin(names), std::end(names),
                     [&](std::string_view n) { return iequals(f[1], n); });
}

bool has_number(const std::vector<std::string_view>& fields) {
  return std::any_of(fields.begin(), fields.end(),
                     [](std::string_view f) { return detail::to_number(f).has_value(); });
}

Table read_table(const Section& s) {
  Table table;
  std::size_t i = 0;
  std::optional<std::pair<int, SourceLocation>> count;
  if (!s.rows.empty()) {
    const auto f = split_fields(strip_comment(s.rows[0].text));
    if (is_count_row(f)) {
      count = std::make_pair(*detail::to_integer(f[0]), s.rows[0].where);
      i = 1;
    }
  }
  for (int header = 0; header < 2; ++header, ++i) {
    const char* what = header == 0 ? "column-name" : "unit";
    if (i >= s.rows.size()) {
      throw InputError(
          s.end, s.ends_at_eof ? fmt::format("the file ends inside the header of section {} "
                                             "(expected its {} row)",
                                             s.title, what)
                               : fmt::format("section {} ends before its {} row", s.title, what));
    }
    const auto fields = split_fields(s.rows[i].text);
    // Header rows hold names and units, never numbers: a number means the header rows are missing.
    if (has_number(fields)) {
      throw InputError(s.rows[i].where,
                       fmt::format("expected the {} row of section {}, found data (each table "
                                   "starts with a column-name row and a unit row)",
                                   what, s.title));
    }
    if (header == 0) table.columns = fields;
  }
  for (; i < s.rows.size(); ++i) {
    auto fields = split_fields(strip_comment(s.rows[i].text));
    if (!fields.empty()) table.rows.push_back(DataRow{s.rows[i].where, std::move(fields)});
  }
  if (count && count->first != static_cast<int>(table.rows.size())) {
    throw InputError(count->second, fmt::format("the count row says {} rows, section {} has {}",
                                                count->first, s.title, table.rows.size()));
  }
  return table;
}

// Index of the first column named any of `names` (case-insensitive), or -1.
int column_index(const std::vector<std::string_view>& columns,
                 std::initializer_list<std::string_view> names) {
  for (std::size_t k = 0; k < columns.size(); ++k) {
    for (const auto n : names) {
      if (iequals(columns[k], n)) return static_cast<int>(k);
    }
  }
  return -1;
}

std::string join(const std::string_view* begin, const std::string_view* end) {
  std::string out;
  for (const auto* p = begin; p != end; ++p) {
    if (!out.empty()) out += ' ';
    out += *p;
  }
  return out;
}

enum class Layout { Current, Older };

// --- LINE TYPES
// -----------------------------------------------------------------------------------------------

constexpr std::array<std::string_view, 13> kTypeColumnsCurrent = {
    "TypeName", "Diam", "Mass/m", "EA", "BA/-zeta", "EI", "Cd",
    "Ca",       "CdAx", "CaAx",   "Cl", "dF",       "cF"};
constexpr std::array<std::string_view, 9> kTypeColumnsOlder = {
    "Name", "Diam", "MassDen", "EA", "BA/-zeta", "Can", "Cat", "Cdn", "Cdt"};

Layout line_type_layout(const std::vector<std::string_view>& columns) {
  // The older layout names its coefficients Can Cat Cdn Cdt; the current one has EI, CdAx, CaAx.
  if (column_index(columns, {"Can", "Cat", "Cdn", "Cdt"}) >= 0) return Layout::Older;
  if (column_index(columns, {"EI", "CdAx", "CaAx"}) >= 0) return Layout::Current;
  return columns.size() == kTypeColumnsOlder.size() ? Layout::Older : Layout::Current;
}

// A token that was meant as a number (so an error, not a file name, when it does not parse).
bool looks_numeric(std::string_view token) {
  const auto digit = [&](std::size_t k) {
    return k < token.size() && token[k] >= '0' && token[k] <= '9';
  };
  if (digit(0)) return true;
  std::size_t k = 0;
  if (k < token.size() && (token[k] == '+' || token[k] == '-')) ++k;
  if (k < token.size() && token[k] == '.') ++k;
  if (k > 0 && digit(k)) return true;  // "-1", ".5", "-.5" but not "./curve.txt"
  double v = 0.0;
  return detail::parse_number(token, v) == detail::NumberStatus::NotFinite;  // nan, inf
}

// A two-column table of numbers, rows "first second" with the first strictly increasing, after
// `headers` header lines (-1: any number of lines without numbers): a tension-strain curve, a
// SYROPE original working curve or a damping table. `what` begins the messages ("" for none).
std::vector<std::pair<double, double>> read_number_pairs(const std::string& path,
                                                         std::string_view what,
                                                         std::string_view first,
                                                         std::string_view second, int headers) {
  const std::string text = detail::read_text_file(path);
  const auto lines = detail::split_lines(text, path);
  const std::string prefix = what.empty() ? std::string() : fmt::format("{}: ", what);
  std::vector<std::pair<double, double>> rows;
  int seen = 0;
  SourceLocation last{path, 0};
  for (const auto& line : lines) {
    const std::string_view t = strip_comment(line.text);
    const SourceLocation where{path, line.number};
    if (t.empty()) continue;
    last = where;
    const auto f = split_fields(t);
    if (headers >= 0 && seen < headers) {
      if (has_number(f)) {
        throw InputError(where, fmt::format("{}expected header line {} of {} of a tension-strain "
                                            "file (title, column names, units), found data",
                                            prefix, seen + 1, headers));
      }
      ++seen;
      continue;
    }
    if (headers < 0 && rows.empty() && !has_number(f)) continue;  // a header line
    if (f.size() != 2) {
      throw InputError(where, fmt::format("{}expected 2 columns ({} {}), found {}", prefix, first,
                                          second, f.size()));
    }
    const double a = require_number(f[0], where, first);
    const double b = require_number(f[1], where, second);
    if (!rows.empty() && !(a > rows.back().first)) {
      throw InputError(where, fmt::format("{}{} must increase from row to row, got {} after {}",
                                          prefix, to_lower(first), a, rows.back().first));
    }
    rows.emplace_back(a, b);
  }
  if (rows.size() < 2) {
    throw InputError(last, fmt::format("{}a {} file needs at least 2 rows, found {}", prefix,
                                       what.empty() ? "tension-strain" : "table", rows.size()));
  }
  return rows;
}

// A tension-strain table: three header lines, then rows "strain tension".
std::vector<TensionStrainPoint> read_tension_curve(const std::string& path) {
  std::vector<TensionStrainPoint> curve;
  for (const auto& [strain, tension] : read_number_pairs(path, "", "Strain", "Tension", 3))
    curve.push_back({strain, tension});
  return curve;
}

// The SYROPE settings file of EA "SYROPE:file|alpha|beta" (MoorDyn v2): four rows "value key", the
// original working curve's file (relative to the settings file), WCType (LINEAR, QUADRATIC or
// EXP), k1 and k2.
void read_syrope_settings(const std::string& path, SyropeModel& m) {
  const std::string text = detail::read_text_file(path);
  const auto lines = detail::split_lines(text, path);
  std::string owc;
  bool have_shape = false, have_k1 = false, have_k2 = false;
  SourceLocation last{path, 0};
  for (const auto& line : lines) {
    const std::string_view t = strip_comment(line.text);
    const SourceLocation where{path, line.number};
    if (t.empty()) continue;
    last = where;
    const auto f = split_fields(t);
    if (f.size() < 2) {
      throw InputError(
          where, fmt::format("SYROPE settings: expected 'value key', found {}", detail::quoted(t)));
    }
    const std::string_view key = f[1];
    if (iequals(key, "OWC")) {
      owc = std::string(f[0]);
    } else if (iequals(key, "WCType")) {
      if (iequals(f[0], "LINEAR")) {
        m.shape = WorkingCurveShape::Linear;
      } else if (iequals(f[0], "QUADRATIC")) {
        m.shape = WorkingCurveShape::Quadratic;
      } else if (iequals(f[0], "EXP")) {
        m.shape = WorkingCurveShape::Exponential;
      } else {
        throw InputError(where, fmt::format("SYROPE settings: WCType {} is none of LINEAR, "
                                            "QUADRATIC, EXP",
                                            detail::quoted(f[0])));
      }
      have_shape = true;
    } else if (iequals(key, "k1")) {
      m.k1 = require_number(f[0], where, "k1");
      have_k1 = true;
    } else if (iequals(key, "k2")) {
      m.k2 = require_number(f[0], where, "k2");
      have_k2 = true;
    } else {
      throw InputError(where, fmt::format("SYROPE settings: unknown key {} (expected OWC, WCType, "
                                          "k1, k2)",
                                          detail::quoted(key)));
    }
  }
  if (owc.empty() || !have_shape || !have_k1 || !have_k2) {
    throw InputError(last, "SYROPE settings: the file needs the rows OWC, WCType, k1 and k2");
  }
  namespace fs = std::filesystem;
  fs::path owc_path(owc);
  if (owc_path.is_relative()) owc_path = fs::path(path).parent_path() / owc_path;
  for (const auto& [strain, tension] : read_number_pairs(
           owc_path.string(), "SYROPE original working curve", "Strain", "Tension", -1))
    m.original_curve.push_back({strain, tension});
}

// A field of values separated by bars ("3e8|4e8|0.4"): 2 to `most` numbers, else an error naming
// the column.
std::vector<double> read_bar_values(std::string_view token, const SourceLocation& where,
                                    const std::string& type, std::string_view column,
                                    std::size_t most) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t bar = token.find('|', start);
    const std::string_view part =
        token.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start);
    const auto value = detail::to_number(part);
    if (!value) {
      throw InputError(where, fmt::format("line type '{}': column {}: {} is not {} numbers "
                                          "separated by '|' ({} is no number)",
                                          type, column, detail::quoted(token),
                                          most == 3 ? "2 or 3" : "2", detail::quoted(part)));
    }
    values.push_back(*value);
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  if (values.size() < 2 || values.size() > most) {
    throw InputError(where, fmt::format("line type '{}': column {}: {} has {} values separated "
                                        "by '|', expected {}",
                                        type, column, detail::quoted(token), values.size(),
                                        most == 3 ? "2 (static|dynamic) or 3 "
                                                    "(static|dynamic|slope)"
                                                  : "2 (static|dynamic)"));
  }
  return values;
}

// EA: a number, or the name of a tension-strain file relative to the deck's folder.
void read_axial_stiffness(std::string_view token, LineType& t, const SourceLocation& where,
                          const std::string& deck_name) {
  if (detail::istarts_with(token, "SYROPE:")) {
    // The SYROPE model (docs/theory.md, Section 22): "SYROPE:settings|alpha|beta".
    const std::string_view rest = token.substr(7);
    const std::size_t bar = rest.find('|');
    if (bar == std::string_view::npos || bar == 0) {
      throw InputError(where, fmt::format("line type '{}': column EA: {} is not "
                                          "SYROPE:file|alpha|beta",
                                          t.name, detail::quoted(token)));
    }
    const std::vector<double> v = read_bar_values(rest.substr(bar + 1), where, t.name, "EA", 2);
    namespace fs = std::filesystem;
    fs::path path(std::string{rest.substr(0, bar)});
    if (path.is_relative()) path = fs::path(deck_name).parent_path() / path;
    try {
      read_syrope_settings(path.string(), t.syrope);
    } catch (const InputError& e) {
      if (e.where().line > 0) throw;  // an error inside a file, at its own line
      throw InputError(where, fmt::format("line type '{}': column EA: reading the SYROPE settings "
                                          "{} failed: {}",
                                          t.name, detail::quoted(path.string()), e.what()));
    }
    t.syrope.alpha = v[0];
    t.syrope.beta = v[1];
    const auto& c = t.syrope.original_curve;
    t.axial_stiffness =
        c.size() > 1 ? (c[1].tension - c[0].tension) / (c[1].strain - c[0].strain) : 0.0;
    return;
  }
  if (token.find('|') != std::string_view::npos) {
    // The viscoelastic model: "static|dynamic" or "static|dynamic|slope".
    const std::vector<double> v = read_bar_values(token, where, t.name, "EA", 3);
    t.axial_stiffness = v[0];
    t.dynamic_axial_stiffness = v[1];
    if (v.size() == 3) t.dynamic_stiffness_slope = v[2];
    return;
  }
  namespace fs = std::filesystem;
  fs::path path(std::string{token});
  if (path.is_relative()) path = fs::path(deck_name).parent_path() / path;
  // A number, else a file name; a token meant as a number ("1.0D8", "nan") that names no file is
  // reported as a bad number.
  std::error_code ec;
  if (detail::to_number(token) || (looks_numeric(token) && !fs::is_regular_file(path, ec))) {
    t.axial_stiffness = require_number(token, where, "EA");
    return;
  }
  try {
    t.tension_curve = read_tension_curve(path.string());
  } catch (const InputError& e) {
    if (e.where().line > 0) throw;  // an error inside the curve file, at its own line
    throw InputError(where, fmt::format("line type '{}': column EA: {} is not a number, and "
                                        "reading it as a tension-strain file failed: {}",
                                        t.name, detail::quoted(token), e.what()));
  }
  const auto& c = t.tension_curve;
  t.axial_stiffness = (c[1].tension - c[0].tension) / (c[1].strain - c[0].strain);
}

// moorsim's library row, "TypeName Material NominalDiam [BA/-zeta]" (docs/user-guide.md,
// "Line-type library"): a row of 3 or 4 fields whose second is a word, not a diameter. nullopt for
// any other row (MoorDyn's rows have at least 9 fields and a number second).
std::optional<LineType> read_library_line_type(const DataRow& row) {
  const auto& f = row.fields;
  if (f.size() < 3 || f.size() > 4 || looks_numeric(f[1])) return std::nullopt;
  const auto material = line_material_from_name(f[1]);
  if (!material) {
    throw InputError(row.where,
                     fmt::format("line type '{}': {} is no material of the line-type library ({}), "
                                 "and a row of {} columns is no MoorDyn line type",
                                 f[0], detail::quoted(f[1]), line_material_names(), f.size()));
  }
  const double nominal = require_number(f[2], row.where, "NominalDiam");
  LineType t;
  try {
    t = library_line_type(*material, nominal, std::string(f[0]));
  } catch (const InputError& e) {
    throw InputError(row.where, fmt::format("line type '{}': {}", f[0], e.what()));
  }
  if (f.size() == 4) {
    if (f[3].find('|') != std::string_view::npos) {
      throw InputError(row.where, fmt::format("line type '{}': column BA/-zeta: {} is a static|"
                                              "dynamic damping pair, which a library row does "
                                              "not take",
                                              t.name, detail::quoted(f[3])));
    }
    t.internal_damping = require_number(f[3], row.where, "BA/-zeta");
  }
  t.source = row.where;
  t.validate();
  return t;
}

std::vector<LineType> read_line_types(const Section& section, const std::string& deck_name,
                                      std::vector<std::string>& warnings) {
  const Table table = read_table(section);
  if (table.rows.empty()) {
    throw InputError(section.where, fmt::format("section {} has no data rows", section.title));
  }
  Layout layout = line_type_layout(table.columns);
  // The r-test decks with rods (md_vertical, md_float, ...) name the older coefficients after an
  // EI column: 10 columns, which MoorDyn v2 reads by position in the current order (Cd Ca CdAx
  // CaAx); so does moorsim, with a warning.
  if (layout == Layout::Older && table.columns.size() == 10 && iequals(table.columns[5], "EI")) {
    layout = Layout::Current;
    warnings.push_back(located(section.where,
                               "line types: the column names Can Cat Cdn Cdt follow EI; read by "
                               "position as MoorDyn v2 does: Cd Ca CdAx CaAx"));
  }
  // moorsim's CB column (MAP's seabed friction coefficient of the catenary statics, which MoorDyn
  // has not got), found by its name wherever it stands and taken out before the columns by
  // position.
  const int cb_column = column_index(table.columns, {"CB"});
  std::vector<LineType> types;
  const auto add = [&types](LineType t) {
    for (const LineType& other : types) {
      if (other.name == t.name) {
        throw InputError(t.source, fmt::format("line type '{}' defined twice (first at {})", t.name,
                                               other.source.str()));
      }
    }
    types.push_back(std::move(t));
  };
  for (const DataRow& data_row : table.rows) {
    if (auto library = read_library_line_type(data_row)) {
      add(std::move(*library));
      continue;
    }
    DataRow row = data_row;
    std::optional<std::string_view> cb;
    if (cb_column >= 0) {
      if (static_cast<std::size_t>(cb_column) >= row.fields.size()) {
        throw InputError(row.where, fmt::format("expected a value in column {} (CB), found {} "
                                                "columns",
                                                cb_column + 1, row.fields.size()));
      }
      cb = row.fields[static_cast<std::size_t>(cb_column)];
      row.fields.erase(row.fields.begin() + cb_column);
    }
    const auto& f = row.fields;
    if (layout == Layout::Current && (f.size() < 10 || f.size() > 13)) {
      throw InputError(
          row.where,
          fmt::format("expected 10 columns ({}; optionally Cl dF cF), "
                      "found {}",
                      join(&kTypeColumnsCurrent[0], &kTypeColumnsCurrent[0] + 10), f.size()));
    }
    if (layout == Layout::Older && f.size() != kTypeColumnsOlder.size()) {
      throw InputError(row.where,
                       fmt::format("expected 9 columns ({}), found {}",
                                   join(kTypeColumnsOlder.data(),
                                        kTypeColumnsOlder.data() + kTypeColumnsOlder.size()),
                                   f.size()));
    }
    LineType t;
    t.name = std::string(f[0]);
    t.source = row.where;
    const auto number = [&](std::size_t k) {
      return require_number(
          f[k], row.where,
          layout == Layout::Current ? kTypeColumnsCurrent[k] : kTypeColumnsOlder[k]);
    };
    t.diameter = number(1);
    t.mass_per_length = number(2);
    read_axial_stiffness(f[3], t, row.where, deck_name);
    if (t.is_syrope() && f[4].find('|') == std::string_view::npos) {
      throw InputError(row.where, fmt::format("line type '{}': column BA/-zeta: a SYROPE line "
                                              "type takes BA_s|BA_D, got {}",
                                              t.name, detail::quoted(f[4])));
    }
    if (f[4].find('|') != std::string_view::npos) {
      // The viscoelastic model's damping: the static spring's BA (or -zeta), the dynamic's BA_D.
      if (!t.viscoelastic() && !t.is_syrope()) {
        throw InputError(row.where,
                         fmt::format("line type '{}': column BA/-zeta: {} is a static|dynamic "
                                     "damping pair, which needs a viscoelastic EA "
                                     "(static|dynamic)",
                                     t.name, detail::quoted(f[4])));
      }
      const std::vector<double> ba = read_bar_values(f[4], row.where, t.name, "BA/-zeta", 2);
      t.internal_damping = ba[0];
      t.dynamic_damping = ba[1];
    } else if (!detail::to_number(f[4]) && !looks_numeric(f[4])) {
      // A damping table (MoorDyn's nonlinear BA): strain rate and damping force per row.
      namespace fs = std::filesystem;
      fs::path path(std::string{f[4]});
      if (path.is_relative()) path = fs::path(deck_name).parent_path() / path;
      try {
        for (const auto& [rate, force] :
             read_number_pairs(path.string(), "damping table", "StrainRate", "Force", -1))
          t.damping_curve.push_back({rate, force});
      } catch (const InputError& e) {
        if (e.where().line > 0) throw;
        throw InputError(row.where, fmt::format("line type '{}': column BA/-zeta: {} is not a "
                                                "number, and reading it as a damping table "
                                                "failed: {}",
                                                t.name, detail::quoted(f[4]), e.what()));
      }
    } else {
      t.internal_damping = number(4);  // negative: a damping ratio, kept as MoorDyn writes it
    }
    if (layout == Layout::Current) {
      t.bending_stiffness = number(5);
      t.drag_normal = number(6);
      t.added_mass_normal = number(7);
      t.drag_axial = number(8);
      t.added_mass_axial = number(9);
      // The VIV columns (docs/theory.md, "Vortex-induced vibration"): the lift coefficient Cl,
      // then the synchronization range dF and centre cF (MoorDyn's defaults when left out).
      if (f.size() > 10) t.lift_coefficient = number(10);
      if (f.size() > 11) t.viv_frequency_range = number(11);
      if (f.size() > 12) t.viv_frequency_center = number(12);
    } else {
      // The older order: Can (Ca), Cat (CaAx), Cdn (Cd), Cdt (CdAx).
      t.added_mass_normal = number(5);
      t.added_mass_axial = number(6);
      t.drag_normal = number(7);
      t.drag_axial = number(8);
    }
    if (cb) t.seabed_friction = require_number(*cb, row.where, "CB");
    if (!(t.diameter > 0.0)) {
      throw InputError(row.where, fmt::format("line type '{}': Diam must be positive, got {}",
                                              t.name, t.diameter));
    }
    t.validate();
    add(std::move(t));
  }
  return types;
}

// --- ROD TYPES, BODIES, RODS, EXTERNAL LOADS (MoorDyn v2)
// --------------------------------------------------------------------------------------------------

// The values of a field that may list several separated by '|' ("0|0|-2"), each a number; their
// count must be one of `counts`.
std::vector<double> bar_list(std::string_view token, const SourceLocation& where,
                             std::string_view column, std::initializer_list<std::size_t> counts) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t bar = token.find('|', start);
    const std::string_view part =
        token.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start);
    out.push_back(require_number(part, where, column));
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  if (std::find(counts.begin(), counts.end(), out.size()) == counts.end()) {
    std::string allowed;
    for (const std::size_t c : counts)
      allowed += (allowed.empty() ? "" : " or ") + std::to_string(c);
    throw InputError(where, fmt::format("column {}: expected {} values separated by '|', found {} "
                                        "in {}",
                                        column, allowed, out.size(), detail::quoted(token)));
  }
  return out;
}

// "Body3" -> 3 (with an optional suffix such as "Pinned" returned in `rest`); nullopt otherwise.
std::optional<int> body_number(std::string_view word, std::string_view& rest) {
  if (!detail::istarts_with(word, "Body")) return std::nullopt;
  std::string_view s = word.substr(4);
  std::size_t n = 0;
  while (n < s.size() && s[n] >= '0' && s[n] <= '9')
    ++n;
  if (n == 0) return std::nullopt;
  const auto id = detail::to_integer(s.substr(0, n));
  rest = s.substr(n);
  return id;
}

int body_index(const std::vector<Body>& bodies, int id) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

// The word without trailing digits ("Pinned1" -> "Pinned"), "" when nothing but digits follow.
std::string_view letters_of(std::string_view word) {
  std::size_t n = word.size();
  while (n > 0 && word[n - 1] >= '0' && word[n - 1] <= '9')
    --n;
  return n == word.size() ? std::string_view() : word.substr(0, n);
}

bool is_any_of(std::string_view word, std::initializer_list<std::string_view> names) {
  return std::any_of(names.begin(), names.end(),
                     [&](std::string_view n) { return iequals(word, n); });
}

// A table section's rows with the expected column count; `what` names the columns in messages.
const Table& checked_rows(const Table& table, const Section& section, std::size_t columns,
                          std::string_view what) {
  if (table.rows.empty()) {
    throw InputError(section.where, fmt::format("section {} has no data rows", section.title));
  }
  for (const DataRow& row : table.rows) {
    if (row.fields.size() != columns) {
      throw InputError(row.where, fmt::format("expected {} columns ({}), found {}", columns, what,
                                              row.fields.size()));
    }
  }
  return table;
}

// A positive integer ID, not given twice.
template <typename T>
int read_id(std::string_view token, const SourceLocation& where, std::string_view what,
            const std::vector<T>& earlier) {
  const int id = require_integer(token, where, "ID");
  if (id <= 0)
    throw InputError(where, fmt::format("column ID: {} IDs must be positive, got {}", what, id));
  for (const T& other : earlier) {
    if (other.id == id) {
      throw InputError(
          where, fmt::format("{} {} defined twice (first at {})", what, id, other.source.str()));
    }
  }
  return id;
}

std::vector<RodType> read_rod_types(const Section& section) {
  const Table table = read_table(section);
  checked_rows(table, section, 7, "TypeName Diam Mass/m Cd Ca CdEnd CaEnd");
  std::vector<RodType> types;
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    RodType t;
    t.name = std::string(f[0]);
    t.source = row.where;
    for (const RodType& other : types) {
      if (other.name == t.name) {
        throw InputError(row.where, fmt::format("rod type '{}' defined twice (first at {})", t.name,
                                                other.source.str()));
      }
    }
    t.diameter = require_number(f[1], row.where, "Diam");
    t.mass_per_length = require_number(f[2], row.where, "Mass/m");
    t.drag_normal = require_number(f[3], row.where, "Cd");
    t.added_mass_normal = require_number(f[4], row.where, "Ca");
    t.drag_end = require_number(f[5], row.where, "CdEnd");
    t.added_mass_end = require_number(f[6], row.where, "CaEnd");
    t.validate();
    types.push_back(std::move(t));
  }
  return types;
}

BodyKind body_attachment(std::string_view word, int id, const SourceLocation& where) {
  if (is_any_of(word, {"Fixed", "Fix", "Anchor"})) return BodyKind::Fixed;
  if (is_any_of(word, {"Free"})) return BodyKind::Free;
  if (is_any_of(word, {"Vessel", "Coupled", "Couple", "Cpld", "Ves"})) return BodyKind::Coupled;
  if (is_any_of(word, {"VesselPinned", "VesPin", "CoupledPinned", "CpldPin", "Pinned", "Pin"}))
    return BodyKind::Pinned;
  std::string_view rest;
  if (const auto other = body_number(word, rest)) {
    throw InputError(where, fmt::format("body {}: attachment {}: a body cannot be attached to {} "
                                        "(expected Fixed, Free, Coupled or CoupledPinned)",
                                        id, detail::quoted(word),
                                        *other == id ? std::string("itself")
                                                     : fmt::format("another body ({})", *other)));
  }
  throw InputError(where, fmt::format("body {}: unknown attachment {} (expected Fixed, Free, "
                                      "Coupled or CoupledPinned)",
                                      id, detail::quoted(word)));
}

// Rz(yaw) Ry(pitch) Rx(roll), angles in degrees.
Eigen::Matrix3d rotation_from_degrees(double roll, double pitch, double yaw) {
  const double k = std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(yaw * k, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll * k, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

constexpr std::string_view kBodyColumns =
    "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca*";

std::vector<Body> read_bodies(const Section& section) {
  const Table table = read_table(section);
  checked_rows(table, section, 14, kBodyColumns);
  std::vector<Body> bodies;
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    Body b;
    b.source = row.where;
    b.id = read_id(f[0], row.where, "body", bodies);
    b.kind = body_attachment(f[1], b.id, row.where);
    for (int k = 0; k < 3; ++k)
      b.position[k] = require_number(f[2 + k], row.where, std::array{"X0", "Y0", "Z0"}[k]);
    b.orientation = rotation_from_degrees(require_number(f[5], row.where, "r0"),
                                          require_number(f[6], row.where, "p0"),
                                          require_number(f[7], row.where, "y0"));
    b.mass = require_number(f[8], row.where, "Mass");
    const auto cg = bar_list(f[9], row.where, "CG", {1, 3});
    b.center_of_gravity =
        cg.size() == 1 ? Eigen::Vector3d(0.0, 0.0, cg[0]) : Eigen::Vector3d(cg[0], cg[1], cg[2]);
    const auto inertia = bar_list(f[10], row.where, "I", {1, 3});
    for (int k = 0; k < 3; ++k)
      b.inertia(k, k) = inertia[inertia.size() == 1 ? 0 : static_cast<std::size_t>(k)];
    b.volume = require_number(f[11], row.where, "Volume");
    const auto cda = bar_list(f[12], row.where, "CdA", {1, 2, 3, 6});
    for (std::size_t k = 0; k < 6; ++k) {
      switch (cda.size()) {
        case 1:
          b.drag_area[static_cast<int>(k)] = cda[0];
          break;
        case 2:
          b.drag_area[static_cast<int>(k)] = cda[k / 3];
          break;
        case 3:
          b.drag_area[static_cast<int>(k)] = cda[k % 3];
          break;
        default:
          b.drag_area[static_cast<int>(k)] = cda[k];
          break;
      }
    }
    const auto ca = bar_list(f[13], row.where, "Ca", {1, 3});
    for (std::size_t k = 0; k < 3; ++k)
      b.added_mass[static_cast<int>(k)] = ca[ca.size() == 1 ? 0 : k];
    b.validate();
    bodies.push_back(std::move(b));
  }
  return bodies;
}

// MoorDyn's RodOutputs letters.
constexpr std::string_view kRodOutputLetters = "pvUDtcsdfWBPXYAab";

std::vector<Rod> read_rods(const Section& section, const std::vector<RodType>& types,
                           const std::vector<Body>& bodies) {
  const Table table = read_table(section);
  checked_rows(table, section, 11, "ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs");
  std::vector<Rod> rods;
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    Rod r;
    r.source = row.where;
    r.id = read_id(f[0], row.where, "rod", rods);
    const auto type =
        std::find_if(types.begin(), types.end(), [&](const RodType& t) { return t.name == f[1]; });
    if (type == types.end()) {
      std::string names;
      for (const RodType& t : types)
        names += (names.empty() ? "'" : ", '") + t.name + "'";
      throw InputError(row.where, fmt::format("rod {}: unknown rod type {} (the rod types "
                                              "section defines {})",
                                              r.id, detail::quoted(f[1]),
                                              names.empty() ? std::string("none") : names));
    }
    r.type = static_cast<int>(type - types.begin());
    const std::string_view word = f[2];
    std::string_view rest;
    if (is_any_of(word, {"Fixed", "Fix", "Anchor"})) {
      r.kind = RodKind::Fixed;
    } else if (is_any_of(word, {"Free"})) {
      r.kind = RodKind::Free;
    } else if (is_any_of(word, {"Pinned", "Pin"}) ||
               is_any_of(letters_of(word), {"Pinned", "Pin"})) {
      // MoorDyn reads the word's letters: "Pinned1" (md_no_line) is Pinned.
      r.kind = RodKind::Pinned;
    } else if (is_any_of(word, {"Vessel", "Coupled", "Couple", "Cpld", "Ves"})) {
      r.kind = RodKind::Coupled;
    } else if (is_any_of(word, {"VesselPinned", "VesPin", "CoupledPinned", "CpldPin"})) {
      r.kind = RodKind::CoupledPinned;
    } else if (const auto id = body_number(word, rest);
               id && (rest.empty() || iequals(rest, "Pinned") || iequals(rest, "Pin"))) {
      r.body = body_index(bodies, *id);
      if (r.body < 0) {
        throw InputError(
            row.where,
            fmt::format("rod {}: attachment {}: there is no body {}{}", r.id, detail::quoted(word),
                        *id, bodies.empty() ? " (the deck has no BODIES section)" : ""));
      }
      r.kind = rest.empty() ? RodKind::Body : RodKind::BodyPinned;
    } else {
      throw InputError(row.where, fmt::format("rod {}: unknown attachment {} (expected Fixed, "
                                              "Free, Pinned, Coupled, CoupledPinned, Body<n> or "
                                              "Body<n>Pinned)",
                                              r.id, detail::quoted(word)));
    }
    for (int k = 0; k < 3; ++k) {
      r.end_a[k] = require_number(f[3 + k], row.where, std::array{"Xa", "Ya", "Za"}[k]);
      r.end_b[k] = require_number(f[6 + k], row.where, std::array{"Xb", "Yb", "Zb"}[k]);
    }
    r.segments = require_integer(f[9], row.where, "NumSegs");
    const std::string_view outputs = f[10];
    if (outputs != "-") {
      for (const char c : outputs) {
        if (kRodOutputLetters.find(c) == std::string_view::npos) {
          throw InputError(row.where, fmt::format("rod {}: column RodOutputs: unknown output "
                                                  "letter {} in {} (MoorDyn's are {}, or - for "
                                                  "none)",
                                                  r.id, detail::quoted(std::string_view(&c, 1)),
                                                  detail::quoted(outputs), kRodOutputLetters));
        }
      }
      r.node_outputs = std::string(outputs);
    }
    r.validate();
    rods.push_back(std::move(r));
  }
  return rods;
}

std::vector<BodyLoad> read_external_loads(const Section& section, const std::vector<Body>& bodies) {
  const Table table = read_table(section);
  checked_rows(table, section, 6, "ID Object Fext Blin Bquad CSys");
  std::vector<BodyLoad> loads;
  std::vector<int> ids;
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    const int id = require_integer(f[0], row.where, "ID");
    BodyLoad l;
    l.source = row.where;
    std::string_view rest;
    const auto body = body_number(f[1], rest);
    if (!body || !rest.empty()) {
      throw InputError(row.where, fmt::format("external load {}: object {}: only loads on bodies "
                                              "(Body<n>) are supported yet",
                                              id, detail::quoted(f[1])));
    }
    l.body = body_index(bodies, *body);
    if (l.body < 0) {
      throw InputError(row.where, fmt::format("external load {}: object {}: there is no body {}",
                                              id, detail::quoted(f[1]), *body));
    }
    const auto fill = [&](std::string_view token, std::string_view column,
                          Eigen::Matrix<double, 6, 1>& into) {
      const auto v = bar_list(token, row.where, column, {3, 6});
      for (std::size_t k = 0; k < v.size(); ++k)
        into[static_cast<int>(k)] = v[k];
    };
    fill(f[2], "Fext", l.force);
    fill(f[3], "Blin", l.linear_damping);
    fill(f[4], "Bquad", l.quadratic_damping);
    if (iequals(f[5], "G")) {
      l.body_frame = false;
    } else if (iequals(f[5], "L")) {
      l.body_frame = true;
    } else {
      throw InputError(row.where, fmt::format("external load {}: column CSys: expected G (global) "
                                              "or L (body frame) for a body, got {}",
                                              id, detail::quoted(f[5])));
    }
    if ((l.linear_damping.array() < 0.0).any() || (l.quadratic_damping.array() < 0.0).any()) {
      throw InputError(row.where, fmt::format("external load {}: damping coefficients must be "
                                              "non-negative",
                                              id));
    }
    loads.push_back(l);
  }
  return loads;
}

// --- POINTS
// ---------------------------------------------------------------------------------------------------

constexpr std::array<std::string_view, 9> kPointColumnsCurrent = {
    "ID", "Attachment", "X", "Y", "Z", "Mass", "Volume", "CdA", "Ca"};
constexpr std::array<std::string_view, 12> kPointColumnsOlder = {
    "Node", "Type", "X", "Y", "Z", "M", "V", "FX", "FY", "FZ", "CdA", "CA"};

Layout point_layout(const std::vector<std::string_view>& columns) {
  if (column_index(columns, {"FX", "FY", "FZ"}) >= 0) return Layout::Older;
  return columns.size() == kPointColumnsOlder.size() ? Layout::Older : Layout::Current;
}

// The point kind an attachment word names (MoorDyn's words and their aliases).
PointKind attachment_kind(std::string_view word, int id, const SourceLocation& where) {
  for (const auto w : {"Fixed", "Fix", "Anchor"}) {
    if (iequals(word, w)) return PointKind::Fixed;
  }
  for (const auto w : {"Vessel", "Coupled", "Couple", "Cpld", "Fairlead", "Ves"}) {
    if (iequals(word, w)) return PointKind::Vessel;
  }
  for (const auto w : {"Free", "Connect", "Con"}) {
    if (iequals(word, w)) return PointKind::Free;
  }
  if (detail::istarts_with(word, "Turbine")) {
    throw InputError(where, fmt::format("point {}: attachment {}: FAST.Farm turbines are not "
                                        "supported (attach the point as Fixed, Vessel, Free or "
                                        "Body<n>)",
                                        id, detail::quoted(word)));
  }
  throw InputError(
      where, fmt::format("point {}: unknown attachment {} (expected Fixed, Vessel, Coupled or "
                         "Free; MoorDyn's older words Anchor, Fairlead and Connect are "
                         "accepted too)",
                         id, detail::quoted(word)));
}

std::vector<Point> read_points(const Section& section, const std::vector<Body>& bodies) {
  const Table table = read_table(section);
  if (table.rows.empty()) {
    throw InputError(section.where, fmt::format("section {} has no data rows", section.title));
  }
  const Layout layout = point_layout(table.columns);
  std::vector<Point> points;
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    const std::string_view* names =
        layout == Layout::Current ? kPointColumnsCurrent.data() : kPointColumnsOlder.data();
    const std::size_t expected =
        layout == Layout::Current ? kPointColumnsCurrent.size() : kPointColumnsOlder.size();
    if (f.size() != expected) {
      throw InputError(row.where, fmt::format("expected {} columns ({}), found {}", expected,
                                              join(names, names + expected), f.size()));
    }
    Point p;
    p.source = row.where;
    p.id = require_integer(f[0], row.where, names[0]);
    if (p.id <= 0) {
      throw InputError(
          row.where, fmt::format("column {}: point IDs must be positive, got {}", names[0], p.id));
    }
    for (const Point& other : points) {
      if (other.id == p.id) {
        throw InputError(row.where, fmt::format("point {} defined twice (first at {})", p.id,
                                                other.source.str()));
      }
    }
    std::string_view rest;
    if (const auto body = body_number(f[1], rest); body && rest.empty()) {
      // Body<n>: the point moves with the body, its coordinates in the body frame.
      p.body = body_index(bodies, *body);
      if (p.body < 0) {
        throw InputError(row.where, fmt::format("point {}: attachment {}: there is no body {} ({})",
                                                p.id, detail::quoted(f[1]), *body,
                                                bodies.empty() ? "the deck has no BODIES section"
                                                               : "the bodies section does not "
                                                                 "define it"));
      }
      p.kind = PointKind::Fixed;
    } else {
      p.kind = attachment_kind(f[1], p.id, row.where);
    }
    for (int k = 0; k < 3; ++k)
      p.position[k] = require_number(f[2 + k], row.where, names[2 + k]);
    p.mass = require_number(f[5], row.where, names[5]);
    p.volume = require_number(f[6], row.where, names[6]);
    std::size_t next = 7;
    if (layout == Layout::Older) {
      for (int k = 0; k < 3; ++k)
        p.external_force[k] = require_number(f[7 + k], row.where, names[7 + k]);
      next = 10;
    }
    p.drag_area = require_number(f[next], row.where, names[next]);
    p.added_mass = require_number(f[next + 1], row.where, names[next + 1]);
    p.validate();
    if (!(p.drag_area >= 0.0) || !(p.added_mass >= 0.0)) {
      throw InputError(row.where,
                       fmt::format("point {}: {} and {} must be non-negative, got {} and {}", p.id,
                                   names[next], names[next + 1], p.drag_area, p.added_mass));
    }
    points.push_back(std::move(p));
  }
  return points;
}

// --- LINES
// ----------------------------------------------------------------------------------------------------

constexpr std::array<std::string_view, 7> kLineColumnsCurrent = {
    "ID", "LineType", "AttachA", "AttachB", "UnstrLen", "NumSegs", "LineOutputs"};
constexpr std::array<std::string_view, 7> kLineColumnsOlder = {
    "Line", "LineType", "UnstrLen", "NumSegs", "NodeAnch", "NodeFair", "Flags/Outputs"};

// MoorDyn's LineOutputs letters (v2: positions, velocities, accelerations, water velocities, drag,
// tensions, damping, VIV force, curvature, strains, strain rates).
constexpr std::string_view kNodeOutputLetters = "pvaUDtcVKsd";

Layout line_layout(const Section& section, const std::vector<std::string_view>& columns) {
  // The current layout puts the two attachments before UnstrLen, the older one after NumSegs.
  const int length = column_index(columns, {"UnstrLen", "Length"});
  if (length == 2) return Layout::Older;
  if (length == 4) return Layout::Current;
  const int attach = column_index(columns, {"AttachA", "AttachAnch", "NodeAnch", "EndA"});
  if (attach == 2) return Layout::Current;
  if (attach == 4) return Layout::Older;
  // A header naming neither: the section name decides (LINE PROPERTIES is the older name).
  return iequals(section.title, "LINE PROPERTIES") ? Layout::Older : Layout::Current;
}

// R<n>A / R<n>B: the point standing for that rod end (made on first use, see Point::rod).
int rod_end_point(std::string_view token, std::vector<Point>& points, const std::vector<Rod>& rods,
                  int line_id, const SourceLocation& where, std::string_view column) {
  const char end = static_cast<char>(std::toupper(static_cast<unsigned char>(token.back())));
  const auto id = detail::to_integer(token.substr(1, token.size() - 2));
  if ((end != 'A' && end != 'B') || !id) {
    throw InputError(where, fmt::format("line {}: column {}: expected a point ID or a rod end "
                                        "R<n>A or R<n>B, got {}",
                                        line_id, column, detail::quoted(token)));
  }
  const auto rod =
      std::find_if(rods.begin(), rods.end(), [&](const Rod& r) { return r.id == *id; });
  if (rod == rods.end()) {
    throw InputError(where, fmt::format("line {}: column {}: {} names an end of rod {}, which {}",
                                        line_id, column, detail::quoted(token), *id,
                                        rods.empty() ? "does not exist (the deck has no RODS "
                                                       "section)"
                                                     : "the rods section does not define"));
  }
  const int rod_index = static_cast<int>(rod - rods.begin());
  const bool end_b = end == 'B';
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].rod == rod_index && points[i].rod_end_b == end_b) return static_cast<int>(i);
  }
  Point p;
  p.id = -(2 * rod->id + (end_b ? 1 : 0));
  p.kind = PointKind::Fixed;
  p.position = end_b ? rod->end_b : rod->end_a;
  p.rod = rod_index;
  p.rod_end_b = end_b;
  p.source = rod->source;
  points.push_back(p);
  return static_cast<int>(points.size()) - 1;
}

int attached_point(std::string_view token, std::vector<Point>& points, const std::vector<Rod>& rods,
                   int line_id, const SourceLocation& where, std::string_view column) {
  if (token.size() >= 3 && (token[0] == 'R' || token[0] == 'r') && token[1] >= '0' &&
      token[1] <= '9') {
    return rod_end_point(token, points, rods, line_id, where, column);
  }
  const auto id = detail::to_integer(token);
  if (!id) {
    throw InputError(where, fmt::format("line {}: column {}: expected a point ID, got {}", line_id,
                                        column, detail::quoted(token)));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].id == *id) return static_cast<int>(i);
  }
  throw InputError(where, fmt::format("line {}: column {}: unknown point {} (the points section "
                                      "does not define it)",
                                      line_id, column, *id));
}

std::string type_names(const std::vector<LineType>& types) {
  std::string out;
  for (const LineType& t : types)
    out += (out.empty() ? "'" : ", '") + t.name + "'";
  return out;
}

std::vector<Line> read_lines(const Section& section, const std::vector<LineType>& types,
                             std::vector<Point>& points, const std::vector<Rod>& rods) {
  const Table table = read_table(section);
  if (table.rows.empty()) {
    throw InputError(section.where, fmt::format("section {} has no data rows", section.title));
  }
  const Layout layout = line_layout(section, table.columns);
  const auto& names = layout == Layout::Current ? kLineColumnsCurrent : kLineColumnsOlder;
  // Positions of the columns in this layout.
  const std::size_t c_anchor = layout == Layout::Current ? 2 : 4;
  const std::size_t c_fairlead = c_anchor + 1;
  const std::size_t c_length = layout == Layout::Current ? 4 : 2;
  const std::size_t c_segments = c_length + 1;
  std::vector<Line> lines;
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    if (f.size() != names.size()) {
      throw InputError(row.where,
                       fmt::format("expected 7 columns ({}), found {}",
                                   join(names.data(), names.data() + names.size()), f.size()));
    }
    Line l;
    l.source = row.where;
    l.id = require_integer(f[0], row.where, names[0]);
    if (l.id <= 0) {
      throw InputError(row.where,
                       fmt::format("column {}: line IDs must be positive, got {}", names[0], l.id));
    }
    for (const Line& other : lines) {
      if (other.id == l.id) {
        throw InputError(row.where, fmt::format("line {} defined twice (first at {})", l.id,
                                                other.source.str()));
      }
    }
    const auto type =
        std::find_if(types.begin(), types.end(), [&](const LineType& t) { return t.name == f[1]; });
    if (type == types.end()) {
      throw InputError(row.where, fmt::format("line {}: unknown line type {} (the line types "
                                              "section defines {})",
                                              l.id, detail::quoted(f[1]), type_names(types)));
    }
    l.type = static_cast<int>(type - types.begin());
    l.anchor = attached_point(f[c_anchor], points, rods, l.id, row.where, names[c_anchor]);
    l.fairlead = attached_point(f[c_fairlead], points, rods, l.id, row.where, names[c_fairlead]);
    l.unstretched_length = require_number(f[c_length], row.where, names[c_length]);
    // An integer parse first, then Line::validate()'s bounds: a huge count is refused here, before
    // anything is sized by it.
    l.segments = require_integer(f[c_segments], row.where, names[c_segments]);
    const std::string_view outputs = f[6];
    if (outputs != "-") {
      for (const char c : outputs) {
        if (kNodeOutputLetters.find(c) == std::string_view::npos) {
          throw InputError(row.where,
                           fmt::format("line {}: column {}: unknown output letter {} in {} "
                                       "(MoorDyn's are p v a U D t c V K s d, or - for none)",
                                       l.id, names[6], detail::quoted(std::string_view(&c, 1)),
                                       detail::quoted(outputs)));
        }
      }
      if (outputs.find('V') != std::string_view::npos && !type->viv()) {
        throw InputError(row.where,
                         fmt::format("line {}: column {}: output 'V' is the VIV lift force, and "
                                     "line type '{}' has no lift coefficient Cl (its row at {} "
                                     "gives 0 or none)",
                                     l.id, names[6], type->name, type->source.str()));
      }
      l.node_outputs = std::string(outputs);
    }
    l.validate();
    lines.push_back(std::move(l));
  }
  return lines;
}

// --- LINE ENDS (moorsim): bending end conditions
// --------------------------------------------------------------------------------------------------

// Rows `Line End Condition DirX DirY DirZ`: End A or B, Condition pinned or clamped, the direction
// the clamped end's tangent points (from end A toward end B), "-" or omitted for a pinned end.
void read_line_ends(const Section& section, std::vector<Line>& lines) {
  const Table table = read_table(section);
  constexpr std::string_view columns[] = {"Line", "End", "Condition", "DirX", "DirY", "DirZ"};
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    if (f.size() != 3 && f.size() != 6) {
      throw InputError(row.where, fmt::format("expected 6 columns (Line End Condition DirX DirY "
                                              "DirZ; 3 for a pinned end), found {}",
                                              f.size()));
    }
    const int id = require_integer(f[0], row.where, columns[0]);
    const auto line =
        std::find_if(lines.begin(), lines.end(), [&](const Line& l) { return l.id == id; });
    if (line == lines.end()) {
      throw InputError(row.where, fmt::format("column Line: there is no line {}", id));
    }
    LineEnd* end = nullptr;
    if (iequals(f[1], "A")) {
      end = &line->end_a;
    } else if (iequals(f[1], "B")) {
      end = &line->end_b;
    } else {
      throw InputError(row.where,
                       fmt::format("column End: expected A or B, got {}", detail::quoted(f[1])));
    }
    if (end->source.line > 0) {
      throw InputError(row.where, fmt::format("line {} end {} given twice (first at {})", id, f[1],
                                              end->source.str()));
    }
    end->source = row.where;
    if (iequals(f[2], "pinned")) {
      end->condition = EndCondition::Pinned;
      continue;
    }
    if (!iequals(f[2], "clamped")) {
      throw InputError(row.where,
                       fmt::format("column Condition: expected pinned or clamped, got {}",
                                   detail::quoted(f[2])));
    }
    if (f.size() != 6) {
      throw InputError(row.where, "a clamped end needs its direction (DirX DirY DirZ)");
    }
    end->condition = EndCondition::Clamped;
    for (int k = 0; k < 3; ++k) {
      end->direction[k] = require_number(f[static_cast<std::size_t>(3 + k)], row.where,
                                         columns[static_cast<std::size_t>(3 + k)]);
    }
    if (!(end->direction.norm() > 0.0)) {
      throw InputError(row.where, "a clamped end's direction must not be zero");
    }
    end->direction.normalize();
  }
}

// --- FAILURE (MoorDyn v2): line failures
// --------------------------------------------------------------------------------------------------

// The point a FAILURE row's Node names: a point ID (P<n>, Point<n> or <n>) or a rod end (R<n>A,
// Rod<n>B), whose point the LINES section made when a line ends there.
int failure_point(std::string_view token, const System& system, const SourceLocation& where,
                  int id) {
  std::string t;
  for (const char c : token)
    t += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const auto strip = [&](std::string_view prefix) {
    if (t.size() > prefix.size() && t.starts_with(prefix) &&
        std::isdigit(static_cast<unsigned char>(t[prefix.size()])))
      t.erase(0, prefix.size());
  };
  const bool rod =
      (t.starts_with("ROD") || t.starts_with('R')) && (t.back() == 'A' || t.back() == 'B');
  if (rod) {
    strip("ROD");
    strip("R");
    const bool end_b = t.back() == 'B';
    const auto number = detail::to_integer(std::string_view(t).substr(0, t.size() - 1));
    const auto r = std::find_if(system.rods.begin(), system.rods.end(),
                                [&](const Rod& x) { return number && x.id == *number; });
    if (!number || r == system.rods.end()) {
      throw InputError(where, fmt::format("failure {}: column Node: {} names no rod end of the "
                                          "RODS section",
                                          id, detail::quoted(token)));
    }
    const int index = static_cast<int>(r - system.rods.begin());
    for (std::size_t i = 0; i < system.points.size(); ++i) {
      if (system.points[i].rod == index && system.points[i].rod_end_b == end_b)
        return static_cast<int>(i);
    }
    throw InputError(where, fmt::format("failure {}: column Node: no line ends at rod {} end {}",
                                        id, *number, end_b ? 'B' : 'A'));
  }
  strip("POINT");
  strip("P");
  const auto number = detail::to_integer(t);
  const int i = number ? system.point_index(*number) : -1;
  if (!number || *number < 0 || i < 0) {
    throw InputError(where, fmt::format("failure {}: column Node: {} names no point of the POINTS "
                                        "section (nor a rod end R<n>A or R<n>B)",
                                        id, detail::quoted(token)));
  }
  return i;
}

// Rows `FailureID Node Line(s) FailTime FailTen`: the lines a comma-separated list of line IDs
// (spaces after the commas allowed); a zero time or tension leaves that condition out. As MoorDyn,
// a row with neither, or one detaching every line of a free point, is ignored with a warning.
// The line IDs of fields [first, last) of a row, separated by commas ("1,2", "1, 2"; FAILURE and
// SYROPE IC), as indices into system.lines; `what` begins the message of a missing line.
std::vector<int> read_line_list(const std::vector<std::string_view>& f, std::size_t first,
                                std::size_t last, const System& system, const SourceLocation& where,
                                const std::string& what) {
  std::string list;
  for (std::size_t k = first; k < last; ++k)
    list += f[k];
  std::vector<int> out;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t comma = std::min(list.find(',', begin), list.size());
    const std::string_view token = std::string_view(list).substr(begin, comma - begin);
    const int line_id = require_integer(token, where, "Line(s)");
    const auto l = std::find_if(system.lines.begin(), system.lines.end(),
                                [&](const Line& x) { return x.id == line_id; });
    if (l == system.lines.end()) {
      throw InputError(where,
                       fmt::format("{}: column Line(s): there is no line {}", what, line_id));
    }
    out.push_back(static_cast<int>(l - system.lines.begin()));
    begin = comma + 1;
  }
  return out;
}

// --- SYROPE IC (MoorDyn v2): the SYROPE lines' initial largest and mean tensions
// --------------------------------------------------------------------------------------------------

void read_syrope_ic(const Section& section, System& system, std::vector<std::string>& warnings) {
  const Table table = read_table(section);
  bool any = false;
  for (const LineType& t : system.line_types)
    any = any || t.is_syrope();
  if (!any) {
    warnings.push_back(located(section.where,
                               "section SYROPE IC without a SYROPE line type: "
                               "ignored"));
    return;
  }
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    if (f.size() < 3) {
      throw InputError(
          row.where, fmt::format("expected 3 columns (Line(s) Tmax0 Tmean0), found {}", f.size()));
    }
    const double tmax = require_number(f[f.size() - 2], row.where, "Tmax0");
    const double tmean = require_number(f[f.size() - 1], row.where, "Tmean0");
    if (!(tmax >= 0.0) || !(tmean >= 0.0) || !std::isfinite(tmax) || !std::isfinite(tmean)) {
      throw InputError(row.where, fmt::format("SYROPE IC: Tmax0 and Tmean0 must be non-negative, "
                                              "got {} and {}",
                                              tmax, tmean));
    }
    for (const int index : read_line_list(f, 0, f.size() - 2, system, row.where, "SYROPE IC")) {
      Line& l = system.lines[static_cast<std::size_t>(index)];
      if (!system.line_types[static_cast<std::size_t>(l.type)].is_syrope()) {
        throw InputError(row.where,
                         fmt::format("SYROPE IC: line {} is not of a SYROPE line type", l.id));
      }
      l.syrope_max_tension = tmax;
      l.syrope_mean_tension = tmean;
    }
  }
}

std::vector<LineFailure> read_failures(const Section& section, const System& system,
                                       std::vector<std::string>& warnings) {
  const Table table = read_table(section);
  std::vector<LineFailure> out;
  for (const DataRow& row : table.rows) {
    const auto& f = row.fields;
    if (f.size() < 5) {
      throw InputError(row.where, fmt::format("expected 5 columns (FailureID Node Line(s) "
                                              "FailTime FailTen), found {}",
                                              f.size()));
    }
    LineFailure failure;
    failure.source = row.where;
    failure.id = require_integer(f[0], row.where, "FailureID");
    failure.point = failure_point(f[1], system, row.where, failure.id);
    failure.lines = read_line_list(f, 2, f.size() - 2, system, row.where,
                                   fmt::format("failure {}", failure.id));
    failure.time = require_number(f[f.size() - 2], row.where, "FailTime");
    failure.tension = require_number(f[f.size() - 1], row.where, "FailTen");
    if (failure.time == 0.0 && failure.tension == 0.0) {
      warnings.push_back(located(row.where, fmt::format("failure {} has neither a time nor a "
                                                        "tension: ignored, as MoorDyn does",
                                                        failure.id)));
      continue;
    }
    const Point& p = system.points[static_cast<std::size_t>(failure.point)];
    const auto ends = std::count_if(system.lines.begin(), system.lines.end(), [&](const Line& x) {
      return x.anchor == failure.point || x.fairlead == failure.point;
    });
    if (p.kind == PointKind::Free && ends == static_cast<long>(failure.lines.size())) {
      warnings.push_back(located(
          row.where, fmt::format("failure {} detaches every line of free point {}: ignored, as "
                                 "MoorDyn does",
                                 failure.id, p.id)));
      continue;
    }
    failure.validate();  // InputError at the row: a negative limit
    out.push_back(std::move(failure));
  }
  return out;
}

// --- OPTIONS
// --------------------------------------------------------------------------------------------------

enum class Target {
  TimeStep,
  SeabedStiffness,
  SeabedDamping,
  Depth,
  WaterDensity,
  Gravity,
  IcCheckInterval,
  IcMaxTime,
  IcDragScale,
  IcThreshold,
  OutputInterval,
  Scheme,
  Friction,  // kept in Deck::extra_options
  NoEffect,
  SeafloorFile,  // a path: the gridded seabed
  WaterKin,     // a path (or SEASTATE): MoorDyn-F's water kinematics (moorsim/water_kinematics.hpp)
  Bending,      // moorsim: 0 turns bending stiffness off
  IcGenerator,  // ICgenDynamic: 0 the static solver, 1 dynamic relaxation
};

struct OptionSpec {
  std::string_view name;  // MoorDyn's spelling (matched case-insensitively)
  Target target;
};

constexpr OptionSpec kOptions[] = {
    {"dtM", Target::TimeStep},
    {"kBot", Target::SeabedStiffness},
    {"kb", Target::SeabedStiffness},
    {"cBot", Target::SeabedDamping},
    {"cb", Target::SeabedDamping},
    {"WtrDpth", Target::Depth},
    {"depth", Target::Depth},
    {"WaterDepth", Target::Depth},
    {"WtrDnsty", Target::WaterDensity},
    {"rho", Target::WaterDensity},
    {"rhoW", Target::WaterDensity},
    {"g", Target::Gravity},
    {"gravity", Target::Gravity},
    {"dtIC", Target::IcCheckInterval},
    {"TmaxIC", Target::IcMaxTime},
    {"ICTmax", Target::IcMaxTime},  // MoorDyn v1
    {"CdScaleIC", Target::IcDragScale},
    {"ICDfac", Target::IcDragScale},  // MoorDyn v1
    {"threshIC", Target::IcThreshold},
    {"ICthresh", Target::IcThreshold},  // MoorDyn v1
    {"dtOut", Target::OutputInterval},
    {"tScheme", Target::Scheme},
    {"FrictionCoefficient", Target::Friction},
    {"FricDamp", Target::Friction},
    {"StatDynFricScale", Target::Friction},
    {"MU_KT", Target::Friction},  // MoorDyn-F
    {"MU_KA", Target::Friction},
    {"MC", Target::Friction},
    {"CV", Target::Friction},
    {"writeLog", Target::NoEffect},
    {"disableOutTime", Target::NoEffect},
    {"disableOutput", Target::NoEffect},
    {"CFL", Target::NoEffect},
    {"Echo", Target::NoEffect},
    {"WaterKin", Target::WaterKin},
    {"WaveKin", Target::NoEffect},
    {"dtWave", Target::NoEffect},
    {"waveKin_rampT", Target::NoEffect},
    {"Currents", Target::NoEffect},
    {"UnifyCurrentGrid", Target::NoEffect},
    {"WriteUnits", Target::NoEffect},
    {"inertialF", Target::NoEffect},
    {"inertialF_rampT", Target::NoEffect},
    {"SeafloorFile", Target::SeafloorFile},
    {"dtM0", Target::NoEffect},
    {"ICgenDynamic", Target::IcGenerator},
    {"Bending", Target::Bending},
    {"OutSwitch", Target::NoEffect},
};

const OptionSpec* find_option(std::string_view name) {
  for (const OptionSpec& o : kOptions) {
    if (iequals(o.name, name)) return &o;
  }
  return nullptr;
}

// The names of kOptions, for "did you mean" hints.
const std::vector<std::string>& option_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const OptionSpec& o : kOptions)
      out.emplace_back(o.name);
    return out;
  }();
  return names;
}

// MoorDyn's time schemes moorsim does not have (MoorDyn v2's list); GenAlpha is handled apart.
bool is_moordyn_scheme(std::string_view word) {
  for (const auto s : {"Euler", "LEuler", "Heun", "AB2", "AB3", "AB4", "LAB2", "LAB3", "LAB4"}) {
    if (iequals(word, s)) return true;
  }
  for (const auto s : {"BEuler", "Midpoint", "ACA", "Wilson"}) {
    const std::string_view prefix(s);
    if (!detail::istarts_with(word, prefix)) continue;
    const std::string_view rest = word.substr(prefix.size());
    if (std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return true;
  }
  return false;
}

struct EnvironmentSettings {
  std::optional<double> depth;
  std::optional<double> water_density;
  std::optional<double> gravity;
  std::optional<double> ic_generator;  // ICgenDynamic, applied once every option is read
  std::optional<WaveOptions> waves;    // moorsim's `waves ...` row, made once the depth is known
  SourceLocation waves_where;
  std::optional<std::string> water_kin;  // WaterKin's value (quotes removed), applied at the end
  SourceLocation water_kin_where;
};

// moorsim's compact sea-state row in OPTIONS (docs/user-guide.md, "Waves"):
//   waves regular H T [dir_deg [phase_deg]] [key=value ...]
//   waves jonswap Hs Tp gamma [dir_deg [seed]] [key=value ...]
//   waves pm Hs Tp [dir_deg [seed]] [key=value ...]
// keys: components, omega_min, omega_max, directions, spreading, kinematics_step (numbers),
// stretching (vertical, wheeler or none).
WaveOptions read_waves_row(const Row& row, const std::vector<std::string_view>& f) {
  const SourceLocation& where = row.where;
  if (f.size() < 2) {
    throw InputError(where, "waves: expected 'waves regular|jonswap|pm ...' (a kind after waves)");
  }
  WaveOptions o;
  int positional = 0;  // how many numbers the kind takes before its optional ones
  int optional = 0;
  if (iequals(f[1], "regular")) {
    o.kind = WaveKind::Regular;
    positional = 2;
    optional = 2;
  } else if (iequals(f[1], "jonswap")) {
    o.kind = WaveKind::Jonswap;
    positional = 3;
    optional = 2;
  } else if (iequals(f[1], "pm") || iequals(f[1], "pierson-moskowitz")) {
    o.kind = WaveKind::PiersonMoskowitz;
    positional = 2;
    optional = 2;
  } else {
    throw InputError(where, fmt::format("waves: unknown kind {} (regular, jonswap or pm)",
                                        detail::quoted(f[1])));
  }
  const auto number = [&](std::string_view token, std::string_view what) {
    double v = 0.0;
    const auto status = detail::parse_number(token, v);
    if (status != detail::NumberStatus::Ok) {
      throw InputError(where,
                       fmt::format("waves: {} must be a {}number, got {}", what,
                                   status == detail::NumberStatus::NotFinite ? "finite " : "",
                                   detail::quoted(token)));
    }
    return v;
  };
  std::vector<double> values;
  std::size_t k = 2;
  const char* const regular_names[] = {"height", "period", "direction", "phase"};
  const char* const jonswap_names[] = {"height (Hs)", "period (Tp)", "gamma", "direction", "seed"};
  const char* const pm_names[] = {"height (Hs)", "period (Tp)", "direction", "seed"};
  const char* const* names = o.kind == WaveKind::Regular   ? regular_names
                             : o.kind == WaveKind::Jonswap ? jonswap_names
                                                           : pm_names;
  for (; k < f.size() && f[k].find('=') == std::string_view::npos &&
         static_cast<int>(values.size()) < positional + optional;
       ++k)
    values.push_back(number(f[k], names[values.size()]));
  if (static_cast<int>(values.size()) < positional) {
    throw InputError(where, fmt::format("waves {}: expected {} numbers ({}...), got {}", f[1],
                                        positional, names[0], values.size()));
  }
  constexpr double deg = std::numbers::pi / 180.0;
  o.height = values[0];
  o.period = values[1];
  std::size_t next = 2;
  if (o.kind == WaveKind::Jonswap) o.gamma = values[next++];
  if (values.size() > next) o.direction = values[next++] * deg;
  if (values.size() > next) {
    const double v = values[next++];
    if (o.kind == WaveKind::Regular) {
      o.phase = v * deg;
    } else {
      if (!(v >= 0.0 && v < 1.8e19 && v == std::floor(v))) {
        throw InputError(where, fmt::format("waves: seed must be a non-negative integer, got {}",
                                            detail::quoted(f[k - 1])));
      }
      o.seed = static_cast<std::uint64_t>(v);
    }
  }
  for (; k < f.size(); ++k) {
    const std::string_view item = f[k];
    const auto eq = item.find('=');
    if (eq == std::string_view::npos) {
      throw InputError(where, fmt::format("waves: unexpected {} (settings after the numbers are "
                                          "key=value)",
                                          detail::quoted(item)));
    }
    const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    if (iequals(key, "stretching")) {
      if (iequals(value, "vertical")) {
        o.stretching = WaveStretching::Vertical;
      } else if (iequals(value, "wheeler")) {
        o.stretching = WaveStretching::Wheeler;
      } else if (iequals(value, "none")) {
        o.stretching = WaveStretching::None;
      } else {
        throw InputError(where, fmt::format("waves: stretching must be vertical, wheeler or none, "
                                            "got {}",
                                            detail::quoted(value)));
      }
      continue;
    }
    bool known = false;
    for (const char* name :
         {"components", "directions", "omega_min", "omega_max", "spreading", "kinematics_step"})
      known = known || iequals(key, name);
    if (!known) {
      throw InputError(where, fmt::format("waves: unknown setting {} (components, omega_min, "
                                          "omega_max, directions, spreading, stretching, "
                                          "kinematics_step)",
                                          detail::quoted(key)));
    }
    const double v = number(value, key);
    const auto integer = [&](int& into) {
      if (!(v >= 1.0 && v <= 1e6 && v == std::floor(v))) {
        throw InputError(where, fmt::format("waves: {} must be a positive integer, got {}", key,
                                            detail::quoted(value)));
      }
      into = static_cast<int>(v);
    };
    if (iequals(key, "components")) {
      integer(o.components);
    } else if (iequals(key, "directions")) {
      integer(o.directions);
    } else if (iequals(key, "omega_min")) {
      o.omega_min = v;
    } else if (iequals(key, "omega_max")) {
      o.omega_max = v;
    } else if (iequals(key, "spreading")) {
      o.spreading = v;
    } else {
      o.kinematics_step = v;
    }
  }
  try {
    o.validate();
  } catch (const InputError& e) {
    throw InputError(where, e.message());
  }
  return o;
}

void apply_option(const Row& row, std::string_view value, std::string_view name,
                  const OptionSpec& spec, Deck& deck, EnvironmentSettings& env) {
  const SourceLocation& where = row.where;
  std::vector<std::string>& warnings = deck.system.warnings;
  if (spec.target == Target::NoEffect) {
    warnings.push_back(
        located(where, fmt::format("option '{}' has no effect in moorsim (yet)", name)));
    return;
  }
  if (spec.target == Target::SeafloorFile) {
    namespace fs = std::filesystem;
    fs::path file{std::string(value)};
    if (file.string().size() >= 2 && file.string().front() == '"' && file.string().back() == '"') {
      file = file.string().substr(1, file.string().size() - 2);
    }
    if (file.is_relative()) file = fs::path(where.file).parent_path() / file;
    deck.system.environment.seabed_grid = read_seabed_grid(file.string());
    return;
  }
  if (spec.target == Target::WaterKin) {
    std::string v(value);
    if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
      v = v.substr(1, v.size() - 2);
    if (!v.empty() && !iequals(v, "SEASTATE") && std::none_of(v.begin(), v.end(), [](char c) {
          return std::isalpha(static_cast<unsigned char>(c)) != 0;
        })) {
      throw InputError(where, fmt::format("option '{}': expected a water-kinematics file name or "
                                          "SEASTATE, got {} (MoorDyn-F takes no number here)",
                                          name, detail::quoted(v)));
    }
    env.water_kin = v;
    env.water_kin_where = where;
    return;
  }
  if (spec.target == Target::Scheme) {
    if (iequals(value, "RK2")) {
      deck.dynamics.scheme = TimeScheme::RK2;
    } else if (iequals(value, "RK4")) {
      deck.dynamics.scheme = TimeScheme::RK4;
    } else if (detail::istarts_with(value, "GenAlpha")) {
      // GenAlpha, or GenAlpha<rho> with the spectral radius at infinite frequency, e.g.
      // GenAlpha0.8.
      deck.dynamics.scheme = TimeScheme::GenAlpha;
      const std::string_view suffix = value.substr(std::string_view("GenAlpha").size());
      if (!suffix.empty()) {
        double rho_inf = 0.0;
        if (detail::parse_number(suffix, rho_inf) != detail::NumberStatus::Ok || rho_inf < 0.0 ||
            rho_inf > 1.0) {
          throw InputError(where, fmt::format("option '{}': time scheme {}: the suffix must be "
                                              "GenAlpha's rho_infinity, a number in [0, 1]",
                                              name, detail::quoted(value)));
        }
        deck.dynamics.rho_infinity = rho_inf;
      }
    } else if (is_moordyn_scheme(value)) {
      // A scheme MoorDyn has and moorsim has not: run with MoorDyn's default and say so.
      deck.dynamics.scheme = TimeScheme::RK2;
      warnings.push_back(located(
          where, fmt::format("option '{}': MoorDyn's time scheme {} is not available in moorsim "
                             "(it supports RK2, RK4 and GenAlpha); using RK2",
                             name, detail::quoted(value))));
    } else {
      throw InputError(where, fmt::format("option '{}': unknown time scheme {} (moorsim supports "
                                          "RK2, RK4 and GenAlpha)",
                                          name, detail::quoted(value)));
    }
    return;
  }
  if (spec.target == Target::TimeStep && iequals(value, "auto")) {
    deck.dynamics.auto_time_step = true;  // as dtM 0
    return;
  }
  double v = 0.0;
  const auto status = detail::parse_number(value, v);
  if (status != detail::NumberStatus::Ok) {
    throw InputError(where, fmt::format("option '{}': expected a {}number, got {}", name,
                                        status == detail::NumberStatus::NotFinite ? "finite " : "",
                                        detail::quoted(value)));
  }
  const auto require = [&](bool ok, const char* constraint) {
    if (!ok) {
      throw InputError(where, fmt::format("option '{}' must be {}, got {}", name, constraint, v));
    }
  };
  DynamicsOptions& d = deck.dynamics;
  switch (spec.target) {
    case Target::TimeStep:
      d.set_mooring_step(v);  // 0: automatic steps
      break;
    case Target::SeabedStiffness:
      require(v >= 0.0, "non-negative");
      deck.system.environment.seabed_stiffness = v;
      break;
    case Target::SeabedDamping:
      require(v >= 0.0, "non-negative");
      deck.system.environment.seabed_damping = v;
      break;
    case Target::Depth:
      require(v > 0.0, "positive");
      env.depth = v;
      break;
    case Target::WaterDensity:
      require(v >= 0.0, "non-negative");
      env.water_density = v;
      break;
    case Target::Gravity:
      require(v > 0.0, "positive");
      env.gravity = v;
      break;
    case Target::IcCheckInterval:
      d.ic_check_interval = v;
      break;
    case Target::IcMaxTime:
      d.ic_max_time = v;
      // MoorDyn: TmaxIC = 0 skips the relaxation and starts from the initial shapes.
      d.initial_condition =
          v == 0.0 ? InitialCondition::Catenary : InitialCondition::DynamicRelaxation;
      break;
    case Target::IcDragScale:
      d.ic_drag_scale = v;
      break;
    case Target::IcThreshold:
      d.ic_threshold = v;
      break;
    case Target::OutputInterval:
      d.output_interval = v;
      break;
    case Target::Bending:
      require(v == 0.0 || v == 1.0, "0 or 1");
      d.bending = v != 0.0;
      break;
    case Target::IcGenerator:
      require(v == 0.0 || v == 1.0, "0 (static solver) or 1 (dynamic relaxation)");
      env.ic_generator = v;
      break;
    case Target::Friction: {
      // Seabed friction of the lumped-mass model (Environment::friction_*); FricDamp and CV
      // (MoorDyn's velocity regularisation) have no counterpart in moorsim's stick-slip law.
      deck.extra_options.emplace_back(std::string(spec.name), v);
      Environment& seabed = deck.system.environment;
      const std::string key(spec.name);
      if (key == "FrictionCoefficient") {
        seabed.friction_transverse = seabed.friction_axial = v;
      } else if (key == "MU_KT") {
        seabed.friction_transverse = v;
      } else if (key == "MU_KA") {
        seabed.friction_axial = v;
      } else if (key == "StatDynFricScale" || key == "MC") {
        seabed.friction_static_ratio = v;
      } else {
        warnings.push_back(located(
            where,
            fmt::format(
                "option '{}' has no effect in moorsim: sticking uses the seabed stiffness and "
                "damping (kBot, cBot)",
                name)));
      }
      const bool ratio = key == "StatDynFricScale" || key == "MC";
      if (v < 0.0 || (ratio && v < 1.0)) {
        throw InputError(
            where, fmt::format("option '{}' must be {}, got {}", name, ratio ? ">= 1" : ">= 0", v));
      }
      break;
    }
    case Target::Scheme:
    case Target::NoEffect:
    case Target::SeafloorFile:
    case Target::WaterKin:
      break;
  }
  try {
    d.validate();
  } catch (const InputError& e) {
    throw InputError(where, fmt::format("option '{}': {}", name, e.message()));
  }
}

// Reads "value name [comment]" rows. `strict`: a row that is not an option is an error (OPTIONS);
// otherwise (the preamble) only rows naming a known option are read and the rest is free text.
void read_options(const std::vector<Row>& rows, bool strict, Deck& deck, EnvironmentSettings& env) {
  std::vector<std::pair<std::string_view, SourceLocation>> given;  // canonical name, first row
  for (const Row& row : rows) {
    const std::string_view text = strict ? strip_comment(row.text) : row.text;
    const auto f = split_fields(text);
    if (f.empty()) continue;
    if (!strict && (f.size() < 2 || find_option(f[1]) == nullptr)) continue;
    if (strict && iequals(f[0], "waves")) {
      if (env.waves) {
        deck.system.warnings.push_back(
            located(row.where, fmt::format("waves given again (first at {}); the last row is used",
                                           env.waves_where.str())));
      }
      env.waves = read_waves_row(row, f);
      env.waves_where = row.where;
      continue;
    }
    if (f.size() < 2) {
      throw InputError(row.where,
                       fmt::format("expected an option row 'value name [comment]', found only {}",
                                   detail::quoted(f[0])));
    }
    const std::string_view value = f[0];
    const std::string_view name = f[1];
    const OptionSpec* spec = find_option(name);
    if (spec == nullptr) {
      // MoorDyn warns about an option it does not know and carries on; so does moorsim.
      deck.system.warnings.push_back(
          located(row.where, fmt::format("unknown option {} is ignored{}", detail::quoted(name),
                                         detail::did_you_mean(name, option_names()))));
      continue;
    }
    // Aliases share one setting: the first spelling in the table names it.
    const OptionSpec* canonical = spec;
    for (const OptionSpec& o : kOptions) {
      if (o.target == spec->target && o.target != Target::Friction &&
          o.target != Target::NoEffect) {
        canonical = &o;
        break;
      }
    }
    const std::string_view key =
        canonical->target == Target::Friction || canonical->target == Target::NoEffect
            ? spec->name
            : canonical->name;
    for (const auto& g : given) {
      if (g.first == key) {
        deck.system.warnings.push_back(located(
            row.where, fmt::format("option '{}' given again (first at {}); the last value is used",
                                   name, g.second.str())));
      }
    }
    given.emplace_back(key, row.where);
    apply_option(row, value, name, *spec, deck, env);
  }
}

// --- OUTPUTS
// --------------------------------------------------------------------------------------------------

struct ChannelName {
  ChannelObject object = ChannelObject::Point;
  int id = 0;
  int node = 0;
  ChannelQuantity quantity = ChannelQuantity::Tension;
};

bool take(std::string_view& s, std::string_view prefix) {
  if (s.substr(0, prefix.size()) != prefix) return false;
  s.remove_prefix(prefix.size());
  return true;
}

bool starts_with_digit(std::string_view s) {
  return !s.empty() && s.front() >= '0' && s.front() <= '9';
}

// The leading digits of `s` as an int (removed from `s`); nullopt when there are none or too many.
std::optional<int> take_number(std::string_view& s) {
  std::size_t n = 0;
  while (n < s.size() && s[n] >= '0' && s[n] <= '9')
    ++n;
  const auto v = n > 0 ? detail::to_integer(s.substr(0, n)) : std::nullopt;
  s.remove_prefix(n);
  return v;
}

std::optional<ChannelQuantity> quantity_of(std::string_view q) {
  using Q = ChannelQuantity;
  static constexpr std::pair<std::string_view, Q> table[] = {
      {"px", Q::PositionX},     {"py", Q::PositionY},     {"pz", Q::PositionZ},
      {"vx", Q::VelocityX},     {"vy", Q::VelocityY},     {"vz", Q::VelocityZ},
      {"ax", Q::AccelerationX}, {"ay", Q::AccelerationY}, {"az", Q::AccelerationZ},
      {"fx", Q::ForceX},        {"fy", Q::ForceY},        {"fz", Q::ForceZ},
      {"t", Q::Tension},        {"ten", Q::Tension},      {"m", Q::BendingMoment},
  };
  for (const auto& [name, quantity] : table) {
    if (q == name) return quantity;
  }
  return std::nullopt;
}

// The quantities of Body<n><q> and Rod<n><q> channels.
std::optional<ChannelQuantity> rigid_quantity_of(std::string_view q, bool body) {
  using Q = ChannelQuantity;
  static constexpr std::pair<std::string_view, Q> table[] = {
      {"rx", Q::RotationX},         {"ry", Q::RotationY},         {"rz", Q::RotationZ},
      {"rvx", Q::AngularVelocityX}, {"rvy", Q::AngularVelocityY}, {"rvz", Q::AngularVelocityZ},
      {"mx", Q::MomentX},           {"my", Q::MomentY},           {"mz", Q::MomentZ},
      {"sub", Q::Submerged},
  };
  for (const auto& [name, quantity] : table) {
    if (q != name) continue;
    if (body && quantity == Q::Submerged) return std::nullopt;
    if (!body && quantity == Q::RotationZ) return std::nullopt;  // a rod has no yaw of its own
    return quantity;
  }
  const auto plain = quantity_of(q);
  if (!plain || *plain == Q::Tension || *plain == Q::BendingMoment) return std::nullopt;
  return plain;
}

const char* unit_of(ChannelQuantity q) {
  using Q = ChannelQuantity;
  switch (q) {
    case Q::PositionX:
    case Q::PositionY:
    case Q::PositionZ:
      return "(m)";
    case Q::VelocityX:
    case Q::VelocityY:
    case Q::VelocityZ:
      return "(m/s)";
    case Q::AccelerationX:
    case Q::AccelerationY:
    case Q::AccelerationZ:
      return "(m/s^2)";
    case Q::ForceX:
    case Q::ForceY:
    case Q::ForceZ:
    case Q::Tension:
      return "(N)";
    case Q::BendingMoment:
    case Q::MomentX:
    case Q::MomentY:
    case Q::MomentZ:
      return "(Nm)";
    case Q::RotationX:
    case Q::RotationY:
    case Q::RotationZ:
      return "(deg)";
    case Q::AngularVelocityX:
    case Q::AngularVelocityY:
    case Q::AngularVelocityZ:
      return "(deg/s)";
    case Q::Submerged:
      return "(frac)";
    case Q::Detached:
      return "(-)";
  }
  return "";
}

constexpr std::string_view kChannelGrammar =
    "expected FairTen<n>, AnchTen<n>, Line<n>TenA, Line<n>TenB, L<n>N<k><q> or Line<n>N<k><q> "
    "(k a node number, A or B), or Con<n><q>, Connect<n><q>, Point<n><q> or P<n><q>, with q one of "
    "PX PY PZ VX VY VZ AX AY AZ FX FY FZ T (and M, the bending moment, for line nodes), or "
    "Body<n><q> and Rod<n><q> (q also RX RY RZ RVX RVY RVZ MX MY MZ, Sub for rods) and "
    "Rod<n>N<k><q>, or Fail<n> (the line ends FAILURE n has detached)";

// MoorDyn's channel grammar, case-insensitive. nullopt: not a channel name.
std::optional<ChannelName> parse_channel(std::string_view written,
                                         const SourceLocation& /*where*/) {
  const std::string lower = to_lower(written);
  std::string_view s = lower;
  ChannelName c;
  for (const auto& [prefix, node] :
       {std::pair<std::string_view, int>{"fairten", -1}, {"anchten", 0}}) {
    std::string_view rest = s;
    if (take(rest, prefix) && starts_with_digit(rest)) {
      const auto id = take_number(rest);
      if (!id || !rest.empty()) return std::nullopt;
      return ChannelName{ChannelObject::LineNode, *id, node, ChannelQuantity::Tension};
    }
  }
  for (const auto prefix : {"failure", "fail"}) {  // moorsim's failure channel
    std::string_view rest = s;
    if (take(rest, prefix) && starts_with_digit(rest)) {
      const auto id = take_number(rest);
      if (!id || !rest.empty()) return std::nullopt;
      return ChannelName{ChannelObject::Failure, *id, 0, ChannelQuantity::Detached};
    }
  }
  {
    std::string_view rest = s;
    if (take(rest, "body") && starts_with_digit(rest)) {
      const auto id = take_number(rest);
      const auto q = rigid_quantity_of(rest, true);
      if (!id || !q) return std::nullopt;
      return ChannelName{ChannelObject::Body, *id, 0, *q};
    }
    rest = s;
    if (take(rest, "rod") && starts_with_digit(rest)) {
      const auto id = take_number(rest);
      if (!id) return std::nullopt;
      if (take(rest, "n")) {
        int node = 0;
        if (take(rest, "a")) {
          node = 0;
        } else if (take(rest, "b")) {
          node = -1;
        } else {
          const auto k = take_number(rest);
          if (!k) return std::nullopt;
          node = *k;
        }
        const auto q = quantity_of(rest);
        if (!q || *q == ChannelQuantity::BendingMoment || *q == ChannelQuantity::Tension)
          return std::nullopt;
        return ChannelName{ChannelObject::RodNode, *id, node, *q};
      }
      const auto q = rigid_quantity_of(rest, false);
      if (!q) return std::nullopt;
      return ChannelName{ChannelObject::Rod, *id, 0, *q};
    }
  }
  for (const auto prefix : {"line", "l"}) {
    std::string_view rest = s;
    if (!take(rest, prefix) || !starts_with_digit(rest)) continue;
    const auto id = take_number(rest);
    if (!id) return std::nullopt;
    c.object = ChannelObject::LineNode;
    c.id = *id;
    if (rest == "tena" || rest == "tenb") {
      c.node = rest == "tena" ? 0 : -1;
      c.quantity = ChannelQuantity::Tension;
      return c;
    }
    if (!take(rest, "n")) return std::nullopt;
    if (take(rest, "a")) {
      c.node = 0;
    } else if (take(rest, "b")) {
      c.node = -1;
    } else {
      const auto node = take_number(rest);
      if (!node) return std::nullopt;
      c.node = *node;
    }
    const auto q = quantity_of(rest);
    if (!q) return std::nullopt;
    c.quantity = *q;
    return c;
  }
  for (const auto prefix : {"point", "connect", "con", "p"}) {
    std::string_view rest = s;
    if (!take(rest, prefix) || !starts_with_digit(rest)) continue;
    const auto id = take_number(rest);
    const auto q = quantity_of(rest);
    if (!id || !q || *q == ChannelQuantity::BendingMoment) return std::nullopt;
    return ChannelName{ChannelObject::Point, *id, 0, *q};
  }
  return std::nullopt;
}

OutputChannel resolve_channel(std::string_view written, const SourceLocation& where,
                              const System& system) {
  const auto parsed = parse_channel(written, where);
  if (!parsed) {
    throw InputError(where, fmt::format("unknown output channel {} ({})", detail::quoted(written),
                                        kChannelGrammar));
  }
  OutputChannel ch;
  ch.name = std::string(written);
  ch.unit = unit_of(parsed->quantity);
  ch.object = parsed->object;
  ch.id = parsed->id;
  ch.node = parsed->node;
  ch.quantity = parsed->quantity;
  ch.source = where;
  if (ch.object == ChannelObject::LineNode) {
    const auto line = std::find_if(system.lines.begin(), system.lines.end(),
                                   [&](const Line& l) { return l.id == ch.id; });
    if (line == system.lines.end()) {
      throw InputError(where, fmt::format("output channel {}: there is no line {}",
                                          detail::quoted(written), ch.id));
    }
    if (ch.node > line->segments) {
      throw InputError(where, fmt::format("output channel {}: line {} has nodes 0 to {}, not {}",
                                          detail::quoted(written), ch.id, line->segments, ch.node));
    }
  } else if (ch.object == ChannelObject::Failure) {
    if (std::none_of(system.failures.begin(), system.failures.end(),
                     [&](const LineFailure& f) { return f.id == ch.id; })) {
      throw InputError(where, fmt::format("output channel {}: there is no failure {} (in the "
                                          "FAILURE section, before OUTPUTS)",
                                          detail::quoted(written), ch.id));
    }
  } else if (ch.object == ChannelObject::Body) {
    if (body_index(system.bodies, ch.id) < 0) {
      throw InputError(where, fmt::format("output channel {}: there is no body {}",
                                          detail::quoted(written), ch.id));
    }
  } else if (ch.object == ChannelObject::Rod || ch.object == ChannelObject::RodNode) {
    const auto rod = std::find_if(system.rods.begin(), system.rods.end(),
                                  [&](const Rod& r) { return r.id == ch.id; });
    if (rod == system.rods.end()) {
      throw InputError(where, fmt::format("output channel {}: there is no rod {}",
                                          detail::quoted(written), ch.id));
    }
    if (ch.object == ChannelObject::RodNode && ch.node > rod->segments) {
      throw InputError(where, fmt::format("output channel {}: rod {} has nodes 0 to {}, not {}",
                                          detail::quoted(written), ch.id, rod->segments, ch.node));
    }
  } else if (system.point_index(ch.id) < 0) {
    throw InputError(where, fmt::format("output channel {}: there is no point {}",
                                        detail::quoted(written), ch.id));
  }
  return ch;
}

std::vector<OutputChannel> read_outputs(const Section& section, const System& system,
                                        std::vector<std::string>& warnings) {
  std::vector<OutputChannel> channels;
  bool ended = false;
  for (const Row& row : section.rows) {
    if (ended) {
      warnings.push_back(located(row.where, "text after END in the OUTPUTS section is ignored"));
      break;
    }
    // Names are separated by spaces or commas and may be quoted; outside quotes a word starting
    // with '-' begins a comment, so OpenFAST's OutList style '"FairTen1, FairTen2"  - comment'
    // works.
    const std::string_view row_text = strip_comment(row.text);
    std::string text;
    char open = 0;  // the open quote character, 0 outside quotes
    for (std::size_t k = 0; k < row_text.size(); ++k) {
      const char c = row_text[k];
      const bool word_start = text.empty() || text.back() == ' ' || text.back() == ',';
      if (open == 0 && c == '-' && word_start) break;
      if (open == 0 && (c == '"' || c == '\'')) {
        open = c;
        text += ' ';
      } else if (c == open) {
        open = 0;
        text += ' ';
      } else {
        text += (c == '\t' ? ' ' : c);
      }
    }
    if (open != 0) {
      throw InputError(row.where, fmt::format("unbalanced quote {} in the OUTPUTS row",
                                              detail::quoted(std::string_view(&open, 1))));
    }
    std::replace(text.begin(), text.end(), ',', ' ');
    for (const auto token : split_fields(text)) {
      if (iequals(token, "END")) {
        ended = true;
        break;
      }
      channels.push_back(resolve_channel(token, row.where, system));
    }
  }
  return channels;
}

// --- assembly
// -------------------------------------------------------------------------------------------------

// Index of the first data row of a table section (s.rows.size() when it has none): a table has a
// column-name row and a unit row (after MoorDyn-F v1's count row); anything numeric or beyond them
// is data.
std::size_t first_data_row(const Section& s) {
  std::size_t first = 0;
  if (!s.rows.empty() && is_count_row(split_fields(strip_comment(s.rows[0].text)))) first = 1;
  for (std::size_t i = first; i < s.rows.size(); ++i) {
    const auto fields = split_fields(strip_comment(s.rows[i].text));
    if (fields.empty()) continue;
    if (i >= first + 2 || has_number(fields)) return i;
  }
  return s.rows.size();
}

void refuse_unsupported(const Section& s) {
  const std::size_t i = first_data_row(s);
  if (i < s.rows.size()) {
    throw InputError(s.where, fmt::format("section {} is not supported yet (its data starts at "
                                          "line {})",
                                          s.title, s.rows[i].where.line));
  }
}

}  // namespace

namespace {

// MoorDyn-F's WaterKin option (moorsim/water_kinematics.hpp): a water-kinematics file beside the
// deck, or SEASTATE (everything from the SeaState file of ReadOptions::seastate). `waves_row`: the
// deck's own 'waves' row, if any (a second sea is refused).
void apply_water_kin(const std::string& value, const SourceLocation& where,
                     const SourceLocation& waves_row, const ReadOptions& options, Environment& e,
                     std::vector<std::string>& warnings) {
  const std::shared_ptr<const SeaState> before = e.waves;
  if (iequals(value, "SEASTATE")) {
    if (!options.seastate) {
      throw InputError(where,
                       "WaterKin SEASTATE takes the waves and current from a SeaState "
                       "file: run the deck through a MoorDyn driver file that names one "
                       "(SeaStateFile)");
    }
    apply_seastate(*options.seastate, where, e, warnings);
  } else {
    namespace fs = std::filesystem;
    fs::path file(value);
    if (file.is_relative()) file = fs::path(where.file).parent_path() / file;
    WaterKinFile w;
    try {
      w = read_water_kinematics(file.string());
    } catch (const InputError& err) {
      if (err.where().file != file.string() || err.where().line != 0) throw;
      throw InputError(where, fmt::format("WaterKin '{}': {}", value, err.message()));
    }
    apply_water_kinematics(w, options.seastate.get(), e, warnings);
  }
  if (before && e.waves != before) {
    throw InputError(waves_row, fmt::format("waves given twice: by this row and by WaterKin at {}",
                                            where.str()));
  }
}

}  // namespace

namespace {

// The dynamics settings a front end may set by their MoorDyn names (set_moordyn_option), with the
// setting each stands for in the library's messages (with_moordyn_names).
struct MoorDynSetting {
  std::string_view name;     // MoorDyn's spelling
  std::string_view setting;  // the library's name in its messages
  bool settable;             // dtOut is read only: the output interval belongs to the run
};
constexpr MoorDynSetting kMoorDynSettings[] = {
    {"dtM", "DynamicsOptions::time_step", true},
    {"TmaxIC", "DynamicsOptions::ic_max_time", true},
    {"dtIC", "DynamicsOptions::ic_check_interval", true},
    {"CdScaleIC", "DynamicsOptions::ic_drag_scale", true},
    {"threshIC", "DynamicsOptions::ic_threshold", true},
    {"dtOut", "DynamicsOptions::output_interval", false},
};

std::string moordyn_setting_names(bool settable_only) {
  std::string names;
  for (const MoorDynSetting& m : kMoorDynSettings) {
    if (settable_only && !m.settable) continue;
    names += names.empty() ? "" : ", ";
    names += m.name;
  }
  return names;
}

const MoorDynSetting& moordyn_setting(std::string_view name, bool to_set) {
  for (const MoorDynSetting& m : kMoorDynSettings) {
    if (iequals(name, m.name) && (m.settable || !to_set)) return m;
  }
  throw InputError(
      fmt::format("unknown dynamics option '{}' (known: {})", name, moordyn_setting_names(to_set)));
}

}  // namespace

void set_moordyn_option(DynamicsOptions& options, std::string_view name, double value) {
  const std::string_view setting = moordyn_setting(name, true).setting;
  if (setting == "DynamicsOptions::time_step") {
    options.set_mooring_step(value);
  } else if (setting == "DynamicsOptions::ic_max_time") {
    options.ic_max_time = value;
  } else if (setting == "DynamicsOptions::ic_check_interval") {
    options.ic_check_interval = value;
  } else if (setting == "DynamicsOptions::ic_drag_scale") {
    options.ic_drag_scale = value;
  } else {
    options.ic_threshold = value;
  }
}

double moordyn_option(const DynamicsOptions& o, std::string_view name) {
  const std::string_view setting = moordyn_setting(name, false).setting;
  if (setting == "DynamicsOptions::time_step") return o.auto_time_step ? 0.0 : o.time_step;
  if (setting == "DynamicsOptions::ic_max_time") return o.ic_max_time;
  if (setting == "DynamicsOptions::ic_check_interval") return o.ic_check_interval;
  if (setting == "DynamicsOptions::ic_drag_scale") return o.ic_drag_scale;
  if (setting == "DynamicsOptions::ic_threshold") return o.ic_threshold;
  return o.output_interval;
}

std::string with_moordyn_names(std::string text) {
  for (const MoorDynSetting& m : kMoorDynSettings) {
    for (std::size_t at = text.find(m.setting); at != std::string::npos;
         at = text.find(m.setting, at + m.name.size())) {
      text.replace(at, m.setting.size(), m.name);
    }
  }
  return text;
}

Deck parse_moordyn_deck(std::string_view text, const std::string& name,
                        const ReadOptions& options) {
  Deck deck;
  deck.format = "moordyn";
  std::vector<std::string>& warnings = deck.system.warnings;
  const SplitDeck split = split_sections(text, name);

  for (const Section& s : split.sections) {
    if (s.kind == Kind::Unsupported) refuse_unsupported(s);
    if (s.kind == Kind::Other && detail::icontains(s.title, "need this line")) {
      // MoorDyn's end-of-file line: what follows it is not read.
      if (!s.rows.empty()) {
        warnings.push_back(
            located(s.rows.front().where, "text after the 'need this line' line is ignored"));
      }
      continue;
    }
    if (s.kind == Kind::Other && !s.rows.empty()) {
      throw InputError(s.where, fmt::format("unknown section {} (a MoorDyn deck has sections {})",
                                            detail::quoted(s.title), kSectionList));
    }
  }
  for (const auto& [kind, title] :
       {std::pair{Kind::LineTypes, "LINE TYPES"}, std::pair{Kind::Points, "POINTS"},
        std::pair{Kind::Lines, "LINES"}}) {
    if (find_section(split, kind) == nullptr) {
      throw InputError(split.last_line,
                       fmt::format("missing section {} (a MoorDyn deck needs LINE TYPES, POINTS "
                                   "and LINES)",
                                   title));
    }
  }

  System& system = deck.system;
  system.line_types = read_line_types(*find_section(split, Kind::LineTypes), name, warnings);
  // Sections of bodies and rods without data rows (a header, or nothing) are ignored, as MoorDyn
  // ignores them.
  const auto with_data = [&](Kind kind) {
    const Section* s = find_section(split, kind);
    return s != nullptr && first_data_row(*s) < s->rows.size() ? s : nullptr;
  };
  if (const Section* s = with_data(Kind::RodTypes)) system.rod_types = read_rod_types(*s);
  if (const Section* s = with_data(Kind::Bodies)) system.bodies = read_bodies(*s);
  if (const Section* s = with_data(Kind::Rods)) {
    system.rods = read_rods(*s, system.rod_types, system.bodies);
  }
  if (const Section* s = with_data(Kind::ExternalLoads)) {
    system.body_loads = read_external_loads(*s, system.bodies);
  }
  system.points = read_points(*find_section(split, Kind::Points), system.bodies);
  system.lines =
      read_lines(*find_section(split, Kind::Lines), system.line_types, system.points, system.rods);
  if (const Section* ends = find_section(split, Kind::LineEnds))
    read_line_ends(*ends, system.lines);
  if (const Section* s = with_data(Kind::Failures))
    system.failures = read_failures(*s, system, warnings);
  if (const Section* s = with_data(Kind::SyropeIc)) read_syrope_ic(*s, system, warnings);

  EnvironmentSettings env;
  read_options(split.preamble, false, deck, env);
  const Section* options_section = find_section(split, Kind::Options);
  if (options_section != nullptr) read_options(options_section->rows, true, deck, env);
  // ICgenDynamic 0: MoorDyn's stationary solver, here the lumped-mass statics (unless TmaxIC 0
  // asked for no initial-condition phase at all).
  if (env.ic_generator && *env.ic_generator == 0.0 &&
      deck.dynamics.initial_condition != InitialCondition::Catenary) {
    deck.dynamics.initial_condition = InitialCondition::Static;
  }
  if (const Section* outputs = find_section(split, Kind::Outputs)) {
    deck.outputs = read_outputs(*outputs, system, warnings);
  }

  // Environment: the caller's values win over the deck's.
  Environment& e = system.environment;
  if (options.depth) {
    if (!std::isfinite(*options.depth) || !(*options.depth > 0.0)) {
      throw InputError(
          SourceLocation{name, 0},
          fmt::format("the water depth must be positive and finite, got {}", *options.depth));
    }
    e.depth = *options.depth;
  } else if (env.depth) {
    e.depth = *env.depth;
  } else {
    throw InputError(options_section != nullptr ? options_section->where : SourceLocation{name, 0},
                     "no water depth: give WtrDpth in OPTIONS or pass --depth");
  }
  e.gravity = options.gravity.value_or(env.gravity.value_or(e.gravity));
  e.water_density = options.water_density.value_or(env.water_density.value_or(e.water_density));
  if (!(e.gravity > 0.0) || !std::isfinite(e.gravity)) {
    throw InputError(SourceLocation{name, 0},
                     fmt::format("gravity must be positive and finite, got {}", e.gravity));
  }
  if (!(e.water_density >= 0.0) || !std::isfinite(e.water_density)) {
    throw InputError(
        SourceLocation{name, 0},
        fmt::format("water density must be non-negative and finite, got {}", e.water_density));
  }
  if (env.waves) {
    try {
      e.waves = std::make_shared<SeaState>(*env.waves, e.depth, e.gravity, e.water_density);
    } catch (const InputError& err) {
      throw InputError(env.waves_where, err.message());
    }
  }
  if (env.water_kin && !env.water_kin->empty())
    apply_water_kin(*env.water_kin, env.water_kin_where, env.waves_where, options, e, warnings);
  deck.dynamics.validate();
  system.validate();
  // A mass per length in t/m shows in no error: flag it with the reader's warnings.
  for (std::string& warning : line_type_warnings(system))
    system.warnings.push_back(std::move(warning));
  return deck;
}

Deck read_moordyn_deck(const std::string& path, const ReadOptions& options) {
  const std::string text = detail::read_text_file(path);
  return parse_moordyn_deck(text, path, options);
}

}  // namespace moorsim
