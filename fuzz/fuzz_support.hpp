// moorsim fuzz targets: what every target shares.
//
// A target hands the fuzzer's bytes to one reader and, when the input is accepted, runs the cheap
// steps that follow a successful read (validation, a capped solve) so that those are fuzzed too.
// moorsim::Error (InputError for bad input, SolverError for a solve that fails) is the documented
// answer to a bad input and is swallowed; any other exception escapes and libFuzzer reports it as a
// crash, as it does sanitizer reports, hangs (-timeout) and excess memory (-rss_limit_mb).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "moorsim/error.hpp"

namespace moorsim::fuzz {

/// The fuzzer's bytes as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `body`, swallowing moorsim's own errors.
template <typename Body>
void run(Body&& body) {
  try {
    body();
  } catch (const moorsim::Error&) {
    // The documented answer to bad input.
  }
}

/// A file name for messages and relative paths, in a folder that does not exist, so that a deck
/// naming a tension-strain or seabed file finds nothing on disk.
inline const std::string kName = "/nonexistent-moorsim-fuzz/input.dat";

}  // namespace moorsim::fuzz
