#include "problem/problem.h"

#include <cmath>
#include <stdexcept>

#include "problem/did_you_mean.h"
#include "problem/input_error.h"

namespace towr {

const std::vector<std::pair<Formulation, std::string>>& FormulationNames() {
  static const std::vector<std::pair<Formulation, std::string>> kNames = {
      {Formulation::kSrbdPhase, "srbd_phase"},
      {Formulation::kZmpVertex, "zmp_vertex"},
      {Formulation::kZmpFootholds, "zmp_footholds"},
  };
  return kNames;
}

std::string FormulationName(Formulation f) {
  for (const auto& entry : FormulationNames()) {
    if (entry.first == f) return entry.second;
  }
  throw std::invalid_argument("FormulationName: unknown formulation " +
                              std::to_string(static_cast<int>(f)));
}

bool GoalState::IsFree(const std::string& coord) const {
  for (const auto& c : free) {
    if (EqualsIgnoreCase(c, coord)) return true;
  }
  return false;
}

void ResolveNominal(Problem& problem, const Terrain& terrain) {
  const RobotModel& robot = problem.robot;
  BaseState& initial = problem.initial.base;
  if (problem.initial.feet_nominal) {
    // Feet below their nominal base-frame xy, rotated by the initial yaw, on the terrain.
    const double yaw = initial.rpy.z();
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    problem.initial.feet.clear();
    for (const auto& foot : robot.feet) {
      const Eigen::Vector3d& n = foot.nominal_B;
      const double x = initial.pos.x() + c * n.x() - s * n.y();
      const double y = initial.pos.y() + s * n.x() + c * n.y();
      problem.initial.feet.emplace_back(x, y, terrain.Height(x, y));
    }
    problem.initial.feet_nominal = false;
  }
  for (BaseState* base : {&initial, &problem.goal.base}) {
    if (!base->z_nominal) continue;
    base->pos.z() = terrain.Height(base->pos.x(), base->pos.y()) + robot.NominalHeight();
    base->z_nominal = false;
  }
}

ContactSchedule ResolveSchedule(const Problem& problem) {
  const int n_feet = problem.robot.NumFeet();
  if (problem.gait.pattern == "explicit") {
    const std::string what = CheckSchedule(problem.gait.phases, n_feet, problem.duration);
    if (!what.empty()) throw InputError(problem.source_file, 0, 0, "gait.phases", what);
    return problem.gait.phases;
  }
  try {
    return MakeGait(problem.gait.pattern, n_feet, problem.gait.steps_per_foot,
                    problem.duration);
  } catch (const std::invalid_argument& e) {
    throw InputError(problem.source_file, 0, 0, "gait.pattern", e.what());
  }
}

std::string ResolveFallbackPattern(const Problem& problem) {
  const std::string& named = problem.gait.fallback_pattern;
  if (named == "none") return "";
  if (named != "auto") return named;
  const std::string& pattern = problem.gait.pattern;
  if (pattern == "explicit" || pattern == "stand") return "";
  const int n_feet = problem.robot.NumFeet();
  const std::string together = n_feet == 4 ? "bound" : n_feet == 2 ? "hop" : "";
  if (together.empty()) return "";
  return together == pattern ? "walk" : together;
}

}  // namespace towr
