// The elastic catenary of one line (docs/theory.md, "Single line"). The problem is first oriented
// so that end A is the lower end (a line whose B end is lower is solved mirrored and mapped back),
// then solved in one of four forms: straight (weightless or linear spring), suspended, resting on
// the seabed at A (with Coulomb friction), or U-shaped (both ends above the seabed, the middle
// resting on it). Every form has its analytic Jacobian; the spans are evaluated in forms free of
// cancellation so that light, heavy, buoyant and nearly vertical lines are all accurate.
#include "moorsim/catenary.hpp"

#include "moorsim/error.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "statics/catenary_math.hpp"

namespace moorsim {

const char* to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::Converged:
      return "converged";
    case SolverStatus::MaxIterations:
      return "max_iterations";
    case SolverStatus::NoDescent:
      return "no_descent";
    case SolverStatus::InvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

const char* to_string(CatenaryProfileKind kind) {
  switch (kind) {
    case CatenaryProfileKind::Suspended:
      return "suspended";
    case CatenaryProfileKind::SeabedContact:
      return "seabed_contact";
    case CatenaryProfileKind::UShape:
      return "u_shape";
    case CatenaryProfileKind::Straight:
      return "straight";
    case CatenaryProfileKind::Slack:
      return "slack";
  }
  return "unknown";
}

namespace {

/// Where round-off stops the iteration short of CatenaryOptions::tolerance, a residual within this
/// factor of it still counts as converged (as CatenaryOptions documents): the default tolerance,
/// 1e-15 of the spans, is a few ulps, below what the span equations' round-off always reaches.
constexpr double kCatenaryRoundOffFactor = 1e3;
/// A Newton step smaller than this share of the unknowns (H, and V + H) changes them by a few
/// ulps only: the iteration has stagnated at double precision.
constexpr double kCatenaryStagnantStep = 1e-15;
/// Line-search halvings of a step: 2^-40 (1e-12) of a step moves H and V by their round-off.
constexpr int kCatenaryLineSearchHalvings = 40;

}  // namespace

void CatenaryOptions::validate() const {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance) || tolerance >= 1e-2) {
    throw InputError(
        fmt::format("CatenaryOptions::tolerance must be in (0, 0.01), got {}", tolerance));
  }
  if (max_iterations < 1 || max_iterations > 100000) {
    throw InputError(fmt::format("CatenaryOptions::max_iterations must be in [1, 100000], got {}",
                                 max_iterations));
  }
}

namespace detail {

using Mat23 = Eigen::Matrix<double, 2, 3>;

// Columns of the 2x3 stiffness from a 2x2 derivative with respect to (XF, ZF) when the seabed plays
// no part: d/d(height of A) = -d/dZF, d/d(height of B) = +d/dZF.
Mat23 from_span_derivative(const Eigen::Matrix2d& d) {
  Mat23 k;
  k.col(0) = d.col(0);
  k.col(1) = -d.col(1);
  k.col(2) = d.col(1);
  return k;
}

// The oriented problem: A is the lower end, ZF >= 0.
struct Oriented {
  double xf, zf, length, ea, w, cb, clearance;
  double slope = 0.0;  // rise of the seabed toward the upper end, rad
  bool contact_possible() const { return w > 0.0 && std::isfinite(clearance); }
};

// The problem seen from its lower end.
Oriented orient(const CatenaryProblem& q) {
  Oriented p{q.horizontal_span, std::abs(q.vertical_span), q.unstretched_length,
             q.axial_stiffness, q.weight_per_length,       q.seabed_friction,
             q.seabed_clearance};
  p.slope = q.seabed_slope;
  if (q.lower_end_is_b()) {
    p.clearance = q.seabed_clearance + q.vertical_span;  // height of B, the lower end
    p.slope = -q.seabed_slope;                           // seen from B the seabed rises toward A
  }
  return p;
}

double span_scale(const Oriented& p) {
  return std::max({p.length, p.xf, p.zf});
}

// ---- straight line (weightless or linear spring) ----
void solve_straight(const Oriented& p, CatenarySolution& s) {
  const double d = hypot2(p.xf, p.zf);
  s.iterations = 0;
  s.residual = 0.0;
  s.status = SolverStatus::Converged;
  if (d <= p.length || d == 0.0) {
    s.kind = CatenaryProfileKind::Slack;
    return;  // everything stays zero
  }
  s.kind = CatenaryProfileKind::Straight;
  const double tension = p.ea * (d - p.length) / p.length;
  const Eigen::Vector2d e(p.xf / d, p.zf / d);
  s.horizontal_tension = tension * e.x();
  s.vertical_tension = tension * e.y();
  // d(force on B)/d(position of B) = -[(EA/L) e e^T + (T/d)(I - e e^T)].
  const Eigen::Matrix2d k = (p.ea / p.length) * e * e.transpose() +
                            (tension / d) * (Eigen::Matrix2d::Identity() - e * e.transpose());
  s.force_on_b = -tension * e;
  s.force_on_a = tension * e;
  s.stiffness_b = from_span_derivative(-k);
  s.stiffness_a = from_span_derivative(k);
  s.unknowns = {s.horizontal_tension, s.vertical_tension, 0.0};
}

// ---- Newton on (H, V) for the suspended and the seabed-contact forms ----
struct Eval2 {
  Eigen::Vector2d span;  // (x, z) for the given (H, V)
  Eigen::Matrix2d jac;   // d(x, z)/d(H, V)
};

Eval2 evaluate_suspended(const Oriented& p, double h, double v) {
  const SuspendedSpans e = suspended_spans(h, v, p.w, p.length, p.ea);
  return {{e.x, e.z}, e.jacobian};
}

// Seabed contact at A (V < wL) or suspended (V >= wL): the two forms meet with matching values and
// slopes.
Eval2 evaluate_contact(const Oriented& p, double h, double v) {
  if (v >= p.w * p.length) return evaluate_suspended(p, h, v);
  const ContactSpans e = contact_spans(h, std::max(v, 0.0), p.w, p.length, p.ea, p.cb);
  return {{e.x, e.z}, e.jacobian};
}

// Safeguarded Newton on (H, V): H stays positive and V above v_min (each shrinks toward its bound
// by at most a factor of 10 per step); backtracking on the max-norm of the span residual.
// Lower end on a seabed sloping at `slope` (rising toward the upper end), Coulomb friction cb: the
// grounded length LB lies along the slope, the line lifts off tangent to it (there V = H
// tan(slope)), and the suspended length Ls = (V - H tan(slope)) / w rises from the touchdown point
// to the upper end. Along the slope the tension falls toward the lower end by g = w (sin + cb cos)
// per unit length (floored at zero). docs/theory.md, "Sloped seabed".
struct SlopedGround {
  double lb = 0.0, tension_touchdown = 0.0, tension_lower = 0.0, gradient = 0.0;
};

SlopedGround sloped_ground(const Oriented& p, double h, double v) {
  SlopedGround g;
  const double c = std::cos(p.slope), t = std::tan(p.slope);
  const double ls = std::clamp((v - h * t) / p.w, 0.0, p.length);
  g.lb = p.length - ls;
  g.tension_touchdown = h / c;
  g.gradient = p.w * (std::sin(p.slope) + p.cb * c);
  g.tension_lower = std::max(g.tension_touchdown - g.gradient * g.lb, 0.0);
  return g;
}

Eval2 evaluate_sloped(const Oriented& p, double h, double v) {
  const double c = std::cos(p.slope), sn = std::sin(p.slope), t = std::tan(p.slope);
  const double ls_raw = (v - h * t) / p.w;
  if (ls_raw >= p.length)
    return evaluate_suspended(p, h, v);  // leaves the seabed steeper than it: no contact
  const double ls = std::max(ls_raw, 1e-12 * p.length);
  const double lb = p.length - ls;
  const double tt = h / c;
  const double g = p.w * (sn + p.cb * c);
  // Stretch of the grounded part, (1/EA) times the integral of its tension.
  double stretch, ds_dt, ds_dlb;
  if (g > 0.0 && lb > tt / g) {
    stretch = tt * tt / (2.0 * g * p.ea);
    ds_dt = tt / (g * p.ea);
    ds_dlb = 0.0;
  } else {
    stretch = (tt * lb - 0.5 * g * lb * lb) / p.ea;
    ds_dt = lb / p.ea;
    ds_dlb = (tt - g * lb) / p.ea;
  }
  const SuspendedSpans sus =
      suspended_spans(h, v, p.w, ls, p.ea);  // its lower tension is Va = H tan(slope)
  const double dxs_dls = c + h / p.ea, dzs_dls = sn + h * t / p.ea;
  const double dls_dh = -t / p.w, dls_dv = 1.0 / p.w;
  const double dtt_dh = 1.0 / c;
  // Grounded extent along the slope and its derivatives (LB = L - Ls).
  const double ground = lb + stretch;
  const double dground_dh = -dls_dh + ds_dt * dtt_dh - ds_dlb * dls_dh;
  const double dground_dv = -dls_dv - ds_dlb * dls_dv;
  Eval2 e;
  e.span = {ground * c + sus.x, ground * sn + sus.z};
  e.jac(0, 0) = sus.jacobian(0, 0) + dxs_dls * dls_dh + c * dground_dh;
  e.jac(0, 1) = sus.jacobian(0, 1) + dxs_dls * dls_dv + c * dground_dv;
  e.jac(1, 0) = sus.jacobian(1, 0) + dzs_dls * dls_dh + sn * dground_dh;
  e.jac(1, 1) = sus.jacobian(1, 1) + dzs_dls * dls_dv + sn * dground_dv;
  return e;
}

template <typename Evaluate>
void newton_hv(const Oriented& p, const CatenaryOptions& opt, Evaluate&& evaluate, double v_min,
               double& h, double& v, CatenarySolution& s) {
  const double scale = span_scale(p);
  const double tol = opt.tolerance * scale;
  const Eigen::Vector2d target(p.xf, p.zf);
  const double h_floor = 1e-13 * (std::abs(p.w) * p.length + std::abs(v)) + 1e-300;
  Eval2 e = evaluate(h, v);
  Eigen::Vector2d r = e.span - target;
  double rnorm = r.cwiseAbs().maxCoeff();
  s.status = SolverStatus::MaxIterations;
  int it = 0;
  for (; it < opt.max_iterations; ++it) {
    if (rnorm <= tol) {
      s.status = SolverStatus::Converged;
      break;
    }
    const double det = e.jac.determinant();
    Eigen::Vector2d step;
    if (std::isfinite(det) && det != 0.0) {
      step = -e.jac.inverse() * r;
    } else {
      s.status = SolverStatus::NoDescent;
      break;
    }
    // Keep H positive: never shrink it by more than a factor of 10 in one step.
    double alpha = 1.0;
    if (h + step.x() < 0.1 * h) alpha = 0.9 * h / -step.x();
    if (std::isfinite(v_min) && v + alpha * step.y() < v_min + 0.1 * (v - v_min))
      alpha = 0.9 * (v - v_min) / -step.y();
    // Backtracking on the max-norm of the span residual.
    bool accepted = false;
    for (int ls = 0; ls < kCatenaryLineSearchHalvings; ++ls) {
      const double h_try = std::max(h + alpha * step.x(), h_floor);
      const double v_try = v + alpha * step.y();
      const Eval2 e_try = evaluate(h_try, v_try);
      const Eigen::Vector2d r_try = e_try.span - target;
      const double n_try = r_try.cwiseAbs().maxCoeff();
      if (std::isfinite(n_try) && (n_try < rnorm || n_try <= tol)) {
        h = h_try;
        v = v_try;
        e = e_try;
        r = r_try;
        rnorm = n_try;
        accepted = true;
        break;
      }
      alpha *= 0.5;
    }
    if (!accepted) {
      // At the round-off floor no step decreases the residual any more.
      s.status = rnorm <= kCatenaryRoundOffFactor * tol ? SolverStatus::Converged
                                                        : SolverStatus::NoDescent;
      break;
    }
    if (std::abs(alpha * step.x()) <= kCatenaryStagnantStep * h &&
        std::abs(alpha * step.y()) <= kCatenaryStagnantStep * (std::abs(v) + h) &&
        rnorm <= kCatenaryRoundOffFactor * tol) {
      s.status = SolverStatus::Converged;
      ++it;
      break;
    }
  }
  if (s.status == SolverStatus::MaxIterations && rnorm <= tol) s.status = SolverStatus::Converged;
  s.iterations += it;
  s.residual = rnorm;
}

// Fills the forces and stiffnesses of a suspended or contact solution from (H, V).
void finish_hv(const Oriented& p, double h, double v, const Eigen::Matrix2d& jac, bool contact,
               CatenarySolution& s) {
  s.horizontal_tension = h;
  s.vertical_tension = v;
  s.force_on_b = {-h, -v};
  // dH, dV per d(XF, ZF): the inverse of the span Jacobian.
  const Eigen::Matrix2d dhv = jac.inverse();
  const Eigen::Matrix2d kb = -dhv;  // force on B = -(H, V)
  Eigen::Matrix2d ka;
  if (contact && v < p.w * p.length) {
    // Anchor force: horizontal tension left after friction along the grounded length; no vertical
    // force.
    const double lb = p.length - v / p.w;
    const double ha = h - p.cb * p.w * lb;
    if (ha > 0.0) {
      s.force_on_a = {ha, 0.0};
      // d(ha) = dH + CB dV.
      ka.row(0) = dhv.row(0) + p.cb * dhv.row(1);
    } else {
      s.force_on_a = {0.0, 0.0};
      ka.row(0).setZero();
    }
    ka.row(1).setZero();
    s.seabed_length = lb;
    s.kind = CatenaryProfileKind::SeabedContact;
  } else {
    s.force_on_a = {h, v - p.w * p.length};
    ka = dhv;
    s.seabed_length = 0.0;
    s.kind = CatenaryProfileKind::Suspended;
  }
  s.stiffness_b = from_span_derivative(kb);
  s.stiffness_a = from_span_derivative(ka);
  s.unknowns = {h, v, 0.0};
}

// Length of a vertical hanging piece of weight w that spans height z: z = Lh + w Lh^2/(2 EA).
double vertical_hanging_length(double z, double w, double ea) {
  return 2.0 * z / (1.0 + std::sqrt(1.0 + 2.0 * w * z / ea));
}

// The line lies slack on the seabed, hanging vertically below B: H = 0.
void finish_slack_on_seabed(const Oriented& p, double lh, CatenarySolution& s) {
  const double v = p.w * lh;
  s.status = SolverStatus::Converged;
  s.residual = 0.0;
  s.kind = CatenaryProfileKind::SeabedContact;
  s.horizontal_tension = 0.0;
  s.vertical_tension = v;
  s.force_on_b = {0.0, -v};
  s.force_on_a = {0.0, 0.0};
  s.seabed_length = p.length - lh;
  // Only the hanging length responds: dV/dZF = w / (dz/dLh).
  const double dv_dz = p.w / (1.0 + p.w * lh / p.ea);
  Eigen::Matrix2d kb = Eigen::Matrix2d::Zero();
  kb(1, 1) = -dv_dz;
  s.stiffness_b = from_span_derivative(kb);
  s.stiffness_a.setZero();
  s.unknowns = {0.0, v, 0.0};
}

// ---- U shape: unknowns (H, Vb, Va), hanging pieces from touchdown points up to B and up to A ----
struct EvalU {
  Eigen::Vector3d residual;  // (x - XF, zB - (c + ZF), zA - c)
  Eigen::Matrix3d jac;       // d residual / d(H, Vb, Va)
  double grounded;           // Lg
};

EvalU evaluate_u(const Oriented& p, double h, double vb, double va) {
  const ContactSpans b = contact_spans(h, vb, p.w, vb / p.w, p.ea, 0.0);
  const ContactSpans a = contact_spans(h, va, p.w, va / p.w, p.ea, 0.0);
  // contact_spans with L = V/w is exactly one hanging piece (no grounded length).
  EvalU e;
  const double lg = p.length - (va + vb) / p.w;
  const double stretch = 1.0 + h / p.ea;
  e.grounded = lg;
  e.residual = {a.x + b.x + lg * stretch - p.xf, b.z - (p.clearance + p.zf), a.z - p.clearance};
  // Derivatives of the hanging pieces: their length moves with V (L = V/w), which contact_spans'
  // Jacobian (at fixed L) already accounts for through LB = L - V/w = 0 terms; recompute directly
  // here.
  const auto piece = [&](double v) {
    const double sv = hypot2(h, v);
    Eigen::Matrix2d j;
    j(0, 0) = asinh_ratio(v, h) / p.w - v / (p.w * sv) + v / (p.w * p.ea);  // dx/dH
    j(0, 1) = h / (p.w * sv) + h / (p.w * p.ea);                            // dx/dV
    j(1, 0) = (h / sv - 1.0) / p.w;                                         // dz/dH
    j(1, 1) = v / (p.w * sv) + v / (p.w * p.ea);                            // dz/dV
    return j;
  };
  const Eigen::Matrix2d jb = piece(vb);
  const Eigen::Matrix2d ja = piece(va);
  e.jac.setZero();
  e.jac(0, 0) = ja(0, 0) + jb(0, 0) + lg / p.ea;
  e.jac(0, 1) = jb(0, 1) - stretch / p.w;
  e.jac(0, 2) = ja(0, 1) - stretch / p.w;
  e.jac(1, 0) = jb(1, 0);
  e.jac(1, 1) = jb(1, 1);
  e.jac(2, 0) = ja(1, 0);
  e.jac(2, 2) = ja(1, 1);
  return e;
}

void solve_u(const Oriented& p, const CatenaryOptions& opt, double h, double vb, double va,
             CatenarySolution& s) {
  const double tol = opt.tolerance * span_scale(p);
  // Slack U: even with H -> 0 (both pieces vertical) the grounded part is longer than the room
  // between them.
  const double lha = vertical_hanging_length(p.clearance, p.w, p.ea);
  const double lhb = vertical_hanging_length(p.clearance + p.zf, p.w, p.ea);
  if (p.length - lha - lhb >= p.xf) {
    s.status = SolverStatus::Converged;
    s.residual = 0.0;
    s.kind = CatenaryProfileKind::UShape;
    s.horizontal_tension = 0.0;
    s.vertical_tension = p.w * lhb;
    s.force_on_b = {0.0, -p.w * lhb};
    s.force_on_a = {0.0, -p.w * lha};
    s.seabed_length = p.length - lha - lhb;
    s.stiffness_b.setZero();
    s.stiffness_a.setZero();
    s.stiffness_b(1, 2) = -p.w / (1.0 + p.w * lhb / p.ea);
    s.stiffness_a(1, 1) = -p.w / (1.0 + p.w * lha / p.ea);
    s.unknowns = {0.0, p.w * lhb, p.w * lha};
    return;
  }
  Eigen::Vector3d u(std::max(h, 1e-6 * p.w * p.length), std::max(vb, 1e-3 * p.w * p.length),
                    std::max(va, 1e-3 * p.w * p.length));
  EvalU e = evaluate_u(p, u[0], u[1], u[2]);
  double rnorm = e.residual.cwiseAbs().maxCoeff();
  s.status = SolverStatus::MaxIterations;
  int it = 0;
  for (; it < opt.max_iterations; ++it) {
    if (rnorm <= tol) {
      s.status = SolverStatus::Converged;
      break;
    }
    const Eigen::Vector3d step = -e.jac.partialPivLu().solve(e.residual);
    if (!step.allFinite()) {
      s.status = SolverStatus::NoDescent;
      break;
    }
    double alpha = 1.0;
    for (int k = 0; k < 3; ++k) {
      if (u[k] + alpha * step[k] < 0.1 * u[k]) alpha = 0.9 * u[k] / -step[k];
    }
    bool accepted = false;
    for (int ls = 0; ls < kCatenaryLineSearchHalvings; ++ls) {
      const Eigen::Vector3d u_try = u + alpha * step;
      const EvalU e_try = evaluate_u(p, u_try[0], u_try[1], u_try[2]);
      const double n_try = e_try.residual.cwiseAbs().maxCoeff();
      if (std::isfinite(n_try) && e_try.grounded >= 0.0 && (n_try < rnorm || n_try <= tol)) {
        u = u_try;
        e = e_try;
        rnorm = n_try;
        accepted = true;
        break;
      }
      alpha *= 0.5;
    }
    if (!accepted) {
      s.status = rnorm <= kCatenaryRoundOffFactor * tol ? SolverStatus::Converged
                                                        : SolverStatus::NoDescent;
      break;
    }
  }
  if (it == opt.max_iterations && rnorm <= tol) s.status = SolverStatus::Converged;
  s.iterations += it;
  s.residual = rnorm;
  s.kind = CatenaryProfileKind::UShape;
  const double hh = u[0], vb2 = u[1], va2 = u[2];
  s.horizontal_tension = hh;
  s.vertical_tension = vb2;
  s.force_on_b = {-hh, -vb2};
  s.force_on_a = {hh, -va2};
  s.seabed_length = e.grounded;
  // Residual rows are (x - XF, zB - hB, zA - hA): d(H, Vb, Va)/d(XF, hB, hA) = J^-1.
  const Eigen::Matrix3d du = e.jac.inverse();
  // Reorder to columns (XF, height of A, height of B).
  Mat23 kb, ka;
  for (int r = 0; r < 2; ++r) {
    // force_on_b = (-H, -Vb): rows of du 0 and 1.
    const int row_b = r == 0 ? 0 : 1;
    kb(r, 0) = -du(row_b, 0);
    kb(r, 1) = -du(row_b, 2);
    kb(r, 2) = -du(row_b, 1);
  }
  // force_on_a = (H, -Va): rows 0 and 2.
  ka(0, 0) = du(0, 0);
  ka(0, 1) = du(0, 2);
  ka(0, 2) = du(0, 1);
  ka(1, 0) = -du(2, 0);
  ka(1, 1) = -du(2, 2);
  ka(1, 2) = -du(2, 1);
  s.stiffness_b = kb;
  s.stiffness_a = ka;
  s.unknowns = u;
}

// Peyrot and Goulois' initial guess (as in MAP), with an elastic estimate for taut lines.
Eigen::Vector2d initial_guess(const Oriented& p) {
  const double chord = hypot2(p.xf, p.zf);
  double lambda;
  if (p.xf <= 0.0) {
    lambda = 1e6;
  } else if (chord >= p.length) {
    lambda = 0.2;
  } else {
    lambda = std::sqrt(3.0 * ((p.length * p.length - p.zf * p.zf) / (p.xf * p.xf) - 1.0));
  }
  double h = std::abs(p.w * p.xf / (2.0 * lambda));
  double v = 0.5 * p.w * (p.zf / std::tanh(lambda) + p.length);
  if (chord > 0.0 && chord >= 0.999 * p.length) {
    // Nearly taut: the tension is set by the stretch.
    const double t =
        p.ea * std::max(chord - p.length, 1e-4 * p.length) / p.length + std::abs(p.w) * p.length;
    h = std::max(h, t * p.xf / chord);
    v = t * p.zf / chord + 0.5 * p.w * p.length;
  }
  return {std::max(h, 1e-8 * (std::abs(p.w) * p.length + 1.0)), v};
}

// Height of the lowest point of a suspended line relative to A (0 if the lowest point is A itself).
double lowest_point_height(const Oriented& p, double h, double v) {
  const double va =
      v - p.w * p.length;  // vertical tension at A (negative: the line leaves A downward)
  if (va >= 0.0 || p.w <= 0.0) return 0.0;
  const double la = -va / p.w;  // unstretched length from A to the vertex
  const ContactSpans piece = contact_spans(h, -va, p.w, la, p.ea, 0.0);
  return -piece.z;
}

// Vertical line: XF = 0. One unknown, V; H = 0.
// Vertical line: XF = 0, H = 0. In each form the span is linear in V, so the solution is
// closed-form:
// - taut (V and Va = V - w L of one sign): z = L + (V L - w L^2 / 2) / EA;
// - folded (V and Va of opposite signs, the line hangs down from both ends to a vertex, or floats
// up to one when
//   buoyant): z = L (V + Va) / (|V| + |Va|) + (V L - w L^2 / 2) / EA = L - 2 V / |w| ... linear
//   with slope 2 / |w| + L / EA;
// - resting on the seabed below B (A on the seabed) or folded onto it (both ends above it): the
// slack forms.
void solve_vertical(const Oriented& p, const CatenaryOptions& opt, CatenarySolution& s) {
  const double wl = p.w * p.length, stretch = p.length / p.ea;
  const double z_at_unfold =
      p.length + 0.5 * wl * stretch;  // V = w L (w > 0) or V = 0 (w < 0): Va or V is zero
  const bool on_seabed = p.contact_possible() && p.clearance <= 1e-9 * span_scale(p);
  double v, dz;
  bool folded;
  if (p.w > 0.0 ? p.zf >= z_at_unfold : p.zf >= p.length + 0.5 * wl * stretch) {
    v = (p.zf - p.length) / stretch + 0.5 * wl;  // taut
    dz = stretch;
    folded = false;
  } else if (on_seabed) {
    finish_slack_on_seabed(p, vertical_hanging_length(p.zf, p.w, p.ea), s);
    return;
  } else if (p.w > 0.0) {
    // z = 2 V / w - L + (V L - w L^2 / 2) / EA
    dz = 2.0 / p.w + stretch;
    v = (p.zf + p.length + 0.5 * wl * stretch) / dz;
    folded = true;
  } else {
    // Buoyant: V < 0 < Va, z = L - 2 V / w + (V L - w L^2 / 2) / EA
    dz = -2.0 / p.w + stretch;
    v = (p.zf - p.length + 0.5 * wl * stretch) / dz;
    folded = true;
  }
  const double va = v - wl;
  if (folded && p.contact_possible()) {
    // The vertex hangs La = -Va / w below A: when that reaches the seabed the fold lies on it (a
    // slack U).
    const double la = -va / p.w;
    if (la + p.w * la * la / (2.0 * p.ea) >= p.clearance) {
      solve_u(p, opt, 0.0, v, -va, s);
      return;
    }
  }
  s.status = SolverStatus::Converged;
  s.iterations = 0;
  s.residual = 0.0;
  s.kind = CatenaryProfileKind::Suspended;
  s.horizontal_tension = 0.0;
  s.vertical_tension = v;
  s.force_on_b = {0.0, -v};
  s.force_on_a = {0.0, va};
  // Horizontal stiffness: the limit of dH/dXF = 1 / (dx/dH) as H -> 0 for a taut line (log(V / Va)
  // / w + L / EA), zero for a folded one (its two legs swing freely to first order).
  Eigen::Matrix2d dhv = Eigen::Matrix2d::Zero();
  if (!folded && v > 0.0 && va > 0.0) dhv(0, 0) = 1.0 / (std::log(v / va) / p.w + stretch);
  dhv(1, 1) = 1.0 / dz;
  s.stiffness_b = from_span_derivative(-dhv);
  s.stiffness_a = from_span_derivative(dhv);
  s.unknowns = {0.0, v, 0.0};
}

void solve_oriented(const Oriented& p, const CatenaryOptions& opt, const Eigen::Vector3d* initial,
                    CatenarySolution& s) {
  if (p.w == 0.0) {
    solve_straight(p, s);
    return;
  }
  if (p.xf <= 1e-12 * span_scale(p)) {
    solve_vertical(p, opt, s);
    return;
  }
  const Eigen::Vector2d cold = initial_guess(p);
  Eigen::Vector2d hv = cold;
  const bool warm = initial != nullptr && std::isfinite((*initial)[0]) &&
                    std::isfinite((*initial)[1]) && (*initial)[0] > 0.0;
  if (warm) hv = initial->head<2>();
  double h = hv.x(), v = hv.y();
  const bool on_seabed = p.contact_possible() && p.clearance <= 1e-9 * span_scale(p);
  if (on_seabed && p.slope != 0.0) {
    // A sloped seabed: start where the line would leave it at the guess, then Newton on the sloped
    // form.
    if (v <= h * std::tan(p.slope)) v = h * std::tan(p.slope) + 0.5 * p.w * p.length;
    const auto sloped = [&](double hh, double vv) { return evaluate_sloped(p, hh, vv); };
    newton_hv(p, opt, sloped, -std::numeric_limits<double>::infinity(), h, v, s);
    if (!s.converged() && warm) {
      h = cold.x();
      v = h * std::tan(p.slope) + 0.5 * p.w * p.length;
      newton_hv(p, opt, sloped, -std::numeric_limits<double>::infinity(), h, v, s);
    }
    const Eval2 e = evaluate_sloped(p, h, v);
    const Eigen::Matrix2d dhv = e.jac.inverse();
    s.horizontal_tension = h;
    s.vertical_tension = v;
    s.force_on_b = {-h, -v};
    s.unknowns = {h, v, 0.0};
    if ((v - h * std::tan(p.slope)) / p.w >= p.length) {  // fully suspended after all
      finish_hv(p, h, v, e.jac, false, s);
      return;
    }
    const SlopedGround g = sloped_ground(p, h, v);
    const Eigen::Vector2d along(std::cos(p.slope), std::sin(p.slope));
    s.force_on_a = g.tension_lower * along;
    s.seabed_length = g.lb;
    s.kind = CatenaryProfileKind::SeabedContact;
    // d(tension at the lower end)/d(H, V): 1/cos - g dLB/dH and -g dLB/dV, with LB = L - (V - H
    // tan) / w.
    Eigen::RowVector2d dta(1.0 / std::cos(p.slope) - g.gradient * std::tan(p.slope) / p.w,
                           g.gradient / p.w);
    if (g.tension_lower <= 0.0) dta.setZero();
    const Eigen::Matrix2d ka = along * (dta * dhv);
    s.stiffness_b = from_span_derivative(-dhv);
    s.stiffness_a = from_span_derivative(ka);
    return;
  }
  if (on_seabed) {
    // Slack on the seabed: even with H -> 0 the grounded length exceeds the horizontal span.
    const double lh = vertical_hanging_length(p.zf, p.w, p.ea);
    if (lh <= p.length && p.length - lh >= p.xf) {
      finish_slack_on_seabed(p, lh, s);
      return;
    }
    // Start off the V = 0 singularity (a line lying flat has dz/dV = 0 there).
    if (v <= 1e-6 * p.w * p.length) v = warm ? 1e-3 * p.w * p.length : 0.5 * p.w * p.length;
    const auto contact = [&](double hh, double vv) { return evaluate_contact(p, hh, vv); };
    newton_hv(p, opt, contact, 0.0, h, v, s);
    if (!s.converged() && warm) {  // a poor warm start: begin again from the analytic guess
      h = cold.x();
      v = cold.y() > 0.0 ? cold.y() : 0.5 * p.w * p.length;
      newton_hv(p, opt, contact, 0.0, h, v, s);
    }
    // A line lying flat (V -> 0) has a square-root vertical response, z ~ V^2: its vertical
    // stiffness is unbounded. Report the stiffness at a small lift instead, so that a network
    // Newton step can lift the end.
    const Eval2 e = evaluate_contact(p, h, std::max(v, 1e-6 * p.w * p.length));
    finish_hv(p, h, v, e.jac, true, s);
    return;
  }
  const auto suspended = [&](double hh, double vv) { return evaluate_suspended(p, hh, vv); };
  const double no_bound = -std::numeric_limits<double>::infinity();
  newton_hv(p, opt, suspended, no_bound, h, v, s);
  if (!s.converged() && warm) {
    h = cold.x();
    v = cold.y();
    newton_hv(p, opt, suspended, no_bound, h, v, s);
  }
  if (p.contact_possible() && s.converged() && lowest_point_height(p, h, v) < -p.clearance) {
    // The suspended shape would pass below the seabed: the middle rests on it.
    const double va = -(v - p.w * p.length);
    double vb = v;
    if (initial != nullptr && (*initial)[2] > 0.0) {
      h = (*initial)[0];
      vb = (*initial)[1];
      solve_u(p, opt, h, vb, (*initial)[2], s);
    } else {
      solve_u(p, opt, h, vb, va, s);
    }
    return;
  }
  const Eval2 e = evaluate_suspended(p, h, v);
  finish_hv(p, h, v, e.jac, false, s);
}

// ---- profile sampling in the oriented problem ----
// A hanging piece of unstretched length v/w rising from a touchdown point with horizontal tension
// h.
Eigen::Vector2d hanging_piece(double h, double v, double w, double ea) {
  const double z = v * v / (w * (hypot2(h, v) + h)) + v * v / (2.0 * ea * w);
  const double x = h > 0.0 ? h / w * asinh_ratio(v, h) + h * (v / w) / ea : 0.0;
  return {x, z};
}

CatenaryProfileSample sample_oriented(const Oriented& p, const CatenarySolution& s, double arc) {
  CatenaryProfileSample q;
  q.arc_length = arc;
  const double h = s.unknowns[0], v = s.unknowns[1];
  const double w = p.w, ea = p.ea, length = p.length;
  switch (s.kind) {
    case CatenaryProfileKind::Straight:
    case CatenaryProfileKind::Slack: {
      const double f = arc / length;
      q.horizontal = f * p.xf;
      q.vertical = f * p.zf;
      q.tension = hypot2(h, v);
      return q;
    }
    case CatenaryProfileKind::Suspended: {
      const double va = v - w * length;
      const double vs = va + w * arc;
      if (arc > 0.0) {
        q.horizontal =
            h > 0.0 ? arc * asinh_difference_ratio(vs / h, va / h, w * arc / h) + h * arc / ea
                    : 0.0;
        const double den = hypot2(h, vs) + hypot2(h, va);
        q.vertical =
            (den > 0.0 ? arc * (vs + va) / den : 0.0) + (va * arc + 0.5 * w * arc * arc) / ea;
      }
      q.tension = hypot2(h, vs);
      return q;
    }
    case CatenaryProfileKind::SeabedContact: {
      if (p.slope != 0.0 && h > 0.0) {
        // Along the slope, then the suspended part from the touchdown point (lower tension H
        // tan(slope)).
        const SlopedGround g = sloped_ground(p, h, v);
        const double c = std::cos(p.slope), sn = std::sin(p.slope);
        const auto tension_at = [&](double sg) {
          return std::max(g.tension_touchdown - g.gradient * (g.lb - sg), 0.0);
        };
        // Stretched distance along the slope to arc sg: sg + (1/EA) * integral of the tension
        // (trapezoids exact for the linear law, split at the point where it reaches zero).
        const auto along = [&](double sg) {
          const double s0 =
              g.gradient > 0.0 ? std::max(g.lb - g.tension_touchdown / g.gradient, 0.0) : 0.0;
          if (sg <= s0) return sg;
          return sg + 0.5 * (tension_at(s0) + tension_at(sg)) * (sg - s0) / ea;
        };
        if (arc <= g.lb) {
          const double d = along(arc);
          q.horizontal = d * c;
          q.vertical = d * sn;
          q.tension = tension_at(arc);
          return q;
        }
        const double d0 = along(g.lb);
        const double sa = arc - g.lb, va = h * std::tan(p.slope), vs = va + w * sa;
        q.horizontal =
            d0 * c + sa * asinh_difference_ratio(vs / h, va / h, w * sa / h) + h * sa / ea;
        q.vertical = d0 * sn + sa * (vs + va) / (hypot2(h, vs) + hypot2(h, va)) +
                     (va * sa + 0.5 * w * sa * sa) / ea;
        q.tension = hypot2(h, vs);
        return q;
      }
      const double lb = length - v / w;
      if (h <= 0.0) {  // slack on the seabed, hanging vertically below B
        if (arc <= lb) {
          q.horizontal = lb > 0.0 ? arc / lb * p.xf : 0.0;
          return q;
        }
        const Eigen::Vector2d piece = hanging_piece(0.0, w * (arc - lb), w, ea);
        q.horizontal = p.xf;
        q.vertical = piece.y();
        q.tension = w * (arc - lb);
        return q;
      }
      // Grounded part: tension h - cb w (lb - s), floored at zero, starting where friction releases
      // it.
      const auto grounded_x = [&](double sg) {
        if (p.cb <= 0.0) return sg * (1.0 + h / ea);
        const double s0 = std::max(lb - h / (p.cb * w), 0.0);
        if (sg <= s0) return sg;
        const double t0 = h - p.cb * w * lb;  // tension extrapolated to s = 0
        return sg + ((sg - s0) * t0 + 0.5 * p.cb * w * (sg * sg - s0 * s0)) / ea;
      };
      if (arc <= lb) {
        q.horizontal = grounded_x(arc);
        q.tension = p.cb > 0.0 ? std::max(h - p.cb * w * (lb - arc), 0.0) : h;
        return q;
      }
      const Eigen::Vector2d piece = hanging_piece(h, w * (arc - lb), w, ea);
      q.horizontal = grounded_x(lb) + piece.x();
      q.vertical = piece.y();
      q.tension = hypot2(h, w * (arc - lb));
      return q;
    }
    case CatenaryProfileKind::UShape: {
      const double va = s.unknowns[2], vb = v;
      const double la = va / w, lb = vb / w, lg = length - la - lb;
      const Eigen::Vector2d piece_a = hanging_piece(h, va, w, ea);
      const double x_ground_end =
          piece_a.x() + (h > 0.0 ? lg * (1.0 + h / ea) : p.xf - piece_a.x());
      if (arc <= la) {
        const Eigen::Vector2d pa = hanging_piece(h, w * (la - arc), w, ea);
        q.horizontal = piece_a.x() - pa.x();
        q.vertical = -p.clearance + pa.y();
        q.tension = hypot2(h, w * (la - arc));
      } else if (arc <= la + lg) {
        const double f = lg > 0.0 ? (arc - la) / lg : 0.0;
        q.horizontal = piece_a.x() + f * (x_ground_end - piece_a.x());
        q.vertical = -p.clearance;
        q.tension = h;
      } else {
        const Eigen::Vector2d pb = hanging_piece(h, w * (arc - la - lg), w, ea);
        q.horizontal = x_ground_end + pb.x();
        q.vertical = -p.clearance + pb.y();
        q.tension = hypot2(h, w * (arc - la - lg));
      }
      return q;
    }
  }
  return q;
}

}  // namespace detail

std::vector<CatenaryProfileSample> catenary_profile(const CatenaryProblem& problem,
                                                    const CatenarySolution& solution, int samples) {
  std::vector<CatenaryProfileSample> out;
  if (samples < 2 || solution.status == SolverStatus::InvalidInput) return out;
  detail::Oriented p = detail::orient(problem);
  if (std::isfinite(p.clearance)) p.clearance = std::max(p.clearance, 0.0);
  const bool swap = problem.lower_end_is_b();
  out.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    const double arc = problem.unstretched_length * i / (samples - 1);
    if (!swap) {
      out.push_back(detail::sample_oriented(p, solution, arc));
      continue;
    }
    CatenaryProfileSample q =
        detail::sample_oriented(p, solution, problem.unstretched_length - arc);
    q.arc_length = arc;
    q.horizontal = problem.horizontal_span - q.horizontal;
    q.vertical = problem.vertical_span + q.vertical;
    out.push_back(q);
  }
  return out;
}

CatenarySolution solve_catenary(const CatenaryProblem& problem, const CatenaryOptions& options,
                                const Eigen::Vector3d* initial) {
  CatenarySolution s;
  const CatenaryProblem& q = problem;
  const auto bad = [&](const std::string& what) {
    s.status = SolverStatus::InvalidInput;
    s.message = what;
    return s;
  };
  try {
    options.validate();
  } catch (const InputError& e) {
    return bad(e.what());
  }
  if (!std::isfinite(q.horizontal_span) || q.horizontal_span < 0.0)
    return bad("horizontal span must be >= 0");
  if (!std::isfinite(q.vertical_span)) return bad("vertical span must be finite");
  if (!std::isfinite(q.unstretched_length) || q.unstretched_length <= 0.0)
    return bad("length must be > 0");
  if (!std::isfinite(q.axial_stiffness) || q.axial_stiffness <= 0.0) return bad("EA must be > 0");
  if (!std::isfinite(q.weight_per_length)) return bad("weight per length must be finite");
  if (!std::isfinite(q.seabed_friction) || q.seabed_friction < 0.0)
    return bad("friction must be >= 0");
  if (std::isnan(q.seabed_clearance) || q.seabed_clearance < 0.0)
    return bad("seabed clearance must be >= 0");

  const bool swap = q.lower_end_is_b();
  detail::Oriented p = detail::orient(q);
  if (std::isfinite(p.clearance) && p.clearance < 0.0) {
    if (p.clearance < -1e-9 * std::max(q.unstretched_length, 1.0))
      return bad("end B lies below the seabed");
    p.clearance = 0.0;
  }
  if (q.linear_spring) {
    detail::solve_straight(p, s);
  } else {
    detail::solve_oriented(p, options, initial, s);
  }
  if (!swap) return s;

  // Map the mirrored solution back: the oriented A is the original B; horizontal axes point
  // opposite ways, and the oriented height of A is the original height of B.
  const Eigen::Vector2d fa = s.force_on_a, fb = s.force_on_b;
  const Eigen::Matrix<double, 2, 3> ka = s.stiffness_a, kb = s.stiffness_b;
  const Eigen::Matrix2d flip = Eigen::Vector2d(-1.0, 1.0).asDiagonal();
  s.force_on_b = flip * fa;
  s.force_on_a = flip * fb;
  // Columns: (XF, height of oriented A = original B, height of oriented B = original A) -> (XF, hA,
  // hB).
  Eigen::Matrix<double, 2, 3> reorder_a, reorder_b;
  reorder_b << ka.col(0), ka.col(2), ka.col(1);
  reorder_a << kb.col(0), kb.col(2), kb.col(1);
  s.stiffness_b = flip * reorder_b;
  s.stiffness_a = flip * reorder_a;
  s.horizontal_tension = -s.force_on_b.x();
  s.vertical_tension = -s.force_on_b.y();
  return s;
}

}  // namespace moorsim
