#!/usr/bin/python3
"""rostest node: a team that keeps stepping reproduces dtpp_run over its first ~steps steps.

The teams of two_teams.test run many more steps than their task needs, so that their latched
topics stay up while conventions_check.py looks at them; step_checker expects exactly steps + 1
records per robot, so this node compares a prefix instead: it waits until every planner's record
file (~records PREFIX_<id>.jsonl) holds steps 0..~steps, runs `dtpp_run --scenario --seed --steps
--trace` and compares cell, commitment and action of every (step, robot) with
scripts/compare_records.py (the demo's comparison), which must report all of them identical.
Parameters: ~scenario, ~seed, ~records, ~steps, ~timeout (s).
"""

import json
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from roslib.packages import find_node

PKG = rospkg.RosPack().get_path("dtpp")
sys.path.insert(0, os.path.join(PKG, "scripts"))
import dtpp_records  # noqa: E402  (the record-file reader every checker shares)


class TeamReproducesRun(unittest.TestCase):
    def test_prefix_equals_dtpp_run(self):
        rospy.init_node("team_reproduces_run")
        scenario = rospy.get_param("~scenario")
        seed, steps = rospy.get_param("~seed"), rospy.get_param("~steps")
        prefix = rospy.get_param("~records")
        with open(scenario) as f:
            robots = [int(a["id"]) for a in yaml.safe_load(f)["agents"]]
        deadline = time.time() + rospy.get_param("~timeout", 280.0)
        records = {}
        while time.time() < deadline and not rospy.is_shutdown():
            records = {rid: dtpp_records.step_records("%s_%d.jsonl" % (prefix, rid), steps)
                       for rid in robots}
            if all(len(r) >= steps + 1 for r in records.values()):
                break
            time.sleep(0.2)
        for rid, r in records.items():
            self.assertGreaterEqual(len(r), steps + 1, "robot %d: records of steps 0..%d" % (rid, steps))
        tmp = tempfile.mkdtemp(prefix="dtpp_team_run_")
        files = []
        for rid, r in records.items():
            files.append(os.path.join(tmp, "robot_%d.jsonl" % rid))
            with open(files[-1], "w") as f:
                f.write("".join(json.dumps(x) + "\n" for x in r[:steps + 1]))
        trace = os.path.join(tmp, "trace.jsonl")
        run = subprocess.run([find_node("dtpp", "dtpp_run")[0], "--scenario", scenario, "--seed",
                              str(seed), "--steps", str(steps), "--trace", trace, "--quiet"],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        cmp = subprocess.run(["/usr/bin/python3", os.path.join(PKG, "scripts", "compare_records.py"),
                              trace] + files, capture_output=True, text=True)
        n = (steps + 1) * len(robots)
        self.assertEqual(cmp.returncode, 0, cmp.stdout + cmp.stderr)
        self.assertIn("%d/%d decisions identical" % (n, n), cmp.stdout)


if __name__ == "__main__":
    rostest.rosrun("dtpp", "team_reproduces_run", TeamReproducesRun)
