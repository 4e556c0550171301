// write_moordyn_deck: every deck moorsim reads, written as a MoorDyn deck and read back, gives the
// same model, settings and statics.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/options_fields.hpp"
#include "io/text.hpp"
#include "model/fields.hpp"
#include "moorsim/builder.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"
#include "support/csv.hpp"
#include "support/field_perturbation.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

namespace fs = std::filesystem;

// The round trip writes every number as the shortest text that reads back as the same double, so
// the model comes back bit for bit; the statics are held to the 1e-9 (relative) the task states.
constexpr double kStaticsTolerance = 1e-9;

struct DeckCase {
  std::string path;
  std::optional<double> depth;  // MAP decks carry none
};

std::vector<DeckCase> decks() {
  const std::string data = testing::source_path("tests/data");
  const std::string shared = testing::shared_path("validation");
  std::vector<DeckCase> out;
  for (const char* name : {"clamped_riser.dat", "current_small.dat", "first_generation.dat",
                           "older_counts.dat", "older_small.dat"})
    out.push_back({data + "/moordyn/" + name, std::nullopt});
  for (const char* name :
       {"oc3-hywind/lines.txt", "lowe-langley-2006/line.txt", "rtest-moordyn/md_cable/moordyn.dat",
        "rtest-moordyn/md_case2/moordyn.dat"})
    out.push_back({shared + "/" + name, std::nullopt});
  // The OC4 semi's deck gives no depth (its driver does).
  out.push_back({shared + "/rtest-moordyn/md_5MW_OC4Semi/moordyn.dat", 200.0});
  out.push_back({shared + "/map/OC3Hywind_MAP.dat", 320.0});
  out.push_back({shared + "/map/OC4DeepCwindSemi_MAP.dat", 200.0});
  for (const char* name :
       {"oc3_two_segment.dat", "oc3_two_segment_buoy.dat", "oc3_two_segment_clump.dat"})
    out.push_back({data + "/map/" + name, 320.0});
  return out;
}

// Every field of a model as (path, text) in the order of its field list (model/fields.hpp), the
// numbers as the shortest text that reads back as the same double: equal lists are equal models.
// A zero is written without its sign (-0 == 0: MAP's repeat turns zero forces into -0, which the
// deck leaves out with the FX FY FZ columns).
class Flatten : public detail::FieldPath<Flatten> {
 public:
  std::vector<std::pair<std::string, std::string>> fields;
  void value(const std::string& path, double v) { put(path, number(v)); }
  void value(const std::string& path, int v) { put(path, fmt::format("{}", v)); }
  void value(const std::string& path, bool v) { put(path, v ? "true" : "false"); }
  void value(const std::string& path, const Eigen::Vector2d& v) {
    put(path, number(v.x()) + " " + number(v.y()));
  }
  void value(const std::string& path, const Eigen::Vector3d& v) {
    put(path, number(v.x()) + " " + number(v.y()) + " " + number(v.z()));
  }
  template <int R, int C>
  void value(const std::string& path, const Eigen::Matrix<double, R, C>& v) {
    std::string text;
    for (Eigen::Index k = 0; k < v.size(); ++k)
      text += number(v.data()[k]) + " ";
    put(path, text);
  }
  void value(const std::string& path, const std::vector<double>& v) {
    std::string text;
    for (const double x : v)
      text += number(x) + " ";
    put(path, text);
  }
  template <class E>
  void value(const std::string& path, E v, std::span<const std::string_view> names) {
    put(path, std::string(names[static_cast<std::size_t>(v)]));
  }
  template <class L>
  void count(const std::string& path, const L& items) {
    put(path, fmt::format("{} items", items.size()));
  }
  template <class P>
  void presence(const std::string& path, const P& pointer) {
    put(path, pointer ? "set" : "none");
  }

 private:
  static std::string number(double v) { return fmt::format("{}", v == 0.0 ? 0.0 : v); }
  void put(const std::string& path, std::string text) {
    fields.emplace_back(path, std::move(text));
  }
};

template <class T>
std::vector<std::pair<std::string, std::string>> flatten(const T& item) {
  Flatten f;
  detail::visit_fields(f, item);
  return f.fields;
}

void expect_same_fields(const auto& a, const auto& b) {
  const auto fa = flatten(a), fb = flatten(b);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k) {
    EXPECT_EQ(fa[k].first, fb[k].first);
    EXPECT_EQ(fa[k].second, fb[k].second) << fa[k].first;
  }
}

// Every field of the model's field list, and the two it leaves out on purpose that a deck carries
// (the line types' names and the lines' node outputs); the source locations, warnings and MAP's
// output flags are not part of a deck.
void expect_same_system(const System& a, const System& b) {
  expect_same_fields(a, b);
  ASSERT_EQ(a.line_types.size(), b.line_types.size());
  for (std::size_t i = 0; i < a.line_types.size(); ++i)
    EXPECT_EQ(a.line_types[i].name, b.line_types[i].name);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i)
    EXPECT_EQ(a.lines[i].node_outputs, b.lines[i].node_outputs);
}

bool close(double a, double b) {
  return std::abs(a - b) <= kStaticsTolerance * std::max({std::abs(a), std::abs(b), 1.0});
}

void expect_same_statics(const System& a, const System& b, const StaticsOptions& options) {
  StaticsState sa = make_statics_state(a), sb = make_statics_state(b);
  solve_statics(a, Pose{}, sa, options);
  solve_statics(b, Pose{}, sb, options);
  EXPECT_EQ(sa.results().summary.status, sb.results().summary.status)
      << sa.results().summary.message;
  for (std::size_t l = 0; l < sa.results().lines.size(); ++l) {
    EXPECT_PRED2(close, sa.results().lines[l].catenary.tension_b(),
                 sb.results().lines[l].catenary.tension_b());
    EXPECT_PRED2(close, sa.results().lines[l].catenary.tension_a(),
                 sb.results().lines[l].catenary.tension_a());
  }
  for (std::size_t i = 0; i < sa.point_positions.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      EXPECT_PRED2(close, sa.point_positions[i][k], sb.point_positions[i][k]);
  }
  for (int k = 0; k < 6; ++k)
    EXPECT_PRED2(close, sa.results().vessel_load[k], sb.results().vessel_load[k]);
}

fs::path scratch(const std::string& name, const std::string& folder = "moorsim_writer_test") {
  const fs::path dir = fs::temp_directory_path() / folder;
  fs::create_directories(dir);
  return dir / name;
}

TEST(MoorDynWriter, EveryDeckReadsBackToTheSameModelAndStatics) {
  int n = 0;
  for (const DeckCase& c : decks()) {
    SCOPED_TRACE(c.path);
    ReadOptions ro;
    ro.depth = c.depth;
    const Deck original = read_deck(c.path, ro);
    const fs::path out = scratch(fmt::format("deck{}.dat", n++));
    write_moordyn_deck(original, out.string());
    const Deck back = read_moordyn_deck(out.string());
    EXPECT_EQ(back.format, "moordyn");
    expect_same_system(original.system, back.system);
    // MAP decks carry no dynamic settings: their defaults go through the OPTIONS section.
    expect_same_fields(original.dynamics, back.dynamics);
    EXPECT_EQ(original.dynamics.output_interval, back.dynamics.output_interval);  // not in the list
    ASSERT_EQ(original.outputs.size(), back.outputs.size());
    for (std::size_t k = 0; k < original.outputs.size(); ++k)
      EXPECT_EQ(original.outputs[k].name, back.outputs[k].name);
    expect_same_statics(original.system, back.system, original.statics);
    // Written again (to another folder, so the curve files have the same names), the deck is the
    // same text.
    const fs::path again = scratch(out.filename().string(), "moorsim_writer_test_again");
    write_moordyn_deck(back, again.string());
    EXPECT_EQ(detail::read_text_file(again.string()), detail::read_text_file(out.string()));
  }
}

TEST(MoorDynWriter, WritesTheExtensionsOnlyWhenNeeded) {
  std::ostringstream plain;
  const Deck oc3 = read_deck(testing::shared_path("validation/oc3-hywind/lines.txt"));
  write_moordyn_deck(oc3.system, oc3.dynamics, plain);
  EXPECT_EQ(plain.str().find("CB"), std::string::npos);
  EXPECT_EQ(plain.str().find("FX"), std::string::npos);
  EXPECT_EQ(plain.str().find("LINE ENDS"), std::string::npos);
  // 0.1, not 0.10000000000000001: the shortest text that reads back.
  EXPECT_NE(plain.str().find("main  0.09  77.7066  384243000  -0.8  0  1.6  1  0.1  0\n"),
            std::string::npos)
      << plain.str();

  std::ostringstream map;
  write_moordyn_deck(testing::oc3(), DynamicsOptions{}, map);
  EXPECT_NE(map.str().find("CaAx  CB\n"), std::string::npos) << map.str();
  const Deck back = parse_moordyn_deck(map.str(), "oc3.dat");
  EXPECT_EQ(back.system.line_types[0].seabed_friction, 0.001);
}

TEST(MoorDynWriter, TheReaderFindsTheCbColumnByItsName) {
  // CB second, as a hand-written deck may put it; the other columns keep their order.
  const std::string text =
      "--- LINE TYPES ---\n"
      "TypeName CB Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
      "(-) (-) (m) (kg/m) (N) (-) (-) (-) (-) (-) (-)\n"
      "chain 0.3 0.09 77.7 3.8e8 -0.8 0 1.6 1 0.1 0\n"
      "--- POINTS ---\n"
      "ID Attachment X Y Z Mass Volume CdA Ca\n"
      "(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
      "1 Fixed 400 0 -100 0 0 0 0\n"
      "2 Vessel 5 0 -10 0 0 0 0\n"
      "--- LINES ---\n"
      "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
      "(-) (-) (-) (-) (m) (-) (-)\n"
      "1 chain 1 2 450 20 -\n"
      "--- OPTIONS ---\n"
      "100 WtrDpth\n";
  const LineType t = parse_moordyn_deck(text, "cb.dat").system.line_types[0];
  EXPECT_EQ(t.seabed_friction, 0.3);
  EXPECT_EQ(t.diameter, 0.09);
  EXPECT_EQ(t.axial_stiffness, 3.8e8);
  EXPECT_EQ(t.added_mass_axial, 0.0);
  // Without the column, no friction.
  EXPECT_EQ(read_deck(testing::shared_path("validation/oc3-hywind/lines.txt"))
                .system.line_types[0]
                .seabed_friction,
            0.0);
}

// OC3 in two segments per line with every part a deck can carry filled: mass, volume, drag and an
// external force on the free points, friction, a second line type with a tension curve, a clamped
// end, hydrodynamic coefficients.
System writable_system() {
  System s = testing::oc3_two_segment(2000.0, 3.0);
  Environment& e = s.environment;
  e.friction_transverse = 0.3;
  e.friction_axial = 0.2;
  e.friction_static_ratio = 1.5;
  LineType& chain = s.line_types[0];
  chain.internal_damping = -0.8;
  chain.drag_normal = 1.6;
  chain.added_mass_normal = 1.0;
  chain.drag_axial = 0.1;
  chain.added_mass_axial = 0.05;
  chain.bending_stiffness = 1e3;
  LineType poly = chain;
  poly.name = "poly";
  poly.tension_curve = {{0.0, 0.0}, {0.01, 2e6}, {0.03, 8e6}};
  poly.axial_stiffness = 2e8;
  s.line_types.push_back(poly);
  s.lines[1].type = 1;
  s.lines[0].end_a.condition = EndCondition::Clamped;
  s.lines[0].end_a.direction = {0.0, 0.0, 1.0};
  Point& buoy = s.points[6];
  buoy.external_force = {10.0, -5.0, 2.0};
  buoy.drag_area = 1.5;
  buoy.added_mass = 0.8;
  return s;
}

// What a deck cannot say differently from the model's own documented meaning: a tension curve's
// first slope is the axial stiffness, a clamped end's direction is a unit vector (normalised when
// read), a pinned end has none.
void restore_meaning(System& s) {
  for (LineType& t : s.line_types) {
    const auto& c = t.tension_curve;
    if (c.size() >= 2)
      t.axial_stiffness = (c[1].tension - c[0].tension) / (c[1].strain - c[0].strain);
  }
  for (Line& l : s.lines) {
    for (LineEnd* end : {&l.end_a, &l.end_b}) {
      if (end->condition == EndCondition::Pinned) {
        end->direction.setZero();
      } else if (end->direction.norm() > 0.0) {
        end->direction.normalize();
      }
    }
  }
}

TEST(MoorDynWriter, EveryFieldOfTheModelIsWrittenOrRefused) {
  System base = writable_system();
  restore_meaning(base);
  const fs::path out = scratch("field.dat", "moorsim_writer_fields");
  std::size_t written = 0, invalid = 0;
  std::vector<std::string> refused;
  for (std::size_t target = 0;; ++target) {
    System s = base;
    testing::Perturbation change(target);
    detail::visit_fields(change, s);
    if (target >= change.visited()) break;
    SCOPED_TRACE(change.changed());
    restore_meaning(s);
    try {
      s.validate();
    } catch (const InputError&) {
      ++invalid;  // e.g. a point identifier made equal to the next one's
      continue;
    }
    try {
      write_moordyn_deck(s, DynamicsOptions{}, out.string());
    } catch (const InputError& e) {
      EXPECT_TRUE(std::string(e.what()).starts_with("write_moordyn_deck: ")) << e.what();
      refused.push_back(change.changed());
      continue;
    }
    expect_same_system(s, read_moordyn_deck(out.string()).system);
    ++written;
  }
  // Only MAP's two line flags, which no MoorDyn deck carries, are refused (a sloped seabed would be
  // too, but the smallest slope puts an OC3 anchor below the seabed).
  std::vector<std::string> flags;
  for (int l = 0; l < 6; ++l) {
    flags.push_back(fmt::format("lines[{}].omit_contact", l));
    flags.push_back(fmt::format("lines[{}].linear_spring", l));
  }
  EXPECT_EQ(refused, flags);
  EXPECT_GE(written, 100u) << invalid << " changes made an invalid model";
}

TEST(MoorDynWriter, EveryDynamicsSettingADeckCarriesIsWritten) {
  // The settings no deck has a row for (write_moordyn_deck's comment in io.hpp); rho_infinity is
  // written as GenAlpha's suffix, so not with the default RK2.
  const std::vector<std::string> not_written = {"moordyn_straight_start", "moordyn_rigid_bodies",
                                                "auto_step_safety",       "step_tolerance",
                                                "rho_infinity",           "newton_tolerance",
                                                "newton_max_iterations",  "max_step_halvings"};
  const System system = testing::oc3();
  const fs::path out = scratch("dynamics.dat", "moorsim_writer_fields");
  std::vector<std::string> lost;
  for (std::size_t target = 0;; ++target) {
    DynamicsOptions d;
    testing::Perturbation change(target);
    detail::visit_fields(change, d);
    if (target >= change.visited()) break;
    SCOPED_TRACE(change.changed());
    try {
      d.validate();
    } catch (const InputError&) {
      continue;
    }
    write_moordyn_deck(system, d, out.string());
    const auto written = flatten(d), back = flatten(read_moordyn_deck(out.string()).dynamics);
    ASSERT_EQ(written.size(), back.size());
    for (std::size_t k = 0; k < written.size(); ++k) {
      if (written[k] != back[k]) lost.push_back(written[k].first);
    }
  }
  EXPECT_EQ(lost, not_written);
}

TEST(MoorDynWriter, RefusesWhatHasNoDeckForm) {
  const auto error = [](const System& s) {
    std::ostringstream out;
    try {
      write_moordyn_deck(s, DynamicsOptions{}, out);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  System s = testing::oc3();
  s.lines[1].linear_spring = true;
  EXPECT_EQ(error(s),
            "write_moordyn_deck: line 2: MAP's linear_spring flag has no MoorDyn deck form");
  s = testing::oc3();
  s.environment.current = {{0.0, Eigen::Vector3d(1.0, 0.0, 0.0)}};
  EXPECT_EQ(error(s),
            "write_moordyn_deck: environment: a current profile has no MoorDyn deck form");
  s = testing::oc3();
  s.line_types[0].name = "two words";
  EXPECT_EQ(error(s),
            "write_moordyn_deck: line type 'two words': the name 'two words' is not a single word "
            "without !, # or %");
  s = testing::oc3();
  s.line_types[0].tension_curve = {{0.0, 0.0}, {0.01, 3.84243e6}};
  EXPECT_EQ(error(s),
            "write_moordyn_deck: line type 'Material': its tension-strain curve goes to a file "
            "beside the deck; write the deck to a path");
  s = testing::oc3();
  s.lines[0].unstretched_length = -1.0;  // the system is validated first
  EXPECT_EQ(error(s), "line 1: unstretched length must be positive and finite, got -1");
}

TEST(MoorDynWriter, ASystemBuiltInCodeReadsBack) {
  SystemBuilder b;
  b.set_depth(100.0);
  const auto rope = b.add_line_type("rope", 0.1, 20.0, 1e8);
  b.line_type(rope).drag_normal = 1.2;
  const auto a = b.add_point(PointKind::Fixed, {300.0, 0.0, -100.0});
  Point buoy;
  buoy.kind = PointKind::Free;
  buoy.position = {150.0, 0.0, -60.0};
  buoy.volume = 1.0;
  buoy.external_force = {0.0, 100.0, 0.0};
  const auto m = b.add_point(buoy);
  const auto f = b.add_point(PointKind::Vessel, {5.0, 0.0, -10.0});
  b.add_line(rope, a, m, 170.0, 10);
  b.add_line(rope, m, f, 160.0, 10);
  const System s = b.build();
  std::ostringstream out;
  write_moordyn_deck(s, DynamicsOptions{}, out);
  const Deck back = parse_moordyn_deck(out.str(), "built.dat");
  expect_same_system(s, back.system);
  expect_same_statics(s, back.system, StaticsOptions{});
}

}  // namespace
}  // namespace moorsim
