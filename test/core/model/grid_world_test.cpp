#include "dtpp/core/grid_world.hpp"

#include <gtest/gtest.h>

#include "dtpp/core/error.hpp"
#include "model_fixtures.hpp"

namespace dtpp {
namespace {

double prob(const Distribution& d, int index) {
  double p = 0.0;
  for (const Outcome& o : d)
    if (o.index == index) p += o.probability;
  return p;
}

TEST(GridWorld, RowsAreTopFirstAndYCountsFromTheBottom) {
  const GridWorld w = test::gridFromRows({"#..", "..u"});
  EXPECT_EQ(w.width(), 3);
  EXPECT_EQ(w.height(), 2);
  EXPECT_EQ(w.kind({0, 1}), CellKind::kObstacle);   // top-left
  EXPECT_EQ(w.kind({2, 0}), CellKind::kUncertain);  // bottom-right
  EXPECT_EQ(w.numStates(), 5);
  EXPECT_EQ(w.stateOf({0, 1}), -1);
  EXPECT_EQ(w.stateOf({5, 0}), -1);
  for (StateId s = 0; s < w.numStates(); ++s) EXPECT_EQ(w.stateOf(w.cellOf(s)), s);
}

TEST(GridWorld, MovesIntoWallsObstaclesBorderAndBlockedCellsStay) {
  const GridWorld w = test::gridFromRows({"...", ".#u", "..."});
  GridModelParams p;
  p.move_failure_probability = 0.1;
  const Momdp m = buildGridMomdp(w, p);
  const StateId centre_left = w.stateOf({0, 1});
  const StateId bottom_right = w.stateOf({2, 0});
  const int u = w.uncertainIndexOf({2, 1});
  ASSERT_EQ(u, 0);
  // Into the obstacle and into the border: stays with probability one.
  EXPECT_DOUBLE_EQ(prob(m.stateTransition(centre_left, grid_action::kEast, 0), centre_left), 1.0);
  EXPECT_DOUBLE_EQ(prob(m.stateTransition(centre_left, grid_action::kWest, 0), centre_left), 1.0);
  // Into the uncertain cell: free -> 0.9 moves, blocked -> stays.
  const StateId target = w.stateOf({2, 1});
  EXPECT_NEAR(prob(m.stateTransition(bottom_right, grid_action::kNorth, 0), target), 0.9, 1e-15);
  EXPECT_NEAR(prob(m.stateTransition(bottom_right, grid_action::kNorth, 0), bottom_right), 0.1,
              1e-15);
  EXPECT_DOUBLE_EQ(prob(m.stateTransition(bottom_right, grid_action::kNorth, 1), bottom_right),
                   1.0);
  // IDLE stays and costs nothing; moves cost one.
  EXPECT_DOUBLE_EQ(prob(m.stateTransition(bottom_right, grid_action::kIdle, 0), bottom_right), 1.0);
  EXPECT_DOUBLE_EQ(m.expectedCost(bottom_right, grid_action::kIdle, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.expectedCost(bottom_right, grid_action::kNorth, 1), 1.0);
}

TEST(GridWorld, ObservationAccuracyFollowsManhattanDistance) {
  const GridWorld w = test::gridFromRows({"u....", "....."});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const int e_blocked = 1;
  // d = 0, 1: always correct; d = 2: 0.8; d > 2: 0.5.
  const double expect[] = {1.0, 1.0, 0.8, 0.5, 0.5};
  for (int x = 0; x < 5; ++x) {
    const StateId s = w.stateOf({x, 1});
    EXPECT_NEAR(m.observationProbability(s, e_blocked, 0, 1), expect[x], 1e-15) << "x=" << x;
    EXPECT_NEAR(m.observationProbability(s, 0, 0, 0), expect[x], 1e-15) << "x=" << x;
  }
}

TEST(GridWorld, ObservationsOfSeveralCellsAreIndependent) {
  const GridWorld w = test::gridFromRows({"u...u"});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const StateId s = w.stateOf({2, 0});  // d = 2 to both cells
  // e = cell 0 blocked, cell 1 free; o = both observed blocked: 0.8 * 0.2.
  EXPECT_NEAR(m.observationProbability(s, 0b01, 0, 0b11), 0.8 * 0.2, 1e-15);
  EXPECT_NEAR(m.observationProbability(s, 0b01, 0, 0b01), 0.8 * 0.8, 1e-15);
}

TEST(GridWorld, CellsFlipOnlyFartherThanTheGuard) {
  const GridWorld w = test::gridFromRows({"u...u"});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  // From x = 1: cell 0 at d = 1 (guarded), cell 1 at d = 3 (flips with 0.05).
  const StateId s = w.stateOf({1, 0});
  const Distribution& d = m.envTransition(s, 0b00, 0);
  EXPECT_NEAR(prob(d, 0b00), 0.95, 1e-15);
  EXPECT_NEAR(prob(d, 0b10), 0.05, 1e-15);
  EXPECT_NEAR(prob(d, 0b01), 0.0, 1e-15);
  // From x = 2 both are at d = 2: nothing flips.
  EXPECT_NEAR(prob(m.envTransition(w.stateOf({2, 0}), 0b11, 0), 0b11), 1.0, 1e-15);
}

TEST(GridWorld, TooManyUncertainCellsIsAnError) {
  const GridWorld w = test::gridFromRows({"uuu", "uuu", "u.."});
  EXPECT_THROW(buildGridMomdp(w, GridModelParams{}), ModelError);
  GridModelParams p;
  p.max_uncertain_cells = 7;
  EXPECT_NO_THROW(buildGridMomdp(w, p));
}

TEST(GridWorld, ActionNamesRoundTrip) {
  for (ActionId a = 0; a < grid_action::kCount; ++a)
    EXPECT_EQ(parseGridAction(gridActionName(a)), a);
  EXPECT_EQ(parseGridAction("X"), -1);
}

}  // namespace
}  // namespace dtpp
