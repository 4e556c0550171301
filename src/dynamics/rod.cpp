// Rod loads: weight, hydrostatics with the free surface cutting the rod, Morison drag and added
// mass per node, end effects and seabed contact (docs/theory.md, "Rods").
#include <cmath>
#include <numbers>

#include "body.hpp"
#include "workspace.hpp"

namespace moorsim::detail {

namespace {

// A cross-section of diameter d whose centre lies `z` above the still-water surface, tilted so
// that its lowest point lies d/2 |sin phi| below its centre: the submerged area and the height of
// its centroid (theory (R4)).
struct Section {
  double area = 0.0;
  double centroid_z = 0.0;
};

Section submerged_section(double z, double d, double sin_phi) {
  const double full = std::numbers::pi * d * d / 4.0;
  const double half_height = 0.5 * d * sin_phi;
  if (z - half_height >= 0.0) return {0.0, 0.0};
  if (z + half_height <= 0.0) return {full, z};
  if (sin_phi < 1e-3) return {0.5 * full, z};  // a level cross-section at the surface
  // Distance from the centre to the waterline in the section's plane; al is half the angle the
  // chord of the waterline subtends at the centre.
  const double gap = std::clamp(z / sin_phi, -0.5 * d, 0.5 * d);
  const double al = std::acos(2.0 * gap / d);
  const double lens = 2.0 * al - std::sin(2.0 * al);
  return {d * d / 8.0 * lens, z - 2.0 / 3.0 * d * std::pow(std::sin(al), 3) / lens};
}

Vec3 current_velocity(const Environment& env, double z) {
  const auto& c = env.current;
  if (c.empty()) return Vec3::Zero();
  if (z <= c.front().first) return c.front().second;
  if (z >= c.back().first) return c.back().second;
  std::size_t k = 1;
  while (c[k].first < z)
    ++k;
  const double f = (z - c[k - 1].first) / (c[k].first - c[k - 1].first);
  return (1.0 - f) * c[k - 1].second + f * c[k].second;
}

}  // namespace

void RigidSystem::rod_loads(std::size_t index, DynamicResults& out,
                            const std::vector<Mat3>& point_mass, double drag_scale, double t,
                            detail::DynamicWorkspace& space) const {
  const RodData& d = rods_[index];
  const RodType& type = system_.rod_types[static_cast<std::size_t>(system_.rods[index].type)];
  const Environment& env = system_.environment;
  const double rho = env.water_density, g = env.gravity;
  RodResult& o = out.rods[index];
  const auto n = o.node_positions.size() - 1;
  const Vec3 k = o.direction;
  const Mat3 kk = k * k.transpose();
  const double dia = d.diameter;
  const double area = std::numbers::pi * dia * dia / 4.0;
  const double dl = d.length / static_cast<double>(n);
  const double per_length = d.mass / d.length;
  const double sin_phi = std::hypot(k.x(), k.y());
  // (W13) In waves every height is taken above the instantaneous surface over the node (the
  // elevation at its (x, y)), and the nodes feel the waves' velocity, acceleration and dynamic
  // pressure (Morison with Froude-Krylov); in still water the surface is z = 0.
  const SeaState* const sea =
      env.waves && !env.waves->still() && !space.waves_off ? env.waves.get() : nullptr;
  // Kept in the state's workspace (sized once: no allocation per evaluation).
  if (sea != nullptr && space.rod_fluid.size() < rods_.size()) space.rod_fluid.resize(rods_.size());
  std::vector<FluidKinematics> no_fluid;
  std::vector<FluidKinematics>& fluid = sea != nullptr ? space.rod_fluid[index] : no_fluid;
  if (sea != nullptr) {
    fluid.resize(n + 1);
    for (std::size_t i = 0; i <= n; ++i)
      fluid[i] = sea->kinematics(o.node_positions[i], t);
  } else {
    fluid.clear();
  }
  const auto height = [&](std::size_t i) {
    return o.node_positions[i].z() - (sea != nullptr ? fluid[i].elevation : 0.0);
  };
  const double za = height(0), zb = height(n);
  // (R5) Where the surface cuts the axis: h0 from end A (negative: end A is the upper end and -h0
  // is its distance to the surface).
  double h0 = 0.0;
  // In waves, heights above the surface are taken as varying linearly along the axis between the
  // ends' (in still water za - zb = -L k_z: the same cut).
  if (za < 0.0 && zb < 0.0) {
    h0 = d.length;
  } else if (za < 0.0 && zb > 0.0) {
    h0 = sea != nullptr ? d.length * za / (za - zb) : -za / k.z();
  } else if (zb < 0.0 && za > 0.0) {
    h0 = sea != nullptr ? -d.length * zb / (za - zb) : za / k.z();
  }
  o.submerged = (h0 >= 0.0 ? h0 : d.length + h0) / d.length;
  const Vec3 tilt = k.cross(Vec3::UnitZ());  // (k_y, -k_x, 0): the axis of the end moments
  const double cap_moment = std::numbers::pi * std::pow(dia, 4) / 64.0 * rho * g;
  const double cap_added = rho * type.added_mass_end * std::numbers::pi * dia * dia * dia / 12.0;
  o.end_moment.setZero();
  double covered = 0.0;  // length attributed to the nodes before this one, from end A
  for (std::size_t i = 0; i <= n; ++i) {
    const bool end = i == 0 || i == n;
    const double share = end ? 0.5 * dl : dl;
    const double m_i = per_length * share, v_i = area * share;
    // The node's share of the axis below the surface.
    double along = 0.0;
    if (h0 < 0.0) {
      along = covered >= -h0 ? 1.0 : (covered + share > -h0 ? (covered + share + h0) / share : 0.0);
    } else {
      along = covered + share <= h0 ? 1.0 : (covered < h0 ? (h0 - covered) / share : 0.0);
    }
    covered += share;
    const Vec3& r = o.node_positions[i];
    const double zs = height(i);  // the node's height above the surface
    const Section sec = submerged_section(zs, dia, sin_phi);
    // (R4) The wetted fraction: along the axis for an upright rod, across it for a level one.
    const double vof = along * k.z() * k.z() + sec.area / area * sin_phi * sin_phi;
    Mat3 mass =
        m_i * Mat3::Identity() + vof * rho * v_i * type.added_mass_normal * (Mat3::Identity() - kk);
    Vec3 f(0.0, 0.0, -m_i * g);
    f += vof * v_i * rho * g * (Vec3::UnitZ() - k.z() * k);  // (R6) pressure on the side
    Vec3 u = current_velocity(env, r.z()) - o.node_velocities[i];
    Vec3 fluid_a = Vec3::Zero();
    double p_dyn = 0.0;
    if (sea != nullptr) {
      u += fluid[i].velocity;
      fluid_a = fluid[i].acceleration;
      p_dyn = fluid[i].pressure;
      // (W13) Froude-Krylov and added mass across the axis on the fluid's acceleration.
      const Vec3 a_side = fluid_a - fluid_a.dot(k) * k;
      f += vof * rho * v_i * (1.0 + type.added_mass_normal) * a_side;
    }
    const Vec3 uq = u.dot(k) * k, up = u - uq;
    f += drag_scale * vof * 0.5 * rho * type.drag_normal * dia * share * up.norm() * up;
    const double seabed = env.seabed_height(r.x(), r.y());
    if (r.z() < seabed) {
      f.z() += ((seabed - r.z()) * env.seabed_stiffness -
                o.node_velocities[i].z() * env.seabed_damping) *
               dia * share;
    }
    const double lowest = zs - 0.5 * dia * sin_phi;
    if (end && lowest < 0.0) {
      // (R7) The end cap: pressure on its face (and its moment), drag and added mass along k;
      // (W13) in waves also the dynamic pressure on the face and the added mass on the fluid's
      // axial acceleration.
      const double sign = i == 0 ? -1.0 : 1.0;
      f += sign * vof * area * rho * g * sec.centroid_z * k;
      if (sea != nullptr) f -= sign * vof * area * p_dyn * k;
      o.end_moment += sign * vof * cap_moment * tilt;
      f += drag_scale * 0.5 * vof * area * rho * type.drag_end * uq.norm() * uq;
      mass += vof * cap_added * kk;
      if (sea != nullptr) f += vof * cap_added * fluid_a.dot(k) * k;
    }
    o.node_forces[i] = f;
    o.node_masses[i] = mass;
  }
  // (R8) The waterplane's moment when the surface cuts the rod with end A below.
  if (za < 0.0 && zb > 0.0) o.end_moment += 4.0 * cap_moment * k.z() * tilt;
  // Lines on the ends: their points' loads and masses (end nodes included).
  for (const int p : d.points_a) {
    o.node_forces.front() += out.point_forces[static_cast<std::size_t>(p)];
    o.node_masses.front() += point_mass[static_cast<std::size_t>(p)];
  }
  for (const int p : d.points_b) {
    o.node_forces.back() += out.point_forces[static_cast<std::size_t>(p)];
    o.node_masses.back() += point_mass[static_cast<std::size_t>(p)];
  }
}

}  // namespace moorsim::detail
