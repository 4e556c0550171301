#include "moorsim/builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>
#include <utility>

namespace moorsim {
namespace {

template <class T>
int next_id(const std::vector<T>& items) {
  int largest = 0;
  for (const T& item : items)
    largest = std::max(largest, item.id);
  return largest + 1;
}

template <class T>
void require_new_id(const std::vector<T>& items, int id, const char* what) {
  if (id <= 0) {
    throw InputError(
        fmt::format("{} {}: identifiers must be positive (0 assigns the next one)", what, id));
  }
  for (const T& item : items) {
    if (item.id == id) throw InputError(fmt::format("{} {} defined twice", what, id));
  }
}

template <class H>
std::size_t checked(H handle, std::size_t count, const char* what) {
  if (handle.index < 0 || static_cast<std::size_t>(handle.index) >= count) {
    throw InputError(
        fmt::format("{} handle {} out of range ({} defined)", what, handle.index, count));
  }
  return static_cast<std::size_t>(handle.index);
}

// Line::validate() with the line named by its ends: "line 2 (point 1 to point 4): ...". The ends
// are checked first, so that a bad index is reported as such.
void validate_line(const System& s, const Line& l) {
  const auto n = static_cast<int>(s.points.size());
  if (l.type < 0 || l.type >= static_cast<int>(s.line_types.size())) {
    throw InputError(l.source, fmt::format("line {}: line type index {} out of range ({} defined)",
                                           l.id, l.type, s.line_types.size()));
  }
  for (const auto& [index, end] :
       {std::pair{l.anchor, "anchor"}, std::pair{l.fairlead, "fairlead"}}) {
    if (index < 0 || index >= n) {
      throw InputError(l.source, fmt::format("line {}: {} point index {} out of range ({} defined)",
                                             l.id, end, index, n));
    }
  }
  const std::string label = fmt::format("line {} (point {} to point {})", l.id,
                                        s.points[static_cast<std::size_t>(l.anchor)].id,
                                        s.points[static_cast<std::size_t>(l.fairlead)].id);
  try {
    l.validate();
  } catch (const InputError& e) {
    const std::string prefix = fmt::format("line {}: ", l.id);
    const std::string& m = e.message();
    throw InputError(e.where(), m.starts_with(prefix) ? label + ": " + m.substr(prefix.size())
                                                      : label + ": " + m);
  }
}

}  // namespace

SystemBuilder::SystemBuilder(System system) : system_(std::move(system)) {}

SystemBuilder& SystemBuilder::set_depth(double depth) {
  system_.environment.depth = depth;
  return *this;
}

SystemBuilder& SystemBuilder::set_gravity(double gravity) {
  system_.environment.gravity = gravity;
  return *this;
}

SystemBuilder& SystemBuilder::set_water_density(double water_density) {
  system_.environment.water_density = water_density;
  return *this;
}

LineTypeHandle SystemBuilder::add_line_type(LineType type) {
  type.validate();
  for (const LineType& other : system_.line_types) {
    if (other.name == type.name)
      throw InputError(fmt::format("line type '{}' defined twice", type.name));
  }
  system_.line_types.push_back(std::move(type));
  return {static_cast<int>(system_.line_types.size()) - 1};
}

LineTypeHandle SystemBuilder::add_line_type(std::string name, double diameter,
                                            double mass_per_length, double axial_stiffness) {
  LineType t;
  t.name = std::move(name);
  t.diameter = diameter;
  t.mass_per_length = mass_per_length;
  t.axial_stiffness = axial_stiffness;
  return add_line_type(std::move(t));
}

PointHandle SystemBuilder::add_point(Point point) {
  if (point.id == 0) {
    point.id = next_id(system_.points);
  } else {
    require_new_id(system_.points, point.id, "point");
  }
  point.validate();
  system_.points.push_back(std::move(point));
  return {static_cast<int>(system_.points.size()) - 1};
}

PointHandle SystemBuilder::add_point(PointKind kind, const Eigen::Vector3d& position) {
  Point p;
  p.kind = kind;
  p.position = position;
  return add_point(std::move(p));
}

LineHandle SystemBuilder::add_line(Line line) {
  if (line.id == 0) {
    line.id = next_id(system_.lines);
  } else {
    require_new_id(system_.lines, line.id, "line");
  }
  validate_line(system_, line);
  if (line.anchor == line.fairlead) {
    throw InputError(fmt::format("line {}: both ends are point {}", line.id,
                                 system_.points[static_cast<std::size_t>(line.anchor)].id));
  }
  system_.lines.push_back(std::move(line));
  return {static_cast<int>(system_.lines.size()) - 1};
}

LineHandle SystemBuilder::add_line(LineTypeHandle type, PointHandle anchor, PointHandle fairlead,
                                   double unstretched_length, int segments) {
  Line l;
  l.type = static_cast<int>(checked(type, system_.line_types.size(), "line type"));
  l.anchor = static_cast<int>(checked(anchor, system_.points.size(), "point"));
  l.fairlead = static_cast<int>(checked(fairlead, system_.points.size(), "point"));
  l.unstretched_length = unstretched_length;
  l.segments = segments;
  return add_line(std::move(l));
}

LineTypeHandle SystemBuilder::line_type_named(const std::string& name) const {
  for (std::size_t i = 0; i < system_.line_types.size(); ++i) {
    if (system_.line_types[i].name == name) return {static_cast<int>(i)};
  }
  throw InputError(fmt::format("there is no line type '{}'", name));
}

PointHandle SystemBuilder::point_with_id(int id) const {
  const int i = system_.point_index(id);
  if (i < 0) throw InputError(fmt::format("there is no point {}", id));
  return {i};
}

LineHandle SystemBuilder::line_with_id(int id) const {
  for (std::size_t i = 0; i < system_.lines.size(); ++i) {
    if (system_.lines[i].id == id) return {static_cast<int>(i)};
  }
  throw InputError(fmt::format("there is no line {}", id));
}

LineType& SystemBuilder::line_type(LineTypeHandle handle) {
  return system_.line_types[checked(handle, system_.line_types.size(), "line type")];
}

Point& SystemBuilder::point(PointHandle handle) {
  return system_.points[checked(handle, system_.points.size(), "point")];
}

Line& SystemBuilder::line(LineHandle handle) {
  return system_.lines[checked(handle, system_.lines.size(), "line")];
}

SystemBuilder& SystemBuilder::set_line_length(LineHandle handle, double unstretched_length) {
  Line edited = line(handle);
  edited.unstretched_length = unstretched_length;
  validate_line(system_, edited);
  line(handle) = std::move(edited);
  return *this;
}

SystemBuilder& SystemBuilder::set_point_position(PointHandle handle,
                                                 const Eigen::Vector3d& position) {
  Point edited = point(handle);
  edited.position = position;
  edited.validate();
  point(handle) = std::move(edited);
  return *this;
}

System SystemBuilder::build() const {
  for (const Line& l : system_.lines)
    validate_line(system_, l);
  system_.validate();
  return system_;
}

}  // namespace moorsim
