// The message of the InputError a call throws, for the tests that check messages.
#pragma once

#include <string>

#include "moorsim/error.hpp"

namespace moorsim::testing {

// Runs f and returns the message of the InputError it throws ("" if it throws none).
template <class F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace moorsim::testing
