#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formulations/zmp_footholds/support_polygon.h"
#include "math/euler_zyx.h"
#include "render/mesh_loader.h"
#include "terrain/terrain.h"

namespace towr {

constexpr float SceneColors::kBody[3];
constexpr float SceneColors::kLeg[3];
constexpr float SceneColors::kStanceFoot[3];
constexpr float SceneColors::kSwingFoot[3];
constexpr float SceneColors::kForce[3];
constexpr float SceneColors::kFoothold[3];
constexpr float SceneColors::kComPath[3];
constexpr float SceneColors::kTerrain[3];
constexpr float SceneColors::kSupportFill[3];
constexpr float SceneColors::kSupportOutline[3];
constexpr float SceneColors::kCop[3];

namespace {

Eigen::Vector3f Color(const float c[3]) { return Eigen::Vector3f(c[0], c[1], c[2]); }

constexpr double kPi = 3.14159265358979323846;

/// The triangle (0,0,0), (1,0,0), (0,1,0) with normal +z: any triangle a, b, c is its image
/// under the affine map with columns b - a, c - a, n and translation a.
TriMesh MakeUnitTriangle() {
  TriMesh m;
  m.positions = {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0)};
  m.normals.assign(3, Eigen::Vector3f::UnitZ());
  m.indices = {0, 1, 2};
  return m;
}

}  // namespace

const std::vector<std::pair<CameraView, std::string>>& CameraViewNames() {
  static const std::vector<std::pair<CameraView, std::string>> kNames = {
      {CameraView::kThreeQuarter, "three_quarter"},
      {CameraView::kSide, "side"},
      {CameraView::kFront, "front"},
      {CameraView::kTop, "top"}};
  return kNames;
}

Eigen::Vector3d TwoLinkKnee(const Eigen::Vector3d& hip, const Eigen::Vector3d& foot, double l1,
                            double l2, const Eigen::Vector3d& bend) {
  const Eigen::Vector3d d = foot - hip;
  const double len = d.norm();
  if (len < 1e-9) return hip + l1 * bend.normalized();
  const Eigen::Vector3d u = d / len;
  if (len >= l1 + l2) return hip + l1 * u;  // out of reach: straight
  const double r = std::max(len, std::abs(l1 - l2) + 1e-9);
  // Law of cosines: distance a along u from the hip to the knee's foot point, height h.
  const double a = (l1 * l1 - l2 * l2 + r * r) / (2 * r);
  const double h = std::sqrt(std::max(l1 * l1 - a * a, 0.0));
  Eigen::Vector3d w = bend - bend.dot(u) * u;
  if (w.norm() < 1e-9) {  // bend direction along the leg: pick any perpendicular
    w = u.unitOrthogonal();
  }
  w.normalize();
  return hip + a * u + h * w;
}

TrajectorySample InterpolateSample(const Trajectory& traj, double t) {
  const auto& s = traj.samples;
  if (s.empty()) throw std::invalid_argument("InterpolateSample: empty trajectory");
  if (t <= s.front().t) return s.front();
  if (t >= s.back().t) return s.back();
  const auto it = std::upper_bound(s.begin(), s.end(), t,
                                   [](double v, const TrajectorySample& x) { return v < x.t; });
  const TrajectorySample& b = *it;
  const TrajectorySample& a = *(it - 1);
  const double dt = b.t - a.t;
  const double w = dt > 0 ? (t - a.t) / dt : 0.0;
  TrajectorySample out = w < 0.5 ? a : b;
  out.t = t;
  auto mix = [w](const Eigen::Vector3d& p, const Eigen::Vector3d& q) { return p + w * (q - p); };
  out.base_pos = mix(a.base_pos, b.base_pos);
  out.base_rpy = mix(a.base_rpy, b.base_rpy);  // small steps: no angle wrap between samples
  out.base_lin_vel = mix(a.base_lin_vel, b.base_lin_vel);
  out.base_ang_vel = mix(a.base_ang_vel, b.base_ang_vel);
  out.base_lin_acc = mix(a.base_lin_acc, b.base_lin_acc);
  out.base_ang_acc = mix(a.base_ang_acc, b.base_ang_acc);
  for (size_t i = 0; i < out.feet.size() && i < a.feet.size() && i < b.feet.size(); ++i) {
    out.feet[i].pos = mix(a.feet[i].pos, b.feet[i].pos);
    out.feet[i].vel = mix(a.feet[i].vel, b.feet[i].vel);
    out.feet[i].force = mix(a.feet[i].force, b.feet[i].force);
  }
  out.cop = a.cop + w * (b.cop - a.cop);
  return out;
}

std::vector<Eigen::Vector2d> SupportPolygon(const std::vector<Eigen::Vector2d>& foot_vertices,
                                            const TrajectorySample& s) {
  std::vector<Eigen::Vector2d> points;
  for (const FootSample& f : s.feet) {
    if (!f.contact) continue;
    if (foot_vertices.empty()) points.push_back(f.pos.head<2>());
    for (const Eigen::Vector2d& v : foot_vertices) points.push_back(f.pos.head<2>() + v);
  }
  std::vector<Eigen::Vector2d> hull;
  for (int i : ConvexHullCcw(points)) hull.push_back(points[i]);
  return hull;
}

MotionScene::MotionScene(const Problem& problem, const Trajectory& trajectory)
    : problem_(problem), trajectory_(trajectory) {
  if (trajectory_.samples.empty()) throw std::invalid_argument("the trajectory has no samples");
  const RobotModel& robot = problem_.robot;
  const size_t n_feet = robot.feet.size();
  for (const auto& s : trajectory_.samples) {
    if (s.feet.size() != n_feet) {
      throw std::invalid_argument("the trajectory has " + std::to_string(s.feet.size()) +
                                  " feet, the robot '" + robot.name + "' has " +
                                  std::to_string(n_feet));
    }
  }
  terrain_ = MakeTerrain(problem_.terrain);

  // Robot size for radii, arrows and the camera distance.
  const RobotVisual& vis = robot.visual;
  double spread_x = 0, spread_y = 0;
  for (const auto& f : robot.feet) {
    spread_x = std::max(spread_x, 2 * std::abs(f.nominal_B.x()));
    spread_y = std::max(spread_y, 2 * std::abs(f.nominal_B.y()));
  }
  scale_ = std::max({vis.body_size.x(), vis.body_size.y(), spread_x, spread_y,
                     robot.NominalHeight(), 0.2});

  // Terrain: the motion's xy extent plus margins (the camera looks ahead and to the side).
  Eigen::Vector2d lo = trajectory_.samples.front().base_pos.head<2>(), hi = lo;
  for (const auto& s : trajectory_.samples) {
    lo = lo.cwiseMin(s.base_pos.head<2>());
    hi = hi.cwiseMax(s.base_pos.head<2>());
    for (const auto& f : s.feet) {
      lo = lo.cwiseMin(f.pos.head<2>());
      hi = hi.cwiseMax(f.pos.head<2>());
    }
  }
  const double margin = 3.0 + 3.0 * scale_;
  const double x0 = lo.x() - margin, x1 = hi.x() + margin;
  const double y0 = lo.y() - margin, y1 = hi.y() + margin;
  terrain_mesh_ = MakeTerrainMesh(*terrain_, x0, x1, y0, y1);

  if (!vis.mesh.empty()) {
    body_mesh_ = LoadRobotMesh(vis.mesh);
  } else {
    body_mesh_ = MakeBox(vis.body_size.cast<float>());
  }

  // CoM path every ~20 ms, lifted by nothing: it runs through the body and below/above it.
  std::vector<Eigen::Vector3f> path;
  double last_t = -1e9;
  for (const auto& s : trajectory_.samples) {
    if (s.t - last_t < 0.02 - 1e-9 && &s != &trajectory_.samples.back()) continue;
    path.push_back(s.base_pos.cast<float>());
    last_t = s.t;
  }
  com_path_mesh_ = MakeTube(path, static_cast<float>(0.012 * scale_), 8);

  // Footholds: a flat disc on the ground, aligned with the terrain normal, per stance phase.
  const TriMesh disc = MakeCylinder(24);
  for (const PhaseRecord& ph : trajectory_.phases) {
    if (!ph.contact) continue;
    const Eigen::Vector3d p = ph.foothold;
    const Eigen::Vector3d n = terrain_->Normal(p.x(), p.y());
    const float r = static_cast<float>(0.045 * scale_);
    Eigen::Affine3f T = SegmentTransform(p.cast<float>() - 0.002f * n.cast<float>(),
                                         p.cast<float>() + 0.004f * n.cast<float>(), r);
    footholds_mesh_.Append(disc, T);
  }
  sphere_ = MakeSphere(24, 12);
  cylinder_ = MakeCylinder(20);
  cone_ = MakeCone(20);
  triangle_ = MakeUnitTriangle();
}

MotionScene::~MotionScene() = default;

std::vector<const TriMesh*> MotionScene::Meshes() const {
  return {&terrain_mesh_, &body_mesh_, &com_path_mesh_, &footholds_mesh_,
          &sphere_,       &cylinder_,  &cone_,     &triangle_};
}

double MotionScene::t_begin() const { return trajectory_.samples.front().t; }
double MotionScene::t_end() const { return trajectory_.samples.back().t; }

Eigen::Vector3d MotionScene::SmoothedBase(double t) const {
  constexpr int kN = 21;
  constexpr double kHalfWindow = 0.5;  // [s]
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < kN; ++k) {
    const double tk = t - kHalfWindow + 2 * kHalfWindow * k / (kN - 1);
    sum += InterpolateSample(trajectory_, tk).base_pos;
  }
  return sum / kN;
}

DrawList MotionScene::FrameAt(double t, CameraView view, const SceneMeshHandles& h) const {
  const RobotModel& robot = problem_.robot;
  const RobotVisual& vis = robot.visual;
  const TrajectorySample s = InterpolateSample(trajectory_, t);
  const Eigen::Matrix3d w_R_b = EulerZyx(s.base_rpy).R;
  DrawList list;

  // Camera: around the smoothed base, aimed a little below it so the feet are in the picture.
  const Eigen::Vector3d centre = SmoothedBase(t);
  Eigen::Vector3f target = centre.cast<float>();
  target.z() -= static_cast<float>(0.35 * robot.NominalHeight());
  double az = 0, el = 0;  // azimuth from -y towards +x, elevation [rad]
  double dist = 0.8 + 2.6 * scale_;
  switch (view) {
    case CameraView::kThreeQuarter: az = 35 * kPi / 180; el = 20 * kPi / 180; break;
    case CameraView::kSide: az = 0; el = 6 * kPi / 180; break;
    case CameraView::kFront: az = 90 * kPi / 180; el = 15 * kPi / 180; break;
    case CameraView::kTop: az = 0; el = 80 * kPi / 180; dist *= 1.2; break;
  }
  const Eigen::Vector3d dir(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el),
                            std::sin(el));
  list.camera.target = target;
  list.camera.eye = target + static_cast<float>(dist) * dir.cast<float>();
  list.camera.fov_y_deg = 40.f;
  list.fog_start = static_cast<float>(1.8 * dist);
  list.fog_end = static_cast<float>(5.0 * dist);

  // Static scenery.
  DrawItem terrain{h.terrain, Eigen::Affine3f::Identity(), Color(SceneColors::kTerrain), true,
                   0.0f};
  list.items.push_back(terrain);
  list.items.push_back({h.footholds, Eigen::Affine3f::Identity(), Color(SceneColors::kFoothold),
                        false, 0.1f});
  list.items.push_back({h.com_path, Eigen::Affine3f::Identity(), Color(SceneColors::kComPath),
                        false, 0.3f});

  // Support polygon and CoP (zmp_* results): on the ground, under the feet and the body.
  if (s.has_cop) {
    const std::vector<Eigen::Vector2d> poly = SupportPolygon(robot.foot_vertices, s);
    const double lift = 0.004;  // [m] above the terrain: no depth fighting with it
    auto ground = [&](const Eigen::Vector2d& p, double above) {
      return Eigen::Vector3d(p.x(), p.y(), terrain_->Height(p.x(), p.y()) + above);
    };
    if (poly.size() >= 3) {  // a fan of triangles from the first vertex (convex polygon)
      const Eigen::Vector3f a = ground(poly[0], lift).cast<float>();
      for (size_t k = 1; k + 1 < poly.size(); ++k) {
        const Eigen::Vector3f b = ground(poly[k], lift).cast<float>();
        const Eigen::Vector3f c = ground(poly[k + 1], lift).cast<float>();
        Eigen::Affine3f T = Eigen::Affine3f::Identity();
        T.linear().col(0) = b - a;
        T.linear().col(1) = c - a;
        T.linear().col(2) = (b - a).cross(c - a).normalized();
        T.translation() = a;
        list.items.push_back({h.triangle, T, Color(SceneColors::kSupportFill), true, 0.0f});
      }
    }
    if (poly.size() >= 2) {  // the outline (a line contact is only its segment)
      const double r = 0.006 * scale_;
      const size_t edges = poly.size() == 2 ? 1 : poly.size();
      for (size_t k = 0; k < edges; ++k) {
        list.items.push_back(
            {h.cylinder,
             SegmentTransform(ground(poly[k], lift).cast<float>(),
                              ground(poly[(k + 1) % poly.size()], lift).cast<float>(),
                              static_cast<float>(r)),
             Color(SceneColors::kSupportOutline), false, 0.1f});
      }
    }
    // CoP: a flat disc on the ground with a small sphere on it.
    const double r_cop = 0.04 * scale_;
    list.items.push_back({h.cylinder,
                          SegmentTransform(ground(s.cop, 0.0).cast<float>(),
                                           ground(s.cop, 2 * lift).cast<float>(),
                                           static_cast<float>(r_cop)),
                          Color(SceneColors::kCop), false, 0.2f});
    Eigen::Affine3f T = Eigen::Affine3f::Identity();
    T.translation() = ground(s.cop, 0.5 * r_cop).cast<float>();
    T.linear() *= static_cast<float>(0.6 * r_cop);
    list.items.push_back({h.sphere, T, Color(SceneColors::kCop), false, 0.4f});
  }

  // Body.
  Eigen::Affine3f base = Eigen::Affine3f::Identity();
  base.linear() = w_R_b.cast<float>();
  base.translation() = s.base_pos.cast<float>();
  Eigen::Affine3f body = base;
  if (!vis.mesh.empty()) {
    body.translate(vis.mesh_offset.cast<float>());
    body.scale(static_cast<float>(vis.mesh_scale));
  }
  list.items.push_back({h.body, body, Color(SceneColors::kBody), false, 0.35f});

  auto sphere_at = [&](const Eigen::Vector3d& p, double r, const float* c) {
    Eigen::Affine3f T = Eigen::Affine3f::Identity();
    T.translation() = p.cast<float>();
    T.linear() *= static_cast<float>(r);
    list.items.push_back({h.sphere, T, Color(c), false, 0.4f});
  };
  auto segment = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                     const float* c) {
    list.items.push_back({h.cylinder,
                          SegmentTransform(a.cast<float>(), b.cast<float>(), static_cast<float>(r)),
                          Color(c), false, 0.3f});
  };

  // Legs, feet and forces.
  const double leg_r = 0.03 * scale_;
  const double weight = robot.mass * kGravity;
  for (size_t i = 0; i < robot.feet.size(); ++i) {
    const FootModel& foot_model = robot.feet[i];
    const FootSample& foot = s.feet[i];
    const Eigen::Vector3d hip_B(foot_model.nominal_B.x(), foot_model.nominal_B.y(), 0.0);
    const Eigen::Vector3d hip = s.base_pos + w_R_b * hip_B;
    const double nx = foot_model.nominal_B.x();
    // Knees point towards the body's middle (front legs back, hind legs forward); a leg under
    // the CoM (biped, hopper) bends its knee forward.
    const double sign = std::abs(nx) > 0.05 ? (nx > 0 ? -1.0 : 1.0) : 1.0;
    const Eigen::Vector3d bend = sign * w_R_b.col(0);
    const Eigen::Vector3d knee =
        TwoLinkKnee(hip, foot.pos, vis.leg_lengths.x(), vis.leg_lengths.y(), bend);
    sphere_at(hip, 1.5 * leg_r, SceneColors::kLeg);
    segment(hip, knee, leg_r, SceneColors::kLeg);
    sphere_at(knee, 1.2 * leg_r, SceneColors::kLeg);
    segment(knee, foot.pos, 0.8 * leg_r, SceneColors::kLeg);
    sphere_at(foot.pos, 1.8 * leg_r,
              foot.contact ? SceneColors::kStanceFoot : SceneColors::kSwingFoot);

    // Force arrow: the robot's weight is drawn as long as its standing height.
    const double f = foot.force.norm();
    if (f > 0.01 * weight) {
      const double len = f / weight * std::max(robot.NominalHeight(), 0.2);
      const Eigen::Vector3d u = foot.force / f;
      const double head = std::min(0.12 * scale_, 0.5 * len);
      const Eigen::Vector3d start = foot.pos + 1.8 * leg_r * u;
      const Eigen::Vector3d tip = start + len * u;
      const Eigen::Vector3d neck = tip - head * u;
      segment(start, neck, 0.9 * leg_r, SceneColors::kForce);
      list.items.push_back({h.cone,
                            SegmentTransform(neck.cast<float>(), tip.cast<float>(),
                                             static_cast<float>(2.2 * leg_r)),
                            Color(SceneColors::kForce), false, 0.3f});
    }
  }
  return list;
}

}  // namespace towr
