#pragma once
// Reassembly of LCM "LC03" fragments with checked arithmetic and bounded memory (issue 13).
// LCM 1.3.1 checks `fragment_offset + frag_size > data_size` in 32 bits, so an offset near 2^32
// wraps and memcpy writes far outside the buffer: two datagrams crash every subscriber. Here
// every bound is computed in 64 bits, duplicate fragments are refused (LCM counts them and can
// complete a message with holes), a message starts only with fragment 0 naming a wanted channel
// (as LCM 1.3.1 does), and memory is bounded per sender and in total, with a timeout.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dtpp/comm/udpm_wire.hpp"

namespace dtpp {

struct ReassemblyLimits {
  std::size_t max_message_bytes = 1u << 20;     ///< larger announced messages are refused
  std::size_t max_messages_per_sender = 4;      ///< partial messages per source address
  std::size_t max_bytes_per_sender = 2u << 20;  ///< their buffers, per source address
  std::size_t max_messages = 64;                ///< partial messages in total
  std::size_t max_bytes = 16u << 20;            ///< their buffers in total
  /// A partial message whose last fragment is older than this is discarded.
  std::chrono::milliseconds timeout{1000};
};

struct ReassemblyStats {
  std::uint64_t fragments = 0;    ///< fragment datagrams offered
  std::uint64_t completed = 0;    ///< messages completed
  std::uint64_t invalid = 0;      ///< fragments inconsistent with themselves or their message
  std::uint64_t duplicates = 0;   ///< a fragment number seen before for the same message
  std::uint64_t unsolicited = 0;  ///< fragment > 0 of no message in progress
  std::uint64_t unwanted = 0;     ///< fragment 0 of a channel nobody here receives
  std::uint64_t evicted = 0;      ///< partial messages dropped to respect a memory bound
  std::uint64_t timed_out = 0;    ///< partial messages dropped by the timeout
};

class FragmentReassembler {
 public:
  using Clock = std::chrono::steady_clock;
  struct Message {
    std::string channel;
    std::vector<std::uint8_t> bytes;
  };
  /// Returns true when a channel is wanted (fragment 0 names it).
  using WantedChannel = std::function<bool(std::string_view)>;

  explicit FragmentReassembler(ReassemblyLimits limits = {}) : limits_(limits) {}

  /// Offers one parsed fragment (kind kFragment) from source `sender` (e.g. IPv4 << 16 | port).
  /// Returns the message when this fragment completes it. Never throws.
  std::optional<Message> add(std::uint64_t sender, const UdpmDatagram& d, Clock::time_point now,
                             const WantedChannel& wanted) noexcept;
  /// Discards partial messages idle for longer than the timeout.
  void expire(Clock::time_point now);

  const ReassemblyStats& stats() const { return stats_; }
  std::size_t messagesInProgress() const { return partial_.size(); }
  std::size_t bytesInUse() const { return total_bytes_; }

 private:
  struct Partial {
    std::string channel;
    std::vector<std::uint8_t> data;
    std::vector<bool> have;
    std::size_t size = 0;  // bytes accounted for (data may have been moved out)
    std::uint32_t remaining = 0;
    Clock::time_point last;
  };
  using Key = std::pair<std::uint64_t, std::uint32_t>;  // sender, LCM message seqno
  struct SenderUse {
    std::size_t messages = 0;
    std::size_t bytes = 0;
  };

  std::optional<Message> addChecked(std::uint64_t sender, const UdpmDatagram& d,
                                    Clock::time_point now, const WantedChannel& wanted);
  void erase(std::map<Key, Partial>::iterator it);
  /// Evicts the oldest partial message (of `sender`, or of anyone when sender is nullopt).
  bool evictOldest(std::optional<std::uint64_t> sender);
  bool makeRoom(std::uint64_t sender, std::size_t bytes);

  ReassemblyLimits limits_;
  std::map<Key, Partial> partial_;
  std::map<std::uint64_t, SenderUse> use_;
  std::size_t total_bytes_ = 0;
  ReassemblyStats stats_;
};

}  // namespace dtpp
