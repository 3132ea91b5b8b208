// Problem YAML loader: presets, defaults, robot/terrain sources, --set, round trip, and the
// location (file, line, column, key path) of every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "problem/did_you_mean.h"
#include "problem/input_error.h"
#include "problem/problem.h"
#include "problem/problem_loader.h"
#include "terrain/terrain.h"

#ifndef TOWR_SOURCE_DIR
#error "TOWR_SOURCE_DIR must point at the repository (set by tests/CMakeLists.txt)"
#endif

namespace towr {
namespace {

const std::string kDataDir = std::string(TOWR_SOURCE_DIR) + "/tests/data";

Problem Load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return LoadProblemFromString(yaml, "test.yaml", kDataDir, overrides);
}

std::vector<std::string> FootNamesOf(const RobotModel& robot) {
  std::vector<std::string> names;
  for (const auto& f : robot.feet) names.push_back(f.name);
  return names;
}

// ---------------------------------------------------------------------------------------------
// Presets.

TEST(RobotPresets, NamesAreTheFourShippedRobots) {
  EXPECT_EQ(RobotPresetNames(), (std::vector<std::string>{"anymal", "biped", "hyq", "monoped"}));
}

struct PresetCase {
  std::string name;
  double mass;
  std::vector<std::string> feet;
  double nominal_height;
  Eigen::Vector3d range;
  double ixx, iyy, izz, ixy, ixz, iyz;  // towr-facts.md
};

class RobotPresetTest : public ::testing::TestWithParam<PresetCase> {};

TEST_P(RobotPresetTest, LoadsWithTowrValues) {
  const PresetCase& c = GetParam();
  const RobotModel robot = LoadRobotPreset(c.name);
  EXPECT_EQ(robot.name, c.name);
  EXPECT_DOUBLE_EQ(robot.mass, c.mass);
  EXPECT_EQ(FootNamesOf(robot), c.feet);
  EXPECT_NEAR(robot.NominalHeight(), c.nominal_height, 1e-12);
  for (const auto& f : robot.feet) EXPECT_TRUE(f.range_of_motion.isApprox(c.range));
  const Eigen::Matrix3d& I = robot.inertia_B;
  EXPECT_DOUBLE_EQ(I(0, 0), c.ixx);
  EXPECT_DOUBLE_EQ(I(1, 1), c.iyy);
  EXPECT_DOUBLE_EQ(I(2, 2), c.izz);
  EXPECT_DOUBLE_EQ(I(0, 1), -c.ixy);
  EXPECT_DOUBLE_EQ(I(0, 2), -c.ixz);
  EXPECT_DOUBLE_EQ(I(1, 2), -c.iyz);
  EXPECT_EQ(I, I.transpose());
  EXPECT_DOUBLE_EQ(robot.max_normal_force, 1000.0);
  ASSERT_EQ(robot.foot_vertices.size(), 1u);
  EXPECT_EQ(robot.foot_vertices[0], Eigen::Vector2d::Zero());
  EXPECT_EQ(robot.visual.mesh, "builtin:" + std::string(c.name) + ".obj");  // renderer body
  // The legs can reach the nominal stance (renderer IK).
  EXPECT_GT(robot.visual.leg_lengths.sum(), c.nominal_height);
}

INSTANTIATE_TEST_SUITE_P(
    AllPresets, RobotPresetTest,
    ::testing::Values(
        PresetCase{"monoped", 20, {"F"}, 0.58, {0.25, 0.15, 0.2}, 1.2, 5.5, 6.0, 0.0, -0.2, -0.01},
        PresetCase{"biped", 20, {"L", "R"}, 0.65, {0.25, 0.15, 0.15}, 1.209, 5.583, 6.056, 0.005,
                   -0.190, -0.012},
        PresetCase{"hyq", 83, {"LF", "RF", "LH", "RH"}, 0.58, {0.25, 0.20, 0.10}, 4.26, 8.97,
                   9.88, -0.0063, 0.193, 0.0126},
        PresetCase{"anymal", 29.5, {"LF", "RF", "LH", "RH"}, 0.42, {0.15, 0.10, 0.10}, 0.946438,
                   1.94478, 2.01835, 0.000938112, -0.00595386, -0.00146328}),
    [](const ::testing::TestParamInfo<PresetCase>& info) { return info.param.name; });

TEST(RobotPresets, NameIsCaseInsensitiveAndUnknownNamesAreListed) {
  EXPECT_EQ(LoadRobotPreset("ANYmal").name, "anymal");
  try {
    LoadRobotPreset("hqy");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("did you mean 'hyq'?"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("anymal, biped, hyq, monoped"), std::string::npos) << e.what();
  }
}

TEST(RobotPresets, ProblemCanNameEachPreset) {
  for (const auto& name : RobotPresetNames()) {
    const Problem p = Load("robot: " + name + "\ngait: {pattern: stand}\n");
    EXPECT_EQ(p.robot.name, name);
  }
}

// ---------------------------------------------------------------------------------------------
// Defaults.

TEST(ProblemDefaults, EveryKeyHasItsDocumentedDefault) {
  const Problem p = LoadProblemFromString("robot: anymal\n", "problems/my_task.yaml", "");
  const Problem d;  // header member initializers
  EXPECT_EQ(p.name, "my_task");
  EXPECT_EQ(p.source_file, "problems/my_task.yaml");
  EXPECT_EQ(p.formulation, Formulation::kSrbdPhase);
  EXPECT_EQ(p.terrain.type, TerrainType::kFlat);
  EXPECT_DOUBLE_EQ(p.terrain.friction, 0.5);
  EXPECT_DOUBLE_EQ(p.duration, 2.0);
  EXPECT_TRUE(p.initial.base.z_nominal);
  EXPECT_EQ(p.initial.base.pos, Eigen::Vector3d::Zero());
  EXPECT_TRUE(p.initial.feet_nominal);
  EXPECT_TRUE(p.goal.base.z_nominal);
  EXPECT_EQ(p.goal.free, std::vector<std::string>{"z"});
  EXPECT_EQ(p.gait.pattern, "walk");
  EXPECT_EQ(p.gait.steps_per_foot, 3);
  EXPECT_FALSE(p.gait.optimize_timing);
  EXPECT_EQ(p.gait.phase_duration_bounds, Eigen::Vector2d(0.1, 2.0));
  EXPECT_EQ(p.gait.switch_time_window, 0.5);
  // Discretization defaults are tuned by the formulation engineers: compare with the header.
  EXPECT_DOUBLE_EQ(p.discretization.base_poly_duration, d.discretization.base_poly_duration);
  EXPECT_DOUBLE_EQ(p.discretization.dt_dynamics, d.discretization.dt_dynamics);
  EXPECT_DOUBLE_EQ(p.discretization.dt_range_of_motion, d.discretization.dt_range_of_motion);
  EXPECT_EQ(p.discretization.polys_per_swing, 2);
  EXPECT_EQ(p.discretization.polys_per_stance_force, 3);
  EXPECT_EQ(p.solver.max_iter, 3000);
  EXPECT_DOUBLE_EQ(p.solver.max_cpu_time, 60.0);
  EXPECT_DOUBLE_EQ(p.solver.tol, 1e-4);
  EXPECT_EQ(p.solver.hessian, "limited-memory");
  EXPECT_EQ(p.solver.linear_solver, "mumps");
  EXPECT_EQ(p.solver.print_level, 0);
  EXPECT_DOUBLE_EQ(p.output.sample_dt, 0.01);
  EXPECT_TRUE(p.output.render.frames);
  EXPECT_TRUE(p.output.render.video);
  EXPECT_DOUBLE_EQ(p.output.render.fps, 30.0);
  EXPECT_EQ(p.output.render.width, 960);
  EXPECT_EQ(p.output.render.height, 540);
}

TEST(ProblemDefaults, VerifyLimitsAndSwingClearance) {
  Problem p = Load("robot: biped\n");
  EXPECT_EQ(p.verify.lin_residual_rms, 2.0);
  EXPECT_EQ(p.verify.ang_residual_rms, 3.0);
  EXPECT_EQ(p.verify.penetration, 0.02);
  EXPECT_EQ(p.verify.range_of_motion, 0.05);
  EXPECT_EQ(p.swing_clearance.mode, SwingClearanceConfig::Mode::kOn);
  EXPECT_EQ(p.swing_clearance.height, 0.0);
  EXPECT_EQ(p.swing_clearance.samples, 5);
  p = Load("robot: biped\nverify: {penetration: 0.01, range_of_motion: 0.05}\n"
           "swing_clearance: {enabled: auto, height: 0.02, samples: 5}\n");
  EXPECT_EQ(p.verify.penetration, 0.01);
  EXPECT_EQ(p.verify.range_of_motion, 0.05);
  EXPECT_EQ(p.swing_clearance.mode, SwingClearanceConfig::Mode::kAuto);
  EXPECT_EQ(p.swing_clearance.height, 0.02);
  EXPECT_EQ(p.swing_clearance.samples, 5);
  p = Load("robot: biped\nswing_clearance: {enabled: false}\nverify: {range_of_motion: null}\n");
  EXPECT_EQ(p.swing_clearance.mode, SwingClearanceConfig::Mode::kOff);
  EXPECT_TRUE(std::isinf(p.verify.range_of_motion));
}

TEST(ProblemDefaults, EmptyDocumentIsAnymalOnFlatGround) {
  const Problem p = Load("# nothing but a comment\n");
  EXPECT_EQ(p.robot.name, "anymal");
  EXPECT_EQ(p.name, "test");
  EXPECT_EQ(p.terrain.type, TerrainType::kFlat);
}

TEST(ProblemDefaults, MonopedDefaultsToHop) {
  EXPECT_EQ(Load("robot: monoped\n").gait.pattern, "hop");
}

TEST(ProblemDefaults, FallbackPatternMovesFeetTogether) {
  auto fallback = [](const std::string& yaml) { return ResolveFallbackPattern(Load(yaml)); };
  // "auto" (the default, kept as written): a pattern that moves feet together, which the
  // optimized timing of a walk cannot produce.
  EXPECT_EQ(Load("robot: anymal\n").gait.fallback_pattern, "auto");
  EXPECT_EQ(fallback("robot: anymal\n"), "bound");
  EXPECT_EQ(fallback("robot: hyq\ngait: {pattern: trot}\n"), "bound");
  EXPECT_EQ(fallback("robot: anymal\ngait: {pattern: bound}\n"), "walk");
  EXPECT_EQ(fallback("robot: biped\n"), "hop");
  EXPECT_EQ(fallback("robot: biped\ngait: {pattern: hop}\n"), "walk");
  EXPECT_EQ(fallback("robot: biped\ngait: {pattern: run}\n"), "hop");
  EXPECT_EQ(fallback("robot: monoped\n"), "");
  EXPECT_EQ(fallback("robot: anymal\ngait: {pattern: stand}\n"), "");
  EXPECT_EQ(fallback("robot: anymal\ngait: {fallback_pattern: AUTO}\n"), "bound");
  // Named, or switched off.
  EXPECT_EQ(Load("robot: anymal\ngait: {fallback_pattern: Pace}\n").gait.fallback_pattern,
            "pace");
  EXPECT_EQ(fallback("robot: anymal\ngait: {fallback_pattern: Pace}\n"), "pace");
  EXPECT_EQ(Load("robot: biped\ngait: {fallback_pattern: NONE}\n").gait.fallback_pattern,
            "none");
  EXPECT_EQ(fallback("robot: biped\ngait: {fallback_pattern: none}\n"), "");
  // Explicit phases: none unless one is named.
  const std::string phases =
      "robot: biped\nduration: 2\ngait:\n  phases:\n    L: {durations: [1.0, 0.2, 0.8]}\n"
      "    R: {durations: [2.0]}\n";
  EXPECT_EQ(fallback(phases), "");
  EXPECT_EQ(fallback(phases + "  fallback_pattern: auto\n"), "");
  EXPECT_EQ(fallback(phases + "  fallback_pattern: run\n"), "run");
}

TEST(ProblemDefaults, EmptyMappingsMeanDefaults) {
  const Problem p = Load("initial:\ngoal:\ngait:\nsolver:\noutput: {render: }\n");
  EXPECT_EQ(p.gait.pattern, "walk");
  EXPECT_EQ(p.output.render.width, 960);
}

TEST(ProblemValues, SpecExampleLoads) {
  const Problem p = Load(R"(
name: gap_biped
formulation: srbd_phase
robot: biped
terrain: gap
duration: 4.4
initial:
  base: {pos: [0, 0, nominal], rpy: [0, 0, 0], lin_vel: [0, 0, 0], ang_vel: [0, 0, 0]}
  feet: nominal
goal:
  base: {pos: [3.7, 0, nominal], rpy: [0, 0, 0]}
  free: [z]
gait:
  pattern: walk
  steps_per_foot: 5
  optimize_timing: true
  phase_duration_bounds: [0.1, 2.0]
discretization: {base_poly_duration: 0.1, dt_dynamics: 0.1, dt_range_of_motion: 0.05,
                 polys_per_swing: 2, polys_per_stance_force: 3}
solver: {max_iter: 3000, max_cpu_time: 60, tol: 1.0e-4, hessian: limited-memory,
         linear_solver: mumps, print_level: 0}
output: {sample_dt: 0.01, render: {frames: true, video: true, fps: 30, width: 960, height: 540}}
)");
  EXPECT_EQ(p.name, "gap_biped");
  EXPECT_EQ(p.robot.NumFeet(), 2);
  EXPECT_EQ(p.terrain.type, TerrainType::kGap);
  EXPECT_DOUBLE_EQ(p.terrain.width, 0.5);
  EXPECT_DOUBLE_EQ(p.duration, 4.4);
  EXPECT_DOUBLE_EQ(p.goal.base.pos.x(), 3.7);
  EXPECT_TRUE(p.goal.base.z_nominal);
  EXPECT_EQ(p.gait.steps_per_foot, 5);
  EXPECT_TRUE(p.gait.optimize_timing);
}

TEST(ProblemValues, EnumsAreCaseInsensitive) {
  const Problem p = Load(
      "formulation: ZMP_Vertex\nterrain: {type: Stairs}\ngait: {pattern: TROT}\n"
      "solver: {hessian: Exact, linear_solver: MUMPS}\ngoal: {free: [Z, Yaw]}\n");
  EXPECT_EQ(p.formulation, Formulation::kZmpVertex);
  EXPECT_EQ(p.terrain.type, TerrainType::kStairs);
  EXPECT_EQ(p.gait.pattern, "trot");
  EXPECT_EQ(p.solver.hessian, "exact");
  EXPECT_EQ(p.solver.linear_solver, "mumps");
  EXPECT_EQ(p.goal.free, (std::vector<std::string>{"z", "yaw"}));
  EXPECT_TRUE(p.goal.IsFree("yaw"));
  EXPECT_FALSE(p.goal.IsFree("x"));
}

TEST(ProblemValues, NumericZAndExplicitFeet) {
  const Problem p = Load(
      "robot: biped\ninitial:\n  base: {pos: [0.1, 0.2, 0.7]}\n"
      "  feet: {R: [0, -0.2, 0], L: [0, 0.2, 0.05]}\n"
      "goal: {base: {pos: [1, 0, 0.65], lin_vel: [0.1, 0, 0]}, free: []}\n");
  EXPECT_FALSE(p.initial.base.z_nominal);
  EXPECT_DOUBLE_EQ(p.initial.base.pos.z(), 0.7);
  EXPECT_FALSE(p.initial.feet_nominal);
  ASSERT_EQ(p.initial.feet.size(), 2u);
  EXPECT_EQ(p.initial.feet[0], Eigen::Vector3d(0, 0.2, 0.05));  // robot order: L, R
  EXPECT_EQ(p.initial.feet[1], Eigen::Vector3d(0, -0.2, 0));
  EXPECT_FALSE(p.goal.base.z_nominal);
  EXPECT_DOUBLE_EQ(p.goal.base.lin_vel.x(), 0.1);
  EXPECT_TRUE(p.goal.free.empty());

  const Problem q = Load("robot: biped\ninitial: {feet: [[0, 0.2, 0], [0, -0.2, 0]]}\n");
  EXPECT_FALSE(q.initial.feet_nominal);
  EXPECT_EQ(q.initial.feet[1], Eigen::Vector3d(0, -0.2, 0));
}

// ---------------------------------------------------------------------------------------------
// Robot and terrain sources.

TEST(RobotSource, InlineMappingWithAnyNumberOfFeet) {
  const Problem p = Load(R"(
robot:
  name: hexapod
  mass: 3
  inertia: [[0.1, 0, 0], [0, 0.2, 0], [0, 0, 0.25]]
  feet:
    - {name: L1, nominal: [0.2, 0.15, -0.2]}
    - {name: L2, nominal: [0.0, 0.15, -0.2]}
    - {name: L3, nominal: [-0.2, 0.15, -0.2], range_of_motion: [0.05, 0.05, 0.05]}
    - {name: R1, nominal: [0.2, -0.15, -0.2]}
    - {name: R2, nominal: [0.0, -0.15, -0.2]}
    - {name: R3, nominal: [-0.2, -0.15, -0.2]}
  range_of_motion: [0.1, 0.08, 0.08]
duration: 1
gait:
  phases:
    L1: {durations: [1]}
    L2: {durations: [0.3, 0.4, 0.3]}
    L3: {durations: [1]}
    R1: {durations: [1]}
    R2: {contact_at_start: false, durations: [0.5, 0.5]}
    R3: {durations: [1]}
)");
  EXPECT_EQ(p.robot.name, "hexapod");
  EXPECT_EQ(p.robot.NumFeet(), 6);
  EXPECT_EQ(p.robot.feet[2].range_of_motion, Eigen::Vector3d(0.05, 0.05, 0.05));
  EXPECT_EQ(p.robot.feet[3].range_of_motion, Eigen::Vector3d(0.1, 0.08, 0.08));
  EXPECT_DOUBLE_EQ(p.robot.max_normal_force, 1000.0);
  EXPECT_EQ(p.gait.pattern, "explicit");
  ASSERT_EQ(p.gait.phases.size(), 6u);
  EXPECT_FALSE(p.gait.phases[4].contact_at_start);
  EXPECT_EQ(p.gait.phases[1].durations, (std::vector<double>{0.3, 0.4, 0.3}));
  const ContactSchedule schedule = ResolveSchedule(p);
  EXPECT_EQ(schedule.size(), 6u);
}

TEST(RobotSource, PathRelativeToTheProblemFile) {
  const Problem p = LoadProblem(kDataDir + "/problem_with_files.yaml");
  EXPECT_EQ(p.name, "problem_with_files");
  EXPECT_EQ(p.robot.name, "tripod_robot");  // file stem
  EXPECT_DOUBLE_EQ(p.robot.mass, 12.5);
  EXPECT_EQ(p.robot.inertia_B, Eigen::Vector3d(0.3, 0.5, 0.6).asDiagonal().toDenseMatrix());
  EXPECT_EQ(FootNamesOf(p.robot), (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(p.robot.feet[1].range_of_motion, Eigen::Vector3d(0.1, 0.1, 0.05));
  EXPECT_EQ(p.robot.feet[2].range_of_motion, Eigen::Vector3d(0.2, 0.15, 0.1));
  EXPECT_EQ(p.robot.foot_vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(p.robot.max_normal_force, 500);
  EXPECT_EQ(p.terrain.type, TerrainType::kBlock);
  EXPECT_DOUBLE_EQ(p.terrain.height, 0.2);
  EXPECT_DOUBLE_EQ(p.terrain.friction, 0.7);
  EXPECT_EQ(p.gait.pattern, "explicit");
}

TEST(TerrainSource, PresetsUseTheDefaultParameters) {
  for (const auto& entry : TerrainTypeNames()) {
    if (entry.first == TerrainType::kHeightmap) continue;
    const Problem p = Load("terrain: " + entry.second + "\n");
    const TerrainConfig d = DefaultTerrainConfig(entry.first);
    EXPECT_EQ(p.terrain.type, entry.first);
    EXPECT_EQ(p.terrain.start, d.start) << entry.second;
    EXPECT_EQ(p.terrain.height, d.height) << entry.second;
    EXPECT_EQ(p.terrain.friction, 0.5);
  }
}

TEST(TerrainSource, InlineMappingKeepsTheOtherDefaults) {
  const Problem p = Load("terrain: {type: stairs, step_heights: [0.1, 0.2, 0.3], friction: 0.9}\n");
  EXPECT_EQ(p.terrain.step_heights, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_DOUBLE_EQ(p.terrain.step_width, 0.4);
  EXPECT_DOUBLE_EQ(p.terrain.friction, 0.9);
}

TEST(TerrainSource, HeightmapFileIsResolvedAgainstTheYamlThatNamesIt) {
  namespace fs = std::filesystem;
  const std::string csv = fs::absolute(kDataDir + "/heightmap_small.csv").lexically_normal();
  const Problem a = Load("terrain: heightmap_terrain.yaml\n");
  EXPECT_EQ(a.terrain.type, TerrainType::kHeightmap);
  EXPECT_EQ(a.terrain.file, csv);
  EXPECT_EQ(a.terrain.origin, Eigen::Vector2d(-0.5, -0.5));
  EXPECT_DOUBLE_EQ(a.terrain.resolution, 0.25);
  EXPECT_DOUBLE_EQ(a.terrain.z_scale, 2.0);

  const Problem b = LoadProblemFromString(
      "terrain: {type: heightmap, file: data/heightmap_small.csv, resolution: 0.1}\n",
      "inline.yaml", std::string(TOWR_SOURCE_DIR) + "/tests");
  EXPECT_EQ(b.terrain.file, csv);

  const Problem c = Load("terrain: heightmap_small.csv\n");
  EXPECT_EQ(c.terrain.type, TerrainType::kHeightmap);
  EXPECT_EQ(c.terrain.file, csv);
}

// ---------------------------------------------------------------------------------------------
// --set overrides.

TEST(Overrides, SetValuesBeforeValidation) {
  const Problem p = Load("robot: anymal\ngait: {optimize_timing: true}\n",
                         {"goal.base.pos=[2,0,0]", "gait.optimize_timing=false", "robot=hyq",
                          "solver.tol=1e-6", "terrain={type: gap, width: 0.3}"});
  EXPECT_EQ(p.goal.base.pos, Eigen::Vector3d(2, 0, 0));
  EXPECT_FALSE(p.goal.base.z_nominal);
  EXPECT_FALSE(p.gait.optimize_timing);
  EXPECT_EQ(p.robot.name, "hyq");
  EXPECT_DOUBLE_EQ(p.solver.tol, 1e-6);
  EXPECT_EQ(p.terrain.type, TerrainType::kGap);
  EXPECT_DOUBLE_EQ(p.terrain.width, 0.3);
}

TEST(Overrides, LaterOverridesWin) {
  EXPECT_DOUBLE_EQ(Load("duration: 3\n", {"duration=4", "duration=5"}).duration, 5.0);
}

TEST(Overrides, EditInsidePresetRobotAndTerrain) {
  const Problem p = Load("robot: biped\nterrain: gap\n",
                         {"robot.mass=25", "terrain.friction=0.8", "robot.feet[1].name=RR"});
  EXPECT_EQ(p.robot.name, "biped");
  EXPECT_DOUBLE_EQ(p.robot.mass, 25);
  EXPECT_EQ(p.robot.feet[1].name, "RR");
  EXPECT_DOUBLE_EQ(p.robot.inertia_B(1, 1), 5.583);  // rest of the preset kept
  EXPECT_EQ(p.terrain.type, TerrainType::kGap);
  EXPECT_DOUBLE_EQ(p.terrain.depth, 1.5);
  EXPECT_DOUBLE_EQ(p.terrain.friction, 0.8);
  // Absent robot: the default preset is expanded.
  EXPECT_DOUBLE_EQ(Load("", {"robot.mass=31"}).robot.mass, 31);
}

TEST(Overrides, ListElements) {
  const Problem p = Load(
      "robot: biped\nduration: 1\ngait:\n  phases:\n    L: {durations: [0.5, 0.2, 0.3]}\n"
      "    R: {durations: [1.0]}\n",
      {"gait.phases.L.durations[1]=0.1", "gait.phases.L.durations[2]=0.4",
       "goal.base.pos=[1, 0, nominal]"});
  EXPECT_EQ(p.gait.phases[0].durations, (std::vector<double>{0.5, 0.1, 0.4}));
  EXPECT_TRUE(p.goal.base.z_nominal);
  // Appending, also to an absent list.
  EXPECT_EQ(Load("goal: {free: [z]}\n", {"goal.free[1]=yaw"}).goal.free,
            (std::vector<std::string>{"z", "yaw"}));
  EXPECT_EQ(Load("goal: {}\n", {"goal.free[0]=x"}).goal.free, std::vector<std::string>{"x"});
}

// ---------------------------------------------------------------------------------------------
// Resolving nominal values and the schedule.

TEST(ResolveNominal, FeetUnderNominalRotatedByYawAndBaseAboveTerrain) {
  Problem p = Load(
      "robot: anymal\nterrain: {type: flat, height: 0.3}\n"
      "initial: {base: {pos: [1, 2, nominal], rpy: [0, 0, 1.5707963267948966]}}\n"
      "goal: {base: {pos: [3, 0, nominal]}}\n");
  const auto terrain = MakeTerrain(p.terrain);
  ResolveNominal(p, *terrain);
  EXPECT_FALSE(p.initial.base.z_nominal);
  EXPECT_NEAR(p.initial.base.pos.z(), 0.3 + 0.42, 1e-12);
  EXPECT_NEAR(p.goal.base.pos.z(), 0.3 + 0.42, 1e-12);
  ASSERT_FALSE(p.initial.feet_nominal);
  ASSERT_EQ(p.initial.feet.size(), 4u);
  // LF nominal (0.34, 0.19) rotated by +90 deg: (-0.19, 0.34).
  EXPECT_NEAR(p.initial.feet[0].x(), 1 - 0.19, 1e-12);
  EXPECT_NEAR(p.initial.feet[0].y(), 2 + 0.34, 1e-12);
  EXPECT_NEAR(p.initial.feet[0].z(), 0.3, 1e-12);

  const Problem once = p;
  ResolveNominal(p, *terrain);  // idempotent
  EXPECT_EQ(p.initial.feet, once.initial.feet);
  EXPECT_EQ(p.initial.base.pos, once.initial.base.pos);
}

TEST(ResolveNominal, UsesTheTerrainHeightUnderTheBase) {
  Problem p = Load("robot: biped\nterrain: block\ngoal: {base: {pos: [2, 0, nominal]}}\n");
  const auto terrain = MakeTerrain(p.terrain);
  ResolveNominal(p, *terrain);
  EXPECT_NEAR(p.goal.base.pos.z(), terrain->Height(2, 0) + 0.65, 1e-12);
  EXPECT_NEAR(p.initial.base.pos.z(), 0.65, 1e-12);
}

TEST(ResolveSchedule, NamedPatternCoversTheHorizon) {
  const Problem p = Load("robot: hyq\nduration: 3\ngait: {pattern: trot, steps_per_foot: 4}\n");
  const ContactSchedule s = ResolveSchedule(p);
  ASSERT_EQ(s.size(), 4u);
  for (const auto& foot : s) {
    double sum = 0;
    for (double d : foot.durations) sum += d;
    EXPECT_NEAR(sum, 3.0, 1e-9);
  }
}

TEST(ResolveSchedule, BadProgrammaticProblemGivesInputError) {
  Problem p = Load("robot: biped\n");
  p.gait.pattern = "gallop";  // quadruped only
  EXPECT_THROW(ResolveSchedule(p), InputError);
  p.gait.pattern = "explicit";
  p.gait.phases = {FootPhases{true, {1.0}}};  // one foot, sum 1 != 2
  try {
    ResolveSchedule(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "gait.phases");
  }
}

// ---------------------------------------------------------------------------------------------
// Round trip: ProblemToYaml -> LoadProblemFromString reproduces the problem.

void ExpectSameProblem(const Problem& a, const Problem& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.formulation, b.formulation);
  const RobotModel& ra = a.robot;
  const RobotModel& rb = b.robot;
  EXPECT_EQ(ra.name, rb.name);
  EXPECT_EQ(ra.mass, rb.mass);
  EXPECT_EQ(ra.inertia_B, rb.inertia_B);
  ASSERT_EQ(ra.feet.size(), rb.feet.size());
  for (size_t i = 0; i < ra.feet.size(); ++i) {
    EXPECT_EQ(ra.feet[i].name, rb.feet[i].name);
    EXPECT_EQ(ra.feet[i].nominal_B, rb.feet[i].nominal_B);
    EXPECT_EQ(ra.feet[i].range_of_motion, rb.feet[i].range_of_motion);
  }
  EXPECT_EQ(ra.max_normal_force, rb.max_normal_force);
  EXPECT_EQ(ra.foot_vertices, rb.foot_vertices);
  EXPECT_EQ(ra.visual.leg_lengths, rb.visual.leg_lengths);
  EXPECT_EQ(ra.visual.body_size, rb.visual.body_size);
  EXPECT_EQ(ra.visual.mesh, rb.visual.mesh);
  EXPECT_EQ(ra.visual.mesh_scale, rb.visual.mesh_scale);
  EXPECT_EQ(ra.visual.mesh_offset, rb.visual.mesh_offset);
  const TerrainConfig& ta = a.terrain;
  const TerrainConfig& tb = b.terrain;
  EXPECT_EQ(ta.type, tb.type);
  EXPECT_EQ(ta.friction, tb.friction);
  EXPECT_EQ(ta.height, tb.height);
  EXPECT_EQ(ta.start, tb.start);
  EXPECT_EQ(ta.length, tb.length);
  EXPECT_EQ(ta.width, tb.width);
  EXPECT_EQ(ta.depth, tb.depth);
  EXPECT_EQ(ta.ramp, tb.ramp);
  EXPECT_EQ(ta.step_width, tb.step_width);
  EXPECT_EQ(ta.step_heights, tb.step_heights);
  EXPECT_EQ(ta.top_width, tb.top_width);
  EXPECT_EQ(ta.up_length, tb.up_length);
  EXPECT_EQ(ta.down_length, tb.down_length);
  EXPECT_EQ(ta.y_start, tb.y_start);
  EXPECT_EQ(ta.slope, tb.slope);
  EXPECT_EQ(ta.file, tb.file);
  EXPECT_EQ(ta.origin, tb.origin);
  EXPECT_EQ(ta.resolution, tb.resolution);
  EXPECT_EQ(ta.z_scale, tb.z_scale);
  EXPECT_EQ(ta.z_offset, tb.z_offset);
  EXPECT_EQ(a.duration, b.duration);
  for (const auto& pair : {std::make_pair(&a.initial.base, &b.initial.base),
                           std::make_pair(&a.goal.base, &b.goal.base)}) {
    EXPECT_EQ(pair.first->z_nominal, pair.second->z_nominal);
    if (pair.first->z_nominal) {
      EXPECT_EQ(pair.first->pos.head<2>(), pair.second->pos.head<2>());
    } else {
      EXPECT_EQ(pair.first->pos, pair.second->pos);
    }
    EXPECT_EQ(pair.first->rpy, pair.second->rpy);
    EXPECT_EQ(pair.first->lin_vel, pair.second->lin_vel);
    EXPECT_EQ(pair.first->ang_vel, pair.second->ang_vel);
  }
  EXPECT_EQ(a.initial.feet_nominal, b.initial.feet_nominal);
  EXPECT_EQ(a.initial.feet, b.initial.feet);
  EXPECT_EQ(a.goal.free, b.goal.free);
  EXPECT_EQ(a.gait.pattern, b.gait.pattern);
  EXPECT_EQ(a.gait.fallback_pattern, b.gait.fallback_pattern);
  EXPECT_EQ(a.gait.steps_per_foot, b.gait.steps_per_foot);
  EXPECT_EQ(a.gait.optimize_timing, b.gait.optimize_timing);
  EXPECT_EQ(a.gait.phase_duration_bounds, b.gait.phase_duration_bounds);
  ASSERT_EQ(a.gait.phases.size(), b.gait.phases.size());
  for (size_t i = 0; i < a.gait.phases.size(); ++i) {
    EXPECT_EQ(a.gait.phases[i].contact_at_start, b.gait.phases[i].contact_at_start);
    EXPECT_EQ(a.gait.phases[i].durations, b.gait.phases[i].durations);
  }
  EXPECT_EQ(a.discretization.base_poly_duration, b.discretization.base_poly_duration);
  EXPECT_EQ(a.discretization.dt_dynamics, b.discretization.dt_dynamics);
  EXPECT_EQ(a.discretization.dt_range_of_motion, b.discretization.dt_range_of_motion);
  EXPECT_EQ(a.discretization.polys_per_swing, b.discretization.polys_per_swing);
  EXPECT_EQ(a.discretization.polys_per_stance_force, b.discretization.polys_per_stance_force);
  EXPECT_EQ(a.solver.max_iter, b.solver.max_iter);
  EXPECT_EQ(a.solver.max_cpu_time, b.solver.max_cpu_time);
  EXPECT_EQ(a.solver.tol, b.solver.tol);
  EXPECT_EQ(a.solver.hessian, b.solver.hessian);
  EXPECT_EQ(a.solver.linear_solver, b.solver.linear_solver);
  EXPECT_EQ(a.solver.print_level, b.solver.print_level);
  EXPECT_EQ(a.output.sample_dt, b.output.sample_dt);
  EXPECT_EQ(a.output.render.frames, b.output.render.frames);
  EXPECT_EQ(a.output.render.video, b.output.render.video);
  EXPECT_EQ(a.output.render.fps, b.output.render.fps);
  EXPECT_EQ(a.output.render.width, b.output.render.width);
  EXPECT_EQ(a.output.render.height, b.output.render.height);
}

void ExpectRoundTrip(const Problem& p) {
  const std::string yaml = ProblemToYaml(p);
  SCOPED_TRACE(yaml);
  const Problem q = LoadProblemFromString(yaml, "resolved.yaml", "/nonexistent");
  ExpectSameProblem(p, q);
  EXPECT_EQ(ProblemToYaml(q), yaml);  // and the writer is stable
}

TEST(RoundTrip, DefaultProblem) { ExpectRoundTrip(Load("")); }

TEST(RoundTrip, EveryPresetRobotAndTerrain) {
  const std::vector<std::string> terrains = {"flat", "block", "stairs", "gap",
                                             "slope", "chimney", "chimney_lr"};
  size_t t = 0;
  for (const auto& robot : RobotPresetNames()) {
    for (int k = 0; k < 2; ++k, ++t) {
      ExpectRoundTrip(Load("robot: " + robot + "\nterrain: " + terrains[t % terrains.size()] +
                           "\ngait: {pattern: stand}\n"));
    }
  }
}

TEST(RoundTrip, ExplicitGaitFileRobotAndAwkwardNumbers) {
  ExpectRoundTrip(LoadProblem(kDataDir + "/problem_with_files.yaml",
                              {"duration=1.0", "goal.base.pos=[0.30000000000000004, 1e-300, "
                               "nominal]", "initial.base.rpy=[0.1, -0.2, 3.141592653589793]",
                               "solver={tol: 1.0e-9, max_cpu_time: 1e6, hessian: exact}",
                               "goal.free=[]"}));
}

TEST(RoundTrip, ResolvedProblemKeepsNumbers) {
  Problem p = Load("robot: hyq\nterrain: slope\ninitial: {base: {pos: [0.5, 0.1, nominal]}}\n"
                   "goal: {base: {pos: [2.3, 0, nominal]}, free: [z, yaw]}\n"
                   "gait: {pattern: walk, steps_per_foot: 2, optimize_timing: true}\n");
  const auto terrain = MakeTerrain(p.terrain);
  ResolveNominal(p, *terrain);
  ExpectRoundTrip(p);
  const std::string yaml = ProblemToYaml(p);
  EXPECT_EQ(yaml.find("nominal]"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("feet: nominal"), std::string::npos) << yaml;
}

TEST(RoundTrip, HeightmapAndInlineRobotWithPerFootRange) {
  ExpectRoundTrip(Load(R"(
formulation: zmp_vertex
robot:
  name: "odd: name"
  mass: 7.77
  inertia: [[1, 0.1, 0], [0.1, 2, 0], [0, 0, 3]]
  feet:
    - {name: A, nominal: [0.1, 0.1, -0.3], range_of_motion: [0.1, 0.1, 0.1]}
    - {name: B, nominal: [-0.1, -0.1, -0.3]}
  visual: {mesh_scale: 0.001, mesh_offset: [0, 0, 0.01]}
terrain: heightmap_terrain.yaml
duration: 0.7
gait: {pattern: walk}
output:
  sample_dt: 0.005
  render: {frames: false, video: false, fps: 24.5, width: 320, height: 240}
)"));
}

TEST(RoundTrip, ResolvedYamlHoldsFullMappings) {
  const std::string yaml = ProblemToYaml(Load("robot: biped\nterrain: gap\n"));
  EXPECT_NE(yaml.find("mass: 20"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("type: gap"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("depth: 1.5"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("pattern: walk"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("0.1"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("0.10000000000000001"), std::string::npos) << yaml;  // shortest form
}

// ---------------------------------------------------------------------------------------------
// Bad input: where and what.

struct BadCase {
  std::string label;
  std::string yaml;
  std::vector<std::string> overrides;
  std::string file;  // expected InputError::file()
  int line;
  int column;
  std::string key;
  std::string message;  // expected substring of the message
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.label; }

class BadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInputTest, ErrorNamesFileLineColumnKeyAndExpectation) {
  const BadCase& c = GetParam();
  try {
    LoadProblemFromString(c.yaml, "bad.yaml", kDataDir, c.overrides);
    FAIL() << "no error for:\n" << c.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), c.file) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos)
        << "message: " << e.message() << "\nexpected to contain: " << c.message;
  }
}

const std::string kBipedPhases = "robot: biped\nduration: 2\ngait:\n  phases:\n";

INSTANTIATE_TEST_SUITE_P(
    Table, BadInputTest,
    ::testing::Values(
        // Unknown keys, with and without a close valid key.
        BadCase{"unknown_top_key", "robot: anymal\nduraton: 3\n", {}, "bad.yaml", 2, 1,
                "duraton", "unknown key 'duraton'; did you mean 'duration'?"},
        BadCase{"unknown_nested_key", "gait:\n  pattern: walk\n  optimize_timng: true\n", {},
                "bad.yaml", 3, 3, "gait.optimize_timng",
                "unknown key 'optimize_timng'; did you mean 'optimize_timing'?"},
        BadCase{"unknown_key_lists_valid", "solver: {zzz: 1}\n", {}, "bad.yaml", 1, 10,
                "solver.zzz", "valid keys here: max_iter, max_cpu_time, tol"},
        BadCase{"duplicate_key", "duration: 1\nduration: 2\n", {}, "bad.yaml", 2, 1, "duration",
                "duplicate key 'duration'"},
        BadCase{"terrain_key_of_other_type", "terrain: {type: block, depth: 1}\n", {},
                "bad.yaml", 1, 24, "terrain.depth", "it belongs to gap"},
        // Types.
        BadCase{"string_for_number", "duration: abc\n", {}, "bad.yaml", 1, 11, "duration",
                "expected a number, got 'abc'"},
        BadCase{"list_for_number", "duration: [1, 2]\n", {}, "bad.yaml", 1, 11, "duration",
                "expected a number, got a list of 2"},
        BadCase{"list_wrong_length", "goal:\n  base: {pos: [1, 2]}\n", {}, "bad.yaml", 2, 15,
                "goal.base.pos", "expected a list of 3 numbers [x, y, z] (z may be 'nominal'), "
                "got a list of 2"},
        BadCase{"string_in_vector", "initial: {base: {rpy: [0, zero, 0]}}\n", {}, "bad.yaml", 1,
                27, "initial.base.rpy[1]", "expected a number, got 'zero'"},
        BadCase{"nominal_only_for_z", "initial: {base: {pos: [nominal, 0, 0]}}\n", {},
                "bad.yaml", 1, 24, "initial.base.pos[0]", "expected a number, got 'nominal'"},
        BadCase{"bad_bool", "gait: {optimize_timing: maybe}\n", {}, "bad.yaml", 1, 25,
                "gait.optimize_timing", "expected true or false, got 'maybe'"},
        BadCase{"float_for_int", "solver: {max_iter: 10.5}\n", {}, "bad.yaml", 1, 20,
                "solver.max_iter", "expected an integer, got '10.5'"},
        BadCase{"mapping_for_mapping_expected", "gait: walk\n", {}, "bad.yaml", 1, 7, "gait",
                "expected a mapping with keys pattern, steps_per_foot"},
        BadCase{"infinite", "duration: .inf\n", {}, "bad.yaml", 1, 11, "duration",
                "expected a finite number, got .inf"},
        // Ranges.
        BadCase{"negative_duration", "robot: biped\nduration: -0.1\n", {}, "bad.yaml", 2, 11,
                "duration", "must be > 0, got -0.1"},
        // A horizon the discretization and the phase-duration bounds can hold (srbd_phase).
        BadCase{"horizon_below_base_piece", "duration: 1e-12\n", {}, "bad.yaml", 1, 11,
                "duration", "must be at least discretization.base_poly_duration = 0.025 s (one "
                "base polynomial), got 1e-12"},
        BadCase{"horizon_below_dynamics_step",
                "duration: 0.04\ndiscretization: {base_poly_duration: 0.01, dt_dynamics: 0.05}\n",
                {}, "bad.yaml", 1, 11, "duration",
                "must be at least discretization.dt_dynamics = 0.05 s (one dynamics interval), "
                "got 0.04"},
        BadCase{"phases_longer_than_horizon", "duration: 0.5\ngait: {optimize_timing: true}\n",
                {}, "bad.yaml", 2, 7, "gait",
                "foot LF has 7 phases; with each phase's duration within [0.1, 2] s they take "
                "0.7 to 14 s, but duration = 0.5 s"},
        BadCase{"phase_minimum_too_long",
                "duration: 2\ngait: {optimize_timing: true, phase_duration_bounds: [0.3, 2]}\n",
                {}, "bad.yaml", 2, 54, "gait.phase_duration_bounds", "they take 2.1 to 14 s"},
        BadCase{"horizon_beyond_phase_maximum",
                "duration: 30\ngait: {optimize_timing: true}\n", {}, "bad.yaml", 2, 7, "gait",
                "they take 0.7 to 14 s, but duration = 30 s (change duration, "
                "gait.steps_per_foot or gait.phase_duration_bounds)"},
        BadCase{"explicit_phases_shorter_than_minimum",
                "robot: monoped\nduration: 0.2\ngait:\n  optimize_timing: true\n  phases:\n"
                "    F: {contact_at_start: true, durations: [0.05, 0.1, 0.05]}\n",
                {}, "bad.yaml", 4, 3, "gait", "foot F has 3 phases; with each phase's "
                "duration within [0.1, 2] s they take 0.3 to 6 s, but duration = 0.2 s (change "
                "duration, gait.phases or gait.phase_duration_bounds)"},
        BadCase{"base_piece_longer_than_default_horizon",
                "discretization: {base_poly_duration: 3}\n", {}, "bad.yaml", 1, 38,
                "discretization.base_poly_duration",
                "must be at most duration = 2 s (one base polynomial within the horizon), got 3"},
        BadCase{"negative_dt", "discretization: {dt_dynamics: -0.1}\n", {}, "bad.yaml", 1, 31,
                "discretization.dt_dynamics", "must be > 0, got -0.1"},
        BadCase{"zero_polys", "discretization:\n  polys_per_swing: 0\n", {}, "bad.yaml", 2, 20,
                "discretization.polys_per_swing", "must be >= 1, got 0"},
        BadCase{"steps_too_many", "gait: {steps_per_foot: 200}\n", {}, "bad.yaml", 1, 24,
                "gait.steps_per_foot", "must be between 0 and 100, got 200"},
        BadCase{"bounds_order", "gait: {phase_duration_bounds: [0.5, 0.2]}\n", {}, "bad.yaml", 1,
                37, "gait.phase_duration_bounds[1]", "must be >= the minimum 0.5, got 0.2"},
        BadCase{"bounds_zero", "gait: {phase_duration_bounds: [0, 1]}\n", {}, "bad.yaml", 1, 32,
                "gait.phase_duration_bounds[0]", "must be > 0, got 0"},
        BadCase{"verify_limit_zero", "verify: {penetration: 0}\n", {}, "bad.yaml", 1, 23,
                "verify.penetration", "must be > 0, got 0"},
        BadCase{"verify_unknown", "verify: {penetraton: 0.01}\n", {}, "bad.yaml", 1, 10,
                "verify.penetraton", "did you mean 'penetration'"},
        BadCase{"clearance_mode", "swing_clearance: {enabled: sometimes}\n", {}, "bad.yaml", 1,
                28, "swing_clearance.enabled", "expected auto, true or false"},
        BadCase{"clearance_samples", "swing_clearance: {samples: 0}\n", {}, "bad.yaml", 1, 28,
                "swing_clearance.samples", "must be between 1 and 20, got 0"},
        BadCase{"switch_window_negative", "gait: {switch_time_window: -0.2}\n", {}, "bad.yaml", 1,
                28, "gait.switch_time_window", "must be > 0, got -0.2"},
        BadCase{"fallback_stand", "gait: {fallback_pattern: stand}\n", {}, "bad.yaml", 1, 26,
                "gait.fallback_pattern",
                "expected auto, none or a moving gait pattern for robot 'anymal' with 4 feet"},
        BadCase{"fallback_other_robot", "robot: biped\ngait: {fallback_pattern: gallop}\n", {},
                "bad.yaml", 2, 26, "gait.fallback_pattern", "got 'gallop'"},
        BadCase{"fallback_itself", "gait: {pattern: bound, fallback_pattern: Bound}\n", {},
                "bad.yaml", 1, 42, "gait.fallback_pattern",
                "the fallback is the pattern itself ('Bound')"},
        BadCase{"fallback_itself_monoped", "robot: monoped\ngait: {fallback_pattern: hop}\n", {},
                "bad.yaml", 2, 26, "gait.fallback_pattern", "the fallback is the pattern itself"},
        BadCase{"fallback_not_text", "gait: {fallback_pattern: [bound]}\n", {}, "bad.yaml", 1,
                26, "gait.fallback_pattern", "expected a gait pattern name, auto or none"},
        BadCase{"odd_width", "output:\n  render: {width: 961}\n", {}, "bad.yaml", 2, 19,
                "output.render.width", "must be a positive even number"},
        BadCase{"zero_tol", "solver: {tol: 0}\n", {}, "bad.yaml", 1, 15, "solver.tol",
                "must be > 0, got 0"},
        BadCase{"zero_iter", "solver: {max_iter: 0}\n", {}, "bad.yaml", 1, 20, "solver.max_iter",
                "must be >= 1, got 0"},
        BadCase{"zero_fps", "output: {render: {fps: 0}}\n", {}, "bad.yaml", 1, 24,
                "output.render.fps", "must be > 0, got 0"},
        BadCase{"zero_sample_dt", "output: {sample_dt: 0}\n", {}, "bad.yaml", 1, 21,
                "output.sample_dt", "must be > 0, got 0"},
        BadCase{"negative_friction", "terrain: {type: gap, friction: -1}\n", {}, "bad.yaml", 1,
                32, "terrain.friction", "must be > 0, got -1"},
        // Names.
        BadCase{"unknown_robot", "robot: anymall\n", {}, "bad.yaml", 1, 8, "robot",
                "unknown robot preset 'anymall'; did you mean 'anymal'? (presets: anymal, biped, "
                "hyq, monoped"},
        BadCase{"unknown_terrain", "terrain: gapp\n", {}, "bad.yaml", 1, 10, "terrain",
                "unknown terrain preset 'gapp'; did you mean 'gap'?"},
        BadCase{"unknown_terrain_type", "terrain: {type: stiars}\n", {}, "bad.yaml", 1, 17,
                "terrain.type", "unknown terrain type 'stiars'; did you mean 'stairs'?"},
        BadCase{"heightmap_without_file", "terrain: heightmap\n", {}, "bad.yaml", 1, 10,
                "terrain", "needs a file"},
        BadCase{"missing_heightmap_file", "terrain: {type: heightmap, file: nothere.csv}\n", {},
                "bad.yaml", 1, 34, "terrain.file", "height-map file not found"},
        BadCase{"unknown_pattern", "gait: {pattern: trott}\n", {}, "bad.yaml", 1, 17,
                "gait.pattern", "unknown gait pattern 'trott'; did you mean 'trot'?"},
        BadCase{"pattern_for_other_robot", "robot: biped\ngait: {pattern: gallop}\n", {},
                "bad.yaml", 2, 17, "gait.pattern", "robot 'biped' has 2; patterns for it:"},
        BadCase{"unknown_formulation", "formulation: zmp_vertx\n", {}, "bad.yaml", 1, 14,
                "formulation", "did you mean 'zmp_vertex'?"},
        BadCase{"unknown_hessian", "solver:\n  hessian: exakt\n", {}, "bad.yaml", 2, 12,
                "solver.hessian", "unknown hessian approximation 'exakt'; did you mean 'exact'?"},
        BadCase{"unknown_free_coord", "goal: {free: [z, yaww]}\n", {}, "bad.yaml", 1, 18,
                "goal.free[1]", "did you mean 'yaw'?"},
        BadCase{"free_twice", "goal: {free: [z, Z]}\n", {}, "bad.yaml", 1, 18, "goal.free[1]",
                "listed twice"},
        // Explicit gait.
        BadCase{"durations_not_summing", kBipedPhases + "    L: {durations: [1.0, 0.5]}\n"
                "    R: {durations: [2.0]}\n", {}, "bad.yaml", 5, 20,
                "gait.phases.L.durations", "must sum to duration = 2 [s], got 1.5"},
        BadCase{"negative_phase", kBipedPhases + "    L: {durations: [1.0, 0.5, -0.1, 0.6]}\n"
                "    R: {durations: [2.0]}\n", {}, "bad.yaml", 5, 31,
                "gait.phases.L.durations[2]", "must be > 0, got -0.1"},
        BadCase{"phases_missing_foot", kBipedPhases + "    L: {durations: [2.0]}\n", {},
                "bad.yaml", 5, 5, "gait.phases", "missing foot 'R'"},
        BadCase{"phases_unknown_foot", kBipedPhases + "    L: {durations: [2.0]}\n"
                "    R: {durations: [2.0]}\n    RR: {durations: [2.0]}\n", {}, "bad.yaml", 7, 5,
                "gait.phases.RR", "unknown foot 'RR'; did you mean 'R'?"},
        BadCase{"phases_foot_twice", kBipedPhases + "    L: {durations: [2.0]}\n"
                "    L: {durations: [2.0]}\n", {}, "bad.yaml", 6, 5, "gait.phases.L",
                "duplicate foot 'L'"},
        BadCase{"pattern_and_phases", "robot: biped\nduration: 2\ngait:\n  pattern: walk\n"
                "  phases: {L: {durations: [2]}, R: {durations: [2]}}\n", {}, "bad.yaml", 4, 12,
                "gait.pattern", "not both"},
        BadCase{"name_with_slash", "name: ../escape\n", {}, "bad.yaml", 1, 7, "name",
                "must not contain '/'"},
        BadCase{"initial_feet_count", "robot: biped\ninitial: {feet: [[0, 0, 0]]}\n", {},
                "bad.yaml", 2, 17, "initial.feet", "expected 2 foot positions"},
        // Robots.
        BadCase{"robot_mass_zero", "robot: {mass: 0, inertia: [1, 1, 1], feet: "
                "[{name: F, nominal: [0, 0, -1]}]}\n", {}, "bad.yaml", 1, 15, "robot.mass",
                "must be > 0, got 0"},
        BadCase{"robot_missing_inertia", "robot:\n  mass: 1\n  feet: [{name: F, nominal: [0, 0, "
                "-1]}]\n", {}, "bad.yaml", 2, 3, "robot.inertia", "missing required key 'inertia'"},
        BadCase{"robot_inertia_asymmetric", "robot: {mass: 1, inertia: [[1, 0.1, 0], [0, 1, 0], "
                "[0, 0, 1]], feet: [{name: F, nominal: [0, 0, -1]}]}\n", {}, "bad.yaml", 1, 27,
                "robot.inertia", "must be symmetric"},
        BadCase{"robot_inertia_not_pd", "robot: {mass: 1, inertia: [1, -1, 1], feet: "
                "[{name: F, nominal: [0, 0, -1]}]}\n", {}, "bad.yaml", 1, 27, "robot.inertia",
                "must be positive definite"},
        BadCase{"robot_no_feet", "robot: {mass: 1, inertia: [1, 1, 1], feet: []}\n", {},
                "bad.yaml", 1, 44, "robot.feet", "expected a non-empty list of feet"},
        BadCase{"robot_duplicate_foot", "robot: {mass: 1, inertia: [1, 1, 1], feet: "
                "[{name: F, nominal: [0, 0, -1]}, {name: F, nominal: [0, 0, -1]}]}\n", {},
                "bad.yaml", 1, 84, "robot.feet[1].name", "duplicate foot name 'F'"},
        BadCase{"robot_zero_range", "robot: {mass: 1, inertia: [1, 1, 1], range_of_motion: "
                "[0.1, 0, 0.1], feet: [{name: F, nominal: [0, 0, -1]}]}\n", {}, "bad.yaml", 1,
                61, "robot.range_of_motion[1]", "must be > 0, got 0"},
        BadCase{"robot_no_vertices", "robot: {mass: 1, inertia: [1, 1, 1], foot_vertices: [], "
                "feet: [{name: F, nominal: [0, 0, -1]}]}\n", {}, "bad.yaml", 1, 53,
                "robot.foot_vertices", "non-empty list"},
        BadCase{"missing_robot_file", "robot: nothere.yaml\n", {}, "bad.yaml", 1, 8, "robot",
                "cannot read robot file"},
        // Syntax.
        BadCase{"malformed_flow", "robot: anymal\ngoal:\n  base: {pos: [1, 0, nominal}\n", {},
                "bad.yaml", 3, 29, "", "invalid YAML"},
        BadCase{"malformed_indent", "gait:\n  pattern: walk\n optimize_timing: true\n", {},
                "bad.yaml", 3, 2, "", "invalid YAML"},
        BadCase{"stray_comma", "# yaml-cpp 0.7 loops on this\n,robot: anymal\n", {}, "bad.yaml",
                2, 1, "", "invalid YAML: unexpected ','"},
        BadCase{"two_documents", "robot: anymal\n---\nrobot: hyq\n", {}, "bad.yaml", 2, 1, "",
                "expected one YAML document"},
        BadCase{"not_a_mapping", "- robot\n- anymal\n", {}, "bad.yaml", 1, 1, "",
                "expected a mapping of problem keys"},
        // --set overrides: file "--set", line = override number, column in "key=value".
        BadCase{"set_unknown_key", "robot: anymal\n", {"duration=3", "gait.optimize_timng=true"},
                "--set", 2, 6, "gait.optimize_timng",
                "unknown key 'optimize_timng'; did you mean 'optimize_timing'?"},
        BadCase{"set_bad_value", "duration: 3\n", {"duration=-2"}, "--set", 1, 10, "duration",
                "must be > 0, got -2"},
        BadCase{"set_bad_list_element", "", {"goal.base.pos=[1, x, 0]"}, "--set", 1, 19,
                "goal.base.pos[1]", "expected a number, got 'x'"},
        BadCase{"set_malformed_value", "", {"goal.base.pos=[1, 2"}, "--set", 1, 15,
                "goal.base.pos", "invalid YAML value"},
        BadCase{"set_without_equals", "", {"duration"}, "--set", 1, 1, "",
                "expected key.path=value"},
        BadCase{"set_unknown_robot", "robot: biped\n", {"robot=hyqq"}, "--set", 1, 7, "robot",
                "did you mean 'hyq'?"},
        BadCase{"set_inside_scalar", "duration: 2\n", {"duration.x=1"}, "--set", 1, 10,
                "duration.x", "'duration' is not a mapping"},
        BadCase{"set_index_out_of_range", "goal: {free: [z]}\n", {"goal.free[3]=x"}, "--set", 1,
                10, "goal.free[3]", "out of range"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.label; });

// Bad-input fixture files (also used to check the CLI's exit code 2).
struct BadFileCase {
  std::string file;  // under tests/data/bad/
  std::string error_file;  // expected InputError::file() relative to tests/data/bad/
  int line;
  int column;
  std::string key;
  std::string message;
};

std::ostream& operator<<(std::ostream& os, const BadFileCase& c) { return os << c.file; }

class BadFileTest : public ::testing::TestWithParam<BadFileCase> {};

TEST_P(BadFileTest, ErrorPointsIntoTheFile) {
  const BadFileCase& c = GetParam();
  const std::string dir = kDataDir + "/bad/";
  try {
    LoadProblem(dir + c.file);
    FAIL() << "no error for " << c.file;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir + c.error_file) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadFileTest,
    ::testing::Values(
        BadFileCase{"unknown_key.yaml", "unknown_key.yaml", 3, 1, "duraton",
                    "did you mean 'duration'?"},
        BadFileCase{"negative_duration.yaml", "negative_duration.yaml", 3, 11, "duration",
                    "must be > 0, got -0.1"},
        BadFileCase{"wrong_type.yaml", "wrong_type.yaml", 4, 16, "discretization.dt_dynamics",
                    "expected a number, got 'fast'"},
        BadFileCase{"durations_not_summing.yaml", "durations_not_summing.yaml", 5, 44,
                    "gait.phases.L.durations", "must sum to duration = 2 [s], got 1.9"},
        BadFileCase{"phases_missing_foot.yaml", "phases_missing_foot.yaml", 6, 5, "gait.phases",
                    "missing foot 'R'"},
        BadFileCase{"unknown_robot.yaml", "unknown_robot.yaml", 2, 8, "robot",
                    "did you mean 'anymal'?"},
        BadFileCase{"malformed.yaml", "malformed.yaml", 3, 29, "", "invalid YAML"},
        BadFileCase{"robot_file_error.yaml", "robot_negative_mass.yaml", 2, 7, "robot.mass",
                    "must be > 0, got -3"}),
    [](const ::testing::TestParamInfo<BadFileCase>& info) {
      std::string name = info.param.file.substr(0, info.param.file.find('.'));
      return name;
    });

TEST(BadFile, MissingProblemFileNamesThePath) {
  try {
    LoadProblem("no/such/problem.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "no/such/problem.yaml");
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(e.message().find("no such file"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()),
              "no/such/problem.yaml: cannot read problem file: no such file");
  }
}

TEST(BadInput, WhatHoldsFileLineColumnKeyAndMessage) {
  try {
    Load("duration: -0.1\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "test.yaml:1:11: duration: must be > 0, got -0.1");
  }
}

// ---------------------------------------------------------------------------------------------
// Did-you-mean helper.

TEST(DidYouMean, NearNamesOnly) {
  EXPECT_EQ(EditDistance("duraton", "duration"), 1);
  EXPECT_EQ(EditDistance("hqy", "hyq"), 1);  // transposition
  EXPECT_EQ(ClosestName("duraton", {"name", "duration", "goal"}), "duration");
  EXPECT_EQ(ClosestName("Duration", {"duration"}), "duration");
  EXPECT_EQ(ClosestName("xyzzy", {"duration", "goal"}), "");
  EXPECT_EQ(UnknownNameMessage("gait pattern", "trott", {"walk", "trot"}),
            "unknown gait pattern 'trott'; did you mean 'trot'?");
  EXPECT_EQ(UnknownNameMessage("gait pattern", "zzz", {"walk", "trot"}),
            "unknown gait pattern 'zzz'; valid: walk, trot");
}

}  // namespace
}  // namespace towr
