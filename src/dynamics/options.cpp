#include <fmt/format.h>

#include <algorithm>
#include <cctype>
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
  // Each message names the setting; the deck readers add MoorDyn's name (dtM, TmaxIC, ...).
  positive("DynamicsOptions::time_step", time_step);
  positive("DynamicsOptions::ic_check_interval", ic_check_interval);
  non_negative("DynamicsOptions::ic_max_time", ic_max_time);
  positive("DynamicsOptions::ic_drag_scale", ic_drag_scale);
  positive("DynamicsOptions::ic_threshold", ic_threshold);
  non_negative("DynamicsOptions::output_interval", output_interval);
  if (!(auto_step_safety > 0.0 && auto_step_safety <= 1.0)) {
    throw InputError(fmt::format("DynamicsOptions::auto_step_safety must be in (0, 1], got {}",
                                 auto_step_safety));
  }
  positive("DynamicsOptions::step_tolerance", step_tolerance);
  if (!(rho_infinity >= 0.0 && rho_infinity <= 1.0)) {
    throw InputError(
        fmt::format("DynamicsOptions::rho_infinity must be in [0, 1], got {}", rho_infinity));
  }
  positive("DynamicsOptions::newton_tolerance", newton_tolerance);
  if (newton_max_iterations < 1) {
    throw InputError(
        fmt::format("DynamicsOptions::newton_max_iterations must be at least 1, got {}",
                    newton_max_iterations));
  }
  if (max_step_halvings < 0 || max_step_halvings > 40) {
    throw InputError(fmt::format("DynamicsOptions::max_step_halvings must be in [0, 40], got {}",
                                 max_step_halvings));
  }
}

}  // namespace moorsim
