// moorsim: the elastic catenary of one line in its vertical plane (MAP's line model).
//
// Plane coordinates: end A at the origin, the horizontal axis from A toward B, the vertical axis
// up. End B is at (horizontal_span, vertical_span). The line has submerged weight w per unit length
// (negative when buoyant), axial stiffness EA, unstretched length L, and may rest on a flat seabed
// with Coulomb friction coefficient CB.
//
// The unknowns are the horizontal and vertical components (H, V) of the tension at end B; the
// equations are the elastic catenary equations of docs/theory.md (fully suspended, seabed contact
// with friction, U shape), solved by a safeguarded Newton iteration with the analytic 2x2 Jacobian.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace moorsim {

/// Input of the single-line problem. All lengths in m, forces in N.
struct CatenaryProblem {
  double horizontal_span = 0.0;     ///< XF >= 0: horizontal distance from end A to end B
  double vertical_span = 0.0;       ///< ZF: height of end B above end A (negative when B is lower)
  double unstretched_length = 0.0;  ///< L > 0
  double axial_stiffness = 0.0;     ///< EA > 0
  double weight_per_length = 0.0;  ///< w: submerged weight per unit length, N/m (negative: buoyant)
  double seabed_friction = 0.0;    ///< CB >= 0
  /// Height of end A above the seabed (>= 0; 0 means A rests on the seabed). Infinity: no seabed
  /// for this line.
  double seabed_clearance = std::numeric_limits<double>::infinity();
  bool linear_spring = false;  ///< weightless, tension-only straight spring instead of a catenary
  /// Slope of the seabed along the line's horizontal direction from A toward B, rad: its rise
  /// toward B
  /// (|slope| < pi/2; a plane, so the same at both ends). Used when the lower end rests on the
  /// seabed: the grounded length then lies along the slope (docs/theory.md). The U shape is solved
  /// on a flat seabed only.
  double seabed_slope = 0.0;
  /// True when end B is below end A: the flat-seabed results then refer to B as the lower end.
  bool lower_end_is_b() const { return vertical_span < 0.0; }
};

/// Shape of the solved line.
enum class CatenaryProfileKind {
  Suspended,      ///< no seabed contact
  SeabedContact,  ///< the lower end rests on the seabed with a length of line on it
  UShape,    ///< both ends above the seabed, the middle resting on it (frictionless: the grounded
             ///< part carries the same horizontal tension H as both hanging parts)
  Straight,  ///< linear spring (or weightless line), taut
  Slack,     ///< linear spring whose unstretched length exceeds the span: no tension
};

/// Outcome of an iterative solve (single line or network).
enum class SolverStatus {
  Converged,      ///< the residual is below the tolerance
  MaxIterations,  ///< the iteration limit was reached; the last iterate is returned
  NoDescent,      ///< the line search found no decrease of the residual
  InvalidInput,   ///< the problem violates a precondition (message says which)
};

/// Text name of a status ("converged", ...).
const char* to_string(SolverStatus status);

/// The summary every solve returns (Ceres style): how it ended, the iterations it took, the
/// residual it reached (in the measure each solve names) and, unless it converged, why.
/// StaticsSummary, LumpedMassStaticsSummary, PlatformSummary, InitialConditionSummary and
/// CatenarySolution are this shape with their own additions.
struct SolverSummary {
  SolverStatus status = SolverStatus::InvalidInput;
  int iterations = 0;     ///< Newton iterations (or the solve's own count, which it names)
  double residual = 0.0;  ///< where the solve stopped, in the units it names
  std::string message;    ///< empty on success; else what failed
  bool converged() const { return status == SolverStatus::Converged; }
};
/// Text name of a profile kind ("suspended", ...).
const char* to_string(CatenaryProfileKind kind);

/// Solver settings.
struct CatenaryOptions {
  /// Convergence: |span residual| <= tolerance * max(L, XF, |ZF|). Where round-off stops the
  /// iteration short of this, it is still converged when within 1000 * tolerance (the reported
  /// residual says how far it got).
  double tolerance = 1e-15;
  int max_iterations = 100;  ///< Newton iterations at most
  /// Throws InputError naming the violated constraint.
  void validate() const;
};

/// Result of solve_catenary: its summary (residual: max |span error|, m) and the solution. Forces
/// are in plane coordinates (horizontal toward B, vertical up).
struct CatenarySolution : SolverSummary {
  CatenaryProfileKind kind = CatenaryProfileKind::Suspended;

  double horizontal_tension = 0.0;  ///< H >= 0: horizontal tension component at end B
  double vertical_tension =
      0.0;  ///< V: vertical tension component at end B (positive: the line pulls B down)
  Eigen::Vector2d force_on_a = Eigen::Vector2d::Zero();  ///< force of the line on end A (fAH, fAV)
  Eigen::Vector2d force_on_b =
      Eigen::Vector2d::Zero();  ///< force of the line on end B (fBH, fBV) = (-H, -V)
  double seabed_length =
      0.0;  ///< unstretched length resting on the seabed, m (sum of both sides for a U shape)

  /// Derivatives of force_on_b with respect to (XF, height of A, height of B), N/m. Moving both
  /// ends up together matters only where the seabed is involved (a U shape); otherwise d/d(height
  /// of A) = -d/d(height of B).
  Eigen::Matrix<double, 2, 3> stiffness_b = Eigen::Matrix<double, 2, 3>::Zero();
  /// Derivatives of force_on_a with respect to (XF, height of A, height of B), N/m.
  Eigen::Matrix<double, 2, 3> stiffness_a = Eigen::Matrix<double, 2, 3>::Zero();
  /// The solver's own unknowns (tensions of the oriented problem); pass them back as `initial` to
  /// warm-start a nearby problem.
  Eigen::Vector3d unknowns = Eigen::Vector3d::Zero();

  double tension_a() const { return force_on_a.norm(); }
  double tension_b() const { return force_on_b.norm(); }
};

/// Solves one line. `initial` (the `unknowns` of an earlier solution), when given, warm-starts the
/// iteration; otherwise the analytic initial guess of docs/theory.md is used. Never throws: an
/// invalid problem is reported with status InvalidInput and a message.
CatenarySolution solve_catenary(const CatenaryProblem& problem, const CatenaryOptions& options = {},
                                const Eigen::Vector3d* initial = nullptr);

/// One sample of a line profile.
struct CatenaryProfileSample {
  double arc_length = 0.0;  ///< unstretched distance from end A, m
  double horizontal = 0.0;  ///< plane coordinate from A toward B, m
  double vertical = 0.0;    ///< height above A, m
  double tension = 0.0;     ///< effective tension magnitude, N
};

/// Samples the solved line at `samples` >= 2 points evenly spaced in unstretched arc length from A
/// to B.
std::vector<CatenaryProfileSample> catenary_profile(const CatenaryProblem& problem,
                                                    const CatenarySolution& solution, int samples);

}  // namespace moorsim
