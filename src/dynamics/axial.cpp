// The strain energy of the axial law (docs/theory.md, (D23)) and the viscoelastic rest state
// (Section 18); axial.hpp.
#include "axial.hpp"

#include <algorithm>

namespace moorsim::detail {

double axial_strain_energy(const DynamicModel::LineData& line, double strain) {
  if (strain <= 0.0) return 0.0;
  const auto& curve = line.tension_curve;
  if (curve.empty()) return 0.5 * line.ea * strain * strain;
  // Trapezoids over the piecewise-linear curve up to the strain (from the origin), then the last
  // slope's extension beyond the curve's end.
  double prev_s = 0.0, prev_t = 0.0, work = 0.0;
  for (const TensionStrainPoint& p : curve) {
    const double upto = std::min(strain, p.strain);
    if (upto > prev_s) {
      const double t_up = prev_t + (p.tension - prev_t) * (upto - prev_s) / (p.strain - prev_s);
      work += 0.5 * (prev_t + t_up) * (upto - prev_s);
    }
    if (strain <= p.strain) return work;
    prev_s = p.strain;
    prev_t = p.tension;
  }
  return work + 0.5 * (prev_t + axial_tension_and_slope(line, strain).first) * (strain - prev_s);
}

void set_viscoelastic_rest(const std::vector<DynamicModel::LineData>& lines, DynamicState& s) {
  for (std::size_t l = 0; l < lines.size() && l < s.results().node_positions.size(); ++l) {
    const DynamicModel::LineData& d = lines[l];
    if (d.viscoelastic_offset < 0) continue;
    const auto& r = s.results().node_positions[l];
    for (int i = 0; i < d.segments; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double strain = (r[k + 1] - r[k]).norm() / d.segment_length - 1.0;
      s.x[d.viscoelastic_offset + i] = viscoelastic_rest_strain(d, strain);
    }
  }
}

}  // namespace moorsim::detail
