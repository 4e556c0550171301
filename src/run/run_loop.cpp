// The one run loop: a run's coupling steps through the module interface (moorsim/run_loop.hpp).
#include "moorsim/run_loop.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "module/module_detail.hpp"
#include "moorsim/error.hpp"

namespace moorsim {

RunLoop::RunLoop(std::shared_ptr<const DynamicModel> model, DynamicState start, double dt_coupling,
                 std::vector<OutputChannel> channels)
    : inputs_(2) {
  module::ModuleOptions options;
  options.coupling_step = dt_coupling;
  options.relax = false;  // the caller started the state
  p_ = module::make_parameters(std::move(model), options, std::move(channels));
  x_.x = start.x;
  // The anchors are a state only with seabed friction (update_states keeps them only then).
  const Environment& e = p_.model->system().environment;
  if (e.friction_axial > 0.0 || e.friction_transverse > 0.0)
    x_.friction_anchors = start.friction_anchors;
  x_.genalpha.swap(start.genalpha);  // the history goes with the states (update_states swaps it)
  x_.wave_tracks.swap(start.wave_tracks);  // so do the wave tracks
  inputs_[0].coupled = start.coupled;
  inputs_[1].coupled = start.coupled;  // sized as the coupled points
  // Checked once here: every step after checks only the kinematics it is given, and its states are
  // those the last step made (checked for finiteness after every mooring step).
  module::detail::check_states(p_, x_);
  module::detail::check_inputs(p_, inputs_[0], module::detail::InputLabel{"", 0, start.time});
  other_.work = std::move(start);
  other_.model_identity = p_.model_identity;
  in_place_ = p_.model->options().scheme != TimeScheme::GenAlpha;
}

void RunLoop::step(double t, const CoupledKinematics& next, double dt, double t_end) {
  module::Inputs& now = inputs_[0];
  module::Inputs& end = inputs_[1];
  end.coupled.positions = next.positions;  // copied in place
  end.coupled.velocities = next.velocities;
  // Empty orientations hold the current ones (DynamicModel::step's rule).
  end.coupled.orientations =
      next.orientations.empty() ? now.coupled.orientations : next.orientations;
  // Empty body and rod motions hold the current ones too.
  end.coupled.rigid = next.rigid.empty() ? now.coupled.rigid : next.rigid;
  const double h = std::isnan(dt) ? p_.options.coupling_step : dt;
  if (!std::isfinite(t)) throw InputError(fmt::format("RunLoop::step: non-finite time {}", t));
  if (!(h > 0.0) || !std::isfinite(h))
    throw InputError(fmt::format("RunLoop::step: the step must be positive and finite, got {}", h));
  // update_states' checks of this input (the one before was checked as the end of the last step).
  module::detail::check_inputs(p_, end, module::detail::InputLabel{"", 1, t + h});
  const double coupling_step = p_.options.coupling_step;
  p_.options.coupling_step = h;
  try {
    // update_states without its interpolation: the inputs are those at the step's two ends. An
    // explicit scheme steps the work state's x in place: no copy in or out (GenAlpha's
    // calc_output may read x_, which is then kept).
    module::detail::advance_states(t, now, end, p_, x_, z_, other_, in_place_);
  } catch (...) {
    p_.options.coupling_step = coupling_step;
    throw;
  }
  p_.options.coupling_step = coupling_step;
  other_.work.time = std::isnan(t_end) ? t + h : t_end;
  // calc_output at the step's end, from its last evaluation; the nodes are read from state().
  module::detail::outputs_after_step(other_.work.time, end, p_, x_, z_, other_, y_, false);
  std::swap(now, end);
  ++n_;
}

void RunLoop::step_instance(double t, const module::Inputs& now, const module::Inputs& end,
                            const module::Parameters& p, module::ContinuousStates& x,
                            module::ConstraintStates& z, module::OtherStates& other,
                            module::Outputs& y) {
  module::detail::check_parameters(p);
  if (!std::isfinite(t)) throw InputError(fmt::format("RunLoop::step: non-finite time {}", t));
  const double h = p.options.coupling_step;
  module::detail::check_inputs(p, end, module::detail::InputLabel{"", 1, t + h});
  module::detail::advance_states(t, now, end, p, x, z, other);
  module::detail::outputs_after_step(t + h, end, p, x, z, other, y);
}

void RunLoop::set_orientations(std::vector<Eigen::Matrix3d> orientations) {
  module::Inputs& now = inputs_[0];
  std::swap(now.coupled.orientations, orientations);
  try {
    module::detail::check_inputs(p_, now, module::detail::InputLabel{"", 0, other_.work.time});
  } catch (...) {
    std::swap(now.coupled.orientations, orientations);
    throw;
  }
  // calc_output loads x_ into the work state: with x stepped in place there, x_ follows it first.
  if (in_place_) module::detail::copy_values(other_.work.x, x_.x);
  module::calc_output(other_.work.time, now, p_, x_, z_, other_, y_);
}

}  // namespace moorsim
