// The fields of the model's types, listed once (STYLE.md convention 12): the one list that the
// module's canonical model description (checkpoints and the model identity) and its tests walk.
// Internal (not installed).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "moorsim/model.hpp"
#include "moorsim/waves.hpp"

namespace moorsim::detail {

/// FieldList<T>::visit(v, item) calls the visitor v once for every field of T, in declaration
/// order, with item const or not (a mutable item gives the visitor mutable fields):
/// - v.field(name, value) for a value: double, int, bool, Eigen::Vector2d, Eigen::Vector3d or
///   std::vector<double>;
/// - v.choice(name, value, names) for an enum, with the names of its values indexed by value;
/// - v.object(name, item) for a struct with its own FieldList;
/// - v.list(name, items) for a std::vector of such structs;
/// - v.optional(name, pointer) for a std::shared_ptr<const T> to one (may be null);
/// - v.skip(name) for a field left out on purpose because it cannot change a trajectory (the
///   reason is commented at the call).
/// Every field appears, skipped ones included: the module test checks each list's length against
/// the struct's field count, so that a new field cannot be forgotten.
template <class T>
struct FieldList;

/// FieldList<T>::visit for a const or mutable T.
template <class V, class T>
void visit_fields(V& v, T& item) {
  FieldList<std::remove_const_t<T>>::visit(v, item);
}

/// A visitor base that tracks the path of each field, e.g. "lines[2].end_a.condition", and hands
/// the derived class (CRTP) value(path, v) for field(), value(path, v, names) for choice(),
/// count(path, items) for a list before its items and presence(path, pointer) for an optional
/// before its item (when set). skip() does nothing.
template <class Derived>
class FieldPath {
 public:
  template <class T>
  void field(std::string_view name, T& value) {
    derived().value(path(name), value);
  }
  template <class E>
  void choice(std::string_view name, E& value, std::span<const std::string_view> names) {
    derived().value(path(name), value, names);
  }
  template <class T>
  void object(std::string_view name, T& item) {
    const std::size_t mark = enter(name);
    visit_fields(derived(), item);
    prefix_.resize(mark);
  }
  template <class L>
  void list(std::string_view name, L& items) {
    derived().count(path(name), items);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::size_t mark = enter(name, i);
      visit_fields(derived(), items[i]);
      prefix_.resize(mark);
    }
  }
  template <class P>
  void optional(std::string_view name, P& pointer) {
    derived().presence(path(name), pointer);
    if (pointer) object(name, *pointer);
  }
  void skip(std::string_view) {}

 protected:
  /// The path of field `name` of the struct being visited.
  std::string path(std::string_view name) const {
    std::string p = prefix_;
    p += name;
    return p;
  }

 private:
  Derived& derived() { return static_cast<Derived&>(*this); }
  // Appends "name." or "name[i]." to the prefix; returns the prefix's length before.
  std::size_t enter(std::string_view name, std::size_t index = static_cast<std::size_t>(-1)) {
    const std::size_t mark = prefix_.size();
    prefix_ += name;
    if (index != static_cast<std::size_t>(-1)) {
      prefix_ += '[';
      prefix_ += std::to_string(index);
      prefix_ += ']';
    }
    prefix_ += '.';
    return mark;
  }
  std::string prefix_;
};

inline constexpr std::array<std::string_view, 3> kPointKindNames = {"Fixed", "Vessel", "Free"};
inline constexpr std::array<std::string_view, 2> kEndConditionNames = {"Pinned", "Clamped"};
inline constexpr std::array<std::string_view, 4> kBodyKindNames = {"Fixed", "Free", "Coupled",
                                                                   "Pinned"};
inline constexpr std::array<std::string_view, 7> kRodKindNames = {
    "Fixed", "Free", "Pinned", "Coupled", "CoupledPinned", "Body", "BodyPinned"};

template <>
struct FieldList<SeabedGrid> {
  template <class V, class T>
  static void visit(V& v, T& g) {
    v.field("x", g.x);
    v.field("y", g.y);
    v.field("z", g.z);
  }
};

/// A current sample of Environment::current: (height z, velocity).
template <>
struct FieldList<std::pair<double, Eigen::Vector3d>> {
  template <class V, class T>
  static void visit(V& v, T& sample) {
    v.field("z", sample.first);
    v.field("velocity", sample.second);
  }
};

inline constexpr std::array<std::string_view, 3> kWaveStretchingNames = {"Vertical", "Wheeler",
                                                                         "None"};

/// A wave component of a SeaState.
template <>
struct FieldList<WaveComponent> {
  template <class V, class T>
  static void visit(V& v, T& c) {
    v.field("amplitude", c.amplitude);
    v.field("omega", c.omega);
    v.field("k", c.k);
    v.field("direction", c.direction);
    v.field("phase", c.phase);
  }
};

/// A sea state (immutable: only read): what the line nodes feel of it, its components, stretching
/// and time grid (the options that made the components are in them).
template <>
struct FieldList<SeaState> {
  template <class V, class T>
  static void visit(V& v, T& s) {
    v.list("components", s.components_);
    v.choice("stretching", s.options_.stretching, kWaveStretchingNames);
    v.field("kinematics_step", s.kinematics_step_);
  }
};

template <>
struct FieldList<Environment> {
  template <class V, class T>
  static void visit(V& v, T& e) {
    v.field("gravity", e.gravity);
    v.field("water_density", e.water_density);
    v.field("depth", e.depth);
    v.field("seabed_stiffness", e.seabed_stiffness);
    v.field("seabed_damping", e.seabed_damping);
    v.list("current", e.current);
    v.field("seabed_gradient", e.seabed_gradient);
    v.field("friction_transverse", e.friction_transverse);
    v.field("friction_axial", e.friction_axial);
    v.field("friction_static_ratio", e.friction_static_ratio);
    v.optional("seabed_grid", e.seabed_grid);
    v.optional("waves", e.waves);
  }
};

template <>
struct FieldList<TensionStrainPoint> {
  template <class V, class T>
  static void visit(V& v, T& p) {
    v.field("strain", p.strain);
    v.field("tension", p.tension);
  }
};

inline constexpr std::array<std::string_view, 3> kWorkingCurveShapeNames = {"Linear", "Quadratic",
                                                                            "Exponential"};

template <>
struct FieldList<DampingRatePoint> {
  template <class V, class T>
  static void visit(V& v, T& p) {
    v.field("strain_rate", p.strain_rate);
    v.field("force", p.force);
  }
};

template <>
struct FieldList<SyropeModel> {
  template <class V, class T>
  static void visit(V& v, T& m) {
    v.list("original_curve", m.original_curve);
    v.choice("shape", m.shape, kWorkingCurveShapeNames);
    v.field("k1", m.k1);
    v.field("k2", m.k2);
    v.field("alpha", m.alpha);
    v.field("beta", m.beta);
  }
};

template <>
struct FieldList<LineType> {
  template <class V, class T>
  static void visit(V& v, T& t) {
    v.skip("name");  // lines refer to their type by index; the name only labels it
    v.field("diameter", t.diameter);
    v.field("mass_per_length", t.mass_per_length);
    v.field("axial_stiffness", t.axial_stiffness);
    v.field("seabed_friction", t.seabed_friction);
    v.field("internal_damping", t.internal_damping);
    v.field("added_mass_normal", t.added_mass_normal);
    v.field("added_mass_axial", t.added_mass_axial);
    v.field("drag_normal", t.drag_normal);
    v.field("drag_axial", t.drag_axial);
    v.field("bending_stiffness", t.bending_stiffness);
    v.list("tension_curve", t.tension_curve);
    v.field("dynamic_axial_stiffness", t.dynamic_axial_stiffness);
    v.field("dynamic_stiffness_slope", t.dynamic_stiffness_slope);
    v.field("dynamic_damping", t.dynamic_damping);
    v.field("lift_coefficient", t.lift_coefficient);
    v.field("viv_frequency_center", t.viv_frequency_center);
    v.field("viv_frequency_range", t.viv_frequency_range);
    v.list("damping_curve", t.damping_curve);
    v.object("syrope", t.syrope);
    v.skip("breaking_load");     // reported against the tension, not part of the motion
    v.skip("material");          // the library's label of the figures above
    v.skip("nominal_diameter");  // as material
    v.skip("source");            // where the deck defined it, for messages
  }
};

template <>
struct FieldList<Point> {
  template <class V, class T>
  static void visit(V& v, T& p) {
    // The identifier does not change the motion but is what outputs, channels and messages call the
    // point: a renumbered model is kept apart.
    v.field("id", p.id);
    v.choice("kind", p.kind, kPointKindNames);
    v.field("position", p.position);
    v.field("mass", p.mass);
    v.field("volume", p.volume);
    v.field("external_force", p.external_force);
    v.field("drag_area", p.drag_area);
    v.field("added_mass", p.added_mass);
    v.field("body", p.body);
    v.field("rod", p.rod);
    v.field("rod_end_b", p.rod_end_b);
    v.skip("source");  // where the deck defined it, for messages
  }
};

template <>
struct FieldList<LineEnd> {
  template <class V, class T>
  static void visit(V& v, T& end) {
    v.choice("condition", end.condition, kEndConditionNames);
    v.field("direction", end.direction);
    v.skip("source");  // where the deck clamped it, for messages
  }
};

template <>
struct FieldList<Line> {
  template <class V, class T>
  static void visit(V& v, T& l) {
    v.field("id", l.id);  // as Point's id
    v.field("type", l.type);
    v.field("unstretched_length", l.unstretched_length);
    v.field("anchor", l.anchor);
    v.field("fairlead", l.fairlead);
    v.field("segments", l.segments);
    v.field("omit_contact", l.omit_contact);
    v.field("linear_spring", l.linear_spring);
    v.skip("output_flags");  // what MAP reports, not how the line moves
    v.skip("node_outputs");  // what MoorDyn writes per node, not how the line moves
    v.object("end_a", l.end_a);
    v.object("end_b", l.end_b);
    v.field("syrope_max_tension", l.syrope_max_tension);
    v.skip("syrope_mean_tension");  // the deck's statement; the state starts at rest regardless
    v.skip("source");               // where the deck defined it, for messages
  }
};

/// A line index of LineFailure::lines.
template <>
struct FieldList<int> {
  template <class V, class T>
  static void visit(V& v, T& index) {
    v.field("index", index);
  }
};

template <>
struct FieldList<LineFailure> {
  template <class V, class T>
  static void visit(V& v, T& f) {
    v.field("id", f.id);  // as Point's id
    v.field("point", f.point);
    v.list("lines", f.lines);
    v.field("time", f.time);
    v.field("tension", f.tension);
    v.skip("source");  // where the deck defined it, for messages
  }
};

template <>
struct FieldList<Body> {
  template <class V, class T>
  static void visit(V& v, T& b) {
    v.field("id", b.id);  // as Point's id
    v.choice("kind", b.kind, kBodyKindNames);
    v.field("position", b.position);
    v.field("orientation", b.orientation);
    v.field("mass", b.mass);
    v.field("center_of_gravity", b.center_of_gravity);
    v.field("inertia", b.inertia);
    v.field("volume", b.volume);
    v.field("drag_area", b.drag_area);
    v.field("added_mass", b.added_mass);
    v.skip("source");  // where the deck defined it, for messages
  }
};

template <>
struct FieldList<RodType> {
  template <class V, class T>
  static void visit(V& v, T& t) {
    v.skip("name");  // rods refer to their type by index; the name only labels it
    v.field("diameter", t.diameter);
    v.field("mass_per_length", t.mass_per_length);
    v.field("drag_normal", t.drag_normal);
    v.field("added_mass_normal", t.added_mass_normal);
    v.field("drag_end", t.drag_end);
    v.field("added_mass_end", t.added_mass_end);
    v.skip("source");  // where the deck defined it, for messages
  }
};

template <>
struct FieldList<Rod> {
  template <class V, class T>
  static void visit(V& v, T& r) {
    v.field("id", r.id);  // as Point's id
    v.field("type", r.type);
    v.choice("kind", r.kind, kRodKindNames);
    v.field("body", r.body);
    v.field("end_a", r.end_a);
    v.field("end_b", r.end_b);
    v.field("segments", r.segments);
    v.skip("node_outputs");  // what MoorDyn writes per node, not how the rod moves
    v.skip("source");        // where the deck defined it, for messages
  }
};

template <>
struct FieldList<BodyLoad> {
  template <class V, class T>
  static void visit(V& v, T& l) {
    v.field("body", l.body);
    v.field("body_frame", l.body_frame);
    v.field("force", l.force);
    v.field("linear_damping", l.linear_damping);
    v.field("quadratic_damping", l.quadratic_damping);
    v.skip("source");  // where the deck defined it, for messages
  }
};

template <>
struct FieldList<System> {
  template <class V, class T>
  static void visit(V& v, T& s) {
    v.object("environment", s.environment);
    v.list("line_types", s.line_types);
    v.list("points", s.points);
    v.list("lines", s.lines);
    v.list("bodies", s.bodies);
    v.list("rod_types", s.rod_types);
    v.list("rods", s.rods);
    v.list("body_loads", s.body_loads);
    v.list("failures", s.failures);
    v.skip("warnings");  // remarks from reading the deck
  }
};

}  // namespace moorsim::detail
