#pragma once
// A 64-bit digest for agreement checks (the barrier's task-set and belief digests, configuration
// fingerprints): FNV-1a over the bytes fed in, then a SplitMix64 finaliser for avalanche. Values
// are fed in a fixed little-endian form, so the digest is the same on every host. Not a
// cryptographic hash: it detects disagreement, not tampering.

#include <cstddef>
#include <cstdint>
#include <string>

namespace dtpp {

class Digest64 {
 public:
  Digest64& addBytes(const void* data, std::size_t size);
  /// Feeds the 8 little-endian bytes of v (all integer widths hash alike).
  Digest64& addInt(std::int64_t v);
  /// Feeds the IEEE-754 bit pattern of v (bit-identical doubles give identical digests).
  Digest64& addDouble(double v);
  /// Feeds the length, then the characters.
  Digest64& addString(const std::string& s);
  std::int64_t value() const;

 private:
  std::uint64_t state_ = 14695981039346656037ull;  // FNV-1a 64 offset basis
};

}  // namespace dtpp
