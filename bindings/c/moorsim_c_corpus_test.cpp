// The malformed-input corpus of tests/data/*/malformed (MAP and MoorDyn decks) through the C API:
// each gives MOORSIM_ERROR_INPUT from moorsim_system_create_from_file or moorsim_statics_solve,
// with moorsim_last_error() reading "file:line: message" at the line its folder's README.md names
// (as the CLI reports them, tests/cli/test_cli_corpus.py).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <vector>
#include "support/paths.hpp"

#include "moorsim/moorsim.h"
#include "support/pattern.hpp"

namespace {

namespace fs = std::filesystem;

std::map<std::string, int> expected_lines(const fs::path& readme) {
  std::map<std::string, int> table;
  std::ifstream in(readme);
  std::string row;
  while (std::getline(in, row)) {
    const moorsim::testing::PatternMatch m =
        moorsim::testing::search_pattern(row, R"(^\|\s*`([^`]+)`\s*\|\s*(\d+)\s*\|)");
    if (m) table[m[1]] = std::stoi(m[2]);
  }
  return table;
}

TEST(CApiCorpus, EveryMalformedDeckGivesAnInputErrorWithFileAndLine) {
  const fs::path data = fs::path(moorsim::testing::source_dir()) / "tests" / "data";
  int decks = 0;
  for (const char* folder : {"map/malformed", "moordyn/malformed"}) {
    const fs::path dir = data / folder;
    const auto lines = expected_lines(dir / "README.md");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && e.path().extension() == ".dat") files.push_back(e.path());
    }
    for (const fs::path& path : files) {
      ++decks;
      const bool map = std::string(folder).starts_with("map");
      const std::string name = path.filename().string();
      const double depth = map && !name.starts_with("depth_without") ? 320.0 : std::nan("");
      moorsim_system* sys = nullptr;
      int status = moorsim_system_create_from_file(path.c_str(), depth, &sys);
      if (status == MOORSIM_OK) {
        const double offset[6] = {0, 0, 0, 0, 0, 0};
        status = moorsim_statics_solve(sys, offset);  // what the CLI's statics does after reading
        moorsim_system_destroy(sys);
      }
      EXPECT_EQ(status, MOORSIM_ERROR_INPUT) << name << ": " << moorsim_last_error();
      const std::string message = moorsim_last_error();
      const moorsim::testing::PatternMatch m =
          moorsim::testing::search_pattern(message, R"(^(?:moorsim_\w+: )?(.+?):(\d+): \S)");
      ASSERT_TRUE(m) << message;
      const fs::path file = m[1];
      EXPECT_TRUE(file == path || file.parent_path().parent_path() == path.parent_path())
          << message;
      const auto expected = lines.find(name);
      if (expected != lines.end()) {
        EXPECT_EQ(std::stoi(m[2]), expected->second) << message;
      }
    }
  }
  EXPECT_GE(decks, 60);
}

}  // namespace
