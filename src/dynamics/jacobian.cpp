// The analytic Jacobian of the lumped-mass nodal forces (docs/theory.md, "Implicit time
// integration", Jacobian terms): dF/dr and dF/dv over the unknown nodes, block tridiagonal along
// each line, and its block solve (block Thomas algorithm per line, dense Schur complement of the
// free points).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "dynamics/axial.hpp"
#include "dynamics/implicit.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"

namespace moorsim {
namespace detail {

void BlockMatrix::resize(int blocks) {
  const auto n = static_cast<std::size_t>(blocks);
  diag.assign(n, Mat3::Zero());
  upper.assign(n, Mat3::Zero());
  lower.assign(n, Mat3::Zero());
  extra.clear();
}

void BlockMatrix::set_zero() {
  for (auto* v : {&diag, &upper, &lower}) {
    for (Mat3& m : *v)
      m.setZero();
  }
  for (Entry& e : extra)
    e.value.setZero();
}

void add_block(const ImplicitWork& w, BlockMatrix& m, int row, int col, const Mat3& value) {
  if (row < 0 || col < 0) return;
  const auto r = static_cast<std::size_t>(row);
  if (row == col) {
    m.diag[r] += value;
    return;
  }
  if (row < w.interior_blocks && col < w.interior_blocks &&
      w.line_of_block[r] == w.line_of_block[static_cast<std::size_t>(col)]) {
    if (col == row + 1) {
      m.upper[r] += value;
      return;
    }
    if (col == row - 1) {
      m.lower[static_cast<std::size_t>(col)] += value;
      return;
    }
  }
  for (BlockMatrix::Entry& e : m.extra) {
    if (e.row == row && e.col == col) {
      e.value += value;
      return;
    }
  }
  // Two interior nodes of one line further apart than neighbours (a bending term) would not fit
  // the banded solve: such terms are left out of the Jacobian.
  if (row < w.interior_blocks && col < w.interior_blocks) return;
  m.extra.push_back({row, col, value});  // first assembly only: the pattern is topological
}

bool factor_iteration_matrix(ImplicitWork& w, double c_m, double c_k, double c_c) {
  BlockMatrix& j = w.matrix;
  const auto nb = static_cast<std::size_t>(w.blocks);
  if (j.diag.size() != nb) j.resize(w.blocks);
  for (std::size_t b = 0; b < nb; ++b) {
    j.diag[b] = c_m * w.jacobian->mass[b] - c_k * w.jacobian->stiffness.diag[b] -
                c_c * w.jacobian->damping.diag[b];
    j.upper[b] = -c_k * w.jacobian->stiffness.upper[b] - c_c * w.jacobian->damping.upper[b];
    j.lower[b] = -c_k * w.jacobian->stiffness.lower[b] - c_c * w.jacobian->damping.lower[b];
  }
  if (j.extra.size() != w.jacobian->stiffness.extra.size()) j.extra = w.jacobian->stiffness.extra;
  for (std::size_t e = 0; e < j.extra.size(); ++e) {
    j.extra[e].row = w.jacobian->stiffness.extra[e].row;
    j.extra[e].col = w.jacobian->stiffness.extra[e].col;
    j.extra[e].value = -c_k * w.jacobian->stiffness.extra[e].value;
    const BlockMatrix::Entry& d =
        w.jacobian->damping.extra[e];  // same pattern (assembled together)
    j.extra[e].value -= c_c * d.value;
  }
  // Block LU of each line's tridiagonal part: P_0 = D_0, P_i = D_i - L_(i-1) P_(i-1)^-1 U_(i-1).
  for (std::size_t l = 0; l < w.line_first_block.size(); ++l) {
    const int first = w.line_first_block[l], count = w.line_block_count[l];
    for (int i = 0; i < count; ++i) {
      const auto b = static_cast<std::size_t>(first + i);
      Mat3 p = j.diag[b];
      if (i > 0) {
        w.multiplier[b] = j.lower[b - 1] * w.pivot_inverse[b - 1];
        p -= w.multiplier[b] * j.upper[b - 1];
      }
      const double det = p.determinant();
      if (!std::isfinite(det) || std::abs(det) <= 1e-300) return false;
      w.pivot_inverse[b] = p.inverse();
    }
  }
  // Schur complement of the free points: S = D_p - C A^-1 B.
  const int np = w.blocks - w.interior_blocks;
  if (np == 0) return true;
  const auto solve_line = [&](int line, std::vector<Mat3>& x) {
    // x holds B's blocks on entry (rows of the line), A_l^-1 B on exit.
    const int first = w.line_first_block[static_cast<std::size_t>(line)],
              count = w.line_block_count[static_cast<std::size_t>(line)];
    for (int i = 1; i < count; ++i) {
      x[static_cast<std::size_t>(i)] -=
          w.multiplier[static_cast<std::size_t>(first + i)] * x[static_cast<std::size_t>(i - 1)];
    }
    for (int i = count - 1; i >= 0; --i) {
      const auto b = static_cast<std::size_t>(first + i);
      if (i + 1 < count)
        x[static_cast<std::size_t>(i)] -= j.upper[b] * x[static_cast<std::size_t>(i + 1)];
      x[static_cast<std::size_t>(i)] = w.pivot_inverse[b] * x[static_cast<std::size_t>(i)];
    }
  };
  for (LinePointCoupling& c : w.couplings) {
    for (Mat3& m : c.x)
      m.setZero();
    const int first = w.line_first_block[static_cast<std::size_t>(c.line)];
    for (const BlockMatrix::Entry& e : j.extra) {
      if (e.col == c.point_block && e.row < w.interior_blocks &&
          w.line_of_block[static_cast<std::size_t>(e.row)] == c.line) {
        c.x[static_cast<std::size_t>(e.row - first)] += e.value;
      }
    }
    solve_line(c.line, c.x);
  }
  Eigen::MatrixXd& s = w.schur;
  if (s.rows() != 3 * np) s.resize(3 * np, 3 * np);
  s.setZero();
  const int pb0 = w.interior_blocks;
  for (int p = 0; p < np; ++p)
    s.block<3, 3>(3 * p, 3 * p) = j.diag[static_cast<std::size_t>(pb0 + p)];
  for (const BlockMatrix::Entry& e : j.extra) {
    if (e.row >= pb0 && e.col >= pb0)
      s.block<3, 3>(3 * (e.row - pb0), 3 * (e.col - pb0)) += e.value;
  }
  for (const BlockMatrix::Entry& e : j.extra) {
    if (e.row < pb0 || e.col >= pb0) continue;  // C's entries: row a point, column an interior node
    const int line = w.line_of_block[static_cast<std::size_t>(e.col)];
    const int first = w.line_first_block[static_cast<std::size_t>(line)];
    for (const LinePointCoupling& c : w.couplings) {
      if (c.line != line) continue;
      s.block<3, 3>(3 * (e.row - pb0), 3 * (c.point_block - pb0)) -=
          e.value * c.x[static_cast<std::size_t>(e.col - first)];
    }
  }
  w.schur_lu.compute(s);
  // A singular Schur complement shows as a (near) zero pivot of its LU (rcond() would allocate).
  const auto pivots = w.schur_lu.matrixLU().diagonal().cwiseAbs();
  const double largest = pivots.maxCoeff();
  return std::isfinite(largest) && pivots.minCoeff() > 1e-14 * largest;
}

void solve_iteration_matrix(ImplicitWork& w, const Eigen::VectorXd& rhs, Eigen::VectorXd& out) {
  const BlockMatrix& j = w.matrix;
  out = rhs;
  // Interior: y0 = A^-1 f per line, forward then back substitution, with the running 3-vector
  // kept in registers (the 3x3 blocks are column-major).
  const auto sub_product = [](const Mat3& m, const double* x, double* y) {
    const double* a = m.data();
    y[0] -= a[0] * x[0] + a[3] * x[1] + a[6] * x[2];
    y[1] -= a[1] * x[0] + a[4] * x[1] + a[7] * x[2];
    y[2] -= a[2] * x[0] + a[5] * x[1] + a[8] * x[2];
  };
  const auto product = [](const Mat3& m, const double* x, double* y) {
    const double* a = m.data();
    const double x0 = x[0], x1 = x[1], x2 = x[2];
    y[0] = a[0] * x0 + a[3] * x1 + a[6] * x2;
    y[1] = a[1] * x0 + a[4] * x1 + a[7] * x2;
    y[2] = a[2] * x0 + a[5] * x1 + a[8] * x2;
  };
  double* y = out.data();
  for (std::size_t l = 0; l < w.line_first_block.size(); ++l) {
    const int first = w.line_first_block[l], count = w.line_block_count[l];
    if (count <= 0) continue;
    for (int i = 1; i < count; ++i) {
      const auto b = static_cast<std::size_t>(first + i);
      sub_product(w.multiplier[b], y + 3 * (b - 1), y + 3 * b);
    }
    const auto last = static_cast<std::size_t>(first + count - 1);
    product(w.pivot_inverse[last], y + 3 * last, y + 3 * last);
    for (int i = count - 2; i >= 0; --i) {
      const auto b = static_cast<std::size_t>(first + i);
      sub_product(j.upper[b], y + 3 * (b + 1), y + 3 * b);
      product(w.pivot_inverse[b], y + 3 * b, y + 3 * b);
    }
  }
  const int np = w.blocks - w.interior_blocks, pb0 = w.interior_blocks;
  if (np == 0) return;
  // Points: S z = f_p - C y0, then y = y0 - A^-1 B z.
  Eigen::VectorXd& z = w.schur_rhs;
  z = rhs.tail(3 * np);
  for (const BlockMatrix::Entry& e : j.extra) {
    if (e.row >= pb0 && e.col < pb0)
      z.segment<3>(3 * (e.row - pb0)) -= e.value * out.segment<3>(3 * e.col);
  }
  w.schur_solution = w.schur_lu.solve(z);
  z = w.schur_solution;
  out.tail(3 * np) = z;
  for (const LinePointCoupling& c : w.couplings) {
    const int first = w.line_first_block[static_cast<std::size_t>(c.line)];
    const Vec3 zp = z.segment<3>(3 * (c.point_block - pb0));
    for (std::size_t i = 0; i < c.x.size(); ++i)
      out.segment<3>(3 * (first + static_cast<Eigen::Index>(i))) -= c.x[i] * zp;
  }
}

}  // namespace detail

namespace {

using detail::Mat3;
using detail::Vec3;

// Current velocity at height z and its slope dU/dz (linear between the samples, constant beyond:
// the same profile as the force routine's).
std::pair<Vec3, Vec3> current_and_slope(const Environment& env, double z) {
  const auto& c = env.current;
  if (c.empty()) return {Vec3::Zero(), Vec3::Zero()};
  if (z <= c.front().first) return {c.front().second, Vec3::Zero()};
  if (z >= c.back().first) return {c.back().second, Vec3::Zero()};
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (z <= c[k].first) {
      const double dz = c[k].first - c[k - 1].first;
      const double f = (z - c[k - 1].first) / dz;
      return {(1.0 - f) * c[k - 1].second + f * c[k].second, (c[k].second - c[k - 1].second) / dz};
    }
  }
  return {c.back().second, Vec3::Zero()};
}

// Whether a node at r is in contact with the seabed (penetration (h - z) n_z > 0).
bool touches_seabed(const Environment& env, const Vec3& r) {
  if (env.seabed_is_flat()) return -env.depth - r.z() > 0.0;
  return (env.seabed_height(r.x(), r.y()) - r.z()) * env.seabed_normal_at(r.x(), r.y()).z() > 0.0;
}

// Seabed contact of a node (normal force (k pen - c v.n) along the normal n, pen = (h - z) n_z,
// with k, c for the node's share of the segment): its dF/dr and dF/dv blocks and the normal force;
// false when the node is off the seabed. The normal's own variation over a grid is left out.
bool seabed_contact(const Environment& env, double k_contact, double c_contact, const Vec3& r,
                    const Vec3& v, Mat3& stiffness, Mat3& damping, double& normal_force) {
  stiffness.setZero();
  damping.setZero();
  if (env.seabed_is_flat()) {
    const double pen = -env.depth - r.z();
    if (!(pen > 0.0)) return false;
    normal_force = k_contact * pen - c_contact * v.z();
    stiffness(2, 2) = -k_contact;
    damping(2, 2) = -c_contact;
    return true;
  }
  const Vec3 nrm = env.seabed_normal_at(r.x(), r.y());
  const double pen = (env.seabed_height(r.x(), r.y()) - r.z()) * nrm.z();
  if (!(pen > 0.0)) return false;
  normal_force = k_contact * pen - c_contact * v.dot(nrm);
  const Eigen::Vector2d grad = env.seabed_slope_at(r.x(), r.y());
  const Vec3 dpen = nrm.z() * Vec3(grad.x(), grad.y(), -1.0);
  stiffness = k_contact * nrm * dpen.transpose();
  damping = -c_contact * nrm * nrm.transpose();
  return true;
}

// d(|u| u)/du = |u| I + u u^T / |u|.
Mat3 quadratic_drag_slope(const Vec3& u) {
  const double n = u.norm();
  if (n <= 0.0) return Mat3::Zero();
  return n * Mat3::Identity() + (u * u.transpose()) / n;
}

}  // namespace

namespace detail {

bool seabed_contact_changed(const DynamicModel& model, const DynamicState& evaluated,
                            const ImplicitWork& w) {
  const Environment& env = model.system().environment;
  std::size_t node_offset = 0;
  for (std::size_t l = 0; l < model.lines().size(); ++l) {
    const DynamicModel::LineData& d = model.lines()[l];
    for (int i = 0; i <= d.segments; ++i) {
      if (w.node_block(static_cast<int>(l), i, d.segments, d.anchor, d.fairlead) < 0) continue;
      const auto k = static_cast<std::size_t>(i);
      const char now = touches_seabed(env, evaluated.results().node_positions[l][k]) ? 1 : 0;
      if (now != w.jacobian->on_seabed[node_offset + k]) return true;
    }
    node_offset += static_cast<std::size_t>(d.segments) + 1;
  }
  return false;
}

}  // namespace detail

void DynamicModel::assemble_jacobian(const DynamicState& evaluated, double drag_scale,
                                     detail::ImplicitWork& w) const {
  const DynamicResults& out = evaluated.results();
  const Environment& env = system_.environment;
  const double rho = env.water_density;
  const bool has_friction = env.friction_transverse > 0.0 || env.friction_axial > 0.0;
  const Vec3 flat_normal = env.seabed_normal();
  const Mat3 eye = Mat3::Identity();
  w.jacobian->stiffness.set_zero();
  w.jacobian->damping.set_zero();
  for (Mat3& m : w.jacobian->mass)
    m.setZero();
  const auto add = [&](int row, int col, const Mat3& k, const Mat3& c) {
    detail::add_block(w, w.jacobian->stiffness, row, col, k);
    detail::add_block(w, w.jacobian->damping, row, col, c);
  };
  const Mat3 zero = Mat3::Zero();

  // Points: their own drag (0.5 rho CdA |u| u, u = U(z) - v) and their mass (at the evaluation of
  // `out`, which made its workspace).
  const std::vector<Mat3>& point_mass = evaluated.workspace.get()->point_mass;
  const std::vector<WaveTrack>& wave_tracks = evaluated.wave_tracks;
  for (std::size_t i = 0; i < system_.points.size(); ++i) {
    const int pb = w.point_block[i];
    if (pb < 0) continue;
    w.jacobian->mass[static_cast<std::size_t>(pb)] = point_mass[i];
    const Point& p = system_.points[i];
    if (p.drag_area <= 0.0) continue;
    const auto [current, slope] = current_and_slope(env, out.point_positions[i].z());
    const Vec3 u = current - out.point_velocities[i];
    const Mat3 du = drag_scale * 0.5 * rho * p.drag_area * quadratic_drag_slope(u);
    Mat3 k = Mat3::Zero();
    k.col(2) = du * slope;
    add(pb, pb, k, -du);
  }

  std::size_t node_offset = 0;  // of line l's nodes in w.jacobian->on_seabed
  for (std::size_t l = 0; l < lines_.size(); node_offset += lines_[l].segments + 1, ++l) {
    const LineData& d = lines_[l];
    const int n = d.segments;
    const auto& r = out.node_positions[l];
    const auto& v = out.node_velocities[l];
    const auto block = [&](int i) {
      return w.node_block(static_cast<int>(l), i, n, d.anchor, d.fairlead);
    };
    const double l0 = d.segment_length;
    const double area = std::numbers::pi * d.diameter * d.diameter / 4.0;

    // Segments (eq. 16-19): f = (T(strain) + b strain_rate) q on node i, -f on node i+1.
    // df/d(dr) = T'/l0 q q^T + T/L P + (b/l0)((q.w) P + q (P w)^T)/L, df/d(dv) = (b/l0) q q^T,
    // with dr = r_(i+1) - r_i, w = v_(i+1) - v_i, P = I - q q^T.
    const double c_axial = d.damping / l0;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3 dr = r[k + 1] - r[k];
      const double length = dr.norm();
      if (!(length > 0.0)) continue;
      const Vec3 q = dr / length;
      const Mat3 qq = q * q.transpose(), proj = eye - qq;
      const auto [tension, slope] = detail::axial_tension_and_slope(d, length / l0 - 1.0);
      const Vec3 dv = v[k + 1] - v[k];
      const Mat3 kd = (slope / l0) * qq + (tension / length) * proj +
                      (c_axial / length) * (q.dot(dv) * proj + q * (proj * dv).transpose());
      const Mat3 cd = c_axial * qq;
      const int a = block(i), b = block(i + 1);
      if (a >= 0 && b == a + 1 && b < w.interior_blocks) {
        // Two interior nodes (of this line: a segment joins nodes of one line): the band itself.
        const auto ka = static_cast<std::size_t>(a), kb = static_cast<std::size_t>(b);
        w.jacobian->stiffness.diag[ka] -= kd;
        w.jacobian->stiffness.diag[kb] -= kd;
        w.jacobian->stiffness.upper[ka] += kd;
        w.jacobian->stiffness.lower[ka] += kd;
        w.jacobian->damping.diag[ka] -= cd;
        w.jacobian->damping.diag[kb] -= cd;
        w.jacobian->damping.upper[ka] += cd;
        w.jacobian->damping.lower[ka] += cd;
      } else {
        add(a, b, kd, cd);
        add(a, a, -kd, -cd);
        add(b, b, -kd, -cd);
        add(b, a, kd, cd);
      }
    }
    // Bending (the lead's eq. 20-24 forces): not in the Jacobian; Newton then converges as a
    // quasi-Newton method on the full residual. Hook: add its blocks here with add().

    // Node loads: drag on u = U(z) - v, split along the node tangent q (eq. 25), seabed contact,
    // sticking friction; and the nodal mass alpha I + beta q q^T.
    const double drag_n = drag_scale * 0.5 * rho * d.drag_normal * d.diameter * l0;
    const double drag_t =
        drag_scale * 0.5 * rho * d.drag_axial * std::numbers::pi * d.diameter * l0;
    const double contact_k = env.seabed_stiffness * d.contact_diameter * l0,
                 contact_c = env.seabed_damping * d.contact_diameter * l0;
    const double alpha = d.mass_per_length * l0 + rho * area * l0 * d.added_mass_normal;
    const double beta = rho * area * l0 * (d.added_mass_axial - d.added_mass_normal);
    for (int i = 0; i <= n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const int row = block(i);
      if (row < 0) continue;
      const double scale = (i == 0 || i == n) ? 0.5 : 1.0;
      // The tangent q = s / |s| from the neighbours (interior) or the end segment.
      const int hi = i == n ? n : i + 1, lo = i == 0 ? 0 : i - 1;
      const Vec3 s = r[static_cast<std::size_t>(hi)] - r[static_cast<std::size_t>(lo)];
      const double sn = s.norm();
      const Vec3 q = sn > 0.0 ? Vec3(s / sn) : Vec3::UnitZ();
      const Mat3 qq = q * q.transpose();
      if (i > 0 && i < n) w.jacobian->mass[static_cast<std::size_t>(row)] = alpha * eye + beta * qq;
      // Drag: f = Dn |u_n| u_n + Dt |u.q| (u.q) q.
      const auto [current, current_slope] = current_and_slope(env, r[k].z());
      Vec3 u = current - v[k];
      // Waves: the drag acts on the relative velocity to the wave's as well (its slope in space is
      // left out: the grid's kinematics do not follow the node within a step).
      if (!wave_tracks.empty() && wave_tracks[l].size() == r.size())
        u += wave_tracks[l].velocity(k);
      const double uq = u.dot(q);
      const Vec3 un = u - uq * q;
      const double dn = drag_n * scale, dt = drag_t * scale;
      const Mat3 dun = dn * quadratic_drag_slope(un);
      // un is normal to q, so dun q = dn |un| q and dun P = dun - dn |un| q q^T.
      const double dn_un = dn * un.norm(), dt_uq = dt * std::abs(uq);
      const Mat3 du = dun + (2.0 * dt_uq - dn_un) * qq;  // df/du
      Mat3 k_self = Mat3::Zero(), c_self = -du;
      if (!env.current.empty()) k_self.col(2) += du * current_slope;
      if (sn > 0.0) {
        // df/dq (un = u - (u.q) q): -dun (q u^T + uq I) + Dt |uq| (2 q u^T + uq I), then
        // dq/ds = P / |s|.
        const Mat3 qu = q * u.transpose();
        Mat3 dq = (2.0 * dt_uq - dn_un) * qu - uq * dun;
        dq.diagonal().array() += dt_uq * uq;
        const Mat3 g = (dq - (dq * q) * q.transpose()) / sn;
        // Neighbours on the band directly (no damping term); a free point through add() (the
        // couplings' damping pattern must follow the stiffness's).
        const int up = block(hi), down = block(lo);
        if (row < w.interior_blocks && up == row + 1 && up < w.interior_blocks) {
          w.jacobian->stiffness.upper[static_cast<std::size_t>(row)] += g;
        } else {
          add(row, up, g, zero);
        }
        if (row < w.interior_blocks && down >= 0 && down == row - 1) {
          w.jacobian->stiffness.lower[static_cast<std::size_t>(down)] -= g;
        } else {
          add(row, down, -g, zero);
        }
      }
      // Seabed contact (recorded for seabed_contact_changed).
      double normal_force = 0.0;
      Mat3 contact_stiffness, contact_damping;
      const bool touching = seabed_contact(env, contact_k * scale, contact_c * scale, r[k], v[k],
                                           contact_stiffness, contact_damping, normal_force);
      w.jacobian->on_seabed[node_offset + k] = touching ? 1 : 0;
      if (touching) {
        k_self += contact_stiffness;
        c_self += contact_damping;
      }
      // Friction: the sticking spring-damper -(k P d + c P v) of each direction that sticks
      // (friction_force_impl's test); sliding friction is left out.
      if (has_friction && normal_force > 0.0) {
        const Vec3& nf = flat_normal;
        const Mat3 tangential = eye - nf * nf.transpose();
        Vec3 qa = tangential * q;
        const double qa_norm = qa.norm();
        qa = qa_norm > 1e-9 ? Vec3(qa / qa_norm) : Vec3::Zero();
        const Vec3 disp = tangential * (r[k] - evaluated.friction_anchors[l][k]),
                   vel = tangential * v[k];
        const double kt = contact_k * scale, ct = contact_c * scale;
        const Mat3 p_axial = qa * qa.transpose(), p_trans = tangential - p_axial;
        const auto sticks = [&](const Mat3& p, double mu) {
          if (mu <= 0.0) return false;
          const Vec3 stick = -(kt * (p * disp) + ct * (p * vel));
          return stick.norm() <= env.friction_static_ratio * mu * normal_force;
        };
        if (sticks(p_axial, env.friction_axial)) {
          k_self -= kt * p_axial;
          c_self -= ct * p_axial;
        }
        if (sticks(p_trans, env.friction_transverse)) {
          k_self -= kt * p_trans;
          c_self -= ct * p_trans;
        }
      }
      w.jacobian->stiffness.diag[static_cast<std::size_t>(row)] += k_self;
      w.jacobian->damping.diag[static_cast<std::size_t>(row)] += c_self;
    }
  }
}

ForceJacobian DynamicModel::force_jacobian(DynamicState& state) const {
  if (rigid_) {
    throw InputError(
        "the force Jacobian (modes, linearization) with bodies or rods is not "
        "supported yet");
  }
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    if (lines_[l].viscoelastic_offset >= 0) {
      // The Jacobian has rows for the nodes only, not for the static springs' strains.
      throw InputError(system_.lines[l].source,
                       fmt::format("line {}: the linearization does not cover viscoelastic line "
                                   "types yet",
                                   system_.lines[l].id));
    }
    if (lines_[l].viv_offset >= 0) {
      // Nor for the VIV lift phases, and the lift has no derivative in it.
      throw InputError(system_.lines[l].source,
                       fmt::format("line {}: the linearization does not cover line types with a "
                                   "VIV lift coefficient Cl yet",
                                   system_.lines[l].id));
    }
  }
  evaluate(state);
  detail::ImplicitWork& w = detail::ensure_work(*this, state);
  // Assembled into the workspace's own, not into the GenAlpha history's.
  if (w.own_jacobian.mass.size() != static_cast<std::size_t>(w.blocks))
    detail::size_jacobian(w, w.own_jacobian);
  w.jacobian = &w.own_jacobian;
  w.jacobian_id = 0;  // factors made from it are not the history's
  assemble_jacobian(state, 1.0, w);
  const auto n = static_cast<Eigen::Index>(3 * w.blocks);
  ForceJacobian j;
  const auto to_sparse = [&](const detail::BlockMatrix* m, Eigen::SparseMatrix<double>& out,
                             bool mass) {
    std::vector<Eigen::Triplet<double>> t;
    const auto put = [&](int row, int col, const Mat3& b) {
      for (int a = 0; a < 3; ++a) {
        for (int c = 0; c < 3; ++c) {
          if (b(a, c) != 0.0) t.emplace_back(3 * row + a, 3 * col + c, b(a, c));
        }
      }
    };
    for (int b = 0; b < w.blocks; ++b) {
      const auto k = static_cast<std::size_t>(b);
      if (mass) {
        put(b, b, w.jacobian->mass[k]);
        continue;
      }
      put(b, b, m->diag[k]);
      if (b < w.interior_blocks && b + 1 < w.interior_blocks &&
          w.line_of_block[k] == w.line_of_block[k + 1]) {
        put(b, b + 1, m->upper[k]);
        put(b + 1, b, m->lower[k]);
      }
    }
    if (!mass) {
      for (const auto& e : m->extra)
        put(e.row, e.col, e.value);
    }
    out.resize(n, n);
    out.setFromTriplets(t.begin(), t.end());
  };
  to_sparse(&w.jacobian->stiffness, j.stiffness, false);
  to_sparse(&w.jacobian->damping, j.damping, false);
  to_sparse(nullptr, j.mass, true);
  return j;
}

}  // namespace moorsim
