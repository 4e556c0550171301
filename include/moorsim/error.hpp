// moorsim: error types thrown by the library.
//
// The library never prints, exits or aborts on bad input: it throws one of these. Input errors
// carry the file and line they come from; what() is then "file:line: message".
#pragma once

#include <stdexcept>
#include <string>

namespace moorsim {

/// Base of every exception moorsim throws.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Where a model item or an input error comes from. `line` is 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;

  /// "file:line", "file" or "" depending on what is known.
  std::string str() const {
    if (file.empty()) return line > 0 ? "line " + std::to_string(line) : std::string();
    return line > 0 ? file + ":" + std::to_string(line) : file;
  }
};

/// A malformed or inconsistent input (file, string or model value). what() is "file:line: message"
/// when the location is known.
class InputError : public Error {
 public:
  InputError(SourceLocation where, const std::string& message)
      : Error(where.str().empty() ? message : where.str() + ": " + message),
        where_(std::move(where)),
        message_(message) {}
  explicit InputError(const std::string& message) : InputError(SourceLocation{}, message) {}

  /// The location of the error (may be empty).
  const SourceLocation& where() const { return where_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// A solver could not produce a usable result (for example a non-finite state). Non-convergence of
/// an iterative solver is reported through its summary, not thrown.
class SolverError : public Error {
 public:
  explicit SolverError(const std::string& message) : Error(message) {}
};

}  // namespace moorsim
