#pragma once
// Encoding and defensive decoding of team messages. Decoding never throws and never trusts the
// buffer: the LCM type hash is compared first, the generated decoder runs inside a catch-all (it
// throws std::length_error on negative counts), and the buffer must be consumed exactly.
//
// Memory bound: all arrays in lcmtypes/dtpp use int16_t counts and no strings, so one decode
// allocates at most a few MB whatever the bytes are (strings and int32 counts in LCM 1.3.1
// decoders could read out of bounds or allocate gigabytes).

#include <climits>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <lcm/lcm_coretypes.h>

namespace dtpp {

enum class DecodeStatus : std::uint8_t {
  kOk,
  kTooShort,       ///< fewer than the 8 bytes of the LCM type hash
  kTooLarge,       ///< more than the allowed maximum
  kWrongType,      ///< LCM type hash differs (another message type or another definition)
  kMalformed,      ///< the generated decoder failed (truncated, negative or oversized counts)
  kTrailingBytes,  ///< decoded but bytes are left over
};

/// Reads the 8-byte big-endian LCM type hash at the start of `data` (size >= 8).
inline std::int64_t lcmTypeHash(const void* data) {
  std::int64_t hash = 0;
  __int64_t_decode_array(data, 0, 8, &hash, 1);
  return hash;
}

/// Decodes `size` bytes into `*out`. On any status but kOk, `*out` is unspecified.
template <class Msg>
DecodeStatus decodeMessage(const void* data, std::size_t size, std::size_t max_bytes,
                           Msg* out) noexcept {
  if (size < 8) return DecodeStatus::kTooShort;
  if (size > max_bytes || size > static_cast<std::size_t>(INT_MAX)) return DecodeStatus::kTooLarge;
  if (lcmTypeHash(data) != Msg::getHash()) return DecodeStatus::kWrongType;
  int used = -1;
  try {
    used = out->decode(data, 0, static_cast<int>(size));
  } catch (...) {  // std::length_error / std::bad_alloc from vector::resize on hostile counts
    return DecodeStatus::kMalformed;
  }
  if (used < 0) return DecodeStatus::kMalformed;
  if (static_cast<std::size_t>(used) != size) return DecodeStatus::kTrailingBytes;
  return DecodeStatus::kOk;
}

/// Encodes `msg` into `out` (resized to the encoded size). Returns false when the generated
/// encoder fails (cannot happen for a message that passed checkMessage()).
/// Precondition: every count field matches its vector (see normalizeCounts()).
template <class Msg>
bool encodeMessage(const Msg& msg, std::vector<std::uint8_t>* out) {
  const int size = msg.getEncodedSize();
  if (size <= 0) return false;
  out->resize(static_cast<std::size_t>(size));
  return msg.encode(out->data(), 0, size) == size;
}

/// Convenience: the encoded bytes (empty on failure).
template <class Msg>
std::vector<std::uint8_t> encodeMessage(const Msg& msg) {
  std::vector<std::uint8_t> out;
  if (!encodeMessage(msg, &out)) out.clear();
  return out;
}

}  // namespace dtpp
