// Rigid bodies and the 6-DOF assembly of bodies and rods (docs/theory.md, "Rigid bodies").
#include "body.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "workspace.hpp"

namespace moorsim::detail {

namespace {

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

constexpr double kDeg = 180.0 / std::numbers::pi;

// Free body: r, q (4), v, omega; pinned body: q (4), omega.
constexpr Eigen::Index kFreeBodyStates = 13;
constexpr Eigen::Index kPinnedBodyStates = 7;
// Free rod: r_A, k, v_A, omega; pinned rod: k, omega.
constexpr Eigen::Index kFreeRodStates = 12;
constexpr Eigen::Index kPinnedRodStates = 6;

// A rod whose direction is a state (end A held, on a body or moved by the caller).
bool rod_is_pinned(RodKind k) {
  return k == RodKind::Pinned || k == RodKind::BodyPinned || k == RodKind::CoupledPinned;
}

bool rod_is_coupled(RodKind k) {
  return k == RodKind::Coupled || k == RodKind::CoupledPinned;
}

bool body_is_coupled(BodyKind k) {
  return k == BodyKind::Coupled || k == BodyKind::Pinned;
}

}  // namespace

void Lumped6::add_lump(const Vec3& at, const Mat3& m, const Vec3& f, const Mat3& centripetal_mass) {
  const Vec3 rho = at - reference;
  const Mat3 s = skew(rho);
  mass.topLeftCorner<3, 3>() += m;
  mass.topRightCorner<3, 3>() -= m * s;
  mass.bottomLeftCorner<3, 3>() += s * m;
  mass.bottomRightCorner<3, 3>() -= s * m * s;
  force.head<3>() += f;
  force.tail<3>() += rho.cross(f);
  const Vec3 fc = -(centripetal_mass * omega.cross(omega.cross(rho)));
  inertial.head<3>() += fc;
  inertial.tail<3>() += rho.cross(fc);
}

void Lumped6::add_force(const Vec3& at, const Vec3& f) {
  force.head<3>() += f;
  force.tail<3>() += (at - reference).cross(f);
}

void Lumped6::reset(const Vec3& at, const Vec3& w) {
  reference = at;
  omega = w;
  mass.setZero();
  force.setZero();
  inertial.setZero();
}

void Lumped6::add_inertia(const Mat3& inertia) {
  mass.bottomRightCorner<3, 3>() += inertia;
  inertial.tail<3>() -= omega.cross(inertia * omega);
}

RigidSystem::RigidSystem(const System& system, Eigen::Index offset, bool moordyn)
    : system_(system), moordyn_(moordyn) {
  Eigen::Index at = offset;
  const double rho = system.environment.water_density;
  bodies_.resize(system.bodies.size());
  rods_.resize(system.rods.size());
  for (std::size_t b = 0; b < system.bodies.size(); ++b) {
    const Body& body = system.bodies[b];
    BodyData& d = bodies_[b];
    d.kind = body.kind;
    if (body_is_coupled(body.kind)) {
      d.coupled = static_cast<int>(coupled_bodies_.size());
      coupled_bodies_.push_back(static_cast<int>(b));
    }
    if (body.kind == BodyKind::Free) {
      d.offset = at;
      at += kFreeBodyStates;
    } else if (body.kind == BodyKind::Pinned) {
      d.offset = at;
      at += kPinnedBodyStates;
    }
    (void)rho;
  }
  for (std::size_t r = 0; r < system.rods.size(); ++r) {
    const Rod& rod = system.rods[r];
    const RodType& type = system.rod_types[static_cast<std::size_t>(rod.type)];
    RodData& d = rods_[r];
    d.kind = rod.kind;
    d.body = rod.body;
    if (rod_is_coupled(rod.kind)) {
      d.coupled = static_cast<int>(coupled_rods_.size());
      coupled_rods_.push_back(static_cast<int>(r));
    }
    d.length = (rod.end_b - rod.end_a).norm();
    d.diameter = type.diameter;
    d.mass = type.mass_per_length * d.length;
    d.end_a = rod.end_a;
    d.axis = (rod.end_b - rod.end_a) / d.length;
    // theory (R9): the inertia of a solid cylinder about its CG less what the lumped nodes carry.
    const double n = rod.segments;
    d.axial_inertia = d.mass * d.diameter * d.diameter / 8.0;
    d.radial_inertia =
        d.mass * (d.diameter * d.diameter / 16.0 - d.length * d.length / (6.0 * n * n));
    if (rod.kind == RodKind::Free) {
      d.offset = at;
      at += kFreeRodStates;
    } else if (rod_is_pinned(rod.kind)) {
      d.offset = at;
      at += kPinnedRodStates;
    }
    if ((rod.kind == RodKind::Free || rod_is_pinned(rod.kind)) && !(type.mass_per_length > 0.0)) {
      throw InputError(rod.source, fmt::format("rod {}: a free or pinned rod needs a positive "
                                               "Mass/m (rod type '{}' has {})",
                                               rod.id, type.name, type.mass_per_length));
    }
    if (rod.body >= 0)
      bodies_[static_cast<std::size_t>(rod.body)].rods.push_back(static_cast<int>(r));
  }
  for (std::size_t i = 0; i < system.points.size(); ++i) {
    const Point& p = system.points[i];
    if (p.body >= 0)
      bodies_[static_cast<std::size_t>(p.body)].points.push_back(static_cast<int>(i));
    if (p.rod >= 0) {
      RodData& d = rods_[static_cast<std::size_t>(p.rod)];
      (p.rod_end_b ? d.points_b : d.points_a).push_back(static_cast<int>(i));
    }
  }
  for (std::size_t l = 0; l < system.body_loads.size(); ++l)
    bodies_[static_cast<std::size_t>(system.body_loads[l].body)].loads.push_back(
        static_cast<int>(l));
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = system.bodies[b];
    if (body.kind == BodyKind::Free && !(body.mass > 0.0) && bodies_[b].rods.empty() &&
        bodies_[b].points.empty()) {
      throw InputError(body.source, fmt::format("body {}: a free body needs mass (its own or of "
                                                "attached points and rods)",
                                                body.id));
    }
    if (body.kind == BodyKind::Pinned && !(body.inertia.diagonal().minCoeff() > 0.0) &&
        bodies_[b].rods.empty() && bodies_[b].points.empty()) {
      throw InputError(body.source, fmt::format("body {}: a pinned body turns freely: it needs "
                                                "inertia (its own or of attached points and "
                                                "rods)",
                                                body.id));
    }
  }
  size_ = at - offset;
}

void RigidSystem::initial_state(Eigen::VectorXd& x) const {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodyData& d = bodies_[b];
    if (d.offset < 0) continue;
    const Body& body = system_.bodies[b];
    const Eigen::Quaterniond q(body.orientation);
    if (d.kind == BodyKind::Pinned) {
      x.segment<4>(d.offset) << q.w(), q.x(), q.y(), q.z();
      x.segment<3>(d.offset + 4).setZero();
      continue;
    }
    x.segment<3>(d.offset) = body.position;
    x.segment<4>(d.offset + 3) << q.w(), q.x(), q.y(), q.z();
    x.segment<6>(d.offset + 7).setZero();
  }
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const RodData& d = rods_[r];
    if (d.offset < 0) continue;
    // The axis in the world frame: a body-pinned rod's turns with its body's initial attitude.
    const Vec3 k = d.body >= 0
                       ? Vec3(system_.bodies[static_cast<std::size_t>(d.body)].orientation * d.axis)
                       : d.axis;
    if (d.kind == RodKind::Free) {
      x.segment<3>(d.offset) = d.end_a;
      x.segment<3>(d.offset + 3) = k;
      x.segment<6>(d.offset + 6).setZero();
    } else {
      x.segment<3>(d.offset) = k;
      x.segment<3>(d.offset + 3).setZero();
    }
  }
}

void RigidSystem::at_rest(Eigen::VectorXd& x) const {
  for (const BodyData& d : bodies_) {
    if (d.offset < 0) continue;
    if (d.kind == BodyKind::Pinned) {
      x.segment<3>(d.offset + 4).setZero();  // omega
    } else {
      x.segment<6>(d.offset + 7).setZero();  // v, omega
    }
  }
  for (const RodData& d : rods_) {
    if (d.offset < 0) continue;
    if (d.kind == RodKind::Free) {
      x.segment<6>(d.offset + 6).setZero();  // v_A, omega
    } else {
      x.segment<3>(d.offset + 3).setZero();  // omega
    }
  }
}

std::vector<RigidMotion> RigidSystem::deck_motion() const {
  std::vector<RigidMotion> m;
  for (const int b : coupled_bodies_) {
    const Body& body = system_.bodies[static_cast<std::size_t>(b)];
    RigidMotion k;
    k.position = body.position;
    k.orientation = body.orientation;
    m.push_back(k);
  }
  for (const int r : coupled_rods_) {
    RigidMotion k;
    k.position = rods_[static_cast<std::size_t>(r)].end_a;
    m.push_back(k);
  }
  return m;
}

void RigidSystem::resize(DynamicResults& s) const {
  s.bodies.assign(bodies_.size(), BodyResult{});
  s.rods.assign(rods_.size(), RodResult{});
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const auto n = static_cast<std::size_t>(system_.rods[r].segments) + 1;
    s.rods[r].node_positions.assign(n, Vec3::Zero());
    s.rods[r].node_velocities.assign(n, Vec3::Zero());
    s.rods[r].node_forces.assign(n, Vec3::Zero());
    s.rods[r].node_masses.assign(n, Mat3::Zero());
  }
}

void RigidSystem::kinematics(const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                             DynamicResults& out) const {
  const auto motion = [&](int k) -> const RigidMotion& {
    return coupled.rigid[static_cast<std::size_t>(k)];
  };
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodyData& d = bodies_[b];
    BodyResult& o = out.bodies[b];
    if (d.kind == BodyKind::Fixed) {
      o.position = system_.bodies[b].position;
      o.orientation = system_.bodies[b].orientation;
      o.velocity.setZero();
      o.angular_velocity.setZero();
    } else if (d.kind == BodyKind::Coupled) {
      const RigidMotion& m = motion(d.coupled);
      o.position = m.position;
      o.orientation = m.orientation;
      o.velocity = m.velocity;
      o.angular_velocity = m.angular_velocity;
    } else if (d.kind == BodyKind::Pinned) {
      const RigidMotion& m = motion(d.coupled);
      o.position = m.position;
      o.velocity = m.velocity;
      const auto q = x.segment<4>(d.offset);
      o.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      o.angular_velocity = x.segment<3>(d.offset + 4);
    } else {
      o.position = x.segment<3>(d.offset);
      const auto q = x.segment<4>(d.offset + 3);
      o.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      o.velocity = x.segment<3>(d.offset + 7);
      o.angular_velocity = x.segment<3>(d.offset + 10);
    }
    for (const int i : d.points) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3 rho = o.orientation * system_.points[k].position;
      out.point_positions[k] = o.position + rho;
      out.point_velocities[k] = o.velocity + o.angular_velocity.cross(rho);
    }
  }
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const RodData& d = rods_[r];
    RodResult& o = out.rods[r];
    Vec3 ra = d.end_a, va = Vec3::Zero(), k = d.axis, w = Vec3::Zero();
    if (d.body >= 0) {
      const BodyResult& b = out.bodies[static_cast<std::size_t>(d.body)];
      const Vec3 rho = b.orientation * d.end_a;
      ra = b.position + rho;
      va = b.velocity + b.angular_velocity.cross(rho);
      k = b.orientation * d.axis;
      w = b.angular_velocity;
    }
    if (rod_is_coupled(d.kind)) {
      const RigidMotion& m = motion(d.coupled);
      ra = m.position;
      va = m.velocity;
      k = m.orientation * d.axis;
      w = m.angular_velocity;
    }
    if (d.kind == RodKind::Free) {
      ra = x.segment<3>(d.offset);
      k = x.segment<3>(d.offset + 3).normalized();
      va = x.segment<3>(d.offset + 6);
      w = x.segment<3>(d.offset + 9);
    } else if (rod_is_pinned(d.kind)) {
      k = x.segment<3>(d.offset).normalized();
      w = x.segment<3>(d.offset + 3);
    }
    o.direction = k;
    o.angular_velocity = w;
    const auto n = o.node_positions.size() - 1;
    for (std::size_t i = 0; i <= n; ++i) {
      const Vec3 rho = (d.length * static_cast<double>(i) / static_cast<double>(n)) * k;
      o.node_positions[i] = ra + rho;
      o.node_velocities[i] = va + w.cross(rho);
    }
    for (const int i : d.points_a) {
      out.point_positions[static_cast<std::size_t>(i)] = o.node_positions.front();
      out.point_velocities[static_cast<std::size_t>(i)] = o.node_velocities.front();
    }
    for (const int i : d.points_b) {
      out.point_positions[static_cast<std::size_t>(i)] = o.node_positions.back();
      out.point_velocities[static_cast<std::size_t>(i)] = o.node_velocities.back();
    }
  }
}

void RigidSystem::add_rod(std::size_t index, const DynamicResults& out, Lumped6& into) const {
  const RodData& d = rods_[index];
  const RodResult& o = out.rods[index];
  const auto n = o.node_positions.size() - 1;
  const double dl = d.length / static_cast<double>(n);
  const double per_length = d.mass / d.length;
  for (std::size_t i = 0; i <= n; ++i) {
    const double share = (i == 0 || i == n) ? 0.5 * dl : dl;
    into.add_lump(o.node_positions[i], o.node_masses[i], o.node_forces[i],
                  per_length * share * Mat3::Identity());
  }
  into.force.tail<3>() += o.end_moment;
  const Mat3 kk = o.direction * o.direction.transpose();
  into.add_inertia(d.radial_inertia * (Mat3::Identity() - kk) + d.axial_inertia * kk);
}

void RigidSystem::dynamics(const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                           Eigen::VectorXd& dxdt, DynamicResults& out,
                           const std::vector<Mat3>& point_mass, double drag_scale, double t,
                           detail::DynamicWorkspace& space) const {
  (void)x;
  const auto pin_acceleration = [&](int k) -> const Vec3& {
    return coupled.rigid[static_cast<std::size_t>(k)].acceleration;
  };
  const Environment& env = system_.environment;
  const double rho = env.water_density, g = env.gravity;
  const SeaState* const sea =
      env.waves && !env.waves->still() && !space.waves_off ? env.waves.get() : nullptr;
  // Rod loads, and each rod's sums about its end A (in the workspace: no allocation).
  std::vector<Lumped6>& about_a = space.rod_sums;
  if (about_a.size() != rods_.size()) about_a.resize(rods_.size());
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    rod_loads(r, out, point_mass, drag_scale, t, space);
    RodResult& o = out.rods[r];
    about_a[r].reset(o.node_positions.front(), o.angular_velocity);
    add_rod(r, out, about_a[r]);
    o.force = about_a[r].force.head<3>();
    o.moment = about_a[r].force.tail<3>();
    o.mass = about_a[r].mass;
    o.acceleration.setZero();
    o.angular_acceleration.setZero();
    o.reaction_force.setZero();
    o.reaction_moment.setZero();
  }
  // Rods on their own: free rods (6 DOF about end A), rods pinned to the ground (rotation), rods
  // moved by the caller (coupled: no freedom; coupled-pinned: rotation about the moved end A).
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const RodData& d = rods_[r];
    RodResult& o = out.rods[r];
    const Lumped6& l = about_a[r];
    if (d.kind == RodKind::Free) {
      const Vector6 a = l.mass.partialPivLu().solve(l.force + l.inertial);
      o.acceleration = a.head<3>();
      o.angular_acceleration = a.tail<3>();
    } else if (d.kind == RodKind::Pinned) {
      o.angular_acceleration = l.mass.bottomRightCorner<3, 3>().partialPivLu().solve(
          Vec3(l.force.tail<3>() + l.inertial.tail<3>()));
    } else if (d.kind == RodKind::Coupled) {
      // (R14) The reaction of a coupled rod: its loads about end A, without inertia.
      o.acceleration = pin_acceleration(d.coupled);
      o.reaction_force = l.force.head<3>();
      o.reaction_moment = l.force.tail<3>();
    } else if (d.kind == RodKind::CoupledPinned) {
      // (R15) Rotation about end A moved with acceleration a_A: M_rr alpha = F_r + I_r - M_rt a_A;
      // the pin carries F_t + I_t - M_tr alpha (no moment).
      o.acceleration = pin_acceleration(d.coupled);
      o.angular_acceleration = l.mass.bottomRightCorner<3, 3>().partialPivLu().solve(
          Vec3(l.force.tail<3>() + l.inertial.tail<3>() -
               l.mass.bottomLeftCorner<3, 3>() * o.acceleration));
      o.reaction_force = l.force.head<3>() + l.inertial.head<3>() -
                         l.mass.topRightCorner<3, 3>() * o.angular_acceleration;
    }
  }
  // Bodies.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodyData& d = bodies_[b];
    const Body& body = system_.bodies[b];
    BodyResult& o = out.bodies[b];
    Lumped6 acc;
    acc.reference = o.position;
    acc.omega = o.angular_velocity;
    const Mat3& rot = o.orientation;
    // Own mass at the CG with its weight and buoyancy, added mass on the volume, inertia.
    const Vec3 cg = o.position + rot * body.center_of_gravity;
    const Mat3 added = rho * body.volume * (rot * body.added_mass.asDiagonal() * rot.transpose());
    acc.add_lump(cg, body.mass * Mat3::Identity() + added,
                 Vec3(0.0, 0.0, (rho * body.volume - body.mass) * g), body.mass * Mat3::Identity());
    acc.add_inertia(rot * body.inertia * rot.transpose());
    // (W16) Waves at the reference point (none above the instantaneous surface): Froude-Krylov
    // plus added mass on the fluid acceleration, rho V (I + R diag(Ca) R^T) du/dt, there, and the
    // wave velocity in the drag's relative velocity below.
    Vec3 u = Vec3::Zero();
    if (sea != nullptr) {
      const FluidKinematics k = sea->kinematics(o.position, t);
      u = k.velocity;
      if (body.volume > 0.0)
        acc.force.head<3>() += rho * body.volume * k.acceleration + added * k.acceleration;
    }
    // Quadratic drag per body-frame degree of freedom (the relative velocity is the body's own,
    // less the current and the waves' velocity at the reference point).
    if (body.drag_area.any()) {
      Vector6 v;
      if (!env.current.empty()) {
        // The current at the reference point's depth, linearly interpolated.
        const auto& c = env.current;
        const double z = o.position.z();
        if (c.size() == 1 || z <= c.front().first) {
          u += c.front().second;
        } else if (z >= c.back().first) {
          u += c.back().second;
        } else {
          std::size_t j = 1;
          while (c[j].first < z)
            ++j;
          const double f = (z - c[j - 1].first) / (c[j].first - c[j - 1].first);
          u += (1 - f) * c[j - 1].second + f * c[j].second;
        }
      }
      v.head<3>() = rot.transpose() * (u - o.velocity);
      v.tail<3>() = -(rot.transpose() * o.angular_velocity);
      const Vector6 f =
          drag_scale * 0.5 * rho * (body.drag_area.array() * v.array().abs() * v.array()).matrix();
      acc.force.head<3>() += rot * f.head<3>();
      acc.force.tail<3>() += rot * f.tail<3>();
    }
    // External loads (EXTERNAL LOADS): force and moment at the reference point, damping.
    for (const int li : d.loads) {
      const BodyLoad& load = system_.body_loads[static_cast<std::size_t>(li)];
      const Mat3 to_world = load.body_frame ? rot : Mat3::Identity();
      Vector6 v;
      v.head<3>() = to_world.transpose() * o.velocity;
      v.tail<3>() = to_world.transpose() * o.angular_velocity;
      const Vector6 f = load.force - (load.linear_damping.array() * v.array() +
                                      load.quadratic_damping.array() * v.array().abs() * v.array())
                                         .matrix();
      acc.force.head<3>() += to_world * f.head<3>();
      acc.force.tail<3>() += to_world * f.tail<3>();
    }
    // Attached points with their line ends' loads and masses.
    for (const int i : d.points) {
      const auto k = static_cast<std::size_t>(i);
      acc.add_lump(out.point_positions[k], point_mass[k], out.point_forces[k], point_mass[k]);
    }
    // Attached rods: rigid ones as a whole; pinned ones through the pin (theory (R12)): the rod's
    // rotation eliminated, a lump at end A of mass M_tt - M_tr M_rr^-1 M_rt.
    for (const int ri : d.rods) {
      const auto r = static_cast<std::size_t>(ri);
      if (rods_[r].kind == RodKind::Body || moordyn_) {
        Lumped6 rigid;
        rigid.reference = acc.reference;
        rigid.omega = acc.omega;
        add_rod(r, out, rigid);
        acc.mass += rigid.mass;
        acc.force += rigid.force;
        if (moordyn_) {
          // (R13) MoorDyn-F's centripetal load of a rod on a body: its own about end A (structural
          // mass, rotating inertia), shifted, plus its whole translational mass at its centre
          // about the body's reference point (force only) and the gyroscopic moment of its inertia
          // moved there as if it were a mass matrix.
          const RodResult& ro = out.rods[r];
          const Vec3 w = acc.omega;
          const Vec3 rc = 0.5 * rods_[r].length * ro.direction;
          const Vec3 rrel = ro.node_positions.front() - acc.reference;
          const Mat3 kk = ro.direction * ro.direction.transpose();
          const Mat3 imat =
              rods_[r].radial_inertia * (Mat3::Identity() - kk) + rods_[r].axial_inertia * kk;
          const Vec3 wr = ro.angular_velocity;  // the rod's own (a pinned rod's differs)
          const Vec3 fc = -rods_[r].mass * wr.cross(wr.cross(rc));
          const Vec3 mc = rc.cross(fc) - wr.cross(imat * wr);
          acc.inertial.head<3>() += fc;
          acc.inertial.tail<3>() += rrel.cross(fc) + mc;
          Mat3 mtt = Mat3::Zero();
          for (const Mat3& m : ro.node_masses)
            mtt += m;
          acc.inertial.head<3>() -= mtt * w.cross(w.cross(Vec3(rc + rrel)));
          const Mat3 h = -skew(Vec3(rc + rrel));
          acc.inertial.tail<3>() -= w.cross(Vec3(h * imat * h.transpose() * w));
        } else {
          acc.inertial += rigid.inertial;
        }
      } else {
        const Lumped6& l = about_a[r];
        const Mat3 mrr_inv = l.mass.bottomRightCorner<3, 3>().inverse();
        const Mat3 mtr = l.mass.topRightCorner<3, 3>();
        const Mat3 m_eff =
            l.mass.topLeftCorner<3, 3>() - mtr * mrr_inv * l.mass.bottomLeftCorner<3, 3>();
        const Vector6 f = l.force + l.inertial;
        const Vec3 f_eff = f.head<3>() - mtr * (mrr_inv * f.tail<3>());
        acc.add_lump(l.reference, m_eff, f_eff, m_eff);
      }
    }
    o.force = acc.force.head<3>();
    o.moment = acc.force.tail<3>();
    o.mass = acc.mass;
    o.reaction_force.setZero();
    o.reaction_moment.setZero();
    if (d.kind == BodyKind::Coupled) {
      // (R14) The reaction of a coupled body: its loads about the reference point, no inertia.
      o.acceleration = pin_acceleration(d.coupled);
      o.angular_acceleration.setZero();
      o.reaction_force = o.force;
      o.reaction_moment = o.moment;
    } else if (d.kind == BodyKind::Pinned) {
      // (R15) Rotation about the moved reference point, as a coupled-pinned rod's.
      o.acceleration = pin_acceleration(d.coupled);
      const Vector6 f = acc.force + acc.inertial;
      o.angular_acceleration = acc.mass.bottomRightCorner<3, 3>().partialPivLu().solve(
          Vec3(f.tail<3>() - acc.mass.bottomLeftCorner<3, 3>() * o.acceleration));
      o.reaction_force = f.head<3>() - acc.mass.topRightCorner<3, 3>() * o.angular_acceleration;
      const auto q = x.segment<4>(d.offset);
      const Eigen::Quaterniond qn = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
      const Eigen::Quaterniond wq(0.0, o.angular_velocity.x(), o.angular_velocity.y(),
                                  o.angular_velocity.z());
      const Eigen::Quaterniond qd = wq * qn;
      dxdt.segment<4>(d.offset) << 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z();
      dxdt.segment<3>(d.offset + 4) = o.angular_acceleration;
    } else if (d.kind == BodyKind::Free) {
      const Vector6 a = acc.mass.partialPivLu().solve(acc.force + acc.inertial);
      o.acceleration = a.head<3>();
      o.angular_acceleration = a.tail<3>();
      dxdt.segment<3>(d.offset) = o.velocity;
      const auto q = x.segment<4>(d.offset + 3);
      const Eigen::Quaterniond qn = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
      const Eigen::Quaterniond wq(0.0, o.angular_velocity.x(), o.angular_velocity.y(),
                                  o.angular_velocity.z());
      const Eigen::Quaterniond qd = wq * qn;
      dxdt.segment<4>(d.offset + 3) << 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z();
      dxdt.segment<3>(d.offset + 7) = o.acceleration;
      dxdt.segment<3>(d.offset + 10) = o.angular_acceleration;
    } else {
      o.acceleration.setZero();
      o.angular_acceleration.setZero();
    }
    // Accelerations of what the body carries.
    const auto carried = [&](const Vec3& at) {
      const Vec3 rho_b = at - o.position;
      return Vec3(o.acceleration + o.angular_acceleration.cross(rho_b) +
                  o.angular_velocity.cross(o.angular_velocity.cross(rho_b)));
    };
    for (const int i : d.points) {
      const auto k = static_cast<std::size_t>(i);
      out.point_accelerations[k] = carried(out.point_positions[k]);
    }
    for (const int ri : d.rods) {
      const auto r = static_cast<std::size_t>(ri);
      RodResult& ro = out.rods[r];
      ro.acceleration = carried(ro.node_positions.front());
      if (rods_[r].kind == RodKind::Body) {
        ro.angular_acceleration = o.angular_acceleration;
      } else {
        const Lumped6& l = about_a[r];
        ro.angular_acceleration = l.mass.bottomRightCorner<3, 3>().partialPivLu().solve(
            Vec3(l.force.tail<3>() + l.inertial.tail<3>() -
                 l.mass.bottomLeftCorner<3, 3>() * ro.acceleration));
      }
    }
  }
  // Rod states and the accelerations of the points on rod ends.
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const RodData& d = rods_[r];
    RodResult& o = out.rods[r];
    if (d.kind == RodKind::Free) {
      dxdt.segment<3>(d.offset) = o.node_velocities.front();
      dxdt.segment<3>(d.offset + 3) = o.angular_velocity.cross(o.direction);
      dxdt.segment<3>(d.offset + 6) = o.acceleration;
      dxdt.segment<3>(d.offset + 9) = o.angular_acceleration;
    } else if (rod_is_pinned(d.kind)) {
      dxdt.segment<3>(d.offset) = o.angular_velocity.cross(o.direction);
      dxdt.segment<3>(d.offset + 3) = o.angular_acceleration;
    }
    const Vec3 lk = d.length * o.direction;
    const Vec3 ab = o.acceleration + o.angular_acceleration.cross(lk) +
                    o.angular_velocity.cross(o.angular_velocity.cross(lk));
    for (const int i : d.points_a)
      out.point_accelerations[static_cast<std::size_t>(i)] = o.acceleration;
    for (const int i : d.points_b)
      out.point_accelerations[static_cast<std::size_t>(i)] = ab;
  }
}

void interpolate_motion(const RigidMotion& a, const RigidMotion& b, double f, RigidMotion& out) {
  if (f == 0.0) {
    out = a;
    return;
  }
  if (f == 1.0) {
    out = b;
    return;
  }
  out.position = (1.0 - f) * a.position + f * b.position;
  out.velocity = (1.0 - f) * a.velocity + f * b.velocity;
  out.angular_velocity = (1.0 - f) * a.angular_velocity + f * b.angular_velocity;
  out.acceleration = (1.0 - f) * a.acceleration + f * b.acceleration;
  const Eigen::AngleAxisd turn(Mat3(a.orientation.transpose() * b.orientation));
  out.orientation = a.orientation * Eigen::AngleAxisd(f * turn.angle(), turn.axis()).matrix();
}

Eigen::Vector2d rod_roll_pitch(const Vec3& k) {
  const double phi = std::atan2(std::hypot(k.x(), k.y()), k.z());
  const double beta = std::atan2(k.y(), k.x());
  return {-phi * std::sin(beta), phi * std::cos(beta)};
}

Eigen::Vector3d roll_pitch_yaw(const Mat3& r) {
  const double pitch = -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

double RigidSystem::channel_value(const DynamicResults& s, const OutputChannel& c) const {
  using Q = ChannelQuantity;
  const auto component = [&](const Vec3& v, Q base) {
    return v[static_cast<int>(c.quantity) - static_cast<int>(base)];
  };
  const auto pick = [&](const Vec3& r, const Vec3& v, const Vec3& a, const Vec3& angles,
                        const Vec3& w, const Vec3& f, const Vec3& m, double sub) -> double {
    switch (c.quantity) {
      case Q::PositionX:
      case Q::PositionY:
      case Q::PositionZ:
        return component(r, Q::PositionX);
      case Q::VelocityX:
      case Q::VelocityY:
      case Q::VelocityZ:
        return component(v, Q::VelocityX);
      case Q::AccelerationX:
      case Q::AccelerationY:
      case Q::AccelerationZ:
        return component(a, Q::AccelerationX);
      case Q::ForceX:
      case Q::ForceY:
      case Q::ForceZ:
        return component(f, Q::ForceX);
      case Q::RotationX:
      case Q::RotationY:
      case Q::RotationZ:
        return kDeg * component(angles, Q::RotationX);
      case Q::AngularVelocityX:
      case Q::AngularVelocityY:
      case Q::AngularVelocityZ:
        return kDeg * component(w, Q::AngularVelocityX);
      case Q::MomentX:
      case Q::MomentY:
      case Q::MomentZ:
        return component(m, Q::MomentX);
      case Q::Submerged:
        return sub;
      case Q::Tension:
      case Q::BendingMoment:
      case Q::Detached:
        break;
    }
    throw InputError(c.source,
                     fmt::format("channel {}: no such quantity for a body or rod", c.name));
  };
  const auto find = [&](const auto& items, const char* what) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].id == c.id) return i;
    }
    throw InputError(c.source, fmt::format("channel {}: no {} {}", c.name, what, c.id));
  };
  if (c.object == ChannelObject::Body) {
    const BodyResult& b = s.bodies[find(system_.bodies, "body")];
    return pick(b.position, b.velocity, b.acceleration, roll_pitch_yaw(b.orientation),
                b.angular_velocity, b.force, b.moment, 0.0);
  }
  const std::size_t r = find(system_.rods, "rod");
  const RodResult& o = s.rods[r];
  const Eigen::Vector2d rp = rod_roll_pitch(o.direction);
  if (c.object == ChannelObject::Rod) {
    return pick(o.node_positions.front(), o.node_velocities.front(), o.acceleration,
                Vec3(rp.x(), rp.y(), 0.0), o.angular_velocity, o.force, o.moment, o.submerged);
  }
  const auto n = static_cast<int>(o.node_positions.size()) - 1;
  const int node = c.node < 0 ? n : c.node;
  if (node > n) {
    throw InputError(c.source,
                     fmt::format("channel {}: rod {} has nodes 0 to {}", c.name, c.id, n));
  }
  const auto k = static_cast<std::size_t>(node);
  const Vec3 rho = o.node_positions[k] - o.node_positions.front();
  const Vec3 a = o.acceleration + o.angular_acceleration.cross(rho) +
                 o.angular_velocity.cross(o.angular_velocity.cross(rho));
  return pick(o.node_positions[k], o.node_velocities[k], a, Vec3(rp.x(), rp.y(), 0.0),
              o.angular_velocity, o.node_forces[k], Vec3::Zero(), o.submerged);
}

std::string RigidSystem::state_name(Eigen::Index k) const {
  static constexpr const char* kFreeBody[13] = {"position x (m)",
                                                "position y (m)",
                                                "position z (m)",
                                                "quaternion w (-)",
                                                "quaternion x (-)",
                                                "quaternion y (-)",
                                                "quaternion z (-)",
                                                "velocity x (m/s)",
                                                "velocity y (m/s)",
                                                "velocity z (m/s)",
                                                "angular velocity x (rad/s)",
                                                "angular velocity y (rad/s)",
                                                "angular velocity z (rad/s)"};
  static constexpr const char* kFreeRod[12] = {"end A position x (m)",
                                               "end A position y (m)",
                                               "end A position z (m)",
                                               "axis x (-)",
                                               "axis y (-)",
                                               "axis z (-)",
                                               "end A velocity x (m/s)",
                                               "end A velocity y (m/s)",
                                               "end A velocity z (m/s)",
                                               "angular velocity x (rad/s)",
                                               "angular velocity y (rad/s)",
                                               "angular velocity z (rad/s)"};
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Eigen::Index off = bodies_[b].offset;
    if (off < 0) continue;
    const bool pinned = bodies_[b].kind == BodyKind::Pinned;
    const Eigen::Index n = pinned ? kPinnedBodyStates : kFreeBodyStates;
    if (k >= off && k < off + n)
      return fmt::format("body {} {}", system_.bodies[b].id, kFreeBody[k - off + (pinned ? 3 : 0)]);
  }
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const Eigen::Index off = rods_[r].offset;
    if (off < 0) continue;
    const bool free = rods_[r].kind == RodKind::Free;
    const Eigen::Index n = free ? kFreeRodStates : kPinnedRodStates;
    if (k >= off && k < off + n)
      return fmt::format("rod {} {}", system_.rods[r].id, kFreeRod[k - off + (free ? 0 : 3)]);
  }
  return "";
}

std::string RigidSystem::describe_state(Eigen::Index k) const {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Eigen::Index n =
        bodies_[b].kind == BodyKind::Pinned ? kPinnedBodyStates : kFreeBodyStates;
    if (bodies_[b].offset >= 0 && k >= bodies_[b].offset && k < bodies_[b].offset + n)
      return fmt::format("body {}", system_.bodies[b].id);
  }
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const Eigen::Index n = rods_[r].kind == RodKind::Free ? kFreeRodStates : kPinnedRodStates;
    if (rods_[r].offset >= 0 && k >= rods_[r].offset && k < rods_[r].offset + n)
      return fmt::format("rod {}", system_.rods[r].id);
  }
  return "";
}

std::vector<RigidDofBlock> RigidSystem::dof_blocks() const {
  std::vector<RigidDofBlock> out;
  using K = RigidDofBlock::Kind;
  const int nb = static_cast<int>(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodyData& d = bodies_[b];
    const int object = static_cast<int>(b);
    if (d.kind == BodyKind::Free) {
      out.push_back({K::Translation, d.offset, d.offset + 7, object});
      out.push_back({K::Quaternion, d.offset + 3, d.offset + 10, object});
    } else if (d.kind == BodyKind::Pinned) {
      out.push_back({K::Quaternion, d.offset, d.offset + 4, object});
    }
  }
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const RodData& d = rods_[r];
    const int object = nb + static_cast<int>(r);
    if (d.kind == RodKind::Free) {
      out.push_back({K::Translation, d.offset, d.offset + 6, object});
      out.push_back({K::Axis, d.offset + 3, d.offset + 9, object});
    } else if (rod_is_pinned(d.kind)) {
      out.push_back({K::Axis, d.offset, d.offset + 3, object});
    }
  }
  return out;
}

std::vector<int> RigidSystem::objects_moving(int i) const {
  std::vector<int> out;
  const Point& p = system_.points[static_cast<std::size_t>(i)];
  const auto body_states = [&](int b) {
    if (b >= 0 && bodies_[static_cast<std::size_t>(b)].offset >= 0) out.push_back(b);
  };
  body_states(p.body);
  if (p.rod >= 0) {
    const RodData& d = rods_[static_cast<std::size_t>(p.rod)];
    if (d.offset >= 0) out.push_back(static_cast<int>(bodies_.size()) + p.rod);
    body_states(d.body);
  }
  return out;
}

void turn_attitude(RigidDofBlock::Kind kind, const double* in, const Vec3& theta, double* out) {
  const double angle = theta.norm();
  const Eigen::AngleAxisd turn(angle, angle > 0.0 ? Vec3(theta / angle) : Vec3::UnitZ());
  if (kind == RigidDofBlock::Kind::Quaternion) {
    const Eigen::Quaterniond q =
        (Eigen::Quaterniond(turn) * Eigen::Quaterniond(in[0], in[1], in[2], in[3])).normalized();
    out[0] = q.w();
    out[1] = q.x();
    out[2] = q.y();
    out[3] = q.z();
    return;
  }
  const Vec3 k = (turn * Vec3(in[0], in[1], in[2])).normalized();
  out[0] = k.x();
  out[1] = k.y();
  out[2] = k.z();
}

}  // namespace moorsim::detail
