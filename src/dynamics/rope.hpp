// Synthetic-rope constitutive models of the lumped-mass segments (docs/theory.md, Section 22): the
// SYROPE working-curve model (original and working curves, a fast spring whose stiffness grows with
// the mean tension) and nonlinear damping tables. Their segments take rope_segment_forces, out of
// line, so that the force loop of plain lines is unchanged. Internal to src/dynamics.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "moorsim/dynamics.hpp"

namespace moorsim::detail {

/// A point of a SYROPE segment's static curve at a mean tension: the strain there and the slope
/// dT/dstrain of the curve, N.
struct SyropeCurvePoint {
  double strain = 0.0;
  double slope = 0.0;
};

/// The static curve of a SYROPE segment whose largest mean tension so far is `tmax` (N), at mean
/// tension `tm` (N): the working curve of tmax below it, the original working curve (OWC) at and
/// above it (or everywhere when tmax is not positive). Below zero tension the curve continues with
/// its slope at zero.
SyropeCurvePoint syrope_curve(const SyropeModel& m, double tm, double tmax);

/// The inverse: the tension of that curve at `strain` (zero below its zero-tension strain).
double syrope_curve_tension(const SyropeModel& m, double strain, double tmax);

/// The strain at which the working curve of `tmax` reaches zero tension (eps_min of theory (S2)).
double syrope_slack_strain(const SyropeModel& m, double tmax);

/// The damping force of a damping table at `strain_rate`, N: linear between its points, extended
/// with the end slopes beyond them (the table of DynamicModel::LineData, already extended through
/// the origin and mirrored where the deck's was not).
double damping_force(const std::vector<DampingRatePoint>& table, double strain_rate);

/// The damping table of LineData from a line type's (LineType::damping_curve): the origin added
/// when the table does not reach zero rate, and a table of non-negative rates mirrored (odd) to
/// negative ones.
std::vector<DampingRatePoint> extended_damping_table(const std::vector<DampingRatePoint>& table);

/// The segment forces of a SYROPE line or a line with a damping table (LineData::rope): as the
/// force loop's segment_forces, with the SYROPE mean tensions' rates written to dx.
void rope_segment_forces(const DynamicModel::LineData& d, const Eigen::Vector3d* rp,
                         const Eigen::Vector3d* vp, const double* xp, Eigen::Vector3d* fp,
                         double* segp, double* dx);

/// Sets the SYROPE states of `state` at rest on its node positions: each segment's largest mean
/// tension to the line's initial one (LineData::syrope_initial_max) or, when its strain lies beyond
/// that working curve or no initial one is given, to its tension on the original working curve, and
/// its mean tension to the curve's tension at its strain. make_state and the statics call it.
void set_syrope_rest(const std::vector<DynamicModel::LineData>& lines, DynamicState& state);

/// After a step: raises each SYROPE segment's largest mean tension to its mean tension where that
/// is above it (the discrete update of theory (S6)).
void update_syrope_maxima(const std::vector<DynamicModel::LineData>& lines, DynamicState& state);

/// The tension-strain curve (for the statics and the catenary start) of a SYROPE line whose
/// largest mean tension is `tmax`: its working curve in `points` steps, then the original working
/// curve beyond.
std::vector<TensionStrainPoint> syrope_static_curve(const SyropeModel& m, double tmax,
                                                    int points = 64);

}  // namespace moorsim::detail
