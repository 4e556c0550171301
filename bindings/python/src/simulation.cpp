// moorsim Python bindings: the lumped-mass model in time - System.simulate() over a whole
// prescribed motion (SimulationOutput) and Simulation for step-by-step use.
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "common.hpp"
#include "moorsim/driver.hpp"
#include "moorsim/run_loop.hpp"

namespace moorsim::python {
namespace {

using Vec3 = Eigen::Vector3d;

// Strictly increasing finite times, at least `minimum` of them.
CArray check_times(const py::handle& times, std::size_t minimum) {
  CArray t = doubles(times, "times");
  if (t.ndim() != 1 || t.shape(0) < static_cast<py::ssize_t>(minimum)) {
    throw InputError(fmt::format("times: expected a 1-D array of at least {} values", minimum));
  }
  for (py::ssize_t k = 0; k < t.shape(0); ++k) {
    if (!std::isfinite(t.at(k)))
      throw InputError(fmt::format("times[{}]: expected a finite number, got {}", k, t.at(k)));
    if (k > 0 && !(t.at(k) > t.at(k - 1))) {
      throw InputError(
          fmt::format("times[{}] = {} does not follow times[{}] = {}: times must "
                      "increase strictly",
                      k, t.at(k), k - 1, t.at(k - 1)));
    }
  }
  return t;
}

// A (samples, coupled) table of 3-vectors from an array of shape (samples, 3 coupled) or
// (samples, coupled, 3).
std::vector<std::vector<Vec3>> point_series(const py::handle& array, std::size_t samples,
                                            std::size_t coupled, const char* what) {
  const CArray a = doubles(array, what);
  const auto n = static_cast<py::ssize_t>(samples), c = static_cast<py::ssize_t>(coupled);
  const bool ok = (a.ndim() == 2 && a.shape(0) == n && a.shape(1) == 3 * c) ||
                  (a.ndim() == 3 && a.shape(0) == n && a.shape(1) == c && a.shape(2) == 3);
  if (!ok) {
    std::string shape;
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
      shape += fmt::format("{}{}", k == 0 ? "" : ", ", a.shape(k));
    if (a.ndim() == 1) shape += ",";
    throw InputError(fmt::format(
        "{}: expected shape ({}, {}) or ({}, {}, 3): one row per time, x y z of each of the {} "
        "coupled points; got ({})",
        what, n, 3 * c, n, c, c, shape));
  }
  std::vector<std::vector<Vec3>> out(samples, std::vector<Vec3>(coupled));
  const double* d = a.data();
  for (std::size_t i = 0; i < samples; ++i) {
    for (std::size_t p = 0; p < coupled; ++p) {
      for (int k = 0; k < 3; ++k) {
        const double v = d[(i * coupled + p) * 3 + static_cast<std::size_t>(k)];
        if (!std::isfinite(v)) {
          throw InputError(
              fmt::format("{}[{}]: coupled point {} coordinate {}: expected a "
                          "finite number, got {}",
                          what, i, p, k, v));
        }
        out[i][p][k] = v;
      }
    }
  }
  return out;
}

py::dict relaxation_dict(const InitialConditionSummary& s) {
  using namespace pybind11::literals;
  return py::dict("relaxed"_a = s.relaxed, "converged"_a = s.converged(),
                  "simulated_time"_a = s.simulated_time, "lines_straight"_a = s.lines_straight,
                  "message"_a = s.message);
}

// The initial state shared by simulate() and Simulation: catenary shapes with the coupled points
// at `positions` at rest (the vessel at `orientations`, none: unturned), the deck's dynamic
// relaxation when asked (stepping as coupling steps of `dt` would), then the coupled velocities
// set and the state re-evaluated at `time`.
DynamicState start(const DynamicModel& model, const Deck& deck, const std::vector<Vec3>& positions,
                   const std::vector<Vec3>* velocities, bool relax, double dt, double time,
                   InitialConditionSummary& initial,
                   const std::vector<Eigen::Matrix3d>& orientations) {
  CoupledKinematics k;
  k.positions = positions;
  k.velocities.assign(positions.size(), Vec3::Zero());
  k.orientations = orientations;
  DynamicState state = model.make_state(k, &initial);
  if (relax && deck.dynamics.initial_condition != InitialCondition::Catenary) {
    const int straight = initial.lines_straight;
    initial = model.initialize(state, dt);
    initial.lines_straight = straight;
  }
  if (velocities != nullptr) state.coupled.velocities = *velocities;
  state.time = time;
  model.evaluate(state);
  return state;
}

// --- Whole runs ----------------------------------------------------------------------------------

struct SimulationOutput {
  std::vector<std::string> names, units;
  Eigen::VectorXd time;
  Eigen::MatrixXd values;  ///< (times, channels), column-major: every channel is contiguous
  InitialConditionSummary initial;
  double mooring_time_step = 0.0;
};

int column_of(const SimulationOutput& o, const std::string& name) {
  const std::string key = channel_header_name(name);
  for (std::size_t c = 0; c < o.names.size(); ++c) {
    if (o.names[c] == key) return static_cast<int>(c);
  }
  return -1;
}

py::array channel_view(py::object self, int c) {
  const auto& o = self.cast<const SimulationOutput&>();
  return view(
      o.values.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(o.values.rows()),
      {o.values.rows()}, {1}, self);
}

// --- Step by step --------------------------------------------------------------------------------

// The steps go through the one run loop (moorsim/run_loop.hpp), as `moorsim run` and a coupled
// code's module instance take them.
class Simulation {
 public:
  Simulation(std::shared_ptr<SystemData> system, const py::object& positions,
             const py::object& velocities, bool relax, double time, const py::object& orientations,
             const std::optional<double>& dt)
      : system_(std::move(system)),
        shared_model_(
            std::make_shared<const DynamicModel>(system_->deck.system, system_->deck.dynamics)),
        model_(*shared_model_) {
    if (!std::isfinite(time)) throw InputError(fmt::format("time: expected a finite number"));
    const std::size_t nc = model_.coupled_points().size();
    const std::vector<Vec3> p = positions.is_none()
                                    ? coupled_positions(system_->deck.system, Vector6d::Zero())
                                    : points_from(positions, nc, "positions");
    std::vector<Vec3> v;
    if (!velocities.is_none()) v = points_from(velocities, nc, "velocities");
    std::vector<Eigen::Matrix3d> r;
    if (!orientations.is_none())
      r = rotations_from(orientations, system_->deck.system, "orientations");
    channels_ = output_channels(system_->deck);
    py::gil_scoped_release release;
    const double dt_relax = dt ? *dt : model_.mooring_step();
    loop_.emplace(shared_model_,
                  start(model_, system_->deck, p, velocities.is_none() ? nullptr : &v, relax,
                        dt_relax, time, initial_, r),
                  dt_relax);
  }

  py::array orientations() const {
    return copy_rotations(state().coupled.orientations, model_.coupled_points().size());
  }

  // New orientations at the current time (None: none); the state is re-evaluated with them.
  void set_orientations(const py::object& orientations) {
    std::vector<Eigen::Matrix3d> r;
    if (!orientations.is_none())
      r = rotations_from(orientations, system_->deck.system, "orientations");
    loop_->set_orientations(std::move(r));
  }

  py::array step(double dt, const py::object& positions, const py::object& velocities,
                 const py::object& orientations) {
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw InputError(fmt::format("dt: expected a positive number, got {}", dt));
    const std::size_t nc = model_.coupled_points().size();
    CoupledKinematics next;
    next.positions = points_from(positions, nc, "positions");
    if (velocities.is_none()) {
      next.velocities.resize(nc);
      for (std::size_t k = 0; k < nc; ++k)
        next.velocities[k] = (next.positions[k] - state().coupled.positions[k]) / dt;
    } else {
      next.velocities = points_from(velocities, nc, "velocities");
    }
    // None: the current orientations are held (an empty `next.orientations` keeps them).
    if (!orientations.is_none())
      next.orientations = rotations_from(orientations, system_->deck.system, "orientations");
    {
      py::gil_scoped_release release;
      loop_->step(state().time, next, dt);
    }
    return coupled_forces();
  }

  py::array coupled_moments() const {
    // A clamped end passes its bending moment to its point: +m_0 at end A, -m_N at end B.
    const auto& lines = model_.lines();
    std::vector<Vec3> m;
    for (const int i : model_.coupled_points()) {
      Vec3 sum = Vec3::Zero();
      for (std::size_t l = 0; l < lines.size(); ++l) {
        const auto& mom = state().results().node_moments[l];
        if (lines[l].end_a.condition == EndCondition::Clamped && lines[l].anchor == i)
          sum += mom.front();
        if (lines[l].end_b.condition == EndCondition::Clamped && lines[l].fairlead == i)
          sum -= mom.back();
      }
      m.push_back(sum);
    }
    return copy_rows(m);
  }

  py::array coupled_forces() const {
    std::vector<Vec3> f;
    for (const int i : model_.coupled_points())
      f.push_back(state().results().point_forces[static_cast<std::size_t>(i)]);
    return copy_rows(f);
  }

  py::array end_tensions(bool fairlead) const {
    py::array_t<double> out(static_cast<py::ssize_t>(state().results().node_forces.size()));
    for (std::size_t l = 0; l < state().results().node_forces.size(); ++l) {
      const auto& f = state().results().node_forces[l];
      out.mutable_at(static_cast<py::ssize_t>(l)) = (fairlead ? f.back() : f.front()).norm();
    }
    return out;
  }

  py::dict channels() const {
    py::dict d;
    for (const OutputChannel& c : channels_)
      d[py::str(channel_header_name(c.name))] = model_.channel_value(state(), c);
    return d;
  }

  std::size_t line(py::ssize_t index) const {
    const auto n = static_cast<py::ssize_t>(state().results().node_positions.size());
    if (index < 0) index += n;
    if (index < 0 || index >= n) {
      throw py::index_error(
          fmt::format("line index {} out of range for {} line{}", index, n, n == 1 ? "" : "s"));
    }
    return static_cast<std::size_t>(index);
  }

  const SystemPtr& system() const { return system_; }
  const DynamicModel& model() const { return model_; }
  const DynamicState& state() const { return loop_->state(); }
  const InitialConditionSummary& initial() const { return initial_; }

 private:
  SystemPtr system_;
  std::shared_ptr<const DynamicModel> shared_model_;
  const DynamicModel& model_;
  std::optional<RunLoop> loop_;  // made once the start state is
  InitialConditionSummary initial_;
  std::vector<OutputChannel> channels_;
};

py::array finite_difference_velocities(const py::object& times, const py::object& positions) {
  const CArray t = check_times(times, 2);
  const CArray p = doubles(positions, "positions");
  if (p.ndim() < 1 || p.shape(0) != t.shape(0)) {
    throw InputError(fmt::format("positions: expected {} rows, one per time", t.shape(0)));
  }
  const auto n = static_cast<std::size_t>(t.shape(0));
  const auto width = static_cast<std::size_t>(p.size()) / n;
  // Treat the trailing dimensions as one row of `width` values, 3 at a time where possible.
  py::array_t<double> out(std::vector<py::ssize_t>(p.shape(), p.shape() + p.ndim()));
  double* o = out.mutable_data();
  const double* d = p.data();
  const double* tt = t.data();
  for (std::size_t j = 0; j < width; ++j) {
    const auto at = [&](std::size_t i) { return d[i * width + j]; };
    o[j] = (at(1) - at(0)) / (tt[1] - tt[0]);
    o[(n - 1) * width + j] = (at(n - 1) - at(n - 2)) / (tt[n - 1] - tt[n - 2]);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h1 = tt[i] - tt[i - 1], h2 = tt[i + 1] - tt[i];
      o[i * width + j] = (h1 * h1 * at(i + 1) - h2 * h2 * at(i - 1) + (h2 * h2 - h1 * h1) * at(i)) /
                         (h1 * h2 * (h1 + h2));
    }
  }
  return out;
}

}  // namespace

py::object simulate(const std::shared_ptr<SystemData>& system, const py::object& times,
                    const py::object& positions, const py::object& velocities, bool relax,
                    const py::object& orientations, const py::object& progress) {
  const Deck& deck = system->deck;
  const CArray t = check_times(times, 2);
  const auto n = static_cast<std::size_t>(t.shape(0));
  const auto shared_model = std::make_shared<const DynamicModel>(deck.system, deck.dynamics);
  const DynamicModel& model = *shared_model;
  const std::size_t nc = model.coupled_points().size();
  const auto p = point_series(positions, n, nc, "positions");
  const auto v = point_series(velocities.is_none() ? py::object(finite_difference_velocities(
                                                         t, doubles(positions, "positions")))
                                                   : velocities,
                              n, nc, "velocities");
  std::vector<std::vector<Eigen::Matrix3d>> r(n);
  if (!orientations.is_none()) r = rotation_series(orientations, n, deck.system, "orientations");
  const std::vector<OutputChannel> channels = output_channels(deck);

  SimulationOutput out;
  for (const OutputChannel& c : channels) {
    out.names.push_back(channel_header_name(c.name));
    out.units.push_back(c.unit.empty() ? "(-)" : c.unit);
  }
  out.time = Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(n));
  out.values.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(channels.size()));
  out.mooring_time_step = model.substep(out.time[1] - out.time[0]);
  // moorsim.progress turns `progress` into a callable (a bar, the caller's) or None. It is called
  // with the GIL held: at the start (the relaxation may be long), after the first step (where the
  // estimate of the time left starts), at most every kProgressInterval after, and at the end.
  const py::object report =
      py::module_::import("moorsim.progress").attr("resolve")(progress, "simulate");
  constexpr auto kProgressInterval = std::chrono::milliseconds(100);
  auto last_report = std::chrono::steady_clock::now();
  const auto report_at = [&](std::size_t k) {
    if (report.is_none()) return;
    const auto now = std::chrono::steady_clock::now();
    if (k > 1 && k + 1 < n && now - last_report < kProgressInterval) return;
    last_report = now;
    py::gil_scoped_acquire gil;
    report(static_cast<double>(k) / static_cast<double>(n - 1));
  };
  try {
    if (!report.is_none()) report(0.0);
    py::gil_scoped_release release;
    DynamicState state = start(model, deck, p[0], &v[0], relax, out.time[1] - out.time[0],
                               out.time[0], out.initial, r[0]);
    for (std::size_t c = 0; c < channels.size(); ++c)
      out.values(0, static_cast<Eigen::Index>(c)) = model.channel_value(state, channels[c]);
    // The steps through the one run loop (moorsim/run_loop.hpp), the rows from its outputs.
    RunLoop loop(shared_model, std::move(state), out.time[1] - out.time[0], channels);
    CoupledKinematics next;
    for (std::size_t k = 1; k < n; ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      next.positions = p[k];
      next.velocities = v[k];
      next.orientations = r[k];
      // To time[k] exactly, free of round-off.
      loop.step(out.time[i - 1], next, out.time[i] - out.time[i - 1], out.time[i]);
      const std::vector<double>& row = loop.outputs().channels;
      for (std::size_t c = 0; c < channels.size(); ++c)
        out.values(i, static_cast<Eigen::Index>(c)) = row[c];
      report_at(k);
    }
  } catch (...) {
    // End the bar's line, so that the traceback starts on a line of its own.
    if (py::hasattr(report, "close")) report.attr("close")();
    throw;
  }
  return py::cast(std::move(out));
}

void bind_simulation(py::module_& m) {
  using namespace pybind11::literals;

  m.def("finite_difference_velocities", &finite_difference_velocities, "times"_a, "positions"_a,
        R"doc(
Velocities of sampled positions: numpy.gradient(positions, times, axis=0).

Second-order central differences at interior samples (exact for quadratic motion, also with
uneven steps), first-order one-sided differences at the first and last samples. This is what
System.simulate() uses when it is given no velocities.

Args:
    times: 1-D strictly increasing array of n >= 2 times, s.
    positions: array with n rows (any trailing shape), m.

Returns:
    numpy.ndarray of the shape of positions, m/s (a new array).
)doc");

  m.def("build_up_ramp", py::vectorize(&moorsim::build_up_ramp), "r"_a, R"doc(
OrcaFlex's build-up ramp factor R(r) = r^3 (6 r^2 - 15 r + 10), elementwise.

r, the share of the ramp completed, is clamped to [0, 1]. R rises monotonically from 0 to 1 with
zero slope and curvature at both ends, so positions p0 + R((t - t0) / T) (p(t) - p0) start at p0 at
rest and join p(t) at t0 + T with continuous velocity and acceleration: how OrcaFlex builds a vessel
time history up, and what `moorsim simulate --ramp T` does (docs/theory.md, (D26c)).

Args:
    r: float or array of floats.

Returns:
    float or numpy.ndarray of the shape of r.
)doc");

  py::class_<SimulationOutput>(m, "SimulationOutput", R"doc(
The time series of a System.simulate() run.

time and every channel array are read-only views of the output's own storage (no copy): values
is a (len(time), len(names)) Fortran-ordered array whose columns are the channels.
)doc")
      .def_property_readonly(
          "time",
          [](py::object self) { return view(self.cast<const SimulationOutput&>().time, self); },
          "Output times, s (the times given to simulate()).")
      .def_property_readonly(
          "names", [](const SimulationOutput& o) { return o.names; },
          "Channel names in MoorDyn's .MD.out spelling (FAIRTEN1, P4FX, ...), in column order.")
      .def_property_readonly(
          "units", [](const SimulationOutput& o) { return o.units; },
          "Channel units, \"(N)\", \"(m)\", ... in column order.")
      .def_property_readonly(
          "channels",
          [](py::object self) {
            const auto& o = self.cast<const SimulationOutput&>();
            py::dict d;
            for (std::size_t c = 0; c < o.names.size(); ++c)
              d[py::str(o.names[c])] = channel_view(self, static_cast<int>(c));
            return d;
          },
          "A dict channel name -> 1-D array of its values at the output times (views).")
      .def_property_readonly(
          "values",
          [](py::object self) {
            const auto& o = self.cast<const SimulationOutput&>();
            return view(o.values.data(), {o.values.rows(), o.values.cols()}, {1, o.values.rows()},
                        self);
          },
          "All channels: shape (len(time), len(names)).")
      .def_property_readonly(
          "relaxation", [](const SimulationOutput& o) { return relaxation_dict(o.initial); },
          "Summary of the initial condition: relaxed, converged, simulated_time (s), "
          "lines_straight (lines that started straight), message.")
      .def_property_readonly(
          "mooring_time_step", [](const SimulationOutput& o) { return o.mooring_time_step; },
          "The mooring step used for the first interval, s (dtM reduced so that it divides the "
          "interval).")
      .def(
          "__getitem__",
          [](py::object self, const std::string& name) {
            const int c = column_of(self.cast<const SimulationOutput&>(), name);
            if (c < 0) throw py::key_error(name);
            return channel_view(self, c);
          },
          "name"_a,
          "The values of one channel (a view). The name is matched case-insensitively, and the "
          "deck's spelling works too (Con4Fx for P4FX). Raises KeyError for an unknown name.")
      .def(
          "unit",
          [](const SimulationOutput& o, const std::string& name) {
            const int c = column_of(o, name);
            if (c < 0) throw py::key_error(name);
            return o.units[static_cast<std::size_t>(c)];
          },
          "name"_a,
          "The unit of one channel, \"(N)\", \"(m)\", ... (matched as by __getitem__; KeyError "
          "for an unknown name).")
      .def(
          "__contains__",
          [](const SimulationOutput& o, const std::string& name) {
            return column_of(o, name) >= 0;
          },
          "name"_a, "True when the output has that channel (matched as by __getitem__).")
      .def("__repr__", [](const SimulationOutput& o) {
        return fmt::format("<moorsim.SimulationOutput {} times, {} channels>", o.time.size(),
                           o.names.size());
      });

  py::class_<Simulation>(m, "Simulation", R"doc(
A lumped-mass simulation advanced step by step, as a coupled platform code drives it.

Simulation(system, positions=None, velocities=None, relax=True, time=0.0)

Simulation(system, positions=None, velocities=None, *, relax=True, time=0.0, orientations=None,
           dt=None)

The state starts on the lines' catenary shapes with the coupled points at `positions` (shape
(num_coupled, 3) or (3 num_coupled,), world frame, m; None: the deck positions, i.e. the vessel
at zero offset), at rest. With relax true and a deck that asks for it (TmaxIC > 0), the deck's
dynamic relaxation runs with the points held, taking the mooring steps that step(dt) takes (dt:
the coupling step the run will use, s; None: the deck's dtM, as stepping by dtM would). The
coupled points then get `velocities` (m/s;
None: zero) and the clock is set to `time`. Each step() then advances the state by dt with the
coupled points moving linearly to the given positions.

`orientations` is the vessel's orientation at each coupled point, shape (num_coupled, 3, 3): per
point the vessel-to-world rotation matrix R (orientations[k] @ d is the world direction of the
vessel-frame direction d; System.coupled_orientations(offset) gives it for a vessel offset).
It turns the line ends clamped at vessel points, whose deck directions (LINE ENDS) are in the
vessel frame; None: no rotation. Each R must be finite, orthonormal within 1e-6 and have
determinant +1. It is held until step() or the orientations property changes it.

node_positions(), node_velocities(), node_forces(), segment_tensions(), point_positions,
point_forces, coupled_positions and state_vector are live read-only views of the simulation's
state (no copy): they change with every step(); copy them (numpy.array(a)) to keep a snapshot.
step(), coupled_forces(), fairlead_tensions() and anchor_tensions() return new arrays.

Raises:
    moorsim.InputError: bad positions, velocities or orientations, or a deck the dynamic model
        rejects.
)doc")
      .def(py::init<std::shared_ptr<SystemData>, const py::object&, const py::object&, bool, double,
                    const py::object&, const std::optional<double>&>(),
           "system"_a, "positions"_a = py::none(), "velocities"_a = py::none(), py::kw_only(),
           "relax"_a = true, "time"_a = 0.0, "orientations"_a = py::none(), "dt"_a = py::none(),
           "Starts a simulation of `system` (see the class docstring for the arguments).")
      .def("step", &Simulation::step, "dt"_a, "positions"_a, "velocities"_a = py::none(),
           py::kw_only(), "orientations"_a = py::none(), R"doc(
Advances the state by dt with the coupled points moving linearly to new positions.

Args:
    dt: the coupling step, s (> 0); cut into mooring steps of at most the deck's dtM.
    positions: the coupled points' world positions at the end of the step, m: shape
        (num_coupled, 3) or (3 num_coupled,).
    velocities: their velocities there, m/s, same shape; None: (positions - the positions
        before the step) / dt.
    orientations: the vessel's orientations at the end of the step, shape (num_coupled, 3, 3)
        (see the class docstring); inside the step those at its start are held. None: the
        current ones are kept.

Returns:
    numpy.ndarray of shape (num_coupled, 3): the net force of the lines on each coupled point
    at the end of the step, N (a new array).

Raises:
    moorsim.InputError: bad dt or shapes, non-finite values.
    moorsim.SolverError: the state became non-finite (the message names the line, node, time
        and the largest stable mooring step); the simulation is then unusable.
)doc")
      .def_property_readonly(
          "time", [](const Simulation& s) { return s.state().time; }, "Current time, s.")
      .def_property_readonly(
          "system",
          [](const Simulation& s) { return std::const_pointer_cast<SystemData>(s.system()); },
          "The System simulated.")
      .def_property_readonly(
          "relaxation", [](const Simulation& s) { return relaxation_dict(s.initial()); },
          "Summary of the initial condition: relaxed, converged, simulated_time (s), "
          "lines_straight, message.")
      .def(
          "mooring_time_step", [](const Simulation& s, double dt) { return s.model().substep(dt); },
          "dt"_a, "The mooring step a coupling step of dt seconds is cut into, s.")
      .def(
          "stable_time_step",
          [](const Simulation& s) {
            std::string term;
            const double h = s.model().stable_step_estimate(&term);
            return py::make_tuple(h, term);
          },
          "(step, limiting term): the largest stable explicit mooring step estimated from the "
          "stiff terms, s, and which term limits it.")
      .def("coupled_forces", &Simulation::coupled_forces,
           "Net force of the lines on each coupled point now, N: shape (num_coupled, 3) (a new "
           "array).")
      .def("coupled_moments", &Simulation::coupled_moments,
           "Moment of the lines on each coupled point now, N m, world frame: the bending moments "
           "of the line ends clamped there (zero for pinned ends and lines without bending "
           "stiffness); shape (num_coupled, 3) (a new array).")
      .def_property(
          "orientations", &Simulation::orientations, &Simulation::set_orientations,
          "The vessel's orientation at each coupled point now: shape (num_coupled, 3, 3), the "
          "vessel-to-world rotation matrices (a copy; the identity when none are set). Assigning "
          "an array of that shape, or None to clear them, sets them at the current time and "
          "re-evaluates the state's outputs (the states themselves do not change). Raises "
          "moorsim.InputError for another shape or a matrix that is not a rotation.")
      .def(
          "fairlead_tensions", [](const Simulation& s) { return s.end_tensions(true); },
          "Tension at end B (fairlead end) of each line now: the magnitude of the net force on "
          "the end node, N (a new array, one value per line).")
      .def(
          "anchor_tensions", [](const Simulation& s) { return s.end_tensions(false); },
          "Tension at end A (anchor end) of each line now, N (a new array).")
      .def("channels", &Simulation::channels,
           "The output channels of System.output_channels now: a dict name -> value.")
      .def(
          "node_positions",
          [](py::object self, py::ssize_t line) {
            const auto& s = self.cast<const Simulation&>();
            return view(s.state().results().node_positions[s.line(line)], self);
          },
          "line"_a,
          "Positions of the nodes of a line (0-based index), node 0 at end A: a live view of "
          "shape (N+1, 3), m.")
      .def(
          "node_velocities",
          [](py::object self, py::ssize_t line) {
            const auto& s = self.cast<const Simulation&>();
            return view(s.state().results().node_velocities[s.line(line)], self);
          },
          "line"_a, "Velocities of the nodes of a line: a live view of shape (N+1, 3), m/s.")
      .def(
          "node_forces",
          [](py::object self, py::ssize_t line) {
            const auto& s = self.cast<const Simulation&>();
            return view(s.state().results().node_forces[s.line(line)], self);
          },
          "line"_a, "Net force on each node of a line: a live view of shape (N+1, 3), N.")
      .def(
          "node_moments",
          [](py::object self, py::ssize_t line) {
            const auto& s = self.cast<const Simulation&>();
            return view(s.state().results().node_moments[s.line(line)], self);
          },
          "line"_a,
          "Bending moment vector at each node of a line (EI times the curvature vector of the "
          "spline through the nodes; zero without bending stiffness; row 0 is the root moment): "
          "a live view of shape (N+1, 3), N m, world frame.")
      .def(
          "segment_tensions",
          [](py::object self, py::ssize_t line) {
            const auto& s = self.cast<const Simulation&>();
            return view(s.state().results().segment_tensions[s.line(line)], self);
          },
          "line"_a,
          "Tension plus internal damping along each segment of a line: a live view of shape "
          "(N,), N.")
      .def_property_readonly(
          "point_positions",
          [](py::object self) {
            return view(self.cast<const Simulation&>().state().results().point_positions, self);
          },
          "World positions of every point: a live view of shape (num_points, 3), m.")
      .def_property_readonly(
          "point_forces",
          [](py::object self) {
            return view(self.cast<const Simulation&>().state().results().point_forces, self);
          },
          "Net force on every point: a live view of shape (num_points, 3), N.")
      .def_property_readonly(
          "coupled_positions",
          [](py::object self) {
            return view(self.cast<const Simulation&>().state().coupled.positions, self);
          },
          "Positions of the coupled points now: a live view of shape (num_coupled, 3), m.")
      .def_property_readonly(
          "state_vector",
          [](py::object self) { return view(self.cast<const Simulation&>().state().x, self); },
          "The continuous states (per line the interior node positions then velocities, then per "
          "free point its position and velocity): a live view.")
      .def("__repr__", [](const Simulation& s) {
        return fmt::format("<moorsim.Simulation of '{}' at t = {} s>", s.system()->source,
                           s.state().time);
      });
}

}  // namespace moorsim::python
