// libFuzzer target: the C API's moorsim_system_create_from_string on either deck format, then the
// queries, one statics solve at the deck position and, for small systems, a few steps of the
// dynamics (relaxation off and dtM fixed through moorsim_dynamics_set_option, so that a fuzzed
// deck's own options cannot make a run long) through the C functions. Nothing may cross the C
// boundary but a status: every call's status must be a known one and a failure must leave a
// message.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_c_support.hpp"
#include "moorsim/moorsim.h"

using moorsim::fuzz::check_status;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The C API takes NUL-terminated text; the first byte chooses the depth (the deck's or 320 m).
  if (size == 0) return 0;
  const double depth = (data[0] & 1) ? 320.0 : std::nan("");
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  moorsim_system* system = nullptr;
  const int created = moorsim_system_create_from_string(
      text.c_str(), "/nonexistent-moorsim-fuzz/input.dat", depth, &system);
  check_status(created);
  if (created != MOORSIM_OK) return 0;

  int lines = 0, points = 0, coupled = 0, channels = 0;
  check_status(moorsim_system_line_count(system, &lines));
  check_status(moorsim_system_point_count(system, &points));
  check_status(moorsim_system_coupled_point_count(system, &coupled));
  check_status(moorsim_channel_count(system, &channels));
  for (int l = 0; l < lines; ++l) {
    int id = 0, segments = 0;
    check_status(moorsim_system_line_id(system, l, &id));
    check_status(moorsim_system_line_segment_count(system, l, &segments));
  }
  for (int p = 0; p < points; ++p) {
    double position[3];
    int kind = 0;
    check_status(moorsim_system_point_kind(system, p, &kind));
    check_status(moorsim_system_point_position(system, p, position));
  }
  char name[64];
  for (int c = 0; c < channels && c < 8; ++c)
    check_status(moorsim_channel_name(system, c, name, sizeof name));

  const double offset[6] = {0, 0, 0, 0, 0, 0};
  const int solved = moorsim_statics_solve(system, offset);
  check_status(solved);
  if (solved == MOORSIM_OK) {
    double load[6], stiffness[36], tension = 0;
    check_status(moorsim_statics_vessel_load(system, load));
    check_status(moorsim_statics_stiffness(system, stiffness));
    for (int l = 0; l < lines; ++l)
      check_status(moorsim_statics_fairlead_tension(system, l, &tension));
  }
  // The dynamics of systems of at most 200 segments: init, three coupling steps with the coupled
  // points held, and the tensions.
  long long segments = 0;
  for (int l = 0; l < lines; ++l) {
    int n = 0;
    check_status(moorsim_system_line_segment_count(system, l, &n));
    segments += n;
  }
  if (segments <= 200 && coupled <= 16) {
    check_status(moorsim_dynamics_set_option(system, "TmaxIC", 0.0));
    check_status(moorsim_dynamics_set_option(system, "dtM", 0.01));
    std::vector<double> positions(3 * static_cast<std::size_t>(coupled)),
        velocities(positions.size(), 0.0), forces(positions.size());
    for (int k = 0; k < coupled; ++k) {
      int point = 0;
      check_status(moorsim_system_coupled_point(system, k, &point));
      check_status(moorsim_system_point_position(system, point, &positions[3 * k]));
    }
    const double dt = 0.01;
    int status = moorsim_dynamics_init(system, 0.0, dt, nullptr, nullptr);
    check_status(status);
    for (int step = 0; step < 3 && status == MOORSIM_OK; ++step) {
      status = moorsim_dynamics_step(system, step * dt, dt, positions.data(), velocities.data(),
                                     forces.data());
      check_status(status);
    }
    if (status == MOORSIM_OK) {
      double tension = 0;
      for (int l = 0; l < lines; ++l)
        check_status(moorsim_dynamics_fairlead_tension(system, l, &tension));
    }
  }
  check_status(moorsim_system_destroy(system));
  return 0;
}
