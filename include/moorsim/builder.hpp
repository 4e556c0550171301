// moorsim: building and editing a System in code, without deck text.
//
// The model structs of moorsim/model.hpp are plain data and may be filled directly; SystemBuilder
// adds what a design study wants on top of them: identifiers assigned in order, references by
// handle instead of by index, each item checked when it is added (so an error points at the call
// that made it), and build(), which validates the whole system with messages naming the item and
// the setting ("line 2 (point 1 to point 4): unstretched length must be positive and finite, got
// -5"). Starting a builder from an existing System edits it: change a line's length or move an
// anchor, build() again and re-solve (moorsim/statics.hpp, moorsim/dynamics.hpp). Units are SI.
//
//   SystemBuilder b;
//   b.set_depth(320.0);
//   const auto chain = b.add_line_type("chain", 0.09, 77.7066, 384.243e6);
//   const auto anchor = b.add_point(PointKind::Fixed, {853.87, 0.0, -320.0});
//   const auto fairlead = b.add_point(PointKind::Vessel, {5.2, 0.0, -70.0});
//   b.add_line(chain, anchor, fairlead, 902.2);
//   const System system = b.build();
#pragma once

#include <Eigen/Core>
#include <string>

#include "moorsim/model.hpp"

namespace moorsim {

/// A line type of a SystemBuilder: its index in System::line_types.
struct LineTypeHandle {
  int index = -1;
};
/// A point of a SystemBuilder: its index in System::points.
struct PointHandle {
  int index = -1;
};
/// A line of a SystemBuilder: its index in System::lines.
struct LineHandle {
  int index = -1;
};

/// Builds or edits a System item by item. Every add_* checks the item it adds (its own values with
/// the item's validate(), its handles against the items added so far) and throws InputError naming
/// the item and the setting; build() runs System::validate() for what depends on the whole system
/// (the depth, ends below the seabed, free points attached to no line, coincident ends).
class SystemBuilder {
 public:
  /// An empty system (water depth 0: set it before build()).
  SystemBuilder() = default;
  /// Starts from `system` to edit it: its items keep their indices and identifiers, so the handles
  /// of line_type(), point() and line() by name or identifier refer to them.
  explicit SystemBuilder(System system);

  /// Water depth, m (the seabed is the plane z = -depth).
  SystemBuilder& set_depth(double depth);
  /// Gravitational acceleration, m/s^2.
  SystemBuilder& set_gravity(double gravity);
  /// Water density, kg/m^3.
  SystemBuilder& set_water_density(double water_density);
  /// The whole environment (seabed stiffness and damping, friction, current, slope, grid).
  Environment& environment() { return system_.environment; }

  /// Adds a line type given in full. Throws InputError for a bad value or a name already used.
  LineTypeHandle add_line_type(LineType type);
  /// Adds a line type from the values the statics need; the hydrodynamic coefficients are 0 until
  /// set through line_type(handle).
  LineTypeHandle add_line_type(std::string name, double diameter, double mass_per_length,
                               double axial_stiffness);

  /// Adds a point given in full. Point::id 0 means the next free identifier (one above the largest
  /// so far); another identifier must be positive and unused. Throws InputError for a bad value.
  PointHandle add_point(Point point);
  /// Adds a point of `kind` at `position` (world frame for fixed points, vessel frame for vessel
  /// points, the initial guess for free points), m, with no mass, volume or force.
  PointHandle add_point(PointKind kind, const Eigen::Vector3d& position);

  /// Adds a line given in full: Line::type, anchor and fairlead are indices (the handles'),
  /// Line::id 0 means the next free identifier. Throws InputError for a bad value or index.
  LineHandle add_line(Line line);
  /// Adds a line of `type` from `anchor` (end A) to `fairlead` (end B) with `unstretched_length` m
  /// and `segments` lumped-mass segments (the dynamic model's; the catenary statics ignore them).
  LineHandle add_line(LineTypeHandle type, PointHandle anchor, PointHandle fairlead,
                      double unstretched_length, int segments = 20);

  /// The handle of the line type named `name`. Throws InputError when there is none.
  LineTypeHandle line_type_named(const std::string& name) const;
  /// The handle of the point with identifier `id`. Throws InputError when there is none.
  PointHandle point_with_id(int id) const;
  /// The handle of the line with identifier `id`. Throws InputError when there is none.
  LineHandle line_with_id(int id) const;

  /// The line type behind a handle, to set its other fields or edit it (checked by build()).
  /// Throws InputError for a handle out of range; so do point() and line().
  LineType& line_type(LineTypeHandle handle);
  /// The point behind a handle (see line_type()).
  Point& point(PointHandle handle);
  /// The line behind a handle (see line_type()).
  Line& line(LineHandle handle);

  /// Sets a line's unstretched length, m, checked at once.
  SystemBuilder& set_line_length(LineHandle handle, double unstretched_length);
  /// Moves a point (the frame of its kind, see PointKind), m, checked at once.
  SystemBuilder& set_point_position(PointHandle handle, const Eigen::Vector3d& position);

  /// The system as built so far, not validated.
  const System& system() const { return system_; }
  /// A validated copy of the system. Throws InputError naming the item and the setting; a line is
  /// named with its ends, "line 2 (point 1 to point 4)".
  System build() const;

 private:
  System system_;
};

}  // namespace moorsim
