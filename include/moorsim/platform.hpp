// moorsim: the quasi-static equilibrium of a floating platform on its catenary lines (the MSQS
// model of moorsim/statics.hpp), as MoorPy's solveEquilibrium finds it: a free rigid body with
// mass, displaced volume and hydrostatic stiffness under a steady external load, moved until the
// loads on it balance. The system's vessel points are the body's points. docs/theory.md, "Platform
// equilibrium", gives the equations.
//
// Pose and rotations: the body pose is a moorsim::Pose, the same as the vessel pose of the statics:
// translation of the body reference point (the vessel-frame origin) and roll, pitch, yaw in rad,
// R = Rz(yaw) Ry(pitch) Rx(roll). A body-frame point p is at translation + R p. At the zero pose
// the body frame is the world frame (z up, the still-water surface z = 0).
//
// Loads on the body, world components, moments about the reference point where it is:
// - the lines: StaticsState::vessel_load at the pose;
// - gravity: -m g e_z at R r_G;
// - hydrostatics, one of two models (RigidBody):
//   waterplane (no matrix given): the buoyancy rho g V e_z acts at R r_B (it turns with the body),
//     and the waterplane adds -rho g W (heave, roll, pitch) to (Fz, Mx, My), W = [[A, Sy, -Sx],
//     [Sy, Ixx, -Ixy], [-Sx, -Ixy, Iyy]] (the linear waterplane terms of WAMIT's matrix);
//   matrix: the buoyancy rho g V e_z acts at r_B as at the zero pose (a constant load carried with
//     the body) and the given 6x6 matrix C adds -C q, q = (x, y, z, roll, pitch, yaw) of the pose
//     (WAMIT's convention: C holds rho g V z_B, not the body's weight);
// - the external load (FX, FY, FZ, MX, MY, MZ): constant in the world, its moment about the
//   reference point (it moves with the body; a thrust F at hub height h gives MY = F h).
//
// Stiffness: K_ij = -d(load_i)/d(q_j) with the rotations as small rotations about world axes
// through the displaced reference point (the convention of vessel_stiffness()).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "moorsim/model.hpp"
#include "moorsim/statics.hpp"

namespace moorsim {

/// The rigid body that carries the system's vessel points. Positions are in the body frame about
/// its reference point.
struct RigidBody {
  double mass = 0.0;                                             ///< kg (>= 0)
  Eigen::Vector3d center_of_gravity = Eigen::Vector3d::Zero();   ///< r_G, m
  double volume = 0.0;                                           ///< displaced volume V, m^3
  Eigen::Vector3d center_of_buoyancy = Eigen::Vector3d::Zero();  ///< r_B, m
  double waterplane_area = 0.0;                                  ///< A, m^2 (>= 0)
  /// (Sx, Sy) = integrals of x and y over the waterplane, m^3.
  Eigen::Vector2d waterplane_first_moments = Eigen::Vector2d::Zero();
  /// (Ixx, Iyy, Ixy) = integrals of y^2, x^2 and x y over the waterplane, m^4.
  Eigen::Vector3d waterplane_second_moments = Eigen::Vector3d::Zero();
  /// A 6x6 hydrostatic stiffness about the reference point instead of the waterplane (which must
  /// then be left zero).
  std::optional<Matrix6d> hydrostatic_stiffness;
  /// Inertia about the centre of gravity, body axes, kg m^2 (modes only).
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  /// Added mass about the reference point, kg, kg m, kg m^2 (modes only).
  Matrix6d added_mass = Matrix6d::Zero();

  /// Throws InputError naming the bad setting ("body mass must be ...").
  void validate() const;
};

/// Settings of the platform solve.
struct PlatformOptions {
  double force_tolerance = 1e-3;      ///< convergence: largest |net force| on the body, N
  double moment_tolerance = 1e-3;     ///< and largest |net moment|, N m
  int max_iterations = 100;           ///< Newton iterations at most
  double max_translation_step = 5.0;  ///< largest translation of one Newton step, m
  double max_rotation_step = 0.05;    ///< largest rotation of one Newton step, rad
  StaticsOptions network;             ///< settings of the line network solve at each pose
  /// Throws InputError naming the bad setting.
  void validate() const;
};

/// Summary of a platform solve: Newton iterations, and the residual the larger of the two below
/// (N or N m).
struct PlatformSummary : SolverSummary {
  double force_residual = 0.0;   ///< largest |net force| on the body, N
  double moment_residual = 0.0;  ///< largest |net moment| on the body, N m
};

/// The platform at its equilibrium (or where the solve stopped).
struct PlatformEquilibrium {
  Pose pose;             ///< the offset of the body from the zero pose
  StaticsState statics;  ///< the lines at `pose` (tensions, points, vessel_load)
  Vector6d mooring_load = Vector6d::Zero();       ///< of the lines
  Vector6d body_load = Vector6d::Zero();          ///< gravity and hydrostatics
  Vector6d external_load = Vector6d::Zero();      ///< as given
  Vector6d net_load = Vector6d::Zero();           ///< the sum of the three (zero at equilibrium)
  Matrix6d mooring_stiffness = Matrix6d::Zero();  ///< vessel_stiffness() at `pose`
  Matrix6d body_stiffness = Matrix6d::Zero();     ///< of gravity and hydrostatics
  Matrix6d stiffness = Matrix6d::Zero();          ///< the system's: the sum of the two
  PlatformSummary summary;
};

/// The load of gravity and hydrostatics on `body` at `pose` (see the header comment).
Vector6d body_load(const RigidBody& body, const Environment& env, const Pose& pose);

/// Its stiffness -d(body_load)/dq at `pose` (the header's convention).
Matrix6d body_stiffness(const RigidBody& body, const Environment& env, const Pose& pose);

/// The pose reached from `pose` by translating the reference point by step(0..2) and turning the
/// body by the small world-axis rotation vector step(3..5) (a rotation of |step(3..5)| rad).
Pose displaced_pose(const Pose& pose, const Vector6d& step);

/// Finds the equilibrium pose of `body` carrying the vessel points of `system` under
/// `external_load`: Newton on the 6 balance equations with the analytic stiffness (lines and
/// body), each step limited to the options' largest translation and rotation and halved until the
/// scaled residual decreases. Starts from `initial` (default: the zero pose). Throws InputError for
/// invalid settings, a non-finite load, or a body with no restoring stiffness in a degree of
/// freedom at the start (the message names it); a solve that does not converge is reported in the
/// summary.
PlatformEquilibrium solve_platform_equilibrium(const System& system, const RigidBody& body,
                                               const Vector6d& external_load,
                                               const PlatformOptions& options = {},
                                               const Pose& initial = {});

/// The 6x6 mass matrix of `body` about its reference point at `pose`, world axes, in the
/// coordinates of the stiffness (translation, small world rotation): [[m I, -m [a]x], [m [a]x,
/// I_G - m [a]x [a]x]] with a = R r_G and I_G = R inertia R^T, plus R6 added_mass R6^T, R6 =
/// diag(R, R).
Matrix6d body_mass_matrix(const RigidBody& body, const Pose& pose);

/// One natural mode of a platform on its quasi-static lines.
struct PlatformMode {
  double frequency = 0.0;             ///< Hz
  double period = 0.0;                ///< s
  Vector6d shape = Vector6d::Zero();  ///< (surge, sway, heave m, roll, pitch, yaw rad), |shape| = 1
};

/// The natural modes of `body` at the equilibrium `eq`: K x = omega^2 M x with K = eq.stiffness and
/// M = body_mass_matrix(body, eq.pose), lowest frequency first (docs/theory.md, "Platform
/// equilibrium"). Throws InputError when M is singular (a degree of freedom without inertia: the
/// message names it) and SolverError when a mode is not a real oscillation (omega^2 <= 0 or
/// complex: the equilibrium is unstable).
std::vector<PlatformMode> platform_modes(const RigidBody& body, const PlatformEquilibrium& eq);

}  // namespace moorsim
