// The sea state (docs/theory.md, "Waves"): finite-depth dispersion (W1), Airy kinematics
// (W2-W5), stretching above the still-water level (W6), JONSWAP and Pierson-Moskowitz spectra and
// their discretization (W7-W9), and the line nodes' time grid (W10).
#include "moorsim/waves.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

namespace moorsim {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
// A component whose depth factor exp(k z) is below exp(-decay_cutoff) adds less than 1e-10 of
// its amplitude to the kinematics and is skipped (components are sorted by k, so the rest too).
constexpr double decay_cutoff = 23.0;

// The component sums run on pairs of components (GCC/Clang vector extensions: two doubles, one
// SSE2 register; other targets split them), with the sine, cosine and exponential below in place of
// libm's (W15), branch-free so that both lanes go together.
using V2 = double __attribute__((vector_size(16)));
using U2 = unsigned long long __attribute__((vector_size(16)));

inline V2 splat(double x) {
  return V2{x, x};
}
inline V2 load2(const double* p) {
  V2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline double lanes_sum(V2 v) {
  return v[0] + v[1];
}
// a where the comparison mask is set (all ones), b elsewhere.
template <class Mask>
inline V2 blend(Mask mask, V2 a, V2 b) {
  const U2 m = std::bit_cast<U2>(mask);
  return std::bit_cast<V2>((std::bit_cast<U2>(a) & m) | (std::bit_cast<U2>(b) & ~m));
}

// Adding 1.5 2^52 rounds a double of magnitude below 2^51 to an integer, which the low bits of the
// sum's representation then hold (two's complement).
constexpr double kRoundShift = 0x1.8p52;
// pi / 2 = kHalfPi1 + kHalfPi2 + kHalfPi3, the first two with 33 significant bits, so that q times
// them is exact for |q| < 2^20 (and off by no more than the argument's own rounding beyond).
constexpr double kHalfPi1 = 0x1.921fb544p+0, kHalfPi2 = 0x1.0b4611a6p-34,
                 kHalfPi3 = 0x1.3198a2e037073p-69;
// ln 2 = kLn2Hi + kLn2Lo, the first with 32 significant bits.
constexpr double kLn2Hi = 0x1.62e42feep-1, kLn2Lo = 1.9082149292705877e-10;

// sin and cos of both lanes (W15): psi = q pi/2 + r with |r| <= pi/4 (Cody and Waite), Taylor
// polynomials in r to r^15 (sine, remainder below 5e-17) and r^14 (cosine, below 1e-15), the
// quadrant q mod 4 choosing and signing them. Valid for |psi| < 2^51.
inline void sincos2(V2 psi, V2& s, V2& c) {
  const V2 y = psi * splat(2.0 / std::numbers::pi) + splat(kRoundShift);
  const V2 q = y - splat(kRoundShift);
  V2 r = psi - q * splat(kHalfPi1);
  r -= q * splat(kHalfPi2);
  r -= q * splat(kHalfPi3);
  const V2 z = r * r;
  // sin r = r + r z (-1/3! + z (1/5! - ...)), cos r = 1 - z/2 + z^2 (1/4! - z (1/6! - ...)).
  V2 ps = splat(1.0 / 1307674368000.0);  // 1/15!
  ps = ps * z - splat(1.0 / 6227020800.0);
  ps = ps * z + splat(1.0 / 39916800.0);
  ps = ps * z - splat(1.0 / 362880.0);
  ps = ps * z + splat(1.0 / 5040.0);
  ps = ps * z - splat(1.0 / 120.0);
  ps = ps * z + splat(1.0 / 6.0);
  const V2 sin_r = r - r * z * ps;
  V2 pc = splat(-1.0 / 87178291200.0);  // -1/14!
  pc = pc * z + splat(1.0 / 479001600.0);
  pc = pc * z - splat(1.0 / 3628800.0);
  pc = pc * z + splat(1.0 / 40320.0);
  pc = pc * z - splat(1.0 / 720.0);
  pc = pc * z + splat(1.0 / 24.0);
  const V2 cos_r = splat(1.0) - splat(0.5) * z + z * z * pc;
  // sin(r + q pi/2): q odd takes cos r; q mod 4 in {2, 3} negates. cos(r + q pi/2) = sin(r + (q +
  // 1) pi/2).
  const U2 n = std::bit_cast<U2>(y);
  const U2 odd = U2{0, 0} - (n & 1ull);  // all ones where q is odd
  const U2 sb = std::bit_cast<U2>(sin_r), cb = std::bit_cast<U2>(cos_r);
  s = std::bit_cast<V2>(((sb & ~odd) | (cb & odd)) ^ ((n & 2ull) << 62));
  c = std::bit_cast<V2>(((cb & ~odd) | (sb & odd)) ^ (((n + 1ull) & 2ull) << 62));
}

// exp of both lanes (W15), clamped to [-700, 700]: x = n ln 2 + r, |r| <= ln 2 / 2, Taylor to r^11
// (remainder below 7e-15 relative), times 2^n built in the exponent bits.
inline V2 exp2v(V2 x) {
  x = blend(x < splat(-700.0), splat(-700.0), x);
  x = blend(x > splat(700.0), splat(700.0), x);
  const V2 y = x * splat(1.0 / std::numbers::ln2) + splat(kRoundShift);
  const V2 k = y - splat(kRoundShift);
  V2 r = x - k * splat(kLn2Hi);
  r -= k * splat(kLn2Lo);
  V2 p = splat(1.0 / 39916800.0);  // 1/11!
  p = p * r + splat(1.0 / 3628800.0);
  p = p * r + splat(1.0 / 362880.0);
  p = p * r + splat(1.0 / 40320.0);
  p = p * r + splat(1.0 / 5040.0);
  p = p * r + splat(1.0 / 720.0);
  p = p * r + splat(1.0 / 120.0);
  p = p * r + splat(1.0 / 24.0);
  p = p * r + splat(1.0 / 6.0);
  p = p * r + splat(0.5);
  p = p * r + splat(1.0);
  p = p * r + splat(1.0);
  const U2 scale = ((std::bit_cast<U2>(y) - std::bit_cast<U2>(splat(kRoundShift))) + 1023ull) << 52;
  return p * std::bit_cast<V2>(scale);
}

void require(bool ok, const char* setting, const char* what, double value) {
  if (!ok) throw InputError(fmt::format("waves: {} must be {}, got {}", setting, what, value));
}

// Integral over x in (0, inf) of x^-5 exp(-1.25 x^-4) gamma^r(x), the JONSWAP shape in units of
// the peak frequency (W7): Simpson's rule on [0.25, 40] (below, the integrand is < 1e-130) plus
// the tail 40^-4 / 4 where the shape is x^-5 to 1e-7 relative.
double jonswap_shape(double x, double gamma) {
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
  return std::pow(x, -5.0) * std::exp(-1.25 * std::pow(x, -4.0)) * std::pow(gamma, r);
}

double jonswap_integral(double gamma) {
  constexpr double a = 0.25, b = 40.0;
  constexpr int n = 40000;  // even
  const double h = (b - a) / n;
  double s = jonswap_shape(a, gamma) + jonswap_shape(b, gamma);
  for (int i = 1; i < n; ++i)
    s += (i % 2 == 1 ? 4.0 : 2.0) * jonswap_shape(a + i * h, gamma);
  return s * h / 3.0 + std::pow(b, -4.0) / 4.0;
}

}  // namespace

double wave_number(double omega, double depth, double gravity) {
  require(std::isfinite(omega) && omega > 0.0, "wave frequency", "positive and finite", omega);
  require(std::isfinite(depth) && depth > 0.0, "water depth", "positive and finite", depth);
  require(std::isfinite(gravity) && gravity > 0.0, "gravity", "positive and finite", gravity);
  // (W1) x tanh x = y with x = k h, y = w^2 h / g. Start: Fenton and McKee (1990).
  const double y = omega * omega * depth / gravity;
  double x = y / std::pow(std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  for (int it = 0; it < 100; ++it) {
    const double th = std::tanh(x);
    const double f = x * th - y;
    const double df = th + x * (1.0 - th * th);
    const double dx = f / df;
    x -= dx;
    if (std::abs(dx) <= 1e-15 * x) break;
  }
  return x / depth;
}

double jonswap_density(double omega, double hs, double tp, double gamma) {
  require(std::isfinite(hs) && hs > 0.0, "height (Hs)", "positive and finite", hs);
  require(std::isfinite(tp) && tp > 0.0, "period (Tp)", "positive and finite", tp);
  require(gamma >= 1.0 && gamma <= 20.0, "gamma", "in [1, 20]", gamma);
  if (!(omega > 0.0)) return 0.0;
  const double wp = two_pi / tp;
  // (W7) S = alpha wp^-5 f(w / wp), f the shape, and m0 = alpha wp^-4 I(gamma) = hs^2 / 16.
  // The integral for the last gamma of this thread (a spectrum is usually sampled at many w).
  thread_local double last_gamma = 0.0, last_integral = 0.0;
  if (gamma != last_gamma) {
    last_integral = jonswap_integral(gamma);
    last_gamma = gamma;
  }
  return hs * hs / 16.0 / (last_integral * wp) * jonswap_shape(omega / wp, gamma);
}

void WaveOptions::validate() const {
  if (kind == WaveKind::None) return;
  require(std::isfinite(height) && height > 0.0,
          kind == WaveKind::Regular ? "height" : "height (Hs)", "positive and finite", height);
  require(std::isfinite(period) && period > 0.0,
          kind == WaveKind::Regular ? "period" : "period (Tp)", "positive and finite", period);
  require(std::isfinite(direction), "direction", "finite", direction);
  require(std::isfinite(phase), "phase", "finite", phase);
  require(std::isfinite(kinematics_step) && kinematics_step >= 0.0, "kinematics_step",
          "non-negative and finite", kinematics_step);
  if (kind == WaveKind::Regular) return;
  if (kind == WaveKind::Jonswap)
    require(gamma >= 1.0 && gamma <= 20.0, "gamma", "in [1, 20]", gamma);
  require(components >= 1 && components <= 100000, "components", "in [1, 100000]", components);
  require(directions >= 1 && directions <= 1000, "directions", "in [1, 1000]", directions);
  if (directions > 1)
    require(std::isfinite(spreading) && spreading > 0.0, "spreading", "positive and finite",
            spreading);
  require(std::isfinite(omega_min) && omega_min >= 0.0, "omega_min", "non-negative and finite",
          omega_min);
  require(std::isfinite(omega_max) && omega_max >= 0.0, "omega_max", "non-negative and finite",
          omega_max);
  const double wp = two_pi / period;
  const double lo = omega_min > 0.0 ? omega_min : 0.5 * wp;
  const double hi = omega_max > 0.0 ? omega_max : 5.0 * wp;
  if (!(hi > lo)) {
    throw InputError(
        fmt::format("waves: omega_max ({} rad/s) must be above omega_min ({} rad/s)", hi, lo));
  }
}

SeaState::SeaState(const WaveOptions& options, double depth, double gravity, double water_density)
    : options_(options), depth_(depth), gravity_(gravity), rho_(water_density) {
  options.validate();
  require(std::isfinite(depth) && depth > 0.0, "water depth", "positive and finite", depth);
  require(std::isfinite(gravity) && gravity > 0.0, "gravity", "positive and finite", gravity);
  const WaveOptions& o = options;
  if (o.kind == WaveKind::Regular) {
    // (W2) one component of amplitude H / 2.
    const double w = two_pi / o.period;
    components_.push_back({0.5 * o.height, w, 0.0, o.direction, o.phase});
  } else if (o.kind != WaveKind::None) {
    const double gamma = o.kind == WaveKind::PiersonMoskowitz ? 1.0 : o.gamma;
    const double wp = two_pi / o.period;
    const double lo = o.omega_min > 0.0 ? o.omega_min : 0.5 * wp;
    const double hi = o.omega_max > 0.0 ? o.omega_max : 5.0 * wp;
    const double dw = (hi - lo) / o.components;
    // (W8) direction weights: cos^(2s) over the mean +- pi/2, normalized to sum to 1.
    std::vector<double> dirs, weights;
    if (o.directions == 1) {
      dirs.push_back(o.direction);
      weights.push_back(1.0);
    } else {
      const double dth = std::numbers::pi / o.directions;
      double total = 0.0;
      for (int m = 0; m < o.directions; ++m) {
        const double rel = -0.5 * std::numbers::pi + (m + 0.5) * dth;
        dirs.push_back(o.direction + rel);
        weights.push_back(std::pow(std::cos(rel), 2.0 * o.spreading));
        total += weights.back();
      }
      for (double& w : weights)
        w /= total;
    }
    // (W9) amplitudes sqrt(2 S(w) dw w_d), phases from std::mt19937_64 (see WaveOptions::seed).
    std::mt19937_64 random(o.seed);
    const double alpha = o.height * o.height / 16.0 / jonswap_integral(gamma);  // S = alpha/wp f
    for (std::size_t m = 0; m < dirs.size(); ++m) {
      for (int j = 0; j < o.components; ++j) {
        const double w = lo + (j + 0.5) * dw;
        const double s = alpha / wp * jonswap_shape(w / wp, gamma);
        const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;
        components_.push_back({std::sqrt(2.0 * s * dw * weights[m]), w, 0.0, dirs[m], two_pi * u});
      }
    }
  }
  finish();
}

SeaState SeaState::from_components(std::vector<WaveComponent> components, double depth,
                                   double gravity, double water_density,
                                   const WaveOptions& options) {
  SeaState s;
  s.options_ = options;
  s.options_.kind = WaveKind::None;
  require(std::isfinite(options.kinematics_step) && options.kinematics_step >= 0.0,
          "kinematics_step", "non-negative and finite", options.kinematics_step);
  require(std::isfinite(depth) && depth > 0.0, "water depth", "positive and finite", depth);
  require(std::isfinite(gravity) && gravity > 0.0, "gravity", "positive and finite", gravity);
  for (const WaveComponent& c : components) {
    require(std::isfinite(c.amplitude) && c.amplitude >= 0.0, "component amplitude",
            "non-negative and finite", c.amplitude);
    require(std::isfinite(c.omega) && c.omega > 0.0, "component frequency", "positive and finite",
            c.omega);
    require(std::isfinite(c.direction), "component direction", "finite", c.direction);
    require(std::isfinite(c.phase), "component phase", "finite", c.phase);
  }
  s.components_ = std::move(components);
  s.depth_ = depth;
  s.gravity_ = gravity;
  s.rho_ = water_density;
  s.finish();
  return s;
}

void SeaState::finish() {
  double w_max = 0.0;
  for (WaveComponent& c : components_) {
    c.k = wave_number(c.omega, depth_, gravity_);
    w_max = std::max(w_max, c.omega);
  }
  std::stable_sort(components_.begin(), components_.end(),
                   [](const WaveComponent& a, const WaveComponent& b) { return a.k < b.k; });
  max_elevation_ = 0.0;
  for (std::vector<double>* v : {&k_, &kx_, &ky_, &w_, &phase_, &amp_, &aw_, &aw2_, &aw3_,
                                 &cos_dir_, &sin_dir_, &decay_, &inv_sinh_, &inv_cosh_})
    v->clear();
  for (const WaveComponent& c : components_) {
    max_elevation_ += c.amplitude;
    const double cd = std::cos(c.direction), sd = std::sin(c.direction);
    k_.push_back(c.k);
    kx_.push_back(c.k * cd);
    ky_.push_back(c.k * sd);
    w_.push_back(c.omega);
    phase_.push_back(c.phase);
    amp_.push_back(c.amplitude);
    aw_.push_back(c.amplitude * c.omega);
    aw2_.push_back(c.amplitude * c.omega * c.omega);
    aw3_.push_back(c.amplitude * c.omega * c.omega * c.omega);
    cos_dir_.push_back(cd);
    sin_dir_.push_back(sd);
    const double e = std::exp(-2.0 * c.k * depth_);
    decay_.push_back(e);
    inv_sinh_.push_back(-1.0 / std::expm1(-2.0 * c.k * depth_));
    inv_cosh_.push_back(1.0 / (1.0 + e));
  }
  if (components_.size() % 2 == 1) {  // a zero-amplitude pad with the largest k (order kept)
    for (std::vector<double>* v :
         {&k_, &kx_, &ky_, &w_, &decay_, &inv_sinh_, &inv_cosh_, &cos_dir_, &sin_dir_})
      v->push_back(v->back());
    for (std::vector<double>* v : {&phase_, &amp_, &aw_, &aw2_, &aw3_})
      v->push_back(0.0);
  }
  kinematics_step_ = options_.kinematics_step > 0.0 ? options_.kinematics_step
                     : w_max > 0.0                  ? two_pi / w_max / 8.0
                                                    : 1.0;
}

std::size_t SeaState::live_components(double z_eval) const {
  const std::size_t n = components_.size();
  if (!(z_eval > -std::numeric_limits<double>::infinity())) return 0;
  if (z_eval >= 0.0) return n;
  // Live: k z_eval >= -decay_cutoff, a prefix since k ascends.
  const double k_max = decay_cutoff / -z_eval;
  return static_cast<std::size_t>(
      std::upper_bound(k_.begin(), k_.begin() + static_cast<long>(n), k_max) - k_.begin());
}

// (W2-W5) per component, with E = exp(k z), F = exp(-2 k (z + h)):
//   cosh k(z+h) / sinh kh = E (1 + F) / (1 - exp(-2kh)), sinh k(z+h) / sinh kh = E (1 - F) / (...),
//   cosh k(z+h) / cosh kh = E (1 + F) / (1 + exp(-2kh)),
// overflow-free at any depth and accurate in shallow water (expm1); E F = exp(-2kh) / E. Pairs of
// components at a time (W15); a pair that straddles the cut-off takes its second component too.
template <bool Rates, bool Pressure>
void SeaState::sum(const Eigen::Vector3d& r, double z_eval, double t, FluidSample& out,
                   double* pressure, bool with_elevation) const {
  V2 vx{}, vy{}, vz{}, ax{}, ay{}, az{}, jx{}, jy{}, jz{}, p{}, eta{}, eta_rate{};
  const std::size_t n = k_.size();  // even
  const std::size_t live = std::min(n, (live_components(z_eval) + 1) / 2 * 2);
  const V2 X = splat(r.x()), Y = splat(r.y()), T = splat(t), Z = splat(z_eval);
  for (std::size_t j = 0; j < live; j += 2) {
    const V2 psi = load2(&kx_[j]) * X + load2(&ky_[j]) * Y - load2(&w_[j]) * T + load2(&phase_[j]);
    V2 sp, cp;
    sincos2(psi, sp, cp);
    const V2 e = exp2v(load2(&k_[j]) * Z);
    const V2 ef = load2(&decay_[j]) / e;
    const V2 inv_sinh = load2(&inv_sinh_[j]);
    const V2 ch = (e + ef) * inv_sinh, sh = (e - ef) * inv_sinh;
    const V2 cd = load2(&cos_dir_[j]), sd = load2(&sin_dir_[j]);
    const V2 aw = load2(&aw_[j]), aw2 = load2(&aw2_[j]);
    const V2 uh = aw * ch * cp, ah = aw2 * ch * sp;
    vx += uh * cd;  // (W3)
    vy += uh * sd;
    vz += aw * sh * sp;
    ax += ah * cd;  // (W4)
    ay += ah * sd;
    az -= aw2 * sh * cp;
    if constexpr (Rates) {
      const V2 aw3 = load2(&aw3_[j]);
      const V2 jh = aw3 * ch * cp;
      jx -= jh * cd;
      jy -= jh * sd;
      jz -= aw3 * sh * sp;
    }
    if (with_elevation) {
      eta += load2(&amp_[j]) * cp;  // (W2)
      if constexpr (Rates) eta_rate += aw * sp;
    }
    if constexpr (Pressure) p += load2(&amp_[j]) * (e + ef) * load2(&inv_cosh_[j]) * cp;  // (W5)
  }
  if (with_elevation) {
    for (std::size_t j = live; j < n; j += 2) {
      const V2 psi =
          load2(&kx_[j]) * X + load2(&ky_[j]) * Y - load2(&w_[j]) * T + load2(&phase_[j]);
      V2 sp, cp;
      sincos2(psi, sp, cp);
      eta += load2(&amp_[j]) * cp;
      if constexpr (Rates) eta_rate += load2(&aw_[j]) * sp;
    }
  }
  out.velocity = {lanes_sum(vx), lanes_sum(vy), lanes_sum(vz)};
  out.acceleration = {lanes_sum(ax), lanes_sum(ay), lanes_sum(az)};
  out.jerk = {lanes_sum(jx), lanes_sum(jy), lanes_sum(jz)};
  if (with_elevation) {
    out.elevation = lanes_sum(eta);
    out.elevation_rate = lanes_sum(eta_rate);
  }
  if constexpr (Pressure) *pressure = rho_ * gravity_ * lanes_sum(p);
}

double SeaState::elevation(double x, double y, double t) const {
  FluidSample s;
  sum<false, false>(Eigen::Vector3d(x, y, 0.0), -std::numeric_limits<double>::infinity(), t, s,
                    nullptr, true);
  return s.elevation;
}

double SeaState::stretched(double z, double eta) const {
  double z_eval = z;
  if (options_.stretching == WaveStretching::Vertical) {
    z_eval = std::min(z, 0.0);
  } else if (options_.stretching == WaveStretching::Wheeler) {
    z_eval = depth_ * (z - eta) / (depth_ + eta);  // (W6)
  }
  return std::max(z_eval, -depth_);
}

void SeaState::sample(const Eigen::Vector3d& r, double t, FluidSample& out) const {
  out = FluidSample{};
  if (components_.empty()) return;
  const double z = r.z();
  // The elevation is needed where the surface can reach the point (above -max_elevation) and,
  // for Wheeler stretching, wherever the stretched point can be shallow enough to matter.
  const bool reaches = z > -max_elevation_;
  if (options_.stretching == WaveStretching::Wheeler) {
    const double shallowest =
        depth_ * (z + max_elevation_) / std::max(depth_ - max_elevation_, 1e-9 * depth_);
    if (!reaches && components_.front().k * std::min(shallowest, 0.0) < -decay_cutoff) return;
    FluidSample eta;  // elevation only
    sum<true, false>(r, -std::numeric_limits<double>::infinity(), t, eta, nullptr, true);
    if (z > eta.elevation) {
      out.elevation = eta.elevation;
      out.elevation_rate = eta.elevation_rate;
      return;
    }
    sum<true, false>(r, stretched(z, eta.elevation), t, out, nullptr, false);
    out.elevation = eta.elevation;
    out.elevation_rate = eta.elevation_rate;
    return;
  }
  sum<true, false>(r, stretched(z, 0.0), t, out, nullptr, reaches);
  if (reaches && z > out.elevation) {  // out of the water: no kinematics
    const double eta = out.elevation, rate = out.elevation_rate;
    out = FluidSample{};
    out.elevation = eta;
    out.elevation_rate = rate;
  }
}

FluidKinematics SeaState::kinematics(const Eigen::Vector3d& r, double t) const {
  FluidKinematics k;
  if (components_.empty()) return k;
  k.elevation = elevation(r.x(), r.y(), t);
  if (r.z() > k.elevation) return k;
  FluidSample s;
  sum<false, true>(r, stretched(r.z(), k.elevation), t, s, &k.pressure, false);
  k.velocity = s.velocity;
  k.acceleration = s.acceleration;
  return k;
}

namespace {
// A sample packed as WaveTrack keeps it: values (velocity, acceleration, elevation, 0), then their
// rates (acceleration, jerk, elevation rate, 0).
void pack(const FluidSample& f, double* p) {
  const double v[2 * WaveTrack::kWidth] = {
      f.velocity.x(),     f.velocity.y(),     f.velocity.z(),     f.acceleration.x(),
      f.acceleration.y(), f.acceleration.z(), f.elevation,        0.0,
      f.acceleration.x(), f.acceleration.y(), f.acceleration.z(), f.jerk.x(),
      f.jerk.y(),         f.jerk.z(),         f.elevation_rate,   0.0};
  std::memcpy(p, v, sizeof v);
}
}  // namespace

void WaveTrack::update(const SeaState& sea, double t, const Eigen::Vector3d* r,
                       const Eigen::Vector3d* v, std::size_t n, bool with_elevation) {
  constexpr std::size_t w = kWidth;
  const double step = sea.kinematics_step();
  const bool sized = out_.size() == w * n;
  if (!sized) {
    s0_.assign(2 * w * n, 0.0);
    s1_.assign(2 * w * n, 0.0);
    out_.assign(w * n, 0.0);
  }
  if (!sized || !(t >= t0_ && t <= t1_)) {
    // (W10) the grid interval [i step, (i + 1) step] holding t.
    const long index = static_cast<long>(std::floor(t / step));
    const double t0 = static_cast<double>(index) * step, t1 = static_cast<double>(index + 1) * step;
    const bool next = sized && index == index_ + 1 && t1_ >= t0_;
    FluidSample f;
    if (next) {
      s0_.swap(s1_);
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        sea.sample(r[i] + v[i] * (t0 - t), t0, f);
        pack(f, &s0_[2 * w * i]);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      sea.sample(r[i] + v[i] * (t1 - t), t1, f);
      pack(f, &s1_[2 * w * i]);
    }
    index_ = index;
    t0_ = t0;
    t1_ = t1;
  }
  // Cubic Hermite on [t0, t1] with the rates as slopes, two values at a time (W10).
  const double h = t1_ - t0_;
  const double s = (t - t0_) / h, s2 = s * s, s3 = s2 * s;
  const V2 h00 = splat(2.0 * s3 - 3.0 * s2 + 1.0), h10 = splat((s3 - 2.0 * s2 + s) * h),
           h01 = splat(-2.0 * s3 + 3.0 * s2), h11 = splat((s3 - s2) * h);
  const std::size_t lanes = with_elevation ? w : 6;  // the elevation and pad in the last pair
  const double* a = s0_.data();
  const double* b = s1_.data();
  double* o = out_.data();
  for (std::size_t i = 0; i < n; ++i, a += 2 * w, b += 2 * w, o += w) {
    for (std::size_t c = 0; c < lanes; c += 2) {
      const V2 x =
          h00 * load2(a + c) + h10 * load2(a + w + c) + h01 * load2(b + c) + h11 * load2(b + w + c);
      std::memcpy(o + c, &x, sizeof x);
    }
  }
}

std::size_t WaveTrack::memory() const {
  return sizeof(*this) + (s0_.capacity() + s1_.capacity() + out_.capacity()) * sizeof(double);
}

void WaveTrack::save(std::vector<double>& out) const {
  out.push_back(static_cast<double>(index_));
  out.push_back(t0_);
  out.push_back(t1_);
  out.push_back(static_cast<double>(size()));
  out.insert(out.end(), s0_.begin(), s0_.end());
  out.insert(out.end(), s1_.begin(), s1_.end());
}

std::size_t WaveTrack::restore(const std::vector<double>& in, std::size_t at) {
  if (in.size() < at + 4) throw InputError("wave track: its state is cut short");
  const double index = in[at], nodes = in[at + 3];
  if (!(std::abs(index) < 0x1p52) || index != std::floor(index) || !(nodes >= 0.0) || nodes > 1e9 ||
      nodes != std::floor(nodes))
    throw InputError("wave track: bad grid index or node count in its state");
  const auto n = static_cast<std::size_t>(nodes);
  const std::size_t samples = 2 * kWidth * n;
  if (in.size() - at - 4 < 2 * samples) throw InputError("wave track: its state is cut short");
  index_ = static_cast<long>(index);
  t0_ = in[at + 1];
  t1_ = in[at + 2];
  const auto begin = in.begin() + static_cast<long>(at + 4);
  s0_.assign(begin, begin + static_cast<long>(samples));
  s1_.assign(begin + static_cast<long>(samples), begin + static_cast<long>(2 * samples));
  out_.assign(kWidth * n, 0.0);
  return at + 4 + 2 * samples;
}

}  // namespace moorsim
