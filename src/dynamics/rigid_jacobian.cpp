// The Jacobian blocks of the bodies' and rods' degrees of freedom for the generalized-alpha
// integrator (docs/theory.md, "Implicit time integration", rigid degrees of freedom): forward
// differences of the state derivative. A rigid block's rows are in acceleration form (its mass
// block the identity: dA/dx and dA/dv of its accelerations), the rows of the line nodes and free
// points in force form (their mass times dA/dx) as the analytic assembly's.
#include <cmath>

#include "dynamics/body.hpp"
#include "dynamics/implicit.hpp"
#include "moorsim/dynamics.hpp"

namespace moorsim {

namespace {

// Forward-difference step relative to the size of the coordinate (positions in m, velocities in
// m/s; a rotation in rad): near the square root of the double precision, which balances the
// truncation of the difference against its round-off. The Jacobian only steers Newton, the
// residual decides convergence: its accuracy sets the contraction, not the solution.
constexpr double kDifferenceStep = 1e-7;

}  // namespace

void DynamicModel::assemble_rigid_jacobian(double t, const Eigen::VectorXd& x,
                                           const CoupledKinematics& coupled,
                                           const Eigen::VectorXd& dxdt, double drag_scale,
                                           DynamicState& s, detail::ImplicitWork& w) const {
  using Kind = detail::RigidDofBlock::Kind;
  const int first = w.rigid_first_block;
  if (first >= w.blocks) return;
  detail::BlockJacobian& j = *w.jacobian;
  if (w.fd_columns.size() != 6) w.fd_columns.assign(6, Eigen::VectorXd::Zero(x.size()));
  w.fd_x = x;
  if (w.fd_dxdt.size() != x.size()) w.fd_dxdt.setZero(x.size());
  for (int b = first; b < w.blocks; ++b)
    j.mass[static_cast<std::size_t>(b)] = detail::Mat3::Identity();
  const auto kind = [&](int b) {
    return b < first ? Kind::Translation
                     : static_cast<Kind>(w.rigid_block_kind[static_cast<std::size_t>(b - first)]);
  };
  // The six derivatives of block b: its position (or attitude) and its velocity perturbed along
  // each axis, as differences quotients in w.fd_columns[0..2] and [3..5].
  const auto differences = [&](int b) {
    const auto k = static_cast<std::size_t>(b);
    const Eigen::Index pos = w.position_index[k], vel = w.velocity_index[k];
    const Kind kb = kind(b);
    const int attitude_size = kb == Kind::Quaternion ? 4 : 3;
    for (int slot = 0; slot < 6; ++slot) {
      const int d = slot % 3;
      double step = 0.0;
      if (slot < 3 && kb != Kind::Translation) {
        step = kDifferenceStep;
        detail::turn_attitude(kb, x.data() + pos, step * detail::Vec3::Unit(d),
                              w.fd_x.data() + pos);
      } else {
        const Eigen::Index at = (slot < 3 ? pos : vel) + d;
        step = kDifferenceStep * std::max(1.0, std::abs(x[at]));
        w.fd_x[at] = x[at] + step;
        step = w.fd_x[at] - x[at];  // the step as represented
      }
      derivative(t, w.fd_x, coupled, w.fd_dxdt, s, drag_scale);
      w.fd_columns[static_cast<std::size_t>(slot)] = (w.fd_dxdt - dxdt) / step;
      w.fd_x.segment(pos, slot < 3 ? attitude_size : 3) =
          x.segment(pos, slot < 3 ? attitude_size : 3);
      w.fd_x.segment<3>(vel) = x.segment<3>(vel);
    }
  };
  // The 3x3 blocks of rows `row` in the differences (acceleration form).
  const auto blocks_of = [&](int row, detail::Mat3& k, detail::Mat3& c) {
    const Eigen::Index vel = w.velocity_index[static_cast<std::size_t>(row)];
    for (int d = 0; d < 3; ++d) {
      k.col(d) = w.fd_columns[static_cast<std::size_t>(d)].segment<3>(vel);
      c.col(d) = w.fd_columns[static_cast<std::size_t>(3 + d)].segment<3>(vel);
    }
    return !(k.isZero(0.0) && c.isZero(0.0));
  };
  const auto coupled_line = [&](int row, int col) {
    if (row >= w.interior_blocks) return true;
    const int line = w.line_of_block[static_cast<std::size_t>(row)];
    for (const detail::LinePointCoupling& c : w.couplings) {
      if (c.line == line && c.point_block == col) return true;
    }
    return false;  // not in the elimination's pattern (the topology says it cannot move)
  };
  const auto add = [&](int row, int col, const detail::Mat3& k, const detail::Mat3& c) {
    detail::add_block(w, j.stiffness, row, col, k);
    detail::add_block(w, j.damping, row, col, c);
  };
  w.fd_neighbours.clear();
  detail::Mat3 k, c;
  // Columns of the rigid blocks: every row they move.
  for (int col = first; col < w.blocks; ++col) {
    differences(col);
    for (int row = 0; row < w.blocks; ++row) {
      if (!blocks_of(row, k, c)) continue;
      if (row >= first) {
        add(row, col, k, c);
        continue;
      }
      if (!coupled_line(row, col)) continue;
      const detail::Mat3& mass = j.mass[static_cast<std::size_t>(row)];
      add(row, col, mass * k, mass * c);
      bool known = false;
      for (const int n : w.fd_neighbours)
        known = known || n == row;
      if (!known) w.fd_neighbours.push_back(row);
    }
  }
  // Rows of the rigid blocks in the columns of the line nodes and free points they move.
  for (const int col : w.fd_neighbours) {
    differences(col);
    for (int row = first; row < w.blocks; ++row) {
      if (blocks_of(row, k, c)) add(row, col, k, c);
    }
  }
}

}  // namespace moorsim
