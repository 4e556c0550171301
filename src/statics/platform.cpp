// The quasi-static platform equilibrium (moorsim/platform.hpp; docs/theory.md, "Platform
// equilibrium"): the loads of the lines, gravity, hydrostatics and the external load on a rigid
// body, their analytic stiffness, and Newton on the 6 balance equations with a step limit and a
// backtracking line search.
#include "moorsim/platform.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "moorsim/error.hpp"
#include "statics/network_detail.hpp"

namespace moorsim {
namespace {

constexpr std::array<const char*, 6> kDofNames = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
constexpr std::array<const char*, 6> kLoadNames = {"FX", "FY", "FZ", "MX", "MY", "MZ"};

// Below this share of the largest singular value of the length-scaled stiffness, a degree of
// freedom counts as unrestrained: a well-posed body is many orders above it, round-off of a zero
// row is many below.
constexpr double kSingularShare = 1e-10;
// Round-off floor of the balance relative to the largest load on the body (the sums of loads of
// 1e7..1e8 N carry errors of 1e-16 of each): a residual below it is converged whatever the
// tolerance asks.
constexpr double kRoundOffShare = 1e-11;
// Largest imaginary part of an omega^2 over its real part that still counts as an oscillation:
// the non-symmetric stiffness of an equilibrium under load gives 1e-3 and less.
constexpr double kComplexShare = 1e-2;
// Share of the largest mass (or moment of inertia) below which a degree of freedom has none.
constexpr double kNoInertiaShare = 1e-12;
// Halvings of the line search before it gives up (a step of 2^-40 of Newton's is round-off).
constexpr int kMaxHalvings = 40;

using detail::skew;

void check_finite(double value, const char* what) {
  if (!std::isfinite(value))
    throw InputError(fmt::format("{} must be finite, got {}", what, value));
}

void check_non_negative(double value, const char* what) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InputError(fmt::format("{} must be a finite number >= 0, got {}", what, value));
  }
}

void check_positive(double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(fmt::format("{} must be a positive finite number, got {}", what, value));
  }
}

template <typename M>
void check_finite_matrix(const M& m, const char* what) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (!std::isfinite(m(i, j))) {
        throw InputError(
            fmt::format("{} must be finite, got {} at ({}, {})", what, m(i, j), i + 1, j + 1));
      }
    }
  }
}

// d(roll, pitch, yaw) per small world-axis rotation at `pose`: the inverse of E, whose columns are
// the world axes of the three angle rates (R = Rz Ry Rx: omega = Rz Ry e_x roll' + Rz e_y pitch' +
// e_z yaw').
Eigen::Matrix3d euler_per_rotation(const Pose& pose) {
  const double pitch = pose.rotation.y(), yaw = pose.rotation.z();
  Eigen::Matrix3d e;
  e.col(0) << std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch);
  e.col(1) << -std::sin(yaw), std::cos(yaw), 0.0;
  e.col(2) << 0.0, 0.0, 1.0;
  return e.inverse();
}

// The waterplane matrix W (rows Fz, Mx, My; columns heave, roll, pitch), m^2, m^3, m^4.
Eigen::Matrix3d waterplane_matrix(const RigidBody& body) {
  const double a = body.waterplane_area;
  const double sx = body.waterplane_first_moments.x(), sy = body.waterplane_first_moments.y();
  const double ixx = body.waterplane_second_moments.x(), iyy = body.waterplane_second_moments.y();
  const double ixy = body.waterplane_second_moments.z();
  Eigen::Matrix3d w;
  w << a, sy, -sx, sy, ixx, -ixy, -sx, -ixy, iyy;
  return w;
}

Vector6d pose_vector(const Pose& pose) {
  Vector6d q;
  q << pose.translation, pose.rotation;
  return q;
}

// A force at a world arm: (F, arm x F).
Vector6d wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& arm) {
  Vector6d l;
  l << force, arm.cross(force);
  return l;
}

// The degree of freedom that `k` does not restrain, or -1. The rotational columns and rows are
// scaled by `length` so that every entry is in N/m.
int unrestrained_dof(const Matrix6d& k, double length) {
  Vector6d s;
  s << 1.0, 1.0, 1.0, 1.0 / length, 1.0 / length, 1.0 / length;
  const Matrix6d scaled = s.asDiagonal() * k * s.asDiagonal();
  const Eigen::JacobiSVD<Matrix6d> svd(scaled, Eigen::ComputeFullV);
  const Vector6d sigma = svd.singularValues();
  if (!(sigma(5) <= kSingularShare * sigma(0)) && sigma(0) > 0.0) return -1;
  int dof = 0;
  svd.matrixV().col(5).cwiseAbs().maxCoeff(&dof);
  return dof;
}

}  // namespace

void RigidBody::validate() const {
  check_non_negative(mass, "body mass");
  check_finite_matrix(center_of_gravity, "body centre of gravity");
  check_non_negative(volume, "body displaced volume");
  check_finite_matrix(center_of_buoyancy, "body centre of buoyancy");
  check_non_negative(waterplane_area, "body waterplane area");
  check_finite_matrix(waterplane_first_moments, "body waterplane first moments");
  check_finite_matrix(waterplane_second_moments, "body waterplane second moments");
  check_non_negative(waterplane_second_moments.x(), "body waterplane moment Ixx");
  check_non_negative(waterplane_second_moments.y(), "body waterplane moment Iyy");
  check_finite_matrix(inertia, "body inertia");
  check_finite_matrix(added_mass, "body added mass");
  if (hydrostatic_stiffness) {
    check_finite_matrix(*hydrostatic_stiffness, "body hydrostatic stiffness");
    if (waterplane_area != 0.0 || !waterplane_first_moments.isZero(0.0) ||
        !waterplane_second_moments.isZero(0.0)) {
      throw InputError(
          "body: give either the waterplane (area and moments) or the hydrostatic stiffness "
          "matrix, not both");
    }
  }
}

void PlatformOptions::validate() const {
  check_positive(force_tolerance, "PlatformOptions::force_tolerance");
  check_positive(moment_tolerance, "PlatformOptions::moment_tolerance");
  if (max_iterations < 1) {
    throw InputError(
        fmt::format("PlatformOptions::max_iterations must be at least 1, got {}", max_iterations));
  }
  check_positive(max_translation_step, "PlatformOptions::max_translation_step");
  check_positive(max_rotation_step, "PlatformOptions::max_rotation_step");
  network.validate();
}

Vector6d body_load(const RigidBody& body, const Environment& env, const Pose& pose) {
  const Eigen::Matrix3d r = pose.rotation_matrix();
  const double rho_g = env.water_density * env.gravity;
  const Eigen::Vector3d weight(0.0, 0.0, -body.mass * env.gravity);
  const Eigen::Vector3d buoyancy(0.0, 0.0, rho_g * body.volume);
  Vector6d load = wrench(weight, r * body.center_of_gravity);
  if (body.hydrostatic_stiffness) {
    load += wrench(buoyancy, body.center_of_buoyancy);
    load -= *body.hydrostatic_stiffness * pose_vector(pose);
  } else {
    load += wrench(buoyancy, r * body.center_of_buoyancy);
    const Eigen::Vector3d h(pose.translation.z(), pose.rotation.x(), pose.rotation.y());
    load.segment<3>(2) -= rho_g * waterplane_matrix(body) * h;
  }
  return load;
}

Matrix6d body_stiffness(const RigidBody& body, const Environment& env, const Pose& pose) {
  const Eigen::Matrix3d r = pose.rotation_matrix();
  const double rho_g = env.water_density * env.gravity;
  const Eigen::Vector3d weight(0.0, 0.0, -body.mass * env.gravity);
  const Eigen::Vector3d buoyancy(0.0, 0.0, rho_g * body.volume);
  Matrix6d k = Matrix6d::Zero();
  // A constant force at an arm that turns with the body: d(arm x F) = skew(F) skew(arm) dtheta.
  k.block<3, 3>(3, 3) -= skew(weight) * skew(r * body.center_of_gravity);
  Matrix6d per_rotation = Matrix6d::Identity();  // d(pose vector) per (translation, rotation)
  per_rotation.block<3, 3>(3, 3) = euler_per_rotation(pose);
  if (body.hydrostatic_stiffness) {
    k += *body.hydrostatic_stiffness * per_rotation;
  } else {
    k.block<3, 3>(3, 3) -= skew(buoyancy) * skew(r * body.center_of_buoyancy);
    // Columns heave, roll, pitch of the pose vector.
    Eigen::Matrix<double, 3, 6> dh = Eigen::Matrix<double, 3, 6>::Zero();
    dh.row(0) = per_rotation.row(2);
    dh.row(1) = per_rotation.row(3);
    dh.row(2) = per_rotation.row(4);
    k.middleRows<3>(2) += rho_g * waterplane_matrix(body) * dh;
  }
  return k;
}

Pose displaced_pose(const Pose& pose, const Vector6d& step) {
  Pose out = pose;
  out.translation += step.head<3>();
  const Eigen::Vector3d turn = step.tail<3>();
  const double angle = turn.norm();
  if (angle == 0.0) return out;
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(angle, turn / angle).toRotationMatrix() * pose.rotation_matrix();
  out.rotation = {std::atan2(r(2, 1), r(2, 2)), -std::asin(std::clamp(r(2, 0), -1.0, 1.0)),
                  std::atan2(r(1, 0), r(0, 0))};
  return out;
}

PlatformEquilibrium solve_platform_equilibrium(const System& system, const RigidBody& body,
                                               const Vector6d& external_load,
                                               const PlatformOptions& options,
                                               const Pose& initial) {
  body.validate();
  options.validate();
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(external_load[i])) {
      throw InputError(fmt::format("external load {} must be finite, got {}",
                                   kLoadNames[static_cast<std::size_t>(i)], external_load[i]));
    }
  }
  for (int i = 0; i < 3; ++i) {
    check_finite(initial.translation[i], "initial body position");
    check_finite(initial.rotation[i], "initial body rotation");
  }

  PlatformEquilibrium out;
  out.external_load = external_load;
  out.pose = initial;
  out.statics = make_statics_state(system);
  const Environment& env = system.environment;

  // Length that turns moments into forces for the singularity check and the round-off floor.
  double length = std::max({1.0, body.center_of_gravity.norm(), body.center_of_buoyancy.norm()});
  for (const Point& p : system.points) {
    if (p.kind == PointKind::Vessel) length = std::max(length, p.position.norm());
  }

  // Solves the lines at `pose` into `state` and fills `net`; false (with `message`) when the lines
  // cannot be solved there.
  std::string message;
  const auto evaluate = [&](const Pose& pose, StaticsState& state, Vector6d& net) {
    const StaticsSummary s = solve_statics(system, pose, state, options.network);
    if (!s.converged()) {
      message = fmt::format("the lines did not solve at the pose ({}): {}", to_string(s.status),
                            s.message);
      return false;
    }
    net = state.results().vessel_load + body_load(body, env, pose) + external_load;
    return std::isfinite(net.squaredNorm());
  };
  Vector6d scale;  // the merit's scaling: tolerances per component
  scale << Eigen::Vector3d::Constant(options.force_tolerance),
      Eigen::Vector3d::Constant(options.moment_tolerance);
  const auto merit = [&](const Vector6d& net) { return net.cwiseQuotient(scale).squaredNorm(); };
  const auto finish = [&](SolverStatus status, std::string text) {
    out.summary.status = status;
    out.summary.message = std::move(text);
    out.summary.force_residual = out.net_load.head<3>().cwiseAbs().maxCoeff();
    out.summary.moment_residual = out.net_load.tail<3>().cwiseAbs().maxCoeff();
    out.summary.residual = std::max(out.summary.force_residual, out.summary.moment_residual);
    out.mooring_load = out.statics.results().vessel_load;
    out.body_load = body_load(body, env, out.pose);
    if (status != SolverStatus::InvalidInput) {
      out.mooring_stiffness = vessel_stiffness(system, out.statics, options.network.line);
      out.body_stiffness = body_stiffness(body, env, out.pose);
      out.stiffness = out.mooring_stiffness + out.body_stiffness;
    }
    return out;
  };

  if (!evaluate(out.pose, out.statics, out.net_load)) {
    return finish(SolverStatus::InvalidInput, "at the initial pose, " + message);
  }
  {
    const Matrix6d k = vessel_stiffness(system, out.statics, options.network.line) +
                       body_stiffness(body, env, out.pose);
    const int dof = unrestrained_dof(k, length);
    if (dof >= 0) {
      throw InputError(fmt::format(
          "the body has no restoring stiffness in {} (the lines, gravity and hydrostatics at the "
          "initial pose give none): add lines, buoyancy or a hydrostatic stiffness that restrain "
          "it",
          kDofNames[static_cast<std::size_t>(dof)]));
    }
  }
  // The round-off floor of the balance: the largest load on the body.
  double load_scale =
      std::max({body.mass * env.gravity, env.water_density * env.gravity * body.volume,
                external_load.head<3>().norm(), external_load.tail<3>().norm() / length});
  for (const LineStatics& line : out.statics.results().lines) {
    load_scale = std::max(load_scale, line.force_on_fairlead.norm());
  }
  const double force_tol = std::max(options.force_tolerance, kRoundOffShare * load_scale);
  const double moment_tol =
      std::max(options.moment_tolerance, kRoundOffShare * load_scale * length);
  const auto converged = [&](const Vector6d& net) {
    return net.head<3>().cwiseAbs().maxCoeff() <= force_tol &&
           net.tail<3>().cwiseAbs().maxCoeff() <= moment_tol;
  };

  StaticsState trial_state = out.statics;
  Vector6d trial_net = Vector6d::Zero();
  for (int iteration = 0;; ++iteration) {
    out.summary.iterations = iteration;
    if (converged(out.net_load)) return finish(SolverStatus::Converged, "");
    if (iteration == options.max_iterations) {
      return finish(SolverStatus::MaxIterations,
                    fmt::format("no equilibrium within {} iterations", options.max_iterations));
    }
    const Matrix6d k = vessel_stiffness(system, out.statics, options.network.line) +
                       body_stiffness(body, env, out.pose);
    const Eigen::FullPivLU<Matrix6d> lu(k);
    const int dof = unrestrained_dof(k, length);
    if (dof >= 0 || !lu.isInvertible()) {
      return finish(SolverStatus::NoDescent,
                    fmt::format("the stiffness became singular in {} at iteration {}",
                                kDofNames[static_cast<std::size_t>(std::max(dof, 0))], iteration));
    }
    Vector6d step = lu.solve(out.net_load);  // net(q + step) ~ net - K step = 0
    const double limit = std::min({1.0, options.max_translation_step / step.head<3>().norm(),
                                   options.max_rotation_step / step.tail<3>().norm()});
    step *= limit;
    const double current = merit(out.net_load);
    double alpha = 1.0;
    bool accepted = false;
    for (int halving = 0; halving <= kMaxHalvings && !accepted; ++halving, alpha *= 0.5) {
      const Pose trial = displaced_pose(out.pose, alpha * step);
      trial_state = out.statics;
      if (!evaluate(trial, trial_state, trial_net)) continue;
      if (merit(trial_net) < (1.0 - 1e-4 * alpha) * current) {
        out.pose = trial;
        std::swap(out.statics, trial_state);
        out.net_load = trial_net;
        accepted = true;
      }
    }
    if (!accepted) {
      out.summary.iterations = iteration + 1;
      return finish(
          SolverStatus::NoDescent,
          fmt::format("the line search found no decrease of the residual at iteration "
                      "{}{}",
                      iteration + 1, message.empty() ? "" : " (last trial: " + message + ")"));
    }
    message.clear();
  }
}

Matrix6d body_mass_matrix(const RigidBody& body, const Pose& pose) {
  body.validate();
  const Eigen::Matrix3d r = pose.rotation_matrix();
  const Eigen::Matrix3d a = skew(r * body.center_of_gravity);
  Matrix6d m = Matrix6d::Zero();
  m.block<3, 3>(0, 0) = body.mass * Eigen::Matrix3d::Identity();
  m.block<3, 3>(0, 3) = -body.mass * a;
  m.block<3, 3>(3, 0) = body.mass * a;
  m.block<3, 3>(3, 3) = r * body.inertia * r.transpose() - body.mass * a * a;
  Matrix6d r6 = Matrix6d::Zero();
  r6.block<3, 3>(0, 0) = r;
  r6.block<3, 3>(3, 3) = r;
  return m + r6 * body.added_mass * r6.transpose();
}

std::vector<PlatformMode> platform_modes(const RigidBody& body, const PlatformEquilibrium& eq) {
  const Matrix6d m = body_mass_matrix(body, eq.pose);
  // A diagonal below kNoInertiaShare of the largest of its kind (translation or rotation) is
  // round-off: a centre of gravity on the z axis turned by 1e-18 rad leaves m 1e-30 m^2 in yaw.
  const double translational = m.diagonal().head<3>().maxCoeff();
  const double rotational = m.diagonal().tail<3>().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    if (!(m(i, i) > kNoInertiaShare * (i < 3 ? translational : rotational))) {
      throw InputError(
          fmt::format("the body has no inertia in {} (give its mass, inertia or added mass)",
                      kDofNames[static_cast<std::size_t>(i)]));
    }
  }
  const Eigen::PartialPivLU<Matrix6d> lu(m);
  const Matrix6d a = lu.solve(eq.stiffness);
  const Eigen::EigenSolver<Matrix6d> solver(a);
  if (solver.info() != Eigen::Success) throw SolverError("platform modes: the eigen solver failed");
  std::vector<PlatformMode> modes;
  for (int k = 0; k < 6; ++k) {
    const std::complex<double> lambda = solver.eigenvalues()[k];
    // A conservative system has real omega^2 > 0; the non-symmetric part of K (friction, a moment
    // that stays fixed in the world) may leave a small imaginary part.
    if (!(lambda.real() > 0.0) || std::abs(lambda.imag()) > kComplexShare * lambda.real()) {
      throw SolverError(
          fmt::format("platform modes: omega^2 = {:.6g}{:+.6g}i is not a positive real number: the "
                      "equilibrium is not stable",
                      lambda.real(), lambda.imag()));
    }
    PlatformMode mode;
    const double omega = std::sqrt(lambda.real());
    mode.frequency = omega / (2.0 * std::numbers::pi);
    mode.period = 1.0 / mode.frequency;
    mode.shape = solver.eigenvectors().col(k).real().normalized();
    int largest = 0;
    mode.shape.cwiseAbs().maxCoeff(&largest);
    if (mode.shape[largest] < 0.0) mode.shape = -mode.shape;
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(),
            [](const PlatformMode& x, const PlatformMode& y) { return x.frequency < y.frequency; });
  return modes;
}

}  // namespace moorsim
