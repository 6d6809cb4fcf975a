#pragma once
// Several frames side by side in one image (the paper's multi-frame figures).

#include <vector>

#include "dtpp/render/image.hpp"

namespace dtpp {

/// Columns used for `count` frames when the caller asks for 0: one row up to 4 frames, else
/// ceil(sqrt(count)).
int automaticSheetColumns(int count);

/// Frames in `columns` columns (0: automaticSheetColumns), row by row, `gap_px` pixels apart and
/// around, on `background`. Throws std::invalid_argument if there are no frames or their sizes
/// differ.
Image composeContactSheet(const std::vector<Image>& frames, int columns, int gap_px,
                          const Rgba& background);

}  // namespace dtpp
