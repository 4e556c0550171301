// moorsim: the mooring model, plain data validated once.
//
// Units and frames (stated once for the whole library):
// - SI units throughout: m, kg, s, N, Pa, rad (the command-line tool takes angles in degrees and
// says so).
// - The world frame is right-handed with z pointing up; the still-water surface is z = 0 and the
// seabed is the plane
//   z = -depth. Gravity acts along -z.
// - Vessel point positions are given in the vessel frame, relative to the vessel reference point; a
// vessel pose is a
//   translation of that point plus rotations about it (see moorsim/statics.hpp for the rotation
//   convention).
// - Forces reported on points are the forces the lines apply to that point (or vessel).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "moorsim/error.hpp"

namespace moorsim {

class SeaState;  // moorsim/waves.hpp

/// A gridded seabed (MoorDyn's SeafloorFile): heights z (m, negative below the surface) at the
/// nodes of a rectangular grid with ascending x and y ticks, interpolated bilinearly and held at
/// the edge values outside it.
struct SeabedGrid {
  std::vector<double> x, y;  ///< grid ticks, m, strictly ascending (at least 2 each)
  std::vector<double> z;     ///< z[i * y.size() + j] is the seabed height at (x[i], y[j]), m

  /// Bilinear height at (x, y), m.
  double height(double px, double py) const;
  /// Gradient (dz/dx, dz/dy) of the bilinear surface at (x, y) (zero along a clamped direction
  /// outside the grid).
  Eigen::Vector2d gradient(double px, double py) const;
};

/// Fluid and seabed environment.
struct Environment {
  double gravity = 9.80665;       ///< gravitational acceleration, m/s^2 (positive)
  double water_density = 1025.0;  ///< kg/m^3
  double depth = 0.0;  ///< water depth, m: the seabed is the plane z = -depth (must be > 0)
  double seabed_stiffness =
      3.0e6;                      ///< seabed contact stiffness per unit area, Pa/m (dynamic model)
  double seabed_damping = 3.0e5;  ///< seabed contact damping per unit area, Pa s/m (dynamic model)
  /// Current: (height z in m, velocity in m/s, world frame) samples with ascending z, interpolated
  /// linearly and held constant beyond the ends. Empty: still water; one sample: a uniform current.
  std::vector<std::pair<double, Eigen::Vector3d>> current;
  /// Seabed slope: the seabed is the plane z = -depth + gx x + gy y (gradient (gx, gy),
  /// dimensionless); zero: flat.
  Eigen::Vector2d seabed_gradient = Eigen::Vector2d::Zero();
  /// Seabed friction of the lumped-mass model: kinetic Coulomb coefficients across and along the
  /// line (MoorDyn's FrictionCoefficient, MU_KT, MU_KA) and the ratio of static to kinetic friction
  /// (StatDynFricScale, MC), >= 1. A grounded node sticks to an anchor through a tangential
  /// spring-damper of the seabed's stiffness and damping until the spring force reaches the static
  /// limit; then it slides with the kinetic force. Zero: no friction.
  double friction_transverse = 0.0;
  double friction_axial = 0.0;
  double friction_static_ratio = 1.0;

  /// A gridded seabed; when set it replaces the plane of depth and seabed_gradient for contact (the
  /// depth stays the water depth of the still-water column, e.g. for the deck's defaults).
  std::shared_ptr<const SeabedGrid> seabed_grid;

  /// Waves (moorsim/waves.hpp): their kinematics add to the current in the drag of every line
  /// node, their accelerations give the nodes' fluid inertia (Froude-Krylov and added mass) and
  /// the free surface follows their elevation. Empty or still: no waves.
  std::shared_ptr<const SeaState> waves;

  /// Height of the seabed below (x, y), m.
  double seabed_height(double x, double y) const {
    if (seabed_grid) return seabed_grid->height(x, y);
    return -depth + seabed_gradient.x() * x + seabed_gradient.y() * y;
  }
  /// Slope (dz/dx, dz/dy) of the seabed at (x, y).
  Eigen::Vector2d seabed_slope_at(double x, double y) const {
    return seabed_grid ? seabed_grid->gradient(x, y) : seabed_gradient;
  }
  /// Unit normal of the seabed at (x, y), pointing up into the water.
  Eigen::Vector3d seabed_normal_at(double x, double y) const {
    const Eigen::Vector2d g = seabed_slope_at(x, y);
    return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
  }
  /// Unit normal of the seabed plane (the grid's is local: use seabed_normal_at).
  Eigen::Vector3d seabed_normal() const {
    return Eigen::Vector3d(-seabed_gradient.x(), -seabed_gradient.y(), 1.0).normalized();
  }
  /// True when the seabed is not the flat plane z = -depth.
  bool seabed_is_flat() const { return !seabed_grid && seabed_gradient.isZero(0.0); }

  /// Throws InputError naming the bad value.
  void validate() const;
};

/// One point of a nonlinear axial tension-strain curve (MoorDyn's EA given as a file name).
struct TensionStrainPoint {
  double strain = 0.0;   ///< axial strain, -
  double tension = 0.0;  ///< axial tension at that strain, N
};

/// One point of a nonlinear damping table (MoorDyn's BA given as a file name): the damping force
/// of a segment at a strain rate.
struct DampingRatePoint {
  double strain_rate = 0.0;  ///< axial strain rate, 1/s
  double force = 0.0;        ///< axial damping force at that rate, N
};

/// The shape of the SYROPE working curves (MoorDyn v2's WCType; docs/theory.md, Section 22).
enum class WorkingCurveShape {
  Linear,       ///< T = Tmax xi
  Quadratic,    ///< T = Tmax xi (k2 xi + 1 - k2)
  Exponential,  ///< T = Tmax (1 - exp(k2 xi)) / (1 - exp(k2))
};

/// The SYROPE model of a polyester rope (MoorDyn v2's EA "SYROPE:file|alpha|beta" and BA
/// "BA_s|BA_d"; docs/theory.md, Section 22): a slow spring that follows the original working curve
/// (OWC) above the largest mean tension Tmax the segment has seen and the working curve of Tmax
/// below it, with the dashpot BA_s (LineType::internal_damping), in series with a fast spring of
/// stiffness alpha + beta T_mean about the mean tension with the dashpot BA_D
/// (LineType::dynamic_damping). Empty `original_curve`: not a SYROPE line.
struct SyropeModel {
  /// The original working curve, strain strictly increasing from a first point of zero tension,
  /// tension strictly increasing.
  std::vector<TensionStrainPoint> original_curve;
  WorkingCurveShape shape = WorkingCurveShape::Linear;
  /// The working curve of Tmax spans the strains [eps_min, eps_max], eps_max the OWC's strain at
  /// Tmax and eps_min = eps_0 + k1 (eps_max - eps_0) (eps_0 the OWC's first strain, 0 <= k1 < 1);
  /// a Linear curve with k1 >= 1 takes k1 as its stiffness, N: eps_min = eps_max - Tmax / k1.
  double k1 = 0.0;
  /// The curvature of the Quadratic (0 <= k2 <= 1) and Exponential (k2 != 0) curves, -.
  double k2 = 0.0;
  double alpha = 0.0;  ///< the fast spring's stiffness at zero mean tension, N (> 0)
  double beta = 0.0;   ///< its growth with the mean tension, - (>= 0)
};

/// Properties of a line material (MAP's LINE DICTIONARY, MoorDyn's LINE TYPES).
struct LineType {
  std::string name;
  double diameter = 0.0;         ///< volume-equivalent diameter, m (buoyancy and hydrodynamics)
  double mass_per_length = 0.0;  ///< mass per unit length in air, kg/m
  double axial_stiffness = 0.0;  ///< EA, N
  double seabed_friction = 0.0;  ///< Coulomb friction coefficient against the seabed, -
  double internal_damping =
      0.0;  ///< axial internal damping BA, N s (negative: a damping ratio, MoorDyn style)
  double added_mass_normal = 0.0;  ///< transverse added-mass coefficient Ca, -
  double added_mass_axial = 0.0;   ///< tangential added-mass coefficient CaAx, -
  double drag_normal = 0.0;        ///< transverse drag coefficient Cd, -
  double drag_axial = 0.0;         ///< tangential drag coefficient CdAx, -
  double bending_stiffness = 0.0;  ///< EI, N m^2 (lumped-mass model only)
  /// Nonlinear axial behaviour, strain strictly increasing (empty: linear with `axial_stiffness`).
  /// When given, `axial_stiffness` is the slope of its first segment.
  std::vector<TensionStrainPoint> tension_curve;
  /// Viscoelastic line (MoorDyn's EA "static|dynamic[|slope]" and BA "static|dynamic": the
  /// static-dynamic model of docs/theory.md, Section 18, dynamic model only): the dynamic stiffness
  /// EA_D, N, above `axial_stiffness`, which is then the static stiffness (0: an elastic line).
  double dynamic_axial_stiffness = 0.0;
  /// Growth of the dynamic stiffness with the segment's mean (static-spring) tension T_m,
  /// EA_D(T_m) = dynamic_axial_stiffness + dynamic_stiffness_slope T_m, - (0: constant EA_D).
  double dynamic_stiffness_slope = 0.0;
  /// Damping BA_D of the dynamic spring, N s (`internal_damping` is the static spring's).
  double dynamic_damping = 0.0;
  /// Vortex-induced vibration (docs/theory.md, Section 21; MoorDyn v2's Cl dF cF columns; dynamic
  /// model only): the lift coefficient Cl of the cross-flow lift on every interior node, - (0: no
  /// VIV).
  double lift_coefficient = 0.0;
  /// The VIV synchronization model's non-dimensional shedding frequency f D / U: the centre cF of
  /// its range and the range's half-width dF, - (MoorDyn's defaults; 0 <= dF < cF, so that the
  /// shedding frequency stays positive).
  double viv_frequency_center = 0.18;
  double viv_frequency_range = 0.08;
  /// Nonlinear internal damping (MoorDyn's BA given as a file name; docs/theory.md, Section 22):
  /// the damping force of a segment against its strain rate, rates strictly increasing, linear
  /// between the points and through the origin, extended with the last slope beyond the ends; a
  /// table of positive rates only is mirrored (odd) for compression. Empty: `internal_damping`.
  std::vector<DampingRatePoint> damping_curve;
  /// The SYROPE model (empty original curve: not a SYROPE line); `axial_stiffness` is then the
  /// OWC's first slope (for the step-size estimates), `internal_damping` BA_s and
  /// `dynamic_damping` BA_D.
  SyropeModel syrope;
  /// Minimum breaking load MBL, N (0: unknown, and no tension over MBL is reported). Set by the
  /// line-type library (moorsim/line_library.hpp).
  double breaking_load = 0.0;
  /// The library material and nominal diameter (m) it was built from ("" and 0 otherwise).
  std::string material;
  double nominal_diameter = 0.0;
  SourceLocation source;  ///< where it was defined, for messages

  /// Weight in water per unit length, N/m: (mass_per_length - rho * pi d^2 / 4) * g. Negative when
  /// buoyant.
  double submerged_weight_per_length(const Environment& env) const;
  /// True for the viscoelastic (static-dynamic) model.
  bool viscoelastic() const { return dynamic_axial_stiffness > 0.0; }
  /// True for the SYROPE model.
  bool is_syrope() const { return !syrope.original_curve.empty(); }
  /// True when the line feels the VIV lift (lift_coefficient > 0).
  bool viv() const { return lift_coefficient > 0.0; }
  /// Throws InputError naming the bad value (with `source` when known).
  void validate() const;
};

/// How a point moves.
enum class PointKind {
  Fixed,   ///< fixed in the world (an anchor); `position` is in the world frame
  Vessel,  ///< rigidly attached to the vessel; `position` is in the vessel frame about its
           ///< reference point
  Free,    ///< a connection point solved for; `position` is the initial guess in the world frame
};

/// A point where lines end: anchor, fairlead or free connection (with clump mass or buoy).
struct Point {
  int id = 0;  ///< the deck's identifier (for messages and output)
  PointKind kind = PointKind::Fixed;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< see PointKind
  double mass = 0.0;                                   ///< point mass, kg
  double volume = 0.0;                                 ///< displaced volume, m^3 (buoyancy rho g V)
  Eigen::Vector3d external_force = Eigen::Vector3d::Zero();  ///< applied force, N (world frame)
  double drag_area = 0.0;  ///< CdA: drag coefficient times frontal area, m^2 (dynamic model)
  double added_mass =
      0.0;  ///< Ca: added-mass coefficient on the displaced volume, - (dynamic model)
  /// Attached to System::bodies[body] (MoorDyn's Body# attachment, kind Fixed): `position` is in
  /// the body frame about its reference point and the point moves with the body. -1: not attached.
  int body = -1;
  /// The end of System::rods[rod] a line attaches to (MoorDyn's R#A / R#B), kind Fixed: the reader
  /// makes one such point per rod end that carries lines, with `position` the end's deck
  /// coordinates and id 0 - (2 rod id + (end B ? 1 : 0)) (negative, so that it never names a deck
  /// point). -1: not a rod end.
  int rod = -1;
  bool rod_end_b = false;  ///< which end of `rod`: false A, true B
  SourceLocation source;

  /// True when the point moves with a body or rod (its kinematics come from them).
  bool attached() const { return body >= 0 || rod >= 0; }

  /// Net applied vertical-and-external force on the point: external_force + (rho V - m) g e_z.
  Eigen::Vector3d applied_force(const Environment& env) const;
  void validate() const;
};

/// How a line end carries bending moment (lumped-mass model with bending stiffness EI > 0 only;
/// docs/theory.md, "Bending stiffness").
enum class EndCondition {
  Pinned,   ///< no moment: the line turns freely about the point
  Clamped,  ///< the line's tangent at the end is held along `LineEnd::direction`
};

/// The bending end condition of one end of a line.
struct LineEnd {
  EndCondition condition = EndCondition::Pinned;
  /// Clamped: the line's unit tangent at this end, pointing from end A toward end B (normalised
  /// when read), in the frame of the point: the world frame for fixed and free points, the vessel
  /// frame for vessel points (it turns with the vessel).
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  SourceLocation source;
};

/// A line between two points. End A is the `anchor` end, end B the `fairlead` end (the names say
/// which end is which in the deck, not where they are: an anchor may sit above its fairlead).
struct Line {
  int id = 0;
  int type = 0;                     ///< index into System::line_types
  double unstretched_length = 0.0;  ///< m
  int anchor = 0;                   ///< index into System::points (end A)
  int fairlead = 0;                 ///< index into System::points (end B)
  int segments = 20;                ///< number of lumped-mass segments (dynamic model)
  bool omit_contact = false;        ///< never let this line rest on the seabed
  bool linear_spring =
      false;  ///< model as a weightless, tension-only linear spring (MAP's LINEAR_SPRING)
  std::vector<std::string>
      output_flags;  ///< MAP output flags as given (lower case), e.g. "tension_fair"
  /// MoorDyn's LineOutputs: one letter per quantity written for every node, e.g. "pt" ("" for
  /// none).
  std::string node_outputs;
  LineEnd end_a, end_b;  ///< bending end conditions (pinned unless clamped)
  /// A SYROPE line's initial condition (MoorDyn's SYROPE IC Tmax0, Tmean0), N: the largest mean
  /// tension seen before the run (0: none, every segment starts on the original working curve)
  /// and the mean tension the deck states (kept for the writer: every segment starts at rest on
  /// its working curve at its initial strain, which a consistent Tmean0 is).
  double syrope_max_tension = 0.0;
  double syrope_mean_tension = 0.0;
  SourceLocation source;

  void validate() const;
};

/// How a rigid body moves (MoorDyn v2's BODIES attachment; docs/theory.md, "Rigid bodies").
enum class BodyKind {
  Fixed,    ///< held at its deck pose
  Free,     ///< 6-DOF dynamics
  Coupled,  ///< 6-DOF motion prescribed by the caller
  Pinned,   ///< translation prescribed by the caller, rotation free
};

/// A 6-DOF rigid body (MoorDyn v2's BODIES row). Frames: the body frame has its origin at the
/// reference point; `orientation` turns body-frame vectors into the world frame.
struct Body {
  int id = 0;
  BodyKind kind = BodyKind::Free;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< reference point, world frame, m
  /// Initial attitude, body to world: Rz(yaw) Ry(pitch) Rx(roll) of the deck's r0, p0, y0.
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  double mass = 0.0;  ///< kg, without attached points and rods
  Eigen::Vector3d center_of_gravity = Eigen::Vector3d::Zero();  ///< body frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CG, body frame, kg m^2
  double volume = 0.0;  ///< displaced volume, m^3 (buoyancy acts at the centre of gravity)
  /// Quadratic drag: CdA per body-frame axis, translation then rotation, m^2 (rotation: m^2 m^3,
  /// MoorDyn's convention of one coefficient per degree of freedom).
  Eigen::Matrix<double, 6, 1> drag_area = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d added_mass = Eigen::Vector3d::Zero();  ///< Ca per body-frame axis on the volume
  SourceLocation source;

  void validate() const;
};

/// Properties of a rod (MoorDyn v2's ROD TYPES).
struct RodType {
  std::string name;
  double diameter = 0.0;           ///< m
  double mass_per_length = 0.0;    ///< kg/m
  double drag_normal = 0.0;        ///< Cd, transverse, on the diameter
  double added_mass_normal = 0.0;  ///< Ca, transverse
  double drag_end = 0.0;           ///< CdEnd, axial, on the end area
  double added_mass_end = 0.0;     ///< CaEnd, axial, on the end's half-sphere volume
  SourceLocation source;

  void validate() const;
};

/// How a rod moves (MoorDyn v2's RODS attachment).
enum class RodKind {
  Fixed,          ///< held where the deck puts it
  Free,           ///< 6-DOF dynamics (end A translation, direction)
  Pinned,         ///< end A held, direction free
  Coupled,        ///< 6-DOF motion prescribed by the caller
  CoupledPinned,  ///< end A prescribed by the caller, direction free
  Body,           ///< rigidly attached to `body`
  BodyPinned,     ///< end A attached to `body`, direction free
};

/// A rigid cylinder from end A to end B (MoorDyn v2's RODS row).
struct Rod {
  int id = 0;
  int type = 0;  ///< index into System::rod_types
  RodKind kind = RodKind::Free;
  int body = -1;  ///< index into System::bodies for Body and BodyPinned, else -1
  /// End coordinates, m: body frame for Body and BodyPinned, else world frame.
  Eigen::Vector3d end_a = Eigen::Vector3d::Zero(), end_b = Eigen::Vector3d::Zero();
  int segments = 1;
  std::string node_outputs;  ///< MoorDyn's RodOutputs letters ("" for none)
  SourceLocation source;

  void validate() const;
};

/// Loads on a body besides its lines (MoorDyn's EXTERNAL LOADS row): a constant force and moment
/// at the reference point and translational/rotational damping, -Blin v - Bquad |v| v per degree
/// of freedom.
struct BodyLoad {
  int body = 0;             ///< index into System::bodies
  bool body_frame = false;  ///< true: force, moment and damping in the body frame (CSys L)
  Eigen::Matrix<double, 6, 1> force = Eigen::Matrix<double, 6, 1>::Zero();  ///< N, N m
  Eigen::Matrix<double, 6, 1> linear_damping = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> quadratic_damping = Eigen::Matrix<double, 6, 1>::Zero();
  SourceLocation source;
};

/// A line failure (MoorDyn's FAILURE row; docs/theory.md, "Line failure"): the ends of `lines` at
/// `point` detach at `time`, or once the tension at one of them reaches `tension`, whichever comes
/// first (a zero leaves that condition out). The detached ends stay joined to each other at a new
/// free point of no mass of its own, which starts where the point was, moving as it moved (the
/// dynamic model only; statics and the linearization see the intact system).
struct LineFailure {
  int id = 0;              ///< the deck's identifier (for messages and reports)
  int point = 0;           ///< index into System::points (a rod end: the point standing for it)
  std::vector<int> lines;  ///< indices into System::lines, each with one end at `point`
  double time = 0.0;       ///< s (> 0), or 0: no time condition
  double tension = 0.0;    ///< N (> 0), or 0: no tension condition
  SourceLocation source;

  void validate() const;
};

/// A complete mooring system.
struct System {
  Environment environment;
  std::vector<LineType> line_types;
  std::vector<Point> points;
  std::vector<Line> lines;
  /// Rigid bodies and rods (lumped-mass model only; MoorDyn v2's BODIES, ROD TYPES, RODS and
  /// EXTERNAL LOADS).
  std::vector<Body> bodies;
  std::vector<RodType> rod_types;
  std::vector<Rod> rods;
  std::vector<BodyLoad> body_loads;
  /// Line failures (MoorDyn's FAILURE section; lumped-mass model only), in the deck's order.
  std::vector<LineFailure> failures;
  /// Non-fatal remarks from reading the model (e.g. "file:12: option 'krylov_accelerator' has no
  /// effect").
  std::vector<std::string> warnings;

  /// Validates every item and the references between them (indices in range, ends distinct, free
  /// points attached, points above the seabed). Throws InputError naming the item, the value and
  /// its source location.
  void validate() const;

  /// Number of points of each kind.
  int count(PointKind kind) const;
  /// Index of the point with deck identifier `id`, or -1.
  int point_index(int id) const;
  /// True when the system has bodies or rods (which only the lumped-mass model simulates).
  bool has_rigid_objects() const { return !bodies.empty() || !rods.empty(); }
};

/// How far one line is stretched in a solved state: a quasi-static solution
/// (moorsim/statics.hpp's line_stretch), the lumped-mass equilibrium or a state of a run
/// (DynamicModel::line_stretch), or the largest figures over a run (SimulationResult::lines).
struct LineStretch {
  int id = 0;                       ///< the line's deck identifier
  double unstretched_length = 0.0;  ///< m, as the deck gives it
  double stretched_length = 0.0;    ///< length along the stretched line, m
  double max_strain = 0.0;          ///< largest axial strain along the line, -
  double max_tension = 0.0;         ///< largest tension along the line, N
  double seabed_length = 0.0;       ///< unstretched length resting on the seabed, m
  double breaking_load = 0.0;       ///< the line type's MBL, N (0: unknown)

  /// Largest tension over the minimum breaking load, - (NaN when the MBL is unknown).
  double tension_over_mbl() const;
  /// Safety factor MBL over the largest tension, - (NaN when the MBL is unknown; infinite at zero
  /// tension).
  double safety_factor() const;
};

/// Thresholds of plausibility_warnings(); docs/user-guide.md ("Plausibility warnings") argues
/// them.
struct PlausibilityLimits {
  /// Largest plausible axial strain of a line with a linear EA: chain and steel wire break below
  /// about 2 % (studlink chain at its breaking load stretches about 2 %), polyester below about
  /// 10 %; 5 % therefore flags an EA entered in kN instead of N, or a line far too short for its
  /// span, while leaving working polyester alone. Lines with a tension-strain curve are not
  /// checked.
  double max_strain = 0.05;
  /// Largest plausible share of a line's length resting on the seabed: a line that lies almost
  /// entirely on the seabed carries no catenary and holds nothing (or its EA is far too small).
  double max_seabed_share = 0.95;
  /// Largest plausible mass per length over the volume of the line's diameter (pi d^2 / 4),
  /// kg/m^3. Steel is 7850; chain measured by its nominal bar diameter is about 25000 (19.9 d^2
  /// t/m); 50000 is twice that. A mass per length in t/m instead of kg/m is 1000 times larger.
  double max_line_density = 5.0e4;
};

/// Warnings about line types whose mass per length is implausibly large for their diameter
/// (PlausibilityLimits::max_line_density), "file:line: line type 'NAME': ..." each. The deck
/// readers add them to System::warnings.
std::vector<std::string> line_type_warnings(const System& system,
                                            const PlausibilityLimits& limits = {});

/// Warnings about implausible figures of solved lines, "CONTEXT: line ID: ..." each: for each
/// entry of `lines` (matched by id to the lines of `system`), a strain above the limit (lines with
/// a linear EA only: not those with a tension-strain curve or modelled as linear springs) and a
/// share of the length on the seabed above the limit. `context` names the analysis ("statics",
/// "equilibrium", "run"; "" for none).
std::vector<std::string> plausibility_warnings(const System& system,
                                               const std::vector<LineStretch>& lines,
                                               const std::string& context,
                                               const PlausibilityLimits& limits = {});

}  // namespace moorsim
