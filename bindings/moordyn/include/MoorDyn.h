/* moorsim's drop-in for MoorDyn's legacy (v1-style) C API: one system per process (reference:
 * docs/migration.md). Lines and points are numbered from 1, nodes from 0 (end A). */
#ifndef MOORSIM_MOORDYN_H
#define MOORSIM_MOORDYN_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Reads the deck (NULL or "": "Mooring/lines.txt") and computes the initial condition. */
MOORSIM_MOORDYN_API int MoorDynInit(const double x[], const double xd[], const char* infilename);
MOORSIM_MOORDYN_API int MoorDynStep(const double x[], const double xd[], double f[], double* t,
                                    double* dt);
MOORSIM_MOORDYN_API int MoorDynClose(void);

/** External wave kinematics: not in moorsim, which computes the deck's sea state at the nodes
 * itself (0 points; the others do nothing; the message in moorsim_moordyn_last_error). */
MOORSIM_MOORDYN_API int externalWaveKinInit(void);
MOORSIM_MOORDYN_API void getWaveKinCoordinates(double r_out[]);
MOORSIM_MOORDYN_API void setWaveKin(const double U_in[], const double Ud_in[], double t_in);

/** The fairlead tension of line `l` (1-based), N; 0 without a system or for a bad index. */
MOORSIM_MOORDYN_API double GetFairTen(int l);
MOORSIM_MOORDYN_API int GetFASTtens(int* numLines, float FairHTen[], float FairVTen[],
                                    float AnchHTen[], float AnchVTen[]);
MOORSIM_MOORDYN_API int GetPointPos(int l, double pos[3]);
MOORSIM_MOORDYN_API int GetPointForce(int l, double force[3]);
MOORSIM_MOORDYN_API int GetNodePos(int LineNum, int NodeNum, double pos[3]);
/** Writes the output files' row for time t (the steps already do). */
MOORSIM_MOORDYN_API int AllOutput(double t, double dtC);

#ifdef __cplusplus
}
#endif

#endif /* MOORSIM_MOORDYN_H */
