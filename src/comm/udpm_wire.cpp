#include "dtpp/comm/udpm_wire.hpp"

#include <algorithm>
#include <cstring>

namespace dtpp {
namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | static_cast<std::uint32_t>(p[3]);
}
std::uint16_t be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] << 8 | p[1]);
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}
void put16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

UdpmDatagram invalid(const char* why) {
  UdpmDatagram d;
  d.invalid_reason = why;
  return d;
}

// Reads a NUL-terminated channel name starting at `pos`; returns the offset after the NUL, or 0
// when there is no NUL within the datagram or the name is too long.
std::size_t readChannel(const std::uint8_t* data, std::size_t size, std::size_t pos,
                        std::string_view* channel) {
  const std::size_t limit = std::min(size, pos + kUdpmMaxChannelLength + 1);
  const void* nul = pos < limit ? std::memchr(data + pos, 0, limit - pos) : nullptr;
  if (!nul) return 0;
  const std::size_t len = static_cast<const std::uint8_t*>(nul) - (data + pos);
  *channel = std::string_view(reinterpret_cast<const char*>(data + pos), len);
  return pos + len + 1;
}

}  // namespace

UdpmDatagram parseUdpmDatagram(const std::uint8_t* data, std::size_t size) {
  if (size < kUdpmShortHeaderBytes) return invalid("shorter than the udpm header");
  UdpmDatagram d;
  const std::uint32_t magic = be32(data);
  d.seqno = be32(data + 4);
  std::size_t pos = 0;
  if (magic == kUdpmMagicShort) {
    d.kind = UdpmDatagram::Kind::kShort;
    pos = readChannel(data, size, kUdpmShortHeaderBytes, &d.channel);
    if (pos == 0) return invalid("channel name unterminated or longer than 63");
  } else if (magic == kUdpmMagicLong) {
    if (size < kUdpmLongHeaderBytes) return invalid("shorter than the fragment header");
    d.kind = UdpmDatagram::Kind::kFragment;
    d.msg_size = be32(data + 8);
    d.fragment_offset = be32(data + 12);
    d.fragment_no = be16(data + 16);
    d.fragments_in_msg = be16(data + 18);
    pos = kUdpmLongHeaderBytes;
    if (d.fragment_no == 0) {
      pos = readChannel(data, size, kUdpmLongHeaderBytes, &d.channel);
      if (pos == 0) return invalid("channel name unterminated or longer than 63");
    }
  } else {
    return invalid("unknown magic");
  }
  d.payload = data + pos;
  d.payload_size = size - pos;
  return d;
}

std::vector<std::vector<std::uint8_t>> udpmDatagrams(std::uint32_t seqno,
                                                     const std::string& channel,
                                                     const std::uint8_t* payload,
                                                     std::size_t size) {
  std::vector<std::vector<std::uint8_t>> out;
  if (channel.size() + 1 + size <= kUdpmShortMessageMax) {
    std::vector<std::uint8_t> d;
    put32(d, kUdpmMagicShort);
    put32(d, seqno);
    d.insert(d.end(), channel.begin(), channel.end());
    d.push_back(0);
    d.insert(d.end(), payload, payload + size);
    out.push_back(std::move(d));
    return out;
  }
  // As LCM: fragment 0 holds the channel and kUdpmFragmentPayloadMax - (channel + 1) bytes.
  const std::size_t total = channel.size() + 1 + size;
  const std::size_t n = (total + kUdpmFragmentPayloadMax - 1) / kUdpmFragmentPayloadMax;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t room =
        i == 0 ? kUdpmFragmentPayloadMax - channel.size() - 1 : kUdpmFragmentPayloadMax;
    const std::size_t len = std::min(room, size - offset);
    out.push_back(udpmFragmentDatagram(seqno, static_cast<std::uint32_t>(size),
                                       static_cast<std::uint32_t>(offset),
                                       static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(n),
                                       channel, payload + offset, len));
    offset += len;
  }
  return out;
}

std::vector<std::uint8_t> udpmFragmentDatagram(std::uint32_t seqno, std::uint32_t msg_size,
                                               std::uint32_t fragment_offset,
                                               std::uint16_t fragment_no,
                                               std::uint16_t fragments_in_msg,
                                               const std::string& channel,
                                               const std::uint8_t* payload, std::size_t size) {
  std::vector<std::uint8_t> d;
  d.reserve(kUdpmLongHeaderBytes + channel.size() + 1 + size);
  put32(d, kUdpmMagicLong);
  put32(d, seqno);
  put32(d, msg_size);
  put32(d, fragment_offset);
  put16(d, fragment_no);
  put16(d, fragments_in_msg);
  if (fragment_no == 0) {
    d.insert(d.end(), channel.begin(), channel.end());
    d.push_back(0);
  }
  if (size > 0) d.insert(d.end(), payload, payload + size);
  return d;
}

}  // namespace dtpp
