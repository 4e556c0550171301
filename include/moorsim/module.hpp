// moorsim: the module interface of the lumped-mass model (paper Section 4, the FAST modularization
// framework's loose coupling; docs/api-cpp.md and docs/coupling.md).
//
// A coupled code (the "glue code") owns the data of one module instance as explicit values:
// parameters p (constant), continuous states x (eq. 35), constraint states z (eq. 34), other states
// (work arrays and results derived from the others), inputs u (eq. 32) and outputs y (eq. 33). The
// functions read them and write only what their signature says:
// - init() builds p, an initial guess of u, x, z, other and y;
// - update_states() advances x from t to t + dt (dt = p.options.coupling_step) with the inputs
//   given at several times, interpolated or extrapolated linearly over the step;
// - calc_output() computes y at (t, u, x): x is never modified, so calling it again with other
//   trial inputs changes nothing (the glue code iterates on u);
// - linearize() gives dX/dx, dX/du, dY/dx, dY/du at an operating point;
// - save_checkpoint()/restore_checkpoint() turn (t, u, x, z) into bytes and back;
// - end() releases everything.
// The results depend only on the arguments: `other` is scratch space (any OtherStates may be
// passed, it is rebuilt when it was not made for p's model), so stepping a copy of x gives
// bit-identical results and instances never interfere. One instance must not be used by two threads
// at once; distinct instances (even sharing one DynamicModel, which is immutable) may run
// concurrently.
//
// Units and frames are those of moorsim/model.hpp: SI, world frame with z up.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/dynamics_options.hpp"

namespace moorsim::module {

/// Settings of a module instance.
struct ModuleOptions {
  /// The coupling step dt, s (> 0): update_states() advances from t to t + dt, sub-stepping with
  /// the model's mooring step (DynamicsOptions::time_step, reduced to divide dt).
  double coupling_step = 0.01;
  /// Find the initial state by dynamic relaxation (DynamicModel::relax) when the model's options
  /// ask for it (initial_condition DynamicRelaxation and ic_max_time > 0); off: start from the
  /// catenary shapes.
  bool relax = true;
  /// Throws InputError naming the violated constraint.
  void validate() const;
};

/// Parameters p: constant for the whole run.
struct Parameters {
  std::shared_ptr<const DynamicModel> model;  ///< the immutable lumped-mass model
  ModuleOptions options;
  /// Output channels reported in Outputs::channels (e.g. a deck's OUTPUTS), in this order.
  std::vector<OutputChannel> channels;
  /// Hash of everything in the model that affects its motion (the system's numbers and the
  /// dynamics options), written into checkpoints: see model_identity().
  std::uint64_t model_identity = 0;
};

/// Continuous states x (paper eq. 35): per line the interior node positions r_2..N then velocities,
/// 3 (N-1) each, then per free point its position and velocity (DynamicState::x's layout), in m and
/// m/s.
///
/// With seabed friction (Environment::friction_axial or friction_transverse > 0) the state also
/// carries the friction anchors: per line N+1 points where the grounded nodes stick (m, world
/// frame), updated once per mooring step (a discrete state in FAST's terms, with no differential
/// equation; carried here so that a copy of the states is the complete state). Empty: every node
/// sticks where it is (the start of DynamicModel::make_state); without friction they stay empty.
/// Linearization holds them fixed.
///
/// With TimeScheme::GenAlpha it also carries the integrator's history (GenAlphaHistory: the
/// algorithmic accelerations, the last steps and the Jacobian its modified Newton keeps), which a
/// GenAlpha step hands to the next; with it a copy of the states, or a checkpoint, continues bit
/// for bit. Empty: the next step starts from M^-1 F (init leaves it empty; an update_states that
/// throws clears it).
///
/// To add a discrete state (e.g. of a body, a rod or a failed line): a member here and in
/// DynamicState, copied in detail::load_states and after the step in update_states, checked in
/// detail::check_states, and written and read by save_checkpoint/restore_checkpoint (a new
/// kCheckpointVersion); docs/architecture.md, "State, results and workspace".
///
/// With line failures (System::failures) it carries the line ends detached so far
/// (DynamicState::failures), a discrete state that update_states extends at the end of a step
/// where a failure happens; empty before the first.
struct ContinuousStates {
  Eigen::VectorXd x;
  std::vector<std::vector<Eigen::Vector3d>> friction_anchors;
  GenAlphaHistory genalpha;
  std::vector<FailureEvent> failures;
  /// Waves: the line nodes' wave kinematics on the sea's time grid (DynamicState::wave_tracks).
  std::vector<WaveTrack> wave_tracks;
};

/// One element of a line's cubic spline (paper eq. 22): q(s) = a + b s + c s^2 + d s^3 for s from 0
/// at node i to the chord length |r_{i+1} - r_i| at node i+1 (world frame, m and m/m^k).
struct SplineElement {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero(),
                  c = Eigen::Vector3d::Zero(), d = Eigen::Vector3d::Zero();
};

/// Constraint states z (paper eq. 34): the coefficients A, B, C, D of the cubic spline through the
/// nodes of every line with bending stiffness (eq. 20-24; per line N elements, empty for a line
/// without bending). The constraint Z_R = 0 (eq. 30) is the spline's tridiagonal system, linear in
/// z for given x, so moorsim solves it exactly (directly, not iteratively) at every evaluation;
/// update_states returns z at t + dt and calc_output reads x only (z follows from it).
struct ConstraintStates {
  std::vector<std::vector<SplineElement>> splines;
};

/// Inputs u (paper eq. 32).
struct Inputs {
  /// r_1 and its velocity for every coupled (vessel) point, in the order of
  /// DynamicModel::coupled_points(): world positions in m and velocities in m/s. Optionally the
  /// vessel's orientation at each point (CoupledKinematics::orientations: vessel-to-world rotation
  /// matrices, one per coupled point, or none), which turns the clamped line ends there; it is held
  /// over a step at its value at the step's start (interpolate_inputs does not interpolate it: it
  /// takes the earlier input's), and linearize() holds it fixed.
  /// The coupled and pinned bodies and rods move as coupled.rigid says (one RigidMotion per
  /// DynamicModel::coupled_bodies() then coupled_rods() entry; required when the model has them):
  /// interpolate_inputs interpolates them (the orientation at a constant rate about one axis,
  /// moorsim/dynamics.hpp's interpolate rule), linearize() perturbs them.
  CoupledKinematics coupled;
  /// Optional external loads h on the line nodes, e.g. from a hydrodynamics code (in addition to
  /// the model's own drag, weight and buoyancy): per line, N+1 forces (node 0 = end A ... N = end
  /// B), in N, world frame. Empty: none. Inside a step the loads are held at the mean of their
  /// values at the step's two ends.
  std::vector<std::vector<Eigen::Vector3d>> node_loads;
};

/// Other states: values derived from p, x, z and u (the last evaluation's node forces, tensions,
/// accelerations) and the integrator's work arrays. Scratch space: the functions overwrite it, and
/// rebuild it when it was not made for the parameters' model. Stepping with the same OtherStates
/// is what lets a step take its first stage from the last evaluation, calc_output at the inputs of
/// the last update_states reuse that step's final evaluation, and GenAlpha keep its factors of the
/// iteration matrix; nothing is allocated once it is sized. GenAlpha's history itself is in
/// ContinuousStates.
struct OtherStates {
  DynamicState work;                 ///< the state the last call evaluated
  std::uint64_t model_identity = 0;  ///< identity of the model `work` was made for (0: none)
  Inputs input_start_, input_end_;   ///< update_states: the inputs at t and t + dt (work storage)
};

/// Outputs y (paper eq. 33).
struct Outputs {
  /// Per coupled point: the net force on it, N (world frame): the attached line ends' net forces
  /// (tension, damping and their share of weight, drag and contact) plus the point's own weight,
  /// buoyancy, drag and external force (moorsim/dynamics.hpp's convention) - the force the mooring
  /// applies to the vessel there.
  std::vector<Eigen::Vector3d> coupled_forces;
  /// Per coupled point: the moment about the point, N m (world frame): the bending moments of the
  /// line ends clamped there (zero for pinned ends and lines without bending stiffness).
  std::vector<Eigen::Vector3d> coupled_moments;
  /// Per line: the bending moment at the line root (end A, node 0), N m, world frame (eq. 33's
  /// m_bx, m_by: the vector is perpendicular to the first element, so its two components in that
  /// element's frame are m_bx and m_by). Zero for a pinned root or a line without bending.
  std::vector<Eigen::Vector3d> root_moments;
  /// Per coupled or pinned body, then per coupled or coupled-pinned rod (CoupledKinematics::rigid's
  /// order): the load of the object on what moves it, about its reference point (a rod: end A), N
  /// and N m, world frame (BodyResult::reaction_force, reaction_moment; docs/theory.md (R14),
  /// (R15)): its weight, buoyancy, drag, external loads and everything attached (the line ends'
  /// forces and their moments), without the inertia of the prescribed motion.
  std::vector<Eigen::Vector3d> rigid_forces, rigid_moments;
  /// Per line, the N+1 node positions r_1..N+1 (m) and velocities (m/s), world frame.
  std::vector<std::vector<Eigen::Vector3d>> node_positions;
  std::vector<std::vector<Eigen::Vector3d>> node_velocities;
  /// Values of Parameters::channels.
  std::vector<double> channels;
};

/// What init() needs.
struct InitInput {
  std::shared_ptr<const DynamicModel> model;  ///< required
  /// Coupled-point kinematics at `time`; empty: the points' deck positions (the vessel at the zero
  /// pose) at rest.
  CoupledKinematics coupled;
  double time = 0.0;  ///< the initial time t0, s
  ModuleOptions options;
  std::vector<OutputChannel> channels;  ///< see Parameters::channels
};

/// What init() reports.
struct InitOutput {
  InitialConditionSummary initial;  ///< the initial-condition phase
  std::vector<std::string> channel_names, channel_units;
};

/// Largest deviation from orthonormality accepted in an orientation: max_ij |(R^T R - I)_ij|.
inline constexpr double kOrientationTolerance = 1e-6;

/// True when `r` is a rotation matrix as CoupledKinematics::orientations needs: finite, orthonormal
/// within kOrientationTolerance and with a positive determinant (+1 within the tolerance, not a
/// reflection). Otherwise false, with what is wrong in *why (when not null), e.g. "R^T R differs
/// from the identity by 0.21 (tolerance 1e-06)".
bool is_rotation(const Eigen::Matrix3d& r, std::string* why = nullptr);

/// Hash (64-bit FNV-1a) of the model's canonical description: every field of its system
/// (environment with current, slope, seabed grid and friction; line types; points; lines with their
/// end conditions) and of its dynamics options, each field listed once for this and for the
/// checkpoints (src/model/fields.hpp, src/dynamics/options_fields.hpp). Left out, on purpose, are
/// only the fields that cannot change a trajectory: names, source locations, warnings, output
/// flags and the output interval. Two models with equal identities give the same trajectories.
std::uint64_t model_identity(const DynamicModel& model);

/// Builds the parameters of an instance without initial states (for restore_checkpoint into a new
/// instance). Validates the options and the channels; throws InputError.
Parameters make_parameters(std::shared_ptr<const DynamicModel> model,
                           const ModuleOptions& options = {},
                           std::vector<OutputChannel> channels = {});

/// Init: the parameters, an initial guess of the inputs (InitInput::coupled), the initial states
/// (catenary start, then dynamic relaxation with the coupled points held when the options ask for
/// it; the line nodes at rest) and the outputs at t0. Throws InputError for invalid input.
void init(const InitInput& in, Parameters& p, Inputs& u, ContinuousStates& x, ConstraintStates& z,
          OtherStates& other, Outputs& y, InitOutput& out);

/// Inputs at time `t` from inputs given at several (distinct) times: a copy of the input whose
/// time equals t (to 1e-12 max(1 s, |t|), a rounding), the input itself when only one is given,
/// otherwise linear interpolation between the two given times around t, or linear extrapolation
/// from the two nearest when t lies outside them. All inputs must have node loads or none. Throws
/// InputError.
Inputs interpolate_inputs(std::span<const Inputs> inputs, std::span<const double> input_times,
                          double t);
/// The same into `out`, whose storage is reused (no allocation once it has the inputs' shape).
void interpolate_inputs(std::span<const Inputs> inputs, std::span<const double> input_times,
                        double t, Inputs& out);

/// UpdateStates: advances x from t_n = t to t_{n+1} = t + p.options.coupling_step. The coupled
/// kinematics at t_n and t_{n+1} come from interpolate_inputs(); inside the step they vary linearly
/// between the two (DynamicModel::step). `n` is the step number (informational). On an exception x
/// is unchanged. Throws InputError for invalid input and SolverError when the state becomes
/// non-finite.
void update_states(double t, int n, std::span<const Inputs> inputs,
                   std::span<const double> input_times, const Parameters& p, ContinuousStates& x,
                   ConstraintStates& z, OtherStates& other);

/// CalcOutput: y at (t, u, x, z). Reads x and z, never modifies them; `other` holds the evaluation
/// afterwards. At the states and inputs `other` was last evaluated at (bitwise; e.g. right after
/// update_states, with the inputs at its end) the outputs come from that evaluation, without
/// evaluating the forces again. y's storage is reused. Throws InputError.
void calc_output(double t, const Inputs& u, const Parameters& p, const ContinuousStates& x,
                 const ConstraintStates& z, OtherStates& other, Outputs& y);

/// CalcContStateDeriv: dx/dt = X(x, z, u, t) (eq. 29, 36). Throws InputError.
void calc_continuous_state_derivative(double t, const Inputs& u, const Parameters& p,
                                      const ContinuousStates& x, const ConstraintStates& z,
                                      OtherStates& other, ContinuousStates& dxdt);

/// End: releases everything the instance holds.
void end(Parameters& p, Inputs& u, ContinuousStates& x, ConstraintStates& z, OtherStates& other,
         Outputs& y);

/// Settings of linearize().
struct StateSpaceLinearizationOptions {
  /// Central differences: every entry v of x and u is perturbed by +-h with
  /// h = relative_step * max(1, |v|) (v in m, m/s or N), and the columns are (f(v+h) -
  /// f(v-h))/(2h).
  double relative_step = 1e-6;
  void validate() const;
};

/// The linearized module about an operating point (x_op, u_op):
///   d(dx/dt) = dXdx dx + dXdu du,   dy = dYdx dx + dYdu du.
/// The flat vectors are laid out as follows.
/// - x: ContinuousStates::x.
/// - u: per coupled point its position (3), then per coupled point its velocity (3); then per
///   coupled body or rod (CoupledKinematics::rigid) its position (3), rotation (3), velocity (3),
///   angular velocity (3) and acceleration (3); then, when the operating-point inputs have node
///   loads, per line per node its load (3). A rotation entry of u_op is the rotation vector of
///   the operating orientation (angle times axis); its Jacobian columns are for small rotations
///   about the world axes applied to that orientation. The points' orientations
///   (CoupledKinematics::orientations) are not linearized: held at the operating point's.
/// - y: per coupled point the force (3), per coupled point the moment (3), per coupled body or
///   rod its force (3), per coupled body or rod its moment (3) (Outputs::rigid_forces,
///   rigid_moments), per line per node its position (3), per line per node its velocity (3), then
///   the channels.
struct Linearization {
  Eigen::MatrixXd dXdx, dXdu, dYdx, dYdu;
  Eigen::VectorXd x_op;     ///< the operating-point states
  Eigen::VectorXd xdot_op;  ///< X at the operating point
  Eigen::VectorXd u_op;     ///< the operating-point inputs
  Eigen::VectorXd y_op;     ///< the operating-point outputs
  /// A description of every entry, e.g. "line 1 node 3 position x (m)".
  std::vector<std::string> x_names, u_names, y_names;
};

/// Linearizes at (t, u, x, z) by central differences of DynamicModel::state_derivative and of
/// calc_output (the model's analytic tangent stiffness covers the static part only, so it is not
/// used). x and u are not modified. Throws InputError.
Linearization linearize(double t, const Inputs& u, const Parameters& p, const ContinuousStates& x,
                        const ConstraintStates& z, OtherStates& other,
                        const StateSpaceLinearizationOptions& options = {});

/// Flat inputs and outputs in the layouts of Linearization (unpack_inputs gives no orientations).
Eigen::VectorXd pack_inputs(const Parameters& p, const Inputs& u);
Inputs unpack_inputs(const Parameters& p, const Eigen::VectorXd& flat, bool with_node_loads);
Eigen::VectorXd pack_outputs(const Outputs& y);

/// The checkpoint format version written and read by save_checkpoint() and restore_checkpoint().
/// Version 3 added the inputs' orientations, version 4 the model's description (whose hash is the
/// model identity, which before missed some fields: versions 2 and 3 are refused), version 5
/// GenAlpha's history (ContinuousStates::genalpha; version 4 is read with an empty one), version 6
/// the line failures so far (ContinuousStates::failures; older versions are read with none).
/// Version 7 the motions of the coupled bodies and rods (CoupledKinematics::rigid; older versions
/// are read without them), version 8 the line nodes' wave tracks (ContinuousStates::wave_tracks;
/// older versions are read without them, which a run in waves then samples anew).
inline constexpr std::uint32_t kCheckpointVersion = 8;

/// What a checkpoint's header says.
struct CheckpointInfo {
  std::uint32_t version = 0;         ///< format version
  std::uint64_t model_identity = 0;  ///< model_identity() of the model it was written for
  double time = 0.0;                 ///< t, s
  double coupling_step = 0.0;        ///< the coupling step of the run that wrote it, s
  std::size_t state_size = 0;        ///< size of x
  std::size_t coupled_points = 0;
};

/// Saves the complete state of a run at time t: the inputs u at t (the start of the next
/// update_states; their orientations included), x (with its friction anchors and GenAlpha history)
/// and z, with the
/// format version, the model identity, the coupling step and the model's description, as
/// little-endian bytes ending in a checksum. Throws InputError when the sizes do not match p.
std::vector<std::uint8_t> save_checkpoint(double t, const Inputs& u, const Parameters& p,
                                          const ContinuousStates& x, const ConstraintStates& z);

/// Reads a checkpoint's header after verifying its format and checksum. Throws InputError.
CheckpointInfo read_checkpoint_info(std::span<const std::uint8_t> bytes);

/// Restores a checkpoint: verifies its format, version, checksum and that it was written for a
/// model with p's identity (otherwise the message names the first field that differs, e.g.
/// "options.bending is off in the checkpoint, on in this model"); sets u, x and z, rebuilds `other`
/// (evaluated at the restored state) and returns t. Continuing from it with the same inputs is
/// bit-identical to the uninterrupted run. Throws InputError (leaving the arguments unchanged).
double restore_checkpoint(std::span<const std::uint8_t> bytes, const Parameters& p, Inputs& u,
                          ContinuousStates& x, ConstraintStates& z, OtherStates& other);

/// The same through a file (binary). Throws InputError naming the file when it cannot be written
/// or read.
void save_checkpoint_file(const std::string& path, double t, const Inputs& u, const Parameters& p,
                          const ContinuousStates& x, const ConstraintStates& z);
double restore_checkpoint_file(const std::string& path, const Parameters& p, Inputs& u,
                               ContinuousStates& x, ConstraintStates& z, OtherStates& other);

}  // namespace moorsim::module
