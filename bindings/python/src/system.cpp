// moorsim Python bindings: System (a deck read into a validated model), its quasi-static solution
// (StaticsResult), the vessel stiffness and the lumped-mass equilibrium (EquilibriumResult).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "common.hpp"

namespace moorsim::python {
namespace {

// --- Reading -------------------------------------------------------------------------------------

ReadOptions read_options(std::optional<double> depth, std::optional<double> gravity,
                         std::optional<double> water_density) {
  ReadOptions o;
  o.depth = depth;
  o.gravity = gravity;
  o.water_density = water_density;
  return o;
}

std::shared_ptr<SystemData> from_file(const std::filesystem::path& path,
                                      std::optional<double> depth, std::optional<double> gravity,
                                      std::optional<double> water_density) {
  auto data = std::make_shared<SystemData>();
  data->source = path.string();
  data->deck = read_deck(data->source, read_options(depth, gravity, water_density));
  return data;
}

std::shared_ptr<SystemData> from_string(const std::string& text, std::optional<double> depth,
                                        std::optional<double> gravity,
                                        std::optional<double> water_density,
                                        const std::string& name,
                                        const std::optional<std::string>& format) {
  DeckFormat kind = DeckFormat::Auto;
  if (format) {
    const auto named = deck_format_from_name(*format);
    if (!named || *named == DeckFormat::Auto)
      throw InputError(fmt::format("format: expected 'map', 'moordyn' or None, got '{}'", *format));
    kind = *named;
  }
  auto data = std::make_shared<SystemData>();
  data->source = name;
  data->deck = parse_deck(text, name, kind, read_options(depth, gravity, water_density));
  return data;
}

const char* kind_name(PointKind kind) {
  switch (kind) {
    case PointKind::Fixed:
      return "fixed";
    case PointKind::Vessel:
      return "vessel";
    case PointKind::Free:
      return "free";
  }
  return "";
}

// --- Statics -------------------------------------------------------------------------------------

// The quasi-static solution at one vessel offset, with the per-line results gathered into arrays.
struct StaticsResult {
  SystemPtr system;
  Vector6d offset = Vector6d::Zero();
  StaticsSummary summary;
  std::vector<LineStatics> lines;
  Eigen::VectorXd fairlead_tension, anchor_tension, horizontal_tension, vertical_force,
      seabed_length;
  Eigen::VectorXd tension_over_mbl;  // largest tension over the line type's MBL (NaN: unknown)
  RowMatrixX3d fairlead_force, anchor_force, fairlead_position, anchor_position;
  std::vector<Eigen::Vector3d> point_positions, point_forces;
  Vector6d vessel_load = Vector6d::Zero();
};

StaticsOptions statics_options(const Deck& deck, std::optional<double> force_tolerance,
                               std::optional<int> max_iterations) {
  StaticsOptions o = deck.statics;
  if (force_tolerance) o.force_tolerance = *force_tolerance;
  if (max_iterations) o.max_iterations = *max_iterations;
  o.validate();
  return o;
}

// Solves the network; InputError when a precondition of the solve fails (as the CLI reports it).
StaticsState solve(const SystemData& data, const Vector6d& offset, const StaticsOptions& options) {
  StaticsState state = make_statics_state(data.deck.system);
  solve_statics(data.deck.system, pose_from_offset(offset), state, options);
  if (state.results().summary.status == SolverStatus::InvalidInput) {
    throw InputError(fmt::format("{}: statics: {}", data.source,
                                 state.results().summary.message.empty()
                                     ? std::string("invalid input")
                                     : state.results().summary.message));
  }
  return state;
}

StaticsResult statics(const std::shared_ptr<SystemData>& data, const py::object& offset,
                      std::optional<double> force_tolerance, std::optional<int> max_iterations) {
  StaticsResult r;
  r.system = data;
  r.offset = offset_from(offset);
  const StaticsOptions options = statics_options(data->deck, force_tolerance, max_iterations);
  StaticsState state = solve(*data, r.offset, options);
  r.summary = state.results().summary;
  const std::vector<LineStretch> stretch = line_stretch(data->deck.system, state);
  r.lines = std::move(state.results().lines);
  const auto n = static_cast<Eigen::Index>(r.lines.size());
  for (Eigen::VectorXd* v : {&r.fairlead_tension, &r.anchor_tension, &r.horizontal_tension,
                             &r.vertical_force, &r.seabed_length, &r.tension_over_mbl})
    v->resize(n);
  for (RowMatrixX3d* m :
       {&r.fairlead_force, &r.anchor_force, &r.fairlead_position, &r.anchor_position})
    m->resize(n, 3);
  for (Eigen::Index l = 0; l < n; ++l) {
    const LineStatics& s = r.lines[static_cast<std::size_t>(l)];
    r.fairlead_tension[l] = s.catenary.tension_b();
    r.anchor_tension[l] = s.catenary.tension_a();
    // H and V as the command-line tool reports them: H = |horizontal force|, V = Fz of the force
    // on the fairlead (negative when the line pulls it down).
    r.horizontal_tension[l] = std::hypot(s.force_on_fairlead.x(), s.force_on_fairlead.y());
    r.vertical_force[l] = s.force_on_fairlead.z();
    r.seabed_length[l] = s.catenary.seabed_length;
    r.tension_over_mbl[l] = stretch[static_cast<std::size_t>(l)].tension_over_mbl();
    r.fairlead_force.row(l) = s.force_on_fairlead.transpose();
    r.anchor_force.row(l) = s.force_on_anchor.transpose();
    r.fairlead_position.row(l) = s.fairlead_position.transpose();
    r.anchor_position.row(l) = s.anchor_position.transpose();
  }
  r.point_positions = std::move(state.point_positions);
  r.point_forces = std::move(state.results().point_forces);
  r.vessel_load = state.results().vessel_load;
  return r;
}

std::size_t line_index(std::size_t count, py::ssize_t index) {
  const auto n = static_cast<py::ssize_t>(count);
  if (index < 0) index += n;
  if (index < 0 || index >= n) {
    throw py::index_error(
        fmt::format("line index {} out of range for {} line{}", index, n, n == 1 ? "" : "s"));
  }
  return static_cast<std::size_t>(index);
}

// Samples of line `l` of a solved state: the catenary problem is set up as the network solver set
// it up (moorsim/statics.hpp), from the solved end positions.
std::vector<CatenaryProfileSample> profile(const StaticsResult& r, std::size_t l, int samples) {
  if (samples < 2) throw InputError(fmt::format("samples: expected >= 2, got {}", samples));
  const System& system = r.system->deck.system;
  const Line& line = system.lines[l];
  const LineType& type = system.line_types[static_cast<std::size_t>(line.type)];
  const LineStatics& s = r.lines[l];
  const Eigen::Vector3d d = s.fairlead_position - s.anchor_position;
  CatenaryProblem p;
  p.horizontal_span = std::hypot(d.x(), d.y());
  p.vertical_span = d.z();
  p.unstretched_length = line.unstretched_length;
  p.axial_stiffness = type.axial_stiffness;
  p.weight_per_length = type.submerged_weight_per_length(system.environment);
  p.seabed_friction = type.seabed_friction;
  p.linear_spring = line.linear_spring;
  p.seabed_clearance = line.omit_contact
                           ? std::numeric_limits<double>::infinity()
                           : std::max(s.anchor_position.z() + system.environment.depth, 0.0);
  return catenary_profile(p, s.catenary, samples);
}

py::array line_profile(const StaticsResult& r, py::ssize_t index, int samples) {
  const std::size_t l = line_index(r.lines.size(), index);
  const auto prof = profile(r, l, samples);
  if (prof.empty()) {
    throw SolverError(fmt::format("line {}: no profile (the line solve failed: {})",
                                  r.system->deck.system.lines[l].id, r.lines[l].catenary.message));
  }
  const LineStatics& s = r.lines[l];
  std::vector<Eigen::Vector3d> xyz;
  for (const CatenaryProfileSample& q : prof) {
    xyz.push_back(s.anchor_position + q.horizontal * s.horizontal_direction +
                  q.vertical * Eigen::Vector3d::UnitZ());
  }
  return copy_rows(xyz);
}

py::array line_profile_tension(const StaticsResult& r, py::ssize_t index, int samples) {
  const std::size_t l = line_index(r.lines.size(), index);
  const auto prof = profile(r, l, samples);
  py::array_t<double> out(static_cast<py::ssize_t>(prof.size()));
  for (std::size_t k = 0; k < prof.size(); ++k)
    out.mutable_at(static_cast<py::ssize_t>(k)) = prof[k].tension;
  return out;
}

py::array stiffness(const std::shared_ptr<SystemData>& data, const py::object& offset) {
  const Vector6d q = offset_from(offset);
  const StaticsState state = solve(*data, q, data->deck.statics);
  if (!state.results().summary.converged()) {
    throw SolverError(fmt::format(
        "{}: stiffness: the statics did not converge at the offset ({} after {} iterations, "
        "residual {:.6g} N){}{}",
        data->source, to_string(state.results().summary.status), state.results().summary.iterations,
        state.results().summary.residual, state.results().summary.message.empty() ? "" : ": ",
        state.results().summary.message));
  }
  return copy_matrix(vessel_stiffness(data->deck.system, state, data->deck.statics.line));
}

// --- Lumped-mass equilibrium ---------------------------------------------------------------------

struct EquilibriumResult {
  SystemPtr system;
  Vector6d offset = Vector6d::Zero();
  LumpedMassStaticsSummary summary;
  std::vector<std::vector<Eigen::Vector3d>> node_positions, node_forces;
  Eigen::VectorXd fairlead_tension, anchor_tension;
  std::vector<Eigen::Vector3d> point_positions, point_forces;
};

EquilibriumResult equilibrium(const std::shared_ptr<SystemData>& data, const py::object& offset,
                              std::optional<double> force_tolerance,
                              std::optional<int> max_iterations) {
  EquilibriumResult r;
  r.system = data;
  r.offset = offset_from(offset);
  LumpedMassStaticsOptions options;
  if (force_tolerance) {
    if (!(*force_tolerance > 0.0) || !std::isfinite(*force_tolerance)) {
      throw InputError(
          fmt::format("force_tolerance: expected a positive number, got {}", *force_tolerance));
    }
    options.force_tolerance = *force_tolerance;
  }
  if (max_iterations) {
    if (*max_iterations < 1)
      throw InputError(fmt::format("max_iterations: expected >= 1, got {}", *max_iterations));
    options.max_iterations = *max_iterations;
  }
  {
    py::gil_scoped_release release;
    const DynamicModel model(data->deck.system, data->deck.dynamics);
    DynamicState state = model.make_state(model.vessel_kinematics(pose_from_offset(r.offset)));
    r.summary = model.solve_static(state, options);
    r.node_positions = std::move(state.results().node_positions);
    r.node_forces = std::move(state.results().node_forces);
    r.point_positions = std::move(state.results().point_positions);
    r.point_forces = std::move(state.results().point_forces);
  }
  const auto n = static_cast<Eigen::Index>(r.node_forces.size());
  r.fairlead_tension.resize(n);
  r.anchor_tension.resize(n);
  for (Eigen::Index l = 0; l < n; ++l) {
    const auto& f = r.node_forces[static_cast<std::size_t>(l)];
    r.fairlead_tension[l] = f.back().norm();
    r.anchor_tension[l] = f.front().norm();
  }
  return r;
}

}  // namespace

void bind_system(py::module_& m) {
  using namespace pybind11::literals;

  py::class_<SystemData, std::shared_ptr<SystemData>> system(m, "System", R"doc(
A mooring system read from a MAP or MoorDyn deck: a validated, immutable model.

Make one with System.from_file() or System.from_string(). Every analysis (statics, stiffness,
equilibrium, simulate, Simulation) takes the system as it is and leaves it unchanged, so one
System can serve many analyses.

Units are SI (m, kg, s, N) and the world frame has z up with the still-water surface at z = 0
and the seabed at z = -depth. Vessel offsets are (surge, sway, heave) in m and (roll, pitch,
yaw) in degrees, applied as R = Rz(yaw) Ry(pitch) Rx(roll) about the vessel reference point.
Lines and points are indexed from 0 in deck order; line_ids and point_ids give the deck's
identifiers.
)doc");

  system
      .def_static("from_file", &from_file, "path"_a, py::kw_only(), "depth"_a = py::none(),
                  "gravity"_a = py::none(), "water_density"_a = py::none(), R"doc(
Reads a deck file (MAP or MoorDyn, recognised from its content).

Args:
    path: the deck (str or os.PathLike).
    depth: water depth in m; overrides the deck's. Required for MAP decks, which carry none.
    gravity: gravitational acceleration in m/s^2 (default: the deck's, else 9.80665).
    water_density: kg/m^3 (default: the deck's, else 1025).

Returns:
    System

Raises:
    moorsim.InputError: the file cannot be read or is malformed; the message is
        "file:line: message" and the exception's file and line attributes say where.
)doc")
      .def_static("from_string", &from_string, "text"_a, py::kw_only(), "depth"_a = py::none(),
                  "gravity"_a = py::none(), "water_density"_a = py::none(), "name"_a = "<string>",
                  "format"_a = py::none(), R"doc(
Parses deck text, exactly as from_file() reads a file with that content.

Args:
    text: the deck's content.
    depth, gravity, water_density: as for from_file().
    name: stands for the file in error messages ("name:line: message"); for a MoorDyn deck,
        its folder is where tension-strain files named in the deck are looked for.
    format: "map" or "moordyn"; None recognises the format from the content.

Returns:
    System

Raises:
    moorsim.InputError: malformed or unrecognised text.
)doc")
      .def_property_readonly(
          "format", [](const SystemData& s) { return s.deck.format; },
          "The deck format: \"map\" or \"moordyn\"; \"built\" for a system made by SystemBuilder.")
      .def_property_readonly(
          "source", [](const SystemData& s) { return s.source; },
          "The file the deck was read from, or the name given to from_string().")
      .def_property_readonly(
          "depth", [](const SystemData& s) { return s.deck.system.environment.depth; },
          "Water depth, m.")
      .def_property_readonly(
          "gravity", [](const SystemData& s) { return s.deck.system.environment.gravity; },
          "Gravitational acceleration, m/s^2.")
      .def_property_readonly(
          "water_density",
          [](const SystemData& s) { return s.deck.system.environment.water_density; },
          "Water density, kg/m^3.")
      .def_property_readonly(
          "warnings", [](const SystemData& s) { return s.deck.system.warnings; },
          "Non-fatal remarks from reading the deck (list of \"file:line: message\").")
      .def_property_readonly(
          "num_lines", [](const SystemData& s) { return s.deck.system.lines.size(); },
          "Number of lines.")
      .def_property_readonly(
          "num_points", [](const SystemData& s) { return s.deck.system.points.size(); },
          "Number of points (anchors, fairleads, free connections).")
      .def_property_readonly(
          "num_coupled",
          [](const SystemData& s) {
            return static_cast<std::size_t>(s.deck.system.count(PointKind::Vessel));
          },
          "Number of coupled (vessel) points: the rows of the positions that simulate() and "
          "Simulation take.")
      .def_property_readonly(
          "line_ids",
          [](const SystemData& s) {
            std::vector<int> ids;
            for (const Line& l : s.deck.system.lines)
              ids.push_back(l.id);
            return py::array_t<int>(static_cast<py::ssize_t>(ids.size()), ids.data());
          },
          "The deck identifiers of the lines (int array, a copy).")
      .def_property_readonly(
          "point_ids",
          [](const SystemData& s) {
            std::vector<int> ids;
            for (const Point& p : s.deck.system.points)
              ids.push_back(p.id);
            return py::array_t<int>(static_cast<py::ssize_t>(ids.size()), ids.data());
          },
          "The deck identifiers of the points (int array, a copy).")
      .def_property_readonly(
          "point_kinds",
          [](const SystemData& s) {
            std::vector<std::string> kinds;
            for (const Point& p : s.deck.system.points)
              kinds.emplace_back(kind_name(p.kind));
            return kinds;
          },
          "Per point: \"fixed\" (anchor), \"vessel\" (coupled) or \"free\".")
      .def_property_readonly(
          "coupled_point_ids",
          [](const SystemData& s) {
            std::vector<int> ids;
            for (const Point& p : s.deck.system.points) {
              if (p.kind == PointKind::Vessel) ids.push_back(p.id);
            }
            return py::array_t<int>(static_cast<py::ssize_t>(ids.size()), ids.data());
          },
          "The deck identifiers of the coupled (vessel) points, in the order of the rows of "
          "positions arrays.")
      .def_property_readonly(
          "point_positions",
          [](const SystemData& s) {
            std::vector<Eigen::Vector3d> r;
            for (const Point& p : s.deck.system.points)
              r.push_back(p.position);
            return copy_rows(r);
          },
          "The points' positions as the deck gives them, (num_points, 3) in m (a copy): world "
          "frame for fixed points, vessel frame for vessel points, initial guesses for free "
          "points.")
      .def_property_readonly(
          "line_lengths",
          [](const SystemData& s) {
            std::vector<double> v;
            for (const Line& l : s.deck.system.lines)
              v.push_back(l.unstretched_length);
            return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
          },
          "Unstretched length of each line, m (a copy).")
      .def_property_readonly(
          "line_breaking_loads",
          [](const SystemData& s) {
            std::vector<double> v;
            for (const Line& l : s.deck.system.lines)
              v.push_back(s.deck.system.line_types[static_cast<std::size_t>(l.type)].breaking_load);
            return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
          },
          "Minimum breaking load (MBL) of each line's type, N (a copy; 0 where the type has none: "
          "only the line-type library gives one).")
      .def_property_readonly(
          "line_segments",
          [](const SystemData& s) {
            std::vector<int> v;
            for (const Line& l : s.deck.system.lines)
              v.push_back(l.segments);
            return py::array_t<int>(static_cast<py::ssize_t>(v.size()), v.data());
          },
          "Number of lumped-mass segments of each line (a line has segments + 1 nodes).")
      .def_property_readonly(
          "output_channels",
          [](const SystemData& s) {
            std::vector<std::string> names;
            for (const OutputChannel& c : output_channels(s.deck))
              names.push_back(channel_header_name(c.name));
            return names;
          },
          "Names of the channels simulate() records: the deck's OUTPUTS in MoorDyn's .MD.out "
          "spelling (FAIRTEN1, P4FX, L1N10T, ...), or FAIRTEN<id> and ANCHTEN<id> of every line "
          "when the deck asks for none.")
      .def_property_readonly(
          "dynamics",
          [](const SystemData& s) {
            const DynamicsOptions& o = s.deck.dynamics;
            return py::dict(
                "time_step"_a = o.time_step,
                "scheme"_a = o.scheme == TimeScheme::RK2   ? "rk2"
                             : o.scheme == TimeScheme::RK4 ? "rk4"
                                                           : "genalpha",
                "auto_time_step"_a = o.auto_time_step, "rho_infinity"_a = o.rho_infinity,
                "initial_condition"_a =
                    o.initial_condition == InitialCondition::Catenary ? "catenary"
                    : o.initial_condition == InitialCondition::Static ? "static"
                                                                      : "dynamic_relaxation",
                "bending"_a = o.bending, "ic_check_interval"_a = o.ic_check_interval,
                "ic_max_time"_a = o.ic_max_time, "ic_drag_scale"_a = o.ic_drag_scale,
                "ic_threshold"_a = o.ic_threshold, "output_interval"_a = o.output_interval);
          },
          "The deck's dynamic settings (a dict: time_step dtM in s, scheme ('rk2', 'rk4' or "
          "'genalpha', the deck's tScheme RK2, RK4, GenAlpha), auto_time_step (dtM 0 or auto), "
          "rho_infinity (GenAlpha), initial_condition, ic_check_interval, ic_max_time, "
          "ic_drag_scale, ic_threshold, output_interval).")
      .def(
          "with_dynamics",
          [](const SystemData& s, std::optional<double> dt_m, std::optional<double> tmax_ic,
             std::optional<double> dt_ic, std::optional<double> cd_scale_ic,
             std::optional<double> thresh_ic) {
            auto data = std::make_shared<SystemData>(s);
            DynamicsOptions& o = data->deck.dynamics;
            for (const auto& [name, value] :
                 {std::pair{"dtM", dt_m}, std::pair{"TmaxIC", tmax_ic}, std::pair{"dtIC", dt_ic},
                  std::pair{"CdScaleIC", cd_scale_ic}, std::pair{"threshIC", thresh_ic}}) {
              if (value) set_moordyn_option(o, name, *value);
            }
            o.validate();
            return data;
          },
          py::kw_only(), "dtM"_a = py::none(), "TmaxIC"_a = py::none(), "dtIC"_a = py::none(),
          "CdScaleIC"_a = py::none(), "threshIC"_a = py::none(), R"doc(
A copy of this system with some of the deck's dynamics options replaced.

Keyword arguments, by their MoorDyn names (None: the deck's): dtM, the mooring step in s (0:
automatic steps); TmaxIC, the dynamic relaxation's longest time in s (0: none); dtIC, CdScaleIC and
threshIC, its check interval (s), drag factor and convergence threshold. This system is unchanged.

Raises:
    moorsim.InputError: a value out of range (named in the message).
)doc")
      .def(
          "coupled_positions",
          [](const SystemData& s, const py::object& offset) {
            return copy_rows(coupled_positions(s.deck.system, offset_from(offset)));
          },
          "offset"_a = py::none(), R"doc(
World positions of the coupled (vessel) points with the vessel at an offset.

Args:
    offset: 6 values (surge, sway, heave in m; roll, pitch, yaw in degrees); None: zero.

Returns:
    numpy.ndarray of shape (num_coupled, 3), m (a new array). Handy for building the
    positions that simulate() and Simulation.step() take.
)doc")
      .def(
          "coupled_orientations",
          [](const SystemData& s, const py::object& offset) {
            return copy_rotations(coupled_orientations(s.deck.system, offset_from(offset)),
                                  static_cast<std::size_t>(s.deck.system.count(PointKind::Vessel)));
          },
          "offset"_a = py::none(), R"doc(
The vessel's orientation at each coupled point with the vessel at an offset: the
vessel-to-world rotation R = Rz(yaw) Ry(pitch) Rx(roll), the same at every point.

Args:
    offset: 6 values (surge, sway, heave in m; roll, pitch, yaw in degrees); None: zero.

Returns:
    numpy.ndarray of shape (num_coupled, 3, 3) (a new array), the orientations that
    Simulation, Module and simulate() take.
)doc")
      .def("statics", &statics, "offset"_a = py::none(), py::kw_only(),
           "force_tolerance"_a = py::none(), "max_iterations"_a = py::none(), R"doc(
Solves the quasi-static (multisegmented catenary) equilibrium with the vessel at an offset.

Args:
    offset: 6 values (surge, sway, heave in m; roll, pitch, yaw in degrees); None: zero.
    force_tolerance: convergence threshold on the net force of any free point, N (default:
        the deck's).
    max_iterations: Newton iterations at most (default: the deck's).

Returns:
    StaticsResult. A solve that does not converge is returned with converged False and a
    message; check it.

Raises:
    moorsim.InputError: a bad offset or setting, or a pose the solver cannot start from
        (for example a fairlead below the seabed).
)doc")
      .def("stiffness", &stiffness, "offset"_a = py::none(), R"doc(
The 6x6 stiffness of the mooring about the vessel reference point at an offset.

K[i, j] = -d(load_i)/d(q_j) with q = (surge, sway, heave, roll, pitch, yaw); translations in
m, rotations in rad (N/m, N, N m/rad), small rotations about world axes through the displaced
reference point; free points are re-equilibrated.

Args:
    offset: 6 values (surge, sway, heave in m; roll, pitch, yaw in degrees); None: zero.

Returns:
    numpy.ndarray of shape (6, 6) (a new array).

Raises:
    moorsim.SolverError: the statics did not converge at the offset.
    moorsim.InputError: as for statics().
)doc")
      .def("equilibrium", &equilibrium, "offset"_a = py::none(), py::kw_only(),
           "force_tolerance"_a = py::none(), "max_iterations"_a = py::none(), R"doc(
Static equilibrium of the lumped-mass (dynamic) model with the vessel at an offset.

Newton on the nodal force balance (tension, weight, buoyancy, seabed contact) from the
catenary start, with the artificial-force continuation as fall-back. The lines have the
deck's numbers of segments, so the result differs from statics() by the discretisation.

Args:
    offset: 6 values (surge, sway, heave in m; roll, pitch, yaw in degrees); None: zero.
    force_tolerance: convergence threshold on the net force of any free node or point, N
        (default 1e-6).
    max_iterations: Newton iterations at most (default 200).

Returns:
    EquilibriumResult (converged False with a message when the solve fails).
)doc")
      .def("simulate", &simulate, "times"_a, "positions"_a, "velocities"_a = py::none(),
           py::kw_only(), "relax"_a = true, "orientations"_a = py::none(),
           "progress"_a = py::none(), R"doc(
Runs the lumped-mass model through a prescribed motion of the coupled (vessel) points.

The state starts on the lines' catenary shapes with the coupled points at positions[0] and, if
relax is true and the deck asks for it (TmaxIC > 0), is relaxed dynamically there (points held,
drag scaled by CdScaleIC) until the end tensions settle. Then it steps from times[k-1] to
times[k] with the coupled points moving linearly from positions[k-1] to positions[k]
(Simulation.step() with dt = times[k] - times[k-1]), each step cut into mooring steps of at
most the deck's dtM.

Args:
    times: 1-D increasing array of n >= 2 times, s.
    positions: the coupled points' world positions at each time, m: shape (n, 3 num_coupled)
        (x, y, z of each point in turn) or (n, num_coupled, 3).
    velocities: their velocities, m/s, same shape; None: finite differences of positions
        (see finite_difference_velocities()).
    relax: run the deck's dynamic relaxation before the first step.
    orientations: the vessel's orientation at each coupled point at each time, shape (n,
        num_coupled, 3, 3): vessel-to-world rotation matrices (see Simulation), which turn the
        line ends clamped at vessel points; inside each step those at its start are held.
        None: no rotation.
    progress: None (a bar with the time left on stderr when it is a terminal), False (none),
        True (the bar always) or a callable taking the fraction done, 0 to 1 (see
        moorsim.progress).

Returns:
    SimulationOutput with a row at every time, including times[0] (the relaxed state).

Raises:
    moorsim.InputError: bad times, shapes or orientations, or a channel naming something the
        deck lacks.
    moorsim.SolverError: the state became non-finite (the message names the line, node, time
        and the largest stable mooring step).
)doc")
      .def("__repr__", [](const SystemData& s) {
        return fmt::format("<moorsim.System {} deck '{}': {} lines, {} points, depth {} m>",
                           s.deck.format, s.source, s.deck.system.lines.size(),
                           s.deck.system.points.size(), s.deck.system.environment.depth);
      });

  py::class_<StaticsResult>(m, "StaticsResult", R"doc(
The quasi-static solution of a System at one vessel offset (System.statics()).

Forces are those the lines apply to the points (and vessel), in N in the world frame: the
fairlead force of a hanging line points down. Per-line arrays have one row per line in deck
order. Array attributes are read-only views of the result's own storage (no copy); they stay
valid as long as any of them, or the result, is alive.
)doc")
      .def_property_readonly(
          "converged", [](const StaticsResult& r) { return r.summary.converged(); },
          "True when the net force on every free point is within the tolerance.")
      .def_property_readonly(
          "status", [](const StaticsResult& r) { return std::string(to_string(r.summary.status)); },
          "\"converged\", \"max_iterations\", \"no_descent\" or \"invalid_input\".")
      .def_property_readonly(
          "iterations", [](const StaticsResult& r) { return r.summary.iterations; },
          "Network Newton iterations.")
      .def_property_readonly(
          "residual", [](const StaticsResult& r) { return r.summary.residual; },
          "Largest net force on a free point, N (0 without free points).")
      .def_property_readonly(
          "message", [](const StaticsResult& r) { return r.summary.message; },
          "Empty on success; otherwise what failed (which line, which point).")
      .def_property_readonly(
          "offset",
          [](py::object self) { return view(self.cast<const StaticsResult&>().offset, self); },
          "The vessel offset solved for (surge, sway, heave in m; roll, pitch, yaw in degrees).")
      .def_property_readonly(
          "fairlead_tension",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().fairlead_tension, self);
          },
          "Tension at end B (the fairlead end) of each line, N. Shape (num_lines,).")
      .def_property_readonly(
          "anchor_tension",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().anchor_tension, self);
          },
          "Tension at end A (the anchor end) of each line, N. Shape (num_lines,).")
      .def_property_readonly(
          "horizontal_tension",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().horizontal_tension, self);
          },
          "Horizontal tension H of each line at the fairlead: the magnitude of the horizontal "
          "force, N (>= 0). Shape (num_lines,).")
      .def_property_readonly(
          "vertical_force",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().vertical_force, self);
          },
          "Vertical force V of each line on its fairlead, N: fairlead_force[:, 2], negative when "
          "the line pulls the fairlead down (the CLI's V). Shape (num_lines,).")
      .def_property_readonly(
          "seabed_length",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().seabed_length, self);
          },
          "Unstretched length of each line resting on the seabed, m. Shape (num_lines,).")
      .def_property_readonly(
          "tension_over_mbl",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().tension_over_mbl, self);
          },
          "Largest tension along each line over its line type's minimum breaking load (MBL), - "
          "(the inverse of the safety factor; NaN for a type without an MBL: only the line-type "
          "library gives one). Shape (num_lines,).")
      .def_property_readonly(
          "fairlead_force",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().fairlead_force, self);
          },
          "Force of each line on its end B (world frame), N. Shape (num_lines, 3).")
      .def_property_readonly(
          "anchor_force",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().anchor_force, self);
          },
          "Force of each line on its end A (world frame), N. Shape (num_lines, 3).")
      .def_property_readonly(
          "fairlead_position",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().fairlead_position, self);
          },
          "World position of end B of each line, m. Shape (num_lines, 3).")
      .def_property_readonly(
          "anchor_position",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().anchor_position, self);
          },
          "World position of end A of each line, m. Shape (num_lines, 3).")
      .def_property_readonly(
          "profile",
          [](const StaticsResult& r) {
            std::vector<std::string> kinds;
            for (const LineStatics& s : r.lines)
              kinds.emplace_back(to_string(s.catenary.kind));
            return kinds;
          },
          "Shape of each line: \"suspended\", \"seabed_contact\", \"u_shape\", \"straight\" or "
          "\"slack\".")
      .def_property_readonly(
          "point_positions",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().point_positions, self);
          },
          "World position of every point (solved positions for free points), m. Shape "
          "(num_points, 3).")
      .def_property_readonly(
          "point_forces",
          [](py::object self) {
            return view(self.cast<const StaticsResult&>().point_forces, self);
          },
          "Net force of the lines on every point (world frame), N. Shape (num_points, 3).")
      .def_property_readonly(
          "vessel_load",
          [](py::object self) { return view(self.cast<const StaticsResult&>().vessel_load, self); },
          "(Fx, Fy, Fz, Mx, My, Mz): force of the lines on the vessel, N, and its moment about "
          "the vessel reference point where it is (the offset's translation), N m.")
      .def_property_readonly(
          "system",
          [](const StaticsResult& r) { return std::const_pointer_cast<SystemData>(r.system); },
          "The System solved.")
      .def("line_profile", &line_profile, "line"_a, "samples"_a = 50, R"doc(
The shape of one solved line: points evenly spaced in unstretched arc length from end A to B.

Args:
    line: line index (0-based, deck order; negative counts from the end).
    samples: number of points (>= 2).

Returns:
    numpy.ndarray of shape (samples, 3): world coordinates, m (a new array).

Raises:
    IndexError: no such line.
    moorsim.SolverError: the line's catenary solve failed.
)doc")
      .def("line_profile_tension", &line_profile_tension, "line"_a, "samples"_a = 50, R"doc(
Effective tension along one solved line at the points of line_profile(), N (a new array).
)doc")
      .def("__repr__", [](const StaticsResult& r) {
        return fmt::format("<moorsim.StaticsResult {} after {} iterations: {} lines>",
                           to_string(r.summary.status), r.summary.iterations, r.lines.size());
      });

  py::class_<EquilibriumResult>(m, "EquilibriumResult", R"doc(
Static equilibrium of the lumped-mass model (System.equilibrium()).

Node arrays are read-only views of the result's own storage (no copy). Node 0 of a line is end A
(anchor end), node N end B (fairlead end). Tensions at the ends are the magnitudes of the net
force on the end node (MoorDyn's convention, see docs/user-guide.md).
)doc")
      .def_property_readonly(
          "converged", [](const EquilibriumResult& r) { return r.summary.converged(); },
          "True when the net force on every free node and point is within the tolerance.")
      .def_property_readonly(
          "status",
          [](const EquilibriumResult& r) { return std::string(to_string(r.summary.status)); },
          "\"converged\", \"max_iterations\", \"no_descent\" or \"invalid_input\".")
      .def_property_readonly(
          "iterations", [](const EquilibriumResult& r) { return r.summary.iterations; },
          "Newton iterations, continuation steps included.")
      .def_property_readonly(
          "continuation_steps",
          [](const EquilibriumResult& r) { return r.summary.continuation_steps; },
          "Values of the continuation parameter solved for (0 when plain Newton converged).")
      .def_property_readonly(
          "residual", [](const EquilibriumResult& r) { return r.summary.residual; },
          "Largest net force on a free node or point, N.")
      .def_property_readonly(
          "message", [](const EquilibriumResult& r) { return r.summary.message; },
          "Empty on success; otherwise what failed.")
      .def_property_readonly(
          "offset",
          [](py::object self) { return view(self.cast<const EquilibriumResult&>().offset, self); },
          "The vessel offset (surge, sway, heave in m; roll, pitch, yaw in degrees).")
      .def_property_readonly(
          "node_positions",
          [](py::object self) {
            return line_views(self.cast<const EquilibriumResult&>().node_positions, self);
          },
          "Per line, the node positions: a list of (N+1, 3) arrays, m.")
      .def_property_readonly(
          "node_forces",
          [](py::object self) {
            return line_views(self.cast<const EquilibriumResult&>().node_forces, self);
          },
          "Per line, the net force on each node: a list of (N+1, 3) arrays, N (about zero at "
          "interior nodes).")
      .def_property_readonly(
          "fairlead_tension",
          [](py::object self) {
            return view(self.cast<const EquilibriumResult&>().fairlead_tension, self);
          },
          "Tension at end B of each line, N. Shape (num_lines,).")
      .def_property_readonly(
          "anchor_tension",
          [](py::object self) {
            return view(self.cast<const EquilibriumResult&>().anchor_tension, self);
          },
          "Tension at end A of each line, N. Shape (num_lines,).")
      .def_property_readonly(
          "point_positions",
          [](py::object self) {
            return view(self.cast<const EquilibriumResult&>().point_positions, self);
          },
          "World position of every point, m. Shape (num_points, 3).")
      .def_property_readonly(
          "point_forces",
          [](py::object self) {
            return view(self.cast<const EquilibriumResult&>().point_forces, self);
          },
          "Net force on every point (lines plus the point's own weight, buoyancy and external "
          "force), N. Shape (num_points, 3).")
      .def_property_readonly(
          "system",
          [](const EquilibriumResult& r) { return std::const_pointer_cast<SystemData>(r.system); },
          "The System solved.")
      .def("__repr__", [](const EquilibriumResult& r) {
        return fmt::format("<moorsim.EquilibriumResult {} after {} iterations: {} lines>",
                           to_string(r.summary.status), r.summary.iterations,
                           r.node_positions.size());
      });
}

}  // namespace moorsim::python
