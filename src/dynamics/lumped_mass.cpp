// The lumped-mass line model (docs/theory.md, "Lumped-mass model"): nodal forces per eq. 5 with
// tangent vectors, closed-form inversion of the 3x3 nodal mass with added mass, explicit RK2/RK4
// integration, dynamic relaxation.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>
#include <string_view>
#include <type_traits>

#include "axial.hpp"
#include "bending.hpp"
#include "body.hpp"
#include "common/vectors.hpp"
#include "dynamics/failure.hpp"
#include "dynamics/workspace.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "rope.hpp"
#include "viv.hpp"

// The per-node load lambda of the force loop is inlined by hand: left out of line (GCC 12 does once
// it grew friction and the free surface) it costs about 20% of the step (docs/performance.md 5.4).
#if defined(__GNUC__) || defined(__clang__)
#define MOORSIM_ALWAYS_INLINE __attribute__((always_inline))
#else
#define MOORSIM_ALWAYS_INLINE
#endif

namespace moorsim {
namespace {

using moorsim::detail::Mat3;
using moorsim::detail::Vec3;

// Current velocity at height z (linear interpolation, constant beyond the samples).
Vec3 current_at(const Environment& env, double z) {
  const auto& c = env.current;
  if (c.empty()) return Vec3::Zero();
  if (z <= c.front().first) return c.front().second;
  if (z >= c.back().first) return c.back().second;
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (z <= c[k].first) {
      const double f = (z - c[k - 1].first) / (c[k].first - c[k - 1].first);
      return (1.0 - f) * c[k - 1].second + f * c[k].second;
    }
  }
  return c.back().second;
}

// Largest h with |R(h lambda)| <= 1 for the stability polynomial of the scheme, for the eigenvalues
// of m x'' + c x' + k x = 0.
double stable_step(double m, double c, double k, TimeScheme scheme) {
  if (!(m > 0.0) || (k <= 0.0 && c <= 0.0)) return std::numeric_limits<double>::infinity();
  const std::complex<double> disc = std::sqrt(std::complex<double>(c * c - 4.0 * m * k, 0.0));
  const std::complex<double> lambdas[2] = {(-c + disc) / (2.0 * m), (-c - disc) / (2.0 * m)};
  // RK2 amplifies an undamped oscillation at every step (|R(i y)|^2 = 1 + y^4/4): for an undamped
  // term the limit is where the amplification per step reaches 1e-3 (drag then keeps it in check);
  // otherwise |R| <= 1.
  const double growth = c > 0.0 ? 1e-12 : 1e-3;
  const auto stable = [&](double h) {
    for (const auto& l : lambdas) {
      const std::complex<double> z = h * l;
      std::complex<double> r = 1.0 + z + z * z / 2.0;
      if (scheme == TimeScheme::RK4) r += z * z * z / 6.0 + z * z * z * z / 24.0;
      if (std::abs(r) > 1.0 + growth) return false;
    }
    return true;
  };
  const double scale = std::max(std::abs(lambdas[0]), std::abs(lambdas[1]));
  double hi = 4.0 / scale;  // beyond every explicit RK stability region
  double lo = 0.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

// Seabed friction on a grounded node (docs/theory.md, "Seabed friction"): the tangential
// spring-damper to its anchor, split into the axial part (along the line's tangent projected on the
// seabed) and the transverse part; each is capped at the static limit, and beyond it scaled down
// to the kinetic force.
Vec3 friction_force_impl(const Environment& env, const Vec3& r, const Vec3& v, const Vec3& q,
                         const Vec3& anchor, double normal_force, double k, double c,
                         const Vec3& n) {
  const auto tangential = [&](const Vec3& a) { return Vec3(a - a.dot(n) * n); };
  Vec3 qa = tangential(q);
  const double qa_norm = qa.norm();
  qa = qa_norm > 1e-9 ? Vec3(qa / qa_norm) : Vec3::Zero();
  const Vec3 disp = tangential(r - anchor), vel = tangential(v);
  const auto part = [&](const Vec3& d, const Vec3& u, double mu) -> Vec3 {
    if (mu <= 0.0) return Vec3::Zero();
    const Vec3 stick = -(k * d + c * u);
    const double cap = env.friction_static_ratio * mu * normal_force;
    if (stick.norm() <= cap) return stick;
    // Sliding: the kinetic force along the spring-damper force it caps. Not along -v: that flips
    // with every reversal of a slow slide, and the history then depends on the step without
    // converging (the OrcaFlex chain under heave: by 2% of its tension range between 0.5 and
    // 0.25 ms).
    return stick * (mu * normal_force / stick.norm());
  };
  const Vec3 da = disp.dot(qa) * qa, va = vel.dot(qa) * qa;
  return part(da, va, env.friction_axial) + part(disp - da, vel - va, env.friction_transverse);
}

// Segments: eq. 16-19 with the unit tangent q = (r_{i+1} - r_i) / |r_{i+1} - r_i|. Each segment's
// force (tension + internal damping, along q) is added to node i and taken from node i+1. One
// instance for elastic lines and one for viscoelastic ones, chosen once per line: the choice per
// segment cost plain lines 3.9 instructions per node per evaluation (docs/performance.md 8).
template <bool Viscoelastic>
MOORSIM_ALWAYS_INLINE inline void segment_forces(const DynamicModel::LineData& d, const Vec3* rp,
                                                 const Vec3* vp, const double* xp, Vec3* fp,
                                                 double* segp, double* dx) {
  const int n = d.segments;
  const double l0 = d.segment_length;
  Vec3 q_prev = Vec3::UnitZ();
  for (int i = 0; i < n; ++i) {
    const Vec3 dr = rp[i + 1] - rp[i];
    const double length = dr.norm();
    const Vec3 q = length > 0.0 ? Vec3(dr / length) : q_prev;
    const double strain = length / l0 - 1.0;                   // eq. 16
    const double strain_rate = q.dot(vp[i + 1] - vp[i]) / l0;  // d(strain)/dt
    double force;
    if constexpr (!Viscoelastic) {
      force = detail::axial_tension_and_slope(d, strain).first + d.damping * strain_rate;  // 17, 19
    } else {  // the static-dynamic model: the static spring's strain is a state
      const Eigen::Index k = d.viscoelastic_offset + i;
      const detail::ViscoelasticForce ve =
          detail::viscoelastic_force(d, strain, strain_rate, xp[k]);
      force = ve.force;
      dx[k] = ve.rate;
    }
    segp[i] = force;
    fp[i] += force * q;  // eq. 18: t_i = T_{i+1} q_{i+1} - T_i q_i, here per segment
    fp[i + 1] -= force * q;
    q_prev = q;
  }
}

// The points line `l`'s ends hang on in `s`: its deck points unless a failure detached one
// (DynamicState::line_ends).
std::array<int, 2> line_end_points(const DynamicModel::LineData& d, std::size_t l,
                                   const DynamicState& s) {
  return s.line_ends.empty() ? std::array<int, 2>{d.anchor, d.fairlead} : s.line_ends[l];
}

}  // namespace

DynamicModel::DynamicModel(System system, DynamicsOptions options)
    : system_(std::move(system)), options_(std::move(options)) {
  system_.validate();
  options_.validate();
  const Environment& env = system_.environment;
  if (env.waves && std::abs(env.waves->depth() - env.depth) > 1e-9 * env.depth) {
    throw InputError(
        fmt::format("environment: the waves were made for a depth of {} m, the water is {} m deep",
                    env.waves->depth(), env.depth));
  }
  const auto np = system_.points.size();
  for (const Point& p : system_.points)
    point_applied_.push_back(p.applied_force(env));
  coupled_index_.assign(np, -1);
  free_offset_.assign(np, -1);
  Eigen::Index offset = 0;
  for (const Line& l : system_.lines) {
    const LineType& t = system_.line_types[static_cast<std::size_t>(l.type)];
    LineData d;
    d.segments = l.segments;
    if (d.segments < 1)
      throw InputError(l.source, fmt::format("line {}: needs at least one segment", l.id));
    d.segment_length = l.unstretched_length / d.segments;
    // The nodes' inertia, m + rho A Ca normal and m + rho A CaAx along the line, must not vanish
    // (a line of Diam 0 has no added mass: its mass alone).
    const double displaced = env.water_density * std::numbers::pi * t.diameter * t.diameter / 4.0;
    if (!(t.mass_per_length + displaced * std::min(t.added_mass_normal, t.added_mass_axial) >
          0.0)) {
      throw InputError(
          l.source, fmt::format("line {}: line type '{}' has no inertia (mass per length 0 and no "
                                "added mass): the dynamic model needs one",
                                l.id, t.name));
    }
    d.ea = t.axial_stiffness;
    d.diameter = t.diameter;
    d.mass_per_length = t.mass_per_length;
    d.contact_diameter =
        t.diameter > 0.0 ? t.diameter
                         : std::sqrt(4.0 * t.mass_per_length / (std::numbers::pi * kSteelDensity));
    // eq. 19: internal damping b; a negative input is a damping ratio of the segment's axial mode
    // (MoorDyn's convention): b = zeta * l_segment * sqrt(EA * m).
    d.damping = t.internal_damping >= 0.0 ? t.internal_damping
                                          : -t.internal_damping * d.segment_length *
                                                std::sqrt(t.axial_stiffness * t.mass_per_length);
    d.added_mass_normal = t.added_mass_normal;
    d.added_mass_axial = t.added_mass_axial;
    d.drag_normal = t.drag_normal;
    d.drag_axial = t.drag_axial;
    d.tension_curve = t.tension_curve;
    if (t.viscoelastic()) {  // the static-dynamic model (axial.hpp); its states follow below
      d.ea_dynamic = t.dynamic_axial_stiffness;
      d.ea_dynamic_slope = t.dynamic_stiffness_slope;
      d.damping_dynamic = t.dynamic_damping;
    }
    if (t.viv()) {  // the VIV lift (viv.hpp); its phases follow the viscoelastic states
      d.viv_lift_full =
          0.5 * env.water_density * t.diameter * t.lift_coefficient * d.segment_length;
      d.viv_rate_center = 2.0 * std::numbers::pi * t.viv_frequency_center / t.diameter;
      d.viv_rate_range = 2.0 * std::numbers::pi * t.viv_frequency_range / t.diameter;
    }
    if (t.is_syrope()) {  // the SYROPE model (rope.hpp); its states follow the VIV phases
      d.syrope = t.syrope;
      d.syrope_initial_max = l.syrope_max_tension;
      d.damping_dynamic = t.dynamic_damping;
      d.tension_curve = detail::syrope_static_curve(t.syrope, l.syrope_max_tension);
      d.ea = (d.tension_curve.front().tension) / d.tension_curve.front().strain;
      if (d.tension_curve.size() > 1) {
        const auto& a = d.tension_curve[0];
        const auto& b = d.tension_curve[1];
        d.ea = std::max(d.ea, (b.tension - a.tension) / (b.strain - a.strain));
      }
      d.rope = true;
    }
    if (!t.damping_curve.empty()) {  // a damping table (rope.hpp): `damping` its steepest slope
      d.damping_curve = detail::extended_damping_table(t.damping_curve);
      d.damping = 0.0;
      for (std::size_t k = 1; k < d.damping_curve.size(); ++k) {
        const auto& a = d.damping_curve[k - 1];
        const auto& b = d.damping_curve[k];
        d.damping = std::max(d.damping, (b.force - a.force) / (b.strain_rate - a.strain_rate));
      }
      d.rope = true;
    }
    d.bending_stiffness = options_.bending ? t.bending_stiffness : 0.0;
    d.end_a = l.end_a;
    d.end_b = l.end_b;
    for (LineEnd* e : {&d.end_a, &d.end_b}) {
      if (e->condition == EndCondition::Clamped) e->direction.normalize();
    }
    d.anchor = l.anchor;
    d.fairlead = l.fairlead;
    d.offset = offset;
    offset += 6 * (d.segments - 1);
    lines_.push_back(d);
  }
  for (std::size_t i = 0; i < np; ++i) {
    const Point& p = system_.points[i];
    if (p.kind == PointKind::Vessel) {
      coupled_index_[i] = static_cast<int>(coupled_points_.size());
      coupled_points_.push_back(static_cast<int>(i));
    } else if (p.kind == PointKind::Free) {
      free_offset_[i] = offset;
      offset += 6;
    }
  }
  if (system_.has_rigid_objects()) {
    // Bodies and rods (body.cpp): their states follow the free points'.
    rigid_ =
        std::make_shared<const detail::RigidSystem>(system_, offset, options_.moordyn_rigid_bodies);
    offset += rigid_->size();
    coupled_bodies_ = rigid_->coupled_bodies();
    coupled_rods_ = rigid_->coupled_rods();
  }
  // Line states GenAlpha does not integrate: their lines need an explicit scheme.
  const auto explicit_only = [&](std::size_t l, std::string_view what, std::string_view why) {
    if (options_.scheme != TimeScheme::GenAlpha) return;
    throw InputError(system_.lines[l].source,
                     fmt::format("line {}: {} needs an explicit time scheme (RK2 or RK4; {})",
                                 system_.lines[l].id, what, why));
  };
  // Viscoelastic lines: one static-spring strain per segment, after every other state.
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    LineData& d = lines_[l];
    if (!(d.ea_dynamic > 0.0)) continue;
    explicit_only(l, "a viscoelastic line type", "GenAlpha does not integrate its states yet");
    d.viscoelastic_offset = offset;
    offset += d.segments;
  }
  // VIV lines: the phase of the lift on each interior node, after the viscoelastic strains (the
  // failures' free ends follow).
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    LineData& d = lines_[l];
    if (!(d.viv_lift_full > 0.0)) continue;
    explicit_only(l, "a line type with a VIV lift coefficient Cl",
                  "GenAlpha does not integrate the lift phases");
    d.viv_offset = offset;
    offset += d.segments - 1;
  }
  // SYROPE lines (rope.hpp): each segment's mean tension, then each one's largest so far, after the
  // VIV phases (the failures' free ends follow).
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    LineData& d = lines_[l];
    if (!d.rope) continue;
    explicit_only(l, "a SYROPE line type or a damping table",
                  "GenAlpha has no Jacobian of their forces yet");
    if (d.syrope.original_curve.empty()) continue;
    d.syrope_offset = offset;
    offset += 2 * d.segments;
    has_syrope_ = true;
  }
  // Line failures (failure.cpp): the free end each makes is a point after the system's, with its
  // states after every other state.
  detail::check_failures_supported(system_, options_);
  for (std::size_t k = 0; k < system_.failures.size(); ++k) {
    coupled_index_.push_back(-1);
    free_offset_.push_back(offset);
    point_applied_.push_back(Vec3::Zero());
    offset += 6;
  }
  state_size_ = offset;
  // The drag rates per unit speed, 2 D / m, of drag_step_limit (theory (D19a)).
  for (const auto& sample : env.current)
    max_current_ = std::max(max_current_, sample.second.norm());
  const double rho = env.water_density;
  const auto node_mass = [&](const LineData& d) {
    const double area = std::numbers::pi * d.diameter * d.diameter / 4.0;
    return d.segment_length *
           (d.mass_per_length + rho * area * std::min(d.added_mass_normal, d.added_mass_axial));
  };
  const auto node_drag = [&](const LineData& d) {
    return 0.5 * rho * d.segment_length * d.diameter *
           std::max(d.drag_normal, std::numbers::pi * d.drag_axial);
  };
  for (const LineData& d : lines_) {
    const Eigen::Index interior = d.segments - 1;
    const double drag = node_drag(d);
    if (interior > 0 && drag > 0.0)
      drag_rates_.push_back({d.offset + 3 * interior, interior, 2.0 * drag / node_mass(d)});
  }
  for (std::size_t i = 0; i < np; ++i) {
    if (free_offset_[i] < 0) continue;
    const Point& p = system_.points[i];
    double mass = p.mass + rho * p.volume * p.added_mass;
    double drag = 0.5 * rho * p.drag_area;
    for (const LineData& d : lines_) {
      const int ends = (d.anchor == static_cast<int>(i)) + (d.fairlead == static_cast<int>(i));
      mass += 0.5 * ends * node_mass(d);
      drag += 0.5 * ends * node_drag(d);
    }
    if (drag > 0.0 && mass > 0.0)
      drag_rates_.push_back({free_offset_[i] + 3, 1, 2.0 * drag / mass});
  }
  // The mooring step: dtM, or a safe fraction of the stable explicit step (implicit.cpp).
  mooring_step_ = initial_mooring_step();
}

CoupledKinematics DynamicModel::vessel_kinematics(const Pose& pose) const {
  CoupledKinematics k;
  const Mat3 rotation = pose.rotation_matrix();
  for (const int i : coupled_points_) {
    k.positions.push_back(pose.to_world(system_.points[static_cast<std::size_t>(i)].position));
    k.velocities.push_back(Vec3::Zero());
    k.orientations.push_back(rotation);
  }
  k.rigid = deck_rigid_motion();
  for (std::size_t j = 0; j < k.rigid.size(); ++j) {
    RigidMotion& m = k.rigid[j];
    m.position = pose.to_world(m.position);
    if (j < coupled_bodies_.size()) {
      m.orientation = rotation * m.orientation;
    } else {
      m.orientation = rotation;  // a rod turns from its deck direction
    }
  }
  return k;
}

std::vector<RigidMotion> DynamicModel::deck_rigid_motion() const {
  return rigid_ ? rigid_->deck_motion() : std::vector<RigidMotion>{};
}

std::string DynamicModel::rigid_state_name(Eigen::Index k) const {
  return rigid_ ? rigid_->state_name(k) : std::string();
}

void DynamicModel::check_rigid(const CoupledKinematics& k, double time) const {
  const auto when = [time] {
    return std::isnan(time) ? std::string() : fmt::format(" at t = {}", time);
  };
  const std::size_t n = coupled_rigid_count();
  if (k.rigid.size() != n) {
    throw InputError(
        fmt::format("coupled kinematics for {} bodies and rods given{}, the system "
                    "has {} (coupled or pinned)",
                    k.rigid.size(), when(), n));
  }
  for (std::size_t j = 0; j < n; ++j) {
    const RigidMotion& m = k.rigid[j];
    const bool body = j < coupled_bodies_.size();
    const int id =
        body ? system_.bodies[static_cast<std::size_t>(coupled_bodies_[j])].id
             : system_.rods[static_cast<std::size_t>(coupled_rods_[j - coupled_bodies_.size()])].id;
    if (!m.position.allFinite() || !m.velocity.allFinite() || !m.angular_velocity.allFinite() ||
        !m.acceleration.allFinite() || !m.orientation.allFinite()) {
      throw InputError(
          fmt::format("coupled {} {}: non-finite motion{}", body ? "body" : "rod", id, when()));
    }
    const double deviation =
        (m.orientation.transpose() * m.orientation - Mat3::Identity()).cwiseAbs().maxCoeff();
    if (!(deviation <= 1e-6) || !(m.orientation.determinant() > 0.0)) {
      throw InputError(
          fmt::format("coupled {} {}: the orientation is not a rotation (R^T R "
                      "differs from the identity by {:.3g}, determinant {:.6g}){}",
                      body ? "body" : "rod", id, deviation, m.orientation.determinant(), when()));
    }
  }
}

namespace detail {

DynamicWorkspace& workspace(const DynamicModel& model, DynamicState& state) {
  if (DynamicWorkspace* w = state.workspace.get()) return *w;
  DynamicWorkspace& w = state.workspace.ensure();
  const auto& lines = model.lines();
  const auto nl = lines.size();
  w.spline_second.resize(nl);
  w.spline_slope.resize(nl);
  w.spline_chord.resize(nl);
  w.spline_sweep.resize(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    const auto n = static_cast<std::size_t>(lines[l].segments);
    const std::size_t m = lines[l].bending_stiffness > 0.0 ? n + 1 : 0;
    w.spline_second[l].assign(m, Vec3::Zero());
    w.spline_slope[l].assign(m, Vec3::Zero());
    w.spline_chord[l].assign(m, 0.0);
    w.spline_sweep[l].assign(m, 0.0);
  }
  for (Eigen::VectorXd* v : {&w.k1, &w.k2, &w.k3, &w.k4, &w.xtmp})
    v->setZero(model.state_size());
  w.coupled_tmp = state.coupled;
  w.coupled_start = state.coupled;
  w.point_mass.assign(model.system().points.size() + model.system().failures.size(), Mat3::Zero());
  return w;
}

}  // namespace detail

DynamicState DynamicModel::make_state(const CoupledKinematics& coupled,
                                      InitialConditionSummary* summary) const {
  if (coupled.positions.size() != coupled_points_.size() ||
      coupled.velocities.size() != coupled_points_.size()) {
    throw InputError(fmt::format("coupled kinematics for {} points given, the system has {}",
                                 coupled.positions.size(), coupled_points_.size()));
  }
  for (std::size_t k = 0; k < coupled.positions.size(); ++k) {
    if (!coupled.positions[k].allFinite() || !coupled.velocities[k].allFinite()) {
      throw InputError(
          fmt::format("coupled point {}: non-finite position or velocity",
                      system_.points[static_cast<std::size_t>(coupled_points_[k])].id));
    }
  }
  DynamicState s;
  DynamicResults& res = s.results();
  s.x.setZero(state_size_);
  s.coupled = coupled;
  // Coupled bodies and rods: at the deck's poses when the caller gives none.
  if (s.coupled.rigid.empty()) s.coupled.rigid = deck_rigid_motion();
  check_rigid(s.coupled, std::nan(""));
  const Environment& env = system_.environment;
  if (rigid_) {
    // Bodies and rods at their deck poses, and the points they carry with them.
    rigid_->initial_state(s.x);
    rigid_->resize(res);
    res.point_positions.assign(system_.points.size(), Vec3::Zero());
    res.point_velocities.assign(system_.points.size(), Vec3::Zero());
    rigid_->kinematics(s.x, s.coupled, res);
  }
  // Where the points start: fixed and free at their deck positions, coupled as given.
  std::vector<Vec3> at(system_.points.size());
  for (std::size_t i = 0; i < system_.points.size(); ++i) {
    at[i] = coupled_index_[i] >= 0 ? coupled.positions[static_cast<std::size_t>(coupled_index_[i])]
                                   : system_.points[i].position;
    if (system_.points[i].attached()) at[i] = res.point_positions[i];
    if (free_offset_[i] >= 0) s.x.segment<3>(free_offset_[i]) = at[i];
  }
  int straight = 0;
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineData& d = lines_[l];
    const Line& line = system_.lines[l];
    const LineType& type = system_.line_types[static_cast<std::size_t>(line.type)];
    const Vec3 ra = at[static_cast<std::size_t>(d.anchor)],
               rb = at[static_cast<std::size_t>(d.fairlead)];
    const Vec3 span = rb - ra;
    const double xf = std::hypot(span.x(), span.y());
    CatenaryProblem p;
    p.horizontal_span = xf;
    p.vertical_span = span.z();
    p.unstretched_length = line.unstretched_length;
    p.axial_stiffness = type.axial_stiffness;
    p.weight_per_length = type.submerged_weight_per_length(env);
    p.seabed_friction = 0.0;
    p.seabed_clearance = std::max(ra.z() - env.seabed_height(ra.x(), ra.y()), 0.0);
    if (xf > 0.0)
      p.seabed_slope = std::atan(env.seabed_slope_at(ra.x(), ra.y()).dot(span.head<2>() / xf));
    const CatenarySolution c = solve_catenary(p);
    std::vector<CatenaryProfileSample> prof;
    bool moordyn_rejects = false;
    if (options_.moordyn_straight_start && p.weight_per_length > 0.0) {
      const double ea_w = p.axial_stiffness / p.weight_per_length;
      const double l_max = xf - ea_w + std::sqrt(ea_w * ea_w + 2.0 * span.z() * ea_w);
      moordyn_rejects = p.unstretched_length >= l_max;
    }
    if (c.converged() && !moordyn_rejects) prof = catenary_profile(p, c, d.segments + 1);
    const Vec3 eh = xf > 0.0 ? Vec3(span.x() / xf, span.y() / xf, 0.0) : Vec3::UnitX();
    const bool ok = !prof.empty() && xf > 0.0;
    if (!ok) ++straight;
    for (int i = 1; i < d.segments; ++i) {
      const Vec3 r = ok ? Vec3(ra + prof[static_cast<std::size_t>(i)].horizontal * eh +
                               prof[static_cast<std::size_t>(i)].vertical * Vec3::UnitZ())
                        : Vec3(ra + span * (static_cast<double>(i) / d.segments));
      s.x.segment<3>(d.offset + 3 * (i - 1)) = r;
    }
  }
  // Work storage and output arrays.
  const auto nl = lines_.size();
  res.node_positions.resize(nl);
  res.node_velocities.resize(nl);
  res.node_accelerations.resize(nl);
  res.node_forces.resize(nl);
  res.segment_tensions.resize(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    const auto n = static_cast<std::size_t>(lines_[l].segments);
    res.node_positions[l].assign(n + 1, Vec3::Zero());
    res.node_velocities[l].assign(n + 1, Vec3::Zero());
    res.node_accelerations[l].assign(n + 1, Vec3::Zero());
    res.node_forces[l].assign(n + 1, Vec3::Zero());
    res.segment_tensions[l].assign(n, 0.0);
  }
  res.node_moments.resize(nl);
  for (std::size_t l = 0; l < nl; ++l)
    res.node_moments[l].assign(static_cast<std::size_t>(lines_[l].segments) + 1, Vec3::Zero());
  const auto np = system_.points.size() + system_.failures.size();  // failures' free ends after
  res.point_forces.assign(np, Vec3::Zero());
  res.point_positions.assign(np, Vec3::Zero());
  res.point_velocities.assign(np, Vec3::Zero());
  res.point_accelerations.assign(np, Vec3::Zero());
  s.workspace.reset();
  (void)detail::workspace(*this, s);  // sized for this model
  s.friction_anchors.resize(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    s.friction_anchors[l].assign(static_cast<std::size_t>(lines_[l].segments) + 1, Vec3::Zero());
  }
  if (summary != nullptr) summary->lines_straight = straight;
  attach_line_ends(s);
  evaluate(s);
  detail::set_viscoelastic_rest(lines_, s);
  detail::set_syrope_rest(lines_, s);
  s.friction_anchors = res.node_positions;  // every grounded node starts stuck where it is
  evaluate(s);
  return s;
}

void DynamicModel::evaluate(DynamicState& state) const {
  check_external_forces(state);
  detail::DynamicWorkspace& space = detail::workspace(*this, state);
  derivative(state.time, state.x, state.coupled, space.k4, state, 1.0);
  // Remember what k4 is the derivative of (copied in place once sized: no allocation; by memcpy,
  // which costs a tenth of Eigen's element loop).
  if (space.evaluated_x.size() != state.x.size()) space.evaluated_x.resize(state.x.size());
  if (state.x.size() > 0) {
    std::memcpy(space.evaluated_x.data(), state.x.data(),
                sizeof(double) * static_cast<std::size_t>(state.x.size()));
  }
  space.evaluated_time = state.time;
  CoupledKinematics& e = space.evaluated_coupled;
  if (e.positions.size() != state.coupled.positions.size() ||
      e.orientations.size() != state.coupled.orientations.size())
    e = state.coupled;
  for (std::size_t k = 0; k < e.positions.size(); ++k) {
    e.positions[k] = state.coupled.positions[k];
    e.velocities[k] = state.coupled.velocities[k];
  }
  for (std::size_t k = 0; k < e.orientations.size(); ++k)
    e.orientations[k] = state.coupled.orientations[k];
  if (e.rigid.size() != state.coupled.rigid.size()) e.rigid = state.coupled.rigid;
  std::copy(state.coupled.rigid.begin(), state.coupled.rigid.end(), e.rigid.begin());
  space.evaluated = state.external_node_forces.empty();
}

namespace {

// True when k4 and the output fields of `s` are those of (s.x, s.coupled) with unscaled drag and
// no external node forces (see DynamicWorkspace::evaluated). The time is not compared: derivative()
// depends on it only through x and the coupled kinematics, and a caller that sets the time to an
// exact multiple of its coupling step (run_core) would otherwise miss by a rounding.
bool derivative_is_cached(const DynamicState& s, bool waves) {
  const detail::DynamicWorkspace* w = s.workspace.get();
  if (w == nullptr) return false;
  const detail::DynamicWorkspace& space = *w;
  if (!space.evaluated || !s.external_node_forces.empty() || space.evaluated_x.size() != s.x.size())
    return false;
  // With waves the time matters (to a rounding of the caller's time: 1e-9 s moves no wave).
  if (waves && !(std::abs(space.evaluated_time - s.time) <= 1e-9 * std::max(1.0, std::abs(s.time))))
    return false;
  if (std::memcmp(space.evaluated_x.data(), s.x.data(),
                  sizeof(double) * static_cast<std::size_t>(s.x.size())) != 0)
    return false;
  const CoupledKinematics &a = space.evaluated_coupled, &b = s.coupled;
  if (a.positions.size() != b.positions.size() || a.orientations.size() != b.orientations.size())
    return false;
  for (std::size_t k = 0; k < a.positions.size(); ++k) {
    if (a.positions[k] != b.positions[k] || a.velocities[k] != b.velocities[k]) return false;
  }
  for (std::size_t k = 0; k < a.orientations.size(); ++k) {
    if (a.orientations[k] != b.orientations[k]) return false;  // they turn clamped ends
  }
  if (a.rigid.size() != b.rigid.size()) return false;
  for (std::size_t k = 0; k < a.rigid.size(); ++k) {
    const RigidMotion &p = a.rigid[k], &q = b.rigid[k];
    if (p.position != q.position || p.orientation != q.orientation || p.velocity != q.velocity ||
        p.angular_velocity != q.angular_velocity || p.acceleration != q.acceleration)
      return false;
  }
  return true;
}

}  // namespace

bool DynamicModel::ensure_evaluated(DynamicState& state) const {
  if (derivative_is_cached(state, system_.environment.waves && !system_.environment.waves->still()))
    return false;
  evaluate(state);
  return true;
}

void DynamicModel::state_derivative(double t, const Eigen::VectorXd& x,
                                    const CoupledKinematics& coupled, Eigen::VectorXd& dxdt,
                                    DynamicState& work) const {
  if (x.size() != state_size_) {
    throw InputError(
        fmt::format("state vector of size {} given, the model has {}", x.size(), state_size_));
  }
  if (coupled.positions.size() != coupled_points_.size() ||
      coupled.velocities.size() != coupled_points_.size()) {
    throw InputError(fmt::format("coupled kinematics for {} points given, the system has {}",
                                 coupled.positions.size(), coupled_points_.size()));
  }
  check_rigid(coupled, t);
  if (work.results().node_positions.size() != lines_.size() ||
      work.results().point_positions.size() != system_.points.size() + system_.failures.size()) {
    throw InputError("work state was not made by make_state() for this model");
  }
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    if (work.results().node_positions[l].size() !=
        static_cast<std::size_t>(lines_[l].segments) + 1) {
      throw InputError("work state was not made by make_state() for this model");
    }
  }
  check_external_forces(work);
  dxdt.resize(state_size_);
  derivative(t, x, coupled, dxdt, work, 1.0);
}

void DynamicModel::check_external_forces(const DynamicState& state) const {
  const auto& ext = state.external_node_forces;
  if (ext.empty()) return;
  if (ext.size() != lines_.size()) {
    throw InputError(fmt::format("external node forces for {} lines given, the system has {}",
                                 ext.size(), lines_.size()));
  }
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    if (ext[l].size() != static_cast<std::size_t>(lines_[l].segments) + 1) {
      throw InputError(fmt::format("line {}: external forces for {} nodes given, it has {}",
                                   system_.lines[l].id, ext[l].size(), lines_[l].segments + 1));
    }
    for (std::size_t k = 0; k < ext[l].size(); ++k) {
      if (!ext[l][k].allFinite()) {
        throw InputError(
            fmt::format("line {}: non-finite external force on node {}", system_.lines[l].id, k));
      }
    }
  }
}

void DynamicModel::derivative(double t, const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                              Eigen::VectorXd& dxdt, DynamicState& state, double drag_scale) const {
  detail::DynamicWorkspace& space = detail::workspace(*this, state);
  space.evaluated = false;  // the results and k-vectors are about to change
  ++state.integrator.force_evaluations;
  DynamicResults& out = state.results();
  const Environment& env = system_.environment;
  const double rho = env.water_density, g = env.gravity, seabed_z = -env.depth;
  const bool sloped = !env.seabed_is_flat();
  const bool has_friction = env.friction_transverse > 0.0 || env.friction_axial > 0.0;
  // By value: the force loop's vectors, copied here only when there is friction, then need not
  // live in memory for the call.
  const auto friction_force = [&](const Vec3 r, const Vec3 v, const Vec3 q, const Vec3& anchor,
                                  double nf, double k, double c, const Vec3 n) {
    return friction_force_impl(env, r, v, q, anchor, nf, k, c, n);
  };
  const Vec3 normal = env.seabed_normal();
  const bool has_current = !env.current.empty();
  const SeaState* const sea =
      env.waves && !env.waves->still() && !space.waves_off ? env.waves.get() : nullptr;
  if (sea != nullptr && state.wave_tracks.size() != lines_.size())
    state.wave_tracks.assign(lines_.size(), WaveTrack{});
  const auto np = system_.points.size();
  // Bodies and rods first: the points they carry move with them (body.cpp).
  if (rigid_) rigid_->kinematics(x, coupled, out);

  // Point kinematics and the point's own loads (weight, buoyancy, external force, drag, added
  // mass).
  std::vector<Mat3>& point_mass = space.point_mass;
  for (std::size_t i = 0; i < np; ++i) {
    const Point& p = system_.points[i];
    Vec3 r, v;
    if (coupled_index_[i] >= 0) {
      r = coupled.positions[static_cast<std::size_t>(coupled_index_[i])];
      v = coupled.velocities[static_cast<std::size_t>(coupled_index_[i])];
    } else if (free_offset_[i] >= 0) {
      r = x.segment<3>(free_offset_[i]);
      v = x.segment<3>(free_offset_[i] + 3);
    } else if (p.attached()) {
      r = out.point_positions[i];  // set by the bodies' and rods' kinematics above
      v = out.point_velocities[i];
    } else {
      r = p.position;
      v.setZero();
    }
    out.point_positions[i] = r;
    out.point_velocities[i] = v;
    Vec3 f = point_applied_[i];  // p.applied_force(env)
    if (p.drag_area > 0.0 || (sea != nullptr && p.volume > 0.0)) {
      Vec3 u = (has_current ? current_at(env, r.z()) : Vec3::Zero()) - v;
      if (sea != nullptr) {
        // (W14) Waves on a point: drag on current plus wave velocity, and Froude-Krylov plus added
        // mass on the wave acceleration, rho V (1 + Ca) du/dt (zero above the surface).
        const FluidKinematics k = sea->kinematics(r, t);
        u += k.velocity;
        f += rho * p.volume * (1.0 + p.added_mass) * k.acceleration;
      }
      if (p.drag_area > 0.0) f += drag_scale * 0.5 * rho * p.drag_area * u.norm() * u;
    }
    out.point_forces[i] = f;
    // Only a free or attached point's mass is used (its acceleration, the implicit Jacobian, the
    // inertia of the body or rod carrying it).
    if (free_offset_[i] >= 0 || p.attached())
      point_mass[i] = (p.mass + rho * p.volume * p.added_mass) * Mat3::Identity();
  }
  // The failures' free ends: no mass, weight or drag of their own (failure.cpp).
  for (std::size_t i = np; i < free_offset_.size(); ++i) {
    out.point_positions[i] = x.segment<3>(free_offset_[i]);
    out.point_velocities[i] = x.segment<3>(free_offset_[i] + 3);
    out.point_forces[i].setZero();
    point_mass[i].setZero();
  }

  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineData& d = lines_[l];
    const int n = d.segments;
    auto& r = out.node_positions[l];
    auto& v = out.node_velocities[l];
    auto& f = out.node_forces[l];
    auto& a = out.node_accelerations[l];
    auto& seg = out.segment_tensions[l];
    // External node loads (eq. 32's h), when the caller provides them.
    const std::vector<Vec3>* ext =
        state.external_node_forces.empty() ? nullptr : &state.external_node_forces[l];
    const std::array<int, 2> at = line_end_points(d, l, state);
    const auto ia = static_cast<std::size_t>(at[0]), ib = static_cast<std::size_t>(at[1]);
    r[0] = out.point_positions[ia];
    v[0] = out.point_velocities[ia];
    r[static_cast<std::size_t>(n)] = out.point_positions[ib];
    v[static_cast<std::size_t>(n)] = out.point_velocities[ib];
    const Eigen::Index base = d.offset;
    const Eigen::Index vel_base = base + 3 * (n - 1);
    // The per-node loops go through raw pointers held in locals: Eigen's packet stores may alias
    // anything, so the compiler would otherwise reload every vector's data pointer after each one.
    Vec3* const rp = r.data();
    Vec3* const vp = v.data();
    Vec3* const fp = f.data();
    double* const dx = dxdt.data();
    const double* const xp = x.data();
    double z_top = std::max(rp[0].z(), rp[n].z());
    for (int i = 1; i < n; ++i) {
      rp[i] = Eigen::Map<const Vec3>(xp + base + 3 * (i - 1));
      z_top = std::max(z_top, rp[i].z());
      vp[i] = Eigen::Map<const Vec3>(xp + vel_base + 3 * (i - 1));
    }
    // Waves: the nodes' fluid velocity, acceleration and surface elevation at t (W10).
    // Per node, packed: velocity, acceleration, elevation (WaveTrack::data); the elevation only
    // where the surface can reach the line.
    const double* fluid = nullptr;
    constexpr std::size_t fw = WaveTrack::kWidth;
    if (sea != nullptr) {
      z_top += sea->max_elevation();  // the surface may be that far above z = 0
      WaveTrack& track = state.wave_tracks[l];
      track.update(*sea, t, rp, vp, static_cast<std::size_t>(n) + 1, z_top > 0.0);
      fluid = track.data();
    }
    const double l0 = d.segment_length;
    const double area = std::numbers::pi * d.diameter * d.diameter / 4.0;
    // eq. 26: submerged weight per unit length; Morison drag factors per unit length.
    const double wet_weight = (d.mass_per_length - rho * area) * g;
    const double drag_n = drag_scale * 0.5 * rho * d.drag_normal * d.diameter;
    const double drag_t = drag_scale * 0.5 * rho * d.drag_axial * std::numbers::pi * d.diameter;
    const double contact_k = env.seabed_stiffness * d.contact_diameter,
                 contact_c = env.seabed_damping * d.contact_diameter;

    // Segments (segment_forces): tension and internal damping along each segment.
    for (auto& fi : f)
      fi.setZero();
    double* const segp = seg.data();
    if (d.rope)  // SYROPE and damping tables, out of line (rope.cpp)
      detail::rope_segment_forces(d, rp, vp, xp, fp, segp, dx);
    else if (d.viscoelastic_offset < 0)
      segment_forces<false>(d, rp, vp, xp, fp, segp, dx);
    else
      segment_forces<true>(d, rp, vp, xp, fp, segp, dx);
    // Bending (eq. 20-24): shear forces from the spline curvature.
    if (d.bending_stiffness > 0.0) {
      const detail::SplineEnds ends = spline_ends(d, coupled);
      detail::SplineWork work{space.spline_second[l], space.spline_slope[l], space.spline_chord[l],
                              space.spline_sweep[l]};
      detail::add_bending_forces(d.bending_stiffness, r, ends, work, f, out.node_moments[l]);
    }
    // Nodes: weight and buoyancy (eq. 26), drag on the relative velocity (eq. 25), seabed contact,
    // and the acceleration M^-1 F with the 3x3 nodal mass (structural + added mass, normal and
    // tangential).
    // Per node of full share l0 (interior) - the ends carry half of each.
    const double weight_full = wet_weight * l0;
    const double drag_n_full = drag_n * l0, drag_t_full = drag_t * l0;
    const double contact_k_full = contact_k * l0, contact_c_full = contact_c * l0;
    // Nodal mass: m I + rho V (Ca (I - q q^T) + CaAx q q^T) = alpha I + beta q q^T, inverted in
    // closed form as (I - beta / (alpha + beta) q q^T) / alpha.
    const double volume_full = area * l0;
    const double alpha_full = d.mass_per_length * l0 + rho * volume_full * d.added_mass_normal;
    const double beta_full = rho * volume_full * (d.added_mass_axial - d.added_mass_normal);
    const double inv_alpha = 1.0 / alpha_full, shrink = beta_full / (alpha_full + beta_full);
    // The free surface (z = 0, still water): a node's share of line above it has no buoyancy, drag
    // or added mass. `submerged(k)` is the fraction of node k's share (half of each adjacent
    // segment, taken straight) below the surface; 1 for a line wholly under water (the usual case,
    // checked once per line).
    const bool surface = rho > 0.0 && z_top > 0.0;
    const auto below = [](double za, double zb) {  // fraction of a straight piece below z = 0
      if (za <= 0.0 && zb <= 0.0) return 1.0;
      if (za >= 0.0 && zb >= 0.0) return 0.0;
      const double cross = za / (za - zb);
      return za < 0.0 ? cross : 1.0 - cross;
    };
    // With waves, heights are taken relative to the surface above each node (at a midpoint, the
    // mean of its two nodes' elevations).
    // Whether the line is in waves is decided once per line: `wavy` is std::true_type or
    // std::false_type, so that still water costs no test per node.
    const auto height = [&](std::size_t k, auto wavy) MOORSIM_ALWAYS_INLINE {
      if constexpr (decltype(wavy)::value) {
        return rp[k].z() - fluid[fw * k + 6];
      } else {
        return rp[k].z();
      }
    };
    const auto submerged = [&](std::size_t k, auto wavy) {
      if (!surface) return 1.0;
      const double z = height(k, wavy);
      if (k == 0) return below(z, 0.5 * (z + height(1, wavy)));
      if (k == static_cast<std::size_t>(n)) return below(z, 0.5 * (z + height(k - 1, wavy)));
      return 0.5 * (below(z, 0.5 * (z + height(k - 1, wavy))) +
                    below(z, 0.5 * (z + height(k + 1, wavy))));
    };
    const double buoyancy_full = rho * area * g * l0;
    // Fluid inertia per node of full share (W11): rho V ((1 + Ca) a_n + (1 + CaAx) a_t).
    const double inertia_n_full = rho * volume_full * (1.0 + d.added_mass_normal);
    const double inertia_t_full = rho * volume_full * (1.0 + d.added_mass_axial);
    // Loads shared by every node: weight, drag on the relative velocity, seabed contact. Returns
    // the relative flow across the node (u_n, which the VIV lift takes; unused otherwise).
    const auto node_loads = [&](std::size_t k, const Vec3& q, double scale, double sub, Vec3& fi,
                                auto wavy) MOORSIM_ALWAYS_INLINE {
      fi.z() -= (weight_full + (1.0 - sub) * buoyancy_full) * scale;
      const Vec3& rk = rp[k];
      const Vec3& vk = vp[k];
      Vec3 u = -vk;
      if (has_current) u += current_at(env, rk.z());
      if constexpr (decltype(wavy)::value) {
        u += Eigen::Map<const Vec3>(fluid + fw * k);
        const Eigen::Map<const Vec3> af(fluid + fw * k + 3);
        // (W11) rho V ((1 + Ca) a_n + (1 + CaAx) a_t), a_n = a - (a.q) q.
        const double cn = inertia_n_full * scale * sub;
        fi += cn * af + ((inertia_t_full * scale * sub - cn) * af.dot(q)) * q;
      }
      const double uq = u.dot(q);
      const Vec3 ut = uq * q;
      const Vec3 un = u - ut;
      fi += (drag_n_full * scale * sub * un.norm()) * un +
            (drag_t_full * scale * sub * std::abs(uq)) * ut;
      double normal_force = 0.0;
      Vec3 local_normal = normal;
      if (!sloped) {
        const double pen = seabed_z - rk.z();
        if (pen > 0.0) {
          normal_force = (contact_k_full * pen - contact_c_full * vk.z()) * scale;
          fi.z() += normal_force;
        }
      } else {
        // Contact normal to the local seabed (sloped plane or grid).
        local_normal = env.seabed_normal_at(rk.x(), rk.y());
        const double pen = (env.seabed_height(rk.x(), rk.y()) - rk.z()) * local_normal.z();
        if (pen > 0.0) {
          normal_force = (contact_k_full * pen - contact_c_full * vk.dot(local_normal)) * scale;
          fi += normal_force * local_normal;
        }
      }
      if (has_friction && normal_force > 0.0) {
        fi += friction_force(rk, vk, q, state.friction_anchors[l][k], normal_force,
                             contact_k_full * scale, contact_c_full * scale, local_normal);
      }
      return un;
    };
    // Interior nodes, compiled three times: for a line wholly under still water (the common case,
    // every submergence factor the constant 1), for one that reaches the still surface and for one
    // in waves; each for a plain line and for one with the VIV lift (viv.hpp; dynamic relaxation
    // holds the lift and its phases).
    Vec3* const ap = a.data();
    const Vec3* const extp = ext != nullptr ? ext->data() : nullptr;
    const auto interior_nodes = [&](auto under_water, auto wavy, auto viv) MOORSIM_ALWAYS_INLINE {
      // VIV lines: the lift phases and their rates by interior node i, the line's constants.
      [[maybe_unused]] const double* phase_p = nullptr;
      [[maybe_unused]] double* phase_rate_p = nullptr;
      [[maybe_unused]] detail::VivLine viv_line;
      [[maybe_unused]] const bool lift_on = !space.viv_off;
      if constexpr (decltype(viv)::value) {
        phase_p = xp + d.viv_offset - 1;
        phase_rate_p = dx + d.viv_offset - 1;
        viv_line = {d.viv_lift_full, d.viv_rate_center, d.viv_rate_range};
      }
      for (int i = 1; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        Vec3 q = rp[k + 1] - rp[k - 1];
        const double qn = q.norm();
        q = qn > 0.0 ? Vec3(q * (1.0 / qn)) : Vec3::UnitZ();
        Vec3& fi = fp[k];
        double sub = 1.0;
        if constexpr (!decltype(under_water)::value) sub = submerged(k, wavy);
        [[maybe_unused]] const Vec3 un = node_loads(k, q, 1.0, sub, fi, wavy);
        if (extp != nullptr) fi += extp[k];
        [[maybe_unused]] detail::VivLift lift;
        if constexpr (decltype(viv)::value) {
          if (lift_on) {
            lift = detail::viv_lift(viv_line, q, un, un.norm(), phase_p[i], sub);
            fi += lift.force;
          }
        }
        Vec3 acc;
        if (sub == 1.0) {
          acc = (fi - (shrink * q.dot(fi)) * q) * inv_alpha;
        } else {
          const double al = d.mass_per_length * l0 + sub * (alpha_full - d.mass_per_length * l0);
          const double be = sub * beta_full;
          acc = (fi - (be / (al + be) * q.dot(fi)) * q) / al;
        }
        ap[k] = acc;
        Eigen::Map<Vec3>(dx + base + 3 * (i - 1)) = vp[k];
        Eigen::Map<Vec3>(dx + vel_base + 3 * (i - 1)) = acc;
        if constexpr (decltype(viv)::value)
          phase_rate_p[i] = lift_on ? detail::viv_phase_rate(viv_line, lift, vp[k], acc) : 0.0;
      }
    };
    const auto nodes_of = [&](auto under_water, auto wavy) MOORSIM_ALWAYS_INLINE {
      if (d.viv_offset >= 0) {
        interior_nodes(under_water, wavy, std::true_type{});
      } else {
        interior_nodes(under_water, wavy, std::false_type{});
      }
    };
    if (fluid != nullptr) {
      if (surface) {
        nodes_of(std::false_type{}, std::true_type{});
      } else {
        nodes_of(std::true_type{}, std::true_type{});
      }
    } else if (surface) {
      nodes_of(std::false_type{}, std::false_type{});
    } else {
      nodes_of(std::true_type{}, std::false_type{});
    }
    // End nodes: their force and mass go to the point they sit on.
    for (const int i : {0, n}) {
      const auto k = static_cast<std::size_t>(i);
      Vec3 q = i == 0 ? Vec3(r[1] - r[0]) : Vec3(r[k] - r[k - 1]);
      const double qn = q.norm();
      q = qn > 0.0 ? Vec3(q / qn) : Vec3::UnitZ();
      double sub;
      if (fluid != nullptr) {
        sub = submerged(k, std::true_type{});
        node_loads(k, q, 0.5, sub, f[k], std::true_type{});
      } else {
        sub = submerged(k, std::false_type{});
        node_loads(k, q, 0.5, sub, f[k], std::false_type{});
      }
      if (ext != nullptr) f[k] += (*ext)[k];
      const std::size_t pi = i == 0 ? ia : ib;
      out.point_forces[pi] += f[k];
      if (free_offset_[pi] < 0 && !system_.points[pi].attached()) continue;  // fixed or coupled
      const double al = d.mass_per_length * l0 + sub * (alpha_full - d.mass_per_length * l0);
      point_mass[pi] += 0.5 * (al * Mat3::Identity() + sub * beta_full * q * q.transpose());
    }
  }
  // Free points: integrate with their own and the attached end nodes' masses. A failure's free end
  // before it fails carries nothing (no mass): it stays where it is.
  for (std::size_t i = 0; i < free_offset_.size(); ++i) {
    const Eigen::Index off = free_offset_[i];
    if (off < 0 || (i >= np && point_mass[i](0, 0) == 0.0)) {
      out.point_accelerations[i].setZero();
      if (off >= 0) dxdt.segment<6>(off).setZero();
      continue;
    }
    const Vec3 acc = point_mass[i].inverse() * out.point_forces[i];
    out.point_accelerations[i] = acc;
    dxdt.segment<3>(off) = out.point_velocities[i];
    dxdt.segment<3>(off + 3) = acc;
  }
  // Bodies and rods: their loads, the attached points' with their line ends, and accelerations.
  if (rigid_) rigid_->dynamics(x, coupled, dxdt, out, point_mass, drag_scale, t, space);
  // End-node accelerations follow their points.
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    auto& a = out.node_accelerations[l];
    const std::array<int, 2> ends = line_end_points(lines_[l], l, state);
    a.front() = out.point_accelerations[static_cast<std::size_t>(ends[0])];
    a.back() = out.point_accelerations[static_cast<std::size_t>(ends[1])];
  }
}

double DynamicModel::substep(double dt_coupling) const {
  if (!(dt_coupling > 0.0) || !std::isfinite(dt_coupling)) {
    throw InputError(fmt::format("coupling step must be positive and finite, got {}", dt_coupling));
  }
  const double n = std::ceil(dt_coupling / mooring_step_ - 1e-9);
  return dt_coupling / std::max(n, 1.0);
}

double DynamicModel::step_within(double span, double dt_coupling) const {
  if (!(span > 0.0) || !std::isfinite(span)) {
    throw InputError(fmt::format("integration span must be positive and finite, got {}", span));
  }
  const double h = substep(dt_coupling);
  if (span == dt_coupling) return h;
  return span / std::max(std::ceil(span / h - 1e-9), 1.0);
}

void DynamicModel::integrate(DynamicState& s, const CoupledKinematics& next, double span,
                             double dt_coupling, double drag_scale) const {
  if (options_.scheme == TimeScheme::GenAlpha) {  // implicit.cpp
    integrate_implicit(s, next, span, dt_coupling, drag_scale);
    return;
  }
  detail::DynamicWorkspace& space = detail::workspace(*this, s);
  const double h = step_within(span, dt_coupling);
  const int steps = static_cast<int>(std::lround(span / h));
  CoupledKinematics& start = space.coupled_start;
  for (std::size_t k = 0; k < start.positions.size(); ++k) {  // copied in place: no allocation
    start.positions[k] = s.coupled.positions[k];
    start.velocities[k] = s.coupled.velocities[k];
  }
  if (start.orientations.size() != s.coupled.orientations.size())
    start.orientations = s.coupled.orientations;
  for (std::size_t k = 0; k < start.orientations.size(); ++k)
    start.orientations[k] = s.coupled.orientations[k];
  if (space.coupled_tmp.orientations.size() != start.orientations.size())
    space.coupled_tmp.orientations = start.orientations;
  // Coupled bodies and rods: from their motion at the start to `next`'s (held when it has none).
  if (start.rigid.size() != s.coupled.rigid.size()) start.rigid = s.coupled.rigid;
  std::copy(s.coupled.rigid.begin(), s.coupled.rigid.end(), start.rigid.begin());
  if (space.coupled_tmp.rigid.size() != start.rigid.size()) space.coupled_tmp.rigid = start.rigid;
  const std::vector<RigidMotion>& rigid_end = next.rigid.empty() ? start.rigid : next.rigid;
  const auto interpolate = [&](double tau, CoupledKinematics& into) {
    if (into.orientations.size() == start.orientations.size()) {
      for (std::size_t k = 0; k < start.orientations.size(); ++k)
        into.orientations[k] = start.orientations[k];
    }
    const double f = tau / span;
    for (std::size_t k = 0; k < start.positions.size(); ++k) {
      into.positions[k] = (1.0 - f) * start.positions[k] + f * next.positions[k];
      into.velocities[k] = (1.0 - f) * start.velocities[k] + f * next.velocities[k];
    }
    for (std::size_t k = 0; k < start.rigid.size(); ++k)
      detail::interpolate_motion(start.rigid[k], rigid_end[k], f, into.rigid[k]);
  };
  const double t0 = s.time;
  const bool env_has_friction =
      system_.environment.friction_transverse > 0.0 || system_.environment.friction_axial > 0.0;
  // Substeps of h (dtM reduced to divide the coupling step). With automatic steps the quadratic
  // drag at the current velocities can demand less (a snap start throws nodes at tens of m/s
  // within one coupling step): from the first substep where it does, the rest of the coupling step
  // is divided into equal substeps below that limit, checked again before each one.
  int regular = 0;  // substeps of h taken before the drag limit applied
  double tau = 0.0;
  bool limited = false;
  while (limited ? tau < span * (1.0 - 1e-12) : regular < steps) {
    if (!limited) tau = regular * h;
    double hj = h;
    if (options_.auto_time_step) {
      const double h_drag = options_.auto_step_safety * drag_step_limit(s, drag_scale);
      if (limited || h_drag < h) {
        limited = true;
        const double remaining = span - tau;
        const double pieces = std::ceil(remaining / std::min(h, h_drag) - 1e-9);
        hj = remaining / std::max(pieces, 1.0);
      }
    }
    interpolate(tau, s.coupled);
    // The first stage of the first substep is the derivative the last evaluate() computed (step()
    // ends with one), unless the state changed since.
    const bool cached =
        tau == 0.0 && drag_scale == 1.0 &&
        derivative_is_cached(s, system_.environment.waves && !system_.environment.waves->still());
    if (cached) space.k1.swap(space.k4);  // k4 is written again before it is read
    if (options_.scheme == TimeScheme::RK2) {
      // Midpoint rule: k1 at the start, k2 at the half step, x += h k2.
      if (!cached) derivative(t0 + tau, s.x, s.coupled, space.k1, s, drag_scale);
      space.xtmp = s.x + 0.5 * hj * space.k1;
      interpolate(tau + 0.5 * hj, space.coupled_tmp);
      derivative(t0 + tau + 0.5 * hj, space.xtmp, space.coupled_tmp, space.k2, s, drag_scale);
      s.x += hj * space.k2;
    } else {
      if (!cached) derivative(t0 + tau, s.x, s.coupled, space.k1, s, drag_scale);
      interpolate(tau + 0.5 * hj, space.coupled_tmp);
      space.xtmp = s.x + 0.5 * hj * space.k1;
      derivative(t0 + tau + 0.5 * hj, space.xtmp, space.coupled_tmp, space.k2, s, drag_scale);
      space.xtmp = s.x + 0.5 * hj * space.k2;
      derivative(t0 + tau + 0.5 * hj, space.xtmp, space.coupled_tmp, space.k3, s, drag_scale);
      interpolate(tau + hj, space.coupled_tmp);
      space.xtmp = s.x + hj * space.k3;
      derivative(t0 + tau + hj, space.xtmp, space.coupled_tmp, space.k4, s, drag_scale);
      s.x += (hj / 6.0) * (space.k1 + 2.0 * space.k2 + 2.0 * space.k3 + space.k4);
    }
    if (limited) {
      record_explicit_steps(s.integrator, hj, 1);
      s.time = t0 + tau + hj;
    } else {
      record_explicit_steps(s.integrator, h, 1);
      s.time = t0 + (regular + 1) * h;
    }
    check_finite(s);
    if (env_has_friction) {
      interpolate(tau + hj, space.coupled_tmp);
      update_friction_anchors(s, space.coupled_tmp);
    }
    if (limited) {
      tau += hj;
    } else {
      ++regular;
    }
  }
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
}

// After a mooring step: a grounded node whose tangential spring exceeds the static limit has slid,
// so its anchor is moved to where the spring carries the kinetic force; a node off the seabed is
// anchored where it is.
void DynamicModel::update_friction_anchors(DynamicState& s,
                                           const CoupledKinematics& coupled) const {
  const Environment& env = system_.environment;
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineData& d = lines_[l];
    const int segs = d.segments;
    auto& anchors = s.friction_anchors[l];
    const std::array<int, 2> ends = line_end_points(d, l, s);
    const auto node = [&](int i) -> Vec3 {
      if (i > 0 && i < segs) return s.x.segment<3>(d.offset + 3 * (i - 1));
      const auto p = static_cast<std::size_t>(i == 0 ? ends[0] : ends[1]);
      if (coupled_index_[p] >= 0)
        return coupled.positions[static_cast<std::size_t>(coupled_index_[p])];
      if (free_offset_[p] >= 0) return s.x.segment<3>(free_offset_[p]);
      return system_.points[p].position;
    };
    const double k_full = env.seabed_stiffness * d.contact_diameter * d.segment_length;
    for (int i = 0; i <= segs; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3 r = node(i);
      const Vec3 n = env.seabed_normal_at(r.x(), r.y());
      const double pen = (env.seabed_height(r.x(), r.y()) - r.z()) * n.z();
      if (pen <= 0.0) {
        anchors[k] = r;
        continue;
      }
      const double scale = (i == 0 || i == segs) ? 0.5 : 1.0;
      const double kt = k_full * scale, normal_force = kt * pen;
      Vec3 q = node(std::min(i + 1, segs)) - node(std::max(i - 1, 0));
      q -= q.dot(n) * n;
      const double qn = q.norm();
      q = qn > 1e-9 ? Vec3(q / qn) : Vec3::Zero();
      Vec3 disp = r - anchors[k];
      disp -= disp.dot(n) * n;
      const Vec3 da = disp.dot(q) * q, dt = disp - da;
      const auto relaxed = [&](const Vec3& part, double mu) -> Vec3 {
        if (mu <= 0.0) return Vec3::Zero();  // no friction this way: the anchor follows
        const double spring = kt * part.norm();
        if (spring <= env.friction_static_ratio * mu * normal_force) return part;  // sticking
        return part * (mu * normal_force / spring);  // slid: kinetic level
      };
      anchors[k] = r - (relaxed(da, env.friction_axial) + relaxed(dt, env.friction_transverse));
    }
  }
}

void DynamicModel::check_finite(const DynamicState& s) const {
  constexpr double kLimit =
      1e12;  // |coordinate| or |velocity| beyond this is an explosion, not a motion
  // The common case in one vectorised pass: a sum of squares below kLimit^2 has every entry finite
  // and below kLimit (a NaN or an infinity fails the comparison). Above it, the loop below looks
  // at every entry, and throws only for one that is not finite or not below kLimit.
  if (s.x.squaredNorm() < kLimit * kLimit) return;
  for (Eigen::Index k = 0; k < s.x.size(); ++k) {
    if (std::isfinite(s.x[k]) && std::abs(s.x[k]) < kLimit) continue;
    // Locate the entry: a line node or a free point.
    std::string where;
    for (std::size_t l = 0; l < lines_.size() && where.empty(); ++l) {
      const auto n = lines_[l].segments;
      const Eigen::Index rel = k - lines_[l].offset;
      if (rel >= 0 && rel < 6 * (n - 1)) {
        const auto node = (rel % (3 * (n - 1))) / 3 + 1;
        where = fmt::format("line {} node {}", system_.lines[l].id, node);
      }
    }
    for (std::size_t i = 0; i < system_.points.size() && where.empty(); ++i) {
      if (free_offset_[i] >= 0 && k >= free_offset_[i] && k < free_offset_[i] + 6) {
        where = fmt::format("point {}", system_.points[i].id);
      }
    }
    if (where.empty() && rigid_) where = rigid_->describe_state(k);
    for (std::size_t f = 0; f < system_.failures.size() && where.empty(); ++f) {
      const Eigen::Index off = free_offset_[system_.points.size() + f];
      if (k >= off && k < off + 6)
        where = fmt::format("the free end of failure {}", system_.failures[f].id);
    }
    std::string term;
    const double dt_stable = stable_step_estimate(&term);
    throw SolverError(fmt::format(
        "the state became {} at {} at t = {:.6g} s; the mooring step {:.6g} s exceeds the "
        "largest stable step {:.3g} s (limited by {}): reduce DynamicsOptions::time_step",
        std::isfinite(s.x[k]) ? "unbounded" : "non-finite", where, s.time, mooring_step_, dt_stable,
        term));
  }
}

void DynamicModel::step(DynamicState& state, const CoupledKinematics& next,
                        double dt_coupling) const {
  if (next.positions.size() != coupled_points_.size() ||
      next.velocities.size() != coupled_points_.size()) {
    throw InputError(fmt::format("coupled kinematics for {} points given, the system has {}",
                                 next.positions.size(), coupled_points_.size()));
  }
  for (std::size_t k = 0; k < next.positions.size(); ++k) {
    if (!next.positions[k].allFinite() || !next.velocities[k].allFinite()) {
      throw InputError(fmt::format("coupled point {}: non-finite position or velocity at t = {}",
                                   system_.points[static_cast<std::size_t>(coupled_points_[k])].id,
                                   state.time + dt_coupling));
    }
  }
  if (!next.rigid.empty()) check_rigid(next, state.time + dt_coupling);
  check_external_forces(state);
  integrate(state, next, dt_coupling, dt_coupling, 1.0);
  detail::DynamicWorkspace& space = detail::workspace(*this, state);
  if (space.outputs_current) {
    space.outputs_current = false;  // GenAlpha with alpha_f = 0 left them at the step's end
  } else {
    // The outputs at the step's end; recorded (DynamicWorkspace::evaluated) so that the next
    // explicit step takes its first stage from it and a calc_output at these inputs does not
    // evaluate again.
    evaluate(state);
  }
  // SYROPE segments remember their largest mean tension (rope.cpp); the forces do not change.
  if (has_syrope_) detail::update_syrope_maxima(lines_, state);
  // Line failures at the step's end (failure.cpp): the detached ends' forces change.
  if (!system_.failures.empty() && apply_failures(state)) evaluate(state);
}

detail::SplineEnds DynamicModel::spline_ends(const LineData& d,
                                             const CoupledKinematics& coupled) const {
  const auto tangent = [&](const LineEnd& e, int point) -> Vec3 {
    const int ci = coupled_index_[static_cast<std::size_t>(point)];
    if (ci >= 0 && static_cast<std::size_t>(ci) < coupled.orientations.size())
      return coupled.orientations[static_cast<std::size_t>(ci)] * e.direction;
    return e.direction;
  };
  detail::SplineEnds ends;
  ends.clamped_a = d.end_a.condition == EndCondition::Clamped;
  ends.clamped_b = d.end_b.condition == EndCondition::Clamped;
  if (ends.clamped_a) ends.tangent_a = tangent(d.end_a, d.anchor);
  if (ends.clamped_b) ends.tangent_b = tangent(d.end_b, d.fairlead);
  return ends;
}

InitialConditionSummary DynamicModel::initialize(DynamicState& s, double dt_coupling) const {
  switch (options_.initial_condition) {
    case InitialCondition::Catenary:
      return {};
    case InitialCondition::DynamicRelaxation:
      return relax(s, dt_coupling);
    case InitialCondition::Static: {
      const double t0 = s.time;
      const DynamicState start = s;
      const LumpedMassStaticsSummary st = solve_static(s);
      InitialConditionSummary sum;
      if (st.converged()) {
        sum.status = st.status;
        sum.iterations = st.iterations;
        sum.residual = st.residual;
        sum.message =
            fmt::format("static equilibrium in {} Newton iterations (force residual {:.3g} N)",
                        st.iterations, st.residual);
        s.time = 0.0;
        evaluate(s);
        return sum;
      }
      s = start;
      s.time = t0;
      sum = relax(s, dt_coupling);
      sum.message = fmt::format("{}; then {}", st.message, sum.message);
      return sum;
    }
  }
  return {};
}

namespace {
/// Dynamic relaxation has settled after this many checks in a row (dtIC apart) whose end tensions
/// changed by less than threshIC: one calm check may fall on a turning point of an oscillation.
constexpr int kCalmChecks = 2;
/// TmaxIC counts as reached within this time (s): the sum of the dtIC chunks rounds.
constexpr double kRelaxTimeRoundOff = 1e-9;
/// The smallest end tension a relative change is taken of (N): a slack end's tension is 0.
constexpr double kRelaxTensionFloor = 1e-9;
}  // namespace

InitialConditionSummary DynamicModel::relax(DynamicState& s, double dt_coupling) const {
  InitialConditionSummary sum;
  check_external_forces(s);
  if (options_.ic_max_time <= 0.0) return sum;
  (void)substep(dt_coupling);  // the coupling step checked before anything moves
  sum.relaxed = true;
  CoupledKinematics held = s.coupled;
  for (auto& v : held.velocities)
    v.setZero();
  for (RigidMotion& m : held.rigid) {  // coupled bodies and rods held too, at rest
    m.velocity.setZero();
    m.angular_velocity.setZero();
    m.acceleration.setZero();
  }
  s.coupled = held;
  // Tensions at both ends of every line, compared between checks dtIC apart.
  const auto end_tensions = [&] {
    std::vector<double> t;
    for (const auto& f : s.results().node_forces) {
      t.push_back(f.front().norm());
      t.push_back(f.back().norm());
    }
    return t;
  };
  detail::DynamicWorkspace& space = detail::workspace(*this, s);
  // No VIV lift while relaxing (the lift would keep the line from settling); cleared on every way
  // out.
  // Nor waves (currents stay), as MoorDyn documents for its IC generation.
  struct VivOff {
    bool& flag;
    ~VivOff() { flag = false; }
  } viv_off{space.viv_off}, waves_off{space.waves_off};
  space.viv_off = true;
  space.waves_off = true;
  s.wave_tracks.clear();  // nor their velocity in GenAlpha's Jacobian
  derivative(s.time, s.x, s.coupled, space.k4, s, options_.ic_drag_scale);
  std::vector<double> previous = end_tensions();
  int calm_checks = 0;
  while (sum.simulated_time < options_.ic_max_time - kRelaxTimeRoundOff) {
    const double chunk =
        std::min(options_.ic_check_interval, options_.ic_max_time - sum.simulated_time);
    integrate(s, held, chunk, dt_coupling, options_.ic_drag_scale);
    sum.simulated_time += chunk;
    derivative(s.time, s.x, s.coupled, space.k4, s, options_.ic_drag_scale);
    const std::vector<double> now = end_tensions();
    double change = 0.0;
    for (std::size_t k = 0; k < now.size(); ++k) {
      change =
          std::max(change, std::abs(now[k] - previous[k]) / std::max(now[k], kRelaxTensionFloor));
    }
    previous = now;
    ++sum.iterations;
    sum.residual = change;
    calm_checks = change < options_.ic_threshold ? calm_checks + 1 : 0;
    if (calm_checks >= kCalmChecks) {
      sum.status = SolverStatus::Converged;
      break;
    }
  }
  if (!sum.converged()) sum.status = SolverStatus::MaxIterations;
  sum.message = sum.converged()
                    ? fmt::format("relaxed in {:.4g} s", sum.simulated_time)
                    : fmt::format(
                          "relaxation stopped at DynamicsOptions::ic_max_time = {:.4g} s before "
                          "settling to DynamicsOptions::ic_threshold",
                          options_.ic_max_time);
  // Start the simulation at rest at t = 0.
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineData& d = lines_[l];
    s.x.segment(d.offset + 3 * (d.segments - 1), 3 * (d.segments - 1)).setZero();
  }
  for (const Eigen::Index off : free_offset_) {
    if (off >= 0) s.x.segment<3>(off + 3).setZero();
  }
  if (rigid_) rigid_->at_rest(s.x);   // the free and pinned bodies and rods too
  for (const LineData& d : lines_) {  // the lift starts in phase 0 with the run
    if (d.viv_offset >= 0) s.x.segment(d.viv_offset, d.segments - 1).setZero();
  }
  space.viv_off = false;
  space.waves_off = false;
  s.wave_tracks.clear();  // sampled anew where the relaxed nodes are
  s.time = 0.0;
  evaluate(s);
  return sum;
}

// The largest explicit step the quadratic drag allows at the state's velocities. Drag D |u| u on a
// node of mass m damps at the rate 2 D |u| / m along u, and the step must keep h times that rate
// within the real stability interval of the scheme (2 for RK2, 2.785 for RK4). Per line, the node
// mass is taken with the smaller added mass and D with the larger of the normal (Cd d l) and
// tangential (CdAx pi d l) drag areas; |u| is bounded by the fastest interior node's speed plus the
// fastest current. A free point carries its own mass, added mass and CdA plus half a segment of
// each line it joins. The rates per unit speed are the constructor's (drag_rates_).
double DynamicModel::drag_step_limit(const DynamicState& s, double drag_scale) const {
  double rate = 0.0;  // the largest 2 D |u| / m
  for (const DragRate& r : drag_rates_) {
    double v2 = 0.0;
    for (Eigen::Index i = 0; i < r.nodes; ++i)
      v2 = std::max(v2, s.x.segment<3>(r.velocity + 3 * i).squaredNorm());
    rate = std::max(rate, r.per_speed * (std::sqrt(v2) + max_current_));
  }
  rate *= drag_scale;
  const double interval = options_.scheme == TimeScheme::RK4 ? 2.785 : 2.0;
  return rate > 0.0 ? interval / rate : std::numeric_limits<double>::infinity();
}

double DynamicModel::stable_step_estimate(std::string* limiting_term) const {
  const Environment& env = system_.environment;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineData& d = lines_[l];
    const double area = std::numbers::pi * d.diameter * d.diameter / 4.0;
    const double l0 = d.segment_length;
    // Axial: the highest mode of a chain of springs EA/l0 and dampers b/l0 between nodes: m x'' +
    // 4c x' + 4k x = 0.
    const double m_axial =
        d.mass_per_length * l0 + env.water_density * area * l0 * d.added_mass_axial;
    double ea = d.ea;
    if (!d.tension_curve.empty()) {
      for (std::size_t k = 1; k < d.tension_curve.size(); ++k) {
        const auto& a = d.tension_curve[k - 1];
        const auto& b = d.tension_curve[k];
        ea = std::max(ea, (b.tension - a.tension) / (b.strain - a.strain));
      }
    }
    ea = std::max(ea, d.ea_dynamic);  // a viscoelastic line's dynamic spring is the stiffer one
    if (d.syrope_offset >= 0) {
      // A SYROPE line's fast spring at the OWC's largest tension, with its dashpot BA_D.
      ea = std::max(ea, d.syrope.alpha + d.syrope.beta * d.syrope.original_curve.back().tension);
    }
    const double axial_damping = d.syrope_offset >= 0 ? d.damping_dynamic : d.damping;
    double h_axial = stable_step(m_axial, 4.0 * axial_damping / l0, 4.0 * ea / l0, options_.scheme);
    if (d.syrope_offset >= 0) {
      // The mean tension relaxes at the rate EA_D^2 / ((EA_D - K) (BA_s + BA_D)) (theory (S7)),
      // largest with the steepest static curve K and the stiffest fast spring.
      double rate = 0.0;
      for (std::size_t k = 1; k < d.tension_curve.size(); ++k) {
        const auto& a = d.tension_curve[k - 1];
        const auto& b = d.tension_curve[k];
        const double ea_d = d.syrope.alpha + d.syrope.beta * a.tension;
        const double slope =
            std::min((b.tension - a.tension) / (b.strain - a.strain), 0.999 * ea_d);
        rate = std::max(rate, ea_d * ea_d / ((ea_d - slope) * (d.damping + d.damping_dynamic)));
      }
      if (rate > 0.0)
        h_axial = std::min(h_axial, (options_.scheme == TimeScheme::RK4 ? 2.785 : 2.0) / rate);
    }
    if (d.viscoelastic_offset >= 0) {
      // The static spring's strain relaxes as e1' = -e1 / tau, tau = (BA + BA_D) / (EA_1 + EA_D)
      // (EA_D at its smallest, EA_1 at its largest): an explicit step must stay below 2 tau (RK2)
      // or 2.785 tau (RK4).
      const double ea_1 = d.ea_dynamic * d.ea / (d.ea_dynamic - d.ea);
      const double tau = (d.damping + d.damping_dynamic) / (ea_1 + d.ea_dynamic);
      h_axial = std::min(h_axial, (options_.scheme == TimeScheme::RK4 ? 2.785 : 2.0) * tau);
    }
    // Seabed: the contact spring and damper on one node, transverse mass with added mass.
    const double m_normal =
        d.mass_per_length * l0 + env.water_density * area * l0 * d.added_mass_normal;
    const double h_seabed =
        stable_step(m_normal, env.seabed_damping * d.contact_diameter * l0,
                    env.seabed_stiffness * d.contact_diameter * l0, options_.scheme);
    // Bending: the highest mode of the discrete beam, the zig-zag r_i = (-1)^i e, whose spline
    // curvature 12 e / l0^2 (three times the finite-difference value) gives a nodal stiffness of
    // 48 EI / l0^3 (docs/theory.md, "Bending stiffness").
    const double h_bending =
        d.bending_stiffness > 0.0
            ? stable_step(m_normal, 0.0, 48.0 * d.bending_stiffness / (l0 * l0 * l0),
                          options_.scheme)
            : std::numeric_limits<double>::infinity();
    const int id = system_.lines[l].id;
    if (h_bending < best) {
      best = h_bending;
      if (limiting_term) *limiting_term = fmt::format("the bending stiffness of line {}", id);
    }
    if (h_axial < best) {
      best = h_axial;
      if (limiting_term)
        *limiting_term = fmt::format("the axial stiffness and damping of line {}", id);
    }
    if (h_seabed < best) {
      best = h_seabed;
      if (limiting_term)
        *limiting_term = fmt::format("the seabed stiffness and damping under line {}", id);
    }
  }
  return best;
}

std::vector<LineStretch> DynamicModel::line_stretch(const DynamicState& state) const {
  std::vector<LineStretch> out;
  line_stretch(state, out);
  return out;
}

void DynamicModel::line_stretch(const DynamicState& state, std::vector<LineStretch>& out) const {
  const DynamicResults& res = state.results();
  const Environment& env = system_.environment;
  // A flat seabed (the common case) is one comparison: -depth + 0 x + 0 y is -depth, bitwise.
  const bool flat = !env.seabed_grid && env.seabed_gradient.x() == 0.0 &&
                    env.seabed_gradient.y() == 0.0 && env.depth != 0.0;
  const double flat_height = -env.depth;
  const std::size_t nl = std::min(lines_.size(), res.node_positions.size());
  out.resize(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    const double segment_length = lines_[l].segment_length;
    const std::vector<Vec3>& r = res.node_positions[l];
    // Accumulated in locals (the stores into `out` would otherwise be reloaded after each one). The
    // largest strain is that of the longest segment (length / l0 - 1 rises with the length, also
    // in floating point), so a segment costs one division less.
    double stretched = 0.0, longest = 0.0, seabed = 0.0, tension = 0.0;
    const Vec3* node = r.data();
    const std::size_t n = r.size();
    const auto segments = [&](const auto& on_seabed) {
      bool seabed_before = n > 0 && on_seabed(node[0]);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        const double dx = node[k + 1].x() - node[k].x(), dy = node[k + 1].y() - node[k].y(),
                     dz = node[k + 1].z() - node[k].z();
        const double length = std::sqrt(dx * dx + dy * dy + dz * dz);  // Eigen's norm(), bitwise
        // A slack segment, shorter than its unstretched length, is folded between its nodes.
        stretched += std::max(length, segment_length);
        longest = std::max(longest, length);
        const bool seabed_after = on_seabed(node[k + 1]);
        if (seabed_before && seabed_after) seabed += segment_length;
        seabed_before = seabed_after;
      }
    };
    if (flat) {
      segments([flat_height](const Vec3& p) { return p.z() <= flat_height; });
    } else {
      segments([&env](const Vec3& p) { return p.z() <= env.seabed_height(p.x(), p.y()); });
    }
    const double strain = n > 1 ? std::max(0.0, longest / segment_length - 1.0) : 0.0;
    if (l < res.segment_tensions.size()) {
      for (const double t : res.segment_tensions[l])
        tension = std::max(tension, t);
    }
    LineStretch& s = out[l];
    s.id = system_.lines[l].id;
    s.unstretched_length = system_.lines[l].unstretched_length;
    s.stretched_length = stretched;
    s.max_strain = strain;
    s.max_tension = tension;
    s.seabed_length = seabed;
    s.breaking_load =
        system_.line_types[static_cast<std::size_t>(system_.lines[l].type)].breaking_load;
  }
}

double DynamicModel::channel_value(const DynamicState& s, const OutputChannel& c) const {
  const DynamicResults& res = s.results();
  const auto component = [&](const Vec3& v, ChannelQuantity base, ChannelQuantity q) {
    return v[static_cast<int>(q) - static_cast<int>(base)];
  };
  const auto pick = [&](const Vec3& r, const Vec3& v, const Vec3& a, const Vec3& f,
                        double tension) {
    switch (c.quantity) {
      case ChannelQuantity::PositionX:
      case ChannelQuantity::PositionY:
      case ChannelQuantity::PositionZ:
        return component(r, ChannelQuantity::PositionX, c.quantity);
      case ChannelQuantity::VelocityX:
      case ChannelQuantity::VelocityY:
      case ChannelQuantity::VelocityZ:
        return component(v, ChannelQuantity::VelocityX, c.quantity);
      case ChannelQuantity::AccelerationX:
      case ChannelQuantity::AccelerationY:
      case ChannelQuantity::AccelerationZ:
        return component(a, ChannelQuantity::AccelerationX, c.quantity);
      case ChannelQuantity::ForceX:
      case ChannelQuantity::ForceY:
      case ChannelQuantity::ForceZ:
        return component(f, ChannelQuantity::ForceX, c.quantity);
      case ChannelQuantity::Tension:
        return tension;
      case ChannelQuantity::BendingMoment:
        break;  // line nodes only, below
      case ChannelQuantity::RotationX:
      case ChannelQuantity::RotationY:
      case ChannelQuantity::RotationZ:
      case ChannelQuantity::AngularVelocityX:
      case ChannelQuantity::AngularVelocityY:
      case ChannelQuantity::AngularVelocityZ:
      case ChannelQuantity::MomentX:
      case ChannelQuantity::MomentY:
      case ChannelQuantity::MomentZ:
      case ChannelQuantity::Submerged:
      case ChannelQuantity::Detached:
        break;  // bodies and rods only (body.cpp), failures below
    }
    return 0.0;
  };
  if (c.object == ChannelObject::Failure) {  // the line ends it has detached (state.failures)
    std::size_t f = 0;
    while (f < system_.failures.size() && system_.failures[f].id != c.id)
      ++f;
    if (f == system_.failures.size())
      throw InputError(c.source, fmt::format("channel {}: no failure {}", c.name, c.id));
    return static_cast<double>(
        std::count_if(s.failures.begin(), s.failures.end(),
                      [f](const FailureEvent& e) { return e.failure == static_cast<int>(f); }));
  }
  if (c.object == ChannelObject::Body || c.object == ChannelObject::Rod ||
      c.object == ChannelObject::RodNode) {
    if (!rigid_)
      throw InputError(c.source,
                       fmt::format("channel {}: the system has no bodies or rods", c.name));
    return rigid_->channel_value(res, c);
  }
  if (c.object == ChannelObject::Point) {
    const int i = system_.point_index(c.id);
    if (i < 0) throw InputError(c.source, fmt::format("channel {}: no point {}", c.name, c.id));
    const auto k = static_cast<std::size_t>(i);
    return pick(res.point_positions[k], res.point_velocities[k], res.point_accelerations[k],
                res.point_forces[k], res.point_forces[k].norm());
  }
  std::size_t l = 0;
  while (l < system_.lines.size() && system_.lines[l].id != c.id)
    ++l;
  if (l == system_.lines.size())
    throw InputError(c.source, fmt::format("channel {}: no line {}", c.name, c.id));
  const int n = lines_[l].segments;
  const int node = c.node < 0 ? n : c.node;
  if (node > n) {
    throw InputError(c.source,
                     fmt::format("channel {}: line {} has nodes 0 to {}", c.name, c.id, n));
  }
  const auto k = static_cast<std::size_t>(node);
  if (c.quantity == ChannelQuantity::BendingMoment) return res.node_moments[l][k].norm();
  const auto& r = res.node_positions[l];
  double tension;
  if (node == 0 || node == n) {
    tension = res.node_forces[l][k].norm();  // net force on the end node
  } else {
    // Average of the (tension + damping) vectors of the two segments meeting at the node.
    const Vec3 qa = (r[k] - r[k - 1]).normalized(), qb = (r[k + 1] - r[k]).normalized();
    tension =
        (0.5 * (res.segment_tensions[l][k - 1] * qa + res.segment_tensions[l][k] * qb)).norm();
  }
  return pick(r[k], res.node_velocities[l][k], res.node_accelerations[l][k], res.node_forces[l][k],
              tension);
}

}  // namespace moorsim
