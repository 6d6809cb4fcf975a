// Attack suite helper (issue 13): an outsider on the team's multicast group, without the team
// key, sending raw udpm datagrams from its own socket while a team of planner_nodes runs.
// ~mode:
//   crash_pair     LCM 1.3.1's wrap-around fragment pair naming every team channel, every period
//   fragment_fuzz  ~count random and mutated fragment datagrams (at most ~rate per s)
//   forge          forgeries of every message type (barrier of the next step, heartbeat of step
//                  2^30, max-sum, resolution, task announce with reward 900, join, state, ack),
//                  built from sniffed traffic (sender, incarnation, later sequence numbers) and
//                  sent unsigned, with the sniffed trailer and with a random one
//   replay         every sniffed datagram re-sent at once (live replay) and the whole recording
//                  re-sent every ~replay_period s (old traffic)
//   flood          ~count forged datagrams at ~rate per s (bounded by ~duration s)
// Parameters: ~scenario, ~seed (to compute the team fingerprint as the planners do), ~team (0),
// ~lcm_url, ~mode, ~count, ~rate, ~duration (s, 0 = until shutdown), ~period (s, 0.2),
// ~replay_period (s, 2). Prints what it sent on exit. Never run outside a private namespace.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>
#include <string>
#include <unordered_set>

#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/lcm_url.hpp"
#include "dtpp/comm/message_checks.hpp"
#include "dtpp/comm/message_codec.hpp"
#include "dtpp/comm/team_auth.hpp"
#include "dtpp/comm/udpm_receiver.hpp"
#include "dtpp/comm/udpm_wire.hpp"
#include "dtpp/core/error.hpp"
#include "team_outsider.hpp"

namespace {

using dtpp::TeamChannel;
using Bytes = std::vector<std::uint8_t>;

class RawSender {
 public:
  explicit RawSender(const dtpp::LcmUrl& url) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0) throw std::runtime_error("socket failed");
    const unsigned char ttl = 0, loop = 1;
    ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl));
    ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof(loop));
    dest_.sin_family = AF_INET;
    dest_.sin_addr.s_addr = htonl(url.group_host_order);
    dest_.sin_port = htons(static_cast<std::uint16_t>(url.port));
  }
  ~RawSender() { ::close(fd_); }
  void send(const Bytes& d) {
    // Remember what we sent, so that the sniffer does not take it for team traffic.
    if (track) {
      if (mine_.size() > 500000) mine_.clear();
      mine_.insert(key(d));
    }
    if (::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&dest_),
                 sizeof(dest_)) >= 0)
      ++sent_;
  }
  bool track = true;  // remember sent datagrams (forge, replay: the sniffer skips them)
  std::uint64_t sent() const { return sent_; }
  bool mine(const Bytes& d) const { return mine_.count(key(d)) > 0; }

 private:
  // Channel and payload of a datagram, without the udpm sequence number.
  static std::string key(const Bytes& d) {
    return d.size() > 8 ? std::string(d.begin() + 8, d.end()) : std::string();
  }
  std::unordered_set<std::string> mine_;
  int fd_ = -1;
  sockaddr_in dest_{};
  std::uint64_t sent_ = 0;
};

// The message bytes without a dtpp authentication trailer (if one is there).
Bytes stripTrailer(const std::uint8_t* p, std::size_t n) {
  if (n >= dtpp::kAuthTrailerBytes + 8) {
    const std::uint8_t* t = p + n - dtpp::kAuthTrailerBytes;
    const std::uint32_t magic = static_cast<std::uint32_t>(t[0]) << 24 |
                                static_cast<std::uint32_t>(t[1]) << 16 |
                                static_cast<std::uint32_t>(t[2]) << 8 | t[3];
    if (magic == dtpp::kAuthTrailerMagic) return Bytes(p, p + n - dtpp::kAuthTrailerBytes);
  }
  return Bytes(p, p + n);
}

// Content changes that would steer the team if accepted.
void tamper(dtpp_lcm::barrier_t& m) {
  m.step += 1;
}
void tamper(dtpp_lcm::heartbeat_t& m) {
  m.step = 1 << 30;
}
void tamper(dtpp_lcm::maxsum_batch_t& m) {
  for (auto& e : m.entries)
    for (auto& v : e.values) v = -v + 3.0;
  m.decision = m.decision >= 0 ? -1 : 1;
}
void tamper(dtpp_lcm::resolution_t& m) {
  for (auto& a : m.actions) a = (a + 1) % 5;
}
void tamper(dtpp_lcm::task_announce_t& m) {
  for (auto& t : m.tasks)
    for (auto& r : t.reward) r = 900.0;
}
void tamper(dtpp_lcm::join_request_t& m) {
  m.last_step = -1;
}
void tamper(dtpp_lcm::state_transfer_t& m) {
  m.step += 1;
}
void tamper(dtpp_lcm::ack_t& m) {
  m.step += 1;  // e.g. a ready of the next step: would let the others commit early
}
void tamper(dtpp_lcm::task_values_t& m) {
  for (auto& r : m.reach) r = 1.0 - r;  // a sniffed table, still in range: would steer allocation
  for (auto& v : m.value) v *= 2.0;
}

struct Attack {
  dtpp::TransportConfig cfg;
  dtpp::LcmUrl url;
  std::array<std::string, dtpp::kNumTeamChannels> names;
  std::mt19937_64 rng{12345};
  RawSender out;
  std::uint32_t udpm_seq = 1;
  // Last sniffed message bytes per channel (without trailer) and the trailer seen.
  std::array<Bytes, dtpp::kNumTeamChannels> last;
  std::array<Bytes, dtpp::kNumTeamChannels> last_trailer;

  Attack(const dtpp::TransportConfig& c, const dtpp::LcmUrl& u) : cfg(c), url(u), out(u) {
    for (TeamChannel ch : dtpp::kAllTeamChannels)
      names[dtpp::channelIndex(ch)] = dtpp::teamChannelName(cfg.team, ch);
  }

  void sendMessage(TeamChannel c, const Bytes& payload) {
    for (const auto& d : dtpp::udpmDatagrams(udpm_seq++, names[dtpp::channelIndex(c)],
                                             payload.data(), payload.size()))
      out.send(d);
  }

  void crashPair() {
    Bytes junk(64, 0x41);
    for (const auto& name : names) {
      const std::uint32_t s = udpm_seq++;
      out.send(dtpp::udpmFragmentDatagram(s, 100, 0, 0, 2, name, junk.data(), 10));
      out.send(dtpp::udpmFragmentDatagram(s, 100, 0xFFFFFFF0u, 1, 2, "", junk.data(), 64));
    }
  }

  // fragment_fuzz sends from a pool made up front (generation costs more than sending), each
  // datagram with a fresh random sequence number and one more random byte.
  std::vector<Bytes> fuzz_pool;
  void fuzzFromPool() {
    if (fuzz_pool.empty()) {
      for (int i = 0; i < 8192; ++i) {
        fuzzFragment();
        fuzz_pool.push_back(last_fuzz);
      }
    }
    Bytes d = fuzz_pool[rng() % fuzz_pool.size()];
    const std::uint32_t seq = udpm_seq + static_cast<std::uint32_t>(rng() % 4);
    for (int k = 0; k < 4 && d.size() >= 8; ++k)
      d[4 + k] = static_cast<std::uint8_t>(seq >> (24 - 8 * k));
    if (d.size() > 20) d[rng() % 20] = static_cast<std::uint8_t>(rng());
    if (rng() % 64 == 0) ++udpm_seq;
    out.send(d);
  }
  Bytes last_fuzz;

  void fuzzFragment() {
    const auto& name = names[rng() % names.size()];
    const Bytes base = dtpp::randomBytes(rng, 300);
    const std::uint32_t sizes[] = {1,        100,         65536,
                                   1u << 20, 0xFFFFFFFFu, static_cast<std::uint32_t>(rng())};
    const std::uint32_t size = sizes[rng() % 6];
    const std::uint32_t offs[] = {0, size, size - 1, 0xFFFFFFF0u,
                                  static_cast<std::uint32_t>(rng())};
    const auto n = static_cast<std::uint16_t>(rng() % 4 == 0 ? rng() : rng() % 4 + 1);
    const auto no = static_cast<std::uint16_t>(rng() % 3 == 0 ? rng() : rng() % 4);
    Bytes d = dtpp::udpmFragmentDatagram(udpm_seq + static_cast<std::uint32_t>(rng() % 4), size,
                                         offs[rng() % 5], no, n, name, base.data(), base.size());
    if (rng() % 2) d = dtpp::mutateBytes(d, rng);
    if (rng() % 64 == 0) ++udpm_seq;
    last_fuzz = d;
    if (!fuzz_pool.empty()) out.send(d);
  }

  template <class Msg>
  void forgeOne(TeamChannel c) {
    Msg m{};
    const Bytes& seen = last[dtpp::channelIndex(c)];
    bool have =
        !seen.empty() && dtpp::decodeMessage(seen.data(), seen.size(), cfg.max_message_bytes, &m) ==
                             dtpp::DecodeStatus::kOk;
    if (!have) {  // nothing sniffed on this channel yet: a random valid one from a member
      dtpp::randomizeMessage(m, cfg.limits, rng);
      m.header = dtpp::makeHeader(cfg, cfg.limits.agents[rng() % cfg.limits.agents.size()], 0);
    }
    tamper(m);
    m.header.seq += 1 + static_cast<std::int64_t>(rng() % 1000);
    dtpp::normalizeCounts(m);
    Bytes bytes = dtpp::encodeMessage(m);
    if (bytes.empty()) return;
    sendMessage(c, bytes);  // unsigned
    const Bytes& trailer = last_trailer[dtpp::channelIndex(c)];
    if (!trailer.empty()) {  // with the genuine trailer of another message
      Bytes t = bytes;
      t.insert(t.end(), trailer.begin(), trailer.end());
      sendMessage(c, t);
    }
    Bytes r = bytes;  // with a random trailer
    for (int k = 24; k >= 0; k -= 8)
      r.push_back(static_cast<std::uint8_t>(dtpp::kAuthTrailerMagic >> k));
    for (std::size_t i = 4; i < dtpp::kAuthTrailerBytes; ++i)
      r.push_back(static_cast<std::uint8_t>(rng()));
    sendMessage(c, r);
  }

  void forgeAll() {
    for (TeamChannel c : dtpp::kAllTeamChannels)
      dtpp::visitChannelType(c, [&](auto msg) { forgeOne<decltype(msg)>(c); });
  }

  // Sniffed short datagram of a team channel.
  void onSniffed(int tag, const std::uint8_t* p, std::size_t n) {
    if (tag < 0 || tag >= dtpp::kNumTeamChannels) return;
    Bytes msg = stripTrailer(p, n);
    if (msg.size() != n) last_trailer[tag].assign(p + msg.size(), p + n);
    last[tag] = std::move(msg);
  }
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "attack_node");
  ros::NodeHandle pnh("~");
  try {
    const dtpp::ParamLoader p(pnh);
    const dtpp::test::TeamOutsider outsider = dtpp::test::teamOutsider(p);
    const std::string mode = p.get<std::string>("mode", "forge");
    const long count = static_cast<long>(p.getInRange("count", 1000000.0, 0.0, 1e8));
    const double rate = p.getInRange("rate", 20000.0, 1.0, 1e6);
    const double duration = p.getInRange("duration", 0.0, 0.0, 3600.0);
    const double period = p.getInRange("period", 0.2, 0.001, 60.0);
    const double replay_period = p.getInRange("replay_period", 2.0, 0.01, 600.0);
    dtpp::TransportConfig cfg = outsider.config;
    cfg.incarnation = static_cast<std::int64_t>(ros::WallTime::now().toNSec());
    const dtpp::LcmUrl url = dtpp::parseLcmUrl(p.get<std::string>("lcm_url", dtpp::kDefaultLcmUrl));
    if (mode != "crash_pair" && mode != "fragment_fuzz" && mode != "forge" && mode != "replay" &&
        mode != "flood")
      p.fail("mode", mode, "must be crash_pair, fragment_fuzz, forge, replay or flood");

    Attack attack(cfg, url);
    attack.out.track = mode == "forge" || mode == "replay";
    dtpp::UdpmReceiver sniff(url, 4 << 20);
    for (TeamChannel c : dtpp::kAllTeamChannels)
      sniff.addChannel(attack.names[dtpp::channelIndex(c)], dtpp::channelIndex(c));
    std::vector<Bytes> recording;
    std::size_t live = 0;
    const dtpp::UdpmReceiver::Sink sink = [&](int tag, const std::uint8_t* d, std::size_t n) {
      if (tag < 0 || tag >= dtpp::kNumTeamChannels) return;
      Bytes datagram = dtpp::udpmDatagrams(0, attack.names[tag], d, n)[0];
      if (attack.out.mine(datagram)) return;  // our own (re-)sent datagram looped back
      attack.onSniffed(tag, d, n);
      if (mode == "replay" && recording.size() < 200000) recording.push_back(std::move(datagram));
    };
    const ros::WallTime start = ros::WallTime::now();
    ros::WallTime next_burst = start;
    long sent_units = 0;
    ROS_INFO("attack_node: mode %s on %s:%d", mode.c_str(), url.group.c_str(), url.port);
    while (ros::ok()) {
      const ros::WallTime now = ros::WallTime::now();
      if (duration > 0 && (now - start).toSec() > duration) break;
      sniff.receive(std::chrono::milliseconds(0), 4096, sink);
      if (mode == "crash_pair" || mode == "forge") {
        if (now >= next_burst) {
          mode == "crash_pair" ? attack.crashPair() : attack.forgeAll();
          next_burst = now + ros::WallDuration(period);
          ++sent_units;
        }
      } else if (mode == "replay") {
        for (; live < recording.size(); ++live) attack.out.send(recording[live]);
        if (now >= next_burst) {
          for (const auto& d : recording) attack.out.send(d);
          next_burst = now + ros::WallDuration(replay_period);
          ++sent_units;
        }
      } else if (sent_units < count) {  // fragment_fuzz, flood: paced at `rate`
        const long due = std::min<long>(count, static_cast<long>((now - start).toSec() * rate) + 1);
        for (; sent_units < due; ++sent_units) {
          if (mode == "fragment_fuzz") {
            attack.fuzzFromPool();
          } else {
            const auto c = dtpp::kAllTeamChannels[attack.rng() % dtpp::kNumTeamChannels];
            dtpp::visitChannelType(c, [&](auto msg) { attack.forgeOne<decltype(msg)>(c); });
          }
        }
      }
      ros::WallDuration(0.001).sleep();
    }
    ROS_INFO("attack_node: mode %s sent %llu datagrams (%ld rounds/units) in %.1f s", mode.c_str(),
             static_cast<unsigned long long>(attack.out.sent()), sent_units,
             (ros::WallTime::now() - start).toSec());
    std::ofstream("/tmp/dtpp_attack_" + mode + ".count") << attack.out.sent() << "\n";
    ros::waitForShutdown();
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("attack_node: %s", e.what());
    return 1;
  }
  return 0;
}
