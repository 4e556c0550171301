// The multisegmented quasi-static network (docs/theory.md, "Network"): the free points' positions
// are the unknowns; each line is solved in its own vertical plane from its end positions; the
// residual is the net force on every free point and its Jacobian is assembled from the lines'
// analytic 2x2 (2x3) stiffnesses turned into 3x3 world blocks.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/deep_handle_impl.hpp"
#include "moorsim/error.hpp"
#include "moorsim/statics.hpp"
#include "statics/network_detail.hpp"

namespace moorsim {
namespace {

/// The round-off floor of the network's forces as a share of the largest fairlead tension (each
/// line force carries errors of a few ulps, 1e-16 of itself, summed over the lines at a point): a
/// residual below it is converged whatever StaticsOptions::force_tolerance asks.
constexpr double kNetworkRoundOffShare = 1e-11;
/// Line-search halvings of a Newton step: after 2^-30 (1e-9) of it the trial is the start to
/// within the catenary's own tolerance, so further halvings cannot decrease the residual.
constexpr int kNetworkLineSearchHalvings = 30;
/// Largest move of a free point per iteration as a share of the shortest line: a step longer than
/// that leaves the catenaries' convergence region (their warm starts are of the last positions).
constexpr double kNetworkMaxMoveShare = 0.25;

}  // namespace

Eigen::Matrix3d Pose::rotation_matrix() const {
  if (rotation.isZero(0.0)) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d rx =
      Eigen::AngleAxisd(rotation.x(), Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d ry =
      Eigen::AngleAxisd(rotation.y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rz =
      Eigen::AngleAxisd(rotation.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return rz * ry * rx;
}

Eigen::Vector3d Pose::to_world(const Eigen::Vector3d& vessel_point) const {
  return translation + rotation_matrix() * vessel_point;
}

void StaticsOptions::validate() const {
  if (!(force_tolerance > 0.0) || !std::isfinite(force_tolerance)) {
    throw InputError(fmt::format(
        "StaticsOptions::force_tolerance must be positive and finite, got {}", force_tolerance));
  }
  if (max_iterations < 1 || max_iterations > 100000) {
    throw InputError(fmt::format("StaticsOptions::max_iterations must be in [1, 100000], got {}",
                                 max_iterations));
  }
  line.validate();
}

namespace detail {

CatenaryProblem line_problem(const System& system, int index, const Eigen::Vector3d& ra,
                             const Eigen::Vector3d& rb, Eigen::Vector3d& horizontal_direction) {
  const Line& line = system.lines[static_cast<std::size_t>(index)];
  const LineType& type = system.line_types[static_cast<std::size_t>(line.type)];
  const Environment& env = system.environment;
  const Eigen::Vector3d d = rb - ra;
  const double xf = std::sqrt(d.x() * d.x() + d.y() * d.y());
  CatenaryProblem p;
  p.horizontal_span = xf;
  p.vertical_span = d.z();
  p.unstretched_length = line.unstretched_length;
  p.axial_stiffness = type.axial_stiffness;
  p.weight_per_length = type.submerged_weight_per_length(env);
  p.seabed_friction = type.seabed_friction;
  p.linear_spring = line.linear_spring;
  // Contact only where a line end really is on the seabed: the clearance of end A (its height above
  // the seabed).
  p.seabed_clearance = line.omit_contact
                           ? std::numeric_limits<double>::infinity()
                           : std::max(ra.z() - env.seabed_height(ra.x(), ra.y()), 0.0);
  if (xf > 1e-12 * line.unstretched_length) {
    horizontal_direction = {d.x() / xf, d.y() / xf, 0.0};
  }  // else: keep the previous direction (a vertical line has none of its own)
  // A sloped seabed: its rise along the line's heading (evaluate_line's blocks treat this angle as
  // constant).
  p.seabed_slope =
      std::atan(env.seabed_slope_at(ra.x(), ra.y()).dot(horizontal_direction.head<2>()));
  return p;
}

void evaluate_line(const System& system, int index, const Eigen::Vector3d& ra,
                   const Eigen::Vector3d& rb, const CatenaryOptions& options, LineStatics& out,
                   Eigen::Matrix3d* blocks) {
  const Line& line = system.lines[static_cast<std::size_t>(index)];
  const CatenaryProblem p = line_problem(system, index, ra, rb, out.horizontal_direction);
  const double xf = p.horizontal_span;
  const bool warm = out.catenary.status == SolverStatus::Converged;
  const Eigen::Vector3d guess = out.catenary.unknowns;
  out.catenary = solve_catenary(p, options, warm ? &guess : nullptr);
  out.swapped = p.lower_end_is_b();
  out.anchor_position = ra;
  out.fairlead_position = rb;
  const Eigen::Vector3d& eh = out.horizontal_direction;
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  const CatenarySolution& c = out.catenary;
  out.force_on_anchor = c.force_on_a.x() * eh + c.force_on_a.y() * ez;
  out.force_on_fairlead = c.force_on_b.x() * eh + c.force_on_b.y() * ez;
  if (blocks == nullptr) return;

  // Transverse part: the horizontal direction turns with the horizontal span; d e_h / d r_B = T /
  // XF, T the horizontal projector normal to e_h. For a vertical line the limit H / XF -> dH / dXF
  // is used.
  const Eigen::Matrix3d transverse =
      Eigen::Matrix3d::Identity() - eh * eh.transpose() - ez * ez.transpose();
  const auto end_blocks = [&](const Eigen::Vector2d& force, const Eigen::Matrix<double, 2, 3>& k,
                              Eigen::Matrix3d& wrt_a, Eigen::Matrix3d& wrt_b) {
    const double turn = xf > 1e-9 * line.unstretched_length ? force.x() / xf : k(0, 0);
    // d(fH, fV)/d r_B = k(:,0) e_h^T + k(:,2) e_z^T;  d/d r_A = -k(:,0) e_h^T + k(:,1) e_z^T.
    wrt_b = eh * (k(0, 0) * eh + k(0, 2) * ez).transpose() +
            ez * (k(1, 0) * eh + k(1, 2) * ez).transpose() + turn * transverse;
    wrt_a = eh * (-k(0, 0) * eh + k(0, 1) * ez).transpose() +
            ez * (-k(1, 0) * eh + k(1, 1) * ez).transpose() - turn * transverse;
  };
  end_blocks(c.force_on_a, c.stiffness_a, blocks[0], blocks[1]);
  end_blocks(c.force_on_b, c.stiffness_b, blocks[2], blocks[3]);
}

namespace {

// Places fixed and vessel points for the pose; free points keep their current positions.
void place_points(const System& system, const Pose& pose, StaticsState& state) {
  const Eigen::Matrix3d r = pose.rotation_matrix();
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    const Point& p = system.points[i];
    if (p.kind == PointKind::Fixed) state.point_positions[i] = p.position;
    if (p.kind == PointKind::Vessel) state.point_positions[i] = pose.translation + r * p.position;
  }
}

// Solves every line at the current point positions; fills the free-point residual (and Jacobian
// when asked). Returns false, with a message, if a line cannot be solved.
bool evaluate_network(const System& system, const StaticsOptions& options, StaticsState& state,
                      std::vector<LineStatics>& lines, bool with_jacobian, std::string* message,
                      SolverStatus* failed_status = nullptr) {
  const Environment& env = system.environment;
  StaticsWorkspace& ws = workspace(system, state);
  Eigen::VectorXd& res = ws.residual;
  res.setZero();
  if (with_jacobian) ws.jacobian.setZero();
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    const int k = ws.free_index[i];
    if (k >= 0) res.segment<3>(k) = system.points[i].applied_force(env);
  }
  for (std::size_t l = 0; l < system.lines.size(); ++l) {
    const Line& line = system.lines[l];
    const auto a = static_cast<std::size_t>(line.anchor),
               b = static_cast<std::size_t>(line.fairlead);
    Eigen::Matrix3d* blocks = with_jacobian ? &ws.line_blocks[4 * l] : nullptr;
    evaluate_line(system, static_cast<int>(l), state.point_positions[a], state.point_positions[b],
                  options.line, lines[l], blocks);
    if (!lines[l].catenary.converged()) {
      if (failed_status != nullptr) *failed_status = lines[l].catenary.status;
      if (message != nullptr) {
        *message = fmt::format(
            "line {}: catenary solve failed ({}{}{})", line.id, to_string(lines[l].catenary.status),
            lines[l].catenary.message.empty() ? "" : ": ", lines[l].catenary.message);
      }
      return false;
    }
    const int ka = ws.free_index[a], kb = ws.free_index[b];
    if (ka >= 0) res.segment<3>(ka) += lines[l].force_on_anchor;
    if (kb >= 0) res.segment<3>(kb) += lines[l].force_on_fairlead;
    if (!with_jacobian) continue;
    // Residual = sum of forces; d residual / d position = the line blocks.
    if (ka >= 0) ws.jacobian.block<3, 3>(ka, ka) += blocks[0];
    if (ka >= 0 && kb >= 0) ws.jacobian.block<3, 3>(ka, kb) += blocks[1];
    if (kb >= 0 && ka >= 0) ws.jacobian.block<3, 3>(kb, ka) += blocks[2];
    if (kb >= 0) ws.jacobian.block<3, 3>(kb, kb) += blocks[3];
  }
  // A free point resting on the seabed: its height is held, the seabed takes the vertical force.
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    const int k = ws.free_index[i];
    if (k < 0 || !state.point_grounded[i]) continue;
    res[k + 2] = 0.0;
    if (with_jacobian) {
      ws.jacobian.row(k + 2).setZero();
      ws.jacobian.col(k + 2).setZero();
      ws.jacobian(k + 2, k + 2) = 1.0;
    }
  }
  return true;
}

double max_abs(const Eigen::VectorXd& v) {
  return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff();
}

void finish(const System& system, StaticsState& state) {
  for (auto& f : state.results().point_forces)
    f.setZero();
  state.results().vessel_load.setZero();
  for (std::size_t l = 0; l < system.lines.size(); ++l) {
    state.results().point_forces[static_cast<std::size_t>(system.lines[l].anchor)] +=
        state.results().lines[l].force_on_anchor;
    state.results().point_forces[static_cast<std::size_t>(system.lines[l].fairlead)] +=
        state.results().lines[l].force_on_fairlead;
  }
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    if (system.points[i].kind != PointKind::Vessel) continue;
    const Eigen::Vector3d arm = state.point_positions[i] - state.pose.translation;
    state.results().vessel_load.head<3>() += state.results().point_forces[i];
    state.results().vessel_load.tail<3>() += arm.cross(state.results().point_forces[i]);
  }
}

}  // namespace
}  // namespace detail

namespace detail {

StaticsWorkspace& workspace(const System& system, StaticsState& state) {
  const std::size_t np = system.points.size();
  if (StaticsWorkspace* w = state.workspace.get();
      w != nullptr && w->free_index.size() == np && w->trial_lines.size() == system.lines.size())
    return *w;
  StaticsWorkspace& w = state.workspace.ensure();
  w.grounded_before.assign(np, false);
  w.free_index.assign(np, -1);
  int n = 0;
  for (std::size_t i = 0; i < np; ++i) {
    if (system.points[i].kind == PointKind::Free) {
      w.free_index[i] = n;
      n += 3;
    }
  }
  w.trial_lines.assign(system.lines.size(), LineStatics{});
  w.line_blocks.assign(4 * system.lines.size(), Eigen::Matrix3d::Zero());
  w.jacobian.setZero(n, n);
  w.residual.setZero(n);
  w.step.setZero(n);
  w.unknowns.setZero(n);
  w.trial.setZero(n);
  w.lu = Eigen::PartialPivLU<Eigen::MatrixXd>(n);
  return w;
}

template class DeepHandle<StaticsWorkspace>;
template class DeepHandle<StaticsResults>;

}  // namespace detail

const StaticsResults& StaticsState::no_results() {
  static const StaticsResults none;
  return none;
}

StaticsState make_statics_state(const System& system) {
  system.validate();
  StaticsState s;
  const std::size_t np = system.points.size();
  s.point_positions.resize(np);
  s.results().point_forces.assign(np, Eigen::Vector3d::Zero());
  s.point_grounded.assign(np, false);
  for (std::size_t i = 0; i < np; ++i)
    s.point_positions[i] = system.points[i].position;
  s.results().lines.assign(system.lines.size(), LineStatics{});
  (void)detail::workspace(system, s);
  detail::place_points(system, s.pose, s);
  return s;
}

StaticsSummary solve_statics(const System& system, const Pose& pose, StaticsState& state,
                             const StaticsOptions& options) {
  options.validate();
  if (system.has_rigid_objects()) {
    // The network treats a point on a body or rod end as fixed where the deck puts it: the lines'
    // shapes would be those of a body held at its deck pose, not of one in equilibrium.
    const SourceLocation& at =
        !system.bodies.empty() ? system.bodies.front().source : system.rods.front().source;
    throw InputError(
        at, fmt::format("the quasi-static (catenary) model does not solve bodies and rods (this "
                        "system has {} bodies and {} rods): for a platform's equilibrium on its "
                        "lines give the fairleads as vessel points and the platform as a rigid "
                        "body (platform equilibrium, moorsim/platform.hpp); to move the bodies and "
                        "rods use the lumped-mass model (its dynamics from the deck's poses)",
                        system.bodies.size(), system.rods.size()));
  }
  StaticsSummary& sum = state.results().summary;
  sum = StaticsSummary{};
  if (state.point_positions.size() != system.points.size() ||
      state.results().lines.size() != system.lines.size()) {
    throw InputError("statics state was made for another system (use make_statics_state)");
  }
  if (!pose.translation.allFinite() || !pose.rotation.allFinite()) {
    throw InputError("vessel pose must be finite");
  }
  state.pose = pose;
  detail::place_points(system, pose, state);
  const Environment& env = system.environment;
  const auto seabed_z_at = [&](const Eigen::Vector3d& r) {
    return env.seabed_height(r.x(), r.y());
  };
  detail::StaticsWorkspace& ws = detail::workspace(system, state);
  const auto n = ws.residual.size();

  // Free points below the seabed start on it.
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    if (ws.free_index[i] < 0) continue;
    if (state.point_positions[i].z() <= seabed_z_at(state.point_positions[i])) {
      state.point_positions[i].z() = seabed_z_at(state.point_positions[i]);
      state.point_grounded[i] = true;
    }
  }

  std::string message;
  SolverStatus line_status = SolverStatus::Converged;
  if (!detail::evaluate_network(system, options, state, state.results().lines, n > 0, &message,
                                &line_status)) {
    // A line that cannot be posed at all (an end below the seabed, ...) is bad input; otherwise the
    // solve failed.
    sum.status = line_status == SolverStatus::InvalidInput ? SolverStatus::InvalidInput
                                                           : SolverStatus::NoDescent;
    sum.message = message;
    detail::finish(system, state);
    return sum;
  }
  double rnorm = detail::max_abs(ws.residual);
  double merit = ws.residual.norm();  // the line search decreases the 2-norm
  // Largest move of a free point per iteration: a quarter of the shortest line.
  double max_move = std::numeric_limits<double>::infinity();
  for (const Line& l : system.lines)
    max_move = std::min(max_move, kNetworkMaxMoveShare * l.unstretched_length);

  // Size of the line forces, for the round-off floor of the residual.
  double force_scale = 0.0;
  for (const LineStatics& l : state.results().lines)
    force_scale = std::max(force_scale, l.force_on_fairlead.norm());

  sum.status = SolverStatus::MaxIterations;
  int it = 0;
  for (; it <= options.max_iterations; ++it) {
    // Release grounded points that the lines lift, then test convergence.
    bool released = false;
    if (n > 0) {
      // Vertical force on grounded points (the residual row holds zero): lift-off when positive.
      for (std::size_t i = 0; i < system.points.size(); ++i) {
        const int k = ws.free_index[i];
        if (k < 0 || !state.point_grounded[i]) continue;
        double fz = system.points[i].applied_force(system.environment).z();
        for (std::size_t l = 0; l < system.lines.size(); ++l) {
          if (static_cast<std::size_t>(system.lines[l].anchor) == i)
            fz += state.results().lines[l].force_on_anchor.z();
          if (static_cast<std::size_t>(system.lines[l].fairlead) == i)
            fz += state.results().lines[l].force_on_fairlead.z();
        }
        if (fz > options.force_tolerance) {
          state.point_grounded[i] = false;
          released = true;
        }
      }
      if (released && !detail::evaluate_network(system, options, state, state.results().lines, true,
                                                &message)) {
        sum.status = SolverStatus::NoDescent;
        sum.message = message;
        break;
      }
      if (released) {
        rnorm = detail::max_abs(ws.residual);
        merit = ws.residual.norm();
      }
    }
    if (rnorm <= options.force_tolerance) {
      sum.status = SolverStatus::Converged;
      break;
    }
    if (it == options.max_iterations) break;
    ws.lu.compute(ws.jacobian);
    ws.step = ws.lu.solve(-ws.residual);
    if (!ws.step.allFinite()) {
      sum.status = SolverStatus::NoDescent;
      sum.message = "singular network Jacobian (a free point without stiffness in some direction?)";
      break;
    }
    // Limit the move of any point, then backtrack on the 2-norm of the residual.
    double alpha = 1.0;
    for (std::size_t i = 0; i < system.points.size(); ++i) {
      const int k = ws.free_index[i];
      if (k < 0) continue;
      const double move = ws.step.segment<3>(k).norm();
      if (move * alpha > max_move) alpha = max_move / move;
    }
    for (std::size_t i = 0; i < system.points.size(); ++i) {
      const int k = ws.free_index[i];
      if (k >= 0) ws.unknowns.segment<3>(k) = state.point_positions[i];
    }
    ws.grounded_before = state.point_grounded;
    bool accepted = false;
    for (int ls = 0; ls < kNetworkLineSearchHalvings; ++ls) {
      state.point_grounded = ws.grounded_before;
      ws.trial = ws.unknowns + alpha * ws.step;
      for (std::size_t i = 0; i < system.points.size(); ++i) {
        const int k = ws.free_index[i];
        if (k < 0) continue;
        state.point_positions[i] = ws.trial.segment<3>(k);
        if (state.point_positions[i].z() <
            seabed_z_at(state.point_positions[i])) {  // rests on the seabed
          state.point_positions[i].z() = seabed_z_at(state.point_positions[i]);
          state.point_grounded[i] = true;
        }
      }
      // Trial lines start from the accepted solutions.
      for (std::size_t l = 0; l < system.lines.size(); ++l)
        ws.trial_lines[l].catenary = state.results().lines[l].catenary;
      for (std::size_t l = 0; l < system.lines.size(); ++l) {
        ws.trial_lines[l].horizontal_direction = state.results().lines[l].horizontal_direction;
      }
      if (detail::evaluate_network(system, options, state, ws.trial_lines, true, nullptr)) {
        const double trial_norm = detail::max_abs(ws.residual);
        const double trial_merit = ws.residual.norm();
        if (trial_merit < merit || trial_norm <= options.force_tolerance) {
          std::swap(state.results().lines, ws.trial_lines);
          rnorm = trial_norm;
          merit = trial_merit;
          accepted = true;
          break;
        }
      }
      alpha *= 0.5;
    }
    if (!accepted) state.point_grounded = ws.grounded_before;
    if (!accepted && rnorm <= kNetworkRoundOffShare * force_scale) {
      // At the round-off floor of the line forces no step decreases the residual any more:
      // converged as far as double precision allows (the residual reported says how far).
      for (std::size_t i = 0; i < system.points.size(); ++i) {
        const int k = ws.free_index[i];
        if (k >= 0) state.point_positions[i] = ws.unknowns.segment<3>(k);
      }
      detail::evaluate_network(system, options, state, state.results().lines, true, nullptr);
      sum.status = SolverStatus::Converged;
      break;
    }
    if (!accepted) {
      // Restore the last accepted iterate.
      for (std::size_t i = 0; i < system.points.size(); ++i) {
        const int k = ws.free_index[i];
        if (k >= 0) state.point_positions[i] = ws.unknowns.segment<3>(k);
      }
      detail::evaluate_network(system, options, state, state.results().lines, true, nullptr);
      sum.status = SolverStatus::NoDescent;
      sum.message =
          fmt::format("line search found no decrease of the force residual {:.6g} N", rnorm);
      break;
    }
  }
  sum.iterations = it;
  sum.residual = rnorm;
  if (sum.status == SolverStatus::MaxIterations) {
    sum.message = fmt::format("no convergence in {} iterations (residual {:.6g} N)",
                              options.max_iterations, rnorm);
  }
  detail::finish(system, state);
  return sum;
}

std::vector<LineStretch> line_stretch(const System& system, const StaticsState& state) {
  // Samples of each line's tension: the trapezoid rule on 200 pieces integrates the stretch T/EA
  // of a catenary to about 1e-6 of itself.
  constexpr int kSamples = 201;
  std::vector<LineStretch> out;
  for (std::size_t l = 0; l < system.lines.size() && l < state.results().lines.size(); ++l) {
    const Line& line = system.lines[l];
    const LineStatics& s = state.results().lines[l];
    const double ea = system.line_types[static_cast<std::size_t>(line.type)].axial_stiffness;
    LineStretch r;
    r.id = line.id;
    r.unstretched_length = line.unstretched_length;
    r.stretched_length = line.unstretched_length;
    r.breaking_load = system.line_types[static_cast<std::size_t>(line.type)].breaking_load;
    if (!s.catenary.converged()) {
      r.stretched_length = r.max_strain = r.max_tension = r.seabed_length =
          std::numeric_limits<double>::quiet_NaN();
      out.push_back(r);
      continue;
    }
    Eigen::Vector3d direction = s.horizontal_direction;
    const CatenaryProblem p = detail::line_problem(system, static_cast<int>(l), s.anchor_position,
                                                   s.fairlead_position, direction);
    const auto profile = catenary_profile(p, s.catenary, kSamples);
    for (std::size_t k = 0; k < profile.size(); ++k) {
      r.max_tension = std::max(r.max_tension, profile[k].tension);
      if (k > 0) {
        const double ds = profile[k].arc_length - profile[k - 1].arc_length;
        r.stretched_length += 0.5 * (profile[k].tension + profile[k - 1].tension) / ea * ds;
      }
    }
    r.max_strain = r.max_tension / ea;
    r.seabed_length = s.catenary.seabed_length;
    out.push_back(r);
  }
  return out;
}

}  // namespace moorsim
