#pragma once
// Text drawn into an Image with FreeType (anti-aliased glyphs of a real TrueType font, kerning,
// UTF-8 input). One TextRasterizer owns one FT_Library and FT_Face (RAII).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dtpp/render/color.hpp"
#include "dtpp/render/image.hpp"

namespace dtpp {

/// The font the renderer uses unless told otherwise (Debian package fonts-dejavu-core).
constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kDefaultBoldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

/// Horizontal and vertical placement of a text relative to its anchor point.
enum class TextAlign { kStart, kCenter, kEnd };

/// Extent of a laid-out line of text in pixels; `ascent` is above the baseline, `descent` below.
struct TextExtent {
  int width = 0;
  int ascent = 0;
  int descent = 0;
};

class TextRasterizer {
 public:
  /// Loads the font file. Throws InputError (field "font") naming the path if FreeType cannot
  /// open it.
  explicit TextRasterizer(const std::string& font_path);
  ~TextRasterizer();
  TextRasterizer(const TextRasterizer&) = delete;
  TextRasterizer& operator=(const TextRasterizer&) = delete;

  /// Width and vertical extent of `utf8` at a pixel size (the em height in pixels).
  TextExtent measure(const std::string& utf8, int pixel_size);
  /// Draws one line of text. (x, y) is the anchor in pixels; `h` and `v` say where the anchor
  /// sits on the text's box: vertically kStart is the ascent line, kEnd the descent line and
  /// kCenter the middle of the capital height (digits and capitals are centred on y).
  /// `halo` > 0 draws an outline of that many pixels in `halo_color` first.
  void draw(Image& image, const std::string& utf8, double x, double y, int pixel_size,
            const Rgba& color, TextAlign h = TextAlign::kStart, TextAlign v = TextAlign::kStart,
            int halo = 0, const Rgba& halo_color = {0, 0, 0, 0.8f});

  const std::string& path() const { return path_; }

 private:
  struct Glyph {
    int width = 0, rows = 0, left = 0, top = 0;
    long advance = 0;  ///< 26.6 fixed point.
    unsigned index = 0;
    std::vector<unsigned char> coverage;
  };
  struct Ft;
  const Glyph& glyph(char32_t code, int pixel_size);
  /// Kerning [26.6 fixed point] between the glyph indexed `prev` (0: none) and `g`.
  long kerning(unsigned prev, const Glyph& g, int pixel_size);

  std::string path_;
  std::unique_ptr<Ft> ft_;
  std::map<std::pair<int, char32_t>, Glyph> cache_;
};

/// Decodes UTF-8 into code points; invalid bytes become U+FFFD.
std::u32string decodeUtf8(const std::string& utf8);

}  // namespace dtpp
