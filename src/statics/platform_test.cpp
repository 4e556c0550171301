// The quasi-static platform equilibrium (moorsim/platform.hpp) against solutions written here: the
// OC3-Hywind spar on its three lines under rotor thrust against Newton on the 6-DOF balance built
// from the single-line catenary solver, and a body hanging on two lines against the closed-form
// elastic catenary.
#include "moorsim/platform.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "moorsim/catenary.hpp"
#include "support/errors.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

using std::numbers::pi;
using testing::input_error_message;

// The OC3-Hywind spar (Jonkman 2010, "Definition of the Floating System for Phase IV of OC3",
// NREL/TP-500-47535, Tables 2-1 and 3-1, and the NREL 5-MW turbine of NREL/TP-500-38060): platform
// 7 466 330 kg with its centre of mass 89.9155 m below the still-water line, tower 249 718 kg at
// 43.4 m above it, rotor and nacelle 350 000 kg lumped at the 90 m hub height. Hull: 6.5 m diameter
// from the waterline to 4 m draft, a taper to 9.4 m at 12 m draft, 9.4 m down to 120 m draft
// (displaced volume 8029.21 m^3 in the definition). The reference point is on the centreline at
// the still-water line, the frame of the examples/oc3 deck's fairleads.
constexpr double kHubHeight = 90.0;

struct Spar {
  RigidBody body;
  double volume_from_geometry = 0.0;
};

Spar oc3_spar() {
  Spar s;
  const double m_platform = 7466330.0, m_tower = 249718.0, m_rna = 350000.0;
  s.body.mass = m_platform + m_tower + m_rna;
  s.body.center_of_gravity = {
      0.0, 0.0, (m_platform * -89.9155 + m_tower * 43.4 + m_rna * kHubHeight) / s.body.mass};
  // Volume and centre of buoyancy of the hull: cylinder, frustum, cylinder.
  const double d1 = 6.5, d2 = 9.4;
  const double v1 = pi * d1 * d1 / 4.0 * 4.0;
  const double v2 = pi * 8.0 / 12.0 * (d1 * d1 + d1 * d2 + d2 * d2);
  const double v3 = pi * d2 * d2 / 4.0 * 108.0;
  // Centroid of the frustum below its top (radii a at the top, b at the bottom, height h):
  // h (a^2 + 2 a b + 3 b^2) / (4 (a^2 + a b + b^2)).
  const double a = d1 / 2, b = d2 / 2;
  const double z2 = -4.0 - 8.0 * (a * a + 2 * a * b + 3 * b * b) / (4 * (a * a + a * b + b * b));
  s.volume_from_geometry = v1 + v2 + v3;
  s.body.volume = s.volume_from_geometry;
  s.body.center_of_buoyancy = {0.0, 0.0,
                               (v1 * -2.0 + v2 * z2 + v3 * -66.0) / s.volume_from_geometry};
  s.body.waterplane_area = pi * d1 * d1 / 4.0;
  const double i_wp = pi * std::pow(d1, 4) / 64.0;
  s.body.waterplane_second_moments = {i_wp, i_wp, 0.0};
  return s;
}

Vector6d thrust_load(double thrust) {
  Vector6d l = Vector6d::Zero();
  l[0] = thrust;
  l[4] = thrust * kHubHeight;  // (0, 0, h) x (F, 0, 0) = (0, F h, 0)
  return l;
}

Eigen::Matrix3d rotation(const Vector6d& q) {
  return (Eigen::AngleAxisd(q[5], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// --- The independent solution: every line by solve_catenary, the spar's loads written out -------

struct Balance {
  Vector6d net = Vector6d::Zero();
  std::vector<double> fairlead_tension;
  bool ok = true;
};

// Net load on an axisymmetric floating body (no waterplane first moments or Ixy) at the pose
// vector q = (x, y, z, roll, pitch, yaw), R = Rz Ry Rx, each line solved alone.
Balance balance(const System& s, const RigidBody& body, const Vector6d& ext, const Vector6d& q) {
  const Environment& env = s.environment;
  const Eigen::Matrix3d r = rotation(q);
  const Eigen::Vector3d t = q.head<3>();
  Balance out;
  out.net = ext;
  for (const Line& line : s.lines) {
    const Eigen::Vector3d anchor = s.points[static_cast<std::size_t>(line.anchor)].position;
    const Eigen::Vector3d arm = r * s.points[static_cast<std::size_t>(line.fairlead)].position;
    const Eigen::Vector3d fair = t + arm;
    const Eigen::Vector2d dxy = (fair - anchor).head<2>();
    const LineType& type = s.line_types[static_cast<std::size_t>(line.type)];
    CatenaryProblem p;
    p.horizontal_span = dxy.norm();
    p.vertical_span = fair.z() - anchor.z();
    p.unstretched_length = line.unstretched_length;
    p.axial_stiffness = type.axial_stiffness;
    p.weight_per_length = type.submerged_weight_per_length(env);
    p.seabed_friction = type.seabed_friction;
    p.seabed_clearance = anchor.z() + env.depth;
    const CatenarySolution c = solve_catenary(p);
    out.ok = out.ok && c.converged();
    const Eigen::Vector2d u = dxy / dxy.norm();
    const Eigen::Vector3d f(c.force_on_b.x() * u.x(), c.force_on_b.x() * u.y(), c.force_on_b.y());
    out.net.head<3>() += f;
    out.net.tail<3>() += arm.cross(f);
    out.fairlead_tension.push_back(f.norm());
  }
  const double rho_g = env.water_density * env.gravity;
  const Eigen::Vector3d weight(0.0, 0.0, -body.mass * env.gravity);
  const Eigen::Vector3d buoyancy(0.0, 0.0, rho_g * body.volume);
  out.net.head<3>() += weight + buoyancy;
  out.net.tail<3>() +=
      (r * body.center_of_gravity).cross(weight) + (r * body.center_of_buoyancy).cross(buoyancy);
  out.net[2] -= rho_g * body.waterplane_area * q[2];
  out.net[3] -= rho_g * body.waterplane_second_moments.x() * q[3];
  out.net[4] -= rho_g * body.waterplane_second_moments.y() * q[4];
  return out;
}

// Newton on balance() over q with a central-difference Jacobian, each step clipped to 2 m and
// 0.02 rad.
Vector6d independent_equilibrium(const System& s, const RigidBody& body, const Vector6d& ext) {
  Vector6d q = Vector6d::Zero();
  for (int it = 0; it < 200; ++it) {
    const Vector6d g = balance(s, body, ext, q).net;
    if (g.head<3>().cwiseAbs().maxCoeff() < 1e-5 && g.tail<3>().cwiseAbs().maxCoeff() < 1e-4) {
      return q;
    }
    Matrix6d j;
    for (int c = 0; c < 6; ++c) {
      const double h = c < 3 ? 1e-4 : 1e-6;
      Vector6d qp = q, qm = q;
      qp[c] += h;
      qm[c] -= h;
      j.col(c) = (balance(s, body, ext, qp).net - balance(s, body, ext, qm).net) / (2 * h);
    }
    Vector6d dq = -j.fullPivLu().solve(g);
    const double clip = std::min({1.0, 2.0 / dq.head<3>().norm(), 0.02 / dq.tail<3>().norm()});
    q += clip * dq;
  }
  ADD_FAILURE() << "the independent Newton did not converge";
  return q;
}

Vector6d pose_vector(const Pose& p) {
  Vector6d q;
  q << p.translation, p.rotation;
  return q;
}

// Both solutions meet their balance to 1e-3 N and 1e-3 N m; over the spar's surge stiffness
// (4e4 N/m and more) and pitch stiffness (1e9 N m/rad) that leaves them 1e-7 m and 1e-12 rad apart
// at most, so these bounds leave a margin of 10 and 1000 for the independent Newton's own stop.
constexpr double kOffsetTol = 1e-6;    // m
constexpr double kRotationTol = 1e-9;  // rad
// The tensions then agree to the line stiffness times the offset difference over the tension.
constexpr double kTensionRtol = 1e-8;

TEST(PlatformEquilibrium, Oc3SparUnderThrustMatchesIndependentNewton) {
  const System s = testing::oc3();
  const Spar spar = oc3_spar();
  // The hull transcribed from the definition gives its stated displaced volume.
  EXPECT_NEAR(spar.volume_from_geometry, 8029.21, 0.01);
  double previous_surge = 0.0, previous_tension = 0.0;
  for (const double thrust : {0.5e6, 1.0e6, 1.5e6, 2.0e6}) {
    SCOPED_TRACE(thrust);
    const Vector6d ext = thrust_load(thrust);
    const PlatformEquilibrium eq = solve_platform_equilibrium(s, spar.body, ext);
    ASSERT_TRUE(eq.summary.converged()) << eq.summary.message;
    EXPECT_LE(eq.summary.iterations, 30);
    EXPECT_LE(eq.summary.force_residual, 1e-3);
    EXPECT_LE(eq.summary.moment_residual, 1e-3);
    const Vector6d q = pose_vector(eq.pose);
    const Vector6d ref = independent_equilibrium(s, spar.body, ext);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(q[i], ref[i], kOffsetTol) << "DOF " << i;
    for (int i = 3; i < 6; ++i)
      EXPECT_NEAR(q[i], ref[i], kRotationTol) << "DOF " << i;
    const Balance b = balance(s, spar.body, ext, ref);
    ASSERT_TRUE(b.ok);
    for (std::size_t l = 0; l < 3; ++l) {
      const double t = eq.statics.results().lines[l].force_on_fairlead.norm();
      EXPECT_NEAR(t, b.fairlead_tension[l], kTensionRtol * b.fairlead_tension[l]) << "line " << l;
    }
    // Thrust along +x pushes the spar downwind and pitches it (positive pitch); lines 2 and 3,
    // anchored upwind at 120 and 240 degrees, tighten.
    EXPECT_GT(q[0], previous_surge);
    EXPECT_GT(q[4], 0.0);
    const double upwind = eq.statics.results().lines[1].force_on_fairlead.norm();
    EXPECT_GT(upwind, previous_tension);
    previous_surge = q[0];
    previous_tension = upwind;
    // The balance holds: the loads sum to zero.
    EXPECT_LE((eq.mooring_load + eq.body_load + eq.external_load - eq.net_load).norm(), 1e-6);
  }
}

// K = -d(net load)/dq by central differences of the independent balance, the rotations small
// world-axis turns on top of the pose (the header's convention).
Matrix6d fd_stiffness(const System& s, const RigidBody& body, const Vector6d& ext,
                      const Vector6d& q) {
  Matrix6d k;
  const auto turned = [&](int axis, double angle) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * rotation(q);
    Vector6d out = q;
    out.tail<3>() << std::atan2(r(2, 1), r(2, 2)), -std::asin(r(2, 0)),
        std::atan2(r(1, 0), r(0, 0));
    return out;
  };
  for (int c = 0; c < 6; ++c) {
    const double h = c < 3 ? 1e-3 : 1e-5;
    Vector6d qp = q, qm = q;
    if (c < 3) {
      qp[c] += h;
      qm[c] -= h;
    } else {
      qp = turned(c - 3, h);
      qm = turned(c - 3, -h);
    }
    k.col(c) = -(balance(s, body, ext, qp).net - balance(s, body, ext, qm).net) / (2 * h);
  }
  return k;
}

TEST(PlatformEquilibrium, SystemStiffnessIncludesHydrostaticsAndMatchesDifferences) {
  const System s = testing::oc3();
  const Spar spar = oc3_spar();
  const Vector6d ext = thrust_load(1.0e6);
  const PlatformEquilibrium eq = solve_platform_equilibrium(s, spar.body, ext);
  ASSERT_TRUE(eq.summary.converged()) << eq.summary.message;
  const Matrix6d fd = fd_stiffness(s, spar.body, ext, pose_vector(eq.pose));
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      // Central differences of 1e-3 m and 1e-5 rad: truncation of 1e-6 of the diagonal sizes.
      const double scale = std::sqrt(std::abs(fd(i, i) * fd(j, j)));
      EXPECT_NEAR(eq.stiffness(i, j), fd(i, j), 1e-5 * scale)
          << "K(" << i + 1 << "," << j + 1 << ")";
    }
  }
  // Heave: the waterplane rho g A on top of the lines'.
  const double rho_g = s.environment.water_density * s.environment.gravity;
  EXPECT_NEAR(eq.stiffness(2, 2) - eq.mooring_stiffness(2, 2), rho_g * spar.body.waterplane_area,
              1e-9 * rho_g * spar.body.waterplane_area);
}

// --- A body hanging on two lines: the closed-form elastic catenary -------------------------------

// Two lines from fixed points at (+-b, 0, top) down to body points at (+-a, 0, 0) (body frame), a
// body of weight W with its centre of gravity `cg_z` below them, in air.
struct Hanging {
  double a = 10.0, b = 50.0, top = 60.0, length = 80.0;
  double ea = 5.0e7, mass_per_length = 20.0, body_mass = 4000.0, cg_z = -5.0;
};

System hanging_system(const Hanging& h) {
  System s;
  s.environment.depth = 1000.0;
  s.environment.water_density = 0.0;
  LineType t;
  t.name = "chain";
  t.diameter = 0.05;
  t.mass_per_length = h.mass_per_length;
  t.axial_stiffness = h.ea;
  s.line_types.push_back(t);
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1.0 : -1.0;
    Point top;
    top.id = 2 * k + 1;
    top.kind = PointKind::Fixed;
    top.position = {side * h.b, 0.0, h.top};
    Point body;
    body.id = 2 * k + 2;
    body.kind = PointKind::Vessel;
    body.position = {side * h.a, 0.0, 0.0};
    s.points.push_back(top);
    s.points.push_back(body);
    Line l;
    l.id = k + 1;
    l.unstretched_length = h.length;
    l.anchor = 2 * k;
    l.fairlead = 2 * k + 1;
    s.lines.push_back(l);
  }
  return s;
}

RigidBody hanging_body(const Hanging& h) {
  RigidBody body;
  body.mass = h.body_mass;
  body.center_of_gravity = {0.0, 0.0, h.cg_z};
  return body;
}

TEST(PlatformEquilibrium, BodyHangingOnTwoLinesMatchesClosedForm) {
  const Hanging h;
  const System s = hanging_system(h);
  const PlatformEquilibrium eq = solve_platform_equilibrium(s, hanging_body(h), Vector6d::Zero());
  ASSERT_TRUE(eq.summary.converged()) << eq.summary.message;

  // By symmetry each line holds half the weight at the body: V_b = W / 2 upward, V_t = V_b + w L
  // at the top, and the horizontal tension H gives the span b - a (elastic catenary, no seabed):
  //   x(H) = H/w (asinh(V_t/H) - asinh(V_b/H)) + H L / EA,
  //   z(H) = H/w (sqrt(1 + (V_t/H)^2) - sqrt(1 + (V_b/H)^2)) + (V_t^2 - V_b^2) / (2 w EA).
  const double g = s.environment.gravity;
  const double w = h.mass_per_length * g;
  const double vb = h.body_mass * g / 2.0, vt = vb + w * h.length;
  const auto span = [&](double H) {
    return H / w * (std::asinh(vt / H) - std::asinh(vb / H)) + H * h.length / h.ea;
  };
  double lo = 1e-3, hi = 1e8;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (span(mid) < h.b - h.a ? lo : hi) = mid;
  }
  const double H = 0.5 * (lo + hi);
  const double drop =
      H / w * (std::sqrt(1 + vt * vt / (H * H)) - std::sqrt(1 + vb * vb / (H * H))) +
      (vt * vt - vb * vb) / (2 * w * h.ea);
  // The body's points hang `drop` below the fixed points; the body stays level and centred.
  EXPECT_NEAR(eq.pose.translation.z(), h.top - drop, 1e-8);
  EXPECT_NEAR(eq.pose.translation.x(), 0.0, 1e-8);
  EXPECT_NEAR(eq.pose.translation.y(), 0.0, 1e-8);
  EXPECT_NEAR(eq.pose.rotation.norm(), 0.0, 1e-10);
  for (const LineStatics& line : eq.statics.results().lines) {
    EXPECT_NEAR(line.force_on_fairlead.norm(), std::hypot(H, vb), 1e-8 * std::hypot(H, vb));
    EXPECT_NEAR(line.force_on_anchor.norm(), std::hypot(H, vt), 1e-8 * std::hypot(H, vt));
  }
}

// --- Bad inputs ---------------------------------------------------------------------------------

TEST(PlatformEquilibrium, BadInputsAreClearErrors) {
  const Hanging h;
  const System s = hanging_system(h);
  RigidBody body = hanging_body(h);
  body.mass = -1.0;
  EXPECT_EQ(input_error_message([&] { solve_platform_equilibrium(s, body, Vector6d::Zero()); }),
            "body mass must be a finite number >= 0, got -1");
  body = hanging_body(h);
  body.volume = std::nan("");
  EXPECT_EQ(input_error_message([&] { body.validate(); }),
            "body displaced volume must be a finite number >= 0, got nan");
  body = hanging_body(h);
  body.waterplane_area = 10.0;
  body.hydrostatic_stiffness = Matrix6d::Identity();
  EXPECT_EQ(input_error_message([&] { body.validate(); }),
            "body: give either the waterplane (area and moments) or the hydrostatic stiffness "
            "matrix, not both");

  Vector6d load = Vector6d::Zero();
  load[4] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(input_error_message([&] { solve_platform_equilibrium(s, hanging_body(h), load); }),
            "external load MY must be finite, got inf");

  PlatformOptions options;
  options.max_rotation_step = 0.0;
  EXPECT_EQ(input_error_message([&] { options.validate(); }),
            "PlatformOptions::max_rotation_step must be a positive finite number, got 0");
  // The solve validates its options first.
  options = {};
  options.network.max_iterations = 0;
  EXPECT_EQ(input_error_message(
                [&] { solve_platform_equilibrium(s, hanging_body(h), Vector6d::Zero(), options); }),
            "StaticsOptions::max_iterations must be in [1, 100000], got 0");

  // The centre of gravity level with the line ends: nothing restores roll about the line of the
  // body points (the x axis).
  Hanging level = h;
  level.cg_z = 0.0;
  EXPECT_EQ(input_error_message([&] {
              solve_platform_equilibrium(hanging_system(level), hanging_body(level),
                                         Vector6d::Zero());
            }),
            "the body has no restoring stiffness in roll (the lines, gravity and hydrostatics at "
            "the initial pose give none): add lines, buoyancy or a hydrostatic stiffness that "
            "restrain it");
  // A floating spar with no lines: nothing holds it in surge, sway or yaw.
  System no_lines;
  no_lines.environment.depth = 320.0;
  const std::string message = input_error_message(
      [&] { solve_platform_equilibrium(no_lines, oc3_spar().body, Vector6d::Zero()); });
  EXPECT_TRUE(message.find("no restoring stiffness in surge") != std::string::npos ||
              message.find("no restoring stiffness in sway") != std::string::npos ||
              message.find("no restoring stiffness in yaw") != std::string::npos)
      << message;
}

// --- Hydrostatic models
// ---------------------------------------------------------------------------

TEST(PlatformEquilibrium, BodyStiffnessIsTheDerivativeOfBodyLoad) {
  Environment env;
  env.depth = 320.0;
  RigidBody wp = oc3_spar().body;
  wp.waterplane_first_moments = {3.0, -2.0};  // an off-centre waterplane exercises every term
  wp.waterplane_second_moments.z() = 5.0;
  wp.center_of_gravity.x() = 0.7;
  RigidBody matrix = wp;
  matrix.waterplane_area = 0.0;
  matrix.waterplane_first_moments.setZero();
  matrix.waterplane_second_moments.setZero();
  Matrix6d c = Matrix6d::Random() * 1e7;
  matrix.hydrostatic_stiffness = c;
  Pose pose;
  pose.translation = {3.0, -1.0, 0.5};
  pose.rotation = {0.03, -0.05, 0.4};
  for (const RigidBody* body : {&wp, &matrix}) {
    const Matrix6d k = body_stiffness(*body, env, pose);
    for (int j = 0; j < 6; ++j) {
      Vector6d step = Vector6d::Zero();
      const double d = j < 3 ? 1e-4 : 1e-6;
      step[j] = d;
      const Vector6d fd = -(body_load(*body, env, displaced_pose(pose, step)) -
                            body_load(*body, env, displaced_pose(pose, -step))) /
                          (2 * d);
      for (int i = 0; i < 6; ++i) {
        // Central differences: truncation of d^2 times loads of 1e9 N m per rad^2.
        EXPECT_NEAR(k(i, j), fd(i), 1e-6 * k.cwiseAbs().maxCoeff()) << i << "," << j;
      }
    }
  }
  // At the zero pose the waterplane model's stiffness is WAMIT's matrix plus the weight's term:
  // C33 = rho g A, C44 = rho g (Ixx + V z_B), C55 = rho g (Iyy + V z_B).
  RigidBody spar = oc3_spar().body;
  const double rho_g = env.water_density * env.gravity;
  Matrix6d wamit = Matrix6d::Zero();
  wamit(2, 2) = rho_g * spar.waterplane_area;
  wamit(3, 3) =
      rho_g * (spar.waterplane_second_moments.x() + spar.volume * spar.center_of_buoyancy.z());
  wamit(4, 4) =
      rho_g * (spar.waterplane_second_moments.y() + spar.volume * spar.center_of_buoyancy.z());
  RigidBody given = spar;
  given.waterplane_area = 0.0;
  given.waterplane_second_moments.setZero();
  given.hydrostatic_stiffness = wamit;
  const Matrix6d a = body_stiffness(spar, env, Pose{});
  const Matrix6d b = body_stiffness(given, env, Pose{});
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-12 * a.cwiseAbs().maxCoeff());
  const double weight_term = -spar.mass * env.gravity * spar.center_of_gravity.z();
  EXPECT_NEAR(a(3, 3), wamit(3, 3) + weight_term, 1e-12 * std::abs(weight_term));
  EXPECT_LT(wamit(3, 3), 0.0);  // the spar's buoyancy alone destabilises (OC3: -4.999e9 N m/rad)
  EXPECT_NEAR(wamit(3, 3), -4.999e9, 0.02e9);
}

}  // namespace
}  // namespace moorsim

// --- Modes of the platform on its quasi-static lines
// ----------------------------------------------

namespace moorsim {
namespace {

// The OC3 spar with illustrative inertia and added mass (diagonal): at zero load heave and yaw are
// single-DOF oscillators, and surge-pitch (and sway-roll, the same by symmetry) a 2-DOF one.
TEST(PlatformModes, Oc3SparMatchesClosedForms) {
  const System s = testing::oc3();
  RigidBody body = oc3_spar().body;
  body.inertia = Eigen::Vector3d(4.2e9, 4.2e9, 1.6e8).asDiagonal();
  Vector6d added;
  added << 7.8e6, 7.8e6, 2.3e5, 4.0e9, 4.0e9, 0.0;
  body.added_mass = added.asDiagonal();
  const PlatformEquilibrium eq = solve_platform_equilibrium(s, body, Vector6d::Zero());
  ASSERT_TRUE(eq.summary.converged()) << eq.summary.message;
  const std::vector<PlatformMode> modes = platform_modes(body, eq);
  ASSERT_EQ(modes.size(), 6u);

  const Matrix6d& k = eq.stiffness;
  const double m = body.mass, zg = body.center_of_gravity.z();
  std::vector<double> expected;
  const double heave_period = 2 * pi * std::sqrt((m + added[2]) / k(2, 2));
  expected.push_back(heave_period);
  expected.push_back(2 * pi * std::sqrt((body.inertia(2, 2) + added[5]) / k(5, 5)));  // yaw
  // Surge-pitch: det(K - lambda M) = 0 over the 2x2 blocks (M15 = M51 = m z_G).
  const double m11 = m + added[0], m15 = m * zg, m55 = body.inertia(1, 1) + m * zg * zg + added[4];
  const double qa = m11 * m55 - m15 * m15;
  const double qb = -(k(0, 0) * m55 + k(4, 4) * m11 - k(0, 4) * m15 - k(4, 0) * m15);
  const double qc = k(0, 0) * k(4, 4) - k(0, 4) * k(4, 0);
  for (const double sign : {-1.0, 1.0}) {
    const double lambda = (-qb + sign * std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
    expected.push_back(2 * pi / std::sqrt(lambda));  // surge-pitch
    expected.push_back(2 * pi / std::sqrt(lambda));  // sway-roll
  }
  std::sort(expected.rbegin(), expected.rend());  // longest period (lowest frequency) first
  for (std::size_t i = 0; i < 6; ++i) {
    // The eigen solver's round-off against the closed forms' (condition of M^-1 K about 1e6).
    EXPECT_NEAR(modes[i].period, expected[i], 1e-8 * expected[i]) << "mode " << i;
    EXPECT_NEAR(modes[i].frequency * modes[i].period, 1.0, 1e-12);
  }
  // The heave mode moves heave alone.
  const auto heave = std::find_if(modes.begin(), modes.end(), [&](const PlatformMode& mode) {
    return std::abs(mode.period - heave_period) < 1e-6 * heave_period;
  });
  ASSERT_NE(heave, modes.end());
  EXPECT_NEAR(std::abs(heave->shape[2]), 1.0, 1e-9);

  // A body without inertia in yaw: named.
  RigidBody no_yaw = body;
  no_yaw.inertia(2, 2) = 0.0;
  EXPECT_EQ(input_error_message([&] { platform_modes(no_yaw, eq); }),
            "the body has no inertia in yaw (give its mass, inertia or added mass)");
}

}  // namespace
}  // namespace moorsim
