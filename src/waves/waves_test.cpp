#include "moorsim/waves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace moorsim {
namespace {

constexpr double g = 9.80665;
constexpr double pi = std::numbers::pi;

TEST(Waves, DispersionRootsAtAllDepths) {
  // The residual of w^2 = g k tanh(kh), relative, from very shallow to very deep water.
  for (const double h : {0.5, 5.0, 50.0, 320.0, 4000.0, 1e5}) {
    for (const double w : {0.01, 0.1, 0.5, 1.0, 3.0, 10.0}) {
      const double k = wave_number(w, h, g);
      EXPECT_NEAR(g * k * std::tanh(k * h) / (w * w), 1.0, 1e-14) << "h " << h << " w " << w;
    }
  }
  // Limits: deep water k = w^2 / g; shallow water k = w / sqrt(g h) (1 + (kh)^2 / 6 + ...).
  EXPECT_NEAR(wave_number(2.0, 1000.0, g), 4.0 / g, 1e-15);
  const double k = wave_number(0.01, 10.0, g);
  const double k0 = 0.01 / std::sqrt(g * 10.0);
  EXPECT_NEAR(k / k0, 1.0 + (k0 * 10.0) * (k0 * 10.0) / 6.0, 1e-9);
  EXPECT_THROW(wave_number(0.0, 10.0, g), InputError);
  EXPECT_THROW(wave_number(1.0, -1.0, g), InputError);
}

// Airy kinematics against the textbook hyperbolic forms at kh shallow, intermediate and deep.
TEST(Waves, RegularAiryMatchesClosedForms) {
  for (const double kh_target : {0.15, 1.2, 6.0}) {
    const double h = 50.0;
    const double k_target = kh_target / h;
    const double w = std::sqrt(g * k_target * std::tanh(kh_target));
    WaveOptions o;
    o.kind = WaveKind::Regular;
    o.height = 2.4;
    o.period = 2.0 * pi / w;
    o.direction = 0.7;
    o.phase = 0.3;
    o.stretching = WaveStretching::None;
    const SeaState sea(o, h, g, 1025.0);
    ASSERT_EQ(sea.components().size(), 1u);
    const double k = sea.components()[0].k, a = 1.2;
    EXPECT_NEAR(k, k_target, 1e-12 * k_target);
    const double scale = a * w * w;  // the acceleration scale
    for (const double z : {-h, -0.7 * h, -0.3 * h, -1.0, 0.0}) {
      for (const double t : {0.0, 1.3, 7.7}) {
        const Eigen::Vector3d r(12.0, -31.0, z);
        const double psi = k * (r.x() * std::cos(0.7) + r.y() * std::sin(0.7)) - w * t + 0.3;
        const double ch = std::cosh(k * (z + h)) / std::sinh(k * h);
        const double sh = std::sinh(k * (z + h)) / std::sinh(k * h);
        const double cc = std::cosh(k * (z + h)) / std::cosh(k * h);
        const FluidKinematics kin = sea.kinematics(r, t);
        if (z > kin.elevation) continue;
        EXPECT_NEAR(kin.elevation, a * std::cos(psi), 1e-12);
        const double uh = a * w * ch * std::cos(psi), ah = a * w * w * ch * std::sin(psi);
        EXPECT_NEAR(kin.velocity.x(), uh * std::cos(0.7), 1e-10 * a * w);
        EXPECT_NEAR(kin.velocity.y(), uh * std::sin(0.7), 1e-10 * a * w);
        EXPECT_NEAR(kin.velocity.z(), a * w * sh * std::sin(psi), 1e-10 * a * w);
        EXPECT_NEAR(kin.acceleration.x(), ah * std::cos(0.7), 1e-10 * scale);
        EXPECT_NEAR(kin.acceleration.y(), ah * std::sin(0.7), 1e-10 * scale);
        EXPECT_NEAR(kin.acceleration.z(), -a * w * w * sh * std::cos(psi), 1e-10 * scale);
        EXPECT_NEAR(kin.pressure, 1025.0 * g * a * cc * std::cos(psi), 1e-10 * 1025.0 * g * a);
        // The acceleration is the time derivative of the velocity (central difference).
        const double dt = 1e-5;
        const Eigen::Vector3d du =
            (sea.kinematics(r, t + dt).velocity - sea.kinematics(r, t - dt).velocity) / (2 * dt);
        EXPECT_NEAR((du - kin.acceleration).norm(), 0.0, 1e-6 * scale);
      }
    }
  }
}

TEST(Waves, StretchingAboveStillWater) {
  WaveOptions o;
  o.kind = WaveKind::Regular;
  o.height = 4.0;
  o.period = 8.0;
  const double h = 100.0;
  // At t = 0, x = 0 the crest (eta = 2 m) is above the origin.
  o.stretching = WaveStretching::Vertical;
  const SeaState vertical(o, h, g);
  const auto at = [](const SeaState& s, double z) {
    return s.kinematics(Eigen::Vector3d(0.0, 0.0, z), 0.0);
  };
  EXPECT_NEAR(vertical.elevation(0.0, 0.0, 0.0), 2.0, 1e-12);
  EXPECT_EQ(at(vertical, 1.5).velocity, at(vertical, 0.0).velocity);  // held above z = 0
  EXPECT_EQ(at(vertical, 2.5).velocity.norm(), 0.0);                  // out of the water
  o.stretching = WaveStretching::Wheeler;
  const SeaState wheeler(o, h, g);
  o.stretching = WaveStretching::None;
  const SeaState linear(o, h, g);
  // Wheeler: the surface takes the still-water surface's kinematics, the seabed keeps its own.
  EXPECT_NEAR((at(wheeler, 2.0).velocity - at(linear, 0.0).velocity).norm(), 0.0, 1e-12);
  EXPECT_NEAR((at(wheeler, -h).velocity - at(linear, -h).velocity).norm(), 0.0, 1e-12);
  const double z_mid = -40.0, z_map = h * (z_mid - 2.0) / (h + 2.0);
  EXPECT_NEAR((at(wheeler, z_mid).velocity - at(linear, z_map).velocity).norm(), 0.0, 1e-12);
  // Linear (no stretching) grows above z = 0.
  EXPECT_GT(at(linear, 1.5).velocity.norm(), at(linear, 0.0).velocity.norm());
}

WaveOptions jonswap(std::uint64_t seed) {
  WaveOptions o;
  o.kind = WaveKind::Jonswap;
  o.height = 6.0;
  o.period = 10.0;
  o.gamma = 3.3;
  o.direction = 0.4;
  o.seed = seed;
  return o;
}

TEST(Waves, JonswapNormalization) {
  // The shape's integral for gamma = 1 is 1/5 exactly; the density integrates to Hs^2 / 16.
  for (const double gamma : {1.0, 3.3, 7.0}) {
    double m0 = 0.0;
    const double dw = 1e-3;
    for (double w = 0.5 * dw; w < 30.0; w += dw)
      m0 += jonswap_density(w, 6.0, 10.0, gamma) * dw;
    EXPECT_NEAR(m0, 36.0 / 16.0, 1e-6 * 36.0 / 16.0) << gamma;
  }
  EXPECT_THROW(jonswap_density(1.0, 6.0, 10.0, 0.5), InputError);
}

// A record of one repetition period 2 pi / dw at a point: its Hs and its band energies (10 bins a
// band, by a DFT at the component frequencies) against the target spectrum.
TEST(Waves, IrregularSeaMatchesItsSpectrum) {
  for (const WaveKind kind : {WaveKind::Jonswap, WaveKind::PiersonMoskowitz}) {
    WaveOptions o = jonswap(7);
    o.kind = kind;
    const SeaState sea(o, 320.0, g);
    ASSERT_EQ(sea.components().size(), 200u);
    const double wp = 2.0 * pi / o.period, lo = 0.5 * wp, hi = 5.0 * wp;
    const double dw = (hi - lo) / 200.0, record = 2.0 * pi / dw, dt = 0.2;
    const int samples = static_cast<int>(record / dt);
    std::vector<double> eta(static_cast<std::size_t>(samples));
    double var = 0.0;
    for (int i = 0; i < samples; ++i) {
      eta[static_cast<std::size_t>(i)] = sea.elevation(30.0, 40.0, i * dt);
      var += eta[static_cast<std::size_t>(i)] * eta[static_cast<std::size_t>(i)];
    }
    var /= samples;
    // Hs within 1% of the target (tolerance of the issue; the cut-off at 5 wp loses about 0.1%).
    EXPECT_NEAR(4.0 * std::sqrt(var), o.height, 0.01 * o.height);
    const double gamma = kind == WaveKind::Jonswap ? o.gamma : 1.0;
    const double m0 = o.height * o.height / 16.0;
    int checked = 0;
    for (int band = 0; band < 20; ++band) {
      double measured = 0.0, target = 0.0;
      for (int j = 10 * band; j < 10 * band + 10; ++j) {
        const double w = lo + (j + 0.5) * dw;
        double re = 0.0, im = 0.0;
        for (int i = 0; i < samples; ++i) {
          re += eta[static_cast<std::size_t>(i)] * std::cos(w * i * dt);
          im += eta[static_cast<std::size_t>(i)] * std::sin(w * i * dt);
        }
        const double amp = 2.0 / samples * std::hypot(re, im);
        measured += 0.5 * amp * amp;
        for (int q = 0; q < 100; ++q)  // the target over the bin by the midpoint rule
          target +=
              jonswap_density(w - 0.5 * dw + (q + 0.5) * dw / 100, o.height, o.period, gamma) * dw /
              100;
      }
      if (target < 0.01 * m0) continue;
      ++checked;
      EXPECT_NEAR(measured / target, 1.0, 0.05) << "band " << band;
    }
    EXPECT_GE(checked, 4);
  }
}

TEST(Waves, SeedsReproduceAndDiffer) {
  const SeaState a(jonswap(11), 320.0, g), b(jonswap(11), 320.0, g), c(jonswap(12), 320.0, g);
  ASSERT_EQ(a.components().size(), b.components().size());
  for (std::size_t j = 0; j < a.components().size(); ++j) {
    EXPECT_EQ(std::memcmp(&a.components()[j], &b.components()[j], sizeof(WaveComponent)), 0);
  }
  int same = 0;
  for (int i = 0; i < 100; ++i) {
    const double ea = a.elevation(0.0, 0.0, i * 0.7), eb = b.elevation(0.0, 0.0, i * 0.7);
    EXPECT_EQ(std::memcmp(&ea, &eb, sizeof ea), 0);
    same += a.elevation(0.0, 0.0, i * 0.7) == c.elevation(0.0, 0.0, i * 0.7);
  }
  EXPECT_EQ(same, 0);
  // Phases uniform in [0, 2 pi).
  double mean = 0.0;
  for (const WaveComponent& w : a.components()) {
    EXPECT_GE(w.phase, 0.0);
    EXPECT_LT(w.phase, 2.0 * pi);
    mean += w.phase / static_cast<double>(a.components().size());
  }
  EXPECT_NEAR(mean, pi, 0.5);  // 200 uniform phases: standard error 0.13
}

TEST(Waves, ShortCrestedKeepsTheEnergy) {
  WaveOptions o = jonswap(3);
  o.directions = 9;
  o.spreading = 2.0;
  const SeaState sea(o, 320.0, g);
  ASSERT_EQ(sea.components().size(), 1800u);
  double m0 = 0.0, mean_dir = 0.0;
  for (const WaveComponent& w : sea.components()) {
    m0 += 0.5 * w.amplitude * w.amplitude;
    mean_dir += 0.5 * w.amplitude * w.amplitude * w.direction;
  }
  EXPECT_NEAR(4.0 * std::sqrt(m0), o.height, 0.01 * o.height);
  EXPECT_NEAR(mean_dir / m0, o.direction, 1e-12);  // symmetric spreading
}

TEST(Waves, BadSettingsAreNamed) {
  const auto message = [](WaveOptions o) {
    try {
      o.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  WaveOptions o = jonswap(1);
  EXPECT_EQ(message(o), "no error");
  o.height = 0.0;
  EXPECT_NE(message(o).find("height (Hs)"), std::string::npos) << message(o);
  o = jonswap(1);
  o.period = -1.0;
  EXPECT_NE(message(o).find("period (Tp)"), std::string::npos) << message(o);
  o = jonswap(1);
  o.gamma = 0.9;
  EXPECT_NE(message(o).find("gamma"), std::string::npos) << message(o);
  o.gamma = 21.0;
  EXPECT_NE(message(o).find("gamma"), std::string::npos) << message(o);
  o = jonswap(1);
  o.direction = std::nan("");
  EXPECT_NE(message(o).find("direction"), std::string::npos) << message(o);
  o = jonswap(1);
  o.omega_min = 3.0;
  o.omega_max = 2.0;
  EXPECT_NE(message(o).find("omega_max"), std::string::npos) << message(o);
  o = jonswap(1);
  o.directions = 3;
  o.spreading = 0.0;
  EXPECT_NE(message(o).find("spreading"), std::string::npos) << message(o);
  o = jonswap(1);
  o.kind = WaveKind::Regular;
  o.height = -2.0;
  EXPECT_NE(message(o).find("waves: height must be"), std::string::npos) << message(o);
}

// (W15) The pairwise sums' own sine and cosine against libm's: the elevation of 41 components (an
// odd count: one zero-amplitude pad) at phases up to 1e5 rad. Tolerance 1e-10 of the amplitudes'
// sum: at |psi| = 1e5 the phase itself is rounded to about 1e-11 rad, differently in the two sums.
TEST(Waves, ElevationHoldsAtLargePhases) {
  std::vector<WaveComponent> components;
  for (int j = 0; j < 41; ++j)
    components.push_back({0.1 + 0.01 * j, 0.3 + 0.07 * j, 0.0, 0.1 * j, 0.37 * j});
  const SeaState sea = SeaState::from_components(components, 200.0, g, 1025.0);
  double amplitudes = 0.0;
  for (const WaveComponent& c : sea.components())
    amplitudes += c.amplitude;
  const double where[5][3] = {
      {0.0, 0.0, 0.0}, {1e3, -20.0, 7.5}, {-4e3, 300.0, 1e3}, {2e4, 5.0, 3e4}, {-7.0, 3e3, 2.9e4}};
  for (const auto& p : where) {
    double exact = 0.0;
    for (const WaveComponent& c : sea.components()) {
      exact += c.amplitude *
               std::cos(c.k * (p[0] * std::cos(c.direction) + p[1] * std::sin(c.direction)) -
                        c.omega * p[2] + c.phase);
    }
    EXPECT_NEAR(sea.elevation(p[0], p[1], p[2]), exact, 1e-10 * amplitudes)
        << p[0] << ", " << p[1] << ", t = " << p[2];
  }
}

// The time grid of the line nodes against the exact kinematics, a node at rest and one moving.
TEST(Waves, TrackInterpolatesBetweenGridTimes) {
  WaveOptions o = jonswap(5);
  o.components = 50;
  const SeaState sea(o, 320.0, g);
  const double w_max = 5.0 * 2.0 * pi / o.period;
  EXPECT_NEAR(sea.kinematics_step(), 2.0 * pi / (w_max - 4.5 * 2 * pi / o.period / 100) / 8.0,
              1e-12);
  WaveTrack track;
  const Eigen::Vector3d v(0.3, 0.0, 0.1);
  double worst_u = 0.0, worst_a = 0.0, worst_eta = 0.0, scale_u = 0.0, scale_a = 0.0;
  for (int i = 0; i < 400; ++i) {
    const double t = 0.037 * i;
    const Eigen::Vector3d r[2] = {Eigen::Vector3d(5.0, 2.0, -3.0),
                                  Eigen::Vector3d(1.0, 0.0, -8.0) + v * t};
    const Eigen::Vector3d vel[2] = {Eigen::Vector3d::Zero(), v};
    track.update(sea, t, r, vel, 2);
    for (int n = 0; n < 2; ++n) {
      const FluidKinematics exact = sea.kinematics(r[n], t);
      worst_u = std::max(worst_u, (track.velocity(n) - exact.velocity).norm());
      worst_a = std::max(worst_a, (track.acceleration(n) - exact.acceleration).norm());
      worst_eta = std::max(worst_eta, std::abs(track.elevation(n) - exact.elevation));
      scale_u = std::max(scale_u, exact.velocity.norm());
      scale_a = std::max(scale_a, exact.acceleration.norm());
    }
  }
  // Cubic Hermite at 8 points per shortest period: error ~ (w dt)^4 / 384 ~ 1e-3 of the shortest
  // component's amplitude; 1% of the largest value bounds it with margin for the moving node.
  EXPECT_LT(worst_u, 0.01 * scale_u);
  EXPECT_LT(worst_a, 0.01 * scale_a);
  EXPECT_LT(worst_eta, 0.01 * o.height);
  EXPECT_GT(track.memory(), 0u);
}

}  // namespace
}  // namespace moorsim
