#include "dtpp/render/contact_sheet.hpp"

#include <cmath>
#include <stdexcept>

namespace dtpp {

int automaticSheetColumns(int count) {
  if (count <= 4) return count < 1 ? 1 : count;
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
}

Image composeContactSheet(const std::vector<Image>& frames, int columns, int gap_px,
                          const Rgba& background) {
  if (frames.empty()) throw std::invalid_argument("composeContactSheet: no frames");
  const int w = frames.front().width(), h = frames.front().height();
  for (const Image& f : frames)
    if (f.width() != w || f.height() != h)
      throw std::invalid_argument("composeContactSheet: frames differ in size");
  const int n = static_cast<int>(frames.size());
  const int cols = columns > 0 ? std::min(columns, n) : automaticSheetColumns(n);
  const int rows = (n + cols - 1) / cols;
  const int gap = std::max(gap_px, 0);
  Image sheet(cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap, toPixel(background));
  for (int i = 0; i < n; ++i) {
    const int c = i % cols, r = i / cols;
    sheet.paste(frames[i], gap + c * (w + gap), gap + r * (h + gap));
  }
  return sheet;
}

}  // namespace dtpp
