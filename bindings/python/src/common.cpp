// moorsim Python bindings: array views and conversions, error translation.
#include "common.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <exception>
#include <numbers>

#include "moorsim/io.hpp"
#include "moorsim/module.hpp"

namespace moorsim::python {

py::array view(const double* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               py::handle owner) {
  for (py::ssize_t& s : strides)
    s *= static_cast<py::ssize_t>(sizeof(double));
  // A non-null base makes NumPy reference the memory instead of copying it.
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array view(const Eigen::VectorXd& v, py::handle owner) {
  return view(v.data(), {v.size()}, {1}, owner);
}

py::array view(const std::vector<double>& v, py::handle owner) {
  return view(v.data(), {static_cast<py::ssize_t>(v.size())}, {1}, owner);
}

py::array view(const std::vector<Eigen::Vector3d>& v, py::handle owner) {
  // An empty vector has no data pointer to view; NumPy still needs one.
  static const double kNone[3] = {0.0, 0.0, 0.0};
  return view(v.empty() ? kNone : v.front().data(), {static_cast<py::ssize_t>(v.size()), 3}, {3, 1},
              owner);
}

py::array view(const RowMatrixX3d& m, py::handle owner) {
  static const double kNone[3] = {0.0, 0.0, 0.0};
  return view(m.rows() == 0 ? kNone : m.data(), {m.rows(), 3}, {3, 1}, owner);
}

py::array view(const Vector6d& v, py::handle owner) {
  return view(v.data(), {6}, {1}, owner);
}

py::array copy_rows(const std::vector<Eigen::Vector3d>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      out(static_cast<py::ssize_t>(i), k) = v[i][k];
  }
  return a;
}

py::array copy_matrix(const Matrix6d& m) {
  py::array_t<double> a({py::ssize_t{6}, py::ssize_t{6}});
  auto out = a.mutable_unchecked<2>();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j)
      out(i, j) = m(i, j);
  }
  return a;
}

CArray doubles(const py::handle& h, const char* what) {
  auto a = CArray::ensure(h);
  if (!a) throw InputError(fmt::format("{}: expected an array of numbers", what));
  return a;
}

Vector6d offset_from(const py::object& offset) {
  Vector6d q = Vector6d::Zero();
  if (offset.is_none()) return q;
  const auto a = doubles(offset, "offset");
  if (a.ndim() != 1 || a.size() != 6) {
    throw InputError(
        "offset: expected 6 numbers (surge, sway, heave in m; roll, pitch, yaw in degrees)");
  }
  for (int k = 0; k < 6; ++k) {
    q[k] = a.at(k);
    if (!std::isfinite(q[k]))
      throw InputError(fmt::format("offset[{}]: expected a finite number, got {}", k, q[k]));
  }
  return q;
}

Pose pose_from_offset(const Vector6d& offset) {
  constexpr double kRadPerDegree = std::numbers::pi / 180.0;
  Pose pose;
  pose.translation = offset.head<3>();
  pose.rotation = offset.tail<3>() * kRadPerDegree;
  return pose;
}

std::vector<Eigen::Vector3d> points_from(const py::handle& array, std::size_t count,
                                         const char* what) {
  const auto a = doubles(array, what);
  const auto n = static_cast<py::ssize_t>(count);
  const bool shape_ok = (a.ndim() == 2 && a.shape(0) == n && a.shape(1) == 3) ||
                        (a.ndim() == 1 && a.shape(0) == 3 * n);
  if (!shape_ok) {
    std::string shape;
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
      shape += fmt::format("{}{}", k == 0 ? "" : ", ", a.shape(k));
    if (a.ndim() == 1) shape += ",";
    throw InputError(
        fmt::format("{}: expected shape ({}, 3) or ({},) for {} coupled point{}, got ({})", what,
                    count, 3 * count, count, count == 1 ? "" : "s", shape));
  }
  std::vector<Eigen::Vector3d> out(count);
  const double* d = a.data();
  for (std::size_t i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) {
      out[i][k] = d[3 * i + static_cast<std::size_t>(k)];
      if (!std::isfinite(out[i][k])) {
        throw InputError(fmt::format("{}: coupled point {} coordinate {}: expected a finite number",
                                     what, i, k));
      }
    }
  }
  return out;
}

namespace {

// The shape of an array as "(2, 3, 3)".
std::string shape_of(const py::array& a) {
  std::string shape;
  for (py::ssize_t k = 0; k < a.ndim(); ++k)
    shape += fmt::format("{}{}", k == 0 ? "" : ", ", a.shape(k));
  if (a.ndim() == 1) shape += ",";
  return "(" + shape + ")";
}

std::vector<int> coupled_ids(const System& system) {
  std::vector<int> ids;
  for (const Point& p : system.points) {
    if (p.kind == PointKind::Vessel) ids.push_back(p.id);
  }
  return ids;
}

// One rotation per coupled point from 9 doubles each at `data` (row by row), checked.
std::vector<Eigen::Matrix3d> read_rotations(const double* data, const std::vector<int>& ids,
                                            const std::string& what) {
  std::vector<Eigen::Matrix3d> out(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        out[k](i, j) = data[9 * k + 3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(j)];
    }
    std::string why;
    if (!module::is_rotation(out[k], &why)) {
      throw InputError(fmt::format(
          "{}: coupled point {} (deck point {}): not a rotation matrix: {}", what, k, ids[k], why));
    }
  }
  return out;
}

}  // namespace

std::vector<Eigen::Matrix3d> rotations_from(const py::handle& array, const System& system,
                                            const char* what) {
  const auto a = doubles(array, what);
  const std::vector<int> ids = coupled_ids(system);
  const auto n = static_cast<py::ssize_t>(ids.size());
  if (a.ndim() != 3 || a.shape(0) != n || a.shape(1) != 3 || a.shape(2) != 3) {
    throw InputError(
        fmt::format("{}: expected shape ({}, 3, 3), a vessel-to-world rotation matrix for each of "
                    "the {} coupled point{}; got {}",
                    what, n, n, n == 1 ? "" : "s", shape_of(a)));
  }
  return read_rotations(a.data(), ids, what);
}

std::vector<std::vector<Eigen::Matrix3d>> rotation_series(const py::handle& array,
                                                          std::size_t samples, const System& system,
                                                          const char* what) {
  const auto a = doubles(array, what);
  const std::vector<int> ids = coupled_ids(system);
  const auto n = static_cast<py::ssize_t>(ids.size());
  if (a.ndim() != 4 || a.shape(0) != static_cast<py::ssize_t>(samples) || a.shape(1) != n ||
      a.shape(2) != 3 || a.shape(3) != 3) {
    throw InputError(
        fmt::format("{}: expected shape ({}, {}, 3, 3): at each time a vessel-to-world rotation "
                    "matrix for each of the {} coupled point{}; got {}",
                    what, samples, n, n, n == 1 ? "" : "s", shape_of(a)));
  }
  std::vector<std::vector<Eigen::Matrix3d>> out;
  for (std::size_t k = 0; k < samples; ++k)
    out.push_back(
        read_rotations(a.data() + 9 * ids.size() * k, ids, fmt::format("{}[{}]", what, k)));
  return out;
}

py::array copy_rotations(const std::vector<Eigen::Matrix3d>& rotations, std::size_t count) {
  py::array_t<double> a({static_cast<py::ssize_t>(count), py::ssize_t{3}, py::ssize_t{3}});
  auto out = a.mutable_unchecked<3>();
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Matrix3d r = rotations.empty() ? Eigen::Matrix3d::Identity() : rotations[k];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        out(static_cast<py::ssize_t>(k), i, j) = r(i, j);
    }
  }
  return a;
}

std::vector<Eigen::Matrix3d> coupled_orientations(const System& system, const Vector6d& offset) {
  const Eigen::Matrix3d r = pose_from_offset(offset).rotation_matrix();
  return std::vector<Eigen::Matrix3d>(coupled_ids(system).size(), r);
}

std::vector<Eigen::Vector3d> coupled_positions(const System& system, const Vector6d& offset) {
  const Pose pose = pose_from_offset(offset);
  std::vector<Eigen::Vector3d> out;
  for (const Point& p : system.points) {
    if (p.kind == PointKind::Vessel) out.push_back(pose.to_world(p.position));
  }
  return out;
}

namespace {

// Raises moorsim.errors.<name>(message, ...) as the current Python exception.
void raise_python(const char* name, const std::string& message, const InputError* input) {
  py::object cls = py::module_::import("moorsim.errors").attr(name);
  py::object exc;
  if (input != nullptr) {
    const SourceLocation& at = input->where();
    exc = cls(
        message,
        py::arg("file") = at.file.empty() ? py::object(py::none()) : py::object(py::str(at.file)),
        py::arg("line") = at.line > 0 ? py::object(py::int_(at.line)) : py::object(py::none()),
        py::arg("detail") = with_moordyn_names(input->message()));
  } else {
    exc = cls(message);
  }
  PyErr_SetObject(cls.ptr(), exc.ptr());
}

}  // namespace

void bind_errors(py::module_&) {
  // The exception classes are plain Python classes (moorsim/errors.py); C++ exceptions become
  // instances of them carrying what() as the message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_python("InputError", with_moordyn_names(e.what()), &e);
    } catch (const SolverError& e) {
      raise_python("SolverError", with_moordyn_names(e.what()), nullptr);
    } catch (const Error& e) {
      raise_python("Error", with_moordyn_names(e.what()), nullptr);
    }
  });
}

}  // namespace moorsim::python
