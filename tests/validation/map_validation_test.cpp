// The MAP decks of ../shared/validation/map against the exact figures of REFERENCE.md there (forces
// 1e-6 relative, stiffness 1e-4 relative on the large terms), the two-segment variants in
// tests/data/map, and a sweep of offsets.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

#include "io/text.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"
#include "support/csv.hpp"

namespace moorsim {
namespace {

constexpr double kForceRtol = 1e-6;      // REFERENCE.md: forces 1e-6 relative
constexpr double kStiffnessRtol = 1e-4;  // REFERENCE.md: stiffness 1e-4 relative on the large terms

Deck oc3_deck() {
  ReadOptions o;
  o.depth = 320.0;
  return read_map_deck(testing::shared_path("validation/map/OC3Hywind_MAP.dat"), o);
}
Deck oc4_deck() {
  ReadOptions o;
  o.depth = 200.0;
  return read_map_deck(testing::shared_path("validation/map/OC4DeepCwindSemi_MAP.dat"), o);
}
Deck project_deck(const std::string& name) {
  ReadOptions o;
  o.depth = 320.0;
  return read_map_deck(testing::source_path("tests/data/map/" + name), o);
}

struct LineFigures {
  double h_fair, v_fair, t_fair, t_anchor, seabed;
};

void expect_line(const LineStatics& l, const LineFigures& f, const std::string& what) {
  SCOPED_TRACE(what);
  const Eigen::Vector3d fb = l.force_on_fairlead;
  EXPECT_NEAR(fb.head<2>().norm(), f.h_fair, kForceRtol * f.h_fair);
  // The line pulls the fairlead down: the vertical force on it is -V.
  EXPECT_NEAR(-fb.z(), f.v_fair, kForceRtol * f.v_fair);
  EXPECT_NEAR(fb.norm(), f.t_fair, kForceRtol * f.t_fair);
  EXPECT_NEAR(l.force_on_anchor.norm(), f.t_anchor, kForceRtol * f.t_anchor);
  EXPECT_NEAR(l.catenary.seabed_length, f.seabed, 1e-6 * f.seabed);
}

void expect_load(const Vector6d& got, const Vector6d& want, double scale) {
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(got[i], want[i], kForceRtol * std::max(std::abs(want[i]), scale))
        << "load component " << i;
  }
}

StaticsState solved(const Deck& d, const Pose& pose) {
  StaticsState s = make_statics_state(d.system);
  const StaticsSummary sum = solve_statics(d.system, pose, s, d.statics);
  EXPECT_TRUE(sum.converged()) << sum.message;
  return s;
}

Pose surge(double x) {
  Pose p;
  p.translation.x() = x;
  return p;
}

TEST(MapValidation, Oc3ReferenceAndSurge) {
  const Deck d = oc3_deck();
  ASSERT_EQ(d.system.lines.size(), 3u);
  const StaticsState ref = solved(d, Pose{});
  for (int k = 0; k < 3; ++k) {
    expect_line(ref.results().lines[k],
                {736939.29014, 535727.991818, 911089.456952, 736845.19724, 134.7853255},
                "OC3 reference line " + std::to_string(k + 1));
  }
  Vector6d load;
  load << 0, 0, -1607183.97545, 0, 0, 0;
  // Zero components: compare to 1e-6 of the vertical load.
  expect_load(ref.results().vessel_load, load, 1607183.97545);

  const StaticsState off = solved(d, surge(10.0));
  expect_line(off.results().lines[0],
              {523648.149881, 461356.459437, 697894.811227, 523479.685449, 241.3203697},
              "OC3 +10 m line 1");
  for (int k = 1; k < 3; ++k) {
    expect_line(off.results().lines[k],
                {888744.377891, 582865.672752, 1062825.93199, 888697.422673, 67.26197667},
                "OC3 +10 m line " + std::to_string(k + 1));
  }
  load << -380665.99384, 0, -1627087.80494, 0, 26014771.6595, 0;
  expect_load(off.results().vessel_load, load, 1627087.80494);
}

// moorsim issue 16 (4): OC3 given by its weight in water, as MAP++ accepts it: Diam 0 and
// MassDenInAir the wet mass m - rho pi d^2 / 4. Statics: MAP++'s figures of the deck with the
// diameter (REFERENCE.md). Dynamics (no buoyancy, drag or added mass; seabed contact over the
// steel-rod width of the mass): its lumped-mass equilibrium within kZeroDiameterRtol of the deck's
// with the diameter, and a run that stays finite.
TEST(MapValidation, ZeroDiameterLineByItsWeightInWater) {
  // The seabed contact width differs (0.107 m against 0.09 m); the grounded nodes sink by a few
  // millimetres less or more, a relative change well below this on the end tensions.
  constexpr double kZeroDiameterRtol = 1e-3;
  const std::string path = testing::shared_path("validation/map/OC3Hywind_MAP.dat");
  std::string text = detail::read_text_file(path);
  const Deck with_diameter = oc3_deck();
  const LineType& t = with_diameter.system.line_types[0];
  const double rho = with_diameter.system.environment.water_density;
  const double wet_mass = t.mass_per_length - rho * std::numbers::pi * t.diameter * t.diameter / 4;
  const std::string row = "0.09      77.7066";
  ASSERT_NE(text.find(row), std::string::npos);
  text.replace(text.find(row), row.size(), fmt::format("0         {:.17g}", wet_mass));
  ReadOptions o;
  o.depth = 320.0;
  const Deck d = parse_map_deck(text, "oc3_weight_in_water.dat", o);
  ASSERT_EQ(d.system.line_types[0].diameter, 0.0);
  const Environment& env = d.system.environment;
  EXPECT_DOUBLE_EQ(d.system.line_types[0].submerged_weight_per_length(env), wet_mass * env.gravity);
  const StaticsState ref = solved(d, Pose{});
  for (int k = 0; k < 3; ++k) {
    expect_line(ref.results().lines[k],
                {736939.29014, 535727.991818, 911089.456952, 736845.19724, 134.7853255},
                "OC3 by weight line " + std::to_string(k + 1));
  }
  const StaticsState off = solved(d, surge(10.0));
  expect_line(off.results().lines[0],
              {523648.149881, 461356.459437, 697894.811227, 523479.685449, 241.3203697},
              "OC3 by weight +10 m line 1");

  DynamicsOptions options;
  options.set_mooring_step(0.0);  // automatic steps: the MAP deck sets no dtM
  const auto lumped_equilibrium = [&](const Deck& deck) {
    const DynamicModel model(deck.system, options);
    DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
    const LumpedMassStaticsSummary sum = model.solve_static(st);
    EXPECT_TRUE(sum.converged()) << sum.message;
    return st;
  };
  const DynamicState a = lumped_equilibrium(d), b = lumped_equilibrium(with_diameter);
  for (std::size_t k = 0; k < 3; ++k) {
    const double ta = a.results().node_forces[k].back().norm(),
                 tb = b.results().node_forces[k].back().norm();
    EXPECT_NEAR(ta, tb, kZeroDiameterRtol * tb) << "line " << k + 1;
  }
  const DynamicModel model(d.system, options);
  EXPECT_EQ(model.lines()[0].diameter, 0.0);
  EXPECT_NEAR(model.lines()[0].contact_diameter,
              std::sqrt(4 * wet_mass / (std::numbers::pi * kSteelDensity)), 1e-12);
  DynamicState st = a;
  for (int k = 1; k <= 200; ++k) {
    const CoupledKinematics next = model.vessel_kinematics(surge(0.01 * k));
    model.step(st, next, 0.01);
  }
  EXPECT_TRUE(st.x.allFinite());
  // The fairleads start moving at 1 m/s from rest, which excites the line's modes, and without
  // drag little damps them: at 2 m the tension was 3.8% above the statics there (2026-12-21), so
  // the bound is loose: it checks that the run stays near the statics, not the transient.
  constexpr double kPullRtol = 0.1;
  const double t_dynamic = st.results().node_forces[0].back().norm();
  const double t_static = solved(d, surge(2.0)).results().lines[0].force_on_fairlead.norm();
  std::printf("OC3 by weight in water: fairlead 1 at 2 m surge after 2 s %.6g N, statics %.6g N\n",
              t_dynamic, t_static);
  EXPECT_NEAR(t_dynamic, t_static, kPullRtol * t_static);
}

TEST(MapValidation, Oc4ReferenceAndSurge) {
  const Deck d = oc4_deck();
  const StaticsState ref = solved(d, Pose{});
  for (int k = 0; k < 3; ++k) {
    expect_line(ref.results().lines[k],
                {909408.426187, 631704.299026, 1107282.26168, 651246.714523, 242.3459074},
                "OC4 reference line " + std::to_string(k + 1));
  }
  Vector6d load;
  load << 0, 0, -1895112.89708, 0, 0, -384.127794;
  expect_load(ref.results().vessel_load, load, 1895112.89708);

  const StaticsState off = solved(d, surge(10.0));
  expect_line(off.results().lines[0],
              {715018.491942, 567639.003093, 912943.306921, 392791.484347, 302.4863604},
              "OC4 +10 m line 1");
  expect_line(off.results().lines[1],
              {1581767.03942, 815173.493612, 1779464.74865, 1507074.52235, 70.11661687},
              "OC4 +10 m line 2");
  expect_line(off.results().lines[2],
              {715018.547390, 567639.022404, 912943.362355, 392791.559105, 302.4863422},
              "OC4 +10 m line 3");
  load << -880337.084425, 0.0333746, -1950451.51911, 35.0379340, 2208421.32360, -424.025868;
  expect_load(off.results().vessel_load, load, 1950451.51911);
}

Matrix6d matrix(std::initializer_list<double> values) {
  Matrix6d m;
  auto it = values.begin();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j)
      m(i, j) = *it++;
  }
  return m;
}

// Large terms (above 1e-3 of the largest in their block of units) within kStiffnessRtol; the rest
// within that fraction of the block's scale.
void expect_stiffness(const Matrix6d& got, const Matrix6d& want, const std::string& what) {
  SCOPED_TRACE(what);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double scale = std::sqrt(std::abs(want(i, i) * want(j, j)));
      const double tol = std::abs(want(i, j)) > 1e-3 * scale ? kStiffnessRtol * std::abs(want(i, j))
                                                             : kStiffnessRtol * 1e-3 * scale + 1e-6;
      EXPECT_NEAR(got(i, j), want(i, j), tol) << "K(" << i + 1 << "," << j + 1 << ")";
    }
  }
}

TEST(MapValidation, Oc3Stiffness) {
  const Deck d = oc3_deck();
  expect_stiffness(vessel_stiffness(d.system, solved(d, Pose{})),
                   matrix({4.1181116e+04,
                           0,
                           0,
                           0,
                           -2.8154279e+06,
                           0,  //
                           0,
                           4.1181116e+04,
                           0,
                           2.8154279e+06,
                           0,
                           0,  //
                           0,
                           0,
                           1.1941482e+04,
                           0,
                           0,
                           0,  //
                           0,
                           2.8154278e+06,
                           0,
                           3.1078489e+08,
                           0,
                           0,  //
                           -2.8154278e+06,
                           0,
                           0,
                           0,
                           3.1078489e+08,
                           0,  //
                           0,
                           0,
                           0,
                           0,
                           0,
                           1.1566693e+07}),
                   "OC3 reference");
  // At +10 m (the finite-difference figures of REFERENCE.md; MAP++ repeats the zero-offset
  // rotational columns).
  expect_stiffness(vessel_stiffness(d.system, solved(d, surge(10.0))),
                   matrix({3.6091649e+04,
                           0,
                           3.8996653e+03,
                           0,
                           -2.4663942e+06,
                           0,  //
                           0,
                           5.1517491e+04,
                           0,
                           3.5277737e+06,
                           0,
                           8.2416766e+02,  //
                           3.8996617e+03,
                           0,
                           1.2030763e+04,
                           0,
                           -2.6872376e+05,
                           0,  //
                           0,
                           3.5277736e+06,
                           0,
                           3.6241371e+08,
                           0,
                           -5.7896304e+05,  //
                           -2.4663941e+06,
                           0,
                           -2.6872401e+05,
                           0,
                           2.8756803e+08,
                           0,  //
                           0,
                           8.2416766e+02,
                           0,
                           -2.6593735e+07,
                           0,
                           1.2038802e+07}),
                   "OC3 +10 m");
}

TEST(MapValidation, Oc4Stiffness) {
  const Deck d = oc4_deck();
  expect_stiffness(vessel_stiffness(d.system, solved(d, Pose{})),
                   matrix({7.0713384e+04,
                           0,
                           0,
                           -3.0328854e+00,
                           -1.0965555e+05,
                           0,  //
                           0,
                           7.0713384e+04,
                           0,
                           1.0965555e+05,
                           -3.0328854e+00,
                           0,  //
                           0,
                           0,
                           1.9068465e+04,
                           0,
                           0,
                           6.0774213e+00,  //
                           -3.0387106e+00,
                           1.0796471e+05,
                           0,
                           8.7391517e+07,
                           1.9214545e+02,
                           0,  //
                           -1.0796471e+05,
                           -3.0387106e+00,
                           0,
                           -1.9214545e+02,
                           8.7391517e+07,
                           0,  //
                           0,
                           0,
                           6.0657709e+00,
                           0,
                           0,
                           1.1721702e+08}),
                   "OC4 reference");
  expect_stiffness(
      vessel_stiffness(d.system, solved(d, surge(10.0))),
      matrix({1.1314440e+05,  -7.0491472e-03, 1.1769042e+04,  -4.0995902e+00, -4.0595998e+05,
              8.8641202e+00,  -7.0491472e-03, 5.3047875e+04,  -3.8773883e-04, 2.7639520e+04,
              -2.4222200e+00, -1.7945929e+04, 1.1767233e+04,  -3.8612619e-04, 1.9414806e+04,
              -3.0921301e-01, -7.6029852e+04, 6.5311703e+00,  -4.1040647e+00, 2.6226505e+04,
              -3.0923559e-01, 7.6170246e+07,  1.6635534e+02,  -1.0735040e+07, -4.0465636e+05,
              -2.4271056e+00, -7.6055178e+04, -2.5780157e+02, 1.1348195e+08,  -9.3519608e+01,
              8.8641202e+00,  -1.7945929e+04, 6.5218103e+00,  -1.2942736e+07, -5.8466261e+01,
              1.2938798e+08}),
      "OC4 +10 m");
}

TEST(MapValidation, TwoSegmentDecksMatchTheSingleSegmentSystem) {
  const Deck one = oc3_deck();
  for (const double x : {0.0, 10.0}) {
    const StaticsState s1 = solved(one, surge(x));
    const StaticsState s2 = solved(project_deck("oc3_two_segment.dat"), surge(x));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d f1 = s1.results().lines[k].force_on_fairlead,
                            f2 = s2.results().lines[2 * k + 1].force_on_fairlead;
      EXPECT_LE((f1 - f2).norm(), kForceRtol * f1.norm()) << "surge " << x << " line " << k + 1;
    }
    // With a clump weight or a buoy at the joints the system still converges and the vertical load
    // moves the expected way.
    const StaticsState clump = solved(project_deck("oc3_two_segment_clump.dat"), surge(x));
    const StaticsState buoy = solved(project_deck("oc3_two_segment_buoy.dat"), surge(x));
    EXPECT_LT(clump.results().vessel_load[2], s2.results().vessel_load[2]);
    EXPECT_GT(buoy.results().vessel_load[2], s2.results().vessel_load[2]);
  }
}

// Offsets: surge and sway -40..40 m, heave -10..10 m, yaw -20..20 deg, 7 values each (2401 poses
// per system), solved both cold (from the deck's initial state) and warm (from the previous pose
// along the sweep).
struct SweepResult {
  int poses = 0, converged_cold = 0, converged_warm = 0;
  double worst_residual = 0.0;
  int max_iterations = 0;
};

SweepResult sweep(const Deck& d) {
  SweepResult r;
  const StaticsState fresh = make_statics_state(d.system);
  StaticsState warm = fresh;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      for (int k = 0; k < 7; ++k) {
        for (int m = 0; m < 7; ++m) {
          Pose p;
          p.translation = {-40.0 + 80.0 * i / 6, -40.0 + 80.0 * j / 6, -10.0 + 20.0 * k / 6};
          p.rotation.z() = (-20.0 + 40.0 * m / 6) * std::numbers::pi / 180.0;
          ++r.poses;
          StaticsState cold = fresh;
          const StaticsSummary sc = solve_statics(d.system, p, cold, d.statics);
          const StaticsSummary sw = solve_statics(d.system, p, warm, d.statics);
          r.converged_cold += sc.converged() ? 1 : 0;
          r.converged_warm += sw.converged() ? 1 : 0;
          r.worst_residual = std::max({r.worst_residual, sc.residual, sw.residual});
          r.max_iterations = std::max({r.max_iterations, sc.iterations, sw.iterations});
          if (!sc.converged() || !sw.converged()) {
            ADD_FAILURE() << "pose " << p.translation.transpose() << " yaw " << p.rotation.z()
                          << ": " << sc.message << " / " << sw.message;
          }
        }
      }
    }
  }
  return r;
}

TEST(MapValidation, OffsetSweepConvergesEverywhere) {
  const std::pair<const char*, Deck> decks[] = {
      {"OC3", oc3_deck()},
      {"OC4", oc4_deck()},
      {"OC3 two-segment", project_deck("oc3_two_segment.dat")},
      {"OC3 two-segment clump", project_deck("oc3_two_segment_clump.dat")},
      {"OC3 two-segment buoy", project_deck("oc3_two_segment_buoy.dat")}};
  for (const auto& [name, deck] : decks) {
    const SweepResult r = sweep(deck);
    std::printf(
        "sweep %-22s poses %d  converged cold %d  warm %d  worst residual %.3g N  max iterations "
        "%d\n",
        name, r.poses, r.converged_cold, r.converged_warm, r.worst_residual, r.max_iterations);
    EXPECT_EQ(r.converged_cold, r.poses) << name;
    EXPECT_EQ(r.converged_warm, r.poses) << name;
  }
}

}  // namespace
}  // namespace moorsim
