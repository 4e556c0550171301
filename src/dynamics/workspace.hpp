// The work storage of a DynamicState (DynamicState::workspace): what the integrators and the force
// evaluation keep between calls so that a step allocates nothing. Internal: not installed. None of
// it is state: an empty workspace is made again (DynamicModel::make_state sizes it) and a state
// steps bit for bit with either.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/waves.hpp"

namespace moorsim::detail {

struct Lumped6;  // body.hpp

struct DynamicWorkspace {
  DynamicWorkspace();
  ~DynamicWorkspace();
  DynamicWorkspace(const DynamicWorkspace& other);
  DynamicWorkspace& operator=(const DynamicWorkspace& other);
  // Declared: the copy assignment moves a copy in, which would otherwise call itself.
  DynamicWorkspace(DynamicWorkspace&& other) noexcept;
  DynamicWorkspace& operator=(DynamicWorkspace&& other) noexcept;

  /// The explicit schemes' stages and trial state.
  Eigen::VectorXd k1, k2, k3, k4, xtmp;
  CoupledKinematics coupled_tmp, coupled_start;
  /// Per point: its mass with added mass at the last evaluation (the implicit Jacobian's).
  std::vector<Eigen::Matrix3d> point_mass;
  /// The inputs of the last evaluate() (x, coupled kinematics), whose derivative is in k4 and
  /// whose results are in the state's results(): the first stage of the next explicit step
  /// reuses it when they are unchanged (no external node forces, unscaled drag), saving one force
  /// evaluation per coupling step, and ensure_evaluated() does not evaluate again. Without waves
  /// the time is not compared: the forces depend on it only through x and the coupled kinematics
  /// (with waves it is, see evaluated_time). Cleared by every force evaluation; a caller that
  /// changes the friction anchors must clear it.
  Eigen::VectorXd evaluated_x;
  CoupledKinematics evaluated_coupled;
  bool evaluated = false;
  /// Set by the implicit integrator when its last force evaluation was at the end of the coupling
  /// step (alpha_f = 0, i.e. rho_infinity = 0, and no friction update after it): step() then needs
  /// no output evaluation of its own.
  bool outputs_current = false;
  /// Bending: per line, the spline's second derivatives and slopes at the nodes, the chords and the
  /// sweep factors of its tridiagonal solve (the constraint states z of eq. 34 follow from them).
  std::vector<std::vector<Eigen::Vector3d>> spline_second, spline_slope;
  std::vector<std::vector<double>> spline_chord, spline_sweep;
  /// Waves: the time of the last evaluate() (with waves the forces depend on the time, so the
  /// cached derivative is reused only at the same time). The line nodes' wave kinematics are state
  /// (DynamicState::wave_tracks).
  /// In waves, per rod and node: the sea's kinematics at the last evaluation (rod.cpp, (W13)).
  std::vector<std::vector<FluidKinematics>> rod_fluid;
  /// Per rod: its loads and masses summed about its end A at the last evaluation (body.cpp; sized
  /// by its first evaluation, not copied with the workspace).
  std::vector<Lumped6> rod_sums;
  double evaluated_time = 0.0;
  /// Set by relax() while it runs (and cleared when it returns; copies start cleared): the VIV lift
  /// is off in dynamic relaxation and the lift phases are held, as in MoorDyn's IC generation.
  bool viv_off = false;
  /// Set by relax() while it runs, like viv_off: no waves in dynamic relaxation (currents stay), as
  /// MoorDyn documents for its IC generation.
  bool waves_off = false;
  /// GenAlpha's layout, iteration matrix and per-step vectors (implicit.hpp); null until its first
  /// step.
  std::unique_ptr<ImplicitWork> implicit;
};

/// The state's workspace, made and sized for `model` when it has none (lumped_mass.cpp).
DynamicWorkspace& workspace(const DynamicModel& model, DynamicState& state);

}  // namespace moorsim::detail
