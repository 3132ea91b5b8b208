#pragma once
#include <vector>

#include "gait/gait.h"
#include "problem/problem.h"
#include "splines/phase_spline.h"
#include "terrain/terrain.h"

namespace towr {

/// Everything the srbd_phase constraints share (thesis ch. 5): the robot, the terrain and
/// the splines whose nodes and durations are the decision variables.
///  - base_lin: CoM position r(t) [m], base_ang: Euler ZYX angles e(t) [rad]; one phase
///    of uniform cubic Hermite pieces of `base_poly_duration`.
///  - per foot i: motion p_i(t) [m] (stance constant, `polys_per_swing` pieces per swing)
///    and force f_i(t) [N] (`polys_per_stance_force` pieces per stance, zero in swing);
///    both share the foot's phase durations (variables when optimize_timing).
struct SrbdModel {
  SrbdModel(const Problem& p, const Terrain& t, ContactSchedule s);

  const Problem& problem;
  const Terrain& terrain;
  const RobotModel& robot;
  ContactSchedule schedule;
  double horizon;
  PhaseSpline base_lin;
  PhaseSpline base_ang;
  std::vector<PhaseSpline> motion;  ///< per foot
  std::vector<PhaseSpline> force;   ///< per foot
  /// Terrain that swinging feet must stay above (swing-node and swing_clearance rows): a
  /// smooth upper envelope of `terrain` if the formulation sets one, else `terrain` itself.
  const Terrain* swing_terrain = nullptr;
  const Terrain& SwingTerrain() const { return swing_terrain ? *swing_terrain : terrain; }

  int num_feet() const { return static_cast<int>(motion.size()); }
  /// Is phase k of foot i a stance phase?
  bool IsStance(int foot, int k) const;
  /// Motion node held during stance phase k of a foot.
  int StanceNode(int foot, int k) const;
};

}  // namespace towr
