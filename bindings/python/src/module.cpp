// moorsim Python bindings: the module interface (moorsim/module.hpp) - init, update_states,
// calc_output, the state derivative, linearization and checkpoints over one instance's explicit
// p, u, x, z, other and y, held by a moorsim.Module object.
#include "moorsim/module.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>

#include "common.hpp"

namespace moorsim::python {
namespace {

using Vec3 = Eigen::Vector3d;

// The outputs y of one calc_output() call (a copy owned by Python).
struct ModuleOutputs {
  module::Outputs y;
  std::vector<std::string> channel_names;
};

// A linearization result.
struct PyLinearization {
  module::Linearization lin;
};

py::array matrix_view(const Eigen::MatrixXd& m, py::handle owner) {
  static const double kNone = 0.0;
  return view(m.size() == 0 ? &kNone : m.data(), {m.rows(), m.cols()}, {1, m.rows()}, owner);
}

// One body's or rod's motion from a mapping with "position" (required), "orientation" (3 x 3;
// default `deck`'s), "velocity", "angular_velocity" and "acceleration" (default zero).
RigidMotion motion_from(const py::handle& item, const RigidMotion& deck, const std::string& what) {
  if (!py::isinstance<py::dict>(item)) {
    throw InputError(
        fmt::format("{}: expected a dict with 'position' (and optionally "
                    "'orientation', 'velocity', 'angular_velocity', 'acceleration')",
                    what));
  }
  const py::dict d = py::reinterpret_borrow<py::dict>(item);
  for (const auto& kv : d) {
    const std::string key = py::str(kv.first);
    if (key != "position" && key != "orientation" && key != "velocity" &&
        key != "angular_velocity" && key != "acceleration")
      throw InputError(fmt::format("{}: unknown key '{}'", what, key));
  }
  const auto vector = [&](const char* key) -> Vec3 {
    if (!d.contains(key)) return Vec3::Zero();
    return points_from(d[key], 1, fmt::format("{}['{}']", what, key).c_str())[0];
  };
  if (!d.contains("position")) throw InputError(fmt::format("{}: 'position' is required", what));
  RigidMotion m;
  m.position = vector("position");
  m.velocity = vector("velocity");
  m.angular_velocity = vector("angular_velocity");
  m.acceleration = vector("acceleration");
  m.orientation = deck.orientation;
  if (d.contains("orientation")) {
    const CArray a = doubles(d["orientation"], "orientation");
    if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
      throw InputError(fmt::format("{}['orientation']: expected a (3, 3) array", what));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        m.orientation(i, j) = a.at(i, j);
    }
  }
  return m;
}

// The motions of the model's coupled bodies and rods from a sequence of such mappings (None:
// `held`).
std::vector<RigidMotion> motions_from(const py::object& bodies, const DynamicModel& model,
                                      const std::vector<RigidMotion>& held) {
  if (bodies.is_none()) return held;
  const py::sequence seq = bodies.cast<py::sequence>();
  const std::vector<RigidMotion> deck = model.deck_rigid_motion();
  if (seq.size() != deck.size()) {
    throw InputError(
        fmt::format("bodies: expected one motion per coupled body and rod ({}), got {}",
                    deck.size(), seq.size()));
  }
  std::vector<RigidMotion> out;
  for (std::size_t k = 0; k < deck.size(); ++k)
    out.push_back(motion_from(seq[k], deck[k], fmt::format("bodies[{}]", k)));
  return out;
}

class Module {
 public:
  Module(std::shared_ptr<SystemData> system, const py::object& positions,
         const py::object& velocities, double time, double coupling_step, bool relax,
         const std::optional<std::vector<std::string>>& channels, const py::object& orientations,
         const py::object& bodies)
      : system_(std::move(system)) {
    module::InitInput in;
    in.model = std::make_shared<const DynamicModel>(system_->deck.system, system_->deck.dynamics);
    const std::size_t nc = in.model->coupled_points().size();
    if (!positions.is_none() || !velocities.is_none() || !orientations.is_none()) {
      in.coupled.positions = positions.is_none()
                                 ? coupled_positions(system_->deck.system, Vector6d::Zero())
                                 : points_from(positions, nc, "positions");
      in.coupled.velocities = velocities.is_none() ? std::vector<Vec3>(nc, Vec3::Zero())
                                                   : points_from(velocities, nc, "velocities");
      if (!orientations.is_none())
        in.coupled.orientations =
            rotations_from(orientations, system_->deck.system, "orientations");
    }
    if (!bodies.is_none()) {
      if (in.coupled.positions.empty() && nc > 0)
        in.coupled.positions = coupled_positions(system_->deck.system, Vector6d::Zero());
      in.coupled.velocities.resize(in.coupled.positions.size(), Vec3::Zero());
      in.coupled.rigid = motions_from(bodies, *in.model, {});
    }
    in.time = time;
    in.options.coupling_step = coupling_step;
    in.options.relax = relax;
    const std::vector<OutputChannel> all = output_channels(system_->deck);
    if (!channels) {
      in.channels = all;
    } else {
      for (const std::string& name : *channels) {
        const std::string key = channel_header_name(name);
        bool found = false;
        for (const OutputChannel& c : all) {
          if (channel_header_name(c.name) == key) {
            in.channels.push_back(c);
            found = true;
            break;
          }
        }
        if (!found) {
          throw InputError(
              fmt::format("channels: '{}' is not one of the system's output channels "
                          "(System.output_channels)",
                          name));
        }
      }
    }
    for (const OutputChannel& c : in.channels)
      names_.push_back(channel_header_name(c.name));
    py::gil_scoped_release release;
    module::init(in, p_, u_, x_, z_, other_, y_, init_);
  }

  // Inputs u from positions and velocities of shape (coupled, 3) or (3 coupled,), optional
  // node loads (a list per line of (N+1, 3) arrays) and optional orientations (coupled, 3, 3).
  module::Inputs inputs(const py::object& positions, const py::object& velocities,
                        const py::object& node_loads, const py::object& orientations,
                        const py::object& bodies) const {
    check_alive();
    const std::size_t nc = p_.model->coupled_points().size();
    module::Inputs u;
    u.coupled.positions = points_from(positions, nc, "positions");
    u.coupled.velocities = velocities.is_none() ? std::vector<Vec3>(nc, Vec3::Zero())
                                                : points_from(velocities, nc, "velocities");
    if (!orientations.is_none())
      u.coupled.orientations = rotations_from(orientations, system_->deck.system, "orientations");
    u.coupled.rigid = motions_from(bodies, *p_.model, u_.coupled.rigid);
    if (!node_loads.is_none()) {
      const auto& lines = p_.model->lines();
      const py::sequence seq = node_loads.cast<py::sequence>();
      if (seq.size() != lines.size()) {
        throw InputError(fmt::format("node_loads: expected one array per line ({}), got {}",
                                     lines.size(), seq.size()));
      }
      for (std::size_t l = 0; l < lines.size(); ++l) {
        const std::string what = fmt::format("node_loads[{}]", l);
        u.node_loads.push_back(
            points_from(seq[l], static_cast<std::size_t>(lines[l].segments) + 1, what.c_str()));
      }
    }
    return u;
  }

  void update_states(double t, const py::object& input_times, const py::object& positions,
                     const py::object& velocities, const py::object& node_loads,
                     const py::object& orientations, int n, const py::object& bodies) {
    check_alive();
    const CArray times = doubles(input_times, "input_times");
    if (times.ndim() != 1 || times.shape(0) < 1)
      throw InputError("input_times: expected a 1-D array of at least one time");
    const auto k = static_cast<std::size_t>(times.shape(0));
    const py::sequence pos = positions.cast<py::sequence>();
    if (pos.size() != k) {
      throw InputError(
          fmt::format("positions: expected one entry per input time ({}), got {}", k, pos.size()));
    }
    py::sequence vel, loads, rot, rigid;
    if (!bodies.is_none()) {
      rigid = bodies.cast<py::sequence>();
      if (rigid.size() != k) {
        throw InputError(
            fmt::format("bodies: expected one entry per input time ({}), got {}", k, rigid.size()));
      }
    }
    if (!velocities.is_none()) {
      vel = velocities.cast<py::sequence>();
      if (vel.size() != k) {
        throw InputError(fmt::format("velocities: expected one entry per input time ({}), got {}",
                                     k, vel.size()));
      }
    }
    if (!node_loads.is_none()) {
      loads = node_loads.cast<py::sequence>();
      if (loads.size() != k) {
        throw InputError(fmt::format("node_loads: expected one entry per input time ({}), got {}",
                                     k, loads.size()));
      }
    }
    if (!orientations.is_none()) {
      rot = orientations.cast<py::sequence>();
      if (rot.size() != k) {
        throw InputError(fmt::format("orientations: expected one entry per input time ({}), got {}",
                                     k, rot.size()));
      }
    }
    std::vector<module::Inputs> u;
    for (std::size_t i = 0; i < k; ++i) {
      u.push_back(inputs(pos[i], velocities.is_none() ? py::object(py::none()) : vel[i],
                         node_loads.is_none() ? py::object(py::none()) : loads[i],
                         orientations.is_none() ? py::object(py::none()) : rot[i],
                         bodies.is_none() ? py::object(py::none()) : rigid[i]));
    }
    const std::vector<double> tv(times.data(), times.data() + k);
    py::gil_scoped_release release;
    module::update_states(t, n, u, tv, p_, x_, z_, other_);
    u_ = module::interpolate_inputs(u, tv, t + p_.options.coupling_step);
  }

  ModuleOutputs calc_output(double t, const py::object& positions, const py::object& velocities,
                            const py::object& node_loads, const py::object& orientations,
                            const py::object& bodies) {
    check_alive();
    const module::Inputs u = inputs(positions, velocities, node_loads, orientations, bodies);
    module::calc_output(t, u, p_, x_, z_, other_, y_);
    return ModuleOutputs{y_, names_};
  }

  py::array state_derivative(double t, const py::object& positions, const py::object& velocities,
                             const py::object& node_loads, const py::object& orientations,
                             const py::object& bodies) {
    check_alive();
    const module::Inputs u = inputs(positions, velocities, node_loads, orientations, bodies);
    module::ContinuousStates dxdt;
    module::calc_continuous_state_derivative(t, u, p_, x_, z_, other_, dxdt);
    return py::array_t<double>(dxdt.x.size(), dxdt.x.data());
  }

  PyLinearization linearize(double t, const py::object& positions, const py::object& velocities,
                            const py::object& node_loads, const py::object& orientations,
                            double relative_step, const py::object& bodies) {
    check_alive();
    const module::Inputs u = inputs(positions, velocities, node_loads, orientations, bodies);
    module::StateSpaceLinearizationOptions options;
    options.relative_step = relative_step;
    options.validate();
    PyLinearization r;
    py::gil_scoped_release release;
    r.lin = module::linearize(t, u, p_, x_, z_, other_, options);
    return r;
  }

  py::bytes save_checkpoint(double t) const {
    check_alive();
    const std::vector<std::uint8_t> b = module::save_checkpoint(t, u_, p_, x_, z_);
    return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
  }

  double restore_checkpoint(const py::bytes& data) {
    check_alive();
    const std::string s = data;
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(s.data()),
                                              s.size());
    return module::restore_checkpoint(bytes, p_, u_, x_, z_, other_);
  }

  void save_checkpoint_file(const std::filesystem::path& path, double t) const {
    check_alive();
    module::save_checkpoint_file(path.string(), t, u_, p_, x_, z_);
  }

  double restore_checkpoint_file(const std::filesystem::path& path) {
    check_alive();
    return module::restore_checkpoint_file(path.string(), p_, u_, x_, z_, other_);
  }

  void end() { module::end(p_, u_, x_, z_, other_, y_); }

  py::array states() const {
    check_alive();
    return py::array_t<double>(x_.x.size(), x_.x.data());
  }

  void set_states(const py::object& value) {
    check_alive();
    const CArray a = doubles(value, "states");
    if (a.ndim() != 1 || a.shape(0) != p_.model->state_size()) {
      throw InputError(
          fmt::format("states: expected a 1-D array of {} values", p_.model->state_size()));
    }
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
    if (!x.allFinite()) throw InputError("states: expected finite values");
    x_.x = std::move(x);
  }

  void check_alive() const {
    if (!p_.model) throw Error("the module instance has been ended (Module.end())");
  }

  const SystemPtr& system() const { return system_; }
  const module::Parameters& parameters() const { return p_; }
  const module::Inputs& current_inputs() const { return u_; }
  const module::InitOutput& init_output() const { return init_; }
  const std::vector<std::string>& channel_names() const { return names_; }

 private:
  SystemPtr system_;
  module::Parameters p_;
  module::Inputs u_;
  module::ContinuousStates x_;
  module::ConstraintStates z_;
  module::OtherStates other_;
  module::Outputs y_;
  module::InitOutput init_;
  std::vector<std::string> names_;
};

}  // namespace

void bind_module_interface(py::module_& m) {
  using namespace pybind11::literals;

  py::class_<ModuleOutputs>(m, "ModuleOutputs", R"doc(
The outputs y of Module.calc_output() (paper eq. 33). Arrays are read-only views of this
object's own copy of the outputs (no further copy); they do not change with later calls.
)doc")
      .def_property_readonly(
          "coupled_forces",
          [](py::object self) {
            return view(self.cast<const ModuleOutputs&>().y.coupled_forces, self);
          },
          "Net force of the mooring on each coupled point, N: shape (num_coupled, 3).")
      .def_property_readonly(
          "coupled_moments",
          [](py::object self) {
            return view(self.cast<const ModuleOutputs&>().y.coupled_moments, self);
          },
          "Moment about each coupled point, N m, world frame: the bending moments of the line "
          "ends clamped there (zero for pinned ends and lines without bending stiffness); shape "
          "(num_coupled, 3).")
      .def_property_readonly(
          "root_moments",
          [](py::object self) {
            return view(self.cast<const ModuleOutputs&>().y.root_moments, self);
          },
          "Bending moment at the root (end A, node 0) of each line, N m, world frame (eq. 33; "
          "zero for a pinned root or a line without bending stiffness): shape (num_lines, 3).")
      .def_property_readonly(
          "body_forces",
          [](py::object self) {
            return view(self.cast<const ModuleOutputs&>().y.rigid_forces, self);
          },
          "Per coupled or pinned body, then rod: its load's force on what moves it, N, world "
          "frame (weight, buoyancy, drag, external loads and everything attached, without the "
          "inertia of the prescribed motion): shape (num_bodies_and_rods, 3).")
      .def_property_readonly(
          "body_moments",
          [](py::object self) {
            return view(self.cast<const ModuleOutputs&>().y.rigid_moments, self);
          },
          "The same loads' moments about each object's reference point (a rod's end A), N m "
          "(zero for a pinned one): shape (num_bodies_and_rods, 3).")
      .def_property_readonly(
          "node_positions",
          [](py::object self) {
            return line_views(self.cast<const ModuleOutputs&>().y.node_positions, self);
          },
          "Per line, the node positions: a list of (N+1, 3) arrays, m (node 0 = end A).")
      .def_property_readonly(
          "node_velocities",
          [](py::object self) {
            return line_views(self.cast<const ModuleOutputs&>().y.node_velocities, self);
          },
          "Per line, the node velocities: a list of (N+1, 3) arrays, m/s.")
      .def_property_readonly(
          "channel_values",
          [](py::object self) { return view(self.cast<const ModuleOutputs&>().y.channels, self); },
          "Values of the channels, in the order of channel_names.")
      .def_property_readonly(
          "channel_names", [](const ModuleOutputs& o) { return o.channel_names; },
          "Names of the channels.")
      .def_property_readonly(
          "channels",
          [](const ModuleOutputs& o) {
            py::dict d;
            for (std::size_t c = 0; c < o.channel_names.size(); ++c)
              d[py::str(o.channel_names[c])] = o.y.channels[c];
            return d;
          },
          "A dict channel name -> value.");

  py::class_<PyLinearization>(m, "Linearization", R"doc(
The module linearized about an operating point (Module.linearize()):

    d(dx/dt) = dXdx dx + dXdu du,   dy = dYdx dx + dYdu du.

Layouts: x is Module.states; u is per coupled point its position (3), then per coupled point its
velocity (3), then (when node loads were given) per line per node its load (3); y is per coupled
point the force (3), then the moment (3), per line per node its position (3), its velocity (3),
then the channels. x_names, u_names and y_names describe every entry. Arrays are read-only views.
)doc")
      .def_property_readonly(
          "dXdx",
          [](py::object self) {
            return matrix_view(self.cast<const PyLinearization&>().lin.dXdx, self);
          },
          "d(state derivative)/d(states).")
      .def_property_readonly(
          "dXdu",
          [](py::object self) {
            return matrix_view(self.cast<const PyLinearization&>().lin.dXdu, self);
          },
          "d(state derivative)/d(inputs).")
      .def_property_readonly(
          "dYdx",
          [](py::object self) {
            return matrix_view(self.cast<const PyLinearization&>().lin.dYdx, self);
          },
          "d(outputs)/d(states).")
      .def_property_readonly(
          "dYdu",
          [](py::object self) {
            return matrix_view(self.cast<const PyLinearization&>().lin.dYdu, self);
          },
          "d(outputs)/d(inputs).")
      .def_property_readonly(
          "x_op",
          [](py::object self) { return view(self.cast<const PyLinearization&>().lin.x_op, self); },
          "The operating-point states.")
      .def_property_readonly(
          "xdot_op",
          [](py::object self) {
            return view(self.cast<const PyLinearization&>().lin.xdot_op, self);
          },
          "The state derivative at the operating point.")
      .def_property_readonly(
          "u_op",
          [](py::object self) { return view(self.cast<const PyLinearization&>().lin.u_op, self); },
          "The operating-point inputs (flat).")
      .def_property_readonly(
          "y_op",
          [](py::object self) { return view(self.cast<const PyLinearization&>().lin.y_op, self); },
          "The operating-point outputs (flat).")
      .def_property_readonly(
          "x_names", [](const PyLinearization& l) { return l.lin.x_names; },
          "Description of every state, e.g. \"line 1 node 3 position x (m)\".")
      .def_property_readonly(
          "u_names", [](const PyLinearization& l) { return l.lin.u_names; },
          "Description of every input.")
      .def_property_readonly(
          "y_names", [](const PyLinearization& l) { return l.lin.y_names; },
          "Description of every output.");

  py::class_<Module>(m, "Module", R"doc(
One instance of the module interface of the lumped-mass model (moorsim/module.hpp, the FAST
framework's loose coupling, paper Section 4), for a glue code that owns the time loop.

Module(system, positions=None, velocities=None, *, time=0.0, coupling_step=0.01, relax=True,
       channels=None, orientations=None)

Construction is init(): the parameters p, the initial inputs u (the coupled points at
`positions` with `velocities`, shape (num_coupled, 3) or (3 num_coupled,), world frame; None:
the deck positions, i.e. the vessel at zero offset, at rest), the initial states x (catenary
start, then the deck's dynamic relaxation with the points held at rest when relax is true and
the deck asks for it) and the outputs at `time`. `channels` picks output channels from
System.output_channels by name (None: all of them). `orientations` (shape (num_coupled, 3, 3))
is the vessel's initial orientation at each coupled point (see below). `bodies` is the initial
motion of the coupled and pinned bodies and rods (None: their deck poses at rest).

Bodies: every function that takes inputs takes optional `bodies`, one dict per coupled or pinned
body, then per coupled or coupled-pinned rod, in deck order: "position" (m; a body's reference
point, a rod's end A), "orientation" ((3, 3) rotation; a body's body-to-world attitude, a rod's
turn from its deck direction; default the deck's), "velocity" (m/s), "angular_velocity"
(rad/s) and "acceleration" (m/s^2, the pin's, which drives a pinned object's rotation), world
frame, defaults zero. A pinned object uses the translation only. None: the current inputs'
motions. ModuleOutputs.body_forces and body_moments give each object's load on what moves it.

Orientations: every function that takes inputs takes optional `orientations`, per coupled point
the vessel-to-world rotation matrix R (orientations[k] @ d is the world direction of the
vessel-frame direction d; System.coupled_orientations(offset) gives it for a vessel offset).
They turn the line ends clamped at vessel points, whose deck directions (LINE ENDS) are in the
vessel frame. None: no rotation. Each R must be finite, orthonormal within 1e-6 and have
determinant +1, otherwise moorsim.InputError names the coupled point. Inside a step those of the
input at its start are held; linearize() holds them fixed (they are not among its inputs u).

Then, with t the glue code's clock:
  - update_states(t, input_times, positions, velocities) advances the states from t to
    t + coupling_step, with the inputs given at input_times (typically [t, t + dt])
    interpolated or extrapolated linearly;
  - calc_output(t, positions, velocities) gives the outputs at (t, u, x) without changing x, so
    it may be called again with other trial inputs;
  - state_derivative(), linearize(), save_checkpoint() / restore_checkpoint(), end().

Raises:
    moorsim.InputError: bad arguments (shapes, non-finite values, unknown channels, a
        checkpoint for another model).
    moorsim.SolverError: update_states() made the state non-finite (the states are then left
        as they were before the step).
)doc")
      .def(py::init<std::shared_ptr<SystemData>, const py::object&, const py::object&, double,
                    double, bool, const std::optional<std::vector<std::string>>&, const py::object&,
                    const py::object&>(),
           "system"_a, "positions"_a = py::none(), "velocities"_a = py::none(), py::kw_only(),
           "time"_a = 0.0, "coupling_step"_a = 0.01, "relax"_a = true, "channels"_a = py::none(),
           "orientations"_a = py::none(), "bodies"_a = py::none(),
           "init(): builds the instance (see the class docstring for the arguments).")
      .def("update_states", &Module::update_states, "t"_a, "input_times"_a, "positions"_a,
           "velocities"_a = py::none(), py::kw_only(), "node_loads"_a = py::none(),
           "orientations"_a = py::none(), "n"_a = 0, "bodies"_a = py::none(),
           R"doc(
UpdateStates: advances the continuous states from t to t + coupling_step.

Args:
    t: the time at the start of the step, s.
    input_times: the k >= 1 distinct times the inputs are given at, s (e.g. [t, t + dt]).
    positions: k arrays (or one (k, num_coupled, 3) array) of coupled-point positions, m.
    velocities: the same for velocities, m/s; None: zero.
    node_loads: None, or k lists (one array of shape (N+1, 3) per line, N) of external loads
        on the line nodes, held over the step at the mean of their values at its two ends.
    orientations: None (no rotation), or k arrays (or one (k, num_coupled, 3, 3) array) of
        the vessel's orientations; inside the step those of the input at t are held.
    n: the step number (informational).
    bodies: None (held at Module.inputs' motions) or k lists of the coupled bodies' and rods'
        motions (see the class docstring).

The coupled points move linearly from the inputs at t to those at t + dt over the step. The
inputs at t + dt become Module.inputs.
)doc")
      .def("calc_output", &Module::calc_output, "t"_a, "positions"_a, "velocities"_a = py::none(),
           py::kw_only(), "node_loads"_a = py::none(), "orientations"_a = py::none(),
           "bodies"_a = py::none(), R"doc(
CalcOutput: the outputs at (t, u, x); the states are not modified.

Args:
    t: time, s.
    positions, velocities: the inputs u at t, shape (num_coupled, 3) or (3 num_coupled,);
        velocities None: zero.
    node_loads: None or one (N+1, 3) array per line, N.
    orientations: None or the vessel's orientations, shape (num_coupled, 3, 3).
    bodies: None (the current inputs' motions, Module.inputs) or the motions of the coupled
        bodies and rods (see the class docstring).

Returns:
    ModuleOutputs
)doc")
      .def("state_derivative", &Module::state_derivative, "t"_a, "positions"_a,
           "velocities"_a = py::none(), py::kw_only(), "node_loads"_a = py::none(),
           "orientations"_a = py::none(), "bodies"_a = py::none(),
           "CalcContStateDeriv: dx/dt at (t, u, x) as a new array (the layout of states).")
      .def("linearize", &Module::linearize, "t"_a, "positions"_a, "velocities"_a = py::none(),
           py::kw_only(), "node_loads"_a = py::none(), "orientations"_a = py::none(),
           "relative_step"_a = 1e-6, "bodies"_a = py::none(), R"doc(
Linearizes the module at (t, u, x) by central differences (each entry v of x and u perturbed
by +-relative_step * max(1, |v|)). The states are not modified.

Returns:
    Linearization
)doc")
      .def("save_checkpoint", &Module::save_checkpoint, "t"_a, R"doc(
The complete state of the run at time t (the current inputs, states x and z, the format
version, the model identity and the coupling step) as bytes ending in a checksum.
)doc")
      .def("restore_checkpoint", &Module::restore_checkpoint, "data"_a, R"doc(
Restores bytes from save_checkpoint() (of a module with the same model) and returns their time
t. Continuing from it with the same inputs is bit-identical to the uninterrupted run.

Raises:
    moorsim.InputError: corrupt data, another format version or another model.
)doc")
      .def("save_checkpoint_file", &Module::save_checkpoint_file, "path"_a, "t"_a,
           "save_checkpoint() into a file.")
      .def("restore_checkpoint_file", &Module::restore_checkpoint_file, "path"_a,
           "restore_checkpoint() from a file; returns t.")
      .def_static(
          "checkpoint_info",
          [](const py::bytes& data) {
            using namespace pybind11::literals;
            const std::string s = data;
            const module::CheckpointInfo i =
                module::read_checkpoint_info(std::span<const std::uint8_t>(
                    reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
            return py::dict("version"_a = i.version, "model_identity"_a = i.model_identity,
                            "time"_a = i.time, "coupling_step"_a = i.coupling_step,
                            "state_size"_a = i.state_size, "coupled_points"_a = i.coupled_points);
          },
          "data"_a,
          "The header of a checkpoint (a dict: version, model_identity, time, coupling_step, "
          "state_size, coupled_points) after verifying its format and checksum.")
      .def("end", &Module::end,
           "End: releases everything the instance holds; later calls raise moorsim.Error.")
      .def_property("states", &Module::states, &Module::set_states,
                    "The continuous states x (per line the interior node positions then "
                    "velocities, then per free point its position and velocity), m and m/s. "
                    "Reading gives a copy; assigning an array of the same size replaces them.")
      .def_property_readonly(
          "inputs",
          [](const Module& s) {
            s.check_alive();
            const auto& u = s.current_inputs();
            return py::make_tuple(copy_rows(u.coupled.positions), copy_rows(u.coupled.velocities));
          },
          "The current inputs u as (positions, velocities), each (num_coupled, 3) (copies): those "
          "of init() or of the end of the last update_states().")
      .def_property_readonly(
          "orientations",
          [](const Module& s) {
            s.check_alive();
            return copy_rotations(s.current_inputs().coupled.orientations,
                                  s.parameters().model->coupled_points().size());
          },
          "The orientations of the current inputs u: shape (num_coupled, 3, 3), vessel-to-world "
          "rotation matrices (a copy; the identity when they have none).")
      .def_property_readonly(
          "coupling_step",
          [](const Module& s) {
            s.check_alive();
            return s.parameters().options.coupling_step;
          },
          "The coupling step dt, s.")
      .def_property_readonly(
          "model_identity",
          [](const Module& s) {
            s.check_alive();
            return s.parameters().model_identity;
          },
          "The 64-bit hash of everything in the model that affects its motion.")
      .def_property_readonly(
          "channel_names", [](const Module& s) { return s.channel_names(); },
          "Names of the output channels, in the order of ModuleOutputs.channel_values.")
      .def_property_readonly(
          "relaxation",
          [](const Module& s) {
            using namespace pybind11::literals;
            const InitialConditionSummary& i = s.init_output().initial;
            return py::dict("relaxed"_a = i.relaxed, "converged"_a = i.converged(),
                            "simulated_time"_a = i.simulated_time,
                            "lines_straight"_a = i.lines_straight, "message"_a = i.message);
          },
          "Summary of init()'s initial condition: relaxed, converged, simulated_time (s), "
          "lines_straight, message.")
      .def_property_readonly(
          "system", [](const Module& s) { return std::const_pointer_cast<SystemData>(s.system()); },
          "The System simulated.");
}

}  // namespace moorsim::python
