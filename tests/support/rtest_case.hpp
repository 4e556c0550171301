// Test helper: a writable copy of an OpenFAST MoorDyn r-test case folder of
// ../shared/validation/rtest-moordyn (the driver writes its output beside itself), optionally with
// the deck's dtM and tScheme and the driver's dtC and TMax replaced.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/csv.hpp"
#include "support/pattern.hpp"

namespace moorsim::testing {

// Replaces the value before `keyword` in a row '<value> <keyword> ...'.
inline void replace_value(std::string& text, const std::string& keyword, const std::string& value,
                          const std::string& what) {
  const PatternMatch m = search_pattern(text, "([-+0-9.eE]+)([ \t]+" + keyword + "\\b)");
  ASSERT_TRUE(m) << what << ": no " << keyword;
  text.replace(m.positions[1], m.lengths[1], value);
}

struct CaseEdits {
  std::string dtm;     // the deck's dtM ("0": automatic steps); empty: as the deck gives it
  std::string scheme;  // a tScheme row inserted after dtM; empty: none
  std::string dtc;     // the driver files' dtC; empty: as they give it
  std::string tmax;    // the driver files' TMax; empty: as they give it
};

// A copy of case folder `name` in the temporary directory (`tag` tells copies apart), every file as
// it is except for `edits`.
inline std::filesystem::path rtest_case_copy(const std::string& name, const std::string& tag,
                                             const CaseEdits& edits = {}) {
  namespace fs = std::filesystem;
  const fs::path from = shared_path("validation/rtest-moordyn/" + name);
  const fs::path to = fs::temp_directory_path() / ("moorsim_" + tag + "_" + name);
  fs::remove_all(to);
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    if (e.path().extension() == ".dat" && s.find("dtM") != std::string::npos) {
      if (!edits.dtm.empty()) replace_value(s, "dtM", edits.dtm, name);
      if (!edits.scheme.empty()) {
        const std::size_t eol = s.find('\n', s.find("dtM"));
        s.insert(eol + 1, edits.scheme + "    tScheme\n");
      }
    }
    if (e.path().extension() == ".inp" && !edits.dtc.empty())
      replace_value(s, "dtC", edits.dtc, name);
    if (e.path().extension() == ".inp" && !edits.tmax.empty())
      replace_value(s, "TMax", edits.tmax, name);
    std::ofstream(to / e.path().filename(), std::ios::binary) << s;
  }
  return to;
}

}  // namespace moorsim::testing
