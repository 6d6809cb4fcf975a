// planner_node's parameter defaults come from the core options structs (issue 12 item 4): a
// default-constructed PlannerNodeParams equals them field by field.
#include "dtpp/ros/planner_params.hpp"

#include <gtest/gtest.h>

namespace dtpp {
namespace {

TEST(PlannerNodeParams, RuntimeDefaultsAreRuntimeOptions) {
  const RuntimeOptions core;
  const RuntimeOptions node = PlannerNodeParams{}.runtime;
  EXPECT_EQ(node.resend_period, core.resend_period);
  EXPECT_EQ(node.member_timeout, core.member_timeout);
  EXPECT_EQ(node.heartbeat_period, core.heartbeat_period);
  EXPECT_EQ(node.join_listen, core.join_listen);
  EXPECT_EQ(node.join_period, core.join_period);
  EXPECT_EQ(node.join_timeout, core.join_timeout);
  EXPECT_EQ(node.external_tasks, core.external_tasks);
  EXPECT_EQ(node.external_start_wait, core.external_start_wait);
  EXPECT_EQ(node.task_settle, core.task_settle);
  EXPECT_EQ(node.die_at_step, core.die_at_step);
  EXPECT_EQ(node.die_point, core.die_point);
  EXPECT_EQ(node.debug_stall, core.debug_stall);
  EXPECT_EQ(node.start, core.start);
  EXPECT_EQ(node.rejoin_on_exclusion, core.rejoin_on_exclusion);
  EXPECT_EQ(node.startup_timeout, core.startup_timeout);
  EXPECT_EQ(node.value_hosting, core.value_hosting);
  EXPECT_TRUE(core.value_hosting);  // issue 16 item 4: each task synthesized by its host only
  // What a planner process started by hand or respawned while its team runs needs.
  EXPECT_EQ(core.start, StartMode::kAuto);
  EXPECT_TRUE(core.rejoin_on_exclusion);
}

TEST(PlannerNodeParams, TransportAndLoopDefaultsAreTheCoreOnes) {
  const PlannerNodeParams p;
  EXPECT_EQ(p.heartbeat_period, RuntimeOptions{}.heartbeat_period);
  EXPECT_EQ(p.lcm.url, LcmTransportOptions{}.url);
  EXPECT_EQ(p.lcm.recv_buf_size, LcmTransportOptions{}.recv_buf_size);
  EXPECT_EQ(p.transport.team, TransportConfig{}.team);
  EXPECT_EQ(p.transport.loss.receive_drop_rate, LossInjection{}.receive_drop_rate);
  EXPECT_EQ(p.loop.seed, ClosedLoopOptions{}.seed);
  EXPECT_EQ(p.loop.planner.allocator, TeamPlannerOptions{}.allocator);
  EXPECT_EQ(p.loop.planner.local_resolution, TeamPlannerOptions{}.local_resolution);
  EXPECT_EQ(p.watchdog.master_timeout, PlannerWatchdog::Options{}.master_timeout);
  EXPECT_EQ(p.watchdog.robot_timeout, PlannerWatchdog::Options{}.robot_timeout);
}

}  // namespace
}  // namespace dtpp
