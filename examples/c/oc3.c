/* OC3-Hywind under a prescribed surge, through the C API (moorsim/moorsim.h).
 *
 * Reads the MoorDyn deck given on the command line (default examples/oc3/lines.txt, the bundled
 * deck, relative to the repository root), finds the initial state by dynamic relaxation (the deck's
 * TmaxIC, CdScaleIC, threshIC), steps 10 s with coupling step 0.01 s while every vessel point
 * surges as x(t) = 5 sin(2 pi t / 20) m, and prints each line's fairlead tension at t = 10 s with
 * 17 significant digits, as examples/cpp/oc3.cpp does.
 *
 *   build/user/examples/c/moorsim_example_c [MOORDYN_DECK]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "moorsim/moorsim.h"

static const double kPi = 3.14159265358979323846;
static const double kAmplitude = 5.0; /* m */
static const double kPeriod = 20.0;   /* s */
static const double kDt = 0.01;       /* coupling step, s */
static const int kSteps = 1000;       /* 10 s */
static const char* const kDefaultDeck = "examples/oc3/lines.txt";

/* Reports a failed call; returns nonzero when `status` is not MOORSIM_OK. */
static int failed(int status, const char* what) {
  if (status == MOORSIM_OK) return 0;
  fprintf(stderr, "%s failed (%s): %s\n", what, moorsim_status_string(status),
          moorsim_last_error());
  return 1;
}

/* The coupled points' kinematics at time t: the deck positions r0 moved by the surge. */
static void surge(const double* r0, int count, double t, double* positions, double* velocities) {
  const double w = 2.0 * kPi / kPeriod;
  const double x = kAmplitude * sin(w * t), v = kAmplitude * w * cos(w * t);
  int k;
  for (k = 0; k < 3 * count; ++k)
    positions[k] = r0[k];
  for (k = 0; k < count; ++k) {
    positions[3 * k] += x;
    velocities[3 * k] = v;
    velocities[3 * k + 1] = 0.0;
    velocities[3 * k + 2] = 0.0;
  }
}

int main(int argc, char** argv) {
  moorsim_system* system = NULL;
  double *r0 = NULL, *positions = NULL, *velocities = NULL, *forces = NULL;
  int coupled = 0, lines = 0, k, result = 1;
  if (argc > 2) {
    fprintf(stderr, "usage: %s [MOORDYN_DECK]\n", argv[0]);
    return 2;
  }
  /* NAN: the water depth of the deck. */
  if (failed(moorsim_system_create_from_file(argc == 2 ? argv[1] : kDefaultDeck, NAN, &system),
             "reading the deck"))
    return 1;
  if (failed(moorsim_system_coupled_point_count(system, &coupled), "counting coupled points") ||
      failed(moorsim_system_line_count(system, &lines), "counting lines"))
    goto done;
  r0 = malloc(sizeof(double) * 3 * (size_t)(coupled > 0 ? coupled : 1));
  positions = malloc(sizeof(double) * 3 * (size_t)(coupled > 0 ? coupled : 1));
  velocities = malloc(sizeof(double) * 3 * (size_t)(coupled > 0 ? coupled : 1));
  forces = malloc(sizeof(double) * 3 * (size_t)(coupled > 0 ? coupled : 1));
  if (!r0 || !positions || !velocities || !forces) {
    fprintf(stderr, "out of memory\n");
    goto done;
  }
  for (k = 0; k < coupled; ++k) {
    int point = 0;
    if (failed(moorsim_system_coupled_point(system, k, &point), "finding a coupled point") ||
        failed(moorsim_system_point_position(system, point, r0 + 3 * k), "reading its position"))
      goto done;
  }

  /* Init at t = 0 (with relaxation), then the coupling steps. */
  surge(r0, coupled, 0.0, positions, velocities);
  if (failed(moorsim_dynamics_init(system, 0.0, kDt, positions, velocities), "initialising"))
    goto done;
  for (k = 1; k <= kSteps; ++k) {
    surge(r0, coupled, k * kDt, positions, velocities);
    if (failed(moorsim_dynamics_step(system, (k - 1) * kDt, kDt, positions, velocities, forces),
               "stepping"))
      goto done;
  }
  for (k = 0; k < lines; ++k) {
    int id = 0;
    double tension = 0.0;
    if (failed(moorsim_system_line_id(system, k, &id), "reading a line id") ||
        failed(moorsim_dynamics_fairlead_tension(system, k, &tension), "reading a tension"))
      goto done;
    printf("FAIRTEN%d %.17g\n", id, tension);
  }
  result = 0;
done:
  free(r0);
  free(positions);
  free(velocities);
  free(forces);
  if (system != NULL) failed(moorsim_system_destroy(system), "releasing the system");
  return result;
}
