// Coupled and pinned bodies and rods (issue 18): 6-DOF motion prescribed by the caller, the 6-DOF
// reaction on it, through DynamicModel and the module interface (docs/theory.md, Section 16,
// (R14), (R15)).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/module.hpp"
#include "moorsim/simulation.hpp"

namespace moorsim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Three 20-segment lines from anchors 260 m out to fairleads 8 m from the body's reference point
// (body frame, 4 m below it). `bodies` is the BODIES row ("" for none); the fairleads are points
// 1, 3, 5 with attachment `fairlead` ("Body1" or "Vessel") at `where` (their x y z columns).
std::string three_lines(const std::string& bodies, const std::string& fairlead,
                        const std::array<Vec3, 3>& where) {
  std::string text =
      "coupled body test deck\n"
      "--- LINE TYPES ---\n"
      "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n"
      "(-) (m) (kg/m) (N) (-) (N-m^2) (-) (-) (-) (-)\n"
      "chain 0.1 20.0 4.0e8 -0.8 0.0 1.2 1.0 0.2 0.1\n";
  if (!bodies.empty()) {
    text +=
        "--- BODIES ---\n"
        "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca\n"
        "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n" +
        bodies;
  }
  text +=
      "--- POINTS ---\n"
      "ID Attachment X Y Z Mass Volume CdA Ca\n"
      "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n";
  const double anchor[3][2] = {{260.0, 0.0}, {-130.0, 225.17}, {-130.0, -225.17}};
  for (int k = 0; k < 3; ++k) {
    const Vec3& w = where[static_cast<std::size_t>(k)];
    text += fmt::format("{} {} {:.17g} {:.17g} {:.17g} 0 0 0 0\n", 2 * k + 1, fairlead, w.x(),
                        w.y(), w.z());
    text += fmt::format("{} Fixed {} {} -100 0 0 0 0\n", 2 * k + 2, anchor[k][0], anchor[k][1]);
  }
  text +=
      "--- LINES ---\n"
      "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
      "(#) (name) (#) (#) (m) (-) (-)\n"
      "1 chain 2 1 280 20 -\n"
      "2 chain 4 3 280 20 -\n"
      "3 chain 6 5 280 20 -\n"
      "--- OPTIONS ---\n"
      "0.001 dtM\n"
      "100 WtrDpth\n"
      "0 TmaxIC\n"
      "RK2 tScheme\n"
      "--- OUTPUTS ---\nFairTen1\nFairTen2\nFairTen3\nAnchTen1\nEND\n";
  return text;
}

// The fairleads in the body frame.
const std::array<Vec3, 3> kFairleads = {Vec3(8.0, 0.0, -4.0), Vec3(-4.0, 6.9282, -4.0),
                                        Vec3(-4.0, -6.9282, -4.0)};

// The body's reference point and attitude at the deck's pose.
const Vec3 kBodyAt(0.0, 0.0, -6.0);
Mat3 deck_attitude() {
  // r0 p0 y0 = 3 2 10 degrees, as the BODIES row below gives them.
  const double k = std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(10.0 * k, Vec3::UnitZ()) * Eigen::AngleAxisd(2.0 * k, Vec3::UnitY()) *
          Eigen::AngleAxisd(3.0 * k, Vec3::UnitX()))
      .toRotationMatrix();
}
const std::string kCoupledBody = "1 Coupled 0 0 -6 3 2 10 0 0 0 0 0 0\n";

// The two models: fairleads on a coupled body, and the same fairleads as coupled points where the
// body puts them at the deck's pose.
struct Pair {
  Deck body, points;
};
Pair decks(const std::string& body_row = kCoupledBody) {
  std::array<Vec3, 3> world;
  for (std::size_t k = 0; k < 3; ++k)
    world[k] = kBodyAt + deck_attitude() * kFairleads[k];
  return {parse_moordyn_deck(three_lines(body_row, "Body1", kFairleads), "body.dat"),
          parse_moordyn_deck(three_lines("", "Vessel", world), "points.dat")};
}

// The fairleads' kinematics of a body moving as `m`.
CoupledKinematics points_of(const RigidMotion& m) {
  CoupledKinematics k;
  for (const Vec3& p : kFairleads) {
    const Vec3 rho = m.orientation * p;
    k.positions.push_back(m.position + rho);
    k.velocities.push_back(m.velocity + m.angular_velocity.cross(rho));
  }
  return k;
}

// The body's prescribed motion at t: a surge-heave oscillation at its deck attitude (translation
// only, so that the fairleads move linearly inside a step as coupled points do).
RigidMotion translation_at(double t) {
  const double w = 2.0 * std::numbers::pi / 4.0;
  RigidMotion m;
  m.position = kBodyAt + Vec3(3.0 * std::sin(w * t), 0.5 * std::sin(2.0 * w * t), std::sin(w * t));
  m.orientation = deck_attitude();
  m.velocity = Vec3(3.0 * w * std::cos(w * t), w * std::cos(2.0 * w * t), w * std::cos(w * t));
  return m;
}

// Relative round-off of these sums of a few hundred terms (tensions of 1e5-1e6 N, positions of
// 1e2 m): the two models form the fairleads' positions in another order.
constexpr double kRoundOff = 1e-9;

double max_tension(const DynamicState& s) {
  double t = 0.0;
  for (const auto& line : s.results().node_forces)
    t = std::max({t, line.front().norm(), line.back().norm()});
  return t;
}

TEST(CoupledBody, MovedAsItsFairleadsGivesTheirTensions) {
  const Pair p = decks();
  const DynamicModel mb(p.body.system, p.body.dynamics), mp(p.points.system, p.points.dynamics);
  ASSERT_EQ(mb.coupled_bodies().size(), 1u);
  ASSERT_EQ(mb.coupled_points().size(), 0u);
  ASSERT_EQ(mb.state_size(), mp.state_size());  // a coupled body has no states
  CoupledKinematics kb;
  kb.rigid = {translation_at(0.0)};
  kb.rigid[0].velocity.setZero();
  CoupledKinematics kp = points_of(kb.rigid[0]);
  DynamicState sb = mb.make_state(kb), sp = mp.make_state(kp);
  ASSERT_LT((sb.x - sp.x).cwiseAbs().maxCoeff(), kRoundOff * 300.0);
  const double dt = 0.02;
  double worst = 0.0;
  for (int n = 1; n <= 250; ++n) {  // 5 s
    CoupledKinematics nb;
    nb.rigid = {translation_at(n * dt)};
    mb.step(sb, nb, dt);
    mp.step(sp, points_of(nb.rigid[0]), dt);
    for (std::size_t l = 0; l < 3; ++l) {
      for (std::size_t i = 0; i < sb.results().node_forces[l].size(); ++i)
        worst = std::max(worst,
                         (sb.results().node_forces[l][i] - sp.results().node_forces[l][i]).norm());
    }
  }
  const double scale = max_tension(sp);
  std::printf(
      "coupled body vs coupled fairleads over 5 s: worst node force difference %.3g N "
      "(%.2e of %.4g N)\n",
      worst, worst / scale, scale);
  EXPECT_LT(worst, kRoundOff * scale);
  // The body was moved: the fairleads' tensions changed by far more than the difference.
  EXPECT_GT(std::abs(sb.results().node_forces[0].back().norm() - max_tension(mp.make_state(kp))),
            1e3);
}

TEST(CoupledBody, TurningBodyCarriesItsFairleadsAsPoints) {
  // One evaluation at a turning pose: the fairleads at r + R p moving at v + w x R p.
  const Pair p = decks();
  const DynamicModel mb(p.body.system, p.body.dynamics), mp(p.points.system, p.points.dynamics);
  RigidMotion m;
  m.position = kBodyAt + Vec3(2.0, -1.0, 0.5);
  m.orientation = Eigen::AngleAxisd(0.3, Vec3(0.2, -0.4, 1.0).normalized()).toRotationMatrix() *
                  deck_attitude();
  m.velocity = Vec3(0.4, 0.1, -0.2);
  m.angular_velocity = Vec3(0.05, -0.02, 0.1);
  CoupledKinematics kb;
  kb.rigid = {m};
  DynamicState sb = mb.make_state(kb), sp = mp.make_state(points_of(m));
  sp.x = sb.x;  // the same line nodes
  mb.evaluate(sb);
  mp.evaluate(sp);
  double worst = 0.0;
  for (std::size_t l = 0; l < 3; ++l) {
    for (std::size_t i = 0; i < sb.results().node_forces[l].size(); ++i)
      worst =
          std::max(worst, (sb.results().node_forces[l][i] - sp.results().node_forces[l][i]).norm());
  }
  EXPECT_LT(worst, kRoundOff * max_tension(sp));
}

// The reaction through the module: a coupled body's force is the sum of its fairleads' forces
// plus its own weight and buoyancy, its moment theirs about the reference point.
TEST(CoupledBody, ModuleReactionIsTheSumOfTheLineEnds) {
  const double mass = 2.0e4, volume = 8.0, rho = 1025.0, g = 9.80665;
  const Pair p = decks(fmt::format("1 Coupled 0 0 -6 3 2 10 {} 0 0 {} 0 0\n", mass, volume));
  const auto run = [](const Deck& d, const module::Inputs& first, auto next, module::Outputs& y) {
    module::InitInput in;
    in.model = std::make_shared<const DynamicModel>(d.system, d.dynamics);
    in.coupled = first.coupled;
    in.options.coupling_step = 0.02;
    module::Parameters par;
    module::Inputs u;
    module::ContinuousStates x;
    module::ConstraintStates z;
    module::OtherStates other;
    module::InitOutput out;
    module::init(in, par, u, x, z, other, y, out);
    for (int n = 0; n < 50; ++n) {
      const double t = n * 0.02;
      const module::Inputs ends[2] = {next(t), next(t + 0.02)};
      const double times[2] = {t, t + 0.02};
      module::update_states(t, n, ends, times, par, x, z, other);
      module::calc_output(t + 0.02, ends[1], par, x, z, other, y);
    }
  };
  const auto body_input = [](double t) {
    module::Inputs u;
    u.coupled.rigid = {translation_at(t)};
    return u;
  };
  const auto point_input = [](double t) {
    module::Inputs u;
    u.coupled = points_of(translation_at(t));
    return u;
  };
  module::Outputs yb, yp;
  run(p.body, body_input(0.0), body_input, yb);
  run(p.points, point_input(0.0), point_input, yp);
  ASSERT_EQ(yb.rigid_forces.size(), 1u);
  ASSERT_EQ(yb.coupled_forces.size(), 0u);
  Vec3 force(0.0, 0.0, (rho * volume - mass) * g), moment = Vec3::Zero();
  const RigidMotion end = translation_at(1.0);
  for (std::size_t k = 0; k < 3; ++k) {
    force += yp.coupled_forces[k];
    moment += (end.orientation * kFairleads[k]).cross(yp.coupled_forces[k]);
  }
  std::printf("coupled body reaction (%.6g, %.6g, %.6g) N, (%.6g, %.6g, %.6g) N m\n",
              yb.rigid_forces[0].x(), yb.rigid_forces[0].y(), yb.rigid_forces[0].z(),
              yb.rigid_moments[0].x(), yb.rigid_moments[0].y(), yb.rigid_moments[0].z());
  EXPECT_LT((yb.rigid_forces[0] - force).norm(), kRoundOff * force.norm());
  EXPECT_LT((yb.rigid_moments[0] - moment).norm(), kRoundOff * 10.0 * force.norm());
  EXPECT_GT(moment.norm(), 1e4);  // the lines pull off-centre: the moment is not trivially 0
}

Mat3 cross_matrix(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The module's linearization of a coupled body: the 6x6 of its load against its position and
// rotation (the line nodes held) is its fairleads' 9x9 stiffness carried to the body,
// K = T^T K_p T with the fairleads moving by dr - [rho_i]x dtheta, plus the turning lever arms'
// sum [f_i]x [rho_i]x in the moment against the rotation.
TEST(CoupledBody, LinearizedLoadIsItsFairleadsStiffnessCarriedToTheBody) {
  const Pair p = decks();
  const auto lin_of = [](const Deck& d, const CoupledKinematics& at) {
    module::InitInput in;
    in.model = std::make_shared<const DynamicModel>(d.system, d.dynamics);
    in.coupled = at;
    module::Parameters par;
    module::Inputs u;
    module::ContinuousStates x;
    module::ConstraintStates z;
    module::OtherStates other;
    module::Outputs y;
    module::InitOutput out;
    module::init(in, par, u, x, z, other, y, out);
    return std::pair{module::linearize(0.0, u, par, x, z, other), y};
  };
  CoupledKinematics kb;
  kb.rigid = {translation_at(0.0)};
  kb.rigid[0].velocity.setZero();
  const auto [lb, yb] = lin_of(p.body, kb);
  const auto [lp, yp] = lin_of(p.points, points_of(kb.rigid[0]));
  ASSERT_EQ(lb.u_names[3], "body 1 rotation x (rad)");
  ASSERT_EQ(lb.y_names[3], "body 1 moment x (N m)");
  ASSERT_EQ(lb.dYdu.cols(), 15);
  Eigen::Matrix<double, 6, 6> expected = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    const Vec3 rho_i = deck_attitude() * kFairleads[static_cast<std::size_t>(i)];
    for (int j = 0; j < 3; ++j) {
      const Vec3 rho_j = deck_attitude() * kFairleads[static_cast<std::size_t>(j)];
      const Mat3 kij = lp.dYdu.block<3, 3>(3 * i, 3 * j);  // force on i against position of j
      expected.block<3, 3>(0, 0) += kij;
      expected.block<3, 3>(0, 3) -= kij * cross_matrix(rho_j);
      expected.block<3, 3>(3, 0) += cross_matrix(rho_i) * kij;
      expected.block<3, 3>(3, 3) -= cross_matrix(rho_i) * kij * cross_matrix(rho_j);
    }
    expected.block<3, 3>(3, 3) +=
        cross_matrix(yp.coupled_forces[static_cast<std::size_t>(i)]) * cross_matrix(rho_i);
  }
  const Eigen::Matrix<double, 6, 6> body = lb.dYdu.block<6, 6>(0, 0);
  const double scale = expected.cwiseAbs().maxCoeff();
  std::cout << "coupled body 6x6 from the module:\n" << body << "\n";
  // Central differences of step 1e-6 of two parametrizations that agree to second order: their
  // truncation errors are of order h^2 times the third derivatives, and the round-off of forces of
  // 1e5 N over 2e-6 m about 1e-5 N/m; 1e-6 of the largest entry (a few 1e5) covers both.
  EXPECT_LT((body - expected).cwiseAbs().maxCoeff(), 1e-6 * scale) << "expected:\n"
                                                                   << expected << "\ndifference:\n"
                                                                   << body - expected;
  EXPECT_GT(std::abs(body(3, 3)), 1e5);  // a real stiffness, not zeros on both sides
}

// A pinned body (its rotation a state) moved through the module: a checkpoint restored into a new
// instance continues bit for bit, and so does a copy of the states.
TEST(CoupledBody, PinnedBodyCheckpointContinuesBitIdentically) {
  const Pair p = decks("1 CoupledPinned 0 0 -6 3 2 10 2e4 0|0|-1 1e5 8 0 0\n");
  const auto model = std::make_shared<const DynamicModel>(p.body.system, p.body.dynamics);
  ASSERT_EQ(model->state_size(), 3 * 6 * 19 + 7);  // the lines' nodes, then q and omega
  const double dt = 0.02;
  struct Instance {
    module::Parameters par;
    module::Inputs u;
    module::ContinuousStates x;
    module::ConstraintStates z;
    module::OtherStates other;
    module::Outputs y;
  };
  const auto input = [](double t) {
    module::Inputs u;
    u.coupled.rigid = {translation_at(t)};
    const double w = 2.0 * std::numbers::pi / 4.0;  // the pin's acceleration, translation_at's
    u.coupled.rigid[0].acceleration =
        Vec3(-3.0 * w * w * std::sin(w * t), -2.0 * w * w * std::sin(2.0 * w * t),
             -w * w * std::sin(w * t));
    return u;
  };
  const auto step = [&](Instance& i, int n) {
    const double t = n * dt;
    const module::Inputs ends[2] = {input(t), input(t + dt)};
    const double times[2] = {t, t + dt};
    module::update_states(t, n, ends, times, i.par, i.x, i.z, i.other);
    module::calc_output(t + dt, ends[1], i.par, i.x, i.z, i.other, i.y);
  };
  Instance a;
  module::InitInput in;
  in.model = model;
  in.coupled = input(0.0).coupled;
  in.options.coupling_step = dt;
  module::InitOutput out;
  module::init(in, a.par, a.u, a.x, a.z, a.other, a.y, out);
  for (int n = 0; n < 25; ++n)
    step(a, n);
  const std::vector<std::uint8_t> bytes =
      module::save_checkpoint(25 * dt, input(25 * dt), a.par, a.x, a.z);
  Instance copy = a;
  copy.other = module::OtherStates{};
  for (int n = 25; n < 50; ++n) {
    step(a, n);
    step(copy, n);
  }
  Instance b;
  b.par = module::make_parameters(model, in.options);
  EXPECT_EQ(module::restore_checkpoint(bytes, b.par, b.u, b.x, b.z, b.other), 25 * dt);
  ASSERT_EQ(b.u.coupled.rigid.size(), 1u);
  EXPECT_EQ(b.u.coupled.rigid[0].acceleration, input(25 * dt).coupled.rigid[0].acceleration);
  for (int n = 25; n < 50; ++n)
    step(b, n);
  EXPECT_EQ(std::memcmp(b.x.x.data(), a.x.x.data(), sizeof(double) * a.x.x.size()), 0);
  EXPECT_EQ(std::memcmp(copy.x.x.data(), a.x.x.data(), sizeof(double) * a.x.x.size()), 0);
  EXPECT_EQ(b.y.rigid_forces[0], a.y.rigid_forces[0]);
  // The pinned body turned (its quaternion left the deck's) and the pin carries no moment.
  const Eigen::Quaterniond q0(deck_attitude());
  EXPECT_GT(std::abs(a.x.x[3 * 6 * 19] - q0.w()) + std::abs(a.x.x[3 * 6 * 19 + 1] - q0.x()), 1e-6);
  EXPECT_EQ(a.y.rigid_moments[0], Vec3::Zero());
}

// The MoorDyn driver's InputsMode 1 columns: 6 per coupled body (x y z roll pitch yaw in rad)
// before the points' 3. The body's deck moved by its columns gives the tensions of the points'
// deck moved by theirs (the fairleads at r + R p): the driver's smoothing is linear, so the two
// differ by round-off only.
TEST(CoupledBody, DriverReadsSixColumnsPerCoupledBody) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "moorsim_coupled_body_driver";
  fs::create_directories(dir);
  const double k = std::numbers::pi / 180.0;
  std::ofstream(dir / "body.dat") << three_lines(kCoupledBody, "Body1", kFairleads);
  std::array<Vec3, 3> world;
  for (std::size_t j = 0; j < 3; ++j)
    world[j] = kBodyAt + deck_attitude() * kFairleads[j];
  std::ofstream(dir / "points.dat") << three_lines("", "Vessel", world);
  std::ofstream body_motion(dir / "body_motion.dat"), point_motion(dir / "point_motion.dat");
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.05 * i;
    const RigidMotion m = translation_at(t);
    body_motion << fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", t,
                               m.position.x(), m.position.y(), m.position.z(), 3.0 * k, 2.0 * k,
                               10.0 * k);
    point_motion << fmt::format("{:.17g}", t);
    for (const Vec3& q : points_of(m).positions)
      point_motion << fmt::format(" {:.17g} {:.17g} {:.17g}", q.x(), q.y(), q.z());
    point_motion << "\n";
  }
  body_motion.close();
  point_motion.close();
  const auto run = [&](const std::string& deck, const std::string& motion) {
    const std::string driver = (dir / (deck + ".inp")).string();
    std::ofstream(driver) << "coupled body driver\n---\n9.80665 Gravity\n1025.0 rhoW\n100 WtrDpth\n"
                          << "---\n\"" << (dir / (deck + ".dat")).string() << "\" MDInputFile\n\""
                          << (dir / deck).string() << "\" OutRootName\n2.0 TMax\n0.02 dtC\n"
                          << "1 InputsMode\n\"" << (dir / motion).string()
                          << "\" InputsFile\n0 NumTurbines\n--- Initial Positions ---\n"
                          << "ref_X ref_Y surge sway heave roll pitch yaw\n"
                          << "(m) (m) (m) (m) (m) (deg) (deg) (deg)\n0 0 0 0 0 0 0 0\nEND\n";
    return run_driver(driver, RunSettings{});
  };
  const SimulationResult rb = run("body", "body_motion.dat");
  const SimulationResult rp = run("points", "point_motion.dat");
  ASSERT_EQ(rb.values.rows(), rp.values.rows());
  ASSERT_EQ(rb.names, rp.names);
  ASSERT_GT(rb.values.rows(), 90);
  const double scale = rp.values.cwiseAbs().maxCoeff();
  const double worst = (rb.values - rp.values).cwiseAbs().maxCoeff();
  std::printf("driver, coupled body against coupled points: %zu channels, worst %.3g (of %.4g)\n",
              rb.names.size(), worst, scale);
  EXPECT_LT(worst, kRoundOff * scale);
  // The motion moved the lines: the tensions changed along the run.
  EXPECT_GT((rp.values.row(rp.values.rows() - 1) - rp.values.row(0)).cwiseAbs().maxCoeff(), 1e3);
  // Too few columns: the message counts them by kind.
  std::ofstream(dir / "short.dat") << "0 0 0 -6\n1 0 0 -6\n";
  try {
    run("body", "short.dat");
    ADD_FAILURE() << "3 columns for a coupled body were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 6 columns per coupled body and rod, then 3 per "
                                         "coupled point, after the time (1 bodies, 0 rods, 0 "
                                         "points: 6 columns), found 3"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(CoupledBody, BadMotionsAreInputErrors) {
  const Pair p = decks();
  const DynamicModel mb(p.body.system, p.body.dynamics);
  DynamicState s = mb.make_state({});  // no motion given: the deck's pose
  EXPECT_LT((s.results().bodies[0].position - kBodyAt).norm(), 1e-12);
  CoupledKinematics bad;
  bad.rigid = {translation_at(0.0)};
  bad.rigid[0].orientation(0, 0) = 2.0;
  try {
    mb.step(s, bad, 0.01);
    ADD_FAILURE() << "a non-rotation was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coupled body 1: the orientation is not a rotation"),
              std::string::npos)
        << e.what();
  }
  CoupledKinematics two;
  two.rigid.resize(2);
  try {
    mb.make_state(two);
    ADD_FAILURE() << "two motions for one body were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("for 2 bodies and rods given, the system has 1"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace moorsim
