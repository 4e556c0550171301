// The SYROPE working-curve model and the nonlinear damping tables (docs/theory.md, Section 22);
// rope.hpp.
#include "rope.hpp"

#include <algorithm>
#include <cmath>

#include "axial.hpp"

namespace moorsim::detail {
namespace {

// The working curves' slope is taken no closer to a zero-slope start (a quadratic curve with k2 =
// 1) than this share of the strain range, so that a segment at zero mean tension can load again.
constexpr double kSlopeFloorShare = 1e-4;

// The original working curve at tension t: its strain and slope, extended with the end slopes.
SyropeCurvePoint owc_at_tension(const std::vector<TensionStrainPoint>& c, double t) {
  std::size_t k = 1;
  while (k + 1 < c.size() && t > c[k].tension)
    ++k;
  const double slope = (c[k].tension - c[k - 1].tension) / (c[k].strain - c[k - 1].strain);
  return {c[k - 1].strain + (t - c[k - 1].tension) / slope, slope};
}

// The original working curve's tension at strain e (zero below its first strain).
double owc_tension(const std::vector<TensionStrainPoint>& c, double e) {
  if (e <= c.front().strain) return 0.0;
  std::size_t k = 1;
  while (k + 1 < c.size() && e > c[k].strain)
    ++k;
  const double slope = (c[k].tension - c[k - 1].tension) / (c[k].strain - c[k - 1].strain);
  return c[k - 1].tension + (e - c[k - 1].strain) * slope;
}

// The working curve of tmax > 0: its strain range [eps_min, eps_min + delta] (theory (S2)).
struct WorkingRange {
  double eps_min = 0.0, delta = 0.0;
};

WorkingRange working_range(const SyropeModel& m, double tmax) {
  const double eps_max = owc_at_tension(m.original_curve, tmax).strain;
  const double eps_0 = m.original_curve.front().strain;
  const double eps_min = m.shape == WorkingCurveShape::Linear && m.k1 >= 1.0
                             ? eps_max - tmax / m.k1
                             : eps_0 + m.k1 * (eps_max - eps_0);
  return {eps_min, eps_max - eps_min};
}

// The working curve's shape T / Tmax at the normalized strain xi in [0, 1], its derivative and
// its inverse (theory (S3)).
double shape_value(const SyropeModel& m, double xi) {
  switch (m.shape) {
    case WorkingCurveShape::Quadratic:
      return xi * (m.k2 * xi + 1.0 - m.k2);
    case WorkingCurveShape::Exponential:
      return std::expm1(m.k2 * xi) / std::expm1(m.k2);
    case WorkingCurveShape::Linear:
      break;
  }
  return xi;
}

double shape_slope(const SyropeModel& m, double xi) {
  switch (m.shape) {
    case WorkingCurveShape::Quadratic:
      return 2.0 * m.k2 * xi + 1.0 - m.k2;
    case WorkingCurveShape::Exponential:
      return m.k2 * std::exp(m.k2 * xi) / std::expm1(m.k2);
    case WorkingCurveShape::Linear:
      break;
  }
  return 1.0;
}

double shape_inverse(const SyropeModel& m, double u) {
  switch (m.shape) {
    case WorkingCurveShape::Quadratic: {
      // k2 xi^2 + (1 - k2) xi - u = 0, the root in [0, 1] in the form without cancellation.
      const double b = 1.0 - m.k2;
      const double root = std::sqrt(b * b + 4.0 * m.k2 * u);
      return b + root > 0.0 ? 2.0 * u / (b + root) : 0.0;
    }
    case WorkingCurveShape::Exponential:
      return std::log1p(u * std::expm1(m.k2)) / m.k2;
    case WorkingCurveShape::Linear:
      break;
  }
  return u;
}

}  // namespace

SyropeCurvePoint syrope_curve(const SyropeModel& m, double tm, double tmax) {
  if (!(tmax > 0.0) || tm >= tmax) return owc_at_tension(m.original_curve, tm);
  const WorkingRange w = working_range(m, tmax);
  const double xi = tm > 0.0 ? shape_inverse(m, tm / tmax) : 0.0;
  const double slope = tmax * shape_slope(m, std::max(xi, kSlopeFloorShare)) / w.delta;
  if (!(tm > 0.0)) return {w.eps_min + tm / slope, slope};
  return {w.eps_min + xi * w.delta, slope};
}

double syrope_curve_tension(const SyropeModel& m, double strain, double tmax) {
  if (tmax > 0.0) {
    const WorkingRange w = working_range(m, tmax);
    if (strain <= w.eps_min + w.delta) {
      const double xi = (strain - w.eps_min) / w.delta;
      return xi > 0.0 ? tmax * shape_value(m, xi) : 0.0;
    }
  }
  return owc_tension(m.original_curve, strain);
}

double syrope_slack_strain(const SyropeModel& m, double tmax) {
  return tmax > 0.0 ? working_range(m, tmax).eps_min : m.original_curve.front().strain;
}

std::vector<TensionStrainPoint> syrope_static_curve(const SyropeModel& m, double tmax, int points) {
  std::vector<TensionStrainPoint> curve;
  double eps_max = m.original_curve.front().strain;
  if (tmax > 0.0) {
    const WorkingRange w = working_range(m, tmax);
    eps_max = w.eps_min + w.delta;
    for (int j = 0; j <= points; ++j) {
      const double xi = static_cast<double>(j) / points;
      curve.push_back({w.eps_min + xi * w.delta, tmax * shape_value(m, xi)});
    }
  }
  for (const TensionStrainPoint& p : m.original_curve) {
    if (curve.empty() || p.strain > eps_max) curve.push_back(p);
  }
  // The tension curves of LineData start above zero strain (through the origin below).
  std::erase_if(curve, [](const TensionStrainPoint& p) { return !(p.strain > 0.0); });
  if (!curve.empty() && curve.front().tension == 0.0 && curve.size() > 2) {
    // A slack stretch from the origin: keep its end only, at a sliver of tension so that the first
    // slope stays positive (the lumped-mass EA is that slope).
    curve.front().tension = 1e-9 * curve[1].tension;
  }
  return curve;
}

double damping_force(const std::vector<DampingRatePoint>& t, double rate) {
  std::size_t k = 1;
  while (k + 1 < t.size() && rate > t[k].strain_rate)
    ++k;
  const double slope = (t[k].force - t[k - 1].force) / (t[k].strain_rate - t[k - 1].strain_rate);
  return t[k - 1].force + (rate - t[k - 1].strain_rate) * slope;
}

std::vector<DampingRatePoint> extended_damping_table(const std::vector<DampingRatePoint>& table) {
  std::vector<DampingRatePoint> out;
  if (table.empty()) return out;
  if (table.front().strain_rate < 0.0) {  // compression given: as it is, with the origin if short
    out = table;
    if (out.size() == 1) out.push_back({0.0, 0.0});
    return out;
  }
  // Rates of stretching only: mirrored (odd), through the origin.
  for (auto p = table.rbegin(); p != table.rend(); ++p) {
    if (p->strain_rate > 0.0) out.push_back({-p->strain_rate, -p->force});
  }
  out.push_back({0.0, 0.0});
  for (const DampingRatePoint& p : table) {
    if (p.strain_rate > 0.0) out.push_back(p);
  }
  return out;
}

void rope_segment_forces(const DynamicModel::LineData& d, const Eigen::Vector3d* rp,
                         const Eigen::Vector3d* vp, const double* xp, Eigen::Vector3d* fp,
                         double* segp, double* dx) {
  const int n = d.segments;
  const double l0 = d.segment_length;
  const SyropeModel& m = d.syrope;
  const double ba_sum = d.damping + d.damping_dynamic;
  Eigen::Vector3d q_prev = Eigen::Vector3d::UnitZ();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d dr = rp[i + 1] - rp[i];
    const double length = dr.norm();
    const Eigen::Vector3d q = length > 0.0 ? Eigen::Vector3d(dr / length) : q_prev;
    const double strain = length / l0 - 1.0;
    const double strain_rate = q.dot(vp[i + 1] - vp[i]) / l0;
    double force;
    if (d.syrope_offset >= 0) {
      // Theory (S4)-(S5): the slow spring's stretch rate from the force balance of the two
      // Kelvin-Voigt elements, the mean tension's rate from the slow spring's stiffness.
      const Eigen::Index k = d.syrope_offset + i;
      const double tm = xp[k];
      const double tmax = xp[k + n];
      const SyropeCurvePoint c = syrope_curve(m, tm, tmax);
      const double ea_d = m.alpha + m.beta * std::max(tm, 0.0);
      const double slope = std::min(c.slope, 0.999 * ea_d);  // validated below EA_D on the OWC
      const double slow_rate =
          (ea_d * (strain - c.strain) + d.damping_dynamic * strain_rate) / ba_sum;
      double tm_rate = slow_rate * slope * ea_d / (ea_d - slope);
      if (tm <= 0.0 && tm_rate < 0.0) tm_rate = 0.0;  // a slack rope's mean tension stays at zero
      dx[k] = tm_rate;
      dx[k + n] = 0.0;  // the largest mean tension changes after the step (update_syrope_maxima)
      force = std::max(0.0, tm + d.damping * slow_rate);  // a rope carries no compression
    } else {
      force =
          axial_tension_and_slope(d, strain).first + damping_force(d.damping_curve, strain_rate);
    }
    segp[i] = force;
    fp[i] += force * q;
    fp[i + 1] -= force * q;
    q_prev = q;
  }
}

void set_syrope_rest(const std::vector<DynamicModel::LineData>& lines, DynamicState& s) {
  for (std::size_t l = 0; l < lines.size() && l < s.results().node_positions.size(); ++l) {
    const DynamicModel::LineData& d = lines[l];
    if (d.syrope_offset < 0) continue;
    const auto& r = s.results().node_positions[l];
    for (int i = 0; i < d.segments; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double strain = (r[k + 1] - r[k]).norm() / d.segment_length - 1.0;
      double tmax = d.syrope_initial_max;
      const double on_owc = syrope_curve_tension(d.syrope, strain, 0.0);
      if (!(tmax > 0.0) || on_owc > tmax) tmax = on_owc;  // beyond the working curve: on the OWC
      s.x[d.syrope_offset + i] = syrope_curve_tension(d.syrope, strain, tmax);
      s.x[d.syrope_offset + d.segments + i] = tmax;
    }
  }
}

void update_syrope_maxima(const std::vector<DynamicModel::LineData>& lines, DynamicState& s) {
  for (const DynamicModel::LineData& d : lines) {
    for (int i = 0; d.syrope_offset >= 0 && i < d.segments; ++i) {
      const Eigen::Index k = d.syrope_offset + i;
      s.x[k + d.segments] = std::max(s.x[k + d.segments], s.x[k]);
    }
  }
}

}  // namespace moorsim::detail
