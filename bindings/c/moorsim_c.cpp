// The C API (include/moorsim/moorsim.h) over the C++ library: every function catches everything and
// returns a status code, with the message kept per thread for moorsim_last_error().
#include "moorsim/moorsim.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <iterator>
#include <memory>
#include <new>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "moorsim/io.hpp"
#include "moorsim/module.hpp"
#include "moorsim/output.hpp"
#include "moorsim/platform.hpp"
#include "moorsim/run_loop.hpp"
#include "moorsim/statics.hpp"
#include "moorsim/version.hpp"

namespace mm = moorsim::module;
using Vec3 = Eigen::Vector3d;

/// The opaque handle.
struct moorsim_system {
  moorsim::Deck deck;
  std::size_t coupled = 0;                       // the deck's coupled (vessel) points, counted once
  std::vector<moorsim::OutputChannel> channels;  // the deck's, or FAIRTEN/ANCHTEN of every line
  // Quasi-static analysis.
  moorsim::StaticsState statics;
  bool statics_solved = false;
  // The system stiffness of the last platform solve (reset by moorsim_statics_solve).
  std::optional<moorsim::Matrix6d> platform_stiffness;
  // Dynamic analysis: one module instance. `other` is evaluated at (t, u, x) and read by the
  // getters; the steps advance it in place (their first stage is its last evaluation; GenAlpha
  // keeps its history there); trial calls and linearization use `scratch`.
  std::shared_ptr<const moorsim::DynamicModel> model;
  bool dynamics_ready = false;
  mm::Parameters p;
  mm::Inputs u;
  mm::ContinuousStates x;
  mm::ConstraintStates z;
  mm::OtherStates other, scratch;
  mm::Outputs y;
  mm::InitOutput init_out;
  // The vessel orientation at each coupled point (moorsim_dynamics_set_orientations), put into
  // every input the handle builds; empty: none.
  std::vector<Eigen::Matrix3d> orientations;
  // The motion of the coupled and pinned bodies and rods at the end of the next step
  // (moorsim_dynamics_set_body_motion), held until changed; empty: their deck poses at rest.
  std::vector<moorsim::RigidMotion> rigid;
  double t = 0.0;
  int n = 0;
  std::optional<mm::Linearization> lin;
  // Work storage of the stepping calls (moorsim_dynamics_step, moorsim_module_update_states,
  // moorsim_module_calc_output), swapped with u, x, z and y on success: a step allocates nothing
  // once they are sized.
  std::vector<mm::Inputs> inputs;
  std::vector<double> input_times;
  mm::Inputs u_next;
  mm::ContinuousStates x_next;
  mm::ConstraintStates z_next;
  mm::Outputs y_next;
};

namespace {

// ---- Errors
// --------------------------------------------------------------------------------------

thread_local std::string t_message;
thread_local bool t_message_lost = false;  // the message could not be stored (out of memory)

// Thrown inside the API functions for a failure with its own status.
struct Failure {
  int status;
  std::string message;
};

[[noreturn]] void fail(int status, std::string message) {
  throw Failure{status, std::move(message)};
}

int record(int status, const char* function, const char* message) noexcept {
  try {
    // The dynamics settings by the deck's names (dtM, ...), as a C caller sets them.
    t_message.assign(function).append(": ").append(moorsim::with_moordyn_names(message));
    t_message_lost = false;
  } catch (...) {
    t_message_lost = true;
  }
  return status;
}

// Runs `body`, turning every exception into a status code and a message.
template <class Body>
int guarded(const char* function, Body&& body) noexcept {
  try {
    body();
    t_message.clear();
    t_message_lost = false;
    return MOORSIM_OK;
  } catch (const Failure& e) {
    return record(e.status, function, e.message.c_str());
  } catch (const moorsim::InputError& e) {
    return record(MOORSIM_ERROR_INPUT, function, e.what());
  } catch (const moorsim::SolverError& e) {
    return record(MOORSIM_ERROR_SOLVER, function, e.what());
  } catch (const std::bad_alloc&) {
    return record(MOORSIM_ERROR_INTERNAL, function, "out of memory");
  } catch (const std::exception& e) {
    return record(MOORSIM_ERROR_INTERNAL, function, e.what());
  } catch (...) {
    return record(MOORSIM_ERROR_INTERNAL, function, "unknown exception");
  }
}

// ---- Argument checks
// ------------------------------------------------------------------------------

template <class T>
T& need_handle(T* handle) {
  if (handle == nullptr) fail(MOORSIM_ERROR_NULL, "the system handle is NULL");
  return *handle;
}

template <class T>
T* need(T* pointer, const char* name) {
  if (pointer == nullptr) fail(MOORSIM_ERROR_NULL, fmt::format("argument '{}' is NULL", name));
  return pointer;
}

std::size_t need_index(int index, std::size_t count, const char* what) {
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    fail(MOORSIM_ERROR_INDEX,
         count == 0 ? fmt::format("{} index {}: there are none", what, index)
                    : fmt::format("{} index {} out of range [0, {})", what, index, count));
  }
  return static_cast<std::size_t>(index);
}

double need_finite(double value, const char* name) {
  if (!std::isfinite(value))
    fail(MOORSIM_ERROR_INPUT, fmt::format("argument '{}' is not finite ({})", name, value));
  return value;
}

// `count` vectors of 3 finite doubles from `data`.
std::vector<Vec3> read_vectors(const double* data, std::size_t count, const char* name) {
  std::vector<Vec3> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    out[k] = Vec3(data[3 * k], data[3 * k + 1], data[3 * k + 2]);
    if (!out[k].allFinite()) {
      fail(MOORSIM_ERROR_INPUT, fmt::format("argument '{}': entry {} ({}, {}, {}) is not finite",
                                            name, k, out[k].x(), out[k].y(), out[k].z()));
    }
  }
  return out;
}

void write3(const Vec3& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

// A rotation matrix row by row.
void write_rotation(const Eigen::Matrix3d& r, double* out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      out[3 * i + j] = r(i, j);
  }
}

// A 6x6 matrix row by row.
void write_matrix6(const Eigen::Matrix<double, 6, 6>& m, double* out) {
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j)
      out[6 * i + j] = m(i, j);
  }
}

std::size_t coupled_count(const moorsim_system& s) {
  return s.coupled;
}

const moorsim_system& need_dynamics(const moorsim_system& s) {
  if (!s.dynamics_ready) {
    fail(MOORSIM_ERROR_INPUT,
         "the dynamic model is not initialised: call moorsim_dynamics_init (or restore a "
         "checkpoint) first");
  }
  return s;
}

const moorsim_system& need_statics(const moorsim_system& s) {
  if (!s.statics_solved) {
    fail(MOORSIM_ERROR_INPUT,
         "there is no quasi-static solution: call moorsim_statics_solve (successfully) first");
  }
  return s;
}

// The vectors of `data` into `out` (sized), failing on the first entry that is not finite.
void read_finite(const double* data, const char* name, std::vector<Vec3>& out) {
  bool finite = true;
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = Vec3(data[3 * j], data[3 * j + 1], data[3 * j + 2]);
    finite = finite && out[j].allFinite();
  }
  if (finite) return;
  for (std::size_t j = 0; j < out.size(); ++j) {
    if (!out[j].allFinite()) {
      fail(MOORSIM_ERROR_INPUT, fmt::format("argument '{}': entry {} ({}, {}, {}) is not finite",
                                            name, j, out[j].x(), out[j].y(), out[j].z()));
    }
  }
}

// Coupled kinematics from caller arrays (NULL allowed only without coupled points), with the
// handle's orientations, into `k`, whose storage is reused (no allocation once sized).
void read_kinematics(const moorsim_system& s, const double* positions, const double* velocities,
                     moorsim::CoupledKinematics& k) {
  const std::size_t nc = coupled_count(s);
  k.positions.resize(nc);
  k.velocities.resize(nc);
  k.orientations.resize(s.orientations.size());
  std::copy(s.orientations.begin(), s.orientations.end(), k.orientations.begin());
  k.rigid.resize(s.rigid.size());
  std::copy(s.rigid.begin(), s.rigid.end(), k.rigid.begin());
  if (nc == 0) return;
  read_finite(need(positions, "positions"), "positions", k.positions);
  read_finite(need(velocities, "velocities"), "velocities", k.velocities);
}

// True when two lists of body and rod motions are bitwise equal.
bool same_motion(const std::vector<moorsim::RigidMotion>& a,
                 const std::vector<moorsim::RigidMotion>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].position != b[k].position || a[k].orientation != b[k].orientation ||
        a[k].velocity != b[k].velocity || a[k].angular_velocity != b[k].angular_velocity ||
        a[k].acceleration != b[k].acceleration)
      return false;
  }
  return true;
}

// Copies node loads in place (no allocation once sized).
void copy_loads(std::vector<std::vector<Vec3>>& into, const std::vector<std::vector<Vec3>>& from) {
  into.resize(from.size());
  for (std::size_t l = 0; l < from.size(); ++l) {
    into[l].resize(from[l].size());
    std::copy(from[l].begin(), from[l].end(), into[l].begin());
  }
}

// Runs `body`, which evaluates the handle's own other states (so that the next step reuses their
// last evaluation and GenAlpha its history). When it throws, the other states are evaluated again
// at the handle's (t, u, x) before the exception goes on, so that the getters still read them.
template <class Body>
void on_own_states(moorsim_system& s, Body&& body) {
  try {
    body();
  } catch (...) {
    const std::exception_ptr error = std::current_exception();
    try {
      mm::calc_output(s.t, s.u, s.p, s.x, s.z, s.other, s.y_next);
    } catch (...) {  // the first error is the one to report
    }
    std::rethrow_exception(error);
  }
}

// on_own_states for a step of x_next, which took x's GenAlpha history and wave tracks (exchanged,
// not copied): when it fails, they go back to x, the history forgotten (the step did not happen).
template <class Body>
void on_own_step(moorsim_system& s, Body&& body) {
  try {
    on_own_states(s, std::forward<Body>(body));
  } catch (...) {
    s.x.genalpha.swap(s.x_next.genalpha);
    s.x.genalpha.clear();
    s.x.wave_tracks.swap(s.x_next.wave_tracks);
    throw;
  }
}

// Empties the handle's scratch other states. A named value swapped in: GCC 12 warns that the
// string of a temporary OtherStates{} may be used uninitialized (-Wmaybe-uninitialized).
void reset_scratch(moorsim_system& s) {
  mm::OtherStates fresh;
  std::swap(s.scratch, fresh);
}

// Makes the step just taken into u_next, x_next, z_next, y_next the handle's.
void commit_step(moorsim_system& s, double t_next) {
  std::swap(s.u, s.u_next);
  std::swap(s.x, s.x_next);
  std::swap(s.z, s.z_next);
  std::swap(s.y, s.y_next);
  s.t = t_next;
  ++s.n;
  s.lin.reset();
}

// The deck identifier of coupled point k.
int coupled_point_id(const moorsim_system& s, std::size_t k) {
  for (const moorsim::Point& p : s.deck.system.points) {
    if (p.kind == moorsim::PointKind::Vessel && k-- == 0) return p.id;
  }
  return -1;
}

// `count` rotation matrices of 9 doubles each, row by row, each a rotation (mm::is_rotation).
std::vector<Eigen::Matrix3d> read_rotations(const moorsim_system& s, const double* data,
                                            std::size_t count, const char* name) {
  std::vector<Eigen::Matrix3d> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        out[k](i, j) = data[9 * k + 3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(j)];
    }
    std::string why;
    if (!mm::is_rotation(out[k], &why)) {
      fail(MOORSIM_ERROR_INPUT,
           fmt::format("argument '{}': coupled point {} (deck point {}): not a rotation matrix: {}",
                       name, k, coupled_point_id(s, k), why));
    }
  }
  return out;
}

// The coupled and pinned bodies, then the coupled and coupled-pinned rods, in deck order
// (CoupledKinematics::rigid's order): (is a rod, index into System::bodies or System::rods).
std::vector<std::pair<bool, std::size_t>> rigid_objects(const moorsim_system& s) {
  std::vector<std::pair<bool, std::size_t>> out;
  const moorsim::System& sys = s.deck.system;
  for (std::size_t b = 0; b < sys.bodies.size(); ++b) {
    if (sys.bodies[b].kind == moorsim::BodyKind::Coupled ||
        sys.bodies[b].kind == moorsim::BodyKind::Pinned)
      out.emplace_back(false, b);
  }
  for (std::size_t r = 0; r < sys.rods.size(); ++r) {
    if (sys.rods[r].kind == moorsim::RodKind::Coupled ||
        sys.rods[r].kind == moorsim::RodKind::CoupledPinned)
      out.emplace_back(true, r);
  }
  return out;
}

// ---- Handles -----------------------------------------------------------------------------------

moorsim::ReadOptions read_options(double depth) {
  moorsim::ReadOptions o;
  if (std::isnan(depth)) return o;
  if (!std::isfinite(depth) || !(depth > 0.0)) {
    fail(MOORSIM_ERROR_INPUT,
         fmt::format("argument 'depth' must be positive and finite (or NaN: the deck's), got {}",
                     depth));
  }
  o.depth = depth;
  return o;
}

void make_handle(moorsim::Deck deck, moorsim_system** out) {
  auto h = std::make_unique<moorsim_system>();
  h->deck = std::move(deck);
  h->coupled = static_cast<std::size_t>(h->deck.system.count(moorsim::PointKind::Vessel));
  h->channels = moorsim::output_channels(h->deck);
  h->statics = moorsim::make_statics_state(h->deck.system);
  *out = h.release();
}

const std::shared_ptr<const moorsim::DynamicModel>& model_of(moorsim_system& s) {
  if (!s.model) {
    s.model = std::make_shared<const moorsim::DynamicModel>(s.deck.system, s.deck.dynamics);
  }
  return s.model;
}

double channel_tension(const moorsim_system& s, std::size_t line, int node) {
  moorsim::OutputChannel c;
  c.object = moorsim::ChannelObject::LineNode;
  c.id = s.deck.system.lines[line].id;
  c.node = node;
  c.quantity = moorsim::ChannelQuantity::Tension;
  return s.model->channel_value(s.other.work, c);
}

// Copies `text` with its NUL into `buffer` of `capacity` bytes (channel names and units).
void copy_text(const std::string& text, char* buffer, std::size_t capacity) {
  if (text.size() + 1 > capacity) {
    fail(MOORSIM_ERROR_INPUT,
         fmt::format("buffer of {} bytes is too small for '{}' ({} bytes with the terminating NUL)",
                     capacity, text, text.size() + 1));
  }
  std::memcpy(buffer, text.c_str(), text.size() + 1);
}

std::size_t need_node(const moorsim_system& s, std::size_t line, int node) {
  return need_index(node, static_cast<std::size_t>(s.deck.system.lines[line].segments) + 1, "node");
}

}  // namespace

extern "C" {

const char* moorsim_version(void) {
  return moorsim::kVersion;
}

const char* moorsim_last_error(void) {
  return t_message_lost ? "out of memory (the error message could not be stored)"
                        : t_message.c_str();
}

const char* moorsim_status_string(int status) {
  switch (status) {
#define MOORSIM_STATUS_CASE(name, value, description) \
  case value:                                         \
    return description;
    MOORSIM_STATUS_LIST(MOORSIM_STATUS_CASE)
#undef MOORSIM_STATUS_CASE
  }
  return "unknown status";
}

// ---- Systems
// --------------------------------------------------------------------------------------

int moorsim_system_create_from_file(const char* path, double depth, moorsim_system** out) {
  return guarded(__func__, [&] {
    need(out, "out");
    need(path, "path");
    const moorsim::ReadOptions options = read_options(depth);
    make_handle(moorsim::read_deck(path, options), out);
  });
}

int moorsim_system_create_from_string(const char* text, const char* name, double depth,
                                      moorsim_system** out) {
  return guarded(__func__, [&] {
    need(out, "out");
    need(text, "text");
    const std::string file = name != nullptr ? name : "<string>";
    const moorsim::ReadOptions options = read_options(depth);
    make_handle(moorsim::parse_deck(text, file, moorsim::DeckFormat::Auto, options), out);
  });
}

int moorsim_system_destroy(moorsim_system* system) {
  return guarded(__func__, [&] { delete &need_handle(system); });
}

int moorsim_system_line_count(const moorsim_system* system, int* count) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(count, "count") = static_cast<int>(s.deck.system.lines.size());
  });
}

int moorsim_system_point_count(const moorsim_system* system, int* count) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(count, "count") = static_cast<int>(s.deck.system.points.size());
  });
}

int moorsim_system_coupled_point_count(const moorsim_system* system, int* count) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(count, "count") = static_cast<int>(coupled_count(s));
  });
}

int moorsim_system_coupled_point(const moorsim_system* system, int coupled, int* point) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(point, "point");
    std::size_t k = need_index(coupled, coupled_count(s), "coupled point");
    for (std::size_t i = 0; i < s.deck.system.points.size(); ++i) {
      if (s.deck.system.points[i].kind != moorsim::PointKind::Vessel) continue;
      if (k-- == 0) {
        *point = static_cast<int>(i);
        return;
      }
    }
  });
}

int moorsim_system_line_id(const moorsim_system* system, int line, int* id) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(id, "id");
    *id = s.deck.system.lines[need_index(line, s.deck.system.lines.size(), "line")].id;
  });
}

int moorsim_system_line_segment_count(const moorsim_system* system, int line, int* segments) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(segments, "segments");
    *segments = s.deck.system.lines[need_index(line, s.deck.system.lines.size(), "line")].segments;
  });
}

int moorsim_system_line_length(const moorsim_system* system, int line, double* length) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(length, "length") =
        s.deck.system.lines[need_index(line, s.deck.system.lines.size(), "line")]
            .unstretched_length;
  });
}

int moorsim_system_line_node_outputs(const moorsim_system* system, int line, char* buffer,
                                     size_t capacity) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(buffer, "buffer");
    const std::string& letters =
        s.deck.system.lines[need_index(line, s.deck.system.lines.size(), "line")].node_outputs;
    copy_text(letters == "-" ? std::string() : letters, buffer, capacity);
  });
}

int moorsim_system_line_points(const moorsim_system* system, int line, int* point_a, int* point_b) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(point_a, "point_a");
    need(point_b, "point_b");
    const auto& l = s.deck.system.lines[need_index(line, s.deck.system.lines.size(), "line")];
    *point_a = l.anchor;
    *point_b = l.fairlead;
  });
}

int moorsim_system_point_id(const moorsim_system* system, int point, int* id) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(id, "id");
    *id = s.deck.system.points[need_index(point, s.deck.system.points.size(), "point")].id;
  });
}

int moorsim_system_point_kind(const moorsim_system* system, int point, int* kind) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(kind, "kind");
    switch (s.deck.system.points[need_index(point, s.deck.system.points.size(), "point")].kind) {
      case moorsim::PointKind::Fixed:
        *kind = MOORSIM_POINT_FIXED;
        break;
      case moorsim::PointKind::Vessel:
        *kind = MOORSIM_POINT_VESSEL;
        break;
      case moorsim::PointKind::Free:
        *kind = MOORSIM_POINT_FREE;
        break;
    }
  });
}

int moorsim_system_point_position(const moorsim_system* system, int point, double position[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(position, "position");
    write3(s.deck.system.points[need_index(point, s.deck.system.points.size(), "point")].position,
           position);
  });
}

int moorsim_system_depth(const moorsim_system* system, double* depth) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(depth, "depth") = s.deck.system.environment.depth;
  });
}

// ---- Quasi-static analysis ---------------------------------------------------------------------

int moorsim_statics_solve(moorsim_system* system, const double offset[6]) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need(offset, "offset");
    moorsim::Pose pose;
    for (int k = 0; k < 3; ++k) {
      pose.translation[k] = need_finite(offset[k], "offset");
      pose.rotation[k] = need_finite(offset[3 + k], "offset");
    }
    // Solve on a copy: a failed solve leaves the last good solution (and its warm start) in place.
    moorsim::StaticsState trial = s.statics;
    const moorsim::StaticsSummary sum =
        moorsim::solve_statics(s.deck.system, pose, trial, s.deck.statics);
    if (!sum.converged()) {
      fail(MOORSIM_ERROR_SOLVER,
           fmt::format("the quasi-static solve did not converge ({}) after {} iterations, "
                       "residual {:.3g} N: {}",
                       moorsim::to_string(sum.status), sum.iterations, sum.residual, sum.message));
    }
    s.statics = std::move(trial);
    s.statics_solved = true;
    s.platform_stiffness.reset();
  });
}

int moorsim_platform_solve(moorsim_system* system, const moorsim_body* body, const double load[6],
                           double offset[6]) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need(body, "body");
    need(offset, "offset");
    moorsim::RigidBody b;
    b.mass = body->mass;
    b.volume = body->volume;
    b.waterplane_area = body->waterplane_area;
    for (int k = 0; k < 3; ++k) {
      b.center_of_gravity[k] = body->center_of_gravity[k];
      b.center_of_buoyancy[k] = body->center_of_buoyancy[k];
      b.waterplane_second_moments[k] = body->waterplane_moments[k];
    }
    b.waterplane_first_moments = {body->waterplane_first_moments[0],
                                  body->waterplane_first_moments[1]};
    if (body->hydrostatic_stiffness != nullptr) {
      b.hydrostatic_stiffness = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(
          body->hydrostatic_stiffness);
    }
    moorsim::Vector6d l = moorsim::Vector6d::Zero();
    if (load != nullptr) {
      for (int k = 0; k < 6; ++k)
        l[k] = load[k];
    }
    moorsim::PlatformOptions options;
    options.network = s.deck.statics;
    moorsim::PlatformEquilibrium eq =
        moorsim::solve_platform_equilibrium(s.deck.system, b, l, options);
    if (eq.summary.status == moorsim::SolverStatus::InvalidInput) {
      fail(MOORSIM_ERROR_INPUT, eq.summary.message);
    }
    if (!eq.summary.converged()) {
      fail(MOORSIM_ERROR_SOLVER,
           fmt::format("the platform equilibrium did not converge ({}) after {} iterations, "
                       "residual {:.3g} N, {:.3g} N m: {}",
                       moorsim::to_string(eq.summary.status), eq.summary.iterations,
                       eq.summary.force_residual, eq.summary.moment_residual, eq.summary.message));
    }
    for (int k = 0; k < 3; ++k) {
      offset[k] = eq.pose.translation[k];
      offset[3 + k] = eq.pose.rotation[k];
    }
    s.statics = std::move(eq.statics);
    s.statics_solved = true;
    s.platform_stiffness = eq.stiffness;
  });
}

int moorsim_platform_stiffness(const moorsim_system* system, double stiffness[36]) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(stiffness, "stiffness");
    if (!s.platform_stiffness) {
      fail(MOORSIM_ERROR_INPUT,
           "there is no platform equilibrium: call moorsim_platform_solve (successfully) first");
    }
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j)
        stiffness[6 * i + j] = (*s.platform_stiffness)(i, j);
    }
  });
}

int moorsim_statics_fairlead_tension(const moorsim_system* system, int line, double* tension) {
  return guarded(__func__, [&] {
    const auto& s = need_statics(need_handle(system));
    need(tension, "tension");
    *tension = s.statics.results()
                   .lines[need_index(line, s.deck.system.lines.size(), "line")]
                   .force_on_fairlead.norm();
  });
}

int moorsim_statics_anchor_tension(const moorsim_system* system, int line, double* tension) {
  return guarded(__func__, [&] {
    const auto& s = need_statics(need_handle(system));
    need(tension, "tension");
    *tension = s.statics.results()
                   .lines[need_index(line, s.deck.system.lines.size(), "line")]
                   .force_on_anchor.norm();
  });
}

int moorsim_statics_point_position(const moorsim_system* system, int point, double position[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_statics(need_handle(system));
    need(position, "position");
    write3(s.statics.point_positions[need_index(point, s.deck.system.points.size(), "point")],
           position);
  });
}

int moorsim_statics_vessel_load(const moorsim_system* system, double load[6]) {
  return guarded(__func__, [&] {
    const auto& s = need_statics(need_handle(system));
    need(load, "load");
    for (int k = 0; k < 6; ++k)
      load[k] = s.statics.results().vessel_load[k];
  });
}

int moorsim_statics_stiffness(const moorsim_system* system, double stiffness[36]) {
  return guarded(__func__, [&] {
    const auto& s = need_statics(need_handle(system));
    need(stiffness, "stiffness");
    const moorsim::Matrix6d k =
        moorsim::vessel_stiffness(s.deck.system, s.statics, s.deck.statics.line);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j)
        stiffness[6 * i + j] = k(i, j);
    }
  });
}

// ---- Dynamic analysis
// ----------------------------------------------------------------------------

int moorsim_dynamics_init(moorsim_system* system, double t0, double dt_coupling,
                          const double* positions, const double* velocities) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need_finite(t0, "t0");
    need_finite(dt_coupling, "dt_coupling");
    const auto& model = model_of(s);
    const std::size_t nc = coupled_count(s);
    mm::InitInput in;
    in.model = model;
    in.time = t0;
    in.options.coupling_step = dt_coupling;
    in.channels = s.channels;
    in.coupled = model->vessel_kinematics(moorsim::Pose{});
    if (positions != nullptr) in.coupled.positions = read_vectors(positions, nc, "positions");
    if (velocities != nullptr) in.coupled.velocities = read_vectors(velocities, nc, "velocities");
    in.coupled.orientations = s.orientations;
    if (s.rigid.empty()) s.rigid = model->deck_rigid_motion();
    in.coupled.rigid = s.rigid;
    mm::Parameters p;
    mm::Inputs u;
    mm::ContinuousStates x;
    mm::ConstraintStates z;
    mm::OtherStates other;
    mm::Outputs y;
    mm::InitOutput out;
    mm::init(in, p, u, x, z, other, y, out);
    s.p = std::move(p);
    s.u = std::move(u);
    s.x = std::move(x);
    s.z = z;
    s.other = std::move(other);
    s.y = std::move(y);
    s.init_out = std::move(out);
    reset_scratch(s);  // its force evaluations count from this init
    s.t = t0;
    s.n = 0;
    s.lin.reset();
    s.dynamics_ready = true;
  });
}

int moorsim_dynamics_set_option(moorsim_system* system, const char* name, double value) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    const std::string_view option(need(name, "name"));
    need_finite(value, "value");
    moorsim::DynamicsOptions o = s.deck.dynamics;
    moorsim::set_moordyn_option(o, option, value);
    o.validate();  // InputError naming the violated constraint; the handle is unchanged
    s.deck.dynamics = o;
    s.model.reset();
    s.dynamics_ready = false;
    s.lin.reset();
  });
}

int moorsim_dynamics_get_option(const moorsim_system* system, const char* name, double* value) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    const std::string_view option(need(name, "name"));
    need(value, "value");
    *value = moorsim::moordyn_option(s.deck.dynamics, option);
  });
}

int moorsim_dynamics_relaxation(const moorsim_system* system, int* relaxed, int* converged,
                                double* simulated_time) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(relaxed, "relaxed");
    need(converged, "converged");
    need(simulated_time, "simulated_time");
    *relaxed = s.init_out.initial.relaxed ? 1 : 0;
    *converged = s.init_out.initial.converged() ? 1 : 0;
    *simulated_time = s.init_out.initial.simulated_time;
  });
}

int moorsim_dynamics_step(moorsim_system* system, double t, double dt, const double* positions,
                          const double* velocities, double* forces) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need_dynamics(s);
    need_finite(t, "t");
    need_finite(dt, "dt");
    if (!(dt > 0.0))
      fail(MOORSIM_ERROR_INPUT, fmt::format("argument 'dt' must be positive, got {}", dt));
    if (std::abs(t - s.t) > 1e-6 * dt) {
      fail(MOORSIM_ERROR_INPUT,
           fmt::format("argument 't' = {} is not the state's time {} (step from where the last "
                       "step ended)",
                       t, s.t));
    }
    s.inputs.resize(2);
    mm::Inputs& next = s.inputs[1];
    read_kinematics(s, positions, velocities, next.coupled);
    copy_loads(next.node_loads, s.u.node_loads);
    s.x_next.x = s.x.x;
    s.x_next.friction_anchors = s.x.friction_anchors;
    s.x_next.genalpha.swap(s.x.genalpha);  // exchanged, not copied (see on_own_step)
    s.x_next.wave_tracks.swap(s.x.wave_tracks);
    s.z_next.splines = s.z.splines;
    // This call's coupling step, for this call only (the handle's stays, e.g. for checkpoints).
    const double coupling_step = s.p.options.coupling_step;
    s.p.options.coupling_step = dt;
    try {
      // The run loop's step (moorsim/run_loop.hpp): update_states then calc_output from the
      // handle's inputs at t, which are the step's start, without interpolating copies of them.
      on_own_step(s, [&] {
        moorsim::RunLoop::step_instance(t, s.u, next, s.p, s.x_next, s.z_next, s.other, s.y_next);
      });
    } catch (...) {
      s.p.options.coupling_step = coupling_step;
      throw;
    }
    s.p.options.coupling_step = coupling_step;
    std::swap(s.u_next, next);
    commit_step(s, t + dt);
    if (forces != nullptr) {
      for (std::size_t k = 0; k < s.y.coupled_forces.size(); ++k)
        write3(s.y.coupled_forces[k], forces + 3 * k);
    }
  });
}

int moorsim_dynamics_force_evaluations(const moorsim_system* system, long long* count) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    *need(count, "count") =
        s.other.work.integrator.force_evaluations + s.scratch.work.integrator.force_evaluations;
  });
}

int moorsim_dynamics_time(const moorsim_system* system, double* t) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    *need(t, "t") = s.t;
  });
}

int moorsim_dynamics_state_size(const moorsim_system* system, int* size) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    *need(size, "size") = static_cast<int>(s.x.x.size());
  });
}

int moorsim_dynamics_coupled_forces(const moorsim_system* system, double* forces) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(forces, "forces");
    for (std::size_t k = 0; k < s.y.coupled_forces.size(); ++k)
      write3(s.y.coupled_forces[k], forces + 3 * k);
  });
}

int moorsim_dynamics_coupled_moments(const moorsim_system* system, double* moments) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(moments, "moments");
    for (std::size_t k = 0; k < s.y.coupled_moments.size(); ++k)
      write3(s.y.coupled_moments[k], moments + 3 * k);
  });
}

int moorsim_dynamics_node_position(const moorsim_system* system, int line, int node,
                                   double position[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(position, "position");
    const std::size_t l = need_index(line, s.deck.system.lines.size(), "line");
    write3(s.other.work.results().node_positions[l][need_node(s, l, node)], position);
  });
}

int moorsim_dynamics_node_velocity(const moorsim_system* system, int line, int node,
                                   double velocity[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(velocity, "velocity");
    const std::size_t l = need_index(line, s.deck.system.lines.size(), "line");
    write3(s.other.work.results().node_velocities[l][need_node(s, l, node)], velocity);
  });
}

int moorsim_dynamics_node_moment(const moorsim_system* system, int line, int node,
                                 double moment[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(moment, "moment");
    const std::size_t l = need_index(line, s.deck.system.lines.size(), "line");
    write3(s.other.work.results().node_moments[l][need_node(s, l, node)], moment);
  });
}

int moorsim_dynamics_node_tension(const moorsim_system* system, int line, int node,
                                  double* tension) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(tension, "tension");
    const std::size_t l = need_index(line, s.deck.system.lines.size(), "line");
    *tension = channel_tension(s, l, static_cast<int>(need_node(s, l, node)));
  });
}

int moorsim_dynamics_fairlead_tension(const moorsim_system* system, int line, double* tension) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(tension, "tension");
    const std::size_t l = need_index(line, s.deck.system.lines.size(), "line");
    *tension = channel_tension(s, l, s.deck.system.lines[l].segments);
  });
}

int moorsim_dynamics_anchor_tension(const moorsim_system* system, int line, double* tension) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(tension, "tension");
    *tension = channel_tension(s, need_index(line, s.deck.system.lines.size(), "line"), 0);
  });
}

int moorsim_dynamics_point_force(const moorsim_system* system, int point, double force[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(force, "force");
    write3(s.other.work.results()
               .point_forces[need_index(point, s.deck.system.points.size(), "point")],
           force);
  });
}

int moorsim_dynamics_point_position(const moorsim_system* system, int point, double position[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(position, "position");
    write3(s.other.work.results()
               .point_positions[need_index(point, s.deck.system.points.size(), "point")],
           position);
  });
}

int moorsim_dynamics_point_velocity(const moorsim_system* system, int point, double velocity[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(velocity, "velocity");
    write3(s.other.work.results()
               .point_velocities[need_index(point, s.deck.system.points.size(), "point")],
           velocity);
  });
}

int moorsim_dynamics_node_force(const moorsim_system* system, int line, int node, double force[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(force, "force");
    const std::size_t l = need_index(line, s.deck.system.lines.size(), "line");
    write3(s.other.work.results().node_forces[l][need_node(s, l, node)], force);
  });
}

int moorsim_dynamics_set_node_loads(moorsim_system* system, int line, const double* loads) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need_dynamics(s);
    const std::size_t l = need_index(line, s.deck.system.lines.size(), "line");
    const auto nodes = static_cast<std::size_t>(s.deck.system.lines[l].segments) + 1;
    mm::Inputs u = s.u;
    if (loads != nullptr) {
      if (u.node_loads.empty()) {
        u.node_loads.resize(s.deck.system.lines.size());
        for (std::size_t k = 0; k < u.node_loads.size(); ++k) {
          u.node_loads[k].assign(static_cast<std::size_t>(s.deck.system.lines[k].segments) + 1,
                                 Vec3::Zero());
        }
      }
      u.node_loads[l] = read_vectors(loads, nodes, "loads");
    } else if (!u.node_loads.empty()) {
      u.node_loads[l].assign(nodes, Vec3::Zero());
      bool any = false;
      for (const auto& line_loads : u.node_loads) {
        for (const Vec3& f : line_loads)
          any = any || !f.isZero(0.0);
      }
      if (!any) u.node_loads.clear();
    }
    on_own_states(s, [&] { mm::calc_output(s.t, u, s.p, s.x, s.z, s.other, s.y_next); });
    std::swap(s.y, s.y_next);
    s.u = std::move(u);
    s.lin.reset();
  });
}

int moorsim_dynamics_set_orientations(moorsim_system* system, const double* rotations) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    std::vector<Eigen::Matrix3d> orientations;
    if (rotations != nullptr)
      orientations = read_rotations(s, rotations, coupled_count(s), "rotations");
    if (s.dynamics_ready) {
      // The inputs at the handle's time change: re-evaluate its outputs (the states stay).
      mm::Inputs u = s.u;
      u.coupled.orientations = orientations;
      on_own_states(s, [&] { mm::calc_output(s.t, u, s.p, s.x, s.z, s.other, s.y_next); });
      std::swap(s.y, s.y_next);
      s.u = std::move(u);
      s.lin.reset();
    }
    s.orientations = std::move(orientations);
  });
}

int moorsim_dynamics_orientations(const moorsim_system* system, double* rotations) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(rotations, "rotations");
    const std::size_t nc = coupled_count(s);
    for (std::size_t k = 0; k < nc; ++k) {
      write_rotation(s.orientations.empty() ? Eigen::Matrix3d::Identity() : s.orientations[k],
                     rotations + 9 * k);
    }
  });
}

// ---- Bodies and rods
// -------------------------------------------------------------------------------

int moorsim_system_body_count(const moorsim_system* system, int* count) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(count, "count") = static_cast<int>(s.deck.system.bodies.size());
  });
}

int moorsim_system_rod_count(const moorsim_system* system, int* count) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(count, "count") = static_cast<int>(s.deck.system.rods.size());
  });
}

int moorsim_system_body_id(const moorsim_system* system, int body, int* id) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(id, "id");
    *id = s.deck.system.bodies[need_index(body, s.deck.system.bodies.size(), "body")].id;
  });
}

int moorsim_system_body_kind(const moorsim_system* system, int body, int* kind) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(kind, "kind");
    switch (s.deck.system.bodies[need_index(body, s.deck.system.bodies.size(), "body")].kind) {
      case moorsim::BodyKind::Fixed:
        *kind = MOORSIM_BODY_FIXED;
        break;
      case moorsim::BodyKind::Free:
        *kind = MOORSIM_BODY_FREE;
        break;
      case moorsim::BodyKind::Coupled:
        *kind = MOORSIM_BODY_COUPLED;
        break;
      case moorsim::BodyKind::Pinned:
        *kind = MOORSIM_BODY_PINNED;
        break;
    }
  });
}

int moorsim_system_body_pose(const moorsim_system* system, int body, double position[3],
                             double* rotation) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(position, "position");
    const auto& b = s.deck.system.bodies[need_index(body, s.deck.system.bodies.size(), "body")];
    write3(b.position, position);
    if (rotation != nullptr) write_rotation(b.orientation, rotation);
  });
}

int moorsim_system_rod_id(const moorsim_system* system, int rod, int* id) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(id, "id");
    *id = s.deck.system.rods[need_index(rod, s.deck.system.rods.size(), "rod")].id;
  });
}

int moorsim_system_rod_kind(const moorsim_system* system, int rod, int* kind) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(kind, "kind");
    switch (s.deck.system.rods[need_index(rod, s.deck.system.rods.size(), "rod")].kind) {
      case moorsim::RodKind::Fixed:
        *kind = MOORSIM_ROD_FIXED;
        break;
      case moorsim::RodKind::Free:
        *kind = MOORSIM_ROD_FREE;
        break;
      case moorsim::RodKind::Pinned:
        *kind = MOORSIM_ROD_PINNED;
        break;
      case moorsim::RodKind::Coupled:
        *kind = MOORSIM_ROD_COUPLED;
        break;
      case moorsim::RodKind::CoupledPinned:
        *kind = MOORSIM_ROD_COUPLED_PINNED;
        break;
      case moorsim::RodKind::Body:
        *kind = MOORSIM_ROD_BODY;
        break;
      case moorsim::RodKind::BodyPinned:
        *kind = MOORSIM_ROD_BODY_PINNED;
        break;
    }
  });
}

int moorsim_system_rod_segment_count(const moorsim_system* system, int rod, int* segments) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(segments, "segments");
    *segments = s.deck.system.rods[need_index(rod, s.deck.system.rods.size(), "rod")].segments;
  });
}

int moorsim_dynamics_body_pose(const moorsim_system* system, int body, double position[3],
                               double* rotation) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(position, "position");
    const auto& b =
        s.other.work.results().bodies[need_index(body, s.deck.system.bodies.size(), "body")];
    write3(b.position, position);
    if (rotation != nullptr) write_rotation(b.orientation, rotation);
  });
}

int moorsim_dynamics_body_velocity(const moorsim_system* system, int body, double* velocity,
                                   double* angular_velocity) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    const auto& b =
        s.other.work.results().bodies[need_index(body, s.deck.system.bodies.size(), "body")];
    if (velocity != nullptr) write3(b.velocity, velocity);
    if (angular_velocity != nullptr) write3(b.angular_velocity, angular_velocity);
  });
}

int moorsim_dynamics_body_load(const moorsim_system* system, int body, double load[6]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(load, "load");
    const auto& b =
        s.other.work.results().bodies[need_index(body, s.deck.system.bodies.size(), "body")];
    write3(b.force, load);
    write3(b.moment, load + 3);
  });
}

int moorsim_dynamics_body_mass(const moorsim_system* system, int body, double mass[36]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(mass, "mass");
    write_matrix6(
        s.other.work.results().bodies[need_index(body, s.deck.system.bodies.size(), "body")].mass,
        mass);
  });
}

int moorsim_dynamics_rod_node_position(const moorsim_system* system, int rod, int node,
                                       double position[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(position, "position");
    const auto& r = s.other.work.results().rods[need_index(rod, s.deck.system.rods.size(), "rod")];
    write3(r.node_positions[need_index(node, r.node_positions.size(), "node")], position);
  });
}

int moorsim_dynamics_rod_node_velocity(const moorsim_system* system, int rod, int node,
                                       double velocity[3]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(velocity, "velocity");
    const auto& r = s.other.work.results().rods[need_index(rod, s.deck.system.rods.size(), "rod")];
    write3(r.node_velocities[need_index(node, r.node_velocities.size(), "node")], velocity);
  });
}

int moorsim_dynamics_rod_load(const moorsim_system* system, int rod, double load[6]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(load, "load");
    const auto& r = s.other.work.results().rods[need_index(rod, s.deck.system.rods.size(), "rod")];
    write3(r.force, load);
    write3(r.moment, load + 3);
  });
}

int moorsim_dynamics_rod_mass(const moorsim_system* system, int rod, double mass[36]) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(mass, "mass");
    write_matrix6(
        s.other.work.results().rods[need_index(rod, s.deck.system.rods.size(), "rod")].mass, mass);
  });
}

int moorsim_dynamics_segment_tension(const moorsim_system* system, int line, int segment,
                                     double* tension) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(tension, "tension");
    const auto& t = s.other.work.results()
                        .segment_tensions[need_index(line, s.deck.system.lines.size(), "line")];
    *tension = t[need_index(segment, t.size(), "segment")];
  });
}

// ---- VTK snapshots
// ---------------------------------------------------------------------------------

int moorsim_dynamics_save_vtk(const moorsim_system* system, const char* path, int line) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(path, "path");
    const auto& lines = s.deck.system.lines;
    std::vector<std::size_t> which;
    if (line == -1) {
      for (std::size_t l = 0; l < lines.size(); ++l)
        which.push_back(l);
    } else {
      which.push_back(need_index(line, lines.size(), "line"));
    }
    std::vector<std::vector<Vec3>> nodes;
    std::vector<std::vector<double>> tensions;
    std::vector<int> ids;
    for (const std::size_t l : which) {
      nodes.push_back(s.other.work.results().node_positions[l]);
      std::vector<double>& t = tensions.emplace_back(nodes.back().size());
      for (std::size_t k = 0; k < t.size(); ++k)
        t[k] = channel_tension(s, l, static_cast<int>(k));
      ids.push_back(lines[l].id);
    }
    try {
      moorsim::write_vtp(path, nodes, tensions, ids);
    } catch (const moorsim::Error& e) {
      fail(MOORSIM_ERROR_INPUT, e.what());
    }
  });
}

int moorsim_dynamics_save_rod_vtk(const moorsim_system* system, const char* path, int rod) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(path, "path");
    const std::size_t r = need_index(rod, s.deck.system.rods.size(), "rod");
    const auto& o = s.other.work.results().rods[r];
    const std::vector<std::vector<Vec3>> nodes = {o.node_positions}, forces = {o.node_forces};
    const int id = s.deck.system.rods[r].id;
    try {
      moorsim::write_vtp_arrays(path, nodes, {.vectors = {{"force", forces}}}, {&id, 1});
    } catch (const moorsim::Error& e) {
      fail(MOORSIM_ERROR_INPUT, e.what());
    }
  });
}

int moorsim_system_coupled_body_count(const moorsim_system* system, int* count) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(count, "count") = static_cast<int>(rigid_objects(s).size());
  });
}

int moorsim_system_coupled_body(const moorsim_system* system, int object, int* is_rod, int* id,
                                int* pinned) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    const auto objects = rigid_objects(s);
    const auto [rod, index] = objects[need_index(object, objects.size(), "object")];
    const moorsim::System& sys = s.deck.system;
    if (is_rod != nullptr) *is_rod = rod ? 1 : 0;
    if (id != nullptr) *id = rod ? sys.rods[index].id : sys.bodies[index].id;
    if (pinned != nullptr) {
      *pinned = (rod ? sys.rods[index].kind == moorsim::RodKind::CoupledPinned
                     : sys.bodies[index].kind == moorsim::BodyKind::Pinned)
                    ? 1
                    : 0;
    }
  });
}

int moorsim_dynamics_set_body_motion(moorsim_system* system, int object, const double position[3],
                                     const double rotation[9], const double velocity[3],
                                     const double angular_velocity[3],
                                     const double acceleration[3]) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    const auto objects = rigid_objects(s);
    const std::size_t k = need_index(object, objects.size(), "object");
    const auto& model = model_of(s);
    std::vector<moorsim::RigidMotion> rigid = s.rigid;
    if (rigid.empty()) rigid = model->deck_rigid_motion();
    moorsim::RigidMotion m;
    const auto vector = [&](const double* v, const char* name) {
      Vec3 out = Vec3::Zero();
      if (v == nullptr) return out;
      out = Vec3(v[0], v[1], v[2]);
      if (!out.allFinite())
        fail(MOORSIM_ERROR_INPUT, fmt::format("argument '{}' is not finite", name));
      return out;
    };
    m.position = vector(need(position, "position"), "position");
    m.orientation = model->deck_rigid_motion()[k].orientation;
    if (rotation != nullptr) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
          m.orientation(i, j) = rotation[3 * i + j];
      }
      std::string why;
      if (!mm::is_rotation(m.orientation, &why)) {
        fail(MOORSIM_ERROR_INPUT,
             fmt::format("argument 'rotation': {} {}: not a rotation matrix: {}",
                         objects[k].first ? "rod" : "body",
                         objects[k].first ? s.deck.system.rods[objects[k].second].id
                                          : s.deck.system.bodies[objects[k].second].id,
                         why));
      }
    }
    m.velocity = vector(velocity, "velocity");
    m.angular_velocity = vector(angular_velocity, "angular_velocity");
    m.acceleration = vector(acceleration, "acceleration");
    rigid[k] = m;
    s.rigid = std::move(rigid);
    s.lin.reset();
  });
}

int moorsim_dynamics_body_loads(const moorsim_system* system, double* loads) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(loads, "loads");
    for (std::size_t k = 0; k < s.y.rigid_forces.size(); ++k) {
      write3(s.y.rigid_forces[k], loads + 6 * k);
      write3(s.y.rigid_moments[k], loads + 6 * k + 3);
    }
  });
}

// ---- Output channels
// -----------------------------------------------------------------------------

int moorsim_channel_count(const moorsim_system* system, int* count) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    *need(count, "count") = static_cast<int>(s.channels.size());
  });
}

int moorsim_channel_name(const moorsim_system* system, int channel, char* buffer, size_t capacity) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(buffer, "buffer");
    copy_text(s.channels[need_index(channel, s.channels.size(), "channel")].name, buffer, capacity);
  });
}

int moorsim_channel_unit(const moorsim_system* system, int channel, char* buffer, size_t capacity) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(buffer, "buffer");
    copy_text(s.channels[need_index(channel, s.channels.size(), "channel")].unit, buffer, capacity);
  });
}

int moorsim_channel_value(const moorsim_system* system, int channel, double* value) {
  return guarded(__func__, [&] {
    const auto& s = need_handle(system);
    need(value, "value");
    const std::size_t c = need_index(channel, s.channels.size(), "channel");
    need_dynamics(s);
    *value = s.y.channels[c];
  });
}

// ---- Module interface --------------------------------------------------------------------------

int moorsim_module_update_states(moorsim_system* system, double t, int count, const double* times,
                                 const double* positions, const double* velocities) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need_dynamics(s);
    need_finite(t, "t");
    if (count < 1)
      fail(MOORSIM_ERROR_INPUT, fmt::format("argument 'count' must be >= 1, got {}", count));
    need(times, "times");
    if (std::abs(t - s.t) > 1e-6 * s.p.options.coupling_step) {
      fail(MOORSIM_ERROR_INPUT,
           fmt::format("argument 't' = {} is not the state's time {}", t, s.t));
    }
    const std::size_t nc = coupled_count(s);
    s.inputs.resize(static_cast<std::size_t>(count));
    s.input_times.resize(static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < s.inputs.size(); ++k) {
      s.input_times[k] = need_finite(times[k], "times");
      read_kinematics(s, positions == nullptr ? nullptr : positions + 3 * nc * k,
                      velocities == nullptr ? nullptr : velocities + 3 * nc * k,
                      s.inputs[k].coupled);
      copy_loads(s.inputs[k].node_loads, s.u.node_loads);
    }
    s.x_next.x = s.x.x;  // copied in place
    s.x_next.friction_anchors = s.x.friction_anchors;
    s.x_next.genalpha.swap(s.x.genalpha);  // exchanged, not copied (see on_own_step)
    s.x_next.wave_tracks.swap(s.x.wave_tracks);
    s.z_next.splines = s.z.splines;
    const double t_next = t + s.p.options.coupling_step;
    on_own_step(s, [&] {
      mm::update_states(t, s.n, s.inputs, s.input_times, s.p, s.x_next, s.z_next, s.other);
      std::swap(s.u_next, s.other.input_end_);  // the inputs at t_next it interpolated
      mm::calc_output(t_next, s.u_next, s.p, s.x_next, s.z_next, s.other, s.y_next);
    });
    commit_step(s, t_next);
  });
}

int moorsim_module_calc_output(moorsim_system* system, double t, const double* positions,
                               const double* velocities, double* forces, double* moments) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need_dynamics(s);
    need_finite(t, "t");
    need(forces, "forces");
    mm::Inputs& u = s.u_next;  // free between steps
    read_kinematics(s, positions, velocities, u.coupled);
    copy_loads(u.node_loads, s.u.node_loads);
    // The handle's own inputs: its outputs are those (they depend on the time only through the
    // states and inputs). Other inputs are a trial, evaluated in the scratch states.
    const bool own = u.coupled.positions == s.u.coupled.positions &&
                     u.coupled.velocities == s.u.coupled.velocities &&
                     u.coupled.orientations == s.u.coupled.orientations &&
                     same_motion(u.coupled.rigid, s.u.coupled.rigid);
    if (!own) mm::calc_output(t, u, s.p, s.x, s.z, s.scratch, s.y_next);
    const mm::Outputs& y = own ? s.y : s.y_next;
    for (std::size_t k = 0; k < y.coupled_forces.size(); ++k) {
      write3(y.coupled_forces[k], forces + 3 * k);
      if (moments != nullptr) write3(y.coupled_moments[k], moments + 3 * k);
    }
  });
}

int moorsim_module_linearize(moorsim_system* system, int* nx, int* nu, int* ny) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need_dynamics(s);
    need(nx, "nx");
    need(nu, "nu");
    need(ny, "ny");
    s.lin = mm::linearize(s.t, s.u, s.p, s.x, s.z, s.scratch);
    *nx = static_cast<int>(s.lin->x_op.size());
    *nu = static_cast<int>(s.lin->u_op.size());
    *ny = static_cast<int>(s.lin->y_op.size());
  });
}

int moorsim_module_jacobian(const moorsim_system* system, int which, double* matrix,
                            size_t capacity) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(matrix, "matrix");
    if (!s.lin) fail(MOORSIM_ERROR_INPUT, "no linearization: call moorsim_module_linearize first");
    const Eigen::MatrixXd* m = nullptr;
    switch (which) {
      case MOORSIM_DXDX:
        m = &s.lin->dXdx;
        break;
      case MOORSIM_DXDU:
        m = &s.lin->dXdu;
        break;
      case MOORSIM_DYDX:
        m = &s.lin->dYdx;
        break;
      case MOORSIM_DYDU:
        m = &s.lin->dYdu;
        break;
      default:
        fail(MOORSIM_ERROR_INDEX,
             fmt::format("jacobian {} is not one of MOORSIM_DXDX, MOORSIM_DXDU, MOORSIM_DYDX, "
                         "MOORSIM_DYDU (0 to 3)",
                         which));
    }
    const auto size = static_cast<std::size_t>(m->size());
    if (capacity < size) {
      fail(MOORSIM_ERROR_INPUT, fmt::format("capacity {} is smaller than the {} x {} = {} entries",
                                            capacity, m->rows(), m->cols(), size));
    }
    for (Eigen::Index i = 0; i < m->rows(); ++i) {
      for (Eigen::Index j = 0; j < m->cols(); ++j)
        matrix[static_cast<std::size_t>(i * m->cols() + j)] = (*m)(i, j);
    }
  });
}

int moorsim_module_operating_point(const moorsim_system* system, int which, double* values,
                                   size_t capacity) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(values, "values");
    if (!s.lin) fail(MOORSIM_ERROR_INPUT, "no linearization: call moorsim_module_linearize first");
    const Eigen::VectorXd* v = nullptr;
    switch (which) {
      case MOORSIM_OP_X:
        v = &s.lin->x_op;
        break;
      case MOORSIM_OP_XDOT:
        v = &s.lin->xdot_op;
        break;
      case MOORSIM_OP_U:
        v = &s.lin->u_op;
        break;
      case MOORSIM_OP_Y:
        v = &s.lin->y_op;
        break;
      default:
        fail(MOORSIM_ERROR_INDEX,
             fmt::format("operating point {} is not one of MOORSIM_OP_X, MOORSIM_OP_XDOT, "
                         "MOORSIM_OP_U, MOORSIM_OP_Y (0 to 3)",
                         which));
    }
    const auto size = static_cast<std::size_t>(v->size());
    if (capacity < size)
      fail(MOORSIM_ERROR_INPUT, fmt::format("capacity {} is smaller than {}", capacity, size));
    for (std::size_t k = 0; k < size; ++k)
      values[k] = (*v)[static_cast<Eigen::Index>(k)];
  });
}

int moorsim_module_end(moorsim_system* system) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    mm::end(s.p, s.u, s.x, s.z, s.other, s.y);
    reset_scratch(s);
    s.init_out = mm::InitOutput{};
    s.lin.reset();
    s.orientations.clear();
    s.rigid.clear();
    s.t = 0.0;
    s.n = 0;
    s.dynamics_ready = false;
  });
}

// ---- Checkpoints
// ---------------------------------------------------------------------------------

int moorsim_checkpoint_save(const moorsim_system* system, unsigned char* buffer, size_t capacity,
                            size_t* size) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(size, "size");
    const std::vector<std::uint8_t> bytes = mm::save_checkpoint(s.t, s.u, s.p, s.x, s.z);
    *size = bytes.size();
    if (buffer == nullptr) return;
    if (capacity < bytes.size()) {
      fail(MOORSIM_ERROR_INPUT, fmt::format("capacity {} is smaller than the checkpoint's {} bytes",
                                            capacity, bytes.size()));
    }
    std::memcpy(buffer, bytes.data(), bytes.size());
  });
}

namespace {

// Restores bytes into the handle, initialising its dynamics when it has none.
void restore_into(moorsim_system& s, std::span<const std::uint8_t> bytes) {
  const mm::CheckpointInfo info = mm::read_checkpoint_info(bytes);
  mm::Parameters p = s.dynamics_ready ? s.p : mm::Parameters{};
  if (!s.dynamics_ready) {
    mm::ModuleOptions options;
    options.coupling_step = info.coupling_step;
    p = mm::make_parameters(model_of(s), options, s.channels);
  }
  p.options.coupling_step = info.coupling_step;
  mm::Inputs u;
  mm::ContinuousStates x;
  mm::ConstraintStates z;
  mm::OtherStates other;
  const double t = mm::restore_checkpoint(bytes, p, u, x, z, other);
  mm::Outputs y;
  mm::calc_output(t, u, p, x, z, other, y);
  std::vector<Eigen::Matrix3d> orientations = u.coupled.orientations;  // the checkpoint's
  s.rigid = u.coupled.rigid;  // the bodies held where the checkpoint has them
  s.p = std::move(p);
  s.u = std::move(u);
  s.x = std::move(x);
  s.orientations = std::move(orientations);
  s.z = z;
  s.other = std::move(other);
  reset_scratch(s);  // its force evaluations count from this restore
  s.y = std::move(y);
  s.t = t;
  s.n = static_cast<int>(std::lround(t / info.coupling_step));
  s.lin.reset();
  if (!s.dynamics_ready) s.init_out = mm::InitOutput{};
  s.dynamics_ready = true;
}

}  // namespace

int moorsim_checkpoint_restore(moorsim_system* system, const unsigned char* buffer, size_t size) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need(buffer, "buffer");
    restore_into(s, std::span<const std::uint8_t>(buffer, size));
  });
}

int moorsim_checkpoint_save_file(const moorsim_system* system, const char* path) {
  return guarded(__func__, [&] {
    const auto& s = need_dynamics(need_handle(system));
    need(path, "path");
    mm::save_checkpoint_file(path, s.t, s.u, s.p, s.x, s.z);
  });
}

int moorsim_checkpoint_restore_file(moorsim_system* system, const char* path) {
  return guarded(__func__, [&] {
    auto& s = need_handle(system);
    need(path, "path");
    std::ifstream f(path, std::ios::binary);
    if (!f) {
      throw moorsim::InputError(moorsim::SourceLocation{path, 0},
                                "cannot open the checkpoint file");
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                          std::istreambuf_iterator<char>());
    try {
      restore_into(s, bytes);
    } catch (const moorsim::InputError& e) {
      throw moorsim::InputError(moorsim::SourceLocation{path, 0}, e.message());
    }
  });
}

}  // extern "C"
