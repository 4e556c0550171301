// Running the lumped-mass model from files: a MoorDyn driver file or a deck with a motion file,
// writing the requested channels in MoorDyn's .MD.out layout (or CSV), per-line node files and VTK
// snapshots.
#include "moorsim/simulation.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <optional>
#include <string_view>

#include "common/vectors.hpp"
#include "moorsim/driver.hpp"
#include "moorsim/run_loop.hpp"
#include "moorsim/water_kinematics.hpp"

namespace moorsim {
namespace {

namespace fs = std::filesystem;
using moorsim::detail::Vec3;

// Coupled-point positions at time t (velocities are formed by central differences).
using PositionsAt = std::function<void(double t, std::vector<Vec3>& positions)>;
// The vessel's orientation at time t (vessel-to-world rotation), which turns clamped line ends at
// vessel points; empty when the motion gives positions only.
using OrientationAt = std::function<Eigen::Matrix3d(double t)>;
// Coupled-point positions and velocities at time t, written into `into` (its storage reused, so
// that a coupling step of the loop allocates nothing for them).
using KinematicsAt = std::function<void(double t, CoupledKinematics& into)>;

// Velocities by central differences over dt; `before` and `after` are work storage.
void kinematics_at(const PositionsAt& positions, const OrientationAt& orientation, double t,
                   double dt, std::size_t n, CoupledKinematics& k, std::vector<Vec3>& before,
                   std::vector<Vec3>& after) {
  k.positions.resize(n);
  k.velocities.resize(n);
  positions(t, k.positions);
  if (orientation) k.orientations.assign(n, orientation(t));
  before.resize(n);
  after.resize(n);
  positions(t - dt, before);
  positions(t + dt, after);
  for (std::size_t i = 0; i < n; ++i)
    k.velocities[i] = (after[i] - before[i]) / (2.0 * dt);
}

// Per-line node time series, for lines whose deck asks for node outputs ("p" positions, "v"
// velocities, "U" fluid velocities, "t" segment tensions).
struct NodeFile {
  std::size_t line = 0;
  std::string letters;
  TimeSeriesWriter writer;
};

// Warnings for the node outputs moorsim does not write (a letter other than p, v, U, t).
void node_output_warnings(const System& s, std::vector<std::string>& warnings) {
  for (const Line& line : s.lines) {
    if (line.node_outputs == "-") continue;
    for (const char c : line.node_outputs) {
      if (c != 'p' && c != 'v' && c != 'U' && c != 't') {
        warnings.push_back(
            fmt::format("line {}: node output '{}' is not supported; it is left out", line.id, c));
      }
    }
  }
}

std::vector<NodeFile> open_node_files(const DynamicModel& model, const std::string& root,
                                      OutputFormat format) {
  std::vector<NodeFile> files;
  const System& s = model.system();
  for (std::size_t l = 0; l < s.lines.size(); ++l) {
    const std::string& wanted = s.lines[l].node_outputs;
    if (wanted.empty() || wanted == "-") continue;
    std::vector<std::string> names, units;
    std::string letters;
    const int n = model.lines()[l].segments;
    for (const char c : wanted) {
      if (c == 'p' || c == 'v' || c == 'U') {
        letters += c;
        for (int i = 0; i <= n; ++i) {
          for (const char axis : {'x', 'y', 'z'}) {
            names.push_back(fmt::format("Node{}{}{}", i, c, axis));
            units.push_back(c == 'p' ? "(m)" : "(m/s)");
          }
        }
      } else if (c == 't') {
        letters += c;
        for (int i = 1; i <= n; ++i) {
          names.push_back(fmt::format("Seg{}Te", i));
          units.push_back("(N)");
        }
      }  // other letters: node_output_warnings
    }
    if (names.empty()) continue;
    const std::string path = fmt::format("{}.Line{}.{}", root, s.lines[l].id,
                                         format == OutputFormat::Csv ? "csv" : "out");
    files.push_back({l, letters, TimeSeriesWriter(path, format, names, units)});
  }
  return files;
}

void write_node_rows(const Environment& env, const DynamicState& st, std::vector<NodeFile>& files,
                     std::vector<double>& buffer) {
  for (NodeFile& f : files) {
    buffer.clear();
    for (const char c : f.letters) {
      if (c == 'U') {
        for (const Vec3& r : st.results().node_positions[f.line]) {
          const Vec3 u = fluid_velocity(env, r, st.time);
          buffer.insert(buffer.end(), {u.x(), u.y(), u.z()});
        }
      } else if (c == 'p' || c == 'v') {
        const auto& nodes =
            c == 'p' ? st.results().node_positions[f.line] : st.results().node_velocities[f.line];
        for (const Vec3& r : nodes)
          buffer.insert(buffer.end(), {r.x(), r.y(), r.z()});
      } else {
        const auto& seg = st.results().segment_tensions[f.line];
        buffer.insert(buffer.end(), seg.begin(), seg.end());
      }
    }
    f.writer.write_row(st.time, buffer);
  }
}

void write_snapshot(const DynamicModel& model, const DynamicState& st, const fs::path& dir,
                    const std::string& stem, int index, PvdWriter& pvd) {
  std::vector<std::vector<double>> tensions;
  std::vector<int> ids;
  for (std::size_t l = 0; l < st.results().node_positions.size(); ++l) {
    const auto& r = st.results().node_positions[l];
    const auto& seg = st.results().segment_tensions[l];
    std::vector<double> t(r.size());
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (k == 0 || k + 1 == r.size()) {
        t[k] = st.results().node_forces[l][k].norm();
      } else {
        t[k] = 0.5 * (seg[k - 1] + seg[k]);
      }
    }
    tensions.push_back(std::move(t));
    ids.push_back(model.system().lines[l].id);
  }
  const std::string name = fmt::format("{}_{:06d}.vtp", stem, index);
  write_vtp((dir / name).string(), st.results().node_positions, tensions, ids);
  pvd.add(st.time, name);
}

// A jolt below this share of a line's tension at the start is left unremarked: it is of the order
// of the start's own mismatch (the catenary shapes are not the lumped-mass equilibrium), and the
// reference driver's smoothed OC4 motion (7.7 kN on a 1.4 MN line, 0.5 %) stays below it.
constexpr double kJoltShare = 0.01;
// Speeds below this are round-off in a motion table written at rest.
constexpr double kRestSpeed = 1e-6;  // m/s

// The warning when the coupled points already move at the start (`next`: the kinematics one
// coupling step in), while the run starts with every line at rest (`start`, evaluated): the lines
// are jolted. The jolt of a line is the tension sqrt(EA m) v of an axial wave started by the speed
// v of its end; the warning names the line whose jolt is the largest share of its tension at the
// start, when that share is above kJoltShare.
std::optional<std::string> start_jolt_warning(const DynamicModel& model, const DynamicState& start,
                                              const CoupledKinematics& next, double t0,
                                              std::string_view source, std::string_view ramp_hint) {
  const System& s = model.system();
  const std::vector<int>& coupled = model.coupled_points();
  const std::vector<LineStretch> lines = model.line_stretch(start);
  double worst_share = 0.0, jolt = 0.0, speed = 0.0;
  int line_id = -1, point_id = -1;
  for (std::size_t k = 0; k < coupled.size() && k < next.velocities.size(); ++k) {
    const double v = next.velocities[k].norm();
    if (!(v > kRestSpeed)) continue;
    for (std::size_t l = 0; l < s.lines.size(); ++l) {
      const DynamicModel::LineData& d = model.lines()[l];
      if (d.anchor != coupled[k] && d.fairlead != coupled[k]) continue;
      const double t = std::sqrt(d.ea * d.mass_per_length) * v;
      const double share = t / std::max(lines[l].max_tension, 1e-300);
      if (share > worst_share) {
        worst_share = share;
        jolt = t;
        speed = v;
        line_id = s.lines[l].id;
        point_id = s.points[static_cast<std::size_t>(coupled[k])].id;
      }
    }
  }
  if (!(worst_share > kJoltShare)) return std::nullopt;
  return fmt::format(
      "{}: the motion starts moving (point {} at {:.3g} m/s from t = {:g} s) while the lines start "
      "at rest: the first steps jolt them (line {}: an axial jolt of about sqrt(EA m) v = {:.3g} "
      "N, {:.3g} % of its tension); {}",
      source, point_id, speed, t0, line_id, jolt, 100.0 * worst_share, ramp_hint);
}

// `largest` entry by entry the larger of itself and `now` (same lines, same order).
void keep_largest(const std::vector<LineStretch>& now, std::vector<LineStretch>& largest) {
  for (std::size_t l = 0; l < now.size() && l < largest.size(); ++l) {
    LineStretch& m = largest[l];
    m.stretched_length = std::max(m.stretched_length, now[l].stretched_length);
    m.max_strain = std::max(m.max_strain, now[l].max_strain);
    m.max_tension = std::max(m.max_tension, now[l].max_tension);
    m.seabed_length = std::max(m.seabed_length, now[l].seabed_length);
  }
}

// The common loop: the initial shapes and relaxation at `relax_at` (when given; else at the pose of
// t0, at rest), the coupled points then set to their kinematics at t0, and `steps` coupling steps
// from t0, writing a row whenever the time is a multiple of dt_out (every step when dt_out is 0).
// `warnings`: those of the inputs (deck, driver), which begin the result's; `motion` names the
// motion's file and `ramp_hint` ends the warning of a motion that starts moving (what the caller
// offers against it).
SimulationResult run_core(const Deck& deck, const KinematicsAt& kinematics, double t0, int steps,
                          double dt_coupling, const std::string& output_path,
                          const RunSettings& settings, std::vector<std::string> warnings,
                          std::string_view motion, std::string_view ramp_hint,
                          const CoupledKinematics* relax_at = nullptr) {
  SimulationResult result;
  result.warnings = std::move(warnings);
  const auto shared_model = std::make_shared<const DynamicModel>(deck.system, deck.dynamics);
  const DynamicModel& model = *shared_model;
  const std::size_t nc = model.coupled_points().size();
  CoupledKinematics start;
  if (relax_at != nullptr) {
    start = *relax_at;
  } else {
    kinematics(t0, start);
  }
  if (start.positions.size() != nc)
    throw InputError("coupled kinematics do not match the deck's coupled points");
  for (auto& v : start.velocities)
    v.setZero();
  for (RigidMotion& m : start.rigid) {
    m.velocity.setZero();
    m.angular_velocity.setZero();
    m.acceleration.setZero();
  }
  DynamicState st = model.make_state(start, &result.initial);
  CoupledKinematics first_step = start;  // sized as the coupled points
  kinematics(t0 + dt_coupling, first_step);
  if (const auto jolt = start_jolt_warning(model, st, first_step, t0, motion, ramp_hint))
    result.warnings.push_back(*jolt);
  node_output_warnings(deck.system, result.warnings);
  if (settings.on_start) settings.on_start(result.warnings);
  const int straight = result.initial.lines_straight;
  if (deck.dynamics.initial_condition != InitialCondition::Catenary) {
    result.initial = model.initialize(st, dt_coupling);
    result.initial.lines_straight = straight;
  }
  if (relax_at) kinematics(t0, st.coupled);
  st.time = t0;
  model.evaluate(st);
  result.lines = model.line_stretch(st);
  result.mooring_step = model.substep(dt_coupling);
  result.coupling_steps = steps;

  const std::vector<OutputChannel> channels = output_channels(deck);
  for (const OutputChannel& c : channels) {
    result.names.push_back(channel_header_name(c.name));
    result.units.push_back(c.unit.empty() ? "(-)" : c.unit);
    model.channel_value(st, c);  // throws InputError for a channel naming something the deck lacks
  }
  std::optional<TimeSeriesWriter> writer;
  if (!output_path.empty()) {
    writer.emplace(output_path, settings.format, result.names, result.units);
    result.output_path = output_path;
  }
  const fs::path out_dir =
      output_path.empty() ? fs::current_path() : fs::path(output_path).parent_path();
  const std::string stem = output_path.empty() ? "moorsim" : fs::path(output_path).stem().string();
  std::vector<NodeFile> node_files;
  if (settings.node_files && !output_path.empty()) {
    node_files = open_node_files(model, (out_dir / stem).string(), settings.format);
  }
  if (!(settings.vtk_interval >= 0.0) || !std::isfinite(settings.vtk_interval)) {
    throw InputError(fmt::format("RunSettings::vtk_interval: expected a number >= 0, got {}",
                                 settings.vtk_interval));
  }
  std::optional<PvdWriter> pvd;
  if (!settings.vtk_directory.empty()) {
    fs::create_directories(settings.vtk_directory);
    pvd.emplace((fs::path(settings.vtk_directory) / (stem + ".pvd")).string());
  }

  const double dt_out = deck.dynamics.output_interval;
  std::vector<double> node_buffer;
  std::vector<double> rows;  // the rows one after another
  // The rows to come (a row every dt_out, or every step), reserved so that the loop appends them
  // without reallocating.
  const double expected_rows =
      dt_out > 0.0 ? std::min<double>(steps, std::ceil(steps * dt_coupling / dt_out) + 1.0) : steps;
  rows.reserve(static_cast<std::size_t>(expected_rows) * channels.size());
  result.time.reserve(static_cast<std::size_t>(expected_rows));
  CoupledKinematics next = start;
  // The coupling steps go through the module interface (the one run loop), on the state started
  // above.
  RunLoop loop(shared_model, std::move(st), dt_coupling, channels);
  std::vector<LineStretch> stretch = result.lines;  // this step's figures (storage reused)
  // With a snapshot interval: the index of the last multiple of it reached (a snapshot is due when
  // a step passes the next one). The tolerance keeps a step landing on a multiple from missing it
  // by round-off.
  const double vtk_every = settings.vtk_interval;
  const double vtk_tolerance = 1e-9 * dt_coupling;
  const auto vtk_period = [&](double t) { return std::floor((t + vtk_tolerance) / vtk_every); };
  double vtk_last = vtk_every > 0.0 ? vtk_period(t0) : 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double t = t0 + k * dt_coupling;
    kinematics(t, next);
    // To t: exact multiples of dtC, free of accumulated round-off.
    loop.step(t0 + (k - 1) * dt_coupling, next, dt_coupling, t);
    const DynamicState& state = loop.state();
    bool due = true;
    if (dt_out > 0.0) {
      const double periods = t / dt_out;
      due = std::abs(periods - std::round(periods)) < 1e-6 * std::max(1.0, std::abs(periods));
    }
    if (due) {
      const std::vector<double>& row = loop.outputs().channels;
      if (writer) writer->write_row(t, row);
      write_node_rows(model.system().environment, state, node_files, node_buffer);
      result.time.push_back(t);
      rows.insert(rows.end(), row.begin(), row.end());
    }
    bool snapshot_due = due;
    if (vtk_every > 0.0) {
      const double period = vtk_period(t);
      snapshot_due = period > vtk_last;
      if (snapshot_due) vtk_last = period;
    }
    if (pvd && snapshot_due) {
      write_snapshot(model, state, settings.vtk_directory, stem, result.vtk_snapshots++, *pvd);
    }
    model.line_stretch(state, stretch);
    keep_largest(stretch, result.lines);
    if (settings.progress) settings.progress(static_cast<double>(k) / steps);
  }
  for (std::string& w : plausibility_warnings(deck.system, result.lines, "run"))
    result.warnings.push_back(std::move(w));
  result.integrator = loop.state().integrator;
  for (const FailureEvent& e : loop.state().failures) {
    result.failures.push_back(
        RunFailure{deck.system.failures[static_cast<std::size_t>(e.failure)].id,
                   deck.system.lines[static_cast<std::size_t>(e.line)].id, e.end_b ? 'B' : 'A',
                   e.time, e.tension});
  }
  const std::size_t nrows = result.time.size();
  result.values.resize(static_cast<Eigen::Index>(nrows),
                       static_cast<Eigen::Index>(channels.size()));
  for (std::size_t r = 0; r < nrows; ++r) {
    for (std::size_t c = 0; c < channels.size(); ++c) {
      result.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          rows[r * channels.size() + c];
    }
  }
  return result;
}

// `read()` (the reading of the file `path` that the driver names by `name` at its line `line`),
// with a failure to open or read the file itself reported at the driver's line: "md_driver.inp:8:
// MDInputFile 'x.dat': cannot open file".
template <typename Read>
auto read_named_file(const DriverFile& drv, int line, std::string_view name,
                     const std::string& path, const Read& read) {
  try {
    return read();
  } catch (const InputError& error) {
    if (error.where().file != path || error.where().line != 0) throw;
    throw InputError(SourceLocation{drv.path, line},
                     fmt::format("{} '{}': {}", name, path, error.message()));
  }
}

// The run's overrides of the deck's dynamics options (RunSettings::mooring_step and
// relaxation_time).
void apply_overrides(Deck& deck, const RunSettings& settings) {
  DynamicsOptions& o = deck.dynamics;
  if (settings.mooring_step) o.set_mooring_step(*settings.mooring_step);
  if (settings.relaxation_time) o.ic_max_time = *settings.relaxation_time;
  o.validate();  // InputError naming DynamicsOptions::time_step or ::ic_max_time
}

}  // namespace

SimulationResult run_driver(const std::string& driver_path, const RunSettings& settings) {
  const DriverFile drv = read_md_driver(driver_path);
  ReadOptions read;
  read.depth = drv.depth;
  read.gravity = drv.gravity;
  read.water_density = drv.water_density;
  if (!drv.seastate_path.empty()) {
    read.seastate = std::make_shared<const SeaStateFile>(
        read_named_file(drv, drv.seastate_line, "SeaStateFile", drv.seastate_path,
                        [&] { return read_seastate_file(drv.seastate_path); }));
  }
  Deck deck = read_named_file(drv, drv.deck_line, "MDInputFile", drv.deck_path,
                              [&] { return read_deck(drv.deck_path, read); });
  if (read.seastate) {
    const SeaStateFile& sea = *read.seastate;
    deck.system.warnings.insert(deck.system.warnings.end(), sea.warnings.begin(),
                                sea.warnings.end());
    if (sea.water_density && *sea.water_density != drv.water_density) {
      deck.system.warnings.push_back(fmt::format(
          "{}: WtrDens {} kg/m^3 differs from the driver's rhoW {} kg/m^3 (the driver's is used)",
          sea.path, *sea.water_density, drv.water_density));
    }
  }
  apply_overrides(deck, settings);
  deck.dynamics.moordyn_straight_start = true;  // reproduce the reference driver's initial shapes
  deck.dynamics.moordyn_rigid_bodies = true;    // and its assembly of bodies and rods
  std::vector<int> coupled;
  for (std::size_t i = 0; i < deck.system.points.size(); ++i) {
    if (deck.system.points[i].kind == PointKind::Vessel) coupled.push_back(static_cast<int>(i));
  }
  // The coupled points at the start: the Initial Positions row, turned as the reference driver
  // turns it (InitialPlacement::to_world: OpenFAST's small-angle rotation, not Pose's Euler
  // angles).
  const InitialPlacement place = drv.initial.empty() ? InitialPlacement{} : drv.initial.front();
  CoupledKinematics placed;
  for (const int c : coupled) {
    placed.positions.push_back(
        place.to_world(deck.system.points[static_cast<std::size_t>(c)].position));
  }
  placed.velocities.assign(coupled.size(), Vec3::Zero());
  // The coupled bodies and rods at the start: their deck poses moved as the points are.
  const DynamicModel rigid_model(deck.system, deck.dynamics);
  const std::size_t nb = rigid_model.coupled_bodies().size();
  const std::size_t nrig = rigid_model.coupled_rigid_count();
  placed.rigid = rigid_model.deck_rigid_motion();
  for (std::size_t j = 0; j < nrig; ++j) {
    RigidMotion& m = placed.rigid[j];
    m.position = place.to_world(m.position);
    m.orientation =
        j < nb ? Eigen::Matrix3d(place.rotation_matrix() * m.orientation) : place.rotation_matrix();
  }
  double tmax = drv.tmax;
  PositionsAt positions;
  MotionSeries motion;  // sampled by `positions` below, within this function
  if (drv.inputs_mode == InputsMode::TimeSeries) {
    motion = read_named_file(drv, drv.inputs_line, "InputsFile", drv.inputs_path,
                             [&] { return read_motion_file(drv.inputs_path); });
    // The reference driver's columns: 6 per coupled (or pinned) body, then 6 per coupled (or
    // coupled-pinned) rod (x y z roll pitch yaw; a pinned object's angles are read and not used),
    // then 3 per coupled point.
    const std::size_t wanted = 6 * nrig + 3 * coupled.size();
    if (motion.values.cols() != static_cast<Eigen::Index>(wanted)) {
      throw InputError(
          SourceLocation{drv.inputs_path, 0},
          fmt::format("expected 6 columns per coupled body and rod, then 3 per coupled point, "
                      "after the time ({} bodies, {} rods, {} points: {} columns), found {}",
                      nb, nrig - nb, coupled.size(), wanted, motion.values.cols()));
    }
    tmax = std::min(tmax, motion.time[motion.time.size() - 1]);
    // The table by reference (a copy of it per copy of the function before) and its sample into
    // storage kept by the function.
    positions = [&motion, v = Eigen::VectorXd()](double t, std::vector<Vec3>& out) mutable {
      motion.sample(t, v);
      for (std::size_t k = 0; k < out.size(); ++k)
        out[k] = v.segment<3>(static_cast<Eigen::Index>(3 * k));
    };
  }
  // The reference driver runs int(TMax/dtC - 1) coupling steps.
  const int steps = static_cast<int>(tmax / drv.dt_coupling - 1.0 + 1e-9);
  const double dtc = drv.dt_coupling;
  KinematicsAt kinematics;
  const CoupledKinematics* relax_at = nullptr;
  if (drv.inputs_mode == InputsMode::Fixed) {
    // The initial rotation turns clamped ends at vessel points, as it turns the positions.
    placed.orientations.assign(coupled.size(), place.rotation_matrix());
    kinematics = [placed](double, CoupledKinematics& k) { k = placed; };
  } else {
    // The reference driver's input processing: the series sampled at the coupling steps, smoothed
    // by a forward-backward first-order filter (0.1 new, 0.9 previous), velocities as central
    // differences of the smoothed positions, smoothed the same way.
    // The series of every sample one after another (n triples each: per coupled body and rod its
    // position and its angles, then per point its position): three allocations in all.
    const std::size_t n = 2 * nrig + coupled.size();
    const auto samples = static_cast<std::size_t>(std::max(steps, 1));
    std::vector<Vec3> pos(samples * n), vel(samples * n), acc(samples * n), row(n);
    for (std::size_t i = 0; i < samples; ++i) {
      positions(static_cast<double>(i) * dtc, row);
      std::copy(row.begin(), row.end(), pos.begin() + static_cast<std::ptrdiff_t>(i * n));
    }
    const auto smooth = [&](std::vector<Vec3>& series, double share) {
      for (std::size_t i = 1; i < samples; ++i) {
        for (std::size_t k = 0; k < n; ++k)
          series[i * n + k] = share * series[i * n + k] + (1.0 - share) * series[(i - 1) * n + k];
      }
      for (std::size_t i = samples - 1; i-- > 0;) {
        for (std::size_t k = 0; k < n; ++k)
          series[i * n + k] = share * series[i * n + k] + (1.0 - share) * series[(i + 1) * n + k];
      }
    };
    const auto differentiate = [&](const std::vector<Vec3>& from, std::vector<Vec3>& to) {
      for (std::size_t i = 0; i < samples; ++i) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == samples ? i : i + 1;
        for (std::size_t k = 0; k < n; ++k)
          to[i * n + k] = (from[b * n + k] - from[a * n + k]) / (static_cast<double>(b - a) * dtc);
      }
    };
    smooth(pos, 0.1);
    differentiate(pos, vel);
    smooth(vel, 0.1);
    // The bodies' and rods' accelerations (a pinned one's pin drives its rotation): differences
    // of the smoothed velocities, smoothed by 0.2 new + 0.8 previous, as the driver does.
    if (samples > 1 && nrig > 0) {
      differentiate(vel, acc);
      smooth(acc, 0.2);
    }
    const std::size_t np = coupled.size();
    kinematics = [pos = std::move(pos), vel = std::move(vel), acc = std::move(acc), dtc, samples, n,
                  nrig, np](double t, CoupledKinematics& k) {
      const auto i =
          std::min(static_cast<std::size_t>(std::max(std::lround(t / dtc) - 1L, 0L)), samples - 1);
      const auto first = static_cast<std::ptrdiff_t>(i * n + 2 * nrig);
      const auto last = first + std::ptrdiff_t(np);
      k.positions.assign(pos.begin() + first, pos.begin() + last);  // in place once sized
      k.velocities.assign(vel.begin() + first, vel.begin() + last);
      k.rigid.resize(nrig);
      for (std::size_t j = 0; j < nrig; ++j) {
        const std::size_t at = i * n + 2 * j;
        RigidMotion& m = k.rigid[j];
        m.position = pos[at];
        // The angles as roll, pitch, yaw (rad): Rz(yaw) Ry(pitch) Rx(roll), as the deck's
        // attitudes; their rates taken as the angular velocity, as the driver passes them.
        m.orientation = (Eigen::AngleAxisd(pos[at + 1].z(), Vec3::UnitZ()) *
                         Eigen::AngleAxisd(pos[at + 1].y(), Vec3::UnitY()) *
                         Eigen::AngleAxisd(pos[at + 1].x(), Vec3::UnitX()))
                            .toRotationMatrix();
        m.velocity = vel[at];
        m.angular_velocity = vel[at + 1];
        m.acceleration = acc[at];
      }
    };
    relax_at = &placed;
  }
  std::vector<std::string> warnings = deck.system.warnings;
  warnings.insert(warnings.end(), drv.warnings.begin(), drv.warnings.end());
  return run_core(deck, kinematics, 0.0, steps, dtc, drv.output_path(), settings,
                  std::move(warnings), drv.inputs_path,
                  "the driver has no build-up ramp: `simulate` the deck with the InputsFile as its "
                  "motion and a ramp (ramp_duration) to blend it in",
                  relax_at);
}

SimulationResult simulate_deck(const std::string& deck_path, const SimulateSettings& s,
                               const RunSettings& run) {
  if (!(s.tmax > 0.0) || !std::isfinite(s.tmax))
    throw InputError(fmt::format("SimulateSettings::tmax must be positive, got {}", s.tmax));
  if (!(s.dt_coupling > 0.0) || !std::isfinite(s.dt_coupling)) {
    throw InputError(
        fmt::format("SimulateSettings::dt_coupling must be positive, got {}", s.dt_coupling));
  }
  Deck deck = read_deck(deck_path, s.read);
  apply_overrides(deck, run);
  std::vector<int> coupled;
  for (std::size_t i = 0; i < deck.system.points.size(); ++i) {
    if (deck.system.points[i].kind == PointKind::Vessel) coupled.push_back(static_cast<int>(i));
  }
  double t0 = 0.0;
  OrientationAt orientation;  // only a 6-column motion turns the vessel
  PositionsAt positions = [&deck, coupled](double, std::vector<Vec3>& out) {
    for (std::size_t k = 0; k < coupled.size(); ++k) {
      out[k] = deck.system.points[static_cast<std::size_t>(coupled[k])].position;
    }
  };
  if (!std::isfinite(s.ramp_duration) || s.ramp_duration < 0.0)
    throw InputError(fmt::format("SimulateSettings::ramp_duration must be 0 or positive, got {}",
                                 s.ramp_duration));
  if (s.ramp_duration > 0.0 && s.motion_path.empty())
    throw InputError(
        "SimulateSettings::ramp_duration blends a motion in: it needs "
        "SimulateSettings::motion_path");
  if (!s.motion_path.empty()) {
    MotionSeries motion = read_motion_file(s.motion_path);
    motion.set_interpolation(s.motion_interpolation);
    t0 = std::min(0.0, motion.time[0]);
    const auto cols = motion.values.cols();
    // The ramp starts from zero vessel offsets, or from the points' deck positions.
    Eigen::VectorXd ramp_base = Eigen::VectorXd::Zero(cols);
    if (cols == static_cast<Eigen::Index>(3 * coupled.size())) {
      for (std::size_t k = 0; k < coupled.size(); ++k) {
        ramp_base.segment<3>(static_cast<Eigen::Index>(3 * k)) =
            deck.system.points[static_cast<std::size_t>(coupled[k])].position;
      }
    }
    motion.set_ramp(s.ramp_duration, ramp_base);
    // The motion is sampled into storage of the lambdas (no allocation per coupling step).
    if (cols == static_cast<Eigen::Index>(3 * coupled.size())) {
      positions = [motion, v = Eigen::VectorXd(cols)](double t, std::vector<Vec3>& out) mutable {
        motion.sample(t, v);
        for (std::size_t k = 0; k < out.size(); ++k)
          out[k] = v.segment<3>(static_cast<Eigen::Index>(3 * k));
      };
    } else if (cols == 6) {
      auto pose_at = [motion, v = Eigen::VectorXd(cols)](double t) mutable {
        motion.sample(t, v);
        Pose p;
        p.translation = v.head<3>();
        p.rotation = v.tail<3>() * (std::numbers::pi / 180.0);
        return p;
      };
      positions = [&deck, coupled, pose_at](double t, std::vector<Vec3>& out) mutable {
        const Pose p = pose_at(t);
        for (std::size_t k = 0; k < coupled.size(); ++k) {
          out[k] = p.to_world(deck.system.points[static_cast<std::size_t>(coupled[k])].position);
        }
      };
      orientation = [pose_at](double t) mutable { return pose_at(t).rotation_matrix(); };
    } else {
      throw InputError(
          SourceLocation{s.motion_path, 0},
          fmt::format(
              "a motion file needs 6 columns of vessel motion or 3 per coupled point ({}) after "
              "the time, found {}",
              3 * coupled.size(), cols));
    }
  }
  const int steps = static_cast<int>((s.tmax - t0) / s.dt_coupling + 1e-9);
  if (steps < 1)
    throw InputError(
        fmt::format("SimulateSettings::tmax {} s is shorter than one coupling step", s.tmax));
  const double dtc = s.dt_coupling;
  const std::size_t nc = coupled.size();
  const KinematicsAt kinematics = [positions, orientation, dtc, nc, before = std::vector<Vec3>(),
                                   after = std::vector<Vec3>()](double t,
                                                                CoupledKinematics& k) mutable {
    kinematics_at(positions, orientation, t, dtc, nc, k, before, after);
  };
  return run_core(deck, kinematics, t0, steps, s.dt_coupling, s.output_path, run,
                  deck.system.warnings, s.motion_path,
                  s.ramp_duration > 0.0
                      ? "a longer build-up ramp (ramp_duration) blends it in more gently"
                      : "blend the motion in with a build-up ramp (ramp_duration)");
}

}  // namespace moorsim
