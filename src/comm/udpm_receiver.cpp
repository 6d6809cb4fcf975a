#include "dtpp/comm/udpm_receiver.hpp"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <climits>
#include <cstring>

#include "dtpp/comm/transport_error.hpp"

namespace dtpp {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw TransportError("UdpmReceiver: " + what + ": " + std::strerror(errno));
}

}  // namespace

UdpmReceiver::UdpmReceiver(const LcmUrl& url, int recv_buf_size, ReassemblyLimits limits)
    : reassembler_(limits), buf_(kUdpmMaxDatagramBytes + 1) {
  if (url.provider != LcmUrl::Provider::kUdpm) throw TransportError("UdpmReceiver: not udpm://");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket");
  try {
    const int one = 1;
    if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one)) < 0) fail("SO_REUSEADDR");
    if (recv_buf_size > 0 &&
        ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &recv_buf_size, sizeof(recv_buf_size)) < 0) {
      fail("SO_RCVBUF");
    }
    socklen_t len = sizeof(kernel_rbuf_);
    ::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &kernel_rbuf_, &len);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(url.group_host_order);  // as LCM: only this group's traffic
    addr.sin_port = htons(static_cast<std::uint16_t>(url.port));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) < 0) {
      fail("bind " + url.group + ":" + std::to_string(url.port));
    }
    ip_mreq mreq{};
    mreq.imr_multiaddr.s_addr = htonl(url.group_host_order);
    mreq.imr_interface.s_addr = htonl(INADDR_ANY);
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof(mreq)) < 0) {
      fail("IP_ADD_MEMBERSHIP " + url.group);
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

UdpmReceiver::~UdpmReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpmReceiver::addChannel(const std::string& channel, int tag) {
  std::lock_guard<std::mutex> lock(mutex_);
  wanted_[channel] = tag;
}

void UdpmReceiver::removeChannel(const std::string& channel) {
  std::lock_guard<std::mutex> lock(mutex_);
  wanted_.erase(channel);
}

UdpmReceiverStats UdpmReceiver::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  UdpmReceiverStats s = stats_;
  s.fragments = reassembler_.stats();
  return s;
}

bool UdpmReceiver::receive(std::chrono::milliseconds timeout, int max_datagrams, const Sink& sink) {
  pollfd p{fd_, POLLIN, 0};
  const auto ms = timeout.count() > INT_MAX ? INT_MAX : static_cast<int>(timeout.count());
  const int ready = ::poll(&p, 1, ms < 0 ? 0 : ms);
  if (ready < 0) return errno == EINTR;
  const auto now = FragmentReassembler::Clock::now();
  if (now - last_expiry_ > std::chrono::milliseconds(100)) {
    std::lock_guard<std::mutex> lock(mutex_);
    reassembler_.expire(now);
    last_expiry_ = now;
  }
  if (ready == 0) return true;
  for (int n = 0; n < max_datagrams; ++n) {
    sockaddr_in from{};
    socklen_t from_len = sizeof(from);
    // One byte more than any UDP payload: a full buffer would mean truncation.
    const ssize_t got =
        ::recvfrom(fd_, buf_.data(), buf_.size(), 0, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (got < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return true;
      return false;
    }
    const std::uint64_t sender =
        static_cast<std::uint64_t>(ntohl(from.sin_addr.s_addr)) << 16 | ntohs(from.sin_port);
    handleDatagram(sender, buf_.data(), static_cast<std::size_t>(got), now, sink);
  }
  return true;
}

void UdpmReceiver::handleDatagram(std::uint64_t sender, const std::uint8_t* data, std::size_t size,
                                  FragmentReassembler::Clock::time_point now, const Sink& sink) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.datagrams;
  const UdpmDatagram d = parseUdpmDatagram(data, size);
  if (d.kind == UdpmDatagram::Kind::kInvalid) {
    ++stats_.invalid_datagrams;
    return;
  }
  if (d.kind == UdpmDatagram::Kind::kShort) {
    const auto it = wanted_.find(d.channel);
    if (it == wanted_.end()) {
      ++stats_.unwanted_short;
      return;
    }
    ++stats_.delivered;
    sink(it->second, d.payload, d.payload_size);
    return;
  }
  auto wanted = [this](std::string_view c) { return wanted_.find(c) != wanted_.end(); };
  auto m = reassembler_.add(sender, d, now, wanted);
  if (!m) return;
  const auto it = wanted_.find(m->channel);
  if (it == wanted_.end()) return;  // unsubscribed while the fragments arrived
  ++stats_.delivered;
  sink(it->second, m->bytes.data(), m->bytes.size());
}

}  // namespace dtpp
