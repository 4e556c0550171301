// moorsim CLI: a small streaming JSON writer (RFC 8259), for the tool's --json output.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace moorsim::cli {

/// Writes one JSON document into a string, pretty-printed with two-space indentation. Objects
/// always put one member per line; an array begun with `inline_layout = true` keeps its elements on
/// one line (for short vectors).
///
/// Numbers are written with 17 significant digits ("%.17g", enough to round-trip a double);
/// non-finite numbers are written as null, -0 as 0. Strings are escaped; bytes that are not valid
/// UTF-8 become U+FFFD.
///
/// Misuse (a value where a key is expected, unbalanced end_*) is a programming error checked by
/// assertions.
class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array(bool inline_layout = false);
  JsonWriter& end_array();

  /// The key of the next member of the current object.
  JsonWriter& key(std::string_view name);

  JsonWriter& value(double number);
  JsonWriter& value(std::int64_t number);
  JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& null();

  /// An inline array of numbers.
  JsonWriter& array(std::span<const double> numbers);

  /// The document so far (complete once every object and array is closed).
  const std::string& str() const { return out_; }

  /// `text` as a JSON string literal, quotes included.
  static std::string quote(std::string_view text);
  /// `number` as a JSON number ("%.17g"; "0" for both zeros), or "null" when it is not finite.
  static std::string number(double number);

 private:
  struct Frame {
    bool is_object = false;
    bool inline_layout = false;
    bool empty = true;
    bool after_key = false;  // objects: a key was written, its value comes next
  };

  void before_value();
  void newline_indent(std::size_t depth);

  std::string out_;
  std::vector<Frame> stack_;
};

}  // namespace moorsim::cli
