#include "dtpp/comm/digest.hpp"

#include <cstring>

namespace dtpp {

Digest64& Digest64::addBytes(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    state_ ^= p[i];
    state_ *= 1099511628211ull;  // FNV-1a 64 prime
  }
  return *this;
}

Digest64& Digest64::addInt(std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  unsigned char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(u >> (8 * i));
  return addBytes(bytes, 8);
}

Digest64& Digest64::addDouble(double v) {
  std::uint64_t bits = 0;
  static_assert(sizeof(bits) == sizeof(v), "IEEE-754 double expected");
  std::memcpy(&bits, &v, sizeof(bits));
  return addInt(static_cast<std::int64_t>(bits));
}

Digest64& Digest64::addString(const std::string& s) {
  addInt(static_cast<std::int64_t>(s.size()));
  return addBytes(s.data(), s.size());
}

std::int64_t Digest64::value() const {
  // SplitMix64 finaliser: FNV-1a alone mixes the last bytes poorly into the high bits.
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<std::int64_t>(z);
}

}  // namespace dtpp
