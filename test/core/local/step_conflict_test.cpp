// findStepConflict: both kinds of conflict, failed moves, and the belief's support.

#include "dtpp/core/local/step_conflict.hpp"

#include <gtest/gtest.h>

#include "dtpp/core/grid_world.hpp"

namespace dtpp {
namespace {

using namespace grid_action;

Momdp corridor(double failure, bool uncertain_middle = false) {
  // Cells 0..4 from west to east; cell 2 may be uncertain.
  std::vector<CellKind> kinds(5, CellKind::kFree);
  if (uncertain_middle) kinds[2] = CellKind::kUncertain;
  const GridWorld world(5, 1, kinds, std::vector<bool>(5, false), std::vector<double>(5, 0.5));
  GridModelParams p;
  p.move_failure_probability = failure;
  return buildGridMomdp(world, p);
}

TEST(FindStepConflict, SwapWithoutFailures) {
  const Momdp m = corridor(0.0);
  const auto c = findStepConflict(m, {1, 2}, {kEast, kWest}, nullptr);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->kind, ConflictKind::kSwap);
  EXPECT_EQ(c->first, 0);
  EXPECT_EQ(c->second, 1);
  // A train is fine without failures, not with them (the leader may stay).
  EXPECT_FALSE(findStepConflict(m, {1, 2}, {kEast, kEast}, nullptr).has_value());
  const Momdp f = corridor(0.1);
  const auto t = findStepConflict(f, {1, 2}, {kEast, kEast}, nullptr);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->kind, ConflictKind::kSameState);
  EXPECT_EQ(t->state, 2);
}

TEST(FindStepConflict, SameTargetAndSharedStart) {
  const Momdp m = corridor(0.0);
  const auto c = findStepConflict(m, {1, 3, 0}, {kEast, kWest, kIdle}, nullptr);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->kind, ConflictKind::kSameState);
  EXPECT_EQ(c->second, 1);
  EXPECT_EQ(c->state, 2);
  EXPECT_FALSE(findStepConflict(m, {1, 3}, {kIdle, kIdle}, nullptr).has_value());
  EXPECT_TRUE(findStepConflict(m, {1, 1}, {kIdle, kIdle}, nullptr).has_value());
}

TEST(FindStepConflict, BeliefSupportDecidesUncertainCells) {
  // Robots at 1 and 3 both step into the uncertain cell 2: a conflict only if it may be free.
  const Momdp m = corridor(0.0, true);
  Belief blocked(2), unknown(2);
  blocked << 0.0, 1.0;  // e = 1: cell 2 blocked
  unknown << 0.5, 0.5;
  EXPECT_FALSE(findStepConflict(m, {1, 3}, {kEast, kWest}, &blocked).has_value());
  EXPECT_TRUE(findStepConflict(m, {1, 3}, {kEast, kWest}, &unknown).has_value());
  EXPECT_TRUE(findStepConflict(m, {1, 3}, {kEast, kWest}, nullptr).has_value());
  EXPECT_THROW(findStepConflict(m, {1}, {kEast, kWest}, nullptr), std::invalid_argument);
  EXPECT_THROW(findStepConflict(m, {9}, {kEast}, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
