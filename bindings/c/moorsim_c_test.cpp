// The C API through its header only: results, and an error status (never a crash) for a NULL
// handle, a NULL argument, a bad index, a bad or non-finite argument and calls out of order; the
// vessel orientations that turn clamped line ends (moorsim_c_orientation_test.cpp compares them
// with the C++ API).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "moorsim/moorsim.h"
#include "support/csv.hpp"
#include "support/decks.hpp"
#include "support/pattern.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 0.01;

// OC3-Hywind with 10 segments per line and a short relaxation (support/decks.hpp).
const char* const kDeck = moorsim::testing::kOc3CoarseDeck;

std::string oc3_deck_path() {
  return moorsim::testing::shared_path("validation/oc3-hywind/lines.txt");
}

// A status and the message it left.
struct Outcome {
  int status;
  std::string message;
};

Outcome run(const std::function<int()>& call) {
  const int status = call();
  return {status, moorsim_last_error()};
}

// An RAII handle.
struct System {
  moorsim_system* h = nullptr;
  explicit System(const char* text = kDeck) {
    EXPECT_EQ(moorsim_system_create_from_string(text, "coarse.dat", kNaN, &h), MOORSIM_OK)
        << moorsim_last_error();
  }
  ~System() {
    if (h != nullptr) moorsim_system_destroy(h);
  }
  System(const System&) = delete;
  System& operator=(const System&) = delete;
};

// Kinematics of the three coupled points surging by x with velocity v.
struct Kinematics {
  double positions[9];
  double velocities[9];
};

Kinematics surge(double t, double amplitude = 5.0) {
  const double r0[9] = {5.2, 0.0, -70.0, -2.6, 4.5, -70.0, -2.6, -4.5, -70.0};
  const double w = 2.0 * M_PI / 20.0;
  Kinematics k{};
  for (int i = 0; i < 9; ++i)
    k.positions[i] = r0[i];
  for (int p = 0; p < 3; ++p) {
    k.positions[3 * p] += amplitude * std::sin(w * t);
    k.velocities[3 * p] = amplitude * w * std::cos(w * t);
  }
  return k;
}

// Initialises and runs `steps` coupling steps.
void run_steps(moorsim_system* h, int steps, double amplitude = 5.0, int first = 1) {
  for (int k = first; k < first + steps; ++k) {
    const Kinematics next = surge(k * kDt, amplitude);
    ASSERT_EQ(
        moorsim_dynamics_step(h, (k - 1) * kDt, kDt, next.positions, next.velocities, nullptr),
        MOORSIM_OK)
        << moorsim_last_error();
  }
}

void init(moorsim_system* h, double amplitude = 5.0) {
  const Kinematics k0 = surge(0.0, amplitude);
  ASSERT_EQ(moorsim_dynamics_init(h, 0.0, kDt, k0.positions, k0.velocities), MOORSIM_OK)
      << moorsim_last_error();
}

std::vector<unsigned char> checkpoint(const moorsim_system* h) {
  size_t size = 0;
  EXPECT_EQ(moorsim_checkpoint_save(h, nullptr, 0, &size), MOORSIM_OK) << moorsim_last_error();
  std::vector<unsigned char> bytes(size);
  EXPECT_EQ(moorsim_checkpoint_save(h, bytes.data(), bytes.size(), &size), MOORSIM_OK);
  return bytes;
}

std::vector<double> fairlead_tensions(const moorsim_system* h) {
  std::vector<double> t(3);
  for (int l = 0; l < 3; ++l)
    EXPECT_EQ(moorsim_dynamics_fairlead_tension(h, l, &t[static_cast<std::size_t>(l)]), MOORSIM_OK);
  return t;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(CApi, LibraryFunctions) {
  EXPECT_TRUE(
      moorsim::testing::matches_pattern(std::string(moorsim_version()), R"(\d+\.\d+\.\d+)"));
  EXPECT_STREQ(moorsim_status_string(MOORSIM_OK), "success");
  for (const int s : {MOORSIM_ERROR_INPUT, MOORSIM_ERROR_SOLVER, MOORSIM_ERROR_NULL,
                      MOORSIM_ERROR_INDEX, MOORSIM_ERROR_INTERNAL}) {
    EXPECT_GT(std::strlen(moorsim_status_string(s)), 5u);
  }
  EXPECT_STREQ(moorsim_status_string(42), "unknown status");
  EXPECT_EQ(MOORSIM_OK, 0);
}

TEST(CApi, CreateFromFileAndString) {
  moorsim_system* h = nullptr;
  ASSERT_EQ(moorsim_system_create_from_file(oc3_deck_path().c_str(), kNaN, &h), MOORSIM_OK)
      << moorsim_last_error();
  EXPECT_STREQ(moorsim_last_error(), "") << "a success leaves no message";
  int lines = 0, points = 0, coupled = 0, segments = 0, id = 0, kind = -1, point = -1;
  EXPECT_EQ(moorsim_system_line_count(h, &lines), MOORSIM_OK);
  EXPECT_EQ(moorsim_system_point_count(h, &points), MOORSIM_OK);
  EXPECT_EQ(moorsim_system_coupled_point_count(h, &coupled), MOORSIM_OK);
  EXPECT_EQ(lines, 3);
  EXPECT_EQ(points, 6);
  EXPECT_EQ(coupled, 3);
  EXPECT_EQ(moorsim_system_line_segment_count(h, 2, &segments), MOORSIM_OK);
  EXPECT_EQ(segments, 20);
  EXPECT_EQ(moorsim_system_line_id(h, 2, &id), MOORSIM_OK);
  EXPECT_EQ(id, 3);
  EXPECT_EQ(moorsim_system_coupled_point(h, 1, &point), MOORSIM_OK);
  EXPECT_EQ(point, 4);
  EXPECT_EQ(moorsim_system_point_id(h, point, &id), MOORSIM_OK);
  EXPECT_EQ(id, 5);
  EXPECT_EQ(moorsim_system_point_kind(h, point, &kind), MOORSIM_OK);
  EXPECT_EQ(kind, MOORSIM_POINT_VESSEL);
  EXPECT_EQ(moorsim_system_point_kind(h, 0, &kind), MOORSIM_OK);
  EXPECT_EQ(kind, MOORSIM_POINT_FIXED);
  double r[3], depth = 0;
  EXPECT_EQ(moorsim_system_point_position(h, point, r), MOORSIM_OK);
  EXPECT_EQ(r[1], 4.5);
  EXPECT_EQ(moorsim_system_depth(h, &depth), MOORSIM_OK);
  EXPECT_EQ(depth, 320.0);
  EXPECT_EQ(moorsim_system_destroy(h), MOORSIM_OK);
  // A depth given overrides the deck's.
  ASSERT_EQ(moorsim_system_create_from_string(kDeck, nullptr, 400.0, &h), MOORSIM_OK);
  EXPECT_EQ(moorsim_system_depth(h, &depth), MOORSIM_OK);
  EXPECT_EQ(depth, 400.0);
  EXPECT_EQ(moorsim_system_destroy(h), MOORSIM_OK);
}

TEST(CApi, DeckErrorsAreInputErrorsWithTheirLocation) {
  moorsim_system* h = nullptr;
  Outcome o = run([&] { return moorsim_system_create_from_file("/no/such/deck.txt", kNaN, &h); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("moorsim_system_create_from_file: "), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("/no/such/deck.txt"), std::string::npos) << o.message;
  EXPECT_EQ(h, nullptr);
  o = run([&] { return moorsim_system_create_from_string("hello\nworld\n", "x.dat", kNaN, &h); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("unrecognised deck format"), std::string::npos) << o.message;
  // moorsim issue 16 (6): MoorDyn's line types under MAP's LINE DICTIONARY with md_VIV's column
  // names (cIntDamp) are a MoorDyn deck; they were read as a MAP deck ("unknown section").
  std::string dictionary = kDeck;
  dictionary.replace(dictionary.find("LINE TYPES"), 10, "LINE DICTIONARY");
  const std::string header = "TypeName   Diam    Mass/m     EA         BA/-zeta";
  dictionary.replace(dictionary.find(header), header.size(),
                     "LineType   Diam    MassDenInAir EA       cIntDamp");
  ASSERT_EQ(moorsim_system_create_from_string(dictionary.c_str(), "viv.dat", kNaN, &h), MOORSIM_OK)
      << moorsim_last_error();
  int lines = 0;
  EXPECT_EQ(moorsim_system_line_count(h, &lines), MOORSIM_OK);
  EXPECT_EQ(lines, 3);
  EXPECT_EQ(moorsim_system_destroy(h), MOORSIM_OK);
  h = nullptr;
  std::string bad = kDeck;
  bad.replace(bad.find("902.2     10"), 12, "902.2     ab");
  o = run([&] { return moorsim_system_create_from_string(bad.c_str(), "bad.dat", kNaN, &h); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_TRUE(moorsim::testing::contains_pattern(o.message, R"(bad\.dat:19: )")) << o.message;
  EXPECT_EQ(h, nullptr);
  for (const double depth : {-1.0, 0.0, kInf}) {
    o = run([&] { return moorsim_system_create_from_string(kDeck, "x", depth, &h); });
    EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
    EXPECT_NE(o.message.find("depth"), std::string::npos) << o.message;
  }
}

TEST(CApi, Statics) {
  System s;
  double t = 0;
  Outcome o = run([&] { return moorsim_statics_fairlead_tension(s.h, 0, &t); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT) << "no solution yet";
  EXPECT_NE(o.message.find("moorsim_statics_solve"), std::string::npos) << o.message;
  const double offset[6] = {0, 0, 0, 0, 0, 0};
  ASSERT_EQ(moorsim_statics_solve(s.h, offset), MOORSIM_OK) << moorsim_last_error();
  double t0[3];
  for (int l = 0; l < 3; ++l) {
    EXPECT_EQ(moorsim_statics_fairlead_tension(s.h, l, &t0[l]), MOORSIM_OK);
    EXPECT_GT(t0[l], 8e5);
    double ta = 0;
    EXPECT_EQ(moorsim_statics_anchor_tension(s.h, l, &ta), MOORSIM_OK);
    EXPECT_LT(ta, t0[l]);
  }
  EXPECT_NEAR(t0[1], t0[2], 1e-6 * t0[1]);
  double load[6], k[36], r[3];
  EXPECT_EQ(moorsim_statics_vessel_load(s.h, load), MOORSIM_OK);
  EXPECT_NEAR(load[0], 0.0, 1e-3 * t0[0]);
  EXPECT_LT(load[2], 0.0) << "the lines pull the vessel down";
  EXPECT_EQ(moorsim_statics_stiffness(s.h, k), MOORSIM_OK);
  EXPECT_GT(k[0], 1e4);
  EXPECT_NEAR(k[0], k[7], 1e-3 * k[0]) << "surge and sway stiffness of three symmetric lines";
  EXPECT_EQ(moorsim_statics_point_position(s.h, 3, r), MOORSIM_OK);
  EXPECT_EQ(r[0], 5.2);
  // A surge offset: line 1 (toward +x) slackens.
  const double surge_offset[6] = {10, 0, 0, 0, 0, 0};
  ASSERT_EQ(moorsim_statics_solve(s.h, surge_offset), MOORSIM_OK);
  double t1 = 0;
  EXPECT_EQ(moorsim_statics_fairlead_tension(s.h, 0, &t1), MOORSIM_OK);
  EXPECT_LT(t1, t0[0]);
  EXPECT_EQ(moorsim_statics_point_position(s.h, 3, r), MOORSIM_OK);
  EXPECT_EQ(r[0], 15.2);
  // A non-finite offset is refused and the last solution kept.
  const double nan_offset[6] = {0, 0, 0, kNaN, 0, 0};
  o = run([&] { return moorsim_statics_solve(s.h, nan_offset); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("offset"), std::string::npos) << o.message;
  double t2 = 0;
  EXPECT_EQ(moorsim_statics_fairlead_tension(s.h, 0, &t2), MOORSIM_OK);
  EXPECT_EQ(t2, t1);
}

// The OC3-Hywind spar of examples/oc3/oc3_spar_body.txt under a 1 MN thrust at the 90 m hub.
TEST(CApi, PlatformEquilibrium) {
  System s;
  double k[36];
  Outcome o = run([&] { return moorsim_platform_stiffness(s.h, k); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("moorsim_platform_solve"), std::string::npos) << o.message;
  moorsim_body body = {};
  body.mass = 8066048;
  body.center_of_gravity[2] = -77.9813154986184;
  body.volume = 8029.20920021621;
  body.center_of_buoyancy[2] = -62.06565518896409;
  body.waterplane_area = 33.18307240354219;
  body.waterplane_moments[0] = body.waterplane_moments[1] = 87.6240505656036;
  const double thrust = 1e6, load[6] = {thrust, 0, 0, 0, 90 * thrust, 0};
  double offset[6];
  ASSERT_EQ(moorsim_platform_solve(s.h, &body, load, offset), MOORSIM_OK) << moorsim_last_error();
  EXPECT_GT(offset[0], 20.0);
  EXPECT_GT(offset[4], 0.0);
  // The balance in the x-z plane, written out: the lines' load at the offset (the handle's statics
  // now), weight at R r_G, buoyancy at R r_B, the waterplane, the thrust.
  double lines[6];
  ASSERT_EQ(moorsim_statics_vessel_load(s.h, lines), MOORSIM_OK);
  const double g = 9.80665, rho_g = 1025 * g, w = body.mass * g, b = rho_g * body.volume;
  const double pitch = offset[4];
  const double fz = lines[2] - w + b - rho_g * body.waterplane_area * offset[2];
  const double my = lines[4] + w * body.center_of_gravity[2] * std::sin(pitch) -
                    b * body.center_of_buoyancy[2] * std::sin(pitch) -
                    rho_g * body.waterplane_moments[1] * pitch + load[4];
  // The solve stops at 1e-3 N and N m; the sums carry round-off of loads of 1e8 N and 1e10 N m.
  EXPECT_NEAR(lines[0] + thrust, 0.0, 1e-2);
  EXPECT_NEAR(fz, 0.0, 1e-2);
  EXPECT_NEAR(my, 0.0, 1.0);
  double mooring[36];
  ASSERT_EQ(moorsim_platform_stiffness(s.h, k), MOORSIM_OK);
  ASSERT_EQ(moorsim_statics_stiffness(s.h, mooring), MOORSIM_OK);
  EXPECT_NEAR(k[14] - mooring[14], rho_g * body.waterplane_area, 1e-6 * rho_g);
  // Bad bodies and loads are input errors; a later statics solve drops the platform stiffness.
  moorsim_body bad = body;
  bad.mass = -1;
  o = run([&] { return moorsim_platform_solve(s.h, &bad, load, offset); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("body mass must be a finite number >= 0, got -1"), std::string::npos)
      << o.message;
  const double nan_load[6] = {0, 0, kNaN, 0, 0, 0};
  o = run([&] { return moorsim_platform_solve(s.h, &body, nan_load, offset); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("external load FZ must be finite"), std::string::npos) << o.message;
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  ASSERT_EQ(moorsim_statics_solve(s.h, zero), MOORSIM_OK);
  EXPECT_EQ(moorsim_platform_stiffness(s.h, k), MOORSIM_ERROR_INPUT);
}

TEST(CApi, DynamicsStepsAndReports) {
  System s;
  double t = 0;
  Outcome o = run([&] { return moorsim_dynamics_time(s.h, &t); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("moorsim_dynamics_init"), std::string::npos) << o.message;
  init(s.h);
  int relaxed = 0, converged = 0, size = 0;
  double simulated = 0;
  EXPECT_EQ(moorsim_dynamics_relaxation(s.h, &relaxed, &converged, &simulated), MOORSIM_OK);
  EXPECT_EQ(relaxed, 1);
  EXPECT_GT(simulated, 0.0);
  EXPECT_EQ(moorsim_dynamics_state_size(s.h, &size), MOORSIM_OK);
  EXPECT_EQ(size, 3 * 6 * 9);
  run_steps(s.h, 50);
  EXPECT_EQ(moorsim_dynamics_time(s.h, &t), MOORSIM_OK);
  EXPECT_NEAR(t, 0.5, 1e-12);
  double forces[9], tension = 0, r[3], v[3], f[3], rp[3];
  EXPECT_EQ(moorsim_dynamics_coupled_forces(s.h, forces), MOORSIM_OK);
  EXPECT_GT(forces[0], 1e5) << "line 1 pulls its fairlead toward its anchor (+x)";
  EXPECT_EQ(moorsim_dynamics_fairlead_tension(s.h, 0, &tension), MOORSIM_OK);
  EXPECT_NEAR(tension,
              std::sqrt(forces[0] * forces[0] + forces[1] * forces[1] + forces[2] * forces[2]),
              1e-9 * tension)
      << "a point with one line and no loads of its own: the line's end force";
  double node_n = 0, anchor = 0;
  EXPECT_EQ(moorsim_dynamics_node_tension(s.h, 0, 10, &node_n), MOORSIM_OK);
  EXPECT_EQ(node_n, tension);
  EXPECT_EQ(moorsim_dynamics_anchor_tension(s.h, 0, &anchor), MOORSIM_OK);
  EXPECT_LT(anchor, tension);
  EXPECT_EQ(moorsim_dynamics_node_position(s.h, 0, 10, r), MOORSIM_OK);
  const Kinematics now = surge(0.5);
  EXPECT_EQ(r[0], now.positions[0]);
  EXPECT_EQ(moorsim_dynamics_node_velocity(s.h, 0, 10, v), MOORSIM_OK);
  EXPECT_EQ(v[0], now.velocities[0]);
  EXPECT_EQ(moorsim_dynamics_point_force(s.h, 3, f), MOORSIM_OK);
  EXPECT_EQ(f[0], forces[0]);
  EXPECT_EQ(moorsim_dynamics_point_position(s.h, 0, rp), MOORSIM_OK);
  EXPECT_EQ(rp[0], 853.87);
  // Channels: FAIRTEN and ANCHTEN of every line (the deck lists none).
  int count = 0;
  EXPECT_EQ(moorsim_channel_count(s.h, &count), MOORSIM_OK);
  EXPECT_EQ(count, 6);
  char name[16];
  EXPECT_EQ(moorsim_channel_name(s.h, 0, name, sizeof name), MOORSIM_OK);
  EXPECT_STREQ(name, "FAIRTEN1");
  double value = 0;
  EXPECT_EQ(moorsim_channel_value(s.h, 0, &value), MOORSIM_OK);
  EXPECT_EQ(value, tension);
  char tiny[4];
  o = run([&] { return moorsim_channel_name(s.h, 0, tiny, sizeof tiny); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("too small"), std::string::npos) << o.message;
  // The step's t must be the state's.
  const Kinematics next = surge(0.51);
  o = run([&] {
    return moorsim_dynamics_step(s.h, 0.2, kDt, next.positions, next.velocities, nullptr);
  });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("state's time"), std::string::npos) << o.message;
  // End releases the dynamics.
  EXPECT_EQ(moorsim_module_end(s.h), MOORSIM_OK);
  EXPECT_EQ(moorsim_dynamics_time(s.h, &t), MOORSIM_ERROR_INPUT);
}

TEST(CApi, DynamicsOptionsOverrideTheDeck) {
  // The deck's own dtM set again changes nothing, bit for bit; another dtM changes the result.
  const auto tensions_after = [](const std::vector<std::pair<const char*, double>>& options) {
    System s;
    for (const auto& [name, value] : options)
      EXPECT_EQ(moorsim_dynamics_set_option(s.h, name, value), MOORSIM_OK) << moorsim_last_error();
    init(s.h);
    run_steps(s.h, 20);
    int relaxed = 0, converged = 0;
    double simulated = 0;
    EXPECT_EQ(moorsim_dynamics_relaxation(s.h, &relaxed, &converged, &simulated), MOORSIM_OK);
    std::vector<double> t = fairlead_tensions(s.h);
    t.push_back(relaxed);
    t.push_back(simulated);
    return t;
  };
  const std::vector<double> deck = tensions_after({});
  EXPECT_EQ(deck[3], 1.0) << "the deck relaxes";
  EXPECT_TRUE(bitwise_equal(tensions_after({{"dtM", 0.002}}), deck)) << "the deck's dtM is 2 ms";
  const std::vector<double> finer = tensions_after({{"DTM", 0.001}});
  EXPECT_FALSE(bitwise_equal(finer, deck));
  EXPECT_NEAR(finer[0], deck[0], 1e-3 * deck[0]);
  // No relaxation (TmaxIC 0), and a shorter one.
  const std::vector<double> unrelaxed = tensions_after({{"TmaxIC", 0.0}});
  EXPECT_EQ(unrelaxed[3], 0.0);
  const std::vector<double> short_relaxation =
      tensions_after({{"tmaxic", 2.0}, {"dtIC", 0.5}, {"CdScaleIC", 2.0}, {"threshIC", 1e-9}});
  EXPECT_EQ(short_relaxation[3], 1.0);
  EXPECT_LE(short_relaxation[4], 2.0 + 1e-9);
  // Automatic steps (dtM 0) run as well.
  const std::vector<double> automatic = tensions_after({{"dtM", 0.0}});
  EXPECT_NEAR(automatic[0], deck[0], 1e-2 * deck[0]);

  // Bad names and values are input errors that leave the handle as it was.
  System s;
  init(s.h);
  run_steps(s.h, 2);
  struct Bad {
    const char* name;
    double value;
    const char* needle;
  };
  for (const Bad& bad :
       {Bad{"dtM", -1.0, "dtM"}, Bad{"TmaxIC", -2.0, "TmaxIC"}, Bad{"threshIC", 0.0, "threshIC"},
        Bad{"dtOut", 1.0, "unknown dynamics option"}, Bad{"dtM", kNaN, "value"}}) {
    const Outcome o = run([&] { return moorsim_dynamics_set_option(s.h, bad.name, bad.value); });
    EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT) << bad.name;
    EXPECT_NE(o.message.find(bad.needle), std::string::npos) << o.message;
  }
  double t = 0;
  EXPECT_EQ(moorsim_dynamics_time(s.h, &t), MOORSIM_OK) << "the dynamic state is kept";
  EXPECT_NEAR(t, 2 * kDt, 1e-12);
  // A good option discards the dynamic state until the next init.
  EXPECT_EQ(moorsim_dynamics_set_option(s.h, "dtM", 0.001), MOORSIM_OK);
  const Outcome o = run([&] { return moorsim_dynamics_time(s.h, &t); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("moorsim_dynamics_init"), std::string::npos) << o.message;
  init(s.h);
  run_steps(s.h, 20);
  EXPECT_TRUE(
      bitwise_equal(fairlead_tensions(s.h), std::vector<double>(finer.begin(), finer.begin() + 3)));
}

TEST(CApi, TrialCalcOutputChangesNothing) {
  System s;
  init(s.h);
  run_steps(s.h, 20);
  const std::vector<unsigned char> before = checkpoint(s.h);
  const std::vector<double> tensions = fairlead_tensions(s.h);
  double forces_now[9], forces[9], moments[9];
  EXPECT_EQ(moorsim_dynamics_coupled_forces(s.h, forces_now), MOORSIM_OK);
  const Kinematics now = surge(0.2);
  for (const double offset : {-2.0, 0.0, 3.0}) {
    Kinematics trial = now;
    for (int p = 0; p < 3; ++p)
      trial.positions[3 * p] += offset;
    ASSERT_EQ(
        moorsim_module_calc_output(s.h, 0.2, trial.positions, trial.velocities, forces, moments),
        MOORSIM_OK)
        << moorsim_last_error();
    EXPECT_EQ(moments[4], 0.0);
    if (offset == 0.0) {
      EXPECT_EQ(std::memcmp(forces, forces_now, sizeof forces), 0);
    } else {
      EXPECT_NE(forces[0], forces_now[0]);
    }
  }
  EXPECT_EQ(checkpoint(s.h), before);
  EXPECT_TRUE(bitwise_equal(fairlead_tensions(s.h), tensions)) << "the getters are unchanged";
}

// A coupling step costs the scheme's stages alone, through both stepping calls: RK2, 5 mooring
// steps of 2 evaluations per 0.01 s (the outputs are the last stage's end evaluation, which is the
// next step's first stage). moorsim_module_calc_output at the handle's inputs evaluates nothing and
// gives its outputs; at other inputs it evaluates once and the handle does not notice.
TEST(CApi, ACouplingStepCostsOnlyTheSchemesStages) {
  constexpr long long kPerStep = 5 * 2;
  System s, reference;
  init(s.h);
  init(reference.h);
  run_steps(s.h, 2);
  const auto evaluations = [&] {
    long long count = -1;
    EXPECT_EQ(moorsim_dynamics_force_evaluations(s.h, &count), MOORSIM_OK) << moorsim_last_error();
    return count;
  };
  long long before = evaluations();
  run_steps(s.h, 10, 5.0, 3);
  EXPECT_EQ(evaluations() - before, 10 * kPerStep) << "moorsim_dynamics_step";
  before = evaluations();
  double forces[9], own[9], trial_forces[9];
  for (int k = 12; k < 22; ++k) {
    const Kinematics k0 = surge(k * kDt), k1 = surge((k + 1) * kDt);
    double times[2] = {k * kDt, (k + 1) * kDt}, positions[18], velocities[18];
    std::memcpy(positions, k0.positions, sizeof k0.positions);
    std::memcpy(positions + 9, k1.positions, sizeof k1.positions);
    std::memcpy(velocities, k0.velocities, sizeof k0.velocities);
    std::memcpy(velocities + 9, k1.velocities, sizeof k1.velocities);
    ASSERT_EQ(moorsim_module_update_states(s.h, k * kDt, 2, times, positions, velocities),
              MOORSIM_OK)
        << moorsim_last_error();
    ASSERT_EQ(
        moorsim_module_calc_output(s.h, (k + 1) * kDt, k1.positions, k1.velocities, own, nullptr),
        MOORSIM_OK)
        << moorsim_last_error();
    ASSERT_EQ(moorsim_dynamics_coupled_forces(s.h, forces), MOORSIM_OK);
    EXPECT_EQ(std::memcmp(own, forces, sizeof forces), 0);
  }
  EXPECT_EQ(evaluations() - before, 10 * kPerStep) << "update_states with calc_output";
  // The same states reached by moorsim_dynamics_step alone.
  run_steps(reference.h, 22);
  EXPECT_TRUE(bitwise_equal(fairlead_tensions(s.h), fairlead_tensions(reference.h)));
  // A trial: one evaluation (after the first, which makes the scratch states: two more), the
  // outputs of a fresh handle at those inputs, the handle unchanged.
  Kinematics trial = surge(22 * kDt);
  trial.positions[0] += 2.0;
  ASSERT_EQ(moorsim_module_calc_output(s.h, 22 * kDt, trial.positions, trial.velocities,
                                       trial_forces, nullptr),
            MOORSIM_OK);
  before = evaluations();
  trial.positions[0] -= 1.0;
  ASSERT_EQ(moorsim_module_calc_output(s.h, 22 * kDt, trial.positions, trial.velocities,
                                       trial_forces, nullptr),
            MOORSIM_OK);
  EXPECT_EQ(evaluations() - before, 1);
  EXPECT_NE(trial_forces[0], forces[0]);
  const std::vector<unsigned char> saved = checkpoint(s.h);
  System fresh;
  ASSERT_EQ(moorsim_checkpoint_restore(fresh.h, saved.data(), saved.size()), MOORSIM_OK)
      << moorsim_last_error();
  double fresh_forces[9];
  ASSERT_EQ(moorsim_module_calc_output(fresh.h, 22 * kDt, trial.positions, trial.velocities,
                                       fresh_forces, nullptr),
            MOORSIM_OK);
  EXPECT_EQ(std::memcmp(trial_forces, fresh_forces, sizeof forces), 0);
  run_steps(s.h, 1, 5.0, 23);
  run_steps(reference.h, 1, 5.0, 23);
  EXPECT_TRUE(bitwise_equal(fairlead_tensions(s.h), fairlead_tensions(reference.h)));
}

// GenAlpha at dtM = dtC = 0.02 s through moorsim_dynamics_step keeps the line-1 fairlead tension
// extremes of RK2 at 0.002 s over 80-100 s of the OC3 surge (issue 16; -0.063% and -0.002% on
// 2026-12-21) within the issue's 0.1%.
TEST(CApi, GenAlphaKeepsTheTensionExtremesOfRk2) {
  constexpr double kExtremesRtol = 1e-3;  // the issue's 0.1%
  std::ifstream in(oc3_deck_path());
  std::stringstream text;
  text << in.rdbuf();
  const auto extremes = [&](bool genalpha) {
    std::string deck = text.str();
    const double dt = genalpha ? 0.02 : 0.01;
    if (genalpha)
      deck.insert(deck.rfind('\n', deck.find("need this line")) + 1, "GenAlpha      tScheme\n");
    System s(deck.c_str());
    if (genalpha) {
      EXPECT_EQ(moorsim_dynamics_set_option(s.h, "dtM", dt), MOORSIM_OK);
    }
    Kinematics k = surge(0.0);
    EXPECT_EQ(moorsim_dynamics_init(s.h, 0.0, dt, k.positions, k.velocities), MOORSIM_OK)
        << moorsim_last_error();
    std::pair<double, double> range{1e300, -1e300};
    const int steps = static_cast<int>(std::lround(100.0 / dt));
    for (int n = 0; n < steps; ++n) {
      k = surge(dt * (n + 1));
      EXPECT_EQ(moorsim_dynamics_step(s.h, dt * n, dt, k.positions, k.velocities, nullptr),
                MOORSIM_OK)
          << moorsim_last_error();
      if (dt * (n + 1) < 80.0 - 1e-9) continue;
      double tension = 0.0;
      moorsim_dynamics_fairlead_tension(s.h, 0, &tension);
      range = {std::min(range.first, tension), std::max(range.second, tension)};
    }
    return range;
  };
  const auto [rk2_min, rk2_max] = extremes(false);
  const auto [ga_min, ga_max] = extremes(true);
  EXPECT_NEAR(ga_min, rk2_min, kExtremesRtol * rk2_min);
  EXPECT_NEAR(ga_max, rk2_max, kExtremesRtol * rk2_max);
  EXPECT_GT(rk2_max - rk2_min, 5e5) << "the surge must load the line";
}

TEST(CApi, UpdateStatesEqualsStepAndRedoesFromACheckpoint) {
  System a, b;
  init(a.h);
  init(b.h);
  run_steps(a.h, 10);
  run_steps(b.h, 10);
  // b: module_update_states with the inputs at t_n and t_{n+1}; a: dynamics_step.
  const Kinematics k0 = surge(0.10), k1 = surge(0.11);
  double times[2] = {0.10, 0.11}, positions[18], velocities[18];
  std::memcpy(positions, k0.positions, sizeof k0.positions);
  std::memcpy(positions + 9, k1.positions, sizeof k1.positions);
  std::memcpy(velocities, k0.velocities, sizeof k0.velocities);
  std::memcpy(velocities + 9, k1.velocities, sizeof k1.velocities);
  // Predict with wrong inputs, then go back to the checkpoint and correct.
  const std::vector<unsigned char> saved = checkpoint(b.h);
  double wrong[18];
  for (int i = 0; i < 18; ++i)
    wrong[i] = positions[i] + 1.0;
  ASSERT_EQ(moorsim_module_update_states(b.h, 0.10, 2, times, wrong, velocities), MOORSIM_OK)
      << moorsim_last_error();
  ASSERT_EQ(moorsim_checkpoint_restore(b.h, saved.data(), saved.size()), MOORSIM_OK)
      << moorsim_last_error();
  ASSERT_EQ(moorsim_module_update_states(b.h, 0.10, 2, times, positions, velocities), MOORSIM_OK)
      << moorsim_last_error();
  run_steps(a.h, 1, 5.0, 11);
  EXPECT_TRUE(bitwise_equal(fairlead_tensions(a.h), fairlead_tensions(b.h)));
  EXPECT_EQ(checkpoint(a.h), checkpoint(b.h));
  const Outcome o =
      run([&] { return moorsim_module_update_states(b.h, 0.11, 0, times, positions, velocities); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  double equal_times[2] = {0.11, 0.11};
  EXPECT_EQ(moorsim_module_update_states(b.h, 0.11, 2, equal_times, positions, velocities),
            MOORSIM_ERROR_INPUT);
}

TEST(CApi, CheckpointRestoreContinueIsBitwise) {
  System straight, first, second;
  init(straight.h);
  run_steps(straight.h, 40);
  init(first.h);
  run_steps(first.h, 20);
  const std::vector<unsigned char> bytes = checkpoint(first.h);
  // A handle of the same deck that was never initialised continues the run.
  ASSERT_EQ(moorsim_checkpoint_restore(second.h, bytes.data(), bytes.size()), MOORSIM_OK)
      << moorsim_last_error();
  double t = 0;
  EXPECT_EQ(moorsim_dynamics_time(second.h, &t), MOORSIM_OK);
  EXPECT_NEAR(t, 0.2, 1e-12);
  run_steps(second.h, 20, 5.0, 21);
  EXPECT_TRUE(bitwise_equal(fairlead_tensions(second.h), fairlead_tensions(straight.h)));
  EXPECT_EQ(checkpoint(second.h), checkpoint(straight.h));
  // Through a file.
  const std::string path =
      (std::filesystem::temp_directory_path() / "moorsim_c_test.ckpt").string();
  ASSERT_EQ(moorsim_checkpoint_save_file(first.h, path.c_str()), MOORSIM_OK)
      << moorsim_last_error();
  System third;
  ASSERT_EQ(moorsim_checkpoint_restore_file(third.h, path.c_str()), MOORSIM_OK)
      << moorsim_last_error();
  EXPECT_EQ(checkpoint(third.h), bytes);
  std::filesystem::remove(path);
}

TEST(CApi, CheckpointErrors) {
  System s;
  size_t size = 0;
  EXPECT_EQ(moorsim_checkpoint_save(s.h, nullptr, 0, &size), MOORSIM_ERROR_INPUT)
      << "nothing to save before init";
  init(s.h);
  run_steps(s.h, 3);
  std::vector<unsigned char> bytes = checkpoint(s.h);
  unsigned char small[16];
  Outcome o = run([&] { return moorsim_checkpoint_save(s.h, small, sizeof small, &size); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_EQ(size, bytes.size()) << "the size needed is reported";
  // Another deck (other segment counts) is another model, and so is the same deck with automatic
  // steps (which the model identity once missed, moorsim issue 16): the refusal names the field.
  std::string other = kDeck;
  other.replace(other.find("902.2     10"), 12, "902.2     12");
  System different(other.c_str());
  System automatic;
  ASSERT_EQ(moorsim_dynamics_set_option(automatic.h, "dtM", 0.0), MOORSIM_OK);
  struct Foreign {
    moorsim_system* h;
    const char* message;
  };
  const Foreign foreign[] = {
      {different.h, "another model: lines[0].segments is 10 in the checkpoint, 12 in this model"},
      {automatic.h,
       "another model: options.auto_time_step is off in the checkpoint, on in this model"}};
  for (const Foreign& f : foreign) {
    o = run([&] { return moorsim_checkpoint_restore(f.h, bytes.data(), bytes.size()); });
    EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
    EXPECT_NE(o.message.find(f.message), std::string::npos) << o.message;
  }
  std::vector<unsigned char> corrupt = bytes;
  corrupt[corrupt.size() / 2] ^= 0x10;
  o = run([&] { return moorsim_checkpoint_restore(s.h, corrupt.data(), corrupt.size()); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("checksum"), std::string::npos) << o.message;
  o = run([&] { return moorsim_checkpoint_restore(s.h, bytes.data(), 7); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_EQ(checkpoint(s.h), bytes) << "a failed restore leaves the state";
  o = run([&] { return moorsim_checkpoint_restore_file(s.h, "/no/such/file.ckpt"); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("/no/such/file.ckpt"), std::string::npos) << o.message;
  o = run([&] { return moorsim_checkpoint_save_file(s.h, "/no/such/dir/file.ckpt"); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
}

TEST(CApi, TwoHandlesInterleavedMatchEachAlone) {
  std::vector<double> alone_a, alone_b;
  {
    System a;
    init(a.h, 5.0);
    run_steps(a.h, 30, 5.0);
    alone_a = fairlead_tensions(a.h);
  }
  std::string other = kDeck;
  other.replace(other.find("902.2     10"), 12, "902.2     8 ");
  {
    System b(other.c_str());
    init(b.h, 2.0);
    run_steps(b.h, 30, 2.0);
    alone_b = fairlead_tensions(b.h);
  }
  System a, b(other.c_str());
  init(a.h, 5.0);
  init(b.h, 2.0);
  for (int k = 1; k <= 30; ++k) {
    run_steps(a.h, 1, 5.0, k);
    run_steps(b.h, 1, 2.0, k);
  }
  EXPECT_TRUE(bitwise_equal(fairlead_tensions(a.h), alone_a));
  EXPECT_TRUE(bitwise_equal(fairlead_tensions(b.h), alone_b));
}

TEST(CApi, NodeLoads) {
  System s;
  init(s.h);
  double before[9], after[9];
  EXPECT_EQ(moorsim_dynamics_coupled_forces(s.h, before), MOORSIM_OK);
  std::vector<double> loads(3 * 11, 0.0);
  loads[3 * 10 + 2] = -1000.0;  // 1 kN down on line 1's fairlead node
  ASSERT_EQ(moorsim_dynamics_set_node_loads(s.h, 0, loads.data()), MOORSIM_OK)
      << moorsim_last_error();
  EXPECT_EQ(moorsim_dynamics_coupled_forces(s.h, after), MOORSIM_OK);
  EXPECT_NEAR(after[2] - before[2], -1000.0, 1e-6);
  run_steps(s.h, 2);
  ASSERT_EQ(moorsim_dynamics_set_node_loads(s.h, 0, nullptr), MOORSIM_OK);
  loads[5] = kNaN;
  const Outcome o = run([&] { return moorsim_dynamics_set_node_loads(s.h, 1, loads.data()); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("not finite"), std::string::npos) << o.message;
}

TEST(CApi, Linearization) {
  System s;
  init(s.h);
  double matrix[1];
  EXPECT_EQ(moorsim_module_jacobian(s.h, MOORSIM_DXDX, matrix, 1), MOORSIM_ERROR_INPUT)
      << "no linearization yet";
  int nx = 0, nu = 0, ny = 0;
  ASSERT_EQ(moorsim_module_linearize(s.h, &nx, &nu, &ny), MOORSIM_OK) << moorsim_last_error();
  EXPECT_EQ(nx, 162);
  EXPECT_EQ(nu, 18);
  EXPECT_EQ(ny, 18 + 6 * 3 * 11 + 6);
  std::vector<double> a(static_cast<std::size_t>(nx * nx)), b(static_cast<std::size_t>(nx * nu)),
      c(static_cast<std::size_t>(ny * nx)), d(static_cast<std::size_t>(ny * nu)),
      y(static_cast<std::size_t>(ny));
  EXPECT_EQ(moorsim_module_jacobian(s.h, MOORSIM_DXDX, a.data(), a.size()), MOORSIM_OK);
  EXPECT_EQ(moorsim_module_jacobian(s.h, MOORSIM_DXDU, b.data(), b.size()), MOORSIM_OK);
  EXPECT_EQ(moorsim_module_jacobian(s.h, MOORSIM_DYDX, c.data(), c.size()), MOORSIM_OK);
  EXPECT_EQ(moorsim_module_jacobian(s.h, MOORSIM_DYDU, d.data(), d.size()), MOORSIM_OK);
  EXPECT_EQ(moorsim_module_operating_point(s.h, MOORSIM_OP_Y, y.data(), y.size()), MOORSIM_OK);
  // Row 0 of dX/dx (line 1 node 1 position x): d(x rate)/d(x velocity) = 1 at column nx/6 * ...
  const int velocity_column = 27;  // line 1 has 9 interior nodes: velocities start at 27
  EXPECT_NEAR(a[static_cast<std::size_t>(velocity_column)], 1.0, 1e-9);
  double tension = 0;
  EXPECT_EQ(moorsim_dynamics_fairlead_tension(s.h, 0, &tension), MOORSIM_OK);
  EXPECT_NEAR(y[static_cast<std::size_t>(ny - 6)], tension, 1e-9 * tension)
      << "channel FAIRTEN1 at the end of y";
  Outcome o = run([&] { return moorsim_module_jacobian(s.h, MOORSIM_DYDU, d.data(), 3); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_EQ(moorsim_module_jacobian(s.h, 9, d.data(), d.size()), MOORSIM_ERROR_INDEX);
  EXPECT_EQ(moorsim_module_operating_point(s.h, -1, y.data(), y.size()), MOORSIM_ERROR_INDEX);
  EXPECT_EQ(moorsim_module_operating_point(s.h, MOORSIM_OP_X, y.data(), 2), MOORSIM_ERROR_INPUT);
}

// Every function that takes a handle, called with NULL.
TEST(CApi, EveryFunctionRefusesANullHandle) {
  double d[64] = {0};
  unsigned char bytes[8] = {0};
  char text[8];
  int i = 0, j = 0, k = 0;
  size_t size = 0;
  const std::vector<std::pair<const char*, std::function<int()>>> calls = {
      {"moorsim_system_destroy", [&] { return moorsim_system_destroy(nullptr); }},
      {"moorsim_system_line_count", [&] { return moorsim_system_line_count(nullptr, &i); }},
      {"moorsim_system_point_count", [&] { return moorsim_system_point_count(nullptr, &i); }},
      {"moorsim_system_coupled_point_count",
       [&] { return moorsim_system_coupled_point_count(nullptr, &i); }},
      {"moorsim_system_coupled_point",
       [&] { return moorsim_system_coupled_point(nullptr, 0, &i); }},
      {"moorsim_system_line_id", [&] { return moorsim_system_line_id(nullptr, 0, &i); }},
      {"moorsim_system_line_segment_count",
       [&] { return moorsim_system_line_segment_count(nullptr, 0, &i); }},
      {"moorsim_system_point_id", [&] { return moorsim_system_point_id(nullptr, 0, &i); }},
      {"moorsim_system_point_kind", [&] { return moorsim_system_point_kind(nullptr, 0, &i); }},
      {"moorsim_system_point_position",
       [&] { return moorsim_system_point_position(nullptr, 0, d); }},
      {"moorsim_system_depth", [&] { return moorsim_system_depth(nullptr, d); }},
      {"moorsim_statics_solve", [&] { return moorsim_statics_solve(nullptr, d); }},
      {"moorsim_platform_solve",
       [&] {
         const moorsim_body b = {};
         return moorsim_platform_solve(nullptr, &b, d, d);
       }},
      {"moorsim_platform_stiffness", [&] { return moorsim_platform_stiffness(nullptr, d); }},
      {"moorsim_statics_fairlead_tension",
       [&] { return moorsim_statics_fairlead_tension(nullptr, 0, d); }},
      {"moorsim_statics_anchor_tension",
       [&] { return moorsim_statics_anchor_tension(nullptr, 0, d); }},
      {"moorsim_statics_point_position",
       [&] { return moorsim_statics_point_position(nullptr, 0, d); }},
      {"moorsim_statics_vessel_load", [&] { return moorsim_statics_vessel_load(nullptr, d); }},
      {"moorsim_statics_stiffness", [&] { return moorsim_statics_stiffness(nullptr, d); }},
      {"moorsim_dynamics_init",
       [&] { return moorsim_dynamics_init(nullptr, 0.0, kDt, nullptr, nullptr); }},
      {"moorsim_dynamics_set_option",
       [&] { return moorsim_dynamics_set_option(nullptr, "dtM", 1e-3); }},
      {"moorsim_dynamics_relaxation",
       [&] { return moorsim_dynamics_relaxation(nullptr, &i, &j, d); }},
      {"moorsim_dynamics_step", [&] { return moorsim_dynamics_step(nullptr, 0.0, kDt, d, d, d); }},
      {"moorsim_dynamics_time", [&] { return moorsim_dynamics_time(nullptr, d); }},
      {"moorsim_dynamics_state_size", [&] { return moorsim_dynamics_state_size(nullptr, &i); }},
      {"moorsim_dynamics_coupled_forces",
       [&] { return moorsim_dynamics_coupled_forces(nullptr, d); }},
      {"moorsim_dynamics_coupled_moments",
       [&] { return moorsim_dynamics_coupled_moments(nullptr, d); }},
      {"moorsim_dynamics_node_moment",
       [&] { return moorsim_dynamics_node_moment(nullptr, 0, 0, d); }},
      {"moorsim_dynamics_set_orientations",
       [&] { return moorsim_dynamics_set_orientations(nullptr, nullptr); }},
      {"moorsim_dynamics_orientations", [&] { return moorsim_dynamics_orientations(nullptr, d); }},
      {"moorsim_dynamics_node_position",
       [&] { return moorsim_dynamics_node_position(nullptr, 0, 0, d); }},
      {"moorsim_dynamics_node_velocity",
       [&] { return moorsim_dynamics_node_velocity(nullptr, 0, 0, d); }},
      {"moorsim_dynamics_node_tension",
       [&] { return moorsim_dynamics_node_tension(nullptr, 0, 0, d); }},
      {"moorsim_dynamics_fairlead_tension",
       [&] { return moorsim_dynamics_fairlead_tension(nullptr, 0, d); }},
      {"moorsim_dynamics_anchor_tension",
       [&] { return moorsim_dynamics_anchor_tension(nullptr, 0, d); }},
      {"moorsim_dynamics_point_force", [&] { return moorsim_dynamics_point_force(nullptr, 0, d); }},
      {"moorsim_dynamics_point_position",
       [&] { return moorsim_dynamics_point_position(nullptr, 0, d); }},
      {"moorsim_dynamics_set_node_loads",
       [&] { return moorsim_dynamics_set_node_loads(nullptr, 0, d); }},
      {"moorsim_channel_count", [&] { return moorsim_channel_count(nullptr, &i); }},
      {"moorsim_channel_name", [&] { return moorsim_channel_name(nullptr, 0, text, sizeof text); }},
      {"moorsim_channel_value", [&] { return moorsim_channel_value(nullptr, 0, d); }},
      {"moorsim_module_update_states",
       [&] { return moorsim_module_update_states(nullptr, 0.0, 1, d, d, d); }},
      {"moorsim_module_calc_output",
       [&] { return moorsim_module_calc_output(nullptr, 0.0, d, d, d, d); }},
      {"moorsim_module_linearize", [&] { return moorsim_module_linearize(nullptr, &i, &j, &k); }},
      {"moorsim_module_jacobian", [&] { return moorsim_module_jacobian(nullptr, 0, d, 64); }},
      {"moorsim_module_operating_point",
       [&] { return moorsim_module_operating_point(nullptr, 0, d, 64); }},
      {"moorsim_module_end", [&] { return moorsim_module_end(nullptr); }},
      {"moorsim_checkpoint_save",
       [&] { return moorsim_checkpoint_save(nullptr, bytes, sizeof bytes, &size); }},
      {"moorsim_checkpoint_restore",
       [&] { return moorsim_checkpoint_restore(nullptr, bytes, sizeof bytes); }},
      {"moorsim_checkpoint_save_file", [&] { return moorsim_checkpoint_save_file(nullptr, "x"); }},
      {"moorsim_checkpoint_restore_file",
       [&] { return moorsim_checkpoint_restore_file(nullptr, "x"); }},
  };
  for (const auto& [name, call] : calls) {
    const Outcome o = run(call);
    EXPECT_EQ(o.status, MOORSIM_ERROR_NULL) << name;
    EXPECT_EQ(o.message, std::string(name) + ": the system handle is NULL") << name;
  }
}

// Every required pointer argument, NULL, on an initialised handle.
TEST(CApi, EveryFunctionRefusesANullArgument) {
  System s;
  init(s.h);
  int nx = 0, nu = 0, ny = 0;
  ASSERT_EQ(moorsim_module_linearize(s.h, &nx, &nu, &ny), MOORSIM_OK);
  const double offset[6] = {0, 0, 0, 0, 0, 0};
  ASSERT_EQ(moorsim_statics_solve(s.h, offset), MOORSIM_OK);
  const Kinematics k = surge(kDt);
  const double times[1] = {0.0};
  moorsim_system* out = nullptr;
  const std::vector<std::pair<const char*, std::function<int()>>> calls = {
      {"create_from_file path",
       [&] { return moorsim_system_create_from_file(nullptr, kNaN, &out); }},
      {"create_from_file out", [&] { return moorsim_system_create_from_file("x", kNaN, nullptr); }},
      {"create_from_string text",
       [&] { return moorsim_system_create_from_string(nullptr, "x", kNaN, &out); }},
      {"create_from_string out",
       [&] { return moorsim_system_create_from_string(kDeck, "x", kNaN, nullptr); }},
      {"line_count", [&] { return moorsim_system_line_count(s.h, nullptr); }},
      {"point_count", [&] { return moorsim_system_point_count(s.h, nullptr); }},
      {"coupled_point_count", [&] { return moorsim_system_coupled_point_count(s.h, nullptr); }},
      {"coupled_point", [&] { return moorsim_system_coupled_point(s.h, 0, nullptr); }},
      {"line_id", [&] { return moorsim_system_line_id(s.h, 0, nullptr); }},
      {"line_segment_count", [&] { return moorsim_system_line_segment_count(s.h, 0, nullptr); }},
      {"point_id", [&] { return moorsim_system_point_id(s.h, 0, nullptr); }},
      {"point_kind", [&] { return moorsim_system_point_kind(s.h, 0, nullptr); }},
      {"point_position", [&] { return moorsim_system_point_position(s.h, 0, nullptr); }},
      {"depth", [&] { return moorsim_system_depth(s.h, nullptr); }},
      {"statics_solve", [&] { return moorsim_statics_solve(s.h, nullptr); }},
      {"statics_fairlead_tension",
       [&] { return moorsim_statics_fairlead_tension(s.h, 0, nullptr); }},
      {"statics_anchor_tension", [&] { return moorsim_statics_anchor_tension(s.h, 0, nullptr); }},
      {"statics_point_position", [&] { return moorsim_statics_point_position(s.h, 0, nullptr); }},
      {"statics_vessel_load", [&] { return moorsim_statics_vessel_load(s.h, nullptr); }},
      {"statics_stiffness", [&] { return moorsim_statics_stiffness(s.h, nullptr); }},
      {"platform_solve body",
       [&] {
         double pose[6];
         return moorsim_platform_solve(s.h, nullptr, nullptr, pose);
       }},
      {"platform_solve offset",
       [&] {
         const moorsim_body b = {};
         return moorsim_platform_solve(s.h, &b, nullptr, nullptr);
       }},
      {"platform_stiffness", [&] { return moorsim_platform_stiffness(s.h, nullptr); }},
      {"relaxation",
       [&] {
         int a = 0;
         double t = 0;
         return moorsim_dynamics_relaxation(s.h, nullptr, &a, &t);
       }},
      {"step positions",
       [&] { return moorsim_dynamics_step(s.h, 0.0, kDt, nullptr, k.velocities, nullptr); }},
      {"step velocities",
       [&] { return moorsim_dynamics_step(s.h, 0.0, kDt, k.positions, nullptr, nullptr); }},
      {"time", [&] { return moorsim_dynamics_time(s.h, nullptr); }},
      {"state_size", [&] { return moorsim_dynamics_state_size(s.h, nullptr); }},
      {"coupled_forces", [&] { return moorsim_dynamics_coupled_forces(s.h, nullptr); }},
      {"coupled_moments", [&] { return moorsim_dynamics_coupled_moments(s.h, nullptr); }},
      {"node_moment", [&] { return moorsim_dynamics_node_moment(s.h, 0, 0, nullptr); }},
      {"orientations", [&] { return moorsim_dynamics_orientations(s.h, nullptr); }},
      {"node_position", [&] { return moorsim_dynamics_node_position(s.h, 0, 0, nullptr); }},
      {"node_velocity", [&] { return moorsim_dynamics_node_velocity(s.h, 0, 0, nullptr); }},
      {"node_tension", [&] { return moorsim_dynamics_node_tension(s.h, 0, 0, nullptr); }},
      {"fairlead_tension", [&] { return moorsim_dynamics_fairlead_tension(s.h, 0, nullptr); }},
      {"anchor_tension", [&] { return moorsim_dynamics_anchor_tension(s.h, 0, nullptr); }},
      {"point_force", [&] { return moorsim_dynamics_point_force(s.h, 0, nullptr); }},
      {"dynamics_point_position", [&] { return moorsim_dynamics_point_position(s.h, 0, nullptr); }},
      {"channel_count", [&] { return moorsim_channel_count(s.h, nullptr); }},
      {"channel_name", [&] { return moorsim_channel_name(s.h, 0, nullptr, 16); }},
      {"channel_value", [&] { return moorsim_channel_value(s.h, 0, nullptr); }},
      {"update_states times",
       [&] {
         return moorsim_module_update_states(s.h, 0.0, 1, nullptr, k.positions, k.velocities);
       }},
      {"update_states positions",
       [&] { return moorsim_module_update_states(s.h, 0.0, 1, times, nullptr, k.velocities); }},
      {"calc_output forces",
       [&] {
         return moorsim_module_calc_output(s.h, 0.0, k.positions, k.velocities, nullptr, nullptr);
       }},
      {"calc_output positions",
       [&] {
         double f[9];
         return moorsim_module_calc_output(s.h, 0.0, nullptr, k.velocities, f, nullptr);
       }},
      {"linearize", [&] { return moorsim_module_linearize(s.h, nullptr, &nu, &ny); }},
      {"jacobian", [&] { return moorsim_module_jacobian(s.h, 0, nullptr, 10); }},
      {"operating_point", [&] { return moorsim_module_operating_point(s.h, 0, nullptr, 10); }},
      {"checkpoint_save size", [&] { return moorsim_checkpoint_save(s.h, nullptr, 0, nullptr); }},
      {"checkpoint_restore buffer", [&] { return moorsim_checkpoint_restore(s.h, nullptr, 10); }},
      {"checkpoint_save_file path", [&] { return moorsim_checkpoint_save_file(s.h, nullptr); }},
      {"checkpoint_restore_file path",
       [&] { return moorsim_checkpoint_restore_file(s.h, nullptr); }},
      {"set_option name", [&] { return moorsim_dynamics_set_option(s.h, nullptr, 1.0); }},
  };
  for (const auto& [name, call] : calls) {
    const Outcome o = run(call);
    EXPECT_EQ(o.status, MOORSIM_ERROR_NULL) << name << ": " << o.message;
    EXPECT_TRUE(moorsim::testing::contains_pattern(o.message, "argument '\\w+' is NULL"))
        << o.message;
  }
  EXPECT_EQ(out, nullptr);
  double t = 0;
  EXPECT_EQ(moorsim_dynamics_time(s.h, &t), MOORSIM_OK);
  EXPECT_EQ(t, 0.0) << "nothing stepped";
}

TEST(CApi, EveryIndexIsChecked) {
  System s;
  init(s.h);
  const double offset[6] = {0, 0, 0, 0, 0, 0};
  ASSERT_EQ(moorsim_statics_solve(s.h, offset), MOORSIM_OK);
  int i = 0;
  double d[3];
  char text[16];
  const std::vector<std::pair<const char*, std::function<int()>>> calls = {
      {"coupled_point 3", [&] { return moorsim_system_coupled_point(s.h, 3, &i); }},
      {"line_id -1", [&] { return moorsim_system_line_id(s.h, -1, &i); }},
      {"line_segment_count 3", [&] { return moorsim_system_line_segment_count(s.h, 3, &i); }},
      {"point_id 6", [&] { return moorsim_system_point_id(s.h, 6, &i); }},
      {"point_kind -1", [&] { return moorsim_system_point_kind(s.h, -1, &i); }},
      {"point_position 99", [&] { return moorsim_system_point_position(s.h, 99, d); }},
      {"statics_fairlead_tension 3", [&] { return moorsim_statics_fairlead_tension(s.h, 3, d); }},
      {"statics_anchor_tension -2", [&] { return moorsim_statics_anchor_tension(s.h, -2, d); }},
      {"statics_point_position 6", [&] { return moorsim_statics_point_position(s.h, 6, d); }},
      {"node_position node 11", [&] { return moorsim_dynamics_node_position(s.h, 0, 11, d); }},
      {"node_position line 3", [&] { return moorsim_dynamics_node_position(s.h, 3, 0, d); }},
      {"node_velocity node -1", [&] { return moorsim_dynamics_node_velocity(s.h, 0, -1, d); }},
      {"node_tension node 12", [&] { return moorsim_dynamics_node_tension(s.h, 1, 12, d); }},
      {"node_moment node 11", [&] { return moorsim_dynamics_node_moment(s.h, 2, 11, d); }},
      {"node_moment line -1", [&] { return moorsim_dynamics_node_moment(s.h, -1, 0, d); }},
      {"fairlead_tension 3", [&] { return moorsim_dynamics_fairlead_tension(s.h, 3, d); }},
      {"anchor_tension -1", [&] { return moorsim_dynamics_anchor_tension(s.h, -1, d); }},
      {"point_force 6", [&] { return moorsim_dynamics_point_force(s.h, 6, d); }},
      {"dynamics_point_position 7", [&] { return moorsim_dynamics_point_position(s.h, 7, d); }},
      {"set_node_loads 3", [&] { return moorsim_dynamics_set_node_loads(s.h, 3, nullptr); }},
      {"channel_name 6", [&] { return moorsim_channel_name(s.h, 6, text, sizeof text); }},
      {"channel_value -1", [&] { return moorsim_channel_value(s.h, -1, d); }},
  };
  for (const auto& [name, call] : calls) {
    const Outcome o = run(call);
    EXPECT_EQ(o.status, MOORSIM_ERROR_INDEX) << name << ": " << o.message;
    EXPECT_TRUE(moorsim::testing::contains_pattern(o.message, "index -?\\d+ out of range"))
        << o.message;
  }
}

TEST(CApi, NonFiniteAndBadArgumentsAreInputErrors) {
  System s;
  init(s.h);
  run_steps(s.h, 2);
  const std::vector<unsigned char> before = checkpoint(s.h);
  const double t = 0.02;
  const Kinematics good = surge(t + kDt);
  Kinematics nan_position = good, inf_velocity = good;
  nan_position.positions[4] = kNaN;
  inf_velocity.velocities[8] = -kInf;
  double forces[9];
  const double times[2] = {t, t + kDt};
  double positions[18], velocities[18];
  std::memcpy(positions, good.positions, sizeof good.positions);
  std::memcpy(positions + 9, nan_position.positions, sizeof good.positions);
  std::memcpy(velocities, good.velocities, sizeof good.velocities);
  std::memcpy(velocities + 9, good.velocities, sizeof good.velocities);
  const double nan_times[2] = {t, kNaN};
  const std::vector<std::pair<const char*, std::function<int()>>> calls = {
      {"step NaN position",
       [&] {
         return moorsim_dynamics_step(s.h, t, kDt, nan_position.positions, good.velocities, forces);
       }},
      {"step inf velocity",
       [&] {
         return moorsim_dynamics_step(s.h, t, kDt, good.positions, inf_velocity.velocities, forces);
       }},
      {"step NaN t",
       [&] {
         return moorsim_dynamics_step(s.h, kNaN, kDt, good.positions, good.velocities, forces);
       }},
      {"step NaN dt",
       [&] {
         return moorsim_dynamics_step(s.h, t, kNaN, good.positions, good.velocities, forces);
       }},
      {"step negative dt",
       [&] {
         return moorsim_dynamics_step(s.h, t, -kDt, good.positions, good.velocities, forces);
       }},
      {"step zero dt",
       [&] { return moorsim_dynamics_step(s.h, t, 0.0, good.positions, good.velocities, forces); }},
      {"calc_output NaN position",
       [&] {
         return moorsim_module_calc_output(s.h, t, nan_position.positions, good.velocities, forces,
                                           nullptr);
       }},
      {"calc_output inf t",
       [&] {
         return moorsim_module_calc_output(s.h, kInf, good.positions, good.velocities, forces,
                                           nullptr);
       }},
      {"update_states NaN input",
       [&] { return moorsim_module_update_states(s.h, t, 2, times, positions, velocities); }},
      {"update_states NaN time",
       [&] { return moorsim_module_update_states(s.h, t, 2, nan_times, velocities, velocities); }},
      {"init NaN t0", [&] { return moorsim_dynamics_init(s.h, kNaN, kDt, nullptr, nullptr); }},
      {"init zero dt", [&] { return moorsim_dynamics_init(s.h, 0.0, 0.0, nullptr, nullptr); }},
      {"init NaN position",
       [&] { return moorsim_dynamics_init(s.h, 0.0, kDt, nan_position.positions, nullptr); }},
      {"init inf velocity",
       [&] { return moorsim_dynamics_init(s.h, 0.0, kDt, nullptr, inf_velocity.velocities); }},
  };
  for (const auto& [name, call] : calls) {
    const Outcome o = run(call);
    EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT) << name << ": " << o.message;
    EXPECT_TRUE(moorsim::testing::contains_pattern(o.message, "not finite|non-finite|positive"))
        << name << ": " << o.message;
  }
  EXPECT_EQ(checkpoint(s.h), before) << "failed calls leave the state as it was";
}

TEST(CApi, DivergenceIsASolverErrorAndLeavesTheState) {
  // A mooring step far beyond the stable step makes the state blow up.
  std::string deck = kDeck;
  deck.replace(deck.find("0.002         dtM"), 17, "0.05          dtM");
  deck.replace(deck.find("3.0           TmaxIC"), 20, "0.0           TmaxIC");
  System s(deck.c_str());
  ASSERT_EQ(moorsim_dynamics_init(s.h, 0.0, 0.05, nullptr, nullptr), MOORSIM_OK)
      << moorsim_last_error();
  double r[9], v[9] = {0};
  for (int p = 0; p < 3; ++p)
    moorsim_system_point_position(s.h, 3 + p, r + 3 * p);
  Outcome o{MOORSIM_OK, ""};
  double t = 0;
  for (int k = 0; k < 200 && o.status == MOORSIM_OK; ++k) {
    moorsim_dynamics_time(s.h, &t);
    o = run([&] { return moorsim_dynamics_step(s.h, t, 0.05, r, v, nullptr); });
  }
  EXPECT_EQ(o.status, MOORSIM_ERROR_SOLVER);
  EXPECT_NE(o.message.find("largest stable step"), std::string::npos) << o.message;
  double after = -1;
  EXPECT_EQ(moorsim_dynamics_time(s.h, &after), MOORSIM_OK);
  EXPECT_EQ(after, t) << "the failed step left the time where it was";
}

// ---- Vessel orientations (a clamped riser, tests/data/moordyn/clamped_riser.dat) ----------------

const std::string kRiserDeck =
    moorsim::testing::source_path("tests/data/moordyn/clamped_riser.dat");
constexpr int kRiserNodes = 31;  // 30 segments
// The vessel point 3 m off the anchor in surge (the riser leans and bends), at rest.
const double kRiserTop[3] = {3.0, 0.0, -1.0};
const double kAtRest[3] = {0.0, 0.0, 0.0};

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// The row-major rotation by `angle` (rad) about the axis (x, y, z) (Rodrigues' formula).
std::array<double, 9> rotation(double angle, double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  x /= n;
  y /= n;
  z /= n;
  const double c = std::cos(angle), s = std::sin(angle), k = 1.0 - c;
  return {c + x * x * k,     x * y * k - z * s, x * z * k + y * s, y * x * k + z * s, c + y * y * k,
          y * z * k - x * s, z * x * k - y * s, z * y * k + x * s, c + z * z * k};
}

// What a riser run reports: every node position, the coupled moment and the root moment.
struct RiserResult {
  std::vector<double> nodes, coupled_moment, root_moment;
};

RiserResult riser_result(const moorsim_system* h) {
  RiserResult r;
  r.nodes.resize(3 * kRiserNodes);
  for (int i = 0; i < kRiserNodes; ++i)
    EXPECT_EQ(moorsim_dynamics_node_position(h, 0, i, &r.nodes[3 * static_cast<std::size_t>(i)]),
              MOORSIM_OK);
  r.coupled_moment.resize(3);
  r.root_moment.resize(3);
  EXPECT_EQ(moorsim_dynamics_coupled_moments(h, r.coupled_moment.data()), MOORSIM_OK);
  EXPECT_EQ(moorsim_dynamics_node_moment(h, 0, 0, r.root_moment.data()), MOORSIM_OK);
  return r;
}

// The largest difference between a and b relative to the largest |b|.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff = std::max(diff, std::abs(a[k] - b[k]));
    scale = std::max(scale, std::abs(b[k]));
  }
  return diff / scale;
}

bool bitwise_equal(const RiserResult& a, const RiserResult& b) {
  return bitwise_equal(a.nodes, b.nodes) && bitwise_equal(a.coupled_moment, b.coupled_moment) &&
         bitwise_equal(a.root_moment, b.root_moment);
}

// `count` coupling steps from the handle's time with the riser's vessel point held.
void riser_steps(moorsim_system* h, int count) {
  for (int k = 0; k < count; ++k) {
    double t = 0;
    ASSERT_EQ(moorsim_dynamics_time(h, &t), MOORSIM_OK);
    ASSERT_EQ(moorsim_dynamics_step(h, t, kDt, kRiserTop, kAtRest, nullptr), MOORSIM_OK)
        << moorsim_last_error();
  }
}

// A riser handle from `text` (the deck by default), with `rotation` (NULL: none) set before init,
// initialised and run `steps` coupling steps with the vessel point held.
struct Riser {
  moorsim_system* h = nullptr;
  explicit Riser(const double* orientation = nullptr, int steps = 0, const std::string& text = "") {
    const int created =
        text.empty() ? moorsim_system_create_from_file(kRiserDeck.c_str(), kNaN, &h)
                     : moorsim_system_create_from_string(text.c_str(), "riser.dat", kNaN, &h);
    EXPECT_EQ(created, MOORSIM_OK) << moorsim_last_error();
    EXPECT_EQ(moorsim_dynamics_set_orientations(h, orientation), MOORSIM_OK)
        << moorsim_last_error();
    EXPECT_EQ(moorsim_dynamics_init(h, 0.0, kDt, kRiserTop, kAtRest), MOORSIM_OK)
        << moorsim_last_error();
    this->steps(steps);
  }
  void steps(int count) { riser_steps(h, count); }
  ~Riser() {
    if (h != nullptr) moorsim_system_destroy(h);
  }
  Riser(const Riser&) = delete;
  Riser& operator=(const Riser&) = delete;
};

TEST(CApiOrientations, AClampedVesselEndTurnsWithTheVessel) {
  const Riser upright(nullptr, 10);
  const auto roll = rotation(0.1, 1, 0, 0);
  const Riser rolled(roll.data(), 10);
  const RiserResult a = riser_result(upright.h), b = riser_result(rolled.h);
  // The rolled clamp bends the top: the node below it moves, and the vessel feels a moment about x
  // (the upright riser, leaning in x, has a moment about y only).
  EXPECT_GT(std::abs(b.nodes[3 * 29 + 1] - a.nodes[3 * 29 + 1]), 1e-4);
  EXPECT_LT(std::abs(a.coupled_moment[0]), 1e-6 * std::abs(a.coupled_moment[1]));
  EXPECT_GT(std::abs(b.coupled_moment[0] - a.coupled_moment[0]), 1e3);
  // A clamped end B passes minus the moment of its end node to the vessel.
  double top[3];
  ASSERT_EQ(moorsim_dynamics_node_moment(rolled.h, 0, 30, top), MOORSIM_OK);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(b.coupled_moment[static_cast<std::size_t>(k)], -top[k]);
  // The root moment is channel L1N0M (the deck's first output channel, its magnitude).
  double channel = 0;
  ASSERT_EQ(moorsim_channel_value(rolled.h, 0, &channel), MOORSIM_OK);
  EXPECT_NEAR(channel, std::hypot(b.root_moment[0], b.root_moment[1], b.root_moment[2]),
              1e-12 * channel);
  // A yaw about the vertical clamp direction changes nothing (R z = z exactly).
  const auto yaw = rotation(0.7, 0, 0, 1);
  const Riser yawed(yaw.data(), 10);
  EXPECT_TRUE(bitwise_equal(riser_result(yawed.h), a));
}

TEST(CApiOrientations, TurningTheVesselEqualsTurningTheDeckDirection) {
  // The vessel rotated by R with the deck's clamp direction d = z behaves as an unrotated vessel
  // whose deck says R d.
  const auto r = rotation(0.12, 1, -0.4, 0.2);
  const Riser turned(r.data(), 10);
  std::string deck = read_text(kRiserDeck);
  const std::string row = "1     B    clamped    0     0     1";
  ASSERT_NE(deck.find(row), std::string::npos);
  char turned_row[160];
  std::snprintf(turned_row, sizeof turned_row, "1 B clamped %.17g %.17g %.17g", r[2], r[5], r[8]);
  deck.replace(deck.find(row), row.size(), turned_row);
  const Riser redirected(nullptr, 10, deck);
  const RiserResult a = riser_result(turned.h), b = riser_result(redirected.h);
  EXPECT_LE(relative_difference(a.nodes, b.nodes), 1e-9);
  EXPECT_LE(relative_difference(a.coupled_moment, b.coupled_moment), 1e-9);
  EXPECT_LE(relative_difference(a.root_moment, b.root_moment), 1e-9);
  EXPECT_GT(std::abs(a.coupled_moment[0]), 1e3) << "the turned clamp must bend the riser";
}

TEST(CApiOrientations, HeldUntilChangedAndClearedByNull) {
  Riser riser;
  double got[9];
  ASSERT_EQ(moorsim_dynamics_orientations(riser.h, got), MOORSIM_OK);
  for (int k = 0; k < 9; ++k)
    EXPECT_EQ(got[k], k % 4 == 0 ? 1.0 : 0.0) << "none set: the identity";
  const RiserResult upright = riser_result(riser.h);
  // Set at the handle's time: its outputs follow at once, its states (node positions) stay.
  const auto r = rotation(0.1, 0, 1, 1);
  ASSERT_EQ(moorsim_dynamics_set_orientations(riser.h, r.data()), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_orientations(riser.h, got), MOORSIM_OK);
  for (int k = 0; k < 9; ++k)
    EXPECT_EQ(got[k], r[static_cast<std::size_t>(k)]);
  const RiserResult turned = riser_result(riser.h);
  EXPECT_TRUE(bitwise_equal(turned.nodes, upright.nodes));
  EXPECT_GT(relative_difference(turned.coupled_moment, upright.coupled_moment), 1e-3);
  // calc_output with the handle's kinematics gives the same moments; it changes nothing.
  double forces[3], moments[3];
  ASSERT_EQ(moorsim_module_calc_output(riser.h, 0.0, kRiserTop, kAtRest, forces, moments),
            MOORSIM_OK);
  EXPECT_TRUE(bitwise_equal(std::vector<double>(moments, moments + 3), turned.coupled_moment));
  // Held over steps; NULL clears it (back to the unturned outputs at that time), setting it again
  // restores the outputs bit for bit (the set calls do not touch the states).
  riser.steps(5);
  const RiserResult after = riser_result(riser.h);
  ASSERT_EQ(moorsim_dynamics_set_orientations(riser.h, nullptr), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_orientations(riser.h, got), MOORSIM_OK);
  EXPECT_EQ(got[0], 1.0);
  EXPECT_EQ(got[1], 0.0);
  EXPECT_FALSE(bitwise_equal(riser_result(riser.h).coupled_moment, after.coupled_moment));
  ASSERT_EQ(moorsim_dynamics_set_orientations(riser.h, r.data()), MOORSIM_OK);
  EXPECT_TRUE(bitwise_equal(riser_result(riser.h), after));
  // End clears it.
  ASSERT_EQ(moorsim_module_end(riser.h), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_orientations(riser.h, got), MOORSIM_OK);
  EXPECT_EQ(got[0], 1.0);
}

TEST(CApiOrientations, CheckpointsCarryTheOrientation) {
  const auto r = rotation(0.1, 1, 0, 0);
  Riser straight(r.data(), 6), first(r.data(), 3);
  const std::vector<unsigned char> bytes = checkpoint(first.h);
  // A handle never initialised (and never turned) continues the run, turned.
  moorsim_system* second = nullptr;
  ASSERT_EQ(moorsim_system_create_from_file(kRiserDeck.c_str(), kNaN, &second), MOORSIM_OK);
  ASSERT_EQ(moorsim_checkpoint_restore(second, bytes.data(), bytes.size()), MOORSIM_OK)
      << moorsim_last_error();
  double got[9];
  ASSERT_EQ(moorsim_dynamics_orientations(second, got), MOORSIM_OK);
  EXPECT_TRUE(
      bitwise_equal(std::vector<double>(got, got + 9), std::vector<double>(r.begin(), r.end())));
  riser_steps(second, 3);
  EXPECT_TRUE(bitwise_equal(riser_result(second), riser_result(straight.h)));
  // A checkpoint without orientations clears them on restore.
  const Riser upright;
  const std::vector<unsigned char> plain = checkpoint(upright.h);
  ASSERT_EQ(moorsim_checkpoint_restore(second, plain.data(), plain.size()), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_orientations(second, got), MOORSIM_OK);
  EXPECT_EQ(got[1], 0.0);
  moorsim_system_destroy(second);
}

TEST(CApiOrientations, BadRotationsAreInputErrorsThatChangeNothing) {
  const auto r = rotation(0.3, 1, 2, 3);
  Riser riser(r.data(), 2);
  const std::vector<unsigned char> before = checkpoint(riser.h);
  const RiserResult outputs = riser_result(riser.h);
  auto nan = r, scaled = r, mirrored = r, sheared = r;
  nan[4] = kNaN;
  for (double& v : scaled)
    v *= 1.01;
  for (double& v : mirrored)
    v = -v;
  sheared[1] += 1e-3;
  const std::string head =
      "moorsim_dynamics_set_orientations: argument 'rotations': coupled point 0 (deck point 2): "
      "not a rotation matrix: ";
  const std::vector<std::pair<std::array<double, 9>, std::string>> cases = {
      {nan, "it is not finite"},
      {scaled, R"(R\^T R differs from the identity by 0\.0201 \(tolerance 1e-06\))"},
      {mirrored, R"(its determinant is -1, not \+1 \(a reflection\))"},
      {sheared, R"(R\^T R differs from the identity by 0\.00\d+ \(tolerance 1e-06\))"},
  };
  for (const auto& [rotations, why] : cases) {
    // Not the binding itself in the lambda: C++20 allows capturing it, Clang 14 does not yet.
    const double* bad = rotations.data();
    const Outcome o = run([&] { return moorsim_dynamics_set_orientations(riser.h, bad); });
    EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT) << why;
    EXPECT_EQ(o.message.rfind(head, 0), 0u) << o.message;
    EXPECT_TRUE(moorsim::testing::matches_pattern(o.message.substr(head.size()), why)) << o.message;
  }
  EXPECT_EQ(checkpoint(riser.h), before) << "failed calls leave the state as it was";
  EXPECT_TRUE(bitwise_equal(riser_result(riser.h), outputs));
  double got[9];
  ASSERT_EQ(moorsim_dynamics_orientations(riser.h, got), MOORSIM_OK);
  EXPECT_TRUE(
      bitwise_equal(std::vector<double>(got, got + 9), std::vector<double>(r.begin(), r.end())));
  // Within the tolerance (a rotation rounded to single precision) is accepted.
  std::array<double, 9> rounded;
  for (std::size_t k = 0; k < 9; ++k)
    rounded[k] = static_cast<float>(r[k]);
  EXPECT_EQ(moorsim_dynamics_set_orientations(riser.h, rounded.data()), MOORSIM_OK)
      << moorsim_last_error();
  // Checked before init too, and the coupled point named is the one at fault (OC3: three).
  System oc3;
  std::array<double, 27> three;
  for (std::size_t k = 0; k < 27; ++k)
    three[k] = r[k % 9];
  three[18] = 2.0;
  const Outcome o = run([&] { return moorsim_dynamics_set_orientations(oc3.h, three.data()); });
  EXPECT_EQ(o.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(o.message.find("coupled point 2 (deck point 6): not a rotation matrix"),
            std::string::npos)
      << o.message;
  EXPECT_EQ(moorsim_dynamics_orientations(oc3.h, three.data()), MOORSIM_OK);
  EXPECT_EQ(three[18], 1.0) << "nothing was set";
}

// The getters the MoorDyn drop-in needs (bindings/moordyn): line ends and length, options, channel
// units, point velocities and node forces, with their NULL and index checks.
TEST(CApi, DropInGetters) {
  System s;
  int a = -1, b = -1;
  ASSERT_EQ(moorsim_system_line_points(s.h, 1, &a, &b), MOORSIM_OK);
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 4);
  EXPECT_EQ(moorsim_system_line_points(s.h, 3, &a, &b), MOORSIM_ERROR_INDEX);
  EXPECT_EQ(moorsim_system_line_points(s.h, 0, nullptr, &b), MOORSIM_ERROR_NULL);
  double length = 0.0, value = 0.0;
  ASSERT_EQ(moorsim_system_line_length(s.h, 2, &length), MOORSIM_OK);
  EXPECT_EQ(length, 902.2);
  EXPECT_EQ(moorsim_system_line_length(s.h, -1, &length), MOORSIM_ERROR_INDEX);
  ASSERT_EQ(moorsim_dynamics_get_option(s.h, "DTM", &value), MOORSIM_OK);
  EXPECT_EQ(value, 0.002);
  ASSERT_EQ(moorsim_dynamics_get_option(s.h, "TmaxIC", &value), MOORSIM_OK);
  EXPECT_EQ(value, 3.0);
  ASSERT_EQ(moorsim_dynamics_set_option(s.h, "threshIC", 0.05), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_get_option(s.h, "threshIC", &value), MOORSIM_OK);
  EXPECT_EQ(value, 0.05);
  ASSERT_EQ(moorsim_dynamics_get_option(s.h, "dtOut", &value), MOORSIM_OK);
  EXPECT_EQ(value, 0.0);
  const Outcome unknown = run([&] { return moorsim_dynamics_get_option(s.h, "dtX", &value); });
  EXPECT_EQ(unknown.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(unknown.message.find("unknown dynamics option 'dtX'"), std::string::npos);
  char unit[8];
  ASSERT_EQ(moorsim_channel_unit(s.h, 0, unit, sizeof unit), MOORSIM_OK);
  EXPECT_STREQ(unit, "(N)");
  EXPECT_EQ(moorsim_channel_unit(s.h, 0, unit, 3), MOORSIM_ERROR_INPUT);
  EXPECT_EQ(moorsim_channel_unit(s.h, 6, unit, sizeof unit), MOORSIM_ERROR_INDEX);
  double v[3];
  EXPECT_EQ(moorsim_dynamics_node_force(s.h, 0, 0, v), MOORSIM_ERROR_INPUT);  // before init
  init(s.h);
  run_steps(s.h, 5);
  // The fairlead's net force has the fairlead tension's magnitude.
  double fair = 0.0;
  ASSERT_EQ(moorsim_dynamics_node_force(s.h, 0, 10, v), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_fairlead_tension(s.h, 0, &fair), MOORSIM_OK);
  EXPECT_DOUBLE_EQ(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), fair);
  EXPECT_EQ(moorsim_dynamics_node_force(s.h, 0, 11, v), MOORSIM_ERROR_INDEX);
  EXPECT_EQ(moorsim_dynamics_node_force(s.h, 0, 10, nullptr), MOORSIM_ERROR_NULL);
  // A vessel point moves with the surge velocity given to the last step.
  const Kinematics k5 = surge(5 * kDt);
  ASSERT_EQ(moorsim_dynamics_point_velocity(s.h, 3, v), MOORSIM_OK);
  EXPECT_EQ(v[0], k5.velocities[0]);
  EXPECT_EQ(moorsim_dynamics_point_velocity(s.h, 6, v), MOORSIM_ERROR_INDEX);
  EXPECT_EQ(moorsim_dynamics_point_velocity(nullptr, 0, v), MOORSIM_ERROR_NULL);
}

}  // namespace

namespace {

// A coupled body (no mass or volume of its own) at yaw 15 degrees on three 10-segment lines
// (points 1, 3, 5 on it): tests/data/moordyn/coupled_body.dat, the Python tests' deck too.
const std::string kCoupledBodyDeck =
    read_text(moorsim::testing::source_path("tests/data/moordyn/coupled_body.dat"));

}  // namespace

TEST(CApi, CoupledBodyMotionAndLoads) {
  System s(kCoupledBodyDeck.c_str());
  int count = -1, is_rod = -1, id = -1, pinned = -1;
  ASSERT_EQ(moorsim_system_coupled_body_count(s.h, &count), MOORSIM_OK) << moorsim_last_error();
  EXPECT_EQ(count, 1);
  ASSERT_EQ(moorsim_system_coupled_body(s.h, 0, &is_rod, &id, &pinned), MOORSIM_OK);
  EXPECT_EQ(is_rod, 0);
  EXPECT_EQ(id, 1);
  EXPECT_EQ(pinned, 0);
  EXPECT_EQ(moorsim_system_coupled_body(s.h, 1, &is_rod, &id, &pinned), MOORSIM_ERROR_INDEX);
  ASSERT_EQ(moorsim_dynamics_init(s.h, 0.0, kDt, nullptr, nullptr), MOORSIM_OK)
      << moorsim_last_error();
  // A surge of 0.5 m/s at the deck's attitude (yaw 15 degrees, row by row).
  const double c = std::cos(15.0 * M_PI / 180.0), sn = std::sin(15.0 * M_PI / 180.0);
  const double rotation[9] = {c, -sn, 0.0, sn, c, 0.0, 0.0, 0.0, 1.0};
  const double velocity[3] = {0.5, 0.0, 0.0};
  double position[3] = {0.0, 0.0, -6.0};
  for (int n = 1; n <= 20; ++n) {
    position[0] = 0.5 * n * kDt;
    ASSERT_EQ(
        moorsim_dynamics_set_body_motion(s.h, 0, position, rotation, velocity, nullptr, nullptr),
        MOORSIM_OK)
        << moorsim_last_error();
    ASSERT_EQ(moorsim_dynamics_step(s.h, (n - 1) * kDt, kDt, nullptr, nullptr, nullptr), MOORSIM_OK)
        << moorsim_last_error();
  }
  double loads[6];
  ASSERT_EQ(moorsim_dynamics_body_loads(s.h, loads), MOORSIM_OK) << moorsim_last_error();
  // The body's load is its fairleads' (it has no mass or volume): their forces and their moments
  // about the reference point, where the body now is.
  double force[3] = {0, 0, 0}, moment[3] = {0, 0, 0}, scale = 0.0;
  for (const int point : {0, 2, 4}) {
    double f[3], r[3];
    ASSERT_EQ(moorsim_dynamics_point_force(s.h, point, f), MOORSIM_OK);
    ASSERT_EQ(moorsim_dynamics_point_position(s.h, point, r), MOORSIM_OK);
    const double rho[3] = {r[0] - position[0], r[1] - position[1], r[2] - position[2]};
    for (int k = 0; k < 3; ++k)
      force[k] += f[k];
    moment[0] += rho[1] * f[2] - rho[2] * f[1];
    moment[1] += rho[2] * f[0] - rho[0] * f[2];
    moment[2] += rho[0] * f[1] - rho[1] * f[0];
    scale = std::max(scale, std::hypot(f[0], f[1], f[2]));
  }
  // Round-off of sums of a few terms of 1e4-1e5 N at lever arms of 10 m.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(loads[k], force[k], 1e-9 * scale) << k;
    EXPECT_NEAR(loads[3 + k], moment[k], 1e-8 * scale) << k;
  }
  EXPECT_GT(std::abs(loads[2]), 1e4);  // the lines' weight
  // The body is where it was told to be: its first fairlead at r + R p.
  double r0[3];
  ASSERT_EQ(moorsim_dynamics_point_position(s.h, 0, r0), MOORSIM_OK);
  EXPECT_NEAR(r0[0], position[0] + 8.0 * c, 1e-12);
  EXPECT_NEAR(r0[1], 8.0 * sn, 1e-12);
  // Bad arguments: not a rotation, not finite, no such object; nothing changes.
  const double reflection[9] = {1, 0, 0, 0, 1, 0, 0, 0, -1};
  const Outcome bad = run([&] {
    return moorsim_dynamics_set_body_motion(s.h, 0, position, reflection, nullptr, nullptr,
                                            nullptr);
  });
  EXPECT_EQ(bad.status, MOORSIM_ERROR_INPUT);
  EXPECT_NE(bad.message.find("body 1: not a rotation matrix"), std::string::npos) << bad.message;
  const double nan_position[3] = {kNaN, 0.0, 0.0};
  EXPECT_EQ(
      moorsim_dynamics_set_body_motion(s.h, 0, nan_position, nullptr, nullptr, nullptr, nullptr),
      MOORSIM_ERROR_INPUT);
  EXPECT_EQ(moorsim_dynamics_set_body_motion(s.h, 1, position, nullptr, nullptr, nullptr, nullptr),
            MOORSIM_ERROR_INDEX);
  EXPECT_EQ(moorsim_dynamics_body_loads(s.h, nullptr), MOORSIM_ERROR_NULL);
  // A checkpoint restores the body's motion: the next step from it equals the uninterrupted one.
  size_t size = 0;
  ASSERT_EQ(moorsim_checkpoint_save(s.h, nullptr, 0, &size), MOORSIM_OK);
  std::vector<unsigned char> bytes(size);
  ASSERT_EQ(moorsim_checkpoint_save(s.h, bytes.data(), size, &size), MOORSIM_OK);
  System other(kCoupledBodyDeck.c_str());
  ASSERT_EQ(moorsim_checkpoint_restore(other.h, bytes.data(), size), MOORSIM_OK)
      << moorsim_last_error();
  position[0] += 0.5 * kDt;
  for (moorsim_system* h : {s.h, other.h}) {
    ASSERT_EQ(
        moorsim_dynamics_set_body_motion(h, 0, position, rotation, velocity, nullptr, nullptr),
        MOORSIM_OK);
    ASSERT_EQ(moorsim_dynamics_step(h, 20 * kDt, kDt, nullptr, nullptr, nullptr), MOORSIM_OK)
        << moorsim_last_error();
  }
  double la[6], lb[6];
  ASSERT_EQ(moorsim_dynamics_body_loads(s.h, la), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_body_loads(other.h, lb), MOORSIM_OK);
  EXPECT_EQ(std::memcmp(la, lb, sizeof la), 0);
}
