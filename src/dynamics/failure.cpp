// Line failures (docs/theory.md, "Line failure"): the checks at the end of a coupling step and the
// detachment of line ends onto the failures' free ends.
#include "dynamics/failure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "moorsim/error.hpp"

namespace moorsim {
namespace detail {

void check_failures_supported(const System& system, const DynamicsOptions& options) {
  if (system.failures.empty()) return;
  const LineFailure& first = system.failures.front();
  if (options.scheme == TimeScheme::GenAlpha) {
    throw InputError(first.source,
                     "line failures need an explicit time scheme (RK2 or RK4; "
                     "GenAlpha does not detach line ends yet)");
  }
  for (const LineFailure& f : system.failures) {
    for (const int l : f.lines) {
      const Line& line = system.lines[static_cast<std::size_t>(l)];
      const LineEnd& end = line.anchor == f.point ? line.end_a : line.end_b;
      if (options.bending && end.condition == EndCondition::Clamped) {
        throw InputError(f.source, fmt::format("failure {}: line {} is clamped at that end, and a "
                                               "detached end carries no moment (pin it)",
                                               f.id, line.id));
      }
    }
  }
}

void check_failure_events(const DynamicModel& model, const std::vector<FailureEvent>& events) {
  const System& s = model.system();
  for (std::size_t k = 0; k < events.size(); ++k) {
    const FailureEvent& e = events[k];
    if (e.failure < 0 || e.failure >= static_cast<int>(s.failures.size()))
      throw InputError(fmt::format("failure event {}: no failure {}", k, e.failure));
    const LineFailure& f = s.failures[static_cast<std::size_t>(e.failure)];
    if (std::find(f.lines.begin(), f.lines.end(), e.line) == f.lines.end()) {
      throw InputError(
          fmt::format("failure event {}: failure {} does not name line index {}", k, f.id, e.line));
    }
    const Line& line = s.lines[static_cast<std::size_t>(e.line)];
    if ((e.end_b ? line.fairlead : line.anchor) != f.point) {
      throw InputError(fmt::format("failure event {}: line {} end {} is not at failure {}'s point",
                                   k, line.id, e.end_b ? 'B' : 'A', f.id));
    }
    if (!std::isfinite(e.time) || !std::isfinite(e.tension))
      throw InputError(fmt::format("failure event {}: non-finite time or tension", k));
    for (std::size_t j = 0; j < k; ++j) {
      if (events[j].line == e.line && events[j].end_b == e.end_b) {
        throw InputError(fmt::format("failure events {} and {}: line {} end {} detached twice", j,
                                     k, line.id, e.end_b ? 'B' : 'A'));
      }
    }
  }
}

}  // namespace detail

void DynamicModel::attach_line_ends(DynamicState& s) const {
  if (system_.failures.empty()) {
    if (!s.failures.empty()) throw InputError("failure events given for a model without failures");
    s.line_ends.clear();
    return;
  }
  detail::check_failure_events(*this, s.failures);
  s.line_ends.resize(lines_.size());
  for (std::size_t l = 0; l < lines_.size(); ++l)
    s.line_ends[l] = {lines_[l].anchor, lines_[l].fairlead};
  const auto np = static_cast<int>(system_.points.size());
  for (const FailureEvent& e : s.failures)
    s.line_ends[static_cast<std::size_t>(e.line)][e.end_b ? 1 : 0] = np + e.failure;
}

bool DynamicModel::apply_failures(DynamicState& s) const {
  const auto nf = system_.failures.size();
  if (nf == 0) return false;
  if (s.line_ends.size() != lines_.size()) attach_line_ends(s);
  const std::size_t np = system_.points.size();
  // A time reached to a rounding of the caller's clock (n dt against t_n + dt).
  constexpr double kTimeRounding = 1e-9;  // relative to max(1 s, |t|)
  bool any = false;
  for (std::size_t k = 0; k < nf; ++k) {
    const LineFailure& f = system_.failures[k];
    const bool failed = std::any_of(s.failures.begin(), s.failures.end(),
                                    [&](const FailureEvent& e) { return e.failure == int(k); });
    if (failed) continue;
    // The ends it names still at its point (another failure may have taken some), with their
    // tensions: the end node's net force, as MoorDyn's.
    bool reached = f.time > 0.0 && s.time >= f.time - kTimeRounding * std::max(1.0, s.time);
    int detachable = 0;
    for (const int l : f.lines) {
      const auto li = static_cast<std::size_t>(l);
      const int end = lines_[li].anchor == f.point ? 0 : 1;
      if (s.line_ends[li][static_cast<std::size_t>(end)] != f.point) continue;
      ++detachable;
      const auto& forces = s.results().node_forces[li];
      const double tension = (end == 0 ? forces.front() : forces.back()).norm();
      reached = reached || (f.tension > 0.0 && tension >= f.tension);
    }
    if (detachable == 0 || !reached) continue;
    // The free end starts where the point is, moving with it: the end nodes keep their momentum.
    const Eigen::Index off = free_offset_[np + k];
    const auto p = static_cast<std::size_t>(f.point);
    s.x.segment<3>(off) = s.results().point_positions[p];
    s.x.segment<3>(off + 3) = s.results().point_velocities[p];
    for (const int l : f.lines) {
      const auto li = static_cast<std::size_t>(l);
      const int end = lines_[li].anchor == f.point ? 0 : 1;
      auto& at = s.line_ends[li][static_cast<std::size_t>(end)];
      if (at != f.point) continue;
      at = static_cast<int>(np + k);
      const auto& forces = s.results().node_forces[li];
      s.failures.push_back(FailureEvent{static_cast<int>(k), l, end == 1, s.time,
                                        (end == 0 ? forces.front() : forces.back()).norm()});
    }
    any = true;
  }
  return any;
}

}  // namespace moorsim
