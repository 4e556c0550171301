// moorsim's drop-in for MoorDyn v2's C API and its legacy API (include/MoorDyn2.h, MoorDyn.h;
// docs/migration.md), over moorsim's C API (moorsim/moorsim.h). A MoorDyn handle owns one
// moorsim_system; every function maps MoorDyn's call to moorsim's and moorsim's status to MoorDyn's
// codes. Nothing here evaluates forces: Step is one moorsim_dynamics_step.
//
// Coupled degrees of freedom in MoorDyn's order: the coupled bodies (6 each, 3 for a pinned one),
// then the coupled rods (6 each, 3 for a pinned one), then the coupled points (3 each), each group
// in deck order (System::layout). A body's or rod's 6 are x, y, z (its reference point, a rod's end
// A) and MoorDyn's angles a, b, c of R = Rx(a) Ry(b) Rz(c) (a body's body-to-world rotation, a
// rod's turn from its deck direction); their rates in xd are the velocity and the angular velocity.
// set_rigid() hands them to moorsim_dynamics_set_body_motion (the k-th body or rod of the layout
// is moorsim's coupled object k), coupled_forces() writes moorsim_dynamics_body_loads back.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "MoorDyn.h"
#include "MoorDyn2.h"
#include "moorsim/moorsim.h"

struct moorsim_moordyn_system;

struct moorsim_moordyn_line {
  moorsim_moordyn_system* system = nullptr;
  int index = 0;  // 0-based, deck order
};
struct moorsim_moordyn_point {
  moorsim_moordyn_system* system = nullptr;
  int index = 0;
};
struct moorsim_moordyn_rod {
  moorsim_moordyn_system* system = nullptr;
  int index = 0;
};
struct moorsim_moordyn_body {
  moorsim_moordyn_system* system = nullptr;
  int index = 0;
};

struct moorsim_moordyn_system {
  moorsim_system* ms = nullptr;
  std::vector<moorsim_moordyn_line> lines;
  std::vector<moorsim_moordyn_point> points;
  std::vector<moorsim_moordyn_rod> rods;     // deck order
  std::vector<moorsim_moordyn_body> bodies;  // deck order
  std::vector<int> coupled;                  // point index of each coupled point
  // The coupled objects in MoorDyn's order (see the top of this file) and their DOF count.
  struct Coupled {
    char kind = 'p';  // 'b' body, 'r' rod, 'p' point
    int index = 0;    // into the deck's bodies, rods or points (0-based)
    int dofs = 3;
  };
  std::vector<Coupled> layout;
  std::size_t dofs = 0;               // MoorDyn_NCoupledDOF
  std::size_t point_dofs = 0;         // where the coupled points begin in x, xd and f
  std::size_t rigid = 0;              // the coupled bodies and rods (the layout's first entries)
  std::vector<double> rigid_loads;    // moorsim_dynamics_body_loads: 6 per coupled body or rod
  int verbosity = MOORDYN_NO_OUTPUT;  // terminal level
  int log_level = MOORDYN_NO_OUTPUT;  // log file level
  std::ofstream log;
  // Dynamics: 0 none, 1 initialised, 2 Init_NoIC waiting for Load/Deserialize (a step or getter
  // then starts from the catenary shapes).
  int stage = 0;
  std::vector<double> x0, xd0;  // Init_NoIC's kinematics
  std::vector<double> work;     // Step's end positions
  // The output file beside the deck.
  std::string out_path;
  std::FILE* out = nullptr;
  // MoorDyn's line files <deck folder>/<deck name>_Line<id>.out of the lines whose LineOutputs ask
  // for positions (p), velocities (v) or segment tensions (t).
  struct LineFile {
    int line = 0;
    std::string letters;  // of "pvt", in that order (MoorDyn's)
    std::FILE* file = nullptr;
  };
  std::vector<LineFile> line_files;
  std::vector<double> row;
  std::vector<char> line;  // a row's text
  double dt_out = 0.0, next_out = 0.0;

  ~moorsim_moordyn_system() {
    if (out != nullptr) std::fclose(out);
    for (const auto& l : line_files)
      std::fclose(l.file);
    moorsim_system_destroy(ms);
  }
};

namespace {

using System = moorsim_moordyn_system;

thread_local std::string t_message;

// Records a failure: the message for moorsim_moordyn_last_error, the terminal and the log file.
int failure(System* s, int code, std::string_view function, std::string_view what) {
  try {
    t_message.assign(function);
    t_message += ": ";
    t_message += what;
    if (s != nullptr) {
      if (s->verbosity <= MOORDYN_ERR_LEVEL) std::fprintf(stderr, "ERR %s\n", t_message.c_str());
      if (s->log.is_open() && s->log_level <= MOORDYN_ERR_LEVEL)
        s->log << "ERR " << t_message << '\n' << std::flush;
    }
  } catch (...) {
    // Out of memory for the message: the code still says what happened.
  }
  return code;
}

int success() {
  t_message.clear();
  return MOORDYN_SUCCESS;
}

// moorsim's status as MoorDyn's code, with moorsim's message.
int from_moorsim(System* s, int status, std::string_view function) {
  if (status == MOORSIM_OK) return success();
  int code = MOORDYN_UNHANDLED_ERROR;
  switch (status) {
    case MOORSIM_ERROR_INPUT:
      code = MOORDYN_INVALID_VALUE;
      break;
    case MOORSIM_ERROR_SOLVER:
      code = MOORDYN_NAN_ERROR;
      break;
    case MOORSIM_ERROR_NULL:
    case MOORSIM_ERROR_INDEX:
      code = MOORDYN_INVALID_VALUE;
      break;
    case MOORSIM_ERROR_INTERNAL:
      code = MOORDYN_MEM_ERROR;
      break;
    default:
      break;
  }
  return failure(s, code, function, moorsim_last_error());
}

int null_argument(System* s, std::string_view function, std::string_view name) {
  return failure(s, MOORDYN_INVALID_VALUE, function,
                 std::string("argument '") + std::string(name) + "' is NULL");
}

// moorsim's waves are the deck's sea state, computed at the nodes inside the force evaluation: no
// caller gives them.
constexpr std::string_view kExternalWaves =
    "external wave kinematics: moorsim computes the deck's sea state (its WAVES settings) at the "
    "nodes inside its force evaluation and takes no node velocities and accelerations from the "
    "caller; loads computed by another code can be given per node with "
    "moorsim_dynamics_set_node_loads on moorsim_moordyn_handle(system)";

int not_available(System* s, std::string_view function, std::string_view feature) {
  return failure(s, MOORDYN_NON_IMPLEMENTED, function,
                 std::string("not available in moorsim: ") + std::string(feature));
}

int set_rigid(System* s, const double* x, const double* xd, double dt, std::string_view function);

// moorsim_dynamics_init at t = 0 with the coupled objects at x moving at xd, with MoorDyn's
// coupling step for the initial condition: dtM (dtIC when dtM is automatic).
int start(System* s, const double* x, const double* xd, std::string_view function) {
  double dtm = 0.0;
  moorsim_dynamics_get_option(s->ms, "dtM", &dtm);
  if (!(dtm > 0.0)) moorsim_dynamics_get_option(s->ms, "dtIC", &dtm);
  if (const int code = set_rigid(s, x, xd, 0.0, function); code != MOORDYN_SUCCESS) return code;
  const bool coupled = !s->coupled.empty();
  const int status = moorsim_dynamics_init(s->ms, 0.0, dtm, coupled ? x + s->point_dofs : nullptr,
                                           coupled ? xd + s->point_dofs : nullptr);
  if (status != MOORSIM_OK) return from_moorsim(s, status, function);
  s->stage = 1;
  return MOORDYN_SUCCESS;
}

// The Init_NoIC case: the state starts from the catenary shapes when first needed.
int ensure_dynamics(System* s, std::string_view function) {
  if (s->stage == 1) return MOORDYN_SUCCESS;
  if (s->stage == 0) {
    return failure(s, MOORDYN_INVALID_VALUE, function,
                   "the system is not initialised (call MoorDyn_Init first)");
  }
  const int status = moorsim_dynamics_set_option(s->ms, "TmaxIC", 0.0);
  if (status != MOORSIM_OK) return from_moorsim(s, status, function);
  return start(s, s->x0.data(), s->xd0.data(), function);
}

// A VTK snapshot by `write` (a moorsim call) at the handle's time: MOORDYN_INVALID_OUTPUT_FILE when
// the file cannot be written.
template <class Write>
int save_vtk(System* s, const char* filename, std::string_view function, Write write) {
  if (const int code = ensure_dynamics(s, function); code != MOORDYN_SUCCESS) return code;
  const int status = write();
  if (status == MOORSIM_ERROR_INPUT) {
    return failure(s, MOORDYN_INVALID_OUTPUT_FILE, function,
                   std::string("cannot write '") + filename + "': " + moorsim_last_error());
  }
  return from_moorsim(s, status, function);
}

// ---- Output file
// ----------------------------------------------------------------------------------

// Appends the shortest text that reads back as v.
void put_number(std::vector<char>& line, double v) {
  std::array<char, 32> buffer{};
  const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  line.insert(line.end(), buffer.data(), r.ptr);
}

// A VTK XML PolyData file (.vtp, ASCII, the layout of moorsim's own snapshots) of one point or
// one body, which moorsim's line writer (moorsim_dynamics_save_vtk) does not draw: `points` (m,
// world frame) as one vertex (one point) or as the 2-point lines from the first to each other (a
// body's axes), each point with its vector of `vectors` (point data `vector_name`) and, for lines,
// the cell data "axis" (0 x, 1 y, 2 z) and the object's deck identifier "line_id" as the line
// snapshots have it. False when the file cannot be written.
bool write_object_vtp(const char* path, const std::vector<std::array<double, 3>>& points,
                      std::string_view vector_name,
                      const std::vector<std::array<double, 3>>& vectors, int id) {
  const bool vertex = points.size() == 1;
  const std::size_t cells = vertex ? 1 : points.size() - 1;
  std::vector<char> b;
  const auto text = [&b](std::string_view t) { b.insert(b.end(), t.begin(), t.end()); };
  const auto row = [&](const std::array<double, 3>& v) {
    text("          ");
    for (std::size_t k = 0; k < 3; ++k) {
      if (k > 0) text(" ");
      put_number(b, v[k]);
    }
    text("\n");
  };
  const auto integers = [&](std::string_view head, std::size_t n, auto value) {
    text(head);
    text("         ");
    for (std::size_t i = 0; i < n; ++i) {
      text(" ");
      put_number(b, value(i));
    }
    text("\n        </DataArray>\n");
  };
  text(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n    <Piece NumberOfPoints=\"");
  put_number(b, static_cast<double>(points.size()));
  text(vertex ? "\" NumberOfVerts=\"1\" NumberOfLines=\"0\""
              : "\" NumberOfVerts=\"0\" NumberOfLines=\"");
  if (!vertex) {
    put_number(b, static_cast<double>(cells));
    text("\"");
  }
  text(" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <PointData Vectors=\"");
  text(vector_name);
  text("\">\n        <DataArray type=\"Float64\" Name=\"");
  text(vector_name);
  text("\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& v : vectors)
    row(v);
  text("        </DataArray>\n      </PointData>\n      <CellData Scalars=\"line_id\">\n");
  integers("        <DataArray type=\"Int32\" Name=\"line_id\" format=\"ascii\">\n", cells,
           [id](std::size_t) { return static_cast<double>(id); });
  if (!vertex) {
    integers("        <DataArray type=\"Int32\" Name=\"axis\" format=\"ascii\">\n", cells,
             [](std::size_t i) { return static_cast<double>(i); });
  }
  text(
      "      </CellData>\n      <Points>\n"
      "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& p : points)
    row(p);
  text("        </DataArray>\n      </Points>\n");
  text(vertex ? "      <Verts>\n" : "      <Lines>\n");
  integers("        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n",
           vertex ? 1 : 2 * cells,
           [](std::size_t i) { return i % 2 == 0 ? 0.0 : static_cast<double>((i + 1) / 2); });
  integers("        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n", cells,
           [vertex](std::size_t i) { return vertex ? 1.0 : 2.0 * static_cast<double>(i + 1); });
  text(vertex ? "      </Verts>\n" : "      </Lines>\n");
  text("    </Piece>\n  </PolyData>\n</VTKFile>\n");
  std::FILE* f = std::fopen(path, "w");
  if (f == nullptr) return false;
  const bool written = std::fwrite(b.data(), 1, b.size(), f) == b.size();
  return std::fclose(f) == 0 && written;
}

// write_object_vtp with MoorDyn's codes.
int write_object_vtk(System* s, const char* filename, std::string_view function,
                     const std::vector<std::array<double, 3>>& points, std::string_view name,
                     const std::vector<std::array<double, 3>>& vectors, int id) {
  bool written = false;
  try {
    written = write_object_vtp(filename, points, name, vectors, id);
  } catch (...) {
    return failure(s, MOORDYN_MEM_ERROR, function, "out of memory");
  }
  if (!written) {
    return failure(s, MOORDYN_INVALID_OUTPUT_FILE, function,
                   std::string("cannot write '") + filename + "'");
  }
  return success();
}

// Opens the line files the deck asks for, with MoorDyn's channel names (Node<i>px ... for p and
// v, nodes 0 to N; Seg<i>Te for t, segments 1 to N) and units, tab-separated as the main file.
int open_line_files(System* s, std::string_view function) {
  for (const auto& l : s->line_files)
    std::fclose(l.file);
  s->line_files.clear();
  const std::filesystem::path main(s->out_path);
  for (std::size_t l = 0; l < s->lines.size(); ++l) {
    const int line = static_cast<int>(l);
    std::array<char, 64> flags{};
    int id = 0, segments = 0;
    if (moorsim_system_line_node_outputs(s->ms, line, flags.data(), flags.size()) != MOORSIM_OK)
      continue;  // more letters than MoorDyn has
    moorsim_system_line_id(s->ms, line, &id);
    moorsim_system_line_segment_count(s->ms, line, &segments);
    const std::string_view given(flags.data());
    std::string letters;
    for (const char c : {'p', 'v', 't'}) {
      if (given.find(c) != std::string_view::npos) letters += c;
    }
    if (letters.empty()) continue;
    std::string names = "Time", units = "(s)";
    for (const char c : letters) {
      if (c == 't') {
        for (int i = 1; i <= segments; ++i) {
          names += "\tSeg" + std::to_string(i) + "Te";
          units += "\t(N)";
        }
        continue;
      }
      for (int i = 0; i <= segments; ++i) {
        for (const char axis : {'x', 'y', 'z'}) {
          ((names += "\tNode" + std::to_string(i)) += c) += axis;
          units += c == 'p' ? "\t(m)" : "\t(m/s)";
        }
      }
    }
    const std::filesystem::path path =
        main.parent_path() / (main.stem().string() + "_Line" + std::to_string(id) + ".out");
    std::FILE* file = std::fopen(path.string().c_str(), "w");
    if (file == nullptr) {
      return failure(s, MOORDYN_INVALID_OUTPUT_FILE, function,
                     "cannot write the line file '" + path.string() + "'");
    }
    std::fprintf(file, "%s\n%s\n", names.c_str(), units.c_str());
    s->line_files.push_back({line, letters, file});
  }
  return MOORDYN_SUCCESS;
}

// A row of each line file at time t (with the main file's rows).
void write_line_rows(System* s, double t) {
  for (const auto& f : s->line_files) {
    s->line.clear();
    put_number(s->line, t);
    int segments = 0;
    moorsim_system_line_segment_count(s->ms, f.line, &segments);
    for (const char c : f.letters) {
      for (int i = 0; i <= (c == 't' ? segments - 1 : segments); ++i) {
        std::array<double, 3> v{};
        const int n = c == 't' ? 1 : 3;
        if (c == 't') {
          moorsim_dynamics_segment_tension(s->ms, f.line, i, v.data());
        } else {
          (c == 'p' ? moorsim_dynamics_node_position : moorsim_dynamics_node_velocity)(
              s->ms, f.line, i, v.data());
        }
        for (int k = 0; k < n; ++k) {
          s->line.push_back('\t');
          put_number(s->line, v[static_cast<std::size_t>(k)]);
        }
      }
    }
    s->line.push_back('\n');
    std::fwrite(s->line.data(), 1, s->line.size(), f.file);
    std::fflush(f.file);
  }
}

// Opens the output file and writes its two header lines (names, units), tab-separated.
int open_output(System* s, std::string_view function) {
  if (s->out != nullptr) std::fclose(s->out);
  s->out = std::fopen(s->out_path.c_str(), "w");
  if (s->out == nullptr) {
    return failure(s, MOORDYN_INVALID_OUTPUT_FILE, function,
                   "cannot write the output file '" + s->out_path + "'");
  }
  int count = 0;
  moorsim_channel_count(s->ms, &count);
  std::string names = "Time", units = "(s)";
  std::array<char, 256> buffer{};
  for (int c = 0; c < count; ++c) {
    if (moorsim_channel_name(s->ms, c, buffer.data(), buffer.size()) == MOORSIM_OK)
      (names += '\t') += buffer.data();
    if (moorsim_channel_unit(s->ms, c, buffer.data(), buffer.size()) == MOORSIM_OK)
      (units += '\t') += buffer.data();
  }
  std::fprintf(s->out, "%s\n%s\n", names.c_str(), units.c_str());
  s->row.assign(static_cast<std::size_t>(count), 0.0);
  moorsim_dynamics_get_option(s->ms, "dtOut", &s->dt_out);
  return open_line_files(s, function);
}

// Writes the row at the handle's time t when it is due (every step for dtOut 0).
void write_row(System* s, double t, bool force) {
  if (s->out == nullptr) return;
  // A rounding below a millionth of the interval still counts as on time.
  if (!force && s->dt_out > 0.0 && t < s->next_out - 1e-6 * s->dt_out) return;
  // The row in one buffer (its storage kept), written and flushed at once.
  s->line.clear();
  put_number(s->line, t);
  for (std::size_t c = 0; c < s->row.size(); ++c) {
    moorsim_channel_value(s->ms, static_cast<int>(c), &s->row[c]);
    s->line.push_back('\t');
    put_number(s->line, s->row[c]);
  }
  s->line.push_back('\n');
  std::fwrite(s->line.data(), 1, s->line.size(), s->out);
  std::fflush(s->out);
  write_line_rows(s, t);
  if (s->dt_out > 0.0) s->next_out = t + s->dt_out;
}

// ---- Coupled degrees of freedom
// -------------------------------------------------------------------

// The coupled objects in MoorDyn's order: bodies, rods, points (see the top of this file).
// The order of moorsim's coupled objects (moorsim_system_coupled_body) too.
void make_layout(System& s) {
  s.layout.clear();
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    int kind = 0;
    moorsim_system_body_kind(s.ms, static_cast<int>(b), &kind);
    if (kind == MOORSIM_BODY_COUPLED || kind == MOORSIM_BODY_PINNED)
      s.layout.push_back({'b', static_cast<int>(b), kind == MOORSIM_BODY_COUPLED ? 6 : 3});
  }
  for (std::size_t r = 0; r < s.rods.size(); ++r) {
    int kind = 0;
    moorsim_system_rod_kind(s.ms, static_cast<int>(r), &kind);
    if (kind == MOORSIM_ROD_COUPLED || kind == MOORSIM_ROD_COUPLED_PINNED)
      s.layout.push_back({'r', static_cast<int>(r), kind == MOORSIM_ROD_COUPLED ? 6 : 3});
  }
  s.rigid = s.layout.size();
  s.rigid_loads.assign(6 * s.rigid, 0.0);
  s.point_dofs = 0;
  for (const auto& c : s.layout)
    s.point_dofs += static_cast<std::size_t>(c.dofs);
  for (const int point : s.coupled)
    s.layout.push_back({'p', point, 3});
  s.dofs = s.point_dofs + 3 * s.coupled.size();
}

// MoorDyn's rotation of angles a, b, c (rad): R = Rx(a) Ry(b) Rz(c), row by row (the inverse of
// xyz_angles).
void xyz_rotation(const double* angles, double* r) {
  const double ca = std::cos(angles[0]), sa = std::sin(angles[0]);
  const double cb = std::cos(angles[1]), sb = std::sin(angles[1]);
  const double cc = std::cos(angles[2]), sc = std::sin(angles[2]);
  r[0] = cb * cc;
  r[1] = -cb * sc;
  r[2] = sb;
  r[3] = ca * sc + sa * sb * cc;
  r[4] = ca * cc - sa * sb * sc;
  r[5] = -sa * cb;
  r[6] = sa * sc - ca * sb * cc;
  r[7] = sa * cc + ca * sb * sc;
  r[8] = ca * cb;
}

// The coupled bodies' and rods' motion at dt after the time of x and xd, as MoorDyn extrapolates
// it (x + xd dt, the angles too), for moorsim: their position, rotation (6 DOFs; a pinned object's
// rotation is its own), velocity and angular velocity.
int set_rigid(System* s, const double* x, const double* xd, double dt, std::string_view function) {
  std::size_t at = 0;
  for (std::size_t k = 0; k < s->rigid; ++k) {
    const auto& c = s->layout[k];
    std::array<double, 3> position{}, velocity{}, angles{}, omega{};
    std::array<double, 9> rotation{};
    for (std::size_t i = 0; i < 3; ++i) {
      position[i] = x[at + i] + xd[at + i] * dt;
      velocity[i] = xd[at + i];
    }
    const bool turns = c.dofs == 6;
    if (turns) {
      for (std::size_t i = 0; i < 3; ++i) {
        angles[i] = x[at + 3 + i] + xd[at + 3 + i] * dt;
        omega[i] = xd[at + 3 + i];
      }
      xyz_rotation(angles.data(), rotation.data());
    }
    const int status = moorsim_dynamics_set_body_motion(
        s->ms, static_cast<int>(k), position.data(), turns ? rotation.data() : nullptr,
        velocity.data(), turns ? omega.data() : nullptr, nullptr);
    if (status != MOORSIM_OK) return from_moorsim(s, status, function);
    at += static_cast<std::size_t>(c.dofs);
  }
  return MOORDYN_SUCCESS;
}

// The forces on the coupled objects at the handle's time into f (optional): a body's or rod's load
// (6, or the force alone for a pinned one), then the points'.
int coupled_forces(System* s, double* f, std::string_view function) {
  if (s->dofs == 0 || f == nullptr) return success();
  if (s->rigid > 0) {
    const int status = moorsim_dynamics_body_loads(s->ms, s->rigid_loads.data());
    if (status != MOORSIM_OK) return from_moorsim(s, status, function);
    std::size_t at = 0;
    for (std::size_t k = 0; k < s->rigid; ++k) {
      const auto dofs = static_cast<std::size_t>(s->layout[k].dofs);
      std::copy_n(s->rigid_loads.data() + 6 * k, dofs, f + at);
      at += dofs;
    }
  }
  if (s->coupled.empty()) return success();
  return from_moorsim(s, moorsim_dynamics_coupled_forces(s->ms, f + s->point_dofs), function);
}

int init(System* s, const double* x, const double* xd, bool ic, std::string_view function) {
  const std::size_t n = s->dofs;
  if (n > 0 && x == nullptr) return null_argument(s, function, "x");
  if (n > 0 && xd == nullptr) return null_argument(s, function, "xd");
  s->x0.assign(x, x + (n > 0 ? n : 0));
  s->xd0.assign(xd, xd + (n > 0 ? n : 0));
  if (!ic) {
    s->stage = 2;  // Load or Deserialize sets the state, or the first step starts it
  } else if (const int code = start(s, x, xd, function); code != MOORDYN_SUCCESS) {
    return code;
  }
  if (const int code = open_output(s, function); code != MOORDYN_SUCCESS) return code;
  if (ic) write_row(s, 0.0, true);
  return success();
}

// ---- Handle checks
// --------------------------------------------------------------------------------

template <class Object>
bool valid(const Object* o) {
  return o != nullptr && o->system != nullptr;
}

int bad_object(std::string_view function, std::string_view kind) {
  return failure(nullptr, MOORDYN_INVALID_VALUE, function,
                 std::string("the ") + std::string(kind) + " handle is NULL");
}

#define MD_CHECK_SYSTEM(s)                                                        \
  do {                                                                            \
    if ((s) == nullptr)                                                           \
      return failure(nullptr, MOORDYN_INVALID_VALUE, __func__, "system is NULL"); \
  } while (false)

#define MD_CHECK_ARG(s, p)                                       \
  do {                                                           \
    if ((p) == nullptr) return null_argument((s), __func__, #p); \
  } while (false)

#define MD_CHECK_OBJECT(o, kind)                      \
  do {                                                \
    if (!valid(o)) return bad_object(__func__, kind); \
  } while (false)

// A vector of node i of line or rod `index` (the getter says which).
int node_vector(System* s, int index, unsigned int i, double* out, std::string_view function,
                int (*get)(const moorsim_system*, int, int, double*)) {
  if (out == nullptr) return null_argument(s, function, "output");
  if (const int code = ensure_dynamics(s, function); code != MOORDYN_SUCCESS) return code;
  if (i > static_cast<unsigned int>(std::numeric_limits<int>::max())) {
    return failure(s, MOORDYN_INVALID_VALUE, function,
                   "node " + std::to_string(i) + " does not exist");
  }
  return from_moorsim(s, get(s->ms, index, static_cast<int>(i), out), function);
}

int line_node(MoorDynLine l, unsigned int i, double* out, std::string_view function,
              int (*get)(const moorsim_system*, int, int, double*)) {
  return node_vector(l->system, l->index, i, out, function, get);
}

// MoorDyn's angles of a rotation R (row by row): R = Rx(a) Ry(b) Rz(c), a, b, c in rad.
void xyz_angles(const double* r, double* out) {
  const double a = std::atan2(-r[5], r[8]);
  const double ca = std::cos(a), sa = std::sin(a);
  out[0] = a;
  out[1] = std::atan2(r[2], std::hypot(r[0], r[1]));
  out[2] = std::atan2(ca * r[3] + sa * r[6], ca * r[4] + sa * r[7]);
}

// A body's pose (reference point, rotation row by row) and velocities. Before MoorDyn_Init, as in
// MoorDyn, its deck pose at rest.
struct BodyNow {
  std::array<double, 3> position{}, velocity{}, angular_velocity{};
  std::array<double, 9> rotation{};
};

int body_now(MoorDynBody b, BodyNow& now, std::string_view function) {
  System* s = b->system;
  if (s->stage == 0) {
    return from_moorsim(
        s, moorsim_system_body_pose(s->ms, b->index, now.position.data(), now.rotation.data()),
        function);
  }
  if (const int code = ensure_dynamics(s, function); code != MOORDYN_SUCCESS) return code;
  const int status =
      moorsim_dynamics_body_pose(s->ms, b->index, now.position.data(), now.rotation.data());
  if (status != MOORSIM_OK) return from_moorsim(s, status, function);
  return from_moorsim(s,
                      moorsim_dynamics_body_velocity(s->ms, b->index, now.velocity.data(),
                                                     now.angular_velocity.data()),
                      function);
}

// One of a body's vectors: 'p' its position, 'a' its angles, 'v' its velocity, 'w' its angular
// velocity.
int body_vector(MoorDynBody b, double* out, std::string_view function, char which) {
  if (out == nullptr) return null_argument(b->system, function, "output");
  BodyNow now;
  if (const int code = body_now(b, now, function); code != MOORDYN_SUCCESS) return code;
  if (which == 'a') {
    xyz_angles(now.rotation.data(), out);
  } else {
    const auto& v = which == 'p'   ? now.position
                    : which == 'v' ? now.velocity
                                   : now.angular_velocity;
    std::copy_n(v.data(), 3, out);
  }
  return success();
}

// A body's pose as MoorDyn gives it: x, y, z, then its angles (xyz_angles).
void body_pose6(const BodyNow& now, double* out) {
  std::copy_n(now.position.data(), 3, out);
  xyz_angles(now.rotation.data(), out + 3);
}

// Before MoorDyn_Init, as in MoorDyn, a point is at its deck position (a coupled point: the vessel
// at rest at the zero pose) at rest with no force.
int point_vector(MoorDynPoint p, double* out, std::string_view function,
                 int (*get)(const moorsim_system*, int, double*)) {
  System* s = p->system;
  if (out == nullptr) return null_argument(s, function, "output");
  if (s->stage == 0) {
    if (get == moorsim_dynamics_point_position)
      return from_moorsim(s, moorsim_system_point_position(s->ms, p->index, out), function);
    out[0] = out[1] = out[2] = 0.0;
    return success();
  }
  if (const int code = ensure_dynamics(s, function); code != MOORDYN_SUCCESS) return code;
  return from_moorsim(s, get(s->ms, p->index, out), function);
}

// The lines attached to a point in deck order of the lines (end A before end B of one line).
std::vector<std::pair<int, int>> attachments(const MoorDynPoint point) {
  std::vector<std::pair<int, int>> found;
  for (std::size_t l = 0; l < point->system->lines.size(); ++l) {
    int a = -1, b = -1;
    moorsim_system_line_points(point->system->ms, static_cast<int>(l), &a, &b);
    if (a == point->index) found.emplace_back(static_cast<int>(l), MOORDYN_ENDPOINT_A);
    if (b == point->index) found.emplace_back(static_cast<int>(l), MOORDYN_ENDPOINT_B);
  }
  return found;
}

System* g_legacy = nullptr;  // MoorDyn.h's one system per process

}  // namespace

extern "C" {

const char* moorsim_moordyn_last_error(void) {
  return t_message.c_str();
}

moorsim_system* moorsim_moordyn_handle(MoorDyn system) {
  return system == nullptr ? nullptr : system->ms;
}

// ---- The system
// -----------------------------------------------------------------------------------

MoorDyn MoorDyn_Create(const char* infilename) {
  try {
    const std::string path =
        infilename == nullptr || *infilename == '\0' ? "Mooring/lines.txt" : infilename;
    auto s = std::make_unique<System>();
    const int status = moorsim_system_create_from_file(path.c_str(), std::nan(""), &s->ms);
    if (status != MOORSIM_OK) {
      from_moorsim(nullptr, status, __func__);
      return nullptr;
    }
    int lines = 0, points = 0, coupled = 0;
    moorsim_system_line_count(s->ms, &lines);
    moorsim_system_point_count(s->ms, &points);
    moorsim_system_coupled_point_count(s->ms, &coupled);
    for (int i = 0; i < lines; ++i)
      s->lines.push_back({s.get(), i});
    for (int i = 0; i < points; ++i)
      s->points.push_back({s.get(), i});
    for (int k = 0; k < coupled; ++k) {
      int point = 0;
      moorsim_system_coupled_point(s->ms, k, &point);
      s->coupled.push_back(point);
    }
    int bodies = 0, rods = 0;
    moorsim_system_body_count(s->ms, &bodies);
    moorsim_system_rod_count(s->ms, &rods);
    for (int i = 0; i < bodies; ++i)
      s->bodies.push_back({s.get(), i});
    for (int i = 0; i < rods; ++i)
      s->rods.push_back({s.get(), i});
    make_layout(*s);
    // MoorDyn's main output file: the deck's name with its extension replaced by .out.
    std::filesystem::path out(path);
    out.replace_extension(".out");
    s->out_path = out.string();
    success();
    return s.release();
  } catch (const std::exception& e) {
    failure(nullptr, MOORDYN_MEM_ERROR, __func__, e.what());
  } catch (...) {
    failure(nullptr, MOORDYN_UNHANDLED_ERROR, __func__, "unknown error");
  }
  return nullptr;
}

int MoorDyn_NCoupledDOF(MoorDyn system, unsigned int* n) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, n);
  *n = static_cast<unsigned int>(system->dofs);
  return success();
}

int MoorDyn_SetVerbosity(MoorDyn system, int verbosity) {
  MD_CHECK_SYSTEM(system);
  system->verbosity = verbosity;
  return success();
}

int MoorDyn_SetLogFile(MoorDyn system, const char* log_path) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, log_path);
  if (system->log.is_open()) system->log.close();
  system->log.clear();
  system->log.open(log_path, std::ios::trunc);
  if (!system->log.is_open()) {
    return failure(system, MOORDYN_INVALID_OUTPUT_FILE, __func__,
                   std::string("cannot write the log file '") + log_path + "'");
  }
  if (system->log_level == MOORDYN_NO_OUTPUT) system->log_level = MOORDYN_MSG_LEVEL;
  return success();
}

int MoorDyn_SetLogLevel(MoorDyn system, int verbosity) {
  MD_CHECK_SYSTEM(system);
  system->log_level = verbosity;
  return success();
}

int MoorDyn_Log(MoorDyn system, int level, const char* msg) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, msg);
  if (level >= system->verbosity) std::fprintf(stderr, "%s\n", msg);
  if (system->log.is_open() && level >= system->log_level) system->log << msg << '\n' << std::flush;
  return success();
}

int MoorDyn_Init(MoorDyn system, const double* x, const double* xd) {
  MD_CHECK_SYSTEM(system);
  return init(system, x, xd, true, __func__);
}

int MoorDyn_Init_NoIC(MoorDyn system, const double* x, const double* xd) {
  MD_CHECK_SYSTEM(system);
  return init(system, x, xd, false, __func__);
}

int MoorDyn_Step(MoorDyn system, const double* x, const double* xd, double* f, double* t,
                 double* dt) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, t);
  MD_CHECK_ARG(system, dt);
  const std::size_t n = system->dofs;
  if (n > 0 && x == nullptr) return null_argument(system, __func__, "x");
  if (n > 0 && xd == nullptr) return null_argument(system, __func__, "xd");
  if (const int code = ensure_dynamics(system, __func__); code != MOORDYN_SUCCESS) return code;
  if (*dt == 0.0) return coupled_forces(system, f, __func__);
  // The coupled objects move from x at *t with the velocities xd: at *t + *dt they are at
  // x + xd *dt.
  const std::size_t p = system->point_dofs, np = n - p;
  if (system->rigid > 0) {
    // A step refused for its time leaves the bodies' motion as it was: the time checked first, as
    // moorsim_dynamics_step checks it.
    double now = 0.0;
    moorsim_dynamics_time(system->ms, &now);
    if (!(std::abs(*t - now) <= 1e-6 * std::abs(*dt))) {
      std::vector<char> text;
      put_number(text, *t);
      text.insert(text.end(), {' ', 's', ' ', '/', ' '});
      put_number(text, now);
      return failure(system, MOORDYN_INVALID_VALUE, __func__,
                     "argument 't' is not the system's time (t / the system's time: " +
                         std::string(text.begin(), text.end()) +
                         " s; step from where the last step ended)");
    }
    if (const int code = set_rigid(system, x, xd, *dt, __func__); code != MOORDYN_SUCCESS)
      return code;
  }
  try {
    system->work.resize(np);
  } catch (...) {
    return failure(system, MOORDYN_MEM_ERROR, __func__, "out of memory");
  }
  for (std::size_t k = 0; k < np; ++k)
    system->work[k] = x[p + k] + xd[p + k] * *dt;
  const int status =
      moorsim_dynamics_step(system->ms, *t, *dt, np > 0 ? system->work.data() : nullptr,
                            np > 0 ? xd + p : nullptr, f == nullptr ? nullptr : f + p);
  if (status != MOORSIM_OK) return from_moorsim(system, status, __func__);
  *t += *dt;  // the handle's time now: moorsim_dynamics_step ends at t + dt as given
  write_row(system, *t, false);
  if (p > 0) return coupled_forces(system, f, __func__);
  return success();
}

int MoorDyn_Close(MoorDyn system) {
  delete system;  // NULL is accepted
  return success();
}

// ---- Waves and seafloor
// ---------------------------------------------------------------------------

MoorDynWaves MoorDyn_GetWaves(MoorDyn system) {
  not_available(system, __func__,
                "a waves handle (moorsim's sea state is the deck's WAVES row, computed inside)");
  return nullptr;
}

MoorDynSeafloor MoorDyn_GetSeafloor(MoorDyn system) {
  not_available(system, __func__, "a 3D seafloor");
  return nullptr;
}

int MoorDyn_ExternalWaveKinInit(MoorDyn system, unsigned int* n) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, n);
  *n = 0;
  return not_available(system, __func__, kExternalWaves);
}

int MoorDyn_ExternalWaveKinGetN(MoorDyn system, unsigned int* n) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, n);
  *n = 0;
  return not_available(system, __func__, kExternalWaves);
}

int MoorDyn_ExternalWaveKinGetCoordinates(MoorDyn system, double* r) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, r);
  return not_available(system, __func__, kExternalWaves);
}

int MoorDyn_ExternalWaveKinSet(MoorDyn system, const double* U, const double* Ud, double) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, U);
  MD_CHECK_ARG(system, Ud);
  return not_available(system, __func__, kExternalWaves);
}

int MoorDyn_GetWaveKinCoordinates(MoorDyn system, double* r) {
  return MoorDyn_ExternalWaveKinGetCoordinates(system, r);
}

int MoorDyn_SetWaveKin(MoorDyn system, const double* U, const double* Ud, double t) {
  return MoorDyn_ExternalWaveKinSet(system, U, Ud, t);
}

// ---- Objects
// --------------------------------------------------------------------------------------

int MoorDyn_GetNumberBodies(MoorDyn system, unsigned int* n) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, n);
  *n = static_cast<unsigned int>(system->bodies.size());
  return success();
}

MoorDynBody MoorDyn_GetBody(MoorDyn system, unsigned int b) {
  if (system == nullptr || b < 1 || b > system->bodies.size()) {
    failure(system, MOORDYN_INVALID_VALUE, __func__,
            "body " + std::to_string(b) + " does not exist (bodies are numbered from 1)");
    return nullptr;
  }
  success();
  return &system->bodies[b - 1];
}

int MoorDyn_GetNumberRods(MoorDyn system, unsigned int* n) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, n);
  *n = static_cast<unsigned int>(system->rods.size());
  return success();
}

MoorDynRod MoorDyn_GetRod(MoorDyn system, unsigned int r) {
  if (system == nullptr || r < 1 || r > system->rods.size()) {
    failure(system, MOORDYN_INVALID_VALUE, __func__,
            "rod " + std::to_string(r) + " does not exist (rods are numbered from 1)");
    return nullptr;
  }
  success();
  return &system->rods[r - 1];
}

int MoorDyn_GetNumberPoints(MoorDyn system, unsigned int* n) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, n);
  *n = static_cast<unsigned int>(system->points.size());
  return success();
}

MoorDynPoint MoorDyn_GetPoint(MoorDyn system, unsigned int c) {
  if (system == nullptr || c < 1 || c > system->points.size()) {
    failure(system, MOORDYN_INVALID_VALUE, __func__,
            "point " + std::to_string(c) + " does not exist (points are numbered from 1)");
    return nullptr;
  }
  success();
  return &system->points[c - 1];
}

int MoorDyn_GetNumberLines(MoorDyn system, unsigned int* n) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, n);
  *n = static_cast<unsigned int>(system->lines.size());
  return success();
}

MoorDynLine MoorDyn_GetLine(MoorDyn system, unsigned int l) {
  if (system == nullptr || l < 1 || l > system->lines.size()) {
    failure(system, MOORDYN_INVALID_VALUE, __func__,
            "line " + std::to_string(l) + " does not exist (lines are numbered from 1)");
    return nullptr;
  }
  success();
  return &system->lines[l - 1];
}

int MoorDyn_GetFASTtens(MoorDyn system, const int* numLines, float FairHTen[], float FairVTen[],
                        float AnchHTen[], float AnchVTen[]) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, numLines);
  MD_CHECK_ARG(system, FairHTen);
  MD_CHECK_ARG(system, FairVTen);
  MD_CHECK_ARG(system, AnchHTen);
  MD_CHECK_ARG(system, AnchVTen);
  if (*numLines < 0 || static_cast<std::size_t>(*numLines) > system->lines.size()) {
    return failure(system, MOORDYN_INVALID_VALUE, __func__,
                   "numLines = " + std::to_string(*numLines) + " but the system has " +
                       std::to_string(system->lines.size()) + " lines");
  }
  if (const int code = ensure_dynamics(system, __func__); code != MOORDYN_SUCCESS) return code;
  for (int l = 0; l < *numLines; ++l) {
    int segments = 0;
    moorsim_system_line_segment_count(system->ms, l, &segments);
    double fair[3], anch[3];
    const int a = moorsim_dynamics_node_force(system->ms, l, segments, fair);
    const int b = moorsim_dynamics_node_force(system->ms, l, 0, anch);
    if (a != MOORSIM_OK) return from_moorsim(system, a, __func__);
    if (b != MOORSIM_OK) return from_moorsim(system, b, __func__);
    FairHTen[l] = static_cast<float>(std::hypot(fair[0], fair[1]));
    FairVTen[l] = static_cast<float>(std::abs(fair[2]));
    AnchHTen[l] = static_cast<float>(std::hypot(anch[0], anch[1]));
    AnchVTen[l] = static_cast<float>(std::abs(anch[2]));
  }
  return success();
}

int MoorDyn_GetDt(MoorDyn system, double* dt) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, dt);
  return from_moorsim(system, moorsim_dynamics_get_option(system->ms, "dtM", dt), __func__);
}

int MoorDyn_SetDt(MoorDyn system, double dt) {
  MD_CHECK_SYSTEM(system);
  const int status = moorsim_dynamics_set_option(system->ms, "dtM", dt);
  if (status == MOORSIM_OK) system->stage = 0;  // moorsim discards the dynamic state
  return from_moorsim(system, status, __func__);
}

int MoorDyn_GetCFL(MoorDyn system, double* cfl) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, cfl);
  return not_available(system, __func__, "a CFL-based mooring step (set dtM)");
}

int MoorDyn_SetCFL(MoorDyn system, double) {
  MD_CHECK_SYSTEM(system);
  return not_available(system, __func__, "a CFL-based mooring step (set dtM)");
}

int MoorDyn_GetTimeScheme(MoorDyn system, char* name, size_t* name_len) {
  MD_CHECK_SYSTEM(system);
  return not_available(system, __func__,
                       name == nullptr && name_len == nullptr
                           ? "the time scheme's name"
                           : "the time scheme's name (the deck's tScheme applies)");
}

int MoorDyn_SetTimeScheme(MoorDyn system, const char* name) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, name);
  return not_available(system, __func__, "changing the time scheme (set tScheme in the deck)");
}

// The serialized state: one word with the checkpoint's byte count, then its bytes in whole words.
int MoorDyn_Serialize(MoorDyn system, size_t* size, uint64_t* data) {
  MD_CHECK_SYSTEM(system);
  if (const int code = ensure_dynamics(system, __func__); code != MOORDYN_SUCCESS) return code;
  size_t bytes = 0;
  int status = moorsim_checkpoint_save(system->ms, nullptr, 0, &bytes);
  if (status != MOORSIM_OK) return from_moorsim(system, status, __func__);
  const size_t words = 1 + (bytes + 7) / 8;
  if (size != nullptr) *size = 8 * words;
  if (data == nullptr) return success();
  data[0] = bytes;
  data[words - 1] = 0;  // the padding of the last word
  status = moorsim_checkpoint_save(system->ms, reinterpret_cast<unsigned char*>(data + 1), bytes,
                                   &bytes);
  return from_moorsim(system, status, __func__);
}

int MoorDyn_Deserialize(MoorDyn system, const uint64_t* data) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, data);
  const int status = moorsim_checkpoint_restore(
      system->ms, reinterpret_cast<const unsigned char*>(data + 1), static_cast<size_t>(data[0]));
  if (status == MOORSIM_OK) system->stage = 1;
  return from_moorsim(system, status, __func__);
}

int MoorDyn_Save(MoorDyn system, const char* filepath) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, filepath);
  if (const int code = ensure_dynamics(system, __func__); code != MOORDYN_SUCCESS) return code;
  const int status = moorsim_checkpoint_save_file(system->ms, filepath);
  if (status != MOORSIM_OK) {
    from_moorsim(system, status, __func__);
    return failure(system, MOORDYN_INVALID_OUTPUT_FILE, __func__, moorsim_last_error());
  }
  return success();
}

int MoorDyn_Load(MoorDyn system, const char* filepath) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, filepath);
  const int status = moorsim_checkpoint_restore_file(system->ms, filepath);
  if (status != MOORSIM_OK) {
    return failure(system, MOORDYN_INVALID_INPUT_FILE, __func__, moorsim_last_error());
  }
  system->stage = 1;
  return success();
}

int MoorDyn_SaveVTK(MoorDyn system, const char* filename) {
  MD_CHECK_SYSTEM(system);
  MD_CHECK_ARG(system, filename);
  return save_vtk(system, filename, __func__,
                  [&] { return moorsim_dynamics_save_vtk(system->ms, filename, -1); });
}

int MoorDyn_DrawWithGL(MoorDyn system) {
  MD_CHECK_SYSTEM(system);
  return not_available(system, __func__, "OpenGL drawing");
}

// ---- Lines
// ----------------------------------------------------------------------------------------

int MoorDyn_GetLineID(MoorDynLine l, int* id) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, id);
  return from_moorsim(l->system, moorsim_system_line_id(l->system->ms, l->index, id), __func__);
}

int MoorDyn_GetLineN(MoorDynLine l, unsigned int* n) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, n);
  int segments = 0;
  const int status = moorsim_system_line_segment_count(l->system->ms, l->index, &segments);
  if (status == MOORSIM_OK) *n = static_cast<unsigned int>(segments);
  return from_moorsim(l->system, status, __func__);
}

int MoorDyn_GetLineNumberNodes(MoorDynLine l, unsigned int* n) {
  const int code = MoorDyn_GetLineN(l, n);
  if (code == MOORDYN_SUCCESS) *n += 1;
  return code;
}

int MoorDyn_GetLineUnstretchedLength(MoorDynLine l, double* ul) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, ul);
  return from_moorsim(l->system, moorsim_system_line_length(l->system->ms, l->index, ul), __func__);
}

int MoorDyn_SetLineUnstretchedLength(MoorDynLine l, double) {
  MD_CHECK_OBJECT(l, "line");
  return not_available(l->system, __func__, "changing a line's length during a run");
}

int MoorDyn_SetLineUnstretchedLengthVel(MoorDynLine l, double) {
  MD_CHECK_OBJECT(l, "line");
  return not_available(l->system, __func__, "changing a line's length during a run");
}

int MoorDyn_IsLineConstantEA(MoorDynLine l, int* b) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, b);
  return not_available(l->system, __func__, "line-type queries through this API");
}

int MoorDyn_GetLineConstantEA(MoorDynLine l, double* EA) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, EA);
  return not_available(l->system, __func__, "line-type queries through this API");
}

int MoorDyn_SetLineConstantEA(MoorDynLine l, double) {
  MD_CHECK_OBJECT(l, "line");
  return not_available(l->system, __func__, "changing a line's EA during a run");
}

int MoorDyn_IsLinePressBend(MoorDynLine l, int* b) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, b);
  return not_available(l->system, __func__, "internal-pressure bending");
}

int MoorDyn_SetLinePressBend(MoorDynLine l, int) {
  MD_CHECK_OBJECT(l, "line");
  return not_available(l->system, __func__, "internal-pressure bending");
}

int MoorDyn_SetLinePressInt(MoorDynLine l, const double* p) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, p);
  return not_available(l->system, __func__, "internal-pressure bending");
}

int MoorDyn_GetLineNodePos(MoorDynLine l, unsigned int i, double pos[3]) {
  MD_CHECK_OBJECT(l, "line");
  return line_node(l, i, pos, __func__, moorsim_dynamics_node_position);
}

int MoorDyn_GetLineNodeVel(MoorDynLine l, unsigned int i, double vel[3]) {
  MD_CHECK_OBJECT(l, "line");
  return line_node(l, i, vel, __func__, moorsim_dynamics_node_velocity);
}

int MoorDyn_GetLineNodeForce(MoorDynLine l, unsigned int i, double f[3]) {
  MD_CHECK_OBJECT(l, "line");
  return line_node(l, i, f, __func__, moorsim_dynamics_node_force);
}

// MoorDyn's node tension: the (tension + damping) of a segment along it (from its node toward end
// B), averaged over the two segments at an interior node, the end segment's at an end node.
int MoorDyn_GetLineNodeTen(MoorDynLine l, unsigned int i, double t[3]) {
  MD_CHECK_OBJECT(l, "line");
  System* s = l->system;
  MD_CHECK_ARG(s, t);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  int segments = 0;
  moorsim_system_line_segment_count(s->ms, l->index, &segments);
  const auto n = static_cast<unsigned int>(segments);
  if (i > n) {
    return failure(s, MOORDYN_INVALID_VALUE, __func__,
                   "node " + std::to_string(i) + " does not exist (the line has nodes 0 to " +
                       std::to_string(n) + ")");
  }
  // Segment j's tension vector, added to t with weight w.
  const auto add = [&](unsigned int j, double w) -> int {
    std::array<double, 3> a{}, b{};
    double tension = 0.0;
    const int ms = l->index;
    int status = moorsim_dynamics_node_position(s->ms, ms, static_cast<int>(j), a.data());
    if (status == MOORSIM_OK)
      status = moorsim_dynamics_node_position(s->ms, ms, static_cast<int>(j + 1), b.data());
    if (status == MOORSIM_OK)
      status = moorsim_dynamics_segment_tension(s->ms, ms, static_cast<int>(j), &tension);
    if (status != MOORSIM_OK) return status;
    const double length = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    for (int k = 0; k < 3; ++k)
      t[k] += length > 0.0 ? w * tension * (b[k] - a[k]) / length : 0.0;
    return MOORSIM_OK;
  };
  t[0] = t[1] = t[2] = 0.0;
  int status = MOORSIM_OK;
  if (i == 0) {
    status = add(0, 1.0);
  } else if (i == n) {
    status = add(n - 1, 1.0);
  } else {
    status = add(i - 1, 0.5);
    if (status == MOORSIM_OK) status = add(i, 0.5);
  }
  return from_moorsim(s, status, __func__);
}

int MoorDyn_GetLineNodeBendStiff(MoorDynLine l, unsigned int, double f[3]) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, f);
  return not_available(l->system, __func__, "the force components of a node");
}

int MoorDyn_GetLineNodeWeight(MoorDynLine l, unsigned int, double f[3]) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, f);
  return not_available(l->system, __func__, "the force components of a node");
}

int MoorDyn_GetLineNodeDrag(MoorDynLine l, unsigned int, double f[3]) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, f);
  return not_available(l->system, __func__, "the force components of a node");
}

int MoorDyn_GetLineNodeFroudeKrilov(MoorDynLine l, unsigned int, double f[3]) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, f);
  return not_available(l->system, __func__, "the force components of a node");
}

int MoorDyn_GetLineNodeSeabedForce(MoorDynLine l, unsigned int, double f[3]) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, f);
  return not_available(l->system, __func__, "the force components of a node");
}

int MoorDyn_GetLineNodeCurv(MoorDynLine l, unsigned int, double* c) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, c);
  return not_available(
      l->system, __func__,
      "the curvature at a node (the bending moment: moorsim_dynamics_node_moment)");
}

int MoorDyn_GetLineNodeM(MoorDynLine l, unsigned int, double m[3][3]) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, m);
  return not_available(l->system, __func__, "the mass matrix of a node");
}

int MoorDyn_GetLineFairTen(MoorDynLine l, double* t) {
  MD_CHECK_OBJECT(l, "line");
  System* s = l->system;
  MD_CHECK_ARG(s, t);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  return from_moorsim(s, moorsim_dynamics_fairlead_tension(s->ms, l->index, t), __func__);
}

int MoorDyn_GetLineMaxTen(MoorDynLine l, double* t) {
  MD_CHECK_OBJECT(l, "line");
  System* s = l->system;
  MD_CHECK_ARG(s, t);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  int segments = 0;
  moorsim_system_line_segment_count(s->ms, l->index, &segments);
  double largest = 0.0;
  for (int node = 0; node <= segments; ++node) {
    double tension = 0.0;
    const int status = moorsim_dynamics_node_tension(s->ms, l->index, node, &tension);
    if (status != MOORSIM_OK) return from_moorsim(s, status, __func__);
    largest = std::max(largest, tension);
  }
  *t = largest;
  return success();
}

int MoorDyn_SaveLineVTK(MoorDynLine l, const char* filename) {
  MD_CHECK_OBJECT(l, "line");
  MD_CHECK_ARG(l->system, filename);
  return save_vtk(l->system, filename, __func__,
                  [&] { return moorsim_dynamics_save_vtk(l->system->ms, filename, l->index); });
}

// ---- Points
// ---------------------------------------------------------------------------------------

int MoorDyn_GetPointID(MoorDynPoint point, int* id) {
  MD_CHECK_OBJECT(point, "point");
  MD_CHECK_ARG(point->system, id);
  return from_moorsim(point->system, moorsim_system_point_id(point->system->ms, point->index, id),
                      __func__);
}

int MoorDyn_GetPointType(MoorDynPoint point, int* t) {
  MD_CHECK_OBJECT(point, "point");
  MD_CHECK_ARG(point->system, t);
  int kind = 0;
  const int status = moorsim_system_point_kind(point->system->ms, point->index, &kind);
  if (status == MOORSIM_OK) {
    *t = kind == MOORSIM_POINT_VESSEL ? MOORDYN_POINT_COUPLED
         : kind == MOORSIM_POINT_FREE ? MOORDYN_POINT_FREE
                                      : MOORDYN_POINT_FIXED;
  }
  return from_moorsim(point->system, status, __func__);
}

int MoorDyn_GetPointPos(MoorDynPoint point, double pos[3]) {
  MD_CHECK_OBJECT(point, "point");
  return point_vector(point, pos, __func__, moorsim_dynamics_point_position);
}

int MoorDyn_GetPointVel(MoorDynPoint point, double v[3]) {
  MD_CHECK_OBJECT(point, "point");
  return point_vector(point, v, __func__, moorsim_dynamics_point_velocity);
}

int MoorDyn_GetPointForce(MoorDynPoint point, double f[3]) {
  MD_CHECK_OBJECT(point, "point");
  return point_vector(point, f, __func__, moorsim_dynamics_point_force);
}

int MoorDyn_GetPointM(MoorDynPoint point, double m[3][3]) {
  MD_CHECK_OBJECT(point, "point");
  MD_CHECK_ARG(point->system, m);
  return not_available(point->system, __func__, "the mass matrix of a point");
}

int MoorDyn_GetPointNAttached(MoorDynPoint point, unsigned int* n) {
  MD_CHECK_OBJECT(point, "point");
  MD_CHECK_ARG(point->system, n);
  try {
    *n = static_cast<unsigned int>(attachments(point).size());
  } catch (...) {
    return failure(point->system, MOORDYN_MEM_ERROR, __func__, "out of memory");
  }
  return success();
}

int MoorDyn_GetPointAttached(MoorDynPoint point, unsigned int i, MoorDynLine* l, int* e) {
  MD_CHECK_OBJECT(point, "point");
  MD_CHECK_ARG(point->system, l);
  MD_CHECK_ARG(point->system, e);
  try {
    const auto found = attachments(point);
    if (i >= found.size()) {
      return failure(point->system, MOORDYN_INVALID_VALUE, __func__,
                     "attachment " + std::to_string(i) + " does not exist (the point has " +
                         std::to_string(found.size()) + ", numbered from 0)");
    }
    *l = &point->system->lines[static_cast<std::size_t>(found[i].first)];
    *e = found[i].second;
  } catch (...) {
    return failure(point->system, MOORDYN_MEM_ERROR, __func__, "out of memory");
  }
  return success();
}

// The point as one vertex with its net force ("force", N), as MoorDyn draws a point.
int MoorDyn_SavePointVTK(MoorDynPoint point, const char* filename) {
  MD_CHECK_OBJECT(point, "point");
  System* s = point->system;
  MD_CHECK_ARG(s, filename);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  std::vector<std::array<double, 3>> at(1), force(1);
  int id = 0;
  int status = moorsim_dynamics_point_position(s->ms, point->index, at[0].data());
  if (status == MOORSIM_OK)
    status = moorsim_dynamics_point_force(s->ms, point->index, force[0].data());
  if (status == MOORSIM_OK) status = moorsim_system_point_id(s->ms, point->index, &id);
  if (status != MOORSIM_OK) return from_moorsim(s, status, __func__);
  return write_object_vtk(s, filename, __func__, at, "force", force, id);
}

// ---- Rods
// -----------------------------------------------------------------------------------------

int MoorDyn_GetRodID(MoorDynRod r, int* id) {
  MD_CHECK_OBJECT(r, "rod");
  MD_CHECK_ARG(r->system, id);
  return from_moorsim(r->system, moorsim_system_rod_id(r->system->ms, r->index, id), __func__);
}

int MoorDyn_GetRodType(MoorDynRod r, int* t) {
  MD_CHECK_OBJECT(r, "rod");
  MD_CHECK_ARG(r->system, t);
  int kind = 0;
  const int status = moorsim_system_rod_kind(r->system->ms, r->index, &kind);
  if (status == MOORSIM_OK) {
    switch (kind) {
      case MOORSIM_ROD_COUPLED:
        *t = MOORDYN_ROD_COUPLED;
        break;
      case MOORSIM_ROD_COUPLED_PINNED:
        *t = MOORDYN_ROD_CPLDPIN;
        break;
      case MOORSIM_ROD_FREE:
        *t = MOORDYN_ROD_FREE;
        break;
      case MOORSIM_ROD_PINNED:
      case MOORSIM_ROD_BODY_PINNED:
        *t = MOORDYN_ROD_PINNED;
        break;
      default:  // fixed, or rigidly on a body
        *t = MOORDYN_ROD_FIXED;
        break;
    }
  }
  return from_moorsim(r->system, status, __func__);
}

int MoorDyn_GetRodForce(MoorDynRod r, double f[6]) {
  MD_CHECK_OBJECT(r, "rod");
  System* s = r->system;
  MD_CHECK_ARG(s, f);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  return from_moorsim(s, moorsim_dynamics_rod_load(s->ms, r->index, f), __func__);
}

int MoorDyn_GetRodM(MoorDynRod r, double m[6][6]) {
  MD_CHECK_OBJECT(r, "rod");
  System* s = r->system;
  MD_CHECK_ARG(s, m);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  return from_moorsim(s, moorsim_dynamics_rod_mass(s->ms, r->index, &m[0][0]), __func__);
}

int MoorDyn_GetRodN(MoorDynRod r, unsigned int* n) {
  MD_CHECK_OBJECT(r, "rod");
  MD_CHECK_ARG(r->system, n);
  int segments = 0;
  const int status = moorsim_system_rod_segment_count(r->system->ms, r->index, &segments);
  if (status == MOORSIM_OK) *n = static_cast<unsigned int>(segments);
  return from_moorsim(r->system, status, __func__);
}

int MoorDyn_GetRodNumberNodes(MoorDynRod r, unsigned int* n) {
  const int code = MoorDyn_GetRodN(r, n);
  if (code == MOORDYN_SUCCESS) *n += 1;
  return code;
}

int MoorDyn_GetRodNodePos(MoorDynRod r, unsigned int i, double pos[3]) {
  MD_CHECK_OBJECT(r, "rod");
  return node_vector(r->system, r->index, i, pos, __func__, moorsim_dynamics_rod_node_position);
}

int MoorDyn_GetRodNodeVel(MoorDynRod r, unsigned int i, double vel[3]) {
  MD_CHECK_OBJECT(r, "rod");
  return node_vector(r->system, r->index, i, vel, __func__, moorsim_dynamics_rod_node_velocity);
}

int MoorDyn_SaveRodVTK(MoorDynRod r, const char* filename) {
  MD_CHECK_OBJECT(r, "rod");
  MD_CHECK_ARG(r->system, filename);
  return save_vtk(r->system, filename, __func__,
                  [&] { return moorsim_dynamics_save_rod_vtk(r->system->ms, filename, r->index); });
}

// ---- Bodies
// ---------------------------------------------------------------------------------------

int MoorDyn_GetBodyID(MoorDynBody b, int* id) {
  MD_CHECK_OBJECT(b, "body");
  MD_CHECK_ARG(b->system, id);
  return from_moorsim(b->system, moorsim_system_body_id(b->system->ms, b->index, id), __func__);
}

int MoorDyn_GetBodyType(MoorDynBody b, int* t) {
  MD_CHECK_OBJECT(b, "body");
  MD_CHECK_ARG(b->system, t);
  int kind = 0;
  const int status = moorsim_system_body_kind(b->system->ms, b->index, &kind);
  if (status == MOORSIM_OK) {
    *t = kind == MOORSIM_BODY_COUPLED ? MOORDYN_BODY_COUPLED
         : kind == MOORSIM_BODY_FREE  ? MOORDYN_BODY_FREE
         : kind == MOORSIM_BODY_FIXED ? MOORDYN_BODY_FIXED
                                      : MOORDYN_BODY_CPLDPIN;
  }
  return from_moorsim(b->system, status, __func__);
}

int MoorDyn_GetBodyState(MoorDynBody b, double r[6], double rd[6]) {
  MD_CHECK_OBJECT(b, "body");
  MD_CHECK_ARG(b->system, r);
  MD_CHECK_ARG(b->system, rd);
  BodyNow now;
  if (const int code = body_now(b, now, __func__); code != MOORDYN_SUCCESS) return code;
  body_pose6(now, r);
  std::copy_n(now.velocity.data(), 3, rd);
  std::copy_n(now.angular_velocity.data(), 3, rd + 3);
  return success();
}

int MoorDyn_GetBodyPos(MoorDynBody b, double r[3]) {
  MD_CHECK_OBJECT(b, "body");
  return body_vector(b, r, __func__, 'p');
}

int MoorDyn_GetBodyAngle(MoorDynBody b, double r[3]) {
  MD_CHECK_OBJECT(b, "body");
  return body_vector(b, r, __func__, 'a');
}

int MoorDyn_GetBodyVel(MoorDynBody b, double rd[3]) {
  MD_CHECK_OBJECT(b, "body");
  return body_vector(b, rd, __func__, 'v');
}

int MoorDyn_GetBodyAngVel(MoorDynBody b, double rd[3]) {
  MD_CHECK_OBJECT(b, "body");
  return body_vector(b, rd, __func__, 'w');
}

int MoorDyn_GetBodyForce(MoorDynBody b, double f[6]) {
  MD_CHECK_OBJECT(b, "body");
  System* s = b->system;
  MD_CHECK_ARG(s, f);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  return from_moorsim(s, moorsim_dynamics_body_load(s->ms, b->index, f), __func__);
}

int MoorDyn_GetBodyM(MoorDynBody b, double m[6][6]) {
  MD_CHECK_OBJECT(b, "body");
  System* s = b->system;
  MD_CHECK_ARG(s, m);
  if (const int code = ensure_dynamics(s, __func__); code != MOORDYN_SUCCESS) return code;
  return from_moorsim(s, moorsim_dynamics_body_mass(s->ms, b->index, &m[0][0]), __func__);
}

// The body as MoorDyn's default shape: its three unit axes (body frame x, y, z turned into the
// world) from the reference point, with the body's velocity at each point ("velocity", m/s).
int MoorDyn_SaveBodyVTK(MoorDynBody b, const char* filename) {
  MD_CHECK_OBJECT(b, "body");
  System* s = b->system;
  MD_CHECK_ARG(s, filename);
  BodyNow now;
  if (const int code = body_now(b, now, __func__); code != MOORDYN_SUCCESS) return code;
  int id = 0;
  if (const int status = moorsim_system_body_id(s->ms, b->index, &id); status != MOORSIM_OK)
    return from_moorsim(s, status, __func__);
  std::vector<std::array<double, 3>> points(4, now.position), velocity(4, now.velocity);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    for (std::size_t k = 0; k < 3; ++k) {
      const double arm = now.rotation[3 * k + axis];  // column `axis` of R
      points[1 + axis][k] += arm;
      // v + w x arm at the axis' tip.
      const std::size_t k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      velocity[1 + axis][k] += now.angular_velocity[k1] * now.rotation[3 * k2 + axis] -
                               now.angular_velocity[k2] * now.rotation[3 * k1 + axis];
    }
  }
  return write_object_vtk(s, filename, __func__, points, "velocity", velocity, id);
}

int MoorDyn_UseBodyVTK(MoorDynBody b, const char* filename) {
  MD_CHECK_OBJECT(b, "body");
  MD_CHECK_ARG(b->system, filename);
  return not_available(b->system, __func__, "a body's VTK or STL shape");
}

// ---- The legacy API (MoorDyn.h): one system per process
// -------------------------------------------

int MoorDynInit(const double x[], const double xd[], const char* infilename) {
  MoorDynClose();
  g_legacy = MoorDyn_Create(infilename);
  if (g_legacy == nullptr) return MOORDYN_INVALID_INPUT_FILE;
  return MoorDyn_Init(g_legacy, x, xd);
}

int MoorDynStep(const double x[], const double xd[], double f[], double* t, double* dt) {
  return MoorDyn_Step(g_legacy, x, xd, f, t, dt);
}

int MoorDynClose(void) {
  const int code = MoorDyn_Close(g_legacy);
  g_legacy = nullptr;
  return code;
}

int externalWaveKinInit(void) {
  not_available(g_legacy, __func__, kExternalWaves);
  return 0;
}

void getWaveKinCoordinates(double*) {
  not_available(g_legacy, __func__, kExternalWaves);
}

void setWaveKin(const double*, const double*, double) {
  not_available(g_legacy, __func__, kExternalWaves);
}

double GetFairTen(int l) {
  double t = 0.0;
  if (g_legacy == nullptr || l < 1) {
    failure(g_legacy, MOORDYN_INVALID_VALUE, __func__,
            "no system (MoorDynInit) or line index below 1");
    return 0.0;
  }
  if (MoorDyn_GetLineFairTen(MoorDyn_GetLine(g_legacy, static_cast<unsigned int>(l)), &t) !=
      MOORDYN_SUCCESS)
    return 0.0;
  return t;
}

int GetFASTtens(int* numLines, float FairHTen[], float FairVTen[], float AnchHTen[],
                float AnchVTen[]) {
  return MoorDyn_GetFASTtens(g_legacy, numLines, FairHTen, FairVTen, AnchHTen, AnchVTen);
}

int GetPointPos(int l, double pos[3]) {
  if (l < 1) return failure(g_legacy, MOORDYN_INVALID_VALUE, __func__, "point index below 1");
  return MoorDyn_GetPointPos(MoorDyn_GetPoint(g_legacy, static_cast<unsigned int>(l)), pos);
}

int GetPointForce(int l, double force[3]) {
  if (l < 1) return failure(g_legacy, MOORDYN_INVALID_VALUE, __func__, "point index below 1");
  return MoorDyn_GetPointForce(MoorDyn_GetPoint(g_legacy, static_cast<unsigned int>(l)), force);
}

int GetNodePos(int LineNum, int NodeNum, double pos[3]) {
  if (LineNum < 1 || NodeNum < 0)
    return failure(g_legacy, MOORDYN_INVALID_VALUE, __func__, "line below 1 or node below 0");
  return MoorDyn_GetLineNodePos(MoorDyn_GetLine(g_legacy, static_cast<unsigned int>(LineNum)),
                                static_cast<unsigned int>(NodeNum), pos);
}

int AllOutput(double, double) {
  if (g_legacy == nullptr)
    return failure(nullptr, MOORDYN_INVALID_VALUE, __func__, "no system (MoorDynInit)");
  double t = 0.0;
  moorsim_dynamics_time(g_legacy->ms, &t);
  write_row(g_legacy, t, true);
  return success();
}

}  // extern "C"
