// Linearization of the lumped-mass model about a static equilibrium, its modes, and the vessel
// stiffness by static condensation (docs/theory.md, "Linearization and modal analysis").
#include "moorsim/modes.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/vectors.hpp"
#include "moorsim/error.hpp"

namespace moorsim {
namespace {

using moorsim::detail::Mat3;
using moorsim::detail::Vec3;

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Where the three position (and velocity) DOFs of a block live: in the state vector x (interior
// nodes, free points) or in the coupled kinematics (vessel points).
struct DofSlot {
  Eigen::Index position = -1;  // offset in x, -1 for a coupled point
  Eigen::Index velocity = -1;  // offset in x, -1 for a coupled point
  int coupled = -1;            // index in CoupledKinematics, -1 otherwise
  double step = 1.0;           // finite-difference step, m (and m/s)
};

// The force the model puts on a block, from the last evaluation of `work`.
Vec3 block_force(const DofBlock& b, const DynamicState& work) {
  if (b.line >= 0)
    return work.results()
        .node_forces[static_cast<std::size_t>(b.line)][static_cast<std::size_t>(b.node)];
  return work.results().point_forces[static_cast<std::size_t>(b.point)];
}

void check_state(const DynamicModel& model, const DynamicState& s) {
  const System& system = model.system();
  bool ok = s.x.size() == model.state_size() &&
            s.results().node_positions.size() == system.lines.size() &&
            s.results().point_positions.size() == system.points.size() &&
            s.coupled.positions.size() == model.coupled_points().size() &&
            s.coupled.velocities.size() == model.coupled_points().size();
  for (std::size_t l = 0; ok && l < system.lines.size(); ++l) {
    ok = s.results().node_positions[l].size() ==
         static_cast<std::size_t>(model.lines()[l].segments) + 1;
  }
  if (!ok) throw InputError("linearize: the state was not made by make_state() for this model");
  if (!s.x.allFinite()) throw InputError("linearize: the state holds non-finite values");
}

}  // namespace

void LinearizationOptions::validate() const {
  if (!(relative_step > 0.0 && relative_step <= 1e-2)) {
    throw InputError(fmt::format("LinearizationOptions::relative_step must be in (0, 0.01], got {}",
                                 relative_step));
  }
  if (max_dofs < 1) {
    throw InputError(
        fmt::format("LinearizationOptions::max_dofs must be at least 1, got {}", max_dofs));
  }
}

void ModalOptions::validate() const {
  if (count < 1)
    throw InputError(fmt::format("ModalOptions::count must be at least 1, got {}", count));
}

const char* to_string(ModeKind kind) {
  switch (kind) {
    case ModeKind::Longitudinal:
      return "longitudinal";
    case ModeKind::Transverse:
      return "transverse";
    case ModeKind::Vertical:
      return "vertical";
    case ModeKind::Mixed:
      return "mixed";
  }
  return "mixed";
}

LinearizedModel linearize(const DynamicModel& model, const DynamicState& equilibrium,
                          const LinearizationOptions& options) {
  options.validate();
  check_state(model, equilibrium);
  const System& system = model.system();
  const auto& lines = model.lines();
  for (std::size_t l = 0; l < lines.size(); ++l) {
    if (lines[l].viscoelastic_offset >= 0) {
      // The blocks are nodes only: a viscoelastic line's static-spring strains have none.
      throw InputError(system.lines[l].source,
                       fmt::format("line {}: the modal analysis does not cover viscoelastic line "
                                   "types yet",
                                   system.lines[l].id));
    }
    if (lines[l].viv_offset >= 0) {
      // Nor the VIV lift phases: the modes are those of the line without the lift.
      throw InputError(system.lines[l].source,
                       fmt::format("line {}: the modal analysis does not cover line types with a "
                                   "VIV lift coefficient Cl yet",
                                   system.lines[l].id));
    }
    if (lines[l].rope) {
      // Nor the rope models (the Jacobian has no rows for their states and tables).
      throw InputError(system.lines[l].source,
                       fmt::format("line {}: the modal analysis does not cover SYROPE line types "
                                   "or damping tables yet",
                                   system.lines[l].id));
    }
  }
  const auto np = system.points.size();

  // The shortest segment attached to each point sets its step.
  std::vector<double> point_scale(np, std::numeric_limits<double>::infinity());
  for (const auto& d : lines) {
    for (const int p : {d.anchor, d.fairlead}) {
      auto& s = point_scale[static_cast<std::size_t>(p)];
      s = std::min(s, d.segment_length);
    }
  }
  for (double& s : point_scale)
    if (!std::isfinite(s)) s = 1.0;

  // Blocks: interior nodes per line, then free points (the order of DynamicState::x), then the
  // coupled points.
  LinearizedModel lin;
  std::vector<DofSlot> slots;
  Eigen::Index free_offset = 0;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& d = lines[l];
    for (int i = 1; i < d.segments; ++i) {
      DofBlock b;
      b.line = static_cast<int>(l);
      b.node = i;
      lin.blocks.push_back(b);
      slots.push_back({d.offset + 3 * (i - 1), d.offset + 3 * (d.segments - 1) + 3 * (i - 1), -1,
                       options.relative_step * d.segment_length});
    }
    free_offset = std::max(free_offset, d.offset + 6 * (d.segments - 1));
  }
  for (std::size_t p = 0; p < np; ++p) {
    if (system.points[p].kind != PointKind::Free) continue;
    DofBlock b;
    b.point = static_cast<int>(p);
    lin.blocks.push_back(b);
    slots.push_back({free_offset, free_offset + 3, -1, options.relative_step * point_scale[p]});
    free_offset += 6;
  }
  const auto unknown_blocks = lin.blocks.size();
  for (std::size_t c = 0; c < model.coupled_points().size(); ++c) {
    DofBlock b;
    b.point = model.coupled_points()[c];
    lin.blocks.push_back(b);
    slots.push_back({-1, -1, static_cast<int>(c),
                     options.relative_step * point_scale[static_cast<std::size_t>(b.point)]});
  }
  lin.unknown_dofs = static_cast<int>(3 * unknown_blocks);
  lin.coupled_dofs = static_cast<int>(3 * (lin.blocks.size() - unknown_blocks));
  const auto n = static_cast<Eigen::Index>(3 * lin.blocks.size());
  if (n > options.max_dofs) {
    throw InputError(fmt::format(
        "linearize: the model has {} degrees of freedom ({} unknown, {} coupled), more than the "
        "dense limit of {} (LinearizationOptions::max_dofs); use fewer segments",
        n, lin.unknown_dofs, lin.coupled_dofs, options.max_dofs));
  }

  // The work state: the equilibrium at rest, without external loads; seabed friction (if any)
  // holds every grounded node where it rests.
  DynamicState work = equilibrium;
  work.external_node_forces.clear();
  Eigen::VectorXd x = equilibrium.x;
  for (const DofSlot& s : slots)
    if (s.velocity >= 0) x.segment<3>(s.velocity).setZero();
  CoupledKinematics coupled = equilibrium.coupled;
  for (Vec3& v : coupled.velocities)
    v.setZero();
  Eigen::VectorXd dxdt;
  model.state_derivative(equilibrium.time, x, coupled, dxdt, work);
  work.friction_anchors = work.results().node_positions;
  model.state_derivative(equilibrium.time, x, coupled, dxdt, work);

  // Geometry of the blocks at the equilibrium.
  for (DofBlock& b : lin.blocks) {
    if (b.line < 0) {
      b.position = work.results().point_positions[static_cast<std::size_t>(b.point)];
      continue;
    }
    const auto& r = work.results().node_positions[static_cast<std::size_t>(b.line)];
    const auto k = static_cast<std::size_t>(b.node);
    b.position = r[k];
    const Vec3 t = r[k + 1] - r[k - 1];
    b.tangent = t.norm() > 0.0 ? Vec3(t.normalized()) : Vec3::UnitZ();
    const Vec3 span = r.back() - r.front();
    const Vec3 horizontal(span.x(), span.y(), 0.0);
    const Vec3 along = horizontal.norm() > 1e-9 * (span.norm() + 1.0)
                           ? Vec3(horizontal.normalized())
                           : Vec3::UnitX();
    b.plane_normal = Vec3::UnitZ().cross(along);
  }
  for (const int p : model.coupled_points())
    lin.coupled_forces.push_back(work.results().point_forces[static_cast<std::size_t>(p)]);

  const auto gather = [&](Eigen::VectorXd& f) {
    for (std::size_t b = 0; b < lin.blocks.size(); ++b)
      f.segment<3>(static_cast<Eigen::Index>(3 * b)) = block_force(lin.blocks[b], work);
  };
  Eigen::VectorXd f_plus(n), f_minus(n);

  // K = -dF/dr by central differences, one DOF at a time.
  lin.stiffness.resize(n, n);
  for (std::size_t b = 0; b < slots.size(); ++b) {
    const DofSlot& s = slots[b];
    for (int c = 0; c < 3; ++c) {
      const auto col = static_cast<Eigen::Index>(3 * b + static_cast<std::size_t>(c));
      double& coordinate = s.position >= 0
                               ? x[s.position + c]
                               : coupled.positions[static_cast<std::size_t>(s.coupled)][c];
      const double original = coordinate;
      coordinate = original + s.step;
      model.state_derivative(equilibrium.time, x, coupled, dxdt, work);
      gather(f_plus);
      coordinate = original - s.step;
      model.state_derivative(equilibrium.time, x, coupled, dxdt, work);
      gather(f_minus);
      coordinate = original;
      lin.stiffness.col(col) = -(f_plus - f_minus) / (2.0 * s.step);
    }
  }
  // Symmetrise: the static forces (tension, weight, seabed spring) derive from an energy, so the
  // exact K is symmetric; the difference is finite-difference error (and friction, if any).
  const double norm = lin.stiffness.norm();
  lin.asymmetry = norm > 0.0 ? (lin.stiffness - lin.stiffness.transpose()).norm() / norm : 0.0;
  lin.stiffness = 0.5 * (lin.stiffness + lin.stiffness.transpose()).eval();

  // C = -dF/dv, the same way on the velocities.
  if (options.damping) {
    lin.damping.resize(n, n);
    for (std::size_t b = 0; b < slots.size(); ++b) {
      const DofSlot& s = slots[b];
      for (int c = 0; c < 3; ++c) {
        const auto col = static_cast<Eigen::Index>(3 * b + static_cast<std::size_t>(c));
        double& rate = s.velocity >= 0 ? x[s.velocity + c]
                                       : coupled.velocities[static_cast<std::size_t>(s.coupled)][c];
        rate = s.step;
        model.state_derivative(equilibrium.time, x, coupled, dxdt, work);
        gather(f_plus);
        rate = -s.step;
        model.state_derivative(equilibrium.time, x, coupled, dxdt, work);
        gather(f_minus);
        rate = 0.0;
        lin.damping.col(col) = -(f_plus - f_minus) / (2.0 * s.step);
      }
    }
  }

  // M: the model's own nodal mass, read from its response to probe loads P e_d on every interior
  // node and on one end node of each free point (an end node's load goes to its point). The
  // acceleration is M^-1 (F + P e_d), so its change is M^-1 e_d P exactly; each 3x3 block is
  // inverted.
  model.state_derivative(equilibrium.time, x, coupled, dxdt, work);
  std::vector<Vec3> base(unknown_blocks);
  double scale = 1.0;
  for (std::size_t b = 0; b < unknown_blocks; ++b) {
    const DofBlock& blk = lin.blocks[b];
    base[b] = blk.line >= 0
                  ? work.results().node_accelerations[static_cast<std::size_t>(blk.line)]
                                                     [static_cast<std::size_t>(blk.node)]
                  : work.results().point_accelerations[static_cast<std::size_t>(blk.point)];
    scale = std::max(scale, block_force(blk, work).norm());
  }
  // One attached end node per free point: (line, node).
  std::vector<std::pair<int, int>> point_end(np, {-1, -1});
  for (std::size_t l = 0; l < lines.size(); ++l) {
    for (const auto& [p, node] :
         {std::pair{lines[l].anchor, 0}, std::pair{lines[l].fairlead, lines[l].segments}}) {
      auto& e = point_end[static_cast<std::size_t>(p)];
      if (e.first < 0) e = {static_cast<int>(l), node};
    }
  }
  std::vector<Mat3> inverse_mass(unknown_blocks, Mat3::Zero());
  work.external_node_forces.resize(lines.size());
  for (std::size_t l = 0; l < lines.size(); ++l)
    work.external_node_forces[l].assign(static_cast<std::size_t>(lines[l].segments) + 1,
                                        Vec3::Zero());
  for (int dir = 0; dir < 3; ++dir) {
    const Vec3 probe = scale * Vec3::Unit(dir);
    for (const DofBlock& blk : lin.blocks) {
      if (blk.line >= 0) {
        work.external_node_forces[static_cast<std::size_t>(blk.line)]
                                 [static_cast<std::size_t>(blk.node)] = probe;
      } else if (system.points[static_cast<std::size_t>(blk.point)].kind == PointKind::Free) {
        const auto [l, node] = point_end[static_cast<std::size_t>(blk.point)];
        if (l >= 0)
          work.external_node_forces[static_cast<std::size_t>(l)][static_cast<std::size_t>(node)] =
              probe;
      }
    }
    model.state_derivative(equilibrium.time, x, coupled, dxdt, work);
    for (std::size_t b = 0; b < unknown_blocks; ++b) {
      const DofBlock& blk = lin.blocks[b];
      const Vec3 acc =
          blk.line >= 0 ? work.results().node_accelerations[static_cast<std::size_t>(blk.line)]
                                                           [static_cast<std::size_t>(blk.node)]
                        : work.results().point_accelerations[static_cast<std::size_t>(blk.point)];
      inverse_mass[b].col(dir) = (acc - base[b]) / scale;
    }
  }
  lin.mass = Eigen::MatrixXd::Zero(lin.unknown_dofs, lin.unknown_dofs);
  for (std::size_t b = 0; b < unknown_blocks; ++b) {
    const DofBlock& blk = lin.blocks[b];
    Mat3 m;
    if (blk.line < 0 && point_end[static_cast<std::size_t>(blk.point)].first < 0) {
      // A free point without lines: its own mass and added mass.
      const Point& p = system.points[static_cast<std::size_t>(blk.point)];
      m = (p.mass + system.environment.water_density * p.volume * p.added_mass) * Mat3::Identity();
    } else {
      const Mat3 sym = 0.5 * (inverse_mass[b] + inverse_mass[b].transpose());
      m = sym.inverse();
      m = (0.5 * (m + m.transpose())).eval();
    }
    if (!m.allFinite() || !(m.determinant() > 0.0)) {
      throw SolverError(fmt::format(
          "linearize: the nodal mass of {} is not positive definite",
          blk.line >= 0
              ? fmt::format("line {} node {}", system.lines[static_cast<std::size_t>(blk.line)].id,
                            blk.node)
              : fmt::format("point {}", system.points[static_cast<std::size_t>(blk.point)].id)));
    }
    lin.mass.block<3, 3>(static_cast<Eigen::Index>(3 * b), static_cast<Eigen::Index>(3 * b)) = m;
  }
  return lin;
}

ModalResult modal_analysis(const DynamicModel& model, const LinearizedModel& linear,
                           const ModalOptions& options) {
  options.validate();
  const System& system = model.system();
  if (options.line < -1 || options.line >= static_cast<int>(system.lines.size())) {
    throw InputError(fmt::format("modal analysis: line index {} out of range (the system has {})",
                                 options.line, system.lines.size()));
  }
  const auto unknown_blocks = static_cast<std::size_t>(linear.unknown_dofs / 3);
  // The scope's DOFs.
  std::vector<Eigen::Index> dofs;
  for (std::size_t b = 0; b < unknown_blocks; ++b) {
    if (options.line >= 0 && linear.blocks[b].line != options.line) continue;
    for (int c = 0; c < 3; ++c)
      dofs.push_back(static_cast<Eigen::Index>(3 * b) + c);
  }
  ModalResult result;
  result.line = options.line;
  result.dofs = static_cast<int>(dofs.size());
  if (dofs.empty()) return result;
  const auto m = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXd k(m, m), mass(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      k(i, j) =
          linear.stiffness(dofs[static_cast<std::size_t>(i)], dofs[static_cast<std::size_t>(j)]);
      mass(i, j) =
          linear.mass(dofs[static_cast<std::size_t>(i)], dofs[static_cast<std::size_t>(j)]);
    }
  }
  // K phi = omega^2 M phi with M symmetric positive definite (Cholesky of M, then a symmetric
  // eigen problem).
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      k, mass, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) {
    throw SolverError(fmt::format("modal analysis: the eigen solver failed ({} DOFs)", m));
  }
  const Eigen::Index count = std::min<Eigen::Index>(options.count, m);
  const std::size_t nl = system.lines.size();
  result.summary.status = SolverStatus::Converged;
  for (Eigen::Index j = 0; j < count; ++j) {
    Mode mode;
    mode.eigenvalue = solver.eigenvalues()[j];
    {
      const Eigen::VectorXd phi = solver.eigenvectors().col(j);
      const Eigen::VectorXd kp = k * phi, mp = mass * phi;
      const double scale = kp.norm() + std::abs(mode.eigenvalue) * mp.norm();
      const double r = scale > 0.0 ? (kp - mode.eigenvalue * mp).norm() / scale : 0.0;
      result.summary.residual = std::max(result.summary.residual, r);
    }
    const double omega = std::sqrt(std::max(mode.eigenvalue, 0.0));
    mode.frequency = omega / (2.0 * std::numbers::pi);
    mode.period =
        mode.frequency > 0.0 ? 1.0 / mode.frequency : std::numeric_limits<double>::infinity();
    Eigen::VectorXd shape = Eigen::VectorXd::Zero(linear.unknown_dofs);
    for (Eigen::Index i = 0; i < m; ++i)
      shape[dofs[static_cast<std::size_t>(i)]] = solver.eigenvectors()(i, j);
    // Normalise: the largest nodal displacement is 1, its largest component positive.
    double largest = 0.0;
    std::size_t at = 0;
    for (std::size_t b = 0; b < unknown_blocks; ++b) {
      const double d = shape.segment<3>(static_cast<Eigen::Index>(3 * b)).norm();
      if (d > largest) {
        largest = d;
        at = b;
      }
    }
    if (largest > 0.0) {
      Eigen::Index c = 0;
      shape.segment<3>(static_cast<Eigen::Index>(3 * at)).cwiseAbs().maxCoeff(&c);
      const double sign = shape[static_cast<Eigen::Index>(3 * at) + c] < 0.0 ? -1.0 : 1.0;
      shape *= sign / largest;
    }
    mode.modal_mass = shape.dot(linear.mass * shape);
    // Energy shares per direction and per owner.
    std::vector<double> line_energy(nl, 0.0), point_energy(system.points.size(), 0.0);
    double along = 0.0, across = 0.0, normal = 0.0;
    for (std::size_t b = 0; b < unknown_blocks; ++b) {
      const DofBlock& blk = linear.blocks[b];
      const auto o = static_cast<Eigen::Index>(3 * b);
      const Vec3 d = shape.segment<3>(o);
      const Mat3 mb = linear.mass.block<3, 3>(o, o);
      const double energy = d.dot(mb * d);
      if (blk.line >= 0) {
        line_energy[static_cast<std::size_t>(blk.line)] += energy;
        const Vec3 t = blk.tangent;
        Vec3 n1 = blk.plane_normal - blk.plane_normal.dot(t) * t;
        n1 = n1.norm() > 1e-9 ? Vec3(n1.normalized()) : Vec3(t.unitOrthogonal());
        const Vec3 n2 = t.cross(n1);
        along += std::pow(d.dot(t), 2) * t.dot(mb * t);
        across += std::pow(d.dot(n1), 2) * n1.dot(mb * n1);
        normal += std::pow(d.dot(n2), 2) * n2.dot(mb * n2);
      } else {
        point_energy[static_cast<std::size_t>(blk.point)] += energy;
        normal += d.z() * d.z() * mb(2, 2);
        across += d.x() * d.x() * mb(0, 0) + d.y() * d.y() * mb(1, 1);
      }
    }
    const double total = along + across + normal;
    if (total > 0.0) {
      mode.longitudinal_share = along / total;
      mode.transverse_share = across / total;
      mode.vertical_share = normal / total;
    }
    constexpr double kKindShare = 0.75;
    if (mode.longitudinal_share >= kKindShare) {
      mode.kind = ModeKind::Longitudinal;
    } else if (mode.transverse_share >= kKindShare) {
      mode.kind = ModeKind::Transverse;
    } else if (mode.vertical_share >= kKindShare) {
      mode.kind = ModeKind::Vertical;
    }
    double energy_sum = 0.0;
    for (const double e : line_energy)
      energy_sum += e;
    for (const double e : point_energy)
      energy_sum += e;
    double best = -1.0;
    for (std::size_t l = 0; l < nl; ++l) {
      if (line_energy[l] > best) {
        best = line_energy[l];
        mode.dominant_line = static_cast<int>(l);
      }
    }
    for (std::size_t p = 0; p < point_energy.size(); ++p) {
      if (point_energy[p] > best) {
        best = point_energy[p];
        mode.dominant_line = -1;
        mode.dominant_point = static_cast<int>(p);
      }
    }
    mode.dominant_share = energy_sum > 0.0 ? best / energy_sum : 0.0;
    // Per line node and per point.
    mode.point_shapes.assign(system.points.size(), Vec3::Zero());
    for (std::size_t b = 0; b < unknown_blocks; ++b) {
      const DofBlock& blk = linear.blocks[b];
      if (blk.line < 0)
        mode.point_shapes[static_cast<std::size_t>(blk.point)] =
            shape.segment<3>(static_cast<Eigen::Index>(3 * b));
    }
    mode.line_shapes.resize(nl);
    for (std::size_t l = 0; l < nl; ++l) {
      const auto& d = model.lines()[l];
      auto& ls = mode.line_shapes[l];
      ls.assign(static_cast<std::size_t>(d.segments) + 1, Vec3::Zero());
      ls.front() = mode.point_shapes[static_cast<std::size_t>(d.anchor)];
      ls.back() = mode.point_shapes[static_cast<std::size_t>(d.fairlead)];
    }
    for (std::size_t b = 0; b < unknown_blocks; ++b) {
      const DofBlock& blk = linear.blocks[b];
      if (blk.line >= 0)
        mode.line_shapes[static_cast<std::size_t>(blk.line)][static_cast<std::size_t>(blk.node)] =
            shape.segment<3>(static_cast<Eigen::Index>(3 * b));
    }
    mode.shape = std::move(shape);
    result.modes.push_back(std::move(mode));
  }
  return result;
}

ModalResult modal_analysis(const DynamicModel& model, const DynamicState& equilibrium,
                           const ModalOptions& options, const LinearizationOptions& linearization) {
  options.validate();
  return modal_analysis(model, linearize(model, equilibrium, linearization), options);
}

Eigen::MatrixXd condensed_coupled_stiffness(const LinearizedModel& linear) {
  const Eigen::Index n = linear.unknown_dofs, c = linear.coupled_dofs;
  const Eigen::MatrixXd kcc = linear.stiffness.bottomRightCorner(c, c);
  if (n == 0 || c == 0) return kcc;
  // K_cc - K_cu K_uu^-1 K_uc: the unknown DOFs move so that their forces stay balanced.
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(linear.stiffness.topLeftCorner(n, n));
  const double rcond = lu.rcond();
  if (!(rcond > 1e-14)) {
    throw SolverError(
        fmt::format("condensation: the stiffness of the unknown DOFs is singular (reciprocal "
                    "condition {:.3g}); "
                    "a slack or unrestrained line or point has no static stiffness",
                    rcond));
  }
  const Eigen::MatrixXd x = lu.solve(linear.stiffness.topRightCorner(n, c));
  const Eigen::MatrixXd kc = kcc - linear.stiffness.bottomLeftCorner(c, n) * x;
  if (!kc.allFinite()) throw SolverError("condensation: non-finite condensed stiffness");
  return 0.5 * (kc + kc.transpose());
}

Matrix6d vessel_stiffness_lumped_mass(const DynamicModel& model, const LinearizedModel& linear,
                                      const Pose& pose) {
  if (linear.coupled_dofs == 0)
    throw InputError("vessel stiffness: the system has no vessel (coupled) points");
  (void)model;
  const Eigen::MatrixXd kc = condensed_coupled_stiffness(linear);
  const auto nc = static_cast<std::size_t>(linear.coupled_dofs / 3);
  const auto first = linear.blocks.size() - nc;
  // Rigid-body map of the vessel DOFs (surge, sway, heave, roll, pitch, yaw) to the vessel points:
  // dr_i = dt + dtheta x a_i = [I  -skew(a_i)] dq (theory, K1).
  Eigen::MatrixXd motion(linear.coupled_dofs, 6);
  Matrix6d geometric = Matrix6d::Zero();
  for (std::size_t i = 0; i < nc; ++i) {
    const Vec3 arm = linear.blocks[first + i].position - pose.translation;
    const auto r = static_cast<Eigen::Index>(3 * i);
    motion.block<3, 3>(r, 0).setIdentity();
    motion.block<3, 3>(r, 3) = -skew(arm);
    // The arm turns with the vessel: d(a x f) includes skew(f) skew(a) dtheta (theory, K3).
    geometric.block<3, 3>(3, 3) += skew(linear.coupled_forces[i]) * skew(arm);
  }
  // Force rows sum the point forces and moment rows sum arm x force, i.e. the transpose of the
  // motion map: K6 = T^T K_c T - geometric.
  const Matrix6d k6 = motion.transpose() * kc * motion;
  return k6 - geometric;
}

Matrix6d vessel_stiffness_lumped_mass(const DynamicModel& model, const DynamicState& equilibrium,
                                      const Pose& pose, const LinearizationOptions& linearization) {
  return vessel_stiffness_lumped_mass(model, linearize(model, equilibrium, linearization), pose);
}

}  // namespace moorsim
