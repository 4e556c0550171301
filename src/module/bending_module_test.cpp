// The module interface with bending stiffness: constraint states z (the spline coefficients of eq.
// 34), the root bending moment (eq. 33), the moment a clamped end passes to its vessel point, and
// the vessel orientation that turns such an end (in steps, checkpoints and linearization).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "moorsim/error.hpp"
#include "moorsim/module.hpp"
#include "support/errors.hpp"
#include "support/pattern.hpp"

namespace moorsim::module {
namespace {

using Vec3 = Eigen::Vector3d;

// A 60 m vertical riser (EI 2e5 N m^2) from an anchor clamped upward on the seabed (end A) to a
// vessel point (end B, pinned or clamped vertically), the vessel offset 3 m in surge; `change`
// edits the system and the options before the model is built.
std::shared_ptr<const DynamicModel> riser(
    bool clamp_top, const std::function<void(System&, DynamicsOptions&)>& change = {}) {
  System s;
  s.environment.depth = 60.0;
  LineType t;
  t.name = "riser";
  t.diameter = 0.3;
  t.mass_per_length = 120.0;
  t.axial_stiffness = 2e9;
  t.internal_damping = -0.5;
  t.drag_normal = 1.2;
  t.added_mass_normal = 1.0;
  t.bending_stiffness = 2e5;
  s.line_types.push_back(t);
  Point a;
  a.id = 1;
  a.position = {0, 0, -60};
  Point b;
  b.id = 2;
  b.kind = PointKind::Vessel;
  b.position = {0, 0, -1};
  s.points = {a, b};
  Line l;
  l.id = 1;
  l.unstretched_length = 58.9;
  l.anchor = 0;
  l.fairlead = 1;
  l.segments = 30;
  l.end_a.condition = EndCondition::Clamped;
  l.end_a.direction = Vec3::UnitZ();
  if (clamp_top) {
    l.end_b.condition = EndCondition::Clamped;
    l.end_b.direction = Vec3::UnitZ();
  }
  s.lines.push_back(l);
  DynamicsOptions o;
  o.time_step = 2e-4;
  o.initial_condition = InitialCondition::Static;
  if (change) change(s, o);
  return std::make_shared<const DynamicModel>(s, o);
}

struct Riser {
  Parameters p;
  Inputs u;
  ContinuousStates x;
  ConstraintStates z;
  OtherStates other;
  Outputs y;
  InitOutput info;
  /// The vessel offset 3 m in surge and rolled by `roll` (rad) about its reference point.
  explicit Riser(bool clamp_top, double roll = 0.0) {
    InitInput in;
    in.model = riser(clamp_top);
    Pose pose;
    pose.translation.x() = 3.0;
    pose.rotation.x() = roll;
    in.coupled = in.model->vessel_kinematics(pose);
    in.options.coupling_step = 0.01;
    init(in, p, u, x, z, other, y, info);
  }
  /// One coupling step with the inputs held.
  void step(double t) {
    const Inputs inputs[] = {u, u};
    const double times[] = {t, t + p.options.coupling_step};
    update_states(t, 0, inputs, times, p, x, z, other);
    calc_output(t + p.options.coupling_step, u, p, x, z, other, y);
  }
};

Eigen::Matrix3d rotation(double angle, const Vec3& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

bool bitwise_equal(const Outputs& a, const Outputs& b) {
  const Eigen::VectorXd fa = pack_outputs(a), fb = pack_outputs(b);
  return fa.size() == fb.size() &&
         std::memcmp(fa.data(), fb.data(), sizeof(double) * static_cast<std::size_t>(fa.size())) ==
             0;
}

void expect_spline_through_nodes(const ConstraintStates& z, const Outputs& y) {
  ASSERT_EQ(z.splines.size(), 1u);
  const auto& r = y.node_positions[0];
  ASSERT_EQ(z.splines[0].size(), r.size() - 1);
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const SplineElement& e = z.splines[0][i];
    const double h = (r[i + 1] - r[i]).norm();
    EXPECT_LT((e.a - r[i]).norm(), 1e-12);
    EXPECT_LT((e.a + e.b * h + e.c * h * h + e.d * h * h * h - r[i + 1]).norm(), 1e-9) << i;
  }
}

TEST(ModuleBending, ConstraintStatesAreTheSplineThroughTheNodes) {
  Riser m(true);
  EXPECT_TRUE(m.info.initial.converged()) << m.info.initial.message;
  expect_spline_through_nodes(m.z, m.y);
  // A step returns z at the new time, consistent with the new x.
  const Inputs u1 = m.u;
  const Inputs inputs[] = {m.u, u1};
  const double times[] = {0.0, 0.01};
  update_states(0.0, 0, inputs, times, m.p, m.x, m.z, m.other);
  calc_output(0.01, u1, m.p, m.x, m.z, m.other, m.y);
  expect_spline_through_nodes(m.z, m.y);
}

TEST(ModuleBending, ClampedEndsPassTheirMomentToThePoint) {
  const Riser clamped(true), pinned(false);
  // The offset riser bends at both clamped ends; the root moment is eq. 33's output.
  const double root = clamped.y.root_moments[0].norm();
  EXPECT_GT(root, 100.0);
  EXPECT_LT(std::abs(clamped.y.root_moments[0].dot(Vec3::UnitZ())), 1e-9 * root);
  ASSERT_EQ(clamped.y.coupled_moments.size(), 1u);
  const Vec3 top = clamped.y.coupled_moments[0];
  EXPECT_GT(top.norm(), 100.0);
  EXPECT_EQ(top, -clamped.other.work.results().node_moments[0].back());
  // Offset in +x: the riser leans toward +x, and the moment turns the vessel about y.
  EXPECT_GT(std::abs(top.y()), 0.99 * top.norm());
  // A pinned top carries none.
  EXPECT_EQ(pinned.y.coupled_moments[0].norm(), 0.0);
  EXPECT_GT(pinned.y.root_moments[0].norm(), 100.0);
}

TEST(ModuleBending, TheVesselOrientationTurnsAClampedVesselEnd) {
  Riser m(true);
  const Outputs upright = m.y;
  // A yaw about the vertical clamp direction changes nothing (R z = z exactly).
  Inputs yawed = m.u;
  yawed.coupled.orientations = {rotation(0.7, Vec3::UnitZ())};
  Outputs y;
  calc_output(0.0, yawed, m.p, m.x, m.z, m.other, y);
  EXPECT_TRUE(bitwise_equal(y, upright));
  // A roll tilts the top clamp about x: the moment on the vessel about x grows with it, the nodes
  // stay where the states put them.
  Inputs rolled = m.u;
  rolled.coupled.orientations = {rotation(0.1, Vec3::UnitX())};
  calc_output(0.0, rolled, m.p, m.x, m.z, m.other, y);
  EXPECT_EQ(y.node_positions, upright.node_positions);
  EXPECT_GT(std::abs(y.coupled_moments[0].x() - upright.coupled_moments[0].x()), 1e3);
  // No orientations is no rotation.
  Inputs none = m.u;
  none.coupled.orientations.clear();
  calc_output(0.0, none, m.p, m.x, m.z, m.other, y);
  EXPECT_TRUE(bitwise_equal(y, upright));
}

TEST(ModuleBending, InitAndStepsFollowTheOrientation) {
  Riser upright(true), rolled(true, 0.1);
  ASSERT_EQ(rolled.u.coupled.orientations.size(), 1u);
  EXPECT_TRUE(rolled.info.initial.converged()) << rolled.info.initial.message;
  for (int k = 0; k < 5; ++k) {
    upright.step(0.01 * k);
    rolled.step(0.01 * k);
  }
  // The rolled clamp bends the top of the riser: the node below the top moves, and the moment on
  // the vessel gains an x component (the upright riser, offset in x, has none).
  const auto& r_up = upright.y.node_positions[0];
  const auto& r_roll = rolled.y.node_positions[0];
  EXPECT_GT((r_roll[r_roll.size() - 2] - r_up[r_up.size() - 2]).norm(), 1e-4);
  EXPECT_LT(std::abs(upright.y.coupled_moments[0].x()), 1e-6 * upright.y.coupled_moments[0].norm());
  EXPECT_GT(std::abs(rolled.y.coupled_moments[0].x()), 1e3);
}

TEST(ModuleBending, AStepDependsOnlyOnItsArgumentsWhenTheOrientationChanges) {
  // The other states last evaluated at the same x, t and positions but another orientation must
  // not lend the step their derivative: the step equals one from fresh other states.
  Riser m(true, 0.1);
  Inputs turned = m.u;
  turned.coupled.orientations = {rotation(0.2, Vec3(0, 1, 1))};
  const Inputs inputs[] = {turned, turned};
  const double times[] = {0.0, 0.01};
  ContinuousStates x_reused = m.x, x_fresh = m.x;
  ConstraintStates z = m.z;
  update_states(0.0, 0, inputs, times, m.p, x_reused, z, m.other);  // m.other: evaluated at 0.1
  OtherStates fresh;
  update_states(0.0, 0, inputs, times, m.p, x_fresh, z, fresh);
  EXPECT_EQ(x_reused.x, x_fresh.x);
  // And back: other states evaluated with `turned` do not lend it to a step with no orientation.
  Inputs plain = m.u;
  plain.coupled.orientations.clear();
  Outputs y;
  calc_output(0.0, turned, m.p, m.x, m.z, m.other, y);
  const Inputs back[] = {plain, plain};
  x_reused = m.x;
  x_fresh = m.x;
  update_states(0.0, 0, back, times, m.p, x_reused, z, m.other);
  OtherStates fresh_again;
  update_states(0.0, 0, back, times, m.p, x_fresh, z, fresh_again);
  EXPECT_EQ(x_reused.x, x_fresh.x);
}

TEST(ModuleBending, CheckpointsKeepTheOrientation) {
  Riser straight(true, 0.1), first(true, 0.1);
  for (int k = 0; k < 6; ++k)
    straight.step(0.01 * k);
  for (int k = 0; k < 3; ++k)
    first.step(0.01 * k);
  const std::vector<std::uint8_t> bytes = save_checkpoint(0.03, first.u, first.p, first.x, first.z);
  EXPECT_EQ(read_checkpoint_info(bytes).version, kCheckpointVersion);
  Riser second(true);  // another instance, unrotated until the restore
  const double t = restore_checkpoint(bytes, second.p, second.u, second.x, second.z, second.other);
  ASSERT_EQ(second.u.coupled.orientations.size(), 1u);
  EXPECT_EQ(second.u.coupled.orientations[0], first.u.coupled.orientations[0]);
  for (int k = 3; k < 6; ++k)
    second.step(t + 0.01 * (k - 3));
  EXPECT_TRUE(bitwise_equal(second.y, straight.y));
}

// Checkpoint bytes `body` (everything before the checksum) with their checksum appended.
std::vector<std::uint8_t> sealed(std::vector<std::uint8_t> body) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // 64-bit FNV-1a, as checkpoint.cpp
  for (const std::uint8_t b : body) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  for (int k = 0; k < 8; ++k)
    body.push_back(static_cast<std::uint8_t>((h >> (8 * k)) & 0xffu));
  return body;
}

// `bytes` (a sealed checkpoint) with byte `at` set to `value`, sealed again.
std::vector<std::uint8_t> edited(std::vector<std::uint8_t> bytes, std::size_t at,
                                 std::uint8_t value) {
  bytes.resize(bytes.size() - 8);
  bytes[at] = value;
  return sealed(std::move(bytes));
}

TEST(ModuleBending, OlderAndNewerCheckpointFormatsAreRefused) {
  Riser m(true);
  const std::vector<std::uint8_t> bytes = save_checkpoint(0.0, m.u, m.p, m.x, m.z);
  ASSERT_EQ(kCheckpointVersion, 8u);
  // Versions 2 and 3 identified the model by a hash that missed fields (moorsim issue 16).
  for (const std::uint8_t version : {2, 3}) {
    // The version is the low byte of the u32 after the 8 magic bytes.
    const std::string message = moorsim::testing::input_error_message(
        [&] { (void)read_checkpoint_info(edited(bytes, 8, version)); });
    EXPECT_TRUE(moorsim::testing::contains_pattern(
        message, fmt::format("checkpoint format version {} is not supported: it identifies the "
                             "model by a hash that missed some of its fields",
                             version)))
        << message;
  }
  for (const std::uint8_t version : {1, 9}) {
    EXPECT_EQ(moorsim::testing::input_error_message(
                  [&] { (void)read_checkpoint_info(edited(bytes, 8, version)); }),
              fmt::format("checkpoint format version {} is not supported (this reads 8)", version));
  }
  // Older versions, made from this one: 7 without the wave tracks (a u64 count, 0 here, just before
  // the description's u64 length), 6 also without the bodies' and rods' motions (a u64 count, 0,
  // before it), 5 also without the failure events' u64 count (0, before that), 4 also without the
  // GenAlpha history's flag (0, before that): all restore, without tracks, motions or failures and
  // with an empty history.
  // The offset of the description's u64 length (the u64 that counts the bytes after it).
  const auto length_at = [](const std::vector<std::uint8_t>& v) {
    for (std::size_t k = v.size() - 8; k > 8; --k) {
      std::uint64_t length = 0;
      for (int b = 0; b < 8; ++b)
        length |= static_cast<std::uint64_t>(v[k + static_cast<std::size_t>(b)]) << (8 * b);
      if (length == v.size() - k - 8) return k;
    }
    return std::size_t{0};
  };
  // `older` without the `n` zero bytes before the description's length, as version `version`.
  const auto drop = [&](std::vector<std::uint8_t> older, std::size_t n, std::uint8_t version) {
    const std::size_t at = length_at(older);
    EXPECT_GT(at, 8u + n);
    for (std::size_t b = at - n; b < at; ++b)
      EXPECT_EQ(older[b], 0u);
    older.erase(older.begin() + static_cast<std::ptrdiff_t>(at - n),
                older.begin() + static_cast<std::ptrdiff_t>(at));
    older[8] = version;
    return older;
  };
  const std::vector<std::uint8_t> v7 = drop({bytes.begin(), bytes.end() - 8}, 8, 7);
  const std::vector<std::uint8_t> v6 = drop(v7, 8, 6);
  const std::vector<std::uint8_t> v5 = drop(v6, 8, 5);
  const std::vector<std::uint8_t> v4 = drop(v5, 1, 4);
  for (const std::vector<std::uint8_t>* older : {&v7, &v6, &v5, &v4}) {
    Inputs u;
    ContinuousStates x;
    ConstraintStates z;
    OtherStates other;
    EXPECT_EQ(restore_checkpoint(sealed(*older), m.p, u, x, z, other), 0.0) << int((*older)[8]);
    EXPECT_EQ(x.x, m.x.x);
    EXPECT_TRUE(x.genalpha.empty());
    EXPECT_TRUE(x.failures.empty());
    EXPECT_TRUE(u.coupled.rigid.empty());
    EXPECT_TRUE(x.wave_tracks.empty());
  }
  // The model description is the identity's source: an edited one (the last byte of the options'
  // last record) is corrupt, even resealed.
  EXPECT_EQ(moorsim::testing::input_error_message(
                [&] { (void)read_checkpoint_info(edited(bytes, bytes.size() - 9, 0x55)); }),
            "checkpoint is corrupt: its model identity is not that of its description");
  std::vector<std::uint8_t> cut = bytes;
  cut.erase(cut.end() - 12, cut.end());
  EXPECT_THROW((void)read_checkpoint_info(sealed(cut)), InputError);
}

// Models that differ from the riser in one setting that changes its motion and that the model
// identity once missed (moorsim issue 16): each has another identity, and a checkpoint of the
// riser is refused by it with a message naming the setting.
TEST(ModuleBending, CheckpointsRefuseAModelThatDiffersInOneSetting) {
  struct Case {
    std::function<void(System&, DynamicsOptions&)> change;
    const char* message;
  };
  const Case cases[] = {
      {[](System&, DynamicsOptions& o) { o.bending = false; },
       "options.bending is on in the checkpoint, off in this model"},
      {[](System&, DynamicsOptions& o) { o.rho_infinity = 0.9; },
       "options.rho_infinity is 0.5 in the checkpoint, 0.9 in this model"},
      {[](System&, DynamicsOptions& o) { o.auto_time_step = true; },
       "options.auto_time_step is off in the checkpoint, on in this model"},
      {[](System& s, DynamicsOptions&) { s.lines[0].end_b.condition = EndCondition::Pinned; },
       "lines[0].end_b.condition is Clamped in the checkpoint, Pinned in this model"},
  };
  Riser m(true);
  m.step(0.0);
  const std::vector<std::uint8_t> bytes = save_checkpoint(0.01, m.u, m.p, m.x, m.z);
  for (const Case& c : cases) {
    const Parameters other = make_parameters(riser(true, c.change), m.p.options);
    EXPECT_NE(other.model_identity, m.p.model_identity) << c.message;
    Inputs u;
    ContinuousStates x;
    ConstraintStates z;
    OtherStates o;
    try {
      (void)restore_checkpoint(bytes, other, u, x, z, o);
      ADD_FAILURE() << "restored into the model where " << c.message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("written for another model: ") + c.message),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(ModuleBending, LinearizationHoldsTheOrientation) {
  Riser m(true, 0.1);
  const Linearization lin = linearize(0.0, m.u, m.p, m.x, m.z, m.other);
  // The column of dY/du for the vessel point's x position, by hand with the orientation kept.
  const double h = 1e-6 * std::max(1.0, std::abs(m.u.coupled.positions[0].x()));
  Inputs plus = m.u, minus = m.u;
  plus.coupled.positions[0].x() += h;
  minus.coupled.positions[0].x() -= h;
  const double width = plus.coupled.positions[0].x() - minus.coupled.positions[0].x();
  Outputs yp, ym;
  calc_output(0.0, plus, m.p, m.x, m.z, m.other, yp);
  calc_output(0.0, minus, m.p, m.x, m.z, m.other, ym);
  const Eigen::VectorXd column = (pack_outputs(yp) - pack_outputs(ym)) / width;
  EXPECT_LE((lin.dYdu.col(0) - column).cwiseAbs().maxCoeff(), 1e-9 * column.cwiseAbs().maxCoeff());
  // The moment rows (after the 3 force rows) on their own scale.
  const Eigen::Vector3d moment_rows = column.segment<3>(3);
  EXPECT_LE((lin.dYdu.col(0).segment<3>(3) - moment_rows).cwiseAbs().maxCoeff(),
            1e-9 * moment_rows.cwiseAbs().maxCoeff());
}

std::string input_error(const Riser& m, const std::vector<Eigen::Matrix3d>& orientations) {
  Inputs u = m.u;
  u.coupled.orientations = orientations;
  Outputs y;
  OtherStates other = m.other;
  try {
    calc_output(0.0, u, m.p, m.x, m.z, other, y);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModuleBending, OrientationsThatAreNotRotationsAreRefused) {
  const Riser m(true);
  const Eigen::Matrix3d r = rotation(0.3, Vec3(1, 2, 3));
  EXPECT_EQ(input_error(m, {r}), "");
  EXPECT_EQ(input_error(m, {r, r}),
            "input at t = 0: orientations for 2 coupled points given, the system has 1");
  Eigen::Matrix3d nan = r;
  nan(1, 2) = std::nan("");
  EXPECT_EQ(input_error(m, {nan}),
            "input at t = 0: coupled point 2: the orientation is not a rotation: it is not finite");
  EXPECT_TRUE(moorsim::testing::matches_pattern(
      input_error(m, {1.1 * r}),
      R"(input at t = 0: coupled point 2: the orientation is not a rotation: R\^T R differs from )"
      R"(the identity by 0\.21 \(tolerance 1e-06\))"))
      << input_error(m, {1.1 * r});
  const Eigen::Matrix3d mirror = -r;
  EXPECT_TRUE(moorsim::testing::contains_pattern(input_error(m, {mirror}),
                                                 "determinant is -1, not \\+1 \\(a reflection\\)"))
      << input_error(m, {mirror});
  // Within the tolerance is accepted (single-precision rotations, for one).
  EXPECT_EQ(input_error(m, {r.cast<float>().cast<double>()}), "");
  std::string why;
  EXPECT_FALSE(is_rotation(Eigen::Matrix3d::Identity() * (1.0 + 2e-6), &why));
  EXPECT_TRUE(is_rotation(Eigen::Matrix3d::Identity() * (1.0 + 2e-7)));
}

}  // namespace
}  // namespace moorsim::module
