#pragma once
// Whether the feet can stand at the goal at all: a necessary condition checked before solving.
#include <string>

#include "gait/gait.h"
#include "problem/problem.h"
#include "terrain/terrain.h"

namespace towr {

/// Whether some base height at the goal lets every foot that ends the schedule in stance stand
/// on the terrain inside its range-of-motion box. The NLP requires exactly that at t = T (the
/// range-of-motion rows include T, stance feet stand on the terrain, the goal pose is a hard
/// constraint), so when no height does, no plan can converge: the planner reports the task as
/// impossible at once instead of searching until the CPU limit. Each box is widened by 1 cm and
/// the terrain is sampled every 5 mm or finer over its footprint, each cell between samples
/// standing for every height between its corners (FootHeights in goal_reach.cc).
///
/// Only decided when the goal's x, y, roll, pitch and yaw are fixed (z may be free); with any
/// of them free nothing is checked. A feature narrower than the sampling (a ridge or spike
/// between two samples) is not seen. If the NLP's range-of-motion rows at T, its stance rows
/// or its goal rows ever become soft, this check must follow.
struct GoalReach {
  bool checked = false;    ///< false: some of x, y, roll, pitch, yaw free, nothing decided
  bool reachable = true;
  std::string why;         ///< if not reachable: which feet, at which base heights
};
GoalReach CheckGoalReach(const Problem& problem, const Terrain& terrain,
                         const ContactSchedule& schedule);

}  // namespace towr
