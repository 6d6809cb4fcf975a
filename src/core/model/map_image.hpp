#pragma once
// Grayscale images of map_server maps: PGM (P5 binary, P2 ASCII; maxval up to 65535) parsed
// here, PNG through libpng. Bounded by kMaxMapSide per side.

#include <string>
#include <vector>

namespace dtpp::detail {

struct GrayImage {
  int width = 0, height = 0;
  std::vector<double> value;  ///< Row-major from the top row, in [0, 255] (maxval rescaled).
};

/// Reads a .pgm or .png file (chosen by the extension). Throws InputError naming the file, the
/// header field or byte offset, and the value.
GrayImage readGrayImage(const std::string& path);

}  // namespace dtpp::detail
