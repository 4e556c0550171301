// parse_deck and read_deck: recognise a deck's format from its section names
// (detect_deck_format) and hand it to the matching reader; the default output channels of a deck
// and MoorDyn's spelling of channel names.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/text.hpp"
#include "moorsim/io.hpp"

namespace moorsim {
namespace {

using detail::iequals;
using detail::SectionKind;

// A section line of the deck: the name it was recognised as (or its own words) and where.
struct FoundSection {
  std::string title;
  int line = 0;
  const detail::SectionName* known = nullptr;
};

std::string sections_found(const std::vector<FoundSection>& found) {
  if (found.empty()) return "no section lines ('--- NAME ---') found";
  std::string out = "sections found: ";
  for (std::size_t k = 0; k < found.size(); ++k) {
    if (k > 0) out += ", ";
    const FoundSection& f = found[k];
    out +=
        fmt::format("{} (line {})", f.known != nullptr ? f.title : detail::quoted(f.title), f.line);
  }
  return out;
}

// A field of a header row, case-insensitive.
bool has_column(std::string_view row, std::string_view column) {
  const auto fields = detail::split_fields(row);
  return std::any_of(fields.begin(), fields.end(),
                     [&](std::string_view f) { return iequals(f, column); });
}

}  // namespace

std::optional<DeckFormat> deck_format_from_name(std::string_view name) {
  if (iequals(name, "auto")) return DeckFormat::Auto;
  if (iequals(name, "map")) return DeckFormat::Map;
  if (iequals(name, "moordyn")) return DeckFormat::MoorDyn;
  return std::nullopt;
}

DeckFormat detect_deck_format(std::string_view text, const std::string& name) {
  // Refuse binary and empty texts with their own message before looking for a format.
  const auto lines = detail::split_lines(text, name);
  const bool empty = std::all_of(lines.begin(), lines.end(), [](const detail::TextLine& l) {
    return detail::trim(l.text).empty();
  });
  if (empty) throw InputError(SourceLocation{name, 1}, "the deck is empty");

  std::vector<FoundSection> found;
  // Column-name cues, for decks whose section names are all MAP's (and MoorDyn's older layout's):
  // the line of the first MAP-only column (CB in the line dictionary) and of the first MoorDyn-only
  // one (Can or Cat there, CdA in the node table), 0 for none.
  int map_column = 0, moordyn_column = 0;
  int moordyn_title = 0;                       // a line among the first five naming MoorDyn
  SectionKind header_of = SectionKind::Other;  // the table whose first rows come next
  bool header_map_name = false;                // ... and whether MAP names it so
  int header_rows = 0;
  for (const detail::TextLine& line : lines) {
    const std::string_view t = detail::trim(line.text);
    if (t.empty()) continue;
    if (line.number <= 5 && moordyn_title == 0 && detail::icontains(t, "moordyn"))
      moordyn_title = line.number;
    const bool rule = detail::is_rule(t);
    const std::string title = detail::rule_title(t);
    const detail::SectionName* known = detail::classify_section(title);
    // MAP also opens a section with its bare name on a line of its own.
    const bool bare_map_name =
        !rule && known != nullptr && known->map && iequals(title, known->name);
    if (!rule && !bare_map_name) {
      if (header_rows == 0) continue;
      // The first two rows of a table: an optional count row, then the column names.
      --header_rows;
      if (header_of == SectionKind::LineTypes) {
        // CB is MAP's only under a MAP name: in a LINE TYPES table it is the seabed-friction
        // column that moorsim's deck writer adds (write_moordyn_deck).
        if (map_column == 0 && header_map_name && has_column(t, "CB")) map_column = line.number;
        if (moordyn_column == 0 && (has_column(t, "Can") || has_column(t, "Cat")))
          moordyn_column = line.number;
      } else if (header_of == SectionKind::Points) {
        if (moordyn_column == 0 && has_column(t, "CdA")) moordyn_column = line.number;
      }
      continue;
    }
    if (!detail::has_letter(title)) {
      header_rows = 0;
      continue;
    }
    found.push_back({known != nullptr ? std::string(known->name) : title, line.number, known});
    header_of = known != nullptr ? known->kind : SectionKind::Other;
    header_map_name = known != nullptr && known->map;
    header_rows = 2;
  }

  const auto mixed = [&](int line, const std::string& what) {
    return InputError(SourceLocation{name, line},
                      fmt::format("the deck mixes the MAP and MoorDyn layouts: {}; {}", what,
                                  sections_found(found)));
  };
  // One table under a MAP name and a MoorDyn name (NODE PROPERTIES and POINTS, ...).
  for (const SectionKind kind :
       {SectionKind::LineTypes, SectionKind::Points, SectionKind::Lines, SectionKind::Options}) {
    const FoundSection* map_name = nullptr;
    const FoundSection* moordyn_name = nullptr;
    for (const FoundSection& f : found) {
      if (f.known == nullptr || f.known->kind != kind) continue;
      const FoundSection*& first = f.known->map ? map_name : moordyn_name;
      if (first == nullptr) first = &f;
    }
    if (map_name != nullptr && moordyn_name != nullptr) {
      throw mixed(
          std::max(map_name->line, moordyn_name->line),
          fmt::format("MAP's section {} (line {}) and MoorDyn's {} (line {}) name the same "
                      "table",
                      map_name->title, map_name->line, moordyn_name->title, moordyn_name->line));
    }
  }
  const auto moordyn_only = std::find_if(found.begin(), found.end(), [](const FoundSection& f) {
    return f.known != nullptr && !f.known->map;
  });
  const bool map_named = std::any_of(found.begin(), found.end(), [](const FoundSection& f) {
    return f.known != nullptr && f.known->map;
  });
  if (moordyn_only != found.end()) {
    if (map_column != 0) {
      throw mixed(std::max(map_column, moordyn_only->line),
                  fmt::format("MAP's line-dictionary columns (CB, line {}) with MoorDyn's section "
                              "{} (line {})",
                              map_column, moordyn_only->title, moordyn_only->line));
    }
    return DeckFormat::MoorDyn;
  }
  if (map_named) {
    if (map_column != 0 && moordyn_column != 0) {
      throw mixed(
          std::max(map_column, moordyn_column),
          fmt::format("MAP's line-dictionary columns (CB, line {}) with MoorDyn's (line {})",
                      map_column, moordyn_column));
    }
    if (moordyn_column != 0) return DeckFormat::MoorDyn;
    if (map_column != 0) return DeckFormat::Map;
    return moordyn_title != 0 ? DeckFormat::MoorDyn : DeckFormat::Map;
  }
  if (moordyn_title != 0) return DeckFormat::MoorDyn;  // its reader names what is missing
  throw InputError(
      SourceLocation{name, 0},
      fmt::format("unrecognised deck format: expected a MAP deck (sections LINE DICTIONARY, NODE "
                  "PROPERTIES, LINE PROPERTIES, SOLVER OPTIONS) or a MoorDyn deck (sections LINE "
                  "TYPES, POINTS, LINES, OPTIONS); {}",
                  sections_found(found)));
}

Deck parse_deck(std::string_view text, const std::string& name, DeckFormat format,
                const ReadOptions& options) {
  if (format == DeckFormat::Auto) format = detect_deck_format(text, name);
  return format == DeckFormat::Map ? parse_map_deck(text, name, options)
                                   : parse_moordyn_deck(text, name, options);
}

Deck read_deck(const std::string& path, DeckFormat format, const ReadOptions& options) {
  return parse_deck(detail::read_text_file(path), path, format, options);
}

Deck read_deck(const std::string& path, const ReadOptions& options) {
  return read_deck(path, DeckFormat::Auto, options);
}

std::vector<OutputChannel> output_channels(const Deck& deck) {
  if (!deck.outputs.empty()) return deck.outputs;
  std::vector<OutputChannel> out;
  for (const Line& l : deck.system.lines) {
    OutputChannel c;
    c.object = ChannelObject::LineNode;
    c.id = l.id;
    c.quantity = ChannelQuantity::Tension;
    c.unit = "(N)";
    c.node = -1;
    c.name = fmt::format("FAIRTEN{}", l.id);
    out.push_back(c);
    c.node = 0;
    c.name = fmt::format("ANCHTEN{}", l.id);
    out.push_back(c);
  }
  return out;
}

std::string channel_header_name(const std::string& name) {
  std::string up;
  up.reserve(name.size());
  for (const char c : name)
    up += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const std::string_view prefix : {"CONNECT", "POINT", "CON"}) {
    if (up.starts_with(prefix) && up.size() > prefix.size() &&
        std::isdigit(static_cast<unsigned char>(up[prefix.size()]))) {
      return std::string("P").append(up, prefix.size(), std::string::npos);
    }
  }
  return up;
}

}  // namespace moorsim
