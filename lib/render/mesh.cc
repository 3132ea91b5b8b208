#include "render/mesh.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "terrain/terrain.h"

namespace towr {

namespace {
constexpr float kPi = 3.14159265358979f;
}

void TriMesh::Append(const TriMesh& other, const Eigen::Affine3f& T) {
  const uint32_t base = static_cast<uint32_t>(positions.size());
  const Eigen::Matrix3f N = T.linear().inverse().transpose();
  for (size_t i = 0; i < other.positions.size(); ++i) {
    positions.push_back(T * other.positions[i]);
    normals.push_back((N * other.normals[i]).normalized());
  }
  for (uint32_t idx : other.indices) indices.push_back(base + idx);
}

void TriMesh::Bounds(Eigen::Vector3f* lo, Eigen::Vector3f* hi) const {
  if (positions.empty()) {
    lo->setZero();
    hi->setZero();
    return;
  }
  *lo = positions[0];
  *hi = positions[0];
  for (const auto& p : positions) {
    *lo = lo->cwiseMin(p);
    *hi = hi->cwiseMax(p);
  }
}

TriMesh MakeBox(const Eigen::Vector3f& size) {
  TriMesh m;
  const Eigen::Vector3f h = 0.5f * size;
  // For each of the 6 faces: normal axis and sign; two tangent axes.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const uint32_t base = static_cast<uint32_t>(m.positions.size());
      const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[u] = su[k] * h[u];
        p[v] = sv[k] * h[v];
        m.positions.push_back(p);
        m.normals.push_back(n);
      }
      // (u, v, axis) is right-handed, so (0,1,2) is counter-clockwise seen from +axis.
      if (sign > 0) {
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      } else {
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
      }
    }
  }
  return m;
}

TriMesh MakeSphere(int slices, int stacks) {
  TriMesh m;
  for (int i = 0; i <= stacks; ++i) {
    const float theta = kPi * i / stacks;  // from the north pole
    for (int j = 0; j <= slices; ++j) {
      const float phi = 2 * kPi * j / slices;
      const Eigen::Vector3f p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  }
  const uint32_t row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = i * row + j, b = a + row;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return m;
}

namespace {
/// A disc cap of radius 1 at height z facing +z (up) or -z.
void AddCap(TriMesh& m, int slices, float z, bool up) {
  const uint32_t centre = static_cast<uint32_t>(m.positions.size());
  const Eigen::Vector3f n(0, 0, up ? 1.f : -1.f);
  m.positions.emplace_back(0, 0, z);
  m.normals.push_back(n);
  for (int j = 0; j <= slices; ++j) {
    const float phi = 2 * kPi * j / slices;
    m.positions.emplace_back(std::cos(phi), std::sin(phi), z);
    m.normals.push_back(n);
  }
  for (int j = 0; j < slices; ++j) {
    const uint32_t a = centre + 1 + j;
    if (up) {
      m.indices.insert(m.indices.end(), {centre, a, a + 1});
    } else {
      m.indices.insert(m.indices.end(), {centre, a + 1, a});
    }
  }
}
}  // namespace

TriMesh MakeCylinder(int slices) {
  TriMesh m;
  for (int j = 0; j <= slices; ++j) {
    const float phi = 2 * kPi * j / slices;
    const Eigen::Vector3f n(std::cos(phi), std::sin(phi), 0);
    m.positions.emplace_back(n.x(), n.y(), 0.f);
    m.normals.push_back(n);
    m.positions.emplace_back(n.x(), n.y(), 1.f);
    m.normals.push_back(n);
  }
  for (int j = 0; j < slices; ++j) {
    const uint32_t a = 2 * j;
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  AddCap(m, slices, 0.f, false);
  AddCap(m, slices, 1.f, true);
  return m;
}

TriMesh MakeCone(int slices) {
  TriMesh m;
  const float s = 1.f / std::sqrt(2.f);  // slope 45 degrees for a unit cone
  for (int j = 0; j <= slices; ++j) {
    const float phi = 2 * kPi * j / slices;
    const Eigen::Vector3f n(s * std::cos(phi), s * std::sin(phi), s);
    m.positions.emplace_back(std::cos(phi), std::sin(phi), 0.f);
    m.normals.push_back(n);
    m.positions.emplace_back(0.f, 0.f, 1.f);
    m.normals.push_back(n);
  }
  for (int j = 0; j < slices; ++j) {
    const uint32_t a = 2 * j;
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1});
  }
  AddCap(m, slices, 0.f, false);
  return m;
}

namespace {

/// Sample positions on [lo, hi]: spacing s(x) = sqrt(8 tol / |h''(x)|) clamped to [fine, coarse]
/// (the error of linear interpolation between samples is h'' s^2 / 8 <= tol), where |h''| is the
/// largest second difference of `heights(k)` (heights along the axis at candidate k, for a few
/// lines across) on the candidate grid lo + k fine.
std::vector<double> AdaptiveSamples(double lo, double hi, double fine, double coarse, double tol,
                                    const std::function<double(int)>& curvature) {
  const int n = std::max(2, static_cast<int>(std::ceil((hi - lo) / fine)) + 1);
  std::vector<int> step(n);
  for (int k = 0; k < n; ++k) {
    const double c = curvature(k);
    const double s = c > 0 ? std::sqrt(8 * tol / c) : coarse;
    step[k] = std::max(1, static_cast<int>(std::clamp(s, fine, coarse) / fine));
  }
  std::vector<double> out;
  int k = 0;
  while (k < n - 1) {
    out.push_back(lo + (hi - lo) * k / (n - 1));
    int s = step[k];
    for (int j = k; j <= std::min(n - 1, k + s); ++j) s = std::min(s, std::max(1, step[j]));
    k += s;
  }
  out.push_back(hi);
  return out;
}

}  // namespace

TriMesh MakeTerrainMesh(const Terrain& terrain, double x0, double x1, double y0, double y1,
                        double fine, double coarse, double tol) {
  constexpr int kLines = 17;  // lines across the other axis on which curvature is measured
  auto line = [](double a, double b, int j) { return a + (b - a) * j / (kLines - 1); };
  const int nx_c = std::max(2, static_cast<int>(std::ceil((x1 - x0) / fine)) + 1);
  const int ny_c = std::max(2, static_cast<int>(std::ceil((y1 - y0) / fine)) + 1);
  const double dx = (x1 - x0) / (nx_c - 1), dy = (y1 - y0) / (ny_c - 1);
  auto curv_x = [&](int k) {
    const double x = x0 + k * dx;
    double c = 0;
    for (int j = 0; j < kLines; ++j) {
      const double y = line(y0, y1, j);
      c = std::max(c, std::abs(terrain.Height(x - dx, y) - 2 * terrain.Height(x, y) +
                               terrain.Height(x + dx, y)) / (dx * dx));
    }
    return c;
  };
  auto curv_y = [&](int k) {
    const double y = y0 + k * dy;
    double c = 0;
    for (int j = 0; j < kLines; ++j) {
      const double x = line(x0, x1, j);
      c = std::max(c, std::abs(terrain.Height(x, y - dy) - 2 * terrain.Height(x, y) +
                               terrain.Height(x, y + dy)) / (dy * dy));
    }
    return c;
  };
  const std::vector<double> xs = AdaptiveSamples(x0, x1, fine, coarse, tol, curv_x);
  const std::vector<double> ys = AdaptiveSamples(y0, y1, fine, coarse, tol, curv_y);
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  TriMesh m;
  m.positions.reserve(static_cast<size_t>(nx) * ny);
  m.normals.reserve(static_cast<size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = xs[i], y = ys[j];
      m.positions.emplace_back(static_cast<float>(x), static_cast<float>(y),
                               static_cast<float>(terrain.Height(x, y)));
      m.normals.push_back(terrain.Normal(x, y).cast<float>());
    }
  }
  m.indices.reserve(static_cast<size_t>(nx - 1) * (ny - 1) * 6);
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const uint32_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  return m;
}

Eigen::Affine3f SegmentTransform(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                 float radius) {
  const Eigen::Vector3f d = b - a;
  const float len = d.norm();
  Eigen::Matrix3f R = Eigen::Matrix3f::Identity();
  if (len > 1e-9f) {
    const Eigen::Vector3f z = d / len;
    const Eigen::Vector3f helper =
        std::abs(z.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
    const Eigen::Vector3f x = helper.cross(z).normalized();
    const Eigen::Vector3f y = z.cross(x);
    R.col(0) = x;
    R.col(1) = y;
    R.col(2) = z;
  }
  Eigen::Affine3f T = Eigen::Affine3f::Identity();
  T.translation() = a;
  T.linear() = R * Eigen::Vector3f(radius, radius, std::max(len, 1e-6f)).asDiagonal();
  return T;
}

TriMesh MakeTube(const std::vector<Eigen::Vector3f>& points, float radius, int slices) {
  TriMesh m;
  const TriMesh cylinder = MakeCylinder(slices);
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    if ((points[i + 1] - points[i]).norm() < 1e-6f) continue;
    m.Append(cylinder, SegmentTransform(points[i], points[i + 1], radius));
  }
  return m;
}

}  // namespace towr
