#include "dtpp/comm/fragment_reassembler.hpp"

#include <algorithm>
#include <cstring>
#include <new>

namespace dtpp {

std::optional<FragmentReassembler::Message> FragmentReassembler::add(
    std::uint64_t sender, const UdpmDatagram& d, Clock::time_point now,
    const WantedChannel& wanted) noexcept {
  try {
    return addChecked(sender, d, now, wanted);
  } catch (...) {  // bad_alloc (or a throwing `wanted`): the fragment is lost like on the wire
    ++stats_.invalid;
    return std::nullopt;
  }
}

std::optional<FragmentReassembler::Message> FragmentReassembler::addChecked(
    std::uint64_t sender, const UdpmDatagram& d, Clock::time_point now,
    const WantedChannel& wanted) {
  ++stats_.fragments;
  // Self-consistency of the fragment, all in 64 bits.
  const std::uint64_t size = d.msg_size;
  const std::uint64_t end = static_cast<std::uint64_t>(d.fragment_offset) + d.payload_size;
  if (d.kind != UdpmDatagram::Kind::kFragment || d.fragments_in_msg == 0 ||
      d.fragment_no >= d.fragments_in_msg || size == 0 || size > limits_.max_message_bytes ||
      d.fragments_in_msg > size || d.payload_size == 0 || end > size ||
      (d.fragment_no == 0 && d.fragment_offset != 0)) {
    ++stats_.invalid;
    return std::nullopt;
  }
  const Key key{sender, d.seqno};
  auto it = partial_.find(key);
  if (it != partial_.end() &&
      (it->second.size != size || it->second.have.size() != d.fragments_in_msg)) {
    erase(it);  // a new message reusing the sequence number: the old one is lost
    ++stats_.invalid;
    it = partial_.end();
  }
  if (it == partial_.end()) {
    if (d.fragment_no != 0) {
      ++stats_.unsolicited;
      return std::nullopt;
    }
    if (!wanted(d.channel)) {
      ++stats_.unwanted;
      return std::nullopt;
    }
    if (!makeRoom(sender, static_cast<std::size_t>(size))) {
      ++stats_.evicted;
      return std::nullopt;
    }
    Partial p;
    p.channel = std::string(d.channel);
    p.data.assign(static_cast<std::size_t>(size), 0);
    p.size = static_cast<std::size_t>(size);
    p.have.assign(d.fragments_in_msg, false);
    p.remaining = d.fragments_in_msg;
    it = partial_.emplace(key, std::move(p)).first;
    SenderUse& u = use_[sender];
    ++u.messages;
    u.bytes += static_cast<std::size_t>(size);
    total_bytes_ += static_cast<std::size_t>(size);
  }
  Partial& p = it->second;
  if (p.have[d.fragment_no]) {
    ++stats_.duplicates;
    return std::nullopt;
  }
  std::memcpy(p.data.data() + d.fragment_offset, d.payload, d.payload_size);
  p.have[d.fragment_no] = true;
  p.last = now;
  if (--p.remaining > 0) return std::nullopt;
  Message m{std::move(p.channel), std::move(p.data)};
  erase(it);
  ++stats_.completed;
  return m;
}

void FragmentReassembler::expire(Clock::time_point now) {
  for (auto it = partial_.begin(); it != partial_.end();) {
    auto next = std::next(it);
    if (now - it->second.last > limits_.timeout) {
      erase(it);
      ++stats_.timed_out;
    }
    it = next;
  }
}

void FragmentReassembler::erase(std::map<Key, Partial>::iterator it) {
  const std::uint64_t sender = it->first.first;
  const std::size_t bytes = it->second.size;
  total_bytes_ -= bytes;
  auto u = use_.find(sender);
  if (u != use_.end()) {
    u->second.bytes -= bytes;
    if (--u->second.messages == 0) use_.erase(u);
  }
  partial_.erase(it);
}

bool FragmentReassembler::evictOldest(std::optional<std::uint64_t> sender) {
  auto oldest = partial_.end();
  for (auto it = partial_.begin(); it != partial_.end(); ++it) {
    if (sender && it->first.first != *sender) continue;
    if (oldest == partial_.end() || it->second.last < oldest->second.last) oldest = it;
  }
  if (oldest == partial_.end()) return false;
  erase(oldest);
  ++stats_.evicted;
  return true;
}

bool FragmentReassembler::makeRoom(std::uint64_t sender, std::size_t bytes) {
  if (bytes > limits_.max_bytes_per_sender || bytes > limits_.max_bytes) return false;
  for (;;) {
    const auto u = use_.find(sender);
    const std::size_t n = u == use_.end() ? 0 : u->second.messages;
    const std::size_t b = u == use_.end() ? 0 : u->second.bytes;
    if (n < limits_.max_messages_per_sender && b + bytes <= limits_.max_bytes_per_sender) break;
    if (!evictOldest(sender)) return false;
  }
  while (partial_.size() >= limits_.max_messages || total_bytes_ + bytes > limits_.max_bytes) {
    if (!evictOldest(std::nullopt)) return false;
  }
  return true;
}

}  // namespace dtpp
