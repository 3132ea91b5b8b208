#pragma once
// RGB images: PNG files (libpng) and text labels (FreeType, DejaVu Sans).
#include <cstdint>
#include <string>
#include <vector>

namespace towr {

/// 8-bit RGB image, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  ///< width * height * 3

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
  uint8_t* Pixel(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  const uint8_t* Pixel(int x, int y) const {
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
};

/// Encodes `image` as PNG. compression 0..9 (zlib level; 1 is fast and still small for renders).
std::string EncodePng(const Image& image, int compression = 1);
/// Writes a PNG file atomically (temporary name, then rename). Throws std::runtime_error.
void WritePng(const std::string& path, const Image& image, int compression = 1);
/// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws std::runtime_error naming the file.
Image ReadPng(const std::string& path);

/// Text drawn into an image with an anti-aliased TrueType font.
class TextPainter {
 public:
  /// Loads the font file (default: DejaVu Sans of Debian's fonts-dejavu-core). If it cannot be
  /// loaded, ok() is false, error() says why and Draw does nothing.
  explicit TextPainter(const std::string& font_path = DefaultFontPath());
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  bool ok() const { return face_ != nullptr; }
  const std::string& error() const { return error_; }

  /// Draws `text` with its baseline starting at (x, y) [px], `pixel_height` tall, blended in
  /// `rgb`. With `box`, a translucent white box is drawn behind it first. Returns the advance.
  int Draw(Image& image, int x, int y, const std::string& text, int pixel_height,
           const uint8_t rgb[3], bool box = false) const;
  /// Width [px] of `text` at `pixel_height`.
  int Measure(const std::string& text, int pixel_height) const;

  static std::string DefaultFontPath();

 private:
  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  std::string error_;
};

}  // namespace towr
