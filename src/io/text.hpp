// moorsim io internals: text helpers shared by the deck readers.
//
// Everything here is strict on purpose: a number is a whole token ("1.0abc" is not 1.0), NaN and
// infinity are rejected, and a file with NUL bytes or other control characters is refused as
// binary. Bytes >= 0x80 (UTF-8 or a legacy code page such as Windows-1252) are passed through
// untouched: they may appear in names, header and unit rows (MAP decks write "(mˆ3)"), and a data
// column that holds them fails its number parse and is reported by name.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "moorsim/error.hpp"

namespace moorsim::detail {

/// One line of a text: its 1-based number and its content without the line ending.
struct TextLine {
  int number = 0;
  std::string_view text;
};

/// Splits `text` into lines. Accepts LF, CRLF and lone CR endings and drops a leading UTF-8
/// byte-order mark; there is no line-length limit. The views point into `text`. Throws InputError
/// at "file:line" when a line holds a NUL byte or a control character other than tab, vertical tab
/// and form feed (binary content).
std::vector<TextLine> split_lines(std::string_view text, const std::string& file);

/// Reads a whole file as bytes. Throws InputError(file) when it cannot be opened or read.
std::string read_text_file(const std::string& path);

/// Writes `content` to `path`, replacing the file. Throws Error naming the path and the system's
/// reason when it cannot be opened or written.
void write_whole_file(const std::string& path, std::string_view content);

/// The whitespace-separated fields of a line (space, tab, CR, vertical tab, form feed separate;
/// runs count as one).
std::vector<std::string_view> split_fields(std::string_view line);
/// The same into `fields` (cleared first; its storage reused).
void split_fields(std::string_view line, std::vector<std::string_view>& fields);

/// `s` without leading and trailing whitespace.
std::string_view trim(std::string_view s);

/// ASCII case-insensitive comparisons.
bool iequals(std::string_view a, std::string_view b);
bool icontains(std::string_view haystack, std::string_view needle);
bool istarts_with(std::string_view s, std::string_view prefix);

/// ASCII lower case.
std::string to_lower(std::string_view s);

/// Outcome of a strict number parse.
enum class NumberStatus {
  Ok,         ///< a finite number spanning the whole token
  NotNumber,  ///< not a number ("12.3x", "", "abc", "1.0D8")
  NotFinite,  ///< NaN, infinity or a value that overflows a double
};

/// Strict parse of a decimal floating-point token: an optional sign, digits with an optional point,
/// an optional exponent; nothing else. On Ok, `value` holds the number.
NumberStatus parse_number(std::string_view token, double& value);

/// The number in `token`, or std::nullopt unless parse_number() says Ok.
std::optional<double> to_number(std::string_view token);

/// Strict parse of a decimal integer token (optional sign, digits only, fits in an int).
std::optional<int> to_integer(std::string_view token);

/// `token` in single quotes for a message, with bytes outside printable ASCII written as \xNN.
std::string quoted(std::string_view token);

/// The finite number in `token`. Throws InputError(where, "column <column>: expected a number, got
/// '<token>'"), or "... expected a finite number ..." for NaN and infinity.
double require_number(std::string_view token, const SourceLocation& where, std::string_view column);

/// The integer in `token`. Throws InputError(where, "column <column>: expected an integer, got
/// '<token>'").
int require_integer(std::string_view token, const SourceLocation& where, std::string_view column);

/// " (did you mean 'NAME'?)" with the closest_name() of `word` among `names`, or "" when none is
/// close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& names);

/// "file:line: message" (or "file: message" when the line is unknown), the form of
/// System::warnings.
std::string located(const SourceLocation& where, std::string_view message);

/// What a section of a deck holds (the MoorDyn reader's view; MAP's four sections are LineTypes,
/// Points, Lines and Options).
enum class SectionKind {
  LineTypes,
  Points,
  Lines,
  LineEnds,
  Options,
  Outputs,
  RodTypes,
  Rods,
  Bodies,
  ExternalLoads,
  Failures,
  SyropeIc,
  Unsupported,
  Other
};

/// A section name a deck reader recognises.
struct SectionName {
  std::string_view name;
  SectionKind kind;
  bool map = false;  ///< one of MAP's four section names (which MoorDyn's older layout shares)
};

/// The section names of MoorDyn's readers (v2 and v1, C and F: LINE TYPES, LINE DICTIONARY,
/// POINTS, NODE PROPERTIES, LINES, LINE PROPERTIES, OPTIONS, SOLVER OPTIONS, OUTPUTS, RODS,
/// BODIES, ...) and moorsim's LINE ENDS; SectionName::map marks MAP's LINE DICTIONARY, NODE
/// PROPERTIES, LINE PROPERTIES and SOLVER OPTIONS.
std::span<const SectionName> section_names();

/// The section a section title names: an exact match first, else the longest known name it
/// contains ("SOLVER OPTIONS---" is SOLVER OPTIONS, not OPTIONS); nullptr for none.
const SectionName* classify_section(std::string_view title);

/// True for a rule line (its trimmed text starts with "--"), the line that opens a section.
bool is_rule(std::string_view trimmed);

/// The words of a rule line without its dashes, single-spaced: "---- LINE  TYPES ---" is
/// "LINE TYPES".
std::string rule_title(std::string_view line);

/// True when `s` holds an ASCII letter (a rule line with none is a separator, not a section).
bool has_letter(std::string_view s);

}  // namespace moorsim::detail
