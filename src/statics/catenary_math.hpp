// Span equations of the elastic catenary and their Jacobians, written without cancellation
// (docs/theory.md, "Single line"). Internal to moorsim.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace moorsim::detail {

/// sqrt(a^2 + b^2) without std::hypot's overflow guard (several times faster; forces and lengths
/// here are far from overflow).
inline double hypot2(double a, double b) {
  return std::sqrt(a * a + b * b);
}

/// (asinh(a) - asinh(b)) / (a - b), accurate for any a, b including a - b -> 0; d = a - b is passed
/// exactly.
inline double asinh_difference_ratio(double a, double b, double d) {
  if (d == 0.0) return 1.0 / hypot2(1.0, a);
  if (a + b < 0.0) {  // asinh is odd: work where a + b >= 0
    const double t = a;
    a = -b;
    b = -t;
  }
  const double sa = hypot2(1.0, a);
  const double sb = hypot2(1.0, b);
  // asinh(a) - asinh(b) = log1p(d (1 + (a + b)/(sa + sb)) / (b + sb)).
  const double factor = 1.0 + (a + b) / (sa + sb);
  const double den = b >= 0.0 ? b + sb : 1.0 / (sb - b);
  const double t = d * factor / den;
  const double log_ratio = std::abs(t) < 1e-300 ? 1.0 : std::log1p(t) / t;
  return log_ratio * factor / den;
}

/// asinh(v / h) for h > 0, also when v / h overflows.
inline double asinh_ratio(double v, double h) {
  const double r = v / h;
  if (std::abs(r) < 1e150) return std::asinh(r);
  const double sv = hypot2(h, v);
  return std::copysign(std::log(std::abs(v) + sv) - std::log(h), v);
}

/// Fully suspended line: H > 0 and V at the upper end B, tension vertical component at A is Va = V
/// - w L.
struct SuspendedSpans {
  double x = 0.0, z = 0.0;
  Eigen::Matrix2d jacobian;  ///< d(x, z)/d(H, V)
};

// eq. (MAP) x = H/w [asinh(V/H) - asinh(Va/H)] + H L / EA
//           z = 1/w [sqrt(H^2 + V^2) - sqrt(H^2 + Va^2)] + (V L - w L^2 / 2) / EA
inline SuspendedSpans suspended_spans(double h, double v, double w, double length, double ea) {
  SuspendedSpans s;
  const double wl = w * length;
  const double va = v - wl;
  const double sv = hypot2(h, v);
  const double sa = hypot2(h, va);
  const double ratio = asinh_difference_ratio(v / h, va / h, wl / h);
  s.x = length * ratio + h * length / ea;
  s.z = length * (v + va) / (sv + sa) + (v * length - 0.5 * wl * length) / ea;
  // P / w with P = V/sv - Va/sa.
  double p_over_w;
  if (v * va > 0.0) {
    p_over_w = h * h * length * (v + va) / (sv * sa * (v * sa + va * sv));
  } else {
    p_over_w = (v / sv - va / sa) / w;  // terms of one sign: no cancellation
  }
  const double cross = -h * length * (v + va) / ((sv + sa) * sv * sa);  // (H/w)(1/sv - 1/sa)
  s.jacobian(0, 0) = length * ratio / h - p_over_w + length / ea;
  s.jacobian(0, 1) = cross;
  s.jacobian(1, 0) = cross;
  s.jacobian(1, 1) = p_over_w + length / ea;
  return s;
}

/// Line resting on a flat seabed at A (0 <= V < w L), Coulomb friction cb along the grounded length
/// LB = L - V/w.
struct ContactSpans {
  double x = 0.0, z = 0.0;
  double grounded = 0.0;     ///< LB
  Eigen::Matrix2d jacobian;  ///< d(x, z)/d(H, V)
};

// eq. (MAP) x = LB + H/w asinh(V/H) + H L/EA + cb w/(2 EA) [-LB^2 + (LB - H/(cb w)) max(LB - H/(cb
// w), 0)]
//           z = H/w [sqrt(1 + (V/H)^2) - 1] + V^2/(2 EA w)
inline ContactSpans contact_spans(double h, double v, double w, double length, double ea,
                                  double cb) {
  ContactSpans s;
  const double lb = length - v / w;
  const double sv = hypot2(h, v);
  const double as = asinh_ratio(v, h);
  s.grounded = lb;
  s.x = lb + h / w * as + h * length / ea;
  s.z = v * v / (w * (sv + h)) + v * v / (2.0 * ea * w);
  const double lift =
      v * v / (w * sv * (sv + h));  // (1 - H/sv)/w, the slope terms of the hanging part
  s.jacobian(0, 0) = as / w - v / (w * sv) + length / ea;
  s.jacobian(0, 1) = -lift;
  s.jacobian(1, 0) = -lift;
  s.jacobian(1, 1) = v / (w * sv) + v / (ea * w);
  if (cb > 0.0) {
    const double h_release = h / (cb * w);  // grounded length over which friction takes up all of H
    const double excess = std::max(lb - h_release, 0.0);
    s.x += cb * w / (2.0 * ea) * (-lb * lb + (lb - h_release) * excess);
    if (excess > 0.0) {
      s.jacobian(0, 0) += -excess / ea;
      s.jacobian(0, 1) += h / (w * ea);
    } else {
      s.jacobian(0, 1) += cb * lb / ea;
    }
  }
  return s;
}

}  // namespace moorsim::detail
