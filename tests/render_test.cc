// The renderer (lib/render), the built-in meshes, video and plots, and `towr-cli render`.
// Frames are drawn by OSMesa (llvmpipe) off screen; video and plots need the ffmpeg and gnuplot
// programs, which are declared dependencies (.ci/packages.txt): the tests require them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "output/writers.h"
#include "plots/plots.h"
#include "problem/input_error.h"
#include "problem/problem_loader.h"
#include "render/gl_renderer.h"
#include "render/image.h"
#include "render/mesh_loader.h"
#include "render/render_motion.h"
#include "render/scene.h"
#include "render/subprocess.h"
#include "robots/builtin_meshes.h"

namespace towr {
namespace {

namespace fs = std::filesystem;

/// anymal_flat with a trajectory standing still in the nominal stance (weight on four feet);
/// `lift` raises the LF foot (swing, no force) and the base, `t_end` sets the duration.
struct StandingCase {
  Problem problem;
  Trajectory traj;
};

StandingCase Standing(double lift, double t_end = 1.0, double dt = 0.01) {
  StandingCase c;
  c.problem = LoadProblem(std::string(TOWR_SOURCE_DIR) + "/problems/anymal_flat.yaml");
  const RobotModel& robot = c.problem.robot;
  for (const auto& f : robot.feet) c.traj.foot_names.push_back(f.name);
  const double h = robot.NominalHeight();
  const int n = static_cast<int>(std::round(t_end / dt));
  for (int k = 0; k <= n; ++k) {
    TrajectorySample s;
    s.t = k * dt;
    s.base_pos = Eigen::Vector3d(0, 0, h + 0.5 * lift);
    for (size_t i = 0; i < robot.feet.size(); ++i) {
      FootSample f;
      f.pos = robot.feet[i].nominal_B + s.base_pos - Eigen::Vector3d(0, 0, 0.5 * lift);
      f.pos.z() = 0;
      f.contact = true;
      f.force = Eigen::Vector3d(0, 0, robot.mass * kGravity / robot.feet.size());
      if (i == 0 && lift > 0) {
        f.pos.z() = lift;
        f.contact = false;
        f.force.setZero();
      }
      s.feet.push_back(f);
    }
    c.traj.samples.push_back(s);
  }
  for (size_t i = 0; i < robot.feet.size(); ++i) {
    PhaseRecord p;
    p.foot = static_cast<int>(i);
    p.contact = true;
    p.t_end = t_end;
    p.foothold = c.traj.samples[0].feet[i].pos;
    c.traj.phases.push_back(p);
  }
  return c;
}

/// Standing(lift) as a zmp_* result: CoP (and ZMP) columns at the centroid of the stance feet.
StandingCase ZmpStanding(double lift, Formulation formulation, double t_end = 1.0) {
  StandingCase c = Standing(lift, t_end);
  c.problem.formulation = formulation;
  for (auto& s : c.traj.samples) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (const auto& f : s.feet) {
      if (f.contact) {
        sum += f.pos.head<2>();
        ++n;
      }
    }
    s.has_cop = true;
    s.cop = sum / n;
    s.has_zmp = formulation == Formulation::kZmpFootholds;
    s.zmp = s.cop;
  }
  return c;
}

/// Pixels of the support polygon's light teal (SceneColors::kSupportFill, shaded): green and
/// blue alike and well above red.
int CountSupportPixels(const Image& img) {
  int n = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
    if (g > r + 40 && b > r + 40 && std::abs(g - b) < 25) ++n;
  }
  return n;
}

/// Pixels of the CoP marker's magenta (SceneColors::kCop).
int CountCopPixels(const Image& img) {
  int n = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
    if (r > 100 && b > 90 && g * 2 < r && g * 2 < b && std::abs(r - b) < 70) ++n;
  }
  return n;
}

/// Pixels that have the body's orange hue (shaded anywhere from dark to highlight).
int CountBodyPixels(const Image& img, Eigen::Vector2d* centroid = nullptr) {
  int n = 0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.Pixel(x, y);
      const int r = p[0], g = p[1], b = p[2];
      if (r > 90 && r * 10 > g * 14 && g * 10 > b * 18) {
        ++n;
        sum += Eigen::Vector2d(x, y);
      }
    }
  }
  if (centroid && n > 0) *centroid = sum / n;
  return n;
}

/// Fraction of pixels whose largest channel difference exceeds `threshold`, and the mean
/// absolute difference over all channels.
void Compare(const Image& a, const Image& b, int threshold, double* fraction, double* mean) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  long differing = 0;
  double total = 0;
  const size_t n = static_cast<size_t>(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(static_cast<int>(a.rgb[3 * i + k]) - b.rgb[3 * i + k]);
      worst = std::max(worst, d);
      total += d;
    }
    if (worst > threshold) ++differing;
  }
  *fraction = static_cast<double>(differing) / n;
  *mean = total / (3.0 * n);
}

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("towr_render_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(TwoLinkKnee, KeepsLinkLengthsAndBendsTowardsTheGivenSide) {
  const Eigen::Vector3d hip(0, 0, 0.5), foot(0.1, 0.0, 0.1), bend(1, 0, 0);
  const Eigen::Vector3d knee = TwoLinkKnee(hip, foot, 0.25, 0.25, bend);
  EXPECT_NEAR((knee - hip).norm(), 0.25, 1e-12);
  EXPECT_NEAR((foot - knee).norm(), 0.25, 1e-12);
  // The knee lies on the bend side of the hip-foot line.
  const Eigen::Vector3d u = (foot - hip).normalized();
  const Eigen::Vector3d off = (knee - hip) - (knee - hip).dot(u) * u;
  EXPECT_GT(off.dot(bend), 0.05);
  const Eigen::Vector3d knee_back = TwoLinkKnee(hip, foot, 0.25, 0.25, -bend);
  EXPECT_LT(((knee_back - hip) - (knee_back - hip).dot(u) * u).dot(bend), -0.05);
}

TEST(TwoLinkKnee, StraightWhenOutOfReach) {
  const Eigen::Vector3d hip(0, 0, 1), foot(0, 0, 0);
  const Eigen::Vector3d knee = TwoLinkKnee(hip, foot, 0.3, 0.4, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(knee.isApprox(Eigen::Vector3d(0, 0, 0.7), 1e-12)) << knee.transpose();
}

TEST(InterpolateSample, LinearBetweenSamplesAndClampedOutside) {
  const StandingCase c = Standing(0.0);
  Trajectory traj = c.traj;
  traj.samples[1].base_pos.x() = 0.2;  // sample at t = 0.01
  const TrajectorySample mid = InterpolateSample(traj, 0.005);
  EXPECT_NEAR(mid.base_pos.x(), 0.1, 1e-12);
  EXPECT_NEAR(InterpolateSample(traj, -1).base_pos.x(), 0.0, 1e-12);
  EXPECT_NEAR(InterpolateSample(traj, 99).t, 1.0, 1e-12);
}

TEST(FrameTimes, CountIncludesBothEnds) {
  EXPECT_EQ(FrameTimes(0, 4.4, 30).size(), 133u);
  EXPECT_EQ(FrameTimes(0, 1.0, 10).size(), 11u);
  EXPECT_THROW(FrameTimes(0, 1, 0), std::invalid_argument);
}

TEST(BuiltinMeshes, EveryShippedMeshLoadsWithAssimpAndFitsItsPreset) {
  ASSERT_EQ(BuiltinMeshes().size(), 4u);
  for (const std::string robot : {"anymal", "biped", "hyq", "monoped"}) {
    SCOPED_TRACE(robot);
    const RobotModel model = LoadRobotPreset(robot);
    ASSERT_EQ(model.visual.mesh, "builtin:" + robot + ".obj");
    const TriMesh mesh = LoadRobotMesh(model.visual.mesh);
    EXPECT_GT(mesh.NumTriangles(), 20u);
    ASSERT_EQ(mesh.positions.size(), mesh.normals.size());
    for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
    Eigen::Vector3f lo, hi;
    mesh.Bounds(&lo, &hi);
    const Eigen::Vector3f size = hi - lo;
    const Eigen::Vector3f body = model.visual.body_size.cast<float>();
    for (int k = 0; k < 2; ++k) {  // x and y within 15 % of body_size (z has a head/cover)
      EXPECT_NEAR(size[k], body[k], 0.15f * body[k]) << "axis " << k;
    }
    EXPECT_GT(size.z(), 0.8f * body.z());
  }
}

TEST(MeshLoader, ReadsAnStlFileAndNamesAMissingOne) {
  TempDir tmp;
  const fs::path stl = tmp.path() / "tri.stl";
  std::ofstream(stl) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                        "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  const TriMesh m = LoadMeshFile(stl.string());
  EXPECT_EQ(m.NumTriangles(), 1u);
  try {
    LoadMeshFile((tmp.path() / "nope.obj").string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.obj"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadRobotMesh("builtin:nope.obj"), std::runtime_error);
}

TEST(ProblemLoader, RejectsAnUnknownBuiltinMesh) {
  const std::string yaml =
      "name: x\nrobot: {name: r, mass: 10, inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],\n"
      "        feet: [{name: F, nominal: [0, 0, -0.5]}],\n"
      "        visual: {mesh: 'builtin:missing.obj'}}\nterrain: flat\nduration: 1.0\n"
      "gait: {pattern: hop}\n";
  try {
    LoadProblemFromString(yaml, "inline.yaml", ".");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("missing.obj"), std::string::npos) << what;
    EXPECT_NE(what.find("visual.mesh"), std::string::npos) << what;
    EXPECT_NE(what.find("anymal.obj"), std::string::npos) << what;  // lists the built-in ones
  }
}

TEST(TerrainMesh, AdaptsItsSpacingToTheShape) {
  TerrainConfig flat_cfg;
  const auto flat = MakeTerrain(flat_cfg);
  const TriMesh coarse = MakeTerrainMesh(*flat, -2, 2, -2, 2);
  EXPECT_LT(coarse.positions.size(), 20u * 20u);  // 0.25 m spacing on flat ground
  const auto gap = MakeTerrain(DefaultTerrainConfig(TerrainType::kGap));
  const TriMesh fine = MakeTerrainMesh(*gap, -2, 4, -2, 2);
  EXPECT_GT(fine.positions.size(), 3 * coarse.positions.size());
  // Every vertex lies on the terrain.
  for (const auto& p : fine.positions) {
    ASSERT_NEAR(p.z(), gap->Height(p.x(), p.y()), 1e-5);
  }
}

class FrameTest : public ::testing::Test {
 protected:
  static constexpr int kW = 320, kH = 180;
};

TEST_F(FrameTest, FixedStateIsNonBlankHasTheSizeAndShowsTheRobot) {
  const StandingCase c = Standing(0.0);
  MotionRenderer r(c.problem, c.traj, kW, kH);
  Image img;
  r.Draw(0.5, &img);
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  ASSERT_EQ(img.rgb.size(), static_cast<size_t>(kW) * kH * 3);
  // Non-blank: many distinct colours and a real spread of brightness.
  std::vector<bool> seen(1 << 15, false);
  int distinct = 0, lo = 255, hi = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    const int key = (img.rgb[i] >> 3) << 10 | (img.rgb[i + 1] >> 3) << 5 | (img.rgb[i + 2] >> 3);
    if (!seen[key]) {
      seen[key] = true;
      ++distinct;
    }
    const int lum = (img.rgb[i] + img.rgb[i + 1] + img.rgb[i + 2]) / 3;
    lo = std::min(lo, lum);
    hi = std::max(hi, lum);
  }
  EXPECT_GT(distinct, 100);
  EXPECT_GT(hi - lo, 120);
  // The robot: body-coloured pixels, near the middle (the camera aims at the base).
  Eigen::Vector2d centroid;
  const int body = CountBodyPixels(img, &centroid);
  EXPECT_GT(body, kW * kH / 100) << "too few body pixels";
  EXPECT_NEAR(centroid.x(), kW / 2.0, kW / 5.0);
  EXPECT_NEAR(centroid.y(), kH / 2.0, kH / 4.0);
  // Dark leg pixels and green stance feet are drawn too.
  int legs = 0, green = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
    if (r < 70 && g < 70 && b < 80) ++legs;
    if (g > 100 && g > r * 2 && g > b * 2) ++green;
  }
  EXPECT_GT(legs, 50);
  EXPECT_GT(green, 10);
}

TEST_F(FrameTest, ChangesWhenTheRobotMoves) {
  const StandingCase a = Standing(0.0), b = Standing(0.15);
  MotionRenderer ra(a.problem, a.traj, kW, kH), rb(b.problem, b.traj, kW, kH);
  Image ia, ib, ia2;
  ra.Draw(0.5, &ia);
  rb.Draw(0.5, &ib);
  ra.Draw(0.5, &ia2);
  double fraction = 0, mean = 0;
  Compare(ia, ia2, 0, &fraction, &mean);
  EXPECT_EQ(fraction, 0.0) << "the same state must give the same image";
  Compare(ia, ib, 40, &fraction, &mean);
  EXPECT_GT(fraction, 0.005) << "lifting a foot and the base must change the picture";
  // The lifted foot is in swing: drawn light blue (the camera follows the base, so the body
  // itself stays near the middle of the picture).
  auto swing_pixels = [](const Image& img) {
    int n = 0;
    for (size_t i = 0; i < img.rgb.size(); i += 3) {
      const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
      if (b > 150 && b - r > 60 && g > r + 20 && r > 40) ++n;
    }
    return n;
  };
  EXPECT_EQ(swing_pixels(ia), 0);
  EXPECT_GT(swing_pixels(ib), 5);
}

TEST_F(FrameTest, MatchesTheGoldenImageWithinTolerance) {
  // A 160x90 frame of the standing ANYmal, no labels (fonts may differ between machines).
  // llvmpipe is deterministic on one machine; the tolerance allows for other CPUs' rounding
  // at triangle edges: at most 1 % of the pixels may differ by more than 48 levels and the
  // mean difference must stay below 2 levels. Regenerate with TOWR_UPDATE_GOLDEN=1.
  const fs::path golden =
      fs::path(TOWR_SOURCE_DIR) / "tests/data/render_golden_anymal_standing_160x90.png";
  const StandingCase c = Standing(0.0);
  MotionRenderer r(c.problem, c.traj, 160, 90);
  Image img;
  r.Draw(0.5, &img);
  if (std::getenv("TOWR_UPDATE_GOLDEN")) WritePng(golden.string(), img, 9);
  const Image ref = ReadPng(golden.string());
  double fraction = 0, mean = 0;
  Compare(img, ref, 48, &fraction, &mean);
  EXPECT_LT(fraction, 0.01);
  EXPECT_LT(mean, 2.0);
  // The tolerance is tight enough to notice a real change (a lifted foot).
  const StandingCase moved = Standing(0.15);
  MotionRenderer rm(moved.problem, moved.traj, 160, 90);
  Image other;
  rm.Draw(0.5, &other);
  Compare(other, ref, 48, &fraction, &mean);
  EXPECT_FALSE(fraction < 0.01 && mean < 2.0) << "a different state passes the golden check";
}

TEST_F(FrameTest, EveryViewShowsTheRobotAndAntialiasingKeepsThePicture) {
  const StandingCase c = Standing(0.0);
  for (const auto& [view, name] : CameraViewNames()) {
    MotionRenderer r(c.problem, c.traj, kW, kH, view);
    Image img;
    r.Draw(0.5, &img);
    EXPECT_GT(CountBodyPixels(img), kW * kH / 200) << name;
  }
  MotionRenderer plain(c.problem, c.traj, kW, kH, CameraView::kThreeQuarter, 1);
  MotionRenderer smooth(c.problem, c.traj, kW, kH, CameraView::kThreeQuarter, 4);
  EXPECT_NE(smooth.Description().find("MSAA"), std::string::npos) << smooth.Description();
  Image a, b;
  plain.Draw(0.5, &a);
  smooth.Draw(0.5, &b);
  double fraction = 0, mean = 0;
  Compare(a, b, 0, &fraction, &mean);
  EXPECT_GT(fraction, 0.0) << "multisampling changed no pixel";
  EXPECT_LT(mean, 4.0) << "multisampling changed the picture, not only its edges";
  const double na = CountBodyPixels(a), nb = CountBodyPixels(b);
  EXPECT_NEAR(nb / na, 1.0, 0.15);
}

TEST_F(FrameTest, LabelsAddTheTimeText) {
  const StandingCase c = Standing(0.0);
  MotionRenderer r(c.problem, c.traj, kW, kH);
  ASSERT_EQ(r.LabelWarning(), "") << "the font of fonts-dejavu-core is needed";
  Image plain, labelled;
  r.Draw(0.5, &plain);
  r.DrawLabelled(0.5, &labelled);
  double fraction = 0, mean = 0;
  Compare(plain, labelled, 60, &fraction, &mean);
  EXPECT_GT(fraction, 0.005);
}

TEST_F(FrameTest, ZmpStateShowsTheSupportPolygonAndTheCop) {
  // LF lifted: the support polygon is the triangle of the other three feet, CoP at its centroid.
  const StandingCase zmp = ZmpStanding(0.1, Formulation::kZmpVertex);
  const StandingCase srbd = Standing(0.1);
  MotionRenderer rz(zmp.problem, zmp.traj, kW, kH), rs(srbd.problem, srbd.traj, kW, kH);
  Image iz, is;
  rz.Draw(0.5, &iz);
  rs.Draw(0.5, &is);
  if (std::getenv("TOWR_DUMP_FRAMES")) WritePng("/tmp/zmp_frame_test.png", iz);
  EXPECT_GT(CountSupportPixels(iz), 150) << "no support polygon drawn";  // ~460 here
  EXPECT_GT(CountCopPixels(iz), 5) << "no CoP marker drawn";
  EXPECT_EQ(CountSupportPixels(is), 0) << "an srbd_phase frame has no support polygon";
  EXPECT_EQ(CountCopPixels(is), 0);
  // The polygon follows the stance feet: with all four feet down it covers more ground.
  const StandingCase four = ZmpStanding(0.0, Formulation::kZmpVertex);
  MotionRenderer r4(four.problem, four.traj, kW, kH);
  Image i4;
  r4.Draw(0.5, &i4);
  EXPECT_GT(CountSupportPixels(i4), 1.2 * CountSupportPixels(iz));
}

TEST(SupportPolygon, HullOfTheStanceFeetWithTheirVertices) {
  const StandingCase c = Standing(0.1);
  const TrajectorySample& s = c.traj.samples[0];
  const std::vector<Eigen::Vector2d> tri = SupportPolygon({Eigen::Vector2d::Zero()}, s);
  ASSERT_EQ(tri.size(), 3u);  // LF swings
  for (const auto& p : tri) {
    EXPECT_GT((p - s.feet[0].pos.head<2>()).norm(), 1e-6) << "the swinging foot is in the hull";
  }
  // Square feet: 4 vertices per foot; the hull of the three stance feet (RF, LH, RH at three
  // corners of a rectangle) has 5 corners (the sides along the rectangle are straight), each a
  // foot position offset by a vertex.
  const std::vector<Eigen::Vector2d> square = {{-0.05, -0.05}, {0.05, -0.05}, {0.05, 0.05},
                                               {-0.05, 0.05}};
  const std::vector<Eigen::Vector2d> hull = SupportPolygon(square, s);
  EXPECT_EQ(hull.size(), 5u);
  for (const auto& p : hull) {
    bool on_a_corner = false;
    for (size_t i = 1; i < 4; ++i) {
      for (const auto& v : square) {
        on_a_corner = on_a_corner || (p - s.feet[i].pos.head<2>() - v).norm() < 1e-12;
      }
    }
    EXPECT_TRUE(on_a_corner) << p.transpose();
  }
  TrajectorySample flight = s;
  for (auto& f : flight.feet) f.contact = false;
  EXPECT_TRUE(SupportPolygon({Eigen::Vector2d::Zero()}, flight).empty());
}

TEST(Png, RoundTrip) {
  TempDir tmp;
  Image img(7, 5);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<uint8_t>(i * 37);
  const std::string path = (tmp.path() / "x.png").string();
  WritePng(path, img);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_THROW(ReadPng((tmp.path() / "missing.png").string()), std::runtime_error);
}

TEST(ProgramInput, FeedsAProgramAndSurvivesOneThatStopsReading) {
  ProgramInput cat({"wc", "-c"});
  ASSERT_TRUE(cat.started());
  const std::string data(100000, 'x');
  EXPECT_TRUE(cat.Write(data.data(), data.size()));
  const ProgramResult r = cat.Finish();
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(std::atoi(r.output.c_str()), 100000) << r.output;
  // `true` exits without reading: writing must fail cleanly (no SIGPIPE kills this process).
  ProgramInput quits({"true"});
  ASSERT_TRUE(quits.started());
  const std::string big(1 << 22, 'y');
  bool ok = true;
  for (int i = 0; i < 8 && ok; ++i) ok = quits.Write(big.data(), big.size());
  EXPECT_FALSE(ok);
  EXPECT_EQ(quits.Finish().exit_code, 0);
  ProgramInput missing({"no-such-program-towr"});
  EXPECT_FALSE(missing.started());
  EXPECT_NE(missing.Finish().output.find("not found"), std::string::npos);
}

/// ffprobe's count of decoded video frames.
int CountVideoFrames(const std::string& file) {
  const ProgramResult r =
      RunProgram({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                  "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", file});
  EXPECT_TRUE(r.started) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return std::atoi(r.output.c_str());
}

TEST(RenderMotion, WritesFramesMp4AndGifWithTheExpectedFrameCount) {
  ASSERT_FALSE(FindProgram("ffmpeg").empty()) << "ffmpeg is a declared dependency";
  ASSERT_FALSE(FindProgram("ffprobe").empty()) << "ffprobe (package ffmpeg) is needed";
  TempDir tmp;
  const StandingCase c = Standing(0.0, 1.0);
  RenderOptions opt;
  opt.width = 160;
  opt.height = 90;
  opt.fps = 10;
  // A stale frame from an earlier rendering must disappear.
  fs::create_directories(tmp.path() / "frames");
  std::ofstream(tmp.path() / "frames" / "000099.png") << "old";
  const RenderReport rep = RenderMotion(tmp.path().string(), c.problem, c.traj, opt);
  EXPECT_EQ(rep.n_frames, 11);
  EXPECT_TRUE(rep.warnings.empty()) << rep.warnings.front();
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(tmp.path() / "frames")) {
    ++pngs;
    const Image f = ReadPng(e.path().string());
    EXPECT_EQ(f.width, 160);
    EXPECT_EQ(f.height, 90);
  }
  EXPECT_EQ(pngs, 11);
  EXPECT_FALSE(fs::exists(tmp.path() / "frames" / "000099.png"));
  ASSERT_TRUE(fs::is_regular_file(tmp.path() / "motion.mp4"));
  ASSERT_TRUE(fs::is_regular_file(tmp.path() / "motion.gif"));
  EXPECT_EQ(CountVideoFrames((tmp.path() / "motion.mp4").string()), 11);
  EXPECT_EQ(CountVideoFrames((tmp.path() / "motion.gif").string()), 11);  // 10 fps <= 15
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos)
        << "temporary file left: " << e.path();
  }
}

TEST(RenderMotion, VideoOnlyLeavesNoFramesAndRejectsOddSizes) {
  TempDir tmp;
  const StandingCase c = Standing(0.0, 0.5);
  RenderOptions opt;
  opt.width = 160;
  opt.height = 90;
  opt.fps = 10;
  opt.frames = false;
  const RenderReport rep = RenderMotion(tmp.path().string(), c.problem, c.traj, opt);
  EXPECT_EQ(rep.n_frames, 6);
  EXPECT_FALSE(fs::exists(tmp.path() / "frames"));
  EXPECT_EQ(CountVideoFrames((tmp.path() / "motion.mp4").string()), 6);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2);  // motion.mp4, motion.gif: the temporary frames folder is gone
  opt.width = 161;
  EXPECT_THROW(RenderMotion(tmp.path().string(), c.problem, c.traj, opt), std::invalid_argument);
}

TEST(RenderMotion, WithoutFfmpegWritesTheFramesAndWarns) {
  TempDir tmp;
  const StandingCase c = Standing(0.0, 0.3);
  std::ofstream(tmp.path() / "motion.mp4") << "stale video of an earlier rendering";
  RenderOptions opt;
  opt.width = 160;
  opt.height = 90;
  opt.fps = 10;
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", tmp.path().c_str(), 1);  // no ffmpeg in there
  RenderReport rep;
  EXPECT_NO_THROW(rep = RenderMotion(tmp.path().string(), c.problem, c.traj, opt));
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(rep.n_frames, 4);
  EXPECT_TRUE(fs::is_regular_file(tmp.path() / "frames" / "000003.png"));
  EXPECT_FALSE(fs::exists(tmp.path() / "motion.mp4"));
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("ffmpeg"), std::string::npos) << rep.warnings[0];
  // Plots likewise without gnuplot: a warning, nothing written.
  setenv("PATH", tmp.path().c_str(), 1);
  const PlotReport plots = WritePlots(tmp.path().string(), c.problem, c.traj);
  setenv("PATH", saved.c_str(), 1);
  EXPECT_TRUE(plots.written.empty());
  ASSERT_EQ(plots.warnings.size(), 1u);
  EXPECT_NE(plots.warnings[0].find("gnuplot-nox"), std::string::npos) << plots.warnings[0];
}

TEST(Plots, GnuplotWritesEveryPlot) {
  ASSERT_FALSE(FindProgram("gnuplot").empty()) << "gnuplot (gnuplot-nox) is a declared dependency";
  TempDir tmp;
  const StandingCase c = Standing(0.1, 1.0);
  const PlotReport rep = WritePlots(tmp.path().string(), c.problem, c.traj);
  EXPECT_TRUE(rep.warnings.empty()) << rep.warnings.front();
  ASSERT_EQ(rep.written.size(), PlotNames().size());
  for (const std::string& name : PlotNames()) {
    const Image img = ReadPng((tmp.path() / "plots" / name).string());
    EXPECT_EQ(img.width, 1000) << name;
    // Not an empty canvas: a good share of non-white pixels (axes, curves, bars).
    int ink = 0;
    for (size_t i = 0; i < img.rgb.size(); i += 3) {
      if (img.rgb[i] < 200 || img.rgb[i + 1] < 200 || img.rgb[i + 2] < 200) ++ink;
    }
    EXPECT_GT(ink, img.width * img.height / 100) << name;
  }
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path() / "plots")) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, static_cast<int>(PlotNames().size())) << "temporary files left";
}

TEST(Plots, ScriptPlotsForceImpliedAcceleration) {
  const StandingCase c = Standing(0.0, 1.0);
  const PlotScript ps = MakePlotScript(c.problem, c.traj, "d.dat", "out/", ".png");
  for (const std::string& name : PlotNames()) {
    EXPECT_NE(ps.script.find("out/" + name), std::string::npos) << name;
  }
  // Standing on four feet carrying the weight: implied acceleration m^-1 sum f - g = 0.
  std::istringstream rows(ps.data);
  std::string line;
  std::getline(rows, line);  // header comment
  std::getline(rows, line);
  std::istringstream cols(line);
  std::vector<double> v;
  double x;
  while (cols >> x) v.push_back(x);
  ASSERT_GE(v.size(), 13u);
  EXPECT_NEAR(v[12], 0.0, 1e-5);  // column 13: implied a_z
}

TEST(Plots, TopDownIsWrittenForZmpResultsAndNotForSrbd) {
  ASSERT_FALSE(FindProgram("gnuplot").empty()) << "gnuplot (gnuplot-nox) is a declared dependency";
  for (const Formulation f : {Formulation::kZmpVertex, Formulation::kZmpFootholds}) {
    SCOPED_TRACE(FormulationName(f));
    TempDir tmp;
    const StandingCase c = ZmpStanding(0.1, f);
    const std::vector<std::string> names = PlotNames(c.problem);
    EXPECT_NE(std::find(names.begin(), names.end(), "topdown.png"), names.end());
    const PlotReport rep = WritePlots(tmp.path().string(), c.problem, c.traj);
    EXPECT_TRUE(rep.warnings.empty()) << rep.warnings.front();
    EXPECT_NE(std::find(rep.written.begin(), rep.written.end(), "plots/topdown.png"),
              rep.written.end());
    const Image img = ReadPng((tmp.path() / "plots" / "topdown.png").string());
    EXPECT_EQ(img.width, 1000);
    int ink = 0;
    for (size_t i = 0; i < img.rgb.size(); i += 3) {
      if (img.rgb[i] < 200 || img.rgb[i + 1] < 200 || img.rgb[i + 2] < 200) ++ink;
    }
    EXPECT_GT(ink, img.width * img.height / 100);
  }
  TempDir tmp;
  const StandingCase srbd = Standing(0.1);
  const std::vector<std::string> names = PlotNames(srbd.problem);
  EXPECT_EQ(std::find(names.begin(), names.end(), "topdown.png"), names.end());
  const PlotReport rep = WritePlots(tmp.path().string(), srbd.problem, srbd.traj);
  EXPECT_EQ(rep.written.size(), PlotNames().size());
  EXPECT_FALSE(fs::exists(tmp.path() / "plots" / "topdown.png"));
}

TEST(Plots, TopDownDataHoldsTheSupportPolygonCopAndFootholds) {
  const StandingCase c = ZmpStanding(0.1, Formulation::kZmpFootholds);
  const PlotScript ps = MakePlotScript(c.problem, c.traj, "d.dat", "out/", ".png");
  EXPECT_NE(ps.script.find("out/topdown.png"), std::string::npos);
  EXPECT_NE(ps.script.find("set size ratio -1"), std::string::npos) << "axes equal in scale";
  // Data blocks (indices) are separated by two blank lines.
  std::vector<std::string> blocks;
  size_t start = 0;
  for (size_t pos; (pos = ps.data.find("\n\n\n", start)) != std::string::npos;
       start = pos + 3) {
    blocks.push_back(ps.data.substr(start, pos + 1 - start));
  }
  ASSERT_GE(blocks.size(), 8u);  // samples, nodes, polygons, CoM, CoP, ZMP, 2 x footholds
  auto rows = [](const std::string& block) {
    std::vector<std::vector<double>> out;
    std::istringstream in(block);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream cols(line);
      std::vector<double> v;
      std::string word;
      while (cols >> word) v.push_back(std::strtod(word.c_str(), nullptr));
      out.push_back(v);
    }
    return out;
  };
  // The one support polygon (the state never changes): the three stance feet, closed.
  const auto poly = rows(blocks[2]);
  ASSERT_EQ(poly.size(), 4u);
  EXPECT_EQ(poly.front(), poly.back());
  const auto& feet = c.traj.samples[0].feet;
  for (size_t k = 0; k < 3; ++k) {
    bool stance_foot = false;
    for (size_t i = 1; i < 4; ++i) {
      stance_foot = stance_foot || (Eigen::Vector2d(poly[k][0], poly[k][1]) -
                                    feet[i].pos.head<2>()).norm() < 1e-6;
    }
    EXPECT_TRUE(stance_foot) << poly[k][0] << " " << poly[k][1];
  }
  // CoP every sample at the centroid; the initial footholds are the four feet.
  const auto cop = rows(blocks[4]);
  ASSERT_EQ(cop.size(), c.traj.samples.size());
  EXPECT_NEAR(cop[0][0], c.traj.samples[0].cop.x(), 1e-6);
  EXPECT_NEAR(cop[0][1], c.traj.samples[0].cop.y(), 1e-6);
  EXPECT_EQ(rows(blocks[6]).size(), 4u);
  // srbd_phase: no top view in the script.
  const StandingCase srbd = Standing(0.1);
  EXPECT_EQ(MakePlotScript(srbd.problem, srbd.traj, "d.dat", "out/", ".png")
                .script.find("topdown"),
            std::string::npos);
}

/// Runs the towr-cli binary; returns the exit code.
int RunCli(const std::string& args, std::string* err = nullptr) {
  const std::string errfile =
      fs::temp_directory_path() / ("towr_render_cli_" + std::to_string(getpid()) + ".err");
  const std::string cmd = "'" + std::string(TOWR_CLI_PATH) + "' " + args + " >/dev/null 2>'" +
                          errfile + "' </dev/null";
  const int status = std::system(cmd.c_str());
  if (err) {
    std::ifstream in(errfile);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  fs::remove(errfile);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RenderCli, ReRendersAResultDirectoryFromItsFiles) {
  TempDir tmp;
  const StandingCase c = Standing(0.0, 0.5);
  const fs::path d = tmp.path();
  WriteFileAtomic((d / "trajectory.csv").string(), TrajectoryToCsv(c.traj));
  WriteFileAtomic((d / "phases.csv").string(), PhasesToCsv(c.traj));
  WriteFileAtomic((d / "problem.yaml").string(), ProblemToYaml(c.problem));
  std::string err;
  EXPECT_EQ(RunCli("render '" + d.string() + "' --frames --fps 10 --size 160x90 -q", &err), 0)
      << err;
  EXPECT_TRUE(fs::is_regular_file(d / "frames" / "000005.png"));
  EXPECT_FALSE(fs::exists(d / "frames" / "000006.png"));
  EXPECT_FALSE(fs::exists(d / "motion.mp4"));  // only what was asked for
  EXPECT_EQ(ReadPng((d / "frames" / "000000.png").string()).width, 160);

  fs::remove_all(d / "frames");
  EXPECT_EQ(RunCli("render '" + d.string() + "' --draw-only --size 160x90 -q", &err), 0) << err;
  EXPECT_FALSE(fs::exists(d / "frames"));  // the benchmark mode writes nothing
  EXPECT_FALSE(fs::exists(d / "plots"));

  EXPECT_EQ(RunCli("render '" + d.string() + "' --size 161x90", &err), 2);
  EXPECT_NE(err.find("even"), std::string::npos) << err;
  EXPECT_EQ(RunCli("render '" + d.string() + "' --view sideways", &err), 2);
  EXPECT_NE(err.find("three_quarter"), std::string::npos) << err;
  EXPECT_EQ(RunCli("render '" + (d / "nope").string() + "'", &err), 2);
  fs::remove(d / "trajectory.csv");
  EXPECT_EQ(RunCli("render '" + d.string() + "'", &err), 2);
  EXPECT_NE(err.find("trajectory.csv"), std::string::npos) << err;
}

TEST(RenderCli, ZmpResultGetsTheTopViewAndPolygonFramesFromItsFiles) {
  // footholds_stance (zmp_footholds, no step: the body shifts over four feet) solves in
  // milliseconds; `render DIR` reads the formulation from problem.yaml and the CoP from
  // trajectory.csv.
  TempDir tmp;
  const fs::path d = tmp.path() / "out";
  std::string err;
  ASSERT_EQ(RunCli("solve '" + std::string(TOWR_SOURCE_DIR) +
                       "/problems/footholds_stance.yaml' -o '" + d.string() +
                       "' --no-render -q",
                   &err),
            0)
      << err;
  EXPECT_EQ(RunCli("render '" + d.string() + "' --plots --frames --fps 2 --size 320x180 -q",
                   &err),
            0)
      << err;
  EXPECT_TRUE(fs::is_regular_file(d / "plots" / "topdown.png"));
  const Image frame = ReadPng((d / "frames" / "000001.png").string());
  EXPECT_GT(CountSupportPixels(frame), 150);
}

}  // namespace
}  // namespace towr
