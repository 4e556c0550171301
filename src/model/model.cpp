#include "moorsim/model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace moorsim {
namespace {

// Throws unless `value` is finite and satisfies the predicate; names the item and the value.
template <typename Pred>
void require(const SourceLocation& where, const std::string& item, const char* name, double value,
             Pred ok, const char* constraint) {
  if (!std::isfinite(value) || !ok(value)) {
    throw InputError(where,
                     fmt::format("{}: {} must be {}, got {}", item, name, constraint, value));
  }
}

bool positive(double v) {
  return v > 0.0;
}
bool non_negative(double v) {
  return v >= 0.0;
}
bool any_finite(double) {
  return true;
}

}  // namespace

namespace {
// Index of the cell [t[i], t[i+1]] holding v (clamped) and the fraction within it.
std::pair<std::size_t, double> locate(const std::vector<double>& t, double v) {
  if (v <= t.front()) return {0, 0.0};
  if (v >= t.back()) return {t.size() - 2, 1.0};
  const auto it = std::upper_bound(t.begin(), t.end(), v);
  const auto i = static_cast<std::size_t>(it - t.begin()) - 1;
  return {i, (v - t[i]) / (t[i + 1] - t[i])};
}
}  // namespace

double SeabedGrid::height(double px, double py) const {
  const auto [i, fx] = locate(x, px);
  const auto [j, fy] = locate(y, py);
  const std::size_t ny = y.size();
  const double z00 = z[i * ny + j], z10 = z[(i + 1) * ny + j], z01 = z[i * ny + j + 1],
               z11 = z[(i + 1) * ny + j + 1];
  return (1 - fx) * (1 - fy) * z00 + fx * (1 - fy) * z10 + (1 - fx) * fy * z01 + fx * fy * z11;
}

Eigen::Vector2d SeabedGrid::gradient(double px, double py) const {
  const auto [i, fx] = locate(x, px);
  const auto [j, fy] = locate(y, py);
  const std::size_t ny = y.size();
  const double z00 = z[i * ny + j], z10 = z[(i + 1) * ny + j], z01 = z[i * ny + j + 1],
               z11 = z[(i + 1) * ny + j + 1];
  const bool inside_x = px > x.front() && px<x.back(), inside_y = py> y.front() && py < y.back();
  const double gx =
      inside_x ? ((1 - fy) * (z10 - z00) + fy * (z11 - z01)) / (x[i + 1] - x[i]) : 0.0;
  const double gy =
      inside_y ? ((1 - fx) * (z01 - z00) + fx * (z11 - z10)) / (y[j + 1] - y[j]) : 0.0;
  return {gx, gy};
}

void Environment::validate() const {
  const SourceLocation none;
  require(none, "environment", "gravity", gravity, positive, "positive and finite");
  require(none, "environment", "water_density", water_density, non_negative,
          "non-negative and finite");
  require(none, "environment", "depth", depth, positive, "positive and finite");
  require(none, "environment", "seabed_stiffness", seabed_stiffness, non_negative,
          "non-negative and finite");
  require(none, "environment", "seabed_damping", seabed_damping, non_negative,
          "non-negative and finite");
  // The current profile is set through the C++ API only (no deck row reads it): a NaN velocity
  // would otherwise reach the drag forces and surface as a "diverged" state.
  for (std::size_t k = 0; k < current.size(); ++k) {
    const auto& [z, velocity] = current[k];
    if (!std::isfinite(z) || !velocity.allFinite()) {
      throw InputError(fmt::format(
          "environment: current sample {} (z = {} m, velocity ({}, {}, {}) m/s) is not finite", k,
          z, velocity.x(), velocity.y(), velocity.z()));
    }
    if (k > 0 && z < current[k - 1].first) {
      throw InputError(fmt::format(
          "environment: current sample heights must ascend, got z = {} m after z = {} m", z,
          current[k - 1].first));
    }
  }
  if (seabed_grid) {
    const SeabedGrid& g = *seabed_grid;
    const auto ascending = [](const std::vector<double>& t) {
      if (t.size() < 2) return false;
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (!std::isfinite(t[k]) || (k > 0 && !(t[k] > t[k - 1]))) return false;
      }
      return true;
    };
    if (!ascending(g.x) || !ascending(g.y) || g.z.size() != g.x.size() * g.y.size()) {
      throw InputError(
          "environment: the seabed grid needs at least 2 finite, strictly ascending ticks per axis "
          "and one height per node");
    }
    for (const double z : g.z) {
      if (!std::isfinite(z))
        throw InputError("environment: the seabed grid has a non-finite height");
    }
  }
}

double LineType::submerged_weight_per_length(const Environment& env) const {
  const double area = std::numbers::pi * diameter * diameter / 4.0;
  return (mass_per_length - env.water_density * area) * env.gravity;
}

namespace {
// The SYROPE model's figures (docs/theory.md, Section 22).
void validate_syrope(const LineType& t, const std::string& item) {
  const SyropeModel& m = t.syrope;
  const auto fail = [&](const std::string& what) {
    throw InputError(t.source, fmt::format("{}: SYROPE: {}", item, what));
  };
  const auto& c = m.original_curve;
  if (c.size() < 2)
    fail(fmt::format("the original working curve needs 2 points, got {}", c.size()));
  if (c.front().tension != 0.0) {
    fail(fmt::format("the original working curve must start at zero tension, got {} N",
                     c.front().tension));
  }
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (!(c[k].strain > c[k - 1].strain) || !(c[k].tension > c[k - 1].tension) ||
        !std::isfinite(c[k].strain) || !std::isfinite(c[k].tension)) {
      fail(
          fmt::format("the original working curve's strain and tension must increase strictly "
                      "(point {}: {}, {} N)",
                      k + 1, c[k].strain, c[k].tension));
    }
    // The slow spring's compliance 1/K_owc - 1/(alpha + beta T) must stay positive.
    const double slope = (c[k].tension - c[k - 1].tension) / (c[k].strain - c[k - 1].strain);
    if (!(slope < m.alpha + m.beta * c[k - 1].tension)) {
      fail(
          fmt::format("the original working curve's slope {} N between points {} and {} must be "
                      "below the dynamic stiffness alpha + beta T = {} N there",
                      slope, k, k + 1, m.alpha + m.beta * c[k - 1].tension));
    }
  }
  if (!(m.alpha > 0.0) || !std::isfinite(m.alpha))
    fail(fmt::format("alpha must be positive, got {}", m.alpha));
  if (!(m.beta >= 0.0) || !std::isfinite(m.beta))
    fail(fmt::format("beta must be non-negative, got {}", m.beta));
  if (!(m.k1 >= 0.0) || !std::isfinite(m.k1))
    fail(fmt::format("k1 must be non-negative, got {}", m.k1));
  if (m.shape != WorkingCurveShape::Linear && !(m.k1 < 1.0)) {
    fail(
        fmt::format("k1 of a quadratic or exponential working curve is a share of the strain "
                    "range, below 1, got {}",
                    m.k1));
  }
  if (m.shape == WorkingCurveShape::Quadratic && !(m.k2 >= -1.0 && m.k2 <= 1.0))
    fail(fmt::format("k2 of a quadratic working curve must be in [-1, 1], got {}", m.k2));
  if (m.shape == WorkingCurveShape::Exponential && (!std::isfinite(m.k2) || m.k2 == 0.0))
    fail(fmt::format("k2 of an exponential working curve must be non-zero, got {}", m.k2));
  if (!(t.internal_damping >= 0.0) || !(t.dynamic_damping >= 0.0) ||
      !(t.internal_damping + t.dynamic_damping > 0.0)) {
    fail(fmt::format("the dampings BA_s|BA_D must be non-negative with a positive sum, got {}|{}",
                     t.internal_damping, t.dynamic_damping));
  }
  if (!t.tension_curve.empty() || t.dynamic_axial_stiffness != 0.0 ||
      t.dynamic_stiffness_slope != 0.0) {
    fail("a SYROPE line cannot also have a tension-strain curve or the static-dynamic model");
  }
}
}  // namespace

void LineType::validate() const {
  const std::string item = fmt::format("line type '{}'", name);
  if (name.empty()) throw InputError(source, "line type without a name");
  require(source, item, "diameter", diameter, non_negative, "non-negative and finite");
  require(source, item, "mass per length", mass_per_length, non_negative,
          "non-negative and finite");
  require(source, item, "axial stiffness EA", axial_stiffness, positive, "positive and finite");
  require(source, item, "seabed friction coefficient", seabed_friction, non_negative,
          "non-negative and finite");
  require(source, item, "internal damping", internal_damping, any_finite, "finite");
  require(source, item, "added-mass coefficient Ca", added_mass_normal, non_negative,
          "non-negative and finite");
  require(source, item, "axial added-mass coefficient CaAx", added_mass_axial, non_negative,
          "non-negative and finite");
  require(source, item, "drag coefficient Cd", drag_normal, any_finite, "finite");
  require(source, item, "axial drag coefficient CdAx", drag_axial, any_finite, "finite");
  require(source, item, "bending stiffness EI", bending_stiffness, non_negative,
          "non-negative and finite");
  require(source, item, "dynamic stiffness EA_D", dynamic_axial_stiffness, non_negative,
          "non-negative and finite");
  require(source, item, "dynamic stiffness slope", dynamic_stiffness_slope, non_negative,
          "non-negative and finite");
  require(source, item, "dynamic damping BA_D", dynamic_damping, non_negative,
          "non-negative and finite");
  if (viscoelastic()) {
    // The static spring EA_1 = EA_D EA / (EA_D - EA) in series with the dynamic one: EA_D must
    // exceed EA; the two dashpots together must damp (the static spring's stretch rate divides by
    // their sum).
    if (!(dynamic_axial_stiffness > axial_stiffness)) {
      throw InputError(source, fmt::format("{}: dynamic stiffness EA_D must exceed the static "
                                           "stiffness EA {}, got {}",
                                           item, axial_stiffness, dynamic_axial_stiffness));
    }
    if (internal_damping == 0.0 && dynamic_damping == 0.0) {
      throw InputError(source, fmt::format("{}: a viscoelastic line needs damping (BA or BA_D "
                                           "positive, or BA a negative damping ratio)",
                                           item));
    }
    if (!tension_curve.empty()) {
      throw InputError(source, fmt::format("{}: a viscoelastic line cannot also have a "
                                           "tension-strain curve",
                                           item));
    }
  } else if (is_syrope()) {
    validate_syrope(*this, item);
  } else if (syrope.k1 != 0.0 || syrope.k2 != 0.0 || syrope.alpha != 0.0 || syrope.beta != 0.0 ||
             syrope.shape != WorkingCurveShape::Linear) {
    throw InputError(source,
                     fmt::format("{}: SYROPE parameters without an original working curve", item));
  } else if (dynamic_stiffness_slope != 0.0 || dynamic_damping != 0.0) {
    throw InputError(source, fmt::format("{}: a dynamic stiffness slope or dynamic damping needs a "
                                         "dynamic stiffness EA_D",
                                         item));
  }
  // VIV (docs/theory.md, "Vortex-induced vibration"): the shedding frequency (cF + dF sin theta)
  // U / D must stay positive for any phase difference theta, so 0 <= dF < cF.
  require(source, item, "lift coefficient Cl", lift_coefficient, non_negative,
          "non-negative and finite");
  require(source, item, "VIV frequency centre cF", viv_frequency_center, positive,
          "positive and finite");
  require(source, item, "VIV frequency range dF", viv_frequency_range, non_negative,
          "non-negative and finite");
  if (lift_coefficient > 0.0 && !(diameter > 0.0)) {
    throw InputError(source, fmt::format("{}: a VIV lift coefficient Cl needs a positive diameter "
                                         "(the lift and the shedding frequency scale with it)",
                                         item));
  }
  if (!(viv_frequency_range < viv_frequency_center)) {
    throw InputError(source, fmt::format("{}: the VIV frequency range dF must be below its centre "
                                         "cF {} (the shedding frequency (cF +- dF) U / D must stay "
                                         "positive), got {}",
                                         item, viv_frequency_center, viv_frequency_range));
  }
  for (std::size_t k = 0; k < damping_curve.size(); ++k) {
    const DampingRatePoint& p = damping_curve[k];
    if (!std::isfinite(p.strain_rate) || !std::isfinite(p.force) ||
        (k > 0 && !(p.strain_rate > damping_curve[k - 1].strain_rate))) {
      throw InputError(source, fmt::format("{}: damping table point {}: strain rates must be "
                                           "finite and strictly increasing, forces finite "
                                           "(got {} 1/s, {} N)",
                                           item, k + 1, p.strain_rate, p.force));
    }
  }
  if (!damping_curve.empty() && (viscoelastic() || is_syrope())) {
    throw InputError(source, fmt::format("{}: a damping table cannot be combined with the "
                                         "viscoelastic or SYROPE model (their BA is two values)",
                                         item));
  }
  require(source, item, "minimum breaking load MBL", breaking_load, non_negative,
          "non-negative and finite");
  require(source, item, "nominal diameter", nominal_diameter, non_negative,
          "non-negative and finite");
}

double LineStretch::tension_over_mbl() const {
  return breaking_load > 0.0 ? max_tension / breaking_load
                             : std::numeric_limits<double>::quiet_NaN();
}

double LineStretch::safety_factor() const {
  if (!(breaking_load > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return max_tension > 0.0 ? breaking_load / max_tension : std::numeric_limits<double>::infinity();
}

Eigen::Vector3d Point::applied_force(const Environment& env) const {
  Eigen::Vector3d f = external_force;
  f.z() += (env.water_density * volume - mass) * env.gravity;
  return f;
}

void Point::validate() const {
  const std::string item = fmt::format("point {}", id);
  for (int k = 0; k < 3; ++k) {
    require(source, item, "position coordinate", position[k], any_finite, "finite");
    require(source, item, "external force component", external_force[k], any_finite, "finite");
  }
  require(source, item, "mass", mass, non_negative, "non-negative and finite");
  require(source, item, "volume", volume, non_negative, "non-negative and finite");
}

void Body::validate() const {
  const std::string item = fmt::format("body {}", id);
  for (int k = 0; k < 3; ++k) {
    require(source, item, "position coordinate", position[k], any_finite, "finite");
    require(source, item, "centre of gravity coordinate", center_of_gravity[k], any_finite,
            "finite");
    require(source, item, "added-mass coefficient", added_mass[k], non_negative,
            "non-negative and finite");
  }
  require(source, item, "mass", mass, non_negative, "non-negative and finite");
  require(source, item, "volume", volume, non_negative, "non-negative and finite");
  for (int k = 0; k < 6; ++k)
    require(source, item, "drag area CdA", drag_area[k], non_negative, "non-negative and finite");
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      require(source, item, "inertia component", inertia(r, c), any_finite, "finite");
    require(source, item, "inertia", inertia(r, r), non_negative, "non-negative and finite");
  }
  if (!orientation.allFinite() || !(orientation.transpose() * orientation).isIdentity(1e-9)) {
    throw InputError(source, fmt::format("{}: the orientation must be a rotation matrix", item));
  }
}

void RodType::validate() const {
  const std::string item = fmt::format("rod type '{}'", name);
  require(source, item, "Diam", diameter, positive, "positive and finite");
  require(source, item, "Mass/m", mass_per_length, non_negative, "non-negative and finite");
  require(source, item, "Cd", drag_normal, non_negative, "non-negative and finite");
  require(source, item, "Ca", added_mass_normal, non_negative, "non-negative and finite");
  require(source, item, "CdEnd", drag_end, non_negative, "non-negative and finite");
  require(source, item, "CaEnd", added_mass_end, non_negative, "non-negative and finite");
}

void Rod::validate() const {
  const std::string item = fmt::format("rod {}", id);
  for (int k = 0; k < 3; ++k) {
    require(source, item, "end A coordinate", end_a[k], any_finite, "finite");
    require(source, item, "end B coordinate", end_b[k], any_finite, "finite");
  }
  if (!((end_b - end_a).norm() > 0.0)) {
    throw InputError(source, fmt::format("{}: zero length (end A and end B coincide at ({}, {}, "
                                         "{}))",
                                         item, end_a.x(), end_a.y(), end_a.z()));
  }
  if (segments < 1 || segments > 10000) {
    throw InputError(source, fmt::format("{}: number of segments must be between 1 and 10000, got "
                                         "{}",
                                         item, segments));
  }
}

void Line::validate() const {
  const std::string item = fmt::format("line {}", id);
  require(source, item, "unstretched length", unstretched_length, positive, "positive and finite");
  require(source, item, "SYROPE initial maximum tension Tmax0", syrope_max_tension, non_negative,
          "non-negative and finite");
  require(source, item, "SYROPE initial mean tension Tmean0", syrope_mean_tension, non_negative,
          "non-negative and finite");
  if (segments < 1 || segments > 100000) {
    throw InputError(
        source,
        fmt::format("{}: number of segments must be between 1 and 100000, got {}", item, segments));
  }
  for (const LineEnd* e : {&end_a, &end_b}) {
    if (e->condition != EndCondition::Clamped) continue;
    const double n = e->direction.norm();
    if (!e->direction.allFinite() || !(n > 1e-12)) {
      throw InputError(e->source.line > 0 ? e->source : source,
                       fmt::format("{}: a clamped end needs a finite, non-zero direction", item));
    }
  }
}

namespace {
void validate_rigid_objects(const System& s);
}  // namespace

namespace detail {
void validate_failures(const System& s);  // failure.cpp
}  // namespace detail

void System::validate() const {
  environment.validate();
  for (const auto& t : line_types)
    t.validate();
  for (std::size_t i = 0; i < line_types.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (line_types[i].name == line_types[j].name) {
        throw InputError(line_types[i].source,
                         fmt::format("line type '{}' defined twice (first at {})",
                                     line_types[i].name, line_types[j].source.str()));
      }
    }
  }
  if (!(environment.friction_transverse >= 0.0) || !(environment.friction_axial >= 0.0) ||
      !std::isfinite(environment.friction_transverse) ||
      !std::isfinite(environment.friction_axial) || !(environment.friction_static_ratio >= 1.0) ||
      !std::isfinite(environment.friction_static_ratio)) {
    throw InputError(
        "environment: friction coefficients must be >= 0 and the static/kinetic ratio >= 1");
  }
  if (!environment.seabed_gradient.allFinite() || environment.seabed_gradient.norm() >= 10.0) {
    throw InputError("environment: the seabed gradient must be finite and below 10 (84 degrees)");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    p.validate();
    for (std::size_t j = 0; j < i; ++j) {
      if (points[j].id == p.id) {
        throw InputError(p.source, fmt::format("point {} defined twice (first at {})", p.id,
                                               points[j].source.str()));
      }
    }
    // A fixed point, or a vessel point with the vessel at its reference position, below the seabed
    // is a mistake; allow round-off.
    const double local_seabed = environment.seabed_height(p.position.x(), p.position.y());
    if (p.body >= 0 && p.body >= static_cast<int>(bodies.size())) {
      throw InputError(p.source, fmt::format("point {}: body index {} out of range", p.id, p.body));
    }
    if (p.rod >= 0 && p.rod >= static_cast<int>(rods.size())) {
      throw InputError(p.source, fmt::format("point {}: rod index {} out of range", p.id, p.rod));
    }
    if (p.rod_end_b && p.rod < 0) {
      throw InputError(p.source,
                       fmt::format("point {}: rod_end_b is set but the point is on no rod", p.id));
    }
    if (p.attached() && p.kind != PointKind::Fixed) {
      throw InputError(
          p.source,
          fmt::format("point {}: a point on a body or rod end must be of kind Fixed", p.id));
    }
    if (p.kind != PointKind::Free && !p.attached() &&
        p.position.z() < local_seabed - 1e-6 * environment.depth) {
      throw InputError(p.source, fmt::format("point {}: z = {} m lies below the seabed at z = {} m",
                                             p.id, p.position.z(), local_seabed));
    }
  }
  validate_rigid_objects(*this);
  std::vector<int> attached(points.size(), 0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& l = lines[i];
    l.validate();
    for (std::size_t j = 0; j < i; ++j) {
      if (lines[j].id == l.id) {
        throw InputError(l.source, fmt::format("line {} defined twice (first at {})", l.id,
                                               lines[j].source.str()));
      }
    }
    if (l.type < 0 || l.type >= static_cast<int>(line_types.size())) {
      throw InputError(l.source,
                       fmt::format("line {}: line type index {} out of range", l.id, l.type));
    }
    if ((l.syrope_max_tension != 0.0 || l.syrope_mean_tension != 0.0) &&
        !line_types[static_cast<std::size_t>(l.type)].is_syrope()) {
      throw InputError(l.source, fmt::format("line {}: a SYROPE initial condition (Tmax0, Tmean0) "
                                             "needs a SYROPE line type",
                                             l.id));
    }
    const int n = static_cast<int>(points.size());
    if (l.anchor < 0 || l.anchor >= n || l.fairlead < 0 || l.fairlead >= n) {
      throw InputError(l.source, fmt::format("line {}: end point index out of range", l.id));
    }
    if (l.anchor == l.fairlead) {
      throw InputError(l.source,
                       fmt::format("line {}: both ends are point {}", l.id, points[l.anchor].id));
    }
    const Point& a = points[l.anchor];
    const Point& b = points[l.fairlead];
    if (a.kind == b.kind && a.kind != PointKind::Free && !a.attached() && !b.attached() &&
        (a.position - b.position).norm() < 1e-9) {
      throw InputError(l.source,
                       fmt::format("line {}: its end points {} and {} coincide", l.id, a.id, b.id));
    }
    ++attached[l.anchor];
    ++attached[l.fairlead];
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].kind == PointKind::Free && attached[i] == 0) {
      throw InputError(points[i].source,
                       fmt::format("point {}: free point attached to no line", points[i].id));
    }
  }
  detail::validate_failures(*this);
}

namespace {
void validate_rigid_objects(const System& s) {
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    s.bodies[i].validate();
    for (std::size_t j = 0; j < i; ++j) {
      if (s.bodies[j].id == s.bodies[i].id) {
        throw InputError(s.bodies[i].source, fmt::format("body {} defined twice (first at {})",
                                                         s.bodies[i].id, s.bodies[j].source.str()));
      }
    }
  }
  for (std::size_t i = 0; i < s.rod_types.size(); ++i) {
    s.rod_types[i].validate();
    for (std::size_t j = 0; j < i; ++j) {
      if (s.rod_types[j].name == s.rod_types[i].name) {
        throw InputError(s.rod_types[i].source,
                         fmt::format("rod type '{}' defined twice (first at {})",
                                     s.rod_types[i].name, s.rod_types[j].source.str()));
      }
    }
  }
  for (std::size_t i = 0; i < s.rods.size(); ++i) {
    const Rod& r = s.rods[i];
    r.validate();
    for (std::size_t j = 0; j < i; ++j) {
      if (s.rods[j].id == r.id) {
        throw InputError(r.source, fmt::format("rod {} defined twice (first at {})", r.id,
                                               s.rods[j].source.str()));
      }
    }
    if (r.type < 0 || r.type >= static_cast<int>(s.rod_types.size())) {
      throw InputError(r.source,
                       fmt::format("rod {}: rod type index {} out of range", r.id, r.type));
    }
    const bool on_body = r.kind == RodKind::Body || r.kind == RodKind::BodyPinned;
    if (on_body != (r.body >= 0) || r.body >= static_cast<int>(s.bodies.size())) {
      throw InputError(
          r.source, fmt::format("rod {}: body index {} does not fit its attachment", r.id, r.body));
    }
  }
  for (const BodyLoad& l : s.body_loads) {
    if (l.body < 0 || l.body >= static_cast<int>(s.bodies.size())) {
      throw InputError(l.source, fmt::format("external load: body index {} out of range", l.body));
    }
    if (!l.force.allFinite() || !l.linear_damping.allFinite() || !l.quadratic_damping.allFinite() ||
        (l.linear_damping.array() < 0.0).any() || (l.quadratic_damping.array() < 0.0).any()) {
      throw InputError(l.source, "external load: force must be finite and damping non-negative");
    }
  }
}

}  // namespace

int System::count(PointKind kind) const {
  int n = 0;
  for (const auto& p : points)
    n += p.kind == kind ? 1 : 0;
  return n;
}

int System::point_index(int id) const {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> line_type_warnings(const System& system,
                                            const PlausibilityLimits& limits) {
  std::vector<std::string> warnings;
  for (const LineType& type : system.line_types) {
    const double area = std::numbers::pi * type.diameter * type.diameter / 4.0;
    if (!(area > 0.0)) continue;
    const double density = type.mass_per_length / area;
    if (density > limits.max_line_density) {
      const std::string where = type.source.file.empty() ? "" : type.source.str() + ": ";
      warnings.push_back(fmt::format(
          "{}line type '{}': mass per length {:.4g} kg/m over a diameter of {:.4g} m is a "
          "density of {:.3g} kg/m^3, above {:.3g} (steel 7850, chain by its nominal diameter "
          "about 25000): is the mass given in t/m instead of kg/m?",
          where, type.name, type.mass_per_length, type.diameter, density, limits.max_line_density));
    }
  }
  return warnings;
}

std::vector<std::string> plausibility_warnings(const System& system,
                                               const std::vector<LineStretch>& lines,
                                               const std::string& context,
                                               const PlausibilityLimits& limits) {
  std::vector<std::string> warnings;
  const std::string prefix = context.empty() ? std::string() : context + ": ";
  for (const LineStretch& figures : lines) {
    const auto line = std::find_if(system.lines.begin(), system.lines.end(),
                                   [&](const Line& l) { return l.id == figures.id; });
    if (line == system.lines.end()) continue;
    const LineType& type = system.line_types[static_cast<std::size_t>(line->type)];
    if (type.tension_curve.empty() && !line->linear_spring &&
        figures.max_strain > limits.max_strain) {
      warnings.push_back(fmt::format(
          "{}line {}: largest strain {:.3g} % (stretched to {:.6g} m from {:.6g} m, tension "
          "{:.4g} N, EA {:.4g} N), above {:.3g} %: is EA given in kN instead of N, or the line "
          "too short for its span?",
          prefix, figures.id, 100.0 * figures.max_strain, figures.stretched_length,
          figures.unstretched_length, figures.max_tension, type.axial_stiffness,
          100.0 * limits.max_strain));
    }
    if (figures.unstretched_length > 0.0 &&
        figures.seabed_length > limits.max_seabed_share * figures.unstretched_length) {
      warnings.push_back(fmt::format(
          "{}line {}: {:.6g} m of its {:.6g} m rest on the seabed ({:.3g} %, above {:.3g} %): "
          "is the line much longer than its span needs, its weight too large or EA too small?",
          prefix, figures.id, figures.seabed_length, figures.unstretched_length,
          100.0 * figures.seabed_length / figures.unstretched_length,
          100.0 * limits.max_seabed_share));
    }
  }
  return warnings;
}

}  // namespace moorsim
