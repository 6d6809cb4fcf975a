#!/usr/bin/python3
"""rostest node: a launch file run to its end, as a user runs it (issue 14, item 4).

Runs `roslaunch dtpp two_robot_one_task.launch exit_when_done:=true bag:=B record:=R` as a
separate process with its own master (port ~port) and checks: roslaunch exits 0 by itself; the
team supervisor's message is printed and neither "REQUIRED process" nor "has died" is; every
planner wrote all steps + 1 records; the rosbag B holds the run's team topics (steps, every
robot's odometry and observations, grid, belief, markers, tf). Parameters: ~port, ~timeout (s).
"""

import json
import os
import subprocess
import tempfile
import unittest

import rosbag
import rospy
import rostest


class LaunchFinish(unittest.TestCase):
    def test_exit_when_done_and_bag(self):
        rospy.init_node("launch_finish_test")
        port = rospy.get_param("~port", 11422)
        tmp = tempfile.mkdtemp(prefix="dtpp_launch_finish_")
        bag, record = os.path.join(tmp, "run.bag"), os.path.join(tmp, "planner")
        env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
        run = subprocess.run(
            ["roslaunch", "-p", str(port), "dtpp", "two_robot_one_task.launch",
             "exit_when_done:=true", "bag:=" + bag, "record:=" + record,
             "lcm_url:=udpm://239.255.76.67:7694?ttl=0"],
            env=env, capture_output=True, text=True, timeout=rospy.get_param("~timeout", 400.0))
        out = run.stdout + run.stderr
        self.assertEqual(run.returncode, 0, out[-3000:])
        self.assertIn("all 2 planners finished their steps", out)
        self.assertNotIn("REQUIRED process", out)
        self.assertNotIn("has died", out)
        for rid in (1, 2):
            with open("%s_%d.jsonl" % (record, rid)) as f:
                lines = [json.loads(l) for l in f]
            # Steps 0..11, then the planner's final status (a normal finish).
            self.assertEqual([l["t"] for l in lines[:-1]], list(range(12)))
            self.assertTrue(lines[-1].get("done"), lines[-1])
        with rosbag.Bag(bag) as b:
            topics = b.get_type_and_topic_info().topics
        for t in ["/dtpp/steps", "/dtpp/grid", "/dtpp/belief", "/dtpp/markers", "/tf",
                  "/tf_static", "/robot_1/odom", "/robot_2/odom", "/robot_1/observation",
                  "/robot_2/observation"]:
            self.assertIn(t, topics)
        self.assertEqual(topics["/dtpp/steps"].msg_type, "dtpp/StepRecord")


if __name__ == "__main__":
    rostest.rosrun("dtpp", "launch_finish", LaunchFinish)
