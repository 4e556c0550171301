// The module interface of the lumped-mass model (paper Section 4): init, update_states,
// calc_output, the state derivative and end over explicit p, u, x, z, other and y.
#include "moorsim/module.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <utility>

#include "common/vectors.hpp"
#include "dynamics/body.hpp"
#include "dynamics/failure.hpp"
#include "dynamics/implicit.hpp"
#include "module/module_detail.hpp"
#include "moorsim/error.hpp"

namespace moorsim::module {
namespace {

using moorsim::detail::Vec3;

bool finite(const Vec3& v) {
  return v.allFinite();
}

// Channels refer to lines, nodes and points the model has (the checks of channel_value, without a
// state).
void check_channels(const DynamicModel& model, const std::vector<OutputChannel>& channels) {
  const System& s = model.system();
  for (const OutputChannel& c : channels) {
    if (c.object == ChannelObject::Point) {
      if (s.point_index(c.id) < 0)
        throw InputError(c.source, fmt::format("channel {}: no point {}", c.name, c.id));
      continue;
    }
    if (c.object == ChannelObject::Body || c.object == ChannelObject::Rod ||
        c.object == ChannelObject::RodNode || c.object == ChannelObject::Failure) {
      continue;  // checked by the deck reader; DynamicModel::channel_value names a missing one
    }
    std::size_t l = 0;
    while (l < s.lines.size() && s.lines[l].id != c.id)
      ++l;
    if (l == s.lines.size())
      throw InputError(c.source, fmt::format("channel {}: no line {}", c.name, c.id));
    const int n = model.lines()[l].segments;
    if (c.node > n || c.node < -1) {
      throw InputError(c.source,
                       fmt::format("channel {}: line {} has nodes 0 to {}", c.name, c.id, n));
    }
  }
}

}  // namespace

void ModuleOptions::validate() const {
  if (!(coupling_step > 0.0) || !std::isfinite(coupling_step)) {
    throw InputError(fmt::format("ModuleOptions::coupling_step must be positive and finite, got {}",
                                 coupling_step));
  }
}

Parameters make_parameters(std::shared_ptr<const DynamicModel> model, const ModuleOptions& options,
                           std::vector<OutputChannel> channels) {
  if (!model) throw InputError("module parameters need a model (got a null pointer)");
  options.validate();
  check_channels(*model, channels);
  Parameters p;
  p.model_identity = model_identity(*model);
  p.model = std::move(model);
  p.options = options;
  p.channels = std::move(channels);
  return p;
}

namespace detail {

void check_parameters(const Parameters& p) {
  if (!p.model) throw InputError("module parameters have no model: call init() first");
  p.options.validate();
  if (p.model_identity == 0)
    throw InputError("module parameters have no model identity: make them with make_parameters()");
}

bool has_friction(const DynamicModel& m) {
  const Environment& e = m.system().environment;
  return e.friction_transverse > 0.0 || e.friction_axial > 0.0;
}

void check_states(const Parameters& p, const ContinuousStates& x) {
  const DynamicModel& m = *p.model;
  if (x.x.size() != m.state_size()) {
    throw InputError(fmt::format("continuous states of size {} given, the model has {}", x.x.size(),
                                 m.state_size()));
  }
  // A finite sum (one vectorised pass) means every entry is finite; otherwise the exact check.
  if (!std::isfinite(x.x.sum()) && !x.x.allFinite())
    throw InputError("continuous states are not finite");
  if (const moorsim::detail::GenAlphaMemory* h = x.genalpha.memory()) {
    // Laid out as ensure_memory lays it out: 3 accelerations per unknown block (6 states each).
    const auto blocks = static_cast<std::size_t>(m.state_size() / 6);
    std::size_t nodes = 0;
    for (const auto& line : m.lines())
      nodes += static_cast<std::size_t>(line.segments) + 1;
    bool fits = h->accel_x.size() == m.state_size() && h->jacobian.mass.size() == blocks &&
                h->jacobian.on_seabed.size() == nodes &&
                h->jacobian.stiffness.diag.size() == blocks &&
                h->jacobian.damping.diag.size() == blocks;
    for (const Eigen::VectorXd* a : {&h->acceleration, &h->acceleration_previous,
                                     &h->acceleration_back2, &h->acceleration_back3})
      fits = fits && a->size() == static_cast<Eigen::Index>(3 * blocks);
    if (!fits)
      throw InputError("continuous states: the GenAlpha history was not made for this model");
  }
  moorsim::detail::check_failure_events(m, x.failures);
  if (!x.wave_tracks.empty()) {
    if (x.wave_tracks.size() != m.lines().size()) {
      throw InputError(fmt::format("wave tracks for {} lines given, the system has {}",
                                   x.wave_tracks.size(), m.lines().size()));
    }
    for (std::size_t l = 0; l < x.wave_tracks.size(); ++l) {
      const auto nodes = static_cast<std::size_t>(m.lines()[l].segments) + 1;
      if (x.wave_tracks[l].size() != 0 && x.wave_tracks[l].size() != nodes) {
        throw InputError(fmt::format("line {}: a wave track of {} nodes given, it has {}",
                                     m.system().lines[l].id, x.wave_tracks[l].size(), nodes));
      }
    }
  }
  const auto& anchors = x.friction_anchors;
  if (anchors.empty()) return;
  if (anchors.size() != m.lines().size()) {
    throw InputError(fmt::format("friction anchors for {} lines given, the system has {}",
                                 anchors.size(), m.lines().size()));
  }
  for (std::size_t l = 0; l < anchors.size(); ++l) {
    const auto nodes = static_cast<std::size_t>(m.lines()[l].segments) + 1;
    if (anchors[l].size() != nodes) {
      throw InputError(fmt::format("line {}: friction anchors for {} nodes given, it has {}",
                                   m.system().lines[l].id, anchors[l].size(), nodes));
    }
    for (const Vec3& a : anchors[l]) {
      if (!a.allFinite())
        throw InputError(
            fmt::format("line {}: non-finite friction anchor", m.system().lines[l].id));
    }
  }
}

void forget_evaluation(DynamicState& w) {
  if (moorsim::detail::DynamicWorkspace* space = w.workspace.get()) space->evaluated = false;
}

void copy_values(const Eigen::VectorXd& from, Eigen::VectorXd& to) {
  if (&from == &to) return;
  if (to.size() != from.size()) to.resize(from.size());
  if (from.size() > 0)
    std::memcpy(to.data(), from.data(), sizeof(double) * static_cast<std::size_t>(from.size()));
}

void copy_values(const std::vector<std::vector<Eigen::Vector3d>>& from,
                 std::vector<std::vector<Eigen::Vector3d>>& to) {
  if (&from == &to) return;
  to.resize(from.size());
  for (std::size_t l = 0; l < from.size(); ++l) {
    to[l].resize(from[l].size());
    if (!from[l].empty()) {
      // Eigen::Vector3d is three doubles without padding (static_assert in module_detail.hpp).
      std::memcpy(static_cast<void*>(to[l].data()), static_cast<const void*>(from[l].data()),
                  sizeof(Eigen::Vector3d) * from[l].size());
    }
  }
}

void load_states(const Parameters& p, double t, const ContinuousStates& x, const Inputs& u,
                 DynamicState& w, bool x_in_work) {
  // The next explicit step reuses the derivative of w's last evaluation only when x, t and the
  // coupled kinematics (orientations included) are those of that evaluation: DynamicModel checks.
  w.time = t;
  if (!x_in_work) copy_values(x.x, w.x);
  w.coupled = u.coupled;
  if (w.failures != x.failures) {  // a restored or another run's states: where the ends hang
    w.failures = x.failures;
    p.model->attach_line_ends(w);
    forget_evaluation(w);
  }
  if (!has_friction(*p.model)) return;
  if (!x.friction_anchors.empty()) {
    // The last evaluation's forces hold only with the anchors it saw.
    if (w.friction_anchors != x.friction_anchors) {
      w.friction_anchors = x.friction_anchors;
      forget_evaluation(w);
    }
    return;
  }
  // No anchors given: every node sticks where it is (make_state's start).
  p.model->evaluate(w);
  w.friction_anchors = w.results().node_positions;
  forget_evaluation(w);  // evaluated with other anchors
}

namespace {

// check_inputs with the input's name from what() (called only to report a failed check).
template <class What>
void check_inputs_named(const Parameters& p, const Inputs& u, const What& what) {
  const DynamicModel& m = *p.model;
  const std::size_t nc = m.coupled_points().size();
  if (u.coupled.positions.size() != nc || u.coupled.velocities.size() != nc) {
    throw InputError(
        fmt::format("{}: kinematics for {} positions and {} velocities given, the "
                    "system has {} coupled points",
                    what(), u.coupled.positions.size(), u.coupled.velocities.size(), nc));
  }
  const auto point_id = [&](std::size_t k) {
    return m.system().points[static_cast<std::size_t>(m.coupled_points()[k])].id;
  };
  for (std::size_t k = 0; k < nc; ++k) {
    if (!finite(u.coupled.positions[k]) || !finite(u.coupled.velocities[k])) {
      throw InputError(fmt::format("{}: coupled point {}: non-finite position or velocity", what(),
                                   point_id(k)));
    }
  }
  if (u.coupled.rigid.size() != m.coupled_rigid_count()) {
    throw InputError(
        fmt::format("{}: motions for {} bodies and rods given, the system has {} "
                    "(coupled or pinned)",
                    what(), u.coupled.rigid.size(), m.coupled_rigid_count()));
  }
  if (!u.coupled.rigid.empty()) {
    try {
      m.check_rigid(u.coupled, std::nan(""));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", what(), e.message()));
    }
  }
  const auto& orientations = u.coupled.orientations;
  if (!orientations.empty() && orientations.size() != nc) {
    throw InputError(fmt::format("{}: orientations for {} coupled points given, the system has {}",
                                 what(), orientations.size(), nc));
  }
  for (std::size_t k = 0; k < orientations.size(); ++k) {
    std::string why;
    if (!is_rotation(orientations[k], &why)) {
      throw InputError(fmt::format("{}: coupled point {}: the orientation is not a rotation: {}",
                                   what(), point_id(k), why));
    }
  }
  if (u.node_loads.empty()) return;
  if (u.node_loads.size() != m.lines().size()) {
    throw InputError(fmt::format("{}: node loads for {} lines given, the system has {}", what(),
                                 u.node_loads.size(), m.lines().size()));
  }
  for (std::size_t l = 0; l < m.lines().size(); ++l) {
    const int id = m.system().lines[l].id;
    const auto nodes = static_cast<std::size_t>(m.lines()[l].segments) + 1;
    if (u.node_loads[l].size() != nodes) {
      throw InputError(fmt::format("{}: line {}: loads for {} nodes given, it has {}", what(), id,
                                   u.node_loads[l].size(), nodes));
    }
    for (std::size_t k = 0; k < nodes; ++k) {
      if (!finite(u.node_loads[l][k]))
        throw InputError(fmt::format("{}: line {} node {}: non-finite load", what(), id, k));
    }
  }
}

}  // namespace

void check_inputs(const Parameters& p, const Inputs& u, const std::string& what) {
  check_inputs_named(p, u, [&] { return what; });
}

void check_inputs(const Parameters& p, const Inputs& u, const InputLabel& label) {
  check_inputs_named(p, u, [&] {
    return label.index < 0
               ? fmt::format("{}input at t = {}", label.prefix, label.time)
               : fmt::format("{}input {} (t = {})", label.prefix, label.index, label.time);
  });
}

DynamicState& prepare_work(const Parameters& p, const Inputs& u, OtherStates& other) {
  if (other.model_identity != p.model_identity || other.work.x.size() != p.model->state_size() ||
      other.work.results().node_positions.size() != p.model->lines().size()) {
    other.work = p.model->make_state(u.coupled);
    other.model_identity = p.model_identity;
  }
  other.work.external_node_forces = u.node_loads;
  return other.work;
}

void fill_outputs(const Parameters& p, const DynamicState& w, Outputs& y, bool nodes) {
  const DynamicModel& m = *p.model;
  const auto& coupled = m.coupled_points();
  y.coupled_forces.resize(coupled.size());
  y.coupled_moments.resize(coupled.size());
  for (std::size_t k = 0; k < coupled.size(); ++k) {
    y.coupled_forces[k] = w.results().point_forces[static_cast<std::size_t>(coupled[k])];
    y.coupled_moments[k].setZero();
  }
  // A clamped end passes its bending moment to the point: at end A the line's internal moment m_0
  // acts on the point, at end B the opposite of m_N.
  const auto& lines = m.lines();
  y.root_moments.resize(lines.size());
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& mom = w.results().node_moments[l];
    y.root_moments[l] = mom.front();
    for (std::size_t k = 0; k < coupled.size(); ++k) {
      const int pt = coupled[k];
      if (lines[l].end_a.condition == EndCondition::Clamped && lines[l].anchor == pt)
        y.coupled_moments[k] += mom.front();
      if (lines[l].end_b.condition == EndCondition::Clamped && lines[l].fairlead == pt)
        y.coupled_moments[k] -= mom.back();
    }
  }
  const std::size_t nb = m.coupled_bodies().size(), nr = m.coupled_rods().size();
  y.rigid_forces.resize(nb + nr);
  y.rigid_moments.resize(nb + nr);
  for (std::size_t k = 0; k < nb; ++k) {
    const BodyResult& b = w.results().bodies[static_cast<std::size_t>(m.coupled_bodies()[k])];
    y.rigid_forces[k] = b.reaction_force;
    y.rigid_moments[k] = b.reaction_moment;
  }
  for (std::size_t k = 0; k < nr; ++k) {
    const RodResult& r = w.results().rods[static_cast<std::size_t>(m.coupled_rods()[k])];
    y.rigid_forces[nb + k] = r.reaction_force;
    y.rigid_moments[nb + k] = r.reaction_moment;
  }
  if (nodes) {
    copy_values(w.results().node_positions, y.node_positions);
    copy_values(w.results().node_velocities, y.node_velocities);
  }
  y.channels.resize(p.channels.size());
  for (std::size_t c = 0; c < p.channels.size(); ++c)
    y.channels[c] = m.channel_value(w, p.channels[c]);
}

void constraint_states(const Parameters& p, const DynamicState& w, ConstraintStates& z) {
  const auto& lines = p.model->lines();
  z.splines.resize(lines.size());
  const moorsim::detail::DynamicWorkspace* space = w.workspace.get();  // made by the evaluation
  for (std::size_t l = 0; l < lines.size(); ++l) {
    auto& elements = z.splines[l];
    elements.clear();  // capacity kept: no allocation once sized
    if (space == nullptr || space->spline_second[l].empty()) continue;
    const auto& r = w.results().node_positions[l];
    const auto& m2 = space->spline_second[l];
    for (std::size_t i = 0; i + 1 < r.size(); ++i) {
      SplineElement e;
      const double h = space->spline_chord[l][i];
      e.a = r[i];
      e.b = space->spline_slope[l][i];
      e.c = 0.5 * m2[i];
      e.d = (m2[i + 1] - m2[i]) / (6.0 * h);
      elements.push_back(e);
    }
  }
}

ConstraintStates constraint_states(const Parameters& p, const DynamicState& w) {
  ConstraintStates z;
  constraint_states(p, w, z);
  return z;
}

}  // namespace detail

bool is_rotation(const Eigen::Matrix3d& r, std::string* why) {
  const auto reject = [&](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (!r.allFinite()) return reject("it is not finite");
  const double deviation = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(deviation <= kOrientationTolerance)) {
    return reject(fmt::format("R^T R differs from the identity by {:.3g} (tolerance {:.0e})",
                              deviation, kOrientationTolerance));
  }
  const double det = r.determinant();
  if (!(det > 0.0))
    return reject(fmt::format("its determinant is {:.6g}, not +1 (a reflection)", det));
  return true;
}

void init(const InitInput& in, Parameters& p, Inputs& u, ContinuousStates& x, ConstraintStates& z,
          OtherStates& other, Outputs& y, InitOutput& out) {
  if (!in.model) throw InputError("init: InitInput::model is a null pointer");
  if (!std::isfinite(in.time)) throw InputError(fmt::format("init: non-finite time {}", in.time));
  Parameters params = make_parameters(in.model, in.options, in.channels);
  const DynamicModel& m = *params.model;
  Inputs u0;
  u0.coupled = in.coupled.positions.empty() && in.coupled.velocities.empty()
                   ? m.vessel_kinematics(Pose{})
                   : in.coupled;
  // Without coupled points the bodies' and rods' motions given still apply.
  if (!in.coupled.rigid.empty()) u0.coupled.rigid = in.coupled.rigid;
  if (u0.coupled.rigid.empty()) u0.coupled.rigid = m.deck_rigid_motion();
  detail::check_inputs(params, u0, "init: initial input");

  // Catenary start with the coupled points held at rest, then the relaxation the options ask for.
  CoupledKinematics rest = u0.coupled;
  for (Vec3& v : rest.velocities)
    v.setZero();
  for (RigidMotion& r : rest.rigid) {
    r.velocity.setZero();
    r.angular_velocity.setZero();
    r.acceleration.setZero();
  }
  OtherStates o;
  InitOutput result;
  o.work = m.make_state(rest, &result.initial);
  o.model_identity = params.model_identity;
  const DynamicsOptions& opt = m.options();
  if (params.options.relax && opt.initial_condition != InitialCondition::Catenary) {
    const int straight = result.initial.lines_straight;
    result.initial = m.initialize(o.work, params.options.coupling_step);
    result.initial.lines_straight = straight;
  }
  ContinuousStates x0;
  x0.x = o.work.x;
  if (detail::has_friction(m)) x0.friction_anchors = o.work.friction_anchors;
  x0.genalpha = o.work.genalpha;
  x0.failures = o.work.failures;
  x0.wave_tracks = o.work.wave_tracks;
  Outputs y0;
  calc_output(in.time, u0, params, x0, z, o, y0);
  for (const OutputChannel& c : params.channels) {
    result.channel_names.push_back(c.name);
    result.channel_units.push_back(c.unit);
  }
  p = std::move(params);
  u = std::move(u0);
  x = std::move(x0);
  z = detail::constraint_states(p, o.work);
  other = std::move(o);
  y = std::move(y0);
  out = std::move(result);
}

namespace {

// Copies `from` into `into` element by element, so that storage of the right size is reused (no
// allocation once sized).
template <class T>
void assign(std::vector<T>& into, const std::vector<T>& from) {
  into.resize(from.size());
  std::copy(from.begin(), from.end(), into.begin());
}

void assign(Inputs& into, const Inputs& from) {
  assign(into.coupled.positions, from.coupled.positions);
  assign(into.coupled.velocities, from.coupled.velocities);
  assign(into.coupled.orientations, from.coupled.orientations);
  assign(into.coupled.rigid, from.coupled.rigid);
  into.node_loads.resize(from.node_loads.size());
  for (std::size_t l = 0; l < from.node_loads.size(); ++l)
    assign(into.node_loads[l], from.node_loads[l]);
}

}  // namespace

Inputs interpolate_inputs(std::span<const Inputs> inputs, std::span<const double> times, double t) {
  Inputs r;
  interpolate_inputs(inputs, times, t, r);
  return r;
}

void interpolate_inputs(std::span<const Inputs> inputs, std::span<const double> times, double t,
                        Inputs& out) {
  if (inputs.empty()) throw InputError("no inputs given");
  if (inputs.size() != times.size()) {
    throw InputError(
        fmt::format("{} inputs given with {} input times", inputs.size(), times.size()));
  }
  if (!std::isfinite(t)) throw InputError(fmt::format("non-finite time {}", t));
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]))
      throw InputError(fmt::format("input time {} is not finite ({})", k, times[k]));
    for (std::size_t j = 0; j < k; ++j) {
      if (times[j] == times[k])
        throw InputError(fmt::format("input times {} and {} are equal ({})", j, k, times[k]));
    }
  }
  const Inputs& first = inputs[0];
  for (std::size_t k = 1; k < inputs.size(); ++k) {
    const Inputs& in = inputs[k];
    bool same = in.coupled.positions.size() == first.coupled.positions.size() &&
                in.coupled.velocities.size() == first.coupled.velocities.size() &&
                in.coupled.orientations.size() == first.coupled.orientations.size() &&
                in.coupled.rigid.size() == first.coupled.rigid.size() &&
                in.node_loads.size() == first.node_loads.size();
    for (std::size_t l = 0; same && l < in.node_loads.size(); ++l)
      same = in.node_loads[l].size() == first.node_loads[l].size();
    if (!same) {
      throw InputError(
          fmt::format("input {} (t = {}) differs in shape from input 0 (coupled points, "
                      "orientations, bodies and rods or node loads)",
                      k, times[k]));
    }
  }
  if (first.coupled.positions.size() != first.coupled.velocities.size()) {
    throw InputError(fmt::format("input 0: {} positions but {} velocities",
                                 first.coupled.positions.size(), first.coupled.velocities.size()));
  }
  // A time equal to t to a rounding (t_n + dt against the caller's (n + 1) dt) takes that input
  // as it is: the inputs at a step's end are then bitwise those at the next step's start, and the
  // step takes its first stage from the last evaluation.
  constexpr double kTimeRounding = 1e-12;  // relative to max(1 s, |t|): far below any step
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (std::abs(times[k] - t) <= kTimeRounding * std::max(1.0, std::abs(t))) {
      assign(out, inputs[k]);
      return;
    }
  }
  if (inputs.size() == 1) {
    assign(out, inputs[0]);
    return;
  }
  // The two given times around t, or the two nearest the end t lies beyond: in time order, the
  // (lo)-th and (lo+1)-th, lo = (the times below t) - 1 within [0, n - 2] (the times are distinct).
  const std::size_t n = times.size();
  std::size_t below = 0;
  for (const double time : times)
    below += time < t ? 1 : 0;
  const std::size_t lo = std::min(below > 0 ? below - 1 : 0, n - 2);
  const auto nth = [&](std::size_t rank) {  // the index of the rank-th smallest time
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t smaller = 0;
      for (const double time : times)
        smaller += time < times[k] ? 1 : 0;
      if (smaller == rank) return k;
    }
    return std::size_t{0};  // not reached: the times are distinct
  };
  const std::size_t ia = nth(lo), ib = nth(lo + 1);
  const Inputs& a = inputs[ia];
  const Inputs& b = inputs[ib];
  const double f = (t - times[ia]) / (times[ib] - times[ia]);
  assign(out, a);
  for (std::size_t k = 0; k < a.coupled.positions.size(); ++k) {
    out.coupled.positions[k] =
        a.coupled.positions[k] + f * (b.coupled.positions[k] - a.coupled.positions[k]);
    out.coupled.velocities[k] =
        a.coupled.velocities[k] + f * (b.coupled.velocities[k] - a.coupled.velocities[k]);
  }
  for (std::size_t k = 0; k < a.coupled.rigid.size(); ++k)
    moorsim::detail::interpolate_motion(a.coupled.rigid[k], b.coupled.rigid[k], f,
                                        out.coupled.rigid[k]);
  for (std::size_t l = 0; l < a.node_loads.size(); ++l) {
    for (std::size_t k = 0; k < a.node_loads[l].size(); ++k)
      out.node_loads[l][k] = a.node_loads[l][k] + f * (b.node_loads[l][k] - a.node_loads[l][k]);
  }
}

namespace detail {

void advance_states(double t, const Inputs& u0, const Inputs& u1, const Parameters& p,
                    ContinuousStates& x, ConstraintStates& z, OtherStates& other, bool x_in_work) {
  const double dt = p.options.coupling_step;
  DynamicState& w = prepare_work(p, u0, other);
  // The node loads are held over the step at the mean of their values at its two ends.
  for (std::size_t l = 0; l < w.external_node_forces.size(); ++l) {
    for (std::size_t k = 0; k < w.external_node_forces[l].size(); ++k)
      w.external_node_forces[l][k] = 0.5 * (u0.node_loads[l][k] + u1.node_loads[l][k]);
  }
  load_states(p, t, x, u0, w, x_in_work);
  // GenAlpha's history goes into the step and back, exchanged (no copy): x's is the one stepped.
  w.genalpha.swap(x.genalpha);
  w.wave_tracks.swap(x.wave_tracks);  // so are the wave tracks
  try {
    p.model->step(w, u1.coupled, dt);
  } catch (...) {
    // The history was advanced by the part of the step that succeeded: forgotten (the next step
    // starts from M^-1 F), x itself is unchanged.
    w.genalpha.swap(x.genalpha);
    x.genalpha.clear();
    w.wave_tracks.swap(x.wave_tracks);
    throw;
  }
  w.genalpha.swap(x.genalpha);
  w.wave_tracks.swap(x.wave_tracks);
  // Only once the step succeeded.
  if (!x_in_work) copy_values(w.x, x.x);
  constraint_states(p, w, z);
  if (has_friction(*p.model)) x.friction_anchors = w.friction_anchors;
  if (w.failures.size() != x.failures.size()) x.failures = w.failures;  // a failure happened
}

}  // namespace detail

void update_states(double t, int n, std::span<const Inputs> inputs,
                   std::span<const double> input_times, const Parameters& p, ContinuousStates& x,
                   ConstraintStates& z, OtherStates& other) {
  (void)n;
  detail::check_parameters(p);
  if (!std::isfinite(t)) throw InputError(fmt::format("update_states: non-finite time {}", t));
  detail::check_states(p, x);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    detail::check_inputs(
        p, inputs[k],
        detail::InputLabel{"", static_cast<int>(k),
                           k < input_times.size() ? input_times[k] : std::nan("")});
  }
  Inputs& u0 = other.input_start_;
  Inputs& u1 = other.input_end_;
  interpolate_inputs(inputs, input_times, t, u0);
  interpolate_inputs(inputs, input_times, t + p.options.coupling_step, u1);
  detail::advance_states(t, u0, u1, p, x, z, other);
}

namespace {

// True when other's work state holds an evaluation at bitwise these states and inputs (the end of
// the last update_states): they were checked when it was made, and its outputs are those wanted.
bool at_last_evaluation(double t, const Parameters& p, const ContinuousStates& x, const Inputs& u,
                        const OtherStates& other) {
  const DynamicState& w = other.work;
  const moorsim::detail::DynamicWorkspace* space = w.workspace.get();
  if (other.model_identity != p.model_identity || space == nullptr || !space->evaluated ||
      !u.node_loads.empty() || !w.external_node_forces.empty() ||
      x.x.size() != space->evaluated_x.size())
    return false;
  if (detail::has_friction(*p.model) && x.friction_anchors != w.friction_anchors) return false;
  if (x.failures != w.failures) return false;
  // In waves the forces depend on the time too (to a rounding of the caller's time, as
  // DynamicModel's own test).
  const auto& sea = p.model->system().environment.waves;
  if (sea && !sea->still() &&
      !(std::abs(space->evaluated_time - t) <= 1e-9 * std::max(1.0, std::abs(t))))
    return false;
  const CoupledKinematics &a = space->evaluated_coupled, &b = u.coupled;
  if (a.positions != b.positions || a.velocities != b.velocities ||
      a.orientations != b.orientations || a.rigid.size() != b.rigid.size())
    return false;
  for (std::size_t k = 0; k < a.rigid.size(); ++k) {
    const RigidMotion &m = a.rigid[k], &n = b.rigid[k];
    if (m.position != n.position || m.orientation != n.orientation || m.velocity != n.velocity ||
        m.angular_velocity != n.angular_velocity || m.acceleration != n.acceleration)
      return false;
  }
  return std::memcmp(x.x.data(), space->evaluated_x.data(),
                     sizeof(double) * static_cast<std::size_t>(x.x.size())) == 0;
}

}  // namespace

void calc_output(double t, const Inputs& u, const Parameters& p, const ContinuousStates& x,
                 const ConstraintStates& z, OtherStates& other, Outputs& y) {
  (void)z;
  detail::check_parameters(p);
  if (!std::isfinite(t)) throw InputError(fmt::format("calc_output: non-finite time {}", t));
  if (at_last_evaluation(t, p, x, u, other)) {  // right after update_states: nothing to evaluate
    detail::fill_outputs(p, other.work, y);
    return;
  }
  detail::check_states(p, x);
  detail::check_inputs(p, u, detail::InputLabel{"", -1, t});
  DynamicState& w = detail::prepare_work(p, u, other);
  detail::load_states(p, t, x, u, w);
  w.wave_tracks = x.wave_tracks;  // x's samples, not the scratch state's
  p.model->ensure_evaluated(w);   // nothing to do right after a step to (x, u)
  detail::fill_outputs(p, w, y);
}

namespace detail {

void outputs_after_step(double t, const Inputs& u1, const Parameters& p, const ContinuousStates& x,
                        const ConstraintStates& z, OtherStates& other, Outputs& y, bool nodes) {
  // An explicit step ends with an evaluation at (x, u1) (DynamicModel::step), recorded when no node
  // loads were applied: what calc_output's test at_last_evaluation finds, without its comparisons
  // (the step copies u1's orientations when they are as many as the state's, as here).
  // GenAlpha may end without one (its residual's evaluation serves): calc_output decides.
  const moorsim::detail::DynamicWorkspace* space = other.work.workspace.get();
  if (p.model->options().scheme != TimeScheme::GenAlpha && space != nullptr && space->evaluated &&
      u1.node_loads.empty() && other.work.external_node_forces.empty() &&
      other.model_identity == p.model_identity &&
      other.work.coupled.orientations.size() == u1.coupled.orientations.size()) {
    fill_outputs(p, other.work, y, nodes);
    return;
  }
  calc_output(t, u1, p, x, z, other, y);
}

}  // namespace detail

void calc_continuous_state_derivative(double t, const Inputs& u, const Parameters& p,
                                      const ContinuousStates& x, const ConstraintStates& z,
                                      OtherStates& other, ContinuousStates& dxdt) {
  (void)z;
  detail::check_parameters(p);
  if (!std::isfinite(t))
    throw InputError(fmt::format("calc_continuous_state_derivative: non-finite time {}", t));
  detail::check_states(p, x);
  detail::check_inputs(p, u, detail::InputLabel{"", -1, t});
  DynamicState& w = detail::prepare_work(p, u, other);
  detail::load_states(p, t, x, u, w);
  w.wave_tracks = x.wave_tracks;
  p.model->state_derivative(t, x.x, u.coupled, dxdt.x, w);
}

void end(Parameters& p, Inputs& u, ContinuousStates& x, ConstraintStates& z, OtherStates& other,
         Outputs& y) {
  p = Parameters{};
  u = Inputs{};
  x = ContinuousStates{};
  z = ConstraintStates{};
  OtherStates released;  // a named value: GCC 12 warns of a temporary's uninitialized string
  std::swap(other, released);
  y = Outputs{};
}

}  // namespace moorsim::module
