// The module interface: explicit states (trial outputs change nothing, copies step identically),
// checkpoints, independent instances, linearization (a taut line's transverse frequencies, eq. 1).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dynamics/options_fields.hpp"
#include "model/fields.hpp"
#include "module/module_detail.hpp"
#include "moorsim/module.hpp"
#include "support/eigenvalues.hpp"
#include "support/errors.hpp"
#include "support/field_perturbation.hpp"
#include "support/pattern.hpp"
#include "support/systems.hpp"

namespace moorsim::module {
namespace {

using Vec3 = Eigen::Vector3d;
using moorsim::testing::Perturbation;

constexpr double kFrequencyRtol = 0.01;  // the criterion: 1% of eq. 1 at N = 50
constexpr double kDt = 0.01;             // coupling step, s

using moorsim::testing::oc3_dynamic;

std::shared_ptr<const DynamicModel> oc3_model(int segments = 10) {
  DynamicsOptions o;
  o.time_step = 0.002;
  o.ic_max_time = 0.0;
  return std::make_shared<const DynamicModel>(oc3_dynamic(segments), o);
}

// Surge x = amplitude sin(2 pi t / period) of every coupled point.
Inputs surge(const DynamicModel& m, double t, double amplitude = 5.0, double period = 20.0) {
  const double w = 2.0 * std::numbers::pi / period;
  Pose pose;
  pose.translation.x() = amplitude * std::sin(w * t);
  Inputs u;
  u.coupled = m.vessel_kinematics(pose);
  for (Vec3& v : u.coupled.velocities)
    v = Vec3(amplitude * w * std::cos(w * t), 0.0, 0.0);
  return u;
}

bool bitwise_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

bool bitwise_equal(const Outputs& a, const Outputs& b) {
  return bitwise_equal(pack_outputs(a), pack_outputs(b));
}

// One module instance with its values, as a glue code holds them.
struct Instance {
  Parameters p;
  Inputs u;
  ContinuousStates x;
  ConstraintStates z;
  OtherStates other;
  Outputs y;
  InitOutput info;
  double t = 0.0;
  int n = 0;

  explicit Instance(std::shared_ptr<const DynamicModel> model, double amplitude = 5.0)
      : amplitude_(amplitude) {
    InitInput in;
    in.model = std::move(model);
    in.coupled = surge(*in.model, 0.0, amplitude_).coupled;
    in.options.coupling_step = kDt;
    OutputChannel fair;
    fair.name = "FAIRTEN1";
    fair.object = ChannelObject::LineNode;
    fair.id = 1;
    fair.node = -1;
    in.channels = {fair};
    init(in, p, u, x, z, other, y, info);
  }
  // A new instance of `model`, never initialised, restored from the checkpoint `bytes` taken after
  // coupling step `steps` of an instance with the parameters `like` (its options and channels),
  // with the outputs at the restored state: it continues the surge from there.
  Instance(std::shared_ptr<const DynamicModel> model, const Parameters& like,
           const std::vector<std::uint8_t>& bytes, int steps, double amplitude = 5.0)
      : p(make_parameters(std::move(model), like.options, like.channels)),
        n(steps),
        amplitude_(amplitude) {
    t = restore_checkpoint(bytes, p, u, x, z, other);
    calc_output(t, u, p, x, z, other, y);
  }
  // One coupling step under the surge motion, with the inputs at t_n and t_{n+1}.
  void step() {
    const Inputs next = surge(*p.model, t + kDt, amplitude_);
    const Inputs inputs[2] = {u, next};
    const double times[2] = {t, t + kDt};
    update_states(t, n, inputs, times, p, x, z, other);
    t = (n + 1) * kDt;
    ++n;
    u = next;
    calc_output(t, u, p, x, z, other, y);
  }

 private:
  double amplitude_;
};

TEST(Module, InitGivesOutputsAtTheInitialState) {
  const Instance a(oc3_model());
  ASSERT_EQ(a.y.coupled_forces.size(), 3u);
  ASSERT_EQ(a.y.channels.size(), 1u);
  EXPECT_EQ(a.info.channel_names, std::vector<std::string>{"FAIRTEN1"});
  // The fairlead tension of line 1 is the magnitude of the net force on its end node.
  EXPECT_GT(a.y.channels[0], 5e5);
  for (const Vec3& m : a.y.coupled_moments)
    EXPECT_EQ(m.norm(), 0.0);
  EXPECT_EQ(a.y.node_positions.size(), 3u);
  EXPECT_EQ(a.y.node_positions[0].size(), 11u);
  EXPECT_EQ(a.x.x.size(), a.p.model->state_size());
}

TEST(Module, TrialCalcOutputLeavesTheStateUnchanged) {
  Instance a(oc3_model()), b(oc3_model());
  for (int k = 0; k < 20; ++k) {
    a.step();
    b.step();
  }
  const Eigen::VectorXd x_before = a.x.x;
  const Outputs y_before = a.y;
  // A glue code tries other inputs at the same time.
  for (const double offset : {-3.0, 0.5, 12.0}) {
    Inputs trial = a.u;
    for (Vec3& r : trial.coupled.positions)
      r.x() += offset;
    for (Vec3& v : trial.coupled.velocities)
      v.y() += offset;
    Outputs y;
    calc_output(a.t, trial, a.p, a.x, a.z, a.other, y);
    EXPECT_FALSE(bitwise_equal(y, y_before)) << "a trial input must change the outputs";
  }
  EXPECT_TRUE(bitwise_equal(a.x.x, x_before));
  Outputs again;
  calc_output(a.t, a.u, a.p, a.x, a.z, a.other, again);
  EXPECT_TRUE(bitwise_equal(again, y_before));
  // ... and the next steps do not notice the trials either.
  for (int k = 0; k < 10; ++k) {
    a.step();
    b.step();
  }
  EXPECT_TRUE(bitwise_equal(a.x.x, b.x.x));
  EXPECT_TRUE(bitwise_equal(a.y, b.y));
}

// The options of the scheme tests: RK2 at 2 ms, GenAlpha at the coupling step, no relaxation.
DynamicsOptions scheme_options(TimeScheme scheme) {
  DynamicsOptions o;
  o.time_step = scheme == TimeScheme::RK2 ? 0.002 : kDt;
  o.ic_max_time = 0.0;
  o.scheme = scheme;
  return o;
}

// A coupling step through update_states and calc_output costs the scheme's stages alone: RK2, 5
// mooring steps of 2 evaluations per 0.01 s, the outputs the last stage's end evaluation (the next
// step's first stage), calc_output at the step's inputs none; GenAlpha, its Newton residuals and
// the outputs. The reused outputs are those of a fresh evaluation; calc_output at other inputs
// evaluates, and gives what a fresh evaluation at those inputs gives.
TEST(Module, CouplingStepCostsOnlyTheSchemesStages) {
  for (const TimeScheme scheme : {TimeScheme::RK2, TimeScheme::GenAlpha}) {
    SCOPED_TRACE(scheme == TimeScheme::RK2 ? "RK2" : "GenAlpha");
    const DynamicsOptions o = scheme_options(scheme);
    Instance a(std::make_shared<const DynamicModel>(oc3_dynamic(10), o));
    a.step();
    const IntegratorLog before = a.other.work.integrator;
    constexpr int kSteps = 20;
    for (int k = 0; k < kSteps; ++k)
      a.step();
    const IntegratorLog& after = a.other.work.integrator;
    const long stages = scheme == TimeScheme::RK2
                            ? kSteps * 5 * 2
                            : after.residual_evaluations - before.residual_evaluations + kSteps;
    EXPECT_EQ(after.force_evaluations - before.force_evaluations, stages);
    OtherStates fresh;
    Outputs y;
    calc_output(a.t, a.u, a.p, a.x, a.z, fresh, y);
    EXPECT_TRUE(bitwise_equal(y, a.y)) << "the reused outputs";
    Inputs trial = a.u;
    trial.coupled.positions[1].y() += 2.0;
    const long count = a.other.work.integrator.force_evaluations;
    calc_output(a.t, trial, a.p, a.x, a.z, a.other, y);
    EXPECT_EQ(a.other.work.integrator.force_evaluations - count, 1);
    Outputs y_fresh;
    OtherStates fresh_trial;
    calc_output(a.t, trial, a.p, a.x, a.z, fresh_trial, y_fresh);
    EXPECT_TRUE(bitwise_equal(y, y_fresh)) << "outputs at other inputs";
    EXPECT_FALSE(bitwise_equal(y, a.y));
  }
}

TEST(Module, UpdateStatesFromACopiedStateIsBitIdentical) {
  Instance a(oc3_model());
  for (int k = 0; k < 20; ++k)
    a.step();
  // Predict from a copy with extrapolated inputs, then correct: the copy with fresh (empty) other
  // states steps exactly as the original.
  const Inputs next = surge(*a.p.model, a.t + kDt);
  const Inputs inputs[2] = {a.u, next};
  const double times[2] = {a.t, a.t + kDt};
  ContinuousStates copy = a.x;
  OtherStates fresh;
  ConstraintStates z;
  update_states(a.t, a.n, inputs, times, a.p, copy, z, fresh);
  ContinuousStates original = a.x;
  update_states(a.t, a.n, inputs, times, a.p, original, a.z, a.other);
  EXPECT_TRUE(bitwise_equal(copy.x, original.x));
  EXPECT_FALSE(bitwise_equal(copy.x, a.x.x)) << "the step must move the state";

  // A predictor with other inputs, discarded, leaves the corrector's result as a direct step.
  ContinuousStates predicted = a.x;
  const Inputs guess[2] = {a.u, surge(*a.p.model, a.t + kDt, 6.0)};
  update_states(a.t, a.n, guess, times, a.p, predicted, a.z, a.other);
  ContinuousStates corrected = a.x;
  update_states(a.t, a.n, inputs, times, a.p, corrected, a.z, a.other);
  EXPECT_TRUE(bitwise_equal(corrected.x, original.x));
}

TEST(Module, UpdateStatesIsDynamicModelStep) {
  const auto model = oc3_model();
  Instance a(model);
  DynamicState s = model->make_state(a.u.coupled);
  s.x = a.x.x;
  for (int k = 0; k < 10; ++k) {
    a.step();
    model->step(s, a.u.coupled, kDt);
  }
  EXPECT_TRUE(bitwise_equal(a.x.x, s.x));
}

TEST(Module, ExtrapolatedInputsStep) {
  // Inputs at t_{n-1} and t_n, extrapolated to t_{n+1}: the step sees the linear extrapolation.
  const auto model = oc3_model();
  Instance a(model), b(model);
  for (int k = 0; k < 5; ++k) {
    a.step();
    b.step();
  }
  const Inputs before = surge(*model, a.t - kDt);
  const Inputs history[2] = {before, a.u};
  const double history_times[2] = {a.t - kDt, a.t};
  update_states(a.t, a.n, history, history_times, a.p, a.x, a.z, a.other);
  Inputs extrapolated = a.u;
  for (std::size_t k = 0; k < extrapolated.coupled.positions.size(); ++k) {
    extrapolated.coupled.positions[k] += a.u.coupled.positions[k] - before.coupled.positions[k];
    extrapolated.coupled.velocities[k] += a.u.coupled.velocities[k] - before.coupled.velocities[k];
  }
  const Inputs explicit_inputs[2] = {b.u, extrapolated};
  const double times[2] = {b.t, b.t + kDt};
  update_states(b.t, b.n, explicit_inputs, times, b.p, b.x, b.z, b.other);
  EXPECT_LE((a.x.x - b.x.x).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(Module, InterpolateInputs) {
  const auto model = oc3_model();
  const Inputs u0 = surge(*model, 1.0), u1 = surge(*model, 2.0), u2 = surge(*model, 3.0);
  const Inputs three[3] = {u2, u0, u1};  // any order
  const double times[3] = {3.0, 1.0, 2.0};
  EXPECT_EQ(interpolate_inputs(three, times, 2.0).coupled.positions[0], u1.coupled.positions[0]);
  const Vec3 mid = interpolate_inputs(three, times, 1.25).coupled.positions[0];
  EXPECT_NEAR((mid - (0.75 * u0.coupled.positions[0] + 0.25 * u1.coupled.positions[0])).norm(), 0.0,
              1e-12);
  const Vec3 beyond = interpolate_inputs(three, times, 3.5).coupled.positions[0];
  EXPECT_NEAR((beyond - (u2.coupled.positions[0] +
                         0.5 * (u2.coupled.positions[0] - u1.coupled.positions[0])))
                  .norm(),
              0.0, 1e-12);
  const Vec3 before = interpolate_inputs(three, times, 0.0).coupled.positions[0];
  EXPECT_NEAR((before - (2.0 * u0.coupled.positions[0] - u1.coupled.positions[0])).norm(), 0.0,
              1e-12);
  const Inputs one[1] = {u0};
  const double t_one[1] = {1.0};
  EXPECT_EQ(interpolate_inputs(one, t_one, 7.0).coupled.positions[2], u0.coupled.positions[2]);
  const double equal[3] = {1.0, 1.0, 2.0};
  EXPECT_THROW(interpolate_inputs(three, equal, 1.5), InputError);
  const double nan_time[3] = {1.0, std::nan(""), 2.0};
  EXPECT_THROW(interpolate_inputs(three, nan_time, 1.5), InputError);
  EXPECT_THROW(interpolate_inputs(std::span<const Inputs>(three, 2), times, 1.5), InputError);
}

TEST(Module, CheckpointRestoreContinueIsBitwise) {
  Instance straight(oc3_model());
  for (int k = 0; k < 60; ++k)
    straight.step();

  Instance first(oc3_model());
  for (int k = 0; k < 30; ++k)
    first.step();
  const std::vector<std::uint8_t> bytes =
      save_checkpoint(first.t, first.u, first.p, first.x, first.z);
  const CheckpointInfo info = read_checkpoint_info(bytes);
  EXPECT_EQ(info.version, kCheckpointVersion);
  EXPECT_EQ(info.time, first.t);
  EXPECT_EQ(info.coupling_step, kDt);
  EXPECT_EQ(info.model_identity, first.p.model_identity);

  // A new instance of an equal (separately built) model, never initialised, continues the run.
  Instance restored(oc3_model(), first.p, bytes, 30);
  EXPECT_EQ(restored.t, first.t);
  EXPECT_TRUE(bitwise_equal(restored.y, first.y));
  while (restored.n < 60)
    restored.step();
  EXPECT_TRUE(bitwise_equal(restored.x.x, straight.x.x));
  EXPECT_TRUE(bitwise_equal(restored.y, straight.y));

  // Through a file.
  const auto path = std::filesystem::temp_directory_path() / "moorsim_module_test.ckpt";
  save_checkpoint_file(path.string(), first.t, first.u, first.p, first.x, first.z);
  Inputs u;
  ContinuousStates xf;
  ConstraintStates z;
  OtherStates other;
  EXPECT_EQ(restore_checkpoint_file(path.string(), restored.p, u, xf, z, other), first.t);
  EXPECT_TRUE(bitwise_equal(xf.x, first.x.x));
  std::filesystem::remove(path);
}

// OC3 whose line 1 fairlead fails at 0.2 s and line 3 anchor at 0.45 s (MoorDyn's FAILURE).
std::shared_ptr<const DynamicModel> oc3_failing() {
  System s = oc3_dynamic(10);
  LineFailure a;
  a.id = 1;
  a.point = 1;
  a.lines = {0};
  a.time = 0.2;
  LineFailure b = a;
  b.id = 2;
  b.point = 4;
  b.lines = {2};
  b.time = 0.45;
  s.failures = {a, b};
  DynamicsOptions o;
  o.time_step = 0.002;
  o.ic_max_time = 0.0;
  return std::make_shared<const DynamicModel>(s, o);
}

// A failure is a discrete state of x: checkpoints before, between and after the failures continue
// bit for bit, and the model identity covers the failures.
TEST(Module, CheckpointsKeepLineFailures) {
  Instance straight(oc3_failing());
  for (int k = 0; k < 60; ++k)
    straight.step();
  ASSERT_EQ(straight.x.failures.size(), 2u);
  EXPECT_NEAR(straight.x.failures[0].time, 0.2, 1e-12);
  EXPECT_NEAR(straight.x.failures[1].time, 0.45, 1e-12);
  for (const int at : {10, 30, 50}) {
    Instance first(oc3_failing());
    for (int k = 0; k < at; ++k)
      first.step();
    EXPECT_EQ(first.x.failures.size(), at < 20 ? 0u : at < 45 ? 1u : 2u);
    const std::vector<std::uint8_t> bytes =
        save_checkpoint(first.t, first.u, first.p, first.x, first.z);
    Instance restored(oc3_failing(), first.p, bytes, at);
    EXPECT_EQ(restored.x.failures, first.x.failures);
    while (restored.n < 60)
      restored.step();
    EXPECT_TRUE(bitwise_equal(restored.x.x, straight.x.x)) << at;
    EXPECT_EQ(restored.x.failures, straight.x.failures) << at;
    EXPECT_TRUE(bitwise_equal(restored.y, straight.y)) << at;
  }
  // A failed line's fairlead carries nothing to the vessel.
  EXPECT_LT(straight.y.coupled_forces[0].norm(), 1e-9);
  // Another failure time is another model; a checkpoint refuses it, naming the field.
  Instance a(oc3_failing());
  const auto bytes = save_checkpoint(a.t, a.u, a.p, a.x, a.z);
  System other_system = a.p.model->system();
  other_system.failures[1].time = 0.5;
  const auto other_model = std::make_shared<const DynamicModel>(other_system, a.p.model->options());
  Parameters p = make_parameters(other_model, a.p.options);
  Inputs u;
  ContinuousStates x;
  ConstraintStates z;
  OtherStates o;
  const std::string message =
      moorsim::testing::input_error_message([&] { restore_checkpoint(bytes, p, u, x, z, o); });
  EXPECT_NE(message.find("failures[1].time"), std::string::npos) << message;
  // Failure events that do not fit the model are refused.
  ContinuousStates bad = straight.x;
  bad.failures[0].line = 1;
  EXPECT_THROW(save_checkpoint(straight.t, straight.u, straight.p, bad, straight.z), InputError);
}

TEST(Module, CheckpointRejectsCorruptAndForeignData) {
  Instance a(oc3_model());
  a.step();
  std::vector<std::uint8_t> bytes = save_checkpoint(a.t, a.u, a.p, a.x, a.z);
  Inputs u = a.u;
  ContinuousStates x = a.x;
  ConstraintStates z;
  OtherStates other;
  const auto restore = [&](const std::vector<std::uint8_t>& b, const Parameters& p) {
    return moorsim::testing::input_error_message([&] { restore_checkpoint(b, p, u, x, z, other); });
  };
  std::vector<std::uint8_t> flipped = bytes;
  flipped[40] ^= 0x01;
  EXPECT_TRUE(moorsim::testing::contains_pattern(restore(flipped, a.p), "checksum"));
  EXPECT_TRUE(moorsim::testing::contains_pattern(restore({bytes.begin(), bytes.begin() + 30}, a.p),
                                                 "checksum|truncated|magic"));
  EXPECT_TRUE(moorsim::testing::contains_pattern(restore({}, a.p), "magic"));
  std::vector<std::uint8_t> garbage(bytes.size(), 0x55);
  EXPECT_TRUE(moorsim::testing::contains_pattern(restore(garbage, a.p), "magic"));
  // A model with another segment count (or any other number) is a different model.
  const Parameters other_model = make_parameters(oc3_model(12), a.p.options);
  EXPECT_TRUE(moorsim::testing::contains_pattern(restore(bytes, other_model), "another model"));
  EXPECT_TRUE(bitwise_equal(x.x, a.x.x)) << "a failed restore leaves the states unchanged";
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      moorsim::testing::input_error_message(
          [&] { restore_checkpoint_file("/nonexistent/dir/x.ckpt", a.p, u, x, z, other); }),
      "/nonexistent/dir/x.ckpt"));
}

// The identity's field coverage (moorsim issue 16): every field of the model and of the dynamics
// options is listed by its FieldList (src/model/fields.hpp, src/dynamics/options_fields.hpp), and
// changing any listed one changes the description, the identity and names the field.

// Converts to anything: T{AnyField...} with as many as T has fields is T's aggregate
// initialization (no brace elision, since AnyField converts to a member of aggregate type too).
struct AnyField {
  template <class T>
  operator T() const;  // declared only: used in unevaluated requirements
};

template <class T, std::size_t... I>
constexpr bool initializable_with(std::index_sequence<I...>) {
  return requires {
    T{(void(I), AnyField{})...};
  };
}

// The number of fields of the aggregate T (at most 40), counted from above so that no
// initialization with missing members is tried.
template <class T, std::size_t N = 40>
constexpr std::size_t aggregate_fields() {
  if constexpr (N == 0 || initializable_with<T>(std::make_index_sequence<N>{}))
    return N;
  else
    return aggregate_fields<T, N - 1>();
}

// Counts the calls FieldList<T>::visit makes for T's own fields (skipped ones included), not
// descending into nested structs.
struct FieldCounter {
  std::size_t calls = 0;
  template <class... A>
  void field(A&&...) {
    ++calls;
  }
  template <class... A>
  void choice(A&&...) {
    ++calls;
  }
  template <class... A>
  void object(A&&...) {
    ++calls;
  }
  template <class... A>
  void list(A&&...) {
    ++calls;
  }
  template <class... A>
  void optional(A&&...) {
    ++calls;
  }
  template <class... A>
  void skip(A&&...) {
    ++calls;
  }
};

template <class T>
std::size_t listed_fields() {
  FieldCounter c;
  const T item{};
  moorsim::detail::visit_fields(c, item);
  return c.calls;
}

TEST(ModelIdentity, EveryFieldOfEveryStructIsListed) {
  // A field added to one of these structs and not to its FieldList fails here.
  EXPECT_EQ(listed_fields<SeabedGrid>(), aggregate_fields<SeabedGrid>());
  EXPECT_EQ(listed_fields<Environment>(), aggregate_fields<Environment>());
  EXPECT_EQ(listed_fields<TensionStrainPoint>(), aggregate_fields<TensionStrainPoint>());
  EXPECT_EQ(listed_fields<DampingRatePoint>(), aggregate_fields<DampingRatePoint>());
  EXPECT_EQ(listed_fields<SyropeModel>(), aggregate_fields<SyropeModel>());
  EXPECT_EQ(listed_fields<LineType>(), aggregate_fields<LineType>());
  EXPECT_EQ(listed_fields<Point>(), aggregate_fields<Point>());
  EXPECT_EQ(listed_fields<LineEnd>(), aggregate_fields<LineEnd>());
  EXPECT_EQ(listed_fields<Line>(), aggregate_fields<Line>());
  EXPECT_EQ(listed_fields<System>(), aggregate_fields<System>());
  EXPECT_EQ(listed_fields<LineFailure>(), aggregate_fields<LineFailure>());
  EXPECT_EQ(listed_fields<Body>(), aggregate_fields<Body>());
  EXPECT_EQ(listed_fields<RodType>(), aggregate_fields<RodType>());
  EXPECT_EQ(listed_fields<Rod>(), aggregate_fields<Rod>());
  EXPECT_EQ(listed_fields<BodyLoad>(), aggregate_fields<BodyLoad>());
  EXPECT_EQ(listed_fields<DynamicsOptions>(), aggregate_fields<DynamicsOptions>());
  // The counter itself (a struct's fields are not all alike).
  EXPECT_EQ(aggregate_fields<Environment>(), 12u);
  EXPECT_EQ(aggregate_fields<DynamicsOptions>(), 18u);
}

// OC3 with every list and optional of the model filled: current, slope, seabed grid, waves,
// friction, a second line type with a tension curve, a clamped end.
System every_part_filled() {
  System s = oc3_dynamic(10);
  Environment& e = s.environment;
  e.current = {{-320.0, Vec3(0.1, 0.0, 0.0)}, {0.0, Vec3(0.5, 0.2, 0.0)}};
  e.seabed_gradient = {0.01, -0.02};
  e.friction_transverse = 0.5;
  e.friction_axial = 0.3;
  e.friction_static_ratio = 1.2;
  auto grid = std::make_shared<SeabedGrid>();
  grid->x = {-1000.0, 1000.0};
  grid->y = {-1000.0, 1000.0};
  grid->z = {-320.0, -321.0, -322.0, -323.0};
  e.seabed_grid = grid;
  WaveOptions waves;
  waves.kind = WaveKind::Jonswap;
  waves.height = 4.0;
  waves.period = 9.0;
  waves.components = 3;
  e.waves = std::make_shared<SeaState>(waves, e.depth, e.gravity, e.water_density);
  LineType rope = s.line_types[0];
  rope.bending_stiffness = 1e4;
  rope.tension_curve = {{0.01, 1e6}, {0.02, 3e6}};
  s.line_types.push_back(rope);
  s.lines[1].type = 1;
  // A SYROPE type with a damping table (the description lists them; no model is built from it).
  LineType polyester = s.line_types[0];
  polyester.syrope.original_curve = {{0.0, 0.0}, {0.02, 1e6}};
  polyester.syrope.shape = WorkingCurveShape::Quadratic;
  polyester.syrope.k1 = 0.2;
  polyester.syrope.k2 = 0.5;
  polyester.syrope.alpha = 1e8;
  polyester.syrope.beta = 20.0;
  polyester.damping_curve = {{0.01, 1e3}};
  s.line_types.push_back(polyester);
  s.lines[2].type = 2;
  s.lines[2].syrope_max_tension = 5e5;
  s.lines[1].end_a.condition = EndCondition::Clamped;
  s.lines[1].end_a.direction = Vec3(0.6, 0.0, 0.8);
  LineFailure f;
  f.id = 1;
  f.point = 1;
  f.lines = {0};
  f.time = 10.0;
  f.tension = 1e6;
  s.failures.push_back(f);
  return s;
}

// Changes every field of (base, options) in turn whose path `wanted` accepts and checks that the
// identity changes and that the description's first difference names the field; returns how many.
template <class Wanted>
std::size_t expect_every_change_named(const System& base, const DynamicsOptions& options,
                                      const Wanted& wanted) {
  using moorsim::module::detail::description_difference;
  using moorsim::module::detail::fnv1a;
  using moorsim::module::detail::model_description;
  const std::vector<std::uint8_t> reference = model_description(base, options);
  EXPECT_EQ(description_difference(reference, reference), "");
  std::size_t changed = 0;
  for (std::size_t target = 0;; ++target) {
    System s = base;
    DynamicsOptions o = options;
    Perturbation change(target);
    moorsim::detail::visit_fields(change, s);
    change.object("options", o);
    if (target >= change.visited()) break;
    if (!wanted(change.changed())) continue;
    const std::vector<std::uint8_t> d = model_description(s, o);
    EXPECT_NE(fnv1a(d), fnv1a(reference)) << change.changed();
    const std::string difference = description_difference(reference, d);
    EXPECT_TRUE(difference.starts_with(change.changed() + " "))
        << change.changed() << ": " << difference;
    ++changed;
  }
  return changed;
}

TEST(ModelIdentity, ChangingAnyFieldChangesTheIdentityAndIsNamed) {
  using moorsim::module::detail::fnv1a;
  using moorsim::module::detail::model_description;
  DynamicsOptions options;
  options.scheme = TimeScheme::GenAlpha;
  const std::size_t changed = expect_every_change_named(every_part_filled(), options,
                                                        [](const std::string&) { return true; });
  // Every line, point and type has its share (OC3: 3 lines, 6 points; 2 types here).
  EXPECT_GT(changed, 150u);
  // A model's identity is the hash of its description.
  const DynamicModel m(oc3_dynamic(10), options);
  EXPECT_EQ(model_identity(m), fnv1a(model_description(m.system(), m.options())));
}

TEST(ModelIdentity, ChangingAnyBodyOrRodFieldChangesTheIdentityAndIsNamed) {
  System base = oc3_dynamic(10);
  Body body;
  body.id = 4;
  body.kind = BodyKind::Coupled;
  body.position = Vec3(1.0, 2.0, -3.0);
  body.orientation = Eigen::AngleAxisd(0.2, Vec3(0.0, 0.6, 0.8)).toRotationMatrix();
  body.mass = 1e5;
  body.center_of_gravity = Vec3(0.1, 0.2, -0.5);
  body.inertia = Eigen::Vector3d(1e6, 2e6, 3e6).asDiagonal();
  body.volume = 50.0;
  body.drag_area << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  body.added_mass = Vec3(0.5, 0.6, 0.7);
  base.bodies = {body};
  RodType type;
  type.name = "can";
  type.diameter = 2.0;
  type.mass_per_length = 300.0;
  type.drag_normal = 0.8;
  type.added_mass_normal = 1.0;
  type.drag_end = 0.6;
  type.added_mass_end = 0.4;
  base.rod_types = {type};
  Rod rod;
  rod.id = 2;
  rod.type = 0;
  rod.kind = RodKind::BodyPinned;
  rod.body = 0;
  rod.end_a = Vec3(0.0, 0.0, -1.0);
  rod.end_b = Vec3(1.0, 0.0, -8.0);
  rod.segments = 4;
  base.rods = {rod};
  BodyLoad load;
  load.body = 0;
  load.body_frame = true;
  load.force << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  load.linear_damping << 7.0, 8.0, 9.0, 10.0, 11.0, 12.0;
  load.quadratic_damping << 13.0, 14.0, 15.0, 16.0, 17.0, 18.0;
  base.body_loads = {load};
  const std::size_t changed =
      expect_every_change_named(base, DynamicsOptions{}, [](const std::string& path) {
        // The lines' and points' fields: the test above.
        return path.starts_with("bodies") || path.starts_with("rod_types") ||
               path.starts_with("rods") || path.starts_with("body_loads");
      });
  // Body: id, kind, 3 + 9 + 1 + 3 + 9 + 1 + 6 + 3 numbers; rod type 6; rod id, type, kind, body,
  // 6, segments; load body, frame, 18; and the four lists themselves (dropping their item).
  EXPECT_EQ(changed, (2u + 35u) + 6u + (4u + 6u + 1u) + (2u + 18u) + 4u);
}

TEST(Module, TwoInstancesInterleavedMatchEachAlone) {
  // Different systems and motions, stepped alone and then interleaved.
  const auto run_alone = [](int segments, double amplitude, int steps) {
    Instance i(oc3_model(segments), amplitude);
    for (int k = 0; k < steps; ++k)
      i.step();
    return std::pair{i.x.x, pack_outputs(i.y)};
  };
  const auto [xa, ya] = run_alone(10, 5.0, 40);
  const auto [xb, yb] = run_alone(8, 2.0, 40);
  Instance a(oc3_model(10), 5.0), b(oc3_model(8), 2.0);
  for (int k = 0; k < 40; ++k) {
    a.step();
    b.step();
  }
  EXPECT_TRUE(bitwise_equal(a.x.x, xa));
  EXPECT_TRUE(bitwise_equal(pack_outputs(a.y), ya));
  EXPECT_TRUE(bitwise_equal(b.x.x, xb));
  EXPECT_TRUE(bitwise_equal(pack_outputs(b.y), yb));
  // Two instances sharing one (immutable) model do not interfere either.
  const auto shared = oc3_model(10);
  Instance c(shared, 5.0), d(shared, 2.0);
  for (int k = 0; k < 40; ++k) {
    c.step();
    d.step();
  }
  EXPECT_TRUE(bitwise_equal(c.x.x, xa));
}

// Runs `model` 60 coupling steps straight, and 30 then on from a checkpoint restored into a new
// instance and from a copy of the states with fresh other states: all three end bit for bit alike.
// `first_steps` checks the instance after its first 30 steps.
template <class Check>
void expect_restored_and_copied_runs_continue(const std::shared_ptr<const DynamicModel>& model,
                                              const Check& first_steps) {
  Instance straight(model);
  for (int k = 0; k < 60; ++k)
    straight.step();
  Instance first(model);
  for (int k = 0; k < 30; ++k)
    first.step();
  first_steps(first);
  const std::vector<std::uint8_t> bytes =
      save_checkpoint(first.t, first.u, first.p, first.x, first.z);
  Instance copy = first;
  copy.other = OtherStates{};  // nothing carried over in the scratch space
  Instance restored(model, first.p, bytes, 30);
  EXPECT_TRUE(bitwise_equal(restored.y, first.y)) << "outputs at the restored time";
  while (restored.n < 60) {
    restored.step();
    copy.step();
  }
  EXPECT_TRUE(bitwise_equal(restored.x.x, straight.x.x)) << "restored from the checkpoint";
  EXPECT_TRUE(bitwise_equal(restored.y, straight.y));
  EXPECT_TRUE(bitwise_equal(copy.x.x, straight.x.x)) << "a copy of the states";
  EXPECT_TRUE(bitwise_equal(copy.y, straight.y));
}

TEST(Module, GenAlphaCheckpointAndCopyContinueBitIdentically) {
  // GenAlpha carries its algorithmic accelerations, its predictor's history, its step and the
  // Jacobian its modified Newton iterates with from step to step: they are part of the states, so
  // a checkpoint restored into a new instance, or a copy of the states stepped with fresh other
  // states, continues bit for bit (not only to the Newton tolerance).
  DynamicsOptions o;
  o.time_step = kDt;
  o.ic_max_time = 0.0;
  o.scheme = TimeScheme::GenAlpha;
  expect_restored_and_copied_runs_continue(std::make_shared<const DynamicModel>(oc3_dynamic(10), o),
                                           [](const Instance&) {});
}

TEST(Module, WaveTracksCheckpointAndCopyContinueBitIdentically) {
  // The line nodes' wave kinematics are sampled on a time grid at the positions the nodes had when
  // each grid time was first needed (WaveTrack): history, carried in the states. A checkpoint
  // restored into a new instance, and a copy of the states stepped with fresh other states,
  // continue bit for bit, with RK2 and GenAlpha; the restore is taken within a grid interval.
  for (const TimeScheme scheme : {TimeScheme::RK2, TimeScheme::GenAlpha}) {
    SCOPED_TRACE(scheme == TimeScheme::RK2 ? "RK2" : "GenAlpha");
    const DynamicsOptions o = scheme_options(scheme);
    System s = oc3_dynamic(10);
    WaveOptions w;
    w.kind = WaveKind::Jonswap;
    w.height = 6.0;
    w.period = 10.0;
    w.components = 40;
    const Environment& e = s.environment;
    s.environment.waves = std::make_shared<SeaState>(w, e.depth, e.gravity, e.water_density);
    const auto model = std::make_shared<const DynamicModel>(s, o);
    ASSERT_GT(std::fmod(30 * kDt, model->system().environment.waves->kinematics_step()), 0.01);
    expect_restored_and_copied_runs_continue(model, [](const Instance& first) {
      ASSERT_EQ(first.x.wave_tracks.size(), 3u);
      // Tracks of the wrong shape are refused.
      ContinuousStates bad = first.x;
      bad.wave_tracks.pop_back();
      EXPECT_THROW((void)save_checkpoint(first.t, first.u, first.p, bad, first.z), InputError);
    });
  }
}

TEST(Module, FrictionAnchorsAreCarriedInTheStates) {
  // With seabed friction the grounded nodes' anchors are history: they travel with x, so a copy of
  // the states steps identically and a checkpoint continues bit for bit.
  DynamicsOptions o;
  o.time_step = 0.002;
  o.ic_max_time = 0.0;
  System s = oc3_dynamic(10);
  s.environment.friction_transverse = 1.0;
  s.environment.friction_axial = 0.5;
  s.environment.friction_static_ratio = 1.5;
  const auto model = std::make_shared<const DynamicModel>(s, o);
  Instance a(model, 5.0);
  ASSERT_EQ(a.x.friction_anchors.size(), 3u);
  ASSERT_EQ(a.x.friction_anchors[0].size(), 11u);
  const auto anchors0 = a.x.friction_anchors;
  for (int k = 0; k < 30; ++k)
    a.step();
  bool moved = false;
  for (std::size_t l = 0; l < 3; ++l) {
    for (std::size_t i = 0; i < 11; ++i)
      moved = moved || anchors0[l][i] != a.x.friction_anchors[l][i];
  }
  EXPECT_TRUE(moved) << "the surge must make grounded nodes slide";
  const auto bytes = save_checkpoint(a.t, a.u, a.p, a.x, a.z);
  Instance copy = a;
  copy.other = OtherStates{};  // nothing carried over in the scratch space
  const Instance restored(model, a.p, bytes, a.n);
  EXPECT_EQ(restored.x.friction_anchors, a.x.friction_anchors);
  for (int k = 0; k < 30; ++k) {
    a.step();
    copy.step();
  }
  EXPECT_TRUE(bitwise_equal(copy.x.x, a.x.x));
  EXPECT_TRUE(bitwise_equal(copy.y, a.y));
  // The linearization holds the anchors: it sees the friction springs of the grounded nodes.
  const Linearization lin = linearize(a.t, a.u, a.p, a.x, a.z, a.other);
  EXPECT_TRUE(lin.dXdx.allFinite());
  // Anchors of the wrong shape are refused.
  ContinuousStates bad = a.x;
  bad.friction_anchors[1].pop_back();
  Outputs y;
  EXPECT_THROW(calc_output(a.t, a.u, a.p, bad, a.z, a.other, y), InputError);
}

TEST(Module, NodeLoadsActOnNodesAndCoupledPoints) {
  DynamicsOptions o;
  o.time_step = 0.002;
  o.ic_max_time = 0.0;
  System s = oc3_dynamic(10);
  s.environment.water_density = 0.0;  // no added mass: the nodal mass is m l0
  const auto model = std::make_shared<const DynamicModel>(s, o);
  Instance a(model);
  Inputs loaded = a.u;
  loaded.node_loads.assign(3, std::vector<Vec3>(11, Vec3::Zero()));
  const Vec3 load(1000.0, -2000.0, 500.0);
  loaded.node_loads[0][10] = load;  // line 1, end B: on the coupled point
  loaded.node_loads[1][4] = load;   // line 2, interior node 4
  Outputs y;
  calc_output(a.t, loaded, a.p, a.x, a.z, a.other, y);
  EXPECT_LE((y.coupled_forces[0] - a.y.coupled_forces[0] - load).norm(), 1e-6);
  EXPECT_LE((y.coupled_forces[1] - a.y.coupled_forces[1]).norm(), 1e-9);
  ContinuousStates with, without;
  calc_continuous_state_derivative(a.t, loaded, a.p, a.x, a.z, a.other, with);
  calc_continuous_state_derivative(a.t, a.u, a.p, a.x, a.z, a.other, without);
  const auto& line = model->lines()[1];
  const Eigen::Index acc = line.offset + 3 * (line.segments - 1) + 3 * (4 - 1);
  const double node_mass = line.mass_per_length * line.segment_length;
  EXPECT_LE((with.x.segment<3>(acc) - without.x.segment<3>(acc) - load / node_mass).norm(),
            1e-9 * load.norm() / node_mass);
  // Loads of the wrong shape or non-finite are refused.
  Inputs bad = loaded;
  bad.node_loads[2].pop_back();
  EXPECT_THROW(calc_output(a.t, bad, a.p, a.x, a.z, a.other, y), InputError);
  bad = loaded;
  bad.node_loads[0][3].x() = std::nan("");
  EXPECT_THROW(calc_output(a.t, bad, a.p, a.x, a.z, a.other, y), InputError);
  // Steps take them (held at the mean of the step's ends) and checkpoints keep them.
  const Inputs inputs[2] = {loaded, loaded};
  const double times[2] = {a.t, a.t + kDt};
  ContinuousStates x = a.x;
  update_states(a.t, 0, inputs, times, a.p, x, a.z, a.other);
  const auto bytes = save_checkpoint(a.t, loaded, a.p, a.x, a.z);
  Inputs u;
  ContinuousStates xr;
  ConstraintStates z;
  OtherStates other;
  restore_checkpoint(bytes, a.p, u, xr, z, other);
  ASSERT_EQ(u.node_loads.size(), 3u);
  EXPECT_EQ(u.node_loads[1][4], load);
}

TEST(Module, RejectsInvalidArguments) {
  const auto model = oc3_model();
  Instance a(model);
  InitInput in;
  Parameters p;
  Inputs u;
  ContinuousStates x;
  ConstraintStates z;
  OtherStates other;
  Outputs y;
  InitOutput out;
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      moorsim::testing::input_error_message([&] { init(in, p, u, x, z, other, y, out); }), "null"));
  in.model = model;
  in.options.coupling_step = -1.0;
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      moorsim::testing::input_error_message([&] { init(in, p, u, x, z, other, y, out); }),
      "ModuleOptions::coupling_step must be positive"));
  // Functions on parameters that were never initialised.
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      moorsim::testing::input_error_message([&] { calc_output(0.0, a.u, p, a.x, z, other, y); }),
      "init"));
  // Wrong sizes and non-finite values.
  ContinuousStates short_x;
  short_x.x = a.x.x.head(5);
  EXPECT_TRUE(moorsim::testing::contains_pattern(moorsim::testing::input_error_message([&] {
                                                   calc_output(0.0, a.u, a.p, short_x, z, other, y);
                                                 }),
                                                 "size"));
  ContinuousStates nan_x = a.x;
  nan_x.x[3] = std::nan("");
  EXPECT_THROW(calc_output(0.0, a.u, a.p, nan_x, z, other, y), InputError);
  Inputs nan_u = a.u;
  nan_u.coupled.velocities[1].z() = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(moorsim::testing::contains_pattern(moorsim::testing::input_error_message([&] {
                                                   calc_output(0.0, nan_u, a.p, a.x, z, other, y);
                                                 }),
                                                 "coupled point 4: non-finite"));
  const Inputs inputs[1] = {nan_u};
  const double times[1] = {0.0};
  ContinuousStates kept = a.x;
  EXPECT_THROW(update_states(0.0, 0, inputs, times, a.p, kept, z, other), InputError);
  EXPECT_TRUE(bitwise_equal(kept.x, a.x.x));
  EXPECT_THROW(calc_output(std::nan(""), a.u, a.p, a.x, z, other, y), InputError);
  OutputChannel c;
  c.name = "L9N0T";
  c.object = ChannelObject::LineNode;
  c.id = 9;
  EXPECT_TRUE(moorsim::testing::contains_pattern(
      moorsim::testing::input_error_message([&] { make_parameters(model, {}, {c}); }),
      "L9N0T: no line 9"));
  StateSpaceLinearizationOptions lo;
  lo.relative_step = 0.0;
  EXPECT_EQ(moorsim::testing::input_error_message(
                [&] { (void)linearize(0.0, a.u, a.p, a.x, a.z, a.other, lo); }),
            "StateSpaceLinearizationOptions::relative_step must lie in (0, 1), got 0");
  ModuleOptions mo;
  mo.coupling_step = -0.01;
  EXPECT_EQ(moorsim::testing::input_error_message([&] { make_parameters(model, mo, {}); }),
            "ModuleOptions::coupling_step must be positive and finite, got -0.01");
}

TEST(Module, TautLineLinearizationGivesTheTransverseFrequencies) {
  testing::TautLine t;  // in vacuum
  t.segments = 50;
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  InitInput in;
  in.model = std::make_shared<const DynamicModel>(testing::taut_line_system(t), o);
  in.options.relax = false;
  Parameters p;
  Inputs u;
  ContinuousStates x;
  ConstraintStates z;
  OtherStates other;
  Outputs y;
  InitOutput out;
  init(in, p, u, x, z, other, y, out);
  // The straight equilibrium (the catenary start of a weightless line is straight up to round-off).
  for (int i = 1; i < t.segments; ++i)
    x.x.segment<3>(3 * (i - 1)) = Vec3(t.span * i / t.segments, 0.0, -100.0);
  const Linearization lin = linearize(0.0, u, p, x, z, other);
  ASSERT_EQ(lin.dXdx.rows(), 6 * (t.segments - 1));
  EXPECT_LE(lin.xdot_op.lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_EQ(lin.dXdu.cols(), 0);  // two fixed points: no inputs

  // dX/dx = [0 I; A B] (checked below). Undamped, B = 0 (no water, no internal damping), so its
  // eigenvalues are the square roots of those of A: purely imaginary when A's are real and
  // negative. A has a quarter of dX/dx's entries and an eighth of its eigen solve's work, which the
  // test code at -O0 can afford (the whole matrix took 9.2 s in Release, A takes 1.1 s).
  const Eigen::Index nq = 3 * (t.segments - 1);
  const Eigen::MatrixXd a = lin.dXdx.block(nq, 0, nq, nq);
  EXPECT_LE(lin.dXdx.block(nq, nq, nq, nq).norm(), 1e-12 * a.norm()) << "undamped: B = 0";
  const Eigen::VectorXcd eigenvalues = moorsim::testing::general_eigenvalues(a);
  std::vector<double> f;
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k) {
    const std::complex<double> mu = eigenvalues[k];  // lambda^2
    EXPECT_LE(std::abs(mu.imag()), 1e-5 * std::abs(mu)) << "undamped: purely imaginary eigenvalues";
    EXPECT_LT(mu.real(), 0.0) << "stable: purely imaginary eigenvalues";
    f.push_back(std::sqrt(std::max(-mu.real(), 0.0)) / (2.0 * std::numbers::pi));
  }
  std::sort(f.begin(), f.end());
  ASSERT_GE(f.size(), 4u);
  // eq. 1 with the stretched length between the ends and the mass per stretched length; every
  // transverse mode appears twice (in y and in z).
  const double tension = t.ea * (t.span / t.length - 1.0);
  const double mu = t.mass * t.length / t.span;
  for (int mode = 1; mode <= 2; ++mode) {
    const double expected = mode / (2.0 * t.span) * std::sqrt(tension / mu);
    for (int k = 0; k < 2; ++k) {
      const double got = f[static_cast<std::size_t>(2 * (mode - 1) + k)];
      std::printf("taut line N=%d: transverse mode %d from dX/dx %.6f Hz, eq. 1 %.6f Hz (%.3f%%)\n",
                  t.segments, mode, got, expected, 100.0 * (got / expected - 1.0));
      EXPECT_NEAR(got, expected, kFrequencyRtol * expected);
    }
  }
  // The position rows of dX/dx are [0 I]: d(position rate)/d(velocity) = I.
  EXPECT_LE((lin.dXdx.block(0, nq, nq, nq) - Eigen::MatrixXd::Identity(nq, nq)).norm(), 1e-9);
  EXPECT_LE(lin.dXdx.block(0, 0, nq, nq).norm(), 1e-9);
  EXPECT_EQ(lin.x_names[0], "line 1 node 1 position x (m)");
  EXPECT_EQ(lin.x_names[static_cast<std::size_t>(nq)], "line 1 node 1 velocity x (m/s)");
}

TEST(Module, LinearizationOfTheCoupledSystem) {
  Instance a(oc3_model(6));
  const Linearization lin = linearize(a.t, a.u, a.p, a.x, a.z, a.other);
  const auto nx = a.x.x.size();
  EXPECT_EQ(lin.dXdx.rows(), nx);
  EXPECT_EQ(lin.dXdu.cols(), 18);  // 3 coupled points x (position, velocity)
  EXPECT_EQ(lin.dYdu.rows(), lin.y_op.size());
  EXPECT_EQ(lin.u_names.size(), 18u);
  EXPECT_EQ(lin.u_names[0], "point 2 position x (m)");
  EXPECT_EQ(lin.y_names.size(), static_cast<std::size_t>(lin.y_op.size()));
  EXPECT_TRUE(bitwise_equal(lin.y_op, pack_outputs(a.y)));
  // The surge stiffness of the fairlead force on its own point: pulling the fairlead out along the
  // line increases the force pulling it back (dFx/dx < 0 for line 1, which runs along +x).
  EXPECT_LT(lin.dYdu(0, 0), 0.0);
  // The node positions in y are x's positions: dY/dx has identity entries there.
  const auto row = static_cast<Eigen::Index>(18 + 3);  // line 1 node 1 position x
  EXPECT_NEAR(lin.dYdx(row, 0), 1.0, 1e-9);
}

}  // namespace
}  // namespace moorsim::module
