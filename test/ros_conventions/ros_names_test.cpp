// The ROS names (frames, topics) and the occupancy grids of conversions.hpp.
#include <gtest/gtest.h>

#include "dtpp/core/scenario.hpp"
#include "dtpp/ros/conversions.hpp"
#include "dtpp/ros/ros_names.hpp"

namespace dtpp {
namespace {

TEST(RosNames, FramePrefixFollowsTheNamespace) {
  EXPECT_EQ(ros_names::framePrefix("/"), "");
  EXPECT_EQ(ros_names::framePrefix(""), "");
  EXPECT_EQ(ros_names::framePrefix("/team_a"), "team_a/");
  EXPECT_EQ(ros_names::framePrefix("/site/team_b/"), "site/team_b/");
  EXPECT_EQ(ros_names::odomFrame("team_a/", 3), "team_a/robot_3/odom");
  EXPECT_EQ(ros_names::baseFrame("", 1), "robot_1/base_link");
}

TEST(RosNames, TopicsAreRelativeExceptClock) {
  for (const char* t :
       {ros_names::kStepsTopic, ros_names::kStatusTopic, ros_names::kTasksTopic,
        ros_names::kMarkersTopic, ros_names::kContactsTopic, ros_names::kContactSummaryTopic,
        ros_names::kGridTopic, ros_names::kBeliefTopic})
    EXPECT_NE(t[0], '/') << t;
  EXPECT_EQ(ros_names::robotTopic(2, ros_names::kOdomLeaf), "robot_2/odom");
  EXPECT_EQ(std::string(ros_names::kClockTopic), "/clock");
}

// Brute force over the scenario's grid text: every cell's value from its character.
TEST(OccupancyGrid, CellsAndBeliefFromTheGrid) {
  const Scenario sc =
      loadScenario(std::string(DTPP_SOURCE_DIR) + "/scenarios/two_robot_one_task.yaml");
  const std::vector<std::string> rows = {"...u...", "...#...", "...#...", "...#...", "......."};
  for (const bool with_belief : {false, true}) {
    const nav_msgs::OccupancyGrid g = ros_conv::occupancyGrid(
        sc.world, sc.frame, with_belief ? std::vector<double>{0.375} : std::vector<double>{});
    ASSERT_EQ(g.info.width, 7u);
    ASSERT_EQ(g.info.height, 5u);
    EXPECT_EQ(g.header.frame_id, "map");
    EXPECT_FLOAT_EQ(g.info.resolution, static_cast<float>(sc.cell_size));
    for (int row = 0; row < 5; ++row)
      for (int x = 0; x < 7; ++x) {
        const int y = 4 - row;  // the first row is the top (largest y)
        const char c = rows[row][x];
        const int expected = c == '#' ? 100 : c == 'u' ? (with_belief ? 38 : -1) : 0;
        EXPECT_EQ(g.data[y * 7 + x], expected) << x << "," << y;
      }
  }
  EXPECT_THROW(ros_conv::occupancyGrid(sc.world, sc.frame, {0.1, 0.2}), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
