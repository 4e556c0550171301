#include "moorsim/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace moorsim {
namespace {

System two_point_system() {
  System s;
  s.environment.depth = 100.0;
  LineType t;
  t.name = "chain";
  t.diameter = 0.1;
  t.mass_per_length = 50.0;
  t.axial_stiffness = 1e9;
  s.line_types.push_back(t);
  Point anchor;
  anchor.id = 1;
  anchor.kind = PointKind::Fixed;
  anchor.position = {400.0, 0.0, -100.0};
  Point fair;
  fair.id = 2;
  fair.kind = PointKind::Vessel;
  fair.position = {5.0, 0.0, -10.0};
  s.points = {anchor, fair};
  Line l;
  l.id = 1;
  l.type = 0;
  l.unstretched_length = 450.0;
  l.anchor = 0;
  l.fairlead = 1;
  s.lines.push_back(l);
  return s;
}

// Runs validate() and returns the message of the InputError it throws ("" if none).
std::string validation_error(const System& s) {
  try {
    s.validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Model, ValidSystemPasses) {
  EXPECT_EQ(validation_error(two_point_system()), "");
}

TEST(Model, SubmergedWeight) {
  const System s = two_point_system();
  const double area = M_PI * 0.01 / 4.0;
  EXPECT_NEAR(s.line_types[0].submerged_weight_per_length(s.environment),
              (50.0 - 1025.0 * area) * 9.80665, 1e-12);
}

TEST(Model, NamesBadValues) {
  System s = two_point_system();
  s.line_types[0].axial_stiffness = -1.0;
  s.line_types[0].source = {"deck.dat", 4};
  EXPECT_EQ(
      validation_error(s),
      "deck.dat:4: line type 'chain': axial stiffness EA must be positive and finite, got -1");

  s = two_point_system();
  s.lines[0].unstretched_length = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(validation_error(s).find("line 1: unstretched length must be positive"),
            std::string::npos);

  s = two_point_system();
  s.environment.depth = 0.0;
  EXPECT_NE(validation_error(s).find("depth must be positive"), std::string::npos);

  s = two_point_system();
  s.points[0].position.z() = -150.0;
  EXPECT_NE(validation_error(s).find("below the seabed"), std::string::npos);

  s = two_point_system();
  s.lines[0].fairlead = 0;
  EXPECT_NE(validation_error(s).find("both ends are point 1"), std::string::npos);

  s = two_point_system();
  s.lines[0].type = 3;
  EXPECT_NE(validation_error(s).find("line type index 3 out of range"), std::string::npos);

  s = two_point_system();
  s.points[1].id = 1;
  EXPECT_NE(validation_error(s).find("point 1 defined twice"), std::string::npos);
}

TEST(Model, FreePointMustBeAttached) {
  System s = two_point_system();
  Point p;
  p.id = 7;
  p.kind = PointKind::Free;
  s.points.push_back(p);
  EXPECT_NE(validation_error(s).find("point 7: free point attached to no line"), std::string::npos);
}

TEST(Model, AppliedForce) {
  Environment env;
  env.depth = 10;
  Point p;
  p.mass = 1000.0;
  p.volume = 2.0;
  p.external_force = {1.0, 2.0, 3.0};
  const Eigen::Vector3d f = p.applied_force(env);
  EXPECT_DOUBLE_EQ(f.x(), 1.0);
  EXPECT_DOUBLE_EQ(f.z(), 3.0 + (1025.0 * 2.0 - 1000.0) * 9.80665);
}

// The figures of one line of two_point_system() (450 m).
LineStretch figures(double strain, double seabed) {
  return {.id = 1,
          .unstretched_length = 450.0,
          .stretched_length = 450.0 * (1.0 + strain),
          .max_strain = strain,
          .max_tension = 1e9 * strain,
          .seabed_length = seabed};
}

TEST(Plausibility, StrainAboveTheLimitWarnsWithTheFigures) {
  const System s = two_point_system();
  EXPECT_TRUE(plausibility_warnings(s, {figures(0.049, 0.0)}, "statics").empty());
  const auto w = plausibility_warnings(s, {figures(0.4, 0.0)}, "statics");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("statics: line 1: largest strain 40 % (stretched to 630 m from 450 m", 0),
            0u)
      << w[0];
  EXPECT_NE(w[0].find("EA given in kN"), std::string::npos) << w[0];
}

TEST(Plausibility, LinesWithATensionCurveOrSpringsAreNotCheckedForStrain) {
  System s = two_point_system();
  s.line_types[0].tension_curve = {{0.0, 0.0}, {0.5, 1e8}};
  EXPECT_TRUE(plausibility_warnings(s, {figures(0.4, 0.0)}, "run").empty());
  s = two_point_system();
  s.lines[0].linear_spring = true;
  EXPECT_TRUE(plausibility_warnings(s, {figures(0.4, 0.0)}, "run").empty());
}

TEST(Plausibility, LineNearlyAllOnTheSeabedWarns) {
  const System s = two_point_system();
  EXPECT_TRUE(plausibility_warnings(s, {figures(0.001, 0.95 * 450.0)}, "").empty());
  const auto w = plausibility_warnings(s, {figures(0.001, 0.99 * 450.0)}, "");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("line 1: 445.5 m of its 450 m rest on the seabed (99 %", 0), 0u) << w[0];
}

TEST(Plausibility, MassPerLengthInTonnesWarnsAtTheLineType) {
  System s = two_point_system();
  s.line_types[0].source = {"deck.dat", 7};
  EXPECT_TRUE(line_type_warnings(s).empty());  // 50 kg/m over 0.1 m: 6366 kg/m^3
  s.line_types[0].mass_per_length = 50e3;
  const auto w = line_type_warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("deck.dat:7: line type 'chain': mass per length 5e+04 kg/m", 0), 0u) << w[0];
  s.line_types[0].diameter = 0.0;  // no diameter: nothing to compare with
  EXPECT_TRUE(line_type_warnings(s).empty());
}

}  // namespace
}  // namespace moorsim
