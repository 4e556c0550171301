// Linearization of the module about an operating point: dX/dx, dX/du, dY/dx, dY/du by central
// differences of the state derivative (eq. 29, 36) and of the outputs (eq. 33).
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "module/module_detail.hpp"
#include "moorsim/error.hpp"
#include "moorsim/module.hpp"

namespace moorsim::module {
namespace {

constexpr const char* kAxes[3] = {"x", "y", "z"};

std::vector<std::string> state_names(const DynamicModel& m) {
  std::vector<std::string> names(static_cast<std::size_t>(m.state_size()));
  const System& s = m.system();
  for (std::size_t l = 0; l < m.lines().size(); ++l) {
    const auto& d = m.lines()[l];
    const Eigen::Index vel = d.offset + 3 * (d.segments - 1);
    for (int i = 1; i < d.segments; ++i) {
      for (int a = 0; a < 3; ++a) {
        names[static_cast<std::size_t>(d.offset + 3 * (i - 1) + a)] =
            fmt::format("line {} node {} position {} (m)", s.lines[l].id, i, kAxes[a]);
        names[static_cast<std::size_t>(vel + 3 * (i - 1) + a)] =
            fmt::format("line {} node {} velocity {} (m/s)", s.lines[l].id, i, kAxes[a]);
      }
    }
  }
  // Free points follow the lines in point order, 6 entries each.
  auto next = static_cast<std::size_t>(
      m.lines().empty() ? 0 : m.lines().back().offset + 6 * (m.lines().back().segments - 1));
  for (const Point& p : s.points) {
    if (p.kind != PointKind::Free) continue;
    for (const char* what : {"position", "velocity"}) {
      for (int a = 0; a < 3; ++a) {
        names[next++] =
            fmt::format("point {} {} {} ({})", p.id, what, kAxes[a], what[0] == 'p' ? "m" : "m/s");
      }
    }
  }
  // Then the bodies' and rods' states.
  for (Eigen::Index k = 0; k < m.state_size(); ++k) {
    std::string name = m.rigid_state_name(k);
    if (!name.empty()) names[static_cast<std::size_t>(k)] = std::move(name);
  }
  // Then the viscoelastic lines' static-spring strains, one per segment (DynamicState::x).
  for (std::size_t l = 0; l < m.lines().size(); ++l) {
    const auto& d = m.lines()[l];
    for (int i = 0; d.viscoelastic_offset >= 0 && i < d.segments; ++i) {
      names[static_cast<std::size_t>(d.viscoelastic_offset + i)] =
          fmt::format("line {} segment {} static-spring strain (-)", s.lines[l].id, i + 1);
    }
  }
  // Then the VIV lines' lift phases, one per interior node.
  for (std::size_t l = 0; l < m.lines().size(); ++l) {
    const auto& d = m.lines()[l];
    for (int i = 1; d.viv_offset >= 0 && i < d.segments; ++i) {
      names[static_cast<std::size_t>(d.viv_offset + i - 1)] =
          fmt::format("line {} node {} VIV lift phase (rad)", s.lines[l].id, i);
    }
  }
  // Then the SYROPE lines' mean tensions and largest mean tensions, one of each per segment.
  for (std::size_t l = 0; l < m.lines().size(); ++l) {
    const auto& d = m.lines()[l];
    for (int i = 0; d.syrope_offset >= 0 && i < d.segments; ++i) {
      names[static_cast<std::size_t>(d.syrope_offset + i)] =
          fmt::format("line {} segment {} mean tension (N)", s.lines[l].id, i + 1);
      names[static_cast<std::size_t>(d.syrope_offset + d.segments + i)] =
          fmt::format("line {} segment {} largest mean tension (N)", s.lines[l].id, i + 1);
    }
  }
  // Then the free end each failure makes, 6 entries each, last in x.
  auto end = static_cast<std::size_t>(m.state_size()) - 6 * s.failures.size();
  for (const LineFailure& f : s.failures) {
    for (const char* what : {"position", "velocity"}) {
      for (int a = 0; a < 3; ++a) {
        names[end++] = fmt::format("failure {} free end {} {} ({})", f.id, what, kAxes[a],
                                   what[0] == 'p' ? "m" : "m/s");
      }
    }
  }
  return names;
}

// "body 3" or "rod 1" for CoupledKinematics::rigid entry k.
std::string rigid_label(const DynamicModel& m, std::size_t k) {
  const std::size_t nb = m.coupled_bodies().size();
  const System& s = m.system();
  return k < nb
             ? fmt::format("body {}", s.bodies[static_cast<std::size_t>(m.coupled_bodies()[k])].id)
             : fmt::format("rod {}", s.rods[static_cast<std::size_t>(m.coupled_rods()[k - nb])].id);
}

// Flat entries per coupled body or rod: position, rotation, velocity, angular velocity and
// acceleration (3 each).
constexpr Eigen::Index kRigidInputs = 15;

std::vector<std::string> input_names(const DynamicModel& m, bool loads) {
  std::vector<std::string> names;
  const System& s = m.system();
  for (const char* what : {"position", "velocity"}) {
    for (const int i : m.coupled_points()) {
      for (int a = 0; a < 3; ++a) {
        names.push_back(fmt::format("point {} {} {} ({})", s.points[static_cast<std::size_t>(i)].id,
                                    what, kAxes[a], what[0] == 'p' ? "m" : "m/s"));
      }
    }
  }
  static constexpr const char* kRigid[5][2] = {{"position", "m"},
                                               {"rotation", "rad"},
                                               {"velocity", "m/s"},
                                               {"angular velocity", "rad/s"},
                                               {"acceleration", "m/s^2"}};
  for (std::size_t k = 0; k < m.coupled_rigid_count(); ++k) {
    for (const auto& what : kRigid) {
      for (int a = 0; a < 3; ++a) {
        names.push_back(
            fmt::format("{} {} {} ({})", rigid_label(m, k), what[0], kAxes[a], what[1]));
      }
    }
  }
  if (loads) {
    for (std::size_t l = 0; l < m.lines().size(); ++l) {
      for (int i = 0; i <= m.lines()[l].segments; ++i) {
        for (int a = 0; a < 3; ++a)
          names.push_back(fmt::format("line {} node {} load {} (N)", s.lines[l].id, i, kAxes[a]));
      }
    }
  }
  return names;
}

std::vector<std::string> output_names(const Parameters& p) {
  const DynamicModel& m = *p.model;
  const System& s = m.system();
  std::vector<std::string> names;
  for (const char* what : {"force", "moment"}) {
    for (const int i : m.coupled_points()) {
      for (int a = 0; a < 3; ++a) {
        names.push_back(fmt::format("point {} {} {} ({})", s.points[static_cast<std::size_t>(i)].id,
                                    what, kAxes[a], what[0] == 'f' ? "N" : "N m"));
      }
    }
  }
  for (const char* what : {"force", "moment"}) {
    for (std::size_t k = 0; k < m.coupled_rigid_count(); ++k) {
      for (int a = 0; a < 3; ++a) {
        names.push_back(fmt::format("{} {} {} ({})", rigid_label(m, k), what, kAxes[a],
                                    what[0] == 'f' ? "N" : "N m"));
      }
    }
  }
  for (const char* what : {"position", "velocity"}) {
    for (std::size_t l = 0; l < m.lines().size(); ++l) {
      for (int i = 0; i <= m.lines()[l].segments; ++i) {
        for (int a = 0; a < 3; ++a) {
          names.push_back(fmt::format("line {} node {} {} {} ({})", s.lines[l].id, i, what,
                                      kAxes[a], what[0] == 'p' ? "m" : "m/s"));
        }
      }
    }
  }
  for (const OutputChannel& c : p.channels)
    names.push_back(c.unit.empty() ? c.name : fmt::format("{} {}", c.name, c.unit));
  return names;
}

}  // namespace

void StateSpaceLinearizationOptions::validate() const {
  if (!(relative_step > 0.0) || !(relative_step < 1.0)) {
    throw InputError(fmt::format(
        "StateSpaceLinearizationOptions::relative_step must lie in (0, 1), got {}", relative_step));
  }
}

Eigen::VectorXd pack_inputs(const Parameters& p, const Inputs& u) {
  detail::check_parameters(p);
  detail::check_inputs(p, u, "inputs");
  const std::size_t nc = u.coupled.positions.size();
  Eigen::Index size = static_cast<Eigen::Index>(6 * nc) +
                      kRigidInputs * static_cast<Eigen::Index>(u.coupled.rigid.size());
  for (const auto& line : u.node_loads)
    size += static_cast<Eigen::Index>(3 * line.size());
  Eigen::VectorXd v(size);
  Eigen::Index k = 0;
  for (const auto& r : u.coupled.positions) {
    v.segment<3>(k) = r;
    k += 3;
  }
  for (const auto& r : u.coupled.velocities) {
    v.segment<3>(k) = r;
    k += 3;
  }
  for (const RigidMotion& r : u.coupled.rigid) {
    const Eigen::AngleAxisd turn(r.orientation);
    v.segment<3>(k) = r.position;
    v.segment<3>(k + 3) = turn.angle() * turn.axis();
    v.segment<3>(k + 6) = r.velocity;
    v.segment<3>(k + 9) = r.angular_velocity;
    v.segment<3>(k + 12) = r.acceleration;
    k += kRigidInputs;
  }
  for (const auto& line : u.node_loads) {
    for (const auto& f : line) {
      v.segment<3>(k) = f;
      k += 3;
    }
  }
  return v;
}

Inputs unpack_inputs(const Parameters& p, const Eigen::VectorXd& flat, bool with_node_loads) {
  detail::check_parameters(p);
  const DynamicModel& m = *p.model;
  const std::size_t nc = m.coupled_points().size();
  Eigen::Index size = static_cast<Eigen::Index>(6 * nc) +
                      kRigidInputs * static_cast<Eigen::Index>(m.coupled_rigid_count());
  if (with_node_loads) {
    for (const auto& d : m.lines())
      size += 3 * (d.segments + 1);
  }
  if (flat.size() != size) {
    throw InputError(fmt::format("flat inputs of size {} given, expected {}{}", flat.size(), size,
                                 with_node_loads ? " (with node loads)" : ""));
  }
  Inputs u;
  u.coupled.positions.resize(nc);
  u.coupled.velocities.resize(nc);
  Eigen::Index k = 0;
  for (auto& r : u.coupled.positions) {
    r = flat.segment<3>(k);
    k += 3;
  }
  for (auto& r : u.coupled.velocities) {
    r = flat.segment<3>(k);
    k += 3;
  }
  u.coupled.rigid.resize(m.coupled_rigid_count());
  for (RigidMotion& r : u.coupled.rigid) {
    const Eigen::Vector3d phi = flat.segment<3>(k + 3);
    const double angle = phi.norm();
    r.position = flat.segment<3>(k);
    r.orientation = angle > 0.0 ? Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix()
                                : Eigen::Matrix3d::Identity();
    r.velocity = flat.segment<3>(k + 6);
    r.angular_velocity = flat.segment<3>(k + 9);
    r.acceleration = flat.segment<3>(k + 12);
    k += kRigidInputs;
  }
  if (with_node_loads) {
    u.node_loads.resize(m.lines().size());
    for (std::size_t l = 0; l < m.lines().size(); ++l) {
      u.node_loads[l].resize(static_cast<std::size_t>(m.lines()[l].segments) + 1);
      for (auto& f : u.node_loads[l]) {
        f = flat.segment<3>(k);
        k += 3;
      }
    }
  }
  return u;
}

Eigen::VectorXd pack_outputs(const Outputs& y) {
  Eigen::Index size =
      static_cast<Eigen::Index>(3 * (y.coupled_forces.size() + y.coupled_moments.size() +
                                     y.rigid_forces.size() + y.rigid_moments.size()) +
                                y.channels.size());
  for (const auto& line : y.node_positions)
    size += static_cast<Eigen::Index>(3 * line.size());
  for (const auto& line : y.node_velocities)
    size += static_cast<Eigen::Index>(3 * line.size());
  Eigen::VectorXd v(size);
  Eigen::Index k = 0;
  const auto put = [&](const Eigen::Vector3d& r) {
    v.segment<3>(k) = r;
    k += 3;
  };
  for (const auto& f : y.coupled_forces)
    put(f);
  for (const auto& f : y.coupled_moments)
    put(f);
  for (const auto& f : y.rigid_forces)
    put(f);
  for (const auto& f : y.rigid_moments)
    put(f);
  for (const auto& line : y.node_positions) {
    for (const auto& r : line)
      put(r);
  }
  for (const auto& line : y.node_velocities) {
    for (const auto& r : line)
      put(r);
  }
  for (const double c : y.channels)
    v[k++] = c;
  return v;
}

Linearization linearize(double t, const Inputs& u, const Parameters& p, const ContinuousStates& x,
                        const ConstraintStates& z, OtherStates& other,
                        const StateSpaceLinearizationOptions& options) {
  options.validate();
  detail::check_parameters(p);
  if (!std::isfinite(t)) throw InputError(fmt::format("linearize: non-finite time {}", t));
  detail::check_states(p, x);
  detail::check_inputs(p, u, fmt::format("linearize: input at t = {}", t));
  const DynamicModel& m = *p.model;
  const bool loads = !u.node_loads.empty();

  Linearization lin;
  lin.x_op = x.x;
  lin.u_op = pack_inputs(p, u);
  lin.x_names = state_names(m);
  lin.u_names = input_names(m, loads);
  lin.y_names = output_names(p);

  // X and Y at (xv, uv).
  // The friction anchors (if any) are held at the operating point's.
  ContinuousStates xs = x;
  if (detail::has_friction(m) && xs.friction_anchors.empty()) {
    DynamicState& w = detail::prepare_work(p, u, other);
    detail::load_states(p, t, x, u, w);
    w.wave_tracks = x.wave_tracks;
    xs.friction_anchors = w.friction_anchors;
  }
  Outputs ys;
  ContinuousStates dx;
  const auto state_rate = [&](const Eigen::VectorXd& xv, const Inputs& ui) -> Eigen::VectorXd {
    xs.x = xv;
    calc_continuous_state_derivative(t, ui, p, xs, z, other, dx);
    return dx.x;
  };
  const auto outputs = [&](const Eigen::VectorXd& xv, const Inputs& ui) -> Eigen::VectorXd {
    xs.x = xv;
    calc_output(t, ui, p, xs, z, other, ys);
    return pack_outputs(ys);
  };
  lin.xdot_op = state_rate(lin.x_op, u);
  lin.y_op = outputs(lin.x_op, u);
  const Eigen::Index nx = lin.x_op.size(), nu = lin.u_op.size(), ny = lin.y_op.size();
  lin.dXdx.resize(nx, nx);
  lin.dYdx.resize(ny, nx);
  lin.dXdu.resize(nx, nu);
  lin.dYdu.resize(ny, nu);
  const auto step_for = [&](double v) {
    return options.relative_step * std::max(1.0, std::abs(v));
  };

  Eigen::VectorXd xp = lin.x_op, xm = lin.x_op;
  for (Eigen::Index j = 0; j < nx; ++j) {
    const double h = step_for(lin.x_op[j]);
    xp[j] = lin.x_op[j] + h;
    xm[j] = lin.x_op[j] - h;
    const double width = xp[j] - xm[j];  // the step actually taken, after rounding
    lin.dXdx.col(j) = (state_rate(xp, u) - state_rate(xm, u)) / width;
    lin.dYdx.col(j) = (outputs(xp, u) - outputs(xm, u)) / width;
    xp[j] = xm[j] = lin.x_op[j];
  }
  Eigen::VectorXd up = lin.u_op, um = lin.u_op;
  for (Eigen::Index j = 0; j < nu; ++j) {
    const double h = step_for(lin.u_op[j]);
    up[j] = lin.u_op[j] + h;
    um[j] = lin.u_op[j] - h;
    double width = up[j] - um[j];
    // The orientations are not among the flat inputs: held at the operating point's.
    Inputs uplus = unpack_inputs(p, up, loads), uminus = unpack_inputs(p, um, loads);
    uplus.coupled.orientations = uminus.coupled.orientations = u.coupled.orientations;
    // A body's or rod's rotation entries: small rotations about the world axes applied to the
    // operating orientation (exactly it at the other entries).
    for (std::size_t r = 0; r < u.coupled.rigid.size(); ++r) {
      const Eigen::Index first = static_cast<Eigen::Index>(6 * u.coupled.positions.size()) +
                                 kRigidInputs * static_cast<Eigen::Index>(r) + 3;
      const Eigen::Matrix3d& op = u.coupled.rigid[r].orientation;
      uplus.coupled.rigid[r].orientation = uminus.coupled.rigid[r].orientation = op;
      if (j >= first && j < first + 3) {
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(j - first);
        uplus.coupled.rigid[r].orientation = Eigen::AngleAxisd(h, axis).matrix() * op;
        uminus.coupled.rigid[r].orientation = Eigen::AngleAxisd(-h, axis).matrix() * op;
        width = 2.0 * h;
      }
    }
    lin.dXdu.col(j) = (state_rate(lin.x_op, uplus) - state_rate(lin.x_op, uminus)) / width;
    lin.dYdu.col(j) = (outputs(lin.x_op, uplus) - outputs(lin.x_op, uminus)) / width;
    up[j] = um[j] = lin.u_op[j];
  }
  // Leave `other` evaluated at the operating point.
  lin.y_op = outputs(lin.x_op, u);
  return lin;
}

}  // namespace moorsim::module
