// Determinism: two runs of the same case are bit-identical, and so are runs on concurrent threads.
//
// moorsim starts no threads of its own (no std::thread, no parallel algorithms, Eigen without
// OpenMP); its models are immutable and thread-compatible, so several states (of one model or of
// several) may be advanced from several threads at once. These tests check exactly that: the
// same sequence of calls gives the same bits, whether it runs alone, twice, or beside another.
#include <gtest/gtest.h>

#include <dirent.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"
#include "support/csv.hpp"

namespace moorsim {
namespace {

const std::string kOc3MoorDyn = moorsim::testing::shared_path("validation/oc3-hywind/lines.txt");
const std::string kOc3Map = moorsim::testing::source_path("examples/oc3/OC3Hywind_MAP.dat");
const std::string kOc4Map = moorsim::testing::source_path("examples/oc4/OC4DeepCwindSemi_MAP.dat");

constexpr double kPi = 3.14159265358979323846;

// Bit-for-bit equality of two arrays of doubles (distinguishes -0.0 from 0.0 and compares NaN
// payloads), reporting the first difference.
::testing::AssertionResult same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::memcmp(&a[k], &b[k], sizeof(double)) != 0) {
      return ::testing::AssertionFailure()
             << "entry " << k << " of " << a.size() << ": " << a[k] << " vs " << b[k]
             << " (difference " << a[k] - b[k] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// A dynamic run of OC3-Hywind: the catenary start, then `steps` coupling steps of 0.01 s with the
// vessel points surging 5 sin(2 pi t / 20) m. Returns every state vector and fairlead tension, in
// order.
std::vector<double> oc3_dynamic_run(const DynamicModel& model, int steps) {
  const std::vector<int>& coupled = model.coupled_points();
  const auto kinematics = [&](double t) {
    const double w = 2.0 * kPi / 20.0;
    CoupledKinematics k;
    for (const int i : coupled) {
      Eigen::Vector3d p = model.system().points[static_cast<std::size_t>(i)].position;
      p.x() += 5.0 * std::sin(w * t);
      k.positions.push_back(p);
      k.velocities.emplace_back(5.0 * w * std::cos(w * t), 0.0, 0.0);
    }
    return k;
  };
  DynamicState state = model.make_state(kinematics(0.0));
  std::vector<double> history;
  constexpr double dt = 0.01;
  for (int k = 1; k <= steps; ++k) {
    model.step(state, kinematics(k * dt), dt);
    history.insert(history.end(), state.x.data(), state.x.data() + state.x.size());
    for (std::size_t l = 0; l < state.results().node_forces.size(); ++l)
      history.push_back(state.results().node_forces[l].back().norm());
  }
  return history;
}

std::shared_ptr<const DynamicModel> oc3_model() {
  Deck deck = read_deck(kOc3MoorDyn);
  return std::make_shared<const DynamicModel>(deck.system, deck.dynamics);
}

// A statics sweep: surge -30..30 m and yaw -10..10 deg, warm-started, every point position, line
// force and vessel load.
std::vector<double> statics_sweep(const std::string& deck_path, double depth) {
  ReadOptions read;
  read.depth = depth;
  const Deck deck = read_deck(deck_path, read);
  StaticsState state = make_statics_state(deck.system);
  std::vector<double> out;
  for (int i = 0; i <= 20; ++i) {
    Pose pose;
    pose.translation.x() = -30.0 + 3.0 * i;
    pose.rotation.z() = (-10.0 + i) * kPi / 180.0;
    const StaticsSummary summary = solve_statics(deck.system, pose, state, deck.statics);
    EXPECT_TRUE(summary.converged()) << summary.message;
    for (const LineStatics& line : state.results().lines) {
      out.insert(out.end(), line.force_on_fairlead.data(), line.force_on_fairlead.data() + 3);
      out.insert(out.end(), line.force_on_anchor.data(), line.force_on_anchor.data() + 3);
    }
    for (const Eigen::Vector3d& p : state.point_positions)
      out.insert(out.end(), p.data(), p.data() + 3);
    out.insert(out.end(), state.results().vessel_load.data(),
               state.results().vessel_load.data() + 6);
    const Matrix6d k = vessel_stiffness(deck.system, state, deck.statics.line);
    out.insert(out.end(), k.data(), k.data() + 36);
  }
  return out;
}

// Threads of this process (Linux: the entries of /proc/self/task); 0 when unknown.
int thread_count() {
  DIR* dir = opendir("/proc/self/task");
  if (dir == nullptr) return 0;
  int n = 0;
  while (const dirent* entry = readdir(dir)) {
    if (entry->d_name[0] != '.') ++n;
  }
  closedir(dir);
  return n;
}

constexpr int kSteps = 1000;  // 10 s of OC3 under surge

TEST(Determinism, TwoDynamicRunsAreBitIdentical) {
  // Each run reads the deck and builds its model afresh.
  const std::vector<double> first = oc3_dynamic_run(*oc3_model(), kSteps);
  const std::vector<double> second = oc3_dynamic_run(*oc3_model(), kSteps);
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(same_bits(first, second));
  // The run did move: the last fairlead tensions differ from the first ones.
  EXPECT_NE(first.back(), first[first.size() / kSteps - 1]);
}

TEST(Determinism, TwoStaticsSweepsAreBitIdentical) {
  for (const auto& [path, depth] : {std::pair{kOc3Map, 320.0}, std::pair{kOc4Map, 200.0}}) {
    const std::vector<double> first = statics_sweep(path, depth);
    const std::vector<double> second = statics_sweep(path, depth);
    EXPECT_TRUE(same_bits(first, second)) << path;
  }
}

TEST(Determinism, ConcurrentThreadsMatchTheSerialRun) {
  const std::vector<double> serial = oc3_dynamic_run(*oc3_model(), kSteps);
  const std::vector<double> serial_statics = statics_sweep(kOc3Map, 320.0);

  // Two models on two threads, one shared model with two states on two more, and a statics sweep
  // beside them: four threads at once.
  const auto own = oc3_model(), other = oc3_model(), shared = oc3_model();
  std::vector<double> a, b, c, d, s;
  {
    std::vector<std::thread> threads;
    threads.emplace_back([&] { a = oc3_dynamic_run(*own, kSteps); });
    threads.emplace_back([&] { b = oc3_dynamic_run(*other, kSteps); });
    threads.emplace_back([&] { c = oc3_dynamic_run(*shared, kSteps); });
    threads.emplace_back([&] { d = oc3_dynamic_run(*shared, kSteps); });
    threads.emplace_back([&] { s = statics_sweep(kOc3Map, 320.0); });
    for (std::thread& t : threads)
      t.join();
  }
  EXPECT_TRUE(same_bits(serial, a)) << "own model";
  EXPECT_TRUE(same_bits(serial, b)) << "second model";
  EXPECT_TRUE(same_bits(serial, c)) << "shared model, first state";
  EXPECT_TRUE(same_bits(serial, d)) << "shared model, second state";
  EXPECT_TRUE(same_bits(serial_statics, s)) << "statics";
}

TEST(Determinism, TheLibraryStartsNoThreads) {
  const int before = thread_count();
  if (before == 0) GTEST_SKIP() << "/proc/self/task is not readable here";
  const auto model = oc3_model();
  (void)oc3_dynamic_run(*model, 10);
  (void)statics_sweep(kOc3Map, 320.0);
  DynamicState state = model->make_state(model->vessel_kinematics(Pose{}));
  const LumpedMassStaticsSummary summary = model->solve_static(state);
  EXPECT_TRUE(summary.converged()) << summary.message;
  EXPECT_EQ(thread_count(), before);
#if defined(_OPENMP) || defined(EIGEN_HAS_OPENMP)
  ADD_FAILURE() << "built with OpenMP: Eigen may start threads";
#endif
}

}  // namespace
}  // namespace moorsim
