#include "dtpp/render/text_rasterizer.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>

#include "dtpp/core/error.hpp"

namespace dtpp {

struct TextRasterizer::Ft {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int pixel_size = 0;
  ~Ft() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  void setSize(int px) {
    if (px != pixel_size) {
      FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
      pixel_size = px;
    }
  }
};

std::u32string decodeUtf8(const std::string& s) {
  std::u32string out;
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      cp = c & 0x1F;
      extra = 1;
    } else if ((c & 0xF0) == 0xE0) {
      cp = c & 0x0F;
      extra = 2;
    } else if ((c & 0xF8) == 0xF0) {
      cp = c & 0x07;
      extra = 3;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    bool ok = true;
    for (int k = 1; ok && k <= extra; ++k) {
      if (i + k >= s.size()) {
        ok = false;
        break;
      }
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) ok = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

TextRasterizer::TextRasterizer(const std::string& font_path) : path_(font_path), ft_(new Ft) {
  if (FT_Init_FreeType(&ft_->library) != 0)
    throw InputError(font_path, "font", font_path, "cannot initialise FreeType");
  if (FT_New_Face(ft_->library, font_path.c_str(), 0, &ft_->face) != 0)
    throw InputError(font_path, "font", font_path,
                     "cannot open the font file (install fonts-dejavu-core or pass another "
                     "TrueType font)");
}

TextRasterizer::~TextRasterizer() = default;

const TextRasterizer::Glyph& TextRasterizer::glyph(char32_t code, int pixel_size) {
  const auto key = std::make_pair(pixel_size, code);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  ft_->setSize(pixel_size);
  Glyph g;
  g.index = FT_Get_Char_Index(ft_->face, code);
  if (FT_Load_Glyph(ft_->face, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL) == 0) {
    const FT_GlyphSlot slot = ft_->face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = slot->advance.x;
    g.coverage.resize(static_cast<size_t>(g.width) * g.rows);
    for (int y = 0; y < g.rows; ++y)
      for (int x = 0; x < g.width; ++x)
        g.coverage[static_cast<size_t>(y) * g.width + x] = bm.buffer[y * bm.pitch + x];
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

long TextRasterizer::kerning(unsigned prev, const Glyph& g, int pixel_size) {
  if (!prev || !g.index || !FT_HAS_KERNING(ft_->face)) return 0;
  ft_->setSize(pixel_size);
  FT_Vector k;
  FT_Get_Kerning(ft_->face, prev, g.index, FT_KERNING_DEFAULT, &k);
  return k.x;
}

TextExtent TextRasterizer::measure(const std::string& utf8, int pixel_size) {
  pixel_size = std::max(pixel_size, 1);
  TextExtent e;
  const std::u32string text = decodeUtf8(utf8);
  long pen = 0;
  unsigned prev = 0;
  for (char32_t c : text) {
    const Glyph& g = glyph(c, pixel_size);
    pen += kerning(prev, g, pixel_size);
    pen += g.advance;
    prev = g.index;
  }
  ft_->setSize(pixel_size);
  e.width = static_cast<int>((pen + 32) >> 6);
  e.ascent = static_cast<int>((ft_->face->size->metrics.ascender + 32) >> 6);
  e.descent = static_cast<int>((-ft_->face->size->metrics.descender + 32) >> 6);
  return e;
}

void TextRasterizer::draw(Image& image, const std::string& utf8, double x, double y, int pixel_size,
                          const Rgba& color, TextAlign h, TextAlign v, int halo,
                          const Rgba& halo_color) {
  pixel_size = std::max(pixel_size, 1);
  const TextExtent ext = measure(utf8, pixel_size);
  double left = x;
  if (h == TextAlign::kCenter) left = x - 0.5 * ext.width;
  if (h == TextAlign::kEnd) left = x - ext.width;
  double baseline = y + ext.ascent;
  // Centred text centres the capital height, so digits and capitals sit exactly on the anchor.
  if (v == TextAlign::kCenter) baseline = y + 0.5 * glyph(U'H', pixel_size).top;
  if (v == TextAlign::kEnd) baseline = y - ext.descent;

  // Coverage of the whole line in a mask with room for the halo, so that the halo of one glyph
  // never paints over its neighbour.
  halo = std::clamp(halo, 0, 8);
  const int pad = halo + 2;
  const int mx0 = static_cast<int>(std::floor(left)) - pad;
  const int my0 = static_cast<int>(std::floor(baseline)) - ext.ascent - pad;
  const int mw = ext.width + 2 * pad + pixel_size, mh = ext.ascent + ext.descent + 2 * pad;
  std::vector<float> mask(static_cast<size_t>(mw) * mh, 0.0f);
  const std::u32string text = decodeUtf8(utf8);
  long pen = std::lround(left * 64.0);
  const int base = static_cast<int>(std::lround(baseline));
  unsigned prev = 0;
  for (char32_t c : text) {
    const Glyph& g = glyph(c, pixel_size);
    pen += kerning(prev, g, pixel_size);
    const int gx = static_cast<int>((pen + 32) >> 6) + g.left - mx0;
    const int gy = base - g.top - my0;
    for (int row = 0; row < g.rows; ++row)
      for (int col = 0; col < g.width; ++col) {
        const int mxp = gx + col, myp = gy + row;
        if (mxp < 0 || myp < 0 || mxp >= mw || myp >= mh) continue;
        float& m = mask[static_cast<size_t>(myp) * mw + mxp];
        m = std::max(m, g.coverage[static_cast<size_t>(row) * g.width + col] / 255.0f);
      }
    pen += g.advance;
    prev = g.index;
  }
  if (halo > 0) {
    // Dilate the coverage by a disc of radius `halo`.
    std::vector<float> ring(mask.size(), 0.0f);
    for (int yy = 0; yy < mh; ++yy)
      for (int xx = 0; xx < mw; ++xx) {
        float best = 0.0f;
        for (int dy = -halo; dy <= halo; ++dy)
          for (int dx = -halo; dx <= halo; ++dx) {
            if (dx * dx + dy * dy > halo * halo + halo) continue;
            const int sx = xx + dx, sy = yy + dy;
            if (sx < 0 || sy < 0 || sx >= mw || sy >= mh) continue;
            best = std::max(best, mask[static_cast<size_t>(sy) * mw + sx]);
          }
        ring[static_cast<size_t>(yy) * mw + xx] = best;
      }
    for (int yy = 0; yy < mh; ++yy)
      for (int xx = 0; xx < mw; ++xx)
        image.blend(mx0 + xx, my0 + yy, halo_color, ring[static_cast<size_t>(yy) * mw + xx]);
  }
  for (int yy = 0; yy < mh; ++yy)
    for (int xx = 0; xx < mw; ++xx)
      image.blend(mx0 + xx, my0 + yy, color, mask[static_cast<size_t>(yy) * mw + xx]);
}

}  // namespace dtpp
