// moorsim: settings of the lumped-mass dynamic model and its outputs (the engine itself is in
// moorsim/dynamics.hpp).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "moorsim/error.hpp"

namespace moorsim {

/// Time integration scheme of the lumped-mass model.
enum class TimeScheme {
  RK2,  ///< explicit midpoint (MoorDyn's default)
  RK4,  ///< classical explicit fourth order
  /// Implicit generalized-alpha (Chung and Hulbert 1993) on the second-order system M(q) a = F(r,
  /// v, t), Newton on the analytic Jacobian; unconditionally stable, second order, with
  /// high-frequency dissipation set by DynamicsOptions::rho_infinity (docs/theory.md,
  /// "Implicit time integration").
  GenAlpha,
};

/// How the lumped-mass model finds its initial state.
enum class InitialCondition {
  Catenary,  ///< lines on their quasi-static catenary shapes (straight where that fails), no
             ///< relaxation
  DynamicRelaxation,  ///< the catenary shape, then a damped simulation with scaled drag until it
                      ///< settles
  Static,  ///< the static equilibrium of the lumped-mass model (DynamicModel::solve_static, paper
           ///< Section 3.4) from the catenary shape; dynamic relaxation if that fails
};

/// Settings of a dynamic run, as MoorDyn's OPTIONS section gives them (names in brackets).
struct DynamicsOptions {
  double time_step =
      0.001;  ///< mooring step dtM, s (reduced so the coupling step holds whole steps)
  TimeScheme scheme = TimeScheme::RK2;  ///< [tScheme]
  InitialCondition initial_condition = InitialCondition::DynamicRelaxation;
  double ic_check_interval = 1.0;  ///< [dtIC] s between convergence checks of the relaxation
  double ic_max_time = 120.0;      ///< [TmaxIC] s of relaxation at most (0: no relaxation)
  double ic_drag_scale = 4.0;  ///< [CdScaleIC] factor on the drag coefficients during relaxation
  double ic_threshold =
      0.01;  ///< [threshIC] relative change of the end tensions that ends the relaxation
  double output_interval = 0.0;  ///< [dtOut] s between output rows (0: every coupling step)
  /// Start a line straight between its ends, as MoorDyn's catenary start does, when its unstretched
  /// length reaches MoorDyn's limit L_max = XF - EA/w + sqrt((EA/w)^2 + 2 ZF EA/w) (the line would
  /// lie slack on the seabed, a case moorsim's catenary solves but MoorDyn's rejects). Off by
  /// default; `moorsim run` turns it on so that a MoorDyn driver file reproduces the reference
  /// driver's transient.
  bool moordyn_straight_start = false;
  /// [Bodies] Assemble bodies as MoorDyn-F v2.2 does (docs/theory.md, "Rigid bodies", (R13)):
  /// a rod pinned to a body enters the body's equations as if rigidly attached (its moment
  /// included), and a body-attached rod's centripetal load is MoorDyn-F's (its own about end A
  /// plus its whole translational mass, added mass included, at its centre about the body's
  /// reference point). Off (the default): the exact rigid-body equations (a pin passes no moment,
  /// the rod's rotation eliminated; centripetal loads of the structural mass). `moorsim run` turns
  /// it on to reproduce the r-test references.
  bool moordyn_rigid_bodies = false;
  /// [Bending] Bending stiffness of the line types with EI > 0 (paper eq. 20-24). Off: every line
  /// is a cable (results equal those of EI = 0).
  bool bending = true;

  /// Automatic mooring step ([dtM] 0 or `auto` in a deck). Explicit schemes: a fixed step of
  /// auto_step_safety times DynamicModel::stable_step_estimate() (then reduced to divide the
  /// coupling step); time_step is ignored. GenAlpha: a variable step from the local error estimate
  /// against step_tolerance, never beyond the coupling step and landing on every coupling-step
  /// boundary; time_step is the first step tried. The steps taken are reported in
  /// DynamicState::integrator.
  bool auto_time_step = false;
  double auto_step_safety =
      0.5;  ///< explicit schemes: fraction of the stable-step estimate, (0, 1]
  /// GenAlpha with auto_time_step: local error tolerance on the node positions per step, m (the
  /// Newmark estimate h^2 |beta - 1/6| |a_{n+1} - a_n|, see docs/theory.md).
  double step_tolerance = 1e-3;
  /// GenAlpha: spectral radius at infinite frequency, in [0, 1]: 1 keeps every frequency (no
  /// numerical dissipation, the trapezoidal rule), 0 damps the highest ones in one step. The
  /// default 0.5 damps the axial and seabed-contact chatter of coarse lines while keeping the
  /// slow response (h omega << 1) practically undamped (docs/theory.md).
  double rho_infinity = 0.5;
  /// GenAlpha: Newton stops when every node's acceleration residual |a - M^-1 F| is below
  /// newton_tolerance * max(largest |M^-1 F|, g).
  double newton_tolerance = 1e-3;
  int newton_max_iterations = 8;  ///< GenAlpha: Newton iterations per step before the step halves
  int max_step_halvings = 12;     ///< GenAlpha: halvings of a failing step before SolverError

  /// Sets dtM as a deck gives it: 0 asks for automatic steps (auto_time_step; time_step stays the
  /// first step GenAlpha tries), any other value is the fixed step (checked by validate()).
  void set_mooring_step(double dtm) {
    auto_time_step = dtm == 0.0;
    if (!auto_time_step) time_step = dtm;
  }

  /// Throws InputError naming the violated constraint.
  void validate() const;
};

/// What an output channel measures.
enum class ChannelQuantity {
  PositionX,
  PositionY,
  PositionZ,
  VelocityX,
  VelocityY,
  VelocityZ,
  AccelerationX,
  AccelerationY,
  AccelerationZ,
  ForceX,
  ForceY,
  ForceZ,   ///< net force on a line end node or point (see the conventions in docs/user-guide.md)
  Tension,  ///< magnitude (see the conventions)
  BendingMoment,  ///< magnitude of the bending moment at a line node, N m (moorsim's `M` suffix)
  // Bodies and rods (MoorDyn's Body#.. and Rod#.. channels).
  RotationX,         ///< roll, deg (bodies: Rz Ry Rx angles; rods: MoorDyn's roll of the axis)
  RotationY,         ///< pitch, deg
  RotationZ,         ///< yaw, deg (bodies only)
  AngularVelocityX,  ///< deg/s, world frame (bodies, rods)
  AngularVelocityY,
  AngularVelocityZ,
  MomentX,  ///< net moment about the reference point (body) or end A (rod), N m, world frame
  MomentY,
  MomentZ,
  Submerged,  ///< submerged fraction of a rod's length, -
  /// Line failures (moorsim's Fail<n> channel): the line ends failure `id` has detached so far, -
  /// (0 before it fails, then the number of its lines).
  Detached,
};

/// What an output channel refers to.
enum class ChannelObject {
  LineNode,  ///< node `node` (0 = end A ... N = end B) of line `id`
  Point,     ///< point `id`
  Body,      ///< body `id` (its reference point)
  Rod,       ///< rod `id` (its end A; its direction, submerged fraction, net load)
  RodNode,   ///< node `node` of rod `id` (0 = end A ... N = end B; -1: end B)
  Failure,   ///< the failure with FailureID `id` (System::failures)
};

/// One requested output channel, e.g. FAIRTEN1, L1N10T, P4FX, Con4Fx.
struct OutputChannel {
  std::string name;  ///< as written in the deck
  std::string unit;  ///< "(m)", "(m/s)", "(N)", ...
  ChannelObject object = ChannelObject::Point;
  int id = 0;  ///< line or point identifier from the deck
  int node =
      0;  ///< line node index; -1 means end B (the last node), resolved once the line is known
  ChannelQuantity quantity = ChannelQuantity::Tension;
  SourceLocation source;
};

}  // namespace moorsim
