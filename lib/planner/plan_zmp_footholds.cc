// Formulation zmp_footholds: simultaneous foothold and CoM optimization (thesis ch. 3).
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "formulations/zmp_footholds/zmp_footholds.h"
#include "planner/formulation_plans.h"
#include "problem/input_error.h"

namespace towr {

namespace {

[[noreturn]] void Reject(const Problem& p, const std::string& key, const std::string& what) {
  throw InputError(p.source_file, 0, 0, key, what);
}

std::string Vec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

void CheckZmpFootholds(const Problem& problem) {
  const std::string kWhy = " (zmp_footholds plans a level base at constant height, thesis ch. 3)";
  if (problem.terrain.type != TerrainType::kFlat) {
    Reject(problem, "terrain", "formulation zmp_footholds needs flat terrain, got '" +
                                   TerrainTypeName(problem.terrain.type) + "'");
  }
  try {
    ResolveStepSequence(problem.zmp_footholds, problem.robot);
  } catch (const std::invalid_argument& e) {
    Reject(problem, "zmp_footholds.step_sequence",
           std::string(e.what()) + "; set zmp_footholds.step_sequence to this robot's feet");
  }
  if (problem.robot.NumFeet() < 4) {
    Reject(problem, "robot", "formulation zmp_footholds needs at least 4 feet (3 in contact "
                             "while one steps), robot '" + problem.robot.name + "' has " +
                                 std::to_string(problem.robot.NumFeet()));
  }
  const struct {
    const BaseState* base;
    std::string key;
    bool goal;
  } states[] = {{&problem.initial.base, "initial.base", false},
                {&problem.goal.base, "goal.base", true}};
  for (const auto& s : states) {
    for (int a = 0; a < 3; ++a) {
      static const char* const kAngles[] = {"roll", "pitch", "yaw"};
      if (s.base->rpy[a] != 0.0 && !(s.goal && problem.goal.IsFree(kAngles[a]))) {
        Reject(problem, s.key + ".rpy", "must be [0, 0, 0]" + kWhy + ", got " + Vec(s.base->rpy));
      }
    }
    if (s.base->ang_vel != Eigen::Vector3d::Zero()) {
      Reject(problem, s.key + ".ang_vel", "must be [0, 0, 0]" + kWhy + ", got " +
                                             Vec(s.base->ang_vel));
    }
    if (s.base->lin_vel.z() != 0.0) {
      Reject(problem, s.key + ".lin_vel", "z must be 0" + kWhy + ", got " + Vec(s.base->lin_vel));
    }
  }
  // Heights: base z nominal or ground + walking height; explicit feet on the ground.
  Problem p = problem;
  const std::unique_ptr<Terrain> terrain = MakeTerrain(p.terrain);
  const double ground = terrain->Height(0, 0);
  ResolveZmpFootholds(p, ground);
  for (const auto& s : states) {
    const BaseState& b = *s.base;
    if (b.z_nominal || (s.goal && problem.goal.IsFree("z"))) continue;
    if (std::abs(b.pos.z() - (ground + p.zmp_footholds.walking_height)) > 1e-6) {
      Reject(problem, s.key + ".pos",
             "z must be 'nominal' or the ground height + zmp_footholds.walking_height = " +
                 std::to_string(ground + p.zmp_footholds.walking_height) + kWhy + ", got " +
                 Vec(b.pos));
    }
  }
  if (!problem.initial.feet_nominal) {
    for (int i = 0; i < problem.robot.NumFeet(); ++i) {
      if (std::abs(problem.initial.feet[i].z() - ground) > 1e-6) {
        Reject(problem, "initial.feet." + problem.robot.feet[i].name,
               "z must be on the ground (" + std::to_string(ground) + ") for zmp_footholds, got " +
                   Vec(problem.initial.feet[i]));
      }
    }
  }
  ResolveNominal(p, *terrain);
  try {
    const ZmpFootholdsFormulation f(p, ground);
  } catch (const std::invalid_argument& e) {
    Reject(problem, "initial.feet", e.what());
  }
}

PlanResult PlanZmpFootholds(const Problem& input, const ProgressCallback& progress) {
  CheckZmpFootholds(input);
  PlanResult result;
  result.problem = input;
  Problem& p = result.problem;
  const std::unique_ptr<Terrain> terrain = MakeTerrain(p.terrain);
  const double ground = terrain->Height(0, 0);
  ResolveZmpFootholds(p, ground);
  ResolveNominal(p, *terrain);
  ZmpFootholdsFormulation formulation(p, ground);
  // The horizon is the phase planner's: T = T0 + n T_step (the task's duration is replaced).
  p.duration = formulation.model().plan.horizon;

  result.solver = SolveTask(formulation.nlp(), SolverOptionsFor(p), progress, p, "",
                            result.summary.solves);
  FinishPlan(result, formulation.nlp(), *terrain,
             [&](const Eigen::VectorXd& x, double dt) { return formulation.Sample(x, dt); });
  return result;
}

}  // namespace towr
