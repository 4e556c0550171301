#include "io/text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>

#include "moorsim/io.hpp"

namespace moorsim::detail {
namespace {

bool is_space(char c) {
  // One comparison for every printable character (the common case, inside a field).
  return static_cast<unsigned char>(c) <= ' ' &&
         (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n');
}

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

// A byte that has no place in a text deck. Bytes >= 0x80 are allowed (UTF-8, code pages).
bool is_binary_byte(unsigned char c) {
  if (c == '\t' || c == '\v' || c == '\f') return false;
  return c < 0x20 || c == 0x7f;
}

}  // namespace

std::vector<TextLine> split_lines(std::string_view text, const std::string& file) {
  constexpr std::string_view bom = "\xEF\xBB\xBF";
  if (text.substr(0, bom.size()) == bom) text.remove_prefix(bom.size());

  std::vector<TextLine> lines;
  std::size_t start = 0;
  int number = 1;
  const std::size_t n = text.size();
  while (start < n) {
    std::size_t end = start;
    // The common case in two vectorised passes: the next LF, and no control byte (CR, a tab,
    // binary data) before it; then the line ends there. Otherwise the loop below looks at each
    // byte.
    {
      const void* lf = std::memchr(text.data() + start, '\n', n - start);
      const std::size_t stop =
          lf == nullptr ? n : static_cast<std::size_t>(static_cast<const char*>(lf) - text.data());
      unsigned control = 0;
      for (std::size_t k = start; k < stop; ++k) {
        const auto c = static_cast<unsigned char>(text[k]);
        control |= static_cast<unsigned>(c < 0x20) | static_cast<unsigned>(c == 0x7f);
      }
      if (control == 0) end = stop;
    }
    while (end < n) {
      const auto c = static_cast<unsigned char>(text[end]);
      if (c >= 0x20 && c != 0x7f) {  // the common case first: printable ASCII or UTF-8
        ++end;
        continue;
      }
      if (c == '\n' || c == '\r') break;
      if (is_binary_byte(c)) {
        throw InputError(SourceLocation{file, number},
                         fmt::format("binary data (byte 0x{:02X} at column {}): not a text deck", c,
                                     end - start + 1));
      }
      ++end;
    }
    lines.push_back(TextLine{number, text.substr(start, end - start)});
    ++number;
    // One line ending: LF, CRLF or a lone CR.
    if (end < n && text[end] == '\r') {
      ++end;
      if (end < n && text[end] == '\n') ++end;
    } else if (end < n && text[end] == '\n') {
      ++end;
    }
    start = end;
  }
  return lines;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(
        SourceLocation{path, 0},
        fmt::format("cannot open file: {}", err != 0 ? std::strerror(err) : "unknown error"));
  }
  // A directory opens on Linux and then fails its first read, which libstdc++ reports by throwing
  // std::ios_base::failure from the stream buffer (found by fuzz_moordyn_deck: an EA column naming
  // "." as its tension-strain file).
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(SourceLocation{path, 0}, "cannot read file: it is a directory");
  }
  // A device (/dev/zero, a terminal) never ends or blocks: refused. Anything else is read up to a
  // limit far above any deck, grid or table (a pipe may be endless too).
  if (std::filesystem::is_character_file(path, ec) || std::filesystem::is_block_file(path, ec)) {
    throw InputError(SourceLocation{path, 0}, "cannot read file: it is a device, not a file");
  }
  constexpr std::size_t kLimit = std::size_t{512} << 20;  // 512 MiB
  std::string content;
  try {
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
      content.append(buffer, static_cast<std::size_t>(in.gcount()));
      if (content.size() > kLimit) {
        throw InputError(SourceLocation{path, 0}, "cannot read file: it is larger than 512 MiB");
      }
    }
  } catch (const std::ios_base::failure& e) {
    throw InputError(SourceLocation{path, 0}, fmt::format("cannot read file: {}", e.what()));
  }
  if (in.bad()) throw InputError(SourceLocation{path, 0}, "cannot read file");
  return content;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  fields.reserve(16);  // one allocation for a table's row rather than one per doubling
  split_fields(line, fields);
  return fields;
}

void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i]))
      ++i;
    const std::size_t begin = i;
    while (i < line.size() && !is_space(line[i]))
      ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_space(s.back()))
    s.remove_suffix(1);
  return s;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& names) {
  const std::string match = closest_name(word, names);
  return match.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", match);
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool istarts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && iequals(s.substr(0, prefix.size()), prefix);
}

bool icontains(std::string_view haystack, std::string_view needle) {
  if (needle.empty()) return true;
  for (std::size_t i = 0; i + needle.size() <= haystack.size(); ++i) {
    if (iequals(haystack.substr(i, needle.size()), needle)) return true;
  }
  return false;
}

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = lower(c);
  return out;
}

namespace {

// The common number of a table, [-]digits[.digits] with at most 19 digits, its digits as an integer
// m <= 2^53 and at most 22 after the point: then m and 10^f are doubles exactly and their quotient,
// rounded once, is the correctly rounded value that from_chars gives (Clinger's fast path), at a
// tenth of its cost. False for any other token, which from_chars then reads.
bool parse_plain_decimal(std::string_view token, double& value) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char* p = token.data();
  const char* const end = p + token.size();
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  const char* const first = p;
  std::uint64_t m = 0;  // wraps for more than 19 digits, which are refused below
  const auto digits_into_m = [&m, &p, end] {
    if constexpr (std::endian::native == std::endian::little) {
      // Eight digits at a time (fast_float's parse_eight_digits_unrolled): byte k of the word is
      // the k-th character.
      while (end - p >= 8) {
        std::uint64_t w = 0;
        std::memcpy(&w, p, 8);
        if (((w & 0xF0F0F0F0F0F0F0F0) | (((w + 0x0606060606060606) & 0xF0F0F0F0F0F0F0F0) >> 4)) !=
            0x3333333333333333)
          break;  // not eight digits
        w -= 0x3030303030303030;
        w = w * 10 + (w >> 8);  // pairs of digits
        constexpr std::uint64_t kMask = 0x000000FF000000FF, kMul1 = 0x000F424000000064,
                                kMul2 = 0x0000271000000001;
        w = (((w & kMask) * kMul1) + (((w >> 16) & kMask) * kMul2)) >> 32;
        m = 100000000 * m + (w & 0xFFFFFFFF);
        p += 8;
      }
    }
    while (p != end && static_cast<unsigned char>(*p - '0') <= 9)
      m = 10 * m + static_cast<unsigned char>(*p++ - '0');
  };
  digits_into_m();
  std::ptrdiff_t digits = p - first, fraction = 0;
  if (digits == 0) return false;
  if (p != end && *p == '.') {
    const char* const point = ++p;
    digits_into_m();
    fraction = p - point;
    if (fraction == 0) return false;
    digits += fraction;
  }
  if (p != end || digits > 19 || fraction > 22 || m > (std::uint64_t{1} << 53)) return false;
  const double v = static_cast<double>(m) / kPow10[fraction];
  value = negative ? -v : v;
  return true;
}

}  // namespace

NumberStatus parse_number(std::string_view token, double& value) {
  // from_chars accepts no leading '+'; allow exactly one before a digit or a point.
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (token.empty() || token.front() == '+' || token.front() == '-')
      return NumberStatus::NotNumber;
  }
  if (token.empty()) return NumberStatus::NotNumber;
  if (parse_plain_decimal(token, value)) return NumberStatus::Ok;
  // Only the characters of a decimal number: this rejects "inf", "nan", hex and Fortran "1.0D8" up
  // front, but remembers whether the token spelled a non-finite value so the message can say so.
  bool has_digit = false;
  for (char c : token) {
    if (static_cast<unsigned char>(c - '0') <= 9) {  // the common case first: a digit
      has_digit = true;
      continue;
    }
    if (c != '.' && c != 'e' && c != 'E' && c != '+' && c != '-') {
      std::string_view body = token;
      if (body.front() == '-') body.remove_prefix(1);
      if (iequals(body, "inf") || iequals(body, "infinity") || istarts_with(body, "nan")) {
        return NumberStatus::NotFinite;
      }
      return NumberStatus::NotNumber;
    }
  }
  if (!has_digit) return NumberStatus::NotNumber;
  double v = 0.0;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ptr != last) return NumberStatus::NotNumber;
  if (ec == std::errc::result_out_of_range) {
    // Overflow is not finite; underflow is a tiny number (0 or subnormal): take what strtod gives.
    const std::string copy(token);
    errno = 0;
    v = std::strtod(copy.c_str(), nullptr);
    if (!std::isfinite(v) || std::abs(v) == HUGE_VAL) return NumberStatus::NotFinite;
  } else if (ec != std::errc()) {
    return NumberStatus::NotNumber;
  }
  if (!std::isfinite(v)) return NumberStatus::NotFinite;
  value = v;
  return NumberStatus::Ok;
}

std::optional<double> to_number(std::string_view token) {
  double v = 0.0;
  if (parse_number(token, v) != NumberStatus::Ok) return std::nullopt;
  return v;
}

std::optional<int> to_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (token.empty() || token.front() == '-') return std::nullopt;
  }
  if (token.empty()) return std::nullopt;
  int v = 0;
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), last, v, 10);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return v;
}

std::string quoted(std::string_view token) {
  std::string out = "'";
  for (char ch : token) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c >= 0x7f) {
      out += fmt::format("\\x{:02X}", c);
    } else {
      out += ch;
    }
  }
  out += "'";
  return out;
}

double require_number(std::string_view token, const SourceLocation& where,
                      std::string_view column) {
  double v = 0.0;
  switch (parse_number(token, v)) {
    case NumberStatus::Ok:
      return v;
    case NumberStatus::NotFinite:
      throw InputError(
          where, fmt::format("column {}: expected a finite number, got {}", column, quoted(token)));
    case NumberStatus::NotNumber:
      break;
  }
  throw InputError(where,
                   fmt::format("column {}: expected a number, got {}", column, quoted(token)));
}

int require_integer(std::string_view token, const SourceLocation& where, std::string_view column) {
  if (const auto v = to_integer(token)) return *v;
  throw InputError(where,
                   fmt::format("column {}: expected an integer, got {}", column, quoted(token)));
}

std::string located(const SourceLocation& where, std::string_view message) {
  const std::string prefix = where.str();
  return prefix.empty() ? std::string(message) : fmt::format("{}: {}", prefix, message);
}

namespace {

// Section names as MoorDyn's readers (v2 C and F, v1 C and F) recognise them.
constexpr SectionName kSectionNames[] = {
    {"LINE TYPES", SectionKind::LineTypes},
    {"LINE DICTIONARY", SectionKind::LineTypes, true},
    {"POINTS", SectionKind::Points},
    {"POINT PROPERTIES", SectionKind::Points},
    {"CONNECTION PROPERTIES", SectionKind::Points},
    {"NODE PROPERTIES", SectionKind::Points, true},
    {"CONNECTIONS", SectionKind::Points},
    {"LINES", SectionKind::Lines},
    {"LINE PROPERTIES", SectionKind::Lines, true},
    // moorsim's bending end conditions (docs/user-guide.md).
    {"LINE ENDS", SectionKind::LineEnds},
    {"LINE END CONDITIONS", SectionKind::LineEnds},
    {"OPTIONS", SectionKind::Options},
    {"SOLVER OPTIONS", SectionKind::Options, true},
    {"OUTPUTS", SectionKind::Outputs},
    // Rigid bodies and rods (MoorDyn v2).
    {"ROD TYPES", SectionKind::RodTypes},
    {"ROD DICTIONARY", SectionKind::RodTypes},
    {"RODS", SectionKind::Rods},
    {"ROD PROPERTIES", SectionKind::Rods},
    {"ROD LIST", SectionKind::Rods},
    {"BODIES", SectionKind::Bodies},
    {"BODY PROPERTIES", SectionKind::Bodies},
    {"BODY LIST", SectionKind::Bodies},
    {"EXTERNAL LOADS", SectionKind::ExternalLoads},
    {"FAILURE", SectionKind::Failures},
    {"SYROPE IC", SectionKind::SyropeIc},
    // MoorDyn v2 sections moorsim does not model yet: refused when they hold data.
    {"CONTROL", SectionKind::Unsupported},
};

}  // namespace

std::span<const SectionName> section_names() {
  return kSectionNames;
}

const SectionName* classify_section(std::string_view title) {
  for (const SectionName& s : kSectionNames) {
    if (iequals(title, s.name)) return &s;
  }
  const SectionName* best = nullptr;
  for (const SectionName& s : kSectionNames) {
    if (icontains(title, s.name) && (best == nullptr || s.name.size() > best->name.size()))
      best = &s;
  }
  return best;
}

bool is_rule(std::string_view t) {
  return t.size() >= 2 && t[0] == '-' && t[1] == '-';
}

std::string rule_title(std::string_view line) {
  while (!line.empty() && (line.front() == '-' || line.front() == '=' || line.front() == ' ' ||
                           line.front() == '\t')) {
    line.remove_prefix(1);
  }
  while (!line.empty() && (line.back() == '-' || line.back() == '=' || line.back() == ' ' ||
                           line.back() == '\t' || line.back() == '\r')) {
    line.remove_suffix(1);
  }
  std::string out;
  for (const auto f : split_fields(line)) {
    if (!out.empty()) out += ' ';
    out += f;
  }
  return out;
}

bool has_letter(std::string_view s) {
  return std::any_of(s.begin(), s.end(),
                     [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); });
}

void write_whole_file(const std::string& path, std::string_view content) {
  const auto reason = [] {
    const int err = errno;
    return err != 0 ? std::string(std::strerror(err)) : std::string("unknown error");
  };
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(fmt::format("{}: cannot open for writing: {}", path, reason()));
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw Error(fmt::format("{}: write failed: {}", path, reason()));
}

}  // namespace moorsim::detail

namespace moorsim {

std::string closest_name(std::string_view word, const std::vector<std::string>& names) {
  // Edits a misspelling may have: 1 for short words, up to 2 for long ones.
  const std::size_t allowed = std::min<std::size_t>(2, std::max<std::size_t>(1, word.size() / 3));
  const auto same = [](char a, char b) { return detail::iequals({&a, 1}, {&b, 1}); };
  std::string best;
  std::size_t best_distance = allowed + 1;
  std::vector<std::size_t> d;  // (word.size() + 1) x (name.size() + 1), row-major
  for (const std::string& name : names) {
    // Optimal string alignment distance: insertions, deletions, substitutions and transpositions
    // of adjacent characters ("depht" is 1 from "depth").
    const std::size_t m = word.size(), n = name.size(), w = n + 1;
    d.assign((m + 1) * w, 0);
    for (std::size_t i = 0; i <= m; ++i)
      d[i * w] = i;
    for (std::size_t j = 0; j <= n; ++j)
      d[j] = j;
    for (std::size_t i = 1; i <= m; ++i) {
      for (std::size_t j = 1; j <= n; ++j) {
        const std::size_t cost = same(word[i - 1], name[j - 1]) ? 0 : 1;
        std::size_t v =
            std::min({d[(i - 1) * w + j] + 1, d[i * w + j - 1] + 1, d[(i - 1) * w + j - 1] + cost});
        if (i > 1 && j > 1 && same(word[i - 1], name[j - 2]) && same(word[i - 2], name[j - 1]))
          v = std::min(v, d[(i - 2) * w + j - 2] + 1);
        d[i * w + j] = v;
      }
    }
    const std::size_t distance = d[m * w + n];
    if (distance < best_distance && distance < word.size()) {
      best_distance = distance;
      best = name;
    }
  }
  return best;
}

}  // namespace moorsim
