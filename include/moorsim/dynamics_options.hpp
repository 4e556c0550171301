// moorsim: settings of the lumped-mass dynamic model and its outputs (the engine itself is in
// moorsim/dynamics.hpp).
#pragma once

#include <string>
#include <vector>

#include "moorsim/error.hpp"

namespace moorsim {

/// Time integration scheme of the lumped-mass model.
enum class TimeScheme {
  RK2,  ///< explicit midpoint (MoorDyn's default)
  RK4,  ///< classical explicit fourth order
};

/// How the lumped-mass model finds its initial state.
enum class InitialCondition {
  Catenary,  ///< lines on their quasi-static catenary shapes (straight where that fails), no
             ///< relaxation
  DynamicRelaxation,  ///< the catenary shape, then a damped simulation with scaled drag until it
                      ///< settles
};

/// Settings of a dynamic run, as MoorDyn's OPTIONS section gives them (names in brackets).
struct DynamicsOptions {
  double time_step =
      0.001;  ///< mooring step dtM, s (reduced so the coupling step holds whole steps)
  TimeScheme scheme = TimeScheme::RK2;  ///< [tScheme]
  InitialCondition initial_condition = InitialCondition::DynamicRelaxation;
  double ic_check_interval = 1.0;  ///< [dtIC] s between convergence checks of the relaxation
  double ic_max_time = 120.0;      ///< [TmaxIC] s of relaxation at most (0: no relaxation)
  double ic_drag_scale = 4.0;  ///< [CdScaleIC] factor on the drag coefficients during relaxation
  double ic_threshold =
      0.01;  ///< [threshIC] relative change of the end tensions that ends the relaxation
  double output_interval = 0.0;  ///< [dtOut] s between output rows (0: every coupling step)
  /// Start a line straight between its ends, as MoorDyn's catenary start does, when its unstretched
  /// length reaches MoorDyn's limit L_max = XF - EA/w + sqrt((EA/w)^2 + 2 ZF EA/w) (the line would
  /// lie slack on the seabed, a case moorsim's catenary solves but MoorDyn's rejects). Off by
  /// default; `moorsim run` turns it on so that a MoorDyn driver file reproduces the reference
  /// driver's transient.
  bool moordyn_straight_start = false;

  /// Throws InputError naming the violated constraint.
  void validate() const;
};

/// What an output channel measures.
enum class ChannelQuantity {
  PositionX,
  PositionY,
  PositionZ,
  VelocityX,
  VelocityY,
  VelocityZ,
  AccelerationX,
  AccelerationY,
  AccelerationZ,
  ForceX,
  ForceY,
  ForceZ,   ///< net force on a line end node or point (see the conventions in docs/user-guide.md)
  Tension,  ///< magnitude (see the conventions)
};

/// What an output channel refers to.
enum class ChannelObject {
  LineNode,  ///< node `node` (0 = end A ... N = end B) of line `id`
  Point,     ///< point `id`
};

/// One requested output channel, e.g. FAIRTEN1, L1N10T, P4FX, Con4Fx.
struct OutputChannel {
  std::string name;  ///< as written in the deck
  std::string unit;  ///< "(m)", "(m/s)", "(N)", ...
  ChannelObject object = ChannelObject::Point;
  int id = 0;  ///< line or point identifier from the deck
  int node =
      0;  ///< line node index; -1 means end B (the last node), resolved once the line is known
  ChannelQuantity quantity = ChannelQuantity::Tension;
  SourceLocation source;
};

}  // namespace moorsim
