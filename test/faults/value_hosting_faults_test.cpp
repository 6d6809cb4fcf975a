// Value hosting under faults (issue 16 item 4): a member that dies mid-run leaves its tasks to
// new hosts (chosen over the smaller member set), which synthesize them on the spot; the team's
// decisions are exactly those of the same run without value hosting (every robot synthesizing
// everything), the reference with fewer members, and no robot synthesizes more than it hosts.

#include "team_harness.hpp"

namespace dtpp::test {
namespace {

const char* kThree = DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml";

void expectSameDecisions(const TeamResult& ref, const TeamResult& got) {
  EXPECT_TRUE(ref.errors.empty()) << (ref.errors.empty() ? "" : ref.errors.front());
  EXPECT_TRUE(got.errors.empty()) << (got.errors.empty() ? "" : got.errors.front());
  EXPECT_EQ(ref.views, got.views);
  ASSERT_EQ(ref.records.size(), got.records.size());
  for (const auto& [key, r] : ref.records) {
    auto it = got.records.find(key);
    ASSERT_NE(it, got.records.end()) << "t=" << key.first << " robot " << key.second;
    const RuntimeStepRecord& g = it->second;
    expectSameDecision(key, g, r);
    EXPECT_TRUE(g.digests_agree) << "t=" << key.first << " robot " << key.second;
  }
  EXPECT_EQ(ref.cells, got.cells);
}

struct Case {
  DeathPoint point;
  double loss;
};

class HostDeath : public ::testing::TestWithParam<Case> {};

TEST_P(HostDeath, DecisionsEqualTheRunWithoutHosting) {
  const Models m(kThree);
  const int steps = 20, die = 6;
  const std::map<AgentId, Fault> faults{{2, {die, GetParam().point}}};
  RuntimeOptions off = testRuntimeOptions(), on = testRuntimeOptions();
  off.value_hosting = false;
  on.value_hosting = true;
  const TeamResult ref = runTeam(m, 9, steps, GetParam().loss, faults, off);
  const TeamResult got = runTeam(m, 9, steps, GetParam().loss, faults, on);
  expectSameDecisions(ref, got);
  EXPECT_EQ(countTrueCollisions(got.cells), 0);
  ASSERT_EQ(got.views.at(steps), (std::vector<AgentId>{1, 3}));
  int hosted = 0, synthesized = 0;
  for (AgentId id : {1, 3}) {
    const RuntimeStatus& s = got.status.at(id);
    EXPECT_LE(got.synthesized.at(id), s.tasks_hosted) << "robot " << id;
    EXPECT_EQ(s.values_refused, 0) << "robot " << id;
    EXPECT_EQ(got.mismatches.at(id), 0) << "robot " << id;
    hosted += s.tasks_hosted;
    synthesized += got.synthesized.at(id);
    // Without hosting every survivor synthesized every task.
    EXPECT_EQ(ref.synthesized.at(id), ref.synthesized.at(1));
  }
  EXPECT_GT(hosted, 0);
  EXPECT_LT(synthesized, ref.synthesized.at(1) + ref.synthesized.at(3));
  RecordProperty("synthesized_hosting", std::to_string(synthesized));
  RecordProperty("synthesized_without",
                 std::to_string(ref.synthesized.at(1) + ref.synthesized.at(3)));
}

INSTANTIATE_TEST_SUITE_P(Points, HostDeath,
                         ::testing::Values(Case{DeathPoint::kStepStart, 0.0},
                                           Case{DeathPoint::kMaxSum, 0.0},
                                           Case{DeathPoint::kMaxSum, 0.2}));

}  // namespace
}  // namespace dtpp::test
