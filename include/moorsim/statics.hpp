// moorsim: the multisegmented quasi-static (MSQS) solver and the vessel stiffness.
//
// Every line is an elastic catenary (moorsim/catenary.hpp) in the vertical plane through its ends.
// The free points' positions are solved together as one Newton system whose Jacobian is assembled
// analytically from the lines' 2x2 stiffnesses. Vessel points move rigidly with the vessel pose.
//
// Vessel pose: translation of the vessel reference point (the vessel-frame origin) and rotations
// (roll, pitch, yaw) in rad, applied as R = Rz(yaw) Ry(pitch) Rx(roll) (roll first, about the world
// axes). A vessel point at p (vessel frame) is at translation + R p in the world.
//
// Vessel load: (Fx, Fy, Fz, Mx, My, Mz), the force the lines apply to the vessel and its moment
// about the vessel reference point where it is (translation), the convention of coupled platform
// codes.
//
// Stiffness: K_ij = -d(load_i)/d(q_j), q = (surge, sway, heave, roll, pitch, yaw), where the
// rotational perturbations are small rotations about world axes through the displaced reference
// point, applied on top of the current pose; free points are re-equilibrated (static condensation).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "moorsim/catenary.hpp"
#include "moorsim/deep_handle.hpp"
#include "moorsim/model.hpp"

namespace moorsim {

namespace detail {
struct StaticsWorkspace;  // src/statics/network_detail.hpp
}  // namespace detail

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Rigid-body pose of the vessel.
struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     ///< roll, pitch, yaw, rad
  /// R = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Matrix3d rotation_matrix() const;
  /// World position of a vessel-frame point.
  Eigen::Vector3d to_world(const Eigen::Vector3d& vessel_point) const;
};

/// Settings of the network solve.
struct StaticsOptions {
  double force_tolerance =
      1e-6;  ///< convergence: max |net force| on any free point, N (absolute; the line search also
             ///< accepts the round-off floor of the forces, 1e-11 of the largest fairlead tension)
  int max_iterations = 200;  ///< Newton iterations at most
  CatenaryOptions line;      ///< settings of each line solve
  void validate() const;
};

/// Summary of a network solve: iterations are the outer (network) Newton iterations, the residual
/// the largest |net force| on a free point, N (0 when there are no free points); the message says
/// which line or point failed.
struct StaticsSummary : SolverSummary {};

/// The solved state of one line in the world.
struct LineStatics {
  CatenarySolution catenary;
  Eigen::Vector3d anchor_position = Eigen::Vector3d::Zero();    ///< world position of end A, m
  Eigen::Vector3d fairlead_position = Eigen::Vector3d::Zero();  ///< world position of end B, m
  Eigen::Vector3d force_on_anchor =
      Eigen::Vector3d::Zero();  ///< force of the line on end A (world), N
  Eigen::Vector3d force_on_fairlead =
      Eigen::Vector3d::Zero();  ///< force of the line on end B (world), N
  Eigen::Vector3d horizontal_direction =
      Eigen::Vector3d::UnitX();  ///< unit horizontal vector from A toward B
  /// True when the plane problem was solved with the ends swapped (end B below end A).
  bool swapped = false;
};

/// Results of the last solve of a StaticsState (solve_statics): the forces, the lines' solutions
/// (which are also the warm start of the next solve) and the summary. Read through
/// StaticsState::results().
struct StaticsResults {
  std::vector<Eigen::Vector3d> point_forces;  ///< net force of the lines on each point (world), N
  std::vector<LineStatics> lines;
  Vector6d vessel_load = Vector6d::Zero();  ///< see the header comment
  StaticsSummary summary;
};

/// The state of the network: the pose, the point positions and which free points are grounded.
/// Attached to it, and not part of it: the results of its last solve (results()) and the solver's
/// work storage (workspace). Make it with make_statics_state().
struct StaticsState {
  Pose pose;
  std::vector<Eigen::Vector3d> point_positions;  ///< world positions of every point, m

  /// Per point (only free points can be true): true when it rests on the seabed (z held at -depth,
  /// sliding freely).
  std::vector<bool> point_grounded;

  /// The results of the last solve (StaticsResults; empty before make_statics_state).
  const StaticsResults& results() const {
    const StaticsResults* r = results_.get();
    return r != nullptr ? *r : no_results();
  }
  StaticsResults& results() {
    StaticsResults* r = results_.get();
    return r != nullptr ? *r : results_.ensure();
  }

  /// Work storage of the solver (the Jacobian and its LU, the Newton step, the line search's trial
  /// lines; src/statics/network_detail.hpp), kept so that a warm re-solve allocates nothing. Not
  /// part of the state: made and sized by make_statics_state or the first solve.
  detail::DeepHandle<detail::StaticsWorkspace> workspace;

 private:
  static const StaticsResults& no_results();
  detail::DeepHandle<StaticsResults> results_;
};

/// A state with every point at its deck position (free points at their initial guesses). Validates
/// the system.
StaticsState make_statics_state(const System& system);

/// Solves the network for the vessel pose, starting from `state` (warm start), and fills it in.
StaticsSummary solve_statics(const System& system, const Pose& pose, StaticsState& state,
                             const StaticsOptions& options = {});

/// Per line of a solved `state`: stretched length (L plus the integral of T/EA along the line),
/// largest tension and strain T/EA, unstretched length on the seabed (LineStretch). NaN figures
/// for a line whose catenary did not converge. Check them with plausibility_warnings().
std::vector<LineStretch> line_stretch(const System& system, const StaticsState& state);

/// The 6x6 stiffness of the mooring about the vessel reference point at the solved `state` (see
/// header comment).
Matrix6d vessel_stiffness(const System& system, const StaticsState& state,
                          const CatenaryOptions& line = {});

}  // namespace moorsim
