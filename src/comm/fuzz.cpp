#include "dtpp/comm/fuzz.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>

#include "dtpp/comm/message_checks.hpp"
#include "dtpp/comm/message_codec.hpp"

namespace dtpp {
namespace {

int uniformInt(std::mt19937_64& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

double uniformReal(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

AgentId randomAgent(const MessageLimits& lim, std::mt19937_64& rng) {
  if (!lim.agents.empty()) {
    return lim.agents[static_cast<std::size_t>(uniformInt(rng, 0, int(lim.agents.size()) - 1))];
  }
  return uniformInt(rng, std::max(lim.min_agent_id, -1000), std::min(lim.max_agent_id, 1000));
}

// Distinct allowed ids, ascending, at most max_n of them.
std::vector<std::int32_t> randomAgentSet(const MessageLimits& lim, std::mt19937_64& rng, int max_n,
                                         int min_n = 0) {
  std::vector<std::int32_t> ids;
  const int n = uniformInt(rng, min_n, std::max(min_n, max_n));
  for (int tries = 0; int(ids.size()) < n && tries < 8 * n + 8; ++tries) {
    const AgentId a = randomAgent(lim, rng);
    if (std::find(ids.begin(), ids.end(), a) == ids.end()) ids.push_back(a);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

dtpp_lcm::cell_t randomCell(const MessageLimits& lim, std::mt19937_64& rng) {
  dtpp_lcm::cell_t c;
  c.x = uniformInt(rng, 0, std::min(lim.grid_width, 64) - 1);
  c.y = uniformInt(rng, 0, std::min(lim.grid_height, 64) - 1);
  return c;
}

int randomStep(const MessageLimits& lim, std::mt19937_64& rng) {
  return uniformInt(rng, 0, std::min(lim.max_step, 1000));
}

dtpp_lcm::task_t randomTask(const MessageLimits& lim, std::mt19937_64& rng, std::int32_t id) {
  dtpp_lcm::task_t t;
  t.id = id;
  t.t0 = randomStep(lim, rng);
  t.tf = std::min(lim.max_step, t.t0 + uniformInt(rng, 0, 20));
  const int goals = uniformInt(rng, 1, std::min(lim.max_goal_cells, 4));
  for (int i = 0; i < goals; ++i) t.goal.push_back(randomCell(lim, rng));
  const int levels = uniformInt(rng, 1, std::min(lim.max_reward_levels, 4));
  for (int i = 0; i < levels; ++i) t.reward.push_back(uniformReal(rng, 0.0, 20.0));
  t.candidates = randomAgentSet(lim, rng, std::min(lim.max_team_size, 4));
  std::shuffle(t.candidates.begin(), t.candidates.end(), rng);  // any order is valid
  const int num_goal_candidates = std::min(lim.num_goal_candidates, 4);
  for (int j = 0; j < num_goal_candidates; ++j)
    if (uniformInt(rng, 0, 1)) t.goal_candidates.push_back(static_cast<std::int16_t>(j));
  std::shuffle(t.goal_candidates.begin(), t.goal_candidates.end(), rng);
  t.secondary = static_cast<std::int8_t>(uniformInt(rng, 0, 1));
  normalizeCounts(t);
  return t;
}

std::vector<dtpp_lcm::task_t> randomTasks(const MessageLimits& lim, std::mt19937_64& rng,
                                          int max_n) {
  std::vector<dtpp_lcm::task_t> tasks;
  const int n = uniformInt(rng, 0, std::min(lim.max_tasks, max_n));
  std::int32_t id = uniformInt(rng, -5, 5);
  for (int i = 0; i < n; ++i) {
    tasks.push_back(randomTask(lim, rng, id));
    id += uniformInt(rng, 1, 3);
  }
  return tasks;
}

template <class T>
void writeAt(std::vector<std::uint8_t>& buf, std::size_t pos, T value_host) {
  // Big-endian, as LCM encodes.
  for (std::size_t i = 0; i < sizeof(T) && pos + i < buf.size(); ++i) {
    buf[pos + i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(value_host) >>
                                             (8 * (sizeof(T) - 1 - i)));
  }
}

}  // namespace

void randomizeMessage(dtpp_lcm::barrier_t& m, const MessageLimits& lim, std::mt19937_64& rng) {
  m.step = randomStep(lim, rng);
  m.cell = randomCell(lim, rng);
  m.action = uniformInt(rng, -1, lim.num_actions - 1);
  m.observation = uniformInt(rng, -1, std::min(lim.num_observations, 64) - 1);
  m.task_digest = static_cast<std::int64_t>(rng());
  m.belief_digest = static_cast<std::int64_t>(rng());
  m.members = randomAgentSet(lim, rng, std::min(lim.max_team_size, 8));
  m.acks = randomAgentSet(lim, rng, std::min(lim.max_team_size, 8));
  normalizeCounts(m);
}

void randomizeMessage(dtpp_lcm::maxsum_batch_t& m, const MessageLimits& lim, std::mt19937_64& rng) {
  m.step = randomStep(lim, rng);
  m.iteration = uniformInt(rng, 0, std::min(lim.max_iterations, 100));
  m.changed = static_cast<std::int8_t>(uniformInt(rng, 0, 1));
  m.phase = static_cast<std::int8_t>(uniformInt(rng, 0, 2));
  m.decision = uniformInt(rng, -1, 50);
  m.entries.clear();
  const int n = uniformInt(rng, 0, std::min(lim.max_entries, 6));
  for (int i = 0; i < n; ++i) {
    dtpp_lcm::maxsum_entry_t e;
    e.kind = static_cast<std::int8_t>(uniformInt(rng, 0, 1));
    e.receiver = randomAgent(lim, rng);
    e.task = uniformInt(rng, -3, 50);
    const int values = uniformInt(rng, 1, std::min(lim.max_domain, 5));
    for (int v = 0; v < values; ++v) e.values.push_back(uniformReal(rng, -50.0, 50.0));
    // checkMessage refuses a repeated (kind, receiver, task); keep the message valid.
    const bool repeated = std::any_of(m.entries.begin(), m.entries.end(), [&](const auto& o) {
      return o.kind == e.kind && o.receiver == e.receiver && o.task == e.task;
    });
    if (!repeated) m.entries.push_back(std::move(e));
  }
  normalizeCounts(m);
}

void randomizeMessage(dtpp_lcm::resolution_t& m, const MessageLimits& lim, std::mt19937_64& rng) {
  m.step = randomStep(lim, rng);
  m.host = m.header.sender;
  m.input_digest = static_cast<std::int64_t>(rng());
  m.members = randomAgentSet(lim, rng, std::min(lim.max_team_size, 4));
  if (std::find(m.members.begin(), m.members.end(), m.host) == m.members.end()) {
    m.members.insert(std::upper_bound(m.members.begin(), m.members.end(), m.host), m.host);
  }
  m.actions.clear();
  for (std::size_t i = 0; i < m.members.size(); ++i) {
    m.actions.push_back(uniformInt(rng, 0, lim.num_actions - 1));
  }
  normalizeCounts(m);
}

void randomizeMessage(dtpp_lcm::task_announce_t& m, const MessageLimits& lim,
                      std::mt19937_64& rng) {
  m.step = randomStep(lim, rng);
  m.tasks = randomTasks(lim, rng, 3);
  normalizeCounts(m);
}

void randomizeMessage(dtpp_lcm::heartbeat_t& m, const MessageLimits& lim, std::mt19937_64& rng) {
  m.step = randomStep(lim, rng);
  m.phase = static_cast<std::int8_t>(uniformInt(rng, 0, dtpp_lcm::heartbeat_t::PHASE_EXECUTING));
  m.cell = randomCell(lim, rng);
}

void randomizeMessage(dtpp_lcm::join_request_t& m, const MessageLimits& lim, std::mt19937_64& rng) {
  m.last_step = uniformInt(rng, -1, std::min(lim.max_step, 1000));
  m.cell_known = static_cast<std::int8_t>(uniformInt(rng, 0, 1));
  m.cell = randomCell(lim, rng);
}

void randomizeMessage(dtpp_lcm::state_transfer_t& m, const MessageLimits& lim,
                      std::mt19937_64& rng) {
  m.receiver = uniformInt(rng, 0, 3) == 0 ? -1 : randomAgent(lim, rng);
  m.step = randomStep(lim, rng);
  m.task_digest = static_cast<std::int64_t>(rng());
  m.belief_digest = static_cast<std::int64_t>(rng());
  m.tasks = randomTasks(lim, rng, 3);
  const int e = uniformInt(rng, 1, std::min(lim.max_belief_size, 8));
  m.belief.assign(static_cast<std::size_t>(e), 0.0);
  double sum = 0.0;
  for (auto& p : m.belief) sum += (p = uniformReal(rng, 0.0, 1.0));
  for (auto& p : m.belief) p /= sum;
  m.robots = randomAgentSet(lim, rng, std::min(lim.max_team_size, 6));
  m.cells.clear();
  m.commitments.clear();
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    m.cells.push_back(randomCell(lim, rng));
    const int k = uniformInt(rng, -1, int(m.tasks.size()) - 1);
    m.commitments.push_back(k < 0 ? dtpp_lcm::state_transfer_t::NO_TASK
                                  : m.tasks[static_cast<std::size_t>(k)].id);
  }
  normalizeCounts(m);
}

void randomizeMessage(dtpp_lcm::ack_t& m, const MessageLimits& lim, std::mt19937_64& rng) {
  using A = dtpp_lcm::ack_t;
  m.kind = static_cast<std::int8_t>(uniformInt(rng, A::KIND_READY, A::KIND_TRANSFER_ACK));
  m.step = randomStep(lim, rng);
  // The fields of the kind drawn; the others NONE (checkMessage requires it).
  m.addressee = m.kind == A::KIND_READY ? A::NONE : randomAgent(lim, rng);
  m.admitted = m.kind == A::KIND_READY && uniformInt(rng, 0, 1) ? randomAgent(lim, rng) : A::NONE;
  m.task = m.kind == A::KIND_TASK_ACK ? uniformInt(rng, 0, 1 << 20) : A::NONE;
  const bool resend = m.kind == A::KIND_RESEND;
  m.resend_channel =
      static_cast<std::int8_t>(resend ? uniformInt(rng, 0, kNumTeamChannels - 1) : A::NONE);
  m.resend_round = resend ? uniformInt(rng, -1, std::min(lim.max_iterations, 100)) : A::NONE;
}

void randomizeMessage(dtpp_lcm::task_values_t& m, const MessageLimits& lim, std::mt19937_64& rng) {
  m.step = randomStep(lim, rng);
  m.task = uniformInt(rng, 0, 1 << 20);
  m.task_digest = static_cast<std::int64_t>(rng());
  m.state_digest = static_cast<std::int64_t>(rng());
  m.steps_to_go.clear();
  m.states.clear();
  m.reach.clear();
  m.value.clear();
  m.actions.clear();
  const int n = uniformInt(rng, 0, std::min(lim.max_value_entries, 8));
  const int states = std::min(lim.num_states, 1 << 12);
  const int h = uniformInt(rng, 0, std::min(lim.max_step, 20));
  for (int i = 0, s = -1; i < n; ++i) {
    s += uniformInt(rng, 1, 4);  // ascending points
    if (s >= states) break;
    m.steps_to_go.push_back(h);
    m.states.push_back(s);
    m.reach.push_back(uniformReal(rng, 0.0, 1.0));
    m.value.push_back(uniformReal(rng, -50.0, 0.0));
    m.actions.push_back(uniformInt(rng, 0, lim.num_actions - 1));
  }
  normalizeCounts(m);
}

dtpp_lcm::header_t makeHeader(const TransportConfig& config, AgentId sender, std::int64_t seq) {
  dtpp_lcm::header_t h;
  h.protocol_version = kTeamProtocolVersion;
  h.fingerprint = config.fingerprint;
  h.team = config.team;
  h.sender = sender;
  h.incarnation = config.incarnation;
  h.seq = seq;
  return h;
}

std::vector<std::uint8_t> randomValidBuffer(TeamChannel c, const TransportConfig& config,
                                            AgentId sender, std::int64_t seq,
                                            std::mt19937_64& rng) {
  return visitChannelType(c, [&](auto msg) {
    msg.header = makeHeader(config, sender, seq);
    randomizeMessage(msg, config.limits, rng);
    return encodeMessage(msg);
  });
}

std::vector<std::uint8_t> randomBytes(std::mt19937_64& rng, std::size_t max_size) {
  std::vector<std::uint8_t> out(std::uniform_int_distribution<std::size_t>(0, max_size)(rng));
  for (auto& b : out) b = static_cast<std::uint8_t>(rng());
  return out;
}

std::vector<std::uint8_t> mutateBytes(const std::vector<std::uint8_t>& in, std::mt19937_64& rng) {
  std::vector<std::uint8_t> buf = in;
  const auto pos = [&](std::size_t size) {
    return size == 0 ? std::size_t{0}
                     : std::uniform_int_distribution<std::size_t>(0, size - 1)(rng);
  };
  const int ops = uniformInt(rng, 1, 3);
  for (int op = 0; op < ops; ++op) {
    const int kind = buf.empty() ? 3 : uniformInt(rng, 0, 9);
    switch (kind) {
      case 0:  // bit flips
        for (int i = uniformInt(rng, 1, 8); i > 0; --i) {
          buf[pos(buf.size())] ^= static_cast<std::uint8_t>(1u << uniformInt(rng, 0, 7));
        }
        break;
      case 1:  // byte overwrites
        for (int i = uniformInt(rng, 1, 4); i > 0; --i) {
          buf[pos(buf.size())] = static_cast<std::uint8_t>(rng());
        }
        break;
      case 2:  // truncation
        buf.resize(pos(buf.size()));
        break;
      case 3:  // extension
        for (int i = uniformInt(rng, 1, 16); i > 0; --i)
          buf.push_back(static_cast<std::uint8_t>(rng()));
        break;
      case 4: {  // insertion
        const auto at = pos(buf.size() + 1);
        std::vector<std::uint8_t> extra = randomBytes(rng, 8);
        buf.insert(buf.begin() + static_cast<std::ptrdiff_t>(std::min(at, buf.size())),
                   extra.begin(), extra.end());
        break;
      }
      case 5: {  // deletion
        const auto at = pos(buf.size());
        const auto len = std::min<std::size_t>(buf.size() - at, 1 + pos(8));
        buf.erase(buf.begin() + static_cast<std::ptrdiff_t>(at),
                  buf.begin() + static_cast<std::ptrdiff_t>(at + len));
        break;
      }
      case 6: {  // extreme int16 (count fields)
        static const std::int16_t kValues[] = {0, 1, -1, 2, 32767, -32768, 255, 1000};
        writeAt<std::uint16_t>(buf, pos(buf.size()),
                               static_cast<std::uint16_t>(kValues[uniformInt(rng, 0, 7)]));
        break;
      }
      case 7: {  // extreme int32 (ids, steps, cells)
        static const std::int32_t kValues[] = {0, -1, INT_MAX, INT_MIN, 65535, -2, 1 << 30, 7};
        writeAt<std::uint32_t>(buf, pos(buf.size()),
                               static_cast<std::uint32_t>(kValues[uniformInt(rng, 0, 7)]));
        break;
      }
      case 8: {  // another type's hash, or a random one
        static const std::int64_t kHashes[] = {
            dtpp_lcm::barrier_t::getHash(),        dtpp_lcm::maxsum_batch_t::getHash(),
            dtpp_lcm::resolution_t::getHash(),     dtpp_lcm::task_announce_t::getHash(),
            dtpp_lcm::heartbeat_t::getHash(),      dtpp_lcm::join_request_t::getHash(),
            dtpp_lcm::state_transfer_t::getHash(), dtpp_lcm::ack_t::getHash(),
            dtpp_lcm::task_values_t::getHash()};
        const int k = uniformInt(rng, 0, 9);
        writeAt<std::uint64_t>(buf, 0, k < 9 ? static_cast<std::uint64_t>(kHashes[k]) : rng());
        break;
      }
      default: {  // NaN / infinity / huge double somewhere
        static const double kValues[] = {std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::infinity(),
                                         -std::numeric_limits<double>::infinity(), 1e308, -0.0};
        std::uint64_t bits = 0;
        std::memcpy(&bits, &kValues[uniformInt(rng, 0, 4)], sizeof(bits));
        writeAt<std::uint64_t>(buf, pos(buf.size()), bits);
        break;
      }
    }
  }
  return buf;
}

}  // namespace dtpp
