// The goal check before a solve (problem/goal_reach.h): goals at which the feet cannot stand
// inside their boxes are refused, every other goal is left to the solver.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "problem/goal_reach.h"
#include "planner/planner.h"
#include "problem/input_error.h"
#include "problem/problem_loader.h"
#include "test_problems.h"

namespace towr {
namespace {

const std::string kRoot = TOWR_SOURCE_DIR;

GoalReach Check(const Problem& loaded) {
  Problem p = loaded;
  const auto terrain = MakeTerrain(p.terrain);
  ResolveNominal(p, *terrain);
  return CheckGoalReach(p, *terrain, ResolveSchedule(p));
}

/// The public ANYmal task on `terrain` with the goal moved to (x, y), base z nominal (set
/// after loading: the loader itself refuses an unreachable goal).
Problem Anymal(const std::string& terrain, double x, double y) {
  Problem p = LoadProblem(kRoot + "/problems/anymal_" + terrain + ".yaml");
  p.goal.base.pos.x() = x;
  p.goal.base.pos.y() = y;
  p.goal.base.z_nominal = true;
  return p;
}

TEST(GoalReach, SlopeGoalsWithTheFeetOnBothSidesOfAKinkAreRefused) {
  // Level base at x = 1.5: the hind feet stand before the 35 deg slope, the front feet on it,
  // and no base height reaches both (measured in the session-6 sweep: 0.27 m apart at best,
  // the box allows 0.2 m).
  const GoalReach r = Check(Anymal("slope", 1.5, 0.0));
  EXPECT_TRUE(r.checked);
  EXPECT_FALSE(r.reachable);
  for (const char* foot : {"LF", "RF", "LH", "RH"})
    EXPECT_NE(r.why.find(foot), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("goal.free"), std::string::npos) << r.why;
  EXPECT_FALSE(Check(Anymal("slope", 2.4, 0.2)).reachable);
  // Between the kinks the feet reach: left to the solver.
  EXPECT_TRUE(Check(Anymal("slope", 1.8, 0.0)).reachable);
  EXPECT_TRUE(Check(Anymal("slope", 2.1, -0.2)).reachable);
}

TEST(GoalReach, StairsGoalAcrossTheDropIsRefusedTheLimitIsNot) {
  // x = 2.4: hind feet on the 0.4 m tread, front feet beyond the drop on 0 m.
  EXPECT_FALSE(Check(Anymal("stairs", 2.4, 0.0)).reachable);
  // x = 1.5: hind feet on 0.2 m, front feet on 0.4 m, exactly what the box allows (the
  // session-6 sweep solved it).
  EXPECT_TRUE(Check(Anymal("stairs", 1.5, 0.0)).reachable);
  // The public problems all have reachable goals.
  for (const char* t : {"flat", "block", "stairs", "gap", "slope"}) {
    const Problem p = LoadProblem(kRoot + "/problems/anymal_" + std::string(t) + ".yaml");
    EXPECT_TRUE(Check(p).reachable) << t;
  }
}

TEST(GoalReach, GapFlanksCountAsGround) {
  // x = 1.5 puts both hind boxes over the gap; its steep flanks are still terrain a foot can
  // stand on, so the goal is not refused.
  const GoalReach r = Check(Anymal("gap", 1.5, 0.0));
  EXPECT_TRUE(r.checked);
  EXPECT_TRUE(r.reachable);
}

/// Monoped on flat ground: foot 0.58 m below the base, box +-0.2 m in z, +-0.25 m in x.
Problem Monoped(double z, double pitch) {
  Problem p = testing::TestProblem("monoped", TerrainType::kFlat, 2.0, 1.0, "hop", 3, false);
  p.goal.base.pos.z() = z;
  p.goal.base.rpy = Eigen::Vector3d(0, pitch, 0);
  p.goal.free.clear();
  return p;
}

TEST(GoalReach, FixedHeightsAgainstTheBoxAndItsRotation) {
  // Level: the foot reaches the ground for base z in [0.38, 0.78], widened by 1 cm.
  EXPECT_TRUE(Check(Monoped(0.58, 0)).reachable);
  EXPECT_TRUE(Check(Monoped(0.785, 0)).reachable);
  EXPECT_FALSE(Check(Monoped(0.80, 0)).reachable);
  EXPECT_FALSE(Check(Monoped(0.36, 0)).reachable);
  // Pitched by 0.3 rad the box's lowest corner is 0.25 sin 0.3 + 0.78 cos 0.3 = 0.819 m below
  // the base, its highest 0.38 cos 0.3 - 0.25 sin 0.3 = 0.289 m.
  const double lowest = 0.25 * std::sin(0.3) + 0.78 * std::cos(0.3);
  const double highest = 0.38 * std::cos(0.3) - 0.25 * std::sin(0.3);
  EXPECT_TRUE(Check(Monoped(lowest - 0.005, 0.3)).reachable);
  EXPECT_FALSE(Check(Monoped(lowest + 0.02, 0.3)).reachable);
  EXPECT_TRUE(Check(Monoped(highest + 0.005, 0.3)).reachable);
  EXPECT_FALSE(Check(Monoped(highest - 0.02, 0.3)).reachable);
  const GoalReach r = Check(Monoped(0.9, 0));
  EXPECT_NE(r.why.find("base z = 0.900"), std::string::npos) << r.why;
}

TEST(GoalReach, FreeOrientationOrPositionIsNotDecided) {
  Problem p = Anymal("slope", 1.5, 0.0);
  p.goal.free = {"z", "pitch"};
  EXPECT_FALSE(Check(p).checked);
  EXPECT_TRUE(Check(p).reachable);
  p.goal.free = {"x"};
  EXPECT_FALSE(Check(p).checked);
}

TEST(GoalReach, PlannerRefusesTheTaskAsBadInput) {
  const Problem p = Anymal("stairs", 2.4, 0.2);
  try {
    CheckPlannable(p);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "goal.base.pos");
    EXPECT_NE(e.message().find("cannot be solved"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CheckPlannable(Anymal("stairs", 2.1, 0.2)));
}

TEST(GoalReach, RefusalNamesWhereTheGoalWasGiven) {
  // The loader only notes where goal.base.pos was given (verify and render load results and
  // must accept any plan); CheckPlannable refuses with that location.
  const Problem p =
      LoadProblem(kRoot + "/problems/anymal_slope.yaml", {"goal.base.pos=[1.5,0,nominal]"});
  try {
    CheckPlannable(p);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "goal.base.pos");
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.message().find("LH [0.3"), std::string::npos) << e.what();
  }
  // Other formulations have other kinematic models: not checked here.
  Problem zmp = p;
  zmp.formulation = Formulation::kZmpVertex;
  zmp.terrain = DefaultTerrainConfig(TerrainType::kFlat);
  EXPECT_NO_THROW(CheckPlannable(zmp));
}

TEST(GoalReach, TheBaseRotationHasItsSign) {
  // On the slope at x = 1.5 the front feet stand 0.27 m above the hind feet: a base pitched
  // nose-up (negative pitch, Euler ZYX) along the slope reaches, nose-down does not.
  Problem p = Anymal("slope", 1.5, 0.0);
  p.goal.base.rpy = Eigen::Vector3d(0, -0.5, 0);
  EXPECT_TRUE(Check(p).reachable);
  p.goal.base.rpy = Eigen::Vector3d(0, 0.5, 0);
  EXPECT_FALSE(Check(p).reachable);
  // Turned by 90 deg the body stands across the kink at x = 1.5, its left and right feet
  // (0.29 m from the middle, not 0.34) on either side: the yaw must be used, and the task
  // differs from the level, straight one.
  p.goal.base.rpy = Eigen::Vector3d(0, 0, M_PI / 2);
  const GoalReach turned = Check(p);
  p.goal.base.rpy.setZero();
  EXPECT_NE(turned.why, Check(p).why);
}

TEST(GoalReach, OnlyFeetThatEndInStanceCount) {
  // Monoped whose goal base is 1.5 m above flat ground: the foot cannot reach the ground.
  Problem p = Monoped(1.5, 0);
  EXPECT_FALSE(Check(p).reachable);
  // Ending in a swing (phases stance, swing, stance, swing) it need not.
  p.gait.pattern = "explicit";
  p.gait.phases = {{true, {0.5, 0.3, 0.5, 0.7}}};
  EXPECT_TRUE(Check(p).reachable);
  // Starting in a swing, the same four phases end in stance again.
  p.gait.phases = {{false, {0.5, 0.3, 0.5, 0.7}}};
  EXPECT_FALSE(Check(p).reachable);
}

TEST(GoalReach, SteepFacesBetweenSamplesAndHugeBoxes) {
  // A monoped at its nominal pose with its foot on a chimney wall of slope 100: between two
  // samples the wall spans 0.5 m of height; the cell between them stands for all of it.
  Problem p = Monoped(0.58, 0);
  p.terrain = DefaultTerrainConfig(TerrainType::kChimney);
  p.terrain.slope = 100;
  const auto wall = MakeTerrain(p.terrain);
  // Find the wall's foot along y at x = 1 and put the foot (and the base above it) there.
  double y = 0;
  while (wall->Height(1.0, y) < 0.25 && y < 5) y += 1e-4;
  p.goal.base.pos = Eigen::Vector3d(1.0, y, wall->Height(1.0, y) + 0.58);
  EXPECT_TRUE(Check(p).reachable) << Check(p).why;
  // A box of 1e7 m (range of motion switched off) on a rotated base: not refused (the sample
  // count is clamped before it is cast).
  Problem huge = Anymal("stairs", 2.4, 0.0);
  for (auto& f : huge.robot.feet) f.range_of_motion = Eigen::Vector3d::Constant(1e7);
  huge.goal.base.rpy = Eigen::Vector3d(0, 0.2, 0.7);
  EXPECT_TRUE(Check(huge).reachable) << Check(huge).why;
}

}  // namespace
}  // namespace towr
