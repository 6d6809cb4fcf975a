#include "overlay.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dtpp {

namespace {

constexpr double kPi = 3.14159265358979323846;

void fillPolygon(Image& img, const std::vector<Eigen::Vector2d>& poly, const Rgba& c) {
  if (poly.size() < 3) return;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const int n = 4;  // 4 x 4 samples per pixel
  for (int y = static_cast<int>(std::floor(y0)); y <= static_cast<int>(std::ceil(y1)); ++y)
    for (int x = static_cast<int>(std::floor(x0)); x <= static_cast<int>(std::ceil(x1)); ++x) {
      int hits = 0;
      for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
          const double px = x + (sx + 0.5) / n, py = y + (sy + 0.5) / n;
          bool in = false;
          for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            const auto &a = poly[i], &b = poly[j];
            if ((a.y() > py) != (b.y() > py) &&
                px < (b.x() - a.x()) * (py - a.y()) / (b.y() - a.y()) + a.x())
              in = !in;
          }
          hits += in;
        }
      if (hits) img.blend(x, y, c, static_cast<float>(hits) / (n * n));
    }
}

std::vector<Eigen::Vector2d> regularPolygon(double cx, double cy, double r, int sides,
                                            double phase) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < sides; ++i) {
    const double a = phase + 2.0 * kPi * i / sides;
    out.emplace_back(cx + r * std::cos(a), cy - r * std::sin(a));
  }
  return out;
}

void strokeRect(Image& img, int x0, int y0, int x1, int y1, int w, const Rgba& c) {
  img.fillRect(x0, y0, x1, y0 + w, c);
  img.fillRect(x0, y1 - w, x1, y1, c);
  img.fillRect(x0, y0 + w, x0 + w, y1 - w, c);
  img.fillRect(x1 - w, y0 + w, x1, y1 - w, c);
}

}  // namespace

OverlayLayout layoutOverlay(const Scene& scene, const RenderOptions& opt, TextRasterizer& font,
                            TextRasterizer& bold) {
  OverlayLayout l;
  l.k = std::max(0.55, std::min(opt.height / 720.0, opt.width / 1000.0)) * opt.text_scale;
  l.title_px = static_cast<int>(std::lround(24 * l.k));
  l.subtitle_px = static_cast<int>(std::lround(15 * l.k));
  l.legend_px = std::max(9, static_cast<int>(std::lround(14 * l.k)));
  l.header_px = std::max(10, static_cast<int>(std::lround(15 * l.k)));
  l.pad = std::max(4, static_cast<int>(std::lround(12 * l.k)));
  l.row_h = static_cast<int>(std::lround(1.6 * l.legend_px));
  l.swatch = static_cast<int>(std::lround(1.05 * l.legend_px));
  if (!scene.title.empty() || !scene.subtitle.empty()) {
    l.title_h = l.pad;
    if (!scene.title.empty()) l.title_h += static_cast<int>(std::lround(1.3 * l.title_px));
    if (!scene.subtitle.empty()) l.title_h += static_cast<int>(std::lround(1.4 * l.subtitle_px));
  }
  if (opt.legend && !scene.legend.empty()) {
    int text_w = 0;
    for (const LegendEntry& e : scene.legend) {
      if (e.swatch == LegendSwatch::kHeader) {
        text_w = std::max(text_w, bold.measure(e.label, l.header_px).width);
      } else {
        const int sw = e.swatch == LegendSwatch::kOpacityRamp ? 3 * l.swatch : l.swatch;
        text_w = std::max(text_w, sw + l.pad / 2 + font.measure(e.label, l.legend_px).width);
      }
    }
    l.legend_w = text_w + 2 * l.pad;
    l.legend_h = static_cast<int>(scene.legend.size()) * l.row_h + 2 * l.pad - l.row_h / 4;
  }
  return l;
}

void drawLegend(Image& img, const Scene& scene, const OverlayLayout& l, TextRasterizer& font,
                TextRasterizer& bold) {
  const int x0 = img.width() - l.legend_w - l.pad, y0 = l.pad;
  img.fillRect(x0, y0, x0 + l.legend_w, y0 + l.legend_h, scene.overlay.panel);
  strokeRect(img, x0, y0, x0 + l.legend_w, y0 + l.legend_h, 1, scene.overlay.panel_border);
  int y = y0 + l.pad;
  const int sw = l.swatch;
  for (const LegendEntry& e : scene.legend) {
    const double cy = y + 0.5 * l.row_h - l.row_h * 0.12;
    const int sx = x0 + l.pad;
    const int sy = static_cast<int>(std::lround(cy - 0.5 * sw));
    int text_x = sx + sw + l.pad / 2;
    switch (e.swatch) {
      case LegendSwatch::kHeader:
        bold.draw(img, e.label, sx, cy, l.header_px, scene.overlay.text, TextAlign::kStart,
                  TextAlign::kCenter);
        y += l.row_h;
        continue;
      case LegendSwatch::kBox:
        img.fillRect(sx, sy, sx + sw, sy + sw, e.color);
        break;
      case LegendSwatch::kOpacityRamp: {
        const int w = (3 * sw) / 4;
        for (int i = 0; i < 4; ++i) {
          const int bx = sx + i * w;
          img.fillRect(bx, sy, bx + w - 1, sy + sw, e.color.withAlpha(0.25f * (i + 1)));
          strokeRect(img, bx, sy, bx + w - 1, sy + sw, 1, e.color);
        }
        text_x = sx + 3 * sw + l.pad / 2;
        break;
      }
      case LegendSwatch::kPentagon:
        fillPolygon(img, regularPolygon(sx + 0.5 * sw, cy, 0.58 * sw, 5, kPi / 2), e.color);
        break;
      case LegendSwatch::kOutline:
        strokeRect(img, sx, sy, sx + sw, sy + sw, std::max(2, sw / 6), e.color);
        break;
      case LegendSwatch::kLine: {
        const int t = std::max(2, sw / 5);
        img.fillRect(sx, static_cast<int>(cy) - t / 2, sx + sw, static_cast<int>(cy) - t / 2 + t,
                     e.color);
        break;
      }
      case LegendSwatch::kDisc:
        fillPolygon(img, regularPolygon(sx + 0.5 * sw, cy, 0.5 * sw, 32, 0), e.color);
        break;
    }
    font.draw(img, e.label, text_x, cy, l.legend_px, scene.overlay.text, TextAlign::kStart,
              TextAlign::kCenter);
    y += l.row_h;
  }
}

void drawTitle(Image& img, const Scene& scene, const OverlayLayout& l, TextRasterizer& font,
               TextRasterizer& bold) {
  int ty = l.pad;
  if (!scene.title.empty()) {
    bold.draw(img, scene.title, l.pad, ty, l.title_px, scene.overlay.text, TextAlign::kStart,
              TextAlign::kStart, 1, scene.overlay.text_halo);
    ty += static_cast<int>(std::lround(1.3 * l.title_px));
  }
  if (!scene.subtitle.empty())
    font.draw(img, scene.subtitle, l.pad, ty, l.subtitle_px, scene.overlay.text, TextAlign::kStart,
              TextAlign::kStart, 1, scene.overlay.text_halo);
}

}  // namespace dtpp
