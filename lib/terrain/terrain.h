#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace towr {

/// Kinds of terrain. The one name table is TerrainTypeNames() (YAML, `list`, errors).
enum class TerrainType { kFlat, kBlock, kStairs, kGap, kSlope, kChimney, kChimneyLR, kHeightmap };

/// Parameters of a terrain; which fields matter depends on `type`
/// (see docs/yaml-reference.md). DefaultTerrainConfig(type) fills the preset values.
struct TerrainConfig {
  TerrainType type = TerrainType::kFlat;
  double friction = 0.5;      ///< [-] Coulomb coefficient
  double height = 0.0;        ///< [m] flat: ground height; block: block height; slope: crest height
  double start = 1.0;         ///< [m] x where the feature starts
  double length = 1.0;        ///< [m] block/chimney/chimney_lr length along x
  double width = 0.5;         ///< [m] gap width
  double depth = 1.5;         ///< [m] gap depth
  double ramp = 0.03;         ///< [m] block: x-length of the ramp up to the block
  double step_width = 0.4;    ///< [m] stairs: x-length of each step but the last
  std::vector<double> step_heights = {0.2, 0.4};  ///< [m] stairs: height of each step
  double top_width = 1.0;     ///< [m] stairs: length of the top step; then back to 0
  double up_length = 1.0;     ///< [m] slope: rising part
  double down_length = 1.0;   ///< [m] slope: falling part
  double y_start = 0.5;       ///< [m] chimney: y where the wall starts
  double slope = 3.0;         ///< [-] chimney: wall slope dh/dy
  // heightmap (issue 3)
  std::string file;           ///< path of the CSV/PNG grid (resolved absolute)
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< [m] world xy of grid cell (0,0)
  double resolution = 0.02;   ///< [m] grid spacing
  double z_scale = 1.0;       ///< [m per unit] height scale
  double z_offset = 0.0;      ///< [m]
};

/// Name table for TerrainType, e.g. {kGap, "gap"}.
const std::vector<std::pair<TerrainType, std::string>>& TerrainTypeNames();
std::string TerrainTypeName(TerrainType t);
/// Preset parameters for a terrain type (TOWR's values, towr-facts.md).
TerrainConfig DefaultTerrainConfig(TerrainType t);

/// A 2.5D terrain z = h(x, y) with continuous analytic derivatives where the shape allows.
/// Interface used by formulations, verification and rendering.
class Terrain {
 public:
  virtual ~Terrain() = default;
  /// [m] terrain height at (x, y).
  virtual double Height(double x, double y) const = 0;
  /// [-] (dh/dx, dh/dy).
  virtual Eigen::Vector2d Gradient(double x, double y) const = 0;
  /// [1/m] [[h_xx, h_xy], [h_xy, h_yy]].
  virtual Eigen::Matrix2d Hessian(double x, double y) const = 0;
  double friction() const { return friction_; }

  /// Unit normal n = (-h_x, -h_y, 1)/|.| (points out of the ground).
  Eigen::Vector3d Normal(double x, double y) const;
  /// Unnormalized normal (-h_x, -h_y, 1) and its derivative w.r.t. x and y.
  Eigen::Vector3d NormalUnnormalized(double x, double y) const;
  /// Unit tangent in the x-z plane direction: t1 = (1, 0, h_x)/|.|.
  Eigen::Vector3d TangentX(double x, double y) const;
  /// Unit tangent t2 = n x t1 (right-handed basis t1, t2, n).
  Eigen::Vector3d TangentY(double x, double y) const;
  /// Derivative of NormalUnnormalized w.r.t. x (col 0) and y (col 1): -(H; 0) [1/m].
  Eigen::Matrix<double, 3, 2> NormalUnnormalizedJacobian(double x, double y) const;
  /// Derivatives w.r.t. x (col 0) and y (col 1) of the three unit vectors above [1/m].
  /// For a unit vector v = u/|u|: dv = (I - v v^T) du / |u|; dt2 = dn x t1 + n x dt1.
  Eigen::Matrix<double, 3, 2> NormalJacobian(double x, double y) const;
  Eigen::Matrix<double, 3, 2> TangentXJacobian(double x, double y) const;
  Eigen::Matrix<double, 3, 2> TangentYJacobian(double x, double y) const;

 protected:
  explicit Terrain(double friction) : friction_(friction) {}
  double friction_;
};

/// Builds a terrain from its configuration. Throws std::invalid_argument on bad parameters;
/// a heightmap reads its file here and throws InputError (file, line) if the file is bad.
std::unique_ptr<Terrain> MakeTerrain(const TerrainConfig& config);

}  // namespace towr
