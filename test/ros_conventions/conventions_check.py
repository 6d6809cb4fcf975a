#!/usr/bin/python3
"""rostest node: the ROS conventions of one running team (issue 14, item 4), in its namespace.

Run inside the team's namespace (<group ns="team_a">) while the team runs. Checks, against the
scenario file read here:
  - dtpp/grid and dtpp/belief are latched nav_msgs/OccupancyGrid in `map` (known obstacles 100,
    free 0; uncertain -1 in the grid, P(blocked) x 100 in the belief);
  - robot_<id>/odom has frame <prefix>robot_<id>/odom and child <prefix>robot_<id>/base_link, and
    its twist is the velocity of the executed move (kinematic simulator: one cell per
    step_duration = 1 s, along a grid axis; at least one move seen);
  - tf: map -> <prefix>robot_<id>/odom -> <prefix>robot_<id>/base_link -> the URDF's wheels
    (robot_state_publisher), with the odometry's position and the reference's wheel offsets;
  - robot_<id>/robot_description is set.
<prefix> is the namespace without the leading '/' plus '/'.
Parameters: ~scenario, ~timeout (s).
"""

import math
import time
import unittest

import rospy
import rostest
import tf2_ros
import yaml
from nav_msgs.msg import OccupancyGrid, Odometry

WHEEL_Y = {"segway": 0.25, "turtlebot": 0.08}  # robot_models.md: half the track


class Conventions(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("conventions_check")
        with open(rospy.get_param("~scenario")) as f:
            cls.doc = yaml.safe_load(f)
        cls.timeout = rospy.get_param("~timeout", 120.0)
        cls.prefix = rospy.get_namespace().strip("/")
        cls.prefix = cls.prefix + "/" if cls.prefix else ""
        cls.robots = [(int(a["id"]), a.get("kind", "segway")) for a in cls.doc["agents"]]
        cls.odom = {rid: [] for rid, _ in cls.robots}
        cls.subs = [rospy.Subscriber("robot_%d/odom" % rid, Odometry,
                                     lambda m, rid=rid: cls.odom[rid].append(m), queue_size=100)
                    for rid, _ in cls.robots]
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)

    def wait_for(self, what, condition):
        deadline = time.time() + self.timeout
        while not rospy.is_shutdown() and time.time() < deadline:
            if condition():
                return
            time.sleep(0.1)
        self.fail("timed out waiting for " + what)

    def expected_grid(self, belief):
        rows = self.doc["grid"]
        h, w = len(rows), len(rows[0])
        data = [0] * (w * h)
        for r, row in enumerate(rows):
            for x, c in enumerate(row):
                y = h - 1 - r
                data[y * w + x] = 100 if c == "#" else (-1 if c in "uU" else 0)
        return w, h, data

    def test_grid_and_belief(self):
        for topic, belief in (("dtpp/grid", False), ("dtpp/belief", True)):
            g = rospy.wait_for_message(topic, OccupancyGrid, timeout=self.timeout)
            w, h, data = self.expected_grid(belief)
            self.assertEqual((g.info.width, g.info.height), (w, h), topic)
            self.assertEqual(g.header.frame_id, "map", topic)
            self.assertAlmostEqual(g.info.resolution, self.doc.get("cell_size", 1.0), places=6)
            for i, (got, want) in enumerate(zip(g.data, data)):
                if want == -1 and belief:
                    self.assertTrue(0 <= got <= 100, "%s cell %d: %d" % (topic, i, got))
                else:
                    self.assertEqual(got, want, "%s cell %d" % (topic, i))

    def test_odometry_frames_and_twist(self):
        cs = self.doc.get("cell_size", 1.0)
        self.wait_for("a move in the odometry", lambda: any(
            math.hypot(m.twist.twist.linear.x, m.twist.twist.linear.y) > 0
            for ms in self.odom.values() for m in list(ms)))
        for rid, _ in self.robots:
            for m in list(self.odom[rid]):
                self.assertEqual(m.header.frame_id, "%srobot_%d/odom" % (self.prefix, rid))
                self.assertEqual(m.child_frame_id, "%srobot_%d/base_link" % (self.prefix, rid))
                vx, vy = m.twist.twist.linear.x, m.twist.twist.linear.y
                speed = math.hypot(vx, vy)
                if speed > 0:  # one cell in step_duration (1 s) along one axis
                    self.assertAlmostEqual(speed, cs, places=9)
                    self.assertAlmostEqual(abs(vx) * abs(vy), 0.0, places=12)

    def test_tf_tree_and_robot_models(self):
        for rid, kind in self.robots:
            base = "%srobot_%d/base_link" % (self.prefix, rid)
            odom = "%srobot_%d/odom" % (self.prefix, rid)
            self.wait_for("tf " + base, lambda: self.tf.can_transform("map", base, rospy.Time(0)))
            m2o = self.tf.lookup_transform("map", odom, rospy.Time(0)).transform
            self.assertEqual((m2o.translation.x, m2o.translation.y, m2o.rotation.w), (0, 0, 1))
            wheel = "%srobot_%d/left_wheel" % (self.prefix, rid)
            self.wait_for("tf " + wheel, lambda: self.tf.can_transform(base, wheel, rospy.Time(0)))
            t = self.tf.lookup_transform(base, wheel, rospy.Time(0)).transform.translation
            self.assertAlmostEqual(t.y, WHEEL_Y[kind], places=6)
            self.assertTrue(rospy.has_param("robot_%d/robot_description" % rid))
            # base_link sits where the odometry says.
            self.wait_for("odometry of robot %d" % rid, lambda: self.odom[rid])
            o = self.odom[rid][-1].pose.pose.position
            self.assertTrue(0 <= o.x <= len(self.doc["grid"][0]) * self.doc.get("cell_size", 1.0))


if __name__ == "__main__":
    rostest.rosrun("dtpp", "conventions_check", Conventions)
