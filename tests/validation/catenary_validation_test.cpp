// The single-line reference cases of ../shared/validation/catenary/moorpy_catenary_cases.csv (exact
// solutions) and the exact U-shaped and slack cases of ../shared/validation/README.md.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "moorsim/catenary.hpp"
#include "support/csv.hpp"

namespace moorsim {
namespace {

// The README asks for rtol 1e-5 and says a correct solver reaches 1e-9; we hold 1e-9 of the case's
// largest force.
constexpr double kForceRtol = 1e-9;
constexpr double kLengthRtol = 1e-9;

TEST(CatenaryValidation, MoorPyCases) {
  const auto table =
      testing::read_csv(testing::shared_path("validation/catenary/moorpy_catenary_cases.csv"));
  ASSERT_EQ(table.rows.size(), 10u);
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    CatenaryProblem p;
    p.horizontal_span = table.number(i, "XF");
    p.vertical_span = table.number(i, "ZF");
    p.unstretched_length = table.number(i, "L");
    p.axial_stiffness = table.number(i, "EA");
    p.weight_per_length = table.number(i, "W");
    p.seabed_friction = table.number(i, "CB");
    p.seabed_clearance = table.number(i, "anchor_height_m");
    const CatenarySolution s = solve_catenary(p);
    SCOPED_TRACE("case " + table.rows[i].at("case") + " (" + to_string(s.kind) + ")");
    ASSERT_TRUE(s.converged()) << s.message << " residual " << s.residual;
    const double scale =
        std::max(std::abs(table.number(i, "fBH")), std::abs(table.number(i, "fBV")));
    EXPECT_NEAR(s.force_on_a.x(), table.number(i, "fAH"), kForceRtol * scale);
    EXPECT_NEAR(s.force_on_a.y(), table.number(i, "fAV"), kForceRtol * scale);
    EXPECT_NEAR(s.force_on_b.x(), table.number(i, "fBH"), kForceRtol * scale);
    EXPECT_NEAR(s.force_on_b.y(), table.number(i, "fBV"), kForceRtol * scale);
    EXPECT_NEAR(s.seabed_length, table.number(i, "LBot"), kLengthRtol * p.unstretched_length);
    EXPECT_LE(s.iterations, 50);
  }
}

TEST(CatenaryValidation, SymmetricUShape) {
  // Both ends 20 m above a flat seabed, 100 m apart, L 130 m, EA 1e12, w 100 N/m (exact figures in
  // the README).
  CatenaryProblem p;
  p.horizontal_span = 100;
  p.vertical_span = 0;
  p.unstretched_length = 130;
  p.axial_stiffness = 1e12;
  p.weight_per_length = 100;
  p.seabed_clearance = 20;
  const CatenarySolution s = solve_catenary(p);
  ASSERT_TRUE(s.converged()) << s.message;
  EXPECT_EQ(s.kind, CatenaryProfileKind::UShape);
  EXPECT_NEAR(s.horizontal_tension, 263.195233, 1e-6);
  EXPECT_NEAR(s.vertical_tension, 2247.83917, 1e-5);
  EXPECT_NEAR(s.force_on_a.x(), 263.195233, 1e-6);
  EXPECT_NEAR(s.force_on_a.y(), -2247.83917, 1e-5);
  // 42.5216083 m of each half rests on the seabed.
  EXPECT_NEAR(s.seabed_length, 2 * 42.5216083, 1e-6);
}

}  // namespace
}  // namespace moorsim

namespace moorsim {
namespace {

TEST(CatenaryValidation, SlopedSeabed) {
  // ../shared/validation/README.md: span 60 m by 40 m, L 80 m, EA 1e12, w 100 N/m, no friction, end
  // A on a seabed rising at +10 degrees toward B (figures from an independent exact solution).
  CatenaryProblem p;
  p.horizontal_span = 60;
  p.vertical_span = 40;
  p.unstretched_length = 80;
  p.axial_stiffness = 1e12;
  p.weight_per_length = 100;
  p.seabed_clearance = 0;
  p.seabed_slope = 10.0 * std::numbers::pi / 180.0;
  const CatenarySolution s = solve_catenary(p);
  ASSERT_TRUE(s.converged()) << s.message;
  constexpr double kRtol = 1e-5;  // the criterion
  EXPECT_NEAR(s.force_on_a.x(), 670.840172, kRtol * 670.840172);
  EXPECT_NEAR(s.force_on_a.y(), 118.287222, kRtol * 670.840172);
  EXPECT_NEAR(s.force_on_b.x(), -1309.865537, kRtol * 1309.865537);
  EXPECT_NEAR(s.force_on_b.y(), -4494.194286, kRtol * 4494.194286);
  EXPECT_NEAR(s.seabed_length, 37.3677035, kRtol * 37.3677035);
  // The profile ends at B and follows the slope while grounded.
  const auto prof = catenary_profile(p, s, 81);
  EXPECT_NEAR(prof.back().horizontal, 60.0, 1e-6);
  EXPECT_NEAR(prof.back().vertical, 40.0, 1e-6);
  EXPECT_NEAR(prof[10].vertical, prof[10].horizontal * std::tan(p.seabed_slope), 1e-9);
  // Mirrored (B the lower end on the same plane) gives the same line.
  CatenaryProblem m = p;
  m.vertical_span = -40;
  m.seabed_clearance = 40;
  m.seabed_slope = -p.seabed_slope;  // seen from A toward B the seabed now falls
  const CatenarySolution sm = solve_catenary(m);
  ASSERT_TRUE(sm.converged()) << sm.message;
  EXPECT_NEAR(sm.force_on_b.x(), -s.force_on_a.x(), 1e-6);
  EXPECT_NEAR(sm.force_on_b.y(), s.force_on_a.y(), 1e-6);
}

}  // namespace
}  // namespace moorsim
