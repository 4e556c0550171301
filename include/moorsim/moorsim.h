/* moorsim: the C API (library libmoorsim_c; reference: docs/api-c.md).
 *
 * Conventions
 * - Opaque handles: a moorsim_system holds one mooring model read from a deck, its quasi-static
 *   solution and one dynamic (lumped-mass) instance. Handles are independent: many may live in one
 *   process, and distinct handles may be used from distinct threads at the same time; one handle
 *   must not be used by two threads at once.
 * - Every function returns a status code (MOORSIM_OK = 0 on success), except moorsim_version,
 *   moorsim_last_error and moorsim_status_string, which cannot fail. On failure
 *   moorsim_last_error() gives the message (per thread); outputs are then left unchanged, and so is
 *   the handle's state. Nothing throws, aborts, exits or prints across this boundary.
 * - Pointer arguments are required unless documented as optional; a NULL one gives
 *   MOORSIM_ERROR_NULL. Indices are 0-based (lines, points, coupled points and channels in deck
 *   order); an index out of range gives MOORSIM_ERROR_INDEX. Line nodes are numbered 0 (end A, the
 *   anchor end) to N (end B, the fairlead end) for a line of N segments. A non-finite number in
 *   any input gives MOORSIM_ERROR_INPUT.
 * - Units and frames are SI and the world frame of the library (z up, still water at z = 0,
 *   seabed at z = -depth); angles in RADIANS (the command-line tool's --offset and the Python
 *   bindings' offsets take degrees; convert with deg * pi / 180). Vectors are passed as
 *   consecutive doubles (x, y, z).
 *   "Coupled points" are the deck's vessel points (MoorDyn's Vessel/Coupled), in deck order;
 *   arrays over them hold 3 doubles per point (9 for rotation matrices, row by row).
 */
#ifndef MOORSIM_MOORSIM_H
#define MOORSIM_MOORSIM_H

#include <stddef.h>

#if defined(_WIN32)
#if defined(MOORSIM_C_BUILDING)
#define MOORSIM_C_API __declspec(dllexport)
#else
#define MOORSIM_C_API __declspec(dllimport)
#endif
#else
#define MOORSIM_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Status codes --------------------------------------------------------------------------- */

/* The one list of status codes: X(name, value, description). It generates the constants below and
 * the table behind moorsim_status_string(). */
#define MOORSIM_STATUS_LIST(X)                                                                   \
  X(MOORSIM_OK, 0, "success")                                                                    \
  X(MOORSIM_ERROR_INPUT, 1, "invalid input (a value, a deck, a file or a call out of order)")    \
  X(MOORSIM_ERROR_SOLVER, 2, "a solver failed (no convergence, or the state became non-finite)") \
  X(MOORSIM_ERROR_NULL, 3, "a required pointer argument is NULL")                                \
  X(MOORSIM_ERROR_INDEX, 4, "an index is out of range")                                          \
  X(MOORSIM_ERROR_INTERNAL, 5, "an internal error (a bug, or out of memory)")

#define MOORSIM_STATUS_ENUM_ENTRY(name, value, description) name = value,
/** Status codes returned by every function. */
enum moorsim_status { MOORSIM_STATUS_LIST(MOORSIM_STATUS_ENUM_ENTRY) };
#undef MOORSIM_STATUS_ENUM_ENTRY

/** Point kinds (moorsim_system_point_kind). */
enum moorsim_point_kind {
  MOORSIM_POINT_FIXED = 0,  /* fixed in the world (anchor) */
  MOORSIM_POINT_VESSEL = 1, /* coupled: moves with the vessel, prescribed by the caller */
  MOORSIM_POINT_FREE = 2    /* solved for (connection, clump weight, buoy) */
};

/** The four Jacobians of a linearization (moorsim_module_jacobian). */
enum moorsim_jacobian { MOORSIM_DXDX = 0, MOORSIM_DXDU = 1, MOORSIM_DYDX = 2, MOORSIM_DYDU = 3 };

/** The operating-point vectors of a linearization (moorsim_module_operating_point). */
enum moorsim_operating_point {
  MOORSIM_OP_X = 0,    /* continuous states x */
  MOORSIM_OP_XDOT = 1, /* their derivative X(x, u) */
  MOORSIM_OP_U = 2,    /* inputs u */
  MOORSIM_OP_Y = 3     /* outputs y */
};

/** An opaque mooring system. */
typedef struct moorsim_system moorsim_system;

/* ---- Library ------------------------------------------------------------------------------- */

/** The library version, "major.minor.patch". */
MOORSIM_C_API const char* moorsim_version(void);

/** The message of the last call made on this thread: empty after a success, otherwise what failed
 * ("moorsim_dynamics_step: coupled point 4: non-finite position or velocity ..."). Valid until the
 * next moorsim call on this thread. Never NULL. */
MOORSIM_C_API const char* moorsim_last_error(void);

/** A description of a status code ("unknown status" for other values). Never NULL. */
MOORSIM_C_API const char* moorsim_status_string(int status);

/* ---- Systems ------------------------------------------------------------------------------- */

/** Reads a deck (MAP or MoorDyn, recognised from its content) into a new handle, stored in *out.
 * `depth`: the water depth in m (> 0), or NaN to take the deck's (MAP decks carry none).
 * Deck errors (MOORSIM_ERROR_INPUT) read "file:line: message". */
MOORSIM_C_API int moorsim_system_create_from_file(const char* path, double depth,
                                                  moorsim_system** out);

/** The same from deck text. `name` (optional, NULL: "<string>") stands for the file in messages;
 * its folder is where a MoorDyn deck's tension-strain files are looked for. */
MOORSIM_C_API int moorsim_system_create_from_string(const char* text, const char* name,
                                                    double depth, moorsim_system** out);

/** Releases a handle. */
MOORSIM_C_API int moorsim_system_destroy(moorsim_system* system);

/** Counts of lines, points (of every kind) and coupled points. */
MOORSIM_C_API int moorsim_system_line_count(const moorsim_system* system, int* count);
MOORSIM_C_API int moorsim_system_point_count(const moorsim_system* system, int* count);
MOORSIM_C_API int moorsim_system_coupled_point_count(const moorsim_system* system, int* count);

/** The point index of coupled point `coupled`. */
MOORSIM_C_API int moorsim_system_coupled_point(const moorsim_system* system, int coupled,
                                               int* point);

/** A line's deck identifier and segment count N (it has N+1 nodes). */
MOORSIM_C_API int moorsim_system_line_id(const moorsim_system* system, int line, int* id);
MOORSIM_C_API int moorsim_system_line_segment_count(const moorsim_system* system, int line,
                                                    int* segments);

/** A line's unstretched length, m. */
MOORSIM_C_API int moorsim_system_line_length(const moorsim_system* system, int line,
                                             double* length);

/** A line's node outputs as its deck gives them (MoorDyn's LineOutputs letters, e.g. "pt"; "" for
 * none), copied NUL-terminated into `buffer` of `capacity` bytes (MOORSIM_ERROR_INPUT when it does
 * not fit). */
MOORSIM_C_API int moorsim_system_line_node_outputs(const moorsim_system* system, int line,
                                                   char* buffer, size_t capacity);

/** The point indices of a line's end A (anchor) and end B (fairlead). */
MOORSIM_C_API int moorsim_system_line_points(const moorsim_system* system, int line, int* point_a,
                                             int* point_b);

/** A point's deck identifier, kind (enum moorsim_point_kind) and deck position in m (world frame
 * for fixed and free points, vessel frame for vessel points). */
MOORSIM_C_API int moorsim_system_point_id(const moorsim_system* system, int point, int* id);
MOORSIM_C_API int moorsim_system_point_kind(const moorsim_system* system, int point, int* kind);
MOORSIM_C_API int moorsim_system_point_position(const moorsim_system* system, int point,
                                                double position[3]);

/** The water depth, m. */
MOORSIM_C_API int moorsim_system_depth(const moorsim_system* system, double* depth);

/* ---- Quasi-static analysis ------------------------------------------------------------------ */

/** Solves the multisegmented quasi-static network for the vessel offset (surge, sway, heave in m;
 * roll, pitch, yaw in RADIANS, not the degrees of `moorsim statics --offset` and Python's offset;
 * R = Rz(yaw) Ry(pitch) Rx(roll)), warm-started from the last solution.
 * MOORSIM_ERROR_SOLVER when it does not converge (the message says why). */
MOORSIM_C_API int moorsim_statics_solve(moorsim_system* system, const double offset[6]);

/** Tension at a line's fairlead (end B) and anchor (end A), N, of the last successful solve. */
MOORSIM_C_API int moorsim_statics_fairlead_tension(const moorsim_system* system, int line,
                                                   double* tension);
MOORSIM_C_API int moorsim_statics_anchor_tension(const moorsim_system* system, int line,
                                                 double* tension);

/** World position of a point, m, in the last successful solve. */
MOORSIM_C_API int moorsim_statics_point_position(const moorsim_system* system, int point,
                                                 double position[3]);

/** The load the lines apply to the vessel, (Fx, Fy, Fz) in N and (Mx, My, Mz) in N m about the
 * vessel reference point where it is. */
MOORSIM_C_API int moorsim_statics_vessel_load(const moorsim_system* system, double load[6]);

/** The 6x6 mooring stiffness about the vessel reference point, row-major: stiffness[6 i + j] =
 * -d(load_i)/d(offset_j) (small rotations about the world axes; free points re-equilibrated). */
MOORSIM_C_API int moorsim_statics_stiffness(const moorsim_system* system, double stiffness[36]);

/* ---- Platform equilibrium ------------------------------------------------------------------- */

/** A floating body carrying the deck's vessel points (moorsim_platform_solve). Positions in m in
 * the body frame about its reference point (the vessel-frame origin). Hydrostatics: the waterplane
 * (the buoyancy rho g V at the turning centre of buoyancy; waterplane_first_moments (Sx, Sy) =
 * integrals of x, y, waterplane_moments (Ixx, Iyy, Ixy) = integrals of y^2, x^2, x y), or, when
 * `hydrostatic_stiffness` is not NULL, that 6x6 matrix row by row (WAMIT's convention, rho g V z_B
 * included, the weight not; the waterplane fields must then be 0). docs/theory.md, "Platform
 * equilibrium". Zero-initialise it ({0}) and set what the body has. */
typedef struct moorsim_body {
  double mass;                         /**< kg (>= 0) */
  double center_of_gravity[3];         /**< m */
  double volume;                       /**< displaced volume, m^3 (>= 0) */
  double center_of_buoyancy[3];        /**< m */
  double waterplane_area;              /**< m^2 */
  double waterplane_first_moments[2];  /**< Sx, Sy, m^3 */
  double waterplane_moments[3];        /**< Ixx, Iyy, Ixy, m^4 */
  const double* hydrostatic_stiffness; /**< optional: 36 doubles, row-major; NULL: the waterplane */
} moorsim_body;

/** Finds the equilibrium pose of `body` under the steady external `load` (FX, FY, FZ in N; MX, MY,
 * MZ in N m about the reference point, constant in the world; NULL: none): Newton on the 6
 * balance equations with the analytic stiffness of the lines, gravity and hydrostatics. Writes the
 * offset (surge, sway, heave in m; roll, pitch, yaw in RADIANS) and makes it the handle's
 * quasi-static solution (the moorsim_statics_* getters then read the lines there).
 * MOORSIM_ERROR_INPUT for a bad body or load, or a body with no restoring stiffness in a degree of
 * freedom (the message names it); MOORSIM_ERROR_SOLVER when it does not converge. */
MOORSIM_C_API int moorsim_platform_solve(moorsim_system* system, const moorsim_body* body,
                                         const double load[6], double offset[6]);

/** The system's 6x6 stiffness at the last successful moorsim_platform_solve, row-major: the
 * lines', gravity's and the hydrostatics' (stiffness[6 i + j] = -d(load_i)/d(offset_j), small
 * rotations about world axes). MOORSIM_ERROR_INPUT before a platform solve, or after a later
 * moorsim_statics_solve. */
MOORSIM_C_API int moorsim_platform_stiffness(const moorsim_system* system, double stiffness[36]);

/* ---- Dynamic analysis ----------------------------------------------------------------------- */

/** Initialises the lumped-mass model at time t0 with coupling step dt_coupling (s, > 0; a step may
 * use another): the lines on their catenary shapes, then dynamic relaxation with the coupled points
 * held when the deck's options ask for it (MoorDyn's TmaxIC, CdScaleIC, threshIC). `positions`
 * (optional, NULL: the deck positions) and `velocities` (optional, NULL: zero) hold 3 doubles per
 * coupled point. Replaces any earlier dynamic state of the handle. */
MOORSIM_C_API int moorsim_dynamics_init(moorsim_system* system, double t0, double dt_coupling,
                                        const double* positions, const double* velocities);

/** Overrides one of the deck's dynamics options, by its MoorDyn name (case-insensitive): "dtM"
 * (mooring step, s; 0: automatic steps), "TmaxIC" (s of dynamic relaxation at most; 0: none),
 * "dtIC" (s between its convergence checks), "CdScaleIC" (its drag factor) or "threshIC" (its
 * convergence threshold). MOORSIM_ERROR_INPUT for another name or a value out of range (the handle
 * is then unchanged). The options apply from the next moorsim_dynamics_init: any dynamic state of
 * the handle is discarded. */
MOORSIM_C_API int moorsim_dynamics_set_option(moorsim_system* system, const char* name,
                                              double value);

/** The value of a dynamics option of the handle (the deck's, or the last
 * moorsim_dynamics_set_option), by its MoorDyn name (case-insensitive): "dtM" (0 for automatic
 * steps), "TmaxIC", "dtIC", "CdScaleIC", "threshIC" or "dtOut" (s between output rows; 0: every
 * coupling step). MOORSIM_ERROR_INPUT for another name. */
MOORSIM_C_API int moorsim_dynamics_get_option(const moorsim_system* system, const char* name,
                                              double* value);

/** Relaxation summary of the last init: whether it ran, converged, and the simulated time in s. */
MOORSIM_C_API int moorsim_dynamics_relaxation(const moorsim_system* system, int* relaxed,
                                              int* converged, double* simulated_time);

/** Advances from t to t + dt with the coupled points moving linearly from their last given
 * kinematics to `positions` and `velocities` (3 doubles per coupled point, at t + dt; NULL allowed
 * only without coupled points), and writes the forces of the mooring on the coupled points at
 * t + dt (3 per point; `forces` optional). t must be the handle's time (moorsim_dynamics_time,
 * within 1e-6 dt). MOORSIM_ERROR_SOLVER (the state unchanged) when the state becomes non-finite
 * (the message names the line, the node and the largest stable step). */
MOORSIM_C_API int moorsim_dynamics_step(moorsim_system* system, double t, double dt,
                                        const double* positions, const double* velocities,
                                        double* forces);

/** The force evaluations made for the handle's dynamics since moorsim_dynamics_init (or the last
 * checkpoint restore): its catenary start and relaxation, every stage of its steps and their
 * outputs, and those of trial calls (moorsim_module_calc_output at other inputs, linearization).
 * A step of an explicit scheme costs its stages alone (RK2: 2 per mooring step): its outputs are
 * its last stage's end evaluation, which is also the next step's first stage. */
MOORSIM_C_API int moorsim_dynamics_force_evaluations(const moorsim_system* system,
                                                     long long* count);

/** The handle's time, s, and the number of continuous states. */
MOORSIM_C_API int moorsim_dynamics_time(const moorsim_system* system, double* t);
MOORSIM_C_API int moorsim_dynamics_state_size(const moorsim_system* system, int* size);

/** The forces of the mooring on the coupled points at the handle's time (3 per point), N. */
MOORSIM_C_API int moorsim_dynamics_coupled_forces(const moorsim_system* system, double* forces);

/** The moments of the mooring on the coupled points at the handle's time (3 per point), N m, world
 * frame: the bending moments of the line ends clamped there (zero for pinned ends and for lines
 * without bending stiffness). */
MOORSIM_C_API int moorsim_dynamics_coupled_moments(const moorsim_system* system, double* moments);

/** Node kinematics at the handle's time: position in m, velocity in m/s. */
MOORSIM_C_API int moorsim_dynamics_node_position(const moorsim_system* system, int line, int node,
                                                 double position[3]);
MOORSIM_C_API int moorsim_dynamics_node_velocity(const moorsim_system* system, int line, int node,
                                                 double velocity[3]);

/** The bending moment vector at a node, N m, world frame: EI times the curvature vector of the
 * spline through the line's nodes (zero for a line without bending stiffness). Node 0 gives the
 * root moment (the paper's eq. 33); at a clamped end node the moment the end holds. */
MOORSIM_C_API int moorsim_dynamics_node_moment(const moorsim_system* system, int line, int node,
                                               double moment[3]);

/** Tension at a node, N, with MoorDyn's conventions: at an end node the magnitude of its net force,
 * at an interior node the magnitude of the mean of the two segments' (tension + damping) vectors.
 * The fairlead tension is node N's (MoorDyn's FAIRTEN), the anchor tension node 0's. */
MOORSIM_C_API int moorsim_dynamics_node_tension(const moorsim_system* system, int line, int node,
                                                double* tension);
MOORSIM_C_API int moorsim_dynamics_fairlead_tension(const moorsim_system* system, int line,
                                                    double* tension);
MOORSIM_C_API int moorsim_dynamics_anchor_tension(const moorsim_system* system, int line,
                                                  double* tension);

/** Net force on a point (the attached line ends plus its own loads), N, and its world position, m.
 */
MOORSIM_C_API int moorsim_dynamics_point_force(const moorsim_system* system, int point,
                                               double force[3]);
MOORSIM_C_API int moorsim_dynamics_point_position(const moorsim_system* system, int point,
                                                  double position[3]);

/** The velocity of a point at the handle's time, m/s (world frame). */
MOORSIM_C_API int moorsim_dynamics_point_velocity(const moorsim_system* system, int point,
                                                  double velocity[3]);

/** The net force on a line node at the handle's time, N (world frame): at an end node the force
 * whose magnitude is its tension (moorsim_dynamics_node_tension). */
MOORSIM_C_API int moorsim_dynamics_node_force(const moorsim_system* system, int line, int node,
                                              double force[3]);

/** External loads on a line's N+1 nodes (3 doubles per node, N; e.g. from a hydrodynamics code),
 * applied from now on in every step and output until changed; NULL removes them. */
MOORSIM_C_API int moorsim_dynamics_set_node_loads(moorsim_system* system, int line,
                                                  const double* loads);

/** The vessel's orientation at each coupled point, which turns the line ends clamped there (a
 * clamped end's direction, the deck's LINE ENDS DirX DirY DirZ, is in the vessel frame at a vessel
 * point). `rotations` holds 9 doubles per coupled point: the vessel-to-world rotation matrix R row
 * by row (R00 R01 R02 R10 ... R22), so that a vessel-frame direction d points along R d in the
 * world frame. For a rigid vessel at roll, pitch, yaw it is R = Rz(yaw) Ry(pitch) Rx(roll), the
 * same at every point. NULL clears it: no rotation, the deck directions as given (the default).
 * It does not move the points: their positions stay those given to the steps.
 *
 * Every R must be finite, orthonormal within 1e-6 (max_ij |(R^T R - I)_ij|) and have determinant
 * +1 (not a reflection); otherwise MOORSIM_ERROR_INPUT with a message naming the argument and the
 * coupled point, and nothing changes.
 *
 * The orientations are held until changed: they apply at the handle's time (its outputs and
 * getters are re-evaluated, as by moorsim_dynamics_set_node_loads) and in every later
 * moorsim_dynamics_step and moorsim_module_update_states (inside a step held constant) and
 * moorsim_module_calc_output. Set before moorsim_dynamics_init, they are the initial orientation
 * (the relaxation uses it). Checkpoints save them and a restore sets the checkpoint's;
 * moorsim_module_end clears them. Without coupled points `rotations` is not read. */
MOORSIM_C_API int moorsim_dynamics_set_orientations(moorsim_system* system,
                                                    const double* rotations);

/** The orientations in effect (9 doubles per coupled point, row by row; the identity when none
 * are set). */
MOORSIM_C_API int moorsim_dynamics_orientations(const moorsim_system* system, double* rotations);

/* ---- Bodies and rods ------------------------------------------------------------------------ */

/** Body kinds (moorsim_system_body_kind): MoorDyn v2's BODIES attachment. */
enum moorsim_body_kind {
  MOORSIM_BODY_FIXED = 0,   /* held at its deck pose */
  MOORSIM_BODY_FREE = 1,    /* 6-DOF dynamics */
  MOORSIM_BODY_COUPLED = 2, /* 6-DOF motion prescribed by the caller */
  MOORSIM_BODY_PINNED = 3   /* translation prescribed by the caller, rotation free */
};

/** Rod kinds (moorsim_system_rod_kind): MoorDyn v2's RODS attachment. */
enum moorsim_rod_kind {
  MOORSIM_ROD_FIXED = 0,          /* held where the deck puts it */
  MOORSIM_ROD_FREE = 1,           /* 6-DOF dynamics */
  MOORSIM_ROD_PINNED = 2,         /* end A held, direction free */
  MOORSIM_ROD_COUPLED = 3,        /* 6-DOF motion prescribed by the caller */
  MOORSIM_ROD_COUPLED_PINNED = 4, /* end A prescribed by the caller, direction free */
  MOORSIM_ROD_BODY = 5,           /* rigidly attached to a body */
  MOORSIM_ROD_BODY_PINNED = 6     /* end A attached to a body, direction free */
};

/** Counts of the deck's bodies and rods (in deck order, numbered from 0 here). */
MOORSIM_C_API int moorsim_system_body_count(const moorsim_system* system, int* count);
MOORSIM_C_API int moorsim_system_rod_count(const moorsim_system* system, int* count);

/** A body's deck identifier, kind (enum moorsim_body_kind) and deck pose: its reference point in m
 * and its body-to-world rotation matrix row by row (9 doubles; optional, NULL: not written). */
MOORSIM_C_API int moorsim_system_body_id(const moorsim_system* system, int body, int* id);
MOORSIM_C_API int moorsim_system_body_kind(const moorsim_system* system, int body, int* kind);
MOORSIM_C_API int moorsim_system_body_pose(const moorsim_system* system, int body,
                                           double position[3], double* rotation);

/** A rod's deck identifier, kind (enum moorsim_rod_kind) and segment count N (N+1 nodes, node 0 at
 * end A). */
MOORSIM_C_API int moorsim_system_rod_id(const moorsim_system* system, int rod, int* id);
MOORSIM_C_API int moorsim_system_rod_kind(const moorsim_system* system, int rod, int* kind);
MOORSIM_C_API int moorsim_system_rod_segment_count(const moorsim_system* system, int rod,
                                                   int* segments);

/** A body at the handle's time (world frame): its reference point, m, and rotation row by row
 * (optional); its velocity, m/s, and angular velocity, rad/s (either optional). */
MOORSIM_C_API int moorsim_dynamics_body_pose(const moorsim_system* system, int body,
                                             double position[3], double* rotation);
MOORSIM_C_API int moorsim_dynamics_body_velocity(const moorsim_system* system, int body,
                                                 double* velocity, double* angular_velocity);

/** The net load on a body about its reference point without the inertial terms (weight,
 * buoyancy, drag, external loads and everything attached): Fx, Fy, Fz in N, Mx, My, Mz in N m. */
MOORSIM_C_API int moorsim_dynamics_body_load(const moorsim_system* system, int body,
                                             double load[6]);

/** A body's 6x6 mass matrix about its reference point, row by row (translation, rotation; world
 * frame; kg, kg m, kg m^2): its mass, inertia and added mass with everything attached, as its
 * dynamics uses it. */
MOORSIM_C_API int moorsim_dynamics_body_mass(const moorsim_system* system, int body,
                                             double mass[36]);

/** Rod node kinematics at the handle's time: position in m, velocity in m/s. */
MOORSIM_C_API int moorsim_dynamics_rod_node_position(const moorsim_system* system, int rod,
                                                     int node, double position[3]);
MOORSIM_C_API int moorsim_dynamics_rod_node_velocity(const moorsim_system* system, int rod,
                                                     int node, double velocity[3]);

/** The net load on a rod about its end A without the inertial terms (its nodes' loads, the lines
 * on its ends, the end moments): Fx, Fy, Fz in N, Mx, My, Mz in N m; and its 6x6 mass matrix about
 * end A, row by row. */
MOORSIM_C_API int moorsim_dynamics_rod_load(const moorsim_system* system, int rod, double load[6]);
MOORSIM_C_API int moorsim_dynamics_rod_mass(const moorsim_system* system, int rod, double mass[36]);

/** The (tension + damping) of segment `segment` (0 ... N-1, from node segment to node segment + 1)
 * of a line, N: positive in tension. */
MOORSIM_C_API int moorsim_dynamics_segment_tension(const moorsim_system* system, int line,
                                                   int segment, double* tension);

/* ---- VTK snapshots -------------------------------------------------------------------------- */

/** Writes the lines at the handle's time as a VTK XML PolyData file (.vtp, the format of `moorsim
 * run --vtk`): one polyline per line through its nodes (m) with the node tensions of
 * moorsim_dynamics_node_tension as the point data "tension" (N) and "line_id". `line`: -1 for every
 * line, else that line alone. MOORSIM_ERROR_INPUT when the file cannot be written. */
MOORSIM_C_API int moorsim_dynamics_save_vtk(const moorsim_system* system, const char* path,
                                            int line);

/** The same for a rod: one polyline through its nodes with its nodes' net forces as "force" (N)
 * and its deck identifier as "line_id". */
MOORSIM_C_API int moorsim_dynamics_save_rod_vtk(const moorsim_system* system, const char* path,
                                                int rod);

/* ---- Coupled and pinned bodies and rods ----------------------------------------------------- */

/** The coupled and pinned bodies (BODIES Coupled, CoupledPinned) and coupled and coupled-pinned
 * rods (RODS Coupled, CoupledPinned) of the deck: the bodies in deck order, then the rods. Object
 * k of moorsim_dynamics_set_body_motion and moorsim_dynamics_body_loads is the k-th of them. */
MOORSIM_C_API int moorsim_system_coupled_body_count(const moorsim_system* system, int* count);

/** What coupled object k is: *is_rod 0 (a body) or 1 (a rod), its deck id, and *pinned 1 when only
 * its translation is prescribed (its rotation is a state). Each output may be NULL. */
MOORSIM_C_API int moorsim_system_coupled_body(const moorsim_system* system, int object, int* is_rod,
                                              int* id, int* pinned);

/** The prescribed motion of coupled object k (docs/theory.md, Section 16): `position` (m; a
 * body's reference point, a rod's end A), `rotation` (9 doubles, row by row; a body's body-to-world
 * rotation, a rod's turn from its deck direction; NULL: the deck's attitude), `velocity` (m/s),
 * `angular_velocity` (rad/s) and `acceleration` (m/s^2, the pin's: it drives a pinned object's
 * rotation), world frame; the last three may be NULL (zero). A pinned object uses the position,
 * velocity and acceleration only. Set before moorsim_dynamics_init: the initial motion (default:
 * the deck's poses at rest). Set after it: the motion at the end of the next step, to which the
 * step moves from the last (positions, velocities and acceleration linearly, the rotation at a
 * constant rate), held for the later steps until changed; moorsim_module_update_states and
 * moorsim_module_calc_output use it as the objects' input at every given time. Not a rotation
 * matrix (as in moorsim_dynamics_set_orientations) or not finite: MOORSIM_ERROR_INPUT, nothing
 * changes. moorsim_module_end clears it; checkpoints save the motion at their time. */
MOORSIM_C_API int moorsim_dynamics_set_body_motion(
    moorsim_system* system, int object, const double position[3], const double rotation[9],
    const double velocity[3], const double angular_velocity[3], const double acceleration[3]);

/** The load of each coupled object on what moves it at the handle's time (6 doubles per object:
 * force in N, then moment about its reference point, a rod's end A, in N m; world frame): its
 * weight, buoyancy, drag, external loads and everything attached, without the inertia of the
 * prescribed motion (a pinned object's: the pin's force, with its free rotation's inertia, and no
 * moment). */
MOORSIM_C_API int moorsim_dynamics_body_loads(const moorsim_system* system, double* loads);

/* ---- Output channels ------------------------------------------------------------------------ */

/** The deck's output channels (MoorDyn OUTPUTS), or FAIRTEN<id> and ANCHTEN<id> of every line when
 * it lists none. */
MOORSIM_C_API int moorsim_channel_count(const moorsim_system* system, int* count);

/** Copies a channel's name, NUL-terminated, into `buffer` of `capacity` bytes (MOORSIM_ERROR_INPUT
 * when it does not fit). */
MOORSIM_C_API int moorsim_channel_name(const moorsim_system* system, int channel, char* buffer,
                                       size_t capacity);

/** Copies a channel's unit ("(N)", "(m)", ...) the same way. */
MOORSIM_C_API int moorsim_channel_unit(const moorsim_system* system, int channel, char* buffer,
                                       size_t capacity);

/** A channel's value at the handle's time (after moorsim_dynamics_init). */
MOORSIM_C_API int moorsim_channel_value(const moorsim_system* system, int channel, double* value);

/* ---- Module interface (paper Section 4; docs/coupling.md) ------------------------------------ */

/** UpdateStates: advances the handle's states from t (its time) to t + dt_coupling (of init) with
 * the coupled-point kinematics given at `count` >= 1 distinct times (`times`; `positions` and
 * `velocities` hold count x 3 doubles per coupled point, input after input), interpolated or
 * extrapolated linearly to t and t + dt_coupling, and the orientations of
 * moorsim_dynamics_set_orientations. The handle's inputs become those at the new time. Save a
 * checkpoint first to be able to redo the step (predictor-corrector). */
MOORSIM_C_API int moorsim_module_update_states(moorsim_system* system, double t, int count,
                                               const double* times, const double* positions,
                                               const double* velocities);

/** CalcOutput with trial inputs: the forces (3 per coupled point, N) and optionally the moments (3
 * per coupled point, N m, world frame: those of the line ends clamped there, zero for pinned ends;
 * NULL allowed) at time t for the handle's states, the given kinematics and the orientations of
 * moorsim_dynamics_set_orientations. Changes nothing in the handle: call it as often as needed. */
MOORSIM_C_API int moorsim_module_calc_output(moorsim_system* system, double t,
                                             const double* positions, const double* velocities,
                                             double* forces, double* moments);

/** Linearizes about the handle's state and inputs by central differences (docs/api-cpp.md gives
 * the layouts of x, u and y and the step; the orientations are held, not inputs of u) and stores
 * the result in the handle; writes the sizes. */
MOORSIM_C_API int moorsim_module_linearize(moorsim_system* system, int* nx, int* nu, int* ny);

/** Copies a Jacobian of the last linearization (enum moorsim_jacobian), row-major, into `matrix`
 * of `capacity` doubles (rows x cols needed). */
MOORSIM_C_API int moorsim_module_jacobian(const moorsim_system* system, int which, double* matrix,
                                          size_t capacity);

/** Copies an operating-point vector of the last linearization (enum moorsim_operating_point). */
MOORSIM_C_API int moorsim_module_operating_point(const moorsim_system* system, int which,
                                                 double* values, size_t capacity);

/** End: releases the dynamic state and the orientations (moorsim_dynamics_init starts again). */
MOORSIM_C_API int moorsim_module_end(moorsim_system* system);

/* ---- Checkpoints ---------------------------------------------------------------------------- */

/** Saves the complete dynamic state (time, inputs with orientations, states; format version, model
 * identity and a checksum) into `buffer` of `capacity` bytes and writes its size to *size. With
 * buffer NULL only the size is written; a capacity too small gives MOORSIM_ERROR_INPUT with *size
 * set. */
MOORSIM_C_API int moorsim_checkpoint_save(const moorsim_system* system, unsigned char* buffer,
                                          size_t capacity, size_t* size);

/** Restores a checkpoint saved from a handle of the same deck (MOORSIM_ERROR_INPUT for another
 * model, a corrupt buffer or another format version). The handle need not have been initialised;
 * a run continued from it is bit-identical to the uninterrupted run. */
MOORSIM_C_API int moorsim_checkpoint_restore(moorsim_system* system, const unsigned char* buffer,
                                             size_t size);

/** The same through a file. */
MOORSIM_C_API int moorsim_checkpoint_save_file(const moorsim_system* system, const char* path);
MOORSIM_C_API int moorsim_checkpoint_restore_file(moorsim_system* system, const char* path);

#ifdef __cplusplus
}
#endif

#endif /* MOORSIM_MOORSIM_H */
