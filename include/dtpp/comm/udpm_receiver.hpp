#pragma once
// dtpp's own receiver for LCM udpm:// traffic (issue 13): one UDP socket bound to the URL's group
// and port (SO_REUSEADDR, as LCM, so every planner on a host and lcm-spy can listen), joined to
// the group. Short datagrams of wanted channels are handed over as they are; fragments go through
// FragmentReassembler. LCM's own receive path (and its fragment bug) is never started:
// LcmTransport only publishes through LCM and runs receive() in its own thread.
// Thread safety: receive() in one thread; addChannel, removeChannel and stats from any thread.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "dtpp/comm/fragment_reassembler.hpp"
#include "dtpp/comm/lcm_url.hpp"

namespace dtpp {

struct UdpmReceiverStats {
  std::uint64_t datagrams = 0;          ///< datagrams read from the socket
  std::uint64_t invalid_datagrams = 0;  ///< unparseable (bad magic, header, channel name)
  std::uint64_t unwanted_short = 0;     ///< short datagrams of channels not received here
  std::uint64_t delivered = 0;          ///< messages handed to the sink (short or reassembled)
  ReassemblyStats fragments;
};

class UdpmReceiver {
 public:
  /// A complete message of wanted channel `tag`.
  using Sink = std::function<void(int tag, const std::uint8_t* data, std::size_t size)>;

  /// Opens, binds and joins `url` (kUdpm). `recv_buf_size` > 0 sets SO_RCVBUF. Throws
  /// TransportError naming the failing call.
  UdpmReceiver(const LcmUrl& url, int recv_buf_size, ReassemblyLimits limits = {});
  ~UdpmReceiver();
  UdpmReceiver(const UdpmReceiver&) = delete;
  UdpmReceiver& operator=(const UdpmReceiver&) = delete;

  /// Messages of `channel` are delivered with `tag`; removeChannel stops that.
  void addChannel(const std::string& channel, int tag);
  void removeChannel(const std::string& channel);

  /// Waits at most `timeout` for the first datagram, then reads what is queued without waiting,
  /// at most `max_datagrams` in all, and calls `sink` for every complete wanted message. Returns
  /// false on a socket error.
  bool receive(std::chrono::milliseconds timeout, int max_datagrams, const Sink& sink);

  /// Handles one datagram as if read from the socket (tests, fuzzing).
  void handleDatagram(std::uint64_t sender, const std::uint8_t* data, std::size_t size,
                      FragmentReassembler::Clock::time_point now, const Sink& sink);

  UdpmReceiverStats stats() const;
  /// The kernel receive buffer actually granted (bytes).
  int kernelBufferSize() const { return kernel_rbuf_; }

 private:
  mutable std::mutex mutex_;  // wanted_, reassembler_, stats_
  int fd_ = -1;
  int kernel_rbuf_ = 0;
  std::map<std::string, int, std::less<>> wanted_;
  FragmentReassembler reassembler_;
  UdpmReceiverStats stats_;
  std::vector<std::uint8_t> buf_;
  FragmentReassembler::Clock::time_point last_expiry_{};
};

}  // namespace dtpp
