// moorsim Python bindings: the quasi-static platform equilibrium (moorsim/platform.hpp): RigidBody,
// System.platform_equilibrium() and its PlatformResult.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "common.hpp"
#include "moorsim/platform.hpp"

namespace moorsim::python {
namespace {

using namespace pybind11::literals;

constexpr double kDegreePerRad = 180.0 / std::numbers::pi;

// The platform equilibrium with the per-line tensions gathered into arrays; offsets in degrees.
struct PlatformResult {
  SystemPtr system;
  PlatformEquilibrium eq;
  Vector6d offset = Vector6d::Zero();
  Eigen::VectorXd fairlead_tension, anchor_tension;
};

// `count` numbers of `value` in order (any array-like of that size). InputError naming `what`.
std::vector<double> numbers(const py::object& value, py::ssize_t count, const char* what) {
  const CArray a = doubles(value, what);
  if (a.size() != count) {
    throw InputError(fmt::format("{}: expected {} numbers, got {}", what, count, a.size()));
  }
  return {a.data(), a.data() + count};
}

Vector6d six(const py::object& value, const char* what) {
  if (value.is_none()) return Vector6d::Zero();
  const std::vector<double> v = numbers(value, 6, what);
  return Eigen::Map<const Vector6d>(v.data());
}

template <int N>
Eigen::Matrix<double, N, 1> vec(const py::object& value, const char* what) {
  const std::vector<double> v = numbers(value, N, what);
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
}

py::array copy_vector(const Eigen::Vector3d& v) {
  py::array_t<double> out(3);
  for (py::ssize_t k = 0; k < 3; ++k)
    out.mutable_at(k) = v[k];
  return out;
}

PlatformResult platform_equilibrium(const std::shared_ptr<SystemData>& data, const RigidBody& body,
                                    const py::object& load, const py::object& start,
                                    std::optional<double> force_tolerance,
                                    std::optional<double> moment_tolerance,
                                    std::optional<int> max_iterations) {
  PlatformOptions options;
  options.network = data->deck.statics;
  if (force_tolerance) options.force_tolerance = *force_tolerance;
  if (moment_tolerance) options.moment_tolerance = *moment_tolerance;
  if (max_iterations) options.max_iterations = *max_iterations;
  PlatformResult r;
  r.system = data;
  r.eq = solve_platform_equilibrium(data->deck.system, body, six(load, "load"), options,
                                    pose_from_offset(offset_from(start)));
  if (r.eq.summary.status == SolverStatus::InvalidInput) {
    throw InputError(
        fmt::format("{}: platform equilibrium: {}", data->source, r.eq.summary.message));
  }
  r.offset << r.eq.pose.translation, r.eq.pose.rotation * kDegreePerRad;
  const auto n = static_cast<Eigen::Index>(r.eq.statics.results().lines.size());
  r.fairlead_tension.resize(n);
  r.anchor_tension.resize(n);
  for (Eigen::Index l = 0; l < n; ++l) {
    const LineStatics& s = r.eq.statics.results().lines[static_cast<std::size_t>(l)];
    r.fairlead_tension[l] = s.force_on_fairlead.norm();
    r.anchor_tension[l] = s.force_on_anchor.norm();
  }
  return r;
}

// A RigidBody from keyword arguments (None: the default), validated.
RigidBody make_body(double mass, const py::object& center_of_gravity, double volume,
                    const py::object& center_of_buoyancy, double waterplane_area,
                    const py::object& waterplane_first_moments,
                    const py::object& waterplane_moments, const py::object& hydrostatic_stiffness,
                    const py::object& inertia, const py::object& added_mass) {
  RigidBody b;
  b.mass = mass;
  b.volume = volume;
  b.waterplane_area = waterplane_area;
  if (!center_of_gravity.is_none())
    b.center_of_gravity = vec<3>(center_of_gravity, "center_of_gravity");
  if (!center_of_buoyancy.is_none())
    b.center_of_buoyancy = vec<3>(center_of_buoyancy, "center_of_buoyancy");
  if (!waterplane_first_moments.is_none())
    b.waterplane_first_moments = vec<2>(waterplane_first_moments, "waterplane_first_moments");
  if (!waterplane_moments.is_none())
    b.waterplane_second_moments = vec<3>(waterplane_moments, "waterplane_moments");
  if (!hydrostatic_stiffness.is_none()) {
    const std::vector<double> c = numbers(hydrostatic_stiffness, 36, "hydrostatic_stiffness");
    b.hydrostatic_stiffness =
        Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(c.data());
  }
  if (!inertia.is_none()) b.inertia = vec<3>(inertia, "inertia").asDiagonal();
  if (!added_mass.is_none()) b.added_mass = six(added_mass, "added_mass").asDiagonal();
  b.validate();
  return b;
}

}  // namespace

void bind_platform(py::module_& m) {
  py::class_<RigidBody>(m, "RigidBody", R"doc(
A floating platform for System.platform_equilibrium(): mass, centre of gravity, displaced
volume, centre of buoyancy and hydrostatic stiffness (the waterplane, or a 6x6 matrix).

Positions in m in the body frame about its reference point (the deck's vessel-frame origin;
at the zero pose the body frame is the world frame, z up, still water at z = 0). SI units.
Hydrostatics: with the waterplane, the buoyancy rho g V acts at the turning centre of
buoyancy and the waterplane restores heave, roll and pitch linearly; with a matrix, the
buoyancy acts at the centre of buoyancy as at rest and the matrix (WAMIT's convention,
rho g V z_B included, the weight not) restores (docs/theory.md, "Platform equilibrium").
)doc")
      .def(py::init(&make_body), py::kw_only(), "mass"_a = 0.0, "center_of_gravity"_a = py::none(),
           "volume"_a = 0.0, "center_of_buoyancy"_a = py::none(), "waterplane_area"_a = 0.0,
           "waterplane_first_moments"_a = py::none(), "waterplane_moments"_a = py::none(),
           "hydrostatic_stiffness"_a = py::none(), "inertia"_a = py::none(),
           "added_mass"_a = py::none(), R"doc(
Args:
    mass: kg (>= 0).
    center_of_gravity: (x, y, z), m.
    volume: displaced volume, m^3 (>= 0).
    center_of_buoyancy: (x, y, z), m.
    waterplane_area: m^2.
    waterplane_first_moments: (Sx, Sy), the integrals of x and y over the waterplane, m^3.
    waterplane_moments: (Ixx, Iyy, Ixy), the integrals of y^2, x^2, x y, m^4.
    hydrostatic_stiffness: a 6x6 matrix about the reference point instead of the waterplane.
    inertia: (Ixx, Iyy, Izz) about the centre of gravity, kg m^2.
    added_mass: the 6 diagonal terms, kg and kg m^2.

Raises:
    moorsim.InputError: a negative mass or volume, a non-finite value, or both a waterplane
        and a matrix.
)doc")
      .def_static(
          "from_file",
          [](const std::filesystem::path& path) { return read_rigid_body(path.string()); },
          "path"_a, R"doc(
Reads a body file (the layout of `moorsim statics --body`, docs/user-guide.md).

Raises:
    moorsim.InputError: "file:line: ..." for a bad file.
)doc")
      .def_readonly("mass", &RigidBody::mass, "kg.")
      .def_readonly("volume", &RigidBody::volume, "m^3.")
      .def_readonly("waterplane_area", &RigidBody::waterplane_area, "m^2.")
      .def_property_readonly(
          "center_of_gravity", [](const RigidBody& b) { return copy_vector(b.center_of_gravity); },
          "m (a new array).")
      .def_property_readonly(
          "center_of_buoyancy",
          [](const RigidBody& b) { return copy_vector(b.center_of_buoyancy); }, "m (a new array).")
      .def_property_readonly(
          "hydrostatic_stiffness",
          [](const RigidBody& b) -> py::object {
            if (!b.hydrostatic_stiffness) return py::none();
            return copy_matrix(*b.hydrostatic_stiffness);
          },
          "The given 6x6 matrix, or None (the waterplane model).")
      .def("__repr__", [](const RigidBody& b) {
        return fmt::format("<moorsim.RigidBody mass {} kg, volume {} m^3>", b.mass, b.volume);
      });

  py::class_<PlatformResult>(m, "PlatformResult", R"doc(
The platform at its equilibrium (System.platform_equilibrium()). Loads are forces (N) and
moments (N m) on the body about its reference point, world components; stiffnesses
K[i, j] = -d(load_i)/d(q_j), rotations in rad as small turns about world axes.
)doc")
      .def_property_readonly(
          "converged", [](const PlatformResult& r) { return r.eq.summary.converged(); },
          "True when the net force and moment on the body are within the tolerances.")
      .def_property_readonly(
          "status",
          [](const PlatformResult& r) { return std::string(to_string(r.eq.summary.status)); },
          "\"converged\", \"max_iterations\" or \"no_descent\".")
      .def_property_readonly(
          "iterations", [](const PlatformResult& r) { return r.eq.summary.iterations; },
          "Newton iterations.")
      .def_property_readonly(
          "force_residual", [](const PlatformResult& r) { return r.eq.summary.force_residual; },
          "Largest net force on the body, N.")
      .def_property_readonly(
          "moment_residual", [](const PlatformResult& r) { return r.eq.summary.moment_residual; },
          "Largest net moment on the body, N m.")
      .def_property_readonly(
          "message", [](const PlatformResult& r) { return r.eq.summary.message; },
          "Empty on success; otherwise what failed.")
      .def_property_readonly(
          "offset",
          [](py::object self) { return view(self.cast<const PlatformResult&>().offset, self); },
          "The equilibrium offset: surge, sway, heave (m), roll, pitch, yaw (degrees); pass it "
          "to System.statics() for the lines in full.")
      .def_property_readonly(
          "fairlead_tension",
          [](py::object self) {
            return view(self.cast<const PlatformResult&>().fairlead_tension, self);
          },
          "Tension at end B of each line, N. Shape (num_lines,).")
      .def_property_readonly(
          "anchor_tension",
          [](py::object self) {
            return view(self.cast<const PlatformResult&>().anchor_tension, self);
          },
          "Tension at end A of each line, N. Shape (num_lines,).")
      .def_property_readonly(
          "mooring_load",
          [](py::object self) {
            return view(self.cast<const PlatformResult&>().eq.mooring_load, self);
          },
          "Load of the lines, shape (6,).")
      .def_property_readonly(
          "body_load",
          [](py::object self) {
            return view(self.cast<const PlatformResult&>().eq.body_load, self);
          },
          "Load of gravity and hydrostatics, shape (6,).")
      .def_property_readonly(
          "external_load",
          [](py::object self) {
            return view(self.cast<const PlatformResult&>().eq.external_load, self);
          },
          "The load as given, shape (6,).")
      .def_property_readonly(
          "net_load",
          [](py::object self) {
            return view(self.cast<const PlatformResult&>().eq.net_load, self);
          },
          "Their sum (zero at equilibrium), shape (6,).")
      .def_property_readonly(
          "stiffness", [](const PlatformResult& r) { return copy_matrix(r.eq.stiffness); },
          "The system's 6x6 stiffness: lines, gravity and hydrostatics (a new array).")
      .def_property_readonly(
          "mooring_stiffness",
          [](const PlatformResult& r) { return copy_matrix(r.eq.mooring_stiffness); },
          "The lines' 6x6 stiffness (System.stiffness() at the offset; a new array).")
      .def("__repr__", [](const PlatformResult& r) {
        return fmt::format(
            "<moorsim.PlatformResult {} after {} iterations, surge {} m, pitch {} deg>",
            to_string(r.eq.summary.status), r.eq.summary.iterations, r.offset[0], r.offset[4]);
      });

  // A method of System (bound in system.cpp).
  py::object system = m.attr("System");
  system.attr("platform_equilibrium") =
      py::cpp_function(&platform_equilibrium, py::name("platform_equilibrium"),
                       py::is_method(system), "body"_a, "load"_a = py::none(), py::kw_only(),
                       "start"_a = py::none(), "force_tolerance"_a = py::none(),
                       "moment_tolerance"_a = py::none(), "max_iterations"_a = py::none(), R"doc(
The quasi-static equilibrium of the vessel as a free floating body on its catenary lines.

Newton on the 6 balance equations (lines, gravity, hydrostatics, the external load) with the
analytic stiffness, a step limit and a line search, as MoorPy's solveEquilibrium.

Args:
    body: a moorsim.RigidBody carrying the deck's vessel points.
    load: (FX, FY, FZ, MX, MY, MZ), N and N m about the reference point, constant in the
        world (a thrust F at hub height h: (F, 0, 0, 0, F h, 0)); None: no load.
    start: the offset to start from (surge, sway, heave in m; roll, pitch, yaw in degrees).
    force_tolerance, moment_tolerance: convergence, N and N m (default 1e-3 each).
    max_iterations: Newton iterations at most (default 100).

Returns:
    PlatformResult (converged False with a message when the solve fails).

Raises:
    moorsim.InputError: a bad body, load or setting, or a body with no restoring stiffness
        in a degree of freedom (the message names it).
)doc");
}

}  // namespace moorsim::python
