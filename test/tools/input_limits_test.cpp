// The shared input guards (include/dtpp/core/input_limits.hpp, json_input.hpp,
// synthesis_budget.hpp): bounded file reading, bounded JSON nesting, duplicate keys, short value
// texts and the synthesis memory estimate against its closed form.

#include <gtest/gtest.h>

#include <string>

#include "dtpp/core/error.hpp"
#include "dtpp/core/input_limits.hpp"
#include "dtpp/core/json_input.hpp"
#include "dtpp/core/synthesis_budget.hpp"

namespace dtpp {
namespace {

std::string nested(int depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

TEST(ReadInputFile, StopsAtTheLimitOnDevices) {
  try {
    readInputFile("/dev/zero", 1 << 20, "test");
    FAIL() << "read /dev/zero to the end";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "(file)");
    EXPECT_NE(std::string(e.what()).find("larger than the limit of 1 MiB"), std::string::npos);
  }
  EXPECT_THROW(readInputFile("/nonexistent/file", 100, "test"), InputError);
  EXPECT_THROW(readInputFile("/tmp", 100, "test"), InputError);
  const std::string readme =
      readInputFile(std::string(DTPP_SOURCE_DIR) + "/package.xml", 1 << 20, "x");
  EXPECT_NE(readme.find("<package"), std::string::npos);
}

TEST(ParseJsonBounded, AcceptsTheLimitAndRefusesOneMore) {
  EXPECT_NO_THROW(parseJsonBounded(nested(limits::kJsonDepth), "t"));
  try {
    parseJsonBounded(nested(limits::kJsonDepth + 1), "t");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "(document)");
    EXPECT_NE(std::string(e.what()).find("deeper than the limit"), std::string::npos);
  }
  // Deep enough to overflow the stack of anything recursive: refused while parsing.
  EXPECT_THROW(parseJsonBounded(nested(1000000), "t"), InputError);
  EXPECT_THROW(parseJsonBounded(std::string(300000, '{'), "t"), InputError);
}

TEST(ParseJsonBounded, RefusesDuplicateKeysAtAnyLevel) {
  EXPECT_NO_THROW(parseJsonBounded(R"({"a": {"b": 1}, "b": {"b": 2}})", "t"));
  EXPECT_THROW(parseJsonBounded(R"({"a": 1, "a": 2})", "t"), InputError);
  EXPECT_THROW(parseJsonBounded(R"([{"x": {"a": 1, "a": 1}}])", "t"), InputError);
  EXPECT_THROW(parseJsonBounded("{not json}", "t"), InputError);
}

TEST(JsonValueText, CutsLongValues) {
  EXPECT_EQ(jsonValueText(nlohmann::json::parse("[9, 0]")), "[9,0]");
  const std::string text = jsonValueText(nlohmann::json(std::string(1000, 'x')));
  EXPECT_EQ(text.size(), 83u);
  EXPECT_EQ(text.substr(80), "...");
}

Scenario corridor(int length, int uncertain, int tf) {
  std::string row(length, '.');
  for (int i = 0; i < uncertain; ++i) row[1 + i] = 'u';
  std::string yaml = "grid: [\"" + row + "\"]\nmodel: {max_uncertain_cells: 12}\n" +
                     "agents: [{id: 1, start: [0, 0]}]\n" + "tasks: [{id: 1, goal: [[" +
                     std::to_string(length - 1) + ", 0]], tf: " + std::to_string(tf) +
                     ", reward: [0, 1]}]\n";
  return parseScenario(yaml, "corridor");
}

TEST(SynthesisEstimate, MatchesItsClosedForm) {
  // MDP: S * A * 128 + H * S * 24 bytes.
  const SynthesisEstimate mdp = estimateSynthesis(corridor(10, 0, 20));
  EXPECT_EQ(mdp.states, 10);
  EXPECT_EQ(mdp.envs, 1);
  EXPECT_EQ(mdp.horizon, 20);
  EXPECT_EQ(mdp.bytes, 10u * 5 * 128 + 20u * 10 * 24);
  // MOMDP with N_u = 3 (E = 8), 64 belief points: S*E^2*16 + S*A*E*128 + S*A*E*32 +
  // min(S*A, E)*E^2*8 + P*E*8 + H*S*(2*E*8 + 160) (one alpha pair per (h, s)).
  const SynthesisEstimate pomdp = estimateSynthesis(corridor(10, 3, 20));
  EXPECT_EQ(pomdp.envs, 8);
  const std::uint64_t s = 10, e = 8, h = 20, p = 64;
  EXPECT_EQ(pomdp.bytes, s * e * e * 16 + s * 5 * e * 128 + s * 5 * e * 32 + e * e * e * 8 +
                             p * e * 8 + h * s * (2 * e * 8 + 160));
  // Twelve uncertain cells: over 10 GiB (the E x E observation lists and T_e), refused by the
  // default budget, naming the option.
  const Scenario twelve = corridor(14, 12, 10);
  EXPECT_GT(estimateSynthesis(twelve).bytes, std::uint64_t{10} << 30);
  try {
    checkSynthesisBudget(twelve, std::uint64_t{4096} << 20, "--max-memory");
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_EQ(ex.field(), "(synthesis)");
    EXPECT_NE(std::string(ex.what()).find("--max-memory"), std::string::npos);
  }
  EXPECT_NO_THROW(checkSynthesisBudget(corridor(10, 3, 20), std::uint64_t{4096} << 20, "x"));
}

TEST(SynthesisEstimate, ABudgetStopBecomesAnInputErrorNamingTheOption) {
  const Scenario sc = corridor(10, 3, 20);
  const InputError e =
      budgetExceededError(sc, SynthesisBudgetExceeded(5u << 20, 4u << 20, 7, 20), "--max-memory");
  EXPECT_EQ(e.file(), "corridor");
  EXPECT_EQ(e.field(), "(synthesis)");
  EXPECT_EQ(e.value(), "more than 4 MiB");
  const std::string what = e.what();
  EXPECT_NE(what.find("5 MiB after 7 of 20 steps"), std::string::npos) << what;
  EXPECT_NE(what.find("--max-memory"), std::string::npos) << what;
}

}  // namespace
}  // namespace dtpp
