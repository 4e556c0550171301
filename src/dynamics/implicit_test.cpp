// The analytic force Jacobian against central finite differences, and the generalized-alpha
// integrator and automatic steps on small cases (the validation cases are in tests/validation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include "dynamics/implicit.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

// Largest entry error of the analytic Jacobian, relative to the largest entry of its column (at
// least 1e-6 of the largest entry of the matrix).
constexpr double kJacobianRtol = 1e-5;
// GenAlpha at dtM = 0.01 s against RK4 at 2e-4 s: fairlead tension after 2 s of surge.
constexpr double kGenAlphaVsRk4Rtol = 2e-3;

void set_coefficients(System& s, int segments) {
  LineType& t = s.line_types[0];
  t.internal_damping = -0.8;
  t.drag_normal = 1.6;
  t.added_mass_normal = 1.0;
  t.drag_axial = 0.1;
  t.added_mass_axial = 0.3;
  for (Line& l : s.lines)
    l.segments = segments;
}

DynamicsOptions genalpha(double dt = 0.01) {
  DynamicsOptions o;
  o.time_step = dt;
  o.scheme = TimeScheme::GenAlpha;
  return o;
}

enum class Variant { Plain, Current, Sloped, TensionCurve, Friction, Slack };

struct JacobianCase {
  const char* name;
  Variant variant;
};

System jacobian_system(Variant v) {
  // OC3 split by free points (with drag and added mass), so that lines couple through them.
  // The free points sit 1 m above the seabed, 470 m from the anchors, so that the lower halves lie
  // partly on the seabed.
  System s = testing::oc3_two_segment(2000.0, 1.0);
  set_coefficients(s, 6);
  for (Line& l : s.lines) {
    const bool lower = s.points[static_cast<std::size_t>(l.fairlead)].kind == PointKind::Free;
    l.unstretched_length = lower ? 496.0 : 470.0;
    if (!lower) continue;
    Point& mid = s.points[static_cast<std::size_t>(l.fairlead)];
    const Eigen::Vector3d a = s.points[static_cast<std::size_t>(l.anchor)].position;
    Eigen::Vector3d towards = -a;
    towards.z() = 0.0;
    mid.position = a + 470.0 * towards.normalized();
    mid.position.z() = -319.0;
  }
  for (Point& p : s.points) {
    if (p.kind != PointKind::Free) continue;
    p.drag_area = 3.0;
    p.added_mass = 0.8;
  }
  if (v == Variant::Current) {
    s.environment.current = {{-320.0, Eigen::Vector3d(0.2, 0.1, 0.0)},
                             {-100.0, Eigen::Vector3d(0.5, -0.2, 0.05)},
                             {0.0, Eigen::Vector3d(0.9, -0.3, 0.0)}};
  }
  if (v == Variant::Sloped) {
    s.environment.depth = 321.5;
    s.environment.seabed_gradient = Eigen::Vector2d(0.001, -0.0006);
  }
  if (v == Variant::TensionCurve) {
    s.line_types[0].tension_curve = {{0.0005, 1.5e5}, {0.002, 7.0e5}, {0.01, 4.5e6}};
  }
  if (v == Variant::Friction) {
    s.environment.friction_transverse = 1.0;
    s.environment.friction_axial = 0.5;
    s.environment.friction_static_ratio = 1.2;
  }
  return s;
}

// Net force on every unknown node (interior line nodes, then free points) in the order of
// ForceJacobian.
Eigen::VectorXd unknown_forces(const DynamicModel& model, const DynamicState& st) {
  std::vector<double> f;
  for (std::size_t l = 0; l < model.lines().size(); ++l) {
    for (int i = 1; i < model.lines()[l].segments; ++i) {
      for (int c = 0; c < 3; ++c)
        f.push_back(st.results().node_forces[l][static_cast<std::size_t>(i)][c]);
    }
  }
  for (std::size_t p = 0; p < model.system().points.size(); ++p) {
    if (model.system().points[p].kind != PointKind::Free) continue;
    for (int c = 0; c < 3; ++c)
      f.push_back(st.results().point_forces[p][c]);
  }
  return Eigen::Map<Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
}

// x index of unknown coordinate j (position) in the order of ForceJacobian.
std::vector<Eigen::Index> unknown_positions(const DynamicModel& model) {
  std::vector<Eigen::Index> out;
  Eigen::Index offset = 0;
  for (const auto& d : model.lines()) {
    for (int i = 1; i < d.segments; ++i) {
      for (int c = 0; c < 3; ++c)
        out.push_back(d.offset + 3 * (i - 1) + c);
    }
    offset = d.offset + 6 * (d.segments - 1);
  }
  for (const Point& p : model.system().points) {
    if (p.kind != PointKind::Free) continue;
    for (int c = 0; c < 3; ++c)
      out.push_back(offset + c);
    offset += 6;
  }
  return out;
}

// Velocity index belonging to a position index.
Eigen::Index velocity_of(const DynamicModel& model, Eigen::Index pos) {
  for (const auto& d : model.lines()) {
    const Eigen::Index n = 3 * (d.segments - 1);
    if (pos >= d.offset && pos < d.offset + n) return pos + n;
  }
  return pos + 3;  // a free point: position then velocity
}

TEST(ImplicitJacobian, AgreesWithFiniteDifferences) {
  const JacobianCase cases[] = {{"plain", Variant::Plain},
                                {"current", Variant::Current},
                                {"sloped seabed", Variant::Sloped},
                                {"tension curve", Variant::TensionCurve},
                                {"sticking friction", Variant::Friction},
                                {"slack segment", Variant::Slack}};
  for (const JacobianCase& c : cases) {
    const DynamicModel model(jacobian_system(c.variant), genalpha());
    CoupledKinematics coupled = model.vessel_kinematics(Pose{});
    for (auto& v : coupled.velocities)
      v = Eigen::Vector3d(0.4, -0.2, 0.1);
    DynamicState st = model.make_state(coupled);
    const std::vector<Eigen::Index> pos = unknown_positions(model);
    // Move every node off the seabed plane's kink (|pen| >= 2 cm) and give it a velocity.
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double speed = c.variant == Variant::Friction ? 0.005 : 0.5;
    for (const Eigen::Index p : pos) {
      const double kick = unit(rng);
      st.x[p] += (p % 3 == 2) ? std::copysign(0.02 + 0.04 * std::abs(kick), kick) : 0.05 * kick;
      st.x[velocity_of(model, p)] = speed * unit(rng);
    }
    if (c.variant == Variant::Slack) {
      // Node 2 of line 1 pulled halfway to node 1: segment 1 in compression (no tension).
      const auto& d = model.lines()[0];
      const Eigen::Vector3d n1 = st.x.segment<3>(d.offset), n2 = st.x.segment<3>(d.offset + 3);
      st.x.segment<3>(d.offset + 3) = n1 + 0.4 * (n2 - n1);
    }
    model.evaluate(st);
    if (c.variant == Variant::Friction)
      st.friction_anchors = st.results().node_positions;  // sticking
    int grounded = 0;
    for (const auto& line : st.results().node_positions) {
      for (const auto& r : line)
        grounded += r.z() < model.system().environment.seabed_height(r.x(), r.y()) ? 1 : 0;
    }
    const ForceJacobian jac = model.force_jacobian(st);
    const Eigen::MatrixXd k = Eigen::MatrixXd(jac.stiffness), damp = Eigen::MatrixXd(jac.damping);
    ASSERT_EQ(k.rows(), static_cast<Eigen::Index>(pos.size()));
    DynamicState work = st;
    const auto forces = [&](const Eigen::VectorXd& x) {
      Eigen::VectorXd dxdt;
      model.state_derivative(st.time, x, st.coupled, dxdt, work);
      return unknown_forces(model, work);
    };
    double worst_k = 0.0, worst_c = 0.0;
    for (std::size_t j = 0; j < pos.size(); ++j) {
      for (const bool velocity : {false, true}) {
        const Eigen::Index at = velocity ? velocity_of(model, pos[j]) : pos[j];
        const double h = velocity ? 1e-5 : 1e-4;
        Eigen::VectorXd xp = st.x, xm = st.x;
        xp[at] += h;
        xm[at] -= h;
        const Eigen::VectorXd fd = (forces(xp) - forces(xm)) / (2.0 * h);
        const Eigen::VectorXd an = (velocity ? damp : k).col(static_cast<Eigen::Index>(j));
        // Relative to the column's largest entry, at least 1e-6 of the matrix's largest.
        const double scale =
            std::max(fd.cwiseAbs().maxCoeff(), 1e-6 * (velocity ? damp : k).cwiseAbs().maxCoeff());
        Eigen::Index worst_row = 0;
        const double err = (fd - an).cwiseAbs().maxCoeff(&worst_row) / scale;
        if (std::getenv("MOORSIM_JAC_DEBUG") && err > 1e-6)
          std::printf("  %s col %zu row %ld: fd %.6g an %.6g\n", velocity ? "v" : "r", j,
                      static_cast<long>(worst_row), fd[worst_row], an[worst_row]);
        (velocity ? worst_c : worst_k) = std::max(velocity ? worst_c : worst_k, err);
      }
    }
    std::printf("Jacobian vs central differences (%s, %d grounded nodes): dF/dr %.2e, dF/dv %.2e\n",
                c.name, grounded, worst_k, worst_c);
    EXPECT_GT(grounded, 0) << c.name;
    EXPECT_LE(worst_k, kJacobianRtol) << c.name;
    EXPECT_LE(worst_c, kJacobianRtol) << c.name;
    // The mass: block diagonal, symmetric, positive.
    const Eigen::MatrixXd m = Eigen::MatrixXd(jac.mass);
    EXPECT_LE((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-9 * m.cwiseAbs().maxCoeff());
    EXPECT_GT(m.diagonal().minCoeff(), 0.0);
  }
}

TEST(ImplicitJacobian, BandedSolveMatchesADenseSolve) {
  // The block Thomas elimination with the Schur complement of the free points against a dense LU
  // of the same iteration matrix c_m M - c_k K - c_c C.
  const DynamicModel model(jacobian_system(Variant::Current), genalpha());
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  const ForceJacobian jac = model.force_jacobian(st);
  detail::ImplicitWork& w = *st.workspace.get()->implicit;
  const double c_m = 1.0, c_k = 0.3 * 4e-4, c_c = 0.6 * 0.02;
  ASSERT_TRUE(detail::factor_iteration_matrix(w, c_m, c_k, c_c));
  const Eigen::MatrixXd dense = c_m * Eigen::MatrixXd(jac.mass) -
                                c_k * Eigen::MatrixXd(jac.stiffness) -
                                c_c * Eigen::MatrixXd(jac.damping);
  ASSERT_GT(w.blocks, w.interior_blocks);  // free points present
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd rhs(dense.rows()), banded;
  for (Eigen::Index i = 0; i < rhs.size(); ++i)
    rhs[i] = 1e4 * unit(rng);
  detail::solve_iteration_matrix(w, rhs, banded);
  const Eigen::VectorXd reference = dense.partialPivLu().solve(rhs);
  EXPECT_LE((banded - reference).norm(), 1e-10 * reference.norm());
  EXPECT_LE((dense * banded - rhs).norm(), 1e-10 * rhs.norm());
}

System oc3_dynamic(int segments) {
  System s = testing::oc3();
  set_coefficients(s, segments);
  s.line_types[0].added_mass_axial = 0.0;
  return s;
}

CoupledKinematics surge(const DynamicModel& model, double t, double amplitude) {
  Pose p;
  p.translation.x() = amplitude * std::sin(2.0 * std::numbers::pi * t / 20.0);
  CoupledKinematics k = model.vessel_kinematics(p);
  const double v =
      amplitude * 2.0 * std::numbers::pi / 20.0 * std::cos(2.0 * std::numbers::pi * t / 20.0);
  for (auto& vel : k.velocities)
    vel = Eigen::Vector3d(v, 0.0, 0.0);
  return k;
}

double fairlead_after_surge(const DynamicModel& model, double seconds,
                            DynamicState* out = nullptr) {
  DynamicState st = model.make_state(surge(model, 0.0, 5.0));
  const int steps = static_cast<int>(std::lround(seconds / 0.01));
  for (int k = 1; k <= steps; ++k)
    model.step(st, surge(model, 0.01 * k, 5.0), 0.01);
  if (out) *out = st;
  return st.results().node_forces[0].back().norm();
}

TEST(GenAlpha, AgreesWithRk4OnOc3Surge) {
  DynamicsOptions rk4;
  rk4.time_step = 2e-4;
  rk4.scheme = TimeScheme::RK4;
  const double reference = fairlead_after_surge(DynamicModel(oc3_dynamic(10), rk4), 2.0);
  DynamicState st;
  const double ours = fairlead_after_surge(DynamicModel(oc3_dynamic(10), genalpha(0.01)), 2.0, &st);
  std::printf(
      "OC3 surge 2 s, N=10: fairlead tension RK4 %.1f N, GenAlpha(0.01 s) %.1f N (%+.4f%%); "
      "%ld steps, %ld Newton iterations, %ld Jacobians\n",
      reference, ours, 100.0 * (ours / reference - 1.0), st.integrator.steps,
      st.integrator.newton_iterations, st.integrator.jacobians);
  EXPECT_NEAR(ours, reference, kGenAlphaVsRk4Rtol * reference);
  EXPECT_EQ(st.integrator.steps, 200);
  EXPECT_EQ(st.integrator.step_halvings, 0);
}

TEST(GenAlpha, FreePointsAndCopiesOfTheState) {
  // Lines joined by free points: the Schur complement path; a copied state continues identically.
  System s = testing::oc3_two_segment(1000.0, 0.5);
  set_coefficients(s, 5);
  const DynamicModel model(s, genalpha(0.01));
  DynamicState st = model.make_state(surge(model, 0.0, 5.0));
  for (int k = 1; k <= 100; ++k)
    model.step(st, surge(model, 0.01 * k, 5.0), 0.01);
  DynamicState copy = st;
  for (int k = 101; k <= 150; ++k) {
    model.step(st, surge(model, 0.01 * k, 5.0), 0.01);
    model.step(copy, surge(model, 0.01 * k, 5.0), 0.01);
  }
  EXPECT_TRUE(st.x.allFinite());
  EXPECT_EQ(st.x, copy.x);
  std::printf("two-segment OC3 with free points, 1.5 s: %ld steps, %ld step halvings (%s)\n",
              st.integrator.steps, st.integrator.step_halvings, st.integrator.message.c_str());
}

TEST(GenAlpha, NewtonFailureHalvesTheStepThenThrows) {
  DynamicsOptions o = genalpha(0.01);
  o.newton_max_iterations = 1;  // Newton can never finish: every step halves until the limit
  o.newton_tolerance = 1e-14;
  o.max_step_halvings = 3;
  const DynamicModel model(oc3_dynamic(10), o);
  DynamicState st = model.make_state(surge(model, 0.0, 5.0));
  try {
    model.step(st, surge(model, 0.01, 5.0), 0.01);
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("GenAlpha: Newton did not converge"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(st.integrator.step_halvings, 3);
  EXPECT_NE(st.integrator.message.find("the step was halved"), std::string::npos);
}

// The residual of (G2) at a committed step, recomputed from scratch: relative to max(|M^-1 F|, g),
// as the convergence test measures it.
double committed_residual(const DynamicModel& model, const DynamicState& before,
                          const CoupledKinematics& next, double h, const DynamicState& after) {
  const double rho = model.options().rho_infinity;
  const double alpha_m = (2.0 * rho - 1.0) / (rho + 1.0), alpha_f = rho / (rho + 1.0);
  const detail::ImplicitWork& w = *after.workspace.get()->implicit;
  const detail::GenAlphaMemory& history = *after.genalpha.memory();
  const Eigen::VectorXd &a_new = history.acceleration, &a_old = history.acceleration_previous;
  const Eigen::VectorXd x_alpha = (1.0 - alpha_f) * after.x + alpha_f * before.x;
  CoupledKinematics coupled = before.coupled;
  for (std::size_t k = 0; k < coupled.positions.size(); ++k) {
    coupled.positions[k] =
        alpha_f * before.coupled.positions[k] + (1 - alpha_f) * next.positions[k];
    coupled.velocities[k] =
        alpha_f * before.coupled.velocities[k] + (1 - alpha_f) * next.velocities[k];
  }
  DynamicState work = after;
  Eigen::VectorXd dxdt;
  model.state_derivative(before.time + (1.0 - alpha_f) * h, x_alpha, coupled, dxdt, work);
  double worst = 0.0, scale = model.system().environment.gravity;
  for (int b = 0; b < w.blocks; ++b) {
    for (int c = 0; c < 3; ++c) {
      const double acc = dxdt[w.velocity_index[static_cast<std::size_t>(b)] + c];
      const Eigen::Index k = 3 * b + c;
      worst = std::max(worst, std::abs((1.0 - alpha_m) * a_new[k] + alpha_m * a_old[k] - acc));
      scale = std::max(scale, std::abs(acc));
    }
  }
  return worst / scale;
}

// Modified Newton keeps the iteration matrix across steps and ends every step with a correction
// that is not evaluated again (the closing correction). Every committed step must still meet the
// convergence test, recomputed from scratch; the closing correction brings it below a tenth of the
// tolerance (it would not with a matrix for another step or a wrong sign).
TEST(GenAlpha, EveryCommittedStepMeetsTheNewtonTolerance) {
  const DynamicsOptions o = genalpha(0.02);
  const DynamicModel model(oc3_dynamic(10), o);
  DynamicState st = model.make_state(surge(model, 0.0, 5.0));
  double worst = 0.0;
  int checked = 0, above_tenth = 0;
  for (int k = 1; k <= 150; ++k) {
    const CoupledKinematics next = surge(model, 0.02 * k, 5.0);
    const DynamicState before = st;
    model.step(st, next, 0.02);
    if (st.integrator.steps != before.integrator.steps + 1) continue;  // a halved step
    if (before.integrator.factorizations == 0) continue;  // no matrix yet: no closing correction
    const double rel = committed_residual(model, before, next, 0.02, st);
    worst = std::max(worst, rel);
    above_tenth += rel > 0.1 * o.newton_tolerance ? 1 : 0;
    ++checked;
  }
  std::printf(
      "OC3 N=10, 150 steps of 0.02 s: %d checked, largest committed residual %.2e (tolerance "
      "%.0e), %d above a tenth of it; %ld residual evaluations, %ld corrections, %ld Jacobians, "
      "%ld factorizations\n",
      checked, worst, o.newton_tolerance, above_tenth, st.integrator.residual_evaluations,
      st.integrator.newton_iterations, st.integrator.jacobians, st.integrator.factorizations);
  EXPECT_GT(checked, 140);
  EXPECT_LE(worst, o.newton_tolerance);
  EXPECT_EQ(above_tenth, 0);
}

// The reused matrices and the closing correction change how Newton gets to the solution, not the
// solution: the default run agrees with one converged to 1e-10 (every step iterated to the
// round-off floor with fresh Jacobians as needed) to what the tolerance allows. An acceleration
// residual below 1e-3 g moves a node by at most beta h^2 1e-3 g = 1.7e-6 m in a step of 0.02 s.
TEST(GenAlpha, ModifiedNewtonAgreesWithATightlyConvergedRun) {
  DynamicsOptions o = genalpha(0.02);
  const DynamicModel loose_model(oc3_dynamic(10), o);
  o.newton_tolerance = 1e-10;
  const DynamicModel tight_model(oc3_dynamic(10), o);
  DynamicState loose = loose_model.make_state(surge(loose_model, 0.0, 5.0)), tight = loose;
  double tension = 0.0, position = 0.0;
  for (int k = 1; k <= 150; ++k) {
    const CoupledKinematics next = surge(loose_model, 0.02 * k, 5.0);
    loose_model.step(loose, next, 0.02);
    tight_model.step(tight, next, 0.02);
    const double t = tight.results().node_forces[0].back().norm();
    tension = std::max(tension, std::abs(loose.results().node_forces[0].back().norm() - t) / t);
    for (std::size_t l = 0; l < loose.results().node_positions.size(); ++l) {
      for (std::size_t i = 0; i < loose.results().node_positions[l].size(); ++i) {
        position = std::max(
            position,
            (loose.results().node_positions[l][i] - tight.results().node_positions[l][i]).norm());
      }
    }
  }
  std::printf(
      "OC3 N=10, 3 s: tolerance 1e-3 against 1e-10: largest fairlead tension difference %.2e "
      "(relative), largest node position difference %.2e m; corrections %ld vs %ld, residual "
      "evaluations %ld vs %ld\n",
      tension, position, loose.integrator.newton_iterations, tight.integrator.newton_iterations,
      loose.integrator.residual_evaluations, tight.integrator.residual_evaluations);
  EXPECT_LE(tension, 1e-4);
  EXPECT_LE(position, 1e-4);
}

TEST(AutomaticStep, ExplicitSchemesUseTheStableStepWithTheSafetyFactor) {
  for (const TimeScheme scheme : {TimeScheme::RK2, TimeScheme::RK4}) {
    DynamicsOptions o;
    o.scheme = scheme;
    o.auto_time_step = true;
    o.auto_step_safety = 0.5;
    o.time_step = 1.0;  // ignored
    const DynamicModel model(oc3_dynamic(20), o);
    EXPECT_DOUBLE_EQ(model.mooring_step(), 0.5 * model.stable_step_estimate());
    EXPECT_LE(model.substep(0.01), model.mooring_step());
  }
}

TEST(AutomaticStep, GenAlphaLandsOnCouplingStepsAndReportsItsSteps) {
  DynamicsOptions o = genalpha(1e-3);
  o.auto_time_step = true;
  const DynamicModel model(oc3_dynamic(10), o);
  DynamicState st = model.make_state(surge(model, 0.0, 5.0));
  for (int k = 1; k <= 50; ++k) {
    model.step(st, surge(model, 0.02 * k, 5.0), 0.02);
    ASSERT_NEAR(st.time, 0.02 * k, 1e-12);
  }
  EXPECT_TRUE(st.x.allFinite());
  EXPECT_GT(st.integrator.max_step, 1e-3);  // it grew from the first step tried
  EXPECT_LE(st.integrator.max_step, 0.02 * (1 + 1e-12));
  EXPECT_GE(st.integrator.steps, 50);
}

TEST(AutomaticStep, OptionsAreValidated) {
  DynamicsOptions o;
  o.rho_infinity = 1.5;
  EXPECT_THROW(o.validate(), InputError);
  o = DynamicsOptions{};
  o.auto_step_safety = 0.0;
  EXPECT_THROW(o.validate(), InputError);
  o = DynamicsOptions{};
  o.newton_max_iterations = 0;
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace moorsim

namespace moorsim {
namespace {

// With rho_infinity = 0 (alpha_f = 0) step() reuses the integrator's last force evaluation as the
// outputs at the end of the step: they must equal a fresh evaluation of the end state.
TEST(GenAlpha, ReusedOutputsEqualAFreshEvaluation) {
  System s = testing::oc3();
  set_coefficients(s, 10);
  for (const double rho : {0.0, 0.5}) {
    DynamicsOptions o = genalpha(0.02);
    o.rho_infinity = rho;
    const DynamicModel model(s, o);
    DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
    for (int k = 1; k <= 20; ++k) {
      Pose p;
      p.translation.x() = 2.0 * std::sin(0.3 * 0.02 * k);
      CoupledKinematics next = model.vessel_kinematics(p);
      for (auto& v : next.velocities)
        v = Eigen::Vector3d(0.6 * std::cos(0.3 * 0.02 * k), 0, 0);
      model.step(st, next, 0.02);
    }
    DynamicState fresh = st;
    model.evaluate(fresh);
    double worst = 0.0, scale = 0.0;
    for (std::size_t l = 0; l < st.results().node_forces.size(); ++l) {
      for (std::size_t i = 0; i < st.results().node_forces[l].size(); ++i) {
        worst = std::max(
            worst, (st.results().node_forces[l][i] - fresh.results().node_forces[l][i]).norm());
        scale = std::max(scale, fresh.results().node_forces[l][i].norm());
      }
    }
    EXPECT_LE(worst, 1e-9 * scale) << "rho_infinity " << rho;
    EXPECT_EQ(st.results().point_forces.size(), fresh.results().point_forces.size());
    for (std::size_t i = 0; i < st.results().point_forces.size(); ++i)
      EXPECT_LE((st.results().point_forces[i] - fresh.results().point_forces[i]).norm(),
                1e-9 * scale)
          << i;
  }
}

}  // namespace
}  // namespace moorsim
