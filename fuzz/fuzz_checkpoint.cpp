// libFuzzer target: the C API's moorsim_checkpoint_restore on corrupted checkpoints, then one step
// from a restored state. A checkpoint ends in a checksum, so that random bytes rarely get past it:
// the input is read as edits of a genuine checkpoint of a small deck (free point, seabed friction,
// bending, node loads, orientations), resealed with a fresh checksum unless the input asks
// otherwise, so that the reader's counts, flags and values are fuzzed behind the checksum.
//
// Input: byte 0 chooses the mode: even, the input after it is the checkpoint itself (magic,
// checksum and header checks); odd, edits of the genuine checkpoint follow, resealed unless bit 1
// is set. Each edit is an opcode byte, a 2-byte little-endian offset (modulo the body's size) and
// its operands: 0 sets a byte, 1 writes one of a table of awkward doubles, 2 writes the 8 bytes
// that follow as a u64, 3 cuts the body at the offset, 4 appends the byte that follows. With bit 2
// set as well, the header's model identity is recomputed from the (edited) model description at
// its place in the genuine checkpoint, which the reader otherwise refuses at once as corrupt, and
// the result is restored into the same deck with another mooring step: another model, whose
// refusal parses the description to name the field that differs.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string_view>
#include <vector>

#include "fuzz_c_support.hpp"
#include "moorsim/moorsim.h"

namespace {

using moorsim::fuzz::check_status;

// A small MoorDyn deck whose checkpoint has every optional block: a chain on the seabed with
// friction (friction anchors) to a free point, a rope with bending stiffness to the vessel, no
// relaxation so that the set-up is quick.
constexpr const char* kDeck = R"(--- MoorDyn input file: the fuzz_checkpoint deck ---
---------------------- LINE TYPES ----------------------
TypeName Diam Mass/m EA     BA/-zeta EI    Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N)    (N-s/-)  (N-m^2) (-) (-) (-) (-)
chain    0.1  150    8.0e8  -0.8     0     2.4 1.0 0.4  0.5
rope     0.15 20     3.0e7  -0.8     5.0e3 1.2 1.0 0.1  0.0
---------------------- POINTS ----------------------
ID Attachment X     Y  Z    Mass  Volume CdA Ca
(#) (-)       (m)   (m) (m) (kg)  (m^3)  (m^2) (-)
1  Fixed      -250  0  -80  0     0      0   0
2  Free       -90   0  -60  800   1.5    1.0 0.8
3  Vessel     -10   0  -5   0     0      0   0
---------------------- LINES ----------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  chain    1       2       190      8       -
2  rope     2       3       95       6       -
---------------------- OPTIONS ----------------------
0.002  dtM
80     WtrDpth
0      TmaxIC
0.5    FrictionCoefficient
------------------------- OUTPUTS ----------------------
FairTen2
END
)";

struct Fixture {
  moorsim_system* system = nullptr;
  moorsim_system* other = nullptr;  // the deck with another dtM: another model
  std::vector<unsigned char> body;  // the genuine checkpoint without its checksum
  std::size_t description_at = 0;   // where the model description starts in `body`
  double positions[3] = {-10.0, 0.0, -5.0};
  double velocities[3] = {0.0, 0.0, 0.0};
};

// The system, initialised and carried a few steps with node loads and a turned vessel, and its
// checkpoint. Any failure here is a defect, not a fuzz finding about the input.
Fixture make_fixture() {
  Fixture f;
  if (moorsim_system_create_from_string(kDeck, "fuzz_checkpoint.dat", std::nan(""), &f.system) !=
      MOORSIM_OK)
    std::abort();
  const double c = std::cos(0.05), s = std::sin(0.05);
  const double rotation[9] = {c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0};
  if (moorsim_dynamics_set_orientations(f.system, rotation) != MOORSIM_OK) std::abort();
  if (moorsim_dynamics_init(f.system, 0.0, 0.01, f.positions, f.velocities) != MOORSIM_OK)
    std::abort();
  const double loads[3 * 7] = {0.0, 0.0, 0.0, 10.0, 0.0, -5.0, 0.0, 20.0};
  if (moorsim_dynamics_set_node_loads(f.system, 1, loads) != MOORSIM_OK) std::abort();
  for (int k = 0; k < 3; ++k) {
    if (moorsim_dynamics_step(f.system, 0.01 * k, 0.01, f.positions, f.velocities, nullptr) !=
        MOORSIM_OK)
      std::abort();
  }
  std::size_t size = 0;
  if (moorsim_checkpoint_save(f.system, nullptr, 0, &size) != MOORSIM_OK || size < 8) std::abort();
  f.body.resize(size);
  if (moorsim_checkpoint_save(f.system, f.body.data(), size, &size) != MOORSIM_OK) std::abort();
  f.body.resize(size - 8);
  // The description starts with its first record, the path "environment.gravity" after its u64
  // length (src/module/checkpoint.cpp).
  const std::string_view first = "environment.gravity";
  const auto at = std::search(f.body.begin(), f.body.end(), first.begin(), first.end());
  if (at == f.body.end()) std::abort();
  f.description_at = static_cast<std::size_t>(at - f.body.begin()) - 8;
  if (moorsim_system_create_from_string(kDeck, "fuzz_checkpoint.dat", std::nan(""), &f.other) !=
          MOORSIM_OK ||
      moorsim_dynamics_set_option(f.other, "dtM", 0.001) != MOORSIM_OK)
    std::abort();
  return f;
}

// 64-bit FNV-1a, the checkpoint's checksum and the model identity's hash
// (src/module/checkpoint.cpp).
std::uint64_t fnv1a(const unsigned char* bytes, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t k = 0; k < size; ++k) {
    h ^= bytes[k];
    h *= 0x100000001b3ull;
  }
  return h;
}

// Writes `v` little-endian at bytes[at...at + 7] (when they exist).
void put_u64(std::vector<unsigned char>& bytes, std::size_t at, std::uint64_t v) {
  for (std::size_t k = 0; k < 8 && at + k < bytes.size(); ++k)
    bytes[at + k] = static_cast<unsigned char>((v >> (8 * k)) & 0xffu);
}

// Appends the checksum.
void seal(std::vector<unsigned char>& bytes) {
  const std::uint64_t h = fnv1a(bytes.data(), bytes.size());
  for (int k = 0; k < 8; ++k)
    bytes.push_back(static_cast<unsigned char>((h >> (8 * k)) & 0xffu));
}

constexpr std::array<double, 12> kAwkward = {std::numeric_limits<double>::quiet_NaN(),
                                             std::numeric_limits<double>::infinity(),
                                             -std::numeric_limits<double>::infinity(),
                                             0.0,
                                             -0.0,
                                             1e308,
                                             -1e308,
                                             std::numeric_limits<double>::denorm_min(),
                                             1e6,
                                             -1e6,
                                             1e-300,
                                             3.0};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fixture = make_fixture();
  if (size == 0) return 0;
  std::vector<unsigned char> bytes;
  if ((data[0] & 1) == 0) {
    bytes.assign(data + 1, data + size);
  } else {
    bytes = fixture.body;
    std::size_t i = 1;
    while (i + 3 <= size && !bytes.empty()) {
      const std::uint8_t op = data[i] % 5;
      const std::size_t at =
          (static_cast<std::size_t>(data[i + 1]) | (static_cast<std::size_t>(data[i + 2]) << 8)) %
          bytes.size();
      i += 3;
      if (op == 0 && i < size) {
        bytes[at] = data[i++];
      } else if (op == 1 && i < size) {
        const double v = kAwkward[data[i++] % kAwkward.size()];
        if (at + 8 <= bytes.size()) std::memcpy(bytes.data() + at, &v, 8);
      } else if (op == 2 && i + 8 <= size) {
        if (at + 8 <= bytes.size()) std::memcpy(bytes.data() + at, data + i, 8);
        i += 8;
      } else if (op == 3) {
        bytes.resize(at);
      } else if (op == 4 && i < size) {
        bytes.push_back(data[i++]);
      } else {
        break;
      }
    }
    if ((data[0] & 4) != 0) {
      // The identity (the u64 after the magic and the u32 version) of the description's bytes.
      const std::size_t from = fixture.description_at;
      if (from <= bytes.size()) put_u64(bytes, 12, fnv1a(bytes.data() + from, bytes.size() - from));
    }
    if ((data[0] & 2) == 0) seal(bytes);
    if ((data[0] & 4) != 0) {
      check_status(moorsim_checkpoint_restore(fixture.other, bytes.data(), bytes.size()));
      return 0;
    }
  }
  const int restored = moorsim_checkpoint_restore(fixture.system, bytes.data(), bytes.size());
  check_status(restored);
  if (restored != MOORSIM_OK) return 0;
  // A restored state steps or fails with a status; its outputs are then read back.
  double t = 0.0, forces[3], tension = 0.0;
  check_status(moorsim_dynamics_time(fixture.system, &t));
  const int stepped =
      moorsim_dynamics_step(fixture.system, t, 0.01, fixture.positions, fixture.velocities, forces);
  check_status(stepped);
  check_status(moorsim_dynamics_fairlead_tension(fixture.system, 1, &tension));
  return 0;
}
