#pragma once
// In-process transport for unit tests and single-process simulations: every MemoryTransport on
// the same MemoryBus receives what any of them publishes on a channel it subscribed to,
// including its own messages (as LCM multicast does; TeamTransport then ignores them). Each
// endpoint queues at most queue_capacity buffers per channel and counts the overflow.
//
// Thread-safe across endpoints: endpoints may live in different threads (one thread per
// endpoint). Delivery order is publish order, so a single-threaded test is deterministic.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "dtpp/comm/team_transport.hpp"

namespace dtpp {

class MemoryBus {
 public:
  struct Inbox;  ///< One endpoint's queues (defined in memory_transport.cpp).

  MemoryBus();
  ~MemoryBus();
  MemoryBus(const MemoryBus&) = delete;
  MemoryBus& operator=(const MemoryBus&) = delete;

  /// Copies `size` bytes to every attached inbox subscribed to `channel`.
  void deliver(const std::string& channel, const std::uint8_t* data, std::size_t size);
  void attach(const std::shared_ptr<Inbox>& inbox);
  void detach(const Inbox* inbox);

 private:
  std::mutex mutex_;
  std::vector<std::weak_ptr<Inbox>> inboxes_;
};

class MemoryTransport final : public TeamTransport {
 public:
  /// Throws InputError for an invalid configuration.
  MemoryTransport(std::shared_ptr<MemoryBus> bus, TransportConfig config);
  ~MemoryTransport() override;

 protected:
  bool backendPublish(TeamChannel c, const std::string& channel, const std::uint8_t* data,
                      std::size_t size) override;
  void backendSubscribe(TeamChannel c, const std::string& channel) override;
  bool backendWait(std::chrono::milliseconds timeout) override;

 private:
  std::shared_ptr<MemoryBus> bus_;
  std::shared_ptr<MemoryBus::Inbox> inbox_;
};

}  // namespace dtpp
