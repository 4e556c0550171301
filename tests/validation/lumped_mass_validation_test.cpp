// Closed-form checks of the lumped-mass model: the natural frequencies of a taut line (paper eq. 1
// and 2) measured from free vibration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "moorsim/dynamics.hpp"

namespace moorsim {
namespace {

constexpr double kFrequencyRtol = 0.02;  // the criterion (2% of eq. 1 and 2 at N = 40)

struct TautLine {
  double length = 100.0;  // unstretched, m
  double span = 101.0;    // distance between the fixed ends, m
  double ea = 1.0e7;      // N
  double mass = 10.0;     // kg/m
  int segments = 40;
};

// A horizontal line between two fixed points in vacuum without gravity (gravity 1e-12 m/s^2, no
// water).
System taut_system(const TautLine& t) {
  System s;
  s.environment.depth = 1000.0;
  s.environment.gravity = 1e-12;
  s.environment.water_density = 0.0;
  LineType type;
  type.name = "taut";
  type.diameter = 0.05;
  type.mass_per_length = t.mass;
  type.axial_stiffness = t.ea;
  s.line_types.push_back(type);
  Point a, b;
  a.id = 1;
  a.position = {0.0, 0.0, -100.0};
  b.id = 2;
  b.position = {t.span, 0.0, -100.0};
  s.points = {a, b};
  Line l;
  l.id = 1;
  l.anchor = 0;
  l.fairlead = 1;
  l.unstretched_length = t.length;
  l.segments = t.segments;
  s.lines.push_back(l);
  return s;
}

// Frequency of a signal from the mean spacing of its upward zero crossings (linear interpolation
// between samples).
double zero_crossing_frequency(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < y.size(); ++k) {
    if (y[k - 1] < 0.0 && y[k] >= 0.0)
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * -y[k - 1] / (y[k] - y[k - 1]));
  }
  if (crossings.size() < 2) return 0.0;
  return (crossings.size() - 1) / (crossings.back() - crossings.front());
}

// Free vibration from the first mode shape, transverse (along y) or longitudinal (along x),
// amplitude `amp`.
double measured_frequency(const TautLine& t, bool transverse, double amp, double duration) {
  DynamicsOptions o;
  o.time_step = 2e-4;
  o.scheme = TimeScheme::RK4;
  o.ic_max_time = 0.0;
  const DynamicModel model(taut_system(t), o);
  DynamicState st = model.make_state({});
  const int n = t.segments;
  for (int i = 1; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    Eigen::Vector3d r(t.span * s, 0.0, -100.0);
    if (transverse) {
      r.y() += amp * std::sin(std::numbers::pi * s);
    } else {
      r.x() += amp * std::sin(std::numbers::pi * s);
    }
    st.x.segment<3>(3 * (i - 1)) = r;
  }
  model.evaluate(st);
  std::vector<double> times, signal;
  const double dt = 1e-3;
  const int mid = n / 2;
  for (int k = 0; k * dt < duration; ++k) {
    model.step(st, {}, dt);
    times.push_back(st.time);
    const Eigen::Vector3d r = st.node_positions[0][static_cast<std::size_t>(mid)];
    signal.push_back(transverse ? r.y() : r.x() - 0.5 * t.span);
  }
  return zero_crossing_frequency(times, signal);
}

TEST(LumpedMassValidation, TautLineTransverseFrequency) {
  const TautLine t;
  const double tension = t.ea * (t.span / t.length - 1.0);
  // eq. 1 with the stretched length between the ends and the mass per stretched length.
  const double mu = t.mass * t.length / t.span;
  const double expected = 1.0 / (2.0 * t.span) * std::sqrt(tension / mu);
  const double f = measured_frequency(t, true, 0.05, 6.0 / expected);
  std::printf("taut line N=%d: transverse f1 %.6f Hz, eq. 1 %.6f Hz, error %.3f%%\n", t.segments, f,
              expected, 100.0 * (f / expected - 1.0));
  EXPECT_NEAR(f, expected, kFrequencyRtol * expected)
      << "transverse f1 " << f << " Hz, eq. 1 " << expected;
}

TEST(LumpedMassValidation, TautLineLongitudinalFrequency) {
  const TautLine t;
  // eq. 2 on the unstretched line (the material coordinate of the longitudinal wave).
  const double expected = 1.0 / (2.0 * t.length) * std::sqrt(t.ea / t.mass);
  const double f = measured_frequency(t, false, 0.05, 8.0 / expected);
  std::printf("taut line N=%d: longitudinal f1 %.6f Hz, eq. 2 %.6f Hz, error %.3f%%\n", t.segments,
              f, expected, 100.0 * (f / expected - 1.0));
  EXPECT_NEAR(f, expected, kFrequencyRtol * expected)
      << "longitudinal f1 " << f << " Hz, eq. 2 " << expected;
}

}  // namespace
}  // namespace moorsim
