// Spline curvature and bending forces of a lumped-mass line (docs/theory.md, "Bending stiffness").
#include "bending.hpp"

#include <Eigen/Geometry>

#include "common/vectors.hpp"

namespace moorsim::detail {

void spline_through(std::span<const Vec3> r, const SplineEnds& ends, SplineWork& w) {
  const auto n = r.size() - 1;  // segments
  auto& h = w.chord;
  for (std::size_t i = 0; i < n; ++i) {
    const double len = (r[i + 1] - r[i]).norm();
    h[i] = len > 0.0 ? len : 1e-12;
  }
  // The tridiagonal system for the second derivatives M_i (eq. 22-23 with continuous slopes):
  //   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),  d_i the unit
  //   chords; pinned ends M = 0, clamped ends 2 h_0 M_0 + h_0 M_1 = 6 (d_0 - t_A) and
  //   h_{N-1} M_{N-1} + 2 h_{N-1} M_N = 6 (t_B - d_{N-1}).
  // Solved by the Thomas algorithm (diagonally dominant); w.second holds the right-hand sides,
  // then the solution.
  const auto chord_dir = [&](std::size_t i) -> Vec3 { return (r[i + 1] - r[i]) / h[i]; };
  auto& m = w.second;
  auto& c = w.sweep;
  // Row 0.
  double diag = 1.0, upper = 0.0;
  Vec3 rhs = Vec3::Zero();
  if (ends.clamped_a) {
    diag = 2.0 * h[0];
    upper = h[0];
    rhs = 6.0 * (chord_dir(0) - ends.tangent_a);
  }
  c[0] = upper / diag;
  m[0] = rhs / diag;
  Vec3 d_prev = chord_dir(0);
  for (std::size_t i = 1; i < n; ++i) {
    const Vec3 d_i = chord_dir(i);
    const double lower = h[i - 1];
    diag = 2.0 * (h[i - 1] + h[i]);
    upper = h[i];
    rhs = 6.0 * (d_i - d_prev);
    const double denom = diag - lower * c[i - 1];
    c[i] = upper / denom;
    m[i] = (rhs - lower * m[i - 1]) / denom;
    d_prev = d_i;
  }
  // Row N.
  {
    double lower = 0.0;
    diag = 1.0;
    rhs.setZero();
    if (ends.clamped_b) {
      lower = h[n - 1];
      diag = 2.0 * h[n - 1];
      rhs = 6.0 * (ends.tangent_b - d_prev);
    }
    const double denom = diag - lower * c[n - 1];
    m[n] = (rhs - lower * m[n - 1]) / denom;
  }
  for (std::size_t i = n; i-- > 0;)
    m[i] -= c[i] * m[i + 1];
  // Slopes q'(s_i): from element i at its start, the last node from element N-1 at its end.
  for (std::size_t i = 0; i < n; ++i)
    w.slope[i] = chord_dir(i) - (h[i] / 6.0) * (2.0 * m[i] + m[i + 1]);
  w.slope[n] = chord_dir(n - 1) + (h[n - 1] / 6.0) * (m[n - 1] + 2.0 * m[n]);
}

void add_bending_forces(double ei, std::span<const Vec3> r, const SplineEnds& ends, SplineWork& w,
                        std::span<Vec3> f, std::span<Vec3> moments) {
  spline_through(r, ends, w);
  const auto n = r.size() - 1;
  // eq. 21 and 24: the curvature vector q' x q'' / |q'|^3 (magnitude K, direction the axis of the
  // bending moment), times EI.
  for (std::size_t i = 0; i <= n; ++i) {
    const Vec3& qp = w.slope[i];
    const double s = qp.norm();
    moments[i] = s > 0.0 ? Vec3((ei / (s * s * s)) * qp.cross(w.second[i])) : Vec3::Zero();
  }
  // eq. 20: the shear force of segment i, perpendicular to it, q_i x (m_{i+1} - m_i) / h_i (from
  // the moment balance m' + q x n = 0 of the rod), added to node i and taken from node i+1 like
  // the tension.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = (r[i + 1] - r[i]) / w.chord[i];
    const Vec3 shear = q.cross(moments[i + 1] - moments[i]) / w.chord[i];
    f[i] += shear;
    f[i + 1] -= shear;
  }
}

void spline_coefficients(std::span<const Vec3> r, const SplineWork& w, int i, Vec3& a, Vec3& b,
                         Vec3& c, Vec3& d) {
  const auto k = static_cast<std::size_t>(i);
  a = r[k];
  b = w.slope[k];
  c = 0.5 * w.second[k];
  d = (w.second[k + 1] - w.second[k]) / (6.0 * w.chord[k]);
}

}  // namespace moorsim::detail
