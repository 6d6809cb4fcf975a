#pragma once
// LCM's udpm datagram format (issue 13), read from LCM's lcm_udpm.c / udpm_util.h so that dtpp's
// own receiver (UdpmReceiver) and LCM tools (lcm-spy, lcm-logger) understand each other. All
// integers are big-endian.
//
//   short    "LC02" u32 magic, u32 seqno, channel NUL-terminated (<= 63 chars), payload
//   fragment "LC03" u32 magic, u32 seqno, u32 msg_size, u32 fragment_offset, u16 fragment_no,
//            u16 fragments_in_msg; fragment 0 then carries the channel NUL-terminated; the
//            fragment's share of the payload follows.
//
// Parsing checks only what one datagram can show (lengths, the NUL, the channel length); the
// consistency of a fragment with its message is FragmentReassembler's job.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dtpp {

constexpr std::uint32_t kUdpmMagicShort = 0x4c433032u;  ///< "LC02"
constexpr std::uint32_t kUdpmMagicLong = 0x4c433033u;   ///< "LC03"
constexpr std::size_t kUdpmShortHeaderBytes = 8;
constexpr std::size_t kUdpmLongHeaderBytes = 20;
constexpr std::size_t kUdpmMaxChannelLength = 63;  ///< LCM_MAX_CHANNEL_NAME_LENGTH
/// LCM (Linux) sends a message as one short datagram when channel + NUL + payload fit in this.
constexpr std::size_t kUdpmShortMessageMax = 65499;
/// LCM's bytes of channel + payload per fragment (the first one carries the channel).
constexpr std::size_t kUdpmFragmentPayloadMax = 65487;
/// Largest UDP payload over IPv4.
constexpr std::size_t kUdpmMaxDatagramBytes = 65507;

struct UdpmDatagram {
  enum class Kind : std::uint8_t { kShort, kFragment, kInvalid };
  Kind kind = Kind::kInvalid;
  const char* invalid_reason = "";  ///< static text when kind == kInvalid
  std::uint32_t seqno = 0;
  std::string_view channel;  ///< short messages and fragment 0; empty otherwise
  std::uint32_t msg_size = 0;
  std::uint32_t fragment_offset = 0;
  std::uint16_t fragment_no = 0;
  std::uint16_t fragments_in_msg = 0;
  const std::uint8_t* payload = nullptr;  ///< points into the parsed buffer
  std::size_t payload_size = 0;
};

/// Parses one datagram; never reads outside [data, data + size). The views point into `data`.
UdpmDatagram parseUdpmDatagram(const std::uint8_t* data, std::size_t size);

/// The datagrams LCM's publish would send for (channel, payload) with message sequence number
/// `seqno`: one short datagram, or fragments of kUdpmFragmentPayloadMax bytes (channel first).
/// For tests and attack tools; dtpp itself publishes through LCM.
std::vector<std::vector<std::uint8_t>> udpmDatagrams(std::uint32_t seqno,
                                                     const std::string& channel,
                                                     const std::uint8_t* payload, std::size_t size);

/// One fragment datagram with arbitrary header fields (for crafting hostile input). `channel`
/// is written (NUL-terminated) when fragment_no == 0.
std::vector<std::uint8_t> udpmFragmentDatagram(std::uint32_t seqno, std::uint32_t msg_size,
                                               std::uint32_t fragment_offset,
                                               std::uint16_t fragment_no,
                                               std::uint16_t fragments_in_msg,
                                               const std::string& channel,
                                               const std::uint8_t* payload, std::size_t size);

}  // namespace dtpp
