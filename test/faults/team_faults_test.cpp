// Robot failures and rejoins in an in-process team (issue 6 item 5): the survivors agree on the
// member set and on every decision, the robot that left never moves again and nobody enters its
// cells (zero vertex and swap collisions in the true world), its tasks go to the others, and a
// restarted robot comes back through a state transfer holding exactly the team's state.

#include "team_harness.hpp"

namespace dtpp::test {
namespace {

const char* kThree = DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml";

// Every step t: every live member reported, all of them hold the same digests and member set,
// and the member set recorded by the world (identical on every robot) matches.
// `died`: robot -> step it died in after committing (it has no record of that step).
void expectAgreement(const TeamResult& r, int steps, const std::map<AgentId, Time>& died = {}) {
  EXPECT_TRUE(r.errors.empty()) << (r.errors.empty() ? "" : r.errors.front());
  EXPECT_EQ(r.view_disagreements, 0);
  for (Time t = 0; t <= steps; ++t) {
    auto v = r.views.find(t);
    ASSERT_NE(v, r.views.end()) << "step " << t << " never committed";
    const RuntimeStepRecord* first = nullptr;
    for (AgentId a : v->second) {
      auto d = died.find(a);
      if (d != died.end() && d->second == t) continue;
      auto rec = r.records.find({t, a});
      ASSERT_NE(rec, r.records.end()) << "t=" << t << " robot " << a << " has no record";
      EXPECT_EQ(rec->second.members, v->second) << "t=" << t << " robot " << a;
      EXPECT_TRUE(rec->second.digests_agree) << "t=" << t << " robot " << a;
      if (!first) first = &rec->second;
      EXPECT_EQ(rec->second.task_digest, first->task_digest) << "t=" << t;
      EXPECT_EQ(rec->second.state_digest, first->state_digest) << "t=" << t;
      EXPECT_EQ(rec->second.expected_pure_reward, first->expected_pure_reward) << "t=" << t;
    }
  }
}

// The records before `until` are dtpp_run's exactly.
void expectExactPrefix(const Records& offline, const TeamResult& r, Time until) {
  for (const auto& [key, ref] : offline) {
    if (key.first >= until) continue;
    auto got = r.records.find(key);
    ASSERT_NE(got, r.records.end()) << "t=" << key.first << " robot " << key.second;
    expectSameDecision(key, got->second, ref);
  }
}

// From the first step without `dead` on, it is never a member and never moves.
void expectGoneForGood(const TeamResult& r, AgentId dead, int steps, Time* left_at) {
  Time first = -1;
  for (const auto& [t, v] : r.views)
    if (std::find(v.begin(), v.end(), dead) == v.end()) {
      first = t;
      break;
    }
  ASSERT_GE(first, 0) << "robot " << dead << " never left the team";
  for (Time t = first; t <= steps; ++t) {
    const auto& v = r.views.at(t);
    EXPECT_EQ(std::find(v.begin(), v.end(), dead), v.end()) << "t=" << t;
  }
  // Its last command (if any) belongs to step first - 1; from first + 1 on it stands still.
  for (Time t = first + 1; t <= steps; ++t)
    EXPECT_EQ(r.cells.at(t).at(dead), r.cells.at(first).at(dead)) << "t=" << t;
  EXPECT_EQ(r.commands_from_dead, 0);
  *left_at = first;
}

// Someone is committed after `from`: the tasks went to the survivors.
void expectReallocated(const TeamResult& r, Time from, int steps, AgentId dead) {
  int committed = 0;
  for (const auto& [key, rec] : r.records)
    if (key.first > from && key.first <= steps && key.second != dead && rec.commitment) ++committed;
  EXPECT_GT(committed, 0);
}

struct Case {
  DeathPoint point;
  double loss;
};

class RobotDeath : public ::testing::TestWithParam<Case> {};

TEST_P(RobotDeath, SurvivorsAgreeReallocateAndNeverCollide) {
  const Models m(kThree);
  const int steps = 20, die = 6;
  const AgentId dead = 2;
  const TeamResult r = runTeam(m, 9, steps, GetParam().loss, {{dead, {die, GetParam().point}}});
  expectAgreement(r, steps, {{dead, die}});
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  Time left = -1;
  expectGoneForGood(r, dead, steps, &left);
  EXPECT_TRUE(left == die || left == die + 1) << "left at " << left;
  expectReallocated(r, left, steps, dead);
  // Up to the death the team was the offline loop; the digests matched at every step.
  expectExactPrefix(runOffline(m, 9, steps), r, die);
  for (const auto& [id, n] : r.mismatches) EXPECT_EQ(n, 0) << "robot " << id;
}

INSTANTIATE_TEST_SUITE_P(
    Points, RobotDeath,
    ::testing::Values(Case{DeathPoint::kStepStart, 0.0}, Case{DeathPoint::kMaxSum, 0.0},
                      Case{DeathPoint::kReady, 0.0}, Case{DeathPoint::kCommitted, 0.0},
                      Case{DeathPoint::kCommanded, 0.0}, Case{DeathPoint::kStepStart, 0.2},
                      Case{DeathPoint::kMaxSum, 0.2}, Case{DeathPoint::kReady, 0.2}));

// The lowest id is the relay, the admitter and the usual Loc_res host.
TEST(RobotDeath, LowestIdDyingAfterItsCommitLeavesTheOthersConsistent) {
  const Models m(kThree);
  const int steps = 16;
  const TeamResult r = runTeam(m, 9, steps, 0.0, {{1, {5, DeathPoint::kCommitted}}});
  expectAgreement(r, steps, {{1, 5}});
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  Time left = -1;
  expectGoneForGood(r, 1, steps, &left);
  EXPECT_EQ(left, 6);
}

TEST(RobotDeath, TwoRobotsDyingLeaveOneWorking) {
  const Models m(kThree);
  const int steps = 14;
  const TeamResult r =
      runTeam(m, 9, steps, 0.1, {{1, {4, DeathPoint::kMaxSum}}, {3, {7, DeathPoint::kStepStart}}});
  expectAgreement(r, steps);
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  EXPECT_EQ(r.views.at(steps), std::vector<AgentId>{2});
}

// A robot whose planner never starts: after startup_timeout the others run without it, its cell
// blocked from step 0 on.
TEST(RobotDeath, ARobotThatNeverStartsIsLeftOutAtStepZero) {
  const Models m(kThree);
  const int steps = 12;
  RuntimeOptions o = testRuntimeOptions();
  o.startup_timeout = std::chrono::milliseconds(1500);
  const TeamResult r = runTeam(m, 9, steps, 0.0, {{3, {0, DeathPoint::kStepStart}}}, o);
  expectAgreement(r, steps);
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  EXPECT_EQ(r.views.at(0), (std::vector<AgentId>{1, 2}));
  for (Time t = 0; t <= steps; ++t) EXPECT_EQ(r.cells.at(t).at(3), m.scenario.agent(3)->start);
}

class Rejoin : public ::testing::TestWithParam<Case> {};

TEST_P(Rejoin, RestartedRobotComesBackWithTheTeamState) {
  const Models m(kThree);
  const int steps = 22, die = 5;
  Fault f{die, GetParam().point, true, std::chrono::milliseconds(50)};
  const TeamResult r = runTeam(m, 9, steps, GetParam().loss, {{2, f}});
  expectAgreement(r, steps, {{2, die}});
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  // Gone for a while, then back for good.
  Time left = -1, back = -1;
  for (const auto& [t, v] : r.views) {
    const bool in = std::find(v.begin(), v.end(), 2) != v.end();
    if (!in && left < 0) left = t;
    if (in && left >= 0 && back < 0) back = t;
    if (back >= 0) {
      EXPECT_TRUE(in) << "t=" << t;
    }
  }
  ASSERT_GE(left, 0);
  ASSERT_GT(back, left) << "robot 2 was not re-admitted";
  EXPECT_LE(back, steps - 3);
  // Its records after the rejoin carry the team's digests (checked in expectAgreement) and it
  // is a full member: it plans (and may commit) like the others.
  EXPECT_TRUE(r.records.count({back, 2}));
  EXPECT_EQ(r.mismatches.at(2), 0);
}

// A robot that stalls (no messages) for longer than member_timeout is dropped although it lives
// (false suspicion); when it wakes up it finds itself excluded and rejoins.
TEST(FalseSuspicion, AStalledRobotIsDroppedAndRejoinsByItself) {
  const Models m(kThree);
  const int steps = 20;
  Fault f{6, DeathPoint::kMaxSum};
  f.stall = std::chrono::milliseconds(1300);  // member_timeout is 1 s
  // Robots take 100 ms per step: the team is still running when robot 2 wakes up.
  const TeamResult r =
      runTeam(m, 9, steps, 0.0, {{2, f}}, testRuntimeOptions(), {}, std::chrono::milliseconds(100));
  expectAgreement(r, steps, {{2, 6}});
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  EXPECT_EQ(r.views.at(6), (std::vector<AgentId>{1, 3}));
  EXPECT_EQ(r.views.at(steps), (std::vector<AgentId>{1, 2, 3}));
  EXPECT_EQ(r.mismatches.at(2), 0);
}

INSTANTIATE_TEST_SUITE_P(Points, Rejoin,
                         ::testing::Values(Case{DeathPoint::kStepStart, 0.0},
                                           Case{DeathPoint::kCommanded, 0.0},
                                           Case{DeathPoint::kMaxSum, 0.2}));

}  // namespace
}  // namespace dtpp::test
