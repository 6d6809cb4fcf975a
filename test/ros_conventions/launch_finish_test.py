#!/usr/bin/python3
"""rostest node: a launch file run to its end, as a user runs it (issue 14, item 4).

Runs `roslaunch dtpp two_robot_one_task.launch exit_when_done:=true bag:=B record:=R` as a
separate process with its own master (port ~port) and checks: roslaunch exits 0 by itself; the
team supervisor's message is printed and neither "REQUIRED process" nor "has died" is; every
planner wrote all steps + 1 records; the rosbag B holds the run's team topics (steps, every
robot's odometry and observations, grid, belief, markers, tf). Parameters: ~port, ~timeout (s).
"""

import os
import subprocess
import sys
import tempfile
import unittest

import rosbag
import rospkg
import rospy
import rostest

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path("dtpp"), "scripts"))
import dtpp_records  # noqa: E402  (the record-file reader every checker shares)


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
            path = "%s_%d.jsonl" % (record, rid)
            lines = dtpp_records.read_lines(path)
            # Steps 0..11, then the planner's final status (a normal finish) as the last line.
            self.assertEqual([l["t"] for l in dtpp_records.step_records(path)], list(range(12)))
            self.assertEqual(len(lines), 13, lines[-1:])
            self.assertIsNotNone(dtpp_records.final_status(path), lines[-1:])
            self.assertFalse(dtpp_records.is_step(lines[-1]), lines[-1])
        with rosbag.Bag(bag) as b:
            topics = b.get_type_and_topic_info().topics
        for t in ["/dtpp/steps", "/dtpp/grid", "/dtpp/belief", "/dtpp/markers", "/tf",
                  "/tf_static", "/robot_1/odom", "/robot_2/odom", "/robot_1/observation",
                  "/robot_2/observation"]:
            self.assertIn(t, topics)
        self.assertEqual(topics["/dtpp/steps"].msg_type, "dtpp/StepRecord")


if __name__ == "__main__":
    rostest.rosrun("dtpp", "launch_finish", LaunchFinish)
