// The implicit scheme (GenAlpha) and automatic mooring steps on the validation cases of issue 6:
// OC3-Hywind in surge (GenAlpha at 0.02 s against RK2 at 0.002 s), the MoorDyn r-test cases
// md_case2 (snap start) and md_case5 (seabed impact) with GenAlpha at ten times the largest stable
// RK2 step, and every case with an automatic step instead of the deck's dtM.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "moorsim/driver.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/output.hpp"
#include "moorsim/simulation.hpp"
#include "support/csv.hpp"
#include "support/rtest_case.hpp"

namespace moorsim {
namespace {

namespace fs = std::filesystem;

// Issue 6: max and min line-1 fairlead tension over 80-100 s within 0.5% of RK2 at 0.002 s.
constexpr double kOc3ExtremaRtol = 0.005;
// Means over 40-60 s within 1% (the criterion of tests/validation/moordyn_validation_test.cpp).
constexpr double kMeanRtol = 0.01;

// ---- OC3 surge, x = x0 + 5 sin(2 pi t / 20) ----

struct Extrema {
  double max = -1.0, min = 1e300;
  IntegratorLog log;
};

Extrema oc3_surge(TimeScheme scheme, double dt_mooring, double dt_coupling, bool automatic) {
  Deck deck = read_deck(testing::shared_path("validation/oc3-hywind/lines.txt"));
  for (Line& l : deck.system.lines)
    l.segments = 20;
  deck.dynamics.scheme = scheme;
  deck.dynamics.time_step = dt_mooring;
  deck.dynamics.auto_time_step = automatic;
  const DynamicModel model(deck.system, deck.dynamics);
  const auto at = [&](double t) {
    Pose p;
    p.translation.x() = 5.0 * std::sin(2 * std::numbers::pi * t / 20.0);
    CoupledKinematics k = model.vessel_kinematics(p);
    const double v = 5.0 * 2 * std::numbers::pi / 20.0 * std::cos(2 * std::numbers::pi * t / 20.0);
    for (auto& vel : k.velocities)
      vel = Eigen::Vector3d(v, 0, 0);
    return k;
  };
  DynamicState st = model.make_state(at(0.0));
  model.relax(st, dt_coupling);
  st.coupled = at(0.0);
  model.evaluate(st);
  Extrema e;
  const int steps = static_cast<int>(std::lround(100.0 / dt_coupling));
  for (int k = 1; k <= steps; ++k) {
    const double t = dt_coupling * k;
    model.step(st, at(t), dt_coupling);
    const double tension = st.results().node_forces[0].back().norm();
    EXPECT_TRUE(std::isfinite(tension));
    if (t >= 80.0 - 1e-9) {
      e.max = std::max(e.max, tension);
      e.min = std::min(e.min, tension);
    }
  }
  e.log = st.integrator;
  return e;
}

TEST(ImplicitValidation, Oc3SurgeGenAlphaAtTenTimesTheRk2Step) {
  const Extrema rk2 = oc3_surge(TimeScheme::RK2, 0.002, 0.01, false);
  // One implicit step cannot span coupling steps (the coupled motion is only known up to the next
  // coupling time), so the GenAlpha run uses dtC = dtM = 0.02 s; the motion is analytic, so this
  // changes nothing else.
  const Extrema ga = oc3_surge(TimeScheme::GenAlpha, 0.02, 0.02, false);
  std::printf(
      "OC3 surge N=20, 80-100 s, line-1 fairlead: RK2 (dtM 0.002 s) max %.1f N min %.1f N; "
      "GenAlpha (dtM 0.02 s) max %.1f N (%+.3f%%) min %.1f N (%+.3f%%); GenAlpha %ld steps, "
      "%ld Newton iterations, %ld Jacobians, %ld halvings\n",
      rk2.max, rk2.min, ga.max, 100 * (ga.max / rk2.max - 1), ga.min, 100 * (ga.min / rk2.min - 1),
      ga.log.steps, ga.log.newton_iterations, ga.log.jacobians, ga.log.step_halvings);
  EXPECT_NEAR(ga.max, rk2.max, kOc3ExtremaRtol * rk2.max);
  EXPECT_NEAR(ga.min, rk2.min, kOc3ExtremaRtol * rk2.min);
  EXPECT_DOUBLE_EQ(ga.log.max_step, 0.02);
}

TEST(ImplicitValidation, Oc3SurgeAutomaticSteps) {
  const Extrema rk2 = oc3_surge(TimeScheme::RK2, 0.002, 0.01, false);
  for (const TimeScheme scheme : {TimeScheme::RK2, TimeScheme::GenAlpha}) {
    const Extrema a = oc3_surge(scheme, 0.001, 0.01, true);
    std::printf(
        "OC3 surge N=20, automatic %s: steps %.4g..%.4g s (%ld); max %.1f N (%+.3f%%) "
        "min %.1f N (%+.3f%%)\n",
        scheme == TimeScheme::RK2 ? "RK2" : "GenAlpha", a.log.min_step, a.log.max_step, a.log.steps,
        a.max, 100 * (a.max / rk2.max - 1), a.min, 100 * (a.min / rk2.min - 1));
    EXPECT_NEAR(a.max, rk2.max, kOc3ExtremaRtol * rk2.max);
    EXPECT_NEAR(a.min, rk2.min, kOc3ExtremaRtol * rk2.min);
  }
}

// ---- MoorDyn r-test cases through their driver files ----

// Column of a channel, with MoorDyn's older point prefix Con<n> read as P<n>.
int column_of(const OutTable& t, const std::string& name) {
  const int j = t.column(name);
  if (j >= 0 || name.size() < 4) return j;
  std::string upper;
  for (const char c : name)
    upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper.rfind("CON", 0) != 0) return -1;
  // Appended rather than "P" + ..., on which GCC 12 warns falsely (-Wrestrict, bug 105329).
  std::string point = "P";
  point.append(name, 3);
  return t.column(point);
}

// A writable copy of a case folder with its deck's dtM and tScheme (and optionally the driver's
// dtC) replaced.
fs::path edited_case(const std::string& name, const std::string& tag, const std::string& dtm,
                     const std::string& scheme, const std::string& dtc) {
  return testing::rtest_case_copy(name, "implicit_" + tag, {dtm, scheme, dtc, ""});
}

// Mean of each channel over [from, to].
std::vector<double> window_means(const OutTable& t, double from, double to) {
  std::vector<double> means(t.names.size(), 0.0);
  int n = 0;
  for (Eigen::Index r = 0; r < t.time.size(); ++r) {
    if (t.time[r] < from - 1e-9 || t.time[r] > to + 1e-9) continue;
    for (std::size_t c = 0; c < means.size(); ++c)
      means[c] += t.values(r, static_cast<Eigen::Index>(c));
    ++n;
  }
  for (double& m : means)
    m /= std::max(n, 1);
  return means;
}

struct CaseRun {
  OutTable table;
  double mooring_step = 0.0;  // s, as the runner reports it
  IntegratorLog log;          // the steps taken
};

CaseRun run_case(const fs::path& dir) {
  const SimulationResult r = run_driver((dir / "md_driver.inp").string());
  return {read_out_table(r.output_path), r.mooring_step, r.integrator};
}

// Largest value of column j.
double peak(const OutTable& t, int j) {
  return t.values.col(j).maxCoeff();
}

double rk2_stable_step(const std::string& name) {
  fs::path deck_path;
  for (const auto& e :
       fs::directory_iterator(testing::shared_path("validation/rtest-moordyn/" + name))) {
    if (e.path().extension() == ".dat") deck_path = e.path();
  }
  Deck deck = read_deck(deck_path.string());
  deck.dynamics.scheme = TimeScheme::RK2;
  return DynamicModel(deck.system, deck.dynamics).stable_step_estimate();
}

void expect_all_finite(const OutTable& t, const std::string& what) {
  EXPECT_TRUE(t.values.allFinite()) << what;
  EXPECT_GT(t.time.size(), 100) << what;
}

// md_case2 and md_case5 with GenAlpha at 10x the largest stable RK2 step (rounded up to divide
// dtOut = 0.1 s), against RK2 at the deck's dtM and against MoorDyn's reference.
void genalpha_case(const std::string& name) {
  const double stable = rk2_stable_step(name);
  // The smallest step of the form 0.1 / k (whole steps per output) that is >= 10x the stable step.
  const int per_output = static_cast<int>(std::floor(0.1 / (10.0 * stable)));
  ASSERT_GE(per_output, 1) << name;
  const double h = 0.1 / per_output;
  ASSERT_GE(h, 10.0 * stable);
  char hs_buf[32];
  std::snprintf(hs_buf, sizeof hs_buf, "%.17g", h);
  const std::string hs = hs_buf;
  // The cases hold their coupled points still (InputsMode 0), so the coupling step may equal the
  // implicit step.
  const CaseRun ga_run = run_case(edited_case(name, "genalpha", hs, "GenAlpha", hs));
  const CaseRun rk2_run = run_case(edited_case(name, "rk2", "0.001", "", ""));
  EXPECT_NEAR(ga_run.mooring_step, h, 1e-12 * h);
  const OutTable &ga = ga_run.table, &rk2 = rk2_run.table;
  const OutTable ref =
      read_out_table(testing::shared_path("validation/rtest-moordyn/" + name + "/expected.MD.out"));
  expect_all_finite(ga, name + " GenAlpha");
  const auto m_ga = window_means(ga, 40, 60), m_rk2 = window_means(rk2, 40, 60),
             m_ref = window_means(ref, 40, 60);
  for (std::size_t c = 0; c < ref.names.size(); ++c) {
    const int j = column_of(ga, ref.names[c]), k = column_of(rk2, ref.names[c]);
    ASSERT_GE(j, 0) << ref.names[c];
    ASSERT_GE(k, 0) << ref.names[c];
    const double a = m_ga[static_cast<std::size_t>(j)], b = m_rk2[static_cast<std::size_t>(k)];
    std::printf(
        "%s GenAlpha at %.4g s (%.1fx the RK2 stable step %.4g s): %s mean 40-60 s %.6g, "
        "RK2 (0.001 s) %.6g (%+.3f%%), MoorDyn %.6g (%+.3f%%)\n",
        name.c_str(), h, h / stable, stable, ref.names[c].c_str(), a, b, 100 * (a / b - 1),
        m_ref[c], 100 * (a / m_ref[c] - 1));
    std::printf(
        "%s %s largest value over the run (transient, reported): GenAlpha %.6g, RK2 "
        "%.6g (%+.2f%%)\n",
        name.c_str(), ref.names[c].c_str(), peak(ga, j), peak(rk2, k),
        100 * (peak(ga, j) / peak(rk2, k) - 1));
    EXPECT_NEAR(a, b, kMeanRtol * std::abs(b)) << name << " " << ref.names[c];
    EXPECT_NEAR(a, m_ref[c], kMeanRtol * std::abs(m_ref[c])) << name << " " << ref.names[c];
  }
}

TEST(ImplicitValidation, Case2SnapStartGenAlphaAtTenTimesTheStableRk2Step) {
  genalpha_case("md_case2");
}

TEST(ImplicitValidation, Case5SeabedImpactGenAlphaAtTenTimesTheStableRk2Step) {
  genalpha_case("md_case5");
}

// Every r-test case with dtM 0 (automatic) for RK2: no hand-set step, no NaN, means within 1% of
// MoorDyn's.
TEST(ImplicitValidation, RtestCasesWithAutomaticSteps) {
  for (const std::string name : {"md_case2", "md_case5", "md_Node_Check_N20"}) {
    const CaseRun run = run_case(edited_case(name, "auto", "0", "", ""));
    const OutTable& ours = run.table;
    const OutTable ref = read_out_table(
        testing::shared_path("validation/rtest-moordyn/" + name + "/expected.MD.out"));
    expect_all_finite(ours, name);
    const auto m_ours = window_means(ours, 40, 60), m_ref = window_means(ref, 40, 60);
    for (std::size_t c = 0; c < ref.names.size(); ++c) {
      const int j = column_of(ours, ref.names[c]);
      ASSERT_GE(j, 0) << ref.names[c];
      const double a = m_ours[static_cast<std::size_t>(j)];
      if (std::abs(m_ref[c]) < 1.0) continue;  // near-zero channels: the 1% is not meaningful
      EXPECT_NEAR(a, m_ref[c], kMeanRtol * std::abs(m_ref[c])) << name << " " << ref.names[c];
    }
    const double stable = rk2_stable_step(name);
    std::printf(
        "%s with automatic RK2 steps: %.4g s (0.5 x the stable step %.4g s), %.4g s after "
        "dividing dtC; %zu channels, means within 1%% of MoorDyn\n",
        name.c_str(), 0.5 * stable, stable, run.mooring_step, ref.names.size());
  }
}

// md_BodiesAndRods (issue 18): a free body carrying a rigid and a pinned rod on three nylon lines
// that snap taut at 16.4 s, under GenAlpha at 10x the largest stable RK2 step (the body's six
// degrees of freedom and the pinned rod's rotation in its Jacobian) against RK2 at the deck's 0.1
// ms, row by row with OpenFAST's criterion (rtol 1e-2, atol from the channel's range), and the
// means over 40-60 s against RK2's and MoorDyn's.
TEST(ImplicitValidation, BodiesAndRodsGenAlphaAtTenTimesTheStableRk2Step) {
  const std::string name = "md_BodiesAndRods";
  const double stable = rk2_stable_step(name);
  const int per_output = static_cast<int>(std::floor(0.1 / (10.0 * stable)));
  ASSERT_GE(per_output, 1);
  const double h = 0.1 / per_output;
  char hs[32];
  std::snprintf(hs, sizeof hs, "%.17g", h);
  const CaseRun ga_run = run_case(edited_case(name, "genalpha", hs, "GenAlpha", hs));
  const CaseRun rk2_run = run_case(edited_case(name, "rk2", "", "", ""));
  const OutTable &ga = ga_run.table, &rk2 = rk2_run.table;
  const OutTable ref =
      read_out_table(testing::shared_path("validation/rtest-moordyn/" + name + "/expected.MD.out"));
  expect_all_finite(ga, name + " GenAlpha");
  ASSERT_EQ(ga.time.size(), rk2.time.size());
  const auto m_ga = window_means(ga, 40, 60), m_rk2 = window_means(rk2, 40, 60),
             m_ref = window_means(ref, 40, 60);
  for (std::size_t c = 0; c < ref.names.size(); ++c) {
    const int j = column_of(ga, ref.names[c]), k = column_of(rk2, ref.names[c]);
    ASSERT_GE(j, 0) << ref.names[c];
    ASSERT_GE(k, 0) << ref.names[c];
    const Eigen::VectorXd a = ga.values.col(j), b = rk2.values.col(k);
    const double range = b.maxCoeff() - b.minCoeff();
    const double atol =
        range > 0 ? std::max(1e-6, std::pow(10.0, std::floor(std::log10(range)) - 1.9)) : 1e-6;
    int passing = 0;
    double worst = 0.0;
    for (Eigen::Index r = 0; r < a.size(); ++r) {
      const double ratio = std::abs(a[r] - b[r]) / (atol + 1e-2 * std::abs(b[r]));
      worst = std::max(worst, ratio);
      if (ratio <= 1.0) ++passing;
    }
    const auto jj = static_cast<std::size_t>(j), kk = static_cast<std::size_t>(k);
    std::printf(
        "%s GenAlpha at %.4g s (%.1fx the RK2 stable step %.4g s): %s rows within OpenFAST's "
        "criterion of RK2 (0.1 ms) %d/%ld (worst %.3g of it); mean 40-60 s %.6g, RK2 %.6g "
        "(%+.3f%%), MoorDyn %.6g (%+.3f%%)\n",
        name.c_str(), h, h / stable, stable, ref.names[c].c_str(), passing,
        static_cast<long>(a.size()), worst, m_ga[jj], m_rk2[kk], 100 * (m_ga[jj] / m_rk2[kk] - 1),
        m_ref[c], 100 * (m_ga[jj] / m_ref[c] - 1));
    EXPECT_EQ(passing, a.size()) << ref.names[c] << ": worst " << worst;
    EXPECT_NEAR(m_ga[jj], m_rk2[kk], kMeanRtol * std::abs(m_rk2[kk])) << ref.names[c];
  }
  std::printf("%s GenAlpha: %ld steps, %ld Newton iterations, %ld Jacobians\n", name.c_str(),
              ga_run.log.steps, ga_run.log.newton_iterations, ga_run.log.jacobians);
}

}  // namespace
}  // namespace moorsim
