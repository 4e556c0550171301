// The 6x6 mooring stiffness about the vessel reference point (docs/theory.md, "Stiffness"): the
// analytic line blocks are assembled into the point-force Jacobian, the free points are condensed
// out (they re-equilibrate), and the moment arms' own rotation adds the geometric term skew(F)
// skew(arm).
#include <Eigen/Dense>

#include "moorsim/statics.hpp"
#include "statics/network_detail.hpp"

namespace moorsim {

using detail::skew;

Matrix6d vessel_stiffness(const System& system, const StaticsState& state,
                          const CatenaryOptions& options) {
  const std::size_t np = system.points.size();
  if (state.point_positions.size() != np || state.results().lines.size() != system.lines.size()) {
    throw InputError("statics state was made for another system (use make_statics_state)");
  }
  // Point-force Jacobian over all points: J(3i.., 3j..) = d(force of the lines on point
  // i)/d(position of point j).
  const auto n = static_cast<Eigen::Index>(3 * np);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t l = 0; l < system.lines.size(); ++l) {
    const auto a = static_cast<Eigen::Index>(system.lines[l].anchor);
    const auto b = static_cast<Eigen::Index>(system.lines[l].fairlead);
    LineStatics line = state.results().lines[l];
    Eigen::Matrix3d blocks[4];
    detail::evaluate_line(
        system, static_cast<int>(l), state.point_positions[static_cast<std::size_t>(a)],
        state.point_positions[static_cast<std::size_t>(b)], options, line, blocks);
    jac.block<3, 3>(3 * a, 3 * a) += blocks[0];
    jac.block<3, 3>(3 * a, 3 * b) += blocks[1];
    jac.block<3, 3>(3 * b, 3 * a) += blocks[2];
    jac.block<3, 3>(3 * b, 3 * b) += blocks[3];
  }
  // Motion of every point per vessel DOF: vessel points follow the rigid body, fixed points stay,
  // free points move to keep their equilibrium (grounded ones keep their height).
  Eigen::MatrixXd motion = Eigen::MatrixXd::Zero(n, 6);
  std::vector<Eigen::Index> free_dofs;
  for (std::size_t i = 0; i < np; ++i) {
    const auto k = static_cast<Eigen::Index>(3 * i);
    if (system.points[i].kind == PointKind::Vessel) {
      motion.block<3, 3>(k, 0).setIdentity();
      motion.block<3, 3>(k, 3) = -skew(state.point_positions[i] - state.pose.translation);
    } else if (system.points[i].kind == PointKind::Free) {
      const bool grounded = i < state.point_grounded.size() && state.point_grounded[i];
      for (int c = 0; c < (grounded ? 2 : 3); ++c)
        free_dofs.push_back(k + c);
    }
  }
  if (!free_dofs.empty()) {
    const auto nf = static_cast<Eigen::Index>(free_dofs.size());
    Eigen::MatrixXd kff(nf, nf), rhs = Eigen::MatrixXd::Zero(nf, 6);
    for (Eigen::Index r = 0; r < nf; ++r) {
      for (Eigen::Index c = 0; c < nf; ++c)
        kff(r, c) = jac(free_dofs[r], free_dofs[c]);
      rhs.row(r) = -jac.row(free_dofs[r]) * motion;  // motion is zero on free rows so far
    }
    const Eigen::MatrixXd x = kff.partialPivLu().solve(rhs);
    for (Eigen::Index r = 0; r < nf; ++r)
      motion.row(free_dofs[r]) = x.row(r);
  }
  const Eigen::MatrixXd dforce = jac * motion;  // d(point forces)/dq
  Matrix6d dload = Matrix6d::Zero();
  for (std::size_t i = 0; i < np; ++i) {
    if (system.points[i].kind != PointKind::Vessel) continue;
    const auto k = static_cast<Eigen::Index>(3 * i);
    const Eigen::Vector3d arm = state.point_positions[i] - state.pose.translation;
    const Eigen::Vector3d f = state.results().point_forces[i];
    const Eigen::Matrix<double, 3, 6> df = dforce.block(k, 0, 3, 6);
    dload.topRows<3>() += df;
    dload.bottomRows<3>() += skew(arm) * df;
    dload.block<3, 3>(3, 3) += skew(f) * skew(arm);  // the arm turns with the vessel
  }
  return -dload;
}

}  // namespace moorsim
