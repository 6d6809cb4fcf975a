#include "map_image.hpp"

#include <png.h>

#include <cctype>
#include <fstream>
#include <iterator>

#include "dtpp/core/error.hpp"
#include "dtpp/core/grid_map.hpp"

namespace dtpp::detail {
namespace {

// Tokenizer for the PGM header and P2 samples ('#' comments run to the end of the line).
class PgmReader {
 public:
  PgmReader(const std::string& path, std::string bytes) : path_(path), bytes_(std::move(bytes)) {}
  std::string token() {
    for (;;) {
      while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
      if (pos_ < bytes_.size() && bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    const size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    return bytes_.substr(start, pos_ - start);
  }
  long number(const char* field, long lo, long hi) {
    const std::string t = token();
    if (t.empty()) fail(field, "(end of file)", "missing");
    for (char c : t)
      if (!std::isdigit(static_cast<unsigned char>(c))) fail(field, t, "is not a number");
    if (t.size() > 6 || std::stol(t) < lo || std::stol(t) > hi)
      fail(field, t, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return std::stol(t);
  }
  [[noreturn]] void fail(const std::string& field, const std::string& value,
                         const std::string& what) {
    throw InputError(path_, field, value, what);
  }
  // Binary samples start after exactly one whitespace byte following maxval.
  size_t binaryStart() const { return pos_ + 1; }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string path_, bytes_;
  size_t pos_ = 0;
};

GrayImage readPgm(const std::string& path, std::string bytes) {
  PgmReader r(path, std::move(bytes));
  const std::string magic = r.token();
  if (magic != "P5" && magic != "P2") r.fail("magic", magic, "a PGM image starts with P5 or P2");
  GrayImage img;
  img.width = static_cast<int>(r.number("width", 1, kMaxMapSide));
  img.height = static_cast<int>(r.number("height", 1, kMaxMapSide));
  const long maxval = r.number("maxval", 1, 65535);
  const size_t n = static_cast<size_t>(img.width) * img.height;
  img.value.resize(n);
  const double scale = 255.0 / maxval;
  if (magic == "P2") {
    for (size_t i = 0; i < n; ++i)
      img.value[i] = scale * r.number(("sample " + std::to_string(i)).c_str(), 0, maxval);
    return img;
  }
  const size_t bps = maxval > 255 ? 2 : 1, start = r.binaryStart();
  if (r.bytes().size() < start + n * bps)
    r.fail("data", std::to_string(r.bytes().size() - std::min(start, r.bytes().size())) + " bytes",
           "image data truncated: expected " + std::to_string(n * bps) + " bytes");
  const auto* d = reinterpret_cast<const unsigned char*>(r.bytes().data()) + start;
  for (size_t i = 0; i < n; ++i) {
    const long v = bps == 2 ? (d[2 * i] << 8) | d[2 * i + 1] : d[i];
    if (v > maxval)
      r.fail("byte " + std::to_string(start + i * bps), std::to_string(v), "exceeds maxval");
    img.value[i] = scale * v;
  }
  return img;
}

GrayImage readPng(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw InputError(path, "(png)", path, std::string("not a readable PNG: ") + image.message);
  if (image.width < 1 || image.height < 1 || image.width > kMaxMapSide ||
      image.height > kMaxMapSide) {
    png_image_free(&image);
    throw InputError(path, "(png) size",
                     std::to_string(image.width) + "x" + std::to_string(image.height),
                     "each side must be in [1, " + std::to_string(kMaxMapSide) + "]");
  }
  image.format = PNG_FORMAT_GRAY;  // colour is converted to luminance, alpha composited on black
  std::vector<unsigned char> buffer(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr)) {
    const std::string msg = image.message;
    png_image_free(&image);
    throw InputError(path, "(png)", path, "cannot decode the PNG: " + msg);
  }
  GrayImage img;
  img.width = static_cast<int>(image.width);
  img.height = static_cast<int>(image.height);
  img.value.assign(buffer.begin(), buffer.end());
  return img;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == suffix;
}

}  // namespace

GrayImage readGrayImage(const std::string& path) {
  if (endsWith(path, ".png")) return readPng(path);
  if (!endsWith(path, ".pgm"))
    throw InputError(path, "image", path, "unsupported image type (use .pgm or .png)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "(file)", path, "cannot open the map image");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return readPgm(path, std::move(bytes));
}

}  // namespace dtpp::detail
