// Tests of the MoorDyn deck reader: the real decks of ../shared/validation, small decks of each
// layout under tests/data/moordyn, features, and the malformed corpus of
// tests/data/moordyn/malformed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/text.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/line_library.hpp"
#include "moorsim/waves.hpp"
#include "support/csv.hpp"
#include "support/pattern.hpp"

namespace moorsim {
namespace {

namespace fs = std::filesystem;

const std::string kShared = moorsim::testing::shared_path("validation");
const std::string kData = moorsim::testing::source_path("tests/data/moordyn");
const std::string kOc3 = kShared + "/oc3-hywind/lines.txt";
const std::string kLowe = kShared + "/lowe-langley-2006/line.txt";
const std::string kRtest = kShared + "/rtest-moordyn";
const std::string kOc4Semi = kRtest + "/md_5MW_OC4Semi/moordyn.dat";
const std::string kCable = kRtest + "/md_cable/moordyn.dat";
const std::string kCase2 = kRtest + "/md_case2/moordyn.dat";
const std::string kCase5 = kRtest + "/md_case5/moordyn.dat";
const std::string kNodeCheck = kRtest + "/md_Node_Check_N20/test.dat";

ReadOptions with_depth(double depth) {
  ReadOptions o;
  o.depth = depth;
  return o;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_position(const Point& p, double x, double y, double z) {
  EXPECT_EQ(p.position, Eigen::Vector3d(x, y, z)) << "point " << p.id;
}

// Every field of a line type, in the current column order (Cd Ca CdAx CaAx).
void expect_type(const LineType& t, const std::string& name, double d, double m, double ea,
                 double ba, double ei, double cd, double ca, double cdax, double caax) {
  SCOPED_TRACE(name);
  EXPECT_EQ(t.name, name);
  EXPECT_DOUBLE_EQ(t.diameter, d);
  EXPECT_DOUBLE_EQ(t.mass_per_length, m);
  EXPECT_DOUBLE_EQ(t.axial_stiffness, ea);
  EXPECT_DOUBLE_EQ(t.internal_damping, ba);
  EXPECT_DOUBLE_EQ(t.bending_stiffness, ei);
  EXPECT_DOUBLE_EQ(t.drag_normal, cd);
  EXPECT_DOUBLE_EQ(t.added_mass_normal, ca);
  EXPECT_DOUBLE_EQ(t.drag_axial, cdax);
  EXPECT_DOUBLE_EQ(t.added_mass_axial, caax);
  EXPECT_EQ(t.seabed_friction, 0.0);
  EXPECT_TRUE(t.tension_curve.empty());
}

void expect_line(const Line& l, int id, int type, int anchor, int fairlead, double length,
                 int segments, const std::string& outputs) {
  SCOPED_TRACE("line " + std::to_string(id));
  EXPECT_EQ(l.id, id);
  EXPECT_EQ(l.type, type);
  EXPECT_EQ(l.anchor, anchor);
  EXPECT_EQ(l.fairlead, fairlead);
  EXPECT_DOUBLE_EQ(l.unstretched_length, length);
  EXPECT_EQ(l.segments, segments);
  EXPECT_EQ(l.node_outputs, outputs);
}

void expect_channel(const OutputChannel& c, const std::string& name, ChannelObject object, int id,
                    int node, ChannelQuantity quantity, const std::string& unit) {
  SCOPED_TRACE(name);
  EXPECT_EQ(c.name, name);
  EXPECT_EQ(c.object, object);
  EXPECT_EQ(c.id, id);
  if (object == ChannelObject::LineNode) {
    EXPECT_EQ(c.node, node);
  }
  EXPECT_EQ(c.quantity, quantity);
  EXPECT_EQ(c.unit, unit);
}

// The warnings that contain `text`.
int count_warnings(const Deck& deck, const std::string& text) {
  int n = 0;
  for (const auto& w : deck.system.warnings)
    n += w.find(text) != std::string::npos ? 1 : 0;
  return n;
}

// The column names and units of a MoorDyn output file (its lines 7 and 8), without "Time (s)".
std::pair<std::vector<std::string>, std::vector<std::string>> output_header(
    const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> rows;
  while (rows.size() < 8 && std::getline(in, line))
    rows.push_back(line);
  auto words = [](const std::string& s) {
    std::istringstream ss(s);
    std::vector<std::string> out;
    for (std::string w; ss >> w;)
      out.push_back(w);
    if (!out.empty()) out.erase(out.begin());
    return out;
  };
  return {words(rows.at(6)), words(rows.at(7))};
}

using Q = ChannelQuantity;
constexpr auto kNode = ChannelObject::LineNode;
constexpr auto kPoint = ChannelObject::Point;

// --- the real decks
// -------------------------------------------------------------------------------------------

TEST(MoorDynDeck, ReadsOc3Hywind) {
  const Deck deck = read_moordyn_deck(kOc3);
  const System& s = deck.system;
  EXPECT_EQ(deck.format, "moordyn");
  ASSERT_EQ(s.line_types.size(), 1u);
  expect_type(s.line_types[0], "main", 0.09, 77.7066, 384.243e6, -0.8, 0.0, 1.6, 1.0, 0.1, 0.0);
  EXPECT_EQ(s.line_types[0].source.file, kOc3);
  EXPECT_EQ(s.line_types[0].source.line, 6);
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.count(PointKind::Fixed), 3);
  EXPECT_EQ(s.count(PointKind::Vessel), 3);
  expect_position(s.points[1], -426.94, 739.47, -320.0);
  const Point& fair = s.points[3];
  EXPECT_EQ(fair.id, 4);
  EXPECT_EQ(fair.kind, PointKind::Vessel);
  expect_position(fair, 5.2, 0.0, -70.0);
  EXPECT_EQ(fair.mass, 0.0);
  EXPECT_EQ(fair.volume, 0.0);
  EXPECT_EQ(fair.drag_area, 0.0);
  EXPECT_EQ(fair.added_mass, 0.0);
  EXPECT_EQ(fair.source.line, 13);
  ASSERT_EQ(s.lines.size(), 3u);
  for (int k = 0; k < 3; ++k)
    expect_line(s.lines[k], k + 1, 0, k, 3 + k, 902.2, 20, "");
  EXPECT_EQ(s.lines[2].source.line, 21);

  const Environment& e = s.environment;
  EXPECT_EQ(e.depth, 320.0);
  EXPECT_EQ(e.water_density, 1025.0);
  EXPECT_EQ(e.gravity, 9.80665);  // not in the deck: moorsim's default
  EXPECT_EQ(e.seabed_stiffness, 3.0e6);
  EXPECT_EQ(e.seabed_damping, 3.0e5);
  const DynamicsOptions& d = deck.dynamics;
  EXPECT_EQ(d.time_step, 0.002);
  EXPECT_EQ(d.ic_check_interval, 1.0);
  EXPECT_EQ(d.ic_max_time, 100.0);
  EXPECT_EQ(d.initial_condition, InitialCondition::DynamicRelaxation);
  EXPECT_EQ(d.ic_drag_scale, 4.0);
  EXPECT_EQ(d.ic_threshold, 0.001);
  EXPECT_EQ(d.scheme, TimeScheme::RK2);
  EXPECT_TRUE(deck.outputs.empty());
  EXPECT_TRUE(deck.extra_options.empty());
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0], kOc3 + ":23: option 'writeLog' has no effect in moorsim (yet)");
  EXPECT_EQ(s.warnings[1], kOc3 + ":33: option 'disableOutTime' has no effect in moorsim (yet)");
}

TEST(MoorDynDeck, ReadsTheOrcaFlexChainDecks) {
  struct Case {
    const char* file;
    double anchor_x, depth, length;
    int segments;
  };
  for (const Case& c :
       {Case{"WD0050_Chain.txt", 400, 50, 410, 41}, Case{"WD0200_Chain.txt", 700, 200, 760, 76},
        Case{"WD0600_Chain.txt", 1500, 600, 1700, 170}}) {
    SCOPED_TRACE(c.file);
    const std::string path = kShared + "/orcaflex-chain/" + c.file;
    const Deck deck = read_moordyn_deck(path);
    const System& s = deck.system;
    ASSERT_EQ(s.line_types.size(), 1u);
    expect_type(s.line_types[0], "chain", 0.252, 390.0, 1.674e9, -1.0, 0.0, 1.37, 1.0, 0.64, 0.0);
    ASSERT_EQ(s.points.size(), 2u);
    EXPECT_EQ(s.points[0].kind, PointKind::Fixed);
    expect_position(s.points[0], c.anchor_x, 0.0, -c.depth);
    EXPECT_EQ(s.points[1].kind, PointKind::Vessel);
    expect_position(s.points[1], 0.0, 0.0, 0.0);
    ASSERT_EQ(s.lines.size(), 1u);
    expect_line(s.lines[0], 1, 0, 0, 1, c.length, c.segments, "");
    EXPECT_EQ(s.environment.depth, c.depth);
    EXPECT_EQ(s.environment.seabed_stiffness, 1.0e5);
    EXPECT_EQ(s.environment.seabed_damping, 1.0e4);
    EXPECT_EQ(deck.dynamics.time_step, DynamicsOptions{}.time_step);  // no dtM: the default
    EXPECT_EQ(deck.dynamics.ic_threshold, 1.0e-4);
    EXPECT_EQ(deck.dynamics.ic_max_time, 100.0);
    // The seabed friction sets both coefficients; cfl, writeLog and disableOutTime only warn.
    ASSERT_EQ(deck.extra_options.size(), 1u);
    EXPECT_EQ(deck.extra_options[0].first, "FrictionCoefficient");
    EXPECT_EQ(deck.extra_options[0].second, 0.5);
    EXPECT_EQ(s.environment.friction_axial, 0.5);
    EXPECT_EQ(s.environment.friction_transverse, 0.5);
    EXPECT_EQ(s.warnings.size(), 3u);
    EXPECT_EQ(count_warnings(deck, ":18: option 'cfl' has no effect in moorsim (yet)"), 1);
  }
}

// A deck without OUTPUTS gets FAIRTEN<id> and ANCHTEN<id> of every line (the OrcaFlex chain decks
// have one line); one with OUTPUTS gets exactly those. Header names in MoorDyn's spelling.
TEST(MoorDynDeck, DefaultOutputChannelsAndHeaderNames) {
  const Deck chain = read_deck(kShared + "/orcaflex-chain/WD0050_Chain.txt");
  ASSERT_TRUE(chain.outputs.empty());
  const std::vector<OutputChannel> channels = output_channels(chain);
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channels[0].name, "FAIRTEN1");
  EXPECT_EQ(channels[0].node, -1);
  EXPECT_EQ(channels[1].name, "ANCHTEN1");
  EXPECT_EQ(channels[1].node, 0);
  for (const OutputChannel& c : channels) {
    EXPECT_EQ(c.object, ChannelObject::LineNode);
    EXPECT_EQ(c.quantity, ChannelQuantity::Tension);
    EXPECT_EQ(c.id, 1);
  }
  const Deck case5 = read_deck(kCase5);
  ASSERT_FALSE(case5.outputs.empty());
  ASSERT_EQ(output_channels(case5).size(), case5.outputs.size());
  for (std::size_t i = 0; i < case5.outputs.size(); ++i)
    EXPECT_EQ(output_channels(case5)[i].name, case5.outputs[i].name);

  EXPECT_EQ(channel_header_name("Con4Fx"), "P4FX");
  EXPECT_EQ(channel_header_name("Connect2FZ"), "P2FZ");
  EXPECT_EQ(channel_header_name("point3px"), "P3PX");
  EXPECT_EQ(channel_header_name("FairTen1"), "FAIRTEN1");
  EXPECT_EQ(channel_header_name("L1N10T"), "L1N10T");
  EXPECT_EQ(channel_header_name("Conveyor"), "CONVEYOR");  // no point number: left as it is
  EXPECT_EQ(channel_header_name("Con"), "CON");
}

TEST(MoorDynDeck, ReadsLoweLangleyWithItsPreambleOptionAndScheme) {
  const Deck deck = read_moordyn_deck(kLowe);
  const System& s = deck.system;
  expect_type(s.line_types.at(0), "main", 0.396, 165.0, 500.0e6, -0.5, 120.8e3, 1.0, 1.0, 0.0, 0.0);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].kind, PointKind::Vessel);  // "Coupled"
  expect_position(s.points[1], 0.0, 0.0, -5.0);
  expect_line(s.lines.at(0), 1, 0, 0, 1, 170.0, 68, "");
  EXPECT_EQ(s.environment.depth, 100.0);
  EXPECT_EQ(s.environment.water_density, 1000.0);
  EXPECT_EQ(s.environment.gravity, 9.807);
  EXPECT_EQ(deck.dynamics.ic_drag_scale, 5.0);
  EXPECT_EQ(deck.dynamics.ic_max_time, 30.0);
  EXPECT_EQ(deck.dynamics.ic_threshold, 5e-3);
  // MoorDyn's implicit midpoint scheme is not in moorsim: RK2, and a warning that says so.
  EXPECT_EQ(deck.dynamics.scheme, TimeScheme::RK2);
  EXPECT_EQ(
      count_warnings(deck,
                     ":24: option 'tScheme': MoorDyn's time scheme 'midpoint5' is "
                     "not available in moorsim (it supports RK2, RK4 and GenAlpha); using RK2"),
      1);
  // "True Echo" in the preamble is read as the option it is.
  EXPECT_EQ(s.warnings.at(0), kLowe + ":2: option 'Echo' has no effect in moorsim (yet)");
  for (const char* name : {"writeLog", "WaveKin", "disableOutTime"})
    EXPECT_EQ(count_warnings(deck, std::string("option '") + name + "' has no effect"), 1) << name;
  // ICgenDynamic 0: MoorDyn's stationary solver, here the lumped-mass statics.
  EXPECT_EQ(count_warnings(deck, "option 'ICgenDynamic' has no effect"), 0);
  EXPECT_EQ(deck.dynamics.initial_condition, InitialCondition::Static);
}

TEST(MoorDynDeck, ReadsTheOc4SemiRegressionDeck) {
  // The deck has no WtrDpth: MoorDyn-F takes it from the driver (200 m), moorsim from ReadOptions.
  EXPECT_EQ(error_of([&] { read_moordyn_deck(kOc4Semi); }),
            kOc4Semi + ":23: no water depth: give WtrDpth in OPTIONS or pass --depth");
  const Deck deck = read_moordyn_deck(kOc4Semi, with_depth(200.0));
  const System& s = deck.system;
  expect_type(s.line_types.at(0), "main", 0.0766, 113.35, 7.536e8, -1.0, 0.0, 2.0, 0.8, 0.4, 0.25);
  ASSERT_EQ(s.points.size(), 6u);
  expect_position(s.points[4], -40.868, 0.0, -14.0);
  EXPECT_EQ(s.points[4].kind, PointKind::Vessel);
  for (int k = 0; k < 3; ++k)
    expect_line(s.lines.at(k), k + 1, 0, k, 3 + k, 835.35, 20, "");
  EXPECT_EQ(s.environment.depth, 200.0);
  EXPECT_EQ(deck.dynamics.time_step, 0.001);
  EXPECT_EQ(deck.dynamics.ic_check_interval, 2.0);
  EXPECT_EQ(deck.dynamics.ic_max_time, 60.0);
  EXPECT_EQ(deck.dynamics.ic_threshold, 0.01);
  ASSERT_EQ(deck.outputs.size(), 36u);
  expect_channel(deck.outputs[0], "FairTen1", kNode, 1, -1, Q::Tension, "(N)");
  expect_channel(deck.outputs[5], "AnchTen3", kNode, 3, 0, Q::Tension, "(N)");
  expect_channel(deck.outputs[7], "L2N10T", kNode, 2, 10, Q::Tension, "(N)");
  expect_channel(deck.outputs[9], "Con4Fx", kPoint, 4, 0, Q::ForceX, "(N)");
  expect_channel(deck.outputs[17], "Con6Fz", kPoint, 6, 0, Q::ForceZ, "(N)");
  expect_channel(deck.outputs[20], "L1N19Pz", kNode, 1, 19, Q::PositionZ, "(m)");
  expect_channel(deck.outputs[35], "Con6Pz", kPoint, 6, 0, Q::PositionZ, "(m)");
  EXPECT_EQ(deck.outputs[35].source.line, 67);
  // MoorDyn renames Con<n> to P<n> in its header; the units agree channel by channel.
  const auto header = output_header(kRtest + "/md_5MW_OC4Semi/expected.MD.out.EXCERPT");
  ASSERT_EQ(header.second.size(), deck.outputs.size());
  for (std::size_t i = 0; i < deck.outputs.size(); ++i)
    EXPECT_EQ(deck.outputs[i].unit, header.second[i]) << deck.outputs[i].name;
  EXPECT_EQ(s.warnings.size(), 1u);  // FALSE Echo
}

TEST(MoorDynDeck, ReadsTheCableDeckWithCurrentColumnsUnderLineDictionary) {
  const Deck deck = read_moordyn_deck(kCable);  // CRLF, no newline after the last line
  const System& s = deck.system;
  ASSERT_EQ(s.line_types.size(), 2u);
  expect_type(s.line_types[0], "cable", 0.175, 40.0, 751e6, -0.8, 0.0, 1.0, 0.0, 1.2, 0.008);
  expect_type(s.line_types[1], "buoyancy", 0.26, 40.0, 751e6, -0.8, 0.0, 1.0, 0.0, 1.2, 0.008);
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.count(PointKind::Free), 2);
  expect_position(s.points[2], -100.0, 0.0, -300.0);
  expect_line(s.lines.at(0), 1, 0, 0, 1, 600.0, 30, "p");
  expect_line(s.lines.at(1), 2, 1, 1, 2, 300.0, 20, "p");
  expect_line(s.lines.at(2), 3, 0, 2, 3, 280.0, 20, "p");
  EXPECT_EQ(s.environment.depth, 600.0);
  EXPECT_EQ(s.environment.seabed_stiffness, 1.5e5);  // kb
  EXPECT_EQ(s.environment.seabed_damping, 1e4);      // cb
  EXPECT_EQ(deck.dynamics.ic_max_time, 0.0);
  EXPECT_EQ(deck.dynamics.initial_condition, InitialCondition::Catenary);
  EXPECT_EQ(deck.dynamics.output_interval, 0.01);
  ASSERT_EQ(deck.outputs.size(), 2u);
  expect_channel(deck.outputs[0], "FAIRTEN1", kNode, 1, -1, Q::Tension, "(N)");
  expect_channel(deck.outputs[1], "LINE3NAPZ", kNode, 3, 0, Q::PositionZ, "(m)");
  const auto header = output_header(kRtest + "/md_cable/expected.MD.out.EXCERPT");
  EXPECT_EQ(header.first, (std::vector<std::string>{"FAIRTEN1", "LINE3NAPZ"}));
}

TEST(MoorDynDeck, ReadsCase2WithItsFreePoint) {
  const Deck deck = read_moordyn_deck(kCase2);
  const System& s = deck.system;
  ASSERT_EQ(s.line_types.size(), 2u);
  expect_type(s.line_types[0], "main", 0.333, 685.0, 3.27e9, -1.0, 0.0, 1.0, 0.27, 1.0, 0.2);
  expect_type(s.line_types[1], "rope", 0.33, 100.0, 3.27e9, -1.0, 0.0, 1.0, 0.27, 1.0, 0.2);
  ASSERT_EQ(s.points.size(), 3u);
  const Point& free = s.points[1];
  EXPECT_EQ(free.id, 2);
  EXPECT_EQ(free.kind, PointKind::Free);
  expect_position(free, -400.0, 0.0, -100.0);
  EXPECT_EQ(free.mass, 0.0);
  EXPECT_EQ(free.volume, 0.0);
  EXPECT_EQ(free.source.line, 12);
  EXPECT_EQ(s.points[2].kind, PointKind::Fixed);  // a fixed point at the surface
  expect_position(s.points[2], 0.0, 0.0, 0.0);
  // Columns "AttachAnch NodeFair" before UnstrLen: the current order.
  expect_line(s.lines.at(0), 1, 0, 0, 1, 500.0, 24, "p");
  expect_line(s.lines.at(1), 2, 1, 1, 2, 350.0, 10, "p");
  EXPECT_EQ(s.environment.depth, 200.0);
  EXPECT_EQ(deck.dynamics.initial_condition, InitialCondition::Catenary);
  EXPECT_EQ(deck.dynamics.output_interval, 0.1);
  ASSERT_EQ(deck.outputs.size(), 2u);
  expect_channel(deck.outputs[0], "FAIRTEN2", kNode, 2, -1, Q::Tension, "(N)");
  expect_channel(deck.outputs[1], "Line1NBPZ", kNode, 1, -1, Q::PositionZ, "(m)");
  const auto header = output_header(kRtest + "/md_case2/expected.MD.out");
  ASSERT_EQ(header.first.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(detail::to_lower(header.first[i]), detail::to_lower(deck.outputs[i].name));
    EXPECT_EQ(header.second[i], deck.outputs[i].unit);
  }
}

TEST(MoorDynDeck, ReadsCase5) {
  const Deck deck = read_moordyn_deck(kCase5);
  const System& s = deck.system;
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].kind, PointKind::Vessel);  // "Coupled"
  expect_line(s.lines.at(0), 1, 0, 0, 1, 850.0, 40, "p");
  EXPECT_EQ(deck.dynamics.initial_condition, InitialCondition::Catenary);
  ASSERT_EQ(deck.outputs.size(), 1u);
  expect_channel(deck.outputs[0], "FAIRTEN1", kNode, 1, -1, Q::Tension, "(N)");
}

TEST(MoorDynDeck, ReadsNodeCheckAndItsChannels) {
  const Deck deck = read_moordyn_deck(kNodeCheck);
  const System& s = deck.system;
  expect_type(s.line_types.at(0), "chain", 0.216, 286.56, 1229760000.0, -1.0, 0.0, 2.0, 0.8, 0.4,
              0.25);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.count(PointKind::Fixed), 2);
  // AttachA is point 2 (the deeper one), AttachB point 1.
  expect_line(s.lines.at(0), 1, 0, 1, 0, 1800.0, 20, "");
  EXPECT_EQ(deck.dynamics.time_step, 0.00005);
  EXPECT_EQ(deck.dynamics.output_interval, 0.2);
  EXPECT_EQ(s.environment.depth, 600.0);
  ASSERT_EQ(deck.outputs.size(), 17u);
  expect_channel(deck.outputs[0], "CON1FX", kPoint, 1, 0, Q::ForceX, "(N)");
  expect_channel(deck.outputs[5], "CON2FZ", kPoint, 2, 0, Q::ForceZ, "(N)");
  expect_channel(deck.outputs[6], "L1N20PX", kNode, 1, 20, Q::PositionX, "(m)");
  expect_channel(deck.outputs[9], "L1N9PX", kNode, 1, 9, Q::PositionX, "(m)");
  expect_channel(deck.outputs[10], "L1N10PY", kNode, 1, 10, Q::PositionY, "(m)");
  expect_channel(deck.outputs[12], "L1N10T", kNode, 1, 10, Q::Tension, "(N)");
  expect_channel(deck.outputs[16], "L1N1T", kNode, 1, 1, Q::Tension, "(N)");
  EXPECT_EQ(deck.outputs[16].source.line, 44);
  // MoorDyn's own output header names the same channels with the same units.
  const auto header = output_header(kRtest + "/md_Node_Check_N20/expected.MD.out");
  ASSERT_EQ(header.first.size(), deck.outputs.size());
  for (std::size_t i = 0; i < deck.outputs.size(); ++i) {
    EXPECT_EQ(header.first[i], deck.outputs[i].name);
    EXPECT_EQ(header.second[i], deck.outputs[i].unit) << deck.outputs[i].name;
  }
  EXPECT_EQ(s.warnings.size(), 1u);  // FALSE Echo
}

TEST(MoorDynDeck, ReadDeckTellsMapFromMoorDynForEveryRealDeck) {
  const std::vector<std::pair<std::string, ReadOptions>> moordyn = {
      {kOc3, {}},
      {kShared + "/orcaflex-chain/WD0050_Chain.txt", {}},
      {kShared + "/orcaflex-chain/WD0200_Chain.txt", {}},
      {kShared + "/orcaflex-chain/WD0600_Chain.txt", {}},
      {kLowe, {}},
      {kOc4Semi, with_depth(200.0)},
      {kCable, {}},
      {kCase2, {}},
      {kCase5, {}},
      {kNodeCheck, {}},
      {kData + "/current_small.dat", {}},
      {kData + "/older_small.dat", {}},
      {kData + "/older_counts.dat", {}},
      {kData + "/first_generation.dat", {}},
  };
  for (const auto& [path, options] : moordyn) {
    SCOPED_TRACE(path);
    const Deck a = read_deck(path, options);
    EXPECT_EQ(a.format, "moordyn");
    const Deck b = read_moordyn_deck(path, options);
    ASSERT_EQ(a.system.points.size(), b.system.points.size());
    EXPECT_EQ(a.outputs.size(), b.outputs.size());
    EXPECT_EQ(a.system.warnings, b.system.warnings);
  }
  for (const char* map : {"OC3Hywind_MAP.dat", "OC4DeepCwindSemi_MAP.dat"}) {
    SCOPED_TRACE(map);
    EXPECT_EQ(read_deck(kShared + "/map/" + map, with_depth(320.0)).format, "map");
  }
}

// --- decks of each layout
// -------------------------------------------------------------------------------------

TEST(MoorDynDeck, CurrentLayoutSmallDeck) {
  const std::string path = kData + "/current_small.dat";
  const Deck deck = read_moordyn_deck(path);
  const System& s = deck.system;
  ASSERT_EQ(s.line_types.size(), 2u);
  expect_type(s.line_types[0], "chain", 0.12, 250.0, 1.2e9, -0.8, 0.0, 2.4, 1.0, 0.4, 0.5);
  // EA as a file name: the tension-strain table beside the deck, EA its first slope.
  const LineType& poly = s.line_types[1];
  EXPECT_EQ(poly.name, "poly");
  ASSERT_EQ(poly.tension_curve.size(), 4u);
  EXPECT_EQ(poly.tension_curve[0].strain, 0.0);
  EXPECT_EQ(poly.tension_curve[0].tension, 0.0);
  EXPECT_EQ(poly.tension_curve[3].strain, 0.05);
  EXPECT_EQ(poly.tension_curve[3].tension, 8.0e6);
  EXPECT_DOUBLE_EQ(poly.axial_stiffness, 1.0e8);
  EXPECT_EQ(poly.internal_damping, 1.5e4);
  EXPECT_EQ(poly.bending_stiffness, 10.0);
  EXPECT_EQ(poly.drag_normal, 1.2);
  EXPECT_EQ(poly.added_mass_normal, 0.9);
  EXPECT_EQ(poly.drag_axial, 0.05);
  EXPECT_EQ(poly.added_mass_axial, 0.1);

  ASSERT_EQ(s.points.size(), 5u);
  const Point& buoy = s.points[1];
  EXPECT_EQ(buoy.kind, PointKind::Free);
  expect_position(buoy, -300.0, 0.0, -100.0);
  EXPECT_EQ(buoy.mass, 5000.0);
  EXPECT_EQ(buoy.volume, 1.5);
  EXPECT_EQ(buoy.drag_area, 2.0);
  EXPECT_EQ(buoy.added_mass, 0.8);
  EXPECT_TRUE(buoy.external_force.isZero(0.0));
  EXPECT_EQ(s.points[3].kind, PointKind::Fixed);   // "Anchor"
  EXPECT_EQ(s.points[4].kind, PointKind::Vessel);  // "Coupled"
  expect_line(s.lines.at(0), 1, 0, 0, 1, 320.0, 16, "pt");
  expect_line(s.lines.at(1), 2, 1, 1, 2, 300.5, 12, "");
  expect_line(s.lines.at(2), 3, 0, 3, 4, 540.0, 26, "p");

  const Environment& e = s.environment;
  EXPECT_EQ(e.depth, 150.0);
  EXPECT_EQ(e.water_density, 1000.0);
  EXPECT_EQ(e.gravity, 9.81);
  EXPECT_EQ(e.seabed_stiffness, 1.5e6);
  EXPECT_EQ(e.seabed_damping, 2.5e5);
  const DynamicsOptions& d = deck.dynamics;
  EXPECT_EQ(d.time_step, 0.0005);
  EXPECT_EQ(d.scheme, TimeScheme::RK4);
  EXPECT_EQ(d.ic_check_interval, 0.5);
  EXPECT_EQ(d.ic_max_time, 30.0);
  EXPECT_EQ(d.ic_drag_scale, 3.0);
  EXPECT_EQ(d.ic_threshold, 0.002);
  EXPECT_EQ(d.output_interval, 0.25);
  EXPECT_EQ(deck.extra_options, (std::vector<std::pair<std::string, double>>{
                                    {"FrictionCoefficient", 0.3}, {"FricDamp", 150.0}}));
  EXPECT_EQ(s.environment.friction_axial, 0.3);  // FrictionCoefficient applies; FricDamp only warns
  ASSERT_EQ(s.warnings.size(), 3u);
  EXPECT_EQ(s.warnings[0], path + ":23: option 'writeLog' has no effect in moorsim (yet)");
  EXPECT_NE(s.warnings[1].find(":37: option 'FricDamp' has no effect in moorsim: sticking"),
            std::string::npos);
  EXPECT_EQ(s.warnings[2], path + ":38: option 'disableOutTime' has no effect in moorsim (yet)");

  // Several channels a row, commas, quotes, any case, a comment.
  ASSERT_EQ(deck.outputs.size(), 14u);
  const auto& o = deck.outputs;
  expect_channel(o[0], "FairTen1", kNode, 1, -1, Q::Tension, "(N)");
  expect_channel(o[1], "AnchTen1", kNode, 1, 0, Q::Tension, "(N)");
  expect_channel(o[2], "FAIRTEN3", kNode, 3, -1, Q::Tension, "(N)");
  expect_channel(o[3], "L1N8T", kNode, 1, 8, Q::Tension, "(N)");
  expect_channel(o[4], "Line2NBPZ", kNode, 2, -1, Q::PositionZ, "(m)");
  expect_channel(o[5], "Line2NAVX", kNode, 2, 0, Q::VelocityX, "(m/s)");
  expect_channel(o[6], "L3N26AX", kNode, 3, 26, Q::AccelerationX, "(m/s^2)");
  expect_channel(o[7], "Point2PZ", kPoint, 2, 0, Q::PositionZ, "(m)");
  expect_channel(o[8], "P2VX", kPoint, 2, 0, Q::VelocityX, "(m/s)");
  expect_channel(o[9], "CON5FX", kPoint, 5, 0, Q::ForceX, "(N)");
  expect_channel(o[10], "Connect5FY", kPoint, 5, 0, Q::ForceY, "(N)");
  expect_channel(o[11], "con5fz", kPoint, 5, 0, Q::ForceZ, "(N)");
  expect_channel(o[12], "L1N0FX", kNode, 1, 0, Q::ForceX, "(N)");
  expect_channel(o[13], "LINE1TENB", kNode, 1, -1, Q::Tension, "(N)");
  EXPECT_EQ(o[2].source.line, 40);
  EXPECT_EQ(o[13].source.line, 45);
}

// The older (OpenFAST MoorDyn-F) order of the line-type coefficients is Can Cat Cdn Cdt.
TEST(MoorDynDeck, OlderLayoutColumnOrder) {
  const std::string path = kData + "/older_small.dat";
  const Deck deck = read_moordyn_deck(path);
  const System& s = deck.system;
  const LineType& t = s.line_types.at(0);
  EXPECT_EQ(t.name, "nylon");
  EXPECT_EQ(t.diameter, 0.124);
  EXPECT_EQ(t.mass_per_length, 13.76);
  EXPECT_EQ(t.axial_stiffness, 2515288.0);
  EXPECT_EQ(t.internal_damping, -0.8);
  EXPECT_EQ(t.added_mass_normal, 1.1);  // Can
  EXPECT_EQ(t.added_mass_axial, 0.2);   // Cat
  EXPECT_EQ(t.drag_normal, 1.6);        // Cdn
  EXPECT_EQ(t.drag_axial, 0.05);        // Cdt
  EXPECT_EQ(t.bending_stiffness, 0.0);  // no EI column
  // Node Type X Y Z M V FX FY FZ CdA CA.
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.points[0].kind, PointKind::Vessel);
  EXPECT_EQ(s.points[1].kind, PointKind::Fixed);  // "Fix"
  const Point& p = s.points[2];
  EXPECT_EQ(p.kind, PointKind::Free);  // "Connect"
  expect_position(p, 130.0, 0.0, -50.0);
  EXPECT_EQ(p.mass, 50.0);
  EXPECT_EQ(p.volume, 0.02);
  EXPECT_EQ(p.external_force, Eigen::Vector3d(10.0, -5.0, 2.0));
  EXPECT_EQ(p.drag_area, 1.2);
  EXPECT_EQ(p.added_mass, 0.7);
  // Line LineType UnstrLen NumSegs NodeAnch NodeFair Flags/Outputs.
  expect_line(s.lines.at(0), 1, 0, 1, 2, 150.0, 10, "p");
  expect_line(s.lines.at(1), 2, 0, 2, 0, 145.0, 8, "");
  expect_line(s.lines.at(2), 3, 0, 3, 0, 285.0, 20, "tc");
  EXPECT_EQ(s.environment.depth, 70.0);
  EXPECT_EQ(deck.dynamics.initial_condition, InitialCondition::Catenary);
  ASSERT_EQ(deck.outputs.size(), 6u);
  expect_channel(deck.outputs[2], "AnchTen3", kNode, 3, 0, Q::Tension, "(N)");
  expect_channel(deck.outputs[3], "Con1px", kPoint, 1, 0, Q::PositionX, "(m)");
  expect_channel(deck.outputs[4], "Con3Fz", kPoint, 3, 0, Q::ForceZ, "(N)");
  expect_channel(deck.outputs[5], "L1N5T", kNode, 1, 5, Q::Tension, "(N)");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

TEST(MoorDynDeck, OlderLayoutWithCountRowsMatchesTheCurrentOc4Deck) {
  // The same OC4 system in MoorDyn-F v1's layout (count rows, Can Cat Cdn Cdt) and in the current
  // one: every value agrees.
  const Deck older = read_moordyn_deck(kData + "/older_counts.dat");
  const Deck current = read_moordyn_deck(kOc4Semi, with_depth(200.0));
  const LineType& a = older.system.line_types.at(0);
  const LineType& b = current.system.line_types.at(0);
  expect_type(a, b.name, b.diameter, b.mass_per_length, b.axial_stiffness, b.internal_damping,
              b.bending_stiffness, b.drag_normal, b.added_mass_normal, b.drag_axial,
              b.added_mass_axial);
  ASSERT_EQ(older.system.points.size(), current.system.points.size());
  for (std::size_t i = 0; i < older.system.points.size(); ++i) {
    EXPECT_EQ(older.system.points[i].kind, current.system.points[i].kind);
    EXPECT_EQ(older.system.points[i].position, current.system.points[i].position);
  }
  ASSERT_EQ(older.system.lines.size(), 3u);
  for (int k = 0; k < 3; ++k)
    expect_line(older.system.lines[k], k + 1, 0, k, 3 + k, 835.35, 20, "");
  EXPECT_EQ(older.dynamics.ic_check_interval, current.dynamics.ic_check_interval);
  ASSERT_EQ(older.outputs.size(), 7u);
  expect_channel(older.outputs[4], "Con4Fx", kPoint, 4, 0, Q::ForceX, "(N)");
}

TEST(MoorDynDeck, FirstGenerationLayout) {
  const std::string path = kData + "/first_generation.dat";
  const Deck deck = read_moordyn_deck(path);
  const System& s = deck.system;
  const LineType& t = s.line_types.at(0);
  EXPECT_EQ(t.added_mass_normal, 1.0);  // Can
  EXPECT_EQ(t.added_mass_axial, 0.0);   // Cat
  EXPECT_EQ(t.drag_normal, 1.6);        // Cdn
  EXPECT_EQ(t.drag_axial, 0.05);        // Cdt
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.count(PointKind::Vessel), 3);
  expect_position(s.points[3], -133.5, 231.23, -70.0);
  // ID Type UnstrLen NumSegs NodeAnch NodeFair Flags: anchors 2, 4, 6; fairleads 1, 3, 5.
  for (int k = 0; k < 3; ++k)
    expect_line(s.lines.at(k), k + 1, 0, 2 * k + 1, 2 * k, 300.0, 50, "p");
  // MoorDyn v1's option names.
  EXPECT_EQ(s.environment.seabed_stiffness, 3.0e6);  // kb
  EXPECT_EQ(s.environment.seabed_damping, 3.0e5);    // cb
  EXPECT_EQ(deck.dynamics.ic_drag_scale, 5.0);       // ICDfac
  EXPECT_EQ(deck.dynamics.ic_threshold, 0.001);      // ICthresh
  EXPECT_EQ(deck.dynamics.ic_max_time, 0.0);         // ICTmax
  EXPECT_EQ(deck.dynamics.initial_condition, InitialCondition::Catenary);
  EXPECT_TRUE(deck.outputs.empty());
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], path + ":3: option 'Echo' has no effect in moorsim (yet)");
}

// --- features
// -------------------------------------------------------------------------------------------------

std::string slurp(const std::string& path) {
  return detail::read_text_file(path);
}

TEST(MoorDynDeck, CrlfAndLfReadTheSame) {
  const std::string lf = slurp(kData + "/current_small.dat");
  std::string crlf;
  for (char c : lf) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  // parse_moordyn_deck resolves the EA file against the name's folder.
  const Deck a = parse_moordyn_deck(lf, kData + "/lf.dat");
  const Deck b = parse_moordyn_deck(crlf, kData + "/crlf.dat");
  ASSERT_EQ(a.system.points.size(), b.system.points.size());
  for (std::size_t i = 0; i < a.system.points.size(); ++i)
    EXPECT_EQ(a.system.points[i].position, b.system.points[i].position);
  ASSERT_EQ(a.outputs.size(), b.outputs.size());
  for (std::size_t i = 0; i < a.outputs.size(); ++i)
    EXPECT_EQ(a.outputs[i].name, b.outputs[i].name);
  EXPECT_EQ(a.system.lines[0].node_outputs, b.system.lines[0].node_outputs);
  EXPECT_EQ(b.system.line_types[1].tension_curve.size(), 4u);
}

TEST(MoorDynDeck, TensionStrainFilesAreFoundFromTheDeckFolder) {
  const std::string text = slurp(kData + "/current_small.dat");
  const auto with_ea = [&](const std::string& ea) {
    std::string t = text;
    t.replace(t.find("poly_curve.txt"), std::string("poly_curve.txt").size(), ea);
    return t;
  };
  for (const std::string& ea : {std::string("./poly_curve.txt"), kData + "/poly_curve.txt",
                                std::string("../moordyn/poly_curve.txt")}) {
    SCOPED_TRACE(ea);
    const Deck deck = parse_moordyn_deck(with_ea(ea), kData + "/elsewhere.dat");
    EXPECT_EQ(deck.system.line_types[1].tension_curve.size(), 4u);
    EXPECT_DOUBLE_EQ(deck.system.line_types[1].axial_stiffness, 1.0e8);
  }
  // A token meant as a number stays a number error when no such file exists.
  EXPECT_EQ(error_of([&] { parse_moordyn_deck(with_ea("1.0D8"), kData + "/x.dat"); }),
            kData + "/x.dat:7: column EA: expected a number, got '1.0D8'");
}

// A small current-layout deck with the given OPTIONS and OUTPUTS rows.
std::string small_deck(
    const std::string& options, const std::string& outputs = "",
    const std::string& points = "1 Fixed 853.87 0 -320 0 0 0 0\n2 Vessel 5.2 0 -70 0 0 0 0\n",
    const std::string& lines = "1 main 1 2 902.2 20 -\n") {
  return "--- MoorDyn Input File ---\n"
         "--- LINE TYPES ---\n"
         "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
         "(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)\n"
         "main 0.09 77.7066 384.243E6 -0.8 0 1.6 1.0 0.1 0.0\n"
         "--- POINTS ---\n"
         "ID Attachment X Y Z Mass Volume CdA Ca\n"
         "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n" +
         points +
         "--- LINES ---\n"
         "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
         "(#) (name) (#) (#) (m) (-) (-)\n" +
         lines + "--- OPTIONS ---\n" + options + "--- OUTPUTS ---\n" + outputs;
}
constexpr int kOptionsLine = 15;  // the OPTIONS section line of small_deck()

// Issue 19: moorsim's compact `waves` row in OPTIONS, read into the environment's sea state;
// bad values name file, line and setting.
TEST(MoorDynDeck, WavesRowMakesTheSeaState) {
  const Deck deck = parse_moordyn_deck(
      small_deck("320 WtrDpth\nwaves jonswap 6 10 3.3 30 7 components=50 stretching=wheeler\n"),
      "w.dat");
  ASSERT_TRUE(deck.system.environment.waves);
  const SeaState& sea = *deck.system.environment.waves;
  EXPECT_EQ(sea.options().kind, WaveKind::Jonswap);
  EXPECT_EQ(sea.options().height, 6.0);
  EXPECT_EQ(sea.options().period, 10.0);
  EXPECT_EQ(sea.options().gamma, 3.3);
  EXPECT_NEAR(sea.options().direction, std::numbers::pi / 6.0, 1e-15);
  EXPECT_EQ(sea.options().seed, 7u);
  EXPECT_EQ(sea.options().stretching, WaveStretching::Wheeler);
  EXPECT_EQ(sea.components().size(), 50u);
  EXPECT_EQ(sea.depth(), 320.0);
  const Deck regular =
      parse_moordyn_deck(small_deck("320 WtrDpth\nwaves regular 2 8 0 90\n"), "w.dat");
  ASSERT_TRUE(regular.system.environment.waves);
  EXPECT_EQ(regular.system.environment.waves->components().size(), 1u);
  EXPECT_NEAR(regular.system.environment.waves->components()[0].phase, std::numbers::pi / 2, 1e-15);
  const std::string at = "w.dat:" + std::to_string(kOptionsLine + 2) + ": ";
  const auto error = [](const std::string& row) {
    try {
      parse_moordyn_deck(small_deck("320 WtrDpth\n" + row + "\n"), "w.dat");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("waves jonswap -1 10 3.3"),
            at + "waves: height (Hs) must be positive and finite, got -1");
  EXPECT_EQ(error("waves jonswap 6 0 3.3"),
            at + "waves: period (Tp) must be positive and finite, got 0");
  EXPECT_EQ(error("waves jonswap 6 10 30"), at + "waves: gamma must be in [1, 20], got 30");
  EXPECT_EQ(error("waves regular 2 8 nan"),
            at + "waves: direction must be a finite number, got 'nan'");
  EXPECT_EQ(error("waves swell 2 8"), at + "waves: unknown kind 'swell' (regular, jonswap or pm)");
  EXPECT_EQ(error("waves pm 2"), at + "waves pm: expected 2 numbers (height (Hs)...), got 1");
  EXPECT_EQ(error("waves pm 2 8 0 1 stretch=x"),
            at + "waves: unknown setting 'stretch' (components, omega_min, omega_max, directions, "
                 "spreading, stretching, kinematics_step)");
}

TEST(MoorDynDeck, NamesAreCaseInsensitive) {
  const std::string text =
      "--------- moordyn input file ---------\n"
      "--- line types ---\n"
      "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
      "(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)\n"
      "main 0.09 77.7066 384.243E6 -0.8 0 1.6 1.0 0.1 0.0\n"
      "--- Point Properties ---\n"
      "id attachment x y z mass volume cda ca\n"
      "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
      "1 FIXED 853.87 0 -320 0 0 0 0\n"
      "2 vessel 5.2 0 -70 0 0 0 0\n"
      "3 FrEe 400 0 -250 0 0 0 0\n"
      "--- Lines ---\n"
      "id linetype attacha attachb unstrlen numsegs lineoutputs\n"
      "(#) (name) (#) (#) (m) (-) (-)\n"
      "1 main 1 3 451.1 10 -\n"
      "2 main 3 2 451.1 10 -\n"
      "--- solver options ---\n"
      "320 WTRDPTH\n"
      "0.01 DTm\n"
      "rk4 TSCHEME\n"
      "--- outputs ---\n"
      "fairten2 l1nbt LINE2N10FZ connect3pz\n"
      "end\n";
  const Deck deck = parse_moordyn_deck(text, "case.dat");
  EXPECT_EQ(deck.system.points[0].kind, PointKind::Fixed);
  EXPECT_EQ(deck.system.points[2].kind, PointKind::Free);
  EXPECT_EQ(deck.system.environment.depth, 320.0);
  EXPECT_EQ(deck.dynamics.time_step, 0.01);
  EXPECT_EQ(deck.dynamics.scheme, TimeScheme::RK4);
  ASSERT_EQ(deck.outputs.size(), 4u);
  expect_channel(deck.outputs[1], "l1nbt", kNode, 1, -1, Q::Tension, "(N)");
  expect_channel(deck.outputs[2], "LINE2N10FZ", kNode, 2, 10, Q::ForceZ, "(N)");
  expect_channel(deck.outputs[3], "connect3pz", kPoint, 3, 0, Q::PositionZ, "(m)");
}

TEST(MoorDynDeck, NoEffectAndUnknownOptionsWarn) {
  const std::vector<std::string> no_effect = {"writeLog", "disableOutTime", "disableOutput",
                                              "CFL",      "Echo",           "WaveKin",
                                              "dtWave",   "inertialF",      "dtM0"};
  std::string options = "320 WtrDpth\n";
  for (const auto& name : no_effect)
    options += "1 " + name + " some comment\n";
  options += "0.7 FrictionCoefficient\n2.0 StatDynFricScale\n300 FricDamp\n";
  options += "5 NoSuchOption\n0.001 dtMM\n";
  const Deck deck = parse_moordyn_deck(small_deck(options), "w.dat");
  const auto& w = deck.system.warnings;
  // FrictionCoefficient and StatDynFricScale set the seabed friction; FricDamp has no counterpart.
  ASSERT_EQ(w.size(), no_effect.size() + 3);
  for (std::size_t i = 0; i < no_effect.size(); ++i) {
    EXPECT_EQ(w[i], "w.dat:" + std::to_string(kOptionsLine + 2 + static_cast<int>(i)) +
                        ": option '" + no_effect[i] + "' has no effect in moorsim (yet)");
  }
  EXPECT_EQ(w[no_effect.size()].find("option 'FricDamp' has no effect in moorsim: sticking uses"),
            std::string("w.dat:28: ").size());
  // A name far from every option gets no hint; a near miss names the option it misses.
  EXPECT_EQ(w[w.size() - 2], "w.dat:29: unknown option 'NoSuchOption' is ignored");
  EXPECT_EQ(w.back(), "w.dat:30: unknown option 'dtMM' is ignored (did you mean 'dtM'?)");
  EXPECT_EQ(deck.system.environment.friction_axial, 0.7);
  EXPECT_EQ(deck.system.environment.friction_transverse, 0.7);
  EXPECT_EQ(deck.system.environment.friction_static_ratio, 2.0);
  // The friction settings, in deck order.
  EXPECT_EQ(deck.extra_options,
            (std::vector<std::pair<std::string, double>>{
                {"FrictionCoefficient", 0.7}, {"StatDynFricScale", 2.0}, {"FricDamp", 300.0}}));
}

TEST(MoorDynDeck, OptionAliasesAndRepeats) {
  const Deck deck = parse_moordyn_deck(
      small_deck("300 depth\n1000 rho\n9.8 gravity\n1e6 kb\n2e5 cb\n400 WaterDepth\n"), "a.dat");
  const Environment& e = deck.system.environment;
  EXPECT_EQ(e.depth, 400.0);  // the last one wins
  EXPECT_EQ(e.water_density, 1000.0);
  EXPECT_EQ(e.gravity, 9.8);
  EXPECT_EQ(e.seabed_stiffness, 1e6);
  EXPECT_EQ(e.seabed_damping, 2e5);
  ASSERT_EQ(deck.system.warnings.size(), 1u);
  EXPECT_EQ(
      deck.system.warnings[0],
      "a.dat:21: option 'WaterDepth' given again (first at a.dat:16); the last value is used");
}

TEST(MoorDynDeck, ReadOptionsOverrideTheDeck) {
  ReadOptions o = with_depth(350.0);
  o.gravity = 9.81;
  o.water_density = 1020.0;
  const Deck deck =
      parse_moordyn_deck(small_deck("320 WtrDpth\n1025 WtrDnsty\n9.80665 g\n"), "o.dat", o);
  EXPECT_EQ(deck.system.environment.depth, 350.0);
  EXPECT_EQ(deck.system.environment.gravity, 9.81);
  EXPECT_EQ(deck.system.environment.water_density, 1020.0);
  // Without WtrDpth the caller's depth is needed, and it must be valid.
  EXPECT_EQ(parse_moordyn_deck(small_deck(""), "o.dat", with_depth(330.0)).system.environment.depth,
            330.0);
  EXPECT_EQ(error_of([&] { parse_moordyn_deck(small_deck(""), "o.dat"); }),
            "o.dat:15: no water depth: give WtrDpth in OPTIONS or pass --depth");
  EXPECT_EQ(error_of([&] { parse_moordyn_deck(small_deck(""), "o.dat", with_depth(-1.0)); }),
            "o.dat: the water depth must be positive and finite, got -1");
}

TEST(MoorDynDeck, TimeSchemes) {
  const auto scheme = [](const std::string& value) {
    return parse_moordyn_deck(small_deck("320 WtrDpth\n" + value + " tScheme\n"), "t.dat");
  };
  EXPECT_EQ(scheme("RK2").dynamics.scheme, TimeScheme::RK2);
  EXPECT_EQ(scheme("rk4").dynamics.scheme, TimeScheme::RK4);
  for (const char* moordyn :
       {"Euler", "Heun", "AB3", "LAB4", "BEuler10", "Midpoint", "ACA5", "Wilson20"}) {
    const Deck d = scheme(moordyn);
    EXPECT_EQ(d.dynamics.scheme, TimeScheme::RK2) << moordyn;
    ASSERT_EQ(d.system.warnings.size(), 1u) << moordyn;
    EXPECT_NE(d.system.warnings[0].find("is not available in moorsim"), std::string::npos);
  }
  EXPECT_EQ(error_of([&] { scheme("RK3"); }),
            "t.dat:17: option 'tScheme': unknown time scheme 'RK3' (moorsim supports RK2, RK4 and "
            "GenAlpha)");
  // GenAlpha, with the default rho_infinity or the one its suffix gives.
  const Deck ga = scheme("GenAlpha");
  EXPECT_EQ(ga.dynamics.scheme, TimeScheme::GenAlpha);
  EXPECT_EQ(ga.dynamics.rho_infinity, DynamicsOptions{}.rho_infinity);
  EXPECT_TRUE(ga.system.warnings.empty());
  const Deck ga8 = scheme("genalpha0.8");
  EXPECT_EQ(ga8.dynamics.scheme, TimeScheme::GenAlpha);
  EXPECT_EQ(ga8.dynamics.rho_infinity, 0.8);
  EXPECT_EQ(scheme("GenAlpha0").dynamics.rho_infinity, 0.0);
  for (const char* bad : {"GenAlpha1.5", "GenAlpha-0.1", "GenAlphaX"}) {
    EXPECT_EQ(error_of([&] { scheme(bad); }),
              std::string("t.dat:17: option 'tScheme': time scheme '") + bad +
                  "': the suffix must be GenAlpha's rho_infinity, a number in [0, 1]");
  }
}

TEST(MoorDynDeck, AutomaticMooringStep) {
  const auto dtm = [](const std::string& value) {
    return parse_moordyn_deck(small_deck("320 WtrDpth\n" + value + " dtM\n"), "t.dat");
  };
  EXPECT_FALSE(dtm("0.002").dynamics.auto_time_step);
  EXPECT_EQ(dtm("0.002").dynamics.time_step, 0.002);
  for (const char* automatic : {"0", "auto", "AUTO"}) {
    const Deck d = dtm(automatic);
    EXPECT_TRUE(d.dynamics.auto_time_step) << automatic;
    EXPECT_EQ(d.dynamics.time_step, DynamicsOptions{}.time_step) << automatic;
  }
  EXPECT_NE(error_of([&] { dtm("-0.002"); }).find("must be positive"), std::string::npos);
}

TEST(MoorDynDeck, TmaxIcZeroMeansNoRelaxation) {
  const Deck a = parse_moordyn_deck(small_deck("320 WtrDpth\n0 TmaxIC\n"), "r.dat");
  EXPECT_EQ(a.dynamics.initial_condition, InitialCondition::Catenary);
  const Deck b = parse_moordyn_deck(small_deck("320 WtrDpth\n10 TmaxIC\n"), "r.dat");
  EXPECT_EQ(b.dynamics.initial_condition, InitialCondition::DynamicRelaxation);
  EXPECT_EQ(b.dynamics.ic_max_time, 10.0);
}

TEST(MoorDynDeck, OutputsEndAtEndARuleLineOrTheFile) {
  const auto outputs = [](const std::string& rows) {
    return parse_moordyn_deck(small_deck("320 WtrDpth\n", rows), "o.dat");
  };
  EXPECT_EQ(outputs("FairTen1\nAnchTen1").outputs.size(), 2u);  // EOF without a newline
  EXPECT_EQ(outputs("FairTen1\n-----------\n").outputs.size(), 1u);
  EXPECT_EQ(outputs("\"FairTen1\", \"AnchTen1\" END\n").outputs.size(), 2u);
  // OpenFAST's OutList style: the quoted text, with a comment after it.
  const Deck fast = outputs("\"FairTen1, AnchTen1\"  - the end tensions\n'Con2Fz'\nEND\n");
  ASSERT_EQ(fast.outputs.size(), 3u);
  EXPECT_EQ(fast.outputs[1].name, "AnchTen1");
  EXPECT_EQ(fast.outputs[2].name, "Con2Fz");
  EXPECT_EQ(error_of([&] { outputs("\"FairTen1\n"); }),
            "o.dat:18: unbalanced quote '\"' in the OUTPUTS row");
  const Deck after = outputs("FairTen1\nEND\nAnchTen1\n");
  EXPECT_EQ(after.outputs.size(), 1u);
  ASSERT_EQ(after.system.warnings.size(), 1u);
  EXPECT_EQ(after.system.warnings[0], "o.dat:20: text after END in the OUTPUTS section is ignored");
  const Deck trailer = outputs("FairTen1\n------- need this line -------\nnotes after the deck\n");
  ASSERT_EQ(trailer.system.warnings.size(), 1u);
  EXPECT_EQ(trailer.system.warnings[0],
            "o.dat:20: text after the 'need this line' line is ignored");
}

TEST(MoorDynDeck, EmptyUnsupportedSectionsAreIgnored) {
  std::string text = small_deck("320 WtrDpth\n", "FairTen1\n");
  const std::string empty_sections =
      "--- ROD TYPES ---\nTypeName Diam Mass/m Cd Ca CdEnd CaEnd\n(name) (m) (kg/m) (-) (-) (-) "
      "(-)\n"
      "--- BODIES ---\n"
      "--- EXTERNAL LOADS ---\nID Object Fext Blin Bquad CSys\n";
  text.insert(text.find("--- POINTS ---"), empty_sections);
  const Deck deck = parse_moordyn_deck(text, "e.dat");
  EXPECT_EQ(deck.system.lines.size(), 1u);
  EXPECT_TRUE(deck.system.warnings.empty());
}

TEST(MoorDynDeck, EveryItemKnowsWhereItCameFrom) {
  const Deck deck = read_moordyn_deck(kCase2);
  for (const auto& t : deck.system.line_types)
    EXPECT_EQ(t.source.file, kCase2);
  EXPECT_EQ(deck.system.line_types[1].source.line, 7);
  EXPECT_EQ(deck.system.points[2].source.line, 13);
  EXPECT_EQ(deck.system.lines[1].source.line, 18);
  EXPECT_EQ(deck.outputs[1].source.line, 33);
}

// --- malformed decks
// ------------------------------------------------------------------------------------------

struct Malformed {
  const char* file;
  int line;
  const char* pattern;       // ECMAScript regex searched in the message after "file:line: "
  const char* in = nullptr;  // the file the error points into, when not the deck itself
};

// Keep in step with tests/data/moordyn/malformed/README.md.
const Malformed kMalformed[] = {
    {"missing_lines.dat", 18,
     R"(^missing section LINES \(a MoorDyn deck needs LINE TYPES, POINTS and LINES\)$)"},
    {"line_type_columns.dat", 6,
     R"(^expected 10 columns \(TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx; optionally Cl dF cF\), found 9$)"},
    {"point_columns.dat", 11,
     R"(^expected 9 columns \(ID Attachment X Y Z Mass Volume CdA Ca\), found 8$)"},
    {"line_columns.dat", 15,
     R"(^expected 7 columns \(ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\), found 6$)"},
    {"older_point_columns.dat", 11,
     R"(^expected 12 columns \(Node Type X Y Z M V FX FY FZ CdA CA\), found 11$)"},
    {"older_line_type_columns.dat", 5,
     R"(^expected 9 columns \(Name Diam MassDen EA BA/-zeta Can Cat Cdn Cdt\), found 10$)"},
    {"bad_number.dat", 10, R"(^column X: expected a number, got '12\.3x'$)"},
    {"nan.dat", 6, R"(^column Mass/m: expected a finite number, got 'nan'$)"},
    {"inf.dat", 11, R"(^column Volume: expected a finite number, got 'inf'$)"},
    {"negative_length.dat", 15,
     R"(^line 1: unstretched length must be positive and finite, got -902\.2$)"},
    {"zero_segments.dat", 15,
     R"(^line 1: number of segments must be between 1 and 100000, got 0$)"},
    {"negative_segments.dat", 15,
     R"(^line 1: number of segments must be between 1 and 100000, got -5$)"},
    {"billion_segments.dat", 15,
     R"(^line 1: number of segments must be between 1 and 100000, got 1000000000$)"},
    {"unknown_line_type.dat", 15,
     R"(^line 1: unknown line type 'chain' \(the line types section defines 'main'\)$)"},
    {"unknown_point.dat", 15, R"(^line 1: column AttachB: unknown point 7 )"},
    {"duplicate_point.dat", 11,
     R"(^point 1 defined twice \(first at .*duplicate_point\.dat:10\)$)"},
    {"duplicate_line.dat", 16, R"(^line 1 defined twice \(first at .*duplicate_line\.dat:15\)$)"},
    {"duplicate_line_type.dat", 7,
     R"(^line type 'main' defined twice \(first at .*duplicate_line_type\.dat:6\)$)"},
    {"unknown_channel.dat", 20,
     R"(^unknown output channel 'FairTension1' \(expected FairTen<n>, )"},
    {"channel_missing_line.dat", 20, R"(^output channel 'FairTen2': there is no line 2$)"},
    {"channel_missing_point.dat", 20, R"(^output channel 'Con3FX': there is no point 3$)"},
    {"channel_node_out_of_range.dat", 20,
     R"(^output channel 'L1N21T': line 1 has nodes 0 to 20, not 21$)"},
    {"channel_body.dat", 20, R"(^output channel 'Body1PX': there is no body 1$)"},
    {"unsupported_tscheme.dat", 19,
     R"(^option 'tScheme': unknown time scheme 'Newmark' \(moorsim supports RK2, RK4 and GenAlpha\)$)"},
    {"genalpha_tscheme.dat", 19,
     R"(^option 'tScheme': time scheme 'GenAlpha1\.5': the suffix must be GenAlpha's rho_infinity, a number in \[0, 1\]$)"},
    {"unknown_attachment.dat", 11, R"(^point 2: unknown attachment 'Floating' \(expected Fixed, )"},
    {"body_attachment.dat", 11,
     R"(^point 2: attachment 'Body1': there is no body 1 \(the deck has no BODIES section\)$)"},
    {"rod_attachment.dat", 15,
     R"(^line 1: column AttachB: 'R1A' names an end of rod 1, which does not exist \(the deck has no RODS section\)$)"},
    {"rod_zero_length.dat", 18,
     R"(^rod 1: zero length \(end A and end B coincide at \(0, 0, 2\)\)$)"},
    {"rod_unknown_body.dat", 18, R"(^rod 1: attachment 'Body2': there is no body 2$)"},
    {"body_negative_mass.dat", 14,
     R"(^body 1: mass must be non-negative and finite, got -1000000$)"},
    {"body_negative_inertia.dat", 14,
     R"(^body 1: inertia must be non-negative and finite, got -1$)"},
    {"body_negative_volume.dat", 14, R"(^body 1: volume must be non-negative and finite, got -5$)"},
    {"body_attached_to_itself.dat", 14,
     R"(^body 1: attachment 'Body1': a body cannot be attached to itself )"},
    {"line_to_missing_rod_end.dat", 27,
     R"(^line 1: column AttachB: 'R2B' names an end of rod 2, which the rods section does not define$)"},
    {"point_on_missing_body.dat", 23,
     R"(^point 2: attachment 'Body3': there is no body 3 \(the bodies section does not define it\)$)"},
    {"rod_end_letter.dat", 27,
     R"(^line 1: column AttachB: expected a point ID or a rod end R<n>A or R<n>B, got 'R1C'$)"},
    {"external_load_no_body.dat", 31, R"(^external load 1: object 'Body4': there is no body 4$)"},
    {"binary_garbage.dat", 1, R"(^binary data \(byte 0x1F at column 1\): not a text deck$)"},
    {"empty.dat", 1, R"(^the deck is empty$)"},
    {"truncated.dat", 13,
     R"(^the file ends inside the header of section LINES \(expected its unit row\)$)"},
    {"windows1252_in_data_row.dat", 6, R"(^column Diam: expected a number, got '0\.09\\xB5'$)"},
    {"no_depth.dat", 16, R"(^no water depth: give WtrDpth in OPTIONS or pass --depth$)"},
    {"option_not_number.dat", 17, R"(^option 'dtM': expected a number, got '0\.0o2'$)"},
    {"option_without_name.dat", 17,
     R"(^expected an option row 'value name \[comment\]', found only '0\.002'$)"},
    {"option_out_of_range.dat", 17,
     R"(^option 'dtM': DynamicsOptions::time_step must be positive and finite, got -0\.002$)"},
    {"rods_section.dat", 19,
     R"(^rod 1: unknown rod type 'Can' \(the rod types section defines none\)$)"},
    {"unknown_section.dat", 19,
     R"(^unknown section 'WAVES' \(a MoorDyn deck has sections LINE TYPES, )"},
    {"count_mismatch.dat", 4, R"(^the count row says 2 rows, section LINE TYPES has 1$)"},
    {"missing_header_rows.dat", 8,
     R"(^expected the column-name row of section POINTS, found data)"},
    {"ea_file_missing.dat", 6,
     R"(^line type 'main': column EA: 'no_such_curve\.txt' is not a number, and reading it as a tension-strain file failed: .*no_such_curve\.txt: cannot open file)"},
    {"ea_viscoelastic.dat", 6,
     R"(^line type 'main': column EA: '3e8\|4e8\|0\.4\|2' has 4 values separated by '\|', expected 2 \(static\|dynamic\) or 3 \(static\|dynamic\|slope\)$)"},
    {"ea_viscoelastic_not_number.dat", 6,
     R"(^line type 'main': column EA: '3e8\|4e8x' is not 2 or 3 numbers separated by '\|' \('4e8x' is no number\)$)"},
    {"ea_viscoelastic_below_static.dat", 6,
     R"(^line type 'main': dynamic stiffness EA_D must exceed the static stiffness EA 400000000, got 300000000$)"},
    {"viv_negative_lift.dat", 6,
     R"(^line type 'main': lift coefficient Cl must be non-negative and finite, got -0\.7$)"},
    {"viv_range_above_centre.dat", 6,
     R"(^line type 'main': the VIV frequency range dF must be below its centre cF 0\.18 \(the shedding frequency \(cF \+- dF\) U / D must stay positive\), got 0\.2$)"},
    {"viv_lift_not_number.dat", 6, R"(^column Cl: expected a number, got '0\.7x'$)"},
    {"viv_output_without_lift.dat", 15,
     R"(^line 1: column LineOutputs: output 'V' is the VIV lift force, and line type 'main' has no lift coefficient Cl \(its row at .*viv_output_without_lift\.dat:6 gives 0 or none\)$)"},
    {"ba_pair_elastic.dat", 6,
     R"(^line type 'main': column BA/-zeta: '-0\.8\|1e6' is a static\|dynamic damping pair, which needs a viscoelastic EA \(static\|dynamic\)$)"},
    {"ea_curve_decreasing.dat", 6,
     R"(^strain must increase from row to row, got 0\.01 after 0\.02$)", "curves/decreasing.txt"},
    {"node_outputs_letter.dat", 15,
     R"(^line 1: column LineOutputs: unknown output letter 'x' in 'px' \(MoorDyn's are p v a U D t c V K s d, or - for none\)$)"},
    {"duplicate_section.dat", 16,
     R"(^section CONNECTION PROPERTIES given twice \(first at .*duplicate_section\.dat:7, as POINTS\)$)"},
    {"text_outside_section.dat", 17,
     R"(^text outside any section \(the rule line at .*text_outside_section\.dat:16 ended the section above)"},
    {"anchor_below_seabed.dat", 10, R"(^point 1: z = -400 m lies below the seabed at z = -320 m$)"},
    {"vessel_below_seabed.dat", 11, R"(^point 2: z = -350 m lies below the seabed at z = -320 m$)"},
    {"unattached_free_point.dat", 12, R"(^point 3: free point attached to no line$)"},
    {"same_point_ends.dat", 15, R"(^line 1: both ends are point 2$)"},
    {"negative_diameter.dat", 6, R"(^line type 'main': Diam must be positive, got -0\.09$)"},
    {"zero_ea.dat", 6,
     R"(^line type 'main': axial stiffness EA must be positive and finite, got 0$)"},
    {"library_unknown_material.dat", 6,
     R"(^line type 'main': 'hemp' is no material of the line-type library \(chain, chain_studlink, wire, polyester, nylon\), and a row of 3 columns is no MoorDyn line type$)"},
    {"library_diameter.dat", 6,
     R"(^line type 'main': line-type library: chain: nominal diameter must be positive and finite, got -0\.09$)"},
    {"library_damping_pair.dat", 6,
     R"(^line type 'main': column BA/-zeta: '-0\.8\|0\.5' is a static\|dynamic damping pair, which a library row does not take$)"},
    {"failure_missing_line.dat", 19, R"(^failure 1: column Line\(s\): there is no line 3$)"},
    {"failure_missing_point.dat", 19,
     R"(^failure 1: column Node: '7' names no point of the POINTS section)"},
    {"failure_negative_limit.dat", 19,
     R"(^failure 1: the tension limit must be >= 0 and finite \(0: none\), got -2000000$)"},
    {"failure_missing_rod_end.dat", 19,
     R"(^failure 1: column Node: 'R1A' names no rod end of the RODS section$)"},
};

// The VIV columns Cl dF cF (docs/user-guide.md, "Vortex-induced vibration"): all three read, Cl
// alone with MoorDyn's defaults for the range, and Cl 0 (VIV off) with its range given; the lift
// phases are states of the model, and the deck writer keeps the columns.
TEST(MoorDynDeck, ReadsTheVivColumns) {
  const std::string base = slurp(kData + "/malformed/viv_output_without_lift.dat");
  const auto with_row = [&](const std::string& values, const std::string& outputs) {
    std::string text = base;
    const std::size_t row = text.find("0      0.08   0.18");
    text.replace(row, std::string("0      0.08   0.18").size(), values);
    text.replace(text.find("20      pV"), std::string("20      pV").size(), "20      " + outputs);
    return parse_moordyn_deck(text, "viv.dat");
  };
  const Deck all = with_row("0.8    0.05   0.2", "pV");
  const LineType& t = all.system.line_types.at(0);
  EXPECT_TRUE(t.viv());
  EXPECT_EQ(t.lift_coefficient, 0.8);
  EXPECT_EQ(t.viv_frequency_range, 0.05);
  EXPECT_EQ(t.viv_frequency_center, 0.2);
  const Deck cl_only = with_row("0.8", "-");
  EXPECT_EQ(cl_only.system.line_types.at(0).viv_frequency_range, 0.08);
  EXPECT_EQ(cl_only.system.line_types.at(0).viv_frequency_center, 0.18);
  const Deck off = with_row("0      0.05   0.2", "-");
  EXPECT_FALSE(off.system.line_types.at(0).viv());
  const DynamicModel model(all.system, all.dynamics);
  EXPECT_EQ(model.lines()[0].viv_offset,
            6 * 19);  // after the 19 interior nodes' positions, velocities
  EXPECT_EQ(model.state_size(), 6 * 19 + 19);
  std::ostringstream written;
  write_moordyn_deck(all.system, all.dynamics, written, all.outputs);
  const Deck again = parse_moordyn_deck(written.str(), "written.dat");
  const LineType& w = again.system.line_types.at(0);
  EXPECT_EQ(w.lift_coefficient, 0.8);
  EXPECT_EQ(w.viv_frequency_range, 0.05);
  EXPECT_EQ(w.viv_frequency_center, 0.2);
}

// r-test md_viscoelastic: EA as static|dynamic|slope and BA as static|dynamic.
TEST(MoorDynDeck, ReadsTheViscoelasticRtestDeck) {
  const Deck deck = read_moordyn_deck(kRtest + "/md_viscoelastic/moordyn.dat");
  ASSERT_EQ(deck.system.line_types.size(), 1u);
  const LineType& t = deck.system.line_types[0];
  EXPECT_TRUE(t.viscoelastic());
  EXPECT_EQ(t.axial_stiffness, 1.424e8);
  EXPECT_EQ(t.dynamic_axial_stiffness, 1.586e8);
  EXPECT_EQ(t.dynamic_stiffness_slope, 0.4);
  EXPECT_EQ(t.internal_damping, 4e9);
  EXPECT_EQ(t.dynamic_damping, 11e6);
  // Its one segment's static spring is a state after the (absent) interior nodes.
  const DynamicModel model(deck.system, deck.dynamics);
  EXPECT_EQ(model.lines()[0].viscoelastic_offset, 0);
  EXPECT_EQ(model.state_size(), 1);
}

// moorsim's line-type library rows, "TypeName Material NominalDiam [BA/-zeta]", among MoorDyn rows.
TEST(MoorDynDeck, ReadsLineTypeLibraryRows) {
  const std::string path = kData + "/library_types.dat";
  const Deck deck = read_moordyn_deck(path);
  const System& s = deck.system;
  ASSERT_EQ(s.line_types.size(), 3u);
  LineType chain = library_line_type(LineMaterial::StudlessChain, 0.076, "chain76");
  chain.internal_damping = -0.8;
  const LineType poly = library_line_type(LineMaterial::Polyester, 0.16, "poly160");
  const std::pair<const LineType*, const LineType*> pairs[] = {{&s.line_types[0], &chain},
                                                               {&s.line_types[1], &poly}};
  for (const auto& [got, want] : pairs) {
    SCOPED_TRACE(want->name);
    expect_type(*got, want->name, want->diameter, want->mass_per_length, want->axial_stiffness,
                want->internal_damping, 0.0, want->drag_normal, want->added_mass_normal,
                want->drag_axial, want->added_mass_axial);
    EXPECT_EQ(got->breaking_load, want->breaking_load);
    EXPECT_EQ(got->material, want->material);
    EXPECT_EQ(got->nominal_diameter, want->nominal_diameter);
  }
  EXPECT_EQ(s.line_types[0].source.line, 6);
  EXPECT_EQ(s.line_types[1].source.line, 7);
  // The MoorDyn row beside them has no breaking load.
  EXPECT_EQ(s.line_types[2].breaking_load, 0.0);
  EXPECT_EQ(s.line_types[2].material, "");
  EXPECT_EQ(s.lines[1].type, 1);
}

TEST(MoorDynDeck, MalformedDecksFailAtTheRightLine) {
  const std::string dir = kData + "/malformed";
  std::set<std::string> listed;
  for (const Malformed& m : kMalformed) {
    SCOPED_TRACE(m.file);
    listed.insert(m.file);
    const std::string path = dir + "/" + m.file;
    ASSERT_TRUE(fs::exists(path));
    const std::string at = m.in != nullptr ? (fs::path(path).parent_path() / m.in).string() : path;
    for (const bool through_read_deck : {false, true}) {
      try {
        if (through_read_deck) {
          read_deck(path);
        } else {
          read_moordyn_deck(path);
        }
        ADD_FAILURE() << "no error";
      } catch (const InputError& e) {
        const std::string what = e.what();
        const std::string prefix = at + ":" + std::to_string(m.line) + ": ";
        ASSERT_EQ(what.substr(0, prefix.size()), prefix) << what;
        EXPECT_TRUE(moorsim::testing::contains_pattern(what.substr(prefix.size()), m.pattern))
            << what;
        EXPECT_EQ(e.where().file, at);
        EXPECT_EQ(e.where().line, m.line);
      }
    }
  }
  EXPECT_GE(listed.size(), 20u);
  // Every deck of the folder is listed above, and the README's table lists every one.
  const std::string readme = slurp(dir + "/README.md");
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".dat") continue;
    const std::string file = entry.path().filename().string();
    EXPECT_TRUE(listed.count(file)) << file << " is not in kMalformed";
    EXPECT_NE(readme.find("| `" + file + "` |"), std::string::npos)
        << file << " is not in README.md";
  }
}

TEST(MoorDynOptions, SetAndReadTheDynamicsSettingsByMoorDynsNames) {
  DynamicsOptions o;
  set_moordyn_option(o, "dtm", 0.0005);  // case-insensitive
  set_moordyn_option(o, "TmaxIC", 12.0);
  set_moordyn_option(o, "DTIC", 0.5);
  set_moordyn_option(o, "CdScaleIC", 4.0);
  set_moordyn_option(o, "threshIC", 0.002);
  EXPECT_EQ(o.time_step, 0.0005);
  EXPECT_FALSE(o.auto_time_step);
  EXPECT_EQ(o.ic_max_time, 12.0);
  EXPECT_EQ(o.ic_check_interval, 0.5);
  EXPECT_EQ(o.ic_drag_scale, 4.0);
  EXPECT_EQ(o.ic_threshold, 0.002);
  for (const auto& [name, value] :
       {std::pair{"dtM", 0.0005}, std::pair{"TmaxIC", 12.0}, std::pair{"dtIC", 0.5},
        std::pair{"CdScaleIC", 4.0}, std::pair{"threshIC", 0.002}}) {
    EXPECT_EQ(moordyn_option(o, name), value) << name;
  }
  EXPECT_EQ(moordyn_option(o, "dtOut"), o.output_interval);
  set_moordyn_option(o, "dtM", 0.0);  // automatic steps
  EXPECT_TRUE(o.auto_time_step);
  EXPECT_EQ(moordyn_option(o, "dtM"), 0.0);
  // dtOut is read only; other names are refused with the known ones.
  try {
    set_moordyn_option(o, "dtOut", 1.0);
    FAIL() << "dtOut was set";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown dynamics option 'dtOut' (known: dtM, TmaxIC, dtIC, CdScaleIC, threshIC)");
  }
  EXPECT_THROW(moordyn_option(o, "dtX"), InputError);
}

TEST(MoorDynOptions, LibraryMessagesNameTheSettingAndFrontEndsTheOption) {
  // The engine's messages name DynamicsOptions' members; with_moordyn_names gives a deck's user the
  // OPTIONS names that set them.
  DynamicsOptions o;
  o.ic_threshold = 0.0;
  try {
    o.validate();
    FAIL() << "ic_threshold 0 validated";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what, "DynamicsOptions::ic_threshold must be positive and finite, got 0");
    EXPECT_EQ(with_moordyn_names(what), "threshIC must be positive and finite, got 0");
  }
  EXPECT_EQ(
      with_moordyn_names("reduce DynamicsOptions::time_step; DynamicsOptions::ic_max_time = 5 "
                         "s, DynamicsOptions::time_step again"),
      "reduce dtM; TmaxIC = 5 s, dtM again");
  EXPECT_EQ(with_moordyn_names("SimulateSettings::tmax"), "SimulateSettings::tmax");
}

TEST(ClosestName, NearMissesOnly) {
  const std::vector<std::string> names = {"dtM", "TmaxIC", "WtrDpth", "depth", "tmax", "g"};
  EXPECT_EQ(closest_name("dtMM", names), "dtM");         // one insertion
  EXPECT_EQ(closest_name("DTM", names), "dtM");          // case is ignored
  EXPECT_EQ(closest_name("depht", names), "depth");      // a swap of neighbours is one edit
  EXPECT_EQ(closest_name("tmx", names), "tmax");         // one deletion
  EXPECT_EQ(closest_name("WtrDpht", names), "WtrDpth");  // long words allow 2 edits
  EXPECT_EQ(closest_name("TmaxICC", names), "TmaxIC");
  EXPECT_EQ(closest_name("dtOut", names), "");  // 2 edits from dtM: too many for 5 characters
  EXPECT_EQ(closest_name("x", names), "");  // a 1-letter word is 1 edit from every 1-letter name
  EXPECT_EQ(closest_name("NoSuchOption", names), "");
  EXPECT_EQ(closest_name("", names), "");
  EXPECT_EQ(closest_name("dtM", {}), "");
}

}  // namespace
}  // namespace moorsim

namespace moorsim {
namespace {

// A SYROPE deck (MoorDyn v2's form: EA SYROPE:settings|alpha|beta, BA BA_s|BA_D, a settings file
// naming the OWC table, a SYROPE IC section) and a damping table (BA a file name), written to a
// folder of their own; `ea`, `ba` and `ic` replace the parts a malformed case changes.
struct RopeDeck {
  std::filesystem::path dir;
  explicit RopeDeck(const std::string& tag) {
    dir = std::filesystem::temp_directory_path() / ("moorsim_rope_deck_" + tag);
    std::filesystem::create_directories(dir / "rope");
    write("rope/owc.dat", "Strain Tension\n(-) (N)\n0 0\n0.01 7e5\n0.03 2.3e6\n0.06 5e6\n");
    write("rope/syrope.dat",
          "owc.dat  OWC  the original working curve\nQUADRATIC WCType\n0.25 k1\n0.5 k2\n");
    write("damping.dat", "nonlinear damping\nStrainRate Force\n(1/s) (N)\n0.01 2e4\n0.05 5e4\n");
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
  std::string deck(const std::string& ea = "SYROPE:rope/syrope.dat|1.53e8|23.12",
                   const std::string& ba = "2e9|1e5",
                   const std::string& ic = "1,2  1.4e6  4.3e5\n") const {
    const std::string text =
        "rope deck\n"
        "--- LINE TYPES ---\n"
        "Name Diam MassDen EA BA/-zeta EI Cd Ca CdAx CaAx\n"
        "(-) (m) (kg/m) (N) (N-s/-) (-) (-) (-) (-) (-)\n"
        "poly 0.2 40 " +
        ea + " " + ba +
        " 0 1.2 1 0.05 0\n"
        "nylon 0.1 10 1e7 damping.dat 0 1.2 1 0.05 0\n"
        "--- POINTS ---\n"
        "ID Attachment X Y Z M V CdA CA\n"
        "(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
        "1 Fixed 0 0 -50 0 0 0 0\n"
        "2 Coupled 100 0 -5 0 0 0 0\n"
        "3 Fixed 0 50 -50 0 0 0 0\n"
        "--- LINES ---\n"
        "ID LineType AttachA AttachB UnstrLen NumSegs Outputs\n"
        "(-) (-) (-) (-) (m) (-) (-)\n"
        "1 poly 1 2 108 4 -\n"
        "2 poly 3 2 118 4 -\n"
        "3 nylon 1 3 60 4 -\n"
        "--- SYROPE IC ---\n"
        "Line(s) Tmax0 Tmean0\n"
        "(-) (N) (N)\n" +
        ic +
        "--- OPTIONS ---\n"
        "100 WtrDpth\n"
        "--- OUTPUTS ---\n"
        "END\n";
    write("rope.dat", text);
    return (dir / "rope.dat").string();
  }
};

std::string read_error(const std::string& path) {
  try {
    read_moordyn_deck(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MoorDynDeck, ReadsSyropeTypesTheirInitialStateAndDampingTables) {
  const RopeDeck files("read");
  const Deck d = read_moordyn_deck(files.deck());
  const LineType& poly = d.system.line_types[0];
  ASSERT_TRUE(poly.is_syrope());
  EXPECT_EQ(poly.syrope.shape, WorkingCurveShape::Quadratic);
  EXPECT_EQ(poly.syrope.k1, 0.25);
  EXPECT_EQ(poly.syrope.k2, 0.5);
  EXPECT_EQ(poly.syrope.alpha, 1.53e8);
  EXPECT_EQ(poly.syrope.beta, 23.12);
  ASSERT_EQ(poly.syrope.original_curve.size(), 4u);  // the settings' folder: rope/owc.dat
  EXPECT_EQ(poly.syrope.original_curve[2].tension, 2.3e6);
  EXPECT_DOUBLE_EQ(poly.axial_stiffness, 7e7);  // the OWC's first slope
  EXPECT_EQ(poly.internal_damping, 2e9);
  EXPECT_EQ(poly.dynamic_damping, 1e5);
  for (int l : {0, 1}) {
    EXPECT_EQ(d.system.lines[static_cast<std::size_t>(l)].syrope_max_tension, 1.4e6);
    EXPECT_EQ(d.system.lines[static_cast<std::size_t>(l)].syrope_mean_tension, 4.3e5);
  }
  EXPECT_EQ(d.system.lines[2].syrope_max_tension, 0.0);
  const LineType& nylon = d.system.line_types[1];
  ASSERT_EQ(nylon.damping_curve.size(), 2u);
  EXPECT_EQ(nylon.damping_curve[1].strain_rate, 0.05);
  EXPECT_EQ(nylon.damping_curve[1].force, 5e4);
  // Two SYROPE lines of 4 segments: 16 states after the 3 x 3 x 6 of the nodes.
  const DynamicModel model(d.system, d.dynamics);
  EXPECT_EQ(model.lines()[0].syrope_offset, 54);
  EXPECT_EQ(model.state_size(), 54 + 16);
}

TEST(MoorDynDeck, MalformedSyropeAndDampingTablesNameFileAndLine) {
  using moorsim::testing::matches_pattern;
  const RopeDeck f("malformed");
  EXPECT_TRUE(matches_pattern(
      read_error(f.deck("SYROPE:rope/syrope.dat")),
      R"(.*rope\.dat:5: line type 'poly': column EA: .* is not SYROPE:file\|alpha\|beta$)"));
  EXPECT_TRUE(matches_pattern(read_error(f.deck("SYROPE:rope/syrope.dat|1e8|x")),
                              R"(.*rope\.dat:5: line type 'poly': column EA: .*is no number.*)"));
  EXPECT_TRUE(matches_pattern(
      read_error(f.deck("SYROPE:nofile.dat|1e8|2")),
      R"(.*rope\.dat:5: line type 'poly': column EA: reading the SYROPE settings .*)"));
  EXPECT_EQ(read_error(f.deck()), "");
  EXPECT_TRUE(matches_pattern(
      read_error(f.deck("SYROPE:rope/syrope.dat|1.53e8|23.12", "2e9")),
      R"(.*rope\.dat:5: line type 'poly': column BA/-zeta: a SYROPE line type takes BA_s\|BA_D.*)"));
  EXPECT_TRUE(matches_pattern(
      read_error(f.deck("SYROPE:rope/syrope.dat|1e6|23.12")),
      R"(.*rope\.dat:5: line type 'poly': SYROPE: the original working curve's slope .*)"));
  EXPECT_TRUE(matches_pattern(
      read_error(f.deck("SYROPE:rope/syrope.dat|1.53e8|23.12", "2e9|1e5", "7 1e6 1e5\n")),
      R"(.*rope\.dat:22: SYROPE IC: column Line\(s\): there is no line 7$)"));
  EXPECT_TRUE(matches_pattern(
      read_error(f.deck("SYROPE:rope/syrope.dat|1.53e8|23.12", "2e9|1e5", "3 1e6 1e5\n")),
      R"(.*rope\.dat:22: SYROPE IC: line 3 is not of a SYROPE line type$)"));
  EXPECT_TRUE(matches_pattern(
      read_error(f.deck("SYROPE:rope/syrope.dat|1.53e8|23.12", "2e9|1e5", "1 -1 1e5\n")),
      R"(.*rope\.dat:22: SYROPE IC: Tmax0 and Tmean0 must be non-negative.*)"));
  f.write("rope/syrope.dat", "owc.dat OWC\nCUBIC WCType\n0.25 k1\n0.5 k2\n");
  EXPECT_TRUE(matches_pattern(read_error(f.deck()),
                              R"(.*syrope\.dat:2: SYROPE settings: WCType 'CUBIC' is none of .*)"));
  f.write("rope/syrope.dat", "owc.dat OWC\nLINEAR WCType\n0.25 k1\n");
  EXPECT_TRUE(matches_pattern(read_error(f.deck()),
                              R"(.*syrope\.dat:3: SYROPE settings: the file needs the rows .*)"));
  f.write("rope/syrope.dat", "owc.dat OWC\nLINEAR WCType\n0.25 k1\n0 k2\n");
  f.write("rope/owc.dat", "Strain Tension\n0 0\n0.02 1e6\n0.01 2e6\n");
  EXPECT_TRUE(
      matches_pattern(read_error(f.deck()),
                      R"(.*owc\.dat:4: SYROPE original working curve: strain must increase .*)"));
  f.write("rope/owc.dat", "Strain Tension\n0 0\n0.01 7e5\n0.03 2.3e6\n");
  f.write("damping.dat", "StrainRate Force\n0.01 2e4 7\n");
  EXPECT_TRUE(matches_pattern(read_error(f.deck()),
                              R"(.*damping\.dat:2: damping table: expected 2 columns .*found 3$)"));
}

}  // namespace
}  // namespace moorsim
