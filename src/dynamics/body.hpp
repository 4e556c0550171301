// Rigid bodies and rods in the lumped-mass model (docs/theory.md, "Rigid bodies" and "Rods").
//
// The states of the free and pinned bodies and rods follow the free points' in DynamicState::x:
//   free body    r (3), q (4, unit quaternion w x y z, body to world), v (3), omega (3)
//   pinned body  q (4), omega (3)   (the reference point moved by the caller)
//   free rod     r_A (3), k (3, unit axis from end A to end B), v_A (3), omega (3)
//   pinned rod   k (3), omega (3)   (end A held, carried by its body or moved by the caller)
// Coupled bodies and rods have no states: CoupledKinematics::rigid moves them.
// Quaternions and axes are normalised where they are read, so the integrators need not know them.
// Points on a body and the points standing for rod ends (Point::body, Point::rod) take their
// kinematics from here before the line loop; their loads and masses (the attached line end nodes'
// included) come back here after it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "common/vectors.hpp"
#include "moorsim/dynamics.hpp"

namespace moorsim::detail {

/// Loads and masses of rigidly connected lumps gathered about one reference point moving with
/// angular velocity omega: each lump (mass matrix M at world offset rho) adds
/// [[M, -M S], [S M, -S M S]] (S the cross-product matrix of rho) and its load F - m w x (w x rho)
/// with the moment rho x (...) (theory (R3)).
struct Lumped6 {
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Matrix6 mass = Matrix6::Zero();
  Vector6 force = Vector6::Zero();     ///< without the centripetal terms: the reported load
  Vector6 inertial = Vector6::Zero();  ///< the centripetal and gyroscopic terms

  /// A lump of mass matrix `m` at `at` with load `f`; its centripetal load uses
  /// `centripetal_mass` (the structural mass of a rod node, the whole mass of a point).
  void add_lump(const Eigen::Vector3d& at, const Eigen::Matrix3d& m, const Eigen::Vector3d& f,
                const Eigen::Matrix3d& centripetal_mass);
  /// A load `f` at `at` without mass.
  void add_force(const Eigen::Vector3d& at, const Eigen::Vector3d& f);
  /// A rotational inertia (world frame, about its own centroid) turning with omega.
  void add_inertia(const Eigen::Matrix3d& inertia);
  /// Empty again, about `at` turning with `w`.
  void reset(const Eigen::Vector3d& at, const Eigen::Vector3d& w);
};

/// A block of three rigid degrees of freedom for the implicit integrator (implicit.cpp): a
/// translation (position and velocity in x, as a free point's) or a rotation (the attitude in x,
/// a unit quaternion w x y z or a unit rod axis, turned by a world rotation vector; the angular
/// velocity, world frame, in x).
struct RigidDofBlock {
  enum class Kind { Translation, Quaternion, Axis };
  Kind kind = Kind::Translation;
  Eigen::Index position = 0;  ///< x index of the position, quaternion or axis
  Eigen::Index velocity = 0;  ///< x index of the velocity or angular velocity
  int object = 0;             ///< body index, or number of bodies + rod index
};

/// `in` (a unit quaternion w x y z, or a unit axis) turned by the world rotation vector `theta`
/// (rad): exp(theta) q, or R(theta) k; normalised. `in` and `out` may alias.
void turn_attitude(RigidDofBlock::Kind kind, const double* in, const Eigen::Vector3d& theta,
                   double* out);

class RigidSystem {
 public:
  /// Precomputes the bodies and rods of `system`; their states start at `offset` in x; `moordyn`:
  /// MoorDyn-F's assembly (DynamicsOptions::moordyn_rigid_bodies). Throws InputError for what the
  /// dynamic model cannot integrate (a free or pinned object without mass or inertia).
  RigidSystem(const System& system, Eigen::Index offset, bool moordyn);

  /// The coupled and pinned bodies, then the coupled and coupled-pinned rods, in deck order (the
  /// order of CoupledKinematics::rigid; indices into System::bodies and System::rods).
  const std::vector<int>& coupled_bodies() const { return coupled_bodies_; }
  const std::vector<int>& coupled_rods() const { return coupled_rods_; }
  /// The deck's poses of the coupled objects at rest.
  std::vector<RigidMotion> deck_motion() const;

  Eigen::Index size() const { return size_; }
  /// The deck's initial poses into x (at rest).
  void initial_state(Eigen::VectorXd& x) const;
  /// Sets the bodies' and rods' velocities in x to zero (the end of a dynamic relaxation).
  void at_rest(Eigen::VectorXd& x) const;
  /// Sizes the state's body and rod results.
  void resize(DynamicResults& s) const;
  /// Body and rod kinematics from x and the coupled objects' motion; positions and velocities of
  /// the attached points.
  void kinematics(const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                  DynamicResults& out) const;
  /// Rod and body loads (with the attached points' loads and masses in out.point_forces and
  /// `point_mass`), accelerations, the rigid part of dxdt, the attached points' accelerations and
  /// the coupled objects' reactions. `t`: the time, s (for the waves); `space`: the state's
  /// workspace (the rods' fluid kinematics are kept in it).
  // Flattened (every call inlined where it can be): the fixed-size Eigen kernels it calls would
  // otherwise be out-of-line template instances, which the linker may take from a test program's
  // -O0 objects (the first copy it reads wins): a Release body test spent half its time in -O0
  // copies of 6x6 matrices.
  [[gnu::flatten]] void dynamics(const Eigen::VectorXd& x, const CoupledKinematics& coupled,
                                 Eigen::VectorXd& dxdt, DynamicResults& out,
                                 const std::vector<Eigen::Matrix3d>& point_mass, double drag_scale,
                                 double t, detail::DynamicWorkspace& space) const;
  /// The blocks of three degrees of freedom of the free and pinned bodies and rods, in state order
  /// (a free object's translation, then its rotation).
  std::vector<RigidDofBlock> dof_blocks() const;
  /// The rigid objects (as RigidDofBlock::object) whose states move point `i` (a point on a body,
  /// a rod end; the body a rod is on): empty for other points.
  std::vector<int> objects_moving(int i) const;
  /// Value of a Body, Rod or RodNode channel.
  double channel_value(const DynamicResults& s, const OutputChannel& c) const;
  /// "body 2" or "rod 1" for the state entry k of x, "" when k is not a rigid state.
  std::string describe_state(Eigen::Index k) const;
  /// "body 2 quaternion w (-)" for the state entry k of x, "" when k is not a rigid state.
  std::string state_name(Eigen::Index k) const;

 private:
  struct BodyData {
    BodyKind kind = BodyKind::Free;
    Eigen::Index offset = -1;
    int coupled = -1;  ///< index in CoupledKinematics::rigid (coupled and pinned bodies)
    Matrix6 mass = Matrix6::Zero();  ///< own mass, inertia and added mass, body frame, about ref
    std::vector<int> points, rods;   ///< attached points; rods attached (Body or BodyPinned)
    std::vector<int> loads;          ///< System::body_loads entries
  };
  struct RodData {
    RodKind kind = RodKind::Free;
    int body = -1;
    Eigen::Index offset = -1;
    int coupled = -1;  ///< index in CoupledKinematics::rigid (coupled and coupled-pinned rods)
    double length = 0.0, diameter = 0.0, mass = 0.0;
    double axial_inertia = 0.0, radial_inertia = 0.0;  ///< theory (R9): I_l, I_r about the CG
    Eigen::Vector3d end_a = Eigen::Vector3d::Zero();   ///< deck frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< deck frame, unit
    std::vector<int> points_a, points_b;               ///< points standing for end A / end B
  };
  // The rod's node loads and masses, its end moments (rod.cpp).
  void rod_loads(std::size_t index, DynamicResults& out,
                 const std::vector<Eigen::Matrix3d>& point_mass, double drag_scale, double t,
                 detail::DynamicWorkspace& space) const;
  // Adds rod `index` (its nodes, end moments and rotating inertia) to `into`.
  void add_rod(std::size_t index, const DynamicResults& out, Lumped6& into) const;

  System system_;  // a copy: the model may be copied and this shared
  bool moordyn_ = false;
  std::vector<BodyData> bodies_;
  std::vector<RodData> rods_;
  std::vector<int> coupled_bodies_, coupled_rods_;
  Eigen::Index size_ = 0;
};

/// The motion a share `f` of the way from `a` to `b` (f outside [0, 1]: extrapolated): position,
/// velocities and acceleration linearly, the orientation at a constant rate about the axis of
/// a^T b (Ra exp(f log(Ra^T Rb))). f = 0 and f = 1 give `a` and `b` exactly.
void interpolate_motion(const RigidMotion& a, const RigidMotion& b, double f, RigidMotion& out);

/// MoorDyn's roll and pitch of a rod axis k (rad): phi = angle from vertical, beta = azimuth,
/// roll = -phi sin(beta), pitch = phi cos(beta).
Eigen::Vector2d rod_roll_pitch(const Eigen::Vector3d& k);
/// Roll, pitch, yaw (rad) of R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& r);

}  // namespace moorsim::detail
