#include <fmt/format.h>

#include <cmath>

#include "moorsim/dynamics_options.hpp"

namespace moorsim {

void DynamicsOptions::validate() const {
  const auto positive = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InputError(fmt::format("{} must be positive and finite, got {}", name, v));
    }
  };
  const auto non_negative = [](const char* name, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw InputError(fmt::format("{} must be non-negative and finite, got {}", name, v));
    }
  };
  positive("mooring time step dtM", time_step);
  positive("relaxation check interval dtIC", ic_check_interval);
  non_negative("relaxation time TmaxIC", ic_max_time);
  positive("relaxation drag scale CdScaleIC", ic_drag_scale);
  positive("relaxation threshold threshIC", ic_threshold);
  non_negative("output interval dtOut", output_interval);
}

}  // namespace moorsim
