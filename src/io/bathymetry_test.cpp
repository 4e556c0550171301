#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "moorsim/io.hpp"

namespace moorsim {
namespace {

namespace fs = std::filesystem;

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("moorsim_bathymetry_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    read_seabed_grid(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SeabedGrid, ReadsAndInterpolatesBilinearly) {
  const std::string path = write_file("plane.txt",
                                      "2 3\n0 100\n-50 0 50\n"
                                      "0 -50 -200\n0 0 -200\n0 50 -200\n"
                                      "100 -50 -180\n100 0 -180\n100 50 -180\n");
  const auto g = read_seabed_grid(path);
  EXPECT_DOUBLE_EQ(g->height(50.0, 10.0), -190.0);
  EXPECT_DOUBLE_EQ(g->height(-10.0, 0.0), -200.0);  // held at the edge
  EXPECT_NEAR(g->gradient(50.0, 10.0).x(), 0.2, 1e-15);
  EXPECT_NEAR(g->gradient(50.0, 10.0).y(), 0.0, 1e-15);
  Environment env;
  env.depth = 200;
  env.seabed_grid = g;
  EXPECT_DOUBLE_EQ(env.seabed_height(25.0, 0.0), -195.0);
  EXPECT_NEAR(env.seabed_normal_at(25.0, 0.0).x(), -0.2 / std::sqrt(1.04), 1e-15);
}

TEST(SeabedGrid, MalformedFilesNameTheLine) {
  struct Case {
    const char* name;
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"short.txt", "2 2\n0 1\n0 1\n", ":3: a seabed file needs"},
      {"counts.txt", "2\n0 1\n0 1\n0 0 -1\n", ":1: expected 'nx ny'"},
      {"ticks.txt", "2 2\n0 1 2\n0 1\n0 0 -1\n", ":2: expected 2 x ticks, found 3"},
      {"order.txt", "2 2\n0 1\n1 0\n0 0 -1\n", ":3: the y ticks must ascend"},
      {"text.txt", "2 2\n0 1\n0 1\n0 0 deep\n", ":4: z: expected a finite number, got 'deep'"},
      {"node.txt", "2 2\n0 1\n0 1\n0 0.5 -1\n", ":4: (0, 0.5) is not a node of the grid"},
      {"above.txt", "2 2\n0 1\n0 1\n0 0 5\n", ":4: seabed height 5 m is not below"},
      {"missing.txt", "2 2\n0 1\n0 1\n0 0 -1\n0 1 -1\n1 0 -1\n",
       ":6: no height given for the node (1, 1)"},
      {"huge.txt", "1000000000 2\n0 1\n0 1\n0 0 -1\n", ":1: nx and ny must be whole numbers"},
  };
  for (const Case& c : cases) {
    const std::string path = write_file(c.name, c.text);
    const std::string message = error_of(path);
    EXPECT_NE(message.find(path + c.expected), std::string::npos) << c.name << ": " << message;
  }
  EXPECT_NE(error_of("/nonexistent/seabed.txt").find("cannot open"), std::string::npos);
}

TEST(SeabedGrid, MoorDynDeckReadsSeafloorFile) {
  write_file("deck_grid.txt",
             "2 2\n0 500\n-10 10\n0 -10 -100\n0 10 -100\n500 -10 -80\n500 10 -80\n");
  const std::string deck = write_file("deck.dat",
                                      "MoorDyn deck with a gridded seabed\n"
                                      "---------------------- LINE TYPES ----------------------\n"
                                      "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
                                      "(-) (m) (kg/m) (N) (N-s/-) (-) (-) (-) (-) (-)\n"
                                      "chain 0.1 100 1e9 -1 0 1.2 1 0.2 0\n"
                                      "---------------------- POINTS ----------------------\n"
                                      "ID Attachment X Y Z M V CdA CA\n"
                                      "(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
                                      "1 Fixed 0 0 -100 0 0 0 0\n"
                                      "2 Vessel 400 0 -10 0 0 0 0\n"
                                      "---------------------- LINES ----------------------\n"
                                      "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
                                      "(-) (-) (-) (-) (m) (-) (-)\n"
                                      "1 chain 1 2 450 20 -\n"
                                      "---------------------- OPTIONS ----------------------\n"
                                      "100 WtrDpth\n"
                                      "moorsim_bathymetry_deck_grid.txt SeafloorFile\n"
                                      "---------------------- OUTPUTS ----------------------\n"
                                      "FairTen1\n"
                                      "END\n");
  const Deck d = read_deck(deck);
  ASSERT_TRUE(d.system.environment.seabed_grid);
  EXPECT_DOUBLE_EQ(d.system.environment.seabed_height(250.0, 0.0), -90.0);
}

}  // namespace
}  // namespace moorsim
