// Test helper: mooring systems built in code (the OC3-Hywind and OC4-DeepCwind decks of
// ../shared/validation/map, and a two-segment variant of OC3), so solver tests do not depend on the
// deck readers, and the taut line of the closed-form frequency checks.
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "moorsim/model.hpp"

namespace moorsim::testing {

struct RadialLine {
  double anchor_radius, anchor_z, fairlead_radius, fairlead_z, length;
};

// Three identical lines at 0, 120 and 240 degrees (MAP's `repeat 240 120`, exact rotation).
inline System three_line_system(const LineType& type, double depth, const RadialLine& geometry,
                                double first_angle_rad = 0.0) {
  System s;
  s.environment.depth = depth;
  s.line_types.push_back(type);
  for (int k = 0; k < 3; ++k) {
    const double a = first_angle_rad + k * 2.0 * std::numbers::pi / 3.0;
    Point anchor;
    anchor.id = 2 * k + 1;
    anchor.kind = PointKind::Fixed;
    anchor.position = {geometry.anchor_radius * std::cos(a), geometry.anchor_radius * std::sin(a),
                       geometry.anchor_z};
    Point fair;
    fair.id = 2 * k + 2;
    fair.kind = PointKind::Vessel;
    fair.position = {geometry.fairlead_radius * std::cos(a), geometry.fairlead_radius * std::sin(a),
                     geometry.fairlead_z};
    s.points.push_back(anchor);
    s.points.push_back(fair);
    Line l;
    l.id = k + 1;
    l.type = 0;
    l.unstretched_length = geometry.length;
    l.anchor = 2 * k;
    l.fairlead = 2 * k + 1;
    s.lines.push_back(l);
  }
  return s;
}

inline System oc3() {
  LineType t;
  t.name = "Material";
  t.diameter = 0.09;
  t.mass_per_length = 77.7066;
  t.axial_stiffness = 384.243e6;
  t.seabed_friction = 0.001;
  return three_line_system(t, 320.0, {853.87, -320.0, 5.2, -70.0, 902.2});
}

// OC3 with the hydrodynamic coefficients of ../shared/validation/oc3-hywind/lines.txt and
// `segments` per line (the dynamic model's OC3).
inline System oc3_dynamic(int segments) {
  System s = oc3();
  LineType& t = s.line_types[0];
  t.internal_damping = -0.8;
  t.drag_normal = 1.6;
  t.added_mass_normal = 1.0;
  t.drag_axial = 0.1;
  t.added_mass_axial = 0.0;
  t.seabed_friction = 0.0;
  for (Line& l : s.lines)
    l.segments = segments;
  return s;
}

inline System oc4() {
  LineType t;
  t.name = "Material";
  t.diameter = 0.0766;
  t.mass_per_length = 113.35;
  t.axial_stiffness = 7.536e8;
  t.seabed_friction = 1.0;
  // The deck gives Cartesian coordinates (418.8, 725.383) and (20.434, 35.393): keep them exactly.
  System s = three_line_system(t, 200.0, {0, -200.0, 0, -14.0, 835.35});
  const Eigen::Vector2d anchor(418.8, 725.383), fair(20.434, 35.393);
  for (int k = 0; k < 3; ++k) {
    // MAP's repeat 240 120: line 2 is line 1 turned +120 degrees, line 3 turned +240 degrees.
    const double a = k * 2.0 * std::numbers::pi / 3.0;
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(a).toRotationMatrix();
    s.points[2 * k].position.head<2>() = r * anchor;
    s.points[2 * k + 1].position.head<2>() = r * fair;
  }
  return s;
}

// OC3 with every line split into two halves joined by a free point (mass kg, displaced volume m^3),
// the free point starting on the chord halfway between anchor and fairlead.
inline System oc3_two_segment(double mass = 0.0, double volume = 0.0) {
  const System one = oc3();
  System s = one;
  s.lines.clear();
  for (int k = 0; k < 3; ++k) {
    Point mid;
    mid.id = 7 + k;
    mid.kind = PointKind::Free;
    mid.mass = mass;
    mid.volume = volume;
    mid.position = 0.5 * (one.points[2 * k].position + one.points[2 * k + 1].position);
    s.points.push_back(mid);
    Line lower = one.lines[k], upper = one.lines[k];
    lower.id = 2 * k + 1;
    upper.id = 2 * k + 2;
    lower.unstretched_length = upper.unstretched_length = 0.5 * one.lines[k].unstretched_length;
    lower.fairlead = 6 + k;
    upper.anchor = 6 + k;
    s.lines.push_back(lower);
    s.lines.push_back(upper);
  }
  return s;
}

// A line between two fixed points 100 m down at one height. By default stretched by 1% without
// gravity (1e-12 m/s^2: no sag and no buoyancy), in vacuum: the taut line of the paper's eq. 1 and
// 2; in water with added mass, or slack under gravity, with other values.
struct TautLine {
  double length = 100.0;  // unstretched, m
  double span = 101.0;    // distance between the fixed ends, m
  double ea = 1.0e7;      // N
  double mass = 10.0;     // kg/m
  double diameter = 0.05;
  double ca = 0.0, ca_axial = 0.0;  // added-mass coefficients, normal and axial
  double density = 0.0;             // water density, kg/m^3 (0: vacuum)
  double gravity = 1e-12;           // m/s^2
  int segments = 40;

  double area() const { return std::numbers::pi * diameter * diameter / 4.0; }
  // Mass per unstretched length moving across and along the line (structure + added mass).
  double transverse_mass() const { return mass + density * area() * ca; }
  double axial_mass() const { return mass + density * area() * ca_axial; }
};

// A single line of `type` (line type 0) from fixed point 1 at `a` (its end A) to fixed point 2 at
// `b` (its end B), of unstretched length `length` in `segments`, in water `depth` deep (the
// environment's other settings at their defaults).
inline System fixed_line_system(const LineType& type, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b, double length, int segments,
                                double depth) {
  System s;
  s.environment.depth = depth;
  s.line_types.push_back(type);
  Point pa, pb;
  pa.id = 1;
  pa.kind = PointKind::Fixed;
  pa.position = a;
  pb.id = 2;
  pb.kind = PointKind::Fixed;
  pb.position = b;
  s.points = {pa, pb};
  Line l;
  l.id = 1;
  l.type = 0;
  l.anchor = 0;
  l.fairlead = 1;
  l.unstretched_length = length;
  l.segments = segments;
  s.lines.push_back(l);
  return s;
}

inline System taut_line_system(const TautLine& t) {
  LineType type;
  type.name = "taut";
  type.diameter = t.diameter;
  type.mass_per_length = t.mass;
  type.axial_stiffness = t.ea;
  type.added_mass_normal = t.ca;
  type.added_mass_axial = t.ca_axial;
  System s = fixed_line_system(type, {0.0, 0.0, -100.0}, {t.span, 0.0, -100.0}, t.length,
                               t.segments, 1000.0);
  s.environment.gravity = t.gravity;
  s.environment.water_density = t.density;
  return s;
}

// A chain hanging from a fixed point: 100 m of 0.1 m chain, 100 kg/m, EA 1e10 N (issue 16's deck),
// the top at (0, 0, -10) in 500 m of water (density 0: in air), the bottom end a free point of no
// mass at `bottom` (by default straight below, at the chain's length).
struct HangingChain {
  double length = 100.0;
  double ea = 1e10;
  double mass = 100.0;
  double diameter = 0.1;
  double density = 1025.0;
  double depth = 500.0;
  Eigen::Vector3d top{0.0, 0.0, -10.0};
  Eigen::Vector3d bottom{0.0, 0.0, -110.0};
  int segments = 100;

  // Wet weight per length, N/m.
  double weight(double gravity) const {
    return (mass - density * std::numbers::pi * diameter * diameter / 4.0) * gravity;
  }
};

inline System hanging_chain_system(const HangingChain& c) {
  System s;
  s.environment.depth = c.depth;
  s.environment.water_density = c.density;
  LineType type;
  type.name = "chain";
  type.diameter = c.diameter;
  type.mass_per_length = c.mass;
  type.axial_stiffness = c.ea;
  s.line_types.push_back(type);
  Point top, bottom;
  top.id = 1;
  top.position = c.top;
  bottom.id = 2;
  bottom.kind = PointKind::Free;
  bottom.position = c.bottom;
  s.points = {top, bottom};
  Line l;
  l.id = 1;
  l.anchor = 0;
  l.fairlead = 1;
  l.unstretched_length = c.length;
  l.segments = c.segments;
  s.lines.push_back(l);
  return s;
}

// The sloped-seabed catenary of ../shared/validation/README.md: 80 m of chain (w = 100 N/m in
// water, EA 1e12 N) from (0, 0, -100) on a seabed rising 10 degrees toward +x to (60, 0, -60),
// N = 100.
inline System sloped_seabed_system() {
  const double slope = 10.0 * std::numbers::pi / 180.0;
  const Environment env;  // the default gravity and water density
  LineType t;
  t.name = "chain";
  t.diameter = 0.05;
  t.axial_stiffness = 1e12;
  const double area = std::numbers::pi * t.diameter * t.diameter / 4.0;
  t.mass_per_length = 100.0 / env.gravity + env.water_density * area;  // w = 100 N/m in water
  System s = fixed_line_system(t, {0.0, 0.0, -100.0}, {60.0, 0.0, -60.0}, 80.0, 100, 100.0);
  s.environment.seabed_gradient = {std::tan(slope), 0.0};  // rising toward +x, through (0, 0, -100)
  return s;
}

}  // namespace moorsim::testing
