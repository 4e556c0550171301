// moorsim: linearization of the lumped-mass model about a static equilibrium, its natural
// frequencies and mode shapes, and the vessel stiffness it implies (docs/theory.md, "Linearization
// and modal analysis").
//
// Degrees of freedom (DOFs). The *unknown* DOFs are the positions of every interior line node and
// every free point, three world coordinates each, in the order of DynamicState::x (per line its
// interior nodes 1..N-1, then the free points). The *coupled* DOFs are the positions of the vessel
// (coupled) points, in the order of DynamicModel::coupled_points(). Fixed points have none.
//
// Matrices. With F the net nodal forces of the model (DynamicResults::node_forces of the interior
// nodes, DynamicResults::point_forces of the free and coupled points) at rest:
//   K = -dF/dr (stiffness), C = -dF/dv (damping, optional), M (nodal mass: structural + added
//   mass, normal Ca and axial CaAx along the node's tangent, the 3x3 blocks the model itself uses).
// K and C are central finite differences of the model's forces, so every force term the model
// has enters them; M is read from the model (its response to probe loads), so it is the model's.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/statics.hpp"

namespace moorsim {

/// Settings of the linearization.
struct LinearizationOptions {
  /// Finite-difference step, relative: a DOF of a node of line l is perturbed by +-h with h =
  /// relative_step * (unstretched segment length of line l); a point's DOF by relative_step times
  /// the shortest segment of the lines attached to it (1 m when none is). The velocity step for C
  /// is the same number in m/s.
  double relative_step = 1e-6;
  bool damping = false;  ///< also compute C = -dF/dv (internal damping, seabed damping, drag)
  /// Largest number of DOFs (unknown + coupled) linearized: the matrices are dense.
  int max_dofs = 3000;

  /// Throws InputError naming the violated constraint (step in (0, 0.01], max_dofs >= 1).
  void validate() const;
};

/// Which node or point a block of three DOFs belongs to.
struct DofBlock {
  int line = -1;   ///< line index (into System::lines) of a line node, -1 for a point
  int node = -1;   ///< node index 1..N-1 of a line node, -1 for a point
  int point = -1;  ///< point index (into System::points) of a point, -1 for a line node
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< at the equilibrium, world, m
  /// Unit tangent of a line node (from node-1 to node+1, the tangent of its added mass); zero for
  /// a point.
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
  /// Unit horizontal normal of the line's vertical plane (through its two ends); zero for a point.
  Eigen::Vector3d plane_normal = Eigen::Vector3d::Zero();
};

/// The lumped-mass model linearized about a state at rest.
struct LinearizedModel {
  int unknown_dofs = 0;  ///< n: 3 x (interior nodes + free points)
  int coupled_dofs = 0;  ///< c: 3 x vessel points
  /// (n + c) x (n + c): -dF/dr over the unknown DOFs then the coupled DOFs, N/m, symmetrised
  /// ((K + K^T)/2).
  Eigen::MatrixXd stiffness;
  /// ||K - K^T||_F / ||K||_F of the finite-difference matrix before symmetrisation (finite
  /// difference error, seabed friction, non-conservative terms).
  double asymmetry = 0.0;
  /// n x n nodal mass of the unknown DOFs (block diagonal, 3x3 per node or free point), kg.
  Eigen::MatrixXd mass;
  /// (n + c) x (n + c): -dF/dv, N s/m; empty unless LinearizationOptions::damping. Not
  /// symmetrised.
  Eigen::MatrixXd damping;
  /// One block per 3 DOFs: the unknown blocks (n/3) then the coupled points (c/3).
  std::vector<DofBlock> blocks;
  /// Net force of each vessel point at the equilibrium (DynamicResults::point_forces), N.
  std::vector<Eigen::Vector3d> coupled_forces;
};

/// Linearizes `model` about `equilibrium` (normally the result of DynamicModel::solve_static): the
/// state's positions and coupled points are used, velocities are taken as zero. Throws InputError
/// for a state not made for this model, a model with more than options.max_dofs DOFs, or bad
/// options.
LinearizedModel linearize(const DynamicModel& model, const DynamicState& equilibrium,
                          const LinearizationOptions& options = {});

/// What kind of motion a mode is, from its kinetic energy (mass-weighted displacement) split along
/// each line node's tangent and normals.
enum class ModeKind {
  Longitudinal,  ///< along the line (axial)
  Transverse,    ///< out of the line's vertical plane (horizontal, across the line)
  Vertical,      ///< in the line's vertical plane, normal to the line
  Mixed,         ///< no direction holds 3/4 of the energy
};
const char* to_string(ModeKind kind);

/// One natural mode.
struct Mode {
  double eigenvalue = 0.0;  ///< omega^2, (rad/s)^2 (negative: unstable direction)
  double frequency = 0.0;   ///< sqrt(max(eigenvalue, 0)) / (2 pi), Hz
  double period = 0.0;      ///< 1 / frequency, s (infinity for a zero frequency)
  double modal_mass = 0.0;  ///< phi^T M phi for the shape as normalised below, kg
  /// The shape over the unknown DOFs (layout of LinearizedModel), scaled so that the largest
  /// nodal displacement is 1 (dimensionless) and its largest component positive.
  Eigen::VectorXd shape;
  /// The shape per line node (N+1 per line; end nodes carry their point's displacement, zero at
  /// fixed and coupled points) and per point.
  std::vector<std::vector<Eigen::Vector3d>> line_shapes;
  std::vector<Eigen::Vector3d> point_shapes;
  /// Share of the kinetic energy phi^T M phi along the line tangents, across the line planes and
  /// normal to the lines within their planes (a point's vertical motion counts as vertical, its
  /// horizontal motion as transverse). They add up to 1.
  double longitudinal_share = 0.0, transverse_share = 0.0, vertical_share = 0.0;
  ModeKind kind = ModeKind::Mixed;  ///< the share >= 0.75, else Mixed
  /// The line (index) or point (index) holding the largest share of the kinetic energy, and that
  /// share; exactly one of dominant_line, dominant_point is >= 0.
  int dominant_line = -1, dominant_point = -1;
  double dominant_share = 0.0;
};

/// Which DOFs a modal analysis keeps free.
struct ModalOptions {
  int count = 10;  ///< number of modes (lowest first); fewer when the scope has fewer DOFs
  /// -1: the whole system (every unknown DOF free, vessel points held); a line index: that line
  /// alone (its interior nodes free, its ends and every other DOF held).
  int line = -1;
  /// Throws InputError naming the violated constraint (count >= 1).
  void validate() const;
};

/// Natural modes of one scope.
struct ModalResult {
  int line = -1;            ///< the scope (ModalOptions::line)
  int dofs = 0;             ///< number of free DOFs of the scope
  std::vector<Mode> modes;  ///< lowest first
  /// The solve's summary, the shape every solve returns: status Converged (a failed eigen solve
  /// throws SolverError), iterations 0 (a direct solve), residual the largest relative residual
  /// of the returned pairs, max_j |K phi_j - omega_j^2 M phi_j| / (|K phi_j| + omega_j^2 |M phi_j|)
  /// over the scope's DOFs (2-norms; dimensionless; round-off, 1e-11 for OC3's lines).
  SolverSummary summary;
};

/// Solves K phi = omega^2 M phi over the scope's DOFs (dense generalized self-adjoint eigen
/// problem, Eigen's GeneralizedSelfAdjointEigenSolver). Throws InputError for bad options or a
/// line index out of range, SolverError when the eigen solver fails.
ModalResult modal_analysis(const DynamicModel& model, const LinearizedModel& linear,
                           const ModalOptions& options = {});

/// Linearizes and solves in one call.
ModalResult modal_analysis(const DynamicModel& model, const DynamicState& equilibrium,
                           const ModalOptions& options = {},
                           const LinearizationOptions& linearization = {});

/// The fairlead stiffness: K condensed onto the coupled DOFs, K_cc - K_cu K_uu^-1 K_uc (the free
/// DOFs re-equilibrate), 3c x 3c, N/m. Throws SolverError when K_uu is singular.
Eigen::MatrixXd condensed_coupled_stiffness(const LinearizedModel& linear);

/// The 6x6 mooring stiffness about the vessel reference point of the lumped-mass model, with the
/// definition and signs of vessel_stiffness (moorsim/statics.hpp): the condensed fairlead
/// stiffness moved to the vessel DOFs by the rigid-body map of the vessel points, plus the
/// geometric term of the fairlead forces turning with the vessel. `pose` is the vessel pose the
/// equilibrium's coupled points belong to (its translation is the reference point). Throws
/// InputError for a model without vessel points, SolverError as condensed_coupled_stiffness.
Matrix6d vessel_stiffness_lumped_mass(const DynamicModel& model, const LinearizedModel& linear,
                                      const Pose& pose = {});

/// Linearizes and condenses in one call.
Matrix6d vessel_stiffness_lumped_mass(const DynamicModel& model, const DynamicState& equilibrium,
                                      const Pose& pose = {},
                                      const LinearizationOptions& linearization = {});

}  // namespace moorsim
