#include "formulations/zmp_footholds/phase_planner.h"

#include <cmath>
#include <stdexcept>

namespace towr {

int StepCycles(double distance, double max_step_length, double max_body_shift) {
  if (!(max_step_length > 0)) throw std::invalid_argument("StepCycles: max_step_length <= 0");
  if (distance <= max_body_shift) return 0;
  // 1e-9: a distance of exactly k step lengths needs k cycles, not k + 1 (rounding).
  return std::max(1, static_cast<int>(std::ceil(distance / max_step_length - 1e-9)));
}

StepPlan PlanSteps(const ZmpFootholdsConfig& config, const std::vector<int>& sequence,
                   const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  StepPlan plan;
  plan.n_cycles = sequence.empty() ? 0
                                   : StepCycles((goal - start).norm(), config.max_step_length,
                                                config.max_body_shift);
  for (int c = 0; c < plan.n_cycles; ++c) {
    plan.step_feet.insert(plan.step_feet.end(), sequence.begin(), sequence.end());
  }
  plan.phases.push_back({0.0, config.initial_stance_duration, -1});
  double t = config.initial_stance_duration;
  for (int foot : plan.step_feet) {
    plan.phases.push_back({t, config.step_duration, foot});
    t += config.step_duration;
  }
  plan.horizon = t;
  return plan;
}

double PlannedHorizon(const Problem& problem) {
  const ZmpFootholdsConfig& c = problem.zmp_footholds;
  const double distance =
      (problem.goal.base.pos.head<2>() - problem.initial.base.pos.head<2>()).norm();
  const int cycles = c.step_sequence.empty()
                         ? 0
                         : StepCycles(distance, c.max_step_length, c.max_body_shift);
  return c.initial_stance_duration +
         cycles * static_cast<double>(c.step_sequence.size()) * c.step_duration;
}

std::vector<int> ResolveStepSequence(const ZmpFootholdsConfig& config, const RobotModel& robot) {
  std::vector<int> seq;
  for (const auto& name : config.step_sequence) {
    int index = -1;
    for (int i = 0; i < robot.NumFeet(); ++i) {
      if (robot.feet[i].name == name) index = i;
    }
    if (index < 0) {
      throw std::invalid_argument("robot '" + robot.name + "' has no foot named '" + name + "'");
    }
    seq.push_back(index);
  }
  return seq;
}

}  // namespace towr
