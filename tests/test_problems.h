#pragma once
// Small programmatic problems for unit tests (no YAML involved).
#include <string>

#include "gait/gait.h"
#include "problem/problem.h"
#include "terrain/terrain.h"

namespace towr::testing {

/// A robot with the numbers of a public preset ("monoped", "biped", "hyq"), built in code.
inline RobotModel TestRobot(const std::string& name) {
  RobotModel r;
  r.name = name;
  auto inertia = [](double xx, double yy, double zz, double xy, double xz, double yz) {
    Eigen::Matrix3d I;
    I << xx, -xy, -xz, -xy, yy, -yz, -xz, -yz, zz;
    return I;
  };
  if (name == "monoped") {
    r.mass = 20;
    r.inertia_B = inertia(1.2, 5.5, 6.0, 0.0, -0.2, -0.01);
    r.feet = {{"F", {0, 0, -0.58}, {0.25, 0.15, 0.2}}};
  } else if (name == "biped") {
    r.mass = 20;
    r.inertia_B = inertia(1.209, 5.583, 6.056, 0.005, -0.190, -0.012);
    r.feet = {{"L", {0, 0.2, -0.65}, {0.25, 0.15, 0.15}}, {"R", {0, -0.2, -0.65}, {0.25, 0.15, 0.15}}};
  } else {
    r.mass = 83;
    r.inertia_B = inertia(4.26, 8.97, 9.88, -0.0063, 0.193, 0.0126);
    const Eigen::Vector3d b(0.25, 0.2, 0.1);
    r.feet = {{"LF", {0.31, 0.29, -0.58}, b}, {"RF", {0.31, -0.29, -0.58}, b},
              {"LH", {-0.31, 0.29, -0.58}, b}, {"RH", {-0.31, -0.29, -0.58}, b}};
  }
  return r;
}

/// A resolved problem: robot walks from x = 0 to goal_x on the given terrain.
inline Problem TestProblem(const std::string& robot, TerrainType terrain, double duration,
                           double goal_x, const std::string& pattern, int steps,
                           bool optimize_timing) {
  Problem p;
  p.name = "test";
  p.robot = TestRobot(robot);
  p.terrain = DefaultTerrainConfig(terrain);
  p.duration = duration;
  p.goal.base.pos = Eigen::Vector3d(goal_x, 0, 0);
  p.gait.pattern = pattern;
  p.gait.steps_per_foot = steps;
  p.gait.optimize_timing = optimize_timing;
  p.gait.phases = MakeGait(pattern, p.robot.NumFeet(), steps, duration);
  // Resolve "nominal" by hand (the loader's ResolveNominal does the same).
  auto t = MakeTerrain(p.terrain);
  const double h0 = p.robot.NominalHeight();
  p.initial.base.pos.z() = t->Height(0, 0) + h0;
  p.initial.base.z_nominal = false;
  p.goal.base.pos.z() = t->Height(goal_x, 0) + h0;
  p.goal.base.z_nominal = false;
  p.initial.feet_nominal = false;
  for (const auto& f : p.robot.feet) {
    Eigen::Vector3d q(f.nominal_B.x(), f.nominal_B.y(), 0);
    q.z() = t->Height(q.x(), q.y());
    p.initial.feet.push_back(q);
  }
  return p;
}

}  // namespace towr::testing
