// Bending stiffness of a lumped-mass line (paper eq. 20-24; docs/theory.md, "Bending stiffness"):
// a cubic spline through the nodes gives the curvature at every node, the bending moment is EI
// times the curvature vector, and each segment carries the shear force that balances the change of
// moment along it. Internal to src/dynamics.
#pragma once

#include <Eigen/Core>
#include <span>

namespace moorsim::detail {

/// End conditions of the spline: natural (pinned, zero moment) or clamped to a unit tangent.
struct SplineEnds {
  bool clamped_a = false, clamped_b = false;
  Eigen::Vector3d tangent_a = Eigen::Vector3d::UnitX(), tangent_b = Eigen::Vector3d::UnitX();
};

/// Work arrays of one line's spline (N+1 entries each, sized by the caller; nothing allocates).
struct SplineWork {
  std::span<Eigen::Vector3d> second;  ///< q''(s_i) at each node (the spline's M_i)
  std::span<Eigen::Vector3d> slope;   ///< q'(s_i) at each node
  std::span<double> chord;            ///< |r_{i+1} - r_i| (N used)
  std::span<double> sweep;            ///< forward-sweep factors of the tridiagonal solve
};

/// The cubic spline through `r` (N+1 nodes) parametrised by chord length, with slopes continuous at
/// every node (eq. 23): fills work.second, work.slope and work.chord.
void spline_through(std::span<const Eigen::Vector3d> r, const SplineEnds& ends, SplineWork& work);

/// Adds the bending forces of one line (eq. 20 with tangent vectors) to `f` (N+1 nodes; the end
/// nodes' share goes to their points like the tension's) and writes the bending moment vector at
/// each node to `moments` (world frame, N m: EI times the curvature vector q' x q'' / |q'|^3).
void add_bending_forces(double ei, std::span<const Eigen::Vector3d> r, const SplineEnds& ends,
                        SplineWork& work, std::span<Eigen::Vector3d> f,
                        std::span<Eigen::Vector3d> moments);

/// The spline coefficients of element i (eq. 22: q_i(s) = A + B s + C s^2 + D s^3, s from 0 at
/// node i to the chord length at node i+1) from a filled `work`.
void spline_coefficients(std::span<const Eigen::Vector3d> r, const SplineWork& work, int i,
                         Eigen::Vector3d& a, Eigen::Vector3d& b, Eigen::Vector3d& c,
                         Eigen::Vector3d& d);

}  // namespace moorsim::detail
