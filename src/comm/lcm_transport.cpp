#include "dtpp/comm/lcm_transport.hpp"

#include <pthread.h>
#include <unistd.h>

#include <climits>
#include <lcm/lcm-cpp.hpp>
#include <thread>

#include "dtpp/comm/multicast_route.hpp"
#include "dtpp/comm/transport_error.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

// Upper bound on buffers handled per poll() after the first one, so a flood cannot keep poll()
// from returning.
constexpr int kMaxDrainPerPoll = 1 << 16;

const char* netnsHint() {
  return " Inside a private network namespace run `ip link set lo up multicast on; ip route add "
         "224.0.0.0/4 dev lo` (launch_scripts/netns_run.sh does this).";
}

constexpr int kProbeTag = -1;
// Bytes the receive thread queues for poll() at most (besides queue_capacity per channel).
constexpr std::size_t kMaxQueuedBytes = 64u << 20;

}  // namespace

LcmTransport::LcmTransport(TransportConfig config, LcmTransportOptions options)
    : TeamTransport(std::move(config)), options_(std::move(options)) {
  if (options_.url.empty()) options_.url = kDefaultLcmUrl;
  const LcmUrl url = parseLcmUrl(options_.url);  // InputError on a bad URL
  url_ = url;
  if (options_.recv_buf_size < 0) {
    throw InputError("lcm options", "recv_buf_size", std::to_string(options_.recv_buf_size),
                     "must be >= 0 (bytes; 0 keeps the kernel default)");
  }
  if (options_.self_test_timeout_ms < 0) {
    throw InputError("lcm options", "self_test_timeout_ms",
                     std::to_string(options_.self_test_timeout_ms), "must be >= 0 (ms)");
  }
  const bool udpm = url.provider == LcmUrl::Provider::kUdpm;
  if (udpm && options_.check_route) {
    const MulticastRouteCheck route = checkMulticastRoute(url.group_host_order);
    if (!route.ok) throw TransportError("LcmTransport(" + options_.url + "): " + route.message);
  }
  // LCM only sends udpm traffic: its recv_buf_size option would never be used.
  effective_url_ = options_.url;
  recv_buf_size_ = url.recv_buf_size > 0 ? url.recv_buf_size : options_.recv_buf_size;
  if (options_.reassembly.max_message_bytes < this->config().max_message_bytes) {
    options_.reassembly.max_message_bytes = this->config().max_message_bytes;
  }
  lcm_ = std::make_unique<lcm::LCM>(effective_url_);
  if (!lcm_->good()) {
    throw TransportError("LcmTransport(" + effective_url_ +
                         "): LCM failed to start (see its message on stderr)." + netnsHint());
  }
  for (const TeamChannel c : kAllTeamChannels) contexts_[channelIndex(c)] = {this, c};
  if (udpm && options_.self_test_timeout_ms > 0) {
    try {
      selfTest(url);
    } catch (...) {  // no destructor runs for a throwing constructor: stop the thread here
      rx_stop_ = true;
      if (rx_thread_.joinable()) rx_thread_.join();
      throw;
    }
  }
}

// The receive thread first (it uses receiver_), then LCM: its subscriptions point into
// contexts_.
LcmTransport::~LcmTransport() {
  rx_stop_ = true;
  if (rx_thread_.joinable()) rx_thread_.join();
  lcm_.reset();
}

UdpmReceiver& LcmTransport::receiver() {
  if (!receiver_) {
    receiver_ = std::make_unique<UdpmReceiver>(url_, recv_buf_size_, options_.reassembly);
    rx_thread_ = std::thread([this] { receiveLoop(); });
    pthread_setname_np(rx_thread_.native_handle(), "dtpp_udpm_rx");
  }
  return *receiver_;
}

void LcmTransport::receiveLoop() {
  const UdpmReceiver::Sink sink = [this](int tag, const std::uint8_t* data, std::size_t size) {
    onReceived(tag, data, size);
  };
  while (!rx_stop_) {
    if (!receiver_->receive(std::chrono::milliseconds(50), 4096, sink)) {
      std::lock_guard<std::mutex> lock(rx_mutex_);
      rx_failed_ = true;
      rx_cv_.notify_all();
      return;
    }
  }
}

void LcmTransport::onReceived(int tag, const std::uint8_t* data, std::size_t size) {
  std::lock_guard<std::mutex> lock(rx_mutex_);
  if (tag == kProbeTag) {
    probe_seen_ = true;
  } else if (tag >= 0 && tag < kNumTeamChannels) {
    if (rx_count_[tag] >= config().queue_capacity || rx_bytes_ + size > kMaxQueuedBytes) {
      ++rx_overflow_[tag];
      return;
    }
    try {
      rx_queue_.push_back(Received{static_cast<TeamChannel>(tag),
                                   std::vector<std::uint8_t>(data, data + size), arrivalClock()});
    } catch (...) {  // out of memory: lost like an overflow
      ++rx_overflow_[tag];
      return;
    }
    ++rx_count_[tag];
    rx_bytes_ += size;
  }
  rx_cv_.notify_all();
}

void LcmTransport::selfTest(const LcmUrl& url) {
  using Clock = std::chrono::steady_clock;
  // A channel nobody else uses: other robots' LCM threads discard the probe.
  const std::string channel = "DTPP_" + std::to_string(config().team) + "_SELFTEST_" +
                              std::to_string(config().self_id) + "_" +
                              std::to_string(static_cast<long>(::getpid()));
  UdpmReceiver& rx = receiver();
  rx.addChannel(channel, kProbeTag);
  const std::uint8_t probe[8] = {'d', 't', 'p', 'p', 'p', 'r', 'o', 'b'};
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::milliseconds(options_.self_test_timeout_ms);
  bool received = false;
  if (lcm_->publish(channel, probe, sizeof(probe)) == 0) {
    std::unique_lock<std::mutex> lock(rx_mutex_);
    received = rx_cv_.wait_until(lock, deadline, [this] { return probe_seen_ || rx_failed_; }) &&
               probe_seen_;
  }
  self_test_time_ = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start);
  rx.removeChannel(channel);
  if (!received) {
    throw TransportError(
        "LcmTransport(" + options_.url +
        "): multicast self-test failed: a probe "
        "published to group " +
        url.group + " did not come back within " + std::to_string(options_.self_test_timeout_ms) +
        " ms, so multicast does not loop back on this host's route." + netnsHint());
  }
}

void LcmTransport::onRaw(const lcm::ReceiveBuffer* rbuf, const std::string&,
                         CallbackContext* context) {
  // Runs inside LCM's C dispatch: copy only, never decode or throw here.
  context->self->enqueueReceived(context->channel, rbuf->data, rbuf->data_size);
}

bool LcmTransport::backendPublish(TeamChannel, const std::string& channel, const std::uint8_t* data,
                                  std::size_t size) {
  if (size > static_cast<std::size_t>(UINT_MAX)) return false;
  return lcm_->publish(channel, data, static_cast<unsigned int>(size)) == 0;
}

void LcmTransport::backendSubscribe(TeamChannel c, const std::string& channel) {
  const int i = channelIndex(c);
  if (url_.provider == LcmUrl::Provider::kUdpm) {
    receiver().addChannel(channel, i);
    return;
  }
  lcm::Subscription* sub = lcm_->subscribeFunction(channel, &LcmTransport::onRaw, &contexts_[i]);
  if (!sub) throw TransportError("LcmTransport: LCM subscribe to " + channel + " failed");
  // LCM queues 30 messages per subscription by default and silently drops the rest.
  sub->setQueueCapacity(config().queue_capacity);
  subscriptions_[i] = sub;
}

bool LcmTransport::backendWait(std::chrono::milliseconds timeout) {
  if (url_.provider == LcmUrl::Provider::kUdpm) {
    if (!receiver_) {  // nothing subscribed (a publish-only transport): just wait
      std::this_thread::sleep_for(timeout);
      return true;
    }
    std::deque<Received> batch;
    std::array<std::uint64_t, kNumTeamChannels> overflow{};
    bool failed = false;
    {
      std::unique_lock<std::mutex> lock(rx_mutex_);
      rx_cv_.wait_for(lock, timeout, [this] { return !rx_queue_.empty() || rx_failed_; });
      batch.swap(rx_queue_);
      overflow.swap(rx_overflow_);
      rx_count_.fill(0);
      rx_bytes_ = 0;
      failed = rx_failed_;
    }
    for (Received& r : batch) enqueueReceived(r.channel, std::move(r.bytes), r.arrival_us);
    for (const TeamChannel c : kAllTeamChannels) {
      if (overflow[channelIndex(c)] > 0) countQueueOverflow(c, overflow[channelIndex(c)]);
    }
    return !failed;
  }
  const auto ms = timeout.count() > INT_MAX ? INT_MAX : static_cast<int>(timeout.count());
  int rc = lcm_->handleTimeout(ms);
  for (int n = 0; rc > 0 && n < kMaxDrainPerPoll; ++n) rc = lcm_->handleTimeout(0);
  return rc >= 0;
}

}  // namespace dtpp
