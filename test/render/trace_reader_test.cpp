#include "dtpp/render/trace_reader.hpp"

#include <gtest/gtest.h>

#include "dtpp/core/error.hpp"
#include "render_test_util.hpp"

namespace dtpp {
namespace {

const std::string kLine0 =
    R"({"t": 0, "robots": [{"id": 1, "cell": [2, 1], "action": null, "commitment": 3}],)"
    R"( "tasks": [{"id": 3, "goal": [[4, 4]], "t0": 0, "tf": 8, "time_left": 8,)"
    R"( "reward": [0, 50, 50], "expected_pure_reward": 41.2, "arrived": []}],)"
    R"( "belief": [0.5, 0.2, 1.0], "true_blocked": [false, true, true],)"
    R"( "rewards_collected": [], "collisions": {"vertex": 0, "swap": 0}})";

InputError parseError(const std::string& text) {
  try {
    parseTrace(text, "t.jsonl");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for: " << text;
  return InputError("", "", "", "");
}

TEST(TraceReader, ReadsEveryDocumentedField) {
  const std::string line1 =
      R"({"t": 1, "robots": [{"id": 1, "cell": [2, 2], "action": "N", "commitment": null,)"
      R"( "next_action": "E"}],)"
      R"( "tasks": [], "belief": [0.4, 0.1, 1.0], "true_blocked": [false, true, true],)"
      R"( "rewards_collected": [{"task": 2, "arrivals": 1, "reward": 50.0}],)"
      R"( "collisions": {"vertex": 1, "swap": 2}})";
  const Trace tr = parseTrace(kLine0 + "\n\n" + line1 + "\n", "t.jsonl");
  ASSERT_EQ(tr.records.size(), 2u);
  const TraceRecord& a = tr.records[0];
  EXPECT_EQ(a.t, 0);
  EXPECT_EQ(a.line, 1);
  ASSERT_EQ(a.robots.size(), 1u);
  EXPECT_EQ(a.robots[0].cell, (Cell{2, 1}));
  EXPECT_FALSE(a.robots[0].action);
  EXPECT_EQ(a.robots[0].commitment, 3);
  ASSERT_EQ(a.tasks.size(), 1u);
  EXPECT_EQ(a.tasks[0].goal.front(), (Cell{4, 4}));
  EXPECT_EQ(a.tasks[0].tf, 8);
  EXPECT_EQ(a.tasks[0].time_left, 8);
  EXPECT_DOUBLE_EQ(*a.tasks[0].expected_pure_reward, 41.2);
  EXPECT_EQ(a.belief, (std::vector<double>{0.5, 0.2, 1.0}));
  EXPECT_EQ(a.true_blocked, (std::vector<bool>{false, true, true}));
  const TraceRecord& b = tr.records[1];
  EXPECT_EQ(b.line, 3);
  EXPECT_EQ(*b.robots[0].action, "N");
  EXPECT_FALSE(b.robots[0].commitment);
  EXPECT_EQ(*b.robots[0].next_action, "E");
  EXPECT_FALSE(a.robots[0].next_action);
  ASSERT_EQ(b.rewards_collected.size(), 1u);
  EXPECT_DOUBLE_EQ(b.rewards_collected[0].reward, 50.0);
  EXPECT_EQ(b.vertex_collisions, 1);
  EXPECT_EQ(b.swap_collisions, 2);
  EXPECT_EQ(tr.indexOf(1), 1);
  EXPECT_EQ(tr.indexOf(5), -1);
}

TEST(TraceReader, TimeLeftDefaultsToTfMinusT) {
  const Trace tr = parseTrace(
      R"({"t": 3, "robots": [], "tasks": [{"id": 1, "goal": [[0, 0]], "tf": 8}], "belief": []})",
      "t.jsonl");
  EXPECT_EQ(tr.records[0].tasks[0].time_left, 5);
}

TEST(TraceReader, ErrorsNameFileLineFieldAndValue) {
  InputError e = parseError(kLine0 + "\n{not json");
  EXPECT_EQ(e.file(), "t.jsonl:2");
  EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);

  e = parseError(R"({"t": 0, "robots": [{"id": 1, "cell": [2]}], "belief": []})");
  EXPECT_EQ(e.file(), "t.jsonl:1");
  EXPECT_EQ(e.field(), "robots[0].cell");
  EXPECT_EQ(e.value(), "[2]");

  e = parseError(R"({"t": 0, "robots": [], "belief": [0.5, 1.5]})");
  EXPECT_EQ(e.field(), "belief[1]");
  EXPECT_EQ(e.value(), "1.5");

  e = parseError(R"({"t": 0, "robots": []})");
  EXPECT_EQ(e.field(), "belief");

  e = parseError(R"({"t": "zero", "robots": [], "belief": []})");
  EXPECT_EQ(e.field(), "t");
  EXPECT_EQ(e.value(), "\"zero\"");

  e = parseError(R"({"t": 0, "robots": [{"id": 1, "cell": [0, 0], "action": 3}], "belief": []})");
  EXPECT_EQ(e.field(), "robots[0].action");

  e = parseError(kLine0 + "\n" + kLine0);
  EXPECT_EQ(e.file(), "t.jsonl:2");
  EXPECT_EQ(e.field(), "t");

  e = parseError(R"({"t": 0, "robots": [], "tasks": [{"id": 1, "goal": []}], "belief": []})");
  EXPECT_EQ(e.field(), "tasks[0].goal");

  e = parseError("\n  \n");
  EXPECT_NE(std::string(e.what()).find("no records"), std::string::npos);
}

TEST(TraceReader, LoadsTheTestTraceAndReportsMissingFiles) {
  const Trace tr = loadTrace(test::renderDataPath("two_robots.jsonl"));
  EXPECT_EQ(tr.records.size(), 5u);
  EXPECT_EQ(tr.records.back().t, 4);
  try {
    loadTrace("/nonexistent/trace.jsonl");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.value(), "/nonexistent/trace.jsonl");
  }
}

}  // namespace
}  // namespace dtpp
