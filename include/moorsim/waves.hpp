// moorsim: the sea state, linear (Airy) waves and their kinematics (docs/theory.md, "Waves").
//
// Frames and units as in moorsim/model.hpp: z up, the still-water surface z = 0, the seabed at
// z = -depth, SI units, angles in rad. A wave component of amplitude A, circular frequency w, wave
// number k (finite-depth dispersion, wave_number()), direction theta (the direction it travels to,
// from +x towards +y) and phase phi has the phase psi = k (x cos theta + y sin theta) - w t + phi
// and the elevation A cos psi; a sea is the sum of its components.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "moorsim/error.hpp"

namespace moorsim {

namespace detail {
template <class T>
struct FieldList;  // src/model/fields.hpp: a model's fields, for its identity
}  // namespace detail

/// The root k > 0 of the finite-depth dispersion relation w^2 = g k tanh(k h), by Newton's method
/// from Fenton and McKee's explicit approximation (converged to a relative 1e-15 at every depth).
/// Throws InputError unless omega, depth and gravity are positive and finite.
double wave_number(double omega, double depth, double gravity);

/// One-sided JONSWAP spectral density S(w), m^2 s/rad, of significant height hs (m), peak period
/// tp (s) and peak enhancement gamma: alpha w^-5 exp(-1.25 (wp/w)^4) gamma^r with
/// r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma 0.07 below wp and 0.09 above, and alpha such
/// that its integral over (0, inf) is hs^2 / 16 exactly (by quadrature). gamma = 1:
/// Pierson-Moskowitz.
double jonswap_density(double omega, double hs, double tp, double gamma);

enum class WaveKind {
  None,              ///< still water
  Regular,           ///< one Airy wave: height, period, direction, phase
  Jonswap,           ///< irregular: JONSWAP spectrum (height = Hs, period = Tp, gamma)
  PiersonMoskowitz,  ///< irregular: JONSWAP with gamma = 1
};

/// How the kinematics are taken above the still-water level z = 0 (below the instantaneous
/// surface); above the surface they are zero.
enum class WaveStretching {
  Vertical,  ///< held at their z = 0 values (vertical extrapolation, as MoorDyn does)
  Wheeler,   ///< evaluated at z' = h (z - eta) / (h + eta), mapping [-h, eta] onto [-h, 0]
  None,      ///< the linear expressions at z itself (grow above z = 0: for checks)
};

/// Settings of a sea state; validate() names the bad one ("waves: <setting> ...").
struct WaveOptions {
  WaveKind kind = WaveKind::None;
  double height = 0.0;     ///< Regular: wave height H = 2 A, m; irregular: significant height Hs
  double period = 0.0;     ///< Regular: period T, s; irregular: peak period Tp, s
  double gamma = 3.3;      ///< JONSWAP peak enhancement factor, in [1, 20]
  double direction = 0.0;  ///< (mean) direction the waves travel to, rad from +x towards +y
  double phase = 0.0;      ///< Regular: phase phi, rad
  /// Irregular: seed of the random phases. Phase j (components ordered by direction bin, then by
  /// frequency) is 2 pi u_j, u_j = (d_j >> 11) 2^-53 with d_j the j-th output of std::mt19937_64
  /// seeded with `seed` (a sequence the C++ standard fixes, so every platform gets the same sea).
  std::uint64_t seed = 1;
  /// Irregular: frequency bins of equal width between omega_min and omega_max, one component at
  /// each bin's centre with amplitude sqrt(2 S(w) dw) (the sea repeats after 2 pi / dw).
  int components = 200;
  double omega_min = 0.0;  ///< rad/s; 0: 0.5 wp (below it the spectrum holds < 1e-8 of the energy)
  double omega_max = 0.0;  ///< rad/s; 0: 5 wp (above it about 0.2% of the energy)
  /// Irregular: direction bins; 1 is a long-crested sea, more a short-crested one with the
  /// cos^(2s) spreading of `spreading` over the mean direction +- pi/2 (equal bins, weights
  /// normalized to sum to 1).
  int directions = 1;
  double spreading = 1.0;  ///< the exponent s of cos^(2s), > 0
  WaveStretching stretching = WaveStretching::Vertical;
  /// Line nodes: the interval of the time grid on which their kinematics are computed and between
  /// which they are interpolated (cubic Hermite); 0: T_min / 8 with T_min = 2 pi / omega_max (the
  /// regular wave's period / 8).
  double kinematics_step = 0.0;

  /// Throws InputError naming the bad setting.
  void validate() const;
};

/// One Airy component (see the top of this header).
struct WaveComponent {
  double amplitude = 0.0;  ///< m
  double omega = 0.0;      ///< rad/s
  double k = 0.0;          ///< wave number, rad/m
  double direction = 0.0;  ///< rad
  double phase = 0.0;      ///< rad
};

/// Fluid kinematics at a point: elevation of the surface above (x, y), velocity, local
/// acceleration du/dt (linear theory: no convective term) and dynamic pressure (linear:
/// rho g A cosh k(z+h) / cosh kh cos psi summed; zero above the surface).
struct FluidKinematics {
  double elevation = 0.0;                                  ///< m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s^2
  double pressure = 0.0;                                   ///< dynamic pressure, Pa
};

/// The kinematics and their time derivatives at one point and time, for interpolation in time.
struct FluidSample {
  double elevation = 0.0, elevation_rate = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), acceleration = Eigen::Vector3d::Zero(),
                  jerk = Eigen::Vector3d::Zero();  ///< d(acceleration)/dt
};

/// A sea state: a set of Airy components over water of a given depth. Immutable once made, safe
/// to share between threads and models.
class SeaState {
 public:
  /// Still water.
  SeaState() = default;
  /// The sea of `options` (validated here) over water of `depth` (m) and `gravity` (m/s^2).
  SeaState(const WaveOptions& options, double depth, double gravity, double water_density = 1025.0);
  /// A sea of given components (wave numbers recomputed from their frequencies); stretching and
  /// kinematics step as in `options` (its kind and spectrum settings are not used).
  static SeaState from_components(std::vector<WaveComponent> components, double depth,
                                  double gravity, double water_density,
                                  const WaveOptions& options = {});

  const WaveOptions& options() const { return options_; }
  const std::vector<WaveComponent>& components() const { return components_; }
  bool still() const { return components_.empty(); }
  double depth() const { return depth_; }
  /// An upper bound of |elevation|: the sum of the amplitudes, m.
  double max_elevation() const { return max_elevation_; }
  /// The interval of the line nodes' time grid, s (WaveOptions::kinematics_step resolved).
  double kinematics_step() const { return kinematics_step_; }

  /// Surface elevation above (x, y) at time t, m.
  double elevation(double x, double y, double t) const;
  /// Kinematics at r and t (stretched per the options; zero velocity, acceleration and pressure
  /// above the surface). pressure is the dynamic pressure in Pa.
  FluidKinematics kinematics(const Eigen::Vector3d& r, double t) const;
  /// The same with the time derivatives of elevation and acceleration (for time grids).
  void sample(const Eigen::Vector3d& r, double t, FluidSample& out) const;

 private:
  friend struct detail::FieldList<SeaState>;
  void finish();
  // Sums the components at r and t; z_eval is the height the depth factors are taken at (-inf:
  // none). With with_elevation, every component adds to the elevation (and its rate), not only
  // those whose depth factor is above the cut-off.
  template <bool Rates, bool Pressure>
  void sum(const Eigen::Vector3d& r, double z_eval, double t, FluidSample& out, double* pressure,
           bool with_elevation) const;
  // How many components (in ascending k) have a depth factor exp(k z_eval) above the cut-off.
  std::size_t live_components(double z_eval) const;
  // The height the depth factors are taken at for a point at z under a surface at eta (W6).
  double stretched(double z, double eta) const;

  WaveOptions options_;
  std::vector<WaveComponent> components_;  // sorted by ascending k
  // Per component, padded with zero-amplitude ones to an even count (the sums take pairs): k,
  // k cos theta, k sin theta, omega, phase, A, A w, A w^2, A w^3, cos theta, sin theta,
  // exp(-2 k h), 1 / (1 - exp(-2 k h)), 1 / (1 + exp(-2 k h)).
  std::vector<double> k_, kx_, ky_, w_, phase_, amp_, aw_, aw2_, aw3_, cos_dir_, sin_dir_, decay_,
      inv_sinh_, inv_cosh_;
  double depth_ = 1.0, gravity_ = 9.80665, rho_ = 1025.0;
  double max_elevation_ = 0.0, kinematics_step_ = 0.0;
};

/// Line-node kinematics on a time grid (SeaState::kinematics_step): the values and rates at the
/// two grid times around t, each at the node's position extrapolated from where it was when that
/// grid time was first needed (r + v (t_grid - t)), interpolated by cubic Hermite polynomials in
/// between. Holds its own storage: after the first use with a given node count, update()
/// allocates nothing. Its samples depend on the positions it was given when they were made, so
/// they are part of a run's state (DynamicState::waves): save() and restore() carry them.
class WaveTrack {
 public:
  /// Makes the grid interval hold t (computing one or both of its ends), then interpolates the
  /// velocity, acceleration and, with `with_elevation`, the elevation of the n nodes at t (the
  /// elevation is left as it was otherwise).
  void update(const SeaState& sea, double t, const Eigen::Vector3d* r, const Eigen::Vector3d* v,
              std::size_t n, bool with_elevation = true);
  /// Node i's values at the last update().
  Eigen::Map<const Eigen::Vector3d> velocity(std::size_t i) const {
    return Eigen::Map<const Eigen::Vector3d>(out_.data() + kWidth * i);
  }
  Eigen::Map<const Eigen::Vector3d> acceleration(std::size_t i) const {
    return Eigen::Map<const Eigen::Vector3d>(out_.data() + kWidth * i + 3);
  }
  double elevation(std::size_t i) const { return out_[kWidth * i + 6]; }
  /// The values packed per node: velocity, acceleration, elevation and a pad (kWidth doubles).
  const double* data() const { return out_.data(); }
  static constexpr std::size_t kWidth = 8;
  std::size_t size() const { return out_.size() / kWidth; }
  /// Bytes held.
  std::size_t memory() const;
  /// Appends the track's state (its grid interval and samples) to `out` as doubles.
  void save(std::vector<double>& out) const;
  /// Reads a state that save() wrote, from in[at]; returns the index after it. Throws InputError
  /// when it is cut short or malformed.
  std::size_t restore(const std::vector<double>& in, std::size_t at);

 private:
  double t0_ = 0.0, t1_ = -1.0;
  long index_ = 0;  // t0 = index * step
  // Per node at t0 (s0_) and t1 (s1_): the values (velocity, acceleration, elevation, 0) then their
  // rates (acceleration, jerk, elevation rate, 0), 2 kWidth doubles.
  std::vector<double> s0_, s1_, out_;
};

}  // namespace moorsim
