#include "terrain/terrain_shapes.h"

#include <utility>

namespace towr {

namespace {
bool InRange(double v, double lo, double hi) { return lo <= v && v < hi; }
}  // namespace

// ---------------------------------------------------------------------------------------------
FlatTerrain::FlatTerrain(double height, double friction) : Terrain(friction), height_(height) {}

double FlatTerrain::Height(double, double) const { return height_; }
Eigen::Vector2d FlatTerrain::Gradient(double, double) const { return Eigen::Vector2d::Zero(); }
Eigen::Matrix2d FlatTerrain::Hessian(double, double) const { return Eigen::Matrix2d::Zero(); }

// ---------------------------------------------------------------------------------------------
BlockTerrain::BlockTerrain(double start, double length, double height, double ramp,
                           double friction)
    : Terrain(friction), start_(start), length_(length), height_(height), ramp_(ramp) {}

double BlockTerrain::Height(double x, double) const {
  if (InRange(x, start_, start_ + ramp_)) return height_ / ramp_ * (x - start_);
  if (InRange(x, start_ + ramp_, start_ + length_)) return height_;
  return 0.0;
}

Eigen::Vector2d BlockTerrain::Gradient(double x, double) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  if (InRange(x, start_, start_ + ramp_)) g.x() = height_ / ramp_;
  return g;
}

Eigen::Matrix2d BlockTerrain::Hessian(double, double) const { return Eigen::Matrix2d::Zero(); }

// ---------------------------------------------------------------------------------------------
StairsTerrain::StairsTerrain(double start, double step_width, std::vector<double> step_heights,
                             double top_width, double friction)
    : Terrain(friction),
      start_(start),
      step_width_(step_width),
      step_heights_(std::move(step_heights)),
      top_width_(top_width) {}

double StairsTerrain::Height(double x, double) const {
  const int n = static_cast<int>(step_heights_.size());
  const double top_start = start_ + (n - 1) * step_width_;
  if (x < start_ || x >= top_start + top_width_) return 0.0;
  if (x >= top_start) return step_heights_.back();
  for (int k = 0; k < n - 1; ++k) {
    if (x < start_ + (k + 1) * step_width_) return step_heights_[k];
  }
  return step_heights_.back();  // not reached: x < top_start is covered by the loop
}

Eigen::Vector2d StairsTerrain::Gradient(double, double) const { return Eigen::Vector2d::Zero(); }
Eigen::Matrix2d StairsTerrain::Hessian(double, double) const { return Eigen::Matrix2d::Zero(); }

// ---------------------------------------------------------------------------------------------
GapTerrain::GapTerrain(double start, double width, double depth, double friction)
    : Terrain(friction), start_(start), width_(width), depth_(depth) {}

double GapTerrain::Height(double x, double) const {
  if (!InRange(x, start_, start_ + width_)) return 0.0;
  const double dx = x - (start_ + 0.5 * width_);
  return 4.0 * depth_ / (width_ * width_) * dx * dx - depth_;
}

Eigen::Vector2d GapTerrain::Gradient(double x, double) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  if (InRange(x, start_, start_ + width_)) {
    g.x() = 8.0 * depth_ / (width_ * width_) * (x - (start_ + 0.5 * width_));
  }
  return g;
}

Eigen::Matrix2d GapTerrain::Hessian(double x, double) const {
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  if (InRange(x, start_, start_ + width_)) h(0, 0) = 8.0 * depth_ / (width_ * width_);
  return h;
}

// ---------------------------------------------------------------------------------------------
SlopeTerrain::SlopeTerrain(double start, double up_length, double down_length, double height,
                           double friction)
    : Terrain(friction),
      start_(start),
      up_length_(up_length),
      down_length_(down_length),
      height_(height) {}

double SlopeTerrain::Height(double x, double) const {
  const double crest = start_ + up_length_;
  if (InRange(x, start_, crest)) return height_ / up_length_ * (x - start_);
  if (InRange(x, crest, crest + down_length_)) {
    return height_ - height_ / down_length_ * (x - crest);
  }
  return 0.0;
}

Eigen::Vector2d SlopeTerrain::Gradient(double x, double) const {
  const double crest = start_ + up_length_;
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  if (InRange(x, start_, crest)) g.x() = height_ / up_length_;
  if (InRange(x, crest, crest + down_length_)) g.x() = -height_ / down_length_;
  return g;
}

Eigen::Matrix2d SlopeTerrain::Hessian(double, double) const { return Eigen::Matrix2d::Zero(); }

// ---------------------------------------------------------------------------------------------
ChimneyTerrain::ChimneyTerrain(double start, double length, double y_start, double slope,
                               double friction)
    : Terrain(friction), start_(start), length_(length), y_start_(y_start), slope_(slope) {}

double ChimneyTerrain::Height(double x, double y) const {
  if (InRange(x, start_, start_ + length_)) return slope_ * (y - y_start_);
  return 0.0;
}

Eigen::Vector2d ChimneyTerrain::Gradient(double x, double) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  if (InRange(x, start_, start_ + length_)) g.y() = slope_;
  return g;
}

Eigen::Matrix2d ChimneyTerrain::Hessian(double, double) const { return Eigen::Matrix2d::Zero(); }

// ---------------------------------------------------------------------------------------------
ChimneyLRTerrain::ChimneyLRTerrain(double start, double length, double y_start, double slope,
                                   double friction)
    : Terrain(friction), start_(start), length_(length), y_start_(y_start), slope_(slope) {}

double ChimneyLRTerrain::Height(double x, double y) const {
  if (InRange(x, start_, start_ + length_)) return slope_ * (y - y_start_);
  if (InRange(x, start_ + length_, start_ + 2.0 * length_)) {
    return -slope_ * (y + y_start_);
  }
  return 0.0;
}

Eigen::Vector2d ChimneyLRTerrain::Gradient(double x, double) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  if (InRange(x, start_, start_ + length_)) g.y() = slope_;
  if (InRange(x, start_ + length_, start_ + 2.0 * length_)) g.y() = -slope_;
  return g;
}

Eigen::Matrix2d ChimneyLRTerrain::Hessian(double, double) const {
  return Eigen::Matrix2d::Zero();
}

}  // namespace towr
