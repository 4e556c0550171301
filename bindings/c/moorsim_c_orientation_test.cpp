// Vessel orientations through the C API against the C++ API: a riser clamped to a rolling and
// surging vessel (tests/data/moordyn/clamped_riser.dat) stepped with moorsim_dynamics_step and
// moorsim_dynamics_set_orientations gives the node positions and moments of DynamicModel::step
// with CoupledKinematics::orientations, and the module functions those of moorsim::module.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/module.hpp"
#include "moorsim/moorsim.h"
#include "support/csv.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
namespace mm = moorsim::module;

constexpr double kDt = 0.01;
constexpr double kTolerance = 1e-9;  // relative, as the C and C++ paths may round differently
constexpr int kSteps = 20;
const Vec3 kRest = Vec3::Zero();
const std::string kDeck = moorsim::testing::source_path("tests/data/moordyn/clamped_riser.dat");

// The vessel at time t: its point surges 3 m + 0.5 (1 - cos w t), and it rolls and pitches about
// an axis in the horizontal plane by 0.05 + 0.05 sin(w t) rad.
constexpr double kOmega = 2.0 * M_PI / 0.2;
Vec3 top_position(double t) {
  return {3.0 + 0.5 * (1.0 - std::cos(kOmega * t)), 0.0, -1.0};
}
Vec3 top_velocity(double t) {
  return {0.5 * kOmega * std::sin(kOmega * t), 0.0, 0.0};
}
Mat3 orientation(double t) {
  return Eigen::AngleAxisd(0.05 + 0.05 * std::sin(kOmega * t), Vec3(1.0, 0.5, 0.0).normalized())
      .toRotationMatrix();
}

// Row by row, as moorsim_dynamics_set_orientations takes it.
std::vector<double> row_major(const Mat3& r) {
  std::vector<double> out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      out.push_back(r(i, j));
  }
  return out;
}

// max |a - b| relative to max |b| over the entries of two lists of vectors.
double relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff = std::max(diff, (a[k] - b[k]).cwiseAbs().maxCoeff());
    scale = std::max(scale, b[k].cwiseAbs().maxCoeff());
  }
  return diff / scale;
}

struct Handle {
  moorsim_system* h = nullptr;
  Handle() {
    EXPECT_EQ(moorsim_system_create_from_file(kDeck.c_str(), std::nan(""), &h), MOORSIM_OK)
        << moorsim_last_error();
  }
  ~Handle() { moorsim_system_destroy(h); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  std::vector<Vec3> nodes() const {
    std::vector<Vec3> r(31);
    for (int i = 0; i < 31; ++i)
      EXPECT_EQ(moorsim_dynamics_node_position(h, 0, i, r[static_cast<std::size_t>(i)].data()),
                MOORSIM_OK);
    return r;
  }
  // The root moment, the moment of end B's node and the moment on the vessel point.
  std::vector<Vec3> moments() const {
    std::vector<Vec3> m(3);
    EXPECT_EQ(moorsim_dynamics_node_moment(h, 0, 0, m[0].data()), MOORSIM_OK);
    EXPECT_EQ(moorsim_dynamics_node_moment(h, 0, 30, m[1].data()), MOORSIM_OK);
    EXPECT_EQ(moorsim_dynamics_coupled_moments(h, m[2].data()), MOORSIM_OK);
    return m;
  }
};

TEST(CApiVersusCpp, StepsOfARollingVesselMatchDynamicModel) {
  const moorsim::Deck deck = moorsim::read_deck(kDeck);
  const moorsim::DynamicModel model(deck.system, deck.dynamics);

  // C++: the initial state with the vessel turned, then steps whose end kinematics carry the
  // orientation at the step's end (held inside the step at the start's).
  moorsim::CoupledKinematics k;
  k.positions = {top_position(0.0)};
  k.velocities = {Vec3::Zero()};
  k.orientations = {orientation(0.0)};
  moorsim::DynamicState state = model.make_state(k);
  model.initialize(state, kDt);
  model.evaluate(state);

  // C: the same through the handle: the orientation set before init, and after each step the
  // orientation at its end.
  Handle c;
  ASSERT_EQ(moorsim_dynamics_set_orientations(c.h, row_major(orientation(0.0)).data()), MOORSIM_OK)
      << moorsim_last_error();
  ASSERT_EQ(moorsim_dynamics_init(c.h, 0.0, kDt, top_position(0.0).data(), kRest.data()),
            MOORSIM_OK)
      << moorsim_last_error();

  Handle unturned;
  ASSERT_EQ(moorsim_dynamics_init(unturned.h, 0.0, kDt, top_position(0.0).data(), kRest.data()),
            MOORSIM_OK);

  for (int n = 0; n <= kSteps; ++n) {
    if (n > 0) {
      const double t = (n - 1) * kDt, t_next = n * kDt;
      moorsim::CoupledKinematics next;
      next.positions = {top_position(t_next)};
      next.velocities = {top_velocity(t_next)};
      next.orientations = {orientation(t_next)};
      model.step(state, next, kDt);
      ASSERT_EQ(moorsim_dynamics_step(c.h, t, kDt, next.positions[0].data(),
                                      next.velocities[0].data(), nullptr),
                MOORSIM_OK)
          << moorsim_last_error();
      ASSERT_EQ(moorsim_dynamics_set_orientations(c.h, row_major(next.orientations[0]).data()),
                MOORSIM_OK);
      ASSERT_EQ(moorsim_dynamics_step(unturned.h, t, kDt, next.positions[0].data(),
                                      next.velocities[0].data(), nullptr),
                MOORSIM_OK);
    }
    const std::vector<Vec3>& r = state.results().node_positions[0];
    const std::vector<Vec3> m = {state.results().node_moments[0].front(),
                                 state.results().node_moments[0].back(),
                                 -state.results().node_moments[0].back()};
    EXPECT_LE(relative_difference(c.nodes(), r), kTolerance) << "step " << n;
    EXPECT_LE(relative_difference(c.moments(), m), kTolerance) << "step " << n;
    // ... and the turned vessel's riser is not the unturned one's.
    EXPECT_GT(relative_difference(unturned.moments(), m), 1e-3) << "step " << n;
  }
  EXPECT_GT((unturned.nodes()[29] - state.results().node_positions[0][29]).norm(), 1e-4);
}

TEST(CApiVersusCpp, ModuleUpdateStatesAndCalcOutputMatchTheModule) {
  const moorsim::Deck deck = moorsim::read_deck(kDeck);
  const Mat3 r = orientation(0.05);

  // C++ module: init with the orientation, update_states with inputs at both ends of each step.
  mm::InitInput in;
  in.model = std::make_shared<const moorsim::DynamicModel>(deck.system, deck.dynamics);
  in.coupled.positions = {top_position(0.0)};
  in.coupled.velocities = {Vec3::Zero()};
  in.coupled.orientations = {r};
  in.options.coupling_step = kDt;
  in.channels = deck.outputs;
  mm::Parameters p;
  mm::Inputs u;
  mm::ContinuousStates x;
  mm::ConstraintStates z;
  mm::OtherStates other;
  mm::Outputs y;
  mm::InitOutput info;
  mm::init(in, p, u, x, z, other, y, info);

  Handle c;
  ASSERT_EQ(moorsim_dynamics_set_orientations(c.h, row_major(r).data()), MOORSIM_OK);
  ASSERT_EQ(moorsim_dynamics_init(c.h, 0.0, kDt, top_position(0.0).data(), kRest.data()),
            MOORSIM_OK);

  for (int n = 0; n < 5; ++n) {
    const double t = n * kDt;
    mm::Inputs next = u;
    next.coupled.positions = {top_position(t + kDt)};
    next.coupled.velocities = {top_velocity(t + kDt)};
    const mm::Inputs inputs[2] = {u, next};
    const double times[2] = {t, t + kDt};
    mm::update_states(t, n, inputs, times, p, x, z, other);
    u = next;
    double positions[6], velocities[6];  // the inputs at t, then at t + dt
    for (int i = 0; i < 3; ++i) {
      positions[i] = inputs[0].coupled.positions[0][i];
      positions[3 + i] = inputs[1].coupled.positions[0][i];
      velocities[i] = inputs[0].coupled.velocities[0][i];
      velocities[3 + i] = inputs[1].coupled.velocities[0][i];
    }
    ASSERT_EQ(moorsim_module_update_states(c.h, t, 2, times, positions, velocities), MOORSIM_OK)
        << moorsim_last_error();
  }
  // Trial outputs at perturbed kinematics.
  const double t = 5 * kDt;
  mm::Inputs trial = u;
  trial.coupled.positions[0] += Vec3(0.01, -0.02, 0.005);
  mm::calc_output(t, trial, p, x, z, other, y);
  Vec3 force, moment;
  ASSERT_EQ(
      moorsim_module_calc_output(c.h, t, trial.coupled.positions[0].data(),
                                 trial.coupled.velocities[0].data(), force.data(), moment.data()),
      MOORSIM_OK)
      << moorsim_last_error();
  EXPECT_LE(relative_difference({force}, y.coupled_forces), kTolerance);
  EXPECT_LE(relative_difference({moment}, y.coupled_moments), kTolerance);
  EXPECT_GT(y.coupled_moments[0].norm(), 1e3);
  // The states: the node positions at the handle's inputs.
  std::vector<Vec3> nodes(31);
  for (int i = 0; i < 31; ++i)
    ASSERT_EQ(moorsim_dynamics_node_position(c.h, 0, i, nodes[static_cast<std::size_t>(i)].data()),
              MOORSIM_OK);
  mm::calc_output(t, u, p, x, z, other, y);
  EXPECT_LE(relative_difference(nodes, y.node_positions[0]), kTolerance);
}

}  // namespace
