#pragma once
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "problem/problem.h"

namespace towr {

/// One phase of the zmp_footholds plan: a fixed set of feet in contact (thesis Fig. 3.4).
struct FootholdPhase {
  double t_start = 0;   ///< [s]
  double duration = 0;  ///< [s]
  int swing_foot = -1;  ///< robot foot index swinging in this phase, -1: all feet in contact
};

/// The phase planner's output (thesis §3.2.2): an initial all-feet stance, then n steps in
/// the step sequence, one foot at a time. Step s (0-based) is phase s + 1; its foot lands at
/// the end of that phase on foothold variable s.
struct StepPlan {
  int n_cycles = 0;                   ///< [-] times the whole step sequence is walked
  std::vector<int> step_feet;         ///< robot foot index of each step
  std::vector<FootholdPhase> phases;  ///< 1 + step_feet.size() phases
  double horizon = 0;                 ///< [s] T = T0 + n T_step
  int n_steps() const { return static_cast<int>(step_feet.size()); }
};

/// Number of step cycles for a goal at distance `distance` [m]: 0 if distance <=
/// max_body_shift (the body shifts, no foot moves), else ceil(distance / max_step_length), so
/// that no foot steps farther than max_step_length per cycle.
int StepCycles(double distance, double max_step_length, double max_body_shift);

/// Plans the phases for a walk from `start` to `goal` (CoM xy) [m]. `sequence` holds robot
/// foot indices (the config's step_sequence resolved against the robot).
StepPlan PlanSteps(const ZmpFootholdsConfig& config, const std::vector<int>& sequence,
                   const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

/// The horizon T [s] PlanSteps gives for the problem's start and goal base xy (the task's
/// `duration` is replaced by it for zmp_footholds).
double PlannedHorizon(const Problem& problem);

/// Foot indices of config.step_sequence for the robot; throws std::invalid_argument naming a
/// foot that the robot does not have.
std::vector<int> ResolveStepSequence(const ZmpFootholdsConfig& config, const RobotModel& robot);

}  // namespace towr
