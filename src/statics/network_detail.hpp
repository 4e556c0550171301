// Internal pieces of the network solver shared with the stiffness computation.
#pragma once

#include <Eigen/Core>

#include "moorsim/statics.hpp"

namespace moorsim::detail {

/// The plane problem of line `index` between world positions ra (end A) and rb (end B). Sets
/// `horizontal_direction` to the unit horizontal vector from A toward B (kept as it is for a
/// vertical line).
CatenaryProblem line_problem(const System& system, int index, const Eigen::Vector3d& ra,
                             const Eigen::Vector3d& rb, Eigen::Vector3d& horizontal_direction);

/// Solves line `index` between world positions ra (end A) and rb (end B), warm-starting from `out`
/// when it holds a converged solution, and fills `out`. With `blocks` (4 matrices), also the world
/// 3x3 derivatives dFA/drA, dFA/drB, dFB/drA, dFB/drB of the end forces.
void evaluate_line(const System& system, int index, const Eigen::Vector3d& ra,
                   const Eigen::Vector3d& rb, const CatenaryOptions& options, LineStatics& out,
                   Eigen::Matrix3d* blocks);

}  // namespace moorsim::detail
