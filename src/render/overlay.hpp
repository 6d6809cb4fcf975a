#pragma once
// The 2D overlays drawn over the 3D picture: the title block (top left) and the legend (top
// right), laid out in output pixels relative to a 720-pixel-high image. Private to dtpp_render.

#include "dtpp/render/image.hpp"
#include "dtpp/render/offscreen_renderer.hpp"
#include "dtpp/render/scene.hpp"
#include "dtpp/render/text_rasterizer.hpp"

namespace dtpp {

// Layout of the 2D overlays in output pixels.
struct OverlayLayout {
  double k = 1.0;  // Size factor relative to a 720-pixel-high image.
  int title_px = 0, subtitle_px = 0, legend_px = 0, header_px = 0;
  int pad = 0, row_h = 0, swatch = 0;
  int legend_w = 0, legend_h = 0;
  int title_h = 0;
};

/// Sizes of the title, legend and their text for this scene and these options.
OverlayLayout layoutOverlay(const Scene& scene, const RenderOptions& opt, TextRasterizer& font,
                            TextRasterizer& bold);
/// The legend panel at the top right of `img`.
void drawLegend(Image& img, const Scene& scene, const OverlayLayout& l, TextRasterizer& font,
                TextRasterizer& bold);
/// The title and subtitle at the top left of `img`.
void drawTitle(Image& img, const Scene& scene, const OverlayLayout& l, TextRasterizer& font,
               TextRasterizer& bold);

}  // namespace dtpp
