#include "moorsim/builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "support/errors.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

using testing::input_error_message;

// OC3-Hywind as the builder makes it: the same numbers as testing::oc3() (and the MAP deck).
System oc3_built() {
  SystemBuilder b;
  b.set_depth(320.0);
  LineType chain_type;
  chain_type.name = "Material";
  chain_type.diameter = 0.09;
  chain_type.mass_per_length = 77.7066;
  chain_type.axial_stiffness = 384.243e6;
  chain_type.seabed_friction = 0.001;
  const LineTypeHandle chain = b.add_line_type(chain_type);
  for (int k = 0; k < 3; ++k) {
    const double a = k * 2.0 * std::numbers::pi / 3.0;
    const PointHandle anchor =
        b.add_point(PointKind::Fixed, {853.87 * std::cos(a), 853.87 * std::sin(a), -320.0});
    const PointHandle fairlead =
        b.add_point(PointKind::Vessel, {5.2 * std::cos(a), 5.2 * std::sin(a), -70.0});
    b.add_line(chain, anchor, fairlead, 902.2);
  }
  return b.build();
}

TEST(Builder, BuildsTheSystemTheStructsDescribe) {
  const System built = oc3_built();
  const System filled = testing::oc3();
  ASSERT_EQ(built.points.size(), filled.points.size());
  ASSERT_EQ(built.lines.size(), filled.lines.size());
  for (std::size_t i = 0; i < built.points.size(); ++i) {
    EXPECT_EQ(built.points[i].id, filled.points[i].id);
    EXPECT_EQ(built.points[i].kind, filled.points[i].kind);
    EXPECT_EQ(built.points[i].position, filled.points[i].position);
  }
  for (std::size_t i = 0; i < built.lines.size(); ++i) {
    EXPECT_EQ(built.lines[i].id, filled.lines[i].id);
    EXPECT_EQ(built.lines[i].anchor, filled.lines[i].anchor);
    EXPECT_EQ(built.lines[i].fairlead, filled.lines[i].fairlead);
    EXPECT_EQ(built.lines[i].unstretched_length, filled.lines[i].unstretched_length);
  }
  EXPECT_EQ(built.line_types[0].seabed_friction, filled.line_types[0].seabed_friction);
  EXPECT_EQ(built.environment.depth, 320.0);
}

TEST(Builder, GivenIdentifiersAreKeptAndTheNextFollowsTheLargest) {
  SystemBuilder b;
  b.set_depth(100.0);
  Point p;
  p.id = 7;
  EXPECT_EQ(b.point(b.add_point(p)).id, 7);
  EXPECT_EQ(b.point(b.add_point(PointKind::Vessel, {0, 0, -10})).id, 8);
  EXPECT_EQ(b.point_with_id(8).index, 1);
  EXPECT_NE(input_error_message([&] { b.add_point(p); }).find("point 7 defined twice"),
            std::string::npos);
}

TEST(Builder, ErrorsNameTheItemAndTheSetting) {
  SystemBuilder b;
  b.set_depth(100.0);
  const auto t = b.add_line_type("chain", 0.1, 50.0, 1e9);
  const auto a = b.add_point(PointKind::Fixed, {400.0, 0.0, -100.0});
  const auto f = b.add_point(PointKind::Vessel, {5.0, 0.0, -10.0});
  EXPECT_EQ(input_error_message([&] { b.add_line(t, a, f, -5.0); }),
            "line 1 (point 1 to point 2): unstretched length must be positive and finite, got -5");
  EXPECT_EQ(input_error_message([&] { b.add_line_type("wire", 0.05, 10.0, 0.0); }),
            "line type 'wire': axial stiffness EA must be positive and finite, got 0");
  EXPECT_EQ(input_error_message([&] { b.add_line_type("chain", 0.1, 50.0, 1e9); }),
            "line type 'chain' defined twice");
  EXPECT_EQ(input_error_message([&] { b.add_line(t, a, PointHandle{5}, 450.0); }),
            "point handle 5 out of range (2 defined)");
  EXPECT_EQ(input_error_message([&] { b.add_line(t, a, a, 450.0); }),
            "line 1: both ends are point 1");
  EXPECT_EQ(input_error_message([&] { b.line_type_named("rope"); }),
            "there is no line type 'rope'");

  const auto l = b.add_line(t, a, f, 450.0);
  // An edit through the reference is checked by build(), with the same message.
  b.line(l).unstretched_length = -5.0;
  EXPECT_EQ(input_error_message([&] { (void)b.build(); }),
            "line 1 (point 1 to point 2): unstretched length must be positive and finite, got -5");
  EXPECT_EQ(input_error_message([&] { b.set_line_length(l, 0.0); }),
            "line 1 (point 1 to point 2): unstretched length must be positive and finite, got 0");
  b.set_line_length(l, 450.0);
  // What depends on the whole system is checked by build().
  b.set_point_position(a, {400.0, 0.0, -150.0});
  EXPECT_NE(input_error_message([&] {
              (void)b.build();
            }).find("point 1: z = -150 m lies below the seabed at z = -100 m"),
            std::string::npos);
  b.set_depth(0.0);
  EXPECT_NE(input_error_message([&] {
              (void)b.build();
            }).find("environment: depth must be positive and finite, got 0"),
            std::string::npos);
}

TEST(Builder, EditsAnExistingSystemInPlaceOfItsItems) {
  SystemBuilder edit(testing::oc3());
  edit.set_line_length(edit.line_with_id(2), 850.0);
  edit.set_point_position(edit.point_with_id(1), {900.0, 0.0, -320.0});
  const System s = edit.build();
  const System before = testing::oc3();
  EXPECT_EQ(s.lines[1].unstretched_length, 850.0);
  EXPECT_EQ(s.lines[0].unstretched_length, before.lines[0].unstretched_length);
  EXPECT_EQ(s.points[0].position, Eigen::Vector3d(900.0, 0.0, -320.0));
  EXPECT_EQ(s.points[2].position, before.points[2].position);
}

}  // namespace
}  // namespace moorsim
