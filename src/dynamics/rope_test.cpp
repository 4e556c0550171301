// The synthetic-rope models of the lumped-mass segments (docs/theory.md, Section 22; rope.hpp)
// against closed forms written out here: a SYROPE segment under a slow strain history follows the
// working curve of its largest mean tension and, beyond it, the original working curve; under a
// fast small cycle it is as stiff as its fast spring; a damping table gives its force at the
// strain rate, mirrored for compression.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"

namespace moorsim {
namespace {

// The original working curve of the tests: T = 6e7 e + 5e8 e^2 N at 31 strains up to 6 %.
std::vector<TensionStrainPoint> test_owc() {
  std::vector<TensionStrainPoint> c;
  for (int k = 0; k <= 30; ++k) {
    const double e = 0.002 * k;
    c.push_back({e, 6e7 * e + 5e8 * e * e});
  }
  return c;
}

// The OWC's tension at a strain and strain at a tension, piecewise linear (the model's definition).
double owc_tension(const std::vector<TensionStrainPoint>& c, double e) {
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (e <= c[k].strain) {
      return c[k - 1].tension + (c[k].tension - c[k - 1].tension) * (e - c[k - 1].strain) /
                                    (c[k].strain - c[k - 1].strain);
    }
  }
  return c.back().tension;
}
double owc_strain(const std::vector<TensionStrainPoint>& c, double t) {
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (t <= c[k].tension) {
      return c[k - 1].strain + (c[k].strain - c[k - 1].strain) * (t - c[k - 1].tension) /
                                   (c[k].tension - c[k - 1].tension);
    }
  }
  return c.back().strain;
}

constexpr double kWorkingStiffness = 1.25e8;  // k1 of the linear working curves, N

// One segment of 1 m between a fixed point and a vessel point 5 m deep: both nodes prescribed, so
// that the segment's tension is the rope model's alone.
System rope_segment(const LineType& type, double tmax0, double strain0) {
  System s;
  s.environment.depth = 70.0;
  s.line_types.push_back(type);
  for (const PointKind kind : {PointKind::Fixed, PointKind::Vessel}) {
    Point p;
    p.id = static_cast<int>(s.points.size()) + 1;
    p.kind = kind;
    p.position = Eigen::Vector3d(kind == PointKind::Fixed ? 0.0 : 1.0 + strain0, 0.0, -5.0);
    s.points.push_back(p);
  }
  Line l;
  l.id = 1;
  l.unstretched_length = 1.0;
  l.anchor = 0;
  l.fairlead = 1;
  l.segments = 1;
  l.syrope_max_tension = tmax0;
  s.lines.push_back(l);
  return s;
}

LineType syrope_type(double ba_s, double ba_d) {
  LineType t;
  t.name = "poly";
  t.diameter = 0.203;
  t.mass_per_length = 40.0;
  t.syrope.original_curve = test_owc();
  t.syrope.shape = WorkingCurveShape::Linear;
  t.syrope.k1 = kWorkingStiffness;
  t.syrope.alpha = 1.53e8;
  t.syrope.beta = 23.12;
  t.axial_stiffness = 6e7;
  t.internal_damping = ba_s;
  t.dynamic_damping = ba_d;
  return t;
}

DynamicsOptions slow_options(double dt) {
  DynamicsOptions o;
  o.time_step = dt;
  o.scheme = TimeScheme::RK2;
  o.initial_condition = InitialCondition::Catenary;
  return o;
}

CoupledKinematics fairlead_at(double strain, double velocity) {
  CoupledKinematics k;
  k.positions = {Eigen::Vector3d(1.0 + strain, 0.0, -5.0)};
  k.velocities = {Eigen::Vector3d(velocity, 0.0, 0.0)};
  return k;
}

// Theory (S2)-(S3), the linear working curve written out: the tension at strain e of a segment
// whose largest mean tension is tmax, and tmax after the segment reached e.
struct WorkingCurve {
  std::vector<TensionStrainPoint> owc = test_owc();
  double tmax;
  double tension(double e) {
    const double eps_max = owc_strain(owc, tmax);
    if (e >= eps_max) {
      tmax = owc_tension(owc, e);
      return tmax;
    }
    const double eps_min = eps_max - tmax / kWorkingStiffness;
    return std::max(0.0, tmax * (e - eps_min) / (eps_max - eps_min));
  }
};

// A slow strain history (legs of an hour each) below the initial working curve, down, beyond the
// largest tension so far onto the OWC, back down onto the new working curve: the segment tension
// follows the closed form within kSlowLag (tensions of 3e5 to 3e6 N); beyond the previous maximum
// it is on the OWC.
TEST(Syrope, SlowHistoryFollowsTheWorkingAndOriginalCurves) {
  // Off the closed form by the slow dashpot's force BA_s e_s' (3e7 N s at a strain rate of at most
  // 2.8e-6 /s: 84 N) and the mean tension's lag, its rate K e' times the relaxation time (BA_s +
  // BA_D) (EA_D - K) / EA_D^2 of 0.04 s (14 N): 200 N.
  constexpr double kSlowLag = 200.0;
  const std::vector<TensionStrainPoint> owc = test_owc();
  const double tmax0 = owc_tension(owc, 0.025);
  const double strain0 = 0.0138;
  const DynamicModel model(rope_segment(syrope_type(3e7, 1e5), tmax0, strain0), slow_options(0.05));
  DynamicState state = model.make_state(fairlead_at(strain0, 0.0));
  WorkingCurve closed{owc, tmax0};
  const std::vector<double> legs = {0.0138, 0.02, 0.013, 0.04, 0.03, 0.035};
  constexpr double kLeg = 3600.0, kStep = 2.0;
  double worst_working = 0.0, worst_original = 0.0;
  int on_original = 0;
  for (std::size_t leg = 1; leg < legs.size(); ++leg) {
    const double rate = (legs[leg] - legs[leg - 1]) / kLeg;
    for (double t = kStep; t <= kLeg + 1e-9; t += kStep) {
      const double e = legs[leg - 1] + rate * t;
      model.step(state, fairlead_at(e, rate), kStep);
      const double before = closed.tmax;
      const double expected = closed.tension(e);
      const double got = state.results().segment_tensions[0][0];
      const double error = std::abs(got - expected);
      if (closed.tmax > before) {
        worst_original = std::max(worst_original, error);
        ++on_original;
        EXPECT_NEAR(got, owc_tension(owc, e), kSlowLag);
      } else {
        worst_working = std::max(worst_working, error);
      }
    }
  }
  EXPECT_GE(on_original, 999);  // the leg up to 4 % is past the largest tension from 2.5 %: 2000 s
  EXPECT_LT(worst_working, kSlowLag);
  EXPECT_LT(worst_original, kSlowLag);
  // The history shows: at 3.5 % the rope is on the working curve of its maximum at 4 % (2.575 MN),
  // 137 kN below the OWC.
  EXPECT_LT(state.results().segment_tensions[0][0], owc_tension(owc, 0.035) - 500.0 * kSlowLag);
  RecordProperty("worst_working", std::to_string(worst_working));
  RecordProperty("worst_original", std::to_string(worst_original));
}

// A fast small cycle (1 Hz, strain amplitude 1e-4) about a mean on a working curve: the tension
// swings with the fast spring's stiffness alpha + beta T_mean (theory (S8)), not the working
// curve's k1.
TEST(Syrope, FastCycleHasTheDynamicStiffness) {
  const std::vector<TensionStrainPoint> owc = test_owc();
  const double tmax0 = owc_tension(owc, 0.03);
  const double strain0 = 0.025;
  // A slow dashpot of 1e11 N s (relaxation time about 100 s) holds the mean tension within a cycle.
  const DynamicModel model(rope_segment(syrope_type(1e11, 0.0), tmax0, strain0),
                           slow_options(1e-3));
  DynamicState state = model.make_state(fairlead_at(strain0, 0.0));
  const double t_mean = state.results().segment_tensions[0][0];
  constexpr double kAmplitude = 1e-4, kOmega = 2.0 * 3.141592653589793;
  double t_hi = -1e300, t_lo = 1e300;
  for (int k = 1; k <= 1000; ++k) {
    const double t = 1e-3 * k;
    model.step(state,
               fairlead_at(strain0 + kAmplitude * std::sin(kOmega * t),
                           kAmplitude * kOmega * std::cos(kOmega * t)),
               1e-3);
    t_hi = std::max(t_hi, state.results().segment_tensions[0][0]);
    t_lo = std::min(t_lo, state.results().segment_tensions[0][0]);
  }
  const double stiffness = (t_hi - t_lo) / (2.0 * kAmplitude);
  const double ea_d = 1.53e8 + 23.12 * t_mean;
  // Within a cycle the mean tension moves by the relaxation over 1 s of 100 s: 1 % of the swing's
  // share of the slow spring; 2 % covers it.
  EXPECT_NEAR(stiffness, ea_d, 0.02 * ea_d);
  EXPECT_GT(stiffness, 1.1 * kWorkingStiffness);
}

// A damping table of stretching rates only: the segment's force at a constant strain rate is EA
// times the strain plus the table's force at the rate, mirrored (odd) for compression.
TEST(DampingTable, ForceAtTheStrainRateMirroredForCompression) {
  LineType t;
  t.name = "nylon";
  t.diameter = 0.1;
  t.mass_per_length = 10.0;
  t.axial_stiffness = 1e7;
  t.damping_curve = {{0.01, 2e4}, {0.05, 5e4}};
  for (const double rate : {0.005, 0.03, 0.08, -0.03}) {
    const double strain0 = 0.02;
    const DynamicModel model(rope_segment(t, 0.0, strain0), slow_options(1e-3));
    DynamicState state = model.make_state(fairlead_at(strain0, rate));
    const double expected_damping = [&] {
      const double r = std::abs(rate);
      const double f = r <= 0.01   ? 2e4 * r / 0.01
                       : r <= 0.05 ? 2e4 + 3e4 * (r - 0.01) / 0.04
                                   : 5e4 + 3e4 * (r - 0.05) / 0.04;
      return rate < 0.0 ? -f : f;
    }();
    // One segment along x: its strain rate is the fairlead's speed over the 1 m length.
    EXPECT_NEAR(state.results().segment_tensions[0][0], 1e7 * strain0 + expected_damping, 1e-6)
        << "rate " << rate;
  }
  t.damping_curve = {{0.0, 0.0}, {-0.01, 1.0}};
  EXPECT_THROW(t.validate(), InputError);  // rates must increase
}

TEST(Syrope, RefusedWithGenAlphaAndMalformedCurves) {
  const LineType t = syrope_type(1e8, 1e5);
  DynamicsOptions o = slow_options(0.1);
  o.scheme = TimeScheme::GenAlpha;
  EXPECT_THROW(DynamicModel(rope_segment(t, 1e6, 0.02), o), InputError);
  LineType bad = t;
  bad.syrope.original_curve[0].tension = 10.0;  // the OWC starts at zero tension
  EXPECT_THROW(bad.validate(), InputError);
  bad = t;
  bad.syrope.alpha = 5e7;  // below the OWC's slope of 6e7 N
  EXPECT_THROW(bad.validate(), InputError);
  bad = t;
  bad.internal_damping = 0.0;
  bad.dynamic_damping = 0.0;
  EXPECT_THROW(bad.validate(), InputError);
  bad = t;
  bad.syrope.shape = WorkingCurveShape::Exponential;
  bad.syrope.k1 = 0.2;
  bad.syrope.k2 = 0.0;
  EXPECT_THROW(bad.validate(), InputError);
}

}  // namespace
}  // namespace moorsim
