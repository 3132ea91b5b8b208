#pragma once
// The picture of a motion plan, independent of OpenGL: which meshes exist (terrain, body,
// CoM path, footholds, unit primitives) and, for any time t, where each is drawn (robot pose,
// legs by two-link inverse kinematics, feet coloured by contact, force arrows, camera).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "output/trajectory.h"
#include "problem/problem.h"
#include "render/draw_list.h"
#include "render/mesh.h"

namespace towr {

class Terrain;

/// Camera placement relative to the (smoothed) base.
enum class CameraView { kThreeQuarter, kSide, kFront, kTop };
/// Name table: three_quarter, side, front, top.
const std::vector<std::pair<CameraView, std::string>>& CameraViewNames();

/// Colours (linear RGB 0..1) of the picture; tests look for kBodyColor pixels.
struct SceneColors {
  static constexpr float kBody[3] = {0.95f, 0.50f, 0.10f};      ///< orange
  static constexpr float kLeg[3] = {0.22f, 0.24f, 0.28f};       ///< dark grey
  static constexpr float kStanceFoot[3] = {0.10f, 0.70f, 0.25f};  ///< green
  static constexpr float kSwingFoot[3] = {0.45f, 0.65f, 0.95f};   ///< light blue
  static constexpr float kForce[3] = {0.85f, 0.08f, 0.12f};     ///< red
  static constexpr float kFoothold[3] = {0.95f, 0.80f, 0.10f};  ///< yellow
  static constexpr float kComPath[3] = {0.15f, 0.30f, 0.85f};   ///< blue
  static constexpr float kTerrain[3] = {0.80f, 0.79f, 0.74f};   ///< light stone
  /// zmp_* results only: the support polygon (a fill half-way between teal and the terrain,
  /// with the terrain's grid drawn on it, so it reads as translucent; a darker teal outline)
  /// and the CoP marker.
  static constexpr float kSupportFill[3] = {0.40f, 0.74f, 0.74f};     ///< light teal
  static constexpr float kSupportOutline[3] = {0.05f, 0.45f, 0.50f};  ///< dark teal
  static constexpr float kCop[3] = {0.80f, 0.10f, 0.75f};             ///< magenta
};

/// Where the knee is for a two-link leg from `hip` to `foot` with link lengths l1 (thigh) and
/// l2 (shank), bent towards `bend` (a direction; its component along hip->foot is ignored).
/// Out of reach (|foot - hip| >= l1 + l2), the leg is straight: the knee is on the line at l1
/// from the hip (the foot is then drawn where it is; the shank is stretched to it). Too close
/// (< |l1 - l2|) the knee is placed as for the shortest reachable distance.
Eigen::Vector3d TwoLinkKnee(const Eigen::Vector3d& hip, const Eigen::Vector3d& foot, double l1,
                            double l2, const Eigen::Vector3d& bend);

/// The robot's state at time t, interpolated linearly between trajectory samples (contact:
/// from the nearer sample). t is clamped to the trajectory's time range.
TrajectorySample InterpolateSample(const Trajectory& traj, double t);

/// The support polygon of a sample: the convex hull (counter-clockwise, world xy) of the
/// vertices `foot_vertices` (foot frame, drawn unrotated: foot yaw is not in the output files)
/// of every foot in contact. 1 point (one point foot), 2 (a line contact) or more; empty when
/// no foot is in contact.
std::vector<Eigen::Vector2d> SupportPolygon(const std::vector<Eigen::Vector2d>& foot_vertices,
                                            const TrajectorySample& s);

/// Mesh handles returned by the renderer for the scene's meshes (same order as Meshes()).
struct SceneMeshHandles {
  int terrain = -1, body = -1, com_path = -1, footholds = -1, sphere = -1, cylinder = -1,
      cone = -1, triangle = -1;
};

class MotionScene {
 public:
  /// Builds the static meshes. The body is `problem.robot.visual.mesh` when set (read with
  /// assimp; throws std::runtime_error if it cannot be read), else a box of visual.body_size.
  /// Throws std::invalid_argument if the trajectory is empty or its feet do not match the robot.
  MotionScene(const Problem& problem, const Trajectory& trajectory);
  ~MotionScene();

  /// The meshes to upload, in the order of SceneMeshHandles' fields.
  std::vector<const TriMesh*> Meshes() const;

  /// Everything drawn at time t from `view`; the camera follows the base smoothly (a centred
  /// moving average of the base position over +-0.5 s, so it neither lags nor jitters).
  /// For a result with CoP columns (zmp_vertex, zmp_footholds) also the support polygon of the
  /// feet in contact (SupportPolygon, on the ground) and the CoP as a small marker.
  DrawList FrameAt(double t, CameraView view, const SceneMeshHandles& h) const;

  double t_begin() const;
  double t_end() const;
  const Trajectory& trajectory() const { return trajectory_; }
  const Problem& problem() const { return problem_; }

 private:
  Eigen::Vector3d SmoothedBase(double t) const;

  Problem problem_;
  Trajectory trajectory_;
  std::unique_ptr<Terrain> terrain_;
  TriMesh terrain_mesh_, body_mesh_, com_path_mesh_, footholds_mesh_, sphere_, cylinder_, cone_,
      triangle_;
  double scale_ = 1.0;  ///< [m] robot size: sets radii, arrow lengths, camera distance
};

}  // namespace towr
