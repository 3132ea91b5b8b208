#include "terrain/heightmap.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "problem/input_error.h"
#include "terrain/bicubic_bspline.h"

namespace towr {
namespace {

[[noreturn]] void FailFile(const std::string& path, int line, int column,
                           const std::string& message) {
  throw InputError(path, line, column, "", message);
}

// Heights beyond +-1000 km are a unit mistake, and near the double range the spline's
// coefficients overflow to inf (tests/fuzz/regressions/heightmap).
constexpr double kMaxAbsHeight = 1e6;  // [m]
constexpr const char* kMaxAbsHeightText = "+-1e6 m (a unit mistake?)";

std::string SizeText(long nx, long ny) {
  return std::to_string(nx) + " x " + std::to_string(ny) + " (columns x rows)";
}

/// Upper size limits shared by both readers; `line` locates the complaint (0 for PNG).
void CheckGridNotTooLarge(const std::string& path, int line, long nx, long ny) {
  if (nx > kHeightGridMaxSide || ny > kHeightGridMaxSide || nx * ny > kHeightGridMaxCells) {
    FailFile(path, line, line > 0 ? 1 : 0,
             "height map too large: " + SizeText(nx, ny) + " samples, at most " +
                 std::to_string(kHeightGridMaxCells) + " samples and " +
                 std::to_string(kHeightGridMaxSide) + " per side");
  }
}

/// All size limits of both readers.
void CheckGridSize(const std::string& path, int line, long nx, long ny) {
  if (nx < kHeightGridMinSize || ny < kHeightGridMinSize) {
    FailFile(path, line, line > 0 ? 1 : 0,
             "height map too small: " + SizeText(nx, ny) + " samples, needs at least " +
                 std::to_string(kHeightGridMinSize) + " x " +
                 std::to_string(kHeightGridMinSize));
  }
  CheckGridNotTooLarge(path, line, nx, ny);
}

std::string Quote(std::string_view s) {
  constexpr size_t kMax = 40;
  std::string out(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  return "'" + out + "'";
}

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

// ---------------------------------------------------------------------------------------------
// libpng. The two functions that call into libpng hold no C++ object with a destructor
// between setjmp and a possible longjmp (libpng reports errors by longjmp).

struct PngReader {
  FILE* fp = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = {0};
};

void PngError(png_structp png, png_const_charp message) {
  auto* r = static_cast<PngReader*>(png_get_error_ptr(png));
  std::snprintf(r->message, sizeof(r->message), "%s", message ? message : "unknown error");
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp) {}  // warnings (e.g. unknown chunks) ignored

/// Opens the PNG and reads its header. Returns false with r->message set on failure.
bool PngReadHeader(PngReader* r, png_uint_32* width, png_uint_32* height, int* bit_depth,
                   int* color_type, int* interlace) {
  png_byte signature[8];
  if (std::fread(signature, 1, 8, r->fp) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    std::snprintf(r->message, sizeof(r->message), "not a PNG file (bad signature)");
    return false;
  }
  r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, r, PngError, PngWarning);
  if (!r->png) {
    std::snprintf(r->message, sizeof(r->message), "libpng could not be initialised");
    return false;
  }
  r->info = png_create_info_struct(r->png);
  if (!r->info) {
    std::snprintf(r->message, sizeof(r->message), "libpng could not be initialised");
    return false;
  }
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_set_user_limits(r->png, kHeightGridMaxSide, kHeightGridMaxSide);
  png_init_io(r->png, r->fp);
  png_set_sig_bytes(r->png, 8);
  png_read_info(r->png, r->info);
  png_get_IHDR(r->png, r->info, width, height, bit_depth, color_type, interlace, nullptr,
               nullptr);
  return true;
}

/// Reads all rows into `rows` (one pointer per row, each of png_get_rowbytes bytes).
bool PngReadRows(PngReader* r, png_bytepp rows) {
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_set_interlace_handling(r->png);
  png_read_update_info(r->png, r->info);
  png_read_image(r->png, rows);
  png_read_end(r->png, nullptr);
  return true;
}

/// Frees the libpng structures and closes the file.
class PngCleanup {
 public:
  explicit PngCleanup(PngReader* r) : r_(r) {}
  ~PngCleanup() {
    if (r_->png) png_destroy_read_struct(&r_->png, r_->info ? &r_->info : nullptr, nullptr);
    if (r_->fp) std::fclose(r_->fp);
  }
  PngCleanup(const PngCleanup&) = delete;
  PngCleanup& operator=(const PngCleanup&) = delete;

 private:
  PngReader* r_;
};

std::string ColorTypeName(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY: return "grayscale";
    case PNG_COLOR_TYPE_GRAY_ALPHA: return "grayscale with alpha";
    case PNG_COLOR_TYPE_PALETTE: return "palette (indexed colour)";
    case PNG_COLOR_TYPE_RGB: return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA: return "RGBA";
  }
  return "colour type " + std::to_string(color_type);
}

// ---------------------------------------------------------------------------------------------
// Clamped cubic B-spline interpolation, one dimension: for samples z_0..z_{n-1} find c_0..c_{n-1}
// with c_{k-1} + 4 c_k + c_{k+1} = 6 z_k and c_{-1} = c_1, c_n = c_{n-2} (zero end slope):
// a tridiagonal system (diagonally dominant), solved by the Thomas algorithm. The elimination
// factors depend only on n and are computed once.

class ClampedSplineSolver {
 public:
  explicit ClampedSplineSolver(int n) : n_(n), upper_(n), inv_pivot_(n), lower_(n) {
    for (int k = 0; k < n; ++k) {
      lower_[k] = k == 0 ? 0.0 : (k == n - 1 ? 2.0 : 1.0);
      const double up = k == n - 1 ? 0.0 : (k == 0 ? 2.0 : 1.0);
      const double pivot = 4.0 - (k == 0 ? 0.0 : lower_[k] * upper_[k - 1]);
      inv_pivot_[k] = 1.0 / pivot;
      upper_[k] = up * inv_pivot_[k];
    }
  }

  /// In place: z (n values, spaced by `stride`) becomes the coefficients c.
  void Solve(double* z, size_t stride) const {
    double prev = 0.0;
    for (int k = 0; k < n_; ++k) {
      double& v = z[k * stride];
      v = (6.0 * v - lower_[k] * prev) * inv_pivot_[k];
      prev = v;
    }
    for (int k = n_ - 2; k >= 0; --k) z[k * stride] -= upper_[k] * z[(k + 1) * stride];
  }

  /// The same for `count` interleaved systems at once: element k of system m is
  /// z[k * stride + m] (a pass along y over whole rows, cache friendly).
  void SolveMany(double* z, size_t stride, int count) const {
    for (int k = 0; k < n_; ++k) {
      double* row = z + k * stride;
      const double* prev = k > 0 ? row - stride : nullptr;
      for (int m = 0; m < count; ++m) {
        row[m] = (6.0 * row[m] - (prev ? lower_[k] * prev[m] : 0.0)) * inv_pivot_[k];
      }
    }
    for (int k = n_ - 2; k >= 0; --k) {
      double* row = z + k * stride;
      const double* next = row + stride;
      for (int m = 0; m < count; ++m) row[m] -= upper_[k] * next[m];
    }
  }

 private:
  int n_;
  std::vector<double> upper_;      ///< super-diagonal after elimination
  std::vector<double> inv_pivot_;  ///< 1 / pivot
  std::vector<double> lower_;      ///< sub-diagonal
};

/// Grid coordinate u (in samples) clamped to [0, n-1]; cell index in [0, n-2] and the local
/// parameter t in [0, 1]; `inside` false when u was outside (derivative across is then 0).
struct Cell {
  int index;
  double t;
  bool inside;
};

Cell Locate(double u, int n) {
  const double hi = n - 1;
  Cell c{0, 0.0, true};
  if (u < 0) {
    u = 0;
    c.inside = false;
  } else if (u > hi) {
    u = hi;
    c.inside = false;
  }
  c.index = std::min(static_cast<int>(std::floor(u)), n - 2);
  c.t = u - c.index;
  return c;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Readers.

HeightGrid ReadHeightGridCsv(const std::string& path, double z_scale, double z_offset) {
  std::ifstream in(path, std::ios::binary);
  if (!in) FailFile(path, 0, 0, "cannot open the height-map file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::string_view all(text);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);  // UTF-8 byte-order mark

  HeightGrid grid;
  int line = 0;
  int first_row_line = 0;
  size_t pos = 0;
  while (pos < all.size()) {
    ++line;
    size_t end = all.find('\n', pos);
    if (end == std::string_view::npos) end = all.size();
    std::string_view row = all.substr(pos, end - pos);
    pos = end + 1;
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    size_t first = 0;
    while (first < row.size() && IsBlank(row[first])) ++first;
    if (first == row.size() || row[first] == '#') continue;  // blank line or comment

    const int j = grid.ny;
    int count = 0;
    size_t field_start = 0;
    while (true) {
      size_t comma = row.find(',', field_start);
      if (comma == std::string_view::npos) comma = row.size();
      size_t a = field_start, b = comma;
      while (a < b && IsBlank(row[a])) ++a;
      while (b > a && IsBlank(row[b - 1])) --b;
      const int column = static_cast<int>(a) + 1;
      auto where = [&] { return "row " + std::to_string(j) + ", value " + std::to_string(count); };
      if (grid.ny > 0 && count >= grid.nx) {
        FailFile(path, line, column,
                 "ragged rows: row " + std::to_string(j) + " has more than " +
                     std::to_string(grid.nx) + " values, the first row (line " +
                     std::to_string(first_row_line) + ") has " + std::to_string(grid.nx));
      }
      if (a == b) {
        FailFile(path, line, column,
                 where() + ": empty value, expected a number (values are separated by ',')");
      }
      std::string_view field = row.substr(a, b - a);
      std::string_view digits = field;
      if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
      double value = 0;
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (ec == std::errc::result_out_of_range) {
        FailFile(path, line, column, where() + ": number out of range, got " + Quote(field));
      }
      if (ec != std::errc() || ptr != digits.data() + digits.size()) {
        FailFile(path, line, column, where() + ": expected a number, got " + Quote(field));
      }
      if (!std::isfinite(value)) {
        FailFile(path, line, column,
                 where() + ": height must be finite, got " + Quote(field) +
                     " (mark unknown cells with a real height; NaN/inf are not allowed)");
      }
      const double z = z_offset + z_scale * value;
      if (!std::isfinite(z)) {
        FailFile(path, line, column,
                 where() + ": z_offset + z_scale * " + Quote(field) + " overflows");
      }
      if (std::abs(z) > kMaxAbsHeight) {
        FailFile(path, line, column,
                 where() + ": height " + Quote(field) + " is beyond " + kMaxAbsHeightText);
      }
      grid.z.push_back(z);
      ++count;
      if (grid.ny == 0 && count > kHeightGridMaxSide) CheckGridNotTooLarge(path, line, count, 1);
      if (comma == row.size()) break;
      field_start = comma + 1;
    }
    if (grid.ny == 0) {
      grid.nx = count;
      first_row_line = line;
    } else if (count != grid.nx) {
      FailFile(path, line, static_cast<int>(row.size()) + 1,
               "ragged rows: row " + std::to_string(j) + " has " + std::to_string(count) +
                   " values, the first row (line " + std::to_string(first_row_line) + ") has " +
                   std::to_string(grid.nx));
    }
    ++grid.ny;
    if (grid.ny > kHeightGridMaxSide ||
        static_cast<long>(grid.ny) * grid.nx > kHeightGridMaxCells) {
      CheckGridNotTooLarge(path, line, grid.nx, grid.ny);
    }
  }
  if (grid.ny == 0) {
    FailFile(path, 1, 1,
             "height map has no data rows (expected comma-separated heights, one line per "
             "row; '#' starts a comment)");
  }
  CheckGridSize(path, first_row_line, grid.nx, grid.ny);
  return grid;
}

HeightGrid ReadHeightGridPng(const std::string& path, double z_scale, double z_offset) {
  PngReader r;
  r.fp = std::fopen(path.c_str(), "rb");
  if (!r.fp) FailFile(path, 0, 0, "cannot open the height-map file for reading");
  PngCleanup cleanup(&r);
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0, interlace = 0;
  if (!PngReadHeader(&r, &width, &height, &bit_depth, &color_type, &interlace)) {
    FailFile(path, 0, 0, std::string("cannot read the PNG: ") + r.message);
  }
  if (color_type != PNG_COLOR_TYPE_GRAY || bit_depth != 16) {
    FailFile(path, 0, 0,
             "expected a 16-bit grayscale PNG, got " + std::to_string(bit_depth) + "-bit " +
                 ColorTypeName(color_type) +
                 " (convert it, e.g. `convert in.png -colorspace Gray -depth 16 out.png`, or "
                 "give the heights as CSV)");
  }
  CheckGridSize(path, 0, width, height);
  const size_t row_bytes = png_get_rowbytes(r.png, r.info);
  if (row_bytes < 2 * static_cast<size_t>(width)) {
    FailFile(path, 0, 0, "unexpected PNG row size");
  }
  std::vector<png_byte> pixels(row_bytes * height);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 j = 0; j < height; ++j) rows[j] = pixels.data() + j * row_bytes;
  if (!PngReadRows(&r, rows.data())) {
    FailFile(path, 0, 0, std::string("cannot read the PNG: ") + r.message);
  }
  HeightGrid grid;
  grid.nx = static_cast<int>(width);
  grid.ny = static_cast<int>(height);
  grid.z.resize(static_cast<size_t>(width) * height);
  for (png_uint_32 j = 0; j < height; ++j) {
    const png_byte* row = rows[j];
    for (png_uint_32 i = 0; i < width; ++i) {
      const unsigned value = (static_cast<unsigned>(row[2 * i]) << 8) | row[2 * i + 1];
      const double z = z_offset + z_scale * value;
      if (!(std::abs(z) <= kMaxAbsHeight)) {
        FailFile(path, 0, 0,
                 "pixel (" + std::to_string(i) + ", " + std::to_string(j) + ") = " +
                     std::to_string(value) + ": z_offset + z_scale * value is beyond " +
                     kMaxAbsHeightText);
      }
      grid.z[static_cast<size_t>(j) * width + i] = z;
    }
  }
  return grid;
}

HeightGrid ReadHeightGrid(const std::string& path, double z_scale, double z_offset) {
  std::string ext;
  const size_t dot = path.find_last_of('.');
  if (dot != std::string::npos && path.find_first_of("/\\", dot) == std::string::npos) {
    ext = path.substr(dot);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (ext == ".csv") return ReadHeightGridCsv(path, z_scale, z_offset);
  if (ext == ".png") return ReadHeightGridPng(path, z_scale, z_offset);
  FailFile(path, 0, 0,
           "unknown height-map format '" + ext + "': expected a .csv or a 16-bit grayscale .png");
}

// ---------------------------------------------------------------------------------------------
// Terrain.

HeightMapTerrain::HeightMapTerrain(HeightGrid grid, Eigen::Vector2d origin, double resolution,
                                   double friction)
    : Terrain(friction), grid_(std::move(grid)), origin_(origin), res_(resolution) {
  const int nx = grid_.nx, ny = grid_.ny;
  if (nx < 2 || ny < 2 || grid_.z.size() != static_cast<size_t>(nx) * ny) {
    throw std::invalid_argument("HeightMapTerrain: grid needs at least 2 x 2 samples, got " +
                                SizeText(nx, ny));
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("HeightMapTerrain: resolution must be > 0");
  }
  // Coefficients of the interior (a = 0..nx-1, b = 0..ny-1) by a pass along x per row and a
  // pass along y per column; then the padding a = -1, nx and b = -1, ny from the end
  // conditions (mirror across the first/last sample).
  const size_t stride = static_cast<size_t>(nx) + 2;
  c_.assign(stride * (static_cast<size_t>(ny) + 2), 0.0);
  for (int j = 0; j < ny; ++j) {
    std::copy_n(&grid_.z[static_cast<size_t>(j) * nx], nx, &c_[(j + 1) * stride + 1]);
  }
  const ClampedSplineSolver along_x(nx), along_y(ny);
  for (int j = 0; j < ny; ++j) along_x.Solve(&c_[(j + 1) * stride + 1], 1);
  along_y.SolveMany(&c_[stride + 1], stride, nx);
  for (int j = 0; j < ny; ++j) {
    double* row = &c_[(j + 1) * stride];
    row[0] = row[2];                // a = -1 <- a = 1
    row[nx + 1] = row[nx - 1];      // a = nx <- a = nx - 2
  }
  std::copy_n(&c_[2 * stride], stride, &c_[0]);                       // b = -1 <- b = 1
  std::copy_n(&c_[(ny - 1) * stride], stride, &c_[(ny + 1) * stride]);  // b = ny <- b = ny - 2
}

Eigen::Vector2d HeightMapTerrain::max_corner() const {
  return origin_ + res_ * Eigen::Vector2d(grid_.nx - 1, grid_.ny - 1);
}

void HeightMapTerrain::Eval(double x, double y, double* h, Eigen::Vector2d* g,
                            Eigen::Matrix2d* H) const {
  const double u = (x - origin_.x()) / res_, v = (y - origin_.y()) / res_;
  if (std::isnan(u) || std::isnan(v)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (h) *h = nan;
    if (g) g->setConstant(nan);
    if (H) H->setConstant(nan);
    return;
  }
  const Cell cx = Locate(u, grid_.nx), cy = Locate(v, grid_.ny);
  // Control point (cx.index - 1, cy.index - 1) of the cell, in the padded coefficient array.
  const BicubicPatch pt =
      EvaluateBicubicPatch(&c_[static_cast<size_t>(cy.index) * (grid_.nx + 2) + cx.index],
                           grid_.nx + 2, cx.t, cy.t);
  double val = pt.v, gx = pt.vx, gy = pt.vy, hxx = pt.vxx, hxy = pt.vxy, hyy = pt.vyy;
  // Outside the grid in a direction the height is constant along it.
  if (!cx.inside) gx = hxx = hxy = 0;
  if (!cy.inside) gy = hyy = hxy = 0;
  const double inv = 1.0 / res_;
  if (h) *h = val;
  if (g) *g = Eigen::Vector2d(gx * inv, gy * inv);
  if (H) {
    const double inv2 = inv * inv;
    *H << hxx * inv2, hxy * inv2, hxy * inv2, hyy * inv2;
  }
}

double HeightMapTerrain::Height(double x, double y) const {
  double h = 0;
  Eval(x, y, &h, nullptr, nullptr);
  return h;
}

Eigen::Vector2d HeightMapTerrain::Gradient(double x, double y) const {
  Eigen::Vector2d g;
  Eval(x, y, nullptr, &g, nullptr);
  return g;
}

Eigen::Matrix2d HeightMapTerrain::Hessian(double x, double y) const {
  Eigen::Matrix2d H;
  Eval(x, y, nullptr, nullptr, &H);
  return H;
}

}  // namespace towr
