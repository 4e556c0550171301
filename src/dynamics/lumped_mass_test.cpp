#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dynamics/axial.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/error.hpp"
#include "moorsim/waves.hpp"
#include "support/errors.hpp"
#include "support/hanging_chain.hpp"
#include "support/systems.hpp"

namespace moorsim {
namespace {

// The axial law (eq. 17 and the tension-strain curve): zero in compression, EA strain without a
// curve, the curve's points reproduced, its slope and strain energy consistent with the tension
// (central differences) below the first point, between points and beyond the last.
TEST(LumpedMass, AxialTensionSlopeAndStrainEnergyAgree) {
  DynamicModel::LineData line;
  line.ea = 3.0e8;
  EXPECT_EQ(detail::axial_tension_and_slope(line, -1e-3).first, 0.0);
  EXPECT_EQ(detail::axial_strain_energy(line, -1e-3), 0.0);
  EXPECT_DOUBLE_EQ(detail::axial_tension_and_slope(line, 2e-3).first, 6.0e5);
  EXPECT_DOUBLE_EQ(detail::axial_strain_energy(line, 2e-3), 0.5 * 3.0e8 * 4e-6);
  line.tension_curve = {{0.0005, 1.5e5}, {0.002, 7.0e5}, {0.01, 4.5e6}};
  for (const TensionStrainPoint& p : line.tension_curve)
    EXPECT_DOUBLE_EQ(detail::axial_tension_and_slope(line, p.strain).first, p.tension);
  const double h = 1e-7;
  for (const double strain : {2e-4, 1e-3, 1.9e-3, 5e-3, 0.012, 0.03}) {
    const auto [t, slope] = detail::axial_tension_and_slope(line, strain);
    const double tp = detail::axial_tension_and_slope(line, strain + h).first;
    const double tm = detail::axial_tension_and_slope(line, strain - h).first;
    EXPECT_NEAR(slope, (tp - tm) / (2 * h), 1e-6 * slope) << "strain " << strain;
    const double de = (detail::axial_strain_energy(line, strain + h) -
                       detail::axial_strain_energy(line, strain - h)) /
                      (2 * h);
    EXPECT_NEAR(de, t, 1e-6 * t) << "strain " << strain;
  }
  // Beyond the last point the last interval's slope continues.
  EXPECT_DOUBLE_EQ(detail::axial_tension_and_slope(line, 0.02).second, (4.5e6 - 7.0e5) / 0.008);
}

// OC3 with the hydrodynamic coefficients of ../shared/validation/oc3-hywind/lines.txt.
System oc3_dynamic(int segments = 20) {
  return testing::oc3_dynamic(segments);
}

DynamicsOptions options(double dt, TimeScheme scheme = TimeScheme::RK2) {
  DynamicsOptions o;
  o.time_step = dt;
  o.scheme = scheme;
  return o;
}

// A state assigned over another that has stepped (both with a workspace) copies it: the workspace's
// copy assignment moved a copy into itself through itself (a stack overflow) before it had a move
// assignment.
TEST(LumpedMass, AStateAssignedOverASteppedOneStepsAsTheOriginal) {
  const DynamicModel model(oc3_dynamic(10), options(0.002));
  const CoupledKinematics held = model.vessel_kinematics(Pose{});
  DynamicState a = model.make_state(held);
  DynamicState b = a;
  model.step(a, held, 0.01);
  model.step(b, held, 0.01);
  model.step(b, held, 0.01);
  b = a;  // both have workspaces
  model.step(a, held, 0.01);
  model.step(b, held, 0.01);
  EXPECT_EQ(a.x, b.x);
}

// Eq. 11-12: the rotation of element k, whose local z axis points from node k+1 to node k. The
// angles are taken so that eq. 12 holds, R e_z = (r_k - r_{k+1}) / |r_k - r_{k+1}|: theta =
// atan2(dx, dz) and phi = atan2(-dy, hypot(dx, dz)), the full-quadrant forms of eq. 13-15 (eq. 14
// as printed carries the opposite sign of phi to eq. 11). They are undefined where the element is
// horizontal along y (dx = dz = 0).
Eigen::Matrix3d euler_rotation(const Eigen::Vector3d& rk, const Eigen::Vector3d& rk1) {
  const Eigen::Vector3d d = rk - rk1;
  const double theta = std::atan2(d.x(), d.z());
  const double phi = std::atan2(-d.y(), std::hypot(d.x(), d.z()));
  // eq. 11 = Ry(theta) Rx(phi); its (3,1) entry is printed as sin(theta), which would not be a
  // rotation: -sin(theta).
  Eigen::Matrix3d r;
  r << std::cos(theta), std::sin(theta) * std::sin(phi), std::sin(theta) * std::cos(phi),  //
      0.0, std::cos(phi), -std::sin(phi),                                                  //
      -std::sin(theta), std::cos(theta) * std::sin(phi), std::cos(theta) * std::cos(phi);
  return r;
}

TEST(LumpedMass, TangentVectorsAgreeWithEulerAngles) {
  // A line of three nodes in a general orientation: the model's force on the middle node from each
  // segment equals the paper's Euler-angle form.
  System s = oc3_dynamic(2);
  s.environment.water_density = 0.0;
  s.lines.resize(1);
  s.line_types[0].internal_damping = 0.0;
  s.line_types[0].mass_per_length = 1e-9;  // weightless: only the tension acts
  const DynamicModel model(s, options(1e-3));
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  const Eigen::Vector3d mid(430.0, 300.0, -195.0);  // both segments taut, in a general direction
  st.x.segment<3>(0) = mid;
  model.evaluate(st);
  const auto& r = st.results().node_positions[0];
  const double l0 = model.lines()[0].segment_length, ea = model.lines()[0].ea;
  // eq. 17-18 on node 1: +T_0 R_0 e_z from element 0 (nodes 0-1) and -T_1 R_1 e_z from element 1
  // (nodes 1-2).
  const auto tension = [&](int k) {
    return std::max(ea / l0 * ((r[k] - r[k + 1]).norm() - l0), 0.0);
  };
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d expected = tension(0) * (euler_rotation(r[0], r[1]) * ez) -
                                   tension(1) * (euler_rotation(r[1], r[2]) * ez);
  EXPECT_LE((st.results().node_forces[0][1] - expected).norm(), 1e-9 * expected.norm());
}

// Largest acceleration of a suspended interior node (more than 1 m above the seabed) in the
// catenary start.
double worst_suspended_acceleration(int segments) {
  const System s = oc3_dynamic(segments);
  const DynamicModel model(s, options(2e-3));
  const DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  double worst = 0.0;
  for (std::size_t l = 0; l < st.results().node_accelerations.size(); ++l) {
    for (std::size_t k = 1; k + 1 < st.results().node_accelerations[l].size(); ++k) {
      if (st.results().node_positions[l][k].z() > -s.environment.depth + 1.0) {
        worst = std::max(worst, st.results().node_accelerations[l][k].norm());
      }
    }
  }
  return worst;
}

TEST(LumpedMass, CatenaryStartIsInEquilibriumUpToTheDiscretisation) {
  // The lumped chain placed on the exact catenary is out of balance by its discretisation error,
  // O(1/N^2).
  const double a20 = worst_suspended_acceleration(20), a40 = worst_suspended_acceleration(40),
               a80 = worst_suspended_acceleration(80);
  EXPECT_LT(a40, 0.15);
  EXPECT_GT(a20 / a40, 3.0);
  EXPECT_GT(a40 / a80, 3.0);
}

TEST(LumpedMass, FreePointHangsUnderItsLine) {
  // A 1000 kg point on a 50 m vertical line from a fixed point: after relaxation the line carries
  // the point's wet weight plus its own.
  System s;
  s.environment.depth = 200.0;
  LineType t;
  t.name = "rope";
  t.diameter = 0.05;
  t.mass_per_length = 5.0;
  t.axial_stiffness = 1e7;
  t.internal_damping = -1.0;
  t.drag_normal = 1.2;
  t.drag_axial = 0.2;
  t.added_mass_normal = 1.0;
  s.line_types.push_back(t);
  Point top;
  top.id = 1;
  top.kind = PointKind::Fixed;
  top.position = {0, 0, -10};
  Point weight;
  weight.id = 2;
  weight.kind = PointKind::Free;
  weight.position = {0, 0, -60};
  weight.mass = 1000.0;
  weight.volume = 0.1;
  weight.drag_area = 1.0;
  weight.added_mass = 1.0;
  s.points = {top, weight};
  Line l;
  l.id = 1;
  l.anchor = 1;
  l.fairlead = 0;
  l.unstretched_length = 50.0;
  l.segments = 10;
  s.lines.push_back(l);
  DynamicsOptions o = options(1e-3, TimeScheme::RK4);
  o.ic_max_time = 60.0;
  o.ic_threshold = 1e-5;
  const DynamicModel model(s, o);
  DynamicState st = model.make_state({});
  const InitialConditionSummary ic = model.relax(st, model.mooring_step());  // no run follows
  EXPECT_TRUE(ic.converged()) << ic.message;
  // The relaxation's summary in the solvers' shape: its checks dtIC apart and the last relative
  // change of the end tensions; stopped by TmaxIC after one check, MaxIterations.
  EXPECT_EQ(ic.status, SolverStatus::Converged);
  EXPECT_GE(ic.iterations, 2);
  EXPECT_NEAR(ic.simulated_time, ic.iterations * o.ic_check_interval, 1e-9);
  EXPECT_LT(ic.residual, o.ic_threshold);
  o.ic_max_time = o.ic_check_interval;
  const DynamicModel brief(s, o);
  DynamicState early = brief.make_state({});
  const InitialConditionSummary stopped = brief.relax(early, brief.mooring_step());
  EXPECT_EQ(stopped.status, SolverStatus::MaxIterations);
  EXPECT_EQ(stopped.iterations, 1);
  EXPECT_GT(stopped.residual, o.ic_threshold);
  const double g = s.environment.gravity, rho = s.environment.water_density;
  const double area = std::numbers::pi * 0.05 * 0.05 / 4;
  const double point_weight = (1000.0 - rho * 0.1) * g;
  const double line_weight = (5.0 - rho * area) * g * 50.0;
  // The top node's net force (its own half segment's weight included, as MoorDyn's FAIRTEN): the
  // whole line and the point.
  const double top_force = st.results().node_forces[0].back().norm();
  EXPECT_NEAR(top_force, point_weight + line_weight, 1e-4 * top_force);
  EXPECT_NEAR(st.results().point_forces[1].z(), 0.0, 1e-3 * point_weight);
}

// Issue 16: the chain hanging freely from one fixed point (EA 1e10 N, the bottom a free point)
// failed at 400 and 800 segments (200 iterations, no continuation step) and took 45-149 Newton
// iterations at 380-700. Every tenth segment count from 10 to 1000 (400 and 800 among them), in air
// and in water (lumped_mass_validation_test runs every count): converged within the 30
// iterations or through the continuation, the top carrying the chain's weight, every node on the
// closed-form elastic chain.
TEST(LumpedMass, HangingChainSolvesAtEveryTenthSegmentCount) {
  for (const double density : {0.0, 1025.0}) {
    for (int n = 10; n <= 1000; n += 10)
      testing::expect_hanging_chain_solves(n, density);
  }
}

// The straight start at the unstretched length (taut_start off: every segment exactly slack, the
// exact tangent zero) is solved as a taut line, not by gradient steps.
TEST(LumpedMass, HangingChainSolvesFromItsUnstretchedLength) {
  LumpedMassStaticsOptions o;
  o.taut_start = false;
  for (const int n : {10, 100, 400, 800, 1000}) {
    testing::HangingChain c;
    c.segments = n;
    const testing::HangingChainResult r = testing::solve_hanging_chain(c, o);
    EXPECT_TRUE(r.summary.converged()) << "N = " << n << ": " << r.summary.message;
    EXPECT_LE(r.summary.iterations, testing::kHangingChainIterations) << "N = " << n;
    EXPECT_LE(r.shape_error, testing::kHangingShapeTol) << "N = " << n;
  }
}

// A stall hands over to the continuation (eq. 27-28), and the summary says so: the sloped-seabed
// line of lumped_mass_validation_test from its catenary start needs 41 plain Newton iterations, 28
// of them in a row without halving the residual. With stall_iterations 3 plain Newton stops early,
// the continuation solves it, and the equilibrium is the plain one; without the continuation the
// solve stops at the stall, well before max_iterations, and reports it.
TEST(LumpedMass, ContinuationTakesOverWhenNewtonStalls) {
  const System s = testing::sloped_seabed_system();
  DynamicsOptions o;
  o.ic_max_time = 0.0;
  const DynamicModel model(s, o);
  DynamicState plain = model.make_state({});
  const LumpedMassStaticsSummary p = model.solve_static(plain);
  ASSERT_TRUE(p.converged()) << p.message;
  EXPECT_EQ(p.continuation_steps, 0);

  LumpedMassStaticsOptions stalling;
  stalling.stall_iterations = 3;
  DynamicState st = model.make_state({});
  const LumpedMassStaticsSummary c = model.solve_static(st, stalling);
  std::printf(
      "sloped seabed: plain Newton %d iterations; stall_iterations 3: %d iterations, %d "
      "continuation steps, residual %.2e N\n",
      p.iterations, c.iterations, c.continuation_steps, c.residual);
  ASSERT_TRUE(c.converged()) << c.message;
  EXPECT_GT(c.continuation_steps, 0);
  EXPECT_LE(c.iterations, stalling.max_iterations);
  // Both solve the same equations to a residual of 1e-4 N or less over EA / l0 = 1.25e12 N/m.
  constexpr double kSameEquilibrium = 1e-9;  // m
  for (std::size_t i = 0; i < plain.results().node_positions[0].size(); ++i)
    EXPECT_LE((st.results().node_positions[0][i] - plain.results().node_positions[0][i]).norm(),
              kSameEquilibrium);

  stalling.continuation = false;
  DynamicState no = model.make_state({});
  const LumpedMassStaticsSummary n = model.solve_static(no, stalling);
  EXPECT_FALSE(n.converged());
  EXPECT_EQ(n.continuation_steps, 0);
  EXPECT_LT(n.iterations, p.iterations);
  EXPECT_NE(n.message.find(std::to_string(n.iterations) + " iterations"), std::string::npos)
      << n.message;

  stalling.stall_iterations = 0;
  DynamicState bad = model.make_state({});
  EXPECT_THROW(model.solve_static(bad, stalling), InputError);
}

TEST(LumpedMass, Rk2AndRk4Agree) {
  const System s = oc3_dynamic(20);
  const DynamicModel rk2(s, options(1e-3, TimeScheme::RK2)), rk4(s, options(1e-3, TimeScheme::RK4));
  DynamicState a = rk2.make_state(rk2.vessel_kinematics(Pose{})),
               b = rk4.make_state(rk4.vessel_kinematics(Pose{}));
  Pose p;
  for (int k = 1; k <= 200; ++k) {
    p.translation.x() = 2.0 * std::sin(2 * std::numbers::pi * k * 0.01 / 10.0);
    const CoupledKinematics next = rk2.vessel_kinematics(p);
    rk2.step(a, next, 0.01);
    rk4.step(b, next, 0.01);
  }
  const double ta = a.results().node_forces[0].back().norm(),
               tb = b.results().node_forces[0].back().norm();
  EXPECT_NEAR(ta, tb, 1e-3 * tb);
}

// The first stage of a step and ensure_evaluated() reuse the last evaluation only when nothing it
// depends on changed since: external node forces set on the state after it are not skipped.
TEST(LumpedMass, TheLastEvaluationIsReusedOnlyForUnchangedInputs) {
  const DynamicModel model(oc3_dynamic(10), options(2e-3));
  DynamicState evaluated = model.make_state(model.vessel_kinematics(Pose{}));
  model.evaluate(evaluated);
  EXPECT_FALSE(model.ensure_evaluated(evaluated)) << "nothing changed";
  Pose p;
  p.translation.x() = 0.5;
  const CoupledKinematics next = model.vessel_kinematics(p);
  // Loads on every node of line 1 set after the evaluation (a), or before it (b: no reuse).
  DynamicState a = evaluated, b = evaluated;
  for (DynamicState* st : {&a, &b}) {
    st->external_node_forces.assign(3, {});
    for (std::size_t l = 0; l < 3; ++l)
      st->external_node_forces[l].assign(11, Eigen::Vector3d(l == 0 ? 2.0e4 : 0.0, 0.0, 0.0));
  }
  model.evaluate(b);
  DynamicState c = a;
  EXPECT_TRUE(model.ensure_evaluated(c));
  EXPECT_EQ(c.results().node_forces[0][5], b.results().node_forces[0][5]);
  model.step(a, next, 0.01);
  model.step(b, next, 0.01);
  EXPECT_EQ(a.x, b.x) << "the first stage saw the loads";
  // Without loads, a step from the evaluated state equals one from a state never evaluated.
  DynamicState d = evaluated, e = evaluated;
  e.workspace.reset();  // no workspace: nothing cached, sized again by the step
  model.step(d, next, 0.01);
  model.step(e, next, 0.01);
  EXPECT_EQ(d.x, e.x);
  EXPECT_EQ(d.integrator.force_evaluations - evaluated.integrator.force_evaluations, 5 * 2);
  EXPECT_EQ(e.integrator.force_evaluations - evaluated.integrator.force_evaluations, 5 * 2 + 1);
}

TEST(LumpedMass, DivergenceNamesLineNodeTimeAndStableStep) {
  const System s = oc3_dynamic(20);
  const DynamicModel model(s, options(0.05));
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  std::string message;
  try {
    for (int k = 0; k < 100; ++k)
      model.step(st, model.vessel_kinematics(Pose{}), 0.05);
  } catch (const SolverError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "a 50 ms step on 45 m chain segments must diverge";
  EXPECT_NE(message.find("line "), std::string::npos) << message;
  EXPECT_NE(message.find(" node "), std::string::npos) << message;
  EXPECT_NE(message.find("t = "), std::string::npos) << message;
  EXPECT_NE(message.find("largest stable step"), std::string::npos) << message;
  std::string term;
  const double h = model.stable_step_estimate(&term);
  EXPECT_GT(h, 1e-4);
  EXPECT_LT(h, 0.05);
}

TEST(LumpedMass, StableStepEstimateSeesTheSeabedTerms) {
  // A stiff seabed limits the step below the axial limit.
  System s = oc3_dynamic(20);
  s.environment.seabed_stiffness = 3e9;
  const DynamicModel model(s, options(1e-3));
  std::string term;
  model.stable_step_estimate(&term);
  EXPECT_NE(term.find("seabed"), std::string::npos) << term;
}

// Automatic explicit steps follow the drag limit (D19a): OC3 with a normal drag coefficient of 200
// and the interior nodes of line 1 thrown sideways at 50 m/s. The automatic step (half the stable
// step, a few ms) is 38 times what the drag then allows; the run must shrink its substeps while
// the nodes are fast, stay finite, and agree with a run at a small fixed step.
TEST(LumpedMass, AutomaticStepsFollowTheDragLimit) {
  System s = oc3_dynamic(20);
  s.line_types[0].drag_normal = 200.0;
  DynamicsOptions automatic = options(1e-3);
  automatic.auto_time_step = true;
  const DynamicModel model(s, automatic), reference(s, options(2e-5));
  const auto thrown = [&](const DynamicModel& m) {
    DynamicState st = m.make_state(m.vessel_kinematics(Pose{}));
    const auto& d = m.lines()[0];
    const Eigen::Index interior = d.segments - 1;
    for (Eigen::Index i = 0; i < interior; ++i)
      st.x.segment<3>(d.offset + 3 * interior + 3 * i) = Eigen::Vector3d(0.0, 50.0, 0.0);
    return st;
  };
  DynamicState a = thrown(model), b = thrown(reference);
  for (int k = 0; k < 5; ++k) {
    model.step(a, model.vessel_kinematics(Pose{}), 0.01);
    reference.step(b, reference.vessel_kinematics(Pose{}), 0.01);
  }
  ASSERT_TRUE(a.x.allFinite());
  EXPECT_LT(a.integrator.min_step, 0.1 * model.mooring_step());
  // Back to the regular substep (the automatic step reduced to divide the coupling step) once
  // slowed.
  EXPECT_DOUBLE_EQ(a.integrator.max_step, 0.01 / std::ceil(0.01 / model.mooring_step() - 1e-9));
  EXPECT_EQ(b.integrator.min_step, b.integrator.max_step);  // a fixed step stays fixed
  const DynamicState start = thrown(reference);
  double worst = 0.0, travel = 0.0;
  for (std::size_t i = 0; i < a.results().node_positions[0].size(); ++i) {
    worst = std::max(worst,
                     (a.results().node_positions[0][i] - b.results().node_positions[0][i]).norm());
    travel = std::max(
        travel, (b.results().node_positions[0][i] - start.results().node_positions[0][i]).norm());
  }
  std::printf(
      "drag limit: min step %.3g s, %ld steps; nodes moved %.3g m, %.3g m from the "
      "reference\n",
      a.integrator.min_step, a.integrator.steps, travel, worst);
  // Steps at the stability bound of the drag (h times its rate near 1) damp RK2 by 0.5 per step
  // where the exact decay is exp(-1), so the thrown nodes travel a few percent further (6% here).
  EXPECT_LT(worst, 0.1 * travel);
}

// moorsim issue 16 (3): a dtM above OC3's stable step (6.45 ms, its seabed contact) that stepping
// with 10 ms coupling steps reduces to 5 ms. The relaxation steps as the run does: it settles and
// the run that follows stays finite; with the deck's dtM as given it diverged within 1.3 s.
TEST(LumpedMass, RelaxationTakesTheRunsReducedStep) {
  const double dt_coupling = 0.01, dtm = 0.0065;
  DynamicsOptions o = options(dtm);
  o.ic_max_time = 10.0;
  const DynamicModel model(oc3_dynamic(20), o);
  ASSERT_GT(dtm, model.stable_step_estimate());
  ASSERT_LT(model.substep(dt_coupling), model.stable_step_estimate());
  EXPECT_DOUBLE_EQ(model.step_within(1.0, dt_coupling), 0.005);
  EXPECT_DOUBLE_EQ(model.step_within(dt_coupling, dt_coupling), model.substep(dt_coupling));
  // A span that is not a whole number of coupling steps: steps below the run's, dividing it.
  EXPECT_DOUBLE_EQ(model.step_within(0.0123, dt_coupling), 0.0123 / 3);
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  const InitialConditionSummary ic = model.relax(st, dt_coupling);
  EXPECT_TRUE(ic.relaxed);
  EXPECT_TRUE(st.x.allFinite());
  EXPECT_DOUBLE_EQ(st.integrator.max_step, 0.005);
  const CoupledKinematics held = model.vessel_kinematics(Pose{});
  for (int k = 0; k < 100; ++k)
    model.step(st, held, dt_coupling);
  EXPECT_TRUE(st.x.allFinite());
  EXPECT_THROW(model.relax(st, 0.0), InputError);
  EXPECT_THROW(model.step_within(-1.0, dt_coupling), InputError);
}

TEST(LumpedMass, RejectsNonFiniteInputs) {
  const DynamicModel model(oc3_dynamic(10), options(1e-3));
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  CoupledKinematics bad = model.vessel_kinematics(Pose{});
  bad.positions[1].x() = std::nan("");
  EXPECT_THROW(model.step(st, bad, 0.01), InputError);
  EXPECT_THROW(model.substep(-1.0), InputError);
  DynamicsOptions o;
  o.time_step = 0.0;
  EXPECT_THROW(DynamicModel(oc3_dynamic(10), o), InputError);
  // A line with no inertia: no mass and no diameter (so no added mass), or no axial added mass.
  System weightless = oc3_dynamic(10);
  weightless.line_types[0].mass_per_length = 0.0;
  EXPECT_THROW(DynamicModel(weightless, options(1e-3)), InputError);
  weightless.line_types[0].diameter = 0.0;
  weightless.line_types[0].added_mass_axial = 1.0;
  EXPECT_THROW(DynamicModel(weightless, options(1e-3)), InputError);
}

// Issue 19: a fixed vertical cylinder of line nodes (D = 1 m, from z = -20 m to above the crest)
// in a regular wave: the horizontal force on its nodes (the sum of their net forces, in which the
// tensions cancel) against the Morison integral over the submerged length of
// 0.5 rho Cd D |u| u + rho (1 + Ca) A du/dt, at grid times of the sea state (no interpolation).
TEST(LumpedMass, MorisonForceOnAFixedVerticalCylinderInARegularWave) {
  LineType t;
  t.name = "cylinder";
  t.diameter = 1.0;
  t.mass_per_length = 2000.0;
  t.axial_stiffness = 1e9;
  t.drag_normal = 1.2;
  t.added_mass_normal = 1.0;
  System s = testing::fixed_line_system(t, {0, 0, -20}, {0, 0, 6}, 26.0, 520, 50.0);
  const Line& l = s.lines[0];
  WaveOptions w;
  w.kind = WaveKind::Regular;
  w.height = 4.0;
  w.period = 8.0;
  const auto sea =
      std::make_shared<SeaState>(w, 50.0, s.environment.gravity, s.environment.water_density);
  s.environment.waves = sea;
  const DynamicModel model(s, options(1e-4));
  DynamicState st = model.make_state({});
  const int n = l.segments;
  for (int i = 1; i < n; ++i) {  // straight and at rest
    st.x.segment<3>(3 * (i - 1)) = Eigen::Vector3d(0, 0, -20.0 + 26.0 * i / n);
    st.x.segment<3>(3 * (n - 1) + 3 * (i - 1)).setZero();
  }
  const double rho = s.environment.water_density, area = std::numbers::pi / 4.0;
  std::vector<double> lumped, integral;
  for (int m = 0; m < 12; ++m) {
    st.time = m * sea->kinematics_step();
    model.evaluate(st);
    double fx = 0.0;
    for (const Eigen::Vector3d& f : st.results().node_forces[0])
      fx += f.x();
    lumped.push_back(fx);
    // Simpson over [-20, eta] of the Morison load per unit length.
    const double eta = sea->elevation(0.0, 0.0, st.time);
    const int q = 20000;
    const double h = (eta + 20.0) / q;
    double sum = 0.0;
    for (int k = 0; k <= q; ++k) {
      const FluidKinematics kin =
          sea->kinematics(Eigen::Vector3d(0, 0, -20.0 + k * h - (k == q ? 1e-12 : 0.0)), st.time);
      const double load = 0.5 * rho * 1.2 * 1.0 * std::abs(kin.velocity.x()) * kin.velocity.x() +
                          rho * 2.0 * area * kin.acceleration.x();
      sum += (k == 0 || k == q ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0)) * load;
    }
    integral.push_back(sum * h / 3.0);
  }
  double peak = 0.0;
  for (const double f : integral)
    peak = std::max(peak, std::abs(f));
  ASSERT_GT(peak, 1e4);
  // 0.5% of the peak force (the tolerance): the lumping errs by O(dz^2) and at the cut
  // through the surface node by the straight-piece submergence.
  for (std::size_t m = 0; m < lumped.size(); ++m)
    EXPECT_NEAR(lumped[m], integral[m], 0.005 * peak) << "grid time " << m;
}

// Theory (W14): a point in waves carries drag on the wave velocity and the fluid inertia
// rho V (1 + Ca) of the wave acceleration; the same point in still water only its applied force.
TEST(LumpedMass, PointInARegularWaveCarriesDragAndFluidInertia) {
  LineType t;
  t.name = "wire";
  t.diameter = 0.05;
  t.mass_per_length = 10.0;
  t.axial_stiffness = 1e8;
  System s = testing::fixed_line_system(t, {0, 0, -40}, {10, 0, -40}, 10.0, 2, 50.0);
  Point buoy;
  buoy.id = 3;
  buoy.position = {3, 1, -4};
  buoy.drag_area = 2.0;
  buoy.volume = 1.5;
  buoy.added_mass = 0.8;
  s.points.push_back(buoy);
  const DynamicModel still(s, options(1e-3));
  DynamicState st = still.make_state({});
  still.evaluate(st);
  const Eigen::Vector3d applied = st.results().point_forces[2];
  WaveOptions w;
  w.kind = WaveKind::Regular;
  w.height = 3.0;
  w.period = 7.0;
  s.environment.waves =
      std::make_shared<SeaState>(w, 50.0, s.environment.gravity, s.environment.water_density);
  const DynamicModel model(s, options(1e-3));
  DynamicState sw = model.make_state({});
  const double rho = s.environment.water_density;
  for (const double time : {0.0, 1.3, 2.9}) {
    sw.time = time;
    model.evaluate(sw);
    const FluidKinematics k = s.environment.waves->kinematics(buoy.position, time);
    const Eigen::Vector3d expected = applied + 0.5 * rho * 2.0 * k.velocity.norm() * k.velocity +
                                     rho * 1.5 * 1.8 * k.acceleration;
    EXPECT_LT((sw.results().point_forces[2] - expected).norm(), 1e-9 * expected.norm()) << time;
  }
}

// A copy of a state in waves carries the wave tracks of its workspace, so it steps bit for bit as
// the original (and waves move the lines: the still-water state differs).
TEST(LumpedMass, ACopiedStateInWavesStepsAsTheOriginal) {
  System s = oc3_dynamic(10);
  const DynamicModel still(s, options(2e-3));
  WaveOptions w;
  w.kind = WaveKind::Regular;
  w.height = 6.0;
  w.period = 10.0;
  const Environment& e = s.environment;
  s.environment.waves = std::make_shared<SeaState>(w, e.depth, e.gravity, e.water_density);
  const DynamicModel model(s, options(2e-3));
  const CoupledKinematics at_rest = model.vessel_kinematics(Pose{});
  DynamicState a = model.make_state(at_rest), c = still.make_state(at_rest);
  for (int k = 0; k < 5; ++k) {
    model.step(a, at_rest, 0.01);
    still.step(c, at_rest, 0.01);
  }
  DynamicState b = a;
  for (int k = 0; k < 5; ++k) {
    model.step(a, at_rest, 0.01);
    model.step(b, at_rest, 0.01);
    still.step(c, at_rest, 0.01);
  }
  ASSERT_EQ(a.x.size(), b.x.size());
  for (Eigen::Index i = 0; i < a.x.size(); ++i)
    EXPECT_EQ(a.x[i], b.x[i]) << "state " << i;
  EXPECT_GT((a.x - c.x).norm(), 0.0);
}

// Dynamic relaxation runs without the waves and with the current, as MoorDyn documents for its IC
// generation ("Unlike waves, currents are included in dynamic relaxation"): the relaxed state in
// waves is that in still water with the same current, bit for bit; the waves start with the run.
TEST(LumpedMass, RelaxationKeepsTheCurrentAndLeavesTheWavesOut) {
  System s = oc3_dynamic(10);
  s.environment.current = {{-320.0, Eigen::Vector3d(0.2, 0.0, 0.0)},
                           {0.0, Eigen::Vector3d(0.6, 0.1, 0.0)}};
  DynamicsOptions o = options(2e-3);
  o.ic_max_time = 2.0;
  o.ic_check_interval = 0.5;
  o.ic_threshold = 1e-12;  // runs to TmaxIC
  const System current_only = s;
  System calm = s;
  calm.environment.current.clear();
  WaveOptions w;
  w.kind = WaveKind::Jonswap;
  w.height = 6.0;
  w.period = 10.0;
  w.components = 30;
  const Environment& e = s.environment;
  s.environment.waves = std::make_shared<SeaState>(w, e.depth, e.gravity, e.water_density);
  const DynamicModel waves(s, o), current(current_only, o), still(calm, o);
  const CoupledKinematics at_rest = waves.vessel_kinematics(Pose{});
  DynamicState a = waves.make_state(at_rest), b = current.make_state(at_rest),
               c = still.make_state(at_rest);
  waves.relax(a, 0.01);
  current.relax(b, 0.01);
  still.relax(c, 0.01);
  ASSERT_EQ(a.x.size(), b.x.size());
  for (Eigen::Index i = 0; i < a.x.size(); ++i)
    ASSERT_EQ(a.x[i], b.x[i]) << "state " << i;
  EXPECT_GT((b.x - c.x).norm(), 1e-3) << "the current acts in the relaxation";
  EXPECT_EQ(a.wave_tracks.size(), 3u);  // sampled anew at t = 0 where the nodes settled
  waves.step(a, at_rest, 0.01);
  current.step(b, at_rest, 0.01);
  EXPECT_GT((a.x - b.x).norm(), 0.0) << "the waves act in the run";
}

// The dynamics' options name their bad setting: DynamicsOptions when the model is made,
// LumpedMassStaticsOptions when solve_static starts.
TEST(LumpedMass, BadOptionsNameTheSetting) {
  const System s = oc3_dynamic(10);
  DynamicsOptions o = options(1e-3, TimeScheme::RK2);
  o.rho_infinity = 2.0;
  EXPECT_EQ(testing::input_error_message([&] { const DynamicModel model(s, o); }),
            "DynamicsOptions::rho_infinity must be in [0, 1], got 2");
  o.rho_infinity = 0.5;
  o.ic_threshold = 0.0;
  EXPECT_EQ(testing::input_error_message([&] { const DynamicModel model(s, o); }),
            "DynamicsOptions::ic_threshold must be positive and finite, got 0");
  const DynamicModel model(s, options(1e-3, TimeScheme::RK2));
  DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
  LumpedMassStaticsOptions lo;
  lo.stall_iterations = 0;
  EXPECT_EQ(testing::input_error_message([&] { (void)model.solve_static(st, lo); }),
            "LumpedMassStaticsOptions::stall_iterations must be at least 1, got 0");
  lo = {};
  lo.force_tolerance = std::nan("");
  EXPECT_EQ(testing::input_error_message([&] { (void)model.solve_static(st, lo); }),
            "LumpedMassStaticsOptions::force_tolerance must be positive and finite, got nan");
}

}  // namespace
}  // namespace moorsim
