/* moorsim's drop-in for MoorDyn v2's C API (library libmoorsim_moordyn; reference and the status
 * of every function: docs/migration.md).
 *
 * The declarations are MoorDyn's (names, argument types, array layouts, return codes), so that a
 * program written for MoorDyn compiles and links unchanged; the text is moorsim's own. Behaviour:
 * - Every int function returns MOORDYN_SUCCESS (0) or a negative MoorDyn error code; a NULL
 *   handle or pointer, or an index out of range, gives MOORDYN_INVALID_VALUE. Nothing crashes,
 *   throws, aborts or exits. The message of the last failure on the calling thread is
 *   moorsim_moordyn_last_error() (a moorsim extension); it is also written to the terminal and the
 *   log file at the levels set by MoorDyn_SetVerbosity and MoorDyn_SetLogFile (silent by default).
 * - Functions of features moorsim does not offer (yet) return MOORDYN_NON_IMPLEMENTED with a
 *   message naming the function.
 * - Lines, points, rods and bodies are numbered from 1 in deck order, as in MoorDyn; line nodes
 *   from 0 (end A) to N (end B).
 * - Coupled degrees of freedom, MoorDyn's order: the coupled bodies (x, y, z of the reference
 *   point and MoorDyn's angles a, b, c of R = Rx(a) Ry(b) Rz(c), rad; 3 for a pinned body), then
 *   the coupled rods (end A and the angles of the rod's turn from its deck direction; 3 for a
 *   pinned one), then the coupled points (x, y, z), each group in deck order. In xd the rates:
 *   velocity, then the angular velocity (world frame, rad/s). MoorDyn_Step writes into f the
 *   same layout: force, then the moment about the reference point (a rod's end A); 3 for a pinned
 *   object or a point. */
#ifndef MOORSIM_MOORDYN2_H
#define MOORSIM_MOORDYN2_H

#include <stddef.h>
#include <stdint.h>

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Handles --------------------------------------------------------------------------------- */

typedef struct moorsim_moordyn_system* MoorDyn;
typedef struct moorsim_moordyn_line* MoorDynLine;
typedef struct moorsim_moordyn_point* MoorDynPoint;
typedef struct moorsim_moordyn_rod* MoorDynRod;
typedef struct moorsim_moordyn_body* MoorDynBody;
typedef struct moorsim_moordyn_waves* MoorDynWaves;
typedef struct moorsim_moordyn_seafloor* MoorDynSeafloor;

/* ---- The system ------------------------------------------------------------------------------ */

/** Reads a MoorDyn deck (NULL or "": "Mooring/lines.txt"). NULL when it cannot be read. */
MOORSIM_MOORDYN_API MoorDyn MoorDyn_Create(const char* infilename);

/** The number of coupled degrees of freedom, the size of the x, xd and f arrays. */
MOORSIM_MOORDYN_API int MoorDyn_NCoupledDOF(MoorDyn system, unsigned int* n);

/** Terminal message level (MOORDYN_*_LEVEL or MOORDYN_NO_OUTPUT, the default). */
MOORSIM_MOORDYN_API int MoorDyn_SetVerbosity(MoorDyn system, int verbosity);
/** Log file (truncated) and its message level (MOORDYN_MSG_LEVEL once a file is set). */
MOORSIM_MOORDYN_API int MoorDyn_SetLogFile(MoorDyn system, const char* log_path);
MOORSIM_MOORDYN_API int MoorDyn_SetLogLevel(MoorDyn system, int verbosity);
/** Writes a message at a level to the terminal and log file when their levels let it through. */
MOORSIM_MOORDYN_API int MoorDyn_Log(MoorDyn system, int level, const char* msg);

/** Initial condition from the coupled positions x and velocities xd (NULL without coupled DOFs):
 * the deck's initial-condition method (dynamic relaxation for TmaxIC > 0). Writes the first row of
 * the output file <deck folder>/<deck name without extension>.out. */
MOORSIM_MOORDYN_API int MoorDyn_Init(MoorDyn system, const double* x, const double* xd);
/** The same without the initial condition, before MoorDyn_Load or MoorDyn_Deserialize (a step
 * without them starts from the lines' catenary shapes). */
MOORSIM_MOORDYN_API int MoorDyn_Init_NoIC(MoorDyn system, const double* x, const double* xd);

/** Advances from *t by *dt with the coupled objects at x, moving at xd (their position and angles
 * at *t + *dt are x + xd *dt), writes the loads on the coupled objects at the new time into f
 * (optional) and sets *t to the new time. *dt = 0 writes the loads without stepping. */
MOORSIM_MOORDYN_API int MoorDyn_Step(MoorDyn system, const double* x, const double* xd, double* f,
                                     double* t, double* dt);

/** Releases the system (its line and point handles become invalid). NULL is accepted. */
MOORSIM_MOORDYN_API int MoorDyn_Close(MoorDyn system);

/* ---- Waves and seafloor (not in moorsim: NULL and MOORDYN_NON_IMPLEMENTED) ------------------- */
/* moorsim computes the deck's sea state at the nodes inside its force evaluation and takes no
 * external kinematics; ExternalWaveKinInit and ExternalWaveKinGetN write 0. */

MOORSIM_MOORDYN_API MoorDynWaves MoorDyn_GetWaves(MoorDyn system);
MOORSIM_MOORDYN_API MoorDynSeafloor MoorDyn_GetSeafloor(MoorDyn system);
MOORSIM_MOORDYN_API int MoorDyn_ExternalWaveKinInit(MoorDyn system, unsigned int* n);
MOORSIM_MOORDYN_API int MoorDyn_ExternalWaveKinGetN(MoorDyn system, unsigned int* n);
MOORSIM_MOORDYN_API int MoorDyn_ExternalWaveKinGetCoordinates(MoorDyn system, double* r);
MOORSIM_MOORDYN_API int MoorDyn_ExternalWaveKinSet(MoorDyn system, const double* U,
                                                   const double* Ud, double t);
MOORSIM_MOORDYN_API int MoorDyn_GetWaveKinCoordinates(MoorDyn system, double* r);
MOORSIM_MOORDYN_API int MoorDyn_SetWaveKin(MoorDyn system, const double* U, const double* Ud,
                                           double t);

/* ---- Objects --------------------------------------------------------------------------------- */

MOORSIM_MOORDYN_API int MoorDyn_GetNumberBodies(MoorDyn system, unsigned int* n);
MOORSIM_MOORDYN_API MoorDynBody MoorDyn_GetBody(MoorDyn system, unsigned int b);
MOORSIM_MOORDYN_API int MoorDyn_GetNumberRods(MoorDyn system, unsigned int* n);
MOORSIM_MOORDYN_API MoorDynRod MoorDyn_GetRod(MoorDyn system, unsigned int r);
MOORSIM_MOORDYN_API int MoorDyn_GetNumberPoints(MoorDyn system, unsigned int* n);
MOORSIM_MOORDYN_API MoorDynPoint MoorDyn_GetPoint(MoorDyn system, unsigned int c);
MOORSIM_MOORDYN_API int MoorDyn_GetNumberLines(MoorDyn system, unsigned int* n);
MOORSIM_MOORDYN_API MoorDynLine MoorDyn_GetLine(MoorDyn system, unsigned int l);

/** FAST's tension outputs of the first *numLines lines: the horizontal and vertical magnitudes of
 * the net force on the fairlead (end B) and anchor (end A) nodes, N. */
MOORSIM_MOORDYN_API int MoorDyn_GetFASTtens(MoorDyn system, const int* numLines, float FairHTen[],
                                            float FairVTen[], float AnchHTen[], float AnchVTen[]);

/** The mooring step dtM (set: as MoorDyn_SetDt, applies from the next MoorDyn_Init). */
MOORSIM_MOORDYN_API int MoorDyn_GetDt(MoorDyn system, double* dt);
MOORSIM_MOORDYN_API int MoorDyn_SetDt(MoorDyn system, double dt);
MOORSIM_MOORDYN_API int MoorDyn_GetCFL(MoorDyn system, double* cfl);
MOORSIM_MOORDYN_API int MoorDyn_SetCFL(MoorDyn system, double cfl);
/** The time scheme's name; name and name_len optional (name_len: bytes with the NUL). */
MOORSIM_MOORDYN_API int MoorDyn_GetTimeScheme(MoorDyn system, char* name, size_t* name_len);
MOORSIM_MOORDYN_API int MoorDyn_SetTimeScheme(MoorDyn system, const char* name);

/** The state as 64-bit words: a first call with data NULL gives *size (bytes), a second fills
 * data. MoorDyn_Deserialize restores it into a system of the same deck. */
MOORSIM_MOORDYN_API int MoorDyn_Serialize(MoorDyn system, size_t* size, uint64_t* data);
MOORSIM_MOORDYN_API int MoorDyn_Deserialize(MoorDyn system, const uint64_t* data);
/** The state through a file (moorsim's checkpoint format). */
MOORSIM_MOORDYN_API int MoorDyn_Save(MoorDyn system, const char* filepath);
MOORSIM_MOORDYN_API int MoorDyn_Load(MoorDyn system, const char* filepath);

/** The lines at the system's time as VTK XML PolyData (.vtp whatever the file's extension; the
 * format of `moorsim run --vtk`: a polyline per line, the node tensions). MoorDyn_SaveLineVTK
 * writes one line, MoorDyn_SaveRodVTK one rod (its nodes' forces), MoorDyn_SavePointVTK a point (a
 * vertex with its net force), MoorDyn_SaveBodyVTK a body (its three unit axes from the reference
 * point). MOORDYN_INVALID_OUTPUT_FILE when the file cannot be written. */
MOORSIM_MOORDYN_API int MoorDyn_SaveVTK(MoorDyn system, const char* filename);
MOORSIM_MOORDYN_API int MoorDyn_DrawWithGL(MoorDyn system);

/* ---- Lines ----------------------------------------------------------------------------------- */

MOORSIM_MOORDYN_API int MoorDyn_GetLineID(MoorDynLine l, int* id);
MOORSIM_MOORDYN_API int MoorDyn_GetLineN(MoorDynLine l, unsigned int* n);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNumberNodes(MoorDynLine l, unsigned int* n);
MOORSIM_MOORDYN_API int MoorDyn_GetLineUnstretchedLength(MoorDynLine l, double* ul);
MOORSIM_MOORDYN_API int MoorDyn_SetLineUnstretchedLength(MoorDynLine l, double ul);
MOORSIM_MOORDYN_API int MoorDyn_SetLineUnstretchedLengthVel(MoorDynLine l, double v);
MOORSIM_MOORDYN_API int MoorDyn_IsLineConstantEA(MoorDynLine l, int* b);
MOORSIM_MOORDYN_API int MoorDyn_GetLineConstantEA(MoorDynLine l, double* EA);
MOORSIM_MOORDYN_API int MoorDyn_SetLineConstantEA(MoorDynLine l, double EA);
MOORSIM_MOORDYN_API int MoorDyn_IsLinePressBend(MoorDynLine l, int* b);
MOORSIM_MOORDYN_API int MoorDyn_SetLinePressBend(MoorDynLine l, int b);
MOORSIM_MOORDYN_API int MoorDyn_SetLinePressInt(MoorDynLine l, const double* p);
/** Node i (0 ... N) kinematics, m and m/s, and net force, N. */
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodePos(MoorDynLine l, unsigned int i, double pos[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeVel(MoorDynLine l, unsigned int i, double vel[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeForce(MoorDynLine l, unsigned int i, double f[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeTen(MoorDynLine l, unsigned int i, double t[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeBendStiff(MoorDynLine l, unsigned int i, double t[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeWeight(MoorDynLine l, unsigned int i, double f[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeDrag(MoorDynLine l, unsigned int i, double f[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeFroudeKrilov(MoorDynLine l, unsigned int i, double f[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeSeabedForce(MoorDynLine l, unsigned int i, double f[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeCurv(MoorDynLine l, unsigned int i, double* c);
MOORSIM_MOORDYN_API int MoorDyn_GetLineNodeM(MoorDynLine l, unsigned int i, double m[3][3]);
/** The tension at end B (FAIRTEN), and the largest node tension, N. */
MOORSIM_MOORDYN_API int MoorDyn_GetLineFairTen(MoorDynLine l, double* t);
MOORSIM_MOORDYN_API int MoorDyn_GetLineMaxTen(MoorDynLine l, double* t);
MOORSIM_MOORDYN_API int MoorDyn_SaveLineVTK(MoorDynLine l, const char* filename);

/* ---- Points ---------------------------------------------------------------------------------- */

/* Point types (MoorDyn_GetPointType) and line ends (MoorDyn_GetPointAttached): MoorDyn's values,
 * named by moorsim (MoorDyn's C headers give them no names; its Python package calls them
 * POINT_TYPE_COUPLED ... and ENDPOINT_A, ENDPOINT_B). */
#define MOORDYN_POINT_COUPLED -1
#define MOORDYN_POINT_FREE 0
#define MOORDYN_POINT_FIXED 1
#define MOORDYN_ENDPOINT_A 0
#define MOORDYN_ENDPOINT_B 1

MOORSIM_MOORDYN_API int MoorDyn_GetPointID(MoorDynPoint point, int* id);
MOORSIM_MOORDYN_API int MoorDyn_GetPointType(MoorDynPoint point, int* t);
MOORSIM_MOORDYN_API int MoorDyn_GetPointPos(MoorDynPoint point, double pos[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetPointVel(MoorDynPoint point, double v[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetPointForce(MoorDynPoint point, double f[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetPointM(MoorDynPoint point, double m[3][3]);
MOORSIM_MOORDYN_API int MoorDyn_GetPointNAttached(MoorDynPoint point, unsigned int* n);
/** The i-th line attached (0-based, in deck order of the lines) and its end there. */
MOORSIM_MOORDYN_API int MoorDyn_GetPointAttached(MoorDynPoint point, unsigned int i, MoorDynLine* l,
                                                 int* e);
MOORSIM_MOORDYN_API int MoorDyn_SavePointVTK(MoorDynPoint point, const char* filename);

/* ---- Rods and bodies ------------------------------------------------------------------------ */

/* Rod and body types (MoorDyn_GetRodType, MoorDyn_GetBodyType): MoorDyn's values, named by moorsim
 * (its Python package calls them ROD_TYPE_COUPLED ..., BODY_TYPE_COUPLED ...). A rod rigidly on a
 * body is FIXED, one pinned to a body PINNED. */
#define MOORDYN_ROD_COUPLED -2
#define MOORDYN_ROD_CPLDPIN -1
#define MOORDYN_ROD_FREE 0
#define MOORDYN_ROD_PINNED 1
#define MOORDYN_ROD_FIXED 2
#define MOORDYN_BODY_COUPLED -1
#define MOORDYN_BODY_FREE 0
#define MOORDYN_BODY_FIXED 1
#define MOORDYN_BODY_CPLDPIN 2

/* Rods: force and moment about end A (N, N m) and the 6x6 mass matrix about it, without the
 * inertial terms; nodes 0 (end A) to N. They need MoorDyn_Init (MOORDYN_INVALID_VALUE before). */

MOORSIM_MOORDYN_API int MoorDyn_GetRodID(MoorDynRod l, int* id);
MOORSIM_MOORDYN_API int MoorDyn_GetRodType(MoorDynRod l, int* t);
MOORSIM_MOORDYN_API int MoorDyn_GetRodForce(MoorDynRod l, double f[6]);
MOORSIM_MOORDYN_API int MoorDyn_GetRodM(MoorDynRod l, double m[6][6]);
MOORSIM_MOORDYN_API int MoorDyn_GetRodN(MoorDynRod l, unsigned int* n);
MOORSIM_MOORDYN_API int MoorDyn_GetRodNumberNodes(MoorDynRod l, unsigned int* n);
MOORSIM_MOORDYN_API int MoorDyn_GetRodNodePos(MoorDynRod l, unsigned int i, double pos[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetRodNodeVel(MoorDynRod l, unsigned int i, double vel[3]);
MOORSIM_MOORDYN_API int MoorDyn_SaveRodVTK(MoorDynRod l, const char* filename);

/* Bodies: the state is x, y, z of the reference point and MoorDyn's angles (see the top), then the
 * velocity and angular velocity (world frame); before MoorDyn_Init the deck pose at rest. The
 * force is the net load about the reference point (N, N m) without the inertial terms, the mass
 * matrix the 6x6 one about it with everything attached; both need MoorDyn_Init. */
MOORSIM_MOORDYN_API int MoorDyn_GetBodyID(MoorDynBody b, int* id);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyType(MoorDynBody b, int* t);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyState(MoorDynBody b, double r[6], double rd[6]);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyPos(MoorDynBody b, double r[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyAngle(MoorDynBody b, double r[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyVel(MoorDynBody b, double rd[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyAngVel(MoorDynBody b, double rd[3]);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyForce(MoorDynBody b, double f[6]);
MOORSIM_MOORDYN_API int MoorDyn_GetBodyM(MoorDynBody b, double m[6][6]);
MOORSIM_MOORDYN_API int MoorDyn_SaveBodyVTK(MoorDynBody b, const char* filename);
MOORSIM_MOORDYN_API int MoorDyn_UseBodyVTK(MoorDynBody b, const char* filename);

/* ---- moorsim extensions ---------------------------------------------------------------------- */

/** The message of the last failed call on this thread ("" after a success). Never NULL. */
MOORSIM_MOORDYN_API const char* moorsim_moordyn_last_error(void);

/** The moorsim handle (moorsim/moorsim.h) of a system, for moorsim's own functions on it (NULL for
 * NULL); it belongs to the system and lives until MoorDyn_Close. */
struct moorsim_system;
MOORSIM_MOORDYN_API struct moorsim_system* moorsim_moordyn_handle(MoorDyn system);

#ifdef __cplusplus
}
#endif

#endif /* MOORSIM_MOORDYN2_H */
