// moorsim: the lumped-mass (LM) dynamic line model (paper eq. 5-19, 25-26, 36; docs/theory.md,
// "Lumped-mass model").
//
// Each line of N segments has N+1 nodes; node 0 is end A (at the line's `anchor` point), node N is
// end B (at its `fairlead` point). Interior nodes and free points are integrated; fixed points
// stay; vessel (coupled) points move as the caller prescribes. Forces are written with unit tangent
// vectors instead of the paper's Euler angles.
//
// Conventions of the reported forces (as MoorDyn's, see ../shared/validation/README.md):
// - the net force on an end node includes its share of the line's weight, drag and seabed contact,
// not only the
//   segment tension;
// - the tension reported for an interior node is the magnitude of the average of the (tension +
// internal damping)
//   vectors of the two segments meeting there;
// - the net force on a point is the sum of the attached end nodes' net forces plus the point's own
// weight,
//   buoyancy, drag and external force.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "moorsim/deep_handle.hpp"
#include "moorsim/dynamics_options.hpp"
#include "moorsim/model.hpp"
#include "moorsim/statics.hpp"
#include "moorsim/waves.hpp"

namespace moorsim {

/// Density of the solid rod whose diameter is the seabed-contact width of a line without a
/// diameter (DynamicModel::LineData::contact_diameter), kg/m^3: steel's.
inline constexpr double kSteelDensity = 7850.0;

/// The prescribed 6-DOF motion of a coupled or pinned body or rod (docs/theory.md, Section 16,
/// "Coupled and pinned bodies and rods"), world frame.
/// - A body: `position` is its reference point, `orientation` its body-to-world rotation (as
///   Body::orientation; the deck's attitude at the start), `velocity` that of the reference point.
/// - A rod: `position` is end A, and `orientation` turns the rod from its deck direction: the
///   axis from end A to end B is orientation * (deck end B - deck end A) / length (the identity at
///   the deck's pose).
/// Pinned bodies and coupled-pinned rods take only the translation (position, velocity and
/// acceleration); their rotation is a state.
struct RigidMotion {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< m
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();   ///< body (or rod) to world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s
  /// m/s^2: the acceleration of the pin of a pinned body or rod, which drives its rotation (a
  /// coupled object's is used only for what it carries: the accelerations reported for its points
  /// and the pinned rods on it).
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// Prescribed kinematics of the vessel (coupled) points, in the order they appear in
/// System::points, and of the coupled and pinned bodies and rods.
struct CoupledKinematics {
  std::vector<Eigen::Vector3d> positions;   ///< world positions, m
  std::vector<Eigen::Vector3d> velocities;  ///< world velocities, m/s
  /// Optional orientation of the vessel at each coupled point (vessel-to-world rotation), used only
  /// to turn the directions of clamped line ends (Line::end_a, end_b). Empty: no rotation. Held
  /// constant within a coupling step.
  std::vector<Eigen::Matrix3d> orientations;
  /// Per coupled or pinned body, then per coupled or coupled-pinned rod, in deck order
  /// (DynamicModel::coupled_bodies(), coupled_rods()): their motion. Inside a step positions,
  /// velocities and accelerations vary linearly and the orientation turns at a constant rate
  /// (slerp) between the step's ends. Empty in a system without them.
  std::vector<RigidMotion> rigid;
};

/// What the time integrator did (cumulative over the state's life; DynamicModel::step and relax
/// add to it). Library code never prints: a caller reads this.
struct IntegratorLog {
  long steps = 0;              ///< mooring steps taken
  double last_step = 0.0;      ///< s, the last mooring step taken
  double min_step = 0.0;       ///< s, smallest mooring step taken (0 before the first)
  double max_step = 0.0;       ///< s, largest mooring step taken
  long newton_iterations = 0;  ///< GenAlpha: Newton corrections (solves with the iteration matrix)
  long residual_evaluations = 0;  ///< GenAlpha: force evaluations of the Newton residual
  long jacobians = 0;             ///< GenAlpha: Jacobian assemblies
  long factorizations = 0;        ///< GenAlpha: factorizations of the iteration matrix
  long rejected_steps = 0;  ///< GenAlpha with automatic steps: steps redone for the error estimate
  long force_evaluations = 0;  ///< every force evaluation of this state (stages, outputs, Newton)
  long step_halvings = 0;      ///< GenAlpha: steps halved because Newton did not converge
  std::string message;         ///< the last step halving (time, step, residual), "" if none
};

namespace detail {
struct SplineEnds;        // src/dynamics/bending.hpp
struct ImplicitWork;      // src/dynamics/implicit.hpp
struct DynamicWorkspace;  // src/dynamics/workspace.hpp
struct GenAlphaMemory;    // src/dynamics/implicit.hpp
class RigidSystem;        // src/dynamics/body.hpp
}  // namespace detail

/// The generalized-alpha integrator's discrete states (TimeScheme::GenAlpha; empty for the explicit
/// schemes and before the first step): the algorithmic acceleration a_n and the three before it
/// (the predictor's history), the last step and how many equal steps led to it, the next automatic
/// step, and the Jacobian that its modified Newton iteration keeps from step to step with the step
/// it was factored for. Together with x they make a GenAlpha run continue bit for bit: a copy of a
/// DynamicState, module::ContinuousStates and checkpoints carry it. Opaque (its layout is the
/// integrator's, src/dynamics/implicit.hpp); valid only for the x it was left at: a state whose x
/// was changed otherwise (relax, solve_static, a caller) starts again from M^-1 F.
class GenAlphaHistory {
 public:
  bool empty() const { return memory_.get() == nullptr; }
  /// Forgets the history (storage kept): the next step starts again from M^-1 F.
  void clear();
  void swap(GenAlphaHistory& other) noexcept { memory_.swap(other.memory_); }
  detail::GenAlphaMemory* memory() const { return memory_.get(); }
  detail::GenAlphaMemory& ensure() { return memory_.ensure(); }

 private:
  detail::DeepHandle<detail::GenAlphaMemory> memory_;
};

/// A rigid body at the last force evaluation (world frame; docs/theory.md, "Rigid bodies").
struct BodyResult {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();              ///< reference point, m
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();       ///< body to world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();              ///< of the reference point, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      ///< rad/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();          ///< m/s^2 (free bodies)
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< rad/s^2 (free bodies)
  /// Net load about the reference point without the inertial terms: weight, buoyancy, drag,
  /// external loads and everything attached (N, N m).
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  /// Mass matrix about the reference point (translation, rotation; world frame), kg and kg m^2:
  /// the body's mass, inertia and added mass with everything attached (its points with their line
  /// ends, its rods: a pinned rod as the lump at its pin, theory (R12)).
  Eigen::Matrix<double, 6, 6> mass = Eigen::Matrix<double, 6, 6>::Zero();
  /// Coupled and pinned bodies: the load of the body (with everything on it) on what moves it,
  /// about the reference point (N, N m; docs/theory.md, (R14)). Coupled: force and moment above.
  /// Pinned: the pin's force with the inertia of the free rotation, force + inertial - M_tr
  /// alpha (no moment). Neither holds the inertia -M a of the prescribed translation. Else zero.
  Eigen::Vector3d reaction_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d reaction_moment = Eigen::Vector3d::Zero();
};

/// A rod at the last force evaluation (world frame; docs/theory.md, "Rods").
struct RodResult {
  std::vector<Eigen::Vector3d> node_positions, node_velocities;  ///< N+1 nodes, end A first
  /// Per node: weight, buoyancy, drag, seabed contact and (end nodes) the attached lines, N.
  std::vector<Eigen::Vector3d> node_forces;
  std::vector<Eigen::Matrix3d> node_masses;              ///< per node: mass and added mass, kg
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit vector from end A to end B
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      ///< rad/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();          ///< of end A, m/s^2
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< rad/s^2
  /// Net load about end A without the inertial terms (N, N m), with the end moments (buoyancy of
  /// the end caps, waterplane) and the rotating inertia's gyroscopic moment.
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  /// Mass matrix about end A (translation, rotation), kg and kg m^2.
  Eigen::Matrix<double, 6, 6> mass = Eigen::Matrix<double, 6, 6>::Zero();
  /// Moment of the end caps' and the waterplane's hydrostatics (theory (R6)), N m.
  Eigen::Vector3d end_moment = Eigen::Vector3d::Zero();
  double submerged = 0.0;  ///< submerged length over the rod's length, -
  /// Coupled and coupled-pinned rods: the load on what moves end A, about end A, as
  /// BodyResult::reaction_force and reaction_moment (N, N m). Else zero.
  Eigen::Vector3d reaction_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d reaction_moment = Eigen::Vector3d::Zero();
};

/// One line end detached by a failure (System::failures; docs/theory.md, "Line failure").
struct FailureEvent {
  int failure = 0;       ///< index into System::failures
  int line = 0;          ///< index into System::lines
  bool end_b = false;    ///< the end that detached: false end A, true end B
  double time = 0.0;     ///< s: the end of the coupling step at which it detached
  double tension = 0.0;  ///< N: the tension at that end then (its end node's net force), before
  bool operator==(const FailureEvent&) const = default;
};

/// Results of the last force evaluation of a DynamicState (at its time, x and coupled kinematics),
/// for outputs: derived from the state and rewritten by every evaluation (evaluate, step, relax,
/// solve_static, state_derivative), so not part of the state (not checkpointed, not compared).
/// Sized by DynamicModel::make_state; read through DynamicState::results().
struct DynamicResults {
  std::vector<std::vector<Eigen::Vector3d>> node_positions;   ///< per line, N+1 nodes
  std::vector<std::vector<Eigen::Vector3d>> node_velocities;  ///< per line
  /// Per line (zero at prescribed ends).
  std::vector<std::vector<Eigen::Vector3d>> node_accelerations;
  std::vector<std::vector<Eigen::Vector3d>> node_forces;  ///< per line: net force on each node, N
  /// Per line: (tension + damping) along each segment, N.
  std::vector<std::vector<double>> segment_tensions;
  /// Per line, N+1 nodes: the bending moment vector (world frame, N m; EI times the curvature
  /// vector of the spline through the nodes, eq. 21-24). Zero for lines without bending stiffness.
  /// Entry 0 is the moment at the line root (end A), eq. 33.
  std::vector<std::vector<Eigen::Vector3d>> node_moments;
  // The point arrays hold System::points, then one entry per System::failures entry: the free end
  // that failure makes (at the origin, at rest and without force until it fails).
  std::vector<Eigen::Vector3d> point_forces;         ///< per point: net force (see header), N
  std::vector<Eigen::Vector3d> point_positions;      ///< per point, m
  std::vector<Eigen::Vector3d> point_velocities;     ///< per point, m/s
  std::vector<Eigen::Vector3d> point_accelerations;  ///< per point, m/s^2
  std::vector<BodyResult> bodies;                    ///< per System::bodies entry
  std::vector<RodResult> rods;                       ///< per System::rods entry
};

/// The state of a simulation: time, continuous states x, coupled kinematics (and the optional
/// external node loads, an input like them) and the discrete states. A copy of these members
/// continues bit for bit. Attached to it, and not part of it: the results of its last evaluation
/// (results()), what the integrator did (integrator) and the work storage (workspace). Made by
/// DynamicModel::make_state().
struct DynamicState {
  double time = 0.0;  ///< s
  /// Continuous states (paper eq. 35): per line, the interior node positions then velocities (3
  /// (N-1) each); then per free point its position and velocity; then per viscoelastic line the
  /// strain of each segment's static spring (N values, docs/theory.md, Section 18); then per VIV
  /// line the phase of the lift on each interior node (N-1 values, rad, docs/theory.md, Section
  /// 21); then per SYROPE line the mean tension of each segment, then the largest mean tension of
  /// each (N values each, N; docs/theory.md, Section 22); then per System::failures entry the
  /// position and velocity of the free end it makes (zero until it fails).
  Eigen::VectorXd x;
  CoupledKinematics coupled;  ///< coupled-point kinematics at `time`

  /// Optional external loads on the line nodes (the hydrodynamic loads h of paper eq. 32, computed
  /// by another code): per line, N+1 forces in N (world frame), added to each node's net force in
  /// every evaluation of this state (an end node's load goes to its point). Empty: none. Not used
  /// by solve_static. A non-empty array of the wrong shape makes evaluate, step, relax and
  /// state_derivative throw InputError.
  std::vector<std::vector<Eigen::Vector3d>> external_node_forces;

  /// Seabed friction: per line node, the point it sticks to (a discrete state, updated after every
  /// mooring step; equal to the node's position when it is off the seabed or sliding freely).
  std::vector<std::vector<Eigen::Vector3d>> friction_anchors;
  /// Line failures (System::failures): the line ends detached so far, in the order they detached.
  /// A discrete state, changed only at the end of a coupling step (DynamicModel::step); empty
  /// before the first failure.
  std::vector<FailureEvent> failures;
  /// Per line, the points its ends A and B hang on now (indices into the DynamicResults point
  /// arrays: a detached end's is its failure's free end). Follows from `failures` (DynamicModel::
  /// attach_line_ends); empty when the model has no failures.
  std::vector<std::array<int, 2>> line_ends;
  /// GenAlpha: the integrator's discrete states (see GenAlphaHistory).
  GenAlphaHistory genalpha;
  /// Waves (Environment::waves): per line, its nodes' fluid kinematics on the sea state's time grid
  /// (WaveTrack), sampled where the nodes were when each grid time was first needed, so discrete
  /// states too; empty before the first force evaluation in waves. Cleared by relax() (dynamic
  /// relaxation runs in still water).
  std::vector<WaveTrack> wave_tracks;

  /// The results of the last force evaluation (DynamicResults; empty before make_state).
  const DynamicResults& results() const {
    const DynamicResults* r = results_.get();
    return r != nullptr ? *r : no_results();
  }
  DynamicResults& results() {
    DynamicResults* r = results_.get();
    return r != nullptr ? *r : results_.ensure();
  }

  /// What the time integrator did: steps taken, Newton work, step halvings (GenAlpha).
  IntegratorLog integrator;
  /// Work storage of the integrators and of the force evaluation (the Runge-Kutta stages, the last
  /// evaluation's inputs, the bending splines, GenAlpha's iteration matrix; src/dynamics/
  /// workspace.hpp), so that a step allocates nothing. Not part of the state: a state whose
  /// workspace is empty steps bit for bit as one whose workspace is filled.
  detail::DeepHandle<detail::DynamicWorkspace> workspace;

 private:
  static const DynamicResults& no_results();
  detail::DeepHandle<DynamicResults> results_;
};

struct ForceJacobian;  // moorsim/force_jacobian.hpp

/// Summary of the initial-condition phase. Of the dynamic relaxation: status Converged when it met
/// threshIC before TmaxIC, MaxIterations when TmaxIC passed first; iterations are its checks dtIC
/// apart and the residual the largest relative change of an end tension between the last two (-).
/// Of the static start (InitialCondition::Static) that converged: the static solve's status,
/// Newton iterations and residual (N). InvalidInput (the default) when neither ran (a catenary
/// start, or TmaxIC 0).
struct InitialConditionSummary : SolverSummary {
  bool relaxed = false;       ///< dynamic relaxation ran
  double simulated_time = 0;  ///< s of relaxation
  int lines_straight = 0;     ///< lines whose catenary start failed and started straight
};

/// Settings of the static solve of the lumped-mass model (paper Section 3.4).
struct LumpedMassStaticsOptions {
  double force_tolerance = 1e-6;  ///< convergence: max |net force| on any free node or point, N
  int max_iterations = 200;       ///< Newton iterations in all, continuation steps included
  bool continuation = true;       ///< fall back to the artificial-force continuation of eq. 27-28
  /// Newton stalls (and hands over to the continuation) when this many iterations in a row leave
  /// the residual above half its value at the last such halving (>= 1).
  int stall_iterations = 60;
  /// Start from catenary shapes whose chords match the stretched segment lengths (see
  /// docs/theory.md); off: start from the state's positions as they are.
  bool taut_start = true;
  /// Throws InputError naming the violated setting (DynamicModel::solve_static calls it first).
  void validate() const;
};

/// Summary of a static solve of the lumped-mass model: Newton iterations, and the residual the
/// largest |net force| on a free node or point, N.
struct LumpedMassStaticsSummary : SolverSummary {
  /// Values of beta (eq. 27) solved for; 0 when plain Newton converged.
  int continuation_steps = 0;
};

/// The immutable lumped-mass model of a system. Thread-compatible: many states may be advanced
/// concurrently.
class DynamicModel {
 public:
  /// Validates the system and the options; throws InputError naming the bad value.
  DynamicModel(System system, DynamicsOptions options);

  const System& system() const { return system_; }
  const DynamicsOptions& options() const { return options_; }
  /// Size of DynamicState::x.
  Eigen::Index state_size() const { return state_size_; }
  /// Index of the vessel points (order of CoupledKinematics).
  const std::vector<int>& coupled_points() const { return coupled_points_; }
  /// Indices into System::bodies of the coupled and pinned bodies, and into System::rods of the
  /// coupled and coupled-pinned rods, in deck order: CoupledKinematics::rigid holds the bodies'
  /// motions, then the rods'.
  const std::vector<int>& coupled_bodies() const { return coupled_bodies_; }
  const std::vector<int>& coupled_rods() const { return coupled_rods_; }
  /// Number of CoupledKinematics::rigid entries: coupled_bodies() and coupled_rods() together.
  std::size_t coupled_rigid_count() const { return coupled_bodies_.size() + coupled_rods_.size(); }
  /// The deck's poses of the coupled bodies and rods, at rest (CoupledKinematics::rigid).
  std::vector<RigidMotion> deck_rigid_motion() const;
  /// The name of the state x[k] of a body or rod ("body 2 quaternion w (-)", "rod 1 axis x (-)"),
  /// "" for the states of lines and points.
  std::string rigid_state_name(Eigen::Index k) const;
  /// Throws InputError unless `k` has coupled_rigid_count() finite motions whose orientations are
  /// rotations (orthonormal within 1e-6, determinant +1); `time` (s) is named in the message
  /// unless it is NaN.
  void check_rigid(const CoupledKinematics& k, double time) const;

  /// Coupled-point kinematics of a rigid vessel at `pose` moving with zero velocity; the coupled
  /// bodies and rods (CoupledKinematics::rigid) at their deck poses moved with the vessel.
  CoupledKinematics vessel_kinematics(const Pose& pose) const;

  /// A state with every line on its catenary between the points' deck positions (free points where
  /// the deck puts them, coupled points at `coupled`), at rest. Lines whose catenary fails start
  /// straight.
  DynamicState make_state(const CoupledKinematics& coupled,
                          InitialConditionSummary* summary = nullptr) const;

  /// Dynamic relaxation (MoorDyn's IC generation): simulates with the coupled points held and drag
  /// scaled by CdScaleIC until the end tensions change by less than threshIC between checks dtIC
  /// apart, or TmaxIC passes. Time is reset to 0 afterwards. It steps as a run of coupling steps
  /// `dt_coupling` would (step_within()), so that a dtM that stepping reduces to a stable step is
  /// reduced here too. Throws InputError unless dt_coupling is positive and finite.
  InitialConditionSummary relax(DynamicState& state, double dt_coupling) const;

  /// The initial condition the options choose (DynamicsOptions::initial_condition): nothing for
  /// Catenary, relax() for DynamicRelaxation (when TmaxIC > 0), solve_static() for Static (with
  /// relax() as the fallback when it does not converge). Leaves the state at rest at t = 0.
  /// `dt_coupling` is the coupling step of the run that follows (see relax()).
  InitialConditionSummary initialize(DynamicState& state, double dt_coupling) const;

  /// Evaluates the state derivative at (state.time, state.x, state.coupled) and fills the state's
  /// results().
  void evaluate(DynamicState& state) const;

  /// evaluate(), unless the results already are those of (state.x, state.coupled): the last
  /// force evaluation of `state` was an evaluate() (or the end of a step()) at bitwise the same x
  /// and coupled kinematics, without external node forces then and now (DynamicState::evaluated_).
  /// Returns true when it evaluated. What calc_output at the inputs of the last step needs.
  bool ensure_evaluated(DynamicState& state) const;

  /// The state derivative dx/dt (paper eq. 36 for the line nodes, and the free points) at time `t`
  /// for the states `x` and the coupled kinematics `coupled`, with the external node forces of
  /// `work` and unscaled drag. `work` is a state made by make_state() for this model; its results
  /// fields are overwritten with this evaluation, `dxdt` is resized to state_size(). Throws
  /// InputError for inputs of the wrong size.
  void state_derivative(double t, const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                        Eigen::VectorXd& dxdt, DynamicState& work) const;

  /// Static equilibrium of the lumped-mass model with the coupled points where `state` has them
  /// (paper Section 3.4): Newton on the nodal force residual (tension, weight and buoyancy, seabed
  /// contact; no velocity terms) with the analytic tangent stiffness (block tridiagonal per line,
  /// coupled through free points), a line search, and, when plain Newton fails, the
  /// artificial-force continuation of eq. 27-28 (beta from 1 to 0). Starts from the state's
  /// positions (the catenary start of make_state); leaves the state at rest and re-evaluated.
  /// With free or pinned bodies and rods: Newton on their degrees of freedom (the net load on each
  /// to the force tolerance, N and N m, or 1e-9 of the largest load), each evaluation a solve of
  /// the lines with what they carry held (docs/theory.md, Section 10, (S1)).
  LumpedMassStaticsSummary solve_static(DynamicState& state,
                                        const LumpedMassStaticsOptions& options = {}) const;

  /// Advances by `dt_coupling` with the coupled points moving linearly from state.coupled to `next`
  /// (velocities of `next` taken as given). Sub-steps with the mooring step, reduced so that
  /// dt_coupling holds a whole number of them. Throws SolverError if the state becomes non-finite
  /// (naming line, node, time and the largest stable step).
  /// At the step's end, the failures whose condition is met detach their line ends (state.failures,
  /// docs/theory.md, "Line failure"), and the state is evaluated again.
  void step(DynamicState& state, const CoupledKinematics& next, double dt_coupling) const;

  /// Line failures: detaches the line ends of every failure whose time has come (state.time at or
  /// after its time) or whose tension limit one of its ends has reached (in the last evaluation),
  /// in the order of System::failures; each becomes a free end at the point's position, moving
  /// with its velocity. Returns true when any detached (the state is then not evaluated). step()
  /// calls it.
  bool apply_failures(DynamicState& state) const;
  /// Sets state.line_ends from state.failures (InputError for events that do not fit the model).
  void attach_line_ends(DynamicState& state) const;

  /// The mooring step actually used for a coupling step (dtM reduced to divide dt_coupling).
  double substep(double dt_coupling) const;
  /// The step that integrating over `span` takes when it steps as coupling steps of `dt_coupling`
  /// would: substep(dt_coupling), reduced so that `span` holds a whole number of steps (exactly
  /// substep(dt_coupling) when span is dt_coupling). The one rule of step() and relax(). Throws
  /// InputError unless both are positive and finite.
  double step_within(double span, double dt_coupling) const;

  /// Largest stable explicit step estimated from all stiff terms (axial waves with internal
  /// damping, seabed stiffness and damping) for the configured scheme, and a description of the
  /// limiting term.
  double stable_step_estimate(std::string* limiting_term = nullptr) const;

  /// The explicit schemes' mooring step before it is reduced to divide a coupling step: dtM, or
  /// with DynamicsOptions::auto_time_step, auto_step_safety * stable_step_estimate(). For GenAlpha,
  /// dtM (the fixed step, or the first step tried when automatic).
  double mooring_step() const;

  /// Analytic Jacobian of the nodal forces (docs/theory.md, "Implicit time integration"): tension
  /// (and the tension curve; zero in compression), internal damping, Morison drag normal and
  /// tangential relative to the current, seabed contact (flat, sloped, grid) and the sticking
  /// friction spring; weight and external loads have none. Sliding friction and bending stiffness
  /// are not in it. Evaluates `state` first (its results are refreshed).
  ForceJacobian force_jacobian(DynamicState& state) const;

  /// Value of an output channel from the last evaluation of `state`. Throws InputError for a
  /// channel naming an unknown line, node or point.
  double channel_value(const DynamicState& state, const OutputChannel& channel) const;

  /// Per line, from the last evaluation of `state`: the stretched length (the sum of the segment
  /// lengths, a slack segment counting its unstretched length), the largest segment strain and
  /// tension, and the unstretched length of the segments whose both nodes touch the seabed
  /// (LineStretch). Check them with plausibility_warnings().
  std::vector<LineStretch> line_stretch(const DynamicState& state) const;
  /// The same into `out` (its storage reused: no allocation once it holds every line).
  void line_stretch(const DynamicState& state, std::vector<LineStretch>& out) const;

  /// Per-line precomputed data (public for tests and benchmarks; see docs/theory.md).
  struct LineData {
    int segments = 0;
    double segment_length = 0;  ///< unstretched, m
    double ea = 0;              ///< N
    double damping = 0;         ///< BA in N s (from the ratio when given negative)
    double diameter = 0;
    /// Width of the seabed contact (kBot and cBot act per unit area), m: the diameter, or for a
    /// line without one (MAP's Diam 0, a line given by its weight in water) that of a solid steel
    /// rod of its mass, sqrt(4 m / (pi kSteelDensity)).
    double contact_diameter = 0;
    double mass_per_length = 0;
    double added_mass_normal = 0, added_mass_axial = 0;
    double drag_normal = 0, drag_axial = 0;
    std::vector<TensionStrainPoint> tension_curve;
    double bending_stiffness = 0;  ///< EI in N m^2, 0 when bending is off
    LineEnd end_a, end_b;          ///< bending end conditions (directions normalised)
    int anchor = 0, fairlead = 0;  ///< point indices
    Eigen::Index offset = 0;       ///< start of this line's states in x
    /// Viscoelastic lines (LineType::viscoelastic(); `ea` is then the static stiffness): the
    /// dynamic stiffness EA_D and its slope over the mean tension, the dynamic spring's damping
    /// BA_D (N s), and the start in x of the segments' static-spring strains (-1: elastic line).
    double ea_dynamic = 0, ea_dynamic_slope = 0, damping_dynamic = 0;
    Eigen::Index viscoelastic_offset = -1;
    /// VIV lines (LineType::viv(); docs/theory.md, Section 21): the lift on an interior node per
    /// unit speed squared, 1/2 rho D Cl l (N s^2/m^2), the synchronization model's shedding rates
    /// per unit speed at the centre and half-width of its range, 2 pi cF / D and 2 pi dF / D
    /// (rad/m), and the start in x of the interior nodes' lift phases (-1: no VIV).
    double viv_lift_full = 0, viv_rate_center = 0, viv_rate_range = 0;
    Eigen::Index viv_offset = -1;
    /// SYROPE lines and lines with a damping table (docs/theory.md, Section 22), whose segments
    /// take the rope model (`rope`): the SYROPE model with the start in x of its states (per
    /// segment the mean tension, then per segment the largest mean tension so far, N; -1: not a
    /// SYROPE line) and the line's initial largest mean tension (Line::syrope_max_tension); the
    /// damping table extended to every rate (empty: linear damping `damping`, which is then the
    /// table's steepest slope for the step estimates). A SYROPE line's `damping` is BA_s and
    /// `damping_dynamic` BA_D, its `tension_curve` the static curve at its initial state.
    SyropeModel syrope;
    Eigen::Index syrope_offset = -1;
    double syrope_initial_max = 0;
    std::vector<DampingRatePoint> damping_curve;
    bool rope = false;
  };
  const std::vector<LineData>& lines() const { return lines_; }
  /// The bodies and rods (src/dynamics/body.hpp), null in a system without any.
  const detail::RigidSystem* rigid_system() const { return rigid_.get(); }

 private:
  void derivative(double t, const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                  Eigen::VectorXd& dxdt, DynamicState& out, double drag_scale) const;
  // Advances by `span` with the steps of coupling steps `dt_coupling` (step_within()).
  void integrate(DynamicState& state, const CoupledKinematics& next, double span,
                 double dt_coupling, double drag_scale) const;
  void check_finite(const DynamicState& state) const;
  void update_friction_anchors(DynamicState& state, const CoupledKinematics& coupled) const;
  void check_external_forces(const DynamicState& state) const;
  /// The spline end conditions of a line with bending: clamped tangents in the world frame (turned
  /// with the vessel at a vessel point, by `coupled`'s orientations).
  detail::SplineEnds spline_ends(const LineData& line, const CoupledKinematics& coupled) const;
  // Generalized-alpha over one coupling step (implicit.cpp), and the block Jacobian of the forces
  // at the last evaluation in `evaluated` (jacobian.cpp).
  void integrate_implicit(DynamicState& state, const CoupledKinematics& next, double span,
                          double dt_coupling, double drag_scale) const;
  void assemble_jacobian(const DynamicState& evaluated, double drag_scale,
                         detail::ImplicitWork& work) const;
  /// The Jacobian blocks of the bodies' and rods' degrees of freedom (rigid_jacobian.cpp): finite
  /// differences of the derivative at (t, x, coupled) whose value is `dxdt`, added to the
  /// assembly of assemble_jacobian. The state's results are those of a perturbed x afterwards.
  void assemble_rigid_jacobian(double t, const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                               const Eigen::VectorXd& dxdt, double drag_scale, DynamicState& s,
                               detail::ImplicitWork& work) const;
  double initial_mooring_step() const;
  /// The static solve of the lines and free points with the bodies and rods held where the state
  /// has them (lumped_mass_statics.cpp), and Newton on the bodies' and rods' degrees of freedom
  /// around it (rigid_statics.cpp).
  LumpedMassStaticsSummary solve_line_static(DynamicState& state,
                                             const LumpedMassStaticsOptions& options) const;
  LumpedMassStaticsSummary solve_rigid_static(DynamicState& state,
                                              const LumpedMassStaticsOptions& options) const;
  /// The largest explicit step the quadratic drag allows at `state`'s velocities (infinite without
  /// drag); automatic explicit steps stay below auto_step_safety times it.
  double drag_step_limit(const DynamicState& state, double drag_scale) const;
  static void record_explicit_steps(IntegratorLog& log, double h, int steps);

  System system_;
  DynamicsOptions options_;
  std::vector<LineData> lines_;
  std::vector<int> coupled_points_;
  std::vector<int> coupled_bodies_, coupled_rods_;  ///< see coupled_bodies()
  /// Bodies and rods (body.cpp): their states follow the free points' in x. Null without any.
  std::shared_ptr<const detail::RigidSystem> rigid_;
  bool has_syrope_ = false;                ///< some line takes the SYROPE model (rope.hpp)
  std::vector<int> coupled_index_;         ///< per point: index in CoupledKinematics or -1
  std::vector<Eigen::Index> free_offset_;  ///< per point: offset of its states in x or -1
  Eigen::Index state_size_ = 0;
  double mooring_step_ = 0.0;  ///< see mooring_step()
  /// drag_step_limit's terms: `nodes` velocity 3-vectors in x from `velocity`, whose drag damps at
  /// per_speed (2 D / m, 1/m) times their speed; one per line (its interior nodes) and free point.
  struct DragRate {
    Eigen::Index velocity = 0, nodes = 0;
    double per_speed = 0.0;
  };
  std::vector<DragRate> drag_rates_;
  double max_current_ = 0.0;                    ///< the fastest current speed, m/s
  std::vector<Eigen::Vector3d> point_applied_;  ///< per point: Point::applied_force, N
};

}  // namespace moorsim
