// Work storage of the generalized-alpha integrator (implicit.cpp) and of the block Jacobian of the
// lumped-mass forces (jacobian.cpp). Internal: not installed.
//
// The unknowns are "blocks" of three coordinates: the interior nodes 1 ... N-1 of line 0, of line
// 1, ..., then the free points (the order of moorsim::ForceJacobian). The Jacobian of the nodal
// forces is block tridiagonal along each line; a free point couples to the first or last interior
// node of the lines attached to it (and to another free point through a one-segment line). The
// linear solve eliminates each line's tridiagonal part (block Thomas algorithm) and solves the
// Schur complement of the free points densely.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "common/vectors.hpp"
#include "dynamics/workspace.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/force_jacobian.hpp"

namespace moorsim::detail {

/// A 3x3 block matrix over the unknown blocks: diagonal, tridiagonal along the lines, and the
/// couplings that involve a free point.
struct BlockMatrix {
  struct Entry {
    int row = 0, col = 0;
    Mat3 value = Mat3::Zero();
  };
  std::vector<Mat3> diag;    // per block
  std::vector<Mat3> upper;   // per interior block b: (b, b+1) when b+1 is on the same line
  std::vector<Mat3> lower;   // per interior block b: (b+1, b)
  std::vector<Entry> extra;  // (row, col) with a free point in it, row != col

  void resize(int blocks);
  void set_zero();
};

/// One line and one free point attached to it: the columns A_l^-1 B_(l,p) of the elimination.
struct LinePointCoupling {
  int line = 0;
  int point_block = 0;
  std::vector<Mat3> x;  // per interior block of the line
};

/// The Jacobian of the forces at an assembly.
struct BlockJacobian {
  BlockMatrix stiffness, damping;  // dF/dr, dF/dv
  std::vector<Mat3> mass;          // per block
  std::vector<char> on_seabed;     // per line node (line by line, N+1 each), at that assembly
  bool assembled = false;          // stiffness, damping and mass hold an assembly
};

/// GenAlpha's discrete states (moorsim::GenAlphaHistory): what one step hands to the next. Sizes:
/// 3 per unknown block for the accelerations, the state size for accel_x, the layout of
/// ImplicitWork for the Jacobian. Checkpoints write every field (src/module/checkpoint.cpp); a new
/// field goes there too.
struct GenAlphaMemory {
  Eigen::VectorXd acceleration;           // algorithmic acceleration a_n, per block coordinate
  Eigen::VectorXd acceleration_previous;  // a_(n-1), for the predictor
  Eigen::VectorXd acceleration_back2, acceleration_back3;  // a_(n-2), a_(n-3)
  double previous_step = 0.0;  // h of the step from a_(n-1) to a_n (0: none)
  int equal_steps = 0;         // steps of h = previous_step that led to a_n (history behind it)
  Eigen::VectorXd accel_x;     // the x at which `acceleration` is valid
  double accel_time = 0.0;
  bool accel_valid = false;
  double next_step = 0.0;      // automatic steps: the step to try next, s
  BlockJacobian jacobian;      // the one modified Newton iterates with, from its last assembly
  double factored_step = 0.0;  // the step of the iteration matrix factored from it (0: none)
  bool factor_ok = false;
  /// Identifies the Jacobian's content: a new value at every assembly (and restore), kept by
  /// copies. 0: none.
  std::uint64_t jacobian_id = 0;
};

/// `j` laid out for `w` (zero, not assembled).
void size_jacobian(const ImplicitWork& w, BlockJacobian& j);

/// A new GenAlphaMemory::jacobian_id (never 0, unique within the process).
std::uint64_t new_jacobian_id();

struct ImplicitWork {
  // --- Layout (made once for a model) ---
  int blocks = 0;                                            // unknown blocks
  int interior_blocks = 0;                                   // of which line-interior nodes
  std::vector<Eigen::Index> position_index, velocity_index;  // per block: its place in x
  std::vector<int> line_first_block, line_block_count;       // per line
  std::vector<int> line_of_block;                            // per interior block
  std::vector<int> point_block;                              // per point: block or -1
  /// A contiguous run of unknown coordinates (a line's interior nodes, or a free point): dof
  /// index, x index of its positions and of its velocities, length.
  struct Chunk {
    Eigen::Index dof = 0, position = 0, velocity = 0, size = 0;
  };
  std::vector<Chunk> chunks;
  /// Bodies and rods (docs/theory.md, "Implicit time integration", rigid degrees of freedom): their
  /// blocks follow the free points' (from rigid_first_block on). A translation block is a chunk as
  /// a free point's; a rotation block's attitude (a quaternion or a rod axis) is turned by the
  /// rotation vector of the Newmark formula, its angular velocity is a chunk's velocity.
  int rigid_first_block = 0;
  struct Rotation {
    Eigen::Index dof = 0, attitude = 0, velocity = 0;
    bool quaternion = true;  ///< false: a rod axis (3 entries)
  };
  std::vector<Rotation> rotations;
  Eigen::VectorXd rotation_base;  ///< per rotation: the part of the rotation vector without a
  /// The rigid finite differences (rigid_jacobian.cpp): the blocks, a perturbed x, the
  /// derivatives for the three directions of a position and of a velocity, the blocks coupled to
  /// a rigid block.
  std::vector<int> rigid_block_kind;  ///< per rigid block: RigidDofBlock::Kind as int
  Eigen::VectorXd fd_x, fd_dxdt;
  std::vector<Eigen::VectorXd> fd_columns;
  std::vector<int> fd_neighbours;

  std::size_t line_nodes = 0;  // N+1 per line, summed

  // --- The Jacobian assembled and factored: the history's (GenAlphaMemory::jacobian) during a
  // step, force_jacobian's own in that call ---
  BlockJacobian* jacobian = nullptr;
  BlockJacobian own_jacobian;  // force_jacobian's
  /// GenAlphaMemory::jacobian_id of the Jacobian the factors below are of (0: none): when it
  /// differs from the history's at a step's start, the history's Jacobian is factored again at its
  /// step (which gives the same factors bit for bit).
  std::uint64_t jacobian_id = 0;

  // --- The iteration matrix J = c_m M - c_k K - c_c C and its factors ---
  BlockMatrix matrix;
  std::vector<Mat3> pivot_inverse;  // per interior block
  std::vector<Mat3>
      multiplier;  // per interior block: L_(b-1) P_(b-1)^-1 (unused for a line's first)
  std::vector<LinePointCoupling> couplings;
  Eigen::MatrixXd schur;
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_lu;
  Eigen::VectorXd schur_rhs, schur_solution;
  double factored_step = 0.0;  // the step h of the factored matrix (0: none)
  bool factor_ok = false;

  // --- Per-step vectors (size 3 blocks, or state size) ---
  Eigen::VectorXd a_new, a_trial, residual, correction, forces_rhs;
  Eigen::VectorXd x_new, x_alpha, dxdt;
  CoupledKinematics coupled_alpha, coupled_end;

  /// Block of node i of line l, or -1 when the node is prescribed (a fixed or coupled point).
  int node_block(int line, int node, int segments, int anchor_point, int fairlead_point) const {
    if (node == 0) return point_block[static_cast<std::size_t>(anchor_point)];
    if (node == segments) return point_block[static_cast<std::size_t>(fairlead_point)];
    return line_first_block[static_cast<std::size_t>(line)] + node - 1;
  }
};

/// The state's implicit work storage, laid out for `model` on first use, and its GenAlpha memory
/// (sized for it).
ImplicitWork& ensure_work(const DynamicModel& model, DynamicState& state);
GenAlphaMemory& ensure_memory(const DynamicModel& model, DynamicState& state);

/// Adds `value` to block (row, col) of `m` (skipped when either is prescribed, -1).
void add_block(const ImplicitWork& w, BlockMatrix& m, int row, int col, const Mat3& value);

/// True when a line node with unknowns touches the seabed at the last evaluation in `evaluated`
/// and did not at the Jacobian's assembly, or the other way round.
bool seabed_contact_changed(const DynamicModel& model, const DynamicState& evaluated,
                            const ImplicitWork& w);

/// Forms w.matrix = c_m M - c_k K - c_c C and factors it. False when a pivot block is singular.
bool factor_iteration_matrix(ImplicitWork& w, double c_m, double c_k, double c_c);

/// Solves w.matrix * out = rhs with the factors of factor_iteration_matrix.
void solve_iteration_matrix(ImplicitWork& w, const Eigen::VectorXd& rhs, Eigen::VectorXd& out);

}  // namespace moorsim::detail
