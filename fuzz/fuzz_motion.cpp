// libFuzzer target: prescribed-motion tables (parse_motion_table), then interpolation before, at,
// between and after the samples, linear and as a natural cubic spline, without and with a build-up
// ramp over the table's span (from a base of its last row).
#include <cmath>

#include "fuzz_support.hpp"
#include "moorsim/driver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moorsim::fuzz::run([&] {
    moorsim::MotionSeries series =
        moorsim::parse_motion_table(moorsim::fuzz::as_text(data, size), moorsim::fuzz::kName);
    Eigen::VectorXd out;
    const Eigen::Index n = series.time.size();
    const double span = series.time[n - 1] - series.time[0];
    for (const auto how :
         {moorsim::MotionInterpolation::Linear, moorsim::MotionInterpolation::CubicSpline}) {
      series.set_interpolation(how);
      if (how == moorsim::MotionInterpolation::CubicSpline && std::isfinite(span)) {
        series.set_ramp(0.5 * span, series.values.row(n - 1).transpose());
      }
      series.sample(series.time[0] - 1.0, out);
      series.sample(series.time[n - 1] + 1.0, out);
      for (Eigen::Index i = 0; i < n && i < 64; ++i) {
        series.sample(series.time[i], out);
        if (i + 1 < n) series.sample(0.5 * (series.time[i] + series.time[i + 1]), out);
      }
    }
  });
  return 0;
}
