#include "dtpp/comm/memory_transport.hpp"

#include <condition_variable>
#include <deque>
#include <map>
#include <utility>

#include "dtpp/comm/transport_error.hpp"

namespace dtpp {

struct MemoryBus::Inbox {
  struct Packet {
    TeamChannel channel;
    std::vector<std::uint8_t> bytes;
  };
  struct ChannelQueue {
    TeamChannel channel = TeamChannel::kBarrier;
    int queued = 0;
    std::uint64_t overflow = 0;  // since the last wait
  };

  explicit Inbox(int cap) : capacity(cap) {}

  const int capacity;
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<Packet> packets;
  std::map<std::string, ChannelQueue> channels;
};

MemoryBus::MemoryBus() = default;
MemoryBus::~MemoryBus() = default;

void MemoryBus::attach(const std::shared_ptr<Inbox>& inbox) {
  std::lock_guard<std::mutex> lock(mutex_);
  inboxes_.push_back(inbox);
}

void MemoryBus::detach(const Inbox* inbox) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = inboxes_.begin(); it != inboxes_.end();) {
    const auto alive = it->lock();
    if (!alive || alive.get() == inbox) {
      it = inboxes_.erase(it);
    } else {
      ++it;
    }
  }
}

void MemoryBus::deliver(const std::string& channel, const std::uint8_t* data, std::size_t size) {
  std::vector<std::shared_ptr<Inbox>> targets;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& weak : inboxes_) {
      if (auto inbox = weak.lock()) targets.push_back(std::move(inbox));
    }
  }
  for (const auto& inbox : targets) {
    std::lock_guard<std::mutex> lock(inbox->mutex);
    const auto it = inbox->channels.find(channel);
    if (it == inbox->channels.end()) continue;
    if (it->second.queued >= inbox->capacity) {
      ++it->second.overflow;  // what LCM does silently, counted here
      continue;
    }
    ++it->second.queued;
    inbox->packets.push_back(Inbox::Packet{it->second.channel, {data, data + size}});
    inbox->cv.notify_one();
  }
}

MemoryTransport::MemoryTransport(std::shared_ptr<MemoryBus> bus, TransportConfig config)
    : TeamTransport(std::move(config)), bus_(std::move(bus)) {
  if (!bus_) throw TransportError("MemoryTransport needs a MemoryBus");
  inbox_ = std::make_shared<MemoryBus::Inbox>(this->config().queue_capacity);
  bus_->attach(inbox_);
}

MemoryTransport::~MemoryTransport() {
  bus_->detach(inbox_.get());
}

bool MemoryTransport::backendPublish(TeamChannel, const std::string& channel,
                                     const std::uint8_t* data, std::size_t size) {
  bus_->deliver(channel, data, size);
  return true;
}

void MemoryTransport::backendSubscribe(TeamChannel c, const std::string& channel) {
  std::lock_guard<std::mutex> lock(inbox_->mutex);
  inbox_->channels[channel].channel = c;
}

bool MemoryTransport::backendWait(std::chrono::milliseconds timeout) {
  std::deque<MemoryBus::Inbox::Packet> taken;
  std::vector<std::pair<TeamChannel, std::uint64_t>> overflow;
  {
    std::unique_lock<std::mutex> lock(inbox_->mutex);
    if (inbox_->packets.empty() && timeout.count() > 0) {
      inbox_->cv.wait_for(lock, timeout, [this] { return !inbox_->packets.empty(); });
    }
    taken.swap(inbox_->packets);
    for (auto& entry : inbox_->channels) {
      entry.second.queued = 0;
      if (entry.second.overflow > 0) {
        overflow.emplace_back(entry.second.channel, entry.second.overflow);
        entry.second.overflow = 0;
      }
    }
  }
  for (const auto& o : overflow) countQueueOverflow(o.first, o.second);
  for (auto& p : taken) enqueueReceived(p.channel, std::move(p.bytes));
  return true;
}

}  // namespace dtpp
