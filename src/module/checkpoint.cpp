// Checkpoints of a module instance: (t, u, x, z) with the format version, the model identity, the
// coupling step and the model's description, as little-endian bytes ending in a 64-bit FNV-1a
// checksum; and the model description itself, whose hash is the model identity.
//
// Layout (u64/f64 little-endian):
//   "MOORSIMC" | u32 version | u64 model identity | f64 time | f64 coupling step
//   | u64 nx | nx f64 (x) | u64 lines with friction anchors (0: none)
//   | per line: u64 nodes, nodes x 3 f64 | u64 nz (0: no constraint states yet)
//   | u64 nc | nc x 3 f64 positions | nc x 3 f64 velocities
//   | u8 has node loads | [u64 lines | per line: u64 nodes, nodes x 3 f64]
//   | u8 has orientations | [nc x 9 f64: each vessel-to-world rotation row by row]
//   | (version 5) u8 has a GenAlpha history | [the history, below]
//   | (version 6) u64 line ends detached by failures | per end: u64 failure, u64 line, u8 end B,
//     f64 time, f64 tension
//   | (version 7) u64 coupled bodies and rods | per one: position 3 f64, orientation 9 f64 row by
//   row, velocity 3 f64, angular velocity 3 f64, acceleration 3 f64
//   | (version 8) u64 lines with wave tracks (0: none) | per line: u64 count, count f64 (the
//   track's
//     WaveTrack::save)
//   | u64 description bytes | the model description (below)
//   | u64 checksum of everything before it
// The GenAlpha history (moorsim::detail::GenAlphaMemory, every field but the Jacobian's identity,
// which a restore makes anew), with vectors as u64 count and f64s, 3x3 blocks as 9 f64 row by row:
//   4 vectors a_n, a_(n-1), a_(n-2), a_(n-3) | f64 previous step | u64 equal steps | f64 next step
//   | vector accel_x | f64 accel_time | u8 accel_valid | u8 assembled | for dF/dr then dF/dv: u64
//   blocks and their diagonal, upper and lower blocks, u64 extra entries, each u64 row, u64 column
//   and its block | u64 blocks and the mass blocks | u64 nodes and a u8 each (on the seabed)
//   | f64 factored step | u8 factor ok
// Version 4 has no history (it restores an empty one: the next step starts from M^-1 F).
// Versions 2 and 3 (before the description; 2 also without the orientations) identified the model
// by a hash of a hand-picked list of fields, which missed some (bending, rho_infinity, automatic
// steps, the line ends' conditions): they are refused, their identities being meaningless now.
//
// The model description: one record per field that FieldList<System> and FieldList<DynamicsOptions>
// (src/model/fields.hpp, src/dynamics/options_fields.hpp) visit, in their order (a list's length
// before its items, an optional's presence before its fields):
//   u64 path bytes | path ("lines[1].end_a.condition", "options.bending") | u8 kind | value
// with the value of kind 1 (real) an f64, 2 (integer) a u64 holding an i64, 3 (flag) a u8 0/1,
// 4 (choice) u64 bytes and the enumerator's name, 5 (reals) a u64 count and its f64s, 6 (count) a
// u64, 7 (presence) a u8 0/1.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>

#include "dynamics/implicit.hpp"
#include "dynamics/options_fields.hpp"
#include "model/fields.hpp"
#include "module/module_detail.hpp"
#include "moorsim/error.hpp"
#include "moorsim/module.hpp"

namespace moorsim::module {
namespace {

constexpr char kMagic[8] = {'M', 'O', 'O', 'R', 'S', 'I', 'M', 'C'};
constexpr std::uint32_t kOldestReadableVersion = 4;

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void vec3(const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k)
      f64(v[k]);
  }
  void mat3(const Eigen::Matrix3d& m) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        f64(m(i, j));
    }
  }
  void vector(const Eigen::VectorXd& v) {
    u64(static_cast<std::uint64_t>(v.size()));
    for (Eigen::Index k = 0; k < v.size(); ++k)
      f64(v[k]);
  }
  void text(std::string_view s) {
    u64(s.size());
    out_.insert(out_.end(), s.begin(), s.end());
  }
  void append(std::span<const std::uint8_t> bytes) {
    out_.insert(out_.end(), bytes.begin(), bytes.end());
  }
  std::vector<std::uint8_t>& bytes() { return out_; }

 private:
  void le(std::uint64_t v, int count) {
    for (int k = 0; k < count; ++k)
      out_.push_back(static_cast<std::uint8_t>((v >> (8 * k)) & 0xffu));
  }
  std::vector<std::uint8_t> out_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint8_t u8() {
    need(1);
    return bytes_[pos_++];
  }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  double f64() { return std::bit_cast<double>(u64()); }
  Eigen::Vector3d vec3() {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k)
      v[k] = f64();
    return v;
  }
  Eigen::Matrix3d mat3() {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        m(i, j) = f64();
    }
    return m;
  }
  void vector(Eigen::VectorXd& v, const char* what) {
    v.resize(static_cast<Eigen::Index>(count(8, what)));
    for (Eigen::Index k = 0; k < v.size(); ++k)
      v[k] = f64();
  }
  // A count of items of `item_bytes` each that must fit in the rest of the data.
  std::size_t count(std::size_t item_bytes, const char* what) {
    const std::uint64_t n = u64();
    if (item_bytes > 0 && n > (bytes_.size() - pos_) / item_bytes) {
      throw InputError(fmt::format("checkpoint is corrupt: {} count {} exceeds its size", what, n));
    }
    return static_cast<std::size_t>(n);
  }
  std::string text(const char* what) {
    const std::size_t n = count(1, what);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::span<const std::uint8_t> take(std::size_t n) {
    need(n);
    const auto part = bytes_.subspan(pos_, n);
    pos_ += n;
    return part;
  }
  bool done() const { return pos_ == bytes_.size(); }
  std::size_t position() const { return pos_; }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - pos_ < n) throw InputError("checkpoint is truncated");
  }
  std::uint64_t le(int count) {
    need(static_cast<std::size_t>(count));
    std::uint64_t v = 0;
    for (int k = 0; k < count; ++k)
      v |= static_cast<std::uint64_t>(bytes_[pos_++]) << (8 * k);
    return v;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

// The kinds of the model description's records.
enum class Kind : std::uint8_t {
  Real = 1,
  Integer = 2,
  Flag = 3,
  Choice = 4,
  Reals = 5,
  Count = 6,
  Presence = 7
};

// Writes the model description's records: the one serialization of the fields that FieldList
// visits, which both the checkpoints and the model identity use.
class Describer : public moorsim::detail::FieldPath<Describer> {
 public:
  explicit Describer(Writer& w) : w_(w) {}
  void value(const std::string& path, double v) {
    head(path, Kind::Real);
    w_.f64(v);
  }
  void value(const std::string& path, int v) {
    head(path, Kind::Integer);
    w_.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
  }
  void value(const std::string& path, bool v) {
    head(path, Kind::Flag);
    w_.u8(v ? 1 : 0);
  }
  void value(const std::string& path, const Eigen::Vector2d& v) { reals(path, {v.data(), 2}); }
  void value(const std::string& path, const Eigen::Vector3d& v) { reals(path, {v.data(), 3}); }
  void value(const std::string& path, const Eigen::Matrix<double, 6, 1>& v) {
    reals(path, {v.data(), 6});
  }
  void value(const std::string& path, const Eigen::Matrix3d& v) { reals(path, {v.data(), 9}); }
  void value(const std::string& path, const std::vector<double>& v) { reals(path, v); }
  template <class E>
  void value(const std::string& path, E v, std::span<const std::string_view> names) {
    head(path, Kind::Choice);
    const auto k = static_cast<std::size_t>(v);
    w_.text(k < names.size() ? std::string(names[k]) : std::to_string(k));
  }
  template <class L>
  void count(const std::string& path, const L& items) {
    head(path, Kind::Count);
    w_.u64(items.size());
  }
  template <class P>
  void presence(const std::string& path, const P& pointer) {
    head(path, Kind::Presence);
    w_.u8(pointer ? 1 : 0);
  }

 private:
  void head(const std::string& path, Kind kind) {
    w_.text(path);
    w_.u8(static_cast<std::uint8_t>(kind));
  }
  void reals(const std::string& path, std::span<const double> values) {
    head(path, Kind::Reals);
    w_.u64(values.size());
    for (const double v : values)
      w_.f64(v);
  }
  Writer& w_;
};

// One record of a model description, read back.
struct Described {
  std::string path;
  Kind kind = Kind::Real;
  std::vector<std::uint64_t> values;  // the bits of the reals, the integer, flag or count
  std::string name;                   // a choice's enumerator
};

std::vector<Described> read_description(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  std::vector<Described> fields;
  while (!r.done()) {
    Described d;
    d.path = r.text("model description path");
    const std::uint8_t kind = r.u8();
    d.kind = static_cast<Kind>(kind);
    switch (d.kind) {
      case Kind::Real:
      case Kind::Integer:
      case Kind::Count:
        d.values.push_back(r.u64());
        break;
      case Kind::Flag:
      case Kind::Presence:
        d.values.push_back(r.u8());
        break;
      case Kind::Choice:
        d.name = r.text("model description name");
        break;
      case Kind::Reals:
        d.values.resize(r.count(8, "model description value"));
        for (std::uint64_t& v : d.values)
          v = r.u64();
        break;
      default:
        throw InputError(fmt::format(
            "checkpoint is corrupt: model description field {} has unknown kind {}", d.path, kind));
    }
    fields.push_back(std::move(d));
  }
  return fields;
}

// One value of a record as text.
std::string value_text(Kind kind, std::uint64_t bits) {
  switch (kind) {
    case Kind::Real:
    case Kind::Reals:
      return fmt::format("{}", std::bit_cast<double>(bits));
    case Kind::Integer:
      return fmt::format("{}", static_cast<std::int64_t>(bits));
    case Kind::Flag:
      return bits != 0 ? "on" : "off";
    case Kind::Presence:
      return bits != 0 ? "given" : "absent";
    default:
      return fmt::format("{}", bits);
  }
}

// "PATH is A in the checkpoint, B in this model" for the first difference of two records with one
// path and kind, or "" when they are equal.
std::string record_difference(const Described& theirs, const Described& ours) {
  const auto differ = [&](const std::string& path, const std::string& a, const std::string& b) {
    return fmt::format("{} is {} in the checkpoint, {} in this model", path, a, b);
  };
  if (ours.kind == Kind::Choice) {
    return theirs.name == ours.name ? "" : differ(ours.path, theirs.name, ours.name);
  }
  if (ours.kind == Kind::Count && theirs.values != ours.values) {
    return fmt::format("{} has {} entries in the checkpoint, {} in this model", ours.path,
                       theirs.values[0], ours.values[0]);
  }
  if (ours.kind != Kind::Reals) {
    return theirs.values == ours.values ? ""
                                        : differ(ours.path, value_text(ours.kind, theirs.values[0]),
                                                 value_text(ours.kind, ours.values[0]));
  }
  if (theirs.values.size() != ours.values.size()) {
    return fmt::format("{} has {} values in the checkpoint, {} in this model", ours.path,
                       theirs.values.size(), ours.values.size());
  }
  for (std::size_t k = 0; k < ours.values.size(); ++k) {
    if (theirs.values[k] != ours.values[k]) {
      return differ(fmt::format("{}[{}]", ours.path, k), value_text(Kind::Reals, theirs.values[k]),
                    value_text(Kind::Reals, ours.values[k]));
    }
  }
  return "";
}

// Verifies the magic, the checksum and the version, and reads the header.
CheckpointInfo read_header(Reader& r, std::span<const std::uint8_t> bytes) {
  if (bytes.size() < sizeof(kMagic) + 8 || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw InputError("not a moorsim checkpoint (wrong magic bytes)");
  Reader tail(bytes.subspan(bytes.size() - 8));
  const std::uint64_t stored = tail.u64();
  if (stored != detail::fnv1a(bytes.first(bytes.size() - 8)))
    throw InputError("checkpoint is corrupt: checksum mismatch");
  for (std::size_t k = 0; k < sizeof(kMagic); ++k)
    r.u8();
  CheckpointInfo info;
  info.version = r.u32();
  if (info.version >= 2 && info.version < kOldestReadableVersion) {
    throw InputError(fmt::format(
        "checkpoint format version {} is not supported: it identifies the model by a hash that "
        "missed some of its fields; save the checkpoint again with this version (format {})",
        info.version, kCheckpointVersion));
  }
  if (info.version < kOldestReadableVersion || info.version > kCheckpointVersion) {
    throw InputError(fmt::format("checkpoint format version {} is not supported (this reads {})",
                                 info.version, kCheckpointVersion));
  }
  info.model_identity = r.u64();
  info.time = r.f64();
  info.coupling_step = r.f64();
  return info;
}

using moorsim::detail::BlockMatrix;
using moorsim::detail::GenAlphaMemory;

void write_blocks(Writer& w, const BlockMatrix& m) {
  w.u64(m.diag.size());
  for (const auto* blocks : {&m.diag, &m.upper, &m.lower}) {
    for (const Eigen::Matrix3d& b : *blocks)
      w.mat3(b);
  }
  w.u64(m.extra.size());
  for (const BlockMatrix::Entry& e : m.extra) {
    w.u64(static_cast<std::uint64_t>(e.row));
    w.u64(static_cast<std::uint64_t>(e.col));
    w.mat3(e.value);
  }
}

void read_blocks(Reader& r, BlockMatrix& m) {
  const std::size_t n = r.count(3 * 72, "Jacobian block");
  for (auto* blocks : {&m.diag, &m.upper, &m.lower}) {
    blocks->resize(n);
    for (Eigen::Matrix3d& b : *blocks)
      b = r.mat3();
  }
  m.extra.resize(r.count(88, "Jacobian entry"));
  for (BlockMatrix::Entry& e : m.extra) {
    const std::uint64_t row = r.u64(), col = r.u64();
    if (row >= n || col >= n)
      throw InputError("checkpoint is corrupt: a Jacobian entry is outside");
    e.row = static_cast<int>(row);
    e.col = static_cast<int>(col);
    e.value = r.mat3();
  }
}

void write_history(Writer& w, const GenAlphaMemory& h) {
  for (const Eigen::VectorXd* v :
       {&h.acceleration, &h.acceleration_previous, &h.acceleration_back2, &h.acceleration_back3})
    w.vector(*v);
  w.f64(h.previous_step);
  w.u64(static_cast<std::uint64_t>(h.equal_steps));
  w.f64(h.next_step);
  w.vector(h.accel_x);
  w.f64(h.accel_time);
  w.u8(h.accel_valid ? 1 : 0);
  w.u8(h.jacobian.assembled ? 1 : 0);
  write_blocks(w, h.jacobian.stiffness);
  write_blocks(w, h.jacobian.damping);
  w.u64(h.jacobian.mass.size());
  for (const Eigen::Matrix3d& m : h.jacobian.mass)
    w.mat3(m);
  w.u64(h.jacobian.on_seabed.size());
  for (const char c : h.jacobian.on_seabed)
    w.u8(c != 0 ? 1 : 0);
  w.f64(h.factored_step);
  w.u8(h.factor_ok ? 1 : 0);
}

bool flag(Reader& r, const char* what) {
  const std::uint8_t v = r.u8();
  if (v > 1) throw InputError(fmt::format("checkpoint is corrupt: bad {} flag", what));
  return v == 1;
}

void read_history(Reader& r, GenAlphaMemory& h) {
  for (Eigen::VectorXd* v :
       {&h.acceleration, &h.acceleration_previous, &h.acceleration_back2, &h.acceleration_back3})
    r.vector(*v, "GenAlpha acceleration");
  h.previous_step = r.f64();
  const std::uint64_t equal = r.u64();
  if (equal > 1u << 30) throw InputError("checkpoint is corrupt: bad GenAlpha step count");
  h.equal_steps = static_cast<int>(equal);
  h.next_step = r.f64();
  r.vector(h.accel_x, "GenAlpha state");
  h.accel_time = r.f64();
  h.accel_valid = flag(r, "GenAlpha history");
  h.jacobian.assembled = flag(r, "GenAlpha Jacobian");
  read_blocks(r, h.jacobian.stiffness);
  read_blocks(r, h.jacobian.damping);
  h.jacobian.mass.resize(r.count(72, "GenAlpha mass block"));
  for (Eigen::Matrix3d& m : h.jacobian.mass)
    m = r.mat3();
  h.jacobian.on_seabed.resize(r.count(1, "GenAlpha seabed node"));
  for (char& c : h.jacobian.on_seabed)
    c = static_cast<char>(flag(r, "seabed contact"));
  h.factored_step = r.f64();
  h.factor_ok = flag(r, "GenAlpha factor");
  h.jacobian_id = h.jacobian.assembled ? moorsim::detail::new_jacobian_id() : 0;
}

struct Contents {
  CheckpointInfo info;
  Inputs u;
  ContinuousStates x;
  std::span<const std::uint8_t> description;  // the model description (within the bytes read)
};

Contents read_all(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  Contents c;
  c.info = read_header(r, bytes);
  const std::size_t nx = r.count(8, "state");
  c.x.x.resize(static_cast<Eigen::Index>(nx));
  for (std::size_t k = 0; k < nx; ++k)
    c.x.x[static_cast<Eigen::Index>(k)] = r.f64();
  c.info.state_size = nx;
  c.x.friction_anchors.resize(r.count(8, "friction anchor line"));
  for (auto& line : c.x.friction_anchors) {
    line.resize(r.count(24, "friction anchor"));
    for (auto& a : line)
      a = r.vec3();
  }
  const std::uint64_t nz = r.u64();
  if (nz != 0) throw InputError(fmt::format("checkpoint has {} constraint states, expected 0", nz));
  const std::size_t nc = r.count(48, "coupled point");
  c.info.coupled_points = nc;
  c.u.coupled.positions.resize(nc);
  c.u.coupled.velocities.resize(nc);
  for (auto& v : c.u.coupled.positions)
    v = r.vec3();
  for (auto& v : c.u.coupled.velocities)
    v = r.vec3();
  const std::uint8_t loads = r.u8();
  if (loads > 1) throw InputError("checkpoint is corrupt: bad node-load flag");
  if (loads == 1) {
    const std::size_t nl = r.count(8, "line");
    c.u.node_loads.resize(nl);
    for (auto& line : c.u.node_loads) {
      line.resize(r.count(24, "node"));
      for (auto& f : line)
        f = r.vec3();
    }
  }
  const std::uint8_t oriented = r.u8();
  if (oriented > 1) throw InputError("checkpoint is corrupt: bad orientation flag");
  if (oriented == 1) {
    c.u.coupled.orientations.resize(nc);
    for (auto& m : c.u.coupled.orientations) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
          m(i, j) = r.f64();
      }
    }
  }
  if (c.info.version >= 5 && flag(r, "GenAlpha history")) read_history(r, c.x.genalpha.ensure());
  if (c.info.version >= 6) {
    c.x.failures.resize(r.count(33, "failure event"));
    for (FailureEvent& e : c.x.failures) {
      e.failure = static_cast<int>(r.count(0, "failure"));
      e.line = static_cast<int>(r.count(0, "line"));
      e.end_b = flag(r, "failure event's end");
      e.time = r.f64();
      e.tension = r.f64();
    }
  }
  if (c.info.version >= 7) {
    c.u.coupled.rigid.resize(r.count(21 * 8, "coupled body or rod"));
    for (RigidMotion& m : c.u.coupled.rigid) {
      m.position = r.vec3();
      m.orientation = r.mat3();
      m.velocity = r.vec3();
      m.angular_velocity = r.vec3();
      m.acceleration = r.vec3();
    }
  }
  if (c.info.version >= 8) {
    c.x.wave_tracks.resize(r.count(8, "wave track"));
    std::vector<double> values;
    for (WaveTrack& track : c.x.wave_tracks) {
      values.resize(r.count(8, "wave track value"));
      for (double& v : values)
        v = r.f64();
      if (track.restore(values, 0) != values.size())
        throw InputError("checkpoint is corrupt: a wave track's length");
    }
  }
  c.description = r.take(r.count(1, "model description byte"));
  if (detail::fnv1a(c.description) != c.info.model_identity)
    throw InputError("checkpoint is corrupt: its model identity is not that of its description");
  if (r.position() + 8 != bytes.size())
    throw InputError("checkpoint is corrupt: unexpected bytes after the data");
  return c;
}

}  // namespace

namespace detail {

std::uint64_t fnv1a(std::span<const std::uint8_t> bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const std::uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::vector<std::uint8_t> model_description(const System& system, const DynamicsOptions& options) {
  Writer w;
  Describer d(w);
  moorsim::detail::visit_fields(d, system);
  d.object("options", options);
  return std::move(w.bytes());
}

std::string description_difference(std::span<const std::uint8_t> theirs,
                                   std::span<const std::uint8_t> ours) {
  const std::vector<Described> a = read_description(theirs);
  const std::vector<Described> b = read_description(ours);
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    if (a[k].path != b[k].path || a[k].kind != b[k].kind) {
      return fmt::format("the checkpoint describes {} where this model has {}", a[k].path,
                         b[k].path);
    }
    std::string difference = record_difference(a[k], b[k]);
    if (!difference.empty()) return difference;
  }
  if (a.size() < b.size())
    return fmt::format("the checkpoint's description ends before {}", b[a.size()].path);
  if (a.size() > b.size())
    return fmt::format("the checkpoint describes {} after this model's last field",
                       a[b.size()].path);
  return "";
}

}  // namespace detail

std::uint64_t model_identity(const DynamicModel& model) {
  return detail::fnv1a(detail::model_description(model.system(), model.options()));
}

std::vector<std::uint8_t> save_checkpoint(double t, const Inputs& u, const Parameters& p,
                                          const ContinuousStates& x, const ConstraintStates& z) {
  (void)z;
  detail::check_parameters(p);
  if (!std::isfinite(t)) throw InputError(fmt::format("save_checkpoint: non-finite time {}", t));
  detail::check_states(p, x);
  detail::check_inputs(p, u, "save_checkpoint: inputs");
  const std::vector<std::uint8_t> description =
      detail::model_description(p.model->system(), p.model->options());
  Writer w;
  for (const char c : kMagic)
    w.u8(static_cast<std::uint8_t>(c));
  w.u32(kCheckpointVersion);
  w.u64(detail::fnv1a(description));  // p.model_identity when p came from make_parameters
  w.f64(t);
  w.f64(p.options.coupling_step);
  w.u64(static_cast<std::uint64_t>(x.x.size()));
  for (Eigen::Index k = 0; k < x.x.size(); ++k)
    w.f64(x.x[k]);
  w.u64(x.friction_anchors.size());
  for (const auto& line : x.friction_anchors) {
    w.u64(line.size());
    for (const auto& a : line)
      w.vec3(a);
  }
  w.u64(0);  // constraint states (eq. 34): none yet
  w.u64(u.coupled.positions.size());
  for (const auto& v : u.coupled.positions)
    w.vec3(v);
  for (const auto& v : u.coupled.velocities)
    w.vec3(v);
  w.u8(u.node_loads.empty() ? 0 : 1);
  if (!u.node_loads.empty()) {
    w.u64(u.node_loads.size());
    for (const auto& line : u.node_loads) {
      w.u64(line.size());
      for (const auto& f : line)
        w.vec3(f);
    }
  }
  w.u8(u.coupled.orientations.empty() ? 0 : 1);
  for (const auto& m : u.coupled.orientations) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        w.f64(m(i, j));
    }
  }
  const GenAlphaMemory* history = x.genalpha.memory();
  w.u8(history != nullptr ? 1 : 0);
  if (history != nullptr) write_history(w, *history);
  w.u64(x.failures.size());
  for (const FailureEvent& e : x.failures) {
    w.u64(static_cast<std::uint64_t>(e.failure));
    w.u64(static_cast<std::uint64_t>(e.line));
    w.u8(e.end_b ? 1 : 0);
    w.f64(e.time);
    w.f64(e.tension);
  }
  w.u64(u.coupled.rigid.size());
  for (const RigidMotion& m : u.coupled.rigid) {
    w.vec3(m.position);
    w.mat3(m.orientation);
    w.vec3(m.velocity);
    w.vec3(m.angular_velocity);
    w.vec3(m.acceleration);
  }
  w.u64(x.wave_tracks.size());
  std::vector<double> values;
  for (const WaveTrack& track : x.wave_tracks) {
    values.clear();
    track.save(values);
    w.u64(values.size());
    for (const double v : values)
      w.f64(v);
  }
  w.u64(description.size());
  w.append(description);
  w.u64(detail::fnv1a(w.bytes()));
  return std::move(w.bytes());
}

CheckpointInfo read_checkpoint_info(std::span<const std::uint8_t> bytes) {
  return read_all(bytes).info;
}

double restore_checkpoint(std::span<const std::uint8_t> bytes, const Parameters& p, Inputs& u,
                          ContinuousStates& x, ConstraintStates& z, OtherStates& other) {
  detail::check_parameters(p);
  Contents c = read_all(bytes);
  if (c.info.model_identity != p.model_identity) {
    // Name the first field that differs (the description is the identity's source).
    const std::string difference = detail::description_difference(
        c.description, detail::model_description(p.model->system(), p.model->options()));
    throw InputError(fmt::format(
        "checkpoint was written for another model{}{} (identity {:016x}, this model is {:016x})",
        difference.empty() ? "" : ": ", difference, c.info.model_identity, p.model_identity));
  }
  if (!std::isfinite(c.info.time)) throw InputError("checkpoint is corrupt: non-finite time");
  detail::check_states(p, c.x);
  detail::check_inputs(p, c.u, "checkpoint inputs");
  DynamicState& w = detail::prepare_work(p, c.u, other);
  detail::load_states(p, c.info.time, c.x, c.u, w);
  w.wave_tracks = c.x.wave_tracks;
  p.model->evaluate(w);
  u = std::move(c.u);
  x = std::move(c.x);
  z = detail::constraint_states(p, w);
  return c.info.time;
}

void save_checkpoint_file(const std::string& path, double t, const Inputs& u, const Parameters& p,
                          const ContinuousStates& x, const ConstraintStates& z) {
  const std::vector<std::uint8_t> bytes = save_checkpoint(t, u, p, x, z);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) {
    throw InputError(SourceLocation{path, 0},
                     fmt::format("cannot open the checkpoint file for writing: {}",
                                 std::generic_category().message(errno)));
  }
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw InputError(SourceLocation{path, 0}, "writing the checkpoint file failed");
}

double restore_checkpoint_file(const std::string& path, const Parameters& p, Inputs& u,
                               ContinuousStates& x, ConstraintStates& z, OtherStates& other) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    throw InputError(SourceLocation{path, 0}, fmt::format("cannot open the checkpoint file: {}",
                                                          std::generic_category().message(errno)));
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                        std::istreambuf_iterator<char>());
  if (f.bad()) throw InputError(SourceLocation{path, 0}, "reading the checkpoint file failed");
  try {
    return restore_checkpoint(bytes, p, u, x, z, other);
  } catch (const InputError& e) {
    throw InputError(SourceLocation{path, 0}, e.message());
  }
}

}  // namespace moorsim::module
