#include "dtpp/comm/message_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace dtpp {
namespace {

constexpr std::int32_t kNoTask = dtpp_lcm::state_transfer_t::NO_TASK;

// A count field is consistent when it is in [min_count, max_count] and equals the vector size.
template <class T>
bool countOk(int count, const std::vector<T>& v, int max_count, int min_count = 0) {
  return count >= min_count && count <= max_count && count <= kMaxWireArray &&
         static_cast<std::size_t>(count) == v.size();
}

bool stepOk(std::int32_t t, const MessageLimits& lim) {
  return t >= 0 && t <= lim.max_step;
}

bool idsAscendingAllowed(const std::vector<std::int32_t>& ids, const MessageLimits& lim) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!agentAllowed(ids[i], lim)) return false;
    if (i > 0 && ids[i] <= ids[i - 1]) return false;
  }
  return true;
}

bool idsUniqueAllowed(const std::vector<std::int32_t>& ids, const MessageLimits& lim) {
  for (const auto id : ids) {
    if (!agentAllowed(id, lim)) return false;
  }
  std::vector<std::int32_t> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

std::int16_t wireCount(std::size_t n) {
  return n <= static_cast<std::size_t>(kMaxWireArray) ? static_cast<std::int16_t>(n)
                                                      : static_cast<std::int16_t>(-1);
}

}  // namespace

bool agentAllowed(AgentId id, const MessageLimits& lim) {
  if (!lim.agents.empty()) {
    return std::find(lim.agents.begin(), lim.agents.end(), id) != lim.agents.end();
  }
  return id >= lim.min_agent_id && id <= lim.max_agent_id;
}

const char* checkCell(const dtpp_lcm::cell_t& c, const MessageLimits& lim) {
  if (c.x < 0 || c.x >= lim.grid_width || c.y < 0 || c.y >= lim.grid_height) {
    return "cell outside the grid";
  }
  return nullptr;
}

const char* checkTask(const dtpp_lcm::task_t& t, const MessageLimits& lim) {
  if (t.id == kNoTask) return "task.id is NO_TASK";
  if (t.t0 < 0 || t.tf < t.t0 || t.tf > lim.max_step) return "task.t0/tf out of range";
  if (!countOk(t.num_goal, t.goal, lim.max_goal_cells)) return "task.num_goal";
  for (const auto& c : t.goal) {
    if (checkCell(c, lim)) return "task.goal cell outside the grid";
  }
  if (!countOk(t.num_reward, t.reward, lim.max_reward_levels, 1)) return "task.num_reward";
  if (!allFinite(t.reward)) return "task.reward not finite";
  if (!countOk(t.num_candidates, t.candidates, lim.max_team_size)) return "task.num_candidates";
  if (!idsUniqueAllowed(t.candidates, lim)) return "task.candidates unknown or repeated";
  if (!countOk(t.num_goal_candidates, t.goal_candidates, lim.num_goal_candidates))
    return "task.num_goal_candidates";
  if (t.goal.empty() && t.goal_candidates.empty())
    return "task.num_goal: no goal cell and no goal candidate";
  for (std::size_t i = 0; i < t.goal_candidates.size(); ++i) {
    const int j = t.goal_candidates[i];
    if (j < 0 || j >= lim.num_goal_candidates) return "task.goal_candidates out of range";
    for (std::size_t k = 0; k < i; ++k)
      if (t.goal_candidates[k] == j) return "task.goal_candidates repeated";
  }
  if (t.secondary != dtpp_lcm::task_t::SECONDARY_MOVES &&
      t.secondary != dtpp_lcm::task_t::SECONDARY_TIME)
    return "task.secondary unknown";
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::barrier_t& m, const MessageLimits& lim) {
  if (!stepOk(m.step, lim)) return "barrier.step out of range";
  if (checkCell(m.cell, lim)) return "barrier.cell outside the grid";
  if (m.action < -1 || m.action >= lim.num_actions) return "barrier.action out of range";
  if (m.observation < -1 || m.observation >= lim.num_observations) {
    return "barrier.observation out of range";
  }
  if (!countOk(m.num_members, m.members, lim.max_team_size)) return "barrier.num_members";
  if (!idsAscendingAllowed(m.members, lim)) return "barrier.members unknown or not ascending";
  if (!countOk(m.num_acks, m.acks, lim.max_team_size)) return "barrier.num_acks";
  if (!idsAscendingAllowed(m.acks, lim)) return "barrier.acks unknown or not ascending";
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::maxsum_batch_t& m, const MessageLimits& lim) {
  if (!stepOk(m.step, lim)) return "maxsum.step out of range";
  if (m.iteration < 0 || m.iteration > lim.max_iterations) return "maxsum.iteration out of range";
  if (m.changed != 0 && m.changed != 1) return "maxsum.changed not 0/1";
  if (m.phase < dtpp_lcm::maxsum_batch_t::PHASE_Q ||
      m.phase > dtpp_lcm::maxsum_batch_t::PHASE_DECISION)
    return "maxsum.phase unknown";
  if (!countOk(m.num_entries, m.entries, lim.max_entries)) return "maxsum.num_entries";
  for (const auto& e : m.entries) {
    if (e.kind != dtpp_lcm::maxsum_entry_t::KIND_Q && e.kind != dtpp_lcm::maxsum_entry_t::KIND_R) {
      return "maxsum.entry.kind unknown";
    }
    if (!agentAllowed(e.receiver, lim)) return "maxsum.entry.receiver unknown";
    if (e.task == kNoTask) return "maxsum.entry.task is NO_TASK";
    if (!countOk(e.num_values, e.values, lim.max_domain, 1)) return "maxsum.entry.num_values";
    if (!allFinite(e.values)) return "maxsum.entry.values not finite";
  }
  // One message per (kind, receiver, task) and iteration: a repeated one could only be a
  // contradiction the receiving max-sum node would have to arbitrate (issue 13).
  std::vector<std::tuple<std::int8_t, std::int32_t, std::int32_t>> keys;
  keys.reserve(m.entries.size());
  for (const auto& e : m.entries) keys.emplace_back(e.kind, e.receiver, e.task);
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) {
    return "maxsum.entries repeat (kind, receiver, task)";
  }
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::resolution_t& m, const MessageLimits& lim) {
  if (!stepOk(m.step, lim)) return "resolution.step out of range";
  if (m.host != m.header.sender) return "resolution.host is not the sender";
  if (!countOk(m.num_members, m.members, lim.max_team_size, 1)) return "resolution.num_members";
  if (m.actions.size() != m.members.size()) return "resolution.actions size";
  if (!idsAscendingAllowed(m.members, lim)) return "resolution.members unknown or not ascending";
  if (std::find(m.members.begin(), m.members.end(), m.host) == m.members.end()) {
    return "resolution.host not a member";
  }
  for (const auto a : m.actions) {
    if (a < 0 || a >= lim.num_actions) return "resolution.actions out of range";
  }
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::task_announce_t& m, const MessageLimits& lim) {
  if (!stepOk(m.step, lim)) return "task_announce.step out of range";
  if (!countOk(m.num_tasks, m.tasks, lim.max_tasks)) return "task_announce.num_tasks";
  std::vector<std::int32_t> ids;
  for (const auto& t : m.tasks) {
    if (const char* why = checkTask(t, lim)) return why;
    ids.push_back(t.id);
  }
  std::sort(ids.begin(), ids.end());
  if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) {
    return "task_announce.tasks repeat an id";
  }
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::heartbeat_t& m, const MessageLimits& lim) {
  if (!stepOk(m.step, lim)) return "heartbeat.step out of range";
  if (m.phase < dtpp_lcm::heartbeat_t::PHASE_IDLE ||
      m.phase > dtpp_lcm::heartbeat_t::PHASE_EXECUTING) {
    return "heartbeat.phase unknown";
  }
  if (checkCell(m.cell, lim)) return "heartbeat.cell outside the grid";
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::join_request_t& m, const MessageLimits& lim) {
  if (m.last_step < -1 || m.last_step > lim.max_step) return "join.last_step out of range";
  if (m.cell_known != 0 && m.cell_known != 1) return "join.cell_known not 0/1";
  if (m.cell_known == 1 && checkCell(m.cell, lim)) return "join.cell outside the grid";
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::state_transfer_t& m, const MessageLimits& lim) {
  if (m.receiver != -1 && !agentAllowed(m.receiver, lim)) return "state.receiver unknown";
  if (!stepOk(m.step, lim)) return "state.step out of range";
  if (!countOk(m.num_tasks, m.tasks, lim.max_tasks)) return "state.num_tasks";
  std::vector<std::int32_t> task_ids;
  for (const auto& t : m.tasks) {
    if (const char* why = checkTask(t, lim)) return why;
    task_ids.push_back(t.id);
  }
  std::sort(task_ids.begin(), task_ids.end());
  if (std::adjacent_find(task_ids.begin(), task_ids.end()) != task_ids.end()) {
    return "state.tasks repeat an id";
  }
  if (!countOk(m.num_belief, m.belief, lim.max_belief_size, 1)) return "state.num_belief";
  double sum = 0.0;
  for (const auto p : m.belief) {
    if (!std::isfinite(p) || p < 0.0) return "state.belief entry negative or not finite";
    sum += p;
  }
  if (std::abs(sum - 1.0) > lim.belief_sum_tolerance) return "state.belief does not sum to 1";
  if (!countOk(m.num_robots, m.robots, lim.max_team_size)) return "state.num_robots";
  if (m.cells.size() != m.robots.size() || m.commitments.size() != m.robots.size()) {
    return "state.cells/commitments size";
  }
  if (!idsAscendingAllowed(m.robots, lim)) return "state.robots unknown or not ascending";
  for (const auto& c : m.cells) {
    if (checkCell(c, lim)) return "state.cells outside the grid";
  }
  for (const auto k : m.commitments) {
    if (k != kNoTask && !std::binary_search(task_ids.begin(), task_ids.end(), k)) {
      return "state.commitments name a task not in the set";
    }
  }
  return nullptr;
}

const char* checkMessage(const dtpp_lcm::ack_t& m, const MessageLimits& lim) {
  using A = dtpp_lcm::ack_t;
  if (!stepOk(m.step, lim)) return "ack.step out of range";
  const bool ready = m.kind == A::KIND_READY, resend = m.kind == A::KIND_RESEND;
  const bool task_ack = m.kind == A::KIND_TASK_ACK;
  if (!ready && !resend && !task_ack && m.kind != A::KIND_TRANSFER_ACK) return "ack.kind unknown";
  // Each field belongs to some kinds; in the others it must be NONE.
  if (ready ? m.addressee != A::NONE : !agentAllowed(m.addressee, lim)) {
    return "ack.addressee unknown (or set in a ready)";
  }
  if (ready ? m.admitted != A::NONE && !agentAllowed(m.admitted, lim) : m.admitted != A::NONE) {
    return "ack.admitted unknown (or set outside a ready)";
  }
  if (task_ack ? m.task < 0 : m.task != A::NONE)
    return "ack.task negative (or set outside a task ack)";
  if (resend) {
    if (m.resend_channel < 0 || m.resend_channel >= kNumTeamChannels) {
      return "ack.resend_channel unknown";
    }
    // Round ids: -1, 0, and max-sum rounds up to 1 + 3 (max_iterations - 1) + 2.
    if (m.resend_round < -1 || m.resend_round > 3 * static_cast<std::int64_t>(lim.max_iterations)) {
      return "ack.resend_round out of range";
    }
  } else if (m.resend_channel != A::NONE || m.resend_round != A::NONE) {
    return "ack.resend_channel/resend_round set outside a re-send request";
  }
  return nullptr;
}

void normalizeCounts(dtpp_lcm::task_t& t) {
  t.num_goal = wireCount(t.goal.size());
  t.num_reward = wireCount(t.reward.size());
  t.num_candidates = wireCount(t.candidates.size());
  t.num_goal_candidates = wireCount(t.goal_candidates.size());
}

void normalizeCounts(dtpp_lcm::barrier_t& m) {
  m.num_members = wireCount(m.members.size());
  m.num_acks = wireCount(m.acks.size());
}

void normalizeCounts(dtpp_lcm::maxsum_batch_t& m) {
  m.num_entries = wireCount(m.entries.size());
  for (auto& e : m.entries) e.num_values = wireCount(e.values.size());
}

void normalizeCounts(dtpp_lcm::resolution_t& m) {
  m.num_members = wireCount(m.members.size());
}

void normalizeCounts(dtpp_lcm::task_announce_t& m) {
  m.num_tasks = wireCount(m.tasks.size());
  for (auto& t : m.tasks) normalizeCounts(t);
}

void normalizeCounts(dtpp_lcm::heartbeat_t&) {}

void normalizeCounts(dtpp_lcm::join_request_t&) {}

void normalizeCounts(dtpp_lcm::state_transfer_t& m) {
  m.num_tasks = wireCount(m.tasks.size());
  for (auto& t : m.tasks) normalizeCounts(t);
  m.num_belief = wireCount(m.belief.size());
  m.num_robots = wireCount(m.robots.size());
}

void normalizeCounts(dtpp_lcm::ack_t&) {}

void normalizeCounts(dtpp_lcm::task_values_t& m) {
  m.num_entries = wireCount(m.steps_to_go.size());
}

// Value hosting: bounded, index-aligned, points sorted without repeats, valid states and
// actions, V_G in [0, 1], V_J <= 0, all finite.
const char* checkMessage(const dtpp_lcm::task_values_t& m, const MessageLimits& lim) {
  if (!stepOk(m.step, lim)) return "values.step out of range";
  if (m.task < 0 || m.task > (1 << 20)) return "values.task outside [0, 2^20]";
  if (!countOk(m.num_entries, m.steps_to_go, lim.max_value_entries)) return "values.num_entries";
  const std::size_t n = m.steps_to_go.size();
  if (m.states.size() != n || m.reach.size() != n || m.value.size() != n || m.actions.size() != n)
    return "values arrays of different sizes";
  for (std::size_t i = 0; i < n; ++i) {
    if (m.steps_to_go[i] < 0 || m.steps_to_go[i] > lim.max_step)
      return "values.steps_to_go out of range";
    if (m.states[i] < 0 || m.states[i] >= lim.num_states) return "values.states out of range";
    if (i > 0 && std::make_pair(m.steps_to_go[i], m.states[i]) <=
                     std::make_pair(m.steps_to_go[i - 1], m.states[i - 1]))
      return "values points not ascending";
    if (!std::isfinite(m.reach[i]) || m.reach[i] < 0.0 || m.reach[i] > 1.0)
      return "values.reach outside [0, 1]";
    if (!std::isfinite(m.value[i]) || m.value[i] > 0.0)
      return "values.value positive or not finite";
    if (m.actions[i] < 0 || m.actions[i] >= lim.num_actions) return "values.actions out of range";
  }
  return nullptr;
}

}  // namespace dtpp
