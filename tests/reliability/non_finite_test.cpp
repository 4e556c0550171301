// Non-finite numbers through the public C++ API are refused with InputError (or, for functions that
// report through a summary, the InvalidInput status), never taken into a solve. The C API and the
// Python bindings check the same at their boundary (bindings/c/moorsim_c_test.cpp,
// tests/python/test_errors.py); this test covers what a C++ caller can reach.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "moorsim/catenary.hpp"
#include "moorsim/driver.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/module.hpp"
#include "moorsim/statics.hpp"
#include "support/csv.hpp"
#include "support/pattern.hpp"

namespace moorsim {
namespace {

const std::string kOc3MoorDyn = moorsim::testing::shared_path("validation/oc3-hywind/lines.txt");
const std::string kOc3Map = moorsim::testing::source_path("examples/oc3/OC3Hywind_MAP.dat");
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kBad[] = {kNaN, kInf, -kInf};

// The message of the InputError `f` throws, or a note that it threw none.
template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no exception";
}

::testing::AssertionResult refused(const std::string& message, const char* pattern) {
  if (moorsim::testing::contains_pattern(message, pattern)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "message '" << message << "' does not match '" << pattern << "'";
}

struct Oc3 {
  Deck deck = read_deck(kOc3MoorDyn);
  std::shared_ptr<const DynamicModel> model =
      std::make_shared<const DynamicModel>(deck.system, deck.dynamics);
  CoupledKinematics at_rest() const { return model->vessel_kinematics(Pose{}); }
};

TEST(NonFinite, StaticsPoseAndOptions) {
  ReadOptions read;
  read.depth = 320.0;
  const Deck deck = read_deck(kOc3Map, read);
  for (const double bad : kBad) {
    for (int k = 0; k < 6; ++k) {
      Pose pose;
      (k < 3 ? pose.translation : pose.rotation)[k % 3] = bad;
      StaticsState state = make_statics_state(deck.system);
      EXPECT_TRUE(refused(input_error([&] { solve_statics(deck.system, pose, state); }), "finite"))
          << "pose entry " << k << " = " << bad;
    }
    StaticsOptions options;
    options.force_tolerance = bad;
    EXPECT_TRUE(refused(input_error([&] { options.validate(); }), "finite"));
  }
}

TEST(NonFinite, CatenaryProblem) {
  CatenaryProblem p;
  p.horizontal_span = 800;
  p.vertical_span = 250;
  p.unstretched_length = 900;
  p.axial_stiffness = 3.8e8;
  p.weight_per_length = 698;
  for (const double bad : kBad) {
    for (double CatenaryProblem::*field :
         {&CatenaryProblem::horizontal_span, &CatenaryProblem::vertical_span,
          &CatenaryProblem::unstretched_length, &CatenaryProblem::axial_stiffness,
          &CatenaryProblem::weight_per_length, &CatenaryProblem::seabed_friction}) {
      CatenaryProblem q = p;
      q.*field = bad;
      const CatenarySolution s = solve_catenary(q);
      EXPECT_EQ(s.status, SolverStatus::InvalidInput) << bad;
    }
  }
}

TEST(NonFinite, ModelValues) {
  const Oc3 oc3;
  for (const double bad : kBad) {
    System s = oc3.deck.system;
    s.lines[0].unstretched_length = bad;
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "finite"));
    s = oc3.deck.system;
    s.points[0].position.x() = bad;
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "finite"));
    s = oc3.deck.system;
    s.points[0].external_force.z() = bad;
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "finite"));
    s = oc3.deck.system;
    s.environment.current = {{-10.0, Eigen::Vector3d(bad, 0, 0)}};
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "finite"));
    s = oc3.deck.system;
    s.environment.seabed_gradient.y() = bad;
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "finite"));
    s = oc3.deck.system;
    s.environment.friction_axial = bad;
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "friction"));
    auto grid = std::make_shared<SeabedGrid>();
    grid->x = {-1000.0, 1000.0};
    grid->y = {-1000.0, 1000.0};
    grid->z = {-320.0, -320.0, bad, -320.0};
    s = oc3.deck.system;
    s.environment.seabed_grid = grid;
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "non-finite height"));
    grid->z[2] = -320.0;
    grid->x[1] = bad;
    EXPECT_TRUE(refused(input_error([&] { s.validate(); }), "finite, strictly ascending ticks"));
    DynamicsOptions o = oc3.deck.dynamics;
    o.time_step = bad;
    EXPECT_TRUE(refused(input_error([&] { o.validate(); }), "finite|positive"));
  }
}

TEST(NonFinite, DynamicKinematics) {
  const Oc3 oc3;
  for (const double bad : kBad) {
    CoupledKinematics k = oc3.at_rest();
    k.positions[1].y() = bad;
    EXPECT_TRUE(refused(input_error([&] { oc3.model->make_state(k); }), "non-finite"));
    DynamicState state = oc3.model->make_state(oc3.at_rest());
    CoupledKinematics next = oc3.at_rest();
    next.velocities[2].z() = bad;
    EXPECT_TRUE(refused(input_error([&] { oc3.model->step(state, next, 0.01); }), "non-finite"));
    EXPECT_TRUE(
        refused(input_error([&] { oc3.model->step(state, oc3.at_rest(), bad); }), "finite"));
    // External node loads (eq. 32's h) set directly on the state.
    state.external_node_forces.assign(state.results().node_forces.size(), {});
    for (std::size_t l = 0; l < state.results().node_forces.size(); ++l)
      state.external_node_forces[l].assign(state.results().node_forces[l].size(),
                                           Eigen::Vector3d::Zero());
    state.external_node_forces[1][3].x() = bad;
    EXPECT_TRUE(refused(input_error([&] { oc3.model->evaluate(state); }), "non-finite external"));
    EXPECT_TRUE(refused(input_error([&] { oc3.model->step(state, oc3.at_rest(), 0.01); }),
                        "non-finite external"));
  }
}

TEST(NonFinite, MotionSample) {
  const MotionSeries m = parse_motion_table("0 1\n1 2\n", "m.dat");
  for (const double bad : kBad)
    EXPECT_THROW(m.sample(bad), Error);
}

TEST(NonFinite, ModuleInputs) {
  namespace mm = module;
  const Oc3 oc3;
  mm::InitInput in;
  in.model = oc3.model;
  in.coupled = oc3.at_rest();
  in.options.relax = false;
  mm::Parameters p;
  mm::Inputs u;
  mm::ContinuousStates x;
  mm::ConstraintStates z;
  mm::OtherStates other;
  mm::Outputs y;
  mm::InitOutput out;
  mm::init(in, p, u, x, z, other, y, out);
  for (const double bad : kBad) {
    mm::InitInput bad_in = in;
    bad_in.coupled.positions[0].x() = bad;
    mm::Parameters p2;
    mm::Inputs u2;
    mm::ContinuousStates x2;
    mm::ConstraintStates z2;
    mm::OtherStates o2;
    mm::Outputs y2;
    mm::InitOutput out2;
    EXPECT_TRUE(
        refused(input_error([&] { mm::init(bad_in, p2, u2, x2, z2, o2, y2, out2); }), "finite"));

    mm::Inputs bad_u = u;
    bad_u.coupled.velocities[0].y() = bad;
    const std::vector<mm::Inputs> inputs{u, bad_u};
    const std::vector<double> times{0.0, 0.01};
    mm::ContinuousStates x_copy = x;
    EXPECT_TRUE(
        refused(input_error([&] { mm::update_states(0.0, 0, inputs, times, p, x_copy, z, other); }),
                "non-finite"));
    EXPECT_TRUE(refused(input_error([&] { mm::calc_output(0.0, bad_u, p, x, z, other, y); }),
                        "non-finite"));

    mm::Inputs loads = u;
    loads.node_loads.assign(oc3.deck.system.lines.size(), {});
    for (std::size_t l = 0; l < loads.node_loads.size(); ++l)
      loads.node_loads[l].assign(static_cast<std::size_t>(oc3.deck.system.lines[l].segments) + 1,
                                 Eigen::Vector3d::Zero());
    loads.node_loads[1][3].x() = bad;
    EXPECT_TRUE(refused(input_error([&] { mm::calc_output(0.0, loads, p, x, z, other, y); }),
                        "non-finite"));

    mm::ContinuousStates bad_x = x;
    bad_x.x[0] = bad;
    EXPECT_TRUE(
        refused(input_error([&] { mm::calc_output(0.0, u, p, bad_x, z, other, y); }), "finite"));
    EXPECT_TRUE(
        refused(input_error([&] { mm::calc_output(bad, u, p, x, z, other, y); }), "finite"));
    mm::StateSpaceLinearizationOptions lin;
    lin.relative_step = bad;
    EXPECT_TRUE(refused(input_error([&] { lin.validate(); }),
                        "StateSpaceLinearizationOptions::relative_step must lie in"));
  }
}

}  // namespace
}  // namespace moorsim
