// The MoorDyn drop-in (libmoorsim_moordyn) through its headers: a line under its own weight with
// its known static tension, OC3 under surge against moorsim's own C API, bodies and rods (MoorDyn's
// md_BodiesAndRods and md_float) against moorsim's C++ DynamicModel, save/load and
// serialization continuing bit-identically, the output file beside the deck, the legacy API, and
// MoorDyn's error codes (never a crash) for NULL handles and pointers, bad indices and what moorsim
// lacks.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "MoorDyn.h"
#include "MoorDyn2.h"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/moorsim.h"
#include "support/csv.hpp"
#include "support/decks.hpp"

namespace {

namespace fs = std::filesystem;

// OC3-Hywind with 10 segments per line and a 3 s relaxation (support/decks.hpp), with output rows
// every 0.05 s.
std::string oc3_deck() {
  std::string deck = moorsim::testing::kOc3CoarseDeck;
  const std::size_t end = deck.find("------------------------- need this line");
  deck.insert(end, "0.05          dtOut         output time step (s)\n");
  return deck;
}
const std::string kOc3 = oc3_deck();

// A 100 m line hanging from a coupled point with a 2 t clump weight at its lower end (a free
// point), far above the seabed: at rest the top tension is the wet weight of line and clump.
const char* const kHanging =
    R"(--------------------- MoorDyn Input File ------------------------------------
Hanging line with a clump weight
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA         BA/-zeta    EI         Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)        (N-s/-)     (N-m^2)    (-)    (-)    (-)     (-)
chain      0.1     50.0       1.0E9      -0.8        0          1.2    1.0    0.2     0.0
---------------------- POINTS --------------------------------
ID    Attachment  X       Y       Z       Mass   Volume  CdA    Ca
(#)   (-)         (m)     (m)     (m)     (kg)   (m^3)   (m^2)  (-)
1     Free        0       0       -110    2000   0       1.0    1.0
2     Coupled     0       0       -10     0      0       0      0
---------------------- LINES ----------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (#)      (#)       (m)       (-)     (-)
1     chain      1        2         100.0     20      -
---------------------- OPTIONS -----------------------------------------
0.0005        dtM           time step to use in mooring integration (s)
1025.0        WtrDnsty      water density (kg/m^3)
500           WtrDpth       water depth (m)
9.80665       g             gravity (m/s^2)
1.0           dtIC          time interval for analyzing convergence during IC gen (s)
30.0          TmaxIC        max time for ic gen (s)
4.0           CdScaleIC     factor by which to scale drag coefficients during dynamic relaxation (-)
1e-5          threshIC      threshold for IC convergence (-)
------------------------- need this line --------------------------------------
)";

constexpr double kDt = 0.01;  // the coupling step of the runs

// A deck written into a fresh folder of its own (the drop-in writes <name>.out beside it).
std::string write_deck(const std::string& folder, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("moorsim_moordyn_" + folder);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "lines.txt";
  std::ofstream(path) << text;
  return path.string();
}

// The surge of the runs: 4 m amplitude, 20 s period.
double surge(double t) {
  return 4.0 * std::sin(2.0 * std::numbers::pi * t / 20.0);
}
double surge_velocity(double t) {
  return 4.0 * 2.0 * std::numbers::pi / 20.0 * std::cos(2.0 * std::numbers::pi * t / 20.0);
}

// The coupled points' deck positions through the drop-in.
std::vector<double> coupled_positions(MoorDyn system) {
  unsigned int points = 0;
  EXPECT_EQ(MoorDyn_GetNumberPoints(system, &points), MOORDYN_SUCCESS);
  std::vector<double> x;
  for (unsigned int p = 1; p <= points; ++p) {
    MoorDynPoint point = MoorDyn_GetPoint(system, p);
    int type = 0;
    EXPECT_EQ(MoorDyn_GetPointType(point, &type), MOORDYN_SUCCESS);
    if (type != MOORDYN_POINT_COUPLED) continue;
    double r[3];
    EXPECT_EQ(MoorDyn_GetPointPos(point, r), MOORDYN_SUCCESS);
    x.insert(x.end(), r, r + 3);
  }
  return x;
}

// A system of the deck at `path`, initialised with its coupled points at their deck positions at
// rest (written to x0); NULL, with the failure recorded, when that fails.
MoorDyn initialised(const std::string& path, std::vector<double>& x0) {
  MoorDyn system = MoorDyn_Create(path.c_str());
  if (system == nullptr) {
    ADD_FAILURE() << moorsim_moordyn_last_error();
    return nullptr;
  }
  x0 = coupled_positions(system);
  const std::vector<double> v0(x0.size(), 0.0);
  if (MoorDyn_Init(system, x0.data(), v0.data()) != MOORDYN_SUCCESS) {
    ADD_FAILURE() << moorsim_moordyn_last_error();
    MoorDyn_Close(system);
    return nullptr;
  }
  return system;
}

// One step of the surge from time t through the drop-in; the fairlead tensions after it.
std::vector<double> drop_in_step(MoorDyn system, const std::vector<double>& x0, double& t) {
  std::vector<double> x = x0, xd(x0.size(), 0.0), f(x0.size());
  for (std::size_t i = 0; i < x.size(); i += 3) {
    x[i] += surge(t);
    xd[i] = surge_velocity(t);
  }
  double dt = kDt;
  EXPECT_EQ(MoorDyn_Step(system, x.data(), xd.data(), f.data(), &t, &dt), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  unsigned int lines = 0;
  MoorDyn_GetNumberLines(system, &lines);
  std::vector<double> tensions(lines);
  for (unsigned int l = 0; l < lines; ++l)
    EXPECT_EQ(MoorDyn_GetLineFairTen(MoorDyn_GetLine(system, l + 1), &tensions[l]),
              MOORDYN_SUCCESS);
  tensions.insert(tensions.end(), f.begin(), f.end());
  return tensions;
}

std::vector<std::vector<double>> run_steps(MoorDyn system, const std::vector<double>& x0, double& t,
                                           int steps) {
  std::vector<std::vector<double>> out;
  for (int k = 0; k < steps; ++k)
    out.push_back(drop_in_step(system, x0, t));
  return out;
}

TEST(MoorDynDropIn, HangingLineCarriesItsWetWeight) {
  const std::string path = write_deck("hanging", kHanging);
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr) << moorsim_moordyn_last_error();
  unsigned int dof = 0;
  ASSERT_EQ(MoorDyn_NCoupledDOF(system, &dof), MOORDYN_SUCCESS);
  ASSERT_EQ(dof, 3u);
  const std::vector<double> x0 = coupled_positions(system);
  ASSERT_EQ(x0, (std::vector<double>{0.0, 0.0, -10.0}));
  const double v0[3] = {0.0, 0.0, 0.0};
  ASSERT_EQ(MoorDyn_Init(system, x0.data(), v0), MOORDYN_SUCCESS) << moorsim_moordyn_last_error();
  // Held still for 5 s after the relaxation.
  double t = 0.0, dt = kDt, f[3];
  for (int k = 0; k < 500; ++k)
    ASSERT_EQ(MoorDyn_Step(system, x0.data(), v0, f, &t, &dt), MOORDYN_SUCCESS);
  EXPECT_NEAR(t, 5.0, 1e-9);
  const double g = 9.80665, rho = 1025.0;
  const double line_weight = (50.0 - rho * std::numbers::pi / 4.0 * 0.1 * 0.1) * g * 100.0;
  const double expected = line_weight + 2000.0 * g;
  // The line settles to rest within the relaxation's threshold (1e-5 relative change per second);
  // 1e-4 of the tension leaves room for what is left of its motion after 5 s.
  const double tolerance = 1e-4 * expected;
  double fair = 0.0;
  ASSERT_EQ(MoorDyn_GetLineFairTen(MoorDyn_GetLine(system, 1), &fair), MOORDYN_SUCCESS);
  EXPECT_NEAR(fair, expected, tolerance);
  // The force on the coupled point is that weight, pulling down.
  EXPECT_NEAR(f[2], -expected, tolerance);
  EXPECT_NEAR(f[0], 0.0, tolerance);
  const int n = 1;
  float fh, fv, ah, av;
  ASSERT_EQ(MoorDyn_GetFASTtens(system, &n, &fh, &fv, &ah, &av), MOORDYN_SUCCESS);
  EXPECT_NEAR(fv, expected, tolerance);
  EXPECT_NEAR(fh, 0.0, tolerance);
  // End A's node balances its own share of the line's weight with the end segment's tension: its
  // net force is what the line applies to the clump, the clump's wet weight.
  EXPECT_NEAR(av, 2000.0 * g, tolerance);
  EXPECT_NEAR(ah, 0.0, tolerance);
  // The clump hangs 100 m below plus the stretch, the integral of T / EA over the line (exact for
  // the lumped segments, whose tension is linear along the line); 1e-6 m is 2.5e-4 of it.
  const double stretch = (2000.0 * g * 100.0 + line_weight * 100.0 / 2.0) / 1.0e9;
  double clump[3];
  ASSERT_EQ(MoorDyn_GetPointPos(MoorDyn_GetPoint(system, 1), clump), MOORDYN_SUCCESS);
  EXPECT_NEAR(clump[2], -110.0 - stretch, 1e-6);
  double node[3];
  ASSERT_EQ(MoorDyn_GetLineNodePos(MoorDyn_GetLine(system, 1), 0, node), MOORDYN_SUCCESS);
  EXPECT_EQ(node[2], clump[2]);
  EXPECT_EQ(MoorDyn_Close(system), MOORDYN_SUCCESS);
}

// The drop-in and moorsim's own C API, driven with the same kinematics, give the same numbers.
TEST(MoorDynDropIn, Oc3SurgeEqualsTheNativeCApi) {
  const std::string path = write_deck("oc3_native", kOc3);
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr) << moorsim_moordyn_last_error();
  const std::vector<double> x0 = coupled_positions(system);
  ASSERT_EQ(x0.size(), 9u);
  const std::vector<double> v0(9, 0.0);
  ASSERT_EQ(MoorDyn_Init(system, x0.data(), v0.data()), MOORDYN_SUCCESS);

  moorsim_system* native = nullptr;
  ASSERT_EQ(moorsim_system_create_from_file(path.c_str(), std::nan(""), &native), MOORSIM_OK);
  // MoorDyn_Init's coupling step for the relaxation is the deck's dtM.
  ASSERT_EQ(moorsim_dynamics_init(native, 0.0, 0.002, x0.data(), v0.data()), MOORSIM_OK);

  double t = 0.0, tn = 0.0, largest = 0.0, difference = 0.0;
  for (int k = 0; k < 300; ++k) {
    const std::vector<double> mine = drop_in_step(system, x0, t);
    std::vector<double> x = x0, xd(9, 0.0), f(9);
    for (std::size_t i = 0; i < 9; i += 3) {
      xd[i] = surge_velocity(tn);
      x[i] += surge(tn);    // the drop-in's x ...
      x[i] += xd[i] * kDt;  // ... and its end position x + xd dt, in the same order
    }
    ASSERT_EQ(moorsim_dynamics_step(native, tn, kDt, x.data(), xd.data(), f.data()), MOORSIM_OK);
    tn += kDt;
    for (int l = 0; l < 3; ++l) {
      double ten = 0.0;
      ASSERT_EQ(moorsim_dynamics_fairlead_tension(native, l, &ten), MOORSIM_OK);
      largest = std::max(largest, ten);
      difference = std::max(difference, std::abs(mine[l] - ten));
    }
    for (int i = 0; i < 9; ++i)
      difference = std::max(difference, std::abs(mine[3 + i] - f[i]));
  }
  // The issue's bound: equal to 1e-12 of the tensions; the same arithmetic runs, so in fact equal.
  EXPECT_LE(difference, 1e-12 * largest);
  EXPECT_EQ(difference, 0.0);
  EXPECT_GT(largest, 5e5);  // OC3's fairlead tensions are near 900 kN
  EXPECT_NEAR(t, 3.0, 1e-9);
  moorsim_system_destroy(native);
  MoorDyn_Close(system);
}

TEST(MoorDynDropIn, OutputFileBesideTheDeck) {
  const std::string path = write_deck("oc3_out", kOc3);
  std::vector<double> x0;
  MoorDyn system = initialised(path, x0);
  ASSERT_NE(system, nullptr);
  double t = 0.0;
  run_steps(system, x0, t, 20);
  MoorDyn_Close(system);
  std::ifstream in(fs::path(path).replace_extension(".out"));
  ASSERT_TRUE(in) << "no lines.out beside " << path;
  std::string names, units, line;
  std::getline(in, names);
  std::getline(in, units);
  EXPECT_EQ(names, "Time\tFAIRTEN1\tANCHTEN1\tFAIRTEN2\tANCHTEN2\tFAIRTEN3\tANCHTEN3");
  EXPECT_EQ(units, "(s)\t(N)\t(N)\t(N)\t(N)\t(N)\t(N)");
  std::vector<double> times;
  while (std::getline(in, line))
    times.push_back(std::stod(line));
  // dtOut 0.05 s over 0.2 s: rows at 0, 0.05, 0.1, 0.15 and 0.2 s.
  ASSERT_EQ(times.size(), 5u);
  for (std::size_t k = 0; k < times.size(); ++k)
    EXPECT_NEAR(times[k], 0.05 * k, 1e-9);
}

// A line whose LineOutputs ask for positions and segment tensions ("tp": MoorDyn's order is p,
// then t) gets MoorDyn's line file lines_Line1.out beside the deck, a row with every row of
// lines.out, holding the state's node positions and segment tensions.
TEST(MoorDynDropIn, LineFileTheDeckAsksFor) {
  std::string deck = kHanging;
  const std::string row = "1     chain      1        2         100.0     20      -";
  ASSERT_NE(deck.find(row), std::string::npos);
  deck.replace(deck.find(row), row.size(),
               "1     chain      1        2         100.0     20      tp");
  const std::string path = write_deck("line_file", deck);
  std::vector<double> x0;
  MoorDyn system = initialised(path, x0);
  ASSERT_NE(system, nullptr);
  double t = 0.0;
  run_steps(system, x0, t, 3);
  moorsim_system* ms = moorsim_moordyn_handle(system);
  std::vector<double> expected;
  for (int i = 0; i <= 20; ++i) {
    double r[3];
    ASSERT_EQ(moorsim_dynamics_node_position(ms, 0, i, r), MOORSIM_OK);
    expected.insert(expected.end(), r, r + 3);
  }
  for (int i = 0; i < 20; ++i) {
    double tension = 0.0;
    ASSERT_EQ(moorsim_dynamics_segment_tension(ms, 0, i, &tension), MOORSIM_OK);
    expected.push_back(tension);
  }
  MoorDyn_Close(system);
  std::ifstream in(fs::path(path).parent_path() / "lines_Line1.out");
  ASSERT_TRUE(in) << "no lines_Line1.out beside " << path;
  std::string names, units, line, last;
  std::getline(in, names);
  std::getline(in, units);
  EXPECT_EQ(names.rfind("Time\tNode0px\tNode0py\tNode0pz\tNode1px\t", 0), 0u) << names;
  EXPECT_NE(names.find("\tNode20pz\tSeg1Te\t"), std::string::npos);
  EXPECT_EQ(names.substr(names.size() - 8), "\tSeg20Te");
  EXPECT_EQ(units.substr(0, 12), "(s)\t(m)\t(m)\t");
  int rows = 0;
  while (std::getline(in, line)) {
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);  // after Init and after each of the 3 steps (dtOut 0)
  std::istringstream values(last);
  double time = 0.0;
  values >> time;
  EXPECT_EQ(time, t);
  std::vector<double> written;
  for (double v = 0.0; values >> v;)
    written.push_back(v);
  EXPECT_EQ(written, expected);     // the shortest text that reads back: the same doubles
  EXPECT_GT(expected.back(), 1e4);  // the top segment holds the line and the clump, about 40 kN
}

TEST(MoorDynDropIn, SaveLoadAndSerializeContinueBitIdentically) {
  const std::string path = write_deck("oc3_save", kOc3);
  const std::string saved = (fs::path(path).parent_path() / "state.bin").string();
  std::vector<double> x0;
  MoorDyn a = initialised(path, x0);
  ASSERT_NE(a, nullptr);
  const std::vector<double> v0(9, 0.0);
  double t = 0.0;
  run_steps(a, x0, t, 50);
  ASSERT_EQ(MoorDyn_Save(a, saved.c_str()), MOORDYN_SUCCESS) << moorsim_moordyn_last_error();
  size_t size = 0;
  ASSERT_EQ(MoorDyn_Serialize(a, &size, nullptr), MOORDYN_SUCCESS);
  ASSERT_EQ(size % 8, 0u);
  std::vector<std::uint64_t> words(size / 8);
  ASSERT_EQ(MoorDyn_Serialize(a, nullptr, words.data()), MOORDYN_SUCCESS);
  const double t_saved = t;
  const auto expected = run_steps(a, x0, t, 50);

  // From the file, after Init_NoIC as MoorDyn asks.
  MoorDyn b = MoorDyn_Create(path.c_str());
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(MoorDyn_Init_NoIC(b, x0.data(), v0.data()), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Load(b, saved.c_str()), MOORDYN_SUCCESS) << moorsim_moordyn_last_error();
  double tb = t_saved;
  EXPECT_EQ(run_steps(b, x0, tb, 50), expected);  // bit for bit

  // From the words, into a system initialised in full first.
  std::vector<double> x0c;
  MoorDyn c = initialised(path, x0c);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(MoorDyn_Deserialize(c, words.data()), MOORDYN_SUCCESS) << moorsim_moordyn_last_error();
  std::vector<std::uint64_t> again(size / 8);
  ASSERT_EQ(MoorDyn_Serialize(c, nullptr, again.data()), MOORDYN_SUCCESS);
  EXPECT_EQ(again, words);  // the round trip gives the same bytes
  double tc = t_saved;
  EXPECT_EQ(run_steps(c, x0, tc, 50), expected);

  // A corrupt state is refused, and the system keeps its own.
  words[words.size() / 2] ^= 0x5555;
  EXPECT_EQ(MoorDyn_Deserialize(c, words.data()), MOORDYN_INVALID_VALUE);
  EXPECT_NE(std::string(moorsim_moordyn_last_error()), "");
  EXPECT_EQ(MoorDyn_Load(c, (saved + ".missing").c_str()), MOORDYN_INVALID_INPUT_FILE);
  MoorDyn_Close(a);
  MoorDyn_Close(b);
  MoorDyn_Close(c);
}

TEST(MoorDynDropIn, LegacyApiEqualsTheV2Api) {
  const std::string path = write_deck("oc3_legacy", kOc3);
  std::vector<double> x0;
  MoorDyn system = initialised(path, x0);
  ASSERT_NE(system, nullptr);
  const std::vector<double> v0(9, 0.0);
  double t = 0.0;
  const auto v2 = run_steps(system, x0, t, 20);
  MoorDyn_Close(system);

  ASSERT_EQ(MoorDynInit(x0.data(), v0.data(), path.c_str()), MOORDYN_SUCCESS);
  double tl = 0.0, dt = kDt;
  for (int k = 0; k < 20; ++k) {
    std::vector<double> x = x0, xd(9, 0.0), f(9);
    for (std::size_t i = 0; i < 9; i += 3) {
      x[i] += surge(tl);
      xd[i] = surge_velocity(tl);
    }
    ASSERT_EQ(MoorDynStep(x.data(), xd.data(), f.data(), &tl, &dt), MOORDYN_SUCCESS);
    for (int i = 0; i < 9; ++i)
      EXPECT_EQ(f[i], v2[k][3 + i]);
  }
  for (int l = 1; l <= 3; ++l)
    EXPECT_EQ(GetFairTen(l), v2.back()[l - 1]);
  double pos[3], node[3];
  ASSERT_EQ(GetPointPos(4, pos), MOORDYN_SUCCESS);
  ASSERT_EQ(GetNodePos(1, 10, node), MOORDYN_SUCCESS);
  EXPECT_EQ(std::vector<double>(pos, pos + 3), std::vector<double>(node, node + 3));
  EXPECT_EQ(GetNodePos(1, 11, node), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetNodePos(0, 0, node), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetFairTen(4), 0.0);
  EXPECT_EQ(GetFairTen(0), 0.0);
  EXPECT_EQ(GetPointPos(0, pos), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetPointPos(7, pos), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetPointPos(4, nullptr), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetPointForce(0, pos), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetPointForce(7, pos), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetPointForce(4, nullptr), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetNodePos(4, 0, node), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetNodePos(1, -1, node), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetNodePos(1, 0, nullptr), MOORDYN_INVALID_VALUE);
  int four = 4, three = 3;
  float fh[3], fv[3], ah[3], av[3];
  EXPECT_EQ(GetFASTtens(&four, fh, fv, ah, av), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetFASTtens(nullptr, fh, fv, ah, av), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetFASTtens(&three, fh, nullptr, ah, av), MOORDYN_INVALID_VALUE);
  ASSERT_EQ(GetFASTtens(&three, fh, fv, ah, av), MOORDYN_SUCCESS);
  EXPECT_GT(fh[0], 0.0f);
  // External wave kinematics: none (moorsim computes the deck's sea state).
  EXPECT_EQ(externalWaveKinInit(), 0);
  EXPECT_NE(std::string(moorsim_moordyn_last_error()).find("external wave kinematics"),
            std::string::npos);
  EXPECT_EQ(MoorDynClose(), MOORDYN_SUCCESS);
  EXPECT_EQ(MoorDynStep(x0.data(), v0.data(), nullptr, &tl, &dt), MOORDYN_INVALID_VALUE);
  // Without a system every getter answers MoorDyn's error, never a crash.
  EXPECT_EQ(GetFairTen(1), 0.0);
  EXPECT_EQ(GetPointPos(4, pos), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetPointForce(4, pos), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetNodePos(1, 0, node), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(GetFASTtens(&three, fh, fv, ah, av), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(AllOutput(0.0, 0.0), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDynInit(nullptr, nullptr, (path + ".missing").c_str()), MOORDYN_INVALID_INPUT_FILE);
}

// Every function with a NULL handle or pointer, or a bad index, gives MoorDyn's code and a message.
TEST(MoorDynDropIn, BadArgumentsGiveMoorDynsCodes) {
  const auto invalid = [](int code) {
    EXPECT_EQ(code, MOORDYN_INVALID_VALUE);
    EXPECT_NE(std::string(moorsim_moordyn_last_error()), "");
  };
  EXPECT_EQ(MoorDyn_Create("/nonexistent/lines.txt"), nullptr);
  EXPECT_NE(std::string(moorsim_moordyn_last_error()).find("/nonexistent/lines.txt"),
            std::string::npos);
  unsigned int n = 0;
  double v[3], t = 0.0, dt = kDt;
  int id = 0;
  invalid(MoorDyn_NCoupledDOF(nullptr, &n));
  invalid(MoorDyn_SetVerbosity(nullptr, MOORDYN_ERR_LEVEL));
  invalid(MoorDyn_Init(nullptr, nullptr, nullptr));
  invalid(MoorDyn_Step(nullptr, nullptr, nullptr, nullptr, &t, &dt));
  invalid(MoorDyn_GetNumberLines(nullptr, &n));
  invalid(MoorDyn_GetNumberPoints(nullptr, &n));
  invalid(MoorDyn_Serialize(nullptr, nullptr, nullptr));
  invalid(MoorDyn_Deserialize(nullptr, nullptr));
  invalid(MoorDyn_Save(nullptr, "x"));
  invalid(MoorDyn_Load(nullptr, "x"));
  EXPECT_EQ(MoorDyn_GetLine(nullptr, 1), nullptr);
  EXPECT_EQ(MoorDyn_Close(nullptr), MOORDYN_SUCCESS);
  invalid(MoorDyn_GetLineID(nullptr, &id));
  invalid(MoorDyn_GetLineN(nullptr, &n));
  invalid(MoorDyn_GetLineNodePos(nullptr, 0, v));
  invalid(MoorDyn_GetLineFairTen(nullptr, v));
  invalid(MoorDyn_GetPointID(nullptr, &id));
  invalid(MoorDyn_GetPointPos(nullptr, v));
  invalid(MoorDyn_GetPointForce(nullptr, v));
  invalid(MoorDyn_GetRodID(nullptr, &id));
  invalid(MoorDyn_GetRodNodePos(nullptr, 0, v));
  invalid(MoorDyn_GetBodyPos(nullptr, v));
  invalid(MoorDyn_GetBodyState(nullptr, v, v));

  // Every getter of a line, point, rod and body on a NULL handle.
  double m3[3][3], m6[6][6], v6[6];
  MoorDynLine no_line = nullptr;
  for (const int code : {MoorDyn_GetLineNumberNodes(no_line, &n),
                         MoorDyn_GetLineUnstretchedLength(no_line, v),
                         MoorDyn_SetLineUnstretchedLength(no_line, 1.0),
                         MoorDyn_SetLineUnstretchedLengthVel(no_line, 1.0),
                         MoorDyn_IsLineConstantEA(no_line, &id),
                         MoorDyn_GetLineConstantEA(no_line, v),
                         MoorDyn_SetLineConstantEA(no_line, 1.0),
                         MoorDyn_IsLinePressBend(no_line, &id),
                         MoorDyn_SetLinePressBend(no_line, 1),
                         MoorDyn_SetLinePressInt(no_line, v),
                         MoorDyn_GetLineNodeVel(no_line, 0, v),
                         MoorDyn_GetLineNodeForce(no_line, 0, v),
                         MoorDyn_GetLineNodeTen(no_line, 0, v),
                         MoorDyn_GetLineNodeBendStiff(no_line, 0, v),
                         MoorDyn_GetLineNodeWeight(no_line, 0, v),
                         MoorDyn_GetLineNodeDrag(no_line, 0, v),
                         MoorDyn_GetLineNodeFroudeKrilov(no_line, 0, v),
                         MoorDyn_GetLineNodeSeabedForce(no_line, 0, v),
                         MoorDyn_GetLineNodeCurv(no_line, 0, v),
                         MoorDyn_GetLineNodeM(no_line, 0, m3),
                         MoorDyn_GetLineMaxTen(no_line, v),
                         MoorDyn_SaveLineVTK(no_line, "x.vtp"),
                         MoorDyn_GetPointType(nullptr, &id),
                         MoorDyn_GetPointVel(nullptr, v),
                         MoorDyn_GetPointM(nullptr, m3),
                         MoorDyn_GetPointNAttached(nullptr, &n),
                         MoorDyn_SavePointVTK(nullptr, "x.vtp"),
                         MoorDyn_GetRodType(nullptr, &id),
                         MoorDyn_GetRodForce(nullptr, v6),
                         MoorDyn_GetRodM(nullptr, m6),
                         MoorDyn_GetRodN(nullptr, &n),
                         MoorDyn_GetRodNumberNodes(nullptr, &n),
                         MoorDyn_GetRodNodeVel(nullptr, 0, v),
                         MoorDyn_SaveRodVTK(nullptr, "x.vtp"),
                         MoorDyn_GetBodyID(nullptr, &id),
                         MoorDyn_GetBodyType(nullptr, &id),
                         MoorDyn_GetBodyAngle(nullptr, v),
                         MoorDyn_GetBodyVel(nullptr, v),
                         MoorDyn_GetBodyAngVel(nullptr, v),
                         MoorDyn_GetBodyForce(nullptr, v6),
                         MoorDyn_GetBodyM(nullptr, m6),
                         MoorDyn_SaveBodyVTK(nullptr, "x.vtp"),
                         MoorDyn_UseBodyVTK(nullptr, "x.vtp")})
    EXPECT_EQ(code, MOORDYN_INVALID_VALUE);
  MoorDynLine attached_line = nullptr;
  int attached_end = 0;
  invalid(MoorDyn_GetPointAttached(nullptr, 0, &attached_line, &attached_end));
  // The system's functions on a NULL system.
  size_t bytes = 0;
  float f1[1];
  const int one = 1;
  for (const int code : {MoorDyn_SetLogFile(nullptr, "x.log"),
                         MoorDyn_SetLogLevel(nullptr, 0),
                         MoorDyn_Log(nullptr, 0, "x"),
                         MoorDyn_Init_NoIC(nullptr, nullptr, nullptr),
                         MoorDyn_ExternalWaveKinInit(nullptr, &n),
                         MoorDyn_ExternalWaveKinGetN(nullptr, &n),
                         MoorDyn_ExternalWaveKinGetCoordinates(nullptr, v),
                         MoorDyn_ExternalWaveKinSet(nullptr, v, v, 0.0),
                         MoorDyn_GetNumberBodies(nullptr, &n),
                         MoorDyn_GetNumberRods(nullptr, &n),
                         MoorDyn_GetFASTtens(nullptr, &one, f1, f1, f1, f1),
                         MoorDyn_GetDt(nullptr, v),
                         MoorDyn_SetDt(nullptr, 0.001),
                         MoorDyn_GetCFL(nullptr, v),
                         MoorDyn_SetCFL(nullptr, 0.5),
                         MoorDyn_GetTimeScheme(nullptr, nullptr, &bytes),
                         MoorDyn_SetTimeScheme(nullptr, "RK2"),
                         MoorDyn_Serialize(nullptr, &bytes, nullptr),
                         MoorDyn_SaveVTK(nullptr, "x.vtm"),
                         MoorDyn_DrawWithGL(nullptr)})
    EXPECT_EQ(code, MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_GetPoint(nullptr, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetRod(nullptr, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetBody(nullptr, 1), nullptr);
  EXPECT_EQ(moorsim_moordyn_handle(nullptr), nullptr);

  const std::string path = write_deck("oc3_bad", kOc3);
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr);
  invalid(MoorDyn_NCoupledDOF(system, nullptr));
  EXPECT_EQ(MoorDyn_GetLine(system, 0), nullptr);  // numbered from 1
  EXPECT_EQ(MoorDyn_GetLine(system, 4), nullptr);
  EXPECT_EQ(MoorDyn_GetPoint(system, 7), nullptr);
  EXPECT_EQ(MoorDyn_GetRod(system, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetBody(system, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetNumberRods(system, &n), MOORDYN_SUCCESS);
  EXPECT_EQ(n, 0u);
  MoorDynLine line = MoorDyn_GetLine(system, 3);
  ASSERT_NE(line, nullptr);
  // Before Init: the deck's data, and an error for the state.
  EXPECT_EQ(MoorDyn_GetLineID(line, &id), MOORDYN_SUCCESS);
  EXPECT_EQ(id, 3);
  double length = 0.0;
  EXPECT_EQ(MoorDyn_GetLineUnstretchedLength(line, &length), MOORDYN_SUCCESS);
  EXPECT_EQ(length, 902.2);
  invalid(MoorDyn_GetLineNodePos(line, 0, v));
  invalid(MoorDyn_Step(system, nullptr, nullptr, nullptr, &t, &dt));  // x is needed: 9 DOFs
  const std::vector<double> x0 = coupled_positions(system), v0(9, 0.0);
  invalid(MoorDyn_Init(system, x0.data(), nullptr));
  ASSERT_EQ(MoorDyn_Init(system, x0.data(), v0.data()), MOORDYN_SUCCESS);
  invalid(MoorDyn_GetLineNodePos(line, 11, v));  // N = 10: nodes 0 ... 10
  EXPECT_EQ(MoorDyn_GetLineNodePos(line, 10, v), MOORDYN_SUCCESS);
  invalid(MoorDyn_GetLineNodePos(line, 0, nullptr));
  invalid(MoorDyn_GetLineNodeVel(line, 11, v));
  invalid(MoorDyn_GetLineNodeForce(line, 11, v));
  invalid(MoorDyn_GetLineFairTen(line, nullptr));
  MoorDynPoint point = MoorDyn_GetPoint(system, 6);
  unsigned int attached = 0;
  ASSERT_EQ(MoorDyn_GetPointNAttached(point, &attached), MOORDYN_SUCCESS);
  EXPECT_EQ(attached, 1u);
  MoorDynLine at = nullptr;
  int end = -1;
  ASSERT_EQ(MoorDyn_GetPointAttached(point, 0, &at, &end), MOORDYN_SUCCESS);
  EXPECT_EQ(at, line);
  EXPECT_EQ(end, MOORDYN_ENDPOINT_B);
  invalid(MoorDyn_GetPointAttached(point, 1, &at, &end));
  invalid(MoorDyn_GetPointPos(point, nullptr));
  const int too_many = 4, negative = -1;
  float f4[4];
  invalid(MoorDyn_GetFASTtens(system, &too_many, f4, f4, f4, f4));
  invalid(MoorDyn_GetFASTtens(system, &negative, f4, f4, f4, f4));
  invalid(MoorDyn_GetFASTtens(system, &too_many, nullptr, f4, f4, f4));
  // A step from another time than the state's is refused, and nothing moves.
  double wrong = 1.0;
  invalid(MoorDyn_Step(system, x0.data(), v0.data(), nullptr, &wrong, &dt));
  EXPECT_EQ(wrong, 1.0);
  // What moorsim lacks: MOORDYN_NON_IMPLEMENTED, with the function's name in the message.
  const auto missing = [](int code, const char* name) {
    EXPECT_EQ(code, MOORDYN_NON_IMPLEMENTED) << name;
    EXPECT_NE(std::string(moorsim_moordyn_last_error()).find(name), std::string::npos);
  };
  invalid(MoorDyn_GetLineNodeTen(line, 11, v));
  invalid(MoorDyn_GetLineNodeTen(line, 0, nullptr));
  EXPECT_EQ(MoorDyn_GetLineNodeTen(line, 10, v), MOORDYN_SUCCESS);
  missing(MoorDyn_ExternalWaveKinSet(system, v, v, 0.0), "MoorDyn_ExternalWaveKinSet");
  EXPECT_NE(std::string(moorsim_moordyn_last_error()).find("moorsim_dynamics_set_node_loads"),
            std::string::npos);
  missing(MoorDyn_GetLineNodeCurv(line, 1, v), "MoorDyn_GetLineNodeCurv");
  missing(MoorDyn_ExternalWaveKinInit(system, &n), "MoorDyn_ExternalWaveKinInit");
  missing(MoorDyn_SetLineUnstretchedLength(line, 900.0), "MoorDyn_SetLineUnstretchedLength");
  missing(MoorDyn_GetCFL(system, v), "MoorDyn_GetCFL");
  EXPECT_EQ(MoorDyn_GetWaves(system), nullptr);
  double dtm = 0.0;
  EXPECT_EQ(MoorDyn_GetDt(system, &dtm), MOORDYN_SUCCESS);
  EXPECT_EQ(dtm, 0.002);
  MoorDyn_Close(system);
}

// ---- Bodies and rods
// ------------------------------------------------------------------------------

// The text of a file.
std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A MoorDyn deck of the shared validation set, copied into a folder of its own.
std::string validation_deck(const std::string& name, const std::string& folder) {
  const std::string text =
      read_text(moorsim::testing::shared_path("validation/rtest-moordyn/" + name + "/moordyn.dat"));
  EXPECT_FALSE(text.empty()) << name;
  return write_deck(folder, text);
}

// MoorDyn's rotation of angles a, b, c: Rx(a) Ry(b) Rz(c).
Eigen::Matrix3d xyz_rotation(const double* angles) {
  return (Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// The drop-in's view of every body and rod equals the C++ state's (at the same evaluation: the
// same numbers; the angles rebuilt into a rotation equal it to rounding, kAngleTolerance).
constexpr double kAngleTolerance = 1e-12;
void expect_same_bodies_and_rods(MoorDyn system, const moorsim::DynamicState& state,
                                 const std::string& when) {
  for (std::size_t b = 0; b < state.results().bodies.size(); ++b) {
    const moorsim::BodyResult& o = state.results().bodies[b];
    MoorDynBody body = MoorDyn_GetBody(system, static_cast<unsigned int>(b + 1));
    ASSERT_NE(body, nullptr);
    double r[6], rd[6], f[6], m[6][6], pos[3], angle[3], vel[3], omega[3];
    ASSERT_EQ(MoorDyn_GetBodyState(body, r, rd), MOORDYN_SUCCESS) << moorsim_moordyn_last_error();
    ASSERT_EQ(MoorDyn_GetBodyForce(body, f), MOORDYN_SUCCESS);
    ASSERT_EQ(MoorDyn_GetBodyM(body, m), MOORDYN_SUCCESS) << moorsim_moordyn_last_error();
    ASSERT_EQ(MoorDyn_GetBodyPos(body, pos), MOORDYN_SUCCESS);
    ASSERT_EQ(MoorDyn_GetBodyAngle(body, angle), MOORDYN_SUCCESS);
    ASSERT_EQ(MoorDyn_GetBodyVel(body, vel), MOORDYN_SUCCESS);
    ASSERT_EQ(MoorDyn_GetBodyAngVel(body, omega), MOORDYN_SUCCESS);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(r[k], o.position[k]) << when;
      EXPECT_EQ(rd[k], o.velocity[k]) << when;
      EXPECT_EQ(rd[3 + k], o.angular_velocity[k]) << when;
      EXPECT_EQ(f[k], o.force[k]) << when;
      EXPECT_EQ(f[3 + k], o.moment[k]) << when;
      EXPECT_EQ(pos[k], r[k]);
      EXPECT_EQ(angle[k], r[3 + k]);
      EXPECT_EQ(vel[k], rd[k]);
      EXPECT_EQ(omega[k], rd[3 + k]);
    }
    EXPECT_LE((xyz_rotation(r + 3) - o.orientation).cwiseAbs().maxCoeff(), kAngleTolerance) << when;
    // The mass matrix about the reference point with everything attached: the model's, at least
    // the body's own mass in translation (the rods and lines add theirs).
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j)
        EXPECT_EQ(m[i][j], o.mass(i, j)) << when << " M " << i << j;
    }
    EXPECT_LE(
        (Eigen::Map<const Eigen::Matrix<double, 6, 6>>(&m[0][0]) - o.mass).cwiseAbs().maxCoeff(),
        1e-9 * o.mass.cwiseAbs().maxCoeff())
        << when;  // symmetric to rounding (the map reads m by columns: its transpose)
  }
  for (std::size_t r = 0; r < state.results().rods.size(); ++r) {
    const moorsim::RodResult& o = state.results().rods[r];
    MoorDynRod rod = MoorDyn_GetRod(system, static_cast<unsigned int>(r + 1));
    ASSERT_NE(rod, nullptr);
    unsigned int nodes = 0;
    ASSERT_EQ(MoorDyn_GetRodNumberNodes(rod, &nodes), MOORDYN_SUCCESS);
    ASSERT_EQ(nodes, o.node_positions.size());
    for (unsigned int i = 0; i < nodes; ++i) {
      double p[3], v[3];
      ASSERT_EQ(MoorDyn_GetRodNodePos(rod, i, p), MOORDYN_SUCCESS);
      ASSERT_EQ(MoorDyn_GetRodNodeVel(rod, i, v), MOORDYN_SUCCESS);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(p[k], o.node_positions[i][k]) << when << ", rod " << r + 1 << " node " << i;
        EXPECT_EQ(v[k], o.node_velocities[i][k]) << when << ", rod " << r + 1 << " node " << i;
      }
    }
    double f[6], m[6][6];
    ASSERT_EQ(MoorDyn_GetRodForce(rod, f), MOORDYN_SUCCESS);
    ASSERT_EQ(MoorDyn_GetRodM(rod, m), MOORDYN_SUCCESS);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(f[k], o.force[k]) << when;
      EXPECT_EQ(f[3 + k], o.moment[k]) << when;
    }
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j)
        EXPECT_EQ(m[i][j], o.mass(i, j)) << when;
    }
  }
}

// A free body carrying a rigid and a pinned rod on three lines (md_BodiesAndRods), and a free body
// of two rods pitched 45 degrees at the start (md_float): the drop-in's body and rod getters give
// the C++ DynamicModel's numbers before and after every coupling step.
void bodies_and_rods_equal_the_native_path(const std::string& name, int steps) {
  const std::string path = validation_deck(name, name);
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr) << moorsim_moordyn_last_error();
  unsigned int dof = 99, bodies = 0, rods = 0;
  ASSERT_EQ(MoorDyn_NCoupledDOF(system, &dof), MOORDYN_SUCCESS);
  EXPECT_EQ(dof, 0u);
  ASSERT_EQ(MoorDyn_GetNumberBodies(system, &bodies), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_GetNumberRods(system, &rods), MOORDYN_SUCCESS);
  EXPECT_EQ(bodies, 1u);
  EXPECT_EQ(rods, 2u);
  const moorsim::Deck deck = moorsim::read_deck(path);
  ASSERT_EQ(deck.system.bodies.size(), bodies);
  ASSERT_EQ(deck.system.rods.size(), rods);
  // Before Init: the deck pose at rest.
  MoorDynBody body = MoorDyn_GetBody(system, 1);
  int id = 0, type = 99;
  ASSERT_EQ(MoorDyn_GetBodyID(body, &id), MOORDYN_SUCCESS);
  EXPECT_EQ(id, 1);
  ASSERT_EQ(MoorDyn_GetBodyType(body, &type), MOORDYN_SUCCESS);
  EXPECT_EQ(type, MOORDYN_BODY_FREE);
  double r0[6], rd0[6];
  ASSERT_EQ(MoorDyn_GetBodyState(body, r0, rd0), MOORDYN_SUCCESS);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(r0[k], deck.system.bodies[0].position[k]);
    EXPECT_EQ(rd0[k], 0.0);
    EXPECT_EQ(rd0[3 + k], 0.0);
  }
  EXPECT_LE((xyz_rotation(r0 + 3) - deck.system.bodies[0].orientation).cwiseAbs().maxCoeff(),
            kAngleTolerance);
  double f6[6];
  EXPECT_EQ(MoorDyn_GetBodyForce(body, f6), MOORDYN_INVALID_VALUE);  // not initialised
  for (unsigned int r = 1; r <= rods; ++r) {
    MoorDynRod rod = MoorDyn_GetRod(system, r);
    ASSERT_EQ(MoorDyn_GetRodID(rod, &id), MOORDYN_SUCCESS);
    EXPECT_EQ(id, static_cast<int>(r));
    ASSERT_EQ(MoorDyn_GetRodType(rod, &type), MOORDYN_SUCCESS);
    // Rigidly on the body: FIXED; pinned to it: PINNED (MoorDyn's types).
    EXPECT_EQ(type, deck.system.rods[r - 1].kind == moorsim::RodKind::BodyPinned
                        ? MOORDYN_ROD_PINNED
                        : MOORDYN_ROD_FIXED);
    unsigned int n = 0;
    ASSERT_EQ(MoorDyn_GetRodN(rod, &n), MOORDYN_SUCCESS);
    EXPECT_EQ(n, static_cast<unsigned int>(deck.system.rods[r - 1].segments));
  }
  ASSERT_EQ(MoorDyn_Init(system, nullptr, nullptr), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  double dtm = 0.0;
  ASSERT_EQ(MoorDyn_GetDt(system, &dtm), MOORDYN_SUCCESS);

  // The native path: the deck's model stepped by DynamicModel, started as the drop-in starts it
  // (coupling step dtM for the initial condition; the decks have TmaxIC 0).
  const moorsim::DynamicModel model(deck.system, deck.dynamics);
  moorsim::DynamicState state = model.make_state(moorsim::CoupledKinematics{});
  model.initialize(state, dtm);
  model.evaluate(state);
  expect_same_bodies_and_rods(system, state, "after Init");
  double t = 0.0;
  for (int n = 1; n <= steps; ++n) {
    double dt = kDt;
    ASSERT_EQ(MoorDyn_Step(system, nullptr, nullptr, nullptr, &t, &dt), MOORDYN_SUCCESS)
        << moorsim_moordyn_last_error();
    model.step(state, moorsim::CoupledKinematics{}, kDt);
    expect_same_bodies_and_rods(system, state, "step " + std::to_string(n));
  }
  // The body's mass matrix holds at least its own mass in translation (its rods and lines add).
  double m[6][6];
  ASSERT_EQ(MoorDyn_GetBodyM(body, m), MOORDYN_SUCCESS);
  EXPECT_GT(m[0][0], deck.system.bodies[0].mass) << name;
  EXPECT_GT(m[2][2], deck.system.bodies[0].mass) << name;
  // The body moved: the comparison is not of a body at rest.
  double r[6], rd[6];
  ASSERT_EQ(MoorDyn_GetBodyState(body, r, rd), MOORDYN_SUCCESS);
  EXPECT_GT(std::abs(rd[2]) + std::abs(rd[4]), 1e-6) << name;
  EXPECT_EQ(MoorDyn_Close(system), MOORDYN_SUCCESS);
}

TEST(MoorDynDropIn, BodiesAndRodsEqualTheNativePath) {
  bodies_and_rods_equal_the_native_path("md_BodiesAndRods", 10);
}

TEST(MoorDynDropIn, FloatingBodyEqualsTheNativePath) {
  bodies_and_rods_equal_the_native_path("md_float", 10);
}

// A body's state after `steps` coupling steps from time t.
std::vector<double> body_after(MoorDyn system, double& t, int steps) {
  for (int n = 0; n < steps; ++n) {
    double dt = kDt;
    EXPECT_EQ(MoorDyn_Step(system, nullptr, nullptr, nullptr, &t, &dt), MOORDYN_SUCCESS)
        << moorsim_moordyn_last_error();
  }
  std::vector<double> r(12);
  EXPECT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(system, 1), r.data(), r.data() + 6),
            MOORDYN_SUCCESS);
  double a[3];
  EXPECT_EQ(MoorDyn_GetRodNodePos(MoorDyn_GetRod(system, 1), 30, a), MOORDYN_SUCCESS);
  r.insert(r.end(), a, a + 3);
  return r;
}

// md_float serialized after 5 coupling steps and restored into a fresh system continues bit for
// bit.
TEST(MoorDynDropIn, FloatingBodySerializedContinuesBitIdentically) {
  const std::string path = validation_deck("md_float", "float_serialize");
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr) << moorsim_moordyn_last_error();
  ASSERT_EQ(MoorDyn_Init(system, nullptr, nullptr), MOORDYN_SUCCESS);
  double t = 0.0;
  body_after(system, t, 5);
  size_t bytes = 0;
  ASSERT_EQ(MoorDyn_Serialize(system, &bytes, nullptr), MOORDYN_SUCCESS);
  std::vector<uint64_t> data(bytes / 8);
  ASSERT_EQ(MoorDyn_Serialize(system, nullptr, data.data()), MOORDYN_SUCCESS);
  double t_later = t;
  const std::vector<double> later = body_after(system, t_later, 5);
  MoorDyn_Close(system);

  MoorDyn other = MoorDyn_Create(path.c_str());
  ASSERT_NE(other, nullptr);
  ASSERT_EQ(MoorDyn_Init_NoIC(other, nullptr, nullptr), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Deserialize(other, data.data()), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  EXPECT_EQ(body_after(other, t, 5), later);
  EXPECT_EQ(t, t_later);
  MoorDyn_Close(other);
}

// md_BodiesAndRods with its body coupled and rod 2 coupled (`rod` "Coupled", 6 DOFs) or
// coupled-pinned ("CoupledPinned", 3 DOFs), written beside the other decks.
std::string coupled_bodies_deck(const std::string& rod, const std::string& folder) {
  std::string deck = read_text(
      moorsim::testing::shared_path("validation/rtest-moordyn/md_BodiesAndRods/moordyn.dat"));
  const std::string free_body = "1       free      0     0      0";
  EXPECT_NE(deck.find(free_body), std::string::npos);
  deck.replace(deck.find(free_body), free_body.size(), "1       coupled   0     0      0");
  const std::string pinned_rod = "Can   Body1Pinned";
  EXPECT_NE(deck.find(pinned_rod), std::string::npos);
  deck.replace(deck.find(pinned_rod), pinned_rod.size(), "Can   " + rod);
  return write_deck(folder, deck);
}

// The prescribed motion of the coupled objects at t, MoorDyn's layout (half a radian into its
// cycle at t = 0): the body surging, heaving and turning about all three axes, rod 2's end A (deck
// (2, 0, 2)) moving and, with 6 DOFs, the rod turning.
void coupled_motion(double t, std::size_t dofs, std::vector<double>& x, std::vector<double>& xd) {
  const double w = 2.0 * std::numbers::pi / 5.0, s = std::sin(w * t + 0.5),
               c = w * std::cos(w * t + 0.5);
  const std::array<double, 12> amplitude = {1.0, 0.2,  0.5,  0.05, 0.03, 0.08,
                                            0.3, -0.2, 0.25, 0.04, 0.06, 0.02};
  const std::array<double, 12> base = {0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 0, 0};
  x.resize(dofs);
  xd.resize(dofs);
  for (std::size_t i = 0; i < dofs; ++i) {
    x[i] = base[i] + amplitude[i] * s;
    xd[i] = amplitude[i] * c;
  }
}

// A coupled body carrying rod 1 and three lines, and a coupled or coupled-pinned rod: the drop-in's
// Step gives the loads of moorsim's own C API (moorsim_dynamics_set_body_motion, _body_loads)
// driven with MoorDyn's end-of-step kinematics (x + xd dt, the angles as R = Rx Ry Rz built here
// by Eigen), in MoorDyn's layout; the body's getters read back the angles and rates given.
void coupled_bodies_equal_the_native_c_api(const std::string& rod_attachment,
                                           unsigned int rod_dofs) {
  const std::string path = coupled_bodies_deck(rod_attachment, "coupled_" + rod_attachment);
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr) << moorsim_moordyn_last_error();
  unsigned int dof = 0;
  ASSERT_EQ(MoorDyn_NCoupledDOF(system, &dof), MOORDYN_SUCCESS);
  ASSERT_EQ(dof, 6 + rod_dofs);  // the points are on the body or fixed
  int type = 99;
  ASSERT_EQ(MoorDyn_GetBodyType(MoorDyn_GetBody(system, 1), &type), MOORDYN_SUCCESS);
  EXPECT_EQ(type, MOORDYN_BODY_COUPLED);
  ASSERT_EQ(MoorDyn_GetRodType(MoorDyn_GetRod(system, 2), &type), MOORDYN_SUCCESS);
  EXPECT_EQ(type, rod_dofs == 6 ? MOORDYN_ROD_COUPLED : MOORDYN_ROD_CPLDPIN);
  std::vector<double> x, xd, f(dof);
  coupled_motion(0.0, dof, x, xd);
  ASSERT_EQ(MoorDyn_Init(system, x.data(), xd.data()), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  // Init puts the body where x says (a motion half a radian into its cycle, not the deck's pose).
  double r0[6], rd0[6];
  ASSERT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(system, 1), r0, rd0), MOORDYN_SUCCESS);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(r0[i], x[i], kAngleTolerance) << "after Init, DOF " << i;

  moorsim_system* native = nullptr;
  ASSERT_EQ(moorsim_system_create_from_file(path.c_str(), std::nan(""), &native), MOORSIM_OK);
  int objects = 0;
  ASSERT_EQ(moorsim_system_coupled_body_count(native, &objects), MOORSIM_OK);
  ASSERT_EQ(objects, 2);
  // Object 0 is the body (6 DOFs at x[0]), object 1 the rod (rod_dofs at x[6]).
  const auto move = [&](const std::vector<double>& p, const std::vector<double>& v, double dt) {
    for (int k = 0; k < 2; ++k) {
      const std::size_t at = 6 * static_cast<std::size_t>(k);
      const bool turns = k == 0 || rod_dofs == 6;
      double position[3], velocity[3], angles[3], omega[3], rotation[9];
      for (std::size_t i = 0; i < 3; ++i) {
        position[i] = p[at + i] + v[at + i] * dt;
        velocity[i] = v[at + i];
        if (turns) {
          angles[i] = p[at + 3 + i] + v[at + 3 + i] * dt;
          omega[i] = v[at + 3 + i];
        }
      }
      if (turns) {
        const Eigen::Matrix3d r = xyz_rotation(angles);
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j)
            rotation[3 * i + j] = r(i, j);
        }
      }
      ASSERT_EQ(moorsim_dynamics_set_body_motion(native, k, position, turns ? rotation : nullptr,
                                                 velocity, turns ? omega : nullptr, nullptr),
                MOORSIM_OK)
          << moorsim_last_error();
    }
  };
  move(x, xd, 0.0);
  double dtm = 0.0;
  ASSERT_EQ(MoorDyn_GetDt(system, &dtm), MOORDYN_SUCCESS);
  ASSERT_EQ(moorsim_dynamics_init(native, 0.0, dtm, nullptr, nullptr), MOORSIM_OK)
      << moorsim_last_error();

  double t = 0.0, largest = 0.0, difference = 0.0, tension_difference = 0.0, largest_tension = 0.0;
  for (int n = 0; n < 10; ++n) {
    const double tn = t;
    coupled_motion(tn, dof, x, xd);
    double dt = kDt;
    ASSERT_EQ(MoorDyn_Step(system, x.data(), xd.data(), f.data(), &t, &dt), MOORDYN_SUCCESS)
        << moorsim_moordyn_last_error();
    move(x, xd, kDt);
    ASSERT_EQ(moorsim_dynamics_step(native, tn, kDt, nullptr, nullptr, nullptr), MOORSIM_OK)
        << moorsim_last_error();
    double loads[12];
    ASSERT_EQ(moorsim_dynamics_body_loads(native, loads), MOORSIM_OK);
    for (unsigned int i = 0; i < dof; ++i) {
      largest = std::max(largest, std::abs(loads[i]));
      difference = std::max(difference, std::abs(f[i] - loads[i]));
    }
    for (unsigned int l = 0; l < 3; ++l) {
      double mine = 0.0, theirs = 0.0;
      ASSERT_EQ(MoorDyn_GetLineFairTen(MoorDyn_GetLine(system, l + 1), &mine), MOORDYN_SUCCESS);
      ASSERT_EQ(moorsim_dynamics_fairlead_tension(native, static_cast<int>(l), &theirs),
                MOORSIM_OK);
      largest_tension = std::max(largest_tension, theirs);
      tension_difference = std::max(tension_difference, std::abs(mine - theirs));
    }
    // The body where it was sent: MoorDyn's angles and rates read back.
    double r[6], rd[6];
    ASSERT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(system, 1), r, rd), MOORDYN_SUCCESS);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(r[i], x[i] + xd[i] * kDt, kAngleTolerance) << "step " << n << ", DOF " << i;
      EXPECT_EQ(rd[i], xd[i]) << "step " << n << ", DOF " << i;
    }
  }
  // The issue's bound: 1e-12 of the loads (the rotations built by two codes differ by rounding).
  EXPECT_LE(difference, 1e-12 * largest);
  EXPECT_LE(tension_difference, 1e-12 * largest_tension);
  EXPECT_GT(largest, 1e5);          // the lines' and the rods' loads
  EXPECT_GT(largest_tension, 5e3);  // the nylon lines' tension, near 9 kN
  EXPECT_NEAR(t, 0.1, 1e-12);
  // A step from another time is refused with MoorDyn's code and a message.
  double wrong = t + 1.0, dt = kDt;
  EXPECT_EQ(MoorDyn_Step(system, x.data(), xd.data(), f.data(), &wrong, &dt),
            MOORDYN_INVALID_VALUE);
  EXPECT_NE(std::string(moorsim_moordyn_last_error()).find("not the system's time"),
            std::string::npos);
  // Serialized and restored into a fresh system, the coupled objects continue bit for bit.
  size_t bytes = 0;
  ASSERT_EQ(MoorDyn_Serialize(system, &bytes, nullptr), MOORDYN_SUCCESS);
  std::vector<uint64_t> data(bytes / 8);
  ASSERT_EQ(MoorDyn_Serialize(system, nullptr, data.data()), MOORDYN_SUCCESS);
  MoorDyn other = MoorDyn_Create(path.c_str());
  ASSERT_NE(other, nullptr);
  ASSERT_EQ(MoorDyn_Init_NoIC(other, x.data(), xd.data()), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Deserialize(other, data.data()), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  coupled_motion(t, dof, x, xd);
  std::vector<double> f_other(dof);
  double t_other = t;
  ASSERT_EQ(MoorDyn_Step(system, x.data(), xd.data(), f.data(), &t, &dt), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Step(other, x.data(), xd.data(), f_other.data(), &t_other, &dt),
            MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  EXPECT_EQ(f_other, f);
  EXPECT_EQ(t_other, t);
  EXPECT_EQ(MoorDyn_Close(other), MOORDYN_SUCCESS);
  moorsim_system_destroy(native);
  EXPECT_EQ(MoorDyn_Close(system), MOORDYN_SUCCESS);
}

TEST(MoorDynDropIn, CoupledBodyAndRodEqualTheNativeCApi) {
  coupled_bodies_equal_the_native_c_api("Coupled", 6);
}

TEST(MoorDynDropIn, CoupledBodyAndPinnedRodEqualTheNativeCApi) {
  coupled_bodies_equal_the_native_c_api("CoupledPinned", 3);
}

// VTK snapshots: the lines (all, or one) with their node tensions, a rod with its nodes' forces, a
// body's axes, a point; MoorDyn's codes before Init and for a file that cannot be written.
TEST(MoorDynDropIn, VtkSnapshotsOfLinesAndRods) {
  const std::string path = validation_deck("md_BodiesAndRods", "bodies_vtk");
  const fs::path dir = fs::path(path).parent_path();
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr) << moorsim_moordyn_last_error();
  MoorDynLine line = MoorDyn_GetLine(system, 2);
  MoorDynRod rod = MoorDyn_GetRod(system, 1);
  const std::string all = (dir / "all.vtp").string(), one = (dir / "line2.vtp").string(),
                    rod_file = (dir / "rod1.vtp").string();
  EXPECT_EQ(MoorDyn_SaveVTK(system, all.c_str()), MOORDYN_INVALID_VALUE);  // not initialised
  EXPECT_FALSE(fs::exists(all));
  ASSERT_EQ(MoorDyn_Init(system, nullptr, nullptr), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  ASSERT_EQ(MoorDyn_SaveVTK(system, all.c_str()), MOORDYN_SUCCESS) << moorsim_moordyn_last_error();
  ASSERT_EQ(MoorDyn_SaveLineVTK(line, one.c_str()), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_SaveRodVTK(rod, rod_file.c_str()), MOORDYN_SUCCESS);
  const std::string a = read_text(all), b = read_text(one), r = read_text(rod_file);
  // 3 lines of 51 nodes; line 2 alone; rod 1's 4 nodes.
  EXPECT_NE(a.find("NumberOfPoints=\"153\" NumberOfVerts=\"0\" NumberOfLines=\"3\""),
            std::string::npos)
      << a.substr(0, 400);
  EXPECT_NE(b.find("NumberOfPoints=\"51\" NumberOfVerts=\"0\" NumberOfLines=\"1\""),
            std::string::npos);
  EXPECT_NE(r.find("NumberOfPoints=\"4\" NumberOfVerts=\"0\" NumberOfLines=\"1\""),
            std::string::npos);
  EXPECT_NE(a.find("Name=\"tension\""), std::string::npos);
  EXPECT_NE(r.find("Name=\"force\""), std::string::npos);
  // The node tensions written are moorsim's: line 2's fairlead tension appears in its file.
  double fair = 0.0;
  ASSERT_EQ(MoorDyn_GetLineFairTen(line, &fair), MOORDYN_SUCCESS);
  std::array<char, 32> shortest{};  // the writer's text of a number: the shortest that reads back
  const auto end = std::to_chars(shortest.data(), shortest.data() + shortest.size(), fair).ptr;
  const std::string text(shortest.data(), end);
  EXPECT_NE(b.find(" " + text + "\n"), std::string::npos) << text;
  const std::string nowhere = (dir / "missing" / "x.vtp").string();
  EXPECT_EQ(MoorDyn_SaveVTK(system, nowhere.c_str()), MOORDYN_INVALID_OUTPUT_FILE);
  EXPECT_NE(std::string(moorsim_moordyn_last_error()).find(nowhere), std::string::npos);
  EXPECT_EQ(MoorDyn_SaveRodVTK(rod, nowhere.c_str()), MOORDYN_INVALID_OUTPUT_FILE);
  // A body as its three unit axes from the reference point, a point as a vertex with its force.
  MoorDynBody body = MoorDyn_GetBody(system, 1);
  MoorDynPoint point = MoorDyn_GetPoint(system, 2);
  const std::string body_file = (dir / "body1.vtp").string(),
                    point_file = (dir / "point2.vtp").string();
  ASSERT_EQ(MoorDyn_SaveBodyVTK(body, body_file.c_str()), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  ASSERT_EQ(MoorDyn_SavePointVTK(point, point_file.c_str()), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  const std::string bt = read_text(body_file), pt = read_text(point_file);
  EXPECT_NE(bt.find("NumberOfPoints=\"4\" NumberOfVerts=\"0\" NumberOfLines=\"3\""),
            std::string::npos)
      << bt;
  EXPECT_NE(pt.find("NumberOfPoints=\"1\" NumberOfVerts=\"1\" NumberOfLines=\"0\""),
            std::string::npos)
      << pt;
  const auto row = [](const double* v) {
    std::string out = "          ";
    for (int k = 0; k < 3; ++k) {
      std::array<char, 32> c{};
      out += std::string(c.data(), std::to_chars(c.data(), c.data() + c.size(), v[k]).ptr);
      out += k < 2 ? " " : "\n";
    }
    return out;
  };
  // The points written are the body's reference point and the tip of its x axis, the point's
  // position, and its net force.
  double pose[6], rates[6], p[3], f[3];
  ASSERT_EQ(MoorDyn_GetBodyState(body, pose, rates), MOORDYN_SUCCESS);
  const Eigen::Matrix3d rotation = xyz_rotation(pose + 3);
  EXPECT_NE(bt.find(row(pose)), std::string::npos) << bt;
  // After "<Points>" and its DataArray line: the reference point, then the axes' tips.
  std::istringstream points(bt.substr(bt.find("<Points>")));
  std::string skip;
  std::getline(points, skip);
  std::getline(points, skip);
  for (int axis = -1; axis < 3; ++axis) {
    for (int k = 0; k < 3; ++k) {
      double v = 0.0;
      points >> v;
      const double expected = pose[k] + (axis < 0 ? 0.0 : rotation(k, axis));
      EXPECT_NEAR(v, expected, kAngleTolerance) << axis << k;  // R rebuilt from the angles
    }
  }
  ASSERT_EQ(MoorDyn_GetPointPos(point, p), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_GetPointForce(point, f), MOORDYN_SUCCESS);
  EXPECT_NE(pt.find(row(p)), std::string::npos) << pt;
  EXPECT_NE(pt.find(row(f)), std::string::npos) << pt;
  EXPECT_EQ(MoorDyn_SavePointVTK(point, nowhere.c_str()), MOORDYN_INVALID_OUTPUT_FILE);
  EXPECT_EQ(MoorDyn_SaveBodyVTK(body, nowhere.c_str()), MOORDYN_INVALID_OUTPUT_FILE);
  EXPECT_EQ(MoorDyn_UseBodyVTK(body, body_file.c_str()), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_Close(system), MOORDYN_SUCCESS);
}

// Bad indices and NULL pointers on rods and bodies, and the node tension vectors of a line.
TEST(MoorDynDropIn, BodyAndRodGettersCheckTheirArguments) {
  const auto invalid = [](int code) {
    EXPECT_EQ(code, MOORDYN_INVALID_VALUE);
    EXPECT_NE(std::string(moorsim_moordyn_last_error()), "");
  };
  const std::string path = validation_deck("md_BodiesAndRods", "bodies_args");
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr) << moorsim_moordyn_last_error();
  EXPECT_EQ(MoorDyn_GetBody(system, 0), nullptr);  // numbered from 1
  EXPECT_EQ(MoorDyn_GetBody(system, 2), nullptr);
  EXPECT_EQ(MoorDyn_GetRod(system, 0), nullptr);
  EXPECT_EQ(MoorDyn_GetRod(system, 3), nullptr);
  MoorDynBody body = MoorDyn_GetBody(system, 1);
  MoorDynRod rod = MoorDyn_GetRod(system, 1);
  ASSERT_NE(body, nullptr);
  ASSERT_NE(rod, nullptr);
  double v[3], v6[6], m6[6][6];
  for (const int code :
       {MoorDyn_GetRodID(rod, nullptr),          MoorDyn_GetRodType(rod, nullptr),
        MoorDyn_GetRodN(rod, nullptr),           MoorDyn_GetRodNumberNodes(rod, nullptr),
        MoorDyn_GetRodForce(rod, nullptr),       MoorDyn_GetRodM(rod, nullptr),
        MoorDyn_GetRodNodePos(rod, 0, nullptr),  MoorDyn_GetRodNodeVel(rod, 0, nullptr),
        MoorDyn_SaveRodVTK(rod, nullptr),        MoorDyn_GetBodyID(body, nullptr),
        MoorDyn_GetBodyType(body, nullptr),      MoorDyn_GetBodyState(body, nullptr, v6),
        MoorDyn_GetBodyState(body, v6, nullptr), MoorDyn_GetBodyPos(body, nullptr),
        MoorDyn_GetBodyAngle(body, nullptr),     MoorDyn_GetBodyVel(body, nullptr),
        MoorDyn_GetBodyAngVel(body, nullptr),    MoorDyn_GetBodyForce(body, nullptr),
        MoorDyn_GetBodyM(body, nullptr),         MoorDyn_SaveBodyVTK(body, nullptr),
        MoorDyn_UseBodyVTK(body, nullptr)})
    invalid(code);
  // Before Init the rods' nodes, forces and masses and the body's force and mass are not known.
  for (const int code : {MoorDyn_GetRodNodePos(rod, 0, v), MoorDyn_GetRodNodeVel(rod, 0, v),
                         MoorDyn_GetRodForce(rod, v6), MoorDyn_GetRodM(rod, m6),
                         MoorDyn_GetBodyForce(body, v6), MoorDyn_GetBodyM(body, m6)})
    invalid(code);
  ASSERT_EQ(MoorDyn_Init(system, nullptr, nullptr), MOORDYN_SUCCESS)
      << moorsim_moordyn_last_error();
  EXPECT_EQ(MoorDyn_GetRodNodePos(rod, 3, v), MOORDYN_SUCCESS);  // 3 segments: nodes 0 ... 3
  invalid(MoorDyn_GetRodNodePos(rod, 4, v));
  invalid(MoorDyn_GetRodNodeVel(rod, 4, v));
  invalid(MoorDyn_GetRodNodePos(rod, std::numeric_limits<unsigned int>::max(), v));

  // A line's node tensions: along the segments from end A to end B, the two segments' mean at an
  // interior node (whose magnitude is moorsim's node tension), the end segment's at an end.
  MoorDynLine line = MoorDyn_GetLine(system, 1);
  moorsim_system* ms = moorsim_moordyn_handle(system);
  invalid(MoorDyn_GetLineNodeTen(line, 51, v));  // 50 segments: nodes 0 ... 50
  // The same numbers by another sum: 1e-12 relative.
  constexpr double kRounding = 1e-12;
  for (int i = 1; i < 50; ++i) {
    double tension = 0.0;
    ASSERT_EQ(MoorDyn_GetLineNodeTen(line, static_cast<unsigned int>(i), v), MOORDYN_SUCCESS);
    ASSERT_EQ(moorsim_dynamics_node_tension(ms, 0, i, &tension), MOORSIM_OK);
    EXPECT_NEAR(std::hypot(v[0], v[1], v[2]), tension, kRounding * tension) << "node " << i;
  }
  for (const int end : {0, 50}) {
    const int segment = end == 0 ? 0 : 49;
    double a[3], b[3], tension = 0.0;
    ASSERT_EQ(MoorDyn_GetLineNodeTen(line, static_cast<unsigned int>(end), v), MOORDYN_SUCCESS);
    ASSERT_EQ(moorsim_dynamics_node_position(ms, 0, segment, a), MOORSIM_OK);
    ASSERT_EQ(moorsim_dynamics_node_position(ms, 0, segment + 1, b), MOORSIM_OK);
    ASSERT_EQ(moorsim_dynamics_segment_tension(ms, 0, segment, &tension), MOORSIM_OK);
    EXPECT_GT(tension, 0.0);
    const Eigen::Vector3d along = Eigen::Vector3d(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const Eigen::Vector3d expected = tension * along.normalized();
    EXPECT_LE((Eigen::Vector3d(v[0], v[1], v[2]) - expected).norm(), kRounding * tension)
        << "node " << end;
  }
  EXPECT_EQ(MoorDyn_Close(system), MOORDYN_SUCCESS);
}

// Logging: silent by default, the levels as MoorDyn documents them, the log file written.
TEST(MoorDynDropIn, LogFileReceivesErrorsAndMessages) {
  const std::string path = write_deck("oc3_log", kOc3);
  const std::string log = (fs::path(path).parent_path() / "md.log").string();
  MoorDyn system = MoorDyn_Create(path.c_str());
  ASSERT_NE(system, nullptr);
  ASSERT_EQ(MoorDyn_SetLogFile(system, log.c_str()), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Log(system, MOORDYN_MSG_LEVEL, "hello from the driver"), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Log(system, MOORDYN_DBG_LEVEL, "below the level"), MOORDYN_SUCCESS);
  double v[3];
  MoorDyn_GetLineNodePos(MoorDyn_GetLine(system, 1), 0, v);  // not initialised: an error
  MoorDyn_Close(system);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("hello from the driver"), std::string::npos);
  EXPECT_EQ(text.str().find("below the level"), std::string::npos);
  EXPECT_NE(text.str().find("ERR MoorDyn_GetLineNodePos: the system is not initialised"),
            std::string::npos)
      << text.str();
}

}  // namespace
