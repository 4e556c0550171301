// Generalized-alpha time integration of the lumped-mass model (Chung and Hulbert 1993; docs/
// theory.md, "Implicit time integration"): Newton on the analytic block Jacobian (jacobian.cpp)
// with a line search on the residual, step halving when Newton fails, and automatic steps from the
// local error estimate. Also the mooring step of the explicit schemes (fixed or automatic).
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>

#include "dynamics/body.hpp"
#include "dynamics/implicit.hpp"
#include "model/deep_handle_impl.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"

namespace moorsim {

const DynamicResults& DynamicState::no_results() {
  static const DynamicResults none;
  return none;
}

namespace detail {

template class DeepHandle<DynamicWorkspace>;
template class DeepHandle<GenAlphaMemory>;
template class DeepHandle<DynamicResults>;

DynamicWorkspace::DynamicWorkspace() = default;
DynamicWorkspace::~DynamicWorkspace() = default;
DynamicWorkspace::DynamicWorkspace(const DynamicWorkspace& o)
    : k1(o.k1),
      k2(o.k2),
      k3(o.k3),
      k4(o.k4),
      xtmp(o.xtmp),
      coupled_tmp(o.coupled_tmp),
      coupled_start(o.coupled_start),
      point_mass(o.point_mass),
      evaluated_x(o.evaluated_x),
      evaluated_coupled(o.evaluated_coupled),
      evaluated(o.evaluated),
      outputs_current(o.outputs_current),
      spline_second(o.spline_second),
      spline_slope(o.spline_slope),
      spline_chord(o.spline_chord),
      spline_sweep(o.spline_sweep),
      rod_fluid(o.rod_fluid),
      evaluated_time(o.evaluated_time),
      implicit(o.implicit ? std::make_unique<ImplicitWork>(*o.implicit) : nullptr) {
  if (implicit) implicit->jacobian = nullptr;  // it pointed into another state: set per use
}
DynamicWorkspace::DynamicWorkspace(DynamicWorkspace&& o) noexcept = default;
DynamicWorkspace& DynamicWorkspace::operator=(DynamicWorkspace&& o) noexcept = default;
DynamicWorkspace& DynamicWorkspace::operator=(const DynamicWorkspace& o) {
  if (this == &o) return *this;
  DynamicWorkspace copy(o);
  *this = std::move(copy);
  return *this;
}

std::uint64_t new_jacobian_id() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

ImplicitWork& ensure_work(const DynamicModel& model, DynamicState& state) {
  DynamicWorkspace& space = workspace(model, state);
  if (ImplicitWork* w = space.implicit.get()) return *w;
  auto w = std::make_unique<ImplicitWork>();
  const auto& lines = model.lines();
  const System& system = model.system();
  Eigen::Index offset = 0;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& d = lines[l];
    w->line_first_block.push_back(w->blocks);
    w->line_block_count.push_back(d.segments - 1);
    for (int i = 1; i < d.segments; ++i) {
      w->position_index.push_back(d.offset + 3 * (i - 1));
      w->velocity_index.push_back(d.offset + 3 * (d.segments - 1) + 3 * (i - 1));
      w->line_of_block.push_back(static_cast<int>(l));
      ++w->blocks;
    }
    offset = std::max(offset, d.offset + 6 * (d.segments - 1));
  }
  w->interior_blocks = w->blocks;
  w->point_block.assign(system.points.size(), -1);
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    if (system.points[i].kind != PointKind::Free) continue;
    w->point_block[i] = w->blocks++;
    w->position_index.push_back(offset);
    w->velocity_index.push_back(offset + 3);
    offset += 6;
  }
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const int count = w->line_block_count[l];
    if (count <= 0) continue;
    const auto first = static_cast<std::size_t>(w->line_first_block[l]);
    w->chunks.push_back({3 * static_cast<Eigen::Index>(first), w->position_index[first],
                         w->velocity_index[first], 3 * static_cast<Eigen::Index>(count)});
  }
  // Bodies and rods: their blocks after the free points' (rotations are not chunks).
  w->rigid_first_block = w->blocks;
  const RigidSystem* rigid = model.rigid_system();
  const std::vector<RigidDofBlock> rigid_blocks =
      rigid ? rigid->dof_blocks() : std::vector<RigidDofBlock>{};
  for (const RigidDofBlock& b : rigid_blocks) {
    w->position_index.push_back(b.position);
    w->velocity_index.push_back(b.velocity);
    w->rigid_block_kind.push_back(static_cast<int>(b.kind));
    offset += b.kind == RigidDofBlock::Kind::Quaternion ? 7 : 6;
    ++w->blocks;
  }
  for (int b = w->interior_blocks; b < w->blocks; ++b) {
    const auto k = static_cast<std::size_t>(b);
    const auto dof = 3 * static_cast<Eigen::Index>(b);
    if (b >= w->rigid_first_block) {
      const auto kind = rigid_blocks[k - static_cast<std::size_t>(w->rigid_first_block)].kind;
      if (kind != RigidDofBlock::Kind::Translation) {
        w->rotations.push_back({dof, w->position_index[k], w->velocity_index[k],
                                kind == RigidDofBlock::Kind::Quaternion});
        continue;
      }
    }
    w->chunks.push_back({dof, w->position_index[k], w->velocity_index[k], 3});
  }
  w->rotation_base.setZero(3 * static_cast<Eigen::Index>(w->rotations.size()));
  if (offset != model.state_size()) {
    throw SolverError("implicit integrator: the state layout does not match the model (a bug)");
  }
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& d = lines[l];
    if (d.segments < 2) continue;
    for (const int p : {d.anchor, d.fairlead}) {
      const int pb = w->point_block[static_cast<std::size_t>(p)];
      if (pb < 0) continue;
      if (p == d.fairlead && d.fairlead == d.anchor) continue;
      w->couplings.push_back(
          {static_cast<int>(l), pb, std::vector<Mat3>(static_cast<std::size_t>(d.segments - 1))});
    }
  }
  // A line with an end on a body or rod couples to the blocks of the objects that move it.
  for (std::size_t l = 0; rigid && l < lines.size(); ++l) {
    const auto& d = lines[l];
    if (d.segments < 2) continue;
    for (const int p : {d.anchor, d.fairlead}) {
      for (const int object : rigid->objects_moving(p)) {
        for (std::size_t k = 0; k < rigid_blocks.size(); ++k) {
          if (rigid_blocks[k].object != object) continue;
          const int block = w->rigid_first_block + static_cast<int>(k);
          bool known = false;
          for (const LinePointCoupling& c : w->couplings)
            known = known || (c.line == static_cast<int>(l) && c.point_block == block);
          if (known) continue;
          w->couplings.push_back({static_cast<int>(l), block,
                                  std::vector<Mat3>(static_cast<std::size_t>(d.segments - 1))});
        }
      }
    }
  }
  const auto nb = static_cast<std::size_t>(w->blocks);
  std::size_t line_nodes = 0;
  for (const auto& d : lines)
    line_nodes += static_cast<std::size_t>(d.segments) + 1;
  w->line_nodes = line_nodes;
  w->matrix.resize(w->blocks);
  w->pivot_inverse.assign(nb, Mat3::Zero());
  w->multiplier.assign(nb, Mat3::Zero());
  const Eigen::Index n = 3 * w->blocks;
  for (Eigen::VectorXd* v : {&w->a_new, &w->a_trial, &w->residual, &w->correction, &w->forces_rhs})
    v->setZero(n);
  for (Eigen::VectorXd* v : {&w->x_new, &w->x_alpha, &w->dxdt})
    v->setZero(model.state_size());
  w->coupled_alpha = state.coupled;
  w->coupled_end = state.coupled;
  state.integrator.message.reserve(256);
  space.implicit = std::move(w);
  return *space.implicit;
}

void size_jacobian(const ImplicitWork& w, BlockJacobian& j) {
  j.stiffness.resize(w.blocks);
  j.damping.resize(w.blocks);
  j.mass.assign(static_cast<std::size_t>(w.blocks), Mat3::Zero());
  j.on_seabed.assign(w.line_nodes, 0);
  j.assembled = false;
}

GenAlphaMemory& ensure_memory(const DynamicModel& model, DynamicState& state) {
  const ImplicitWork& w = ensure_work(model, state);
  GenAlphaMemory& m = state.genalpha.ensure();
  const Eigen::Index n = 3 * w.blocks;
  if (m.acceleration.size() != n || m.accel_x.size() != model.state_size() ||
      m.jacobian.mass.size() != static_cast<std::size_t>(w.blocks) ||
      m.jacobian.on_seabed.size() != w.line_nodes) {
    // Not made for this model: an empty history laid out for it.
    m = GenAlphaMemory{};
    for (Eigen::VectorXd* v :
         {&m.acceleration, &m.acceleration_previous, &m.acceleration_back2, &m.acceleration_back3})
      v->setZero(n);
    m.accel_x.setZero(model.state_size());
    size_jacobian(w, m.jacobian);
  }
  return m;
}

}  // namespace detail

void GenAlphaHistory::clear() {
  detail::GenAlphaMemory* m = memory();
  if (m == nullptr) return;
  m->previous_step = 0.0;
  m->equal_steps = 0;
  m->accel_valid = false;
  m->next_step = 0.0;
  m->jacobian.assembled = false;
  m->factored_step = 0.0;
  m->factor_ok = false;
  m->jacobian_id = 0;
}

namespace {

using detail::Mat3;
using detail::Vec3;

void record_step(IntegratorLog& log, double h, long count) {
  if (count <= 0) return;
  log.min_step = log.steps == 0 ? h : std::min(log.min_step, h);
  log.max_step = std::max(log.max_step, h);
  log.last_step = h;
  log.steps += count;
}

// Parameters of the generalized-alpha method from the spectral radius at infinite frequency
// (Chung and Hulbert 1993, eq. 25 and 17-18).
struct AlphaParameters {
  double alpha_m, alpha_f, gamma, beta;
  explicit AlphaParameters(double rho) {
    alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
    alpha_f = rho / (rho + 1.0);
    gamma = 0.5 - alpha_m + alpha_f;
    beta = 0.25 * (1.0 - alpha_m + alpha_f) * (1.0 - alpha_m + alpha_f);
  }
};

}  // namespace

void DynamicModel::record_explicit_steps(IntegratorLog& log, double h, int steps) {
  record_step(log, h, steps);
}

double DynamicModel::initial_mooring_step() const {
  if (!options_.auto_time_step || options_.scheme == TimeScheme::GenAlpha)
    return options_.time_step;
  const double stable = stable_step_estimate();
  return std::isfinite(stable) && stable > 0.0 ? options_.auto_step_safety * stable
                                               : options_.time_step;
}

double DynamicModel::mooring_step() const {
  return mooring_step_;
}

void DynamicModel::integrate_implicit(DynamicState& s, const CoupledKinematics& next, double span,
                                      double dt_coupling, double drag_scale) const {
  detail::ImplicitWork& w = detail::ensure_work(*this, s);
  detail::GenAlphaMemory& m = detail::ensure_memory(*this, s);
  detail::DynamicWorkspace& space = detail::workspace(*this, s);
  // The Jacobian is the history's (a state copied, restored or swapped in carries its own); the
  // factors are made again from it at its step when they are another's, which gives the same
  // factors bit for bit.
  w.jacobian = &m.jacobian;
  if (w.jacobian_id != m.jacobian_id || w.factored_step != m.factored_step ||
      w.factor_ok != m.factor_ok) {
    w.factor_ok = false;
    w.factored_step = m.factored_step;
    if (m.jacobian.assembled && m.factor_ok && m.factored_step > 0.0) {
      const AlphaParameters p(options_.rho_infinity);
      const double h = m.factored_step;
      w.factor_ok = detail::factor_iteration_matrix(
          w, 1.0 - p.alpha_m, (1.0 - p.alpha_f) * p.beta * h * h, (1.0 - p.alpha_f) * p.gamma * h);
    }
    w.jacobian_id = m.jacobian_id;
  }
  const AlphaParameters ga(options_.rho_infinity);
  const double g = system_.environment.gravity;
  const auto nb = static_cast<std::size_t>(w.blocks);

  // The coupled points move linearly over the coupling step (their orientation held), as in the
  // explicit schemes.
  CoupledKinematics& start = space.coupled_start;
  for (std::size_t k = 0; k < start.positions.size(); ++k) {
    start.positions[k] = s.coupled.positions[k];
    start.velocities[k] = s.coupled.velocities[k];
  }
  if (start.orientations.size() != s.coupled.orientations.size())
    start.orientations = s.coupled.orientations;
  for (std::size_t k = 0; k < start.orientations.size(); ++k)
    start.orientations[k] = s.coupled.orientations[k];
  // Coupled bodies and rods: from their motion at the start to `next`'s (held when it has none),
  // as in the explicit schemes.
  if (start.rigid.size() != s.coupled.rigid.size()) start.rigid = s.coupled.rigid;
  std::copy(s.coupled.rigid.begin(), s.coupled.rigid.end(), start.rigid.begin());
  const std::vector<RigidMotion>& rigid_end = next.rigid.empty() ? start.rigid : next.rigid;
  for (CoupledKinematics* c : {&w.coupled_alpha, &w.coupled_end}) {
    if (c->orientations.size() != start.orientations.size()) c->orientations = start.orientations;
    if (c->rigid.size() != start.rigid.size()) c->rigid = start.rigid;
  }
  const auto interpolate = [&](double tau, CoupledKinematics& into) {
    for (std::size_t k = 0; k < start.orientations.size(); ++k)
      into.orientations[k] = start.orientations[k];
    const double f = tau / span;
    for (std::size_t k = 0; k < start.positions.size(); ++k) {
      into.positions[k] = (1.0 - f) * start.positions[k] + f * next.positions[k];
      into.velocities[k] = (1.0 - f) * start.velocities[k] + f * next.velocities[k];
    }
    for (std::size_t k = 0; k < start.rigid.size(); ++k)
      detail::interpolate_motion(start.rigid[k], rigid_end[k], f, into.rigid[k]);
  };

  const auto gather_accelerations = [&](const Eigen::VectorXd& dxdt, Eigen::VectorXd& a) {
    for (const detail::ImplicitWork::Chunk& c : w.chunks)
      a.segment(c.dof, c.size) = dxdt.segment(c.velocity, c.size);
    for (const detail::ImplicitWork::Rotation& r : w.rotations)
      a.segment<3>(r.dof) = dxdt.segment<3>(r.velocity);
  };
  // The algorithmic acceleration a_n: kept from the last step when the state is where that step
  // left it, otherwise (first step, a state changed by relax, solve_static or the caller) the
  // physical acceleration M^-1 F. The time is compared to a rounding of the step: a caller may
  // set it to an exact multiple of its coupling step after each step (run_core does).
  if (!m.accel_valid || std::abs(m.accel_time - s.time) > 1e-9 * dt_coupling ||
      m.accel_x.size() != s.x.size() ||
      std::memcmp(m.accel_x.data(), s.x.data(),
                  sizeof(double) * static_cast<std::size_t>(s.x.size())) != 0) {
    derivative(s.time, s.x, s.coupled, w.dxdt, s, drag_scale);
    gather_accelerations(w.dxdt, m.acceleration);
    m.previous_step = 0.0;  // no history for the predictor
    m.equal_steps = 0;
  }
  m.accel_valid = false;  // until this coupling step has succeeded (an exception may leave it)

  // With alpha_f = 0 the converged residual is evaluated at x_(n+1) with the coupled points at the
  // end of the step (to round-off of the interpolation): the state's output fields are those of the
  // end of the step already, unless friction anchors move after it (or the orientations changed
  // over it, checked at the end).
  const bool friction =
      system_.environment.friction_transverse > 0.0 || system_.environment.friction_axial > 0.0;
  const bool reuse_outputs = ga.alpha_f == 0.0 && !friction && drag_scale == 1.0;

  // One generalized-alpha step of h from (s.x, m.acceleration) at tau: true when Newton converged,
  // with the new state in w.x_new and w.a_new.
  const double tolerance = options_.newton_tolerance;
  double last_residual = 0.0;
  int last_iterations = 0;      // Newton iterations of the last attempt
  bool fresh_start = false;     // rebuild the iteration matrix at the predictor
  bool assembled_here = false;  // the last attempt assembled a Jacobian of its own
  const auto newton_step_once = [&](double tau, double h) {
    const double t_alpha = s.time + (1.0 - ga.alpha_f) * h;
    interpolate(tau + (1.0 - ga.alpha_f) * h, w.coupled_alpha);
    const Eigen::VectorXd &a_n = m.acceleration, &x_n = s.x;
    // Newmark, per contiguous run of coordinates (a line's interior nodes, a free point):
    // r = r_n + h v_n + h^2 ((1/2 - beta) a_n + beta a), v = v_n + h ((1 - gamma) a_n + gamma a)
    // for a trial a = a_(n+1). The residual needs only x_(n+1-alpha_f) = (1 - alpha_f) x_(n+1) +
    // alpha_f x_n, linear in a: its part without a is formed once per step (in x_new, which holds
    // x_(n+1) only once Newton has converged).
    const double da_r = (1.0 - ga.alpha_f) * ga.beta * h * h,  // d r_(n+1-alpha_f) / d a
        da_v = (1.0 - ga.alpha_f) * ga.gamma * h;              // d v_(n+1-alpha_f) / d a
    for (const detail::ImplicitWork::Chunk& c : w.chunks) {
      const auto an = a_n.segment(c.dof, c.size);
      const auto r0 = x_n.segment(c.position, c.size), v0 = x_n.segment(c.velocity, c.size);
      w.x_new.segment(c.position, c.size) =
          r0 + (1.0 - ga.alpha_f) * (h * v0 + (h * h * (0.5 - ga.beta)) * an);
      w.x_new.segment(c.velocity, c.size) = v0 + ((1.0 - ga.alpha_f) * h * (1.0 - ga.gamma)) * an;
    }
    // Rotations (bodies and rods): the same formulas for the angular velocity, and the attitude
    // turned by the rotation vector that takes the place of r - r_n (theory (G8)).
    for (std::size_t k = 0; k < w.rotations.size(); ++k) {
      const detail::ImplicitWork::Rotation& r = w.rotations[k];
      const auto an = a_n.segment<3>(r.dof);
      const auto w0 = x_n.segment<3>(r.velocity);
      w.x_new.segment<3>(r.velocity) = w0 + ((1.0 - ga.alpha_f) * h * (1.0 - ga.gamma)) * an;
      w.rotation_base.segment<3>(3 * static_cast<Eigen::Index>(k)) =
          (1.0 - ga.alpha_f) * (h * w0 + (h * h * (0.5 - ga.beta)) * an);
    }
    const auto kind_of = [](const detail::ImplicitWork::Rotation& r) {
      return r.quaternion ? detail::RigidDofBlock::Kind::Quaternion
                          : detail::RigidDofBlock::Kind::Axis;
    };
    const auto alpha_state = [&](const Eigen::VectorXd& a) {
      for (const detail::ImplicitWork::Chunk& c : w.chunks) {
        const auto a1 = a.segment(c.dof, c.size);
        w.x_alpha.segment(c.position, c.size) = w.x_new.segment(c.position, c.size) + da_r * a1;
        w.x_alpha.segment(c.velocity, c.size) = w.x_new.segment(c.velocity, c.size) + da_v * a1;
      }
      for (std::size_t k = 0; k < w.rotations.size(); ++k) {
        const detail::ImplicitWork::Rotation& r = w.rotations[k];
        const auto a1 = a.segment<3>(r.dof);
        w.x_alpha.segment<3>(r.velocity) = w.x_new.segment<3>(r.velocity) + da_v * a1;
        const Vec3 theta = w.rotation_base.segment<3>(3 * static_cast<Eigen::Index>(k)) + da_r * a1;
        detail::turn_attitude(kind_of(r), x_n.data() + r.attitude, theta,
                              w.x_alpha.data() + r.attitude);
      }
    };
    const auto end_state = [&](const Eigen::VectorXd& a) {
      for (const detail::ImplicitWork::Chunk& c : w.chunks) {
        const auto an = a_n.segment(c.dof, c.size), a1 = a.segment(c.dof, c.size);
        const auto r0 = x_n.segment(c.position, c.size), v0 = x_n.segment(c.velocity, c.size);
        w.x_new.segment(c.position, c.size) =
            r0 + h * v0 + (h * h * (0.5 - ga.beta)) * an + (h * h * ga.beta) * a1;
        w.x_new.segment(c.velocity, c.size) =
            v0 + (h * (1.0 - ga.gamma)) * an + (h * ga.gamma) * a1;
      }
      for (const detail::ImplicitWork::Rotation& r : w.rotations) {
        const auto an = a_n.segment<3>(r.dof), a1 = a.segment<3>(r.dof);
        const auto w0 = x_n.segment<3>(r.velocity);
        w.x_new.segment<3>(r.velocity) = w0 + (h * (1.0 - ga.gamma)) * an + (h * ga.gamma) * a1;
        const Vec3 theta = h * w0 + (h * h * (0.5 - ga.beta)) * an + (h * h * ga.beta) * a1;
        detail::turn_attitude(kind_of(r), x_n.data() + r.attitude, theta,
                              w.x_new.data() + r.attitude);
      }
    };
    // Residual R = (1 - alpha_m) a_(n+1) + alpha_m a_n - M^-1 F(x_(n+1-alpha_f)) for a trial
    // a_(n+1); returns its max norm relative to max(|M^-1 F|, g), and its 2-norm.
    const auto residual = [&](const Eigen::VectorXd& a, double& norm2) {
      alpha_state(a);
      derivative(t_alpha, w.x_alpha, w.coupled_alpha, w.dxdt, s, drag_scale);
      ++s.integrator.residual_evaluations;
      double scale = g;
      for (const detail::ImplicitWork::Chunk& c : w.chunks) {
        const auto acc = w.dxdt.segment(c.velocity, c.size);
        w.residual.segment(c.dof, c.size) = (1.0 - ga.alpha_m) * a.segment(c.dof, c.size) - acc;
        scale = std::max(scale, acc.cwiseAbs().maxCoeff());
      }
      for (const detail::ImplicitWork::Rotation& r : w.rotations) {
        const auto acc = w.dxdt.segment<3>(r.velocity);
        w.residual.segment<3>(r.dof) = (1.0 - ga.alpha_m) * a.segment<3>(r.dof) - acc;
        scale = std::max(scale, acc.cwiseAbs().maxCoeff());
      }
      if (ga.alpha_m != 0.0) w.residual += ga.alpha_m * a_n;
      norm2 = w.residual.norm();
      return std::isfinite(norm2) ? w.residual.cwiseAbs().maxCoeff() / scale
                                  : std::numeric_limits<double>::infinity();
    };
    const double c_m = 1.0 - ga.alpha_m, c_k = (1.0 - ga.alpha_f) * ga.beta * h * h,
                 c_c = (1.0 - ga.alpha_f) * ga.gamma * h;
    // The iteration matrix of (G4) from the Jacobian assembled at the current iterate, or (when
    // only the step changed) from the last assembly.
    const auto factor = [&](bool assemble) {
      if (assemble) {
        assemble_jacobian(s, drag_scale, w);
        if (rigid_) {
          assemble_rigid_jacobian(t_alpha, w.x_alpha, w.coupled_alpha, w.dxdt, drag_scale, s, w);
        }
        w.jacobian->assembled = true;  // the history's (w.jacobian is &m.jacobian)
        ++s.integrator.jacobians;
        w.jacobian_id = m.jacobian_id = detail::new_jacobian_id();
      }
      w.factor_ok = detail::factor_iteration_matrix(w, c_m, c_k, c_c);
      w.factored_step = h;
      m.factor_ok = w.factor_ok;
      m.factored_step = h;
      ++s.integrator.factorizations;
      return w.factor_ok;
    };
    // A Newton correction: J da = -M R (the force form of the residual).
    const auto correct = [&]() {
      for (std::size_t b = 0; b < nb; ++b) {
        const auto k = static_cast<Eigen::Index>(3 * b);
        w.forces_rhs.segment<3>(k) = -(w.jacobian->mass[b] * w.residual.segment<3>(k));
      }
      detail::solve_iteration_matrix(w, w.forces_rhs, w.correction);
      ++s.integrator.newton_iterations;
    };
    // Predictor: the acceleration extrapolated from the last steps, per coordinate quadratically
    // or linearly, whichever of the two would have predicted a_n better (after three steps of h:
    // the smooth motion of a line lifting off the seabed needs the quadratic term, a node that
    // has just met the seabed is better off without it); linearly after a change of step;
    // constant at the first step.
    if (m.previous_step == h && m.equal_steps >= 3) {
      const double *a0 = a_n.data(), *a1 = m.acceleration_previous.data(),
                   *a2 = m.acceleration_back2.data(), *a3 = m.acceleration_back3.data();
      double* p = w.a_new.data();
      for (Eigen::Index i = 0; i < a_n.size(); ++i) {
        // Differences d1 = a_n - a_(n-1), ...; the linear prediction of a_n missed by the second
        // difference c, the quadratic one by c minus the previous second difference.
        const double d1 = a0[i] - a1[i], d2 = a1[i] - a2[i], d3 = a2[i] - a3[i];
        const double c = d1 - d2;
        p[i] = a0[i] + d1 + (std::abs(c - (d2 - d3)) < std::abs(c) ? c : 0.0);
      }
    } else {
      w.a_new = a_n;
      if (m.previous_step > 0.0) w.a_new += (h / m.previous_step) * (a_n - m.acceleration_previous);
    }
    double norm2 = 0.0;
    double rel = residual(w.a_new, norm2);
    // A predictor that did not converge and has a node on the seabed that was off it when the
    // Jacobian was assembled, or the other way round, gets a Jacobian of its own at once: the old
    // one lacks (or has) that node's contact spring and damper, which dominate its row of (G4),
    // so its first correction would be wasted.
    const bool contact_changed =
        rel > tolerance && w.jacobian->assembled && detail::seabed_contact_changed(*this, s, w);
    // The iteration matrix is kept across steps (modified Newton) while it contracts the residual
    // fast enough; the Jacobian is assembled again at the current iterate when an iteration
    // contracts by less than kSlowContraction, or when a step fails with an old one. A new step
    // alone only refactors the matrix with the Jacobian it has.
    constexpr double kSlowContraction = 0.3;
    // A step converged to below this fraction of the tolerance needs no closing correction.
    constexpr double kClosingThreshold = 0.1;
    constexpr int kMaxAssemblies = 3, kLineSearchTrials = 6;
    // Sufficient decrease of the line search: the residual must fall by this share of the step
    // taken (Armijo's customary 1e-4), so that a step that barely moves it is halved.
    constexpr double kArmijo = 1e-4;
    bool fresh = false;  // the Jacobian is from the current iterate
    assembled_here = false;
    last_iterations = 0;
    double previous_rel = std::numeric_limits<double>::infinity();
    bool cut = false;  // the last line search took less than the full correction
    // Converged: the closing correction, one more correction from the residual just evaluated,
    // applied without evaluating it again. The test was met before it; it removes most of the error
    // left (by the contraction of an iteration, typically 1e-2), so that a step accepted just
    // inside the tolerance does not hand that error on to the high-frequency modes and to the next
    // step's predictor. Not when the last evaluation is to be the step's outputs (alpha_f = 0).
    const auto converged = [&]() {
      last_residual = rel;
      if (!reuse_outputs && rel > kClosingThreshold * tolerance && w.factor_ok &&
          w.factored_step == h) {
        correct();
        w.a_new += w.correction;
      }
      if (reuse_outputs) {
        w.x_new = w.x_alpha;  // alpha_f = 0: the state the outputs were evaluated at
      } else {
        end_state(w.a_new);
      }
      return true;
    };
    int assemblies = 0;  // Jacobians assembled in this attempt
    for (int it = 0; it < options_.newton_max_iterations; ++it) {
      if (rel <= tolerance) return converged();
      if (!std::isfinite(rel)) break;
      // A matrix from an earlier iterate that contracted slowly, or whose correction the line
      // search had to cut (a contact made or lost since it was assembled), is assembled again.
      // Newton that would need more than kMaxAssemblies Jacobians in one step is not converging
      // (a contact switching between iterates): the step halves instead.
      const bool slow = it > 0 && (rel > kSlowContraction * previous_rel || cut);
      if (!fresh &&
          (!w.jacobian->assembled || slow || fresh_start || (it == 0 && contact_changed))) {
        if (assemblies == kMaxAssemblies || !factor(true)) break;
        ++assemblies;
        fresh = assembled_here = true;
        fresh_start = false;
      } else if (!w.factor_ok || w.factored_step != h) {
        if (!factor(false)) {
          if (assemblies == kMaxAssemblies || !factor(true)) break;
          ++assemblies;
          fresh = assembled_here = true;
        }
      }
      previous_rel = rel;
      correct();
      ++last_iterations;
      // Line search on the residual (tension-only segments and seabed contact make it
      // non-smooth): halve the correction until the residual decreases.
      double lambda = 1.0, trial_norm = 0.0, trial_rel = 0.0;
      bool decreased = false;
      for (int ls = 0; ls < kLineSearchTrials; ++ls) {
        w.a_trial = w.a_new + lambda * w.correction;
        trial_rel = residual(w.a_trial, trial_norm);
        if (trial_norm < (1.0 - kArmijo * lambda) * norm2) {
          decreased = true;
          break;
        }
        lambda *= 0.5;
      }
      // No decrease along the correction of a Jacobian of this step's own: the residual is not
      // smooth here (no root within the step, e.g. a node meeting the seabed damper): the step
      // halves. With an older matrix the smallest trial is taken and the Jacobian reassembled.
      if (!decreased && assemblies > 0) break;
      w.a_new = w.a_trial;
      norm2 = trial_norm;
      rel = trial_rel;
      cut = lambda < 1.0;
      fresh = false;
    }
    if (rel <= tolerance) return converged();
    last_residual = rel;
    return false;
  };

  // A step that fails with a matrix from earlier steps throughout is retried once with a fresh one
  // (one that failed with a Jacobian of its own is not: the step halves).
  const auto newton_step = [&](double tau, double h) {
    if (newton_step_once(tau, h)) return true;
    if (assembled_here) return false;
    fresh_start = true;
    const bool ok = newton_step_once(tau, h);
    fresh_start = false;
    return ok;
  };

  const auto commit = [&](double tau, double h) {
    // Buffers exchanged, not copied (x_new, a_new are rewritten by the next step).
    s.x.swap(w.x_new);
    m.acceleration_back3.swap(m.acceleration_back2);  // a_(n-3) <- a_(n-2) <- a_(n-1) <- a_n
    m.acceleration_back2.swap(m.acceleration_previous);
    m.acceleration_previous.swap(m.acceleration);
    m.acceleration.swap(w.a_new);
    m.equal_steps = m.previous_step == h ? m.equal_steps + 1 : 1;
    m.previous_step = h;
    s.time += h;
    record_step(s.integrator, h, 1);
    check_finite(s);
    if (friction) {
      interpolate(tau + h, w.coupled_end);
      update_friction_anchors(s, w.coupled_end);
    }
  };
  const auto halving_note = [&](double h) {
    ++s.integrator.step_halvings;
    // Written into the storage reserved by ensure_work: no allocation for a message that fits.
    s.integrator.message.clear();
    fmt::format_to(std::back_inserter(s.integrator.message),
                   "t = {:.6g} s: Newton did not converge in {} iterations with the step {:.4g} s "
                   "(relative residual {:.3g}); the step was halved",
                   s.time, last_iterations, h, last_residual);
  };
  const auto give_up = [&](double h) {
    std::string term;
    const double stable = stable_step_estimate(&term);
    throw SolverError(fmt::format(
        "GenAlpha: Newton did not converge at t = {:.6g} s even with the step halved to {:.4g} s "
        "(relative residual {:.3g}; the explicit stable step would be {:.3g} s, limited by {})",
        s.time, h, last_residual, stable, term));
  };

  const double t0 = s.time;
  if (!options_.auto_time_step) {
    // Fixed steps: dtM reduced to divide the coupling step; a step whose Newton fails is done as
    // two halves, recursively.
    const double h = step_within(span, dt_coupling);
    const int steps = static_cast<int>(std::lround(span / h));
    const auto advance = [&](auto& self, double tau, double hh, int depth) -> void {
      if (newton_step(tau, hh)) {
        commit(tau, hh);
        return;
      }
      if (depth >= options_.max_step_halvings) give_up(hh);
      halving_note(hh);
      self(self, tau, 0.5 * hh, depth + 1);
      self(self, tau + 0.5 * hh, 0.5 * hh, depth + 1);
    };
    for (int j = 0; j < steps; ++j) {
      s.time = t0 + j * h;
      advance(advance, j * h, h, 0);
    }
  } else {
    // Automatic steps: the local error estimate of the Newmark family, h^2 |beta - 1/6| |a_(n+1)
    // - a_n| (max over the nodes), against step_tolerance; never beyond the coupling step, and
    // the last step of a coupling step lands on its end.
    // Sums of steps equal to the span to within this share are the span (the steps' round-off).
    constexpr double kSpanRoundOff = 1e-12;
    const double err_coef = std::abs(ga.beta - 1.0 / 6.0);
    double h = m.next_step > 0.0 ? m.next_step : options_.time_step;
    h = std::min(h, span);
    const double h_min = span * std::ldexp(1.0, -options_.max_step_halvings - 10);
    double tau = 0.0;
    while (tau < span * (1.0 - kSpanRoundOff)) {
      const double remaining = span - tau;
      double hh = std::min(h, remaining);
      if (remaining - hh < 0.05 * hh) hh = remaining;  // no sliver step before the boundary
      if (!newton_step(tau, hh)) {
        if (hh <= h_min) give_up(hh);
        halving_note(hh);
        h = 0.5 * hh;
        continue;
      }
      const double err = hh * hh * err_coef * (w.a_new - m.acceleration).cwiseAbs().maxCoeff();
      const double ratio = err / options_.step_tolerance;
      // Step factor for an error of order h^3, with a safety factor, bounded in [0.2, 2].
      const double factor = ratio > 0.0 ? std::clamp(0.9 * std::cbrt(1.0 / ratio), 0.2, 2.0) : 2.0;
      if (ratio > 1.0 && hh > h_min) {
        ++s.integrator.rejected_steps;
        h = hh * factor;
        continue;
      }
      commit(tau, hh);
      tau += hh;
      // A step cut short by the boundary does not shrink the next one.
      double h_next = hh * factor;
      if (hh < h * (1.0 - kSpanRoundOff) && factor >= 1.0) h_next = std::max(h_next, h);
      h = std::min(h_next, span);
      m.next_step = h;
    }
  }
  // The last Newton evaluation held the orientations of the step's start: it is the step's output
  // only if they are those of its end as well.
  bool turned = !next.orientations.empty() && next.orientations.size() != start.orientations.size();
  for (std::size_t k = 0; !turned && k < next.orientations.size(); ++k)
    turned = next.orientations[k] != start.orientations[k];
  s.time = t0 + span;
  for (std::size_t k = 0; k < next.positions.size(); ++k) {
    s.coupled.positions[k] = next.positions[k];
    s.coupled.velocities[k] = next.velocities[k];
  }
  if (next.orientations.size() == s.coupled.orientations.size()) {
    for (std::size_t k = 0; k < next.orientations.size(); ++k)
      s.coupled.orientations[k] = next.orientations[k];
  } else if (!next.orientations.empty()) {
    s.coupled.orientations = next.orientations;
  }
  if (!next.rigid.empty()) std::copy(next.rigid.begin(), next.rigid.end(), s.coupled.rigid.begin());
  m.accel_x = s.x;
  m.accel_time = s.time;
  m.accel_valid = true;
  space.outputs_current = reuse_outputs && !turned;
}

}  // namespace moorsim
