// TextPainter (image.h): the only file that includes FreeType.
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

#include "render/image.h"

namespace towr {

std::string TextPainter::DefaultFontPath() {
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

TextPainter::TextPainter(const std::string& font_path) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib) != 0) {
    error_ = "FreeType could not be initialised";
    return;
  }
  library_ = lib;
  FT_Face face = nullptr;
  if (FT_New_Face(lib, font_path.c_str(), 0, &face) != 0) {
    error_ = "cannot load the label font '" + font_path + "' (Debian package fonts-dejavu-core)";
    return;
  }
  face_ = face;
}

TextPainter::~TextPainter() {
  if (face_) FT_Done_Face(static_cast<FT_Face>(face_));
  if (library_) FT_Done_FreeType(static_cast<FT_Library>(library_));
}

int TextPainter::Measure(const std::string& text, int pixel_height) const {
  if (!face_) return 0;
  FT_Face face = static_cast<FT_Face>(face_);
  FT_Set_Pixel_Sizes(face, 0, pixel_height);
  int w = 0;
  for (unsigned char c : text) {
    if (FT_Load_Char(face, c, FT_LOAD_DEFAULT) != 0) continue;
    w += static_cast<int>(face->glyph->advance.x >> 6);
  }
  return w;
}

int TextPainter::Draw(Image& image, int x, int y, const std::string& text, int pixel_height,
                      const uint8_t rgb[3], bool box) const {
  if (!face_) return 0;
  FT_Face face = static_cast<FT_Face>(face_);
  if (box) {
    const int w = Measure(text, pixel_height);
    const int pad = pixel_height / 4;
    const int x0 = std::max(0, x - pad), x1 = std::min(image.width, x + w + pad);
    const int y0 = std::max(0, y - pixel_height - pad / 2);
    const int y1 = std::min(image.height, y + pixel_height / 3 + pad / 2);
    for (int yy = y0; yy < y1; ++yy) {
      for (int xx = x0; xx < x1; ++xx) {
        uint8_t* p = image.Pixel(xx, yy);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>((p[k] * 2 + 255 * 3) / 5);
      }
    }
  }
  FT_Set_Pixel_Sizes(face, 0, pixel_height);
  int pen = x;
  for (unsigned char c : text) {
    if (FT_Load_Char(face, c, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    for (unsigned row = 0; row < bm.rows; ++row) {
      const int yy = y - g->bitmap_top + static_cast<int>(row);
      if (yy < 0 || yy >= image.height) continue;
      for (unsigned col = 0; col < bm.width; ++col) {
        const int xx = pen + g->bitmap_left + static_cast<int>(col);
        if (xx < 0 || xx >= image.width) continue;
        const int a = bm.buffer[row * bm.pitch + col];
        if (a == 0) continue;
        uint8_t* p = image.Pixel(xx, yy);
        for (int k = 0; k < 3; ++k) {
          p[k] = static_cast<uint8_t>((rgb[k] * a + p[k] * (255 - a)) / 255);
        }
      }
    }
    pen += static_cast<int>(g->advance.x >> 6);
  }
  return pen - x;
}

}  // namespace towr
