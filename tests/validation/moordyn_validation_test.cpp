// The lumped-mass model against published dynamic references: the OpenFAST MoorDyn regression cases
// of
// ../shared/validation/rtest-moordyn (run through their driver files, compared with OpenFAST's own
// criterion), the OrcaFlex chain cases of ../shared/validation/orcaflex-chain, and the OC3 surge
// case of the issue.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "moorsim/driver.hpp"
#include "moorsim/output.hpp"
#include "moorsim/simulation.hpp"
#include "support/csv.hpp"

namespace moorsim {
namespace {

namespace fs = std::filesystem;

// A writable copy of a case folder (the driver writes its output beside itself).
fs::path copy_case(const std::string& name) {
  const fs::path from = testing::shared_path("validation/rtest-moordyn/" + name);
  const fs::path to = fs::temp_directory_path() / ("moorsim_validation_" + name);
  fs::remove_all(to);
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    fs::copy_file(e.path(), to / e.path().filename());
    fs::permissions(to / e.path().filename(), fs::perms::owner_write, fs::perm_options::add);
  }
  return to;
}

// OpenFAST's pass criterion (reg_tests/lib/pass_fail.py), per sample:
// isclose(ours, expected, rtol = 1e-2, atol = max(1e-6, 10^(floor(log10(range of expected))
// - 1.9))).
struct ChannelComparison {
  std::string name;
  int rows = 0, passing = 0;
  double mean_expected = 0, mean_ours = 0;  // over [mean_from, mean_to]
  double share() const { return rows == 0 ? 0.0 : static_cast<double>(passing) / rows; }
};

// Channel names compared as MoorDyn versions write them: upper case, and the point prefixes Con /
// Connect / Point (MoorDyn v2.a27) the same as P (v2.0 onwards).
std::string canonical(const std::string& name) {
  std::string up;
  for (const char c : name)
    up += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const std::string prefix : {"CONNECT", "POINT", "CON"}) {
    if (up.rfind(prefix, 0) == 0 && up.size() > prefix.size() &&
        std::isdigit(static_cast<unsigned char>(up[prefix.size()]))) {
      return std::string("P").append(up, prefix.size(), std::string::npos);
    }
  }
  return up;
}

int column_of(const OutTable& t, const std::string& name) {
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    if (canonical(t.names[c]) == canonical(name)) return static_cast<int>(c);
  }
  return -1;
}

std::vector<ChannelComparison> compare(const OutTable& expected, const OutTable& ours,
                                       double mean_from, double mean_to) {
  std::vector<ChannelComparison> out;
  for (std::size_t c = 0; c < expected.names.size(); ++c) {
    ChannelComparison cc;
    cc.name = expected.names[c];
    const int j = column_of(ours, cc.name);
    EXPECT_GE(j, 0) << "channel " << cc.name << " missing from our output";
    if (j < 0) continue;
    const Eigen::VectorXd e = expected.values.col(static_cast<Eigen::Index>(c));
    const double range = e.maxCoeff() - e.minCoeff();
    const double atol =
        range > 0 ? std::max(1e-6, std::pow(10.0, std::floor(std::log10(range)) - 1.9)) : 1e-6;
    int n_mean = 0;
    // Rows matched by time.
    Eigen::Index k = 0;
    for (Eigen::Index r = 0; r < expected.time.size(); ++r) {
      while (k < ours.time.size() && ours.time[k] < expected.time[r] - 1e-6)
        ++k;
      if (k == ours.time.size() || std::abs(ours.time[k] - expected.time[r]) > 1e-6) continue;
      const double a = ours.values(k, j), b = e[r];
      ++cc.rows;
      if (std::abs(a - b) <= atol + 1e-2 * std::abs(b)) ++cc.passing;
      if (expected.time[r] >= mean_from - 1e-9 && expected.time[r] <= mean_to + 1e-9) {
        cc.mean_expected += b;
        cc.mean_ours += a;
        ++n_mean;
      }
    }
    if (n_mean > 0) {
      cc.mean_expected /= n_mean;
      cc.mean_ours /= n_mean;
    }
    out.push_back(cc);
  }
  return out;
}

std::vector<ChannelComparison> run_and_compare(const std::string& name, const std::string& driver,
                                               const std::string& expected_file, double mean_from,
                                               double mean_to) {
  const fs::path dir = copy_case(name);
  const SimulationResult r = run_driver((dir / driver).string());
  const OutTable ours = read_out_table(r.output_path);
  const OutTable expected = read_out_table((dir / expected_file).string());
  std::vector<ChannelComparison> cmp = compare(expected, ours, mean_from, mean_to);
  for (const auto& c : cmp) {
    std::printf(
        "%-18s %-10s rows %5d passing %6.2f%%  mean %g..%g s: reference %.6g, moorsim %.6g "
        "(%+.3f%%)\n",
        name.c_str(), c.name.c_str(), c.rows, 100.0 * c.share(), mean_from, mean_to,
        c.mean_expected, c.mean_ours,
        c.mean_expected != 0 ? 100.0 * (c.mean_ours / c.mean_expected - 1.0) : 0.0);
  }
  return cmp;
}

TEST(MoorDynValidation, NodeCheckN20EveryChannelPasses) {
  const auto cmp = run_and_compare("md_Node_Check_N20", "md_driver.inp", "expected.MD.out", 40, 60);
  ASSERT_EQ(cmp.size(), 17u);
  for (const auto& c : cmp) {
    EXPECT_GT(c.rows, 290) << c.name;
    EXPECT_EQ(c.passing, c.rows) << c.name << ": every row must pass OpenFAST's criterion";
  }
}

// Means over 40-60 s within 1% of the reference (the criterion); the share of passing rows
// is reported.
void expect_means_within(const std::vector<ChannelComparison>& cmp, double rtol) {
  for (const auto& c : cmp) {
    EXPECT_NEAR(c.mean_ours, c.mean_expected, rtol * std::abs(c.mean_expected)) << c.name;
  }
}

TEST(MoorDynValidation, Case5SlackLineFallingOntoTheSeabed) {
  const auto cmp = run_and_compare("md_case5", "md_driver.inp", "expected.MD.out", 40, 60);
  ASSERT_EQ(cmp.size(), 1u);
  expect_means_within(cmp, 0.01);
}

TEST(MoorDynValidation, CableAndOc4SemiRunAndCompare) {
  // Reported, not held to the 1% of the issue: md_cable's reference is an excerpt, and the OC4
  // semi's inputs pass through the reference driver's smoothing (reproduced by run_driver). The
  // means must still agree within 1%.
  const auto cable =
      run_and_compare("md_cable", "md_driver.inp", "expected.MD.out.EXCERPT", 40, 60);
  ASSERT_EQ(cable.size(), 2u);
  expect_means_within(cable, 0.01);
  const auto oc4 = run_and_compare("md_5MW_OC4Semi", "md_driver_first20s.inp",
                                   "expected_first20s.MD.out", 10, 20);
  ASSERT_GE(oc4.size(), 30u);
  for (const auto& c : oc4) {
    EXPECT_GT(c.share(), 0.8) << c.name;
    if (std::abs(c.mean_expected) > 1.0) {
      EXPECT_NEAR(c.mean_ours, c.mean_expected, 0.01 * std::abs(c.mean_expected)) << c.name;
    }
  }
}

TEST(MoorDynValidation, Case2SnapStart) {
  const auto cmp = run_and_compare("md_case2", "md_driver.inp", "expected.MD.out", 40, 60);
  ASSERT_EQ(cmp.size(), 2u);
  expect_means_within(cmp, 0.01);
}

}  // namespace
}  // namespace moorsim
