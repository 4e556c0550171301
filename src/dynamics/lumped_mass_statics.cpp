// Static equilibrium of the lumped-mass model (paper Section 3.4; docs/theory.md, "Statics of the
// lumped-mass model"): Newton on the nodal force residual with the analytic tangent stiffness, a
// backtracking line search, and the artificial-force continuation of eq. 27-28 when plain Newton
// fails.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "axial.hpp"
#include "bending.hpp"
#include "body.hpp"
#include "common/vectors.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "rope.hpp"

namespace moorsim {
namespace {

using moorsim::detail::Mat3;
using moorsim::detail::Vec3;
using Triplet = Eigen::Triplet<double>;

/// The round-off floor of the nodal forces as a share of the largest one (a segment of tension T
/// carries errors of a few eps T): a residual below it is converged whatever the force tolerance.
constexpr double kStaticRoundOffShare = 1e-11;
/// Below this share of the energy (or 8 eps T l per segment) an energy change is round-off, and
/// the force residual decides whether a trial step is better.
constexpr double kStaticEnergyNoiseShare = 1e-11;
/// Armijo's sufficient decrease: a step must lower the merit by this share of its first-order
/// prediction (the customary value, Nocedal and Wright, Section 3.1).
constexpr double kStaticArmijo = 1e-4;
/// The smallest Levenberg shift after a failed step, as a share of the stiffness scale: small
/// enough to leave a well-conditioned Newton step as it is.
constexpr double kStaticMinShift = 1e-8;
/// Levenberg shifts tried per iteration (each 4x the last: 4^12 = 1.7e7 times the first) before
/// the iteration counts as not accepted.
constexpr int kStaticShiftAttempts = 12;
/// Backtracking halvings: after 2^-30 (1e-9) of the step the trial is the start to round-off.
constexpr int kStaticLineSearchHalvings = 30;
/// No node moves more than this share of the shortest segment in one step, so that no segment
/// folds over within a step.
constexpr double kStaticMaxMoveShare = 0.25;
/// The continuation gives up when its step in beta (eq. 27) falls below this: 20 halvings of the
/// first step without progress.
constexpr double kStaticMinContinuationStep = 1e-6;

}  // namespace

void LumpedMassStaticsOptions::validate() const {
  if (!(force_tolerance > 0.0) || !std::isfinite(force_tolerance)) {
    throw InputError(
        fmt::format("LumpedMassStaticsOptions::force_tolerance must be positive and finite, got {}",
                    force_tolerance));
  }
  if (max_iterations < 1) {
    throw InputError(fmt::format(
        "LumpedMassStaticsOptions::max_iterations must be at least 1, got {}", max_iterations));
  }
  if (stall_iterations < 1) {
    throw InputError(fmt::format(
        "LumpedMassStaticsOptions::stall_iterations must be at least 1, got {}", stall_iterations));
  }
}

LumpedMassStaticsSummary DynamicModel::solve_static(DynamicState& state,
                                                    const LumpedMassStaticsOptions& opt) const {
  opt.validate();
  // With bodies and rods: Newton on their degrees of freedom around this solve of the lines
  // (rigid_statics.cpp).
  if (rigid_) return solve_rigid_static(state, opt);
  return solve_line_static(state, opt);
}

LumpedMassStaticsSummary DynamicModel::solve_line_static(
    DynamicState& state, const LumpedMassStaticsOptions& opt) const {
  LumpedMassStaticsSummary sum;
  // The points carried by bodies and rods are held where the state's bodies and rods put them.
  std::vector<Vec3> held;
  if (rigid_) {
    evaluate(state);
    held = state.results().point_positions;
  }
  const auto carried = [&](int p) {
    return !held.empty() && system_.points[static_cast<std::size_t>(p)].attached();
  };
  const Environment& env = system_.environment;
  const double rho = env.water_density, g = env.gravity;
  // Seabed contact normal to the local seabed (plane or grid): penetration (height of the seabed
  // above the node) times n_z, the distance along the normal n.
  const auto penetration = [&](const Vec3& r) {
    return (env.seabed_height(r.x(), r.y()) - r.z()) * env.seabed_normal_at(r.x(), r.y()).z();
  };

  // Unknown nodes: every interior line node and every free point, three coordinates each, at their
  // place in x.
  std::vector<Eigen::Index> unknown_x;  // x index of each unknown coordinate block
  std::vector<std::vector<int>> node_unknown(lines_.size());  // per line node: unknown block or -1
  std::vector<int> point_unknown(system_.points.size(), -1);
  for (std::size_t i = 0; i < system_.points.size(); ++i) {
    if (free_offset_[i] >= 0) {
      point_unknown[i] = static_cast<int>(unknown_x.size());
      unknown_x.push_back(free_offset_[i]);
    }
  }
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineData& d = lines_[l];
    auto& nu = node_unknown[l];
    nu.assign(static_cast<std::size_t>(d.segments) + 1, -1);
    nu.front() = point_unknown[static_cast<std::size_t>(d.anchor)];
    nu.back() = point_unknown[static_cast<std::size_t>(d.fairlead)];
    for (int i = 1; i < d.segments; ++i) {
      nu[static_cast<std::size_t>(i)] = static_cast<int>(unknown_x.size());
      unknown_x.push_back(d.offset + 3 * (i - 1));
    }
  }
  const auto n = static_cast<Eigen::Index>(3 * unknown_x.size());
  // The unknowns u are offsets from reference positions `ref` (the start): segment vectors are
  // formed as (ref_b - ref_a) + (u_b - u_a), so their round-off is that of the segment length, not
  // of the world coordinates (hundreds of metres), and the residual can be resolved far below the
  // 1e-6 N that world coordinates allow (docs/theory.md, Section 10).
  Eigen::VectorXd ref(n);
  const auto gather = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    for (std::size_t b = 0; b < unknown_x.size(); ++b)
      r.segment<3>(3 * static_cast<Eigen::Index>(b)) = x.segment<3>(unknown_x[b]);
  };
  const auto scatter = [&](const Eigen::VectorXd& u, Eigen::VectorXd& x) {
    for (std::size_t b = 0; b < unknown_x.size(); ++b) {
      const auto k = 3 * static_cast<Eigen::Index>(b);
      x.segment<3>(unknown_x[b]) = ref.segment<3>(k) + u.segment<3>(k);
    }
  };
  // A node's place as reference + offset (fixed and coupled ends: offset zero).
  struct Place {
    Vec3 ref, offset;
    Vec3 world() const { return ref + offset; }
  };
  const auto chord = [](const Place& a, const Place& b) -> Vec3 {
    return (b.ref - a.ref) + (b.offset - a.offset);
  };

  // Bending (eq. 20-24): the forces of a line with EI > 0 depend on all its nodes through the
  // spline; their Jacobian is taken by central differences, line by line (dense per line).
  bool has_bending = false;
  for (const LineData& d : lines_)
    has_bending = has_bending || d.bending_stiffness > 0.0;
  std::vector<Vec3> bend_r, bend_f, bend_fp, bend_m, bend_second, bend_slope;
  std::vector<double> bend_chord, bend_sweep;
  const auto bending_of = [&](const LineData& d, const detail::SplineEnds& ends,
                              std::vector<Vec3>& into) {
    const auto m = static_cast<std::size_t>(d.segments) + 1;
    for (auto* v : {&bend_m, &bend_second, &bend_slope})
      v->resize(m);
    bend_chord.resize(m);
    bend_sweep.resize(m);
    into.assign(m, Vec3::Zero());
    detail::SplineWork work{bend_second, bend_slope, bend_chord, bend_sweep};
    detail::add_bending_forces(d.bending_stiffness, bend_r, ends, work, into, bend_m);
  };

  // Newton's right-hand-side correction for slack segments of lines with bending (below).
  Eigen::VectorXd slack_push =
      Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(unknown_x.size()));
  bool pushed = false;

  // Residual (net static force on every unknown node) and, optionally, its Jacobian.
  std::vector<Triplet> triplets;
  // Node i of line l at the offsets u (fixed and coupled ends: at their points, offset zero).
  const auto place = [&](const Eigen::VectorXd& u, std::size_t l, int i) -> Place {
    const int b = node_unknown[l][static_cast<std::size_t>(i)];
    if (b >= 0) return {ref.segment<3>(3 * b), u.segment<3>(3 * b)};
    const int p = i == 0 ? lines_[l].anchor : lines_[l].fairlead;
    if (carried(p)) return {held[static_cast<std::size_t>(p)], Vec3::Zero()};
    const int c = coupled_index_[static_cast<std::size_t>(p)];
    return {c >= 0 ? state.coupled.positions[static_cast<std::size_t>(c)]
                   : system_.points[static_cast<std::size_t>(p)].position,
            Vec3::Zero()};
  };
  const auto residual = [&](const Eigen::VectorXd& u, Eigen::VectorXd& f,
                            Eigen::SparseMatrix<double>* jac) {
    f.setZero(n);
    if (jac != nullptr) {
      slack_push.setZero(n);
      pushed = false;
    }
    triplets.clear();
    const auto add_block = [&](int rb, int cb, const Mat3& k) {
      if (rb < 0 || cb < 0 || jac == nullptr) return;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          triplets.emplace_back(3 * rb + r, 3 * cb + c, k(r, c));
      }
    };
    for (std::size_t l = 0; l < lines_.size(); ++l) {
      const LineData& d = lines_[l];
      const auto& nu = node_unknown[l];
      const double l0 = d.segment_length;
      const double area = std::numbers::pi * d.diameter * d.diameter / 4.0;
      const double wet_weight = (d.mass_per_length - rho * area) * g;
      const double contact_k = env.seabed_stiffness * d.contact_diameter;
      Place ra = place(u, l, 0);
      // A cable line none of whose segments is taut (a stiff line placed at its unstretched
      // length) has a zero tangent: its segments then get their taut axial stiffness in the Newton
      // matrix (no force), so that the step is that of the taut line, not a gradient step.
      bool all_slack = jac != nullptr && d.bending_stiffness == 0.0;
      for (int i = 0; i < d.segments && all_slack; ++i)
        all_slack = chord(place(u, l, i), place(u, l, i + 1)).norm() <= l0 * (1.0 + 1e-12);
      for (int i = 0; i < d.segments; ++i) {
        const Place rb = place(u, l, i + 1);
        const Vec3 dr = chord(ra, rb);
        const double length = dr.norm();
        const Vec3 q = dr / length;
        const auto [t, slope] = detail::axial_tension_and_slope(d, length / l0 - 1.0);  // eq. 16-17
        const int ba = nu[static_cast<std::size_t>(i)], bb = nu[static_cast<std::size_t>(i) + 1];
        if (ba >= 0) f.segment<3>(3 * ba) += t * q;
        if (bb >= 0) f.segment<3>(3 * bb) -= t * q;
        // The exact tangent d(T q)/d r_b = (dT/dl) q q^T + (T / l)(I - q q^T) (zero for a slack
        // segment; the damping mu of the Newton step keeps the matrix regular).
        const Mat3 qq = q * q.transpose();
        // A slack segment of a line with bending stiffness gets its taut axial stiffness in the
        // Newton matrix: the bending forces then cannot fold it (the step restores its length;
        // the line search on the residual judges the step). Near zero strain the exact tangent is
        // kept, where the bending forces alone balance a segment without tension.
        const bool folded = slope == 0.0 && d.bending_stiffness > 0.0 && length < l0 * (1.0 - 1e-6);
        const double axial =
            folded || all_slack ? detail::axial_tension_and_slope(d, 1e-9).second : slope;
        if (folded && jac != nullptr) {
          // The step is that of the taut branch T = EA strain (negative here): it restores the
          // segment's length instead of leaving it folded.
          const Vec3 push = axial * (length / l0 - 1.0) * q;
          if (ba >= 0) slack_push.segment<3>(3 * ba) += push;
          if (bb >= 0) slack_push.segment<3>(3 * bb) -= push;
          pushed = true;
        }
        const Mat3 k = (axial / l0) * qq + (t / length) * (Mat3::Identity() - qq);
        add_block(ba, bb, k);
        add_block(bb, ba, k);
        add_block(ba, ba, -k);
        add_block(bb, bb, -k);
        ra = rb;
      }
      for (int i = 0; i <= d.segments; ++i) {
        const int b = nu[static_cast<std::size_t>(i)];
        if (b < 0) continue;
        const double share = (i == 0 || i == d.segments) ? 0.5 * l0 : l0;
        f[3 * b + 2] -= wet_weight * share;  // eq. 26
        const Vec3 rb_node = ref.segment<3>(3 * b) + u.segment<3>(3 * b);
        const double pen = penetration(rb_node);
        if (pen > 0.0) {
          const Vec3 normal = env.seabed_normal_at(rb_node.x(), rb_node.y());
          f.segment<3>(3 * b) += contact_k * share * pen * normal;
          add_block(b, b, -contact_k * share * normal * normal.transpose());
        }
      }
      if (d.bending_stiffness > 0.0) {
        const detail::SplineEnds ends = spline_ends(d, state.coupled);
        bend_r.resize(static_cast<std::size_t>(d.segments) + 1);
        for (int i = 0; i <= d.segments; ++i)
          bend_r[static_cast<std::size_t>(i)] = place(u, l, i).world();
        bending_of(d, ends, bend_f);
        for (int i = 0; i <= d.segments; ++i) {
          const int b = nu[static_cast<std::size_t>(i)];
          if (b >= 0) f.segment<3>(3 * b) += bend_f[static_cast<std::size_t>(i)];
        }
        if (jac != nullptr) {
          const double delta = 1e-6 * d.segment_length;
          for (int j = 0; j <= d.segments; ++j) {
            const int bj = nu[static_cast<std::size_t>(j)];
            if (bj < 0) continue;
            for (int c = 0; c < 3; ++c) {
              Vec3& rj = bend_r[static_cast<std::size_t>(j)];
              const double saved = rj[c];
              rj[c] = saved + delta;
              bending_of(d, ends, bend_fp);
              rj[c] = saved - delta;
              bending_of(d, ends, bend_f);
              rj[c] = saved;
              for (int i = 0; i <= d.segments; ++i) {
                const int bi = nu[static_cast<std::size_t>(i)];
                if (bi < 0) continue;
                const Vec3 col =
                    (bend_fp[static_cast<std::size_t>(i)] - bend_f[static_cast<std::size_t>(i)]) /
                    (2.0 * delta);
                for (int r = 0; r < 3; ++r) {
                  if (col[r] != 0.0) triplets.emplace_back(3 * bi + r, 3 * bj + c, col[r]);
                }
              }
            }
          }
        }
      }
    }
    for (std::size_t i = 0; i < system_.points.size(); ++i) {
      const int b = point_unknown[i];
      if (b >= 0) f.segment<3>(3 * b) += system_.points[i].applied_force(env);
    }
    if (jac) {
      jac->resize(n, n);
      jac->setFromTriplets(triplets.begin(), triplets.end());
    }
  };

  // A hanging start: a line one of whose ends is a free point holding nothing else hangs from its
  // other (held) end. Under a vertical load (the weights and buoyancies of line and point) it hangs
  // straight below the held end, or floats straight above it, wherever the deck puts the free
  // point, and what reaches the seabed lies on it, slack. The catenary between the two ends can
  // give neither: a vertical line has no horizontal span, and the free point's deck position is not
  // its equilibrium. Each hanging segment is stretched by the weight below it (the discrete line's
  // exact tension for a linear line), the lying nodes rest at the seabed's static penetration w /
  // (kb d), and the lying segments get a slack of kLyingSlack, so that they stay slack as Newton
  // moves the nodes by millimetres (without friction any slack layout on the seabed is in
  // equilibrium). False when the line does not hang so (then the catenary start below applies).
  constexpr double kLyingSlack = 1e-3;
  const auto hanging_start = [&](const LineData& d, const std::vector<int>& attached,
                                 const Vec3& held_a, const Vec3& held_b) {
    const auto loose_end = [&](int p) {
      const auto k = static_cast<std::size_t>(p);
      return free_offset_[k] >= 0 && attached[k] == 1;
    };
    const bool a_loose = loose_end(d.anchor), b_loose = loose_end(d.fairlead);
    if (a_loose == b_loose || d.bending_stiffness > 0.0) return false;
    const auto loose = static_cast<std::size_t>(a_loose ? d.anchor : d.fairlead);
    const Vec3 load = system_.points[loose].applied_force(env);
    const double l0 = d.segment_length;
    const double area = std::numbers::pi * d.diameter * d.diameter / 4.0;
    const double w = (d.mass_per_length - rho * area) * g;  // wet weight per length, N/m
    const double p = -load.z();                             // the free point's downward load, N
    if (load.x() != 0.0 || load.y() != 0.0 || !(w * p >= 0.0) || (w == 0.0 && p == 0.0))
      return false;
    const double down = w + p > 0.0 ? 1.0 : -1.0;
    const int segs = d.segments;
    const Vec3 top = a_loose ? held_b : held_a;
    Vec3 along = state.x.segment<3>(free_offset_[loose]) - top;  // the lying part's direction
    along.z() = 0.0;
    along = along.norm() > 1e-9 * l0 * segs ? Vec3(along.normalized()) : Vec3::UnitX();
    const double contact_k = env.seabed_stiffness * d.diameter;
    const double rest = contact_k > 0.0 ? w / contact_k : 0.0;  // static penetration, m
    const auto bed = [&](const Vec3& r) { return env.seabed_height(r.x(), r.y()) - rest; };
    // Nodes 0..segs from the held end; `hanging` of them hang, each segment carrying what hangs
    // below.
    std::vector<Vec3> r(static_cast<std::size_t>(segs) + 1, top);
    const auto hang = [&](int hanging, double end_load) {
      for (int k = 0; k + 1 < hanging; ++k) {
        const double below =
            end_load + w * l0 * (hanging - 1 - k - (hanging == segs + 1 ? 0.5 : 0.0));
        r[static_cast<std::size_t>(k) + 1] =
            r[static_cast<std::size_t>(k)] -
            down * l0 * (1.0 + std::abs(below) / d.ea) * Vec3::UnitZ();
      }
    };
    hang(segs + 1, p);
    int touchdown = segs + 1;  // first node on the seabed
    if (down > 0.0 && contact_k > 0.0 && bed(top) < top.z()) {
      for (int k = 1; k <= segs && touchdown > segs; ++k) {
        if (r[static_cast<std::size_t>(k)].z() < bed(r[static_cast<std::size_t>(k)])) touchdown = k;
      }
    }
    if (touchdown <= segs) {
      hang(touchdown, 0.0);
      // The first lying node under the last hanging one, at a slack spacing from it; then the rest.
      const Vec3 last = r[static_cast<std::size_t>(touchdown) - 1];
      const double gap = last.z() - bed(last), spacing = l0 * (1.0 - kLyingSlack);
      Vec3 at = last + std::sqrt(std::max(spacing * spacing - gap * gap, 0.0)) * along;
      for (int k = touchdown; k <= segs; ++k) {
        at.z() = bed(at);
        r[static_cast<std::size_t>(k)] = at;
        at += spacing * along;
      }
    }
    for (int i = 1; i < segs; ++i)
      state.x.segment<3>(d.offset + 3 * (i - 1)) =
          r[static_cast<std::size_t>(a_loose ? segs - i : i)];
    state.x.segment<3>(free_offset_[loose]) = r[static_cast<std::size_t>(segs)];
    return true;
  };

  // A taut start: nodes placed on a catenary whose length is adjusted so that the chords between
  // nodes (shorter than the arc they cut) match the segments' stretched lengths; from the
  // arc-length placement of make_state the segments of a stiff line are all slightly slack, where
  // the force residual is flat.
  if (opt.taut_start) {
    std::vector<int> attached(system_.points.size(), 0);  // line ends at each point
    for (const LineData& d : lines_) {
      ++attached[static_cast<std::size_t>(d.anchor)];
      ++attached[static_cast<std::size_t>(d.fairlead)];
    }
    for (std::size_t l = 0; l < lines_.size(); ++l) {
      const LineData& d = lines_[l];
      const Line& line = system_.lines[l];
      const LineType& type = system_.line_types[static_cast<std::size_t>(line.type)];
      const auto end = [&](int p) -> Vec3 {
        const auto k = static_cast<std::size_t>(p);
        if (carried(p)) return held[k];
        if (coupled_index_[k] >= 0)
          return state.coupled.positions[static_cast<std::size_t>(coupled_index_[k])];
        if (free_offset_[k] >= 0) return state.x.segment<3>(free_offset_[k]);
        return system_.points[k].position;
      };
      if (hanging_start(d, attached, end(d.anchor), end(d.fairlead))) continue;
      const Vec3 ra = end(d.anchor), rb = end(d.fairlead), span = rb - ra;
      const double xf = std::hypot(span.x(), span.y());
      if (xf <= 0.0) continue;
      CatenaryProblem p;
      p.horizontal_span = xf;
      p.vertical_span = span.z();
      p.axial_stiffness = type.axial_stiffness;
      p.weight_per_length = type.submerged_weight_per_length(env);
      p.seabed_clearance = std::max(ra.z() - env.seabed_height(ra.x(), ra.y()), 0.0);
      p.seabed_slope = std::atan(env.seabed_slope_at(ra.x(), ra.y()).dot(span.head<2>() / xf));
      double scale = 1.0;
      std::vector<CatenaryProfileSample> best;
      for (int k = 0; k < 4; ++k) {
        p.unstretched_length = line.unstretched_length * scale;
        const CatenarySolution c = solve_catenary(p);
        if (!c.converged()) break;
        best = catenary_profile(p, c, d.segments + 1);
        double chords = 0.0, targets = 0.0;
        for (std::size_t i = 1; i < best.size(); ++i) {
          chords += std::hypot(best[i].horizontal - best[i - 1].horizontal,
                               best[i].vertical - best[i - 1].vertical);
          targets +=
              d.segment_length * (1.0 + 0.5 * (best[i].tension + best[i - 1].tension) / d.ea);
        }
        const double ratio = targets / chords;
        scale *= ratio;
        if (std::abs(ratio - 1.0) < 1e-10) break;
      }
      if (best.empty()) continue;
      const Vec3 eh(span.x() / xf, span.y() / xf, 0.0);
      for (int i = 1; i < d.segments; ++i) {
        const auto& b = best[static_cast<std::size_t>(i)];
        state.x.segment<3>(d.offset + 3 * (i - 1)) =
            ra + b.horizontal * eh + b.vertical * Vec3::UnitZ();
      }
    }
  }

  Eigen::VectorXd u(n), f(n), f0(n), step(n), trial(n), ftrial(n);
  gather(state.x, ref);
  u.setZero();
  residual(u, f0, nullptr);
  Eigen::SparseMatrix<double> jac;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  int iterations = 0;
  double rnorm = f0.size() ? f0.cwiseAbs().maxCoeff() : 0.0;

  // Potential energy whose negative gradient is the residual: strain energy of the taut segments,
  // weight, seabed springs and the points' applied forces. The line search decreases it (a slack
  // segment leaves the force residual flat, the energy still falls as the nodes sag).
  // `energy_scale` gets the sum of T l over the segments: a segment's length carries a round-off of
  // a few eps, so its strain energy one of a few eps T l; with a stiff line (EA 1e10) the energy's
  // round-off is that, far above eps |E|.
  double energy_scale = 0.0;
  const auto energy = [&](const Eigen::VectorXd& uu, double beta) {
    double e = 0.0;
    energy_scale = 0.0;
    for (std::size_t l = 0; l < lines_.size(); ++l) {
      const LineData& d = lines_[l];
      const auto& nu = node_unknown[l];
      const double l0 = d.segment_length;
      const double area = std::numbers::pi * d.diameter * d.diameter / 4.0;
      const double wet_weight = (d.mass_per_length - rho * area) * g;
      const double contact_k = env.seabed_stiffness * d.contact_diameter;
      Place ra = place(uu, l, 0);
      for (int i = 0; i < d.segments; ++i) {
        const Place rb = place(uu, l, i + 1);
        const double length = chord(ra, rb).norm();
        e += detail::axial_strain_energy(d, length / l0 - 1.0) * l0;
        energy_scale += detail::axial_tension_and_slope(d, length / l0 - 1.0).first * length;
        ra = rb;
      }
      for (int i = 0; i <= d.segments; ++i) {
        const int bb = nu[static_cast<std::size_t>(i)];
        if (bb < 0) continue;
        const double share = (i == 0 || i == d.segments) ? 0.5 * l0 : l0;
        e += wet_weight * share * uu[3 * bb + 2];
        const double pen = penetration(Vec3(ref.segment<3>(3 * bb) + uu.segment<3>(3 * bb)));
        if (pen > 0.0) e += 0.5 * contact_k * share * pen * pen;
      }
    }
    for (std::size_t i = 0; i < system_.points.size(); ++i) {
      const int bb = point_unknown[i];
      if (bb >= 0) e -= system_.points[i].applied_force(env).dot(uu.segment<3>(3 * bb));
    }
    // The continuation residual R - beta Gamma is the negative gradient of E - beta Gamma . u.
    return e - beta * f0.dot(uu);
  };

  // Damped Newton on the energy: (K + mu I) step = R with K = -dR/du the tangent stiffness; mu
  // grows when K is not positive definite along the step (slack segments) and shrinks again after a
  // full step.
  double mu = 0.0;
  Eigen::SparseMatrix<double> system_matrix, identity(n, n);
  identity.setIdentity();
  // A segment's taut axial stiffness EA / l0, largest over the lines: the scale of the shift mu
  // when every segment is slack and the tangent is zero (a shift of zero would leave the matrix
  // singular at every attempt).
  double taut_scale = 0.0;
  for (const LineData& d : lines_)
    taut_scale =
        std::max(taut_scale, detail::axial_tension_and_slope(d, 1e-9).second / d.segment_length);
  // Newton on R(u) - beta R(u0) = 0 from the current u; true when it converged. It stalls (false)
  // when `stall_limit` iterations in a row leave the residual above half its value at the last
  // halving: plain Newton then hands over to the continuation, a continuation step halves its
  // decrement.
  const auto newton = [&](double beta, int stall_limit) {
    double best = std::numeric_limits<double>::infinity();
    int without_progress = 0;
    for (;;) {
      residual(u, f, &jac);
      f -= beta * f0;
      rnorm = f.size() ? f.cwiseAbs().maxCoeff() : 0.0;
      double stiffness_scale = 0.0;
      for (int k = 0; k < jac.outerSize(); ++k) {
        for (Eigen::SparseMatrix<double>::InnerIterator it(jac, k); it; ++it) {
          if (it.row() == it.col()) stiffness_scale = std::max(stiffness_scale, -it.value());
        }
      }
      // The residual cannot be resolved below the round-off of the segment vectors (reference
      // chords plus offsets, of the order of a segment length) times the stiffness, nor below that
      // of the bending forces, which the spline forms from world positions (their stiffest mode
      // 48 EI / l0^3, Section 9.16).
      double max_l0 = 0.0, bending_k = 0.0;
      for (const LineData& d : lines_) {
        max_l0 = std::max(max_l0, d.segment_length);
        if (d.bending_stiffness > 0.0)
          bending_k =
              std::max(bending_k, 48.0 * d.bending_stiffness / std::pow(d.segment_length, 3));
      }
      const double world = n > 0 ? (ref + u).cwiseAbs().maxCoeff() : 0.0;
      const double floor = std::numeric_limits<double>::epsilon() *
                           std::max(2.0 * max_l0 * stiffness_scale, 4.0 * world * bending_k);
      if (rnorm <= std::max(opt.force_tolerance, floor)) return true;
      if (iterations >= opt.max_iterations) return false;
      if (rnorm <= 0.5 * best) {
        best = rnorm;
        without_progress = 0;
      } else if (++without_progress > stall_limit) {
        return false;
      }
      ++iterations;
      // The merit the line search lowers: the potential energy for a cable system; with bending
      // (whose spline forces have no simple potential) half the squared force residual.
      const auto merit = [&](const Eigen::VectorXd& uu) {
        if (!has_bending) return energy(uu, beta);
        residual(uu, ftrial, nullptr);
        ftrial -= beta * f0;
        return 0.5 * ftrial.squaredNorm();
      };
      const double shift_scale = stiffness_scale > 0.0 ? stiffness_scale : taut_scale;
      energy_scale = 0.0;
      const double e0 = merit(u);
      // Below this the energy change is round-off: 8 eps T l per segment, or 1e-11 of the energy.
      const double energy_noise =
          std::max(kStaticEnergyNoiseShare * (std::abs(e0) + 1.0),
                   8.0 * std::numeric_limits<double>::epsilon() * energy_scale);
      bool accepted = false;
      for (int attempt = 0; attempt < kStaticShiftAttempts && !accepted; ++attempt) {
        system_matrix = -jac + mu * identity;
        lu.compute(system_matrix);
        if (lu.info() == Eigen::Success)
          step = pushed ? Eigen::VectorXd(lu.solve(f + slack_push)) : Eigen::VectorXd(lu.solve(f));
        // Rate of decrease of the merit along the step (a step with the slack correction is
        // judged by the merit values alone).
        const double slope = pushed        ? f.squaredNorm() * 1e-12
                             : has_bending ? -f.dot(jac * step)
                                           : step.dot(f);
        if (lu.info() != Eigen::Success || !step.allFinite() || !(slope > 0.0)) {
          mu = std::max(4.0 * mu, kStaticMinShift * shift_scale);
          continue;
        }
        // Armijo backtracking on the energy, with no node moving more than a quarter of a segment.
        double min_l0 = std::numeric_limits<double>::infinity();
        for (const LineData& d : lines_)
          min_l0 = std::min(min_l0, d.segment_length);
        double alpha = 1.0;
        for (Eigen::Index b = 0; b < n / 3; ++b) {
          const double move = step.segment<3>(3 * b).norm();
          if (alpha * move > kStaticMaxMoveShare * min_l0)
            alpha = kStaticMaxMoveShare * min_l0 / move;
        }
        for (int ls = 0; ls < kStaticLineSearchHalvings; ++ls) {
          trial = u + alpha * step;
          const double e1 = merit(trial);
          // Near the solution the energy change falls below its round-off: then the force residual
          // decides.
          bool better = std::isfinite(e1) && e1 <= e0 - kStaticArmijo * alpha * slope;
          if (!better && std::isfinite(e1) && std::abs(e1 - e0) <= energy_noise) {
            residual(trial, ftrial, nullptr);
            ftrial -= beta * f0;
            better = ftrial.norm() < f.norm();
          }
          if (better) {
            u = trial;
            accepted = true;
            break;
          }
          alpha *= 0.5;
        }
        if (accepted) {
          mu = alpha == 1.0 ? 0.25 * mu : mu;
        } else {
          mu = std::max(4.0 * mu, kStaticMinShift * shift_scale);
        }
      }
      if (!accepted) {
        // At the round-off floor no step lowers the energy: converged as far as doubles allow.
        double scale = 0.0;
        for (const auto& nf : state.results().node_forces) {
          for (const Vec3& v : nf)
            scale = std::max(scale, v.norm());
        }
        return rnorm <= kStaticRoundOffShare * scale + opt.force_tolerance;
      }
    }
  };

  const Eigen::VectorXd u0 = u;
  bool ok = newton(0.0, opt.stall_iterations);
  if (!ok && opt.continuation) {
    // eq. 27-28: 0 = R(u) - beta Gamma with Gamma = R(u0), beta from 1 (u0 solves it) down to 0 in
    // adaptive steps.
    u = u0;
    // A step from the last solution gets at least the default patience (the energy descent through
    // slack segments raises the residual for a while), whatever stall_iterations forced plain
    // Newton to give up.
    const int continuation_stall =
        std::max(opt.stall_iterations, LumpedMassStaticsOptions{}.stall_iterations);
    double beta = 1.0, delta = 0.5;
    ok = true;
    while (beta > 0.0 && iterations < opt.max_iterations) {
      const double next = std::max(beta - delta, 0.0);
      const Eigen::VectorXd saved = u;
      // Each step starts undamped: the shift a stalled solve built up would keep its steps short.
      mu = 0.0;
      if (newton(next, continuation_stall)) {
        beta = next;
        ++sum.continuation_steps;
        delta = std::min(2.0 * delta, 1.0);
      } else {
        u = saved;
        delta *= 0.5;
        if (delta < kStaticMinContinuationStep) {
          ok = false;
          break;
        }
      }
    }
    ok = ok && beta == 0.0 && newton(0.0, continuation_stall);
  }
  // The residual of the problem itself (after a failed continuation rnorm is that of a beta > 0).
  residual(u, f, nullptr);
  sum.iterations = iterations;
  sum.residual = f.size() ? f.cwiseAbs().maxCoeff() : 0.0;
  rnorm = sum.residual;
  sum.status = ok ? SolverStatus::Converged
                  : (iterations >= opt.max_iterations ? SolverStatus::MaxIterations
                                                      : SolverStatus::NoDescent);
  if (!ok) {
    sum.message = fmt::format(
        "lumped-mass statics stopped after {} iterations and {} continuation steps with a force "
        "residual of {:.6g} N",
        iterations, sum.continuation_steps, rnorm);
  }
  scatter(u, state.x);
  // At rest.
  for (const LineData& d : lines_)
    state.x.segment(d.offset + 3 * (d.segments - 1), 3 * (d.segments - 1)).setZero();
  for (const Eigen::Index off : free_offset_) {
    if (off >= 0) state.x.segment<3>(off + 3).setZero();
  }
  for (auto& v : state.coupled.velocities)
    v.setZero();
  if (rigid_) rigid_->at_rest(state.x);
  evaluate(state);
  // Viscoelastic lines at rest on the solved shape: their static springs carry the static tension.
  if (std::any_of(lines_.begin(), lines_.end(),
                  [](const LineData& d) { return d.viscoelastic_offset >= 0; })) {
    detail::set_viscoelastic_rest(lines_, state);
    evaluate(state);
  }
  // SYROPE lines at rest on it too (rope.hpp): each segment on its working curve.
  if (has_syrope_) {
    detail::set_syrope_rest(lines_, state);
    evaluate(state);
  }
  return sum;
}

}  // namespace moorsim
