// write_moordyn_deck: every deck moorsim reads, written as a MoorDyn deck and read back, gives the
// same model, settings and statics.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/text.hpp"
#include "moorsim/builder.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"
#include "support/csv.hpp"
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

// Every field a MoorDyn deck carries, compared exactly (the source locations, warnings and MAP's
// output flags are not part of the deck).
void expect_same_system(const System& a, const System& b) {
  const Environment &ea = a.environment, &eb = b.environment;
  EXPECT_EQ(ea.gravity, eb.gravity);
  EXPECT_EQ(ea.water_density, eb.water_density);
  EXPECT_EQ(ea.depth, eb.depth);
  EXPECT_EQ(ea.seabed_stiffness, eb.seabed_stiffness);
  EXPECT_EQ(ea.seabed_damping, eb.seabed_damping);
  EXPECT_EQ(ea.friction_transverse, eb.friction_transverse);
  EXPECT_EQ(ea.friction_axial, eb.friction_axial);
  EXPECT_EQ(ea.friction_static_ratio, eb.friction_static_ratio);
  EXPECT_EQ(ea.seabed_gradient, eb.seabed_gradient);
  EXPECT_EQ(ea.current.size(), eb.current.size());
  EXPECT_EQ(ea.seabed_grid == nullptr, eb.seabed_grid == nullptr);
  ASSERT_EQ(a.line_types.size(), b.line_types.size());
  for (std::size_t i = 0; i < a.line_types.size(); ++i) {
    const LineType &p = a.line_types[i], &q = b.line_types[i];
    SCOPED_TRACE("line type " + p.name);
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.diameter, q.diameter);
    EXPECT_EQ(p.mass_per_length, q.mass_per_length);
    EXPECT_EQ(p.axial_stiffness, q.axial_stiffness);
    EXPECT_EQ(p.seabed_friction, q.seabed_friction);
    EXPECT_EQ(p.internal_damping, q.internal_damping);
    EXPECT_EQ(p.added_mass_normal, q.added_mass_normal);
    EXPECT_EQ(p.added_mass_axial, q.added_mass_axial);
    EXPECT_EQ(p.drag_normal, q.drag_normal);
    EXPECT_EQ(p.drag_axial, q.drag_axial);
    EXPECT_EQ(p.bending_stiffness, q.bending_stiffness);
    ASSERT_EQ(p.tension_curve.size(), q.tension_curve.size());
    for (std::size_t k = 0; k < p.tension_curve.size(); ++k) {
      EXPECT_EQ(p.tension_curve[k].strain, q.tension_curve[k].strain);
      EXPECT_EQ(p.tension_curve[k].tension, q.tension_curve[k].tension);
    }
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const Point &p = a.points[i], &q = b.points[i];
    SCOPED_TRACE("point " + std::to_string(p.id));
    EXPECT_EQ(p.id, q.id);
    EXPECT_EQ(p.kind, q.kind);
    EXPECT_EQ(p.position, q.position);
    EXPECT_EQ(p.mass, q.mass);
    EXPECT_EQ(p.volume, q.volume);
    EXPECT_EQ(p.external_force, q.external_force);
    EXPECT_EQ(p.drag_area, q.drag_area);
    EXPECT_EQ(p.added_mass, q.added_mass);
  }
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const Line &p = a.lines[i], &q = b.lines[i];
    SCOPED_TRACE("line " + std::to_string(p.id));
    EXPECT_EQ(p.id, q.id);
    EXPECT_EQ(p.type, q.type);
    EXPECT_EQ(p.unstretched_length, q.unstretched_length);
    EXPECT_EQ(p.anchor, q.anchor);
    EXPECT_EQ(p.fairlead, q.fairlead);
    EXPECT_EQ(p.segments, q.segments);
    EXPECT_EQ(p.omit_contact, q.omit_contact);
    EXPECT_EQ(p.linear_spring, q.linear_spring);
    EXPECT_EQ(p.node_outputs, q.node_outputs);
    for (const auto& [x, y] : {std::pair{&p.end_a, &q.end_a}, std::pair{&p.end_b, &q.end_b}}) {
      EXPECT_EQ(x->condition, y->condition);
      EXPECT_EQ(x->direction, y->direction);
    }
  }
}

// The dynamic settings a deck carries (time_step only for fixed steps).
void expect_same_dynamics(const DynamicsOptions& a, const DynamicsOptions& b) {
  EXPECT_EQ(a.auto_time_step, b.auto_time_step);
  if (!a.auto_time_step) {
    EXPECT_EQ(a.time_step, b.time_step);
  }
  EXPECT_EQ(a.scheme, b.scheme);
  EXPECT_EQ(a.rho_infinity, b.rho_infinity);
  EXPECT_EQ(a.initial_condition, b.initial_condition);
  if (a.initial_condition != InitialCondition::Catenary) {
    EXPECT_EQ(a.ic_max_time, b.ic_max_time);
  }
  EXPECT_EQ(a.ic_check_interval, b.ic_check_interval);
  EXPECT_EQ(a.ic_drag_scale, b.ic_drag_scale);
  EXPECT_EQ(a.ic_threshold, b.ic_threshold);
  EXPECT_EQ(a.output_interval, b.output_interval);
  EXPECT_EQ(a.bending, b.bending);
}

bool close(double a, double b) {
  return std::abs(a - b) <= kStaticsTolerance * std::max({std::abs(a), std::abs(b), 1.0});
}

void expect_same_statics(const System& a, const System& b, const StaticsOptions& options) {
  StaticsState sa = make_statics_state(a), sb = make_statics_state(b);
  solve_statics(a, Pose{}, sa, options);
  solve_statics(b, Pose{}, sb, options);
  EXPECT_EQ(sa.summary.status, sb.summary.status) << sa.summary.message;
  for (std::size_t l = 0; l < sa.lines.size(); ++l) {
    EXPECT_PRED2(close, sa.lines[l].catenary.tension_b(), sb.lines[l].catenary.tension_b());
    EXPECT_PRED2(close, sa.lines[l].catenary.tension_a(), sb.lines[l].catenary.tension_a());
  }
  for (std::size_t i = 0; i < sa.point_positions.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      EXPECT_PRED2(close, sa.point_positions[i][k], sb.point_positions[i][k]);
  }
  for (int k = 0; k < 6; ++k)
    EXPECT_PRED2(close, sa.vessel_load[k], sb.vessel_load[k]);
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
    expect_same_dynamics(original.dynamics, back.dynamics);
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
