// Static equilibrium of the lumped-mass model with free and pinned bodies and rods (docs/theory.md,
// "Statics of the lumped-mass model", bodies and rods): Newton on the bodies' and rods' degrees of
// freedom, each evaluation of their loads a static solve of the lines with the bodies and rods
// held (solve_line_static: Newton with the analytic tangent, its continuation as the fallback).
#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics/body.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"

namespace moorsim {

namespace {

// The lines are solved to this share of the force tolerance, so that their residual does not
// show in the loads on the bodies (a sum of a few end forces) that the outer Newton drives to it.
constexpr double kRigidInnerToleranceShare = 0.1;
// The loads on the bodies carry the lines' round-off (kStaticRoundOffShare, 1e-11 of the largest
// force, per end force, and the differences of the Jacobian): below this share of the largest
// load scale they are converged whatever the force tolerance.
constexpr double kRigidRoundOffShare = 1e-9;
// Difference step of the Jacobian in m (a translation, or a turn times the object's size): large
// against the lines' residual (1e-7 N on stiffnesses of 1e3-1e9 N/m), small against the curvature
// of the loads.
constexpr double kRigidDifferenceStep = 1e-4;
// Directions whose stiffness is below this share of the stiffest get no step: a body's yaw on
// lines that meet at one point, a rod's spin about its axis (the loads do not depend on them, and
// the differences give noise there).
constexpr double kRigidSoftShare = 1e-6;
// A Newton step moves no body or rod by more than this share of the shortest line, nor turns it
// by more than kRigidMaxTurn rad; its trials halve it up to kRigidHalvings times.
constexpr double kRigidMaxMoveShare = 0.1;
constexpr double kRigidMaxTurn = 0.1;
constexpr int kRigidHalvings = 12;

}  // namespace

LumpedMassStaticsSummary DynamicModel::solve_rigid_static(
    DynamicState& state, const LumpedMassStaticsOptions& opt) const {
  using Kind = detail::RigidDofBlock::Kind;
  const std::vector<detail::RigidDofBlock> blocks = rigid_->dof_blocks();
  const auto n = static_cast<Eigen::Index>(3 * blocks.size());
  const std::size_t nbodies = system_.bodies.size();
  rigid_->at_rest(state.x);
  // Each object's size (m): its turns are scaled by it, so that the unknowns and the loads of a
  // block have one unit (m and N; moments over the size).
  std::vector<double> size(nbodies + system_.rods.size(), 1.0);
  for (const Point& p : system_.points) {
    if (p.body >= 0) {
      double& s = size[static_cast<std::size_t>(p.body)];
      s = std::max(s, p.position.norm());
    }
  }
  for (std::size_t r = 0; r < system_.rods.size(); ++r) {
    const Rod& rod = system_.rods[r];
    const double length = (rod.end_b - rod.end_a).norm();
    size[nbodies + r] = std::max(size[nbodies + r], length);
    if (rod.body >= 0) {
      double& s = size[static_cast<std::size_t>(rod.body)];
      s = std::max({s, rod.end_a.norm(), rod.end_b.norm()});
    }
  }
  double shortest = std::numeric_limits<double>::infinity();
  for (const Line& l : system_.lines)
    shortest = std::min(shortest, l.unstretched_length);
  const double max_move = std::isfinite(shortest) ? kRigidMaxMoveShare * shortest : 1.0;

  LumpedMassStaticsSummary sum;
  LumpedMassStaticsOptions inner = opt;
  inner.force_tolerance = kRigidInnerToleranceShare * opt.force_tolerance;
  LumpedMassStaticsSummary last;
  const auto solve_lines = [&](bool taut) {
    inner.taut_start = taut;
    last = solve_line_static(state, inner);
    sum.continuation_steps += last.continuation_steps;
    return last.converged();
  };
  // The loads on the blocks (force of a translation, moment of a rotation about the reference
  // point or end A), the moments over the object's size: g; their largest magnitude unscaled.
  const auto loads = [&](Eigen::VectorXd& g) {
    const DynamicResults& r = state.results();
    double largest = 0.0;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const detail::RigidDofBlock& b = blocks[k];
      const auto o = static_cast<std::size_t>(b.object);
      const bool translation = b.kind == Kind::Translation;
      const Eigen::Vector3d v =
          o < nbodies ? (translation ? r.bodies[o].force : r.bodies[o].moment)
                      : (translation ? r.rods[o - nbodies].force : r.rods[o - nbodies].moment);
      g.segment<3>(3 * static_cast<Eigen::Index>(k)) =
          translation ? v : Eigen::Vector3d(v / size[o]);
      largest = std::max(largest, v.cwiseAbs().maxCoeff());
    }
    return largest;
  };
  // Moves block k of x by `delta` (m: a translation, or a turn times the object's size).
  const auto move = [&](Eigen::VectorXd& x, std::size_t k, const Eigen::Vector3d& delta) {
    const detail::RigidDofBlock& b = blocks[k];
    if (b.kind == Kind::Translation) {
      x.segment<3>(b.position) += delta;
    } else {
      detail::turn_attitude(b.kind, x.data() + b.position,
                            delta / size[static_cast<std::size_t>(b.object)],
                            x.data() + b.position);
    }
  };
  const auto fail = [&](SolverStatus status, const std::string& why) {
    sum.status = status;
    sum.message = why;
    return sum;
  };

  if (!solve_lines(opt.taut_start)) {
    return fail(last.status,
                "lumped-mass statics with bodies and rods: the lines at the deck's "
                "poses: " +
                    last.message);
  }
  Eigen::VectorXd g(n), g_trial(n), delta(n), column(n);
  Eigen::MatrixXd jac(n, n);
  double largest = loads(g);
  // The load scale of the round-off floor: the weights and buoyancies of the bodies and rods and
  // the tensions at the deck's poses.
  double scale = largest;
  for (const Body& b : system_.bodies)
    scale = std::max({scale, b.mass * system_.environment.gravity,
                      system_.environment.water_density * b.volume * system_.environment.gravity});
  for (const auto& tensions : state.results().segment_tensions) {
    for (const double t : tensions)
      scale = std::max(scale, std::abs(t));
  }
  const double tolerance = std::max(opt.force_tolerance, kRigidRoundOffShare * scale);
  Eigen::VectorXd base = state.x;
  while (largest > tolerance) {
    if (sum.iterations >= opt.max_iterations) {
      sum.residual = largest;
      return fail(SolverStatus::MaxIterations,
                  fmt::format("lumped-mass statics with bodies and rods stopped after {} "
                              "iterations with a load residual of {:.6g} N (N m)",
                              sum.iterations, largest));
    }
    ++sum.iterations;
    // The Jacobian of the loads by forward differences, each a solve of the lines from the base.
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      for (int d = 0; d < 3; ++d) {
        state.x = base;
        move(state.x, k, kRigidDifferenceStep * Eigen::Vector3d::Unit(d));
        if (!solve_lines(false)) {
          return fail(last.status,
                      "lumped-mass statics with bodies and rods: the lines at a "
                      "perturbed pose: " +
                          last.message);
        }
        loads(column);
        jac.col(3 * static_cast<Eigen::Index>(k) + d) = (column - g) / kRigidDifferenceStep;
      }
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(kRigidSoftShare);
    delta = -svd.solve(g);
    // Limited to kRigidMaxMoveShare of the shortest line and kRigidMaxTurn per block.
    double factor = 1.0;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const double step = delta.segment<3>(3 * static_cast<Eigen::Index>(k)).norm();
      const double limit = blocks[k].kind == Kind::Translation
                               ? max_move
                               : kRigidMaxTurn * size[static_cast<std::size_t>(blocks[k].object)];
      if (step > limit) factor = std::min(factor, limit / step);
    }
    delta *= factor;
    // Backtracking on |g|.
    bool accepted = false;
    double lambda = 1.0;
    for (int trial = 0; trial <= kRigidHalvings && !accepted; ++trial, lambda *= 0.5) {
      state.x = base;
      for (std::size_t k = 0; k < blocks.size(); ++k)
        move(state.x, k, lambda * delta.segment<3>(3 * static_cast<Eigen::Index>(k)));
      if (!solve_lines(false)) continue;
      const double trial_largest = loads(g_trial);
      if (g_trial.norm() < g.norm() || trial_largest <= tolerance) {
        accepted = true;
        g = g_trial;
        largest = trial_largest;
        base = state.x;
      }
    }
    if (!accepted) {
      state.x = base;
      solve_lines(false);
      sum.residual = largest;
      return fail(SolverStatus::NoDescent,
                  fmt::format("lumped-mass statics with bodies and rods: no Newton step reduces "
                              "the load residual of {:.6g} N (N m) after {} iterations",
                              largest, sum.iterations));
    }
  }
  sum.status = SolverStatus::Converged;
  sum.residual = std::max(largest, last.residual);
  return sum;
}

}  // namespace moorsim
