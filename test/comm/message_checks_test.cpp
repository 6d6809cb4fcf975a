// Range checks: a valid baseline of each type passes, and each rule rejects exactly the
// violation it names.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/message_checks.hpp"

namespace dtpp {
namespace {

MessageLimits limits() {
  MessageLimits l;
  l.agents = {1, 2, 3};
  l.grid_width = 5;
  l.grid_height = 4;
  l.num_observations = 8;
  l.max_step = 100;
  l.max_iterations = 50;
  l.max_team_size = 3;
  l.max_tasks = 2;
  l.max_domain = 3;
  l.max_entries = 4;
  l.max_goal_cells = 2;
  l.max_reward_levels = 3;
  l.max_belief_size = 4;
  l.num_goal_candidates = 3;
  return l;
}

// Applies each mutation to a copy of `base` and expects a rejection whose reason contains
// `expect`.
template <class Msg>
void expectRejections(const Msg& base,
                      const std::vector<std::pair<std::string, std::function<void(Msg&)>>>& cases) {
  const MessageLimits lim = limits();
  ASSERT_EQ(checkMessage(base, lim), nullptr);
  for (const auto& c : cases) {
    Msg m = base;
    c.second(m);
    const char* why = checkMessage(m, lim);
    ASSERT_NE(why, nullptr) << "not rejected: " << c.first;
    EXPECT_NE(std::string(why).find(c.first), std::string::npos)
        << "expected '" << c.first << "', got '" << why << "'";
  }
}

dtpp_lcm::task_t validTask(int id) {
  dtpp_lcm::task_t t{};
  t.id = id;
  t.t0 = 2;
  t.tf = 9;
  t.goal.resize(1);
  t.goal[0].x = 4;
  t.goal[0].y = 3;
  t.reward = {0, 5};
  t.candidates = {3, 1};
  normalizeCounts(t);
  return t;
}

TEST(MessageChecks, AgentAllowedUsesListOrRange) {
  MessageLimits l;
  l.min_agent_id = -2;
  l.max_agent_id = 2;
  EXPECT_TRUE(agentAllowed(-2, l));
  EXPECT_FALSE(agentAllowed(3, l));
  l.agents = {7};
  EXPECT_TRUE(agentAllowed(7, l));
  EXPECT_FALSE(agentAllowed(0, l));
}

TEST(MessageChecks, Barrier) {
  dtpp_lcm::barrier_t b{};
  b.step = 100;
  b.cell.x = 4;
  b.cell.y = 3;
  b.action = -1;
  b.observation = 7;
  b.members = {1, 2, 3};
  b.acks = {2};
  normalizeCounts(b);
  using M = dtpp_lcm::barrier_t;
  expectRejections<M>(b, {{"step", [](M& m) { m.step = 101; }},
                          {"step", [](M& m) { m.step = -1; }},
                          {"cell", [](M& m) { m.cell.x = 5; }},
                          {"cell", [](M& m) { m.cell.y = -1; }},
                          {"action", [](M& m) { m.action = 5; }},
                          {"action", [](M& m) { m.action = -2; }},
                          {"observation", [](M& m) { m.observation = 8; }},
                          {"num_members", [](M& m) { m.num_members = 2; }},
                          {"num_members", [](M& m) { m.members.push_back(4), normalizeCounts(m); }},
                          {"members",
                           [](M& m) {
                             m.members = {1, 4}, normalizeCounts(m);
                           }},
                          {"members",
                           [](M& m) {
                             m.members = {2, 1}, normalizeCounts(m);
                           }},
                          {"members",
                           [](M& m) {
                             m.members = {2, 2}, normalizeCounts(m);
                           }},
                          {"acks", [](M& m) { m.acks = {9}, normalizeCounts(m); }},
                          {"num_acks", [](M& m) { m.num_acks = -1; }}});
}

TEST(MessageChecks, MaxSumBatch) {
  dtpp_lcm::maxsum_batch_t b{};
  b.step = 3;
  b.iteration = 50;
  b.changed = 1;
  dtpp_lcm::maxsum_entry_t e{};
  e.kind = dtpp_lcm::maxsum_entry_t::KIND_R;
  e.receiver = 2;
  e.task = -5;  // task ids are any int but NO_TASK
  e.values = {1.0, -2.0, 0.0};
  b.entries = {e, e};
  b.entries[1].task = -4;
  normalizeCounts(b);
  using M = dtpp_lcm::maxsum_batch_t;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectRejections<M>(
      b, {{"iteration", [](M& m) { m.iteration = 51; }},
          {"changed", [](M& m) { m.changed = 2; }},
          {"num_entries", [](M& m) { m.entries.resize(5), normalizeCounts(m); }},
          {"kind", [](M& m) { m.entries[1].kind = 2; }},
          {"receiver", [](M& m) { m.entries[0].receiver = 4; }},
          {"NO_TASK", [](M& m) { m.entries[0].task = dtpp_lcm::state_transfer_t::NO_TASK; }},
          {"num_values", [](M& m) { m.entries[0].values.clear(), normalizeCounts(m); }},
          {"num_values", [](M& m) { m.entries[0].values.resize(4), normalizeCounts(m); }},
          {"num_values", [](M& m) { m.entries[0].num_values = 2; }},
          {"finite", [nan](M& m) { m.entries[1].values[2] = nan; }},
          {"finite", [inf](M& m) { m.entries[1].values[0] = -inf; }},
          {"repeat", [](M& m) { m.entries[1].task = m.entries[0].task; }}});
}

TEST(MessageChecks, Resolution) {
  dtpp_lcm::resolution_t r{};
  r.header.sender = 2;
  r.step = 0;
  r.host = 2;
  r.members = {2, 3};
  r.actions = {0, 4};
  normalizeCounts(r);
  using M = dtpp_lcm::resolution_t;
  expectRejections<M>(
      r, {{"host is not the sender", [](M& m) { m.host = 3; }},
          {"host not a member",
           [](M& m) {
             m.members = {1, 3}, normalizeCounts(m);
           }},
          {"actions size", [](M& m) { m.actions.push_back(1); }},
          {"num_members", [](M& m) { m.members.clear(), m.actions.clear(), normalizeCounts(m); }},
          {"actions out of range", [](M& m) { m.actions[1] = 5; }},
          {"members", [](M& m) {
             m.members = {3, 2};
           }}});
}

// Value hosting: bounded, aligned, ascending points, valid states and actions, V_G in [0, 1],
// V_J <= 0, finite.
TEST(MessageChecks, TaskValues) {
  dtpp_lcm::task_values_t v{};
  v.step = 3;
  v.task = 7;
  v.steps_to_go = {2, 5, 5};
  v.states = {9, 0, 19};
  v.reach = {0.0, 1.0, 0.25};
  v.value = {-3.5, 0.0, -1.0};
  v.actions = {4, 0, 2};
  normalizeCounts(v);
  using M = dtpp_lcm::task_values_t;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  MessageLimits lim = limits();
  lim.num_states = 20;
  lim.max_value_entries = 3;
  ASSERT_EQ(checkMessage(v, lim), nullptr);
  const std::vector<std::pair<std::string, std::function<void(M&)>>> cases{
      {"step", [](M& m) { m.step = -1; }},
      {"task", [](M& m) { m.task = -1; }},
      {"task", [](M& m) { m.task = (1 << 20) + 1; }},
      {"num_entries", [](M& m) { m.num_entries = 2; }},
      {"num_entries",
       [](M& m) {
         m.steps_to_go.push_back(6), m.states.push_back(1), m.reach.push_back(0.5),
             m.value.push_back(-1.0), m.actions.push_back(0), normalizeCounts(m);
       }},
      {"different sizes", [](M& m) { m.reach.pop_back(); }},
      {"steps_to_go", [](M& m) { m.steps_to_go[0] = -1; }},
      {"states out of range", [](M& m) { m.states[2] = 20; }},
      {"states out of range", [](M& m) { m.states[0] = -1; }},
      {"not ascending", [](M& m) { m.states[2] = 0; }},
      {"not ascending", [](M& m) { m.steps_to_go[0] = 6; }},
      {"reach", [](M& m) { m.reach[1] = 1.0000001; }},
      {"reach", [](M& m) { m.reach[0] = -0.1; }},
      {"reach", [nan](M& m) { m.reach[2] = nan; }},
      {"value", [](M& m) { m.value[1] = 1e-300; }},
      {"value", [inf](M& m) { m.value[0] = -inf; }},
      {"value", [nan](M& m) { m.value[2] = nan; }},
      {"actions", [](M& m) { m.actions[1] = 5; }},
      {"actions", [](M& m) { m.actions[0] = -1; }}};
  for (const auto& c : cases) {
    M m = v;
    c.second(m);
    const char* why = checkMessage(m, lim);
    ASSERT_NE(why, nullptr) << "not rejected: " << c.first;
    EXPECT_NE(std::string(why).find(c.first), std::string::npos)
        << "expected '" << c.first << "', got '" << why << "'";
  }
}

TEST(MessageChecks, TaskAnnounceAndNestedTask) {
  dtpp_lcm::task_announce_t a{};
  a.step = 5;
  a.tasks = {validTask(1), validTask(-4)};
  normalizeCounts(a);
  using M = dtpp_lcm::task_announce_t;
  expectRejections<M>(
      a, {{"repeat", [](M& m) { m.tasks[1].id = 1; }},
          {"num_tasks", [](M& m) { m.tasks.push_back(validTask(9)), normalizeCounts(m); }},
          {"NO_TASK", [](M& m) { m.tasks[0].id = dtpp_lcm::state_transfer_t::NO_TASK; }},
          {"t0/tf", [](M& m) { m.tasks[0].tf = 1; }},
          {"t0/tf", [](M& m) { m.tasks[0].t0 = -1; }},
          {"t0/tf", [](M& m) { m.tasks[0].tf = 101; }},
          {"num_goal", [](M& m) { m.tasks[0].goal.clear(), normalizeCounts(m); }},
          {"num_goal", [](M& m) { m.tasks[0].goal.resize(3), normalizeCounts(m); }},
          {"goal cell", [](M& m) { m.tasks[0].goal[0].x = 5; }},
          {"num_reward", [](M& m) { m.tasks[0].reward.clear(), normalizeCounts(m); }},
          {"reward not finite",
           [](M& m) { m.tasks[0].reward[0] = std::numeric_limits<double>::infinity(); }},
          {"candidates",
           [](M& m) {
             m.tasks[0].candidates = {1, 1}, normalizeCounts(m);
           }},
          {"candidates", [](M& m) { m.tasks[0].candidates = {0}, normalizeCounts(m); }},
          {"goal_candidates out of range",
           [](M& m) { m.tasks[0].goal_candidates = {3}, normalizeCounts(m); }},
          {"goal_candidates out of range",
           [](M& m) { m.tasks[0].goal_candidates = {-1}, normalizeCounts(m); }},
          {"goal_candidates repeated",
           [](M& m) {
             m.tasks[0].goal_candidates = {2, 0, 2}, normalizeCounts(m);
           }},
          {"num_goal_candidates",
           [](M& m) {
             m.tasks[0].goal_candidates = {0, 1, 2, 0}, normalizeCounts(m);
           }},
          {"secondary", [](M& m) { m.tasks[0].secondary = 2; }},
          {"secondary", [](M& m) { m.tasks[0].secondary = -1; }}});
}

// Issue 17: a goal may be all uncertain candidates (no certain cell), measured in time.
TEST(MessageChecks, TaskOfGoalCandidatesOnly) {
  dtpp_lcm::task_announce_t a{};
  a.step = 5;
  a.tasks = {validTask(1)};
  a.tasks[0].goal.clear();
  a.tasks[0].goal_candidates = {2, 0};
  a.tasks[0].secondary = dtpp_lcm::task_t::SECONDARY_TIME;
  normalizeCounts(a);
  const MessageLimits lim = limits();
  EXPECT_EQ(checkMessage(a, lim), nullptr);
  a.tasks[0].goal_candidates.clear();
  normalizeCounts(a);
  const char* why = checkMessage(a, lim);
  ASSERT_NE(why, nullptr);
  EXPECT_NE(std::string(why).find("no goal cell and no goal candidate"), std::string::npos) << why;
}

TEST(MessageChecks, HeartbeatJoinAck) {
  dtpp_lcm::heartbeat_t h{};
  h.phase = dtpp_lcm::heartbeat_t::PHASE_EXECUTING;
  using H = dtpp_lcm::heartbeat_t;
  expectRejections<H>(h, {{"phase", [](H& m) { m.phase = 5; }},
                          {"phase", [](H& m) { m.phase = -1; }},
                          {"cell", [](H& m) { m.cell.y = 4; }}});
  dtpp_lcm::join_request_t j{};
  j.last_step = -1;
  j.cell_known = 0;
  j.cell.x = 99;  // ignored while cell_known == 0
  using J = dtpp_lcm::join_request_t;
  expectRejections<J>(j, {{"cell outside", [](J& m) { m.cell_known = 1; }},
                          {"cell_known", [](J& m) { m.cell_known = 2; }},
                          {"last_step", [](J& m) { m.last_step = -2; }}});
  // ack_t: each kind with its own fields, the others NONE (one encoding per message).
  using K = dtpp_lcm::ack_t;
  K k{};
  k.kind = K::KIND_RESEND;
  k.step = 4;
  k.addressee = 3;
  k.admitted = k.task = K::NONE;
  k.resend_channel = kNumTeamChannels - 1;
  k.resend_round = -1;
  expectRejections<K>(k, {{"kind", [](K& m) { m.kind = 4; }},
                          {"resend_channel", [](K& m) { m.resend_channel = kNumTeamChannels; }},
                          {"addressee", [](K& m) { m.addressee = 0; }},
                          {"resend_round", [](K& m) { m.resend_round = -2; }},
                          {"admitted", [](K& m) { m.admitted = 3; }},
                          {"task", [](K& m) { m.task = 5; }}});
  K ready = k;
  ready.kind = K::KIND_READY;
  ready.addressee = K::NONE;
  ready.resend_channel = K::NONE;
  ready.resend_round = K::NONE;
  EXPECT_EQ(checkMessage(ready, limits()), nullptr);
  ready.admitted = 2;
  expectRejections<K>(ready, {{"admitted", [](K& m) { m.admitted = 0; }},
                              {"addressee", [](K& m) { m.addressee = 2; }},
                              {"resend_channel", [](K& m) { m.resend_channel = 0; }},
                              {"resend_round", [](K& m) { m.resend_round = 0; }},
                              {"task", [](K& m) { m.task = 0; }}});
  K task_ack = ready;
  task_ack.kind = K::KIND_TASK_ACK;
  task_ack.admitted = K::NONE;
  task_ack.addressee = 1;
  task_ack.task = 17;
  expectRejections<K>(task_ack, {{"task", [](K& m) { m.task = K::NONE; }},
                                 {"addressee", [](K& m) { m.addressee = K::NONE; }},
                                 {"admitted", [](K& m) { m.admitted = 1; }}});
  K transfer_ack = task_ack;
  transfer_ack.kind = K::KIND_TRANSFER_ACK;
  transfer_ack.task = K::NONE;
  expectRejections<K>(transfer_ack, {{"task", [](K& m) { m.task = 17; }},
                                     {"resend_round", [](K& m) { m.resend_round = 3; }}});
}

TEST(MessageChecks, StateTransfer) {
  dtpp_lcm::state_transfer_t s{};
  s.receiver = -1;
  s.step = 7;
  s.tasks = {validTask(10)};
  s.belief = {0.5, 0.5};
  s.robots = {1, 3};
  s.cells.resize(2);
  s.commitments = {10, dtpp_lcm::state_transfer_t::NO_TASK};
  normalizeCounts(s);
  using M = dtpp_lcm::state_transfer_t;
  expectRejections<M>(s, {{"receiver", [](M& m) { m.receiver = 0; }},
                          {"belief does not sum", [](M& m) { m.belief[0] = 0.6; }},
                          {"belief entry",
                           [](M& m) {
                             m.belief = {1.5, -0.5};
                           }},
                          {"num_belief", [](M& m) { m.belief.clear(), normalizeCounts(m); }},
                          {"num_belief", [](M& m) { m.belief.assign(5, 0.2), normalizeCounts(m); }},
                          {"commitments name a task", [](M& m) { m.commitments[1] = 11; }},
                          {"cells/commitments size", [](M& m) { m.cells.pop_back(); }},
                          {"robots",
                           [](M& m) {
                             m.robots = {3, 1};
                           }},
                          {"state.cells", [](M& m) { m.cells[0].x = -1; }}});
  // Tolerance: 1e-7 off is accepted, 1e-5 off is not.
  M near = s;
  near.belief[0] += 1e-7;
  EXPECT_EQ(checkMessage(near, limits()), nullptr);
  near.belief[0] += 1e-5;
  EXPECT_NE(checkMessage(near, limits()), nullptr);
}

TEST(MessageChecks, NormalizeCountsMarksOversizeVectors) {
  dtpp_lcm::barrier_t b{};
  b.members.assign(kMaxWireArray + 1, 1);
  normalizeCounts(b);
  EXPECT_EQ(b.num_members, -1);
  EXPECT_NE(checkMessage(b, MessageLimits{}), nullptr);
}

}  // namespace
}  // namespace dtpp
