#include "dtpp/core/input_limits.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "dtpp/core/error.hpp"

namespace dtpp {

std::string readInputFile(const std::string& path, std::uintmax_t max_bytes,
                          const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(path, "(file)", path, "is a directory, not a " + what + " file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "(file)", path, "cannot open the " + what + " file");
  const std::string limit = std::to_string(max_bytes >> 20) + " MiB";
  // A regular file's size is known: refuse before reading a byte.
  const std::uintmax_t size = fs::is_regular_file(path, ec) ? fs::file_size(path, ec) : 0;
  if (!ec && size > max_bytes)
    throw InputError(path, "(file)", std::to_string(size) + " bytes",
                     "is larger than the limit of " + limit + " for a " + what + " file");
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof(buffer));
    text.append(buffer, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(path, "(file)", "more than " + std::to_string(max_bytes) + " bytes",
                       "is larger than the limit of " + limit + " for a " + what + " file");
  }
  if (in.bad()) throw InputError(path, "(file)", path, "cannot read the " + what + " file");
  return text;
}

}  // namespace dtpp
