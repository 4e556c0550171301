#include "json.hpp"

#include <fmt/format.h>

#include <cassert>
#include <cmath>

namespace moorsim::cli {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 when the bytes there are not one
// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  char32_t code = 0;
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    code = lead & 0x1Fu;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    code = lead & 0x0Fu;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    code = lead & 0x07u;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    code = (code << 6) | (byte(i + k) & 0x3Fu);
  }
  if ((length == 3 && code < 0x800) || (length == 4 && code < 0x10000)) return 0;  // overlong
  if (code >= 0xD800 && code <= 0xDFFF) return 0;                                  // surrogate
  if (code > 0x10FFFF) return 0;
  return length;
}

}  // namespace

std::string JsonWriter::quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7F) {
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        } else if (c >= 0x80) {
          const std::size_t length = utf8_sequence_length(text, i);
          if (length == 0) {
            out += "\\ufffd";  // not UTF-8: replacement character
            ++i;
          } else {
            out.append(text.substr(i, length));
            i += length;
          }
          continue;
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
  return out;
}

std::string JsonWriter::number(double number) {
  if (!std::isfinite(number)) return "null";
  if (number == 0.0) return "0";  // also for -0.0: the sign of a zero carries no information here
  return fmt::format("{:.17g}", number);
}

void JsonWriter::newline_indent(std::size_t depth) {
  out_ += '\n';
  out_.append(2 * depth, ' ');
}

void JsonWriter::before_value() {
  if (stack_.empty()) {
    assert(out_.empty() && "a JSON document holds one value");
    return;
  }
  Frame& top = stack_.back();
  if (top.is_object) {
    assert(top.after_key && "an object member needs a key first");
    top.after_key = false;
    return;
  }
  if (!top.empty) out_ += top.inline_layout ? ", " : ",";
  if (!top.inline_layout) newline_indent(stack_.size());
  top.empty = false;
}

JsonWriter& JsonWriter::begin_object() {
  before_value();
  out_ += '{';
  stack_.push_back(Frame{.is_object = true});
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  assert(!stack_.empty() && stack_.back().is_object && !stack_.back().after_key);
  const bool empty = stack_.back().empty;
  stack_.pop_back();
  if (!empty) newline_indent(stack_.size());
  out_ += '}';
  return *this;
}

JsonWriter& JsonWriter::begin_array(bool inline_layout) {
  before_value();
  out_ += '[';
  stack_.push_back(Frame{.is_object = false, .inline_layout = inline_layout});
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  assert(!stack_.empty() && !stack_.back().is_object);
  const Frame frame = stack_.back();
  stack_.pop_back();
  if (!frame.empty && !frame.inline_layout) newline_indent(stack_.size());
  out_ += ']';
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  assert(!stack_.empty() && stack_.back().is_object && !stack_.back().after_key);
  Frame& top = stack_.back();
  if (!top.empty) out_ += ',';
  newline_indent(stack_.size());
  out_ += quote(name);
  out_ += ": ";
  top.empty = false;
  top.after_key = true;
  return *this;
}

JsonWriter& JsonWriter::value(double number) {
  before_value();
  out_ += JsonWriter::number(number);
  return *this;
}

JsonWriter& JsonWriter::value(std::int64_t number) {
  before_value();
  out_ += fmt::format("{}", number);
  return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
  before_value();
  out_ += flag ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
  before_value();
  out_ += quote(text);
  return *this;
}

JsonWriter& JsonWriter::null() {
  before_value();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::array(std::span<const double> numbers) {
  begin_array(/*inline_layout=*/true);
  for (const double x : numbers)
    value(x);
  return end_array();
}

}  // namespace moorsim::cli
