#include "terrain/terrain.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "terrain/heightmap.h"
#include "terrain/terrain_shapes.h"

namespace towr {

const std::vector<std::pair<TerrainType, std::string>>& TerrainTypeNames() {
  static const std::vector<std::pair<TerrainType, std::string>> kNames = {
      {TerrainType::kFlat, "flat"},           {TerrainType::kBlock, "block"},
      {TerrainType::kStairs, "stairs"},       {TerrainType::kGap, "gap"},
      {TerrainType::kSlope, "slope"},         {TerrainType::kChimney, "chimney"},
      {TerrainType::kChimneyLR, "chimney_lr"}, {TerrainType::kHeightmap, "heightmap"},
  };
  return kNames;
}

std::string TerrainTypeName(TerrainType t) {
  for (const auto& entry : TerrainTypeNames()) {
    if (entry.first == t) return entry.second;
  }
  throw std::invalid_argument("TerrainTypeName: unknown terrain type " +
                              std::to_string(static_cast<int>(t)));
}

TerrainConfig DefaultTerrainConfig(TerrainType t) {
  TerrainConfig c;  // member initializers hold the generic defaults
  c.type = t;
  c.friction = 0.5;
  switch (t) {
    case TerrainType::kFlat:
      c.height = 0.0;
      break;
    case TerrainType::kBlock:
      c.start = 0.7;
      c.length = 3.5;
      c.height = 0.5;
      c.ramp = 0.03;
      break;
    case TerrainType::kStairs:
      c.start = 1.0;
      c.step_width = 0.4;
      c.step_heights = {0.2, 0.4};
      c.top_width = 1.0;
      break;
    case TerrainType::kGap:
      c.start = 1.0;
      c.width = 0.5;
      c.depth = 1.5;
      break;
    case TerrainType::kSlope:
      c.start = 1.0;
      c.up_length = 1.0;
      c.down_length = 1.0;
      c.height = 0.7;
      break;
    case TerrainType::kChimney:
      c.start = 1.0;
      c.length = 1.5;
      c.y_start = 0.5;
      c.slope = 3.0;
      break;
    case TerrainType::kChimneyLR:
      c.start = 0.5;
      c.length = 1.0;
      c.y_start = 0.5;
      c.slope = 2.0;
      break;
    case TerrainType::kHeightmap:
      break;  // header defaults; `file` must be given by the user
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// Normal and tangent basis.

namespace {

/// Derivative of v = u/|u| given du (3x2): (I - v v^T) du / |u|.
Eigen::Matrix<double, 3, 2> UnitVectorJacobian(const Eigen::Vector3d& u,
                                               const Eigen::Matrix<double, 3, 2>& du) {
  const double norm = u.norm();
  const Eigen::Vector3d v = u / norm;
  return (Eigen::Matrix3d::Identity() - v * v.transpose()) * du / norm;
}

/// Unnormalized tangent (1, 0, h_x).
Eigen::Vector3d TangentXUnnormalized(const Eigen::Vector2d& grad) {
  return Eigen::Vector3d(1.0, 0.0, grad.x());
}

/// Derivative of (1, 0, h_x) w.r.t. x, y: rows 0, 1 zero, row 2 = (h_xx, h_xy).
Eigen::Matrix<double, 3, 2> TangentXUnnormalizedJacobian(const Eigen::Matrix2d& hess) {
  Eigen::Matrix<double, 3, 2> d = Eigen::Matrix<double, 3, 2>::Zero();
  d.row(2) = hess.row(0);
  return d;
}

}  // namespace

Eigen::Vector3d Terrain::NormalUnnormalized(double x, double y) const {
  const Eigen::Vector2d g = Gradient(x, y);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0);
}

Eigen::Matrix<double, 3, 2> Terrain::NormalUnnormalizedJacobian(double x, double y) const {
  Eigen::Matrix<double, 3, 2> d = Eigen::Matrix<double, 3, 2>::Zero();
  d.topRows<2>() = -Hessian(x, y);
  return d;
}

Eigen::Vector3d Terrain::Normal(double x, double y) const {
  return NormalUnnormalized(x, y).normalized();
}

Eigen::Vector3d Terrain::TangentX(double x, double y) const {
  return TangentXUnnormalized(Gradient(x, y)).normalized();
}

Eigen::Vector3d Terrain::TangentY(double x, double y) const {
  return Normal(x, y).cross(TangentX(x, y));
}

Eigen::Matrix<double, 3, 2> Terrain::NormalJacobian(double x, double y) const {
  return UnitVectorJacobian(NormalUnnormalized(x, y), NormalUnnormalizedJacobian(x, y));
}

Eigen::Matrix<double, 3, 2> Terrain::TangentXJacobian(double x, double y) const {
  return UnitVectorJacobian(TangentXUnnormalized(Gradient(x, y)),
                            TangentXUnnormalizedJacobian(Hessian(x, y)));
}

Eigen::Matrix<double, 3, 2> Terrain::TangentYJacobian(double x, double y) const {
  const Eigen::Vector3d n = Normal(x, y);
  const Eigen::Vector3d t1 = TangentX(x, y);
  const Eigen::Matrix<double, 3, 2> dn = NormalJacobian(x, y);
  const Eigen::Matrix<double, 3, 2> dt1 = TangentXJacobian(x, y);
  Eigen::Matrix<double, 3, 2> d;
  for (int c = 0; c < 2; ++c) {
    const Eigen::Vector3d dn_c = dn.col(c);
    const Eigen::Vector3d dt1_c = dt1.col(c);
    d.col(c) = dn_c.cross(t1) + n.cross(dt1_c);
  }
  return d;
}

// ---------------------------------------------------------------------------------------------
// Factory with parameter validation.

namespace {

/// Throws std::invalid_argument "terrain <type>: <field> must be <what>, got <value>".
void Require(bool ok, const std::string& type, const std::string& field, const std::string& what,
             double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << "terrain " << type << ": " << field << " must be " << what << ", got " << value;
  throw std::invalid_argument(msg.str());
}

void RequireFinite(const std::string& type, const std::string& field, double value) {
  Require(std::isfinite(value), type, field, "finite", value);
}

void RequirePositive(const std::string& type, const std::string& field, double value) {
  Require(std::isfinite(value) && value > 0.0, type, field, "> 0", value);
}

}  // namespace

std::unique_ptr<Terrain> MakeTerrain(const TerrainConfig& c) {
  const std::string type = TerrainTypeName(c.type);
  Require(std::isfinite(c.friction) && c.friction >= 0.0, type, "friction", ">= 0", c.friction);
  switch (c.type) {
    case TerrainType::kFlat:
      RequireFinite(type, "height", c.height);
      return std::make_unique<FlatTerrain>(c.height, c.friction);
    case TerrainType::kBlock:
      RequireFinite(type, "start", c.start);
      RequirePositive(type, "length", c.length);
      RequireFinite(type, "height", c.height);
      Require(std::isfinite(c.ramp) && c.ramp >= 0.0, type, "ramp", ">= 0", c.ramp);
      Require(c.ramp <= c.length, type, "ramp", "<= length (" + std::to_string(c.length) + ")",
              c.ramp);
      return std::make_unique<BlockTerrain>(c.start, c.length, c.height, c.ramp, c.friction);
    case TerrainType::kStairs:
      RequireFinite(type, "start", c.start);
      RequirePositive(type, "step_width", c.step_width);
      RequirePositive(type, "top_width", c.top_width);
      if (c.step_heights.empty()) {
        throw std::invalid_argument("terrain stairs: step_heights must not be empty");
      }
      for (size_t k = 0; k < c.step_heights.size(); ++k) {
        RequireFinite(type, "step_heights[" + std::to_string(k) + "]", c.step_heights[k]);
      }
      return std::make_unique<StairsTerrain>(c.start, c.step_width, c.step_heights, c.top_width,
                                             c.friction);
    case TerrainType::kGap:
      RequireFinite(type, "start", c.start);
      RequirePositive(type, "width", c.width);
      Require(std::isfinite(c.depth) && c.depth >= 0.0, type, "depth", ">= 0", c.depth);
      return std::make_unique<GapTerrain>(c.start, c.width, c.depth, c.friction);
    case TerrainType::kSlope:
      RequireFinite(type, "start", c.start);
      RequirePositive(type, "up_length", c.up_length);
      RequirePositive(type, "down_length", c.down_length);
      RequireFinite(type, "height", c.height);
      return std::make_unique<SlopeTerrain>(c.start, c.up_length, c.down_length, c.height,
                                            c.friction);
    case TerrainType::kChimney:
    case TerrainType::kChimneyLR:
      RequireFinite(type, "start", c.start);
      RequirePositive(type, "length", c.length);
      RequireFinite(type, "y_start", c.y_start);
      RequireFinite(type, "slope", c.slope);
      if (c.type == TerrainType::kChimney) {
        return std::make_unique<ChimneyTerrain>(c.start, c.length, c.y_start, c.slope,
                                                c.friction);
      }
      return std::make_unique<ChimneyLRTerrain>(c.start, c.length, c.y_start, c.slope,
                                                c.friction);
    case TerrainType::kHeightmap: {
      if (c.file.empty()) throw std::invalid_argument("terrain heightmap: file must be given");
      RequirePositive(type, "resolution", c.resolution);
      RequireFinite(type, "origin[0]", c.origin.x());
      RequireFinite(type, "origin[1]", c.origin.y());
      RequireFinite(type, "z_scale", c.z_scale);
      RequireFinite(type, "z_offset", c.z_offset);
      // A bad file throws InputError naming the file and line (exit 2).
      return std::make_unique<HeightMapTerrain>(ReadHeightGrid(c.file, c.z_scale, c.z_offset),
                                                c.origin, c.resolution, c.friction);
    }
  }
  throw std::invalid_argument("MakeTerrain: unknown terrain type " +
                              std::to_string(static_cast<int>(c.type)));
}

}  // namespace towr
