// The defects the fuzz targets found (fuzz/regressions/, docs/reliability.md), each checked for the
// InputError it now gives. fuzz_replay_<target> replays the same files through the fuzz targets.
#include <gtest/gtest.h>

#include <string>

#include "io/text.hpp"
#include "moorsim/io.hpp"
#include "support/csv.hpp"
#include "support/pattern.hpp"

namespace moorsim {
namespace {

const std::string kRegressions = moorsim::testing::source_path("fuzz/regressions");

template <typename Read>
std::string input_error(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// EA naming a directory: reading it threw std::ios_base::failure out of the reader (a crash of
// the CLI with exit 1, "internal error").
TEST(FuzzFindings, TensionCurveNamingADirectory) {
  const std::string deck = kRegressions + "/fuzz_moordyn_deck/ea_names_a_directory.dat";
  const std::string message = input_error([&] { read_deck(deck); });
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      message,
      "ea_names_a_directory\\.dat:6: line type 'main': column EA: '\\.' is "
      "not a number, and reading it as a tension-strain file failed: .*"
      "directory"))
      << message;
  EXPECT_NE(input_error([] { detail::read_text_file("/"); }).find("is a directory"),
            std::string::npos);
}

// A file name that never ends (found by review of the same reader): a device such as /dev/zero
// would be read until memory ran out. Devices are refused; other files are read up to 512 MiB.
TEST(FuzzFindings, ADeviceIsNotReadForever) {
  EXPECT_EQ(input_error([] { detail::read_text_file("/dev/zero"); }),
            "/dev/zero: cannot read file: it is a device, not a file");
  EXPECT_NE(input_error([] { detail::read_text_file("/dev/null"); }).find("is a device"),
            std::string::npos);
  EXPECT_EQ(
      detail::read_text_file(testing::source_path("tests/validation/README.md")).substr(0, 18),
      "# Validation tests");
}

// A seabed grid with more nodes than the file has rows: the reader allocated nx * ny heights
// before reading them (two ticks rows of 100000 values asked for 80 GB). Now it reports the first
// missing node without the dense array.
TEST(FuzzFindings, SeabedGridLargerThanItsFile) {
  std::string text = "100000 100000\n";
  for (const int axis : {0, 1}) {
    (void)axis;
    for (int k = 0; k < 100000; ++k)
      text += std::to_string(k) + (k + 1 < 100000 ? " " : "\n");
  }
  text += "0 0 -100\n1 0 -100\n";
  const std::string message = input_error([&] { parse_seabed_grid(text, "big.txt"); });
  EXPECT_EQ(message, "big.txt:5: no height given for the node (0, 1)");
}

}  // namespace
}  // namespace moorsim
