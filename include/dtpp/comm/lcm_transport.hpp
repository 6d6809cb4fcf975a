#pragma once
// TeamTransport over LCM (issue 6): sends through LCM; receives udpm:// traffic with dtpp's own
// UdpmReceiver (issue 13: LCM 1.3.1's fragment reassembly can be crashed by two datagrams, so
// LCM's receive thread is never started for udpm), and memq:// through raw LCM subscriptions
// (never the generated typed handlers, which can throw through LCM's C code on hostile bytes)
// with the queue capacity raised from LCM's default of 30. An up-front route check plus a
// loopback self-test make a broken multicast setup fail fast with a TransportError.

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dtpp/comm/lcm_url.hpp"
#include "dtpp/comm/team_transport.hpp"
#include "dtpp/comm/udpm_receiver.hpp"

namespace lcm {
class LCM;
class Subscription;
struct ReceiveBuffer;
}  // namespace lcm

namespace dtpp {

struct LcmTransportOptions {
  /// LCM provider URL: "udpm://GROUP:PORT?ttl=N" or "memq://" (in-process, one instance only).
  std::string url = kDefaultLcmUrl;
  /// udpm only: verify /proc/net/route has a usable route for the group before starting LCM.
  bool check_route = true;
  /// udpm only: kernel receive buffer (SO_RCVBUF) of the receive socket when the URL's
  /// recv_buf_size option does not set one; 0 keeps the kernel default. With the usual default
  /// (net.core.rmem_default = 212992 bytes) a burst of 500 small datagrams on loopback lost
  /// ~45% before LCM saw them. The kernel caps the request at net.core.rmem_max.
  int recv_buf_size = 2 << 20;
  /// udpm only: publish a probe on a private channel and require it back within this time;
  /// 0 disables the self-test.
  int self_test_timeout_ms = 2000;
  /// udpm only: bounds of fragment reassembly (max_message_bytes is raised to at least
  /// TransportConfig::max_message_bytes' value only if smaller).
  ReassemblyLimits reassembly;
};

class LcmTransport final : public TeamTransport {
 public:
  /// Throws InputError for a bad URL or configuration, TransportError when the route check, LCM
  /// start-up or the self-test fails (the message says how to fix the network namespace).
  LcmTransport(TransportConfig config, LcmTransportOptions options = {});
  ~LcmTransport() override;

  const LcmTransportOptions& options() const { return options_; }
  /// The URL handed to LCM (options().url plus recv_buf_size when added).
  const std::string& effectiveUrl() const { return effective_url_; }
  /// Round-trip time the self-test measured (0 when it did not run).
  std::chrono::microseconds selfTestTime() const { return self_test_time_; }
  /// udpm only: counters of the receive socket and fragment reassembly (nullptr before the first
  /// subscription or for memq://).
  std::optional<UdpmReceiverStats> receiverStats() const {
    if (!receiver_) return std::nullopt;
    return receiver_->stats();
  }

 protected:
  bool backendPublish(TeamChannel c, const std::string& channel, const std::uint8_t* data,
                      std::size_t size) override;
  void backendSubscribe(TeamChannel c, const std::string& channel) override;
  bool backendWait(std::chrono::milliseconds timeout) override;

 private:
  struct CallbackContext {
    LcmTransport* self = nullptr;
    TeamChannel channel = TeamChannel::kBarrier;
  };
  static void onRaw(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                    CallbackContext* context);
  void selfTest(const LcmUrl& url);
  /// Opens the udpm socket and starts the receive thread on first use.
  UdpmReceiver& receiver();
  void receiveLoop();
  void onReceived(int tag, const std::uint8_t* data, std::size_t size);

  LcmTransportOptions options_;
  std::string effective_url_;
  LcmUrl url_;
  int recv_buf_size_ = 0;
  std::unique_ptr<UdpmReceiver> receiver_;  // udpm only, opened on first use
  // The receive thread drains the socket continuously (as LCM's did), so bursts wait here, not
  // in the kernel buffer; at most queue_capacity messages per channel and kMaxQueuedBytes.
  struct Received {
    TeamChannel channel;
    std::vector<std::uint8_t> bytes;
    std::int64_t arrival_us;
  };
  std::thread rx_thread_;
  std::atomic<bool> rx_stop_{false};
  std::mutex rx_mutex_;
  std::condition_variable rx_cv_;
  std::deque<Received> rx_queue_;                 // guarded by rx_mutex_
  std::array<int, kNumTeamChannels> rx_count_{};  // queued per channel
  std::array<std::uint64_t, kNumTeamChannels> rx_overflow_{};
  std::size_t rx_bytes_ = 0;
  bool rx_failed_ = false;
  bool probe_seen_ = false;
  std::unique_ptr<lcm::LCM> lcm_;
  std::array<CallbackContext, kNumTeamChannels> contexts_{};
  std::array<lcm::Subscription*, kNumTeamChannels> subscriptions_{};
  std::chrono::microseconds self_test_time_{0};
};

}  // namespace dtpp
