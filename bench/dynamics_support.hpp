// The OC3-Hywind lumped-mass case of the benchmarks: ../shared/validation/oc3-hywind/lines.txt
// (coefficients below), fairleads moved in surge x = x0 + 5 sin(2 pi t / 20), dtC 0.01 s, dtM 0.002
// s, RK2.
#pragma once

#include <cmath>
#include <numbers>

#include "moorsim/dynamics.hpp"
#include "support/systems.hpp"

namespace moorsim::bench {

inline System oc3_lumped_mass(int segments) {
  System s = testing::oc3();
  LineType& t = s.line_types[0];
  t.internal_damping = -0.8;
  t.drag_normal = 1.6;
  t.added_mass_normal = 1.0;
  t.drag_axial = 0.1;
  t.added_mass_axial = 0.0;
  t.seabed_friction = 0.0;
  s.environment.seabed_stiffness = 3.0e6;
  s.environment.seabed_damping = 3.0e5;
  for (Line& l : s.lines)
    l.segments = segments;
  return s;
}

inline DynamicsOptions oc3_options() {
  DynamicsOptions o;
  o.time_step = 0.002;
  o.scheme = TimeScheme::RK2;
  return o;
}

inline Pose oc3_surge(double t) {
  Pose p;
  p.translation.x() = 5.0 * std::sin(2.0 * std::numbers::pi * t / 20.0);
  return p;
}

// Coupled kinematics at time t (positions and the analytic velocity of the surge motion).
inline CoupledKinematics oc3_surge_kinematics(const DynamicModel& model, double t) {
  CoupledKinematics k = model.vessel_kinematics(oc3_surge(t));
  const double v =
      5.0 * 2.0 * std::numbers::pi / 20.0 * std::cos(2.0 * std::numbers::pi * t / 20.0);
  for (auto& vel : k.velocities)
    vel = Eigen::Vector3d(v, 0.0, 0.0);
  return k;
}

}  // namespace moorsim::bench
